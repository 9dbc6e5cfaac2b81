"""Paper figs. 13 and 14 (case II, 2D): payload 400 kg, trolley profile V1 over the whole beam
(0 -> 12 m: accelerate 0-2 s, cruise 2-12 s, brake 12-14 s, at rest at the right end s = 12 m
from 14 s), hoisted at the default rate (r = 5 m - 0.05 m/s t: 2.5 m at 50 s); 50 s.
Fig. 13: z_C(t); fig. 14: swing angle theta(t) (nonlinear model).

Choices: planar frame, gantry at rest, default 10 kg trolley, nonlinear payload model. Static
references (dotted): static.midspanZ (trolley + payload at mid-span) and the quasi-static influence
line z_C,static(s(t)). The swing periods after the stop (upward zero crossings) are compared with
the pendulum period 2 pi sqrt(r(t)/g) at the period's midpoint.
"""

import math

import numpy as np

from .threshold import elliptic_ratio
from .common import DEG, PLANAR, figure, peak, save, swing_periods, trolley_profile, window, write_csv

NAME = "fig13_14"
STOP = 50.0


def params():
    p = dict(PLANAR)
    p.update(trolley_profile("V1"))
    p.update({"payload.mass": 400.0})
    return p


def run(crane, out, reduced=False, stop=None):
    stop = stop or (3.0 if reduced else STOP)
    r = crane.run("m400 V1 nonlinear", params(), stop, tag=NAME)
    grid = np.linspace(0.0, 12.0, 13 if reduced else 49)
    line = crane.influence_line(params(), grid)
    r.data["quasiStatic.z"] = np.interp(r["trolley.s"], grid, line)
    th = r["payload.thetaX"]
    z = r["midspan.z"]
    summary = {"static": r.calculated["static.midspanZ"], "z_min": float(z.min()),
               "t_zmin": float(r.t[np.argmin(z)]), "influence_min": float(line.min()),
               "theta_max_deg": peak(th) * DEG, "t_theta_max": float(r.t[np.argmax(np.abs(th))]),
               "slack": r.flag("flag.slackCable")}
    if stop > 20:
        moving = window(r, 2.0, 12.0)
        after = window(r, 14.0)
        summary["theta_cruise_deg"] = peak(th[moving]) * DEG
        summary["theta_after_stop_deg"] = peak(th[after]) * DEG
        summary["theta_first_after_stop_deg"] = peak(th[window(r, 14.0, 19.0)]) * DEG
        early, late = window(r, 14.0, 24.0), window(r, stop - 10.0)
        a0, a1 = peak(th[early]), peak(th[late])
        r0 = float(np.mean(r["hoist.length"][early]))
        r1 = float(np.mean(r["hoist.length"][late]))
        summary["amplitude_growth"] = a1 / a0
        summary["adiabatic_growth"] = (r0 / r1) ** 0.75  # E/omega invariant: theta ~ r^(-3/4)
        periods = swing_periods(r, 14.0)
        summary["periods"] = [(tm, T, Tp) for tm, T, Tp in periods]
        summary["period_ratio_max_dev"] = float(max(abs(T / Tp - 1) for _, T, Tp in periods))
        # the two known lengthenings: amplitude (elliptic integral) and the frame's sway
        # compliance in series with m g / r; k_x from the initial equilibrium with the trolley at
        # rest at s = 12 m and a released swing (linear model: horizontal force m g A)
        p = params()
        p.update({"trolley.mode": 0, "trolley.s0": 12.0, "trolley.s1": 12.0, "payload.model": 1,
                  "payload.theta0X": 0.05, "hoist.rate0": 0.0})
        kx = 400.0 * crane.g(p) * 0.05 / abs(crane.initial(p, ("midspan.x",))["midspan.x"])
        summary["k_sway_at_end"] = kx
        pred = []
        for tm, T, Tp in periods:
            w = window(r, tm - T / 2, tm + T / 2)
            amp = peak(th[w])
            rr = float(np.interp(tm, r.t, r["hoist.length"]))
            pred.append((tm, amp * DEG, T / Tp, elliptic_ratio(amp) * math.sqrt(1 + 400.0 * r.g / rr / kx)))
        summary["period_prediction"] = pred
        summary["period_pred_max_dev"] = float(max(abs(a / b - 1) for _, _, a, b in pred))
        summary["z_after_stop_span"] = float(z[after].max() - z[after].min())
        summary["z_after_stop_mean"] = float(z[after].mean())
        summary["z_initial"] = float(z[0])
    write_csv(f"{out}/{NAME}.csv", [r], ["trolley.s", "hoist.length", "midspan.z", "quasiStatic.z",
                                         "midspan.x", "payload.thetaX", "cable.tension"])

    fig, ax = figure(3, 1, height=3.0, sharex=True)
    ax[0, 0].plot(r.t, z * 1e3, label="$z_C$")
    ax[0, 0].plot(r.t, r.data["quasiStatic.z"] * 1e3, "k:", lw=1.2, label="quasi-static $z_C(s(t))$")
    ax[0, 0].axhline(summary["static"] * 1e3, color="C3", ls=":", lw=1.2, label="static, at mid-span")
    ax[0, 0].set_ylabel("mid-span $z_C$ [mm]")
    ax[0, 0].legend(fontsize=8)
    ax[0, 0].set_title("Figs. 13, 14: 400 kg payload, V1 over 0 -> 12 m, hoisted, 50 s (2D)")
    ax[1, 0].plot(r.t, th * DEG, label=r"$\theta$ nonlinear")
    ax[1, 0].set_ylabel(r"swing angle $\theta$ [deg]")
    ax[1, 0].legend(fontsize=8)
    ax[2, 0].plot(r.t, r["trolley.s"], label="trolley s [m]")
    ax[2, 0].plot(r.t, r["hoist.length"], label="cable length r [m]")
    if stop > 20:
        tm = [p[0] for p in summary["periods"]]
        ax[2, 0].plot(tm, [p[1] for p in summary["periods"]], "o", ms=4, label="measured swing period [s]")
        tt = r.t[r.t >= 14]
        ax[2, 0].plot(tt, 2 * math.pi * np.sqrt(r["hoist.length"][r.t >= 14] / r.g), "k:",
                      label=r"$2\pi\sqrt{r(t)/g}$ [s]")
    ax[2, 0].set_xlabel("time [s]")
    ax[2, 0].set_ylabel("m, s")
    ax[2, 0].legend(fontsize=8, ncol=2)
    save(fig, f"{out}/{NAME}.png")
    return summary
