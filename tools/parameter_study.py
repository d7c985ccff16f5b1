"""Parameter studies of either FMU on a Dask cluster: a full factorial
design, a Latin hypercube, or a stochastic population of occupants (thesis
7.4). A HumanSeatVibration point is one FMPy simulation under the thesis's
reference sweep; a ButtocksPressure point settles the occupant on the seat
and reads the pressure outputs.

    python tools/parameter_study.py --design factorial --factor occupant.mass=60,90 --factor seat.type=1,2
    python tools/parameter_study.py --design lhs --n 40 --factor seat.cushion.stiffness_factor=0.5,2
    python tools/parameter_study.py --design population --n 100 --scheduler tcp://scheduler:8786
    python tools/parameter_study.py --model pressure --factor seat.cushion.thickness=0.04,0.08 --set seat.friction=0.5

Without --scheduler a local cluster of --workers processes is started; with it,
the points run on that cluster (every worker needs this repository's FMU path
and FMPy). Results, one row per point with its parameters, metrics and error
(empty when it ran), go to --out as CSV; failed points are listed at the end.
"""

import argparse
import csv
import itertools
import sys
from pathlib import Path

import numpy as np

from reference_sweep import reference_sweep

REPOSITORY = Path(__file__).resolve().parents[1]
# Thesis Table 3.1: the eleven volunteers' body mass and stature.
VOLUNTEERS = {"occupant.mass": (74.6, 9.4), "occupant.stature": (1.81, 0.071)}
# Per --model: FMU, metrics read at the end, fixed start values, population
# (mean, standard deviation). The pressure model is static here: no input
# range is sampled, so a point costs one settling solve.
MODELS = {
    "vibration": {
        "fmu": "HumanSeatVibration.fmu",
        "metrics": ["comfort.a_w", "comfort.vdv", "comfort.seat_ratio", "comfort.class", "comfort.pelvis.a_w"],
        "fixed": {"occupant.model": 2},
        "population": VOLUNTEERS,
    },
    "pressure": {
        "fmu": "ButtocksPressure.fmu",
        "metrics": ["pressure.max", "pressure.mean", "contact.area", "pressure.spd", "shear.max", "shear.min",
                    "tissue.von_mises.tuberosities", "seat.force_z"],
        "fixed": {"input.acc_z_range": 0.0, "input.tilt_range": 0.0},
        # Body mass as above; hip breadth of British men, Pheasant (1996): 360 mm, SD 29 mm.
        "population": {"occupant.mass": VOLUNTEERS["occupant.mass"], "occupant.hip_breadth": (0.36, 0.029)},
    },
}


def parse_factor(text):
    name, _, levels = text.partition("=")
    values = [float(v) for v in levels.split(",") if v]
    if not name or len(values) < 2:
        raise argparse.ArgumentTypeError(f"--factor wants name=level,level[,...], got {text!r}")
    return name, values


def parse_setting(text):
    name, _, value = text.partition("=")
    try:
        return name, float(value)
    except ValueError:
        raise argparse.ArgumentTypeError(f"--set wants name=value, got {text!r}") from None


def design(kind, factors, n, seed, population=VOLUNTEERS):
    """The points, each a dict of FMU start values."""
    rng = np.random.default_rng(seed)
    if kind == "factorial":
        names = [name for name, _ in factors]
        return [dict(zip(names, levels)) for levels in itertools.product(*(values for _, values in factors))]
    if kind == "lhs":
        # One stratum per point and factor, strata shuffled independently; levels give the range.
        columns = {name: min(values) + (max(values) - min(values)) * (rng.permutation(n) + rng.random(n)) / n
                   for name, values in factors}
        return [{name: float(column[i]) for name, column in columns.items()} for i in range(n)]
    columns = {name: rng.normal(mean, std, n) for name, (mean, std) in population.items()}
    return [{name: float(column[i]) for name, column in columns.items()} for i in range(n)]


def run_point(fmu, point, signal, fixed, metrics):
    """One simulation (under `signal`, or a single step without one);
    returns (metrics, error) and never raises."""
    from fmpy import simulate_fmu
    errors = []

    def logger(component, instance, status, category, message):
        if status >= 2:  # discard, error, fatal: the FMU says why
            errors.append(message.decode(errors="replace") if isinstance(message, bytes) else str(message))

    try:
        stop_time = 0.01 if signal is None else float(signal["time"][-1])
        result = simulate_fmu(fmu, start_values={**fixed, **point}, input=signal, output=metrics,
                              stop_time=stop_time, output_interval=min(0.005, stop_time), logger=logger)
        return {name: float(result[name][-1]) for name in metrics}, ""
    except Exception as e:  # the FMU's refusal or a failed step, reported per point
        return {}, " | ".join(errors) or f"{type(e).__name__}: {e}"


def main(argv=None):
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--model", choices=sorted(MODELS), default="vibration",
                        help="vibration: HumanSeatVibration under the reference sweep; pressure: ButtocksPressure settled")
    parser.add_argument("--design", choices=["factorial", "lhs", "population"], default="factorial")
    parser.add_argument("--factor", type=parse_factor, action="append", default=[])
    parser.add_argument("--set", type=parse_setting, action="append", default=[], metavar="NAME=VALUE",
                        help="a start value shared by every point")
    parser.add_argument("--n", type=int, default=20, help="points of an lhs or population design")
    parser.add_argument("--seed", type=int, default=1)
    parser.add_argument("--seat", type=int, default=2, help="vibration: seat.type, 1 rigid, 2 standard car seat")
    parser.add_argument("--duration", type=float, default=60.0, help="seconds of the reference sweep")
    parser.add_argument("--scheduler", help="address of an existing Dask scheduler")
    parser.add_argument("--workers", type=int, default=2, help="local cluster size without --scheduler")
    parser.add_argument("--fmu", help="the FMU (default: this repository's fmu/ of --model)")
    parser.add_argument("--out", type=Path, default=Path("parameter_study.csv"))
    args = parser.parse_args(argv)
    if args.design != "population" and not args.factor:
        parser.error(f"a {args.design} design needs at least one --factor")

    from dask.distributed import Client, LocalCluster, as_completed
    model = MODELS[args.model]
    fmu = args.fmu or str(REPOSITORY / "fmu" / model["fmu"])
    metrics = model["metrics"]
    points = design(args.design, args.factor, args.n, args.seed, model["population"])
    if args.model == "vibration":
        signal, fixed = reference_sweep(args.duration), {**model["fixed"], "seat.type": args.seat}
    else:
        signal, fixed = None, dict(model["fixed"])
    fixed.update(args.set)
    cluster = None if args.scheduler else LocalCluster(n_workers=args.workers, threads_per_worker=1, processes=True,
                                                        dashboard_address=None)
    with Client(args.scheduler or cluster) as client:
        futures = {client.submit(run_point, fmu, point, signal, fixed, metrics, pure=False): i
                   for i, point in enumerate(points)}
        results = [None] * len(points)
        for done, future in enumerate(as_completed(futures), start=1):
            results[futures[future]] = future.result()
            print(f"\r{done}/{len(points)} points", end="", file=sys.stderr, flush=True)
        print(file=sys.stderr)
    if cluster is not None:
        cluster.close()

    names = sorted({name for point in points for name in point})
    with open(args.out, "w", newline="") as f:
        writer = csv.writer(f)
        writer.writerow(["point", *names, *metrics, "error"])
        for i, (point, (values, error)) in enumerate(zip(points, results)):
            writer.writerow([i, *(point[n] for n in names), *(values.get(m, "") for m in metrics), error])
    failed = [(i, error) for i, (_, error) in enumerate(results) if error]
    print(f"wrote {args.out}: {len(points) - len(failed)} of {len(points)} points ran")
    for i, error in failed:
        print(f"  point {i} {points[i]} failed: {error}")
    return 0


if __name__ == "__main__":
    sys.exit(main())
