# No feedback at all: the untrained baseline.
defaults:
  - feedback_schema
  - noise: none
  - _self_
_target_: coactive_torch.feedback.noisy.with_noise
user:
  _target_: coactive_torch.feedback.base.SilentUser
