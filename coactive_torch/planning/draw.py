"""Top-down pictures of a plan: every segment's ranked candidates over the scene."""

from __future__ import annotations

from pathlib import Path

import numpy as np

from coactive_torch.planning.cost.kinematics import gripper_positions
from coactive_torch.planning.planner import PlanResult
from coactive_torch.world.render import draw_path, draw_robot, draw_scene, figure_for, save_figure
from coactive_torch.world.scene import Scene

_SEGMENT_COLOURS = (
    "#1f77b4",
    "#d62728",
    "#2ca02c",
    "#9467bd",
    "#ff7f0e",
    "#8c564b",
    "#e377c2",
    "#17becf",
)


def draw_plan(
    result: PlanResult, scene: Scene, out: str | Path, *, title: str | None = None
) -> Path:
    """Write a PNG of ``result``: per segment, the chosen candidate bold and the others faint.

    Base paths are drawn as lines (dotted: a candidate that does not attain its goal),
    the gripper's path where the arm moves as a fine dotted line, the final gripper
    position as a cross; the legend names each segment's action and chosen cost.
    """
    fig, ax = figure_for(scene, width=8.0)
    draw_scene(ax, scene)
    for i, sp in enumerate(result.segments):
        colour = _SEGMENT_COLOURS[i % len(_SEGMENT_COLOURS)]
        q = sp.candidates.detach().double()
        for c in range(len(q) - 1, -1, -1):
            chosen = c == sp.chosen
            xy = q[c, :, 0:2].numpy()
            label = f"{i + 1}. {sp.action}  cost {float(sp.costs[c]):.2f}" + (
                "" if sp.reached[c] else " (not reached)"
            )
            draw_path(
                ax,
                xy,
                color=colour,
                lw=2.2 if chosen else 0.9,
                alpha=1.0 if chosen else 0.35,
                label=label if chosen else None,
                ls="-" if sp.reached[c] else ":",
            )
            if chosen:
                g = gripper_positions(q[c]).numpy()
                # The gripper's own path where the arm moves (it rides along with the base
                # otherwise).
                arm_moves = (q[c, 1:, 3:8] - q[c, :-1, 3:8]).abs().max(dim=-1).values.numpy() > 1e-4
                for t in np.nonzero(arm_moves)[0]:
                    ax.plot(
                        g[t : t + 2, 0],
                        g[t : t + 2, 1],
                        ls=(0, (1, 1.5)),
                        color=colour,
                        lw=1.0,
                        zorder=9,
                    )
                draw_robot(ax, q[c, -1, 0:3].tolist(), color=colour, alpha=0.8)
                ax.scatter([g[-1, 0]], [g[-1, 1]], marker="x", s=30, color=colour, zorder=11)
    ax.legend(loc="upper left", fontsize=6, framealpha=0.8)
    ax.set_title(
        title or " ".join(str(a) for a in result.sequence) or f"{scene.id}: empty plan", fontsize=8
    )
    return save_figure(fig, out)
