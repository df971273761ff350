# An expert: the optimal output of every module (gold sequence, optimal trajectory).
user:
  _target_: coactive_torch.feedback.expert.ExpertUser
noise:
  fraction: 0.0
  adversarial: 1.0
