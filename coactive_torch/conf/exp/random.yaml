# @package _global_
# Random corrections (the learning curves' random baseline).
defaults:
  - override /feedback: random
name: random
