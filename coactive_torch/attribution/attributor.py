"""F(ȳ_N, y_N) → {(ȳ_i, y_i)}: the feedback decomposition, its consistency check and the weights.

Steps, for one correction ȳ_N of a shown trajectory y_N planned from y_lang:

1. **Inverse mapping** φ (:mod:`.inverse`): read the corrected stops through the scene
   graph and the domain → ȳ_lang (or no symbolic change), and which stops kept their
   target.
2. **Planning targets** (φ_plan): every segment whose action kept its target but whose
   waypoints or stop the user moved is mapped into the planner's output space — re-planned
   with OMPL through the user's correction, the chosen candidate driven along it, or the
   closest candidate already generated, whichever is closest to it; if that is closer than
   the chosen candidate, (chosen, target) is a planning pair (y_plan segment, ȳ_plan
   segment) — comparable features, no edit artefacts.
3. **Consistency check** (the paper's §4: apply ȳ_i alone, re-run what follows):
   * language: plan ȳ_lang with the current planner; keep ȳ_lang only if the result is
     closer to what the user changed in ȳ_N than y_N was, by ``lang_margin`` (relative;
     :func:`~.distance.edit_distance_to` over the stops the user moved, added or removed);
   * planning: take the tentative update θ' = θ + η·Δθ; keep the planning targets only if
     re-ranking the same candidates under θ' does not move the chosen segments farther
     from the corrected ones (mean base-path distance plus stop distance).
4. **Responsibility weights** per module: the heuristic (language if φ inferred a
   symbolic change; planning if same-target segments changed, halved when language is
   also blamed), the attribution network's prediction, or their mean — multiplied by
   the consistency gate. The network then takes one training step on the outcomes.
"""

from __future__ import annotations

import hashlib
import math
from collections.abc import Sequence
from dataclasses import dataclass, field

import numpy as np
import torch

from coactive_torch.attribution.distance import (
    behaviour_distance,
    edit_distance_to,
    edited_stops,
    resampled_xy,
)
from coactive_torch.attribution.edit_geometry import edit_geometry
from coactive_torch.attribution.inverse import Inference, infer_sequence
from coactive_torch.attribution.network import AttributionNetwork, DeviationFeatures
from coactive_torch.memo import OwnedMemo
from coactive_torch.planning.candidates.replan import carried_reference, farthest_deviation
from coactive_torch.planning.cost.features import (
    NUM_FEATURES,
    PATH_FEATURES,
    STOP_FEATURES,
    feature_mask,
)
from coactive_torch.world.domain import Action
from coactive_torch.world.stops import read_stops
from coactive_torch.world.trajectory import Trajectory

MODES = ("heuristic", "learned", "combined")
MIN_SEGMENT_CHANGE = 0.005
""":func:`segment_distance` (m) from the shown segment below which a segment counts as unchanged."""
STOP_MOVED = 0.1
"""Displacement (m) of a corrected segment's final base position that counts as a moved stop."""
NETWORK_GATE = 0.5
"""With ``network_gate``, the network probability above which a module whose target failed the
consistency check is updated all the same."""
READING_MEMO = 1024
"""Readings of corrections (φ's inference and planning targets) remembered per process."""
_READINGS = OwnedMemo(
    READING_MEMO,
    name=f"{__name__}._READINGS",
    key="the shown plan's content, the correction, θ_plan, the planner settings and F's switches",
)
"""φ's reading of a correction (inference, planning targets) by everything it reads.

It reads neither the attribution mode nor the network: the attribution variants of a sweep
worker, shown the same trajectories and corrections, map each correction once.
"""


def _bytes(t: torch.Tensor) -> bytes:
    return t.detach().contiguous().cpu().numpy().tobytes()


def _reading_key(
    interaction, corrected: Trajectory, planner, robot, switches: tuple
) -> tuple | None:
    """Key of :meth:`Attributor.read`'s result, or ``None`` for a planner without settings.

    A plan is a function of its sequence, the scene, θ_plan and the planner's settings; its
    tensors are digested too, so a plan made any other way keys apart.
    """
    config = getattr(planner, "config", None) if planner is not None else None
    if planner is not None and config is None:
        return None
    h = hashlib.blake2b(digest_size=20)
    plan, shown = interaction.plan, interaction.trajectory
    for traj in (shown, corrected):
        h.update(repr((traj.keyframes, str(traj.q.dtype), tuple(traj.q.shape))).encode())
        h.update(_bytes(traj.q))
    h.update(_bytes(plan.start))
    for seg in plan.segments:
        pool_q, pool_f, pool_reached = candidate_pool(seg)
        h.update(repr((seg.action, seg.chosen, seg.fallback, tuple(pool_q.shape))).encode())
        for t in (seg.candidates, seg.features, seg.reached, pool_q, pool_f, pool_reached):
            h.update(_bytes(t))
    if planner is not None:
        for name, t in planner.state_dict().items():
            h.update(name.encode())
            h.update(_bytes(t))
    return (
        tuple(interaction.sequence),
        plan.sequence,
        h.digest(),
        type(planner),
        config,
        type(robot),
        getattr(robot, "dtype", None),
        switches,
    )


def _retargets_only(inf: Inference) -> bool:
    """Whether φ's symbolic edits only change objects or relations (no step added or dropped)."""
    kinds = {e.kind for e in inf.edits} - {"move", "reject"}  # as in Inference.changes_language
    return bool(kinds) and kinds <= {"substitute", "relation"}


def _readings(grounding) -> set[tuple[Action, ...]]:
    """The action sequences of a grounding result's k-best (none for a result without them)."""
    return {tuple(c.sequence) for c in getattr(grounding, "candidates", ())}


def candidate_pool(seg) -> tuple[torch.Tensor, torch.Tensor, torch.Tensor]:
    """(q (K, T, 9), features (K, F), reached (K,)) of every candidate a segment plan generated.

    Uses the plan's full pool when it has one (the planner keeps every generated
    candidate), else its ranked top-k.
    """
    pool = getattr(seg, "pool", None)
    if pool is not None and pool.features is not None:
        return pool.q, pool.features, pool.reached
    return seg.candidates, seg.features, seg.reached


def segment_distance(a: torch.Tensor, b: torch.Tensor) -> float:
    """Mean base-path distance plus end-point distance (m) between two segments (T, 9)."""
    return float(segment_distances(a[None], b)[0])


def segment_distances(many: torch.Tensor, b: torch.Tensor) -> torch.Tensor:
    """(K,) :func:`segment_distance` of each segment of ``many: (K, T, 9)`` to ``b: (T', 9)``.

    Float64; the same numbers as one call each.
    """
    ra, rb = resampled_xy(many, 16), resampled_xy(b, 16)
    return (ra - rb).norm(dim=-1).mean(-1) + (ra[:, -1] - rb[-1]).norm(dim=-1)


@dataclass(frozen=True)
class PlanTarget:
    """ȳ_plan for one segment: the planner's own version of the user's corrected segment.

    Attributes:
        segment: Index i of the segment in y_N.
        corrected: Index j of the matching segment in ȳ_N.
        q: (T_seg, 9) the target segment.
        features: (F,) its features (computed as the planner's candidates' are).
        source: ``replanned`` (OMPL re-planned through the correction), ``deformed`` (the
            chosen candidate driven along the corrected path) or ``pool`` (the closest
            candidate the planner had already generated).
        mask: (F,) bool, the features the correction speaks to (:func:`edit_scope`); the
            update and the consistency check use ψ(target) − ψ(chosen) on these only.
    """

    segment: int
    corrected: int
    q: torch.Tensor
    features: torch.Tensor
    source: str
    mask: torch.Tensor = field(default_factory=lambda: torch.ones(NUM_FEATURES, dtype=torch.bool))

    def feature_difference(self, chosen_features: torch.Tensor) -> torch.Tensor:
        """(F,) ψ(target) − ψ(chosen), zero outside :attr:`mask`."""
        diff = self.features - chosen_features.to(self.features.dtype)
        return torch.where(self.mask, diff, torch.zeros_like(diff))


def edit_kind(shown_segment: torch.Tensor, corrected_segment: torch.Tensor) -> tuple[bool, bool]:
    """(stop moved, path moved) of a user's edit of one segment, read from the two segments alone.

    The stop moved if the final base position did by :data:`STOP_MOVED` or more. The path
    moved if the corrected base path strays that far from the shown one carried along to
    the corrected ends (shifted by the start and stop displacements in proportion to arc
    length), so a dragged stop alone is not read as a path edit — the rule
    ``planning.replan`` uses to place its via point.
    """
    shown_xy = shown_segment[:, 0:2].detach().double().numpy()
    corr_xy = corrected_segment[:, 0:2].detach().double().numpy()
    start_shift, end_shift = corr_xy[0] - shown_xy[0], corr_xy[-1] - shown_xy[-1]
    stop_moved = float(np.hypot(*end_shift)) >= STOP_MOVED
    _, deviation = farthest_deviation(corr_xy, carried_reference(shown_xy, start_shift, end_shift))
    return stop_moved, deviation >= STOP_MOVED


def edit_scope(*, stop_moved: bool, path_moved: bool) -> torch.Tensor:
    """(F,) bool: which features a planning correction is evidence about.

    A dragged stop says where the robot should end, not that the user likes the longer
    drive it implies; a dragged waypoint says how to get there, not where to stop. So a
    stop-only correction speaks to :data:`STOP_FEATURES`, a path-only one to
    :data:`PATH_FEATURES`, and one that moved both (or neither, measurably) to all.
    Without this scoping most re-planned targets are *worse* than the chosen segment
    under the user's own path weights (measured: 73 % of 56 targets in a seed-0
    co-active run), and the cost's length weight drifts toward zero.
    """
    if stop_moved and not path_moved:
        return feature_mask(STOP_FEATURES)
    if path_moved and not stop_moved:
        return feature_mask(PATH_FEATURES)
    return torch.ones(NUM_FEATURES, dtype=torch.bool)


@dataclass
class Decomposition:
    """What F made of one correction.

    Attributes:
        inference: φ's reading (edits, stop matches, same-target flags).
        lang_target: ȳ_lang if inferred (before gating), else ``None``.
        plan_pairs: One :class:`PlanTarget` per segment the planner is corrected on.
        features: The attribution network's input.
        heuristic: Module → heuristic responsibility.
        learned: Module → network responsibility (before its training step).
        consistent: Module → consistency outcome (only modules with a target).
        overruled: Modules whose target failed the check but that the network passed
            (``network_gate``).
        lang_read: Whether ȳ_lang is one of the grounder's own k-best readings of the
            instruction (``gate_lang_readings``).
        weights: Module → final update weight w_i (0 = no update).
        distances: ``behaviour`` D(y_N, ȳ_N); ``before``/``lang`` the edit distance of y_N / of
            the re-planned ȳ_lang to the user's edits; ``plan_before``/``plan_after``.
        network_loss: The network's loss on this correction.
    """

    inference: Inference
    lang_target: tuple[Action, ...] | None
    plan_pairs: list[PlanTarget]
    features: DeviationFeatures
    heuristic: dict[str, float]
    learned: dict[str, float]
    consistent: dict[str, bool] = field(default_factory=dict)
    overruled: tuple[str, ...] = ()
    lang_read: bool = False
    weights: dict[str, float] = field(default_factory=dict)
    distances: dict[str, float] = field(default_factory=dict)
    network_loss: float = 0.0


class Attributor:
    """Credit assignment for corrections: heuristic F, consistency check, attribution network.

    Args:
        mode: ``heuristic``, ``learned`` or ``combined`` (how responsibility weights are formed).
        hidden: Attribution network hidden units.
        lr: Attribution network learning rate.
        seed: Attribution network initialisation seed.
        lang_margin: Relative improvement D must show for ȳ_lang to pass the check.
        check: Whether to run the consistency check at all (off = keep every inferred target).
        replan: Map planning corrections by re-planning through them with OMPL
            (``TrajectoryPlanner.replan_through``); off = only onto already generated candidates.
        deform: Also map them by driving the chosen candidate along the corrected path
            (``TrajectoryPlanner.deform_through``: drags too small to re-plan).
        scope_features: Learn from a planning correction only on the features its edit
            speaks to (stop or path, :func:`edit_scope`); off = the whole ψ difference.
        network_gate: In ``learned`` and ``combined`` mode, also update a module whose target
            failed the consistency check when the network, trained on the check's outcomes,
            gives it more than :data:`NETWORK_GATE`: one check is one tentative step judged on
            one noisy correction, the network's prediction what the check said of corrections
            like it (the default). Off = the check alone gates.
        gate_modules: The modules the network gate may pass (``lang``, ``plan``; both by
            default).
        reread_rejected: φ reads a re-targeting the domain rejects as moved stops of the same
            targets, so the correction becomes a planning edit
            (:func:`~.inverse.infer_sequence`; the default); off = it has no reading.
        network_inputs: The network's inputs: ``deviation`` (the deviation features alone; the
            default) or ``geometry`` (the deviation features and where the largest drag went
            among the scene's objects, :mod:`.edit_geometry`).
        gate_lang_readings: The network gate passes a failed language target that only changes
            objects or relations (a re-targeting) only when it is one of the grounder's own
            k-best readings of the instruction: a second signal, from the words, beside the
            network's (the default). A drag onto the other of two cups the sentence could mean is
            such a reading; a drag onto whatever object stands near is not. A target that adds or
            drops a step is left to the network (a k-best list rarely holds one).
    """

    def __init__(
        self,
        *,
        mode: str = "combined",
        hidden: int = 16,
        lr: float = 0.02,
        seed: int = 0,
        lang_margin: float = 0.05,
        check: bool = True,
        replan: bool = True,
        deform: bool = True,
        scope_features: bool = True,
        network_gate: bool = True,
        gate_modules: Sequence[str] = ("lang", "plan"),
        reread_rejected: bool = True,
        gate_lang_readings: bool = True,
        network_inputs: str = "deviation",
    ) -> None:
        if mode not in MODES:
            raise ValueError(f"attribution mode must be one of {MODES}, got {mode!r}")
        unknown = [m for m in gate_modules if m not in ("lang", "plan")]
        if unknown:
            raise ValueError(
                "attribution.gate_modules may name 'lang' and 'plan' only, "
                f"got {list(gate_modules)!r}"
            )
        self.mode = mode
        self.network = AttributionNetwork(hidden=hidden, lr=lr, seed=seed, inputs=network_inputs)
        self.lang_margin = lang_margin
        self.check = check
        self.replan = replan
        self.deform = deform
        self.scope_features = scope_features
        self.network_gate = network_gate
        self.gate_modules = tuple(gate_modules)
        self.reread_rejected = reread_rejected
        self.gate_lang_readings = gate_lang_readings

    # ------------------------------------------------------------- features
    @staticmethod
    def deviation_features(
        inf: Inference,
        shown: Trajectory,
        corrected: Trajectory,
        parse_margin: float,
        plan_margin: float,
    ) -> DeviationFeatures:
        """Features of the deviation between y_N and ȳ_N (see ``network.FEATURE_NAMES``)."""
        shift = max(inf.moved, default=0.0)
        symbolic = [
            e for e in inf.edits if e.kind in ("substitute", "relation", "insert", "delete")
        ]
        path = 0.0
        if shown.q.shape == corrected.q.shape:
            inner = [i for i in range(shown.num_waypoints) if i not in shown.keyframes]
            if inner:
                path = float((shown.q[inner, 0:2] - corrected.q[inner, 0:2]).norm(dim=-1).mean())
        clip = lambda v: float(min(v, 5.0)) if math.isfinite(v) else 5.0  # noqa: E731
        vals = torch.tensor(
            [
                min(shift, 5.0),
                1.0 if symbolic else 0.0,
                float(len(symbolic)),
                min(path, 5.0),
                clip(parse_margin),
                clip(plan_margin),
                float(abs(corrected.num_segments - shown.num_segments)),
            ]
        )
        return DeviationFeatures(vals)

    # ----------------------------------------------------------- decompose
    def decompose(
        self,
        *,
        interaction,
        corrected: Trajectory,
        planner,
        robot,
        plan_step: float,
        train_network: bool = True,
    ) -> Decomposition:
        """Run F on one correction of ``interaction``.

        ``interaction`` is a :class:`~coactive_torch.learning.learner.Interaction`.

        Args:
            interaction: What the learner did (its grounding, sequence, plan, trajectory).
            corrected: ȳ_N.
            planner: The learner's planner (to re-plan ȳ_lang, and re-rank under θ').
            robot: Kinematics.
            plan_step: η_plan; the check's tentative update takes η_plan times the planning
                weight the update would get (batch mode: before the 1/n averaging).
            train_network: Take the network's online step on this correction's outcomes.
        """
        shown: Trajectory = interaction.trajectory
        ctx = interaction.ctx
        inf, pairs = self.read(
            interaction=interaction, corrected=corrected, planner=planner, robot=robot
        )
        feats = self.deviation_features(
            inf, shown, corrected, interaction.parse_margin, interaction.plan.margin
        )
        if self.network.inputs == "geometry":
            geometry = edit_geometry(
                inf,
                shown_sequence=interaction.sequence,
                shown=shown,
                corrected=corrected,
                ctx=ctx,
                robot=robot,
            )
            feats = DeviationFeatures(
                torch.cat([feats.values, torch.tensor(geometry, dtype=feats.values.dtype)])
            )
        h_lang = 1.0 if inf.sequence is not None else 0.0
        h_plan = (1.0 if pairs else 0.0) * (0.5 if h_lang else 1.0)
        dec = Decomposition(
            inference=inf,
            lang_target=inf.sequence,
            plan_pairs=pairs,
            features=feats,
            heuristic={"lang": h_lang, "plan": h_plan},
            learned=self.network.predict(feats),
            lang_read=inf.sequence is not None and inf.sequence in _readings(interaction.grounding),
        )
        dec.distances["behaviour"] = behaviour_distance(shown, corrected, robot)
        if inf.sequence is not None:
            if self.check:
                corrected_stops = read_stops(corrected.q, corrected.keyframes, robot)
                edited, removed = edited_stops(
                    read_stops(shown.q, shown.keyframes, robot), corrected_stops
                )
                before = edit_distance_to(shown, corrected_stops, edited, removed, robot)
                replanned = planner.plan(inf.sequence, ctx).trajectory
                after = edit_distance_to(replanned, corrected_stops, edited, removed, robot)
                dec.distances["before"] = before
                dec.distances["lang"] = after
                dec.consistent["lang"] = bool(after < (1.0 - self.lang_margin) * before - 1e-9)
            else:
                dec.consistent["lang"] = True
        raw = {m: self._weight(dec, m) for m in ("lang", "plan")}
        if pairs:
            # Judge the step the update will take if the check passes: η_plan times the weight
            # it will have after normalisation (below), given the language check's outcome.
            rivals = [raw["lang"]] if self._passes(dec, "lang") else []
            nominal = raw["plan"] / max([raw["plan"], *rivals]) if raw["plan"] > 0 else 0.0
            dec.consistent["plan"] = (
                self._plan_consistent(dec, interaction, corrected, planner, plan_step * nominal)
                if self.check
                else True
            )
        if train_network:
            dec.network_loss = self.network.train_step(feats, dec.consistent)
        active = {m: raw[m] for m in ("lang", "plan") if self._passes(dec, m) and raw[m] > 0}
        dec.overruled = tuple(m for m in active if not dec.consistent[m])
        # Responsibility splits a correction between modules; it does not shrink it: the most
        # responsible module takes the full step (a perceptron's smaller steps only learn slower).
        top = max(active.values(), default=1.0)
        for m in ("lang", "plan"):
            dec.weights[m] = active[m] / top if m in active else 0.0
        return dec

    def read(
        self, *, interaction, corrected: Trajectory, planner, robot
    ) -> tuple[Inference, list[PlanTarget]]:
        """φ's reading of a correction: the inference and the planning targets.

        Memoised in :data:`_READINGS` (the reading reads neither the mode nor the network).
        """
        planner = planner if self.replan or self.deform else None
        switches = (self.scope_features, self.replan, self.deform, self.reread_rejected)
        ctx = interaction.ctx

        def compute() -> tuple[Inference, list[PlanTarget]]:
            inf = infer_sequence(
                shown_sequence=interaction.sequence,
                shown=interaction.trajectory,
                corrected=corrected,
                ctx=ctx,
                robot=robot,
                reread_rejected=self.reread_rejected,
            )
            pairs = self.plan_targets(
                inf,
                interaction,
                corrected,
                planner,
                scoped=self.scope_features,
                replan=self.replan,
                deform=self.deform,
            )
            return inf, pairs

        key = _reading_key(interaction, corrected, planner, robot, switches)
        if key is None:
            return compute()
        inf, pairs = _READINGS.get_or_compute(key, ctx, compute)
        return inf, list(pairs)

    def _passes(self, dec: Decomposition, module: str) -> bool:
        """Whether ``module`` has a target that may be learned from (the check, or the network)."""
        if module not in dec.consistent:
            return False
        if dec.consistent[module]:
            return True
        return (
            self.network_gate
            and self.mode != "heuristic"
            and module in self.gate_modules
            and dec.learned[module] > NETWORK_GATE
            and (
                module != "lang"
                or not self.gate_lang_readings
                or dec.lang_read
                or not _retargets_only(dec.inference)
            )
        )

    def _weight(self, dec: Decomposition, module: str) -> float:
        """Module responsibility before the consistency gate: heuristic, learned or their mean."""
        h, p = dec.heuristic[module], dec.learned[module]
        return float(
            h if self.mode == "heuristic" else p if self.mode == "learned" else 0.5 * (h + p)
        )

    @staticmethod
    def plan_targets(
        inf: Inference,
        interaction,
        corrected: Trajectory,
        planner=None,
        *,
        scoped: bool = True,
        replan: bool = True,
        deform: bool = True,
    ) -> list[PlanTarget]:
        """φ_plan: the planner's own version of each same-target segment the user changed.

        The corrected segment itself is a person's rough edit (drags leave kinks a planner
        would never produce). Its image in the planner's output space is whichever is
        closest to it (:func:`segment_distance`): the segment re-planned with OMPL through
        the correction (``planner.replan_through``, PlanIt's waypoint re-planning), the chosen
        candidate driven along it (``planner.deform_through``, for drags too small to re-plan;
        both skipped when ``planner`` is None) or the closest candidate already generated. A
        target is kept only if it is closer to the correction than the chosen candidate. With
        ``scoped``, each target carries the features its edit speaks to (:func:`edit_scope`).
        """
        shown: Trajectory = interaction.trajectory
        segments = interaction.plan.segments
        out: list[PlanTarget] = []
        for i, j in inf.stop_pairs:
            if (
                i >= len(segments)
                or i >= len(inf.same_target)
                or not inf.same_target[i]
                or j >= corrected.num_segments
            ):
                continue
            target = corrected.segment(j)
            if segment_distance(shown.segment(i), target) <= MIN_SEGMENT_CHANGE:
                continue
            seg = segments[i]
            d_chosen = segment_distance(seg.candidates[seg.chosen], target)
            stop_moved, path_moved = edit_kind(shown.segment(i), target)
            mask = (
                edit_scope(stop_moved=stop_moved, path_moved=path_moved)
                if scoped
                else torch.ones(NUM_FEATURES, dtype=torch.bool)
            )
            best: tuple[float, PlanTarget] | None = None
            pool_q, pool_f, pool_reached = candidate_pool(seg)
            reached = torch.nonzero(pool_reached).flatten()
            if len(reached):
                d_pool = segment_distances(pool_q[reached], target)
                c = int(reached[int(torch.argmin(d_pool))])  # the first of equally close ones
                best = (float(d_pool.min()), PlanTarget(i, j, pool_q[c], pool_f[c], "pool", mask))
            for source, method, wanted in (
                ("replanned", "replan_through", replan),
                ("deformed", "deform_through", deform),
            ):
                if not wanted or planner is None or not hasattr(planner, method):
                    continue
                rc = getattr(planner, method)(interaction.plan, i, target, interaction.ctx)
                if rc is not None and rc.reached:
                    d = segment_distance(rc.q, target)
                    if best is None or d < best[0]:
                        best = (d, PlanTarget(i, j, rc.q, rc.features, source, mask))
            if best is None or best[0] >= d_chosen - 1e-6:
                continue
            # A target that differs only outside its scope teaches nothing: not a planning pair.
            if bool((best[1].feature_difference(seg.features[seg.chosen]).abs() > 1e-9).any()):
                out.append(best[1])
        return out

    def _plan_consistent(
        self, dec: Decomposition, interaction, corrected: Trajectory, planner, step: float
    ) -> bool:
        """Does the tentative θ' keep (or bring) the chosen segments at least as close to ȳ's?

        Re-ranks each corrected segment's candidates (everything generated, plus the target)
        under θ' = θ + step·Σ(ψ(chosen) − ψ(target)).
        """
        segments = interaction.plan.segments
        with torch.no_grad():
            delta = torch.zeros_like(planner.cost.theta)
            for t in dec.plan_pairs:
                seg = segments[t.segment]
                delta -= t.feature_difference(seg.features[seg.chosen]).to(delta.dtype)
            theta_new = planner.cost.theta.detach() + step * delta
            project = getattr(planner.cost, "projected", None)
            if callable(project) and callable(getattr(planner, "project_parameters_", None)):
                theta_new = project(
                    theta_new
                )  # as the update will (``learning.update.apply_delta``)
            d_before = d_after = 0.0
            for t in dec.plan_pairs:
                seg = segments[t.segment]
                pool_q, pool_f, pool_reached = candidate_pool(seg)
                qs = torch.cat([pool_q, t.q[None].to(pool_q.dtype)])
                fs = torch.cat([pool_f, t.features[None].to(pool_f.dtype)])
                ok = torch.cat([pool_reached, torch.ones(1, dtype=torch.bool)])
                costs = (fs * theta_new.to(fs.dtype)).sum(-1) + 1e6 * (~ok).to(fs.dtype)
                target = corrected.segment(t.corrected)
                d_before += segment_distance(seg.candidates[seg.chosen], target)
                d_after += segment_distance(qs[int(torch.argmin(costs))], target)
        dec.distances["plan_before"] = d_before
        dec.distances["plan_after"] = d_after
        return bool(d_after <= d_before + 1e-9)

    # ---------------------------------------------------------------- state
    def state_dict(self) -> dict:
        """The network's parameters and optimiser state."""
        return {"network": self.network.state_dict()}

    def load_state_dict(self, state: dict) -> None:
        """Restore from :meth:`state_dict`."""
        self.network.load_state_dict(state["network"])
