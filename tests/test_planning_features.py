"""Trajectory features ψ and the cost θ_plan: batching, gradients, meaning."""

from __future__ import annotations

import math

import numpy as np
import pytest
import torch

from coactive_torch.planning import (
    FEATURE_NAMES,
    PlanCost,
    Trajectory,
    TrajectoryPlanner,
    workspace_for,
)
from coactive_torch.planning.cost.features import (
    FEATURE_INDEX,
    segment_features,
    trajectory_segment_features,
)
from coactive_torch.planning.cost.plan_cost import DEFAULT_WEIGHTS
from coactive_torch.world.domain import parse_action
from coactive_torch.world.robot import CARRY_ARM, GRIPPER_CLOSED, GRIPPER_OPEN, STOW_ARM

PINNED = (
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
HUMAN_AWARE = (
    "person_proximity",
    "view_crossing",
    "behind_person",
    "carry_over_person",
    "carry_over_fragile",
    "goal_not_front",
    "goal_near_person",
    "goal_blocks_view",
    "goal_behind_person",
)
SEQ = [
    "NAVIGATE(coffee_table_1)",
    "PICK(mug_1)",
    "NAVIGATE(side_table_1)",
    "PLACE(mug_1,on,side_table_1)",
]


@pytest.fixture(scope="module")
def plan(ctx):
    return TrajectoryPlanner().plan([parse_action(a) for a in SEQ], ctx)


def _line(a, b, n=20, arm=STOW_ARM, grip=GRIPPER_OPEN, yaw=None, dtype=torch.float64):
    """A straight base segment (n+1, 9) from a to b."""
    t = torch.linspace(0, 1, n + 1, dtype=dtype)[:, None]
    xy = torch.tensor(a, dtype=dtype) + t * (
        torch.tensor(b, dtype=dtype) - torch.tensor(a, dtype=dtype)
    )
    heading = math.atan2(b[1] - a[1], b[0] - a[0]) if yaw is None else yaw
    q = torch.zeros(n + 1, 9, dtype=dtype)
    q[:, 0:2] = xy
    q[:, 2] = heading
    q[:, 3:8] = torch.tensor(arm, dtype=dtype)
    q[:, 8] = grip
    return q


def test_feature_names_are_stable():
    assert FEATURE_NAMES == PINNED
    assert len(set(FEATURE_NAMES)) == len(FEATURE_NAMES)


def test_default_cost_is_blind_to_people():
    cost = PlanCost()
    d = cost.to_dict()
    assert d["length"] > 0 and d["obstacle_proximity"] > 0 and 0 < d["smoothness"] < d["length"]
    assert all(d[n] == 0.0 for n in HUMAN_AWARE)
    assert set(DEFAULT_WEIGHTS) <= set(FEATURE_NAMES)


def test_cost_from_dict_and_state_dict_round_trip():
    cost = PlanCost.from_dict({"length": 2.0, "goal_blocks_view": 5.0})
    assert cost.to_dict()["goal_blocks_view"] == 5.0 and cost.to_dict()["rotation"] == 0.0
    other = PlanCost()
    other.load_state_dict(cost.state_dict())
    assert torch.equal(other.theta, cost.theta)
    with pytest.raises(ValueError, match="unknown plan feature"):
        PlanCost.from_dict({"lenght": 1.0})
    psi = torch.rand(4, len(FEATURE_NAMES))
    assert torch.allclose(cost(psi), psi @ cost.theta.detach())


def test_batched_features_equal_per_candidate(ctx, plan):
    st = workspace_for(ctx).tensors()
    for sp in plan.segments:
        focus = (
            None if sp.goal.focus is None else torch.as_tensor(sp.goal.focus, dtype=torch.float32)
        )
        batched = segment_features(sp.candidates, st, focus=focus)
        assert batched.shape == (len(sp.candidates), len(FEATURE_NAMES))
        for k in range(len(sp.candidates)):
            # Bit for bit: batching is an optimisation (memos may batch what they miss).
            assert torch.equal(batched[k], segment_features(sp.candidates[k], st, focus=focus))
        assert torch.allclose(batched, sp.features, atol=1e-5, rtol=1e-5)


def test_a_segments_features_do_not_depend_on_the_batch_around_it(ctx, plan):
    """ψ of a segment alone equals its row in any batch.

    Bit for bit (float32 and float64, with and without a focus point, carrying or not): memos may
    batch what they miss without changing results.
    """
    gen = torch.Generator().manual_seed(0)
    segs = torch.cat([sp.pool.q for sp in plan.segments])  # every generated candidate, all phases
    segs = torch.cat([segs, segs + 0.05 * torch.randn(segs.shape, generator=gen)])
    for dt in (torch.float32, torch.float64):
        st = workspace_for(ctx).tensors(dt)
        q = segs.to(dt)
        focus = torch.tensor([3.0, 2.2, 0.5], dtype=dt).expand(len(q), 3)
        for f in (None, focus):
            alone = torch.stack(
                [
                    segment_features(q[i], st, focus=None if f is None else f[i])
                    for i in range(len(q))
                ]
            )
            for size in (2, 3, 5, 8, len(q)):
                for at in range(0, len(q) - size + 1, max(1, size - 1)):
                    part = segment_features(
                        q[at : at + size], st, focus=None if f is None else f[at : at + size]
                    )
                    assert torch.equal(part, alone[at : at + size]), (dt, size, at)


def test_many_trajectories_at_once_equal_one_at_a_time(ctx, plan):
    """Features of several edited trajectories, batched through a shared cache.

    They equal one call each.
    """
    from coactive_torch.planning.cost.features import trajectories_segment_features

    trajs = []
    for w in (3, 10, 40, 70):
        q = plan.trajectory.q.clone()
        q[w, 0:2] += 0.15
        trajs.append(Trajectory(q, plan.trajectory.keyframes))
    trajs.append(Trajectory(plan.trajectory.q[:41].clone(), (20, 40)))  # segments of other lengths
    trajs.append(Trajectory(trajs[0].q.double(), trajs[0].keyframes))  # and another dtype
    tensors = workspace_for(ctx).tensors
    cache: dict = {}
    with torch.no_grad():
        many = trajectories_segment_features(trajs, tensors, cache=cache)
        again = trajectories_segment_features(trajs[::-1], tensors, cache=cache)[::-1]
    for t, m, a in zip(trajs, many, again, strict=True):
        one = trajectory_segment_features(t, tensors(t.q.dtype))
        assert m.dtype == t.q.dtype and torch.equal(m, one) and torch.equal(a, one)


def test_planner_features_are_the_sum_over_segments(ctx, plan):
    planner = TrajectoryPlanner()
    per = planner.segment_features(plan.trajectory, ctx)
    assert per.shape == (len(SEQ), len(FEATURE_NAMES))
    assert torch.allclose(planner.features(plan.trajectory, ctx), per.sum(0))
    # The utility of the planner's own output matches the chosen candidates' costs.
    assert float(planner.utility(plan.trajectory, ctx).detach()) == pytest.approx(
        -plan.cost, rel=1e-4, abs=1e-4
    )


def test_utility_gradient_wrt_theta_matches_finite_differences(ctx, plan):
    planner = TrajectoryPlanner(
        PlanCost.from_dict({n: 0.3 + 0.1 * i for i, n in enumerate(FEATURE_NAMES)})
    )
    traj = plan.trajectory.detach()
    u = planner.utility(traj, ctx)
    (g,) = torch.autograd.grad(u, planner.cost.theta)
    eps = 1e-2
    for i in range(len(FEATURE_NAMES)):
        with torch.no_grad():
            planner.cost.theta[i] += eps
            up = float(planner.utility(traj, ctx))
            planner.cost.theta[i] -= 2 * eps
            down = float(planner.utility(traj, ctx))
            planner.cost.theta[i] += eps
        assert float(g[i]) == pytest.approx((up - down) / (2 * eps), rel=1e-3, abs=1e-4)


def test_utility_gradient_wrt_waypoints_matches_finite_differences(ctx, plan):
    planner = TrajectoryPlanner(PlanCost.from_dict({n: 1.0 for n in FEATURE_NAMES}))
    q0 = plan.trajectory.q.detach().double()
    keyframes = plan.trajectory.keyframes
    q = q0.clone().requires_grad_(True)
    (g,) = torch.autograd.grad(planner.utility(Trajectory(q, keyframes), ctx), q)
    rng = np.random.default_rng(0)
    interior = [t for t in range(1, q0.shape[0]) if t not in keyframes]
    picks = [(int(rng.choice(interior)), int(rng.integers(0, 8))) for _ in range(40)]
    eps = 1e-6
    checked = 0
    for t, j in picks:
        qp, qm = q0.clone(), q0.clone()
        qp[t, j] += eps
        qm[t, j] -= eps
        with torch.no_grad():
            fd = (
                float(planner.utility(Trajectory(qp, keyframes), ctx))
                - float(planner.utility(Trajectory(qm, keyframes), ctx))
            ) / (2 * eps)
        assert float(g[t, j]) == pytest.approx(fd, rel=1e-3, abs=1e-5), f"waypoint {t}, joint {j}"
        checked += abs(fd) > 1e-6
    assert checked > 10  # the sample covers coordinates the utility depends on


def test_length_does_not_depend_on_sampling(ctx):
    st = workspace_for(ctx).tensors(torch.float64)
    coarse = segment_features(_line((4.5, 0.6), (4.5, 1.6), n=5), st)
    fine = segment_features(_line((4.5, 0.6), (4.5, 1.6), n=40), st)
    i = FEATURE_INDEX["length"]
    assert float(coarse[i]) == pytest.approx(1.0, abs=1e-6) and float(fine[i]) == pytest.approx(
        1.0, abs=1e-6
    )
    j = FEATURE_INDEX["person_proximity"]
    assert float(fine[j]) == pytest.approx(float(coarse[j]), rel=0.05, abs=1e-3)


def test_human_aware_features_respond_to_people(ctx):
    """living_room_01: person_1 sits at (1.6, 2.5) watching tv_1 at (5.75, 2.5)."""
    st = workspace_for(ctx).tensors(torch.float64)
    f = lambda q: dict(zip(FEATURE_NAMES, segment_features(q, st).tolist(), strict=True))  # noqa: E731
    near = f(_line((2.4, 0.9), (2.4, 1.9)))
    far = f(_line((4.6, 0.6), (4.6, 1.6)))
    assert near["person_proximity"] > 3 * far["person_proximity"]
    crossing = f(_line((4.4, 1.5), (4.4, 3.5)))
    parallel = f(_line((4.6, 0.6), (4.6, 1.6)))
    assert crossing["view_crossing"] > 0.5 and parallel["view_crossing"] < 0.05
    # A stop on the line of sight, and one behind the person.
    blocking = f(_line((4.4, 1.2), (4.4, 2.5), yaw=0.0))
    assert blocking["goal_blocks_view"] > 0.9 and far["goal_blocks_view"] < 0.05
    behind = f(_line((0.9, 0.9), (0.75, 2.5), yaw=0.0))
    assert behind["goal_behind_person"] > 0.5 and blocking["goal_behind_person"] < 0.1
    assert behind["goal_near_person"] > 0.5 and far["goal_near_person"] < 0.05


def test_goal_front_feature(ctx):
    """The sofa's front is +x: stopping at its front scores 0, at its back ~1."""
    st = workspace_for(ctx).tensors(torch.float64)
    i = FEATURE_INDEX["goal_not_front"]
    front = segment_features(
        _line((3.4, 1.0), (2.47, 1.77), yaw=math.atan2(2.5 - 1.77, 1.6 - 2.47)), st
    )
    back = segment_features(_line((0.9, 1.2), (0.73, 2.5), yaw=0.0), st)
    assert float(front[i]) < 0.05 and float(back[i]) > 0.9


def test_carry_features_need_holding(ctx):
    """Carrying the gripper over the (fragile) tv counts.

    The same motion with an open gripper does not.
    """
    st = workspace_for(ctx).tensors(torch.float64)
    # The carry posture holds the gripper 0.42 m ahead: at x = 5.75, over the tv.
    over = _line((5.33, 1.6), (5.33, 3.4), arm=CARRY_ARM, grip=GRIPPER_CLOSED, yaw=0.0)
    empty = _line((5.33, 1.6), (5.33, 3.4), arm=CARRY_ARM, grip=GRIPPER_OPEN, yaw=0.0)
    a = dict(zip(FEATURE_NAMES, segment_features(over, st).tolist(), strict=True))
    b = dict(zip(FEATURE_NAMES, segment_features(empty, st).tolist(), strict=True))
    assert a["carry_over_fragile"] > 0.3 and b["carry_over_fragile"] == 0.0
    assert a["carry_height"] == pytest.approx(0.9, abs=0.02) and b["carry_height"] == 0.0


def test_features_of_edited_and_single_waypoint_trajectories(ctx, plan):
    planner = TrajectoryPlanner()
    q = plan.trajectory.q.clone()
    q[10, 0:2] += 0.2  # a user's drag
    edited = Trajectory(q, plan.trajectory.keyframes)
    assert torch.isfinite(planner.utility(edited, ctx))
    one = Trajectory(plan.trajectory.q[:1].clone(), (0,))
    psi = planner.features(one, ctx)
    assert psi.shape == (len(FEATURE_NAMES),) and float(psi.abs().sum()) == 0.0
    st = workspace_for(ctx).tensors(torch.float64)
    assert trajectory_segment_features(edited.detach(), st).shape == (len(SEQ), len(FEATURE_NAMES))


def test_gripper_positions_from_the_arm_memo_equal_the_chain_fk():
    from coactive_torch.planning.cost.kinematics import gripper_positions, robot_for

    torch.manual_seed(3)
    for dtype in (torch.float32, torch.float64):
        q = torch.zeros(40, 9, dtype=dtype)
        q[:, 0:3] = torch.rand(40, 3, dtype=dtype) * 4
        q[:20, 3:8] = (torch.rand(20, 5, dtype=dtype) - 0.5) * 2
        q[20:, 3:8] = q[:20, 3:8]  # the same arm poses at other base poses: memo hits
        chain = robot_for(dtype).fk(q).gripper  # the whole chain, no memo
        first = gripper_positions(q)
        again = gripper_positions(q.flip(0)).flip(0)  # every row from the memo, another batch order
        assert torch.allclose(first, chain, atol=1e-5 if dtype == torch.float32 else 1e-10)
        assert torch.equal(first, again)


def test_batched_waypoint_gradient_equals_one_backward_pass_per_segment(ctx, plan):
    """The users' waypoint gradient (in the base position) batches the segments of a trajectory into
    one backward pass; each row equals the backward pass through its segment alone, bit for bit."""
    from coactive_torch.planning.cost.features import stop_focus
    from coactive_torch.planning.cost.gradient import inner_waypoint_cost_gradient

    st = workspace_for(ctx).tensors(torch.float64)
    w = torch.linspace(0.1, 1.0, len(FEATURE_NAMES), dtype=torch.float64)
    q = plan.trajectory.q.clone()
    q[5, 0:2] += 0.1  # another trajectory than the cached plan's
    traj = Trajectory(q, plan.trajectory.keyframes)
    g = inner_waypoint_cost_gradient(traj, st, w)
    focus = stop_focus(traj.q.double(), traj.keyframes)
    for i in range(len(traj.keyframes)):
        a, b = traj.segment_bounds(i)
        seg = traj.q.double()[a : b + 1]
        xy = seg[:, 0:2].clone().requires_grad_(True)
        x = torch.cat([xy, seg[:, 2:]], dim=-1)
        (alone,) = torch.autograd.grad(
            (segment_features(x, st, focus=focus[i], arm_gradient=False).double() * w).sum(), xy
        )
        assert torch.equal(g[a + 1 : b], alone[1:-1]), i
    assert float(g.abs().max()) > 0
