"""The gradient of the weighted features along a trajectory's base path.

Where a person would drag a waypoint.
"""

from __future__ import annotations

import torch

from coactive_torch.memo import tensor_key
from coactive_torch.planning.cost.features import segment_features, stop_focus
from coactive_torch.planning.cost.scene_tensors import SceneTensors


def inner_waypoint_cost_gradient(
    trajectory, st: SceneTensors, weights: torch.Tensor, *, cache: dict | None = None
) -> torch.Tensor:
    """``g: (T, 2)``: which way a person dragging a waypoint in the top-down view would move it.

    ∂(Σ_s weights·ψ_s)/∂(x, y) of the base at the waypoints strictly inside segments (float64).

    A waypoint inside segment ``s`` enters only ψ_s (the stops' focus points are read
    without gradient), so each segment's rows come from a backward pass through that
    segment alone and equal those of one pass through the whole trajectory. Only the base
    position is differentiated: the arm's forward kinematics is read without a gradient
    (:func:`gripper_positions`), several times cheaper. Rows of the start and of the
    stops, which two segments share, are 0. ``cache`` (a dict the caller keeps for one
    scene and one ``weights``) memoises each segment's rows by its content and focus: a user
    weighing a trajectory scores mostly segments it has seen.

    Args:
        trajectory: A :class:`~coactive_torch.world.trajectory.Trajectory`.
        st: Scene tensors.
        weights: (F,) weights of the features.
        cache: Optional memo, see above.
    """
    q = trajectory.q.detach().double()
    w = weights.detach().double()
    out = torch.zeros(q.shape[0], 2, dtype=q.dtype)
    # Segments not in the cache, by (length, focus given): one backward pass per group (the
    # rows of a batch are independent, so each gets the gradient of its own segment alone).
    groups: dict[tuple, list[tuple[int, int, torch.Tensor, torch.Tensor | None, tuple]]] = {}
    for i, f in enumerate(stop_focus(q, trajectory.keyframes)):
        a, b = trajectory.segment_bounds(i)
        if b - a < 2:
            continue
        seg = q[a : b + 1]
        key = (tensor_key(seg), tensor_key(f))
        g = None if cache is None else cache.get(key)
        if g is not None:
            out[a + 1 : b] = g[1:-1]
        else:
            groups.setdefault((b - a, f is None), []).append((a, b, seg, f, key))
    for (_, no_focus), members in groups.items():
        segs = torch.stack([m[2] for m in members])
        xy = segs[..., 0:2].clone().requires_grad_(True)
        focus = None if no_focus else torch.stack([m[3].double() for m in members])
        with torch.enable_grad():
            x = torch.cat([xy, segs[..., 2:]], dim=-1)
            psi = segment_features(x, st, focus=focus, arm_gradient=False)
            (grads,) = torch.autograd.grad((psi.double() * w).sum(), xy)
        for (a, b, _, _, key), g in zip(members, grads, strict=True):
            if cache is not None:
                cache[key] = g
            out[a + 1 : b] = g[1:-1]
    return out
