# A co-active user: hands back the shown trajectory slightly improved, nothing else.
defaults:
  - feedback_schema
  - noise: none
  - _self_
_target_: coactive_torch.feedback.noisy.with_noise
user:
  _target_: coactive_torch.feedback.coactive.CoactiveUser
  informativeness: 0.8    # fraction of the way a drag goes toward what the user wants
  waypoint_step: 0.6      # largest waypoint drag (m)
