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
seed: 0                   # every OMPL solve's seed derives from it. Fixed, not the run's seed:
                          # candidate pools are one seeded sample per query, shared by every run
                          # (planner.seed=${seed} resamples them per run)
initial_weights: null     # null = the engineering default (length, clearance, smoothness)
pool_store: null          # a directory shared by runs/workers: candidate pools generated once, read by all
                          # (keyed by code, scene and planner seed; see coactive_torch/planning/candidates/pool_store.py)
