"""Candidate segments: generation (:mod:`.generate`, :mod:`.phases`).

Also their set (:mod:`.candidate_set`), grid routes, resampling, gradient refinement, re-planning
through an edit, and the on-disk pool store.
"""
