"""φ_lang on hand-built corrections: wrong object, wrong relation, missing step, path shape."""

from __future__ import annotations

import numpy as np
import pytest
import torch
from handmade import handmade_trajectory

from coactive_torch.attribution.inverse import infer_sequence
from coactive_torch.feedback.coactive import stop_configs
from coactive_torch.feedback.edits import delete_stop, drag_stop, drag_waypoint, insert_stop
from coactive_torch.world.action_sites import interaction_point
from coactive_torch.world.context import SceneContext
from coactive_torch.world.domain import format_sequence, parse_action
from coactive_torch.world.stops import read_stops


def acts(*texts):
    return [parse_action(t) for t in texts]


@pytest.fixture(scope="module")
def kitchen(scenes):
    ctx = SceneContext(scenes["kitchen_01"])
    yield ctx
    ctx.close()


def gripper_at(traj, robot, stop):
    return read_stops(traj.q, traj.keyframes, robot)[stop].gripper


def test_handmade_stops_read_back_as_their_actions(kitchen, robot):
    seq = acts("NAVIGATE(mug_1)", "PICK(mug_1)", "NAVIGATE(sink_1)", "PLACE(mug_1,in,sink_1)")
    traj = handmade_trajectory(kitchen, robot, seq)
    kinds = [s.kind for s in read_stops(traj.q, traj.keyframes, robot)]
    assert kinds == ["stop", "grasp", "stop", "release"]
    p = interaction_point(kitchen.scene, seq[1])
    assert np.linalg.norm(gripper_at(traj, robot, 1) - p) < 0.02


def test_wrong_object_is_a_target_substitution(kitchen, robot):
    seq = acts("NAVIGATE(mug_1)", "PICK(mug_1)")
    shown = handmade_trajectory(kitchen, robot, seq)
    want = interaction_point(kitchen.scene, parse_action("PICK(mug_2)"))
    have = gripper_at(shown, robot, 1)
    # The user drags the grasp 80 % of the way to the other mug.
    corrected = drag_stop(shown, 1, torch.as_tensor(0.8 * (want[:2] - have[:2])))
    inf = infer_sequence(
        shown_sequence=seq, shown=shown, corrected=corrected, ctx=kitchen, robot=robot
    )
    assert inf.sequence is not None
    assert format_sequence(inf.sequence) == "NAVIGATE(mug_2) PICK(mug_2)"
    assert [e.kind for e in inf.edits] == ["substitute"]
    assert inf.same_target == [False, False]


def test_wrong_relation_is_a_relation_change(kitchen, robot):
    seq = acts("NAVIGATE(mug_1)", "PICK(mug_1)", "NAVIGATE(sink_1)", "PLACE(mug_1,in,sink_1)")
    shown = handmade_trajectory(kitchen, robot, seq)
    near = interaction_point(kitchen.scene, parse_action("PLACE(mug_1,near,sink_1)"))
    have = gripper_at(shown, robot, 3)
    corrected = drag_stop(shown, 3, torch.as_tensor(near[:2] - have[:2]))
    inf = infer_sequence(
        shown_sequence=seq, shown=shown, corrected=corrected, ctx=kitchen, robot=robot
    )
    assert inf.sequence is not None and str(inf.sequence[-1]) == "PLACE(mug_1,near,sink_1)"
    assert "relation" in [e.kind for e in inf.edits]


def test_missing_step_is_inserted_from_an_added_stop(kitchen, robot):
    # The robot skipped turning on the kettle; the user adds that stop.
    seq = acts("NAVIGATE(mug_1)", "PICK(mug_1)")
    shown = handmade_trajectory(kitchen, robot, seq)
    kettle = parse_action("TURN_ON(kettle_1)")
    goal = tuple(interaction_point(kitchen.scene, kettle))
    nav = handmade_trajectory(kitchen, robot, acts("NAVIGATE(kettle_1)"))
    pre = nav.q[-1].clone()
    pre[8] = 0.0  # still holding the mug on the way over
    cfg = stop_configs(robot, kettle, goal, pre, kitchen.scene.object("kettle_1").xy, holding=True)
    corrected = insert_stop(shown, 1, torch.cat([pre[None], cfg]))
    inf = infer_sequence(
        shown_sequence=seq, shown=shown, corrected=corrected, ctx=kitchen, robot=robot
    )
    assert inf.sequence is not None
    assert format_sequence(inf.sequence).endswith("TURN_ON(kettle_1)")
    assert "insert" in [e.kind for e in inf.edits]


def test_extra_step_is_dropped(kitchen, robot):
    seq = acts("NAVIGATE(mug_1)", "PICK(mug_1)", "NAVIGATE(sink_1)")
    shown = handmade_trajectory(kitchen, robot, seq)
    corrected = delete_stop(shown, 2)
    inf = infer_sequence(
        shown_sequence=seq, shown=shown, corrected=corrected, ctx=kitchen, robot=robot
    )
    assert (
        inf.sequence is not None and format_sequence(inf.sequence) == "NAVIGATE(mug_1) PICK(mug_1)"
    )


def test_pure_path_shape_correction_changes_no_symbol(kitchen, robot):
    seq = acts("NAVIGATE(sink_1)")
    shown = handmade_trajectory(kitchen, robot, seq)
    corrected = drag_waypoint(shown, 4, torch.tensor([0.0, 0.4], dtype=shown.q.dtype))
    inf = infer_sequence(
        shown_sequence=seq, shown=shown, corrected=corrected, ctx=kitchen, robot=robot
    )
    assert inf.sequence is None and not inf.changes_language
    assert inf.same_target == [True]


def test_moved_stop_near_the_same_object_is_a_planning_matter(kitchen, robot):
    seq = acts("NAVIGATE(kitchen_island_1)")
    shown = handmade_trajectory(kitchen, robot, seq)
    corrected = drag_stop(shown, 0, torch.tensor([0.5, 0.0], dtype=shown.q.dtype))
    inf = infer_sequence(
        shown_sequence=seq, shown=shown, corrected=corrected, ctx=kitchen, robot=robot
    )
    assert inf.sequence is None
    assert [e.kind for e in inf.edits] == ["move"]


def test_stop_dragged_round_to_the_other_side_keeps_its_target(kitchen, robot):
    # The user wants the robot on another side of the island: a long drag, but it ends at a
    # place to stand at the same island, so it is the planner's choice, not a new referent.
    from coactive_torch.world.action_sites import approach_poses

    island = kitchen.scene.object("kitchen_island_1")
    poses = approach_poses(kitchen.scene, island, kitchen.grid)
    a = next(p for p in poses if p.face == "left")
    b = next(p for p in poses if p.face == "right")
    seq = acts("NAVIGATE(kitchen_island_1)")
    shown = handmade_trajectory(kitchen, robot, seq, stand={"kitchen_island_1": a.xy})
    corrected = drag_stop(shown, 0, torch.tensor(np.subtract(b.xy, a.xy), dtype=shown.q.dtype))
    assert np.linalg.norm(np.subtract(b.xy, a.xy)) > 1.0
    inf = infer_sequence(
        shown_sequence=seq, shown=shown, corrected=corrected, ctx=kitchen, robot=robot
    )
    assert inf.sequence is None
    assert inf.same_target == [True]
    assert [e.kind for e in inf.edits] == ["move"]


def test_base_stop_dragged_to_another_object_still_retargets(kitchen, robot):
    from coactive_torch.world.action_sites import approach_poses

    seq = acts("NAVIGATE(fridge_1)")
    shown = handmade_trajectory(kitchen, robot, seq)
    have = shown.q[-1, :2].numpy()
    want = np.array(
        approach_poses(kitchen.scene, kitchen.scene.object("sink_1"), kitchen.grid)[0].xy
    )
    corrected = drag_stop(shown, 0, torch.as_tensor(0.8 * (want - have), dtype=shown.q.dtype))
    inf = infer_sequence(
        shown_sequence=seq, shown=shown, corrected=corrected, ctx=kitchen, robot=robot
    )
    assert inf.sequence is not None and inf.same_target == [False]
    assert [e.kind for e in inf.edits] == ["substitute"]


def test_a_retarget_the_task_cannot_execute_is_read_as_a_moved_stop(kitchen, robot):
    # Dragged toward the sink, the stop before OPEN(fridge_1) would make it OPEN(sink_1), which
    # the domain rejects: with ``reread_rejected`` the same drag says "stand elsewhere at the
    # fridge"; without it the correction has no reading at all.
    from coactive_torch.world.action_sites import approach_poses

    seq = acts("NAVIGATE(fridge_1)", "OPEN(fridge_1)")
    shown = handmade_trajectory(kitchen, robot, seq)
    have = shown.q[shown.keyframes[0], :2].numpy()
    want = np.array(
        approach_poses(kitchen.scene, kitchen.scene.object("sink_1"), kitchen.grid)[0].xy
    )
    corrected = drag_stop(shown, 0, torch.as_tensor(0.8 * (want - have), dtype=shown.q.dtype))
    plain, reread = (
        infer_sequence(
            shown_sequence=seq,
            shown=shown,
            corrected=corrected,
            ctx=kitchen,
            robot=robot,
            reread_rejected=flag,
        )
        for flag in (False, True)
    )
    assert plain.sequence is None and [e.kind for e in plain.edits] == ["substitute", "reject"]
    assert plain.same_target == [False, False]
    assert reread.sequence is None and not reread.changes_language
    assert [e.kind for e in reread.edits] == ["move", "reject"]
    assert "sink_1" in reread.edits[0].detail and "read as a moved stop" in reread.edits[0].detail
    assert reread.same_target == [True, True]
    assert reread.stop_pairs == plain.stop_pairs == [(0, 0), (1, 1)]
