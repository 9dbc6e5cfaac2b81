//! Every variable bound, at its start value, read back as set; the calculated parameters and
//! outputs are the model's.

use super::*;
use crate::table::{Kind, VARIABLES};

use fmi2_master::model_checks::{self, same, settable};

#[test]
fn every_variable_is_bound_with_its_type_and_starts_at_its_start_value() {
    let started = model_checks::every_variable_is_bound_at_its_start::<DriveTrain>(&VARIABLES);
    assert_eq!(started, 1 + 3 * (12 + 3) + 1);
    // Reals but the emergency stop.
    assert!(VARIABLES
        .iter()
        .filter(|v| settable(v))
        .all(|v| (v.kind == Kind::Real) != (v.name == "emergencyStop")));
}

#[test]
fn every_settable_variable_reads_back_what_was_set_and_only_it() {
    model_checks::every_settable_variable_reads_back_what_was_set::<DriveTrain>(&VARIABLES);
}

#[test]
fn calculated_parameters_and_outputs_cannot_be_set_and_are_the_models() {
    let mut d = DriveTrain::new();
    for v in VARIABLES.iter().filter(|v| !settable(v)) {
        let e = d.set(v, Value::of(v.kind, 0.0)).unwrap_err();
        assert!(e.contains("it cannot be set"), "{e}");
    }
    let get = |d: &DriveTrain, var: Var| d.value(var.variable()).number();
    // The calculated parameters follow the parameters they are calculated from.
    assert_eq!(get(&d, Var::TrolleyReflectedMass), 14.0625);
    assert_eq!(get(&d, Var::TrolleyRatedForce), 300.0);
    d.set(Var::HoistGearRatio.variable(), Value::Real(30.0))
        .unwrap();
    let hoist = d.model.parameters.hoist;
    assert_eq!(get(&d, Var::HoistReflectedMass), hoist.reflected_mass());
    assert_eq!(get(&d, Var::HoistRatedForce), 18.0 * 30.0 / 0.15);
    // Outputs: the gantry motoring, the hoist holding on its brake.
    d.set(Var::GantryTorqueDemand.variable(), Value::Real(10.0))
        .unwrap();
    d.set(Var::GantrySpeed.variable(), Value::Real(0.5))
        .unwrap();
    d.set(Var::HoistBrake.variable(), Value::Real(1.0)).unwrap();
    d.set(Var::HoistSpeed.variable(), Value::Real(-1e-4))
        .unwrap();
    d.initialize().unwrap();
    for _ in 0..100 {
        d.do_step(0.0, 0.01).unwrap();
    }
    let m = &d.model;
    for (axis, vars) in [
        (
            Axis::Trolley,
            [
                Var::TrolleyForce,
                Var::TrolleyMotorSpeed,
                Var::TrolleyMotorTorque,
                Var::TrolleyTorqueLimit,
                Var::TrolleyElectricalPower,
                Var::TrolleyMechanicalPower,
                Var::TrolleyEnergyDrawn,
                Var::TrolleyEnergyRegenerated,
                Var::TrolleyWork,
                Var::TrolleyThermalState,
            ],
        ),
        (
            Axis::Gantry,
            [
                Var::GantryForce,
                Var::GantryMotorSpeed,
                Var::GantryMotorTorque,
                Var::GantryTorqueLimit,
                Var::GantryElectricalPower,
                Var::GantryMechanicalPower,
                Var::GantryEnergyDrawn,
                Var::GantryEnergyRegenerated,
                Var::GantryWork,
                Var::GantryThermalState,
            ],
        ),
        (
            Axis::Hoist,
            [
                Var::HoistForce,
                Var::HoistMotorSpeed,
                Var::HoistMotorTorque,
                Var::HoistTorqueLimit,
                Var::HoistElectricalPower,
                Var::HoistMechanicalPower,
                Var::HoistEnergyDrawn,
                Var::HoistEnergyRegenerated,
                Var::HoistWork,
                Var::HoistThermalState,
            ],
        ),
    ] {
        let o = m.axis_outputs(axis);
        let expected = [
            o.force,
            o.motor_speed,
            o.motor_torque,
            o.torque_limit,
            o.electrical_power,
            o.mechanical_power,
            o.energy_drawn,
            o.energy_regenerated,
            o.work,
            o.thermal_state,
        ];
        for (var, x) in vars.into_iter().zip(expected) {
            assert!(same(d.value(var.variable()), Value::Real(x)), "{var:?}");
        }
    }
    let gantry = m.axis_outputs(Axis::Gantry);
    assert!((gantry.force - 0.9 * 10.0 * 25.0 / 0.2).abs() < 1e-9);
    assert!((gantry.energy_drawn - 10.0 * 0.5 * 125.0).abs() < 1e-6);
    // The hoist's brake: 0.1 mm below where it gripped after 1 s at 0.1 mm/s, its spring and
    // damper push up.
    let (k, c) = m.parameters.hoist.brake_gains(0.01);
    let held = k * 1e-4 + c * 1e-4;
    assert!(
        (get(&d, Var::HoistForce) - held).abs() < 1e-9 * held,
        "{held}"
    );
    assert_eq!(
        d.value(Var::GantryTorqueLimited.variable()),
        Value::Boolean(false)
    );
    assert_eq!(get(&d, Var::EnergyDrawn), m.energy_drawn());
    assert_eq!(get(&d, Var::EnergyRegenerated), 0.0);
    assert!((d.time() - 1.0).abs() < 1e-12);
}

#[test]
fn the_table_is_consistent_with_the_model_description() {
    assert_eq!(table::INFO.model_identifier, "CraneDriveTrain");
    let xml = table::INFO.model_description;
    assert!(xml.contains(&format!("guid=\"{}\"", table::INFO.guid)));
    assert!(!xml.contains("@GUID@"));
    assert_eq!(Var::ALL.len(), VARIABLES.len());
    assert_eq!(VARIABLES.len(), 88);
    for (k, v) in VARIABLES.iter().enumerate() {
        assert_eq!(v.index, k);
        assert_eq!(DriveTrain::variable(v.vr), Some(v));
        assert_eq!(Var::of(v).variable(), v);
        assert_eq!(Var::ALL[k], Var::of(v));
        assert!(xml.contains(&format!("name=\"{}\" valueReference=\"{}\"", v.name, v.vr)));
        assert_eq!(v.start.is_some(), settable(v), "{}", v.name);
    }
    assert_eq!(DriveTrain::variable(9999), None);
}
