"""Where the repository's data lives, and resolving scene names to files."""

from __future__ import annotations

from pathlib import Path

from coactive_torch.errors import DataError

REPO_ROOT = Path(__file__).resolve().parents[2]
SCENES_DIR = REPO_ROOT / "scenes"
INSTRUCTIONS_DIR = SCENES_DIR / "instructions"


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
    raise DataError(candidate, "<file>", f"no scene {scene!r} (known: {', '.join(known) or 'none'})")
