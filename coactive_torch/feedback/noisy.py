"""Noise on top of any user: a fraction of answers replaced by adversarial or random corrections."""

from __future__ import annotations

from collections.abc import Mapping

import numpy as np
import torch

from coactive_torch.feedback.base import Query, SimulatedUser
from coactive_torch.feedback.edits import drag_stop, drag_waypoint
from coactive_torch.feedback.hand import Intent, carry_out
from coactive_torch.feedback.placement import base_free, path_free
from coactive_torch.feedback.pointing import EXACT, Pointing
from coactive_torch.feedback.random_user import random_edit
from coactive_torch.feedback.types import Correction, Demonstration, Feedback, Judgement
from coactive_torch.world.stops import read_stops
from coactive_torch.world.trajectory import Trajectory


def adversarial_choice(query: Query, *, step: float = 0.8) -> tuple[Trajectory, Intent] | None:
    """The single drag that lowers the hidden utility most, and what it means.

    Considers dragging each stop toward the nearest *other* object (misleading the
    learner about the target) and dragging the worst waypoint up the path-cost gradient.
    """
    shown = query.shown
    if shown.num_waypoints < 2:
        return None
    u = query.utility
    stops = read_stops(shown.q, shown.keyframes, query.robot)
    cands: list[tuple[Trajectory, Intent]] = []
    objs = query.ctx.scene.stop_objects
    for i, s in enumerate(stops):
        point = s.point[:2]
        others = sorted(objs, key=lambda o: float(np.linalg.norm(o.xy - point)))
        for o in others[1:3]:
            d = o.xy - point
            n = float(np.linalg.norm(d))
            if n > 1e-6:
                delta = torch.as_tensor(d / n * min(step, n), dtype=shown.q.dtype)
                cands.append(
                    (
                        drag_stop(shown, i, delta),
                        Intent("drag_stop", i, delta=delta.double().numpy()),
                    )
                )
    inner = [i for i in range(1, shown.num_waypoints) if i not in shown.keyframes]
    if inner:
        g_xy = u.path_cost_gradient(shown)
        t = max(inner, key=lambda i: float(g_xy[i].norm()))
        if float(g_xy[t].norm()) > 1e-9:
            delta = (g_xy[t] / g_xy[t].norm() * step).to(shown.q.dtype)
            cands.append(
                (
                    drag_waypoint(shown, t, delta),
                    Intent("drag_waypoint", t, delta=delta.double().numpy()),
                )
            )
    if not cands:
        return None
    values = u.values([t for t, _ in cands])  # scored together (one batch of new segments)
    return cands[min(range(len(cands)), key=values.__getitem__)]


def adversarial_edit(query: Query, *, step: float = 0.8) -> Trajectory | None:
    """The single drag that lowers the hidden utility most (made exactly)."""
    choice = adversarial_choice(query, step=step)
    return None if choice is None else choice[0]


class NoisyUser(SimulatedUser):
    """Wraps a user; with probability ``fraction`` answers with a harmful correction instead.

    A boolean user's noisy answer is the flipped verdict; an expert is never corrupted.

    Args:
        user: The honest user.
        fraction: Probability of a noisy answer per interaction (e.g. 0.10, 0.15).
        adversarial: Share of noisy answers that are adversarial (the rest are random edits).
        pointing: The hand that makes an adversarial drag (default: exactly as meant).
    """

    def __init__(
        self,
        user: SimulatedUser,
        *,
        fraction: float,
        adversarial: float = 1.0,
        pointing: Pointing = EXACT,
    ) -> None:
        if not 0.0 <= fraction <= 1.0 or not 0.0 <= adversarial <= 1.0:
            raise ValueError(
                f"fraction and adversarial must lie in [0, 1], got {fraction}, {adversarial}"
            )
        self.user = user
        self.fraction = fraction
        self.adversarial = adversarial
        self.pointing = pointing
        self.name = f"{user.name}+noise{int(round(fraction * 100))}"  # noqa: RUF046 - round() of a numpy<2 scalar is a float

    def with_pointing(self, pointing: Pointing) -> NoisyUser:
        """The same noise over the wrapped user with hand ``pointing``, whose drags it makes too."""
        return NoisyUser(
            self.user.with_pointing(pointing),
            fraction=self.fraction,
            adversarial=self.adversarial,
            pointing=pointing,
        )

    def respond(self, query: Query, rng: np.random.Generator) -> Feedback:
        """Answer as the wrapped user, or with a noisy answer ``fraction`` of the time."""
        honest = self.user.respond(query, rng)
        if rng.random() >= self.fraction or isinstance(honest, Demonstration):
            return honest  # an expert's demonstration is never corrupted
        if isinstance(honest, Judgement):
            return Judgement(good=not honest.good)
        if rng.random() < self.adversarial:
            bad = self._adversarial(query, rng)
        else:
            bad = random_edit(query.shown, rng) if query.shown.num_waypoints > 1 else None
        return Correction(trajectory=bad.detach()) if bad is not None else None

    def _adversarial(self, query: Query, rng: np.random.Generator) -> Trajectory | None:
        """The most harmful drag, made by this user's hand (exactly: no draw)."""
        if self.pointing.exact:
            return adversarial_edit(query)
        choice = adversarial_choice(query)
        if choice is None:
            return None
        _, intent = choice
        return carry_out(
            intent,
            query.shown,
            part=intent.part,
            pointing=self.pointing,
            rng=rng,
            free_base=base_free(query.ctx),
            free_path=path_free(query.ctx),
        )


def with_noise(*, user: SimulatedUser, noise: Mapping[str, float]) -> SimulatedUser:
    """``user``, wrapped in :class:`NoisyUser` if ``noise["fraction"]`` > 0.

    See ``conf/feedback/*.yaml``.

    Args:
        user: The simulated user.
        noise: ``fraction`` of answers replaced by noisy ones, of which ``adversarial`` are
            adversarial.
    """
    fraction = float(noise.get("fraction", 0.0))
    if fraction > 0:
        return NoisyUser(user, fraction=fraction, adversarial=float(noise.get("adversarial", 1.0)))
    return user
