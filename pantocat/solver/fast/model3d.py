"""The fast solver's model in 3D: the whole line linearised about its 3D static state
(``catenary.linear_line``: every wire's height and lateral position as tensioned beams, the
registration arms' and messenger clamps' lateral springs, the droppers along their inclined static
direction with their pendulum stiffness) and the lumped pantograph chains, vertical as in the
planar model.

Numbered in two lanes (``LineModel3D._number_in_lanes``): the heights (and the pantographs) in reverse
Cuthill-McKee order at the even indices, each one's lateral twin (the same node's z for y, z' for
y') at the next odd index. The fields couple only where a dropper is inclined (K_yz = (k - F/l)
n_y n_z: 2.6 N/m on the EN line against 2e7 on the diagonal), so each lane alone is as banded as
the planar line (half-bandwidth <= 8) and the step solves the lanes apart (``banded.lane_solve``),
the coupling taken up by block Jacobi sweeps; the whole S stays banded too (16), for the
columns of S^-1 the contacts and droppers need. A pantograph coordinate has no lateral twin: a
spare coordinate (unit mass, no stiffness, no force: it stays at rest) takes its odd index.

The strips have a width: each contact reads where the wire runs on its head (``records.Strips.head``,
``elements._on_head``); the pantographs' lateral motion is prescribed (their centre line), so their
chains stay vertical and a horn's lateral reaction goes to the car body.
"""
from __future__ import annotations

import numpy as np
from scipy import sparse
from scipy.sparse.csgraph import reverse_cuthill_mckee
from scipy.sparse.linalg import splu

from ...catenary.linear_line import LinearLine
from ...config.simulation import SimulationConfig
from ...contact.moving_contact import static_penetration
from ...pantograph import mean_contact_force
from ...pantograph.head3d import HeadProfile
from .banded import KD_FIXED
from .model import LinearModel


class LineModel3D(LinearModel):
    """Matrices and non-linear elements of one 3D simulation (module docstring); the same records
    as the planar :class:`LinearModel`, with the contact wire's lateral field (``cw_z_dofs``) and
    the droppers' fields and directions."""

    lateral = True
    lanes = False  # numbered in two lanes (True once _number_in_lanes has done so)
    padding = 0    # spare coordinates of the lateral lane (the pantographs' twins)

    def __init__(self, cfg: SimulationConfig, line: LinearLine, chains: bool = True):
        self.cfg, self.catenary, self.chains, self.line = cfg, line, chains, line
        M, K, D = self._assemble(line, lambda: line.dofs("contact_wire", line.geometry.support_nodes, self.cable.Y))
        if not self._number_in_lanes(M, K, D):
            self._renumber(M, K, D)  # the planar model's one order

    def heads(self, pl) -> list[HeadProfile]:
        """The surface of each strip of a placement across the track: working length, crown, horns."""
        return [HeadProfile.of(s, pl.model.horn_profile) for s in pl.model.strips]

    def _start_state(self, K, q_static: np.ndarray, qp: list) -> None:
        """The line under each pantograph's mean force (linear static solve), each head raised so
        that its strips' surfaces, where the wire runs on them, press in by the static penetration."""
        cfg, n, line = self.cfg, self.n_catenary, self.line
        preload, loads = np.zeros(n), []
        for pl, idx, dy0 in self.pantographs:
            f_strip = mean_contact_force(pl.model, cfg.speed) / len(pl.model.strips)
            xs = [pl.start + s.x_offset for s in pl.model.strips]
            for x in xs:
                preload += line.point_force(x, (f_strip, 0.0))
            loads.append((f_strip, xs))
        self.q0 = q_static.copy()
        self.q0[:n] += splu(K[:n][:, :n].tocsc()).solve(preload)
        position = self.reference + self.q0[:n]
        heads = []
        for (pl, idx, dy0), (f_strip, xs) in zip(self.pantographs, loads):
            centre = []
            for x, prof in zip(xs, self.heads(pl)):
                (yd, ys), (zd, zs) = (line.interpolation(x, field) for field in line.fields)
                u = float(zs @ position[zd]) - pl.lateral.at(0.0)
                centre.append(float(ys @ position[yd]) - prof.surface(u)[0])
            head = float(np.mean(centre)) + static_penetration(cfg.contact, f_strip)
            heads.append((pl, idx, head - dy0))
        self.q0[n:] = qp
        self.pantographs = heads

    def cw_dofs(self, element: int) -> np.ndarray:
        """Coordinates (y0, y0', y1, y1') of a contact-wire element, in the solver's numbering."""
        return self._element_table(self.cable.vertical)[element]

    def cw_z_dofs(self, element: int) -> np.ndarray:
        """Coordinates (z0, z0', z1, z1') of a contact-wire element, in the solver's numbering."""
        return self._element_table(self.cable.lateral)[element]

    def _element_table(self, field: tuple[int, int]) -> np.ndarray:
        """Every contact-wire element's coordinates of a field (built once: asked per element)."""
        tables = self.__dict__.setdefault("_tables", {})
        if field not in tables:
            elements = np.arange(len(self.node_x) - 1)[:, None]
            tables[field] = self.new[self.line.element_dofs("contact_wire", elements, field)]
        return tables[field]

    def _twins(self) -> tuple[np.ndarray, np.ndarray]:
        """(the height lane's coordinates, each one's lateral twin or -1), natural numbering."""
        n, kept, (vertical, lateral) = self.n_catenary, self.line.kept, self.line.fields
        local = np.arange(n)
        for w in self.offset.values():  # position within its node
            local[w:] = np.arange(n - w) % len(kept)
        shift = np.zeros(len(kept), dtype=np.int64)
        for a, b in zip(vertical, lateral):
            shift[kept.index(a)] = kept.index(b) - kept.index(a)
        height = np.isin(np.asarray(kept)[local], vertical)
        first = np.concatenate([np.flatnonzero(height), np.arange(n, self.size)])
        twin = np.concatenate([first[:height.sum()] + shift[local[height]], -np.ones(self.size - n, dtype=np.int64)])
        return first, twin

    def _number_in_lanes(self, M, K, D) -> bool:
        """Two lanes (module docstring); False, and nothing done, where a lane's band would be wider
        than 8 (a line this layout is not written for: the planar model's one reverse Cuthill-McKee
        order then)."""
        first, twin = self._twins()
        A = abs(M) + abs(K) + abs(D)
        order = first[reverse_cuthill_mckee(A.tocsr()[first][:, first].tocsr(), symmetric_mode=True)]
        second = twin[np.searchsorted(first, order)]  # first is sorted
        spare = second < 0
        N = self.size
        second[spare] = N + np.arange(spare.sum())
        perm = np.column_stack([order, second]).ravel()  # perm[new] = old
        P = sparse.csr_matrix(A)[perm[::2]][:, perm[::2]].tocoo()
        if P.nnz and np.max(np.abs(P.row - P.col)) > KD_FIXED:
            return False
        n_s = int(spare.sum())
        grow = lambda X, d: sparse.block_diag([X, sparse.diags(np.full(n_s, d))], format="csr")  # noqa: E731
        M, K, D = grow(M, 1.0), grow(K, 0.0), grow(D, 0.0)
        self.size, self.padding, self.lanes = N + n_s, n_s, True
        self.new = np.empty_like(perm)
        self.new[perm] = np.arange(len(perm))
        self.M, self.K, self.D = (X.tocsr()[perm][:, perm].tocsr() for X in (M, K, D))
        pad = lambda v: np.concatenate([v, np.zeros(self.size - len(v))])[perm]  # noqa: E731
        self.reference, self.f, self.q0 = pad(self.reference), pad(self.f), pad(self.q0)
        self._renumber_items()
        return True
