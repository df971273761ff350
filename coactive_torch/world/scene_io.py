"""Reading scene files into :class:`~coactive_torch.world.scene.Scene`.

The files are ``coactive_torch/scenes/*.yaml``.

The schema is documented in ``docs/scene_format.md`` (with its conventions). Every problem raises
:class:`~coactive_torch.errors.DataError` naming the file, the field and what is wrong.
"""

from __future__ import annotations

import math
from collections.abc import Mapping, Sequence
from pathlib import Path
from typing import Any

import numpy as np

from coactive_torch.world.categories import Vocabulary, load_vocabulary
from coactive_torch.world.scene import Person, Scene, SceneObject, Wall
from coactive_torch.yaml_io import FieldReader, read_yaml

SCENE_FIELDS = {"id", "room_type", "description", "bounds", "walls", "objects", "people", "robot"}
OBJECT_FIELDS = {
    "id",
    "category",
    "attributes",
    "pose",
    "extents",
    "state",
    "on",
    "in",
    "elevation",
    "fragile",
}
PERSON_FIELDS = {"id", "pose", "activity", "posture", "attends_to"}
# A thin fixture (window, door) may sit in the wall, this far outside the interior.
WALL_FIXTURE_TOLERANCE = 0.25
# Numerical slack when testing containment.
EPS = 0.01


def _polygon_overlap(a: np.ndarray, b: np.ndarray) -> bool:
    """Separating-axis test for two convex (4, 2) polygons."""
    for poly in (a, b):
        for i in range(len(poly)):
            edge = poly[(i + 1) % len(poly)] - poly[i]
            axis = np.array([-edge[1], edge[0]])
            pa, pb = a @ axis, b @ axis
            if pa.max() <= pb.min() or pb.max() <= pa.min():
                return False
    return True


def _shrunk(obj: SceneObject, by: float) -> np.ndarray:
    c = obj.footprint()
    centre = obj.xy
    hx, hy = obj.extents[0] / 2, obj.extents[1] / 2
    scale = np.array([max(hx - by, 1e-3) / hx, max(hy - by, 1e-3) / hy])
    loc = obj.to_local_xy(c) * scale
    rot = np.array(
        [[math.cos(obj.yaw), -math.sin(obj.yaw)], [math.sin(obj.yaw), math.cos(obj.yaw)]]
    )
    return loc @ rot.T + centre


def parse_scene(raw: Any, file: str, vocab: Vocabulary, expected_id: str | None = None) -> Scene:
    """Validate a parsed YAML document and build the :class:`Scene`.

    Args:
        raw: The document (as returned by :func:`~coactive_torch.yaml_io.parse_yaml`).
        file: Name used in error messages.
        vocab: Categories, attribute values, activities allowed.
        expected_id: If given, the scene's ``id`` must equal it (the file stem).

    Raises:
        DataError: naming the file, field and problem.
    """
    r = FieldReader(file)
    doc = r.mapping(raw, "<file>")
    r.no_unknown(doc, SCENE_FIELDS, "")
    scene_id = r.ident(r.require(doc, "id", ""), "id")
    if expected_id is not None and scene_id != expected_id:
        raise r.fail("id", f"{scene_id!r} does not match the file name {expected_id!r}")
    room_type = r.choice(
        r.require(doc, "room_type", ""), vocab.room_types, "room_type", "room type"
    )

    b = r.mapping(r.require(doc, "bounds", ""), "bounds")
    r.no_unknown(b, {"x", "y"}, "bounds")
    bx = r.numbers(r.require(b, "x", "bounds"), "bounds.x", [2])
    by = r.numbers(r.require(b, "y", "bounds"), "bounds.y", [2])
    for name, (lo, hi) in (("x", bx), ("y", by)):
        if not 2.0 <= hi - lo <= 30.0:
            raise r.fail(
                f"bounds.{name}", f"room extent {hi - lo:.2f} m must be between 2 and 30 m"
            )
    bounds = (bx[0], bx[1], by[0], by[1])

    def inside_room(points: np.ndarray, slack: float) -> bool:
        return bool(
            np.all(points[..., 0] >= bounds[0] - slack)
            and np.all(points[..., 0] <= bounds[1] + slack)
            and np.all(points[..., 1] >= bounds[2] - slack)
            and np.all(points[..., 1] <= bounds[3] + slack)
        )

    walls: list[Wall] = []
    for i, w in enumerate(doc.get("walls") or []):
        f = f"walls[{i}]"
        w = r.mapping(w, f)
        r.no_unknown(w, {"from", "to", "thickness", "height"}, f)
        a = r.numbers(r.require(w, "from", f), f"{f}.from", [2])
        z = r.numbers(r.require(w, "to", f), f"{f}.to", [2])
        if math.dist(a, z) < 0.1:
            raise r.fail(f, "wall is shorter than 0.1 m")
        if not inside_room(np.array([a, z]), EPS):
            raise r.fail(f, "wall lies outside the room bounds")
        walls.append(
            Wall(
                (a[0], a[1]),
                (z[0], z[1]),
                r.number(w.get("thickness", 0.1), f"{f}.thickness"),
                r.number(w.get("height", 2.4), f"{f}.height"),
            )
        )

    objects_raw = r.require(doc, "objects", "")
    if not isinstance(objects_raw, Sequence) or isinstance(objects_raw, str) or not objects_raw:
        raise r.fail("objects", "expected a non-empty list")
    # First pass: ids and fields, so supports may be listed after what they support.
    specs: dict[str, tuple[int, Mapping[str, Any]]] = {}
    for i, o in enumerate(objects_raw):
        f = f"objects[{i}]"
        o = r.mapping(o, f)
        r.no_unknown(o, OBJECT_FIELDS, f)
        oid = r.ident(r.require(o, "id", f), f"{f}.id")
        if oid in specs:
            raise r.fail(
                f"{f}.id", f"duplicate object id {oid!r} (first at objects[{specs[oid][0]}])"
            )
        specs[oid] = (i, o)

    built: dict[str, SceneObject] = {}
    visiting: set[str] = set()

    def build(oid: str) -> SceneObject:
        if oid in built:
            return built[oid]
        i, o = specs[oid]
        f = f"objects[{i}]"
        if oid in visiting:
            raise r.fail(f, f"support cycle through {oid!r}")
        visiting.add(oid)
        cat_key = r.require(o, "category", f)
        if cat_key not in vocab.categories:
            raise r.fail(
                f"{f}.category",
                f"unknown category {cat_key!r} (add it to {vocab.source} or use one of: "
                f"{', '.join(sorted(vocab.categories))})",
            )
        cat = vocab.categories[cat_key]
        attrs_raw = r.mapping(o.get("attributes") or {}, f"{f}.attributes")
        attributes: dict[str, str] = {}
        for k, v in attrs_raw.items():
            if k not in vocab.attributes:
                raise r.fail(
                    f"{f}.attributes.{k}",
                    f"unknown attribute (known: {', '.join(vocab.attributes)})",
                )
            attributes[k] = r.choice(v, vocab.attributes[k], f"{f}.attributes.{k}", k)
        ext = r.numbers(r.require(o, "extents", f), f"{f}.extents", [3])
        if any(e <= 0 or e > 6.0 for e in ext):
            raise r.fail(f"{f}.extents", f"each extent must be in (0, 6] m, got {ext}")
        pose = r.numbers(r.require(o, "pose", f), f"{f}.pose", [2, 3])
        yaw = math.radians(pose[2]) if len(pose) == 3 else 0.0

        support: tuple[str, str] | None = None
        for rel in ("on", "in"):
            if rel in o:
                if support is not None:
                    raise r.fail(
                        f"{f}.{rel}", "an object can be either 'on' or 'in' a support, not both"
                    )
                sid = r.ident(o[rel], f"{f}.{rel}")
                if sid not in specs:
                    raise r.fail(f"{f}.{rel}", f"support {sid!r} is not an object of this scene")
                if sid == oid:
                    raise r.fail(f"{f}.{rel}", "an object cannot support itself")
                support = (rel, sid)
        if cat.kind == "item" and support is None:
            raise r.fail(f, f"item {oid!r} ({cat_key}) needs 'on: SUPPORT' or 'in: CONTAINER'")

        if support is None:
            elevation = r.number(o.get("elevation", 0.0), f"{f}.elevation")
            z = elevation + ext[2] / 2
        else:
            rel, sid = support
            sup = build(sid)
            need = "surface" if rel == "on" else "container"
            if not sup.is_(need):
                raise r.fail(f"{f}.{rel}", f"{sid!r} ({sup.category.key}) is not a {need}")
            if not sup.contains_xy(np.array(pose[:2]), margin=EPS)[()]:
                raise r.fail(
                    f"{f}.pose",
                    f"({pose[0]}, {pose[1]}) is not over the footprint of its support {sid!r}",
                )
            if rel == "on":
                z = sup.top_z + ext[2] / 2
                if "elevation" in o:
                    raise r.fail(
                        f"{f}.elevation",
                        "an object 'on' a support stands on its top; drop 'elevation'",
                    )
            else:
                default_bottom = sup.center[2] - ext[2] / 2
                bottom = r.number(o.get("elevation", default_bottom), f"{f}.elevation")
                if bottom < sup.bottom_z - EPS or bottom + ext[2] > sup.top_z + EPS:
                    raise r.fail(
                        f"{f}.elevation",
                        f"{oid!r} does not fit inside {sid!r} at elevation {bottom:.2f}",
                    )
                z = bottom + ext[2] / 2

        state_raw = r.mapping(o.get("state") or {}, f"{f}.state")
        state: dict[str, bool] = {}
        allowed_state = set()
        if cat.can("openable"):
            allowed_state.add("open")
        if cat.can("switchable"):
            allowed_state.add("on")
        for k, v in state_raw.items():
            if k not in allowed_state:
                why = (
                    "its category is neither openable nor switchable"
                    if not allowed_state
                    else f"allowed: {', '.join(sorted(allowed_state))}"
                )
                raise r.fail(f"{f}.state.{k}", f"{cat_key} has no state {k!r} ({why})")
            if not isinstance(v, bool):
                raise r.fail(f"{f}.state.{k}", f"expected true or false, got {v!r}")
            state[k] = v
        for k in sorted(allowed_state - set(state)):
            raise r.fail(f"{f}.state", f"{cat_key} needs state.{k}: true|false")
        fragile = o.get("fragile", cat.fragile)
        if not isinstance(fragile, bool):
            raise r.fail(f"{f}.fragile", f"expected true or false, got {fragile!r}")

        obj = SceneObject(
            id=oid,
            category=cat,
            attributes=attributes,
            center=(pose[0], pose[1], z),
            yaw=yaw,
            extents=(ext[0], ext[1], ext[2]),
            state=state,
            support=support,
            fragile=fragile,
        )
        slack = WALL_FIXTURE_TOLERANCE if not cat.collides else EPS
        if not inside_room(obj.footprint(), slack):
            raise r.fail(f"{f}.pose", f"{oid!r} lies (partly) outside the room bounds {bounds}")
        if obj.top_z > 2.4 + EPS:
            raise r.fail(
                f"{f}.extents", f"{oid!r} reaches {obj.top_z:.2f} m, above the 2.4 m ceiling"
            )
        visiting.discard(oid)
        built[oid] = obj
        return obj

    objects = tuple(build(oid) for oid in specs)

    # Supported things must fit on/in their support, and not interpenetrate each other.
    for o in objects:
        if o.support is None:
            continue
        sup = built[o.support[1]]
        i = specs[o.id][0]
        if not bool(np.all(sup.contains_xy(o.footprint(), margin=EPS))):
            raise r.fail(
                f"objects[{i}].pose",
                f"{o.id!r} does not fit on/in its support {sup.id!r} (its footprint sticks out)",
            )
    supported = [o for o in objects if o.support is not None]
    for a_i, a in enumerate(supported):
        for b in supported[a_i + 1 :]:
            if a.support != b.support:
                continue
            overlap_z = a.bottom_z < b.top_z and b.bottom_z < a.top_z
            if overlap_z and _polygon_overlap(_shrunk(a, 0.002), _shrunk(b, 0.002)):
                i = specs[b.id][0]
                raise r.fail(
                    f"objects[{i}].pose", f"{b.id!r} overlaps {a.id!r} on {a.support[1]!r}"
                )

    # Free-standing bodies may not interpenetrate (1 cm slack): the planner would
    # have no consistent picture of the room.
    standing = [o for o in objects if o.support is None and o.category.collides]
    for a_i, a in enumerate(standing):
        for b in standing[a_i + 1 :]:
            overlap_z = a.bottom_z < b.top_z and b.bottom_z < a.top_z
            if overlap_z and _polygon_overlap(_shrunk(a, EPS), _shrunk(b, EPS)):
                i = specs[b.id][0]
                raise r.fail(f"objects[{i}].pose", f"{b.id!r} overlaps {a.id!r}")

    people: list[Person] = []
    seen_people: set[str] = set()
    for i, pr in enumerate(r.require(doc, "people", "") or []):
        f = f"people[{i}]"
        pr = r.mapping(pr, f)
        r.no_unknown(pr, PERSON_FIELDS, f)
        pid = r.ident(r.require(pr, "id", f), f"{f}.id")
        if pid in seen_people or pid in specs:
            raise r.fail(f"{f}.id", f"duplicate id {pid!r}")
        seen_people.add(pid)
        pose = r.numbers(r.require(pr, "pose", f), f"{f}.pose", [3])
        activity = r.choice(
            r.require(pr, "activity", f), vocab.activities, f"{f}.activity", "activity"
        )
        posture = r.choice(r.require(pr, "posture", f), vocab.postures, f"{f}.posture", "posture")
        attends = pr.get("attends_to")
        if attends is not None and attends not in specs:
            raise r.fail(f"{f}.attends_to", f"{attends!r} is not an object of this scene")
        if not inside_room(np.array([pose[:2]]), EPS):
            raise r.fail(f"{f}.pose", f"({pose[0]}, {pose[1]}) is outside the room bounds {bounds}")
        elevation = 0.0
        if posture == "lying":
            beds = [
                o for o in objects if o.contains_xy(np.array(pose[:2]))[()] and o.is_("surface")
            ]
            elevation = max((o.top_z for o in beds), default=0.0)
        people.append(
            Person(
                pid,
                (pose[0], pose[1]),
                math.radians(pose[2]),
                activity,
                posture,
                attends,
                elevation,
            )
        )
    if not people:
        raise r.fail(
            "people", "a scene needs at least one person (planning preferences depend on people)"
        )

    robot = r.mapping(r.require(doc, "robot", ""), "robot")
    r.no_unknown(robot, {"pose"}, "robot")
    rp = r.numbers(r.require(robot, "pose", "robot"), "robot.pose", [3])
    if not inside_room(np.array([rp[:2]]), -0.25):
        raise r.fail(
            "robot.pose", f"({rp[0]}, {rp[1]}) must lie at least 0.25 m inside the room bounds"
        )
    for o in objects:
        if o.category.collides and o.contains_xy(np.array(rp[:2]), margin=0.2)[()]:
            raise r.fail("robot.pose", f"the robot starts inside (or within 0.2 m of) {o.id!r}")

    return Scene(
        id=scene_id,
        room_type=room_type,
        bounds=bounds,
        walls=tuple(walls),
        objects=objects,
        people=tuple(people),
        robot_start=(rp[0], rp[1], math.radians(rp[2])),
        description=str(doc.get("description", "")),
        source=file,
    )


def load_scene(path: str | Path, vocab: Vocabulary | None = None) -> Scene:
    """Load and validate one scene file.

    Args:
        path: A ``.yaml`` scene file.
        vocab: The category vocabulary (defaults to ``coactive_torch/scenes/categories.yaml``).

    Raises:
        DataError: if the file is missing, unparsable or violates the schema.
    """
    path = Path(path)
    vocab = vocab or load_vocabulary()
    raw = read_yaml(path)
    return parse_scene(raw, str(path), vocab, expected_id=path.stem)


def scene_files(folder: str | Path) -> list[Path]:
    """Scene files in ``folder``: every ``*.yaml`` but ``categories.yaml``, sorted."""
    folder = Path(folder)
    return sorted(p for p in folder.glob("*.yaml") if p.name != "categories.yaml")


def load_scenes(folder: str | Path, vocab: Vocabulary | None = None) -> dict[str, Scene]:
    """Load every scene file in ``folder`` (see :func:`scene_files`), keyed by id."""
    if vocab is None:
        local = Path(folder) / "categories.yaml"
        vocab = load_vocabulary(local if local.exists() else None)
    return {s.id: s for s in (load_scene(p, vocab) for p in scene_files(folder))}
