# Credit assignment: F (φ inverse mapping + consistency check) with combined responsibility weights.
defaults:
  - attribution_schema
  - _self_
_target_: coactive_torch.attribution.attributor.Attributor
mode: combined
hidden: 16                # attribution network hidden units
lr: 0.02                  # attribution network learning rate (online Adam)
seed: ${seed}
lang_margin: 0.05         # relative improvement ȳ_lang must show in the consistency check
check: true               # run the consistency check
replan: true              # map planning corrections by re-planning through them (OMPL)
deform: true              # ... and by driving the chosen candidate along small path edits
scope_features: true      # learn from a planning correction only on the features its edit speaks to
network_gate: true        # also learn from a target the check failed when the network passes it
gate_modules: [lang, plan]  # the modules the network gate may pass
reread_rejected: true     # read a re-targeting the domain rejects as moved stops (a planning edit)
gate_lang_readings: true  # the gate passes a re-targeting only if it is one of the grounder's k-best
network_inputs: deviation  # deviation: the seven deviation features; geometry: also where the drag went among the objects
