"""RESULTS.md: the study's tables, quality bars and figures, with how they were made."""

from __future__ import annotations

import math
from collections.abc import Sequence
from pathlib import Path

from coactive_torch.experiments.aggregate import (
    RunResult,
    accuracy_elsewhere,
    by_variant,
    confusion,
    summary,
)
from coactive_torch.experiments.variants import (
    ABLATIONS,
    ATTRIBUTION,
    ATTRIBUTION_LABELS,
    LABELS,
    NOISE,
    PAPER_TABLE1,
    TABLE1,
)
from coactive_torch.metrics.definitions import DEFINITIONS

COLUMNS = (
    ("ied", "IED ↑", 1),
    ("ied_raw", "edit dist. ↓", 2),
    ("end_m", "END m ↓", 2),
    ("end_success", "END success ↑", 2),
    ("ndcg@1", "nDCG@1 ↑", 3),
    ("ndcg@3", "nDCG@3 ↑", 3),
    ("corrections", "feedback", 0),
    ("attribution_accuracy", "F right ↑", 2),
    ("attribution_accuracy_ambiguous", "F right, ambiguous ↑", 2),
)


def fmt(mean: float, half: float, digits: int) -> str:
    """``mean ± half`` (— when missing)."""
    if not math.isfinite(mean):
        return "—"
    return f"{mean:.{digits}f} ± {half:.{digits}f}"


def minutes(seconds: float) -> str:
    """``12.3 min``, or ``n/a (not recorded)`` for a missing wall time."""
    return f"{seconds / 60:.1f} min" if math.isfinite(seconds) else "n/a (not recorded)"


def table(
    groups: dict[str, list[RunResult]],
    variants: Sequence[str],
    labels: dict[str, str],
    extra: dict[str, list[str]] | None = None,
    extra_head: Sequence[str] = (),
) -> list[str]:
    """Markdown table rows of mean ± 95 % CI per variant."""
    head = ["variant", "seeds", *(c[1] for c in COLUMNS), *extra_head]
    lines = ["| " + " | ".join(head) + " |", "|" + "---|" * len(head)]
    for v in variants:
        if v not in groups:
            continue
        s = summary(groups[v])
        cells = [labels.get(v, v), str(len(groups[v])), *(fmt(*s[k], d) for k, _, d in COLUMNS)]
        cells += (extra or {}).get(v, [""] * len(extra_head))
        lines.append("| " + " | ".join(cells) + " |")
    return lines


def confusion_tables(
    groups: dict[str, list[RunResult]], variants: Sequence[str], labels: dict[str, str]
) -> list[str]:
    """Per variant, its corrections by the module at fault (rows) and the one F blamed."""
    from coactive_torch.metrics.attribution import LABELS as MODULES

    lines = [
        "Which module was at fault (rows; known to the harness only) against the one F blamed "
        "(columns), over every decomposed correction of every seed; "
        "`learning/fault.py` and `metrics/attribution.py` define both.",
        "",
    ]
    for v in variants:
        counts = confusion(groups.get(v, []))
        if not counts:
            continue
        lines += [
            f"**{labels.get(v, v)}**",
            "",
            "| at fault ↓ blamed → | " + " | ".join(MODULES) + " |",
            "|" + "---|" * (len(MODULES) + 1),
        ]
        for fault in MODULES:
            row = counts.get(fault, {})
            lines.append(f"| {fault} | " + " | ".join(str(row.get(b, 0)) for b in MODULES) + " |")
        lines.append("")
    return lines


def _m(groups, v, k) -> float:
    return summary(groups[v])[k][0] if v in groups else float("nan")


def quality_bars(groups: dict[str, list[RunResult]]) -> list[tuple[str, bool | None, str]]:
    """(bar, met?, the numbers) for each of the study's quality bars (None = not measurable)."""
    out: list[tuple[str, bool | None, str]] = []
    m = lambda v, k: _m(groups, v, k)  # noqa: E731
    for k, name in (("ied", "IED"), ("end_success", "END success"), ("ndcg@1", "nDCG@1")):
        c, e = m("coactive", k), m("expert", k)
        ok = None if not (math.isfinite(c) and math.isfinite(e)) else c >= 0.95 * e
        out.append(
            (
                f"co-active ≥ 95 % of expert on {name}",
                ok,
                f"{c:.3f} vs 0.95 × {e:.3f} = {0.95 * e:.3f}",
            )
        )
    for k, name, sign in (
        ("ied", "IED", 1),
        ("end_m", "END (m, lower)", -1),
        ("end_success", "END success", 1),
        ("ndcg@1", "nDCG@1", 1),
    ):
        c, b, z = m("coactive", k), m("boolean", k), m("baseline", k)
        vals = [c, b, z]
        ok = None if not all(math.isfinite(x) for x in vals) else (sign * c > sign * b > sign * z)
        out.append(
            (f"co-active > boolean > baseline on {name}", ok, f"{c:.3f} / {b:.3f} / {z:.3f}")
        )
    for k, name in (("ied", "IED"), ("end_success", "END success"), ("ndcg@1", "nDCG@1")):
        c, n = m("coactive", k), m("noise15", k)
        rel = (c - n) / abs(c) if math.isfinite(c) and math.isfinite(n) and c != 0 else float("nan")
        ok = None if not math.isfinite(rel) else rel <= 0.05
        out.append(
            (
                f"15 % adversarial costs co-active ≤ 5 % on {name}",
                ok,
                f"{c:.3f} → {n:.3f} ({100 * rel:+.1f} % loss)",
            )
        )
    for k, name in (("ied", "IED"), ("end_success", "END success")):
        h, l_, c = m("heuristic_only", k), m("learned_only", k), m("coactive", k)
        ok = None if not all(math.isfinite(x) for x in (h, l_, c)) else max(l_, c) >= h
        out.append(
            (
                f"learned or combined attribution ≥ heuristic on {name}",
                ok,
                f"learned {l_:.3f}, combined {c:.3f}, heuristic {h:.3f}",
            )
        )
    amb = "attribution_accuracy_ambiguous"
    h, c = m("heuristic_only", amb), m("coactive", amb)
    ok = None if not (math.isfinite(h) and math.isfinite(c)) else c >= h + 0.10
    out.append(
        (
            "combined attribution ≥ heuristic + 10 points on the ambiguous items",
            ok,
            f"combined {c:.3f}, heuristic {h:.3f} ({100 * (c - h):+.1f} points)",
        )
    )
    h, c = (accuracy_elsewhere(groups.get(v, [])) for v in ("heuristic_only", "coactive"))
    ok = None if not (math.isfinite(h) and math.isfinite(c)) else c >= h
    out.append(
        (
            "combined attribution ≥ heuristic on the other items (pooled)",
            ok,
            f"combined {c:.3f}, heuristic {h:.3f}",
        )
    )
    return out


def bench_sentence(bench: dict | None) -> str:
    """The per-run benchmark in words (empty without one)."""
    if not bench:
        return ""
    runs = ", ".join(f"{r:.1f}" for r in bench.get("run_s", []))
    return (
        f" One {bench.get('variant', 'coactive')} run alone takes **{bench['median_run_s']:.1f} "
        f"s** (median of {bench.get('repeats', 1)}: {runs} s; seed {bench.get('seed', 0)}, a fresh "
        "process on one core, cold caches, no pool store: `python tools/bench_run.py`, measured "
        "after the sweep)."
    )


def write_results(
    path: Path,
    runs: Sequence[RunResult],
    *,
    command: str,
    commit: str,
    date: str,
    wall_s: float,
    figures: dict[str, str],
    csv_path: str,
    machine: str,
    notes: Sequence[str] = (),
    bench: dict | None = None,
    sections: Sequence[str] = (),
) -> Path:
    """Write RESULTS.md (figure and CSV paths relative to it).

    ``bench``: :func:`~.bench.bench_run`'s figures. ``sections``: Markdown of other studies
    (the pointing-precision study), placed before the reading of the numbers.
    """
    groups = by_variant(runs)
    paper = {
        v: [f"{p['ied']:.2f}", f"{p['end']:.2f}", f"{p['ndcg']:.2f}"]
        for v, p in PAPER_TABLE1.items()
    }
    seeds = sorted({r.seed for r in runs})
    n_test = sorted({int(r.history[-1].get("n", 0)) for r in runs if r.history})
    n_text = f"{n_test[0]}" if len(n_test) == 1 else "/".join(map(str, n_test))
    lines = [
        "# Results",
        "",
        f"Produced by `{command}` at commit `{commit}` on {date}; wall time of the whole study "
        f"**{minutes(wall_s)}**{f' ({wall_s:.0f} s)' if math.isfinite(wall_s) else ''} on "
        f"{machine}.{bench_sentence(bench)} {len(runs)} runs: {len(groups)} variants × seeds "
        f"{seeds}. Every number is the mean over seeds ± the half-width of a 95 % Student-t "
        f"confidence interval, on {n_text} test instructions (the test split holds 3 scenes "
        "training never "
        "shows) after training. Per-run numbers: [" + csv_path + "](" + csv_path + ").",
        "",
        "## Table 1 analogue: feedback types",
        "",
        *table(groups, TABLE1, LABELS, paper, ("paper IED %", "paper END %", "paper nDCG")),
        "",
        "The paper's columns are reprinted for reference only: its IED and END are reported as "
        "percentages (improvements) over an OpenRAVE dataset, while here IED is the Tell Me Dave "
        "score 100·(1 − Lev/max len) of the final sequence (higher is better), END is the distance "
        "in metres to the final gold goal (lower is better) with a success rate within 0.35 m "
        "(base) / 0.15 m (gripper), and nDCG ranks every candidate the planner generated for each "
        "gold action against the simulated user's hidden utility. The orderings are comparable; "
        "the magnitudes are not.",
        "",
        f"![IED learning curve]({figures['ied']})",
        f"![END learning curve]({figures['end_m']})",
        "",
        "## Ablations",
        "",
        *table(groups, ABLATIONS, LABELS),
        "",
        "## Noise robustness (adversarial corrections replacing a fraction of co-active ones)",
        "",
        *table(groups, NOISE, LABELS),
        "",
        "## Attribution: how responsibility weights are formed",
        "",
        *table(groups, ATTRIBUTION, ATTRIBUTION_LABELS),
        "",
        *confusion_tables(groups, ATTRIBUTION, ATTRIBUTION_LABELS),
        "## Quality bars",
        "",
        "| bar | met | numbers |",
        "|---|---|---|",
    ]
    for bar, ok, nums in quality_bars(groups):
        lines.append(f"| {bar} | {'yes' if ok else 'no' if ok is False else 'n/a'} | {nums} |")
    for section in sections:
        lines += ["", *section.strip().splitlines()]
    lines += ["", *notes, "", "## Metric definitions", ""]
    for k, v in DEFINITIONS.items():
        lines.append(f"* **{k}** — {v}")
    path.write_text("\n".join(lines) + "\n")
    return path


README_BEGIN = "<!-- results:begin (written by `python -m coactive_torch.experiments report`) -->"
README_END = "<!-- results:end -->"


def update_readme(
    path: Path,
    runs: Sequence[RunResult],
    *,
    command: str,
    commit: str,
    wall_s: float,
    curve: str,
    machine: str = "",
) -> Path:
    """Rewrite the README's block between :data:`README_BEGIN` and :data:`README_END`.

    The block holds the Table-1 analogue and one learning curve. A README without the
    markers is left unchanged.
    """
    text = path.read_text()
    if README_BEGIN not in text or README_END not in text:
        return path
    groups = by_variant(runs)
    block = [
        README_BEGIN,
        "",
        f"Table 1 analogue (mean ± 95 % CI over {len({r.seed for r in runs})} seeds, final test "
        f"metrics), made by `{command}` at commit `{commit}` in "
        f"{minutes(wall_s)}{f' on {machine}' if machine else ''}; the full tables, the quality "
        "bars and what the metrics mean are in [RESULTS.md](RESULTS.md).",
        "",
        *table(groups, TABLE1, LABELS),
        "",
        f"![test IED against cumulative corrections]({curve})",
        "",
        README_END,
    ]
    head, rest = text.split(README_BEGIN, 1)
    _, tail = rest.split(README_END, 1)
    path.write_text(head + "\n".join(block) + tail)
    return path
