"""``python -m coactive_torch.world render SCENE --out scene.png``: draw a scene from above."""

from __future__ import annotations

import argparse
import sys
from pathlib import Path

from coactive_torch.errors import DataError


def main(argv: list[str] | None = None) -> int:
    """Command-line entry point; returns the exit code."""
    parser = argparse.ArgumentParser(prog="python -m coactive_torch.world", description=__doc__)
    sub = parser.add_subparsers(dest="command", required=True)
    render = sub.add_parser("render", help="write a labelled top-down PNG of a scene")
    render.add_argument("scene", help="scene id (e.g. kitchen_01) or path to a scene .yaml file")
    render.add_argument("--out", default=None, help="output PNG (default: SCENE.png)")
    render.add_argument(
        "--scenes",
        default=None,
        help="folder of scene files (default: the shipped coactive_torch/scenes/)",
    )
    args = parser.parse_args(argv)

    from coactive_torch.world.categories import load_vocabulary
    from coactive_torch.world.paths import resolve_scene_path
    from coactive_torch.world.render import render_scene
    from coactive_torch.world.scene_io import load_scene

    try:
        path = resolve_scene_path(args.scene, args.scenes)
        vocab_file = path.parent / "categories.yaml"
        scene = load_scene(path, load_vocabulary(vocab_file if vocab_file.exists() else None))
        out = render_scene(scene, args.out or f"{scene.id}.png")
    except DataError as exc:
        print(f"error: {exc}", file=sys.stderr)
        return 2
    print(Path(out).resolve())
    return 0


if __name__ == "__main__":
    sys.exit(main())
