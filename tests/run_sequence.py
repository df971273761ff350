"""Runs training configs one after another in this process, as a sweep worker does; prints a
JSON line per run with its final metrics, regret, corrections, the SHA-256 of its final
checkpoint (θ and the loop state) and of the learner's state alone. Used by ``test_determinism.py``
in fresh processes.

    python tests/run_sequence.py SPEC.json

SPEC: ``{"runs": [{"overrides": [...], "out": DIR}, ...]}``; each run writes into ``DIR``
(``run/`` and ``checkpoints/``).
"""

from __future__ import annotations

import hashlib
import io
import json
import sys
from collections.abc import Iterator
from pathlib import Path

import torch
from hydra import compose, initialize_config_dir

from coactive_torch.gc_tuning import tuned_collector
from coactive_torch.learning.checkpoint import canonical_state
from coactive_torch.learning.evaluate import METRIC_KEYS
from coactive_torch.train import CONF_DIR, run_training


def run_records(runs: list[dict], *, dataset=None, stay_frozen: bool = True) -> Iterator[dict]:
    """Train each ``{"overrides": [...], "out": DIR}`` in turn; yield its record.

    Args:
        runs: The runs, in order.
        dataset: The dataset every run uses (default: the process-wide shared one).
        stay_frozen: What a sweep worker does with the collector between runs.
    """
    with initialize_config_dir(config_dir=CONF_DIR, version_base="1.3"):
        for run in runs:
            out = Path(run["out"])
            cfg = compose(
                "config",
                overrides=[
                    *run["overrides"],
                    f"checkpoint_dir={out / 'checkpoints'}",
                    "train.progress=false",
                ],
            )
            with tuned_collector(stay_frozen=stay_frozen):
                result = run_training(cfg, out / "run", dataset=dataset, share_data=dataset is None)
            pt = Path(result["checkpoint"])
            record = {k: result[k] for k in (*METRIC_KEYS, "regret", "corrections", "steps")}
            record["pt_sha256"] = hashlib.sha256(pt.read_bytes()).hexdigest()
            learner = torch.load(pt, weights_only=True)[
                "learner"
            ]  # θ and the update state, no history
            buf = io.BytesIO()
            torch.save(canonical_state(learner), buf)
            record["learner_sha256"] = hashlib.sha256(buf.getvalue()).hexdigest()
            record["history"] = result["history"]
            yield record


def main(spec_path: str) -> None:
    for record in run_records(json.loads(Path(spec_path).read_text())["runs"]):
        print(json.dumps(record), flush=True)


if __name__ == "__main__":
    main(sys.argv[1])
