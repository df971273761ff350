"""How far apart two behaviours are: the distance the consistency check uses.

D(τ_a, τ_b) aligns the two trajectories' stops in order (as a person compares where the
robot went and what it did there): a matched pair costs the distance between the stops'
points (base (x, y) for plain stops, gripper (x, y, z) otherwise; capped at
``DIST_CAP``) plus ``KIND_MISMATCH`` if they did different things; an unmatched stop
costs ``GAP``. A small path term — the mean distance between the base paths, resampled
to the same length — breaks ties between trajectories whose stops agree.
"""

from __future__ import annotations

import numpy as np
import torch

from coactive_torch.world.robot import RobotModel
from coactive_torch.world.stops import Stop, align_in_order, read_stops
from coactive_torch.world.trajectory import Trajectory

DIST_CAP = 2.0
KIND_MISMATCH = 1.0
GAP = 1.5
PATH_WEIGHT = 0.2


def stop_distance(a: Stop, b: Stop) -> float:
    """Cost of matching stop ``a`` with stop ``b``."""
    if a.kind == "stop" and b.kind == "stop":
        d = float(np.linalg.norm(a.base[:2] - b.base[:2]))
    else:
        d = float(np.linalg.norm(a.gripper - b.gripper))
    return min(d, DIST_CAP) + (0.0 if a.kind == b.kind else KIND_MISMATCH)


def align_stops(
    a: list[Stop], b: list[Stop]
) -> tuple[list[tuple[int, int]], list[int], list[int], float]:
    """Order-preserving alignment: (pairs, unmatched in a, unmatched in b, total cost)."""
    pair = np.zeros((len(a), len(b)))
    for i, sa in enumerate(a):
        for j, sb in enumerate(b):
            pair[i, j] = stop_distance(sa, sb)
    pairs, only_a, only_b, cost, _ = align_in_order(pair, GAP, GAP)
    return pairs, only_a, only_b, cost


def resampled_base_path(trajectory: Trajectory, n: int = 32) -> torch.Tensor:
    """(n, 2) base positions at evenly spaced fractions of the waypoint sequence."""
    return resampled_xy(trajectory.q, n)


def resampled_xy(q: torch.Tensor, n: int) -> torch.Tensor:
    """(..., n, 2) base positions of waypoints ``q: (..., T, 9)``.

    Taken at evenly spaced fractions of their index.
    """
    xy = q[..., 0:2].detach().double()
    t_len = xy.shape[-2]
    if t_len == 1:
        return xy.expand(*xy.shape[:-2], n, 2)
    t = torch.linspace(0, t_len - 1, n, dtype=torch.float64)
    i0 = t.floor().long().clamp(max=t_len - 2)
    w = (t - i0)[:, None]
    return xy[..., i0, :] * (1 - w) + xy[..., i0 + 1, :] * w


def behaviour_distance(a: Trajectory, b: Trajectory, robot: RobotModel) -> float:
    """D(a, b) >= 0; 0 for identical trajectories."""
    sa = read_stops(a.q, a.keyframes, robot)
    sb = read_stops(b.q, b.keyframes, robot)
    _, _, _, stop_cost = align_stops(sa, sb)
    path = float((resampled_base_path(a) - resampled_base_path(b)).norm(dim=-1).mean())
    return stop_cost + PATH_WEIGHT * path


EDIT_MOVED = 0.12
"""A matched stop displaced more than this (m), or of another kind, counts as edited."""
DELETED_RADIUS = 0.5
"""A stop within this distance (m) of one the user removed still counts as that stop."""


def edited_stops(shown: list[Stop], corrected: list[Stop]) -> tuple[list[int], list[Stop]]:
    """(indices of ȳ's stops the user moved, changed or added; stops of y the user removed)."""
    pairs, only_shown, only_corr, _ = align_stops(shown, corrected)
    edited = list(only_corr)
    for i, j in pairs:
        if shown[i].kind != corrected[j].kind or stop_distance(shown[i], corrected[j]) > EDIT_MOVED:
            edited.append(j)
    return sorted(edited), [shown[i] for i in only_shown]


def edit_distance_to(
    candidate: Trajectory,
    corrected: list[Stop],
    edited: list[int],
    removed: list[Stop],
    robot: RobotModel,
) -> float:
    """How far ``candidate`` is from doing what the user's edits show.

    ``candidate``'s stops are aligned in order with the corrected stops; each edited
    corrected stop costs its matched pair's distance (or ``GAP`` if unmatched), and each
    removed stop costs 1 if ``candidate`` still stops within :data:`DELETED_RADIUS` of it
    doing the same thing. This is the distance the consistency check uses: a correction
    changes one or two things and the rest of the corrected trajectory is just the old
    behaviour, so only the changes are evidence.
    """
    stops = read_stops(candidate.q, candidate.keyframes, robot)
    pairs, _, _, _ = align_stops(stops, corrected)
    matched = {j: i for i, j in pairs}
    total = 0.0
    for j in edited:
        total += stop_distance(stops[matched[j]], corrected[j]) if j in matched else GAP
    for d in removed:
        if any(
            t.kind == d.kind and float(np.linalg.norm(t.point - d.point)) < DELETED_RADIUS
            for t in stops
        ):
            total += 1.0
    return total
