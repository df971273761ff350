"""Goals: where segments end, how the gripper acts at the stops.

Also what happens when a goal is out of reach.
"""

from __future__ import annotations

import dataclasses
import time

import numpy as np
import pytest
import torch

from coactive_torch.planning import TrajectoryPlanner, workspace_for
from coactive_torch.planning.goals.ik import IK_TOLERANCE
from coactive_torch.world.action_sites import interaction_point
from coactive_torch.world.context import SceneContext
from coactive_torch.world.domain import parse_action
from coactive_torch.world.robot import RobotModel
from coactive_torch.world.scene import Wall
from coactive_torch.world.stops import ACTION_KIND, POUR_ROLL, read_stops

BASE_TOLERANCE = 1e-3
"""A reached base goal is the goal pose itself (float32 rounding)."""


@pytest.fixture(scope="module")
def robot64():
    return RobotModel(dtype=torch.float64)


def _seq(*names):
    return [parse_action(a) for a in names]


def test_goals_are_reached_within_tolerance(ctx, robot64):
    seq = _seq(
        "NAVIGATE(coffee_table_1)",
        "PICK(mug_1)",
        "POUR(mug_1,cup_1)",
        "NAVIGATE(side_table_1)",
        "PLACE(mug_1,on,side_table_1)",
        "NAVIGATE(tv_1)",
        "TURN_OFF(tv_1)",
    )
    result = TrajectoryPlanner().plan(seq, ctx)
    assert result.reached and not result.fallback
    for sp in result.segments:
        end = sp.best[-1].double()
        if sp.action.name == "NAVIGATE":
            options = np.stack([o.base for o in sp.goal.options])
            d = np.linalg.norm(options[:, :2] - end[:2].numpy(), axis=1).min()
            assert d <= BASE_TOLERANCE, (
                f"{sp.action}: base {end[:3]} is {d:.4f} m from every goal pose"
            )
        else:
            grip = robot64.fk(end).gripper.numpy()
            err = np.linalg.norm(grip - interaction_point(ctx.scene, sp.action))
            assert err <= IK_TOLERANCE + 1e-4, (
                f"{sp.action}: gripper {err:.4f} m from the interaction point"
            )


def test_stops_read_as_their_actions(ctx, robot64):
    """The gripper closes at PICK, opens at PLACE, the wrist rolls at POUR.

    The arm tucks for NAVIGATE.
    """
    seq = _seq(
        "NAVIGATE(coffee_table_1)",
        "PICK(mug_1)",
        "POUR(mug_1,cup_1)",
        "NAVIGATE(side_table_1)",
        "PLACE(mug_1,on,side_table_1)",
        "NAVIGATE(tv_1)",
        "TURN_OFF(tv_1)",
    )
    traj = TrajectoryPlanner().plan(seq, ctx).trajectory
    stops = read_stops(traj.q.double(), traj.keyframes, robot64)
    assert [s.kind for s in stops] == [ACTION_KIND[a.name] for a in seq]
    pour = traj.q[traj.keyframes[2]]
    assert abs(float(pour[7])) > POUR_ROLL
    k_pick = traj.keyframes[1]
    assert float(traj.q[k_pick - 1, 8]) > 0.04 > 0.02 > float(traj.q[k_pick, 8])
    assert all(float(traj.q[t, 8]) < 0.02 for t in range(k_pick, traj.keyframes[4]))


def test_navigate_goals_offer_several_stops(ctx):
    """Where to stop is part of the candidate set.

    NAVIGATE candidates end at different goal poses.
    """
    result = TrajectoryPlanner().plan(_seq("NAVIGATE(bookshelf_1)"), ctx)
    sp = result.segments[0]
    assert len(sp.candidates) >= TrajectoryPlanner().config.k
    ends = {tuple(np.round(c[-1, 0:2].numpy(), 2)) for c in sp.candidates}
    assert len(ends) >= 2


def test_manipulation_keeps_the_base_when_it_can_reach(ctx):
    result = TrajectoryPlanner().plan(_seq("NAVIGATE(coffee_table_1)", "PICK(mug_1)"), ctx)
    nav, pick = result.segments
    assert pick.goal.stay
    base = nav.best[-1, 0:3]
    assert torch.allclose(
        pick.candidates[:, :, 0:3], base.expand_as(pick.candidates[:, :, 0:3]), atol=1e-6
    )


def test_manipulation_moves_the_base_first_when_out_of_reach(ctx, robot64):
    """PICK without NAVIGATE: the segment drives to an approach pose, then reaches."""
    result = TrajectoryPlanner().plan(_seq("PICK(mug_1)"), ctx)
    sp = result.segments[0]
    assert not sp.goal.stay and bool(sp.reached[sp.chosen])
    assert float((sp.best[-1, 0:2] - sp.best[0, 0:2]).norm()) > 0.5
    grip = robot64.fk(sp.best[-1].double()).gripper.numpy()
    assert np.linalg.norm(grip - interaction_point(ctx.scene, sp.action)) <= IK_TOLERANCE + 1e-4


@pytest.fixture(scope="module")
def walled(living_room):
    """living_room_01 with the plant's corner walled off."""
    walls = (*living_room.walls, Wall((4.3, 5.2), (4.3, 3.3)), Wall((4.25, 3.3), (6.2, 3.3)))
    c = SceneContext(dataclasses.replace(living_room, walls=walls))
    yield c
    c.close()


def test_unreachable_goal_falls_back_to_the_nearest_reachable_pose(walled):
    t0 = time.perf_counter()
    result = TrajectoryPlanner().plan(_seq("NAVIGATE(plant_1)"), walled)
    assert time.perf_counter() - t0 < 5.0
    sp = result.segments[0]
    assert sp.fallback and result.fallback and not result.reached
    assert not bool(sp.reached.any())
    assert sp.goal.reason and "unreachable" in sp.goal.reason
    end = sp.best[-1].double().numpy()
    ws = workspace_for(walled)
    # It stops in the robot's own free space, as close to the enclosure as the footprint allows.
    assert ws.component_at(end[0], end[1]) == ws.component_at(*walled.scene.robot_start[:2])
    assert end[0] > 3.5 and end[1] > 2.6
    assert not walled.physics.in_collision(end)


def test_unreachable_reach_is_flagged(ctx):
    """PLACE on the top of the 1.9 m bookshelf: no collision-free arm pose reaches it."""
    seq = _seq(
        "NAVIGATE(coffee_table_1)",
        "PICK(mug_1)",
        "NAVIGATE(bookshelf_1)",
        "PLACE(mug_1,on,bookshelf_1)",
    )
    result = TrajectoryPlanner().plan(seq, ctx)
    place = result.segments[-1]
    assert place.fallback and not result.reached
    assert place.goal.reason is not None
    assert not any(s.fallback for s in result.segments[:2])


def test_every_solve_is_time_bounded(ctx):
    """A tiny wall-clock cap still returns (with inexact candidates flagged), never hangs."""
    from coactive_torch.planning import PlannerConfig

    planner = TrajectoryPlanner(
        config=PlannerConfig(
            time_cap=1e-4, base_iterations=10**7, ao_iterations=10**7, arm_iterations=10**7
        )
    )
    t0 = time.perf_counter()
    result = planner.plan(_seq("NAVIGATE(side_table_1)", "PICK(book_1)"), ctx)
    assert time.perf_counter() - t0 < 10.0
    assert len(result.segments) == 2


def test_goal_features_can_express_the_datasets_stop_convention(scenes):
    """Weights mirroring data/annotation.py's NAVIGATE convention pick the gold stop."""
    from coactive_torch.data.annotation import annotate_goals
    from coactive_torch.planning import PlanCost
    from coactive_torch.planning.bench_sequences import fetch_and_place, single_actions

    convention = PlanCost.from_dict(
        {
            "goal_not_front": 1.0,
            "goal_near_person": 1.5,
            "goal_blocks_view": 2.0,
            "goal_behind_person": 1.0,
            "goal_reach": 0.5,
            "length": 0.01,
        }
    )
    planner = TrajectoryPlanner(convention)
    hits = total = 0
    for sid in ("living_room_01", "living_room_02", "bedroom_01"):
        c = SceneContext(scenes[sid])
        for seq in fetch_and_place(c.scene, 3, seed=0) + single_actions(c.scene):
            try:
                gold = annotate_goals(c, list(seq))
            except ValueError:
                continue
            result = planner.plan(seq, c)
            for sp, goal in zip(result.segments, gold, strict=True):
                if sp.action.name == "NAVIGATE" and not sp.fallback:
                    total += 1
                    hits += float(np.linalg.norm(sp.best[-1, :2].numpy() - np.asarray(goal))) < 0.35
        c.close()
    assert total >= 8 and hits / total >= 0.8, f"{hits}/{total}"
