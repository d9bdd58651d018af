"""Changing one value of a loaded simulation configuration by its path.

A path names fields of the configuration dataclasses, dot-separated:

- ``speed``, ``distance``, ``solver.time_step``, ``contact.stiffness`` … on the simulation;
- ``catenary.<field>`` on the catenary model;
- ``pantograph.<field>`` on the model of every pantograph of the simulation, e.g.
  ``pantograph.head_suspension.stiffness``; items of a list that have names are picked by name:
  ``pantograph.masses.head.mass``;
- ``pantograph`` alone: the value is a pantograph file (replaces the model).

Values carry units (``'350 N/m'``); they are converted to SI once, checked against the unit of the
field (:data:`FIELD_UNITS`). The configuration is rebuilt with :func:`dataclasses.replace` at every
level, so the original is untouched.
"""
from __future__ import annotations

import dataclasses
from pathlib import Path
from typing import Any

from ..config.fields import Reader
from ..config.simulation import SimulationConfig
from ..errors import ConfigError, Problem
from ..pantograph import kind_of
from ..units import UnitError, parse_quantity

# SI unit of each field a study may vary (by field name; "contact.friction" is a coefficient)
FIELD_UNITS = {
    "mass": "kg", "inertia": "kg*m**2", "stiffness": "N/m", "damping": "N*s/m", "stop_stiffness": "N/m",
    "travel_up": "m", "travel_down": "m", "stop_up": "m", "stop_down": "m", "static_uplift": "N",
    "aero_v2": "N*s**2/m**2", "aero_v1": "N*s/m", "speed": "m/s", "distance": "m", "time_step": "s",
    "spectral_radius": "1", "element_length": "m", "newton_tolerance": "1", "exponent": "1",
    "piston_area": "m**2", "rod_area": "m**2", "dead_volume_cap": "m**3", "dead_volume_rod": "m**3",
    "polytropic_index": "1", "supply_pressure": "Pa", "orifice": "m**3/(s*Pa)", "valve_closing_pressure": "Pa",
    "valve_leakage": "1", "working_zone": "m", "stroke": "m", "friction_force": "N", "friction_velocity": "m/s",
    "filter_hz": "Hz", "x_offset": "m", "height": "m", "tension": "N", "mass_per_length": "kg/m",
    "mb_tolerance": "1", "mb_max_step": "s", "damper_raising": "N*m*s/rad", "damper_lowering": "N*m*s/rad",
}
CONTEXT_UNITS = {("contact", "friction"): "1"}
SIGNED = {"x_offset"}   # may be negative


def unit_of(path: str) -> str | None:
    parts = path.split(".")
    if len(parts) >= 2 and (parts[-2], parts[-1]) in CONTEXT_UNITS:
        return CONTEXT_UNITS[(parts[-2], parts[-1])]
    return FIELD_UNITS.get(parts[-1])


def _fields(obj) -> list[str]:
    return [f.name for f in dataclasses.fields(obj) if f.name not in ("provenance", "file", "type", "name")]


class _PathError(Exception):
    def __init__(self, message: str):
        super().__init__(message)


def _replace(obj: Any, parts: list[str], value: float, done: list[str]) -> Any:
    here = ".".join(done) or "(top level)"
    if isinstance(obj, tuple) and obj and all(hasattr(o, "name") for o in obj):
        names = [o.name for o in obj]
        if parts[0] not in names:
            raise _PathError(f"no item '{parts[0]}' under '{here}'; items: {', '.join(names)}")
        if len(parts) == 1:
            raise _PathError(f"'{'.'.join(done + parts)}' is an item, not a value; fields: {', '.join(_fields(obj[0]))}")
        i = names.index(parts[0])
        return obj[:i] + (_replace(obj[i], parts[1:], value, done + parts[:1]),) + obj[i + 1:]
    if not dataclasses.is_dataclass(obj):
        raise _PathError(f"'{here}' is a value, it has no field '{parts[0]}'")
    allowed = _fields(obj)
    if parts[0] not in allowed:
        raise _PathError(f"unknown field '{parts[0]}' under '{here}'; allowed fields: {', '.join(allowed)}")
    current = getattr(obj, parts[0])
    if len(parts) == 1:
        if not (isinstance(current, (int, float)) or current is None) or isinstance(current, bool):
            raise _PathError(f"'{'.'.join(done + parts)}' is not a number; its fields: "
                             f"{', '.join(_fields(current)) if dataclasses.is_dataclass(current) else type(current).__name__}")
        return dataclasses.replace(obj, **{parts[0]: value})
    if current is None:
        raise _PathError(f"'{'.'.join(done + parts[:1])}' is not set in this model")
    return dataclasses.replace(obj, **{parts[0]: _replace(current, parts[1:], value, done + parts[:1])})


def parse_value(path: str, raw: Any, file: str, key: str) -> float:
    """SI value of ``raw`` for the field at ``path``; ConfigError naming ``file`` and ``key``."""
    unit = unit_of(path)
    if unit is None:
        raise ConfigError([Problem(file, key, f"no unit is known for '{path}', so it cannot be varied; variable "
                                              f"fields: {', '.join(sorted(FIELD_UNITS))}")])
    try:
        v = parse_quantity(raw, unit)
    except UnitError as exc:
        raise ConfigError([Problem(file, key, str(exc))]) from None
    if v < 0 and path.split(".")[-1] not in SIGNED:
        raise ConfigError([Problem(file, key, f"must be >= 0, got {raw!r}")])
    return v


def check_path(cfg: SimulationConfig, path: str, file: str, key: str) -> None:
    """ConfigError naming ``file`` and ``key`` if ``path`` does not name a number in ``cfg``
    (listing the fields allowed where it goes wrong)."""
    parts = path.split(".")
    try:
        if parts[0] == "pantograph":
            for p in cfg.pantographs:
                _replace(p.model, parts[1:], 0.0, ["pantograph"])
        elif parts[0] == "catenary":
            _replace(cfg.catenary, parts[1:], 0.0, ["catenary"])
        elif parts[0] not in _fields(cfg) or parts[0] == "pantographs":
            raise _PathError(f"unknown field '{parts[0]}' at the top level; allowed: pantograph, catenary, "
                             f"{', '.join(f for f in _fields(cfg) if f not in ('pantographs', 'catenary'))}")
        else:
            _replace(cfg, parts, 0.0, [])
    except _PathError as exc:
        raise ConfigError([Problem(file, key, f"parameter path '{path}': {exc}")]) from None


def apply(cfg: SimulationConfig, path: str, raw: Any, file: str, key: str) -> SimulationConfig:
    """``cfg`` with the value at ``path`` replaced by ``raw`` (a quantity, or a file for ``pantograph``)."""
    from ..config.pantograph import load_pantograph
    from ..config.registry import resolve

    parts = path.split(".")
    try:
        if parts[0] == "pantograph":
            if len(parts) == 1:
                if not isinstance(raw, str):
                    raise ConfigError([Problem(file, key, "expected a pantograph file")])
                model = load_pantograph(resolve(raw, "pantograph", file, file, key))
                return cfg.with_changes(pantographs=tuple(dataclasses.replace(p, model=model)
                                                          for p in cfg.pantographs))
            for p in cfg.pantographs:  # the path first, then its value: an unknown path is named as such
                _replace(p.model, parts[1:], 0.0, ["pantograph"])
            value = parse_value(path, raw, file, key)
            placements = tuple(dataclasses.replace(p, model=_replace(p.model, parts[1:], value, ["pantograph"]))
                               for p in cfg.pantographs)
            for p in placements:
                _check_model(p.model, file, key)
            return cfg.with_changes(pantographs=placements)
        if parts[0] == "catenary":
            _replace(cfg.catenary, parts[1:], 0.0, ["catenary"])
            value = parse_value(path, raw, file, key)
            return cfg.with_changes(catenary=_replace(cfg.catenary, parts[1:], value, ["catenary"]))
        if parts[0] not in _fields(cfg) or parts[0] == "pantographs":
            raise _PathError(f"unknown field '{parts[0]}' at the top level; allowed: pantograph, catenary, "
                             f"{', '.join(f for f in _fields(cfg) if f not in ('pantographs', 'catenary'))}")
        _replace(cfg, parts, 0.0, [])
        return _replace(cfg, parts, parse_value(path, raw, file, key), [])
    except _PathError as exc:
        raise ConfigError([Problem(file, key, f"parameter path '{path}': {exc}")]) from None


def _check_model(model, file: str, key: str) -> None:
    """A changed value checked as the model file's reader would (a pneumatic head's consistency)."""
    r = Reader(file, {}, key)
    for seat in {s.key: s for s in kind_of(model).head_suspensions(model)}.values():  # a shared head once
        seat.suspension.check(r, f"{seat.key}.")
    r.raise_if_problems()


def apply_all(cfg: SimulationConfig, parameters: dict[str, Any], file: str, key: str) -> SimulationConfig:
    # a pantograph file first: the other paths change that model
    for path in sorted(parameters, key=lambda p: p != "pantograph"):
        cfg = apply(cfg, path, parameters[path], file, f"{key}.{path}" if key else path)
    return cfg


def check_speeds(cfg: SimulationConfig, file: str, key: str) -> None:
    c_wave = cfg.catenary.contact_wire.wave_speed
    if cfg.speed >= c_wave:
        raise ConfigError([Problem(file, key, f"{cfg.speed * 3.6:.0f} km/h at or above the contact wire's wave speed "
                                              f"{c_wave * 3.6:.0f} km/h: no steady contact is possible")])


def label(value: Any) -> str:
    return str(value).replace(" ", "").replace("/", "_per_").replace("*", "")


def case_name(parameters: dict[str, Any]) -> str:
    return "-".join(f"{p.split('.')[-1]}={Path(str(v)).stem if p == 'pantograph' else label(v)}"
                    for p, v in parameters.items())
