"""Paper fig. 8 (case I, 2D): a moving mass of 100 / 300 / 500 kg (no payload) runs at 9 m/s
from s = 0 and brakes in 0.01 s (900 m/s^2) to rest at mid-span, s = L/2 = 6 m; z_C against its
static value.

Choices (docs/specification.md §9 brackets and ours):
- [4 s] simulated.
- Planar frame (options.planar = true), gantry at rest (gantry.mode = 0), payload.mass = 0.
- trolley.mode = 2 (constant speed, then a stop): s0 = 0, vmax = 9 m/s, s1 = 6 m, decel = 900.
- solver.dt = 1 ms (ours, not the paper's): the 10 ms braking pulse is then resolved
  (docs/model.md: at the default 10 ms z_C converges only at order 1.6 across the pulse); the
  figure also reports the default-dt run of 500 kg to show the difference.
- The static value is the FMU's calculated parameter static.midspanZ for each mass.
"""

import numpy as np

from .common import PLANAR, figure, save, write_csv, window

NAME = "fig08"
MASSES = [100.0, 300.0, 500.0]
STOP = 4.0
DT = 0.001


def params(mass, dt=DT):
    p = dict(PLANAR)
    p.update({"payload.mass": 0.0, "trolley.mass": mass, "trolley.mode": 2, "trolley.s0": 0.0,
              "trolley.s1": 6.0, "trolley.vmax": 9.0, "trolley.decel": 900.0,
              "trolley.tStart": 0.0, "solver.dt": dt})
    return p


def run(crane, out, reduced=False, stop=None):
    stop = stop or (1.5 if reduced else STOP)
    masses = [500.0] if reduced else MASSES
    runs = [crane.run(f"m{m:.0f}", params(m), stop, h=DT, tag=NAME) for m in masses]
    summary = {}
    for r, m in zip(runs, masses):
        z = r["midspan.z"]
        zs = r.calculated["static.midspanZ"]
        stop_t = float(r.t[np.argmax(r["trolley.v"] <= 1e-12)])
        late = window(r, r.t[-1] - 0.5)
        summary[f"m{m:.0f}"] = {
            "static": zs, "min": float(z.min()), "t_min": float(r.t[np.argmin(z)]),
            "DAF": float(z.min() / zs), "final": float(z[-1]),
            "final_rel_err": float(z[-1] / zs - 1), "stop_time": stop_t,
            "late_span": float(z[late].max() - z[late].min()),
            "x_peak": float(np.max(np.abs(r["midspan.x"]))),
        }
    if not reduced:
        coarse = crane.run("m500 dt=10ms", params(500.0, dt=0.01), stop, h=0.01, tag=NAME)
        summary["m500_dt10ms_min"] = float(coarse["midspan.z"].min())
    write_csv(f"{out}/{NAME}.csv", runs, ["trolley.s", "trolley.v", "midspan.z", "midspan.x", "contact.fz"])

    fig, ax = figure(2, 1, height=3.3, sharex=True)
    for i, (r, m) in enumerate(zip(runs, masses)):
        c = f"C{i}"
        ax[0, 0].plot(r.t, r["midspan.z"] * 1e3, c, label=f"{m:.0f} kg")
        ax[0, 0].axhline(r.calculated["static.midspanZ"] * 1e3, color=c, ls=":", lw=1.2,
                         label=f"{m:.0f} kg static")
        ax[1, 0].plot(r.t, r["midspan.x"] * 1e3, c, label=f"{m:.0f} kg")
    ax[0, 0].set_ylabel("mid-span $z_C$ [mm]")
    ax[0, 0].legend(ncol=3, fontsize=8)
    ax[1, 0].set_ylabel("mid-span $x_C$ [mm]")
    ax[1, 0].set_xlabel("time [s]")
    ax[1, 0].legend(fontsize=8)
    ax[0, 0].set_title("Fig. 8: moving mass at 9 m/s braking in 0.01 s to rest at mid-span (2D)")
    save(fig, f"{out}/{NAME}.png")
    return summary
