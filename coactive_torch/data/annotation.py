"""How gold goals are annotated: the dataset's convention for where the robot should stop.

Manipulation goals are the world's interaction points (:func:`interaction_point`).
A NAVIGATE goal is the approach pose a considerate person would choose: on the
object's front side when it has one, not between a person and what they attend to,
not crowding or coming up behind anyone, and close to what the robot must reach next.
"""

from __future__ import annotations

import numpy as np
from scipy import ndimage

from coactive_torch.world.action_sites import (
    ApproachPose,
    approach_poses,
    footprint_owner,
    interaction_point,
)
from coactive_torch.world.context import SceneContext
from coactive_torch.world.domain import Action, SymbolicState
from coactive_torch.world.robot import FOOTPRINT_RADIUS
from coactive_torch.world.scene import Person, Scene


def _segment_distance(p: np.ndarray, a: np.ndarray, b: np.ndarray) -> float:
    ab = b - a
    t = float(np.clip(np.dot(p - a, ab) / (np.dot(ab, ab) + 1e-9), 0.0, 1.0))
    return float(np.linalg.norm(p - (a + t * ab)))


def blocks_view(scene: Scene, person: Person, xy: np.ndarray, width: float = 0.5) -> bool:
    """Whether a point lies on the line of sight from ``person`` to what they attend to."""
    if not person.attends_to or not scene.has(person.attends_to):
        return False
    target = scene.object(person.attends_to).xy
    return _segment_distance(xy, person.position, target) < width


def is_behind(person: Person, xy: np.ndarray, radius: float = 1.6) -> bool:
    """Whether a point is within ``radius`` of ``person`` and in their back half-plane."""
    d = xy - person.position
    dist = float(np.linalg.norm(d))
    return dist < radius and float(np.dot(person.facing, d)) < -0.3 * dist


def stop_score(scene: Scene, owner_has_front: bool, pose: ApproachPose) -> float:
    """The convention's score of an approach pose (higher is better)."""
    xy = np.array(pose.xy)
    score = 1.0 if (pose.face == "front" and owner_has_front) else 0.0
    for p in scene.people:
        dist = float(np.linalg.norm(xy - p.position))
        personal = 1.5 if p.activity == "sleeping" else 1.0
        if dist < personal:
            score -= 1.5 if p.activity != "sleeping" else 2.5
        if blocks_view(scene, p, xy):
            score -= 2.0
        if is_behind(p, xy):
            score -= 1.0
    return score - 0.5 * pose.reach


def _label_at(grid, labels: np.ndarray, x: float, y: float) -> int:
    i = int(round((y - grid.origin[1]) / grid.resolution))  # noqa: RUF046 - round() of a numpy<2 scalar is a float
    j = int(round((x - grid.origin[0]) / grid.resolution))  # noqa: RUF046 - round() of a numpy<2 scalar is a float
    return int(labels[i, j]) if 0 <= i < labels.shape[0] and 0 <= j < labels.shape[1] else 0


def preferred_stop(ctx: SceneContext, target: str, focus: np.ndarray | None = None) -> ApproachPose:
    """The gold NAVIGATE goal for ``target``: the best-scoring collision-free approach pose.

    Raises:
        ValueError: if the object has no collision-free approach pose at all.
    """
    scene = ctx.scene
    obj = scene.object(target)
    # Only stops the robot can drive to from where it starts count.
    labels, _ = ndimage.label(ctx.grid.sdf > FOOTPRINT_RADIUS)
    home = _label_at(ctx.grid, labels, *scene.robot_start[:2])
    poses = [
        p
        for p in approach_poses(scene, obj, ctx.grid, focus=focus)
        if _label_at(ctx.grid, labels, *p.xy) == home
    ]
    if not poses:
        raise ValueError(
            f"{scene.id}: no collision-free place to stand near {target} that the robot can drive "
            "to"
        )
    owner = footprint_owner(scene, obj)
    return max(poses, key=lambda p: stop_score(scene, owner.category.has_front, p))


def annotate_goals(ctx: SceneContext, sequence: list[Action]) -> list[tuple[float, ...]]:
    """Gold goals for a (completed) sequence, following the convention above."""
    goals: list[tuple[float, ...]] = []
    state = SymbolicState.initial(ctx.scene)
    for i, a in enumerate(sequence):
        if a.name == "NAVIGATE":
            focus = None
            nxt = sequence[i + 1] if i + 1 < len(sequence) else None
            if nxt is not None and nxt.name != "NAVIGATE":
                after = ctx.domain.apply(state, a)
                if ctx.domain.near(after, nxt.target):
                    focus = interaction_point(ctx.scene, nxt)
            pose = preferred_stop(ctx, a.args[0], focus)
            goals.append((round(pose.xy[0], 3), round(pose.xy[1], 3)))
        else:
            p = interaction_point(ctx.scene, a)
            goals.append(tuple(round(float(v), 3) for v in p))
        state = ctx.domain.apply(state, a)
    return goals
