"""The PlanIt-style trajectory planner: OMPL candidates ranked by a learned cost θ_plan·ψ.

For each action of a sequence (in order, each starting where the previous chosen
segment ended) the planner resolves goal options (:mod:`.goals`), gets diverse
candidate segments from OMPL (:mod:`.candidates`; cached, θ-independent), computes
their features ψ (:mod:`.features`; cached with them) and ranks them by
C = θ·ψ (:class:`~.cost.PlanCost`). Re-ranking under new weights is a matrix product
over cached features (PlanIt, Jain et al. ISRR 2015; IJRR 2015).
"""

from __future__ import annotations

import math
import time
from collections.abc import Sequence
from dataclasses import dataclass, replace

import numpy as np
import torch
from torch import nn

from coactive_torch.memo import quantized
from coactive_torch.planning.candidates.candidate_set import CandidateInfo, CandidateSet
from coactive_torch.planning.candidates.generate import generate_candidates
from coactive_torch.planning.candidates.phases import arm_motion
from coactive_torch.planning.candidates.pool_store import PoolStore
from coactive_torch.planning.candidates.refine import refine_segment
from coactive_torch.planning.config import PlannerConfig
from coactive_torch.planning.cost.features import (
    FEATURE_NAMES,
    segment_features,
    trajectories_segment_features,
    trajectory_segment_features,
)
from coactive_torch.planning.cost.gradient import inner_waypoint_cost_gradient
from coactive_torch.planning.cost.plan_cost import PlanCost
from coactive_torch.planning.goals.resolve import SegmentGoal, resolve_goal
from coactive_torch.planning.validity.exemptions import exemptions
from coactive_torch.planning.workspace import PlanningWorkspace, workspace_for
from coactive_torch.world.context import SceneContext
from coactive_torch.world.domain import Action, SymbolicState
from coactive_torch.world.robot import (
    ARM,
    BASE,
    CARRY_ARM,
    GRIPPER_CLOSED,
    GRIPPER_OPEN,
    N_DOF,
    STOW_ARM,
)
from coactive_torch.world.trajectory import Trajectory

UNREACHED_PENALTY = 1e6
"""Ranking offset that puts candidates missing their goal after every one that attains it."""


@dataclass(frozen=True)
class SegmentPlan:
    """The planned candidates of one action, best first.

    Attributes:
        action: The action.
        candidates: (K, T_seg, 9) top-k candidates, ranked.
        features: (K, F) their features.
        costs: (K,) their costs θ·ψ.
        chosen: Index of the candidate the trajectory uses: the best that attains the goal (0) -
            before a NAVIGATE, the best from whose stop the arm can tuck (see
            ``TrajectoryPlanner._first_that_tucks``).
        reached: (K,) whether each candidate attains the goal.
        fallback: No candidate attains the goal; the chosen one goes to the nearest reachable
            substitute.
        info: Per-candidate provenance (planner, goal option, seed).
        goal: The resolved goal (options, focus, exemptions).
        generated: Number of candidates generated before the top-k cut.
        pool: Every generated candidate with its features, unranked (θ-independent and
            shared with the cache: do not modify). For mapping a correction onto the
            planner's own outputs beyond the top-k.
    """

    action: Action
    candidates: torch.Tensor
    features: torch.Tensor
    costs: torch.Tensor
    chosen: int
    reached: torch.Tensor
    fallback: bool
    info: tuple[CandidateInfo, ...]
    goal: SegmentGoal
    generated: int
    pool: CandidateSet | None = None

    @property
    def best(self) -> torch.Tensor:
        """(T_seg, 9) the chosen candidate."""
        return self.candidates[self.chosen]

    @property
    def margin(self) -> float:
        """Cost gap between the two best candidates (inf with one candidate)."""
        return float(self.costs[1] - self.costs[0]) if len(self.costs) > 1 else math.inf


@dataclass(frozen=True)
class PlanResult:
    """A planned instruction.

    Attributes:
        sequence: The actions.
        segments: One :class:`SegmentPlan` per action.
        trajectory: The chosen segments joined (segment i ends at keyframe i).
        start: (9,) start configuration.
        time_ms: Wall time of :meth:`TrajectoryPlanner.plan`.
    """

    sequence: tuple[Action, ...]
    segments: tuple[SegmentPlan, ...]
    trajectory: Trajectory
    start: torch.Tensor
    time_ms: float

    @property
    def reached(self) -> bool:
        """Every chosen segment attains its goal."""
        return all(bool(s.reached[s.chosen]) for s in self.segments)

    @property
    def fallback(self) -> bool:
        """Some segment fell back to a nearest reachable substitute."""
        return any(s.fallback for s in self.segments)

    @property
    def cost(self) -> float:
        """Total cost of the chosen segments."""
        return float(sum(float(s.costs[s.chosen]) for s in self.segments))

    @property
    def margin(self) -> float:
        """Smallest per-segment cost margin (inf if none)."""
        return min((s.margin for s in self.segments), default=math.inf)


def _state_key(state: SymbolicState) -> tuple:
    return (state.at, state.holding, state.open, state.on, frozenset(state.location.items()))


class TrajectoryPlanner(nn.Module):
    """OMPL candidates + learned linear cost (θ_plan in :attr:`cost`).

    Args:
        cost: The cost module (default: the engineering default of :class:`PlanCost`).
        config: Candidate generation settings.
        pool_store: Where pools are shared with other processes (see :mod:`.pool_store`);
            ``None``: memory only.
    """

    def __init__(
        self,
        cost: PlanCost | None = None,
        *,
        config: PlannerConfig | None = None,
        pool_store: PoolStore | None = None,
    ) -> None:
        super().__init__()
        self.cost = cost if cost is not None else PlanCost()
        self.config = config or PlannerConfig()
        self.pool_store = pool_store

    feature_names = FEATURE_NAMES

    # ------------------------------------------------------------ candidates
    def candidates(
        self,
        ws: PlanningWorkspace,
        action: Action,
        state: SymbolicState,
        start: np.ndarray,
        next_action: Action | None,
        prev_exempt: frozenset[str],
    ) -> CandidateSet:
        """Candidate set (with features) of one action; cached per (action, start, symbolic state).

        The set is generated from the start rounded to 10 µm / 10 µrad (the cache key's), so it
        is the same whichever nearby start asked first; its first waypoint is that rounded
        start (:meth:`plan` puts the exact one in its place). A memory miss reads
        :attr:`pool_store` (if set) before generating, and stores what it generates.
        """
        cfg = self.config
        start = quantized(start)
        key = (
            cfg.generation_key(),
            str(action),
            str(next_action) if action.name == "NAVIGATE" else None,
            tuple(start.tolist()),
            _state_key(state),
            prev_exempt,
        )
        hit = ws.candidates.get(key)
        if hit is not None:
            return hit
        store = self.pool_store
        cs = store.get(ws.scene, key) if store is not None else None
        if cs is None:
            goal = resolve_goal(ws, action, state, start, next_action=next_action)
            cs = generate_candidates(ws, goal, start, prev_exempt=prev_exempt, cfg=cfg)
            with torch.no_grad():
                focus = (
                    None if goal.focus is None else torch.as_tensor(goal.focus, dtype=cs.q.dtype)
                )
                cs.features = segment_features(cs.q, ws.tensors(cs.q.dtype), focus=focus)
            if store is not None:
                store.put(ws.scene, key, cs)
        ws.candidates.put(key, cs)
        return cs

    def rank(self, cs: CandidateSet, k: int) -> tuple[torch.Tensor, torch.Tensor]:
        """(top-k indices into ``cs`` in rank order, all costs) under the current θ."""
        with torch.no_grad():
            costs = self.cost(cs.features)
            key = costs.double() + UNREACHED_PENALTY * (~cs.reached).double()
            order = torch.argsort(key, stable=True)
        return order[:k], costs

    # ------------------------------------------------------------------ plan
    def plan(
        self,
        sequence: Sequence[Action],
        ctx: SceneContext,
        *,
        start: torch.Tensor | None = None,
        k: int | None = None,
    ) -> PlanResult:
        """Plan a trajectory for ``sequence`` in ``ctx``'s scene.

        Args:
            sequence: The actions (domain-completed; an empty sequence is legal).
            ctx: The scene context.
            start: (9,) start configuration (default: stowed at the scene's robot start).
            k: Candidates returned per segment (default ``config.k``).

        Raises:
            ValueError: if an action names an object the scene lacks, or ``start`` is malformed.
        """
        t0 = time.perf_counter()
        ws = workspace_for(ctx)
        k = int(k or self.config.k)
        if start is None:
            q0 = torch.tensor(
                [*ctx.scene.robot_start, *STOW_ARM, GRIPPER_OPEN], dtype=torch.float64
            )
        else:
            q0 = torch.as_tensor(start, dtype=torch.float64).reshape(-1)
            if q0.shape != (N_DOF,) or not torch.isfinite(q0).all():
                raise ValueError(
                    f"start must be a finite ({N_DOF},) configuration, got {tuple(q0.shape)}"
                )
        sequence = tuple(sequence)
        if not sequence:
            traj = Trajectory(q0[None].float(), (0,))
            return PlanResult((), (), traj, q0.float(), (time.perf_counter() - t0) * 1e3)
        state = SymbolicState.initial(ctx.scene)
        prev_exempt: frozenset[str] = frozenset()
        q = q0.numpy()
        plans: list[SegmentPlan] = []
        for i, action in enumerate(sequence):
            nxt = sequence[i + 1] if i + 1 < len(sequence) else None
            cs = self.candidates(ws, action, state, q, nxt, prev_exempt)
            top, costs = self.rank(cs, k)
            cand = cs.started_at(top, q)  # the set began at the cache key's rounded start
            reached = cs.reached[top]
            after = ctx.domain.apply(state, action)
            chosen = self._first_that_tucks(ws, cand, reached, cs.goal, after, nxt)
            plans.append(
                SegmentPlan(
                    action=action,
                    candidates=cand,
                    features=cs.features[top],
                    costs=costs[top],
                    chosen=chosen,
                    reached=reached,
                    fallback=not bool(cs.reached.any()),
                    info=tuple(cs.info[int(j)] for j in top),
                    goal=cs.goal,
                    generated=len(cs),
                    pool=cs,
                )
            )
            q = cand[chosen, -1].double().numpy()
            state = after
            prev_exempt = cs.goal.exempt
        traj = Trajectory.from_segments([p.best for p in plans])
        return PlanResult(
            sequence, tuple(plans), traj, q0.float(), (time.perf_counter() - t0) * 1e3
        )

    def _first_that_tucks(
        self,
        ws: PlanningWorkspace,
        cand: torch.Tensor,
        reached: torch.Tensor,
        goal: SegmentGoal,
        after: SymbolicState,
        nxt: Action | None,
    ) -> int:
        """Index of the best reached candidate from whose stop the arm can tuck (else 0).

        The tuck is the one before the next NAVIGATE.

        A manipulation ends with the arm out; the next NAVIGATE first tucks it into the
        travel posture (carry or stowed). The motion is planned here exactly as that
        segment will plan it (and cached, so the check is free when it passes): a stop
        from which it fails would leave the rest of the instruction stuck at the stop.
        """
        if (
            nxt is None
            or nxt.name != "NAVIGATE"
            or goal.action.name == "NAVIGATE"
            or not bool(reached[0])
        ):
            return 0
        cfg = self.config
        holding = after.holding is not None
        travel = np.asarray(CARRY_ARM if holding else STOW_ARM, dtype=float)
        exempt = exemptions(ws.scene, after, nxt) | goal.exempt
        for c in range(len(cand)):
            if not bool(reached[c]):
                break
            end = cand[c, -1].double().numpy()
            _, exact, _, _ = arm_motion(
                ws,
                end[BASE],
                end[ARM],
                travel,
                grip=GRIPPER_CLOSED if holding else GRIPPER_OPEN,
                exempt=exempt,
                carrying=holding,
                planner=cfg.arm_planners[0],
                cfg=cfg,
                steps=cfg.n_retract,
            )
            if exact:
                return c
        return 0

    def refine(
        self, result: PlanResult, ctx: SceneContext, *, iterations: int = 10, step: float = 0.05
    ) -> PlanResult:
        """``result`` with each chosen segment polished by gradient steps on the cost.

        See :mod:`.refine`.

        Only base-phase waypoints move; every step keeps them collision-free on the grid.
        The stops, the arm and the candidate lists are unchanged; the refined chosen
        candidate replaces the chosen one and its features/cost are recomputed.
        """
        ws = workspace_for(ctx)
        state = SymbolicState.initial(ctx.scene)
        segments = []
        for sp in result.segments:
            focus = None if sp.goal.focus is None else torch.as_tensor(sp.goal.focus)
            out = refine_segment(
                ws,
                sp.best,
                self.cost,
                self.config,
                held=state.holding,
                focus=focus,
                iterations=iterations,
                step=step,
            )
            cand = sp.candidates.clone()
            cand[sp.chosen] = out.q.to(cand.dtype)
            feats = sp.features.clone()
            with torch.no_grad():
                f = None if focus is None else focus.to(cand.dtype)
                feats[sp.chosen] = segment_features(
                    cand[sp.chosen], ws.tensors(cand.dtype), focus=f
                )
                costs = self.cost(feats)
            segments.append(replace(sp, candidates=cand, features=feats, costs=costs))
            state = ctx.domain.apply(state, sp.action)
        traj = (
            Trajectory.from_segments([p.best for p in segments]) if segments else result.trajectory
        )
        return replace(result, segments=tuple(segments), trajectory=traj)

    def replan_through(
        self, plan: PlanResult, index: int, corrected_segment: torch.Tensor, ctx: SceneContext
    ):
        """Segment ``index`` of ``plan`` re-planned with OMPL through the user's correction.

        See :mod:`.replan`.

        ``corrected_segment`` (T, 9) is the user's version of the segment (a waypoint dragged, its
        stop moved). Returns a :class:`~.candidates.replan.ReplannedCandidate` (``q`` (T_seg, 9),
        ``features`` (F,), ``reached``, ``via``, ``end_moved``) in this segment's layout with
        features computed as the pool's, or ``None`` if nothing moved ≥ 0.1 m usably, the segment
        only moves the arm, or no valid path was found.
        """
        from coactive_torch.planning.candidates.replan import (
            replan_through,  # imported on first use
        )

        return replan_through(self, plan, index, corrected_segment, ctx)

    def deform_through(
        self, plan: PlanResult, index: int, corrected_segment: torch.Tensor, ctx: SceneContext
    ):
        """Segment ``index`` of ``plan``'s chosen candidate bent through a small correction.

        See :mod:`.candidates.deform`: the base path's waypoint nearest the user's farthest
        deviation moved onto it, its neighbours following a smooth bump, start and stop kept.
        Returns a :class:`~.candidates.replan.ReplannedCandidate` or ``None``.
        """
        from coactive_torch.planning.candidates.deform import (
            deform_through,  # imported on first use
        )

        return deform_through(self, plan, index, corrected_segment, ctx)

    def project_parameters_(self) -> None:
        """Keep θ_plan feasible after an update.

        That is, non-negative cost weights (:meth:`PlanCost.project_`).
        """
        self.cost.project_()

    # ---------------------------------------------------------------- utility
    def segment_features(
        self, trajectory: Trajectory, ctx: SceneContext, *, cache: dict | None = None
    ) -> torch.Tensor:
        """(S, F) features of each segment of any trajectory.

        Differentiable in its ``q``; ``cache``: see :func:`trajectory_features`.
        """
        return trajectory_features(trajectory, ctx, cache=cache)

    def features(self, trajectory: Trajectory, ctx: SceneContext) -> torch.Tensor:
        """(F,) features of a trajectory: the sum over its segments."""
        return self.segment_features(trajectory, ctx).sum(0)

    def utility(self, trajectory: Trajectory, ctx: SceneContext) -> torch.Tensor:
        """U_plan = −C(τ; θ_plan), a 0-dim tensor differentiable in θ and in ``trajectory.q``."""
        return -self.cost(self.features(trajectory, ctx))


def trajectory_features(
    trajectory: Trajectory, ctx: SceneContext, *, cache: dict | None = None
) -> torch.Tensor:
    """(S, F) per-segment features of ``trajectory`` in ``ctx``'s scene.

    Shared with simulated users.

    ``cache``: see :func:`~.cost.features.trajectory_segment_features` (no-grad callers only).
    """
    ws = workspace_for(ctx)
    return trajectory_segment_features(trajectory, ws.tensors(trajectory.q.dtype), cache=cache)


def trajectories_features(
    trajectories: Sequence[Trajectory], ctx: SceneContext, *, cache: dict | None = None
) -> list[torch.Tensor]:
    """:func:`trajectory_features` of many trajectories at once.

    No gradient; their new segments are computed in a few batches, see
    :func:`~.cost.features.trajectories_segment_features`.
    """
    if not trajectories:
        return []
    return trajectories_segment_features(trajectories, workspace_for(ctx).tensors, cache=cache)


def trajectory_cost_gradient(
    trajectory: Trajectory, ctx: SceneContext, weights: torch.Tensor, *, cache: dict | None = None
) -> torch.Tensor:
    """(T, 2) gradient of ``weights·ψ(τ)`` in the base position, in ``ctx``'s scene.

    Taken at the waypoints inside segments (see
    :func:`~.cost.gradient.inner_waypoint_cost_gradient`).
    """
    ws = workspace_for(ctx)
    return inner_waypoint_cost_gradient(trajectory, ws.tensors(torch.float64), weights, cache=cache)
