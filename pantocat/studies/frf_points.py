"""Dynamic impedance at a named point of a pantograph: the strips, the knee, the upper arm (the three
points of the impedance procedure that identifies an equivalent 3-mass model), or any point of a
multibody file's ``points:``.

Multibody (time domain, the pantograph's own Exudyn system): the strips carry their static contact
force as a constant load (the wire replaced by a force that does not follow them), and the point is
driven vertically by a stiff spring whose far end moves by u = U sin(wt) about the point's static
height. K = F/Y from the force the spring applies and the point's own measured motion Y (not u), so
the spring's compliance does not enter K. The strips (:data:`STRIPS`) are driven together in
displacement as by :func:`pantocat.studies.frf.frf`. Lumped chains: analytic, at a named mass (the
strips: the head, the first mass).

Public API: :func:`frf_at` (model, point name, frequencies) -> ``FRFResult``; :func:`check_point`
refuses an unknown name (``ConfigError`` naming the file and key: exit 2 from the CLI).
"""
from __future__ import annotations

import math
from dataclasses import replace

import exudyn as exu
import exudyn.itemInterface as eii
import numpy as np

from ..config.pantograph import LumpedPantograph, PantographModel
from ..errors import ConfigError, Problem, SolverError
from ..pantograph import build_pantograph, kind_of, own_system_dimensions
from ..pantograph.flexible_body import point_marker
from ..pantograph.lumped import chain_matrices
from ..pantograph.multibody import body_local_point, response_points
from .frf import DEFAULT_FREQUENCIES, FRFResult, harmonic_fit, rig_settings, frf

STRIPS = "strips"
KNOWN = (STRIPS, "knee", "upper_arm")   # the procedure's three points
DRIVE_STIFFNESS = 1.0e8   # N/m: the drive spring; above the points' |K| (the knee: 4e6 N/m at 40 Hz); K does not depend on it


def _bodies_at(model, name: str) -> list[str]:
    """The bodies of a multibody model that a file point belongs to: its joints' (the base left
    out), a flexible body's interface, the head for a strip seat."""
    out = [b for j in model.joints if j.point == name for b in reversed(j.bodies) if b != model.base_name]
    out += [b.name for b in model.bodies if b.flexible is not None and name in b.flexible.interfaces]
    out += [model.head_body for s in model.strip_bodies if s.base_point == name]
    return out


def check_point(model: PantographModel, point: str) -> tuple[str, np.ndarray] | int | None:
    """Where ``point`` is: None for the strips; a lumped chain: the mass index; a multibody model:
    (body, drawing-pose point). An unknown name: ``ConfigError`` naming the file and key."""
    if point == STRIPS:
        return None
    if isinstance(model, LumpedPantograph):
        names = [m.name for m in model.masses]
        if point in names:
            return names.index(point)
        raise ConfigError([Problem(model.file, "masses", f"no FRF point {point!r}: the points are "
                                   f"{STRIPS!r} and the masses {', '.join(names)}")])
    if not kind_of(model).linkage:
        raise ConfigError([Problem(model.file, "type", f"FRF points other than {STRIPS!r} need a multibody "
                                   f"model, got {model.type!r}")])
    known = response_points(model)
    if point in known:
        return known[point]
    bodies = _bodies_at(model, point) if point in model.point_map else []
    if not bodies:
        listed = ", ".join(list(KNOWN) + [n for n in model.point_map if _bodies_at(model, n)])
        raise ConfigError([Problem(model.file, "points", f"no FRF point {point!r} on a body of this pantograph: "
                                   f"the points are {listed}")])
    return bodies[0], np.asarray(model.point_map[point], float)


def frf_at(model: PantographModel, point: str = STRIPS, frequencies_hz: np.ndarray | None = None,
           **kwargs) -> FRFResult:
    """The driving-point FRF (dynamic stiffness K = F/Y, N/m) at a named point over ``frequencies_hz``
    (Hz, default 0.5-20 Hz): :data:`STRIPS` (all strips together), ``knee``, ``upper_arm`` or a point
    of the file's ``points:``; a lumped chain: a mass by name. ``kwargs``: the time-domain rig's
    options (:func:`pantocat.studies.frf.frf_time_domain`; ``drive_stiffness`` for a point)."""
    where = check_point(model, point)
    f = np.asarray(DEFAULT_FREQUENCIES if frequencies_hz is None else frequencies_hz, float)
    if where is None:
        return replace(frf(model, f, **{k: v for k, v in kwargs.items() if k != "drive_stiffness"}), point=STRIPS)
    if isinstance(where, int):
        return _lumped_at(model, where, f, point)
    return _multibody_at(model, point, where, f, **kwargs)


def _lumped_at(model: LumpedPantograph, index: int, f: np.ndarray, point: str) -> FRFResult:
    """Analytic driving-point stiffness at mass ``index``: 1 / (Z^-1)_jj, Z = K + iwC - w^2 M."""
    m, c, k = chain_matrices(model)
    w = 2 * np.pi * f[:, None, None]
    z = k[None] + 1j * w * c[None] - w ** 2 * m[None]
    return FRFResult(model.name, model.file, f, 1.0 / np.linalg.inv(z)[:, index, index], point=point)


def _drive_marker(mbs, h, model, body: str, p_draw: np.ndarray) -> int:
    """The body's own marker at the point, as its joints have (a flexible body's interface: its rigid
    ring); a flexible body between its interfaces: a patch of mesh nodes (``point_marker``)."""
    flex = model.body(body).flexible
    if flex is None or any(np.linalg.norm(model.point_map[i] - p_draw) <= flex.interface_tolerance
                           for i in flex.interfaces):
        return h.built.markers[body](p_draw, False)
    return point_marker(mbs, h.built.bodies[body], np.asarray(body_local_point(model.body(body), p_draw)))


def _point_rig(model, body: str, p_draw: np.ndarray, head_height: float, speed: float):
    """The pantograph, its strips under their static contact force, a drive spring at the point."""
    sc = exu.SystemContainer()
    mbs = sc.AddSystem()
    keep: list = []
    h = build_pantograph(mbs, model, name=model.name, x0=0.0, speed=speed, head_height=head_height, keep=keep,
                         dimensions=own_system_dimensions(model))
    for s, force in zip(h.strips, h.static_strip_forces):
        mbs.AddLoad(eii.LoadCoordinate(markerNumber=s.marker, load=-force))   # the wire's static share, pushing down
    marker = _drive_marker(mbs, h, model, body, p_draw)
    ground = mbs.AddMarker(eii.MarkerBodyPosition(bodyNumber=mbs.AddObject(eii.ObjectGround()), localPosition=[0.0] * 3))
    spring = mbs.AddObject(eii.ObjectConnectorCartesianSpringDamper(markerNumbers=[ground, marker], stiffness=[0.0] * 3,
                                                                    damping=[0.0] * 3, offset=[0.0] * 3))
    sensor = mbs.AddSensor(eii.SensorMarker(markerNumber=marker, outputVariableType=exu.OutputVariableType.Position,
                                            storeInternal=True, writeToFile=False))
    return mbs, h, spring, sensor, marker, (sc, keep)


def _multibody_at(model, point: str, where: tuple[str, np.ndarray], f_list: np.ndarray, *, amplitude: float = 0.002,
                  head_height: float | None = None, speed: float = 0.0, fit_periods: int = 3,
                  steps_per_period: int = 50, max_step: float = 0.0025, settle_time: float = 1.0,
                  drive_stiffness: float = DRIVE_STIFFNESS, progress=None) -> FRFResult:
    """The time-domain rig at a point (the ramp, settling and fit of ``frf.frf_time_domain``)."""
    if head_height is None:
        head_height = kind_of(model).nominal_height(model)
    mbs, h, spring, sensor, marker, keep = _point_rig(model, *where, head_height, speed)
    drive = {"w": 1.0, "ramp": 1.0, "y0": 0.0}

    def u(t: float) -> float:
        ramp = 0.5 * (1 - math.cos(math.pi * t / drive["ramp"])) if t < drive["ramp"] else 1.0
        return amplitude * ramp * math.sin(drive["w"] * t)

    hooks = list(h.pre_step)

    def pre_step(mbs_, t):
        mbs_.SetObjectParameter(spring, "offset", [0.0, drive["y0"] + u(t), 0.0])
        for hook in hooks:
            hook(mbs_, t)
        return True

    mbs.SetPreStepUserFunction(pre_step)
    mbs.Assemble()
    drive["y0"] = float(mbs.GetMarkerOutput(marker, exu.OutputVariableType.Position, exu.ConfigurationType.Initial)[1])
    mbs.SetObjectParameter(spring, "stiffness", [0.0, drive_stiffness, 0.0])
    sd = mbs.systemData
    start = (sd.GetODE2Coordinates(exu.ConfigurationType.Initial), sd.GetODE2Coordinates_t(exu.ConfigurationType.Initial))
    kdyn, residual = np.zeros(len(f_list), complex), np.zeros(len(f_list))
    for i, fi in enumerate(f_list):
        period = 1.0 / fi
        drive["w"], drive["ramp"] = 2 * np.pi * fi, max(period, 0.5)
        t_fit0 = drive["ramp"] + max(settle_time, period)
        sd.SetODE2Coordinates(start[0], exu.ConfigurationType.Initial)
        sd.SetODE2Coordinates_t(start[1], exu.ConfigurationType.Initial)
        mbs.SetObjectParameter(spring, "offset", [0.0, drive["y0"], 0.0])   # the start's accelerations see no drive
        for reset in h.reset:
            reset(mbs)
        try:
            mbs.SolveDynamic(rig_settings(t_fit0 + fit_periods * period, min(period / steps_per_period, max_step)))
        except exu.SolverError as exc:
            raise SolverError(f"{model.file}: the FRF rig at point {point!r} failed at {fi:g} Hz ({exc})") from None
        data = mbs.GetSensorStoredData(sensor)
        t, y = data[:, 0], data[:, 2] - drive["y0"]
        sel = t >= t_fit0 - 1e-12
        force = -drive_stiffness * (y - np.array([u(x) for x in t]))   # what the spring applies to the point, up +
        f_ph, residual[i] = harmonic_fit(t[sel], force[sel], drive["w"])
        y_ph, _ = harmonic_fit(t[sel], y[sel], drive["w"])
        kdyn[i] = f_ph / y_ph
        if progress is not None:
            progress(float(fi))
    return FRFResult(model.name, model.file, f_list, kdyn, {}, amplitude, residual, point=point)
