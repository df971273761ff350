"""Grounders of one kind share their θ-independent tables, and sharing changes no grounding."""

from __future__ import annotations

import torch
from test_language_fixtures import kitchen, task  # noqa: F401  (fixture)

from coactive_torch.language import LanguageGrounder
from coactive_torch.memo import CACHES, caching

TEXTS = (
    "put the blue mug in the sink",
    "swich on the lamp",  # a misspelling: spelling neighbours
    "take the beaker to the basin",  # unknown words: WordNet relations
    "microwave the milk",  # a noun in a verb's place
)


def _results(grounder: LanguageGrounder, ctx) -> list[tuple]:
    out = []
    for text in TEXTS:
        r = grounder.ground(task(text), ctx, k=5)
        out.append(
            (
                r.understood,
                r.unknown_words,
                r.reason,
                [(c.sequence, round(c.score, 12), c.violations) for c in r.candidates],
            )
        )
    return out


def test_grounders_of_one_kind_share_tables_and_other_kinds_do_not():
    a, b = LanguageGrounder(), LanguageGrounder()
    assert a._shared is b._shared
    assert LanguageGrounder(lexical_prior=None)._shared is not a._shared
    assert LanguageGrounder(denominal=False)._shared is not a._shared
    assert LanguageGrounder(noun_template=False)._shared is not a._shared
    assert "coactive_torch.language.tables._SHARED" in CACHES
    with caching(False):
        assert LanguageGrounder()._shared is not LanguageGrounder()._shared


def test_warm_shared_tables_ground_exactly_as_fresh_ones(kitchen):  # noqa: F811
    warm = LanguageGrounder()
    with torch.no_grad():
        warm.theta[5] += 0.3  # not the start θ: the tables must not depend on it
        warm.theta[-7] -= 1.0
    first = _results(warm, kitchen)
    warm.clear_memo()
    assert warm._shared.senses and warm._shared.analyses  # filled by the first pass
    again = _results(warm, kitchen)
    with caching(False):
        fresh = LanguageGrounder()
        fresh.load_state_dict(warm.state_dict())
        assert not fresh._shared.senses
        alone = _results(fresh, kitchen)
    assert first == again == alone


def _best(grounder: LanguageGrounder, ctx, text: str) -> tuple:
    return grounder.ground(task(text), ctx, k=1).best.sequence


def _scores(grounder: LanguageGrounder, ctx, text: str) -> list[tuple]:
    return [(c.sequence, c.score) for c in grounder.ground(task(text), ctx, k=5).candidates]


def test_the_noun_template_switch_changes_unknown_nouns_only_through_its_weights(
    kitchen,  # noqa: F811
):
    from coactive_torch.language import features as F

    with_t, without = LanguageGrounder(), LanguageGrounder(noun_template=False)
    assert with_t.content_key() != without.content_key()  # their groundings are memoised apart
    # Untrained, the template weights are 0: both ground alike.
    assert _results(with_t, kitchen) == _results(without, kitchen)
    before = {w: _best(without, kitchen, f"pick up the {w}") for w in ("pippin", "gizmo")}
    assert before["pippin"][-1].args == ("apple_1",)  # WordNet: a pippin is an apple
    assert before["gizmo"] == ()  # nothing ties a gizmo to an object: not understood
    # A template weight saying "unknown nouns name cups" (what training on a split where they
    # did teaches) moves both to a cup where the switch is on, and nowhere where it is off.
    with torch.no_grad():
        for g in (with_t, without):
            g.theta[F.h("T|noun|cup")] += 6.0
    for word, seq in before.items():
        moved = _best(with_t, kitchen, f"pick up the {word}")
        assert moved and moved[-1].args[0].startswith("cup_"), (word, moved)
        assert _best(without, kitchen, f"pick up the {word}") == seq
    # ... exactly as a grounder built without the shared tables.
    with caching(False):
        fresh = LanguageGrounder(noun_template=False)
        fresh.load_state_dict(without.state_dict())
        assert _scores(fresh, kitchen, "pick up the pippin") == _scores(
            without, kitchen, "pick up the pippin"
        )
