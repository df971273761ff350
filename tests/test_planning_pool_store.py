"""PoolStore: pools read back are the pools generated, keys are stable across processes.

Bad files are misses.
"""

from __future__ import annotations

import dataclasses
import hashlib
import io
import json
import logging
import os
import subprocess
import sys

import numpy as np
import pytest
import torch

import coactive_torch.planning.planner as planner_module
from coactive_torch.planning import PlannerConfig, TrajectoryPlanner, workspace_for
from coactive_torch.planning.candidates.pool_store import (
    STORE_FORMAT,
    PoolStore,
    canonical,
    scene_digest,
)
from coactive_torch.world.domain import parse_action

SEQ = [
    "NAVIGATE(coffee_table_1)",
    "PICK(mug_1)",
    "NAVIGATE(side_table_1)",
    "PLACE(mug_1,on,side_table_1)",
]


def _seq():
    return [parse_action(a) for a in SEQ]


def _assert_same_goal(a, b):
    for f in dataclasses.fields(a):
        x, y = getattr(a, f.name), getattr(b, f.name)
        if f.name == "options":
            assert len(x) == len(y)
            for o, p in zip(x, y, strict=True):
                assert o.base.dtype == p.base.dtype and np.array_equal(o.base, p.base)
                assert o.face == p.face and o.reached == p.reached and len(o.arms) == len(p.arms)
                for u, v in zip(o.arms, p.arms, strict=True):
                    assert u.dtype == v.dtype and np.array_equal(u, v)
        elif isinstance(x, np.ndarray):
            assert x.dtype == y.dtype and np.array_equal(x, y)
        else:
            assert x == y, f.name


def _assert_same_pool(a, b):
    _assert_same_goal(a.goal, b.goal)
    assert torch.equal(a.q, b.q) and a.q.dtype == b.q.dtype
    assert torch.equal(a.reached, b.reached)
    assert torch.equal(a.features, b.features)
    assert a.info == b.info


@pytest.fixture()
def fresh_ws(ctx):
    ws = workspace_for(ctx)
    ws.clear_caches()
    yield ws
    ws.clear_caches()


def _planner(store, seed=0):
    return TrajectoryPlanner(config=PlannerConfig(seed=seed), pool_store=store)


def test_stored_pools_read_back_equal_and_plans_match(ctx, fresh_ws, tmp_path, monkeypatch):
    store = PoolStore(tmp_path / "pools")
    first = _planner(store).plan(_seq(), ctx)
    assert store.hits == 0 and store.misses == len(SEQ)
    assert len(list((tmp_path / "pools").rglob("*.pt"))) == len(SEQ)

    # A new process would have empty memory caches: it must read every pool, generate none.
    fresh_ws.clear_caches()

    def no_generation(*a, **k):
        raise AssertionError("a stored pool was generated again")

    monkeypatch.setattr(planner_module, "generate_candidates", no_generation)
    reader = PoolStore(tmp_path / "pools")
    second = _planner(reader).plan(_seq(), ctx)
    assert reader.hits == len(SEQ) and reader.misses == 0
    for a, b in zip(first.segments, second.segments, strict=True):
        _assert_same_pool(a.pool, b.pool)
        assert (
            torch.equal(a.candidates, b.candidates)
            and torch.equal(a.costs, b.costs)
            and a.chosen == b.chosen
        )
    assert torch.equal(first.trajectory.q, second.trajectory.q)


def test_store_keys_separate_seeds_and_scenes(ctx, fresh_ws, tmp_path, living_room):
    store = PoolStore(tmp_path / "pools")
    _planner(store, seed=0).plan(_seq()[:1], ctx)
    fresh_ws.clear_caches()
    _planner(store, seed=1).plan(_seq()[:1], ctx)
    assert store.hits == 0 and store.misses == 2  # another planner seed is another pool
    moved = dataclasses.replace(living_room.objects[0], center=(9.0, 9.0, 0.0))
    other = dataclasses.replace(living_room, objects=(moved, *living_room.objects[1:]))
    assert scene_digest(other) != scene_digest(living_room)
    key = next(iter(fresh_ws.candidates))
    assert store._locate(other, key)[0] != store._locate(living_room, key)[0]
    assert scene_digest(dataclasses.replace(living_room, source="elsewhere.yaml")) == scene_digest(
        living_room
    )


def test_runs_with_other_seeds_read_the_same_pools_unless_the_planner_seed_follows(
    ctx, fresh_ws, tmp_path
):
    """The default planner seed is fixed: every run seed plans from one sample of candidates."""
    from hydra import compose, initialize_config_dir

    from coactive_torch.learning.factory import make_planner
    from coactive_torch.world.paths import CONF_DIR

    def planner_of(*overrides):
        with initialize_config_dir(config_dir=str(CONF_DIR), version_base="1.3"):
            cfg = compose("config", overrides=list(overrides))
        kw = {k: v for k, v in cfg.planner.items() if not str(k).startswith("_")}
        kw["pool_store"] = str(tmp_path / "pools")
        return make_planner(**kw)

    first = planner_of("seed=3")
    first.plan(_seq()[:1], ctx)
    fresh_ws.clear_caches()
    again = planner_of("seed=8")
    again.plan(_seq()[:1], ctx)
    assert again.pool_store.hits == 1 and again.pool_store.misses == 0
    fresh_ws.clear_caches()
    resampled = planner_of("seed=8", "planner.seed=${seed}")
    resampled.plan(_seq()[:1], ctx)
    assert resampled.pool_store.hits == 0 and resampled.pool_store.misses == 1


def test_unreadable_or_foreign_files_are_misses_and_get_replaced(ctx, fresh_ws, tmp_path, caplog):
    store = PoolStore(tmp_path / "pools")
    first = _planner(store).plan(_seq()[:1], ctx)
    (path,) = list((tmp_path / "pools").rglob("*.pt"))
    path.write_bytes(b"not a torch file")
    fresh_ws.clear_caches()
    with caplog.at_level(logging.WARNING, logger="coactive_torch.planning.candidates.pool_store"):
        again = _planner(store).plan(_seq()[:1], ctx)
    assert "unreadable" in caplog.text and str(path) in caplog.text
    assert store.misses == 2 and store.hits == 0
    _assert_same_pool(first.segments[0].pool, again.segments[0].pool)
    record = _read(path)  # the regenerated pool replaced the bad file
    assert record["format"] == STORE_FORMAT and torch.equal(record["q"], first.segments[0].pool.q)
    # A file holding another key's pool (a hash collision, or a copied file) is not used.
    _write(path, {**record, "key": record["key"] + " "})
    assert _misses_with(store, ctx, fresh_ws, caplog, "another key")
    # A changed payload (feature rows reversed) fails the digest recorded at write time.
    data = path.read_bytes()
    _write(path, {**record, "features": record["features"].flip(0)})
    path.write_bytes(data[:65] + path.read_bytes()[65:])  # the old digest, the new content
    assert _misses_with(store, ctx, fresh_ws, caplog, "does not match its digest")
    # With a recomputed digest, values a pool cannot hold are still refused.
    _write(path, {**record, "features": record["features"] * float("nan")})
    assert _misses_with(store, ctx, fresh_ws, caplog, "NaN or inf")
    _write(path, {**record, "features": record["features"][:1]})
    assert _misses_with(store, ctx, fresh_ws, caplog, "shapes do not fit")
    _write(path, {**record, "q": "nope"})
    assert _misses_with(store, ctx, fresh_ws, caplog, "q is not")


def _read(path):
    data = path.read_bytes()
    assert hashlib.sha256(data[65:]).hexdigest().encode() == data[:64]
    return torch.load(io.BytesIO(data[65:]), weights_only=True)


def _write(path, record):
    buf = io.BytesIO()
    torch.save(record, buf)
    path.write_bytes(hashlib.sha256(buf.getvalue()).hexdigest().encode() + b"\n" + buf.getvalue())


def _misses_with(store, ctx, fresh_ws, caplog, why: str) -> bool:
    """Plan again from ``store``: the file was ignored (a miss, with ``why`` in the warning)."""
    hits = store.hits
    fresh_ws.clear_caches()
    caplog.clear()
    with caplog.at_level(logging.WARNING, logger="coactive_torch.planning.candidates.pool_store"):
        _planner(store).plan(_seq()[:1], ctx)
    return why in caplog.text and store.hits == hits


def test_unwritable_store_warns_once_and_planning_goes_on(ctx, fresh_ws, tmp_path, caplog):
    blocker = tmp_path / "file"
    blocker.write_text("a file where the store's directory would be")
    store = PoolStore(blocker)
    with caplog.at_level(logging.WARNING, logger="coactive_torch.planning.candidates.pool_store"):
        result = _planner(store).plan(_seq(), ctx)
    assert len(result.segments) == len(SEQ)
    assert caplog.text.count("cannot write") == 1


def test_canonical_keys_ignore_set_order_and_keep_floats_exact():
    a = canonical(
        (
            frozenset({"sofa_1", "mug_1", "tv_1"}),
            0.1,
            np.float64(0.30000000000000004),
            (1, True, None),
        )
    )
    b = canonical(
        (frozenset({"tv_1", "sofa_1", "mug_1"}), 0.1, 0.30000000000000004, [1, True, None])
    )
    assert a == b
    assert canonical(0.3) != canonical(0.30000000000000004)
    assert json.dumps(canonical(True)) != json.dumps(canonical(1))
    with pytest.raises(TypeError, match="pool-store key"):
        canonical(object())


@pytest.mark.slow  # two planning subprocesses; canonical keys are unit-tested here
def test_file_names_are_equal_across_processes_with_different_string_hashing(ctx, tmp_path):
    code = (
        "import sys; from coactive_torch.planning.candidates.pool_store import PoolStore;from "
        "coactive_torch.world.scene_io import load_scenes; from coactive_torch.world.categories "
        "import load_vocabulary;from coactive_torch.world.paths import SCENES_DIR;s = "
        "load_scenes(SCENES_DIR, load_vocabulary())['living_room_01'];key = (('seed', 0), "
        "'PICK(mug_1)', None, (1.0, 2.0, 0.5), ('x', None, frozenset({'a', 'b', 'c', 'd'}), "
        "frozenset(), frozenset({('mug_1', ('on', 'coffee_table_1')), ('cup_1', ('in', "
        "'sink_1'))})), frozenset({'sofa_1', 'tv_1', "
        "'rug_1'}));print(PoolStore(sys.argv[1])._locate(s, key)[0])"
    )
    names = set()
    for hash_seed in ("1", "2", "3"):
        out = subprocess.run(
            [sys.executable, "-c", code, str(tmp_path)],
            capture_output=True,
            text=True,
            check=True,
            env={**os.environ, "PYTHONHASHSEED": hash_seed},
        )
        names.add(out.stdout.strip().splitlines()[-1])
    assert len(names) == 1


def test_a_failing_write_disables_writing_and_planning_goes_on(
    ctx, fresh_ws, tmp_path, caplog, monkeypatch
):
    def disk_full(*a, **k):  # what torch.save raises when the disk fills mid-file
        raise RuntimeError("[enforce fail at inline_container.cc] unexpected pos")

    monkeypatch.setattr(torch, "save", disk_full)
    store = PoolStore(tmp_path / "pools")
    with caplog.at_level(logging.WARNING, logger="coactive_torch.planning.candidates.pool_store"):
        result = _planner(store).plan(_seq(), ctx)
    assert len(result.segments) == len(SEQ) and caplog.text.count("cannot write") == 1
    assert not [
        f for f in (tmp_path / "pools").rglob("*") if f.is_file()
    ]  # no temporary file left behind


PLAN_IN_A_NEW_PROCESS = """
import hashlib, sys
import coactive_torch.planning.planner as P
from coactive_torch.planning import PlannerConfig, TrajectoryPlanner
from coactive_torch.planning.candidates.pool_store import PoolStore
from coactive_torch.world.categories import load_vocabulary
from coactive_torch.world.context import SceneContext
from coactive_torch.world.domain import parse_action
from coactive_torch.world.paths import SCENES_DIR
from coactive_torch.world.scene_io import load_scenes
ctx = SceneContext(load_scenes(SCENES_DIR, load_vocabulary())["living_room_01"])
store = PoolStore(sys.argv[1])
planner = TrajectoryPlanner(config=PlannerConfig(seed=0), pool_store=store)
plan = planner.plan([parse_action(a) for a in sys.argv[2:]], ctx)
print(store.hits, store.misses, hashlib.sha256(plan.trajectory.q.numpy().tobytes()).hexdigest())
"""


@pytest.mark.slow  # two planning subprocesses; in-process read-back is tested here
def test_a_second_process_reads_every_pool_the_first_wrote(tmp_path):
    # The whole sequence: the PICK's tuck check before the second NAVIGATE runs in a process
    # that has generated nothing (no grid yet: the checker's own ray casts move the robot).
    seq = SEQ

    def run():
        return (
            subprocess.run(
                [sys.executable, "-c", PLAN_IN_A_NEW_PROCESS, str(tmp_path / "pools"), *seq],
                capture_output=True,
                text=True,
                check=True,
            )
            .stdout.strip()
            .splitlines()[-1]
            .split()
        )

    first, second = run(), run()
    assert first[:2] == ["0", str(len(seq))] and second[:2] == [str(len(seq)), "0"]
    assert first[2] == second[2]  # the same trajectory, bit for bit
