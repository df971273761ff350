# PlanIt-style planner: OMPL candidates ranked by θ_plan·ψ (coactive_torch.planning).
defaults:
  - planner_schema
  - _self_
_target_: coactive_torch.learning.factory.make_planner
k: 5                      # candidates kept (ranked) per action segment (nDCG's list; F maps
                          # corrections onto the full generated pool)
candidates: 8             # candidates generated per base-moving segment
arm_candidates: 5         # candidates generated per arm-only segment
base_planners: [RRTConnect, BITstar]
arm_planners: [RRTConnect, BITstar]
seed: ${seed}             # every OMPL solve's seed derives from it
initial_weights: null     # null = the engineering default (length, clearance, smoothness)
pool_store: null          # a directory shared by runs/workers: candidate pools generated once, read by all
                          # (keyed by code, scene and seed; see coactive_torch/planning/candidates/pool_store.py)
