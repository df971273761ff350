"""Where the robot acts: gripper interaction points and base approach poses.

Both the planner (to set goals) and the dataset tools (to annotate gold goals) use
these definitions, so a correctly grounded, correctly planned action ends within
the END tolerance of its gold goal.
"""

from __future__ import annotations

import math
from dataclasses import dataclass

import numpy as np

from coactive_torch.world.domain import Action
from coactive_torch.world.occupancy import OccupancyGrid
from coactive_torch.world.robot import FOOTPRINT_RADIUS
from coactive_torch.world.scene import Scene, SceneObject

REACH = 0.80
"""Horizontal distance (m) from the base centre within which the gripper comfortably reaches."""
APPROACH_GAP = 0.12
"""Gap (m) left between the robot's footprint and the object it approaches."""
REACH_Z = (0.25, 1.45)
"""Heights (m) the gripper can reach."""


def _front_point(obj: SceneObject, inset: float) -> np.ndarray:
    """(2,) point on the line from the footprint centre to its front face, ``inset`` inside it."""
    half_x = obj.extents[0] / 2
    along = max(half_x - inset, 0.0)
    return obj.xy + obj.front * along


def free_spot_on(
    scene: Scene,
    surface: SceneObject,
    *,
    exclude: tuple[str, ...] = (),
    inset: float = 0.35,
    margin: float = 0.06,
    step: float = 0.05,
) -> np.ndarray:
    """(2,) a spot on ``surface``'s top where nothing already stands, as far front as possible.

    Candidate spots lie on a ``step`` grid over the top (kept ``margin`` inside its edges);
    spots within ``margin`` of the footprint of something standing on it (other than
    ``exclude``) are taken. Among free spots the one nearest the point ``inset`` behind the
    front face's centre wins, so the arm reaches it from the front. If the top is full,
    that point itself is returned.
    """
    hx, hy = surface.extents[0] / 2, surface.extents[1] / 2
    target_local = np.array([max(hx - inset, 0.0), 0.0])
    xs = np.arange(-hx + margin, hx - margin + 1e-9, step) if hx > margin else np.array([0.0])
    ys = np.arange(-hy + margin, hy - margin + 1e-9, step) if hy > margin else np.array([0.0])
    gx, gy = np.meshgrid(xs, ys)
    local = np.column_stack([gx.ravel(), gy.ravel()])
    c, s = math.cos(surface.yaw), math.sin(surface.yaw)
    world = local @ np.array([[c, s], [-s, c]]) + surface.xy
    free = np.ones(len(world), dtype=bool)
    for o in scene.supported_by(surface.id):
        if o.id in exclude:
            continue
        free &= ~o.contains_xy(world, margin=margin)
    if not free.any():
        return surface.xy + surface.front * target_local[0]
    d = np.linalg.norm(local[free] - target_local, axis=1)
    return world[free][int(np.argmin(d))]


def interaction_point(scene: Scene, action: Action) -> np.ndarray:
    """The gripper target (3,) of a manipulation action, in the world frame.

    * PICK(o): the centre of ``o``.
    * PLACE(o, on, t): 0.08 m above a free spot of ``t``'s top, as near as possible to 0.35 m
      behind its front face (:func:`free_spot_on`).
    * PLACE(o, in, t): inside ``t``, at most 0.25 m behind its front face, mid-height.
    * PLACE(o, near, t): 0.20 m beyond ``t``'s local +y face, at ``t``'s top height.
    * OPEN/CLOSE(o): the handle, 0.03 m in front of the front face at 60 % height.
    * TURN_ON/TURN_OFF(o): the switch, on the front face 0.05 m below the top.
    * POUR(o, t): 0.15 m above the top of ``t``.

    Heights are clipped to :data:`REACH_Z`. NAVIGATE has no gripper target; its
    footprint centre (z = 0) is returned for drawing.
    """
    name = action.name
    if name == "NAVIGATE":
        o = scene.object(action.args[0])
        return np.array([*o.xy, 0.0])
    if name == "PICK":
        p = np.array(scene.object(action.args[0]).center, dtype=float)
    elif name == "PLACE":
        rel, t = action.args[1], scene.object(action.args[2])
        if rel == "on":
            p = np.array([*free_spot_on(scene, t, exclude=(action.args[0],)), t.top_z + 0.08])
        elif rel == "in":
            p = np.array([*_front_point(t, 0.25), t.center[2]])
        else:
            side = t.xy + t.side * (t.extents[1] / 2 + 0.20)
            p = np.array([*side, t.top_z + 0.05])
    elif name in ("OPEN", "CLOSE"):
        o = scene.object(action.args[0])
        xy = o.xy + o.front * (o.extents[0] / 2 + 0.03)
        p = np.array([*xy, o.bottom_z + 0.6 * o.extents[2]])
    elif name in ("TURN_ON", "TURN_OFF"):
        o = scene.object(action.args[0])
        xy = o.xy + o.front * (o.extents[0] / 2 + 0.02) if o.category.has_front else o.xy
        p = np.array([*xy, o.top_z - 0.05 if o.category.has_front else o.top_z + 0.02])
    elif name == "POUR":
        t = scene.object(action.args[1])
        p = np.array([*t.xy, t.top_z + 0.15])
    else:  # pragma: no cover - Action validates its name
        raise ValueError(name)
    p[2] = float(np.clip(p[2], *REACH_Z))
    return p


@dataclass(frozen=True)
class ApproachPose:
    """A base pose from which the robot can act on (or stand at) an object.

    Attributes:
        xy: (2,) base position.
        yaw: Heading, facing the object's focus point.
        face: Which side of the footprint it stands at: front, back, left, right.
        reach: Horizontal distance from the base centre to the focus point.
    """

    xy: tuple[float, float]
    yaw: float
    face: str
    reach: float

    @property
    def pose(self) -> tuple[float, float, float]:
        """(x, y, yaw)."""
        return (self.xy[0], self.xy[1], self.yaw)


def footprint_owner(scene: Scene, obj: SceneObject) -> SceneObject:
    """The free-standing object whose footprint the robot walks around to reach ``obj``."""
    cur = obj
    seen = {cur.id}
    while cur.support is not None and scene.has(cur.support[1]):
        cur = scene.object(cur.support[1])
        if cur.id in seen:
            break
        seen.add(cur.id)
    return cur


def approach_poses(
    scene: Scene,
    obj: SceneObject,
    grid: OccupancyGrid,
    *,
    focus: np.ndarray | None = None,
    spacing: float = 0.45,
    radius: float = FOOTPRINT_RADIUS,
) -> list[ApproachPose]:
    """Collision-free base poses around ``obj``'s footprint, facing its focus point.

    Candidates lie on all four sides of the footprint of ``obj`` (or of the furniture
    it stands on), ``radius + APPROACH_GAP`` away from the face, spaced ``spacing``
    apart along long faces. Poses whose focus lies beyond :data:`REACH` are kept only
    if no pose is within reach (so far-away objects still get a place to stand).

    Args:
        scene: The scene.
        obj: What the robot approaches.
        grid: Occupancy grid of the scene (for the free-space test).
        focus: (2,) or (3,) point to face and reach (default: ``obj``'s centre).
        spacing: Distance between candidates along a face (m).
        radius: Robot footprint radius (m).
    """
    owner = footprint_owner(scene, obj)
    focus_xy = np.asarray(focus if focus is not None else obj.center, dtype=float)[:2]
    hx, hy = owner.extents[0] / 2, owner.extents[1] / 2
    stand = radius + APPROACH_GAP
    faces = {
        "front": (owner.front, owner.side, hx, hy),
        "back": (-owner.front, owner.side, hx, hy),
        "left": (owner.side, owner.front, hy, hx),
        "right": (-owner.side, owner.front, hy, hx),
    }
    near: list[ApproachPose] = []
    far: list[ApproachPose] = []
    for face, (normal, tangent, h_normal, h_tangent) in faces.items():
        n_along = max(1, math.floor(2 * h_tangent / spacing) + 1)
        offsets = (
            np.linspace(-h_tangent, h_tangent, n_along + 2)[1:-1]
            if n_along > 1
            else np.array([0.0])
        )
        # Prefer the point of the face nearest the focus, so small items on a big table get a pose
        # in front of them.
        proj = float(np.dot(focus_xy - owner.xy, tangent))
        offsets = np.unique(np.concatenate([offsets, [np.clip(proj, -h_tangent, h_tangent)]]))
        for off in offsets:
            xy = owner.xy + normal * (h_normal + stand) + tangent * off
            if not grid.is_free(float(xy[0]), float(xy[1]), radius + 0.02):
                continue
            d = focus_xy - xy
            yaw = math.atan2(d[1], d[0])
            pose = ApproachPose((float(xy[0]), float(xy[1])), yaw, face, float(np.hypot(*d)))
            (near if pose.reach <= REACH else far).append(pose)
    if near:
        return _dedupe(near)
    return _dedupe(sorted(far, key=lambda p: p.reach)[:4])


def _dedupe(poses: list[ApproachPose], tol: float = 0.15) -> list[ApproachPose]:
    out: list[ApproachPose] = []
    for p in poses:
        if all(math.dist(p.xy, q.xy) > tol for q in out):
            out.append(p)
    return out
