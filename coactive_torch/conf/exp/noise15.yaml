# @package _global_
# Noise robustness: 15 % of co-active corrections replaced by adversarial ones.
name: noise15
feedback:
  noise:
    fraction: 0.15
    adversarial: 1.0
train:
  eval_every: 0     # test metrics at the start and the end only: the study reports this variant's
                    # final numbers (an evaluation never changes a run; train.eval_every=60 draws a curve)
