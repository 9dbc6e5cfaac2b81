"""Shared machinery of the paper study: drives the packaged GantryCrane.fmu through the package's
FMU runner (gantrycrane.fmu), one instance per run, and writes CSVs and figures.

Every run is stepped with a fixed communication step (t_k = k h) and records the outputs listed
in OUTPUTS at every communication point, t = 0 included. The FMU's calculated parameters
(static.midspanZ, frame.f1, ...) are read after initialisation. Runs are cached by their
parameter set within one process, so figures that share runs (16 and 18) simulate them once.
Gravity in the analyses is each run's own g (its parameter, or the model description's start
value when the run does not set it), not a constant.
"""

import math
import pathlib
import time

import numpy as np

from ..fmu import Model, Refused

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402

DEG = 180.0 / math.pi

OUTPUTS = [
    "midspan.x", "midspan.y", "midspan.z", "midspan.moment",
    "trolley.s", "trolley.v", "trolley.a", "gantry.y", "gantry.v",
    "hoist.length", "hoist.rate", "payload.thetaX", "payload.thetaY",
    "cable.tension", "contact.fx", "contact.fz", "base.Rz", "max.swing",
]
FLAGS = ["flag.slackCable", "flag.endStop", "flag.notConverged"]
CALCULATED = ["static.midspanZ", "frame.f1", "frame.f2", "damping.alphaM", "damping.betaK"]

# docs/specification.md §5: the paper's Table 1 trolley profiles (accel [m/s^2], vmax [m/s]) over 0 -> 12 m
TABLE1 = {"V1": (0.5, 1.0), "V2": (1.0, 2.0), "V3": (1.5, 3.0)}
# Table 2: gantry 0.3 m/s^2 to 1.2 m/s over 9.6 m
TABLE2 = {"gantry.mode": 1, "gantry.y0": 0.0, "gantry.y1": 9.6, "gantry.vmax": 1.2,
          "gantry.accel": 0.3, "gantry.decel": 0.3, "gantry.tStart": 0.0}

PLANAR = {"options.planar": True, "gantry.mode": 0}
NONLINEAR, LINEAR = 0, 1


def trolley_profile(name, s1=12.0):
    accel, vmax = TABLE1[name]
    return {"trolley.mode": 1, "trolley.s0": 0.0, "trolley.s1": s1, "trolley.vmax": vmax,
            "trolley.accel": accel, "trolley.decel": accel, "trolley.tStart": 0.0}


class Run:
    """The recorded outputs of one run: run["midspan.z"] is a numpy array over run.t; run.g is
    the gravity the run used."""

    def __init__(self, label, start, t, data, calculated, messages, wall, g):
        self.label, self.start, self.t = label, dict(start), t
        self.data, self.calculated, self.messages, self.wall = data, calculated, messages, wall
        self.g = g

    def __getitem__(self, name):
        return self.t if name == "time" else self.data[name]

    def flag(self, name):
        return bool(np.any(self.data[name] > 0.5))


class Crane:
    """The packaged FMU, extracted once; run() simulates one parameter set."""

    def __init__(self, fmu_path, verbose=True):
        self.path = str(fmu_path)
        self.model = Model.open(self.path)
        self.md = self.model.md
        self.vars = self.model.vars
        self.verbose = verbose
        self._cache = {}
        self.total_wall = 0.0
        self.runs = 0

    def g(self, start):
        """The gravity of a parameter set: its g, else the model description's start value."""
        return float(start["g"]) if "g" in start else float(self.model.start("g"))

    def calculated(self, start, names=CALCULATED):
        """Calculated parameters for a parameter set (no stepping)."""
        return self.model.read(start, list(names), name="calc")

    def initial(self, start, names=("midspan.z",)):
        """Outputs at t = 0, i.e. in the initial static equilibrium (docs/specification.md §6)."""
        return self.model.read(start, list(names), name="init")

    def influence_line(self, start, s_grid):
        """Static z_C with the trolley (and payload) at rest at each s: the quasi-static
        reference a moving load is compared with."""
        z = []
        for s in s_grid:
            p = dict(start)
            p.update({"trolley.mode": 0, "trolley.s0": float(s), "trolley.s1": float(s),
                      "hoist.rate0": 0.0, "payload.theta0X": 0.0, "payload.theta0Y": 0.0,
                      "payload.omega0X": 0.0, "payload.omega0Y": 0.0})
            z.append(self.initial(p)["midspan.z"])
        return np.array(z)

    def run(self, label, start, stop, h=0.01, tag=""):
        key = (tuple(sorted(start.items())), float(stop), float(h))
        if key in self._cache:
            if self.verbose:
                print(f"  {tag:7s} {label:34s} {stop:5.1f} s, the same run as before (reused)", flush=True)
            return self._cache[key]
        began = time.monotonic()
        res = self.model.simulate(start, stop, h, OUTPUTS + FLAGS, calculated=CALCULATED,
                                  name=label, logging_on=True)
        if res.error is not None:
            raise Refused(f"{label}: {res.error}")
        messages = res.log.messages
        wall = time.monotonic() - began
        self.total_wall += wall
        self.runs += 1
        data = res.series()
        warnings = [m for (s, _, m) in messages if s >= 1]
        if self.verbose:
            note = f"  ({len(warnings)} warnings: {warnings[0][:70]})" if warnings else ""
            print(f"  {tag:7s} {label:34s} {stop:5.1f} s simulated in {wall:5.2f} s{note}", flush=True)
        result = Run(label, start, res.t, data, res.calculated, messages, wall, self.g(start))
        self._cache[key] = result
        return result


def write_csv(path, runs, names):
    """Wide CSV: time, then '<run label>:<variable>' columns (all runs share one time grid)."""
    path = pathlib.Path(path)
    path.parent.mkdir(parents=True, exist_ok=True)
    t = runs[0].t
    cols, header = [t], ["time"]
    for r in runs:
        assert len(r.t) == len(t)
        for name in names:
            cols.append(r[name])
            header.append(f"{r.label}:{name}")
    np.savetxt(path, np.column_stack(cols), delimiter=",", header=",".join(header), comments="",
               fmt="%.9g")
    return path


def save(fig, path):
    path = pathlib.Path(path)
    path.parent.mkdir(parents=True, exist_ok=True)
    fig.tight_layout()
    fig.savefig(path, dpi=100)
    plt.close(fig)
    return path


def figure(rows=1, cols=1, height=3.6, width=9.0, **kw):
    fig, ax = plt.subplots(rows, cols, figsize=(width, height * rows), squeeze=False, **kw)
    for a in ax.flat:
        a.grid(True, alpha=0.4)
    return fig, ax


# ---- analysis helpers ------------------------------------------------------------------------

def window(run, t0, t1=None):
    t1 = run.t[-1] if t1 is None else t1
    return (run.t >= t0 - 1e-9) & (run.t <= t1 + 1e-9)


def upward_crossings(t, x, mean=0.0):
    """Times where x - mean crosses zero upwards (linear interpolation)."""
    y = x - mean
    i = np.nonzero((y[:-1] < 0) & (y[1:] >= 0))[0]
    return t[i] - y[i] * (t[i + 1] - t[i]) / (y[i + 1] - y[i])


def crossings(t, x, mean=0.0):
    """Times of every zero crossing of x - mean (both directions)."""
    y = x - mean
    i = np.nonzero(np.sign(y[:-1]) * np.sign(y[1:]) < 0)[0]
    return t[i] - y[i] * (t[i + 1] - t[i]) / (y[i + 1] - y[i])


def swing_periods(run, t0, angle="payload.thetaX"):
    """Full swing periods from consecutive upward zero crossings after t0, each with the cable
    length at its midpoint: [(t_mid, T_measured, T_pendulum = 2 pi sqrt(r/g))]."""
    w = window(run, t0)
    tc = upward_crossings(run.t[w], run[angle][w])
    out = []
    for a, b in zip(tc[:-1], tc[1:]):
        tm = 0.5 * (a + b)
        r = np.interp(tm, run.t, run["hoist.length"])
        out.append((tm, b - a, 2 * math.pi * math.sqrt(r / run.g)))
    return out


def peak(x):
    return float(np.max(np.abs(x)))


def swing_average(run, t0, names, angle="payload.thetaX", t1=None):
    """Means of `names` over a whole number of swing periods after t0 (first to last upward zero
    crossing of the angle), the swing amplitude there and the window used."""
    w = window(run, t0, t1)
    tc = upward_crossings(run.t[w], run[angle][w])
    if len(tc) < 2:
        return None
    a, b = tc[0], tc[-1]
    fine = np.linspace(a, b, 20001)
    means = {n: float(np.trapezoid(np.interp(fine, run.t, run[n]), fine) / (b - a)) for n in names}
    ww = window(run, a, b)
    return {"t0": float(a), "t1": float(b), "periods": len(tc) - 1,
            "amplitude": peak(run[angle][ww]), "means": means}


def conclusion2(run, t0, mass_payload, mass_trolley, t1=None):
    """z_C, cable tension and vertical beam load averaged over whole swing periods after t0,
    against the static values: the check of the paper's conclusion 2."""
    avg = swing_average(run, t0, ["midspan.z", "cable.tension", "contact.fz"], t1=t1)
    if avg is None:
        return None
    m = avg["means"]
    th = avg["amplitude"]
    zs = run.calculated["static.midspanZ"]
    a, b = avg["t0"], avg["t1"]
    w = window(run, a, b)
    t, theta, r = run.t[w], run["payload.thetaX"][w], run["hoist.length"][w]
    mean_sq = float(np.trapezoid(theta**2, t) / (b - a))
    # the model's own tension against the pendulum's m (g cos(theta) + r theta_dot^2) (trolley at
    # rest, constant hoist rate: r_dd = 0, a_c only the beam's small vibration)
    G = run.g
    rate = np.gradient(run["payload.thetaX"], run.t)[w]
    pend = mass_payload * (G * np.cos(theta) + r * rate**2)
    resid = float(np.max(np.abs(run["cable.tension"][w] - pend)) / (mass_payload * G)) if mass_payload else 0.0
    return {
        "theta_rms_deg": math.sqrt(mean_sq) * DEG, "T_theory_rms_rel": mean_sq / 2,
        "T_identity_resid": resid,
        "window": (avg["t0"], avg["t1"]), "periods": avg["periods"], "amplitude_deg": th * DEG,
        "z_mean": m["midspan.z"], "z_static": zs, "z_mean_rel": m["midspan.z"] / zs - 1,
        "T_mean_rel": m["cable.tension"] / (mass_payload * G) - 1 if mass_payload else 0.0,
        "T_theory_rel": th * th / 4,
        "fz_mean_rel": -m["contact.fz"] / ((mass_payload + mass_trolley) * G) - 1,
    }
