# A boolean user: only "good" or "bad".
user:
  _target_: coactive_torch.feedback.boolean.BooleanUser
  tolerance: 2.0          # largest regret U*(y*) - U*(y) still judged good
noise:
  fraction: 0.0
  adversarial: 1.0
