"""Reliability fuzzing of the data loaders: a mutated data file loads, or is a DataError.

Shipped scene, category and instruction files are mutated (values replaced by random
YAML values of any type, fields deleted, unknown fields added, list items duplicated,
numbers made huge, negative or not finite, text edited character by character) and
loaded in-process. Whatever the file holds, the loader either returns or raises
:class:`DataError` naming the file; any other exception, or a call that does not return
within seconds, fails the test.
"""

from __future__ import annotations

import contextlib
import copy
import math
import signal
from collections.abc import Iterator
from pathlib import Path
from typing import Any

import pytest
import yaml
from hypothesis import HealthCheck, given, settings
from hypothesis import strategies as st

from coactive_torch.data.dataset import check_dataset, validate_instruction
from coactive_torch.data.instructions import load_instruction_file
from coactive_torch.errors import DataError
from coactive_torch.world.categories import load_vocabulary
from coactive_torch.world.paths import INSTRUCTIONS_DIR, SCENES_DIR
from coactive_torch.world.scene_io import load_scene
from coactive_torch.yaml_io import read_yaml

CALL_SECONDS = 20
"""A loader call taking longer than this is a hang (a normal one takes well under 1 s)."""
SCENE = "living_room_01"
QUICK = settings(
    max_examples=30,
    deadline=None,  # the hang guard below bounds each call; timing varies on shared CI
    derandomize=True,  # the default suite runs the same examples every time
    database=None,
    suppress_health_check=[HealthCheck.too_slow, HealthCheck.data_too_large],
)
# A longer, randomised search: run with `-m slow` (minutes; new examples every run).
THOROUGH = settings(QUICK, max_examples=1000, derandomize=False)

KNOWN_WORDS = [
    "kitchen_island_1",
    "coffee_table_1",
    "mug_1",
    "fridge",
    "sofa",
    "standing",
    "lying",
    "surface",
    "on",
    "in",
    "no",
    "yes",
    "true",
    "~",
    "2001-12-14",
    "0x1F",
    "1e400",
    "-.inf",
    "trash_can_1\n",
    "NAVIGATE(mug_1)",
    "PLACE(mug_1,in,mug_1)",
    "PICK()",
    "",
    " ",
]
HOSTILE_SNIPPETS = [
    "&a ",
    "*a",
    "!!binary ",
    "!!python/object:os.system ",
    "[" * 80,
    "{",
    "? ",
    "<<: ",
    "%TAG ! tag:x:\n---\n",
    "\t",
    "\x00",
    "\ufeff",
    "\n- ",
    ": :",
    "'",
    '"\\x',
    "9" * 500,
    "1e999",
    "\n...\n",
    "\n---\n",
]

scalars = st.one_of(
    st.none(),
    st.booleans(),
    st.integers(),
    st.integers(min_value=-(10**400), max_value=10**400),
    st.floats(allow_nan=True, allow_infinity=True),
    st.sampled_from([0, -1, 1e308, -1e308, 10**400, 1e-300, 2.4, 6.0, 1000.0, -5]),
    st.text(max_size=12),
    st.sampled_from(KNOWN_WORDS),
)
values = st.recursive(
    scalars,
    lambda inner: (
        st.lists(inner, max_size=4)
        | st.dictionaries(st.text(max_size=6) | st.sampled_from(KNOWN_WORDS), inner, max_size=3)
    ),
    max_leaves=8,
)


@contextlib.contextmanager
def hang_guard(seconds: int = CALL_SECONDS) -> Iterator[None]:
    """Fail (rather than wait forever) if the block runs longer than ``seconds``."""

    def on_alarm(signum: int, frame: Any) -> None:
        raise AssertionError(f"a loader call ran for more than {seconds} s (a hang)")

    previous = signal.signal(signal.SIGALRM, on_alarm)
    signal.setitimer(signal.ITIMER_REAL, seconds)
    try:
        yield
    finally:
        signal.setitimer(signal.ITIMER_REAL, 0)
        signal.signal(signal.SIGALRM, previous)


def locations(doc: Any, prefix: tuple = ()) -> list[tuple]:
    """Paths (key or index sequences) to every value inside ``doc``."""
    out: list[tuple] = []
    items = (
        doc.items() if isinstance(doc, dict) else enumerate(doc) if isinstance(doc, list) else ()
    )
    for k, v in items:
        out.append((*prefix, k))
        out += locations(v, (*prefix, k))
    return out


def containers(doc: Any) -> list[Any]:
    """``doc`` and every mapping and list inside it."""
    out = [doc]
    for v in doc.values() if isinstance(doc, dict) else doc if isinstance(doc, list) else ():
        if isinstance(v, (dict, list)):
            out += containers(v)
    return out


def at(doc: Any, path: tuple) -> Any:
    for k in path:
        doc = doc[k]
    return doc


def is_number(v: Any) -> bool:
    return isinstance(v, (int, float)) and not isinstance(v, bool)


KINDS = ("replace", "delete", "add", "number", "copy", "duplicate", "nudge")


def mutate(data: st.DataObject, doc: Any, kinds: tuple[str, ...] = KINDS) -> Any:
    """``doc`` with one to three random mutations of the ``kinds`` given."""
    doc = copy.deepcopy(doc)
    for _ in range(data.draw(st.integers(1, 3), label="mutations")):
        paths = locations(doc)
        # Moderate numbers only (10**400 + 0.5 would overflow in this test, not the loader).
        numbers = [p for p in paths if is_number(at(doc, p)) and abs(at(doc, p)) < 1e6]
        kind = data.draw(st.sampled_from(kinds), label="kind")
        if kind == "add":
            box = data.draw(st.sampled_from(containers(doc)), label="into")
            if isinstance(box, dict):
                box[data.draw(st.text(max_size=8) | st.sampled_from(KNOWN_WORDS))] = data.draw(
                    values
                )
            else:
                box.append(data.draw(values))
            continue
        if kind == "nudge" and numbers:
            path = data.draw(st.sampled_from(numbers), label="number at")
            parent, key = at(doc, path[:-1]), path[-1]
            steps = st.sampled_from([0.0, 0.01, -0.01, 0.05, -0.05, 0.2, -0.2])
            parent[key] += data.draw(steps | st.floats(-0.4, 0.4), label="by")
            continue
        if not paths:
            return data.draw(values)
        path = data.draw(st.sampled_from(paths), label="path")
        parent, key = at(doc, path[:-1]), path[-1]
        if kind == "replace":
            parent[key] = data.draw(values, label="value")
        elif kind == "delete":
            del parent[key]
        elif kind == "number":
            old = parent[key]
            base = old if is_number(old) else 1.0
            nudged = [base + 1e-9] if isinstance(base, float) else [base + 1]
            parent[key] = data.draw(
                st.sampled_from(
                    [-base, base * 1000, *nudged, math.nan, math.inf, -math.inf, 10**400, 0]
                ),
                label="number",
            )
        elif kind == "copy":
            parent[key] = copy.deepcopy(at(doc, data.draw(st.sampled_from(paths))))
        elif isinstance(parent, list) and isinstance(parent[key], dict):
            parent.insert(key, copy.deepcopy(parent[key]))  # an object, person, step twice
    return doc


def edit_text(data: st.DataObject, text: str) -> str:
    """``text`` with one to three character-level edits."""
    for _ in range(data.draw(st.integers(1, 3), label="edits")):
        i = data.draw(st.integers(0, len(text)), label="at")
        kind = data.draw(st.sampled_from(["insert", "delete", "duplicate line"]), label="edit")
        if kind == "insert":
            text = text[:i] + data.draw(st.sampled_from(HOSTILE_SNIPPETS) | st.text()) + text[i:]
        elif kind == "delete":
            text = text[:i] + text[i + data.draw(st.integers(1, 40)) :]
        else:
            start = text.rfind("\n", 0, i) + 1
            end = text.find("\n", i) + 1 or len(text)
            text = text[:end] + text[start:end] + text[end:]
    return text


def dump(doc: Any) -> str:
    return yaml.safe_dump(doc, allow_unicode=True, sort_keys=False)


def loads_or_names_the_file(load: Any, path: Path) -> Any:
    """``load(path)``'s result, or ``None`` after a DataError naming ``path``."""
    try:
        with hang_guard():
            return load(path)
    except DataError as exc:
        assert exc.file == str(path), str(exc)
        assert str(exc).startswith(f"{path}: ") and exc.field and exc.problem, str(exc)
        return None


@pytest.fixture(scope="module")
def folder(tmp_path_factory: pytest.TempPathFactory) -> Path:
    return tmp_path_factory.mktemp("fuzz")


@pytest.fixture(scope="module")
def scene_doc() -> Any:
    return read_yaml(SCENES_DIR / f"{SCENE}.yaml")


@pytest.fixture(scope="module")
def instruction_doc() -> Any:
    """Shipped instructions in living_room_01 (the one scene context this module builds)."""
    doc = read_yaml(INSTRUCTIONS_DIR / "train.yaml")
    doc["instructions"] = [i for i in doc["instructions"] if i["scene"] == SCENE][:4]
    assert len(doc["instructions"]) >= 2
    return doc


def check_scene(vocab: Any, path: Path, text: str) -> None:
    path.write_text(text, encoding="utf-8")
    scene = loads_or_names_the_file(lambda p: load_scene(p, vocab), path)
    assert scene is None or scene.objects


@QUICK
@given(data=st.data())
def test_mutated_scenes_load_or_name_the_file(vocab, folder, scene_doc, data):
    check_scene(vocab, folder / f"{SCENE}.yaml", dump(mutate(data, scene_doc)))


@QUICK
@given(data=st.data())
def test_nudged_scenes_load_or_name_the_file(vocab, folder, scene_doc, data):
    # Numbers moved a little reach the geometric checks (overlaps, supports, walls,
    # people, bounds) that a value of the wrong type stops short of.
    doc = mutate(data, scene_doc, kinds=("nudge",))
    if data.draw(st.integers(0, 3), label="add a wall") == 0:
        doc["walls"] = [
            {
                "from": data.draw(st.lists(st.floats(0, 5), min_size=2, max_size=2)),
                "to": data.draw(st.lists(st.floats(0, 5), min_size=2, max_size=2)),
            }
        ]
    check_scene(vocab, folder / f"{SCENE}.yaml", dump(doc))


@QUICK
@given(data=st.data())
def test_edited_scene_text_loads_or_names_the_file(vocab, folder, data):
    text = (SCENES_DIR / f"{SCENE}.yaml").read_text(encoding="utf-8")
    check_scene(vocab, folder / f"{SCENE}.yaml", edit_text(data, text))


def check_instructions(ctx: Any, folder: Path, doc: Any, data: st.DataObject) -> None:
    path = folder / "train.yaml"
    # Half the examples keep the file well-formed (goals nudged, steps copied or
    # repeated) so they reach the checks against the scene.
    if data.draw(st.booleans(), label="well-formed"):
        text = dump(mutate(data, doc, kinds=("nudge", "copy", "duplicate")))
    else:
        text = dump(mutate(data, doc))
        if data.draw(st.booleans(), label="edit the text"):
            text = edit_text(data, text)
    path.write_text(text, encoding="utf-8")
    items = loads_or_names_the_file(load_instruction_file, path)
    for ins in items or []:
        if ins.task.scene_id == SCENE:  # then against the scene, as the check does
            loads_or_names_the_file(lambda p, ins=ins: validate_instruction(ins, ctx), path)


@QUICK
@given(data=st.data())
def test_mutated_instructions_load_or_name_the_file(ctx, folder, instruction_doc, data):
    check_instructions(ctx, folder, instruction_doc, data)


@QUICK
@given(data=st.data())
def test_mutated_categories_load_or_name_the_file(folder, data):
    path = folder / "categories.yaml"
    doc = mutate(data, read_yaml(SCENES_DIR / "categories.yaml"))
    path.write_text(dump(doc), encoding="utf-8")
    vocab = loads_or_names_the_file(load_vocabulary, path)
    if vocab is not None:  # a scene read with an odd vocabulary fails cleanly too
        check_scene(vocab, folder / f"{SCENE}.yaml", (SCENES_DIR / f"{SCENE}.yaml").read_text())


@settings(QUICK, max_examples=3)  # each check builds a pybullet world: about a second
@given(data=st.data())
def test_check_dataset_reports_every_problem_as_a_line(
    tmp_path_factory, scene_doc, instruction_doc, data
):
    d = tmp_path_factory.mktemp("check")
    (d / "categories.yaml").write_text((SCENES_DIR / "categories.yaml").read_text())
    (d / f"{SCENE}.yaml").write_text(dump(mutate(data, scene_doc)), encoding="utf-8")
    (d / "instructions").mkdir()
    ins = d / "instructions" / "train.yaml"
    ins.write_text(dump(mutate(data, instruction_doc)), encoding="utf-8")
    with hang_guard(120):
        report = check_dataset(d, [ins])
    try:
        for e in report.errors:
            assert e.startswith((f"{d / SCENE}.yaml: ", f"{ins}: ", f"{d}: ")), e
    finally:
        if report.dataset is not None:
            report.dataset.close()


# A longer, randomised search of the same properties (minutes; new examples every run).
@pytest.mark.slow
@THOROUGH
@given(data=st.data())
def test_mutated_scenes_thoroughly(vocab, folder, scene_doc, data):
    text = dump(mutate(data, scene_doc))
    if data.draw(st.booleans()):
        text = edit_text(data, text)
    check_scene(vocab, folder / f"{SCENE}.yaml", text)


@pytest.mark.slow  # the same longer, randomised search for instruction files
@THOROUGH
@given(data=st.data())
def test_mutated_instructions_thoroughly(ctx, folder, instruction_doc, data):
    check_instructions(ctx, folder, instruction_doc, data)
