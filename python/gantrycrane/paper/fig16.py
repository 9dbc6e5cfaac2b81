"""Paper fig. 16 (case III, 3D): trolley with the Table 1 profiles [V1 / V2 / V3] over 0 -> 12 m
and the gantry with Table 2 (0.3 m/s^2 to 1.2 m/s over 9.6 m: 0-4-8-12 s), payload 400 kg,
hoisted at the default rate; swing angles theta_X (along the beam) and theta_Y (along the rails),
linear vs nonlinear payload model [30 s].

Choices: the 3D frame with the default Rayleigh damping (3 % on modes 1 and 2, the out-of-plane
sways; see damping3d.py), default 10 kg trolley, r = 5 m - 0.05 m/s t.
"""

from .common import DEG, LINEAR, NONLINEAR, TABLE2, figure, peak, save, trolley_profile, write_csv

NAME = "fig16"
PROFILES = ["V1", "V2", "V3"]
STOP = 30.0


def params(profile, model, mass=400.0):
    p = {"options.planar": False}
    p.update(trolley_profile(profile))
    p.update(TABLE2)
    p.update({"payload.mass": mass, "payload.model": model})
    return p


def pairs(crane, profiles, stop, tag):
    return [(crane.run(f"{v} nonlinear", params(v, NONLINEAR), stop, tag=tag),
             crane.run(f"{v} linear", params(v, LINEAR), stop, tag=tag)) for v in profiles]


def run(crane, out, reduced=False, stop=None):
    stop = stop or (3.0 if reduced else STOP)
    profiles = ["V2"] if reduced else PROFILES
    runs = pairs(crane, profiles, stop, NAME)
    summary = {}
    for (rn, rl), v in zip(runs, profiles):
        s = {}
        for ang in ("thetaX", "thetaY"):
            a, b = rn[f"payload.{ang}"], rl[f"payload.{ang}"]
            s[ang] = {"max_nl_deg": peak(a) * DEG, "max_lin_deg": peak(b) * DEG,
                      "max_diff_deg": peak(a - b) * DEG, "rel_diff": peak(a - b) / max(peak(a), 1e-30)}
        s["max_swing_deg"] = float(rn["max.swing"][-1] * DEG)
        summary[v] = s
    write_csv(f"{out}/{NAME}.csv", [r for p in runs for r in p],
              ["trolley.s", "gantry.y", "hoist.length", "payload.thetaX", "payload.thetaY"])

    fig, ax = figure(len(runs), 2, height=2.6, width=11, sharex=True)
    for i, ((rn, rl), v) in enumerate(zip(runs, profiles)):
        for j, (ang, sym) in enumerate((("thetaX", r"\theta_X"), ("thetaY", r"\theta_Y"))):
            a = ax[i, j]
            a.plot(rn.t, rn[f"payload.{ang}"] * DEG, "C0", label=f"{v} nonlinear")
            a.plot(rl.t, rl[f"payload.{ang}"] * DEG, "C3", ls="--", lw=1, label=f"{v} linear")
            a.set_ylabel(f"${sym}$ [deg]")
            a.legend(fontsize=8)
    ax[0, 0].set_title(r"$\theta_X$ (trolley direction)")
    ax[0, 1].set_title(r"$\theta_Y$ (gantry direction)")
    ax[-1, 0].set_xlabel("time [s]")
    ax[-1, 1].set_xlabel("time [s]")
    fig.suptitle("Fig. 16: 3D, Table 1 trolley + Table 2 gantry, 400 kg payload")
    save(fig, f"{out}/{NAME}.png")
    return summary
