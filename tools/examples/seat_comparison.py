"""Compare seats under a user's own floor signal with FMPy: band-limited random
vertical vibration (a rough-road stand-in) on the rigid seat and the standard
car seat, with and without a seat suspension; prints the live ISO 2631-1
comfort outputs of the FMU and plots a_w over time.

    python tools/examples/seat_comparison.py [--duration 20] [--rms 1.0] [--out DIR]
"""

import argparse
from pathlib import Path

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402
import numpy as np  # noqa: E402
from fmpy import simulate_fmu  # noqa: E402

REPOSITORY = Path(__file__).resolve().parents[2]
VARIANTS = {
    "rigid seat": {"seat.type": 1},
    "car seat": {"seat.type": 2},
    "car seat on a suspension": {"seat.type": 2, "seat.suspension": 2, "seat.suspension.stiffness": 1.0e4,
                                 "seat.suspension.damping": 1375.0},
}


def random_floor(duration, rms, seed=2631):
    """Gaussian noise band-limited to 1-20 Hz (FFT mask), scaled to `rms` m/s2, at 200 Hz."""
    t = np.arange(0.0, duration, 0.005)
    spectrum = np.fft.rfft(np.random.default_rng(seed).standard_normal(len(t)))
    f = np.fft.rfftfreq(len(t), 0.005)
    spectrum[(f < 1.0) | (f > 20.0)] = 0.0
    a = np.fft.irfft(spectrum, len(t))
    signal = np.zeros(len(t), dtype=[("time", np.float64), ("floor.acc_z", np.float64)])
    signal["time"], signal["floor.acc_z"] = t, a * rms / a.std()
    return signal


def main():
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--duration", type=float, default=20.0)
    parser.add_argument("--rms", type=float, default=1.0)
    parser.add_argument("--out", type=Path, default=Path("."))
    args = parser.parse_args()
    signal = random_floor(args.duration, args.rms)
    fig, ax = plt.subplots(figsize=(8, 4))
    print(f"{'variant':>26} {'a_w':>6} {'VDV':>6} {'SEAT %':>7} {'class':>5}")
    for label, values in VARIANTS.items():
        result = simulate_fmu(str(REPOSITORY / "fmu" / "HumanSeatVibration.fmu"),
                              start_values={"occupant.model": 2, **values}, input=signal,
                              output=["comfort.a_w", "comfort.vdv", "comfort.seat_ratio", "comfort.class"],
                              stop_time=float(signal["time"][-1]), output_interval=0.005)
        print(f"{label:>26} {result['comfort.a_w'][-1]:6.2f} {result['comfort.vdv'][-1]:6.2f} "
              f"{100 * result['comfort.seat_ratio'][-1]:7.0f} {result['comfort.class'][-1]:5d}")
        ax.plot(result["time"], result["comfort.a_w"], label=label)
    ax.set_xlabel("time [s]")
    ax.set_ylabel("comfort.a_w [m/s2]")
    ax.legend()
    args.out.mkdir(parents=True, exist_ok=True)
    figure = args.out / "seat_comparison.png"
    fig.savefig(figure, dpi=100)
    print(f"wrote {figure}")


if __name__ == "__main__":
    main()
