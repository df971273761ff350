"""A person's edits as JSON (the page, the API, the store): checked, then applied.

The four edits of the page and the API (the vocabulary of :mod:`~coactive_torch.feedback.edits`)::

    {"op": "drag_stop", "stop": i, "delta": [dx, dy]}
    {"op": "drag_waypoint", "index": j, "delta": [dx, dy]}
    {"op": "insert_stop", "after": i, "at": [x, y]}       # after = -1: before the first stop
    {"op": "remove_stop", "stop": i}

Edits apply in order, each to the trajectory the previous ones left, so indices refer to
that trajectory (as the page shows it). Every problem is an :class:`EditError` naming the
field (``edits[2].stop``) and the value.
"""

from __future__ import annotations

import math
from collections.abc import Sequence
from typing import Any

import torch

from coactive_torch.feedback.edits import delete_stop, drag_stop, drag_waypoint, insert_stop
from coactive_torch.world.scene import Scene
from coactive_torch.world.trajectory import Trajectory

MAX_EDITS = 64
"""Most edits one correction may carry."""
OPS = ("drag_stop", "drag_waypoint", "insert_stop", "remove_stop")
FIELDS = {
    "drag_stop": {"op", "stop", "delta"},
    "drag_waypoint": {"op", "index", "delta"},
    "insert_stop": {"op", "after", "at"},
    "remove_stop": {"op", "stop"},
}


class EditError(ValueError):
    """A malformed edit: ``field`` is its dotted path, the message says what is wrong."""

    def __init__(self, field: str, problem: str) -> None:
        self.field = field
        super().__init__(f"{field}: {problem}")


def _index(edit: dict, key: str, where: str, lo: int, hi: int) -> int:
    v = edit.get(key)
    if isinstance(v, bool) or not isinstance(v, int):
        raise EditError(f"{where}.{key}", f"expected an integer, got {v!r}")
    if not lo <= v <= hi:
        raise EditError(f"{where}.{key}", f"{v} is out of range [{lo}, {hi}]")
    return v


def _point(edit: dict, key: str, where: str) -> tuple[float, float]:
    v = edit.get(key)
    if (
        not isinstance(v, list)
        or len(v) != 2
        or not all(isinstance(c, int | float) and not isinstance(c, bool) for c in v)
    ):
        raise EditError(f"{where}.{key}", f"expected two numbers [x, y], got {v!r}")
    if not all(math.isfinite(c) for c in v):
        raise EditError(f"{where}.{key}", f"coordinates must be finite, got {v!r}")
    return float(v[0]), float(v[1])


def _inside(scene: Scene, xy: torch.Tensor | Sequence[float], field: str) -> None:
    x0, x1, y0, y1 = scene.bounds
    x, y = float(xy[0]), float(xy[1])
    if not (x0 <= x <= x1 and y0 <= y <= y1):
        raise EditError(
            field,
            f"({x:.3f}, {y:.3f}) is outside scene {scene.id!r} "
            f"(x in [{x0}, {x1}], y in [{y0}, {y1}])",
        )


def check_edits(edits: Any) -> list[dict]:
    """The edit list's shape: a non-empty list of at most :data:`MAX_EDITS` known edits."""
    if not isinstance(edits, list):
        raise EditError("edits", f"expected a list of edits, got {type(edits).__name__}")
    if not edits:
        raise EditError("edits", "empty (to approve the trajectory as it is, accept it)")
    if len(edits) > MAX_EDITS:
        raise EditError("edits", f"{len(edits)} edits; at most {MAX_EDITS} per correction")
    for n, e in enumerate(edits):
        where = f"edits[{n}]"
        if not isinstance(e, dict):
            raise EditError(where, f"expected an object, got {type(e).__name__}")
        op = e.get("op")
        if op not in OPS:
            raise EditError(f"{where}.op", f"expected one of {list(OPS)}, got {op!r}")
        extra = sorted(set(e) - FIELDS[op])
        if extra:
            raise EditError(f"{where}.{extra[0]}", f"not a field of {op}")
    return edits


def apply_edits(shown: Trajectory, edits: Any, scene: Scene) -> Trajectory:
    """``shown`` with ``edits`` applied in order (see the module docstring).

    Raises:
        EditError: naming the first bad field: an unknown op, an index out of range for the
            trajectory at that point, a non-finite coordinate, a point outside the scene.
    """
    traj = shown
    for n, e in enumerate(check_edits(edits)):
        where = f"edits[{n}]"
        op = e["op"]
        stops = traj.num_segments
        if op == "drag_stop":
            i = _index(e, "stop", where, 0, stops - 1)
            d = torch.tensor(_point(e, "delta", where), dtype=traj.q.dtype)
            _inside(scene, traj.q[traj.keyframes[i], 0:2] + d, f"{where}.delta")
            traj = drag_stop(traj, i, d)
        elif op == "drag_waypoint":
            inner = [j for j in range(1, traj.num_waypoints) if j not in traj.keyframes]
            j = _index(e, "index", where, 1, traj.num_waypoints - 1)
            if j not in inner:
                raise EditError(f"{where}.index", f"waypoint {j} is a stop; drag it with drag_stop")
            d = torch.tensor(_point(e, "delta", where), dtype=traj.q.dtype)
            _inside(scene, traj.q[j, 0:2] + d, f"{where}.delta")
            traj = drag_waypoint(traj, j, d)
        elif op == "insert_stop":
            after = _index(e, "after", where, -1, stops - 1)
            x, y = _point(e, "at", where)
            _inside(scene, (x, y), f"{where}.at")
            # The new stop keeps the arm and gripper of the stop it follows: the person places
            # where the base stops; the arm posture is not something they draw.
            prev = traj.q[traj.keyframes[after]] if after >= 0 else traj.q[0]
            config = prev.detach().clone()
            config[0], config[1] = x, y
            traj = insert_stop(traj, after, config[None])
        else:
            i = _index(e, "stop", where, 0, stops - 1)
            traj = delete_stop(traj, i)
    return traj
