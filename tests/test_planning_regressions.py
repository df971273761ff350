"""Gold sequences the planner used to fall back on, and the mechanisms that fixed them.

Each instruction below failed before (docs/planning.md, "Reachability"): the tuck after a
grasp brushed the island's edge between checked states (te_004, tr_001), the carry
posture at the kitchen island's face was rejected by a nearest-cell height lookup
(tr_019), a one-cell corridor behind living_room_01's sofa was beyond the RRT budget,
from the start and while carrying (tr_023, tr_014), the IK table kept only arm poses that
touch the books (tr_022), and the sofa's free spot was out of reach from the approach
poses (te_017).
"""

from __future__ import annotations

import numpy as np
import pytest
import torch

from coactive_torch.metrics import end_distance, end_success
from coactive_torch.planning import PlannerConfig, TrajectoryPlanner, workspace_for
from coactive_torch.planning.candidates.phases import ROUTE_NOTE
from coactive_torch.planning.validity.arm import SURFACE_EDGE, surface_above

PREVIOUSLY_FAILING = ("te_004", "tr_001", "tr_019", "tr_023", "tr_014", "tr_022", "te_017")


@pytest.fixture(scope="module")
def planner():
    # The learner's planner (learning.factory.make_planner's defaults).
    return TrajectoryPlanner(config=PlannerConfig(candidates=8, seed=0))


def _instruction(dataset, iid):
    return next(i for i in dataset.train + dataset.test if i.id == iid)


@pytest.mark.parametrize("iid", PREVIOUSLY_FAILING)
def test_previously_failing_gold_sequences_reach_their_goals(dataset, planner, robot, iid):
    ins = _instruction(dataset, iid)
    ctx = dataset.context(ins.task.scene_id)
    result = planner.plan(ins.gold_sequence, ctx)
    for sp in result.segments:
        assert not sp.fallback and bool(sp.reached[sp.chosen]), (
            f"{iid} {sp.action}: {sp.goal.reason or sp.info[sp.chosen].note}"
        )
    d = end_distance(result.trajectory, ins.final_goal, robot)
    assert end_success(d, ins.final_goal), f"{iid}: ends {d:.3f} m from the gold goal"
    # Every returned waypoint is collision-free in pybullet (documented exemptions).
    prev = frozenset()
    for sp in result.segments:
        exempt = sp.goal.exempt | prev
        for c in range(len(sp.candidates)):
            for w, q in enumerate(sp.candidates[c].double().numpy()):
                contacts = ctx.physics.contacts(q, ignore=exempt)
                assert not contacts, f"{iid} {sp.action} candidate {c} waypoint {w}: {contacts[:2]}"
        prev = sp.goal.exempt


def test_narrow_passage_takes_the_grid_route_deterministically(dataset, planner):
    """tr_023: the lamp's corner of living_room_01 is behind a one-cell gap.

    The same route twice.
    """
    ins = _instruction(dataset, "tr_023")
    ctx = dataset.context(ins.task.scene_id)
    ws = workspace_for(ctx)
    ws.clear_caches()
    first = planner.plan(ins.gold_sequence, ctx)
    nav = first.segments[0]
    assert any(ROUTE_NOTE in i.note for i in nav.info if i.reached)
    ws.clear_caches()
    again = planner.plan(ins.gold_sequence, ctx)
    for a, b in zip(first.segments, again.segments, strict=True):
        assert torch.equal(a.candidates, b.candidates)


def test_gripper_over_a_surface_uses_exact_footprints(dataset):
    """Near an edge the footprint decides, not the nearest grid cell.

    Here: kitchen_05's island, top 0.92 m.
    """
    ctx = dataset.context("kitchen_05")
    ws = workspace_for(ctx)
    island = ctx.scene.object("kitchen_island_1")
    heights = ws.geometry.masked_height(frozenset())
    face = island.xy + island.front * island.extents[0] / 2
    z = 0.90  # the carry posture's gripper height, below the island's top
    # Just outside the front face, and right at it: not over the island.
    for out in (0.015, 0.0):
        p = face + island.front * out
        assert not surface_above(ws.geometry, heights, float(p[0]), float(p[1]), z)
    # Clearly inside it: over it (but not above it).
    p = face - island.front * (2 * SURFACE_EDGE + 0.02)
    assert surface_above(ws.geometry, heights, float(p[0]), float(p[1]), z)
    assert not surface_above(ws.geometry, heights, float(p[0]), float(p[1]), island.top_z + 0.01)
    # Outside the room.
    x0, _, y0, _ = ctx.scene.bounds
    assert surface_above(ws.geometry, heights, x0 - 0.1, y0 - 0.1, z)


def test_a_pick_stop_the_arm_cannot_tuck_from_is_avoided(dataset, planner, monkeypatch):
    """The next-best candidate is chosen if the tuck after a PICK fails from the best one's stop."""
    import coactive_torch.planning.planner as planner_module

    ins = _instruction(
        dataset, "tr_014"
    )  # NAVIGATE(book_1), PICK(book_1), NAVIGATE(armchair_1), PLACE(...)
    ctx = dataset.context(ins.task.scene_id)
    base = planner.plan(ins.gold_sequence, ctx)
    pick = base.segments[1]
    assert pick.action.name == "PICK" and pick.chosen == 0
    first_end = pick.candidates[0, -1].double().numpy()
    others = [
        c
        for c in range(1, len(pick.candidates))
        if bool(pick.reached[c])
        and not torch.allclose(pick.candidates[c, -1], pick.candidates[0, -1])
    ]
    assert others, "the PICK needs candidates ending elsewhere"
    real = planner_module.arm_motion

    def failing_from_first(ws, b, arm_from, arm_to, **kw):
        out = real(ws, b, arm_from, arm_to, **kw)
        if np.allclose(arm_from, first_end[3:8]) and np.allclose(b, first_end[:3]):
            return out[0], False, "forced", False
        return out

    monkeypatch.setattr(planner_module, "arm_motion", failing_from_first)
    result = planner.plan(ins.gold_sequence, ctx)
    pick = result.segments[1]
    assert pick.chosen == others[0] and bool(pick.reached[pick.chosen])
    assert torch.equal(result.segments[2].candidates[0, 0], pick.best[-1])


def test_carry_fits_is_the_arm_checkers_verdict(dataset):
    """``carry_fits`` (pybullet + gripper height) equals ``make_arm_validity(carrying=True)``.

    Compared on the carry posture.
    """
    from coactive_torch.planning.goals.resolve import carry_fits
    from coactive_torch.planning.validity.arm import make_arm_validity
    from coactive_torch.world.robot import CARRY_ARM, GRIPPER_CLOSED

    ctx = dataset.context("kitchen_05")
    ws = workspace_for(ctx)
    rng = np.random.default_rng(0)
    x0, x1, y0, y1 = ctx.scene.bounds
    exempt = frozenset({"box_2"})
    checked = rejected = 0
    for _ in range(400):
        base = np.array([rng.uniform(x0, x1), rng.uniform(y0, y1), rng.uniform(-np.pi, np.pi)])
        if not ws.grid.is_free(float(base[0]), float(base[1]), 0.30):
            continue
        valid = make_arm_validity(
            ws.geometry, ws.fixed_hits, base, gripper=GRIPPER_CLOSED, exempt=exempt, carrying=True
        )
        expected = bool(valid(np.asarray(CARRY_ARM, dtype=float)))
        assert carry_fits(ws, base, exempt) == expected, f"base {base.round(3)}"
        checked += 1
        rejected += not expected
    assert checked > 100 and rejected > 0
