# Random "corrections": random drags of a stop or waypoint, whatever they do to utility.
user:
  _target_: coactive_torch.feedback.random_user.RandomUser
  scale: 0.7              # standard deviation of the drag (m)
noise:
  fraction: 0.0
  adversarial: 1.0
