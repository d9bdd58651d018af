"""What each key of a pantocat file means, in one line: the words of the file reference and of the
JSON Schemas' descriptions. Types, units, defaults and bounds are not written here: they come from
the readers themselves (config/schema.py records them as the readers read).

A meaning is looked up by the longest tail of the key's path found in the kind's table, then in
:data:`COMMON` (``tension`` means the same wherever it is). A meaning starting with ``3D only``
marks a key only a ``dimensions: 3`` run uses. ``tests/config/test_file_reference.py`` fails on a
key without a meaning and on a meaning no key uses.
"""
from __future__ import annotations

from typing import Any

THREE_D = "3D only"
VARIANT_OF = ("the base file this one varies (relative to this file, or a shipped pantograph's name): its keys "
              "are laid over the base's; 'key: null' removes a key, {name: x, remove: true} a named list item")

# mappings whose keys the user names (segments of the path, '*' in the tree)
FREE_NAMES: dict[str, tuple[tuple[str, ...], ...]] = {"multibody": (("points",),)}
# a reader's internal key read as the value of its parent
ALIASES: dict[str, dict[tuple[str, ...], tuple[str, ...]]] = {
    "multibody": {("head", "horns", "[]", "[]", "xy"): ("head", "horns", "[]", "[]")}}

_PAIR_OF_NAMES = {"type": "array", "items": {"type": "string"}, "minItems": 2, "maxItems": 2}
_NAMES = {"type": "array", "items": {"type": "string"}, "minItems": 1}
_WITH_UNIT = {"type": "string", "pattern": r"^\s*[+\-\u2212]?(\d+\.?\d*|\.\d+)([eE][+\-\u2212]?\d+)?\s*\S"}
# JSON Schemas of keys a reader takes whole (``Reader.has`` and its own checks)
SCHEMAS: dict[str, dict[str, dict[str, Any]]] = {
    "catenary": {"droppers.positions_per_span": {"type": "array", "items": {"type": "array", "items": _WITH_UNIT}}},
    "multibody": {"joints[].bodies": _PAIR_OF_NAMES, "bodies[].flexible.axis": _PAIR_OF_NAMES,
                  "bodies[].flexible.interfaces": _NAMES, "bodies[].flexible.members[].points": _PAIR_OF_NAMES,
                  "head.horns": {"type": "array", "items": {"type": "array", "minItems": 2}}},
    "simulation": {"dimensions": {"enum": [2, 3]}},
    "sweep": {"grid[].values": {"type": "array", "minItems": 1},
              "cases[].parameters": {"type": "object", "minProperties": 1},
              "batch": {"type": "integer", "minimum": 1, "maximum": 64}},
    "optimisation": {"variables[].bounds": {"type": "array", "minItems": 2, "maxItems": 2},
                     "objective": {"anyOf": [{"enum": ["std_N", "max_N", "stat_max_N", "mean_N", "en50367"]},
                                             {"type": "object", "required": ["weighted"]}]}},
}

# defaults that depend on other keys (the readers compute them)
DEFAULTS: dict[str, dict[str, str]] = {}

COMMON: dict[str, str] = {}

MEANINGS: dict[str, dict[str, str]] = {}


def _tail(segments: tuple[str, ...], i: int) -> str:
    out = ""
    for s in segments[i:]:
        out += s if s == "[]" else (f".{s}" if out else s) if s != "*" else (".<name>" if out else "<name>")
    return out


def lookup(kind: str, segments: tuple[str, ...]) -> tuple[str, str] | None:
    """(table entry, meaning) of a key: the longest tail of its path in the kind's table or COMMON."""
    table = MEANINGS.get(kind, {})
    for i in range(len(segments)):
        tail = _tail(segments, i)
        for name, t in ((f"{kind}:{tail}", table), (f"common:{tail}", COMMON)):
            if tail in t:
                return name, t[tail]
    return None


def meaning(kind: str, segments: tuple[str, ...]) -> str:
    found = lookup(kind, segments)
    return found[1] if found else ""
