"""Simulates the FMU's default experiment with the package's FMU runner (gantrycrane.fmu), as
fmpy's simulate_fmu would (setupExperiment with the default experiment's tolerance and stop
time, every output recorded at t_k = k h); writes OUT/default.csv (fmpy's CSV format) and
OUT/default.png and prints their paths.

Usage: python -m gantrycrane.default FMU OUT_DIR"""

import math
import pathlib
import sys
import time

import numpy as np
from fmpy.simulation import _get_output_variables
from fmpy.util import write_csv
import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402

from .fmu import Model, Refused  # noqa: E402

DTYPES = {"Real": np.float64, "Integer": np.int32, "Boolean": np.bool_}


def simulate(fmu, progress=None):
    """The default experiment as a structured array (time, then every output: the Reals, then
    the Integers and the Booleans, each in the model description's order), as
    fmpy.simulate_fmu returns it."""
    model = Model.open(fmu)
    md = model.md
    exp = md.defaultExperiment
    stop, step = float(exp.stopTime), float(exp.stepSize)
    by_type = {"Real": 0, "Integer": 1, "Boolean": 2}  # fmpy's recorder groups them so
    outputs = [v.name for v in sorted(_get_output_variables(md), key=lambda v: by_type[v.type])]
    res = model.simulate({}, stop, step, outputs, name=md.coSimulation.modelIdentifier,
                         logging_on=False, setup_stop_time=True,
                         tolerance=None if exp.tolerance is None else float(exp.tolerance),
                         progress=progress)
    if res.error is not None:
        raise Refused(res.error)
    series = res.series()
    result = np.empty(len(res.t), dtype=[("time", np.float64)] +
                      [(n, DTYPES[model.vars[n].type]) for n in outputs])
    result["time"] = res.t
    for n in outputs:
        result[n] = series[n]
    return result


def main(fmu, out_dir):
    out = pathlib.Path(out_dir)
    out.mkdir(parents=True, exist_ok=True)
    stop = float(Model.open(fmu).md.defaultExperiment.stopTime)
    started = time.monotonic()
    shown = [-1]

    def progress(t):
        percent = int(100 * t / stop)
        if percent // 10 > shown[0]:
            shown[0] = percent // 10
            print(f"  t = {t:5.1f} s of {stop:g} s ({percent:3d} %), {time.monotonic() - started:.1f} s elapsed", flush=True)

    result = simulate(fmu, progress)
    csv = out / "default.csv"
    write_csv(str(csv), result)

    t = result["time"]
    deg = 180 / math.pi
    fig, ax = plt.subplots(4, 1, figsize=(9, 11), sharex=True)
    ax[0].plot(t, result["midspan.z"] * 1e3)
    ax[0].set_ylabel("mid-span z_C [mm]")
    ax[1].plot(t, result["payload.thetaX"] * deg, label="theta_X")
    ax[1].plot(t, result["payload.thetaY"] * deg, label="theta_Y")
    ax[1].set_ylabel("swing angle [deg]")
    ax[1].legend()
    ax[2].plot(t, result["cable.tension"] * 1e-3)
    ax[2].set_ylabel("cable tension [kN]")
    ax[3].plot(t, result["trolley.s"], label="trolley s")
    ax[3].plot(t, result["gantry.y"], label="gantry y")
    ax[3].set_ylabel("position [m]")
    ax[3].set_xlabel("time [s]")
    ax[3].legend()
    for a in ax:
        a.grid(True)
    fig.suptitle("GantryCrane default experiment")
    fig.tight_layout()
    png = out / "default.png"
    fig.savefig(png, dpi=100)
    print(csv.resolve())
    print(png.resolve())


def cli(argv=None):
    """The command line: FMU and output folder (`gantrycrane-default`, `python -m
    gantrycrane.default`)."""
    args = sys.argv[1:] if argv is None else argv
    if len(args) != 2 or args[0] in ("-h", "--help"):
        print(__doc__)
        return 0 if args[:1] in (["-h"], ["--help"]) else 2
    main(args[0], args[1])
    return 0


if __name__ == "__main__":
    sys.exit(cli())
