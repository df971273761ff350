# Co-active updates after every piece of feedback.
defaults:
  - learning_schema
  - _self_
_target_: coactive_torch.learning.learner.CoactiveLearner
k: 5                      # k-best groundings the learner asks the language module for
mode: online
batch_size: 1
lr_lang: 1.0              # η for θ_lang
lr_plan: 1.0              # η for θ_plan (sets how fast corrections outweigh the engineering default; docs/learning.md)
update_lang: true
update_plan: true
boolean_weight: 0.3       # weight of a boolean judgement's pseudo-correction
average: true             # evaluate with the running average of θ (averaged perceptron)
lang_target: completion  # ȳ_lang: the best reading that begins with the corrected sequence (literal: that sequence)
