//! Where each model variable lives in the model's structs: the one hand-written map from the
//! generated [`Var`] to [`CraneParameters`], [`CraneInputs`], [`CraneOutputs`] and
//! [`CalculatedParameters`]. The match is exhaustive, so a variable added to the model
//! description without a home here does not compile; names, value references and start
//! values are never repeated here.

use crate::model::parameters::{HoistMode, MotionMode, PayloadModel};
use crate::model::{CalculatedParameters, Crane, CraneInputs, CraneOutputs, CraneParameters};

use super::table::{Kind, Var, Variable};

/// A value of one of the FMI base types (the shared shell's).
pub use fmi2::shell::Value;

/// A mutable view of one parameter field.
pub enum Slot<'a> {
    Real(&'a mut f64),
    Count(&'a mut usize),
    Boolean(&'a mut bool),
    Motion(&'a mut MotionMode),
    Payload(&'a mut PayloadModel),
    Hoist(&'a mut HoistMode),
}

/// Where a variable's value comes from.
pub enum Binding {
    Parameter(for<'a> fn(&'a mut CraneParameters) -> Slot<'a>),
    Calculated(fn(&CalculatedParameters) -> Value),
    Input(for<'a> fn(&'a mut CraneInputs) -> Slot<'a>),
    Output(fn(&CraneOutputs) -> Value),
    /// An element of a frame-station array (`frame.ux[k]`, ...): read from the model at
    /// station k - 1 when asked, so that the step computes none of them.
    Station(fn(&Crane, usize) -> f64),
}

/// The home of variable `v` in the model's structs.
pub fn binding(v: Var) -> Binding {
    use Binding::{Calculated as C, Input as I, Output as O, Parameter as P, Station as S};
    use Slot::{Boolean as B, Count as N, Real as R};
    use Value::{Boolean as OB, Integer as OI, Real as OR};
    match v {
        Var::FrameL => P(|p| R(&mut p.portal.span)),
        Var::FrameH => P(|p| R(&mut p.portal.height)),
        Var::FrameNTop => P(|p| N(&mut p.portal.top_elements)),
        Var::FrameNLeg => P(|p| N(&mut p.portal.leg_elements)),
        Var::MaterialE => P(|p| R(&mut p.portal.material.youngs_modulus)),
        Var::MaterialRho => P(|p| R(&mut p.portal.material.density)),
        Var::MaterialNu => P(|p| R(&mut p.portal.material.poisson_ratio)),
        Var::TopBeamA => P(|p| R(&mut p.portal.top_beam.area)),
        Var::TopBeamIvertical => P(|p| R(&mut p.portal.top_beam.inertia_in_plane)),
        Var::TopBeamIlateral => P(|p| R(&mut p.portal.top_beam.inertia_out_of_plane)),
        Var::TopBeamJ => P(|p| R(&mut p.portal.top_beam.torsion_constant)),
        Var::TopBeamH => P(|p| R(&mut p.portal.top_beam.depth)),
        Var::TopBeamB => P(|p| R(&mut p.portal.top_beam.width)),
        Var::LegsA => P(|p| R(&mut p.portal.legs.area)),
        Var::LegsIinPlane => P(|p| R(&mut p.portal.legs.inertia_in_plane)),
        Var::LegsIoutOfPlane => P(|p| R(&mut p.portal.legs.inertia_out_of_plane)),
        Var::LegsJ => P(|p| R(&mut p.portal.legs.torsion_constant)),
        Var::LegsH => P(|p| R(&mut p.portal.legs.depth)),
        Var::LegsB => P(|p| R(&mut p.portal.legs.width)),
        Var::TrolleyDriveMass => P(|p| R(&mut p.trolley_drive_mass)),
        Var::GantryDriveMass => P(|p| R(&mut p.gantry_drive_mass)),
        Var::DampingRatio => P(|p| R(&mut p.damping.ratio)),
        Var::DampingMode1 => P(|p| N(&mut p.damping.modes[0])),
        Var::DampingMode2 => P(|p| N(&mut p.damping.modes[1])),
        Var::DampingByFrequency => P(|p| B(&mut p.damping.by_frequency)),
        Var::DampingFreq1 => P(|p| R(&mut p.damping.frequencies[0])),
        Var::DampingFreq2 => P(|p| R(&mut p.damping.frequencies[1])),
        Var::G => P(|p| R(&mut p.gravity)),
        Var::TrolleyMass => P(|p| R(&mut p.trolley_mass)),
        Var::TrolleyMode => P(|p| Slot::Motion(&mut p.trolley.mode)),
        Var::TrolleyS0 => P(|p| R(&mut p.trolley.start)),
        Var::TrolleyS1 => P(|p| R(&mut p.trolley.end)),
        Var::TrolleyVmax => P(|p| R(&mut p.trolley.max_speed)),
        Var::TrolleyAccel => P(|p| R(&mut p.trolley.acceleration)),
        Var::TrolleyDecel => P(|p| R(&mut p.trolley.deceleration)),
        Var::TrolleyTStart => P(|p| R(&mut p.trolley.start_time)),
        Var::TrolleyBrakeDecel => P(|p| R(&mut p.trolley.brake_deceleration)),
        Var::GantryMode => P(|p| Slot::Motion(&mut p.gantry.mode)),
        Var::GantryY0 => P(|p| R(&mut p.gantry.start)),
        Var::GantryY1 => P(|p| R(&mut p.gantry.end)),
        Var::GantryVmax => P(|p| R(&mut p.gantry.max_speed)),
        Var::GantryAccel => P(|p| R(&mut p.gantry.acceleration)),
        Var::GantryDecel => P(|p| R(&mut p.gantry.deceleration)),
        Var::GantryTStart => P(|p| R(&mut p.gantry.start_time)),
        Var::GantryBrakeDecel => P(|p| R(&mut p.gantry.brake_deceleration)),
        Var::GantryYMin => P(|p| R(&mut p.gantry_rails[0])),
        Var::GantryYMax => P(|p| R(&mut p.gantry_rails[1])),
        Var::PayloadMass => P(|p| R(&mut p.payload.mass)),
        Var::PayloadModel => P(|p| Slot::Payload(&mut p.payload.model)),
        Var::PayloadTheta0X => P(|p| R(&mut p.payload.initial_angle[0])),
        Var::PayloadTheta0Y => P(|p| R(&mut p.payload.initial_angle[1])),
        Var::PayloadOmega0X => P(|p| R(&mut p.payload.initial_rate[0])),
        Var::PayloadOmega0Y => P(|p| R(&mut p.payload.initial_rate[1])),
        Var::HookMass => P(|p| R(&mut p.hook_mass)),
        Var::GroundZ => P(|p| R(&mut p.ground.z)),
        Var::GroundStiffness => P(|p| R(&mut p.ground.stiffness)),
        Var::GroundDampingRatio => P(|p| R(&mut p.ground.damping_ratio)),
        Var::HoistMode => P(|p| Slot::Hoist(&mut p.hoist.mode)),
        Var::HoistLength0 => P(|p| R(&mut p.hoist.length0)),
        Var::HoistRate0 => P(|p| R(&mut p.hoist.rate0)),
        Var::HoistMinLength => P(|p| R(&mut p.hoist.min_length)),
        Var::HoistMaxLength => P(|p| R(&mut p.hoist.max_length)),
        Var::HoistBrakeDecel => P(|p| R(&mut p.hoist.brake_deceleration)),
        Var::BufferTrolleyStroke => P(|p| R(&mut p.buffers.trolley_stroke)),
        Var::BufferTrolleyStiffness => P(|p| R(&mut p.buffers.trolley_stiffness)),
        Var::BufferGantryStroke => P(|p| R(&mut p.buffers.gantry_stroke)),
        Var::BufferGantryStiffness => P(|p| R(&mut p.buffers.gantry_stiffness)),
        Var::BufferHoistStroke => P(|p| R(&mut p.buffers.hoist_stroke)),
        Var::BufferHoistStiffness => P(|p| R(&mut p.buffers.hoist_stiffness)),
        Var::BufferDampingRatio => P(|p| R(&mut p.buffers.damping_ratio)),
        Var::WindPayloadArea => P(|p| R(&mut p.wind.payload_area)),
        Var::WindPayloadCd => P(|p| R(&mut p.wind.payload_cd)),
        Var::WindAirDensity => P(|p| R(&mut p.wind.air_density)),
        Var::WindMemberWidth => P(|p| R(&mut p.wind.member_width)),
        Var::WindMemberCd => P(|p| R(&mut p.wind.member_cd)),
        Var::HoistDriveMass => P(|p| R(&mut p.hoist.drive_mass)),
        Var::OptionsPlanar => P(|p| B(&mut p.portal.planar)),
        Var::OptionsConvectiveTerms => P(|p| B(&mut p.options.convective_terms)),
        Var::OptionsSmoothContact => P(|p| B(&mut p.options.smooth_contact)),
        Var::OptionsGantryInertia => P(|p| B(&mut p.options.gantry_inertia)),
        Var::OptionsSelfWeight => P(|p| B(&mut p.options.self_weight)),
        Var::OptionsInitialEquilibrium => P(|p| B(&mut p.options.initial_equilibrium)),
        Var::SolverDt => P(|p| R(&mut p.solver.dt)),
        Var::SolverMaxIterations => P(|p| N(&mut p.solver.max_iterations)),
        Var::SolverTolerance => P(|p| R(&mut p.solver.tolerance)),
        Var::SolverRhoInf => P(|p| R(&mut p.solver.rho_inf)),
        Var::SolverPeriodCorrection => P(|p| B(&mut p.solver.period_correction)),
        Var::FrameNDof => C(|c| OI(i32::try_from(c.n_dof).unwrap_or(i32::MAX))),
        Var::FrameF1 => C(|c| OR(c.f1)),
        Var::FrameF2 => C(|c| OR(c.f2)),
        Var::DampingAlphaM => C(|c| OR(c.alpha_m)),
        Var::DampingBetaK => C(|c| OR(c.beta_k)),
        Var::StaticMidspanZ => C(|c| OR(c.static_midspan_z)),
        Var::TrolleyAccelerationIn => I(|i| R(&mut i.trolley_acceleration)),
        Var::GantryAccelerationIn => I(|i| R(&mut i.gantry_acceleration)),
        Var::HoistAccelerationIn => I(|i| R(&mut i.hoist_acceleration)),
        Var::HoistForceIn => I(|i| R(&mut i.hoist_force)),
        Var::TrolleyForceIn => I(|i| R(&mut i.trolley_force)),
        Var::GantryForceIn => I(|i| R(&mut i.gantry_force)),
        Var::EmergencyStop => I(|i| B(&mut i.emergency_stop)),
        Var::WindSpeed => I(|i| R(&mut i.wind_speed)),
        Var::WindDirection => I(|i| R(&mut i.wind_direction)),
        Var::PayloadAttached => I(|i| B(&mut i.payload_attached)),
        Var::MidspanX => O(|o| OR(o.midspan_x)),
        Var::MidspanY => O(|o| OR(o.midspan_y)),
        Var::MidspanZ => O(|o| OR(o.midspan_z)),
        Var::MidspanMoment => O(|o| OR(o.midspan_moment)),
        Var::MidspanLateralMoment => O(|o| OR(o.midspan_lateral_moment)),
        Var::MidspanAxialForce => O(|o| OR(o.midspan_axial_force)),
        Var::MidspanStress => O(|o| OR(o.midspan_stress)),
        Var::TrolleyS => O(|o| OR(o.trolley_s)),
        Var::TrolleyV => O(|o| OR(o.trolley_v)),
        Var::TrolleyA => O(|o| OR(o.trolley_a)),
        Var::GantryY => O(|o| OR(o.gantry_y)),
        Var::GantryV => O(|o| OR(o.gantry_v)),
        Var::GantryA => O(|o| OR(o.gantry_a)),
        Var::HoistLength => O(|o| OR(o.hoist_length)),
        Var::HoistRate => O(|o| OR(o.hoist_rate)),
        Var::HoistAcceleration => O(|o| OR(o.hoist_acceleration)),
        Var::HoistLiftSpeed => O(|o| OR(-o.hoist_rate)),
        Var::PayloadThetaX => O(|o| OR(o.payload_theta_x)),
        Var::PayloadThetaY => O(|o| OR(o.payload_theta_y)),
        Var::PayloadX => O(|o| OR(o.payload_x)),
        Var::PayloadY => O(|o| OR(o.payload_y)),
        Var::PayloadZ => O(|o| OR(o.payload_z)),
        Var::CableTension => O(|o| OR(o.cable_tension)),
        Var::ContactFx => O(|o| OR(o.contact_fx)),
        Var::ContactFy => O(|o| OR(o.contact_fy)),
        Var::ContactFz => O(|o| OR(o.contact_fz)),
        Var::DriveTrolleyForce => O(|o| OR(o.drive_trolley_force)),
        Var::DriveGantryForce => O(|o| OR(o.drive_gantry_force)),
        Var::DriveHoistForce => O(|o| OR(o.drive_hoist_force)),
        Var::TrolleyBufferForce => O(|o| OR(o.trolley_buffer_force)),
        Var::GantryBufferForce => O(|o| OR(o.gantry_buffer_force)),
        Var::HoistBufferForce => O(|o| OR(o.hoist_buffer_force)),
        Var::WindWork => O(|o| OR(o.wind_work)),
        Var::EnergyReleased => O(|o| OR(o.energy_released)),
        Var::PayloadGroundForce => O(|o| OR(o.payload_ground_force)),
        Var::BaseRx => O(|o| OR(o.base_rx)),
        Var::BaseRy => O(|o| OR(o.base_ry)),
        Var::BaseRz => O(|o| OR(o.base_rz)),
        Var::MaxMidspanZ => O(|o| OR(o.max_midspan_z)),
        Var::MaxSwing => O(|o| OR(o.max_swing)),
        Var::MaxTension => O(|o| OR(o.max_tension)),
        Var::MaxStress => O(|o| OR(o.max_stress)),
        Var::TrolleyPower => O(|o| OR(o.trolley_power)),
        Var::GantryPower => O(|o| OR(o.gantry_power)),
        Var::HoistPower => O(|o| OR(o.hoist_power)),
        Var::TrolleyWork => O(|o| OR(o.trolley_work)),
        Var::GantryWork => O(|o| OR(o.gantry_work)),
        Var::HoistWork => O(|o| OR(o.hoist_work)),
        Var::EnergyKinetic => O(|o| OR(o.energy_kinetic)),
        Var::EnergyStrain => O(|o| OR(o.energy_strain)),
        Var::EnergyPotential => O(|o| OR(o.energy_potential)),
        Var::EnergyDissipated => O(|o| OR(o.energy_dissipated)),
        Var::FlagSlackCable => O(|o| OB(o.flag_slack_cable)),
        Var::FlagEndStop => O(|o| OB(o.flag_end_stop)),
        Var::FlagNotConverged => O(|o| OB(o.flag_not_converged)),
        Var::FlagMinLength => O(|o| OB(o.flag_min_length)),
        Var::FlagMaxLength => O(|o| OB(o.flag_max_length)),
        Var::FlagCoarseStep => O(|o| OB(o.flag_coarse_step)),
        Var::FrameX0 => S(|c, k| c.station_position(k)[0]),
        Var::FrameZ0 => S(|c, k| c.station_position(k)[2]),
        Var::FrameUx => S(|c, k| c.station_displacement(k)[0]),
        Var::FrameUy => S(|c, k| c.station_displacement(k)[1]),
        Var::FrameUz => S(|c, k| c.station_displacement(k)[2]),
    }
}

/// The value of an output or calculated parameter `v` of a built model (None for parameters
/// and inputs, which live in the instance until the model is built).
pub fn model_value(crane: &Crane, v: &Variable) -> Option<Value> {
    match binding(Var::of(v)) {
        Binding::Calculated(f) => Some(f(crane.calculated())),
        Binding::Output(f) => Some(f(crane.outputs())),
        Binding::Station(f) => Some(Value::Real(f(crane, Var::element(v) - 1))),
        Binding::Parameter(_) | Binding::Input(_) => None,
    }
}

impl Slot<'_> {
    /// The current value of the field as its FMI type.
    pub fn value(&self) -> Value {
        match self {
            Slot::Real(x) => Value::Real(**x),
            Slot::Count(n) => Value::Integer(i32::try_from(**n).unwrap_or(i32::MAX)),
            Slot::Boolean(b) => Value::Boolean(**b),
            Slot::Motion(m) => Value::Integer(**m as i32),
            Slot::Payload(m) => Value::Integer(**m as i32),
            Slot::Hoist(m) => Value::Integer(**m as i32),
        }
    }

    /// The FMI type the field is exposed as.
    pub fn var_type(&self) -> Kind {
        self.value().kind()
    }

    /// Stores `value`; a value the field cannot hold (a negative count, an unknown mode code)
    /// is refused with a message naming the variable and what is allowed.
    pub fn store(self, name: &str, value: Value) -> Result<(), String> {
        match (self, value) {
            (Slot::Real(x), Value::Real(v)) => *x = v,
            (Slot::Boolean(b), Value::Boolean(v)) => *b = v,
            (Slot::Count(n), Value::Integer(v)) => {
                *n = usize::try_from(v)
                    .map_err(|_| format!("{name} = {v} is invalid: expected an integer >= 0"))?
            }
            (Slot::Motion(m), Value::Integer(v)) => {
                *m = MotionMode::from_code(name, v).map_err(|e| e.to_string())?
            }
            (Slot::Payload(m), Value::Integer(v)) => {
                *m = PayloadModel::from_code(v).map_err(|e| e.to_string())?
            }
            (Slot::Hoist(m), Value::Integer(v)) => {
                *m = HoistMode::from_code(v).map_err(|e| e.to_string())?
            }
            (slot, value) => {
                return Err(format!(
                    "{name} is a {}, not a {}",
                    slot.var_type().name(),
                    value_type(value).name()
                ))
            }
        }
        Ok(())
    }
}

/// The FMI type of a value.
pub fn value_type(value: Value) -> Kind {
    value.kind()
}

/// Reads parameter `var` from `params`, or `None` if `var` is not a parameter.
pub fn parameter_value(params: &CraneParameters, var: &Variable) -> Option<Value> {
    match binding(Var::of(var)) {
        Binding::Parameter(slot) => {
            let mut copy = *params;
            let value = slot(&mut copy).value();
            Some(value)
        }
        _ => None,
    }
}

#[cfg(test)]
mod tests {
    use super::super::table::{Causality, VARIABLES};
    use super::*;

    #[test]
    fn every_binding_matches_the_declared_causality_and_type() {
        let mut p = CraneParameters::default();
        let c = CalculatedParameters::default();
        let o = CraneOutputs::default();
        let mut i = CraneInputs::default();
        for v in &VARIABLES {
            let (causality, ty) = match binding(Var::of(v)) {
                Binding::Parameter(f) => (Causality::Parameter, f(&mut p).var_type()),
                Binding::Calculated(f) => (Causality::CalculatedParameter, value_type(f(&c))),
                Binding::Input(f) => (Causality::Input, f(&mut i).var_type()),
                Binding::Output(f) => (Causality::Output, value_type(f(&o))),
                // Station arrays: undeformed positions are calculated, displacements outputs.
                Binding::Station(_) => match Var::of(v) {
                    Var::FrameX0 | Var::FrameZ0 => (Causality::CalculatedParameter, Kind::Real),
                    _ => (Causality::Output, Kind::Real),
                },
            };
            assert_eq!(causality, v.causality, "{}", v.name);
            assert_eq!(ty, v.kind, "{}", v.name);
        }
    }

    #[test]
    fn start_values_in_the_model_description_equal_the_rust_defaults() {
        let params = CraneParameters::default();
        let inputs = CraneInputs::default();
        let mut checked = 0;
        for v in &VARIABLES {
            let actual = match binding(Var::of(v)) {
                Binding::Parameter(_) => parameter_value(&params, v).unwrap(),
                Binding::Input(f) => f(&mut inputs.clone()).value(),
                _ => {
                    assert!(v.start.is_none(), "{} has a start but is computed", v.name);
                    continue;
                }
            };
            let start = v.start.unwrap_or_else(|| panic!("{} has no start", v.name));
            let expected = Value::of(v.kind, start);
            match (actual, expected) {
                (Value::Real(a), Value::Real(e)) => {
                    assert_eq!(a.to_bits(), e.to_bits(), "{}: Rust {a}, XML {e}", v.name)
                }
                (a, e) => assert_eq!(a, e, "{}", v.name),
            }
            checked += 1;
        }
        assert_eq!(checked, 97, "every parameter and input");
    }

    #[test]
    fn every_parameter_field_is_bound_to_exactly_one_variable() {
        // Setting each parameter to a distinct value must change a distinct field: two
        // variables bound to one field would make a later set overwrite an earlier one.
        let mut p = CraneParameters::default();
        let params: Vec<_> = VARIABLES
            .iter()
            .filter(|v| v.causality == Causality::Parameter)
            .collect();
        for (k, v) in params.iter().enumerate() {
            if let Binding::Parameter(f) = binding(Var::of(v)) {
                let value = match v.kind {
                    Kind::Real => Value::Real(1000.0 + k as f64),
                    Kind::Integer => Value::Integer(match f(&mut p.clone()) {
                        Slot::Count(_) => 1000 + k as i32,
                        _ => 0,
                    }),
                    Kind::Boolean => Value::Boolean(true),
                };
                f(&mut p).store(v.name, value).unwrap();
            }
        }
        for (k, v) in params.iter().enumerate() {
            match (v.kind, parameter_value(&p, v).unwrap()) {
                (Kind::Real, Value::Real(x)) => assert_eq!(x, 1000.0 + k as f64, "{}", v.name),
                (Kind::Integer, Value::Integer(n)) if n != 0 => {
                    assert_eq!(n, 1000 + k as i32, "{}", v.name)
                }
                _ => {}
            }
        }
    }
}
