"""Scenes: the dataset's rooms load, hold what the experiments need, and live in pybullet."""

from __future__ import annotations

import subprocess
import sys
from collections import Counter

import numpy as np
import pytest
import torch

from coactive_torch.world.context import SceneContext
from coactive_torch.world.robot import FOOTPRINT_RADIUS, default_robot


def test_at_least_sixteen_scenes_of_three_room_types(scenes):
    assert len(scenes) >= 16
    counts = Counter(s.room_type for s in scenes.values())
    for room in ("living_room", "bedroom", "kitchen"):
        assert counts[room] >= 5, counts


def test_every_scene_is_furnished_and_inhabited(scenes):
    for s in scenes.values():
        assert len(s.objects) >= 8, s.id
        assert len(s.outline_walls()) == 4
        assert s.people, s.id
        for o in s.objects:
            assert set(o.attributes) <= {"colour", "size", "material"}
        assert all(p.activity for p in s.people)


def test_scenes_hold_look_alikes_and_articulated_state(scenes):
    look_alike = 0
    mug_beside_cup = 0
    stateful = Counter()
    for s in scenes.values():
        by_cat = Counter(o.category.key for o in s.objects if o.category.kind == "item")
        if any(n >= 2 for n in by_cat.values()):
            look_alike += 1
        supports = {}
        for o in s.objects:
            if o.support is not None:
                supports.setdefault(o.support[1], set()).add(o.category.key)
        if any({"mug", "cup"} <= cats or {"cup", "glass"} <= cats for cats in supports.values()):
            mug_beside_cup += 1
        for o in s.objects:
            for k, v in o.state.items():
                stateful[(k, v)] += 1
    assert look_alike >= 5
    assert mug_beside_cup >= 3
    assert stateful[("open", False)] >= 3 and stateful[("open", True)] >= 1
    assert stateful[("on", False)] >= 3 and stateful[("on", True)] >= 1


def test_pybullet_holds_a_body_per_item(scenes):
    s = scenes["living_room_01"]
    ctx = SceneContext(s)
    try:
        names = set(ctx.physics.body_names.values())
        for o in s.objects:
            assert (o.id in names) == o.category.collides
        for p in s.people:
            assert p.id in names
        assert sum(n.startswith("wall_") for n in names) == 4 + len(s.walls)
    finally:
        ctx.close()


def test_collision_query_and_base_clearance(scenes):
    s = scenes["living_room_01"]
    robot = default_robot()
    ctx = SceneContext(s)
    try:
        start = robot.stow(s.robot_start)
        assert not ctx.physics.in_collision(start)
        table = s.object("coffee_table_1")
        inside = robot.stow((table.xy[0], table.xy[1], 0.0))
        assert ctx.physics.in_collision(inside)
        hits = {c.body for c in ctx.physics.contacts(inside)}
        assert "coffee_table_1" in hits
        assert not ctx.physics.in_collision(inside, ignore=hits)
        # Base clearance from pybullet agrees with the ray-cast grid within a cell or two.
        for xy in ([4.2, 0.7], [4.5, 3.6], [2.4, 0.9]):
            q = robot.stow((xy[0], xy[1], 0.0))
            pyb = ctx.physics.base_clearance(q)
            grid = ctx.grid.clearance_at(*xy) - 0.25
            assert abs(pyb - grid) < 0.08, (xy, pyb, grid)
    finally:
        ctx.close()


@pytest.mark.parametrize("scene_id", ["living_room_01", "kitchen_01", "bedroom_01"])
def test_grid_free_space_is_collision_free_in_pybullet(scenes, scene_id):
    s = scenes[scene_id]
    robot = default_robot()
    ctx = SceneContext(s)
    rng = np.random.default_rng(0)
    x0, x1, y0, y1 = s.bounds
    try:
        checked = 0
        for _ in range(400):
            x, y = rng.uniform(x0, x1), rng.uniform(y0, y1)
            if ctx.grid.is_free(x, y, FOOTPRINT_RADIUS):
                checked += 1
                assert not ctx.physics.in_collision(robot.stow((x, y, rng.uniform(-3, 3)))), (x, y)
        assert checked > 50
    finally:
        ctx.close()


def test_robot_start_is_free_everywhere(scenes):
    robot = default_robot()
    for s in scenes.values():
        ctx = SceneContext(s)
        try:
            assert not ctx.physics.in_collision(robot.stow(s.robot_start)), s.id
            assert ctx.grid.is_free(*s.robot_start[:2], FOOTPRINT_RADIUS), s.id
        finally:
            ctx.close()


def test_render_command_writes_png(tmp_path):
    from coactive_torch.world.__main__ import main as world_main

    out = tmp_path / "scene.png"
    assert world_main(["render", "kitchen_01", "--out", str(out)]) == 0
    data = out.read_bytes()
    assert data[:8] == b"\x89PNG\r\n\x1a\n" and len(data) > 10_000


@pytest.mark.slow  # the render command as a subprocess; its main() is tested in-process here
def test_render_command_unknown_scene_is_a_clear_error(tmp_path):
    res = subprocess.run(
        [
            sys.executable,
            "-m",
            "coactive_torch.world",
            "render",
            "no_such_room",
            "--out",
            str(tmp_path / "x.png"),
        ],
        capture_output=True,
        text=True,
        timeout=120,
    )
    assert res.returncode == 2
    assert "no scene 'no_such_room'" in res.stderr and "Traceback" not in res.stderr


def test_grid_clearance_is_differentiable(scenes):
    ctx = SceneContext(scenes["living_room_01"])
    try:
        # Off the cell lines: bilinear interpolation has kinks on them.
        xy = torch.tensor([[4.013, 1.027], [2.531, 0.912]], dtype=torch.float64, requires_grad=True)
        c = ctx.grid.clearance(xy)
        (g,) = torch.autograd.grad(c.sum(), xy)
        eps = 1e-4
        for i in range(2):
            for j in range(2):
                d = torch.zeros_like(xy)
                d[i, j] = eps
                num = (ctx.grid.clearance(xy + d)[i] - ctx.grid.clearance(xy - d)[i]) / (2 * eps)
                assert abs(float(num.detach()) - float(g[i, j])) < 1e-3
    finally:
        ctx.close()


def test_stop_objects_are_items_and_furniture_with_a_body(scenes):
    """What a stop can be about: every item and every solid piece; windows and doors are not."""
    seen_fixture = False
    for scene in scenes.values():
        ids = [o.id for o in scene.stop_objects]
        assert ids == [o.id for o in scene.objects if o.id in set(ids)]  # file order
        for o in scene.objects:
            expected = o.category.kind == "item" or o.category.collides
            assert (o.id in ids) == expected, (scene.id, o.id)
            seen_fixture |= o.category.name in ("window", "door")
    assert seen_fixture  # the shipped scenes hold a wall fixture the property leaves out
