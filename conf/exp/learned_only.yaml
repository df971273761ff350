# @package _global_
# Attribution study: responsibility weights from the attribution network alone.
defaults:
  - override /attribution: learned
name: learned_only
