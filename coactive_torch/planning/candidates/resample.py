"""Resampling planner paths to a fixed number of waypoints, keeping their vertices.

OMPL returns paths with as many vertices as the problem needed; candidates must batch
as ``(K, T_seg, 9)``, so each phase of a segment is resampled to a fixed number of
steps. Vertices are kept (steps are shared out among the edges in proportion to their
length), so every waypoint lies on the path OMPL validated, and no corner is cut.
"""

from __future__ import annotations

import math
from collections.abc import Sequence

import numpy as np

from coactive_torch.planning.angles import wrap_angles


def _diff(states: np.ndarray, angles: Sequence[int]) -> np.ndarray:
    d = np.diff(states, axis=0)
    for j in angles:
        d[:, j] = wrap_angles(d[:, j])
    return d


def resample_path(
    states: np.ndarray, steps: int, *, angles: Sequence[int] = (), weights: np.ndarray | None = None
) -> np.ndarray:
    """Resample a polyline to ``steps + 1`` points from its first to its last vertex.

    Args:
        states: (N, D) vertices.
        steps: Number of steps (the result has ``steps + 1`` rows).
        angles: Columns that are angles (interpolated the short way round).
        weights: (D,) per-column weights of the length used to share out the steps.

    Returns:
        (steps + 1, D). With N - 1 <= steps every vertex is kept; otherwise points are
        placed uniformly by length along the polyline.
    """
    states = np.asarray(states, dtype=float)
    if len(states) == 1:
        return np.repeat(states, steps + 1, axis=0)
    d = _diff(states, angles)
    # Unit weights leave d unchanged (d * 1.0 == d), so skip the product.
    seg = np.sqrt(
        ((d if weights is None else d * np.asarray(weights, dtype=float)) ** 2).sum(axis=1)
    )
    n_edges = len(seg)
    total = float(seg.sum())
    if total <= 1e-12:
        return np.repeat(states[:1], steps + 1, axis=0)
    if n_edges <= steps:
        # Largest-remainder allocation, at least one step per non-empty edge. Plain floats
        # and ints (the same values and first-maximum ties as numpy's argmax): these
        # arrays are a few elements long, where numpy's per-call overhead dominates.
        share = (seg / total * steps).tolist()
        alloc = [
            max(math.floor(sh), 1 if g > 1e-12 else 0)
            for sh, g in zip(share, seg.tolist(), strict=True)
        ]
        edges = range(n_edges)
        while sum(alloc) > steps:
            i = max(edges, key=lambda e: alloc[e] - share[e] if alloc[e] > 1 else -math.inf)
            alloc[i] -= 1
        while sum(alloc) < steps:
            i = max(edges, key=lambda e: share[e] - alloc[e])
            alloc[i] += 1
        # Every edge's points at once: row k of edge e is states[e] + (k / alloc[e]) * d[e].
        idx = np.repeat(np.arange(n_edges), alloc)
        f = np.array([k / a for a in alloc for k in range(1, a + 1)])[:, None]
        out = np.concatenate([states[:1], states[idx] + f * d[idx]], axis=0)
    else:
        cum = np.concatenate([[0.0], np.cumsum(seg)])
        s = np.linspace(0.0, total, steps + 1)
        e = np.clip(np.searchsorted(cum, s, side="right") - 1, 0, n_edges - 1)
        f = ((s - cum[e]) / np.maximum(seg[e], 1e-12))[:, None]
        out = states[e] + f * d[e]
        out[-1] = states[-1]
    for j in angles:
        out[:, j] = wrap_angles(out[:, j])
    return out


def interpolate_yaw(xy: np.ndarray, yaw0: float, yaw1: float) -> np.ndarray:
    """Heading along a path (T, 2) turning from ``yaw0`` to ``yaw1`` in proportion to distance."""
    seg = np.linalg.norm(np.diff(xy, axis=0), axis=1)
    cum = np.concatenate([[0.0], np.cumsum(seg)])
    f = cum / cum[-1] if cum[-1] > 1e-9 else np.linspace(0.0, 1.0, len(xy))
    dyaw = float(wrap_angles(np.asarray(yaw1 - yaw0)))
    return wrap_angles(yaw0 + f * dyaw)
