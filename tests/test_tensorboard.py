"""TensorBoard records: the HParams plugin's summaries and the per-feature θ_plan curves."""

from __future__ import annotations

from pathlib import Path

import numpy as np
import pytest
from hydra import compose, initialize_config_dir

from coactive_torch.learning.checkpoint import load_checkpoint
from coactive_torch.learning.evaluate import METRIC_KEYS
from coactive_torch.learning.logger import MemoryLogger, TensorBoardLogger, hparam_value
from coactive_torch.planning.cost.features import FEATURE_NAMES
from coactive_torch.train import CONF_DIR, HPARAM_KEYS, run_training


def accumulate(log_dir: Path):
    """An EventAccumulator over ``log_dir``, loaded (every scalar kept)."""
    from tensorboard.backend.event_processing.event_accumulator import EventAccumulator

    ev = EventAccumulator(str(log_dir), size_guidance={"scalars": 0, "images": 1})
    ev.Reload()
    return ev


def hparams_records(ev) -> tuple:
    """The (experiment, session start info, session end info) protos the run wrote."""
    from tensorboard.plugins.hparams import metadata

    content = ev.PluginTagToContent(metadata.PLUGIN_NAME)
    assert set(content) == {
        metadata.EXPERIMENT_TAG,
        metadata.SESSION_START_INFO_TAG,
        metadata.SESSION_END_INFO_TAG,
    }
    return (
        metadata.parse_experiment_plugin_data(content[metadata.EXPERIMENT_TAG]),
        metadata.parse_session_start_info_plugin_data(content[metadata.SESSION_START_INFO_TAG]),
        metadata.parse_session_end_info_plugin_data(content[metadata.SESSION_END_INFO_TAG]),
    )


def test_hparam_values_become_tensorboard_types():
    assert hparam_value("a") == "a" and hparam_value(3) == 3 and hparam_value(0.5) == 0.5
    assert hparam_value(True) is True
    assert hparam_value(np.int64(4)) == 4 and type(hparam_value(np.int64(4))) is int
    assert hparam_value(None) == "None" and hparam_value([1, 2]) == "[1, 2]"


def test_tensorboard_logger_writes_hparams_and_metric_scalars(tmp_path):
    from tensorboard.plugins.hparams import api_pb2

    log = TensorBoardLogger(tmp_path)
    log.hparams(
        {"name": "coactive", "seed": 3, "lr": 0.5, "update": True, "limit": None, "k": np.int64(5)},
        {"final/ied": 12.25, "final/regret": 0.5},
        step=7,
    )
    log.close()
    ev = accumulate(tmp_path)
    exp, start, end = hparams_records(ev)
    hp = start.hparams
    assert hp["name"].string_value == "coactive" and hp["limit"].string_value == "None"
    assert (
        hp["seed"].number_value == 3 and hp["lr"].number_value == 0.5 and hp["k"].number_value == 5
    )
    assert hp["update"].number_value == 1  # torch writes a bool as a number
    assert {i.name for i in exp.hparam_infos} == {"name", "seed", "lr", "update", "limit", "k"}
    assert {m.name.tag for m in exp.metric_infos} == {"final/ied", "final/regret"}
    assert end.status == api_pb2.STATUS_SUCCESS
    # The HParams tab reads each metric from the scalar series of its tag.
    assert [(e.step, e.value) for e in ev.Scalars("final/ied")] == [(7, 12.25)]
    assert [(e.step, e.value) for e in ev.Scalars("final/regret")] == [(7, 0.5)]


def test_memory_logger_keeps_hparams_and_metric_scalars():
    log = MemoryLogger()
    log.hparams({"name": "x", "limit": None}, {"final/ied": 1.5}, step=2)
    assert log.hparam_sets == [(2, {"name": "x", "limit": "None"}, {"final/ied": 1.5})]
    assert log.scalars["final/ied"] == [(2, 1.5)]


SHORT = ["train.train_limit=2", "train.test_limit=1", "train.image_every=0"]
"""The smoke run made shorter: pictures are tested in ``test_training.py``."""


def make_cfg(tmp: Path, *overrides: str):
    with initialize_config_dir(config_dir=CONF_DIR, version_base="1.3"):
        return compose(
            config_name="config", overrides=[*overrides, f"checkpoint_dir={tmp / 'ckpt'}"]
        )


def final_theta_plan(result: dict) -> list[float]:
    return load_checkpoint(result["checkpoint"]).state["learner"]["planner"]["cost.theta"].tolist()


def test_training_run_logs_hparams_final_metrics_and_theta_plan(tmp_path, dataset):
    # Expert demonstrations move θ_plan from the first update on (co-active corrections in
    # a run this short may blame language only and leave it at its default).
    cfg = make_cfg(tmp_path, "+exp=smoke", "feedback=expert", "seed=1", *SHORT)
    result = run_training(cfg, tmp_path / "run", dataset=dataset)
    assert result["corrections"] >= 2
    ev = accumulate(tmp_path / "run" / "tb")

    exp, start, _ = hparams_records(ev)
    hp = start.hparams
    assert {i.name for i in exp.hparam_infos} == set(hp) == {name for name, _ in HPARAM_KEYS}
    assert hp["name"].string_value == cfg.name == "smoke"
    assert hp["seed"].number_value == cfg.seed == 1
    assert hp["feedback.user"].string_value == "ExpertUser"
    assert hp["persona"].string_value == cfg.persona.name
    assert hp["attribution.mode"].string_value == cfg.attribution.mode
    assert hp["learning.mode"].string_value == "online"
    assert hp["learning.lr_plan"].number_value == cfg.learning.lr_plan
    assert hp["train.passes"].number_value == cfg.train.passes
    metric_tags = {m.name.tag for m in exp.metric_infos}
    assert metric_tags == {
        *(f"final/{k}" for k in METRIC_KEYS),
        "final/corrections",
        "final/regret",
    }

    expected = {
        **{f"final/{k}": result[k] for k in METRIC_KEYS},
        "final/corrections": result["corrections"],
        "final/regret": result["regret"],
    }
    for tag, value in expected.items():
        (only,) = ev.Scalars(tag)
        assert only.step == result["steps"], tag
        assert only.value == pytest.approx(value, rel=1e-6, abs=1e-6), tag  # scalars are float32

    # θ_plan weight by weight, one point per update; the last is the checkpoint's
    # (float32 both: exact), and θ did move during the run.
    theta = final_theta_plan(result)
    assert len(theta) == len(FEATURE_NAMES)
    logged = {name: ev.Scalars(f"theta_plan/{name}") for name in FEATURE_NAMES}
    for i, name in enumerate(FEATURE_NAMES):
        assert len(logged[name]) == result["corrections"], name
        assert logged[name][-1].value == theta[i], name
    assert [s[0].value for s in logged.values()] != theta


def test_batch_run_logs_theta_plan_after_the_final_flush(tmp_path, dataset):
    # Two demonstrations, a batch of 10: θ moves only in the flush at the end of the run.
    cfg = make_cfg(
        tmp_path,
        "+exp=batch",
        "feedback=expert",
        "train.passes=1",
        "train.train_limit=2",
        "train.test_limit=1",
        "train.eval_every=0",
        "train.checkpoint_every=0",
        "train.image_every=0",
        "train.progress=false",
    )
    result = run_training(cfg, tmp_path / "run", dataset=dataset)
    ev = accumulate(tmp_path / "run" / "tb")
    theta = final_theta_plan(result)
    logged = [ev.Scalars(f"theta_plan/{name}") for name in FEATURE_NAMES]
    assert [s[-1].step for s in logged] == [result["steps"]] * len(FEATURE_NAMES)
    assert [s[-1].value for s in logged] == theta
    assert [s[-2].value for s in logged] != theta  # the flush moved θ: the point is not a repeat


def test_only_a_finished_schedule_logs_hparams(tmp_path, dataset):
    from tensorboard.plugins.hparams import metadata

    stopped = run_training(
        make_cfg(tmp_path, "+exp=smoke", *SHORT, "train.stop_after=1"),
        tmp_path / "run1",
        dataset=dataset,
    )
    assert stopped["steps"] == 1
    ev = accumulate(tmp_path / "run1" / "tb")
    assert not any(t.startswith("final/") for t in ev.Tags()["scalars"])
    with pytest.raises(KeyError):  # no summary of the hparams plugin in the file
        ev.PluginTagToContent(metadata.PLUGIN_NAME)
    resumed = run_training(
        make_cfg(tmp_path, "+exp=smoke", *SHORT, "resume=true"), tmp_path / "run2", dataset=dataset
    )
    ev = accumulate(tmp_path / "run2" / "tb")
    _, start, _ = hparams_records(ev)
    assert start.hparams["name"].string_value == "smoke"
    (corrections,) = ev.Scalars("final/corrections")
    assert corrections.value == resumed["corrections"] and corrections.step == resumed["steps"]
