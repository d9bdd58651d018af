"""The ``frame`` shape of a flexible body: straight circular tubes between named points of the
drawing pose, meshed as one solid (upper arm with its tie-rod eye, lower arm, bow).

```yaml
flexible:
  shape: frame
  outer_diameter: 90 mm        # defaults for the members (each member may override them)
  wall: 5 mm                   # or inner_diameter
  members:
    - {points: [K, H]}
    - {points: [K, C], outer_diameter: 60 mm, wall: 5 mm}
  material: {...}
  mesh_size: 20 mm
  modes: 8
  interfaces: [K, C, H]
  # interface_radius: 40 mm    # node sets: nodes within this distance of the point
```

Geometry (local FE frame: origin at the first interface's point, x towards the last interface's
point, the chord the floating frame follows, y in the drawing plane, z normal to it): the union of the members' outer cylinders and a
sphere of the largest outer radius at every point where two or more members meet, minus the union
of their inner cylinders and inner spheres (``netgen.occ``). The solid is hollow throughout and the
members join at the spheres. A member end that no other member shares is an open tube end.

Interface node sets (``reduced_body``): at an open tube end, its end face (as for a tube); elsewhere the outer-surface
nodes within ``interface_radius`` of the point (default 1.25 times the largest outer
radius of the members through the point). Mass, centre of mass and in-plane inertia are the
solid's (OCC's volume properties times the density), so the rigid twin and the FE model describe
the same body. The frame lies in the drawing plane: a lower or upper arm that is two parallel tubes
across the track is modelled as one tube in the plane (a planar-frame approximation).
"""
from __future__ import annotations

import hashlib
import json
from dataclasses import astuple, dataclass

import numpy as np

from ..cache import cache_folder
from .fields import Reader

INTERFACE_RADIUS_FACTOR = 1.25   # default node-set radius over the largest outer radius at the point


@dataclass(frozen=True)
class FrameMember:
    """One straight tube of a frame, in the body's local FE frame (m)."""

    points: tuple[str, str]
    start: tuple[float, float, float]
    end: tuple[float, float, float]
    outer_diameter: float
    inner_diameter: float

    @property
    def length(self) -> float:
        return float(np.linalg.norm(np.subtract(self.end, self.start)))

    @property
    def outer_radius(self) -> float:
        return 0.5 * self.outer_diameter

    @property
    def inner_radius(self) -> float:
        return 0.5 * self.inner_diameter

    def distance(self, p: np.ndarray) -> float:
        """Distance (m) of local point ``p`` from the member's axis segment."""
        a, b = np.asarray(self.start), np.asarray(self.end)
        d = (b - a) / self.length
        s = min(max(float((p - a) @ d), 0.0), self.length)
        return float(np.linalg.norm(p - a - s * d))


def joints_of(members: tuple[FrameMember, ...]) -> dict[str, list[int]]:
    """Point name -> indices of the members that end there."""
    out: dict[str, list[int]] = {}
    for i, m in enumerate(members):
        for p in m.points:
            out.setdefault(p, []).append(i)
    return out


def frame_solid(members: tuple[FrameMember, ...]):
    """The frame as one ``netgen.occ`` solid (outer union minus inner union), local coordinates."""
    from netgen.occ import Cylinder, Dir, Pnt, Sphere

    outer, inner = None, None
    point_at = {}
    for m in members:
        a, b = np.asarray(m.start), np.asarray(m.end)
        d = Dir(*((b - a) / m.length))
        o = Cylinder(Pnt(*a), d, r=m.outer_radius, h=m.length)
        i = Cylinder(Pnt(*a), d, r=m.inner_radius, h=m.length)
        outer, inner = (o, i) if outer is None else (outer + o, inner + i)
        point_at.update({m.points[0]: a, m.points[1]: b})
    for name, idx in joints_of(members).items():
        if len(idx) < 2:
            continue   # an open tube end
        c = Pnt(*point_at[name])
        outer = outer + Sphere(c, max(members[k].outer_radius for k in idx))
        inner = inner + Sphere(c, max(members[k].inner_radius for k in idx))
    return outer - inner


def _unit_properties(members: tuple[FrameMember, ...]) -> tuple[float, list[float], float]:
    """Volume (m^3), centre (m) and inertia normal to the plane per unit density of the frame's
    solid, kept in the cache folder by the members' geometry: OCC's boolean union takes ~0.5 s a
    frame, which every read of the model file (``pantocat check``) would pay again."""
    folder = cache_folder()
    try:   # the geometry kernel's version is part of the key (read without importing it)
        from importlib.metadata import version
        kernel = version("netgen-mesher")
    except Exception:   # noqa: BLE001 - any failure: no version, the key still holds the geometry
        kernel = ""
    key = hashlib.sha256(repr([kernel, *(astuple(m) for m in members)]).encode()).hexdigest()[:24]
    path = folder / "frame-solids-v1" / f"{key}.json" if folder else None
    try:
        volume, centre, izz = json.loads(path.read_text())
        return float(volume), [float(c) for c in centre], float(izz)
    except (OSError, ValueError, TypeError, AttributeError):
        pass
    solid = frame_solid(members)
    # OCC's inertia matrix is about the centre of mass, per unit density
    out = (float(solid.mass), [float(v) for v in solid.center], float(solid.inertia[2, 2]))
    if path is not None:
        try:
            path.parent.mkdir(parents=True, exist_ok=True)
            tmp = path.with_suffix(f".{key}.tmp")
            tmp.write_text(json.dumps(out))
            tmp.replace(path)
        except OSError:
            pass   # a cache only
    return out


def mass_properties(members: tuple[FrameMember, ...], density: float) -> tuple[float, np.ndarray, float]:
    """kg, local centre of mass (3,) m, inertia about the centre of mass normal to the plane (kg m^2)."""
    volume, centre, izz = _unit_properties(members)
    return density * volume, np.array(centre), density * izz


@dataclass(frozen=True)
class Section:
    """Frame-level default tube section (NaN: not given)."""

    outer: float = float("nan")
    wall: float = float("nan")
    inner: float = float("nan")


def _given(v: float) -> bool:
    return v == v


def read_section(f: Reader, default: Section | None) -> tuple[float, float]:
    """Outer and inner diameter (m) of a tube: ``outer_diameter`` and ``wall`` or ``inner_diameter``;
    keys left out come from ``default`` (a frame's defaults), with ``default=None`` they are required."""
    d = default or Section()
    outer = f.quantity("outer_diameter", "m", positive=True, **({"default": d.outer} if _given(d.outer) else {}))
    has_wall, has_inner = f.has("wall"), f.has("inner_diameter")
    if has_wall and has_inner or not (has_wall or has_inner or _given(d.wall) or _given(d.inner)):
        f.error("wall", "give the tube's 'wall' thickness or its 'inner_diameter' (one of the two)")
        return outer, float("nan")
    use_wall = has_wall or (not has_inner and _given(d.wall))
    if use_wall:
        wall = f.quantity("wall", "m", positive=True) if has_wall else d.wall
        if wall > 0 and outer == outer and wall >= 0.5 * outer:
            f.error("wall", f"{wall * 1e3:g} mm is not less than the outer radius {0.5e3 * outer:g} mm: "
                            "a tube needs a hole (a solid rod is not a tube shape yet)")
            return outer, float("nan")
        return outer, outer - 2.0 * wall
    inner = f.quantity("inner_diameter", "m", positive=True) if has_inner else d.inner
    if inner > 0 and outer == outer and inner >= outer:
        f.error("inner_diameter", f"{inner * 1e3:g} mm must be less than the outer diameter {outer * 1e3:g} mm")
        return outer, float("nan")
    return outer, inner


def read_default_section(f: Reader) -> Section:
    """The frame-level ``outer_diameter`` / ``wall`` / ``inner_diameter`` (all optional)."""
    nan = float("nan")
    sec = Section(f.quantity("outer_diameter", "m", default=nan, positive=True),
                  f.quantity("wall", "m", default=nan, positive=True),
                  f.quantity("inner_diameter", "m", default=nan, positive=True))
    if _given(sec.wall) and _given(sec.inner):
        f.error("wall", "give the members' 'wall' thickness or their 'inner_diameter' (one of the two)")
    return sec


def read_members(f: Reader, points: dict[str, tuple[float, float]], start: np.ndarray,
                 rot: np.ndarray, default: Section) -> list[FrameMember]:
    """The ``members`` list; ``start``/``rot``: drawing pose -> local frame (local = rot (p - start))."""
    out = []
    for m in f.sections("members"):
        raw = m.data.get("points") if m.has("points") else None
        outer, inner = read_section(m, default)
        m.finish()
        if not (isinstance(raw, list) and len(raw) == 2 and all(isinstance(p, str) for p in raw)):
            m.error("points", "expected two point names [from, to]")
            continue
        missing = [i for i, p in enumerate(raw) if p not in points]
        for i in missing:
            m.error(f"points[{i}]", f"point '{raw[i]}' is not defined under 'points'")
        if missing:
            continue
        a, b = (np.r_[rot @ (np.array(points[p], float) - start), 0.0] for p in raw)
        if np.linalg.norm(b - a) == 0.0:
            m.error("points", f"points '{raw[0]}' and '{raw[1]}' coincide: a member of zero length")
            continue
        out.append(FrameMember((raw[0], raw[1]), tuple(map(float, a)), tuple(map(float, b)), outer, inner))
    return out


def default_interface_radii(members: list[FrameMember], local: list[np.ndarray]) -> list[float]:
    """Default node-set radius of each interface: 1.25 x the largest outer radius of the members
    passing within their outer radius of the point."""
    out = []
    for p in local:
        near = [m.outer_radius for m in members if m.distance(p) <= m.outer_radius]
        out.append(INTERFACE_RADIUS_FACTOR * max(near) if near else float("nan"))
    return out
