"""Re-planning a segment through a user's correction.

PlanIt: the planner's own version of the edit.

A co-active user corrects a shown segment by dragging one waypoint of it across the floor
(go round the other side of the coffee table) or by dragging its stop (stop on the front
side of the sofa). A drag leaves kinks no planner would make, so learning from the edited
waypoints themselves would teach the cost to like kinks; mapping the edit onto the
closest *existing* candidate (``attribution.attributor``) rarely changes anything for a
small drag. Here the segment is planned again with the planner's own machinery, through
what the user showed:

* **via point**: the corrected base path and the chosen candidate's are resampled by arc
  length; the chosen path is carried along to the corrected segment's ends (shifted by
  the start and stop displacements, in proportion to arc length, so a dragged stop alone
  is not read as a path edit); the corrected point farthest from that reference path is
  the via point, if it is at least :data:`MIN_DISPLACEMENT` away. A via point where the
  base does not fit moves to the nearest free cell of the start's free-space component.
* **end**: if the corrected stop moved at least :data:`MIN_DISPLACEMENT` from the chosen
  end and the base pose there - facing the segment's focus (a NAVIGATE followed by a
  reach from its stop) or target, as the approach poses do - is valid (the planner's
  base test, carrying included, in the start's component), the segment ends there; a
  goal option within 2 cm is taken as is. A manipulation must still reach its
  interaction point from there (IK, collision-free, the carry posture fitting after a
  PICK); else the segment ends at the goal option nearest the dragged stop. An unusable
  stop keeps the chosen candidate's end.
* **motion**: start → via → end with the plain feasibility planner (RRTConnect +
  ``PathSimplifier``), one seeded solve per leg (seeds: ``stable_seed`` of the planner
  seed, scene, action, start, corrected path and end); a leg the budget misses takes the
  grid route (:mod:`.route`), as candidate generation does. If the planned path still
  strays from the corrected one by ``MIN_DISPLACEMENT`` or more, the corrected point
  farthest from it becomes one more via point (at most :data:`MAX_VIAS`), kept only if
  the path gets closer to the corrected one. The path is resampled and its headings set
  exactly as a candidate's base phase (``phases._base_motion``).
* **assembly**: the candidate layout (tuck, drive, reach, act) with the chosen candidate's
  tuck phase; its reach and act phases if the end did not move, else a reach planned at
  the new stop as candidates plan theirs. Every waypoint is checked in pybullet with the
  segment's exemptions (those of its action and of the previous one) before it is
  returned; the features are ``segment_features`` with the segment's focus, as the pool's.

Arm-only segments (the base does not move) are out of scope: ``None``.
"""

from __future__ import annotations

import itertools
import math
from dataclasses import dataclass

import numpy as np
import torch

from coactive_torch.planning.angles import heading_to, wrap_angle
from coactive_torch.planning.candidates.generate import _assemble
from coactive_torch.planning.candidates.phases import (
    _final_arm,
    _routed,
    arm_motion,
    base_waypoints,
)
from coactive_torch.planning.config import PlannerConfig
from coactive_torch.planning.cost.features import segment_features
from coactive_torch.planning.goals.reach import BASE_MATCH
from coactive_torch.planning.goals.resolve import (
    GoalOption,
    SegmentGoal,
    _arm_options,
    _reachable,
    carry_fits,
)
from coactive_torch.planning.ompl.common import stable_seed
from coactive_torch.planning.ompl.mobile_base import plan_base_path
from coactive_torch.planning.validity.base import make_base_validity
from coactive_torch.planning.workspace import PlanningWorkspace, workspace_for
from coactive_torch.world.context import SceneContext
from coactive_torch.world.domain import SymbolicState
from coactive_torch.world.robot import ARM, BASE, CARRY_ARM, N_DOF, STOW_ARM

MIN_DISPLACEMENT = 0.1
"""Displacement (m) of a waypoint or of the stop below which the correction is ignored."""
RESAMPLE = 64
"""Points per base path when comparing the corrected path with a planned one (by arc length)."""
MAX_VIAS = 2
"""Via points at most: the user's farthest deviation.

Then where the planned path still strays most.
"""
MOVED = 1e-3
"""Base path length (m) below which a segment counts as not driving."""


@dataclass(frozen=True)
class ReplannedCandidate:
    """The planner's own version of a corrected segment.

    Attributes:
        q: (T_seg, 9) waypoints in the candidate layout (float32, like the pool's).
        features: (F,) ψ, computed as the pool's (``segment_features`` with the segment's focus).
        reached: Whether it attains the goal: the motions are exact and the stop serves the
            action (NAVIGATE: the goal had a reachable place to stand; a manipulation: the
            gripper reaches the interaction point from the stop).
        via: (2,) the via point the base passes through (the user's farthest deviation; a second
            one, if any, is in ``note``), or ``None``.
        end_moved: The stop is not the chosen candidate's.
        note: How it was made (end rule used, fallbacks).
    """

    q: torch.Tensor
    features: torch.Tensor
    reached: bool
    via: torch.Tensor | None
    end_moved: bool
    note: str = ""


# ------------------------------------------------------------------ geometry
def arc_resample(xy: np.ndarray, n: int = RESAMPLE) -> np.ndarray:
    """(n, 2) points evenly spaced by arc length along the polyline ``xy`` (T, 2)."""
    xy = np.asarray(xy, dtype=float).reshape(-1, 2)
    seg = np.linalg.norm(np.diff(xy, axis=0), axis=1)
    total = float(seg.sum())
    if len(xy) == 1 or total <= 1e-9:
        return np.repeat(xy[:1], n, axis=0)
    cum = np.concatenate([[0.0], np.cumsum(seg)])
    s = np.linspace(0.0, total, n)
    e = np.clip(np.searchsorted(cum, s, side="right") - 1, 0, len(seg) - 1)
    f = ((s - cum[e]) / np.maximum(seg[e], 1e-12))[:, None]
    out = xy[e] + f * (xy[e + 1] - xy[e])
    out[-1] = xy[-1]
    return out


def distance_to_polyline(pts: np.ndarray, line: np.ndarray) -> np.ndarray:
    """(N,) distance of each point (N, 2) to the polyline ``line`` (M, 2)."""
    pts = np.asarray(pts, dtype=float).reshape(-1, 2)
    line = np.asarray(line, dtype=float).reshape(-1, 2)
    if len(line) == 1:
        return np.linalg.norm(pts - line[0], axis=1)
    a, b = line[:-1], line[1:]
    ab = b - a
    den = np.maximum((ab * ab).sum(-1), 1e-18)
    t = np.clip(((pts[:, None, :] - a) * ab).sum(-1) / den, 0.0, 1.0)
    proj = a + t[..., None] * ab
    return np.linalg.norm(pts[:, None, :] - proj, axis=-1).min(axis=1)


def mean_path_distance(
    a: np.ndarray | torch.Tensor, b: np.ndarray | torch.Tensor, n: int = RESAMPLE
) -> float:
    """Mean distance (m) between two base paths (T, ≥2).

    Each is resampled by arc length to ``n`` points.
    """
    ra = arc_resample(np.asarray(torch.as_tensor(a).detach().double()[:, :2]), n)
    rb = arc_resample(np.asarray(torch.as_tensor(b).detach().double()[:, :2]), n)
    return float(np.linalg.norm(ra - rb, axis=1).mean())


def farthest_deviation(
    corrected_xy: np.ndarray, reference_xy: np.ndarray
) -> tuple[np.ndarray, float]:
    """The point of the corrected path (arc-length resampled) farthest from ``reference_xy``.

    Also that distance.
    """
    pts = arc_resample(corrected_xy)
    d = distance_to_polyline(pts, reference_xy)
    i = int(np.argmax(d))
    return pts[i], float(d[i])


def carried_reference(
    chosen_xy: np.ndarray, start_shift: np.ndarray, end_shift: np.ndarray
) -> np.ndarray:
    """The chosen base path (arc-length resampled) carried along to moved ends.

    It is carried linearly in arc length.
    """
    ref = arc_resample(chosen_xy)
    f = np.linspace(0.0, 1.0, len(ref))[:, None]
    return ref + (1.0 - f) * start_shift[None] + f * end_shift[None]


# -------------------------------------------------------------------- motion
def _through(
    ws: PlanningWorkspace,
    goal: SegmentGoal,
    start: np.ndarray,
    vias: list[np.ndarray],
    end: np.ndarray,
    seed: int,
    cfg: PlannerConfig,
) -> tuple[np.ndarray | None, str]:
    """Base waypoints (n_base + 1, 3) start → vias → end, as a candidate's base phase.

    Or None, and why.

    ``vias`` are full poses (3,), in order. Each leg is one budgeted solve of the feasibility
    planner, else the grid route (``phases._routed``). Resampling, headings and the
    re-check of the resampled waypoints follow ``phases._base_motion``.
    """
    planner = cfg.base_planners[0]
    carry_exempt = frozenset({goal.held}) if goal.held else frozenset()
    valid = make_base_validity(ws.geometry, carrying=goal.holding, exempt=carry_exempt)
    s = np.asarray(start, dtype=float)
    prefix: list[np.ndarray] = []
    note = ""
    if not valid(*map(float, s)):
        esc = ws.nearest_in_component_any(s[:2])
        if esc is None:
            return None, "start blocked, no free space"
        prefix = [s]
        s = np.array([esc[0], esc[1], s[2]])
        note = "escaped a blocked start"
    stops = [s, *vias, np.asarray(end, dtype=float)]
    parts: list[np.ndarray] = []
    for k, (frm, to) in enumerate(itertools.pairwise(stops)):
        sd = stable_seed(seed, "leg", k)
        res = plan_base_path(
            valid,
            ws.scene.bounds,
            frm,
            to,
            planner=planner,
            seed=sd,
            iterations=cfg.base_iterations,
            time_cap=cfg.time_cap,
            resolution=cfg.resolution,
        )
        if not res.exact:
            res = _routed(ws, goal, valid, frm, to, cfg)
            if not res.exact:
                return None, f"no base path for leg {k}"
            note = "; ".join(x for x in (note, res.planner) if x)
        parts.append(res.states if k == 0 else res.states[1:])
    states = (
        np.concatenate([np.asarray(prefix).reshape(-1, 3), *parts])
        if prefix
        else np.concatenate(parts)
    )
    path, problem = base_waypoints(states, goal, valid, cfg, snap=not prefix)
    if problem is not None:
        return None, problem
    path[-1] = end  # exactly the goal pose (OMPL hands its heading back wrapped to [-π, π))
    return path, note


def _via_pose(
    ws: PlanningWorkspace,
    goal: SegmentGoal,
    start: np.ndarray,
    via_xy: np.ndarray,
    end: np.ndarray,
    label: int,
    tangent: float,
) -> np.ndarray | None:
    """A valid base pose (3,) at (or, if the base does not fit there, nearest to) ``via_xy``."""
    carry_exempt = frozenset({goal.held}) if goal.held else frozenset()
    valid = make_base_validity(ws.geometry, carrying=goal.holding, exempt=carry_exempt)
    d0 = float(np.hypot(*(via_xy - start[:2])))
    d1 = float(np.hypot(*(end[:2] - via_xy)))
    f = d0 / (d0 + d1) if d0 + d1 > 1e-9 else 0.5
    steady = wrap_angle(float(start[2]) + f * wrap_angle(float(end[2]) - float(start[2])))
    straight = heading_to(start[:2], end[:2])
    yaws = [steady, tangent, straight, *(k * math.pi / 4 - math.pi for k in range(8))]

    def heading(x: float, y: float) -> float | None:
        return next((a for a in yaws if valid(x, y, a)), None)

    x, y = float(via_xy[0]), float(via_xy[1])
    if ws.component_at(x, y) == label:
        a = heading(x, y)
        if a is not None:
            return np.array([x, y, a])
    if not label:
        return None
    xy = ws.nearest_in_component(label, via_xy, accept=lambda x, y: heading(x, y) is not None)
    if xy is None:
        return None
    a = heading(float(xy[0]), float(xy[1]))
    return None if a is None else np.array([float(xy[0]), float(xy[1]), a])


# ---------------------------------------------------------------------- ends
@dataclass(frozen=True)
class _End:
    base: np.ndarray
    arms: tuple[np.ndarray, ...]  # reach poses at ``base`` (manipulation)
    reached: bool
    moved: bool
    note: str


def _state_before(ctx: SceneContext, plan, index: int) -> SymbolicState:
    state = SymbolicState.initial(ctx.scene)
    for a in plan.sequence[:index]:
        state = ctx.domain.apply(state, a)
    return state


def _moved_end(
    ws: PlanningWorkspace,
    ctx: SceneContext,
    goal: SegmentGoal,
    state: SymbolicState,
    start: np.ndarray,
    xy: np.ndarray,
) -> _End | None:
    """The stop at the dragged position ``xy`` (2,), or None if the base pose there is not valid.

    A goal option within ``BASE_MATCH`` is taken as is. A manipulation that cannot reach
    from there ends at the goal option nearest ``xy``.
    """
    for o in goal.options:
        if float(np.hypot(*(o.base[:2] - xy))) <= BASE_MATCH[0]:
            return _End(
                np.asarray(o.base, dtype=float),
                tuple(o.arms),
                bool(o.reached),
                True,
                "dragged onto a goal option",
            )
    manip = goal.action.name != "NAVIGATE"
    point = goal.target_point if manip or goal.focus is None else goal.focus
    base = np.array([float(xy[0]), float(xy[1]), heading_to(xy, point)])
    ok, _label = _reachable(ws, start, [GoalOption(base, "dragged", (), True)], goal.held)
    if not ok:
        return None
    if not manip:
        return _End(base, (), not goal.fallback, True, "stop where the user dragged it")
    action = goal.action
    prefer = np.asarray(CARRY_ARM if goal.holding else STOW_ARM)
    arms = _arm_options(ws, ws.reach.from_base(base, action), goal.exempt, prefer, goal.held)
    after = ctx.domain.apply(state, action)
    picks = after.holding is not None and state.holding is None
    if arms and (not picks or carry_fits(ws, base, goal.exempt | {after.holding})):
        return _End(base, arms, True, True, "stop where the user dragged it")
    # The dragged stand cannot serve the action: the goal option nearest to it.
    if not goal.options:
        return None
    near = min(goal.options, key=lambda o: float(np.hypot(*(o.base[:2] - xy))))
    return _End(
        np.asarray(near.base, dtype=float),
        tuple(near.arms),
        bool(near.reached),
        True,
        "dragged stop cannot reach: nearest goal option",
    )


def checked_candidate(
    ws: PlanningWorkspace, plan, index: int, waypoints: np.ndarray
) -> tuple[torch.Tensor, torch.Tensor] | None:
    """``(q (T_seg, 9) float32, features (F,))`` of a made-up candidate for segment ``index``.

    Checked like any candidate, in pybullet itself, with the action's and the previous action's
    exemptions (``None`` if a waypoint collides); its features are computed as the pool's
    (``segment_features`` with the segment's focus).
    """
    goal: SegmentGoal = plan.segments[index].goal
    q = torch.tensor(waypoints, dtype=torch.float32)
    prev = plan.segments[index - 1].goal.exempt if index > 0 else frozenset()
    exempt = goal.exempt | prev
    for w in q.double().numpy():
        if ws.in_collision(w, ignore=exempt):
            return None
    with torch.no_grad():
        focus = None if goal.focus is None else torch.as_tensor(goal.focus, dtype=q.dtype)
        feats = segment_features(q, ws.tensors(q.dtype), focus=focus)
    return q, feats


def corrected_input(plan, index: int, corrected_segment) -> torch.Tensor:
    """``corrected_segment`` as a float64 (T, 9) tensor, after checking it and ``index``.

    Raises:
        IndexError: if ``index`` is not a segment of ``plan``.
        ValueError: if ``corrected_segment`` is not a finite (T, 9) tensor with T ≥ 1.
    """
    if not 0 <= index < len(plan.segments):
        raise IndexError(f"segment {index} out of range ({len(plan.segments)} segments)")
    corr = torch.as_tensor(corrected_segment).detach().double()
    if (
        corr.ndim != 2
        or corr.shape[1] != N_DOF
        or corr.shape[0] < 1
        or not bool(torch.isfinite(corr).all())
    ):
        raise ValueError(
            f"corrected_segment must be a finite (T, {N_DOF}) tensor, got {tuple(corr.shape)}"
        )
    return corr


# ---------------------------------------------------------------------- main
def replan_through(
    planner, plan, index: int, corrected_segment: torch.Tensor, ctx: SceneContext
) -> ReplannedCandidate | None:
    """The segment ``index`` of ``plan`` re-planned through the user's correction (see module doc).

    Args:
        planner: The :class:`~coactive_torch.planning.planner.TrajectoryPlanner` that made ``plan``
            (its config is used).
        plan: The learner's :class:`~coactive_torch.planning.planner.PlanResult`.
        index: The segment.
        corrected_segment: (T, 9) the user's version of that segment (same start; waypoints
            dragged in base x, y; possibly its stop moved in x, y).
        ctx: The scene context ``plan`` was made in.

    Returns:
        The re-planned candidate, or ``None`` if nothing was displaced enough, the segment
        does not drive (arm only), or no valid path was found.

    Raises:
        IndexError: if ``index`` is not a segment of ``plan``.
        ValueError: if ``corrected_segment`` is not a finite (T, 9) tensor.
    """
    corr = corrected_input(plan, index, corrected_segment)
    cfg: PlannerConfig = planner.config
    sp = plan.segments[index]
    goal: SegmentGoal = sp.goal
    chosen = sp.best.detach().double().numpy()
    if goal.stay or not goal.options or chosen.shape[0] != cfg.waypoints:
        return None
    chosen_xy = chosen[:, :2]
    if float(np.linalg.norm(np.diff(chosen_xy, axis=0), axis=1).sum()) <= MOVED:
        return None  # the chosen candidate does not drive (e.g. the arm could not tuck)
    sl = cfg.phase_slices
    travel = goal.travel_arm
    if float(np.abs(chosen[sl["base"].start - 1, ARM] - travel).max()) > 1e-3:
        return None
    ws = workspace_for(ctx)
    start = chosen[0]
    corr_np = corr.numpy()
    corr_xy = corr_np[:, :2]
    start_shift = corr_xy[0] - chosen_xy[0]
    end_shift = corr_xy[-1] - chosen_xy[-1]
    reference = carried_reference(chosen_xy, start_shift, end_shift)
    via_xy, via_d = farthest_deviation(corr_xy, reference)
    want_via = via_d >= MIN_DISPLACEMENT
    notes: list[str] = []

    # --- where to end
    state = _state_before(ctx, plan, index)
    chosen_end = _End(chosen[-1, BASE].copy(), (), bool(sp.reached[sp.chosen]), False, "")
    end = chosen_end
    if float(np.hypot(*end_shift)) >= MIN_DISPLACEMENT:
        moved = _moved_end(ws, ctx, goal, state, start, corr_xy[-1])
        if moved is None:
            notes.append("dragged stop not valid for the base: chosen end kept")
        else:
            end = moved
            if float(np.abs(end.base - chosen_end.base).max()) <= 1e-6:
                end = chosen_end  # the nearest option is the chosen one's
            notes.append(moved.note)
    if not want_via and not end.moved:
        return None
    base_end = end.base

    # --- via point
    label = ws.component_at(float(start[0]), float(start[1]))
    if label == 0:
        esc = ws.nearest_in_component_any(start[:2])
        label = ws.component_at(float(esc[0]), float(esc[1])) if esc is not None else 0
    seed = stable_seed(
        cfg.seed,
        ws.scene.id,
        str(goal.action),
        "replan",
        tuple(np.round(start, 3)),
        tuple(np.round(corr_np[:, :2], 3).ravel()),
        tuple(np.round(base_end, 3)),
    )

    def via_at(xy: np.ndarray, ref: np.ndarray) -> np.ndarray | None:
        seg = arc_resample(corr_xy)
        i = int(np.argmin(np.linalg.norm(seg - xy, axis=1)))
        j0, j1 = max(i - 1, 0), min(i + 1, len(seg) - 1)
        tangent = heading_to(seg[j0], seg[j1]) if j1 > j0 else heading_to(start[:2], base_end[:2])
        pose = _via_pose(ws, goal, start, xy, base_end, label, tangent)
        if pose is None:
            return None
        if float(distance_to_polyline(pose[None, :2], ref)[0]) < MIN_DISPLACEMENT:
            return None  # where the base fits, the via point is no detour any more
        return pose

    via = via_at(via_xy, reference) if want_via else None
    if want_via and via is None:
        notes.append("via point not usable")
        if not end.moved:
            return None
    vias = [] if via is None else [via]
    base_path, why = _through(ws, goal, start[BASE], vias, base_end, seed, cfg)
    if base_path is None:
        return None
    if len(vias) < MAX_VIAS:
        # Where the planned path still strays from the user's by MIN_DISPLACEMENT, go through the
        # user's path there too (kept only if that brings the path closer to the corrected one).
        planned = arc_resample(base_path[:, :2])
        xy2, d2 = farthest_deviation(corr_xy, planned)
        via2 = via_at(xy2, planned) if d2 >= MIN_DISPLACEMENT else None
        if via2 is not None:
            seg = arc_resample(corr_xy)
            pos = [int(np.argmin(np.linalg.norm(seg - v[:2], axis=1))) for v in (*vias, via2)]
            more = [v for _, v in sorted(zip(pos, (*vias, via2), strict=True), key=lambda t: t[0])]
            path2, why2 = _through(
                ws, goal, start[BASE], more, base_end, stable_seed(seed, "more"), cfg
            )
            if path2 is not None and mean_path_distance(path2, corr_np) < mean_path_distance(
                base_path, corr_np
            ):
                base_path, why, vias = path2, why2, more
                via = via if via is not None else via2
                notes.append(f"{len(vias)} via points")
    if why:
        notes.append(why)

    # --- arm phases
    retract = chosen[: sl["retract"].stop, ARM]
    a_exact = True
    if goal.action.name == "NAVIGATE":
        reach, final = None, travel
    elif not end.moved:
        reach = chosen[sl["base"].stop - 1 : sl["reach"].stop, ARM]
        final = chosen[-1, ARM]
    else:
        reach, final = None, travel
        a_exact = False
        for arm_goal in end.arms:
            path, exact, _a_note, _ = arm_motion(
                ws,
                base_end,
                travel,
                arm_goal,
                grip=goal.grip_travel,
                exempt=goal.exempt,
                carrying=goal.holding,
                planner=cfg.arm_planners[0],
                cfg=cfg,
                steps=cfg.n_reach,
            )
            if not exact:
                continue
            fin, act_note = _final_arm(ws, base_end, arm_goal, goal)
            reach, final, a_exact = path, fin, not act_note
            if act_note:
                notes.append(act_note)
            break
        if reach is None:
            return None  # IK reaches from the new stop, but no arm motion gets there
    wp = _assemble(cfg, start, goal, retract, base_path, reach, final)
    checked = checked_candidate(ws, plan, index, wp)
    if checked is None:
        return None
    q, feats = checked
    reached = bool(
        end.reached and a_exact and (reach is not None or goal.action.name == "NAVIGATE")
    )
    via_t = None if via is None else torch.tensor(via[:2], dtype=torch.float64)
    moved_end = bool(float(np.abs(q[-1, :2].double().numpy() - chosen[-1, :2]).max()) > 1e-6)
    return ReplannedCandidate(q, feats, reached, via_t, moved_end, "; ".join(n for n in notes if n))


__all__ = ["MIN_DISPLACEMENT", "ReplannedCandidate", "mean_path_distance", "replan_through"]
