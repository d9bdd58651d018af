"""``pantocat new KIND --from SHIPPED --out FILE``: a file of your own, started from a shipped one.

The shipped model (a variant merged with its bases) is written out key by key with each key's
meaning as a comment (:mod:`pantocat.config.describe`). Every physical value keeps the shipped
number but loses its provenance: ``provenance: TODO`` and the shipped source in the comment, so
``pantocat check`` names each value not yet replaced by one of the user's line or pantograph.
"""
from __future__ import annotations

from pathlib import Path
from typing import Any, Mapping

import yaml

from ..config import describe
from ..config.fields import load_yaml_file
from ..config.registry import KINDS, resolve
from ..config.variants import load_resolved
from ..errors import ConfigError, Problem
from .formats import SCHEMAS

TODO = "TODO"
NEW_KINDS = ("catenary", "pantograph")
_HEADER = """# yaml-language-server: $schema={schema}
# A {kind} of your own, started by `pantocat new {kind} --from {origin}`.
# Every value below is the shipped model's. Replace each with yours and give its provenance
# (published | secondary | assumed) and source in place of TODO; `pantocat check {out}` lists
# what is still to do. Every key: docs/file-reference.md.
"""


def _scalar(value: Any) -> str:
    return yaml.safe_dump(value, default_flow_style=True, allow_unicode=True, width=10_000, sort_keys=False).strip().removesuffix("\n...").removesuffix("...").strip()


class _Writer:
    """YAML text with one comment per key (its meaning) and provenance left for the user."""

    def __init__(self, reader_kind: str):
        self.kind = reader_kind
        self.lines: list[str] = []

    def comment(self, segments: tuple[str, ...]) -> str:
        text = describe.meaning(self.kind, self._normal(segments))
        return f"   # {text}" if text else ""

    def _normal(self, segments: tuple[str, ...]) -> tuple[str, ...]:
        for free in describe.FREE_NAMES.get(self.kind, ()):
            if segments[:len(free)] == free and len(segments) > len(free):
                segments = (*free, "*", *segments[len(free) + 1:])
        return segments

    def mapping(self, data: Mapping, indent: str, segments: tuple[str, ...], first: str = "") -> None:
        for i, (key, value) in enumerate(data.items()):
            lead = first if i == 0 and first else indent
            self.entry(str(key), value, lead, indent, (*segments, str(key)))

    def entry(self, key: str, value: Any, lead: str, indent: str, segs: tuple[str, ...]) -> None:
        if isinstance(value, Mapping) and "provenance" in value:
            value = self._unprovenanced(value)
        if isinstance(value, Mapping) and value and "value" not in value:
            self.lines.append(f"{lead}{key}:{self.comment(segs)}")
            self.mapping(value, indent + "  ", segs)
        elif isinstance(value, list) and value and all(isinstance(v, Mapping) for v in value):
            self.lines.append(f"{lead}{key}:{self.comment(segs)}")
            for item in value:
                self.mapping(item, indent + "    ", (*segs, "[]"), first=indent + "  - ")
        else:
            self.lines.append(f"{lead}{key}: {_scalar(value)}{self.comment(segs)}")

    @staticmethod
    def _unprovenanced(value: Mapping) -> dict:
        was = f"shipped: {value.get('provenance')}" + (f", {value['source']}" if value.get("source") else "")
        return {**{k: v for k, v in value.items() if k not in ("provenance", "source")},
                "provenance": TODO, "source": f"{TODO} ({was})"}


def template(kind: str, origin: str, out: str) -> str:
    """The text of a new ``kind`` file from the shipped (or any) file ``origin``."""
    if kind not in NEW_KINDS:
        raise ConfigError([Problem("command line", "KIND", f"got {kind!r}; allowed values: {', '.join(NEW_KINDS)}")])
    path = resolve(origin, kind, None, "command line", "--from")
    data = load_resolved(path, KINDS["pantograph"]).data if kind == "pantograph" else dict(load_yaml_file(path))
    reader_kind = kind if kind == "catenary" else data.get("type", "lumped")
    w = _Writer(reader_kind)
    w.mapping(data, "", ())
    head = _HEADER.format(schema=SCHEMAS / f"{kind}.schema.json", kind=kind, origin=path.stem, out=out)
    return head + "\n".join(w.lines) + "\n"


def new_command(kind: str, origin: str, out: str) -> int:
    """``pantocat new``: write the template (never over an existing file)."""
    target = Path(out)
    if target.exists():
        raise ConfigError([Problem("command line", "--out", f"{out} exists; give a new file name")])
    text = template(kind, origin, out)
    target.parent.mkdir(parents=True, exist_ok=True)
    target.write_text(text, encoding="utf-8")
    todo = text.count(f"provenance: {TODO}")
    print(f"wrote {out}: {todo} values from {origin} to replace with yours (provenance: TODO); "
          f"`pantocat check {out}` lists them")
    return 0
