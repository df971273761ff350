"""Simulated users: what each hands back, and that it is honest about its hidden utility."""

from __future__ import annotations

import dataclasses

import numpy as np
import pytest
import torch

from coactive_torch.feedback.base import Query
from coactive_torch.feedback.boolean import BooleanUser
from coactive_torch.feedback.coactive import CoactiveUser
from coactive_torch.feedback.expert import ExpertUser
from coactive_torch.feedback.hidden_utility import HiddenUtility, align
from coactive_torch.feedback.noisy import NoisyUser
from coactive_torch.feedback.persona import persona_weights
from coactive_torch.feedback.random_user import RandomUser
from coactive_torch.feedback.types import Correction, Demonstration, Judgement
from coactive_torch.learning.factory import make_planner
from coactive_torch.learning.oracle import Oracle
from coactive_torch.memo import caching
from coactive_torch.planning.planner import trajectory_features
from coactive_torch.world.paths import CONF_DIR
from coactive_torch.world.robot import default_robot
from coactive_torch.world.trajectory import Trajectory
from coactive_torch.yaml_io import read_yaml


@pytest.fixture(scope="module")
def setup(dataset):
    robot = default_robot()
    planner = make_planner(seed=0)
    persona = read_yaml(CONF_DIR / "persona" / "considerate.yaml")
    theta = persona_weights(name=persona["name"], theta=persona["theta"])
    oracle = Oracle(planner=planner, theta_star=theta, robot=robot)
    ins = next(
        i for i in dataset.train if i.task.text.startswith("grab the blue mug off the island")
    )
    ctx = dataset.context(ins.task.scene_id)
    return robot, planner, theta, oracle, ins, ctx


def make_query(setup, sequence):
    robot, planner, theta, oracle, ins, ctx = setup
    shown = planner.plan(sequence, ctx).trajectory
    u = HiddenUtility(ins, ctx, theta, trajectory_features, robot)
    return Query(
        instruction=ins,
        ctx=ctx,
        shown=shown,
        utility=u,
        optimal=lambda: oracle.optimal(ins, ctx),
        robot=robot,
    )


def wrong_object(ins, scene):
    """The gold sequence with the picked mug swapped for the scene's farthest other mug."""
    picked = next(a.args[0] for a in ins.gold_sequence if a.name == "PICK")
    here = scene.object(picked).xy
    others = [o for o in scene.objects if o.category.key == "mug" and o.id != picked]
    other = max(others, key=lambda o: float(((o.xy - here) ** 2).sum())).id
    return tuple(a.substitute({picked: other}) for a in ins.gold_sequence)


def test_hidden_utility_prefers_the_gold_behaviour(setup):
    robot, planner, theta, oracle, ins, ctx = setup
    u = HiddenUtility(ins, ctx, theta, trajectory_features, robot)
    best = oracle.optimal(ins, ctx)
    right = planner.plan(ins.gold_sequence, ctx).trajectory
    wrong = planner.plan(wrong_object(ins, ctx.scene), ctx).trajectory
    assert u(best) >= u(right) > u(wrong)
    al = align(u.stops(best), ins)
    assert len(al.pairs) == len(ins.gold) and not al.missing and not al.extra


def test_hidden_utility_segment_cache_changes_nothing(setup):
    robot, planner, theta, _oracle, ins, ctx = setup
    u = HiddenUtility(ins, ctx, theta, trajectory_features, robot)
    shown = planner.plan(ins.gold_sequence, ctx).trajectory
    q = shown.q.clone()
    q[shown.keyframes[0] // 2, 0] += 0.2  # one waypoint of the first segment moved
    edited = type(shown)(q, shown.keyframes)
    for traj in (shown, edited, shown, edited):  # second round from the cache
        uncached = -u.task_cost(traj) - float(u.path_cost(traj))
        assert u(traj) == pytest.approx(uncached, rel=0, abs=1e-9)
    assert 0 < len(u._segment_cache) <= len(shown.keyframes) + 1
    # remembered by content: an equal copy hits, a different trajectory does not
    assert len(u._values) == 2
    assert u(type(shown)(shown.q.clone(), shown.keyframes)) == u(shown) and len(u._values) == 2
    assert u(edited) != u(shown)


def test_path_cost_gradient_per_segment_equals_one_backward_pass(setup):
    from coactive_torch.planning.planner import trajectory_cost_gradient

    robot, planner, theta, _oracle, ins, ctx = setup
    shown = planner.plan(ins.gold_sequence, ctx).trajectory
    q = shown.q.detach().clone().double().requires_grad_(True)
    plain = HiddenUtility(ins, ctx, theta, trajectory_features, robot)
    (full,) = torch.autograd.grad(plain.path_cost(type(shown)(q, shown.keyframes)), q)
    inner = [i for i in range(1, shown.num_waypoints) if i not in shown.keyframes]
    stops = [0, *shown.keyframes]
    fast = HiddenUtility(
        ins, ctx, theta, trajectory_features, robot, gradient=trajectory_cost_gradient
    )
    full = full[:, 0:2]
    assert torch.equal(plain.path_cost_gradient(shown)[inner], full[inner])
    for u in (fast, fast):  # the second from the per-segment memo
        g = u.path_cost_gradient(shown)
        assert (
            g.shape == (shown.num_waypoints, 2) and g.dtype == torch.float64 and not g[stops].any()
        )
        # Per segment, the arm's kinematics without a gradient: the same base gradient to rounding.
        torch.testing.assert_close(g[inner], full[inner], rtol=1e-9, atol=1e-12)
    assert float(full[inner].abs().max()) > 0  # the check compares something
    assert len(fast._gradient_cache) == sum(
        1 for i in range(len(shown.keyframes)) if len(shown.segment(i)) > 2
    )


def test_pool_utilities_are_remembered_by_content(setup):
    from coactive_torch.learning.oracle import segment_hidden_utilities
    from coactive_torch.planning.workspace import workspace_for
    from coactive_torch.world.domain import SymbolicState

    robot, planner, theta, _oracle, ins, ctx = setup
    q0 = robot.stow(ctx.scene.robot_start, 0.08).double().numpy()
    cs = planner.candidates(
        workspace_for(ctx),
        ins.gold_sequence[0],
        SymbolicState.initial(ctx.scene),
        q0,
        ins.gold_sequence[1],
        frozenset(),
    )
    step = ins.gold[0]
    u = segment_hidden_utilities(cs.features, cs.q, step, theta, robot)
    assert (
        segment_hidden_utilities(cs.features.clone(), cs.q.clone(), step, theta, robot) is u
    )  # same content
    q = cs.q.clone()
    q[0, -1, 0] += 0.5  # one candidate's stop moved: computed afresh
    moved = segment_hidden_utilities(cs.features, q, step, theta, robot)
    assert moved is not u and float(moved[0]) != float(u[0]) and torch.equal(moved[1:], u[1:])
    assert segment_hidden_utilities(cs.features, cs.q, step, theta * 2, robot) is not u


def test_coactive_user_returns_a_better_trajectory_and_nothing_else(setup):
    q = make_query(setup, wrong_object(setup[4], setup[5].scene))
    fb = CoactiveUser(informativeness=0.8).respond(q, np.random.default_rng(0))
    assert isinstance(fb, Correction)
    assert [f.name for f in dataclasses.fields(fb)] == ["trajectory"]
    assert isinstance(fb.trajectory, Trajectory)
    assert q.utility(fb.trajectory) > q.utility(q.shown)
    # Slight, not optimal: the optimum is still better.
    assert q.utility(q.optimal()) > q.utility(fb.trajectory)


def test_coactive_user_is_satisfied_by_the_optimum(setup):
    _robot, _planner, _theta, oracle, ins, ctx = setup
    q = make_query(setup, ins.gold_sequence)
    q = dataclasses.replace(q, shown=oracle.optimal(ins, ctx))
    fb = CoactiveUser().respond(q, np.random.default_rng(0))
    assert fb is None or q.utility(fb.trajectory) - q.utility(q.shown) < 1.0


def test_informativeness_scales_the_drag(setup):
    q = make_query(setup, wrong_object(setup[4], setup[5].scene))

    def best_drag(alpha):
        drags = [
            e
            for e in CoactiveUser(informativeness=alpha).candidate_edits(q)
            if e.kind == "drag_stop"
        ]
        return max(e.gain for e in drags)

    # Dragging all the way toward the goal helps more than dragging 30 % of the way.
    assert best_drag(1.0) > max(best_drag(0.3), 0.0)


def test_boolean_expert_random_and_noisy_users(setup):
    _robot, _planner, _theta, oracle, ins, ctx = setup
    bad = make_query(setup, wrong_object(ins, ctx.scene))
    good = dataclasses.replace(bad, shown=oracle.optimal(ins, ctx))
    rng = np.random.default_rng(0)
    assert BooleanUser().respond(good, rng) == Judgement(True)
    assert BooleanUser().respond(bad, rng) == Judgement(False)
    demo = ExpertUser().respond(bad, rng)
    assert isinstance(demo, Demonstration) and demo.sequence == ins.gold_sequence
    rnd = RandomUser().respond(bad, rng)
    assert isinstance(rnd, Correction) and not torch.equal(rnd.trajectory.q, bad.shown.q)
    adversary = NoisyUser(CoactiveUser(), fraction=1.0, adversarial=1.0)
    worse = adversary.respond(good, rng)
    assert isinstance(worse, Correction) and good.utility(worse.trajectory) < good.utility(
        good.shown
    )
    flipped = NoisyUser(BooleanUser(), fraction=1.0).respond(good, rng)
    assert flipped == Judgement(False)
    honest = NoisyUser(CoactiveUser(), fraction=0.0).respond(bad, np.random.default_rng(1))
    assert bad.utility(honest.trajectory) > bad.utility(bad.shown)


def test_stop_on_the_wrong_side_of_the_bed_is_dropped_where_it_belongs(setup, dataset):
    # tr_027: the default planner stops at the far side of the bed; 80 % of the way to the
    # gold stop is inside the bed, so the user drags the stop all the way (free floor).
    robot, planner, theta, oracle, _, _ = setup
    ins = next(i for i in dataset.train if i.id == "tr_027")
    ctx = dataset.context(ins.task.scene_id)
    shown = planner.plan(ins.gold_sequence, ctx).trajectory
    gold = torch.tensor(ins.final_goal.goal, dtype=shown.q.dtype)
    assert float((shown.q[-1, :2] - gold).norm()) > 0.5
    u = HiddenUtility(ins, ctx, theta, trajectory_features, robot)
    q = Query(
        instruction=ins,
        ctx=ctx,
        shown=shown,
        utility=u,
        optimal=lambda: oracle.optimal(ins, ctx),
        robot=robot,
    )
    partial = shown.q[-1, :2] + 0.8 * (gold - shown.q[-1, :2])
    from coactive_torch.world.robot import FOOTPRINT_RADIUS

    assert not ctx.grid.is_free(float(partial[0]), float(partial[1]), FOOTPRINT_RADIUS)
    fb = CoactiveUser(informativeness=0.8).respond(q, np.random.default_rng(0))
    assert isinstance(fb, Correction)
    assert float((fb.trajectory.q[-1, :2] - gold).norm()) < 1e-4


def test_coactive_answers_are_remembered_by_the_content_of_what_they_depend_on(setup):
    q = make_query(setup, wrong_object(setup[4], setup[5].scene))
    user = CoactiveUser(informativeness=0.8)
    first = user.respond(q, np.random.default_rng(0))
    assert user.respond(q, np.random.default_rng(1)) is first
    # Another user with the same settings, and an equal utility built anew (another run of a
    # sweep worker), get the remembered answer; it is what computing it afresh gives.
    robot, _planner, theta, _oracle, ins, ctx = setup
    equal = dataclasses.replace(
        q, utility=HiddenUtility(ins, ctx, theta.clone(), trajectory_features, robot)
    )
    assert CoactiveUser(informativeness=0.8).respond(equal, np.random.default_rng(0)) is first
    with caching(False):
        fresh = CoactiveUser(informativeness=0.8).respond(q, np.random.default_rng(0))
    assert fresh is not first and torch.equal(fresh.trajectory.q, first.trajectory.q)
    # Another shown trajectory, another θ* or other settings are answered anew.
    moved = dataclasses.replace(q, shown=first.trajectory)
    assert user.respond(moved, np.random.default_rng(0)) is not first
    other_taste = dataclasses.replace(
        q, utility=HiddenUtility(ins, ctx, theta * 1.5, trajectory_features, robot)
    )
    assert user.respond(other_taste, np.random.default_rng(0)) is not first
    assert CoactiveUser(informativeness=0.5).respond(q, np.random.default_rng(0)) is not first
