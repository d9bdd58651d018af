"""Reduced finite-element model of one flexible body: NGSolve/Netgen mesh, Exudyn's FEMinterface,
Hurty-Craig-Bampton reduction with rigid (RBE2) interfaces. No FE assembly is written here.

Pipeline (``build_reduced``): ``netgen.occ`` tube = outer cylinder minus inner cylinder, axis along
local x from 0 to L; ``GenerateMesh(maxh=mesh_size)``; second-order tetrahedra through
``FEMinterface.ImportMeshFromNGsolve(..., meshOrder=2)`` (mass and stiffness matrices from NGSolve);
one node set per interface (the end face, by ``GetNodesInPlane``, at an end; a ring of outer-surface
nodes one outer radius wide elsewhere); ``ComputeHurtyCraigBamptonModes(RBE2)`` with the first
interface's rigid-body modes kept (``excludeRigidBodyMotion=False``).

The reduced basis Psi (3 n_nodes x (6 n_interfaces + modes)) is ordered: 6 columns per interface
(translation x, y, z, rotation about x, y, z of its RBE2 reference point, the mean of its nodes),
then the fixed-interface eigenmodes. Reduced K_r = Psi^T K Psi and M_r = Psi^T M Psi. With
interface i held, its six columns are dropped: all held gives the fixed-interface modes, none held
the free-free modes (six rigid-body modes near 0 Hz first). The basis for Exudyn's floating-frame
body (``ObjectFFRFreducedOrder``) is Psi without the six columns that fix its frame
(:func:`frame_columns`): with two or more interfaces the *chord frame* (the first interface's
translations and its twist about the axis, the last interface's two translations across the axis:
the frame's x axis runs through both interface points), with one interface that interface's six
columns (what ``excludeRigidBodyMotion=True`` gives). The mass integrals that body needs
(``mPsiTildePsi``, ...) are computed at build time by Exudyn's ``ObjectFFRFreducedOrderInterface``
from the full mass matrix and kept in :attr:`ReducedModel.ffrf` (the full matrices are not stored).

Why the chord frame: the modes are linear in the floating frame, so a frame clamped to the first
interface of a body pinned there (the rods) may turn away from the chord, and the cantilever
deflection that brings the far end back onto the chord lengthens it by w^2 / 2L: a tension T then
lowers the stiffness of that motion from 3 EI / L^3 to 3 EI / L^3 - T / L, and above
T = 3 EI / L^2 (2.85 kN for the generic tie rod, which carries ~2.87 kN) the rod no longer holds
its length (tests/pantograph/test_flexible_rod_axial.py). In the chord frame the far end cannot
leave the frame's axis, a rotation of the rod is the frame's, and the bending modes are those
between the two interfaces.
"""
from __future__ import annotations

import time
from dataclasses import dataclass

import numpy as np
from scipy.linalg import eigh

from ..config.flexible import FlexibleBody
from ..config.frame import frame_solid, joints_of
from . import reduced_cache

RIGID = 6            # columns per interface in the basis
# what ObjectFFRFreducedOrder needs beyond the basis and the nodes (ObjectFFRFreducedOrderInterface names)
FFRF_ARRAYS = ("massMatrixReduced", "stiffnessMatrixReduced", "inertiaLocal", "Mtt", "chiU", "mPsiTildePsi",
               "mPsiTildePsiTilde", "mPhitTPsi", "mPhitTPsiTilde", "mXRefTildePsi", "mXRefTildePsiTilde", "trigList")
_ARRAYS = ("nodes", "basis", "stiffness", "mass", "held_eigenvalues", "interface_nodes", "interface_offsets",
           "counts", "build_time_s") + tuple(f"ffrf_{k}" for k in FFRF_ARRAYS)


def frame_columns(n_interfaces: int, n_columns: int) -> np.ndarray:
    """Columns of the basis the floating-frame body keeps: all but the six that fix the frame, the
    chord frame with two or more interfaces (first interface: translations x, y, z and the twist
    about x; last interface: translations y, z), else the first interface's six."""
    if n_interfaces < 2:
        drop = set(range(RIGID))
    else:
        last = RIGID * (n_interfaces - 1)
        drop = {0, 1, 2, 3, last + 1, last + 2}
    return np.array([c for c in range(n_columns) if c not in drop])


@dataclass
class ReducedModel:
    """A body's reduced model, in the body's frame (axis along x from 0 to its length)."""

    key: str
    nodes: np.ndarray               # (n, 3) m
    basis: np.ndarray               # (3 n, 6 n_interfaces + modes), xyz per node
    stiffness: np.ndarray           # K_r, N/m (mixed units per column)
    mass: np.ndarray                # M_r
    held_eigenvalues: np.ndarray    # (rad/s)^2 of the fixed-interface eigenmodes (HCB)
    interface_nodes: list[np.ndarray]
    tets: int
    build_time_s: float             # time the build took when it was made
    ffrf: dict                      # FFRF_ARRAYS: Exudyn's floating-frame terms of the basis's frame_columns
    from_cache: bool = False
    load_time_s: float = 0.0

    @property
    def n_interfaces(self) -> int:
        return len(self.interface_nodes)

    def rigid_translation(self, axis: int) -> np.ndarray:
        """Reduced coordinates of a unit rigid translation along ``axis`` (0, 1, 2: x, y, z): every
        interface translates by one, the eigenmode coordinates are zero."""
        q = np.zeros(self.basis.shape[1])
        q[[RIGID * i + axis for i in range(self.n_interfaces)]] = 1.0
        return q

    @property
    def frame_columns(self) -> np.ndarray:
        """Columns of :attr:`basis` that are the floating-frame body's modal coordinates."""
        return frame_columns(self.n_interfaces, self.basis.shape[1])

    def rigid_motion(self, translation: np.ndarray, rotation: np.ndarray) -> np.ndarray:
        """Reduced coordinates of a small rigid motion: every node displaced by
        ``translation + Skew(p - c0) rotation`` (the RBE2 columns' convention, c0 the first
        interface's reference point), the eigenmode coordinates zero."""
        centres = [self.nodes[s].mean(axis=0) for s in self.interface_nodes]
        q = np.zeros(self.basis.shape[1])
        for i, c in enumerate(centres):
            d = c - centres[0]
            q[RIGID * i:RIGID * i + 3] = translation + np.cross(d, rotation)
            q[RIGID * i + 3:RIGID * i + 6] = rotation
        return q

    def frame_part(self, reduced: np.ndarray) -> np.ndarray:
        """The floating-frame body's modal coordinates of a deformation given in all columns: its
        rigid part (the frame's motion, zero on the columns that fix the frame) taken out."""
        cols = self.frame_columns
        fixed = np.setdiff1d(np.arange(self.basis.shape[1]), cols)
        unit = np.column_stack([self.rigid_motion(*np.split(e, 2)) for e in np.eye(RIGID)])
        rigid = unit @ np.linalg.solve(unit[fixed], reduced[fixed])
        return (reduced - rigid)[cols]

    @property
    def total_mass(self) -> float:
        """kg, from the reduced mass matrix and a rigid translation."""
        r = self.rigid_translation(0)
        return float(r @ self.mass @ r)

    def free_columns(self, held: tuple[int, ...]) -> np.ndarray:
        drop = {RIGID * i + k for i in held for k in range(RIGID)}
        return np.array([c for c in range(self.basis.shape[1]) if c not in drop])

    def eigen(self, held: tuple[int, ...] = ()) -> tuple[np.ndarray, np.ndarray]:
        """Frequencies (Hz, ascending) and modal vectors in the reduced coordinates (rows: all
        columns of the basis, zero at the held ones) with the interfaces ``held`` clamped."""
        cols = self.free_columns(held)
        lam, vec = eigh(self.stiffness[np.ix_(cols, cols)], self.mass[np.ix_(cols, cols)])
        full = np.zeros((self.basis.shape[1], len(cols)))
        full[cols] = vec
        return np.sqrt(np.abs(lam)) / (2 * np.pi), full

    def frequencies(self, held: tuple[int, ...] = ()) -> np.ndarray:
        """Hz; free-free (``held=()``) still lists the six rigid-body modes first."""
        return self.eigen(held)[0]

    def displacements(self, reduced: np.ndarray) -> np.ndarray:
        """Nodal displacements (n, 3) of a vector of reduced coordinates."""
        return (self.basis @ reduced).reshape(-1, 3)

    def centre_line(self, reduced: np.ndarray, bins: int = 40) -> tuple[np.ndarray, np.ndarray]:
        """The axis (x, m) sampled in ``bins`` slices and the mean nodal displacement of each slice
        (bins, 3): a tube's bending line (torsion averages out over a slice)."""
        u = self.displacements(reduced)
        x = self.nodes[:, 0]
        edges = np.linspace(x.min(), x.max(), bins + 1)
        idx = np.clip(np.digitize(x, edges) - 1, 0, bins - 1)
        counts = np.bincount(idx, minlength=bins)
        mean = np.stack([np.bincount(idx, weights=u[:, k], minlength=bins) for k in range(3)], axis=1)
        return 0.5 * (edges[1:] + edges[:-1]), mean / np.maximum(counts, 1)[:, None]

    def bending_fraction(self, reduced: np.ndarray) -> float:
        """Share (0-1) of a mode's mean-square nodal displacement carried by the lateral (y, z)
        motion of its centre line: near 1 for bending, near 0 for torsion and axial modes."""
        u = self.displacements(reduced)
        _, line = self.centre_line(reduced)
        return float(np.mean(np.sum(line[:, 1:] ** 2, axis=1)) / np.mean(np.sum(u ** 2, axis=1)))

    def bending_frequencies(self, held: tuple[int, ...] = (), count: int = 2, threshold: float = 0.5,
                            pair_tolerance: float = 0.01) -> list[float]:
        """The first ``count`` distinct bending frequencies (Hz): modes whose bending fraction is above
        ``threshold``, the two planes of a round tube (within ``pair_tolerance``) counted once."""
        freqs, vecs = self.eigen(held)
        out: list[float] = []
        for f, v in zip(freqs, vecs.T):
            if f > 1e-3 * freqs[-1] and self.bending_fraction(v) > threshold:
                if not out or f > out[-1] * (1 + pair_tolerance):
                    out.append(float(f))
        return out[:count]

    def interface_static_displacement(self, held: int, loaded: int, force: np.ndarray) -> np.ndarray:
        """Static displacement (m) of interface ``loaded``'s reference point under ``force`` (N, body
        frame) on it, with interface ``held`` clamped: K_r q = f on the free columns."""
        cols = self.free_columns((held,))
        f = np.zeros(self.basis.shape[1])
        f[RIGID * loaded:RIGID * loaded + 3] = force
        q = np.zeros(self.basis.shape[1])
        q[cols] = np.linalg.solve(self.stiffness[np.ix_(cols, cols)], f[cols])
        return q[RIGID * loaded:RIGID * loaded + 3]


def _mesh(flex: FlexibleBody):
    import ngsolve as ngs
    from netgen.occ import X, Cylinder, OCCGeometry, Pnt

    if flex.shape == "frame":
        return ngs.Mesh(OCCGeometry(frame_solid(flex.members)).GenerateMesh(maxh=flex.mesh_size))
    outer = Cylinder(Pnt(0, 0, 0), X, r=flex.outer_radius, h=flex.length)
    inner = Cylinder(Pnt(0, 0, 0), X, r=flex.inner_radius, h=flex.length)
    return ngs.Mesh(OCCGeometry(outer - inner).GenerateMesh(maxh=flex.mesh_size))


def outer_surface(nodes: np.ndarray, flex: FlexibleBody) -> np.ndarray:
    """Mask of a frame's nodes on its outer surface: inside no member's outer cylinder and no
    junction sphere (wall nodes are inside one; the hollow has none). Why: joint markers cost per
    node in every step, and the surface nodes carry the interface as the tube's ring does."""
    tol = 1e-4 * min(m.outer_radius for m in flex.members)
    inside = np.zeros(len(nodes), bool)
    point_at = {}
    for m in flex.members:
        a, b = np.asarray(m.start), np.asarray(m.end)
        d = (b - a) / m.length
        s = np.clip((nodes - a) @ d, 0.0, m.length)
        inside |= np.linalg.norm(nodes - a - s[:, None] * d, axis=1) < m.outer_radius - tol
        point_at.update({m.points[0]: a, m.points[1]: b})
    for name, idx in joints_of(flex.members).items():
        if len(idx) > 1:
            radius = max(flex.members[k].outer_radius for k in idx)
            inside |= np.linalg.norm(nodes - point_at[name], axis=1) < radius - tol
    return ~inside


def frame_node_sets(nodes: np.ndarray, flex: FlexibleBody) -> list[np.ndarray]:
    """A frame's interfaces: the end face of an open tube end (a point only one member ends at),
    else the outer-surface nodes within the interface's radius of its point (config/frame.py)."""
    ends = joints_of(flex.members)
    tol = 1e-6 * max(flex.length, flex.outer_diameter)
    outer = outer_surface(nodes, flex)
    out = []
    for name, p, radius in zip(flex.interfaces, np.asarray(flex.interface_points), flex.interface_radii):
        dist = np.linalg.norm(nodes - p, axis=1)
        owners = ends.get(name, [])
        if len(owners) == 1:
            m = flex.members[owners[0]]
            d = (np.subtract(m.end, m.start)) / m.length
            sel = np.flatnonzero((np.abs((nodes - p) @ d) <= tol) & (dist <= m.outer_radius + tol))
        else:
            sel = np.flatnonzero((dist <= radius) & outer)
        if len(sel) < 3:
            raise ValueError(f"interface '{name}' found {len(sel)} mesh nodes")
        out.append(sel)
    return out


def interface_node_sets(fem, flex: FlexibleBody) -> list[np.ndarray]:
    """Node numbers of each interface: the end face at an end of the tube, else a ring of
    outer-surface nodes within one outer radius of the interface's axial position (a frame:
    :func:`frame_node_sets`)."""
    nodes = fem.GetNodePositionsAsArray()
    if flex.shape == "frame":
        return frame_node_sets(nodes, flex)
    radius = np.hypot(nodes[:, 1], nodes[:, 2])
    tol = 1e-6 * max(flex.length, flex.outer_diameter)
    out = []
    for s in flex.interface_positions:
        if s < tol or s > flex.length - tol:
            end = 0.0 if s < tol else flex.length
            sel = np.array(fem.GetNodesInPlane([end, 0.0, 0.0], [1.0, 0.0, 0.0], tolerance=tol), int)
        else:
            sel = np.flatnonzero((np.abs(nodes[:, 0] - s) <= flex.outer_radius) & (radius >= flex.outer_radius - tol))
        if len(sel) < 3:
            raise ValueError(f"interface at {s:.4f} m along the body found {len(sel)} mesh nodes")
        out.append(sel)
    return out


def build_reduced(flex: FlexibleBody, key: str = "") -> ReducedModel:
    """Mesh, FE matrices and Craig-Bampton reduction (tens of seconds for ~20 000 nodes)."""
    from exudyn.FEM import FEMinterface, HCBstaticModeSelection

    t0 = time.perf_counter()
    mesh = _mesh(flex)
    fem = FEMinterface()
    fem.ImportMeshFromNGsolve(mesh, density=flex.material.density, youngsModulus=flex.material.youngs_modulus,
                              poissonsRatio=flex.material.poissons_ratio, meshOrder=2)
    sets = interface_node_sets(fem, flex)
    fem.ComputeHurtyCraigBamptonModes(boundaryNodesList=[list(s) for s in sets], nEigenModes=flex.modes,
                                      useSparseSolver=True, computationMode=HCBstaticModeSelection.RBE2,
                                      excludeRigidBodyMotion=False, timerTreshold=10 ** 9)
    psi = fem.modeBasis["matrix"]
    k_full, m_full = fem.GetStiffnessMatrix(sparse=True), fem.GetMassMatrix(sparse=True)
    k_r, m_r = psi.T @ (k_full @ psi), psi.T @ (m_full @ psi)
    held = np.sort(np.asarray(fem.eigenValues, float))
    fem.modeBasis = {"matrix": psi[:, frame_columns(len(sets), psi.shape[1])], "type": "HCBmodes"}   # the chord frame
    ffrf = _ffrf_terms(fem)
    return ReducedModel(key=key, nodes=fem.GetNodePositionsAsArray(), basis=psi, stiffness=0.5 * (k_r + k_r.T),
                        mass=0.5 * (m_r + m_r.T), held_eigenvalues=held, interface_nodes=sets, tets=int(mesh.ne),
                        build_time_s=time.perf_counter() - t0, ffrf=ffrf)


def _ffrf_terms(fem) -> dict:
    from exudyn.FEM import ObjectFFRFreducedOrderInterface

    data = ObjectFFRFreducedOrderInterface(fem).GetDictionary()
    return {k: np.asarray(data[k], int if k == "trigList" else float) for k in FFRF_ARRAYS}


def _to_arrays(m: ReducedModel) -> dict[str, np.ndarray]:
    offsets = np.cumsum([0] + [len(s) for s in m.interface_nodes])
    return {"nodes": m.nodes, "basis": m.basis, "stiffness": m.stiffness, "mass": m.mass,
            "held_eigenvalues": m.held_eigenvalues, "interface_nodes": np.concatenate(m.interface_nodes),
            "interface_offsets": offsets, "counts": np.array([m.tets]), "build_time_s": np.array(m.build_time_s),
            **{f"ffrf_{k}": v for k, v in m.ffrf.items()}}


def _from_arrays(key: str, a: dict[str, np.ndarray], load_time: float) -> ReducedModel:
    off = a["interface_offsets"]
    sets = [a["interface_nodes"][off[i]:off[i + 1]] for i in range(len(off) - 1)]
    return ReducedModel(key=key, nodes=a["nodes"], basis=a["basis"], stiffness=a["stiffness"], mass=a["mass"],
                        held_eigenvalues=a["held_eigenvalues"], interface_nodes=sets, tets=int(a["counts"][0]),
                        build_time_s=float(a["build_time_s"]), ffrf={k: a[f"ffrf_{k}"] for k in FFRF_ARRAYS},
                        from_cache=True, load_time_s=load_time)


def _consistent(m: ReducedModel, flex: FlexibleBody) -> bool:
    n_cols = RIGID * len(flex.interface_positions) + flex.modes
    return (m.basis.shape == (3 * len(m.nodes), n_cols) and m.stiffness.shape == (n_cols, n_cols)
            and m.mass.shape == (n_cols, n_cols) and len(m.interface_nodes) == len(flex.interface_positions)
            and bool(np.all(np.isfinite(m.stiffness))) and bool(np.all(np.isfinite(m.mass))))


def reduced_model(flex: FlexibleBody, *, use_cache: bool = True) -> ReducedModel:
    """The body's reduced model: from the cache when a sound file for exactly these inputs exists,
    else built and stored (a corrupt or mismatching file is rebuilt and replaced)."""
    key = reduced_cache.cache_key(flex.fe_inputs())
    if use_cache:
        t0 = time.perf_counter()
        arrays = reduced_cache.load(key, _ARRAYS)
        if arrays is not None:
            model = _from_arrays(key, arrays, time.perf_counter() - t0)
            if _consistent(model, flex):
                return model
    model = build_reduced(flex, key)
    if use_cache:
        try:
            reduced_cache.store(key, _to_arrays(model))
        except OSError:  # a read-only or full disk costs the next run a rebuild, not this one its body
            pass
    return model
