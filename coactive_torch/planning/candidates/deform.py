"""The chosen segment driven along the user's corrected path: the planner's version of a small drag.

A person's drag of a waypoint by a few centimetres says where the base should have passed, but
re-planning with OMPL through that point (:mod:`.replan`) needs a displacement OMPL can resolve
(``MIN_DISPLACEMENT``) and often comes back farther from the correction than the chosen
candidate was. The deformation keeps the chosen candidate — its start, its stop, its arm
phases — and drives its base through the corrected base waypoints instead, turning steadily from
start to stop as a planned path does, checked at every waypoint and half-way between them with
the planner's base test and in pybullet, and scored with the pool's features. A drag deforms a
trajectory smoothly around the dragged waypoint
(:func:`~coactive_torch.feedback.edits.drag_waypoint`), the waypoint correction of co-active
trajectory learning (Jain, Wojcik, Joachims & Saxena, NIPS 2013), so the corrected path is one
a planner could drive; what the planner adds is whether its base fits there and how it turns.

Only base motion is deformed: a segment that does not drive, whose arm is not tucked for travel,
or whose correction moved the stop (then :mod:`.replan` applies) has no deformation.
"""

from __future__ import annotations

import itertools

import numpy as np
import torch

from coactive_torch.planning.angles import wrap_angle
from coactive_torch.planning.candidates.generate import _assemble
from coactive_torch.planning.candidates.replan import (
    MOVED,
    ReplannedCandidate,
    carried_reference,
    checked_candidate,
    corrected_input,
    farthest_deviation,
)
from coactive_torch.planning.candidates.resample import interpolate_yaw
from coactive_torch.planning.config import PlannerConfig
from coactive_torch.planning.validity.base import make_base_validity
from coactive_torch.planning.workspace import workspace_for
from coactive_torch.world.context import SceneContext
from coactive_torch.world.robot import ARM, BASE

MIN_DEVIATION = 0.02
"""Farthest deviation (m) of the corrected path below which there is nothing to deform."""
MAX_STOP_SHIFT = 0.02
"""A correction whose stop moved farther than this (m) is not a path edit: no deformation."""


def _fits(path: np.ndarray, valid) -> bool:
    """Whether the base fits at every waypoint of ``path`` (T, 3) after the first, and half-way."""
    for a, b in itertools.pairwise(path):
        mid = (0.5 * (a[0] + b[0]), 0.5 * (a[1] + b[1]), a[2] + 0.5 * wrap_angle(b[2] - a[2]))
        if not (valid(*map(float, mid)) and valid(*map(float, b))):
            return False
    return True


def deform_through(
    planner, plan, index: int, corrected_segment: torch.Tensor, ctx: SceneContext
) -> ReplannedCandidate | None:
    """Segment ``index`` of ``plan``'s chosen candidate driven along the user's corrected path.

    The corrected segment must have the candidates' layout (``planner.config.waypoints`` rows).

    Args:
        planner: The :class:`~coactive_torch.planning.planner.TrajectoryPlanner` that made
            ``plan`` (its config is used).
        plan: The learner's :class:`~coactive_torch.planning.planner.PlanResult`.
        index: The segment.
        corrected_segment: (T, 9) the user's version of that segment.
        ctx: The scene context ``plan`` was made in.

    Returns:
        The deformed candidate (``note`` says ``"deformed"``; ``via``: where the corrected path
        strays farthest from the chosen one), or ``None`` if there is nothing to deform (see the
        module doc) or the base does not fit along the corrected path.

    Raises:
        IndexError: if ``index`` is not a segment of ``plan``.
        ValueError: if ``corrected_segment`` is not a finite (T, 9) tensor.
    """
    corr = corrected_input(plan, index, corrected_segment)
    cfg: PlannerConfig = planner.config
    sp = plan.segments[index]
    goal = sp.goal
    chosen = sp.best.detach().double().numpy()
    if goal.stay or chosen.shape[0] != cfg.waypoints or corr.shape[0] != cfg.waypoints:
        return None
    sl = cfg.phase_slices
    start = chosen[0]
    # The base path as planned: the start pose, then the base phase's waypoints.
    path = np.vstack([start[BASE], chosen[sl["base"], BASE]])
    if float(np.linalg.norm(np.diff(path[:, :2], axis=0), axis=1).sum()) <= MOVED:
        return None
    if float(np.abs(chosen[sl["base"].start - 1, ARM] - goal.travel_arm).max()) > 1e-3:
        return None
    corr_xy = corr.numpy()[:, :2]
    chosen_xy = chosen[:, :2]
    start_shift = corr_xy[0] - chosen_xy[0]
    end_shift = corr_xy[-1] - chosen_xy[-1]
    if max(float(np.hypot(*start_shift)), float(np.hypot(*end_shift))) > MAX_STOP_SHIFT:
        return None
    via_xy, via_d = farthest_deviation(
        corr_xy, carried_reference(chosen_xy, start_shift, end_shift)
    )
    if via_d < MIN_DEVIATION:
        return None
    # The corrected base waypoints, kept where the user put them (the correction's timing along
    # the path is the chosen one's, so closeness is judged waypoint by waypoint), turning
    # steadily from start to stop as a planned path does; while carrying, where the heading
    # matters, the shown headings are kept if the steady turn does not fit.
    ws = workspace_for(ctx)
    carry_exempt = frozenset({goal.held}) if goal.held else frozenset()
    valid = make_base_validity(ws.geometry, carrying=goal.holding, exempt=carry_exempt)
    shown = np.vstack([path[0], corr.numpy()[sl["base"], :3]])
    shown[-1] = path[-1]
    steady = np.column_stack(
        [shown[:, :2], interpolate_yaw(shown[:, :2], float(shown[0, 2]), float(shown[-1, 2]))]
    )
    steady[-1] = path[-1]  # the stop exactly as chosen (the turn hands its heading back wrapped)
    base_path = next((p for p in (steady, shown) if _fits(p, valid)), None)
    if base_path is None:
        return None
    retract = chosen[: sl["retract"].stop, ARM]
    navigate = goal.action.name == "NAVIGATE"
    reach = None if navigate else chosen[sl["base"].stop - 1 : sl["reach"].stop, ARM]
    final = goal.travel_arm if reach is None else chosen[-1, ARM]
    checked = checked_candidate(
        ws, plan, index, _assemble(cfg, start, goal, retract, base_path, reach, final)
    )
    if checked is None:
        return None
    q, feats = checked
    return ReplannedCandidate(
        q, feats, bool(sp.reached[sp.chosen]), torch.tensor(via_xy), False, "deformed"
    )
