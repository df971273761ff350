"""Edits a person can make to a shown trajectory, in the top-down view.

These are the only ways a correction is formed — by the simulated users and by the
interactive page alike: drag a stop (keyframe) across the floor, drag one waypoint,
add a stop, remove one, or make a stop do something else (put the hand on a handle). Drags move the
base in (x, y); the waypoints around the dragged one follow smoothly so the path stays a path. Every
edit returns a new :class:`Trajectory` and leaves its input untouched.
"""

from __future__ import annotations

import torch

from coactive_torch.world.trajectory import Trajectory


def _smoothstep(t: torch.Tensor) -> torch.Tensor:
    return t * t * (3 - 2 * t)


def drag_stop(trajectory: Trajectory, stop: int, delta_xy: torch.Tensor) -> Trajectory:
    """Move stop ``stop`` by ``delta_xy`` (2,); its segment bends toward it, the next one away.

    Waypoints of the stop's own segment move by a weight rising smoothly from 0 at the
    segment's start to 1 at the stop; the following segment's weight falls back to 0
    at its end, so every other stop stays where it was.
    """
    q = trajectory.q.detach().clone()
    delta = torch.as_tensor(delta_xy, dtype=q.dtype).reshape(2)
    a, b = trajectory.segment_bounds(stop)
    n = b - a
    if n > 0:
        w = _smoothstep(torch.arange(1, n + 1, dtype=q.dtype) / n)
        q[a + 1 : b + 1, 0:2] += w[:, None] * delta
    else:
        q[b, 0:2] += delta
    if stop + 1 < trajectory.num_segments:
        c, d = trajectory.segment_bounds(stop + 1)
        m = d - c
        w = 1 - _smoothstep(torch.arange(1, m + 1, dtype=q.dtype) / m)
        q[c + 1 : d + 1, 0:2] += w[:, None] * delta
    return trajectory.with_q(q)


def drag_waypoint(
    trajectory: Trajectory, index: int, delta_xy: torch.Tensor, *, width: float = 2.5
) -> Trajectory:
    """Move waypoint ``index`` by ``delta_xy`` (2,).

    Neighbours in its segment follow (Gaussian, ``width`` waypoints).

    Stops stay fixed: the displacement fades to zero at the segment's ends. A stop
    itself cannot be dragged this way (use :func:`drag_stop`).
    """
    if index in trajectory.keyframes or index == 0:
        raise ValueError(f"waypoint {index} is a stop or the start; use drag_stop")
    seg = next(i for i, k in enumerate(trajectory.keyframes) if k > index)
    a, b = trajectory.segment_bounds(seg)
    q = trajectory.q.detach().clone()
    idx = torch.arange(a, b + 1, dtype=q.dtype)
    w = torch.exp(-0.5 * ((idx - index) / width) ** 2)
    # Pin the segment's ends: scale so the weight is 0 at a and b, 1 at index.
    ramp = torch.minimum((idx - a) / max(index - a, 1), (b - idx) / max(b - index, 1)).clamp(0, 1)
    w = w * ramp
    w = w / w.max().clamp_min(1e-9)
    q[a : b + 1, 0:2] += w[:, None] * torch.as_tensor(delta_xy, dtype=q.dtype).reshape(1, 2)
    return trajectory.with_q(q)


def insert_stop(
    trajectory: Trajectory, after: int, configs: torch.Tensor, *, steps: int = 8
) -> Trajectory:
    """Add a stop after stop ``after`` (-1 = before the first).

    Args:
        trajectory: The shown trajectory.
        after: Index of the stop the new one follows; -1 inserts it first.
        configs: (n, 9) waypoints ending at the new stop (e.g. a reach then the gripper
            change); the robot moves there in ``steps`` interpolated waypoints.
        steps: Waypoints of the approach from the previous stop.

    The segment that followed ``after`` now starts from the new stop and blends back
    onto its original waypoints by its end.
    """
    configs = torch.as_tensor(configs, dtype=trajectory.q.dtype).reshape(-1, trajectory.q.shape[1])
    segs = trajectory.segments()
    if trajectory.num_waypoints == 1:
        segs = []  # the robot stood still: the new stop is all there is
    start = trajectory.q[trajectory.keyframes[after]] if after >= 0 else trajectory.q[0]
    t = torch.linspace(0, 1, steps + 1, dtype=start.dtype)[1:, None]
    approach = torch.cat(
        [start[None], start[None] + t * (configs[0] - start)[None], configs[1:]], dim=0
    )
    new: list[torch.Tensor] = []
    if after < 0:
        # A stop before the first one: the trajectory starts at the old start.
        new.append(approach)
        rest = segs
    else:
        new.extend(segs[: after + 1])
        new.append(approach)
        rest = segs[after + 1 :]
    if rest:
        first = rest[0].clone()
        m = first.shape[0] - 1
        w = 1 - _smoothstep(torch.arange(0, m + 1, dtype=first.dtype) / max(m, 1))
        first = first + w[:, None] * (configs[-1] - first[0])[None]
        first[0] = configs[-1]
        new.append(first)
        new.extend(rest[1:])
    return Trajectory.from_segments(new)


def replace_stop(trajectory: Trajectory, stop: int, configs: torch.Tensor) -> Trajectory:
    """Make stop ``stop`` do something else: its last waypoints become ``configs`` (n, 9).

    Like grabbing the robot's hand at a stop and putting it on a handle. The following
    segment starts from the new stop and blends back onto its own waypoints.
    """
    configs = torch.as_tensor(configs, dtype=trajectory.q.dtype).reshape(-1, trajectory.q.shape[1])
    segs = [s.clone() for s in trajectory.segments()]
    seg = segs[stop]
    n = configs.shape[0]
    if seg.shape[0] <= n:
        seg = torch.cat([seg[:1], configs], dim=0)
    else:
        seg = torch.cat([seg[:-n], configs], dim=0)
    segs[stop] = seg
    if stop + 1 < len(segs):
        nxt = segs[stop + 1]
        m = nxt.shape[0] - 1
        w = 1 - _smoothstep(torch.arange(0, m + 1, dtype=nxt.dtype) / max(m, 1))
        nxt = nxt + w[:, None] * (configs[-1] - nxt[0])[None]
        nxt[0] = configs[-1]
        segs[stop + 1] = nxt
    return Trajectory.from_segments(segs)


def delete_stop(trajectory: Trajectory, stop: int) -> Trajectory:
    """Remove stop ``stop``: its segment and the next merge.

    Removing the last stop ends the trajectory early.
    """
    if trajectory.num_segments == 1:
        # Nothing left to do but stand still at the start.
        return Trajectory(trajectory.q[:1].detach().clone(), (0,))
    kf = list(trajectory.keyframes)
    if stop == len(kf) - 1:
        end = kf[-2]
        return Trajectory(trajectory.q[: end + 1].detach().clone(), tuple(kf[:-1]))
    del kf[stop]
    return Trajectory(trajectory.q.detach().clone(), tuple(kf))
