"""Grounding noun phrases, pronouns, the domain, bad input and the result API."""

from __future__ import annotations

import math

import pytest
from test_language_fixtures import kitchen, kitchen_scene, seq, task  # noqa: F401  (fixture)

from coactive_torch.language import LanguageGrounder
from coactive_torch.world.context import SceneContext


@pytest.fixture(scope="module")
def grounder():
    return LanguageGrounder()


def best(grounder, ctx, text):
    return grounder.ground(task(text), ctx).best.sequence


def test_attribute_picks_the_blue_one_of_two_mugs(grounder, kitchen):  # noqa: F811
    assert best(grounder, kitchen, "pick up the blue mug") == seq("NAVIGATE(mug_1) PICK(mug_1)")
    assert best(grounder, kitchen, "pick up the red mug") == seq("NAVIGATE(mug_2) PICK(mug_2)")


def test_spatial_relation_picks_by_geometry(grounder, kitchen):  # noqa: F811
    # both cups are white; only geometry tells them apart
    assert best(grounder, kitchen, "pick up the cup next to the sink")[-1] == seq("PICK(cup_1)")[0]
    assert best(grounder, kitchen, "pick up the cup on the table")[-1] == seq("PICK(cup_2)")[0]
    ex = grounder.explain(task("pick up the cup next to the sink"), kitchen)
    (g,) = ex["groundings"]
    assert g["object"] == "cup_1" and g["p"] > 0.9
    assert g["senses"]["modifiers"][0]["landmark"] == "sink_1"


def test_closed_fridge_gets_open_before_place_and_pick(grounder, kitchen):  # noqa: F811
    got = best(grounder, kitchen, "put the milk in the fridge")
    assert got == seq(
        "NAVIGATE(milk_1) PICK(milk_1) NAVIGATE(fridge_1) OPEN(fridge_1) PLACE(milk_1,in,fridge_1)"
    )
    assert kitchen.domain.is_executable(got)
    got = best(grounder, kitchen, "take the apple")
    assert got.index(seq("OPEN(fridge_1)")[0]) < got.index(seq("PICK(apple_1)")[0])


def test_open_fridge_needs_no_open(grounder, vocab):
    raw = kitchen_scene(vocab)
    from dataclasses import replace

    objs = tuple(replace(o, state={"open": True}) if o.id == "fridge_1" else o for o in raw.objects)
    ctx = SceneContext(replace(raw, objects=objs))
    got = best(grounder, ctx, "put the milk in the fridge")
    assert seq("OPEN(fridge_1)")[0] not in got and got[-1] == seq("PLACE(milk_1,in,fridge_1)")[0]


def test_pronouns_and_ellipsis_resolve_to_the_previous_object(grounder, kitchen):  # noqa: F811
    want = seq("NAVIGATE(mug_2) PICK(mug_2) NAVIGATE(sink_1) PLACE(mug_2,in,sink_1)")
    assert best(grounder, kitchen, "pick up the red mug and put it in the sink") == want
    assert best(grounder, kitchen, "pick up the red mug and put in the sink") == want
    assert best(grounder, kitchen, "go to the fridge then open it") == seq(
        "NAVIGATE(fridge_1) OPEN(fridge_1)"
    )


def test_domain_ranks_executable_readings_first(grounder, kitchen):  # noqa: F811
    result = grounder.ground(task("turn on the lamp"), kitchen, k=5)
    assert (
        result.best.sequence == seq("NAVIGATE(lamp_1) TURN_ON(lamp_1)")
        and not result.best.violations
    )
    # the lamp is already on in this variant: the only reading left breaks a precondition
    from dataclasses import replace

    objs = tuple(
        replace(o, state={"on": True}) if o.id == "lamp_1" else o for o in kitchen.scene.objects
    )
    ctx = SceneContext(replace(kitchen.scene, objects=objs))
    res = grounder.ground(task("turn on the lamp"), ctx, k=5)
    assert res.reason is not None


def test_result_api(grounder, kitchen):  # noqa: F811
    r = grounder.ground(task("put the blue mug in the sink"), kitchen, k=4)
    assert 1 <= len(r.candidates) <= 4 and r.best is r.candidates[0]
    scores = [g.score for g in r.candidates]
    assert scores == sorted(scores, reverse=True)
    assert r.margin == pytest.approx(scores[0] - scores[1])
    assert r.reason is None and abs(sum(g.probability for g in r.candidates) - 1) < 1e-9
    assert len({g.sequence for g in r.candidates}) == len(r.candidates)  # distinct sequences
    one = grounder.ground(task("put the blue mug in the sink"), kitchen, k=1)
    assert len(one.candidates) == 1 and math.isinf(one.margin)


@pytest.mark.parametrize(
    "text, needle",
    [
        ("", "empty"),
        ("  ?! ", "empty"),
        ("blorp zibble frobnicate", "no known words"),
        ("bring me the piano", "piano"),
    ],
)
def test_bad_input_gives_a_ranked_result_with_a_reason(grounder, kitchen, text, needle):  # noqa: F811
    r = grounder.ground(task(text), kitchen)
    assert r.candidates and r.reason is not None and needle in r.reason
    assert all(isinstance(g.score, float) for g in r.candidates)
    ex = grounder.explain(task(text), kitchen)
    assert ex["reason"] == r.reason
    u = grounder.utility(task(text), kitchen, seq("NAVIGATE(sofa_1)"))
    assert u.ndim == 0 and math.isfinite(float(u.detach()))


def test_piano_scores_low(grounder, kitchen):  # noqa: F811
    good = grounder.ground(task("bring me the mug"), kitchen).best.score
    bad = grounder.ground(task("bring me the piano"), kitchen).best.score
    assert bad < good - 2.0


@pytest.mark.parametrize(
    ("text", "expected"),
    [
        ("take yourself to the fridge", "NAVIGATE(fridge_1)"),
        (
            "make your way to the sink and turn on the microwave",
            "NAVIGATE(sink_1) NAVIGATE(microwave_1) TURN_ON(microwave_1)",
        ),
    ],
)
def test_placing_the_robot_itself_is_going_to_the_goal(text, expected):
    """``yourself`` / ``your way`` name the robot, not a guessed object to pick up and carry."""
    from coactive_torch.language import SeedGrounder
    from coactive_torch.world.paths import SCENES_DIR
    from coactive_torch.world.scene_io import load_scenes

    ctx = SceneContext(load_scenes(SCENES_DIR)["kitchen_05"])
    r = SeedGrounder().ground(task(text, "kitchen_05"), ctx)
    assert r.understood and r.best.sequence == seq(expected)
