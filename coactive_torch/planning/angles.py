"""Angles: wrapping, one definition per kind of number, and the heading towards a point.

* :func:`wrap_angle` — a Python float, with ``math`` (libm);
* :func:`wrap_angles` — NumPy arrays and scalars, with NumPy's ufuncs;
* torch tensors: ``cost.features._wrap``, a batch-invariant form (``a − 2π·round(a / 2π)``) that the
  trajectory features need to be bit for bit the same alone or in a batch.

The three are kept apart on purpose: libm, NumPy and torch may round ``sin``/``cos``/``atan2``
differently in the last bit, and every caller keeps the arithmetic it has always used.
"""

from __future__ import annotations

import math

import numpy as np


def wrap_angle(a: float) -> float:
    """``a`` wrapped to [−π, π] (``atan2(sin a, cos a)``)."""
    return math.atan2(math.sin(a), math.cos(a))


def wrap_angles(a: np.ndarray) -> np.ndarray:
    """Element-wise :func:`wrap_angle` of ``a`` with NumPy's ufuncs."""
    return np.arctan2(np.sin(a), np.cos(a))


def heading_to(xy: np.ndarray, point: np.ndarray) -> float:
    """Yaw (rad) of the direction from ``xy`` to ``point`` (their first two coordinates)."""
    return math.atan2(float(point[1] - xy[1]), float(point[0] - xy[0]))


__all__ = ["heading_to", "wrap_angle", "wrap_angles"]
