"""A scene's people and objects as torch tensors, for the batched trajectory features.

Built once per scene and dtype (see ``PlanningWorkspace.tensors``). Activity-dependent
constants live here: how sensitive a person doing something is to a robot nearby, and
how large their personal space is (the dataset's goal convention in
``data/annotation.py`` uses 1.5 m for sleeping people and 1.0 m otherwise).
"""

from __future__ import annotations

from collections.abc import Mapping
from dataclasses import dataclass

import torch

from coactive_torch.world.action_sites import footprint_owner
from coactive_torch.world.occupancy import OccupancyGrid
from coactive_torch.world.scene import Scene

ACTIVITY_SENSITIVITY: Mapping[str, float] = {
    "sleeping": 2.0,
    "reading": 1.5,
    "working": 1.3,
    "resting": 1.2,
    "watching_tv": 1.0,
    "eating": 1.0,
    "talking": 0.8,
    "cooking": 0.7,
}
"""How much a robot nearby disturbs a person by activity (1 = neutral; unknown activities 1)."""
PERSONAL_RADIUS: Mapping[str, float] = {"sleeping": 1.5}
"""Personal-space radius (m) by activity; 1.0 m otherwise."""
DEFAULT_PERSONAL_RADIUS = 1.0


@dataclass(frozen=True)
class SceneTensors:
    """Torch views of a scene (all on CPU, one dtype).

    Attributes:
        grid: The occupancy grid (its ``clearance`` is the differentiable SDF).
        person_xy: (P, 2) positions.
        person_facing: (P, 2) unit facing directions.
        person_radius: (P,) body radius.
        person_sensitivity: (P,) :data:`ACTIVITY_SENSITIVITY` of their activity.
        person_personal: (P,) personal-space radius.
        attends: (P,) whether they attend to an object in the scene.
        attend_xy: (P, 2) what they attend to (their own position if nothing).
        fragile_xy: (M, 2) footprint centres of fragile objects.
        fragile_cs: (M, 2) (cos, sin) of their yaw.
        fragile_half: (M, 2) footprint half extents.
        obj_ids: Ids of all objects, in scene order.
        obj_center: (N, 3) box centres.
        obj_half: (N, 3) half extents.
        obj_cs: (N, 2) (cos, sin) of yaw.
        owner: (N,) index of each object's footprint owner (itself for furniture).
        has_front: (N,) whether the object's category has a front.
    """

    grid: OccupancyGrid
    person_xy: torch.Tensor
    person_facing: torch.Tensor
    person_radius: torch.Tensor
    person_sensitivity: torch.Tensor
    person_personal: torch.Tensor
    attends: torch.Tensor
    attend_xy: torch.Tensor
    fragile_xy: torch.Tensor
    fragile_cs: torch.Tensor
    fragile_half: torch.Tensor
    obj_ids: tuple[str, ...]
    obj_center: torch.Tensor
    obj_half: torch.Tensor
    obj_cs: torch.Tensor
    owner: torch.Tensor
    has_front: torch.Tensor

    @classmethod
    def from_scene(
        cls, scene: Scene, grid: OccupancyGrid, dtype: torch.dtype = torch.float32
    ) -> SceneTensors:
        """Collect the tensors of ``scene``."""

        def t(x, dt=dtype) -> torch.Tensor:
            return torch.tensor(x, dtype=dt)

        people = scene.people
        attend = []
        for p in people:
            if p.attends_to and scene.has(p.attends_to):
                attend.append((True, tuple(scene.object(p.attends_to).xy)))
            else:
                attend.append((False, tuple(p.position)))
        fragile = [o for o in scene.objects if o.fragile]
        objs = scene.objects
        index = {o.id: i for i, o in enumerate(objs)}
        return cls(
            grid=grid,
            person_xy=t([tuple(p.position) for p in people]).reshape(-1, 2),
            person_facing=t([tuple(p.facing) for p in people]).reshape(-1, 2),
            person_radius=t([p.radius for p in people]),
            person_sensitivity=t([ACTIVITY_SENSITIVITY.get(p.activity, 1.0) for p in people]),
            person_personal=t(
                [PERSONAL_RADIUS.get(p.activity, DEFAULT_PERSONAL_RADIUS) for p in people]
            ),
            attends=t([a for a, _ in attend], torch.bool),
            attend_xy=t([xy for _, xy in attend]).reshape(-1, 2),
            fragile_xy=t([tuple(o.xy) for o in fragile]).reshape(-1, 2),
            fragile_cs=t([(float(o.front[0]), float(o.front[1])) for o in fragile]).reshape(-1, 2),
            fragile_half=t([(o.extents[0] / 2, o.extents[1] / 2) for o in fragile]).reshape(-1, 2),
            obj_ids=tuple(o.id for o in objs),
            obj_center=t([tuple(o.center) for o in objs]).reshape(-1, 3),
            obj_half=t([tuple(e / 2 for e in o.extents) for o in objs]).reshape(-1, 3),
            obj_cs=t([(float(o.front[0]), float(o.front[1])) for o in objs]).reshape(-1, 2),
            owner=t([index[footprint_owner(scene, o).id] for o in objs], torch.long),
            has_front=t([o.category.has_front for o in objs], torch.bool),
        )

    @property
    def num_people(self) -> int:
        """P."""
        return int(self.person_xy.shape[0])
