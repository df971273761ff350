"""The language study: each grounder on the test split and the wild set, and its tables."""

from __future__ import annotations

import json
from pathlib import Path

import pytest
import yaml

from coactive_torch.experiments import language as L
from coactive_torch.experiments.__main__ import main
from coactive_torch.experiments.aggregate import mean_ci
from coactive_torch.world.paths import INSTRUCTIONS_DIR, SCENES_DIR


def _subset(source: str, dest: Path, keep) -> Path:
    """An instruction file holding the items of ``source`` that ``keep`` selects."""
    data = yaml.safe_load((INSTRUCTIONS_DIR / source).read_text())
    data["instructions"] = [i for n, i in enumerate(data["instructions"]) if keep(n, i)]
    dest.write_text(yaml.safe_dump(data, sort_keys=False))
    return dest


def test_the_study_scores_each_grounder_as_the_language_evaluation_does(tmp_path):
    """Untrained and supervised rows equal an independent evaluation; abstentions are counted
    on the out-of-vocabulary items only; per-tag IEDs average the items with that tag."""
    from coactive_torch.data.dataset import load_dataset
    from coactive_torch.language.model import LanguageGrounder
    from coactive_torch.language.supervised import evaluate_ied, train_supervised

    train = _subset("train.yaml", tmp_path / "train.yaml", lambda n, _: n < 6)
    test = _subset("test.yaml", tmp_path / "test.yaml", lambda n, _: n < 4)
    oov = [0]

    def wild_keep(n: int, item: dict) -> bool:
        if L.OUT_OF_VOCABULARY in item.get("tags", ()):
            oov[0] += 1
            return oov[0] <= 3
        return n < 4

    wild = _subset("wild.yaml", tmp_path / "wild.yaml", wild_keep)
    study = L.language_study(
        scenes=SCENES_DIR, train_file=train, test_file=test, wild_file=wild, epochs=1
    )
    json.dumps(study)  # JSON-ready
    assert [k for k, *_ in L.GROUNDERS] == list(study["grounders"])
    ds = load_dataset(SCENES_DIR, [train, test, wild])
    try:
        items = [*ds.train, *ds.test]
        by_file = {f: [i for i in items if Path(i.source) == f] for f in (train, test, wild)}
        plain = LanguageGrounder()
        row = study["grounders"]["untrained"]
        assert row["test"] == evaluate_ied(plain, by_file[test], ds.context)
        assert row["wild"] == evaluate_ied(plain, by_file[wild], ds.context)
        oov_items = [i for i in by_file[wild] if L.OUT_OF_VOCABULARY in i.tags]
        assert row["out_of_vocabulary"] == len(oov_items) == 3
        assert row["abstained"] == sum(
            not plain.ground(i.task, ds.context(i.task.scene_id)).understood for i in oov_items
        )
        tag = next(iter(row["wild_by_tag"]))
        tagged = [i for i in by_file[wild] if tag in i.tags]
        assert row["wild_by_tag"][tag] == evaluate_ied(plain, tagged, ds.context)
        trained = LanguageGrounder()
        train_supervised(trained, by_file[train], ds, epochs=1, lr=1.0, seed=0)
        assert study["grounders"]["supervised"]["test"] == evaluate_ied(
            trained, by_file[test], ds.context
        )
        assert "wild_by_tag" not in study["grounders"]["supervised"]
        untemplated = LanguageGrounder(noun_template=False)
        train_supervised(untemplated, by_file[train], ds, epochs=1, lr=1.0, seed=0)
        assert study["grounders"]["supervised_no_noun_template"]["wild"] == evaluate_ied(
            untemplated, by_file[wild], ds.context
        )
        assert study["grounders"]["supervised"]["label"].startswith(
            "supervised on the train split (1 epochs"
        )
    finally:
        ds.close()
    assert study["coactive"] == []


STUDY = {
    "grounders": {
        "untrained": {
            "label": "untrained",
            "test": 70.0,
            "wild": 60.0,
            "wild_by_tag": {"typo": 80.0, "out_of_vocabulary": 50.0},
            "abstained": 3,
            "out_of_vocabulary": 4,
        },
        "supervised": {"label": "supervised", "test": 75.0, "wild": 58.25},
    },
    "coactive": [
        {"checkpoint": "a", "test": 76.0, "wild": 70.0},
        {"checkpoint": "b", "test": 80.0, "wild": 74.0},
    ],
}


def test_the_tables_keep_the_grounders_order_and_summarise_the_checkpoints():
    lines = L.language_markdown(STUDY, indent="  ")
    rows = [line.strip() for line in lines if line.strip().startswith("| ") and "---" not in line]
    assert rows[1:4] == [
        "| untrained | 70.0 | 60.0 |",
        "| supervised | 75.0 | 58.2 |",
        f"| co-active (this study's 2 checkpoints) | {mean_ci([76.0, 80.0])[0]:.1f} ± "
        f"{mean_ci([76.0, 80.0])[1]:.1f} | {mean_ci([70.0, 74.0])[0]:.1f} ± "
        f"{mean_ci([70.0, 74.0])[1]:.1f} (min 70.0, max 74.0) |",
    ]
    assert "| typos | 80.0 |" in rows and "| out of vocabulary | 50.0 |" in rows
    assert rows[-1] == "| out-of-vocabulary requests abstained on | 3 of 4 (75 %) |"


def test_the_marker_becomes_the_tables_or_goes(tmp_path):
    notes = ["before", "  " + L.MARKER, "after"]
    assert L.fill_marker(notes, tmp_path) == ["before", "after"]  # no language.json yet
    (tmp_path / L.FILE).write_text(json.dumps(STUDY))
    filled = L.fill_marker(notes, tmp_path)
    assert filled[0] == "before" and filled[-1] == "after"
    assert "  | untrained | 70.0 | 60.0 |" in filled


def test_a_missing_checkpoint_is_named(tmp_path):
    with pytest.raises(SystemExit, match=r"no checkpoint at .*nowhere"):
        main(["language", "--out", str(tmp_path), "--checkpoints", str(tmp_path / "nowhere")])
    with pytest.raises(SystemExit, match="--epochs must be"):
        main(["language", "--out", str(tmp_path), "--epochs", "0"])


def test_a_checkpoint_the_evaluation_refuses_is_an_error_naming_the_command(tmp_path):
    with pytest.raises(RuntimeError, match=r"coactive_torch\.eval checkpoint=.*nothing.*failed"):
        L.checkpoint_ied(tmp_path / "nothing")
