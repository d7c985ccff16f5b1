"""The FMI cross-check files written by `seatcomfort export`: valid by FMPy's
checks for vendor repositories, and FMPy reproduces the reference result."""

import numpy as np
from fmpy import simulate_fmu
from fmpy.cross_check.validate_vendor_repo import validate_test_fmu
from fmpy.util import read_csv, read_ref_opt_file

from conftest import REPOSITORY

MODEL = "HumanSeatVibration"


def model_dir():
    dirs = list((REPOSITORY / "fmu" / "cross-check" / "fmus" / "2.0" / "cs" / "linux64" / "seatcomfort").glob(f"*/{MODEL}"))
    assert len(dirs) == 1, dirs
    return dirs[0]


def test_cross_check_files_pass_fmpy_validation():
    assert validate_test_fmu(str(model_dir())) == []


def test_fmpy_reproduces_the_reference_result():
    d = model_dir()
    opts = read_ref_opt_file(str(d / f"{MODEL}_ref.opt"))
    reference = read_csv(str(d / f"{MODEL}_ref.csv"))
    result = simulate_fmu(str(d / f"{MODEL}.fmu"), start_time=opts["StartTime"], stop_time=opts["StopTime"],
                          output_interval=opts["StepSize"], input=read_csv(str(d / f"{MODEL}_in.csv")),
                          output=list(reference.dtype.names[1:]))
    for name in reference.dtype.names[1:]:
        ours = np.interp(reference["time"], result["time"], result[name])
        scale = np.ptp(reference[name])
        assert np.max(np.abs(ours - reference[name])) <= 2e-3 * scale, name
