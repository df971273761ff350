"""Settings of candidate generation and ranking (none of them is learned)."""

from __future__ import annotations

from dataclasses import asdict, dataclass


@dataclass(frozen=True)
class PlannerConfig:
    """How many candidates, from which OMPL planners, in what waypoint layout.

    A segment's waypoints are laid out in fixed phases so candidates batch as
    ``(K, T_seg, 9)``: the start, ``n_retract`` steps tucking the arm, ``n_base`` steps
    of base motion, ``n_reach`` steps reaching out, and one step at the stop where the
    gripper closes/opens or the wrist rolls. Phases a segment does not need hold still.

    Attributes:
        k: Candidates returned per segment (ranked top-k).
        candidates: Candidates generated per segment that moves the base.
        arm_candidates: Candidates generated per segment that only moves the arm.
        n_retract: Steps of the tuck phase.
        n_base: Steps of the base phase.
        n_reach: Steps of the reach phase.
        seed: Planner seed; every solve's OMPL seed derives from it.
        base_planners: (feasibility planner, asymptotically optimal planner) for base
            paths. Per goal option the generators go: a plain planner, a detour through
            a sampled via point, a "wide berth" demanding ``clearance`` more room from
            furniture and people, the other plain planner, more detours (see
            ``generate.BASE_GENERATORS``).
        clearance: Extra clearance (m) of the wide-berth generator.
        detour: Longest detour, as a multiple of the straight-line distance.
        arm_planners: Planners for arm motions.
        base_iterations: Iteration budget of a base solve (RRTConnect).
        ao_iterations: Iteration budget of an asymptotically optimal solve (BIT* stops at
            its first solution, found best-first; RRT* once within ``cost_slack`` of the
            straight line).
        arm_iterations: Iteration budget of an arm solve (successful ones need < 25).
        resolution: Base motion-check step (m); the footprint radius keeps 5 cm over the drum.
        arm_resolution: Arm motion-check step (rad); motions keep ``validity.arm.ARM_MARGIN``
            between checks and the resampled waypoints are re-checked exactly.
        time_cap: Wall-clock cap (s) of any single solve: a safety net far above every
            iteration budget (solves end on their budget, which keeps them reproducible;
            the slowest solves of a study take about 0.15 s). A solve the cap stops would
            depend on the machine's speed, so it logs a warning.
    """

    k: int = 5
    candidates: int = 6
    arm_candidates: int = 5
    n_retract: int = 5
    n_base: int = 20
    n_reach: int = 6
    seed: int = 0
    base_planners: tuple[str, str] = ("RRTConnect", "BITstar")
    clearance: float = 0.25
    detour: float = 1.6
    arm_planners: tuple[str, ...] = ("RRTConnect", "BITstar")
    base_iterations: int = 150
    ao_iterations: int = 100
    arm_iterations: int = 80
    resolution: float = 0.03
    arm_resolution: float = 0.1
    time_cap: float = 10.0

    def __post_init__(self) -> None:
        if self.k < 1 or self.candidates < 1 or self.arm_candidates < 1:
            raise ValueError("k, candidates and arm_candidates must be positive")
        if len(self.base_planners) != 2:
            raise ValueError(
                "base_planners must name a feasibility and an asymptotically optimal planner"
            )
        if min(self.n_retract, self.n_base, self.n_reach) < 1:
            raise ValueError("every phase needs at least one step")

    @property
    def waypoints(self) -> int:
        """T_seg: waypoints per segment, both ends included."""
        return 1 + self.n_retract + self.n_base + self.n_reach + 1

    @property
    def phase_slices(self) -> dict[str, slice]:
        """Waypoint index ranges of the phases (the start waypoint excluded)."""
        a = 1
        b = a + self.n_retract
        c = b + self.n_base
        d = c + self.n_reach
        return {
            "retract": slice(a, b),
            "base": slice(b, c),
            "reach": slice(c, d),
            "act": slice(d, d + 1),
        }

    def generation_key(self) -> tuple:
        """The settings candidate generation depends on (cache key part; ``k`` excluded)."""
        key = self.__dict__.get("_generation_key")
        if key is None:  # the config is frozen: build the key once (every candidate lookup asks)
            d = asdict(self)
            d.pop("k")
            key = tuple(
                sorted((k, v if not isinstance(v, list) else tuple(v)) for k, v in d.items())
            )
            object.__setattr__(self, "_generation_key", key)
        return key
