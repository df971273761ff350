"""A simulated user's hidden utility U*(x, τ): the task they meant plus how they like it done.

U*(x, τ) = −W_TASK · A(stops(τ), gold(x)) − θ*·ψ(τ)

* ``A`` aligns the trajectory's stops with the gold steps (order-preserving, like an
  edit distance over stops): a matched pair costs the distance between the stop's point
  and the step's goal (capped) plus a penalty if the stop's kind is not the step's
  (a grasp where a release was meant); an unmatched gold step costs ``GAP_MISSING``,
  an unmatched stop ``GAP_EXTRA``.
* ``ψ`` are the planner's trajectory features (shared definitions); ``θ*`` is the user's
  own weighting, hidden from the learner.

Only simulated users, the expert and the metrics hold a :class:`HiddenUtility`.
"""

from __future__ import annotations

from collections.abc import Callable
from dataclasses import dataclass

import numpy as np
import torch

from coactive_torch.data.instructions import LabeledInstruction
from coactive_torch.memo import tensor_key
from coactive_torch.world.context import SceneContext
from coactive_torch.world.robot import RobotModel
from coactive_torch.world.stops import ACTION_KIND, Stop, align_in_order, read_stops
from coactive_torch.world.trajectory import Trajectory

W_TASK = 10.0
"""Weight of the task term against the path preference (per metre of goal error)."""
DIST_CAP = 2.0
"""A matched stop never costs more than this (m): beyond it, it is simply the wrong place."""
KIND_MISMATCH = 1.0
"""Extra cost of matching a stop of the wrong kind."""
GAP_MISSING = 2.5
"""Cost of a gold step no stop performs."""
GAP_EXTRA = 1.5
"""Cost of a stop no gold step asks for."""

FeatureFn = Callable[..., torch.Tensor]
"""``features(trajectory, ctx, *, cache=None) -> (S, F)``.

Per-segment features (the planner's :func:`~coactive_torch.planning.planner.trajectory_features`).
``cache`` is a dict the caller keeps to memoise unchanged segments; it is passed only under
``torch.no_grad()``. Without it the result is differentiable in ``trajectory.q``.
"""
FeaturesManyFn = Callable[..., list]
"""``features_many(trajectories, ctx, *, cache) -> [(S, F), ...]``.

:data:`FeatureFn` of many trajectories at once, without gradient (the planner's
:func:`~coactive_torch.planning.planner.trajectories_features`); equal to calling it on each.
"""
GradientFn = Callable[..., torch.Tensor]
"""``gradient(trajectory, ctx, weights, *, cache=None) -> (T, 2)``.

∂(weights·ψ)/∂(x, y) of the base at the waypoints inside segments (the planner's
:func:`~coactive_torch.planning.planner.trajectory_cost_gradient`).
"""


@dataclass(frozen=True)
class Alignment:
    """Stops matched to gold steps.

    Attributes:
        pairs: (stop index, gold index) matches in order.
        missing: Gold steps no stop performs.
        extra: Stops no gold step asks for.
        cost: Total alignment cost A.
        pair_costs: Cost of each matched pair.
    """

    pairs: tuple[tuple[int, int], ...]
    missing: tuple[int, ...]
    extra: tuple[int, ...]
    cost: float
    pair_costs: tuple[float, ...]


def match_cost(stop: Stop, goal: tuple[float, ...], action_name: str) -> float:
    """Cost of letting ``stop`` perform the gold step with ``goal``."""
    kind = ACTION_KIND[action_name]
    if kind == "stop":
        d = float(np.linalg.norm(stop.base[:2] - np.asarray(goal[:2])))
    else:
        d = float(np.linalg.norm(stop.gripper - np.asarray(goal)))
    return min(d, DIST_CAP) + (0.0 if stop.kind == kind else KIND_MISMATCH)


def align(stops: list[Stop], instruction: LabeledInstruction) -> Alignment:
    """Order-preserving alignment of stops with gold steps (Needleman–Wunsch with fixed gaps)."""
    gold = instruction.gold
    pair = np.zeros((len(stops), len(gold)))
    for i, stop in enumerate(stops):
        for j, step in enumerate(gold):
            pair[i, j] = match_cost(stop, step.goal, step.action.name)
    pairs, extra, missing, cost, pcs = align_in_order(pair, GAP_EXTRA, GAP_MISSING)
    return Alignment(tuple(pairs), tuple(missing), tuple(extra), cost, tuple(pcs))


VALUE_MEMO = 4096
"""Most remembered U* values per instruction before starting afresh."""


class HiddenUtility:
    """U*(x, ·) for one instruction, held by a simulated user (never by the learner).

    Args:
        instruction: The instruction with its gold steps.
        ctx: Its scene.
        theta_star: (F,) the user's hidden path-preference weights over ``features`` columns.
        features: Per-segment trajectory features (the planner's definitions).
        robot: Kinematics (to read where the gripper is).
        gradient: Optional ``(trajectory, ctx, weights, cache=...) → (T, 2)`` gradient of
            ``weights·features`` in the base position at the waypoints inside segments, memoised per
            segment (:func:`~coactive_torch.planning.planner.trajectory_cost_gradient`); default:
            one backward pass through ``features``.
        features_many: Optional :data:`FeaturesManyFn` for :meth:`values` (default: ``features``
            on each trajectory).
    """

    def __init__(
        self,
        instruction: LabeledInstruction,
        ctx: SceneContext,
        theta_star: torch.Tensor,
        features: FeatureFn,
        robot: RobotModel,
        gradient: GradientFn | None = None,
        features_many: FeaturesManyFn | None = None,
    ) -> None:
        self.instruction = instruction
        self.ctx = ctx
        self.theta_star = theta_star.detach().double()
        self.features = features
        self.robot = robot
        self.gradient = gradient
        self.features_many = features_many
        self._gradient_cache: dict = {}
        # Candidate edits change one segment: score the others once (no-grad scoring only).
        self._segment_cache: dict = {}
        # U* is a function of the trajectory alone; the loop's regret and the user's answer
        # score the same shown trajectory, and y* is scored on every pass.
        self._values: dict[tuple, float] = {}
        # W_TASK·A and ψ (S, F) by trajectory content: independent of θ*, shared by
        # :meth:`reweighted` copies (a panel member scores what the harness or another
        # member scored).
        self._task_costs: dict[tuple, float] = {}
        self._psi: dict[tuple, torch.Tensor] = {}

    def content_key(self) -> tuple:
        """A key equal for utilities that judge every trajectory alike (computed once).

        The instruction (by value: its text, scene and gold steps), the scene context and the
        robot (by identity: memos keyed by this are owned by the context and check the robot),
        θ* (by bits) and the feature functions (by identity).
        """
        key = self.__dict__.get("_content_key")
        if key is None:
            key = (
                self.instruction,
                id(self.ctx),
                id(self.robot),
                tensor_key(self.theta_star),
                self.features,
                self.gradient,
                self.features_many,
            )
            self._content_key = key
        return key

    def reweighted(self, theta_star: torch.Tensor) -> HiddenUtility:
        """The same instruction, scene and features judged with ``theta_star`` (F,).

        The copy shares what does not depend on θ* — the segment features memo and the task
        costs — so a panel member scoring a trajectory the harness already scored (or another
        member) computes only the weighting; its values, gradients and U* memo are its own.
        """
        other = HiddenUtility(
            self.instruction,
            self.ctx,
            theta_star,
            self.features,
            self.robot,
            gradient=self.gradient,
            features_many=self.features_many,
        )
        other._segment_cache = self._segment_cache
        other._task_costs = self._task_costs
        other._psi = self._psi
        return other

    def stops(self, trajectory: Trajectory) -> list[Stop]:
        """The trajectory's stops."""
        return read_stops(trajectory.q, trajectory.keyframes, self.robot)

    def alignment(self, trajectory: Trajectory) -> Alignment:
        """How the trajectory's stops line up with the gold steps."""
        return align(self.stops(trajectory), self.instruction)

    def path_cost(self, trajectory: Trajectory) -> torch.Tensor:
        """θ*·ψ(τ) summed over segments; differentiable in ``trajectory.q``."""
        psi = self.features(trajectory, self.ctx)
        return (psi.double() * self.theta_star).sum()

    def path_cost_gradient(self, trajectory: Trajectory) -> torch.Tensor:
        """``g: (T, 2)``: which way a person would drag a waypoint.

        ∂(θ*·ψ(τ))/∂(x, y) of the base at the waypoints strictly inside segments (float64; the
        start and the stops get 0).
        """
        if self.gradient is not None:
            return self.gradient(trajectory, self.ctx, self.theta_star, cache=self._gradient_cache)
        q = trajectory.q.detach().clone().double().requires_grad_(True)
        with torch.enable_grad():
            (g,) = torch.autograd.grad(self.path_cost(Trajectory(q, trajectory.keyframes)), q)
        g = g[:, 0:2].clone()
        g[[0, *trajectory.keyframes]] = 0.0
        return g

    def segment_path_costs(self, trajectory: Trajectory) -> torch.Tensor:
        """``(S,)``: θ*·ψ of each segment of ``trajectory``.

        Float64, no gradient; segments are memoised as in :meth:`values`.
        """
        with torch.no_grad():
            psi = self.features(trajectory, self.ctx, cache=self._segment_cache)
        return (psi.double() * self.theta_star).sum(-1)

    def task_cost(self, trajectory: Trajectory) -> float:
        """W_TASK · A(stops, gold)."""
        return W_TASK * self.alignment(trajectory).cost

    def __call__(self, trajectory: Trajectory) -> float:
        """U*(x, τ) (higher is better)."""
        return self.values([trajectory])[0]

    def values(self, trajectories: list[Trajectory]) -> list[float]:
        """U*(x, τ) of each trajectory.

        The segments they add are scored together (the same numbers as one call per trajectory).
        """
        keys = [t.content_key() for t in trajectories]
        out = [self._values.get(k) for k in keys]
        todo = [i for i, v in enumerate(out) if v is None]
        if todo:
            trajs = [trajectories[i] for i in todo]
            psis = [self._psi.get(keys[i]) for i in todo]
            # A row of ψ does not depend on the batch it is computed in: featurise only the
            # trajectories no copy of this utility has seen.
            new = [j for j, psi in enumerate(psis) if psi is None]
            if new:
                with torch.no_grad():
                    fresh = [trajs[j] for j in new]
                    if self.features_many is not None:
                        rows = self.features_many(fresh, self.ctx, cache=self._segment_cache)
                    else:
                        rows = [
                            self.features(t, self.ctx, cache=self._segment_cache) for t in fresh
                        ]
                if len(self._psi) + len(new) > VALUE_MEMO:
                    self._psi.clear()
                for j, psi in zip(new, rows, strict=True):
                    psis[j] = psi
                    self._psi[keys[todo[j]]] = psi
            for i, t, psi in zip(todo, trajs, psis, strict=True):
                task = self._task_costs.get(keys[i])
                if task is None:
                    task = self.task_cost(t)
                    if len(self._task_costs) >= VALUE_MEMO:
                        self._task_costs.clear()
                    self._task_costs[keys[i]] = task
                out[i] = -task - float((psi.double() * self.theta_star).sum())
                if len(self._values) >= VALUE_MEMO:
                    self._values.clear()
                self._values[keys[i]] = out[i]
        return out  # type: ignore[return-value]
