"""``eval`` on data the checkpoint was not trained on: named on purpose, reported, not enforced."""

from __future__ import annotations

import math

import pytest
import yaml
from hydra import compose, initialize_config_dir

from coactive_torch.errors import DataError
from coactive_torch.eval import evaluate_checkpoint
from coactive_torch.train import run_training
from coactive_torch.world.paths import CONF_DIR, INSTRUCTIONS_DIR


@pytest.fixture(scope="module")
def trained(tmp_path_factory, dataset):
    """A one-interaction run (test_limit 1) and a file of other instructions.

    Two re-worded test instructions and a wild request whose gold is empty (nothing to do).
    """
    tmp = tmp_path_factory.mktemp("other_data")
    with initialize_config_dir(config_dir=str(CONF_DIR), version_base="1.3"):
        cfg = compose(
            config_name="config",
            overrides=[
                "+exp=smoke",
                "train.train_limit=1",
                "train.test_limit=1",
                "train.checkpoint_every=0",
                "train.image_every=0",
                f"checkpoint_dir={tmp / 'ckpt'}",
            ],
        )
    result = run_training(cfg, tmp / "run", dataset=dataset)
    doc = yaml.safe_load((INSTRUCTIONS_DIR / "test.yaml").read_text())
    doc["instructions"] = doc["instructions"][:2]
    for i, ins in enumerate(doc["instructions"]):
        ins["id"] = f"other_{i}"
        ins["text"] = "please " + ins["text"]
    wild = yaml.safe_load((INSTRUCTIONS_DIR / "wild.yaml").read_text())["instructions"]
    doc["instructions"].append(next(i for i in wild if i["gold"] == []))
    other = tmp / "other.yaml"
    other.write_text(yaml.safe_dump(doc, sort_keys=False))
    return result, other


def test_other_data_is_evaluated_whole_and_both_fingerprints_are_reported(trained, dataset):
    result, other = trained
    # Unset keys keep the checkpoint's own data (and its fingerprint check).
    own = evaluate_checkpoint(
        result["checkpoint"], data={"scenes_dir": None, "instruction_files": None}
    )
    assert own["n"] == 1  # the training run's test_limit
    assert own["dataset_fingerprint"] == own["training_dataset_fingerprint"]
    assert own["dataset_fingerprint"] == dataset.fingerprint()
    assert own["ied"] == pytest.approx(result["ied"], abs=1e-9)

    theirs = evaluate_checkpoint(result["checkpoint"], data={"instruction_files": [str(other)]})
    assert theirs["n"] == 3  # all of it: the run's test_limit was about its own data
    assert math.isfinite(theirs["end_m"])  # over the two with a gold goal
    assert theirs["training_dataset_fingerprint"] == own["dataset_fingerprint"]
    assert theirs["dataset_fingerprint"] != own["dataset_fingerprint"]


def test_other_data_without_the_split_is_a_clear_error(trained):
    result, other = trained
    with pytest.raises(DataError, match=r"<command line>: data: the train split is empty"):
        evaluate_checkpoint(result["checkpoint"], "train", data={"instruction_files": [str(other)]})
