# No feedback at all: the untrained baseline.
user:
  _target_: coactive_torch.feedback.base.SilentUser
noise:
  fraction: 0.0
  adversarial: 1.0
