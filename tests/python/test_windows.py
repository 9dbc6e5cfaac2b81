"""The win64 binaries run under wine and give the linux64 binaries' results (issue 21).

One master, `fmi2-script` (fmi2-master/src/bin), is built twice from the same source: natively,
and for x86_64-pc-windows-gnu with the pinned zig. Each run gets the same script (the value
references read from the archive's model description) against the binaries of one archive:
on Linux those of binaries/linux64, under wine those of binaries/win64. So a difference is the
binaries' (their C runtime's libm, as the Windows build calls the UCRT's cos, tan, acos, atan2),
not the masters'. FMU states saved by one binary are restored by the other: the serialized
format is the same bytes on both (little-endian, no pointers, the same guid).

Deep tier (scripts/test-deep): wine64 from Debian (the script installs it where it is root);
the first Windows build makes zig compile its MinGW runtime (about 1.5 min, cached).
"""

import math
import os
import pathlib
import shutil
import subprocess
import sys
import zipfile

import numpy as np
import pytest
from fmpy import read_model_description

from conftest import ROOT
from gantrycrane.cosim.force.system import OSP, read_structure

pytestmark = pytest.mark.deep

WINDOWS = "x86_64-pc-windows-gnu"
# The largest difference allowed between the two binaries, relative to each output's peak, for
# the crane alone: measured 1.4e-16 and 2.2e-16 (the UCRT's and glibc's cos, tan, acos, atan2
# differ in the last bit for some arguments); allowed 1e-15, a few such bits grown over a run.
TOLERANCE = 1e-15
H = 0.01


def zig_env():
    python = ROOT / ".venv" / "bin" / "python"
    zig = subprocess.run([str(python), "-c", "import os, ziglang; print(os.path.join("
                          "os.path.dirname(ziglang.__file__), 'zig'))"],
                         check=True, stdout=subprocess.PIPE, text=True).stdout.strip()
    return dict(os.environ, CARGO_ZIGBUILD_ZIG_PATH=zig)


@pytest.fixture(scope="module")
def wine():
    path = shutil.which("wine") or shutil.which("wine64")
    if path is None:
        pytest.fail("wine is not installed: apt-get install wine64 (scripts/test-deep does, as root)")
    return path


@pytest.fixture(scope="module")
def masters(tmp_path_factory):
    """(the native master, the directory of the Windows one with its stand-in DLL)."""
    subprocess.run(["cargo", "build", "-q", "--release", "-p", "fmi2-master", "--bin",
                    "fmi2-script"], cwd=ROOT, check=True)
    subprocess.run([str(ROOT / ".venv" / "bin" / "cargo-zigbuild"), "zigbuild", "-q",
                    "--release", "--target", WINDOWS, "-p", "fmi2-master", "--bin",
                    "fmi2-script"], cwd=ROOT, check=True, env=zig_env())
    windows = tmp_path_factory.mktemp("win64")
    shutil.copy(ROOT / "target" / WINDOWS / "release" / "fmi2-script.exe", windows)
    # Wine 8 has no bcryptprimitives.dll (Windows 10's ProcessPrng): a stand-in beside the
    # master, found first by the DLL search order, for the master and the FMUs alike.
    subprocess.run([sys.executable, "-m", "ziglang", "cc", "-target", "x86_64-windows-gnu",
                    "-shared", "-O2", "-o", str(windows / "bcryptprimitives.dll"),
                    str(ROOT / "tests" / "python" / "wine" / "bcryptprimitives.c"),
                    "-ladvapi32"], check=True, cwd=windows)
    return ROOT / "target" / "release" / "fmi2-script", windows


class Archives:
    """The three FMUs' model descriptions and their binaries for both systems, unpacked."""

    def __init__(self, fmu, linux, windows):
        self.md, self.linux, self.windows = {}, {}, {}
        self.fmu_dir = pathlib.Path(fmu).parent
        for path in pathlib.Path(fmu).parent.glob("*.fmu"):
            md = read_model_description(str(path))
            identifier = md.coSimulation.modelIdentifier
            self.md[identifier] = md
            with zipfile.ZipFile(path) as z:
                for platform, folder, suffix in (("linux64", linux, ".so"),
                                                 ("win64", windows, ".dll")):
                    name = f"{identifier}{suffix}"
                    (folder / name).write_bytes(z.read(f"binaries/{platform}/{name}"))
            self.linux[identifier] = linux / f"{identifier}.so"
            self.windows[identifier] = f"{identifier}.dll"

    def vr(self, identifier, name):
        return next(v.valueReference for v in self.md[identifier].modelVariables
                    if v.name == name)


@pytest.fixture(scope="module")
def archives(fmu, masters, tmp_path_factory):
    return Archives(fmu, tmp_path_factory.mktemp("linux64"), masters[1])


def load_lines(archives, instances, system):
    """`load` lines: {instance name: modelIdentifier}; system is "linux" or "windows"."""
    files = archives.linux if system == "linux" else archives.windows
    return [f"load {name} {files[identifier]} {archives.md[identifier].guid}"
            for name, identifier in instances.items()]


def set_lines(archives, name, identifier, values):
    lines = []
    for variable, value in values.items():
        v = next(v for v in archives.md[identifier].modelVariables if v.name == variable)
        kind = {"Real": "real", "Integer": "integer", "Boolean": "boolean"}[v.type]
        if v.type == "Boolean":
            value = int(bool(value))
        lines.append(f"{kind} {name} {v.valueReference} {value!r}")
    return lines


def run(masters, script, system, cwd, wine=None):
    """The master's CSV for `script` (a list of lines) as {column: array}."""
    path = pathlib.Path(cwd) / "script.txt"
    path.write_text("\n".join(script) + "\n")
    if system == "linux":
        command = [str(masters[0]), str(path)]
    else:
        command = [wine, "fmi2-script.exe", "script.txt"]
    env = dict(os.environ, WINEDEBUG="-all", WINEDLLOVERRIDES="mscoree,mshtml=",
               WINEPREFIX=str(pathlib.Path(masters[1]).parent / "wineprefix"))
    done = subprocess.run(command, cwd=cwd, env=env, stdout=subprocess.PIPE,
                          stderr=subprocess.PIPE, text=True, timeout=900)
    assert done.returncode == 0, f"{system}: {done.stderr[-3000:]}"
    lines = done.stdout.strip().splitlines()
    header = lines[0].split(",")
    data = np.array([[float(x) for x in line.split(",")] for line in lines[1:]])
    return {name: data[:, i] for i, name in enumerate(header)}


def worst_difference(a, b):
    """max over the columns of max |a - b| / peak |a| (columns whose peak is 0: absolute)."""
    assert a.keys() == b.keys() and len(a["time"]) == len(b["time"])
    worst = (0.0, "")
    for name in a:
        peak = float(np.max(np.abs(a[name])))
        d = float(np.max(np.abs(a[name] - b[name]))) / (peak if peak > 0 else 1.0)
        assert math.isfinite(d), name
        worst = max(worst, (d, name))
    return worst


def real_outputs(archives, identifier):
    return [v.valueReference for v in archives.md[identifier].modelVariables
            if v.causality == "output" and v.type == "Real"]


def crane_script(archives, system, values, stop, forces=None):
    """The crane alone, every Real output recorded; `forces(t)` -> {input: value} set before
    each step when given."""
    script = load_lines(archives, {"crane": "GantryCrane"}, system)
    script += set_lines(archives, "crane", "GantryCrane", values)
    script += ["init 0 %r" % stop, "record crane " + " ".join(
        str(vr) for vr in real_outputs(archives, "GantryCrane"))]
    n = int(round(stop / H))
    if forces is None:
        return script + [f"step {H!r} {n}"]
    for k in range(n):
        script += set_lines(archives, "crane", "GantryCrane", forces(k * H))
        script += [f"time {k * H!r}", f"step {H!r} 1"]
    return script


def force_inputs(t):
    """Smooth, zero-mean forces on the trolley and the gantry (N)."""
    return {"trolley.forceIn": 60 * math.sin(0.6 * t) + 20 * math.sin(2.3 * t),
            "gantry.forceIn": 150 * math.sin(0.4 * t + 0.3)}


FORCE_MODE = {"trolley.mode": 4, "gantry.mode": 4, "trolley.mass": 200.0, "trolley.s0": 6.0,
              "payload.mass": 400.0}


def drive_system_script(archives, system, stop, crane=None):
    """The force-causal drive system of gantrycrane.cosim.force (three FMUs, its connections
    and linear transformations), stepped as libcosim's fixed-step algorithm does; `crane`:
    more start values of the crane."""
    sims, connections, _ = read_structure(OSP)
    sims["crane"][1].update(crane or {})
    identifiers = {name: read_model_description(str(source)).coSimulation.modelIdentifier
                   for name, (source, _) in sims.items()}
    script = load_lines(archives, identifiers, system)
    for name, (_, values) in sims.items():
        script += set_lines(archives, name, identifiers[name], values)
    for out_sim, out_var, in_sim, in_var, factor, offset in connections:
        script.append(f"connect {out_sim} {archives.vr(identifiers[out_sim], out_var)} "
                      f"{in_sim} {archives.vr(identifiers[in_sim], in_var)} "
                      f"{factor!r} {offset!r}")
    script.append(f"init 0 {stop!r}")
    for name, identifier in identifiers.items():
        script.append(f"record {name} " + " ".join(
            str(vr) for vr in real_outputs(archives, identifier)))
    return script + [f"step {H!r} {int(round(stop / H))}"]


CASES = {
    "default experiment": lambda a, s: crane_script(a, s, {}, 30.0),
    "force-driven trolley and gantry": lambda a, s: crane_script(a, s, FORCE_MODE, 10.0,
                                                                 force_inputs),
}


@pytest.mark.parametrize("case", CASES)
def test_the_win64_binaries_give_the_linux64_results(case, archives, masters, wine, tmp_path):
    linux = run(masters, CASES[case](archives, "linux"), "linux", tmp_path)
    windows = run(masters, CASES[case](archives, "windows"), "windows", masters[1], wine)
    difference, where = worst_difference(linux, windows)
    print(f"{case}: {len(linux['time'])} steps, {len(linux) - 1} outputs; largest difference "
          f"{difference:.2e} of the peak ({where})")
    assert len(linux) > 10 and len(linux["time"]) >= 1000
    assert difference <= TOLERANCE, (case, where, difference)


def test_the_win64_drive_system_differs_no_more_than_one_ulp_of_an_input_moves_it(
        archives, masters, wine, tmp_path):
    """The three win64 binaries coupled in closed loop against the three linux64 ones. The loop
    amplifies round-off: on one binary, a start value moved by one ulp (the payload's mass)
    moves the trolley's acceleration by about 1e-9 of its peak after 20 s. The two systems'
    last-bit differences (libm) are such perturbations, so they may differ that much, and no
    more."""
    stop = 20.0
    linux = run(masters, drive_system_script(archives, "linux", stop), "linux", tmp_path)
    windows = run(masters, drive_system_script(archives, "windows", stop), "windows",
                  masters[1], wine)
    nudged = run(masters, drive_system_script(archives, "linux", stop, {
        "payload.mass": math.nextafter(400.0, math.inf)}), "linux", tmp_path)
    difference, where = worst_difference(linux, windows)
    one_ulp, ulp_where = worst_difference(linux, nudged)
    print(f"drive system: {len(linux['time'])} steps, {len(linux) - 1} outputs; largest "
          f"difference {difference:.2e} of the peak ({where}); one ulp of payload.mass on "
          f"linux64: {one_ulp:.2e} ({ulp_where})")
    assert 0 < one_ulp < 1e-8
    assert difference <= 4 * one_ulp, (where, difference, one_ulp)


@pytest.mark.parametrize("saved_on", ["linux", "windows"])
def test_a_state_saved_by_one_binary_resumes_in_the_other(saved_on, archives, masters, wine,
                                                          tmp_path):
    """The default experiment to 5 s, the FMU state serialized to a file, then restored by the
    other system's binary in a fresh instance and run to 10 s: the same as running on."""
    restored_on = "windows" if saved_on == "linux" else "linux"
    where = {"linux": tmp_path, "windows": masters[1]}
    outputs = " ".join(str(vr) for vr in real_outputs(archives, "GantryCrane"))

    def script(system, *commands):
        return load_lines(archives, {"crane": "GantryCrane"}, system) + [
            "init 0 10", *commands]

    state = where[saved_on] / f"state-{saved_on}.bin"
    first = run(masters, script(saved_on, f"step {H!r} 500", f"save crane {state.name}",
                                f"record crane {outputs}", f"step {H!r} 500"),
                saved_on, where[saved_on], wine)
    shutil.copy(state, where[restored_on] / state.name)
    resumed = run(masters, script(restored_on, f"restore crane {state.name}", "time 5.0",
                                  f"record crane {outputs}", f"step {H!r} 500"),
                  restored_on, where[restored_on], wine)
    difference, column = worst_difference(first, resumed)
    print(f"saved on {saved_on}, resumed on {restored_on}: {state.stat().st_size} bytes; "
          f"largest difference {difference:.2e} of the peak ({column})")
    assert difference <= TOLERANCE, (column, difference)


def test_the_master_steps_the_drive_system_as_the_fmpy_master_does(archives, masters,
                                                                    tmp_path):
    """The test master itself: on Linux its run of the force-causal system equals
    gantrycrane.cosim.force's fmpy master (libcosim's algorithm) bit for bit, so the
    comparison above is of a system run as the project's masters run it."""
    from gantrycrane.cosim.force.system import run_fmpy

    ours = run(masters, drive_system_script(archives, "linux", 5.0), "linux", tmp_path)
    theirs = run_fmpy(stop_time=5.0, fmu_dir=pathlib.Path(archives.fmu_dir))
    for name in ("trolley.s", "cable.tension", "hoist.length", "midspan.z"):
        column = f"crane.{archives.vr('GantryCrane', name)}"
        assert np.array_equal(ours[column], theirs[f"crane.{name}"][1:]), name
