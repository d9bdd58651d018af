"""The extension points keep their promise (docs/architecture.md, "How to add ..."): a pantograph
kind and a solver defined here, outside the package, registered through the public functions
only, run through ``pantocat run`` and ``pantocat sweep`` without any module of pantocat edited.

The toy kind ("pogo") is one mass on a spring to the roof with a constant uplift and an
aerodynamic force a v^2; the toy solver ("quasi_static") holds every strip at the static start
with the force balance as its contact force. The figures checked are the force balance, which
both must honour: the toy solver exactly, the toy kind on the real (monolithic) solver within the
short-stretch tolerance of tests/studies/test_study_files.py."""
from __future__ import annotations

import json
from dataclasses import dataclass, field

import exudyn.itemInterface as eii
import numpy as np
import pytest
import yaml

from pantocat.cli import main
from pantocat.config.fields import Provenance, Reader
from pantocat.config.pantograph import PANTOGRAPH_READERS
from pantocat.config.pantograph_base import StripModel, read_strips
from pantocat.config.solvers import SOLVERS, SolverCost, SolverSpec
from pantocat.pantograph import KINDS, PantographHandles, PantographKind, StripHandles, register_kind
from pantocat.solver.registry import register_solver
from pantocat.solver.result import StripSeries
from pantocat.solver.start import static_start
from pantocat.studies.optimise import best_pantograph_yaml, load_optimisation
from tests.conftest import MODELS

AERO = 0.002  # N/(m/s)^2 of the toy's head


@dataclass(frozen=True)
class Pogo:
    """The toy kind's record (satisfies PantographModel)."""

    name: str
    file: str
    mass: float
    stiffness: float
    static_uplift: float
    aero_v2: float
    strips: tuple[StripModel, ...]
    type: str = "pogo"
    strips_key = "strips"
    horn_profile = None
    provenance: dict[str, Provenance] = field(default_factory=dict)

    def aerodynamic_force(self, speed: float) -> float:
        return self.aero_v2 * speed ** 2

    def parts_3d_only(self) -> tuple[str, ...]:
        return ()


def read_pogo(data: dict, file: str) -> Pogo:
    r = Reader(file, data)
    r.choice("type", ("pogo",))
    pogo = Pogo(r.string("name"), file, r.parameter("mass", "kg", positive=True),
                r.parameter("stiffness", "N/m", positive=True), r.parameter("static_uplift", "N", positive=True),
                r.parameter("v2_coefficient", "N*s**2/m**2", default=0.0), read_strips(r, "head"))
    r.finish()
    r.raise_if_problems()
    return pogo


class PogoKind:
    linkage = False
    draws_own_head = False

    def build(self, mbs, model: Pogo, *, name, x0, speed, head_height, keep, rail_level=0.0, dimensions=2):
        """One mass on a vertical coordinate, its spring pre-stressed by the mean force."""
        mean = self.mean_contact_force(model, speed)
        ground = mbs.AddMarker(eii.MarkerNodeCoordinate(nodeNumber=mbs.AddNode(eii.NodePointGround()), coordinate=0))
        node = mbs.AddNode(eii.NodeGenericODE2(referenceCoordinates=[0.0], initialCoordinates=[0.0],
                                               initialCoordinates_t=[0.0], numberOfODE2Coordinates=1))
        mbs.AddObject(eii.ObjectMass1D(nodeNumber=node, mass=model.mass, referencePosition=[x0, head_height, 0.0],
                                       referenceRotation=[[0, -1, 0], [1, 0, 0], [0, 0, 1]]))
        marker = mbs.AddMarker(eii.MarkerNodeCoordinate(nodeNumber=node, coordinate=0))
        mbs.AddObject(eii.ObjectConnectorCoordinateSpringDamper(markerNumbers=[ground, marker],
                                                                stiffness=model.stiffness, damping=50.0))
        # the spring's pull at zero stroke balanced against the contact force: uplift + aero = mean
        mbs.AddLoad(eii.LoadCoordinate(markerNumber=marker, load=mean))
        strips = [StripHandles(s.name, s.x_offset, node, 0, marker, head_height) for s in model.strips]
        return PantographHandles(name, x0, strips, mean, [node])

    def mean_contact_force(self, model: Pogo, speed: float) -> float:
        return model.static_uplift + model.aerodynamic_force(speed)

    def nominal_height(self, model: Pogo) -> float:
        return 5.5

    def own_system_dimensions(self, model: Pogo) -> int:
        return 2

    def head_suspensions(self, model: Pogo) -> tuple:
        return ()

    def summary(self, model: Pogo) -> list[str]:
        return [f"one mass of {model.mass:g} kg on a spring of {model.stiffness:g} N/m"]

    def file_keys(self, model: Pogo, fields: list[str]) -> list[str]:
        # the record's aero_v2 is the file's v2_coefficient, the rest as named
        return ["v2_coefficient"] if fields == ["aero_v2"] else fields


class QuasiStatic:
    """A solver that does not step: the static start, held, with the force balance on each strip."""

    def run(self, cfg, scaffold, static):
        from pantocat.pantograph import mean_contact_force

        start = static_start(cfg, static)
        time = np.arange(0.0, cfg.duration, cfg.solver.time_step)
        strips = [StripSeries(p.name, s.name, s.x_offset,
                              np.full(len(time), mean_contact_force(p.model, cfg.speed) / len(p.model.strips)),
                              np.full(len(time), head))
                  for p, head in zip(cfg.pantographs, start.head_heights) for s in p.model.strips]
        for step in range(len(time)):
            scaffold.report(step, time[step])
        return scaffold.result(time=time, strips=strips, support_uplift=np.zeros((len(time), len(cfg.catenary.support_x))),
                               wall_time={"static": start.wall_time, "build": 0.0, "dynamics": 0.0}, steps=len(time),
                               newton_iterations=len(time))


@pytest.fixture(scope="module")
def registered():
    """The toy kind and solver registered as a user would; the registries as they were afterwards
    (the other tests of this worker see the shipped kinds and solvers only)."""
    saved = [(d, dict(d)) for d in (KINDS, PANTOGRAPH_READERS, SOLVERS)]
    assert isinstance(PogoKind(), PantographKind)
    register_kind("pogo", PogoKind(), read_pogo)
    # a solver states what a run costs, so the estimate before a run knows it
    cost = SolverCost(coordinates_per_node={2: 2}, base_MiB=150.0, bytes_per_coordinate=5e3, s_per_coordinate_step=1e-7)
    register_solver(SolverSpec("quasi_static", "", "the static start held: a toy", cost, friction=False,
                               solution_file=False), planar=QuasiStatic())
    yield
    for registry, before in saved:
        registry.clear()
        registry.update(before)


def _files(tmp_path, mode: str):
    pogo = {"name": "pogo", "type": "pogo",
            "mass": {"value": "8 kg", "provenance": "assumed", "source": "a toy"},
            "stiffness": {"value": "5000 N/m", "provenance": "assumed", "source": "a toy"},
            "static_uplift": {"value": "70 N", "provenance": "assumed", "source": "a toy"},
            "v2_coefficient": {"value": f"{AERO} N*s**2/m**2", "provenance": "assumed", "source": "a toy"},
            "strips": [{"name": "head"}]}
    (tmp_path / "pogo.yaml").write_text(yaml.safe_dump(pogo))
    sim = {"name": "toy", "catenary": str(MODELS / "catenaries" / "tram-trolley-30m.yaml"),
           "pantographs": [{"name": "p", "model": str(tmp_path / "pogo.yaml"), "start": "40 m"}], "speed": "60 km/h",
           "distance": "8 m", "analysis": {"section": ["41 m", "47 m"]}, "outputs": {"solution_file": False},
           "solver": {"mode": mode}}
    (tmp_path / "sim.yaml").write_text(yaml.safe_dump(sim))
    sweep = {"name": "toy sweep", "simulation": str(tmp_path / "sim.yaml"), "sweep": {"speed": ["40 km/h", "70 km/h"]}}
    (tmp_path / "sweep.yaml").write_text(yaml.safe_dump(sweep))
    return tmp_path / "sim.yaml", tmp_path / "sweep.yaml"


def _mean(summary: dict) -> float:
    return summary["pantographs"][0]["stats"]["mean_N"]


def test_a_kind_and_a_solver_from_outside_run_through_pantocat_run_and_sweep(registered, tmp_path):
    sim, sweep = _files(tmp_path, "quasi_static")
    assert main(["run", str(sim), "--out", str(tmp_path / "run"), "--statistics-only"]) == 0
    v = 60 / 3.6
    assert _mean(json.loads((tmp_path / "run" / "summary.json").read_text())) == pytest.approx(70.0 + AERO * v ** 2)
    assert main(["sweep", str(sweep), "--out", str(tmp_path / "sweep"), "--workers", "0", "--statistics-only"]) == 0
    cases = json.loads((tmp_path / "sweep" / "sweep.json").read_text())["cases"]
    means = sorted(c["pantographs"][0]["stats"]["mean_N"] for c in cases)
    assert means == pytest.approx([70.0 + AERO * (40 / 3.6) ** 2, 70.0 + AERO * (70 / 3.6) ** 2])


def test_the_outside_kind_runs_on_a_shipped_solver(registered, tmp_path):
    """The toy pantograph on the monolithic solver: Exudyn steps it against the trolley wire."""
    sim, _ = _files(tmp_path, "monolithic")
    assert main(["run", str(sim), "--out", str(tmp_path / "run"), "--statistics-only"]) == 0
    mean = _mean(json.loads((tmp_path / "run" / "summary.json").read_text()))
    assert abs(mean / (70.0 + AERO * (60 / 3.6) ** 2) - 1.0) < 0.15, mean


def test_a_solver_that_does_not_take_the_kind_refuses_it(registered, tmp_path):
    """The fast solver lists the kinds it integrates: the toy kind is refused with exit code 2."""
    sim, _ = _files(tmp_path, "fast")
    assert main(["run", str(sim), "--out", str(tmp_path / "run")]) == 2


def test_pantocat_check_reads_the_outside_kind_and_says_what_the_kind_says(registered, tmp_path, capsys):
    sim, _ = _files(tmp_path, "monolithic")
    assert main(["check", str(tmp_path / "pogo.yaml")]) == 0
    out = capsys.readouterr().out
    assert "ok (pantograph)" in out and "one mass of 8 kg on a spring of 5000 N/m" in out, out


def test_an_optimised_design_of_the_outside_kind_is_written_back_where_its_file_keeps_it(registered, tmp_path):
    """The varied record field (aero_v2) sits under another key in the toy's file: the kind says which."""
    sim, _ = _files(tmp_path, "quasi_static")
    study = {"name": "toy optimisation", "simulation": str(sim), "budget": 2,
             "variables": [{"path": "pantograph.aero_v2", "bounds": ["0.001 N*s**2/m**2", "0.004 N*s**2/m**2"]}]}
    (tmp_path / "opt.yaml").write_text(yaml.safe_dump(study))
    opt = load_optimisation(tmp_path / "opt.yaml")
    result = {"optimisation": opt.name, "best": {"parameters": {"pantograph.aero_v2": "0.003 N*s**2/m**2"}}}
    (tmp_path / "best.yaml").write_text(best_pantograph_yaml(opt, result))
    best = PANTOGRAPH_READERS["pogo"](yaml.safe_load((tmp_path / "best.yaml").read_text()), str(tmp_path / "best.yaml"))
    assert best.aero_v2 == pytest.approx(0.003) and best.stiffness == pytest.approx(5000.0)
