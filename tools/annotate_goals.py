"""Complete draft instructions with the domain and annotate their gold goals.

Usage:
    python tools/annotate_goals.py DRAFT.yaml --out coactive_torch/scenes/instructions/train.yaml

A draft is an instruction file whose ``gold`` lists bare action strings (the steps a
person would name); this tool inserts the steps the domain requires (NAVIGATE before
acting, OPEN before placing into a closed container), adds gold goals following
:mod:`coactive_torch.data.annotation`, and writes the finished file. The written file
is the dataset's source of truth; re-running the tool on it is a no-op for its actions.

An item whose ``gold`` is ``[]`` (nothing should be done: the scene lacks the object or
action asked for, or a stated condition does not hold) is written with ``gold: []``. The
draft's leading comment lines and its ``description`` are carried over.
"""

from __future__ import annotations

import argparse
import json
import sys
from pathlib import Path

import yaml

from coactive_torch.data.annotation import annotate_goals
from coactive_torch.data.instructions import load_instruction_file
from coactive_torch.errors import DataError
from coactive_torch.world.categories import load_vocabulary
from coactive_torch.world.context import SceneContext
from coactive_torch.world.paths import SCENES_DIR
from coactive_torch.world.scene_io import load_scene
from coactive_torch.yaml_io import read_yaml

HEADER = "gold goals annotated by tools/annotate_goals.py; this file is the source of truth."


def _flow(seq):
    return yaml.dump(seq, default_flow_style=True, width=1000).strip()


def main(argv: list[str] | None = None) -> int:
    parser = argparse.ArgumentParser(
        description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter
    )
    parser.add_argument("draft")
    parser.add_argument("--out", required=True)
    parser.add_argument("--scenes", default=str(SCENES_DIR))
    args = parser.parse_args(argv)
    try:
        items = load_instruction_file(args.draft, require_goals=False)
    except DataError as exc:
        print(f"error: {exc}", file=sys.stderr)
        return 2
    doc = read_yaml(args.draft)
    # The scenes folder's own categories (as `data check` and training read them), else ours.
    categories = Path(args.scenes) / "categories.yaml"
    vocab = load_vocabulary(categories if categories.exists() else None)
    contexts: dict[str, SceneContext] = {}
    lines = [f"# {Path(args.out).name}: {HEADER}"]
    for line in Path(args.draft).read_text().splitlines():
        if not line.startswith("#"):
            break
        if HEADER not in line:  # the draft's own comments, not an earlier run's header
            lines.append(line)
    lines.append(f"split: {doc['split']}")
    if doc.get("description") is not None:
        lines.append(f"description: {json.dumps(str(doc['description']))}")
    lines.append("instructions:")
    failed = 0
    for ins, raw in zip(items, doc["instructions"], strict=True):
        sid = ins.task.scene_id
        if sid not in contexts:
            contexts[sid] = SceneContext(load_scene(Path(args.scenes) / f"{sid}.yaml", vocab))
        ctx = contexts[sid]
        try:
            seq = list(ctx.domain.complete(list(ins.gold_sequence)))
            violations = ctx.domain.check(seq)
            if violations:
                raise ValueError(f"{violations[0].action}: {violations[0].reason}")
            goals = annotate_goals(ctx, seq)
        except (ValueError, KeyError) as exc:
            print(f"error: {args.draft}: {ins.where} ({ins.id}): {exc}", file=sys.stderr)
            failed += 1
            continue
        lines.append(f"  - id: {ins.id}")
        lines.append(f"    scene: {sid}")
        lines.append(f"    text: {json.dumps(ins.task.text)}")
        if raw.get("tags"):
            lines.append(f"    tags: {_flow(list(raw['tags']))}")
        if raw.get("note"):
            lines.append(f"    note: {json.dumps(str(raw['note']))}")
        lines.append("    gold:" if seq else "    gold: []")
        for a, g in zip(seq, goals, strict=True):
            lines.append(f'      - {{action: "{a}", goal: {list(g)}}}')
    for c in contexts.values():
        c.close()
    Path(args.out).parent.mkdir(parents=True, exist_ok=True)
    Path(args.out).write_text("\n".join(lines) + "\n")
    print(f"wrote {args.out} ({len(items) - failed} instructions, {failed} failed)")
    return 1 if failed else 0


if __name__ == "__main__":
    sys.exit(main())
