# @package _global_
# Noise robustness: 10 % of co-active corrections replaced by adversarial ones.
name: noise10
feedback:
  noise:
    fraction: 0.10
    adversarial: 1.0
train:
  eval_every: 0     # test metrics at the start and the end only: the study reports this variant's
                    # final numbers (an evaluation never changes a run; train.eval_every=60 draws a curve)
