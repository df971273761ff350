"""Benchmark: time to ground one instruction with the (untrained) language grounder.

Usage:
    python tools/bench_grounding.py [--repeats 3] [--utility] [--shell N]

Grounds every instruction of ``scenes/instructions/{train,test}.yaml`` (only the task
text and scene are used) ``--repeats`` times on one thread, after one warm-up pass that
builds each scene's features once (object tensors, spatial relation matrices), and
prints the median and 95th percentile of the wall-clock time per ``ground`` call. The
last line is one JSON object ``{"median_ms": …, "p95_ms": …, ...}``; ``cpu_*`` keys give
the same statistics in thread CPU time (robust to other processes on the machine).
``--shell N`` also runs ``python -m coactive_torch.language ground`` N times from the shell
(interpreter start, imports, scene loading and one grounding) and reports the median seconds
as ``shell_ground_s``.
"""

from __future__ import annotations

import argparse
import json
import subprocess
import sys
import time
from pathlib import Path

import numpy as np
import torch

REPO = Path(__file__).resolve().parents[1]
if str(REPO) not in sys.path:
    sys.path.insert(0, str(REPO))

from coactive_torch.data.instructions import load_instruction_file  # noqa: E402
from coactive_torch.language import LanguageGrounder  # noqa: E402
from coactive_torch.world.context import SceneContext  # noqa: E402
from coactive_torch.world.paths import INSTRUCTIONS_DIR, SCENES_DIR  # noqa: E402
from coactive_torch.world.scene_io import load_scenes  # noqa: E402


def _stats(ms: list[float]) -> tuple[float, float]:
    arr = np.asarray(ms)
    return float(np.median(arr)), float(np.percentile(arr, 95))


def main(argv: list[str] | None = None) -> int:
    """Run the benchmark; returns the exit code."""
    parser = argparse.ArgumentParser(
        description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter
    )
    parser.add_argument("--repeats", type=int, default=3, help="timed passes over all instructions")
    parser.add_argument(
        "--utility", action="store_true", help="also time utility() of the best sequence"
    )
    parser.add_argument(
        "--shell", type=int, default=0, metavar="N", help="time N ground commands from the shell"
    )
    args = parser.parse_args(argv)
    torch.set_num_threads(1)
    scenes = load_scenes(SCENES_DIR)
    tasks = []
    for name in ("train.yaml", "test.yaml"):
        path = INSTRUCTIONS_DIR / name
        if path.exists():
            tasks.extend(i.task for i in load_instruction_file(path))
    if not tasks:
        print("error: no instruction files under scenes/instructions/", file=sys.stderr)
        return 2
    contexts = {sid: SceneContext(scenes[sid]) for sid in {t.scene_id for t in tasks}}
    grounder = LanguageGrounder()
    for t in tasks:  # warm-up: per-scene features, lemma cache
        grounder.ground(t, contexts[t.scene_id])
    wall, cpu = [], []
    for _ in range(args.repeats):
        for t in tasks:
            grounder.clear_memo()  # time the parse, not the memo of an unchanged θ_lang
            w0, c0 = time.perf_counter(), time.thread_time()
            grounder.ground(t, contexts[t.scene_id])
            cpu.append((time.thread_time() - c0) * 1e3)
            wall.append((time.perf_counter() - w0) * 1e3)
    med, p95 = _stats(wall)
    cmed, cp95 = _stats(cpu)
    out = {
        "median_ms": round(med, 3),
        "p95_ms": round(p95, 3),
        "cpu_median_ms": round(cmed, 3),
        "cpu_p95_ms": round(cp95, 3),
        "calls": len(wall),
        "instructions": len(tasks),
    }
    print(f"ground(): {len(wall)} calls over {len(tasks)} instructions, one thread")
    print(f"  wall   median {med:7.2f} ms   p95 {p95:7.2f} ms   max {max(wall):7.2f} ms")
    print(f"  cpu    median {cmed:7.2f} ms   p95 {cp95:7.2f} ms")
    if args.utility:
        ut = []
        for t in tasks:
            ctx = contexts[t.scene_id]
            seq = grounder.ground(t, ctx).best.sequence
            w0 = time.perf_counter()
            u = grounder.utility(t, ctx, seq)
            torch.autograd.grad(u, grounder.theta)
            ut.append((time.perf_counter() - w0) * 1e3)
        umed, up95 = _stats(ut)
        out.update(
            {"utility_grad_median_ms": round(umed, 3), "utility_grad_p95_ms": round(up95, 3)}
        )
        print(f"utility()+grad: median {umed:7.2f} ms   p95 {up95:7.2f} ms")
    if args.shell > 0:
        command = [sys.executable, "-m", "coactive_torch.language", "ground"]
        command += ["--scene", "kitchen_01", "put the mug in the sink"]
        runs = []
        for _ in range(args.shell):
            w0 = time.perf_counter()
            subprocess.run(command, check=True, capture_output=True, cwd=REPO)
            runs.append(time.perf_counter() - w0)
        out["shell_ground_s"] = round(float(np.median(runs)), 3)
        print(f"ground from the shell: median {out['shell_ground_s']:.2f} s over {len(runs)} runs")
    print(json.dumps(out))
    return 0


if __name__ == "__main__":
    sys.exit(main())
