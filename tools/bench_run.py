"""Benchmark one whole training run: seconds per co-active run, cold, one CPU core.

Usage:
    python tools/bench_run.py [--variant coactive] [--seed 0] [--repeats 3] [OVERRIDE ...]

Each repeat is a fresh ``python -m coactive_torch.train +exp=VARIANT seed=SEED`` process pinned
to one core, with no pool store and empty caches (see ``coactive_torch/experiments/bench.py``).
The last line is one JSON object: ``run_s`` per repeat (the training run itself),
``process_s`` (with interpreter start and imports) and ``median_run_s``.
"""

from __future__ import annotations

import argparse
import json
import sys
from pathlib import Path

sys.path.insert(
    0, str(Path(__file__).resolve().parents[1])
)  # runnable from a checkout without install


def main() -> None:
    parser = argparse.ArgumentParser(
        description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter
    )
    parser.add_argument("--variant", default="coactive")
    parser.add_argument("--seed", type=int, default=0)
    parser.add_argument("--repeats", type=int, default=3)
    parser.add_argument("overrides", nargs="*", help="Hydra overrides for the run")
    args = parser.parse_args()
    from coactive_torch.experiments.bench import bench_run

    print(
        json.dumps(
            bench_run(
                variant=args.variant,
                seed=args.seed,
                repeats=args.repeats,
                overrides=tuple(args.overrides),
            )
        )
    )


if __name__ == "__main__":
    main()
