"""Π for θ_lang: the global weights keep their prior's sign and stay within a radius of it."""

from __future__ import annotations

import numpy as np
import pytest
import torch
from test_language_fixtures import kitchen, task  # noqa: F401  (fixture)

from coactive_torch.language import LanguageGrounder
from coactive_torch.language import features as lex_features
from coactive_torch.learning.update import apply_delta, coactive_delta

NAMES = lex_features.GLOBAL_NAMES
PRIOR = {n: v for n, (v, _doc) in lex_features.GLOBAL_FEATURES.items()}


def _push_globals(grounder: LanguageGrounder, amount: float) -> None:
    """One huge step that moves every global weight ``amount`` weight units (before Π)."""
    delta = torch.zeros_like(grounder.theta)
    delta[: lex_features.G] = amount / lex_features.GLOBAL_SCALE
    apply_delta(grounder, {"theta": delta}, 1.0)


@pytest.mark.parametrize("amount", [+50.0, -50.0])
def test_a_huge_step_keeps_every_global_on_its_prior_side_and_within_the_radius(amount):
    grounder = LanguageGrounder(global_radius=4.0)
    _push_globals(grounder, amount)
    w = grounder.named_globals()
    for name in NAMES:
        if name == "pad":
            assert w[name] == 0.0
            continue
        w0 = PRIOR[name]
        assert abs(w[name] - w0) <= 4.0 + 1e-12, name
        if w0 > 0:
            assert w[name] >= 0.0, name
        if w0 < 0:
            assert w[name] <= 0.0, name
    # The failure this box prevents: skipping earning score, relations counting backwards.
    if amount > 0:
        assert w["skip"] == 0.0 and w["rule_skip"] == 0.0 and w["skip_content"] == 0.0
        assert w["seed_entry"] == pytest.approx(PRIOR["seed_entry"] + 4.0)
    else:
        assert w["rel_weight"] == 0.0 and w["attr_match"] == 0.0
        assert w["skip"] == pytest.approx(PRIOR["skip"] - 4.0)


def test_word_weights_are_not_bounded():
    grounder = LanguageGrounder()
    delta = torch.zeros_like(grounder.theta)
    slot = lex_features.h("K|please")
    delta[slot] = 123.0
    apply_delta(grounder, {"theta": delta}, 1.0)
    assert float(grounder.theta.detach()[slot]) == 123.0


def test_projection_inside_the_box_writes_nothing():
    grounder = LanguageGrounder()
    _push_globals(grounder, 0.5)
    before = grounder.theta.detach().clone()
    version = grounder.theta._version
    grounder.project_parameters_()
    # No write: memos stamped with θ's version stay valid.
    assert grounder.theta._version == version
    assert torch.equal(grounder.theta.detach(), before)


def test_signs_only_and_no_bounds_options():
    signs_only = LanguageGrounder(global_radius=None)
    _push_globals(signs_only, 50.0)
    w = signs_only.named_globals()
    assert w["skip"] == 0.0 and w["seed_entry"] == pytest.approx(PRIOR["seed_entry"] + 50.0)
    free = LanguageGrounder(global_radius=None, keep_signs=False)
    _push_globals(free, 50.0)
    w = free.named_globals()
    assert w["skip"] == pytest.approx(PRIOR["skip"] + 50.0)
    with pytest.raises(ValueError, match="radius"):
        lex_features.global_bounds(-1.0)
    for bad in (-1.0, float("nan")):
        with pytest.raises(ValueError, match="global_radius must be >= 0 or null"):
            LanguageGrounder(global_radius=bad)


def test_bounds_are_a_box_around_the_priors():
    lo, hi = lex_features.global_bounds(2.0)
    w0 = lex_features.initial_theta()[: lex_features.G]
    assert np.all(lo <= w0) and np.all(w0 <= hi)
    assert np.all(hi - lo <= 4.0 + 1e-12)
    assert hi[lex_features.g("rule_skip")] == 0.0


def test_coactive_updates_toward_a_skipping_target_stay_bounded(kitchen):  # noqa: F811
    """Repeated updates toward a target that skips the instruction's content words."""
    grounder = LanguageGrounder()
    t = task("pick up the cup next to the sink and put it in the fridge")
    shown = tuple(grounder.ground(t, kitchen).best.sequence)
    assert len(shown) > 2
    partial = shown[:1]  # derivable only by skipping most of the sentence
    for _ in range(40):
        delta = coactive_delta(
            grounder,
            lambda: grounder.utility(t, kitchen, partial),
            lambda: grounder.utility(t, kitchen, shown),
        )
        apply_delta(grounder, delta, 1.0)
    w = grounder.named_globals()
    assert w["skip"] <= 0.0 and w["rule_skip"] <= 0.0 and w["skip_content"] <= 0.0
    assert w["rel_weight"] >= 0.0
    assert all(abs(w[n] - PRIOR[n]) <= lex_features.GLOBAL_RADIUS + 1e-12 for n in NAMES)
