"""Plural and quantified noun phrases: every object the description fits.

Held-out sentences (in no instruction file) over the synthetic kitchen: two mugs (blue, red),
two white cups, one apple, one lamp.
"""

from __future__ import annotations

import pytest
from test_language_fixtures import (  # noqa: F401  (kitchen: a fixture)
    KITCHEN,
    kitchen,
    kitchen_scene,
    seq,
    task,
)

from coactive_torch.language import SeedGrounder
from coactive_torch.world.context import SceneContext


@pytest.fixture(scope="module")
def grounder():
    return SeedGrounder()


def acted_on(grounder, ctx, text, name="PICK"):
    r = grounder.ground(task(text), ctx)
    assert r.understood, r.reason
    return {a.args[0] for a in r.best.sequence if a.name == name}


@pytest.mark.parametrize(
    "text",
    ["put the cups in the sink", "put each cup in the sink", "put both cups in the sink"],
)
def test_a_plural_or_quantified_phrase_means_every_object_it_fits(
    grounder,
    kitchen,  # noqa: F811
    text,
):
    r = grounder.ground(task(text), kitchen)
    assert {a for a in r.best.sequence if a.name == "PLACE"} == set(
        seq("PLACE(cup_1,in,sink_1) PLACE(cup_2,in,sink_1)")
    )


def test_them_refers_to_every_object_of_a_plural_phrase(grounder, kitchen):  # noqa: F811
    placed = acted_on(grounder, kitchen, "take the mugs and put them on the sofa", "PLACE")
    assert placed == {"mug_1", "mug_2"}


def test_the_description_still_restricts_and_one_fit_is_the_singular(
    grounder,
    kitchen,  # noqa: F811
):
    assert acted_on(grounder, kitchen, "put the blue mugs on the sofa") == {"mug_1"}
    plural = grounder.ground(task("pick up the apples"), kitchen)
    singular = grounder.ground(task("pick up the apple"), kitchen)
    assert plural.best.sequence == singular.best.sequence
    assert plural.best.score == singular.best.score


def test_all_the_lamps_means_those_not_yet_as_asked(grounder, vocab):
    objects = [*KITCHEN["objects"]]
    objects.append(
        {
            "id": "lamp_2",
            "category": "lamp",
            "attributes": {"colour": "black"},
            "pose": [0.4, 4.6, 0],
            "extents": [0.35, 0.35, 1.6],
            "state": {"on": True},
        }
    )
    ctx = SceneContext(kitchen_scene(vocab, objects=objects))
    on = grounder.ground(task("turn on all the lamps"), ctx)
    assert on.understood and on.best.sequence == seq("NAVIGATE(lamp_1) TURN_ON(lamp_1)")
    off = grounder.ground(task("turn off all the lamps"), ctx)
    assert off.best.sequence == seq("NAVIGATE(lamp_2) TURN_OFF(lamp_2)")


def test_a_verb_has_one_sense_for_all_its_coordinated_objects():
    """*nab the blue toy and the remote*: both picked up (or both gone to), never one of each."""
    from coactive_torch.world.paths import SCENES_DIR
    from coactive_torch.world.scene_io import load_scenes

    ctx = SceneContext(load_scenes(SCENES_DIR)["living_room_05"])
    text = "could you nab the blue toy and the remote and set them down on the armchair"
    g = SeedGrounder()
    _, _, cands = g._candidates(task(text, "living_room_05"), ctx)
    assert len(cands) > 1
    for c in cands:
        frames: dict = {}
        for ch in c.choices:
            if ch.clause.group is not None:
                frames.setdefault((ch.clause.group, ch.clause.verb), set()).add(ch.frame)
        assert all(len(f) == 1 for f in frames.values()), (c.sequence, frames)
    assert g.ground(task(text, "living_room_05"), ctx).best.sequence == seq(
        "NAVIGATE(toy_2) PICK(toy_2) NAVIGATE(armchair_1) PLACE(toy_2,on,armchair_1) "
        "NAVIGATE(remote_1) PICK(remote_1) NAVIGATE(armchair_1) PLACE(remote_1,on,armchair_1)"
    )


def test_a_verbless_goal_clause_distributes_over_coordinated_objects():
    """*the banana and the red box onto the table*: the implicit put moves both."""
    from coactive_torch.world.paths import SCENES_DIR
    from coactive_torch.world.scene_io import load_scenes

    ctx = SceneContext(load_scenes(SCENES_DIR)["kitchen_05"])
    r = SeedGrounder().ground(
        task("the banana and the red box onto the dining table", "kitchen_05"), ctx
    )
    placed = [a for a in r.best.sequence if a.name == "PLACE"]
    assert placed == list(seq("PLACE(banana_1,on,dining_table_1) PLACE(box_1,on,dining_table_1)"))
