"""What a picture of a run needs from its system: which solution-file columns belong to which node,
the nodes' reference positions and the unloaded static heights (``geometry.json`` in a run folder).

Every node is described by a *kind* that says how its coordinates give a position; the reader of
each kind is in :mod:`pantocat.post.geometry`. Exudyn solvers point into the columns of their
solution file; the fast solver records its own frames (``frames.npz``) in a layout of its own.
"""
from __future__ import annotations

import exudyn as exu
import numpy as np

from ..catenary.handles import CatenaryHandles, WireHandles
from ..config.simulation import SimulationConfig

# Exudyn node type -> (kind, coordinates that make the reference position)
_NODE_KINDS = {
    "Point2DSlope1": ("point2d", 2),
    "PointSlope1": ("point3d", 3),       # the 3D ANCF cable
    "RigidBody2D": ("rigid2d", 2),
    "RigidBodyRxyz": ("rigid3d", 3),     # the multibody pantograph in 3D (pantograph/bodies3d.py)
    "GenericODE2": ("vertical1d", 0),    # a lumped mass on a vertical 1D coordinate
}


def _wire(mbs: exu.MainSystem, wire: WireHandles, model, static_y: np.ndarray) -> dict:
    kind, n_ref = _NODE_KINDS[mbs.GetNode(wire.nodes[0])["nodeType"]]
    ref = [list(mbs.GetNodeParameter(n, "referenceCoordinates"))[:n_ref] for n in wire.nodes]
    return {"name": wire.name, "kind": kind, "columns": [int(mbs.GetNodeODE2Index(n)) for n in wire.nodes],
            "reference": ref, "static_y": [float(v) for v in static_y],
            "axial_stiffness_N": model.axial_stiffness, "tension_N": model.tension}


def _mass_positions(mbs: exu.MainSystem) -> dict[int, list[float]]:
    """Node -> reference position of the ObjectMass1D on it (lumped pantographs)."""
    out = {}
    for i in range(mbs.systemData.NumberOfObjects()):
        obj = mbs.GetObject(i)
        if obj["objectType"] == "Mass1D":
            out[int(obj["nodeNumber"])] = [float(v) for v in obj["referencePosition"]][:2]
    return out


def _pantograph_nodes(mbs: exu.MainSystem, nodes: list[int], masses: dict[int, list[float]]) -> list[dict]:
    out = []
    for n in map(int, nodes):  # Exudyn's NodeIndex does not hash like an int
        node_type = mbs.GetNode(n)["nodeType"]
        if node_type not in _NODE_KINDS:
            continue  # ground nodes: nothing moves
        kind, n_ref = _NODE_KINDS[node_type]
        if kind == "vertical1d":
            if n not in masses:
                continue  # a generic coordinate that is not a mass (a controller state)
            ref = masses[n]
        else:
            ref = [float(v) for v in mbs.GetNodeParameter(n, "referenceCoordinates")][:n_ref]
        out.append({"kind": kind, "column": int(mbs.GetNodeODE2Index(n)), "reference": ref})
    return out


def describe_system(mbs: exu.MainSystem, cfg: SimulationConfig, catenary: CatenaryHandles, pantographs: list,
                    static_y: dict[str, np.ndarray], source: str = "solution.sol", bodies: bool = True) -> dict:
    """The drawing description of an assembled system. ``static_y``: wire name -> unloaded static
    height of every node (m, absolute y), the reference of the uplift. ``bodies=False``: the
    pantographs are not in ``mbs`` (co-simulation); pictures draw them from the time series."""
    wires = [(catenary.contact_wire, cfg.catenary.contact_wire)]
    if catenary.messenger_wire is not None:
        wires.append((catenary.messenger_wire, cfg.catenary.messenger_wire))
    cw_index = {n: i for i, n in enumerate(catenary.contact_wire.nodes)}
    mw_index = {n: i for i, n in enumerate(catenary.messenger_wire.nodes)} if catenary.messenger_wire else {}
    masses = _mass_positions(mbs) if bodies and any(p.nodes for p in pantographs) else {}
    return {
        "version": 1,
        "source": source,
        "dimension": 3 if any(_NODE_KINDS[mbs.GetNode(w.nodes[0])["nodeType"]][0] == "point3d" for w, _ in wires) else 2,
        "wires": [_wire(mbs, w, m, static_y[w.name]) for w, m in wires],
        "supports": [{"wire": "contact_wire", "node": cw_index[s.node], "x": s.x} for s in catenary.steady_arms]
        + [{"wire": "messenger_wire", "node": mw_index[s.node], "x": s.x} for s in catenary.messenger_supports],
        "droppers": [[cw_index[d.cw_node], mw_index[d.mw_node]] for d in catenary.droppers],
        "pantographs": [{"name": p.name, "x0": p.x0, "speed": cfg.speed,
                         "nodes": _pantograph_nodes(mbs, p.nodes, masses) if bodies else []} for p in pantographs],
    }


def unloaded_heights(static) -> dict[str, np.ndarray]:
    """Unloaded static height (absolute y, m) of every node of each wire of a static solution."""
    out = {}
    for name in ("contact_wire", "messenger_wire"):
        wire = getattr(static.handles, name)
        if wire is not None:
            out[name] = static.wire_dy(name) + wire.height
    return out


def describe_linear(cfg: SimulationConfig, model) -> tuple[dict, np.ndarray]:
    """The drawing description of the fast solver's model (``solver/fast/model.py::LinearModel``) and the
    model coordinates to record per frame, in the order of the description's columns: the height
    coordinate of every wire node (kind ``height2d``: x stays at the reference), then every mass.
    The unloaded static heights are the model's static state (the same numbers as the Exudyn
    statics' ``unloaded_heights``)."""
    cat = model.catenary
    wires, sel = [], []
    for w, m in ((cat.contact_wire, cfg.catenary.contact_wire), (cat.messenger_wire, cfg.catenary.messenger_wire)):
        if w is None:
            continue
        natural = model.height_dofs(w.name, np.arange(len(w.nodes)))
        static_y = (cat.reference + cat.q_static)[natural]
        idx = model.new[natural]
        wires.append({"name": w.name, "kind": "height2d", "columns": list(range(len(sel), len(sel) + len(idx))),
                      "reference": [[float(x), float(y)] for x, y in zip(w.node_x, model.reference[idx])],
                      "static_y": [float(v) for v in static_y],
                      "axial_stiffness_N": m.axial_stiffness, "tension_N": m.tension})
        sel += [int(i) for i in idx]
    geo = cat.geometry
    pantos = []
    for p, idx, strip_reference in model.pantographs:
        nodes = []
        for i, j in enumerate(idx):
            # the Exudyn lumped builder draws its masses 0.3 m apart below the head: the same here
            nodes.append({"kind": "vertical1d", "column": len(sel), "reference": [p.start, strip_reference - 0.3 * i]})
            sel.append(int(j))
        pantos.append({"name": p.name, "x0": p.start, "speed": cfg.speed, "nodes": nodes})
    supports = [{"wire": "contact_wire", "node": int(i), "x": float(x)} for i, x in zip(geo.support_nodes, geo.support_x)]
    if cat.messenger_wire is not None:
        supports += [{"wire": "messenger_wire", "node": int(i), "x": float(x)}
                     for i, x in zip(geo.support_nodes, geo.support_x)]
    droppers = [[int(i), int(i)] for i in geo.dropper_nodes] if cat.messenger_wire is not None else []
    return {"version": 1, "source": "frames.npz", "dimension": 2, "wires": wires, "supports": supports,
            "droppers": droppers, "pantographs": pantos}, np.array(sel, dtype=int)
