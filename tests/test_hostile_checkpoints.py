"""Checkpoints and configs as hostile input: nothing in them runs code, nothing is lost."""

from __future__ import annotations

import copy
import hashlib
import io
import json
from pathlib import Path

import pytest
import torch
from hydra import compose, initialize_config_dir
from omegaconf import OmegaConf

from coactive_torch.errors import CheckpointError, DataError
from coactive_torch.eval import evaluate_checkpoint
from coactive_torch.learning.checkpoint import (
    Checkpoint,
    load_checkpoint,
    metadata_digest,
    restore,
    save_checkpoint,
)
from coactive_torch.learning.targets import PROJECT_TARGETS, find_targets
from coactive_torch.world.paths import CONF_DIR


def _config(overrides=()) -> dict:
    with initialize_config_dir(config_dir=str(CONF_DIR), version_base="1.3"):
        cfg = compose(config_name="config", overrides=["+exp=smoke", *overrides])
    return OmegaConf.to_container(cfg, resolve=True)


def _save(directory: Path, config: dict, *, step: int = 4, state=None, fingerprint="x") -> Path:
    return save_checkpoint(
        directory,
        step,
        state if state is not None else {"learner": {}},
        {"config": config, "name": config["name"], "dataset_fingerprint": fingerprint},
    )


PAYLOADS = {
    # Each would create ``marker`` if it were called (Hydra's own block-list stops Popen and
    # os.system, not these).
    "grounding": lambda marker: {
        "_target_": "shutil.copyfile",
        "_args_": [__file__, str(marker)],
    },
    "attribution": lambda marker: {
        "_target_": "shutil.copyfile",
        "_args_": [__file__, str(marker)],
    },
    "feedback.user": lambda marker: {
        "_target_": "shutil.copyfile",
        "_args_": [__file__, str(marker)],
    },
    "planner.initial_weights": lambda marker: {
        "_target_": "pathlib.Path.touch",
        "_args_": [str(marker)],
    },
}


def _inject(config: dict, where: str, payload: dict) -> dict:
    config = copy.deepcopy(config)
    *parents, leaf = where.split(".")
    node = config
    for p in parents:
        node = node[p]
    node[leaf] = payload
    return config


@pytest.mark.parametrize("where", sorted(PAYLOADS))
def test_a_checkpoint_config_cannot_run_code(tmp_path, where, dataset):
    """A forged checkpoint that passes every other check (checksums, dataset fingerprint)."""
    marker = tmp_path / "PWNED"
    config = _inject(_config(), where, PAYLOADS[where](marker))
    _save(tmp_path / "ckpt", config, fingerprint=dataset.fingerprint())
    with pytest.raises(DataError, match=r"is not a registered target") as info:
        evaluate_checkpoint(tmp_path / "ckpt")
    assert where in str(info.value) and "step_000004.json" in str(info.value)
    assert not marker.exists()


def test_a_checkpoints_trusted_targets_do_not_widen_the_allow_list(tmp_path):
    marker = tmp_path / "PWNED"
    config = _inject(_config(), "grounding", PAYLOADS["grounding"](marker))
    config["trusted_targets"] = ["shutil.copyfile"]
    _save(tmp_path / "ckpt", config)
    with pytest.raises(DataError, match=r"shutil\.copyfile"):
        evaluate_checkpoint(tmp_path / "ckpt")
    assert not marker.exists()


def test_every_shipped_target_is_on_the_allow_list():
    """The allow-list and the shipped groups stay in step (a new part must be registered)."""
    for f in sorted(Path(CONF_DIR).rglob("*.yaml")):
        for where, value in find_targets(OmegaConf.to_container(OmegaConf.load(f))):
            assert value in PROJECT_TARGETS, (f, where, value)


def test_latest_json_names_only_a_file_in_its_own_folder(tmp_path):
    evil = tmp_path / "evil"
    _save(evil, _config())
    innocent = tmp_path / "innocent"
    innocent.mkdir()
    for record in (
        {"checkpoint": "../evil/step_000004.pt"},
        {"checkpoint": str(evil / "step_000004.pt")},
        {"checkpoint": 123},
        ["step_000004.pt"],
    ):
        (innocent / "latest.json").write_text(json.dumps(record))
        with pytest.raises(CheckpointError, match=r"latest\.json: checkpoint: expected a file"):
            load_checkpoint(innocent)


def test_the_checksum_covers_the_metadata(tmp_path):
    pt = _save(tmp_path, _config())
    meta_file = pt.with_suffix(".json")
    meta = json.loads(meta_file.read_text())
    assert load_checkpoint(tmp_path).meta == meta
    meta["config"]["learning"]["lr_plan"] = 1000.0
    meta_file.write_text(json.dumps(meta))
    with pytest.raises(CheckpointError, match="corrupt metadata"):
        load_checkpoint(tmp_path)
    meta_file.write_text("[1, 2]")
    with pytest.raises(CheckpointError, match="expected a JSON object"):
        load_checkpoint(tmp_path)
    meta_file.write_text("[" * 100_000)
    with pytest.raises(CheckpointError, match="unreadable"):
        load_checkpoint(tmp_path)


def _forge(directory: Path, state: dict, config: dict, fingerprint: str = "x") -> None:
    """A checkpoint written by hand, with valid checksums (anyone can compute them)."""
    buf = io.BytesIO()
    torch.save(state, buf)
    directory.mkdir(parents=True, exist_ok=True)
    (directory / "step_000001.pt").write_bytes(buf.getvalue())
    meta = {
        "config": config,
        "step": 1,
        "format_version": 2,
        "sha256": hashlib.sha256(buf.getvalue()).hexdigest(),
        "file": "step_000001.pt",
        "dataset_fingerprint": fingerprint,
    }
    meta["meta_sha256"] = metadata_digest(meta)
    (directory / "step_000001.json").write_text(json.dumps(meta))
    (directory / "latest.json").write_text(json.dumps({"checkpoint": "step_000001.pt"}))


def test_nan_weights_are_neither_saved_nor_loaded(tmp_path):
    bad = {"learner": {"planner": {"theta": torch.tensor([1.0, float("nan")])}}}
    with pytest.raises(CheckpointError, match=r"NaN or inf at state\.learner\.planner\.theta"):
        _save(tmp_path / "a", _config(), state=bad)
    assert not (tmp_path / "a" / "latest.json").exists()
    _forge(tmp_path / "b", bad, _config())
    with pytest.raises(CheckpointError, match=r"NaN or inf at state\.learner\.planner\.theta"):
        load_checkpoint(tmp_path / "b")


def test_state_that_does_not_fit_is_a_checkpoint_error(tmp_path, dataset):
    from coactive_torch.learning.factory import build

    learner = build(_config(), dataset).learner
    for state in ({"learner": 5}, {}, {"learner": {"grounder": 3}}, {"learner": {}}):
        ck = Checkpoint(state=state, meta={}, path=tmp_path / "step_000001.pt")
        with pytest.raises(CheckpointError, match=r"step_000001\.pt: state\.learner"):
            restore(ck, "learner", learner.load_state_dict)


def test_resuming_from_a_checkpoint_whose_state_does_not_fit_is_a_clear_error(tmp_path, dataset):
    from coactive_torch.train import run_training

    overrides = ["train.train_limit=1", f"checkpoint_dir={tmp_path / 'c'}"]
    _forge(tmp_path / "c", {"learner": {}, "loop": 5}, _config(overrides), dataset.fingerprint())
    with initialize_config_dir(config_dir=str(CONF_DIR), version_base="1.3"):
        cfg = compose(config_name="config", overrides=["+exp=smoke", *overrides, "resume=true"])
    with pytest.raises(CheckpointError, match=r"step_000001\.pt: state\.learner"):
        run_training(cfg, tmp_path / "run", dataset=dataset)
