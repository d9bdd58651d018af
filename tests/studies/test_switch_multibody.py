"""The 3D multibody pantograph under the switch (studies/switch-30kmh-multibody*.yaml over the stretch
where the turnout wire meets the bow): guided by its horn on the bow onto a strip, the same from the
other side within 1 %, step and mesh converged (peak horn force within 5 %, the same outcome), a
flexible bow guided too, and the map's limit angle converged in its angle step. Extended tier: each
pass is a few thousand steps of a 3D ANCF wire with eight contacts."""
import dataclasses
from pathlib import Path

import pytest

from pantocat.config.switch import load_switch_map, load_switch_study
from pantocat.studies import switch_map as sm
from pantocat.studies.switch import run_switch

pytestmark = pytest.mark.extended

ROOT = Path(__file__).resolve().parents[2]
STUDY = ROOT / "studies/switch-30kmh-multibody.yaml"
STRETCH = {"start": 5.9, "end": 9.8}   # from outside the horn tip; the wire meets the right horn at x ~ 6.5 m, lands at ~ 9.2 m


def _pass(path=STUDY, mirror=False, element_length=None, **study):
    s = load_switch_study(path)
    line = s.line if element_length is None else dataclasses.replace(s.line, element_length=element_length)
    return run_switch(dataclasses.replace(s, line=line, **{**STRETCH, **study}), mirror=mirror)["switch"]


@pytest.fixture(scope="module")
def base():
    return _pass()


def test_the_horn_on_the_bow_guides_the_wire_onto_a_strip(base):
    assert base["outcome"] == "guided"
    assert base["first_contact"]["part"] == "bow/horn_right"
    assert base["landing"]["part"] in ("front/strip", "rear/strip")
    assert base["min_horn_clearance_mm"] > 0 and base["peak_horn_lateral_N"] > 5
    assert base["bow_lowest_mm"] < -1.0               # the horn force presses the bow down


def test_the_mirrored_switch_gives_the_same_outcome_and_forces_within_1_percent(base):
    m = _pass(mirror=True)
    assert m["outcome"] == base["outcome"] and m["first_contact"]["part"] == "bow/horn_left"
    for key in ("peak_horn_normal_N", "peak_horn_lateral_N", "peak_horn_along_track_N", "peak_strip_normal_N",
                "min_horn_clearance_mm", "bow_lowest_mm"):
        assert m[key] == pytest.approx(base[key], rel=0.01), key


@pytest.mark.parametrize("change", [{"time_step": 2.5e-4}, {"element_length": 0.0625}], ids=["step", "mesh"])
def test_halving_the_step_or_the_wire_elements_keeps_the_outcome_and_the_peak_horn_force_within_5_percent(
        base, change):
    fine = _pass(**change)
    assert fine["outcome"] == base["outcome"]
    assert fine["peak_horn_normal_N"] == pytest.approx(base["peak_horn_normal_N"], rel=0.05)


def test_a_partially_flexible_bow_guides_the_wire_too():
    # from further back: started 0.02 s before the horn's first contact, the flexible bodies' start
    # transient (they start undeformed, then sag) and the impact failed Newton at 0.5 ms
    w = _pass(ROOT / "studies/switch-30kmh-multibody-flexible-partial.yaml", start=5.0)
    assert w["outcome"] == "guided" and w["first_contact"]["part"] == "bow/horn_right"


def test_halving_the_angle_step_moves_the_limit_by_less_than_the_step(tmp_path):
    fine = [5.0 + 0.5 * k for k in range(7)]          # 5 to 8 deg by 0.5 deg; the coarse map: every other one
    path = tmp_path / "map.yaml"
    path.write_text(f"study: switch-map\nswitch: {STUDY}\ngrid:\n  horizontal_incidence: {[f'{a} deg' for a in fine]}\n"
                    "  vertical_incidence: [2 deg]\n  landing_height: [0.1 m]\n  element_length: [0.25 m]\n")
    m = load_switch_map(path)
    rows = sm.run_map(m, tmp_path / "out")["cases"]
    (half,) = sm.limits(rows, m)
    (coarse,) = sm.limits([r for r in rows if r["horizontal_deg"] in fine[::2]], m)
    assert half["limit_deg"] is not None and coarse["limit_deg"] is not None
    assert abs(half["limit_deg"] - coarse["limit_deg"]) < 1.0
    assert coarse["straddled_up_to_deg"] <= half["straddled_up_to_deg"] < half["guided_from_deg"] <= \
        coarse["guided_from_deg"]
