"""Value checks shared by the loaders and the command lines: finite numbers, counts."""

from __future__ import annotations

import argparse
import math
import sys
from typing import Any


def first_non_finite(obj: Any, path: str = "state") -> str | None:
    """The path of the first NaN or infinite number in ``obj`` (tensors included), or None."""
    torch = sys.modules.get("torch")  # a tensor exists only where torch was imported
    if torch is not None and isinstance(obj, torch.Tensor):
        if obj.is_floating_point() and not bool(torch.isfinite(obj).all()):
            return path
        return None
    if isinstance(obj, float):
        return None if math.isfinite(obj) else path
    if isinstance(obj, dict):
        for k, v in obj.items():
            bad = first_non_finite(v, f"{path}.{k}")
            if bad is not None:
                return bad
    elif isinstance(obj, list | tuple):
        for i, v in enumerate(obj):
            bad = first_non_finite(v, f"{path}[{i}]")
            if bad is not None:
                return bad
    return None


def positive_int(text: str) -> int:
    """An ``argparse`` type: an integer ≥ 1 (the message names the value)."""
    value = _integer(text)
    if value < 1:
        raise argparse.ArgumentTypeError(f"must be ≥ 1, got {value}")
    return value


def non_negative_int(text: str) -> int:
    """An ``argparse`` type: an integer ≥ 0 (the message names the value)."""
    value = _integer(text)
    if value < 0:
        raise argparse.ArgumentTypeError(f"must be ≥ 0, got {value}")
    return value


def _integer(text: str) -> int:
    try:
        return int(text)
    except ValueError:
        raise argparse.ArgumentTypeError(f"expected an integer, got {text!r}") from None
