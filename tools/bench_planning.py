"""Benchmark of the trajectory planner on typical instructions.

Usage:
    python tools/bench_planning.py [--scenes ID ...] [--per-scene 4] [--k 5] [--seed 0]

Plans "put item X on surface Y" instructions (domain-completed: NAVIGATE(X), PICK(X),
NAVIGATE(Y), PLACE(X, on, Y)) in every scene and reports three timings of
``TrajectoryPlanner.plan`` (one thread):

* **scene cold**: the first instruction in a scene, including the scene's
  precomputation (pybullet world, occupancy grid, batched IK table, scene tensors);
* **query cold** (the JSON figures): the scene context precomputed, but the candidate
  and arm-path caches cleared before each instruction, so every OMPL solve, IK lookup,
  feature computation and ranking of the instruction is counted;
* **warm**: the same instruction again (cached candidates: only re-ranking).

One untimed plan first absorbs process start-up (imports, torch's lazy initialisation).
The last line is JSON: ``{"median_ms": ..., "p95_ms": ..., ...}`` (query cold).
"""

from __future__ import annotations

import argparse
import json
import statistics
import sys
import time
from pathlib import Path

import numpy as np
import torch

sys.path.insert(0, str(Path(__file__).resolve().parents[1]))

from coactive_torch.planning import PlannerConfig, TrajectoryPlanner, workspace_for
from coactive_torch.planning.bench_sequences import fetch_and_place
from coactive_torch.world.context import SceneContext
from coactive_torch.world.paths import SCENES_DIR
from coactive_torch.world.scene_io import load_scenes


def _pct(xs: list[float], q: float) -> float:
    return float(np.percentile(xs, q)) if xs else float("nan")


def main(argv: list[str] | None = None) -> int:
    """Run the benchmark; returns the exit code."""
    ap = argparse.ArgumentParser(
        description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter
    )
    ap.add_argument("--scenes", nargs="*", default=None, help="scene ids (default: all)")
    ap.add_argument("--per-scene", type=int, default=4, help="instructions per scene")
    ap.add_argument("--k", type=int, default=5, help="candidates returned per segment")
    ap.add_argument("--seed", type=int, default=0, help="planner and instruction seed")
    args = ap.parse_args(argv)
    torch.set_num_threads(1)

    scenes = load_scenes(SCENES_DIR)
    ids = args.scenes or sorted(scenes)
    planner = TrajectoryPlanner(config=PlannerConfig(k=args.k, seed=args.seed))
    jobs = [
        (sid, seq)
        for sid in ids
        for seq in fetch_and_place(scenes[sid], args.per_scene, seed=args.seed)
    ]
    if not jobs:
        print("no instructions to plan", file=sys.stderr)
        return 2

    # Process start-up, untimed: a plan in a throw-away context.
    warm_ctx = SceneContext(scenes[jobs[0][0]])
    planner.plan(jobs[0][1], warm_ctx)
    warm_ctx.close()

    scene_cold, query_cold, query_cpu, warm, n_cand, n_fallback = [], [], [], [], [], 0
    per_scene: dict[str, list[float]] = {}
    contexts: dict[str, SceneContext] = {}
    for sid, seq in jobs:
        first = sid not in contexts
        if first:
            contexts[sid] = SceneContext(scenes[sid])
            t0 = time.perf_counter()
            ws = workspace_for(contexts[sid])
            ws.precompute()
            planner.plan(seq, contexts[sid])
            scene_cold.append((time.perf_counter() - t0) * 1e3)
        ctx = contexts[sid]
        ws = workspace_for(ctx)
        ws.clear_caches()
        t0, c0 = time.perf_counter(), time.process_time()
        result = planner.plan(seq, ctx)
        query_cold.append((time.perf_counter() - t0) * 1e3)
        query_cpu.append((time.process_time() - c0) * 1e3)
        t0 = time.perf_counter()
        planner.plan(seq, ctx)
        warm.append((time.perf_counter() - t0) * 1e3)
        per_scene.setdefault(sid, []).append(query_cold[-1])
        n_cand.extend(s.generated for s in result.segments)
        n_fallback += int(result.fallback)

    print(f"{'scene':16s} {'n':>3s} {'median ms':>10s} {'max ms':>8s}")
    for sid, xs in per_scene.items():
        print(f"{sid:16s} {len(xs):3d} {statistics.median(xs):10.1f} {max(xs):8.1f}")
    print(
        f"instructions: {len(jobs)} ({len(per_scene)} scenes, 4 actions each); k={args.k}; "
        f"candidates per segment: mean {np.mean(n_cand):.1f}, min {min(n_cand)}; with a fallback "
        f"segment: {n_fallback}"
    )
    print(
        f"scene cold (precompute + first plan): median {statistics.median(scene_cold):.0f} ms, max "
        f"{max(scene_cold):.0f} ms"
    )
    print(
        f"query cold (caches cleared):          median {statistics.median(query_cold):.1f} ms, p95 "
        f"{_pct(query_cold, 95):.1f} ms"
    )
    print(
        f"query cold, CPU time of this process: median {statistics.median(query_cpu):.1f} ms, p95 "
        f"{_pct(query_cpu, 95):.1f} ms (wall time above includes waiting for a core if other "
        "processes run)"
    )
    print(
        f"warm (cached candidates, re-rank):    median {statistics.median(warm):.2f} ms, p95 "
        f"{_pct(warm, 95):.2f} ms"
    )
    print(
        json.dumps(
            {
                "median_ms": round(statistics.median(query_cold), 2),
                "p95_ms": round(_pct(query_cold, 95), 2),
                "counted": "TrajectoryPlanner.plan wall time per 4-action instruction (NAVIGATE, "
                "PICK, NAVIGATE, PLACE), 1 thread, scene context precomputed (pybullet, grid, IK "
                "table, scene tensors), candidate and arm-path caches cleared before each "
                "instruction",
                "cpu_median_ms": round(statistics.median(query_cpu), 2),
                "cpu_p95_ms": round(_pct(query_cpu, 95), 2),
                "warm_median_ms": round(statistics.median(warm), 3),
                "warm_p95_ms": round(_pct(warm, 95), 3),
                "scene_cold_median_ms": round(statistics.median(scene_cold), 1),
                "instructions": len(jobs),
                "k": args.k,
            }
        )
    )
    return 0


if __name__ == "__main__":
    sys.exit(main())
