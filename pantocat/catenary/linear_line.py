"""The whole line linearised about its static state, on the wires' transverse coordinates: the
model a solver of the linear catenary steps, planar or 3D (the cable element says which fields a
node has: the height, and the lateral position of a 3D wire, ``linearised.transverse_fields``).

    M q'' + D q' + K q = f + f_slack(q, q') + f_external

q: displacements from the reference configuration of the kept node coordinates (``LinearLine.kept``:
per node each transverse field's value and slope, y, y' planar, y, y', z, z' in 3D), wire after
wire. What it holds:

- wires: tensioned beams in every transverse field (``linearised.tensioned_beam_elements``: the
  static along-track tension, consistent mass, bending damping), gravity, the lumped masses
  (clamps, half droppers, steady arms) on every kept position coordinate. The along-track
  coordinates are dropped, i.e. held at their static values, as the planar model does.
- droppers: a spring of the dropper's stiffness along its static direction in the cross-section
  (y, z) plane, which couples height and lateral position where the dropper is inclined, and the
  pendulum stiffness F_s / l across it (F_s its static force, l its length). The dropper's tilt
  along the track (mm over a metre) is ignored, as in the planar model. They are taut in K and D;
  ``LineDroppers.stretch`` is the u whose force k u a solver takes back out where u <= 0 (slack):
  at q_s F_s / k for a taut dropper, the geometric slack for one slack at rest.
- supports and lateral holds: every coordinate spring to ground the builder made (steady arms and
  messenger supports vertically with their preloads; in 3D the registration arms' and messenger
  clamps' lateral springs), read back from the built system with the coordinate it acts on.

f is assembled from the physics (gravity, preloads, the ANCF wires' internal force at q_s, the
droppers' static forces), f = K q_s + F(q_s) with F the sum of those forces, so ``static_residual``
K q_s - f = -F(q_s) is what the ANCF static state leaves unbalanced on these coordinates: ~0 when
every force is accounted for with its sign and direction (tests/catenary/test_linear_line.py).
"""
from __future__ import annotations

from dataclasses import dataclass

import numpy as np
from scipy import sparse

from .builder import nodal_extras
from .cable2d import PlanarCable, hermite
from .geometry import LineGeometry
from .handles import WireHandles
from .linearised import (axial_forces, element_properties, static_internal_force, tensioned_beam_elements,
                         transverse_fields)
from .statics import StaticSolution


@dataclass
class LineDroppers:
    """Tension-only droppers of a :class:`LinearLine`, messenger end ``top``, contact-wire end
    ``bottom``: u = sum over fields of direction (q[top] - q[bottom]) - u0 is the stretch; the taut
    force k u + c u' pulls the ends together along ``direction`` (K and D hold it taut)."""

    top: np.ndarray           # (dropper, field): coordinate of each field's value at the messenger clamp
    bottom: np.ndarray        # (dropper, field): the same at the contact-wire clamp
    direction: np.ndarray     # (dropper, field): unit vector from the CW clamp to the MW clamp, static
    stiffness: np.ndarray     # N/m
    damping: np.ndarray       # N s/m
    u0: np.ndarray            # m: the model's stretch at q_s is static_force / stiffness (taut)
    static_force: np.ndarray  # N, in the cross-section plane
    length: np.ndarray        # m, static length in the cross-section plane

    def stretch(self, q: np.ndarray) -> np.ndarray:
        """u (m) of every dropper at the coordinates ``q``."""
        return self.stretch_rate(q) - self.u0

    def stretch_rate(self, v: np.ndarray) -> np.ndarray:
        """u' (m/s) of every dropper at the velocities ``v`` (its damping force is c u')."""
        return np.sum(self.direction * (v[self.top] - v[self.bottom]), axis=1)


@dataclass
class LinearLine:
    """The linear line (module docstring). Holds no Exudyn object: it pickles into a cache."""

    cable: PlanarCable
    kept: tuple[int, ...]          # node coordinates kept of every node, in their order
    contact_wire: WireHandles
    messenger_wire: WireHandles | None
    geometry: LineGeometry
    offset: dict[str, int]         # wire name -> its first coordinate
    mass: sparse.csr_matrix
    damping: sparse.csr_matrix
    stiffness: sparse.csr_matrix
    force: np.ndarray              # N, the constant f
    q_static: np.ndarray           # m, displacements from the reference at the static state
    reference: np.ndarray          # m, reference coordinates
    droppers: LineDroppers | None

    @property
    def size(self) -> int:
        return len(self.force)

    @property
    def fields(self) -> tuple[tuple[int, int], ...]:
        return transverse_fields(self.cable)

    def dofs(self, wire: str, nodes: int | np.ndarray, coordinate: int) -> np.ndarray:
        """Coordinates of node coordinate ``coordinate`` (e.g. ``cable.Y``) at these node indices."""
        return self.offset[wire] + len(self.kept) * np.asarray(nodes) + self.kept.index(coordinate)

    def element_dofs(self, wire: str, element: int, field: tuple[int, int]) -> np.ndarray:
        """(w0, w0', w1, w1') of ``field`` on element ``element`` of a wire."""
        value, slope = self.kept.index(field[0]), self.kept.index(field[1])
        base = self.offset[wire] + len(self.kept) * element
        return base + np.array([value, slope, len(self.kept) + value, len(self.kept) + slope])

    def interpolation(self, x: float, field: tuple[int, int],
                      wire: str = "contact_wire") -> tuple[np.ndarray, np.ndarray]:
        """(coordinates, Hermite shape functions) of ``field`` at track position x: the field's
        value there is shape @ (reference + q)[coordinates]; a point force F on it adds F shape."""
        i, xi, length = getattr(self, wire).segment_at(x)
        return self.element_dofs(wire, i, field), np.array(hermite(xi, length)[0])

    def point_force(self, x: float, force: tuple[float, ...], wire: str = "contact_wire") -> np.ndarray:
        """Generalised force (N) of a point force at x, one component per field (vertical first)."""
        out = np.zeros(self.size)
        for field, f in zip(self.fields, force):
            dofs, shape = self.interpolation(x, field, wire)
            out[dofs] += f * shape
        return out

    def static_residual(self) -> np.ndarray:
        """K q_s - f (N): the static state's unbalance in the linear model (droppers taut)."""
        return self.stiffness @ self.q_static - self.force


class _Parts:
    """COO triplets of M, D, K and the static force F(q_s) as the line's pieces add them."""

    def __init__(self, size: int):
        self.size = size
        self.entries = {"M": [], "D": [], "K": []}
        self.static_force = np.zeros(size)

    def add(self, which: str, rows, cols, values) -> None:
        self.entries[which].append((np.ravel(rows), np.ravel(cols), np.ravel(values)))

    def matrix(self, which: str) -> sparse.csr_matrix:
        r, c, v = (np.concatenate(a) for a in zip(*self.entries[which]))
        m = sparse.csr_matrix((v, (r, c)), shape=(self.size, self.size))
        m.sum_duplicates()
        return m


def _wire(parts: _Parts, static: StaticSolution, wire: WireHandles, offset: int, kept: tuple[int, ...],
          extras) -> tuple[np.ndarray, np.ndarray]:
    """A wire's tensioned beams, lumped masses, gravity and internal force; returns its (q_s, reference)."""
    cable, mbs, n, P = wire.cable, static.mbs, len(wire.nodes), len(kept)
    state = static.node_state()
    r0 = np.array([mbs.GetNodeParameter(nd, 'referenceCoordinates') for nd in wire.nodes])
    q = np.array([state[nd] for nd in wire.nodes])
    props = element_properties(mbs, wire.elements)
    positions = list(cable.positions)
    k_e, m_e, d_e = tensioned_beam_elements(r0[:, positions] + q[:, positions], props,
                                            axial_forces(mbs, wire.elements, props["length"]))
    for field in transverse_fields(cable):
        local = np.array([kept.index(field[0]), kept.index(field[1])])
        dofs = offset + P * np.arange(n - 1)[:, None] + np.concatenate([local, P + local])[None, :]
        rows, cols = np.repeat(dofs, 4, axis=1), np.tile(dofs, (1, 4))
        for which, blocks in (("K", k_e), ("M", m_e), ("D", d_e)):
            parts.add(which, rows, cols, blocks)
    mine = offset + np.arange(P * n)
    lumped = np.where(np.isin(kept, cable.positions), 1.0, 0.0)
    parts.add("M", mine, mine, np.repeat(extras.mass, P) * np.tile(lumped, n))
    f_int, _ = static_internal_force(mbs, wire.nodes, wire.elements, q.ravel(), props["length"], cable)
    columns = np.add.outer(cable.per_node * np.arange(n), np.array(kept)).ravel()  # kept, in the wire's vector
    parts.static_force[mine] += extras.force[columns] - f_int[columns]
    return q[:, list(kept)].ravel(), r0[:, list(kept)].ravel()


def _ground_springs(parts: _Parts, static: StaticSolution, where: dict[int, tuple[str, int]], line_dofs) -> None:
    """Every coordinate spring to ground the builder made (supports, lateral holds) and its preload."""
    mbs, h = static.mbs, static.handles
    q = np.asarray(mbs.systemData.GetODE2Coordinates())
    holds = [(s.spring, s.preload_load) for s in (*h.steady_arms, *h.messenger_supports)]
    holds += [(s.spring, None) for s in (*getattr(h, "registration_arms", ()), *getattr(h, "messenger_holds", ()))]
    for spring, load in holds:
        p = mbs.GetObject(spring)
        marker = mbs.GetMarker(p["markerNumbers"][1])
        node, coordinate = int(marker["nodeNumber"]), int(marker["coordinate"])
        wire, index = where[node]
        dof = line_dofs(wire, index, coordinate)
        parts.add("K", dof, dof, p["stiffness"])
        parts.add("D", dof, dof, p["damping"])
        f = -p["stiffness"] * (q[mbs.GetNodeODE2Index(node) + coordinate] - p["offset"])
        parts.static_force[dof] += f + (0.0 if load is None else mbs.GetLoad(load)["load"])


def _pair(parts: _Parts, which: str, top: np.ndarray, bottom: np.ndarray, blocks: np.ndarray) -> None:
    """Add sum over droppers of (e_top - e_bottom) B (e_top - e_bottom)^T, B (dropper, field, field)."""
    for a, sa in ((top, 1.0), (bottom, -1.0)):
        for b, sb in ((top, 1.0), (bottom, -1.0)):
            parts.add(which, np.repeat(a[:, :, None], a.shape[1], axis=2), np.repeat(b[:, None, :], b.shape[1], axis=1),
                      sa * sb * blocks)


def _position(static: StaticSolution, state: dict, node: int, at: list[int]) -> np.ndarray:
    """Static position (m) of a wire node: its ``at`` coordinates, reference plus displacement."""
    return np.asarray(static.mbs.GetNodeParameter(node, 'referenceCoordinates'))[at] + state[node][at]


def _droppers(parts: _Parts, static: StaticSolution, line: LinearLine,
              where: dict[int, tuple[str, int]]) -> LineDroppers | None:
    """Taut droppers along their static direction in the cross-section plane, with the pendulum
    stiffness across it; their static forces into F(q_s)."""
    h, mbs = static.handles, static.mbs
    if not h.droppers:
        return None
    values = [field[0] for field in line.fields]            # y (and z) of a node
    top = np.array([[line.dofs(*where[int(d.mw_node)], c) for c in values] for d in h.droppers])
    bottom = np.array([[line.dofs(*where[int(d.cw_node)], c) for c in values] for d in h.droppers])
    position = line.reference + line.q_static
    d = position[top] - position[bottom]
    length = np.linalg.norm(d, axis=1)
    n = d / length[:, None]
    state, at = static.node_state(), list(line.cable.positions)
    full = np.array([np.linalg.norm(_position(static, state, x.mw_node, at) - _position(static, state, x.cw_node, at))
                     for x in h.droppers])  # along-track tilt included
    # the ANCF dropper force's cross-section part (its along-track tilt left out, as in the planar model)
    force = static.dropper_forces() * length / full
    k = np.array([mbs.GetObject(x.connector)["stiffness"] for x in h.droppers], dtype=float)
    c = np.array([mbs.GetObject(x.connector)["damping"] for x in h.droppers], dtype=float)
    nn = n[:, :, None] * n[:, None, :]
    across = np.eye(n.shape[1])[None] - nn
    _pair(parts, "K", top, bottom, k[:, None, None] * nn + (force / length)[:, None, None] * across)
    _pair(parts, "D", top, bottom, c[:, None, None] * nn)
    np.add.at(parts.static_force, top, -force[:, None] * n)      # the tension pulls the clamps together
    np.add.at(parts.static_force, bottom, force[:, None] * n)
    # the stretch at q_s: a taut dropper's F / k, so that its force in the model k u falls to zero
    # where the step takes it out (at the geometric free length a slack dropper would keep pulling
    # with k times the along-track tilt's share of its length, 0.3 N on the EN line); a dropper slack
    # at rest (too long, catenary/defects.py) its geometric slack along the cross-section, so it
    # stays slack until that is taken up; a broken one (k = 0) has none to take out
    free = np.array([mbs.GetObject(x.connector)["referenceLength"] for x in h.droppers], dtype=float)
    stretch = np.where(force > 0.0, np.divide(force, k, out=np.zeros_like(force), where=k > 0),
                       np.minimum(full - free, 0.0) * length / full)
    stretch[k <= 0] = 0.0
    u0 = np.sum(n * (line.q_static[top] - line.q_static[bottom]), axis=1) - stretch
    return LineDroppers(top, bottom, n, k, c, u0, force, length)


def linear_line(static: StaticSolution) -> LinearLine:
    """The line of ``static`` (planar or 3D ANCF statics) linearised about its static state: wires,
    droppers, supports and lateral holds on the wires' transverse coordinates (module docstring).
    The droppers' slack, the contact and the pantographs are the solver's."""
    h = static.handles
    cable = h.contact_wire.cable
    kept = tuple(c for field in transverse_fields(cable) for c in field)
    wires = [w for w in (h.contact_wire, h.messenger_wire) if w is not None]
    offset, n = {}, 0
    for w in wires:
        offset[w.name], n = n, n + len(kept) * len(w.nodes)
    parts = _Parts(n)
    extras = dict(zip(("contact_wire", "messenger_wire"),
                      nodal_extras(static.model, static.geometry, static.form, h.contact_wire, h.messenger_wire)))
    q_s, reference = zip(*[_wire(parts, static, w, offset[w.name], kept, extras[w.name]) for w in wires])
    line = LinearLine(cable, kept, h.contact_wire, h.messenger_wire, static.geometry, offset, None, None, None,
                      None, np.concatenate(q_s), np.concatenate(reference), None)
    where = {int(node): (w.name, i) for w in wires for i, node in enumerate(w.nodes)}
    _ground_springs(parts, static, where, line.dofs)
    line.droppers = _droppers(parts, static, line, where)
    line.mass, line.damping, line.stiffness = (parts.matrix(x) for x in ("M", "D", "K"))
    line.force = line.stiffness @ line.q_static + parts.static_force
    return line


__all__ = ["LineDroppers", "LinearLine", "linear_line"]
