"""Property-based fuzzing of command-line overrides and checkpoint metadata.

Every input ends in success or in the project's clear error (``DataError``/``CheckpointError``,
or Hydra's composition error for an override it cannot parse): never another exception,
never a hang (each example has a deadline).
"""

from __future__ import annotations

import json
from pathlib import Path

import pytest
from hydra import compose, initialize_config_dir
from hydra.errors import HydraException
from hypothesis import HealthCheck, given, settings
from hypothesis import strategies as st
from omegaconf import OmegaConf

from coactive_torch.config_schema import TrainConfig, check_config
from coactive_torch.errors import CheckpointError, DataError
from coactive_torch.eval import checkpoint_config
from coactive_torch.learning.checkpoint import load_checkpoint, metadata_digest, save_checkpoint
from coactive_torch.world.paths import CONF_DIR

KEYS = (
    "seed",
    "name",
    "resume",
    "train.passes",
    "train.eval_every",
    "train.train_limit",
    "train.test_limit",
    "train.stop_after",
    "learning.mode",
    "learning.lr_lang",
    "learning.lr_plan",
    "learning.batch_size",
    "learning.k",
    "planner.k",
    "planner.candidates",
    "planner.seed",
    "attribution.mode",
    "attribution.lr",
    "feedback.noise.fraction",
    "feedback.noise.adversarial",
    "data.scenes_dir",
    "trusted_targets",
    "train.pasess",
)

override_values = st.one_of(
    st.integers(min_value=-(10**30), max_value=10**30).map(str),
    st.floats(allow_nan=True, allow_infinity=True).map(repr),
    st.sampled_from(["nan", "inf", "-inf", "true", "false", "null", "maybe", "[]", "[1,2]", "{}"]),
    st.text(alphabet=st.characters(blacklist_categories=("Cs",)), max_size=12),
)


@settings(
    max_examples=12,
    deadline=5000,
    suppress_health_check=[HealthCheck.too_slow, HealthCheck.function_scoped_fixture],
)
@given(key=st.sampled_from(KEYS), value=override_values, add=st.booleans())
def test_any_override_is_accepted_or_refused_clearly(key, value, add):
    override = f"{'+' if add else ''}{key}={value}"
    try:
        with initialize_config_dir(config_dir=str(CONF_DIR), version_base="1.3"):
            cfg = compose(config_name="config", overrides=[override])
    except HydraException:
        return  # Hydra's own message (the app exits 2 for it: config_schema.HydraApp)
    try:
        check_config(cfg, TrainConfig, source="<command line>")
    except DataError as exc:
        assert str(exc).startswith("<command line>: ")


@pytest.fixture(scope="module")
def saved(tmp_path_factory) -> Path:
    with initialize_config_dir(config_dir=str(CONF_DIR), version_base="1.3"):
        cfg = compose(config_name="config", overrides=["+exp=smoke"])
    directory = tmp_path_factory.mktemp("ckpt")
    save_checkpoint(
        directory,
        1,
        {"learner": {}},
        {"config": OmegaConf.to_container(cfg, resolve=True), "dataset_fingerprint": "x"},
    )
    return directory


json_values = st.recursive(
    st.one_of(
        st.none(),
        st.booleans(),
        st.integers(min_value=-(10**400), max_value=10**400),
        st.floats(allow_nan=True, allow_infinity=True),
        st.text(max_size=20),
        st.sampled_from(["${oc.env:HOME}", "subprocess.Popen", "step_000001.pt", "../x"]),
    ),
    lambda children: st.one_of(
        st.lists(children, max_size=4),
        st.dictionaries(st.sampled_from(["_target_", "k", "mode", "_args_", "x"]), children),
    ),
    max_leaves=12,
)


def _paths(node, prefix=()):
    yield prefix
    if isinstance(node, dict):
        for k, v in node.items():
            yield from _paths(v, (*prefix, k))


@settings(
    max_examples=25,
    deadline=5000,
    suppress_health_check=[HealthCheck.too_slow, HealthCheck.function_scoped_fixture],
)
@given(data=st.data(), value=json_values)
def test_any_edit_of_checkpoint_metadata_is_refused_clearly(saved, data, value):
    """An edit with the checksum recomputed (anyone can): loaded and verified, or refused."""
    meta_file = saved / "step_000001.json"
    original = meta_file.read_text()
    meta = json.loads(original)
    paths = sorted(_paths(meta), key=str)
    where = data.draw(st.sampled_from(paths))
    if where == ():
        meta = value
    else:
        node = meta
        for k in where[:-1]:
            node = node[k]
        node[where[-1]] = value
    if isinstance(meta, dict):
        meta["meta_sha256"] = metadata_digest(meta)
    try:
        meta_file.write_text(json.dumps(meta))
        try:
            ck = load_checkpoint(saved)
            cfg = checkpoint_config(ck.meta, source=str(meta_file))
            assert isinstance(cfg, dict)
        except (CheckpointError, DataError) as exc:
            assert str(meta_file.parent) in str(exc) or str(meta_file) in str(exc)
    finally:
        meta_file.write_text(original)


@settings(max_examples=15, deadline=2000)
@given(value=json_values)
def test_any_latest_json_is_followed_only_to_its_own_folder(tmp_path_factory, value):
    directory = tmp_path_factory.mktemp("latest")
    (directory / "latest.json").write_text(json.dumps(value))
    with pytest.raises(CheckpointError, match=str(directory)):
        load_checkpoint(directory)  # a name that fits is a missing file here
