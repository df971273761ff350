"""Everything the planner derives from one scene once and reuses for every query.

A :class:`PlanningWorkspace` sits beside a :class:`~coactive_torch.world.context.SceneContext`
(one per context, see :func:`workspace_for`) and holds: free-space components of the
grid (to tell unreachable goals apart before any OMPL solve), the
:class:`~.validity.geometry.SceneGeometry` the validity checks read (grid, height maps, body
footprints and bounding boxes), the batched IK :class:`~.goals.reach.ReachTable`, the grid
:class:`~.candidates.route.RouteGraph`, the torch :class:`~.cost.scene_tensors.SceneTensors`, and
the caches of arm paths, grid routes, base-and-mast verdicts and candidate sets (which never
depend on θ_plan). It owns what it builds: none of those modules imports this one.
"""

from __future__ import annotations

import weakref
from functools import cached_property

import numpy as np
import torch
from scipy import ndimage

from coactive_torch.memo import BoundedCache, register
from coactive_torch.planning.candidates.route import RouteGraph
from coactive_torch.planning.cost.scene_tensors import SceneTensors
from coactive_torch.planning.goals.reach import ReachTable
from coactive_torch.planning.validity.arm import FixedHits
from coactive_torch.planning.validity.geometry import SceneGeometry
from coactive_torch.world.context import SceneContext
from coactive_torch.world.domain import Action
from coactive_torch.world.occupancy import OccupancyGrid
from coactive_torch.world.robot import FOOTPRINT_RADIUS, RobotModel, default_robot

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
        self.geometry = SceneGeometry(ctx)
        """Grid, height maps and pybullet tables of the scene (what the validity checks read)."""
        self.reach = ReachTable(self.geometry, self.robot)
        # Query caches (pure functions of their keys, so every run sharing the context may use
        # them).
        self.arm_paths = BoundedCache(QUERY_CACHE_SIZE)
        """Arm motions by their rounded end poses and settings (``phases.arm_motion``)."""
        self.routes = BoundedCache(QUERY_CACHE_SIZE)
        """Fallback base routes by rounded start and target (``phases._routed``)."""
        self.carry_fit = BoundedCache(QUERY_CACHE_SIZE)
        """Carry-posture verdicts by rounded base and exemptions (``resolve.carry_fits``)."""
        self.fixed_hits = FixedHits(QUERY_CACHE_SIZE)
        """Base-and-mast verdicts shared by the arm checkers.

        A ``validity.arm.FixedHits``; pass it to ``make_arm_validity``.
        """
        self.candidates = BoundedCache(CANDIDATE_CACHE_SIZE)
        """Candidate sets by ``TrajectoryPlanner.candidates``' key."""
        self._tensors: dict[torch.dtype, SceneTensors] = {}

    # ------------------------------------------------------------------ grid
    @property
    def grid(self) -> OccupancyGrid:
        """The planner's occupancy grid (``SceneGeometry.grid``)."""
        return self.geometry.grid

    @cached_property
    def components(self) -> np.ndarray:
        """(H, W) 4-connected component label of every cell the footprint fits in (0 = none)."""
        labels, _ = ndimage.label(self.grid.sdf > FOOTPRINT_RADIUS)
        return labels

    def component_at(self, x: float, y: float) -> int:
        """Component label of the cell at (x, y) (0 if the footprint does not fit there)."""
        g = self.grid
        i = int(round((y - g.origin[1]) / g.resolution))  # noqa: RUF046 - round() of a numpy<2 scalar is a float
        j = int(round((x - g.origin[0]) / g.resolution))  # noqa: RUF046 - round() of a numpy<2 scalar is a float
        if 0 <= i < g.shape[0] and 0 <= j < g.shape[1]:
            return int(self.components[i, j])
        return 0

    def nearest_in_component(
        self, label: int, xy: np.ndarray, accept=None, tries: int = 400
    ) -> np.ndarray | None:
        """The free cell centre (2,) of component ``label`` nearest to ``xy``.

        Well inside free space.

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
                pts = np.column_stack(
                    [
                        g.origin[0] + cells[:, 1] * g.resolution,
                        g.origin[1] + cells[:, 0] * g.resolution,
                    ]
                )
                order = np.argsort(np.linalg.norm(pts - np.asarray(xy)[:2], axis=1), kind="stable")
                if accept is not None:
                    for i in order[:tries]:
                        if accept(float(pts[i, 0]), float(pts[i, 1])):
                            return pts[i]
                return pts[order[0]]
        return None

    def nearest_in_component_any(self, xy: np.ndarray) -> np.ndarray | None:
        """The free cell centre (2,) nearest to ``xy`` in any component.

        An escape for a blocked start.
        """
        g = self.grid
        for extra in (0.05, 0.0):
            cells = np.argwhere((self.components > 0) & (g.sdf > FOOTPRINT_RADIUS + extra))
            if len(cells):
                pts = np.column_stack(
                    [
                        g.origin[0] + cells[:, 1] * g.resolution,
                        g.origin[1] + cells[:, 0] * g.resolution,
                    ]
                )
                return pts[int(np.argmin(np.linalg.norm(pts - np.asarray(xy)[:2], axis=1)))]
        return None

    @cached_property
    def route_graph(self) -> RouteGraph:
        """The grid graph of free cells for routes through narrow passages (see :mod:`.route`)."""
        return RouteGraph(self.grid)

    # --------------------------------------------------------------- pybullet
    @cached_property
    def arm_limits(self) -> np.ndarray:
        """(5, 2) arm joint limits (lower, upper) in float64.

        Converted from the robot's tensor once (read-only: shared).
        """
        limits = self.robot.arm_limits.double().numpy()
        limits.setflags(write=False)
        return limits

    def in_collision(self, q, *, ignore: frozenset[str] = frozenset()) -> bool:
        """``PhysicsWorld.in_collision(q, ignore=ignore)``.

        Queries only the bodies within the arm's reach of ``q``'s base (the others cannot be
        touched: the same verdict, fewer queries).
        """
        return self.ctx.physics.in_collision(q, ignore=ignore | self.geometry.far_bodies(q[:2]))

    # ------------------------------------------------------------------ torch
    def tensors(self, dtype: torch.dtype = torch.float32) -> SceneTensors:
        """Scene geometry as torch tensors for the features."""
        if dtype not in self._tensors:
            self._tensors[dtype] = SceneTensors.from_scene(self.scene, self.grid, dtype)
        return self._tensors[dtype]

    # ------------------------------------------------------------ lifecycle
    def precompute(self) -> None:
        """Build what does not change per query.

        Grid, components, IK table (extended where needed), scene tensors.
        """
        g = self.geometry
        _ = g.grid, self.components, g.aabbs, g.aabb_floats, g.footprints
        self.reach.precompute(scene_manipulations(self.scene), extend=True)
        self.tensors(torch.float32)

    def clear_caches(self) -> None:
        """Drop cached candidates, arm paths, routes and verdicts (the precomputed tables stay)."""
        for cache in (
            self.arm_paths,
            self.fixed_hits,
            self.routes,
            self.carry_fit,
            self.candidates,
            self.reach.here,
        ):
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


_WORKSPACES: weakref.WeakKeyDictionary[SceneContext, PlanningWorkspace] = (
    weakref.WeakKeyDictionary()
)
register(
    f"{__name__}._WORKSPACES",
    owner="scene context",
    key="the scene context; its query caches are keyed by rounded poses, settings and seeds",
    clear=lambda: [ws.clear_caches() for ws in list(_WORKSPACES.values())],
)


def workspace_for(ctx: SceneContext) -> PlanningWorkspace:
    """The shared :class:`PlanningWorkspace` of a scene context (created on first use)."""
    ws = _WORKSPACES.get(ctx)
    if ws is None:
        ws = PlanningWorkspace(ctx)
        _WORKSPACES[ctx] = ws
    return ws
