"""Modal damping of a flexible body's modal coordinates (flexible_body.modal_damping): every
eigenmode of (K, M) gets the damping ratio asked for, and an undamped body has no damping matrix."""
import numpy as np
import pytest

from pantocat.pantograph.flexible_body import modal_damping


def test_each_mode_gets_the_damping_ratio():
    rng = np.random.default_rng(3)
    a, b = rng.normal(size=(6, 6)), rng.normal(size=(6, 6))
    k, m = a @ a.T + 6 * np.eye(6), b @ b.T + 6 * np.eye(6)
    d = modal_damping(k, m, 0.02)
    lam, phi = np.linalg.eig(np.linalg.solve(m, k))
    for i in range(6):
        v, w = phi[:, i].real, np.sqrt(lam[i].real)
        # the mode's own damping ratio: v^T D v / (2 w v^T M v)
        assert (v @ d @ v) / (2 * w * (v @ m @ v)) == pytest.approx(0.02, rel=1e-8)
    assert np.allclose(d, d.T)
    assert np.allclose(modal_damping(k, m, 0.0), 0.0)
