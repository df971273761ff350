# @package _global_
# Attribution study: responsibility weights from the heuristic F alone.
defaults:
  - override /attribution: heuristic
name: heuristic_only
