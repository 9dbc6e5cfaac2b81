"""The package's one FMU runner (gantrycrane.fmu) and the defects it fixed: sets typed by the
model description (the drive system's --set guessed types from the name: payload.model=1
became a setReal the FMU refused, options.planar=true raised ValueError), the paper's
analyses using each run's own g (they hard-coded 9.81), a fixed grid into one array, instances
freed when a run fails, no sys.path edits, fault injection outside the package."""

import math
import pathlib
import subprocess
import sys

import numpy as np
import pytest

from conftest import ROOT
from gantrycrane.cosim.drive import run_fmpy, system
from gantrycrane.fmu import Model, VariableError
from gantrycrane.paper import common

PACKAGE = ROOT / "python" / "gantrycrane"


def test_extracted_once_per_file(fmu, model):
    assert Model.open(fmu) is model
    assert Model.open(pathlib.Path(fmu)) is model


@pytest.mark.parametrize("name, text, kind, value", [
    ("payload.model", "1", "Integer", 1),
    ("payload.model", 0, "Integer", 0),
    ("options.planar", "true", "Boolean", True),
    ("options.planar", "False", "Boolean", False),
    ("options.planar", "1", "Boolean", True),
    ("options.planar", "0", "Boolean", False),
    ("options.planar", 1, "Boolean", True),
    ("payload.mass", "250", "Real", 250.0),
])
def test_values_typed_by_the_declared_type(model, name, text, kind, value):
    v, x = model.coerce(name, text)
    assert v.type == kind and x == value and type(x) is type(value)


@pytest.mark.parametrize("name, text, words", [
    ("options.planar", "yes", ["options.planar", "Boolean"]),
    ("options.planar", 2, ["options.planar"]),
    ("payload.model", "1.5", ["payload.model", "Integer"]),
    ("payload.mass", "heavy", ["payload.mass", "Real"]),
    ("payload.mas", "1", ["payload.mas", "payload.mass"]),
])
def test_unknown_names_and_bad_values_are_errors_naming_the_variable(model, name, text, words):
    with pytest.raises(VariableError) as e:
        model.coerce(name, text)
    for w in words:
        assert w in str(e.value)


def test_drive_system_set_is_typed_from_the_model_description(fmu):
    fmu_dir = str(pathlib.Path(fmu).parent)
    # planar needs the gantry still (the file drives it, gantry.mode = 3)
    ov = run_fmpy.parse_set(["crane.payload.model=1", "crane.options.planar=true",
                             "crane.gantry.mode=0", "drives.trolley.forceMax=150",
                             "drives.shaper.type=2"],
                            system.OSP, fmu_dir)
    assert ov[("crane", "payload.model")] == ("Integer", 1)
    assert ov[("crane", "options.planar")] == ("Boolean", True)
    assert ov[("drives", "trolley.forceMax")] == ("Real", 150.0)
    assert ov[("drives", "shaper.type")] == ("Integer", 2)
    # the FMU takes them: before, payload.model=1 was a setReal the FMU refused
    run = system.run_fmpy(stop_time=0.5, overrides=ov, fmu_dir=fmu_dir)
    assert len(run["time"]) == 51 and np.all(np.isfinite(run["crane.midspan.z"]))
    for bad in ["crane.payload.modle=1", "crane.options.planar=maybe", "crane=1", "robot.x=1"]:
        with pytest.raises(VariableError):
            run_fmpy.parse_set([bad], system.OSP, fmu_dir)


def test_drive_system_command_line_takes_typed_sets(fmu):
    done = subprocess.run([sys.executable, "-m", "gantrycrane.cosim.drive.run_fmpy", "--fmu-dir",
                           str(pathlib.Path(fmu).parent), "--stop", "0.2", "--set",
                           "crane.payload.model=1", "--set", "crane.options.planar=true",
                           "--set", "crane.gantry.mode=0"],
                          stdout=subprocess.PIPE, stderr=subprocess.STDOUT, text=True)
    assert done.returncode == 0, done.stdout


def test_fixed_grid_one_array_and_the_run_refused_by_the_fmu(model):
    res = model.simulate({}, 0.3, 0.01, ["midspan.z", "flag.endStop", "payload.model"])
    assert res.error is None and res.values.shape == (31, 3)
    assert res.t.tobytes() == (np.arange(31) * 0.01).tobytes()
    assert res.names == ["midspan.z", "payload.model", "flag.endStop"]  # Real, Integer, Boolean
    bad = model.simulate({"payload.mass": -5.0}, 0.3, 0.01, ["midspan.z"])
    assert "payload.mass" in bad.error and np.all(np.isnan(bad.values))


def test_instance_freed_when_the_loop_raises(model):
    def boom(t):
        raise RuntimeError("stop here")

    with pytest.raises(RuntimeError, match="stop here"):
        model.simulate({}, 0.1, 0.01, ["midspan.z"], progress=boom)
    assert model.slave().component is None
    assert model.simulate({}, 0.1, 0.01, ["midspan.z"]).error is None
    with model.instance({}):
        with pytest.raises(RuntimeError, match="one instance"):
            with model.instance({}):
                pass
    assert model.slave().component is None


def test_paper_analyses_use_the_runs_own_g(fmu, model):
    crane = common.Crane(fmu, verbose=False)
    assert crane.g({}) == float(model.variable("g").start)
    assert crane.g({"g": 3.7}) == 3.7
    assert crane.run("g", {"g": 9.0, "trolley.mode": 0}, 0.05).g == 9.0
    # a synthetic free swing of period 2 s on a 1 m cable: the pendulum period beside it is
    # 2 pi sqrt(r / g) with the run's g (4.0 here), not 9.81's
    t = np.arange(0, 10.001, 0.01)
    data = {"payload.thetaX": 0.05 * np.sin(math.pi * t), "hoist.length": np.ones_like(t)}
    run = common.Run("synthetic", {"g": 4.0}, t, data, {}, [], 0.0, 4.0)
    periods = common.swing_periods(run, 0.5)
    assert periods and all(abs(Tp - 2 * math.pi * math.sqrt(1.0 / 4.0)) < 1e-12 for _, _, Tp in periods)
    assert all(abs(T - 2.0) < 1e-6 for _, T, _ in periods)


def test_no_sys_path_edits_and_importable_anywhere(tmp_path):
    for p in list(PACKAGE.rglob("*.py")) + list((ROOT / "tests" / "python").glob("*.py")):
        if p.name != "test_runner.py":
            assert "sys.path.insert" not in p.read_text(), p
    done = subprocess.run([sys.executable, "-c", "import gantrycrane.paper.common, "
                           "gantrycrane.sweep.driver, gantrycrane.cosim.drive.system, gantrycrane.default"],
                          cwd=tmp_path, stderr=subprocess.PIPE, text=True)
    assert done.returncode == 0, done.stderr


def test_fault_injection_is_not_in_the_package():
    with pytest.raises(ImportError):
        __import__("gantrycrane.sweep.testing")
    for p in PACKAGE.rglob("*.py"):
        assert "InjectedFault" not in p.read_text(), p


def test_the_package_uploaded_to_a_remote_cluster_holds_the_runner(tmp_path):
    import zipfile

    from gantrycrane.sweep import driver

    (tmp_path / "pkg.zip").write_bytes(driver.package_zip())
    names = zipfile.ZipFile(tmp_path / "pkg.zip").namelist()
    assert {"gantrycrane/__init__.py", "gantrycrane/fmu.py", "gantrycrane/sweep/runner.py",
            "gantrycrane/sweep/__init__.py"} <= set(names)
    # importable from the zip alone (no editable install on the path)
    code = ("import sys; sys.path[:0] = [sys.argv[1]]; import importlib.machinery as m; "
            "sys.meta_path = [f for f in sys.meta_path if 'editable' not in repr(f).lower()]; "
            "import gantrycrane.sweep.runner as r; assert r.__file__.startswith(sys.argv[1]), r.__file__")
    done = subprocess.run([sys.executable, "-c", code, str(tmp_path / "pkg.zip")], cwd=tmp_path,
                          stderr=subprocess.PIPE, text=True)
    assert done.returncode == 0, done.stderr


def test_the_lean_loop_equals_fmpys_own_calls_bit_for_bit(model, md, unzipdir, outputs):
    """The runner's loop (the C functions called directly, arrays built once) against fmpy's
    FMU2Slave wrappers stepping the same grid: the same bits, -0.0 and NaN included."""
    from conftest import Slave, bits, step_run

    params = {"trolley.mode": 1, "trolley.s1": 6.0, "trolley.vmax": 2.0, "trolley.accel": 1.0,
              "trolley.decel": 1.0, "payload.model": 0, "options.planar": False}
    reals, bools = outputs
    res = model.simulate(params, 2.0, 0.01, [v.name for v in reals + bools])
    assert res.error is None
    s = Slave(md, unzipdir)
    try:
        s.fmu.setupExperiment(startTime=0.0)
        model.set(s.fmu, params)
        s.fmu.enterInitializationMode()
        s.fmu.exitInitializationMode()
        ref = step_run(s.fmu, outputs, 0.0, 0.01, 200)
    finally:
        s.free()
    got = [[bits(x) for x in row] for row in res.values[1:]]
    assert got == ref


def test_one_runner_instantiates_the_fmus():
    """Every FMU instance of the package comes from gantrycrane.fmu: no other module creates an
    FMU2Slave, extracts an FMU or calls fmpy's simulate_fmu (the four loops of before)."""
    import re

    pattern = re.compile(r"FMU2Slave\(|\bextract\(|simulate_fmu\(|fmi2CallbackLoggerTYPE")
    for p in PACKAGE.rglob("*.py"):
        if p.name != "fmu.py":
            assert not pattern.search(p.read_text()), p


def test_shipped_studies_by_name(tmp_path, monkeypatch):
    from gantrycrane.sweep import cli

    for name in ("small", "paper", "lhs"):
        assert cli.study_path(name) == PACKAGE / "sweep" / "studies" / f"{name}.toml"
    monkeypatch.chdir(tmp_path)
    (tmp_path / "paper").write_text("")  # a file of that name in the current folder wins
    assert cli.study_path("paper") == pathlib.Path("paper")
    assert cli.study_path("mine.toml") == pathlib.Path("mine.toml")


def test_the_default_experiment_equals_fmpys_simulate_fmu(fmu):
    """scripts/run-default's gantrycrane.default gives what fmpy.simulate_fmu gave (the same
    calls, the same columns and dtypes, the same bits)."""
    import fmpy

    from gantrycrane import default

    ours = default.simulate(fmu)
    md = fmpy.read_model_description(fmu)
    theirs = fmpy.simulate_fmu(fmu, stop_time=float(md.defaultExperiment.stopTime),
                               output_interval=float(md.defaultExperiment.stepSize))
    assert ours.dtype == theirs.dtype and ours.shape == theirs.shape
    assert ours.tobytes() == theirs.tobytes()
