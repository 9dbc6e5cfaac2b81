"""Paper fig. 18 (case III, 3D): payload 400 kg, trolley [V1 / V2 / V3] + gantry Table 2;
the mid-span displacement x_C along the beam [30 s] (nonlinear model solid, linear dashed; the
runs are those of fig. 16).

Choices: as fig. 16.
"""

import numpy as np

from .common import figure, peak, save, window, write_csv
from .fig16 import PROFILES, pairs

NAME = "fig18"
STOP = 30.0
STOP_TIME = {"V1": 14.0, "V2": 8.0, "V3": 6.0}


def run(crane, out, reduced=False, stop=None):
    stop = stop or (3.0 if reduced else STOP)
    profiles = ["V2"] if reduced else PROFILES
    runs = pairs(crane, profiles, stop, NAME)
    summary = {}
    for (rn, rl), v in zip(runs, profiles):
        x = rn["midspan.x"]
        s = {"max_abs": peak(x), "t_max": float(rn.t[np.argmax(np.abs(x))]),
             "max_diff_lin": peak(x - rl["midspan.x"])}
        ts = STOP_TIME[v]
        if stop > ts + 2:
            s["max_after_stop"] = peak(x[window(rn, ts)])
            s["max_while_moving"] = peak(x[window(rn, 0.0, ts)])
        summary[v] = s
    write_csv(f"{out}/{NAME}.csv", [r for p in runs for r in p], ["trolley.s", "midspan.x", "contact.fx"])

    fig, ax = figure(1, 1, height=4.2)
    a = ax[0, 0]
    for i, ((rn, rl), v) in enumerate(zip(runs, profiles)):
        a.plot(rn.t, rn["midspan.x"] * 1e3, f"C{i}", label=f"{v} nonlinear")
        a.plot(rl.t, rl["midspan.x"] * 1e3, f"C{i}", ls="--", lw=0.9, label=f"{v} linear")
    a.set_xlabel("time [s]")
    a.set_ylabel("mid-span $x_C$ [mm]")
    a.legend(ncol=3, fontsize=8)
    a.set_title("Fig. 18: 3D, 400 kg payload, Table 1 trolley + Table 2 gantry: $x_C$")
    save(fig, f"{out}/{NAME}.png")
    return summary
