import numpy as np
import pytest

from pantocat.post.statistics import force_statistics, lowpass, max_uplift_at_supports


def test_lowpass_keeps_5hz_removes_50hz_without_phase_shift():
    dt = 1e-3
    t = np.arange(0, 4, dt)
    slow, fast = 30 * np.sin(2 * np.pi * 5 * t), 30 * np.sin(2 * np.pi * 50 * t)
    out = lowpass(100 + slow + fast, dt, 20.0)
    mid = slice(500, -500)  # away from the ends
    np.testing.assert_allclose(out[mid], (100 + slow)[mid], atol=0.6)  # zero phase: no lag


def test_statistics_of_a_known_signal():
    dt = 1e-3
    t = np.arange(0, 3, dt)
    speed = 80.0
    force = 120 + 30 * np.sin(2 * np.pi * 4 * t)
    st = force_statistics(t, force, speed * t, (40.0, 200.0))
    assert st.mean_N == pytest.approx(120, abs=0.3)
    assert st.std_N == pytest.approx(30 / np.sqrt(2), rel=0.01)
    assert st.stat_max_N == pytest.approx(st.mean_N + 3 * st.std_N)
    assert st.max_N == pytest.approx(150, abs=0.5) and st.min_N == pytest.approx(90, abs=0.5)
    assert st.contact_loss_pct == 0.0


def test_contact_loss_counts_zero_force_in_the_section_only():
    dt = 1e-3
    t = np.arange(0, 2, dt)
    x = 100 * t
    force = np.full_like(t, 100.0)
    force[(x > 50) & (x < 60)] = 0.0      # 10 m loss inside a 100 m section
    force[x < 20] = 0.0                  # and some outside it
    st = force_statistics(t, force, x, (50.0, 150.0))
    assert st.contact_loss_pct == pytest.approx(10.0, abs=0.2)


def test_max_uplift_only_at_supports_of_the_section():
    sx = np.array([0.0, 60.0, 120.0, 180.0])
    up = np.array([[0.09, 0.01, 0.02, 0.08], [0.0, 0.05, 0.03, 0.0]])
    assert max_uplift_at_supports(sx, up, (60.0, 120.0)) == pytest.approx(0.05)


@pytest.mark.parametrize("order", [1, 3, 4, 6])
@pytest.mark.parametrize("wn", [0.04, 0.3])
def test_the_filter_is_scipys_butterworth_sosfiltfilt(order, wn):
    """The low-pass is written out (scipy.signal's import costs seconds): same sections' response
    and the same filtered signal as scipy.signal to round-off."""
    signal = pytest.importorskip("scipy.signal")
    from pantocat.post.statistics import butterworth_lowpass, sosfiltfilt
    ours, theirs = butterworth_lowpass(order, wn), signal.butter(order, wn, output="sos")
    w = np.linspace(0.0, np.pi, 64)
    assert np.allclose(np.abs(signal.sosfreqz(ours, w)[1]), np.abs(signal.sosfreqz(theirs, w)[1]), atol=1e-12)
    x = 100.0 + np.random.default_rng(order).normal(size=500).cumsum()
    assert np.max(np.abs(sosfiltfilt(ours, x) - signal.sosfiltfilt(theirs, x))) < 1e-9 * np.max(np.abs(x))
