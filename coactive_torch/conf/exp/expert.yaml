# @package _global_
# Table 1, expert row: optimal output of every module.
defaults:
  - override /feedback: expert
name: expert
