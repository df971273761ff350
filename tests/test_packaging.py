"""The built wheel runs from any directory: configs, scenes and the robot model are package data."""

from __future__ import annotations

import json
import os
import subprocess
import sys
import venv
import zipfile
from pathlib import Path

import pytest

pytestmark = pytest.mark.slow  # builds a wheel and trains from it; CI runs it (`-m slow`)

REPO = Path(__file__).resolve().parents[1]


def _run(cmd: list[str], cwd: Path, env: dict, timeout: float = 600) -> subprocess.CompletedProcess:
    out = subprocess.run(cmd, cwd=cwd, env=env, capture_output=True, text=True, timeout=timeout)
    assert out.returncode == 0, (
        f"{' '.join(cmd)} exited {out.returncode}:\n{out.stdout[-2000:]}\n{out.stderr[-3000:]}"
    )
    return out


@pytest.fixture(scope="module")
def installed(tmp_path_factory) -> tuple[Path, dict]:
    """A venv holding the wheel built from this checkout (its dependencies come from the running
    interpreter's site-packages), and an environment for running it from elsewhere."""
    root = tmp_path_factory.mktemp("wheel")
    dist = root / "dist"
    # The build's own dependencies (setuptools, wheel) are those of the running interpreter: no
    # network.
    _run(
        [
            sys.executable,
            "-m",
            "pip",
            "wheel",
            "--no-deps",
            "--no-build-isolation",
            "-q",
            "-w",
            str(dist),
            str(REPO),
        ],
        cwd=root,
        env=dict(os.environ),
    )
    wheel = next(dist.glob("coactive_torch-*.whl"))
    env_dir = root / "venv"
    venv.EnvBuilder(system_site_packages=True, with_pip=False).create(env_dir)
    python = env_dir / "bin" / "python"
    env = {k: v for k, v in os.environ.items() if k not in ("PYTHONPATH",)}
    env["PATH"] = f"{env_dir / 'bin'}{os.pathsep}{env['PATH']}"
    _run(
        [
            sys.executable,
            "-m",
            "pip",
            "--python",
            str(python),
            "install",
            "--no-deps",
            "--no-index",
            "-q",
            str(wheel),
        ],
        cwd=root,
        env=env,
    )
    return wheel, {"python": str(python), "env": env, "root": root}


def test_wheel_holds_the_configs_scenes_and_robot(installed):
    wheel, _ = installed
    names = set(zipfile.ZipFile(wheel).namelist())
    for member in (
        "coactive_torch/conf/config.yaml",
        "coactive_torch/conf/exp/smoke.yaml",
        "coactive_torch/conf/hydra/launcher/slurm.yaml",
        "coactive_torch/conf/eval.yaml",
        "coactive_torch/scenes/categories.yaml",
        "coactive_torch/scenes/kitchen_01.yaml",
        "coactive_torch/scenes/instructions/train.yaml",
        "coactive_torch/scenes/instructions/test.yaml",
        "coactive_torch/scenes/instructions/wild.yaml",
    ):
        assert member in names, member
    assert any(n.startswith("coactive_torch/world/assets/") and n.endswith(".urdf") for n in names)
    assert not any(n.startswith(("conf/", "scenes/", "tests/")) for n in names)


def test_installed_package_trains_evaluates_and_checks_from_an_empty_directory(installed, tmp_path):
    _, inst = installed
    python, env = inst["python"], inst["env"]
    work = tmp_path / "empty"
    work.mkdir()
    where = _run(
        [python, "-c", "import coactive_torch; print(coactive_torch.__file__)"], cwd=work, env=env
    ).stdout
    assert Path(where.strip()).is_relative_to(Path(python).parents[1]), (
        f"imported {where} instead of the installed wheel"
    )

    last = lambda out: json.loads(out.stdout.strip().splitlines()[-1])  # noqa: E731
    by_module = last(
        _run(
            [python, "-m", "coactive_torch.train", "+exp=smoke", "checkpoint_dir=ck_module"],
            cwd=work,
            env=env,
        )
    )
    by_script = last(
        _run(["coactive-train", "+exp=smoke", "checkpoint_dir=ck_script"], cwd=work, env=env)
    )
    for key in ("ied", "end_m", "end_success", "ndcg@1"):
        assert by_module[key] == by_script[key], (
            key
        )  # one result per config and seed, however started
    assert (work / "ck_script" / "latest.json").exists()
    assert (
        Path(by_script["run_dir"]).resolve().is_relative_to(work.resolve())
    )  # outputs land where it was started

    evaluated = last(_run(["coactive-eval", "checkpoint=ck_script"], cwd=work, env=env))
    assert evaluated["ied"] == pytest.approx(by_script["ied"])

    check = _run([python, "-m", "coactive_torch.data", "check"], cwd=work, env=env)
    summary = json.loads(check.stdout.strip().splitlines()[-1])
    assert summary["scenes"] >= 16 and summary["errors"] == 0


def test_installed_package_takes_the_users_own_configs_and_scenes(installed, tmp_path):
    """``--config-dir`` adds an experiment of the user's.

    ``data.scenes_dir`` points at their scenes.
    """
    _, inst = installed
    python, env = inst["python"], inst["env"]
    work = tmp_path / "mine"
    (work / "conf" / "exp").mkdir(parents=True)
    (work / "conf" / "exp" / "tiny_mine.yaml").write_text(
        "# @package _global_\nname: tiny_mine\ntrain:\n  passes: 1\n  train_limit: 2\n  "
        "test_limit: 2\n  eval_every: 0\n  checkpoint_every: 0\n  image_every: 0\n  progress: "
        "false\n"
    )
    scenes = work / "my_scenes"
    scenes.mkdir()
    shipped = Path(
        _run(
            [python, "-c", "from coactive_torch.world.paths import SCENES_DIR; print(SCENES_DIR)"],
            cwd=work,
            env=env,
        ).stdout.strip()
    )
    # The user's folder holds only some scenes: instructions naming the others must be refused by
    # name.
    for name in ("categories.yaml", "kitchen_01.yaml"):
        (scenes / name).write_bytes((shipped / name).read_bytes())
    out = subprocess.run(
        [
            python,
            "-m",
            "coactive_torch.train",
            "--config-dir",
            str(work / "conf"),
            "+exp=tiny_mine",
            f"data.scenes_dir={scenes}",
        ],
        cwd=work,
        env=env,
        capture_output=True,
        text=True,
        timeout=600,
    )
    assert out.returncode == 2, out.stderr[-2000:]
    assert "unknown scene" in out.stderr and "(known: kitchen_01)" in out.stderr, out.stderr[-2000:]
    ok = _run(
        [
            python,
            "-m",
            "coactive_torch.train",
            "--config-dir",
            str(work / "conf"),
            "+exp=tiny_mine",
        ],
        cwd=work,
        env=env,
    )
    result = json.loads(ok.stdout.strip().splitlines()[-1])
    assert result["name"] == "tiny_mine" and result["steps"] == 2
