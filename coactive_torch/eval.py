"""``python -m coactive_torch.eval checkpoint=PATH [split=test]``: evaluate a checkpoint.

Rebuilds every module from the checkpoint's saved config (the recipe), loads its state
dicts, checks the dataset fingerprint, and prints as its last line one JSON object
with the metric keys training reports (``ied``, ``ied_raw``, ``end_m``, ``end_success``,
``ndcg@1``, ``ndcg@3``). A missing or corrupt checkpoint is a clear error, exit code 2.
"""

from __future__ import annotations

import json
import sys
from collections.abc import Sequence
from pathlib import Path

import hydra
import torch
from omegaconf import DictConfig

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
) -> dict:
    """Metrics of the checkpoint at ``path`` on ``split``.

    The checkpoint's config is data: it is checked against the training schema (keys, types,
    ranges) and every ``_target_`` in it against the allow-list before anything is built
    (``learning.targets``); its own ``trusted_targets`` are ignored.

    Args:
        path: A ``step_*.pt``/``.json`` file or a checkpoint directory (its latest).
        split: ``train`` or ``test``.
        limit: Evaluate the first N instructions (None: as the training run did).
        trusted_targets: ``_target_`` names of the caller's own classes the config may build.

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
    dataset = load_data(cfg)
    try:
        fp = dataset.fingerprint()
        if ck.meta.get("dataset_fingerprint") != fp:
            raise CheckpointError(
                f"{ck.path}: saved for a different dataset (fingerprint "
                f"{str(ck.meta.get('dataset_fingerprint'))[:12]}… ≠ {fp[:12]}…)"
            )
        run = build(cfg, dataset, trusted_targets=trusted_targets, source=f"{meta_file}: config")
        restore(ck, "learner", run.learner.load_state_dict)
        items = dataset.split(split)
        if limit is None and split == "test":
            limit = cfg["train"].get("test_limit")
        if limit is None and split == "train":
            limit = cfg["train"].get("train_limit")
        if limit:
            items = items[: int(limit)]
        if not items:
            raise DataError(meta_file, "config.data", f"the {split} split is empty")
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
        }
    )
    return out


@hydra.main(version_base="1.3", config_path=CONF_DIR, config_name="eval")
def _hydra_main(cfg: DictConfig) -> None:
    APP.started()
    try:
        check_config(cfg, EvalConfig, source="<command line>")
        out = evaluate_checkpoint(
            cfg.checkpoint, cfg.split, cfg.limit, trusted_targets=list(cfg.trusted_targets)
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
