"""The scene model: a room, its objects (with category, attributes, pose, state) and people.

Geometry conventions: metres and radians; z is up; the floor is z = 0. Every object
is an oriented box: ``center`` is the box centre, ``yaw`` its rotation about z and
``extents`` its full size along its local x, y, z axes. An object's *front* is its
local +x axis (where a sofa's seat faces, where a fridge door opens).
"""

from __future__ import annotations

import math
from collections.abc import Mapping
from dataclasses import dataclass, field
from functools import cached_property

import numpy as np

from coactive_torch.world.categories import Category


@dataclass(frozen=True)
class SceneObject:
    """A piece of furniture, an appliance or a small item.

    Attributes:
        id: Unique within the scene (``mug_1``).
        category: Its :class:`Category`.
        attributes: ``colour``/``size``/``material`` → value.
        center: (3,) box centre in the world frame.
        yaw: Rotation about z (rad).
        extents: (3,) full box size along the local axes.
        state: Articulation/state flags: ``open`` for openable, ``on`` for switchable.
        support: ``("on", "table_1")`` or ``("in", "fridge_1")`` or ``None``.
        fragile: Whether carrying things over it is risky.
    """

    id: str
    category: Category
    attributes: Mapping[str, str]
    center: tuple[float, float, float]
    yaw: float
    extents: tuple[float, float, float]
    state: Mapping[str, bool] = field(default_factory=dict)
    support: tuple[str, str] | None = None
    fragile: bool = False

    @property
    def xy(self) -> np.ndarray:
        """(2,) footprint centre."""
        return np.array(self.center[:2], dtype=float)

    @property
    def top_z(self) -> float:
        """Height of the top face."""
        return self.center[2] + self.extents[2] / 2

    @property
    def bottom_z(self) -> float:
        """Height of the bottom face."""
        return self.center[2] - self.extents[2] / 2

    @property
    def front(self) -> np.ndarray:
        """(2,) unit vector of the local +x axis in the world frame."""
        return np.array([math.cos(self.yaw), math.sin(self.yaw)])

    @property
    def side(self) -> np.ndarray:
        """(2,) unit vector of the local +y axis in the world frame."""
        return np.array([-math.sin(self.yaw), math.cos(self.yaw)])

    def footprint(self) -> np.ndarray:
        """(4, 2) corners of the footprint, counter-clockwise."""
        hx, hy = self.extents[0] / 2, self.extents[1] / 2
        local = np.array([[hx, hy], [-hx, hy], [-hx, -hy], [hx, -hy]])
        rot = np.array(
            [[math.cos(self.yaw), -math.sin(self.yaw)], [math.sin(self.yaw), math.cos(self.yaw)]]
        )
        return local @ rot.T + self.xy

    def to_local_xy(self, points: np.ndarray) -> np.ndarray:
        """World (..., 2) points in this object's footprint frame."""
        d = np.asarray(points, dtype=float) - self.xy
        c, s = math.cos(self.yaw), math.sin(self.yaw)
        return np.stack([d[..., 0] * c + d[..., 1] * s, -d[..., 0] * s + d[..., 1] * c], axis=-1)

    def contains_xy(self, points: np.ndarray, margin: float = 0.0) -> np.ndarray:
        """Whether (..., 2) points lie in the footprint grown by ``margin``."""
        loc = self.to_local_xy(points)
        return (np.abs(loc[..., 0]) <= self.extents[0] / 2 + margin) & (
            np.abs(loc[..., 1]) <= self.extents[1] / 2 + margin
        )

    def distance_xy(self, points: np.ndarray) -> np.ndarray:
        """Distance (m) from (..., 2) points to the footprint (0 inside)."""
        loc = np.abs(self.to_local_xy(points))
        dx = np.maximum(loc[..., 0] - self.extents[0] / 2, 0.0)
        dy = np.maximum(loc[..., 1] - self.extents[1] / 2, 0.0)
        return np.hypot(dx, dy)

    def distance_3d(self, points: np.ndarray) -> np.ndarray:
        """Distance (m) from (..., 3) points to the box (0 inside)."""
        points = np.asarray(points, dtype=float)
        loc = np.abs(self.to_local_xy(points[..., :2]))
        dx = np.maximum(loc[..., 0] - self.extents[0] / 2, 0.0)
        dy = np.maximum(loc[..., 1] - self.extents[1] / 2, 0.0)
        dz = np.maximum(np.abs(points[..., 2] - self.center[2]) - self.extents[2] / 2, 0.0)
        return np.sqrt(dx**2 + dy**2 + dz**2)

    def is_(self, affordance: str) -> bool:
        """Whether the object's category has ``affordance``."""
        return self.category.can(affordance)


PERSON_SHAPES: Mapping[str, tuple[float, float]] = {
    # posture → (radius, height) of the cylinder a person occupies
    "standing": (0.25, 1.70),
    "sitting": (0.30, 1.25),
    "lying": (0.35, 0.30),
}


@dataclass(frozen=True)
class Person:
    """A person in the scene: where they are, which way they face, what they do.

    Attributes:
        id: Unique within the scene (``person_1``).
        xy: (2,) position on the floor.
        yaw: Facing direction (rad).
        activity: ``watching_tv``, ``reading``, ``cooking``, ``sleeping``, ...
        posture: ``standing``, ``sitting`` or ``lying``.
        attends_to: Id of the object their activity is directed at, if any.
        elevation: Height of the person's lowest point (a lying person is on a bed).
    """

    id: str
    xy: tuple[float, float]
    yaw: float
    activity: str
    posture: str
    attends_to: str | None = None
    elevation: float = 0.0

    @property
    def position(self) -> np.ndarray:
        """(2,) position."""
        return np.array(self.xy, dtype=float)

    @property
    def facing(self) -> np.ndarray:
        """(2,) unit facing direction."""
        return np.array([math.cos(self.yaw), math.sin(self.yaw)])

    @property
    def radius(self) -> float:
        """Radius of the body's footprint."""
        return PERSON_SHAPES[self.posture][0]

    @property
    def height(self) -> float:
        """Height of the body."""
        return PERSON_SHAPES[self.posture][1]


@dataclass(frozen=True)
class Wall:
    """A straight wall segment (interior partitions; the room's outline makes its own).

    Attributes:
        start: (2,) one end of the centre line.
        end: (2,) the other end.
        thickness: Full thickness (m).
        height: Height (m).
    """

    start: tuple[float, float]
    end: tuple[float, float]
    thickness: float = 0.1
    height: float = 2.4

    @property
    def length(self) -> float:
        """Length of the centre line."""
        return float(math.dist(self.start, self.end))

    @property
    def center(self) -> tuple[float, float]:
        """Midpoint of the centre line."""
        return ((self.start[0] + self.end[0]) / 2, (self.start[1] + self.end[1]) / 2)

    @property
    def yaw(self) -> float:
        """Direction of the centre line."""
        return math.atan2(self.end[1] - self.start[1], self.end[0] - self.start[0])


@dataclass(frozen=True)
class Scene:
    """A household room: bounds, walls, objects, people and the robot's start pose.

    Attributes:
        id: Scene identifier, equal to its file's stem.
        room_type: ``living_room``, ``bedroom`` or ``kitchen``.
        bounds: (xmin, xmax, ymin, ymax) of the room's free interior.
        walls: Interior wall segments; the outline walls are implied by ``bounds``.
        objects: Everything in the room, in file order.
        people: The people in the room.
        robot_start: (x, y, yaw) where the robot starts.
        description: Free text from the file.
        source: The file the scene was loaded from.
    """

    id: str
    room_type: str
    bounds: tuple[float, float, float, float]
    walls: tuple[Wall, ...]
    objects: tuple[SceneObject, ...]
    people: tuple[Person, ...]
    robot_start: tuple[float, float, float]
    description: str = ""
    source: str = "<memory>"

    @cached_property
    def _by_id(self) -> dict[str, SceneObject]:
        return {o.id: o for o in self.objects}

    @cached_property
    def stop_objects(self) -> tuple[SceneObject, ...]:
        """The objects a stop of the robot can be about (what a click near it may mean), in order.

        Every item, and every piece of furniture with a collision body; wall fixtures without
        one (a window, a door) are left out.
        """
        return tuple(o for o in self.objects if o.category.collides or o.category.kind == "item")

    def object(self, object_id: str) -> SceneObject:
        """The object ``object_id``; ``KeyError`` if the scene lacks it."""
        try:
            return self._by_id[object_id]
        except KeyError:
            raise KeyError(f"scene {self.id!r} has no object {object_id!r}") from None

    def has(self, object_id: str) -> bool:
        """Whether an object with this id exists."""
        return object_id in self._by_id

    def person(self, person_id: str) -> Person:
        """The person ``person_id``."""
        for p in self.people:
            if p.id == person_id:
                return p
        raise KeyError(f"scene {self.id!r} has no person {person_id!r}")

    def supported_by(self, object_id: str) -> tuple[SceneObject, ...]:
        """Objects standing on or inside ``object_id``."""
        return tuple(o for o in self.objects if o.support is not None and o.support[1] == object_id)

    def outline_walls(self, thickness: float = 0.1, height: float = 2.4) -> tuple[Wall, ...]:
        """The four walls enclosing ``bounds`` (centre lines just outside the interior)."""
        x0, x1, y0, y1 = self.bounds
        h = thickness / 2
        return (
            Wall((x0 - thickness, y0 - h), (x1 + thickness, y0 - h), thickness, height),
            Wall((x0 - thickness, y1 + h), (x1 + thickness, y1 + h), thickness, height),
            Wall((x0 - h, y0 - thickness), (x0 - h, y1 + thickness), thickness, height),
            Wall((x1 + h, y0 - thickness), (x1 + h, y1 + thickness), thickness, height),
        )

    def all_walls(self) -> tuple[Wall, ...]:
        """Outline walls followed by interior walls."""
        return self.outline_walls() + self.walls

    @property
    def size(self) -> tuple[float, float]:
        """(width, depth) of the room."""
        x0, x1, y0, y1 = self.bounds
        return (x1 - x0, y1 - y0)
