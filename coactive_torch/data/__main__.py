"""``python -m coactive_torch.data check``: validate scenes and instructions.

Prints every problem as ``error: FILE: FIELD: PROBLEM`` and, as the last line, one JSON
object summarising what was found. Exits 1 if there is any error.
"""

from __future__ import annotations

import argparse
import json
import sys


def main(argv: list[str] | None = None) -> int:
    """Command-line entry point; returns the exit code."""
    parser = argparse.ArgumentParser(
        prog="python -m coactive_torch.data",
        description=__doc__,
        formatter_class=argparse.RawDescriptionHelpFormatter,
    )
    sub = parser.add_subparsers(dest="command", required=True)
    check = sub.add_parser("check", help="validate scene and instruction files")
    check.add_argument(
        "--scenes",
        default=None,
        help="folder of scene files (default: the shipped coactive_torch/scenes/)",
    )
    check.add_argument(
        "--instructions",
        nargs="+",
        default=None,
        metavar="FILE",
        help=(
            "instruction files (default: the shipped scenes/instructions/train.yaml and test.yaml)"
        ),
    )
    args = parser.parse_args(argv)

    from coactive_torch.data.dataset import check_dataset
    from coactive_torch.world.paths import SCENES_DIR

    report = check_dataset(args.scenes or SCENES_DIR, args.instructions)
    for e in report.errors:
        print(f"error: {e}")
    if report.dataset is not None:
        report.dataset.close()
    print(json.dumps(report.summary()))
    return 1 if report.errors else 0


if __name__ == "__main__":
    sys.exit(main())
