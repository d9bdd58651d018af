"""The file formats as the readers read them: every key with its type, unit, default and bounds.

Nothing here repeats a reader. :func:`record` listens to a reader (``fields.LISTENERS``) while it
reads files and keeps what each ``quantity`` / ``parameter`` / ``choice`` / ... call asks for;
:func:`tree` merges those calls into one :class:`Key` per key path; :func:`json_schema` and
:func:`markdown` write that tree out, with the one-line meanings of :mod:`.describe`. A key no
file of the corpus reaches is not described: ``tests/config/test_file_reference.py`` compares the
keys named in the readers' source with the described ones.
"""
from __future__ import annotations

import json
import re
from contextlib import contextmanager
from dataclasses import dataclass, field
from typing import Any, Callable, Iterator

from . import describe
from .fields import LISTENERS, PROVENANCE_LABELS, Reader

ITEMS, NAMES = "[]", "*"   # path segments: the items of a list, the user-named keys of a mapping
_INDEX = re.compile(r"\[\d+\]")
_NUMBER, _WITH_UNIT = describe.NUMBER, describe.WITH_UNIT


@dataclass
class Key:
    """One key path of a file kind, merged over every read of it."""

    segments: tuple[str, ...]
    kinds: dict[str, dict] = field(default_factory=dict)   # reader call -> its arguments
    defaults: list[Any] = field(default_factory=list)
    children: dict[str, "Key"] = field(default_factory=dict)
    required: bool = False
    # a mapping whose keys depend on its 'type' (shape, kind): {"key": "type", "default": ...,
    # "by": {value: (keys allowed, keys required)}}
    cases: dict = field(default_factory=dict)

    @property
    def path(self) -> str:
        return display(self.segments)

    def walk(self) -> Iterator["Key"]:
        for c in self.children.values():
            yield c
            yield from c.walk()


def display(segments: tuple[str, ...]) -> str:
    out = ""
    for s in segments:
        out += s if s == ITEMS else (f".{s}" if out else s) if s != NAMES else (".<name>" if out else "<name>")
    return out


def _segments(path: str) -> list[str]:
    out: list[str] = []
    for part in _INDEX.sub(".[]", path).split("."):
        if part:
            out.append(ITEMS if part == ITEMS or part.isdigit() else part)
    return out


@dataclass
class Recording:
    """What the readers asked for while reading the files of one kind."""

    kind: str
    calls: list[tuple[tuple[str, ...], int, str, dict]] = field(default_factory=list)
    readers: dict[int, tuple[str, ...]] = field(default_factory=dict)   # reader id -> its path
    chosen: dict[int, tuple[str, Any]] = field(default_factory=dict)   # reader id -> (its type key, value)
    _alive: list[Reader] = field(default_factory=list)                 # keeps ids unique

    def listen(self, reader: Reader, key: str, call: str, spec: dict) -> None:
        parent = self.normalise(_segments(reader.path))
        if id(reader) not in self.readers:
            self.readers[id(reader)] = parent
            self._alive.append(reader)
        self.calls.append((self.normalise([*parent, *_segments(key)]), id(reader), call, spec))
        if call == "choice" and key in describe.DISCRIMINATORS:
            value = reader.data.get(key, spec.get("default"))
            if value in spec["allowed"]:
                self.chosen[id(reader)] = (key, value)

    def normalise(self, segs: list[str] | tuple[str, ...]) -> tuple[str, ...]:
        segs = list(segs)
        for free in describe.FREE_NAMES.get(self.kind, ()):
            n = len(free)
            if tuple(segs[:n]) == free and len(segs) > n:
                segs[n] = NAMES
        out = tuple(segs)
        return describe.ALIASES.get(self.kind, {}).get(out, out)


@contextmanager
def record(kind: str, files: Callable[[], list[str]]) -> Iterator[Recording]:
    """Listen while the body reads; only readers of the files ``files()`` names are kept."""
    rec = Recording(kind)
    wanted: set[str] = set()

    def listen(reader: Reader, key: str, call: str, spec: dict) -> None:
        if not wanted:
            wanted.update(files())
        if reader.file in wanted or reader.file.split(" (a variant of")[0] in wanted:
            rec.listen(reader, key, call, spec)

    LISTENERS.append(listen)
    try:
        yield rec
    finally:
        LISTENERS.remove(listen)


def read_all(kind: str, load: Callable[[str], Any], files: list[str]) -> Recording:
    """Read every file of the corpus with ``load`` (a file that does not load is a bug of the corpus)."""
    with record(kind, lambda: files) as rec:
        for f in files:
            load(f)
    return rec


def tree(rec: Recording) -> Key:
    """One :class:`Key` per path; a key is required where every mapping that holds it asks for it
    first as required (not after probing it with ``has``)."""
    root = Key(())
    per_reader: dict[tuple[int, tuple[str, ...]], bool] = {}
    for segs, rid, call, spec in rec.calls:
        node = root
        for i in range(len(segs)):
            node = node.children.setdefault(segs[i], Key(segs[:i + 1]))
        spec = dict(spec)
        required = spec.pop("required")
        if "default" in spec:
            default = spec.pop("default")
            if call != "any":
                node.defaults.append(default)
        node.kinds.setdefault(call, spec)
        # the first ask decides: a key probed with has() first is read only when given (optional)
        per_reader.setdefault((rid, segs), required and call != "any")
    instances: dict[tuple[str, ...], set[int]] = {}
    for rid, path in rec.readers.items():
        instances.setdefault(path, set()).add(rid)
    for node in root.walk():
        parent = node.segments[:-1]
        holders = instances.get(parent, set())
        node.required = bool(holders) and all(per_reader.get((rid, node.segments), False) for rid in holders)
    _cases(rec, root, instances, per_reader)
    return root


def _cases(rec: Recording, root: Key, instances: dict, per_reader: dict) -> None:
    """The keys each value of a mapping's type allows and requires (where the corpus has several)."""
    asked: dict[int, dict[str, bool]] = {}
    for (rid, segs), required in per_reader.items():
        if segs[:-1] == rec.readers.get(rid):
            asked.setdefault(rid, {})[segs[-1]] = required
    for path, rids in instances.items():
        picks = [rec.chosen.get(rid) for rid in rids]
        if None in picks or len({p[0] for p in picks}) != 1:
            continue
        by: dict[Any, tuple[set, set]] = {}
        for rid, (_, value) in zip(rids, picks):
            got = asked.get(rid, {})
            allowed, required = by.get(value, (set(), None))
            need = {k for k, r in got.items() if r}
            by[value] = (allowed | set(got), need if required is None else required & need)
        node = root
        for seg in path:
            node = node.children[seg]
        if len(by) > 1:
            key = picks[0][0]
            order = node.children[key].kinds["choice"]["allowed"]   # not the readers' order in memory
            node.cases = {"key": key, "default": next(iter(node.children[key].defaults), None),
                          "by": {v: by[v] for v in order if v in by}}


# -- JSON Schema ---------------------------------------------------------------------------------
def _quantity(spec: dict) -> dict:
    if spec.get("unit", "1") != "1":
        return {"type": "string", "pattern": _WITH_UNIT}
    num: dict[str, Any] = {"type": "number"}
    if spec.get("positive"):
        num["exclusiveMinimum"] = 0
    if spec.get("minimum") is not None:
        num["minimum"] = spec["minimum"]
    if spec.get("maximum") is not None:
        num["maximum"] = spec["maximum"]
    return {"anyOf": [num, {"type": "string", "pattern": _NUMBER}]}


REMOVE = {"type": "object", "properties": {"name": {"type": "string"}, "remove": {"const": True}},
           "required": ["name", "remove"], "additionalProperties": False}


class SchemaWriter:
    """JSON Schemas of one reader's tree (``kind``: the :mod:`.describe` tables' name for it)."""

    def __init__(self, kind: str, root: Key):
        self.kind, self.root = kind, root

    def call(self, node: Key, call: str, spec: dict, loose: bool) -> dict:
        if call == "section":
            return self.mapping(node, loose)
        if call == "sections":
            items = self.mapping(node.children[ITEMS], loose) if ITEMS in node.children else {"type": "object"}
            return {"type": "array", "minItems": 1, "items": {"anyOf": [items, REMOVE]} if loose else items}
        if call == "parameter":
            return {"type": "object", "properties": {"value": _quantity(spec), "provenance": {"enum": list(PROVENANCE_LABELS)},
                                                     "source": {"type": "string"}},
                    "required": [] if loose else ["value", "provenance"], "additionalProperties": False}
        if call == "quantity":
            return _quantity(spec)
        if call == "quantity_list":
            out: dict[str, Any] = {"type": "array", "items": _quantity(spec)}
            if spec.get("length") is not None:
                out["minItems"] = out["maxItems"] = spec["length"]
            return out
        if call == "integer":
            return {"type": "integer", **({"minimum": spec["minimum"]} if spec.get("minimum") is not None else {})}
        if call == "choice":
            return {"enum": list(spec["allowed"])}
        return {"string": {"type": "string"}, "flag": {"type": "boolean"}}[call]

    def mapping(self, node: Key, loose: bool) -> dict:
        props = {k: self.key(c, loose) for k, c in node.children.items() if k not in (ITEMS, NAMES)}
        out: dict[str, Any] = {"type": "object", "properties": props,
                               "additionalProperties": self.key(node.children[NAMES], loose)
                               if NAMES in node.children else False}
        required = [k for k, c in node.children.items() if c.required and k not in (ITEMS, NAMES)]
        if required and not loose:
            out["required"] = required
        if node.cases and not loose:
            out["allOf"] = [self.case(node.cases, value) for value in node.cases["by"]]
        return out

    @staticmethod
    def case(cases: dict, value: Any) -> dict:
        """The keys a mapping may and must have when its type is ``value`` (the default: also absent)."""
        key, (allowed, required) = cases["key"], cases["by"][value]
        given: dict[str, Any] = {"properties": {key: {"const": value}}, "required": [key]}
        when = {"anyOf": [given, {"not": {"required": [key]}}]} if value == cases["default"] else given
        then: dict[str, Any] = {"propertyNames": {"enum": sorted(allowed)}}
        if required:
            then["required"] = sorted(required)
        return {"if": when, "then": then}

    def key(self, node: Key, loose: bool) -> dict:
        """One key (``loose``: as a variant gives it, optional and removable with null)."""
        override = describe.SCHEMAS.get(self.kind, {}).get(node.path)
        calls = {c: s for c, s in node.kinds.items() if c != "any"}
        options = [self.call(node, c, s, loose) for c, s in calls.items()]
        if override is not None:
            options.append(dict(override))
        elif not options and ITEMS in node.children:
            options.append({"type": "array", "items": self.key(node.children[ITEMS], loose)})
        elif not options and node.children:   # read whole, then key by key
            options.append(self.mapping(node, loose))
        out: dict[str, Any] = options[0] if len(options) == 1 else ({"anyOf": options} if options else {})
        if out and (loose or not node.required):   # null: the reader takes the default
            out = {"anyOf": [out, {"type": "null"}]}
        text = describe.meaning(self.kind, node.segments)
        return {"description": text, **out} if text else out


def json_schema(title: str, strict: dict[str, SchemaWriter], type_key: str = "", variants: bool = False) -> dict:
    """The schema of a file kind: one reader's (``strict`` of one entry), or one per value of
    ``type_key`` (the first the default); ``variants``: a file may be a ``variant_of`` another."""
    head: dict[str, Any] = {"$schema": "https://json-schema.org/draft/2020-12/schema", "title": f"pantocat {title}"}
    writers = list(strict.items())
    body = writers[-1][1].mapping(writers[-1][1].root, False)
    for value, w in reversed(writers[:-1]):
        body = {"if": {"type": "object", "properties": {type_key: {"const": writers[-1][0]}}, "required": [type_key]},
                "then": body, "else": w.mapping(w.root, False)}
    if not variants:
        return {**head, **body}
    loose = []
    for _, w in writers:
        s = w.mapping(w.root, True)
        s["properties"] = {"variant_of": {"type": "string", "description": describe.VARIANT_OF}, **s["properties"]}
        loose.append(s)
    return {**head, "if": {"type": "object", "required": ["variant_of"]}, "then": {"anyOf": loose}, "else": body}


def dumps(schema: dict) -> str:
    return json.dumps(schema, indent=1, ensure_ascii=False) + "\n"


# -- the file reference --------------------------------------------------------------------------
def _unit(spec: dict) -> str:
    return "" if spec.get("unit", "1") == "1" else f" [`{spec['unit']}`]"


_TYPES = {"section": "mapping", "sections": "list of mappings", "integer": "whole number", "choice": "one of",
          "string": "text", "flag": "true / false"}


def _type_text(node: Key, override: dict | None) -> str:
    out = []
    for call, spec in node.kinds.items():
        if call == "parameter":
            out.append("parameter" + (_unit(spec) or " (number)"))
        elif call == "quantity":
            out.append(("quantity" + _unit(spec)) if _unit(spec) else "number")
        elif call == "quantity_list":
            n = f"{spec['length']} × " if spec.get("length") else "list of "
            out.append(n + (_unit(spec).strip() or "numbers"))
        elif call in _TYPES:
            out.append(_TYPES[call])
    if not out:
        t = (override or {}).get("type")
        out.append({"array": "list", "object": "mapping", "integer": "whole number"}.get(t, "see meaning")
                   if t or override else "mapping" if node.children and ITEMS not in node.children else
                   "list" if node.children else "see meaning")
    return " or ".join(dict.fromkeys(out))


def _bounds_text(node: Key) -> str:
    out: list[str] = []
    for call, spec in node.kinds.items():
        u = _unit(spec).replace(" [", " ").replace("]", "").replace("`", "") if spec.get("unit", "1") != "1" else ""
        if call == "choice":
            out.append(" \\| ".join(f"`{a}`" for a in spec["allowed"]))
        if spec.get("positive"):
            out.append(f"> 0{u}")
        if spec.get("minimum") is not None:
            out.append(f">= {spec['minimum']:g}{u}")
        if spec.get("maximum") is not None:
            out.append(f"<= {spec['maximum']:g}{u}")
    return ", ".join(dict.fromkeys(out))


def _value_text(v: Any, unit: str) -> str:
    if v is None or v == []:
        return "none"
    if isinstance(v, bool):
        return "true" if v else "false"
    if isinstance(v, float):
        return "none" if v != v else f"{v:g}" + ("" if unit in ("", "1") else f" {unit}")
    return f"`{v}`" if v != "" else "empty"


def _required_for(node: Key, parent: Key | None) -> str:
    """'**required** for type: x' where only some values of the parent's type ask for the key."""
    if parent is None or not parent.cases:
        return ""
    values = [v for v, (_, required) in parent.cases["by"].items() if node.segments[-1] in required]
    return f"**required** for {parent.cases['key']}: {', '.join(map(str, values))}" if values else ""


def default_text(kind: str, node: Key, parent: Key | None = None) -> str:
    """'required', the default (SI units, as the reader holds it), or 'varies' (a bug of the tables)."""
    if node.required:
        return "**required**"
    if _required_for(node, parent):
        return _required_for(node, parent)
    given = describe.default_text(kind, node.path)
    if given is not None:
        return given
    unit = next((s.get("unit", "") for c, s in node.kinds.items() if "unit" in s), "")
    texts = {_value_text(v, unit) for v in node.defaults}
    if not texts:   # required where it is read: one of alternative forms (its meaning says which)
        return "in its form" if set(node.kinds) - {"any"} else "none"
    return texts.pop() if len(texts) == 1 else "varies"


def rows(kind: str, root: Key) -> list[Key]:
    """The keys a reference lists: every key but a list's items without a type of their own."""
    return [n for n in root.walk() if n.kinds or n.segments[-1] not in (ITEMS,)]


def markdown(kind: str, root: Key) -> str:
    """The reference table of one reader's keys."""
    lines = ["| key | type [unit] | default | allowed | meaning |", "|---|---|---|---|---|"]
    for n in rows(kind, root):
        override = describe.SCHEMAS.get(kind, {}).get(n.path)
        parent = root
        for seg in n.segments[:-1]:
            parent = parent.children[seg]
        lines.append(f"| `{n.path}` | {_type_text(n, override)} | {default_text(kind, n, parent)} | {_bounds_text(n)} | "
                     f"{describe.meaning(kind, n.segments) or '**undocumented**'} |")
    return "\n".join(lines) + "\n"
