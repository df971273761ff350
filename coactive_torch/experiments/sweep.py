"""Running the study's runs as one Hydra multirun (joblib locally, submitit on a cluster)."""

from __future__ import annotations

import subprocess
import sys
from collections.abc import Sequence
from pathlib import Path

from coactive_torch.experiments.variants import sweep_order

LAUNCHERS = ("joblib", "submitit_local", "slurm", "basic")
POOL_STORE = "pool_store"
"""The study folder's shared candidate-pool directory (emptied before and after a study)."""


def sweep_command(
    *,
    variants: Sequence[str],
    seeds: Sequence[int],
    out: Path,
    jobs: int,
    launcher: str = "joblib",
    extra: Sequence[str] = (),
    pool_store: Path | None = None,
) -> list[str]:
    """The ``python -m coactive_torch.train --multirun ...`` command line of a study.

    Args:
        variants: Experiment names (``coactive_torch/conf/exp/NAME.yaml``).
        seeds: Seeds per variant.
        out: Study folder: runs go to ``out/runs/NAME_seedN``, checkpoints to ``out/checkpoints``;
            the runs share candidate pools through ``out/pool_store`` (see ``planning.pool_store``).
        jobs: Parallel jobs (joblib) .
        launcher: ``joblib`` (local, parallel), ``submitit_local`` (local processes through
            submitit), ``slurm`` (``coactive_torch/conf/hydra/launcher/slurm.yaml``) or ``basic``
            (sequential).
        extra: More overrides (e.g. smaller sizes for a quick check).
        pool_store: The candidate-pool directory (default ``out/pool_store``).
    """
    if launcher not in LAUNCHERS:
        raise ValueError(f"launcher must be one of {LAUNCHERS}, got {launcher!r}")
    out = Path(out).resolve()
    cmd = [
        sys.executable,
        "-m",
        "coactive_torch.train",
        "--multirun",
        # Seed first: Hydra's sweep is the product of the overrides in their order, so a seed's
        # runs are consecutive (in ``sweep_order``), one joblib batch below.
        f"seed={','.join(str(s) for s in seeds)}",
        f"+exp={','.join(sweep_order(variants))}",
        f"hydra.sweep.dir={out / 'runs'}",
        "hydra.sweep.subdir=${name}_seed${seed}",
        f"checkpoint_dir={out / 'checkpoints'}/${{name}}/seed${{seed}}",
        "train.progress=false",
        # Pools are a function of (code, scene, planner seed, key): a pool one worker generated
        # is read, not generated again, by every other run of the study (results are unchanged).
        f"planner.pool_store={Path(pool_store).resolve() if pool_store else out / POOL_STORE}",
    ]
    # The study reads metrics, not pictures: no TensorBoard images of corrections (~0.25 s
    # each to render) unless an override asks for them.
    if not any(o.startswith("train.image_every=") for o in extra):
        cmd.append("train.image_every=0")
    if launcher == "joblib":
        # One batch per seed: a worker runs all of a seed's variants one after another, so its
        # process-wide memos serve the variants that repeat each other (``sweep_order``). The
        # batches are of equal size; with fewer seeds than a multiple of ``jobs`` a worker idles
        # at the end for up to one seed's runs.
        # joblib first dispatches a ``pre_dispatch``-long slice of the jobs, cut into ``n_jobs``
        # batches: its default (2 × n_jobs jobs) would split the first seed between the workers
        # and shift every later batch off the seed boundaries. One seed per worker in that slice
        # keeps them aligned (and the last seed whole when the seeds are a multiple of ``jobs``).
        cmd += [
            "hydra/launcher=joblib",
            f"hydra.launcher.n_jobs={jobs}",
            f"hydra.launcher.batch_size={len(variants)}",
            f"hydra.launcher.pre_dispatch={jobs * len(variants)}",
        ]
    elif launcher == "submitit_local":
        cmd += [
            "hydra/launcher=submitit_local",
            "hydra.launcher.tasks_per_node=1",
            "hydra.launcher.timeout_min=120",
        ]
    elif launcher == "slurm":
        cmd += ["hydra/launcher=slurm"]
    return cmd + list(extra)


def run_sweep(cmd: Sequence[str], log: Path) -> int:
    """Run the sweep, teeing its output to ``log``; returns the exit code."""
    log.parent.mkdir(parents=True, exist_ok=True)
    with open(log, "w") as f:
        proc = subprocess.run(list(cmd), stdout=f, stderr=subprocess.STDOUT, text=True)
    return proc.returncode
