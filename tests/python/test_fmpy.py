"""The packaged HumanSeatVibration FMU as FMPy sees and drives it."""

import subprocess
import sys
from pathlib import Path

import numpy as np
import pytest
from fmpy import read_model_description, simulate_fmu
from fmpy.fmi1 import FMICallException
from fmpy.validation import validate_fmu

from conftest import logged_slave
from signals import input_table, sine_amplitude, thesis_transmissibility

SEATS = {"rigid": 1, "standard": 2}
SETTLE_S = 15.0  # several decay times of the lightly damped car-seat mode


@pytest.mark.parametrize("model", ["HumanSeatVibration", "FullCar", "Road", "ButtocksPressure"])
def test_fmpy_validate_finds_no_problems(vibration_fmu, model):
    fmu = str(Path(vibration_fmu).with_name(f"{model}.fmu"))
    assert validate_fmu(fmu) == []
    fmpy_cli = Path(sys.executable).with_name("fmpy")
    result = subprocess.run([str(fmpy_cli), "validate", fmu], capture_output=True, text=True)
    assert "No problems found" in result.stdout, result.stdout + result.stderr


def test_model_description_carries_units_ranges_and_descriptions(vibration_fmu):
    md = read_model_description(vibration_fmu)
    units = {u.name for u in md.unitDefinitions}
    for v in md.modelVariables:
        assert v.description, v.name
        if v.type == "Real":
            assert v.unit in units, v.name
        if v.causality == "parameter" and v.type == "Real":
            assert v.min is not None and v.max is not None, v.name
    assert md.coSimulation.canInterpolateInputs
    assert md.coSimulation.canGetAndSetFMUstate and md.coSimulation.canSerializeFMUstate


def simulate_sine(fmu, seat, f_hz, step):
    stop = SETTLE_S + 5.0 / f_hz
    t = np.arange(0.0, stop + 2 * step, 1e-3)
    signal = input_table("floor.acc_z", t, np.sin(2 * np.pi * f_hz * t))
    # FMPy 0.3.32 cannot pass input derivatives (its buffer has a fixed size of 9),
    # so the input is held over each 1 ms step; that costs at most 4e-4 at 15 Hz.
    result = simulate_fmu(fmu, start_values={"seat.type": SEATS[seat]}, input=signal, output=["pelvis.acc_z"],
                          stop_time=stop, output_interval=step)
    steady = result["time"] >= SETTLE_S
    return sine_amplitude(result["time"][steady], result["pelvis.acc_z"][steady], f_hz)


@pytest.mark.parametrize("seat", SEATS)
def test_steady_state_sine_response_matches_the_thesis_formula(vibration_fmu, thesis, seat):
    parameters = thesis["analytical_models_ch3"]["parameters"]
    errors = {}
    for f_hz in [0.5, 1, 2, 3, 4, 5, 6, 8, 10, 12, 15]:
        ratio = simulate_sine(vibration_fmu, seat, f_hz, 1e-3)
        expected = thesis_transmissibility(parameters, seat, f_hz)
        errors[f_hz] = ratio / expected - 1
    print(f"{seat}: relative FRF error per frequency:", {f: f"{e:+.2e}" for f, e in errors.items()})
    assert max(abs(e) for e in errors.values()) < 0.01, errors


def test_results_agree_for_output_intervals_from_1_to_20_ms(vibration_fmu):
    # A staircase that changes every 20 ms: every interval dividing 20 ms feeds the
    # FMU the same signal, so any difference would come from the FMU's stepping.
    t_steps = np.arange(0.0, 4.02, 0.02)
    a = 2.0 * np.sin(2 * np.pi * 3 * t_steps) + np.sin(2 * np.pi * 7 * t_steps)
    t = np.repeat(t_steps, 2)[1:]
    signal = input_table("floor.acc_z", t, np.repeat(a, 2)[:-1])
    runs = {}
    for interval in [0.001, 0.002, 0.004, 0.005, 0.01, 0.02]:
        result = simulate_fmu(vibration_fmu, input=signal, output=["pelvis.acc_z", "seat.force_z"], stop_time=4.0,
                              output_interval=interval)
        on_grid = np.isclose(np.round(result["time"] / 0.02) * 0.02, result["time"], atol=1e-9)
        runs[interval] = result[on_grid]
    reference = runs[0.001]
    for interval, run in runs.items():
        assert len(run) == len(reference)
        for name in ["pelvis.acc_z", "seat.force_z"]:
            scale = np.max(np.abs(reference[name] - np.mean(reference[name])))
            deviation = np.max(np.abs(run[name] - reference[name])) / scale
            assert deviation < 1e-3, f"{name} at {interval} s differs by {deviation:.2e} of its amplitude"


STATE_SCRIPT = r"""
import sys, numpy as np
from fmpy import read_model_description, extract
from fmpy.fmi2 import FMU2Slave
fmu_path, mode, state_file, result_file = sys.argv[1:5]
md = read_model_description(fmu_path)
vr = {v.name: v.valueReference for v in md.modelVariables}
fmu = FMU2Slave(guid=md.guid, unzipDirectory=extract(fmu_path), modelIdentifier=md.coSimulation.modelIdentifier)
fmu.instantiate()
fmu.setupExperiment(startTime=0.0)
fmu.enterInitializationMode()
fmu.exitInitializationMode()
h = 1e-3
def run(k0, n):
    out = []
    for k in range(k0, k0 + n):
        fmu.setReal([vr["floor.acc_z"]], [3.0 * np.sin(2 * np.pi * 4.0 * k * h)])
        fmu.doStep(k * h, h)
        out.append(fmu.getReal([vr["pelvis.acc_z"]])[0])
    return out
if mode == "save":
    run(0, 1000)
    state = fmu.getFMUstate()
    open(state_file, "wb").write(bytes(fmu.serializeFMUstate(state)))
    fmu.freeFMUstate(state)
else:
    state = fmu.deSerializeFMUstate(open(state_file, "rb").read())
    fmu.setFMUstate(state)
    fmu.freeFMUstate(state)
np.save(result_file, np.array(run(1000, 1000)))
fmu.terminate()
fmu.freeInstance()
"""


def test_state_serialized_in_one_process_restores_in_another(vibration_fmu, tmp_path):
    script = tmp_path / "state.py"
    script.write_text(STATE_SCRIPT)
    state, saved, restored = tmp_path / "state.bin", tmp_path / "saved.npy", tmp_path / "restored.npy"
    for mode, result in [("save", saved), ("restore", restored)]:
        subprocess.run([sys.executable, str(script), vibration_fmu, mode, str(state), str(result)], check=True)
    assert np.array_equal(np.load(saved), np.load(restored)), "continuations differ"


def test_out_of_range_value_is_refused_and_logged(vibration_fmu):
    fmu, vr, messages = logged_slave(vibration_fmu, "HumanSeatVibration")
    fmu.setupExperiment(startTime=0.0)
    fmu.enterInitializationMode()
    with pytest.raises(FMICallException):
        fmu.setReal([vr["seat.cushion.stiffness"]], [-4700.0])
    assert any("seat.cushion.stiffness" in m and "-4700" in m for m in messages), messages
    fmu.exitInitializationMode()
    fmu.doStep(0.0, 1e-3)
    fmu.terminate()
    fmu.freeInstance()


def test_live_comfort_outputs_follow_iso_2631_for_a_sine(vibration_fmu, thesis):
    """A 5 Hz floor sine through the rigid-seat analytical occupant: the pelvis
    moves with |H| of thesis 3.5; Wk(5 Hz) = 1.039 (ISO 2631-1 Table 4)."""
    f_hz, duration = 5.0, 30.0
    t = np.arange(0.0, duration + 1e-9, 1e-3)
    signal = input_table("floor.acc_z", t, np.sin(2 * np.pi * f_hz * t))
    names = ["comfort.a_w", "comfort.vdv", "comfort.seat_ratio", "comfort.class", "comfort.mtvv"]
    result = simulate_fmu(vibration_fmu, start_values={"seat.type": SEATS["rigid"]}, input=signal, output=names,
                          stop_time=duration, output_interval=1e-3)
    h = thesis_transmissibility(thesis["analytical_models_ch3"]["parameters"], "rigid", f_hz)
    wk = 1.039
    final = {name: result[name][-1] for name in names}
    assert final["comfort.a_w"] == pytest.approx(h * wk / np.sqrt(2), rel=0.03)
    assert final["comfort.vdv"] == pytest.approx(h * wk * (3 * duration / 8) ** 0.25, rel=0.03)
    assert final["comfort.seat_ratio"] == pytest.approx(h, rel=0.03)
    assert final["comfort.mtvv"] >= final["comfort.a_w"]
    assert final["comfort.class"] == 1  # 0.315-0.63 m/s2: a little uncomfortable (thesis Table 6.1)
    assert np.all(np.diff(result["comfort.vdv"]) >= -1e-12), "VDV never decreases"
