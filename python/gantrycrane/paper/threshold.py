"""Behind the paper's "linear and nonlinear swing agree below about 6 degrees": free swing of a
400 kg payload released from rest at an angle A (payload.theta0X) under a trolley at rest at
mid-span of the 2D frame, constant cable length 5 m (hoist.rate0 = 0), for 36 s (about eight
periods, the free-swing time of figs. 13-15), with the nonlinear and the linear payload model.

Measured against A: the period ratio T_nl / T_lin (from upward zero crossings; the elliptic
pendulum gives 2 K(sin(A/2)) / pi, about 1 + A^2/16) and the largest |theta_nl - theta_lin| over
the run relative to A (a phase drift of 2 pi N (T_nl/T_lin - 1) after N periods).
"""

import math

import numpy as np

from .common import DEG, LINEAR, NONLINEAR, PLANAR, figure, peak, save, upward_crossings, write_csv

NAME = "threshold"
AMPLITUDES = [2.0, 4.0, 6.0, 8.0, 10.0, 15.0, 20.0, 30.0]
STOP = 36.0


def params(amplitude_deg, model):
    p = dict(PLANAR)
    p.update({"trolley.mode": 0, "trolley.s0": 6.0, "trolley.s1": 6.0, "payload.mass": 400.0,
              "payload.model": model, "hoist.rate0": 0.0, "hoist.length0": 5.0,
              "payload.theta0X": amplitude_deg / DEG})
    return p


def elliptic_ratio(a):
    """2 K(k)/pi with k = sin(a/2), by the arithmetic-geometric mean."""
    x, y = 1.0, math.cos(a / 2)
    for _ in range(30):
        x, y = 0.5 * (x + y), math.sqrt(x * y)
    return 1.0 / x


def mean_period(run):
    tc = upward_crossings(run.t, run["payload.thetaX"])
    return float((tc[-1] - tc[0]) / (len(tc) - 1))


def run(crane, out, reduced=False, stop=None, amplitudes=None):
    stop = stop or (10.0 if reduced else STOP)
    amps = amplitudes or ([6.0, 20.0] if reduced else AMPLITUDES)
    rows, runs = [], []
    for a in amps:
        rn = crane.run(f"A={a:g} deg nonlinear", params(a, NONLINEAR), stop, tag=NAME)
        rl = crane.run(f"A={a:g} deg linear", params(a, LINEAR), stop, tag=NAME)
        runs += [rn, rl]
        d = rn["payload.thetaX"] - rl["payload.thetaX"]
        Tn, Tl = mean_period(rn), mean_period(rl)
        # the frame's sway compliance in series with the pendulum stiffness m g / r: at t = 0 the
        # frame carries the released cable's horizontal force, m g A in the linear model (docs/specification.md §6)
        kx = 400.0 * 9.81 * (a / DEG) / abs(rl["midspan.x"][0])
        T_series = 2 * math.pi * math.sqrt(5.0 / 9.81) * math.sqrt(1 + 400.0 * 9.81 / 5.0 / kx)
        rows.append({"A_deg": a, "T_nl": Tn, "T_lin": Tl, "ratio": Tn / Tl,
                     "ratio_theory": elliptic_ratio(a / DEG), "T_linear_theory": 2 * math.pi * math.sqrt(5.0 / 9.81),
                     "k_sway": kx, "T_linear_series": T_series,
                     "max_diff_deg": peak(d) * DEG, "rel_diff": peak(d) / (a / DEG)})
    write_csv(f"{out}/{NAME}.csv", runs, ["payload.thetaX", "cable.tension", "midspan.z"])

    fig, ax = figure(1, 2, height=3.8, width=10)
    A = np.array([r["A_deg"] for r in rows])
    ax[0, 0].plot(A, [100 * (r["ratio"] - 1) for r in rows], "o-", label="model: $T_{nl}/T_{lin} - 1$")
    Af = np.linspace(A.min(), A.max(), 100)
    ax[0, 0].plot(Af, [100 * (elliptic_ratio(a / DEG) - 1) for a in Af], "k:", label="elliptic pendulum")
    ax[0, 0].set_xlabel("release angle A [deg]")
    ax[0, 0].set_ylabel("period lengthening [%]")
    ax[0, 0].legend(fontsize=8)
    ax[0, 1].plot(A, [100 * r["rel_diff"] for r in rows], "o-",
                  label=f"max $|\\theta_{{nl}}-\\theta_{{lin}}|$ / A over {stop:g} s")
    ax[0, 1].axvline(6.0, color="k", ls=":", lw=1, label="paper's 6 deg")
    ax[0, 1].set_xlabel("release angle A [deg]")
    ax[0, 1].set_ylabel("linear-nonlinear difference [% of A]")
    ax[0, 1].legend(fontsize=8)
    fig.suptitle("Free swing, r = 5 m, 2D: where linear and nonlinear part")
    save(fig, f"{out}/{NAME}.png")
    return {"rows": rows}
