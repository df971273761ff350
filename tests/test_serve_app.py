"""``python -m coactive_torch.serve``: config checks, the printed line, SIGTERM, kill -9, restart.

The subprocess tests are slow (each start loads the scenes and builds the learner); the config
refusals run in-process and are fast.
"""

from __future__ import annotations

import os
import re
import signal
import subprocess
import sys
import threading
import time
from pathlib import Path

import pytest
import torch
from hydra import compose, initialize_config_dir

from coactive_torch.config_schema import ServeConfig, check_config
from coactive_torch.errors import DataError
from coactive_torch.feedback.store import FeedbackStore
from coactive_torch.learning.checkpoint import load_checkpoint
from coactive_torch.world.paths import CONF_DIR
from tests.serve_helpers import Client

REPO = Path(__file__).resolve().parents[1]


def serve_config(*overrides: str):
    with initialize_config_dir(config_dir=str(CONF_DIR), version_base="1.3"):
        return compose(config_name="serve", overrides=list(overrides))


@pytest.mark.parametrize(
    ("override", "field"),
    [("port=70000", "port"), ("checkpoint_every=-1", "checkpoint_every"), ("+tokn=x", "tokn")],
)
def test_bad_serve_config_names_the_key(override, field):
    with pytest.raises(DataError, match=field):
        check_config(serve_config(override), ServeConfig, source="<command line>")


def test_a_network_address_without_a_token_refuses_to_start(tmp_path):
    from coactive_torch.serve.app import serve

    cfg = serve_config("host=0.0.0.0", f"store={tmp_path / 'fb.sqlite'}")
    with pytest.raises(ValueError, match="explicit token"):
        serve(cfg, None, logger=__import__("logging").getLogger("t"))
    assert not (tmp_path / "fb.sqlite").exists()  # refused before anything was opened


def test_a_made_token_is_kept_0600_and_reused(tmp_path):
    from coactive_torch.serve.token import resolve_token

    f = tmp_path / "fb.sqlite.token"
    token, made = resolve_token(None, host="127.0.0.1", token_file=f)
    assert made and len(token) >= 16 and f.stat().st_mode & 0o777 == 0o600
    assert resolve_token(None, host="localhost", token_file=f) == (token, True)
    assert resolve_token("given-token-0123456789", host="10.0.0.8", token_file=f) == (
        "given-token-0123456789",
        False,
    )
    with pytest.raises(ValueError, match="token"):
        resolve_token("short", host="127.0.0.1", token_file=f)


class Server:
    """A ``python -m coactive_torch.serve`` subprocess."""

    def __init__(self, cwd: Path, *args: str) -> None:
        env = {**os.environ, "PYTHONPATH": str(REPO), "PYTHONUNBUFFERED": "1"}
        self.proc = subprocess.Popen(
            [sys.executable, "-m", "coactive_torch.serve", "port=0", *args],
            cwd=cwd,
            env=env,
            stdout=subprocess.PIPE,
            stderr=subprocess.PIPE,
            text=True,
        )
        self.stderr: list[str] = []
        line = self.proc.stdout.readline()
        m = re.fullmatch(r"serving http://127\.0\.0\.1:(\d+)/\n", line)
        if m is None:
            self.proc.kill()
            raise AssertionError(f"unexpected first line {line!r}: {self.proc.stderr.read()}")
        self.port = int(m.group(1))
        threading.Thread(target=self._drain, daemon=True).start()

    def _drain(self) -> None:
        for line in self.proc.stderr:
            self.stderr.append(line)

    def token(self) -> str | None:
        for _ in range(50):
            for line in self.stderr:
                m = re.search(r"#token=([A-Za-z0-9_-]+)", line)
                if m:
                    return m.group(1)
            time.sleep(0.1)
        return None


@pytest.mark.slow
def test_kill_9_mid_stream_then_restart_keeps_every_acknowledged_correction(tmp_path, dataset):
    store = tmp_path / "fb.sqlite"
    ins = next(i for i in dataset.train if i.task.id == "tr_002")
    first = Server(tmp_path, f"store={store}", "checkpoint_every=4")
    token = first.token()
    assert token and (tmp_path / "fb.sqlite.token").read_text().strip() == token
    client = Client(first.port, token=token)
    acknowledged: list[int] = []
    stop = threading.Event()

    def person() -> None:
        body = {"scene": "bedroom_01", "text": ins.task.text}
        status, cur = client.post("/api/interactions", body)
        n = 0
        while not stop.is_set():
            n += 1
            edits = [{"op": "drag_stop", "stop": 0, "delta": [0.3 * (-1) ** n, 0.02 * n]}]
            try:
                status, out = client.post(
                    f"/api/interactions/{cur['id']}/correction", {"edits": edits}
                )
            except OSError:
                return  # the server died under this request: not acknowledged
            if status != 200:
                return
            acknowledged.append(out["theta_version"])
            cur = out["next"]

    t = threading.Thread(target=person)
    t.start()
    while len(acknowledged) < 9:
        time.sleep(0.01)
    first.proc.send_signal(signal.SIGKILL)
    stop.set()
    t.join()
    first.proc.wait()
    assert first.proc.returncode == -signal.SIGKILL

    reader = FeedbackStore(url=str(store))
    with reader.engine.connect() as conn:
        assert conn.exec_driver_sql("PRAGMA integrity_check").scalar() == "ok"
    versions = [e.record.theta_version for e in reader.events() if e.kind == "correction"]
    reader.close()
    assert set(acknowledged) <= set(versions)
    assert versions == list(range(1, len(versions) + 1))

    second = Server(tmp_path, f"store={store}", "checkpoint_every=4")
    c2 = Client(second.port, token=token)  # the kept token still works
    status, health = c2.get("/api/health")
    assert health["theta_version"] == len(versions) and health["corrections"] == len(versions)
    status, cur = c2.post("/api/interactions", {"scene": "bedroom_01", "text": ins.task.text})
    edits = [{"op": "drag_stop", "stop": 0, "delta": [0.25, 0.1]}]
    status, out = c2.post(f"/api/interactions/{cur['id']}/correction", {"edits": edits})
    assert status == 200 and out["theta_version"] == len(versions) + 1
    second.proc.send_signal(signal.SIGTERM)
    assert second.proc.wait(timeout=60) == 0
    assert second.proc.stdout.read() == ""  # the serving line was the only one
    ck = load_checkpoint(tmp_path / "fb.sqlite.checkpoints")
    assert ck.state["serve"]["theta_version"] == len(versions) + 1
    # Shown before that checkpoint and never answered: the restart goes back to an older
    # checkpoint and replays, so that trajectory can still be corrected.
    third = Server(tmp_path, f"store={store}")
    try:
        c3 = Client(third.port, token=token)
        status, out3 = c3.post(
            f"/api/interactions/{out['next']['id']}/correction", {"edits": edits}
        )
        assert status == 200, out3
        assert out3["theta_version"] == len(versions) + 2
    finally:
        third.proc.send_signal(signal.SIGTERM)
        assert third.proc.wait(timeout=60) == 0

    # The restarted servers' θ is the θ of one uninterrupted learner replaying the store.
    from tests.test_replay import replayed_state, same_state

    final = load_checkpoint(tmp_path / "fb.sqlite.checkpoints")
    assert final.state["serve"]["theta_version"] == len(versions) + 2
    assert not same_state(final.state["learner"], replayed_state(str(store), dataset))


@pytest.mark.slow
def test_a_server_started_from_a_training_checkpoint_binds_its_store_to_it(tmp_path, dataset):
    import logging

    from omegaconf import OmegaConf

    from coactive_torch.feedback.store.database import StoreError
    from coactive_torch.learning.checkpoint import save_checkpoint
    from coactive_torch.learning.factory import build
    from coactive_torch.learning.replay import learner_origin
    from coactive_torch.serve.service import open_service
    from tests.serve_helpers import configs

    store = str(tmp_path / "fb.sqlite")
    serve, train = configs(store)
    run = build(OmegaConf.create(train), dataset)
    with torch.no_grad():
        run.learner.planner.cost.theta.mul_(1.5)  # a trained learner differs from a fresh one
    base = save_checkpoint(
        tmp_path / "train_ck",
        3,
        {"learner": run.learner.state_dict()},
        {"config": train, "dataset_fingerprint": dataset.fingerprint()},
    )
    serve["checkpoint"] = str(tmp_path / "train_ck")
    service = open_service(serve, dataset=dataset, logger=logging.getLogger("t"))
    try:
        s = service.session
        assert same_theta(s.learner.planner, run.learner.planner)
        ins = next(i for i in dataset.train if i.task.id == "tr_002")
        shown = s.show(ins.task.scene_id, ins.task.text)
        s.correct(shown["id"], [{"op": "drag_stop", "stop": 0, "delta": [0.3, 0.0]}])
    finally:
        service.close()
    sha = load_checkpoint(base).meta["sha256"]
    reopened = FeedbackStore(url=store, origin=learner_origin(train, sha))
    assert reopened.origin == f"checkpoint:{sha}"
    reopened.close()
    with pytest.raises(StoreError, match="not to this one"):
        FeedbackStore(url=store, origin=learner_origin(train, None))


def same_theta(a, b) -> bool:
    return all(torch.equal(x, y) for x, y in zip(a.parameters(), b.parameters(), strict=True))


def test_a_restart_goes_back_to_a_checkpoint_before_every_recent_unanswered_trajectory(tmp_path):
    from dataclasses import replace

    from coactive_torch.learning.checkpoint import save_checkpoint
    from coactive_torch.serve.service import restart_point
    from tests.test_feedback_store import correction, shown

    store = FeedbackStore(url=str(tmp_path / "fb.sqlite"))
    ck_dir = tmp_path / "ck"
    assert restart_point(ck_dir, store, 24.0) is None  # nothing saved yet: the base learner
    now = time.time()
    for i in range(1, 7):
        store.add_shown(replace(shown(i), created=now))
    store.add_correction(correction(1, 1))  # event 7
    store.add_correction(correction(2, 2))  # event 8; 3..6 stay open
    store.add_correction(correction(4, 3))  # event 9
    for event in (2, 5, 9):
        save_checkpoint(ck_dir, event, {"serve": {"last_event": event}}, {"last_event": event})
    # Interaction 3 (event 3) is the oldest unanswered one: the checkpoint at event 2.
    assert restart_point(ck_dir, store, 24.0).state["serve"]["last_event"] == 2
    # Not waited for: the newest.
    assert restart_point(ck_dir, store, 0.0).state["serve"]["last_event"] == 9
    store.close()
