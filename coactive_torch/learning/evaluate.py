"""Test-time evaluation: IED, END, success and nDCG of the current modules on a split.

Gold labels are read here (metrics are what they are for); the learner only acts.
"""

from __future__ import annotations

from collections.abc import Sequence

import numpy as np

from coactive_torch.data.dataset import Dataset
from coactive_torch.data.instructions import LabeledInstruction
from coactive_torch.learning.oracle import Oracle
from coactive_torch.metrics.sequence import edit_distance, ied
from coactive_torch.metrics.spatial import end_distance, end_success

METRIC_KEYS = ("ied", "ied_raw", "end_m", "end_success", "ndcg@1", "ndcg@3")


def evaluate(learner, dataset: Dataset, instructions: Sequence[LabeledInstruction], oracle: Oracle) -> dict[str, float]:
    """Mean metrics of ``learner`` over ``instructions`` (definitions in ``metrics.DEFINITIONS``).

    nDCG is measured on the planner's candidates (every one it generated) for the *gold*
    sequence, so it scores the planner's ranking alone, independent of grounding errors.
    """
    ieds, raws, ends, succ = [], [], [], []
    nd1, nd3 = [], []
    for ins in instructions:
        ctx = dataset.context(ins.task.scene_id)
        inter = learner.act(ins.task, ctx)
        pred = inter.sequence
        ieds.append(ied(pred, ins.gold_sequence))
        raws.append(edit_distance(pred, ins.gold_sequence))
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
