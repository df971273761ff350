# A co-active user: hands back the shown trajectory slightly improved, nothing else.
user:
  _target_: coactive_torch.feedback.coactive.CoactiveUser
  informativeness: 0.8    # fraction of the way a drag goes toward what the user wants
  waypoint_step: 0.6      # largest waypoint drag (m)
noise:
  fraction: 0.0           # share of answers replaced by noisy corrections
  adversarial: 1.0        # share of noisy answers that are adversarial (rest: random edits)
