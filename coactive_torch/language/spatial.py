"""Spatial relations between scene objects, computed once per scene from its geometry.

``relation_matrices(scene)`` returns ``R: (len(RELATIONS), N, N)`` with ``R[r, o, l]`` ∈ [0, 1] the
degree to which object ``o`` stands in relation ``r`` to landmark ``l``:

* ``on`` / ``in`` — from the scene's ``support`` (``mug on table``), with a geometric
  fallback for ``on`` (the object's footprint centre over the landmark's top face);
* ``near`` — ``exp(-max(0, d - 0.3) / 0.4)`` of the distance ``d`` from ``o``'s centre to
  ``l``'s footprint (``the cup next to the sink``);
* ``left`` / ``right`` — which side of ``l`` the object lies on *as seen from the robot's
  start pose* (a logistic of the lateral offset), times a looser proximity;
* ``front`` / ``behind`` — along ``l``'s front axis if it has one, else towards the
  robot, times the same proximity;
* ``with`` — the landmark stands on or in the object (``the nightstand with the glass``).

The diagonal is 0 (nothing relates to itself). This is the spatial-relation grounding
of Tell Me Dave (Misra et al., RSS 2014), reduced to a few hand-set kernels whose use is
weighted by θ_lang (``rel_weight``).
"""

from __future__ import annotations

import math

import numpy as np

from coactive_torch.language.semantics import RELATIONS
from coactive_torch.world.scene import Scene

NEAR_SLACK = 0.3
NEAR_SCALE = 0.4
SIDE_SLACK = 1.0
SIDE_SCALE = 1.0


def _sigmoid(x: np.ndarray) -> np.ndarray:
    return 1.0 / (1.0 + np.exp(-x))


def viewer(scene: Scene) -> tuple[np.ndarray, np.ndarray]:
    """The robot's start position (2,) and its left direction (2,)."""
    x, y, yaw = scene.robot_start
    return np.array([x, y], dtype=float), np.array([-math.sin(yaw), math.cos(yaw)])


def footprint_distances(scene: Scene) -> np.ndarray:
    """``D: (N, N)``, ``D[o, l]`` = distance (m) from ``o``'s centre to ``l``'s footprint."""
    objs = scene.objects
    centres = np.array([o.xy for o in objs]).reshape(len(objs), 2)
    return np.stack([lm.distance_xy(centres) for lm in objs], axis=1) if objs else np.zeros((0, 0))


def relation_matrices(scene: Scene) -> np.ndarray:
    """``R: (len(RELATIONS), N, N)`` float64 relation degrees (see the module doc)."""
    objs = scene.objects
    n = len(objs)
    R = np.zeros((len(RELATIONS), n, n))
    if n == 0:
        return R
    ri = {r: k for k, r in enumerate(RELATIONS)}
    index = {o.id: k for k, o in enumerate(objs)}
    xy = np.array([o.xy for o in objs])
    D = footprint_distances(scene)
    for a, o in enumerate(objs):
        if o.support is not None and o.support[1] in index:
            rel, sup = o.support
            R[ri[rel if rel in ("on", "in") else "on"], a, index[sup]] = 1.0
        for b, lm in enumerate(objs):
            if a == b or R[ri["on"], a, b] or R[ri["in"], a, b]:
                continue
            over = bool(lm.contains_xy(o.xy))
            if over and abs(o.bottom_z - lm.top_z) < 0.05:
                R[ri["on"], a, b] = 1.0
    # "the nightstand with the glass": the landmark stands on / in the object
    R[ri["with"]] = np.maximum(R[ri["on"]].T, R[ri["in"]].T)
    near = np.exp(-np.maximum(D - NEAR_SLACK, 0.0) / NEAR_SCALE)
    prox = np.exp(-np.maximum(D - SIDE_SLACK, 0.0) / SIDE_SCALE)
    eye = np.eye(n, dtype=bool)
    R[ri["near"]] = np.where(eye, 0.0, near)
    pos, left_dir = viewer(scene)
    for b, lm in enumerate(objs):
        v = lm.xy - pos
        norm = float(np.linalg.norm(v))
        fwd = v / norm if norm > 1e-6 else np.array([-left_dir[1], left_dir[0]])
        left = np.array([-fwd[1], fwd[0]])
        d = xy - lm.xy
        lat = d @ left
        R[ri["left"], :, b] = _sigmoid(lat / 0.1) * prox[:, b]
        R[ri["right"], :, b] = _sigmoid(-lat / 0.1) * prox[:, b]
        front = lm.front if lm.category.has_front else -fwd
        ahead = d @ front
        R[ri["front"], :, b] = _sigmoid(ahead / 0.15) * prox[:, b]
        R[ri["behind"], :, b] = _sigmoid(-ahead / 0.15) * prox[:, b]
    for k in ("left", "right", "front", "behind"):
        R[ri[k]][eye] = 0.0
    return R


def lateral_positions(scene: Scene) -> np.ndarray:
    """``(N,)`` how far left (+) or right (−) each object is, seen from the robot.

    In units of the room's diagonal.
    """
    if not scene.objects:
        return np.zeros(0)
    pos, left = viewer(scene)
    w, d = scene.size
    diag = max(math.hypot(w, d), 1e-6)
    xy = np.array([o.xy for o in scene.objects])
    return (xy - pos) @ left / diag * 2.0
