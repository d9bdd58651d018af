"""Reduced (Craig-Bampton) flexible bodies from NGSolve meshes against Timoshenko beam theory, and
the cache of reduced models.

The validation tube is the notes' case: aluminium, 1 m, 60 x 4 mm (inner 52 mm), 10 mm mesh size,
second-order tetrahedra, interfaces at both end faces, 8 fixed-interface modes. One build is
shared by the module (and kept in the cache folder: ``$PANTOCAT_CACHE`` if set, else a temporary
folder of the test run shared by its workers, tests/conftest.py)."""
import time

import numpy as np
import pytest

# finite-element builds (NGSolve meshes, Craig-Bampton reductions: about a minute each here): the
# extended tier, run by CI beside the README's test command
pytestmark = pytest.mark.extended

from pantocat.config.flexible import FlexibleBody, Material
from pantocat.pantograph import reduced_body, reduced_cache
from tests.pantograph import timoshenko

ALU = Material(youngs_modulus=70e9, poissons_ratio=0.33, density=2700.0)


def tube(length=1.0, outer=0.06, inner=0.052, mesh=0.01, modes=8, material=ALU) -> FlexibleBody:
    return FlexibleBody("tube", (0.0, 0.0), (1.0, 0.0), length, outer, inner, material, mesh, modes, ("A", "B"),
                        (0.0, length))


def theory(f: FlexibleBody) -> timoshenko.Beam:
    m = f.material
    return timoshenko.tube(f.length, f.outer_diameter, f.inner_diameter, m.youngs_modulus, m.poissons_ratio,
                           m.density)


@pytest.fixture(scope="module")
def validation_tube():
    body = tube()
    return body, reduced_body.reduced_model(body)


def _relative(a, b):
    return np.abs(np.asarray(a) - np.asarray(b)) / np.asarray(b)


def test_timoshenko_solver_gives_the_euler_bernoulli_roots_for_a_shear_rigid_beam():
    eb = timoshenko.Beam(length=1.0, EI=1.0, kGA=1e12, rhoA=1.0, rhoI=1e-12)
    beta = lambda ends: [np.sqrt(2 * np.pi * f) for f in timoshenko.frequencies(eb, ends, 2, 20.0)]
    assert beta(("free", "free")) == pytest.approx([4.7300, 7.8532], rel=2e-4)
    assert beta(("clamped", "free")) == pytest.approx([1.8751, 4.6941], rel=2e-4)


def test_tube_free_free_bending_frequencies_within_2_percent_of_timoshenko(validation_tube):
    body, model = validation_tube
    fe = model.bending_frequencies(held=(), count=2)
    ref = timoshenko.frequencies(theory(body), ("free", "free"), 2, 2000.0)
    print(f"free-free bending: FE {fe} Hz, Timoshenko {ref} Hz, {100 * (np.array(fe) / ref - 1)} %")
    assert len(fe) == 2 and np.all(_relative(fe, ref) < 0.02)
    assert np.all(model.frequencies()[:6] < 1e-3 * fe[0])       # six rigid-body modes at ~0 Hz


def test_tube_clamped_free_bending_frequencies_within_2_percent_of_timoshenko(validation_tube):
    body, model = validation_tube
    fe = model.bending_frequencies(held=(0,), count=2)
    ref = timoshenko.frequencies(theory(body), ("clamped", "free"), 2, 2000.0)
    print(f"clamped-free bending: FE {fe} Hz, Timoshenko {ref} Hz, {100 * (np.array(fe) / ref - 1)} %")
    assert len(fe) == 2 and np.all(_relative(fe, ref) < 0.02)


def test_tube_tip_deflection_under_a_tip_load_within_2_percent_of_timoshenko(validation_tube):
    body, model = validation_tube
    u = model.interface_static_displacement(held=0, loaded=1, force=np.array([0.0, 100.0, 0.0]))
    ref = timoshenko.tip_deflection(theory(body), 100.0)
    print(f"tip deflection under 100 N: FE {u[1] * 1e3:.4f} mm, Timoshenko {ref * 1e3:.4f} mm")
    assert abs(u[1] / ref - 1) < 0.02 and abs(u[0]) < 1e-3 * u[1] and abs(u[2]) < 1e-3 * u[1]


def test_reduced_mass_is_the_tube_mass_and_held_interfaces_give_the_fixed_interface_modes(validation_tube):
    body, model = validation_tube
    assert model.total_mass == pytest.approx(body.mass, rel=1e-3)
    held = model.frequencies(held=(0, 1))
    assert held == pytest.approx(np.sqrt(model.held_eigenvalues) / (2 * np.pi), rel=1e-4)
    # holding both ends stiffens the tube: its first mode lies above the clamped-free one
    assert held[0] > model.frequencies(held=(0,))[0]


def test_cache_hit_is_identical_a_changed_input_or_a_corrupt_file_rebuilds():
    small = tube(length=0.3, mesh=0.02, modes=4)
    first = reduced_body.reduced_model(small)
    t0 = time.perf_counter()
    hit = reduced_body.reduced_model(small)
    hit_time = time.perf_counter() - t0
    print(f"small tube: build {first.build_time_s:.1f} s (or cached), cache hit {hit_time:.3f} s")
    assert hit.from_cache and hit.key == first.key  # (its time is printed, not asserted: shared machines)
    assert np.array_equal(hit.basis, first.basis) and np.array_equal(hit.stiffness, first.stiffness)
    changed = tube(length=0.3, mesh=0.02, modes=5)
    assert reduced_cache.cache_key(changed.fe_inputs()) != first.key
    path = reduced_cache.path_of(first.key)
    path.write_bytes(path.read_bytes()[: path.stat().st_size // 2])     # truncated: rebuilt, not trusted
    rebuilt = reduced_body.reduced_model(small)
    assert not rebuilt.from_cache and np.allclose(rebuilt.frequencies((0,)), first.frequencies((0,)), rtol=1e-6)
    assert reduced_body.reduced_model(small).from_cache                  # and stored again


def test_a_cache_file_holding_another_key_is_not_trusted(tmp_path, monkeypatch):
    monkeypatch.setenv("PANTOCAT_CACHE", str(tmp_path))
    reduced_cache.store("b" * 64, {"x": np.zeros(2)})
    reduced_cache.path_of("b" * 64).rename(reduced_cache.path_of("a" * 64))
    assert reduced_cache.load("a" * 64, ("x",)) is None
    assert reduced_cache.load("b" * 64, ("x",)) is None                    # moved away
    reduced_cache.store("c" * 64, {"x": np.ones(2)})
    assert reduced_cache.load("c" * 64, ("x", "y")) is None                # an array missing
    assert np.array_equal(reduced_cache.load("c" * 64, ("x",))["x"], np.ones(2))


@pytest.mark.extended
def test_first_bending_frequency_converges_with_mesh_size():
    """Three mesh sizes: the first free-free bending frequency against the finest, as a rate in the
    mean element size (volume / tetrahedra)^(1/3). Netgen's maxh above ~14 mm gives the same mesh
    (the 4 mm wall and the curvature set the size), so the study starts at 14 mm. The meshes are not
    nested refinements, so the fitted rate is a measured figure, not an asymptotic order."""
    sizes, freqs = [], []
    for h in (0.014, 0.01, 0.008):
        body = tube(mesh=h)
        m = reduced_body.reduced_model(body)
        sizes.append((body.area * body.length / m.tets) ** (1 / 3))
        freqs.append(m.bending_frequencies(count=1)[0])
    err = np.abs(np.array(freqs[:-1]) - freqs[-1])
    rate = np.polyfit(np.log(sizes[:-1]), np.log(err), 1)[0]
    change = abs(freqs[0] / freqs[-1] - 1)
    print(f"mesh sizes {sizes} m, f1 {freqs} Hz, change {100 * change:.4f} %, rate {rate:.2f}")
    # the eigenvalue error of second-order elements falls as h^4 (twice the order of the elements):
    # the fitted rate must reach that (measured here: 10.4 on these non-nested meshes, the finest
    # as reference; first-order tetrahedra, or a reduction that lost the fine mesh, would not)
    assert rate >= 4.0, rate
    assert change < 1e-3                # and the coarsest mesh is already within 0.1 % of it
