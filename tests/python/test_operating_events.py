"""Operating events through fmpy, as a user drives them (docs/operating-events.md): an emergency
stop as a Boolean input signal, a side wind as Real input signals, a buffer and a release as
parameters and a Boolean input."""

import math

import numpy as np
import fmpy

H = 0.01


def signal(names_types, rows):
    """An fmpy input signal: a structured array with a time column and one column per input."""
    dtype = [("time", np.float64)] + list(names_types)
    return np.array(rows, dtype=dtype)


def test_an_emergency_stop_signal_brings_the_default_move_to_rest(fmu):
    # The default move (trolley at 2 m/s, gantry at 0.9 m/s at t = 3 s), the stop from 3 s:
    # the trolley rests 2 m on at 5 s (1 m/s^2), the gantry 0.81 m on at 4.8 s (0.5 m/s^2).
    stop = signal([("emergencyStop", np.bool_)], [(0.0, False), (3.0, False), (3.0, True), (10.0, True)])
    free = fmpy.simulate_fmu(fmu, stop_time=10.0, output_interval=H,
                             output=["trolley.s", "trolley.v", "gantry.y", "gantry.v"])
    run = fmpy.simulate_fmu(fmu, stop_time=10.0, output_interval=H, input=stop,
                            output=["trolley.s", "trolley.v", "gantry.y", "gantry.v"])
    at = lambda r, t: int(round(t / H))
    k3 = at(run, 3.0)
    assert run["trolley.v"][k3] == free["trolley.v"][k3]
    v_t, v_g = run["trolley.v"][k3], run["gantry.v"][k3]
    assert abs(v_t - 2.0) < 1e-9 and abs(v_g - 0.9) < 1e-9
    for name, v0, decel in [("trolley", v_t, 1.0), ("gantry", v_g, 0.5)]:
        rest = 3.0 + v0 / decel
        after = slice(at(run, rest) + 1, None)
        assert np.all(np.abs(run[f"{name}.v"][after]) < 1e-12), name
        position = run["trolley.s" if name == "trolley" else "gantry.y"]
        expected = position[k3] + v0 * v0 / (2 * decel)
        assert np.all(np.abs(position[after] - expected) < 1e-9), name


def test_a_side_wind_signal_holds_the_load_downwind(fmu):
    # 10 m/s towards +Y rising over 60 s on a 4 m^2 load at C_d 1.2: the load at rest at
    # atan(294 N / 3924 N) = 0.0748 rad towards +Y (the crane at rest).
    wind = signal([("wind.speed", np.float64), ("wind.direction", np.float64)],
                  [(0.0, 0.0, math.pi / 2), (60.0, 10.0, math.pi / 2), (90.0, 10.0, math.pi / 2)])
    start = {"trolley.mode": 0, "gantry.mode": 0, "hoist.rate0": 0.0, "trolley.s0": 6.0,
             "wind.payloadArea": 4.0}
    run = fmpy.simulate_fmu(fmu, stop_time=90.0, output_interval=H, input=wind,
                            start_values=start, output=["payload.thetaX", "payload.thetaY", "wind.work"])
    tail = run[int(60.0 / H):]
    expected = math.atan(0.5 * 1.225 * 1.2 * 4.0 * 100.0 / (400.0 * 9.81))
    assert abs(np.mean(tail["payload.thetaY"]) - expected) < 3e-3 * expected
    assert abs(np.mean(tail["payload.thetaX"])) < 1e-6
    assert run["wind.work"][-1] > 0.0


def test_a_release_signal_leaves_the_hook_and_the_girder_springs_up(fmu):
    # 1000 kg on a 50 kg hook at mid-span, released at 1 s: the tension falls to the hook's
    # weight and the girder rises past where it would rest with the hook alone.
    start = {"trolley.mode": 0, "gantry.mode": 0, "hoist.rate0": 0.0, "trolley.s0": 6.0,
             "payload.mass": 1000.0, "hook.mass": 50.0}
    attached = signal([("payload.attached", np.bool_)],
                      [(0.0, True), (1.0, True), (1.0, False), (4.0, False)])
    run = fmpy.simulate_fmu(fmu, stop_time=4.0, output_interval=0.001, step_size=0.001,
                            input=attached, start_values=start,
                            output=["cable.tension", "midspan.z", "energy.released"])
    hook_only = fmpy.simulate_fmu(fmu, stop_time=0.001, output_interval=0.001, step_size=0.001,
                                  start_values={**start, "payload.mass": 0.0},
                                  output=["midspan.z"])
    unloaded = hook_only["midspan.z"][0]
    loaded = run["midspan.z"][0]
    assert abs(run["cable.tension"][500] - 1050 * 9.81) < 0.01 * 1050 * 9.81
    assert abs(np.mean(run["cable.tension"][2000:]) - 50 * 9.81) < 0.03 * 50 * 9.81
    # (the default damping fit, to the 0.96 Hz sways, damps the girder's mode by about 15 %)
    assert np.max(run["midspan.z"][1000:]) > unloaded + 0.5 * (unloaded - loaded)
    assert run["energy.released"][-1] > 0.0


def test_a_buffer_stops_a_force_driven_trolley_within_its_stroke(fmu):
    # The trolley force-driven towards the end at 150 N for 1 s (200 kg, no payload), then
    # coasting into a 50 kN/m buffer: it stays within the 0.1 m stroke and comes back slower.
    start = {"trolley.mode": 4, "trolley.mass": 200.0, "payload.mass": 0.0, "gantry.mode": 0,
             "hoist.rate0": 0.0, "trolley.s0": 10.5, "buffer.trolleyStiffness": 5e4,
             "buffer.trolleyStroke": 0.1}
    # (a repeated time is a step in fmpy's input signals; between rows it interpolates)
    push = signal([("trolley.forceIn", np.float64)],
                  [(0.0, 150.0), (1.0, 150.0), (1.0, 0.0), (4.5, 0.0)])
    run = fmpy.simulate_fmu(fmu, stop_time=4.5, output_interval=H, input=push,
                            start_values=start,
                            output=["trolley.s", "trolley.v", "trolley.bufferForce"])
    assert np.max(run["trolley.s"]) < 12.0
    assert np.min(run["trolley.bufferForce"]) < -1000.0
    impact = np.max(run["trolley.v"])
    assert run["trolley.v"][-1] < 0.0 and -run["trolley.v"][-1] < impact
