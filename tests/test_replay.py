"""Replay: a fresh learner replaying a store ends with the server's θ, bit for bit.

Replay equals live is checked on the API tests' store (``test_serve_api.py``, after two people's
interleaved corrections) and after a kill -9 and restart (``test_serve_app.py``); here, a
learner that shows other trajectories gets the stored edits again.
"""

from __future__ import annotations

import json
import logging
import os
import subprocess
import sys
from pathlib import Path

import pytest
import torch
from omegaconf import OmegaConf

from coactive_torch.data.instructions import Task
from coactive_torch.feedback.store import FeedbackStore, trajectory_from_json
from coactive_torch.learning.checkpoint import load_checkpoint
from coactive_torch.learning.factory import build
from coactive_torch.learning.replay import replay
from coactive_torch.planning.cost.features import FEATURE_NAMES
from tests.serve_helpers import configs, running_server, store_file


def same_state(a, b, where="") -> list[str]:
    """Keys where two (nested) state dicts differ."""
    if isinstance(a, dict) and isinstance(b, dict):
        keys = set(a) | set(b)
        return [
            d for k in sorted(keys, key=str) for d in same_state(a.get(k), b.get(k), f"{where}.{k}")
        ]
    if isinstance(a, torch.Tensor) and isinstance(b, torch.Tensor):
        return [] if a.dtype == b.dtype and torch.equal(a, b) else [where]
    return [] if a == b else [where]


def replayed_state(store: str, dataset) -> dict:
    """The learner state a fresh learner of the default config reaches replaying ``store``."""
    _, train = configs(store)
    run = build(OmegaConf.create(train), dataset)
    reader = FeedbackStore(url=store)
    try:
        replay(run.learner, dataset, reader.events(), logger=logging.getLogger("t"))
    finally:
        reader.close()
    return run.learner.state_dict()


@pytest.mark.slow
def test_a_different_shown_trajectory_gets_the_stored_edits_again(tmp_path, dataset):
    """Replayed onto another learner (here: one that already learned), the edits carry over."""
    store = store_file(tmp_path)
    ins = next(i for i in dataset.train if i.task.id == "tr_002")
    edits = [{"op": "drag_stop", "stop": 0, "delta": [0.4, 0.0]}]
    with running_server(store, dataset) as (_server, service):
        shown = service.session.show(ins.task.scene_id, ins.task.text)
        service.session.correct(shown["id"], edits)
    _, train = configs(store)
    run = build(OmegaConf.create(train), dataset)
    # Another θ_plan (reach alone counts), so the replaying learner shows another trajectory.
    theta = run.learner.planner.cost.theta
    with torch.no_grad():
        theta.zero_()
        theta[FEATURE_NAMES.index("goal_reach")] = 5.0
    reader = FeedbackStore(url=store)
    events = list(reader.events())
    reader.close()
    seen = []
    state = replay(
        run.learner,
        dataset,
        events,
        on_update=lambda ev, report: seen.append(report),
        logger=logging.getLogger("t"),
    )
    assert state.corrections == 1 and len(seen) == 1
    assert state.reapplied == 1 and state.same_shown == 0
    inter = run.learner.act(
        Task(events[0].record.task_id, ins.task.scene_id, ins.task.text),
        dataset.context(ins.task.scene_id),
    )
    assert inter.trajectory != trajectory_from_json(events[0].record.trajectory)


@pytest.mark.slow
def test_train_plus_exp_replay_reproduces_the_servers_theta(tmp_path, dataset):
    """``python -m coactive_torch.train +exp=replay`` on a served store ends at the server's θ."""
    store = store_file(tmp_path)
    ins = next(i for i in dataset.train if i.task.id == "tr_002")
    with running_server(store, dataset) as (_server, service):
        s = service.session
        a = s.show(ins.task.scene_id, ins.task.text)
        stale = s.show(ins.task.scene_id, ins.task.text)
        for n in range(4):
            a = s.correct(a["id"], [{"op": "drag_stop", "stop": 0, "delta": [0.3, 0.1 * n]}])[
                "next"
            ]
        s.correct(stale["id"], [{"op": "drag_stop", "stop": 0, "delta": [-0.3, 0.2]}])
        live = s.learner.state_dict()
    repo = Path(__file__).resolve().parents[1]
    proc = subprocess.run(
        [
            sys.executable,
            "-m",
            "coactive_torch.train",
            "+exp=replay",
            f"replay.store={store}",
            "train.test_limit=1",
            f"checkpoint_dir={tmp_path / 'ck'}",
            f"hydra.run.dir={tmp_path / 'run'}",
        ],
        cwd=tmp_path,
        env={**os.environ, "PYTHONPATH": str(repo)},
        capture_output=True,
        text=True,
        timeout=600,
    )
    assert proc.returncode == 0, proc.stderr[-3000:]
    result = json.loads(proc.stdout.strip().splitlines()[-1])
    # Every shown trajectory reproduced (5 nexts and the 2 first), so no edit re-applied.
    assert result["corrections"] == 5 and result["replay"]["same_shown"] == 7
    assert result["replay"]["reapplied"] == 0 and not result["replay"]["skipped"]
    ck = load_checkpoint(tmp_path / "ck")
    assert not same_state(live, ck.state["learner"])


def replay_cfg(tmp_path, *overrides):
    from hydra import compose, initialize_config_dir

    from coactive_torch.world.paths import CONF_DIR

    with initialize_config_dir(config_dir=str(CONF_DIR), version_base="1.3"):
        return compose(
            config_name="config",
            overrides=[
                "+exp=replay",
                "train.test_limit=1",
                "train.progress=false",
                f"checkpoint_dir={tmp_path / 'ck'}",
                *overrides,
            ],
        )


def test_the_replay_experiment_needs_a_store(tmp_path):
    from coactive_torch.errors import DataError
    from coactive_torch.train import run_training

    with pytest.raises(DataError, match=r"replay\.store"):
        run_training(replay_cfg(tmp_path), tmp_path / "run")


@pytest.mark.slow
def test_the_replay_experiment_trains_on_an_empty_store_and_refuses_a_missing_one(
    tmp_path, dataset
):
    from coactive_torch.feedback.store.database import StoreError
    from coactive_torch.train import run_training

    missing = replay_cfg(tmp_path, f"replay.store={tmp_path / 'none.sqlite'}")
    with pytest.raises(StoreError, match="no such store"):
        run_training(missing, tmp_path / "run", dataset=dataset)
    store = store_file(tmp_path)
    FeedbackStore(url=store).close()  # an empty store: nothing to learn, the plumbing runs
    result = run_training(
        replay_cfg(tmp_path, f"replay.store={store}"), tmp_path / "run", dataset=dataset
    )
    assert result["corrections"] == 0 and result["replay"]["store"].endswith("feedback.sqlite")
    assert Path(result["checkpoint"]).exists() and (tmp_path / "run" / "result.json").exists()
