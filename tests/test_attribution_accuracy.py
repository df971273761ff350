"""Attribution accuracy: the harness's fault labels and the bookkeeping of F's blame."""

from __future__ import annotations

import math

import pytest
import torch

from coactive_torch.feedback.edits import replace_stop
from coactive_torch.feedback.hidden_utility import HiddenUtility
from coactive_torch.learning.checkpoint import load_checkpoint, save_checkpoint
from coactive_torch.learning.factory import make_planner
from coactive_torch.learning.fault import Fault, fault_of, matched_steps
from coactive_torch.learning.loop import LoopState
from coactive_torch.learning.oracle import Oracle
from coactive_torch.metrics.attribution import LABELS, AttributionTally, blamed
from coactive_torch.planning.cost.features import FEATURE_NAMES
from coactive_torch.planning.planner import trajectory_features
from coactive_torch.world.domain import parse_action


@pytest.mark.parametrize(
    "weights, expected",
    [
        ({"lang": 1.0, "plan": 0.0}, "lang"),
        ({"lang": 0.0, "plan": 0.7}, "plan"),
        ({"lang": 0.9, "plan": 0.1}, "lang"),  # a tenth is not blame
        ({"lang": 0.6, "plan": 0.4}, "both"),
        ({"lang": 1 / 3, "plan": 2 / 3}, "both"),  # a third is
        ({"lang": 0.0, "plan": 0.0}, "neither"),
        ({}, "neither"),
        ({"plan": 0.5}, "plan"),
    ],
)
def test_blame_is_read_from_the_final_weights(weights, expected):
    assert blamed(weights) == expected


def test_the_tally_counts_rightly_blamed_corrections_and_round_trips():
    tally = AttributionTally()
    assert math.isnan(tally.accuracy) and tally.total == 0
    assert tally.add("lang", "lang") is True
    assert tally.add("plan", "both") is False
    assert tally.add("both", "both") is True
    assert tally.add("neither", "plan") is False
    assert tally.total == 4 and tally.accuracy == 0.5
    again = AttributionTally()
    again.load_state_dict(tally.state_dict())
    assert again.counts == tally.counts and set(again.counts) == set(LABELS)
    with pytest.raises(ValueError, match="labels must be in"):
        tally.add("language", "lang")


# (fault, blame, on an ambiguous item): F is right on every plain correction and on one of three
# ambiguous ones, so the overall accuracy (4 of 6) and the ambiguous one (1 of 3) differ.
CORRECTIONS = [
    ("lang", "lang", False),
    ("plan", "plan", False),
    ("both", "both", False),
    ("lang", "plan", True),  # the twin's spot read as a planning preference
    ("plan", "lang", True),  # another stand side read as the twin
    ("lang", "lang", True),
]


def test_the_ambiguous_tally_counts_only_corrections_on_ambiguous_items():
    state = LoopState()
    rights = [state.tally_attribution(f, b, amb) for f, b, amb in CORRECTIONS]
    assert rights == [f == b for f, b, _ in CORRECTIONS]
    assert state.attribution.total == 6 and state.attribution_ambiguous.total == 3
    assert state.attribution.accuracy == pytest.approx(4 / 6)
    assert state.attribution_ambiguous.accuracy == pytest.approx(1 / 3)
    hard = state.attribution_ambiguous.counts
    assert hard["lang"] == {"lang": 1, "plan": 1, "both": 0, "neither": 0}
    assert hard["plan"]["lang"] == 1 and hard["both"]["both"] == 0  # the plain "both" is not here
    # Without an ambiguous correction the ambiguous accuracy is undefined (null in results).
    plain = LoopState()
    for f, b, amb in CORRECTIONS:
        if not amb:
            plain.tally_attribution(f, b, amb)
    assert plain.attribution.accuracy == 1.0 and math.isnan(plain.attribution_ambiguous.accuracy)


def test_the_loop_state_with_both_tallies_survives_a_checkpoint(tmp_path):
    state = LoopState(step=6, corrections=6)
    for f, b, amb in CORRECTIONS:
        state.tally_attribution(f, b, amb)
    path = save_checkpoint(tmp_path, 6, {"loop": state.state_dict()}, {})
    again = LoopState()
    again.load_state_dict(load_checkpoint(path).state["loop"])
    assert again.state_dict() == state.state_dict()
    assert again.attribution_ambiguous.counts == state.attribution_ambiguous.counts
    assert again.attribution_ambiguous.counts != again.attribution.counts
    # A loop state saved before the ambiguous tally existed restores with an empty one.
    old = state.state_dict()
    del old["attribution_ambiguous"]
    again.load_state_dict(old)
    assert again.attribution.counts == state.attribution.counts
    assert again.attribution_ambiguous.total == 0


def test_right_actions_are_paired_in_order():
    a, b, c, d = (
        parse_action(s) for s in ("NAVIGATE(x)", "PICK(x)", "NAVIGATE(y)", "PLACE(x,on,y)")
    )
    assert matched_steps((a, b, c, d), (a, b, c, d)) == [(0, 0), (1, 1), (2, 2), (3, 3)]
    assert matched_steps((a, c, d), (a, b, c, d)) == [(0, 0), (1, 2), (2, 3)]
    assert matched_steps((), (a,)) == [] and matched_steps((a,), ()) == []


@pytest.fixture(scope="module")
def optimum(dataset, robot):
    """A training instruction, its scene, the user's hidden utility and y*."""
    ins = next(i for i in dataset.train if len(i.gold) >= 4)
    ctx = dataset.context(ins.task.scene_id)
    theta_star = torch.ones(len(FEATURE_NAMES), dtype=torch.float64)
    utility = HiddenUtility(ins, ctx, theta_star, trajectory_features, robot)
    optimal = Oracle(make_planner(seed=0), theta_star, robot).optimal(ins, ctx)
    return ins, utility, optimal


def test_y_star_itself_is_nobodys_fault(optimum):
    ins, utility, optimal = optimum
    fault = fault_of(
        shown_sequence=ins.gold_sequence, shown=optimal, optimal=optimal, utility=utility
    )
    assert fault == Fault(lang=False, plan=False) and fault.label == "neither"


def test_a_wrong_action_is_a_grounding_fault(optimum):
    ins, utility, optimal = optimum
    wrong = list(ins.gold_sequence)
    wrong[-1] = parse_action("NAVIGATE(nowhere_1)")
    fault = fault_of(shown_sequence=wrong, shown=optimal, optimal=optimal, utility=utility)
    assert fault.label == "lang"  # the other actions were planned as y* plans them


def test_a_stop_far_from_its_goal_is_a_planning_fault(optimum):
    ins, utility, optimal = optimum
    last = len(optimal.keyframes) - 1
    end = optimal.keyframes[last]
    moved = optimal.q[end : end + 1].clone()
    moved[0, 0:2] += torch.tensor([0.8, 0.0], dtype=moved.dtype)
    shown = replace_stop(optimal, last, moved)
    fault = fault_of(
        shown_sequence=ins.gold_sequence, shown=shown, optimal=optimal, utility=utility
    )
    assert fault.label == "plan"
    # ... and with a wrong action elsewhere, both modules erred.
    wrong = list(ins.gold_sequence)
    wrong[0] = parse_action("NAVIGATE(nowhere_1)")
    assert fault_of(shown_sequence=wrong, shown=shown, optimal=optimal, utility=utility).label == (
        "both"
    )
