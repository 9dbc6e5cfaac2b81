"""The crane's working cycle (issue 23): the packaged GantryCrane.fmu driven as an operator
drives it, the hoist and the trolley on their acceleration inputs: lower the empty hook to a
400 kg load on the ground, pick it up, lift it 3 m, traverse 12 m with a ZV input shaper,
lower it onto the ground, set it down, release it, raise the empty hook and return, under a
10 m/s side wind.

    python -m gantrycrane.cosim.working [--fmu DIR_OR_FMU] [--out out/working] [--figures DIR]

runs it in libcosim and in a plain fmpy master at communication steps of 10 ms and 1 ms (at
each step the two must agree bit for bit), prints the table of docs/operating-events.md
("The working cycle"), writes each run's CSV and `summary.json` to `--out` and the figure to
`--figures`.

The cycle (times in s; a 50 kg hook on 5 m of cable at the start, the trolley at s = 1 m of
the 14 m beam, the ground 1 m below the hook; a = 0.2 m/s², v = 0.2 m/s on the hoist, 0.5
m/s² and 1 m/s on the trolley):

    lower the empty hook 1.05 m  [0, 6.25]    5 cm past the load, its slings slack
    pick-up                      7            payload.attached true: the load rests on the ground
    lift 3.05 m                  [8, 24.25]   the load lifts off 5 cm up
    traverse +12 m, ZV           [25, 40.7]   on the 3 m pendulum
    lower 3.05 m                 [42, 58.25]  the load lands 5 cm before the end
    release                      59           payload.attached false
    raise the empty hook 1.05 m  [60, 66.25]
    return -12 m, ZV             [67, 83.2]   on the 5 m pendulum
    end                          90
    wind                         throughout   10 m/s along +Y (across the traverse) on the load
                                              (4 m², C_d 1.2) and the frame (0.2 m members)
"""

from __future__ import annotations

import argparse
import json
import math
import pathlib

import numpy as np

from .tables import SideBySide

G = 9.81
LOAD, HOOK = 400.0, 50.0  # kg
TROLLEY = (1.0, 12.0, 0.5, 1.0)  # start [m], travel [m], a [m/s^2], v [m/s]
HOIST = (0.2, 0.2)  # a [m/s^2], v [m/s]
DROP, SLACK, LIFT = 1.0, 0.05, 3.0  # m: the ground below the hook, the slings' slack, the lift
CYCLE_TIME = 90.0
PICK, RELEASE = 7.0, 59.0
MOVES = {  # start time of each move
    "lower the hook": 0.0, "lift": 8.0, "traverse": 25.0, "lower the load": 42.0,
    "raise the hook": 60.0, "return": 67.0,
}

PARAMETERS = {
    "frame.L": 14.0, "trolley.mode": 3, "trolley.s0": TROLLEY[0], "gantry.mode": 0,
    "hoist.mode": 1, "hoist.length0": 5.0, "hoist.rate0": 0.0, "payload.mass": LOAD,
    "hook.mass": HOOK, "solver.dt": 0.01,
    "wind.payloadArea": 4.0, "wind.payloadCd": 1.2, "wind.memberWidth": 0.2,
    "buffer.trolleyStroke": 0.1, "buffer.trolleyStiffness": 2e5,
}
INPUTS = {"payload.attached": False, "wind.speed": 10.0, "wind.direction": math.pi / 2}

RECORD = [
    "trolley.s", "trolley.v", "gantry.y", "hoist.length", "hoist.rate", "payload.x", "payload.y",
    "payload.z", "payload.thetaX", "payload.thetaY", "cable.tension", "payload.groundForce",
    "trolley.bufferForce", "midspan.z", "drive.trolleyForce", "drive.gantryForce",
    "drive.hoistForce", "trolley.power", "gantry.power", "hoist.power", "trolley.work",
    "gantry.work", "hoist.work", "wind.work", "energy.released", "energy.kinetic",
    "energy.strain", "energy.potential", "energy.dissipated", "base.Ry",
]


def trapezoid(t0, distance, a, v):
    """[(time, acceleration)] of a rest-to-rest move of `distance` (signed) from `t0`."""
    d, sign = abs(distance), math.copysign(1.0, distance)
    ramp = min(v / a, math.sqrt(d / a))
    cruise = (d - a * ramp * ramp) / min(v, a * ramp)
    return [(t0, sign * a), (t0 + ramp, 0.0), (t0 + ramp + cruise, -sign * a),
            (t0 + 2 * ramp + cruise, 0.0)]


def zv(profile, period):
    """The ZV shaper's profile: half of `profile` now and half a half period later, for a
    pendulum of `period` (undamped)."""
    times = sorted({t for t, _ in profile} | {t + period / 2 for t, _ in profile})

    def at(prof, t):
        value = 0.0
        for ti, ai in prof:
            if ti <= t + 1e-12:
                value = ai
        return value

    return [(t, 0.5 * at(profile, t) + 0.5 * at(profile, t - period / 2)) for t in times]


def pendulum_period(length):
    return 2 * math.pi * math.sqrt(length / G)


def events():
    """[(time, variable, value)]: the inputs the operator sets, in time order."""
    a_h, v_h = HOIST
    a_t, v_t = TROLLEY[2], TROLLEY[3]
    hook = DROP + SLACK
    out = []
    out += [(t, "hoist.accelerationIn", a) for t, a in trapezoid(MOVES["lower the hook"], hook, a_h, v_h)]
    out += [(t, "hoist.accelerationIn", a) for t, a in trapezoid(MOVES["lift"], -LIFT - SLACK, a_h, v_h)]
    short = 5.0 + hook - LIFT - SLACK
    out += [(t, "trolley.accelerationIn", a) for t, a in
            zv(trapezoid(MOVES["traverse"], TROLLEY[1], a_t, v_t), pendulum_period(short))]
    out += [(t, "hoist.accelerationIn", a) for t, a in trapezoid(MOVES["lower the load"], LIFT + SLACK, a_h, v_h)]
    out += [(t, "hoist.accelerationIn", a) for t, a in trapezoid(MOVES["raise the hook"], -hook, a_h, v_h)]
    out += [(t, "trolley.accelerationIn", a) for t, a in
            zv(trapezoid(MOVES["return"], -TROLLEY[1], a_t, v_t), pendulum_period(5.0))]
    out += [(PICK, "payload.attached", True), (RELEASE, "payload.attached", False)]
    return sorted(out, key=lambda e: e[0])


def _fmu(path):
    path = pathlib.Path(path) if path else pathlib.Path(__file__).resolve().parents[3] / "target/fmu"
    return path / "GantryCrane.fmu" if path.is_dir() else path


def hook_height(fmu):
    """payload.z at the start with the hook alone (its static equilibrium)."""
    from ..fmu import Model

    model = Model.open(fmu)
    values = {**PARAMETERS, "payload.attached": False}
    with model.instance(values, name="start", logging_on=False) as slave:
        return slave.getReal(model.refs(["payload.z"]))[0]


def parameters(fmu):
    """The cycle's parameters: the ground 1 m below the hook's start."""
    return {**PARAMETERS, "ground.z": hook_height(fmu) - DROP}


def _due(evts, t, h):
    return [e for e in evts if t - h < e[0] - 1e-9 * h <= t]


def run_fmpy(step=0.01, fmu=None):
    """The cycle in a plain fmpy master: the inputs set at the first communication point at
    or after their time, then a step; {variable: array} with "time"."""
    from ..fmu import Model

    fmu = _fmu(fmu)
    model = Model.open(fmu)
    values = {**parameters(fmu), **INPUTS}
    evts = events()
    n = int(round(CYCLE_TIME / step))
    rows = np.empty((n + 1, len(RECORD) + 1))
    refs = model.refs(RECORD)
    with model.instance(values, name="working", logging_on=False) as slave:
        rows[0] = [0.0] + list(slave.getReal(refs))
        # Communication points as libcosim has them: whole nanoseconds.
        h_ns = int(round(step * 1e9))
        for k in range(n):
            t, t_next = k * h_ns / 1e9, (k + 1) * h_ns / 1e9
            for _, name, value in _due(evts, t, step):
                model.set(slave, {name: value})
            slave.doStep(currentCommunicationPoint=t, communicationStepSize=t_next - t)
            rows[k + 1] = [t_next] + list(slave.getReal(refs))
    return _columns(rows)


def run_libcosim(step=0.01, fmu=None):
    """The cycle in libcosim (one slave, the inputs through an override manipulator);
    {variable: array} with "time" (row 0 is NaN but the time)."""
    from libcosimpy.CosimExecution import CosimExecution
    from libcosimpy.CosimLogging import CosimLogLevel, log_output_level
    from libcosimpy.CosimManipulator import CosimManipulator
    from libcosimpy.CosimObserver import CosimObserver
    from libcosimpy.CosimSlave import CosimLocalSlave

    from ..fmu import Model

    log_output_level(CosimLogLevel.ERROR)
    fmu = _fmu(fmu)
    md = Model.open(fmu)
    execution = CosimExecution.from_step_size(step_size=int(round(step * 1e9)))
    slave = execution.add_local_slave(local_slave=CosimLocalSlave(fmu_path=str(fmu), instance_name="crane"))
    observer = CosimObserver.create_last_value()
    execution.add_observer(observer=observer)
    override = CosimManipulator.create_override()
    execution.add_manipulator(manipulator=override)
    for name, value in {**parameters(fmu), **INPUTS}.items():
        v = md.variable(name)
        setter = {"Real": execution.real_initial_value, "Integer": execution.integer_initial_value,
                  "Boolean": execution.boolean_initial_value}[v.type]
        setter(slave, v.valueReference, md.coerce(name, value)[1])
    evts = events()
    refs = md.refs(RECORD)
    n = int(round(CYCLE_TIME / step))
    rows = np.full((n + 1, len(RECORD) + 1), np.nan)
    rows[:, 0] = np.arange(n + 1) * step
    for k in range(1, n + 1):
        for _, name, value in _due(evts, (k - 1) * step, step):
            v = md.variable(name)
            if v.type == "Boolean":
                override.slave_boolean_values(slave, [v.valueReference], [bool(value)])
            else:
                override.slave_real_values(slave, [v.valueReference], [float(value)])
        if not execution.step(step_count=1):
            raise RuntimeError(f"libcosim failed the step to t = {k * step} s")
        rows[k, 1:] = observer.last_real_values(slave_index=slave, variable_references=refs)
    return _columns(rows)


def _columns(rows):
    out = {"time": rows[:, 0]}
    for j, name in enumerate(RECORD):
        out[name] = rows[:, j + 1]
    return out


def _window(run, t0, t1):
    t = run["time"]
    return (t >= t0) & (t <= t1) & np.isfinite(run["trolley.s"])


def metrics(run):
    """The cycle's figures: its time, the energy per axis (delivered and taken back by the
    drives), peak buffer, braking and ground forces, swing, and the energy account."""
    t = run["time"]
    every = _window(run, 0.0, CYCLE_TIME)
    first = np.flatnonzero(every)[0]
    out = {"axes": {}}
    for axis in ("trolley", "gantry", "hoist"):
        power = run[f"{axis}.power"][every]
        force = run[f"drive.{axis}Force"][every]
        speed = {"trolley": run["trolley.v"], "gantry": np.zeros_like(t),
                 "hoist": -run["hoist.rate"]}[axis][every]
        # Braking: the drive force against the motion.
        braking = force * speed < 0
        out["axes"][axis] = {
            "delivered": float(np.trapezoid(np.maximum(power, 0), t[every])),
            "taken_back": float(np.trapezoid(np.maximum(-power, 0), t[every])),
            "work": float(run[f"{axis}.work"][-1] - run[f"{axis}.work"][first]),
            "peak_force": float(np.max(np.abs(force))),
            "peak_braking_force": float(np.max(np.abs(force[braking]), initial=0.0)),
        }
    moving = (np.abs(run["trolley.v"]) > 1e-9) | (np.abs(run["hoist.rate"]) > 1e-9)
    last_move = float(t[np.flatnonzero(moving & every)[-1]])
    theta = np.hypot(run["payload.thetaX"], run["payload.thetaY"])

    def change(name):
        return float(run[name][-1] - run[name][first])

    work = sum(out["axes"][a]["work"] for a in out["axes"])
    stored = sum(change(f"energy.{k}") for k in ("kinetic", "strain", "potential"))
    moved = sum(out["axes"][a]["delivered"] + out["axes"][a]["taken_back"] for a in out["axes"])
    residual = (work + change("wind.work") - stored - change("energy.dissipated")
                - change("energy.released"))
    out.update({
        "cycle_time": last_move,
        "ground_force_max": float(np.max(run["payload.groundForce"][every])),
        "buffer_force_max": float(np.max(np.abs(run["trolley.bufferForce"][every]))),
        "swing_max": float(np.max(theta[every])),
        "swing_max_y": float(np.max(np.abs(run["payload.thetaY"][every]))),
        "swing_after_traverse": float(np.max(np.abs(run["payload.thetaX"][_window(run, 41.0, 42.0)]))),
        "swing_after_return": float(np.max(np.abs(run["payload.thetaX"][_window(run, 84.0, CYCLE_TIME)]))),
        "tension_on_ground": float(np.mean(run["cable.tension"][_window(run, PICK + 0.2, MOVES["lift"])])),
        "tension_hanging": float(np.mean(run["cable.tension"][_window(run, 30.0, 35.0)])),
        "tension_end": float(run["cable.tension"][-1]),
        "ground_force_set_down": float(np.mean(run["payload.groundForce"][_window(run, 58.5, 59.0)])),
        "wind_work": change("wind.work"), "released": change("energy.released"),
        "work_moved": moved, "balance_residual": residual,
        "load_travel": float(run["payload.x"][_window(run, 58.5, 59.0)][-1] - run["payload.x"][first]),
    })
    return out


def table(results):
    """The markdown table of docs/operating-events.md: {label: metrics} side by side."""
    table = SideBySide(results)
    row = table.row

    row("cycle time (the last axis at rest) [s]", lambda m: f"{m['cycle_time']:.2f}")
    for axis in ("trolley", "gantry", "hoist"):
        row(f"{axis}: energy delivered / taken back [J]",
            lambda m, a=axis: f"{m['axes'][a]['delivered']:.1f} / {m['axes'][a]['taken_back']:.1f}")
        row(f"{axis}: peak drive force / peak while braking (regenerating) [N]",
            lambda m, a=axis: f"{m['axes'][a]['peak_force']:.0f} / {m['axes'][a]['peak_braking_force']:.0f}")
    row("ground force: peak / set down [N] (m g = 3924 N)",
        lambda m: f"{m['ground_force_max']:.0f} / {m['ground_force_set_down']:.1f}")
    row("tension: hook at the load / load hanging / empty hook at the end [N]",
        lambda m: f"{m['tension_on_ground']:.1f} / {m['tension_hanging']:.1f} / {m['tension_end']:.1f}")
    row("peak buffer force [N]", lambda m: f"{m['buffer_force_max']:.0f}")
    row("swing: largest / across the wind (θ_Y) [rad]",
        lambda m: f"{m['swing_max']:.4f} / {m['swing_max_y']:.4f}")
    row("residual θ_X after the traverse / after the return [rad]",
        lambda m: f"{m['swing_after_traverse']:.4f} / {m['swing_after_return']:.4f}")
    row("the load moved [m]", lambda m: f"{m['load_travel']:.4f}")
    row("wind work / the load's energy taken away less brought [J]",
        lambda m: f"{m['wind_work']:.1f} / {m['released']:.2f}")
    row("energy balance: residual / energy moved",
        lambda m: f"{m['balance_residual'] / m['work_moved']:.1e}")
    return table.markdown()


def figure(runs, out_dir):
    """working-cycle.png: travel, cable, swing, the ground's force and the tension."""
    import matplotlib

    matplotlib.use("Agg")
    import matplotlib.pyplot as plt

    out_dir = pathlib.Path(out_dir)
    out_dir.mkdir(parents=True, exist_ok=True)
    fig, ax = plt.subplots(4, 1, figsize=(9, 10), sharex=True)
    for (label, r), ls in zip(runs.items(), ("-", "--", ":", "-.")):
        t = r["time"]
        ax[0].plot(t, r["trolley.s"], ls, label=label)
        ax[1].plot(t, r["hoist.length"], ls, label=label)
        ax[2].plot(t, r["payload.thetaX"], ls, label=f"θ_X, {label}")
        ax[2].plot(t, r["payload.thetaY"], ls, label=f"θ_Y, {label}")
        ax[3].plot(t, r["payload.groundForce"], ls, label=f"ground, {label}")
        ax[3].plot(t, r["cable.tension"], ls, label=f"cable, {label}")
    for a, y in zip(ax, ("trolley s [m]", "cable length [m]", "swing [rad]", "force [N]")):
        a.set_ylabel(y)
        a.grid(True, alpha=0.3)
        a.legend(loc="upper right", fontsize=6)
    ax[0].set_title("Working cycle: pick from the ground, lift, traverse 12 m (ZV), set down, "
                    "release, return; 10 m/s side wind", fontsize=9)
    ax[-1].set_xlabel("t [s]")
    fig.tight_layout()
    fig.savefig(out_dir / "working-cycle.png", dpi=110)
    plt.close(fig)


def write_csv(run, path):
    names = list(run)
    np.savetxt(path, np.column_stack([run[n] for n in names]), delimiter=",",
               header=",".join(names), comments="")


def main(argv=None):
    parser = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    parser.add_argument("--fmu", help="GantryCrane.fmu or its folder (default: target/fmu)")
    parser.add_argument("--out", default="out/working", help="CSVs and summary.json")
    parser.add_argument("--figures", default="docs/figures", help="where the figure goes")
    args = parser.parse_args(argv)
    out = pathlib.Path(args.out)
    out.mkdir(parents=True, exist_ok=True)
    runs = {}
    for h in (0.01, 0.001):
        ms = f"{1e3 * h:g} ms"
        runs[f"libcosim {ms}"] = run_libcosim(h, args.fmu)
        fmpy = run_fmpy(h, args.fmu)
        for name in RECORD:
            if not np.array_equal(fmpy[name][1:], runs[f"libcosim {ms}"][name][1:]):
                raise SystemExit(f"the fmpy master and libcosim differ in {name} at {ms}")
        print(f"the fmpy master at {ms}: bit-identical to libcosim")
    results = {label: metrics(r) for label, r in runs.items()}
    for label, r in runs.items():
        write_csv(r, out / (label.replace(" ", "-") + ".csv"))
    (out / "summary.json").write_text(json.dumps(results, indent=2))
    figure(runs, args.figures)
    print(table(results))


if __name__ == "__main__":
    main()
