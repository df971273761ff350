"""Where a correction's largest drag went, relative to the objects of the scene.

A drag that brings a stop nearer its own action's object speaks of *how* the action was done
(a stand side, a placement: planning); one that brings it nearer another object — most tellingly
one of the same category standing beside it — speaks of *which* object was meant (grounding).
These numbers are inputs of the attribution network (``attribution.network_inputs=geometry``),
read from the shown and corrected trajectories, the shown sequence and the scene alone: no gold
goal and no annotation reaches them.
"""

from __future__ import annotations

from collections.abc import Sequence

import numpy as np

from coactive_torch.attribution.inverse import Inference
from coactive_torch.world.action_sites import interaction_point
from coactive_torch.world.context import SceneContext
from coactive_torch.world.domain import Action
from coactive_torch.world.robot import RobotModel
from coactive_torch.world.stops import Stop, read_stops
from coactive_torch.world.trajectory import Trajectory

GEOMETRY_FEATURE_NAMES: tuple[str, ...] = (
    "own_object_approach",  # how much nearer its own action's object the drag took the stop (m)
    "other_object_approach",  # most nearer any other object the drag took it (m)
    "nearest_is_other",  # 1 if the dragged stop ends nearest another object than its own
    "same_category_neighbour",  # 1 if that other object is of its own object's category
    "own_site_residual",  # distance (m) of the dragged stop from its action's interaction point
)
MIN_DRAG = 0.01
"""A stop moved less than this (m) was not dragged."""
CLIP = 2.0
"""Distances and approaches are clipped to ±this (m): beyond it a drag is simply large."""


def _reference(stop: Stop, centre: np.ndarray) -> np.ndarray:
    """An object's centre in the stop's own space: (x, y) for a base stop, (x, y, z) otherwise."""
    return centre[:2] if stop.kind == "stop" else centre


def edit_geometry(
    inf: Inference,
    *,
    shown_sequence: Sequence[Action],
    shown: Trajectory,
    corrected: Trajectory,
    ctx: SceneContext,
    robot: RobotModel,
) -> list[float]:
    """:data:`GEOMETRY_FEATURE_NAMES` of the matched stop the user moved farthest.

    Args:
        inf: φ's reading (its stop matches and their displacements).
        shown_sequence: y_lang (one action per stop of ``shown``).
        shown: y_N.
        corrected: ȳ_N.
        ctx: The scene.
        robot: Kinematics (the gripper at each stop).

    Returns:
        Five numbers; zeros when no matched stop of the same kind moved by :data:`MIN_DRAG`
        (insertions and deletions only) or the stops and actions do not correspond.
    """
    zeros = [0.0] * len(GEOMETRY_FEATURE_NAMES)
    if not inf.stop_pairs or not inf.moved:
        return zeros
    sy = read_stops(shown.q, shown.keyframes, robot)
    sc = read_stops(corrected.q, corrected.keyframes, robot)
    if len(sy) != len(shown_sequence):
        return zeros
    same_kind = [
        (m, i, j)
        for m, (i, j) in zip(inf.moved, inf.stop_pairs, strict=False)
        if sy[i].kind == sc[j].kind and m >= MIN_DRAG
    ]
    if not same_kind:
        return zeros
    _, i, j = max(same_kind)
    before, after = sy[i], sc[j]
    action = shown_sequence[i]
    scene = ctx.scene
    own = scene.object(action.target)
    held = set(action.args[:1]) if action.name in ("PLACE", "POUR") else set()
    others = [o for o in scene.stop_objects if o.id != own.id and o.id not in held]
    p0, p1 = before.point, after.point

    def approach(centre) -> float:
        ref = _reference(before, np.asarray(centre, dtype=float))
        return float(np.linalg.norm(p0 - ref) - np.linalg.norm(p1 - ref))

    def distance(o) -> float:
        return float(np.linalg.norm(p1 - _reference(after, np.asarray(o.center, dtype=float))))

    own_gain = approach(own.center)
    gains = [approach(o.center) for o in others]
    nearest = min(others, key=distance, default=None)
    d_own = distance(own)
    d_other = distance(nearest) if nearest is not None else np.inf
    site = _reference(after, interaction_point(scene, action))
    clip = lambda v: float(np.clip(v, -CLIP, CLIP))  # noqa: E731
    return [
        clip(own_gain),
        clip(max(gains, default=0.0)),
        1.0 if d_other < d_own else 0.0,
        1.0 if nearest is not None and nearest.category.key == own.category.key else 0.0,
        clip(float(np.linalg.norm(p1 - site))),
    ]
