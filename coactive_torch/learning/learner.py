"""The co-active learner: runs the module cascade and learns from whatever feedback comes back.

``act`` runs Algorithm 1's line 1 (x → y_lang → y_N); ``learn`` runs lines 3–8 for a
co-active correction (decomposition F, then one co-active update per module), and the
baselines' counterparts for boolean judgements and expert demonstrations. The learner
only ever receives a :class:`~coactive_torch.data.instructions.Task` and a
:mod:`~coactive_torch.feedback.types` value; gold labels exist only inside a
:class:`~coactive_torch.feedback.types.Demonstration` (the expert baseline).
"""

from __future__ import annotations

import contextlib
import weakref
from dataclasses import dataclass, field

import torch

from coactive_torch.attribution.attributor import Attributor, Decomposition
from coactive_torch.data.instructions import Task
from coactive_torch.feedback.types import Correction, Demonstration, Feedback, Judgement
from coactive_torch.learning.update import Delta, add_deltas, apply_delta, coactive_delta
from coactive_torch.world.context import SceneContext
from coactive_torch.world.domain import Action
from coactive_torch.world.robot import RobotModel
from coactive_torch.world.trajectory import Trajectory


@dataclass
class Interaction:
    """One pass through the cascade.

    Attributes:
        task: The instruction as received.
        ctx: Its scene.
        grounding: The language module's ranked k-best.
        plan: The planner's result for the best grounding.
    """

    task: Task
    ctx: SceneContext
    grounding: object
    plan: object

    @property
    def sequence(self) -> tuple[Action, ...]:
        """y_lang."""
        return tuple(self.grounding.best.sequence)

    @property
    def trajectory(self) -> Trajectory:
        """y_N, what the user is shown."""
        return self.plan.trajectory

    @property
    def parse_margin(self) -> float:
        """Score gap between the two best groundings."""
        return float(self.grounding.margin)


@dataclass
class UpdateReport:
    """What one call to :meth:`CoactiveLearner.learn` did.

    Attributes:
        kind: ``none``, ``correction``, ``judgement`` or ``demonstration``.
        weights: Module → update weight used (0 = not updated).
        step_norms: Module → ‖η·w·Δθ‖ applied now (batch mode: 0 until the batch is applied).
        decomposition: F's output for a correction.
        applied: Whether parameters changed in this call.
    """

    kind: str
    weights: dict[str, float] = field(default_factory=dict)
    step_norms: dict[str, float] = field(default_factory=dict)
    decomposition: Decomposition | None = None
    applied: bool = False


LANG_TARGETS = ("literal", "completion")
"""The ways a correction's inferred sequence becomes the language target."""


class CoactiveLearner:
    """Language grounder + trajectory planner + attributor, updated from feedback.

    Args:
        grounder: The language module (θ_lang).
        planner: The planning module (θ_plan).
        attributor: Credit assignment for corrections.
        robot: Kinematics.
        lr_lang: η for θ_lang.
        lr_plan: η for θ_plan.
        update_lang: Whether θ_lang learns (off for the ``ablation_nolang`` study).
        update_plan: Whether θ_plan learns (off for ``ablation_noplan``).
        mode: ``online`` (update after each feedback) or ``batch`` (aggregate ``batch_size``).
        batch_size: Feedback events per batch update.
        boolean_weight: Weight of the pseudo-correction a boolean judgement yields.
        k: Groundings and candidates kept per query.
        average: Keep the running average of θ over feedback events (the averaged
            perceptron, Collins 2002; Freund & Schapire 1999) and evaluate with it
            (:meth:`evaluation`); interactions during training always use the current θ.
        lang_target: What a correction's language target ȳ_lang is. ``literal``: the
            sequence F inferred from the corrected trajectory. ``completion``: a correction
            shows how the robot should begin, not necessarily all it should do (one edit
            adds the first stops of a longer task), so ȳ_lang is the grounder's best
            reading that begins with the inferred sequence (:meth:`language_target`).
    """

    def __init__(
        self,
        *,
        grounder,
        planner,
        attributor: Attributor,
        robot: RobotModel,
        lr_lang: float = 1.0,
        lr_plan: float = 1.0,
        update_lang: bool = True,
        update_plan: bool = True,
        mode: str = "online",
        batch_size: int = 10,
        boolean_weight: float = 0.3,
        k: int = 5,
        average: bool = False,
        lang_target: str = "literal",
    ) -> None:
        if mode not in ("online", "batch"):
            raise ValueError(f"learning mode must be 'online' or 'batch', got {mode!r}")
        if lang_target not in LANG_TARGETS:
            raise ValueError(
                f"learning.lang_target must be one of {', '.join(LANG_TARGETS)}, "
                f"got {lang_target!r}"
            )
        self.lang_target = lang_target
        self.grounder = grounder
        self.planner = planner
        self.attributor = attributor
        self.robot = robot
        self.lr = {"lang": float(lr_lang), "plan": float(lr_plan)}
        self.enabled = {"lang": bool(update_lang), "plan": bool(update_plan)}
        self.mode = mode
        self.batch_size = int(batch_size)
        self.boolean_weight = float(boolean_weight)
        self.k = int(k)
        self._pending: dict[str, Delta] = {"lang": {}, "plan": {}}
        self._pending_count = 0
        self.average = bool(average)
        self._avg: dict[str, torch.Tensor] = {}
        self._avg_count = 0
        # Per scene, segment feature rows by content (no-grad scoring of demonstrations).
        self._segment_rows: weakref.WeakKeyDictionary[SceneContext, dict] = (
            weakref.WeakKeyDictionary()
        )

    @property
    def modules(self) -> dict[str, torch.nn.Module]:
        """Module name → torch module."""
        return {"lang": self.grounder, "plan": self.planner}

    # ------------------------------------------------------------- averaging
    def _params(self) -> dict[str, torch.nn.Parameter]:
        return {
            f"{m}.{n}": p
            for m, mod in self.modules.items()
            for n, p in mod.named_parameters()
            if p.requires_grad
        }

    def _update_average(self) -> None:
        if not self.average:
            return
        self._avg_count += 1
        with torch.no_grad():
            for name, p in self._params().items():
                if name not in self._avg:
                    self._avg[name] = p.detach().clone()
                else:
                    self._avg[name] += (p.detach() - self._avg[name]) / self._avg_count

    @contextlib.contextmanager
    def evaluation(self):
        """Act with the averaged θ inside the block.

        No-op unless ``average`` and feedback was seen.
        """
        if not self.average or not self._avg:
            yield self
            return
        params = self._params()
        saved = {n: p.detach().clone() for n, p in params.items()}
        with torch.no_grad():
            for n, p in params.items():
                if n in self._avg:
                    p.copy_(self._avg[n])
        try:
            yield self
        finally:
            with torch.no_grad():
                for n, p in params.items():
                    p.copy_(saved[n])

    # ----------------------------------------------------------------- act
    def act(self, task: Task, ctx: SceneContext) -> Interaction:
        """Ground ``task`` and plan its best grounding."""
        grounding = self.grounder.ground(task, ctx, k=self.k)
        plan = self.planner.plan(grounding.best.sequence, ctx)
        return Interaction(task=task, ctx=ctx, grounding=grounding, plan=plan)

    # ---------------------------------------------------------- utilities
    def _lang_delta(
        self, interaction: Interaction, better: tuple[Action, ...], worse: tuple[Action, ...]
    ) -> Delta:
        g, task, ctx = self.grounder, interaction.task, interaction.ctx
        if hasattr(g, "utilities"):
            # One shared parse for both sequences (cheaper than two utility calls).
            both: dict[str, torch.Tensor] = {}

            def pair() -> torch.Tensor:
                if "u" not in both:
                    both["u"] = g.utilities(task, ctx, [better, worse])
                return both["u"]

            return coactive_delta(g, lambda: pair()[0], lambda: pair()[1])
        return coactive_delta(
            g, lambda: g.utility(task, ctx, better), lambda: g.utility(task, ctx, worse)
        )

    def language_target(
        self, interaction: Interaction, inferred: tuple[Action, ...]
    ) -> tuple[Action, ...]:
        """ȳ_lang for a correction whose trajectory decodes to ``inferred``.

        With ``lang_target=completion``: the grounder's best reading that begins with
        ``inferred`` — unless the person cut the shown plan short (``inferred`` is a strict
        prefix of it, or empty), which says the rest is unwanted; then ``inferred`` itself,
        as it is when no reading begins with it or the grounder cannot complete.
        This is training from partial annotations (Tsuboi et al., COLING 2008) with a max over
        the consistent completions in place of their sum; the literal partial sequence would
        reward readings that ignore the rest of the instruction.
        """
        shown = tuple(interaction.sequence)
        cut_short = len(inferred) < len(shown) and shown[: len(inferred)] == inferred
        complete = getattr(self.grounder, "completion", None)
        if self.lang_target != "completion" or cut_short or not callable(complete):
            return inferred
        best = complete(interaction.task, interaction.ctx, inferred)
        return inferred if best is None else tuple(best)

    def _plan_delta(self, psi_better: torch.Tensor, psi_worse: torch.Tensor) -> Delta:
        """Δθ_plan for feature sums ψ(ȳ) (F,) and ψ(y) (F,): autograd through U = −C(ψ; θ)."""
        cost = self.planner.cost
        return coactive_delta(
            self.planner, lambda: -cost(psi_better.detach()), lambda: -cost(psi_worse.detach())
        )

    def _stage(self, module: str, delta: Delta, weight: float, report: UpdateReport) -> None:
        report.weights[module] = report.weights.get(module, 0.0) + weight
        if not self.enabled[module] or weight <= 0.0 or not delta:
            return
        step = self.lr[module] * weight
        if self.mode == "online":
            report.step_norms[module] = report.step_norms.get(module, 0.0) + apply_delta(
                self.modules[module], delta, step
            )
            report.applied = True
        else:
            self._pending[module] = add_deltas(self._pending[module], delta, step)

    def _end_feedback(self, report: UpdateReport) -> None:
        if self.mode != "batch" or report.kind == "none":
            return
        self._pending_count += 1
        if self._pending_count >= self.batch_size:
            self.flush(report)

    def flush(self, report: UpdateReport | None = None) -> None:
        """Apply the aggregated batch update (batch mode), averaged over its feedback events."""
        n = max(self._pending_count, 1)
        for m, delta in self._pending.items():
            if delta:
                norm = apply_delta(self.modules[m], delta, 1.0 / n)
                if report is not None:
                    report.step_norms[m] = norm
                    report.applied = True
        self._pending = {"lang": {}, "plan": {}}
        self._pending_count = 0

    # --------------------------------------------------------------- learn
    def learn(self, interaction: Interaction, feedback: Feedback) -> UpdateReport:
        """Update from one piece of feedback on ``interaction``."""
        if feedback is None:
            return UpdateReport("none")
        if isinstance(feedback, Correction):
            report = self._learn_correction(interaction, feedback.trajectory)
        elif isinstance(feedback, Judgement):
            report = self._learn_judgement(interaction, feedback.good)
        elif isinstance(feedback, Demonstration):
            report = self._learn_demonstration(interaction, feedback)
        else:
            raise TypeError(f"unknown feedback type {type(feedback).__name__}")
        self._end_feedback(report)
        self._update_average()
        return report

    def _learn_correction(self, interaction: Interaction, corrected: Trajectory) -> UpdateReport:
        report = UpdateReport("correction")
        dec = self.attributor.decompose(
            interaction=interaction,
            corrected=corrected,
            planner=self.planner,
            robot=self.robot,
            plan_step=self.lr["plan"],
        )
        report.decomposition = dec
        if dec.lang_target is not None and dec.weights.get("lang", 0.0) > 0:
            self._stage(
                "lang",
                self._lang_delta(
                    interaction,
                    self.language_target(interaction, dec.lang_target),
                    interaction.sequence,
                ),
                dec.weights["lang"],
                report,
            )
        else:
            report.weights["lang"] = 0.0
        if dec.plan_pairs and dec.weights.get("plan", 0.0) > 0:
            segs = interaction.plan.segments
            worse = sum(segs[t.segment].features[segs[t.segment].chosen] for t in dec.plan_pairs)
            better = worse + sum(
                t.feature_difference(segs[t.segment].features[segs[t.segment].chosen])
                for t in dec.plan_pairs
            )
            self._stage("plan", self._plan_delta(better, worse), dec.weights["plan"], report)
        else:
            report.weights["plan"] = 0.0
        return report

    def _learn_judgement(self, interaction: Interaction, good: bool) -> UpdateReport:
        """Boolean feedback: a bad verdict pushes toward the runner-up outputs.

        A good verdict pushes away from them.
        """
        report = UpdateReport("judgement")
        w = self.boolean_weight
        cands = interaction.grounding.candidates
        if len(cands) > 1:
            other = tuple(cands[1].sequence)
            shown = interaction.sequence
            better, worse = (shown, other) if good else (other, shown)
            self._stage("lang", self._lang_delta(interaction, better, worse), w, report)
        segs = [s for s in interaction.plan.segments if len(s.costs) > 1]
        if segs:
            alt = torch.stack([s.features[(s.chosen + 1) % len(s.costs)] for s in segs]).sum(0)
            cur = torch.stack([s.features[s.chosen] for s in segs]).sum(0)
            better, worse = (cur, alt) if good else (alt, cur)
            self._stage("plan", self._plan_delta(better, worse), w, report)
        return report

    def _learn_demonstration(self, interaction: Interaction, demo: Demonstration) -> UpdateReport:
        """Expert feedback: module-wise optimal outputs, each module updated toward its own."""
        report = UpdateReport("demonstration")
        gold = tuple(demo.sequence)
        if gold != interaction.sequence:
            self._stage(
                "lang", self._lang_delta(interaction, gold, interaction.sequence), 1.0, report
            )
        # The planner is judged on the gold sequence (its own input), not on y_lang.
        own = self.planner.plan(gold, interaction.ctx).trajectory
        # y* comes back on every pass and the own plan often does: score each segment once.
        cache = self._segment_rows.setdefault(interaction.ctx, {})
        with torch.no_grad():
            psi_own = self.planner.segment_features(own, interaction.ctx, cache=cache).sum(0)
            psi_opt = self.planner.segment_features(
                demo.trajectory, interaction.ctx, cache=cache
            ).sum(0)
        self._stage("plan", self._plan_delta(psi_opt, psi_own), 1.0, report)
        return report

    # --------------------------------------------------------------- state
    def state_dict(self) -> dict:
        """Every learnable piece, as plain state dicts."""
        return {
            "grounder": self.grounder.state_dict(),
            "planner": self.planner.state_dict(),
            "attributor": self.attributor.state_dict(),
            "pending": {m: dict(d) for m, d in self._pending.items()},
            "pending_count": self._pending_count,
            "average": dict(self._avg),
            "average_count": self._avg_count,
        }

    def load_state_dict(self, state: dict) -> None:
        """Restore from :meth:`state_dict`."""
        self.grounder.load_state_dict(state["grounder"])
        self.planner.load_state_dict(state["planner"])
        self.attributor.load_state_dict(state["attributor"])
        self._pending = {m: dict(d) for m, d in state["pending"].items()}
        self._pending_count = int(state["pending_count"])
        self._avg = {n: t.clone() for n, t in state.get("average", {}).items()}
        self._avg_count = int(state.get("average_count", 0))
