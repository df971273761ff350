"""Builds every part of a run from its (resolved) config — the one place configs become objects.

A checkpoint's saved config is the recipe: :func:`build` on it rebuilds the same modules,
user, oracle and learner, and the checkpoint's state dicts fill them in.
"""

from __future__ import annotations

from collections.abc import Iterable, Mapping, Sequence
from dataclasses import dataclass
from pathlib import Path
from typing import Any

import torch
from hydra.utils import instantiate
from omegaconf import DictConfig, OmegaConf

from coactive_torch.attribution.attributor import Attributor
from coactive_torch.data.dataset import (
    Dataset,
    default_instruction_files,
    files_fingerprint,
    load_dataset,
)
from coactive_torch.feedback.base import SimulatedUser
from coactive_torch.feedback.persona import as_persona
from coactive_torch.learning.learner import CoactiveLearner
from coactive_torch.learning.oracle import Oracle
from coactive_torch.learning.targets import allowed_targets, check_targets
from coactive_torch.memo import caching_enabled, register
from coactive_torch.planning.candidates.pool_store import PoolStore
from coactive_torch.planning.config import PlannerConfig
from coactive_torch.planning.cost.plan_cost import PlanCost
from coactive_torch.planning.planner import TrajectoryPlanner
from coactive_torch.world.paths import SCENES_DIR
from coactive_torch.world.robot import RobotModel, default_robot


def make_planner(
    *,
    k: int = 5,
    candidates: int = 8,
    arm_candidates: int = 5,
    base_planners: Sequence[str] = ("RRTConnect", "BITstar"),
    arm_planners: Sequence[str] = ("RRTConnect", "BITstar"),
    seed: int = 0,
    initial_weights: Mapping[str, float] | None = None,
    pool_store: str | None = None,
) -> TrajectoryPlanner:
    """A :class:`TrajectoryPlanner` from plain config values.

    ``pool_store``: a directory, or ``None``.
    """
    cost = PlanCost.from_dict(dict(initial_weights)) if initial_weights else PlanCost()
    config = PlannerConfig(
        k=int(k),
        candidates=int(candidates),
        arm_candidates=int(arm_candidates),
        base_planners=tuple(base_planners),
        arm_planners=tuple(arm_planners),
        seed=int(seed),
    )
    return TrajectoryPlanner(
        cost, config=config, pool_store=PoolStore(pool_store) if pool_store else None
    )


@dataclass
class Run:
    """Everything a training or evaluation run needs.

    Attributes:
        dataset: Scenes and instructions.
        learner: Modules, attributor and update rule.
        user: The simulated user.
        theta_star: The user's hidden path weights.
        oracle: y* and hidden-utility rankings.
        robot: Kinematics.
    """

    dataset: Dataset
    learner: CoactiveLearner
    user: SimulatedUser
    theta_star: torch.Tensor
    oracle: Oracle
    robot: RobotModel


_SHARED: dict[tuple, Dataset] = {}
register(
    f"{__name__}._SHARED",
    owner="process",
    key="the scenes folder, the instruction files and the bytes of every file a load could read",
    clear=_SHARED.clear,
)


def load_data(cfg: DictConfig | Mapping[str, Any], *, shared: bool = False) -> Dataset:
    """The dataset named by ``cfg.data`` (repository data when unset).

    Args:
        cfg: A config with a ``data`` node.
        shared: Reuse a dataset this process already loaded from the same files (same
            names and bytes). Its scene contexts keep the planner's θ-independent caches, so
            consecutive runs of a sweep in one worker process plan warm. Shared datasets are
            never closed by a run.
    """
    data = cfg["data"]
    scenes = Path(data.get("scenes_dir") or SCENES_DIR)
    files = data.get("instruction_files")
    files = [Path(f) for f in files] if files else None
    if not shared:
        return load_dataset(scenes, files)
    # Keyed by every file the load could read (before reading them as a dataset), so a hit
    # skips loading and validating (seconds: every scene's pybullet world) and a change misses.
    candidates = sorted(scenes.glob("*.yaml")) + list(files or default_instruction_files())
    try:
        key = (
            str(scenes.resolve()),
            tuple(str(Path(f).resolve()) for f in files or ()),
            files_fingerprint(candidates),
        )
    except OSError:
        return load_dataset(scenes, files)  # raises the DataError naming the missing file
    if not caching_enabled():
        return load_dataset(scenes, files)
    if key not in _SHARED:
        _SHARED[key] = load_dataset(scenes, files)
    return _SHARED[key]


def build(
    cfg: DictConfig | Mapping[str, Any],
    dataset: Dataset | None = None,
    *,
    trusted_targets: Iterable[str] = (),
    source: str = "<config>",
) -> Run:
    """Build a run from a resolved config (see ``coactive_torch/conf/config.yaml``).

    Every part is ``hydra.utils.instantiate``-d from its group's ``_target_``: the language
    module (``grounding``), the planner, the simulated user with its noise (``feedback``),
    the persona (θ* and how the user clicks: ``persona``), the attributor and the learner
    (``learning``, given the other modules).
    Every ``_target_`` in ``cfg`` is checked against the allow-list first
    (:mod:`~coactive_torch.learning.targets`); ``cfg``'s own ``trusted_targets`` are ignored,
    so a checkpoint's config cannot widen it.

    Args:
        cfg: The resolved config.
        dataset: The dataset to use (default: the one ``cfg.data`` names).
        trusted_targets: Extra ``_target_`` names the caller vouches for (the user's own
            command line, never a file's content).
        source: Where ``cfg`` came from, for error messages.

    Raises:
        DataError: for a ``_target_`` outside the allow-list (before anything is built).
    """
    if isinstance(cfg, DictConfig):
        cfg = OmegaConf.to_container(cfg, resolve=True)
    check_targets(cfg, allowed=allowed_targets(trusted_targets), source=source)
    dataset = dataset or load_data(cfg)
    # The shared model (kinematics alone, no state): the process-wide memos keyed by the robot
    # (the user's answers and stops, y*'s utilities) then serve a sweep worker's next runs.
    robot = default_robot()
    grounder = instantiate(cfg["grounding"])
    planner = instantiate(cfg["planner"])
    attributor = instantiate(cfg["attribution"])
    if not isinstance(attributor, Attributor):
        raise TypeError(
            f"attribution._target_ must build an Attributor, got {type(attributor).__name__}"
        )
    learner = instantiate(
        cfg["learning"], grounder=grounder, planner=planner, attributor=attributor, robot=robot
    )
    user = instantiate(cfg["feedback"])
    if not isinstance(user, SimulatedUser):
        raise TypeError(f"feedback._target_ must build a SimulatedUser, got {type(user).__name__}")
    # The persona: θ* (the harness's: a panel's is its members' mean) and the hand the user
    # clicks with (a panel answers each interaction as one member). A config saved before
    # personas had a precision builds θ* alone: exact clicks, the user as it is.
    persona = as_persona(
        instantiate(cfg["persona"]), name=str(cfg["persona"].get("name", "persona"))
    )
    theta_star = persona.theta_star
    user = persona.answering(user)
    # The oracle ranks with the same candidate generator the learner's planner uses.
    oracle = Oracle(planner=planner, theta_star=theta_star, robot=robot)
    return Run(
        dataset=dataset,
        learner=learner,
        user=user,
        theta_star=theta_star,
        oracle=oracle,
        robot=robot,
    )
