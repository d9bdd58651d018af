"""The graded mesh: fine where the pantographs run (plus the margin), coarser outside, every
dropper and support still on a node; its configuration errors."""
from dataclasses import replace

import numpy as np
import pytest
import yaml

from pantocat.catenary.geometry import line_geometry
from pantocat.config.catenary import FineZone
from pantocat.config.simulation import load_simulation
from pantocat.errors import ConfigError
from tests.conftest import STUDIES

EN = STUDIES / "en50318-300kmh.yaml"


@pytest.fixture(scope="module")
def en():
    cfg = load_simulation(EN)
    uniform = replace(cfg, solver=replace(cfg.solver, graded_mesh=False))
    graded = replace(cfg, solver=replace(cfg.solver, graded_mesh=True, fine_margin=30.0))
    return uniform, graded, line_geometry(uniform.catenary), line_geometry(graded.meshed_catenary())


def test_the_fine_zone_covers_every_strip_from_its_start_to_its_end_plus_the_margin(en):
    cfg, graded, _, _ = en
    zone = graded.meshed_catenary().fine_zone
    start, end = cfg.pantographs[0].start - 30.0, cfg.pantographs[0].start + cfg.travel() + 30.0
    # widened to the next dropper or support: the same mesh, the same cached static state
    assert zone.start == 0.0 and start < 0.0 and end <= zone.end <= end + 7.0  # from 0: the line starts within the margin
    assert zone.end in {x0 + p for x0, ps in zip(cfg.catenary.support_x, cfg.catenary.dropper_positions) for p in ps}
    assert zone.coarse_length == 2.0
    assert cfg.meshed_catenary() is cfg.catenary  # graded_mesh: false, the file's uniform mesh
    assert graded.solver.uses_graded_mesh() and not load_simulation(EN).solver.uses_graded_mesh()  # an option, off by default


def test_inside_the_zone_the_mesh_is_the_uniform_one_and_outside_it_coarsens_to_the_coarse_length(en):
    cfg, graded, uniform, geo = en
    zone = graded.meshed_catenary().fine_zone
    x0, h = geo.node_x[:-1], geo.element_lengths
    inside = (x0 >= zone.start) & (x0 + h <= zone.end)
    ux0 = uniform.node_x[:-1]
    u_inside = (ux0 >= zone.start) & (ux0 + uniform.element_lengths <= zone.end)
    np.testing.assert_allclose(geo.node_x[:-1][inside], ux0[u_inside], atol=1e-12)
    assert h[inside].max() <= cfg.catenary.element_length + 1e-9
    far = x0 > zone.end + 15.0
    assert h[far].max() > 1.5 and h.max() <= 2.0 + 1e-9
    assert len(h) < 0.85 * len(uniform.element_lengths)  # ~200 m of the 600 m line is coarse
    # the length grows gently out of the zone: no neighbour more than twice as long, bar the supports' grading
    growth = h[1:] / h[:-1]
    assert np.max(np.maximum(growth, 1 / growth)[(x0[1:] > zone.end) & (x0[1:] < zone.end + 12.0)]) <= 2.0 + 1e-9


def test_droppers_and_supports_stay_on_nodes_and_the_supports_keep_their_grading(en):
    _, _, uniform, geo = en
    np.testing.assert_allclose(geo.node_x[geo.dropper_nodes], geo.dropper_x, atol=1e-9)
    np.testing.assert_allclose(geo.node_x[geo.support_nodes], geo.support_x, atol=1e-9)
    last = geo.support_nodes[-2]  # a support in the coarse part: still a short first element
    assert geo.node_x[last + 1] - geo.node_x[last] == pytest.approx(uniform.node_x[1] - uniform.node_x[0])


def test_a_zone_that_covers_the_whole_line_is_the_uniform_mesh(en):
    cfg, _, uniform, _ = en
    geo = line_geometry(replace(cfg.catenary, fine_zone=FineZone(-10.0, cfg.catenary.length + 10.0, 4.0)))
    np.testing.assert_array_equal(geo.node_x, uniform.node_x)


def test_a_coarse_length_shorter_than_the_fine_one_names_its_key(tmp_path):
    data = yaml.safe_load(EN.read_text())
    data["catenary"] = str((EN.parent / data["catenary"]).resolve())
    data["pantographs"][0]["model"] = str((EN.parent / data["pantographs"][0]["model"]).resolve())
    data["solver"].update(graded_mesh=True, coarse_element_length="0.25 m")
    path = tmp_path / "graded.yaml"
    path.write_text(yaml.safe_dump(data))
    with pytest.raises(ConfigError) as exc:
        load_simulation(path)
    assert "solver.coarse_element_length" in str(exc.value) and "0.25 m is shorter" in str(exc.value)
    data["solver"]["coarse_element_length"] = "-1 m"
    path.write_text(yaml.safe_dump(data))
    with pytest.raises(ConfigError, match="solver.coarse_element_length"):
        load_simulation(path)
    data["solver"] = {"mode": "fast", "graded_mesh": True}
    path.write_text(yaml.safe_dump(data))
    with pytest.raises(ConfigError, match="solver.graded_mesh: mode 'fast' meshes its line uniformly"):
        load_simulation(path)
