"""Reading a trajectory's stops as a person would: where the robot stood and what its hand did.

A :class:`~coactive_torch.world.trajectory.Trajectory` carries no labels. Its
keyframes are where the robot stops to act, and what it did there is visible:

* ``stop``    - the arm is tucked (stowed or carrying): the robot only went somewhere;
* ``grasp``   - the gripper closes at the keyframe;
* ``release`` - the gripper opens at the keyframe;
* ``pour``    - the wrist is rolled over while holding;
* ``touch``   - the arm reaches out without opening or closing the gripper (a handle or switch).

The simulated users and the feedback decomposition read stops through this one
definition; the planner produces trajectories that follow it (tests check both).
"""

from __future__ import annotations

from dataclasses import dataclass

import numpy as np
import torch

from coactive_torch.memo import OwnedMemo, tensor_key
from coactive_torch.world.robot import ARM, CARRY_ARM, GRIPPER, STOW_ARM, RobotModel

GRIPPER_CLOSED_BELOW = 0.02
"""A gripper opening (m) below this counts as closed."""
GRIPPER_OPEN_ABOVE = 0.04
"""A gripper opening (m) above this counts as open."""
POUR_ROLL = 1.2
"""Wrist roll (rad) beyond which a holding gripper is pouring."""
TUCKED_TOLERANCE = 0.35
"""Joint-space distance (rad) to the stow or carry posture within which the arm counts as tucked."""

STOP_KINDS = ("stop", "grasp", "release", "pour", "touch")
ACTION_KIND = {
    "NAVIGATE": "stop",
    "PICK": "grasp",
    "PLACE": "release",
    "POUR": "pour",
    "OPEN": "touch",
    "CLOSE": "touch",
    "TURN_ON": "touch",
    "TURN_OFF": "touch",
}
"""The stop kind each action produces."""


@dataclass(frozen=True)
class Stop:
    """One keyframe as seen from outside.

    Attributes:
        index: Waypoint index of the keyframe.
        kind: One of :data:`STOP_KINDS`.
        base: (3,) base pose (x, y, yaw).
        gripper: (3,) gripper position in the world.
        holding: Whether the gripper is closed after the stop.
    """

    index: int
    kind: str
    base: np.ndarray
    gripper: np.ndarray
    holding: bool

    @property
    def point(self) -> np.ndarray:
        """Where the stop happened: base (x, y) for a ``stop``, the gripper (x, y, z) otherwise."""
        return self.base[:2] if self.kind == "stop" else self.gripper


def align_in_order(
    pair_cost: np.ndarray, gap_a: float, gap_b: float
) -> tuple[list[tuple[int, int]], list[int], list[int], float, list[float]]:
    """Order-preserving alignment of two sequences (Needleman–Wunsch with fixed gaps).

    Args:
        pair_cost: (n, m) cost of matching item ``i`` of the first sequence with item ``j``
            of the second.
        gap_a: Cost of leaving an item of the first sequence unmatched.
        gap_b: Cost of leaving an item of the second sequence unmatched.

    Returns:
        (pairs ``(i, j)`` in order, unmatched ``i``, unmatched ``j``, total cost, cost of each
        pair). Ties prefer a match, then skipping an item of the first sequence.
    """
    n, m = pair_cost.shape
    cost = np.zeros((n + 1, m + 1))
    back = np.zeros((n + 1, m + 1), dtype=np.int8)  # 0 match, 1 skip a[i], 2 skip b[j]
    cost[1:, 0] = np.arange(1, n + 1) * gap_a
    back[1:, 0] = 1
    cost[0, 1:] = np.arange(1, m + 1) * gap_b
    back[0, 1:] = 2
    for i in range(1, n + 1):
        for j in range(1, m + 1):
            opts = (
                cost[i - 1, j - 1] + pair_cost[i - 1, j - 1],
                cost[i - 1, j] + gap_a,
                cost[i, j - 1] + gap_b,
            )
            k = int(np.argmin(opts))
            cost[i, j], back[i, j] = opts[k], k
    pairs, only_a, only_b, pcs = [], [], [], []
    i, j = n, m
    while i > 0 or j > 0:
        b = back[i, j]
        if i > 0 and j > 0 and b == 0:
            pairs.append((i - 1, j - 1))
            pcs.append(float(pair_cost[i - 1, j - 1]))
            i, j = i - 1, j - 1
        elif i > 0 and (j == 0 or b == 1):
            only_a.append(i - 1)
            i -= 1
        else:
            only_b.append(j - 1)
            j -= 1
    return (
        list(reversed(pairs)),
        list(reversed(only_a)),
        list(reversed(only_b)),
        float(cost[n, m]),
        list(reversed(pcs)),
    )


_TUCKED_POSES = np.array([STOW_ARM, CARRY_ARM], dtype=np.float64)


def _tucked(arm: np.ndarray) -> bool:
    d = np.sqrt(((np.asarray(arm, dtype=np.float64) - _TUCKED_POSES) ** 2).sum(-1)).min()
    return bool(d < TUCKED_TOLERANCE)


def classify_stop(q_before: torch.Tensor | np.ndarray, q_at: torch.Tensor | np.ndarray) -> str:
    """The kind of a keyframe ``q_at`` (9,) reached from waypoint ``q_before`` (9,)."""
    before = q_before.detach().double().numpy() if isinstance(q_before, torch.Tensor) else q_before
    at = q_at.detach().double().numpy() if isinstance(q_at, torch.Tensor) else q_at
    return _classify(before, at)


def _classify(before: np.ndarray, at: np.ndarray) -> str:
    g0, g1 = float(before[GRIPPER]), float(at[GRIPPER])
    if g0 > GRIPPER_OPEN_ABOVE and g1 < GRIPPER_CLOSED_BELOW:
        return "grasp"
    if g0 < GRIPPER_CLOSED_BELOW and g1 > GRIPPER_OPEN_ABOVE:
        return "release"
    if g1 < GRIPPER_CLOSED_BELOW and abs(float(at[ARM][4])) > POUR_ROLL:
        return "pour"
    if _tucked(at[ARM]):
        return "stop"
    return "touch"


def read_stops(q: torch.Tensor, keyframes: tuple[int, ...], robot: RobotModel) -> list[Stop]:
    """Every keyframe of a trajectory ``q: (T, 9)`` as a :class:`Stop`."""
    q = q.detach()
    idx = list(keyframes)
    grip = _stop_grippers(q[idx].to(robot.dtype), robot)
    wanted = sorted(
        {*idx, *(max(k - 1, 0) for k in idx)}
    )  # the keyframes and the waypoints before them
    at_row = dict(zip(wanted, q[wanted].double().numpy(), strict=True))
    stops = []
    for n, k in enumerate(idx):
        at = at_row[k]
        stops.append(
            Stop(
                index=k,
                kind=_classify(at_row[max(k - 1, 0)], at),
                base=at[0:3].copy(),
                gripper=grip[n],
                holding=float(at[GRIPPER]) < GRIPPER_CLOSED_BELOW,
            )
        )
    return stops


_GRIPPERS = OwnedMemo(
    8192, name=f"{__name__}._GRIPPERS", key="the stop configurations (content) and the robot"
)
"""Gripper positions of stop configurations by content: users, the decomposition and the
regret read the stops of the same trajectories (and of edits that keep them) many times."""


def _stop_grippers(q_stops: torch.Tensor, robot: RobotModel) -> np.ndarray:
    """(K, 3) read-only gripper positions (FK) of ``q_stops: (K, 9)``, remembered by content."""

    def compute() -> np.ndarray:
        grip = robot.fk(q_stops).gripper.double().numpy()
        grip.flags.writeable = False  # shared by every caller with the same stops
        return grip

    return _GRIPPERS.get_or_compute((id(robot), tensor_key(q_stops)), robot, compute)
