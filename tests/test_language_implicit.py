"""Left-out goals ("put it inside") and requests about things the scene lacks.

The sentences here are not in any instruction file: each checks a rule of the grammar or of
abstention on words it was not tuned on.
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

from coactive_torch.language import LanguageGrounder, SeedGrounder
from coactive_torch.language.lexical_prior import LexicalPrior
from coactive_torch.language.wordnet import WordNet
from coactive_torch.world.categories import load_vocabulary
from coactive_torch.world.context import SceneContext


@pytest.fixture(scope="module")
def grounder():
    return SeedGrounder()


@pytest.fixture(scope="module")
def bin_only(vocab):
    """The kitchen without fridge and sink: its one container is a trash can."""
    objects = [o for o in KITCHEN["objects"] if o["id"] not in ("fridge_1", "sink_1", "apple_1")]
    objects.append(
        {
            "id": "trash_can_1",
            "category": "trash_can",
            "pose": [4.5, 4.5, 0],
            "extents": [0.4, 0.4, 0.6],
        }
    )
    return SceneContext(kitchen_scene(vocab, objects=objects))


def best(grounder, ctx, text):
    return grounder.ground(task(text), ctx)


def test_a_left_out_container_is_the_one_just_mentioned(grounder, kitchen):  # noqa: F811
    r = best(grounder, kitchen, "open the fridge and put the blue mug inside")
    assert r.understood
    assert r.best.sequence[-1] == seq("PLACE(mug_1,in,fridge_1)")[0]


def test_else_the_container_nearest_the_object(grounder, kitchen):  # noqa: F811
    # The red mug stands on the table, nearer the sink (2.8 m) than the fridge (3.4 m).
    r = best(grounder, kitchen, "put the red mug inside")
    assert r.best.sequence == seq(
        "NAVIGATE(mug_2) PICK(mug_2) NAVIGATE(sink_1) PLACE(mug_2,in,sink_1)"
    )


def test_inside_never_means_the_trash_and_is_refused_without_a_container(grounder, bin_only):
    r = best(grounder, bin_only, "put the red mug inside")
    assert not r.understood and r.best.sequence == ()
    assert all("trash_can_1" not in a.objects for c in r.candidates for a in c.sequence)


def test_the_left_out_container_has_learnable_features(kitchen):  # noqa: F811
    from coactive_torch.language import features as lex_features

    g = LanguageGrounder()
    t = task("put the red mug inside")
    to_fridge = seq(
        "NAVIGATE(mug_2) PICK(mug_2) NAVIGATE(fridge_1) OPEN(fridge_1) PLACE(mug_2,in,fridge_1)"
    )
    assert g.derivable(t, kitchen, to_fridge)  # the farther container is a reading too
    u = g.utility(t, kitchen, to_fridge) - g.utility(t, kitchen, g.ground(t, kitchen).best.sequence)
    u.backward()
    grad = g.theta.grad
    assert float(grad[lex_features.g("implicit_nearest")]) == pytest.approx(-1.0 * 0.25)


def test_disposal_is_read_from_the_category_file():
    vocab = load_vocabulary()
    assert vocab.category("trash_can").disposal
    assert not any(c.disposal for k, c in vocab.categories.items() if k != "trash_can")


@pytest.mark.parametrize(
    "text, phrase",
    [
        ("switch on the floor heater", "floor heater"),  # a compound WordNet lacks: its head
        ("put the red mug by the bread bin", "bread bin"),  # the head skipped after a noun
        ("put the cups on the dish rack", "dish rack"),
        ("put the spoons away in the fridge", "spoons"),  # "away" is no noun
    ],
)
def test_a_request_about_a_thing_the_scene_lacks_is_not_understood(
    grounder,
    kitchen,  # noqa: F811
    text,
    phrase,
):
    r = best(grounder, kitchen, text)
    assert not r.understood and r.best.sequence == ()
    assert phrase in r.unknown_words


def test_compound_heads_and_nouns_in_wordnet():
    prior = LexicalPrior(WordNet())
    assert prior.names_a_thing("floor_heater")  # not in WordNet: a heater
    assert not prior.names_a_thing("heater_way")  # its head is no thing
    assert not prior.may_be_noun("away") and not prior.may_be_noun("quickly")
    assert prior.may_be_noun("spoon") and prior.may_be_noun("pls")  # "pls": no English word
