"""The multibody occupant (occupant.model = multibody) driven by FMPy."""

import sys

import numpy as np
import pytest
from fmpy import simulate_fmu

SEATS = {"rigid": 1, "standard": 2}
MULTIBODY = 2
G = 9.81


@pytest.mark.parametrize("seat", SEATS)
def test_settled_occupant_rests_and_the_floor_carries_occupant_and_seat(vibration_fmu, seat):
    result = simulate_fmu(vibration_fmu, start_values={"occupant.model": MULTIBODY, "seat.type": SEATS[seat]},
                          output=["pelvis.rel_disp_z", "seat.mount.force_z", "floor.feet.force_z",
                                  "spine.L3L4.force_z", "spine.C0C1.force_z"],
                          stop_time=1.0, output_interval=0.01)
    assert np.max(np.abs(result["pelvis.rel_disp_z"])) < 1e-6
    seat_mass = 0.0 if seat == "rigid" else 11.68 + 9.18  # thesis Table 2.2
    carried = result["seat.mount.force_z"][-1] - result["floor.feet.force_z"][-1]
    assert carried == pytest.approx((75.7 + seat_mass) * G, rel=1e-3)
    # Compression (negative) larger in the lumbar spine than at the head (thesis 4.3).
    assert result["spine.L3L4.force_z"][-1] < result["spine.C0C1.force_z"][-1] < 0.0


def test_vertical_sine_moves_the_occupant_and_results_are_finite(vibration_fmu):
    t = np.arange(0.0, 4.0, 0.005)
    signal = np.array(list(zip(t, 2.0 * np.sin(2 * np.pi * 4.0 * t))), dtype=[("time", np.float64), ("floor.acc_z", np.float64)])
    names = ["pelvis.acc_z", "T1.acc_z", "head.acc_z", "seat.surface.acc_z", "spine.L3L4.force_x"]
    result = simulate_fmu(vibration_fmu, start_values={"occupant.model": MULTIBODY, "seat.type": 2}, input=signal,
                          output=names, stop_time=4.0, output_interval=0.005)
    for name in names:
        assert np.all(np.isfinite(result[name])), name
    steady = result["time"] > 2.0
    # Near the car seat's 3.5 Hz resonance the body amplifies the floor motion.
    assert np.max(np.abs(result["head.acc_z"][steady])) > 2.0


@pytest.fixture(scope="module")
def sweep():
    """The thesis 3.2 reference sweep as the project's CLI writes it (tools/reference_sweep.py)."""
    from conftest import REPOSITORY
    sys.path.insert(0, str(REPOSITORY / "tools"))
    from reference_sweep import reference_sweep
    return reference_sweep()


def test_an_occupant_falling_through_the_seat_ends_the_run_with_the_reason(vibration_fmu, sweep):
    """The car seat with its backrest 0.35 rad more upright leaves the occupant without back
    support; the reference sweep tips it over forward off the cushion. The step that finds it fallen
    is discarded with the reason logged, debug logging off."""
    messages = []
    with pytest.raises(Exception):
        simulate_fmu(vibration_fmu, start_values={"occupant.model": MULTIBODY, "seat.type": SEATS["standard"],
                                                  "seat.backrest.angle_change": -0.35},
                     input=sweep, output=["head.acc_z"], stop_time=60.0, output_interval=0.005,
                     logger=lambda component, instance, status, category, message: messages.append((status, message.decode())))
    assert any(status == 2 and "fell through the seat" in message for status, message in messages), messages


def shake(fmu, seat, signal):
    t = signal["time"]
    names = ["pelvis.acc_z", "T1.acc_z", "head.acc_z", "spine.L3L4.force_z", "spine.L3L4.force_x"]
    result = simulate_fmu(fmu, start_values={"occupant.model": MULTIBODY, "seat.type": SEATS[seat]}, input=signal,
                          output=names, stop_time=60.0, output_interval=0.005)
    floor = np.interp(result["time"], t, signal["floor.acc_z"])
    return result, floor


def transmissibility(source, response):
    """|H| from `source` to `response` over the thesis's linear domain, 2-11 Hz."""
    from signals import frf_magnitude
    f, h = frf_magnitude(source, response, 200.0)
    band = (f >= 2.0) & (f <= 11.0)
    return f[band], h[band]


def peak_hz(source, response):
    f, h = transmissibility(source, response)
    return f[np.argmax(h)]


def within_a_factor_two(value, target):
    return target / 2.0 <= value <= 2.0 * target


def valleys(f, h, band, depth):
    """Indices of the local minima of h in `band` at least `depth` below the
    curve on either side (topographic prominence, as the harness finds extrema)."""
    def rim(k, indices):
        top = h[k]
        for i in indices:
            if h[i] < h[k]:
                break
            top = max(top, h[i])
        return top
    return [k for k in range(1, len(h) - 1)
            if band[0] <= f[k] <= band[1] and h[k] < h[k - 1] and h[k] <= h[k + 1]
            and min(rim(k, range(k - 1, -1, -1)), rim(k, range(k + 1, len(h)))) - h[k] >= depth]


def test_sweep_peaks_and_spinal_load_through_fmpy(vibration_fmu, thesis, sweep):
    """The Chapter 3-4 targets but the rigid pelvis-to-head peaks (`seatcomfort
    shaker` prints all of them), with FMPy's own FRFs."""
    loads = thesis["spinal_loads_ch4"]["L3_L4_max"]
    rigid, floor = shake(vibration_fmu, "rigid", sweep)
    assert 6.5 <= peak_hz(floor, rigid["pelvis.acc_z"]) <= 9.0
    assert 4.0 <= peak_hz(floor, rigid["head.acc_z"]) <= 6.0
    f, head = transmissibility(floor, rigid["head.acc_z"])
    minima = valleys(f, head, (6.0, 8.5), 0.1 * head.max())
    assert minima
    assert head[np.argmin(np.abs(f - 11.0))] > head[minima[0]], "no rise toward 11-13 Hz"
    assert within_a_factor_two(rigid["spine.L3L4.force_x"].max(), loads["rigid_seat"]["shear_N"])
    assert -rigid["spine.L3L4.force_z"].min() == pytest.approx(loads["rigid_seat"]["compression_N"], rel=0.25)
    rigid_floor = floor
    car, floor = shake(vibration_fmu, "standard", sweep)
    for name in ["pelvis.acc_z", "T1.acc_z", "head.acc_z"]:
        assert 3.0 <= peak_hz(floor, car[name]) <= 4.0, name
        # The car seat's first peak is higher than the rigid seat's (thesis 3.6).
        assert transmissibility(floor, car[name])[1].max() > transmissibility(rigid_floor, rigid[name])[1].max(), name
    assert 4.0 <= peak_hz(car["pelvis.acc_z"], car["T1.acc_z"]) <= 6.0
    f, head = transmissibility(floor, car["head.acc_z"])
    assert head[f > 6.0].max() < np.interp(2.0, f, head)
    assert -car["spine.L3L4.force_z"].min() == pytest.approx(loads["standard_car_seat"]["compression_N"], rel=0.25)
    assert within_a_factor_two(-car["spine.L3L4.force_x"].min(), loads["standard_car_seat"]["shear_N"])


def test_live_comfort_on_a_rigid_seat_sees_the_floor_at_the_seat_surface(vibration_fmu):
    """On a rigid seat the sit-bar moves with the floor: SEAT = 100 %; the pelvis,
    near its resonance, amplifies (thesis 3.4)."""
    from signals import input_table
    t = np.arange(0.0, 10.0, 0.001)
    signal = input_table("floor.acc_z", t, np.sin(2 * np.pi * 6.0 * t))
    names = ["comfort.seat_ratio", "comfort.pelvis.seat_ratio", "comfort.a_w", "comfort.pelvis.a_w", "comfort.class"]
    result = simulate_fmu(vibration_fmu, start_values={"occupant.model": MULTIBODY, "seat.type": SEATS["rigid"]}, input=signal,
                          output=names, stop_time=10.0, output_interval=0.01)
    assert result["comfort.seat_ratio"][-1] == pytest.approx(1.0, rel=0.02)
    assert result["comfort.pelvis.seat_ratio"][-1] > 1.2
    assert result["comfort.pelvis.a_w"][-1] > result["comfort.a_w"][-1] > 0.5
    assert result["comfort.class"][-1] >= 1
