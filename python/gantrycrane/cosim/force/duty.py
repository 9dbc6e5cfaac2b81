"""The duty cycle of the force-causal crane drive system (issue 15): hoist the payload 2 m up,
traverse 12 m with the ZV shaper, lower it 2 m, return, on the system of
OspSystemStructure.xml (controller, drive train and crane, every axis force-driven).

    python -m gantrycrane.cosim.force.duty [--fmu-dir DIR] [--out out/duty] [--figures DIR]
    python -m gantrycrane.cosim.force.duty --steps 0.001,0.01,0.02   # the step-size table

runs it in libcosim at communication steps of 10 ms and 1 ms and in the fmpy master at 10 ms
(which must agree with libcosim bit for bit), prints the table of docs/drive-system.md,
writes each run's CSV and `summary.json` to `--out` and the figures to `--figures`.

The cycle (times in s; the cable from 5 m, the trolley from s = 1 m):

    hoist up 2 m      [1, 12]       5 m -> 3 m at 0.2 m/s, 0.2 m/s^2
    traverse +12 m    from 12.5     1 m/s, 0.5 m/s^2, ZV on the 3 m pendulum (+1.74 s)
    (swing left by the traverse: [28.5, 33], over one 3.47 s period)
    lower 2 m         [33, 44]      3 m -> 5 m
    return -12 m      from 45       ZV on the 5 m pendulum (+2.24 s)
    (swing left by the return: [62, 68], over one 4.49 s period)
    end               68            the cycle's time
"""

from __future__ import annotations

import argparse
import json
import pathlib

import numpy as np

from ..tables import SideBySide
from . import system

CYCLE_TIME = 68.0
HOIST_UP, HOIST_DOWN = (1.0, 12.0), (33.0, 44.0)
TRAVERSE, RETURN = 12.5, 45.0
AXES = ("trolley", "gantry", "hoist")

# The cycle's initial values on top of OspSystemStructure.xml's. Stiffer speed loops than
# that file's kp = ki = 4: the drive train's gearbox passes only 88 % of the hoist's force up
# (and needs 1/0.85 of it down), which the PI loop makes up through its integral, so the
# axis lags by d / (m ki) = 470 N / (850 kg ki): 14 cm of the 2 m hoist with ki = 4, 2 cm with
# ki = 25; the trolley's stiffer loop follows the shaped reference closely enough to keep
# the ZV shaper's residual swing below 0.01 rad.
VALUES = {
    "drives": {
        "hoist.distance": -2.0, "hoist.tStart": HOIST_UP[0], "hoist.tReturn": HOIST_DOWN[0],
        "hoist.kp": 10.0, "hoist.ki": 25.0,
        "trolley.tStart": TRAVERSE, "trolley.tReturn": RETURN,
        "trolley.kp": 8.0, "trolley.ki": 16.0,
    },
}

RECORD = [
    ("crane", "trolley.s"), ("crane", "trolley.v"), ("crane", "gantry.y"),
    ("crane", "hoist.length"), ("crane", "payload.thetaX"), ("crane", "payload.thetaY"),
    ("crane", "midspan.z"), ("crane", "cable.tension"),
    ("crane", "trolley.work"), ("crane", "gantry.work"), ("crane", "hoist.work"),
    ("crane", "energy.kinetic"), ("crane", "energy.strain"), ("crane", "energy.potential"),
    ("crane", "energy.dissipated"),
    ("drives", "trolley.sReference"), ("drives", "hoist.sReference"),
    ("train", "energy.drawn"), ("train", "energy.regenerated"),
    # what gantrycrane.view draws (--from the run's CSV)
    ("crane", "payload.x"), ("crane", "payload.y"), ("crane", "payload.z"),
] + [("train", f"{axis}.{name}") for axis in AXES
     for name in ("motorTorque", "motorSpeed", "electricalPower", "energyDrawn", "energyRegenerated")]


def run(master="libcosim", step=0.01, fmu_dir=None):
    """The cycle run by `master` ("libcosim" or "fmpy") at communication step `step`."""
    runner = {"libcosim": system.run_libcosim, "fmpy": system.run_fmpy}[master]
    return runner(stop_time=CYCLE_TIME, step=step, fmu_dir=fmu_dir, values=VALUES, record=RECORD)


def drive_train_start(fmu_dir=None):
    """{variable: start value} of CraneDriveTrain.fmu's Real variables (the structure keeps
    them)."""
    from fmpy import read_model_description

    source = pathlib.Path(fmu_dir) if fmu_dir else (system.HERE / "../../../../target/fmu").resolve()
    md = read_model_description(str(source / "CraneDriveTrain.fmu"))
    return {v.name: float(v.start) for v in md.modelVariables
            if v.start is not None and v.type == "Real"}


def ratings(fmu_dir=None):
    """{axis: (rated torque, peak torque)} [N m] of the drive train."""
    start = drive_train_start(fmu_dir)
    return {a: (start[f"{a}.ratedTorque"], start[f"{a}.peakTorque"]) for a in AXES}


def _window(run, t0, t1):
    t = run["time"]
    return (t >= t0) & (t <= t1) & np.isfinite(run["crane.trolley.s"])


def metrics(run, rating):
    """The cycle's numbers: per axis peak and RMS motor torque (against the rating), energy
    drawn and regenerated; the whole cycle's energy account; swing, deflection, where the
    axes end."""
    t = run["time"]
    every = _window(run, 0.0, CYCLE_TIME)
    out = {"axes": {}}
    for axis in AXES:
        torque = run[f"train.{axis}.motorTorque"][every]
        rated, peak = rating[axis]
        # RMS over the cycle (the motor's heating): the time average of T^2.
        rms = float(np.sqrt(np.trapezoid(torque**2, t[every]) / (t[every][-1] - t[every][0])))
        out["axes"][axis] = {
            "peak_torque": float(np.max(np.abs(torque))), "rms_torque": rms,
            "rated_torque": rated, "peak_rating": peak,
            "drawn": float(run[f"train.{axis}.energyDrawn"][-1]),
            "regenerated": float(run[f"train.{axis}.energyRegenerated"][-1]),
        }
    # The crane's account from the first communication point (libcosim records from there;
    # the frame's strain energy is absolute, the static deflection under trolley and payload).
    first = np.flatnonzero(every)[0]

    def change(name):
        return float(run[name][-1] - run[name][first])

    work = sum(change(f"crane.{a}.work") for a in AXES)
    moved = sum(float(np.sum(np.abs(np.diff(run[f"crane.{a}.work"][every])))) for a in AXES)
    stored = sum(change(f"crane.energy.{k}") for k in ("kinetic", "strain", "potential"))
    dissipated = change("crane.energy.dissipated")
    drawn, regenerated = float(run["train.energy.drawn"][-1]), float(run["train.energy.regenerated"][-1])
    theta = np.hypot(run["crane.payload.thetaX"], run["crane.payload.thetaY"])
    z = run["crane.midspan.z"]
    out.update({
        "drawn": drawn, "regenerated": regenerated, "net": drawn - regenerated,
        "crane_work": work, "drive_losses": drawn - regenerated - work, "work_moved": moved,
        "crane_dissipated": dissipated, "crane_stored": stored,
        "balance_residual": work - stored - dissipated,
        "swing_max": float(np.max(theta[every])),
        "swing_after_traverse": float(np.max(theta[_window(run, TRAVERSE + 16.0, HOIST_DOWN[0])])),
        "swing_after_return": float(np.max(theta[_window(run, RETURN + 17.0, CYCLE_TIME)])),
        "midspan_min": float(np.min(z[every])), "midspan_max": float(np.max(z[every])),
        "midspan_start": float(z[first]),
        "trolley_end": float(run["crane.trolley.s"][-1]),
        "trolley_far": float(np.max(run["crane.trolley.s"][every])),
        "cable_end": float(run["crane.hoist.length"][-1]),
        "cable_short": float(np.min(run["crane.hoist.length"][every])),
        "gantry_drift": float(np.max(np.abs(run["crane.gantry.y"][every]))),
    })
    return out


def table(results):
    """The markdown table of docs/drive-system.md: {label: metrics} side by side."""
    table = SideBySide(results)
    row = table.row

    for axis in AXES:
        row(f"{axis}: peak / RMS motor torque [N m]",
            lambda m, a=axis: f"{m['axes'][a]['peak_torque']:.2f} / {m['axes'][a]['rms_torque']:.2f}")
    row("(rating: rated / peak [N m])",
        lambda m: ", ".join(f"{m['axes'][a]['rated_torque']:g} / {m['axes'][a]['peak_rating']:g}" for a in AXES))
    for axis in AXES:
        row(f"{axis}: energy drawn / regenerated [J]",
            lambda m, a=axis: f"{m['axes'][a]['drawn']:.0f} / {m['axes'][a]['regenerated']:.0f}")
    row("all drives: drawn / regenerated / net [J]",
        lambda m: f"{m['drawn']:.0f} / {m['regenerated']:.0f} / {m['net']:.0f}")
    row("work on the crane / drive-train losses [J]",
        lambda m: f"{m['crane_work']:.0f} / {m['drive_losses']:.0f}")
    row("crane: dissipated / left stored at the end [J]",
        lambda m: f"{m['crane_dissipated']:.2f} / {m['crane_stored']:.2f}")
    row("energy balance: residual / work moved",
        lambda m: f"{m['balance_residual'] / m['work_moved']:.1e}")
    row("largest swing / after the traverse / after the return [rad]",
        lambda m: f"{m['swing_max']:.4f} / {m['swing_after_traverse']:.4f} / {m['swing_after_return']:.4f}")
    row("mid-span z: start, lowest, highest [mm]",
        lambda m: f"{1e3 * m['midspan_start']:.2f}, {1e3 * m['midspan_min']:.2f}, {1e3 * m['midspan_max']:.2f}")
    row("trolley farthest / at the end [m]", lambda m: f"{m['trolley_far']:.4f} / {m['trolley_end']:.4f}")
    row("cable shortest / at the end [m]", lambda m: f"{m['cable_short']:.4f} / {m['cable_end']:.4f}")
    return table.markdown()


def figures(runs, rating, out_dir):
    """duty-motion.png (travel, cable, swing, mid-span) and duty-drives.png (torque against
    the rating, electrical power, energy) from {label: run}."""
    import matplotlib

    matplotlib.use("Agg")
    import matplotlib.pyplot as plt

    out_dir = pathlib.Path(out_dir)
    out_dir.mkdir(parents=True, exist_ok=True)
    styles = {label: style for label, style in zip(runs, ("-", "--", ":"))}

    fig, ax = plt.subplots(4, 1, figsize=(9, 10), sharex=True)
    for label, r in runs.items():
        t, ls = r["time"], styles[label]
        ax[0].plot(t, r["crane.trolley.s"], ls, label=label)
        ax[1].plot(t, r["crane.hoist.length"], ls, label=label)
        ax[2].plot(t, r["crane.payload.thetaX"], ls, label=label)
        ax[3].plot(t, 1e3 * r["crane.midspan.z"], ls, label=label)
    for a, y in zip(ax, ("trolley s [m]", "cable length [m]", "swing θ_X [rad]", "mid-span z [mm]")):
        a.set_ylabel(y)
        a.grid(True, alpha=0.3)
    ax[0].legend(loc="upper right")
    ax[0].set_title("Duty cycle: hoist 2 m up, traverse 12 m (ZV), lower 2 m, return")
    ax[-1].set_xlabel("t [s]")
    fig.tight_layout()
    fig.savefig(out_dir / "duty-motion.png", dpi=110)
    plt.close(fig)

    fig, ax = plt.subplots(4, 1, figsize=(9, 10), sharex=True)
    first = next(iter(runs.values()))
    for i, axis in enumerate(AXES):
        rated, peak = rating[axis]
        for label, r in runs.items():
            ax[i].plot(r["time"], r[f"train.{axis}.motorTorque"], styles[label], label=label)
        for y, name in ((rated, "rated"), (peak, "peak")):
            ax[i].axhline(y, color="grey", lw=0.8, ls="-." if name == "peak" else "--")
            ax[i].axhline(-y, color="grey", lw=0.8, ls="-." if name == "peak" else "--")
        ax[i].set_ylabel(f"{axis} torque [N m]")
        ax[i].grid(True, alpha=0.3)
    ax[0].legend(loc="upper right")
    ax[0].set_title("Motor torques against rated (--) and peak (-.) torque; electrical energy")
    t = first["time"]
    ax[3].plot(t, first["train.energy.drawn"], label="drawn")
    ax[3].plot(t, first["train.energy.regenerated"], label="regenerated")
    ax[3].plot(t, sum(first[f"crane.{a}.work"] for a in AXES), label="work on the crane")
    ax[3].set_ylabel("energy [J]")
    ax[3].legend(loc="upper left")
    ax[3].grid(True, alpha=0.3)
    ax[-1].set_xlabel("t [s]")
    fig.tight_layout()
    fig.savefig(out_dir / "duty-drives.png", dpi=110)
    plt.close(fig)


def step_study(steps, fmu_dir=None):
    """The cycle in libcosim at each communication step of `steps`: the markdown table of
    docs/drive-system.md's *Communication steps* (a run that fails is a row saying so)."""
    rating = ratings(fmu_dir)
    rows = ["| h | trolley end [m] | cable end [m] | swing after the return [rad] | hoist peak / RMS "
            "torque [N m] | net energy [J] | account residual / work moved |", "|---|---|---|---|---|---|---|"]
    for h in steps:
        try:
            m = metrics(run("libcosim", h, fmu_dir), rating)
        except RuntimeError as error:
            rows.append(f"| {1e3 * h:g} ms | {error} | | | | | |")
            continue
        hoist = m["axes"]["hoist"]
        rows.append(f"| {1e3 * h:g} ms | {m['trolley_end']:.4f} | {m['cable_end']:.4f} | "
                    f"{m['swing_after_return']:.4f} | {hoist['peak_torque']:.2f} / {hoist['rms_torque']:.2f} | "
                    f"{m['net']:.0f} | {m['balance_residual'] / m['work_moved']:.1e} |")
    return "\n".join(rows)


def write_csv(run, path):
    names = list(run)
    data = np.column_stack([run[n] for n in names])
    np.savetxt(path, data, delimiter=",", header=",".join(names), comments="")


def main(argv=None):
    parser = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    parser.add_argument("--fmu-dir", help="the FMUs and their OSP descriptions (default: target/fmu)")
    parser.add_argument("--out", default="out/duty", help="CSVs and summary.json")
    parser.add_argument("--figures", default="docs/figures", help="where the figures go")
    parser.add_argument("--steps", help="instead: the cycle in libcosim at these communication "
                        "steps [s], comma-separated (docs/drive-system.md, Communication steps)")
    args = parser.parse_args(argv)
    if args.steps:
        print(step_study([float(h) for h in args.steps.split(",")], args.fmu_dir))
        return
    out = pathlib.Path(args.out)
    out.mkdir(parents=True, exist_ok=True)
    rating = ratings(args.fmu_dir)
    runs = {
        "libcosim 10 ms": run("libcosim", 0.01, args.fmu_dir),
        "libcosim 1 ms": run("libcosim", 0.001, args.fmu_dir),
    }
    fmpy = run("fmpy", 0.01, args.fmu_dir)
    for name in ("crane.trolley.s", "crane.hoist.length", "train.energy.drawn"):
        if not np.array_equal(fmpy[name][1:], runs["libcosim 10 ms"][name][1:]):
            raise SystemExit(f"the fmpy master and libcosim differ in {name}")
    results = {label: metrics(r, rating) for label, r in runs.items()}
    for label, r in runs.items():
        write_csv(r, out / (label.replace(" ", "-") + ".csv"))
    (out / "summary.json").write_text(json.dumps(results, indent=2))
    figures(runs, rating, args.figures)
    print("the fmpy master at 10 ms: bit-identical to libcosim")
    print(table(results))


if __name__ == "__main__":
    main()
