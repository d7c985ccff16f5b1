"""Parameter studies of the HumanSeatVibration FMU on a Dask cluster: a full
factorial design, a Latin hypercube, or a stochastic population of occupants
(thesis 7.4), each point one FMPy simulation under the thesis's reference sweep.

    python tools/parameter_study.py --design factorial --factor occupant.mass=60,90 --factor seat.type=1,2
    python tools/parameter_study.py --design lhs --n 40 --factor seat.cushion.stiffness_factor=0.5,2
    python tools/parameter_study.py --design population --n 100 --scheduler tcp://scheduler:8786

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
METRICS = ["comfort.a_w", "comfort.vdv", "comfort.seat_ratio", "comfort.class", "comfort.pelvis.a_w"]
# Thesis Table 3.1: the eleven volunteers' body mass and stature.
POPULATION = {"occupant.mass": (74.6, 9.4), "occupant.stature": (1.81, 0.071)}


def parse_factor(text):
    name, _, levels = text.partition("=")
    values = [float(v) for v in levels.split(",") if v]
    if not name or len(values) < 2:
        raise argparse.ArgumentTypeError(f"--factor wants name=level,level[,...], got {text!r}")
    return name, values


def design(kind, factors, n, seed):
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
    columns = {name: rng.normal(mean, std, n) for name, (mean, std) in POPULATION.items()}
    return [{name: float(column[i]) for name, column in columns.items()} for i in range(n)]


def run_point(fmu, point, signal, fixed):
    """One simulation; returns (metrics, error) and never raises."""
    from fmpy import simulate_fmu
    errors = []

    def logger(component, instance, status, category, message):
        if status >= 2:  # discard, error, fatal: the FMU says why
            errors.append(message.decode(errors="replace") if isinstance(message, bytes) else str(message))

    try:
        result = simulate_fmu(fmu, start_values={**fixed, **point}, input=signal, output=METRICS,
                              stop_time=float(signal["time"][-1]), output_interval=0.005, logger=logger)
        return {name: float(result[name][-1]) for name in METRICS}, ""
    except Exception as e:  # the FMU's refusal or a failed step, reported per point
        return {}, " | ".join(errors) or f"{type(e).__name__}: {e}"


def main(argv=None):
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--design", choices=["factorial", "lhs", "population"], default="factorial")
    parser.add_argument("--factor", type=parse_factor, action="append", default=[])
    parser.add_argument("--n", type=int, default=20, help="points of an lhs or population design")
    parser.add_argument("--seed", type=int, default=1)
    parser.add_argument("--seat", type=int, default=2, help="seat.type: 1 rigid, 2 standard car seat")
    parser.add_argument("--duration", type=float, default=60.0, help="seconds of the reference sweep")
    parser.add_argument("--scheduler", help="address of an existing Dask scheduler")
    parser.add_argument("--workers", type=int, default=2, help="local cluster size without --scheduler")
    parser.add_argument("--fmu", default=str(REPOSITORY / "fmu" / "HumanSeatVibration.fmu"))
    parser.add_argument("--out", type=Path, default=Path("parameter_study.csv"))
    args = parser.parse_args(argv)
    if args.design != "population" and not args.factor:
        parser.error(f"a {args.design} design needs at least one --factor")

    from dask.distributed import Client, LocalCluster, as_completed
    points = design(args.design, args.factor, args.n, args.seed)
    signal = reference_sweep(args.duration)
    fixed = {"occupant.model": 2, "seat.type": args.seat}
    cluster = None if args.scheduler else LocalCluster(n_workers=args.workers, threads_per_worker=1, processes=True,
                                                        dashboard_address=None)
    with Client(args.scheduler or cluster) as client:
        futures = {client.submit(run_point, args.fmu, point, signal, fixed, pure=False): i for i, point in enumerate(points)}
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
        writer.writerow(["point", *names, *METRICS, "error"])
        for i, (point, (metrics, error)) in enumerate(zip(points, results)):
            writer.writerow([i, *(point[n] for n in names), *(metrics.get(m, "") for m in METRICS), error])
    failed = [(i, error) for i, (_, error) in enumerate(results) if error]
    print(f"wrote {args.out}: {len(points) - len(failed)} of {len(points)} points ran")
    for i, error in failed:
        print(f"  point {i} {points[i]} failed: {error}")
    return 0


if __name__ == "__main__":
    sys.exit(main())
