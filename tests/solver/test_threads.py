"""Exudyn's threads (``solver.threads``): the item order they are correct in, and the monolithic
run giving the same results on 1 and 2 threads."""
from dataclasses import replace

import exudyn as exu
import exudyn.itemInterface as eii
import numpy as np
import pytest

from pantocat.config.simulation import load_simulation
from pantocat.post.summary import summarize
from pantocat.solver.monolithic import build_monolithic
from pantocat.solver.registry import simulate
from pantocat.solver.threads import order_problem, threads_for
from pantocat.studies.benchmark import with_spans
from tests.conftest import STUDIES


def _chain(user_function_first: bool, n: int = 40) -> tuple[exu.SystemContainer, exu.MainSystem]:
    """n masses on springs; one spring (the first or the last added) with a Python law."""
    SC = exu.SystemContainer()
    mbs = SC.AddSystem()
    ground = mbs.AddObject(eii.ObjectGround())
    markers = [mbs.AddMarker(eii.MarkerBodyPosition(bodyNumber=ground, localPosition=[0, 0, 0]))]
    for i in range(n):
        node = mbs.AddNode(eii.NodePoint(referenceCoordinates=[0, -(i + 1.0), 0], initialCoordinates=[0.01 * i, 0, 0]))
        body = mbs.AddObject(eii.ObjectMassPoint(mass=1.0, nodeNumber=node))
        markers.append(mbs.AddMarker(eii.MarkerBodyPosition(bodyNumber=body, localPosition=[0, 0, 0])))
    springs = [dict(markerNumbers=[a, b], stiffness=1e3, damping=1.0) for a, b in zip(markers[:-1], markers[1:])]
    springs[0]["springForceUserFunction"] = lambda mbs_, t, i, u, v, k, d, f0: k * u + d * v
    for s in (springs if user_function_first else springs[1:] + springs[:1]):
        mbs.AddObject(eii.ObjectConnectorSpringDamper(**s))
    mbs.Assemble()
    return SC, mbs


def _solve(mbs: exu.MainSystem, threads: int) -> np.ndarray:
    ss = exu.SimulationSettings()
    ss.timeIntegration.numberOfSteps, ss.timeIntegration.endTime = 100, 0.1
    ss.timeIntegration.verboseMode = 0
    ss.solution.file.write = False
    ss.linearSolver.solverType = exu.LinearSolverType.EigenSparse
    ss.parallel.numberOfThreads = threads
    mbs.systemData.SetODE2Coordinates(mbs.systemData.GetODE2Coordinates(exu.ConfigurationType.Initial))
    exu.SolveDynamic(mbs, ss)
    return np.array(mbs.systemData.GetODE2Coordinates())


def test_a_user_function_item_before_plain_ones_is_named_and_refuses_threads():
    _, mbs = _chain(user_function_first=True)
    why = order_problem(mbs)
    assert "ConnectorSpringDamper" in why and "has a user function and comes before" in why
    assert threads_for(mbs, 2) == (1, why)


def test_with_the_user_function_items_last_two_threads_give_one_thread_s_result():
    SC, mbs = _chain(user_function_first=False)
    assert order_problem(mbs) == "" and threads_for(mbs, 2) == (2, "")
    np.testing.assert_array_equal(_solve(mbs, 2), _solve(mbs, 1))


@pytest.fixture(scope="module")
def short_line():
    cfg = with_spans(load_simulation(STUDIES / "en50318-300kmh.yaml"), 3)
    return replace(cfg, distance=12.0, output=replace(cfg.output, solution_file=False),
                   analysis=replace(cfg.analysis, section=(cfg.pantographs[0].start + 2.0,
                                                           cfg.pantographs[0].start + 12.0)))


def test_the_monolithic_build_adds_its_user_function_items_last(short_line):
    m = build_monolithic(short_line)
    m.mbs.Assemble()
    assert m.catenary.droppers and order_problem(m.mbs) == ""


@pytest.mark.extended
def test_one_and_two_threads_give_the_same_statistics_on_the_en_line(short_line):
    one = summarize(simulate(short_line))["pantographs"][0]["stats"]
    two = simulate(replace(short_line, solver=replace(short_line.solver, threads=2)))
    assert two.info["threads"] == 2
    stats = summarize(two)["pantographs"][0]["stats"]
    for key, value in one.items():
        assert stats[key] == pytest.approx(value, rel=1e-9, abs=1e-12), key
