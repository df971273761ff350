"""The robot's visible behaviour: a whole-robot trajectory with the stops where it acts.

A :class:`Trajectory` is what the user sees and what a co-active user hands back: a
sequence of whole-robot configurations ``q_1..q_T`` (see ``world.robot.Q_NAMES``) and the
indices of the waypoints where the robot stops to act (``keyframes``). It carries no
symbolic labels: which action a stop performs is for the learner to infer.
"""

from __future__ import annotations

import itertools
from collections.abc import Sequence
from dataclasses import dataclass

import torch

from coactive_torch.memo import tensor_key
from coactive_torch.world.robot import N_DOF


@dataclass(frozen=True)
class Trajectory:
    """Whole-robot waypoints and the stops where the robot acts.

    Attributes:
        q: (T, 9) configurations (base x, y, yaw; five arm joints; gripper opening).
        keyframes: Strictly increasing indices into ``q``, one per stop; the last one
            is ``T - 1``. Segment ``i`` runs from ``keyframes[i-1]`` (or 0) to
            ``keyframes[i]`` inclusive, so consecutive segments share their boundary.
    """

    q: torch.Tensor
    keyframes: tuple[int, ...]

    def __post_init__(self) -> None:
        if self.q.ndim != 2 or self.q.shape[1] != N_DOF:
            raise ValueError(f"Trajectory.q must be (T, {N_DOF}), got {tuple(self.q.shape)}")
        if not torch.isfinite(self.q).all():
            bad = torch.nonzero(~torch.isfinite(self.q))[0].tolist()
            raise ValueError(
                f"Trajectory.q has a non-finite value at waypoint {bad[0]}, joint {bad[1]}"
            )
        kf = tuple(int(k) for k in self.keyframes)
        if not kf:
            raise ValueError("Trajectory needs at least one keyframe")
        if (
            any(b <= a for a, b in itertools.pairwise(kf))
            or kf[0] < 0
            or kf[-1] != self.q.shape[0] - 1
        ):
            raise ValueError(
                f"keyframes {kf} must increase strictly and end at T-1={self.q.shape[0] - 1}"
            )
        object.__setattr__(self, "keyframes", kf)

    @classmethod
    def from_segments(cls, segments: Sequence[torch.Tensor]) -> Trajectory:
        """Join segments (each (T_i, 9), sharing boundary waypoints) into one trajectory."""
        if not segments:
            raise ValueError("no segments")
        parts = [segments[0]]
        keyframes = [segments[0].shape[0] - 1]
        for s in segments[1:]:
            parts.append(s[1:])
            keyframes.append(keyframes[-1] + s.shape[0] - 1)
        return cls(torch.cat(parts, dim=0), tuple(keyframes))

    @property
    def num_waypoints(self) -> int:
        """T."""
        return int(self.q.shape[0])

    @property
    def num_segments(self) -> int:
        """Number of stops."""
        return len(self.keyframes)

    def segment_bounds(self, i: int) -> tuple[int, int]:
        """(first, last) waypoint index of segment ``i`` (inclusive)."""
        start = self.keyframes[i - 1] if i > 0 else 0
        return start, self.keyframes[i]

    def segment(self, i: int) -> torch.Tensor:
        """Waypoints (T_i, 9) of segment ``i``, boundaries included."""
        a, b = self.segment_bounds(i)
        return self.q[a : b + 1]

    def segments(self) -> list[torch.Tensor]:
        """All segments in order."""
        return [self.segment(i) for i in range(self.num_segments)]

    @property
    def base_xy(self) -> torch.Tensor:
        """(T, 2) base positions."""
        return self.q[:, 0:2]

    def with_q(self, q: torch.Tensor) -> Trajectory:
        """A copy with new waypoints and the same stops."""
        return Trajectory(q, self.keyframes)

    def detach(self) -> Trajectory:
        """A copy without autograd history."""
        return Trajectory(self.q.detach().clone(), self.keyframes)

    def content_key(self) -> tuple:
        """A hashable key equal for trajectories with the same stops and bit-identical ``q``.

        Memos of functions of the trajectory alone.
        """
        return (self.keyframes, tensor_key(self.q))

    def __eq__(self, other: object) -> bool:
        if not isinstance(other, Trajectory):
            return NotImplemented
        return (
            self.keyframes == other.keyframes
            and self.q.shape == other.q.shape
            and bool(torch.equal(self.q, other.q))
        )

    __hash__ = None  # type: ignore[assignment]
