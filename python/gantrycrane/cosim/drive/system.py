"""The crane drive system of OspSystemStructure.xml, run by two masters:

- `run_fmpy`: the package's fmpy master (gantrycrane.cosim.master: FMU2Slave instances from
  the package's FMU runner, gantrycrane.fmu), stepping both FMUs with the same fixed
  communication step. `algorithm="jacobi"` is what libcosim's fixed-step algorithm does: every
  FMU steps from t_k with the inputs it got at t_k, then all outputs are passed on; with
  `"gauss-seidel"` the crane steps first and the drives see its outputs at t_(k+1) before
  they step (an O(h) smaller coupling delay, used to show the coupling error).
- `run_libcosim`: libcosim through libcosimpy, loading the OSP system structure.

Both read the simulators, initial values and connections from the same OspSystemStructure.xml,
so they run the same system. `metrics` turns a run into the numbers of docs/drive-system.md.
"""

from __future__ import annotations

import math
import pathlib
import tempfile
import xml.etree.ElementTree as ET

import numpy as np

from ..osp import NS, read_simulators, retarget

HERE = pathlib.Path(__file__).resolve().parent
OSP = HERE / "OspSystemStructure.xml"

# What a run records: (simulator, variable) -> column name.
RECORD = [
    ("crane", "trolley.s"), ("crane", "trolley.v"), ("crane", "trolley.a"),
    ("crane", "drive.trolleyForce"), ("crane", "payload.thetaX"), ("crane", "payload.thetaY"),
    ("crane", "payload.x"), ("crane", "midspan.z"), ("crane", "cable.tension"),
    ("crane", "gantry.y"), ("crane", "hoist.length"), ("crane", "flag.endStop"),
    ("drives", "trolley.accelerationCmd"), ("drives", "trolley.driveForce"),
    ("drives", "trolley.loadForce"), ("drives", "trolley.forceDemand"),
    ("drives", "trolley.vReference"), ("drives", "trolley.sReference"),
    ("drives", "trolley.vProfile"), ("drives", "trolley.limited"),
    ("drives", "shaper.period"), ("drives", "shaper.duration"),
    ("crane", "hoist.rate"), ("crane", "hoist.acceleration"), ("crane", "drive.hoistForce"),
    ("crane", "flag.minLength"),
    ("drives", "hoist.accelerationCmd"), ("drives", "hoist.driveForce"),
    ("drives", "hoist.loadForce"), ("drives", "hoist.forceDemand"),
    ("drives", "hoist.sReference"), ("drives", "hoist.vReference"), ("drives", "hoist.limited"),
    # with payload.x, what gantrycrane.view draws (--from the CSV)
    ("crane", "payload.y"), ("crane", "payload.z"),
]


def column(sim, name):
    return f"{sim}.{name}"


def read_structure(path=OSP):
    """Simulators {name: (source path, {variable: (type, value)})}, connections
    [(out sim, out var, in sim, in var)], base step."""
    root = ET.parse(path).getroot()
    sims = read_simulators(root, pathlib.Path(path).parent)
    conns = []
    for c in root.find("osp:Connections", NS):
        a, b = c.findall("osp:Variable", NS)
        conns.append((a.get("simulator"), a.get("name"), b.get("simulator"), b.get("name")))
    step = float(root.find("osp:BaseStepSize", NS).text)
    return sims, conns, step


def with_overrides(sims, overrides, fmu_dir=None):
    """A copy of `sims` with initial values overridden ({(sim, var): (type, value)}) and the
    sources taken from `fmu_dir` if given."""
    out = {}
    for name, (source, values) in sims.items():
        values = dict(values)
        for (s, var), tv in (overrides or {}).items():
            if s == name:
                values[var] = tv
        if fmu_dir is not None:
            source = pathlib.Path(fmu_dir) / source.name
        out[name] = (source, values)
    return out


# ---------------------------------------------------------------------------------------
# fmpy master


def run_fmpy(stop_time=30.0, step=None, overrides=None, fmu_dir=None, algorithm="jacobi",
             structure=OSP):
    """Steps the system with the package's fmpy master (gantrycrane.cosim.master), the values
    read once the new inputs are set; returns {column: np.array} with "time"."""
    from .. import master

    sims, conns, base = read_structure(structure)
    sims = with_overrides(sims, overrides, fmu_dir)
    plain = {name: (source, {var: value for var, (_, value) in values.items()})
             for name, (source, values) in sims.items()}
    rows = master.run_fmpy(plain, [(*c, None, 0.0) for c in conns], step or base, stop_time,
                           RECORD, algorithm, order=["crane", "drives"])
    return to_columns(rows)


def to_columns(rows):
    out = {"time": rows[:, 0]}
    for j, (s, v) in enumerate(RECORD):
        out[column(s, v)] = rows[:, j + 1]
    return out


# ---------------------------------------------------------------------------------------
# libcosim


def run_libcosim(stop_time=30.0, step=None, overrides=None, fmu_dir=None, structure=OSP):
    """Runs the system in libcosim (libcosimpy) from an OSP system structure; returns
    {column: np.array} with "time". Overrides and another step size are written into a
    temporary copy of the structure file (libcosim reads it, as cosim-cli would)."""
    from libcosimpy.CosimExecution import CosimExecution
    from libcosimpy.CosimObserver import CosimObserver
    from libcosimpy.CosimLogging import CosimLogLevel, log_output_level

    log_output_level(CosimLogLevel.WARNING)
    sims, _, base = read_structure(structure)
    h = step or base
    values = {}
    for (sim, var), typed in (overrides or {}).items():
        values.setdefault(sim, {})[var] = typed
    with tempfile.TemporaryDirectory() as tmp:
        path = retarget(structure, pathlib.Path(tmp) / "OspSystemStructure.xml", h, fmu_dir, values)
        execution = CosimExecution.from_osp_config_file(osp_path=str(path))
        observer = CosimObserver.create_last_value()
        execution.add_observer(observer=observer)
        index = {s: execution.slave_index_from_instance_name(s) for s in sims}
        variables = {s: {v.name.decode(): (v.reference, v.type)
                         for v in execution.slave_variables(slave_index=index[s])} for s in sims}
        n = int(round(stop_time / h))
        rows = np.empty((n + 1, len(RECORD) + 1))

        def record(k):
            rows[k, 0] = k * h
            for j, (s, var) in enumerate(RECORD):
                vr, kind = variables[s][var]
                if kind == 0:  # real
                    x = observer.last_real_values(slave_index=index[s], variable_references=[vr])[0]
                elif kind == 1:  # integer
                    x = observer.last_integer_values(slave_index=index[s], variable_references=[vr])[0]
                else:
                    x = observer.last_boolean_values(slave_index=index[s], variable_references=[vr])[0]
                rows[k, j + 1] = float(x)

        assert execution.step(step_count=1), "libcosim failed the first step"
        # The last-value observer holds the values after a step: the first row is read after
        # step 1, so row 0 (t = 0) is taken from the initial values below.
        record(1)
        for k in range(2, n + 1):
            assert execution.step(step_count=1), f"libcosim failed step {k}"
            record(k)
        rows[0, 0] = 0.0
        rows[0, 1:] = np.nan
        return to_columns(rows)


# ---------------------------------------------------------------------------------------
# Numbers


# The move is done when the trolley stays within this of its target, this slow.
SETTLE_POSITION = 0.05  # m
SETTLE_SPEED = 0.05  # m/s


def metrics(run, distance=12.0):
    """Residual swing after the move (max |theta_X| from 1 s after the shaped reference has
    ended to the end of the run), peak drive force, move times (reference; until settled
    within SETTLE_POSITION and SETTLE_SPEED for good); the hoist's numbers (`hoist_metrics`).
    A run without a trolley move gives only the hoist's."""
    t = run["time"]
    v_ref = run["drives.trolley.vReference"]
    moving = np.nonzero(np.abs(v_ref) > 0.0)[0]
    if len(moving) == 0:
        return hoist_metrics(run)
    # A run that stops before the reference has ended (say --stop 2) has no end, no settling
    # and no residual swing: inf, inf and NaN.
    t_start = t[max(moving[0] - 1, 0)]
    t_ref_end = t[moving[-1] + 1] if moving[-1] + 1 < len(t) else math.inf
    s = run["crane.trolley.s"]
    s0 = s[1] if np.isnan(s[0]) else s[0]
    target = s0 + distance
    outside = np.nonzero((np.abs(s - target) > SETTLE_POSITION) | (np.abs(run["crane.trolley.v"]) > SETTLE_SPEED))[0]
    if len(outside) == 0:
        t_settled = t[0]
    else:
        t_settled = t[outside[-1] + 1] if outside[-1] + 1 < len(t) else math.inf
    after = t >= t_ref_end + 1.0
    theta = run["crane.payload.thetaX"]
    residual = float(np.nanmax(np.abs(theta[after]))) if after.any() else math.nan
    return {
        "move_start": float(t_start),
        "reference_end": float(t_ref_end),
        "reference_time": float(t_ref_end - t_start),
        "settled_time": float(t_settled - t_start),
        "residual_swing_rad": residual,
        "peak_swing_rad": float(np.nanmax(np.abs(theta))),
        "peak_drive_force_N": float(np.nanmax(np.abs(run["drives.trolley.driveForce"]))),
        "peak_crane_trolley_force_N": float(np.nanmax(np.abs(run["crane.drive.trolleyForce"]))),
        "final_position_m": float(s[-1]),
        "max_midspan_deflection_m": float(np.nanmax(np.abs(run["crane.midspan.z"]))),
        "end_stop": bool(np.nanmax(run["crane.flag.endStop"]) > 0),
        **hoist_metrics(run),
    }


def hoist_metrics(run):
    """The hoist: start and final cable length, the largest deviation from the length
    reference and of the speed from its reference, the range of the crane's hoist drive force
    (the cable tension), whether the cable reached the crane's minimum length."""
    r = run["crane.hoist.length"]
    first = 1 if np.isnan(r[0]) else 0
    return {
        "hoist_start_length_m": float(r[first]),
        "hoist_final_length_m": float(r[-1]),
        "hoist_reference_final_m": float(run["drives.hoist.sReference"][-1]),
        "hoist_max_length_error_m": float(np.nanmax(np.abs(r - run["drives.hoist.sReference"]))),
        "hoist_max_speed_error": float(np.nanmax(np.abs(run["crane.hoist.rate"] - run["drives.hoist.vReference"]))),
        "hoist_force_min_N": float(np.nanmin(run["crane.drive.hoistForce"])),
        "hoist_force_max_N": float(np.nanmax(run["crane.drive.hoistForce"])),
        "hoist_force_final_N": float(run["crane.drive.hoistForce"][-1]),
        "min_length_reached": bool(np.nanmax(run["crane.flag.minLength"]) > 0),
    }


def write_csv(run, path):
    names = list(run)
    data = np.column_stack([run[n] for n in names])
    np.savetxt(path, data, delimiter=",", header=",".join(names), comments="", fmt="%.17g")
