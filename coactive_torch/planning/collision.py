"""State validity for the planners: the base against the grid, the arm against pybullet.

* **Base motion** (arm tucked): the footprint disc of radius ``FOOTPRINT_RADIUS`` must be
  free in the :class:`~coactive_torch.world.occupancy.OccupancyGrid` (cast from pybullet;
  ``tests/test_planning_collision.py`` re-checks returned waypoints in pybullet). While
  carrying, the gripper link sticks out of the disc: sample points on it must pass
  above everything under them (``height`` of the grid, the held object's own cells
  excluded).
* **Arm motion** (base still): ``PhysicsWorld.in_collision`` directly. Bodies whose
  bounding box lies beyond the arm's reach of the base cannot be touched and are
  skipped (the same verdict, ~4x fewer pybullet queries). While carrying, the gripper
  point must also stay above the surfaces under it (a proxy for the held object, which
  pybullet still shows where it was picked up): the grid rules out most points, the
  bodies' exact footprints decide near their edges (:func:`surface_above`).

Exemptions (bodies a configuration may touch), from :func:`exemptions`:

* the held object, always (pybullet keeps its body where it was picked up);
* the acted-on object of PICK / OPEN / CLOSE / TURN_ON / TURN_OFF (the gripper closes
  around it or presses its handle or switch) and the target of POUR;
* for PLACE(o, in, t): the container ``t`` and the items already inside it; for PICK(o)
  of an item inside a container: that container and the items inside it;
* leaving a stop, the exemptions of the action performed there (the arm starts where
  it acted).
"""

from __future__ import annotations

import math
from collections.abc import Callable, Sequence

import numpy as np
import pybullet as pb

from coactive_torch.memo import BoundedCache
from coactive_torch.planning.angles import wrap_angle
from coactive_torch.planning.geometry import SceneGeometry
from coactive_torch.world.domain import Action, SymbolicState
from coactive_torch.world.robot import FOOTPRINT_RADIUS, STOW_ARM
from coactive_torch.world.scene import Scene

_CARRY_X, _CARRY_Y, _CARRY_Z = (0.32, 0.36, 0.39), (-0.045, 0.0, 0.045), 0.88
CARRY_POINTS: tuple[tuple[float, float, float], ...] = tuple((x, y, _CARRY_Z) for x in _CARRY_X for y in _CARRY_Y)
"""Base-frame points (m) on and just beyond the underside of the gripper link (0.32-0.36 m ahead) in the carry posture."""
CARRY_MARGIN = 0.02
"""Vertical clearance (m) the protruding gripper link keeps above what it passes over."""
_CARRY_TOP = _CARRY_Z - CARRY_MARGIN
"""Height no carry point may have below it."""
_CARRY_ARRAY = np.asarray(CARRY_POINTS)
_CARRY_ARRAY.setflags(write=False)
_CARRY_REACH = float(np.hypot(_CARRY_ARRAY[:, 0], _CARRY_ARRAY[:, 1]).max())
"""Horizontal distance (m) of the farthest carry point from the base centre."""
ARM_MARGIN = 0.01
"""Clearance (m) arm motions keep from obstacles between their end poses (see ``make_arm_validity``)."""
ANCHOR_RADIUS = 0.25
"""Joint distance (rad, max over joints) from a motion's end poses within which contact-free is enough."""
GRIPPER_HEIGHT_TOLERANCE = 0.02
"""While carrying, the gripper point may dip this far (m) below the height of a surface it is over."""
SURFACE_EDGE = 0.01
"""A point within this distance (m) of a body's footprint edge is not over the body (see :func:`surface_above`)."""


def exemptions(scene: Scene, state: SymbolicState, action: Action | None) -> frozenset[str]:
    """Bodies the robot may touch while performing ``action`` from ``state`` (see module doc)."""
    out: set[str] = set()
    if state.holding is not None:
        out.add(state.holding)
    if action is None:
        return frozenset(out)

    def container_and_contents(c: str) -> set[str]:
        return {c} | {o for o, (rel, sup) in state.location.items() if rel == "in" and sup == c}

    n, a = action.name, action.args
    if n in ("PICK", "OPEN", "CLOSE", "TURN_ON", "TURN_OFF"):
        out.add(a[0])
    if n == "PICK":
        loc = state.location.get(a[0])
        if loc is not None and loc[0] == "in":
            out |= container_and_contents(loc[1])
    elif n == "PLACE":
        out.add(a[0])
        if a[1] == "in":
            out |= container_and_contents(a[2])
    elif n == "POUR":
        out |= {a[0], a[1]}
    return frozenset(o for o in out if scene.has(o))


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

    def __init__(self, geometry: SceneGeometry, *, carrying: bool, exempt: frozenset[str] = frozenset(),
                 radius: float = FOOTPRINT_RADIUS, inflate: float = 0.0, anchors: Sequence[np.ndarray] = ()) -> None:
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
        half = int(math.ceil(reach / grid.resolution)) + 1
        self.carry_free = geometry.height_window_below_rows(exempt, half, _CARRY_TOP) if carrying else None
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
        """``float(self._need(d))`` at one point (d: distance to the nearest anchor), in plain floats.

        numpy's scalar overhead was most of a state check; ``min(max(v, 0.0), 1.0)`` is
        ``np.clip(v, 0.0, 1.0)`` exactly (comparisons, no rounding), so the value is the same.
        """
        d = min(math.hypot(x - ax, y - ay) for ax, ay in self.anchor_pts)
        return self.radius + self.inflate * min(max((d - 0.6) / 0.6, 0.0), 1.0)

    def _carry_clear(self, x: float, y: float, yaw: float, i: int, j: int) -> bool:
        """Whether the carry posture's gripper-link points at pose (x, y, yaw) (base cell (i, j)) pass above what is under them."""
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
        """Whether every state of the motion (x1, y1) -> (x2, y2) passes, by one lookup at its midpoint (exact).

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
        if (min(fx1, fx2) < 1.0 or min(fy1, fy2) < 1.0
                or max(fx1, fx2) >= self.w - 1 or max(fy1, fy2) >= self.h - 1):
            return False
        c = self.sdf_rows[int(0.5 * (fy1 + fy2))][int(0.5 * (fx1 + fx2))]
        return c - (0.5 * length + self.cell_diagonal + 1e-6) > self.need_max

    def motion(self, x1: float, y1: float, a1: float, x2: float, y2: float, a2: float, step: float) -> bool:
        """Whether the straight SE(2) motion (heading the short way round) is valid every ``step`` m.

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
        n = max(1, int(math.ceil(max(length, 0.4 * abs(da)) / step)))
        rows, ox, oy, inv, h, w = self.sdf_rows, self.ox, self.oy, self.inv, self.h, self.w
        radius, inflate = self.radius, self.inflate
        if n > 64:
            # Most long motions fail, nearly always at a state this stride finds: a state off
            # the grid or within the bare footprint radius fails :meth:`many` too (its need
            # is at least the radius; the states and cells are computed alike), for ~1/5 of its cost.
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
            d = np.min(np.hypot(x[:, None] - self.anchors[:, 0], y[:, None] - self.anchors[:, 1]), axis=1)
            need = self._need(d)
        if not bool(np.all(c0 > need)):
            return False
        if self.heights is not None:
            close = c0 <= self.far_enough
            if close.any():
                xs, ys, yw = x[close], y[close], yaw[close]
                c, s = np.cos(yw)[:, None], np.sin(yw)[:, None]
                px, py, pz = self.points[:, 0], self.points[:, 1], self.points[:, 2]
                gj = np.floor((xs[:, None] + c * px - s * py - self.ox) * self.inv + 0.5).astype(np.int64)
                gi = np.floor((ys[:, None] + s * px + c * py - self.oy) * self.inv + 0.5).astype(np.int64)
                if gi.min() < 0 or gj.min() < 0 or gi.max() >= self.h or gj.max() >= self.w:
                    return False
                if bool(np.any(self.heights[gi, gj] > pz - CARRY_MARGIN)):
                    return False
        return True


def make_base_validity(geometry: SceneGeometry, **kwargs) -> BaseValidity:
    """A :class:`BaseValidity` (keyword arguments as its constructor's)."""
    return BaseValidity(geometry, **kwargs)


class FixedHits:
    """Whether the robot's still parts (base and mast) touch a non-exempt body, by base pose and exemptions.

    The base and mast depend on the base pose only, so their verdict is shared by the arm
    checkers of one query at the same base (several retries and goal options). Keys are
    (base x, y, yaw, exemptions); :meth:`hit` is the only method that fills it. Owned by the
    scene's planning workspace (``PlanningWorkspace.fixed_hits``), which hands it to every
    :func:`make_arm_validity` call and empties it in ``clear_caches``; it lives as long as
    that workspace (one per scene context).

    Args:
        size: Entries kept (least recently used dropped first).
    """

    def __init__(self, size: int) -> None:
        self._verdicts = BoundedCache(size)

    def hit(self, geometry: SceneGeometry, q: list[float], ignore: frozenset[str]) -> bool:
        """Whether the base and mast at whole-robot configuration ``q`` (its base part counts) touch a body not in ``ignore``.

        Computed on a miss with the robot put at ``q`` in pybullet.
        """
        key = (q[0], q[1], q[2], ignore)
        hit = self._verdicts.get(key)
        if hit is None:
            ph = geometry.physics
            robot, client = ph.robot, ph.client
            ph.set_configuration(q)
            far = geometry.far_bodies(q)
            near = [b for b, n in ph.body_names.items() if n not in ignore and n not in far]
            hit = any(
                pb.getClosestPoints(robot, b, 0.0, linkIndexA=link, physicsClientId=client)
                for b in near for link in geometry.fixed_links
            )
            self._verdicts.put(key, hit)
        return hit

    def clear(self) -> None:
        """Forget every verdict."""
        self._verdicts.clear()


def make_arm_validity(
    geometry: SceneGeometry,
    fixed_hits: FixedHits,
    base: Sequence[float],
    *,
    gripper: float,
    exempt: frozenset[str],
    carrying: bool,
    margin: float = 0.0,
    anchors: Sequence[np.ndarray] = (),
) -> Callable[[Sequence[float]], bool]:
    """``valid(arm)`` for arm angles (5,) with the base held at ``base`` (3,), checked in pybullet.

    With ``margin = 0`` the verdict is that of ``PhysicsWorld.in_collision(q,
    ignore=exempt)`` (tests compare the two on random configurations), computed ~8x
    faster: only the arm joints move between queries, the still base and mast are
    checked once, and pybullet's own broadphase (``getOverlappingObjects`` on the moving
    links' bounding boxes) picks the bodies that get an exact ``getClosestPoints`` query.
    Verdicts are remembered per configuration for the checker's lifetime. Between its
    queries the checker leaves the robot where it put it; ``PhysicsWorld.pose_version``
    tells it whether anything moved the robot since (then it puts the base back first).

    Args:
        geometry: The scene's grid, height maps and pybullet tables.
        fixed_hits: The scene's shared verdicts on the base and mast (see :class:`FixedHits`).
        margin: Clearance (m) demanded from the arm links, except within
            :data:`ANCHOR_RADIUS` (rad) of an ``anchors`` configuration: motions then
            keep a little room between their checked states, while a goal pose may
            touch what it must (a grasp next to the table top).
        anchors: (5,) arm configurations near which only contact counts.

    ``valid.exact(arm)`` applies the test without the margin.
    """
    ph = geometry.physics
    robot, client = ph.robot, ph.client
    names = ph.body_names
    ignore = set(exempt)
    q = [float(base[0]), float(base[1]), float(base[2]), *STOW_ARM, float(gripper)]
    fixed_hit = fixed_hits.hit(geometry, q, frozenset(ignore))
    heights = geometry.masked_height(exempt) if carrying else None
    heights_max = geometry.height_max_rows(exempt) if carrying else None
    grid = geometry.grid
    move, closest, aabb, overlap = ph.move_joints, pb.getClosestPoints, pb.getAABB, pb.getOverlappingObjects
    link_state = pb.getLinkState
    arm_joints = list(geometry.joint_indices[3:8])
    moving = geometry.moving_links
    gripper_link = geometry.joint_indices[-1]
    # Scene bodies that count (the robot and exempt bodies never do).
    checked = frozenset(bid for bid, n in names.items() if n not in ignore)
    body_boxes = geometry.aabb_floats
    anchor_list = [tuple(float(v) for v in a) for a in anchors]
    three = len(moving) == 3
    m0, m1, m2 = moving if three else (None, None, None)
    # Verdicts by (arm angles, margin applied): OMPL asks for some states more than once (the
    # end poses, states shared by motions); the world is fixed while this checker lives.
    verdicts: dict[tuple, bool] = {}
    # The physics world's pose version right after this checker's last move (-1: none yet).
    placed = -1

    def valid(arm: Sequence[float], exact: bool = False) -> bool:
        if fixed_hit:
            return False
        a0, a1, a2, a3, a4 = arm
        m = 0.0 if exact else margin
        if m > 0.0:
            r = ANCHOR_RADIUS
            for a in anchor_list:
                if (-r < a[0] - a0 < r and -r < a[1] - a1 < r and -r < a[2] - a2 < r
                        and -r < a[3] - a3 < r and -r < a[4] - a4 < r):
                    m = 0.0
                    break
        key = (a0, a1, a2, a3, a4, m)
        hit = verdicts.get(key)
        if hit is not None:
            return hit
        ok = _check(a0, a1, a2, a3, a4, m)
        verdicts[key] = ok
        return ok

    def _check(a0: float, a1: float, a2: float, a3: float, a4: float, m: float) -> bool:
        nonlocal placed
        if ph.pose_version != placed:  # not where this checker left it: put the base back
            ph.set_configuration(q)
        placed = move(arm_joints, [[a0], [a1], [a2], [a3], [a4]])
        e = 0.01 + m
        if three:  # the usual arm: unpacked, ~1 µs cheaper than the list and zips below
            boxes = (aabb(robot, m0, physicsClientId=client), aabb(robot, m1, physicsClientId=client),
                     aabb(robot, m2, physicsClientId=client))
            (l0, h0), (l1, h1), (l2, h2) = boxes
            lo = [min(l0[0], l1[0], l2[0]) - e, min(l0[1], l1[1], l2[1]) - e, min(l0[2], l1[2], l2[2]) - e]
            hi = [max(h0[0], h1[0], h2[0]) + e, max(h0[1], h1[1], h2[1]) + e, max(h0[2], h1[2], h2[2]) + e]
        else:
            boxes = [aabb(robot, link, physicsClientId=client) for link in moving]
            lows, highs = zip(*boxes, strict=True)
            lo = [min(v) - e for v in zip(*lows, strict=True)]
            hi = [max(v) + e for v in zip(*highs, strict=True)]
        seen = set()
        for body, _ in overlap(lo, hi, physicsClientId=client) or ():
            if body == robot or body in seen or body not in checked:  # mostly the robot's own links
                continue
            seen.add(body)
            # Exact query per moving link whose box reaches the body's box (usually one).
            blo, bhi = body_boxes[body]
            for link, (a, b) in zip(moving, boxes, strict=True):
                if (a[0] - e <= bhi[0] and b[0] + e >= blo[0] and a[1] - e <= bhi[1] and b[1] + e >= blo[1]
                        and a[2] - e <= bhi[2] and b[2] + e >= blo[2]
                        and closest(robot, body, m, linkIndexA=link, physicsClientId=client)):
                    return False
        if heights is not None:
            # move_joints above already ran forward kinematics: recomputing it
            # gives bit-identical poses (checked on 20000 random configurations) for ~0.3 µs more.
            g = link_state(robot, gripper_link, physicsClientId=client)[4]
            z = g[2] + GRIPPER_HEIGHT_TOLERANCE
            idx = _grid_index(grid, g[0], g[1])
            if idx is None or (heights_max[idx[0]][idx[1]] > z and surface_above(geometry, heights, g[0], g[1], z)):
                return False
        return True

    valid.exact = lambda arm: valid(arm, True)  # type: ignore[attr-defined]
    return valid


def surface_above(geometry: SceneGeometry, heights: np.ndarray, x: float, y: float, z: float) -> bool:
    """Whether something stands higher than ``z`` under the point (x, y) (``heights``: a masked height map).

    The grid answers where it is unambiguous: nothing higher than ``z`` among the 3x3
    cells around the point. Near a high cell the bodies of those cells decide with their
    exact footprints (pybullet's boxes and cylinders): the point must lie more than
    :data:`SURFACE_EDGE` inside one. A nearest-cell lookup alone is off by up to half a
    cell, which at an approach pose - where the carry posture holds the gripper right
    at the furniture's face - would put the gripper over a counter it is in front of.
    """
    grid = geometry.grid
    idx = _grid_index(grid, x, y)
    if idx is None:
        return True
    i, j = idx
    i0, j0 = max(i - 1, 0), max(j - 1, 0)
    block = heights[i0 : i + 2, j0 : j + 2]
    high = block > z
    if not high.any():
        return False
    feet = geometry.footprints
    for bid in set(grid.body[i0 : i + 2, j0 : j + 2][high].tolist()):
        f = feet.get(bid)
        if f is None:  # outside the room
            x0, x1, y0, y1 = geometry.scene.bounds
            if not (x0 + SURFACE_EDGE < x < x1 - SURFACE_EDGE and y0 + SURFACE_EDGE < y < y1 - SURFACE_EDGE):
                return True
        elif f[0] == "box":
            _, cx, cy, c, s, hx, hy = f
            dx, dy = x - cx, y - cy
            if abs(c * dx + s * dy) < hx - SURFACE_EDGE and abs(-s * dx + c * dy) < hy - SURFACE_EDGE:
                return True
        elif math.hypot(x - f[1], y - f[2]) < f[3] - SURFACE_EDGE:
            return True
    return False

