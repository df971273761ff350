"""The category registry: what kinds of objects exist and what can be done with them."""

from __future__ import annotations

from collections.abc import Mapping
from dataclasses import dataclass
from pathlib import Path

from coactive_torch.yaml_io import FieldReader, brief, read_yaml

AFFORDANCES = frozenset(
    {"pickable", "surface", "container", "openable", "switchable", "pourable", "receptacle"}
)
KINDS = frozenset({"furniture", "appliance", "item"})
VOCABULARY_FIELDS = {"categories", "attributes", "activities", "postures", "room_types"}
CATEGORY_FIELDS = {"kind", "affordances", "fragile", "has_front", "collides", "disposal", "name"}


@dataclass(frozen=True)
class Category:
    """One object category.

    Attributes:
        key: Identifier used in scene files (``coffee_table``).
        kind: ``furniture``, ``appliance`` or ``item``.
        affordances: Subset of :data:`AFFORDANCES`.
        fragile: Default fragility of objects of this category.
        has_front: Whether the object's local +x axis is a meaningful front.
        collides: False for wall fixtures (window, door) that get no collision body.
        disposal: What is put in it is thrown away (a trash can): an unnamed "inside" never
            means it.
        name: Canonical English noun phrase (``coffee table``); the seed lexicon's word.
    """

    key: str
    kind: str
    affordances: frozenset[str]
    fragile: bool
    has_front: bool
    collides: bool
    name: str
    disposal: bool = False

    def can(self, affordance: str) -> bool:
        """Whether this category has ``affordance``."""
        return affordance in self.affordances


@dataclass(frozen=True)
class Vocabulary:
    """Everything a scene file may name: categories, attribute values, activities.

    Attributes:
        categories: Category key → :class:`Category`.
        attributes: Attribute name (``colour``) → allowed values.
        activities: Allowed person activities.
        postures: Allowed person postures.
        room_types: Allowed room types.
        source: The file this vocabulary was read from.
    """

    categories: Mapping[str, Category]
    attributes: Mapping[str, tuple[str, ...]]
    activities: tuple[str, ...]
    postures: tuple[str, ...]
    room_types: tuple[str, ...]
    source: str = "<memory>"

    def category(self, key: str) -> Category:
        """The category ``key``; raises ``KeyError`` naming the known ones."""
        try:
            return self.categories[key]
        except KeyError:
            raise KeyError(f"unknown category {key!r}") from None


def default_vocabulary_path() -> Path:
    """The shipped ``coactive_torch/scenes/categories.yaml``."""
    from coactive_torch.world.paths import SCENES_DIR

    return SCENES_DIR / "categories.yaml"


def load_vocabulary(path: str | Path | None = None) -> Vocabulary:
    """Read a category file (see ``coactive_torch/scenes/categories.yaml`` for the format).

    Args:
        path: The YAML file; defaults to :func:`default_vocabulary_path`.

    Raises:
        DataError: naming the file, field and problem when the file is malformed.
    """
    path = Path(path) if path is not None else default_vocabulary_path()
    file = str(path)
    raw = read_yaml(path)
    r = FieldReader(file)
    if not isinstance(raw, Mapping):
        raise r.fail("<file>", "expected a mapping at the top level")
    r.no_unknown(raw, VOCABULARY_FIELDS, "")
    cats_raw = r.require(raw, "categories", "", allow_none=True)
    if not isinstance(cats_raw, Mapping) or not cats_raw:
        raise r.fail("categories", "expected a non-empty mapping")
    categories: dict[str, Category] = {}
    for key, spec in cats_raw.items():
        field = r.at("categories", key)
        if not isinstance(key, str):
            raise r.fail(field, f"expected a category name, got {brief(key)}")
        r.no_unknown(r.mapping(spec, field), CATEGORY_FIELDS, field)
        kind = r.require(spec, "kind", field, allow_none=True)
        if not isinstance(kind, str) or kind not in KINDS:
            raise r.fail(f"{field}.kind", f"{brief(kind)} is not one of {sorted(KINDS)}")
        affs = r.strings(spec.get("affordances", []), f"{field}.affordances")
        unknown = set(affs) - AFFORDANCES
        if unknown:
            raise r.fail(
                f"{field}.affordances", f"unknown {sorted(unknown)}; known {sorted(AFFORDANCES)}"
            )
        categories[key] = Category(
            key=key,
            kind=kind,
            affordances=frozenset(affs),
            fragile=r.boolean(spec.get("fragile", False), f"{field}.fragile"),
            has_front=r.boolean(spec.get("has_front", False), f"{field}.has_front"),
            collides=r.boolean(spec.get("collides", True), f"{field}.collides"),
            disposal=r.boolean(spec.get("disposal", False), f"{field}.disposal"),
            name=r.text(spec.get("name", key.replace("_", " ")), f"{field}.name", non_empty=True),
        )
    attrs_raw = r.optional_mapping(raw.get("attributes"), "attributes")
    attributes: dict[str, tuple[str, ...]] = {}
    for k, vals in attrs_raw.items():
        if not isinstance(k, str):
            raise r.fail(r.at("attributes", k), f"expected an attribute name, got {brief(k)}")
        attributes[k] = tuple(r.strings(vals, r.at("attributes", k)))

    def names(key: str) -> tuple[str, ...]:
        value = raw.get(key)
        return () if value is None else tuple(r.strings(value, key))

    return Vocabulary(
        categories=categories,
        attributes=attributes,
        activities=names("activities"),
        postures=names("postures"),
        room_types=names("room_types"),
        source=file,
    )
