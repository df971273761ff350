"""kill -9 during training and during a checkpoint write, then resume: bit-identical results."""

from __future__ import annotations

import json
import os
import signal
import subprocess
import sys
import time
from pathlib import Path

import pytest

from coactive_torch.learning.checkpoint import load_checkpoint

RUN = [
    "+exp=smoke",
    "train.train_limit=3",
    "train.test_limit=2",
    "train.passes=2",
    "train.eval_every=3",
    "train.checkpoint_every=1",
    "train.image_every=0",
]

# Runs the training app; with KILL_AT_PT_WRITE=N it SIGKILLs itself inside the N-th checkpoint
# write, after the temporary file is complete and before it is renamed into place.
RUNNER = """
import os, signal, sys
kill_at = int(os.environ.get("KILL_AT_PT_WRITE", "0"))
real_replace, count = os.replace, [0]
def replace(src, dst):
    if str(dst).endswith(".pt"):
        count[0] += 1
        if count[0] == kill_at:
            os.kill(os.getpid(), signal.SIGKILL)
    return real_replace(src, dst)
os.replace = replace
sys.argv = ["coactive_torch.train", *sys.argv[1:]]
from coactive_torch.train import main
main()
"""


def _train(tmp: Path, name: str, *extra: str, env=None) -> subprocess.Popen:
    return subprocess.Popen(
        [
            sys.executable,
            "-c",
            RUNNER,
            *RUN,
            f"checkpoint_dir={tmp / name}",
            f"hydra.run.dir={tmp / 'runs' / name}",
            *extra,
        ],
        cwd=tmp,
        stdout=subprocess.PIPE,
        stderr=subprocess.PIPE,
        text=True,
        env={**os.environ, **(env or {})},
    )


def _finish(proc: subprocess.Popen) -> dict:
    out, err = proc.communicate(timeout=600)
    assert proc.returncode == 0, err[-3000:]
    return json.loads(out.strip().splitlines()[-1])


def _same_end(a: dict, b: dict, a_dir: Path, b_dir: Path) -> None:
    keys = ("ied", "ied_raw", "end_m", "end_success", "ndcg@1", "ndcg@3", "regret", "corrections")
    assert {k: a[k] for k in keys} == {k: b[k] for k in keys}
    ca, cb = load_checkpoint(a_dir), load_checkpoint(b_dir)
    assert ca.meta["step"] == cb.meta["step"] == 6
    assert ca.path.read_bytes() == cb.path.read_bytes()


@pytest.mark.slow  # four training processes (~1 min); resume itself is tested in-process too
def test_kill_during_training_and_during_a_checkpoint_write_then_resume(tmp_path):
    whole = _train(tmp_path, "whole")
    mid_write = _train(tmp_path, "mid_write", env={"KILL_AT_PT_WRITE": "3"})
    reference = _finish(whole)

    mid_write.communicate(timeout=600)
    assert mid_write.returncode == -signal.SIGKILL
    left = sorted(p.name for p in (tmp_path / "mid_write").iterdir())
    assert any(n.startswith(".step_000003.pt.") and n.endswith(".tmp") for n in left), left
    assert load_checkpoint(tmp_path / "mid_write").meta["step"] == 2  # the last complete one
    resumed = _finish(_train(tmp_path, "mid_write", "resume=true"))
    assert not any(p.name.endswith(".tmp") for p in (tmp_path / "mid_write").iterdir())
    _same_end(reference, resumed, tmp_path / "whole", tmp_path / "mid_write")

    # A kill from outside, whenever the run is past its second checkpoint.
    victim = _train(tmp_path, "killed")
    latest = tmp_path / "killed" / "latest.json"
    deadline = time.monotonic() + 600
    while time.monotonic() < deadline:
        if latest.exists() and json.loads(latest.read_text()).get("step", 0) >= 2:
            break
        assert victim.poll() is None, "the run ended before it could be killed"
        time.sleep(0.05)
    victim.send_signal(signal.SIGKILL)
    victim.communicate(timeout=60)
    assert victim.returncode == -signal.SIGKILL  # killed, not finished
    assert load_checkpoint(tmp_path / "killed").meta["step"] < 6
    resumed = _finish(_train(tmp_path, "killed", "resume=true"))
    _same_end(reference, resumed, tmp_path / "whole", tmp_path / "killed")
