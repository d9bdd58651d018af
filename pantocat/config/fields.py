"""Reading YAML mappings into typed values while collecting every problem with its key path.

A :class:`Reader` wraps one mapping. Each ``quantity``/``choice``/... call records the key as
known, so :meth:`Reader.finish` can name unknown keys together with the allowed ones. Problems
are collected, not raised, so a user sees everything wrong with a file at once.
"""
from __future__ import annotations

from dataclasses import dataclass
from pathlib import Path
from typing import Any, Callable, Iterable, Mapping

import yaml

from ..errors import ConfigError, Problem
from ..units import UnitError, parse_quantity

PROVENANCE_LABELS = ("published", "secondary", "assumed")
# libyaml's parser where PyYAML has it (the same safe constructors and resolver, ~10x faster)
_LOADER = getattr(yaml, "CSafeLoader", yaml.SafeLoader)
_MISSING = object()
# Listeners told of every key a reader asks for, with its type, unit, default and bounds: the
# file reference and the JSON Schemas are made from what the readers ask (config/schema.py).
# Empty while files are only read.
LISTENERS: list[Callable[["Reader", str, str, dict], None]] = []


@dataclass(frozen=True)
class Provenance:
    """Where a physical value came from (PyBaMM-style citation per parameter)."""

    label: str
    source: str = ""


def load_yaml_file(path: str | Path) -> Mapping[str, Any]:
    """Read a YAML file with ``safe_load``; any failure is a :class:`ConfigError` naming the file."""
    p = Path(path)
    if not p.exists():
        raise ConfigError([Problem(str(path), "", "file not found")])
    if p.is_dir():
        raise ConfigError([Problem(str(path), "", "is a directory, expected a YAML file")])
    try:
        data = yaml.load(p.read_text(encoding="utf-8"), Loader=_LOADER)
    except yaml.YAMLError as exc:
        mark = getattr(exc, "problem_mark", None)
        where = f"line {mark.line + 1}, column {mark.column + 1}" if mark else ""
        msg = getattr(exc, "problem", None) or str(exc)
        raise ConfigError([Problem(str(path), where, f"invalid YAML: {msg}")]) from None
    except UnicodeDecodeError:
        raise ConfigError([Problem(str(path), "", "is not a UTF-8 text file")]) from None
    if not isinstance(data, Mapping):
        raise ConfigError([Problem(str(path), "", "expected a mapping of keys at the top level")])
    return data


class Reader:
    """Typed access to one YAML mapping; problems go to a list shared with child readers."""

    def __init__(self, file: str, data: Mapping[str, Any], path: str = "",
                 problems: list[Problem] | None = None,
                 provenance: dict[str, Provenance] | None = None):
        self.file = file
        self.data = data
        self.path = path
        self.problems = problems if problems is not None else []
        self.provenance = provenance if provenance is not None else {}
        self._known: set[str] = set()
        self.quiet = False  # the inside of a physical parameter: described by the parameter itself

    def _note(self, key: str, kind: str, default: Any = _MISSING, **spec: Any) -> None:
        """Tell the listeners what this read asks for (``default`` left out: a required key)."""
        if LISTENERS and not self.quiet:
            spec["required"] = default is _MISSING
            if default is not _MISSING:
                spec["default"] = default
            for listen in LISTENERS:
                listen(self, key, kind, spec)

    # -- plumbing -------------------------------------------------------------------------
    def key_path(self, key: str | int) -> str:
        if isinstance(key, int):
            return f"{self.path}[{key}]"
        return f"{self.path}.{key}" if self.path else key

    def error(self, key: str | int | None, message: str) -> None:
        self.problems.append(Problem(self.file, self.key_path(key) if key is not None else self.path, message))

    def has(self, key: str) -> bool:
        self._known.add(key)
        self._note(key, "any", None)
        return key in self.data

    def _get(self, key: str, default: Any) -> Any:
        self._known.add(key)
        if key in self.data and self.data[key] is not None:
            return self.data[key]
        if default is _MISSING:
            self.error(key, "missing required key")
        return default

    def finish(self) -> None:
        """Report keys that no read asked for."""
        for key in self.data:
            if key not in self._known:
                allowed = ", ".join(sorted(self._known)) or "(none)"
                self.error(str(key), f"unknown key '{key}'; allowed keys here: {allowed}")

    def raise_if_problems(self) -> None:
        if self.problems:
            raise ConfigError(self.problems)

    # -- values ---------------------------------------------------------------------------
    def section(self, key: str, required: bool = True) -> "Reader | None":
        self._note(key, "section", *(() if required else (None,)))
        raw = self._get(key, _MISSING if required else None)
        if raw is None or raw is _MISSING:   # missing and required: reported by _get
            return None
        if not isinstance(raw, Mapping):
            self.error(key, f"expected a mapping, got {type(raw).__name__}")
            return None
        return Reader(self.file, raw, self.key_path(key), self.problems, self.provenance)

    def sections(self, key: str, required: bool = True) -> list["Reader"]:
        """A list of mappings (e.g. several pantographs)."""
        self._note(key, "sections", *(() if required else (None,)))
        raw = self._get(key, _MISSING if required else None)
        if raw is None or raw is _MISSING:   # absent: optional, or reported by _get
            return []
        if not isinstance(raw, list) or not raw:
            self.error(key, "expected a non-empty list of mappings")
            return []
        out = []
        for i, item in enumerate(raw):
            if not isinstance(item, Mapping):
                self.problems.append(Problem(self.file, f"{self.key_path(key)}[{i}]", "expected a mapping"))
                continue
            out.append(Reader(self.file, item, f"{self.key_path(key)}[{i}]", self.problems, self.provenance))
        return out

    def _check_range(self, key: str, value: float, unit: str, minimum: float | None,
                     maximum: float | None, positive: bool) -> bool:
        u = "" if unit == "1" else f" {unit}"
        if positive and not value > 0:
            self.error(key, f"must be > 0{u}, got {value:g}{u}")
            return False
        if minimum is not None and value < minimum:
            self.error(key, f"must be >= {minimum:g}{u}, got {value:g}{u}")
            return False
        if maximum is not None and value > maximum:
            self.error(key, f"must be <= {maximum:g}{u}, got {value:g}{u}")
            return False
        return True

    def _convert(self, key: str | int, raw: Any, unit: str) -> float | None:
        try:
            return parse_quantity(raw, unit)
        except UnitError as exc:
            self.error(key, str(exc))
            return None

    def quantity(self, key: str, unit: str, *, default: Any = _MISSING, minimum: float | None = None,
                 maximum: float | None = None, positive: bool = False) -> float:
        """A setting with a unit (``'1 m'``), not a physical parameter: no provenance needed."""
        self._note(key, "quantity", default, unit=unit, minimum=minimum, maximum=maximum, positive=positive)
        raw = self._get(key, default)
        if raw is default and default is not _MISSING:
            return default
        if raw is _MISSING:
            return float("nan")
        value = self._convert(key, raw, unit)
        if value is None:
            return float("nan")
        self._check_range(key, value, unit, minimum, maximum, positive)
        return value

    def parameter(self, key: str, unit: str, *, default: Any = _MISSING, minimum: float | None = None,
                  maximum: float | None = None, positive: bool = False) -> float:
        """A physical parameter: ``{value: '1.35 kg/m', provenance: secondary, source: '...'}``."""
        self._note(key, "parameter", default, unit=unit, minimum=minimum, maximum=maximum, positive=positive)
        raw = self._get(key, default)
        if raw is default and default is not _MISSING:
            return default
        if raw is _MISSING:
            return float("nan")
        if not isinstance(raw, Mapping):
            self.error(key, "a physical parameter needs a value and its provenance, e.g. "
                            f"{{value: '1.0 {unit}', provenance: assumed, source: '...'}}")
            return float("nan")
        sub = Reader(self.file, raw, self.key_path(key), self.problems, self.provenance)
        sub.quiet = True
        label = sub.choice("provenance", PROVENANCE_LABELS)
        source = sub.string("source", default="")
        value = sub.quantity("value", unit, minimum=minimum, maximum=maximum, positive=positive)
        sub.finish()
        self.provenance[self.key_path(key)] = Provenance(label, source)
        return value

    def quantity_list(self, key: str, unit: str, *, default: Any = _MISSING, minimum: float | None = None,
                      positive: bool = False, length: int | None = None) -> list[float]:
        self._note(key, "quantity_list", default, unit=unit, minimum=minimum, positive=positive, length=length)
        raw = self._get(key, default)
        if raw is default and default is not _MISSING:
            return default
        if raw is _MISSING:
            return []
        if not isinstance(raw, list):
            self.error(key, f"expected a list of quantities in {unit}")
            return []
        if length is not None and len(raw) != length:
            self.error(key, f"expected {length} values, got {len(raw)}")
        out = []
        for i, item in enumerate(raw):
            ipath = f"{key}[{i}]"
            v = self._convert(ipath, item, unit)
            if v is not None and self._check_range(ipath, v, unit, minimum, None, positive):
                out.append(v)
            else:
                out.append(float("nan"))
        return out

    def integer(self, key: str, *, default: Any = _MISSING, minimum: int | None = None) -> int:
        self._note(key, "integer", default, minimum=minimum)
        raw = self._get(key, default)
        if raw is default and default is not _MISSING:
            return default
        if raw is _MISSING:
            return 0
        if isinstance(raw, bool) or not isinstance(raw, int):
            self.error(key, f"expected a whole number, got {raw!r}")
            return 0
        if minimum is not None and raw < minimum:
            self.error(key, f"must be >= {minimum}, got {raw}")
        return raw

    def number(self, key: str, *, default: Any = _MISSING, minimum: float | None = None,
               maximum: float | None = None, positive: bool = False) -> float:
        """A dimensionless number."""
        return self.quantity(key, "1", default=default, minimum=minimum, maximum=maximum, positive=positive)

    def choice(self, key: str, allowed: Iterable[str], *, default: Any = _MISSING) -> str:
        allowed = tuple(allowed)
        self._note(key, "choice", default, allowed=allowed)
        raw = self._get(key, default)
        if raw is _MISSING:
            return allowed[0]
        if raw not in allowed:
            self.error(key, f"got {raw!r}; allowed values: {', '.join(allowed)}")
            return allowed[0]
        return raw

    def string(self, key: str, *, default: Any = _MISSING) -> str:
        self._note(key, "string", default)
        raw = self._get(key, default)
        if raw is _MISSING:
            return ""
        if not isinstance(raw, str):
            self.error(key, f"expected text, got {type(raw).__name__}")
            return ""
        return raw

    def flag(self, key: str, *, default: Any = _MISSING) -> bool | None:
        """true / false; with ``default=None`` an absent (or null) key is None: "the solver's own"."""
        self._note(key, "flag", default)
        raw = self._get(key, default)
        if raw is _MISSING:
            return False
        if raw is None and default is None:
            return None
        if not isinstance(raw, bool):
            self.error(key, f"expected true or false, got {raw!r}")
            return False
        return raw
