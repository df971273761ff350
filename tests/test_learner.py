"""The co-active update itself: a consistent correction moves each blamed module toward ȳ_i."""

from __future__ import annotations

import dataclasses

import numpy as np
import pytest
import torch
from hydra import compose, initialize_config_dir
from omegaconf import OmegaConf

from coactive_torch.feedback.base import Query
from coactive_torch.feedback.hidden_utility import HiddenUtility
from coactive_torch.feedback.types import Correction, Demonstration, Judgement
from coactive_torch.learning.factory import build
from coactive_torch.planning.planner import trajectory_features
from coactive_torch.world.paths import CONF_DIR


@pytest.fixture()
def run(dataset):
    with initialize_config_dir(config_dir=str(CONF_DIR), version_base="1.3"):
        cfg = compose(config_name="config", overrides=["attribution=heuristic"])
    return build(OmegaConf.to_container(cfg, resolve=True), dataset)


def corrections(run, dataset, limit=30, among=None):
    """(instruction, interaction, correction) for the first training instructions corrected.

    ``among``: only these instruction ids (the scan plans every instruction before them).
    """
    learner = run.learner
    for ins in dataset.train[:limit]:
        if among is not None and ins.id not in among:
            continue
        ctx = dataset.context(ins.task.scene_id)
        inter = learner.act(ins.task, ctx)
        u = HiddenUtility(ins, ctx, run.theta_star, trajectory_features, learner.robot)
        q = Query(
            instruction=ins,
            ctx=ctx,
            shown=inter.trajectory,
            utility=u,
            optimal=lambda i=ins, c=ctx: run.oracle.optimal(i, c),
            robot=learner.robot,
        )
        fb = run.user.respond(q, np.random.default_rng(0))
        if isinstance(fb, Correction):
            yield ins, inter, fb


def first_blaming(run, dataset, module: str, among=None):
    """(interaction, correction, decomposition) of the first correction F blames ``module`` for."""
    learner = run.learner
    for _ins, inter, fb in corrections(run, dataset, among=among):
        dec = learner.attributor.decompose(
            interaction=inter,
            corrected=fb.trajectory,
            planner=learner.planner,
            robot=learner.robot,
            plan_step=0.1,
            train_network=False,
        )
        if dec.weights.get(module, 0) > 0:
            return inter, fb, dec
    pytest.fail(f"no correction in the training interactions scanned implicated {module}")


def test_language_update_raises_the_corrected_sequence(run, dataset):
    learner = run.learner
    inter, fb, dec = first_blaming(run, dataset, "lang")
    g = learner.grounder
    target = learner.language_target(inter, dec.lang_target)

    def margin():
        return float(
            (
                g.utility(inter.task, inter.ctx, target)
                - g.utility(inter.task, inter.ctx, inter.sequence)
            ).detach()
        )

    before = margin()
    report = learner.learn(inter, fb)
    assert report.applied and report.weights["lang"] > 0
    assert margin() > before
    # With the plain heuristic the planner is updated only if a same-target segment changed.
    assert ("plan" in report.step_norms) == (report.weights.get("plan", 0) > 0)


def test_planning_update_lowers_the_cost_of_the_projected_target(run, dataset):
    learner = run.learner
    # The first training corrections the heuristic blames on the planner (a scan from tr_001
    # finds them after seven others).
    inter, fb, dec = first_blaming(run, dataset, "plan", among=("tr_017", "tr_020"))
    segs = inter.plan.segments
    worse = sum(segs[t.segment].features[segs[t.segment].chosen] for t in dec.plan_pairs)
    better = worse + sum(
        t.feature_difference(segs[t.segment].features[segs[t.segment].chosen])
        for t in dec.plan_pairs
    )
    cost = learner.planner.cost
    gap = lambda: float((cost(better) - cost(worse)).detach())  # noqa: E731
    before = gap()
    theta0 = cost.theta.detach().clone()
    learner.learn(inter, fb)
    assert gap() < before
    # Only the features the edits speak to (stop or path) moved.
    scope = torch.stack([t.mask for t in dec.plan_pairs]).any(0)
    moved = cost.theta.detach() != theta0
    assert moved.any() and not (moved & ~scope).any()


def test_edit_scope_splits_stop_and_path_features():
    from coactive_torch.attribution.attributor import PlanTarget, edit_scope
    from coactive_torch.planning.cost.features import FEATURE_NAMES

    goal = torch.tensor([n.startswith("goal_") for n in FEATURE_NAMES])
    assert torch.equal(edit_scope(stop_moved=True, path_moved=False), goal)
    assert torch.equal(edit_scope(stop_moved=False, path_moved=True), ~goal)
    assert edit_scope(stop_moved=True, path_moved=True).all()
    assert edit_scope(stop_moved=False, path_moved=False).all()
    f = len(FEATURE_NAMES)
    t = PlanTarget(0, 0, torch.zeros(3, 9), torch.arange(f, dtype=torch.float32), "pool", goal)
    diff = t.feature_difference(torch.ones(f))
    assert (
        torch.equal(diff[goal], torch.arange(f, dtype=torch.float32)[goal] - 1)
        and (diff[~goal] == 0).all()
    )


def test_edit_kind_tells_a_dragged_stop_from_a_dragged_waypoint():
    from coactive_torch.attribution.attributor import edit_kind

    seg = torch.zeros(21, 9)
    seg[:, 0] = torch.linspace(0.0, 2.0, 21)
    stop = seg.clone()
    stop[:, 1] += torch.linspace(
        0.0, 0.5, 21
    )  # the end dragged 0.5 m sideways, the path carried along
    waypoint = seg.clone()
    waypoint[10, 1] = 0.4  # one waypoint dragged 0.4 m
    both = stop.clone()
    both[10, 1] += 0.4
    assert edit_kind(seg, stop) == (True, False)
    assert edit_kind(seg, waypoint) == (False, True)
    assert edit_kind(seg, both) == (True, True)
    assert edit_kind(seg, seg) == (False, False)


def test_planning_update_keeps_cost_weights_non_negative(run):
    from coactive_torch.learning.update import apply_delta
    from coactive_torch.planning.cost.features import FEATURE_INDEX

    planner = run.learner.planner
    theta0 = planner.cost.theta.detach().clone()
    delta = {"cost.theta": torch.zeros_like(theta0)}
    delta["cost.theta"][FEATURE_INDEX["rotation"]] = -10.0  # would make spinning attractive
    delta["cost.theta"][FEATURE_INDEX["view_crossing"]] = 2.0
    apply_delta(planner, delta, 0.5)
    theta = planner.cost.theta.detach()
    assert theta[FEATURE_INDEX["rotation"]] == 0.0
    assert theta[FEATURE_INDEX["view_crossing"]] == pytest.approx(
        float(theta0[FEATURE_INDEX["view_crossing"]]) + 1.0
    )
    assert (theta >= 0).all()


def test_ablation_switch_freezes_a_module(run, dataset):
    learner = run.learner
    learner.enabled["lang"] = False
    theta0 = learner.grounder.theta.detach().clone()
    for _ins, inter, fb in corrections(run, dataset, limit=8):
        learner.learn(inter, fb)
    assert torch.equal(learner.grounder.theta.detach(), theta0)


def test_boolean_and_expert_feedback_update(run, dataset):
    learner = run.learner
    ins = next(
        i for i in dataset.train if i.task.text.startswith("grab the blue mug off the island")
    )
    ctx = dataset.context(ins.task.scene_id)
    inter = learner.act(ins.task, ctx)
    theta0 = learner.planner.cost.theta.detach().clone()
    rep = learner.learn(inter, Judgement(good=False))
    assert rep.kind == "judgement"
    demo = Demonstration(sequence=ins.gold_sequence, trajectory=run.oracle.optimal(ins, ctx))
    rep = learner.learn(inter, demo)
    assert rep.kind == "demonstration" and rep.applied
    assert not torch.equal(learner.planner.cost.theta.detach(), theta0)
    # the demonstration's segment rows are remembered, and remembered rows equal fresh ones
    cache = learner._segment_rows[ctx]
    assert cache
    with torch.no_grad():
        fresh = learner.planner.segment_features(demo.trajectory, ctx)
        assert torch.equal(
            learner.planner.segment_features(demo.trajectory, ctx, cache=cache), fresh
        )


def test_batch_mode_applies_after_a_batch(run, dataset):
    learner = run.learner
    learner.mode, learner.batch_size = "batch", 3
    theta0 = learner.planner.cost.theta.detach().clone()
    changed_at = None
    for n, (_ins, inter, fb) in enumerate(corrections(run, dataset), start=1):
        rep = learner.learn(inter, fb)
        if rep.applied:
            changed_at = n
            break
        assert torch.equal(learner.planner.cost.theta.detach(), theta0) or n % 3 == 0
    assert changed_at is not None and changed_at % 3 == 0


@pytest.mark.parametrize("mode", ["heuristic", "learned", "combined"])
def test_responsibility_splits_a_correction_without_shrinking_it(run, dataset, mode):
    """In every mode the most responsible consistent module takes the full step (weight 1)."""
    learner = run.learner
    learner.attributor.mode = mode
    seen = 0
    for _ins, inter, fb in corrections(run, dataset, limit=12):
        dec = learner.attributor.decompose(
            interaction=inter,
            corrected=fb.trajectory,
            planner=learner.planner,
            robot=learner.robot,
            plan_step=1.0,
            train_network=False,
        )
        w = [v for v in dec.weights.values() if v > 0]
        for m, v in dec.weights.items():
            assert (v > 0) == bool(dec.consistent.get(m, False)), (m, dec.weights, dec.consistent)
        if w:
            seen += 1
            assert max(w) == pytest.approx(1.0) and all(0.0 < v <= 1.0 for v in w)
    assert seen >= 3


def test_batched_segment_distances_equal_one_call_each():
    """The decomposition ranks a whole candidate pool against a corrected segment at once."""
    from coactive_torch.attribution.attributor import segment_distance, segment_distances

    gen = torch.Generator().manual_seed(3)
    pool = torch.randn(7, 33, 9, generator=gen, dtype=torch.float32)
    for target in (
        torch.randn(33, 9, generator=gen),
        torch.randn(21, 9, generator=gen, dtype=torch.float64),
        torch.randn(1, 9, generator=gen),
    ):
        many = segment_distances(pool, target)
        assert many.shape == (7,) and many.dtype == torch.float64
        assert [float(d) for d in many] == [segment_distance(p, target) for p in pool]
        assert segment_distance(pool[0], pool[0]) == 0.0


def test_language_target_completes_a_partial_correction_and_keeps_a_cut(run, dataset):
    """A correction that shows the first steps of a task is completed by the grounder's best
    reading beginning with them; one that cuts the shown plan short stays literal."""
    learner = run.learner
    ins = next(i for i in dataset.train if len(i.gold_sequence) >= 4)
    ctx = dataset.context(ins.task.scene_id)
    inter = learner.act(ins.task, ctx)
    shown = inter.sequence
    assert len(shown) >= 2
    first = shown[:1]
    # The person cut the plan down to its first step: the rest is unwanted.
    assert learner.language_target(inter, first) == first
    # The empty shown plan extended by one step: the best reading beginning with that step.
    empty_shown = dataclasses.replace(
        inter, grounding=dataclasses.replace(inter.grounding, candidates=(_empty_grounding(),))
    )
    assert empty_shown.sequence == ()
    completed = learner.language_target(empty_shown, first)
    assert completed[:1] == first and len(completed) > 1
    assert completed == learner.grounder.completion(ins.task, ctx, first)
    # A prefix no reading begins with stays literal, as does every target in literal mode.
    nowhere = (shown[0].__class__("NAVIGATE", ("no_such_object",)),)
    assert learner.language_target(empty_shown, nowhere) == nowhere
    learner.lang_target = "literal"
    assert learner.language_target(empty_shown, first) == first


def _empty_grounding():
    from coactive_torch.language.model import Grounding

    return Grounding((), 0.0)


def test_an_unknown_language_target_mode_is_refused(run):
    from coactive_torch.learning.learner import CoactiveLearner

    with pytest.raises(ValueError, match=r"lang_target.*'partial'"):
        CoactiveLearner(
            grounder=run.learner.grounder,
            planner=run.learner.planner,
            attributor=run.learner.attributor,
            robot=run.learner.robot,
            lang_target="partial",
        )


def _decompose(run, inter, fb):
    """F on one correction by ``run``'s attributor, without the network's training step."""
    return run.learner.attributor.decompose(
        interaction=inter,
        corrected=fb.trajectory,
        planner=run.learner.planner,
        robot=run.learner.robot,
        plan_step=1.0,
        train_network=False,
    )


def test_the_network_gate_passes_a_failed_check_only_when_the_network_says_so(run, dataset):
    """``network_gate``: a target the check failed is learned from iff the network gives > 0.5.

    The check alone gates without it, and in heuristic mode (which has no network).
    """
    att = run.learner.attributor

    def decompose(inter, fb):
        return _decompose(run, inter, fb)

    found = None
    for _ins, inter, fb in corrections(run, dataset, limit=40):
        dec = decompose(inter, fb)
        failed = [m for m, ok in dec.consistent.items() if not ok]
        if failed:
            found = (inter, fb, failed[0])
            break
    assert found is not None, "no correction in the scan failed its consistency check"
    inter, fb, module = found

    def weight(mode: str, gate: bool, bias: float) -> tuple[float, tuple[str, ...]]:
        att.mode, att.network_gate = mode, gate
        with torch.no_grad():
            att.network.net[-1].bias.fill_(bias)  # sigmoid ≈ 1 (or ≈ 0) whatever the input
            att.network.net[-1].weight.zero_()
        dec = decompose(inter, fb)
        assert dec.consistent[module] is False
        return dec.weights[module], dec.overruled

    for mode in ("learned", "combined"):
        w, overruled = weight(mode, True, 10.0)
        assert w > 0 and module in overruled
        assert weight(mode, True, -10.0) == (0.0, ())
        assert weight(mode, False, 10.0) == (0.0, ())
    assert weight("heuristic", True, 10.0) == (0.0, ())
    # The gate passes only the modules it is allowed to.
    other = "plan" if module == "lang" else "lang"
    att.gate_modules = (other,)
    assert weight("combined", True, 10.0) == (0.0, ())
    att.gate_modules = (module,)
    assert weight("combined", True, 10.0)[0] > 0


def test_the_network_gate_refuses_an_unknown_module():
    from coactive_torch.attribution.attributor import Attributor

    with pytest.raises(ValueError, match=r"gate_modules.*'grounding'"):
        Attributor(network_gate=True, gate_modules=("plan", "grounding"))


def test_reread_rejected_reaches_the_inverse_mapping_and_keys_the_reading_memo(
    run, dataset, monkeypatch
):
    """Each value of the switch gets its own reading: the memo never hands one to the other."""
    from coactive_torch.attribution import attributor as attributor_module

    att = run.learner.attributor
    seen: list[bool] = []
    real = attributor_module.infer_sequence

    def recording(**kwargs):
        seen.append(kwargs["reread_rejected"])
        return real(**kwargs)

    monkeypatch.setattr(attributor_module, "infer_sequence", recording)
    _ins, inter, fb = next(iter(corrections(run, dataset, limit=10)))
    attributor_module._READINGS.clear()  # earlier tests may have read this correction
    try:
        for flag in (False, True, False, True):
            att.reread_rejected = flag
            att.read(
                interaction=inter,
                corrected=fb.trajectory,
                planner=run.learner.planner,
                robot=run.learner.robot,
            )
    finally:
        att.reread_rejected = False
    # Computed once per value, with that value; the repeats come from the memo (or, with
    # caches off, are computed again with their own value).
    assert seen in ([False, True], [False, True, False, True])


def test_the_language_gate_needs_a_retargeting_among_the_grounders_readings(run, dataset):
    """``gate_lang_readings``: a failed language target that only changes objects or relations
    passes the network gate only when it is one of the grounder's k-best readings; a target that
    adds or drops a step is left to the network."""
    import dataclasses

    from coactive_torch.attribution.attributor import _retargets_only
    from coactive_torch.language.core import Grounding

    att = run.learner.attributor
    att.mode, att.network_gate, att.gate_modules = "combined", True, ("lang",)
    att.lang_margin = 1.0  # no re-planned ȳ_lang passes the check: the gate decides alone
    with torch.no_grad():
        att.network.net[-1].bias.fill_(10.0)  # the network passes everything
        att.network.net[-1].weight.zero_()

    def decompose(inter, fb):
        return _decompose(run, inter, fb)

    found: dict[bool, tuple] = {}
    for _ins, inter, fb in corrections(run, dataset, limit=78):
        dec = decompose(inter, fb)
        if dec.lang_target is not None:
            assert dec.consistent["lang"] is False
            found.setdefault(_retargets_only(dec.inference), (inter, fb, dec))
        if len(found) == 2:
            break
    assert set(found) == {True, False}, f"the scan found language targets of kinds {set(found)}"
    for retargeting, (inter, fb, dec) in found.items():
        target = dec.lang_target
        readings = {tuple(c.sequence) for c in inter.grounding.candidates}
        assert dec.lang_read == (target in readings)
        with_target = dataclasses.replace(
            inter.grounding, candidates=(*inter.grounding.candidates, Grounding(target, -1.0))
        )
        without = dataclasses.replace(
            inter.grounding,
            candidates=tuple(c for c in inter.grounding.candidates if tuple(c.sequence) != target)
            or (Grounding((), 0.0),),
        )
        outcomes = {}
        for name, grounding in (("read", with_target), ("unread", without)):
            shown = dataclasses.replace(inter, grounding=grounding)
            for flag in (False, True):
                att.gate_lang_readings = flag
                d = decompose(shown, fb)
                assert d.consistent["lang"] is False and d.lang_read == (name == "read")
                outcomes[name, flag] = d.weights["lang"] > 0
        assert outcomes == {
            ("read", False): True,
            ("read", True): True,
            ("unread", False): True,
            ("unread", True): not retargeting,
        }
