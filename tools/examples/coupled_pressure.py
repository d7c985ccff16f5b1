"""Vibration drives pressure: the HumanSeatVibration FMU (multibody occupant on
the rigid seat) under the thesis's section 3.2 swept sine, its seat
acceleration feeding the ButtocksPressure FMU, both driven by FMPy. Prints how
the maximum pressure, contact area and shear vary per frequency band (with the
rms rate of change of the maximum pressure, thesis section 1.1.1) and plots them.

    python tools/examples/coupled_pressure.py [--duration 60] [--seat rigid|standard] [--material 1|2|3] [--out DIR]

On the standard car seat the full sweep drives the seat surface to 1.5 g at the
4 Hz resonance, beyond the quasi-static pressure model's 8 m/s2 (the FMU refuses
it); shorter runs fit (--duration 30 ends at 2.7 Hz).

Needs the packaged FMUs (`cargo run --release -- export`) and the CLI binary
(`cargo build --release`), which writes the reference sweep.
"""

import argparse
import sys
from pathlib import Path

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402
import numpy as np  # noqa: E402
from fmpy import simulate_fmu  # noqa: E402

sys.path.insert(0, str(Path(__file__).resolve().parents[1]))
from reference_sweep import reference_sweep  # noqa: E402

REPOSITORY = Path(__file__).resolve().parents[2]
FMUS = REPOSITORY / "fmu"
STEP_S = 0.005  # the thesis's 200 Hz
PRESSURE_OUTPUTS = ["pressure.max", "contact.area", "shear.max", "shear.min", "seat.force_z"]
BANDS_HZ = [0.5, 1.0, 2.0, 3.0, 4.0, 5.0, 6.0, 8.0, 10.0, 12.0, 15.0]


SWEEP_S, SWEEP_HZ = 60.0, (0.5, 15.0)  # the reference sweep; --duration cuts it short


def sweep_frequency(t):
    """Instantaneous frequency of the exponential reference sweep (thesis section 3.2)."""
    f_start, f_end = SWEEP_HZ
    return f_start * (f_end / f_start) ** (np.clip(t, 0.0, SWEEP_S) / SWEEP_S)


SEATS = {"rigid": 1, "standard": 2}


def coupled(duration, seat, material):
    """Seat acceleration from the vibration FMU, then the pressure FMU on it."""
    signal = reference_sweep(duration)
    vibration = simulate_fmu(str(FMUS / "HumanSeatVibration.fmu"), start_values={"occupant.model": 2, "seat.type": SEATS[seat]},
                             input=signal, output=["seat.surface.acc_z"], stop_time=duration, output_interval=STEP_S)
    acc = vibration["seat.surface.acc_z"]
    drive = np.array(list(zip(vibration["time"], acc)), dtype=[("time", np.float64), ("seat.acc_z", np.float64)])
    pressure = simulate_fmu(str(FMUS / "ButtocksPressure.fmu"),
                            start_values={"seat.cushion.material": material, "input.acc_z_range": 1.01 * np.abs(acc).max(),
                                          "input.acc_z_samples": 2, "input.tilt_range": 0.0},
                            input=drive, output=PRESSURE_OUTPUTS, stop_time=duration, output_interval=STEP_S)
    return vibration, pressure


def bands(pressure):
    """Per sweep-frequency band: ranges of the outputs and rms d(pressure.max)/dt."""
    t = pressure["time"]
    f = sweep_frequency(t)
    rate = np.gradient(pressure["pressure.max"], t)
    rows = []
    for lo, hi in zip(BANDS_HZ[:-1], BANDS_HZ[1:]):
        inside = (f >= lo) & (f < hi)
        if inside.sum() < 2:
            continue
        span = {name: np.ptp(pressure[name][inside]) for name in PRESSURE_OUTPUTS}
        rows.append((lo, hi, span, np.sqrt(np.mean(rate[inside] ** 2))))
    return rows


def main():
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--duration", type=float, default=60.0)
    parser.add_argument("--seat", choices=SEATS, default="rigid")
    parser.add_argument("--material", type=int, default=2, help="1 rigid, 2 thesis soft cushion, 3 seat foam")
    parser.add_argument("--out", type=Path, default=Path("."))
    args = parser.parse_args()
    vibration, pressure = coupled(args.duration, args.seat, args.material)
    print(f"seat acceleration up to {np.abs(vibration['seat.surface.acc_z']).max():.2f} m/s2; "
          f"maximum pressure {pressure['pressure.max'].min() / 1e3:.1f}-{pressure['pressure.max'].max() / 1e3:.1f} kPa")
    print(f"{'band Hz':>11} {'max p range kPa':>16} {'area range cm2':>15} {'rms dp/dt kPa/s':>16}")
    for lo, hi, span, rate in bands(pressure):
        print(f"{lo:5.1f}-{hi:<5.1f} {span['pressure.max'] / 1e3:16.2f} {span['contact.area'] * 1e4:15.1f} {rate / 1e3:16.1f}")
    fig, axes = plt.subplots(3, 1, figsize=(8, 7), sharex=True)
    axes[0].plot(vibration["time"], vibration["seat.surface.acc_z"], lw=0.4)
    axes[0].set_ylabel("seat acc. (m/s2)")
    axes[1].plot(pressure["time"], pressure["pressure.max"] / 1e3, lw=0.4)
    axes[1].set_ylabel("max pressure (kPa)")
    axes[2].plot(pressure["time"], pressure["contact.area"] * 1e4, lw=0.4)
    axes[2].set_ylabel("contact area (cm2)")
    axes[2].set_xlabel("time (s); the sweep rises from 0.5 to 15 Hz")
    fig.tight_layout()
    args.out.mkdir(parents=True, exist_ok=True)
    fig.savefig(args.out / "coupled_pressure.png", dpi=120)
    print(f"wrote {args.out / 'coupled_pressure.png'}")


if __name__ == "__main__":
    main()
