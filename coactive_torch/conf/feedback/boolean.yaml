# A boolean user: only "good" or "bad".
defaults:
  - feedback_schema
  - noise: none
  - _self_
_target_: coactive_torch.feedback.noisy.with_noise
user:
  _target_: coactive_torch.feedback.boolean.BooleanUser
  tolerance: 2.0          # largest regret U*(y*) - U*(y) still judged good
