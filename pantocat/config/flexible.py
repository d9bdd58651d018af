"""Flexible bodies of a multibody pantograph (``kind: flexible``): geometry, material, mesh and
reduction settings of one Craig-Bampton body, read from the body's ``flexible:`` section.

Shapes: ``tube`` — a straight circular tube whose axis starts at the first of two named points of
the drawing pose and runs towards the second, ``length`` long (default: the distance between the
two points). Its wall is ``wall`` or ``(outer_diameter - inner_diameter) / 2``.

The interfaces are named points where joints attach; each must lie on the tube's axis segment
within ``tolerance`` (default 1 mm). The finite-element model meshes the tube in its own frame
(axis along local x from 0 to ``length``); :attr:`FlexibleBody.interface_positions` are the
interfaces' positions along that axis.

Mass, centre of mass and in-plane inertia of the body follow from the geometry and the density
(a hollow cylinder), so the rigid linkage kinematics and the FE model describe the same body.
"""
from __future__ import annotations

from dataclasses import dataclass

import numpy as np

from .fields import Reader

SHAPES = ("tube",)
DEFAULT_TOLERANCE = 1e-3   # m, how far an interface point may lie from the tube's axis segment


@dataclass(frozen=True)
class Material:
    youngs_modulus: float   # Pa
    poissons_ratio: float   # 1
    density: float          # kg/m^3

    @property
    def shear_modulus(self) -> float:
        return self.youngs_modulus / (2.0 * (1.0 + self.poissons_ratio))


@dataclass(frozen=True)
class FlexibleBody:
    """One flexible body: a straight tube, its material, its mesh and its Craig-Bampton basis."""

    shape: str
    start: tuple[float, float]          # m, drawing pose: the tube axis begins here
    direction: tuple[float, float]      # unit vector along the axis, drawing pose
    length: float                       # m
    outer_diameter: float               # m
    inner_diameter: float               # m
    material: Material
    mesh_size: float                    # m, largest element edge (netgen maxh)
    modes: int                          # fixed-interface eigenmodes kept beside the interface modes
    interfaces: tuple[str, ...]         # point names
    interface_positions: tuple[float, ...]   # m along the axis from ``start``
    interface_tolerance: float = DEFAULT_TOLERANCE   # m, how far a joint point may lie from an interface

    @property
    def outer_radius(self) -> float:
        return 0.5 * self.outer_diameter

    @property
    def inner_radius(self) -> float:
        return 0.5 * self.inner_diameter

    @property
    def area(self) -> float:
        """Cross-section area, m^2."""
        return np.pi * (self.outer_radius ** 2 - self.inner_radius ** 2)

    @property
    def second_moment(self) -> float:
        """Second moment of area about a diameter, m^4."""
        return np.pi / 4.0 * (self.outer_radius ** 4 - self.inner_radius ** 4)

    @property
    def mass(self) -> float:
        return self.material.density * self.area * self.length

    @property
    def centre_of_mass(self) -> tuple[float, float]:
        s, d = np.array(self.start), np.array(self.direction)
        c = s + 0.5 * self.length * d
        return float(c[0]), float(c[1])

    @property
    def inertia(self) -> float:
        """About the centre of mass, normal to the drawing plane (kg m^2): m (3 (Ro^2 + Ri^2) + L^2) / 12."""
        return self.mass * (3.0 * (self.outer_radius ** 2 + self.inner_radius ** 2) + self.length ** 2) / 12.0

    def fe_inputs(self) -> dict:
        """Everything the reduced model depends on, in SI units (the cache key is made from it)."""
        return {"shape": self.shape, "length_m": self.length, "outer_diameter_m": self.outer_diameter,
                "inner_diameter_m": self.inner_diameter, "youngs_modulus_Pa": self.material.youngs_modulus,
                "poissons_ratio": self.material.poissons_ratio, "density_kg_m3": self.material.density,
                "mesh_size_m": self.mesh_size, "modes": self.modes,
                "interface_positions_m": list(self.interface_positions)}


def read_material(r: Reader | None) -> Material:
    if r is None:
        return Material(float("nan"), float("nan"), float("nan"))
    m = Material(youngs_modulus=r.parameter("youngs_modulus", "Pa", positive=True),
                 poissons_ratio=r.parameter("poissons_ratio", "1", minimum=0.0, maximum=0.4999),
                 density=r.parameter("density", "kg/m**3", positive=True))
    r.string("name", default="")
    r.finish()
    return m


def _read_diameters(f: Reader) -> tuple[float, float]:
    """Outer and inner diameter (m) from ``outer_diameter`` and ``wall`` or ``inner_diameter``."""
    outer = f.quantity("outer_diameter", "m", positive=True)
    has_wall, has_inner = f.has("wall"), f.has("inner_diameter")
    if has_wall == has_inner:
        f.error("wall", "give the tube's 'wall' thickness or its 'inner_diameter' (one of the two)")
        return outer, float("nan")
    if has_wall:
        wall = f.quantity("wall", "m", positive=True)
        if wall > 0 and outer == outer and wall >= 0.5 * outer:
            f.error("wall", f"{wall * 1e3:g} mm is not less than the outer radius {0.5e3 * outer:g} mm: "
                            "a tube needs a hole (a solid rod is not a tube shape yet)")
            return outer, float("nan")
        return outer, outer - 2.0 * wall
    inner = f.quantity("inner_diameter", "m", positive=True)
    if inner > 0 and outer == outer and inner >= outer:
        f.error("inner_diameter", f"{inner * 1e3:g} mm must be less than the outer diameter {outer * 1e3:g} mm")
        return outer, float("nan")
    return outer, inner


def _read_axis(f: Reader, points: dict[str, tuple[float, float]]) -> tuple[np.ndarray, np.ndarray, float]:
    """Start point, unit direction and distance of the two axis points (NaN when unusable)."""
    bad = (np.full(2, np.nan), np.full(2, np.nan), float("nan"))
    raw = f.data.get("axis") if f.has("axis") else None
    if not (isinstance(raw, list) and len(raw) == 2 and all(isinstance(p, str) for p in raw)):
        f.error("axis", "expected two point names [from, to]: the tube's axis starts at the first")
        return bad
    for i, p in enumerate(raw):
        if p not in points:
            f.error(f"axis[{i}]", f"point '{p}' is not defined under 'points'")
    if any(p not in points for p in raw):
        return bad
    a, b = np.array(points[raw[0]]), np.array(points[raw[1]])
    dist = float(np.linalg.norm(b - a))
    if dist == 0.0:
        f.error("axis", f"points '{raw[0]}' and '{raw[1]}' coincide: no direction")
        return bad
    return a, (b - a) / dist, dist


def _read_interfaces(f: Reader, points: dict[str, tuple[float, float]], start: np.ndarray, direction: np.ndarray,
                     length: float, spacing: float, tol: float) -> tuple[list[str], list[float]]:
    """Interface point names and their positions along the axis; each must lie on the body."""
    raw = f.data.get("interfaces") if f.has("interfaces") else None
    if not (isinstance(raw, list) and raw and all(isinstance(p, str) for p in raw)):
        f.error("interfaces", "expected a non-empty list of point names (where the body's joints attach)")
        return [], []
    if len(set(raw)) != len(raw):
        f.error("interfaces", f"interface points must be distinct, got {raw}")
    names, along = [], []
    for i, p in enumerate(raw):
        if p not in points:
            f.error(f"interfaces[{i}]", f"point '{p}' is not defined under 'points'")
            continue
        if not (length == length and np.all(np.isfinite(direction))):
            continue
        rel = np.array(points[p]) - start
        s = float(rel @ direction)
        s_on = min(max(s, 0.0), length)
        off = float(np.linalg.norm(rel - s_on * direction))
        if off > tol:
            f.error(f"interfaces[{i}]", f"point '{p}' is {off * 1e3:.1f} mm off the body (from its axis, "
                                        f"{length:g} m long; tolerance {tol * 1e3:g} mm)")
            continue
        names.append(p)
        along.append(s_on)
    order = np.argsort(along)
    for i, j in zip(order, order[1:]):
        if spacing == spacing and along[j] - along[i] < spacing:
            f.error("interfaces", f"points '{names[i]}' and '{names[j]}' are {1e3 * (along[j] - along[i]):.0f} mm "
                                  f"apart along the body: interfaces need at least one outer diameter "
                                  f"({spacing * 1e3:g} mm) between them")
    return names, along


def read_flexible(f: Reader, points: dict[str, tuple[float, float]]) -> FlexibleBody:
    """The ``flexible:`` section of a body; problems are recorded on ``f`` with their key paths."""
    shape = f.choice("shape", SHAPES)
    start, direction, dist = _read_axis(f, points)
    length = f.quantity("length", "m", default=dist, positive=True)
    outer, inner = _read_diameters(f)
    material = read_material(f.section("material"))
    mesh_size = f.quantity("mesh_size", "m", positive=True)
    if mesh_size == mesh_size and length == length and mesh_size > length:
        f.error("mesh_size", f"{mesh_size:g} m is longer than the body ({length:g} m)")
    modes = f.integer("modes", minimum=1)
    tol = f.quantity("tolerance", "m", default=DEFAULT_TOLERANCE, positive=True)
    names, along = _read_interfaces(f, points, start, direction, length, outer, tol)
    f.finish()
    return FlexibleBody(shape=shape, start=(float(start[0]), float(start[1])),
                        direction=(float(direction[0]), float(direction[1])), length=length,
                        outer_diameter=outer, inner_diameter=inner, material=material, mesh_size=mesh_size,
                        modes=modes, interfaces=tuple(names), interface_positions=tuple(along),
                        interface_tolerance=tol)
