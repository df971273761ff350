"""The chosen segment driven along a small drag: ``TrajectoryPlanner.deform_through``."""

from __future__ import annotations

import numpy as np
import pytest
import torch
from test_planning_replan import (
    FETCH,
    NAV_FAR,
    _check_like_a_candidate,
    _distance_to_path,
    _mean_distance,
    _sideways_drag,
)

from coactive_torch.attribution.attributor import Attributor, segment_distance
from coactive_torch.attribution.inverse import infer_sequence
from coactive_torch.feedback.edits import drag_stop, drag_waypoint
from coactive_torch.planning import TrajectoryPlanner
from coactive_torch.planning.candidates.deform import MIN_DEVIATION
from coactive_torch.world.robot import RobotModel


@pytest.fixture(scope="module")
def planner():
    return TrajectoryPlanner()


def _small_drag(ctx, planner, sequence, index, amount):
    plan = planner.plan(sequence, ctx)
    sp = plan.segments[index]
    a, _b = plan.trajectory.segment_bounds(index)
    mid = planner.config.phase_slices["base"].start + planner.config.n_base // 2
    delta = _sideways_drag(ctx, sp.best, mid, amount, carrying=sp.goal.holding)
    corrected = drag_waypoint(plan.trajectory, a + mid, delta)
    return plan, mid, corrected


@pytest.mark.parametrize(
    ("sequence", "index"), [(NAV_FAR, 0), (FETCH, 2)], ids=["navigate", "navigate-carrying"]
)
def test_a_small_drag_deforms_the_chosen_segment_along_it(ctx, planner, sequence, index):
    plan, mid, corrected_traj = _small_drag(ctx, planner, sequence, index, 0.06)
    corrected = corrected_traj.segment(index)
    chosen = plan.segments[index].best
    # Too small for re-planning with OMPL, not for the deformation.
    assert planner.replan_through(plan, index, corrected, ctx) is None
    out = planner.deform_through(plan, index, corrected, ctx)
    assert out is not None and out.note == "deformed" and not out.end_moved
    assert out.reached == bool(plan.segments[index].reached[plan.segments[index].chosen])
    dragged = corrected[mid, :2].double().numpy()
    assert float(np.linalg.norm(out.via.numpy() - dragged)) < 0.03
    assert _distance_to_path(dragged, out.q) < 0.03
    assert torch.allclose(out.q[-1], chosen[-1], atol=1e-6)
    assert _mean_distance(out.q, corrected) < _mean_distance(chosen, corrected)
    assert segment_distance(out.q, corrected) < segment_distance(chosen, corrected)
    _check_like_a_candidate(out, plan, index, ctx)


def test_nothing_is_deformed_without_a_path_edit(ctx, planner):
    plan = planner.plan(NAV_FAR, ctx)
    chosen = plan.segments[0].best
    assert planner.deform_through(plan, 0, chosen.clone(), ctx) is None  # nothing moved
    _, _, tiny = _small_drag(ctx, planner, NAV_FAR, 0, MIN_DEVIATION / 2)
    assert planner.deform_through(plan, 0, tiny.segment(0), ctx) is None
    moved_stop = drag_stop(plan.trajectory, 0, torch.tensor([0.2, 0.0])).segment(0)
    assert planner.deform_through(plan, 0, moved_stop, ctx) is None  # a stop edit: re-plan
    with pytest.raises(IndexError):
        planner.deform_through(plan, 5, chosen, ctx)
    with pytest.raises(ValueError, match="finite"):
        planner.deform_through(plan, 0, torch.full_like(chosen, float("nan")), ctx)


def test_the_deformed_segment_is_the_planning_target_of_a_small_drag(ctx, planner):
    from coactive_torch.learning.learner import Interaction

    plan, _mid, corrected = _small_drag(ctx, planner, NAV_FAR, 0, 0.06)
    robot = RobotModel()
    interaction = Interaction(task=None, ctx=ctx, grounding=None, plan=plan)
    inf = infer_sequence(
        shown_sequence=NAV_FAR,
        shown=plan.trajectory,
        corrected=corrected,
        ctx=ctx,
        robot=robot,
    )
    assert inf.sequence is None  # the same action: a planning edit
    targets = Attributor.plan_targets(inf, interaction, corrected, planner)
    assert [t.source for t in targets] == ["deformed"]
    assert Attributor.plan_targets(inf, interaction, corrected, None) == []
    assert Attributor.plan_targets(inf, interaction, corrected, planner, deform=False) == []
