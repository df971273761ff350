# @package _global_
# Ablation: co-active feedback, but the language module never updates.
name: ablation_nolang
learning:
  update_lang: false
