"""Everything the planner derives from one scene once and reuses for every query.

A :class:`PlanningWorkspace` sits beside a :class:`~coactive_torch.world.context.SceneContext`
(one per context, see :func:`workspace_for`) and holds: free-space components of the
grid (to tell unreachable goals apart before any OMPL solve), height maps for the
carry check, exact body footprints, bounding boxes for pybullet query filtering, the batched IK
:class:`~.reach.ReachTable`, the torch :class:`~.scene_tensors.SceneTensors`, and the
caches of arm paths, grid routes and candidate sets (which never depend on θ_plan).
"""

from __future__ import annotations

import math
import weakref
from functools import cached_property

import numpy as np
import pybullet as pb
import torch
from scipy import ndimage

from coactive_torch.memo import BoundedCache, register
from coactive_torch.planning.collision import ARM_REACH_RADIUS, body_aabbs, body_footprints
from coactive_torch.planning.reach import ReachTable
from coactive_torch.planning.route import RouteGraph
from coactive_torch.planning.scene_tensors import SceneTensors
from coactive_torch.world.context import SceneContext
from coactive_torch.world.domain import Action
from coactive_torch.world.occupancy import OccupancyGrid
from coactive_torch.world.robot import (
    CHAIN_DOF,
    FOOTPRINT_RADIUS,
    Q_NAMES,
    RobotModel,
    default_robot,
)

CANDIDATE_CACHE_SIZE = 2048
"""Candidate sets kept per scene (least recently used dropped first)."""
QUERY_CACHE_SIZE = 20000
"""Entries kept by each of a workspace's other query caches (least recently used dropped first)."""


class PlanningWorkspace:
    """Per-scene precomputation and caches for planning.

    Args:
        ctx: The scene context (its pybullet world is used; the planner casts its own grid from it).
        robot: Kinematics (float32 default robot unless given).
    """

    def __init__(self, ctx: SceneContext, robot: RobotModel | None = None) -> None:
        self.ctx = ctx
        self.scene = ctx.scene
        self.robot = robot or default_robot()
        self.reach = ReachTable(self)
        # Query caches (pure functions of their keys, so every run sharing the context may use them).
        self.arm_paths = BoundedCache(QUERY_CACHE_SIZE)
        """Arm motions by their rounded end poses and settings (``candidates.arm_motion``)."""
        self.routes = BoundedCache(QUERY_CACHE_SIZE)
        """Fallback base routes by rounded start and target (``candidates._routed``)."""
        self.carry_fit = BoundedCache(QUERY_CACHE_SIZE)
        """Carry-posture verdicts by rounded base and exemptions (``goals.carry_fits``)."""
        self.fixed_hits = BoundedCache(QUERY_CACHE_SIZE)
        """Whether the base and mast touch a non-exempt body, by (base x, y, yaw, exemptions) (see ``collision.make_arm_validity``)."""
        self.candidates = BoundedCache(CANDIDATE_CACHE_SIZE)
        """Candidate sets by ``TrajectoryPlanner.candidates``' key."""
        self._heights: dict = {}
        self._far: dict[tuple, frozenset[str]] = {}
        self._tensors: dict[torch.dtype, SceneTensors] = {}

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
        top = max((float(pb.getAABB(b, physicsClientId=ph.client)[1][2]) for b in ph.body_names), default=2.0)
        z_top = max(top + 0.1, 2.3)

        class _Rays:
            scene = self.scene

            @staticmethod
            def ray_down(xy):
                return ph.ray_down(xy, z_top=z_top)

        return OccupancyGrid.from_world(_Rays(), resolution=self.ctx.grid_resolution)

    @cached_property
    def components(self) -> np.ndarray:
        """(H, W) 4-connected component label of every cell the footprint fits in (0 = none)."""
        labels, _ = ndimage.label(self.grid.sdf > FOOTPRINT_RADIUS)
        return labels

    def component_at(self, x: float, y: float) -> int:
        """Component label of the cell at (x, y) (0 if the footprint does not fit there)."""
        g = self.grid
        i = int(round((y - g.origin[1]) / g.resolution))
        j = int(round((x - g.origin[0]) / g.resolution))
        if 0 <= i < g.shape[0] and 0 <= j < g.shape[1]:
            return int(self.components[i, j])
        return 0

    def nearest_in_component(self, label: int, xy: np.ndarray, accept=None, tries: int = 400) -> np.ndarray | None:
        """The free cell centre (2,) of component ``label`` nearest to ``xy``, well inside free space.

        Cells with a little more clearance than the footprint are preferred so the
        returned point is robustly valid; falls back to any cell of the component. With
        ``accept(x, y) -> bool`` (e.g. the carry test at the heading the stop will have),
        the nearest of the ``tries`` nearest cells it accepts wins (else the nearest).
        """
        g = self.grid
        mask = self.components == label
        for extra in (0.05, 0.0):
            cells = np.argwhere(mask & (g.sdf > FOOTPRINT_RADIUS + extra))
            if len(cells):
                pts = np.column_stack([g.origin[0] + cells[:, 1] * g.resolution, g.origin[1] + cells[:, 0] * g.resolution])
                order = np.argsort(np.linalg.norm(pts - np.asarray(xy)[:2], axis=1), kind="stable")
                if accept is not None:
                    for i in order[:tries]:
                        if accept(float(pts[i, 0]), float(pts[i, 1])):
                            return pts[i]
                return pts[order[0]]
        return None

    def nearest_in_component_any(self, xy: np.ndarray) -> np.ndarray | None:
        """The free cell centre (2,) nearest to ``xy`` in any component (an escape for a blocked start)."""
        g = self.grid
        for extra in (0.05, 0.0):
            cells = np.argwhere((self.components > 0) & (g.sdf > FOOTPRINT_RADIUS + extra))
            if len(cells):
                pts = np.column_stack([g.origin[0] + cells[:, 1] * g.resolution, g.origin[1] + cells[:, 0] * g.resolution])
                return pts[int(np.argmin(np.linalg.norm(pts - np.asarray(xy)[:2], axis=1)))]
        return None

    @cached_property
    def route_graph(self) -> RouteGraph:
        """The grid graph of free cells for routes through narrow passages (see :mod:`.route`)."""
        return RouteGraph(self)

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

    def height_window_below_rows(self, exempt: frozenset[str], half: int, top: float) -> list[list[bool]]:
        """Whether every cell within ``half`` cells (a square window) of each cell is at most ``top`` high.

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
        """pybullet bounding boxes of the scene bodies."""
        return body_aabbs(self)

    @cached_property
    def aabb_floats(self) -> dict[int, tuple[tuple[float, ...], tuple[float, ...]]]:
        """:attr:`aabbs` by pybullet id, as tuples of floats (comparisons without numpy's scalar overhead)."""
        ids = self.ctx.physics.body_ids
        return {ids[n]: (tuple(map(float, lo)), tuple(map(float, hi))) for n, (lo, hi) in self.aabbs.items()}

    @cached_property
    def footprints(self) -> dict[int, tuple]:
        """Exact footprints of the scene bodies by pybullet id (see ``collision.body_footprints``)."""
        return body_footprints(self)

    @cached_property
    def arm_limits(self) -> np.ndarray:
        """(5, 2) arm joint limits (lower, upper) in float64, converted from the robot's tensor once (read-only: shared)."""
        limits = self.robot.arm_limits.double().numpy()
        limits.setflags(write=False)
        return limits

    @cached_property
    def joint_indices(self) -> tuple[int, ...]:
        """pybullet joint indices of ``Q_NAMES[:8]`` followed by the ``gripper_frame`` link index."""
        ph = self.ctx.physics
        by_name, links = {}, {}
        for j in range(pb.getNumJoints(ph.robot, physicsClientId=ph.client)):
            info = pb.getJointInfo(ph.robot, j, physicsClientId=ph.client)
            by_name[info[1].decode()] = j
            links[info[12].decode()] = j
        return (*(by_name[n] for n in Q_NAMES[:CHAIN_DOF]), links["gripper_frame"])

    @cached_property
    def moving_links(self) -> tuple[int, ...]:
        """pybullet link indices of the arm links that have collision geometry (they move with the arm)."""
        ph = self.ctx.physics
        arm_first = self.joint_indices[3]
        return tuple(
            j for j in range(arm_first, pb.getNumJoints(ph.robot, physicsClientId=ph.client))
            if pb.getCollisionShapeData(ph.robot, j, physicsClientId=ph.client)
        )

    @cached_property
    def fixed_links(self) -> tuple[int, ...]:
        """pybullet link indices with collision geometry that stay put while the arm moves (base, mast)."""
        ph = self.ctx.physics
        arm_first = self.joint_indices[3]
        return tuple(j for j in range(arm_first) if pb.getCollisionShapeData(ph.robot, j, physicsClientId=ph.client))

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

    def in_collision(self, q, *, ignore: frozenset[str] = frozenset()) -> bool:
        """``PhysicsWorld.in_collision(q, ignore=ignore)``, querying only the bodies within the arm's
        reach of ``q``'s base (the others cannot be touched: the same verdict, fewer queries)."""
        return self.ctx.physics.in_collision(q, ignore=ignore | self.far_bodies(q[:2]))

    # ------------------------------------------------------------------ torch
    def tensors(self, dtype: torch.dtype = torch.float32) -> SceneTensors:
        """Scene geometry as torch tensors for the features."""
        if dtype not in self._tensors:
            self._tensors[dtype] = SceneTensors.from_scene(self.scene, self.grid, dtype)
        return self._tensors[dtype]

    # ------------------------------------------------------------ lifecycle
    def precompute(self) -> None:
        """Build what does not change per query: grid, components, IK table (extended where needed), scene tensors."""
        _ = self.grid, self.components, self.aabbs, self.aabb_floats, self.footprints
        self.reach.precompute(scene_manipulations(self.scene), extend=True)
        self.tensors(torch.float32)

    def clear_caches(self) -> None:
        """Drop cached candidates, arm paths, routes and verdicts (the precomputed tables stay)."""
        for cache in (self.arm_paths, self.fixed_hits, self.routes, self.carry_fit, self.candidates, self.reach.here):
            cache.clear()


def scene_manipulations(scene) -> list[Action]:
    """One action per distinct manipulation goal in the scene (for the IK table).

    PLACE and POUR goals depend only on the relation and target, so a placeholder
    stands for the held object. PLACE-near goals are left to be solved on demand.
    """
    out: list[Action] = []
    for o in scene.objects:
        if not o.category.collides and not o.is_("openable"):
            continue
        if o.is_("pickable"):
            out.append(Action("PICK", (o.id,)))
        if o.is_("openable"):
            out.append(Action("OPEN", (o.id,)))
        if o.is_("switchable"):
            out.append(Action("TURN_ON", (o.id,)))
        if o.is_("surface"):
            out.append(Action("PLACE", ("_", "on", o.id)))
        if o.is_("container"):
            out.append(Action("PLACE", ("_", "in", o.id)))
        if o.is_("receptacle"):
            out.append(Action("POUR", ("_", o.id)))
    return out


_WORKSPACES: weakref.WeakKeyDictionary[SceneContext, PlanningWorkspace] = weakref.WeakKeyDictionary()
register(f"{__name__}._WORKSPACES", owner="scene context",
         key="the scene context; its query caches are keyed by rounded poses, settings and seeds",
         clear=lambda: [ws.clear_caches() for ws in list(_WORKSPACES.values())])


def workspace_for(ctx: SceneContext) -> PlanningWorkspace:
    """The shared :class:`PlanningWorkspace` of a scene context (created on first use)."""
    ws = _WORKSPACES.get(ctx)
    if ws is None:
        ws = PlanningWorkspace(ctx)
        _WORKSPACES[ctx] = ws
    return ws
