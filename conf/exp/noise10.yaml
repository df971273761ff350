# @package _global_
# Noise robustness: 10 % of co-active corrections replaced by adversarial ones.
name: noise10
feedback:
  noise:
    fraction: 0.10
    adversarial: 1.0
