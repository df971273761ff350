"""Validity of arm poses with the base still, checked in pybullet.

``PhysicsWorld.in_collision`` directly, made fast (see :func:`make_arm_validity`). Bodies
whose bounding box lies beyond the arm's reach of the base cannot be touched and are
skipped (the same verdict, ~4x fewer pybullet queries). While carrying, the gripper point
must also stay above the surfaces under it (a proxy for the held object, which pybullet
still shows where it was picked up): the grid rules out most points, the bodies' exact
footprints decide near their edges (:func:`surface_above`). The bodies a pose may touch
come from :mod:`.exemptions`.
"""

from __future__ import annotations

import math
from collections.abc import Callable, Sequence

import numpy as np
import pybullet as pb

from coactive_torch.memo import BoundedCache
from coactive_torch.planning.validity.base import _grid_index
from coactive_torch.planning.validity.geometry import SceneGeometry
from coactive_torch.world.robot import STOW_ARM

ARM_MARGIN = 0.01
"""Clearance (m) arm motions keep from obstacles between their end poses.

See ``make_arm_validity``.
"""
ANCHOR_RADIUS = 0.25
"""Joint distance (rad, max over joints) from a motion's end poses.

Within it, contact-free is enough.
"""
GRIPPER_HEIGHT_TOLERANCE = 0.02
"""While carrying, the gripper point may dip this far (m) below a surface's height.

The surface is the one the point is over.
"""
SURFACE_EDGE = 0.01
"""A point within this distance (m) of a body's footprint edge is not over the body.

See :func:`surface_above`.
"""


class FixedHits:
    """Whether the robot's still parts (base and mast) touch a non-exempt body.

    Shared by base pose and exemptions.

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
        """Whether the base and mast at configuration ``q`` touch a body not in ``ignore``.

        ``q`` is a whole-robot configuration; its base part counts.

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
                for b in near
                for link in geometry.fixed_links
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
        base: The base pose (x, y, yaw) the arm is checked at.
        gripper: The gripper opening held during the checks.
        exempt: Names of the bodies the arm may touch (left out of the checks).
        carrying: Whether an object is held; then the gripper must also not be below a
            surface of the height map (``exempt`` masked out).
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
    move, closest, aabb, overlap = (
        ph.move_joints,
        pb.getClosestPoints,
        pb.getAABB,
        pb.getOverlappingObjects,
    )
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
                if (
                    -r < a[0] - a0 < r
                    and -r < a[1] - a1 < r
                    and -r < a[2] - a2 < r
                    and -r < a[3] - a3 < r
                    and -r < a[4] - a4 < r
                ):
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
            boxes = (
                aabb(robot, m0, physicsClientId=client),
                aabb(robot, m1, physicsClientId=client),
                aabb(robot, m2, physicsClientId=client),
            )
            (l0, h0), (l1, h1), (l2, h2) = boxes
            lo = [
                min(l0[0], l1[0], l2[0]) - e,
                min(l0[1], l1[1], l2[1]) - e,
                min(l0[2], l1[2], l2[2]) - e,
            ]
            hi = [
                max(h0[0], h1[0], h2[0]) + e,
                max(h0[1], h1[1], h2[1]) + e,
                max(h0[2], h1[2], h2[2]) + e,
            ]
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
                if (
                    a[0] - e <= bhi[0]
                    and b[0] + e >= blo[0]
                    and a[1] - e <= bhi[1]
                    and b[1] + e >= blo[1]
                    and a[2] - e <= bhi[2]
                    and b[2] + e >= blo[2]
                    and closest(robot, body, m, linkIndexA=link, physicsClientId=client)
                ):
                    return False
        if heights is not None:
            # move_joints above already ran forward kinematics: recomputing it
            # gives bit-identical poses (checked on 20000 random configurations) for ~0.3 µs more.
            g = link_state(robot, gripper_link, physicsClientId=client)[4]
            z = g[2] + GRIPPER_HEIGHT_TOLERANCE
            idx = _grid_index(grid, g[0], g[1])
            if idx is None or (
                heights_max[idx[0]][idx[1]] > z and surface_above(geometry, heights, g[0], g[1], z)
            ):
                return False
        return True

    valid.exact = lambda arm: valid(arm, True)  # type: ignore[attr-defined]
    return valid


def surface_above(
    geometry: SceneGeometry, heights: np.ndarray, x: float, y: float, z: float
) -> bool:
    """Whether something stands higher than ``z`` under the point (x, y).

    ``heights``: a masked height map.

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
            if not (
                x0 + SURFACE_EDGE < x < x1 - SURFACE_EDGE
                and y0 + SURFACE_EDGE < y < y1 - SURFACE_EDGE
            ):
                return True
        elif f[0] == "box":
            _, cx, cy, c, s, hx, hy = f
            dx, dy = x - cx, y - cy
            if (
                abs(c * dx + s * dy) < hx - SURFACE_EDGE
                and abs(-s * dx + c * dy) < hy - SURFACE_EDGE
            ):
                return True
        elif math.hypot(x - f[1], y - f[2]) < f[3] - SURFACE_EDGE:
            return True
    return False
