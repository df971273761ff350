"""evaluate(): an evaluation of unchanged modules is computed once and equals a fresh one."""

from __future__ import annotations

import copy

import pytest
import torch
from hydra import compose, initialize_config_dir
from omegaconf import OmegaConf

import coactive_torch.learning.evaluate as evaluation
from coactive_torch.learning.factory import build
from coactive_torch.world.paths import CONF_DIR


@pytest.fixture()
def make_run(dataset):
    with initialize_config_dir(config_dir=str(CONF_DIR), version_base="1.3"):
        cfg = OmegaConf.to_container(
            compose(config_name="config", overrides=["+exp=smoke"]), resolve=True
        )

    def make():
        run = build(cfg, dataset)
        calls: list[int] = []
        act = run.learner.act
        run.learner.act = lambda *a, **k: calls.append(1) or act(*a, **k)
        return run, calls

    evaluation.clear_memo()
    yield make
    evaluation.clear_memo()


def test_unchanged_modules_are_evaluated_once_per_process(make_run, dataset):
    test = dataset.test[:2]
    run, calls = make_run()
    first = evaluation.evaluate(run.learner, dataset, test, run.oracle)
    assert len(calls) == len(test)
    assert evaluation.evaluate(run.learner, dataset, test, run.oracle) == first and len(
        calls
    ) == len(test)
    # The next run of a sweep worker, built from the same config, starts from the same modules.
    other, other_calls = make_run()
    assert (
        evaluation.evaluate(other.learner, dataset, test, other.oracle) == first and not other_calls
    )
    # Other instructions are another evaluation.
    evaluation.evaluate(run.learner, dataset, test[:1], run.oracle)
    assert len(calls) == len(test) + 1


@pytest.mark.parametrize("module", ["plan", "lang"])
def test_a_changed_module_is_evaluated_again_and_equals_a_fresh_evaluation(
    make_run, dataset, module
):
    test = dataset.test[:2]
    run, calls = make_run()
    before = evaluation.evaluate(run.learner, dataset, test, run.oracle)
    theta = run.learner.planner.cost.theta if module == "plan" else run.learner.grounder.theta
    with torch.no_grad():
        theta.add_(torch.linspace(-0.3, 0.3, theta.numel(), dtype=theta.dtype).reshape(theta.shape))
    after = evaluation.evaluate(run.learner, dataset, test, run.oracle)
    assert len(calls) == 2 * len(test)
    evaluation.clear_memo()
    assert evaluation.evaluate(run.learner, dataset, test, run.oracle) == after
    assert len(calls) == 3 * len(test)
    assert set(after) == set(before)


def test_instructions_that_the_dataset_does_not_hold_are_never_confused(make_run, dataset):
    run, calls = make_run()
    for i in range(6):
        copies = [copy.copy(ins) for ins in dataset.test[:1]]  # new objects each time, freed after
        evaluation.evaluate(run.learner, dataset, copies, run.oracle)
        assert len(calls) == i + 1
        del copies
