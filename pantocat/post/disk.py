"""Disk space as a resource: the size of the files a run (or a study's cases) will write, estimated
before anything is built, and the refusal of a run whose files would not fit on the output folder's
file system.

The sizes are a model of what the writers produce, measured on the EN 50318 line (10 090 ODE2
coordinates, 0.36 s at 1 ms, written 10 ms apart): a solution file row is 8 bytes per coordinate
(80 748 bytes), a fast-solver frame 8 bytes per wire node, ``geometry.json`` ~112 bytes per wire
node, ``timeseries.csv`` ~8 bytes per value (13 counted: a long exponent), a figure ~90 kB (150 kB
counted) and ``report.html`` embeds the figures. The constants err on the high side.
"""
from __future__ import annotations

import math
from pathlib import Path
from typing import Sequence

from ..config.simulation import SimulationConfig
from ..config.solvers import SOLVERS
from ..errors import ConfigError, Problem, byte_size
from ..machine import free_bytes

RESERVE_BYTES = 64 * 1024      # kept free beyond the estimate (directories, the lock, the study's own files)
FIGURE_BYTES = 150e3
CSV_VALUE_BYTES = 13
GEOMETRY_NODE_BYTES = 150
SMALL_FILES_BYTES = 80e3       # resolved_config.json and summary.json


def wire_nodes(cfg: SimulationConfig) -> int:
    """Nodes of all wires (as solver/cost.py counts them: the element length and the grading)."""
    cat = cfg.catenary
    h = cfg.solver.element_length or cat.element_length
    nodes = math.ceil(cat.length / h) + 1
    if 0.0 < cat.support_grading < h:
        nodes += 2 * math.ceil(math.log2(h / cat.support_grading)) * (len(cat.span_lengths) + 1)
    return nodes * (2 if cat.has_messenger else 1)


def _csv_columns(cfg: SimulationConfig) -> int:
    cols = 2
    for p in cfg.pantographs:
        strips = len(p.model.strips)
        cols += 3 + strips * (1 + (2 if strips > 1 else 0) + (3 if cfg.dimensions == 3 else 0)) + 4  # + signals
    return cols


def run_files(cfg: SimulationConfig) -> dict[str, float]:
    """Bytes per file (or group of files) that a run of ``cfg`` writes into its folder."""
    files = {"summary.json, resolved_config.json": SMALL_FILES_BYTES}
    if cfg.output.files == "statistics":
        return files
    steps = max(1, round(cfg.duration / cfg.solver.time_step))
    files["timeseries.csv"] = (steps + 1) * _csv_columns(cfg) * CSV_VALUE_BYTES
    figures = 4 if cfg.dimensions == 3 else 2
    files["figures (PNG)"] = figures * FIGURE_BYTES
    files["report.html"] = 1.4 * figures * FIGURE_BYTES + 40e3
    if not cfg.output.solution_file:
        return files
    nodes = wire_nodes(cfg)
    rows = int(cfg.duration / cfg.output.write_period) + 2
    files["geometry.json"] = nodes * GEOMETRY_NODE_BYTES + 20e3
    spec = SOLVERS.get(cfg.solver.mode)
    if spec is not None and spec.solution_file:
        per_node = 6 if cfg.dimensions == 3 else 4
        coordinates = nodes * per_node + 60 * len(cfg.pantographs)
        files["solution.sol"] = rows * 8.0 * (coordinates + 2) + 1e3
    else:  # the fast solvers record the wire heights and masses per frame instead
        files["frames.npz"] = rows * 8.0 * (nodes + 10 * len(cfg.pantographs)) + 1e3
    return files


def run_bytes(cfg: SimulationConfig) -> float:
    return sum(run_files(cfg).values())


def _advice(cfg: SimulationConfig) -> str:
    return ("write the statistics only (outputs: {files: statistics}, or --statistics-only), a longer "
            f"outputs.write_period (now {cfg.output.write_period * 1e3:g} ms) or outputs.solution_file: false, "
            "or free space / choose another --out")


def check_disk(cases: Sequence[tuple[SimulationConfig, str | Path]]) -> float:
    """Refuse (ConfigError: exit 2, nothing written) cases whose files would not fit on the file
    system of their folders; returns the estimate in bytes. One case: the run's files by name."""
    if not cases:
        return 0.0
    need = sum(run_bytes(cfg) for cfg, _ in cases)
    folder = Path(cases[0][1])
    free = free_bytes(folder)
    if need + RESERVE_BYTES <= free:
        return need
    cfg = cases[0][0]
    if len(cases) == 1:
        parts = sorted(run_files(cfg).items(), key=lambda kv: -kv[1])
        what = f"the run would write ~{byte_size(need)} into {folder} (" + ", ".join(
            f"{k} {byte_size(v)}" for k, v in parts) + ")"
    else:
        what = (f"the {len(cases)} cases still to run would write ~{byte_size(need)} into {folder.parent} "
                f"(~{byte_size(need / len(cases))} per case)")
    raise ConfigError([Problem(cfg.file, "outputs.files",
                               f"{what}; its file system has {byte_size(free)} free. To write less: {_advice(cfg)}")])
