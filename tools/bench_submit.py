"""Benchmark submit → new trajectory: what a person waits for after sending a correction.

Usage:
    python tools/bench_submit.py [--instructions N] [--corrections C] [--store FILE]

Runs the correction app's server in this process (a fresh learner, a SQLite store in a
temporary folder unless ``--store``), and for each of the first N training instructions asks
for a trajectory (not timed: the first planning of an instruction is cold) and then sends C
corrections over HTTP, each a drag of one stop (seeded random stop and direction). Timed:
from sending the correction to receiving the answer, which carries the decomposition and
the next trajectory (learning, the store's durable commit, grounding and planning again).
One CPU: the process is pinned to one core and torch to one thread. The last line is one
JSON object with the median and p95 (ms).
"""

from __future__ import annotations

import argparse
import http.client
import json
import logging
import os
import statistics
import sys
import tempfile
import threading
import time
from pathlib import Path

import numpy as np
import torch

sys.path.insert(0, str(Path(__file__).resolve().parents[1]))  # runnable from a checkout


def main() -> None:
    parser = argparse.ArgumentParser(
        description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter
    )
    parser.add_argument("--instructions", type=int, default=6)
    parser.add_argument("--corrections", type=int, default=8)
    parser.add_argument("--store", default=None)
    parser.add_argument("--seed", type=int, default=0)
    args = parser.parse_args()
    if hasattr(os, "sched_setaffinity"):
        os.sched_setaffinity(0, {sorted(os.sched_getaffinity(0))[0]})
    torch.set_num_threads(1)

    from hydra import compose, initialize_config_dir
    from omegaconf import OmegaConf

    from coactive_torch.serve.http_api import ApiServer
    from coactive_torch.serve.service import open_service
    from coactive_torch.world.paths import CONF_DIR

    store = args.store or str(Path(tempfile.mkdtemp(prefix="bench-submit-")) / "fb.sqlite")
    with initialize_config_dir(config_dir=str(CONF_DIR), version_base="1.3"):
        train = OmegaConf.to_container(compose(config_name="config"), resolve=True)
        serve = OmegaConf.to_container(
            compose(config_name="serve", overrides=[f"store={store}"]), resolve=True
        )
    log = logging.getLogger("bench")
    service = open_service(serve, train_config=train, logger=log)
    token = "bench-submit-token-0123456789"
    server = ApiServer(("127.0.0.1", 0), session=service.session, token=token, logger=log)
    thread = threading.Thread(target=server.serve_forever, kwargs={"poll_interval": 0.05})
    thread.start()
    port = server.server_address[1]

    def post(path: str, body: dict) -> tuple[int, dict]:
        conn = http.client.HTTPConnection("127.0.0.1", port, timeout=120)
        try:
            conn.request(
                "POST",
                path,
                body=json.dumps(body),
                headers={"Authorization": f"Bearer {token}", "Content-Type": "application/json"},
            )
            resp = conn.getresponse()
            return resp.status, json.loads(resp.read())
        finally:
            conn.close()

    rng = np.random.default_rng(args.seed)
    times: list[float] = []
    refused = 0
    try:
        for ins in service.dataset.train[: args.instructions]:
            status, cur = post(
                "/api/interactions", {"scene": ins.task.scene_id, "text": ins.task.text}
            )
            assert status == 200, cur
            for _ in range(args.corrections):
                stop = int(rng.integers(len(cur["stops"])))
                angle = float(rng.uniform(0, 2 * np.pi))
                delta = [0.3 * np.cos(angle), 0.3 * np.sin(angle)]
                edits = [{"op": "drag_stop", "stop": stop, "delta": delta}]
                t0 = time.perf_counter()
                status, out = post(f"/api/interactions/{cur['id']}/correction", {"edits": edits})
                dt = time.perf_counter() - t0
                if status != 200:  # a drag out of the room: the person would drag again
                    refused += 1
                    continue
                times.append(1000 * dt)
                cur = out["next"]
            print(
                f"{ins.task.id}: {len(times)} corrections so far, median "
                f"{statistics.median(times):.0f} ms",
                file=sys.stderr,
            )
    finally:
        server.shutdown()
        server.server_close()
        thread.join()
        service.close()
    times.sort()
    p95 = times[min(len(times) - 1, int(0.95 * len(times)))]
    print(
        json.dumps(
            {
                "submit_to_new_trajectory_median_ms": round(statistics.median(times), 1),
                "p95_ms": round(p95, 1),
                "n": len(times),
                "refused": refused,
                "instructions": args.instructions,
            }
        )
    )


if __name__ == "__main__":
    main()
