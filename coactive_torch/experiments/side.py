"""Side studies: some of the study's co-active variants again, under one change of settings each.

Each is a study of its own (``python -m coactive_torch.experiments study --variants … --out
OUT/NAME --bench 0 OVERRIDES``, run by ``python -m coactive_torch.experiments side``), kept in
``OUT/NAME/``. The main study's report compares them with its own attribution variants in one
table (:func:`side_markdown`), written where ``OUT/notes.md`` holds the line
:data:`MARKER`.
"""

from __future__ import annotations

import json
import math
from collections.abc import Sequence
from dataclasses import dataclass
from pathlib import Path

from coactive_torch.experiments.aggregate import (
    RunResult,
    accuracy_elsewhere,
    by_variant,
    load_runs,
    mean_ci,
)

MARKER = "<!-- side studies -->"
"""The line of ``notes.md`` that the side studies' table replaces (its indentation is kept)."""


@dataclass(frozen=True)
class SideStudy:
    """One side study.

    Attributes:
        name: Its folder under the study folder.
        label: What it changes, as its table rows name it (``no gate``).
        variants: The study's variants it runs again.
        overrides: The Hydra overrides every one of its runs gets.
    """

    name: str
    label: str
    variants: tuple[str, ...]
    overrides: tuple[str, ...]


ATTRIBUTION_VARIANTS = ("coactive", "learned_only", "noise10", "noise15")
SIDE_STUDIES = (
    SideStudy(
        "gate_no_readings",
        "no readings rule",
        ATTRIBUTION_VARIANTS,
        ("attribution.gate_lang_readings=false",),
    ),
    SideStudy(
        "gate_geometry",
        "geometry inputs",
        ATTRIBUTION_VARIANTS,
        ("attribution.network_inputs=geometry",),
    ),
    SideStudy(
        "gate_plan",
        "gate on planning only",
        ATTRIBUTION_VARIANTS,
        ("attribution.gate_modules=[plan]",),
    ),
    SideStudy(
        "no_gate", "no gate", ("coactive", "learned_only"), ("attribution.network_gate=false",)
    ),
    SideStudy(
        "no_reread",
        "no re-reading",
        ("coactive", "heuristic_only"),
        ("attribution.reread_rejected=false",),
    ),
    SideStudy(
        "no_noun_template",
        "no noun template",
        ("coactive", "heuristic_only"),
        ("grounding.noun_template=false",),
    ),
)
"""Every side study ``python -m coactive_torch.experiments side`` runs, in table order."""
BY_NAME = {s.name: s for s in SIDE_STUDIES}

MAIN_ROWS = (
    ("heuristic_only", "heuristic only (above)"),
    ("coactive", "combined (above: the default)"),
    ("learned_only", "learned only (above)"),
    ("noise10", "combined, 10 % adversarial (above)"),
    ("noise15", "combined, 15 % adversarial (above)"),
)
"""The main study's rows the side studies are read against."""
_MODE = {"coactive": "combined", "learned_only": "learned only", "heuristic_only": "heuristic only"}
_NOISE = {"noise10": "10 % adversarial", "noise15": "15 % adversarial"}
HEADER = (
    "| attribution | IED | END success | nDCG@1 | F right | F right, ambiguous "
    "| F right, elsewhere | lowest seed |"
)


def row_label(variant: str, study: SideStudy) -> str:
    """``combined, no gate``; ``combined, no gate, 10 % adversarial`` for a noise variant."""
    if variant in _NOISE:
        return f"combined, {study.label}, {_NOISE[variant]}"
    return f"{_MODE.get(variant, variant)}, {study.label}"


def _mean(runs: Sequence[RunResult], key: str) -> float:
    return mean_ci([r.final.get(key, float("nan")) for r in runs])[0]


def table_row(label: str, runs: Sequence[RunResult]) -> str:
    """One table row of ``runs`` (one variant's seeds).

    IED and END success (mean ± 95 % CI), nDCG@1, F's accuracy (mean over seeds, over all
    corrections and on the ambiguous items; pooled on the other items) and the lowest IED.
    """
    ied, ied_h = mean_ci([r.final["ied"] for r in runs])
    succ, succ_h = mean_ci([r.final["end_success"] for r in runs])
    cells = [
        label,
        f"{ied:.1f} ± {ied_h:.1f}",
        f"{succ:.2f} ± {succ_h:.2f}",
        f"{_mean(runs, 'ndcg@1'):.3f}",
        f"{_mean(runs, 'attribution_accuracy'):.3f}",
        f"{_mean(runs, 'attribution_accuracy_ambiguous'):.3f}",
        f"{accuracy_elsewhere(runs):.3f}",
        f"{min(r.final['ied'] for r in runs):.1f}",
    ]
    return "| " + " | ".join(cells) + " |"


def side_markdown(out: Path, main_runs: Sequence[RunResult], *, indent: str = "") -> list[str]:
    """The side studies found under ``out`` (their commands and times) and the comparison table.

    Rows of the main study (``main_runs``) come first, then each side study's variants; a side
    study without finished runs is left out. Empty if none has any.
    """
    out = Path(out)
    found = [(s, by_variant(load_runs(out / s.name / "runs"))) for s in SIDE_STUDIES]
    found = [(s, groups) for s, groups in found if groups]
    if not found:
        return []
    seeds = sorted({len(v) for _, groups in found for v in groups.values()})
    described = []
    for s, _ in found:
        info_file = out / s.name / "study.json"
        wall = json.loads(info_file.read_text()).get("wall_s") if info_file.exists() else None
        time = (
            f", {wall / 60:.1f} min"
            if isinstance(wall, int | float) and math.isfinite(wall)
            else ""
        )
        overrides = " ".join(f"'{o}'" if "[" in o else o for o in s.overrides)
        described.append(f"`{out.name}/{s.name}` (`{overrides}`; {', '.join(s.variants)}{time})")
    lines = [
        f"Side studies, {'/'.join(map(str, seeds))} seeds per variant, by `python -m "
        "coactive_torch.experiments side` (each a `study --variants … --out "
        f"{out.name}/NAME --bench 0 OVERRIDES`): " + "; ".join(described) + ".",
        "",
        HEADER,
        "|---|---|---|---|---|---|---|---|",
    ]
    main = by_variant(main_runs)
    for variant, label in MAIN_ROWS:
        if main.get(variant):
            lines.append(table_row(label, main[variant]))
    for s, groups in found:
        for variant in s.variants:
            if groups.get(variant):
                lines.append(table_row(row_label(variant, s), groups[variant]))
    return [f"{indent}{line}" if line else "" for line in lines]


def fill_marker(notes: Sequence[str], out: Path, main_runs: Sequence[RunResult]) -> list[str]:
    """``notes`` with the line :data:`MARKER` replaced by :func:`side_markdown` (same indent)."""
    filled: list[str] = []
    for line in notes:
        if line.strip() == MARKER:
            indent = line[: len(line) - len(line.lstrip())]
            filled += side_markdown(out, main_runs, indent=indent)
        else:
            filled.append(line)
    return filled


def side_study_args(
    study: SideStudy, *, out: Path, seeds: int, jobs: int, launcher: str, tiny: bool
) -> list[str]:
    """The ``python -m coactive_torch.experiments`` arguments that run ``study``."""
    args = ["study", "--variants", *study.variants, "--out", str(Path(out) / study.name)]
    args += ["--bench", "0", "--seeds", str(seeds), "--jobs", str(jobs), "--launcher", launcher]
    return [*args, *(["--tiny"] if tiny else []), *study.overrides]
