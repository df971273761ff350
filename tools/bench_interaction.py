"""Benchmark one full interaction: ground, plan, decompose the user's correction, update.

Usage:
    python tools/bench_interaction.py [--instructions N] [--passes P]

For each of the first N training instructions the learner acts, the co-active simulated
user answers (not timed: that stands in for the person), and the learner learns (timed).
The first pass meets every (scene, action, start) for the first time, so its planning is
cold; later passes are what a person correcting the robot repeatedly waits for (the
θ-independent candidate sets are cached, every grounding, ranking, decomposition and
update is computed anew). The scene contexts (occupancy grids, IK tables) are built
before timing starts. One CPU thread. The last line is one JSON object with the
median and p95 (ms) of the repeated-pass interactions, and the cold-pass figures beside them.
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

sys.path.insert(
    0, str(Path(__file__).resolve().parents[1])
)  # runnable from a checkout without install


def main() -> None:
    parser = argparse.ArgumentParser(
        description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter
    )
    parser.add_argument("--instructions", type=int, default=60)
    parser.add_argument("--passes", type=int, default=3)
    args = parser.parse_args()
    torch.set_num_threads(1)

    from hydra import compose, initialize_config_dir
    from omegaconf import OmegaConf

    from coactive_torch.feedback.base import Query
    from coactive_torch.feedback.hidden_utility import HiddenUtility
    from coactive_torch.learning.factory import build, load_data
    from coactive_torch.planning.planner import trajectory_features
    from coactive_torch.planning.workspace import workspace_for
    from coactive_torch.world.paths import CONF_DIR

    with initialize_config_dir(config_dir=str(CONF_DIR), version_base="1.3"):
        cfg = OmegaConf.to_container(compose(config_name="config"), resolve=True)
    dataset = load_data(cfg)
    run = build(cfg, dataset)
    learner = run.learner
    items = dataset.train[: args.instructions]
    for sid in sorted({i.task.scene_id for i in items}):
        workspace_for(dataset.context(sid)).precompute()
    for ins in items:  # the user's optimum is the harness's, not the robot's: build it untimed
        run.oracle.optimal(ins, dataset.context(ins.task.scene_id))

    def interaction(ins, step: int) -> float:
        ctx = dataset.context(ins.task.scene_id)
        if hasattr(learner.grounder, "clear_memo"):
            learner.grounder.clear_memo()  # every grounding computed anew, as the docstring says
        t0 = time.perf_counter()
        inter = learner.act(ins.task, ctx)
        t_act = time.perf_counter() - t0
        u = HiddenUtility(ins, ctx, run.theta_star, trajectory_features, learner.robot)
        q = Query(
            instruction=ins,
            ctx=ctx,
            shown=inter.trajectory,
            utility=u,
            optimal=lambda: run.oracle.optimal(ins, ctx),
            robot=learner.robot,
        )
        fb = run.user.respond(q, np.random.default_rng([0, step]))
        t1 = time.perf_counter()
        learner.learn(inter, fb)
        return (t_act + time.perf_counter() - t1) * 1e3

    cold, warm = [], []
    step = 0
    for p in range(args.passes):
        for ins in items:
            (cold if p == 0 else warm).append(interaction(ins, step))
            step += 1

    def summary(xs: list[float]) -> dict:
        return {
            "median_ms": round(statistics.median(xs), 2),
            "p95_ms": round(float(np.percentile(xs, 95)), 2),
            "n": len(xs),
        }

    c, w = summary(cold), summary(warm)
    print(
        f"first pass (cold planning): median {c['median_ms']} ms, p95 {c['p95_ms']} ms over "
        f"{c['n']}"
    )
    print(
        f"later passes (cached candidates): median {w['median_ms']} ms, p95 {w['p95_ms']} ms over "
        f"{w['n']}"
    )
    print(
        json.dumps(
            {
                "median_ms": w["median_ms"],
                "p95_ms": w["p95_ms"],
                "n": w["n"],
                "cold_median_ms": c["median_ms"],
                "cold_p95_ms": c["p95_ms"],
            }
        )
    )


if __name__ == "__main__":
    main()
