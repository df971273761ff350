# @package _global_
# Table 1, co-active row: the defaults, named.
name: coactive
