"""Metrics on hand-computed cases."""

from __future__ import annotations

import math

import pytest
import torch

from coactive_torch.data.instructions import GoldStep
from coactive_torch.metrics import (
    DEFINITIONS,
    RegretTracker,
    edit_distance,
    end_distance,
    end_success,
    ied,
    ndcg_at_k,
)
from coactive_torch.world.domain import parse_action
from coactive_torch.world.trajectory import Trajectory


def seq(*t):
    return [parse_action(x) for x in t]


def test_ied_and_raw_edit_distance():
    gold = seq("NAVIGATE(mug_1)", "PICK(mug_1)", "NAVIGATE(sink_1)", "PLACE(mug_1,in,sink_1)")
    assert ied(gold, gold) == 100.0 and edit_distance(gold, gold) == 0
    wrong_object = seq(
        "NAVIGATE(mug_2)", "PICK(mug_2)", "NAVIGATE(sink_1)", "PLACE(mug_2,in,sink_1)"
    )
    assert edit_distance(wrong_object, gold) == 3
    assert ied(wrong_object, gold) == pytest.approx(25.0)
    missing = gold[:2]
    assert edit_distance(missing, gold) == 2 and ied(missing, gold) == pytest.approx(50.0)
    assert ied([], gold) == 0.0 and ied([], []) == 100.0
    # Tokens include arguments: a relation change is one substitution.
    rel = gold[:3] + seq("PLACE(mug_1,near,sink_1)")
    assert edit_distance(rel, gold) == 1 and ied(rel, gold) == pytest.approx(75.0)


def test_ied_against_an_empty_gold():
    # An empty gold means "nothing should be done": doing nothing scores 100, anything else 0.
    assert ied([], []) == 100.0 and edit_distance([], []) == 0
    for pred in (seq("NAVIGATE(cat_1)"), seq("NAVIGATE(mug_1)", "PICK(mug_1)")):
        assert ied(pred, []) == 0.0 and edit_distance(pred, []) == len(pred)


def test_end_distance_uses_base_for_navigation_and_gripper_otherwise(robot):
    q = robot.stow((1.0, 2.0, 0.0)).double()
    traj = Trajectory(q[None], (0,))
    nav = GoldStep(parse_action("NAVIGATE(sofa_1)"), (4.0, 6.0))
    assert end_distance(traj, nav, robot) == pytest.approx(5.0)
    assert not end_success(5.0, nav) and end_success(0.3, nav) and not end_success(0.4, nav)
    grip = robot.fk(q).gripper
    pick = GoldStep(
        parse_action("PICK(mug_1)"),
        tuple((grip + torch.tensor([0.0, 0.1, 0.0], dtype=grip.dtype)).tolist()),
    )
    assert end_distance(traj, pick, robot) == pytest.approx(0.1, abs=1e-6)
    assert end_success(0.1, pick) and not end_success(0.2, pick) and not end_success(math.nan, pick)


def test_ndcg_hand_computed():
    u = torch.tensor([0.0, 1.0, 2.0])  # relevance after min-max: 0, 0.5, 1 → gains 0, √2−1, 1
    perfect = torch.tensor([1.0, 2.0, 3.0])
    assert ndcg_at_k(perfect, u, 1) == pytest.approx(1.0) and ndcg_at_k(
        perfect, u, 3
    ) == pytest.approx(1.0)
    worst = -perfect
    assert ndcg_at_k(worst, u, 1) == pytest.approx(0.0)
    g1, g2 = math.sqrt(2) - 1, 1.0
    # order: candidate 1 (gain g1), candidate 2 (g2), candidate 0 (0)
    middle = torch.tensor([0.0, 3.0, 2.0])
    dcg = g1 / math.log2(2) + g2 / math.log2(3)
    idcg = g2 / math.log2(2) + g1 / math.log2(3)
    assert ndcg_at_k(middle, u, 3) == pytest.approx(dcg / idcg)
    assert ndcg_at_k(middle, u, 1) == pytest.approx(g1 / g2)
    # Ties in the ranker's scores earn no credit; equal utilities leave nothing to rank.
    assert ndcg_at_k(torch.zeros(3), u, 1) == pytest.approx(0.0)
    assert ndcg_at_k(perfect, torch.ones(3), 1) == 1.0


def test_regret_tracker():
    r = RegretTracker()
    assert r.average == 0.0
    r.add(10.0, 7.0)
    r.add(5.0, 5.0)
    assert r.average == pytest.approx(1.5) and r.history == [3.0, 0.0]
    r2 = RegretTracker()
    r2.load_state_dict(r.state_dict())
    assert r2.average == r.average and r2.history == r.history


def test_every_reported_metric_has_a_definition():
    from coactive_torch.learning.evaluate import METRIC_KEYS

    assert set(METRIC_KEYS) <= set(DEFINITIONS)
    assert "regret" in DEFINITIONS
