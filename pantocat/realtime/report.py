"""``realtime.json``: how the loop kept its deadlines (step latency percentiles and histogram,
overruns, bridged, late and lost messages, the measured loop rate, the machine's load)."""
from __future__ import annotations

import os

import numpy as np

from ..config.simulation import SimulationConfig
from .loop import Outcome

BIN_MS = 0.02     # histogram bin
TOP_MS = 2.0      # last bin edge; slower steps are counted above it


def _percentiles(x: np.ndarray) -> dict[str, float]:
    if not x.size:
        return {"median_ms": 0.0, "p99_ms": 0.0, "p99_9_ms": 0.0, "max_ms": 0.0}
    ms = x * 1e3
    return {"median_ms": float(np.median(ms)), "p99_ms": float(np.percentile(ms, 99)),
            "p99_9_ms": float(np.percentile(ms, 99.9)), "max_ms": float(ms.max())}


def histogram(latency: np.ndarray) -> dict:
    edges = np.arange(0.0, TOP_MS + BIN_MS / 2, BIN_MS)
    counts, _ = np.histogram(latency * 1e3, bins=edges)
    return {"bin_ms": BIN_MS, "edges_ms": [round(float(e), 6) for e in edges], "counts": counts.tolist(),
            "above_ms": int(np.sum(latency * 1e3 >= edges[-1]))}


def loop_report(out: Outcome, cfg: SimulationConfig, address: str, estimate: np.ndarray) -> dict:
    """The record of one loop; ``estimate``: the dry steps' costs (s) measured before it."""
    rt, n = cfg.realtime, out.done
    latency = out.latency[1:n + 1]
    overruns = int(out.overrun[1:n + 1].sum())
    load = os.getloadavg() if hasattr(os, "getloadavg") else (float("nan"),) * 3
    return {
        "rig": address,
        "drive": rt.drive,
        "rate_Hz": rt.rate,
        "measured_rate_Hz": n / out.wall if out.wall > 0 else 0.0,
        "steps": out.steps,
        "steps_done": n,
        "stopped": out.stopped or None,
        "latency": {**_percentiles(latency), "histogram": histogram(latency)},
        "compute": _percentiles(out.compute[1:n + 1]),
        "send": _percentiles(out.latency[1:n + 1] - out.compute[1:n + 1]),
        "wait_into_slot": _percentiles(out.wait[1:n + 1]),
        "round_trip": _percentiles(out.round_trip[1:n + 1][~np.isnan(out.round_trip[1:n + 1])]),
        "overruns": overruns,
        "overrun_pct": 100.0 * overruns / n if n else 0.0,
        "bridged_steps": int(out.bridged[1:n + 1].sum()),
        "late_messages": out.late,
        "lost_messages": out.lost(),
        "received_messages": out.received,
        "compensation_ms": rt.compensation * 1e3,
        "bridge_steps": rt.bridge_steps,
        "wait_ms": rt.wait_time * 1e3,
        "estimated_step": _percentiles(estimate),
        "load_average": [float(x) for x in load],
        "cpu_count": os.cpu_count(),
        "what": "latency: from the rig's message in hand (or the end of the wait) to the output sent, compute "
                "(the step, the wire, the prediction) and send included; an overrun: an output sent after its "
                "slot ended; round trip: an output sent to the rig's answer to it received (the rig's time included)",
    }
