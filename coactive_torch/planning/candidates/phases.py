"""The motions of a candidate segment's phases.

Arm motions, base motions (OMPL, detours, grid routes), the base path's waypoints, and the final arm
pose at the stop.

Results are cached in the scene's workspace (``arm_paths``, ``routes``), keyed by
rounded end poses and settings; see :mod:`.generate` for how candidates are assembled.
"""

from __future__ import annotations

import dataclasses
import itertools
import math

import numpy as np

from coactive_torch.memo import quantized
from coactive_torch.planning.angles import wrap_angle, wrap_angles
from coactive_torch.planning.candidates.resample import interpolate_yaw, resample_path
from coactive_torch.planning.candidates.route import grid_route
from coactive_torch.planning.config import PlannerConfig
from coactive_torch.planning.goals.resolve import POUR_ANGLE, SegmentGoal
from coactive_torch.planning.ompl.arm import plan_arm_path
from coactive_torch.planning.ompl.common import ASYMPTOTICALLY_OPTIMAL, stable_seed
from coactive_torch.planning.ompl.mobile_base import PathResult, plan_base_path
from coactive_torch.planning.validity.arm import ARM_MARGIN, make_arm_validity
from coactive_torch.planning.validity.base import make_base_validity
from coactive_torch.planning.workspace import PlanningWorkspace

BASE_YAW_WEIGHT = 0.3
"""Weight of heading (per rad) against distance (per m) when sharing waypoints along a base path."""


ARM_ATTEMPTS: tuple[tuple[float, float, int], ...] = (
    (ARM_MARGIN, 1.0, 1),
    (3 * ARM_MARGIN, 1.0, 1),
    (ARM_MARGIN, 0.25, 4),
)
"""Retry ladder of an arm motion: (clearance margin, check-step factor, iteration factor).

The first attempt is the fast one (it succeeds for almost every motion); the second
keeps more clearance between the checked states; the last checks the motion 4x more
densely with a 4x budget. A motion whose end poses are 0.25 rad apart or less is
margin-free everywhere (``validity.arm.ANCHOR_RADIUS``), so only the dense check notices
a straight line that brushes an edge between two checked states (the tuck after a
grasp next to a table edge)."""


def arm_motion(
    ws: PlanningWorkspace,
    base: np.ndarray,
    arm_from: np.ndarray,
    arm_to: np.ndarray,
    *,
    grip: float,
    exempt: frozenset[str],
    carrying: bool,
    planner: str,
    cfg: PlannerConfig,
    steps: int,
    salt: int = 0,
    simplify: bool = True,
) -> tuple[np.ndarray, bool, str, bool]:
    """An arm motion at a fixed base, resampled to ``steps + 1`` waypoints (cached).

    Returned with: exact; note; straight.

    OMPL checks the motion every ``cfg.arm_resolution`` rad keeping ``ARM_MARGIN`` of
    clearance; the resampled waypoints are then checked again exactly (no margin), so
    every returned waypoint is collision-free in pybullet. If one is not, or no path is
    found in the budget, the motion is planned again down :data:`ARM_ATTEMPTS`. An
    inexact motion holds the start pose. The seed depends on the motion itself (and
    ``salt``), so the same motion needed by two actions is planned once.
    """
    if float(np.abs(arm_to - arm_from).max()) < 1e-4:
        return np.repeat(arm_from[None], steps + 1, axis=0), True, "", True
    # Planned between the rounded poses of the key (whoever asks first), then given the exact
    # end poses: the answer is a function of the request alone.
    base, rounded_from, rounded_to = quantized(base), quantized(arm_from), quantized(arm_to)
    key = (
        tuple(base.tolist()),
        tuple(rounded_from.tolist()),
        tuple(rounded_to.tolist()),
        grip > 0.04,
        exempt,
        carrying,
        planner,
        cfg.seed,
        cfg.arm_iterations,
        cfg.arm_resolution,
        cfg.time_cap,
        salt,
        simplify,
        steps,
    )
    hit = ws.arm_paths.get_or_compute(
        key,
        lambda: _plan_arm_motion(
            ws,
            base,
            rounded_from,
            rounded_to,
            grip=grip,
            exempt=exempt,
            carrying=carrying,
            planner=planner,
            cfg=cfg,
            steps=steps,
            salt=salt,
            simplify=simplify,
            key=key,
        ),
    )
    path, exact, note, straight = hit
    path = path.copy()
    path[0] = arm_from
    if exact:
        path[-1] = arm_to
    else:  # an inexact motion holds the start pose
        path[:] = arm_from
    return path, exact, note, straight


def _plan_arm_motion(
    ws: PlanningWorkspace,
    base: np.ndarray,
    arm_from: np.ndarray,
    arm_to: np.ndarray,
    *,
    grip: float,
    exempt: frozenset[str],
    carrying: bool,
    planner: str,
    cfg: PlannerConfig,
    steps: int,
    salt: int,
    simplify: bool,
    key: tuple,
) -> tuple[np.ndarray, bool, str, bool]:
    """:func:`arm_motion` between the poses of its cache ``key`` (uncached)."""
    out = None
    seed = stable_seed(cfg.seed, ws.scene.id, "arm", *key[:3], planner, salt)
    limits = ws.arm_limits
    for margin, step_factor, budget_factor in ARM_ATTEMPTS:
        valid = make_arm_validity(
            ws.geometry,
            ws.fixed_hits,
            base,
            gripper=grip,
            exempt=exempt,
            carrying=carrying,
            margin=margin,
            anchors=(arm_from, arm_to),
        )
        if not valid(arm_from):
            out = (
                np.repeat(arm_from[None], steps + 1, axis=0),
                False,
                "arm start in collision",
                False,
            )
            break
        if not valid(arm_to):
            out = (
                np.repeat(arm_from[None], steps + 1, axis=0),
                False,
                "arm goal in collision",
                False,
            )
            break
        res = plan_arm_path(
            valid,
            limits,
            arm_from,
            arm_to,
            planner=planner,
            seed=seed,
            iterations=cfg.arm_iterations * budget_factor,
            time_cap=cfg.time_cap,
            resolution=cfg.arm_resolution * step_factor,
            simplify=simplify,
        )
        if not res.exact:
            out = (
                np.repeat(arm_from[None], steps + 1, axis=0),
                False,
                "arm path not found in the budget",
                False,
            )
            continue
        path = resample_path(res.states, steps)
        out = (path, True, "", len(res.states) <= 2)
        if all(valid.exact(a) for a in path[1:-1]):
            break
        out = (path, False, "a resampled arm waypoint touches an obstacle", False)
    out[0].setflags(write=False)  # shared by every request of the key
    return out


def _detour_via(
    ws: PlanningWorkspace, valid, start: np.ndarray, target: np.ndarray, seed: int, stretch: float
) -> np.ndarray | None:
    """A free via point (2,) in the ellipse of detours at most ``stretch`` times the straight line.

    Sampled with a seeded generator (θ-independent); points in another free-space
    component than the start are rejected.
    """
    rng = np.random.default_rng(seed)
    a, b = start[:2], target[:2]
    d = float(np.linalg.norm(b - a))
    major = max(stretch * d, d + 0.8) / 2
    minor = np.sqrt(max(major**2 - (d / 2) ** 2, 1e-6))
    c = (a + b) / 2
    ang = np.arctan2(b[1] - a[1], b[0] - a[0]) if d > 1e-9 else 0.0
    rot = np.array([[np.cos(ang), -np.sin(ang)], [np.sin(ang), np.cos(ang)]])
    label = ws.component_at(float(a[0]), float(a[1]))
    for _ in range(40):
        r, t = np.sqrt(rng.random()), rng.random() * 2 * np.pi
        p = c + rot @ np.array([major * r * np.cos(t), minor * r * np.sin(t)])
        # Off the straight line, so the detour is a genuinely different path.
        if np.linalg.norm(p - c) < 0.3 * minor:
            continue
        if (
            valid(float(p[0]), float(p[1]), 0.0)
            and ws.component_at(float(p[0]), float(p[1])) == label
        ):
            return p
    return None


def _base_motion(
    ws: PlanningWorkspace,
    goal: SegmentGoal,
    start: np.ndarray,
    target: np.ndarray,
    *,
    variant: str,
    seed: int,
    cfg: PlannerConfig,
) -> tuple[np.ndarray, bool, str, bool]:
    """Resampled base waypoints (n_base + 1, 3), exact flag, a note.

    Also whether the path is straight.

    ``variant`` is a planner name, optionally with ``+clearance`` (demand
    ``cfg.clearance`` extra clearance away from start and goal) or ``+detour`` (pass
    through a sampled via point: two solves).
    """
    planner, _, mode = variant.partition("+")
    carry_exempt = frozenset({goal.held}) if goal.held else frozenset()
    valid = make_base_validity(ws.geometry, carrying=goal.holding, exempt=carry_exempt)
    note = ""
    prefix: list[np.ndarray] = []
    s = np.asarray(start, dtype=float)
    if not valid(*map(float, s)):
        esc = ws.nearest_in_component_any(s[:2])
        if esc is None:
            return (
                np.repeat(s[None], cfg.n_base + 1, axis=0),
                False,
                "start blocked, no free space",
                False,
            )
        prefix = [s]
        s = np.array([esc[0], esc[1], s[2]])
        note = "escaped a blocked start"
    b = ws.scene.bounds
    its = cfg.ao_iterations if planner in ASYMPTOTICALLY_OPTIMAL else cfg.base_iterations

    def solve(check, frm, to, sd) -> PathResult:
        return plan_base_path(
            check,
            b,
            frm,
            to,
            planner=planner,
            seed=sd,
            iterations=its,
            time_cap=cfg.time_cap,
            resolution=cfg.resolution,
        )

    res = None
    if mode == "clearance":
        wide = make_base_validity(
            ws.geometry,
            carrying=goal.holding,
            exempt=carry_exempt,
            inflate=cfg.clearance,
            anchors=(s[:2], target[:2]),
        )
        res = solve(wide, s, target, seed)
    elif mode == "detour":
        via = _detour_via(ws, valid, s, target, seed, cfg.detour)
        if via is not None:
            yaw = float(np.arctan2(target[1] - s[1], target[0] - s[0]))
            v = np.array([via[0], via[1], yaw])
            first = solve(valid, s, v, seed)
            second = solve(valid, v, target, seed + 1) if first.exact else first
            if first.exact and second.exact:
                res = PathResult(
                    np.concatenate([first.states, second.states[1:]]), True, planner, seed
                )
    if res is None or not res.exact:  # the variant does not fit here: the plain planner
        res = solve(valid, s, target, seed)
    if (
        not res.exact
    ):  # a narrow passage the budget did not find: the grid's route (cached per motion)
        res = _routed(ws, goal, valid, s, target, cfg)
        if res.exact:
            note = (note + "; " if note else "") + res.planner
    states = (
        np.concatenate([np.asarray(prefix).reshape(-1, 3), res.states]) if prefix else res.states
    )
    path, problem = base_waypoints(states, goal, valid, cfg, snap=res.exact and not prefix)
    exact = res.exact and problem is None
    if problem is not None:
        note = (note + "; " if note else "") + problem
    if not res.exact:
        note = (note + "; " if note else "") + "base goal not reached"
    return path, exact, note, bool(exact and len(states) == 2)


def base_waypoints(
    states: np.ndarray, goal: SegmentGoal, valid, cfg: PlannerConfig, *, snap: bool
) -> tuple[np.ndarray, str | None]:
    """A planned base path ``states`` (N, 3) as the segment's base waypoints.

    Those are (``cfg.n_base`` + 1, 3).

    Resampled by arc length; the heading turns steadily from start to goal (the disc does
    not care), except while carrying, where the heading matters and OMPL's is kept unless
    the steady turn is valid too (checked at the waypoints and half-way between them).
    With ``snap``, OMPL checked its motions every ``cfg.resolution``, but a resampled
    waypoint between two checked states can still fail the test (rare: the protruding
    gripper at an edge): such a waypoint moves to the nearest checked state.

    Returns:
        (waypoints, problem): ``problem`` is None, or why a waypoint could not be made valid.
    """
    path = resample_path(
        states, cfg.n_base, angles=(2,), weights=np.array([1.0, 1.0, BASE_YAW_WEIGHT])
    )
    yaw = interpolate_yaw(path[:, :2], float(path[0, 2]), float(path[-1, 2]))
    steady = np.column_stack([path[:, :2], yaw])
    checked = False  # every waypoint known valid
    if goal.holding:
        dense = resample_path(steady, 2 * cfg.n_base, angles=(2,))
        checked = all(valid(*map(float, p)) for p in dense[1:])
        if not checked:
            steady = path
    path = steady
    if snap and not checked:
        bad = [i for i in range(1, len(path)) if not valid(*map(float, path[i]))]
        if bad:
            snapped = _snap_to_checked(
                states, path, bad, valid, cfg.resolution, keep_yaw=not goal.holding
            )
            if snapped is None:
                return path, "a resampled base waypoint is not valid"
            path = snapped
    return path, None


def _snap_to_checked(
    states: np.ndarray, path: np.ndarray, bad: list[int], valid, step: float, *, keep_yaw: bool
) -> np.ndarray | None:
    """``path`` (T, 3) with its waypoints ``bad`` moved onto checked states.

    Each moves to the nearest state OMPL's motion check tested.

    Those are the states ``BaseValidity.motion`` tests along each edge of ``states`` (every
    ``step`` m, the heading turning the short way round); None if one of them is not valid.
    With ``keep_yaw`` only (x, y) move (the validity of the stowed base ignores the heading).
    """
    lattice = [np.asarray(states[0], dtype=float)]
    for a, b in itertools.pairwise(states):
        dx, dy = float(b[0] - a[0]), float(b[1] - a[1])
        da = wrap_angle(b[2] - a[2])
        n = max(1, math.ceil(max(math.hypot(dx, dy), 0.4 * abs(da)) / step))
        f = np.arange(1, n + 1) / n
        lattice.extend(np.column_stack([a[0] + f * dx, a[1] + f * dy, a[2] + f * da]))
    pts = np.asarray(lattice)
    out = path.copy()
    for i in bad:
        dyaw = np.abs(wrap_angles(pts[:, 2] - out[i, 2]))
        j = int(
            np.argmin(
                np.hypot(pts[:, 0] - out[i, 0], pts[:, 1] - out[i, 1]) + BASE_YAW_WEIGHT * dyaw
            )
        )
        yaw = float(out[i, 2]) if keep_yaw else wrap_angle(pts[j, 2])
        if not valid(float(pts[j, 0]), float(pts[j, 1]), yaw):
            return None
        out[i] = (pts[j, 0], pts[j, 1], yaw)
    return out


ROUTE_NOTE = "grid route (no OMPL path in the budget)"
"""Candidate note of a base path that came from the grid route (:mod:`.route`)."""
ROUTE_BUDGET_FACTOR = 20
"""Iteration budget (x ``base_iterations``) of the last-resort RRTConnect solve.

That solve runs when the grid route fails.
"""


def _routed(
    ws: PlanningWorkspace,
    goal: SegmentGoal,
    valid,
    start: np.ndarray,
    target: np.ndarray,
    cfg: PlannerConfig,
) -> PathResult:
    """A path where the budgeted solve found none: the grid route, else a long RRTConnect solve.

    Both are deterministic (the long solve is seeded by the cache key, not by the generator
    that asked) and cached per (start, target, carrying), so every generator of a segment
    that falls back here gets the same path (and duplicates are dropped).
    """
    exact_start, exact_target = np.asarray(start, dtype=float), np.asarray(target, dtype=float)
    start, target = (
        quantized(start),
        quantized(target),
    )  # routed between the key's poses (see arm_motion)
    key = (
        tuple(start.tolist()),
        tuple(target.tolist()),
        goal.holding,
        goal.held,
        cfg.resolution,
        cfg.seed,
        cfg.base_iterations,
        cfg.time_cap,
    )
    # Seeded by the key, not by the asking generator: every generator of the segment gets one path.
    hit = ws.routes.get_or_compute(
        key, lambda: _route(ws, valid, start, target, stable_seed(ws.scene.id, "route", *key), cfg)
    )
    states = hit.states.copy()
    states[0] = exact_start
    if hit.exact:
        states[-1] = exact_target
    return dataclasses.replace(hit, states=states)


def _route(
    ws: PlanningWorkspace,
    valid,
    start: np.ndarray,
    target: np.ndarray,
    seed: int,
    cfg: PlannerConfig,
) -> PathResult:
    """:func:`_routed` between two given poses (uncached)."""
    states = grid_route(ws.route_graph, valid, start, target, cfg.resolution)
    if states is not None:
        res = PathResult(states, True, ROUTE_NOTE, seed)
    else:
        long = plan_base_path(
            valid,
            ws.scene.bounds,
            start,
            target,
            planner=cfg.base_planners[0],
            seed=seed,
            iterations=ROUTE_BUDGET_FACTOR * cfg.base_iterations,
            time_cap=cfg.time_cap,
            resolution=cfg.resolution,
        )
        res = PathResult(
            long.states, long.exact, "long RRTConnect solve (no path in the budget)", long.seed
        )
    return res


def _final_arm(
    ws: PlanningWorkspace, base: np.ndarray, arm: np.ndarray, goal: SegmentGoal
) -> tuple[np.ndarray, str]:
    """The arm at the stop, and a note if it cannot act there.

    For POUR the wrist rolls over (the side that stays collision-free); if neither side
    does, the arm keeps the reach pose and the note says so (the candidate then does
    not attain its goal).
    """
    if not goal.pour:
        return arm, ""
    valid = make_arm_validity(
        ws.geometry,
        ws.fixed_hits,
        base,
        gripper=goal.grip_final,
        exempt=goal.exempt,
        carrying=False,
    )
    first = 1.0 if arm[4] >= 0 else -1.0
    for sign in (first, -first):
        rolled = arm.copy()
        rolled[4] = sign * POUR_ANGLE
        if valid(rolled):
            return rolled, ""
    return arm, "no collision-free wrist roll to pour"
