"""Paper fig. 9 (case I, 2D): a moving mass travels the whole beam, 0 -> 12 m, with the three
Table 1 profiles V1 (0.5 m/s^2, 1 m/s), V2 (1 m/s^2, 2 m/s), V3 (1.5 m/s^2, 3 m/s); z_C.

Choices (docs/specification.md §9 brackets and ours):
- [500 kg moving mass, no payload], [16 s].
- Planar frame, gantry at rest, default solver.dt = 10 ms.
- Static references (dotted): static.midspanZ (the mass at rest at mid-span) and the
  quasi-static influence line z_C,static(s(t)), i.e. the FMU's initial equilibrium with the mass
  at rest at s (computed on a 0.25 m grid and interpolated), so the dynamic part can be read off.
"""

import numpy as np

from .common import PLANAR, figure, save, trolley_profile, write_csv

NAME = "fig09"
PROFILES = ["V1", "V2", "V3"]
STOP = 16.0


def params(profile):
    p = dict(PLANAR)
    p.update({"payload.mass": 0.0, "trolley.mass": 500.0})
    p.update(trolley_profile(profile))
    return p


def run(crane, out, reduced=False, stop=None):
    stop = stop or (3.0 if reduced else STOP)
    profiles = ["V3"] if reduced else PROFILES
    runs = [crane.run(v, params(v), stop, tag=NAME) for v in profiles]
    grid = np.linspace(0.0, 12.0, 13 if reduced else 49)
    line = crane.influence_line(params("V1"), grid)
    summary = {"static": runs[0].calculated["static.midspanZ"], "influence_min": float(line.min())}
    for r, v in zip(runs, profiles):
        z = r["midspan.z"]
        zq = np.interp(r["trolley.s"], grid, line)
        r.data["quasiStatic.z"] = zq
        summary[v] = {"min": float(z.min()), "t_min": float(r.t[np.argmin(z)]),
                      "s_at_min": float(r["trolley.s"][np.argmin(z)]),
                      "DAF": float(z.min() / line.min()),
                      "max_dyn": float(np.max(np.abs(z - zq))),
                      "final": float(z[-1]), "x_peak": float(np.max(np.abs(r["midspan.x"])))}
    write_csv(f"{out}/{NAME}.csv", runs, ["trolley.s", "trolley.v", "midspan.z", "quasiStatic.z", "midspan.x"])

    fig, ax = figure(2, 1, height=3.3, sharex=True)
    a = ax[0, 0]
    for i, (r, v) in enumerate(zip(runs, profiles)):
        a.plot(r.t, r["midspan.z"] * 1e3, f"C{i}", label=f"{v}")
        a.plot(r.t, r.data["quasiStatic.z"] * 1e3, f"C{i}", ls=":", lw=1.2, label=f"{v} quasi-static")
        ax[1, 0].plot(r.t, (r["midspan.z"] - r.data["quasiStatic.z"]) * 1e6, f"C{i}", lw=1, label=v)
    a.axhline(summary["static"] * 1e3, color="k", ls=":", lw=1, label="static, mass at mid-span")
    a.set_ylabel("mid-span $z_C$ [mm]")
    a.legend(ncol=2, fontsize=8)
    a.set_title("Fig. 9: 500 kg moving mass, Table 1 profiles over 0 -> 12 m (2D)")
    ax[1, 0].set_ylabel(r"$z_C - z_{C,static}(s(t))$ [$\mu$m]")
    ax[1, 0].set_xlabel("time [s]")
    ax[1, 0].legend(fontsize=8)
    save(fig, f"{out}/{NAME}.png")
    return summary
