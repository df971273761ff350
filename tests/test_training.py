"""The training loop end to end.

Configs, determinism, resume, save/load, eval = train, checkpoints.
"""

from __future__ import annotations

import json
import subprocess
import sys
from pathlib import Path

import pytest
import torch
from hydra import compose, initialize_config_dir

from coactive_torch.errors import CheckpointError
from coactive_torch.eval import evaluate_checkpoint
from coactive_torch.learning.checkpoint import load_checkpoint
from coactive_torch.learning.evaluate import METRIC_KEYS
from coactive_torch.train import run_training
from coactive_torch.world.paths import CONF_DIR

CONF = str(CONF_DIR)
# The replay experiment needs a feedback store to replay: tests/test_replay.py trains it.
EXPERIMENTS = sorted(p.stem for p in (CONF_DIR / "exp").glob("*.yaml") if p.stem != "replay")
TINY = [
    "train.passes=1",
    "train.train_limit=2",
    "train.test_limit=1",
    "train.eval_every=0",
    "train.checkpoint_every=0",
    "train.image_every=0",
    "train.progress=false",
]


def make_cfg(tmp: Path, *overrides: str):
    with initialize_config_dir(config_dir=CONF, version_base="1.3"):
        return compose(
            config_name="config", overrides=[*overrides, f"checkpoint_dir={tmp / 'ckpt'}"]
        )


def theta_of(path) -> dict[str, torch.Tensor]:
    state = load_checkpoint(path).state["learner"]
    return {"lang": state["grounder"]["theta"], "plan": state["planner"]["cost.theta"]}


@pytest.mark.parametrize("exp", EXPERIMENTS)
def test_every_experiment_composes_and_trains(exp, tmp_path, dataset):
    cfg = make_cfg(tmp_path, f"+exp={exp}", *TINY)
    result = run_training(cfg, tmp_path / "run", dataset=dataset)
    assert result["name"] == cfg.name
    for k in METRIC_KEYS:
        assert k in result
    assert 0.0 <= result["ied"] <= 100.0 and 0.0 <= result["end_success"] <= 1.0
    assert Path(result["checkpoint"]).exists()
    assert any((tmp_path / "run" / "tb").glob("events.out.tfevents.*"))
    saved = json.loads((tmp_path / "run" / "result.json").read_text())
    assert saved["checkpoint"] == result["checkpoint"]


def test_smoke_run_logs_metrics_attribution_and_pictures(tmp_path, dataset):
    from tensorboard.backend.event_processing.event_accumulator import EventAccumulator

    cfg = make_cfg(tmp_path, "+exp=smoke")
    result = run_training(cfg, tmp_path / "run", dataset=dataset)
    assert result["corrections"] >= 1  # (that updates move θ is tested in test_learner.py)
    ev = EventAccumulator(str(tmp_path / "run" / "tb"), size_guidance={"images": 0})
    ev.Reload()
    tags = set(ev.Tags()["scalars"])
    for t in (
        "test/ied",
        "test/end_m",
        "test/end_success",
        "test/ndcg@1",
        "train/regret",
        "theta/lang_norm",
        "theta/plan_norm",
    ):
        assert t in tags, t
    assert any(t.startswith("attribution/") for t in tags)
    assert "correction/before_after" in ev.Tags()["images"]
    assert_ambiguous_accuracy(result)
    assert_ambiguous_accuracy(json.loads((tmp_path / "run" / "result.json").read_text()))


def assert_ambiguous_accuracy(result: dict) -> None:
    """``attribution_accuracy_ambiguous``: null (no ambiguous correction) or in [0, 1]."""
    value = result["attribution_accuracy_ambiguous"]
    assert value is None or (isinstance(value, float) and 0.0 <= value <= 1.0), value
    counted = sum(sum(row.values()) for row in result["attribution_confusion_ambiguous"].values())
    assert (value is None) == (counted == 0)


def test_a_run_on_ambiguous_items_reports_attribution_accuracy_on_them(tmp_path, dataset):
    """Trained on ambiguous items only, every decomposed correction is counted in both tallies."""
    import dataclasses

    from tensorboard.backend.event_processing.event_accumulator import EventAccumulator

    train = [i for i in dataset.train if "ambiguous" in i.tags]
    cfg = make_cfg(tmp_path, "+exp=smoke", "train.train_limit=3", "train.image_every=0")
    result = run_training(cfg, tmp_path / "run", dataset=dataclasses.replace(dataset, train=train))
    assert result["attribution_confusion_ambiguous"] == result["attribution_confusion"]
    assert result["attribution_accuracy_ambiguous"] == result["attribution_accuracy"]
    assert_ambiguous_accuracy(result)
    # Seed 0 corrects all three (the result depends on config and seed alone).
    assert result["attribution_accuracy_ambiguous"] is not None
    ev = EventAccumulator(str(tmp_path / "run" / "tb"), size_guidance={"tensors": 0})
    ev.Reload()
    assert "attribution/accuracy_ambiguous" in ev.Tags()["scalars"]
    # The confusion matrix as text at every evaluation; the last one is the result's counts.
    for tag, key in (
        ("attribution/confusion/text_summary", "attribution_confusion"),
        ("attribution/confusion_ambiguous/text_summary", "attribution_confusion_ambiguous"),
    ):
        last = ev.Tensors(tag)[-1]
        assert last.step == result["steps"]
        text = last.tensor_proto.string_val[0].decode()
        for fault, row in result[key].items():
            line = next(x for x in text.splitlines() if x.startswith(f"| {fault} |"))
            assert line == f"| {fault} | " + " | ".join(str(n) for n in row.values()) + " |"


# Two full smoke trainings; tests/test_determinism.py's fast check covers same-seed identity.
@pytest.mark.slow
def test_same_seed_gives_identical_theta_and_eval_equals_train(tmp_path, dataset):
    a = run_training(
        make_cfg(tmp_path / "a", "+exp=smoke"), tmp_path / "a" / "run", dataset=dataset
    )
    # The second run loads its own dataset: nothing cached from the first can leak into it.
    b = run_training(make_cfg(tmp_path / "b", "+exp=smoke"), tmp_path / "b" / "run")
    ta, tb = theta_of(a["checkpoint"]), theta_of(b["checkpoint"])
    for m in ta:
        torch.testing.assert_close(ta[m], tb[m], rtol=0, atol=0)
    assert {k: a[k] for k in METRIC_KEYS} == {k: b[k] for k in METRIC_KEYS}
    ev = evaluate_checkpoint(a["checkpoint"])
    for k in METRIC_KEYS:
        assert ev[k] == pytest.approx(a[k], abs=1e-9), k


@pytest.mark.slow  # one resume point; test_resume.py resumes from four in the default suite
def test_resume_ends_where_an_uninterrupted_run_ends(tmp_path, dataset):
    full = run_training(
        make_cfg(tmp_path / "full", "+exp=smoke"), tmp_path / "full" / "run", dataset=dataset
    )
    part = make_cfg(tmp_path / "part", "+exp=smoke", "train.stop_after=2")
    first = run_training(part, tmp_path / "part" / "run1", dataset=dataset)
    assert first["steps"] == 2
    resumed = run_training(
        make_cfg(tmp_path / "part", "+exp=smoke", "resume=true"),
        tmp_path / "part" / "run2",
        dataset=dataset,
    )
    assert resumed["steps"] == full["steps"]
    tf, tr = theta_of(full["checkpoint"]), theta_of(resumed["checkpoint"])
    for m in tf:
        torch.testing.assert_close(tf[m], tr[m], rtol=0, atol=0)
    assert {k: full[k] for k in METRIC_KEYS} == {k: resumed[k] for k in METRIC_KEYS}


def test_save_load_identity(tmp_path, dataset):
    from coactive_torch.learning.factory import build

    result = run_training(make_cfg(tmp_path, "+exp=smoke"), tmp_path / "run", dataset=dataset)
    ck = load_checkpoint(result["checkpoint"])
    run = build(ck.meta["config"], dataset)
    run.learner.load_state_dict(ck.state["learner"])
    again = run.learner.state_dict()
    for key in ("grounder", "planner"):
        for name, value in ck.state["learner"][key].items():
            if isinstance(value, torch.Tensor):
                torch.testing.assert_close(again[key][name], value, rtol=0, atol=0)
    ins = dataset.test[0]
    ctx = dataset.context(ins.task.scene_id)
    fresh = build(ck.meta["config"], dataset)
    fresh.learner.load_state_dict(ck.state["learner"])
    x, y = run.learner.act(ins.task, ctx), fresh.learner.act(ins.task, ctx)
    assert x.sequence == y.sequence
    torch.testing.assert_close(x.trajectory.q, y.trajectory.q, rtol=0, atol=0)


def test_missing_and_corrupt_checkpoints_are_clear_errors(tmp_path, dataset):
    with pytest.raises(CheckpointError, match="not found"):
        evaluate_checkpoint(tmp_path / "nothing.pt")
    result = run_training(make_cfg(tmp_path, "+exp=smoke"), tmp_path / "run", dataset=dataset)
    pt = Path(result["checkpoint"])
    data = bytearray(pt.read_bytes())
    data[len(data) // 2] ^= 0xFF
    pt.write_bytes(bytes(data))
    with pytest.raises(CheckpointError, match="corrupt checkpoint"):
        evaluate_checkpoint(pt)
    pt.write_bytes(bytes(data[:100]))
    with pytest.raises(CheckpointError):
        evaluate_checkpoint(pt)


@pytest.mark.slow  # two CLI subprocesses; the errors they print are raised in-process above
def test_missing_and_corrupt_checkpoints_exit_2_on_the_command_line(tmp_path):
    pt = tmp_path / "step_000004.pt"
    pt.write_bytes(b"not a checkpoint")
    res = subprocess.run(
        [
            sys.executable,
            "-m",
            "coactive_torch.eval",
            f"checkpoint={pt}",
            f"hydra.run.dir={tmp_path / 'ev'}",
        ],
        capture_output=True,
        text=True,
        timeout=300,
    )
    assert res.returncode == 2 and "error:" in res.stderr and "Traceback" not in res.stderr
    res = subprocess.run(
        [
            sys.executable,
            "-m",
            "coactive_torch.train",
            "resume=true",
            f"checkpoint_dir={tmp_path / 'empty'}",
            f"hydra.run.dir={tmp_path / 'r'}",
        ],
        capture_output=True,
        text=True,
        timeout=300,
    )
    assert res.returncode == 2 and "no checkpoint" in res.stderr


@pytest.mark.slow  # a training subprocess; tests/test_config.py runs the command line
def test_train_command_prints_json_last_line(tmp_path):
    res = subprocess.run(
        [
            sys.executable,
            "-m",
            "coactive_torch.train",
            "+exp=smoke",
            "train.train_limit=1",
            "train.test_limit=1",
            f"checkpoint_dir={tmp_path / 'ckpt'}",
            f"hydra.run.dir={tmp_path / 'run'}",
        ],
        capture_output=True,
        text=True,
        timeout=600,
    )
    assert res.returncode == 0, res.stderr[-2000:]
    last = json.loads(res.stdout.strip().splitlines()[-1])
    for k in (*METRIC_KEYS, "checkpoint", "run_dir"):
        assert k in last
    assert_ambiguous_accuracy(last)
    assert Path(last["checkpoint"]).exists() and last["run_dir"] == str(tmp_path / "run")


def test_checkpoint_bytes_depend_on_the_state_content_alone(tmp_path):
    """Equal states built differently (strings from a loaded file or from code, shared or separate
    tensors and lists, keys in another order) save to identical ``.pt`` bytes."""
    import json

    import torch

    from coactive_torch.learning.checkpoint import save_checkpoint

    w = torch.arange(6, dtype=torch.float64)
    shared = [1, 2]
    a = {
        "step": 3,
        "blame": {"lang": 1, "plan": 2},
        "theta": w,
        "view": w[:3],
        "x": shared,
        "y": shared,
    }
    loaded = json.loads('{"blame": {"plan": 2, "lang": 1}, "step": 3}')
    b = {"y": [1, 2], "x": [1, 2], "view": w[:3].clone(), "theta": w.clone(), **loaded}
    pa = save_checkpoint(tmp_path / "a", 1, a, {})
    pb = save_checkpoint(tmp_path / "b", 1, b, {})
    assert pa.read_bytes() == pb.read_bytes()
    c = dict(a, step=4)
    assert save_checkpoint(tmp_path / "c", 1, c, {}).read_bytes() != pa.read_bytes()
    with pytest.raises(TypeError, match="sets have no canonical order"):
        save_checkpoint(tmp_path / "d", 1, {"tags": {"b", "a"}}, {})
