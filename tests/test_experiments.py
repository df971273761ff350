"""The study in a tiny configuration: sweep → CSV, tables, plots; and the metrics' aggregation."""

from __future__ import annotations

import csv
import json
import math
import os
import subprocess
import sys
import time

import joblib
import numpy as np
import pytest

from coactive_torch.experiments import variants as V
from coactive_torch.experiments.aggregate import CSV_FIELDS, RANGES, mean_ci
from coactive_torch.experiments.sweep import sweep_command


def test_mean_ci_matches_a_hand_computed_t_interval():
    m, h = mean_ci([1.0, 2.0, 3.0, 4.0, 5.0])
    assert m == pytest.approx(3.0)
    # sd = 1.5811, sem = 0.7071, t(0.975, 4) = 2.7764
    assert h == pytest.approx(2.7764451 * 1.5811388 / math.sqrt(5), rel=1e-6)
    assert mean_ci([2.0]) == (2.0, 0.0)
    assert all(math.isnan(x) for x in mean_ci([]))


def test_sweep_command_is_a_hydra_multirun_on_joblib(tmp_path):
    cmd = sweep_command(variants=["coactive", "boolean"], seeds=[0, 1], out=tmp_path, jobs=2)
    assert cmd[1:4] == ["-m", "coactive_torch.train", "--multirun"]
    # Seed-major (Hydra sweeps the product in override order), co-active first within a seed,
    # and one joblib batch per seed: a worker runs a seed's variants one after another.
    assert cmd.index("seed=0,1") < cmd.index("+exp=coactive,boolean")
    assert "hydra/launcher=joblib" in cmd and "hydra.launcher.n_jobs=2" in cmd
    assert "hydra.launcher.batch_size=2" in cmd
    assert (
        f"planner.pool_store={tmp_path.resolve() / 'pool_store'}" in cmd
    )  # the workers share pools
    assert "hydra/launcher=slurm" in sweep_command(
        variants=["coactive"], seeds=[0], out=tmp_path, jobs=1, launcher="slurm"
    )
    # No correction pictures in a study unless asked for, and never the override twice.
    assert "train.image_every=0" in cmd
    asked = sweep_command(
        variants=["coactive"], seeds=[0], out=tmp_path, jobs=1, extra=["train.image_every=10"]
    )
    assert [o for o in asked if o.startswith("train.image_every=")] == ["train.image_every=10"]


def _task_pid(seed: int, variant: str) -> tuple[int, str, int]:
    time.sleep(0.02)
    return seed, variant, os.getpid()


def test_joblib_runs_each_seeds_variants_in_one_worker(tmp_path):
    # The launcher settings the sweep passes, given to joblib itself: every seed's runs must land
    # in one worker process, where the variants after co-active reuse its memos.
    variants, seeds, jobs = ["coactive", "heuristic_only", "boolean"], list(range(4)), 2
    cmd = sweep_command(variants=variants, seeds=seeds, out=tmp_path, jobs=jobs)
    opt = {
        o.split("=", 1)[0].removeprefix("hydra.launcher."): o.split("=", 1)[1]
        for o in cmd
        if o.startswith("hydra.launcher.")
    }
    tasks = [(s, v) for s in seeds for v in variants]  # Hydra's seed-major order
    out = joblib.Parallel(
        n_jobs=int(opt["n_jobs"]),
        backend="loky",
        batch_size=int(opt["batch_size"]),
        pre_dispatch=opt["pre_dispatch"],
    )(joblib.delayed(_task_pid)(s, v) for s, v in tasks)
    pids = {s: {pid for seed, _, pid in out if seed == s} for s in seeds}
    assert all(len(p) == 1 for p in pids.values()), pids


@pytest.fixture(scope="module")
def tiny_study(tmp_path_factory):
    out = tmp_path_factory.mktemp("study")
    stale = out / "runs" / "stale_seed9"  # an earlier study's run: replaced, never reported
    stale.mkdir(parents=True)
    (stale / "result.json").write_text(json.dumps({"name": "stale", "seed": 9, "history": []}))
    res = subprocess.run(
        [
            sys.executable,
            "-m",
            "coactive_torch.experiments",
            "study",
            "--tiny",
            "--seeds",
            "2",
            "--out",
            str(out),
        ],
        capture_output=True,
        text=True,
        timeout=1800,
    )
    assert res.returncode == 0, res.stderr[-3000:] + (out / "sweep.log").read_text()[-3000:]
    return out, json.loads(res.stdout.strip().splitlines()[-1])


@pytest.mark.slow  # a real sweep (~30 s); aggregation and reports are unit-tested here
def test_tiny_study_writes_csv_tables_and_plots(tiny_study):
    out, info = tiny_study
    assert info["runs"] == 2 * len(V.ALL)
    with open(out / "runs.csv") as f:
        rows = list(csv.DictReader(f))
    assert tuple(rows[0].keys()) == CSV_FIELDS
    assert {r["variant"] for r in rows} == set(V.ALL) and {r["seed"] for r in rows} == {"0", "1"}
    assert not (out / "runs" / "stale_seed9").exists()
    for r in rows:
        for k, (lo, hi) in RANGES.items():
            v = float(r[k])
            assert lo <= v <= hi, (r["variant"], k, v)
        assert int(r["corrections"]) >= 0
    # The runs shared one pool store, emptied once the study was done (it is not a result).
    for run in (out / "runs").glob("*_seed*"):
        assert (
            f"pool_store: {(out / 'pool_store').resolve()}"
            in (run / ".hydra" / "config.yaml").read_text()
        )
    assert not (out / "pool_store").exists()
    # Each seed's runs ran in one worker process (a TensorBoard event file's name ends in its
    # writer's pid).
    pids: dict[str, set[str]] = {}
    for run in (out / "runs").glob("*_seed*"):
        seed = run.name.rsplit("_seed", 1)[1]
        pids.setdefault(seed, set()).update(
            ev.name.split(".")[-2] for ev in (run / "tb").glob("events.out.tfevents.*")
        )
    assert set(pids) == {"0", "1"} and all(len(p) == 1 for p in pids.values()), pids
    md = (out / "RESULTS.md").read_text()
    for heading in (
        "Table 1 analogue",
        "Ablations",
        "Noise robustness",
        "Attribution",
        "Quality bars",
    ):
        assert heading in md
    assert "±" in md and "paper IED %" in md and "wall time" in md and "commit" in md
    for png in ("ied_curve.png", "end_curve.png"):
        data = (out / png).read_bytes()
        assert data[:8] == b"\x89PNG\r\n\x1a\n" and len(data) > 5000
        assert f"]({png})" in md


@pytest.mark.slow  # needs the tiny study
def test_report_regenerates_from_an_existing_study(tiny_study, tmp_path):
    out, _ = tiny_study
    res = subprocess.run(
        [
            sys.executable,
            "-m",
            "coactive_torch.experiments",
            "report",
            "--out",
            str(out),
            "--results-md",
            str(tmp_path / "R.md"),
        ],
        capture_output=True,
        text=True,
        timeout=300,
    )
    assert res.returncode == 0, res.stderr
    assert "Table 1 analogue" in (tmp_path / "R.md").read_text()


@pytest.mark.slow  # a submitit job (~20 s); the sweep command is unit-tested here
def test_submitit_local_launcher_runs_a_job(tmp_path):
    cmd = sweep_command(
        variants=["smoke"],
        seeds=[0],
        out=tmp_path,
        jobs=1,
        launcher="submitit_local",
        extra=["train.train_limit=1", "train.test_limit=1"],
    )
    res = subprocess.run(cmd, capture_output=True, text=True, timeout=900)
    assert res.returncode == 0, res.stdout[-2000:] + res.stderr[-2000:]
    results = list((tmp_path / "runs").glob("*/result.json"))
    assert len(results) == 1
    r = json.loads(results[0].read_text())
    assert r["name"] == "smoke" and np.isfinite(r["ied"])


@pytest.mark.slow  # needs the tiny study
def test_readme_block_is_rewritten_between_its_markers(tiny_study, tmp_path):
    from coactive_torch.experiments.aggregate import load_runs
    from coactive_torch.experiments.report import README_BEGIN, README_END, update_readme

    out, _ = tiny_study
    runs = load_runs(out / "runs")
    readme = tmp_path / "README.md"
    readme.write_text(f"# intro\n\n{README_BEGIN}\nstale table\n{README_END}\n\n## after\n")
    update_readme(
        readme,
        runs,
        command="study --tiny",
        commit="abc1234",
        wall_s=90.0,
        curve="results/ied_curve.png",
    )
    text = readme.read_text()
    assert text.startswith("# intro\n") and text.rstrip().endswith("## after")
    assert "stale table" not in text and "abc1234" in text and "| Co-active feedback |" in text
    assert "![test IED against cumulative corrections](results/ied_curve.png)" in text
    assert text.count(README_BEGIN) == 1 and text.count(README_END) == 1
    untouched = tmp_path / "OTHER.md"
    untouched.write_text("no markers\n")
    update_readme(untouched, runs, command="x", commit="y", wall_s=1.0, curve="c.png")
    assert untouched.read_text() == "no markers\n"


def test_missing_study_facts_render_as_not_recorded(tmp_path):
    from coactive_torch.experiments.__main__ import rel_to
    from coactive_torch.experiments.report import minutes

    assert minutes(float("nan")) == "n/a (not recorded)" and minutes(90.0) == "1.5 min"
    assert rel_to(tmp_path / "a" / "b.png", tmp_path) == "a/b.png"
    assert rel_to("/elsewhere/b.png", tmp_path) == "/elsewhere/b.png"


def test_a_seeds_runs_follow_each_other_coactive_first():
    assert set(V.SHARING_ORDER) == set(V.ALL)
    order = V.sweep_order(V.ALL)
    assert order == list(V.SHARING_ORDER) and order[0] == "coactive"
    assert V.sweep_order(["expert", "my_new_variant", "boolean", "learned_only"]) == [
        "learned_only",
        "boolean",
        "expert",
        "my_new_variant",
    ]


@pytest.mark.slow  # a fresh timed run (~16 s)
def test_per_run_benchmark_times_a_fresh_run_and_results_print_it(tmp_path, tiny_study):
    """``bench_run`` runs the train command in a fresh process and reports its seconds; RESULTS.md
    states them beside the study's time, with the machine's cores."""
    from coactive_torch.experiments.__main__ import TINY, machine_description
    from coactive_torch.experiments.aggregate import load_runs
    from coactive_torch.experiments.bench import bench_run
    from coactive_torch.experiments.report import write_results

    bench = bench_run(variant="smoke", seed=0, repeats=1, overrides=tuple(TINY))
    assert bench["repeats"] == 1 and 0 < bench["run_s"][0] <= bench["process_s"][0]
    assert bench["median_run_s"] == bench["run_s"][0]
    out, _ = tiny_study
    md = write_results(
        tmp_path / "RESULTS.md",
        load_runs(out / "runs"),
        command="study",
        commit="abc",
        date="d",
        wall_s=60.0,
        figures={"ied": "i.png", "end_m": "e.png"},
        csv_path="runs.csv",
        machine=machine_description(),
        bench=bench,
    ).read_text()
    assert f"One smoke run alone takes **{bench['median_run_s']:.1f} s**" in md
    assert "CPU cores" in md and "tools/bench_run.py" in md
    with pytest.raises(RuntimeError, match="failed"):
        bench_run(variant="no_such_experiment", repeats=1)


def test_the_ambiguous_attribution_accuracy_reaches_the_csv_and_the_tables(tmp_path):
    """A run's ``attribution_accuracy_ambiguous`` goes into ``runs.csv`` and the report's table;
    a run without ambiguous corrections (null) or from before the key leaves the cell empty."""
    from coactive_torch.experiments.aggregate import load_runs, summary, write_csv
    from coactive_torch.experiments.report import table

    base = {"ied": 70.0, "ied_raw": 1.0, "end_m": 0.8, "end_success": 0.6, "ndcg@1": 0.8}
    base |= {"ndcg@3": 0.85, "corrections": 10, "attribution_accuracy": 0.5, "name": "coactive"}
    for seed, extra in (
        (0, {"attribution_accuracy_ambiguous": 0.25}),
        (1, {"attribution_accuracy_ambiguous": None}),
        (2, {}),  # a result.json written before the ambiguous tally
    ):
        run = tmp_path / "runs" / f"coactive_seed{seed}"
        run.mkdir(parents=True)
        (run / "result.json").write_text(json.dumps({**base, "seed": seed, **extra}))
    runs = load_runs(tmp_path / "runs")
    write_csv(runs, tmp_path / "runs.csv")
    with open(tmp_path / "runs.csv") as f:
        rows = list(csv.DictReader(f))
    assert tuple(rows[0].keys()) == CSV_FIELDS
    assert [r["attribution_accuracy_ambiguous"] for r in rows] == ["0.25", "", ""]
    assert [r["attribution_accuracy"] for r in rows] == ["0.5", "0.5", "0.5"]
    assert summary(runs)["attribution_accuracy_ambiguous"] == (0.25, 0.0)
    head, _, row = table({"coactive": runs}, ["coactive"], {"coactive": "Co-active"})
    assert "F right, ambiguous ↑" in head and "F right ↑" in head
    assert row.rstrip(" |").endswith("0.50 ± 0.00 | 0.25 ± 0.00")


def test_the_attribution_bars_read_the_ambiguous_items_and_the_others_apart():
    """+10 points on the ambiguous items (means over seeds); the rest pooled from the confusions."""
    from coactive_torch.experiments.aggregate import RunResult, accuracy_elsewhere
    from coactive_torch.experiments.report import quality_bars

    def run(variant: str, amb_acc: float, every: dict, amb: dict) -> RunResult:
        final = {"attribution_accuracy_ambiguous": amb_acc, "attribution_accuracy": 0.5}
        return RunResult(variant, 0, final, [], confusion=every, confusion_ambiguous=amb)

    # Heuristic: 6 of 10 right in all, 3 of 5 on the ambiguous items → 3 of 5 elsewhere.
    heur = run(
        "heuristic_only",
        0.6,
        {"lang": {"lang": 3, "plan": 2}, "plan": {"plan": 3, "neither": 2}},
        {"lang": {"lang": 2, "plan": 1}, "plan": {"plan": 1, "neither": 1}},
    )
    # Combined: 8 of 10 in all, 4 of 5 on the ambiguous items → 4 of 5 elsewhere.
    comb = run(
        "coactive",
        0.75,
        {"lang": {"lang": 4, "plan": 1}, "plan": {"plan": 4, "neither": 1}},
        {"lang": {"lang": 2, "plan": 1}, "plan": {"plan": 2}},
    )
    assert accuracy_elsewhere([heur]) == 3 / 5 and accuracy_elsewhere([comb]) == 4 / 5
    bars = {
        b: (ok, nums)
        for b, ok, nums in quality_bars({"heuristic_only": [heur], "coactive": [comb]})
    }
    ok, nums = bars["combined attribution ≥ heuristic + 10 points on the ambiguous items"]
    assert ok is True and "+15.0 points" in nums
    assert bars["combined attribution ≥ heuristic on the other items (pooled)"][0] is True
    comb_low = run("coactive", 0.65, comb.confusion, comb.confusion_ambiguous)
    bars = {b: ok for b, ok, _ in quality_bars({"heuristic_only": [heur], "coactive": [comb_low]})}
    assert bars["combined attribution ≥ heuristic + 10 points on the ambiguous items"] is False
    assert quality_bars({})[-1][1] is None  # nothing measured: not judged
