# @package _global_
# Noise robustness: 15 % of co-active corrections replaced by adversarial ones.
name: noise15
feedback:
  noise:
    fraction: 0.15
    adversarial: 1.0
