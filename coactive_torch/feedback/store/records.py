"""What the feedback store holds, as plain records, and trajectories as JSON.

A trajectory is stored as its waypoints (float lists), its stops and its dtype: a float32 or
float64 value becomes a Python float exactly and comes back bit for bit, so a stored
trajectory equals the one the person saw.
"""

from __future__ import annotations

import math
from dataclasses import dataclass
from typing import Any

import torch

from coactive_torch.world.trajectory import Trajectory

DTYPES: dict[str, torch.dtype] = {"float32": torch.float32, "float64": torch.float64}


def trajectory_to_json(trajectory: Trajectory) -> dict[str, Any]:
    """``{"q": [[...], ...], "keyframes": [...], "dtype": "float32"}``: exact, JSON-safe."""
    q = trajectory.q.detach()
    name = str(q.dtype).removeprefix("torch.")
    if name not in DTYPES:
        raise ValueError(f"trajectory dtype {name} cannot be stored (float32 or float64)")
    return {"q": q.tolist(), "keyframes": list(trajectory.keyframes), "dtype": name}


def trajectory_from_json(data: dict[str, Any], *, where: str = "trajectory") -> Trajectory:
    """The :class:`Trajectory` :func:`trajectory_to_json` wrote.

    Raises:
        ValueError: naming ``where`` for anything that is not a stored trajectory.
    """
    if not isinstance(data, dict) or set(data) != {"q", "keyframes", "dtype"}:
        raise ValueError(f"{where}: expected an object with q, keyframes and dtype")
    dtype = DTYPES.get(data["dtype"])
    if dtype is None:
        raise ValueError(f"{where}.dtype: expected one of {sorted(DTYPES)}, got {data['dtype']!r}")
    q = data["q"]
    if not isinstance(q, list) or not all(isinstance(row, list) for row in q):
        raise ValueError(f"{where}.q: expected a list of waypoint lists")
    if not all(
        isinstance(v, int | float) and not isinstance(v, bool) and math.isfinite(v)
        for row in q
        for v in row
    ):
        raise ValueError(f"{where}.q: every coordinate must be a finite number")
    try:
        return Trajectory(torch.tensor(q, dtype=dtype), tuple(data["keyframes"]))
    except (TypeError, ValueError, RuntimeError) as exc:
        raise ValueError(f"{where}: {exc}") from None


@dataclass(frozen=True)
class ShownRecord:
    """A trajectory the robot showed a person.

    Attributes:
        id: The interaction's id (the page and the API name it by this).
        scene: Scene id.
        text: The instruction as typed.
        task_id: The :class:`~coactive_torch.data.instructions.Task` id the learner was given.
        sequence: The grounded sequence y_lang, as action strings.
        trajectory: y_N (:func:`trajectory_to_json`).
        theta_version: Corrections the learner had learned from when it showed this.
        created: Unix time.
    """

    id: str
    scene: str
    text: str
    task_id: str
    sequence: list[str]
    trajectory: dict[str, Any]
    theta_version: int
    created: float


@dataclass(frozen=True)
class CorrectionRecord:
    """A person's correction of one shown trajectory, and what the learner made of it.

    Attributes:
        interaction: The :class:`ShownRecord` id corrected.
        edits: The edits as the person made them (the API's JSON form).
        corrected: ȳ_N, the shown trajectory with the edits applied.
        decomposition: F's reading (weights per module, ȳ_lang, consistency, ...).
        update: What the update did (``applied``, step norms per module).
        theta_version: The learner's θ version after this correction (one more than before).
        created: Unix time.
    """

    interaction: str
    edits: list[dict[str, Any]]
    corrected: dict[str, Any]
    decomposition: dict[str, Any]
    update: dict[str, Any]
    theta_version: int
    created: float


@dataclass(frozen=True)
class AcceptRecord:
    """A person accepted a shown trajectory as it was.

    Attributes:
        interaction: The :class:`ShownRecord` id accepted.
        theta_version: The learner's θ version when it was accepted.
        created: Unix time.
    """

    interaction: str
    theta_version: int
    created: float


@dataclass(frozen=True)
class Event:
    """One stored event, in the store's order.

    Attributes:
        number: The event's position in the store (1, 2, ...; one order across all tables).
        record: What happened.
    """

    number: int
    record: ShownRecord | CorrectionRecord | AcceptRecord

    @property
    def kind(self) -> str:
        """``shown``, ``correction`` or ``accept``."""
        return {ShownRecord: "shown", CorrectionRecord: "correction", AcceptRecord: "accept"}[
            type(self.record)
        ]
