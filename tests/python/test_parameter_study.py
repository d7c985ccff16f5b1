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


def test_pressure_design_settles_each_point_and_reports_the_refused_one(tmp_path):
    """ButtocksPressure on the rigid surface (35 mm mesh): a heavier occupant
    presses harder; an out-of-range mass is a failed point with the reason."""
    out = tmp_path / "pressure.csv"
    result = subprocess.run([sys.executable, str(TOOL), "--model", "pressure", "--factor", "occupant.mass=60,90,500",
                             "--set", "seat.cushion.material=1", "--set", "mesh.element_size=0.035",
                             "--workers", "2", "--out", str(out)],
                            capture_output=True, text=True, check=True)
    rows = {float(r["occupant.mass"]): r for r in csv.DictReader(out.open())}
    assert "occupant.mass = 500 kg is outside its range" in rows[500.0]["error"]
    light, heavy = rows[60.0], rows[90.0]
    assert not light["error"] and not heavy["error"]
    assert float(heavy["seat.force_z"]) > 1.3 * float(light["seat.force_z"]) > 0
    assert float(heavy["pressure.max"]) > float(light["pressure.max"])
    assert "2 of 3 points ran" in result.stdout


def test_latin_hypercube_puts_one_point_in_every_stratum():
    sys.path.insert(0, str(TOOL.parent))
    from parameter_study import design
    points = design("lhs", [("seat.cushion.stiffness_factor", [0.5, 2.0]), ("occupant.mass", [50.0, 100.0])], 10, seed=3)
    for name, (lo, hi) in [("seat.cushion.stiffness_factor", (0.5, 2.0)), ("occupant.mass", (50.0, 100.0))]:
        strata = np.floor((np.array([p[name] for p in points]) - lo) / (hi - lo) * 10)
        assert sorted(strata) == list(range(10)), name
