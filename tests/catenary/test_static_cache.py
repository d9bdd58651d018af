"""The static state cache (and the fast solver's catenary matrices kept beside it): a cached state
reproduces the uncached run bit for bit; a changed model solves again; a corrupt file is solved
again and rewritten, never trusted."""
from dataclasses import replace

import numpy as np
import pytest

from pantocat.catenary import static_cache
from pantocat.config.simulation import load_simulation
from pantocat.post.summary import summarize
from pantocat.solver.fast import catenary as fast_catenary
from pantocat.solver.registry import simulate
from tests.conftest import STUDIES


@pytest.fixture(scope="module")
def short():
    """The fast EN 50318 case over 30 m on a 3-span line (quick, passes droppers)."""
    cfg = load_simulation(STUDIES / "en50318-300kmh-fast.yaml")
    cat = cfg.catenary
    cat = replace(cat, span_lengths=cat.span_lengths[:3], dropper_positions=cat.dropper_positions[:3],
                  presag_at_droppers=cat.presag_at_droppers[:3])
    return replace(cfg, catenary=cat, distance=30.0, analysis=replace(cfg.analysis, section=(15.0, 40.0)))


@pytest.fixture(autouse=True)
def _no_live_solutions():
    """Each test sees the files: no solution kept in memory from an earlier test."""
    _forget()
    yield
    _forget()


def _forget():
    static_cache._LIVE.clear()
    fast_catenary._LIVE_LINE.clear()


def _run(cfg):
    r = simulate(cfg)
    return r, summarize(r)["pantographs"][0]["stats"]


def _files(folder):
    return sorted(p.name for p in folder.iterdir() if not p.name.startswith("."))


def test_a_cached_state_gives_bitwise_the_uncached_results(short, tmp_path, monkeypatch):
    monkeypatch.setenv("PANTOCAT_CACHE", "off")
    r0, s0 = _run(short)
    monkeypatch.setenv("PANTOCAT_CACHE", str(tmp_path / "cache"))
    r1, s1 = _run(short)          # a miss: solves and stores (the static state, the fast catenary)
    assert len(_files(tmp_path / "cache")) == 3
    _forget()
    r2, s2 = _run(short)          # a hit: the fast catenary from its file
    r3, s3 = _run(short)          # the same process again: the live solution
    print(f"\nstatic wall time: solved {r1.wall_time['static']:.3f} s, from the file {r2.wall_time['static']:.3f} s, "
          f"kept live {r3.wall_time['static']:.4f} s")
    assert s0 == s1 == s2 == s3
    for r in (r1, r2, r3):
        assert np.array_equal(r0.strips[0].force, r.strips[0].force)
        assert np.array_equal(r0.support_uplift, r.support_uplift)


def test_a_cached_state_is_a_live_system_for_further_static_work(short, tmp_path, monkeypatch):
    """The monolithic path applies the pantograph's point load on the static system: the same with
    a cached state as with a solved one."""
    monkeypatch.setenv("PANTOCAT_CACHE", str(tmp_path))
    solved = static_cache.cached_static_equilibrium(short.catenary, short.solver.element_length, n_probes=1)
    static_cache._LIVE.clear()
    cached = static_cache.cached_static_equilibrium(short.catenary, short.solver.element_length, n_probes=1)
    assert cached.system is not solved.system
    up = [s.uplift_under_force(25.0, 100.0) for s in (solved, cached)]
    assert up[0] > 0 and up[0] == pytest.approx(up[1], rel=1e-9)


def test_a_changed_model_or_mesh_solves_again(short, tmp_path, monkeypatch):
    monkeypatch.setenv("PANTOCAT_CACHE", str(tmp_path))
    cat = short.catenary
    heavier = replace(cat, contact_wire=replace(cat.contact_wire, mass_per_length=cat.contact_wire.mass_per_length * 1.1))
    keys = {static_cache.static_key(m, h)[0] for m, h in ((cat, 0.5), (cat, 1.0), (heavier, 0.5))}
    assert len(keys) == 3
    a = static_cache.cached_static_equilibrium(cat, 0.5, n_probes=1)
    b = static_cache.cached_static_equilibrium(heavier, 0.5, n_probes=1)
    assert len(_files(tmp_path)) == 4
    assert b.wire_dy()[10] != a.wire_dy()[10]  # the heavier wire's own equilibrium, not the first one's


@pytest.mark.parametrize("damage", ["truncate", "garbage_json", "changed_numbers"])
def test_a_corrupt_cache_file_is_rebuilt_not_trusted(short, tmp_path, monkeypatch, damage):
    monkeypatch.setenv("PANTOCAT_CACHE", str(tmp_path))
    cat, h = short.catenary, short.solver.element_length
    good = static_cache.cached_static_equilibrium(cat, h, n_probes=1)
    key = static_cache.static_key(cat, h)[0]
    npz, meta = tmp_path / f"{key}.npz", tmp_path / f"{key}.json"
    if damage == "truncate":
        npz.write_bytes(npz.read_bytes()[:200])
    elif damage == "garbage_json":
        meta.write_text("{not json")
    else:  # a valid npz with other numbers: the digest in the json catches it
        with np.load(npz) as z:
            arrays = {k: z[k] for k in z.files}
        arrays["ode2"] = arrays["ode2"] + 0.01
        np.savez(npz, **arrays)
    assert static_cache._load(tmp_path, key) is None
    static_cache._LIVE.clear()
    again = static_cache.cached_static_equilibrium(cat, h, n_probes=1)
    assert np.array_equal(again.wire_dy(), good.wire_dy())
    assert static_cache._load(tmp_path, key) is not None  # rewritten


def test_a_corrupt_linear_line_file_is_rebuilt(short, tmp_path, monkeypatch):
    monkeypatch.setenv("PANTOCAT_CACHE", str(tmp_path))
    r0, s0 = _run(short)
    (pkl,) = tmp_path.glob("*.line-v*.pkl")
    good = pkl.read_bytes()
    pkl.write_bytes(good[:len(good) // 2])
    _forget()
    r1, s1 = _run(short)
    assert s1 == s0 and np.array_equal(r0.strips[0].force, r1.strips[0].force)
    assert pkl.read_bytes() == good  # rewritten
