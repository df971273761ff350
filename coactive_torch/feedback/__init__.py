"""Simulated users and the feedback types they return.

The users: co-active, boolean, expert, random, noisy.
"""

from coactive_torch.feedback.types import Correction, Demonstration, Feedback, Judgement

__all__ = ["Correction", "Demonstration", "Feedback", "Judgement"]
