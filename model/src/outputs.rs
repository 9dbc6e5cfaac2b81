//! What the crane model reports (docs/specification.md §8, docs/interface.md "Outputs"), and its calculated
//! parameters.

/// Values computed once from the parameters (`calculatedParameter` in the FMU).
#[derive(Clone, Copy, Debug, Default, PartialEq)]
pub struct CalculatedParameters {
    /// Free structural DOFs (`frame.nDof`).
    pub n_dof: usize,
    /// Lowest two natural frequencies of the bare frame \[Hz\] (`frame.f1`, `frame.f2`).
    pub f1: f64,
    pub f2: f64,
    /// Rayleigh coefficients (`damping.alphaM` [1/s], `damping.betaK` \[s\]).
    pub alpha_m: f64,
    pub beta_k: f64,
    /// Static mid-span deflection with trolley and payload at mid-span \[m\] (`static.midspanZ`).
    pub static_midspan_z: f64,
}

/// Drive inputs (`*.accelerationIn`, `hoist.forceIn`), used by the drives in input and force
/// modes.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct CraneInputs {
    /// Trolley acceleration along the beam [m/s^2].
    pub trolley_acceleration: f64,
    /// Gantry acceleration along the rails [m/s^2].
    pub gantry_acceleration: f64,
    /// Hoist acceleration r_dd [m/s^2].
    pub hoist_acceleration: f64,
    /// Rope pull of the hoist drive \[N\] (`hoist.forceIn`, hoist mode 2).
    pub hoist_force: f64,
    /// Drive force on the trolley along the beam \[N\] (`trolley.forceIn`, trolley mode 4).
    pub trolley_force: f64,
    /// Drive force on the gantry along the rails \[N\] (`gantry.forceIn`, gantry mode 4).
    pub gantry_force: f64,
    /// Emergency stop (`emergencyStop`): the profile- and acceleration-driven axes brake to rest.
    pub emergency_stop: bool,
    /// The wind's speed \[m/s\] and the direction it blows towards, from +X towards +Y \[rad\]
    /// (`wind.speed`, `wind.direction`).
    pub wind_speed: f64,
    pub wind_direction: f64,
    /// The load hangs on the hook (`payload.attached`); false releases it.
    pub payload_attached: bool,
}

impl Default for CraneInputs {
    /// The model description's start values.
    fn default() -> Self {
        use crate::variables::start;
        Self {
            trolley_acceleration: start::TROLLEY_ACCELERATION_IN,
            gantry_acceleration: start::GANTRY_ACCELERATION_IN,
            hoist_acceleration: start::HOIST_ACCELERATION_IN,
            hoist_force: start::HOIST_FORCE_IN,
            trolley_force: start::TROLLEY_FORCE_IN,
            gantry_force: start::GANTRY_FORCE_IN,
            emergency_stop: start::EMERGENCY_STOP,
            wind_speed: start::WIND_SPEED,
            wind_direction: start::WIND_DIRECTION,
            payload_attached: start::PAYLOAD_ATTACHED,
        }
    }
}

/// Outputs at the current time (SI units, Z up, angles in rad).
#[derive(Clone, Copy, Debug, Default, PartialEq)]
pub struct CraneOutputs {
    /// Displacement of the mid-span point C_P \[m\] (`midspan.x`, `.y`, `.z`).
    pub midspan_x: f64,
    pub midspan_y: f64,
    pub midspan_z: f64,
    /// Vertical-plane bending moment at C_P, sagging positive [N m] (`midspan.moment`).
    pub midspan_moment: f64,
    /// Lateral-plane bending moment at C_P [N m] (`midspan.lateralMoment`).
    pub midspan_lateral_moment: f64,
    /// Axial force at C_P, tension positive \[N\] (`midspan.axialForce`).
    pub midspan_axial_force: f64,
    /// Combined normal stress at C_P \[Pa\] (`midspan.stress`).
    pub midspan_stress: f64,
    /// Trolley position, speed, acceleration along the beam (`trolley.s`, `.v`, `.a`).
    pub trolley_s: f64,
    pub trolley_v: f64,
    pub trolley_a: f64,
    /// Gantry position, speed, acceleration along the rails (`gantry.y`, `.v`, `.a`).
    pub gantry_y: f64,
    pub gantry_v: f64,
    pub gantry_a: f64,
    /// Cable length, rate, acceleration (`hoist.length`, `.rate`, `.acceleration`).
    pub hoist_length: f64,
    pub hoist_rate: f64,
    pub hoist_acceleration: f64,
    /// Swing angles from the vertical \[rad\] (`payload.thetaX`, `.thetaY`).
    pub payload_theta_x: f64,
    pub payload_theta_y: f64,
    /// Payload position in the ground frame \[m\] (`payload.x`, `.y`, `.z`).
    pub payload_x: f64,
    pub payload_y: f64,
    pub payload_z: f64,
    /// Cable tension F \[N\] (`cable.tension`).
    pub cable_tension: f64,
    /// Force of trolley and cable on the beam \[N\] (`contact.fx`, `.fy`, `.fz`).
    pub contact_fx: f64,
    pub contact_fy: f64,
    pub contact_fz: f64,
    /// Forces the drives must deliver \[N\] (`drive.trolleyForce`, `.gantryForce`, `.hoistForce`).
    pub drive_trolley_force: f64,
    pub drive_gantry_force: f64,
    pub drive_hoist_force: f64,
    /// Force of the end buffers on the trolley along +X and on the gantry along +Y \[N\].
    pub trolley_buffer_force: f64,
    pub gantry_buffer_force: f64,
    /// Force of the rope-limit buffers along the rope, + paying out \[N\] (`hoist.bufferForce`).
    pub hoist_buffer_force: f64,
    /// Work of the wind on the load since t = 0 \[J\] (`wind.work`).
    pub wind_work: f64,
    /// Force of the ground on the load, upward \[N\] (`payload.groundForce`).
    pub payload_ground_force: f64,
    /// Energy the released loads took away less that the picked-up ones brought \[J\]
    /// (`energy.released`).
    pub energy_released: f64,
    /// Sum of both base reactions \[N\] (`base.Rx`, `.Ry`, `.Rz`).
    pub base_rx: f64,
    pub base_ry: f64,
    pub base_rz: f64,
    /// Running maxima since t = 0 (`max.midspanZ`, `.swing`, `.tension`, `.stress`).
    pub max_midspan_z: f64,
    pub max_swing: f64,
    pub max_tension: f64,
    pub max_stress: f64,
    /// Mechanical power each drive delivers \[W\] (`trolley.power`, `gantry.power`,
    /// `hoist.power`) and its work since t = 0 \[J\] (`trolley.work`, ...).
    pub trolley_power: f64,
    pub gantry_power: f64,
    pub hoist_power: f64,
    pub trolley_work: f64,
    pub gantry_work: f64,
    pub hoist_work: f64,
    /// The energy account in the ground frame \[J\] (`energy.kinetic`, `.strain`, `.potential`
    /// from t = 0, `.dissipated` since t = 0).
    pub energy_kinetic: f64,
    pub energy_strain: f64,
    pub energy_potential: f64,
    pub energy_dissipated: f64,
    /// Alarms (`flag.slackCable`, `.endStop`, `.notConverged`, `.minLength`, `.maxLength`, `.coarseStep`).
    pub flag_slack_cable: bool,
    pub flag_end_stop: bool,
    pub flag_not_converged: bool,
    pub flag_min_length: bool,
    pub flag_max_length: bool,
    pub flag_coarse_step: bool,
}

/// Mechanical energy of the crane in the frame of the gantry (the ground frame when the gantry
/// stands), with gravity potential measured from z = 0 (the column bases) \[J\].
#[derive(Clone, Copy, Debug, Default, PartialEq)]
pub struct MechanicalEnergy {
    /// Kinetic plus strain energy of the frame, 1/2 q_d^T M q_d + 1/2 q^T K q.
    pub structure: f64,
    /// 1/2 m_T |c_d|^2 of the trolley riding the deformed beam.
    pub trolley_kinetic: f64,
    /// 1/2 m_P |p_d|^2 of the payload, p_d = c_d + r_d e + r e_d.
    pub payload_kinetic: f64,
    /// g (m_T c_z + m_P p_z), heights above the column bases.
    pub potential: f64,
}

impl MechanicalEnergy {
    /// The sum of all parts.
    pub fn total(&self) -> f64 {
        self.structure + self.trolley_kinetic + self.payload_kinetic + self.potential
    }
}

/// Severity of a model event for the logger.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum EventLevel {
    /// Something the user should know (a drive reached an end stop, the hoist stopped).
    Info,
    /// A physical guard rail was hit (slack cable, coupling not converged).
    Warning,
}

/// A message the model raised while stepping, for the FMU's logger.
#[derive(Clone, Debug, PartialEq)]
pub struct ModelEvent {
    pub level: EventLevel,
    pub time: f64,
    pub message: String,
}
