"""OMPL solves: shared seeding and budgets (:mod:`.common`), the SE(2) base (:mod:`.mobile_base`).

Also the 5-D arm (:mod:`.arm`).
"""
