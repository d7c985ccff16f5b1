"""tools/parameter_study.py on a local Dask cluster of two workers."""

import csv
import subprocess
import sys

import numpy as np

from conftest import REPOSITORY

TOOL = REPOSITORY / "tools" / "parameter_study.py"


def test_factorial_design_runs_on_two_workers_and_reports_failed_points(tmp_path):
    out = tmp_path / "study.csv"
    result = subprocess.run([sys.executable, str(TOOL), "--design", "factorial", "--factor", "occupant.mass=60,90,500",
                             "--factor", "seat.type=1,2", "--duration", "4", "--workers", "2", "--out", str(out)],
                            capture_output=True, text=True, check=True)
    rows = list(csv.DictReader(out.open()))
    assert len(rows) == 6
    failed = [r for r in rows if r["error"]]
    assert [float(r["occupant.mass"]) for r in failed] == [500.0, 500.0]
    assert all("occupant.mass = 500 kg is outside its range" in r["error"] for r in failed)
    ran = [r for r in rows if not r["error"]]
    assert all(float(r["comfort.a_w"]) > 0 for r in ran)
    assert "4 of 6 points ran" in result.stdout and "point 4" in result.stdout


def test_latin_hypercube_puts_one_point_in_every_stratum():
    sys.path.insert(0, str(TOOL.parent))
    from parameter_study import design
    points = design("lhs", [("seat.cushion.stiffness_factor", [0.5, 2.0]), ("occupant.mass", [50.0, 100.0])], 10, seed=3)
    for name, (lo, hi) in [("seat.cushion.stiffness_factor", (0.5, 2.0)), ("occupant.mass", (50.0, 100.0))]:
        strata = np.floor((np.array([p[name] for p in points]) - lo) / (hi - lo) * 10)
        assert sorted(strata) == list(range(10)), name
