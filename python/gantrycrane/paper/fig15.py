"""Paper fig. 15 (case II, 2D): payload 400 kg, trolley profiles V1 / V2 / V3 over 0 -> 12 m,
hoisted at the default rate; swing angle, linear vs nonlinear payload model [50 s].

Choices: planar frame, gantry at rest, default 10 kg trolley, r = 5 m - 0.05 m/s t.
The linear-nonlinear difference is reported as the largest |theta_lin - theta_nl| and relative
to the largest |theta|; `threshold.py` measures the same difference against amplitude.
"""

import math

import numpy as np

from .common import DEG, TABLE1, LINEAR, NONLINEAR, PLANAR, figure, peak, save, trolley_profile, window, write_csv

NAME = "fig15"
PROFILES = ["V1", "V2", "V3"]
STOP = 50.0
STOP_TIME = {"V1": 14.0, "V2": 8.0, "V3": 6.0}  # the trolley is at rest at s = 12 m from then


def params(profile, model):
    p = dict(PLANAR)
    p.update(trolley_profile(profile))
    p.update({"payload.mass": 400.0, "payload.model": model})
    return p


def run(crane, out, reduced=False, stop=None):
    stop = stop or (3.0 if reduced else STOP)
    profiles = ["V3"] if reduced else PROFILES
    pairs = [(crane.run(f"{v} nonlinear", params(v, NONLINEAR), stop, tag=NAME),
              crane.run(f"{v} linear", params(v, LINEAR), stop, tag=NAME)) for v in profiles]
    summary = {}
    for (rn, rl), v in zip(pairs, profiles):
        d = rn["payload.thetaX"] - rl["payload.thetaX"]
        s = {"max_nl_deg": peak(rn["payload.thetaX"]) * DEG, "max_lin_deg": peak(rl["payload.thetaX"]) * DEG,
             "max_diff_deg": peak(d) * DEG, "rel_diff": peak(d) / peak(rn["payload.thetaX"])}
        ts = STOP_TIME[v]
        accel, vmax = TABLE1[v]
        ta = vmax / accel
        omega = math.sqrt(rn.g / float(np.interp(ta / 2, rn.t, rn["hoist.length"])))
        # rigid support, constant length: an acceleration a held for t_a leaves a free swing of
        # amplitude (a/g) 2 |sin(omega t_a / 2)|
        s["after_accel_theory_deg"] = accel / rn.g * 2 * abs(math.sin(omega * ta / 2)) * DEG
        if ts - ta > 1.0 and stop > ts:
            s["cruise_deg"] = peak(rn["payload.thetaX"][window(rn, ta, ts - ta)]) * DEG
        if stop > ts + 5:
            s["first_after_stop_deg"] = peak(rn["payload.thetaX"][window(rn, ts, ts + 5.0)]) * DEG
            before = window(rn, 0.0, ts)
            s["max_before_stop_deg"] = peak(rn["payload.thetaX"][before]) * DEG
            s["diff_before_stop_deg"] = peak(d[before]) * DEG
            s["max_after_stop_deg"] = peak(rn["payload.thetaX"][~before]) * DEG
        summary[v] = s
    write_csv(f"{out}/{NAME}.csv", [r for p in pairs for r in p], ["trolley.s", "hoist.length", "payload.thetaX"])

    fig, ax = figure(len(pairs), 1, height=2.6, sharex=True)
    for i, ((rn, rl), v) in enumerate(zip(pairs, profiles)):
        a = ax[i, 0]
        a.plot(rn.t, rn["payload.thetaX"] * DEG, "C0", label=f"{v} nonlinear")
        a.plot(rl.t, rl["payload.thetaX"] * DEG, "C3", ls="--", lw=1, label=f"{v} linear")
        a.plot(rn.t, (rn["payload.thetaX"] - rl["payload.thetaX"]) * DEG, "k", lw=0.7,
               label="nonlinear - linear")
        a.set_ylabel(r"$\theta$ [deg]")
        a.legend(fontsize=8, ncol=3, loc="upper left")
    ax[0, 0].set_title("Fig. 15: 400 kg payload, V1 / V2 / V3 over 0 -> 12 m, hoisted (2D)")
    ax[-1, 0].set_xlabel("time [s]")
    save(fig, f"{out}/{NAME}.png")
    return summary
