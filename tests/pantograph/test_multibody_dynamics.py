"""Dynamics of the multibody pantograph alone (a linear spring stands in for the wire): the
pressure loop after a speed step, and energy conservation of the linkage with dampers off."""
import dataclasses
import time

import exudyn as exu
import numpy as np
import pytest

from pantocat.config.pantograph import load_pantograph
from pantocat.pantograph import build_pantograph
from pantocat.pantograph.cam import static_contact_force
from pantocat.pantograph.linkage import GRAVITY
from tests.conftest import MODELS

from .wire import add_wire_springs, dynamic_settings

MB_FILE = MODELS / "pantographs" / "generic-highspeed-multibody.yaml"
BAR = 1e5
K_WIRE = 5e4


@pytest.fixture(scope="module")
def model():
    return load_pantograph(MB_FILE)


def test_speed_step_pid_reaches_new_setpoint(model):
    # a card that asks 3 bar at rest and 4 bar at 300 km/h: a 33 % step, not a token one
    ctrl = dataclasses.replace(model.control, setpoint_speeds=(0.0, 300 / 3.6), setpoint_pressures=(3 * BAR, 4 * BAR))
    m = dataclasses.replace(model, control=ctrl)
    sc = exu.SystemContainer()
    mbs = sc.AddSystem()
    keep: list = []
    h = build_pantograph(mbs, m, name="p", x0=0.0, speed=0.0, head_height=5.3, keep=keep)
    f0 = h.static_strip_forces
    add_wire_springs(mbs, h, f0, K_WIRE)
    t_step, speed = 0.5, 300 / 3.6
    rec = []

    def pre_step(mbs_, t):
        if t >= t_step and h.controller.speed != speed:
            h.set_speed(mbs_, speed)
        for hook in h.pre_step:
            hook(mbs_, t)
        contact = sum(fs + K_WIRE * (s.height(mbs_)[0] - 5.3) for s, fs in zip(h.strips, f0))
        rec.append((t, h.signals["pressure"](mbs_), h.signals["pressure_setpoint"](mbs_), contact,
                    h.signals["piston_stroke"](mbs_)))
        return True

    mbs.SetPreStepUserFunction(pre_step)
    mbs.Assemble()
    t0 = time.perf_counter()
    mbs.SolveDynamic(dynamic_settings(4.0, 1e-3))
    wall = time.perf_counter() - t0
    t, p, sp, contact, stroke = np.array(rec).T
    assert sp[0] == pytest.approx(3 * BAR) and sp[-1] == pytest.approx(4 * BAR)
    outside = np.nonzero(np.abs(p - 4 * BAR) > 0.02 * 4 * BAR)[0]
    settle = t[outside[-1]] - t_step
    err = abs(p[-1] - 4 * BAR) / (4 * BAR) * 100
    print(f"PID speed step 3 -> 4 bar: within 2 % after {settle:.3f} s, final error {err:.3f} %, "
          f"4 s simulated in {wall:.2f} s")
    assert settle < 2.0
    assert err < 0.5
    # the pressure reaches the strips: the contact force follows the new static balance
    expected = static_contact_force(m, 5.3 - m.roof_height, 4 * BAR) + m.aerodynamic_force(speed)
    assert contact[-1] == pytest.approx(expected, rel=0.03)
    assert contact[0] == pytest.approx(sum(f0), rel=1e-3)
    assert np.ptp(stroke) > 0  # the sensor sees the arm move


def _no_dampers(model):
    s = [dataclasses.replace(sb, suspension=dataclasses.replace(sb.suspension, damping=0.0)) for sb in model.strip_bodies]
    j = [dataclasses.replace(jt, damping=0.0) for jt in model.joints]
    a = dataclasses.replace(model.actuation, damper_raising=0.0, damper_lowering=0.0)
    return dataclasses.replace(model, strip_bodies=tuple(s), joints=tuple(j), actuation=a)


def _energy(mbs, h, m, f0) -> float:
    """Kinetic + gravity + spring-box + bushing + piston (-F s) + wire-spring energy (J)."""
    built, layout = h.built, h.layout
    e = 0.0
    bodies = [(built.body_nodes[b.name], b.mass, b.inertia) for b in m.bodies]
    bodies += [(n, s.mass, s.inertia) for n, s in zip(built.strip_nodes, m.strip_bodies)]
    for node, mass, inertia in bodies:
        v = mbs.GetNodeOutput(node, exu.OutputVariableType.Coordinates_t)
        pos = mbs.GetNodeOutput(node, exu.OutputVariableType.Position)
        e += 0.5 * mass * (v[0] ** 2 + v[1] ** 2) + 0.5 * inertia * v[2] ** 2 + mass * GRAVITY * pos[1]
    for (spring, preload), s in zip(built.suspensions, m.strip_bodies):
        d = mbs.GetObjectOutput(spring, exu.OutputVariableType.Distance) - \
            mbs.GetObjectParameter(spring, "referenceLength")
        assert abs(d) < s.suspension.travel_up   # stays off the stops: the energy below is exact
        e += -preload * d + 0.5 * s.suspension.stiffness * d ** 2
    for bushing, j in zip(built.bushings, [j for j in m.joints if j.type == "bushing"]):
        u = mbs.GetObjectOutput(bushing, exu.OutputVariableType.Displacement)
        e += 0.5 * j.stiffness * (u[0] ** 2 + u[1] ** 2)
    phi = h.signals["lower_arm_rotation"](mbs)
    e -= layout.pressure * m.actuation.piston_area * layout.cam.stroke(phi)
    for s, fs in zip(h.strips, f0):
        q = s.height(mbs)[0] - 5.3
        e += 0.5 * K_WIRE * (q + fs / K_WIRE) ** 2
    return e


@pytest.mark.parametrize("dampers", [False, True])
def test_energy_of_free_vibration(model, dampers):
    m = model if dampers else _no_dampers(model)
    sc = exu.SystemContainer()
    mbs = sc.AddSystem()
    h = build_pantograph(mbs, m, name="p", x0=0.0, speed=0.0, head_height=5.3, keep=[])
    f0 = h.static_strip_forces
    add_wire_springs(mbs, h, f0, K_WIRE)
    mbs.Assemble()
    e_static = _energy(mbs, h, m, f0)
    # kick: both strips downwards at 0.15 m/s, the pressure held (no control hook)
    v = mbs.systemData.GetODE2Coordinates_t(exu.ConfigurationType.Initial)
    for s in h.strips:
        v[mbs.GetNodeODE2Index(s.node) + 1] = -0.15
    mbs.systemData.SetODE2Coordinates_t(v, exu.ConfigurationType.Initial)
    energies = []

    def pre_step(mbs_, t):
        energies.append(_energy(mbs_, h, m, f0))
        return True

    mbs.SetPreStepUserFunction(pre_step)
    mbs.SolveDynamic(dynamic_settings(1.5, 2e-4, spectral_radius=1.0))
    e = np.array(energies) - e_static
    kick = e[0]
    drift = np.max(np.abs(e - kick)) / kick
    print(f"dampers {'on' if dampers else 'off'}: kick {kick * 1e3:.2f} mJ, max energy change {drift * 100:.3f} %, "
          f"final {e[-1] / kick * 100:.1f} %")
    assert kick > 0.02  # 2 x 1.8 kg at 0.15 m/s
    if dampers:
        assert e[-1] < 0.5 * kick      # and the check can see dissipation
    else:
        assert drift < 0.01
