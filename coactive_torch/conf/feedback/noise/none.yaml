# Noisy answers mixed into the user's (feedback.noisy.NoisyUser); none by default.
# The noise experiments set feedback.noise.fraction (conf/exp/noise10.yaml).
fraction: 0.0             # share of answers replaced by noisy corrections
adversarial: 1.0          # share of noisy answers that are adversarial (rest: random edits)
