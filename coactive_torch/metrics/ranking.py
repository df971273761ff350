"""nDCG of a ranked candidate list against utilities the ranker never saw.

Järvelin & Kekäläinen 2002.
"""

from __future__ import annotations

import torch


def ndcg_at_k(predicted_scores: torch.Tensor, true_utilities: torch.Tensor, k: int) -> float:
    """nDCG@k of ranking candidates by ``predicted_scores`` (higher first).

    Relevance is the true utility min-max scaled to [0, 1] within the list, gain
    ``2^rel - 1``, discount ``1 / log2(rank + 2)``. Ties in ``predicted_scores`` are
    broken pessimistically (the worse candidate first), so a constant ranker earns no credit.

    Args:
        predicted_scores: (K,) the ranker's scores (e.g. -cost).
        true_utilities: (K,) hidden utilities of the same candidates.
        k: Cut-off.

    Returns:
        nDCG in [0, 1]; 1.0 when all candidates are equally good (nothing to rank).
    """
    p = predicted_scores.detach().double().flatten()
    u = true_utilities.detach().double().flatten()
    if p.shape != u.shape:
        raise ValueError(f"scores {tuple(p.shape)} and utilities {tuple(u.shape)} differ in shape")
    span = float(u.max() - u.min()) if u.numel() else 0.0
    if u.numel() == 0 or span <= 1e-12:
        return 1.0
    rel = (u - u.min()) / span
    gain = torch.pow(2.0, rel) - 1.0
    # Sort by predicted score desc; among equal scores put the lowest true utility first.
    order = sorted(range(len(p)), key=lambda i: (-float(p[i]), float(u[i])))
    ideal = torch.sort(gain, descending=True).values
    k = min(k, len(p))
    disc = 1.0 / torch.log2(torch.arange(k, dtype=torch.float64) + 2.0)
    dcg = float((gain[order[:k]] * disc).sum())
    idcg = float((ideal[:k] * disc).sum())
    return dcg / idcg if idcg > 0 else 1.0
