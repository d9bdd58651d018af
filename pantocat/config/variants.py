"""Pantograph files written as a variant of another file (``variant_of:``).

``variant_of: base.yaml`` (relative to the variant's folder, else a shipped pantograph of that
name) loads the base, itself possibly a variant, and lays the variant's keys over it:

- mappings merge key by key, recursively; a value that is not a mapping on both sides replaces;
- a list whose base items all have a (unique) ``name:`` merges by name: a variant item with the
  name of a base item merges into it key by key (in the base's place), one with a new name is
  appended, ``{name: x, remove: true}`` removes item x;
- any other list replaces the base's list whole;
- ``key: null`` removes the key (e.g. ``mass: null`` on a body made ``kind: flexible``); removing
  a key the base does not have is refused, so a misspelt removal does not pass silently.

Only the merged mapping is read and validated; its problems name the variant file and say whose
variant it is, with list items named (``bodies[lower_rod]``), as the variant's positions differ.
"""
from __future__ import annotations

import re
from dataclasses import dataclass
from pathlib import Path
from typing import Any, Mapping

from ..errors import ConfigError, Problem
from .fields import load_yaml_file

VARIANT_KEY = "variant_of"
REMOVE_KEY = "remove"
_INDEX = re.compile(r"\[(\d+)\]")


@dataclass(frozen=True)
class ResolvedFile:
    """A model file with its bases merged in: ``chain`` is the file, its base, the base's base..."""

    data: dict
    chain: tuple[str, ...]

    @property
    def is_variant(self) -> bool:
        return len(self.chain) > 1

    def explain(self, exc: ConfigError) -> ConfigError:
        """``exc`` with the problems of the merged model put in this file "(a variant of ...)", and
        list items named: the merged model's positions are not the variant's."""
        if not self.is_variant:
            return exc
        where = f"{self.chain[0]} (" + ", ".join(f"a variant of {Path(b).name}" for b in self.chain[1:]) + ")"
        return ConfigError([Problem(where, _named_path(p.path, self.data), p.message) if p.file == self.chain[0]
                            else p for p in exc.problems])


def load_resolved(path: str | Path, shipped: Path | None = None) -> ResolvedFile:
    """The mapping of ``path`` with its ``variant_of`` chain merged in (a plain copy: no YAML
    anchor shared between keys). ``shipped``: the folder a bare base name is looked up in last."""
    return _resolve(str(path), shipped, (), None)


def _resolve(file: str, shipped: Path | None, seen: tuple[Path, ...], via: str | None) -> ResolvedFile:
    """``via``: the variant that names ``file`` as its base (its ``variant_of`` is blamed when
    ``file`` cannot be read); ``seen``: the variants on the way here, to find a cycle."""
    try:
        data = _copy(load_yaml_file(file))
    except ConfigError as exc:
        if via is None:
            raise
        raise ConfigError([Problem(via, VARIANT_KEY, f"base file {p}") for p in exc.problems]) from None
    if VARIANT_KEY not in data:
        return ResolvedFile(data, (file,))
    base_file = _base_path(file, data.pop(VARIANT_KEY), shipped)
    here = Path(file).resolve()
    if base_file.resolve() in (*seen, here):
        loop = " -> ".join(p.name for p in (*seen, here, base_file.resolve()))
        raise ConfigError([Problem(file, VARIANT_KEY, f"the variants form a cycle: {loop}")])
    base = _resolve(str(base_file), shipped, (*seen, here), file)
    problems: list[Problem] = []
    merged = _merge(base.data, data, "", file, problems)
    if problems:
        raise ConfigError(problems)
    return ResolvedFile(merged, (file, *base.chain))


def _base_path(file: str, name: Any, shipped: Path | None) -> Path:
    if not isinstance(name, str) or not name.strip():
        raise ConfigError([Problem(file, VARIANT_KEY, "expected the name of the base file, relative to this "
                                                      "file, e.g. variant_of: generic-highspeed-multibody.yaml")])
    candidates = [Path(file).parent / name]
    if shipped is not None and Path(name).name == name:
        candidates.append(shipped / (name if name.endswith(".yaml") else f"{name}.yaml"))
    for c in candidates:
        if c.is_file():
            return c
    looked = ", ".join(str(c) for c in candidates)
    raise ConfigError([Problem(file, VARIANT_KEY, f"base file '{name}' not found (looked for {looked})")])


def _copy(value: Any) -> Any:
    """A copy with every mapping and list new: YAML anchors (``*steel``) become independent values."""
    if isinstance(value, Mapping):
        return {k: _copy(v) for k, v in value.items()}
    if isinstance(value, list):
        return [_copy(v) for v in value]
    return value


def _key(path: str, key: Any) -> str:
    return f"{path}.{key}" if path else str(key)


def _merge(base: Mapping, over: Mapping, path: str, file: str, problems: list[Problem]) -> dict:
    out = dict(base)   # the base's key order; new keys after it
    for key, value in over.items():
        here = _key(path, key)
        if value is None:
            if key in out:
                del out[key]
            else:
                problems.append(Problem(file, here, f"'{key}: null' removes a key of the base file, which has "
                                                    f"no '{key}' here; keys here: {', '.join(map(str, out)) or '(none)'}"))
        elif isinstance(out.get(key), Mapping) and isinstance(value, Mapping):
            out[key] = _merge(out[key], value, here, file, problems)
        elif _named(out.get(key)) and isinstance(value, list):
            out[key] = _merge_named(out[key], value, here, file, problems)
        else:
            out[key] = value
    return out


def _named(value: Any) -> bool:
    """A list of items with unique names: merged by name."""
    if not isinstance(value, list) or not value:
        return False
    names = [item.get("name") if isinstance(item, Mapping) else None for item in value]
    return all(isinstance(n, str) for n in names) and len(set(names)) == len(names)


def _merge_named(base: list, over: list, path: str, file: str, problems: list[Problem]) -> list:
    items = {item["name"]: item for item in base}   # in the base's order; new names appended
    given: set[str] = set()
    for i, item in enumerate(over):
        here = f"{path}[{i}]"
        name = item.get("name") if isinstance(item, Mapping) else None
        if not isinstance(name, str):
            problems.append(Problem(file, here, f"the base's items here are named ({', '.join(items)}): each item "
                                                "of a variant names the item it changes, adds or removes (name: ...)"))
            continue
        if name in given:
            problems.append(Problem(file, here, f"'{name}' is named twice in this list"))
            continue
        given.add(name)
        if REMOVE_KEY in item:
            _remove(items, item, here, file, problems)
        elif name in items:
            items[name] = _merge(items[name], item, here, file, problems)
        else:
            items[name] = item
    return list(items.values())


def _remove(items: dict, item: Mapping, here: str, file: str, problems: list[Problem]) -> None:
    name = item["name"]
    if item[REMOVE_KEY] is not True or set(item) != {"name", REMOVE_KEY}:
        problems.append(Problem(file, _key(here, REMOVE_KEY), f"to remove an item give only its name and "
                                                              f"'remove: true', e.g. {{name: {name}, remove: true}}"))
    elif name not in items:
        problems.append(Problem(file, here, f"no item '{name}' in the base to remove; items: {', '.join(items)}"))
    else:
        del items[name]


def _named_path(path: str, data: Any) -> str:
    """``bodies[2].mass`` -> ``bodies[lower_rod].mass``: the merged list's position is not the variant's."""
    out, node, pos = [], data, 0
    for m in _INDEX.finditer(path):
        node = _walk(node, path[pos:m.start()])
        i = int(m.group(1))
        item = node[i] if isinstance(node, list) and i < len(node) else None
        name = item.get("name") if isinstance(item, Mapping) else None
        out.append(path[pos:m.start()] + (f"[{name}]" if isinstance(name, str) else m.group(0)))
        node, pos = item, m.end()
    return "".join(out) + path[pos:]


def _walk(node: Any, keys: str) -> Any:
    for k in (k for k in keys.split(".") if k):
        node = node.get(k) if isinstance(node, Mapping) else None
    return node
