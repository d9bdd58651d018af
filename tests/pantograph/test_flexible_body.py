"""A flexible tube as Exudyn's floating-frame reduced-order body, alone in a system: its undamped
free motion keeps its energy, and its first bending frequency in a time simulation is the reduced
model's. The tube is the validation tube of test_reduced_body.py (aluminium, 1 m, 60 x 4 mm, 10 mm
mesh, interfaces at both ends, 8 modes; one cached build for both modules)."""

import exudyn as exu
import numpy as np
import pytest

# finite-element builds (NGSolve meshes, Craig-Bampton reductions: about a minute each here): the
# extended tier, run by CI beside the README's test command
pytestmark = pytest.mark.extended

from pantocat.config.flexible import FlexibleBody, Material
from pantocat.exudyn_settings import quiet_settings
from pantocat.pantograph import reduced_body
from pantocat.pantograph.flexible_body import add_flexible_body, strain_energy
from pantocat.pantograph.reduced_body import RIGID

TUBE = FlexibleBody("tube", (0.0, 0.0), (1.0, 0.0), 1.0, 0.060, 0.052, Material(70e9, 0.33, 2700.0), 0.01, 8,
                    ("A", "B"), (0.0, 1.0))
# s: 113 steps per period of the first mode (353 Hz); the trapezoidal rule lengthens that period by
# (omega h)^2 / 12 = 0.026 %
STEP = 2.5e-5
DURATION = 1.5    # s
SPECTRAL_RADIUS = 0.98


@pytest.fixture(scope="module")
def model():
    return reduced_body.reduced_model(TUBE)


def first_mode_deformation(m: reduced_body.ReducedModel, amplitude: float) -> tuple[np.ndarray, float]:
    """Modal coordinates (the floating-frame body's columns, ``ReducedModel.frame_columns``) of the
    first free-free bending mode, scaled to ``amplitude`` (m, largest nodal displacement), with its
    rigid part (which the floating frame carries) taken out; and the mode's frequency (Hz)."""
    freqs, vecs = m.eigen()
    k = RIGID      # the first elastic free-free mode: bending (1 m tube)
    v = vecs[:, k] * amplitude / np.abs(m.displacements(vecs[:, k])).max()
    return m.frame_part(v), float(freqs[k])


def _system(m, q0, velocity, angular_velocity):
    sc = exu.SystemContainer()
    mbs = sc.AddSystem()
    items = add_flexible_body(mbs, m, velocity=velocity, angular_velocity=angular_velocity, modal_coordinates=q0)
    sensors = [mbs.AddSensor(exu.itemInterface.SensorNode(nodeNumber=n, storeInternal=True, outputVariableType=o))
               for o in (exu.OutputVariableType.Coordinates, exu.OutputVariableType.Coordinates_t)
               for n in (items.node, items.modal_node)]
    mbs.Assemble()
    return sc, mbs, items, sensors


def energy_of_states(m, states) -> np.ndarray:
    """J: kinetic 1/2 v^T M(q) v with Exudyn's system mass matrix at each state, plus the strain
    energy; evaluated in a second system set to each state (the running solver is left alone)."""
    sc, mbs, items, _ = _system(m, None, (0.0, 0.0, 0.0), (0.0, 0.0, 0.0))
    ss = quiet_settings()
    out = []
    for q, v in states:
        mbs.systemData.SetODE2Coordinates(list(q), configuration=exu.ConfigurationType.Initial)
        mbs.systemData.SetODE2Coordinates_t(list(v), configuration=exu.ConfigurationType.Initial)
        solver = exu.MainSolverStatic()
        solver.InitializeSolver(mbs, ss)
        solver.ComputeMassMatrix(mbs)
        mass = np.asarray(solver.GetSystemMassMatrix())[:len(v), :len(v)]
        solver.FinalizeSolver(mbs, ss)
        out.append(0.5 * v @ mass @ v + strain_energy(mbs, items))
    return np.array(out)


def free_motion(m, q0, *, velocity=(0.0, 0.0, 0.0), angular_velocity=(0.0, 0.0, 0.0), samples=30):
    """Integrate the free body (no gravity, no damping) with generalized-alpha at rho_inf = 0.98: at
    rho_inf = 1 (the trapezoidal rule) the energy of this tumbling tube grew by 27 % at 1.5 s (it was
    within 0.2 % until 1.25 s); 0.98 damps the unresolved interface modes (~10 kHz) per step and
    leaves the first mode alone (its numerical damping ~ (omega h)^3).
    returns the times of every step, ``samples + 1`` states (coordinates, velocities) spread over
    the run, and the modal coordinates at every step."""
    sc, mbs, items, sensors = _system(m, q0, velocity, angular_velocity)
    ss = quiet_settings()
    ss.timeIntegration.endTime = DURATION
    ss.timeIntegration.numberOfSteps = int(round(DURATION / STEP))
    ss.timeIntegration.generalizedAlpha.spectralRadius = SPECTRAL_RADIUS
    ss.solution.sensors.writePeriod = STEP
    mbs.SolveDynamic(ss)
    rigid_q, modal_q, rigid_v, modal_v = (np.asarray(mbs.GetSensorStoredData(s)) for s in sensors)
    rows = np.linspace(0, len(rigid_q) - 1, samples + 1).round().astype(int)
    states = [(np.r_[rigid_q[i, 1:], modal_q[i, 1:]], np.r_[rigid_v[i, 1:], modal_v[i, 1:]]) for i in rows]
    return rigid_q[:, 0], states, modal_q


def zero_crossing_frequency(t: np.ndarray, x: np.ndarray) -> float:
    """Hz, from the interpolated zero crossings of a signal about its mean."""
    y = x - x.mean()
    i = np.flatnonzero(np.sign(y[1:]) != np.sign(y[:-1]))
    tc = t[i] - y[i] * (t[i + 1] - t[i]) / (y[i + 1] - y[i])
    return (len(tc) - 1) / (2.0 * (tc[-1] - tc[0]))


def test_first_bending_frequency_of_a_free_time_simulation_is_the_reduced_models(model):
    q0, f_model = first_mode_deformation(model, amplitude=1e-3)
    _, _, history = free_motion(model, q0, samples=1)
    k = 1 + int(np.argmax(np.abs(q0[RIGID * (model.n_interfaces - 1):]))) + RIGID * (model.n_interfaces - 1)
    f_sim = zero_crossing_frequency(history[:, 0], history[:, k])
    print(f"first free-free bending: reduced model {f_model:.3f} Hz, time simulation {f_sim:.3f} Hz")
    assert f_sim == pytest.approx(f_model, rel=1e-3)


def test_undamped_free_motion_of_a_flexible_tube_keeps_its_energy_within_0p1_percent_over_1p5_s(model):
    q0, _ = first_mode_deformation(model, amplitude=2e-3)
    times, states, _ = free_motion(model, q0, velocity=(0.2, 0.0, 0.1), angular_velocity=(0.0, 1.0, 2.0))
    energy = energy_of_states(model, states)
    drift = np.abs(energy / energy[0] - 1).max()
    print(f"energy {energy[0]:.6g} J, largest drift over {times[-1]:.2f} s: {100 * drift:.4f} %")
    assert energy.min() > 0 and drift < 1e-3
