"""A run never writes into another run's checkpoints, refuses bad values, survives disk trouble."""

from __future__ import annotations

import copy
import errno
import functools
import json
import re
from pathlib import Path

import pytest
from hydra import compose, initialize_config_dir
from hydra.core.override_parser.overrides_parser import OverridesParser
from omegaconf import DictConfig, OmegaConf

from coactive_torch.config_schema import EvalConfig, TrainConfig, check_config
from coactive_torch.errors import CheckpointError, DataError
from coactive_torch.learning.checkpoint import load_checkpoint
from coactive_torch.learning.checkpoint_dir import claim_checkpoint_dir
from coactive_torch.train import run_training
from coactive_torch.world.paths import CONF_DIR

TINY = [
    "+exp=smoke",
    "train.train_limit=2",
    "train.test_limit=1",
    "train.checkpoint_every=1",
    "train.image_every=0",
]


def _cfg(overrides=(), name="config"):
    with initialize_config_dir(config_dir=str(CONF_DIR), version_base="1.3"):
        return compose(config_name=name, overrides=list(overrides))


def test_the_default_checkpoint_folder_is_per_config():
    def folder(*o):
        return OmegaConf.to_container(_cfg(o), resolve=True)["checkpoint_dir"]

    assert folder() == folder("train.progress=false", "planner.pool_store=/tmp/x")
    assert folder() != folder("feedback=boolean")
    assert folder() != folder("persona=hurried")
    assert folder() != folder("seed=1") and folder().startswith("checkpoints/coactive/seed0-")


@pytest.mark.slow  # three training runs; claim_checkpoint_dir's decisions are unit-tested here
def test_a_run_refuses_a_folder_holding_another_configs_checkpoints(tmp_path, dataset):
    ckpt = f"checkpoint_dir={tmp_path / 'ckpt'}"
    first = run_training(_cfg([*TINY, ckpt]), tmp_path / "a", dataset=dataset)
    before = sorted(p.name for p in (tmp_path / "ckpt").iterdir())
    with pytest.raises(CheckpointError, match=r"another run's checkpoints .*feedback\.user"):
        run_training(_cfg([*TINY, ckpt, "feedback=boolean"]), tmp_path / "b", dataset=dataset)
    assert sorted(p.name for p in (tmp_path / "ckpt").iterdir()) == before
    assert load_checkpoint(tmp_path / "ckpt").path == Path(first["checkpoint"])
    # The same run again is the same run: allowed, and it ends where the first did.
    again = run_training(_cfg([*TINY, ckpt]), tmp_path / "c", dataset=dataset)
    assert {k: again[k] for k in ("ied", "regret", "corrections")} == {
        k: first[k] for k in ("ied", "regret", "corrections")
    }


@pytest.mark.slow  # training runs; claim_checkpoint_dir's decisions are unit-tested here
def test_resume_refuses_another_config_and_names_the_keys(tmp_path, dataset):
    ckpt = f"checkpoint_dir={tmp_path / 'ckpt'}"
    run_training(_cfg([*TINY, ckpt, "train.stop_after=1"]), tmp_path / "a", dataset=dataset)
    for override, key in (
        ("feedback=boolean", "feedback.user._target_"),
        ("seed=3", "seed"),
        ("learning.k=2", "learning.k"),
        ("attribution=heuristic", "attribution.mode"),
        ("learning=batch", "learning.mode"),
    ):
        with pytest.raises(CheckpointError, match=rf"saved under another config .*{key}"):
            run_training(
                _cfg([*TINY, ckpt, "resume=true", override]), tmp_path / "b", dataset=dataset
            )
    # More passes continue the same schedule: allowed.
    out = run_training(
        _cfg([*TINY, ckpt, "resume=true", "train.passes=2"]), tmp_path / "c", dataset=dataset
    )
    assert out["steps"] == 4


@pytest.mark.parametrize(
    "override, key",
    [
        ("learning.lr_lang=nan", "learning.lr_lang"),
        ("learning.lr_plan=-1", "learning.lr_plan"),
        ("train.passes=0", "train.passes"),
        ("train.passes=-1", "train.passes"),
        ("train.passes=1000000000", "train.passes"),
        ("train.train_limit=-1", "train.train_limit"),
        ("train.train_limit=0", "train.train_limit"),
        ("train.test_limit=-1", "train.test_limit"),
        ("feedback.noise.fraction=nan", "feedback.noise.fraction"),
        ("feedback.noise.fraction=2", "feedback.noise.fraction"),
        ("seed=-1", "seed"),
        ("learning.mode=foo", "learning.mode"),
        ("planner.k=0", "planner.k"),
        ("attribution.mode=both", "attribution.mode"),
        ("name=../../x", "name"),
        ("+train.pasess=2", "train.pasess"),
    ],
)
def test_values_out_of_range_are_refused_before_any_work(override, key):
    with pytest.raises(DataError, match=f"<command line>: {re.escape(key)}: "):
        check_config(_with_override("config", override), TrainConfig, source="<command line>")


@pytest.mark.parametrize("override", ["limit=-1", "limit=0", "split=validation"])
def test_eval_values_out_of_range_are_refused(override):
    with pytest.raises(DataError, match=r"<command line>: (limit|split): "):
        check_config(_with_override("eval", override), EvalConfig, source="<command line>")


@functools.cache
def _plain_defaults(name: str) -> dict:
    overrides = ["checkpoint=x"] if name == "eval" else []
    return OmegaConf.to_container(_cfg(overrides, name=name))


def _with_override(name: str, override: str) -> DictConfig:
    """The default config with one ``key=value`` (``+key=value``) applied as Hydra would read it.

    Composed once per config name: a Hydra compose costs ≈ 0.3 s, and what is tested here is
    ``check_config``; that the command line reaches it is tested in ``test_config.py``.
    """
    parsed = OverridesParser.create().parse_override(override)
    cfg = OmegaConf.create(copy.deepcopy(_plain_defaults(name)))
    OmegaConf.update(cfg, parsed.key_or_group, parsed.value(), force_add=True)
    return cfg


def test_claiming_a_folder_compares_run_identities(tmp_path):
    """Another config's folder is refused, the same config's reused; resume lists the keys."""
    from coactive_torch.learning.checkpoint import save_checkpoint

    mine = OmegaConf.to_container(_cfg(TINY), resolve=True)
    save_checkpoint(tmp_path, 2, {"learner": {}}, {"config": mine})
    assert claim_checkpoint_dir(tmp_path, mine, resume=False) is None
    assert claim_checkpoint_dir(tmp_path, mine, resume=True).name == "step_000002.pt"
    moved = {**mine, "train": {**mine["train"], "progress": True, "stop_after": 1}}
    assert claim_checkpoint_dir(tmp_path, moved, resume=True).name == "step_000002.pt"
    other = OmegaConf.to_container(_cfg([*TINY, "feedback=boolean", "seed=4"]), resolve=True)
    with pytest.raises(CheckpointError, match=r"another run's checkpoints .*feedback\.user"):
        claim_checkpoint_dir(tmp_path, other, resume=False)
    with pytest.raises(CheckpointError, match=r"another config .*feedback\.user.*seed"):
        claim_checkpoint_dir(tmp_path, other, resume=True)
    longer = OmegaConf.to_container(_cfg([*TINY, "train.passes=3"]), resolve=True)
    with pytest.raises(CheckpointError, match=r"another run's checkpoints .*train\.passes"):
        claim_checkpoint_dir(tmp_path, longer, resume=False)
    assert claim_checkpoint_dir(tmp_path, longer, resume=True) is not None  # more passes: safe
    with pytest.raises(CheckpointError, match="holds no checkpoint"):
        claim_checkpoint_dir(tmp_path / "empty", mine, resume=True)


def test_a_dataset_without_a_split_is_refused():
    from coactive_torch.train import _check_splits

    class OnlyTrain:
        def split(self, name):
            return ["an instruction"] if name == "train" else []

    with pytest.raises(DataError, match="no test instructions"):
        _check_splits(OnlyTrain(), {"data": {"instruction_files": ["train.yaml"]}})


@pytest.mark.slow  # loads a dataset of its own (~5 s); the split check is unit-tested here
def test_a_run_without_test_instructions_is_refused(tmp_path):
    from coactive_torch.world.paths import INSTRUCTIONS_DIR

    train_only = f"data.instruction_files=[{INSTRUCTIONS_DIR / 'train.yaml'}]"
    with pytest.raises(DataError, match="no test instructions"):
        run_training(_cfg([*TINY, train_only, f"checkpoint_dir={tmp_path}"]), tmp_path / "r")


def test_an_unwritable_checkpoint_folder_fails_before_training(tmp_path):
    blocker = tmp_path / "a_file"
    blocker.write_text("")
    with pytest.raises(CheckpointError, match=r"checkpoint_dir .*a_file/ckpt is not writable"):
        claim_checkpoint_dir(blocker / "ckpt", {}, resume=False)


def test_stale_temporaries_are_removed_and_others_kept(tmp_path):
    for name in (".step_000003.pt.abc123.tmp", ".latest.json.x9.tmp", "notes.tmp", "keep.txt"):
        (tmp_path / name).write_text("x")
    claim_checkpoint_dir(tmp_path, {}, resume=False)
    assert sorted(p.name for p in tmp_path.iterdir()) == ["keep.txt", "notes.tmp"]


def test_a_failed_write_ends_the_run_clearly_and_keeps_the_last_checkpoint(
    tmp_path, dataset, monkeypatch
):
    import coactive_torch.learning.checkpoint as checkpoint

    real = checkpoint.atomic_write_bytes
    calls = {"n": 0}

    def disk_fills_up(path, data, **kw):
        calls["n"] += 1
        if calls["n"] >= 2:
            raise OSError(errno.ENOSPC, "No space left on device", str(path))
        real(path, data, **kw)

    monkeypatch.setattr(checkpoint, "atomic_write_bytes", disk_fills_up)
    with pytest.raises(CheckpointError, match=r"a write failed \(No space left on device"):
        run_training(
            _cfg([*TINY, f"checkpoint_dir={tmp_path / 'ckpt'}"]), tmp_path / "run", dataset=dataset
        )
    assert load_checkpoint(tmp_path / "ckpt").meta["step"] == 1  # the last good one, intact
    record = json.loads((tmp_path / "run" / "result.json").read_text())
    assert record["steps"] >= 1 and "No space left" in record["error"]


def test_a_number_too_large_for_its_field_is_a_clear_error():
    """Found by the metadata fuzz: OmegaConf raised a bare OverflowError."""
    cfg = OmegaConf.create(OmegaConf.to_container(_cfg(), resolve=True))
    cfg.planner.initial_weights = None
    plain = OmegaConf.to_container(cfg)
    plain["planner"]["initial_weights"] = {"path_length": 10**400}
    with pytest.raises(DataError, match=r"planner\.initial_weights"):
        check_config(OmegaConf.create(plain), TrainConfig, source="x.json")
