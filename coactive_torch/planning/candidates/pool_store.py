"""Candidate pools on disk, shared by every process that plans in the same scenes.

A candidate pool (:class:`~.candidates.CandidateSet`) is a function of its cache key
(generation settings including the planner seed, action, start rounded to 10 µm / 10 µrad,
symbolic state, exemptions), the scene and the planning code: every OMPL seed is derived
from that key (``ompl.common.stable_seed``), never from a process's history. So a pool one
process generated can be read by another instead of being generated again. A sweep's
parallel workers each plan every seed's default-θ pools (≈ 17 s of CPU per seed and worker
in the study); with a shared store each is generated once.

A pool is generated from the rounded start of its key (see
``TrajectoryPlanner.candidates``), so it is the same whichever process or requester asked
first, and reading it from the store gives what generating it would (every solve ends on
its iteration budget; the wall-clock cap is a safety net that warns if it fires).

Files are named by a SHA-256 of (format, code digest, scene digest, key). The code digest
covers every file of the package (code and assets, read when this module is imported) and
the versions of torch, numpy, OMPL, pybullet and pytorch-kinematics, so a change to the
code, the robot model, a library or a scene never reads an old pool. Each file also holds
its canonical key, compared on load. Writes go to a temporary file renamed into place: a
reader never sees half a file, and of two workers writing one pool the last one wins.
An unreadable or mismatching file is a miss, regenerated and replaced. A file is the
SHA-256 of its payload (64 hex digits and a newline) followed by the payload, a
``torch.save`` of tensors and plain values loaded with ``weights_only=True`` (no pickled
objects); a file whose payload fails its digest, or whose tensors are not finite or do not
fit together, is a miss too, never used. (The digest finds damage and careless edits; it is
no signature: a store is shared only between runs that trust each other.)
"""

from __future__ import annotations

import dataclasses
import hashlib
import importlib.metadata
import io
import json
import logging
import os
from pathlib import Path
from typing import Any

import numpy as np
import torch

from coactive_torch.atomic_io import atomic_write
from coactive_torch.planning.candidates.candidate_set import CandidateInfo, CandidateSet
from coactive_torch.planning.goals.resolve import GoalOption, SegmentGoal
from coactive_torch.world.domain import Action

STORE_FORMAT = 2
"""Bumped when the file layout changes (2: a content digest heads each file)."""
_PACKAGE = Path(__file__).resolve().parents[2]
_LIBRARIES = ("torch", "numpy", "ompl", "pybullet", "pytorch-kinematics")
"""Distributions whose versions enter the code digest."""

log = logging.getLogger(__name__)


def canonical(value: Any) -> Any:
    """``value`` as JSON-ready data that is equal across processes (sets sorted, floats exact).

    Raises:
        TypeError: for a type a cache key should not contain.
    """
    if isinstance(value, (frozenset, set)):
        # Sorted by their JSON text: str hashing (set order) differs between processes.
        return {
            "set": sorted(
                (canonical(v) for v in value), key=lambda v: json.dumps(v, sort_keys=True)
            )
        }
    if isinstance(value, (tuple, list)):
        return [canonical(v) for v in value]
    if isinstance(value, dict):
        return {
            "dict": sorted(
                ([canonical(k), canonical(v)] for k, v in value.items()),
                key=lambda kv: json.dumps(kv, sort_keys=True),
            )
        }
    if isinstance(value, (bool, np.bool_)):
        return bool(value)
    if isinstance(value, (int, np.integer)):
        return int(value)
    if isinstance(value, (float, np.floating)):
        return {
            "f": (float(value) + 0.0).hex()
        }  # + 0.0: -0.0 and 0.0 are one dict key, so one file
    if value is None or isinstance(value, str):
        return value
    if isinstance(value, Action):
        return str(value)
    if isinstance(value, np.ndarray):
        return {"a": [str(value.dtype), list(value.shape), [float(v).hex() for v in value.ravel()]]}
    raise TypeError(f"cannot put a {type(value).__name__} into a pool-store key: {value!r}")


def _library_version(name: str) -> str:
    try:
        return importlib.metadata.version(name)
    except importlib.metadata.PackageNotFoundError:
        return "?"


_CODE_SUFFIXES = (".py", ".urdf")
"""What the code digest reads.

The package's code and robot model (scenes enter by content, configs through each pool's key).
"""


def _code_digest() -> str:
    h = hashlib.sha256()
    for f in sorted(_PACKAGE.rglob("*")):
        if f.is_file() and f.suffix in _CODE_SUFFIXES and "__pycache__" not in f.parts:
            h.update(str(f.relative_to(_PACKAGE)).encode())
            h.update(f.read_bytes())
    for name in _LIBRARIES:
        h.update(f"{name}=={_library_version(name)}".encode())
    return h.hexdigest()


_CODE_DIGEST = _code_digest()
"""Read at import, so a worker files pools under the code it runs, even if files change later."""


def code_digest() -> str:
    """SHA-256 of the package's files (code and assets) and the libraries' versions, as imported."""
    return _CODE_DIGEST


def scene_digest(scene) -> str:
    """SHA-256 of a scene's content (everything but the file it came from)."""
    data = dataclasses.asdict(scene)
    data.pop("source", None)
    return hashlib.sha256(json.dumps(canonical(data), sort_keys=True).encode()).hexdigest()


def _array(a: np.ndarray) -> torch.Tensor:
    return torch.from_numpy(np.array(a, copy=True))


def _encode_goal(goal: SegmentGoal) -> dict:
    return {
        "action": [goal.action.name, list(goal.action.args)],
        "stay": bool(goal.stay),
        "options": [
            {
                "base": _array(o.base),
                "face": o.face,
                "arms": [_array(a) for a in o.arms],
                "reached": bool(o.reached),
            }
            for o in goal.options
        ],
        "focus": None if goal.focus is None else _array(goal.focus),
        "target_point": _array(goal.target_point),
        "exempt": sorted(goal.exempt),
        "holding": bool(goal.holding),
        "held": goal.held,
        "grip_travel": float(goal.grip_travel),
        "grip_final": float(goal.grip_final),
        "pour": bool(goal.pour),
        "fallback": bool(goal.fallback),
        "reason": goal.reason,
    }


def _decode_goal(d: dict) -> SegmentGoal:
    options = tuple(
        GoalOption(o["base"].numpy(), o["face"], tuple(a.numpy() for a in o["arms"]), o["reached"])
        for o in d["options"]
    )
    return SegmentGoal(
        action=Action(d["action"][0], tuple(d["action"][1])),
        stay=d["stay"],
        options=options,
        focus=None if d["focus"] is None else d["focus"].numpy(),
        target_point=d["target_point"].numpy(),
        exempt=frozenset(d["exempt"]),
        holding=d["holding"],
        held=d["held"],
        grip_travel=d["grip_travel"],
        grip_final=d["grip_final"],
        pour=d["pour"],
        fallback=d["fallback"],
        reason=d["reason"],
    )


class PoolStore:
    """A directory of candidate pools (see module doc).

    Args:
        root: The directory (created on first write).
    """

    def __init__(self, root: str | os.PathLike) -> None:
        self.root = Path(root).expanduser()
        self.hits = 0
        self.misses = 0
        self._scenes: dict[int, tuple[object, str]] = {}
        self._write_failed = False

    def __repr__(self) -> str:
        return f"PoolStore({str(self.root)!r})"

    def _scene_digest(self, scene) -> str:
        cached = self._scenes.get(id(scene))
        if cached is None or cached[0] is not scene:  # the id of a collected scene can be reused
            cached = (scene, scene_digest(scene))
            self._scenes[id(scene)] = cached
        return cached[1]

    def _locate(self, scene, key: tuple) -> tuple[Path, str]:
        text = json.dumps(canonical(key), sort_keys=True)
        name = hashlib.sha256(
            f"{STORE_FORMAT}\n{code_digest()}\n{self._scene_digest(scene)}\n{text}".encode()
        ).hexdigest()
        return self.root / scene.id / name[:2] / f"{name}.pt", text

    def get(self, scene, key: tuple) -> CandidateSet | None:
        """The stored pool of ``key`` in ``scene``, or ``None`` (absent or unreadable)."""
        path, text = self._locate(scene, key)
        try:
            data = path.read_bytes()
        except FileNotFoundError:
            self.misses += 1
            return None
        except OSError as exc:
            return self._miss(path, f"unreadable ({exc})")
        digest, payload = data[:64], data[65:]
        if data[64:65] != b"\n" or hashlib.sha256(payload).hexdigest().encode() != digest:
            return self._miss(path, "its content does not match its digest")
        try:
            d = torch.load(io.BytesIO(payload), weights_only=True)
        except Exception as exc:  # any unreadable file is a miss, regenerated
            return self._miss(path, f"unreadable ({type(exc).__name__}: {exc})")
        if not isinstance(d, dict) or d.get("format") != STORE_FORMAT or d.get("key") != text:
            return self._miss(path, "written for another key or format")
        try:
            info = tuple(CandidateInfo(*row) for row in d["info"])
            pool = CandidateSet(
                _decode_goal(d["goal"]),
                d["q"],
                info,
                d["reached"],
                d["generation_ms"],
                features=d["features"],
            )
        except Exception as exc:  # a malformed record is a miss like any unreadable file
            return self._miss(path, f"malformed ({type(exc).__name__}: {exc})")
        try:
            problem = _implausible(pool)
        except Exception as exc:  # e.g. a non-tensor where a tensor belongs
            problem = f"malformed ({type(exc).__name__}: {exc})"
        if problem:
            return self._miss(path, problem)
        self.hits += 1
        return pool

    def _miss(self, path: Path, why: str) -> None:
        log.warning("pool store: ignoring %s (%s)", path, why)
        self.misses += 1

    def put(self, scene, key: tuple, pool: CandidateSet) -> None:
        """Store ``pool`` under ``key`` (atomically).

        A failing write disables writing, with a warning.

        ``torch.save`` reports a full disk as ``RuntimeError``, so any exception counts as a failed
        write.
        """
        if self._write_failed:
            return
        path, text = self._locate(scene, key)
        record = {
            "format": STORE_FORMAT,
            "key": text,
            "goal": _encode_goal(pool.goal),
            "q": pool.q,
            "reached": pool.reached,
            "features": pool.features,
            "generation_ms": float(pool.generation_ms),
            "info": [
                [
                    int(i.option),
                    i.face,
                    i.base_planner,
                    i.arm_planner,
                    int(i.seed),
                    bool(i.reached),
                    i.note,
                ]
                for i in pool.info
            ],
        }
        try:
            buf = io.BytesIO()
            torch.save(record, buf)
            payload = buf.getvalue()
            framed = hashlib.sha256(payload).hexdigest().encode() + b"\n" + payload
            atomic_write(path, lambda f: f.write(framed), durable=False)
        except Exception as exc:  # a cache write must never end a run
            self._write_failed = True
            log.warning(
                "pool store: cannot write under %s (%s); planning goes on without storing pools",
                self.root,
                exc,
            )


def _implausible(pool: CandidateSet) -> str:
    """What makes a stored pool unusable ("" if nothing): non-finite values, mismatched sizes."""
    q, features = pool.q, pool.features
    n = q.shape[0] if isinstance(q, torch.Tensor) and q.dim() == 3 else -1
    if n < 1:
        return f"q is not a (K, T, 9) tensor of candidates: {getattr(q, 'shape', q)!r}"
    if features is not None and (features.dim() != 2 or features.shape[0] != n):
        return f"shapes do not fit: q {tuple(q.shape)}, features {tuple(features.shape)}"
    if len(pool.info) != n or pool.reached.shape[0] != n:
        return f"{n} candidates but {len(pool.info)} infos and {pool.reached.shape[0]} flags"
    if not bool(torch.isfinite(q).all()) or (
        features is not None and not bool(torch.isfinite(features).all())
    ):
        return "it holds NaN or inf"
    return ""


__all__ = ["STORE_FORMAT", "PoolStore", "canonical", "code_digest", "scene_digest"]
