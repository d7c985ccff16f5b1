"""The FMPy examples in tools/examples run as a new user would run them."""

import re
import subprocess
import sys

from conftest import REPOSITORY

EXAMPLES = REPOSITORY / "tools" / "examples"


def run(script, *args):
    result = subprocess.run([sys.executable, str(EXAMPLES / script), *args], capture_output=True, text=True, check=True)
    return result.stdout


def test_vibration_sweep_example_reports_comfort_and_plots(tmp_path):
    out = run("vibration_sweep.py", "--duration", "15", "--out", str(tmp_path))
    a_w = float(re.search(r"a_w ([0-9.]+) m/s2", out).group(1))
    assert 0.1 < a_w < 10.0, out
    assert (tmp_path / "vibration_sweep_standard.png").stat().st_size > 10_000


def test_seat_comparison_example_shows_the_suspension_isolating(tmp_path):
    out = run("seat_comparison.py", "--duration", "10", "--out", str(tmp_path))
    rows = {line[:26].strip(): line[26:].split() for line in out.splitlines() if line[:26].strip() in
            ("rigid seat", "car seat", "car seat on a suspension")}
    assert len(rows) == 3, out
    assert float(rows["car seat on a suspension"][0]) < float(rows["car seat"][0]), out
    assert (tmp_path / "seat_comparison.png").stat().st_size > 10_000


def test_full_car_ride_example_reports_comfort_and_plots(tmp_path):
    out = run("full_car_ride.py", "--road-class", "B", "--speed", "15", "--duration", "4", "--out", str(tmp_path))
    a_w = float(re.search(r"road class B at 54 km/h for 4 s: a_w ([0-9.]+) m/s2", out).group(1))
    assert 0.05 < a_w < 2.0, out
    assert (tmp_path / "full_car_ride.png").stat().st_size > 10_000


def test_coupled_pressure_example_reports_bands_and_plots(tmp_path):
    """Rigid surface (a fast initialization); 20 s of the sweep reach 1.5 Hz."""
    out = run("coupled_pressure.py", "--duration", "20", "--material", "1", "--out", str(tmp_path))
    bands = re.findall(r"^\s*([0-9.]+)-([0-9.]+)\s+([0-9.]+)\s+([0-9.]+)\s+([0-9.]+)$", out, re.M)
    assert [b[:2] for b in bands] == [("0.5", "1.0"), ("1.0", "2.0")], out
    assert all(float(b[2]) > 0.0 and float(b[4]) > 0.0 for b in bands), out
    assert (tmp_path / "coupled_pressure.png").stat().st_size > 10_000
