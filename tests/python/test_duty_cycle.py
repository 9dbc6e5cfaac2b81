"""The duty cycle of the force-causal drive system (gantrycrane.cosim.force.duty, issue 15):
hoist 2 m up, traverse 12 m with the ZV shaper, lower 2 m, return; run by libcosim at 10 ms
and 1 ms and by the fmpy master from the same structure file. The numbers are those of
docs/drive-system.md."""

import functools

import numpy as np
import pytest

from gantrycrane.cosim.force import duty

G = 9.81
PAYLOAD, LIFT = 400.0, 2.0  # kg, m: OspSystemStructure.xml and duty.VALUES


@pytest.fixture(scope="session")
def fmu_dir(fmu):
    import pathlib

    return str(pathlib.Path(fmu).parent)


@pytest.fixture(scope="session")
def rating(fmu_dir):
    return duty.ratings(fmu_dir)


@pytest.fixture(scope="session")
def hoist(fmu_dir):
    """CraneDriveTrain's hoist: r / N [m], eta_m, eta_r."""
    start = duty.drive_train_start(fmu_dir)
    return (start["hoist.radius"] / start["hoist.gearRatio"], start["hoist.efficiencyMotoring"],
            start["hoist.efficiencyRegenerating"])


@functools.lru_cache(maxsize=None)
def libcosim_cycle(h, fmu_dir):
    """The cycle in libcosim at step h: (run, metrics), once per session."""
    run = duty.run("libcosim", h, fmu_dir)
    return run, duty.metrics(run, duty.ratings(fmu_dir))


# The 1 ms runs (10 s of libcosim) are in the deep tier, which .ci/run runs too: the first tier
# stays within its 10 minutes.
@pytest.fixture(scope="session", params=[0.01, pytest.param(0.001, marks=pytest.mark.deep)],
                ids=["10ms", "1ms"])
def cycle(request, fmu_dir):
    return (request.param, *libcosim_cycle(request.param, fmu_dir))


def test_the_cycle_hoists_traverses_lowers_and_returns_on_target(cycle):
    h, run, m = cycle
    print(f"h = {h}: trolley {m['trolley_far']:.6f} -> {m['trolley_end']:.6f} m, "
          f"cable {m['cable_short']:.6f} -> {m['cable_end']:.6f} m")
    t, s, r = run["time"], run["crane.trolley.s"], run["crane.hoist.length"]
    # Measured (10 ms / 1 ms): trolley 0.41 / 0.83 mm short of 13 m and 1.2 mm past 1 m (the
    # speed loop's integrated error, kpos = 0); the cable within 5e-6 / 3e-6 m of 3 m and 1e-6 m
    # of 5 m (its integral settles the hoist's missing force). Bounds 3-5x those.
    assert abs(m["trolley_far"] - 13.0) < 2.5e-3 and abs(m["trolley_end"] - 1.0) < 5e-3
    assert abs(m["cable_short"] - 3.0) < 2e-5 and abs(m["cable_end"] - 5.0) < 5e-6
    # The order of the cycle: up before the traverse, down before the return.
    at = lambda x, t0: x[np.searchsorted(t, t0)]  # noqa: E731
    assert abs(at(r, duty.TRAVERSE) - 3.0) < 0.03 and abs(at(s, duty.TRAVERSE) - 1.0) < 0.005
    assert abs(at(s, duty.HOIST_DOWN[0]) - 13.0) < 0.005 and abs(at(r, duty.RETURN) - 5.0) < 0.03
    assert m["gantry_drift"] < 1e-6  # measured 0: nothing pulls the held gantry along Y


def test_the_motors_stay_inside_their_rating_and_the_hoist_carries_the_payloads_weight(cycle, hoist):
    _, _, m = cycle
    ratio, eta_m, _ = hoist
    for axis, a in m["axes"].items():
        # The drive train clamps at the peak torque: below it by a margin, the envelope
        # never bound.
        assert a["peak_torque"] < 0.9 * a["peak_rating"], f"{axis} reached its torque limit"
        assert a["rms_torque"] <= a["rated_torque"], f"{axis} runs hotter than its continuous rating"
    # Most of the cycle the hoist holds the payload: its RMS torque is m_P g r / N (efficiency
    # 1 at standstill), the lift and the lowering taking more and less by 1/eta_m and eta_r.
    holding = PAYLOAD * G * ratio
    print(f"hoist RMS / holding - 1 {m['axes']['hoist']['rms_torque'] / holding - 1:.2e}, gantry drift "
          f"{m['gantry_drift']:.1e} m, crane stored {m['crane_stored']:.2f} J, losses {m['drive_losses']:.0f} J")
    # measured 2.0e-4 / -9.3e-5 (10 ms / 1 ms); 5x
    assert abs(m["axes"]["hoist"]["rms_torque"] / holding - 1.0) < 1e-3
    assert m["axes"]["hoist"]["peak_torque"] > holding / eta_m


def test_the_hoist_draws_the_lift_over_its_efficiency_and_gets_it_back_times_the_other(cycle, hoist):
    _, _, m = cycle
    _, eta_m, eta_r = hoist
    hoist = m["axes"]["hoist"]
    lift = PAYLOAD * G * LIFT
    print(f"hoist drawn {hoist['drawn']:.0f} J (m g dh / eta_m = {lift / eta_m:.0f}), "
          f"regenerated {hoist['regenerated']:.0f} J (m g dh eta_r = {lift * eta_r:.0f})")
    # Measured: drawn +0.09 % / -0.08 % (10 ms / 1 ms: the kinetic energy of payload and drum,
    # less the efficiency's blend to 1 near standstill), regenerated +0.43 % / +0.15 %; 3x and 2x.
    assert abs(hoist["drawn"] / (lift / eta_m) - 1.0) < 3e-3
    assert abs(hoist["regenerated"] / (lift * eta_r) - 1.0) < 0.01
    # The traverse and its return: the trolley's kinetic energy is drawn and mostly given back.
    trolley = m["axes"]["trolley"]
    assert 0.0 < trolley["regenerated"] < trolley["drawn"]
    # Over the whole cycle the drives lose energy both ways; the crane ends where it started.
    assert m["drive_losses"] > 0.2 * lift
    assert abs(m["crane_stored"]) < 3.0  # measured 0.94 / 0.39 J, the residual swing; 3x


def test_the_cranes_energy_account_closes_over_the_cycle(cycle):
    h, _, m = cycle
    print(f"h = {h}: residual {m['balance_residual']:.3e} J of {m['work_moved']:.0f} J moved")
    # measured 1.3e-5 / 6.7e-8 of the work (first order in h, the Jacobi coupling); 4x at 10 ms
    assert abs(m["balance_residual"]) < 5e-5 * m["work_moved"]


def test_the_shaper_leaves_little_swing_after_each_move_at_both_lengths(cycle, fmu_dir, rating):
    h, _, m = cycle
    if h != 0.01:
        pytest.skip("the unshaped run at 10 ms")
    values = {sim: dict(v) for sim, v in duty.VALUES.items()}
    values["drives"]["shaper.type"] = 0
    unshaped = duty.metrics(duty.system.run_libcosim(
        stop_time=duty.CYCLE_TIME, step=h, fmu_dir=fmu_dir, values=values, record=duty.RECORD), rating)
    print(f"swing after the traverse / return: ZV {m['swing_after_traverse']:.4f} / "
          f"{m['swing_after_return']:.4f}, unshaped {unshaped['swing_after_traverse']:.4f} / "
          f"{unshaped['swing_after_return']:.4f} rad")
    for after in ("swing_after_traverse", "swing_after_return"):
        # Measured: 0.044 and 0.083 of the unshaped swing.
        assert m[after] < 0.15 * unshaped[after], after


@pytest.mark.deep
def test_10_ms_and_1_ms_agree(fmu_dir):
    a, b = (libcosim_cycle(h, fmu_dir)[1] for h in (0.01, 0.001))
    print(f"net {a['net'] / b['net'] - 1:.2e}, RMS trolley {a['axes']['trolley']['rms_torque'] / b['axes']['trolley']['rms_torque'] - 1:.2e}, "
          f"hoist {a['axes']['hoist']['rms_torque'] / b['axes']['hoist']['rms_torque'] - 1:.2e}, end {a['trolley_end'] - b['trolley_end']:.1e} m")
    # Measured: net energy 0.09 % apart, RMS torques 2.2 % (trolley) and 3e-4 (hoist), the
    # trolley's end 6e-6 m; bounds 2-5x (the coupling error, first order in h).
    assert abs(a["net"] / b["net"] - 1.0) < 3e-3
    for axis in ("trolley", "hoist"):
        assert abs(a["axes"][axis]["rms_torque"] / b["axes"][axis]["rms_torque"] - 1.0) < 0.03
    assert abs(a["trolley_end"] - b["trolley_end"]) < 3e-5


@pytest.mark.parametrize("h", [0.01, pytest.param(0.001, marks=pytest.mark.deep)], ids=["10ms", "1ms"])
def test_the_fmpy_master_runs_the_same_cycle_bit_for_bit(h, fmu_dir):
    cosim, run = libcosim_cycle(h, fmu_dir)[0], duty.run("fmpy", h, fmu_dir)
    for name in ("crane.trolley.s", "crane.hoist.length", "crane.payload.thetaX",
                 "train.hoist.motorTorque", "train.energy.drawn"):
        np.testing.assert_array_equal(run[name][1:], cosim[name][1:], err_msg=name)


@pytest.mark.deep
def test_the_coupling_error_is_first_order_in_the_step(fmu_dir):
    # A Jacobi coupling holds every input over a step: its error is first order in h, so the
    # 5 ms run lies 4/9 of the way from the 1 ms run to the 10 ms one (measured: the residual
    # swing after the return 0.0063, 0.0076 and 0.0095 rad).
    s1, s10 = (libcosim_cycle(h, fmu_dir)[1]["swing_after_return"] for h in (0.001, 0.01))
    rating = duty.ratings(fmu_dir)
    s5 = duty.metrics(duty.run("libcosim", 0.005, fmu_dir), rating)["swing_after_return"]
    print(f"swing after the return: {s1:.5f} (1 ms), {s5:.5f} (5 ms), {s10:.5f} (10 ms)")
    assert abs(s5 - (s1 + (s10 - s1) * 4.0 / 9.0)) < 0.1 * (s10 - s1)
