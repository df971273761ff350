"""The language study: each grounder on the test split and on the wild set, IED.

Untrained (with and without the lexical prior), supervised on the train split (projected,
unprojected, and without the noun template) and the study's co-active checkpoints, each scored
on the test split and on ``scenes/instructions/wild.yaml``; for the untrained grounders also the
abstention rate on the wild set's out-of-vocabulary requests and the IED per phenomenon (the
instructions' tags). :func:`language_study` computes it (``python -m coactive_torch.experiments
language``, written to ``OUT/language.json``); :func:`language_markdown` renders that file where
``OUT/notes.md`` holds the line :data:`MARKER`, so a report never needs the checkpoints again.
"""

from __future__ import annotations

import json
import subprocess
import sys
import tempfile
from collections.abc import Sequence
from pathlib import Path

import numpy as np

from coactive_torch.experiments.aggregate import mean_ci

MARKER = "<!-- language table -->"
"""The line of ``notes.md`` that the language tables replace (its indentation is kept)."""
FILE = "language.json"
OUT_OF_VOCABULARY = "out_of_vocabulary"
GROUNDERS = (
    ("untrained_no_prior", "untrained, no lexical prior", {"lexical_prior": None}, False),
    ("untrained", "untrained (the default grounder)", {}, False),
    ("supervised", "supervised on the train split ({epochs} epochs, projected)", {}, True),
    (
        "supervised_unprojected",
        "supervised, unprojected (`keep_signs=False`, no radius)",
        {"keep_signs": False, "global_radius": None},
        True,
    ),
    (
        "supervised_no_noun_template",
        "supervised, no noun template (`noun_template=False`)",
        {"noun_template": False},
        True,
    ),
)
"""(key, row label, ``LanguageGrounder`` arguments, trained on the train split)."""
TAG_LABELS = {
    "conditional": "conditionals",
    "relation": "relations",
    "typo": "typos",
    "verb_as_noun": "verbs read as nouns",
    "landmark_less": "landmark-less goals",
    "plural": "plurals",
    "unknown_synonym": "unknown synonyms",
    "negation": "negation",
    "noun_as_verb": "nouns as verbs",
    "chatty": "chatty",
    "terse": "terse",
    OUT_OF_VOCABULARY: "out of vocabulary",
}


def checkpoint_ied(checkpoint: Path, instruction_file: Path | None = None) -> float:
    """IED of a training checkpoint as ``python -m coactive_torch.eval`` reports it.

    On the run's own test split, or on ``instruction_file``'s (another dataset on purpose).

    Raises:
        RuntimeError: if the evaluation fails (its stderr's tail in the message).
    """
    with tempfile.TemporaryDirectory(prefix="eval_") as tmp:
        cmd = [
            sys.executable,
            "-m",
            "coactive_torch.eval",
            f"checkpoint={checkpoint}",
            f"hydra.run.dir={tmp}",
        ]
        if instruction_file is not None:
            cmd.append(f"data.instruction_files=[{instruction_file}]")
        res = subprocess.run(cmd, capture_output=True, text=True)
    if res.returncode != 0:
        raise RuntimeError(f"{' '.join(cmd)} failed:\n{res.stderr[-2000:]}")
    return float(json.loads(res.stdout.strip().splitlines()[-1])["ied"])


def _ieds(grounder, items, context) -> list[float]:
    from coactive_torch.metrics.sequence import ied

    return [
        ied(grounder.ground(i.task, context(i.task.scene_id), k=1).best.sequence, i.gold_sequence)
        for i in items
    ]


def language_study(
    *,
    scenes: Path,
    train_file: Path,
    test_file: Path,
    wild_file: Path,
    checkpoints: Sequence[Path] = (),
    epochs: int = 10,
    lr: float = 1.0,
    seed: int = 0,
) -> dict:
    """Every grounder's IED on ``test_file`` and ``wild_file`` (see the module docstring).

    Args:
        scenes: The scene folder.
        train_file: Instructions supervised training reads.
        test_file: The test split's instructions.
        wild_file: The wild set's instructions.
        checkpoints: Co-active training checkpoints, each evaluated on the test split (its run's
            final evaluation, again) and on the wild set by ``python -m coactive_torch.eval``
            (:func:`checkpoint_ied`).
        epochs: The supervised perceptron's passes (``language evaluate``'s default 10).
        lr: Its step size.
        seed: Its shuffling seed.

    Returns:
        A JSON-ready dict: per grounder ``test``/``wild`` IED (and, untrained, per-tag wild
        IED and abstentions); ``coactive`` per checkpoint.
    """
    import torch

    from coactive_torch.data.dataset import load_dataset
    from coactive_torch.language.model import LanguageGrounder
    from coactive_torch.language.supervised import train_supervised

    torch.set_num_threads(1)
    files = [Path(train_file), Path(test_file), Path(wild_file)]
    ds = load_dataset(scenes, files)
    try:
        every = [*ds.train, *ds.test]
        train, test, wild = ([i for i in every if Path(i.source) == f] for f in files)
        out: dict = {
            "files": {"train": str(files[0]), "test": str(files[1]), "wild": str(files[2])},
            "dataset_fingerprint": ds.fingerprint(),
            "epochs": epochs,
            "grounders": {},
        }
        for key, label, kwargs, trained in GROUNDERS:
            grounder = LanguageGrounder(**kwargs)
            if trained:
                train_supervised(grounder, train, ds, epochs=epochs, lr=lr, seed=seed)
            test_ieds, wild_ieds = (
                _ieds(grounder, test, ds.context),
                _ieds(grounder, wild, ds.context),
            )
            row = {
                "label": label.format(epochs=epochs),
                "test": float(np.mean(test_ieds)),
                "wild": float(np.mean(wild_ieds)),
            }
            if not trained:
                row["wild_by_tag"] = {
                    tag: float(
                        np.mean([v for i, v in zip(wild, wild_ieds, strict=True) if tag in i.tags])
                    )
                    for tag in sorted({t for i in wild for t in i.tags})
                }
                oov = [i for i in wild if OUT_OF_VOCABULARY in i.tags]
                row["abstained"] = sum(
                    not grounder.ground(i.task, ds.context(i.task.scene_id)).understood for i in oov
                )
                row["out_of_vocabulary"] = len(oov)
            out["grounders"][key] = row
    finally:
        ds.close()
    out["coactive"] = [
        {
            "checkpoint": str(ck),
            "test": checkpoint_ied(ck),
            "wild": checkpoint_ied(ck, Path(wild_file).resolve()),
        }
        for ck in checkpoints
    ]
    return out


def language_markdown(study: dict, *, indent: str = "") -> list[str]:
    """The language tables of a :func:`language_study` result."""
    # In the order of GROUNDERS (the file's keys are sorted), then any others it holds.
    order = [k for k, *_ in GROUNDERS] + sorted(
        set(study["grounders"]) - {k for k, *_ in GROUNDERS}
    )
    rows = [study["grounders"][k] for k in order if k in study["grounders"]]
    lines = ["| grounder | test | wild |", "|---|---|---|"]
    for row in rows:
        lines.append(f"| {row['label']} | {row['test']:.1f} | {row['wild']:.1f} |")
    runs = study.get("coactive") or []
    if runs:
        test = mean_ci([r["test"] for r in runs])
        wild = mean_ci([r["wild"] for r in runs])
        lines.append(
            f"| co-active (this study's {len(runs)} checkpoints) | {test[0]:.1f} ± {test[1]:.1f} "
            f"| {wild[0]:.1f} ± {wild[1]:.1f} (min {min(r['wild'] for r in runs):.1f}, max "
            f"{max(r['wild'] for r in runs):.1f}) |"
        )
    untrained = [r for r in rows if "wild_by_tag" in r]
    if untrained:
        tags = sorted({t for r in untrained for t in r["wild_by_tag"]})
        lines += [
            "",
            "| wild, per phenomenon (IED) | " + " | ".join(r["label"] for r in untrained) + " |",
            "|---|" + "---|" * len(untrained),
        ]
        for tag in tags:
            cells = [f"{r['wild_by_tag'].get(tag, float('nan')):.1f}" for r in untrained]
            lines.append(f"| {TAG_LABELS.get(tag, tag)} | " + " | ".join(cells) + " |")
        cells = [
            f"{r['abstained']} of {r['out_of_vocabulary']} "
            f"({100 * r['abstained'] / max(r['out_of_vocabulary'], 1):.0f} %)"
            for r in untrained
        ]
        lines.append("| out-of-vocabulary requests abstained on | " + " | ".join(cells) + " |")
    return [f"{indent}{line}" if line else "" for line in lines]


def fill_marker(notes: Sequence[str], out: Path) -> list[str]:
    """``notes`` with the line :data:`MARKER` replaced by the tables of ``out/language.json``.

    Without that file the marker line is dropped.
    """
    path = Path(out) / FILE
    study = json.loads(path.read_text()) if path.exists() else None
    filled: list[str] = []
    for line in notes:
        if line.strip() != MARKER:
            filled.append(line)
        elif study is not None:
            indent = line[: len(line) - len(line.lstrip())]
            filled += language_markdown(study, indent=indent)
    return filled
