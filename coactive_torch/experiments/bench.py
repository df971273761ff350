"""Seconds per training run: one whole run of a variant, cold, in a fresh process on one core.

A run's time in a study depends on what its worker ran before (scene contexts, candidate
pools and groundings it can reuse) and on the other worker sharing the machine; this
measures the run alone: a new ``python -m coactive_torch.train`` process pinned to one CPU
core (where the OS allows), no pool store, every cache empty. ``run_s`` is the training
run itself (``result.json``'s ``wall_s``: loading the data, training, evaluating,
checkpoints); ``process_s`` adds the interpreter start and the imports.
"""

from __future__ import annotations

import contextlib
import json
import os
import statistics
import subprocess
import sys
import tempfile
import time
from pathlib import Path


def _one_core() -> None:
    if hasattr(os, "sched_setaffinity"):
        with contextlib.suppress(OSError):
            os.sched_setaffinity(0, {min(os.sched_getaffinity(0))})


def bench_run(
    *, variant: str = "coactive", seed: int = 0, repeats: int = 1, overrides: tuple[str, ...] = ()
) -> dict:
    """Time ``repeats`` fresh runs of ``+exp=variant seed=seed``; returns the figures (seconds).

    Raises:
        RuntimeError: if a run fails (its stderr's tail in the message).
    """
    runs, procs = [], []
    for _ in range(max(1, repeats)):
        with tempfile.TemporaryDirectory(prefix="bench_run_") as tmp:
            cmd = [
                sys.executable,
                "-m",
                "coactive_torch.train",
                f"+exp={variant}",
                f"seed={seed}",
                "train.progress=false",
                "train.image_every=0",
                f"checkpoint_dir={tmp}/checkpoints",
                f"hydra.run.dir={tmp}/run",
                *overrides,
            ]
            t0 = time.perf_counter()
            res = subprocess.run(
                cmd,
                capture_output=True,
                text=True,
                preexec_fn=_one_core,
                env={**os.environ, "OMP_NUM_THREADS": "1"},
            )
            procs.append(time.perf_counter() - t0)
            if res.returncode != 0:
                raise RuntimeError(f"{' '.join(cmd)} failed:\n{res.stderr[-2000:]}")
            runs.append(
                float(json.loads((Path(tmp) / "run" / "result.json").read_text())["wall_s"])
            )
    return {
        "variant": variant,
        "seed": seed,
        "repeats": len(runs),
        "run_s": [round(r, 2) for r in runs],
        "process_s": [round(p, 2) for p in procs],
        "median_run_s": round(statistics.median(runs), 2),
    }
