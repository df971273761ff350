"""The co-active user's shortcuts give what the long way gives, bit for bit.

A second edit builds no edits of the part just edited; stops built at exact goals are
remembered (and shared by a panel's members); a panel member's utility shares the harness
utility's θ*-free memos. Each is compared with the computation it replaces.
"""

from __future__ import annotations

import dataclasses

import numpy as np
import pytest
import torch

from coactive_torch.feedback import coactive as coactive_module
from coactive_torch.feedback.base import Query
from coactive_torch.feedback.coactive import CoactiveUser
from coactive_torch.feedback.hidden_utility import HiddenUtility
from coactive_torch.feedback.panel import PanelUser
from coactive_torch.feedback.persona import persona_weights
from coactive_torch.feedback.pointing import Pointing
from coactive_torch.learning.factory import make_planner
from coactive_torch.memo import caching
from coactive_torch.planning.planner import (
    trajectories_features,
    trajectory_cost_gradient,
    trajectory_features,
)
from coactive_torch.world.paths import CONF_DIR
from coactive_torch.world.robot import default_robot
from coactive_torch.yaml_io import read_yaml

HAND = Pointing(
    base_sigma=0.12, gripper_sigma=0.04, undershoot=(0.0, 0.1), second_edit=1.0, wrong_part=0.3
)


def theta_of(name: str) -> torch.Tensor:
    persona = read_yaml(CONF_DIR / "persona" / f"{name}.yaml")
    return persona_weights(name=persona["name"], theta=persona["theta"])


def utility(ins, ctx, theta: torch.Tensor) -> HiddenUtility:
    return HiddenUtility(
        ins,
        ctx,
        theta,
        trajectory_features,
        default_robot(),
        gradient=trajectory_cost_gradient,
        features_many=trajectories_features,
    )


@pytest.fixture(scope="module")
def queries(dataset) -> list[Query]:
    """Shown trajectories that call for every kind of edit: a wrong object (a hand drag or a
    replaced stop), a skipped step (an added stop), an extra step (a removed one)."""
    robot = default_robot()
    planner = make_planner(seed=0)
    out = []
    for ins in dataset.train[:6]:
        ctx = dataset.context(ins.task.scene_id)
        gold = tuple(ins.gold_sequence)
        variants = [gold[:-1], gold[1:], gold + gold[-1:]]
        picked = next((a.args[0] for a in gold if a.name == "PICK"), None)
        if picked is not None:
            kind = ctx.scene.object(picked).category.key
            other = next(
                (o.id for o in ctx.scene.objects if o.category.key == kind and o.id != picked),
                None,
            )
            if other is not None:
                variants.append(tuple(a.substitute({picked: other}) for a in gold))
        for seq in variants:
            if not seq:
                continue
            try:
                shown = planner.plan(seq, ctx).trajectory
            except Exception:  # a sequence the planner cannot plan is no case
                continue
            u = utility(ins, ctx, theta_of("cautious"))
            out.append(
                Query(instruction=ins, ctx=ctx, shown=shown, utility=u, optimal=None, robot=robot)
            )
    assert len(out) >= 8
    return out


def same_edits(a, b) -> None:
    assert [e.kind for e in a] == [e.kind for e in b]
    assert [e.gain for e in a] == [e.gain for e in b]
    assert [e.intent.key for e in a] == [e.intent.key for e in b]
    for x, y in zip(a, b, strict=True):
        assert x.trajectory.content_key() == y.trajectory.content_key()


def test_ranking_without_a_part_is_the_ranking_with_it_left_out(queries):
    kinds = set()
    for q in queries:
        full = CoactiveUser().ranked_edits(q)
        kinds |= {e.intent.kind for e in full}
        for key in {e.intent.key for e in full} | {("waypoint",), ("stop", 0), ("insert", -1)}:
            fast = CoactiveUser().ranked_edits(q, skip=key)
            same_edits(fast, [e for e in full if e.intent.key != key])
    assert {"drag_stop", "insert_stop", "delete_stop", "drag_waypoint"} <= kinds


def test_remembered_stops_are_the_stops_built_again(queries):
    shared = CoactiveUser()
    for q in queries:
        with caching(False):
            slow = CoactiveUser().candidate_edits(q)
        same_edits(shared.candidate_edits(q), slow)  # fills the memo
        same_edits(shared.candidate_edits(q), slow)  # answered from it
    assert len(coactive_module._STOPS) > 0


def test_a_reweighted_utility_is_a_fresh_one(queries):
    for q in queries[:6]:
        theta = theta_of("hurried")
        fresh = utility(q.instruction, q.ctx, theta)
        q.utility(q.shown)  # the harness scores it first
        shared = q.utility.reweighted(theta)
        assert shared._segment_cache is q.utility._segment_cache
        edits = [e.trajectory for e in CoactiveUser().candidate_edits(q)]
        assert shared.values([q.shown, *edits]) == fresh.values([q.shown, *edits])
        assert torch.equal(shared.path_cost_gradient(q.shown), fresh.path_cost_gradient(q.shown))
        assert shared.task_cost(q.shown) == fresh.task_cost(q.shown)


def test_noisy_second_edits_equal_the_full_reranking(queries, monkeypatch):
    def answers(user_of) -> list[tuple]:
        out = []
        for q in queries:
            user = user_of()
            for seed in range(3):
                a = user.respond(q, np.random.default_rng([seed, 7]))
                out.append(None if a is None else a.trajectory.content_key())
        return out

    fast = answers(lambda: CoactiveUser(pointing=HAND))
    full = CoactiveUser.ranked_edits

    def without_shortcut(self, query, *, skip=None):
        return full(self, query)  # the whole ranking; the caller leaves the part out

    monkeypatch.setattr(CoactiveUser, "ranked_edits", without_shortcut)
    with caching(False):
        slow = answers(lambda: CoactiveUser(pointing=HAND))
    assert fast == slow
    assert sum(a is not None for a in fast) >= len(queries)


def test_a_panel_answers_as_its_members_with_their_own_utilities(queries):
    names = ("considerate", "hurried", "cautious")
    base = CoactiveUser()
    panel = PanelUser([(n, theta_of(n), base.with_pointing(HAND)) for n in names])
    for q in queries[:8]:
        for seed in range(3):
            rng = np.random.default_rng(seed)
            m = panel.member_for(rng)
            own = utility(q.instruction, q.ctx, theta_of(names[m]))
            alone = CoactiveUser(pointing=HAND).respond(dataclasses.replace(q, utility=own), rng)
            got = panel.respond(q, np.random.default_rng(seed))
            assert (got is None) == (alone is None)
            if got is not None:
                assert got.trajectory.content_key() == alone.trajectory.content_key()
