"""The training loop: interactions over the train split, evaluation, logging, checkpoints, resume.

The schedule (which training instruction comes at each step) is fixed by the seed at
the start; each interaction's user randomness is drawn from ``rng(seed, step)``; OMPL
and IK are seeded per solve. So a run resumed from a checkpoint ends exactly where an
uninterrupted run ends.
"""

from __future__ import annotations

import json
import math
import time
from collections.abc import Callable
from dataclasses import dataclass, field
from pathlib import Path

import numpy as np
import torch

from coactive_torch.data.ambiguity import is_ambiguous
from coactive_torch.data.dataset import Dataset
from coactive_torch.feedback.base import Query, SimulatedUser
from coactive_torch.feedback.hidden_utility import HiddenUtility
from coactive_torch.feedback.types import Correction
from coactive_torch.learning.checkpoint import load_checkpoint, restore, save_checkpoint
from coactive_torch.learning.evaluate import evaluate
from coactive_torch.learning.fault import Fault, fault_of
from coactive_torch.learning.learner import CoactiveLearner, UpdateReport
from coactive_torch.learning.logger import Logger
from coactive_torch.learning.oracle import Oracle
from coactive_torch.learning.update import parameter_norm
from coactive_torch.metrics.attribution import AttributionTally, blamed
from coactive_torch.metrics.regret import RegretTracker
from coactive_torch.planning.cost.features import FEATURE_NAMES
from coactive_torch.planning.planner import (
    trajectories_features,
    trajectory_cost_gradient,
    trajectory_features,
)


@dataclass
class LoopConfig:
    """How long and how often.

    Attributes:
        passes: Interactions per training instruction (the paper: about 5 corrections each).
        eval_every: Evaluate on the test split every this many interactions (0 = only at the end).
        checkpoint_every: Save a checkpoint every this many interactions (0 = only at the end).
        image_every: Log a before/after picture every this many corrections (0 = never).
        train_limit: Use only the first N training instructions (None = all).
        test_limit: Evaluate on only the first N test instructions (None = all).
        progress: Show a progress bar on stderr.
        stop_after: Stop after this many interactions (simulates an interruption; None = run to the
            end).
    """

    passes: int = 5
    eval_every: int = 60
    checkpoint_every: int = 60
    image_every: int = 30
    train_limit: int | None = None
    test_limit: int | None = None
    progress: bool = True
    stop_after: int | None = None


@dataclass
class LoopState:
    """What advances during training (saved in checkpoints).

    Attributes:
        step: Interactions done.
        corrections: Feedback events that carried information (not ``None``).
        history: One record per evaluation: step, corrections, metrics.
        regret: Running REG_T.
        blame: Counts of corrections each module was updated from.
        agreement: Network predictions that matched the consistency outcome / outcomes seen.
        attribution: Per correction, the modules at fault (``learning.fault``, known to the
            harness only) against the ones F blamed (``metrics.attribution``).
        attribution_ambiguous: The same, over the corrections made on instructions tagged
            ``ambiguous`` only (``data.ambiguity``: a close twin of the object acted on).
    """

    step: int = 0
    corrections: int = 0
    history: list[dict] = field(default_factory=list)
    regret: RegretTracker = field(default_factory=RegretTracker)
    blame: dict[str, int] = field(default_factory=lambda: {"lang": 0, "plan": 0, "decomposed": 0})
    agreement: list[int] = field(default_factory=lambda: [0, 0])
    attribution: AttributionTally = field(default_factory=AttributionTally)
    attribution_ambiguous: AttributionTally = field(default_factory=AttributionTally)

    def tally_attribution(self, fault: str, blame: str, ambiguous: bool) -> bool:
        """Count one decomposed correction; returns whether F blamed rightly.

        Args:
            fault: The modules at fault (``learning.fault``: ``lang``, ``plan``, ``both``,
                ``neither``).
            blame: The modules F blamed (``metrics.attribution.blamed``).
            ambiguous: The correction was made on an instruction tagged ``ambiguous``; it is
                then counted in :attr:`attribution_ambiguous` too.
        """
        right = self.attribution.add(fault, blame)
        if ambiguous:
            self.attribution_ambiguous.add(fault, blame)
        return right

    def state_dict(self) -> dict:
        """The loop's progress as a checkpointable dict."""
        return {
            "step": self.step,
            "corrections": self.corrections,
            "history": json.dumps(self.history),
            "regret": self.regret.state_dict(),
            "blame": dict(self.blame),
            "agreement": list(self.agreement),
            "attribution": self.attribution.state_dict(),
            "attribution_ambiguous": self.attribution_ambiguous.state_dict(),
        }

    def load_state_dict(self, s: dict) -> None:
        """Restore the progress saved by :meth:`state_dict`."""
        self.step = int(s["step"])
        self.corrections = int(s["corrections"])
        self.history = json.loads(s["history"])
        self.regret.load_state_dict(s["regret"])
        self.blame = {k: int(v) for k, v in s["blame"].items()}
        self.agreement = [int(v) for v in s["agreement"]]
        self.attribution.load_state_dict(s["attribution"])
        # A checkpoint from before the ambiguous tally was trained on data without the tag
        # (files carrying an unknown tag do not load), so its tally is rightly empty.
        self.attribution_ambiguous = AttributionTally()
        if "attribution_ambiguous" in s:
            self.attribution_ambiguous.load_state_dict(s["attribution_ambiguous"])


def schedule(num_instructions: int, passes: int, seed: int) -> list[int]:
    """The order of training instructions: ``passes`` shuffled passes over the split."""
    rng = np.random.default_rng([seed, 7919])
    return [int(i) for _ in range(passes) for i in rng.permutation(num_instructions)]


def correction_image(ctx, shown, corrected) -> np.ndarray:
    """(H, W, 3) uint8 top-down picture: the shown trajectory and the user's correction."""
    import matplotlib.pyplot as plt

    from coactive_torch.world.render import draw_path, draw_scene, figure_for

    fig, ax = figure_for(ctx.scene, width=5.0)
    draw_scene(ax, ctx.scene, labels=True, robot_start=True)
    for traj, colour, label in (
        (shown, "#d62728", "shown y_N"),
        (corrected, "#2ca02c", "corrected ȳ_N"),
    ):
        xy = traj.q[:, 0:2].detach().numpy()
        draw_path(ax, xy, color=colour, label=label, markers=xy[list(traj.keyframes)])
    ax.legend(loc="upper right", fontsize=6)
    fig.tight_layout()
    fig.canvas.draw()
    img = np.asarray(fig.canvas.buffer_rgba())[..., :3].copy()
    plt.close(fig)
    return img


class Trainer:
    """Runs the co-active training loop.

    Args:
        learner: The learner (modules + attributor).
        user: The simulated user giving feedback.
        dataset: Scenes and instructions.
        theta_star: (F,) the user's hidden path weights.
        oracle: Computes y* and the hidden-utility rankings.
        config: Loop settings.
        seed: The run's seed.
        logger: Where scalars and images go.
        checkpoint_dir: Where checkpoints go.
        meta: Extra metadata saved beside each checkpoint (resolved config, names).
        on_eval: Called with each evaluation record (for progress reporting).
    """

    def __init__(
        self,
        *,
        learner: CoactiveLearner,
        user: SimulatedUser,
        dataset: Dataset,
        theta_star: torch.Tensor,
        oracle: Oracle,
        config: LoopConfig,
        seed: int,
        logger: Logger,
        checkpoint_dir: str | Path,
        meta: dict | None = None,
        on_eval: Callable[[dict], None] | None = None,
    ) -> None:
        self.learner = learner
        self.user = user
        self.dataset = dataset
        self.theta_star = theta_star
        self.oracle = oracle
        self.config = config
        self.seed = seed
        self.logger = logger
        self.checkpoint_dir = Path(checkpoint_dir)
        self.meta = meta or {}
        self.on_eval = on_eval
        self.state = LoopState()
        self.train = (
            dataset.train[: config.train_limit] if config.train_limit else list(dataset.train)
        )
        self.test = dataset.test[: config.test_limit] if config.test_limit else list(dataset.test)
        if not self.train:
            raise ValueError(
                "no training instructions (check data.train_limit and the instruction files)"
            )
        self.order = schedule(len(self.train), config.passes, seed)
        self.last_checkpoint: Path | None = None
        self._utilities: dict[tuple[str, int], HiddenUtility] = {}

    # ------------------------------------------------------------ helpers
    def utility_for(self, ins, ctx) -> HiddenUtility:
        # One per instruction for the whole run: its memo of segment features then serves
        # every later pass (the optimum and unchanged segments are scored once).
        """The hidden utility of the simulated user for ``ins`` in ``ctx`` (cached)."""
        key = (ins.id, id(ctx))
        if key not in self._utilities:
            self._utilities[key] = HiddenUtility(
                ins,
                ctx,
                self.theta_star,
                trajectory_features,
                self.learner.robot,
                gradient=trajectory_cost_gradient,
                features_many=trajectories_features,
            )
        return self._utilities[key]

    def evaluate(self) -> dict:
        """Evaluate on the test split, record and log the metrics; returns the record."""
        with self.learner.evaluation():
            metrics = evaluate(self.learner, self.dataset, self.test, self.oracle)
        rec = {"step": self.state.step, "corrections": self.state.corrections, **metrics}
        self.state.history.append(rec)
        # F's confusion so far (the harness's fault labels against its blame), beside the curves.
        self.logger.text(
            "attribution/confusion", self.state.attribution.markdown(), self.state.step
        )
        self.logger.text(
            "attribution/confusion_ambiguous",
            self.state.attribution_ambiguous.markdown(),
            self.state.step,
        )
        for k, v in metrics.items():
            if k != "n" and math.isfinite(v):
                self.logger.scalar(f"test/{k}", v, self.state.step)
        self.logger.scalar("test/corrections", self.state.corrections, self.state.step)
        if self.on_eval:
            self.on_eval(rec)
        return rec

    def checkpoint(self, metrics: dict | None = None) -> Path:
        """Save a checkpoint of the learner and the loop; returns its path."""
        state = {"learner": self.learner.state_dict(), "loop": self.state.state_dict()}
        meta = {
            **self.meta,
            "dataset_fingerprint": self.dataset.fingerprint(),
            "seed": self.seed,
            "metrics": metrics or (self.state.history[-1] if self.state.history else {}),
            "saved_at": time.strftime("%Y-%m-%dT%H:%M:%S"),
        }
        self.last_checkpoint = save_checkpoint(self.checkpoint_dir, self.state.step, state, meta)
        # The curves reach at least as far as the checkpoint a resume starts from.
        self.logger.flush()
        return self.last_checkpoint

    def resume(self, path: str | Path) -> None:
        """Continue from a checkpoint (its data fingerprint must match)."""
        from coactive_torch.errors import CheckpointError

        ck = load_checkpoint(path)
        fp = self.dataset.fingerprint()
        if ck.meta.get("dataset_fingerprint") != fp:
            raise CheckpointError(
                f"{ck.path}: saved for a different dataset (fingerprint "
                f"{str(ck.meta.get('dataset_fingerprint'))[:12]}… ≠ {fp[:12]}…)"
            )
        # A part that does not fit is a CheckpointError naming it, not a traceback.
        restore(ck, "learner", self.learner.load_state_dict)
        restore(ck, "loop", self.state.load_state_dict)
        self.last_checkpoint = ck.path

    def _log_update(self, report: UpdateReport, fault: Fault | None, ambiguous: bool) -> None:
        """Log F's weights and blame; tally its attribution (``ambiguous``: on a tagged item)."""
        s = self.state.step
        for m, w in report.weights.items():
            self.logger.scalar(f"attribution/weight_{m}", w, s)
        dec = report.decomposition
        if dec is not None:
            self.state.blame["decomposed"] += 1
            for m in ("lang", "plan"):
                if dec.weights.get(m, 0.0) > 0:
                    self.state.blame[m] += 1
                if m in dec.consistent:
                    self.state.agreement[1] += 1
                    self.state.agreement[0] += int((dec.learned[m] > 0.5) == dec.consistent[m])
            n = max(self.state.blame["decomposed"], 1)
            self.logger.scalar("attribution/blame_lang_rate", self.state.blame["lang"] / n, s)
            self.logger.scalar("attribution/blame_plan_rate", self.state.blame["plan"] / n, s)
            if self.state.agreement[1]:
                self.logger.scalar(
                    "attribution/network_agreement",
                    self.state.agreement[0] / self.state.agreement[1],
                    s,
                )
            self.logger.scalar("attribution/network_loss", dec.network_loss, s)
            for k, v in dec.learned.items():
                self.logger.scalar(f"attribution/learned_{k}", v, s)
            assert fault is not None, "a decomposition without a correction"
            right = self.state.tally_attribution(fault.label, blamed(dec.weights), ambiguous)
            self.logger.scalar("attribution/right", float(right), s)
            self.logger.scalar("attribution/accuracy", self.state.attribution.accuracy, s)
            if ambiguous:
                self.logger.scalar(
                    "attribution/accuracy_ambiguous", self.state.attribution_ambiguous.accuracy, s
                )
        self._log_theta(s)

    def _log_theta(self, step: int) -> None:
        """θ norms, and θ_plan weight by weight (``theta_plan/<feature>``).

        Reads only, no state changes.
        """
        self.logger.scalar("theta/lang_norm", parameter_norm(self.learner.grounder), step)
        self.logger.scalar("theta/plan_norm", parameter_norm(self.learner.planner), step)
        # A planner without a PlanCost-like θ over FEATURE_NAMES logs no per-feature curves.
        theta = getattr(getattr(self.learner.planner, "cost", None), "theta", None)
        if isinstance(theta, torch.Tensor) and theta.numel() == len(FEATURE_NAMES):
            for name, w in zip(FEATURE_NAMES, theta.detach().reshape(-1).tolist(), strict=True):
                self.logger.scalar(f"theta_plan/{name}", w, step)

    # --------------------------------------------------------------- run
    def run(self) -> dict:
        """Train to the end of the schedule (or ``stop_after``); returns the final test metrics."""
        cfg = self.config
        total = len(self.order)
        if self.state.step == 0 and not self.state.history:
            self.evaluate()
        bar = None
        if cfg.progress:
            from tqdm import tqdm

            bar = tqdm(
                total=total,
                initial=self.state.step,
                desc="interactions",
                unit="it",
                dynamic_ncols=True,
            )
        try:
            while self.state.step < total:
                if cfg.stop_after is not None and self.state.step >= cfg.stop_after:
                    break
                self._interact(self.train[self.order[self.state.step]])
                self.state.step += 1
                if bar is not None:
                    bar.update(1)
                    if self.state.history:
                        h = self.state.history[-1]
                        bar.set_postfix(
                            ied=f"{h['ied']:.1f}",
                            end=f"{h['end_m']:.2f}",
                            corr=self.state.corrections,
                        )
                if (
                    cfg.eval_every
                    and self.state.step % cfg.eval_every == 0
                    and self.state.step < total
                ):
                    self.evaluate()
                if (
                    cfg.checkpoint_every
                    and self.state.step % cfg.checkpoint_every == 0
                    and self.state.step < total
                ):
                    self.checkpoint()
        finally:
            if bar is not None:
                bar.close()
        if self.state.step >= total:
            if self.learner.mode == "batch":
                self.learner.flush()
                self._log_theta(
                    self.state.step
                )  # the last partial batch moved θ after the last update's log
            if not self.state.history or self.state.history[-1]["step"] != self.state.step:
                self.evaluate()
        final = self.state.history[-1]
        self.checkpoint(final)
        self.logger.flush()
        return final

    def _interact(self, ins) -> None:
        ctx = self.dataset.context(ins.task.scene_id)
        inter = self.learner.act(ins.task, ctx)
        utility = self.utility_for(ins, ctx)
        optimal = self.oracle.optimal(ins, ctx)
        r = self.state.regret.add(utility(optimal), utility(inter.trajectory))
        self.logger.scalar("train/regret", self.state.regret.average, self.state.step)
        self.logger.scalar("train/instant_regret", r, self.state.step)
        query = Query(
            instruction=ins,
            ctx=ctx,
            shown=inter.trajectory,
            utility=utility,
            optimal=lambda: optimal,
            robot=self.learner.robot,
        )
        rng = np.random.default_rng([self.seed, self.state.step, 104729])
        feedback = self.user.respond(query, rng)
        if feedback is None:
            return
        self.state.corrections += 1
        # The answer key is read before the learner sees the feedback, and never handed to it;
        # only corrections are decomposed, so only they are labelled.
        fault = (
            fault_of(
                shown_sequence=inter.sequence,
                shown=inter.trajectory,
                optimal=optimal,
                utility=utility,
            )
            if isinstance(feedback, Correction)
            else None
        )
        report = self.learner.learn(inter, feedback)
        # The tag is the harness's too: read here, beside the fault label, never passed on.
        self._log_update(report, fault, is_ambiguous(ins))
        every = self.config.image_every
        if isinstance(feedback, Correction) and every and (self.state.corrections - 1) % every == 0:
            self.logger.image(
                "correction/before_after",
                correction_image(ctx, inter.trajectory, feedback.trajectory),
                self.state.step,
            )
