"""The 3D choice of a simulation file: ``dimensions: 2 | 3``, the lateral input of each pantograph,
and the checks that only a 3D run needs (strip lengths, stagger within the strips, which solvers
and pantographs have a 3D model). The same catenary and pantograph files serve both dimensions;
in 2D their 3D-only data is ignored and listed in the run's notes (``resolved_config.json``)."""
from __future__ import annotations

import math
from pathlib import Path
from dataclasses import dataclass

from ..errors import Problem
from .fields import Reader
from .solvers import SOLVERS

DIMENSIONS = (2, 3)


@dataclass(frozen=True)
class LateralInput:
    """Lateral position of a pantograph's centre line (m, + right): ``offset`` plus a car-body sway
    ``amplitude`` sin(2 pi ``frequency`` t). 3D only."""

    offset: float = 0.0      # m
    amplitude: float = 0.0   # m
    frequency: float = 0.0   # Hz

    def at(self, t: float) -> float:
        if not self.amplitude:
            return self.offset
        return self.offset + self.amplitude * math.sin(2.0 * math.pi * self.frequency * t)

    def rate(self, t: float) -> float:
        """Lateral velocity (m/s) of the centre line."""
        if not self.amplitude:
            return 0.0
        w = 2.0 * math.pi * self.frequency
        return self.amplitude * w * math.cos(w * t)

    @property
    def given(self) -> bool:
        return bool(self.offset or self.amplitude)


def read_lateral_input(p: Reader) -> LateralInput:
    """``lateral: {offset: '0.1 m', sway: {amplitude: '0.05 m', frequency: '0.5 Hz'}}`` of one
    pantograph placement (absent: on the track centre line)."""
    lat = p.section("lateral", required=False)
    if lat is None:
        return LateralInput()
    offset = lat.quantity("offset", "m", default=0.0)
    amp = freq = 0.0
    sway = lat.section("sway", required=False)
    if sway is not None:
        amp = sway.quantity("amplitude", "m", minimum=0.0)
        freq = sway.quantity("frequency", "Hz", positive=True)
        sway.finish()
    lat.finish()
    return LateralInput(offset, amp, freq)


def read_dimensions(r: Reader) -> int:
    raw = r.data.get("dimensions", 2)
    r.has("dimensions")
    if raw not in DIMENSIONS or isinstance(raw, bool):
        r.error("dimensions", f"got {raw!r}; allowed values: 2 (planar model), 3 (stagger, lateral contact position, "
                              "horns)")
        return 2
    return int(raw)


def _strips_key(model) -> str:
    """Where a model file lists its strips (a multibody file under its head)."""
    return "head.strips" if model.type == "multibody" else "strips"


def three_d_only_data(catenary, placements) -> dict[str, list[str]]:
    """What in these models only a 3D run uses, per file (for the note of a planar run)."""
    out: dict[str, list[str]] = {}
    add = lambda where, key: out.setdefault(where, []).append(key)  # noqa: E731
    if catenary is not None:
        where = f"catenary {Path(catenary.file).name}"
        if catenary.lateral is not None and catenary.lateral.given:
            add(where, "stagger")
        for key in ("steady_arms", "messenger_supports"):
            sup = getattr(catenary, key)
            if sup is not None and sup.lateral_stiffness is not None:
                add(where, f"{key}.lateral_stiffness")
    for pl in placements:
        m = pl.model
        if m is None:
            continue
        where = f"pantograph {Path(m.file).name}"
        strips = _strips_key(m)
        for j, s in enumerate(m.strips):
            if getattr(s, "length", None) is not None:
                add(where, f"{strips}[{j}].length")
            if getattr(s, "crown", 0.0):
                add(where, f"{strips}[{j}].crown")
        for j, b in enumerate(getattr(m, "bodies", ())):
            if getattr(b, "width", 0.0):
                add(where, f"bodies[{j}].width")
        if getattr(m, "horns", None) is not None:
            add(where, "horns")
        if pl.lateral.given:
            add(f"pantograph '{pl.name}'", "lateral")
    return {k: sorted(set(v)) for k, v in out.items()}


def check_dimensions(r: Reader, dimensions: int, catenary, placements, solver) -> tuple[str, ...]:
    """Problems of a 3D run (added to ``r``); returns the run's notes."""
    if dimensions == 2:
        ignored = three_d_only_data(catenary, placements)
        text = "; ".join(f"{where}: {', '.join(keys)}" for where, keys in ignored.items())
        return (f"dimensions: 2 (planar model): 3D-only data ignored: {text}",) if ignored else ()
    spec = SOLVERS.get(solver.mode)
    if spec is not None and spec.implementation(3) is None:
        with_3d = " or ".join(f"'{s.name}'" for s in SOLVERS.values() if s.implementation(3) is not None)
        r.error("dimensions", f"dimensions: 3 runs with solver mode {with_3d} only; mode '{solver.mode}' keeps the "
                              "planar model (the fast solver and its co-simulation are vertical-only)")
    elif solver.wire_model != "ancf":
        r.error("dimensions", "dimensions: 3 uses the 3D ANCF cable; set solver.wire_model to 'ancf'")
    for i, pl in enumerate(placements):
        m = pl.model
        if m is None:
            continue
        for j, s in enumerate(m.strips):
            if s.length is None:
                r.problems.append(Problem(m.file, f"{_strips_key(m)}[{j}].length",
                                          f"dimensions: 3 needs the working length of strip '{s.name}', e.g. "
                                          "length: {value: '1.1 m', provenance: assumed, source: '...'} (a high-speed "
                                          "bow: 1.0-1.2 m)"))
        lengths = [s.length for s in m.strips if s.length is not None and s.length == s.length]
        if catenary is None or catenary.lateral is None or not lengths:
            continue
        half = min(lengths) / 2
        for k, z in enumerate(catenary.lateral.contact_wire):
            if abs(z) > half:
                r.problems.append(Problem(catenary.file, "stagger",
                                          f"contact wire stagger {z:+g} m at support {k + 1} lies beyond the working "
                                          f"length of pantograph '{pl.name}' ({min(lengths):g} m strips, "
                                          f"'{m.file}'): allowed |stagger| <= {half:g} m"))
                break
    return ()
