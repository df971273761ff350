"""A deterministic base path along the occupancy grid, for when sampling misses a narrow passage.

RRT-family planners find a gap the footprint barely fits through only by luck (the
corridor behind living_room_01's sofa is one cell wide at the footprint radius: a
plain RRTConnect solve needs ~3000 iterations there, the budget is 150). The grid
already knows the way: the free-space components the goal check uses are the
4-connected cells where the footprint fits, and a step between 4-neighbouring cell
centres is a valid motion for the stowed base. So when OMPL's solve fails, the
segment takes the shortest route over those cells (Dijkstra, mildly preferring
clearance), shortened greedily wherever the straight motion is valid (checked with the
same motion test OMPL uses). While carrying, the robot turns on the spot between legs
and drives each leg heading along it - or, where that puts the protruding gripper over
something, at another heading (the base is holonomic); each turn and leg is checked with
the carry test too (the route fails if none is valid; the caller then tries one long
RRTConnect solve).
"""

from __future__ import annotations

import math

import numpy as np
from scipy.sparse import coo_matrix
from scipy.sparse.csgraph import dijkstra

from coactive_torch.planning.angles import wrap_angle
from coactive_torch.planning.validity.base import BaseValidity
from coactive_torch.world.occupancy import OccupancyGrid
from coactive_torch.world.robot import FOOTPRINT_RADIUS

CLEARANCE_PREFERENCE = 2.0
"""Extra cost per metre (relative) of stepping through a cell.

Applies to a cell with no clearance beyond the footprint.
"""
CLEARANCE_SCALE = 0.15
"""Clearance (m) beyond the footprint above which a cell costs its length only."""


class RouteGraph:
    """The 4-connected graph of grid cells the footprint fits in (built once per scene).

    Args:
        grid: The planner's occupancy grid of the scene.
    """

    def __init__(self, grid: OccupancyGrid) -> None:
        g = grid
        free = g.sdf > FOOTPRINT_RADIUS
        self.shape = free.shape
        self.index = np.full(free.shape, -1, dtype=np.int64)
        cells = np.argwhere(free)
        self.index[free] = np.arange(len(cells))
        self.xy = np.column_stack(
            [g.origin[0] + cells[:, 1] * g.resolution, g.origin[1] + cells[:, 0] * g.resolution]
        )
        clear = np.clip((g.sdf - FOOTPRINT_RADIUS) / CLEARANCE_SCALE, 0.0, 1.0)
        cost = g.resolution * (1.0 + CLEARANCE_PREFERENCE * (1.0 - clear))
        rows, cols, w = [], [], []
        for di, dj in ((0, 1), (1, 0)):
            a = free[: free.shape[0] - di, : free.shape[1] - dj] & free[di:, dj:]
            ia, ja = np.nonzero(a)
            rows.append(self.index[ia, ja])
            cols.append(self.index[ia + di, ja + dj])
            w.append(0.5 * (cost[ia, ja] + cost[ia + di, ja + dj]))
        n = len(cells)
        self.matrix = coo_matrix(
            (np.concatenate(w), (np.concatenate(rows), np.concatenate(cols))), shape=(n, n)
        ).tocsr()
        self.origin = g.origin
        self.resolution = g.resolution

    def node(self, x: float, y: float) -> int:
        """Node of the cell nearest (x, y) (-1 if the footprint does not fit there)."""
        i = int((y - self.origin[1]) / self.resolution + 0.5)
        j = int((x - self.origin[0]) / self.resolution + 0.5)
        if 0 <= i < self.shape[0] and 0 <= j < self.shape[1]:
            return int(self.index[i, j])
        return -1

    def cells_between(self, a: np.ndarray, b: np.ndarray) -> np.ndarray | None:
        """(N, 2) cell centres of the cheapest route from the cell of ``a`` to that of ``b``.

        None if none.
        """
        s, t = self.node(float(a[0]), float(a[1])), self.node(float(b[0]), float(b[1]))
        if s < 0 or t < 0:
            return None
        dist, pred = dijkstra(self.matrix, directed=False, indices=s, return_predecessors=True)
        if not np.isfinite(dist[t]):
            return None
        chain = [t]
        while chain[-1] != s:
            chain.append(int(pred[chain[-1]]))
        return self.xy[chain[::-1]]


def _heading(a: np.ndarray, b: np.ndarray, default: float) -> float:
    d = b - a
    return math.atan2(float(d[1]), float(d[0])) if float(np.hypot(*d)) > 1e-9 else default


def grid_route(
    graph: RouteGraph, valid: BaseValidity, start: np.ndarray, goal: np.ndarray, step: float
) -> np.ndarray | None:
    """A valid SE(2) path (N, 3) from ``start`` to ``goal`` along the grid, or None.

    Args:
        graph: The scene's route graph (``PlanningWorkspace.route_graph``).
        valid: The base validity of the segment (carrying or not).
        start: (3,) start pose (valid).
        goal: (3,) goal pose (valid).
        step: Motion-check step (m), as OMPL's.
    """
    cells = graph.cells_between(start[:2], goal[:2])
    if cells is None:
        return None
    pts = np.concatenate(
        [np.asarray(start[:2], dtype=float)[None], cells, np.asarray(goal[:2], dtype=float)[None]]
    )
    carrying = valid.height_rows is not None
    last = len(pts) - 1
    goal_yaw = float(goal[2])

    def leg(i: int, k: int, yaw_in: float, more: bool) -> float | None:
        """A heading the leg pts[i] -> pts[k] can be driven at (turning on the spot first).

        Or None.
        """
        a, b = pts[i], pts[k]
        if not carrying:
            return yaw_in if valid.motion(a[0], a[1], 0.0, b[0], b[1], 0.0, step) else None
        along = _heading(a, b, yaw_in)
        # The base is holonomic: if heading along the leg puts the gripper over something, another
        # heading may not (``more``: try the sideways and backwards ones too). The last leg must
        # also be able to turn to the goal heading at its end (arriving at it is best).
        headings: tuple[float, ...] = (along, yaw_in)
        if more:
            headings += (goal_yaw, along + math.pi / 2, along - math.pi / 2, along + math.pi)
        if k == last:
            headings = (goal_yaw, *headings)
        for h in headings:
            if (
                valid.motion(a[0], a[1], yaw_in, a[0], a[1], h, step)
                and valid.motion(a[0], a[1], h, b[0], b[1], h, step)
                and (k < last or valid.motion(b[0], b[1], h, b[0], b[1], goal_yaw, step))
            ):
                return h
        return None

    states = [np.asarray(start, dtype=float)]
    yaw = float(start[2])
    i = 0
    while i < last:
        # The next route point must be reachable (at the usual headings, else at any of them) ...
        more = leg(i, i + 1, yaw, False) is None
        if more and leg(i, i + 1, yaw, True) is None:
            return None
        # ... then gallop for the farthest one a straight leg reaches, and bisect beyond it.
        good, fail, span = i + 1, None, 2
        while good < last:
            k = min(i + span, last)
            if leg(i, k, yaw, more) is None:
                fail = k
                break
            good, span = k, 2 * span
        if fail is not None and fail > good + 1:
            lo, hi = good, fail
            while hi - lo > 1:
                mid = (lo + hi) // 2
                if leg(i, mid, yaw, more) is not None:
                    lo = mid
                else:
                    hi = mid
            good = lo
        h = leg(i, good, yaw, more)
        if carrying:
            if abs(wrap_angle(h - yaw)) > 1e-6:
                states.append(np.array([pts[i][0], pts[i][1], h]))
            yaw = h
        states.append(np.array([pts[good][0], pts[good][1], yaw]))
        i = good
    end = np.asarray(goal, dtype=float)
    if carrying and abs(wrap_angle(goal_yaw - yaw)) > 1e-6:
        states.append(end.copy())
    states[-1] = end.copy()
    return np.asarray(states)
