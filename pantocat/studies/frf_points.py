"""Dynamic impedance of a pantograph at a named point of its frame (the knee, the upper arm), by
imposed displacement there: the point is driven vertically, u = U sin(wt) around the static
working point, the strips free; K = F/Y, the force on the frame over the point's own vertical
motion (complex, N/m).

The drive is a stiff vertical spring (``drive_stiffness``) from a ground point moved by u(t) to the
body point: F = k (u - y) acts on the frame, so K = k (U - Y) / Y from the two displacement phasors
alone, whatever k is (a linear system; k only sets how closely y follows u). A constraint would
hold the point exactly, but Exudyn's coordinate constraint needs a coordinate, and a frame point
is none. The strips' drive (``frf.frf``) is the third point.

The points are the pantograph builder's probes (``PantographHandles.probes``: the knee joint and
the upper arm's centre of mass of a multibody file); on a flexible body the mesh node nearest the
point, its deformation included.
"""
from __future__ import annotations

import math
from typing import Callable

import exudyn as exu
import exudyn.itemInterface as eii
import numpy as np

from ..config.pantograph import PantographModel
from ..errors import SolverError
from ..pantograph import build_pantograph, kind_of, own_system_dimensions
from .frf import DEFAULT_FREQUENCIES, FRFResult, harmonic_fit, rig_settings

_HIDDEN = {'show': False, 'drawSize': -1.0, 'color': [-1.0] * 4}
STRIPS = "strips"   # the third point: the strips driven together (frf.frf)


def _body_marker(mbs: exu.MainSystem, body: int, local: list[float]) -> int:
    """A position marker at a body's local point; on a reduced-order body its nearest mesh node."""
    if mbs.GetObject(body)["objectType"] == "FFRFreducedOrder":
        nodes = np.asarray(mbs.GetObjectParameter(body, "referencePositions"), float).reshape(-1, 3)
        node = int(np.argmin(np.linalg.norm(nodes - np.asarray(local, float), axis=1)))
        return mbs.AddMarker(eii.MarkerSuperElementPosition(bodyNumber=body, meshNodeNumbers=[node],
                                                            weightingFactors=[1.0]))
    return mbs.AddMarker(eii.MarkerBodyPosition(bodyNumber=body, localPosition=list(local)))


class _PointRig:
    """The pantograph in its own system, one frame point on a vertical drive spring to a moving ground."""

    def __init__(self, model: PantographModel, point: str, head_height: float, speed: float, stiffness: float):
        self.sc = exu.SystemContainer()
        mbs = self.mbs = self.sc.AddSystem()
        self.keep: list = []
        handles = build_pantograph(mbs, model, name=model.name, x0=0.0, speed=speed, head_height=head_height,
                                   keep=self.keep, dimensions=own_system_dimensions(model))
        body, local = handles.probes[point]
        self.point = _body_marker(mbs, body, local)
        ground = mbs.AddObject(eii.ObjectGround())
        self.anchor = mbs.AddMarker(eii.MarkerBodyPosition(bodyNumber=ground, localPosition=[0.0, 0.0, 0.0]))
        self.spring = mbs.AddObject(eii.ObjectConnectorCartesianSpringDamper(
            markerNumbers=[self.anchor, self.point], stiffness=[0.0, stiffness, 0.0], damping=[0.0, 0.0, 0.0]))
        self.sensor = mbs.AddSensor(eii.SensorMarker(markerNumber=self.point, storeInternal=True, writeToFile=False,
                                                     outputVariableType=exu.OutputVariableType.Position))
        self.hooks, self.resets = list(handles.pre_step), list(handles.reset)
        self.u: Callable[[float], float] = lambda t: 0.0
        mbs.SetPreStepUserFunction(self._pre_step)
        mbs.Assemble()
        # the ground point where the frame point sits in the built (static) pose
        self.y0 = float(mbs.GetMarkerOutput(self.point, exu.OutputVariableType.Position)[1])
        mbs.SetMarkerParameter(self.anchor, "localPosition",
                               list(mbs.GetMarkerOutput(self.point, exu.OutputVariableType.Position)))
        sd = mbs.systemData
        self.initial = [sd.GetODE2Coordinates(exu.ConfigurationType.Initial),
                        sd.GetODE2Coordinates_t(exu.ConfigurationType.Initial),
                        sd.GetAECoordinates(exu.ConfigurationType.Initial)]

    def _pre_step(self, mbs_: exu.MainSystem, t: float) -> bool:
        mbs_.SetObjectParameter(self.spring, "offset", [0.0, self.u(t), 0.0])
        for hook in self.hooks:   # pressure loop and chamber air spring act during the test too
            hook(mbs_, t)
        return True

    def restart(self) -> None:
        sd = self.mbs.systemData
        sd.SetODE2Coordinates(self.initial[0], exu.ConfigurationType.Initial)
        sd.SetODE2Coordinates_t(self.initial[1], exu.ConfigurationType.Initial)
        sd.SetAECoordinates(self.initial[2], exu.ConfigurationType.Initial)
        self.mbs.SetObjectParameter(self.spring, "offset", [0.0, 0.0, 0.0])
        for reset in self.resets:
            reset(self.mbs)


def frf_at_point(model: PantographModel, point: str, frequencies_hz: np.ndarray | None = None, *,
                 amplitude: float = 0.002, drive_stiffness: float = 2e6, settle_time: float = 1.0,
                 fit_periods: int = 3, steps_per_period: int = 50, max_step: float = 0.0025,
                 progress: Callable[[float], None] | None = None) -> FRFResult:
    """FRF by imposed vertical displacement at the probe ``point`` of ``model`` (a key of its
    builder's ``probes``: ``knee``, ``upper_arm``), by time integration, strips free.
    ``responses['drive_ratio']``: Y/U, how closely the point followed the drive."""
    f_list = np.asarray(DEFAULT_FREQUENCIES if frequencies_hz is None else frequencies_hz, float)
    rig = _PointRig(model, point, kind_of(model).nominal_height(model), 0.0, drive_stiffness)
    drive = {"w": 1.0, "ramp": 1.0}

    def u(t: float) -> float:
        ramp = 0.5 * (1 - math.cos(math.pi * t / drive["ramp"])) if t < drive["ramp"] else 1.0
        return amplitude * ramp * math.sin(drive["w"] * t)

    rig.u = u
    kdyn = np.zeros(len(f_list), complex)
    ratio = np.zeros(len(f_list), complex)
    residual = np.zeros(len(f_list))
    for i, fi in enumerate(f_list):
        period = 1.0 / fi
        drive["w"], drive["ramp"] = 2 * np.pi * fi, max(period, 0.5)
        t_fit0 = drive["ramp"] + max(settle_time, period)
        rig.restart()
        try:
            rig.mbs.SolveDynamic(rig_settings(t_fit0 + fit_periods * period, min(period / steps_per_period, max_step)))
        except exu.SolverError as exc:   # one clear message, not Exudyn's traceback
            raise SolverError(f"{model.file}: the FRF rig at the {point} failed at {fi:g} Hz ({exc})") from None
        d = rig.mbs.GetSensorStoredData(rig.sensor)
        sel = d[:, 0] >= t_fit0 - 1e-12
        y_ph, res = harmonic_fit(d[sel, 0], d[sel, 2] - rig.y0, drive["w"])
        u_ph, _ = harmonic_fit(d[sel, 0], np.array([u(x) for x in d[sel, 0]]), drive["w"])
        kdyn[i] = drive_stiffness * (u_ph - y_ph) / y_ph
        ratio[i], residual[i] = y_ph / u_ph, res
        if progress is not None:
            progress(float(fi))
    return FRFResult(f"{model.name} at the {point}", model.file, f_list, kdyn, {"drive_ratio": ratio},
                     amplitude, residual)
