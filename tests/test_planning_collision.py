"""Planner collision checking against pybullet itself (independently of the grid)."""

from __future__ import annotations

import itertools

import numpy as np
import pytest
import torch

from coactive_torch.planning import TrajectoryPlanner, workspace_for
from coactive_torch.planning.bench_sequences import fetch_and_place, single_actions
from coactive_torch.planning.validity.arm import make_arm_validity
from coactive_torch.planning.validity.base import make_base_validity
from coactive_torch.planning.validity.exemptions import exemptions
from coactive_torch.world.context import SceneContext
from coactive_torch.world.domain import Action, SymbolicState
from coactive_torch.world.robot import CARRY_ARM, GRIPPER_CLOSED, GRIPPER_OPEN, STOW_ARM

SCENES = ("living_room_01", "kitchen_01", "bedroom_02")


@pytest.fixture(scope="module")
def contexts(scenes):
    out = {sid: SceneContext(scenes[sid]) for sid in SCENES if sid in scenes}
    yield out
    for c in out.values():
        c.close()


def _random_poses(scene, n, seed):
    rng = np.random.default_rng(seed)
    x0, x1, y0, y1 = scene.bounds
    return np.column_stack(
        [rng.uniform(x0, x1, n), rng.uniform(y0, y1, n), rng.uniform(-np.pi, np.pi, n)]
    )


@pytest.mark.parametrize("carrying", [False, True])
def test_base_validity_is_sound_against_pybullet(contexts, carrying):
    """Every pose the grid test accepts is collision-free in pybullet (stowed, or carrying)."""
    for sid, ctx in contexts.items():
        ws = workspace_for(ctx)
        valid = make_base_validity(ws.geometry, carrying=carrying)
        arm, grip = (CARRY_ARM, GRIPPER_CLOSED) if carrying else (STOW_ARM, GRIPPER_OPEN)
        accepted = 0
        for pose in _random_poses(ctx.scene, 1500, seed=1 + carrying):
            if valid(*pose):
                accepted += 1
                q = np.concatenate([pose, arm, [grip]])
                assert not ctx.physics.in_collision(q), (
                    f"{sid}: grid accepts {pose.round(3)} but pybullet reports contact"
                )
        assert accepted > 150, f"{sid}: the grid test accepts almost nothing ({accepted})"


def test_base_validity_is_not_overly_conservative(contexts):
    """Poses with ample clearance in pybullet (> 0.15 m beyond the footprint) are accepted."""
    for sid, ctx in contexts.items():
        ws = workspace_for(ctx)
        valid = make_base_validity(ws.geometry, carrying=False)
        rejected = checked = 0
        for pose in _random_poses(ctx.scene, 400, seed=7):
            q = np.concatenate([pose, STOW_ARM, [GRIPPER_OPEN]])
            if ctx.physics.base_clearance(q) > 0.30 - 0.25 + 0.15:
                checked += 1
                rejected += not valid(*pose)
        assert checked > 50
        assert rejected / checked < 0.05, f"{sid}: {rejected}/{checked} clearly free poses rejected"


def test_motion_check_matches_state_checks(contexts):
    """The vectorised/inlined motion test equals testing every interpolated state."""
    ctx = contexts["living_room_01"]
    ws = workspace_for(ctx)
    anchors = (np.array([4.2, 0.7]), np.array([2.5, 4.0]))
    for carrying, inflate in ((False, 0.0), (True, 0.0), (False, 0.25)):
        valid = make_base_validity(ws.geometry, carrying=carrying, inflate=inflate, anchors=anchors)
        poses = [p for p in _random_poses(ctx.scene, 400, seed=3) if valid(*p)]
        for a, b in itertools.pairwise(poses):
            d = float(np.hypot(*(b[:2] - a[:2])))
            da = float(np.arctan2(np.sin(b[2] - a[2]), np.cos(b[2] - a[2])))
            n = max(1, int(np.ceil(max(d, 0.4 * abs(da)) / 0.03)))
            f = np.arange(1, n + 1) / n
            expected = all(
                valid(a[0] + t * (b[0] - a[0]), a[1] + t * (b[1] - a[1]), a[2] + t * da) for t in f
            )
            assert valid.motion(*a, *b, 0.03) == expected
            assert (
                valid.many(a[0] + f * (b[0] - a[0]), a[1] + f * (b[1] - a[1]), a[2] + f * da)
                == expected
            )


def test_arm_validity_equals_in_collision(contexts):
    """The fast arm checker gives pybullet's ``in_collision`` verdict, exemptions included."""
    ctx = contexts["living_room_01"]
    ws = workspace_for(ctx)
    rng = np.random.default_rng(0)
    # Arms reaching forward and down, where the coffee table (and the mug on it) is.
    lo = np.array([-0.8, 0.0, -1.8, -1.8, -2.9])
    hi = np.array([0.8, 1.9, 1.8, 1.8, 2.9])
    for base, exempt in (
        ((3.72, 2.2, np.pi), frozenset({"mug_1"})),
        ((3.72, 2.2, np.pi), frozenset()),
        ((2.9, 1.48, 1.43), frozenset()),
    ):
        valid = make_arm_validity(
            ws.geometry, ws.fixed_hits, base, gripper=GRIPPER_OPEN, exempt=exempt, carrying=False
        )
        hits = 0
        for _ in range(300):
            arm = lo + rng.random(5) * (hi - lo)
            q = np.concatenate([base, arm, [GRIPPER_OPEN]])
            expected = not ctx.physics.in_collision(q, ignore=exempt)
            hits += not expected
            assert valid(arm) == expected, f"arm {arm.round(3)} at {base}"
        assert hits > 10  # the sample does exercise contacts


def test_arm_verdicts_do_not_depend_on_what_moved_the_robot_before(scenes):
    """A checker's verdicts equal those of the same checker in an untouched world, whatever moved
    the pybullet robot between its queries: a ray cast that builds the grid (inside the first,
    carrying, checker of a world that has no grid yet), another checker at another base, a
    collision query elsewhere. The robot's pose is one shared piece of state (``pose_version``)."""
    base, exempt = (3.72, 2.2, np.pi), frozenset({"mug_1"})
    other_base = (2.9, 1.48, 1.43)
    rng = np.random.default_rng(3)
    lo, hi = np.array([-0.8, 0.0, -1.8, -1.8, -2.9]), np.array([0.8, 1.9, 1.8, 1.8, 2.9])
    arms = [lo + rng.random(5) * (hi - lo) for _ in range(60)] + [np.asarray(CARRY_ARM)] * 2
    verdicts = {}
    for disturbed in (False, True):
        ctx = SceneContext(scenes["living_room_01"])
        try:
            ws = workspace_for(ctx)
            assert (
                "grid" not in ws.geometry.__dict__
            )  # the checker below builds it: ray casts move the robot
            valid = make_arm_validity(
                ws.geometry,
                ws.fixed_hits,
                base,
                gripper=GRIPPER_CLOSED,
                exempt=exempt,
                carrying=True,
            )
            other = make_arm_validity(
                ws.geometry,
                ws.fixed_hits,
                other_base,
                gripper=GRIPPER_OPEN,
                exempt=frozenset(),
                carrying=False,
            )
            out = []
            for i, arm in enumerate(arms):
                if disturbed and i % 3 == 0:
                    other(arm)
                elif disturbed and i % 3 == 1:
                    ctx.physics.in_collision(np.zeros(9))
                elif disturbed:
                    ctx.physics.ray_down(np.array([[1.0, 1.0]]))
                out.append(valid(arm))
            verdicts[disturbed] = out
        finally:
            ctx.close()
    assert verdicts[True] == verdicts[False]
    assert 0 < sum(verdicts[False]) < len(arms)  # both verdicts occur


def test_workspace_collision_query_skips_only_bodies_out_of_reach(contexts):
    """``PlanningWorkspace.in_collision`` (far bodies not queried) gives pybullet's full verdict."""
    ctx = contexts["living_room_01"]
    ws = workspace_for(ctx)
    rng = np.random.default_rng(5)
    lo, hi = np.array([-0.8, 0.0, -1.8, -1.8, -2.9]), np.array([0.8, 1.9, 1.8, 1.8, 2.9])
    hits = 0
    for base in _random_poses(ctx.scene, 150, seed=6):
        q = np.concatenate([base, lo + rng.random(5) * (hi - lo), [GRIPPER_OPEN]])
        expected = ctx.physics.in_collision(q)
        hits += expected
        assert ws.in_collision(q) == expected, q.round(3)
    assert 10 < hits < 140


def test_only_the_physics_world_moves_the_robot():
    """Every robot move goes through ``PhysicsWorld.move_joints`` (which bumps ``pose_version``)."""
    from pathlib import Path

    import coactive_torch

    root = Path(coactive_torch.__file__).parent
    offenders = [
        str(p.relative_to(root))
        for p in root.rglob("*.py")
        if p.name != "physics.py"
        and any(w in p.read_text() for w in ("resetJointState", "resetBasePosition"))
    ]
    assert offenders == []


def test_exemptions_are_the_documented_ones(scenes):
    scene = scenes["living_room_01"]
    s0 = SymbolicState.initial(scene)
    assert exemptions(scene, s0, Action("PICK", ("mug_1",))) == {"mug_1"}
    assert exemptions(scene, s0, Action("NAVIGATE", ("sofa_1",))) == frozenset()
    held = SymbolicState(
        at="coffee_table_1", holding="mug_1", open=frozenset(), on=frozenset(), location={}
    )
    assert exemptions(scene, held, Action("NAVIGATE", ("sofa_1",))) == {"mug_1"}
    assert exemptions(scene, held, Action("PLACE", ("mug_1", "on", "side_table_1"))) == {"mug_1"}
    assert exemptions(scene, s0, Action("TURN_OFF", ("tv_1",))) == {"tv_1"}


def test_every_returned_waypoint_is_collision_free_in_pybullet(contexts):
    """All top-k candidates of all segments, checked in pybullet with the documented exemptions."""
    planner = TrajectoryPlanner()
    checked = 0
    for sid, ctx in contexts.items():
        seqs = fetch_and_place(ctx.scene, 2, seed=1) + single_actions(ctx.scene)
        for seq in seqs:
            result = planner.plan(seq, ctx)
            prev = frozenset()
            for sp in result.segments:
                exempt = sp.goal.exempt | prev
                for c in range(len(sp.candidates)):
                    for w, q in enumerate(sp.candidates[c].double().numpy()):
                        checked += 1
                        contacts = ctx.physics.contacts(q, ignore=exempt)
                        assert not contacts, (
                            f"{sid} {sp.action} candidate {c} waypoint {w}: {contacts[:2]}"
                        )
                prev = sp.goal.exempt
    assert checked > 2000


def test_planning_grid_sees_interior_walls(scenes):
    """Interior walls (2.4 m high) are obstacles for the planner (see PlanningWorkspace.grid)."""
    walled = [s for s in scenes.values() if s.walls]
    if not walled:
        pytest.skip("no scene with interior walls")
    scene = walled[0]
    ctx = SceneContext(scene)
    ws = workspace_for(ctx)
    w = scene.walls[0]
    mid = np.asarray(w.center)
    assert ws.grid.clearance_at(*mid) < 0.05
    assert torch.is_tensor(ws.tensors().person_xy)
    ctx.close()
