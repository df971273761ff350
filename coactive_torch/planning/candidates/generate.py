"""Diverse collision-free candidate segments for one action, from OMPL (θ-independent, cached).

PlanIt-style learning (Jain et al., ISRR 2015; IJRR 2015) samples a set of candidate
trajectories with RRT-family planners and re-ranks them with the learned score; the set
must be diverse so that what users prefer is among it. Diversity here comes from

* goal options (NAVIGATE: every approach pose, i.e. *where* to stop; a manipulation:
  the base poses and the distinct IK arm poses that reach the goal),
* several generators per base motion: RRTConnect and BIT* (asymptotically optimal),
  a detour through a seeded via point, a "wide berth" with extra clearance; for arm
  motions RRTConnect, BIT* and unsimplified RRTConnect samples,
* seeds derived from (planner seed, scene, action, option, generator, repetition).

Each candidate is a whole-robot segment in the fixed phase layout of
:class:`~coactive_torch.planning.config.PlannerConfig`: tuck the arm, drive, reach, act.
"""

from __future__ import annotations

import time

import numpy as np
import torch

from coactive_torch.planning.candidates.candidate_set import CandidateInfo, CandidateSet
from coactive_torch.planning.candidates.phases import (
    ROUTE_NOTE,
    _base_motion,
    _final_arm,
    arm_motion,
)
from coactive_torch.planning.candidates.resample import resample_path
from coactive_torch.planning.config import PlannerConfig
from coactive_torch.planning.goals.resolve import SegmentGoal
from coactive_torch.planning.ompl.common import stable_seed
from coactive_torch.planning.validity.base import make_base_validity
from coactive_torch.planning.workspace import PlanningWorkspace
from coactive_torch.world.robot import ARM, BASE


def _fit(path: np.ndarray, steps: int) -> np.ndarray:
    """``path`` with ``steps + 1`` rows (resampled unless it already has them)."""
    return path if len(path) == steps + 1 else resample_path(path, steps)


def _assemble(
    cfg: PlannerConfig,
    start: np.ndarray,
    goal: SegmentGoal,
    retract: np.ndarray | None,
    base_path: np.ndarray | None,
    reach: np.ndarray | None,
    final_arm: np.ndarray,
) -> np.ndarray:
    """One candidate (T_seg, 9) in the phase layout."""
    t = cfg.waypoints
    wp = np.empty((t, 9))
    wp[0] = start
    base0, arm0 = start[BASE], start[ARM]
    sl = cfg.phase_slices
    arm_r = (
        _fit(retract, cfg.n_retract)
        if retract is not None
        else np.repeat(arm0[None], cfg.n_retract + 1, 0)
    )
    wp[sl["retract"], BASE] = base0
    wp[sl["retract"], ARM] = arm_r[1:]
    arm_travel = arm_r[-1]
    bp = base_path if base_path is not None else np.repeat(base0[None], cfg.n_base + 1, 0)
    wp[sl["base"], BASE] = bp[1:]
    wp[sl["base"], ARM] = arm_travel
    base_end = bp[-1]
    arm_x = (
        _fit(reach, cfg.n_reach)
        if reach is not None
        else np.repeat(arm_travel[None], cfg.n_reach + 1, 0)
    )
    wp[sl["reach"], BASE] = base_end
    wp[sl["reach"], ARM] = arm_x[1:]
    wp[1 : t - 1, 8] = goal.grip_travel
    wp[t - 1, BASE] = base_end
    wp[t - 1, ARM] = final_arm if reach is not None or goal.stay else arm_x[-1]
    wp[t - 1, 8] = goal.grip_final
    return wp


BASE_GENERATORS = ("plain", "detour", "clearance", "optimal", "detour", "detour", "detour")
"""Per goal option, the order in which base-path generators are tried.

See :func:`_base_variant`.
"""


def _base_variant(cfg: PlannerConfig, option: int, rep: int) -> str:
    """The generator of the ``rep``-th candidate of goal option ``option``.

    ``plain`` is the feasibility planner (RRTConnect + shortcutting), except for option 1
    where it is the asymptotically optimal one (so both kinds appear in any segment with
    two options or more); ``optimal`` is then the other one. ``detour`` goes through a
    sampled via point; ``clearance`` is the wide berth.
    """
    plain, ao = cfg.base_planners
    first, other = (ao, plain) if option == 1 else (plain, ao)
    kind = BASE_GENERATORS[rep]
    return {
        "plain": first,
        "optimal": other,
        "detour": f"{plain}+detour",
        "clearance": f"{plain}+clearance",
    }[kind]


def _stay_candidates(ws, goal: SegmentGoal, start: np.ndarray, prev_exempt, cfg: PlannerConfig):
    """Arm-only candidates: each collision-free IK pose, by each arm planner, then raw RRT paths.

    A generator whose answer would repeat an earlier one is skipped: once a motion is a
    straight joint-space line, another planner finds that line too. Raw (unsimplified)
    RRTConnect paths with other seeds fill the list: distinct, valid, usually worse.
    """
    base0, arm0 = start[BASE], start[ARM]
    opt = goal.options[0]
    exempt = goal.exempt | prev_exempt
    sampler = "RRTConnect" if "RRTConnect" in cfg.arm_planners else cfg.arm_planners[-1]
    gens = [
        (cfg.arm_planners[0], True, 0),
        *((p, True, 0) for p in cfg.arm_planners[1:]),
        *((sampler, False, salt) for salt in range(1, cfg.arm_candidates)),
    ]
    rows, infos = [], []
    direct: set[int] = set()
    for planner, simplify, salt in gens:
        for ai, arm_goal in enumerate(opt.arms):
            if len(rows) >= cfg.arm_candidates:
                return rows, infos
            if ai in direct and simplify:
                continue
            path, exact, note, straight = arm_motion(
                ws,
                base0,
                arm0,
                arm_goal,
                grip=goal.grip_travel,
                exempt=exempt,
                carrying=goal.holding,
                planner=planner,
                cfg=cfg,
                steps=cfg.n_reach,
                salt=salt,
                simplify=simplify,
            )
            if exact and straight:
                direct.add(ai)
            final, act_note = _final_arm(ws, base0, arm_goal, goal)
            rows.append(
                _assemble(
                    cfg, start, goal, None, None, path if exact else None, final if exact else arm0
                )
            )
            label = planner + ("" if simplify else "-raw")
            note = "; ".join(x for x in (note, act_note) if x)
            infos.append(
                CandidateInfo(
                    0,
                    opt.face,
                    None,
                    label,
                    salt,
                    bool(exact and opt.reached and not act_note),
                    note,
                )
            )
    return rows, infos


def _moving_candidates(ws, goal: SegmentGoal, start: np.ndarray, prev_exempt, cfg: PlannerConfig):
    """Candidates that drive: tuck the arm, drive to a goal option, reach (manipulation).

    Round robin over goal options (every option gets a candidate before any gets a
    second: where to stop is the diversity that matters most), generators per option
    in :data:`BASE_GENERATORS` order. Skipped as repeats: the optimal planner and the
    wide berth after a straight plain path that already has the room. An option whose
    first solve fails is not tried again (one budget per unreachable option).
    """
    base0, arm0 = start[BASE], start[ARM]
    travel = goal.travel_arm
    action = str(goal.action)
    retract, r_exact, r_note = None, True, ""
    needs_tuck = float(np.abs(arm0 - travel).max()) > 1e-3
    if needs_tuck:
        retract, r_exact, r_note, _ = arm_motion(
            ws,
            base0,
            arm0,
            travel,
            grip=goal.grip_travel,
            exempt=goal.exempt | prev_exempt,
            carrying=goal.holding,
            planner=cfg.arm_planners[0],
            cfg=cfg,
            steps=cfg.n_retract,
        )
        if not r_exact:  # the arm cannot tuck: driving with it out would be unsafe, so stay put
            wp = _assemble(cfg, start, goal, None, None, None, arm0)
            return [wp], [CandidateInfo(-1, "none", None, cfg.arm_planners[0], 0, False, r_note)]
    n = max(cfg.candidates, min(len(goal.options), 2 * cfg.candidates))
    carry_exempt = frozenset({goal.held}) if goal.held else frozenset()
    rows, infos = [], []
    failed: set[int] = set()
    straight: dict[int, np.ndarray] = {}
    for rep in range(len(BASE_GENERATORS)):
        for oi, opt in enumerate(goal.options):
            if len(rows) >= n:
                return rows, infos
            if oi in failed:
                continue
            variant = _base_variant(cfg, oi, rep)
            kind = BASE_GENERATORS[rep]
            if oi in straight and kind in ("optimal", "clearance"):
                if kind == "optimal":
                    continue
                wide = make_base_validity(
                    ws.geometry,
                    carrying=goal.holding,
                    exempt=carry_exempt,
                    inflate=cfg.clearance,
                    anchors=(base0[:2], opt.base[:2]),
                )
                if all(wide(*map(float, p)) for p in straight[oi]):
                    continue
            seed = stable_seed(cfg.seed, ws.scene.id, action, "base", oi, kind, rep)
            base_path, b_exact, note, is_straight = _base_motion(
                ws, goal, base0, opt.base, variant=variant, seed=seed, cfg=cfg
            )
            if not b_exact or ROUTE_NOTE in note:
                # Unreachable, or through a passage only the grid route found (every other generator
                # would fail the same way and fall back to the same route): no more candidates for
                # this option.
                failed.add(oi)
            if is_straight and kind == "plain":
                straight[oi] = base_path
            reach, final, arm_planner, a_exact = None, travel, None, True
            ai = rep % max(1, len(opt.arms))
            if opt.arms and b_exact:
                # One reach per (option, arm pose): the base paths carry this segment's diversity.
                arm_planner = cfg.arm_planners[0]
                reach, a_exact, a_note, _ = arm_motion(
                    ws,
                    opt.base,
                    travel,
                    opt.arms[ai],
                    grip=goal.grip_travel,
                    exempt=goal.exempt,
                    carrying=goal.holding,
                    planner=arm_planner,
                    cfg=cfg,
                    steps=cfg.n_reach,
                )
                final, act_note = _final_arm(ws, opt.base, opt.arms[ai], goal)
                if not a_exact:
                    reach, final, act_note = None, travel, ""
                a_exact = a_exact and not act_note
                note = "; ".join(x for x in (note, a_note, act_note) if x)
            note = "; ".join(x for x in (r_note, note) if x)
            rows.append(_assemble(cfg, start, goal, retract, base_path, reach, final))
            ok = bool(
                opt.reached
                and b_exact
                and a_exact
                and r_exact
                and (bool(opt.arms) or goal.action.name == "NAVIGATE")
            )
            infos.append(CandidateInfo(oi, opt.face, variant, arm_planner, seed, ok, note))
    return rows, infos


def generate_candidates(
    ws: PlanningWorkspace,
    goal: SegmentGoal,
    start: np.ndarray,
    *,
    prev_exempt: frozenset[str] = frozenset(),
    cfg: PlannerConfig,
) -> CandidateSet:
    """Candidate segments for ``goal`` starting at configuration ``start`` (9,).

    Args:
        ws: The scene's planning workspace.
        goal: The resolved goal (see :func:`~coactive_torch.planning.goals.resolve.resolve_goal`).
        start: (9,) start configuration.
        prev_exempt: Exemptions of the action the robot just performed (the arm starts there).
        cfg: Generation settings.
    """
    t0 = time.perf_counter()
    start = np.asarray(start, dtype=float)
    if not goal.options:
        # Nothing to go to at all: stay put (flagged).
        rows = [_assemble(cfg, start, goal, None, None, None, start[ARM])]
        infos = [CandidateInfo(-1, "none", None, None, 0, False, goal.reason or "no goal")]
    elif goal.stay:
        rows, infos = _stay_candidates(ws, goal, start, prev_exempt, cfg)
    else:
        rows, infos = _moving_candidates(ws, goal, start, prev_exempt, cfg)
    if not rows:  # defensive: never return an empty set
        rows = [_assemble(cfg, start, goal, None, None, None, start[ARM])]
        infos = [CandidateInfo(-1, "none", None, None, 0, False, "no candidate could be generated")]
    rows, infos = _dedupe(rows, infos)
    q = torch.tensor(np.stack(rows), dtype=torch.float32)
    reached = torch.tensor([i.reached for i in infos], dtype=torch.bool)
    return CandidateSet(goal, q, tuple(infos), reached, (time.perf_counter() - t0) * 1e3)


def _dedupe(
    rows: list[np.ndarray], infos: list[CandidateInfo]
) -> tuple[list[np.ndarray], list[CandidateInfo]]:
    """Drop candidates identical (within 1e-4) to an earlier one."""
    keep_r, keep_i = [], []
    for r, i in zip(rows, infos, strict=True):
        if all(float(np.abs(r - k).max()) > 1e-4 for k in keep_r):
            keep_r.append(r)
            keep_i.append(i)
    return keep_r, keep_i
