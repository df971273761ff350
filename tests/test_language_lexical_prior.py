"""Prior lexical knowledge: the WordNet reader, its relations, spelling, what grounding gains."""

from __future__ import annotations

import random
import re

import numpy as np
import pytest
from test_language_fixtures import kitchen, seq, task  # noqa: F401  (fixture)

from coactive_torch.errors import DataError
from coactive_torch.language import LanguageGrounder
from coactive_torch.language import features as lex_features
from coactive_torch.language.lexical_prior import RELATIONS, LexicalPrior
from coactive_torch.language.wordnet import DEFAULT_DIR, WordNet

SYN, HYPO, HYPER, GLOSS = range(4)
assert RELATIONS == ("wn_synonym", "wn_hyponym", "wn_hypernym", "wn_gloss")


@pytest.fixture(scope="module")
def wordnet():
    return WordNet()


@pytest.fixture(scope="module")
def grounder():
    return LanguageGrounder()


def test_every_index_entry_points_at_a_synset_holding_the_lemma(wordnet):
    # Independent of the reader's binary search: walk index.noun / index.verb line by line and
    # check that looking each lemma up finds the same offsets, and that each offset's data line
    # starts with that offset and lists the lemma.
    rng = random.Random(0)
    for pos, name in (("n", "noun"), ("v", "verb")):
        lines = [
            ln
            for ln in (DEFAULT_DIR / f"index.{name}").read_text().splitlines()
            if not ln.startswith("  ")
        ]
        for line in rng.sample(lines, 300):
            f = line.split()
            lemma, n, p = f[0], int(f[2]), int(f[3])
            want = tuple(int(x) for x in f[6 + p : 6 + p + n])
            assert wordnet.offsets(lemma, pos) == want
            for off in want:
                s = wordnet.synset(pos, off)
                assert s.offset == off and lemma in s.lemmas
    assert wordnet.offsets("blicket") == ()
    assert wordnet.is_word("couch") and wordnet.is_word("quickly") and not wordnet.is_word("swich")


def test_synsets_read_their_words_hypernyms_and_gloss(wordnet):
    (sofa,) = wordnet.synsets("sofa")
    assert {"sofa", "couch", "lounge"} <= set(sofa.lemmas)
    assert "seat" in {w for p, o in sofa.hypernyms for w in wordnet.synset(p, o).lemmas}
    assert re.search(r"upholstered seat", sofa.gloss)


def test_relations_name_synonyms_kinds_and_definitions(wordnet):
    prior = LexicalPrior(wordnet)
    names = ["sofa", "tv", "bookshelf", "cabinet", "fridge", "trash can", "bed"]
    rel = {
        w: dict(zip(names, prior.relations(w, names), strict=True))
        for w in ("couch", "telly", "settee", "shelf", "cupboard", "refrigerator", "blicket")
    }
    assert rel["couch"]["sofa"][SYN] == 1 and rel["telly"]["tv"][SYN] == 1
    assert rel["settee"]["sofa"][HYPO] == 1  # a settee is a kind of sofa
    assert rel["shelf"]["bookshelf"][HYPER] == 1  # a bookshelf is a kind of shelf
    assert rel["refrigerator"]["fridge"][HYPER] == 1
    assert rel["cupboard"]["cabinet"][GLOSS] == 1  # "... resembling a cupboard ..."
    assert not any(v.any() for v in rel["blicket"].values())
    assert rel["telly"]["sofa"].sum() == 0 and rel["couch"]["tv"].sum() == 0


def test_relations_and_spellings_are_pure_functions_of_their_arguments(wordnet):
    # A fresh prior (nothing remembered) answers what a used one answers, in any order.
    used, fresh = LexicalPrior(wordnet), LexicalPrior(wordnet)
    words, names = ["couch", "shelf", "settee", "grab"], ["sofa", "bookshelf", "bed"]
    first = [used.relations(w, names) for w in words]
    again = [used.relations(w, names) for w in reversed(words)][::-1]
    anew = [fresh.relations(w, names) for w in words]
    for a, b, c in zip(first, again, anew, strict=True):
        assert np.array_equal(a, b) and np.array_equal(a, c)
    vocab = ("pick", "open", "table", "turn", "lamp")
    assert fresh.spellings("pikc", vocab) == used.spellings("pikc", tuple(reversed(vocab)))


def test_spelling_reads_only_non_words_close_to_the_lexicon(wordnet):
    prior = LexicalPrior(wordnet)
    vocab = ("close", "lamp", "open", "pick", "table", "turn")
    assert prior.spellings("pikc", vocab) == (("pick", 1),)  # a transposition is one edit
    assert prior.spellings("tabel", vocab) == (("table", 1),)
    assert prior.spellings("lamb", vocab) == ()  # an English word is not a typo
    assert prior.spellings("opn", vocab) == (("open", 1),)
    assert prior.spellings("op", vocab) == ()  # too short to respell
    assert prior.spellings("blicket", vocab) == ()


def test_missing_wordnet_is_a_clear_error(tmp_path):
    with pytest.raises(DataError, match=r"index\.noun.*apt-get install wordnet-base"):
        LanguageGrounder(wordnet_dir=str(tmp_path))
    with pytest.raises(ValueError, match="lexical_prior"):
        LanguageGrounder(lexical_prior="conceptnet")


def test_the_prior_is_part_of_the_grounders_content(grounder):
    # Groundings are remembered per content digest: with and without the prior must not share.
    assert LanguageGrounder(lexical_prior=None).content_key() != grounder.content_key()


# Held-out sentences, one per class the prior covers (none of them is in the data or was tuned on).
@pytest.mark.parametrize(
    ("text", "want"),
    [
        ("would you walk over to the couch", "NAVIGATE(sofa_1)"),  # synonym
        ("go to the settee", "NAVIGATE(sofa_1)"),  # a kind of the category
        ("grab the milk", "NAVIGATE(milk_1) PICK(milk_1)"),  # a verb's synonym
        (  # the category's definition names the word
            "place the mug in the basin",
            "NAVIGATE(mug_2) PICK(mug_2) NAVIGATE(sink_1) PLACE(mug_2,in,sink_1)",
        ),
        ("turn the lamp onn", "NAVIGATE(lamp_1) TURN_ON(lamp_1)"),  # a typo of a lexicon word
    ],
)
def test_words_never_trained_on_are_understood(grounder, kitchen, text, want):  # noqa: F811
    assert grounder.ground(task(text), kitchen).best.sequence == seq(want)
    assert LanguageGrounder(lexical_prior=None).ground(task(text), kitchen).best.sequence != seq(
        want
    )


def test_prior_weights_are_learned_like_the_rest(grounder, kitchen):  # noqa: F811
    # The relation weights are global entries of θ_lang: a utility difference has a gradient
    # through them, so corrections can teach how far WordNet is to be trusted.
    import torch

    t = task("would you walk over to the couch")
    u = grounder.utilities(t, kitchen, [seq("NAVIGATE(sofa_1)"), seq("NAVIGATE(lamp_1)")])
    (grad,) = torch.autograd.grad(u[0] - u[1], grounder.theta)
    assert grad[lex_features.g("wn_synonym")] > 0


# Abstention: a request about something the scene does not have, or cannot have done, is not
# understood; the robot does nothing and names the word or the precondition.
@pytest.mark.parametrize(
    ("text", "reason"),
    [
        ("feed the cat", "not understood: 'cat'"),  # a thing nothing relates to the scene
        ("water the plant", "no 'plant' in scene"),  # a category the scene lacks
        ("pick up the green mug", "no 'green mug' in scene"),  # the mugs are blue and red
        ("turn off the lamp", "cannot be done here: lamp_1 is already off"),
        ("close the fridge", "cannot be done here: fridge_1 is already closed"),
    ],
)
def test_not_understood_requests_get_the_empty_plan_and_a_reason(
    grounder,
    kitchen,  # noqa: F811
    text,
    reason,
):
    r = grounder.ground(task(text), kitchen)
    assert not r.understood and r.best.sequence == () and reason in r.reason
    assert r.best.violations == ()


def test_an_attribute_the_object_has_is_understood(grounder, kitchen):  # noqa: F811
    r = grounder.ground(task("pick up the red mug"), kitchen)
    assert r.understood and r.best.sequence[-1] == seq("PICK(mug_2)")[0]


def test_filler_words_read_as_nouns_are_no_reason_to_abstain(grounder, kitchen):  # noqa: F811
    # "while" is a WordNet noun, but not a thing: the request is still understood.
    r = grounder.ground(task("go to the sofa for a while"), kitchen)
    assert r.understood and r.best.sequence == seq("NAVIGATE(sofa_1)")


def test_the_best_candidate_never_breaks_a_precondition(grounder, kitchen):  # noqa: F811
    texts = [
        "turn off the lamp",
        "close the fridge",
        "pick up the sink",
        "open the mug",
        "pour the apple into the lamp",
        "put the fridge in the cup",
        "turn on the milk and then open the sofa",
    ]
    for text in texts:
        r = grounder.ground(task(text), kitchen)
        assert r.best.violations == (), text
        assert r.understood == bool(r.best.sequence), text


def test_supervised_training_teaches_what_was_not_understood(kitchen):  # noqa: F811
    from coactive_torch.data.instructions import GoldStep, LabeledInstruction
    from coactive_torch.language.supervised import train_supervised

    grounder = LanguageGrounder()
    t = task("go to the hammock")  # a thing WordNet knows, related to nothing in the scene
    assert not grounder.ground(t, kitchen).understood
    gold = (GoldStep(seq("NAVIGATE(sofa_1)")[0], (0.0, 0.0)),)
    ins = LabeledInstruction(task=t, gold=gold, split="train", source="<test>")

    class One:
        def context(self, scene_id):
            return kitchen

    train_supervised(grounder, [ins], One(), epochs=3, average=False)
    r = grounder.ground(t, kitchen)
    assert r.understood and r.best.sequence == seq("NAVIGATE(sofa_1)")


def test_abstention_and_denominal_entries_can_be_switched_off(kitchen):  # noqa: F811
    guessing = LanguageGrounder(abstain=False)
    r = guessing.ground(task("feed the cat"), kitchen)
    assert r.best.sequence != () and not r.understood  # acted on, and reported as a guess
    assert r.unknown_words == ("cat",)
    plain = LanguageGrounder(denominal=False)
    assert not any(lx.word.cls == "denominal" for lx in plain._lex("sink the blue mug").lexical)
    keys = {g.content_key() for g in (LanguageGrounder(), guessing, plain)}
    assert len(keys) == 3  # groundings are never shared between them
