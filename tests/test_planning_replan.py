"""Re-planning a corrected segment through the user's edit.

``TrajectoryPlanner.replan_through``.
"""

from __future__ import annotations

import math

import numpy as np
import pytest
import torch

from coactive_torch.feedback.edits import drag_stop, drag_waypoint
from coactive_torch.planning import TrajectoryPlanner, segment_features, workspace_for
from coactive_torch.planning.candidates.replan import ReplannedCandidate
from coactive_torch.planning.cost.kinematics import gripper_positions
from coactive_torch.planning.goals.ik import IK_TOLERANCE
from coactive_torch.planning.validity.base import make_base_validity
from coactive_torch.world.action_sites import interaction_point
from coactive_torch.world.context import SceneContext
from coactive_torch.world.domain import Action

NAV_FAR = (Action("NAVIGATE", ("side_table_1",)),)
"""From the robot's start (4.2, 0.7) to the reading corner.

Between the coffee table and the TV, across the view.
"""
FETCH = (
    Action("NAVIGATE", ("coffee_table_1",)),
    Action("PICK", ("mug_1",)),
    Action("NAVIGATE", ("side_table_1",)),
    Action("PLACE", ("mug_1", "on", "side_table_1")),
)
SHELF = (Action("NAVIGATE", ("bookshelf_1",)),)
PICK_FROM_START = (Action("PICK", ("mug_1",)),)
"""A manipulation segment that drives: from the start to the coffee table, then reaches."""


@pytest.fixture(scope="module")
def planner():
    return TrajectoryPlanner()


def _arc(xy: torch.Tensor, n: int = 64) -> np.ndarray:
    """(n, 2) points evenly spaced by arc length along the base path of ``xy`` (T, ≥2)."""
    p = xy[:, :2].double().numpy()
    seg = np.linalg.norm(np.diff(p, axis=0), axis=1)
    cum = np.concatenate([[0.0], np.cumsum(seg)])
    s = np.linspace(0.0, cum[-1], n)
    return np.column_stack([np.interp(s, cum, p[:, 0]), np.interp(s, cum, p[:, 1])])


def _mean_distance(a: torch.Tensor, b: torch.Tensor) -> float:
    return float(np.linalg.norm(_arc(a) - _arc(b), axis=1).mean())


def _distance_to_path(point: np.ndarray, q: torch.Tensor) -> float:
    p = q[:, :2].double().numpy()
    a, b = p[:-1], p[1:]
    ab = b - a
    t = np.clip(((point - a) * ab).sum(-1) / np.maximum((ab * ab).sum(-1), 1e-18), 0, 1)
    return float(np.linalg.norm(a + t[:, None] * ab - point, axis=1).min())


def _check_like_a_candidate(out: ReplannedCandidate, plan, index: int, ctx: SceneContext) -> None:
    """Layout, start, collision-free waypoints in pybullet, and features computed as the pool's."""
    sp = plan.segments[index]
    chosen = sp.best
    assert out.q.shape == chosen.shape and out.q.dtype == chosen.dtype
    assert torch.equal(out.q[0], chosen[0])
    prev = plan.segments[index - 1].goal.exempt if index > 0 else frozenset()
    exempt = sp.goal.exempt | prev
    for w, q in enumerate(out.q.double().numpy()):
        assert not ctx.physics.in_collision(q, ignore=exempt), (
            f"waypoint {w}: {ctx.physics.contacts(q, ignore=exempt)[:2]}"
        )
    focus = None if sp.goal.focus is None else torch.as_tensor(sp.goal.focus, dtype=out.q.dtype)
    expected = segment_features(out.q, workspace_for(ctx).tensors(out.q.dtype), focus=focus)
    assert out.features.shape == (len(TrajectoryPlanner.feature_names),)
    assert torch.equal(out.features, expected)
    # The gripper and arm follow the segment's layout: travel posture while the base drives.
    sl = TrajectoryPlanner().config.phase_slices
    travel = torch.as_tensor(sp.goal.travel_arm, dtype=out.q.dtype)
    assert torch.allclose(out.q[sl["base"], 3:8], travel.expand(20, 5), atol=1e-6)
    assert torch.all(out.q[1:-1, 8] == sp.goal.grip_travel) and float(
        out.q[-1, 8]
    ) == pytest.approx(sp.goal.grip_final)


def _sideways_drag(
    ctx, chosen: torch.Tensor, index: int, amount: float, carrying: bool
) -> torch.Tensor:
    """(2,) a drag of waypoint ``index`` perpendicular to the path.

    Onto the side where the base fits.
    """
    d = (chosen[index + 1, :2] - chosen[index - 1, :2]).double()
    d = d / d.norm()
    normal = torch.stack([-d[1], d[0]])
    valid = make_base_validity(workspace_for(ctx).geometry, carrying=carrying)
    g = workspace_for(ctx).grid
    for sign in (1.0, -1.0):
        tgt = chosen[index, :2].double() + sign * amount * normal
        if (
            valid(float(tgt[0]), float(tgt[1]), float(chosen[index, 2]))
            and g.clearance_at(float(tgt[0]), float(tgt[1])) > 0.45
        ):
            return sign * amount * normal
    pytest.skip("no free side to drag to")


@pytest.mark.parametrize(
    ("sequence", "index"), [(NAV_FAR, 0), (FETCH, 2)], ids=["navigate", "navigate-carrying"]
)
def test_waypoint_drag_is_replanned_through_the_via_point(ctx, planner, sequence, index):
    plan = planner.plan(sequence, ctx)
    sp = plan.segments[index]
    chosen = sp.best
    a, _b = plan.trajectory.segment_bounds(index)
    mid = (
        planner.config.phase_slices["base"].start + planner.config.n_base // 2
    )  # a middle base waypoint
    delta = _sideways_drag(ctx, chosen, mid, 0.4, carrying=sp.goal.holding)
    corrected = drag_waypoint(plan.trajectory, a + mid, delta).segment(index)
    out = planner.replan_through(plan, index, corrected, ctx)
    assert out is not None, "a 0.4 m drag into free space must be re-planned"
    assert out.via is not None and out.via.shape == (2,)
    assert not out.end_moved and out.reached
    # The via point is the user's drag (the dragged waypoint is where the corrected path deviates
    # most).
    assert float(np.linalg.norm(out.via.numpy() - corrected[mid, :2].double().numpy())) < 0.1
    assert _distance_to_path(out.via.numpy(), out.q) < 0.15
    assert _mean_distance(out.q, corrected) < _mean_distance(chosen, corrected)
    assert torch.allclose(out.q[-1], chosen[-1], atol=1e-6)
    _check_like_a_candidate(out, plan, index, ctx)


def test_moved_stop_along_the_face_ends_there(ctx, planner):
    plan = planner.plan(SHELF, ctx)
    sp = plan.segments[0]
    shelf = ctx.scene.object("bookshelf_1")
    along = torch.as_tensor(
        shelf.side, dtype=torch.float64
    )  # the front face runs along the shelf's side axis
    valid = make_base_validity(workspace_for(ctx).geometry, carrying=False)
    end = sp.best[-1, :2].double()
    delta = next(
        (s * 0.3 * along for s in (1.0, -1.0) if valid(*map(float, end + s * 0.3 * along), 0.0)),
        None,
    )
    assert delta is not None
    corrected = drag_stop(plan.trajectory, 0, delta).segment(0)
    out = planner.replan_through(plan, 0, corrected, ctx)
    assert out is not None and out.end_moved and out.reached
    assert float((out.q[-1, :2].double() - corrected[-1, :2].double()).norm()) < 0.02
    # It faces what it approaches, as an approach pose does.
    to = torch.as_tensor(shelf.xy, dtype=torch.float64) - out.q[-1, :2].double()
    assert math.cos(float(out.q[-1, 2]) - math.atan2(float(to[1]), float(to[0]))) > 0.999
    _check_like_a_candidate(out, plan, 0, ctx)


def test_moved_stop_of_a_manipulation_still_reaches(ctx, planner):
    plan = planner.plan(PICK_FROM_START, ctx)
    sp = plan.segments[0]
    assert not sp.goal.stay
    corrected = drag_stop(plan.trajectory, 0, torch.tensor([0.15, 0.0])).segment(
        0
    )  # along the table's near face
    out = planner.replan_through(plan, 0, corrected, ctx)
    assert out is not None and out.end_moved and out.reached
    assert float((out.q[-1, :2].double() - corrected[-1, :2].double()).norm()) < 0.02
    grip = gripper_positions(out.q[-1].double()).numpy()
    ip = interaction_point(ctx.scene, PICK_FROM_START[0])
    assert float(np.linalg.norm(grip - ip)) <= IK_TOLERANCE + 1e-3
    _check_like_a_candidate(out, plan, 0, ctx)


def test_moved_stop_that_cannot_reach_falls_back_to_the_nearest_goal_option(ctx, planner):
    plan = planner.plan(PICK_FROM_START, ctx)
    sp = plan.segments[0]
    corrected = drag_stop(plan.trajectory, 0, torch.tensor([0.75, 0.15])).segment(
        0
    )  # free floor, out of reach
    target = corrected[-1, :2].double().numpy()
    out = planner.replan_through(plan, 0, corrected, ctx)
    assert out is not None
    bases = np.array([o.base[:2] for o in sp.goal.options])
    nearest = bases[int(np.argmin(np.linalg.norm(bases - target, axis=1)))]
    assert np.allclose(out.q[-1, :2].double().numpy(), nearest, atol=1e-5)
    assert out.reached
    _check_like_a_candidate(out, plan, 0, ctx)


def test_stop_dragged_into_an_obstacle_keeps_the_end(ctx, planner):
    plan = planner.plan(SHELF, ctx)
    sp = plan.segments[0]
    shelf = ctx.scene.object("bookshelf_1")
    into = -0.3 * torch.as_tensor(shelf.front, dtype=torch.float64)  # towards the shelf's back wall
    traj = drag_stop(plan.trajectory, 0, into)
    # The stop alone: nothing usable was displaced.
    assert planner.replan_through(plan, 0, traj.segment(0), ctx) is None
    # With a waypoint drag too, the path is re-planned and ends where the chosen candidate did.
    mid = planner.config.phase_slices["base"].start + planner.config.n_base // 2
    delta = _sideways_drag(ctx, sp.best, mid, 0.4, carrying=False)
    corrected = drag_waypoint(traj, mid, delta).segment(0)
    out = planner.replan_through(plan, 0, corrected, ctx)
    assert out is not None and not out.end_moved and out.via is not None
    assert torch.allclose(out.q[-1], sp.best[-1], atol=1e-6)
    _check_like_a_candidate(out, plan, 0, ctx)


def test_replanning_is_deterministic(ctx, planner):
    plan = planner.plan(FETCH, ctx)
    chosen = plan.segments[2].best
    a, _b = plan.trajectory.segment_bounds(2)
    mid = planner.config.phase_slices["base"].start + 7
    delta = _sideways_drag(ctx, chosen, mid, 0.35, carrying=True)
    corrected = drag_waypoint(
        drag_stop(plan.trajectory, 2, torch.tensor([0.0, 0.25])), a + mid, delta
    ).segment(2)
    first = planner.replan_through(plan, 2, corrected, ctx)
    workspace_for(ctx).clear_caches()  # arm paths and routes solved again
    second = planner.replan_through(plan, 2, corrected, ctx)
    assert first is not None and second is not None
    assert torch.equal(first.q, second.q) and torch.equal(first.features, second.features)
    assert first.end_moved == second.end_moved and first.reached == second.reached


def test_small_drags_and_arm_only_segments_give_none(ctx, planner):
    plan = planner.plan(NAV_FAR, ctx)
    traj = plan.trajectory
    mid = planner.config.phase_slices["base"].start + planner.config.n_base // 2
    assert planner.replan_through(plan, 0, traj.segment(0), ctx) is None  # unchanged
    small = drag_waypoint(traj, mid, torch.tensor([0.05, 0.0])).segment(0)
    assert planner.replan_through(plan, 0, small, ctx) is None
    nudged = drag_stop(traj, 0, torch.tensor([0.0, 0.06])).segment(0)
    assert planner.replan_through(plan, 0, nudged, ctx) is None
    fetch = planner.plan(FETCH, ctx)
    assert fetch.segments[1].goal.stay  # PICK from where NAVIGATE stopped: the arm only
    moved = drag_stop(fetch.trajectory, 1, torch.tensor([0.3, 0.0])).segment(1)
    assert planner.replan_through(fetch, 1, moved, ctx) is None


def test_malformed_input_raises(ctx, planner):
    plan = planner.plan(NAV_FAR, ctx)
    with pytest.raises(IndexError):
        planner.replan_through(plan, 3, plan.trajectory.segment(0), ctx)
    with pytest.raises(ValueError):
        planner.replan_through(plan, 0, plan.trajectory.segment(0)[:, :3], ctx)


def test_a_leg_the_budget_does_not_solve_takes_the_grid_route(ctx, planner, monkeypatch):
    """Where OMPL finds no path for a leg in its budget.

    The leg comes from the grid route (the candidates' fallback, seeded by its own key), and the
    result is still a valid candidate.
    """
    import coactive_torch.planning.candidates.replan as replan_module
    from coactive_torch.planning.candidates.phases import ROUTE_NOTE
    from coactive_torch.planning.ompl.mobile_base import PathResult

    plan = planner.plan(NAV_FAR, ctx)
    chosen = plan.segments[0].best
    mid = planner.config.phase_slices["base"].start + planner.config.n_base // 2
    corrected = drag_waypoint(
        plan.trajectory, mid, _sideways_drag(ctx, chosen, mid, 0.4, carrying=False)
    ).segment(0)
    workspace_for(ctx).clear_caches()
    monkeypatch.setattr(
        replan_module,
        "plan_base_path",
        lambda valid, bounds, start, goal, **kw: PathResult(np.asarray([start]), False, "none", 0),
    )
    out = planner.replan_through(plan, 0, corrected, ctx)
    assert out is not None and out.reached and ROUTE_NOTE in out.note
    _check_like_a_candidate(out, plan, 0, ctx)
    workspace_for(ctx).clear_caches()
