"""The force-causal crane drive system (gantrycrane.cosim.force, issue 15): controller, drive
train and crane with every axis force-driven, joined by their OSP ports; loaded and run by
libcosim from the OSP system structure at communication steps of 10 ms and 1 ms, and by the
fmpy master from the same file."""

import pathlib

import numpy as np
import pytest

from gantrycrane.cosim.force import duty, system

START, DISTANCE, LENGTH = 1.0, 12.0, 5.0  # as in OspSystemStructure.xml


@pytest.fixture(scope="session")
def fmu_dir(fmu):
    d = pathlib.Path(fmu).parent
    for name in ("GantryCrane", "CraneDriveController", "CraneDriveTrain"):
        assert (d / f"{name}_OspModelDescription.xml").is_file(), "packaging writes it beside the FMU"
    return str(d)


@pytest.fixture(scope="session", params=[0.01, 0.001], ids=["10ms", "1ms"])
def libcosim_run(request, fmu_dir):
    return request.param, system.run_libcosim(stop_time=25.0, step=request.param, fmu_dir=fmu_dir)


def test_the_structure_joins_the_ports_force_one_way_and_speed_the_other(fmu_dir, tmp_path):
    path = system.retarget(system.OSP, tmp_path / "OspSystemStructure.xml", fmu_dir=fmu_dir)
    _, conns, _ = system.read_structure(path)
    pairs = {(a, x, b, y) for a, x, b, y, _, _ in conns}
    for axis, speed in (("trolley", "trolley.v"), ("gantry", "gantry.v"), ("hoist", "hoist.liftSpeed")):
        assert ("train", f"{axis}.force", "crane", f"{axis}.forceIn") in pairs
        assert ("crane", speed, "train", f"{axis}.speed") in pairs
    assert ("crane", "hoist.rate", "drives", "hoist.vMeasured") in pairs
    torque = [c for c in conns if c[3] == "trolley.torqueDemand"]
    assert torque == [("drives", "trolley.driveForce", "train", "trolley.torqueDemand", 0.1 / 7.5, 0.0)]


def test_under_libcosim_the_trolley_moves_its_12_m_and_the_hoist_and_gantry_hold(libcosim_run, fmu_dir):
    h, run = libcosim_run
    s, v = run["crane.trolley.s"], run["crane.trolley.v"]
    print(f"h = {h}: s = {s[-1]:.4f} m, v = {v[-1]:.1e} m/s, cable {run['crane.hoist.length'][-1]:.4f} m, "
          f"gantry {np.nanmax(np.abs(run['crane.gantry.y'])):.1e} m, "
          f"swing after 20 s {np.nanmax(np.abs(run['crane.payload.thetaX'][run['time'] > 20])):.4f} rad")
    print(f"  max cable error {np.nanmax(np.abs(run['crane.hoist.length'][1:] - LENGTH)):.1e} m, hoist force "
          f"range after 5 s {np.ptp(run['crane.hoist.forceIn'][run['time'] > 5.0]):.1f} N, v {v[-1]:.1e} m/s")
    # measured (10 ms / 1 ms): 0.2 / 2.3 mm short, creeping at 2.3e-3 / 1.7e-3 m/s (the speed
    # loop, kpos = 0); 2x
    assert abs(s[-1] - (START + DISTANCE)) < 5e-3 and abs(v[-1]) < 5e-3
    assert np.nanmax(s) < START + DISTANCE + 0.05, "no overshoot past the target"
    # The hoist holds the payload's weight; the drive train's efficiency blends near
    # standstill, so its force does not flip with the sign of a creeping speed.
    assert np.nanmax(np.abs(run["crane.hoist.length"][1:] - LENGTH)) < 0.01
    force = run["crane.hoist.forceIn"][run["time"] > 5.0]
    assert force.max() - force.min() < 40.0  # measured 12.9 / 11.3 N (the swing's pull); 3x
    # measured 4.3 / 0.16 mm for the cable (above, 2.3x at 10 ms), 0 for the held gantry
    assert np.nanmax(np.abs(run["crane.gantry.y"][1:])) < 1e-6
    # The ZV shaper leaves a small residual swing, no growing oscillation.
    late = run["time"] > 20.0
    assert np.nanmax(np.abs(run["crane.payload.thetaX"][late])) < 0.03
    # The drive train clamps at the peak torque: below it by a margin, the envelope never bound.
    peak = duty.ratings(fmu_dir)["trolley"][1]
    assert np.nanmax(np.abs(run["train.trolley.motorTorque"][1:])) < 0.9 * peak


def test_the_energy_drawn_pays_the_cranes_work_and_the_drive_trains_losses(libcosim_run, fmu_dir):
    h, run = libcosim_run
    work = run["crane.trolley.work"][-1] + run["crane.gantry.work"][-1] + run["crane.hoist.work"][-1]
    drawn, regenerated = run["train.energy.drawn"][-1], run["train.energy.regenerated"][-1]
    print(f"drawn {drawn:.1f} J, regenerated {regenerated:.1f} J, crane work {work:.1f} J")
    assert drawn > 0.0 and regenerated > 0.0
    assert drawn - regenerated > work, "the drive trains lose energy both ways"
    # Each axis' crane work, split by the test into what the motor gave (work rising) and got
    # back (falling), over the gearbox's efficiencies: the energy drawn and regenerated.
    # Measured: within 1.1 % and 1.9 % at 10 ms, 0.1 % at 1 ms (the coupling's delay, first
    # order in h, and the efficiency's blend to 1 near standstill): held to 3 % and 0.5 %.
    start = duty.drive_train_start(fmu_dir)
    expected_drawn = expected_regenerated = 0.0
    for axis in ("trolley", "gantry", "hoist"):
        steps = np.diff(run[f"crane.{axis}.work"][1:])
        expected_drawn += steps[steps > 0].sum() / start[f"{axis}.efficiencyMotoring"]
        expected_regenerated += -steps[steps < 0].sum() * start[f"{axis}.efficiencyRegenerating"]
    print(f"from the crane's work: drawn {expected_drawn:.1f} J, regenerated {expected_regenerated:.1f} J")
    rel = 0.03 if h == 0.01 else 0.005
    assert drawn == pytest.approx(expected_drawn, rel=rel)
    assert regenerated == pytest.approx(expected_regenerated, rel=rel)


def test_the_fmpy_master_reads_the_same_file_and_runs_the_same_system(fmu_dir, libcosim_run):
    h, cosim = libcosim_run
    if h != 0.01:
        pytest.skip("compared at 10 ms")
    run = system.run_fmpy(stop_time=25.0, step=h, fmu_dir=fmu_dir)
    for name in ("crane.trolley.s", "crane.hoist.length", "crane.payload.thetaX", "train.energy.drawn"):
        np.testing.assert_array_equal(run[name][1:], cosim[name][1:], err_msg=name)


@pytest.mark.parametrize("h", [0.01, 0.001], ids=["10ms", "1ms"])
def test_the_hoists_brake_holds_the_payload_through_the_move(h, fmu_dir):
    # The drive train's brake engaged, its motor off: the brake's spring holds the 400 kg
    # W / k below where it gripped, k = 0.1 m_r / h^2 at 10 ms and 8000 N / 1 mm at 1 ms
    # (drivetrain::BRAKE_COUPLING_STIFFNESS): 8.72 mm and 0.49 mm; the swing's tension
    # changes move it by less than 1 mm. No creep, no oscillation growing over the coupling.
    run = system.run_libcosim(stop_time=25.0, step=h, fmu_dir=fmu_dir,
                              values={"train": {"hoist.brake": 1.0}})
    start = duty.drive_train_start(fmu_dir)
    reflected = ((start["hoist.rotorInertia"] + start["hoist.gearInertia"])
                 * (start["hoist.gearRatio"] / start["hoist.radius"]) ** 2)  # 450 kg
    k = min(8000.0 / 1e-3, 0.1 * reflected / h**2)
    sag = 400.0 * 9.81 / k
    length, t = run["crane.hoist.length"][1:], run["time"][1:]
    print(f"h = {h}: cable {length.min():.6f} .. {length.max():.6f} m, end {length[-1]:.6f} m")
    assert abs(length[-1] - (LENGTH + sag)) < 0.1 * sag + 1e-4
    # (At 10 ms the grip overshoots the sag by 1.1 mm, the damper being 0.5 m_r / h.)
    assert length.max() < LENGTH + sag + 2e-3 and length.min() > LENGTH - 1e-3
    assert np.max(np.abs(run["crane.hoist.liftSpeed"][1:][t > 20.0])) < 1e-4
    assert np.max(np.abs(run["train.hoist.motorTorque"][1:])) == 0.0
    assert abs(run["crane.trolley.s"][-1] - (START + DISTANCE)) < 0.02
