"""Shared fixtures: the repository's scenes and dataset, loaded once per test session."""

from __future__ import annotations

import os

import pytest

os.environ.setdefault("MPLBACKEND", "Agg")


def pytest_sessionstart(session):
    # One thread per process: CI has 2 cores and the tests are many small tensor ops. Here,
    # not at import: under xdist the controller, which runs no test, need not import torch.
    if (
        getattr(session.config.option, "numprocesses", 0)
        and "PYTEST_XDIST_WORKER" not in os.environ
    ):
        return
    import torch

    torch.set_num_threads(1)


@pytest.fixture(scope="session")
def vocab():
    from coactive_torch.world.categories import load_vocabulary

    return load_vocabulary()


@pytest.fixture(scope="session")
def scenes(vocab):
    from coactive_torch.world.paths import SCENES_DIR
    from coactive_torch.world.scene_io import load_scenes

    return load_scenes(SCENES_DIR, vocab)


@pytest.fixture(scope="session", autouse=True)
def shared_pool_store(tmp_path_factory, worker_id):
    """One candidate-pool store for every training run the suite composes without its own.

    A pool read from the store equals the pool generated (``test_determinism.py`` checks it in
    fresh processes, which this fixture does not reach), so sharing changes no result; it spares
    each test file regenerating the default pools of the first instructions (≈ 5 s each). The
    folder is the session's, shared by its xdist workers.
    """
    import coactive_torch.learning.factory as factory

    base = tmp_path_factory.getbasetemp()
    root = (base if worker_id == "master" else base.parent) / "pool_store"
    make_planner = factory.make_planner

    def with_shared_store(*, pool_store: str | None = None, **kwargs):
        return make_planner(pool_store=pool_store or str(root), **kwargs)

    patch = pytest.MonkeyPatch()
    patch.setattr(factory, "make_planner", with_shared_store)
    yield root
    patch.undo()


@pytest.fixture(scope="session")
def dataset():
    from coactive_torch.data.dataset import load_dataset

    ds = load_dataset()
    yield ds
    ds.close()


@pytest.fixture(scope="session")
def robot():
    import torch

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


LONGEST_FIRST = (
    "test_determinism.py",
    "test_training.py",
    "test_learner.py",
    "test_run_safety.py",
    "test_serve_api.py",
    "test_tensorboard.py",
    "test_resume.py",
    "test_planning_collision.py",
    "test_planning_features.py",
)
"""The default suite's longest files (≥ 8 s each on 2 cores), started first.

Each xdist worker runs whole files (``--dist loadfile``, ``--no-loadscope-reorder``), taking
the next file in collection order when it is free; a long file taken last is the suite's
tail. Only the order changes, never what runs."""


def pytest_collection_modifyitems(items):
    rank = {name: i for i, name in enumerate(LONGEST_FIRST)}
    items.sort(key=lambda item: rank.get(item.path.name, len(rank)))  # stable: the rest keep order
