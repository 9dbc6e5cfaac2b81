//! Where each variable of the model description lives in the model: the one hand-written map
//! from the generated [`Var`] to the fields of [`Parameters`](crane_drive_controller::Parameters)
//! and [`Inputs`](crane_drive_controller::Inputs) and to the model's outputs. Both matches are
//! exhaustive, so a variable added to the model description without a home here does not
//! compile; names, value references, types, start values and ranges are never repeated here
//! (the shell checks type, causality, phase, finiteness and range before a set reaches it).

use crane_drive_controller::{Axis, Controller};
use fmi2::shell::{not_settable, Info, Model, Value, Variable};

use crate::table::{self, Var};

// This model provides no FMU states (no Model::save): the model description must not claim them.
const _: () = assert!(
    !table::INFO.fmu_states,
    "canGetAndSetFMUstate must be false: this model implements no Model::save and Model::restore"
);

/// The FMU's model: the drive controller seen through the model description's variables.
#[derive(Clone, Debug)]
pub struct DriveController {
    pub model: Controller,
}

/// The Real value the shell has checked `value` to be.
fn real(v: &Variable, value: Value) -> Result<f64, String> {
    match value {
        Value::Real(x) => Ok(x),
        other => Err(wrong_type(v, other)),
    }
}

/// The Integer value the shell has checked `value` to be.
fn integer(v: &Variable, value: Value) -> Result<i32, String> {
    match value {
        Value::Integer(n) => Ok(n),
        other => Err(wrong_type(v, other)),
    }
}

fn wrong_type(v: &Variable, value: Value) -> String {
    format!(
        "{} is a variable of type {}, not {}",
        v.name,
        v.kind.name(),
        value.kind().name()
    )
}

impl Model for DriveController {
    const INFO: Info = table::INFO;
    type Snapshot = ();

    fn new() -> Self {
        Self {
            model: Controller::new(),
        }
    }

    fn variable(vr: u32) -> Option<&'static Variable> {
        table::variable(vr)
    }

    fn copy(&self) -> Option<Self> {
        Some(self.clone())
    }

    fn get(&mut self, v: &Variable) -> Result<Value, String> {
        Ok(self.value(v))
    }

    fn set(&mut self, v: &Variable, value: Value) -> Result<(), String> {
        let c = &mut self.model;
        let (p, i) = (&mut c.parameters, &mut c.inputs);
        let x = || real(v, value);
        match Var::of(v) {
            Var::G => p.g = x()?,
            Var::ShaperType => p.shaper_type = integer(v, value)?,
            Var::ShaperDamping => p.shaper_damping = x()?,
            Var::ShaperTracking => p.shaper_tracking = integer(v, value)? != 0,
            Var::ControllerDt => p.dt = x()?,
            Var::TrolleyDistance => p.trolley.profile.distance = x()?,
            Var::TrolleyVmax => p.trolley.profile.vmax = x()?,
            Var::TrolleyAmax => p.trolley.profile.amax = x()?,
            Var::TrolleyTStart => p.trolley.profile.t_start = x()?,
            Var::TrolleyTReturn => p.trolley.profile.t_return = x()?,
            Var::TrolleyMass => p.trolley.mass = x()?,
            Var::TrolleyKp => p.trolley.kp = x()?,
            Var::TrolleyKpos => p.trolley.kpos = x()?,
            Var::TrolleyKi => p.trolley.ki = x()?,
            Var::TrolleyTau => p.trolley.tau = x()?,
            Var::TrolleyForceMax => p.trolley.force_max = x()?,
            Var::TrolleySMeasured => i.trolley_position = x()?,
            Var::TrolleyVMeasured => i.trolley_speed = x()?,
            Var::GantryDistance => p.gantry.profile.distance = x()?,
            Var::GantryVmax => p.gantry.profile.vmax = x()?,
            Var::GantryAmax => p.gantry.profile.amax = x()?,
            Var::GantryTStart => p.gantry.profile.t_start = x()?,
            Var::GantryTReturn => p.gantry.profile.t_return = x()?,
            Var::GantryMass => p.gantry.mass = x()?,
            Var::GantryKp => p.gantry.kp = x()?,
            Var::GantryKpos => p.gantry.kpos = x()?,
            Var::GantryKi => p.gantry.ki = x()?,
            Var::GantryTau => p.gantry.tau = x()?,
            Var::GantryForceMax => p.gantry.force_max = x()?,
            Var::GantrySMeasured => i.gantry_position = x()?,
            Var::GantryVMeasured => i.gantry_speed = x()?,
            Var::HoistLength => i.hoist_length = x()?,
            Var::CableTension => i.cable_tension = x()?,
            Var::PayloadThetaX => i.theta_x = x()?,
            Var::PayloadThetaY => i.theta_y = x()?,
            Var::HoistDistance => p.hoist.profile.distance = x()?,
            Var::HoistVmax => p.hoist.profile.vmax = x()?,
            Var::HoistAmax => p.hoist.profile.amax = x()?,
            Var::HoistTStart => p.hoist.profile.t_start = x()?,
            Var::HoistTReturn => p.hoist.profile.t_return = x()?,
            Var::HoistMass => p.hoist.mass = x()?,
            Var::HoistKp => p.hoist.kp = x()?,
            Var::HoistKi => p.hoist.ki = x()?,
            Var::HoistTau => p.hoist.tau = x()?,
            Var::HoistForceMax => p.hoist.force_max = x()?,
            Var::HoistKpos => p.hoist.kpos = x()?,
            Var::HoistTauLoad => p.hoist.load_tau = x()?,
            Var::HoistVMeasured => i.hoist_rate = x()?,
            Var::HoistAMeasured => i.hoist_acceleration = x()?,
            Var::BrakeRestSpeed => p.brake.rest_speed = x()?,
            Var::BrakeDelay => p.brake.delay = x()?,
            Var::EmergencyStop => match value {
                Value::Boolean(on) => i.emergency_stop = on,
                other => return Err(wrong_type(v, other)),
            },
            // Outputs: the shell refuses them before they get here.
            Var::TrolleyAccelerationCmd
            | Var::TrolleyDriveForce
            | Var::TrolleyLoadForce
            | Var::TrolleyForceDemand
            | Var::TrolleySReference
            | Var::TrolleyVReference
            | Var::TrolleyVProfile
            | Var::TrolleyLimited
            | Var::TrolleyBrake
            | Var::GantryAccelerationCmd
            | Var::GantryDriveForce
            | Var::GantryLoadForce
            | Var::GantryForceDemand
            | Var::GantrySReference
            | Var::GantryVReference
            | Var::GantryVProfile
            | Var::GantryLimited
            | Var::GantryBrake
            | Var::ShaperPeriod
            | Var::ShaperDuration
            | Var::HoistAccelerationCmd
            | Var::HoistDriveForce
            | Var::HoistLoadForce
            | Var::HoistForceDemand
            | Var::HoistSReference
            | Var::HoistVReference
            | Var::HoistVProfile
            | Var::HoistLimited
            | Var::HoistBrake => return Err(not_settable(v)),
        }
        Ok(())
    }

    fn initialize(&mut self) -> Result<(), String> {
        self.model.initialize()
    }

    fn do_step(&mut self, _t: f64, h: f64) -> Result<(), String> {
        self.model.do_step(h)
    }

    fn time(&self) -> f64 {
        self.model.time()
    }
}

impl DriveController {
    /// The current value of `v`.
    fn value(&self, v: &Variable) -> Value {
        use Axis::{Gantry, Hoist, Trolley};
        use Value::{Boolean as B, Integer as I, Real as R};
        let c = &self.model;
        let (p, i) = (&c.parameters, &c.inputs);
        let out = |axis| c.axis_outputs(axis);
        match Var::of(v) {
            Var::G => R(p.g),
            Var::ShaperType => I(p.shaper_type),
            Var::ShaperDamping => R(p.shaper_damping),
            Var::ShaperTracking => I(i32::from(p.shaper_tracking)),
            Var::ControllerDt => R(p.dt),
            Var::TrolleyDistance => R(p.trolley.profile.distance),
            Var::TrolleyVmax => R(p.trolley.profile.vmax),
            Var::TrolleyAmax => R(p.trolley.profile.amax),
            Var::TrolleyTStart => R(p.trolley.profile.t_start),
            Var::TrolleyTReturn => R(p.trolley.profile.t_return),
            Var::TrolleyMass => R(p.trolley.mass),
            Var::TrolleyKp => R(p.trolley.kp),
            Var::TrolleyKpos => R(p.trolley.kpos),
            Var::TrolleyKi => R(p.trolley.ki),
            Var::TrolleyTau => R(p.trolley.tau),
            Var::TrolleyForceMax => R(p.trolley.force_max),
            Var::TrolleySMeasured => R(i.trolley_position),
            Var::TrolleyVMeasured => R(i.trolley_speed),
            Var::TrolleyAccelerationCmd => R(out(Trolley).acceleration_command),
            Var::TrolleyDriveForce => R(out(Trolley).drive_force),
            Var::TrolleyLoadForce => R(out(Trolley).load_force),
            Var::TrolleyForceDemand => R(out(Trolley).force_demand),
            Var::TrolleySReference => R(out(Trolley).position_reference),
            Var::TrolleyVReference => R(out(Trolley).speed_reference),
            Var::TrolleyVProfile => R(out(Trolley).speed_profile),
            Var::TrolleyLimited => B(out(Trolley).limited),
            Var::TrolleyBrake => R(out(Trolley).brake),
            Var::GantryDistance => R(p.gantry.profile.distance),
            Var::GantryVmax => R(p.gantry.profile.vmax),
            Var::GantryAmax => R(p.gantry.profile.amax),
            Var::GantryTStart => R(p.gantry.profile.t_start),
            Var::GantryTReturn => R(p.gantry.profile.t_return),
            Var::GantryMass => R(p.gantry.mass),
            Var::GantryKp => R(p.gantry.kp),
            Var::GantryKpos => R(p.gantry.kpos),
            Var::GantryKi => R(p.gantry.ki),
            Var::GantryTau => R(p.gantry.tau),
            Var::GantryForceMax => R(p.gantry.force_max),
            Var::GantrySMeasured => R(i.gantry_position),
            Var::GantryVMeasured => R(i.gantry_speed),
            Var::GantryAccelerationCmd => R(out(Gantry).acceleration_command),
            Var::GantryDriveForce => R(out(Gantry).drive_force),
            Var::GantryLoadForce => R(out(Gantry).load_force),
            Var::GantryForceDemand => R(out(Gantry).force_demand),
            Var::GantrySReference => R(out(Gantry).position_reference),
            Var::GantryVReference => R(out(Gantry).speed_reference),
            Var::GantryVProfile => R(out(Gantry).speed_profile),
            Var::GantryLimited => B(out(Gantry).limited),
            Var::GantryBrake => R(out(Gantry).brake),
            Var::HoistLength => R(i.hoist_length),
            Var::ShaperPeriod => R(c.shaper_period()),
            Var::ShaperDuration => R(c.shaper_duration()),
            Var::CableTension => R(i.cable_tension),
            Var::PayloadThetaX => R(i.theta_x),
            Var::PayloadThetaY => R(i.theta_y),
            Var::HoistDistance => R(p.hoist.profile.distance),
            Var::HoistVmax => R(p.hoist.profile.vmax),
            Var::HoistAmax => R(p.hoist.profile.amax),
            Var::HoistTStart => R(p.hoist.profile.t_start),
            Var::HoistTReturn => R(p.hoist.profile.t_return),
            Var::HoistMass => R(p.hoist.mass),
            Var::HoistKp => R(p.hoist.kp),
            Var::HoistKi => R(p.hoist.ki),
            Var::HoistTau => R(p.hoist.tau),
            Var::HoistForceMax => R(p.hoist.force_max),
            Var::HoistKpos => R(p.hoist.kpos),
            Var::HoistTauLoad => R(p.hoist.load_tau),
            Var::HoistVMeasured => R(i.hoist_rate),
            Var::HoistAMeasured => R(i.hoist_acceleration),
            Var::HoistAccelerationCmd => R(out(Hoist).acceleration_command),
            Var::HoistDriveForce => R(out(Hoist).drive_force),
            Var::HoistLoadForce => R(out(Hoist).load_force),
            Var::HoistForceDemand => R(out(Hoist).force_demand),
            Var::HoistSReference => R(out(Hoist).position_reference),
            Var::HoistVReference => R(out(Hoist).speed_reference),
            Var::HoistVProfile => R(out(Hoist).speed_profile),
            Var::HoistLimited => B(out(Hoist).limited),
            Var::HoistBrake => R(out(Hoist).brake),
            Var::BrakeRestSpeed => R(p.brake.rest_speed),
            Var::BrakeDelay => R(p.brake.delay),
            Var::EmergencyStop => B(i.emergency_stop),
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::table::{Causality, VARIABLES};

    use fmi2_master::model_checks::{self, settable};

    #[test]
    fn every_variable_is_bound_with_its_type_and_starts_at_its_start_value() {
        model_checks::every_variable_is_bound_at_its_start::<DriveController>(&VARIABLES);
    }

    #[test]
    fn every_settable_variable_reads_back_what_was_set_and_only_it() {
        model_checks::every_settable_variable_reads_back_what_was_set::<DriveController>(
            &VARIABLES,
        );
    }

    #[test]
    fn outputs_cannot_be_set_and_read_finite_before_and_after_initialization() {
        let mut c = DriveController::new();
        let outputs: Vec<_> = VARIABLES
            .iter()
            .filter(|v| v.causality == Causality::Output)
            .collect();
        for v in &outputs {
            let e = c.set(v, Value::of(v.kind, 0.0)).unwrap_err();
            assert!(e.contains("causality output"), "{e}");
        }
        let finite = |c: &DriveController| {
            for v in &outputs {
                assert!(c.value(v).number().is_finite(), "{}", v.name);
            }
        };
        finite(&c);
        c.initialize().unwrap();
        finite(&c);
        for _ in 0..300 {
            c.do_step(0.0, 0.01).unwrap();
        }
        finite(&c);
        assert!((c.time() - 3.0).abs() < 1e-12);
    }

    #[test]
    fn outputs_are_the_models() {
        // The hoist moving (the tracking shaper's clock), the trolley following its profile.
        let mut c = DriveController::new();
        c.set(Var::HoistDistance.variable(), Value::Real(1.0))
            .unwrap();
        c.set(Var::CableTension.variable(), Value::Real(3924.0))
            .unwrap();
        c.initialize().unwrap();
        c.do_step(0.0, 0.01).unwrap();
        // The hoist takes the payload's weight at the first step, reported as the rope's
        // pull (positive holding the payload).
        let weight = c.value(Var::HoistDriveForce.variable()).number();
        assert!((weight - 3924.0).abs() < 1e-9, "{weight}");
        for _ in 0..200 {
            c.do_step(0.0, 0.01).unwrap();
        }
        let m = &c.model;
        let get = |var: Var| c.value(var.variable());
        for (axis, cmd, force, reference, limited) in [
            (
                Axis::Trolley,
                Var::TrolleyAccelerationCmd,
                Var::TrolleyDriveForce,
                Var::TrolleySReference,
                Var::TrolleyLimited,
            ),
            (
                Axis::Gantry,
                Var::GantryAccelerationCmd,
                Var::GantryDriveForce,
                Var::GantrySReference,
                Var::GantryLimited,
            ),
            (
                Axis::Hoist,
                Var::HoistAccelerationCmd,
                Var::HoistDriveForce,
                Var::HoistSReference,
                Var::HoistLimited,
            ),
        ] {
            let out = m.axis_outputs(axis);
            assert_eq!(get(cmd), Value::Real(out.acceleration_command));
            assert_eq!(get(force), Value::Real(out.drive_force));
            assert_eq!(get(reference), Value::Real(out.position_reference));
            assert_eq!(get(limited), Value::Boolean(out.limited));
        }
        assert_eq!(get(Var::ShaperPeriod), Value::Real(m.shaper_period()));
        assert_eq!(get(Var::ShaperDuration), Value::Real(m.shaper_duration()));
    }

    #[test]
    fn the_table_is_consistent_with_the_model_description() {
        assert_eq!(table::INFO.model_identifier, "CraneDriveController");
        let xml = table::INFO.model_description;
        assert!(xml.contains(&format!("guid=\"{}\"", table::INFO.guid)));
        assert!(!xml.contains("@GUID@"));
        assert_eq!(Var::ALL.len(), VARIABLES.len());
        for (k, v) in VARIABLES.iter().enumerate() {
            assert_eq!(v.index, k);
            assert_eq!(DriveController::variable(v.vr), Some(v));
            assert_eq!(Var::of(v).variable(), v);
            assert_eq!(Var::ALL[k], Var::of(v));
            assert!(xml.contains(&format!("name=\"{}\" valueReference=\"{}\"", v.name, v.vr)));
            assert_eq!(v.start.is_some(), settable(v), "{}", v.name);
        }
        assert_eq!(DriveController::variable(9999), None);
    }
}
