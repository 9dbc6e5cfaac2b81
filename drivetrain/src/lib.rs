//! The drive trains of the gantry crane, free of FMI: the model of CraneDriveTrain.fmu, meant
//! to sit between CraneDriveController.fmu (a torque demand per axis) and GantryCrane.fmu (a
//! force per axis, the axis speed back). Per axis (trolley, gantry, hoist): an electric motor
//! with a torque-speed envelope (constant torque up to its base speed, constant power above,
//! no motoring torque above its maximum speed) and an I²t thermal proxy that takes the limit
//! from peak back to rated torque, a rigid gearbox whose losses are one efficiency per power
//! direction, a wheel or drum, and a holding brake ([`AxisParameters::operate`]).
//!
//! Power model (one consistent choice, README.md): the motor and its inverter are ideal, the
//! drive's losses are lumped between the motor shaft and the axis. Electrical power is the
//! shaft power `P_el = T ω`. Motoring (`T ω ≥ 0`) the axis gets `P_axis = η_m P_el`, so
//! `F = η_m T N / r`; regenerating (`T ω < 0`) the motor gets `P_el = η_r P_axis`, so
//! `F = T N / (r η_r)`. Both directions lose power. Near standstill (|ω| below 3 % of the base
//! speed) the efficiency blends to 1 ([`EFFICIENCY_BLEND`]), so the force is continuous in
//! the speed.
//!
//! The model is plain Rust: a [`DriveTrain`] with public [`Parameters`] and [`Inputs`], set
//! before [`DriveTrain::initialize`] and between [`DriveTrain::do_step`]s, and its outputs read
//! with [`DriveTrain::axis_outputs`], [`DriveTrain::energy_drawn`] and
//! [`DriveTrain::energy_regenerated`]. Errors are `String`s that name the variable at fault.
//!
//! The FMU's variables are declared once, in the FMU crate's model description
//! (`fmu/modelDescription/modelDescription.xml`); this crate reads from it only names, start
//! values and bounds ([`variables`]) and has no FMI dependency.

#![forbid(unsafe_code)]

/// The FMU's variables as the model sees them: `names::`, `start::`, `min::` and `max::`,
/// generated from `fmu/modelDescription/modelDescription.xml` (the one list of the
/// variables), so the model spells no name, default or range of its own.
pub mod variables {
    include!(concat!(env!("OUT_DIR"), "/constants.rs"));
}

use variables::{max, names, start};

/// The holding brake's travel at full capacity \[m\]: the compliance between the brake disc and
/// the axis (shoes, shaft, gear teeth, wheel or rope), so its stiffness is at most
/// `k = brakeForce / BRAKE_HOLD_TRAVEL`. Engaged, the brake grips where the axis is and holds
/// it with a spring `k` and a damper `c` saturated at its capacity (an elasto-plastic
/// friction: [`AxisParameters::brake_gains`]); it does not creep.
pub const BRAKE_HOLD_TRAVEL: f64 = 1e-3;

/// The brake's stiffness as a fraction of what a communication step `h` can carry: `k h² /
/// m_r` at most this, `m_r` the reflected mass. A master feeds the axis speed back over one or
/// two steps (Gauss-Seidel or Jacobi); on a rigid mass of at least 0.7 m_r (the crane carries
/// m_r with the axis, so the mass is more) the brake's loop with 0.1 and
/// [`BRAKE_COUPLING_DAMPING`] settles in both. The brake is then as stiff as the coupling
/// allows: at h = 10 ms the hoist's brake holds 400 kg 8.7 mm below where it gripped, at
/// h = 1 ms 0.49 mm (its [`BRAKE_HOLD_TRAVEL`] bound).
pub const BRAKE_COUPLING_STIFFNESS: f64 = 0.1;

/// The brake's damping `c h / m_r` at most this (and at most critical, `2 sqrt(k m_r)`).
pub const BRAKE_COUPLING_DAMPING: f64 = 0.5;

/// The band of motor speeds, as a fraction of the base speed, over which the gearbox's
/// efficiency blends linearly from its motoring (η_m) or regenerating (1/η_r) value to 1 at
/// standstill. Without it the force jumps by the factor 1/(η_m η_r) whenever the speed of a
/// held load changes sign (a hoist holding its payload: 3400 N and 4600 N from step to step),
/// which no real gearbox does; inside the band the losses shrink to zero with the speed, so
/// that both directions still lose power. 3 % keeps the band's slope dF/dv (for the hoist,
/// 1200 N over 2 x 16 mm/s) soft enough for a master that feeds the speed back every 10 ms:
/// c h / m = 0.45 with the hoist's 850 kg, where 1 % (c h / m = 1.4, near the explicit
/// limit 2) still let the force flip from step to step.
pub const EFFICIENCY_BLEND: f64 = 0.03;

/// The hysteresis of the thermal derating \[-\]: the limit falls to rated torque when the
/// thermal state reaches 1 and returns to peak only when it has cooled below
/// `1 - THERMAL_HYSTERESIS`.
pub const THERMAL_HYSTERESIS: f64 = 0.05;

/// One of the three drive axes, with the sign convention every FMU of the workspace shares.
pub use crane_axes::Axis;

/// The parameters of one drive train (`<axis>.*`), all in SI units.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct AxisParameters {
    /// Rated (continuous) motor torque (`ratedTorque`) \[N.m\].
    pub rated_torque: f64,
    /// Peak motor torque, while the thermal state is below 1 (`peakTorque`) \[N.m\].
    pub peak_torque: f64,
    /// Base speed: constant torque below, constant power above (`baseSpeed`) \[rad/s\].
    pub base_speed: f64,
    /// Maximum speed: no motoring torque above (`maxSpeed`) \[rad/s\].
    pub max_speed: f64,
    /// Rotor inertia (`rotorInertia`) \[kg.m2\].
    pub rotor_inertia: f64,
    /// Gearbox inertia at the motor side (`gearInertia`) \[kg.m2\].
    pub gear_inertia: f64,
    /// Motor turns per wheel or drum turn (`gearRatio`) \[-\].
    pub gear_ratio: f64,
    /// η_m: `P_axis = η_m P_motor` when motoring (`efficiencyMotoring`) \[-\].
    pub efficiency_motoring: f64,
    /// η_r: `P_motor = η_r P_axis` when regenerating (`efficiencyRegenerating`) \[-\].
    pub efficiency_regenerating: f64,
    /// Wheel or drum radius (`radius`) \[m\].
    pub radius: f64,
    /// τ of the I²t proxy `τ dθ/dt = (T / T_rated)² - θ` (`thermalTimeConstant`) \[s\].
    pub thermal_time_constant: f64,
    /// The holding brake's force capacity at the axis (`brakeForce`) \[N\].
    pub brake_force: f64,
}

/// The inputs of one drive train, held over a step.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct AxisInputs {
    /// The motor torque the controller asks for (`torqueDemand`) \[N.m\].
    pub torque_demand: f64,
    /// The axis speed (`speed`; the hoist's rope speed, positive hoisting up) \[m/s\].
    pub speed: f64,
    /// The brake command in \[0, 1\]: 0 released, 1 engaged (`brake`).
    pub brake: f64,
}

/// The holding brake's state: the force its compliance carries since it gripped, and the
/// master's communication step its gains are made for.
#[derive(Clone, Copy, Debug, Default, PartialEq)]
pub struct BrakeState {
    /// The spring's force `F_s`, `dF_s/dt = -k v`, within ±capacity (beyond, the brake slips
    /// and grips anew) \[N\]. Kept as a force, not a deflection, so that a stiffness that
    /// changes with an uneven communication step changes the spring's rate, not its force.
    pub spring_force: f64,
    /// The longest communication step so far \[s\]; 0 before the first.
    pub step: f64,
}

impl BrakeState {
    /// Advances by `dt` at axis speed `v` with the brake at `inputs`; a released brake lets
    /// go.
    fn advance(&mut self, p: &AxisParameters, inputs: &AxisInputs, dt: f64) {
        if inputs.brake > 0.0 {
            let (k, _) = p.brake_gains(self.step);
            let capacity = inputs.brake * p.brake_force;
            self.spring_force =
                (self.spring_force - k * inputs.speed * dt).clamp(-capacity, capacity);
        } else {
            self.spring_force = 0.0;
        }
    }
}

/// How one drive train operates at given inputs and thermal derating.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Operating {
    /// ω = v N / r \[rad/s\].
    pub motor_speed: f64,
    /// The motor torque T \[N.m\].
    pub torque: f64,
    /// The torque limit for the demand's direction at ω \[N.m\].
    pub limit: f64,
    /// Whether the demand exceeds the limit.
    pub limited: bool,
    /// The force on the crane along the axis \[N\].
    pub force: f64,
    /// `T ω` \[W\].
    pub electrical_power: f64,
    /// `F v` \[W\].
    pub mechanical_power: f64,
}

/// The names of one axis's variables that the cross-parameter checks cite.
struct AxisNames {
    rated_torque: &'static str,
    peak_torque: &'static str,
    base_speed: &'static str,
    max_speed: &'static str,
    peak_max: f64,
    max_speed_max: f64,
}

fn axis_names(axis: Axis) -> AxisNames {
    match axis {
        Axis::Trolley => AxisNames {
            rated_torque: names::TROLLEY_RATED_TORQUE,
            peak_torque: names::TROLLEY_PEAK_TORQUE,
            base_speed: names::TROLLEY_BASE_SPEED,
            max_speed: names::TROLLEY_MAX_SPEED,
            peak_max: max::TROLLEY_PEAK_TORQUE,
            max_speed_max: max::TROLLEY_MAX_SPEED,
        },
        Axis::Gantry => AxisNames {
            rated_torque: names::GANTRY_RATED_TORQUE,
            peak_torque: names::GANTRY_PEAK_TORQUE,
            base_speed: names::GANTRY_BASE_SPEED,
            max_speed: names::GANTRY_MAX_SPEED,
            peak_max: max::GANTRY_PEAK_TORQUE,
            max_speed_max: max::GANTRY_MAX_SPEED,
        },
        Axis::Hoist => AxisNames {
            rated_torque: names::HOIST_RATED_TORQUE,
            peak_torque: names::HOIST_PEAK_TORQUE,
            base_speed: names::HOIST_BASE_SPEED,
            max_speed: names::HOIST_MAX_SPEED,
            peak_max: max::HOIST_PEAK_TORQUE,
            max_speed_max: max::HOIST_MAX_SPEED,
        },
    }
}

impl AxisParameters {
    /// The start values of `axis` in the model description.
    pub fn default_of(axis: Axis) -> Self {
        match axis {
            Axis::Trolley => Self {
                rated_torque: start::TROLLEY_RATED_TORQUE,
                peak_torque: start::TROLLEY_PEAK_TORQUE,
                base_speed: start::TROLLEY_BASE_SPEED,
                max_speed: start::TROLLEY_MAX_SPEED,
                rotor_inertia: start::TROLLEY_ROTOR_INERTIA,
                gear_inertia: start::TROLLEY_GEAR_INERTIA,
                gear_ratio: start::TROLLEY_GEAR_RATIO,
                efficiency_motoring: start::TROLLEY_EFFICIENCY_MOTORING,
                efficiency_regenerating: start::TROLLEY_EFFICIENCY_REGENERATING,
                radius: start::TROLLEY_RADIUS,
                thermal_time_constant: start::TROLLEY_THERMAL_TIME_CONSTANT,
                brake_force: start::TROLLEY_BRAKE_FORCE,
            },
            Axis::Gantry => Self {
                rated_torque: start::GANTRY_RATED_TORQUE,
                peak_torque: start::GANTRY_PEAK_TORQUE,
                base_speed: start::GANTRY_BASE_SPEED,
                max_speed: start::GANTRY_MAX_SPEED,
                rotor_inertia: start::GANTRY_ROTOR_INERTIA,
                gear_inertia: start::GANTRY_GEAR_INERTIA,
                gear_ratio: start::GANTRY_GEAR_RATIO,
                efficiency_motoring: start::GANTRY_EFFICIENCY_MOTORING,
                efficiency_regenerating: start::GANTRY_EFFICIENCY_REGENERATING,
                radius: start::GANTRY_RADIUS,
                thermal_time_constant: start::GANTRY_THERMAL_TIME_CONSTANT,
                brake_force: start::GANTRY_BRAKE_FORCE,
            },
            Axis::Hoist => Self {
                rated_torque: start::HOIST_RATED_TORQUE,
                peak_torque: start::HOIST_PEAK_TORQUE,
                base_speed: start::HOIST_BASE_SPEED,
                max_speed: start::HOIST_MAX_SPEED,
                rotor_inertia: start::HOIST_ROTOR_INERTIA,
                gear_inertia: start::HOIST_GEAR_INERTIA,
                gear_ratio: start::HOIST_GEAR_RATIO,
                efficiency_motoring: start::HOIST_EFFICIENCY_MOTORING,
                efficiency_regenerating: start::HOIST_EFFICIENCY_REGENERATING,
                radius: start::HOIST_RADIUS,
                thermal_time_constant: start::HOIST_THERMAL_TIME_CONSTANT,
                brake_force: start::HOIST_BRAKE_FORCE,
            },
        }
    }

    /// `(J_rotor + J_gear) N² / r²`: the inertia the axis feels as a mass (`reflectedMass`)
    /// \[kg\]. The crane is to carry it in its implicit solve; the drive train does not
    /// differentiate the measured speed to apply it.
    pub fn reflected_mass(&self) -> f64 {
        let k = self.gear_ratio / self.radius;
        (self.rotor_inertia + self.gear_inertia) * k * k
    }

    /// `T_rated N / r`, without losses (`ratedForce`) \[N\].
    pub fn rated_force(&self) -> f64 {
        self.rated_torque * self.gear_ratio / self.radius
    }

    /// `ω = v N / r` \[rad/s\].
    pub fn motor_speed(&self, speed: f64) -> f64 {
        speed * self.gear_ratio / self.radius
    }

    /// F / (T N / r) for torque `torque` at motor speed `omega`: η_m motoring, 1/η_r
    /// regenerating, blended linearly to 1 over |ω| < [`EFFICIENCY_BLEND`] ω_base.
    pub fn force_ratio(&self, torque: f64, omega: f64) -> f64 {
        let band = EFFICIENCY_BLEND * self.base_speed;
        // +1 fully motoring, -1 fully regenerating.
        let x = (torque.signum() * omega / band).clamp(-1.0, 1.0);
        if x >= 0.0 {
            1.0 + x * (self.efficiency_motoring - 1.0)
        } else {
            1.0 - x * (1.0 / self.efficiency_regenerating - 1.0)
        }
    }

    /// The brake's stiffness \[N/m\] and damping \[N.s/m\] for a master's communication step
    /// `h` (0: none yet): `k = min(F_b / x_hold, β m / h²)`, `c = min(α m / h, 2 sqrt(k m))`,
    /// `m` the reflected mass (or, without one, the mass the brake holds against gravity,
    /// `F_b / g`). [`BRAKE_COUPLING_STIFFNESS`] says why.
    pub fn brake_gains(&self, h: f64) -> (f64, f64) {
        let m = if self.reflected_mass() > 0.0 {
            self.reflected_mass()
        } else {
            self.brake_force / 9.81
        };
        let mut k = self.brake_force / BRAKE_HOLD_TRAVEL;
        let mut c = 2.0 * (k * m).sqrt();
        if h > 0.0 {
            k = k.min(BRAKE_COUPLING_STIFFNESS * m / (h * h));
            c = (2.0 * (k * m).sqrt()).min(BRAKE_COUPLING_DAMPING * m / h);
        }
        (k, c)
    }

    /// The torque limit at motor speed `omega` for a demand `demand`: `T_lim min(1, ω_base /
    /// |ω|)`, T_lim the peak torque or, `derated`, the rated torque; 0 for a motoring demand
    /// (`demand ω > 0`) above the maximum speed. \[N.m\]
    pub fn torque_limit(&self, omega: f64, demand: f64, derated: bool) -> f64 {
        let t_lim = if derated {
            self.rated_torque
        } else {
            self.peak_torque
        };
        let w = omega.abs();
        if w > self.max_speed && demand * omega > 0.0 {
            return 0.0;
        }
        if w <= self.base_speed {
            t_lim
        } else {
            t_lim * self.base_speed / w
        }
    }

    /// The drive train at `inputs` with the limit `derated` or not and, if the brake is
    /// engaged, its `brake` state.
    pub fn operate(&self, inputs: &AxisInputs, derated: bool, brake: &BrakeState) -> Operating {
        let v = inputs.speed;
        let omega = self.motor_speed(v);
        let demand = inputs.torque_demand;
        let limit = self.torque_limit(omega, demand, derated);
        if inputs.brake > 0.0 {
            // The brake holds: spring and damper from where it gripped, saturated at the
            // applied capacity; the motor is off.
            let capacity = inputs.brake * self.brake_force;
            let (_, c) = self.brake_gains(brake.step);
            let force = (brake.spring_force - c * v).clamp(-capacity, capacity);
            return Operating {
                motor_speed: omega,
                torque: 0.0,
                limit,
                limited: false,
                force,
                electrical_power: 0.0,
                mechanical_power: force * v,
            };
        }
        let torque = demand.clamp(-limit, limit);
        let k = self.gear_ratio / self.radius;
        let electrical_power = torque * omega;
        let force = self.force_ratio(torque, omega) * torque * k;
        Operating {
            motor_speed: omega,
            torque,
            limit,
            limited: demand.abs() > limit,
            force,
            electrical_power,
            mechanical_power: force * v,
        }
    }

    /// The rules no single variable's range can say: `peakTorque ≥ ratedTorque`,
    /// `maxSpeed ≥ baseSpeed`.
    pub fn check(&self, axis: Axis) -> Result<(), String> {
        let n = axis_names(axis);
        if self.peak_torque < self.rated_torque {
            return Err(format!(
                "{} = {} is below {} = {}: the peak torque must be at least the rated \
                 ({} in [{}, {}])",
                n.peak_torque,
                self.peak_torque,
                n.rated_torque,
                self.rated_torque,
                n.peak_torque,
                self.rated_torque,
                n.peak_max
            ));
        }
        if self.max_speed < self.base_speed {
            return Err(format!(
                "{} = {} is below {} = {}: the maximum speed must be at least the base speed \
                 ({} in [{}, {}])",
                n.max_speed,
                self.max_speed,
                n.base_speed,
                self.base_speed,
                n.max_speed,
                self.base_speed,
                n.max_speed_max
            ));
        }
        Ok(())
    }
}

/// The drive train's parameters (the FMU's fixed parameters).
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Parameters {
    /// The internal step (`drivetrain.dt`) \[s\]: each step is split into equal steps no
    /// longer than this.
    pub dt: f64,
    pub trolley: AxisParameters,
    pub gantry: AxisParameters,
    pub hoist: AxisParameters,
}

impl Default for Parameters {
    /// The model description's start values.
    fn default() -> Self {
        Self {
            dt: start::DRIVETRAIN_DT,
            trolley: AxisParameters::default_of(Axis::Trolley),
            gantry: AxisParameters::default_of(Axis::Gantry),
            hoist: AxisParameters::default_of(Axis::Hoist),
        }
    }
}

impl Parameters {
    /// The parameters of `axis`.
    pub fn axis(&self, axis: Axis) -> &AxisParameters {
        match axis {
            Axis::Trolley => &self.trolley,
            Axis::Gantry => &self.gantry,
            Axis::Hoist => &self.hoist,
        }
    }
}

/// The inputs of the three axes.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Inputs {
    pub trolley: AxisInputs,
    pub gantry: AxisInputs,
    pub hoist: AxisInputs,
    /// Emergency stop (`emergencyStop`): every brake engaged at full capacity.
    pub emergency_stop: bool,
}

impl Default for Inputs {
    /// The model description's start values.
    fn default() -> Self {
        Self {
            trolley: AxisInputs {
                torque_demand: start::TROLLEY_TORQUE_DEMAND,
                speed: start::TROLLEY_SPEED,
                brake: start::TROLLEY_BRAKE,
            },
            gantry: AxisInputs {
                torque_demand: start::GANTRY_TORQUE_DEMAND,
                speed: start::GANTRY_SPEED,
                brake: start::GANTRY_BRAKE,
            },
            hoist: AxisInputs {
                torque_demand: start::HOIST_TORQUE_DEMAND,
                speed: start::HOIST_SPEED,
                brake: start::HOIST_BRAKE,
            },
            emergency_stop: start::EMERGENCY_STOP,
        }
    }
}

impl Inputs {
    /// The inputs of `axis` as set.
    pub fn axis(&self, axis: Axis) -> &AxisInputs {
        match axis {
            Axis::Trolley => &self.trolley,
            Axis::Gantry => &self.gantry,
            Axis::Hoist => &self.hoist,
        }
    }

    /// The inputs `axis` operates at: as set, or with its brake fully engaged while the
    /// emergency stop is on.
    pub fn in_effect(&self, axis: Axis) -> AxisInputs {
        let inputs = *self.axis(axis);
        if self.emergency_stop {
            AxisInputs {
                brake: 1.0,
                ..inputs
            }
        } else {
            inputs
        }
    }
}

/// The state of one drive train.
#[derive(Clone, Copy, Debug, Default, PartialEq)]
pub struct AxisState {
    /// θ of the I²t proxy \[-\].
    pub thermal: f64,
    /// Whether the limit is the rated torque (θ reached 1, not yet cooled below
    /// `1 - THERMAL_HYSTERESIS`).
    pub derated: bool,
    /// ∫ max(P_el, 0) dt \[J\].
    pub energy_drawn: f64,
    /// ∫ max(-P_el, 0) dt \[J\].
    pub energy_regenerated: f64,
    /// ∫ F v dt \[J\].
    pub work: f64,
    /// The holding brake.
    pub brake: BrakeState,
}

/// The outputs of one axis (`<axis>.*`).
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct AxisOutputs {
    /// `force` \[N\].
    pub force: f64,
    /// `motorSpeed` \[rad/s\].
    pub motor_speed: f64,
    /// `motorTorque` \[N.m\].
    pub motor_torque: f64,
    /// `torqueLimit` \[N.m\].
    pub torque_limit: f64,
    /// `electricalPower` \[W\].
    pub electrical_power: f64,
    /// `mechanicalPower` \[W\].
    pub mechanical_power: f64,
    /// `energyDrawn` \[J\].
    pub energy_drawn: f64,
    /// `energyRegenerated` \[J\].
    pub energy_regenerated: f64,
    /// `work` \[J\].
    pub work: f64,
    /// `thermalState` \[-\].
    pub thermal_state: f64,
    /// `torqueLimited`.
    pub torque_limited: bool,
}

/// The three drive trains: parameters, inputs and state.
#[derive(Clone, Debug)]
pub struct DriveTrain {
    /// Set before [`initialize`](Self::initialize).
    pub parameters: Parameters,
    /// Set before each [`do_step`](Self::do_step).
    pub inputs: Inputs,
    /// Per axis, in the order of [`Axis::ALL`].
    states: [AxisState; 3],
    initialized: bool,
    time: f64,
}

impl Default for DriveTrain {
    fn default() -> Self {
        Self::new()
    }
}

impl DriveTrain {
    /// Every parameter and input at its start value, not initialized.
    pub fn new() -> Self {
        Self {
            parameters: Parameters::default(),
            inputs: Inputs::default(),
            states: [AxisState::default(); 3],
            initialized: false,
            time: 0.0,
        }
    }

    /// Checks the parameters together and starts at t = 0, cold (θ = 0) and with no energy
    /// counted; an error names the variable and its allowed range.
    pub fn initialize(&mut self) -> Result<(), String> {
        for axis in Axis::ALL {
            self.parameters.axis(axis).check(axis)?;
        }
        self.states = [AxisState::default(); 3];
        self.initialized = true;
        self.time = 0.0;
        Ok(())
    }

    /// Advances by `h` > 0 with the inputs held, in equal internal steps no longer than
    /// `drivetrain.dt`. Over an internal step the torque is constant (the derating is decided
    /// at its start), so the energy integrals and the thermal state's update
    /// `θ ← u + (θ - u) exp(-dt / τ)`, `u = (T / T_rated)²`, are exact.
    pub fn do_step(&mut self, h: f64) -> Result<(), String> {
        if !self.initialized {
            return Err("the drive train is not initialized".into());
        }
        let n = (h / self.parameters.dt - 1e-9).ceil().max(1.0);
        if n > 1e8 {
            return Err(format!(
                "communicationStepSize = {h} needs more than 1e8 internal steps of {} = {}",
                names::DRIVETRAIN_DT,
                self.parameters.dt
            ));
        }
        let n = n as usize;
        let dt = h / n as f64;
        for axis in Axis::ALL {
            let p = *self.parameters.axis(axis);
            let inputs = self.inputs.in_effect(axis);
            let state = &mut self.states[axis as usize];
            let decay = (-dt / p.thermal_time_constant).exp();
            // The gains of the longest step so far: a force made for a short step is held by
            // the master over the next, which may be longer.
            state.brake.step = state.brake.step.max(h);
            for _ in 0..n {
                let op = p.operate(&inputs, state.derated, &state.brake);
                state.brake.advance(&p, &inputs, dt);
                state.energy_drawn += op.electrical_power.max(0.0) * dt;
                state.energy_regenerated += (-op.electrical_power).max(0.0) * dt;
                state.work += op.mechanical_power * dt;
                let ratio = op.torque / p.rated_torque;
                let u = ratio * ratio;
                state.thermal = u + (state.thermal - u) * decay;
                if state.thermal >= 1.0 {
                    state.derated = true;
                } else if state.thermal < 1.0 - THERMAL_HYSTERESIS {
                    state.derated = false;
                }
            }
        }
        self.time += h;
        Ok(())
    }

    /// Time since [`initialize`](Self::initialize) \[s\].
    pub fn time(&self) -> f64 {
        self.time
    }

    /// The state of `axis`.
    pub fn state(&self, axis: Axis) -> &AxisState {
        &self.states[axis as usize]
    }

    /// The outputs of `axis` now: the force and powers at the current inputs and derating,
    /// the integrals and the thermal state at the current time.
    pub fn axis_outputs(&self, axis: Axis) -> AxisOutputs {
        let s = &self.states[axis as usize];
        let op =
            self.parameters
                .axis(axis)
                .operate(&self.inputs.in_effect(axis), s.derated, &s.brake);
        AxisOutputs {
            force: op.force,
            motor_speed: op.motor_speed,
            motor_torque: op.torque,
            torque_limit: op.limit,
            electrical_power: op.electrical_power,
            mechanical_power: op.mechanical_power,
            energy_drawn: s.energy_drawn,
            energy_regenerated: s.energy_regenerated,
            work: s.work,
            thermal_state: s.thermal,
            torque_limited: op.limited,
        }
    }

    /// The electrical energy the three drives drew (`energy.drawn`) \[J\].
    pub fn energy_drawn(&self) -> f64 {
        self.states.iter().map(|s| s.energy_drawn).sum()
    }

    /// The electrical energy the three drives regenerated (`energy.regenerated`) \[J\].
    pub fn energy_regenerated(&self) -> f64 {
        self.states.iter().map(|s| s.energy_regenerated).sum()
    }
}

#[cfg(test)]
mod tests;
