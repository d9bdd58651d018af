"""``pantocat modes PANTOGRAPH.yaml --out DIR``: the reduced models of a pantograph's flexible bodies.

Per flexible body: its reduced (Craig-Bampton) model's frequencies free-free (the six rigid-body
modes left out) and with all its interfaces held, the bending frequencies among them, its mass, its
mesh and how long the model took (built, or read from the cache). The pantograph's own modes at its
nominal working height: the assembled 3D linkage (flexible bodies, joints, strips free on their
head suspensions, pressure at its standstill set-point) in its static start, linearised by Exudyn
(``mbs.ComputeODE2Eigenvalues``: mass and stiffness projected into the null space of the joints'
constraint Jacobian), beside the same linkage with every flexible body rigid (its rigid twin).
Files: ``modes.json`` (written atomically) and ``mode_shapes.png`` (the first free-free mode shapes
of each body: the centre line's lateral displacement, sampled from the mesh nodes).
"""
from __future__ import annotations

import sys
import time
from pathlib import Path
from typing import Callable

import numpy as np

from ..config.flexible import FlexibleBody
from ..config.multibody import MultibodyPantograph
from ..config.pantograph import load_pantograph
from ..errors import ConfigError, Problem
from ..exudyn_settings import quiet_settings
from ..pantograph import build_pantograph, kind_of
from ..pantograph.build_cost import check_bodies
from ..pantograph.flexible_body import rigid_twin
from ..pantograph.reduced_body import RIGID, ReducedModel, reduced_model
from ..post.output import save_figure, write_json
from ..machine import available_memory_MiB

SHOWN_MODES = 10       # frequencies listed per body and case
PLOTTED_MODES = 3      # distinct mode shapes drawn per body (a round tube's two planes drawn once)
PANTOGRAPH_MODES = 12   # frequencies listed for the assembled pantograph


def _check_model(model, path: str) -> MultibodyPantograph:
    if not kind_of(model).linkage:
        raise ConfigError([Problem(path, "type", f"modes need a multibody model with flexible bodies, got {model.type!r}")])
    if not any(b.flexible is not None for b in model.bodies):
        raise ConfigError([Problem(path, "bodies", "no body is 'kind: flexible': there is no reduced model to compute")])
    return model


def body_summary(name: str, flex: FlexibleBody, m: ReducedModel, wall_s: float) -> dict:
    free = m.frequencies()[RIGID:RIGID + SHOWN_MODES]
    held_all = tuple(range(m.n_interfaces))
    return {
        "name": name, "shape": flex.shape, "length_m": flex.length, "outer_diameter_mm": 1e3 * flex.outer_diameter,
        "inner_diameter_mm": 1e3 * flex.inner_diameter, "mesh_size_mm": 1e3 * flex.mesh_size,
        "interfaces": list(flex.interfaces), "interface_positions_m": list(flex.interface_positions),
        "eigenmodes": flex.modes, "reduced_coordinates": int(m.basis.shape[1]),
        "tetrahedra": m.tets, "nodes": int(len(m.nodes)),
        "mass_kg": m.total_mass, "mass_geometry_kg": flex.mass,
        "free_free_Hz": free.tolist(), "interfaces_held_Hz": m.frequencies(held_all)[:SHOWN_MODES].tolist(),
        "free_free_bending_Hz": m.bending_frequencies((), count=3),
        "interfaces_held_bending_Hz": m.bending_frequencies(held_all, count=3),
        "from_cache": m.from_cache, "build_time_s": m.build_time_s, "wall_time_s": wall_s, "cache_key": m.key,
    }


def linkage_frequencies(model: MultibodyPantograph, head_height: float | None = None) -> list[float]:
    """Hz: the first undamped modes of the assembled 3D pantograph about its static start (strips
    free), ascending, the near-zero ones (below 0.01 Hz) left out."""
    import exudyn as exu

    height = kind_of(model).nominal_height(model) if head_height is None else head_height
    sc = exu.SystemContainer()
    mbs = sc.AddSystem()
    build_pantograph(mbs, model, name=model.name, x0=0.0, speed=0.0, head_height=height, keep=[], dimensions=3)
    mbs.Assemble()
    freqs, _ = mbs.ComputeODE2Eigenvalues(quiet_settings(), convert2Frequencies=True)
    freqs = np.sort(np.asarray(freqs, float))
    return [float(f) for f in freqs[freqs > 0.01][:PANTOGRAPH_MODES]]


def pantograph_modes(model: MultibodyPantograph) -> dict:
    """The assembled pantograph's frequencies, flexible and as its rigid twin, at the working height."""
    t0 = time.perf_counter()
    flexible = linkage_frequencies(model)
    rigid = linkage_frequencies(rigid_twin(model))
    return {"available": True, "working_height_m": kind_of(model).nominal_height(model),
            "flexible_Hz": flexible, "rigid_twin_Hz": rigid, "wall_time_s": time.perf_counter() - t0,
            "method": "3D linkage in its static start, strips free, Exudyn ComputeODE2Eigenvalues "
                      "(constraint null-space projection)"}


def mode_shapes_figure(models: list[tuple[str, ReducedModel]]):
    """The first free-free mode shapes of each body: centre-line lateral displacement against x."""
    import matplotlib.pyplot as plt

    fig, axes = plt.subplots(len(models), 1, figsize=(7.5, 2.6 * len(models)), squeeze=False)
    for ax, (name, m) in zip(axes[:, 0], models):
        freqs, vecs = m.eigen()
        drawn: list[float] = []
        for k in range(RIGID, len(freqs)):
            if len(drawn) == PLOTTED_MODES:
                break
            if drawn and freqs[k] < drawn[-1] * 1.01:
                continue
            x, line = m.centre_line(vecs[:, k])
            plane = 1 if np.abs(line[:, 1]).max() >= np.abs(line[:, 2]).max() else 2
            scale = np.abs(line).max() or 1.0
            ax.plot(x, line[:, plane] / scale, label=f"{freqs[k]:.1f} Hz ({'yz'[plane - 1]})")
            drawn.append(float(freqs[k]))
        ax.set_title(f"{name}: first free-free modes (centre line, lateral, normalised)", fontsize=9)
        ax.set_xlabel("x along the body [m]")
        ax.legend(fontsize=7, loc="upper right")
        ax.grid(alpha=0.3)
    fig.tight_layout()
    return fig


def modes_command(pantograph_path: str, out_dir: str,
                  progress: Callable[[str], None] | None = None, force: bool = False) -> dict:
    """Reduced models of every flexible body (built once, then cached), ``modes.json`` and the figure.
    ``force``: build meshes the cost estimate refuses (``pantograph.build_cost``)."""
    model = _check_model(load_pantograph(pantograph_path), str(pantograph_path))
    if not force:
        check_bodies(model, available_memory_MiB())
    say = progress or (lambda text: print(text, file=sys.stderr, flush=True))
    bodies, built = [], []
    for b in model.bodies:
        if b.flexible is None:
            continue
        say(f"{b.name}: reduced model (from the cache, or a first build: a minute or more) ...")
        t0 = time.perf_counter()
        m = reduced_model(b.flexible)
        bodies.append(body_summary(b.name, b.flexible, m, time.perf_counter() - t0))
        built.append((b.name, m))
    say("the assembled pantograph's modes at its working height (3D linkage, linearised) ...")
    out = Path(out_dir)
    summary = {"pantograph": model.name, "file": str(pantograph_path), "bodies": bodies,
               "pantograph_modes": pantograph_modes(model),
               "files": [str(out / "modes.json"), str(out / "mode_shapes.png")]}
    save_figure(mode_shapes_figure(built), out / "mode_shapes.png")
    write_json(out / "modes.json", summary)
    return summary
