"""TrajectoryPlanner: API contract, candidates, caching and re-ranking, determinism, the CLI."""

from __future__ import annotations

import hashlib
import subprocess
import sys
import time
from pathlib import Path

import numpy as np
import pytest
import torch

import coactive_torch.planning.candidates.phases as candidates_module
from coactive_torch.memo import quantized
from coactive_torch.planning import (
    FEATURE_NAMES,
    PlanCost,
    PlannerConfig,
    TrajectoryPlanner,
    workspace_for,
)
from coactive_torch.planning.__main__ import main as cli
from coactive_torch.world.domain import parse_action
from coactive_torch.world.robot import GRIPPER_OPEN, STOW_ARM

SEQ = [
    "NAVIGATE(coffee_table_1)",
    "PICK(mug_1)",
    "NAVIGATE(side_table_1)",
    "PLACE(mug_1,on,side_table_1)",
]


def _seq(names=SEQ):
    return [parse_action(a) for a in names]


def _digest(result) -> str:
    h = hashlib.sha256()
    for sp in result.segments:
        h.update(sp.candidates.numpy().round(6).tobytes())
    return h.hexdigest()


def test_plan_result_contract(ctx):
    planner = TrajectoryPlanner()
    result = planner.plan(_seq(), ctx)
    t_seg = planner.config.waypoints
    assert len(result.segments) == len(SEQ)
    for sp in result.segments:
        k = len(sp.candidates)
        assert 1 <= k <= planner.config.k
        assert sp.candidates.shape == (k, t_seg, 9)
        assert (
            sp.features.shape == (k, len(FEATURE_NAMES))
            and sp.costs.shape == (k,)
            and sp.reached.shape == (k,)
        )
        assert sp.chosen == 0 and len(sp.info) == k
        reached_costs = sp.costs[sp.reached]
        assert torch.all(reached_costs[1:] >= reached_costs[:-1])  # ranked
    traj = result.trajectory
    assert traj.keyframes == tuple((i + 1) * (t_seg - 1) for i in range(len(SEQ)))
    for i, sp in enumerate(result.segments):
        assert torch.equal(traj.segment(i), sp.best)
    # Sequential: each segment starts where the previous chosen one ended.
    for a, b in zip(result.segments, result.segments[1:], strict=False):
        assert torch.allclose(a.best[-1], b.best[0])


def test_empty_sequence_and_custom_start(ctx):
    planner = TrajectoryPlanner()
    empty = planner.plan([], ctx)
    assert (
        empty.trajectory.num_waypoints == 1
        and empty.trajectory.keyframes == (0,)
        and empty.segments == ()
    )
    start = torch.tensor([4.5, 1.0, 0.3, *STOW_ARM, GRIPPER_OPEN])
    result = planner.plan(_seq(["NAVIGATE(tv_stand_1)"]), ctx, start=start)
    assert torch.allclose(result.trajectory.q[0], start)
    with pytest.raises(ValueError, match="has no object"):
        planner.plan(_seq(["NAVIGATE(unicorn_1)"]), ctx)
    with pytest.raises(ValueError, match="start"):
        planner.plan(_seq(["NAVIGATE(sofa_1)"]), ctx, start=torch.zeros(5))


def test_candidates_are_diverse(ctx):
    planner = TrajectoryPlanner()
    k = planner.config.k
    planners_seen = set()
    for names in (["NAVIGATE(bookshelf_1)"], ["NAVIGATE(coffee_table_1)"], SEQ):
        result = planner.plan(_seq(names), ctx)
        for sp in result.segments:
            planners_seen |= {i.base_planner.split("+")[0] for i in sp.info if i.base_planner}
            planners_seen |= {i.arm_planner.split("-")[0] for i in sp.info if i.arm_planner}
            if sp.action.name == "NAVIGATE":
                assert sp.generated >= k
                assert len({i.option for i in sp.info}) >= 2
    assert {"RRTConnect", "BITstar"} <= planners_seen


def test_candidates_are_cached_and_reranking_is_cheap(ctx, monkeypatch):
    planner = TrajectoryPlanner()
    seq = _seq(["NAVIGATE(bookshelf_1)"])
    first = planner.plan(seq, ctx)
    calls = []
    monkeypatch.setattr(candidates_module, "plan_base_path", lambda *a, **k: calls.append(1))
    monkeypatch.setattr(candidates_module, "plan_arm_path", lambda *a, **k: calls.append(1))
    people = TrajectoryPlanner(
        PlanCost.from_dict({"length": 1.0, "goal_blocks_view": 20.0, "person_proximity": 5.0})
    )
    t0 = time.perf_counter()
    again = people.plan(seq, ctx)
    elapsed = time.perf_counter() - t0
    assert not calls, "re-ranking must not call OMPL"
    assert elapsed < 0.05
    # Same candidate set, ranked by the new weights.
    sp = again.segments[0]
    assert torch.allclose(sp.costs, sp.features @ people.cost.theta.detach(), atol=1e-5)
    a = {tuple(c.flatten().tolist()) for c in first.segments[0].candidates}
    b = {tuple(c.flatten().tolist()) for c in sp.candidates}
    assert a & b


def test_same_seed_same_plans(ctx):
    planner = TrajectoryPlanner()
    ws = workspace_for(ctx)
    ws.clear_caches()
    a = _digest(planner.plan(_seq(), ctx))
    ws.clear_caches()
    b = _digest(planner.plan(_seq(), ctx))
    assert a == b
    other = TrajectoryPlanner(config=PlannerConfig(seed=7))
    ws.clear_caches()
    assert _digest(other.plan(_seq(), ctx)) != a
    ws.clear_caches()


def test_a_cached_plan_does_not_depend_on_which_nearby_start_came_first(ctx):
    """Candidate sets, arm motions, reach solves and carry verdicts are cached under starts rounded
    to 10 µm / 10 µrad; a float32 and a float64 rendering of one start usually share those keys
    (these do). Whichever asks first, each gets what an empty cache gives it."""
    planner = TrajectoryPlanner()
    ws = workspace_for(ctx)
    ws.clear_caches()
    stop = planner.plan(_seq(SEQ[:1]), ctx).segments[0].best[-1].double().numpy()
    arm_out = np.concatenate(
        [
            np.asarray(ctx.scene.robot_start) + [0.0123456789, -0.0098765432, 0.0011111111],  # noqa: RUF005 - element-wise add
            np.asarray(STOW_ARM) + [0.31234567, 0.0, 0.21234567, 0.0, 0.0],  # noqa: RUF005 - element-wise add
            [GRIPPER_OPEN],
        ]
    )
    cases = [
        (arm_out, SEQ[:2]),
        (stop + np.r_[1.23456789e-5, -2.3456789e-5, 1.2345678e-5, np.zeros(6)], SEQ[1:2]),
    ]
    for start64, names in cases:
        start32 = start64.astype(np.float32).astype(np.float64)
        assert not np.array_equal(start32, start64) and np.array_equal(
            quantized(start32), quantized(start64)
        )

        def plan(start, names=names):
            r = planner.plan(_seq(names), ctx, start=torch.as_tensor(start))
            return [(sp.candidates, sp.costs, sp.chosen) for sp in r.segments]

        fresh = {}
        for name, start in (("32", start32), ("64", start64)):
            ws.clear_caches()
            fresh[name] = plan(start)
        for first, second in (("32", "64"), ("64", "32")):
            ws.clear_caches()
            plan({"32": start32, "64": start64}[first])
            warm = plan({"32": start32, "64": start64}[second])
            for (qa, ca, ka), (qb, cb, kb) in zip(warm, fresh[second], strict=True):
                assert torch.equal(qa, qb) and torch.equal(ca, cb) and ka == kb
        # The exact start is kept wherever a candidate holds it: the first waypoint, the base
        # while the arm tucks (or throughout a segment that only moves the arm), the arm while
        # the base drives if it needed no tuck.
        sp = planner.plan(_seq(names), ctx, start=torch.as_tensor(start64)).segments[0]
        exact = torch.as_tensor(start64, dtype=torch.float32)
        assert torch.equal(sp.candidates[:, 0], exact.expand(len(sp.candidates), 9))
        held = sp.candidates[:, : planner.config.n_retract + 1, 0:3]
        assert torch.equal(held, exact[0:3].expand_as(held))
        assert not torch.equal(sp.pool.q[0, 0], exact)  # the set itself began at the rounded start
    ws.clear_caches()


@pytest.mark.slow  # two planning subprocesses; test_determinism's fast check covers this
def test_same_seed_same_plans_across_processes(ctx):
    ws = workspace_for(ctx)
    ws.clear_caches()
    here = _digest(TrajectoryPlanner().plan(_seq(), ctx))
    code = (
        "import hashlib, torch; torch.set_num_threads(1)\nfrom coactive_torch.world.scene_io "
        "import load_scene\nfrom coactive_torch.world.context import SceneContext\nfrom "
        "coactive_torch.world.domain import parse_action\nfrom coactive_torch.world.paths import "
        "SCENES_DIR\nfrom coactive_torch.planning import TrajectoryPlanner\nseq = "
        f"[parse_action(a) for a in {SEQ!r}]\nr = TrajectoryPlanner().plan(seq, "
        "SceneContext(load_scene(SCENES_DIR / 'living_room_01.yaml')))\nh = hashlib.sha256()\nfor "
        "sp in r.segments: "
        "h.update(sp.candidates.numpy().round(6).tobytes())\nprint(h.hexdigest())\n"
    )
    out = subprocess.run([sys.executable, "-c", code], capture_output=True, text=True, timeout=120)
    assert out.returncode == 0, out.stderr[-2000:]
    assert out.stdout.strip().splitlines()[-1] == here


def test_utility_is_differentiable_in_theta(ctx):
    planner = TrajectoryPlanner()
    traj = planner.plan(_seq(), ctx).trajectory
    u = planner.utility(traj, ctx)
    assert u.ndim == 0
    (g,) = torch.autograd.grad(u, planner.cost.theta)
    assert torch.allclose(g, -planner.features(traj, ctx).detach().to(g.dtype), atol=1e-5)


def test_refinement_lowers_the_cost_and_stays_collision_free(ctx):
    planner = TrajectoryPlanner(
        PlanCost.from_dict(
            {
                "length": 1.0,
                "obstacle_proximity": 2.0,
                "person_proximity": 3.0,
                "view_crossing": 2.0,
            }
        )
    )
    result = planner.plan(_seq(), ctx)
    refined = planner.refine(result, ctx, iterations=5)
    assert refined.cost <= result.cost + 1e-6
    exempt = {"mug_1"}
    for q in refined.trajectory.q.double().numpy():
        assert not ctx.physics.in_collision(q, ignore=exempt)
    assert refined.trajectory.keyframes == result.trajectory.keyframes
    for a, b in zip(result.segments, refined.segments, strict=True):
        assert torch.allclose(a.best[-1], b.best[-1])


def test_cli_plans_prints_and_draws(tmp_path, capsys):
    out = tmp_path / "plan.png"
    code = cli(
        [
            "plan",
            "--scene",
            "living_room_01",
            "NAVIGATE(sofa_1)",
            "PICK(remote_1)",
            "--out",
            str(out),
        ]
    )
    assert code == 0
    text = capsys.readouterr().out
    assert (
        "NAVIGATE(sofa_1)" in text
        and "cost" in text
        and out.exists()
        and out.stat().st_size > 10_000
    )
    assert cli(["plan", "--scene", "living_room_01", "FLY(sofa_1)"]) == 2
    assert cli(["plan", "--scene", "no_such_scene", "NAVIGATE(sofa_1)"]) == 2
    # An --out without .png: the printed path is the file written.
    capsys.readouterr()
    assert (
        cli(["plan", "--scene", "living_room_01", "NAVIGATE(sofa_1)", "--out", str(tmp_path / "d")])
        == 0
    )
    printed = Path(capsys.readouterr().out.strip().splitlines()[-1])
    assert printed == (tmp_path / "d.png").resolve() and printed.is_file()
    for k in ("0", "-5", "x"):
        with pytest.raises(SystemExit) as exit_info:
            cli(["plan", "--scene", "living_room_01", "NAVIGATE(sofa_1)", "--k", k])
        assert exit_info.value.code == 2


@pytest.mark.slow  # runs a benchmark script (~9 s); the planner it times is tested here
def test_bench_tool_prints_json(tmp_path):
    out = subprocess.run(
        [
            sys.executable,
            "tools/bench_planning.py",
            "--scenes",
            "living_room_01",
            "--per-scene",
            "2",
        ],
        capture_output=True,
        text=True,
        timeout=300,
    )
    assert out.returncode == 0, out.stderr[-2000:]
    import json

    last = json.loads(out.stdout.strip().splitlines()[-1])
    assert {"median_ms", "p95_ms", "counted"} <= set(last)
    assert np.isfinite(last["median_ms"])
