"""``python -m coactive_torch.eval checkpoint=PATH [split=test]``: evaluate a checkpoint.

Rebuilds every module from the checkpoint's saved config (the recipe), loads its state
dicts, checks the dataset fingerprint, and prints as its last line one JSON object
with the metric keys training reports (``ied``, ``ied_raw``, ``end_m``, ``end_success``,
``ndcg@1``, ``ndcg@3``). A missing or corrupt checkpoint is a clear error, exit code 2.

``data.scenes_dir=DIR data.instruction_files=[FILE, ...]`` evaluates on other data: its
``split`` instructions (``test`` by default) in those files. The JSON then names the evaluated
data's fingerprint beside the one the checkpoint was trained on (``training_dataset_fingerprint``),
which is reported, not enforced: the data differ on purpose.
"""

from __future__ import annotations

import json
import sys
from collections.abc import Mapping, Sequence
from pathlib import Path
from typing import Any

import hydra
import torch
from omegaconf import DictConfig, OmegaConf

from coactive_torch.config_schema import EvalConfig, HydraApp, check_config, checkpoint_config
from coactive_torch.errors import CheckpointError, DataError
from coactive_torch.learning.evaluate import METRIC_KEYS
from coactive_torch.world.paths import CONF_DIR as PACKAGED_CONF_DIR

CONF_DIR = str(PACKAGED_CONF_DIR)
APP = HydraApp()


def evaluate_checkpoint(
    path: str | Path,
    split: str = "test",
    limit: int | None = None,
    *,
    trusted_targets: Sequence[str] = (),
    data: Mapping[str, Any] | None = None,
) -> dict:
    """Metrics of the checkpoint at ``path`` on ``split``.

    The checkpoint's config is data: it is checked against the training schema (keys, types,
    ranges) and every ``_target_`` in it against the allow-list before anything is built
    (``learning.targets``); its own ``trusted_targets`` are ignored.

    Args:
        path: A ``step_*.pt``/``.json`` file or a checkpoint directory (its latest).
        split: ``train`` or ``test``.
        limit: Evaluate the first N instructions (None: as the training run did; all of other
            data).
        trusted_targets: ``_target_`` names of the caller's own classes the config may build.
        data: ``{"scenes_dir": ..., "instruction_files": [...]}`` to evaluate on other data
            (``None`` values: the checkpoint's own). With other data the checkpoint's dataset
            fingerprint is reported, not enforced.

    Raises:
        CheckpointError: a missing, corrupt or foreign checkpoint.
        DataError: a bad argument, or a checkpoint config that is not a valid training config.
    """
    from coactive_torch.learning.checkpoint import load_checkpoint, restore
    from coactive_torch.learning.evaluate import evaluate
    from coactive_torch.learning.factory import build, load_data

    torch.set_num_threads(1)
    if split not in ("train", "test"):
        raise DataError("<command line>", "split", f"expected 'train' or 'test', got {split!r}")
    ck = load_checkpoint(path)
    meta_file = str(ck.path.with_suffix(".json"))
    cfg = checkpoint_config(ck.meta, source=meta_file, trusted_targets=trusted_targets)
    other_data = {k: v for k, v in (data or {}).items() if v is not None}
    if other_data:
        cfg = {**cfg, "data": {**cfg.get("data", {}), **other_data}}
    dataset = load_data(cfg)
    trained_on = ck.meta.get("dataset_fingerprint")
    try:
        fp = dataset.fingerprint()
        if not other_data and trained_on != fp:
            raise CheckpointError(
                f"{ck.path}: saved for a different dataset (fingerprint "
                f"{str(trained_on)[:12]}… ≠ {fp[:12]}…; to evaluate on other data on purpose, "
                "name it with data.scenes_dir / data.instruction_files)"
            )
        run = build(cfg, dataset, trusted_targets=trusted_targets, source=f"{meta_file}: config")
        restore(ck, "learner", run.learner.load_state_dict)
        items = dataset.split(split)
        if limit is None and not other_data:  # as the training run did, on its own data
            limit = cfg["train"].get("test_limit" if split == "test" else "train_limit")
        if limit:
            items = items[: int(limit)]
        if not items:
            where = ("<command line>", "data") if other_data else (meta_file, "config.data")
            raise DataError(*where, f"the {split} split is empty")
        with run.learner.evaluation():
            metrics = evaluate(run.learner, dataset, items, run.oracle)
    finally:
        dataset.close()
    out = {k: metrics[k] for k in METRIC_KEYS}
    out.update(
        {
            "checkpoint": str(ck.path),
            "split": split,
            "n": int(metrics["n"]),
            "step": ck.meta.get("step"),
            "dataset_fingerprint": fp,
            "training_dataset_fingerprint": trained_on,
        }
    )
    return out


@hydra.main(version_base="1.3", config_path=CONF_DIR, config_name="eval")
def _hydra_main(cfg: DictConfig) -> None:
    APP.started()
    try:
        check_config(cfg, EvalConfig, source="<command line>")
        out = evaluate_checkpoint(
            cfg.checkpoint,
            cfg.split,
            cfg.limit,
            trusted_targets=list(cfg.trusted_targets),
            data=OmegaConf.to_container(cfg.data),
        )
    except (DataError, CheckpointError) as exc:
        print(f"error: {exc}", file=sys.stderr)
        sys.exit(2)
    print(json.dumps(out))


def main() -> None:
    """Console entry point."""
    APP.run(_hydra_main)


if __name__ == "__main__":
    main()
