"""Side studies: their commands, and the table that reads them against the main study."""

from __future__ import annotations

import json
from pathlib import Path

import pytest

from coactive_torch.experiments import side as S
from coactive_torch.experiments.__main__ import main, report
from coactive_torch.experiments.aggregate import load_runs, mean_ci

CONFUSION = {"lang": {"lang": 3, "plan": 1}, "plan": {"plan": 4, "neither": 2}}
AMBIGUOUS = {"lang": {"lang": 1, "plan": 1}, "plan": {"plan": 1}}


def _write_runs(runs_dir: Path, variant: str, ieds: list[float]) -> None:
    for seed, ied in enumerate(ieds):
        run = runs_dir / f"{variant}_seed{seed}"
        run.mkdir(parents=True)
        history = [
            {"step": s, "corrections": c, "ied": ied - 5 + c, "end_m": 1.0, "n": 30}
            for s, c in ((0, 0), (10, 5))
        ]
        result = {
            "name": variant,
            "seed": seed,
            "ied": ied,
            "ied_raw": 1.0,
            "end_m": 0.8,
            "end_success": 0.5 + 0.1 * seed,
            "ndcg@1": 0.8,
            "ndcg@3": 0.85,
            "corrections": 5,
            "attribution_accuracy": 0.7,
            "attribution_accuracy_ambiguous": 0.6,
            "attribution_confusion": CONFUSION,
            "attribution_confusion_ambiguous": AMBIGUOUS,
            "history": history,
        }
        (run / "result.json").write_text(json.dumps(result))


@pytest.fixture
def study(tmp_path: Path) -> Path:
    """A study folder: the main study's heuristic and combined runs, and one side study."""
    out = tmp_path / "results"
    _write_runs(out / "runs", "heuristic_only", [70.0, 74.0])
    _write_runs(out / "runs", "coactive", [76.0, 80.0])
    (out / "study.json").write_text(json.dumps({"wall_s": 600.0, "commit": "abc1234"}))
    _write_runs(out / "no_gate" / "runs", "coactive", [60.0, 72.0, 75.0])
    (out / "no_gate" / "study.json").write_text(json.dumps({"wall_s": 240.0}))
    return out


def test_the_table_reads_each_side_study_against_the_main_one(study):
    lines = S.side_markdown(study, load_runs(study / "runs"), indent="  ")
    assert all(line.startswith("  ") for line in lines if line)
    text = "\n".join(lines)
    # The one side study found is described with its overrides, variants and time; the others
    # (never run) are left out.
    assert (
        "`results/no_gate` (`attribution.network_gate=false`; coactive, learned_only, 4.0 min)"
        in text
    )
    assert "gate_plan" not in text and "3 seeds per variant" in text
    rows = [line.strip() for line in lines if line.strip().startswith("| ") and "---" not in line]
    assert rows[0] == S.HEADER
    labels = [r.split(" | ")[0].removeprefix("| ") for r in rows[1:]]
    assert labels == [
        "heuristic only (above)",
        "combined (above: the default)",
        "combined, no gate",
    ]
    cells = rows[3].strip("| ").split(" | ")
    mean, half = mean_ci([60.0, 72.0, 75.0])
    assert cells[1] == f"{mean:.1f} ± {half:.1f}"
    assert cells[2] == f"{mean_ci([0.5, 0.6, 0.7])[0]:.2f} ± {mean_ci([0.5, 0.6, 0.7])[1]:.2f}"
    # Elsewhere: 7 of 10 right in all, 2 of 3 on the ambiguous items → 5 of 7 on the others.
    assert cells[4:8] == ["0.700", "0.600", f"{5 / 7:.3f}", "60.0"]


def test_no_side_study_no_table_and_the_marker_keeps_its_indent(tmp_path, study):
    assert S.side_markdown(tmp_path, []) == []
    notes = ["* a bullet", "", "  " + S.MARKER, "", "after"]
    filled = S.fill_marker(notes, study, load_runs(study / "runs"))
    assert filled[:2] == ["* a bullet", ""] and filled[-2:] == ["", "after"]
    assert S.MARKER not in "\n".join(filled)
    assert any(line.startswith("  | combined, no gate |") for line in filled)


def test_the_report_writes_the_table_where_the_notes_put_the_marker(study):
    (study / "notes.md").write_text(f"Reading.\n\n{S.MARKER}\n\nMore reading.\n")
    results_md = study / "RESULTS.md"
    report(study, command="study", wall_s=600.0, results_md=results_md, commit="abc1234")
    text = results_md.read_text()
    assert S.MARKER not in text
    reading = text[text.index("Reading.") : text.index("More reading.")]
    assert "| combined, no gate |" in reading and "| heuristic only (above) |" in reading


def test_each_side_study_is_a_study_with_its_own_overrides(tmp_path):
    args = S.side_study_args(
        S.BY_NAME["gate_plan"], out=tmp_path, seeds=3, jobs=1, launcher="basic", tiny=True
    )
    assert args[:6] == ["study", "--variants", *S.ATTRIBUTION_VARIANTS]
    assert args[args.index("--out") + 1] == str(tmp_path / "gate_plan")
    assert args[args.index("--bench") + 1] == "0" and args[args.index("--seeds") + 1] == "3"
    assert "--tiny" in args
    assert args[-1:] == ["attribution.gate_modules=[plan]"]
    # Every side study names variants of the main study and overrides it composes with, each
    # setting a key to a value the default does not have.
    from hydra import compose, initialize_config_dir
    from omegaconf import OmegaConf

    from coactive_torch.experiments.variants import ALL
    from coactive_torch.world.paths import CONF_DIR

    with initialize_config_dir(config_dir=str(CONF_DIR), version_base="1.3"):
        default = compose("config", overrides=["+exp=coactive"])
        for study in S.SIDE_STUDIES:
            assert set(study.variants) <= set(ALL) and study.overrides
            for variant in study.variants:
                cfg = compose("config", overrides=[f"+exp={variant}", *study.overrides])
                for override in study.overrides:
                    key = override.split("=", 1)[0]
                    assert OmegaConf.select(cfg, key) != OmegaConf.select(default, key), override
    assert len(S.BY_NAME) == len(S.SIDE_STUDIES)


def test_an_unknown_side_study_is_refused_by_name(tmp_path):
    with pytest.raises(SystemExit, match=r"unknown side study 'gate_everything'.*no_gate"):
        main(["side", "gate_everything", "--out", str(tmp_path)])


@pytest.mark.slow  # a real sweep of two tiny runs (~20 s)
def test_the_side_command_runs_a_side_study_and_refreshes_the_report(tmp_path):
    out = tmp_path / "study"
    _write_runs(out / "runs", "coactive", [76.0, 80.0])
    (out / "study.json").write_text(json.dumps({"wall_s": 600.0, "commit": "abc1234"}))
    (out / "notes.md").write_text(f"{S.MARKER}\n")
    code = main(["side", "no_gate", "--out", str(out), "--seeds", "1", "--tiny", "--jobs", "1"])
    assert code == 0
    side_runs = load_runs(out / "no_gate" / "runs")
    assert sorted(r.variant for r in side_runs) == ["coactive", "learned_only"]
    config = (out / "no_gate" / "runs" / "coactive_seed0" / ".hydra" / "config.yaml").read_text()
    assert "network_gate: false" in config
    text = (out / "RESULTS.md").read_text()
    assert "| combined, no gate |" in text and "| learned only, no gate |" in text
