# @package _global_
# A run that finishes in seconds: 4 training instructions, one pass, 3 test instructions.
name: smoke
train:
  passes: 1
  train_limit: 4
  test_limit: 3
  eval_every: 0
  checkpoint_every: 2
  image_every: 1
  progress: false
