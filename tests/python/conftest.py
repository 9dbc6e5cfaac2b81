"""Fixtures for the tests of the packaged FMU with real importers (fmpy, libcosimpy)."""

import ctypes
import os
import struct
import pathlib
import subprocess

import pytest
from fmpy.fmi2 import FMU2Slave

from gantrycrane.fmu import Log, Model

ROOT = pathlib.Path(__file__).resolve().parents[2]


@pytest.fixture(scope="session")
def fmu():
    """Builds the FMU exactly as a user does, once per test session; packaging prints the
    path it wrote (target/fmu/GantryCrane.fmu, under CARGO_TARGET_DIR if that is set).
    GANTRY_CRANE_FMU names another build of it instead (scripts/asan: the ASan binary)."""
    if os.environ.get("GANTRY_CRANE_FMU"):
        return os.environ["GANTRY_CRANE_FMU"]
    # The packaging tool in the dev profile `cargo test` built its dependencies in (the FMUs'
    # binaries it builds are release builds either way).
    done = subprocess.run(
        ["cargo", "run", "-q", "-p", "packaging"],
        cwd=ROOT, check=True, stdout=subprocess.PIPE, text=True,
    )
    path = pathlib.Path(done.stdout.strip().splitlines()[-1])
    assert path.name == "GantryCrane.fmu" and path.is_file(), done.stdout
    return str(path)


@pytest.fixture(scope="session")
def model(fmu):
    """The FMU through the package's runner (gantrycrane.fmu): extracted once."""
    return Model.open(fmu)


@pytest.fixture(scope="session")
def md(model):
    return model.md


@pytest.fixture(scope="session")
def unzipdir(model):
    return model.dir


@pytest.fixture(scope="session")
def vr(md):
    """Value reference by variable name."""
    refs = {v.name: v.valueReference for v in md.modelVariables}
    return lambda name: refs[name]


class Slave:
    """An fmpy FMU2Slave of its own (several may live at once) whose logger, the runner's Log,
    records every message."""

    def __init__(self, md, unzipdir, name="crane", guid=None, logging=True):
        self.log = Log()
        self.messages = self.log.messages
        self.callbacks = self.log.callbacks
        self.fmu = FMU2Slave(
            guid=guid or md.guid,
            unzipDirectory=unzipdir,
            modelIdentifier=md.coSimulation.modelIdentifier,
            instanceName=name,
        )
        self.fmu.instantiate(callbacks=self.callbacks, loggingOn=logging)

    def errors(self):
        """Error messages logged since the last call."""
        errs = [m for (s, _, m) in self.messages if s >= 3]
        for _, category, message in self.messages:
            assert category, "category must not be empty"
            assert "%" not in message, f"unformatted message {message!r}"
        self.messages.clear()
        return errs

    def free(self):
        self.fmu.freeInstance()


@pytest.fixture
def slave_factory(md, unzipdir):
    made = []

    def make(**kw):
        s = Slave(md, unzipdir, **kw)
        made.append(s)
        return s

    yield make
    for s in made:
        s.free()


@pytest.fixture(scope="session")
def outputs(md):
    """(Real output references, Boolean output references, names)."""
    reals = [v for v in md.modelVariables if v.causality == "output" and v.type == "Real"]
    bools = [v for v in md.modelVariables if v.causality == "output" and v.type == "Boolean"]
    return reals, bools


def read_outputs(fmu, outputs):
    reals, bools = outputs
    values = list(fmu.getReal([v.valueReference for v in reals]))
    values += [float(b) for b in fmu.getBoolean([v.valueReference for v in bools])]
    return values


def step_run(fmu, outputs, t0, h, n, before_step=None, k0=0):
    """Steps as fmpy's simulate_fmu does (t_k = t0 + k h, step t_(k+1) - t_k); the outputs
    after each step."""
    rows = []
    for k in range(k0, k0 + n):
        t = t0 + k * h
        if before_step:
            before_step(fmu, k)
        fmu.doStep(currentCommunicationPoint=t, communicationStepSize=(t0 + (k + 1) * h) - t)
        rows.append([bits(x) for x in read_outputs(fmu, outputs)])
    return rows


def bits(x):
    """The bit pattern of a float: results must agree exactly, -0.0 and NaN included."""
    return struct.unpack("<Q", struct.pack("<d", float(x)))[0]


__all__ = ["Slave", "read_outputs", "step_run", "ctypes"]
