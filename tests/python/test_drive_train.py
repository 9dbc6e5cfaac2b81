"""CraneDriveTrain.fmu (drivetrain/) as packaged, with fmpy: it passes fmpy's validation,
carries its binary and documentation, and a run with held torque demands and speeds gives
the forces and energies of its equations (drivetrain/README.md)."""

import pathlib
import zipfile

import pytest
from fmpy import extract, read_model_description, simulate_fmu
from fmpy.fmi1 import FMICallException
from fmpy.validation import validate_fmu

from conftest import Slave


@pytest.fixture(scope="session")
def drive_train(fmu):
    """Packaging writes CraneDriveTrain.fmu beside GantryCrane.fmu."""
    path = pathlib.Path(fmu).parent / "CraneDriveTrain.fmu"
    assert path.is_file(), "packaging writes CraneDriveTrain.fmu"
    return str(path)


def test_the_drive_train_fmu_passes_fmpys_validation_and_has_its_binary(drive_train):
    assert validate_fmu(drive_train) == []
    md = read_model_description(drive_train)
    assert md.coSimulation.modelIdentifier == "CraneDriveTrain"
    names = zipfile.ZipFile(drive_train).namelist()
    assert "binaries/linux64/CraneDriveTrain.so" in names
    assert "documentation/index.html" in names
    variables = {v.name: v for v in md.modelVariables}
    assert len(variables) == 88
    for axis in ("trolley", "gantry", "hoist"):
        assert variables[f"{axis}.reflectedMass"].causality == "calculatedParameter"
        for name in ("torqueDemand", "speed", "brake"):
            assert variables[f"{axis}.{name}"].causality == "input"
        for name in ("force", "electricalPower", "energyDrawn", "work", "thermalState"):
            assert variables[f"{axis}.{name}"].causality == "output"


def test_held_demands_give_the_forces_and_energies_of_the_equations(drive_train):
    # Trolley motoring forward: F = eta_m T N / r = 0.9 * 4 * 7.5 / 0.1 = 270 N.
    # Hoist lowering on a holding torque (T omega < 0, regenerating): F = T N / (r eta_r).
    # Gantry on its brake, pushed along at 1e-4 m/s: its spring and damper from where it gripped,
    # F = -(k v t + c v), with the gains of a 10 ms step on the 93.75 kg reflected mass:
    # k = 0.1 m_r / h^2 = 93 750 N/m, c = 0.5 m_r / h = 4687.5 N s/m (CraneDriveTrain's README).
    t_end = 2.0
    result = simulate_fmu(
        drive_train,
        stop_time=t_end,
        step_size=0.01,
        output_interval=0.01,
        start_values={
            "trolley.torqueDemand": 4.0,
            "trolley.speed": 0.5,
            "hoist.torqueDemand": 10.0,
            "hoist.speed": -0.2,
            "gantry.brake": 1.0,
            "gantry.speed": 1e-4,
            "gantry.torqueDemand": 5.0,
        },
        output=["trolley.force", "trolley.energyDrawn", "trolley.work", "trolley.motorSpeed",
                "hoist.force", "hoist.energyRegenerated", "hoist.electricalPower",
                "gantry.force", "gantry.motorTorque", "energy.drawn", "energy.regenerated"],
    )
    last = result[-1]
    assert last["time"] == pytest.approx(t_end)
    assert result["trolley.force"] == pytest.approx(0.9 * 4.0 * 7.5 / 0.1, rel=1e-12)
    assert last["trolley.motorSpeed"] == pytest.approx(0.5 * 7.5 / 0.1, rel=1e-12)
    # Energy drawn: T omega t; work: F v t = eta_m of it.
    drawn = 4.0 * 37.5 * t_end
    assert last["trolley.energyDrawn"] == pytest.approx(drawn, rel=1e-9)
    assert last["trolley.work"] == pytest.approx(0.9 * drawn, rel=1e-9)
    assert result["hoist.force"] == pytest.approx(10.0 * 45.0 / 0.15 / 0.85, rel=1e-12)
    omega_hoist = -0.2 * 45.0 / 0.15
    assert last["hoist.electricalPower"] == pytest.approx(10.0 * omega_hoist, rel=1e-12)
    assert last["hoist.energyRegenerated"] == pytest.approx(-10.0 * omega_hoist * t_end, rel=1e-9)
    k, c, v = 0.1 * 93.75 / 0.01**2, 0.5 * 93.75 / 0.01, 1e-4
    later = result["time"] > 0.0
    assert result["gantry.force"][later] == pytest.approx(-(k * v * result["time"][later] + c * v), rel=1e-9)
    assert (result["gantry.motorTorque"] == 0.0).all()
    assert last["energy.drawn"] == pytest.approx(drawn, rel=1e-9)
    assert last["energy.regenerated"] == pytest.approx(last["hoist.energyRegenerated"], rel=1e-12)


def test_a_bad_parameter_is_refused_naming_it_and_its_range(drive_train, tmp_path):
    md = read_model_description(drive_train)
    d = extract(drive_train, unzipdir=str(tmp_path))
    s = Slave(md, d, name="drivetrain")
    vr = {v.name: v.valueReference for v in md.modelVariables}
    with pytest.raises(FMICallException):
        s.fmu.setReal([vr["gantry.gearRatio"]], [0.0])
    (msg,) = s.errors()
    assert "gantry.gearRatio = 0 is outside its range [0.001, 100000]" in msg
    s.fmu.setReal([vr["hoist.peakTorque"]], [10.0])
    s.fmu.setupExperiment(startTime=0.0)
    s.fmu.enterInitializationMode()
    with pytest.raises(FMICallException):
        s.fmu.exitInitializationMode()
    (msg,) = s.errors()
    assert "hoist.peakTorque = 10 is below hoist.ratedTorque = 18" in msg
    assert "hoist.peakTorque in [18, 1000000]" in msg
    s.free()
