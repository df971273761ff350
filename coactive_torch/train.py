"""``python -m coactive_torch.train``.

Co-active training (Hydra; see ``coactive_torch/conf/config.yaml``).

Examples::

    python -m coactive_torch.train                         # co-active defaults
    python -m coactive_torch.train +exp=ablation_nolang    # an experiment from
    coactive_torch/conf/exp/ python -m coactive_torch.train feedback=boolean seed=3 # swap one part
    python -m coactive_torch.train resume=true             # continue from the last checkpoint
    python -m coactive_torch.train +exp=replay replay.store=lab.sqlite  # learn from a store

The run directory (Hydra's output dir) receives ``tb/`` (TensorBoard event files, with the
run's hparams and final metrics for the HParams tab: :func:`run_hparams`) and
``result.json``; checkpoints go to ``checkpoint_dir`` (``checkpoints/NAME/seedN-DIGEST``). The
last line on stdout is one JSON object with the final test metrics, ``checkpoint`` and
``run_dir``.
"""

from __future__ import annotations

import contextlib
import json
import math
import sys
import time
from pathlib import Path

import hydra
import torch
from hydra.utils import instantiate
from omegaconf import DictConfig, OmegaConf

from coactive_torch.atomic_io import atomic_write_json
from coactive_torch.config_schema import HydraApp, TrainConfig, check_config
from coactive_torch.errors import CheckpointError, DataError
from coactive_torch.feedback.store.database import StoreError
from coactive_torch.gc_tuning import tuned_collector
from coactive_torch.learning.evaluate import METRIC_KEYS
from coactive_torch.world.paths import CONF_DIR as PACKAGED_CONF_DIR

CONF_DIR = str(PACKAGED_CONF_DIR)
APP = HydraApp()

HPARAM_KEYS: tuple[tuple[str, str], ...] = (
    ("name", "name"),
    ("seed", "seed"),
    ("feedback.user", "feedback.user._target_"),
    ("feedback.noise.fraction", "feedback.noise.fraction"),
    ("feedback.noise.adversarial", "feedback.noise.adversarial"),
    ("persona", "persona.name"),
    ("attribution.mode", "attribution.mode"),
    ("learning.mode", "learning.mode"),
    ("learning.batch_size", "learning.batch_size"),
    ("learning.lr_lang", "learning.lr_lang"),
    ("learning.lr_plan", "learning.lr_plan"),
    ("learning.update_lang", "learning.update_lang"),
    ("learning.update_plan", "learning.update_plan"),
    ("learning.average", "learning.average"),
    ("learning.k", "learning.k"),
    ("planner.k", "planner.k"),
    ("train.passes", "train.passes"),
)
"""TensorBoard hparam name → its dotted path in the resolved config (the knobs the study varies)."""


def run_hparams(resolved: dict) -> dict[str, object]:
    """The hparams a run logs for TensorBoard's HParams tab, read from its resolved config.

    Every run logs the same names (a missing entry is ``None``), because the HParams tab
    takes its list of hparams from one run's experiment summary. The feedback user is its
    class name (``CoactiveUser``), not the full ``_target_`` path.
    """
    out: dict[str, object] = {}
    for name, path in HPARAM_KEYS:
        value: object = resolved
        for part in path.split("."):
            value = value.get(part) if isinstance(value, dict) else None
        if path.endswith("._target_") and isinstance(value, str):
            value = value.rsplit(".", 1)[-1]
        out[name] = value
    return out


def run_metrics(final: dict, *, corrections: int, regret: float) -> dict[str, float]:
    """The scalars the HParams tab compares runs by: final test metrics, corrections, regret."""
    return {
        **{f"final/{k}": float(final[k]) for k in METRIC_KEYS},
        "final/corrections": float(corrections),
        "final/regret": float(regret),
    }


def run_training(
    cfg: DictConfig,
    run_dir: str | Path,
    *,
    dataset=None,
    share_data: bool = False,
    source: str = "<config>",
) -> dict:
    """Train as configured; returns the result record (also written to ``run_dir/result.json``).

    Before any work the config is checked (keys, types, ranges: ``config_schema``), the run
    and checkpoint folders must be writable, and the checkpoint folder must hold no other
    run's checkpoints (``learning.checkpoint_dir``).

    Args:
        cfg: The composed config (``coactive_torch/conf/config.yaml`` plus overrides).
        run_dir: Where TensorBoard logs and ``result.json`` go.
        dataset: An already loaded dataset to reuse (its planning caches are θ-independent);
            default: load the one the config names. A reused dataset is not closed.
        share_data: Load through the process-wide dataset cache (sweeps: later runs in the
            same worker process reuse the planning caches of earlier ones).
        source: Where ``cfg`` came from, for error messages.

    Raises:
        DataError: a bad config value or dataset (e.g. an empty test split).
        CheckpointError: a checkpoint folder problem, a resume that does not fit, or a
            checkpoint write that failed (the last good checkpoint is intact).
    """
    from coactive_torch.learning.checkpoint_dir import claim_checkpoint_dir, ensure_writable
    from coactive_torch.learning.factory import build, load_data
    from coactive_torch.learning.loop import LoopConfig, Trainer

    t0 = time.perf_counter()
    torch.set_num_threads(1)
    check_config(cfg, TrainConfig, source=source)
    resolved = OmegaConf.to_container(cfg, resolve=True)
    run_dir = Path(run_dir)
    ensure_writable(run_dir, what="run directory")
    ckpt_dir = Path(resolved["checkpoint_dir"])
    resume_from = claim_checkpoint_dir(ckpt_dir, resolved, resume=bool(resolved["resume"]))
    owns_dataset = dataset is None and not share_data
    if dataset is None:
        dataset = load_data(resolved, shared=share_data)
    try:
        run = build(
            resolved, dataset, trusted_targets=resolved.get("trusted_targets") or (), source=source
        )
        _check_splits(dataset, resolved)
    except BaseException:
        if owns_dataset:
            dataset.close()
        raise
    t = resolved["train"]
    loop_cfg = LoopConfig(
        passes=int(t["passes"]),
        eval_every=int(t["eval_every"]),
        checkpoint_every=int(t["checkpoint_every"]),
        image_every=int(t["image_every"]),
        train_limit=t["train_limit"],
        test_limit=t["test_limit"],
        progress=bool(t["progress"]),
        stop_after=t["stop_after"],
    )
    meta = {"config": resolved, "name": resolved["name"]}
    if resolved.get("replay") is not None:
        return _replay_run(run, resolved, run_dir, ckpt_dir, meta, owns_dataset, t0)
    # A resumed run writes a fresh run directory; its TensorBoard curves continue at the resumed
    # step.
    logger = instantiate(resolved["logger"], log_dir=run_dir / "tb")
    trainer = None
    try:
        trainer = Trainer(
            learner=run.learner,
            user=run.user,
            dataset=dataset,
            theta_star=run.theta_star,
            oracle=run.oracle,
            config=loop_cfg,
            seed=int(resolved["seed"]),
            logger=logger,
            checkpoint_dir=ckpt_dir,
            meta=meta,
        )
        if resume_from is not None:
            trainer.resume(resume_from)
        final = trainer.run()
        # Only a finished schedule's metrics are final (a stopped run is compared after its resume).
        if trainer.state.step >= len(trainer.order):
            logger.hparams(
                run_hparams(resolved),
                run_metrics(
                    final,
                    corrections=trainer.state.corrections,
                    regret=trainer.state.regret.average,
                ),
                step=trainer.state.step,
            )
    except (OSError, CheckpointError) as exc:
        _record_failure(run_dir, resolved, trainer, exc)
        if isinstance(exc, CheckpointError):
            raise
        raise CheckpointError(
            f"the run stopped at step {trainer.state.step if trainer else 0}: a write failed "
            f"({exc.strerror or exc}: {exc.filename or ''}); the last good checkpoint is "
            f"{trainer.last_checkpoint if trainer else None}"
        ) from None
    finally:
        logger.close()
        if owns_dataset:
            dataset.close()
    result = {k: final[k] for k in METRIC_KEYS}
    result.update(
        {
            "checkpoint": str(trainer.last_checkpoint),
            "run_dir": str(run_dir),
            "name": resolved["name"],
            "seed": int(resolved["seed"]),
            "steps": trainer.state.step,
            "corrections": trainer.state.corrections,
            "regret": trainer.state.regret.average,
            # Of the corrections F decomposed, the fraction it blamed the faulty module(s) for
            # (null without any); the confusion matrix is counts[fault][blamed].
            "attribution_accuracy": _finite_or_none(trainer.state.attribution.accuracy),
            "attribution_confusion": trainer.state.attribution.state_dict(),
            # The same over the corrections on items tagged ambiguous (a close same-category
            # twin: data.ambiguity), where either module's fault explains the correction.
            "attribution_accuracy_ambiguous": _finite_or_none(
                trainer.state.attribution_ambiguous.accuracy
            ),
            "attribution_confusion_ambiguous": trainer.state.attribution_ambiguous.state_dict(),
            "history": trainer.state.history,
            "wall_s": time.perf_counter()
            - t0,  # how long the run took (not a result: never compared)
        }
    )
    atomic_write_json(run_dir / "result.json", result)
    return result


def _finite_or_none(x: float) -> float | None:
    return x if math.isfinite(x) else None


def _replay_run(run, resolved, run_dir, ckpt_dir, meta, owns_dataset, t0) -> dict:
    """``+exp=replay``: the stored corrections are the user (``learning.replay_run``)."""
    from coactive_torch.learning.replay_run import replay_training

    logger = instantiate(resolved["logger"], log_dir=run_dir / "tb")
    try:
        result = replay_training(
            run=run, resolved=resolved, checkpoint_dir=ckpt_dir, logger=logger, meta=meta
        )
    finally:
        logger.close()
        if owns_dataset:
            run.dataset.close()
    result.update({"run_dir": str(run_dir), "wall_s": time.perf_counter() - t0})
    atomic_write_json(run_dir / "result.json", result)
    return result


def _check_splits(dataset, resolved: dict) -> None:
    """Refuse a run with nothing to train or evaluate on (its metrics would be NaN)."""
    files = resolved["data"].get("instruction_files") or "the shipped instructions"
    for split in ("train", "test"):
        if not dataset.split(split):
            raise DataError(
                str(files),
                "split",
                f"no {split} instructions: a run needs both a train and a test split",
            )


def _record_failure(run_dir: Path, resolved: dict, trainer, exc: BaseException) -> None:
    """Write what is known of a run that a failed write ended into ``result.json``, if possible."""
    record = {
        "error": str(exc),
        "name": resolved["name"],
        "seed": int(resolved["seed"]),
        "steps": trainer.state.step if trainer else 0,
        "checkpoint": str(trainer.last_checkpoint) if trainer else None,
    }
    # The disk that failed the checkpoint may fail this too; the error still reaches the user.
    with contextlib.suppress(OSError):
        atomic_write_json(run_dir / "result.json", record)


@hydra.main(version_base="1.3", config_path=CONF_DIR, config_name="config")
def _hydra_main(cfg: DictConfig) -> None:
    APP.started()
    from hydra.core.hydra_config import HydraConfig

    hc = HydraConfig.get()
    run_dir = hc.runtime.output_dir
    try:
        # In a multirun, jobs sharing a worker process share the dataset and its planning caches
        # (and leave them frozen for the next job: see tuned_collector).
        multirun = hc.mode.name == "MULTIRUN"
        with tuned_collector(stay_frozen=multirun):
            result = run_training(cfg, run_dir, share_data=multirun, source="<command line>")
    except (DataError, CheckpointError, StoreError) as exc:
        print(f"error: {exc}", file=sys.stderr)
        sys.exit(2)
    summary = {k: v for k, v in result.items() if k != "history"}
    print(json.dumps(summary))


def main() -> None:
    """Console entry point."""
    APP.run(_hydra_main)


if __name__ == "__main__":
    main()
