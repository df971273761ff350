"""The paper's evaluation as one command: Table 1, learning curves, ablations, noise, attribution.

``python -m coactive_torch.experiments study`` runs the sweep (Hydra multirun on the joblib
launcher, or submitit for a cluster), then aggregates it into a CSV, tables, plots and
``RESULTS.md``.
"""
