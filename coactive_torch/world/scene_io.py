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
from coactive_torch.world.overlaps import first_overlap, polygons_overlap
from coactive_torch.world.scene import PERSON_SHAPES, Person, Scene, SceneObject, Wall
from coactive_torch.yaml_io import FieldReader, brief, read_yaml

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
CEILING = 2.4
"""Height of every room (m): nothing may reach above it."""
MAX_OBJECTS = 2000
"""Most objects a scene may hold (the shipped scenes hold at most 41)."""
MAX_PEOPLE = 100
"""Most people a scene may hold."""
MAX_WALLS = 200
"""Most interior walls a scene may hold."""
MAX_SUPPORT_DEPTH = 32
"""Longest chain of supports (an item on a microwave on a counter is 2 deep)."""
MIN_EXTENT = 0.001
"""Smallest box size along any axis (m): a thinner body is no body for the physics."""
MAX_EXTENT = 6.0
"""Largest box size along any axis (m)."""
MAX_COORDINATE = 1000.0
"""Room bounds lie within [-MAX_COORDINATE, MAX_COORDINATE] m."""
MAX_WALL_THICKNESS = 0.5
"""Thickest interior wall (m)."""
MAX_YAW = 360.0
"""Yaws lie within [-MAX_YAW, MAX_YAW] degrees."""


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


def _wall_polygon(w: Wall) -> np.ndarray:
    """(4, 2) corners of a wall's footprint (its pybullet box seen from above)."""
    a, z = np.array(w.start), np.array(w.end)
    d = (z - a) / np.linalg.norm(z - a)
    n = np.array([-d[1], d[0]]) * w.thickness / 2
    return np.array([a + n, z + n, z - n, a - n])


def _distance_to_wall(w: Wall, xy: np.ndarray) -> float:
    """Distance (m) from a point to a wall's footprint (0 inside)."""
    a, z = np.array(w.start), np.array(w.end)
    d = (z - a) / w.length
    rel = np.asarray(xy, dtype=float) - (a + z) / 2
    along = abs(float(rel @ d)) - w.length / 2
    across = abs(float(rel @ np.array([-d[1], d[0]]))) - w.thickness / 2
    return math.hypot(max(along, 0.0), max(across, 0.0))


def parse_scene(
    raw: Any,
    file: str,
    vocab: Vocabulary,
    expected_id: str | None = None,
    *,
    max_objects: int = MAX_OBJECTS,
) -> Scene:
    """Validate a parsed YAML document and build the :class:`Scene`.

    Args:
        raw: The document (as returned by :func:`~coactive_torch.yaml_io.parse_yaml`).
        file: Name used in error messages.
        vocab: Categories, attribute values, activities allowed.
        expected_id: If given, the scene's ``id`` must equal it (the file stem).
        max_objects: Most objects allowed (a benchmark may raise :data:`MAX_OBJECTS`).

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
    lim = {"lo": -MAX_COORDINATE, "hi": MAX_COORDINATE}
    bx = r.numbers(r.require(b, "x", "bounds"), "bounds.x", [2], **lim)
    by = r.numbers(r.require(b, "y", "bounds"), "bounds.y", [2], **lim)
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

    def yaw_of(pose: list[float], field: str) -> float:
        if len(pose) == 3 and abs(pose[2]) > MAX_YAW:
            raise r.fail(f"{field}[2]", f"yaw {pose[2]:g} must be within ±{MAX_YAW:g} degrees")
        return math.radians(pose[2]) if len(pose) == 3 else 0.0

    walls: list[Wall] = []
    walls_raw = doc.get("walls")
    walls_raw = [] if walls_raw is None else r.sequence(walls_raw, "walls", max_len=MAX_WALLS)
    for i, w in enumerate(walls_raw):
        f = f"walls[{i}]"
        w = r.mapping(w, f)
        r.no_unknown(w, {"from", "to", "thickness", "height"}, f)
        a = r.numbers(r.require(w, "from", f), f"{f}.from", [2])
        z = r.numbers(r.require(w, "to", f), f"{f}.to", [2])
        if math.dist(a, z) < 0.1:
            raise r.fail(f, "wall is shorter than 0.1 m")
        if not inside_room(np.array([a, z]), EPS):
            raise r.fail(f, "wall lies outside the room bounds")
        thickness = r.number(w.get("thickness", 0.1), f"{f}.thickness")
        if not 0.0 < thickness <= MAX_WALL_THICKNESS:
            raise r.fail(
                f"{f}.thickness",
                f"wall thickness must be in (0, {MAX_WALL_THICKNESS}] m, got {thickness:g}",
            )
        height = r.number(w.get("height", CEILING), f"{f}.height")
        if not 0.0 < height <= CEILING:
            raise r.fail(f"{f}.height", f"wall height must be in (0, {CEILING}] m, got {height:g}")
        walls.append(Wall((a[0], a[1]), (z[0], z[1]), thickness, height))

    objects_raw = r.sequence(
        r.require(doc, "objects", ""), "objects", non_empty=True, max_len=max_objects
    )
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

    def build(oid: str, depth: int = 0) -> SceneObject:
        if oid in built:
            return built[oid]
        i, o = specs[oid]
        f = f"objects[{i}]"
        if oid in visiting:
            raise r.fail(f, f"support cycle through {oid!r}")
        if depth > MAX_SUPPORT_DEPTH:
            raise r.fail(f, f"supports are stacked more than {MAX_SUPPORT_DEPTH} deep")
        visiting.add(oid)
        cat_key = r.require(o, "category", f)
        if not isinstance(cat_key, str):
            raise r.fail(f"{f}.category", f"expected a category name, got {brief(cat_key)}")
        if cat_key not in vocab.categories:
            raise r.fail(
                f"{f}.category",
                f"unknown category {cat_key!r} (add it to {vocab.source} or use one of: "
                f"{', '.join(sorted(vocab.categories))})",
            )
        cat = vocab.categories[cat_key]
        attrs_raw = r.optional_mapping(o.get("attributes"), f"{f}.attributes")
        attributes: dict[str, str] = {}
        for k, v in attrs_raw.items():
            if k not in vocab.attributes:
                raise r.fail(
                    r.at(f"{f}.attributes", k),
                    f"unknown attribute (known: {', '.join(vocab.attributes)})",
                )
            attributes[k] = r.choice(v, vocab.attributes[k], f"{f}.attributes.{k}", k)
        ext = r.numbers(r.require(o, "extents", f), f"{f}.extents", [3])
        if any(e < MIN_EXTENT or e > MAX_EXTENT for e in ext):
            raise r.fail(
                f"{f}.extents",
                f"each extent must be in [{MIN_EXTENT}, {MAX_EXTENT:g}] m, got {ext}",
            )
        pose = r.numbers(r.require(o, "pose", f), f"{f}.pose", [2, 3])
        yaw = yaw_of(pose, f"{f}.pose")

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
            if elevation < 0:
                raise r.fail(f"{f}.elevation", f"{elevation:g} m is below the floor (z = 0)")
            z = elevation + ext[2] / 2
        else:
            rel, sid = support
            sup = build(sid, depth + 1)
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

        state_raw = r.optional_mapping(o.get("state"), f"{f}.state")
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
                raise r.fail(r.at(f"{f}.state", k), f"{cat_key} has no state {k!r} ({why})")
            state[k] = r.boolean(v, f"{f}.state.{k}")
        for k in sorted(allowed_state - set(state)):
            raise r.fail(f"{f}.state", f"{cat_key} needs state.{k}: true|false")
        fragile = r.boolean(o.get("fragile", cat.fragile), f"{f}.fragile")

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
        if obj.top_z > CEILING + EPS:
            raise r.fail(
                f"{f}.extents",
                f"{oid!r} reaches {obj.top_z:.2f} m, above the {CEILING} m ceiling",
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
    # (Indexed: an all-pairs loop took minutes on a thousand objects; the first pair
    # reported is the one that loop would find.)
    supported = [o for o in objects if o.support is not None]
    groups = {sup: k for k, sup in enumerate(dict.fromkeys(o.support for o in supported))}
    hit = first_overlap(
        np.array([_shrunk(o, 0.002) for o in supported]).reshape(-1, 4, 2),
        np.array([o.bottom_z for o in supported]),
        np.array([o.top_z for o in supported]),
        np.array([groups[o.support] for o in supported]),
    )
    if hit is not None:
        a, b = supported[hit[0]], supported[hit[1]]
        assert a.support is not None
        raise r.fail(
            f"objects[{specs[b.id][0]}].pose", f"{b.id!r} overlaps {a.id!r} on {a.support[1]!r}"
        )

    # Free-standing bodies may not interpenetrate (1 cm slack): the planner would
    # have no consistent picture of the room.
    standing = [o for o in objects if o.support is None and o.category.collides]
    hit = first_overlap(
        np.array([_shrunk(o, EPS) for o in standing]).reshape(-1, 4, 2),
        np.array([o.bottom_z for o in standing]),
        np.array([o.top_z for o in standing]),
    )
    if hit is not None:
        a, b = standing[hit[0]], standing[hit[1]]
        raise r.fail(f"objects[{specs[b.id][0]}].pose", f"{b.id!r} overlaps {a.id!r}")

    # Bodies near a point, for the per-person checks: a footprint lies within half its
    # diagonal of its centre (a cheap, conservative filter before the exact test).
    centres = np.array([o.center[:2] for o in objects])
    reach = np.array([math.hypot(o.extents[0], o.extents[1]) / 2 for o in objects])

    def near(xy: Sequence[float], radius: float) -> list[SceneObject]:
        d = np.hypot(centres[:, 0] - xy[0], centres[:, 1] - xy[1])
        return [objects[k] for k in np.flatnonzero(d <= reach + radius + 1e-6)]

    # Interior walls may not run through anything that has a body (1 cm slack).
    solid = [o for o in objects if o.category.collides]
    solid_boxes = np.array([o.footprint() for o in solid]).reshape(-1, 4, 2)
    for i, w in enumerate(walls):
        poly = _wall_polygon(w)
        lo, hi = poly.min(axis=0), poly.max(axis=0)
        meets = np.flatnonzero(
            np.all(solid_boxes.max(axis=1) > lo, axis=1)
            & np.all(solid_boxes.min(axis=1) < hi, axis=1)
        )
        for k in meets:
            o = solid[k]
            if o.bottom_z < w.height and polygons_overlap(poly, _shrunk(o, EPS)):
                raise r.fail(
                    f"walls[{i}]", f"the wall runs through {o.id!r} (objects[{specs[o.id][0]}])"
                )

    people: list[Person] = []
    seen_people: set[str] = set()
    people_raw = r.sequence(r.require(doc, "people", ""), "people", max_len=MAX_PEOPLE)
    for i, pr in enumerate(people_raw):
        f = f"people[{i}]"
        pr = r.mapping(pr, f)
        r.no_unknown(pr, PERSON_FIELDS, f)
        pid = r.ident(r.require(pr, "id", f), f"{f}.id")
        if pid in seen_people or pid in specs:
            raise r.fail(f"{f}.id", f"duplicate id {pid!r}")
        seen_people.add(pid)
        pose = r.numbers(r.require(pr, "pose", f), f"{f}.pose", [3])
        yaw = yaw_of(pose, f"{f}.pose")
        activity = r.choice(
            r.require(pr, "activity", f), vocab.activities, f"{f}.activity", "activity"
        )
        posture = r.choice(r.require(pr, "posture", f), vocab.postures, f"{f}.posture", "posture")
        if posture not in PERSON_SHAPES:  # a vocabulary may name postures without a body
            raise r.fail(
                f"{f}.posture",
                f"posture {posture!r} has no body shape (known: {', '.join(PERSON_SHAPES)})",
            )
        attends = pr.get("attends_to")
        if attends is not None:
            attends = r.ident(attends, f"{f}.attends_to")
            if attends not in specs:
                raise r.fail(f"{f}.attends_to", f"{attends!r} is not an object of this scene")
        if not inside_room(np.array([pose[:2]]), EPS):
            raise r.fail(f"{f}.pose", f"({pose[0]}, {pose[1]}) is outside the room bounds {bounds}")
        radius, height = PERSON_SHAPES[posture]
        elevation = 0.0
        if posture == "lying":
            beds = [
                o
                for o in near(pose[:2], 0.0)
                if o.contains_xy(np.array(pose[:2]))[()] and o.is_("surface")
            ]
            elevation = max((o.top_z for o in beds), default=0.0)
        if posture == "standing":
            # Sitting and lying people are on (inside the box of) a seat or bed; a standing
            # one's body may not cut into anything solid (1 cm slack).
            for o in near(pose[:2], radius):
                if (
                    o.category.collides
                    and o.bottom_z < elevation + height
                    and float(o.distance_xy(np.array(pose[:2]))) < radius - EPS
                ):
                    raise r.fail(f"{f}.pose", f"{pid!r} stands inside {o.id!r}")
        for k, w in enumerate(walls):
            if w.height > elevation and _distance_to_wall(w, np.array(pose[:2])) < radius - EPS:
                raise r.fail(f"{f}.pose", f"{pid!r} is inside the wall walls[{k}]")
        people.append(Person(pid, (pose[0], pose[1]), yaw, activity, posture, attends, elevation))
    if not people:
        raise r.fail(
            "people", "a scene needs at least one person (planning preferences depend on people)"
        )

    description = doc.get("description")
    description = "" if description is None else r.text(description, "description")

    robot = r.mapping(r.require(doc, "robot", ""), "robot")
    r.no_unknown(robot, {"pose"}, "robot")
    rp = r.numbers(r.require(robot, "pose", "robot"), "robot.pose", [3])
    robot_yaw = yaw_of(rp, "robot.pose")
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
        robot_start=(rp[0], rp[1], robot_yaw),
        description=description,
        source=file,
    )


def load_scene(
    path: str | Path, vocab: Vocabulary | None = None, *, max_objects: int = MAX_OBJECTS
) -> Scene:
    """Load and validate one scene file.

    Args:
        path: A ``.yaml`` scene file.
        vocab: The category vocabulary (defaults to ``coactive_torch/scenes/categories.yaml``).
        max_objects: Most objects allowed (a benchmark may raise :data:`MAX_OBJECTS`).

    Raises:
        DataError: if the file is missing, too large, unparsable or violates the schema.
    """
    path = Path(path)
    vocab = vocab or load_vocabulary()
    raw = read_yaml(path)
    return parse_scene(raw, str(path), vocab, expected_id=path.stem, max_objects=max_objects)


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
