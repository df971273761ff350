"""A small synthetic kitchen for the language tests, and tests of its spatial relations.

The scene is built in code (not read from ``scenes/``) so the tests do not depend on the
dataset: two mugs (blue on the counter, red on the table), two white cups (one on the
counter right next to the sink, one on the table), milk on the counter, an apple in the
closed fridge, a sofa, a lamp that is off, a table.
"""

from __future__ import annotations

import numpy as np
import pytest

from coactive_torch.data.instructions import Task
from coactive_torch.world.context import SceneContext
from coactive_torch.world.domain import Action, parse_action
from coactive_torch.world.scene_io import parse_scene

KITCHEN = {
    "id": "lang_kitchen",
    "room_type": "kitchen",
    "bounds": {"x": [0.0, 6.0], "y": [0.0, 5.0]},
    "objects": [
        {
            "id": "counter_1",
            "category": "counter",
            "attributes": {"colour": "white"},
            "pose": [1.2, 0.35, 0],
            "extents": [1.6, 0.6, 0.9],
        },
        {
            "id": "sink_1",
            "category": "sink",
            "attributes": {"material": "steel"},
            "pose": [2.4, 0.35, 0],
            "extents": [0.8, 0.6, 0.9],
        },
        {
            "id": "fridge_1",
            "category": "fridge",
            "attributes": {"colour": "silver"},
            "pose": [5.5, 0.5, 90],
            "extents": [0.8, 0.8, 1.8],
            "state": {"open": False},
        },
        {
            "id": "dining_table_1",
            "category": "dining_table",
            "attributes": {"material": "wood"},
            "pose": [3.2, 3.0, 0],
            "extents": [1.2, 0.8, 0.75],
        },
        {
            "id": "sofa_1",
            "category": "sofa",
            "attributes": {"colour": "grey"},
            "pose": [0.6, 3.2, 0],
            "extents": [0.9, 1.8, 0.85],
        },
        {
            "id": "lamp_1",
            "category": "lamp",
            "attributes": {"colour": "white"},
            "pose": [5.6, 4.6, 0],
            "extents": [0.35, 0.35, 1.6],
            "state": {"on": False},
        },
        {
            "id": "mug_1",
            "category": "mug",
            "attributes": {"colour": "blue", "material": "ceramic"},
            "on": "counter_1",
            "pose": [0.9, 0.35],
            "extents": [0.09, 0.09, 0.11],
        },
        {
            "id": "mug_2",
            "category": "mug",
            "attributes": {"colour": "red", "material": "ceramic"},
            "on": "dining_table_1",
            "pose": [3.5, 3.0],
            "extents": [0.09, 0.09, 0.11],
        },
        {
            "id": "cup_1",
            "category": "cup",
            "attributes": {"colour": "white"},
            "on": "counter_1",
            "pose": [1.85, 0.35],
            "extents": [0.08, 0.08, 0.09],
        },
        {
            "id": "cup_2",
            "category": "cup",
            "attributes": {"colour": "white"},
            "on": "dining_table_1",
            "pose": [2.9, 3.1],
            "extents": [0.08, 0.08, 0.09],
        },
        {
            "id": "milk_1",
            "category": "milk",
            "attributes": {"colour": "white"},
            "on": "counter_1",
            "pose": [0.6, 0.35],
            "extents": [0.08, 0.08, 0.2],
        },
        {
            "id": "apple_1",
            "category": "apple",
            "attributes": {"colour": "red"},
            "in": "fridge_1",
            "pose": [5.5, 0.5],
            "extents": [0.08, 0.08, 0.08],
        },
    ],
    "people": [
        {"id": "person_1", "pose": [1.6, 3.2, 0], "activity": "reading", "posture": "sitting"}
    ],
    "robot": {"pose": [4.0, 2.0, 90]},
}


def kitchen_scene(vocab, **changes):
    """The synthetic kitchen (``changes`` overrides top-level fields)."""
    raw = {**KITCHEN, **changes}
    return parse_scene(raw, "<test kitchen>", vocab)


def seq(text: str) -> tuple[Action, ...]:
    """``"NAVIGATE(a) PICK(a)"`` → actions."""
    return tuple(parse_action(t) for t in text.split())


def task(text: str, scene_id: str = "lang_kitchen") -> Task:
    """A task in the synthetic kitchen."""
    return Task(f"t:{text}", scene_id, text)


@pytest.fixture(scope="module")
def kitchen(vocab):
    return SceneContext(kitchen_scene(vocab))


def test_relation_matrices_follow_geometry_and_support(kitchen):
    from coactive_torch.language.semantics import RELATIONS
    from coactive_torch.language.spatial import relation_matrices

    scene = kitchen.scene
    R = relation_matrices(scene)
    idx = {o.id: k for k, o in enumerate(scene.objects)}
    near, on, inside, with_ = (R[RELATIONS.index(r)] for r in ("near", "on", "in", "with"))
    assert R.shape == (len(RELATIONS), len(scene.objects), len(scene.objects))
    # the counter cup is next to the sink; the table cup is far from it
    assert near[idx["cup_1"], idx["sink_1"]] > 0.9
    assert near[idx["cup_2"], idx["sink_1"]] < 0.05
    # support relations come from the scene's support field
    assert on[idx["mug_2"], idx["dining_table_1"]] == 1.0
    assert inside[idx["apple_1"], idx["fridge_1"]] == 1.0
    assert with_[idx["dining_table_1"], idx["mug_2"]] == 1.0
    assert np.all(np.diagonal(near) == 0)
