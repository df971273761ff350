"""Where the shipped data lives (package data), and resolving scene names to files."""

from __future__ import annotations

from pathlib import Path

from coactive_torch.errors import DataError

PACKAGE_DIR = Path(__file__).resolve().parents[1]
CONF_DIR = PACKAGE_DIR / "conf"
"""The shipped Hydra configs (``--config-dir`` adds a user's own)."""
SCENES_DIR = PACKAGE_DIR / "scenes"
"""The shipped scenes, category vocabulary and instruction splits.

``data.scenes_dir`` overrides.
"""
INSTRUCTIONS_DIR = SCENES_DIR / "instructions"
REPO_ROOT = PACKAGE_DIR.parent
"""The checkout's root, when running from one.

The study writes ``results/`` and ``RESULTS.md`` there.
"""


def resolve_scene_path(scene: str, folder: str | Path | None = None) -> Path:
    """A scene file for ``scene``: an existing path, or ``FOLDER/SCENE.yaml``.

    Raises:
        DataError: if neither exists (listing the scenes that do).
    """
    as_path = Path(scene)
    if as_path.suffix in (".yaml", ".yml") and as_path.exists():
        return as_path
    folder = Path(folder) if folder is not None else SCENES_DIR
    candidate = folder / f"{scene}.yaml"
    if candidate.exists():
        return candidate
    known = sorted(p.stem for p in folder.glob("*.yaml") if p.name != "categories.yaml")
    raise DataError(
        candidate, "<file>", f"no scene {scene!r} (known: {', '.join(known) or 'none'})"
    )
