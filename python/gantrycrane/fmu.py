"""The one FMU runner of the Python tools (paper figures, sweeps, the drive system, run-default,
the tests): GantryCrane.fmu (or any FMI 2.0 co-simulation FMU) through fmpy.

- `Model.open(path)`: the FMU extracted once per file and process (keyed by the SHA-256 of its
  bytes) and its model description read once;
- `Model.coerce` / `Model.set`: typed sets from the model description (Real, Integer, Boolean
  by the variable's declared type; Booleans accept True/False, 1/0 and the strings
  "true"/"false"/"1"/"0"); an unknown name or a bad value is an error naming the variable;
- `Log`: a recording logger whose ctypes callbacks stay alive as long as the instance;
- `Model.instance(...)`: a context manager for one initialised instance (instantiate,
  setupExperiment(0), the sets, enter/exit initialisation), terminated and freed in `finally`;
- `Model.simulate(...)`: a fixed-grid run, t_k = k h, each step t_(k+1) - t_k, recording the
  named variables at every point (t = 0 included) into one array allocated before the first
  step. The stepping loop calls fmi2DoStep / fmi2GetReal / fmi2GetInteger / fmi2GetBoolean
  directly (the ctypes functions fmpy loaded, with value-reference and value arrays built once),
  not through fmpy's per-call wrappers: the same calls with the same arguments, a tenth of
  the Python overhead.
"""

import contextlib
import ctypes
import hashlib
import os
import pathlib
import tempfile
import threading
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

FMI_OK, FMI_WARNING, FMI_DISCARD, FMI_ERROR = 0, 1, 2, 3
TYPES = ("Real", "Integer", "Boolean")
_TRUE = {"true": True, "1": True, "false": False, "0": False}


class VariableError(KeyError):
    """An unknown variable name, or a value its declared type cannot take."""

    def __str__(self):
        return self.args[0]


def digest_bytes(data):
    return hashlib.sha256(data).hexdigest()


def digest(path):
    h = hashlib.sha256()
    with open(path, "rb") as f:
        for chunk in iter(lambda: f.read(1 << 20), b""):
            h.update(chunk)
    return h.hexdigest()


_MODELS = {}
_LOCK = threading.Lock()


def _extract(data, sha, root=None):
    """Extracts into root/fmu-<sha>-<pid>; in the default temporary folder the extraction is
    removed when the process exits (a Dask worker's own folder is the worker's to clean)."""
    if root is None:
        import atexit
        import shutil

        target = pathlib.Path(tempfile.gettempdir()) / f"fmu-{sha[:16]}-{os.getpid()}"
        atexit.register(shutil.rmtree, target, ignore_errors=True)
    root = pathlib.Path(root or tempfile.gettempdir())
    root.mkdir(parents=True, exist_ok=True)
    target = root / f"fmu-{sha[:16]}-{os.getpid()}"
    if not (target / "modelDescription.xml").is_file():
        import io

        partial = pathlib.Path(tempfile.mkdtemp(dir=root, prefix=".extract-"))
        with zipfile.ZipFile(io.BytesIO(data)) as z:
            z.extractall(partial)
        for lib in (partial / "binaries").glob("*/*"):
            lib.chmod(0o755)
        os.replace(partial, target)
    return target


def coerce_value(v, value):
    """`value` as the Python value of the FMI type of variable `v` (a fmpy ScalarVariable)."""
    kind = v.type
    try:
        if kind == "Real":
            if isinstance(value, bool):
                raise ValueError("a Boolean for a Real")
            return float(value)
        if kind == "Integer":
            if isinstance(value, str):
                return int(value.strip())
            if isinstance(value, float):
                if not value.is_integer():
                    raise ValueError("not an integer")
                return int(value)
            return int(value)
        if kind == "Boolean":
            if isinstance(value, str):
                return _TRUE[value.strip().lower()]
            if isinstance(value, (bool, np.bool_)):
                return bool(value)
            if value in (0, 1):
                return bool(value)
            raise ValueError("not a Boolean")
    except (ValueError, TypeError, KeyError):
        hint = " (true, false, 1 or 0)" if kind == "Boolean" else ""
        raise VariableError(f"{v.name}: {value!r} is not a valid {kind} value{hint}") from None
    raise VariableError(f"{v.name}: unsupported type {kind}")


class Log:
    """A recording FMI logger: messages [(status, category, message)]; the ctypes callbacks are
    attributes, alive as long as this object (and so the instance that uses it)."""

    def __init__(self):
        self.messages = []
        self.instantiated = False  # set by Model.instance once fmi2Instantiate succeeded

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


class Refused(RuntimeError):
    """The FMU refused a run (fmi2Instantiate failed, or a call returned fmi2Error); the
    message is the FMU's own logged error when it logged one."""


class Result:
    """A recorded run: t (the grid), values[k, i] of names[i] at t[k], the variables read
    after initialisation (`calculated`), the log, and `error` (None, or why the FMU refused)."""

    def __init__(self, t, names, values, calculated, log, error):
        self.t, self.names, self.values = t, names, values
        self.calculated, self.log, self.error = calculated, log, error

    def series(self):
        return {n: self.values[:, i] for i, n in enumerate(self.names)}


# fmi2GetReal(component, const fmi2ValueReference vr[], size_t nvr, fmi2Real value[]), the value
# array passed as an address
_GET_REAL = ctypes.CFUNCTYPE(ctypes.c_int, ctypes.c_void_p, ctypes.POINTER(ctypes.c_uint),
                             ctypes.c_size_t, ctypes.c_void_p)


def _check(status, function):
    if status > FMI_WARNING:
        raise FMICallException(function=function, status=status)


class Model:
    """An extracted FMU and its model description, once per file and process."""

    def __init__(self, unzipdir, sha=None):
        self.dir, self.sha = str(unzipdir), sha
        self.md = read_model_description(self.dir)
        self.vars = {v.name: v for v in self.md.modelVariables}
        self.flags = [v.name for v in self.md.modelVariables
                      if v.causality == "output" and v.type == "Boolean"]
        self._local = threading.local()

    # -- loading -------------------------------------------------------------------------------

    @classmethod
    def install(cls, data, sha, root=None):
        """The Model of the FMU archive `data` (bytes) with SHA-256 `sha`, extracted once into
        `root` (default: a temporary folder) and kept for this process."""
        with _LOCK:
            if sha in _MODELS:
                return _MODELS[sha]
            if digest_bytes(data) != sha:
                raise ValueError("the FMU's bytes do not match its digest")
            _MODELS[sha] = cls(_extract(data, sha, root), sha)
            return _MODELS[sha]

    @classmethod
    def open(cls, path, root=None):
        """The Model of a .fmu file (or an extracted FMU folder), extracted once per process."""
        path = pathlib.Path(path)
        if path.is_dir():
            key = str(path.resolve())
            with _LOCK:
                if key not in _MODELS:
                    _MODELS[key] = cls(path)
                return _MODELS[key]
        data = path.read_bytes()
        return cls.install(data, digest_bytes(data), root)

    @staticmethod
    def installed(sha):
        try:
            return _MODELS[sha]
        except KeyError:
            raise RuntimeError(f"FMU {sha[:12]} is not installed in process {os.getpid()}") from None

    # -- variables -----------------------------------------------------------------------------

    def variable(self, name):
        try:
            return self.vars[name]
        except KeyError:
            import difflib

            close = difflib.get_close_matches(name, self.vars, n=1)
            hint = f" (did you mean {close[0]!r}?)" if close else ""
            raise VariableError(f"{name}: no such variable in {self.md.modelName}{hint}") from None

    def coerce(self, name, value):
        """(variable, value converted to its declared type); VariableError names the variable."""
        v = self.variable(name)
        return v, coerce_value(v, value)

    def start(self, name):
        """The start value of a variable in the model description, as its type."""
        v = self.variable(name)
        return None if v.start is None else coerce_value(v, v.start)

    def set(self, slave, params):
        """Sets {name: value} on an fmpy FMU2Slave, each by its declared type."""
        for name, value in params.items():
            v, x = self.coerce(name, value)
            {"Real": slave.setReal, "Integer": slave.setInteger,
             "Boolean": slave.setBoolean}[v.type]([v.valueReference], [x])

    def refs(self, names):
        return [self.variable(n).valueReference for n in names]

    # -- instances -----------------------------------------------------------------------------

    def slave(self, name="instance"):
        """This thread's FMU2Slave: the shared library is loaded once per thread and kept
        from instance to instance (so one live instance per Model and thread; the tests' own
        FMU2Slave helpers make several at once)."""
        s = getattr(self._local, "slave", None)
        if s is None:
            s = FMU2Slave(guid=self.md.guid, unzipDirectory=self.dir,
                          modelIdentifier=self.md.coSimulation.modelIdentifier,
                          instanceName=name)
            self._local.slave = s
        s.instanceName = name
        return s

    @contextlib.contextmanager
    def instance(self, params=None, name="instance", log=None, logging_on=True,
                 debug_categories=None, stop_time=None, tolerance=None, initialize=True):
        """An instantiated, set up (startTime 0, stopTime if given), set and (unless
        initialize=False) initialised FMU2Slave; terminated on a clean exit and freed in any
        case. `log` (a Log) records the messages."""
        log = log or Log()
        slave = self.slave(name)
        if slave.component is not None:
            raise RuntimeError("one instance per Model and thread at a time: this thread's "
                               "instance of the FMU is still alive")
        instantiated = False
        try:
            slave.instantiate(callbacks=log.callbacks, loggingOn=logging_on)
            instantiated = log.instantiated = True
            slave._keep_log = log
            if debug_categories is not None:
                slave.setDebugLogging(True, list(debug_categories))
            slave.setupExperiment(tolerance=tolerance, startTime=0.0, stopTime=stop_time)
            self.set(slave, params or {})
            if initialize:
                slave.enterInitializationMode()
                slave.exitInitializationMode()
            yield slave
            slave.terminate()
        finally:
            if instantiated and slave.component is not None:
                slave.fmi2FreeInstance(slave.component)
                slave.component = None
            slave._keep_log = None

    def read(self, params, names, **kw):
        """{name: value} of Real variables right after initialisation (no step)."""
        with self.instance(params, **kw) as slave:
            return dict(zip(names, slave.getReal(self.refs(names))))

    def simulate(self, params, stop_time, step, record, calculated=(), name="run",
                 logging_on=True, debug_categories=None, setup_stop_time=False, tolerance=None,
                 progress=None, fill=np.nan):
        """One fixed-grid run (t_k = k step up to stop_time). Records `record` (names, any of
        the three types; columns grouped Real, Integer, Boolean, each in the given order) at
        every point. Returns a Result; a run the FMU refuses is a Result with `error` set
        (rows not reached stay `fill`). Errors in Python after instantiation are raised.
        `progress(t)`, if given, is called after every step."""
        by_type = {k: [] for k in TYPES}
        for n in record:
            by_type[self.variable(n).type].append(n)
        names = by_type["Real"] + by_type["Integer"] + by_type["Boolean"]
        nr, ni, nb = (len(by_type[k]) for k in TYPES)
        h = float(step)
        n_steps = int(round(stop_time / h))
        values = np.full((n_steps + 1, len(names)), fill)
        t = np.arange(n_steps + 1) * h
        log = Log()
        calc = {}
        error = None
        k = -1

        rvr = (ctypes.c_uint * nr)(*self.refs(by_type["Real"]))
        ivr = (ctypes.c_uint * ni)(*self.refs(by_type["Integer"]))
        bvr = (ctypes.c_uint * nb)(*self.refs(by_type["Boolean"]))
        ibuf, bbuf = (ctypes.c_int * ni)(), (ctypes.c_int * nb)()
        iview = np.ctypeslib.as_array(ibuf) if ni else None
        bview = np.ctypeslib.as_array(bbuf) if nb else None
        i0, i1 = nr, nr + ni
        try:
            with self.instance(params, name=name, log=log, logging_on=logging_on,
                               debug_categories=debug_categories,
                               stop_time=float(stop_time) if setup_stop_time else None,
                               tolerance=tolerance) as slave:
                calc_names = [c for c in calculated if c in self.vars]
                calc = dict(zip(calc_names, slave.getReal(self.refs(calc_names))))
                f = slave._functions
                do_step = f["fmi2DoStep"]
                get_int, get_bool = f["fmi2GetInteger"], f["fmi2GetBoolean"]
                # fmi2GetReal writes straight into the row of `values` (the Real columns come
                # first and a row is contiguous): the same C function, its value argument an address
                get_real = _GET_REAL(ctypes.cast(f["fmi2GetReal"], ctypes.c_void_p).value)
                c = slave.component
                addr, stride = values.ctypes.data, values.strides[0]

                def read(k):
                    if nr and get_real(c, rvr, nr, addr + k * stride) > FMI_WARNING:
                        raise FMICallException(function="fmi2GetReal", status=FMI_ERROR)
                    if ni:
                        _check(get_int(c, ivr, ni, ibuf), "fmi2GetInteger")
                        values[k, i0:i1] = iview
                    if nb:
                        _check(get_bool(c, bvr, nb, bbuf), "fmi2GetBoolean")
                        values[k, i1:] = bview

                read(0)
                for k in range(n_steps):
                    tk = k * h
                    status = do_step(c, tk, (k + 1) * h - tk, 1)
                    if status > FMI_WARNING:
                        raise FMICallException(function="fmi2DoStep", status=status)
                    read(k + 1)
                    if progress is not None:
                        progress(t[k + 1])
        except FMICallException as e:
            at = f" at t = {k * h:g} s" if k >= 0 else ""
            error = "; ".join(log.errors()) or f"{e}{at}"
        except VariableError:
            raise
        except Exception as e:
            if log.instantiated:
                raise
            error = "; ".join(log.errors()) or str(e)
        return Result(t, names, values, calc, log, error)

    def step_time(self, params, stop_time, step, **kw):
        """The FMU's own time for a fixed-grid run: seconds spent in a bare loop of
        fmi2DoStep calls (no reads, no recording) after initialisation, for comparison with a
        recorded run's wall time."""
        import time

        h = float(step)
        n_steps = int(round(stop_time / h))
        with self.instance(params, **kw) as slave:
            do_step, c = slave._functions["fmi2DoStep"], slave.component
            began = time.perf_counter()
            for k in range(n_steps):
                tk = k * h
                _check(do_step(c, tk, (k + 1) * h - tk, 1), "fmi2DoStep")
            return time.perf_counter() - began


def fixed_grid(stop_time, step):
    """The communication points t_k = k h of a fixed-grid run, t = 0 included."""
    return np.arange(int(round(stop_time / step)) + 1) * float(step)


__all__ = ["Model", "Log", "Result", "Refused", "VariableError", "coerce_value", "digest",
           "fixed_grid", "FMICallException"]
