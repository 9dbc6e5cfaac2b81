"""Runs one case through the packaged FMU with the package's FMU runner (gantrycrane.fmu).

The FMU is extracted once per process (a Dask worker, or the driver when serial) and kept,
keyed by the SHA-256 of the .fmu file, with its shared library loaded once per thread: each case
instantiates a fresh FMU instance, sets its parameters, initialises, steps with a fixed
communication step (t_k = k h, step t_(k+1) - t_k, as the paper's figures do) recording the
outputs at every point, t = 0 included, and frees the instance.

A case the FMU refuses (an invalid parameter: fmi2Instantiate, fmi2ExitInitializationMode or
fmi2DoStep returning fmi2Error) is a result with status "failed" and the FMU's own logged
message: it is deterministic and not retried. Anything else that goes wrong (an exception in
Python, a lost worker) is raised, and the driver retries it.
"""

import dataclasses
import math
import os
import socket
import time

import numpy as np

from .. import fmu as fmu_runner
from ..fmu import FMI_ERROR, FMI_WARNING, digest  # noqa: F401  (re-exported)
from . import summaries

CALCULATED = ("static.midspanZ", "frame.f1", "frame.f2")
LOG_CATEGORIES = ["logStatusWarning", "logStatusError", "logEvents"]
@dataclasses.dataclass(frozen=True)
class RunSpec:
    """What every case of a study shares: the FMU (by digest) and how to run and summarise."""

    fmu_sha: str
    stop_time: float
    step: float
    outputs: tuple
    summaries: tuple
    settle_window: float
    timeseries: bool

    @classmethod
    def of(cls, study, fmu_sha):
        return cls(fmu_sha, study.stop_time, study.step, tuple(study.outputs),
                   tuple(study.summaries), study.settle_window, study.timeseries)


LoadedFMU = fmu_runner.Model


def install(data, sha, root=None):
    """Extracts the FMU archive `data` (bytes) once into `root` (default: a temporary folder)
    and keeps it for this process; returns its gantrycrane.fmu.Model. A second call with the
    same digest returns the same one."""
    return fmu_runner.Model.install(data, sha, root)


def install_path(path, root=None):
    """install() from a .fmu file; returns (Model, digest)."""
    model = fmu_runner.Model.open(path, root)
    return model, model.sha


def loaded(sha):
    try:
        return fmu_runner.Model.installed(sha)
    except RuntimeError:
        raise RuntimeError(f"FMU {sha[:12]} is not installed in process {os.getpid()} "
                           f"(the worker plugin did not run?)") from None


def where():
    return f"{socket.gethostname()}:{os.getpid()}"


def recorded(spec, fmu):
    """The variables recorded at every point: the study's outputs, what its summaries read,
    and the FMU's Boolean alarms (flag.*)."""
    names = list(spec.outputs)
    names += [n for n in summaries.signals(spec.summaries) if n not in names]
    names += [n for n in fmu.flags if n not in names]
    return names


def simulate(fmu, spec, params, name="case"):
    """Runs one parameter set; returns (t, {variable: array}, calculated, log, error). `error`
    is None, or the FMU's message when it refused the case."""
    res = fmu.simulate(params, spec.stop_time, spec.step, recorded(spec, fmu),
                       calculated=CALCULATED, name=name, logging_on=False,
                       debug_categories=LOG_CATEGORIES, setup_stop_time=True)
    return res.t, res.series(), res.calculated, res.log, res.error


def run_case(spec, case_id, params, attempt=0):
    """One case: a flat dict of scalars (status, message, summaries, flags, calculated
    parameters, wall time, worker), plus "_series" {variable: array} when the study keeps time
    series."""
    fmu = loaded(spec.fmu_sha)
    began = time.perf_counter()
    t, series, calculated, log, error = simulate(fmu, spec, params, name=f"case-{case_id}")
    row = {"case_id": case_id, "status": "ok" if error is None else "failed",
           "message": error or "", "attempts": attempt + 1}
    warnings = log.warnings()
    if error is None:
        sig = dict(series)
        sig.update({k: np.array([v]) for k, v in calculated.items()})
        row.update(summaries.compute(spec.summaries, t, sig, spec.settle_window))
        for f in fmu.flags:
            row[f] = bool(np.nanmax(series[f]) > 0.5)
        row.update(calculated)
        if warnings:
            row["message"] = warnings[0]
    else:
        for s in spec.summaries:
            row[s] = math.nan
        for f in fmu.flags:
            row[f] = False
        row.update({c: math.nan for c in CALCULATED if c in fmu.vars})
    row["warnings"] = len(warnings)
    row["wall_s"] = time.perf_counter() - began
    row["worker"] = where()
    if spec.timeseries and error is None:
        row["_series"] = {"time": t, **{n: series[n] for n in spec.outputs}}
    return row
