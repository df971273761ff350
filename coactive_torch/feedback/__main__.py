"""``python -m coactive_torch.feedback export store=URL --out corrections.jsonl``.

Writes every correction and accept of a feedback store as JSON lines
(:mod:`coactive_torch.feedback.export`), atomically; prints one JSON summary line.
"""

from __future__ import annotations

import argparse
import json
import sys

from coactive_torch.atomic_io import atomic_write_bytes
from coactive_torch.feedback.export import export_jsonl
from coactive_torch.feedback.store import FeedbackStore
from coactive_torch.feedback.store.database import StoreError


def _store(arg: str) -> str:
    if not arg.startswith("store=") or not arg[len("store=") :]:
        raise argparse.ArgumentTypeError(f"expected store=FILE_OR_URL, got {arg!r}")
    return arg[len("store=") :]


def main(argv: list[str] | None = None) -> int:
    """Run the command line; returns the exit status."""
    parser = argparse.ArgumentParser(prog="python -m coactive_torch.feedback")
    sub = parser.add_subparsers(dest="command", required=True)
    export = sub.add_parser("export", help="a store's corrections and accepts as JSON lines")
    export.add_argument("store", type=_store, help="store=FILE_OR_URL (a SQLite file or a URL)")
    export.add_argument("--out", required=True, help="the .jsonl file to write")
    args = parser.parse_args(argv)
    try:
        store = FeedbackStore(url=args.store, create=False)
    except StoreError as exc:
        print(f"error: {exc}", file=sys.stderr)
        return 2
    try:
        data = export_jsonl(store)
        counts = store.counts()
    finally:
        store.close()
    try:
        atomic_write_bytes(args.out, data)
    except OSError as exc:
        print(f"error: --out: {args.out}: {exc.strerror or exc}", file=sys.stderr)
        return 2
    print(
        json.dumps(
            {"out": args.out, "corrections": counts["corrections"], "accepts": counts["accepts"]}
        )
    )
    return 0


if __name__ == "__main__":
    sys.exit(main())
