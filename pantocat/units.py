"""Unit parsing: strings such as ``'300 km/h'`` become SI floats once, at load time."""
from __future__ import annotations

import atexit
import json
import os
import re
import tempfile
from functools import lru_cache
from pathlib import Path

from .cache import cache_folder

MEMO_VERSION = 1  # bump when what a string means may change (a new rewrite rule, a new unit)

# Characters engineers type that pint does not read.
_REWRITE = (("·", "*"), ("²", "**2"), ("³", "**3"), ("⁻¹", "**-1"), ("−", "-"), ("µ", "u"))


class UnitError(ValueError):
    """A value whose unit is missing, unknown or of the wrong kind."""


@lru_cache(maxsize=None)
def _registry():
    """pint's registry, built on first use: importing pint and parsing its definitions cost
    0.3-1 s, more than a fast run's dynamics; pint keeps the parsed definitions in the cache folder."""
    import hashlib

    import pint

    folder = cache_folder()
    # pint's cache holds the paths of the definition files it parsed: one cache per pint install
    # (another virtual environment's cache pointed at files that had been deleted with it)
    install = hashlib.sha256(f"{pint.__version__} {Path(pint.__file__).resolve()}".encode()).hexdigest()[:16]
    try:
        ureg = pint.UnitRegistry(cache_folder=str(folder / "pint" / install) if folder else None)
    except Exception:  # noqa: BLE001  a cache only: pint writes it in place, so a process reading it
        # while another writes it (two test workers) can find it cut short (EOFError seen)
        ureg = pint.UnitRegistry(cache_folder=None)
    ureg.define("kmh = kilometer / hour")
    return ureg


@lru_cache(maxsize=None)
def _dimensionality(unit: str):
    return _registry().Quantity(1.0, unit).dimensionality


def _dimensionless(unit: str) -> bool:
    key = f"|{unit}"  # no quantity text starts with "|"
    known = _MEMO.get(key)
    if known is None:
        known = 0.0 if _dimensionality(unit) else 1.0
        _MEMO.put(key, known)
    return known == 1.0


class _Memo:
    """Quantities pint has read before (text, SI unit -> value), kept in the cache folder so that a
    run whose files hold only known strings does not import pint at all. Only successful reads are
    kept; a file that does not load is ignored and rewritten."""

    def __init__(self):
        folder = cache_folder()
        self.path = folder / f"quantities-v{MEMO_VERSION}.json" if folder else None
        self.known: dict[str, float] | None = None
        self.new = 0

    def get(self, key: str) -> float | None:
        if self.known is None:
            self.known = {}
            try:
                self.known = {str(k): float(v) for k, v in json.loads(self.path.read_text()).items()}
            except (OSError, ValueError, TypeError, AttributeError):
                pass
        return self.known.get(key)

    def put(self, key: str, value: float) -> None:
        if self.path is not None:
            self.known[key] = value
            self.new += 1
            if self.new == 1:
                atexit.register(self.save)

    def save(self) -> None:
        try:
            self.path.parent.mkdir(parents=True, exist_ok=True)
            fd, tmp = tempfile.mkstemp(dir=self.path.parent, suffix=".tmp")
            with os.fdopen(fd, "w") as f:
                json.dump(self.known, f)
            os.replace(tmp, self.path)
        except OSError:
            pass  # a cache only


_MEMO = _Memo()


def parse_quantity(value: object, unit: str) -> float:
    """Return ``value`` in SI base units, checking it has the dimension of ``unit``.

    ``unit`` is the SI unit expected (``'N/m'``, ``'m/s'``, ``'1'`` for dimensionless).
    Numbers without a unit are accepted only for dimensionless quantities: a bare ``300``
    for a speed is ambiguous and refused.
    """
    if isinstance(value, bool):
        raise UnitError(f"expected a quantity in {unit}, got {value!r}")
    if isinstance(value, (int, float)):
        if not _dimensionless(unit):
            raise UnitError(f"needs a unit, e.g. '{value} {unit}'")
        return float(value)
    if not isinstance(value, str):
        raise UnitError(f"expected a quantity such as '1.0 {unit}', got {type(value).__name__}")
    key = f"{value.strip()}|{unit}"
    known = _MEMO.get(key)
    if known is not None:
        return known
    out = _parse_text(value, unit)
    _MEMO.put(key, out)
    return out


def _parse_text(value: str, unit: str) -> float:
    """pint's reading of ``value`` in ``unit`` (its dimension checked)."""
    import pint

    ureg, expected = _registry(), _dimensionality(unit)
    text = value.strip()
    for a, b in _REWRITE:
        text = text.replace(a, b)
    if not re.match(r"^[+-]?(\d+\.?\d*|\.\d+)([eE][+-]?\d+)?", text):
        raise UnitError(f"'{value}' does not start with a number (expected e.g. '1.0 {unit}')")
    try:
        q = ureg.Quantity(text)
    except Exception as exc:  # pint raises several unrelated types
        raise UnitError(f"cannot read '{value}' as a quantity ({exc.__class__.__name__})") from None
    if not isinstance(q, pint.Quantity):
        q = ureg.Quantity(float(q), "")
    if q.dimensionality != expected:
        if not q.dimensionless and not expected:
            raise UnitError(f"'{value}' should be dimensionless")
        if q.dimensionless and expected:
            raise UnitError(f"'{value}' needs a unit, e.g. '{text} {unit}'")
        raise UnitError(f"'{value}' has the wrong unit: expected something convertible to {unit}")
    return float(q.to(unit).magnitude) if expected else float(q.to("").magnitude)
