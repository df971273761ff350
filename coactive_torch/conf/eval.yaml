# python -m coactive_torch.eval checkpoint=PATH [split=train|test]
# Rebuilds the run from the checkpoint's saved config and reports its metrics.
checkpoint: ???           # a step_*.pt / step_*.json file or a checkpoint directory (its latest)
split: test               # train | test
limit: null               # evaluate the first N instructions (null: as the training run did)

hydra:
  run:
    dir: outputs/eval/${now:%Y-%m-%d_%H-%M-%S}
  output_subdir: null
  job:
    chdir: false
