"""The co-active user: hands back the shown trajectory, slightly improved.

Shivaswamy & Joachims 2012.

The user looks at the shown trajectory, considers the single edits a person would make
in a top-down view (:mod:`.edits`) and returns the one that helps most under their
hidden utility — not the optimum:

* drag a stop part of the way (``informativeness``) toward where the step should have
  happened (wrong object, wrong spot, wrong side);
* add a stop the robot skipped, remove one it should not have made, or make a stop that
  did the wrong kind of thing do the right one (the hand put on the handle);
* drag one waypoint part of the way away from what they dislike about the path
  (down the gradient of their hidden path cost θ*·ψ).

Candidate edits that do not improve U* are discarded; if none does, the user is
satisfied and returns ``None``. The returned :class:`Correction` holds a trajectory and
nothing else.

The choice is made noise-free; a user with a :class:`~coactive_torch.feedback.pointing.Pointing`
hand then makes the chosen edit the way a person's mouse does (:mod:`.hand`): a drag short
and scattered, a click beside the goal, sometimes on a neighbouring part, sometimes followed
by a second edit. With exact pointing (the default) the edit lands where the annotated goal
is, as it always did.
"""

from __future__ import annotations

import dataclasses
from dataclasses import dataclass

import numpy as np
import torch

from coactive_torch.feedback.base import Query, SimulatedUser
from coactive_torch.feedback.edits import (
    delete_stop,
    drag_stop,
    drag_waypoint,
    insert_stop,
    replace_stop,
)
from coactive_torch.feedback.hand import Intent, carry_out, slip
from coactive_torch.feedback.placement import (
    WAYPOINT_CLEARANCE,
    base_free,
    free_base,
    path_free,
    stop_configs,
)
from coactive_torch.feedback.pointing import EXACT, Pointing, chance
from coactive_torch.feedback.types import Correction, Feedback
from coactive_torch.memo import OwnedMemo, caching_enabled, tensor_key
from coactive_torch.world.stops import ACTION_KIND, read_stops
from coactive_torch.world.trajectory import Trajectory

__all__ = ["STOP_TOLERANCE", "CoactiveUser", "Edit", "free_base", "stop_configs"]

STOP_TOLERANCE = {"stop": 0.25, "reach": 0.08}
"""A stop closer than this to its goal (m) is left alone: base stops / gripper stops."""
ANSWER_MEMO = 4096
"""Ranked answers remembered per process (cleared when full)."""
STOP_MEMO = 4096
"""Stops built at a step's exact goal remembered per process (cleared when full)."""

_ANSWERS = OwnedMemo(
    ANSWER_MEMO,
    name=f"{__name__}._ANSWERS",
    key="the user's class and settings, the hidden utility's content (instruction, scene "
    "context, robot, θ*, feature functions) and the shown trajectory's content",
)
"""A user's ranked edits, owned by the scene context.

Which edits a user considers and how they rank them is a function of the settings, U* and
the shown trajectory alone. Runs that differ only in what the learner does with a correction
(the attribution variants, the noise variants before their first adversarial answer) show
the same trajectories for long stretches: a sweep worker answers each once.
"""
_STOPS = OwnedMemo(
    STOP_MEMO,
    name=f"{__name__}._STOPS",
    key="the robot, the gold action, the goal, the configuration the stop starts from, the "
    "object's position, whether the hand holds something and the gripper column kept",
)
"""The waypoints of a stop built at a goal (IK), owned by the scene context."""


def _bits(x) -> tuple[str, bytes]:
    """A key equal for arrays of the same dtype and bytes (−0.0 and 0.0 differ, as in atan2)."""
    a = np.asarray(x)
    return a.dtype.str, a.tobytes()


@dataclass(frozen=True)
class Edit:
    """A candidate correction and what it is worth to the user.

    Attributes:
        kind: ``drag_stop``, ``insert_stop``, ``delete_stop``, ``replace_stop`` or
            ``drag_waypoint``.
        trajectory: The edited trajectory (the edit made exactly as meant).
        gain: U*(edited) − U*(shown).
        intent: What the edit means, for a noisy hand to make it (:mod:`.hand`).
    """

    kind: str
    trajectory: Trajectory
    gain: float
    intent: Intent | None = None


class CoactiveUser(SimulatedUser):
    """Returns a slightly better trajectory.

    Args:
        informativeness: Fraction (0, 1] of the way a drag goes toward what the user wants.
        waypoint_step: Largest waypoint drag (m) at informativeness 1.
        min_gain: Smallest improvement in U* worth the user's effort.
        pointing: How precisely the user's hand makes the edit (default: exactly).
    """

    name = "coactive"

    def __init__(
        self,
        *,
        informativeness: float = 0.8,
        waypoint_step: float = 0.6,
        min_gain: float = 0.05,
        pointing: Pointing = EXACT,
    ) -> None:
        if not 0.0 < informativeness <= 1.0:
            raise ValueError(f"informativeness must lie in (0, 1], got {informativeness}")
        self.informativeness = informativeness
        self.waypoint_step = waypoint_step
        self.min_gain = min_gain
        self.pointing = pointing

    def with_pointing(self, pointing: Pointing) -> CoactiveUser:
        """The same user with another hand (the ranking does not depend on the hand)."""
        return CoactiveUser(
            informativeness=self.informativeness,
            waypoint_step=self.waypoint_step,
            min_gain=self.min_gain,
            pointing=pointing,
        )

    # --------------------------------------------------------------- options
    def candidate_edits(self, query: Query, *, skip: tuple | None = None) -> list[Edit]:
        """Every single edit this user would consider, with its gain (unsorted).

        ``skip``: an :attr:`Intent.key`; edits of that part are neither built nor scored (the
        others, and their gains, are those of the full list: every candidate is scored alone).
        """
        u = query.utility
        shown = query.shown
        base_u = u(shown)
        stops = read_stops(shown.q, shown.keyframes, query.robot)
        al = u.alignment(shown)
        gold = query.instruction.gold
        considered: list[tuple[str, Trajectory, Intent]] = []

        def consider(kind: str, traj: Trajectory, intent: Intent) -> None:
            considered.append((kind, traj, intent))

        def skipped(key: tuple) -> bool:
            return skip is not None and key == skip

        free = base_free(query.ctx)

        def builder(action, prev, obj_xy, holding, keep_grip=None):
            # Builds the stop at a goal the person points at (exact, or where they clicked).
            def build(goal: tuple[float, ...]) -> torch.Tensor:
                cfgs = stop_configs(query.robot, action, goal, prev, obj_xy, holding, free)
                if keep_grip is not None:
                    # Keep the kind of stop it was: the hand is moved, what it does stays.
                    k, n = keep_grip, len(cfgs)
                    cfgs = cfgs.clone()
                    cfgs[:, 8] = shown.q[k - n + 1 : k + 1, 8][-n:]
                return cfgs

            return build

        def exact(build, action, prev, obj_xy, holding, goal, keep_grip=None) -> torch.Tensor:
            # ``build(goal)`` remembered by everything it reads (the gripper column it keeps
            # included); a stop that cannot be built raises again, unremembered.
            key = (
                id(query.robot),
                action,
                _bits(goal),
                tensor_key(prev),
                _bits(obj_xy),
                bool(holding),
                None
                if keep_grip is None
                else tensor_key(shown.q[max(keep_grip - 1, 0) : keep_grip + 1, 8]),
            )
            if not caching_enabled():
                return build(goal)
            # The next ranking (a later shown trajectory, the edited one a second edit is
            # chosen on, another run in the worker) mostly asks for the same stops again.
            found, value = _STOPS.get(key, query.ctx)
            if found and value[0] is query.robot:
                return value[1]
            cfgs = build(goal)
            _STOPS.put(key, query.ctx, (query.robot, cfgs))
            return cfgs

        def at_goal(kind, part, step, prev, obj_xy, holding) -> tuple[torch.Tensor, Intent]:
            # A stop the person adds or replaces to perform ``step``: exact at its goal, and the
            # intent a noisy hand carries out from the same builder.
            build = builder(step.action, prev, obj_xy, holding)
            cfgs = exact(build, step.action, prev, obj_xy, holding, step.goal)
            floor = ACTION_KIND[step.action.name] == "stop"
            aim = np.asarray(step.goal, dtype=float)
            return cfgs, Intent(kind, part, aim=aim, floor=floor, configs=build)

        # 1. Drag a stop toward where its step should happen (or, if it does the wrong kind
        #    of thing, put the hand where the step should happen). Dragging a hand moves the
        #    hand: the robot's base follows onto free floor from where the hand is reachable.
        for s_idx, g_idx in al.pairs:
            step, stop = gold[g_idx], stops[s_idx]
            if skipped(("stop", s_idx)):
                continue
            if stop.kind != ACTION_KIND[step.action.name]:
                prev_q = shown.q[shown.keyframes[s_idx - 1]] if s_idx > 0 else shown.q[0]
                holding = bool(stops[s_idx - 1].holding) if s_idx > 0 else False
                try:
                    obj_xy = query.ctx.scene.object(step.action.target).xy
                    prev = (
                        shown.q[shown.keyframes[s_idx]]
                        if ACTION_KIND[step.action.name] != "stop"
                        else prev_q
                    )
                    cfgs, intent = at_goal("replace_stop", s_idx, step, prev, obj_xy, holding)
                    consider("replace_stop", replace_stop(shown, s_idx, cfgs), intent)
                except (ValueError, KeyError):
                    pass
                continue
            goal = np.asarray(step.goal)
            point = stop.base[:2] if ACTION_KIND[step.action.name] == "stop" else stop.gripper
            tol = STOP_TOLERANCE["stop" if ACTION_KIND[step.action.name] == "stop" else "reach"]
            delta = goal[:2] - point[:2]
            if (
                float(np.linalg.norm(goal - point[: len(goal)])) <= tol
                or float(np.linalg.norm(delta)) <= 1e-3
            ):
                continue
            if ACTION_KIND[step.action.name] == "stop":
                # Part of the way; if that drops the robot inside furniture (the wrong side of
                # a bed or table), the user drops it where it belongs: the goal is free floor.
                for fraction in dict.fromkeys((self.informativeness, 1.0)):
                    moved = drag_stop(shown, s_idx, torch.as_tensor(fraction * delta))
                    end = moved.q[moved.keyframes[s_idx], 0:2]
                    if free(float(end[0]), float(end[1])):
                        consider(
                            "drag_stop",
                            moved,
                            Intent("drag_stop", s_idx, delta=np.asarray(fraction * delta)),
                        )
                        break
                continue
            target = point + self.informativeness * (goal - point)
            here = shown.q[shown.keyframes[s_idx]]
            try:
                obj_xy = query.ctx.scene.object(step.action.target).xy
                holding = stop.holding or stop.kind == "grasp"
                build = builder(
                    step.action, here, obj_xy, holding, keep_grip=shown.keyframes[s_idx]
                )
                cfgs = exact(
                    build,
                    step.action,
                    here,
                    obj_xy,
                    holding,
                    tuple(target),
                    keep_grip=shown.keyframes[s_idx],
                )
            except (ValueError, KeyError):
                continue
            consider(
                "drag_stop",
                replace_stop(shown, s_idx, cfgs),
                Intent(
                    "drag_hand",
                    s_idx,
                    delta=np.asarray(target - point, dtype=float),
                    aim=np.asarray(target, dtype=float),
                    floor=False,
                    configs=build,
                ),
            )
        # 2. Add a stop the robot skipped.
        matched_gold = dict((g, s) for s, g in al.pairs)
        for g_idx in al.missing:
            prev_stop = max((s for g, s in matched_gold.items() if g < g_idx), default=-1)
            if skipped(("insert", prev_stop)):
                continue
            prev_q = shown.q[shown.keyframes[prev_stop]] if prev_stop >= 0 else shown.q[0]
            step = gold[g_idx]
            holding = bool(stops[prev_stop].holding) if prev_stop >= 0 else False
            if ACTION_KIND[step.action.name] == "grasp":
                holding = False
            try:
                obj_xy = query.ctx.scene.object(step.action.target).xy
                cfgs, intent = at_goal("insert_stop", prev_stop, step, prev_q, obj_xy, holding)
                consider("insert_stop", insert_stop(shown, prev_stop, cfgs), intent)
            except (ValueError, KeyError):
                continue
        # 3. Remove a stop nobody asked for (the last one first: people undo from the end).
        for s_idx in reversed(al.extra):
            if not skipped(("stop", s_idx)):
                consider("delete_stop", delete_stop(shown, s_idx), Intent("delete_stop", s_idx))
        # 4. Drag the waypoint the path preference objects to most: a person drags until it
        #    looks better (a few lengths; the best that helps at all).
        drags = [] if skipped(("waypoint",)) else self._waypoint_drags(query)
        # Every candidate scored at once: their new segments are one batch of features.
        scored = [t for _, t, _ in considered] + [t for t, _ in drags]
        gains = [v - base_u for v in u.values(scored)]
        out = [
            Edit(kind, traj, g, intent)
            for (kind, traj, intent), g in zip(considered, gains, strict=False)
        ]
        best, best_gain = None, 0.0
        for drag, gain in zip(drags, gains[len(considered) :], strict=True):
            if gain > best_gain:
                best, best_gain = drag, gain
        if best is not None:
            out.append(Edit("drag_waypoint", best[0], best_gain, best[1]))
        return out

    def _waypoint_drags(self, query: Query) -> list[tuple[Trajectory, Intent]]:
        """The shown trajectory with its most objectionable inner waypoint dragged downhill.

        The waypoint moves down the path-cost gradient by a few lengths (those that stay on free
        floor).
        """
        shown = query.shown
        inner = [i for i in range(1, shown.num_waypoints) if i not in shown.keyframes]
        if not inner:
            return []
        g_xy = query.utility.path_cost_gradient(shown)
        norms = g_xy.norm(dim=-1)
        mask = torch.zeros_like(norms, dtype=torch.bool)
        mask[inner] = True
        norms = torch.where(mask, norms, torch.zeros_like(norms))
        t = int(norms.argmax())
        if float(norms[t]) < 1e-6:
            return []
        direction = -g_xy[t] / norms[t]
        out = []
        for frac in (1.0, 0.5, 0.25):
            step = frac * self.informativeness * self.waypoint_step
            delta = (direction * step).to(shown.q.dtype)
            cand = drag_waypoint(shown, t, delta)
            if query.ctx.grid.is_free(float(cand.q[t, 0]), float(cand.q[t, 1]), WAYPOINT_CLEARANCE):
                out.append(
                    (cand, Intent("drag_waypoint", t, delta=delta.detach().double().numpy()))
                )
        return out

    def ranked_edits(self, query: Query, *, skip: tuple | None = None) -> tuple[Edit, ...]:
        """The edits worth making (gain > ``min_gain``), best first; ties keep their order.

        ``skip``: a part whose edits are left out (see :meth:`candidate_edits`).
        """
        edits = [e for e in self.candidate_edits(query, skip=skip) if e.gain > self.min_gain]
        return tuple(sorted(edits, key=lambda e: -e.gain))

    # --------------------------------------------------------------- answer
    def respond(self, query: Query, rng: np.random.Generator) -> Feedback:
        """Return the improved trajectory.

        Which edit is best is a function of the settings, the hidden utility and the shown
        trajectory alone, and a learner often shows the same trajectory again on a later
        pass (or another run of the worker did): the ranked edits are remembered by their
        content (:data:`_ANSWERS`). The hand's noise is drawn from ``rng`` afterwards,
        outside the memo, so the answer is the same with or without it; exact pointing
        draws nothing.
        """
        key = (
            type(self),
            self.informativeness,
            self.waypoint_step,
            self.min_gain,
            query.utility.content_key(),
            id(query.robot),
            query.shown.content_key(),
        )
        found, value = _ANSWERS.get(key, query.ctx)
        if found and value[0] is query.robot and value[1] is query.utility.robot:
            ranked, exact = value[2]
        else:
            ranked, exact = self._ranked_answer(query)
            _ANSWERS.put(key, query.ctx, (query.robot, query.utility.robot, (ranked, exact)))
        if self.pointing.exact or not ranked:
            return exact
        return Correction(trajectory=self._by_hand(query, ranked, rng).detach())

    def _ranked_answer(self, query: Query) -> tuple[tuple[Edit, ...], Feedback]:
        ranked = self.ranked_edits(query)
        if not ranked:
            return ranked, None
        return ranked, Correction(trajectory=ranked[0].trajectory.detach())

    def _by_hand(self, query: Query, ranked: tuple[Edit, ...], rng: np.random.Generator):
        """The best edit as the user's hand makes it, perhaps on the wrong part, perhaps two.

        Draws, in order: whether the press slips (and to which neighbour), the first edit's
        noise, whether a second edit follows, the second edit's noise.
        """
        p = self.pointing
        shown = query.shown
        free_base_fn, free_path = base_free(query.ctx), path_free(query.ctx)

        first = ranked[0].intent
        assert first is not None
        part = slip(first, shown, rng) if chance(p.wrong_part, rng) else first.part
        edited = carry_out(
            first,
            shown,
            part=part,
            pointing=p,
            rng=rng,
            free_base=free_base_fn,
            free_path=free_path,
        )
        if not chance(p.second_edit, rng):
            return edited
        # The person looks again and fixes the next thing: the best edit of what they now
        # see, on another part than the one they just edited (noise-free choice; not stored
        # in the answer memo, which would only fill with one-off noisy trajectories).
        again = dataclasses.replace(query, shown=edited)
        done = first.touched(part)
        # Edits of the part just edited are not even built: the best of the rest is the same.
        nxt = next(
            (
                e
                for e in self.ranked_edits(again, skip=done)
                if e.intent is not None and e.intent.key != done
            ),
            None,
        )
        if nxt is None:
            return edited
        return carry_out(
            nxt.intent,
            edited,
            part=nxt.intent.part,
            pointing=p,
            rng=rng,
            free_base=free_base_fn,
            free_path=free_path,
        )
