"""What a user can hand back to the robot. The type decides what the learner may see.

* :class:`Correction` - a co-active user's slightly better trajectory. **Only** a
  trajectory: no action labels, no gold, no hint of which module erred.
* :class:`Judgement` - a boolean user's good/bad verdict.
* :class:`Demonstration` - an expert's optimal output of every module (gold sequence and
  optimal trajectory). Used only by the ``expert`` baseline.
* ``None`` - no feedback (the user is satisfied, or the baseline gives none).
"""

from __future__ import annotations

from dataclasses import dataclass

from coactive_torch.world.domain import Action
from coactive_torch.world.trajectory import Trajectory


@dataclass(frozen=True)
class Correction:
    """ȳ_N: the shown trajectory, slightly improved by the user.

    Attributes:
        trajectory: The corrected whole-robot trajectory.
    """

    trajectory: Trajectory


@dataclass(frozen=True)
class Judgement:
    """A boolean user's verdict on the shown trajectory.

    Attributes:
        good: Whether the behaviour was acceptable.
    """

    good: bool


@dataclass(frozen=True)
class Demonstration:
    """An expert's module-wise optimal outputs (the per-module supervision upper bound).

    Attributes:
        sequence: The gold symbolic sequence (ȳ_lang).
        trajectory: The optimal trajectory under the user's utility (ȳ_plan).
    """

    sequence: tuple[Action, ...]
    trajectory: Trajectory


Feedback = Correction | Judgement | Demonstration | None
