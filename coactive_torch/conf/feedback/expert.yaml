# An expert: the optimal output of every module (gold sequence, optimal trajectory).
defaults:
  - feedback_schema
  - noise: none
  - _self_
_target_: coactive_torch.feedback.noisy.with_noise
user:
  _target_: coactive_torch.feedback.expert.ExpertUser
