"""The train/eval configs: structured (types and keys checked at compose time).

Every part built from its group's ``_target_``, shared blocks written once.
"""

from __future__ import annotations

import subprocess
import sys

import pytest
from hydra import compose, initialize_config_dir
from hydra.errors import ConfigCompositionException
from omegaconf import OmegaConf

from coactive_torch.config_schema import EvalConfig, TrainConfig, check_config
from coactive_torch.errors import DataError
from coactive_torch.experiments.sweep import sweep_command
from coactive_torch.learning.factory import make_planner
from coactive_torch.planning.planner import TrajectoryPlanner
from coactive_torch.world.paths import CONF_DIR


class OtherPlanner(TrajectoryPlanner):
    """A planner class a user plugs in through ``planner._target_``."""


def other_planner(**kwargs) -> OtherPlanner:
    """Builds :class:`OtherPlanner` from the planner group's keys."""
    base = make_planner(**kwargs)
    return OtherPlanner(base.cost, config=base.config, pool_store=base.pool_store)


def _compose(overrides: list[str], name: str = "config", **kw):
    with initialize_config_dir(config_dir=str(CONF_DIR), version_base="1.3"):
        return compose(name, overrides=overrides, **kw)


@pytest.mark.parametrize(
    "override",
    [
        "seed=abc",
        "train.passes=many",
        "learning.lr_lang=fast",
        "feedback.noise.fraction=lots",
        "train.progress=maybe",
        "planner.candidates=[1,2]",
        "train.pasess=2",
        "learning.rate=1",
    ],
)
def test_a_wrong_type_or_unknown_key_fails_at_compose_time(override):
    with pytest.raises(ConfigCompositionException):
        _compose([override])


def test_an_added_key_the_schema_does_not_know_is_refused_by_name():
    cfg = _compose(["+train.pasess=2"])  # '+' adds keys by design: the schema check catches it
    with pytest.raises(DataError, match=r"train\.pasess"):
        check_config(cfg, TrainConfig, source="<command line>")
    check_config(_compose([]), TrainConfig, source="<command line>")  # the shipped defaults pass
    check_config(_compose(["+exp=noise10"]), TrainConfig, source="<command line>")
    with pytest.raises(ConfigCompositionException):
        _compose(["limit=abc"], name="eval")
    check_config(_compose(["checkpoint=x"], name="eval"), EvalConfig, source="<command line>")


@pytest.mark.slow  # the command line end to end; check_config is tested in-process above
def test_the_training_command_rejects_a_typo_with_a_clear_error(tmp_path):
    # A typo our schema check finds, and a value Hydra itself refuses at compose time: both
    # exit 2 (not 1, a crash's status).
    for bad in ("+train.pasess=2", "seed=abc"):
        out = subprocess.run(
            [sys.executable, "-m", "coactive_torch.train", "+exp=smoke", bad],
            cwd=tmp_path,
            capture_output=True,
            text=True,
            timeout=120,
        )
        assert out.returncode == 2, (bad, out.stderr)
        assert bad.lstrip("+").split("=")[0] in out.stderr and "Traceback" not in out.stderr


def test_every_group_names_the_target_that_builds_its_part():
    cfg = OmegaConf.to_container(_compose([]), resolve=True)
    for group in (
        "grounding",
        "planner",
        "feedback",
        "persona",
        "attribution",
        "learning",
        "logger",
    ):
        assert isinstance(cfg[group].get("_target_"), str), group
    assert cfg["feedback"]["user"]["_target_"].endswith("CoactiveUser")


def test_shared_blocks_are_written_once():
    """Each attribution file differs from the combined one in its mode only.

    Every user gets the same noise block; batch learning is online learning with another mode and
    batch size.
    """
    base = OmegaConf.to_container(_compose([]), resolve=True)
    for mode in ("heuristic", "learned"):
        other = OmegaConf.to_container(_compose([f"attribution={mode}"]), resolve=True)[
            "attribution"
        ]
        assert other == {**base["attribution"], "mode": mode}
        assert (CONF_DIR / "attribution" / f"{mode}.yaml").read_text().count("\n") < 8
    for user in ("boolean", "expert", "none", "random", "coactive"):
        assert (
            OmegaConf.to_container(_compose([f"feedback={user}"]))["feedback"]["noise"]
            == base["feedback"]["noise"]
        )
        assert "adversarial" not in (CONF_DIR / "feedback" / f"{user}.yaml").read_text()
    batch = OmegaConf.to_container(_compose(["learning=batch"]), resolve=True)["learning"]
    assert batch == {**base["learning"], "mode": "batch", "batch_size": 10}


def test_the_planner_group_can_swap_the_class(tmp_path, dataset):
    """``planner._target_`` is what builds the planner (not a name the factory ignores)."""
    from coactive_torch.learning.factory import build

    target = f"{__name__}.other_planner"
    cfg = OmegaConf.to_container(
        _compose(["+exp=smoke", f"planner._target_={target}", f"trusted_targets=[{target}]"]),
        resolve=True,
    )
    with pytest.raises(DataError, match=r"planner\._target_: 'test_config\.other_planner'"):
        build(cfg, dataset)  # a name the user has not vouched for is refused
    run = build(cfg, dataset, trusted_targets=cfg["trusted_targets"])
    assert type(run.learner.planner) is OtherPlanner
    assert run.oracle.planner is run.learner.planner


def test_the_study_composes_with_the_slurm_launcher(tmp_path):
    """The keys slurm.yaml's comment tells the user to set exist.

    And the study's sweep composes with it.
    """
    cmd = sweep_command(
        variants=["coactive", "boolean"], seeds=[0, 1], out=tmp_path, jobs=1, launcher="slurm"
    )
    overrides = [
        a for a in cmd[cmd.index("--multirun") + 1 :] if not a.startswith(("+exp=", "seed="))
    ]  # sweeps are expanded by the launcher, not compose
    overrides += [
        "+exp=boolean",
        "seed=0",
        "hydra.launcher.partition=cpu",
        "hydra.launcher.account=mylab",
    ]
    cfg = _compose(overrides, return_hydra_config=True)
    launcher = cfg.hydra.launcher
    assert launcher._target_.endswith("SlurmLauncher")
    assert launcher.partition == "cpu" and launcher.account == "mylab" and launcher.qos is None
    assert launcher.cpus_per_task == 1 and list(launcher.setup) == ["export OMP_NUM_THREADS=1"]
    assert cfg.name == "boolean" and cfg.planner.pool_store == str(
        tmp_path.resolve() / "pool_store"
    )
