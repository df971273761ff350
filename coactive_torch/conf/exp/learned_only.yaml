# @package _global_
# Attribution study: responsibility weights from the attribution network alone.
defaults:
  - override /attribution: learned
name: learned_only
train:
  eval_every: 0     # test metrics at the start and the end only: the study reports this variant's
                    # final numbers (an evaluation never changes a run; train.eval_every=60 draws a curve)
