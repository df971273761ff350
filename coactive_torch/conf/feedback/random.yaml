# Random "corrections": random drags of a stop or waypoint, whatever they do to utility.
defaults:
  - feedback_schema
  - noise: none
  - _self_
_target_: coactive_torch.feedback.noisy.with_noise
user:
  _target_: coactive_torch.feedback.random_user.RandomUser
  scale: 0.7              # standard deviation of the drag (m)
