"""The numpy seed grounder grounds as an untrained LanguageGrounder, and the shell command that
only grounds loads no torch."""

from __future__ import annotations

import json
import subprocess
import sys

import pytest

from coactive_torch.language import LanguageGrounder, SeedGrounder
from coactive_torch.language.core import GroundingCore
from coactive_torch.memo import caching


def _ranked(result) -> tuple:
    return (
        result.understood,
        result.unknown_words,
        result.reason,
        result.tokens,
        [
            (g.sequence, g.score, g.probability, g.violations, g.derivation)
            for g in result.candidates
        ],
    )


def test_the_seed_grounder_grounds_every_split_as_an_untrained_grounder(dataset):
    seed, torch_grounder = SeedGrounder(), LanguageGrounder()
    items = [*dataset.test, *dataset.train[::6]]
    assert len(items) >= 40
    with caching(False):  # each grounds afresh (the memo would hand one the other's results)
        for ins in items:
            ctx = dataset.context(ins.task.scene_id)
            a = seed.ground(ins.task, ctx, k=5)
            b = torch_grounder.ground(ins.task, ctx, k=5)
            assert _ranked(a) == _ranked(b), ins.id
    # Equal weights, equal configuration: one content, so the shared memo may serve either.
    assert seed.content_key() != b""
    assert SeedGrounder(lexical_prior=None).content_key() != seed.content_key()


def test_the_seed_grounder_explains_and_forces_without_torch_tensors(dataset):
    seed = SeedGrounder()
    ins = dataset.test[0]
    ctx = dataset.context(ins.task.scene_id)
    best = seed.ground(ins.task, ctx).best
    assert seed.derivable(ins.task, ctx, best.sequence)
    assert seed.explain(ins.task, ctx)["sequence"] == [str(a) for a in best.sequence]


def test_the_ground_command_imports_no_torch():
    code = (
        "import sys\n"
        "from coactive_torch.language.__main__ import main\n"
        "code = main(['ground', '--scene', 'kitchen_01', 'put the mug in the sink'])\n"
        "assert code == 0, code\n"
        "loaded = sorted(m for m in sys.modules if m.split('.')[0] in "
        "('torch', 'pytorch_kinematics', 'pybullet', 'ompl'))\n"
        "print(loaded)\n"
    )
    out = subprocess.run(
        [sys.executable, "-c", code], capture_output=True, text=True, check=True
    ).stdout.splitlines()
    assert out[-1] == "[]"
    answer = json.loads(out[-2])
    assert answer["understood"] and answer["candidates"][0]["sequence"][-1].startswith("PLACE(")


def test_a_grounder_without_weights_cannot_be_built():
    class NoWeights(GroundingCore):
        def content_key(self) -> bytes:
            return b""

    with pytest.raises(TypeError, match="_weights_np"):
        NoWeights()
