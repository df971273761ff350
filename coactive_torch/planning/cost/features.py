"""Trajectory features ψ(τ, scene): pure torch, batched over candidates, differentiable.

PlanIt (Jain, Sharma, Joachims, Saxena, ISRR 2015) and its predecessor (Jain et al.,
"Learning preferences for manipulation tasks from online coactive feedback", IJRR 2015)
score a trajectory by a linear function of hand-designed features of its path, its
interaction with the humans and objects around it, and its end; the weights are
learned from corrections. The features here follow that design for a mobile
manipulator in a household scene. Every feature is a *cost* (≥ 0, higher is worse)
computed per segment (one action) from waypoints ``q: (K, T, 9)``:

=====================  ===========================================================
``length``             base path length (m)
``rotation``           total base heading change (rad)
``smoothness``         Σ (1 − cos θ) over the turns θ of the base path (0 if straight)
``arm_motion``         arm joint-space path length (rad)
``obstacle_proximity`` ∫ ((0.4 − c)₊ / 0.4)² ds, c = grid SDF − footprint radius (m)
``person_proximity``   ∫ Σ_p s_p · exp(−d²/2(R_p/2)²) ds; s_p activity sensitivity,
                       R_p personal radius (1.5 m sleeping, else 1 m) (m)
``view_crossing``      ∫ Σ_p exp(−e²/2·0.3²) ds, e = distance to the line between a
                       person and what they attend to (m)
``behind_person``      ∫ Σ_p exp(−d²/2·0.8²) · [in their back half-plane] ds (m)
``carry_over_person``  while holding: ∫ Σ_p exp(−(d_g − r_p)₊²/2·0.25²) ds_g, d_g the
                       horizontal gripper distance to the person (m)
``carry_over_fragile`` while holding: ∫ Σ_o [gripper over o's footprint + 5 cm] ds_g (m)
``carry_height``       mean gripper height over the carried motion (m; 0 if none)
``goal_not_front``     final pose not on the front side of its target's furniture (0..1)
``goal_reach``         horizontal distance from the final base to the point it serves (m)
``goal_near_person``   Σ_p s_p · [final pose within R_p of p] (smooth)
``goal_blocks_view``   Σ_p [final pose within 0.5 m of p's line of sight] (smooth)
``goal_behind_person`` Σ_p [final pose within 1.6 m, behind p] (smooth)
=====================  ===========================================================

Path integrals are weighted by distance travelled, so they do not depend on how
densely a path is sampled; brackets are smooth (sigmoid) indicators. Goal terms count
only for segments whose base moved (a reach from where the robot already stood
inherits its stop from the previous segment). "Holding" at a waypoint is read from the
gripper opening (closed below ``GRIPPER_CLOSED_BELOW``), so the features apply to any
trajectory, including a user's corrected one.

The target of a stop is what the segment's final pose serves: the given ``focus``
point, else the gripper position if the arm is reaching out, else the object whose
centre lies nearest the robot's heading ray. Its identity is inferred without
gradient; the features are differentiable given it.
"""

from __future__ import annotations

import math
from collections.abc import Callable, Sequence

import torch

from coactive_torch.memo import tensor_key
from coactive_torch.planning.cost.kinematics import gripper_positions
from coactive_torch.planning.cost.scene_tensors import SceneTensors
from coactive_torch.world.robot import (
    ARM,
    CARRY_ARM,
    FOOTPRINT_RADIUS,
    GRIPPER,
    STOW_ARM,
)
from coactive_torch.world.stops import GRIPPER_CLOSED_BELOW, TUCKED_TOLERANCE

FEATURE_NAMES: tuple[str, ...] = (
    "length",
    "rotation",
    "smoothness",
    "arm_motion",
    "obstacle_proximity",
    "person_proximity",
    "view_crossing",
    "behind_person",
    "carry_over_person",
    "carry_over_fragile",
    "carry_height",
    "goal_not_front",
    "goal_reach",
    "goal_near_person",
    "goal_blocks_view",
    "goal_behind_person",
)
"""Stable feature names; configs and hidden user weights refer to features by these."""
NUM_FEATURES = len(FEATURE_NAMES)
FEATURE_INDEX = {n: i for i, n in enumerate(FEATURE_NAMES)}
STOP_FEATURES: tuple[str, ...] = tuple(n for n in FEATURE_NAMES if n.startswith("goal_"))
"""Features of where a segment ends (its stop); the rest describe the motion to it."""
PATH_FEATURES: tuple[str, ...] = tuple(n for n in FEATURE_NAMES if n not in STOP_FEATURES)
"""Features of the motion (base path, arm path, what is carried where)."""


def feature_mask(names) -> torch.Tensor:
    """(F,) bool mask selecting ``names`` among :data:`FEATURE_NAMES`."""
    mask = torch.zeros(NUM_FEATURES, dtype=torch.bool)
    for n in names:
        mask[FEATURE_INDEX[n]] = True
    return mask


CLEARANCE_RANGE = 0.4
"""Footprint clearance (m) below which ``obstacle_proximity`` grows."""
VIEW_WIDTH = 0.3
BEHIND_RANGE = 0.8
CARRY_PERSON_RANGE = 0.25
FRAGILE_MARGIN = 0.05
MOVED = 0.05
"""Base path length (m) above which a segment's stop counts as its own."""
_EPS = 1e-9


def _norm(v: torch.Tensor) -> torch.Tensor:
    """Euclidean norm over the last axis, smooth at 0 (exactly 0 there)."""
    return torch.sqrt((v * v).sum(-1) + _EPS * _EPS) - _EPS


# torch's SIMD and scalar loops of ``sigmoid`` and ``atan2`` round differently, so their value for
# one element depends on where it sits in a tensor (and a row's features on the batch around it).
# The forms below use only operations whose every element is computed the same way (exp,
# arithmetic, rounding): a segment's ψ is then bit for bit the same alone or in any batch.
_TWO_PI = 2.0 * math.pi
_SIGMOID_RANGE = 40.0
"""Beyond ±this the logistic is 0 or 1 to double precision.

Clamped: no overflow, no NaN gradient.
"""


def _sigmoid(x: torch.Tensor) -> torch.Tensor:
    """The logistic function, batch-invariant (see above)."""
    return 1.0 / (1.0 + torch.exp(-x.clamp(-_SIGMOID_RANGE, _SIGMOID_RANGE)))


def _wrap(a: torch.Tensor) -> torch.Tensor:
    """Angles wrapped to [−π, π], batch-invariant (see above)."""
    return a - _TWO_PI * torch.round(a / _TWO_PI)


def _turning(d: torch.Tensor) -> torch.Tensor:
    """(K, T-1, 2) steps -> (K,) Σ (1 − cos θ) over the turns θ between consecutive non-zero steps.

    Zero for a straight line, θ²/2 for small turns, 2 for a reversal; smooth in the
    waypoints (|θ| itself has a kink at every straight-through waypoint). Resampling a
    polyline adds only straight-through points, so the sum depends on its corners only.
    """
    u, v = d[:, :-1], d[:, 1:]
    nu, nv = (u * u).sum(-1), (v * v).sum(-1)
    ok = (nu > 1e-8) & (nv > 1e-8)
    one = torch.ones_like(nu)
    cos = (u * v).sum(-1) / torch.sqrt(torch.where(ok, nu * nv, one))
    return torch.where(ok, 1.0 - cos, torch.zeros_like(cos)).sum(-1)


def _segment_distance(x: torch.Tensor, a: torch.Tensor, b: torch.Tensor) -> torch.Tensor:
    """Distance from points x (..., P, 2) to segments a→b (P, 2)."""
    ab = b - a
    t = (((x - a) * ab).sum(-1) / ((ab * ab).sum(-1) + 1e-9)).clamp(0.0, 1.0)
    return _norm(x - (a + t[..., None] * ab))


def _behind(x: torch.Tensor, st: SceneTensors) -> tuple[torch.Tensor, torch.Tensor]:
    """Distance (…, P) to each person and a smooth "in their back half-plane" indicator."""
    rel = x[..., None, :] - st.person_xy
    d = _norm(rel)
    along = (rel * st.person_facing).sum(-1)
    return d, _sigmoid((-0.3 * d - along) / 0.1)


def _tucked(arm: torch.Tensor) -> torch.Tensor:
    """(…, 5) -> (…,) whether the arm is within ``TUCKED_TOLERANCE`` of stow or carry."""
    stow = torch.tensor(STOW_ARM, dtype=arm.dtype)
    carry = torch.tensor(CARRY_ARM, dtype=arm.dtype)
    d = torch.minimum((arm - stow).norm(dim=-1), (arm - carry).norm(dim=-1))
    return d < TUCKED_TOLERANCE


def infer_targets(
    q_final: torch.Tensor, gripper_final: torch.Tensor, st: SceneTensors, focus: torch.Tensor | None
) -> tuple[torch.Tensor, torch.Tensor, torch.Tensor]:
    """What each final pose serves (no gradient).

    Args:
        q_final: (K, 9) final configurations.
        gripper_final: (K, 3) their gripper positions.
        st: Scene tensors.
        focus: (K, 3) given focus points, or ``None``.

    Returns:
        (focus (K, 3), target object index (K,) (-1 = none), has target (K,) bool).
    """
    with torch.no_grad():
        k = q_final.shape[0]
        n = st.obj_center.shape[0]
        if n == 0:
            return (
                torch.zeros(k, 3, dtype=q_final.dtype),
                torch.full((k,), -1),
                torch.zeros(k, dtype=torch.bool),
            )
        reaching = ~_tucked(q_final[:, ARM])
        pt = (
            focus
            if focus is not None
            else torch.where(reaching[:, None], gripper_final, torch.zeros_like(gripper_final))
        )
        # Nearest box to the point (for given or gripper focus).
        loc = pt[:, None, :2] - st.obj_center[:, :2]
        c, s = st.obj_cs[:, 0], st.obj_cs[:, 1]
        lx = (loc[..., 0] * c + loc[..., 1] * s).abs() - st.obj_half[:, 0]
        ly = (-loc[..., 0] * s + loc[..., 1] * c).abs() - st.obj_half[:, 1]
        lz = (pt[:, None, 2] - st.obj_center[:, 2]).abs() - st.obj_half[:, 2]
        box_d = torch.stack([lx, ly, lz], -1).clamp_min(0).norm(dim=-1)  # (K, N)
        by_point = box_d.argmin(dim=1)
        # Heading ray (for a tucked arm and no focus): object centre nearest the ray ahead.
        head = torch.stack([torch.cos(q_final[:, 2]), torch.sin(q_final[:, 2])], -1)
        v = st.obj_center[None, :, :2] - q_final[:, None, :2]
        along = (v * head[:, None]).sum(-1)
        perp = (v[..., 0] * head[:, None, 1] - v[..., 1] * head[:, None, 0]).abs()
        score = perp + 0.05 * along + torch.where((along > 0.05) & (along < 3.0), 0.0, 1e6)
        by_ray = score.argmin(dim=1)
        ray_ok = score.min(dim=1).values < 1e5
        use_point = reaching if focus is None else torch.ones(k, dtype=torch.bool)
        idx = torch.where(use_point, by_point, by_ray)
        has = use_point | ray_ok
        fpt = torch.where(use_point[:, None], pt, st.obj_center[idx])
        return fpt, torch.where(has, idx, torch.full_like(idx, -1)), has


def segment_features(
    q: torch.Tensor,
    st: SceneTensors,
    *,
    focus: torch.Tensor | None = None,
    arm_gradient: bool | None = None,
) -> torch.Tensor:
    """ψ of trajectory segments.

    Args:
        q: (K, T, 9) (or (T, 9)) waypoints of K candidate segments, T ≥ 2.
        st: Scene tensors (see :class:`SceneTensors`), any dtype (cast to ``q``'s).
        focus: (3,) or (K, 3) point the segment's final pose serves (e.g. the next
            action's interaction point); ``None`` infers it (see module doc).
        arm_gradient: Whether a gradient flows through the arm joints' forward kinematics
            (see :func:`gripper_positions`); default: if ``q`` requires grad.

    Returns:
        (K, F) features in :data:`FEATURE_NAMES` order (or (F,) for a single segment).
    """
    single = q.ndim == 2
    if single:
        q = q[None]
    k, t, _ = q.shape
    dt = q.dtype
    if t < 2:
        q = torch.cat([q, q], dim=1)
    xy, yaw, arm = q[..., 0:2], q[..., 2], q[..., ARM]
    d = xy[:, 1:] - xy[:, :-1]
    ds = _norm(d)  # (K, T-1)
    mid = 0.5 * (xy[:, 1:] + xy[:, :-1])
    pxy = st.person_xy.to(dt)
    sens = st.person_sensitivity.to(dt)
    personal = st.person_personal.to(dt)
    attends = st.attends.to(dt)
    feats: dict[str, torch.Tensor] = {}

    # --- efficiency
    length = ds.sum(-1)
    feats["length"] = length
    dyaw = _wrap(yaw[:, 1:] - yaw[:, :-1])
    feats["rotation"] = (torch.sqrt(dyaw * dyaw + _EPS * _EPS) - _EPS).sum(-1)
    feats["smoothness"] = _turning(d)
    feats["arm_motion"] = _norm(arm[:, 1:] - arm[:, :-1]).sum(-1)

    # --- clearance (grid SDF, bilinear, differentiable in xy)
    clear = st.grid.clearance(mid) - FOOTPRINT_RADIUS
    feats["obstacle_proximity"] = (
        (torch.relu(CLEARANCE_RANGE - clear) / CLEARANCE_RANGE) ** 2 * ds
    ).sum(-1)

    # --- people along the path
    if st.num_people:
        dp = _norm(mid[..., None, :] - pxy)  # (K, T-1, P)
        sigma = personal / 2
        feats["person_proximity"] = (
            (sens * torch.exp(-(dp**2) / (2 * sigma**2))).sum(-1) * ds
        ).sum(-1)
        e = _segment_distance(mid[..., None, :], pxy, st.attend_xy.to(dt))
        feats["view_crossing"] = (
            (attends * torch.exp(-(e**2) / (2 * VIEW_WIDTH**2))).sum(-1) * ds
        ).sum(-1)
        db, back = _behind(mid, _cast(st, dt))
        feats["behind_person"] = (
            (torch.exp(-(db**2) / (2 * BEHIND_RANGE**2)) * back).sum(-1) * ds
        ).sum(-1)
    else:
        for n in ("person_proximity", "view_crossing", "behind_person"):
            feats[n] = torch.zeros(k, dtype=dt)

    # --- what the gripper does while holding (forward kinematics)
    holding = (q[..., GRIPPER] < GRIPPER_CLOSED_BELOW).detach()
    step_hold = (holding[:, 1:] & holding[:, :-1]).to(dt)
    if bool(step_hold.any()):
        g = gripper_positions(q, arm_gradient=arm_gradient)  # (K, T, 3)
        dg = _norm(g[:, 1:] - g[:, :-1]) * step_hold
        gm = 0.5 * (g[:, 1:] + g[:, :-1])
        if st.num_people:
            dgp = _norm(gm[..., None, :2] - pxy)
            over = torch.exp(
                -(torch.relu(dgp - st.person_radius.to(dt)) ** 2) / (2 * CARRY_PERSON_RANGE**2)
            )
            feats["carry_over_person"] = (over.sum(-1) * dg).sum(-1)
        else:
            feats["carry_over_person"] = torch.zeros(k, dtype=dt)
        feats["carry_over_fragile"] = (_over_fragile(gm[..., :2], st, dt) * dg).sum(-1)
        feats["carry_height"] = (gm[..., 2] * dg).sum(-1) / (dg.sum(-1) + 1e-3)
        g_final = g[:, -1]
    else:
        for n in ("carry_over_person", "carry_over_fragile", "carry_height"):
            feats[n] = torch.zeros(k, dtype=dt)
        # The stop's gripper matters only where the arm reaches out (see infer_targets).
        reaching = ~_tucked(q[:, -1, ARM].detach())
        g_final = (
            gripper_positions(q[:, -1], arm_gradient=arm_gradient)
            if bool(reaching.any())
            else torch.zeros(k, 3, dtype=dt)
        )

    # --- the stop
    qf = q[:, -1]
    xf = qf[:, 0:2]
    moved = (length > MOVED).detach().to(dt)
    fk_focus = None
    if focus is not None:
        fk_focus = torch.as_tensor(focus, dtype=dt).reshape(-1, 3).expand(k, 3)
    fpt, idx, has = infer_targets(qf.detach(), g_final.detach(), _cast(st, dt), fk_focus)
    has_t = has.to(dt)
    feats["goal_reach"] = moved * has_t * _norm(xf - fpt[:, :2].to(dt))
    feats["goal_not_front"] = moved * _not_front(xf, idx, st, dt)
    if st.num_people:
        dfp = _norm(xf[:, None, :] - pxy)
        feats["goal_near_person"] = moved * (sens * _sigmoid((personal - dfp) / 0.1)).sum(-1)
        ef = _segment_distance(xf[:, None, :], pxy, st.attend_xy.to(dt))
        feats["goal_blocks_view"] = moved * (attends * _sigmoid((0.5 - ef) / 0.08)).sum(-1)
        dfb, backf = _behind(xf, _cast(st, dt))
        feats["goal_behind_person"] = moved * (_sigmoid((1.6 - dfb) / 0.1) * backf).sum(-1)
    else:
        for n in ("goal_near_person", "goal_blocks_view", "goal_behind_person"):
            feats[n] = torch.zeros(k, dtype=dt)

    out = torch.stack([feats[n] for n in FEATURE_NAMES], dim=-1)
    return out[0] if single else out


def _cast(st: SceneTensors, dt: torch.dtype) -> SceneTensors:
    """``st`` with the float tensors used in inference/people terms in dtype ``dt``."""
    if st.person_xy.dtype == dt:
        return st
    from dataclasses import replace

    return replace(
        st,
        person_xy=st.person_xy.to(dt),
        person_facing=st.person_facing.to(dt),
        obj_center=st.obj_center.to(dt),
        obj_half=st.obj_half.to(dt),
        obj_cs=st.obj_cs.to(dt),
    )


def _over_fragile(pts: torch.Tensor, st: SceneTensors, dt: torch.dtype) -> torch.Tensor:
    """Smooth count (…,) of fragile footprints each point lies over.

    The footprints are grown by ``FRAGILE_MARGIN``.
    """
    if st.fragile_xy.shape[0] == 0:
        return torch.zeros(pts.shape[:-1], dtype=dt)
    rel = pts[..., None, :] - st.fragile_xy.to(dt)
    c, s = st.fragile_cs[:, 0].to(dt), st.fragile_cs[:, 1].to(dt)
    lx = rel[..., 0] * c + rel[..., 1] * s
    ly = -rel[..., 0] * s + rel[..., 1] * c
    half = st.fragile_half.to(dt) + FRAGILE_MARGIN
    ax = torch.sqrt(lx * lx + 1e-6)
    ay = torch.sqrt(ly * ly + 1e-6)
    return (_sigmoid((half[:, 0] - ax) / 0.03) * _sigmoid((half[:, 1] - ay) / 0.03)).sum(-1)


def _not_front(
    xf: torch.Tensor, idx: torch.Tensor, st: SceneTensors, dt: torch.dtype
) -> torch.Tensor:
    """(K,) smooth indicator that xf (K, 2) is not in front of its target's footprint owner."""
    valid = idx >= 0
    owner = st.owner[idx.clamp_min(0)]
    front = st.has_front[owner] & valid
    c = st.obj_center[owner, :2].to(dt)
    cs = st.obj_cs[owner].to(dt)
    hx = st.obj_half[owner, 0].to(dt)
    local_x = ((xf - c) * cs).sum(-1)
    in_front = _sigmoid((local_x - hx - 0.1) / 0.05)
    return front.to(dt) * (1.0 - in_front)


def stop_focus(trajectory_q: torch.Tensor, keyframes: tuple[int, ...]) -> list[torch.Tensor | None]:
    """Per segment, the point its stop serves.

    That is the point the next segment reaches out to from the stop without moving.

    This mirrors the planner, which gives a NAVIGATE segment the interaction point of
    the manipulation that follows from the same spot.
    """
    q = trajectory_q.detach()
    starts = [0, *keyframes[:-1]]
    out: list[torch.Tensor | None] = [None] * len(keyframes)
    if len(keyframes) < 2:
        return out
    kq = q[list(keyframes)]
    tucked = _tucked(kq[:, ARM])
    grip = gripper_positions(kq)
    for i in range(len(keyframes) - 1):
        a, b = starts[i + 1], keyframes[i + 1]
        moved = float(_norm(q[a + 1 : b + 1, 0:2] - q[a:b, 0:2]).sum()) if b > a else 0.0
        if bool(tucked[i]) and not bool(tucked[i + 1]) and moved <= MOVED:
            out[i] = grip[i + 1]
    return out


def _segment_rows(
    pieces: Sequence[tuple[torch.Tensor, torch.Tensor | None]],
    tensors: Callable[[torch.dtype], SceneTensors],
    cache: dict | None,
) -> list[torch.Tensor]:
    """ψ rows (F,) of ``(segment (T, 9), focus (3,) or None)`` pieces, without gradient.

    Each computed against ``tensors(segment dtype)`` (as a call on that segment alone would be).

    Rows found in ``cache`` (by segment content and focus) are reused; the others are computed
    in one :func:`segment_features` batch per (length, dtype, focus given) and stored. A row
    does not depend on the batch it is computed in (every feature is a per-row reduction;
    ``tests/test_planning_features.py`` checks batched == one by one bit for bit), so a
    result never depends on what the cache held.
    """
    rows: list[torch.Tensor | None] = [None] * len(pieces)
    keys = [(tensor_key(seg), tensor_key(f)) for seg, f in pieces]
    groups: dict[tuple, dict[tuple, list[int]]] = {}
    for i, ((seg, f), key) in enumerate(zip(pieces, keys, strict=True)):
        row = cache.get(key) if cache is not None else None
        if row is not None:
            rows[i] = row
        else:
            groups.setdefault((seg.shape[0], seg.dtype, f is None), {}).setdefault(key, []).append(
                i
            )
    for (_, dtype, no_focus), members in groups.items():
        first = [idx[0] for idx in members.values()]
        q = torch.stack([pieces[i][0] for i in first])
        focus = None if no_focus else torch.stack([pieces[i][1].to(q.dtype) for i in first])
        out = segment_features(q, tensors(dtype), focus=focus).detach()
        for row, (key, idx) in zip(out, members.items(), strict=True):
            if cache is not None:
                cache[key] = row
            for i in idx:
                rows[i] = row
    return rows  # type: ignore[return-value]


def _pieces(trajectory) -> list[tuple[torch.Tensor, torch.Tensor | None]]:
    return list(
        zip(trajectory.segments(), stop_focus(trajectory.q, trajectory.keyframes), strict=True)
    )


def trajectory_segment_features(
    trajectory, st: SceneTensors, *, cache: dict | None = None
) -> torch.Tensor:
    """Per-segment features (S, F) of a :class:`~coactive_torch.world.trajectory.Trajectory`.

    Differentiable in ``q``.

    ``cache`` (a dict the caller keeps for one scene) memoises rows by segment content and
    focus, for callers that score many trajectories differing in one segment (a simulated
    user weighing its candidate edits); cached rows carry no gradient, so pass it only
    under ``torch.no_grad()``.
    """
    if cache is None:
        return torch.stack(
            [segment_features(seg, st, focus=f) for seg, f in _pieces(trajectory)], dim=0
        )
    return torch.stack(_segment_rows(_pieces(trajectory), lambda _: st, cache), dim=0)


def trajectories_segment_features(
    trajectories: Sequence,
    tensors: Callable[[torch.dtype], SceneTensors],
    *,
    cache: dict | None = None,
) -> list[torch.Tensor]:
    """:func:`trajectory_segment_features` of many trajectories at once (no gradient).

    ``tensors(dtype)``: the scene's tensors for each trajectory's dtype. The segments none of them
    shares with ``cache`` are computed in a few batches.
    """
    pieces = [_pieces(t) for t in trajectories]
    rows = _segment_rows([p for ps in pieces for p in ps], tensors, cache)
    out, at = [], 0
    for ps in pieces:
        out.append(torch.stack(rows[at : at + len(ps)], dim=0))
        at += len(ps)
    return out
