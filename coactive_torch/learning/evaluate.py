"""Test-time evaluation: IED, END, success and nDCG of the current modules on a split.

Gold labels are read here (metrics are what they are for); the learner only acts.
"""

from __future__ import annotations

from collections.abc import Sequence

import numpy as np

from coactive_torch.data.dataset import Dataset
from coactive_torch.data.instructions import LabeledInstruction
from coactive_torch.learning.oracle import Oracle
from coactive_torch.memo import OwnedMemo, tensor_key
from coactive_torch.metrics.sequence import edit_distance, ied
from coactive_torch.metrics.spatial import end_distance, end_success

METRIC_KEYS = ("ied", "ied_raw", "end_m", "end_success", "ndcg@1", "ndcg@3")
EVAL_MEMO_SIZE = 512
"""Evaluations remembered per process."""

_EVALUATIONS = OwnedMemo(
    EVAL_MEMO_SIZE,
    name=f"{__name__}._EVALUATIONS",
    key="the content of θ_lang, θ_plan and θ*, the settings and the instructions",
)
"""Metrics by everything an evaluation reads (see ``_memo_key``), per dataset.

In a sweep worker every run's step-0 evaluation of a seed is the same, and so is every evaluation of
a run whose modules do not change (the baseline).
"""


def _memo_key(learner, instructions: Sequence[LabeledInstruction], oracle: Oracle) -> tuple | None:
    """Key of an evaluation's result, or ``None`` if a module has no content digest.

    Without a digest the result is not memoised.
    """
    content = getattr(learner.grounder, "content_key", None)
    planner = learner.planner
    if content is None or not hasattr(planner, "config"):
        return None
    return (
        type(learner),
        type(learner.grounder),
        content(),
        learner.k,
        type(planner),
        planner.config,
        tuple((n, tensor_key(t)) for n, t in planner.state_dict().items()),
        type(learner.robot),
        learner.robot.dtype,
        type(oracle.robot),
        oracle.robot.dtype,
        tensor_key(oracle.theta_star),
        tuple(id(ins) for ins in instructions),  # safe: the entry keeps the instructions alive
    )


def clear_memo() -> None:
    """Forget remembered evaluations (benchmarks time the evaluation, not the memo)."""
    _EVALUATIONS.clear()


def evaluate(
    learner, dataset: Dataset, instructions: Sequence[LabeledInstruction], oracle: Oracle
) -> dict[str, float]:
    """Mean metrics of ``learner`` over ``instructions`` (definitions in ``metrics.DEFINITIONS``).

    nDCG is measured on the planner's candidates (every one it generated) for the *gold*
    sequence, so it scores the planner's ranking alone, independent of grounding errors.
    An instruction with an empty gold (nothing should be done) counts in IED only: END and
    nDCG average over the others.
    The result is remembered by the content of θ_lang, θ_plan, θ*, the settings and the
    instructions, so an evaluation of unchanged modules is computed once per process.
    """
    key = _memo_key(learner, instructions, oracle)
    instructions = tuple(instructions)
    if key is not None:
        found, entry = _EVALUATIONS.get(key, dataset)
        if found:  # the ids in the key are those of the instructions the entry holds
            return dict(entry[1])
    metrics = _evaluate(learner, dataset, instructions, oracle)
    if key is not None:
        # The entry holds the instruction objects, so the ids in its key cannot be reused.
        _EVALUATIONS.put(key, dataset, (instructions, dict(metrics)))
    return metrics


def _evaluate(
    learner, dataset: Dataset, instructions: Sequence[LabeledInstruction], oracle: Oracle
) -> dict[str, float]:
    ieds, raws, ends, succ = [], [], [], []
    nd1, nd3 = [], []
    for ins in instructions:
        ctx = dataset.context(ins.task.scene_id)
        inter = learner.act(ins.task, ctx)
        pred = inter.sequence
        ieds.append(ied(pred, ins.gold_sequence))
        raws.append(edit_distance(pred, ins.gold_sequence))
        if not ins.gold:  # "nothing should be done": no goal to be near, no gold plan to rank
            continue
        d = end_distance(inter.trajectory, ins.final_goal, learner.robot)
        ends.append(d)
        succ.append(1.0 if end_success(d, ins.final_goal) else 0.0)
        gold_plan = learner.planner.plan(ins.gold_sequence, ctx)
        q = oracle.ranking_quality(gold_plan, ins, learner.planner.cost, ks=(1, 3))
        nd1.extend(q[1])
        nd3.extend(q[3])
    mean = lambda xs: float(np.mean(xs)) if xs else float("nan")  # noqa: E731
    return {
        "ied": mean(ieds),
        "ied_raw": mean(raws),
        "end_m": mean(ends),
        "end_success": mean(succ),
        "ndcg@1": mean(nd1),
        "ndcg@3": mean(nd3),
        "n": float(len(instructions)),
    }
