"""The user's optimum y* and per-candidate hidden utilities (for the expert, regret and nDCG).

The oracle plans the *gold* sequence with the planner's own candidate generation
(θ-independent) and, segment by segment, keeps the candidate the user's hidden utility
prefers: U*_seg = −W_TASK·(goal error of the segment's stop) − θ*·ψ(segment). It is part
of the experiment harness; the learner never calls it.
"""

from __future__ import annotations

import weakref
from collections.abc import Sequence
from dataclasses import dataclass

import numpy as np
import torch

from coactive_torch.data.instructions import GoldStep, LabeledInstruction
from coactive_torch.feedback.hidden_utility import W_TASK, match_cost
from coactive_torch.memo import OwnedMemo, caching_enabled, register, tensor_key
from coactive_torch.planning.workspace import workspace_for
from coactive_torch.world.context import SceneContext
from coactive_torch.world.domain import SymbolicState
from coactive_torch.world.robot import GRIPPER_OPEN, RobotModel, default_robot
from coactive_torch.world.stops import Stop, classify_stop
from coactive_torch.world.trajectory import Trajectory

_OPTIMA: weakref.WeakKeyDictionary[SceneContext, dict] = weakref.WeakKeyDictionary()
register(
    f"{__name__}._OPTIMA",
    owner="scene context",
    key="θ*, the planner's generation settings (seed included), the beam and the gold steps",
    clear=lambda: [d.clear() for d in list(_OPTIMA.values())],
)


def candidate_stops(candidates: torch.Tensor, robot: RobotModel) -> list[Stop]:
    """The stop at the end of each candidate segment ``(K, T, 9)``."""
    ends = candidates[:, -1]
    before = candidates[:, -2] if candidates.shape[1] > 1 else ends
    grip = robot.fk(ends.to(robot.dtype)).gripper.double().numpy()
    out = []
    for k in range(candidates.shape[0]):
        out.append(
            Stop(
                index=candidates.shape[1] - 1,
                kind=classify_stop(before[k], ends[k]),
                base=ends[k, 0:3].double().numpy(),
                gripper=grip[k],
                holding=float(ends[k, 8]) < 0.02,
            )
        )
    return out


_UTILITIES = OwnedMemo(
    8192, name=f"{__name__}._UTILITIES", key="the gold step, candidate and feature tensors, θ*"
)
"""U*_seg of candidate pools by content: y* and every evaluation's nDCG score the same pools."""


def segment_hidden_utilities(
    features: torch.Tensor,
    candidates: torch.Tensor,
    step: GoldStep,
    theta_star: torch.Tensor,
    robot: RobotModel,
) -> torch.Tensor:
    """U*_seg (K,) of candidate segments for gold ``step``.

    Remembered by content; do not modify.
    """
    key = (
        tuple(step.goal),
        step.action.name,
        tensor_key(candidates),
        tensor_key(features),
        tensor_key(theta_star),
        id(robot),
    )

    def compute() -> torch.Tensor:
        path = (features.double() * theta_star.double()).sum(-1)
        task = torch.tensor(
            [
                match_cost(s, step.goal, step.action.name)
                for s in candidate_stops(candidates, robot)
            ],
            dtype=torch.float64,
        )
        return -W_TASK * task - path

    return _UTILITIES.get_or_compute(key, robot, compute)


@dataclass
class Oracle:
    """Plans the user's optimal trajectory for an instruction.

    Args:
        planner: The planner whose candidate generator is used (its θ is ignored).
        theta_star: (F,) the user's hidden path weights.
        robot: Kinematics.
        beam: Partial trajectories kept while choosing segments.
    """

    planner: object
    theta_star: torch.Tensor
    robot: RobotModel
    beam: int = 8

    def __post_init__(self) -> None:
        key = (
            self.theta_star.double().numpy().tobytes(),
            getattr(getattr(self.planner, "config", None), "generation_key", lambda: None)(),
            self.beam,
        )
        self._key = key

    def _store(self, ctx: SceneContext) -> dict:
        # y* depends on the scene, the user and the planner's candidates, not on θ: cache it
        # with the scene context so every run that shares the context shares it.
        per_ctx = _OPTIMA.setdefault(ctx, {})
        return per_ctx.setdefault(self._key, {})

    def optimal(self, instruction: LabeledInstruction, ctx: SceneContext) -> Trajectory:
        """y*: the gold sequence with the candidates that maximise U*, segment by segment (cached).

        A small beam (``beam`` partial trajectories) looks past a segment whose best
        candidate ends where the next action cannot be planned from.
        """
        cache = self._store(ctx)
        key = (
            instruction.gold
        )  # y* is a function of the gold steps (and the scene, the user, the generator)
        if caching_enabled() and key in cache:
            return cache[key]
        ws = workspace_for(ctx)
        seq = instruction.gold_sequence
        q0 = default_robot().stow(ctx.scene.robot_start, GRIPPER_OPEN).double().numpy()
        # Partial trajectories: (total U*, segments, end configuration, exemptions).
        beam: list[tuple[float, list[torch.Tensor], np.ndarray, frozenset[str]]] = [
            (0.0, [], q0, frozenset())
        ]
        state = SymbolicState.initial(ctx.scene)
        for i, (action, step) in enumerate(zip(seq, instruction.gold, strict=True)):
            nxt = seq[i + 1] if i + 1 < len(seq) else None
            grown = []
            for total, segs, q, exempt in beam:
                cs = self.planner.candidates(ws, action, state, q, nxt, exempt)
                u = segment_hidden_utilities(cs.features, cs.q, step, self.theta_star, self.robot)
                for c in torch.argsort(u, descending=True)[
                    :3
                ].tolist():  # branch on each partial's 3 best
                    seg = cs.started_at(c, q)
                    grown.append(
                        (
                            total + float(u[c]),
                            [*segs, seg],
                            seg[-1].double().numpy(),
                            cs.goal.exempt,
                        )
                    )
            beam = sorted(grown, key=lambda b: -b[0])[: self.beam]
            state = ctx.domain.apply(state, action)
        traj = Trajectory.from_segments(beam[0][1])
        if caching_enabled():
            cache[key] = traj
        return traj

    def ranking_quality(
        self, plan_result, instruction: LabeledInstruction, cost=None, ks: Sequence[int] = (1, 3)
    ) -> dict[int, list[float]]:
        """nDCG@k per segment of a plan of the *gold* sequence (segments with ≥ 2 candidates).

        The ranked list is every candidate the planner generated for the segment, ordered
        by ``cost`` (the learner's θ_plan; default: the plan's own top-k order).
        """
        from coactive_torch.attribution.attributor import candidate_pool
        from coactive_torch.metrics.ranking import ndcg_at_k

        out: dict[int, list[float]] = {k: [] for k in ks}
        for seg, step in zip(plan_result.segments, instruction.gold, strict=True):
            if cost is not None:
                q, feats, reached = candidate_pool(seg)
                with torch.no_grad():
                    costs = cost(feats).double()
            else:
                q, feats, reached, costs = (
                    seg.candidates,
                    seg.features,
                    seg.reached,
                    seg.costs.double(),
                )
            if q.shape[0] < 2:
                continue
            u = segment_hidden_utilities(feats, q, step, self.theta_star, self.robot)
            scores = -(costs + 1e6 * (~reached).double())
            for k in ks:
                out[k].append(ndcg_at_k(scores, u, k))
        return out


def mean(xs: Sequence[float]) -> float:
    """Mean, NaN for no values."""
    return float(np.mean(xs)) if len(xs) else float("nan")
