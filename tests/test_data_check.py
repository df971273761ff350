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

from coactive_torch import yaml_io
from coactive_torch.data.__main__ import main as data_main
from coactive_torch.data.dataset import check_dataset
from coactive_torch.data.instructions import load_instruction_file
from coactive_torch.errors import DataError
from coactive_torch.world.categories import load_vocabulary
from coactive_torch.world.paths import INSTRUCTIONS_DIR, SCENES_DIR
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


EMPTY_GOLD = """\
  - id: t2
    scene: living_room_01
    text: "feed the cat"
    note: "no cat here"
    gold: []
"""


def test_an_empty_gold_means_nothing_should_be_done(data_dir):
    f = data_dir / "instructions" / "train.yaml"
    f.write_text(GOOD_INSTRUCTIONS + EMPTY_GOLD)
    report = check_dataset(data_dir, [f])
    assert report.errors == []
    assert [len(i.gold) for i in report.dataset.train] == [2, 0]
    report.dataset.close()
    # Not a missing gold, nor one of another type: those stay errors.
    for gold, problem in (("gold:", "missing required field"), ("gold: {}", "expected a list")):
        f.write_text(GOOD_INSTRUCTIONS + EMPTY_GOLD.replace("gold: []", gold))
        (err,) = errors_of(data_dir)
        assert err.startswith(f"{f}: instructions[1].gold: ") and problem in err, err


def test_annotate_goals_passes_an_empty_gold_through(data_dir, tmp_path):
    import importlib.util

    spec = importlib.util.spec_from_file_location(
        "annotate_goals", Path(__file__).parents[1] / "tools" / "annotate_goals.py"
    )
    tool = importlib.util.module_from_spec(spec)
    spec.loader.exec_module(tool)
    draft = tmp_path / "draft.yaml"
    draft.write_text(
        "# what the set is for\nsplit: test\ninstructions:\n"
        '  - {id: t1, scene: living_room_01, text: "grab the blue mug", gold: ["PICK(mug_1)"]}\n'
        + EMPTY_GOLD
    )
    out = tmp_path / "out.yaml"
    with contextlib.redirect_stdout(io.StringIO()):
        assert tool.main([str(draft), "--out", str(out), "--scenes", str(data_dir)]) == 0
    text = out.read_text()
    assert "# what the set is for\n" in text and "    gold: []\n" in text
    # NAVIGATE inserted before PICK; the empty gold stays empty; the file checks clean.
    assert "NAVIGATE(mug_1)" in text
    report = check_dataset(data_dir, [out])
    assert report.errors == [] and [len(i.gold) for i in report.dataset.test] == [2, 0]
    report.dataset.close()


def test_annotate_goals_reads_the_scenes_folders_own_categories(data_dir, tmp_path):
    import importlib.util

    spec = importlib.util.spec_from_file_location(
        "annotate_goals", Path(__file__).parents[1] / "tools" / "annotate_goals.py"
    )
    tool = importlib.util.module_from_spec(spec)
    spec.loader.exec_module(tool)
    # A category only this folder knows: the shipped vocabulary would refuse the scene.
    cats = data_dir / "categories.yaml"
    mug = next(line for line in cats.read_text().splitlines() if line.startswith("  mug:"))
    cats.write_text(cats.read_text().replace(mug, mug + "\n" + mug.replace("mug:", "teacup:")))
    scene = data_dir / "living_room_01.yaml"
    scene.write_text(
        scene.read_text().replace("{id: mug_1, category: mug,", "{id: mug_1, category: teacup,")
    )
    draft = tmp_path / "draft.yaml"
    draft.write_text(
        "split: test\ninstructions:\n"
        '  - {id: t1, scene: living_room_01, text: "grab the cup", gold: ["PICK(mug_1)"]}\n'
    )
    out = tmp_path / "out.yaml"
    with contextlib.redirect_stdout(io.StringIO()):
        assert tool.main([str(draft), "--out", str(out), "--scenes", str(data_dir)]) == 0
    assert "PICK(mug_1)" in out.read_text()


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


@pytest.mark.slow  # every shipped scene (~15 s); the fixtures here test the checker itself
def test_repository_dataset_checks_clean():
    # The default files and the held-out wild set, which the default leaves out.
    files = [str(INSTRUCTIONS_DIR / f) for f in ("train.yaml", "test.yaml", "wild.yaml")]
    res = subprocess.run(
        [sys.executable, "-m", "coactive_torch.data", "check", "--instructions", *files],
        capture_output=True,
        text=True,
        timeout=300,
    )
    summary = json.loads(res.stdout.strip().splitlines()[-1])
    assert res.returncode == 0, res.stdout[-2000:]
    assert summary["errors"] == 0
    assert summary["scenes"] >= 16
    assert all(summary["room_types"].get(r, 0) >= 5 for r in ("kitchen", "bedroom", "living_room"))
    n_wild = len(load_instruction_file(files[2]))
    assert summary["instructions"] == {"train": 78, "test": 30 + n_wild}
    assert len(summary["test_only_scenes"]) >= 3


# ---------------------------------------------------------------- hostile and careless files


def billion_laughs(levels: int = 9) -> str:
    """``levels`` of aliases, each ten of the one before: 10**levels strings expanded."""
    lines = ["    l0: &l0 [lol, lol, lol, lol, lol, lol, lol, lol, lol, lol]"]
    for k in range(1, levels):
        lines.append(f"    l{k}: &l{k} [" + ", ".join([f"*l{k - 1}"] * 10) + "]")
    return "description:\n" + "\n".join(lines) + "\n"


def test_an_alias_bomb_is_refused_not_expanded(data_dir):
    p = edit_scene(data_dir, "description:", billion_laughs() + "note:")
    line = p.read_text().split("*l0")[0].count("\n") + 1
    res = run_check(data_dir)
    assert res.returncode == 1
    assert f"error: {p}: line {line}: YAML aliases (*name) are not allowed in data" in res.stdout
    assert "Traceback" not in res.stdout


@pytest.mark.parametrize("loader", yaml_io._LOADERS, ids=lambda c: c.__name__)
@pytest.mark.parametrize(
    ("text", "field", "problem"),
    [
        ("a: &x [1]\nb: *x\n", "line 2", "YAML aliases (*name) are not allowed"),
        ("a: " + "[" * 60 + "]" * 60 + "\n", "line 1", "nest deeper than 50 levels"),
        ("a: 1\nb: 2\na: 3\n", "line 3", "key 'a' appears twice in one mapping"),
        ("a: !!binary AAAA\n", "line 1", "YAML tag !!binary is not allowed"),
        ("a: !!set {x}\n", "line 1", "YAML tag !!set is not allowed"),
        ("a: " + "7" * 5000 + "\n", "<file>", "not valid YAML: Exceeds the limit (4300 digits)"),
        ("a: !!float lots\n", "<file>", "not valid YAML: could not convert string to float"),
        ("a: [1, 2\n", "line 2", "not valid YAML"),
    ],
)
def test_refused_yaml(monkeypatch, loader, text, field, problem):
    monkeypatch.setattr(yaml_io, "DataLoader", loader)
    with pytest.raises(DataError) as err:
        yaml_io.parse_yaml(text, "f.yaml")
    assert (err.value.file, err.value.field) == ("f.yaml", field), str(err.value)
    assert problem in err.value.problem, str(err.value)


@pytest.mark.parametrize("loader", yaml_io._LOADERS, ids=lambda c: c.__name__)
def test_both_parsers_read_the_shipped_files_alike(monkeypatch, loader):
    # The loader reads libyaml's events when PyYAML has it; the values must not depend on it.
    text = (SCENES_DIR / "kitchen_01.yaml").read_text()
    expected = yaml_io.parse_yaml(text)
    monkeypatch.setattr(yaml_io, "DataLoader", loader)
    assert yaml_io.parse_yaml(text) == expected
    # YAML 1.2 booleans; a date stays text.
    assert yaml_io.parse_yaml("[on, no, true, False, 2001-12-14, 0x10]") == [
        "on",
        "no",
        True,
        False,
        "2001-12-14",
        16,
    ]


def test_a_file_over_the_size_limit_is_refused(data_dir):
    p = data_dir / "living_room_01.yaml"
    size = p.stat().st_size
    with pytest.raises(DataError, match=f"file is {size} bytes, more than the 100 allowed"):
        yaml_io.read_yaml(p, max_bytes=100)
    assert yaml_io.read_yaml(p, max_bytes=size)["id"] == "living_room_01"
    # A comment is the cheapest valid YAML to pad a file with: refused unread.
    big = data_dir / "instructions" / "big.yaml"
    big.write_text("split: train\n#" + " " * yaml_io.MAX_FILE_BYTES)
    res = run_check(data_dir, big)
    assert res.returncode == 1
    n = big.stat().st_size
    want = f"error: {big}: <file>: file is {n} bytes, more than the {yaml_io.MAX_FILE_BYTES}"
    assert want in res.stdout


def test_a_directory_is_not_a_data_file(data_dir):
    errs = errors_of(data_dir, [data_dir / "instructions"])
    assert errs == [f"{data_dir / 'instructions'}: <file>: not a regular file"]


def edit_vocabulary(data_dir: Path, old: str, new: str) -> Path:
    p = data_dir / "categories.yaml"
    text = p.read_text()
    assert old in text, old
    p.write_text(text.replace(old, new, 1))
    return p


@pytest.mark.parametrize(
    ("old", "new", "field", "problem"),
    [
        ("collides: false", 'collides: "no"', "categories.window.collides", "got 'no'"),
        ("disposal: true", "disposal: maybe", "categories.trash_can.disposal", "got 'maybe'"),
        ("fragile: true, name: plant", "fragile: 1, name: plant", "categories.plant.fragile", ""),
        (
            "affordances: [surface], has_front: true,  name: sofa",
            "affordances: 5, name: sofa",
            "categories.sofa.affordances",
            "expected a list, got int",
        ),
        (
            "affordances: [surface], has_front: true,  name: sofa",
            "affordances: [[surface]]",
            "categories.sofa.affordances[0]",
            "expected text, got ['surface']",
        ),
        ("name: sofa}", "name: [sofa]}", "categories.sofa.name", "expected text"),
        (
            "postures: [standing, sitting, lying]",
            "postures: standing",
            "postures",
            "expected a list, got str",
        ),
        ("size: [small, medium, large]", "size: small", "attributes.size", "expected a list"),
    ],
)
def test_wrongly_typed_category_fields(data_dir, old, new, field, problem):
    edit_vocabulary(data_dir, old, new)
    errs = errors_of(data_dir)
    assert len(errs) == 1, errs
    assert f": {field}: " in errs[0] and problem in errs[0], errs[0]


def test_a_posture_without_a_body_shape(data_dir):
    # People are cylinders of a posture's size; a posture the vocabulary adds has none.
    vocab = edit_vocabulary(
        data_dir, "postures: [standing, sitting, lying]", "postures: [standing, kneeling]"
    )
    p = edit_scene(data_dir, "posture: sitting", "posture: kneeling")
    with pytest.raises(DataError, match=r"people\[0\]\.posture: posture 'kneeling' has no body"):
        load_scene(p, load_vocabulary(vocab))


@pytest.mark.parametrize(
    ("old", "new", "field", "problem"),
    [
        (
            "scene: living_room_01",
            "scene: living_room_01\n    tags: [[chatty]]",
            "instructions[0].tags",
            "expected a list of tags",
        ),
        (
            "scene: living_room_01",
            "scene: living_room_01\n    tags: chatty",
            "instructions[0].tags",
            "expected a list of tags",
        ),
        (
            "goal: [2.9, 1.48]",
            "goal: [2.9, " + "9" * 400 + "]",
            "instructions[0].gold[0].goal",
            "NAVIGATE needs a (x, y) base goal of 2 finite numbers",
        ),
        (
            "goal: [2.9, 1.48]",
            "goal: [2.9, .nan]",
            "instructions[0].gold[0].goal",
            "2 finite numbers, got [2.9, nan]",
        ),
        (
            'action: "PICK(mug_1)"',
            "action: [PICK, mug_1]",
            "instructions[0].gold[1].action",
            "expected an action such as NAVIGATE(mug_1), got ['PICK', 'mug_1']",
        ),
        (
            'action: "PICK(mug_1)"',
            'action: "PICK(' + " " * 300 + 'mug_1)"',
            "instructions[0].gold[1].action",
            "more than the 200 allowed",
        ),
        (
            "goal: [2.9, 1.48]}",
            "goal: [2.9, 1.48], goals: [1, 1]}",
            "instructions[0].gold[0].goals",
            "unknown field",
        ),
        ("split: train", "split: [train]", "split", "expected 'train' or 'test', got ['train']"),
        ("split: train", "split: train\n7: x", "7", "unknown field"),
        ('text: "grab the blue mug"', "text: [grab]", "instructions[0].text", "non-empty text"),
        ("instructions:\n", "instructions: 3\nnote:\n", "instructions", "expected a list"),
    ],
)
def test_wrongly_typed_instruction_fields(data_dir, old, new, field, problem):
    p = data_dir / "instructions" / "train.yaml"
    assert old in GOOD_INSTRUCTIONS, old
    text = GOOD_INSTRUCTIONS.replace(old, new, 1)
    if "note:" in new:  # drop the old list, which would follow as the top level's
        text = text.split("note:")[0]
    p.write_text(text)
    errs = errors_of(data_dir)
    assert len(errs) == 1, errs
    assert errs[0].startswith(f"{p}: {field}: ") and problem in errs[0], errs[0]
