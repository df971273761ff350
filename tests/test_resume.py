"""Resuming from any checkpoint ends exactly where the uninterrupted run ends.

One run saves a checkpoint after every interaction; runs resumed from several of them (before,
at and after the boundary between the two passes over the training instructions, and later in
the second pass) must write the same checkpoint bytes at every later step and end with the same
parameters, regret, corrections and evaluation history. The second pass matters: it is where a
run reads what the first pass left in memory (the hidden utilities' and the learner's memos,
remembered answers, candidate pools), which a resumed run has to rebuild.
"""

from __future__ import annotations

import json
from pathlib import Path

import pytest
import torch
from hydra import compose, initialize_config_dir

from coactive_torch.learning.checkpoint import load_checkpoint, save_checkpoint
from coactive_torch.learning.evaluate import METRIC_KEYS
from coactive_torch.train import run_training
from coactive_torch.world.paths import CONF_DIR


def two_passes(instructions: int, *overrides: str) -> list[str]:
    """A smoke run over ``instructions`` training instructions twice, checkpointed every step."""
    return [
        "+exp=smoke",
        *overrides,
        "train.passes=2",
        f"train.train_limit={instructions}",
        "train.test_limit=1",
        "train.eval_every=3",
        "train.checkpoint_every=1",
        "train.image_every=0",
    ]


def make_cfg(ckpt_dir: Path, overrides: list[str]):
    with initialize_config_dir(config_dir=str(CONF_DIR), version_base="1.3"):
        return compose(config_name="config", overrides=[*overrides, f"checkpoint_dir={ckpt_dir}"])


def checkpoints_by_step(directory: Path) -> dict[int, Path]:
    """Every checkpoint ``.pt`` in ``directory`` by the step its metadata names."""
    return {int(load_checkpoint(pt).meta["step"]): pt for pt in sorted(directory.glob("*.pt"))}


def tensors(obj, prefix: str = "") -> dict[str, torch.Tensor]:
    """Every tensor in a nested state dict, by its dotted path."""
    if isinstance(obj, torch.Tensor):
        return {prefix: obj}
    out: dict[str, torch.Tensor] = {}
    if isinstance(obj, dict):
        for k, v in obj.items():
            out.update(tensors(v, f"{prefix}.{k}" if prefix else str(k)))
    elif isinstance(obj, list | tuple):
        for i, v in enumerate(obj):
            out.update(tensors(v, f"{prefix}[{i}]"))
    return out


def learner_state(ckpt: Path) -> dict:
    return load_checkpoint(ckpt).state["learner"]


def resume_everywhere(
    tmp_path: Path, overrides: list[str], steps: tuple[int, ...], dataset=None
) -> None:
    """Train uninterrupted, then resume from each of ``steps``; every result must be identical.

    ``dataset``: shared by every run (warm planning caches, fast); ``None``: each run loads its
    own, as a new process would.
    """
    full_dir = tmp_path / "full"
    full = run_training(make_cfg(full_dir, overrides), tmp_path / "full_run", dataset=dataset)
    ours = checkpoints_by_step(full_dir)
    half = full["steps"] // 2
    assert set(steps) < set(ours) and min(steps) < half < max(steps)
    # Resuming inside the second pass tests something only if the second pass learns.
    assert not all(
        torch.equal(a, b)
        for a, b in zip(
            tensors(learner_state(ours[half])).values(),
            tensors(learner_state(ours[full["steps"]])).values(),
            strict=True,
        )
    )
    for step in steps:
        resumed_dir = tmp_path / f"from_{step}"
        ck = load_checkpoint(ours[step])
        save_checkpoint(resumed_dir, step, ck.state, ck.meta)  # its latest checkpoint
        resumed = run_training(
            make_cfg(resumed_dir, [*overrides, "resume=true"]),
            tmp_path / f"run_{step}",
            dataset=dataset,
        )
        assert resumed["steps"] == full["steps"], step
        assert resumed["corrections"] == full["corrections"], step
        assert resumed["regret"] == full["regret"], step
        # As JSON text: exact float reprs, and a NaN metric equals itself.
        assert json.dumps(resumed["history"]) == json.dumps(full["history"]), step
        assert {k: resumed[k] for k in METRIC_KEYS} == {k: full[k] for k in METRIC_KEYS}, step
        a, b = (
            tensors(learner_state(full["checkpoint"])),
            tensors(learner_state(resumed["checkpoint"])),
        )
        assert a.keys() == b.keys(), step
        for name in a:
            assert a[name].dtype == b[name].dtype and torch.equal(a[name], b[name]), (step, name)
        theirs = checkpoints_by_step(resumed_dir)
        assert sorted(s for s in theirs if s > step) == sorted(s for s in ours if s > step)
        for s in (s for s in theirs if s > step):
            assert theirs[s].read_bytes() == ours[s].read_bytes(), (step, s)


def test_resuming_in_either_pass_ends_where_the_uninterrupted_run_ends(tmp_path, dataset):
    # Expert demonstrations update θ_lang and θ_plan in both passes, and the learner scores
    # y* and its own plans through a memo that spans the passes. 3 instructions: steps 1-3, 4-6.
    resume_everywhere(tmp_path, two_passes(3, "feedback=expert"), (2, 3, 4, 5), dataset)


# Slow (≈ 2-4 min): every run loads its own dataset, so a resumed run starts with cold caches as
# a new process does; the test above covers the same steps with warm planning caches.
@pytest.mark.slow
@pytest.mark.parametrize(
    "feedback",
    [
        # Co-active corrections: the attribution network (Adam state) and θ_plan learn in pass 2
        # (step 9), the hidden utilities' memos and the user's remembered answers span passes.
        [],
        # Batch updates of 3: a resume inside a batch carries the pending sums.
        ["learning=batch", "learning.batch_size=3"],
    ],
    ids=["coactive", "batch"],
)
def test_a_resumed_process_ends_where_the_uninterrupted_run_ends(tmp_path, feedback):
    # 6 instructions: pass 1 is steps 1-6, pass 2 steps 7-12.
    resume_everywhere(tmp_path, two_passes(6, *feedback), (3, 5, 6, 7, 8, 10))
