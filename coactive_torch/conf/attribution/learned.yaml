# Credit assignment: F (φ inverse mapping + consistency check) with learned responsibility weights.
defaults:
  - combined
  - _self_
mode: learned
