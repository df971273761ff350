"""State validity for the planners.

Exemptions, the base against the grid, the arm against pybullet, and the scene geometry they read
(:mod:`.geometry`).
"""
