"""Input signals and response analysis for the FMPy tests."""

import numpy as np


def input_table(name, t, values):
    """A structured array as FMPy's simulate_fmu takes it for `input`."""
    signal = np.zeros(len(t), dtype=[("time", np.float64), (name, np.float64)])
    signal["time"] = t
    signal[name] = values
    return signal


def sine_amplitude(t, y, f_hz):
    """Amplitude of the f_hz component by a least-squares fit of a cos + b sin + c."""
    w = 2 * np.pi * f_hz
    basis = np.column_stack([np.cos(w * t), np.sin(w * t), np.ones_like(t)])
    (a, b, _), *_ = np.linalg.lstsq(basis, y, rcond=None)
    return float(np.hypot(a, b))


def thesis_transmissibility(parameters, seat, f_hz):
    """|H(j 2 pi f)| of thesis section 3.5 for seat "rigid" or "standard"."""
    m, k_p, c_p = parameters["m_p_kg"], parameters["k_p_N_m"], parameters["c_p_Ns_m"]
    k_f, c_f = parameters["k_f_N_m"], parameters["c_f_Ns_m"]
    k, c = (k_p, c_p) if seat == "rigid" else (k_p * k_f / (k_p + k_f), c_p * c_f / (c_p + c_f))
    s = 2j * np.pi * f_hz
    return abs((c * s + k) / (m * s**2 + c * s + k))


def frf_magnitude(x, y, fs, segment=4000):
    """|H1| = |G_xy| / G_xx by Welch averaging (periodic Hann, 75 % overlap)."""
    window = np.hanning(segment + 1)[:-1]
    starts = range(0, len(x) - segment + 1, segment // 4)
    gxx = sum(np.abs(np.fft.rfft(window * x[s:s + segment])) ** 2 for s in starts)
    gxy = sum(np.conj(np.fft.rfft(window * x[s:s + segment])) * np.fft.rfft(window * y[s:s + segment]) for s in starts)
    return np.fft.rfftfreq(segment, 1 / fs), np.abs(gxy) / gxx
