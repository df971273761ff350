"""Command line of the language grounder.

``python -m coactive_torch.language ground --scene SCENE "put the mug in the sink"``
    prints the reason (if any) and the k-best (score, probability, sequence).

``python -m coactive_torch.language evaluate``
    test-split IED (``100·(1 − Lev/max len)`` over action tokens) of the untrained
    grounder and after supervised perceptron training on the train split's gold
    sequences; the LAST line is one JSON object
    ``{"untrained": {"ied": …, "train_ied": …}, "supervised": {"ied": …, "train_ied": …}}``.
"""

from __future__ import annotations

import argparse
import json
import sys
import time

from coactive_torch.checks import positive_int
from coactive_torch.errors import CheckpointError, DataError


def _load_grounder(checkpoint: str | None):
    import torch

    from coactive_torch.checks import first_non_finite
    from coactive_torch.language.model import LanguageGrounder

    grounder = LanguageGrounder()
    if checkpoint:
        try:
            state = torch.load(checkpoint, map_location="cpu", weights_only=True)
        except Exception as exc:  # torch raises many types for bad files (and refuses pickles)
            raise CheckpointError(
                f"{checkpoint}: not a saved state dict ({type(exc).__name__}: {exc})"
            ) from None
        if not isinstance(state, dict):
            raise CheckpointError(
                f"{checkpoint}: expected a LanguageGrounder state dict, got {type(state).__name__}"
            )
        bad = first_non_finite(state)
        if bad is not None:
            raise CheckpointError(f"{checkpoint}: the state holds NaN or inf at {bad}")
        try:
            grounder.load_state_dict(state)
        except (KeyError, TypeError, ValueError, AttributeError, IndexError, RuntimeError) as exc:
            raise CheckpointError(
                f"{checkpoint}: cannot load language grounder state ({type(exc).__name__}: {exc})"
            ) from None
    return grounder


def _ground(args: argparse.Namespace) -> int:
    from coactive_torch.data.instructions import Task
    from coactive_torch.world.categories import load_vocabulary
    from coactive_torch.world.context import SceneContext
    from coactive_torch.world.paths import resolve_scene_path
    from coactive_torch.world.scene_io import load_scene

    path = resolve_scene_path(args.scene, args.scenes)
    vocab_file = path.parent / "categories.yaml"
    scene = load_scene(path, load_vocabulary(vocab_file if vocab_file.exists() else None))
    grounder = _load_grounder(args.checkpoint)
    ctx = SceneContext(scene)
    task = Task("cli", scene.id, args.text)
    result = grounder.ground(task, ctx, k=args.k)
    print(f"scene: {scene.id}   text: {args.text!r}")
    print(f"reason: {result.reason or '-'}   margin: {result.margin:.3f}")
    for rank, g in enumerate(result.candidates, 1):
        seq = " ".join(str(a) for a in g.sequence) or "<empty>"
        flag = "  [violates: " + "; ".join(g.violations) + "]" if g.violations else ""
        print(f"{rank:2d}. {g.score:8.3f}  p={g.probability:.3f}  {seq}{flag}")
    if args.explain:
        print(json.dumps(grounder.explain(task, ctx), indent=2, default=str))
    return 0


def _save(grounder, path: str) -> None:
    import torch

    from coactive_torch.atomic_io import atomic_write

    atomic_write(path, lambda f: torch.save(grounder.state_dict(), f), durable=False)


def _evaluate(args: argparse.Namespace) -> int:
    import torch

    from coactive_torch.data.dataset import load_dataset
    from coactive_torch.language.supervised import evaluate_ied, train_supervised

    torch.set_num_threads(1)
    ds = load_dataset()
    try:
        grounder = _load_grounder(args.checkpoint)
        t0 = time.perf_counter()
        untrained = {
            "ied": evaluate_ied(grounder, ds.test, ds.context),
            "train_ied": evaluate_ied(grounder, ds.train, ds.context),
        }
        print(
            f"untrained   test IED {untrained['ied']:6.2f}   train IED "
            f"{untrained['train_ied']:6.2f}   ({len(ds.test)} / {len(ds.train)} instructions)"
        )
        log = train_supervised(
            grounder, ds.train, ds, epochs=args.epochs, lr=args.lr, seed=args.seed
        )
        print(
            f"perceptron  epochs {len(log.mistakes)}  mistakes/epoch {log.mistakes}  updates/epoch "
            f"{log.updates}"
        )
        supervised = {
            "ied": evaluate_ied(grounder, ds.test, ds.context),
            "train_ied": evaluate_ied(grounder, ds.train, ds.context),
        }
        print(
            f"supervised  test IED {supervised['ied']:6.2f}   train IED "
            f"{supervised['train_ied']:6.2f}   ({time.perf_counter() - t0:.1f} s)"
        )
        if args.save:
            _save(grounder, args.save)
            print(f"saved {args.save}")
    finally:
        ds.close()
    print(
        json.dumps(
            {
                "untrained": {k: round(v, 2) for k, v in untrained.items()},
                "supervised": {k: round(v, 2) for k, v in supervised.items()},
            }
        )
    )
    return 0


def main(argv: list[str] | None = None) -> int:
    """Command-line entry point; returns the exit code."""
    parser = argparse.ArgumentParser(
        prog="python -m coactive_torch.language",
        description=__doc__,
        formatter_class=argparse.RawDescriptionHelpFormatter,
    )
    sub = parser.add_subparsers(dest="command", required=True)
    g = sub.add_parser("ground", help="print the k-best groundings of one instruction in one scene")
    g.add_argument("text", help="the instruction")
    g.add_argument(
        "--scene", required=True, help="scene id (e.g. kitchen_01) or path to a scene .yaml"
    )
    g.add_argument(
        "--scenes",
        default=None,
        help="folder of scene files (default: the shipped coactive_torch/scenes/)",
    )
    g.add_argument("-k", type=positive_int, default=5, help="how many groundings (default 5)")
    g.add_argument("--checkpoint", default=None, help="a saved LanguageGrounder state_dict")
    g.add_argument(
        "--explain", action="store_true", help="also print the best grounding's explanation (JSON)"
    )
    e = sub.add_parser(
        "evaluate", help="test IED untrained vs. after supervised perceptron training"
    )
    e.add_argument("--epochs", type=positive_int, default=10)
    e.add_argument("--lr", type=float, default=1.0)
    e.add_argument("--seed", type=int, default=0, help="shuffling seed of the perceptron")
    e.add_argument(
        "--checkpoint", default=None, help="start from this state_dict instead of the seed grammar"
    )
    e.add_argument("--save", default=None, help="write the trained state_dict here (atomically)")
    args = parser.parse_args(argv)
    try:
        return _ground(args) if args.command == "ground" else _evaluate(args)
    except (DataError, CheckpointError) as exc:
        print(f"error: {exc}", file=sys.stderr)
        return 2


if __name__ == "__main__":
    sys.exit(main())
