"""The pointing-precision study: co-active learning and credit assignment against click scatter.

One annotator (the ``considerate`` persona, whose θ* is also the harness's) corrects with a
hand whose drop points scatter by σ (m, per axis) around the intended spot: σ_base ∈ {0, 5, 10,
20} cm for base stops and waypoints, σ_gripper = σ_base / 3 for gripper targets (the persona's
own ratio, 0.04 / 0.12). The hand's other habits (drags that stop short, second edits, edits of a
neighbouring part) stay as the persona has them, so σ = 0 is not the exact-click user
(``persona=ideal``). Every level runs the attribution study's three variants (heuristic,
learned and combined F) for every seed, as one Hydra multirun per level; the levels share one
candidate-pool store.

``python -m coactive_torch.experiments precision`` writes under ``--out`` (default
``results/``) the folder ``precision/``: the runs of each level (``sigma_05cm/runs/...``),
``runs.csv``, ``precision.png`` (final IED, END success and attribution accuracy against σ,
mean over seeds with 95 % bands) and ``summary.md``, which the main study's RESULTS.md includes.
"""

from __future__ import annotations

import csv
import json
import math
from collections.abc import Sequence
from dataclasses import dataclass
from pathlib import Path

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt

from coactive_torch.experiments.aggregate import RunResult, by_variant, load_runs, mean_ci
from coactive_torch.experiments.sweep import sweep_command
from coactive_torch.experiments.variants import ATTRIBUTION, ATTRIBUTION_LABELS
from coactive_torch.world.render import save_figure

SIGMAS_CM = (0, 5, 10, 20)
"""Base-stop scatter levels (cm, per axis)."""
GRIPPER_PER_BASE = 1.0 / 3.0
"""σ_gripper / σ_base: the ``considerate`` persona's ratio (0.04 m / 0.12 m)."""
PERSONA = "considerate"
FOLDER = "precision"
METRICS = (
    ("ied", "final test IED (higher is better)", 1),
    ("end_success", "final END success rate", 2),
    ("attribution_accuracy", "attribution accuracy (F right)", 2),
    ("attribution_accuracy_ambiguous", "attribution accuracy, ambiguous items", 2),
)
COLOURS = {"heuristic_only": "#1f77b4", "learned_only": "#ff7f0e", "coactive": "#2ca02c"}


def level_dir(out: Path, sigma_cm: int) -> Path:
    """The folder of one σ level's runs."""
    return Path(out) / FOLDER / f"sigma_{sigma_cm:02d}cm"


def level_overrides(sigma_cm: int) -> list[str]:
    """The overrides that give the persona a hand of scatter ``sigma_cm``."""
    base = sigma_cm / 100.0
    return [
        f"persona={PERSONA}",
        f"persona.pointing.base_sigma={base:g}",
        f"persona.pointing.gripper_sigma={base * GRIPPER_PER_BASE:.6g}",
    ]


def precision_commands(
    *,
    seeds: Sequence[int],
    out: Path,
    jobs: int,
    launcher: str = "joblib",
    extra: Sequence[str] = (),
    sigmas_cm: Sequence[int] = SIGMAS_CM,
) -> list[tuple[int, list[str]]]:
    """``(σ in cm, sweep command)`` per level: the attribution variants × ``seeds``."""
    pools = Path(out).resolve() / FOLDER / "pool_store"
    return [
        (
            s,
            sweep_command(
                variants=list(ATTRIBUTION),
                seeds=seeds,
                out=level_dir(out, s),
                jobs=jobs,
                launcher=launcher,
                extra=[*level_overrides(s), *extra],
                pool_store=pools,
            ),
        )
        for s in sigmas_cm
    ]


@dataclass(frozen=True)
class LevelRuns:
    """The finished runs of one σ level."""

    sigma_cm: int
    runs: list[RunResult]


def load_levels(out: Path, sigmas_cm: Sequence[int] | None = None) -> list[LevelRuns]:
    """Every level (of ``sigmas_cm``, default: every level folder) with finished runs, by σ."""
    if sigmas_cm is None:
        found = (Path(out) / FOLDER).glob("sigma_*cm")
        sigmas_cm = sorted(int(p.name[len("sigma_") : -len("cm")]) for p in found if p.is_dir())
    levels = []
    for s in sigmas_cm:
        runs = load_runs(level_dir(out, s) / "runs")
        if runs:
            levels.append(LevelRuns(s, runs))
    return levels


def write_csv(levels: Sequence[LevelRuns], path: Path) -> None:
    """One row per run: σ, variant, seed and the metrics of :data:`METRICS`."""
    path.parent.mkdir(parents=True, exist_ok=True)
    with open(path, "w", newline="") as f:
        w = csv.writer(f)
        w.writerow(["sigma_base_cm", "variant", "seed", "corrections", *(m for m, _, _ in METRICS)])
        for lv in levels:
            for r in sorted(lv.runs, key=lambda r: (r.variant, r.seed)):
                vals = [r.final.get(m, float("nan")) for m, _, _ in METRICS]
                w.writerow(
                    [
                        lv.sigma_cm,
                        r.variant,
                        r.seed,
                        r.final["corrections"],
                        *(f"{v:.6g}" if math.isfinite(v) else "" for v in vals),
                    ]
                )


def series(
    levels: Sequence[LevelRuns], variant: str, metric: str
) -> tuple[list[int], list[float], list[float], list[int]]:
    """(σ levels, mean, 95 % CI half-width, seeds) of ``metric`` for ``variant``."""
    xs, means, halves, ns = [], [], [], []
    for lv in levels:
        runs = by_variant(lv.runs).get(variant, [])
        m, h = mean_ci([r.final.get(metric, float("nan")) for r in runs])
        if runs and math.isfinite(m):
            xs.append(lv.sigma_cm)
            means.append(m)
            halves.append(h)
            ns.append(len(runs))
    return xs, means, halves, ns


def plot(levels: Sequence[LevelRuns], path: Path) -> Path:
    """Final IED, END success and attribution accuracy against σ, one line per F."""
    fig, axes = plt.subplots(1, len(METRICS), figsize=(4.0 * len(METRICS), 3.6), dpi=120)
    for ax, (metric, label, _) in zip(axes, METRICS, strict=True):
        for v in ATTRIBUTION:
            xs, m, h, _ = series(levels, v, metric)
            if not xs:
                continue
            lo = [a - b for a, b in zip(m, h, strict=True)]
            hi = [a + b for a, b in zip(m, h, strict=True)]
            ax.plot(xs, m, "o-", color=COLOURS.get(v), lw=1.6, label=ATTRIBUTION_LABELS[v])
            ax.fill_between(xs, lo, hi, color=COLOURS.get(v), alpha=0.18, lw=0)
        ax.set_xlabel("σ of a base-stop click, cm (gripper: σ / 3)")
        ax.set_title(label, fontsize=9)
        ax.grid(alpha=0.3)
    axes[0].legend(fontsize=7)
    fig.suptitle("pointing precision: mean over seeds, 95 % confidence band", fontsize=10)
    return save_figure(fig, path)


def summary_markdown(
    levels: Sequence[LevelRuns],
    *,
    figure: str,
    wall_s: float,
    command: str = "python -m coactive_torch.experiments precision",
) -> str:
    """The study's table (σ × F: mean ± 95 % CI) with its figure, as a Markdown section."""
    head = ["σ base (cm)", "attribution", "seeds", *(label for _, label, _ in METRICS)]
    lines = [
        "## Pointing precision (the click-scatter study)",
        "",
        f"One annotator (`persona={PERSONA}`) whose clicks scatter by σ around the intended spot "
        f"(σ_gripper = σ / 3; the hand's other habits as the persona has them), by "
        f"`{command}`"
        f"{f' in {wall_s / 60:.1f} min' if math.isfinite(wall_s) else ''}. "
        "Mean ± 95 % CI over seeds.",
        "",
        f"![metrics against pointing precision]({figure})",
        "",
        "| " + " | ".join(head) + " |",
        "|" + "---|" * len(head),
    ]
    for lv in levels:
        groups = by_variant(lv.runs)
        for v in ATTRIBUTION:
            runs = groups.get(v, [])
            if not runs:
                continue
            cells = [str(lv.sigma_cm), ATTRIBUTION_LABELS[v], str(len(runs))]
            for metric, _, digits in METRICS:
                m, h = mean_ci([r.final.get(metric, float("nan")) for r in runs])
                cells.append("—" if not math.isfinite(m) else f"{m:.{digits}f} ± {h:.{digits}f}")
            lines.append("| " + " | ".join(cells) + " |")
    return "\n".join(lines) + "\n"


def write_outputs(
    out: Path,
    *,
    wall_s: float,
    sigmas_cm: Sequence[int] = SIGMAS_CM,
    command: str = "python -m coactive_torch.experiments precision",
) -> dict:
    """Aggregate the finished levels into ``precision/``: CSV, figure and summary."""
    folder = Path(out) / FOLDER
    levels = load_levels(out, sigmas_cm)
    if not levels:
        raise SystemExit(f"error: no finished runs under {folder}")
    write_csv(levels, folder / "runs.csv")
    fig = plot(levels, folder / "precision.png")
    text = summary_markdown(levels, figure=fig.name, wall_s=wall_s, command=command)
    (folder / "summary.md").write_text(text)
    info = {
        "levels_cm": [lv.sigma_cm for lv in levels],
        "runs": sum(len(lv.runs) for lv in levels),
        "wall_s": round(wall_s, 1),
        "command": command,
        "csv": str(folder / "runs.csv"),
        "figure": str(fig),
    }
    (folder / "study.json").write_text(json.dumps(info, indent=2))
    return info
