"""Supervised training of θ_lang from gold sequences: the per-module expert bound.

This is the only place in ``language/`` that reads gold labels. It runs the latent-
variable structured perceptron of Zettlemoyer & Collins (2005/2007) with the derivation
and grounding as hidden variables: for each instruction, if the predicted sequence ŷ
differs from the gold y*, step

    θ ← θ + lr · (∇θ U(x, y*) − ∇θ U(x, ŷ))

where ``U`` is :meth:`LanguageGrounder.utility` (the best derivation yielding the
sequence, found by forced decoding) and the gradients come from autograd — the same
update the co-active learner makes with the user's correction in place of y*. With
``average=True`` the returned θ is the average over all steps (Collins, 2002).

IED comes from :mod:`coactive_torch.metrics.sequence`, which owns the definition.
"""

from __future__ import annotations

from collections.abc import Callable, Sequence
from dataclasses import dataclass, field

import numpy as np
import torch

from coactive_torch.data.instructions import LabeledInstruction
from coactive_torch.language.model import LanguageGrounder
from coactive_torch.metrics.sequence import ied
from coactive_torch.world.context import SceneContext


@dataclass
class TrainLog:
    """What :func:`train_supervised` did.

    Attributes:
        mistakes: Per epoch, instructions whose prediction differed from gold.
        updates: Per epoch, non-zero updates made.
        train_ied: Per epoch, mean IED of the predictions made during the epoch.
    """

    mistakes: list[int] = field(default_factory=list)
    updates: list[int] = field(default_factory=list)
    train_ied: list[float] = field(default_factory=list)


def evaluate_ied(
    grounder: LanguageGrounder,
    instructions: Sequence[LabeledInstruction],
    context: Callable[[str], SceneContext],
) -> float:
    """Mean IED of the grounder's best sequences against gold (0 for an empty set)."""
    if not instructions:
        return 0.0
    scores = [
        ied(
            grounder.ground(ins.task, context(ins.task.scene_id), k=1).best.sequence,
            ins.gold_sequence,
        )
        for ins in instructions
    ]
    return float(np.mean(scores))


def train_supervised(
    grounder: LanguageGrounder,
    instructions: Sequence[LabeledInstruction],
    dataset,
    epochs: int = 5,
    lr: float = 1.0,
    *,
    average: bool = True,
    margin: float = 1.0,
    skip_unreachable: bool = True,
    seed: int = 0,
) -> TrainLog:
    """Perceptron updates of ``grounder.theta`` on gold sequences (in place).

    Args:
        grounder: The module to train.
        instructions: Labelled instructions (gold is read here, and only here).
        dataset: Anything with ``context(scene_id) -> SceneContext`` (a ``Dataset``).
        epochs: Passes over ``instructions`` (shuffled each epoch).
        lr: Step size.
        average: Return the averaged perceptron's θ.
        margin: Also update on a correct prediction whose runner-up (a different
            sequence) scores within ``margin`` of gold — the margin perceptron.
        skip_unreachable: Make no update when no derivation yields the gold sequence
            (the utility's best-partial-match fallback is meant for co-active feedback).
        seed: Shuffling seed.

    Returns:
        Per-epoch mistakes, updates and on-line train IED.
    """
    rng = np.random.default_rng(seed)
    theta = grounder.theta
    log = TrainLog()
    total = torch.zeros_like(theta.detach())
    steps = 0
    for _ in range(epochs):
        mistakes = updates = 0
        scores = []
        for i in rng.permutation(len(instructions)):
            ins = instructions[int(i)]
            ctx = dataset.context(ins.task.scene_id)
            gold = tuple(ins.gold_sequence)
            result = grounder.ground(ins.task, ctx, k=2)
            pred = tuple(result.best.sequence)
            scores.append(ied(pred, gold))
            rival = pred
            if pred == gold:
                # margin: also learn from the best wrong reading while it is within `margin`
                rival = next(
                    (c.sequence for c in result.candidates[1:] if tuple(c.sequence) != gold), None
                )
                if rival is None or result.margin >= margin:
                    rival = None
            else:
                mistakes += 1
                if not result.understood and gold:
                    # An abstention on a reading the scores already prefer: the update must make
                    # the reading's word senses confident, against the best other reading.
                    rival = next(
                        (
                            c.sequence
                            for c in result.candidates
                            if c.sequence and c.sequence != gold
                        ),
                        pred,
                    )
            if rival is not None:
                u, exact = grounder.utilities(ins.task, ctx, [gold, rival], details=True)
                # No derivation yields gold: a best-partial-match update would be noise here.
                reachable = exact[0] or not skip_unreachable
                if reachable and float((u[0] - u[1]).detach()) < margin:
                    (grad,) = torch.autograd.grad(u[0] - u[1], theta)
                    if torch.any(grad != 0):
                        updates += 1
                        with torch.no_grad():
                            theta.add_(grad, alpha=lr)
                        grounder.project_parameters_()
            if average:
                total += theta.detach()
                steps += 1
        log.mistakes.append(mistakes)
        log.updates.append(updates)
        log.train_ied.append(float(np.mean(scores)) if scores else 0.0)
        if mistakes == 0 and updates == 0:
            break
    if average and steps:
        with torch.no_grad():
            theta.copy_(total / steps)
    return log
