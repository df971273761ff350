"""Shared fixtures: the repository's scenes and dataset, loaded once per test session."""

from __future__ import annotations

import os

import pytest

os.environ.setdefault("MPLBACKEND", "Agg")
# One thread per process: CI has 2 cores and the tests are many small tensor ops.
import torch

torch.set_num_threads(1)

from coactive_torch.world.paths import SCENES_DIR  # noqa: E402


@pytest.fixture(scope="session")
def vocab():
    from coactive_torch.world.categories import load_vocabulary

    return load_vocabulary()


@pytest.fixture(scope="session")
def scenes(vocab):
    from coactive_torch.world.scene_io import load_scenes

    return load_scenes(SCENES_DIR, vocab)


@pytest.fixture(scope="session")
def dataset():
    from coactive_torch.data.dataset import load_dataset

    ds = load_dataset()
    yield ds
    ds.close()


@pytest.fixture(scope="session")
def robot():
    from coactive_torch.world.robot import RobotModel

    return RobotModel(dtype=torch.float64)


@pytest.fixture(scope="session")
def living_room(scenes):
    return scenes["living_room_01"]


@pytest.fixture(scope="module")
def ctx(living_room):
    """living_room_01's SceneContext (pybullet world, grids), one per test module."""
    from coactive_torch.world.context import SceneContext

    c = SceneContext(living_room)
    yield c
    c.close()
