"""The pointing-precision study: its sweeps, its aggregation and its section of RESULTS.md."""

from __future__ import annotations

import json
import math
import subprocess
import sys

import pytest
from hydra import compose, initialize_config_dir

from coactive_torch.experiments import precision as P
from coactive_torch.experiments.aggregate import mean_ci
from coactive_torch.world.paths import CONF_DIR


def test_each_level_sweeps_the_three_attribution_variants_with_its_own_scatter(tmp_path):
    cmds = P.precision_commands(seeds=[0, 1], out=tmp_path, jobs=2)
    assert [s for s, _ in cmds] == list(P.SIGMAS_CM)
    pools = {next(a for a in cmd if a.startswith("planner.pool_store=")) for _, cmd in cmds}
    assert pools == {f"planner.pool_store={(tmp_path / 'precision' / 'pool_store').resolve()}"}
    for sigma, cmd in cmds:
        assert "+exp=coactive,heuristic_only,learned_only" in cmd and "seed=0,1" in cmd
        assert f"hydra.sweep.dir={P.level_dir(tmp_path, sigma).resolve() / 'runs'}" in cmd
        assert "hydra.launcher.batch_size=3" in cmd
        # The overrides compose into the persona's hand: σ_gripper = σ_base / 3.
        with initialize_config_dir(config_dir=str(CONF_DIR), version_base="1.3"):
            cfg = compose("config", overrides=P.level_overrides(sigma))
        assert cfg.persona.name == P.PERSONA
        assert cfg.persona.pointing.base_sigma == pytest.approx(sigma / 100)
        assert cfg.persona.pointing.gripper_sigma == pytest.approx(sigma / 300, abs=1e-6)


def _fake_run(folder, variant, seed, ied, accuracy):
    run = folder / "runs" / f"{variant}_seed{seed}"
    run.mkdir(parents=True)
    record = {
        "name": variant,
        "seed": seed,
        "ied": ied,
        "ied_raw": 1.0,
        "end_m": 0.5,
        "end_success": 0.5,
        "ndcg@1": 0.8,
        "ndcg@3": 0.8,
        "corrections": 10,
        "attribution_accuracy": accuracy,
        "attribution_accuracy_ambiguous": None,
        "history": [],
    }
    (run / "result.json").write_text(json.dumps(record))


def test_levels_aggregate_by_sigma_and_variant_into_table_csv_and_figure(tmp_path):
    for sigma, base in ((0, 80.0), (20, 60.0)):
        for seed in range(3):
            for v, shift in (("coactive", 0.0), ("heuristic_only", -5.0)):
                _fake_run(
                    P.level_dir(tmp_path, sigma), v, seed, base + shift + seed, 0.5 + seed / 10
                )
    levels = P.load_levels(tmp_path)
    assert [lv.sigma_cm for lv in levels] == [0, 20]
    xs, means, halves, ns = P.series(levels, "coactive", "ied")
    assert xs == [0, 20] and ns == [3, 3]
    assert means == pytest.approx([81.0, 61.0])
    assert halves[0] == pytest.approx(mean_ci([80.0, 81.0, 82.0])[1])
    assert P.series(levels, "learned_only", "ied")[0] == []  # not run: no line
    info = P.write_outputs(tmp_path, wall_s=120.0)
    assert info["runs"] == 12 and info["levels_cm"] == [0, 20]
    text = (tmp_path / "precision" / "summary.md").read_text()
    assert "| 20 | Heuristic only | 3 | 56.0 ± " in text and "in 2.0 min" in text
    assert "| 0 | Learned only |" not in text
    rows = (tmp_path / "precision" / "runs.csv").read_text().splitlines()
    assert rows[0].startswith("sigma_base_cm,variant,seed") and len(rows) == 13
    assert (tmp_path / "precision" / "precision.png").stat().st_size > 0
    # An ambiguous accuracy no run has renders as missing, never as a number.
    assert all(line.endswith("| — |") for line in text.splitlines() if line.startswith("| 0 |"))
    assert not any(math.isnan(m) for m in means)


@pytest.mark.slow  # two tiny sweeps (~40 s)
def test_the_precision_command_runs_and_the_study_report_includes_it(tmp_path):
    res = subprocess.run(
        [
            sys.executable,
            "-m",
            "coactive_torch.experiments",
            "precision",
            "--tiny",
            "--seeds",
            "1",
            "--sigmas",
            "0",
            "10",
            "--out",
            str(tmp_path),
        ],
        capture_output=True,
        text=True,
    )
    assert res.returncode == 0, res.stderr[-3000:]
    info = json.loads(res.stdout.strip().splitlines()[-1])
    assert info["levels_cm"] == [0, 10] and info["runs"] == 6
    levels = P.load_levels(tmp_path)
    assert {r.variant for lv in levels for r in lv.runs} == {
        "coactive",
        "heuristic_only",
        "learned_only",
    }
    assert not (tmp_path / "precision" / "pool_store").exists()  # emptied after the study
