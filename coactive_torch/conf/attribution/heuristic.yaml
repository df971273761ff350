# Credit assignment: F (φ inverse mapping + consistency check) with heuristic responsibility weights.
defaults:
  - combined
  - _self_
mode: heuristic
