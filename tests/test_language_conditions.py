"""Requests that depend on an object's state: ``if NP is STATE, …``, ``… if it's STATE``,
``make sure NP is STATE`` — found in the tokens, grounded against the scene's state."""

from __future__ import annotations

import pytest

from coactive_torch.data.instructions import Task, load_instruction_file
from coactive_torch.language import SeedGrounder
from coactive_torch.language.conditions import find_construction
from coactive_torch.world.context import SceneContext
from coactive_torch.world.paths import INSTRUCTIONS_DIR, SCENES_DIR
from coactive_torch.world.scene_io import load_scenes

# living_room_03: tv_1 is off, lamp_1 is on.
SCENE = "living_room_03"


@pytest.fixture(scope="module")
def grounder() -> SeedGrounder:
    return SeedGrounder()


@pytest.fixture(scope="module")
def scenes():
    return load_scenes(SCENES_DIR)


@pytest.fixture(scope="module")
def ctx(scenes) -> SceneContext:
    scene = scenes[SCENE]
    states = {o.id: dict(o.state) for o in scene.objects}
    assert states["tv_1"].get("on") is False and states["lamp_1"].get("on") is True
    return SceneContext(scene)


def _ground(grounder, ctx, text):
    r = grounder.ground(Task("t", SCENE, text), ctx)
    return [str(a) for a in r.best.sequence], r


def _construction(grounder, text):
    p = grounder._lex(text)
    return find_construction(p.tokens, p.sentence_ends)


def test_constructions_are_found_where_a_state_is_named(grounder):
    c = _construction(grounder, "if the lamp next to the sofa is off, turn it on")
    assert c is not None and c.before and (c.state, c.value) == ("on", False)
    assert c.subject == (1, 7) and c.request == (10, 13)
    c = _construction(grounder, "close the fridge if it's open")
    assert c is not None and not c.before and (c.state, c.value) == ("open", True)
    assert c.request == (0, 3)
    c = _construction(grounder, "if the tv is not on, switch it on")
    assert c is not None and (c.state, c.value) == ("on", False)  # negated
    c = _construction(grounder, "make sure the fridge is closed")
    assert c is not None and c.achieve and (c.state, c.value) == ("open", False)
    for plain in (
        "put the mug on the table",
        "if the mug is on the table put it away",  # a relation, not a state
        "if the lamp is on leave it, otherwise switch it on",  # no else branch
        "turn the lamp off. if the tv is on, turn it off",  # several sentences
        "switch the lamp on",
    ):
        assert _construction(grounder, plain) is None, plain


def test_a_condition_that_holds_lets_the_request_act(grounder, ctx):
    seq, r = _ground(grounder, ctx, "if the tv is off, turn it on")
    assert seq == ["NAVIGATE(tv_1)", "TURN_ON(tv_1)"]  # "it" is the condition's tv
    assert r.understood and r.reason is None
    seq, _ = _ground(grounder, ctx, "turn the lamp off if it's on")
    assert seq == ["NAVIGATE(lamp_1)", "TURN_OFF(lamp_1)"]


def test_the_explanation_shows_the_condition_and_knows_its_words(grounder, ctx):
    e = grounder.explain(Task("t", SCENE, "if the tv is off, turn it on"), ctx)
    assert e["rules"][0] == "condition" and "if" not in e["unknown_words"]
    (cond,) = [c for c in e["clauses"] if "condition" in c]
    assert cond["object"] == "tv_1" and cond["holds"] is True


def test_a_condition_that_fails_is_an_understood_empty_plan_with_the_reason(grounder, ctx):
    for text in ("if the tv is on, turn it off", "turn the tv on if it's on"):
        seq, r = _ground(grounder, ctx, text)
        assert seq == [], text
        assert r.understood, text
        assert r.reason is not None and "tv_1 is off" in r.reason, (text, r.reason)


def test_make_sure_acts_only_when_the_state_does_not_hold(grounder, ctx):
    seq, r = _ground(grounder, ctx, "make sure the lamp is off")
    assert seq == ["NAVIGATE(lamp_1)", "TURN_OFF(lamp_1)"] and r.understood
    seq, r = _ground(grounder, ctx, "make sure the lamp is on")
    assert seq == [] and r.understood and "lamp_1 is already on" in r.reason


def test_a_conditional_reading_is_reachable_by_forced_decoding(ctx):
    from coactive_torch.language import LanguageGrounder

    g = LanguageGrounder()
    task = Task("t", SCENE, "if the tv is off, turn it on")
    best = g.ground(task, ctx).best
    assert [str(a) for a in best.sequence] == ["NAVIGATE(tv_1)", "TURN_ON(tv_1)"]
    # The learner's utility of that sequence is the score of the reading it acted on.
    assert g.derivable(task, ctx, best.sequence)
    assert float(g.utility(task, ctx, best.sequence).detach()) == pytest.approx(
        best.score, abs=1e-6
    )


def test_the_training_and_test_splits_hold_no_conditional_request(grounder):
    # So the study's Table 1 does not depend on this construction.
    for split in ("train", "test"):
        for ins in load_instruction_file(INSTRUCTIONS_DIR / f"{split}.yaml"):
            assert _construction(grounder, ins.task.text) is None, ins.task.id
