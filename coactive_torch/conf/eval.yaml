# python -m coactive_torch.eval checkpoint=PATH [split=train|test] [data.instruction_files=[FILE]]
# Rebuilds the run from the checkpoint's saved config and reports its metrics.
defaults:
  - eval_schema           # types and keys (coactive_torch/config_schema.py)
  - _self_
checkpoint: ???           # a step_*.pt / step_*.json file or a checkpoint directory (its latest)
split: test               # train | test
limit: null               # evaluate the first N instructions (null: as the training run did; all of other data)
data:                     # other data to evaluate on (null: the checkpoint's own, fingerprint checked)
  scenes_dir: null        # a folder of scene files (and its categories.yaml)
  instruction_files: null # instruction files whose ${split} instructions are evaluated
trusted_targets: []       # _target_ names of your own classes the checkpoint may build

hydra:
  run:
    dir: outputs/eval/${now:%Y-%m-%d_%H-%M-%S}
  output_subdir: null
  job:
    chdir: false
