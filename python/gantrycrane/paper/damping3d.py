"""The Rayleigh-damping consequence in 3D (docs/specification.md §2, docs/model.md): with the default fit
(3 % on modes 1 and 2, the out-of-plane sways at 0.59 and 0.96 Hz) the 8.79 Hz vertical bending
mode gets about 17 %. The fig. 17 case with 400 kg (trolley V2 + gantry Table 2, nonlinear) is
run with the default damping and with damping.byFrequency = true fitted to the in-plane
frequencies 3.874 and 8.791 Hz (3 % there), and compared in z_C and x_C.
"""

import numpy as np

from .common import NONLINEAR, figure, peak, save, window, write_csv
from .fig16 import params

NAME = "damping3d"
STOP = 30.0


def run(crane, out, reduced=False, stop=None):
    stop = stop or (3.0 if reduced else STOP)
    base = params("V2", NONLINEAR, 400.0)
    inplane = dict(base)
    inplane.update({"damping.byFrequency": True, "damping.freq1": 3.874, "damping.freq2": 8.791})
    a = crane.run("default damping", base, stop, tag=NAME)
    b = crane.run("3 % at 3.874 / 8.791 Hz", inplane, stop, tag=NAME)
    summary = {}
    for r, key in ((a, "default"), (b, "inplane")):
        z = r["midspan.z"]
        zs = r.calculated["static.midspanZ"]
        cross = window(r, 0.0, 8.0)  # while the trolley moves (V2: 0-8 s)
        summary[key] = {"alphaM": r.calculated["damping.alphaM"], "betaK": r.calculated["damping.betaK"],
                        "min": float(z.min()), "static": zs,
                        "x_max": peak(r["midspan.x"]), "y_max": peak(r["midspan.y"]),
                        "z_min_moving": float(z[cross].min())}
        # dynamic part of z_C at the bending frequency while moving: z minus a 0.5 s running mean
        k = int(round(0.5 / (r.t[1] - r.t[0])))
        smooth = np.convolve(z, np.ones(k) / k, mode="same")
        summary[key]["z_ripple"] = peak((z - smooth)[cross][k:-k]) if cross.sum() > 2 * k else float("nan")
    summary["ripple_ratio"] = summary["inplane"]["z_ripple"] / summary["default"]["z_ripple"]
    write_csv(f"{out}/{NAME}.csv", [a, b], ["trolley.s", "midspan.z", "midspan.x", "midspan.y"])

    fig, ax = figure(2, 1, height=3.2, sharex=True)
    for r, c in ((a, "C0"), (b, "C1")):
        ax[0, 0].plot(r.t, r["midspan.z"] * 1e3, c, lw=1, label=r.label)
        ax[1, 0].plot(r.t, r["midspan.x"] * 1e3, c, lw=1, label=r.label)
    ax[0, 0].axhline(a.calculated["static.midspanZ"] * 1e3, color="k", ls=":", lw=1, label="static")
    ax[0, 0].set_ylabel("mid-span $z_C$ [mm]")
    ax[1, 0].set_ylabel("mid-span $x_C$ [mm]")
    ax[1, 0].set_xlabel("time [s]")
    ax[0, 0].legend(fontsize=8)
    ax[1, 0].legend(fontsize=8)
    ax[0, 0].set_title("3D Rayleigh damping: default fit vs 3 % on the in-plane modes (V2 + Table 2, 400 kg)")
    save(fig, f"{out}/{NAME}.png")
    return summary
