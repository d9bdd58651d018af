"""The tensioned-beam wire model for dynamics: each wire linearised about its static state as a
tensioned Euler-Bernoulli beam, one ObjectGenericODE2 per wire with constant sparse M, D, K.
A planar wire bends vertically; a 3D wire (``cable3d.SPATIAL``) vertically and laterally, the same
beam in both planes (``transverse_fields``: the element says which fields it has). The whole line
(droppers, supports, registration arms) linearised on these wires is ``linear_line``.

    M q'' + D q' + f_int(q_s) + K (q - q_s) = f_ext(q, q', t)

This is the wire model of the EN 50318 reference model and of most codes in the benchmark; the
static state itself (form-finding, pre-sag, dropper lengths, tensions) still comes from the
non-linear ANCF cables, and droppers (slack), supports and the contact stay non-linear. The
ANCF cables' internal force at q_s is kept, so the start state is an exact equilibrium. A wire's
uplift is ~0.1 m on 10-30 kN: rotations below 1e-2 rad, where the linearisation error is second
order; tests and docs/performance.md measure it against the ANCF wires.

Why it is faster: the residual is two sparse products instead of ~2 500 cable elements, and
gravity and lumped masses go into the one object instead of ~10^4 coordinate loads.
"""
from __future__ import annotations

from dataclasses import dataclass

import exudyn as exu
import exudyn.itemInterface as eii
import numpy as np
from scipy import sparse

from .cable2d import PLANAR, PlanarCable, hermite

_CHUNK = 64  # elements per system that evaluates the ANCF internal force at the static state


@dataclass
class WireTangent:
    """One wire's linear model about the state ``q_static`` (node coordinates, ``cable.per_node``
    per node)."""

    mass: sparse.csr_matrix
    damping: sparse.csr_matrix
    stiffness: sparse.csr_matrix
    internal_force: np.ndarray     # N, f_int(q_s) on every node coordinate
    q_static: np.ndarray

    @property
    def force_vector(self) -> np.ndarray:
        """GenericODE2's constant force f: M q'' + D q' + K q = f + loads."""
        return self.stiffness @ self.q_static - self.internal_force


_GAUSS_X, _GAUSS_W = np.polynomial.legendre.leggauss(4)
_GAUSS_X, _GAUSS_W = 0.5 * (_GAUSS_X + 1.0), 0.5 * _GAUSS_W   # on [0, 1]


def _hermite_tables(length: np.ndarray):
    """The cable's shape functions (y0, y0', y1, y1') and their first and second xi-derivatives at
    the Gauss points: arrays (element, gauss point, 4)."""
    return tuple(np.stack(np.broadcast_arrays(*f), axis=-1)
                 for f in hermite(_GAUSS_X[None, :], np.asarray(length, dtype=float)[:, None]))


def _integrate(a: np.ndarray, b: np.ndarray) -> np.ndarray:
    """Per element: sum over Gauss points of w a b^T, shape (element, 4, 4)."""
    return np.einsum("g,egi,egj->eij", _GAUSS_W, a, b)


def element_properties(mbs: exu.MainSystem, elements: list[int]) -> dict[str, np.ndarray]:
    """Length (chord), mass per length, EI, EA and bending damping of cable elements, as arrays."""
    p = [mbs.GetObject(e) for e in elements]
    return {k: np.array([x[k] for x in p], dtype=float)
            for k in ("length", "massPerLength", "bendingStiffness", "axialStiffness", "bendingDamping")}


def axial_forces(mbs: exu.MainSystem, elements: list[int], lengths: np.ndarray) -> np.ndarray:
    """Axial force (N) at the middle of each cable element in ``mbs``'s current state."""
    return np.array([float(mbs.GetObjectOutputBody(e, exu.OutputVariableType.ForceLocal, localPosition=[0.5 * ln, 0, 0]))
                     for e, ln in zip(elements, lengths)])


def tensioned_beam_elements(xy: np.ndarray, props: dict[str, np.ndarray], axial: np.ndarray):
    """(k_e, m_e, d_e) of a wire's tensioned-beam elements from its node positions ``xy`` (m, node x
    2 or 3: along the track first, then the transverse directions) in the static state, the cable
    properties and the static axial force of each element. Every transverse field (height, and the
    lateral position of a 3D wire) is a beam under the same tension, so one set serves them all."""
    dx = np.diff(xy[:, 0])                                # horizontal extent of each element
    across = np.diff(xy[:, 1])
    for column in range(2, xy.shape[1]):                  # hypot(dy, 0) == |dy|: planar bitwise
        across = np.hypot(across, np.diff(xy[:, column]))
    H = axial * dx / np.hypot(dx, across)                 # along-track component of each element's tension
    return beam_element_matrices(dx, props["length"], H, props["massPerLength"], props["bendingStiffness"],
                                 props["bendingDamping"])


def beam_element_matrices(dx: np.ndarray, L: np.ndarray, H: np.ndarray, rho_a: np.ndarray, EI: np.ndarray,
                          c_b: np.ndarray) -> tuple[np.ndarray, np.ndarray, np.ndarray]:
    """Stiffness, mass and damping (element, 4, 4) of tensioned Euler-Bernoulli beam elements on the
    cable's (y0, y0', y1, y1'): H int w_x^2 dx + EI int w_xx^2 dx, rho A int w^2 ds, c_b int w_xx^2 dx;
    dx: horizontal extent, L: chord (the shape functions' length), H: horizontal tension."""
    sh, ds, dds = _hermite_tables(L)
    bend = _integrate(dds, dds) / dx[:, None, None] ** 3
    k_e = H[:, None, None] / dx[:, None, None] * _integrate(ds, ds) + EI[:, None, None] * bend
    m_e = (rho_a * L)[:, None, None] * _integrate(sh, sh)
    return k_e, m_e, c_b[:, None, None] * bend


def static_internal_force(mbs: exu.MainSystem, nodes: list[int], elements: list[int], q: np.ndarray,
                           lengths: np.ndarray, cable: PlanarCable) -> tuple[np.ndarray, np.ndarray]:
    """(f_int at ``q`` on every node coordinate N, axial force of every element N) of the ANCF wire,
    evaluated piece by piece in small private systems (one big one would need the whole line)."""
    n, per = len(nodes), cable.per_node
    f = np.zeros(per * n)
    axial = np.zeros(n - 1)
    for a in range(0, n - 1, _CHUNK):
        b = min(a + _CHUNK, n - 1)  # elements a .. b-1 on nodes a .. b
        SC = exu.SystemContainer()
        piece = SC.AddSystem()
        local = [cable.add_reference_node(piece, mbs.GetNodeParameter(nodes[i], 'referenceCoordinates'),
                                          q[per * i:per * i + per]) for i in range(a, b + 1)]
        objs = []
        for i in range(a, b):
            p = mbs.GetObject(elements[i])
            objs.append(cable.add_element(piece, [local[i - a], local[i - a + 1]], p['length'],
                                          cable.element_properties(p)))
        piece.Assemble()
        s = exu.MainSolverStatic()
        quiet = exu.SimulationSettings()
        quiet.staticSolver.verboseMode = 0  # else a banner per piece
        s.InitializeSolver(piece, quiet)
        s.ComputeODE2RHS(piece)
        f[per * a:per * (b + 1)] -= np.array(s.GetSystemResidual())  # RHS = -f_int without loads
        axial[a:b] = axial_forces(piece, objs, lengths[a:b])
    return f, axial


def transverse_fields(cable: PlanarCable) -> tuple[tuple[int, int], ...]:
    """The fields of a cable node that bend as a tensioned beam: the vertical one (value, slope),
    and the lateral one where the element has it (the 3D cable)."""
    lateral = getattr(cable, "lateral", None)
    return (cable.vertical,) if lateral is None else (cable.vertical, lateral)


def wire_tangent(mbs: exu.MainSystem, nodes: list[int], elements: list[int], q: np.ndarray,
                 cable: PlanarCable = PLANAR) -> WireTangent:
    """The wire's transverse dynamics as a tensioned Euler-Bernoulli beam about the static state
    ``q`` (node coordinates of ``mbs``'s ANCF wire, ``cable.per_node`` per node, in node order).

    Each transverse field (``transverse_fields``: the height, and the lateral position of a 3D
    wire) gets stiffness H int w_x^2 dx + EI int w_xx^2 dx with H the along-track component of each
    element's static axial force, consistent mass rho A int w^2 ds, bending damping; the fields are
    uncoupled (their coupling through the wire's stretch is second order in the slopes). The
    along-track coordinates (x, x') are held at their static values by stiff ground springs: a
    balance-weighted wire keeps its tension, and its horizontal motion does not enter the
    transverse dynamics to first order. The static internal force of the ANCF elements at ``q`` is
    kept, so the start state is an exact equilibrium of the linear model too.
    """
    n, per = len(nodes), cable.per_node
    size = per * n
    props = element_properties(mbs, elements)
    f, axial = static_internal_force(mbs, nodes, elements, q, props["length"], cable)
    position = list(cable.positions)
    xy = (np.array([mbs.GetNodeParameter(m, 'referenceCoordinates') for m in nodes])[:, position]
          + q.reshape(n, per)[:, position])
    k_e, m_e, d_e = tensioned_beam_elements(xy, props, axial)
    L, rho_a = props["length"], props["massPerLength"]

    fields = transverse_fields(cable)
    dofs = [cable.element_dofs(n, field) for field in fields]  # (w0, w0', w1, w1') of each field
    rows = np.concatenate([np.repeat(d, 4, axis=1).ravel() for d in dofs])
    cols = np.concatenate([np.tile(d, (1, 4)).ravel() for d in dofs])

    def assemble(blocks: np.ndarray, diagonal: np.ndarray) -> sparse.csr_matrix:
        xs = np.flatnonzero(diagonal)
        m = sparse.csr_matrix((np.concatenate([blocks.ravel()] * len(fields) + [diagonal[xs]]),
                               (np.concatenate([rows, xs]), np.concatenate([cols, xs]))), shape=(size, size))
        m.sum_duplicates()
        return m

    # along-track coordinates (x, x'): lumped mass and a ground spring of the element's axial stiffness
    ea_l = props["axialStiffness"] / L
    hold_k, hold_m = np.zeros(size), np.zeros(size)
    for c in cable.along:
        hold_k[c::per][:-1] += 0.5 * ea_l
        hold_k[c::per][1:] += 0.5 * ea_l
        hold_m[c::per][:-1] += 0.25 * rho_a * L
        hold_m[c::per][1:] += 0.25 * rho_a * L
    return WireTangent(assemble(m_e, hold_m), assemble(d_e, np.zeros(size)), assemble(k_e, hold_k), f,
                       np.asarray(q, dtype=float))


def add_linear_wire(mbs: exu.MainSystem, nodes: list[int], tangent: WireTangent, loads: np.ndarray,
                    lumped_mass: np.ndarray) -> int:
    """One GenericODE2 over ``nodes`` carrying the wire's tangent, constant nodal ``loads`` (N, gravity)
    and a diagonal ``lumped_mass`` (kg per coordinate); returns its object index."""
    def container(m: sparse.csr_matrix) -> exu.MatrixContainer:
        c = exu.MatrixContainer()
        c.SetWithSparseMatrix(m.tocsr())
        return c

    n = tangent.mass.shape[0]
    empty = exu.MatrixContainer()
    empty.SetWithSparseMatrix(sparse.csr_matrix((n, n)))

    def no_extra_jacobian(mbs_, t, item, q, q_t, f_ode2, f_ode2_t):
        # K and D are added by Exudyn; without this function it differentiates the whole object
        # numerically, column by column (dense, ~10^4 residuals per Jacobian)
        return empty

    hidden = {'show': False, 'color': [-1.0] * 4, 'triangleMesh': [], 'showNodes': False,
              'graphicsDataUserFunction': 0}
    return mbs.AddObject(eii.ObjectGenericODE2(
        nodeNumbers=list(nodes), massMatrix=container(tangent.mass + sparse.diags(lumped_mass)),
        stiffnessMatrix=container(tangent.stiffness), dampingMatrix=container(tangent.damping), forceVector=[float(v) for v in tangent.force_vector + loads],
        jacobianUserFunction=no_extra_jacobian,
        visualization=hidden))
