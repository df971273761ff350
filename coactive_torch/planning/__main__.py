"""``python -m coactive_torch.planning plan --scene SCENE "NAVIGATE(sofa_1)" ... --out plan.png``.

Plans the given actions (domain-completed unless ``--as-is``), prints each segment's
ranked candidates with their costs and provenance, and draws the top-k over the scene.
"""

from __future__ import annotations

import argparse
import json
import sys
from pathlib import Path

from coactive_torch.checks import non_negative_int, positive_int
from coactive_torch.errors import DataError


def _weights(text: str | None) -> dict[str, float] | None:
    """``'{"length": 1}'`` or ``length=1,person_proximity=2`` -> dict."""
    if not text:
        return None
    text = text.strip()
    if text.startswith("{"):
        return {str(k): float(v) for k, v in json.loads(text).items()}
    out = {}
    for part in text.split(","):
        name, _, value = part.partition("=")
        out[name.strip()] = float(value)
    return out


def main(argv: list[str] | None = None) -> int:
    """Command-line entry point; returns the exit code."""
    parser = argparse.ArgumentParser(
        prog="python -m coactive_torch.planning",
        description=__doc__,
        formatter_class=argparse.RawDescriptionHelpFormatter,
    )
    sub = parser.add_subparsers(dest="command", required=True)
    p = sub.add_parser("plan", help="plan actions in a scene, print the ranking, draw the top-k")
    p.add_argument("actions", nargs="*", help='actions such as "NAVIGATE(sofa_1)" "PICK(remote_1)"')
    p.add_argument(
        "--scene", required=True, help="scene id (e.g. living_room_01) or a scene .yaml path"
    )
    p.add_argument(
        "--scenes",
        default=None,
        help="folder of scene files (default: the shipped coactive_torch/scenes/)",
    )
    p.add_argument("--out", default=None, help="PNG to draw the plan into (.png is appended)")
    p.add_argument(
        "--k",
        type=positive_int,
        default=None,
        help="candidates per segment (default: the planner's)",
    )
    p.add_argument("--seed", type=int, default=0, help="planner seed")
    p.add_argument(
        "--weights",
        default=None,
        help='θ_plan as JSON or "name=w,..." (default: the engineering default)',
    )
    p.add_argument(
        "--as-is", action="store_true", help="do not insert the steps the domain requires"
    )
    p.add_argument(
        "--refine",
        type=non_negative_int,
        default=0,
        help="gradient refinement steps for the chosen candidates",
    )
    args = parser.parse_args(argv)

    from coactive_torch.planning.config import PlannerConfig
    from coactive_torch.planning.cost.features import FEATURE_NAMES
    from coactive_torch.planning.cost.plan_cost import PlanCost
    from coactive_torch.planning.planner import TrajectoryPlanner
    from coactive_torch.world.categories import load_vocabulary
    from coactive_torch.world.context import SceneContext
    from coactive_torch.world.domain import parse_action
    from coactive_torch.world.paths import resolve_scene_path
    from coactive_torch.world.scene_io import load_scene

    try:
        path = resolve_scene_path(args.scene, args.scenes)
        vocab_file = path.parent / "categories.yaml"
        scene = load_scene(path, load_vocabulary(vocab_file if vocab_file.exists() else None))
        actions = [parse_action(a) for a in args.actions]
        weights = _weights(args.weights)
        cost = PlanCost.from_dict(weights) if weights is not None else PlanCost()
    except DataError as exc:
        print(f"error: {exc}", file=sys.stderr)
        return 2
    except (ValueError, json.JSONDecodeError) as exc:
        print(f"error: {exc}", file=sys.stderr)
        return 2
    ctx = SceneContext(scene)
    if not args.as_is:
        actions = list(ctx.domain.complete(actions))
    problems = ctx.domain.check(actions)
    for v in problems:
        print(f"warning: step {v.step + 1} {v.action}: {v.reason}", file=sys.stderr)
    planner = TrajectoryPlanner(
        cost, config=PlannerConfig(seed=args.seed, **({"k": args.k} if args.k else {}))
    )
    try:
        result = planner.plan(actions, ctx)
    except ValueError as exc:
        print(f"error: {exc}", file=sys.stderr)
        return 2
    if args.refine:
        result = planner.refine(result, ctx, iterations=args.refine)
    print(f"{scene.id}: {' '.join(map(str, actions)) or '(empty)'}  [{result.time_ms:.0f} ms]")
    for i, sp in enumerate(result.segments):
        flag = "  FALLBACK: " + (sp.goal.reason or "goal not attained") if sp.fallback else ""
        print(f"\n{i + 1}. {sp.action}  ({sp.generated} candidates generated){flag}")
        for r in range(len(sp.candidates)):
            info = sp.info[r]
            theta = planner.cost.theta.detach()
            top = sorted(
                (
                    (float(theta[j]) * float(sp.features[r, j]), n)
                    for j, n in enumerate(FEATURE_NAMES)
                ),
                reverse=True,
            )[:3]
            terms = ", ".join(f"{n} {v:.2f}" for v, n in top if v > 0)
            mark = "*" if r == sp.chosen else " "
            reached = "" if bool(sp.reached[r]) else " not reached"
            how = " + ".join(x for x in (info.base_planner, info.arm_planner) if x) or "stay"
            print(
                f"  {mark}{r + 1}. cost {float(sp.costs[r]):7.3f}  {info.face:8s} {how}{reached}  "
                f"({terms})"
            )
    t = result.trajectory
    print(
        f"\ntrajectory: {t.num_waypoints} waypoints, stops at {list(t.keyframes)}; reached: "
        f"{result.reached}; utility {float(planner.utility(t, ctx).detach()):.3f}"
    )
    if args.out:
        from coactive_torch.planning.draw import draw_plan

        print(Path(draw_plan(result, scene, args.out)).resolve())
    ctx.close()
    return 0


if __name__ == "__main__":
    sys.exit(main())
