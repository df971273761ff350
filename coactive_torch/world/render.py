"""Top-down pictures of a scene (matplotlib, headless): objects labelled, people and gaze marked."""

from __future__ import annotations

import math
from collections.abc import Sequence
from pathlib import Path

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt
import numpy as np
from matplotlib.patches import Circle, FancyArrow, Polygon

from coactive_torch.world.robot import BASE_RADIUS
from coactive_torch.world.scene import Scene

_FILL = {"furniture": "#c8a27a", "appliance": "#9aa7b4", "item": "#e2574c"}
_COLOUR_NAMES = {
    "red": "#d62728",
    "blue": "#1f77b4",
    "green": "#2ca02c",
    "yellow": "#e6c619",
    "white": "#f4f4f4",
    "black": "#222222",
    "grey": "#8c8c8c",
    "brown": "#8c564b",
    "orange": "#ff7f0e",
    "pink": "#e377c2",
    "purple": "#9467bd",
    "beige": "#e8dcc0",
    "silver": "#c0c0c0",
}


def draw_scene(
    ax: plt.Axes, scene: Scene, *, labels: bool = True, robot_start: bool = True
) -> None:
    """Draw ``scene`` from above onto ``ax``: walls, footprints, labels, people, robot start."""
    x0, x1, y0, y1 = scene.bounds
    for w in scene.all_walls():
        d = np.array(w.end) - np.array(w.start)
        n = np.array([-d[1], d[0]]) / (np.linalg.norm(d) + 1e-9) * w.thickness / 2
        corners = np.array(
            [np.array(w.start) + n, np.array(w.end) + n, np.array(w.end) - n, np.array(w.start) - n]
        )
        ax.add_patch(Polygon(corners, closed=True, fc="#555555", ec="none", zorder=1))
    # Furniture first, items on top of their supports.
    order = sorted(scene.objects, key=lambda o: (o.category.kind == "item", o.bottom_z))
    for o in order:
        face = _COLOUR_NAMES.get(o.attributes.get("colour", ""), _FILL[o.category.kind])
        alpha = 0.55 if o.category.kind != "item" else 0.95
        edge = "#333333" if o.category.collides else "#3a6ea5"
        style = "-" if o.category.collides else "--"
        ax.add_patch(
            Polygon(
                o.footprint(),
                closed=True,
                fc=face,
                ec=edge,
                alpha=alpha,
                lw=1.0,
                ls=style,
                zorder=2 + (o.category.kind == "item"),
            )
        )
        if o.category.has_front and o.category.kind != "item":
            tip = o.xy + o.front * (o.extents[0] / 2)
            ax.plot([o.xy[0], tip[0]], [o.xy[1], tip[1]], color=edge, lw=0.6, alpha=0.6, zorder=2)
        if labels:
            state = ""
            if "open" in o.state:
                state += " [open]" if o.state["open"] else " [closed]"
            if "on" in o.state:
                state += " [on]" if o.state["on"] else " [off]"
            fs = 5.5 if o.category.kind == "item" else 6.5
            # Supported things are drawn over their support: lift their label clear of it.
            dy = 0.14 if o.support is not None else (-0.1 if scene.supported_by(o.id) else 0.0)
            ax.text(
                o.xy[0],
                o.xy[1] + dy,
                o.id + state,
                ha="center",
                va="center",
                fontsize=fs,
                zorder=6,
                bbox=dict(boxstyle="round,pad=0.1", fc="white", ec="none", alpha=0.6),
            )
    for p in scene.people:
        ax.add_patch(Circle(p.xy, p.radius, fc="#f2c38f", ec="#7a4a1e", lw=1.2, zorder=4))
        f = p.facing * 0.55
        ax.add_patch(
            FancyArrow(
                p.xy[0], p.xy[1], f[0], f[1], width=0.04, head_width=0.16, color="#7a4a1e", zorder=5
            )
        )
        if p.attends_to and scene.has(p.attends_to):
            t = scene.object(p.attends_to).xy
            ax.plot([p.xy[0], t[0]], [p.xy[1], t[1]], ls=":", color="#7a4a1e", lw=1.0, zorder=3)
        if labels:
            ax.text(
                p.xy[0],
                p.xy[1] - p.radius - 0.12,
                f"{p.id}\n{p.activity} ({p.posture})",
                ha="center",
                va="top",
                fontsize=6,
                color="#7a4a1e",
                zorder=6,
            )
    if robot_start:
        rx, ry, ryaw = scene.robot_start
        draw_robot(ax, (rx, ry, ryaw), color="#2b7bba", label="robot start" if labels else None)
    ax.set_xlim(x0 - 0.3, x1 + 0.3)
    ax.set_ylim(y0 - 0.3, y1 + 0.3)
    ax.set_aspect("equal")
    ax.set_xlabel("x (m)")
    ax.set_ylabel("y (m)")
    ax.set_title(f"{scene.id} ({scene.room_type.replace('_', ' ')})", fontsize=9)


def draw_robot(
    ax: plt.Axes,
    pose: Sequence[float],
    *,
    color: str = "#2b7bba",
    label: str | None = None,
    alpha: float = 0.9,
) -> None:
    """Draw the robot's base disc and heading at ``pose`` = (x, y, yaw)."""
    x, y, yaw = pose
    ax.add_patch(
        Circle((x, y), BASE_RADIUS, fc=color, ec="black", alpha=alpha * 0.6, lw=0.8, zorder=7)
    )
    ax.plot(
        [x, x + 0.35 * math.cos(yaw)],
        [y, y + 0.35 * math.sin(yaw)],
        color="black",
        lw=1.2,
        zorder=8,
    )
    if label:
        ax.text(
            x,
            y + BASE_RADIUS + 0.08,
            label,
            ha="center",
            va="bottom",
            fontsize=6,
            color=color,
            zorder=8,
        )


def draw_path(
    ax: plt.Axes,
    xy: np.ndarray,
    *,
    color: str = "#2b7bba",
    lw: float = 1.6,
    alpha: float = 1.0,
    label: str | None = None,
    ls: str = "-",
    markers: np.ndarray | None = None,
) -> None:
    """Draw a base path (T, 2), with optional (K, 2) marker points (e.g. keyframes)."""
    xy = np.asarray(xy)
    ax.plot(xy[:, 0], xy[:, 1], color=color, lw=lw, alpha=alpha, label=label, ls=ls, zorder=9)
    if markers is not None and len(markers):
        m = np.asarray(markers)
        ax.scatter(
            m[:, 0], m[:, 1], s=18, color=color, edgecolors="black", linewidths=0.5, zorder=10
        )


def figure_for(scene: Scene, *, width: float = 7.0) -> tuple[plt.Figure, plt.Axes]:
    """A figure sized to the room's aspect ratio."""
    w, d = scene.size
    fig, ax = plt.subplots(figsize=(width, max(3.0, width * (d + 0.6) / (w + 0.6))), dpi=130)
    return fig, ax


def render_scene(scene: Scene, out: str | Path) -> Path:
    """Write a labelled top-down PNG of ``scene`` to ``out``; returns the path."""
    fig, ax = figure_for(scene)
    draw_scene(ax, scene)
    return save_figure(fig, out)


def save_figure(fig, out: str | Path) -> Path:
    """Lay out, write as PNG (creating the folder) and close a matplotlib figure.

    Returns:
        The file written: ``out``, with ``.png`` appended unless it already ends so.
    """
    out = Path(out)
    if out.suffix.lower() != ".png":
        out = out.with_name(out.name + ".png")
    out.parent.mkdir(parents=True, exist_ok=True)
    fig.tight_layout()
    fig.savefig(out, format="png")
    plt.close(fig)
    return out
