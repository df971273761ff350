"""Gold labels never reach the learner on the co-active path.

Two guarantees: the types (a co-active user can only hand back a trajectory; the learner
is only ever given a Task), and behaviour (a tripwire on every gold field, on the
instruction tags (which say which items are ambiguous), on the harness's fault labels and on
the attribution tallies records which code reads them during a co-active training run;
nothing in the learner's modules may).
"""

from __future__ import annotations

import dataclasses
import inspect
import sys
import typing

import pytest
import torch
from hydra import compose, initialize_config_dir

from coactive_torch.data.instructions import LabeledInstruction, Task
from coactive_torch.feedback.types import Correction
from coactive_torch.learning.fault import Fault
from coactive_torch.learning.learner import CoactiveLearner
from coactive_torch.memo import caching
from coactive_torch.metrics.attribution import AttributionTally
from coactive_torch.train import run_training
from coactive_torch.world.paths import CONF_DIR
from coactive_torch.world.trajectory import Trajectory

LEARNER_MODULES = (
    "coactive_torch.language",
    "coactive_torch.planning",
    "coactive_torch.attribution",
    "coactive_torch.learning.learner",
    "coactive_torch.learning.update",
)
GOLD_FIELDS = {"gold", "gold_sequence", "final_goal"}
LABEL_FIELDS = {"tags"}
"""What an instruction is an example of (``ambiguous`` among them): the harness's, like gold."""


def test_a_correction_is_a_trajectory_and_nothing_else():
    assert [f.name for f in dataclasses.fields(Correction)] == ["trajectory"]
    hints = typing.get_type_hints(Correction)
    assert hints["trajectory"] is Trajectory
    traj_fields = {
        f.name: typing.get_type_hints(Trajectory)[f.name] for f in dataclasses.fields(Trajectory)
    }
    assert traj_fields == {"q": torch.Tensor, "keyframes": tuple[int, ...]}
    # Task, the learner's only view of an instruction, has no gold.
    assert [f.name for f in dataclasses.fields(Task)] == ["id", "scene_id", "text"]


def test_learner_api_takes_tasks_not_labelled_instructions():
    act = inspect.signature(CoactiveLearner.act)
    assert typing.get_type_hints(CoactiveLearner.act)["task"] is Task
    assert "instruction" not in act.parameters


# The panel's users answer with their own utilities and hands: still nothing but a trajectory.
@pytest.mark.parametrize("persona", ["ideal", "panel"])
def test_coactive_training_never_reads_gold_from_learner_code(
    tmp_path, monkeypatch, dataset, persona
):
    readers: set[str] = set()
    tag_readers: set[str] = set()
    original = LabeledInstruction.__getattribute__

    def callers(into: set[str]) -> None:
        # A bare frame walk: inspect.stack() reads source files for every frame.
        frame = sys._getframe(2)
        while frame is not None:
            mod = frame.f_globals.get("__name__", "")
            if mod.startswith("coactive_torch"):
                into.add(mod)
            frame = frame.f_back

    def tripwire(self, name):
        if name in GOLD_FIELDS:
            callers(readers)
        if name in LABEL_FIELDS:
            callers(tag_readers)
        return original(self, name)

    def any_read(cls) -> tuple[set[str], object]:
        # A tripwire on every attribute of ``cls`` and the modules it caught reading one.
        readers: set[str] = set()
        read = cls.__getattribute__

        def tripwire(self, name):
            if not name.startswith("__"):
                callers(readers)
            return read(self, name)

        return readers, tripwire

    fault_readers, fault_tripwire = any_read(Fault)
    tally_readers, tally_tripwire = any_read(AttributionTally)

    seen_tasks: list[object] = []
    act = CoactiveLearner.act
    fed: list[object] = []
    learn = CoactiveLearner.learn

    def spy(self, task, ctx):
        seen_tasks.append(task)
        return act(self, task, ctx)

    def spy_learn(self, interaction, feedback):
        fed.append(feedback)
        return learn(self, interaction, feedback)

    # Ambiguous items first, so that the two interactions are on them and their tag matters.
    train = sorted(dataset.train, key=lambda i: "ambiguous" not in i.tags)
    assert "ambiguous" in train[0].tags and "ambiguous" in train[1].tags
    monkeypatch.setattr(LabeledInstruction, "__getattribute__", tripwire)
    monkeypatch.setattr(Fault, "__getattribute__", fault_tripwire)
    monkeypatch.setattr(AttributionTally, "__getattribute__", tally_tripwire)
    monkeypatch.setattr(CoactiveLearner, "act", spy)
    monkeypatch.setattr(CoactiveLearner, "learn", spy_learn)
    with initialize_config_dir(config_dir=str(CONF_DIR), version_base="1.3"):
        cfg = compose(
            config_name="config",
            overrides=[
                "+exp=smoke",
                f"persona={persona}",
                "train.train_limit=2",
                "train.test_limit=2",
                "train.image_every=0",
                f"checkpoint_dir={tmp_path / 'ckpt'}",
            ],
        )
    # Caches off: an evaluation another test of this process remembered would not read gold,
    # and the tripwire below must see the harness read it.
    with caching(False):
        result = run_training(
            cfg, tmp_path / "run", dataset=dataclasses.replace(dataset, train=train)
        )
    assert result["corrections"] >= 1
    seen_feedback = {type(f) for f in fed}
    assert seen_feedback <= {Correction}, seen_feedback
    assert seen_tasks and all(type(t) is Task for t in seen_tasks)
    leaked = sorted(m for m in readers if m.startswith(LEARNER_MODULES))
    assert not leaked, f"gold labels read by learner code: {leaked}"
    # The harness does read gold (users, oracle, metrics) - the tripwire works.
    assert any(m.startswith("coactive_torch.feedback") for m in readers)
    assert "coactive_torch.learning.evaluate" in readers
    # Which module was at fault is the harness's too: the loop tallies it, no learner code sees it.
    assert "coactive_torch.learning.loop" in fault_readers
    leaked = sorted(m for m in fault_readers if m.startswith(LEARNER_MODULES))
    assert not leaked, f"fault labels read by learner code: {leaked}"
    # So are the tags (the loop reads "ambiguous" to tally) and the tallies themselves.
    assert "coactive_torch.learning.loop" in tag_readers
    leaked = sorted(m for m in tag_readers if m.startswith(LEARNER_MODULES))
    assert not leaked, f"instruction tags read by learner code: {leaked}"
    assert "coactive_torch.learning.loop" in tally_readers
    leaked = sorted(m for m in tally_readers if m.startswith(LEARNER_MODULES))
    assert not leaked, f"attribution tallies read by learner code: {leaked}"
