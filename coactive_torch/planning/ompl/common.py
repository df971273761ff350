"""What every OMPL solve shares: reproducible seeding, bounded termination, planner names.

Each solve is a pure function of its inputs and seed (docs/design.md, "Randomness"):
OMPL's global RNG is re-seeded right before the planner is built, and termination is
an *iteration* budget (deterministic) with a wall-clock cap only as a safety net, so a
solve can never hang. OMPL objects are created and dropped inside one function call
(nanobind reports leaked instances if they outlive it).
"""

from __future__ import annotations

import hashlib
import logging
import time
from collections.abc import Callable

from ompl import base as ob
from ompl import geometric as og
from ompl import util as ou

ou.setLogLevel(ou.LogLevel.LOG_WARN)
_log = logging.getLogger(__name__)

PLANNERS: dict[str, Callable[[ob.SpaceInformation], ob.Planner]] = {
    "RRTConnect": og.RRTConnect,
    "RRTstar": og.RRTstar,
    "InformedRRTstar": og.InformedRRTstar,
    "BITstar": og.BITstar,
}
"""OMPL planners a candidate may come from, by name."""

ASYMPTOTICALLY_OPTIMAL = frozenset({"RRTstar", "InformedRRTstar", "BITstar"})
"""Planners that keep improving a path-length objective until its threshold is met."""


def stable_seed(*parts: object) -> int:
    """A 31-bit seed from ``parts`` via SHA-256 (stable across processes, unlike ``hash``)."""
    h = hashlib.sha256("\x1f".join(str(p) for p in parts).encode()).digest()
    return int.from_bytes(h[:4], "little") & 0x7FFFFFFF or 1


def reseed(seed: int) -> None:
    """Restart OMPL's seed generator so the next planner built is reproducible.

    OMPL logs an error when the seed is set after first use; it is harmless, so the
    log is silenced around the call.
    """
    ou.setLogLevel(ou.LogLevel.LOG_NONE)
    ou.RNG.setSeed(int(seed))
    ou.setLogLevel(ou.LogLevel.LOG_WARN)


class Budget:
    """An iteration budget with a wall-clock safety cap, as an OMPL termination condition.

    Args:
        iterations: Number of termination-condition polls (≈ planner iterations) allowed.
        time_cap: Seconds after which the solve stops regardless (never a hang).
    """

    def __init__(self, iterations: int, time_cap: float) -> None:
        self.iterations = iterations
        self.time_cap = time_cap
        self.calls = 0
        self.timed_out = False
        self._t0 = time.perf_counter()

    def __call__(self) -> bool:
        """Count one iteration; True once the iteration or time budget is spent."""
        self.calls += 1
        if self.calls > self.iterations:
            return True
        if (
            self.time_cap > 0
            and (self.calls & 15) == 0
            and time.perf_counter() - self._t0 > self.time_cap
        ):
            self.timed_out = True
            return True
        return False

    def condition(self) -> ob.PlannerTerminationCondition:
        """The OMPL condition (keep ``self`` alive while it is in use)."""
        self._t0 = time.perf_counter()
        return ob.PlannerTerminationCondition(self)


def make_planner(
    name: str, si: ob.SpaceInformation, *, range_: float | None = None, first_solution: bool = False
) -> ob.Planner:
    """Build the named planner.

    Args:
        name: A key of :data:`PLANNERS`.
        si: The space information.
        range_: RRT-family extension length, where supported.
        first_solution: Make BIT* return as soon as it has a solution (it still searches
            its batches best-first, so the first solution is already a short one).
    """
    try:
        planner = PLANNERS[name](si)
    except KeyError:
        raise ValueError(f"unknown planner {name!r} (known: {', '.join(PLANNERS)})") from None
    if range_ is not None and hasattr(planner, "setRange"):
        planner.setRange(range_)
    if first_solution and hasattr(planner, "setStopOnSolnImprovement"):
        planner.setStopOnSolnImprovement(True)
    return planner


def solve_within_budget(
    ss: og.SimpleSetup,
    si: ob.SpaceInformation,
    planner: str,
    *,
    range_: float | None,
    cost_threshold: float,
    iterations: int,
    time_cap: float,
) -> Budget:
    """Give ``ss`` the named planner and solve within the budget.

    The planner stops at its first solution; an asymptotically optimal one also once the path is
    shorter than ``cost_threshold``.

    Returns the :class:`Budget` (its ``calls`` and ``timed_out`` say how the solve ended).
    """
    ss.setPlanner(make_planner(planner, si, range_=range_, first_solution=True))
    if planner in ASYMPTOTICALLY_OPTIMAL:
        obj = ob.PathLengthOptimizationObjective(si)
        obj.setCostThreshold(ob.Cost(cost_threshold))
        ss.setOptimizationObjective(obj)
    budget = Budget(iterations, time_cap)
    ss.solve(budget.condition())
    if budget.timed_out:
        # Every solve is meant to end on its iteration budget: one the clock stopped depends on
        # the machine's speed, so the run that used it is no longer a function of its seed alone.
        _log.warning(
            "an OMPL %s solve hit the %.1f s wall-clock cap after %d of %d iterations; results "
            "that use it depend on this machine's speed",
            planner,
            time_cap,
            budget.calls,
            iterations,
        )
    return budget
