"""What one scene's pybullet world and occupancy grid give the validity checks, derived once.

A :class:`SceneGeometry` holds the planner's occupancy grid (cast from the pybullet
world), its SDF and height maps as nested lists for fast scalar lookups, the bodies'
bounding boxes and exact footprints, and the robot's pybullet joint and link indices.
Everything here is a pure function of the scene and the robot model; nothing depends on
a query. The planning workspace builds one per scene context and passes it to the
checkers (``collision``), the reach table and the route graph; this module imports none
of them.
"""

from __future__ import annotations

import math
from functools import cached_property

import numpy as np
import pybullet as pb
from scipy import ndimage

from coactive_torch.world.context import SceneContext
from coactive_torch.world.occupancy import OccupancyGrid
from coactive_torch.world.physics import PhysicsWorld
from coactive_torch.world.robot import CHAIN_DOF, Q_NAMES

ARM_REACH_RADIUS = 1.25
"""Horizontal distance (m) from the base centre beyond which no robot link can be."""


class SceneGeometry:
    """Grid and pybullet tables of one scene (built lazily, then fixed).

    Args:
        ctx: The scene context (its pybullet world is used; the grid is cast from it on
            first use, which moves the pybullet robot out of the way).
    """

    def __init__(self, ctx: SceneContext) -> None:
        self.ctx = ctx
        self.scene = ctx.scene
        self._heights: dict = {}
        self._far: dict[tuple, frozenset[str]] = {}

    @property
    def physics(self) -> PhysicsWorld:
        """The scene's pybullet world."""
        return self.ctx.physics

    # ------------------------------------------------------------------ grid
    @cached_property
    def grid(self) -> OccupancyGrid:
        """The occupancy grid the planner uses, cast from the scene's pybullet world.

        Built like ``SceneContext.grid`` (``OccupancyGrid.from_world``) but with the rays
        starting 0.1 m above the tallest body (at least 2.3 m): a ray that starts inside a
        box does not hit it. ``PhysicsWorld.ray_down`` starts at 2.6 m, above the 2.4 m
        walls, so for the repository's scenes the two grids agree; this one stays right
        should a body ever stand taller.
        """
        ph = self.ctx.physics
        top = max(
            (float(pb.getAABB(b, physicsClientId=ph.client)[1][2]) for b in ph.body_names),
            default=2.0,
        )
        z_top = max(top + 0.1, 2.3)

        class _Rays:
            scene = self.scene

            @staticmethod
            def ray_down(xy):
                return ph.ray_down(xy, z_top=z_top)

        return OccupancyGrid.from_world(_Rays(), resolution=self.ctx.grid_resolution)

    @cached_property
    def sdf_rows(self) -> list[list[float]]:
        """The grid SDF as nested lists (row = y index) for fast scalar lookups."""
        return self.grid.sdf.tolist()

    def height_rows(self, exempt: frozenset[str]) -> list[list[float]]:
        """:meth:`masked_height` as nested lists."""
        key = ("rows", exempt)
        if key not in self._heights:
            self._heights[key] = self.masked_height(exempt).tolist()
        return self._heights[key]

    def height_max_rows(self, exempt: frozenset[str]) -> list[list[float]]:
        """:meth:`masked_height`'s maximum over each cell's 3x3 neighbourhood, as nested lists."""
        key = ("max", exempt)
        if key not in self._heights:
            h = self.masked_height(exempt)
            self._heights[key] = ndimage.maximum_filter(h, size=3, mode="nearest").tolist()
        return self._heights[key]

    def height_window_below_rows(
        self, exempt: frozenset[str], half: int, top: float
    ) -> list[list[bool]]:
        """Whether every cell within ``half`` cells of each cell is at most ``top`` high.

        The neighbourhood is a square window.

        Heights are :meth:`masked_height`'s; cells beyond the grid count as infinitely high.
        Nested lists (see :meth:`height_rows`).
        """
        key = ("below", exempt, half, top)
        if key not in self._heights:
            h = self.masked_height(exempt)
            window = ndimage.maximum_filter(h, size=2 * half + 1, mode="constant", cval=np.inf)
            self._heights[key] = (window <= top).tolist()
        return self._heights[key]

    def masked_height(self, exempt: frozenset[str]) -> np.ndarray:
        """(H, W) surface heights with the cells whose top body is exempt set to 0."""
        if exempt not in self._heights:
            g = self.grid
            h = g.height.copy()
            ids = [bid for bid, name in self.ctx.physics.body_names.items() if name in exempt]
            if ids:
                h[np.isin(g.body, ids)] = 0.0
            # Outside the room nothing may be passed over.
            h[g.body < 0] = np.where(g.occupied[g.body < 0], np.inf, 0.0)
            self._heights[exempt] = h
        return self._heights[exempt]

    # --------------------------------------------------------------- pybullet
    @cached_property
    def aabbs(self) -> dict[str, tuple[np.ndarray, np.ndarray]]:
        """Pybullet bounding boxes of the scene bodies."""
        return body_aabbs(self.ctx.physics)

    @cached_property
    def aabb_floats(self) -> dict[int, tuple[tuple[float, ...], tuple[float, ...]]]:
        """:attr:`aabbs` by pybullet id, as tuples of floats.

        Comparisons without numpy's scalar overhead.
        """
        ids = self.ctx.physics.body_ids
        return {
            ids[n]: (tuple(map(float, lo)), tuple(map(float, hi)))
            for n, (lo, hi) in self.aabbs.items()
        }

    @cached_property
    def footprints(self) -> dict[int, tuple]:
        """Exact footprints of the scene bodies by pybullet id (see :func:`body_footprints`)."""
        return body_footprints(self.ctx.physics)

    @cached_property
    def joint_indices(self) -> tuple[int, ...]:
        """Pybullet joint indices of ``Q_NAMES[:8]``, then the ``gripper_frame`` link index."""
        ph = self.ctx.physics
        by_name, links = {}, {}
        for j in range(pb.getNumJoints(ph.robot, physicsClientId=ph.client)):
            info = pb.getJointInfo(ph.robot, j, physicsClientId=ph.client)
            by_name[info[1].decode()] = j
            links[info[12].decode()] = j
        return (*(by_name[n] for n in Q_NAMES[:CHAIN_DOF]), links["gripper_frame"])

    @cached_property
    def moving_links(self) -> tuple[int, ...]:
        """Pybullet link indices of the arm links that have collision geometry.

        They move with the arm.
        """
        ph = self.ctx.physics
        arm_first = self.joint_indices[3]
        return tuple(
            j
            for j in range(arm_first, pb.getNumJoints(ph.robot, physicsClientId=ph.client))
            if pb.getCollisionShapeData(ph.robot, j, physicsClientId=ph.client)
        )

    @cached_property
    def fixed_links(self) -> tuple[int, ...]:
        """Pybullet link indices with collision geometry that stay put while the arm moves.

        The base and the mast.
        """
        ph = self.ctx.physics
        arm_first = self.joint_indices[3]
        return tuple(
            j
            for j in range(arm_first)
            if pb.getCollisionShapeData(ph.robot, j, physicsClientId=ph.client)
        )

    def far_bodies(self, base) -> frozenset[str]:
        """Bodies no robot link can touch with the base at ``base`` (their box is out of reach)."""
        key = (round(float(base[0]), 2), round(float(base[1]), 2))
        if key not in self._far:
            x, y = key
            out = set()
            for name, (lo, hi) in self.aabbs.items():
                dx = max(lo[0] - x, 0.0, x - hi[0])
                dy = max(lo[1] - y, 0.0, y - hi[1])
                if math.hypot(dx, dy) > ARM_REACH_RADIUS + 0.02:
                    out.add(name)
            self._far[key] = frozenset(out)
        return self._far[key]


def body_footprints(ph: PhysicsWorld) -> dict[int, tuple]:
    """Footprint of every scene body in pybullet, by body id.

    ``("box", cx, cy, cos yaw, sin yaw, half x, half y)`` or ``("disc", cx, cy, radius)``.
    """
    out: dict[int, tuple] = {}
    for bid in ph.body_names:
        pos, orn = pb.getBasePositionAndOrientation(bid, physicsClientId=ph.client)
        yaw = pb.getEulerFromQuaternion(orn)[2]
        shape = pb.getCollisionShapeData(bid, -1, physicsClientId=ph.client)[0]
        if shape[2] == pb.GEOM_BOX:
            out[bid] = (
                "box",
                pos[0],
                pos[1],
                math.cos(yaw),
                math.sin(yaw),
                shape[3][0] / 2,
                shape[3][1] / 2,
            )
        else:  # people: cylinders (height, radius)
            out[bid] = ("disc", pos[0], pos[1], shape[3][1])
    return out


def body_aabbs(ph: PhysicsWorld) -> dict[str, tuple[np.ndarray, np.ndarray]]:
    """Axis-aligned bounding boxes of every scene body in pybullet, by name."""
    out = {}
    for bid, name in ph.body_names.items():
        lo, hi = pb.getAABB(bid, physicsClientId=ph.client)
        out[name] = (np.asarray(lo), np.asarray(hi))
    return out
