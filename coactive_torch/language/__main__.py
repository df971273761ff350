"""Command line of the language grounder.

``python -m coactive_torch.language ground --scene SCENE "put the mug in the sink"``
    prints the reason (if any) and the k-best (score, probability, sequence); when the grounder
    abstains, the words it did not understand. The LAST line is one JSON object
    ``{"understood": …, "unknown_words": […], "reason": …, "candidates": [{"sequence": […],
    …}], …}``; the exit status is 0 whether or not the request was understood.

``python -m coactive_torch.language evaluate [--scenes DIR] [--train FILE…] [--instructions FILE…]``
    IED (``100·(1 − Lev/max len)`` over action tokens) of the untrained grounder and after
    supervised perceptron training on the gold sequences of the ``--train`` files (default: the
    shipped train split), on the instructions of the ``--instructions`` files (default: the
    shipped test split) — any data, in any folder of scenes; the LAST line is one JSON object
    ``{"untrained": {"ied": …, "train_ied": …}, "supervised": {…}, "dataset": {"fingerprint": …,
    "scenes": …, "train": {"files": […], "n": …}, "evaluated": {"files": […], "n": …}}}``.

Instruction text may start with "-" (``ground "- put the mug away" --scene kitchen_01``): a
word that is not one of the command's options is the text.
"""

from __future__ import annotations

import argparse
import json
import sys
import time
from pathlib import Path

from coactive_torch.checks import positive_int
from coactive_torch.errors import CheckpointError, DataError


def _load_grounder(
    checkpoint: str | None, lexical_prior: str = "wordnet", *, trainable: bool = True
):
    """The grounder a command works with.

    Without a checkpoint, a command that only grounds (``trainable=False``) gets the numpy
    :class:`~coactive_torch.language.core.SeedGrounder`, the same groundings as an untrained
    ``LanguageGrounder`` without importing torch.
    """
    prior = None if lexical_prior == "none" else lexical_prior
    if not checkpoint and not trainable:
        from coactive_torch.language.core import SeedGrounder

        return SeedGrounder(lexical_prior=prior)
    import torch

    from coactive_torch.checks import first_non_finite
    from coactive_torch.language.model import LanguageGrounder

    grounder = LanguageGrounder(lexical_prior=prior)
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
    grounder = _load_grounder(args.checkpoint, args.lexical_prior, trainable=False)
    ctx = SceneContext(scene)
    task = Task("cli", scene.id, args.text)
    result = grounder.ground(task, ctx, k=args.k)
    print(f"scene: {scene.id}   text: {args.text!r}")
    print(f"reason: {result.reason or '-'}   margin: {result.margin:.3f}")
    for rank, g in enumerate(result.candidates, 1):
        seq = " ".join(str(a) for a in g.sequence) or "<empty>"
        flag = "  [violates: " + "; ".join(g.violations) + "]" if g.violations else ""
        print(f"{rank:2d}. {g.score:8.3f}  p={g.probability:.3f}  {seq}{flag}")
    if not result.understood:
        print("not understood: " + (", ".join(result.unknown_words) or "-"))
    if args.explain:
        print(json.dumps(grounder.explain(task, ctx), indent=2, default=str))
    print(
        json.dumps(
            {
                "scene": scene.id,
                "text": args.text,
                "understood": result.understood,
                "unknown_words": list(result.unknown_words),
                "reason": result.reason,
                "candidates": [
                    {
                        "sequence": [str(a) for a in g.sequence],
                        "score": round(g.score, 6),
                        "probability": round(g.probability, 6),
                        "violations": list(g.violations),
                    }
                    for g in result.candidates
                ],
            }
        )
    )
    return 0


def _save(grounder, path: str) -> None:
    import torch

    from coactive_torch.atomic_io import atomic_write

    atomic_write(path, lambda f: torch.save(grounder.state_dict(), f), durable=False)


def _evaluate(args: argparse.Namespace) -> int:
    import torch

    from coactive_torch.data.dataset import load_dataset
    from coactive_torch.language.supervised import evaluate_ied, train_supervised
    from coactive_torch.world.paths import INSTRUCTIONS_DIR, SCENES_DIR

    torch.set_num_threads(1)
    scenes = Path(args.scenes) if args.scenes else SCENES_DIR
    train_files = [Path(f) for f in args.train or [INSTRUCTIONS_DIR / "train.yaml"]]
    eval_files = [Path(f) for f in args.instructions or [INSTRUCTIONS_DIR / "test.yaml"]]
    overlap = {f.resolve() for f in train_files} & {f.resolve() for f in eval_files}
    if overlap:
        raise DataError(
            "<command line>",
            "--instructions",
            f"also given as --train: {sorted(map(str, overlap))}",
        )
    ds = load_dataset(scenes, [*train_files, *eval_files])
    try:
        every = [*ds.train, *ds.test]
        train = [i for i in every if Path(i.source) in train_files]
        evaluated = [i for i in every if Path(i.source) in eval_files]
        if not evaluated:
            raise DataError("<command line>", "--instructions", "no instructions to evaluate")
        grounder = _load_grounder(args.checkpoint, args.lexical_prior)
        t0 = time.perf_counter()
        untrained = {
            "ied": evaluate_ied(grounder, evaluated, ds.context),
            "train_ied": evaluate_ied(grounder, train, ds.context),
        }
        print(
            f"untrained   IED {untrained['ied']:6.2f}   train IED "
            f"{untrained['train_ied']:6.2f}   ({len(evaluated)} / {len(train)} instructions)"
        )
        log = train_supervised(grounder, train, ds, epochs=args.epochs, lr=args.lr, seed=args.seed)
        print(
            f"perceptron  epochs {len(log.mistakes)}  mistakes/epoch {log.mistakes}  updates/epoch "
            f"{log.updates}"
        )
        supervised = {
            "ied": evaluate_ied(grounder, evaluated, ds.context),
            "train_ied": evaluate_ied(grounder, train, ds.context),
        }
        print(
            f"supervised  IED {supervised['ied']:6.2f}   train IED "
            f"{supervised['train_ied']:6.2f}   ({time.perf_counter() - t0:.1f} s)"
        )
        if args.save:
            _save(grounder, args.save)
            print(f"saved {args.save}")
        dataset = {
            "fingerprint": ds.fingerprint(),
            "scenes": str(scenes),
            "train": {"files": [str(f) for f in train_files], "n": len(train)},
            "evaluated": {"files": [str(f) for f in eval_files], "n": len(evaluated)},
        }
    finally:
        ds.close()
    print(
        json.dumps(
            {
                "untrained": {k: round(v, 2) for k, v in untrained.items()},
                "supervised": {k: round(v, 2) for k, v in supervised.items()},
                "dataset": dataset,
            }
        )
    )
    return 0


def _text_first(argv: list[str], options: set[str]) -> list[str]:
    """``argv`` with a ``ground`` text that starts with "-" passed as ``--text=…``.

    argparse reads any word starting with "-" as an option; real requests do start with one
    ("- put the mug away", "-- lamp off pls").
    """
    if not argv or argv[0] != "ground":
        return argv
    out = list(argv)
    skip = False
    for i, word in enumerate(out[1:], 1):
        if skip:
            skip = False
            continue
        if word == "--":
            break  # the conventional end of options: argparse takes what follows as positional
        name = word.split("=", 1)[0]
        if name in options:
            skip = "=" not in word and name not in ("--explain", "-h", "--help")
            continue
        if word.startswith("-") and not _is_number(word):
            out[i] = f"--text={word}"
            break
        if not word.startswith("-"):
            break  # the positional text
    return out


def _is_number(word: str) -> bool:
    try:
        float(word)
    except ValueError:
        return False
    return True


def main(argv: list[str] | None = None) -> int:
    """Command-line entry point; returns the exit code."""
    parser = argparse.ArgumentParser(
        prog="python -m coactive_torch.language",
        description=__doc__,
        formatter_class=argparse.RawDescriptionHelpFormatter,
    )
    sub = parser.add_subparsers(dest="command", required=True)
    g = sub.add_parser("ground", help="print the k-best groundings of one instruction in one scene")
    g.add_argument("text", nargs="?", help="the instruction")
    g.add_argument("--text", dest="text_option", default=None, help=argparse.SUPPRESS)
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
    for p in (
        g,
        e := sub.add_parser(
            "evaluate", help="test IED untrained vs. after supervised perceptron training"
        ),
    ):
        p.add_argument(
            "--lexical-prior",
            choices=("wordnet", "none"),
            default="wordnet",
            help="knowledge of unknown words: WordNet relations and spelling (default), or none",
        )
    e.add_argument(
        "--scenes", default=None, help="folder of scene files (default: the shipped scenes)"
    )
    e.add_argument(
        "--train",
        nargs="+",
        default=None,
        metavar="FILE",
        help="instruction files to train on (default: the shipped train split)",
    )
    e.add_argument(
        "--instructions",
        nargs="+",
        default=None,
        metavar="FILE",
        help="instruction files to evaluate (default: the shipped test split)",
    )
    e.add_argument("--epochs", type=positive_int, default=10)
    e.add_argument("--lr", type=float, default=1.0)
    e.add_argument("--seed", type=int, default=0, help="shuffling seed of the perceptron")
    e.add_argument(
        "--checkpoint", default=None, help="start from this state_dict instead of the seed grammar"
    )
    e.add_argument("--save", default=None, help="write the trained state_dict here (atomically)")
    argv = list(sys.argv[1:] if argv is None else argv)
    args = parser.parse_args(_text_first(argv, set(g._option_string_actions)))
    if args.command == "ground":
        if args.text is not None and args.text_option is not None:
            parser.error("ground: two instruction texts given")
        args.text = args.text if args.text is not None else args.text_option
        if args.text is None:
            parser.error("ground: the instruction text is required")
    try:
        return _ground(args) if args.command == "ground" else _evaluate(args)
    except (DataError, CheckpointError) as exc:
        print(f"error: {exc}", file=sys.stderr)
        return 2


if __name__ == "__main__":
    sys.exit(main())
