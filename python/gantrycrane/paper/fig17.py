"""Paper fig. 17 (case III, 3D): trolley V2 (1 m/s^2 to 2 m/s over 0 -> 12 m) and gantry
Table 2, payload [100 / 400 / 1000 kg]; z_C, linear vs nonlinear payload model [30 s].

Choices: the 3D frame with the default Rayleigh damping, default 10 kg trolley, default hoist.
Static values (dotted): static.midspanZ for each payload mass.
"""

import numpy as np

from .common import LINEAR, NONLINEAR, figure, peak, save, write_csv
from .fig16 import params

NAME = "fig17"
MASSES = [100.0, 400.0, 1000.0]
STOP = 30.0


def run(crane, out, reduced=False, stop=None):
    stop = stop or (3.0 if reduced else STOP)
    masses = [1000.0] if reduced else MASSES
    pairs = [(crane.run(f"m{m:.0f} nonlinear", params("V2", NONLINEAR, m), stop, tag=NAME),
              crane.run(f"m{m:.0f} linear", params("V2", LINEAR, m), stop, tag=NAME)) for m in masses]
    summary = {}
    for (rn, rl), m in zip(pairs, masses):
        zn, zl = rn["midspan.z"], rl["midspan.z"]
        summary[f"m{m:.0f}"] = {"static": rn.calculated["static.midspanZ"], "min_nl": float(zn.min()),
                                "min_lin": float(zl.min()), "t_min": float(rn.t[np.argmin(zn)]),
                                "DAF": float(zn.min() / rn.calculated["static.midspanZ"]),
                                "max_diff": peak(zn - zl), "rel_diff": peak(zn - zl) / peak(zn),
                                "final_nl": float(zn[-1])}
    write_csv(f"{out}/{NAME}.csv", [r for p in pairs for r in p], ["trolley.s", "midspan.z", "cable.tension"])

    fig, ax = figure(2, 1, height=3.4, sharex=True)
    for i, ((rn, rl), m) in enumerate(zip(pairs, masses)):
        c = f"C{i}"
        ax[0, 0].plot(rn.t, rn["midspan.z"] * 1e3, c, label=f"{m:.0f} kg nonlinear")
        ax[0, 0].plot(rl.t, rl["midspan.z"] * 1e3, c, ls="--", lw=0.9, label=f"{m:.0f} kg linear")
        ax[0, 0].axhline(rn.calculated["static.midspanZ"] * 1e3, color=c, ls=":", lw=1.2,
                         label=f"{m:.0f} kg static")
        ax[1, 0].plot(rn.t, (rn["midspan.z"] - rl["midspan.z"]) * 1e3, c, label=f"{m:.0f} kg")
    ax[0, 0].set_ylabel("mid-span $z_C$ [mm]")
    ax[0, 0].legend(ncol=3, fontsize=7)
    ax[1, 0].set_ylabel(r"$z_C$ nonlinear - linear [mm]")
    ax[1, 0].set_xlabel("time [s]")
    ax[1, 0].legend(fontsize=8)
    ax[0, 0].set_title("Fig. 17: 3D, trolley V2 + gantry Table 2, payload 100 / 400 / 1000 kg")
    save(fig, f"{out}/{NAME}.png")
    return summary
