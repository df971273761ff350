"""Scene validation: impossible geometry, wrongly typed values and limits are DataErrors.

Each case edits one field of a shipped scene (parsed, in memory) and checks the error
names the field and the problem; the overlap index is checked against all pairs.
"""

from __future__ import annotations

import copy
import math
from typing import Any

import numpy as np
import pytest

from coactive_torch.errors import DataError
from coactive_torch.world.overlaps import first_overlap, overlapping_pairs, polygons_overlap
from coactive_torch.world.paths import SCENES_DIR
from coactive_torch.world.scene_io import MAX_OBJECTS, parse_scene
from coactive_torch.yaml_io import read_yaml

HUGE = int("9" * 400)  # beyond the float range: float() raises OverflowError


@pytest.fixture(scope="module")
def kitchen() -> dict[str, Any]:
    """kitchen_01.yaml as parsed (objects[8] is the island, objects[9] the trash can)."""
    raw = read_yaml(SCENES_DIR / "kitchen_01.yaml")
    assert raw["objects"][8]["id"] == "kitchen_island_1"
    assert raw["objects"][9]["id"] == "trash_can_1"
    return raw


def rejects(vocab, raw: dict[str, Any], field: str, problem: str) -> None:
    """``raw`` fails with ``k.yaml: FIELD: ...PROBLEM...``."""
    with pytest.raises(DataError) as err:
        parse_scene(raw, "k.yaml", vocab)
    assert err.value.file == "k.yaml"
    assert err.value.field == field, str(err.value)
    assert problem in err.value.problem, str(err.value)


def edited(raw: dict[str, Any], top: dict[Any, Any]) -> dict[str, Any]:
    out = copy.deepcopy(raw)
    out.update(top)
    return out


def test_the_unedited_scene_loads(vocab, kitchen):
    assert parse_scene(copy.deepcopy(kitchen), "k.yaml", vocab).object("kitchen_island_1")


# ---------------------------------------------------------------- impossible geometry


def test_a_wall_through_the_kitchen_island(vocab, kitchen):
    raw = edited(kitchen, {"walls": [{"from": [2.4, 1.5], "to": [2.4, 3.5]}]})
    rejects(vocab, raw, "walls[0]", "runs through 'kitchen_island_1' (objects[8])")
    # The same wall in the free strip west of the island is fine.
    parse_scene(edited(kitchen, {"walls": [{"from": [1.2, 1.2], "to": [1.2, 3.0]}]}), "k", vocab)


def test_a_wall_flush_against_furniture_is_allowed(vocab, kitchen):
    # The island's west face is x = 1.6; a 0.1 m wall centred at 1.55 touches it, one at
    # 1.57 cuts 2 cm into it (more than the 1 cm slack).
    flush = edited(kitchen, {"walls": [{"from": [1.55, 2.0], "to": [1.55, 2.8]}]})
    parse_scene(flush, "k.yaml", vocab)
    into = edited(kitchen, {"walls": [{"from": [1.57, 2.0], "to": [1.57, 2.8]}]})
    rejects(vocab, into, "walls[0]", "runs through 'kitchen_island_1'")


@pytest.mark.parametrize(
    ("thickness", "problem"),
    [(-0.1, "got -0.1"), (0, "got 0"), (1000, "got 1000"), (4.5, "got 4.5")],
)
def test_absurd_wall_thickness(vocab, kitchen, thickness, problem):
    wall = {"from": [1.2, 1.2], "to": [1.2, 3.0], "thickness": thickness}
    raw = edited(kitchen, {"walls": [wall]})
    rejects(vocab, raw, "walls[0].thickness", "wall thickness must be in (0, 0.5] m, " + problem)


def test_absurd_wall_height(vocab, kitchen):
    raw = edited(kitchen, {"walls": [{"from": [1.2, 1.2], "to": [1.2, 3.0], "height": -2}]})
    rejects(vocab, raw, "walls[0].height", "wall height must be in (0, 2.4] m")


def test_a_person_standing_inside_the_island(vocab, kitchen):
    raw = copy.deepcopy(kitchen)
    raw["people"][0]["pose"] = [2.4, 2.4, -90]
    rejects(vocab, raw, "people[0].pose", "'person_1' stands inside 'kitchen_island_1'")
    # The island's south face is y = 2.0: a body (0.25 m radius) 0.1 m from it cuts in;
    # one 0.3 m from it does not.
    raw["people"][0]["pose"] = [2.4, 1.9, -90]
    rejects(vocab, raw, "people[0].pose", "stands inside 'kitchen_island_1'")
    raw["people"][0]["pose"] = [2.4, 1.7, -90]
    parse_scene(raw, "k.yaml", vocab)


def test_a_person_inside_a_wall(vocab, kitchen):
    raw = edited(kitchen, {"walls": [{"from": [4.0, 1.0], "to": [4.0, 1.5]}]})
    raw["people"][0]["pose"] = [4.0, 1.2, -90]
    rejects(vocab, raw, "people[0].pose", "'person_1' is inside the wall walls[0]")


def test_furniture_below_the_floor(vocab, kitchen):
    raw = copy.deepcopy(kitchen)
    raw["objects"][9]["elevation"] = -5
    rejects(vocab, raw, "objects[9].elevation", "-5 m is below the floor")


def test_support_chains_are_bounded(vocab, kitchen):
    # A chain of supports is followed recursively; without a bound, a long one would
    # exhaust the interpreter's stack before any height check ran.
    raw = copy.deepcopy(kitchen)
    chain = [
        {
            "id": f"box_{k}",
            "category": "box",
            "pose": [2.4, 2.4],
            "extents": [0.1, 0.1, 0.001],
            "on": f"box_{k - 1}" if k else "kitchen_island_1",
        }
        for k in range(1200)
    ]
    raw["objects"] = raw["objects"] + chain[::-1]
    with pytest.raises(DataError, match="supports are stacked more than 32 deep"):
        parse_scene(raw, "k.yaml", vocab)


# ---------------------------------------------------------------- types and formats


def test_an_id_with_a_trailing_newline(vocab, kitchen):
    raw = copy.deepcopy(kitchen)
    raw["objects"][9]["id"] = "trash_can_1\n"
    rejects(vocab, raw, "objects[9].id", "'trash_can_1\\n' is not an id")


@pytest.mark.parametrize(
    ("where", "value", "field", "problem"),
    [
        ("category", ["fridge"], "objects[0].category", "expected a category name, got ['fridge']"),
        ("attributes", ["silver"], "objects[0].attributes", "expected a mapping, got list"),
        ("attributes", 5, "objects[0].attributes", "expected a mapping, got int"),
        ("state", "closed", "objects[0].state", "expected a mapping, got str"),
        ("fragile", "no", "objects[0].fragile", "expected true or false, got 'no'"),
        ("pose", [HUGE, 0.35, 90], "objects[0].pose[0]", "expected a finite number"),
        ("pose", [0.4, 0.35, 1e6], "objects[0].pose[2]", "must be within ±360 degrees"),
        ("extents", [[0.7], 0.8, 1.8], "objects[0].extents[0]", "expected a number"),
        ("on", ["counter_1"], "objects[0].on", "is not an id"),
    ],
)
def test_wrongly_typed_object_fields(vocab, kitchen, where, value, field, problem):
    raw = copy.deepcopy(kitchen)
    raw["objects"][0][where] = value
    rejects(vocab, raw, field, problem)


def test_state_values_must_be_real_booleans(vocab, kitchen):
    raw = copy.deepcopy(kitchen)
    raw["objects"][0]["state"] = {"open": "no"}
    rejects(vocab, raw, "objects[0].state.open", "expected true or false, got 'no'")


@pytest.mark.parametrize(
    ("value", "problem"),
    [(["stove_1"], "['stove_1'] is not an id"), (7, "7 is not an id"), ("oven_9", "not an object")],
)
def test_attends_to_must_name_an_object(vocab, kitchen, value, problem):
    raw = copy.deepcopy(kitchen)
    raw["people"][0]["attends_to"] = value
    rejects(vocab, raw, "people[0].attends_to", problem)


@pytest.mark.parametrize(
    ("top", "field", "problem"),
    [
        ({"walls": 5}, "walls", "expected a list, got int"),
        ({"walls": "north"}, "walls", "expected a list, got str"),
        ({"people": {"id": "p"}}, "people", "expected a list, got dict"),
        ({"objects": "fridge"}, "objects", "expected a list, got str"),
        ({"objects": []}, "objects", "expected a non-empty list"),
        ({"description": ["x"] * 5}, "description", "expected text, got ['x', 'x'"),
        ({"room_type": ["kitchen"]}, "room_type", "unknown room type ['kitchen']"),
        ({"robot": {"pose": [0.9, 2.0, HUGE]}}, "robot.pose[2]", "expected a finite number"),
        ({"robot": {"pose": [0.9, 2.0, math.nan]}}, "robot.pose[2]", "expected a finite number"),
        ({"bounds": {"x": [0.0, math.inf], "y": [0, 4]}}, "bounds.x[1]", "finite number"),
        ({"bounds": {"x": [5e3, 5.005e3], "y": [0, 4]}}, "bounds.x[0]", "more than the 1000"),
        ({1: "x"}, "1", "unknown field"),
    ],
)
def test_wrongly_typed_scene_fields(vocab, kitchen, top, field, problem):
    rejects(vocab, edited(kitchen, top), field, problem)


def test_a_long_value_is_shortened_in_the_message(vocab, kitchen):
    raw = copy.deepcopy(kitchen)
    raw["objects"][0]["pose"] = list(range(10_000))
    with pytest.raises(DataError) as err:
        parse_scene(raw, "k.yaml", vocab)
    assert err.value.field == "objects[0].pose" and len(str(err.value)) < 200
    assert "(58890 characters)" in err.value.problem


def test_object_count_is_limited(vocab, kitchen):
    raw = copy.deepcopy(kitchen)
    raw["objects"] = raw["objects"] * (MAX_OBJECTS // len(raw["objects"]) + 1)
    rejects(vocab, raw, "objects", f"more than the {MAX_OBJECTS} allowed")
    # The limit is checked first, so a duplicate id is not what is reported.
    with pytest.raises(DataError, match="duplicate object id"):
        parse_scene(raw, "k.yaml", vocab, max_objects=10 * MAX_OBJECTS)


# ---------------------------------------------------------------- the overlap index


def random_boxes(rng: np.random.Generator, n: int, span: float, snapped: bool):
    """``n`` rectangles: random, or snapped to a grid so many exactly touch or coincide."""
    if snapped:
        centre = np.round(rng.uniform(0, span, (n, 2)) * 4) / 4
        half = rng.choice([0.125, 0.25, 0.5], (n, 2))
        yaw = rng.choice([0.0, np.pi / 2, np.pi / 4, np.pi], n)
    else:
        centre = rng.uniform(0, span, (n, 2))
        half = rng.uniform(0.02, 1.0, (n, 2))
        yaw = rng.uniform(-np.pi, np.pi, n)
    corners = np.array([[1, 1], [-1, 1], [-1, -1], [1, -1]])[None] * half[:, None, :]
    c, s = np.cos(yaw)[:, None], np.sin(yaw)[:, None]
    polys = (
        np.stack(
            [corners[..., 0] * c - corners[..., 1] * s, corners[..., 0] * s + corners[..., 1] * c],
            axis=-1,
        )
        + centre[:, None, :]
    )
    z_lo = rng.choice([0.0, 0.5, 1.0], n)
    return polys, z_lo, z_lo + rng.choice([0.5, 1.0], n)


def brute_force(polys, z_lo, z_hi, groups=None) -> list[tuple[int, int]]:
    """The all-pairs loop the index replaced."""
    n = len(polys)
    return [
        (i, j)
        for i in range(n)
        for j in range(i + 1, n)
        if z_lo[i] < z_hi[j]
        and z_lo[j] < z_hi[i]
        and (groups is None or groups[i] == groups[j])
        and polygons_overlap(polys[i], polys[j])
    ]


@pytest.mark.parametrize("seed", range(8))
def test_indexed_overlaps_equal_all_pairs(seed):
    rng = np.random.default_rng(seed)
    snapped = seed % 2 == 0
    polys, z_lo, z_hi = random_boxes(rng, 120, span=4.0 if seed < 4 else 12.0, snapped=snapped)
    groups = rng.integers(0, 3, len(polys)) if seed % 3 == 0 else None
    want = brute_force(polys, z_lo, z_hi, groups)
    assert overlapping_pairs(polys, z_lo, z_hi, groups) == want
    assert first_overlap(polys, z_lo, z_hi, groups) == (want[0] if want else None)
    # Dense and sparse draws both have pairs on each side of the test.
    assert 0 < len(want) < 120 * 119 // 2


def test_touching_boxes_do_not_overlap():
    unit = np.array([[0.0, 0.0], [1.0, 0.0], [1.0, 1.0], [0.0, 1.0]])
    shifts = np.array([[0.0, 0.0], [1.0, 0.0], [0.0, 1.0], [1.0, 1.0], [0.0, 0.0]])
    polys = unit[None] + shifts[:, None, :]
    z_lo, z_hi = np.zeros(5), np.ones(5)
    # Edge- and corner-touching neighbours do not overlap; the copy of box 0 does.
    assert overlapping_pairs(polys, z_lo, z_hi) == brute_force(polys, z_lo, z_hi) == [(0, 4)]
    # Stacked (touching in z) boxes do not overlap either.
    assert first_overlap(polys[[0, 4]], np.array([0.0, 1.0]), np.array([1.0, 2.0])) is None
    assert first_overlap(polys[:1], z_lo[:1], z_hi[:1]) is None
    assert first_overlap(polys[:0], z_lo[:0], z_hi[:0]) is None


def test_the_scene_reports_the_pair_the_loop_found_first(vocab, kitchen):
    # Two free-standing copies of the island: the first pair is (island, copy 1).
    raw = copy.deepcopy(kitchen)
    for k in (1, 2):
        twin = copy.deepcopy(raw["objects"][8])
        twin["id"] = f"island_copy_{k}"
        raw["objects"].append(twin)
    rejects(vocab, raw, "objects[24].pose", "'island_copy_1' overlaps 'kitchen_island_1'")
    # Two mugs in one spot on the island.
    raw = copy.deepcopy(kitchen)
    raw["objects"][18]["pose"] = raw["objects"][17]["pose"]
    rejects(vocab, raw, "objects[18].pose", "'mug_2' overlaps 'mug_1' on 'kitchen_island_1'")


@pytest.mark.parametrize("extents", [[0.7, 0.8, 0], [0.7, 1e-300, 1.8], [0.7, 0.8, 6.5]])
def test_absurd_extents(vocab, kitchen, extents):
    raw = copy.deepcopy(kitchen)
    raw["objects"][0]["extents"] = extents
    rejects(vocab, raw, "objects[0].extents", "each extent must be in [0.001, 6] m")
