"""Simulated users (co-active, boolean, expert, random, noisy) and the feedback types they return."""

from coactive_torch.feedback.types import Correction, Demonstration, Feedback, Judgement

__all__ = ["Correction", "Demonstration", "Feedback", "Judgement"]
