"""Where things are along the line: supports, droppers, FE nodes. Pure numpy, no Exudyn."""
from __future__ import annotations

from dataclasses import dataclass

import numpy as np

from ..config.catenary import CatenaryModel, FineZone


@dataclass(frozen=True)
class LineGeometry:
    """Positions along the track (x, m) shared by both wires, so droppers sit on nodes."""

    node_x: np.ndarray            # x of every FE node of a wire
    support_x: np.ndarray         # x of each support (pole)
    support_nodes: np.ndarray     # node index of each support
    dropper_x: np.ndarray         # x of every dropper, whole line
    dropper_nodes: np.ndarray     # node index of every dropper
    dropper_span: np.ndarray      # span index of every dropper
    design_height_at_droppers: np.ndarray  # CW design height (m, 0 = support level)

    @property
    def element_x(self) -> np.ndarray:
        """Start x of each element."""
        return self.node_x[:-1]

    @property
    def element_lengths(self) -> np.ndarray:
        return np.diff(self.node_x)


def defect_breaks(model: CatenaryModel) -> list[float]:
    """Where a defect needs a node: a point mass and the ends of its added bending stiffness, the
    ends of a worn range, a kink (none on a line without defects: its mesh is the design's)."""
    out: list[float] = []
    for d in model.defects:
        if d.type in ("point_mass", "height_step"):
            out.append(d.position)
        if d.type == "point_mass" and d.length > 0:
            out.extend((d.position - d.length / 2, d.position + d.length / 2))
        if d.type == "wear":
            out.extend((d.position, d.end))
    return out


def _grading(a: float, h: float) -> np.ndarray:
    """Distances from a support of the graded nodes next to it (a, 2a, 4a ... up to h)."""
    if not a or a >= h:
        return np.zeros(0)
    steps = [a]
    while steps[-1] * 2 < h:
        steps.append(steps[-1] * 2)
    return np.cumsum(steps)


def gap_lengths(breaks: np.ndarray, h: float, zone: FineZone | None) -> np.ndarray:
    """Target element length of each gap between break points: h inside the fine zone (every gap
    that overlaps it: the zone ends on a dropper or support); outside it doubles per gap away from the zone (a gentle change: an abrupt one
    reflects the wire's waves), up to the zone's coarse length."""
    n = len(breaks) - 1
    if zone is None:
        return np.full(n, h)
    lo, hi = breaks[:-1], breaks[1:]
    inside = (hi > zone.start + 1e-9) & (lo < zone.end - 1e-9)
    if not inside.any():
        return np.full(n, zone.coarse_length)
    idx = np.flatnonzero(inside)
    away = np.maximum(idx[0] - np.arange(n), np.arange(n) - idx[-1])  # gaps from the zone
    away = np.where(inside, 0, np.maximum(away, 0))
    return np.minimum(zone.coarse_length, h * 2.0 ** away)


def line_geometry(model: CatenaryModel, element_length: float | None = None,
                  support_grading: float | None = None) -> LineGeometry:
    """Mesh the line: break points at supports and droppers, each gap cut into equal elements
    no longer than the target element length h (with ``model.fine_zone``: h there, coarser
    outside, :func:`gap_lengths`).

    Next to each support the elements are graded (a, 2a, 4a ... up to the local h, a = h/8 by
    default): cable elements share the slope at a node, so they cannot follow the kink the
    messenger makes on its support; a 1 m element there lifts the neighbouring droppers by ~3 %
    of the sag."""
    h = element_length if element_length is not None else model.element_length
    a = support_grading if support_grading is not None else model.support_grading
    zone = model.fine_zone
    supports = np.array(model.support_x)
    breaks: list[float] = []
    dx, dspan, dh = [], [], []
    for j, (x0, pos, sag) in enumerate(zip(supports[:-1], model.dropper_positions, model.presag_at_droppers)):
        breaks.append(x0)
        for p, s in zip(pos, sag):
            breaks.append(x0 + p)
            dx.append(x0 + p)
            dspan.append(j)
            dh.append(-s)
    breaks.append(supports[-1])
    breaks.extend(defect_breaks(model))
    spans = np.unique(np.clip(breaks, supports[0], supports[-1]))
    local = gap_lengths(spans, h, zone)
    for xs in supports:  # graded up to the element length of the gaps beside the support
        j = int(np.clip(np.searchsorted(spans, xs), 0, len(local) - 1))
        grading = _grading(a, min(local[max(j - 1, 0)], local[j]) if zone is not None else h)
        breaks.extend(xs + d for d in grading)
        breaks.extend(xs - d for d in grading)
    breaks = np.unique(np.clip(breaks, supports[0], supports[-1]))
    # each gap takes the length of the support/dropper gap it lies in (the grading splits those)
    local = local[np.clip(np.searchsorted(spans, breaks[:-1], side="right") - 1, 0, len(local) - 1)]
    nodes = [breaks[0]]
    for a, b, hg in zip(breaks[:-1], breaks[1:], local):
        n = max(1, int(np.ceil((b - a) / hg - 1e-9)))
        nodes.extend(a + (b - a) * np.arange(1, n + 1) / n)
    node_x = np.array(nodes)
    index = lambda xs: np.array([int(np.argmin(np.abs(node_x - x))) for x in xs], dtype=int)
    if model.measured is not None:  # the measured heights are the target of the form-finding
        dh = list(model.measured.height_at(np.array(dx)) - model.contact_wire_height)
    return LineGeometry(node_x=node_x, support_x=supports, support_nodes=index(supports),
                        dropper_x=np.array(dx), dropper_nodes=index(dx), dropper_span=np.array(dspan, dtype=int),
                        design_height_at_droppers=np.array(dh))
