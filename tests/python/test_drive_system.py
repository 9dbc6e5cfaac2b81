"""The crane drive system (gantrycrane.cosim.drive): GantryCrane.fmu in the loop with
CraneDriveController.fmu, run by libcosim from the OSP system structure and by the fmpy
master, and the physics the closed loop must show."""

import concurrent.futures
import math
import pathlib
import subprocess
import sys

import numpy as np
import pytest
from fmpy import read_model_description
from fmpy.validation import validate_fmu

from conftest import Slave

from gantrycrane.cosim.drive import system

M_TROLLEY, M_PAYLOAD = 200.0, 400.0  # as in OspSystemStructure.xml
AMAX = 0.5
LIMIT = 150.0  # N, half of (m_T + m_P) amax
G = 9.81
# The combined move: the 12 m trolley move while the hoist lowers 2 m (5 -> 7 m) at the
# file's 0.2 m/s and 0.2 m/s^2 from t = 1 s.
COMBINED = ("--set", "drives.hoist.distance=2", "--stop", "40")
# Hoisting up 2 m at 0.5 m/s^2 with the trolley still; the limit leaves 100 N above the
# payload's weight (m_P (g + amax) = 4124 N would be needed).
HOISTING = ("--shaper", "0", "--set", "drives.trolley.distance=0", "--set", "drives.hoist.distance=-2",
            "--set", "drives.hoist.vmax=0.5", "--set", "drives.hoist.amax=0.5", "--stop", "15")
HOIST_AMAX = 0.5
HOIST_LIMIT = M_PAYLOAD * G + 100.0


@pytest.fixture(scope="session")
def fmu_dir(fmu):
    d = pathlib.Path(fmu).parent
    assert (d / "CraneDriveController.fmu").is_file(), "packaging writes both FMUs"
    return str(d)


@pytest.fixture(scope="session")
def controller(fmu_dir):
    return str(pathlib.Path(fmu_dir) / "CraneDriveController.fmu")


def libcosim(fmu_dir, tmp, name, *args):
    """A libcosim run of the OSP system in a subprocess (libcosimpy ends the process on an
    FMU error in initialization)."""
    csv = pathlib.Path(tmp) / f"{name}.csv"
    subprocess.run([sys.executable, "-m", "gantrycrane.cosim.drive.run_libcosim",
                    "--fmu-dir", fmu_dir, "--csv", str(csv), *args],
                   check=True, stdout=subprocess.DEVNULL)
    data = np.genfromtxt(csv, delimiter=",", names=True, deletechars="")
    return {n: data[n] for n in data.dtype.names}


@pytest.fixture(scope="session")
def runs(fmu_dir, tmp_path_factory):
    """The twelve libcosim runs the tests read, two at a time (each is a single-threaded
    process; the machines have two cores)."""
    tmp = tmp_path_factory.mktemp("drive")
    jobs = {name: ("--shaper", str(code)) for code, name in ((0, "unshaped"), (1, "ZV"), (2, "ZVD"))}
    jobs["limited"] = ("--shaper", "0", "--set", f"drives.trolley.forceMax={LIMIT}")
    jobs["ZV-h0.005"] = ("--shaper", "1", "--step", "0.005")
    for code, name in ((0, "unshaped"), (1, "ZV"), (2, "ZVD")):
        jobs[f"combined-{name}"] = ("--shaper", str(code), *COMBINED)
    for code, name in ((1, "ZV"), (2, "ZVD")):
        jobs[f"combined-{name}-fixed"] = ("--shaper", str(code), *COMBINED,
                                          "--set", "drives.shaper.tracking=0")
    jobs["hoisting"] = HOISTING
    jobs["hoist-limited"] = (*HOISTING, "--set", f"drives.hoist.forceMax={HOIST_LIMIT}")
    with concurrent.futures.ThreadPoolExecutor(max_workers=2) as pool:
        done = {name: pool.submit(libcosim, fmu_dir, tmp, name, *args) for name, args in jobs.items()}
        return {name: future.result() for name, future in done.items()}


def test_the_controller_fmu_passes_fmpys_validation_and_has_its_binary(controller):
    assert validate_fmu(controller) == []
    md = read_model_description(controller)
    assert md.coSimulation.modelIdentifier == "CraneDriveController"
    import zipfile
    names = zipfile.ZipFile(controller).namelist()
    assert "binaries/linux64/CraneDriveController.so" in names
    assert "documentation/index.html" in names
    names = {v.name for v in md.modelVariables}
    for needed in ("trolley.accelerationCmd", "trolley.vMeasured", "shaper.type", "trolley.forceMax",
                   "hoist.accelerationCmd", "hoist.vMeasured", "hoist.aMeasured", "hoist.distance",
                   "hoist.forceMax", "shaper.tracking"):
        assert needed in names


def test_the_controller_refuses_a_bad_parameter_naming_it_and_its_range(controller, tmp_path):
    from fmpy import extract
    md = read_model_description(controller)
    d = extract(controller, unzipdir=str(tmp_path))
    s = Slave(md, d, name="drives")
    vr = {v.name: v.valueReference for v in md.modelVariables}
    from fmpy.fmi1 import FMICallException
    with pytest.raises(FMICallException):
        s.fmu.setReal([vr["trolley.mass"]], [-5.0])
    (msg,) = s.errors()
    assert "trolley.mass" in msg and "-5" in msg and "range" in msg
    with pytest.raises(FMICallException):
        s.fmu.setReal([vr["hoist.forceMax"]], [0.0])
    (msg,) = s.errors()
    assert "hoist.forceMax = 0 is outside its range [0.001, " in msg
    s.fmu.setupExperiment(startTime=0.0)
    s.fmu.enterInitializationMode()
    s.fmu.exitInitializationMode()
    with pytest.raises(FMICallException):
        s.fmu.setInteger([vr["shaper.type"]], [1])  # a fixed parameter after initialization
    (msg,) = s.errors()
    assert "shaper.type" in msg and "fmi2ExitInitializationMode" in msg
    with pytest.raises(FMICallException):
        s.fmu.exitInitializationMode()  # out of order
    assert "not allowed in state step complete" in s.errors()[0]
    s.fmu.doStep(currentCommunicationPoint=0.0, communicationStepSize=0.01)
    s.free()


def test_libcosim_and_the_fmpy_master_step_the_same_system_identically(runs, fmu_dir):
    """Same algorithm (Jacobi: both FMUs step from t_k on the inputs of t_k), same time
    points (integer nanoseconds): the same result to the last bits."""
    cosim = runs["ZV"]
    fmpy = system.run_fmpy(overrides={("drives", "shaper.type"): ("Integer", 1)}, fmu_dir=fmu_dir)
    for key in ("crane.trolley.s", "crane.payload.thetaX", "crane.drive.trolleyForce",
                "drives.trolley.accelerationCmd", "crane.midspan.z", "crane.hoist.length",
                "crane.drive.hoistForce", "drives.hoist.accelerationCmd"):
        assert np.array_equal(cosim[key][1:], fmpy[key][1:]), key


def test_the_coupling_error_is_first_order_in_the_communication_step(runs, fmu_dir):
    """Jacobi and Gauss-Seidel differ by one communication step of delay on the drives'
    inputs: their difference is O(h), about h times the signal's largest rate (a time shift
    of one step), and small against the signals at h = 0.01 s."""
    ov = {("drives", "shaper.type"): ("Integer", 1)}
    diffs = []
    for h, cosim in ((0.01, runs["ZV"]), (0.005, runs["ZV-h0.005"])):
        gs = system.run_fmpy(step=h, overrides=ov, fmu_dir=fmu_dir, algorithm="gauss-seidel")
        diffs.append({k: np.nanmax(np.abs(cosim[k][1:] - gs[k][1:]))
                      for k in ("crane.trolley.s", "crane.payload.thetaX")})
    zv = runs["ZV"]
    t = zv["time"][1:]
    rates = {"crane.trolley.s": np.nanmax(np.abs(zv["crane.trolley.v"])),
             "crane.payload.thetaX": np.nanmax(np.abs(np.gradient(zv["crane.payload.thetaX"][1:], t)))}
    peak = np.nanmax(np.abs(zv["crane.payload.thetaX"]))
    for k in diffs[0]:
        ratio = diffs[1][k] / diffs[0][k]
        delay = diffs[0][k] / (0.01 * rates[k])
        print(f"{k}: Jacobi - Gauss-Seidel {diffs[0][k]:.4g} at 10 ms, 5 ms / 10 ms {ratio:.5f}, "
              f"/ (h max rate) {delay:.3f}")
        # First order: measured 0.4996 (s) and 0.4997 (theta); 2e-3 is 5x the O(h) remainder.
        assert abs(ratio - 0.5) < 2e-3, (k, diffs)
        # One step of delay shifts a signal by h times its rate at most; the closed loop's
        # response to the shift adds to it: measured 1.04 (s) and 1.14 (theta).
        assert 0.8 < delay < 1.5, (k, delay)
    print(f"theta_X difference / peak swing {diffs[0]['crane.payload.thetaX'] / peak:.4f}")
    # Measured 0.86 % of the peak swing (4.7e-4 of 0.0547 rad) and 1.05 cm: about 2x.
    assert diffs[0]["crane.payload.thetaX"] < 0.02 * peak
    assert diffs[0]["crane.trolley.s"] < 0.02  # m, on a 12 m move


def test_zv_and_zvd_cut_the_residual_swing_30_and_700_fold_for_half_and_one_period_more(runs):
    m = {name: system.metrics(runs[name]) for name in ("unshaped", "ZV", "ZVD")}
    for name in m:
        # At 30 s, measured 3.2 cm short unshaped (the 13 degree swing's pull on the trolley's
        # speed loop), 0.7 mm (ZV) and 0.05 mm (ZVD) shaped: about 3x.
        tolerance = 0.1 if name == "unshaped" else 2e-3
        assert abs(m[name]["final_position_m"] - 13.0) < tolerance, (name, m[name])
        assert not m[name]["end_stop"]
    unshaped = m["unshaped"]["residual_swing_rad"]
    assert unshaped > 0.05, "the unshaped move must leave a real swing to cut"
    # Measured: 13.15 degrees unshaped, 0.445 after ZV, 0.0186 after ZVD (what the flexible
    # frame and the pendulum's nonlinearity leave of a shaper tuned to the rigid linear
    # pendulum). Held to about twice those: 0.9 and 0.04 degrees.
    zv, zvd = m["ZV"]["residual_swing_rad"], m["ZVD"]["residual_swing_rad"]
    assert math.degrees(unshaped) > 12, m
    assert math.degrees(zv) < 0.9, m
    assert math.degrees(zvd) < 0.04, m
    # The shaper's price: the move takes half a swing period (ZV) or one (ZVD) longer
    # (measured 2.25 s and 4.49 s; the period 4.487 s: off by 6.7 and 3.4 ms, the reference
    # ending on the 10 ms grid; the bound is two steps).
    period = runs["ZV"]["drives.shaper.period"][-1]
    assert abs(period - 2 * math.pi * math.sqrt(5.0 / 9.81)) < 1e-12
    unshaped_time = m["unshaped"]["reference_time"]
    assert abs(m["ZV"]["reference_time"] - unshaped_time - period / 2) < 0.02
    assert abs(m["ZVD"]["reference_time"] - unshaped_time - period) < 0.02


def test_a_binding_force_limit_is_what_the_crane_feels_and_caps_the_acceleration(runs):
    r = runs["limited"]
    t = r["time"]
    limited = r["drives.trolley.limited"] > 0
    idx = np.nonzero(limited)[0]
    assert len(idx) > 100, "the limit must bind"
    first = np.split(idx, np.nonzero(np.diff(idx) > 1)[0] + 1)[0]
    a, b = first[0] + 10, first[-1]  # past the drive lag's rise
    assert t[b] - t[a] > 1.5
    assert np.nanmax(np.abs(r["drives.trolley.driveForce"])) <= LIMIT * (1 + 1e-12)
    # The crane's trolley drive force (m_T a_cX - T_X) equals the limit: on average to 1 %,
    # at every step within the change of the cable's pull over the coupling delay and the
    # frame's own acceleration at the trolley (neglected by the drive model).
    force = r["crane.drive.trolleyForce"][a:b]
    # (measured: mean 0.41 N below the limit, 9.5 N at worst; 2.4x and 1.6x)
    assert abs(force.mean() - LIMIT) < 1.0, force.mean()
    assert np.max(np.abs(force - LIMIT)) < 0.1 * LIMIT
    # Newton for trolley + payload: their momentum grows at the limit force, so the system
    # accelerates at limit / (m_T + m_P), half the profile's amax.
    v_payload = np.gradient(r["crane.payload.x"], t)
    momentum = M_TROLLEY * r["crane.trolley.v"] + M_PAYLOAD * v_payload
    rate = np.polyfit(t[a:b], momentum[a:b], 1)[0]
    # (measured 1.04 N below the limit, the mean force's 0.41 N and the frame's share; 3x)
    assert abs(rate - LIMIT) < 0.02 * LIMIT, rate
    achieved = rate / (M_TROLLEY + M_PAYLOAD)
    assert abs(achieved - LIMIT / (M_TROLLEY + M_PAYLOAD)) < 5e-3  # the same, 3 N / 600 kg
    assert achieved < 0.6 * AMAX
    # Unlimited, the same move accelerates the system at the profile's amax.
    u = runs["unshaped"]
    v_payload = np.gradient(u["crane.payload.x"], t)
    momentum = M_TROLLEY * u["crane.trolley.v"] + M_PAYLOAD * v_payload
    window = (t > 1.2) & (t < 2.9)
    # (measured 0.03 m/s^2 below amax: the drive lag's rise within the window)
    assert abs(np.polyfit(t[window], momentum[window], 1)[0] / (M_TROLLEY + M_PAYLOAD) - AMAX) < 0.05


def test_the_hoist_follows_its_profile_while_the_trolley_moves(runs):
    """Lowering 2 m during the 12 m trolley move: the cable length follows the reference,
    the speed tracks it within the drive lag's amax tau = 0.01 m/s plus the PI's overshoot
    catching up, and the hoist stops on its target."""
    for name in ("combined-unshaped", "combined-ZV", "combined-ZVD"):
        r = runs[name]
        m = system.metrics(r)
        assert abs(m["hoist_reference_final_m"] - 7.0) < 1e-12
        # (measured 3.0-3.5 mm and 0.0112-0.0115 m/s in the three moves)
        assert m["hoist_max_length_error_m"] < 5e-3, (name, m)
        assert m["hoist_max_speed_error"] < 0.015, (name, m)
        assert not m["min_length_reached"]
        # Shaped, the payload comes to rest and the length with it: measured 4.4e-6 m (ZV)
        # and 3.6e-7 m (ZVD), held to 2e-5 (4.5x the ZV's). Unshaped, the 12 degree swing
        # pulls on the cable (m_P r theta'^2, m_P g (1 - cos theta): +-160 N) and the speed
        # loop gives a few mm: measured 3.2 mm, held to 1 cm (3x).
        tolerance = 1e-2 if name == "combined-unshaped" else 2e-5
        assert abs(m["hoist_final_length_m"] - 7.0) < tolerance, (name, m)
        # the trolley at 40 s: measured 3.2 cm short unshaped, 1.4 mm (ZV), 0.3 mm (ZVD)
        tolerance = 0.1 if name == "combined-unshaped" else 5e-3
        assert abs(m["final_position_m"] - 13.0) < tolerance, (name, m)
    # The default example's hoist holds its 5 m within the swing's pull: measured 0.13 mm
    # (ZV) and 0.03 mm (ZVD); 4x the ZV's.
    for name in ("ZV", "ZVD"):
        r = runs[name]["crane.hoist.length"][1:]
        assert np.max(np.abs(r - 5.0)) < 5e-4, name


def test_the_hoist_force_balances_the_payloads_weight_at_rest(runs):
    """The crane's drive.hoistForce is the cable tension; with the payload hanging still and
    the frame at rest it is m_P g. After the hoisting move and at the end of the ZVD move
    the payload is (nearly) still: a pendulum swinging at theta0 pulls m_P g (3 cos theta - 2
    cos theta0), within m_P g theta0^2 of the weight (0.015 N for the combined ZVD's 0.113
    degree, 4e-4 N for the ZVD's 0.019 degree); the frame's residual vertical vibration at the
    trolley (m_P a_cZ) adds a little (1.3e-5 N measured after the hoisting, no swing)."""
    weight = M_PAYLOAD * G
    for name in ("hoisting", "ZVD", "combined-ZVD"):
        r = runs[name]
        theta0 = system.metrics(r).get("residual_swing_rad", 0.0)  # no trolley move: no swing
        # twice the pendulum's range, for the frame and the drive's lag; measured 1.3e-5,
        # 2.2e-4 and 0.0145 N (0.95 of m_P g theta0^2)
        tolerance = 2 * weight * theta0**2 + 5e-5
        force = r["crane.drive.hoistForce"]
        print(f"{name}: hoist force - m_P g at the end {force[-1] - weight:.3g} N "
              f"(m_P g theta0^2 = {weight * theta0**2:.3g} N), at the first step {force[1] - weight:.3g} N")
        assert abs(force[-1] - weight) < tolerance, (name, force[-1])
        # The drive holds the weight from the first step: the cable does not drop (measured
        # 1.6e-9 N, 4e-13 of the weight, inside the coupling iteration's solver.tolerance of
        # 1e-10 (4e-7 N); 6x).
        assert abs(force[1] - weight) < 1e-8, (name, force[1])
        assert abs(r["drives.hoist.driveForce"][-1] - weight) < tolerance
    # During the unlimited hoisting move the tension is m_P (g - r''): 0.5 m/s^2 up adds
    # m_P amax = 200 N, plus the speed loop's catching up after the drive lag (measured 1.18
    # m_P amax at the peak).
    f = runs["hoisting"]["crane.drive.hoistForce"]
    assert weight + 0.9 * M_PAYLOAD * HOIST_AMAX < np.nanmax(f) < weight + 1.3 * M_PAYLOAD * HOIST_AMAX


def test_a_binding_hoist_force_limit_caps_the_hoisting_acceleration(runs):
    """Hoisting up with the rope force limited to m_P g + 100 N: while the limit binds the
    crane's tension is the limit and the payload rises at (limit - m_P g) / m_P = 0.25 m/s^2,
    half the profile's 0.5 m/s^2 (Newton along the cable, m_P r'' = m_P g - F)."""
    r = runs["hoist-limited"]
    t = r["time"]
    idx = np.nonzero(r["drives.hoist.limited"] > 0)[0]
    assert len(idx) > 100, "the limit must bind"
    first = np.split(idx, np.nonzero(np.diff(idx) > 1)[0] + 1)[0]
    a, b = first[0] + 10, first[-1]  # past the drive lag's rise
    assert t[b] - t[a] > 1.0
    assert np.nanmax(r["drives.hoist.driveForce"]) <= HOIST_LIMIT * (1 + 1e-12)
    force = r["crane.drive.hoistForce"][a:b]
    # (measured: mean 0.56 N below the limit, 11.9 N = 0.3 % at worst; 1.8x and 3.4x)
    assert abs(force.mean() - HOIST_LIMIT) < 0.01 * 100.0, force.mean()  # 1 N
    assert np.max(np.abs(force - HOIST_LIMIT)) < 0.01 * HOIST_LIMIT
    achieved = np.polyfit(t[a:b], r["crane.hoist.rate"][a:b], 1)[0]
    expected = (M_PAYLOAD * G - HOIST_LIMIT) / M_PAYLOAD
    assert abs(achieved - expected) < 2e-3, achieved  # measured 4e-4 m/s^2; 5x
    assert abs(achieved) < 0.6 * HOIST_AMAX
    # Unlimited, the same move accelerates the payload at the profile's amax.
    u = runs["hoisting"]
    w = (t > 1.2) & (t < 1.9)
    unlimited = np.polyfit(t[w], u["crane.hoist.rate"][w], 1)[0]
    assert abs(unlimited + HOIST_AMAX) < 0.05, unlimited  # measured 0.031 (the drive lag's rise)
    assert np.nanmax(u["drives.hoist.limited"]) == 0
    # Pure speed control does not make up the length lost at the limit (anti-windup):
    # it stops short of 3 m, below where it started (measured 3.27 m); unlimited it arrives
    # (measured 1.7e-8 m: the PI's integral of the speed error is the length error, zero at
    # rest; what is left of its decay at 15 s, held to 3x).
    assert 3.05 < r["crane.hoist.length"][-1] < 5.0
    assert abs(u["crane.hoist.length"][-1] - 3.0) < 5e-8


def test_the_tracking_shaper_cuts_the_combined_moves_swing_25_and_100_fold(runs):
    """Trolley move while lowering 5 -> 7 m: the pendulum's frequency falls by 15 %. The
    shaper that follows the cable length (impulses in the pendulum's phase) cuts the residual
    swing from 11.7 degrees to 0.455 (ZV) and 0.113 (ZVD), held below 0.9 and 0.25; fixed at
    the initial 5 m they leave 1.90 and 0.301."""
    m = {name: system.metrics(runs[f"combined-{name}"])
         for name in ("unshaped", "ZV", "ZVD", "ZV-fixed", "ZVD-fixed")}
    unshaped = m["unshaped"]["residual_swing_rad"]
    assert unshaped > 0.05
    assert math.degrees(unshaped) > 10, m
    assert math.degrees(m["ZV"]["residual_swing_rad"]) < 0.9, m
    assert math.degrees(m["ZVD"]["residual_swing_rad"]) < 0.25, m
    for name in ("ZV", "ZVD"):  # (measured 0.24 and 0.38 of the fixed shaper's)
        assert m[name]["residual_swing_rad"] < 0.5 * m[f"{name}-fixed"]["residual_swing_rad"], m
    # Fixed at 5 m, the ZV shaper is off by the lengthening and leaves much more.
    assert m["ZV-fixed"]["residual_swing_rad"] > 2 * m["ZV"]["residual_swing_rad"]
    # The shaper now works with the final length's period.
    period = runs["combined-ZV"]["drives.shaper.period"][-1]
    assert abs(period - 2 * math.pi * math.sqrt(7.0 / G)) < 1e-9


ROOT = pathlib.Path(__file__).resolve().parents[2]


def test_the_readme_command_runs_from_the_repository_root_and_elsewhere(fmu_dir, tmp_path):
    """README: `python -m gantrycrane.cosim.drive.run_fmpy`, exactly as written, from the
    repository root: the system structure's sources find target/fmu (they pointed inside the
    package once). From another folder, a run stopped before the move has ended reports no end
    (inf) and no residual swing (NaN) instead of failing."""
    if pathlib.Path(fmu_dir).resolve() != ROOT / "target" / "fmu":
        pytest.skip("the FMUs under test are not the repository's target/fmu")
    import json
    whole = subprocess.run([sys.executable, "-m", "gantrycrane.cosim.drive.run_fmpy"], cwd=ROOT,
                           check=True, capture_output=True, text=True)
    metrics = json.loads(whole.stdout[whole.stdout.index("{"):])
    assert abs(metrics["final_position_m"] - 13.0) < 2e-3  # from s0 = 1 m, 12 m, as above
    short = subprocess.run([sys.executable, "-m", "gantrycrane.cosim.drive.run_fmpy", "--stop", "2"],
                           cwd=tmp_path, check=True, capture_output=True, text=True)
    cut = json.loads(short.stdout[short.stdout.index("{"):].replace("Infinity", "1e999"))
    assert math.isinf(cut["reference_end"]) and math.isnan(cut["residual_swing_rad"])


def test_the_master_refuses_an_unknown_algorithm_or_observation_naming_the_choices():
    """The one fmpy master of both drive systems (gantrycrane.cosim.master) checks its options
    before it opens an FMU."""
    from gantrycrane.cosim import master

    for options, words in (({"algorithm": "newton"}, ["'newton'", "jacobi", "gauss-seidel"]),
                           ({"observe": "never"}, ["'never'", "after transfer", "before transfer"]),
                           ({"algorithm": "gauss-seidel", "observe": "before transfer"},
                            ["Gauss-Seidel", "after transfer"])):
        with pytest.raises(ValueError) as e:
            master.run_fmpy({}, [], 0.01, 1.0, [], **options)
        for w in words:
            assert w in str(e.value), (options, str(e.value))
