"""EN 50318:2002 reference case at 250 and 300 km/h against the acceptance ranges.

Physical parameters are those of the reference (models/); nothing is tuned to the ranges. A
quantity that misses its range is an xfail(strict=True) with the measured value, explained in
docs/validation.md: if the model improves so that it passes, the strict xfail turns red and the
marker must go.

The fast solver's whole runs take seconds: the README's tier. The ANCF model's two whole runs take
two and a half minutes of one worker: the extended tier (CI runs both).
"""
import pytest

from pantocat.config.registry import resolve
from pantocat.config.simulation import with_mode
from pantocat.post.summary import summarize
from pantocat.studies.validation import check, load_validation

STUDY = load_validation(resolve("validation-en50318", "study"))

# (solver, speed, quantity) -> measured value at the default settings, where it misses the range
# (see docs/validation.md). "monolithic": Exudyn's monolithic solver with ANCF wires (the default);
# "fast": the fast solver, tensioned-beam wires.
KNOWN_MISSES: dict[tuple[str, int, str], str] = {
    ("monolithic", 300, "min_N"): "actual minimum 21.8 N at 300 km/h against 30-55 N: one near-loss event between "
                              "two droppers at x = 260.7 m (raw force down to 3 N); the value is not converged in "
                              "the time step (32.1 N at 0.5 ms) - see docs/validation.md",
    ("fast", 300, "min_N"): "actual minimum 22.7 N against 30-55 N: the same near-loss event as the ANCF model",
    ("fast", 250, "uplift_max_mm"): "uplift 55.3 mm against 48-55 mm: the tensioned-beam wires lift 0.7 mm more "
                                    "than the ANCF wires (54.6 mm) - see docs/validation.md",
}
SOLVERS = ("monolithic", "fast")


def _configuration(cfg, solver: str):
    from dataclasses import replace

    cfg = replace(cfg, output=replace(cfg.output, solution_file=False))
    return replace(cfg, solver=with_mode(cfg.solver, solver))


class _Runs(dict):
    """Each (solver, speed) whole run made on first use, so a tier runs only the solvers it tests."""

    def __missing__(self, key):
        from pantocat.studies.run import simulate

        solver, speed = key
        case = next(c for c in STUDY.cases if round(c.simulation.speed * 3.6) == speed)
        self[key] = summarize(simulate(_configuration(case.simulation, solver)))
        return self[key]


@pytest.fixture(scope="module")
def summaries():
    return _Runs()


def _tier(solver: str):
    return [pytest.mark.extended] if solver == "monolithic" else []


CASES = [pytest.param(solver, round(c.simulation.speed * 3.6), q, marks=_tier(solver),
                      id=f"{solver}-{round(c.simulation.speed * 3.6)}kmh-{q}")
         for solver in SOLVERS for c in STUDY.cases for q in c.ranges]
SPEEDS = sorted({round(c.simulation.speed * 3.6) for c in STUDY.cases})


@pytest.mark.parametrize("solver, speed, quantity", CASES)
def test_en50318_range(summaries, solver, speed, quantity, request):
    if (solver, speed, quantity) in KNOWN_MISSES:
        request.applymarker(pytest.mark.xfail(strict=True, reason=KNOWN_MISSES[(solver, speed, quantity)]))
    case = next(c for c in STUDY.cases if round(c.simulation.speed * 3.6) == speed)
    row = next(r for r in check(summaries[solver, speed], case.ranges) if r["name"] == quantity)
    assert row["pass"], f"{quantity} = {row['value']:.2f} {row['unit']}, range {row['range']}"


@pytest.mark.parametrize("solver, speed", [pytest.param(m, s, marks=_tier(m)) for m in SOLVERS for s in SPEEDS])
def test_mean_force_equals_static_uplift_plus_aerodynamic_force(summaries, solver, speed):
    """Force balance: over the section the wire carries on average what the pantograph pushes."""
    p = summaries[solver, speed]["pantographs"][0]
    assert p["stats"]["mean_N"] == pytest.approx(p["expected_mean_N"], rel=0.01)


@pytest.mark.extended
@pytest.mark.parametrize("speed", SPEEDS)
def test_fast_solver_statistics_close_to_the_ancf_model(summaries, speed):
    """The tensioned-beam model (fast solver) against the ANCF wires (Exudyn): mean and sigma within
    1 % at 300 km/h (the performance issue's criterion), within 2 % at every speed."""
    fast = summaries["fast", speed]["pantographs"][0]["stats"]
    ref = summaries["monolithic", speed]["pantographs"][0]["stats"]
    limit = 0.01 if speed == 300 else 0.02
    for q in ("mean_N", "std_N"):
        assert fast[q] == pytest.approx(ref[q], rel=limit), (q, fast[q], ref[q])
