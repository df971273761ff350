# @package _global_
# Batch mode: feedback aggregated over 10 corrections before each update.
defaults:
  - override /learning: batch
name: batch
