"""Validity of base poses and motions (arm tucked or carrying), from the occupancy grid.

The footprint disc of radius ``FOOTPRINT_RADIUS`` must be free in the
:class:`~coactive_torch.world.occupancy.OccupancyGrid` (cast from pybullet;
``tests/test_planning_collision.py`` re-checks returned waypoints in pybullet). While
carrying, the gripper link sticks out of the disc: sample points on it must pass above
everything under them (``height`` of the grid, the held object's own cells excluded).
The bodies a state may touch come from :mod:`.exemptions`; the arm against pybullet is
:mod:`.arm`.
"""

from __future__ import annotations

import math
from collections.abc import Sequence

import numpy as np

from coactive_torch.planning.angles import wrap_angle
from coactive_torch.planning.validity.geometry import SceneGeometry
from coactive_torch.world.robot import FOOTPRINT_RADIUS

_CARRY_X, _CARRY_Y, _CARRY_Z = (0.32, 0.36, 0.39), (-0.045, 0.0, 0.045), 0.88
CARRY_POINTS: tuple[tuple[float, float, float], ...] = tuple(
    (x, y, _CARRY_Z) for x in _CARRY_X for y in _CARRY_Y
)
"""Base-frame points (m) on and just beyond the underside of the gripper link.

In the carry posture, 0.32-0.36 m ahead.
"""
CARRY_MARGIN = 0.02
"""Vertical clearance (m) the protruding gripper link keeps above what it passes over."""
_CARRY_TOP = _CARRY_Z - CARRY_MARGIN
"""Height no carry point may have below it."""
_CARRY_ARRAY = np.asarray(CARRY_POINTS)
_CARRY_ARRAY.setflags(write=False)
_CARRY_REACH = float(np.hypot(_CARRY_ARRAY[:, 0], _CARRY_ARRAY[:, 1]).max())
"""Horizontal distance (m) of the farthest carry point from the base centre."""


def _grid_index(grid, x: float, y: float) -> tuple[int, int] | None:
    fx = (x - grid.origin[0]) / grid.resolution + 0.5
    fy = (y - grid.origin[1]) / grid.resolution + 0.5
    if fx < 0.0 or fy < 0.0:
        return None
    i, j = int(fy), int(fx)
    h, w = grid.sdf.shape
    if i >= h or j >= w:
        return None
    return i, j


class BaseValidity:
    """Validity of base poses (x, y, yaw) with the arm tucked (or carrying), from the grid.

    Callable on one pose (OMPL's state checker) and vectorised over many (:meth:`many`,
    OMPL's motion checker): both apply the same test.

    Args:
        geometry: The scene's grid and height maps.
        carrying: Check the protruding gripper link of the carry posture too.
        exempt: Bodies whose cells the gripper link may pass over (the held object).
        radius: Footprint radius (m).
        inflate: Extra clearance (m) demanded away from ``anchors`` (the "wide berth"
            candidate generator: it keeps a larger distance from furniture and people
            where the room allows, fading to none within 0.6 m of start and goal).
        anchors: (2,) points (start, goal) near which ``inflate`` fades out.
    """

    def __init__(
        self,
        geometry: SceneGeometry,
        *,
        carrying: bool,
        exempt: frozenset[str] = frozenset(),
        radius: float = FOOTPRINT_RADIUS,
        inflate: float = 0.0,
        anchors: Sequence[np.ndarray] = (),
    ) -> None:
        grid = geometry.grid
        self.sdf = grid.sdf
        self.sdf_rows = geometry.sdf_rows  # nested lists: faster scalar lookups than numpy indexing
        self.ox, self.oy = grid.origin
        self.inv = 1.0 / grid.resolution
        self.h, self.w = grid.sdf.shape
        self.radius = radius
        self.inflate = inflate
        self.heights = geometry.masked_height(exempt) if carrying else None
        self.height_rows = geometry.height_rows(exempt) if carrying else None
        self.points = _CARRY_ARRAY
        reach = _CARRY_REACH
        # Beyond this clearance at the base centre nothing is within the gripper link's reach.
        self.far_enough = reach + grid.resolution
        # Base cells from which every cell a carry point can fall in (any heading) is low
        # enough: the carry test passes there without looking at the points. A point's
        # cell index is within ceil(reach / resolution) of the base cell's, +1 for rounding.
        half = math.ceil(reach / grid.resolution) + 1
        self.carry_free = (
            geometry.height_window_below_rows(exempt, half, _CARRY_TOP) if carrying else None
        )
        self.anchors = np.asarray([np.asarray(a, dtype=float)[:2] for a in anchors]).reshape(-1, 2)
        self.anchor_pts = [(float(a[0]), float(a[1])) for a in self.anchors]
        # For ``_clear_around``: the largest need of any state (the inflated need is at most
        # radius + inflate), raised to where a carrying state gets its carry test.
        self.need_max = radius + inflate if inflate > 0.0 and len(self.anchors) else radius
        if carrying:
            self.need_max = max(self.need_max, self.far_enough)
        self.cell_diagonal = math.sqrt(2.0) * grid.resolution

    def _need(self, d: np.ndarray | float):
        return self.radius + self.inflate * np.clip((d - 0.6) / 0.6, 0.0, 1.0)

    def _need_at(self, x: float, y: float) -> float:
        """``float(self._need(d))`` at one point (d: distance to the nearest anchor).

        Computed in plain floats.

        numpy's scalar overhead was most of a state check; ``min(max(v, 0.0), 1.0)`` is
        ``np.clip(v, 0.0, 1.0)`` exactly (comparisons, no rounding), so the value is the same.
        """
        d = min(math.hypot(x - ax, y - ay) for ax, ay in self.anchor_pts)
        return self.radius + self.inflate * min(max((d - 0.6) / 0.6, 0.0), 1.0)

    def _carry_clear(self, x: float, y: float, yaw: float, i: int, j: int) -> bool:
        """Whether the carry posture's gripper-link points pass above what is under them.

        The base is at pose (x, y, yaw), in base cell (i, j).
        """
        if self.carry_free[i][j]:
            return True
        rows = self.height_rows
        c, s = math.cos(yaw), math.sin(yaw)
        ox, oy, inv, h, w = self.ox, self.oy, self.inv, self.h, self.w
        for px in _CARRY_X:
            # The same sums as x + c * px - s * py (left to right), with the products shared.
            xa, ya = x + c * px, y + s * px
            for py in _CARRY_Y:
                gj = int((xa - s * py - ox) * inv + 0.5)
                gi = int((ya + c * py - oy) * inv + 0.5)
                if gi < 0 or gj < 0 or gi >= h or gj >= w or rows[gi][gj] > _CARRY_TOP:
                    return False
        return True

    def __call__(self, x: float, y: float, yaw: float) -> bool:
        """Whether the base pose (x, y, yaw) is valid."""
        fx = (x - self.ox) * self.inv + 0.5
        fy = (y - self.oy) * self.inv + 0.5
        if fx < 0.0 or fy < 0.0:
            return False
        j, i = int(fx), int(fy)
        if i >= self.h or j >= self.w:
            return False
        need = self._need_at(x, y) if self.inflate > 0.0 and self.anchor_pts else self.radius
        c0 = self.sdf_rows[i][j]
        if c0 <= need:
            return False
        if self.height_rows is not None and c0 <= self.far_enough:
            return self._carry_clear(x, y, yaw, i, j)
        return True

    def _clear_around(self, x1: float, y1: float, x2: float, y2: float, length: float) -> bool:
        """Whether every state of the motion (x1, y1) -> (x2, y2) passes.

        Decided by one lookup at its midpoint (exact).

        The SDF is a Euclidean distance transform of the occupied cells (minus half a cell),
        so for a free cell ``sdf(b) >= sdf(a) - |a - b|`` (cell centres). Every checked state
        lies on the segment, within ``length / 2`` of the midpoint; with both state and
        midpoint up to half a cell diagonal from their cell centres, a midpoint clearance
        that exceeds the largest footprint need (and, while carrying, the distance below
        which the gripper link is checked) by that much means no state can fail. Both ends
        must lie a cell inside the grid, so no state falls off it. ``False`` = not decided.
        """
        ox, oy, inv = self.ox, self.oy, self.inv
        fx1, fy1 = (x1 - ox) * inv + 0.5, (y1 - oy) * inv + 0.5
        fx2, fy2 = (x2 - ox) * inv + 0.5, (y2 - oy) * inv + 0.5
        if (
            min(fx1, fx2) < 1.0
            or min(fy1, fy2) < 1.0
            or max(fx1, fx2) >= self.w - 1
            or max(fy1, fy2) >= self.h - 1
        ):
            return False
        c = self.sdf_rows[int(0.5 * (fy1 + fy2))][int(0.5 * (fx1 + fx2))]
        return c - (0.5 * length + self.cell_diagonal + 1e-6) > self.need_max

    def motion(
        self, x1: float, y1: float, a1: float, x2: float, y2: float, a2: float, step: float
    ) -> bool:
        """Whether the straight SE(2) motion is valid every ``step`` m.

        The heading turns the short way round.

        The states are those of OMPL's discrete motion validator (the end state
        included, the start assumed valid); the number of states also covers the sweep
        of the protruding gripper link when the heading turns. Pure Python for short
        motions (numpy's call overhead dominates there), :meth:`many` for long ones.
        """
        dx, dy = x2 - x1, y2 - y1
        length = math.hypot(dx, dy)
        if self._clear_around(x1, y1, x2, y2, length):
            return True
        da = wrap_angle(a2 - a1)
        n = max(1, math.ceil(max(length, 0.4 * abs(da)) / step))
        rows, ox, oy, inv, h, w = self.sdf_rows, self.ox, self.oy, self.inv, self.h, self.w
        radius, inflate = self.radius, self.inflate
        if n > 64:
            # Most long motions fail, nearly always at a state this stride finds: a state off
            # the grid or within the bare footprint radius fails :meth:`many` too (its need
            # is at least the radius; the states and cells are computed alike), for ~1/5 of its
            # cost.
            for k in range(n, 0, -8):
                f = k / n
                fx = (x1 + f * dx - ox) * inv + 0.5
                fy = (y1 + f * dy - oy) * inv + 0.5
                if fx < 0.0 or fy < 0.0:
                    return False
                j, i = int(fx), int(fy)
                if i >= h or j >= w or rows[i][j] <= radius:
                    return False
            f = np.arange(1, n + 1) / n
            return self.many(x1 + f * dx, y1 + f * dy, a1 + f * da)
        anchor_pts = self.anchor_pts
        inflating = inflate > 0.0 and bool(anchor_pts)
        carry = self.height_rows is not None
        far = self.far_enough
        close: list[tuple[float, float, int, int]] = []
        for k in range(n, 0, -1):
            f = k / n
            x = x1 + f * dx
            y = y1 + f * dy
            fx = (x - ox) * inv + 0.5
            fy = (y - oy) * inv + 0.5
            if fx < 0.0 or fy < 0.0:
                return False
            j, i = int(fx), int(fy)
            if i >= h or j >= w:
                return False
            c0 = rows[i][j]
            need = radius
            if inflating:
                d2 = min((x - ax) * (x - ax) + (y - ay) * (y - ay) for ax, ay in anchor_pts)
                if d2 > 0.36:
                    need = radius + inflate * min((math.sqrt(d2) - 0.6) / 0.6, 1.0)
            if c0 <= need:
                return False
            if carry and c0 <= far:
                close.append((f, c0, i, j))
        # The states near something get the carry test of ``__call__`` (its grid lookups passed
        # above with the same x, y; only its footprint need, computed with hypot, may differ).
        for f, c0, i, j in close:
            x, y = x1 + f * dx, y1 + f * dy
            if inflating and c0 <= self._need_at(x, y):
                return False
            if not self._carry_clear(x, y, a1 + f * da, i, j):
                return False
        return True

    def many(self, x: np.ndarray, y: np.ndarray, yaw: np.ndarray) -> bool:
        """Whether every pose (x[i], y[i], yaw[i]) is valid (the same test, vectorised)."""
        fx = (x - self.ox) * self.inv + 0.5
        fy = (y - self.oy) * self.inv + 0.5
        if fx.min() < 0.0 or fy.min() < 0.0:
            return False
        j, i = fx.astype(np.int64), fy.astype(np.int64)
        if i.max() >= self.h or j.max() >= self.w:
            return False
        c0 = self.sdf[i, j]
        need = self.radius
        if self.inflate > 0.0 and len(self.anchors):
            d = np.min(
                np.hypot(x[:, None] - self.anchors[:, 0], y[:, None] - self.anchors[:, 1]), axis=1
            )
            need = self._need(d)
        if not bool(np.all(c0 > need)):
            return False
        if self.heights is not None:
            close = c0 <= self.far_enough
            if close.any():
                xs, ys, yw = x[close], y[close], yaw[close]
                c, s = np.cos(yw)[:, None], np.sin(yw)[:, None]
                px, py, pz = self.points[:, 0], self.points[:, 1], self.points[:, 2]
                gj = np.floor((xs[:, None] + c * px - s * py - self.ox) * self.inv + 0.5).astype(
                    np.int64
                )
                gi = np.floor((ys[:, None] + s * px + c * py - self.oy) * self.inv + 0.5).astype(
                    np.int64
                )
                if gi.min() < 0 or gj.min() < 0 or gi.max() >= self.h or gj.max() >= self.w:
                    return False
                if bool(np.any(self.heights[gi, gj] > pz - CARRY_MARGIN)):
                    return False
        return True


def make_base_validity(geometry: SceneGeometry, **kwargs) -> BaseValidity:
    """A :class:`BaseValidity` (keyword arguments as its constructor's)."""
    return BaseValidity(geometry, **kwargs)
