# @package _global_
# Table 1, boolean row: good/bad feedback only.
defaults:
  - override /feedback: boolean
name: boolean
