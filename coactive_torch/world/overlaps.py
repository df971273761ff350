"""Which of many boxes interpenetrate: a sort-and-sweep index over their bounding boxes.

A scene's validation asks whether any two of its bodies overlap. Testing every pair is
quadratic (a 1,000-object scene took over a minute); here the footprints' axis-aligned
bounding boxes are swept along x, pairs are kept only if their boxes also meet in y, in
z and share a group, a vectorised separating-axis test drops the pairs clearly apart,
and only the few left get the exact test :func:`polygons_overlap`. Every pair that test
accepts survives the filters (they are conservative by a margin far above rounding), so
the result is exactly that of testing all pairs with :func:`polygons_overlap`.
"""

from __future__ import annotations

from collections.abc import Iterator

import numpy as np

PAIR_CHUNK = 1 << 16
"""Candidate pairs generated and filtered at a time (bounds memory on pathological input)."""
_REL_MARGIN = 1e-9  # filters keep pairs this close (relative to the coordinates' size)


def polygons_overlap(a: np.ndarray, b: np.ndarray) -> bool:
    """Separating-axis test for two convex polygons (``(k, 2)`` corner arrays, in order).

    Touching polygons do not overlap.
    """
    for poly in (a, b):
        for i in range(len(poly)):
            edge = poly[(i + 1) % len(poly)] - poly[i]
            axis = np.array([-edge[1], edge[0]])
            pa, pb = a @ axis, b @ axis
            if pa.max() <= pb.min() or pb.max() <= pa.min():
                return False
    return True


def _aabb_pairs(
    polys: np.ndarray, z_lo: np.ndarray, z_hi: np.ndarray, groups: np.ndarray | None, tol: float
) -> np.ndarray:
    """``(k, 2)`` pairs ``i < j``, sorted, whose bounding boxes meet (grown by ``tol``)."""
    n = len(polys)
    out = [np.zeros((0, 2), dtype=np.int64)]
    if n < 2:
        return out[0]
    lo = polys.min(axis=1) - tol
    hi = polys.max(axis=1) + tol
    order = np.argsort(lo[:, 0], kind="stable")
    x_lo = lo[order, 0]
    # Sorted position p meets positions p+1 .. end[p]-1 in x (their left edge is left of
    # p's right edge).
    end = np.searchsorted(x_lo, hi[order, 0], side="right")
    counts = np.maximum(end - np.arange(n) - 1, 0)
    start = 0
    while start < n:
        # Take sorted positions until the chunk holds PAIR_CHUNK pairs (at least one position).
        cum = np.cumsum(counts[start:])
        stop = start + max(int(np.searchsorted(cum, PAIR_CHUNK, side="right")), 1)
        c = counts[start:stop]
        total = int(c.sum())
        if total:
            p = np.repeat(np.arange(start, stop), c)
            q = p + 1 + (np.arange(total) - np.repeat(np.cumsum(c) - c, c))
            i, j = order[p], order[q]
            keep = (
                (lo[i, 1] <= hi[j, 1])
                & (lo[j, 1] <= hi[i, 1])
                & (z_lo[i] < z_hi[j])
                & (z_lo[j] < z_hi[i])
            )
            if groups is not None:
                keep &= groups[i] == groups[j]
            i, j = i[keep], j[keep]
            out.append(np.stack([np.minimum(i, j), np.maximum(i, j)], axis=1))
        start = stop
    pairs = np.concatenate(out)
    return pairs[np.lexsort((pairs[:, 1], pairs[:, 0]))]


def _clearly_apart(pa: np.ndarray, pb: np.ndarray, tol: float) -> np.ndarray:
    """Vectorised separating-axis test: ``(k,)`` whether each pair is apart by more than ``tol``.

    ``tol`` is scaled by each axis' length, so a pair the exact test finds overlapping is
    never reported apart.
    """
    edges = np.concatenate([np.roll(pa, -1, axis=1) - pa, np.roll(pb, -1, axis=1) - pb], axis=1)
    ax, ay = -edges[..., 1:2], edges[..., 0:1]  # (k, 2m, 1) edge normals
    proj_a = pa[:, None, :, 0] * ax + pa[:, None, :, 1] * ay  # (k, 2m, m)
    proj_b = pb[:, None, :, 0] * ax + pb[:, None, :, 1] * ay
    gap = np.maximum(proj_b.min(-1) - proj_a.max(-1), proj_a.min(-1) - proj_b.max(-1))
    return np.any(gap > tol * (1.0 + np.hypot(ax[..., 0], ay[..., 0])), axis=-1)


def _overlaps(
    polygons: np.ndarray,
    z_lo: np.ndarray,
    z_hi: np.ndarray,
    groups: np.ndarray | None,
) -> Iterator[tuple[int, int]]:
    """The overlapping pairs in order, computed lazily (chunk by chunk)."""
    if len(polygons) < 2:
        return
    polys = np.asarray(polygons, dtype=float).reshape(len(polygons), -1, 2)
    tol = _REL_MARGIN * (1.0 + float(np.abs(polys).max()))
    pairs = _aabb_pairs(
        polys,
        np.asarray(z_lo, dtype=float),
        np.asarray(z_hi, dtype=float),
        None if groups is None else np.asarray(groups),
        tol,
    )
    for s in range(0, len(pairs), PAIR_CHUNK):
        chunk = pairs[s : s + PAIR_CHUNK]
        chunk = chunk[~_clearly_apart(polys[chunk[:, 0]], polys[chunk[:, 1]], tol)]
        for i, j in chunk:
            if polygons_overlap(polys[i], polys[j]):
                yield int(i), int(j)


def overlapping_pairs(
    polygons: np.ndarray,
    z_lo: np.ndarray,
    z_hi: np.ndarray,
    groups: np.ndarray | None = None,
) -> list[tuple[int, int]]:
    """Every pair of boxes that interpenetrates, as ``(i, j)`` with ``i < j``, sorted.

    Boxes ``i`` and ``j`` interpenetrate if their z ranges overlap (``z_lo[i] < z_hi[j]``
    and ``z_lo[j] < z_hi[i]``), their groups are equal (if ``groups`` is given) and
    :func:`polygons_overlap` holds for their footprints.

    Args:
        polygons: ``(n, k, 2)`` convex footprints (corners in order).
        z_lo: ``(n,)`` bottom heights.
        z_hi: ``(n,)`` top heights.
        groups: Optional ``(n,)`` labels; only boxes of one label are compared.
    """
    return list(_overlaps(polygons, z_lo, z_hi, groups))


def first_overlap(
    polygons: np.ndarray,
    z_lo: np.ndarray,
    z_hi: np.ndarray,
    groups: np.ndarray | None = None,
) -> tuple[int, int] | None:
    """The first pair :func:`overlapping_pairs` would return (``None`` if there is none).

    The pair an all-pairs loop ``for i: for j > i:`` finds first, without testing the rest.
    """
    return next(_overlaps(polygons, z_lo, z_hi, groups), None)
