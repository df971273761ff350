"""Ambiguous training items: each acts on an object with a same-category twin close by.

They let attribution accuracy tell credit-assignment methods apart where a correction has two
explanations (a wrong referent or another spot), and they stay out of the test split so the
test metrics remain comparable with runs before them.
"""

from __future__ import annotations

import dataclasses
import hashlib
import math

import pytest

from coactive_torch.data.ambiguity import AMBIGUITY_RADIUS, AMBIGUOUS_TAG, twins
from coactive_torch.data.dataset import validate_instruction
from coactive_torch.data.instructions import TAGS
from coactive_torch.errors import DataError
from coactive_torch.world.paths import INSTRUCTIONS_DIR

TEST_YAML_SHA256 = "f0cbb06a803b4ac34799b1fbe7ab9af41354f977f31a2e0a5488ef76c1ce9c46"
"""test.yaml as Table 1 was measured on; a change makes the study's test metrics incomparable."""


def ambiguous(items):
    return [i for i in items if AMBIGUOUS_TAG in i.tags]


def test_the_tag_is_known():
    assert AMBIGUOUS_TAG in TAGS


def test_the_default_training_data_holds_12_to_20_ambiguous_items(dataset):
    items = ambiguous(dataset.train)
    assert 12 <= len(items) <= 20, len(items)
    # Over several scenes, with navigations and manipulations both (stand side and placement).
    assert len({i.task.scene_id for i in items}) >= 5
    assert any(len(i.gold) == 1 for i in items) and any(len(i.gold) >= 4 for i in items)


def test_every_ambiguous_item_acts_on_an_object_with_a_close_twin(dataset):
    """Measured here from the scene's own poses, not through ``twins``, so a bug there shows."""
    for ins in ambiguous(dataset.train):
        scene = dataset.scenes[ins.task.scene_id]
        named = {oid for step in ins.gold for oid in step.action.objects}
        nearest = math.inf
        for oid in named:
            obj = scene.object(oid)
            for other in scene.objects:
                if other.id != oid and other.category.key == obj.category.key:
                    d = math.dist(obj.center[:2], other.center[:2])
                    nearest = min(nearest, d)
        assert nearest <= AMBIGUITY_RADIUS + 1e-9, (ins.id, nearest)
        found = twins(ins, scene)
        assert found and found[0].distance == pytest.approx(nearest), ins.id
        validate_instruction(ins, dataset.context(ins.task.scene_id))


def test_the_test_split_is_unchanged_and_holds_no_ambiguous_item(dataset):
    assert not ambiguous(dataset.test)
    assert all(i.id.startswith("te_") for i in dataset.test)
    digest = hashlib.sha256((INSTRUCTIONS_DIR / "test.yaml").read_bytes()).hexdigest()
    assert digest == TEST_YAML_SHA256


def test_an_ambiguous_tag_without_a_twin_is_refused_by_name(dataset):
    # kitchen_01 has one fridge: "go to the fridge" has a single explanation.
    plain = next(i for i in dataset.train if i.task.text == "go to the fridge please")
    tagged = dataclasses.replace(plain, tags=plain.tags | {AMBIGUOUS_TAG})
    assert twins(tagged, dataset.scenes["kitchen_01"]) == []
    with pytest.raises(DataError) as err:
        validate_instruction(tagged, dataset.context("kitchen_01"))
    assert err.value.field == f"{plain.where}.tags"
    assert "fridge_1" in err.value.problem and f"{AMBIGUITY_RADIUS} m" in err.value.problem
    # The same item untagged is fine.
    validate_instruction(plain, dataset.context("kitchen_01"))


def test_twins_within_a_smaller_radius_are_fewer(dataset):
    items = ambiguous(dataset.train)
    near = [i for i in items if twins(i, dataset.scenes[i.task.scene_id], radius=0.25)]
    assert 0 < len(near) < len(items)  # the radius is read, and the items vary in distance
