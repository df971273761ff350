"""A run's result depends on its config and seed alone.

Not on what its process ran before, the run order, the number of sweep workers, a pool
store, a resume, the string-hash seed or any cache: one small co-active config is run in
several such ways, and its metrics, regret, θ and checkpoint bytes must be identical.
"""

from __future__ import annotations

import csv
import functools
import importlib
import importlib.util
import json
import os
import subprocess
import sys
import weakref
from pathlib import Path

import pytest

import coactive_torch
from coactive_torch.memo import CACHES, OwnedMemo

RUNNER = Path(__file__).with_name("run_sequence.py")
SMALL = [
    "train.train_limit=6",
    "train.test_limit=4",
    "train.passes=2",
    "train.eval_every=6",
    "train.checkpoint_every=6",
    "train.image_every=0",
]
"""A co-active run small enough for the default suite: 12 interactions, 3 evaluations."""
TARGET = ["+exp=coactive", "seed=0", *SMALL]


def _run(tmp: Path, name: str, runs: list[dict], *, env: dict[str, str]) -> subprocess.Popen:
    spec = tmp / f"{name}.json"
    spec.write_text(json.dumps({"runs": runs}))
    return subprocess.Popen(
        [sys.executable, str(RUNNER), str(spec)],
        stdout=subprocess.PIPE,
        stderr=subprocess.PIPE,
        text=True,
        env={**os.environ, **env},
    )


def _records(proc: subprocess.Popen) -> list[dict]:
    out, err = proc.communicate(timeout=1200)
    assert proc.returncode == 0, err[-4000:]
    return [json.loads(line) for line in out.splitlines() if line.startswith("{")]


@pytest.fixture(scope="module")
def runs(tmp_path_factory) -> dict[str, dict]:
    """The target config run in four ways (each process with its own string-hash seed).

    * ``alone``: a fresh process, every cache switched off (``COACTIVE_TORCH_CACHES=off``);
    * ``after_others``: a process that first runs two other variants, one with another seed and
      one with the target's (warm caches, a shared dataset, the same seed's candidate pools in
      memory and in a pool store being filled), then the target, then the target
      interrupted after 5 interactions and resumed, then the target evaluated at the end only;
    * ``from_store``: a fresh process reading the pool store the second one filled.
    """
    tmp = tmp_path_factory.mktemp("determinism")
    store = tmp / "pools"
    alone = _run(
        tmp,
        "alone",
        [{"overrides": TARGET, "out": str(tmp / "alone")}],
        env={"PYTHONHASHSEED": "1", "COACTIVE_TORCH_CACHES": "off"},
    )
    with_store = [f"planner.pool_store={store}"]
    others = _run(
        tmp,
        "others",
        [
            {
                "overrides": ["+exp=boolean", "seed=1", *SMALL, *with_store],
                "out": str(tmp / "boolean"),
            },
            {
                "overrides": ["+exp=ablation_noplan", "seed=0", *SMALL, *with_store],
                "out": str(tmp / "noplan"),
            },
            {"overrides": [*TARGET, *with_store], "out": str(tmp / "after_others")},
            {"overrides": [*TARGET, "train.stop_after=5"], "out": str(tmp / "resumed")},
            {"overrides": [*TARGET, "resume=true"], "out": str(tmp / "resumed")},
            {"overrides": [*TARGET, "train.eval_every=0"], "out": str(tmp / "final_eval_only")},
        ],
        env={"PYTHONHASHSEED": "2"},
    )
    a = _records(alone)
    o = _records(others)
    from_store = _records(
        _run(
            tmp,
            "store",
            [{"overrides": [*TARGET, *with_store], "out": str(tmp / "store")}],
            env={"PYTHONHASHSEED": "3"},
        )
    )
    assert len(a) == 1 and len(o) == 6 and len(from_store) == 1
    assert o[3]["steps"] == 5  # the interrupted run did stop early
    return {
        "alone": a[0],
        "after_others": o[2],
        "resumed": o[4],
        "from_store": from_store[0],
        "other": o[0],
        "final_eval_only": o[5],
    }


TINY = [
    "train.train_limit=2",
    "train.test_limit=1",
    "train.passes=2",
    "train.eval_every=2",
    "train.checkpoint_every=0",
    "train.image_every=0",
]
"""The fast check's size: 4 interactions, 3 evaluations."""


def test_a_run_is_the_same_in_a_fresh_process_and_after_other_variants(tmp_path, dataset):
    """The default suite's check (the six-run one is ``slow``).

    A tiny co-active run alone in a fresh process with every cache off equals the same run in
    this test's process — which has run other tests before — after another variant with another
    seed and two with the same seed (one the heuristic-attribution variant), sharing a pool
    store: on every evaluation, regret, corrections, θ and checkpoint bytes.
    """
    target = ["+exp=coactive", "seed=0", *TINY]
    store = [f"planner.pool_store={tmp_path / 'pools'}"]
    alone = _run(
        tmp_path,
        "alone",
        [{"overrides": target, "out": str(tmp_path / "alone")}],
        env={"PYTHONHASHSEED": "1", "COACTIVE_TORCH_CACHES": "off"},
    )
    warm = [
        {
            # One pass for the runs before the target: they are there to warm the caches.
            "overrides": ["+exp=boolean", "seed=1", *TINY, "train.passes=1", *store],
            "out": str(tmp_path / "boolean"),
        },
        {
            "overrides": ["+exp=ablation_noplan", "seed=0", *TINY, "train.passes=1", *store],
            "out": str(tmp_path / "noplan"),
        },
        {
            # Shown what the target is shown first: its readings of corrections and its widened
            # parses are the target's, remembered.
            "overrides": ["+exp=heuristic_only", "seed=0", *TINY, "train.passes=1", *store],
            "out": str(tmp_path / "heuristic"),
        },
        {"overrides": [*target, *store], "out": str(tmp_path / "warm")},
    ]
    w = list(_sequence().run_records(warm, dataset=dataset, stay_frozen=False))
    (a,) = _records(alone)
    assert len(w) == 4 and a["corrections"] > 0
    assert w[3] == a
    assert (
        w[0]["pt_sha256"] != a["pt_sha256"]
    )  # the comparison can fail: another variant and seed differ


def _sequence():
    """``run_sequence.py`` as a module (the fresh processes run it as a script)."""
    spec = importlib.util.spec_from_file_location("run_sequence", RUNNER)
    module = importlib.util.module_from_spec(spec)
    spec.loader.exec_module(module)
    return module


@pytest.mark.slow  # six runs in three processes; the fast check in this file covers fresh vs warm
@pytest.mark.parametrize("way", ["after_others", "resumed", "from_store"])
def test_one_result_per_config_and_seed(runs, way):
    """Metrics, regret, corrections, θ and checkpoint bytes are identical.

    Metrics: every evaluation of the run.
    """
    assert runs[way] == runs["alone"]


@pytest.mark.slow  # shares the six-run fixture
def test_evaluating_less_often_changes_nothing_but_the_curve(runs):
    """Evaluations only read the modules.

    With test metrics at the start and the end only, the run learns the same θ and ends with the
    same metrics (its checkpoint holds a shorter history).
    """
    few, every = runs["final_eval_only"], runs["alone"]
    assert (
        few["learner_sha256"] == every["learner_sha256"]
        and few["history"][-1] == every["history"][-1]
    )
    assert {k: few[k] for k in ("regret", "corrections", "steps")} == {
        k: every[k] for k in ("regret", "corrections", "steps")
    }
    assert len(few["history"]) == 2 < len(every["history"])


@pytest.mark.slow  # shares the six-run fixture
def test_the_other_runs_did_differ(runs):
    """The comparison can fail: another variant and seed gives another result."""
    assert runs["other"]["pt_sha256"] != runs["alone"]["pt_sha256"]
    assert runs["alone"]["corrections"] > 0


def _study(out: Path, jobs: int, variants: list[str]) -> subprocess.Popen:
    cmd = [
        sys.executable,
        "-m",
        "coactive_torch.experiments",
        "study",
        "--tiny",
        "--seeds",
        "2",
        "--jobs",
        str(jobs),
        "--out",
        str(out),
        "--variants",
        *variants,
    ]
    return subprocess.Popen(cmd, stdout=subprocess.PIPE, stderr=subprocess.PIPE, text=True)


def _study_runs(out: Path) -> dict[tuple[str, str], dict]:
    with open(out / "runs.csv") as f:
        rows = {(r["variant"], r["seed"]): r for r in csv.DictReader(f)}
    for (variant, seed), row in rows.items():
        ck = out / "checkpoints" / variant / f"seed{seed}"
        latest = json.loads((ck / "latest.json").read_text())["checkpoint"]
        row["pt"] = (ck / latest).read_bytes()
    return rows


@pytest.mark.slow  # two sweeps (~80 s); the fast check in this file covers process independence
def test_a_study_gives_the_same_runs_with_one_or_two_workers_in_any_order(tmp_path):
    """Per-run metrics and final checkpoints of a sweep with 2 workers equal those of a sweep with 1
    worker that runs the variants in another order and beside other variants; and a CSV row is
    what the train command alone prints for that row's config."""
    one = _study(tmp_path / "one", 1, ["noise10", "coactive", "baseline"])
    two = _study(tmp_path / "two", 2, ["coactive", "boolean", "noise10", "expert"])
    for p in (one, two):
        _, err = p.communicate(timeout=1200)
        assert p.returncode == 0, err[-3000:]
    a, b = _study_runs(tmp_path / "one"), _study_runs(tmp_path / "two")
    shared = sorted(set(a) & set(b))
    assert shared == [(v, s) for v in ("coactive", "noise10") for s in ("0", "1")]
    for key in shared:
        ra, rb = dict(a[key]), dict(b[key])
        assert ra.pop("pt") == rb.pop("pt"), key
        assert ra == rb, key

    from coactive_torch.experiments.__main__ import TINY

    row = a[("noise10", "1")]
    res = subprocess.run(
        [
            sys.executable,
            "-m",
            "coactive_torch.train",
            "+exp=noise10",
            "seed=1",
            *TINY,
            "train.progress=false",
            f"checkpoint_dir={tmp_path / 'by_hand'}",
            f"hydra.run.dir={tmp_path / 'by_hand_run'}",
        ],
        capture_output=True,
        text=True,
        timeout=600,
    )
    assert res.returncode == 0, res.stderr[-3000:]
    printed = json.loads(res.stdout.strip().splitlines()[-1])
    for k in ("ied", "ied_raw", "end_m", "end_success", "ndcg@1", "ndcg@3"):
        assert f"{printed[k]:.6g}" == row[k], k  # the CSV's six significant digits
    assert printed["corrections"] == int(row["corrections"])


def _package_modules():
    root = Path(coactive_torch.__file__).parent
    for path in sorted(root.rglob("*.py")):
        parts = path.relative_to(root.parent).with_suffix("").parts
        if parts[-1] != "__main__":
            yield importlib.import_module(
                ".".join(parts[:-1] if parts[-1] == "__init__" else parts)
            )


def test_every_cache_that_outlives_a_run_is_registered():
    """Module-level memos, lru caches.

    Weak maps and empty-at-import containers are all in ``memo.CACHES`` (so the caching switch and
    the tests above cover them), each with its owner and key.
    """
    names: dict[int, set[str]] = {}
    for module in _package_modules():
        for attr, value in vars(module).items():
            if isinstance(value, functools._lru_cache_wrapper):
                name = f"{value.__module__}.{value.__qualname__}"
            elif isinstance(
                value, OwnedMemo | weakref.WeakKeyDictionary | weakref.WeakValueDictionary
            ) or (
                type(value) in (dict, set, list) and not value
            ):  # empty at import: filled at run time
                name = f"{module.__name__}.{attr}"
            else:
                continue
            names.setdefault(id(value), set()).add(name)
    unregistered = sorted(min(n) for n in names.values() if not n & set(CACHES))
    assert unregistered == []
    assert all(info.owner in ("process", "scene context") and info.key for info in CACHES.values())
    assert len(names) >= 13
