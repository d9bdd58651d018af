"""The static figures of docs/defects.md: each defect's static effect on the EN 50318 line against
its closed form or linear prediction (the same comparisons as tests/catenary/test_defects.py).

    python docs/scripts/defect_statics.py
"""
from dataclasses import replace

import numpy as np
from scipy.sparse.linalg import spsolve

from pantocat.catenary.defects import dropper_index
from pantocat.catenary.linear_line import linear_line
from pantocat.catenary.statics import find_static_equilibrium
from pantocat.config.catenary import Defect
from pantocat.config.registry import resolve
from pantocat.config.catenary import load_catenary


def height(sol, x, dy=None):
    return float(np.interp(x, sol.geometry.node_x, sol.wire_dy() if dy is None else dy))


def main() -> None:
    line = load_catenary(resolve("en50318-2002", "catenary"))
    design = find_static_equilibrium(line)
    solve = lambda d: find_static_equilibrium(replace(line, defects=(d,)))
    x, m = 313.75, 5.0
    e = design.uplift_under_force(x, 100.0) / 100.0
    sol = solve(Defect("point_mass", position=x, mass=m))
    got, want = height(sol, x) - height(sol, x, sol.healthy_cw_dy), -m * line.gravity * e
    print(f"point mass {m:g} kg at {x} m: {got * 1e3:+.2f} mm, m g e = {want * 1e3:+.2f} mm ({got / want - 1:+.2%})")

    i, lin = dropper_index(line, 6, 5), linear_line(design)
    y, node = design.handles.contact_wire.cable.Y, design.geometry.dropper_nodes[i]
    cw, mw = lin.dofs("contact_wire", node, y), lin.dofs("messenger_wire", node, y)
    pair = np.zeros(lin.size)
    pair[cw], pair[mw] = 1.0, -1.0
    share = design.form.dropper_stiffness[i] * spsolve(lin.stiffness.tocsc(), pair)[cw]
    xd, delta = design.geometry.dropper_x[i], 0.02
    sol = solve(Defect("dropper_length", span=6, dropper=5, error=-delta))
    got = height(sol, xd) - height(sol, xd, sol.healthy_cw_dy)
    print(f"dropper at {xd:g} m shortened {delta * 1e3:g} mm: rises {got * 1e3:.2f} mm, "
          f"linear share {share:.3f} x Δ = {share * delta * 1e3:.2f} mm ({got / (share * delta) - 1:+.2%})")

    sol = solve(Defect("dropper_missing", span=6, dropper=5))
    xs = design.geometry.dropper_x[i - 1:i + 2]
    yl, ym, yr = (height(sol, v) for v in xs)
    l1, l2 = np.diff(xs)
    cwm, g = line.contact_wire, line.gravity
    clamp = (line.droppers.clamp_mass_contact_wire + design.form.dropper_mass[i] / 2) * g
    want = cwm.mass_per_length * g * l1 * l2 / (2 * cwm.tension) + clamp * l1 * l2 / (cwm.tension * (l1 + l2))
    got = yl + (yr - yl) * l1 / (l1 + l2) - ym
    print(f"dropper at {xd:g} m missing: sag below the neighbours' chord {got * 1e3:.2f} mm, "
          f"string over {l1 + l2:g} m {want * 1e3:.2f} mm ({got / want - 1:+.2%})")


if __name__ == "__main__":
    main()
