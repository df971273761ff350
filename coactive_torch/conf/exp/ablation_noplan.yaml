# @package _global_
# Ablation: co-active feedback, but the planner never updates.
name: ablation_noplan
learning:
  update_plan: false
train:
  eval_every: 0     # test metrics at the start and the end only: the study reports this variant's
                    # final numbers (an evaluation never changes a run; train.eval_every=60 draws a curve)
