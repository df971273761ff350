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
