"""Each physical law has one home (pantocat/laws.py); where Exudyn's symbolic user functions need a
second spelling, that spelling is evaluated here on the same inputs and must give the same force.
The compiled step compiles the very same functions: numba's results equal Python's."""
import numpy as np
import pytest
import exudyn as exu
from numba import njit

from pantocat import laws
from pantocat.catenary.builder import _tension_only
from pantocat.config.head_suspension import MechanicalHead
from pantocat.config.simulation import ContactLaw
from pantocat.contact.moving_contact import contact_force
from pantocat.pantograph.head_suspension import _mechanical_law
from pantocat.pantograph.lumped import _stop_law

esym = exu.symbolic
R = esym.Real
rng = np.random.default_rng(7)
# strokes and elongations on both sides of zero and of the stops (m), rates (m/s)
U, RATE = rng.uniform(-0.06, 0.06, 300), rng.uniform(-1.5, 1.5, 300)


def _value(expression) -> float:
    return float(expression)  # an esym expression evaluates itself


def test_the_symbolic_dropper_law_is_the_tension_only_law():
    k, c = 1e5, 30.0
    for u, ut in zip(U, RATE):
        symbolic = _value(_tension_only(None, 0.0, 0, R(u), R(ut), R(k), R(c), R(0.0)))
        assert symbolic == laws.tension_only(k, c, u, ut)
    assert laws.tension_only(k, c, -1e-3, -2.0) == 0.0 and laws.tension_only(k, c, 1e-3, 0.0) == pytest.approx(100.0)


def test_the_lumped_chains_symbolic_bump_stops_are_the_bump_stop_law():
    up, down, ks, k, c = 0.02, 0.03, 5e4, 7e3, 40.0
    law = _stop_law(up, down, ks)
    for u, ut in zip(U, RATE):
        symbolic = _value(law(None, 0.0, 0, R(u), R(ut), R(k), R(c), R(0.0)))
        one_home = k * u + c * ut + laws.bump_stop(ks, u, up, 1.0) + laws.bump_stop(ks, u, -down, -1.0)
        assert symbolic == pytest.approx(one_home, rel=1e-15, abs=1e-12)
    assert any(u > up for u in U) and any(u < -down for u in U)  # both stops were reached


def test_the_mechanical_head_suspensions_symbolic_stops_are_the_bump_stop_law():
    h = MechanicalHead(stiffness=6e3, damping=20.0, travel_up=0.025, travel_down=0.02, stop_stiffness=8e4)
    preload = 60.0
    law = _mechanical_law(preload, h)
    for u, ut in zip(U, RATE):
        symbolic = _value(law(None, 0.0, 0, R(u), R(ut), R(0.0), R(0.0), R(0.0)))
        one_home = (-preload + h.stiffness * u + h.damping * ut + laws.bump_stop(h.stop_stiffness, u, h.travel_up, 1.0)
                    + laws.bump_stop(h.stop_stiffness, u, -h.travel_down, -1.0))
        assert symbolic == pytest.approx(one_home, rel=1e-15, abs=1e-12)


@pytest.mark.parametrize("law", [ContactLaw(), ContactLaw(stiffness=2e5, exponent=1.5, damping=30.0)])
def test_the_contact_modules_law_and_the_tangent_are_the_penalty_law(law):
    """contact_force is the law's force; the tangent the compiled Newton uses is its derivative."""
    for gap, rate in zip(rng.uniform(-2e-3, 4e-3, 200), rng.uniform(-2.0, 2.0, 200)):
        f, dfdg = laws.penalty_contact(law.stiffness, law.exponent, law.damping, gap, rate)
        assert f == contact_force(law, gap, rate) and f >= 0.0
        if f > 0 and gap > 1e-6:
            h = 1e-8
            fd = (contact_force(law, gap + h, rate) - contact_force(law, gap - h, rate)) / (2 * h)
            assert dfdg == pytest.approx(fd, rel=1e-5)
        elif f == 0:
            assert dfdg == 0.0


@pytest.mark.parametrize("name", ["penalty_contact", "tension_only", "bump_stop", "alpha_predict", "alpha_correct"])
def test_numba_compiles_each_law_to_the_same_numbers(name):
    fn = getattr(laws, name)
    compiled = njit(fn)
    n = fn.__code__.co_argcount
    for _ in range(100):
        args = tuple(rng.uniform(-1.0, 1.0, n))
        if name == "bump_stop":
            args = args[:3] + (float(np.sign(args[3]) or 1.0),)
        coefficients = laws.alpha_coefficients(1e-3, *laws.generalized_alpha(abs(args[0])))  # a real scheme's
        if name == "alpha_predict":
            args = args[:4] + (1e-3,) + coefficients[:6]
        if name == "alpha_correct":
            args = args[:4] + coefficients[6:]
        assert compiled(*args) == fn(*args)


@pytest.mark.parametrize("rho", [0.0, 0.5, 1.0])
def test_the_generalized_alpha_update_is_second_order_on_an_oscillator(rho):
    """x'' = -w^2 x stepped with alpha_predict / alpha_correct (x at t_n+1 solved exactly, the
    scheme's equation M x_n+1 + K q_n+1 = 0): the fitted order of the error at t = 1.25 s, where
    the wave crosses zero (so the phase error shows; at a crest it would be second order in the
    phase), is 2."""
    w = 2 * np.pi
    am, af, beta, gamma = laws.generalized_alpha(rho)
    errors, steps, end = [], [0.025, 0.0125, 0.00625, 0.003125], 1.25
    for h in steps:
        q, v, acc = 1.0, 0.0, -w * w
        a = acc
        co = laws.alpha_coefficients(h, am, af, beta, gamma)
        for _ in range(int(round(end / h))):
            qs, vs, ast = laws.alpha_predict(q, v, a, acc, h, *co[:6])
            x = -w * w * qs / (1.0 + w * w * co[7])  # x + w^2 (q* + beta' x) = 0
            q, v, a = laws.alpha_correct(qs, vs, ast, x, *co[6:])
            acc = x
        errors.append(abs(q - np.cos(w * end)))
    rate = np.polyfit(np.log(steps), np.log(errors), 1)[0]
    assert rate == pytest.approx(2.0, abs=0.15), (rate, errors)


def test_the_compiled_steps_update_loops_are_the_generalized_alpha_update():
    """The compiled step writes alpha_predict / alpha_correct out in its vectorised loops (calling
    them there measured slower): the same numbers to the bit, coordinate by coordinate."""
    from pantocat.solver.fast import records, step

    n, h = 257, 1e-3
    co = laws.alpha_coefficients(h, *laws.generalized_alpha(0.5))
    p = records.Params(h, *co, 1e-6, 5e4, 1.0, 0.0)
    q, v, a, acc = (rng.normal(size=n) for _ in range(4))
    s = records.State(q.copy(), v.copy(), a.copy(), acc.copy(), np.zeros(n), np.zeros(n), np.zeros(n),
                      np.zeros(n), np.zeros(n))
    f0, c = rng.normal(size=n), np.zeros(n)
    step.predict_vectors(p, s, f0, c)
    want = [laws.alpha_predict(*z, h, *co[:6]) for z in zip(q, v, a, acc)]
    assert np.array_equal(np.array(want), np.column_stack([s.qs, s.vs, s.a_star])) and np.array_equal(c, -f0)
    x = rng.normal(size=n)
    s.acc[:] = x
    fused = records.State(*(arr.copy() for arr in s))
    assert step._update(p, s)
    want = [laws.alpha_correct(*z, *co[6:]) for z in zip(fused.qs, fused.vs, fused.a_star, x)]
    assert np.array_equal(np.array(want), np.column_stack([s.q, s.v, s.a]))
    assert step._update_predict(p, fused, f0, c)  # the fused pass: the update, then the next predictor
    again = records.State(*(arr.copy() for arr in s))
    step.predict_vectors(p, again, f0, c)
    assert all(np.array_equal(getattr(fused, f), getattr(again, f)) for f in ("q", "v", "a", "qs", "vs", "a_star"))
