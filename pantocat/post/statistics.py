"""EN 50317 / EN 50318 contact-force statistics over an analysis section."""
from __future__ import annotations

from dataclasses import asdict, dataclass

import numpy as np

FILTER_ORDER = 4  # Butterworth, applied forward and backward (zero phase)


@dataclass(frozen=True)
class ForceStatistics:
    mean_N: float
    std_N: float
    stat_max_N: float    # mean + 3 sigma
    stat_min_N: float    # mean - 3 sigma
    max_N: float         # actual max of the filtered force
    min_N: float         # actual min of the filtered force
    contact_loss_pct: float  # share of time with zero raw force

    def as_dict(self) -> dict[str, float]:
        return asdict(self)


def lowpass(force: np.ndarray, dt: float, cutoff_hz: float = 20.0) -> np.ndarray:
    """Zero-phase low-pass filter: Butterworth, forward-backward, as ``scipy.signal.butter(...,
    output="sos")`` and ``sosfiltfilt`` compute it (tests/post/test_statistics.py checks them against
    each other). Written out because importing scipy.signal costs 0.4-2.7 s (its import decorates
    hundreds of functions' docstrings), more than a fast run's whole dynamics."""
    nyquist = 0.5 / dt
    x = np.asarray(force, dtype=float)
    if cutoff_hz >= nyquist:
        return x.copy()
    return sosfiltfilt(butterworth_lowpass(FILTER_ORDER, cutoff_hz / nyquist), x)


def butterworth_lowpass(order: int, wn: float) -> np.ndarray:
    """Second-order sections (rows b0 b1 b2 a0 a1 a2) of a digital Butterworth low-pass, cutoff wn
    as a fraction of the Nyquist frequency: the analogue prototype's poles, pre-warped, through the
    bilinear transform; the zeros at z = -1, the gain in the first section, poles nearest the unit
    circle last."""
    p = -np.exp(1j * np.pi * np.arange(-order + 1, order, 2) / (2 * order))
    warped = 4.0 * np.tan(np.pi * wn / 2.0)
    p = warped * p
    k = warped ** order * np.real(1.0 / np.prod(4.0 - p))
    pz = (4.0 + p) / (4.0 - p)
    pz = pz[np.argsort(np.abs(pz))]
    sos = np.array([[1.0, 2.0, 1.0, 1.0, -2.0 * r.real, abs(r) ** 2] if abs(r.imag) > 1e-14 else
                    [1.0, 1.0, 0.0, 1.0, -r.real, 0.0]  # odd order: the real pole
                    for r in pz if r.imag >= -1e-14])
    sos[0, :3] *= k
    return sos


def _sosfilt(sos: np.ndarray, x: np.ndarray, zi: np.ndarray) -> np.ndarray:
    """Direct form II transposed, section after section."""
    y = x.copy()
    for (b0, b1, b2, _, a1, a2), (z0, z1) in zip(sos, zi):
        out = np.empty_like(y)
        for n, xn in enumerate(y.tolist()):
            yn = b0 * xn + z0
            z0 = b1 * xn - a1 * yn + z1
            z1 = b2 * xn - a2 * yn
            out[n] = yn
        y = out
    return y


def sosfiltfilt(sos: np.ndarray, x: np.ndarray) -> np.ndarray:
    """Forward-backward filtering with odd extension at both ends and steady-state initial
    conditions (scipy.signal.sosfiltfilt's defaults)."""
    ntaps = 2 * len(sos) + 1 - min(int(np.sum(sos[:, 2] == 0)), int(np.sum(sos[:, 5] == 0)))
    edge = 3 * ntaps
    if x.shape[0] <= edge:
        raise ValueError(f"The length of the input vector x must be greater than padlen, which is {edge}.")
    ext = np.concatenate([2 * x[0] - x[edge:0:-1], x, 2 * x[-1] - x[-2:-(edge + 2):-1]])
    zi, scale = np.empty((len(sos), 2)), 1.0
    for i, (b0, b1, b2, _, a1, a2) in enumerate(sos):  # lfilter_zi of each section, scaled by the gain before it
        zi[i] = scale * np.linalg.solve([[1.0 + a1, -1.0], [a2, 1.0]], [b1 - a1 * b0, b2 - a2 * b0])
        scale *= (b0 + b1 + b2) / (1.0 + a1 + a2)
    y = _sosfilt(sos, ext, zi * ext[0])
    y = _sosfilt(sos, y[::-1], zi * y[-1])[::-1]
    return y[edge:-edge]


def in_section(position: np.ndarray, section: tuple[float, float]) -> np.ndarray:
    return (position >= section[0]) & (position <= section[1])


def force_statistics(time: np.ndarray, force: np.ndarray, position: np.ndarray,
                     section: tuple[float, float], cutoff_hz: float = 20.0) -> ForceStatistics:
    """Statistics of a contact force signal while the strip is in the section.

    The whole signal is filtered first and then cut, so the section's ends see no filter transient.
    """
    dt = float(np.median(np.diff(time)))
    sel = in_section(position, section)
    if sel.sum() < 10:
        raise ValueError(f"only {int(sel.sum())} samples in the analysis section {section}")
    filtered = lowpass(force, dt, cutoff_hz)[sel]
    raw = np.asarray(force)[sel]
    mean, std = float(filtered.mean()), float(filtered.std())
    return ForceStatistics(mean, std, mean + 3 * std, mean - 3 * std, float(filtered.max()), float(filtered.min()),
                           float(100.0 * np.mean(raw <= 0.0)))


def max_uplift_at_supports(support_x: np.ndarray, uplift: np.ndarray, section: tuple[float, float]) -> float:
    """Largest rise (m) of the contact wire at a support of the section, over the whole run."""
    sel = (support_x >= section[0] - 1e-9) & (support_x <= section[1] + 1e-9)
    if not sel.any():
        return float("nan")
    return float(np.max(uplift[:, sel]))
