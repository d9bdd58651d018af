"""`pantocat export --format vtk`: the ParaView series holds the run's uplift exactly and one step per
output time of the solution file (or of the fast solver's recorded frames)."""
import xml.etree.ElementTree as ET

import meshio
import numpy as np
import pytest

from pantocat.post.vtk import PARTS, export_run

from .pictures import short_run


@pytest.fixture(scope="module", params=["en50318-300kmh", "en50318-300kmh-fast"])
def exported(request, tmp_path_factory):
    run = tmp_path_factory.mktemp("run")
    result = short_run(request.param, run, distance=20.0)
    return run, result, export_run(run, run / "vtk")


def steps(pvd):
    return [(float(d.get("timestep")), pvd.parent / d.get("file")) for d in ET.parse(pvd).getroot().iter("DataSet")]


def test_one_step_per_output_time_of_the_run(exported):
    run, result, pvd = exported
    if (run / "solution.sol").is_file():
        from exudyn.utilities import LoadSolutionFile

        times = np.asarray(LoadSolutionFile(str(run / "solution.sol"), verbose=False)["data"])[:, 0]
    else:
        times = np.load(run / "frames.npz")["time"]
    got = steps(pvd)
    assert len(got) == len(times) > 10
    assert np.allclose([t for t, _ in got], times, atol=1e-12)


def test_the_uplift_at_every_support_equals_the_run_series(exported):
    _, result, pvd = exported
    worst = 0.0
    for t, path in steps(pvd):
        mesh = meshio.read(path)
        part = np.concatenate(mesh.cell_data["part"])
        cells = np.concatenate([c.data.reshape(len(c.data), -1)[:, 0] for c in mesh.cells])
        supports = cells[part == PARTS["support"]][:len(result.support_x)]  # contact-wire supports first
        k = int(np.argmin(np.abs(result.time - t)))
        assert abs(result.time[k] - t) < 1e-9
        assert np.allclose(mesh.points[supports, 0], result.support_x, atol=1e-6)
        worst = max(worst, float(np.max(np.abs(mesh.point_data["uplift_m"][supports] - result.support_uplift[k]))))
    assert worst <= 1e-9


def test_the_wires_carry_their_tension(exported):
    run, result, pvd = exported
    mesh = meshio.read(steps(pvd)[-1][1])
    force = mesh.point_data["axial_force_N"]
    cw = result.config.catenary.contact_wire.tension
    assert np.median(np.abs(force[:50] - cw)) < 0.01 * cw  # the first points are contact-wire nodes
