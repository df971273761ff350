"""Benchmark of scene validation on synthetic rooms of many objects.

Usage:
    python tools/bench_scene_check.py [--objects 1000 10000] [--brute]

For each size N it writes a valid scene of N objects (side tables on a 0.3 m grid, every
fifth object a book on the table before it) and reports, in seconds:

* **read**: reading and parsing the YAML file;
* **validate**: ``parse_scene`` on the parsed document (every check, both overlap checks);
* **overlap**: the indexed free-standing overlap check alone (``first_overlap``);
* **brute** (with ``--brute``): the all-pairs loop the index replaced, for comparison
  (quadratic: minutes at 10,000 objects).

The scenes exceed the loader's object limit; the benchmark raises it (``max_objects``).
The last line is JSON: ``{"1000": {"read_s": ..., ...}, ...}``.
"""

from __future__ import annotations

import argparse
import json
import math
import sys
import tempfile
import time
from pathlib import Path

import numpy as np

sys.path.insert(0, str(Path(__file__).resolve().parents[1]))

from coactive_torch.world.categories import load_vocabulary
from coactive_torch.world.overlaps import first_overlap, polygons_overlap
from coactive_torch.world.scene_io import EPS, _shrunk, parse_scene
from coactive_torch.yaml_io import read_yaml

PITCH = 0.3  # grid spacing of the tables (m)
MARGIN = 1.0  # free strip along the south wall for the robot and the person (m)


def synthetic_scene(n: int) -> str:
    """YAML text of a valid scene ``bench_n`` with ``n`` objects."""
    tables = n - n // 5
    per_row = math.ceil(math.sqrt(tables))
    side = round(per_row * PITCH + MARGIN, 3)
    lines = [
        f"id: bench_{n}",
        "room_type: living_room",
        "description: synthetic benchmark room",
        f"bounds: {{x: [0.0, {side}], y: [0.0, {side}]}}",
        "objects:",
    ]
    table = 0
    x = y = 0.0  # centre of the last table written
    for k in range(n):
        if k % 5 == 4:  # a book on the table just written
            lines.append(
                f"  - {{id: book_{k}, category: book, on: table_{k - 1}, pose: [{x}, {y}], "
                "extents: [0.1, 0.1, 0.03]}"
            )
            continue
        x = round(0.5 + (table % per_row) * PITCH, 3)
        y = round(MARGIN + (table // per_row) * PITCH, 3)
        table += 1
        lines.append(
            f"  - {{id: table_{k}, category: side_table, attributes: {{colour: brown}}, "
            f"pose: [{x}, {y}, 0], extents: [0.2, 0.2, 0.5]}}"
        )
    lines += [
        "people:",
        "  - {id: person_1, pose: [1.5, 0.4, 90], activity: reading, posture: standing}",
        "robot:",
        "  pose: [0.5, 0.4, 0]",
    ]
    return "\n".join(lines) + "\n"


def brute_first_overlap(polys: np.ndarray, lo: np.ndarray, hi: np.ndarray) -> tuple | None:
    """The all-pairs loop the indexed check replaced."""
    for i in range(len(polys)):
        for j in range(i + 1, len(polys)):
            if lo[i] < hi[j] and lo[j] < hi[i] and polygons_overlap(polys[i], polys[j]):
                return i, j
    return None


def bench(n: int, brute: bool, folder: Path) -> dict[str, float]:
    """Time reading, validating and the overlap check of one synthetic scene."""
    path = folder / f"bench_{n}.yaml"
    path.write_text(synthetic_scene(n), encoding="utf-8")
    vocab = load_vocabulary()
    t0 = time.perf_counter()
    raw = read_yaml(path)
    t1 = time.perf_counter()
    scene = parse_scene(raw, str(path), vocab, expected_id=path.stem, max_objects=n)
    t2 = time.perf_counter()
    standing = [o for o in scene.objects if o.support is None and o.category.collides]
    polys = np.array([_shrunk(o, EPS) for o in standing])
    lo = np.array([o.bottom_z for o in standing])
    hi = np.array([o.top_z for o in standing])
    t3 = time.perf_counter()
    assert first_overlap(polys, lo, hi) is None
    t4 = time.perf_counter()
    out = {"read_s": t1 - t0, "validate_s": t2 - t1, "overlap_s": t4 - t3}
    if brute:
        t5 = time.perf_counter()
        assert brute_first_overlap(polys, lo, hi) is None
        out["brute_s"] = time.perf_counter() - t5
    return {k: round(v, 3) for k, v in out.items()}


def main(argv: list[str] | None = None) -> int:
    """Run the benchmark; returns the exit code."""
    ap = argparse.ArgumentParser(
        description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter
    )
    ap.add_argument("--objects", type=int, nargs="+", default=[1000, 10000], help="scene sizes")
    ap.add_argument("--brute", action="store_true", help="also time the all-pairs loop")
    args = ap.parse_args(argv)
    results = {}
    with tempfile.TemporaryDirectory() as tmp:
        for n in args.objects:
            results[str(n)] = bench(n, args.brute, Path(tmp))
            print(f"{n} objects: {results[str(n)]}", flush=True)
    print(json.dumps(results))
    return 0


if __name__ == "__main__":
    sys.exit(main())
