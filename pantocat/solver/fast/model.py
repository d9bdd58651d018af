"""The fast solver's model: the matrices M, D, K of the line linearised about its static state
(``catenary.linear_line``, cached by ``catenary.py``) and the lumped pantograph chains, vertical coordinates only, with the non-linear elements' data (droppers, bump
stops) and the start state; numbered so that S is banded.

Linearised about the unloaded static state q_s of the ANCF catenary, where gravity, tensions,
droppers and supports balance: the catenary's equations are M q'' + D q' + K (q - q_s) = f_nl,
with no constant load left to carry. The pantographs' static force is then applied to this
linear catenary (one sparse solve), so the start state is an exact equilibrium of the model.
"""
from __future__ import annotations

from dataclasses import dataclass

import numpy as np
from scipy import sparse
from scipy.sparse.csgraph import reverse_cuthill_mckee
from scipy.sparse.linalg import splu

from ...catenary.cable2d import hermite
from ...catenary.linear_line import LinearLine, linear_line
from ...catenary.statics import StaticSolution
from ...config.pantograph import LumpedPantograph
from ...config.simulation import SimulationConfig
from ...contact.moving_contact import static_penetration
from ...pantograph import mean_contact_force
from ...pantograph.lumped import chain_links, static_deflections


@dataclass
class OneSided:
    """Tension-only springs (droppers, ``laws.tension_only``) between coordinates i and j (the
    line's ``LineDroppers``): the taut spring is in K and D; where u <= 0 the compiled step takes
    its force back out (``elements.nonlinear``)."""

    i: np.ndarray         # (dropper, field): coordinate of each field's value at the first end
    j: np.ndarray         # (dropper, field): the same at the second end
    k: np.ndarray
    c: np.ndarray
    u0: np.ndarray        # u = sum over fields of direction (q_i - q_j) - u0
    direction: np.ndarray | None = None  # (dropper, field); planar: one field, +1


def spring_matrix(size: int, i, j, k) -> sparse.csr_matrix:
    """Sum of k (e_i - e_j)(e_i - e_j)^T, j = -1 meaning ground."""
    i, j, k = np.asarray(i), np.asarray(j), np.asarray(k, dtype=float)
    g = j >= 0
    r = np.concatenate([i, j[g], i[g], j[g]])
    c = np.concatenate([i, j[g], j[g], i[g]])
    v = np.concatenate([k, k[g], -k[g], -k[g]])
    return sparse.csr_matrix((v, (r, c)), shape=(size, size))


class LinearModel:
    """Matrices and non-linear elements of one simulation, vertical coordinates only (module
    docstring).

    Layout: of each cable node the fast solver keeps the vertical field (``cable.vertical``: height
    and slope), so a wire of n nodes has ``V * n`` coordinates, V = 2; the line's part is
    ``catenary.linear_line``'s (the wires, supports and droppers, taut), the pantograph chains are
    added here.

    ``chains=False``: the catenary alone, the pantographs elsewhere (``solver/fast_cosim.py``);
    ``pantographs`` then gives each one's strip height at the start, and no coordinates."""

    def __init__(self, cfg: SimulationConfig, static: StaticSolution | LinearLine, chains: bool = True):
        line = static if isinstance(static, LinearLine) else linear_line(static)
        self.cfg, self.catenary, self.line, self.chains = cfg, line, line, chains
        self.V = len(line.kept)
        M, K, D = self._assemble(line, lambda: self.height_dofs("contact_wire", line.geometry.support_nodes))
        self._renumber(M, K, D)

    def _assemble(self, line: LinearLine, uplift_dofs) -> tuple:
        """M, K, D of the line with the pantographs' chains, its stops and droppers, the static force,
        the start state (natural numbering); ``uplift_dofs()``: the supports' height coordinates."""
        self.cable = line.cable
        self.cw = line.contact_wire
        self.node_x = [float(v) for v in line.contact_wire.node_x]  # floats: read every step
        self.offset, self.n_catenary = line.offset, line.size
        self.reference = line.reference.copy()
        m_p, links, stops, fp, qp = self._pantograph_chains()
        n, N = self.n_catenary, self.size
        M = self._pad([line.mass]) + sparse.diags(np.concatenate([np.zeros(n), m_p]))
        K = self._pad([line.stiffness]) + spring_matrix(N, *links[:2], links[2])
        D = self._pad([line.damping]) + spring_matrix(N, *links[:2], links[3])
        self.stops = None
        if stops:
            st = np.array(stops, dtype=float)
            self.stops = (st[:, 0].astype(int), st[:, 1].astype(int), st[:, 2], st[:, 3], st[:, 4])
        d = line.droppers
        self.droppers = None if d is None else OneSided(d.top, d.bottom, d.stiffness, d.damping, d.u0, d.direction)
        self.uplift_dofs = uplift_dofs()
        # the catenary balances itself at q_s with its droppers taut; the pantographs carry their uplift
        q_static = np.concatenate([line.q_static, np.zeros(N - n)])
        self.f = K @ q_static
        self._slack_at_rest(q_static)
        self.f[n:] = fp
        self._start_state(K, q_static, qp)
        self.support_y_static = (self.reference + line.q_static)[self.uplift_dofs]
        return M, K, D

    # -- assembly, in named steps ------------------------------------------------------------
    def height_dofs(self, wire: str, nodes: np.ndarray | int):
        """Coordinates of the heights at these node indices of a wire."""
        return self.line.dofs(wire, nodes, self.cable.Y)

    def _pantograph_chains(self):
        """One coordinate per mass, head first: masses, links (i, j, k, c), bump stops, loads and
        the chain's static deflection under its mean force."""
        cfg = self.cfg
        n = self.n_catenary
        self.pantographs = []
        m_p, rows, cols, kv, dv, fp, qp = [], [], [], [], [], [], []
        stops: list[tuple] = []
        for pl in cfg.pantographs if self.chains else ():
            model: LumpedPantograph = pl.model
            dy = static_deflections(model, mean_contact_force(model, cfg.speed), cfg.speed)
            first = n + len(m_p)
            idx = list(range(first, first + len(model.masses)))
            for link in chain_links(model):
                i, below = idx[link.upper], idx[link.lower] if link.lower >= 0 else -1
                rows.append(i), cols.append(below), kv.append(link.stiffness), dv.append(link.damping)
                if link.stop_up is not None:
                    stops += [(i, below, link.stop_stiffness, link.stop_up, 1.0),
                              (i, below, link.stop_stiffness, -link.stop_down, -1.0)]
            m_p += [m.mass for m in model.masses]
            load = np.zeros(len(idx))
            load[-1] += model.static_uplift
            load[0] += model.aerodynamic_force(cfg.speed)
            fp += list(load)
            qp += list(dy)
            self.pantographs.append((pl, idx, dy[0]))
        if not self.chains:
            self.pantographs = [(pl, [], 0.0) for pl in cfg.pantographs]
        self.size = n + len(m_p)
        return m_p, (rows, cols, kv, dv), stops, fp, qp

    def _pad(self, blocks) -> sparse.csr_matrix:
        N, n = self.size, self.n_catenary
        return sparse.block_diag(blocks + [sparse.csr_matrix((N - n, N - n))], format="csr")

    def _slack_at_rest(self, q_static: np.ndarray) -> None:
        """A dropper slack in the static state (a dropper too long, catenary/defects.py) carries no
        force there, but the step takes its taut spring k u back out wherever u <= 0: the balance
        f keeps that out too, or the line would start out of equilibrium."""
        d = self.droppers
        if d is None:
            return
        u = np.sum(d.direction * (q_static[d.i] - q_static[d.j]), axis=1) - d.u0
        if np.any(u <= 0.0):
            fs = np.where(u <= 0.0, d.k * u, 0.0)[:, None] * d.direction
            np.add.at(self.f, d.i, -fs)
            np.add.at(self.f, d.j, fs)

    def _start_state(self, K, q_static: np.ndarray, qp: list) -> None:
        """The catenary under each pantograph's mean force (linear static solve), the strips pressing
        into the wire by the static penetration of that force."""
        cfg, n = self.cfg, self.n_catenary
        strips = []  # (force per strip, [(coordinates, shape functions) under each strip])
        for pl, idx, dy0 in self.pantographs:
            under = []
            for st in pl.model.strips:
                i, xi, length = self.cw.segment_at(pl.start + st.x_offset)
                under.append((self._element_slice(i), np.array(hermite(xi, length)[0])))
            strips.append((mean_contact_force(pl.model, cfg.speed) / len(pl.model.strips), under))
        preload = np.zeros(n)
        for f_strip, under in strips:
            for sl, shape in under:
                preload[sl] += f_strip * shape
        self.q0 = q_static.copy()
        self.q0[:n] += splu(K[:n][:, :n].tocsc()).solve(preload)
        self.q0[n:] = qp
        heads = []
        for (pl, idx, dy0), (f_strip, under) in zip(self.pantographs, strips):
            y_wire = np.mean([shape @ (self.reference[sl] + self.q0[sl]) for sl, shape in under])
            head = float(y_wire) + static_penetration(cfg.contact, f_strip)
            heads.append((pl, idx, head - dy0))  # strip height = reference + head coordinate
        self.pantographs = heads

    def _element_slice(self, element: int) -> slice:
        """The contact wire element's (y0, y0', y1, y1') in the natural numbering."""
        base = self.offset["contact_wire"] + self.V * element
        return slice(base, base + 2 * self.V)

    def _renumber(self, M, K, D) -> None:
        """Number the coordinates in reverse Cuthill-McKee order (the droppers tie the two wires
        together node by node): S is then banded, and its Cholesky factor too."""
        N, n = self.size, self.n_catenary
        perm = reverse_cuthill_mckee((M + K + D).tocsr(), symmetric_mode=True)
        self.new = np.empty_like(perm)
        self.new[perm] = np.arange(len(perm))  # new index of each coordinate
        self.M, self.K, self.D = (X.tocsr()[perm][:, perm].tocsr() for X in (M, K, D))
        self.reference = np.concatenate([self.reference, np.zeros(N - n)])[perm]  # pantographs: displacements
        self.f, self.q0 = self.f[perm], self.q0[perm]
        self._renumber_items()

    def _renumber_items(self) -> None:
        """The uplift coordinates, pantograph chains, droppers and stops in the new numbering."""
        self.uplift_dofs = self.new[self.uplift_dofs]
        self.pantographs = [(p, [int(self.new[i]) for i in idx], ref) for p, idx, ref in self.pantographs]
        if self.droppers is not None:
            d = self.droppers
            self.droppers = OneSided(self.new[d.i], self.new[d.j], d.k, d.c, d.u0, d.direction)
        if self.stops is not None:
            i, j, k, limit, side = self.stops
            self.stops = (self.new[i], np.where(j >= 0, self.new[np.maximum(j, 0)], -1), k, limit, side)

    def cw_dofs(self, element: int) -> np.ndarray:
        """Coordinates (y0, y0', y1, y1') of a contact-wire element, in the solver's numbering."""
        return self.new[self._element_slice(element)]
