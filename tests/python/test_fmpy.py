"""The packaged FMU through fmpy: validation, the default experiment against the in-process
Rust model and against fmpy's low-level API, FMU states, reset, threads."""

import os
import pathlib
import subprocess
import threading

import numpy as np
import fmpy
from fmpy.validation import validate_fmu

from conftest import ROOT, Slave, bits, step_run

H = 0.01


def test_fmpy_validation_finds_no_problems(fmu):
    assert validate_fmu(fmu) == []


def test_model_description_has_the_interface(md):
    assert md.fmiVersion == "2.0"
    assert md.coSimulation.modelIdentifier == "GantryCrane"
    assert md.coSimulation.canGetAndSetFMUstate and md.coSimulation.canSerializeFMUstate
    assert md.coSimulation.canHandleVariableCommunicationStepSize
    assert md.defaultExperiment.stopTime == "30" or float(md.defaultExperiment.stopTime) == 30
    names = {v.name for v in md.modelVariables}
    for name in ["frame.L", "payload.mass", "hoist.minLength", "midspan.z", "cable.tension",
                 "payload.thetaX", "trolley.accelerationIn", "static.midspanZ", "flag.slackCable"]:
        assert name in names
    outputs = [v for v in md.modelVariables if v.causality == "output"]
    assert {u.variable.name for u in md.outputs} == {v.name for v in outputs}


def test_default_experiment_equals_the_in_process_model_and_the_low_level_api(fmu, md, unzipdir, outputs):
    stop = float(md.defaultExperiment.stopTime)
    result = fmpy.simulate_fmu(fmu, output_interval=H)
    names = [v.name for v in outputs[0] + outputs[1]]
    n = int(round(stop / H))
    assert len(result) == n + 1 and result["time"][-1] == stop

    # The in-process Rust model, the same step sequence, as exact bit patterns. The dev profile
    # that `cargo test` has built already: no optimisation level changes a bit of these results
    # (no fast-math, no contraction), and a release build here cost 100 s of the test command.
    reference = subprocess.run(
        ["cargo", "run", "-q", "--example", "reference_run", "--", str(stop), str(H)],
        cwd=ROOT, check=True, capture_output=True, text=True, env=without_sanitizer(),
    ).stdout.splitlines()
    header = reference[0].split(",")
    # The same outputs (the example lists them in the description's order, fmpy by type).
    assert sorted(header[1:]) == sorted(names)
    rows = [[int(x, 16) for x in line.split(",")] for line in reference[1:]]
    assert len(rows) == n
    for k, row in enumerate(rows, start=1):
        got = [bits(result[name][k]) for name in header]
        assert got == row, f"step {k}: fmpy differs from the in-process model"

    # fmpy's low-level API stepping the same way.
    slave = Slave(md, unzipdir)
    slave.fmu.setupExperiment(startTime=0.0)
    slave.fmu.enterInitializationMode()
    slave.fmu.exitInitializationMode()
    low = step_run(slave.fmu, outputs, 0.0, H, n)
    slave.fmu.terminate()
    slave.free()
    for k in range(n):
        assert low[k] == [bits(result[name][k + 1]) for name in names]


def without_sanitizer():
    """This environment less the ASan runtime scripts/asan preloads: cargo and rustc are not
    instrumented, and rustc (its own jemalloc, whose start-up the preloaded runtime intercepts)
    deadlocks with it."""
    env = dict(os.environ)
    env.pop("LD_PRELOAD", None)
    env.pop("ASAN_OPTIONS", None)
    return env


def started(md, unzipdir, name="crane", input_mode=True):
    s = Slave(md, unzipdir, name=name)
    s.fmu.setupExperiment(startTime=0.0)
    if input_mode:
        s.fmu.setInteger([md_vr(md, "trolley.mode")], [3])
    s.fmu.enterInitializationMode()
    s.fmu.exitInitializationMode()
    return s


def md_vr(md, name):
    return next(v.valueReference for v in md.modelVariables if v.name == name)


def driver(md):
    ref = md_vr(md, "trolley.accelerationIn")

    def drive(fmu, k):
        fmu.setReal([ref], [0.5 * np.sin(0.37 * k)])

    return drive


def test_fmu_state_get_set_and_serialize_replay_bit_for_bit_also_in_another_instance(md, unzipdir, outputs):
    a = started(md, unzipdir, "a")
    drive = driver(md)
    step_run(a.fmu, outputs, 0.0, H, 20, drive)
    state = a.fmu.getFMUstate()
    blob = a.fmu.serializeFMUstate(state)
    first = step_run(a.fmu, outputs, 0.0, H, 30, drive, k0=20)
    a.fmu.setFMUstate(state)
    assert step_run(a.fmu, outputs, 0.0, H, 30, drive, k0=20) == first
    a.fmu.freeFMUstate(state)

    b = Slave(md, unzipdir, name="b")
    restored = b.fmu.deSerializeFMUstate(blob)
    b.fmu.setFMUstate(restored)
    assert step_run(b.fmu, outputs, 0.0, H, 30, drive, k0=20) == first
    b.fmu.freeFMUstate(restored)
    a.free()
    b.free()


def test_reset_then_rerun_is_identical(md, unzipdir, outputs):
    s = started(md, unzipdir)
    drive = driver(md)
    first = step_run(s.fmu, outputs, 0.0, H, 40, drive)
    s.fmu.terminate()
    s.fmu.reset()
    s.fmu.setupExperiment(startTime=0.0)
    s.fmu.setInteger([md_vr(md, "trolley.mode")], [3])
    s.fmu.enterInitializationMode()
    s.fmu.exitInitializationMode()
    assert step_run(s.fmu, outputs, 0.0, H, 40, drive) == first
    s.free()


def test_eight_instances_in_threads_agree_with_one(md, unzipdir, outputs):
    drive = driver(md)
    one = started(md, unzipdir, "one")
    expected = step_run(one.fmu, outputs, 0.0, H, 100, drive)
    one.free()
    results = [None] * 8
    slaves = [started(md, unzipdir, f"thread {k}") for k in range(8)]

    def work(k):
        results[k] = step_run(slaves[k].fmu, outputs, 0.0, H, 100, drive)

    threads = [threading.Thread(target=work, args=(k,)) for k in range(8)]
    for t in threads:
        t.start()
    for t in threads:
        t.join()
    for k in range(8):
        assert results[k] == expected, f"thread {k}"
        slaves[k].free()


def test_the_archive_has_the_fmi2_layout_and_documents_every_variable(fmu, md):
    import zipfile

    with zipfile.ZipFile(fmu) as z:
        names = set(z.namelist())
        assert {"modelDescription.xml", "binaries/linux64/GantryCrane.so", "documentation/index.html"} <= names
        doc = z.read("documentation/index.html").decode()
        xml = z.read("modelDescription.xml").decode()
    assert "@GUID@" not in xml and md.guid in xml
    assert md.guid in doc
    for v in md.modelVariables:
        assert f"<code>{v.name}</code>" in doc, v.name


def test_fmpy_command_line_simulate_runs(fmu, tmp_path):
    import sys

    out = tmp_path / "cli.csv"
    fmpy_cli = pathlib.Path(sys.executable).parent / "fmpy"
    subprocess.run([str(fmpy_cli), "simulate", fmu, "--output-file", str(out)], check=True)
    lines = out.read_text().splitlines()
    assert lines[0].startswith('"time","midspan.x"')
    assert float(lines[-1].split(",")[0]) == 30.0


def test_packaging_is_reproducible(fmu):
    import hashlib

    before = hashlib.sha256(pathlib.Path(fmu).read_bytes()).hexdigest()
    done = subprocess.run(["cargo", "run", "-q", "-p", "packaging"], cwd=ROOT,
                          check=True, stdout=subprocess.PIPE, text=True)
    assert done.stdout.strip() == fmu
    assert hashlib.sha256(pathlib.Path(fmu).read_bytes()).hexdigest() == before
