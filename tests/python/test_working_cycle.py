"""The working cycle (gantrycrane.cosim.working, issue 23): the packaged FMU driven as an
operator drives it through a pick-up from the ground, a lift, a ZV-shaped traverse, a
set-down, a release and the return with the empty hook, under a 10 m/s side wind; in libcosim
and in the fmpy master, which must agree bit for bit. The numbers are those of
docs/operating-events.md."""

import functools
import math

import numpy as np
import pytest

from gantrycrane.cosim import working

G = 9.81
LOAD, HOOK = working.LOAD, working.HOOK


@functools.lru_cache(maxsize=None)
def cycle(master, h, fmu):
    run = {"libcosim": working.run_libcosim, "fmpy": working.run_fmpy}[master](h, fmu)
    return run, working.metrics(run)


def check(m):
    # The hook at the load on the ground, the load hanging, the empty hook at the end.
    assert abs(m["tension_on_ground"] - HOOK * G) < 0.02 * HOOK * G, m["tension_on_ground"]
    assert abs(m["tension_hanging"] - (LOAD + HOOK) * G) < 0.02 * (LOAD + HOOK) * G
    assert abs(m["tension_end"] - HOOK * G) < 0.02 * HOOK * G, m["tension_end"]
    # Set down: the ground carries the load's weight.
    assert abs(m["ground_force_set_down"] - LOAD * G) < 0.02 * LOAD * G
    # The load travelled the traverse, to the swing's few millimetres at the set-down.
    assert abs(m["load_travel"] - working.TROLLEY[1]) < 0.02, m["load_travel"]
    # The cycle ends when the return's ZV-shaped move does: its start, 14 s of trapezoid and
    # half the 5 m pendulum's period.
    end = working.MOVES["return"] + 14.0 + working.pendulum_period(5.0) / 2
    assert abs(m["cycle_time"] - end) < 0.011, m["cycle_time"]
    # The side wind's mean swing of the hanging load is atan(F / m g); the ZV shaper leaves
    # the traverse's own swing (along X) small.
    drag = 0.5 * 1.225 * 1.2 * 4.0 * working.INPUTS["wind.speed"] ** 2
    assert m["swing_max_y"] < 2.2 * math.atan(drag / ((LOAD + HOOK) * G))
    assert m["swing_after_traverse"] < 0.01 and m["swing_after_return"] < 0.01
    assert m["buffer_force_max"] == 0.0
    assert abs(m["balance_residual"]) < 1e-4 * m["work_moved"], m["balance_residual"]


def test_the_working_cycle_in_libcosim_and_fmpy_at_10_ms(fmu):
    run, m = cycle("libcosim", 0.01, fmu)
    fmpy, _ = cycle("fmpy", 0.01, fmu)
    for name in working.RECORD:
        assert np.array_equal(fmpy[name][1:], run[name][1:]), name
    check(m)
    # The lift-off: the ground lets the load go 5 cm into the lift, and it does not touch
    # again before the set-down.
    t = run["time"]
    lifted = (t > 9.0) & (t < 57.0)
    assert np.all(run["payload.groundForce"][lifted] == 0.0)


@pytest.mark.deep
def test_the_working_cycle_at_1_ms_in_both_masters_agrees_with_10_ms(fmu):
    run, m = cycle("libcosim", 0.001, fmu)
    fmpy, _ = cycle("fmpy", 0.001, fmu)
    assert np.array_equal(fmpy["payload.groundForce"][1:], run["payload.groundForce"][1:])
    check(m)
    _, coarse = cycle("libcosim", 0.01, fmu)
    for key in ("tension_hanging", "ground_force_set_down", "cycle_time"):
        assert abs(m[key] - coarse[key]) < 1e-3 * abs(coarse[key]), key
