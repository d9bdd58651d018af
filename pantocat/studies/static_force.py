"""Static contact force against working height: how flat the cam keeps it (Exudyn statics with
the strips held at each height; the hold force is the contact force)."""
from __future__ import annotations

from pathlib import Path

import numpy as np

from ..config.multibody import MultibodyPantograph
from ..config.pantograph import load_pantograph
from ..errors import ConfigError, Problem
from ..pantograph import kind_of
from ..pantograph.linkage import Linkage
from ..pantograph.multibody import plan_layout, solve_static_state, static_states
from ..post.output import save_figure, write_text


def static_force_curve(model: MultibodyPantograph, heights: np.ndarray | None = None,
                       speed: float = 0.0) -> tuple[np.ndarray, np.ndarray]:
    """Total static contact force (N) at strip heights above the roof datum (m, default: 16 over
    the working range) with the pressure at the set-point for ``speed`` (m/s)."""
    if heights is None:
        heights = np.linspace(*model.actuation.working_range, 16)
    heights = np.asarray(heights, float)
    forces = []
    for h in heights:
        layout = plan_layout(model, x0=0.0, speed=speed, head_height=model.roof_height + float(h))
        forces.append(sum(solve_static_state(layout).strip_forces))
    return heights, np.array(forces)


def static_stiffness(model: MultibodyPantograph, head_height: float, speed: float = 0.0, dimensions: int = 2,
                     step: float = 0.02) -> float:
    """Quasi-static stiffness at the strips (N/m): how much the static contact force falls per metre
    the strips rise, at ``head_height`` above the rail (m), from the pantograph's own equilibria
    (flexible bodies deformed) ``step`` above and below; negative where the force rises with height."""
    force = [sum(static_states(plan_layout(model, x0=0.0, speed=speed, head_height=head_height + d,
                                           dimensions=dimensions))[1].strip_forces) for d in (-step, step)]
    return -(force[1] - force[0]) / (2.0 * step)


def flatness(forces: np.ndarray) -> float:
    """Largest deviation from the mean, in % of the mean."""
    mean = float(np.mean(forces))
    return float(np.max(np.abs(forces - mean)) / mean * 100.0)


def write_static_force(model: MultibodyPantograph, out_dir: str | Path, speed: float = 0.0) -> dict:
    """Write ``static-force.csv`` and ``static-force.png`` into ``out_dir``; return a summary."""
    import matplotlib
    matplotlib.use("Agg")
    import matplotlib.pyplot as plt

    out = Path(out_dir)
    h, f = static_force_curve(model, speed=speed)
    rows = ["height_above_roof_m,contact_force_N"] + [f"{a:.4f},{b:.4f}" for a, b in zip(h, f)]
    write_text(out / "static-force.csv", "\n".join(rows) + "\n")
    fig, ax = plt.subplots(figsize=(6, 4))
    ax.plot(h, f, "o-")
    mean = float(np.mean(f))
    ax.axhspan(mean * 0.95, mean * 1.05, color="0.9", label="mean +/- 5 %")
    ax.set_xlabel("strip height above roof datum [m]")
    ax.set_ylabel("static contact force [N]")
    ax.set_title(f"{model.name}: static force, flatness {flatness(f):.2f} %")
    ax.legend()
    fig.tight_layout()
    save_figure(fig, out / "static-force.png", dpi=120)
    save_figure(linkage_figure(model, np.linspace(*model.actuation.working_range, 4)), out / "linkage.png", dpi=120)
    return {"heights_m": h.tolist(), "forces_N": f.tolist(), "mean_N": mean, "flatness_percent": flatness(f),
            "files": [str(out / n) for n in ("static-force.csv", "static-force.png", "linkage.png")]}


def linkage_figure(model: MultibodyPantograph, heights: np.ndarray):
    """Side view of the linkage (kinematic poses) at strip heights above the roof datum (m)."""
    import matplotlib
    matplotlib.use("Agg")
    import matplotlib.pyplot as plt

    link = Linkage(model)
    pts = model.point_map
    fig, ax = plt.subplots(figsize=(7, 5))
    for k, height in enumerate(heights):
        q = link.pose(link.phi_at_height(float(height))).q
        for b in model.bodies:
            seq = [pts[j.point] for j in model.joints if b.name in j.bodies]
            if b.name == model.head_body:
                seq = sorted(seq + [pts[s.base_point] for s in model.strip_bodies], key=lambda p: p[0])
            xy = np.array([link.body_point(q, b.name, p) for p in seq])
            ax.plot(xy[:, 0], xy[:, 1], "-o", ms=2, color=f"C{k}", label=f"{height:.2f} m" if b is model.bodies[0] else None)
        for horn in model.horns:   # lateral: seen end-on from the side
            xy = np.array([link.body_point(q, model.head_body, np.array(p[:2])) for p in horn])
            ax.plot(xy[:, 0], xy[:, 1], "-", color=f"C{k}", lw=2.5, alpha=0.5)
        for s in model.strip_bodies:
            p = link.body_point(q, model.head_body, pts[s.base_point])
            ax.plot([p[0], p[0]], [p[1], p[1] + s.height], "-", color="0.4")
    ax.axhline(0.0, color="k", lw=0.5)
    ax.set_aspect("equal")
    ax.set_xlabel("x along the track [m]")
    ax.set_ylabel("height above roof datum [m]")
    ax.set_title(f"{model.name}: linkage over the working range")
    ax.legend(title="strip height", fontsize=7)
    fig.tight_layout()
    return fig


def static_force_command(pantograph_path: str, out_dir: str, speed: float = 0.0) -> dict:
    """``pantocat static-force PANTOGRAPH.yaml --out DIR`` (multibody models): the curve's files."""
    model = load_pantograph(pantograph_path)
    if not kind_of(model).linkage:  # a linkage study: lumped chains have no working range
        raise ConfigError([Problem(str(pantograph_path), "type",
                                   f"the static force curve needs a multibody model, got {model.type!r}")])
    return write_static_force(model, out_dir, speed=speed)
