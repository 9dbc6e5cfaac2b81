"""The summaries of one run: physical definitions (docs/sweeps.md § Summaries).

A run is sampled at every communication point t_k = k h, t = 0 included. Units are SI, except
angles, which are in degrees.

Named summaries:

- `peak_zC` [m]: the peak mid-span deflection max_t |z_C(t)|, t = 0 included: the FMU's running
  maximum `max.midspanZ` at the stop time (tracked over every internal step, so it does not
  depend on the recording step).
- `daf_zC` [-]: the dynamic amplification `peak_zC / |static.midspanZ|`, with the FMU's static
  mid-span deflection under trolley and payload standing at mid-span.
- `peak_swing` [deg]: the peak swing angle, the cable's angle from the vertical
  (acos(-e_Z), both directions together): the FMU's running maximum `max.swing`.
- `peak_tension` [N]: the peak cable tension, the FMU's `max.tension`.
- `peak_stress` [Pa]: the peak combined normal stress at mid-span, the FMU's `max.stress`
  (sigma = |M_v| h / 2 I_v + |M_l| b / 2 I_l + |N| / A, docs/specification.md § 8).
- `t_rest` [s]: the time from which trolley and gantry stay at rest to the stop time (the
  drives' last stop); NaN if a drive still moves at the stop time.
- `residual_swing` [deg]: the largest swing angle in the window [t_rest, stop], i.e. the swing
  left once the drives have stopped (with the gantry at rest throughout, once the trolley has
  stopped); NaN where t_rest is. The angle is atan(sqrt(tan^2 theta_X + tan^2 theta_Y)) (the
  same angle as max.swing) at the recorded points.
- `settling_zC` [m]: the settling value of z_C, its time mean over the last `settle_window`
  seconds (trapezoidal rule over the recorded points).

Generic summaries of any FMU variable V: `peak:V` = max |V|, `max:V`, `min:V`, `final:V` (at
the stop time), `settle:V` (the mean over the last `settle_window` seconds).
"""

import math

import numpy as np

DEG = 180.0 / math.pi
REST = 1e-9  # [m/s]: a drive whose |speed| stays below this is at rest

NAMED = {
    "peak_zC": ("max.midspanZ",),
    "daf_zC": ("max.midspanZ", "static.midspanZ"),
    "peak_swing": ("max.swing",),
    "peak_tension": ("max.tension",),
    "peak_stress": ("max.stress",),
    "t_rest": ("trolley.v", "gantry.v"),
    "residual_swing": ("trolley.v", "gantry.v", "payload.thetaX", "payload.thetaY"),
    "settling_zC": ("midspan.z",),
}
GENERIC = ("peak", "max", "min", "final", "settle")
DEFAULT = ("peak_zC", "peak_swing", "peak_tension", "peak_stress", "residual_swing",
           "settling_zC")
UNITS = {"peak_zC": "m", "daf_zC": "-", "peak_swing": "deg", "peak_tension": "N",
         "peak_stress": "Pa", "t_rest": "s", "residual_swing": "deg", "settling_zC": "m"}


def allowed():
    return sorted(NAMED) + [f"{g}:VARIABLE" for g in GENERIC]


def parse(name):
    """The FMU variable a generic summary reads (None for a named one); ValueError if the name
    is neither."""
    if name in NAMED:
        return None
    kind, sep, var = name.partition(":")
    if sep and kind in GENERIC and var:
        return var
    raise ValueError(f"unknown summary {name!r}; allowed: {', '.join(allowed())}")


def signals(names):
    """The FMU variables the summaries `names` need, in a stable order."""
    out = []
    for n in names:
        need = NAMED[n] if n in NAMED else (parse(n),)
        out += [v for v in need if v not in out]
    return out


def swing_angle(theta_x, theta_y):
    """The cable's angle from the vertical from the two reported deflections
    (theta_X = atan2(e_X, -e_Z), theta_Y = atan2(e_Y, -e_Z)), in rad."""
    return np.arctan(np.hypot(np.tan(theta_x), np.tan(theta_y)))


def rest_time(t, *speeds):
    """The first recorded time from which every speed stays at rest (|v| <= REST) to the end;
    NaN if one is still moving at the end."""
    moving = np.zeros(len(t), dtype=bool)
    for v in speeds:
        moving |= np.abs(np.asarray(v)) > REST
    if moving[-1]:
        return math.nan
    idx = np.nonzero(moving)[0]
    return float(t[0] if len(idx) == 0 else t[idx[-1] + 1])


def window_mean(t, x, width):
    """The time mean of x over [t_end - width, t_end] (trapezoidal, the window's start
    interpolated)."""
    t, x = np.asarray(t, float), np.asarray(x, float)
    a = t[-1] - width
    inside = t > a
    tw = np.concatenate(([a], t[inside]))
    xw = np.concatenate(([np.interp(a, t, x)], x[inside]))
    return float(np.trapezoid(xw, tw) / (tw[-1] - tw[0]))


def compute(names, t, sig, settle_window):
    """The summaries `names` of one run: `t` the recorded times, `sig` {variable: array over t}
    (calculated parameters as arrays or scalars)."""
    t = np.asarray(t, float)
    final = lambda v: float(np.asarray(sig[v]).reshape(-1)[-1])  # noqa: E731
    out = {}
    for n in names:
        if n == "peak_zC":
            out[n] = final("max.midspanZ")
        elif n == "daf_zC":
            static = abs(final("static.midspanZ"))
            out[n] = final("max.midspanZ") / static if static > 0 else math.nan
        elif n == "peak_swing":
            out[n] = final("max.swing") * DEG
        elif n == "peak_tension":
            out[n] = final("max.tension")
        elif n == "peak_stress":
            out[n] = final("max.stress")
        elif n == "t_rest":
            out[n] = rest_time(t, sig["trolley.v"], sig["gantry.v"])
        elif n == "residual_swing":
            t0 = rest_time(t, sig["trolley.v"], sig["gantry.v"])
            if math.isnan(t0):
                out[n] = math.nan
            else:
                w = t >= t0
                ang = swing_angle(np.asarray(sig["payload.thetaX"])[w],
                                  np.asarray(sig["payload.thetaY"])[w])
                out[n] = float(np.max(ang)) * DEG
        elif n == "settling_zC":
            out[n] = window_mean(t, sig["midspan.z"], settle_window)
        else:
            kind, _, var = n.partition(":")
            x = np.asarray(sig[var], float)
            out[n] = {"peak": lambda: float(np.max(np.abs(x))),
                      "max": lambda: float(np.max(x)),
                      "min": lambda: float(np.min(x)),
                      "final": lambda: float(x[-1]),
                      "settle": lambda: window_mean(t, x, settle_window)}[kind]()
    return out
