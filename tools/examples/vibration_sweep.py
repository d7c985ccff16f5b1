"""Drive the HumanSeatVibration FMU with FMPy the way the thesis's shaker did
(section 3.2 swept sine), read the accelerations and the live ISO 2631-1
comfort outputs, and plot them.

    python tools/examples/vibration_sweep.py [--seat standard|rigid] [--duration 60] [--out DIR]

Needs the packaged FMU (`cargo run --release -- export`) and the CLI binary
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
SEATS = {"rigid": 1, "standard": 2}
OUTPUTS = ["pelvis.acc_z", "T1.acc_z", "head.acc_z", "seat.surface.acc_z", "spine.L3L4.force_z",
           "comfort.a_w", "comfort.vdv", "comfort.seat_ratio", "comfort.class"]


def main():
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--seat", choices=SEATS, default="standard")
    parser.add_argument("--duration", type=float, default=60.0)
    parser.add_argument("--out", type=Path, default=Path("."))
    args = parser.parse_args()
    signal = reference_sweep(args.duration)
    result = simulate_fmu(str(REPOSITORY / "fmu" / "HumanSeatVibration.fmu"),
                          start_values={"occupant.model": 2, "seat.type": SEATS[args.seat]},
                          input=signal, output=OUTPUTS, stop_time=args.duration, output_interval=0.005)
    print(f"{args.seat} seat after {args.duration:g} s of the reference sweep:")
    print(f"  a_w {result['comfort.a_w'][-1]:.2f} m/s2, VDV {result['comfort.vdv'][-1]:.2f} m/s1.75, "
          f"SEAT {100 * result['comfort.seat_ratio'][-1]:.0f} %, comfort class {result['comfort.class'][-1]}")
    print(f"  peak L3-L4 compression {-result['spine.L3L4.force_z'].min():.0f} N")

    fig, (top, bottom) = plt.subplots(2, 1, sharex=True, figsize=(9, 6))
    for name in ["seat.surface.acc_z", "pelvis.acc_z", "head.acc_z"]:
        top.plot(result["time"], result[name], label=name, linewidth=0.6)
    top.set_ylabel("acceleration [m/s2]")
    top.legend(loc="upper left")
    bottom.plot(result["time"], result["comfort.a_w"], label="comfort.a_w")
    bottom.set_xlabel("time [s]")
    bottom.set_ylabel("a_w [m/s2]")
    bottom.legend(loc="upper left")
    args.out.mkdir(parents=True, exist_ok=True)
    figure = args.out / f"vibration_sweep_{args.seat}.png"
    fig.savefig(figure, dpi=100)
    print(f"wrote {figure}")


if __name__ == "__main__":
    main()
