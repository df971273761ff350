# @package _global_
# Ablation: co-active feedback, but the planner never updates.
name: ablation_noplan
learning:
  update_plan: false
