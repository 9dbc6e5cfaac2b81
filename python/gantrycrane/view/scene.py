"""A recorded run as geometry: the frame's stations (undeformed, in the ground frame, and
their elastic displacement), the trolley, the payload, at every recorded time.

The FMU's stations (model/src/structure/deformed_shape.rs, docs/view.md): k = 1..21 up the left column
from its base (x = 0) to the left corner, 21..51 along the top beam (z = frame.H) to the right
corner (x = frame.L), 51..71 down the right column; equal parts of each member, 20 on a column
and 30 on the beam, for any mesh. The frame's points are in the gantry's frame (Y0 = 0) and
travel with it along Y by gantry.y; frame.u*[k] is the displacement relative to that moving
base, at true scale.
"""

import numpy as np

LEG_SEGMENTS, TOP_SEGMENTS = 20, 30
STATIONS = 2 * LEG_SEGMENTS + TOP_SEGMENTS + 1  # 71
LEFT_CORNER, MIDSPAN, RIGHT_CORNER = 21, 36, 51  # 1-based station numbers
_K = range(1, STATIONS + 1)
DISPLACEMENTS = [f"frame.u{c}[{k}]" for c in "xyz" for k in _K]
UNDEFORMED = [f"frame.{c}0[{k}]" for c in "xz" for k in _K]
MOTION = ["trolley.s", "gantry.y", "payload.x", "payload.y", "payload.z", "hoist.length",
          "midspan.x", "midspan.y", "midspan.z"]
RECORD = MOTION + DISPLACEMENTS
CALCULATED = ["frame.L", "frame.H"] + UNDEFORMED
DEFAULTS = {"frame.L": 12.0, "frame.H": 6.0}


def layout(L, H):
    """Undeformed (x0, z0) of the 71 stations of a frame of span L and height H: the FMU's
    layout (equal parts of each member), for recordings without frame.x0/z0."""
    up = np.linspace(0.0, H, LEG_SEGMENTS + 1)
    across = np.linspace(0.0, L, TOP_SEGMENTS + 1)
    x0 = np.concatenate([np.zeros(LEG_SEGMENTS), across, np.full(LEG_SEGMENTS, L)])
    z0 = np.concatenate([up[:-1], np.full(TOP_SEGMENTS + 1, H), up[::-1][1:]])
    return x0, z0


class Scene:
    """t[n]; x0[71], z0[71] (gantry frame); u[n, 71, 3] the stations' elastic displacement
    (zeros when the recording has none: `deformed` is False); gantry_y[n]; trolley_s[n];
    payload[n, 3] (ground frame); H, L."""

    def __init__(self, t, x0, z0, u, gantry_y, trolley_s, payload, L, H, deformed=True):
        self.t, self.x0, self.z0, self.u = np.asarray(t, float), x0, z0, u
        self.gantry_y, self.trolley_s, self.payload = gantry_y, trolley_s, payload
        self.L, self.H, self.deformed = float(L), float(H), deformed

    def __len__(self):
        return len(self.t)

    def stations(self):
        """Undeformed station positions in the ground frame, [n, 71, 3]."""
        n = len(self.t)
        p = np.empty((n, STATIONS, 3))
        p[:, :, 0] = self.x0
        p[:, :, 1] = self.gantry_y[:, None]
        p[:, :, 2] = self.z0
        return p

    def trolley_u(self):
        """The beam's displacement at the trolley, [n, 3]: linear between the two top-beam
        stations either side of x0[21] + trolley.s (0.4 m apart at the default span)."""
        beam = slice(LEFT_CORNER - 1, RIGHT_CORNER)
        xb = self.x0[beam]
        ub = self.u[:, beam, :]
        x = xb[0] + self.trolley_s
        j = np.clip(np.searchsorted(xb, x) - 1, 0, len(xb) - 2)
        w = ((x - xb[j]) / (xb[j + 1] - xb[j]))[:, None]
        rows = np.arange(len(x))
        return (1 - w) * ub[rows, j] + w * ub[rows, j + 1]

    def trolley(self):
        """The trolley's true position (on the deflected beam), ground frame, [n, 3]."""
        p = np.column_stack([self.x0[LEFT_CORNER - 1] + self.trolley_s, self.gantry_y,
                             np.full(len(self.t), self.H)])
        return p + self.trolley_u()

    def largest(self):
        """Index of the recorded time of the largest |u| over the stations; without the
        displacements (`deformed` False), of the payload's largest horizontal offset from
        the trolley (the largest swing)."""
        if not self.deformed:
            d = self.payload[:, :2] - self.trolley()[:, :2]
            return int(np.argmax(np.hypot(d[:, 0], d[:, 1])))
        return int(np.argmax(np.linalg.norm(self.u, axis=2).max(axis=1)))

    def every(self, interval):
        """Indices of the recorded times one `interval` apart (every recorded time if the
        interval is at most the recording's step)."""
        if interval is None or len(self.t) < 2:
            return np.arange(len(self.t))
        n = max(1, int(round(interval / (self.t[1] - self.t[0]))))
        return np.arange(0, len(self.t), n)


def from_series(series, params):
    """A Scene of recorded columns {name: array} (the FMU's output names; "time" the times)
    and parameters {name: value} (frame.L, frame.H and, if read from the FMU, frame.x0/z0[k];
    missing ones take the FMU's defaults). Without frame.u*[k] columns the frame is drawn
    undeformed; without gantry.y it stays at Y = 0."""
    missing = [n for n in ("time", "trolley.s", "payload.x", "payload.y", "payload.z")
               if n not in series]
    if missing:
        raise KeyError(f"the recording has no {', '.join(missing)} column")
    L = float(params.get("frame.L", DEFAULTS["frame.L"]))
    H = float(params.get("frame.H", DEFAULTS["frame.H"]))
    if all(n in params for n in UNDEFORMED):
        x0 = np.array([params[f"frame.x0[{k}]"] for k in _K])
        z0 = np.array([params[f"frame.z0[{k}]"] for k in _K])
    else:
        x0, z0 = layout(L, H)
    t = np.asarray(series["time"], float)
    deformed = all(n in series for n in DISPLACEMENTS)
    if deformed:
        u = np.stack([np.column_stack([series[f"frame.u{c}[{k}]"] for k in _K]) for c in "xyz"],
                     axis=2)
    else:
        u = np.zeros((len(t), STATIONS, 3))
    gy = np.asarray(series.get("gantry.y", np.zeros(len(t))), float)
    payload = np.column_stack([series["payload.x"], series["payload.y"], series["payload.z"]])
    return Scene(t, x0, z0, u, gy, np.asarray(series["trolley.s"], float), payload, L, H,
                 deformed)


def simulate(model, params=None, stop_time=None, step=None):
    """Runs the FMU (a gantrycrane.fmu.Model) on a fixed grid (default: its default
    experiment's stop time and step), recording RECORD; returns (Scene, Result)."""
    exp = model.md.defaultExperiment
    stop = float(exp.stopTime if stop_time is None else stop_time)
    h = float(exp.stepSize if step is None else step)
    res = model.simulate(params or {}, stop, h, RECORD, calculated=CALCULATED, name="view",
                         logging_on=False, setup_stop_time=True)
    if res.error is not None:
        from ..fmu import Refused

        raise Refused(res.error)
    series = {"time": res.t, **res.series()}
    return from_series(series, res.calculated), res


def read_recording(path):
    """{column: array} of a recording: a CSV with a header of names (fmpy's, the drive
    systems' or a sweep's results; quoted or not, Booleans as True/False) or a Parquet file
    (a sweep's timeseries/<case>.parquet). Columns named "crane.<output>" (the drive systems'
    CSVs) are also given as "<output>"."""
    import pathlib

    path = pathlib.Path(path)
    if path.suffix == ".parquet":
        import pyarrow.parquet as pq

        table = pq.read_table(path)
        cols = {n: np.asarray(table.column(n).to_numpy(zero_copy_only=False), float)
                for n in table.column_names}
    else:
        import csv

        with open(path, newline="") as f:
            rows = list(csv.reader(f))
        header, body = rows[0], [r for r in rows[1:] if r]
        flags = {"true": 1.0, "false": 0.0}

        def number(x):
            try:
                return float(x)
            except ValueError:
                return flags.get(x.strip().lower(), np.nan)

        data = np.array([[number(x) for x in r] for r in body])
        cols = {n.strip(): data[:, j] for j, n in enumerate(header)}
    for n in list(cols):
        if n.startswith("crane.") and n[len("crane."):] not in cols:
            cols[n[len("crane."):]] = cols[n]
    return cols
