"""Flexible bodies of a multibody pantograph (``kind: flexible``): geometry, material, mesh and
reduction settings of one Craig-Bampton body, read from the body's ``flexible:`` section.

Shapes: ``frame`` — tubes between named points meshed as one solid (``config/frame.py``);
``tube`` — a straight circular tube whose axis starts at the first of two named points of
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
from .frame import FrameMember, default_interface_radii, mass_properties, read_default_section, read_members, read_section

SHAPES = ("tube", "frame")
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
    damping_ratio: float = 0.0   # structural (modal) damping ratio of each elastic mode
    # shape "frame" (config/frame.py): members and interfaces in the local FE frame, node-set radii,
    # and the solid's (mass kg, drawing-pose centre of mass (x, y) m, inertia about it kg m^2)
    members: tuple[FrameMember, ...] = ()
    frame_interfaces: tuple[tuple[float, float, float], ...] = ()
    interface_radii: tuple[float, ...] = ()
    solid_properties: tuple[float, tuple[float, float], float] | None = None

    @property
    def interface_points(self) -> tuple[tuple[float, float, float], ...]:
        """Interface points in the local FE frame (m)."""
        if self.shape == "frame":
            return self.frame_interfaces
        return tuple((float(s), 0.0, 0.0) for s in self.interface_positions)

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
        if self.solid_properties is not None:
            return self.solid_properties[0]
        return self.material.density * self.area * self.length

    @property
    def centre_of_mass(self) -> tuple[float, float]:
        if self.solid_properties is not None:
            return self.solid_properties[1]
        s, d = np.array(self.start), np.array(self.direction)
        c = s + 0.5 * self.length * d
        return float(c[0]), float(c[1])

    @property
    def inertia(self) -> float:
        """About the centre of mass, normal to the drawing plane (kg m^2): m (3 (Ro^2 + Ri^2) + L^2) / 12."""
        if self.solid_properties is not None:
            return self.solid_properties[2]
        return self.mass * (3.0 * (self.outer_radius ** 2 + self.inner_radius ** 2) + self.length ** 2) / 12.0

    def fe_inputs(self) -> dict:
        """Everything the reduced model depends on, in SI units (the cache key is made from it)."""
        if self.shape == "frame":
            return {"shape": self.shape, "members_m": [[list(m.start), list(m.end), m.outer_diameter, m.inner_diameter]
                                                       for m in self.members],
                    "member_points": [list(m.points) for m in self.members],
                    "youngs_modulus_Pa": self.material.youngs_modulus, "poissons_ratio": self.material.poissons_ratio,
                    "density_kg_m3": self.material.density, "mesh_size_m": self.mesh_size, "modes": self.modes,
                    "interface_points_m": [list(p) for p in self.frame_interfaces],
                    "interface_radii_m": list(self.interface_radii)}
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
    if shape == "frame":
        return _read_frame(f, points)
    start, direction, dist = _read_axis(f, points)
    length = f.quantity("length", "m", default=dist, positive=True)
    outer, inner = read_section(f, None)
    material = read_material(f.section("material"))
    mesh_size = f.quantity("mesh_size", "m", positive=True)
    if mesh_size == mesh_size and length == length and mesh_size > length:
        f.error("mesh_size", f"{mesh_size:g} m is longer than the body ({length:g} m)")
    modes = f.integer("modes", minimum=1)
    tol = f.quantity("tolerance", "m", default=DEFAULT_TOLERANCE, positive=True)
    names, along = _read_interfaces(f, points, start, direction, length, outer, tol)
    zeta = f.parameter("damping_ratio", "1", default=0.0, minimum=0.0, maximum=1.0)
    f.finish()
    return FlexibleBody(shape=shape, start=(float(start[0]), float(start[1])),
                        direction=(float(direction[0]), float(direction[1])), length=length,
                        outer_diameter=outer, inner_diameter=inner, material=material, mesh_size=mesh_size,
                        modes=modes, interfaces=tuple(names), interface_positions=tuple(along),
                        interface_tolerance=tol, damping_ratio=zeta)


def _chord_axis(f: Reader, points: dict[str, tuple[float, float]]) -> tuple[np.ndarray, np.ndarray]:
    """Origin and unit direction of a frame's local frame: its chord, from the first interface's
    point towards the last one's, which the floating frame follows (reduced_body.frame_columns:
    a frame clamped to one interface lets a body pinned there lose its length under tension);
    the first member's axis when the interfaces give no chord (their problems are reported later)."""
    raw = f.data.get("interfaces")
    try:
        a, b = (np.array(points[raw[i]], float) for i in (0, -1))
        if np.linalg.norm(b - a) > 0:
            return a, (b - a) / np.linalg.norm(b - a)
    except (TypeError, KeyError, IndexError, ValueError):
        pass
    return _first_member_axis(f, points)


def _first_member_axis(f: Reader, points: dict[str, tuple[float, float]]) -> tuple[np.ndarray, np.ndarray]:
    """Origin and unit direction of the local frame: the first member's first point and direction
    (identity when the first member is unusable: its problems are reported by ``read_members``)."""
    raw = f.data.get("members")
    try:
        a, b = (np.array(points[p], float) for p in raw[0]["points"])
        if np.linalg.norm(b - a) > 0:
            return a, (b - a) / np.linalg.norm(b - a)
    except (TypeError, KeyError, IndexError, ValueError):
        pass
    return np.zeros(2), np.array([1.0, 0.0])


def _frame_interfaces(f: Reader, points: dict[str, tuple[float, float]], members: list[FrameMember],
                      start: np.ndarray, rot: np.ndarray, tol: float, radius: float) -> tuple[list, list, list]:
    """Interface names, local points and node-set radii; each point on the frame (within ``tol`` of a
    member's axis), and the node sets of two interfaces must not overlap."""
    raw = f.data.get("interfaces") if f.has("interfaces") else None
    if not (isinstance(raw, list) and raw and all(isinstance(p, str) for p in raw)):
        f.error("interfaces", "expected a non-empty list of point names (where the body's joints attach)")
        return [], [], []
    if len(set(raw)) != len(raw):
        f.error("interfaces", f"interface points must be distinct, got {raw}")
    names, local = [], []
    for i, p in enumerate(raw):
        if p not in points:
            f.error(f"interfaces[{i}]", f"point '{p}' is not defined under 'points'")
            continue
        q = np.r_[rot @ (np.array(points[p], float) - start), 0.0]
        off = min((m.distance(q) for m in members), default=float("inf"))
        if members and off > tol:
            f.error(f"interfaces[{i}]", f"point '{p}' is {off * 1e3:.1f} mm off the frame (from its nearest "
                                        f"member's axis; tolerance {tol * 1e3:g} mm)")
            continue
        names.append(p)
        local.append(q)
    radii = [radius] * len(local) if radius == radius else default_interface_radii(members, local)
    for i in range(len(local)):
        for j in range(i + 1, len(local)):
            gap = float(np.linalg.norm(local[i] - local[j]))
            if gap < radii[i] + radii[j]:
                f.error("interfaces", f"points '{names[i]}' and '{names[j]}' are {gap * 1e3:.0f} mm apart: their "
                                      f"node sets ({radii[i] * 1e3:.0f} and {radii[j] * 1e3:.0f} mm radius) overlap")
    return names, local, radii


def _read_frame(f: Reader, points: dict[str, tuple[float, float]]) -> FlexibleBody:
    """``shape: frame`` (config/frame.py)."""
    before = len(f.problems)
    start, direction = _chord_axis(f, points)
    angle = float(np.arctan2(direction[1], direction[0]))
    rot = np.array([[np.cos(angle), np.sin(angle)], [-np.sin(angle), np.cos(angle)]])   # drawing -> local
    default = read_default_section(f)
    members = read_members(f, points, start, rot, default)
    material = read_material(f.section("material"))
    mesh_size = f.quantity("mesh_size", "m", positive=True)
    total = sum(m.length for m in members) if members else float("nan")
    if mesh_size == mesh_size and total == total and mesh_size > total:
        f.error("mesh_size", f"{mesh_size:g} m is longer than the frame's members ({total:g} m)")
    modes = f.integer("modes", minimum=1)
    tol = f.quantity("tolerance", "m", default=DEFAULT_TOLERANCE, positive=True)
    radius = f.quantity("interface_radius", "m", default=float("nan"), positive=True)
    names, local, radii = _frame_interfaces(f, points, members, start, rot, tol, radius)
    zeta = f.parameter("damping_ratio", "1", default=0.0, minimum=0.0, maximum=1.0)
    f.finish()
    props = None
    if len(f.problems) == before and members:
        mass, c_local, izz = mass_properties(tuple(members), material.density)
        c = start + rot.T @ c_local[:2]
        props = (mass, (float(c[0]), float(c[1])), izz)
    widest = max(members, key=lambda m: m.outer_diameter) if members else None
    return FlexibleBody(shape="frame", start=(float(start[0]), float(start[1])),
                        direction=(float(direction[0]), float(direction[1])), length=total,
                        outer_diameter=widest.outer_diameter if widest else float("nan"),
                        inner_diameter=widest.inner_diameter if widest else float("nan"), material=material,
                        mesh_size=mesh_size, modes=modes, interfaces=tuple(names),
                        interface_positions=tuple(float(q[0]) for q in local), interface_tolerance=tol,
                        damping_ratio=zeta,
                        members=tuple(members), frame_interfaces=tuple(tuple(map(float, q)) for q in local),
                        interface_radii=tuple(radii), solid_properties=props)
