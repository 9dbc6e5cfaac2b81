"""Simulates the FMU's default experiment with fmpy; writes OUT/default.csv and
OUT/default.png and prints their paths. Usage: simulate_default.py FMU OUT_DIR"""

import math
import pathlib
import sys
import time

import fmpy
from fmpy.util import write_csv
import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402


def main(fmu, out_dir):
    out = pathlib.Path(out_dir)
    out.mkdir(parents=True, exist_ok=True)
    md = fmpy.read_model_description(fmu)
    stop = float(md.defaultExperiment.stopTime)
    step = float(md.defaultExperiment.stepSize)
    started = time.monotonic()
    shown = [-1]

    def progress(t, recorder):
        percent = int(100 * t / stop)
        if percent // 10 > shown[0]:
            shown[0] = percent // 10
            print(f"  t = {t:5.1f} s of {stop:g} s ({percent:3d} %), {time.monotonic() - started:.1f} s elapsed", flush=True)
        return True

    result = fmpy.simulate_fmu(fmu, stop_time=stop, output_interval=step, step_finished=progress)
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


if __name__ == "__main__":
    if len(sys.argv) != 3:
        sys.exit(__doc__)
    main(sys.argv[1], sys.argv[2])
