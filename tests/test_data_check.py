"""`python -m coactive_torch.data check` and the errors it gives on broken files."""

from __future__ import annotations

import contextlib
import io
import json
import shutil
import subprocess
import sys
from dataclasses import dataclass
from pathlib import Path

import pytest

from coactive_torch.data.__main__ import main as data_main
from coactive_torch.data.dataset import check_dataset
from coactive_torch.errors import DataError
from coactive_torch.world.paths import SCENES_DIR
from coactive_torch.world.scene_io import load_scene

GOOD_INSTRUCTIONS = """\
split: train
instructions:
  - id: t1
    scene: living_room_01
    text: "grab the blue mug"
    gold:
      - {action: "NAVIGATE(mug_1)", goal: [2.9, 1.48]}
      - {action: "PICK(mug_1)", goal: [3.0, 2.2, 0.505]}
"""


@pytest.fixture()
def data_dir(tmp_path: Path) -> Path:
    d = tmp_path / "scenes"
    d.mkdir()
    shutil.copy(SCENES_DIR / "categories.yaml", d / "categories.yaml")
    shutil.copy(SCENES_DIR / "living_room_01.yaml", d / "living_room_01.yaml")
    (d / "instructions").mkdir()
    (d / "instructions" / "train.yaml").write_text(GOOD_INSTRUCTIONS)
    return d


@dataclass
class CheckResult:
    returncode: int
    stdout: str


def run_check(data_dir: Path, *instruction_files: Path) -> CheckResult:
    """``python -m coactive_torch.data check`` in this process (the packaging test runs it as a
    command)."""
    files = [str(f) for f in instruction_files] or [str(data_dir / "instructions" / "train.yaml")]
    out = io.StringIO()
    with contextlib.redirect_stdout(out):
        code = data_main(["check", "--scenes", str(data_dir), "--instructions", *files])
    return CheckResult(code, out.getvalue())


def edit_scene(data_dir: Path, old: str, new: str) -> Path:
    p = data_dir / "living_room_01.yaml"
    text = p.read_text()
    assert old in text, old
    p.write_text(text.replace(old, new, 1))
    return p


def errors_of(data_dir: Path, files=None) -> list[str]:
    return check_dataset(data_dir, files or [data_dir / "instructions" / "train.yaml"]).errors


def test_good_fixture_passes(data_dir):
    res = run_check(data_dir)
    assert res.returncode == 0, res.stdout
    summary = json.loads(res.stdout.strip().splitlines()[-1])
    assert summary["scenes"] == 1 and summary["errors"] == 0
    assert summary["instructions"] == {"train": 1, "test": 0}
    assert summary["room_types"] == {"living_room": 1}


def test_missing_field(data_dir):
    edit_scene(data_dir, "pose: [3.0, 2.5, 0], extents: [0.6, 1.2, 0.45]}", "pose: [3.0, 2.5, 0]}")
    res = run_check(data_dir)
    assert res.returncode != 0
    assert "living_room_01.yaml: objects[1].extents: missing required field" in res.stdout
    assert "Traceback" not in res.stdout


def test_unknown_category(data_dir):
    edit_scene(data_dir, "category: plant", "category: piano")
    err = errors_of(data_dir)[0]
    assert "objects[13].category: unknown category 'piano'" in err and "living_room_01.yaml" in err


def test_object_outside_room(data_dir):
    edit_scene(
        data_dir,
        "pose: [5.6, 4.6, 0], extents: [0.4, 0.4, 0.9]",
        "pose: [6.5, 4.6, 0], extents: [0.4, 0.4, 0.9]",
    )
    err = errors_of(data_dir)[0]
    assert "objects[13].pose" in err and "outside the room bounds" in err


def test_unparsable_file(data_dir):
    (data_dir / "living_room_01.yaml").write_text("id: living_room_01\nobjects: [ {id: a, \n")
    err = errors_of(data_dir)[0]
    assert "living_room_01.yaml" in err and "not valid YAML" in err


def test_instruction_naming_an_absent_object(data_dir):
    (data_dir / "instructions" / "train.yaml").write_text(
        GOOD_INSTRUCTIONS.replace("PICK(mug_1)", "PICK(piano_1)")
    )
    res = run_check(data_dir)
    assert res.returncode != 0
    assert (
        "instructions/train.yaml: instructions[0].gold[1].action: scene 'living_room_01' has no "
        "object 'piano_1'" in res.stdout
    )


def test_gold_sequence_violating_a_precondition(data_dir):
    bad = GOOD_INSTRUCTIONS.replace('      - {action: "NAVIGATE(mug_1)", goal: [2.9, 1.48]}\n', "")
    (data_dir / "instructions" / "train.yaml").write_text(bad)
    err = errors_of(data_dir)[0]
    assert (
        "instructions[0].gold[0].action: PICK(mug_1) violates a precondition: robot is not next to "
        "mug_1" in err
    )
    assert "insert NAVIGATE(mug_1)" in err


def test_unknown_scene_and_bad_goal(data_dir):
    (data_dir / "instructions" / "train.yaml").write_text(
        GOOD_INSTRUCTIONS.replace("scene: living_room_01", "scene: attic_9")
    )
    err = errors_of(data_dir)[0]
    assert "instructions[0].scene: unknown scene 'attic_9'" in err
    (data_dir / "instructions" / "train.yaml").write_text(
        GOOD_INSTRUCTIONS.replace("goal: [3.0, 2.2, 0.505]", "goal: [3.0, 2.2]")
    )
    err = errors_of(data_dir)[0]
    assert "gold[1].goal: PICK needs a (x, y, z) gripper goal" in err
    (data_dir / "instructions" / "train.yaml").write_text(
        GOOD_INSTRUCTIONS.replace("goal: [3.0, 2.2, 0.505]", "goal: [5.0, 0.5, 0.5]")
    )
    err = errors_of(data_dir)[0]
    assert "gripper goal is" in err and "from mug_1" in err


def test_state_and_support_errors(data_dir, vocab):
    p = edit_scene(data_dir, "state: {on: false}}", "state: {open: false}}")
    with pytest.raises(DataError, match=r"objects\[5\]\.state\.open: lamp has no state 'open'"):
        load_scene(p, vocab)
    shutil.copy(SCENES_DIR / "living_room_01.yaml", p)
    edit_scene(data_dir, "on: coffee_table_1, pose: [3.0, 2.2]", "on: plant_1, pose: [3.0, 2.2]")
    with pytest.raises(DataError, match=r"objects\[9\]\.on: 'plant_1' \(plant\) is not a surface"):
        load_scene(p, vocab)
    shutil.copy(SCENES_DIR / "living_room_01.yaml", p)
    edit_scene(data_dir, "room_type: living_room", "room_type: garage")
    with pytest.raises(DataError, match="room_type: unknown room type 'garage'"):
        load_scene(p, vocab)
    shutil.copy(SCENES_DIR / "living_room_01.yaml", p)
    edit_scene(
        data_dir, "{id: plant_1, category: plant,", "{id: plant_1, category: plant, colour: green,"
    )
    with pytest.raises(DataError, match=r"objects\[13\]\.colour: unknown field"):
        load_scene(p, vocab)


@pytest.mark.slow  # every shipped scene (~10 s); the fixtures here test the checker itself
def test_repository_dataset_checks_clean():
    res = subprocess.run(
        [sys.executable, "-m", "coactive_torch.data", "check"],
        capture_output=True,
        text=True,
        timeout=300,
    )
    summary = json.loads(res.stdout.strip().splitlines()[-1])
    assert res.returncode == 0, res.stdout[-2000:]
    assert summary["errors"] == 0
    assert summary["scenes"] >= 16
    assert all(summary["room_types"].get(r, 0) >= 5 for r in ("kitchen", "bedroom", "living_room"))
    assert summary["instructions"] == {"train": 60, "test": 30}
    assert len(summary["test_only_scenes"]) >= 3
