"""Which module was at fault in a shown interaction: the harness's answer key for attribution.

Only the training loop holds it (it knows the gold steps, the user's hidden utility and y*);
the learner and F never see it. It lets a run measure whether F blamed the right module
(``metrics.attribution``).

* **Grounding** is at fault when the shown action sequence is not the gold sequence.
* **Planning** is at fault when, on an action the grounder got right, the shown segment is worth
  less to the user than y*'s segment for the same gold step by more than ``margin`` — the
  smallest gain a co-active user corrects for. A segment is worth what the user's hidden
  utility gives it: ``−W_TASK · (goal error of its stop) − θ*·ψ(segment)``. Right actions are
  paired with gold steps in order (an action-token alignment, as IED's).
"""

from __future__ import annotations

from collections.abc import Sequence
from dataclasses import dataclass

import numpy as np

from coactive_torch.feedback.hidden_utility import W_TASK, HiddenUtility, match_cost
from coactive_torch.world.domain import Action
from coactive_torch.world.stops import align_in_order
from coactive_torch.world.trajectory import Trajectory

PLAN_FAULT_MARGIN = 0.05
"""A segment this much worse (in U*) than y*'s is a planning fault (the co-active user's
default ``min_gain``: a smaller difference is not worth a person's correction)."""


@dataclass(frozen=True)
class Fault:
    """Which modules erred in one interaction.

    Attributes:
        lang: The shown sequence is not the gold sequence.
        plan: A rightly grounded action was planned worse than y* plans it.
    """

    lang: bool
    plan: bool

    @property
    def label(self) -> str:
        """``lang``, ``plan``, ``both`` or ``neither``."""
        return module_label(self.lang, self.plan)


def module_label(lang: bool, plan: bool) -> str:
    """``both``, ``lang``, ``plan`` or ``neither``."""
    return "both" if lang and plan else "lang" if lang else "plan" if plan else "neither"


def matched_steps(shown: Sequence[Action], gold: Sequence[Action]) -> list[tuple[int, int]]:
    """(shown index, gold index) of equal actions, in order (a longest common subsequence)."""
    if not shown or not gold:
        return []
    cost = np.array([[0.0 if a == g else 3.0 for g in gold] for a in shown])
    pairs, *_ = align_in_order(cost, 1.0, 1.0)
    return [(i, j) for i, j in pairs if shown[i] == gold[j]]


def segment_values(utility: HiddenUtility, trajectory: Trajectory, goal_steps: dict) -> list:
    """U* of each segment of ``trajectory`` for the gold step it is paired with (``None``: none).

    Args:
        utility: The user's hidden utility (its instruction holds the gold steps).
        trajectory: One segment per action, one stop per segment.
        goal_steps: Segment index → gold step index.
    """
    stops = utility.stops(trajectory)
    path = utility.segment_path_costs(trajectory)  # the user scored these segments already
    if len(stops) != path.shape[0]:
        raise ValueError(f"{len(stops)} stops but {path.shape[0]} segments")
    gold = utility.instruction.gold
    out: list[float | None] = [None] * len(stops)
    for s, g in goal_steps.items():
        step = gold[g]
        task = match_cost(stops[s], step.goal, step.action.name)
        out[s] = -W_TASK * task - float(path[s])
    return out


def fault_of(
    *,
    shown_sequence: Sequence[Action],
    shown: Trajectory,
    optimal: Trajectory,
    utility: HiddenUtility,
    margin: float = PLAN_FAULT_MARGIN,
) -> Fault:
    """The modules at fault when ``shown`` was shown for ``utility``'s instruction.

    Args:
        shown_sequence: The grounder's action sequence (one segment of ``shown`` each).
        shown: The trajectory shown.
        optimal: y*, the gold sequence planned as the user likes it.
        utility: The user's hidden utility.
        margin: How much worse than y* a segment must be to count as a planning fault.
    """
    gold = tuple(utility.instruction.gold_sequence)
    lang = tuple(shown_sequence) != gold
    pairs = matched_steps(tuple(shown_sequence), gold)
    if not pairs or shown.num_waypoints < 2:
        return Fault(lang=lang, plan=False)
    mine = segment_values(utility, shown, {i: j for i, j in pairs})
    best = segment_values(utility, optimal, {j: j for _, j in pairs})
    plan = any(best[j] - mine[i] > margin for i, j in pairs)
    return Fault(lang=lang, plan=plan)
