"""``python -m coactive_torch.experiments study``: the whole evaluation in one command.

Runs every variant (Table 1's feedback types plus random corrections, the ablations, the
noise study and the attribution study) for every seed as one Hydra multirun — the joblib
launcher in parallel by default, ``--launcher slurm`` for a cluster — then writes, under
``--out``: ``runs.csv`` (one row per run), ``ied_curve.png`` and ``end_curve.png``
(learning curves with 95 % bands), and ``RESULTS.md``.

``python -m coactive_torch.experiments precision`` runs the pointing-precision study and
``python -m coactive_torch.experiments side`` the side studies (``experiments/side.py``) into the
same folder; ``python -m coactive_torch.experiments report --out DIR`` re-aggregates an existing
study.
"""

from __future__ import annotations

import argparse
import datetime as dt
import json
import os
import platform
import shlex
import shutil
import subprocess
import sys
import time
from pathlib import Path

from coactive_torch.atomic_io import atomic_write_json
from coactive_torch.experiments import language as L
from coactive_torch.experiments import precision as P
from coactive_torch.experiments import side as S
from coactive_torch.experiments import variants as V
from coactive_torch.experiments.aggregate import load_runs, write_csv
from coactive_torch.experiments.plots import learning_curve
from coactive_torch.experiments.report import update_readme, write_results
from coactive_torch.experiments.sweep import LAUNCHERS, POOL_STORE, run_sweep, sweep_command
from coactive_torch.world.paths import REPO_ROOT

TINY = [
    "train.passes=1",
    "train.train_limit=2",
    "train.test_limit=2",
    "train.eval_every=1",
    "train.checkpoint_every=0",
    "train.image_every=0",
]


def _commit() -> str:
    try:
        out = subprocess.run(
            ["git", "rev-parse", "--short", "HEAD"],
            cwd=REPO_ROOT,
            capture_output=True,
            text=True,
            timeout=10,
        )
        # What the study itself writes (results/, RESULTS.md, README's results block) does not
        # make the code that produced it dirty; any other change does.
        dirty = subprocess.run(
            ["git", "status", "--porcelain", "--", ".", ":!results", ":!RESULTS.md", ":!README.md"],
            cwd=REPO_ROOT,
            capture_output=True,
            text=True,
            timeout=10,
        )
        return (
            out.stdout.strip() + ("+dirty" if dirty.stdout.strip() else "")
            if out.returncode == 0
            else "unknown"
        )
    except (OSError, subprocess.SubprocessError):
        return "unknown"


def rel_to(path: Path | str, base: Path) -> str:
    """``path`` relative to ``base`` if it lies below it, else absolute (for links in Markdown)."""
    p, b = Path(path).resolve(), Path(base).resolve()
    return str(p.relative_to(b)) if p.is_relative_to(b) else str(p)


def machine_description() -> str:
    """The hardware and software a study ran on.

    For example ``x86_64, 2 CPU cores (model), Linux, Python 3.11.7``.
    """
    model = ""
    try:
        for line in Path("/proc/cpuinfo").read_text().splitlines():
            if line.startswith("model name"):
                model = line.split(":", 1)[1].strip()
                break
    except OSError:
        pass
    cores = len(os.sched_getaffinity(0)) if hasattr(os, "sched_getaffinity") else os.cpu_count()
    return (
        f"{platform.machine()}, {cores} CPU cores{f' ({model})' if model else ''}, "
        f"{platform.system()}, Python {platform.python_version()}"
    )


def report(
    out: Path,
    *,
    command: str,
    wall_s: float,
    results_md: Path,
    commit: str | None = None,
    readme: Path | None = None,
    bench: dict | None = None,
) -> dict:
    """Aggregate ``out/runs`` into the CSV, figures and RESULTS.md; returns a small summary.

    ``commit`` is the code the runs used, as recorded when the sweep started (never guessed
    from the current checkout); with ``readme``, the README's results block is rewritten too.
    """
    commit = commit or "unknown (not recorded)"
    runs = load_runs(out / "runs")
    if not runs:
        raise SystemExit(f"error: no finished runs (result.json) under {out / 'runs'}")
    write_csv(runs, out / "runs.csv")
    rel = lambda p: rel_to(p, results_md.parent)  # noqa: E731
    figs = {
        "ied": rel(learning_curve(runs, V.CURVES, "ied", out / "ied_curve.png")),
        "end_m": rel(learning_curve(runs, V.CURVES, "end_m", out / "end_curve.png")),
    }
    machine = machine_description()
    # A hand-written reading of the numbers (out/notes.md), kept beside the study it describes.
    notes_file = out / "notes.md"
    notes = (
        [
            "## Reading the numbers",
            "",
            *L.fill_marker(
                S.fill_marker(notes_file.read_text().strip().splitlines(), out, runs), out
            ),
        ]
        if notes_file.exists()
        else []
    )
    # The pointing-precision study, where one was run into this folder (its own command).
    sections = []
    levels = P.load_levels(out)
    if levels:
        info_file = out / P.FOLDER / "study.json"
        done = json.loads(info_file.read_text()) if info_file.exists() else {}
        sections.append(
            P.summary_markdown(
                levels,
                figure=rel(out / P.FOLDER / "precision.png"),
                wall_s=float(done.get("wall_s", float("nan"))),
                command=done.get("command", "python -m coactive_torch.experiments precision"),
            )
        )
    write_results(
        results_md,
        runs,
        sections=sections,
        command=command,
        commit=commit,
        date=dt.date.today().isoformat(),
        wall_s=wall_s,
        figures=figs,
        csv_path=rel(out / "runs.csv"),
        machine=machine,
        notes=notes,
        bench=bench,
    )
    if readme is not None:
        update_readme(
            readme,
            runs,
            command=command,
            commit=commit,
            wall_s=wall_s,
            curve=rel_to(out / "ied_curve.png", readme.parent),
            machine=machine,
        )
    info = {
        "runs": len(runs),
        "variants": sorted({r.variant for r in runs}),
        "csv": str(out / "runs.csv"),
        "results": str(results_md),
        "wall_s": round(wall_s, 1),
        "commit": commit,
        "command": command,
        "machine": machine,
        "bench_run": bench,
    }
    (out / "study.json").write_text(json.dumps(info, indent=2))
    return info


def _shown_command(argv: list[str] | None) -> str:
    """The command line as the user typed it (for RESULTS.md and study.json)."""
    return "python -m coactive_torch.experiments " + " ".join(
        shlex.quote(a) for a in (argv if argv is not None else sys.argv[1:])
    )


def main(argv: list[str] | None = None) -> int:
    """Command-line entry point; returns the exit code."""
    parser = argparse.ArgumentParser(
        prog="python -m coactive_torch.experiments",
        description=__doc__,
        formatter_class=argparse.RawDescriptionHelpFormatter,
    )
    sub = parser.add_subparsers(dest="command", required=True)
    st = sub.add_parser("study", help="run the sweep and write the results")
    st.add_argument("--seeds", type=int, default=10, help="seeds per variant (default 10)")
    st.add_argument(
        "--bench",
        type=int,
        default=1,
        metavar="N",
        help="after the sweep, time N co-active runs alone on one core (tools/bench_run.py; 0 = "
        "none)",
    )
    st.add_argument(
        "--jobs", type=int, default=2, help="parallel runs (joblib launcher; default 2)"
    )
    st.add_argument(
        "--variants", nargs="+", default=list(V.ALL), choices=list(V.ALL), metavar="NAME"
    )
    st.add_argument("--launcher", default="joblib", choices=LAUNCHERS)
    st.add_argument("--out", default="results", help="study folder (default results/)")
    st.add_argument(
        "--results-md",
        default=None,
        help="where RESULTS.md goes (default: the repo's RESULTS.md for --out results)",
    )
    st.add_argument(
        "--tiny", action="store_true", help="a seconds-long check: 2 instructions, 1 pass"
    )
    st.add_argument(
        "overrides", nargs="*", help="extra Hydra overrides for every run (e.g. train.passes=3)"
    )
    pr = sub.add_parser(
        "precision",
        help="the pointing-precision study: σ of a click × {heuristic, learned, combined} F",
    )
    pr.add_argument("--seeds", type=int, default=10, help="seeds per level and variant")
    pr.add_argument("--jobs", type=int, default=2, help="parallel runs (joblib launcher)")
    pr.add_argument("--launcher", default="joblib", choices=LAUNCHERS)
    pr.add_argument("--out", default="results", help="study folder; runs go to OUT/precision/")
    pr.add_argument(
        "--sigmas",
        type=int,
        nargs="+",
        default=list(P.SIGMAS_CM),
        metavar="CM",
        help=f"base-stop σ levels in cm (default {' '.join(map(str, P.SIGMAS_CM))})",
    )
    pr.add_argument("--tiny", action="store_true", help="a seconds-long check of the plumbing")
    pr.add_argument("overrides", nargs="*", help="extra Hydra overrides for every run")
    sd = sub.add_parser(
        "side",
        help="the side studies (the attribution variants under one change of settings each), "
        "then the study folder's report",
    )
    sd.add_argument(
        "names",
        nargs="*",
        metavar="NAME",
        help=f"side studies to run (default: all of {', '.join(S.BY_NAME)})",
    )
    sd.add_argument("--seeds", type=int, default=10, help="seeds per variant (default 10)")
    sd.add_argument("--jobs", type=int, default=2, help="parallel runs (joblib launcher)")
    sd.add_argument("--launcher", default="joblib", choices=LAUNCHERS)
    sd.add_argument("--out", default="results", help="study folder; runs go to OUT/NAME/")
    sd.add_argument("--tiny", action="store_true", help="a seconds-long check of the plumbing")
    lg = sub.add_parser(
        "language",
        help="each grounder's IED on the test split and the wild set (OUT/language.json), then "
        "the study folder's report",
    )
    lg.add_argument("--out", default="results", help="study folder (default results/)")
    lg.add_argument(
        "--checkpoints",
        nargs="*",
        default=None,
        metavar="DIR",
        help="co-active checkpoints to evaluate (default: OUT/checkpoints/coactive/seed*)",
    )
    lg.add_argument("--epochs", type=int, default=10, help="supervised perceptron epochs")
    rp = sub.add_parser("report", help="re-aggregate an existing study folder")
    rp.add_argument("--out", default="results")
    rp.add_argument("--results-md", default=None)
    args = parser.parse_args(argv)

    out = Path(args.out)
    results_md = (
        Path(args.results_md)
        if getattr(args, "results_md", None)
        else (
            REPO_ROOT / "RESULTS.md"
            if out.resolve() == (REPO_ROOT / "results").resolve()
            else out / "RESULTS.md"
        )
    )
    # The repo's README shows the main study's Table 1; other study folders leave it alone.
    # (Only for the repo's own results/ folder, and never from a --tiny check.)
    main_study = (
        out.resolve() == (REPO_ROOT / "results").resolve()
        and results_md.resolve() == (REPO_ROOT / "RESULTS.md").resolve()
    )
    readme = REPO_ROOT / "README.md" if main_study and not getattr(args, "tiny", False) else None
    if args.command == "precision":
        return _precision(args, out, argv)
    if args.command == "side":
        return _side(args, out)
    if args.command == "language":
        return _language(args, out)
    if args.command == "report":
        prev = json.loads((out / "study.json").read_text()) if (out / "study.json").exists() else {}
        info = report(
            out,
            command=prev.get("command", "python -m coactive_torch.experiments study"),
            wall_s=float(prev.get("wall_s", float("nan"))),
            results_md=results_md,
            commit=prev.get("commit"),
            readme=readme,
            bench=prev.get("bench_run"),
        )
        print(json.dumps(info))
        return 0
    extra = (TINY if args.tiny else []) + list(args.overrides)
    cmd = sweep_command(
        variants=args.variants,
        seeds=list(range(args.seeds)),
        out=out,
        jobs=args.jobs,
        launcher=args.launcher,
        extra=extra,
    )
    shown = _shown_command(argv)
    print(f"sweep: {' '.join(shlex.quote(c) for c in cmd)}", file=sys.stderr)
    commit = _commit()  # the code the runs use, before anything is edited during the sweep
    # The measured wall time is a study from scratch: no pools from an earlier study. Its runs and
    # checkpoints replace an earlier study's (a run that fails must not leave an old result behind).
    for own in (POOL_STORE, "runs", "checkpoints"):
        shutil.rmtree(out / own, ignore_errors=True)
    t0 = time.perf_counter()
    code = run_sweep(cmd, out / "sweep.log")
    wall = time.perf_counter() - t0
    shutil.rmtree(out / POOL_STORE, ignore_errors=True)
    if code != 0:
        print(f"error: the sweep failed (exit {code}); see {out / 'sweep.log'}", file=sys.stderr)
        return code
    bench = None
    if not args.tiny and args.bench > 0:
        # One run alone, measured after the sweep (not part of its time): seconds per run on one
        # core.
        from coactive_torch.experiments.bench import bench_run

        bench = bench_run(
            variant="coactive", seed=0, repeats=args.bench, overrides=tuple(args.overrides)
        )
    info = report(
        out,
        command=shown,
        wall_s=wall,
        results_md=results_md,
        commit=commit,
        readme=readme,
        bench=bench,
    )
    (out / "study.json").write_text(json.dumps(info, indent=2))
    print(json.dumps(info))
    return 0


def _language(args: argparse.Namespace, out: Path) -> int:
    """Write ``out/language.json`` (:func:`~.language.language_study`), then refresh the report."""
    from coactive_torch.world.paths import INSTRUCTIONS_DIR, SCENES_DIR

    if args.epochs < 1:
        raise SystemExit(f"error: --epochs must be ≥ 1, got {args.epochs}")
    checkpoints = (
        [Path(c) for c in args.checkpoints]
        if args.checkpoints is not None
        else sorted(
            (out / "checkpoints" / "coactive").glob("seed*"), key=lambda p: int(p.name[4:] or 0)
        )
    )
    missing = [c for c in checkpoints if not c.exists()]
    if missing:
        raise SystemExit(f"error: no checkpoint at {missing[0]}")
    study = L.language_study(
        scenes=SCENES_DIR,
        train_file=INSTRUCTIONS_DIR / "train.yaml",
        test_file=INSTRUCTIONS_DIR / "test.yaml",
        wild_file=INSTRUCTIONS_DIR / "wild.yaml",
        checkpoints=checkpoints,
        epochs=args.epochs,
    )
    # Paths as the repository names them, so the file reads the same on every machine.
    study["files"] = {k: rel_to(v, REPO_ROOT) for k, v in study["files"].items()}
    for run in study["coactive"]:
        run["checkpoint"] = rel_to(run["checkpoint"], REPO_ROOT)
    out.mkdir(parents=True, exist_ok=True)
    atomic_write_json(out / L.FILE, study)
    print("\n".join(L.language_markdown(study)))
    if (out / "study.json").exists() and load_runs(out / "runs"):
        return main(["report", "--out", str(out)])
    return 0


def _side(args: argparse.Namespace, out: Path) -> int:
    """Run the chosen side studies one after another, then refresh the study folder's report."""
    unknown = [n for n in args.names if n not in S.BY_NAME]
    if unknown:
        raise SystemExit(
            f"error: unknown side study {unknown[0]!r} (known: {', '.join(S.BY_NAME)})"
        )
    for name in args.names or list(S.BY_NAME):
        study_args = S.side_study_args(
            S.BY_NAME[name],
            out=out,
            seeds=args.seeds,
            jobs=args.jobs,
            launcher=args.launcher,
            tiny=args.tiny,
        )
        print(f"side study {name}: {' '.join(shlex.quote(a) for a in study_args)}", file=sys.stderr)
        code = main(study_args)
        if code != 0:
            return code
    if (out / "study.json").exists() and load_runs(out / "runs"):
        return main(["report", "--out", str(out)])  # the comparison table is part of it
    return 0


def _precision(args: argparse.Namespace, out: Path, argv: list[str] | None) -> int:
    """Run the pointing-precision study's levels one after another, then aggregate them."""
    if any(s < 0 for s in args.sigmas):
        raise SystemExit(f"error: --sigmas must be ≥ 0 cm, got {args.sigmas}")
    extra = (TINY if args.tiny else []) + list(args.overrides)
    cmds = P.precision_commands(
        seeds=list(range(args.seeds)),
        out=out,
        jobs=args.jobs,
        launcher=args.launcher,
        extra=extra,
        sigmas_cm=args.sigmas,
    )
    shutil.rmtree(out / P.FOLDER, ignore_errors=True)  # a study from scratch, pools included
    t0 = time.perf_counter()
    for sigma, cmd in cmds:
        print(f"sweep (σ {sigma} cm): {' '.join(shlex.quote(c) for c in cmd)}", file=sys.stderr)
        code = run_sweep(cmd, P.level_dir(out, sigma) / "sweep.log")
        if code != 0:
            log = P.level_dir(out, sigma) / "sweep.log"
            print(f"error: the σ {sigma} cm sweep failed (exit {code}); see {log}", file=sys.stderr)
            return code
    wall = time.perf_counter() - t0
    shutil.rmtree(out / P.FOLDER / "pool_store", ignore_errors=True)
    shown = _shown_command(argv)
    info = P.write_outputs(out, wall_s=wall, sigmas_cm=args.sigmas, command=shown)
    print(json.dumps(info))
    return 0


if __name__ == "__main__":
    sys.exit(main())
