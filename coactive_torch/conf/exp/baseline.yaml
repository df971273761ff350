# @package _global_
# Table 1, baseline row: no feedback, no learning.
defaults:
  - override /feedback: none
name: baseline
