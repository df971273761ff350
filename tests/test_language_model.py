"""θ_lang: utility and its gradient, batching, persistence, induction, supervised training."""

from __future__ import annotations

import io

import numpy as np
import pytest
import torch
from test_language_fixtures import kitchen, seq, task  # noqa: F401  (fixture)

from coactive_torch.data.instructions import GoldStep, LabeledInstruction
from coactive_torch.errors import CheckpointError
from coactive_torch.language import LanguageGrounder, forced
from coactive_torch.language import features as lex_features
from coactive_torch.language.chart import ParseConfig
from coactive_torch.language.grounding import NUMPY_OPS
from coactive_torch.language.supervised import evaluate_ied, train_supervised
from coactive_torch.metrics.sequence import ied


@pytest.fixture()
def grounder():
    return LanguageGrounder()


def test_theta_is_a_parameter_starting_at_zero(grounder):
    names = [n for n, _ in grounder.named_parameters()]
    assert names == ["theta"]
    assert grounder.theta.dtype == torch.float64 and not grounder.theta.detach().any()
    w = grounder.named_globals()
    assert w["seed_sense"] == lex_features.GLOBAL_FEATURES["seed_sense"][0]


def test_utility_gradient_matches_finite_differences(grounder, kitchen):  # noqa: F811
    t = task("pick up the cup next to the sink and put it in the fridge")
    y = grounder.ground(t, kitchen).best.sequence
    gen = torch.Generator().manual_seed(0)
    with torch.no_grad():  # a generic point, not the all-zero start
        grounder.theta.add_(
            0.05 * torch.randn(grounder.theta.shape, generator=gen, dtype=torch.float64)
        )
    u = grounder.utility(t, kitchen, y)
    (grad,) = torch.autograd.grad(u, grounder.theta)
    support = torch.nonzero(grad).flatten()
    assert len(support) > 10  # lexical, sense, grounding and global weights all take part
    direction = torch.zeros_like(grounder.theta)
    direction[support] = torch.randn(len(support), generator=gen, dtype=torch.float64)
    eps = 1e-6
    with torch.no_grad():
        grounder.theta.add_(eps * direction)
        up = float(grounder.utility(t, kitchen, y))
        grounder.theta.sub_(2 * eps * direction)
        down = float(grounder.utility(t, kitchen, y))
        grounder.theta.add_(eps * direction)
    fd = (up - down) / (2 * eps)
    assert fd == pytest.approx(float(grad @ direction), rel=1e-5, abs=1e-7)


def test_utility_difference_has_a_useful_gradient(grounder, kitchen):  # noqa: F811
    t = task("go to the blicket")
    y = grounder.ground(t, kitchen).best.sequence
    better = seq("NAVIGATE(sofa_1)")
    assert y != better  # a made-up word: neither the lexicon nor WordNet knows it
    u = grounder.utilities(t, kitchen, [better, y])
    (grad,) = torch.autograd.grad(u[0] - u[1], grounder.theta)
    assert grad.abs().sum() > 0
    assert grad[lex_features.h("S|blicket|noun|sofa")] > 0  # more weight on blicket ⊢ N : sofa
    with torch.no_grad():
        grounder.theta.add_(grad, alpha=2.0)
    assert grounder.ground(t, kitchen).best.sequence == better


def test_scores_depend_on_theta(grounder, kitchen):  # noqa: F811
    t = task("go to the couch")
    before = grounder.ground(t, kitchen).best
    with torch.no_grad():
        grounder.theta[lex_features.h("S|couch|noun|sofa")] = 5.0
    after = grounder.ground(t, kitchen).best
    assert after.sequence == seq("NAVIGATE(sofa_1)") and after.score != before.score


def test_ground_score_equals_utility_of_its_sequence(grounder, kitchen):  # noqa: F811
    for text in (
        "put the milk in the fridge",
        "pick up the red mug and put it in the sink",
        "turn on the lamp",
    ):
        r = grounder.ground(task(text), kitchen)
        u = float(grounder.utility(task(text), kitchen, r.best.sequence).detach())
        # forced decoding searches a wider beam: it finds this derivation or a better one
        assert u >= r.best.score - 1e-9
        assert u == pytest.approx(r.best.score, abs=1e-6)


def test_utility_is_defined_for_any_sequence(grounder, kitchen):  # noqa: F811
    t = task("put the milk in the fridge")
    exact = grounder.utility(t, kitchen, grounder.ground(t, kitchen).best.sequence)
    odd = grounder.utility(
        t, kitchen, seq("NAVIGATE(lamp_1) TURN_ON(lamp_1)")
    )  # no derivation yields it
    empty = grounder.utility(t, kitchen, ())
    assert (
        float(odd.detach()) < float(exact.detach())
        and torch.isfinite(odd)
        and torch.isfinite(empty)
    )
    assert not grounder.derivable(t, kitchen, seq("NAVIGATE(lamp_1) TURN_ON(lamp_1)"))
    assert grounder.explain(t, kitchen, seq("NAVIGATE(lamp_1) TURN_ON(lamp_1)"))["fallback"] is True


def test_batched_utilities_equal_looped(grounder, kitchen):  # noqa: F811
    t = task("pick up the blue mug and put it in the sink")
    cands = [g.sequence for g in grounder.ground(t, kitchen, k=5).candidates] + [
        seq("NAVIGATE(sofa_1)")
    ]
    batched = grounder.utilities(t, kitchen, cands)
    looped = torch.stack([grounder.utility(t, kitchen, s) for s in cands])
    assert batched.shape == (len(cands),)
    assert torch.allclose(batched, looped, atol=1e-12)


def test_state_dict_round_trip_is_exact(grounder, kitchen):  # noqa: F811
    with torch.no_grad():
        grounder.theta.normal_(0, 0.3, generator=torch.Generator().manual_seed(1))
    buf = io.BytesIO()
    torch.save(grounder.state_dict(), buf)
    buf.seek(0)
    other = LanguageGrounder()
    other.load_state_dict(torch.load(buf, weights_only=True))
    for k, v in grounder.state_dict().items():
        if isinstance(v, torch.Tensor):
            assert torch.equal(v, other.state_dict()[k]), k
    t = task("take the cup next to the sink and put it on the table")
    a, b = grounder.ground(t, kitchen), other.ground(t, kitchen)
    assert [(g.sequence, g.score) for g in a.candidates] == [
        (g.sequence, g.score) for g in b.candidates
    ]
    bad = dict(grounder.state_dict())
    bad["_extra_state"] = {"version": 1, "globals": ["x"], "hash_size": 3}
    with pytest.raises(CheckpointError):
        LanguageGrounder().load_state_dict(bad)


def test_unknown_words_get_neutral_candidate_entries(grounder, kitchen):  # noqa: F811
    parsed = grounder._lex("grab the mug beside the sink")
    grab = {lx.cat for lx in parsed.lexical if lx.word.key == "grab"}
    assert {"N", "S/NP", "(S/PP)/NP"} <= grab  # noun, verb frames ... all candidates
    beside = {lx.cat for lx in parsed.lexical if lx.word.key == "beside"}
    assert {"PP/NP", "(N\\N)/NP"} <= beside
    theta = grounder.theta.detach().numpy()
    for lx in parsed.lexical:
        if lx.word.induced:
            assert theta[lx.feats[0]] == 0.0  # neutral start
    # all category senses of a word nothing knows tie: the untrained grounder can only guess
    sf = grounder.scene_features(kitchen.scene)
    w = next(
        lx.word
        for lx in grounder._lex("go to the blicket").lexical
        if lx.word.key == "blicket" and lx.cat == "N"
    )
    s = grounder.refs.noun(w, sf, grounder._weights_np(), NUMPY_OPS)
    assert np.allclose(s, s[0])


def _labelled(text, gold, split="train"):
    t = task(text)
    return LabeledInstruction(t, tuple(GoldStep(a, ()) for a in gold), split)


class _OneScene:
    def __init__(self, ctx):
        self.ctx = ctx

    def context(self, scene_id):
        return self.ctx


def test_supervised_training_raises_train_ied(grounder, kitchen):  # noqa: F811
    train = [
        _labelled("go to the couch", seq("NAVIGATE(sofa_1)")),
        _labelled("grab the blue mug", seq("NAVIGATE(mug_1) PICK(mug_1)")),
        _labelled("fetch the red mug", seq("NAVIGATE(mug_2) PICK(mug_2)")),
        _labelled(
            "put the blue mug beside the sink",
            seq("NAVIGATE(mug_1) PICK(mug_1) NAVIGATE(sink_1) PLACE(mug_1,near,sink_1)"),
        ),
    ]
    ds = _OneScene(kitchen)
    before = evaluate_ied(grounder, train, ds.context)
    log = train_supervised(grounder, train, ds, epochs=4, lr=1.0)
    after = evaluate_ied(grounder, train, ds.context)
    assert after > before and after == 100.0
    assert log.mistakes[0] > 0
    # what was learned transfers to a new phrasing with the same words
    assert grounder.ground(task("grab the red mug"), kitchen).best.sequence == seq(
        "NAVIGATE(mug_2) PICK(mug_2)"
    )


def test_ied_definition():
    a = seq("NAVIGATE(mug_1) PICK(mug_1)")
    assert ied(a, a) == 100.0 and ied((), ()) == 100.0
    assert ied(a[:1], a) == 50.0 and ied((), a) == 0.0


def test_grounding_memo_is_keyed_by_content_and_shared_by_equal_grounders(kitchen):  # noqa: F811
    t = task("go to the couch")
    a, b = LanguageGrounder(), LanguageGrounder()
    first = a.ground(t, kitchen)
    assert a.ground(t, kitchen) is first  # no write in between: remembered
    assert b.ground(t, kitchen) is first  # another grounder with the same content shares it
    with torch.no_grad():
        b.theta[lex_features.h("S|couch|noun|sofa")] = 5.0
    changed = b.ground(t, kitchen)
    assert changed is not first and changed.best.score != first.best.score
    a.load_state_dict(b.state_dict())  # a write through load_state_dict
    assert a.ground(t, kitchen) is changed
    with torch.no_grad():
        a.theta.add_(0.0)  # a write that changes nothing keeps the content
    assert a.ground(t, kitchen) is changed
    with torch.no_grad():
        a.theta[lex_features.h("S|couch|noun|sofa")] = 0.0
    assert a.ground(t, kitchen) is first  # back to the first content
    a.theta.data = b.theta.detach().clone()  # new storage swapped in without a versioned write
    assert a.ground(t, kitchen) is changed
    narrow = LanguageGrounder(parse=ParseConfig(cell_beam=2, cat_beam=1, s_beam=1, roots=1))
    assert narrow.content_key() != a.content_key()  # the beams are part of the key
    a.clear_memo()
    fresh = a.ground(t, kitchen)
    assert (
        fresh is not changed
        and fresh.best.score == changed.best.score
        and fresh.best.sequence == changed.best.sequence
    )


def test_completion_and_utilities_share_a_widened_parse_that_changes_no_result(
    kitchen,  # noqa: F811
):
    from coactive_torch.memo import caching

    t = task("pick up the blue mug and put it in the sink")
    other = task("go to the couch")

    def answers(g, order):
        out = {}
        for what in order:
            if what == "completion":
                out[what] = g.completion(t, kitchen, seq("NAVIGATE(mug_1)"))
            elif what == "utilities":
                seqs = [seq("NAVIGATE(mug_1) PICK(mug_1)"), seq("NAVIGATE(sofa_1)"), ()]
                out[what] = [float(u) for u in g.utilities(t, kitchen, seqs).detach()]
            else:
                out[what] = float(g.utility(other, kitchen, seq("NAVIGATE(sofa_1)")).detach())
        return out

    with caching(False):
        alone = {w: answers(LanguageGrounder(), [w])[w] for w in ("completion", "utilities", "x")}
    forced._WIDENED.clear()
    g = LanguageGrounder()
    for order in (["completion", "utilities", "x"], ["utilities", "x", "completion"]):
        assert answers(g, order) == alone
    held = len(forced._WIDENED)
    assert held == 2  # one parse per instruction, shared by completion and utilities
    # Another grounder with the same content is answered from the same parses.
    assert answers(LanguageGrounder(), ["x", "utilities", "completion"]) == alone
    assert len(forced._WIDENED) == held
    with torch.no_grad():
        g.theta[lex_features.h("S|sink|noun|sink")] = 2.0  # a write: the next call parses anew
    g.utilities(t, kitchen, [()])
    assert len(forced._WIDENED) == held + 1
