"""A 2-D occupancy grid, signed distance field and height map built from pybullet rays.

The planner needs millions of "is the base free here?" answers; a pybullet query per
answer would be too slow, so this grid is precomputed once per scene from pybullet
ray casts (one vertical ray per cell) and then looked up. Tests compare its verdicts
with pybullet's own closest-point queries.
"""

from __future__ import annotations

from dataclasses import dataclass

import numpy as np
import torch
from scipy import ndimage

from coactive_torch.world.physics import PhysicsWorld


@dataclass(frozen=True)
class OccupancyGrid:
    """Top-down grid over a scene.

    Attributes:
        origin: (x, y) of cell (0, 0)'s centre.
        resolution: Cell size (m).
        height: (H, W) height of the highest surface in each cell (0 = free floor).
        occupied: (H, W) whether anything stands in the cell.
        sdf: (H, W) signed distance (m) from each cell centre to the nearest occupied
            cell's boundary; negative inside obstacles.
        body: (H, W) pybullet body index hit by each cell's ray (-1 = none).
    Row index is y, column index is x.
    """

    origin: tuple[float, float]
    resolution: float
    height: np.ndarray
    occupied: np.ndarray
    sdf: np.ndarray
    body: np.ndarray

    @classmethod
    def from_world(
        cls, world: PhysicsWorld, *, resolution: float = 0.05, pad: float = 0.3
    ) -> OccupancyGrid:
        """Cast one vertical ray per cell into ``world`` and derive the fields."""
        x0, x1, y0, y1 = world.scene.bounds
        xs = np.arange(x0 - pad, x1 + pad + 1e-9, resolution)
        ys = np.arange(y0 - pad, y1 + pad + 1e-9, resolution)
        gx, gy = np.meshgrid(xs, ys)
        heights, bodies = world.ray_down(np.column_stack([gx.ravel(), gy.ravel()]))
        height = heights.reshape(gy.shape)
        body = bodies.reshape(gy.shape)
        occupied = body >= 0
        outside = (gx < x0) | (gx > x1) | (gy < y0) | (gy > y1)
        occupied |= outside
        free_dist = ndimage.distance_transform_edt(~occupied) * resolution
        in_dist = ndimage.distance_transform_edt(occupied) * resolution
        # Cell centres: the obstacle boundary lies half a cell from the nearest occupied centre.
        sdf = np.where(occupied, -(in_dist - resolution / 2), free_dist - resolution / 2)
        return cls((float(xs[0]), float(ys[0])), resolution, height, occupied, sdf, body)

    @property
    def shape(self) -> tuple[int, int]:
        """(H, W)."""
        return self.sdf.shape

    def _index(self, x: float, y: float) -> tuple[int, int]:
        j = int(round((x - self.origin[0]) / self.resolution))  # noqa: RUF046 - round() of a numpy<2 scalar is a float
        i = int(round((y - self.origin[1]) / self.resolution))  # noqa: RUF046 - round() of a numpy<2 scalar is a float
        return i, j

    def clearance_at(self, x: float, y: float) -> float:
        """Signed distance at a point (nearest cell); -inf outside the grid. Fast scalar path."""
        i, j = self._index(x, y)
        if 0 <= i < self.sdf.shape[0] and 0 <= j < self.sdf.shape[1]:
            return float(self.sdf[i, j])
        return -np.inf

    def is_free(self, x: float, y: float, radius: float) -> bool:
        """Whether a disc of ``radius`` at (x, y) touches nothing (grid resolution)."""
        return self.clearance_at(x, y) > radius

    # ------------------------------------------------------------ torch path
    def _tensor(self, name: str, dtype: torch.dtype) -> torch.Tensor:
        cache = self.__dict__.setdefault("_torch_cache", {})
        key = (name, dtype)
        if key not in cache:
            cache[key] = torch.as_tensor(getattr(self, name), dtype=dtype)
        return cache[key]

    def _bilinear(self, field: torch.Tensor, xy: torch.Tensor) -> torch.Tensor:
        h, w = field.shape
        fx = ((xy[..., 0] - self.origin[0]) / self.resolution).clamp(0, w - 1 - 1e-4)
        fy = ((xy[..., 1] - self.origin[1]) / self.resolution).clamp(0, h - 1 - 1e-4)
        j0 = fx.detach().floor().long()
        i0 = fy.detach().floor().long()
        tx, ty = fx - j0, fy - i0
        f00 = field[i0, j0]
        f01 = field[i0, j0 + 1]
        f10 = field[i0 + 1, j0]
        f11 = field[i0 + 1, j0 + 1]
        return (f00 * (1 - tx) + f01 * tx) * (1 - ty) + (f10 * (1 - tx) + f11 * tx) * ty

    def clearance(self, xy: torch.Tensor) -> torch.Tensor:
        """Bilinear signed distance at (..., 2) points; differentiable in ``xy``."""
        return self._bilinear(self._tensor("sdf", xy.dtype), xy)
