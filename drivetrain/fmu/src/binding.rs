//! Where each variable of the model description lives in the model: the one hand-written map
//! from the generated [`Var`] to the fields of [`Parameters`](crane_drive_train::Parameters)
//! and [`Inputs`](crane_drive_train::Inputs) and to the model's outputs. Both matches are
//! exhaustive, so a variable added to the model description without a home here does not
//! compile; names, value references, types, start values and ranges are never repeated here
//! (the shell checks type, causality, phase, finiteness and range before a set reaches it).

use crane_drive_train::Axis;
use fmi2::shell::{not_settable, Info, Model, Value, Variable};

use crate::table::{self, Var};

// This model provides no FMU states (no Model::save): the model description must not claim them.
const _: () = assert!(
    !table::INFO.fmu_states,
    "canGetAndSetFMUstate must be false: this model implements no Model::save and Model::restore"
);

/// The FMU's model: the drive trains seen through the model description's variables.
#[derive(Clone, Debug)]
pub struct DriveTrain {
    pub model: crane_drive_train::DriveTrain,
}

/// The Real value the shell has checked `value` to be.
fn real(v: &Variable, value: Value) -> Result<f64, String> {
    match value {
        Value::Real(x) => Ok(x),
        other => Err(format!(
            "{} is a variable of type {}, not {}",
            v.name,
            v.kind.name(),
            other.kind().name()
        )),
    }
}

impl Model for DriveTrain {
    const INFO: Info = table::INFO;
    type Snapshot = ();

    fn new() -> Self {
        Self {
            model: crane_drive_train::DriveTrain::new(),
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
        let d = &mut self.model;
        let (p, i) = (&mut d.parameters, &mut d.inputs);
        let x = || real(v, value);
        match Var::of(v) {
            Var::DrivetrainDt => p.dt = x()?,
            Var::TrolleyRatedTorque => p.trolley.rated_torque = x()?,
            Var::TrolleyPeakTorque => p.trolley.peak_torque = x()?,
            Var::TrolleyBaseSpeed => p.trolley.base_speed = x()?,
            Var::TrolleyMaxSpeed => p.trolley.max_speed = x()?,
            Var::TrolleyRotorInertia => p.trolley.rotor_inertia = x()?,
            Var::TrolleyGearInertia => p.trolley.gear_inertia = x()?,
            Var::TrolleyGearRatio => p.trolley.gear_ratio = x()?,
            Var::TrolleyEfficiencyMotoring => p.trolley.efficiency_motoring = x()?,
            Var::TrolleyEfficiencyRegenerating => p.trolley.efficiency_regenerating = x()?,
            Var::TrolleyRadius => p.trolley.radius = x()?,
            Var::TrolleyThermalTimeConstant => p.trolley.thermal_time_constant = x()?,
            Var::TrolleyBrakeForce => p.trolley.brake_force = x()?,
            Var::TrolleyTorqueDemand => i.trolley.torque_demand = x()?,
            Var::TrolleySpeed => i.trolley.speed = x()?,
            Var::TrolleyBrake => i.trolley.brake = x()?,
            Var::GantryRatedTorque => p.gantry.rated_torque = x()?,
            Var::GantryPeakTorque => p.gantry.peak_torque = x()?,
            Var::GantryBaseSpeed => p.gantry.base_speed = x()?,
            Var::GantryMaxSpeed => p.gantry.max_speed = x()?,
            Var::GantryRotorInertia => p.gantry.rotor_inertia = x()?,
            Var::GantryGearInertia => p.gantry.gear_inertia = x()?,
            Var::GantryGearRatio => p.gantry.gear_ratio = x()?,
            Var::GantryEfficiencyMotoring => p.gantry.efficiency_motoring = x()?,
            Var::GantryEfficiencyRegenerating => p.gantry.efficiency_regenerating = x()?,
            Var::GantryRadius => p.gantry.radius = x()?,
            Var::GantryThermalTimeConstant => p.gantry.thermal_time_constant = x()?,
            Var::GantryBrakeForce => p.gantry.brake_force = x()?,
            Var::GantryTorqueDemand => i.gantry.torque_demand = x()?,
            Var::GantrySpeed => i.gantry.speed = x()?,
            Var::GantryBrake => i.gantry.brake = x()?,
            Var::HoistRatedTorque => p.hoist.rated_torque = x()?,
            Var::HoistPeakTorque => p.hoist.peak_torque = x()?,
            Var::HoistBaseSpeed => p.hoist.base_speed = x()?,
            Var::HoistMaxSpeed => p.hoist.max_speed = x()?,
            Var::HoistRotorInertia => p.hoist.rotor_inertia = x()?,
            Var::HoistGearInertia => p.hoist.gear_inertia = x()?,
            Var::HoistGearRatio => p.hoist.gear_ratio = x()?,
            Var::HoistEfficiencyMotoring => p.hoist.efficiency_motoring = x()?,
            Var::HoistEfficiencyRegenerating => p.hoist.efficiency_regenerating = x()?,
            Var::HoistRadius => p.hoist.radius = x()?,
            Var::HoistThermalTimeConstant => p.hoist.thermal_time_constant = x()?,
            Var::HoistBrakeForce => p.hoist.brake_force = x()?,
            Var::HoistTorqueDemand => i.hoist.torque_demand = x()?,
            Var::HoistSpeed => i.hoist.speed = x()?,
            Var::HoistBrake => i.hoist.brake = x()?,
            Var::EmergencyStop => match value {
                Value::Boolean(on) => i.emergency_stop = on,
                other => {
                    return Err(format!(
                        "{} is a Boolean, not {}",
                        v.name,
                        other.kind().name()
                    ))
                }
            },
            // Calculated parameters and outputs: the shell refuses them before they get here.
            Var::TrolleyReflectedMass
            | Var::TrolleyRatedForce
            | Var::TrolleyForce
            | Var::TrolleyMotorSpeed
            | Var::TrolleyMotorTorque
            | Var::TrolleyTorqueLimit
            | Var::TrolleyElectricalPower
            | Var::TrolleyMechanicalPower
            | Var::TrolleyEnergyDrawn
            | Var::TrolleyEnergyRegenerated
            | Var::TrolleyWork
            | Var::TrolleyThermalState
            | Var::TrolleyTorqueLimited
            | Var::GantryReflectedMass
            | Var::GantryRatedForce
            | Var::GantryForce
            | Var::GantryMotorSpeed
            | Var::GantryMotorTorque
            | Var::GantryTorqueLimit
            | Var::GantryElectricalPower
            | Var::GantryMechanicalPower
            | Var::GantryEnergyDrawn
            | Var::GantryEnergyRegenerated
            | Var::GantryWork
            | Var::GantryThermalState
            | Var::GantryTorqueLimited
            | Var::HoistReflectedMass
            | Var::HoistRatedForce
            | Var::HoistForce
            | Var::HoistMotorSpeed
            | Var::HoistMotorTorque
            | Var::HoistTorqueLimit
            | Var::HoistElectricalPower
            | Var::HoistMechanicalPower
            | Var::HoistEnergyDrawn
            | Var::HoistEnergyRegenerated
            | Var::HoistWork
            | Var::HoistThermalState
            | Var::HoistTorqueLimited
            | Var::EnergyDrawn
            | Var::EnergyRegenerated => return Err(not_settable(v)),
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

impl DriveTrain {
    /// The current value of `v`.
    fn value(&self, v: &Variable) -> Value {
        use Axis::{Gantry, Hoist, Trolley};
        use Value::{Boolean as B, Real as R};
        let d = &self.model;
        let (p, i) = (&d.parameters, &d.inputs);
        let out = |axis| d.axis_outputs(axis);
        match Var::of(v) {
            Var::DrivetrainDt => R(p.dt),
            Var::TrolleyRatedTorque => R(p.trolley.rated_torque),
            Var::TrolleyPeakTorque => R(p.trolley.peak_torque),
            Var::TrolleyBaseSpeed => R(p.trolley.base_speed),
            Var::TrolleyMaxSpeed => R(p.trolley.max_speed),
            Var::TrolleyRotorInertia => R(p.trolley.rotor_inertia),
            Var::TrolleyGearInertia => R(p.trolley.gear_inertia),
            Var::TrolleyGearRatio => R(p.trolley.gear_ratio),
            Var::TrolleyEfficiencyMotoring => R(p.trolley.efficiency_motoring),
            Var::TrolleyEfficiencyRegenerating => R(p.trolley.efficiency_regenerating),
            Var::TrolleyRadius => R(p.trolley.radius),
            Var::TrolleyThermalTimeConstant => R(p.trolley.thermal_time_constant),
            Var::TrolleyBrakeForce => R(p.trolley.brake_force),
            Var::TrolleyReflectedMass => R(p.trolley.reflected_mass()),
            Var::TrolleyRatedForce => R(p.trolley.rated_force()),
            Var::TrolleyTorqueDemand => R(i.trolley.torque_demand),
            Var::TrolleySpeed => R(i.trolley.speed),
            Var::TrolleyBrake => R(i.trolley.brake),
            Var::TrolleyForce => R(out(Trolley).force),
            Var::TrolleyMotorSpeed => R(out(Trolley).motor_speed),
            Var::TrolleyMotorTorque => R(out(Trolley).motor_torque),
            Var::TrolleyTorqueLimit => R(out(Trolley).torque_limit),
            Var::TrolleyElectricalPower => R(out(Trolley).electrical_power),
            Var::TrolleyMechanicalPower => R(out(Trolley).mechanical_power),
            Var::TrolleyEnergyDrawn => R(out(Trolley).energy_drawn),
            Var::TrolleyEnergyRegenerated => R(out(Trolley).energy_regenerated),
            Var::TrolleyWork => R(out(Trolley).work),
            Var::TrolleyThermalState => R(out(Trolley).thermal_state),
            Var::TrolleyTorqueLimited => B(out(Trolley).torque_limited),
            Var::GantryRatedTorque => R(p.gantry.rated_torque),
            Var::GantryPeakTorque => R(p.gantry.peak_torque),
            Var::GantryBaseSpeed => R(p.gantry.base_speed),
            Var::GantryMaxSpeed => R(p.gantry.max_speed),
            Var::GantryRotorInertia => R(p.gantry.rotor_inertia),
            Var::GantryGearInertia => R(p.gantry.gear_inertia),
            Var::GantryGearRatio => R(p.gantry.gear_ratio),
            Var::GantryEfficiencyMotoring => R(p.gantry.efficiency_motoring),
            Var::GantryEfficiencyRegenerating => R(p.gantry.efficiency_regenerating),
            Var::GantryRadius => R(p.gantry.radius),
            Var::GantryThermalTimeConstant => R(p.gantry.thermal_time_constant),
            Var::GantryBrakeForce => R(p.gantry.brake_force),
            Var::GantryReflectedMass => R(p.gantry.reflected_mass()),
            Var::GantryRatedForce => R(p.gantry.rated_force()),
            Var::GantryTorqueDemand => R(i.gantry.torque_demand),
            Var::GantrySpeed => R(i.gantry.speed),
            Var::GantryBrake => R(i.gantry.brake),
            Var::GantryForce => R(out(Gantry).force),
            Var::GantryMotorSpeed => R(out(Gantry).motor_speed),
            Var::GantryMotorTorque => R(out(Gantry).motor_torque),
            Var::GantryTorqueLimit => R(out(Gantry).torque_limit),
            Var::GantryElectricalPower => R(out(Gantry).electrical_power),
            Var::GantryMechanicalPower => R(out(Gantry).mechanical_power),
            Var::GantryEnergyDrawn => R(out(Gantry).energy_drawn),
            Var::GantryEnergyRegenerated => R(out(Gantry).energy_regenerated),
            Var::GantryWork => R(out(Gantry).work),
            Var::GantryThermalState => R(out(Gantry).thermal_state),
            Var::GantryTorqueLimited => B(out(Gantry).torque_limited),
            Var::HoistRatedTorque => R(p.hoist.rated_torque),
            Var::HoistPeakTorque => R(p.hoist.peak_torque),
            Var::HoistBaseSpeed => R(p.hoist.base_speed),
            Var::HoistMaxSpeed => R(p.hoist.max_speed),
            Var::HoistRotorInertia => R(p.hoist.rotor_inertia),
            Var::HoistGearInertia => R(p.hoist.gear_inertia),
            Var::HoistGearRatio => R(p.hoist.gear_ratio),
            Var::HoistEfficiencyMotoring => R(p.hoist.efficiency_motoring),
            Var::HoistEfficiencyRegenerating => R(p.hoist.efficiency_regenerating),
            Var::HoistRadius => R(p.hoist.radius),
            Var::HoistThermalTimeConstant => R(p.hoist.thermal_time_constant),
            Var::HoistBrakeForce => R(p.hoist.brake_force),
            Var::HoistReflectedMass => R(p.hoist.reflected_mass()),
            Var::HoistRatedForce => R(p.hoist.rated_force()),
            Var::HoistTorqueDemand => R(i.hoist.torque_demand),
            Var::HoistSpeed => R(i.hoist.speed),
            Var::HoistBrake => R(i.hoist.brake),
            Var::HoistForce => R(out(Hoist).force),
            Var::HoistMotorSpeed => R(out(Hoist).motor_speed),
            Var::HoistMotorTorque => R(out(Hoist).motor_torque),
            Var::HoistTorqueLimit => R(out(Hoist).torque_limit),
            Var::HoistElectricalPower => R(out(Hoist).electrical_power),
            Var::HoistMechanicalPower => R(out(Hoist).mechanical_power),
            Var::HoistEnergyDrawn => R(out(Hoist).energy_drawn),
            Var::HoistEnergyRegenerated => R(out(Hoist).energy_regenerated),
            Var::HoistWork => R(out(Hoist).work),
            Var::HoistThermalState => R(out(Hoist).thermal_state),
            Var::HoistTorqueLimited => B(out(Hoist).torque_limited),
            Var::EnergyDrawn => R(d.energy_drawn()),
            Var::EnergyRegenerated => R(d.energy_regenerated()),
            Var::EmergencyStop => B(i.emergency_stop),
        }
    }
}

#[cfg(test)]
mod tests;
