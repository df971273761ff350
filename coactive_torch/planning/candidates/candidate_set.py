"""A segment's candidates and where each came from (what the pool store keeps on disk)."""

from __future__ import annotations

from dataclasses import dataclass

import numpy as np
import torch

from coactive_torch.planning.goals.resolve import SegmentGoal
from coactive_torch.world.robot import ARM, BASE


@dataclass(frozen=True)
class CandidateInfo:
    """Where a candidate came from.

    Attributes:
        option: Index of its goal option in ``SegmentGoal.options``.
        face: That option's side of the target.
        base_planner: Planner of the base phase (``None`` if the base did not move).
        arm_planner: Planner of the reach phase (``None`` if the arm did not reach).
        seed: Seed of the base (or reach) solve.
        reached: Whether the candidate attains the segment's goal.
        note: Anything irregular (escaped a blocked start, arm start in contact...).
    """

    option: int
    face: str
    base_planner: str | None
    arm_planner: str | None
    seed: int
    reached: bool
    note: str = ""


@dataclass
class CandidateSet:
    """The candidates of one segment.

    Attributes:
        goal: The resolved goal.
        q: (K, T_seg, 9) candidate waypoints (float32).
        info: Per-candidate provenance.
        reached: (K,) whether each attains the goal.
        generation_ms: Time spent generating (cold).
        features: (K, F) ψ, filled by the planner (θ-independent, so cached with the set).
    """

    goal: SegmentGoal
    q: torch.Tensor
    info: tuple[CandidateInfo, ...]
    reached: torch.Tensor
    generation_ms: float
    features: torch.Tensor | None = None

    def __len__(self) -> int:
        return int(self.q.shape[0])

    def started_at(self, index, start: np.ndarray | torch.Tensor) -> torch.Tensor:
        """Candidates ``q[index]`` (a copy) begun at the exact ``start`` (9,).

        The set's own start is replaced.

        A set is generated from its cache key's rounded start (10 µm / 10 µrad); every waypoint
        that holds that start's base (a segment that only moves the arm, the tuck before
        driving) or its arm pose (the base moving with the arm still) holds the exact one here.
        """
        held = self.__dict__.get("_held")
        if held is None:  # which waypoints hold the set's own start base / arm pose (fixed per set)
            q = self.q.numpy()
            own = q[0, 0]
            held = ((q[..., BASE] == own[BASE]).all(-1), (q[..., ARM] == own[ARM]).all(-1))
            self.__dict__["_held"] = held
        index = index.numpy() if isinstance(index, torch.Tensor) else index
        cand = self.q.numpy()[index].copy()
        exact = np.asarray(
            start.detach() if isinstance(start, torch.Tensor) else start, dtype=cand.dtype
        )
        cand[held[0][index], 0:3] = exact[BASE]
        cand[held[1][index], 3:8] = exact[ARM]
        cand[..., 0, :] = exact
        return torch.from_numpy(cand)
