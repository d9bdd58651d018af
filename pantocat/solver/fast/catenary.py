"""The fast solver's catenary: the wires' tensioned-beam matrices about the ANCF static state
(``catenary/linearised.py``, the same as Exudyn's tensioned-beam wires), the lumped masses, and the
droppers' data, kept in the cache folder beside the static state."""
from __future__ import annotations

import pickle
from dataclasses import dataclass
from pathlib import Path

import numpy as np
from scipy import sparse

from ...cache import cache_folder
from ...catenary.builder import nodal_extras
from ...catenary.geometry import LineGeometry
from ...catenary.handles import WireHandles
from ...catenary.linear_line import LinearLine, linear_line
from ...catenary.linearised import axial_forces, element_properties, tensioned_beam_elements
from ...catenary.static_cache import atomic_write, cached_static_equilibrium, static_key
from ...catenary.statics import StaticSolution
from ...config.simulation import SimulationConfig


@dataclass
class _Blocks:
    """The system's matrices as they are assembled, in the natural numbering: the wires' vertical
    coordinates wire after wire (value, slope per node), then one coordinate per pantograph mass."""

    M: list
    D: list
    K: list
    q_s: list          # static state of each wire's coordinates
    reference: list    # reference coordinates of each wire


@dataclass
class FastCatenary:
    """What the fast solver takes from the ANCF statics: the wires' tensioned-beam matrices about
    the static state, the wire handles, the line geometry and the droppers' data. It holds no Exudyn
    object, so it is kept in the cache folder beside the static state (``cached_fast_catenary``): a
    run that finds it neither rebuilds the Exudyn statics nor assembles the wire matrices."""

    contact_wire: WireHandles
    messenger_wire: WireHandles | None
    geometry: LineGeometry
    dropper_stiffness: np.ndarray
    dropper_lengths: np.ndarray
    blocks: _Blocks
    offset: dict            # wire name -> its first coordinate
    n_catenary: int


def fast_catenary(cfg: SimulationConfig, static: StaticSolution) -> FastCatenary:
    """Tensioned-beam M, D, K of every wire about the static state, with the lumped masses."""
    h = static.handles
    cable = h.contact_wire.cable
    V = len(cable.vertical)
    wires = [w for w in (h.contact_wire, h.messenger_wire) if w is not None]
    cw_extras, mw_extras = nodal_extras(cfg.catenary, static.geometry, static.form, h.contact_wire,
                                        h.messenger_wire)
    extras = {"contact_wire": cw_extras, "messenger_wire": mw_extras}
    state = static.node_state()
    vertical, position = list(cable.vertical), [cable.X, cable.Y]
    offset, out, n = {}, _Blocks([], [], [], [], []), 0
    for w in wires:
        nodes = len(w.nodes)
        r0 = np.array([static.mbs.GetNodeParameter(nd, 'referenceCoordinates') for nd in w.nodes])
        q_node = np.array([state[nd] for nd in w.nodes])
        xy = r0[:, position] + q_node[:, position]
        p = element_properties(static.mbs, w.elements)
        k_e, m_e, d_e = tensioned_beam_elements(xy, p, axial_forces(static.mbs, w.elements, p["length"]))
        dofs = V * np.arange(nodes - 1)[:, None] + np.arange(2 * V)[None, :]
        rows, cols = np.repeat(dofs, 2 * V, axis=1).ravel(), np.tile(dofs, (1, 2 * V)).ravel()
        shape = (V * nodes, V * nodes)
        out.K.append(sparse.csr_matrix((k_e.ravel(), (rows, cols)), shape=shape))
        out.D.append(sparse.csr_matrix((d_e.ravel(), (rows, cols)), shape=shape))
        on_height = np.zeros(V)
        on_height[vertical.index(cable.Y)] = 1.0
        lumped = np.repeat(extras[w.name].mass, V) * np.tile(on_height, nodes)  # on heights, not slopes
        out.M.append(sparse.csr_matrix((m_e.ravel(), (rows, cols)), shape=shape) + sparse.diags(lumped))
        offset[w.name] = n
        out.q_s.append(q_node[:, vertical].ravel())
        out.reference.append(r0[:, vertical].ravel())
        n += V * nodes
    return FastCatenary(h.contact_wire, h.messenger_wire, static.geometry,
                        np.asarray(static.form.dropper_stiffness, dtype=float),
                        np.asarray(static.form.dropper_lengths, dtype=float), out, offset, n)


FAST_LAYOUT = 2  # bump when FastCatenary or fast_catenary changes (2: moved to solver/fast/catenary.py)
_LIVE_FAST: dict[str, FastCatenary] = {}  # this process's last ones: a warm sweep worker reuses them
LINE_LAYOUT = 1  # bump when catenary.linear_line.LinearLine or linear_line changes
_LIVE_LINE: dict[str, LinearLine] = {}


def _kept(live: dict, key: str, file_name: str, kind: type, build):
    """``build()``'s result kept in this process (its last two) and in the cache folder under
    ``file_name`` (a file that does not load, or holds something else, is rebuilt and rewritten)."""
    if key in live:
        return live[key]
    path = cache_folder() / file_name
    try:
        obj = pickle.loads(path.read_bytes())
        if not isinstance(obj, kind):
            raise TypeError(type(obj).__name__)
    except Exception:  # missing, truncated, from another layout: build it again
        obj = build()
        try:
            atomic_write(path, lambda tmp: Path(tmp).write_bytes(pickle.dumps(obj, protocol=pickle.HIGHEST_PROTOCOL)))
        except OSError:
            pass
    if len(live) >= 2:
        live.pop(next(iter(live)))
    live[key] = obj
    return obj


def cached_fast_catenary(cfg: SimulationConfig) -> FastCatenary:
    """``fast_catenary`` of the static state ``cached_static_equilibrium`` gives, kept beside it in
    the cache folder (same key, so a changed model or mesh rebuilds it)."""
    el = cfg.solver.element_length
    build = lambda: fast_catenary(cfg, cached_static_equilibrium(cfg.catenary, el, n_probes=1))  # noqa: E731
    if cache_folder() is None:
        return build()
    key = static_key(cfg.catenary, el)[0]
    return _kept(_LIVE_FAST, key, f"{key}.fast-v{FAST_LAYOUT}.pkl", FastCatenary, build)


def cached_linear_line(cfg: SimulationConfig) -> LinearLine:
    """``linear_line`` of the 3D static state ``cached_static_equilibrium`` gives, kept beside it in
    the cache folder as ``cached_fast_catenary`` keeps the planar matrices (same key)."""
    el = cfg.solver.element_length
    build = lambda: linear_line(cached_static_equilibrium(cfg.catenary, el, n_probes=1, dimensions=3))  # noqa: E731
    if cache_folder() is None:
        return build()
    key = static_key(cfg.catenary, el, dimensions=3)[0]
    return _kept(_LIVE_LINE, key, f"{key}.line-v{LINE_LAYOUT}.pkl", LinearLine, build)


def cached_line(cfg: SimulationConfig) -> FastCatenary | LinearLine:
    """What the fast solver's model of a run is assembled from, from the cache: the planar
    matrices, or the 3D linear line."""
    return cached_linear_line(cfg) if cfg.dimensions == 3 else cached_fast_catenary(cfg)
