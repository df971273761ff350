"""Domain rewrites of the raw action sequences a decoded plan names.

A one-armed robot cannot hold two objects: :func:`interleave` moves each PLACE of a held
object before the next PICK of another one; :func:`with_implicit_picks` inserts the
``PICK`` a ``PLACE``/``POUR`` of an object not in the gripper needs; and
:func:`redundant_steps` counts PLACEs that put an object straight back where it was
picked from (a no-op request). Used by :class:`~coactive_torch.language.decode.Decoder`.
"""

from __future__ import annotations

from collections.abc import Sequence

from coactive_torch.world.domain import Action, Domain


def redundant_steps(seq: Sequence[Action], domain: Domain) -> int:
    """PLACEs that put an object straight back where it was picked from (a no-op request)."""
    location = {o.id: o.support for o in domain.scene.objects if o.support is not None}
    picked_from: dict[str, tuple[str, str] | None] = {}
    n = 0
    for a in seq:
        if a.name == "PICK":
            picked_from[a.args[0]] = location.pop(a.args[0], None)
        elif a.name == "POUR":
            picked_from.pop(a.args[0], None)  # used in between: putting it back is no no-op
        elif a.name == "PLACE":
            if picked_from.pop(a.args[0], "none") == (a.args[1], a.args[2]):
                n += 1
            location[a.args[0]] = (a.args[1], a.args[2])
    return n


def interleave(raw: Sequence[Action]) -> list[Action]:
    """Move each PLACE of a held object before the next PICK of another one.

    ``take the mug and the cup ... and put them on the table`` names PICK, PICK, PLACE,
    PLACE; a one-armed robot must do PICK, PLACE, PICK, PLACE.
    """
    rest = list(raw)
    out: list[Action] = []
    held: str | None = None
    i = 0
    while i < len(rest):
        a = rest[i]
        if a.name == "PICK" and held is not None and a.args[0] != held:
            j = next(
                (
                    k
                    for k in range(i + 1, len(rest))
                    if rest[k].name == "PLACE" and rest[k].args[0] == held
                ),
                None,
            )
            if j is not None:
                out.append(rest.pop(j))
                held = None
                continue
        out.append(a)
        if a.name == "PICK":
            held = a.args[0]
        elif a.name == "PLACE" and a.args[0] == held:
            held = None
        i += 1
    return out


def with_implicit_picks(raw: Sequence[Action]) -> tuple[list[Action], int]:
    """Insert ``PICK(x)`` before a ``PLACE``/``POUR`` of an ``x`` not in the gripper."""
    out: list[Action] = []
    held: str | None = None
    n = 0
    for a in raw:
        if a.name in ("PLACE", "POUR") and held != a.args[0]:
            out.append(Action("PICK", (a.args[0],)))
            n += 1
            held = a.args[0]
        out.append(a)
        if a.name == "PICK":
            held = a.args[0]
        elif a.name == "PLACE":
            held = None
    return out, n
