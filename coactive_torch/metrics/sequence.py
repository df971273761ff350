"""Sequence metrics over action tokens: raw edit distance and IED (Misra et al., Tell Me Dave)."""

from __future__ import annotations

from collections.abc import Sequence

from rapidfuzz.distance import Levenshtein


def _tokens(seq: Sequence[object]) -> list[str]:
    return [str(a) for a in seq]


def edit_distance(predicted: Sequence[object], gold: Sequence[object]) -> int:
    """Levenshtein distance between two action sequences, one token per action."""
    return int(Levenshtein.distance(_tokens(predicted), _tokens(gold)))


def ied(predicted: Sequence[object], gold: Sequence[object]) -> float:
    """IED score in [0, 100]: ``100 * (1 - Lev / max(|pred|, |gold|))``.

    Two empty sequences score 100: an empty gold (nothing should be done) is matched by doing
    nothing, and any non-empty prediction against it scores 0 (Lev = |pred| = max).
    """
    n = max(len(predicted), len(gold))
    if n == 0:
        return 100.0
    return 100.0 * (1.0 - edit_distance(predicted, gold) / n)
