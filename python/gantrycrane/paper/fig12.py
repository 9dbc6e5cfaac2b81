"""Paper fig. 12 (case II, 2D): the trolley carries a hoisted payload to mid-span; z_C against
its static value.

Choices (docs/specification.md §9 brackets and ours):
- Payload [100 / 300 / 500 kg] on the default 10 kg trolley.
- [0 -> 6 m with V1's 0.5 m/s^2 and 1 m/s] (trapezoid: accelerate 0-2 s, cruise to 6 s, brake
  6-8 s, at rest at mid-span from t = 8 s).
- [hoist at the default rate]: r = 5 m - 0.05 m/s t (5 m -> 3.5 m at 30 s).
- [30 s]; planar frame, gantry at rest; nonlinear payload model (solid), linear (dashed).
- Static value (dotted): static.midspanZ, trolley + payload at rest at mid-span.
"""

import numpy as np

from .common import DEG, LINEAR, NONLINEAR, PLANAR, conclusion2, figure, save, trolley_profile, write_csv

NAME = "fig12"
MASSES = [100.0, 300.0, 500.0]
STOP = 30.0


def params(mass, model=NONLINEAR):
    p = dict(PLANAR)
    p.update(trolley_profile("V1", s1=6.0))
    p.update({"payload.mass": mass, "payload.model": model})
    return p


def run(crane, out, reduced=False, stop=None):
    stop = stop or (3.0 if reduced else STOP)
    masses = [500.0] if reduced else MASSES
    nl = [crane.run(f"m{m:.0f} nonlinear", params(m), stop, tag=NAME) for m in masses]
    li = [crane.run(f"m{m:.0f} linear", params(m, LINEAR), stop, tag=NAME) for m in masses]
    summary = {}
    for rn, rl, m in zip(nl, li, masses):
        z = rn["midspan.z"]
        after = rn.t >= 8.0
        s = {"static": rn.calculated["static.midspanZ"], "min": float(z.min()),
             "t_min": float(rn.t[np.argmin(z)]),
             "max_swing_deg": float(np.max(np.abs(rn["payload.thetaX"])) * DEG),
             "lin_nl_dz_max": float(np.max(np.abs(z - rl["midspan.z"]))),
             "lin_nl_dtheta_max_deg": float(np.max(np.abs(rn["payload.thetaX"] - rl["payload.thetaX"])) * DEG)}
        if after.any() and stop > 12:
            s["after_stop_min"] = float(z[after].min())
            s["after_stop_max"] = float(z[after].max())
            s["nonlinear"] = conclusion2(rn, 8.0, m, rn.start.get("trolley.mass", 10.0))
            s["linear"] = conclusion2(rl, 8.0, m, 10.0)
        summary[f"m{m:.0f}"] = s
    write_csv(f"{out}/{NAME}.csv", nl + li, ["trolley.s", "hoist.length", "midspan.z", "payload.thetaX",
                                             "cable.tension", "contact.fz"])

    fig, ax = figure(2, 1, height=3.4, sharex=True)
    for i, (rn, rl, m) in enumerate(zip(nl, li, masses)):
        c = f"C{i}"
        ax[0, 0].plot(rn.t, rn["midspan.z"] * 1e3, c, label=f"{m:.0f} kg nonlinear")
        ax[0, 0].plot(rl.t, rl["midspan.z"] * 1e3, c, ls="--", lw=0.8, label=f"{m:.0f} kg linear")
        ax[0, 0].axhline(rn.calculated["static.midspanZ"] * 1e3, color=c, ls=":", lw=1.2,
                         label=f"{m:.0f} kg static")
        ax[1, 0].plot(rn.t, rn["payload.thetaX"] * DEG, c, label=f"{m:.0f} kg")
    ax[0, 0].set_ylabel("mid-span $z_C$ [mm]")
    ax[0, 0].legend(ncol=3, fontsize=7)
    ax[1, 0].set_ylabel(r"swing angle $\theta$ [deg]")
    ax[1, 0].set_xlabel("time [s]")
    ax[1, 0].legend(fontsize=8)
    ax[0, 0].set_title("Fig. 12: trolley with hoisted payload, 0 -> 6 m (V1), stops at mid-span (2D)")
    save(fig, f"{out}/{NAME}.png")
    return summary
