"""Runs one case through the packaged FMU with fmpy's FMI 2.0 co-simulation API.

The FMU is extracted once per process (a Dask worker, or the driver when serial) and kept,
keyed by the SHA-256 of the .fmu file, with its shared library loaded once per thread: each case
instantiates a fresh FMU instance, sets its parameters, initialises, steps with a fixed
communication step (t_k = k h, step t_(k+1) - t_k, as study/common.py does) recording the
outputs at every point, t = 0 included, and frees the instance.

A case the FMU refuses (an invalid parameter: fmi2Instantiate, fmi2ExitInitializationMode or
fmi2DoStep returning fmi2Error) is a result with status "failed" and the FMU's own logged
message: it is deterministic and not retried. Anything else that goes wrong (an exception in
Python, a lost worker) is raised, and the driver retries it.
"""

import dataclasses
import hashlib
import math
import os
import pathlib
import socket
import tempfile
import threading
import time
import zipfile

import numpy as np
from fmpy import calloc, free, read_model_description
from fmpy.fmi1 import FMICallException
from fmpy.fmi2 import (
    FMU2Slave,
    fmi2CallbackAllocateMemoryTYPE,
    fmi2CallbackFreeMemoryTYPE,
    fmi2CallbackFunctions,
    fmi2CallbackLoggerTYPE,
)

from . import summaries

CALCULATED = ("static.midspanZ", "frame.f1", "frame.f2")
LOG_CATEGORIES = ["logStatusWarning", "logStatusError", "logEvents"]
FMI_WARNING, FMI_ERROR = 1, 3


def digest(path):
    h = hashlib.sha256()
    with open(path, "rb") as f:
        for chunk in iter(lambda: f.read(1 << 20), b""):
            h.update(chunk)
    return h.hexdigest()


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


class LoadedFMU:
    """An extracted FMU in this process: its model description and, per thread, an FMU2Slave
    whose shared library stays loaded from case to case."""

    def __init__(self, unzipdir, sha):
        self.dir, self.sha = str(unzipdir), sha
        self.md = read_model_description(self.dir)
        self.vars = {v.name: v for v in self.md.modelVariables}
        self.flags = [v.name for v in self.md.modelVariables
                      if v.causality == "output" and v.type == "Boolean"]
        self._local = threading.local()

    def slave(self):
        s = getattr(self._local, "slave", None)
        if s is None:
            s = FMU2Slave(guid=self.md.guid, unzipDirectory=self.dir,
                          modelIdentifier=self.md.coSimulation.modelIdentifier,
                          instanceName="case")
            self._local.slave = s
        return s


_LOADED = {}
_LOCK = threading.Lock()


def install(data, sha, root=None):
    """Extracts the FMU archive `data` (bytes) once into `root` (default: a temporary folder)
    and keeps it for this process; returns the LoadedFMU. A second call with the same digest
    returns the same one."""
    with _LOCK:
        if sha in _LOADED:
            return _LOADED[sha]
        if hashlib.sha256(data).hexdigest() != sha:
            raise ValueError("the FMU's bytes do not match its digest")
        root = pathlib.Path(root or tempfile.gettempdir())
        root.mkdir(parents=True, exist_ok=True)
        target = root / f"GantryCrane-{sha[:16]}-{os.getpid()}"
        if not (target / "modelDescription.xml").is_file():
            partial = pathlib.Path(tempfile.mkdtemp(dir=root, prefix=".extract-"))
            import io

            with zipfile.ZipFile(io.BytesIO(data)) as z:
                z.extractall(partial)
            so = partial / "binaries" / "linux64"
            for lib in so.glob("*.so"):
                lib.chmod(0o755)
            os.replace(partial, target)
        _LOADED[sha] = LoadedFMU(target, sha)
        return _LOADED[sha]


def install_path(path, root=None):
    """install() from a .fmu file; returns (LoadedFMU, digest)."""
    data = pathlib.Path(path).read_bytes()
    sha = hashlib.sha256(data).hexdigest()
    return install(data, sha, root), sha


def loaded(sha):
    try:
        return _LOADED[sha]
    except KeyError:
        raise RuntimeError(f"FMU {sha[:12]} is not installed in process {os.getpid()} "
                           f"(the worker plugin did not run?)") from None


def where():
    return f"{socket.gethostname()}:{os.getpid()}"


class _Log:
    def __init__(self):
        self.messages = []

        def log(env, instance, status, category, message):
            self.messages.append((status, category.decode(errors="replace"),
                                  message.decode(errors="replace")))

        self.logger = fmi2CallbackLoggerTYPE(log)
        self.callbacks = fmi2CallbackFunctions()
        self.callbacks.logger = self.logger
        self.callbacks.allocateMemory = fmi2CallbackAllocateMemoryTYPE(calloc)
        self.callbacks.freeMemory = fmi2CallbackFreeMemoryTYPE(free)

    def errors(self):
        return [m for s, _, m in self.messages if s >= FMI_ERROR]

    def warnings(self):
        return [m for s, _, m in self.messages if s == FMI_WARNING]


def _set(slave, v, value):
    if v.type == "Real":
        slave.setReal([v.valueReference], [float(value)])
    elif v.type == "Integer":
        slave.setInteger([v.valueReference], [int(value)])
    elif v.type == "Boolean":
        slave.setBoolean([v.valueReference], [bool(value)])
    else:
        raise TypeError(f"{v.name}: unsupported type {v.type}")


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
    names = recorded(spec, fmu)
    by_type = {"Real": [], "Integer": [], "Boolean": []}
    for n in names:
        by_type[fmu.vars[n].type].append(n)
    refs = {k: [fmu.vars[n].valueReference for n in v] for k, v in by_type.items()}
    order = by_type["Real"] + by_type["Integer"] + by_type["Boolean"]
    n_steps = int(round(spec.stop_time / spec.step))
    h = spec.step
    rows = np.full((n_steps + 1, len(order)), np.nan)
    log = _Log()
    slave = fmu.slave()
    slave.instanceName = name
    calculated = {}
    error = None
    instantiated = False
    k = -1
    try:
        slave.instantiate(callbacks=log.callbacks, loggingOn=False)
        instantiated = True
        slave.setDebugLogging(True, LOG_CATEGORIES)
        slave.setupExperiment(startTime=0.0, stopTime=spec.stop_time)
        for key, value in params.items():
            _set(slave, fmu.vars[key], value)
        slave.enterInitializationMode()
        slave.exitInitializationMode()
        calc = [c for c in CALCULATED if c in fmu.vars]
        calculated = dict(zip(calc, slave.getReal([fmu.vars[c].valueReference for c in calc])))

        def read(k):
            row = list(slave.getReal(refs["Real"])) if refs["Real"] else []
            row += list(slave.getInteger(refs["Integer"])) if refs["Integer"] else []
            row += [float(b) for b in slave.getBoolean(refs["Boolean"])] if refs["Boolean"] else []
            rows[k] = row

        read(0)
        for k in range(n_steps):
            t = k * h
            slave.doStep(currentCommunicationPoint=t, communicationStepSize=(k + 1) * h - t)
            read(k + 1)
        slave.terminate()
    except FMICallException as e:
        at = f" at t = {k * h:g} s" if k >= 0 else ""
        error = "; ".join(log.errors()) or f"{e}{at}"
    except Exception as e:
        if instantiated:
            raise
        error = "; ".join(log.errors()) or str(e)
    finally:
        if instantiated and slave.component is not None:
            slave.fmi2FreeInstance(slave.component)
            slave.component = None
    t = np.arange(n_steps + 1) * h
    series = {n: rows[:, i] for i, n in enumerate(order)}
    return t, series, calculated, log, error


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
