"""Dynamic impedance (FRF) of a pantograph at its strips.

The strips (all together) are driven with a harmonic vertical displacement u = U sin(wt) around
the static working point; the force the driver applies and the motions of the knee and upper arm
are recorded. Multibody: time integration in the pantograph's own Exudyn system, a smooth ramp-in,
a settling time, then a least-squares fit of the steady-state harmonic (the fit residual is
reported, so a response that is not harmonic shows). Lumped chains: the analytic linear FRF.

Dynamic stiffness K = F/U (N/m, complex); apparent mass M = F/A = -K/w^2 (kg).
"""
from __future__ import annotations

import math
from dataclasses import dataclass, field
from pathlib import Path
from typing import Callable

import exudyn as exu
import exudyn.itemInterface as eii
import numpy as np

from ..config.pantograph import LumpedPantograph, PantographModel
from ..errors import SolverError
from ..exudyn_settings import quiet_settings
from ..pantograph import build_pantograph, kind_of, own_system_dimensions
from ..pantograph.lumped import chain_matrices
from ..post.output import save_figure, write_text

DEFAULT_FREQUENCIES = np.geomspace(0.5, 20.0, 40)   # Hz
_HIDDEN = {'show': False, 'drawSize': -1.0, 'color': [-1.0] * 4}


@dataclass
class FRFResult:
    name: str
    file: str
    frequencies: np.ndarray                 # Hz
    dynamic_stiffness: np.ndarray           # complex, N/m: force applied to the strips / their displacement
    responses: dict[str, np.ndarray] = field(default_factory=dict)  # complex displacement / strip displacement
    amplitude: float = 0.0                  # m
    fit_residual: np.ndarray | None = None  # rms residual / harmonic amplitude of the force fit

    @property
    def apparent_mass(self) -> np.ndarray:
        w = 2 * np.pi * self.frequencies
        return -self.dynamic_stiffness / w ** 2


# -- lumped: analytic -------------------------------------------------------------------------
def frf_lumped(model: LumpedPantograph, frequencies_hz: np.ndarray | None = None) -> FRFResult:
    """Analytic FRF of a lumped chain with the head displacement imposed (bump stops ignored)."""
    f = np.asarray(DEFAULT_FREQUENCIES if frequencies_hz is None else frequencies_hz, float)
    m, c, k = chain_matrices(model)
    w = 2 * np.pi * f[:, None, None]
    z = k[None] + 1j * w * c[None] - w ** 2 * m[None]      # dynamic stiffness matrix per frequency
    resp = {}
    if len(model.masses) == 1:
        kdyn = z[:, 0, 0]
    else:
        # motion of the other masses per unit head motion, then the force the head needs
        rest = -np.linalg.solve(z[:, 1:, 1:], z[:, 1:, 0][..., None])[..., 0]
        kdyn = z[:, 0, 0] + np.einsum("fj,fj->f", z[:, 0, 1:], rest)
        resp = {x.name: rest[:, j] for j, x in enumerate(model.masses[1:])}
    return FRFResult(model.name, model.file, f, kdyn, resp)


# -- multibody: time integration --------------------------------------------------------------
def _harmonic_fit(t: np.ndarray, y: np.ndarray, w: float) -> tuple[complex, float]:
    """Least-squares y = y0 + a sin(wt) + b cos(wt); returns the phasor a + ib (so that
    y - y0 = Im(phasor e^{iwt})) and the rms residual over the harmonic amplitude."""
    basis = np.column_stack([np.ones_like(t), np.sin(w * t), np.cos(w * t)])
    coef, *_ = np.linalg.lstsq(basis, y, rcond=None)
    amp = math.hypot(coef[1], coef[2])
    res = float(np.sqrt(np.mean((basis @ coef - y) ** 2)) / amp) if amp > 0 else float("inf")
    return complex(coef[1], coef[2]), res


@dataclass
class _Rig:
    """A pantograph on a test rig: its strips driven in displacement from the ground, the driving
    forces and the probe points sensed."""

    mbs: exu.MainSystem
    drives: list[int]
    force_sensors: list[int]
    point_sensors: dict[str, int]
    reset: list
    initial: list
    keep: tuple = ()   # the system container and symbolic functions must outlive the runs


def _point_sensor(mbs: exu.MainSystem, body: int, local: list[float]) -> int:
    """Position sensor at a body's local point; on a flexible (reduced-order) body, which has no
    body-position output, the mesh node nearest the point (its deformation included)."""
    if mbs.GetObject(body)["objectType"] == "FFRFreducedOrder":
        nodes = np.asarray(mbs.GetObjectParameter(body, "referencePositions"), float).reshape(-1, 3)
        node = int(np.argmin(np.linalg.norm(nodes - np.asarray(local, float), axis=1)))
        return mbs.AddSensor(eii.SensorSuperElement(bodyNumber=body, meshNodeNumber=node, storeInternal=True,
                                                    outputVariableType=exu.OutputVariableType.Position,
                                                    writeToFile=False))
    return mbs.AddSensor(eii.SensorBody(bodyNumber=body, localPosition=local, storeInternal=True,
                                        outputVariableType=exu.OutputVariableType.Position, writeToFile=False))


def _build_rig(model: PantographModel, head_height: float, speed: float, displacement) -> _Rig:
    sc = exu.SystemContainer()
    mbs = sc.AddSystem()
    keep: list = []
    handles = build_pantograph(mbs, model, name=model.name, x0=0.0, speed=speed, head_height=head_height, keep=keep,
                               dimensions=own_system_dimensions(model))
    ground = mbs.AddMarker(eii.MarkerNodeCoordinate(
        nodeNumber=mbs.AddNode(eii.NodePointGround(visualization=_HIDDEN)), coordinate=0))
    # one drive per distinct strip coordinate (a lumped head carries all strips on one coordinate)
    driven = {(s.node, s.coordinate): s.marker for s in handles.strips}
    drives = [mbs.AddObject(eii.ObjectConnectorCoordinate(markerNumbers=[ground, mk], visualization=_HIDDEN))
              for mk in driven.values()]
    sensors = [mbs.AddSensor(eii.SensorObject(objectNumber=d, outputVariableType=exu.OutputVariableType.Force,
                                              storeInternal=True, writeToFile=False)) for d in drives]
    point_sensors = {key: _point_sensor(mbs, body, local) for key, (body, local) in handles.probes.items()}
    hooks = list(handles.pre_step)

    def pre_step(mbs_, t):
        u = displacement(t)
        for d in drives:
            mbs_.SetObjectParameter(d, "offset", u)
        for hook in hooks:   # pressure loop and chamber air spring act during the test too
            hook(mbs_, t)
        return True

    mbs.SetPreStepUserFunction(pre_step)
    mbs.Assemble()
    sd = mbs.systemData
    init = [sd.GetODE2Coordinates(exu.ConfigurationType.Initial), sd.GetODE2Coordinates_t(exu.ConfigurationType.Initial),
            sd.GetAECoordinates(exu.ConfigurationType.Initial)]
    return _Rig(mbs, drives, sensors, point_sensors, list(handles.reset), init, (sc, keep))


def _rig_settings(t_end: float, dt: float) -> exu.SimulationSettings:
    ss = quiet_settings()
    ss.solution.sensors.writePeriod = dt
    ss.timeIntegration.endTime = t_end
    ss.timeIntegration.numberOfSteps = int(math.ceil(t_end / dt))
    ss.timeIntegration.generalizedAlpha.spectralRadius = 0.9
    return ss


def _restart(rig: _Rig) -> None:
    """Every frequency starts from the static state, the drives at zero, the controllers as built."""
    sd = rig.mbs.systemData
    sd.SetODE2Coordinates(rig.initial[0], exu.ConfigurationType.Initial)
    sd.SetODE2Coordinates_t(rig.initial[1], exu.ConfigurationType.Initial)
    sd.SetAECoordinates(rig.initial[2], exu.ConfigurationType.Initial)
    for d in rig.drives:
        rig.mbs.SetObjectParameter(d, "offset", 0.0)
    for reset in rig.reset:
        reset(rig.mbs)


def frf_time_domain(model: PantographModel, frequencies_hz: np.ndarray | None = None, *,
                    amplitude: float = 0.002, head_height: float | None = None, speed: float = 0.0,
                    fit_periods: int = 3, steps_per_period: int = 50, max_step: float = 0.0025,
                    settle_time: float = 1.0, progress: Callable[[float], None] | None = None) -> FRFResult:
    """FRF by time integration of any pantograph model, built by its own builder into a private
    Exudyn system, around its static working point, strips driven together. The builder's
    per-step hooks run (a multibody model's pressure loop and chamber air spring act, set-point
    for ``speed``). ``progress(f)`` is called after each frequency ``f`` (Hz)."""
    f_list = np.asarray(DEFAULT_FREQUENCIES if frequencies_hz is None else frequencies_hz, float)
    if head_height is None:
        head_height = kind_of(model).nominal_height(model)
    drive = {"w": 1.0, "ramp": 1.0}

    def displacement(t: float) -> float:
        ramp = 0.5 * (1 - math.cos(math.pi * t / drive["ramp"])) if t < drive["ramp"] else 1.0
        return amplitude * ramp * math.sin(drive["w"] * t)

    rig = _build_rig(model, head_height, speed, displacement)
    kdyn = np.zeros(len(f_list), complex)
    resp = {k: np.zeros(len(f_list), complex) for k in rig.point_sensors}
    residual = np.zeros(len(f_list))
    for i, fi in enumerate(f_list):
        period = 1.0 / fi
        drive["w"] = 2 * np.pi * fi
        drive["ramp"] = max(period, 0.5)
        dt = min(period / steps_per_period, max_step)
        t_fit0 = drive["ramp"] + max(settle_time, period)
        t_end = t_fit0 + fit_periods * period
        _restart(rig)
        try:
            rig.mbs.SolveDynamic(_rig_settings(t_end, dt))
        except exu.SolverError as exc:   # one clear message, not Exudyn's traceback
            raise SolverError(f"{model.file}: the FRF rig's time integration failed at {fi:g} Hz ({exc}), "
                              f"{amplitude * 1e3:g} mm drive; check the model's static state (pantocat modes, "
                              f"static-force) or try fewer modes of its flexible bodies") from None
        data = [rig.mbs.GetSensorStoredData(s) for s in rig.force_sensors]
        t = data[0][:, 0]
        sel = t >= t_fit0 - 1e-12
        # after a dynamic solve the constraint's Force is minus the force it applies to the strip
        force = -sum(d[:, 1] for d in data)
        f_ph, res = _harmonic_fit(t[sel], force[sel], drive["w"])
        u_ph, _ = _harmonic_fit(t[sel], np.array([displacement(x) for x in t[sel]]), drive["w"])
        kdyn[i] = f_ph / u_ph
        residual[i] = res
        for key, s in rig.point_sensors.items():
            d = rig.mbs.GetSensorStoredData(s)
            p_ph, _ = _harmonic_fit(d[sel, 0], d[sel, 2], drive["w"])
            resp[key][i] = p_ph / u_ph
        if progress is not None:
            progress(float(fi))
    return FRFResult(model.name, model.file, f_list, kdyn, resp, amplitude, residual)


@dataclass(frozen=True)
class FRFMethod:
    """How the FRF of a model kind is computed, and whether an equivalent 3-mass chain is worth
    identifying from it (not for a chain that is one already)."""

    compute: object   # (model, frequencies Hz or None, **options) -> FRFResult
    identify: bool


# per pantograph kind (the ``type`` of its file)
def _frf_of_chain(model: LumpedPantograph, frequencies_hz: np.ndarray | None = None, **kwargs) -> FRFResult:
    """Analytic for a plain chain; by time integration when its strips sit on head suspensions
    (a pneumatic one has no linear chain to write down)."""
    if model.head_suspension is not None:
        return frf_time_domain(model, frequencies_hz, **kwargs)
    return frf_lumped(model, frequencies_hz)  # analytic: instantaneous, no progress to show


FRF_METHODS: dict[str, FRFMethod] = {
    "lumped": FRFMethod(_frf_of_chain, identify=False),
    "multibody": FRFMethod(frf_time_domain, identify=True),
}
# a kind without a method of its own: its builder on the time-domain rig (any builder runs there)
TIME_DOMAIN = FRFMethod(frf_time_domain, identify=True)


def register_frf_method(kind: str, method: FRFMethod) -> None:
    """The FRF of pantographs of ``kind`` (``type:``) computed by ``method`` (default: :data:`TIME_DOMAIN`)."""
    FRF_METHODS[kind] = method


def frf_method(model: PantographModel) -> FRFMethod:
    return FRF_METHODS.get(model.type, TIME_DOMAIN)


def frf(model: PantographModel, frequencies_hz: np.ndarray | None = None, **kwargs) -> FRFResult:
    """FRF of any pantograph model: multibody by time integration, lumped analytically
    (:func:`frf_time_domain` also runs a lumped chain, e.g. to check the two against each other)."""
    return frf_method(model).compute(model, frequencies_hz, **kwargs)


# -- files ------------------------------------------------------------------------------------
def write_frf(result: FRFResult, out_dir: str | Path, stem: str = "frf",
              compare: FRFResult | None = None) -> list[Path]:
    """Write ``<stem>.csv`` and ``<stem>.png`` (magnitude and phase of K, apparent mass, responses);
    ``compare`` (e.g. the identified 3-mass model) is drawn dashed on the same axes."""
    import matplotlib
    matplotlib.use("Agg")
    import matplotlib.pyplot as plt

    out = Path(out_dir)
    k = result.dynamic_stiffness
    header = ["frequency_Hz", "K_abs_N_per_m", "K_phase_deg", "K_re_N_per_m", "K_im_N_per_m", "apparent_mass_abs_kg"]
    cols = [result.frequencies, np.abs(k), np.degrees(np.angle(k)), k.real, k.imag, np.abs(result.apparent_mass)]
    for name, r in result.responses.items():
        header += [f"{name}_ratio_abs", f"{name}_phase_deg"]
        cols += [np.abs(r), np.degrees(np.angle(r))]
    if result.fit_residual is not None:
        header.append("force_fit_residual")
        cols.append(result.fit_residual)
    lines = [",".join(header)] + [",".join(f"{v:.6g}" for v in row) for row in zip(*cols)]
    csv = write_text(out / f"{stem}.csv", "\n".join(lines) + "\n")

    fig, axes = plt.subplots(2, 2, figsize=(10, 7))
    ax = axes[0, 0]
    ax.semilogy(result.frequencies, np.abs(k), "o-", ms=3, label=result.name)
    ax.set_ylabel("|K| = |F/U| [N/m]")
    ax2 = axes[1, 0]
    ax2.plot(result.frequencies, np.degrees(np.angle(k)), "o-", ms=3)
    ax2.set_ylabel("phase of K [deg]")
    ax3 = axes[0, 1]
    ax3.semilogy(result.frequencies, np.abs(result.apparent_mass), "o-", ms=3)
    ax3.set_ylabel("apparent mass |F/A| [kg]")
    ax4 = axes[1, 1]
    for name, r in result.responses.items():
        ax4.plot(result.frequencies, np.abs(r), "o-", ms=3, label=name)
    ax4.set_ylabel("|displacement / strip displacement|")
    if compare is not None:
        kc = compare.dynamic_stiffness
        ax.semilogy(compare.frequencies, np.abs(kc), "--", label=compare.name)
        ax2.plot(compare.frequencies, np.degrees(np.angle(kc)), "--")
        ax3.semilogy(compare.frequencies, np.abs(compare.apparent_mass), "--")
    ax.legend(fontsize=7)
    if result.responses:
        ax4.legend(fontsize=7)
    for a in axes.flat:
        a.set_xlabel("frequency [Hz]")
        a.grid(True, which="both", alpha=0.3)
    fig.suptitle(f"{result.name}: dynamic impedance at the strips")
    fig.tight_layout()
    png = save_figure(fig, out / f"{stem}.png", dpi=110)
    return [csv, png]


# the rig's pieces other FRF rigs share (frf_points: a frame point driven instead of the strips)
harmonic_fit = _harmonic_fit
rig_settings = _rig_settings
