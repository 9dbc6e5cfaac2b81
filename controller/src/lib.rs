//! The drives of the gantry crane, free of FMI: the model of CraneDriveController.fmu, meant to
//! run in the loop with GantryCrane.fmu (its `trolley.mode = 3`, `gantry.mode = 3`,
//! `hoist.mode = 1` inputs). Per axis (trolley, gantry, hoist): a trapezoidal move profile, a
//! PI speed controller with acceleration feed-forward and load compensation, and a
//! first-order drive lag with a force limit ([`axis`]); trolley and gantry moves go through an
//! input shaper (ZV or ZVD on the pendulum frequency sqrt(g / r), its impulses placed in the
//! pendulum's phase while the hoist changes r: [`shaper`]).
//!
//! The model is plain Rust: a [`Controller`] with public [`Parameters`] and [`Inputs`], set
//! before [`Controller::initialize`] and between [`Controller::do_step`]s, and its outputs
//! read with [`Controller::axis_outputs`], [`Controller::shaper_period`] and
//! [`Controller::shaper_duration`]. Errors are `String`s that name the variable at fault.
//!
//! The FMU's variables are declared once, in the FMU crate's model description
//! (`fmu/modelDescription/modelDescription.xml`). This crate reads from it only what the
//! model needs to know of them ([`variables`]: names for its messages, start values for its
//! defaults, bounds for its checks); it has no FMI dependency. The crate `controller/fmu`
//! generates the variable table from the same file, binds every variable to a field or
//! output of this crate (an exhaustive match) and is the cdylib that goes into the FMU.

#![forbid(unsafe_code)]

pub mod axis;
pub mod shaper;

/// The FMU's variables as the model sees them: `names::`, `start::`, `min::` and `max::`,
/// generated from `fmu/modelDescription/modelDescription.xml` (the one list of the
/// variables), so the model spells no name, default or range of its own.
pub mod variables {
    include!(concat!(env!("OUT_DIR"), "/constants.rs"));
}

use axis::{AxisParameters, AxisState, Measured, Profile};
use shaper::{PhaseClock, Shaper, ShaperKind, Taps};
use variables::{max, min, names, start};

/// One of the three drive axes, with the sign convention every FMU of the workspace shares.
pub use crane_axes::Axis;

/// The controller's parameters (the FMU's fixed parameters), set before
/// [`Controller::initialize`], which designs the shaper from them.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Parameters {
    /// Gravity, for the pendulum frequency sqrt(g / r) (`g`) \[m/s2\].
    pub g: f64,
    /// The input shaper's code (`shaper.type`): 0 none, 1 ZV, 2 ZVD ([`ShaperKind`]); an
    /// unknown code is refused at [`Controller::initialize`].
    pub shaper_type: i32,
    /// The damping ratio the shaper is designed for (`shaper.damping`).
    pub shaper_damping: f64,
    /// Whether the shaper's impulses are placed in the pendulum's phase along the hoist's
    /// reference length (`shaper.tracking` = 1); `false` keeps the delays of the length at
    /// initialization.
    pub shaper_tracking: bool,
    /// The controller's internal step (`controller.dt`) \[s\]: each step is split into
    /// equal steps no longer than this.
    pub dt: f64,
    /// The holding brakes' command logic ([`BrakeLogic`]).
    pub brake: BrakeLogic,
    /// The trolley's axis (`trolley.*`; no load filter: the cable's pull as it is).
    pub trolley: AxisParameters,
    /// The gantry's axis (`gantry.*`; no load filter).
    pub gantry: AxisParameters,
    /// The hoist's axis along the cable (`hoist.*`; its mass is the payload's, its load
    /// filtered by `hoist.tauLoad`).
    pub hoist: AxisParameters,
}

impl Default for Parameters {
    /// The model description's start values.
    fn default() -> Self {
        Self {
            g: start::G,
            shaper_type: start::SHAPER_TYPE,
            shaper_damping: start::SHAPER_DAMPING,
            shaper_tracking: start::SHAPER_TRACKING != 0,
            dt: start::CONTROLLER_DT,
            brake: BrakeLogic {
                rest_speed: start::BRAKE_REST_SPEED,
                delay: start::BRAKE_DELAY,
            },
            trolley: AxisParameters {
                profile: Profile {
                    distance: start::TROLLEY_DISTANCE,
                    vmax: start::TROLLEY_VMAX,
                    amax: start::TROLLEY_AMAX,
                    t_start: start::TROLLEY_T_START,
                    t_return: start::TROLLEY_T_RETURN,
                },
                mass: start::TROLLEY_MASS,
                kp: start::TROLLEY_KP,
                ki: start::TROLLEY_KI,
                kpos: start::TROLLEY_KPOS,
                tau: start::TROLLEY_TAU,
                force_max: start::TROLLEY_FORCE_MAX,
                load_tau: 0.0,
            },
            gantry: AxisParameters {
                profile: Profile {
                    distance: start::GANTRY_DISTANCE,
                    vmax: start::GANTRY_VMAX,
                    amax: start::GANTRY_AMAX,
                    t_start: start::GANTRY_T_START,
                    t_return: start::GANTRY_T_RETURN,
                },
                mass: start::GANTRY_MASS,
                kp: start::GANTRY_KP,
                ki: start::GANTRY_KI,
                kpos: start::GANTRY_KPOS,
                tau: start::GANTRY_TAU,
                force_max: start::GANTRY_FORCE_MAX,
                load_tau: 0.0,
            },
            hoist: AxisParameters {
                profile: Profile {
                    distance: start::HOIST_DISTANCE,
                    vmax: start::HOIST_VMAX,
                    amax: start::HOIST_AMAX,
                    t_start: start::HOIST_T_START,
                    t_return: start::HOIST_T_RETURN,
                },
                mass: start::HOIST_MASS,
                kp: start::HOIST_KP,
                ki: start::HOIST_KI,
                kpos: start::HOIST_KPOS,
                tau: start::HOIST_TAU,
                force_max: start::HOIST_FORCE_MAX,
                load_tau: start::HOIST_TAU_LOAD,
            },
        }
    }
}

/// When the controller commands an axis's holding brake: when the axis has been at rest, its
/// reference at rest and its measured speed below `rest_speed`, for `delay` (released as soon
/// as its reference moves), and at once on an emergency stop.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct BrakeLogic {
    /// `brake.restSpeed` \[m/s\].
    pub rest_speed: f64,
    /// `brake.delay` \[s\].
    pub delay: f64,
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

/// What the crane reports (the FMU's inputs), held over each step.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Inputs {
    /// The trolley's position (`trolley.sMeasured`) \[m\].
    pub trolley_position: f64,
    /// The trolley's speed (`trolley.vMeasured`) \[m/s\].
    pub trolley_speed: f64,
    /// The gantry's position (`gantry.sMeasured`) \[m\].
    pub gantry_position: f64,
    /// The gantry's speed (`gantry.vMeasured`) \[m/s\].
    pub gantry_speed: f64,
    /// The cable length, the hoist axis's position, + lowering (`hoist.length`) \[m\]; the
    /// shaper is designed at its value at [`Controller::initialize`].
    pub hoist_length: f64,
    /// The cable length's rate (`hoist.vMeasured`) \[m/s\].
    pub hoist_rate: f64,
    /// The cable length's acceleration (`hoist.aMeasured`) \[m/s2\].
    pub hoist_acceleration: f64,
    /// The cable tension F (`cable.tension`) \[N\].
    pub cable_tension: f64,
    /// The swing angle towards +X (`payload.thetaX`) \[rad\].
    pub theta_x: f64,
    /// The swing angle towards +Y (`payload.thetaY`) \[rad\].
    pub theta_y: f64,
    /// The emergency stop (`emergencyStop`), latched by the controller when it reads true.
    pub emergency_stop: bool,
}

impl Default for Inputs {
    /// The model description's start values.
    fn default() -> Self {
        Self {
            trolley_position: start::TROLLEY_S_MEASURED,
            trolley_speed: start::TROLLEY_V_MEASURED,
            gantry_position: start::GANTRY_S_MEASURED,
            gantry_speed: start::GANTRY_V_MEASURED,
            hoist_length: start::HOIST_LENGTH,
            hoist_rate: start::HOIST_V_MEASURED,
            hoist_acceleration: start::HOIST_A_MEASURED,
            cable_tension: start::CABLE_TENSION,
            theta_x: start::PAYLOAD_THETA_X,
            theta_y: start::PAYLOAD_THETA_Y,
            emergency_stop: start::EMERGENCY_STOP,
        }
    }
}

impl Inputs {
    /// The measured position of `axis` (the cable length for the hoist) \[m\].
    pub fn position(&self, axis: Axis) -> f64 {
        match axis {
            Axis::Trolley => self.trolley_position,
            Axis::Gantry => self.gantry_position,
            Axis::Hoist => self.hoist_length,
        }
    }

    /// The measured speed of `axis` \[m/s\].
    pub fn speed(&self, axis: Axis) -> f64 {
        match axis {
            Axis::Trolley => self.trolley_speed,
            Axis::Gantry => self.gantry_speed,
            Axis::Hoist => self.hoist_rate,
        }
    }
}

/// The outputs of one axis (`trolley.*`, `gantry.*`, `hoist.*`). The hoist reports its
/// forces as the rope's pull (positive holding the payload, the crane's `drive.hoistForce`),
/// the opposite of its +r (lowering) axis direction.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct AxisOutputs {
    /// The acceleration command to the crane, `(F - F_load) / m` (`accelerationCmd`) \[m/s2\].
    pub acceleration_command: f64,
    /// The drive force after the lag and the limit (`driveForce`) \[N\].
    pub drive_force: f64,
    /// The load on the drive over the last step (`loadForce`) \[N\].
    pub load_force: f64,
    /// The force the speed controller demands, before the limit (`forceDemand`) \[N\].
    pub force_demand: f64,
    /// The shaped position reference: start position + shaped profile (`sReference`) \[m\].
    pub position_reference: f64,
    /// The shaped speed reference (`vReference`) \[m/s\].
    pub speed_reference: f64,
    /// The speed profile before shaping (`vProfile`) \[m/s\].
    pub speed_profile: f64,
    /// Whether the force limit binds (`limited`).
    pub limited: bool,
    /// The holding brake's command, 1 engaged or 0 released (`brake`).
    pub brake: f64,
}

/// The controller: parameters, inputs and the state of the three axes.
#[derive(Clone, Debug)]
pub struct Controller {
    /// Set before [`initialize`](Self::initialize).
    pub parameters: Parameters,
    /// Set before each [`do_step`](Self::do_step) (and before
    /// [`initialize`](Self::initialize): the cable length the shaper is designed at).
    pub inputs: Inputs,
    /// Per axis, in the order of [`Axis::ALL`].
    states: [AxisState; 3],
    /// The shaper designed at initialization (before: at the current inputs).
    shaper: Option<Shaper>,
    /// The pendulum's phase along the hoist's move (tracking and a hoist move only).
    clock: Option<PhaseClock>,
    /// The cable length the shaper was designed at (initialization).
    design_length: Option<f64>,
    /// Whether the axes' start positions have been taken from the inputs (at the first step,
    /// when every master has set them).
    started: bool,
    /// An emergency stop was read: the moves are abandoned, every axis is brought to rest.
    stopped: bool,
    time: f64,
}

impl Default for Controller {
    fn default() -> Self {
        Self::new()
    }
}

impl Controller {
    /// The controller with every parameter and input at its start value, not initialized.
    pub fn new() -> Self {
        Self {
            parameters: Parameters::default(),
            inputs: Inputs::default(),
            states: [AxisState::default(); 3],
            shaper: None,
            clock: None,
            design_length: None,
            started: false,
            stopped: false,
            time: 0.0,
        }
    }

    /// Checks the parameters together, designs the shaper at the current cable length and
    /// starts at t = 0; an error names the variable and its allowed range. (The range of
    /// each single variable is its own: the FMU checks it when the variable is set.)
    pub fn initialize(&mut self) -> Result<(), String> {
        let p = &self.parameters;
        p.trolley.profile.check_return(names::TROLLEY_T_RETURN)?;
        p.gantry.profile.check_return(names::GANTRY_T_RETURN)?;
        p.hoist.profile.check_return(names::HOIST_T_RETURN)?;
        let shaper = self.design_shaper()?;
        self.clock = self.design_clock()?;
        self.design_length = Some(self.inputs.hoist_length);
        self.states = [AxisState::default(); 3];
        self.started = false;
        self.stopped = false;
        self.shaper = Some(shaper);
        self.time = 0.0;
        Ok(())
    }

    /// Advances by `h` > 0 with the inputs held, in equal internal steps no longer than
    /// `controller.dt`.
    pub fn do_step(&mut self, h: f64) -> Result<(), String> {
        let shaper = self.shaper.ok_or("the controller is not initialized")?;
        let n = (h / self.parameters.dt - 1e-9).ceil().max(1.0);
        if n > 1e8 {
            return Err(format!(
                "communicationStepSize = {h} needs more than 1e8 internal steps of {} = {}",
                names::CONTROLLER_DT,
                self.parameters.dt
            ));
        }
        let n = n as usize;
        let dt = h / n as f64;
        let [trolley, gantry] = self.cable_loads();
        let loads = [trolley, gantry, self.hoist_load()];
        let measured = Axis::ALL.map(|axis| Measured {
            position: self.inputs.position(axis),
            speed: self.inputs.speed(axis),
            load: loads[axis as usize],
        });
        if !self.started {
            // The axes start from where they are, their drives holding the load they find
            // (a hoist takes the payload's weight before its brake opens).
            for (state, measured) in self.states.iter_mut().zip(&measured) {
                state.origin = measured.position;
                state.force = measured.load;
                state.load = measured.load;
            }
            self.started = true;
        }
        if self.inputs.emergency_stop && !self.stopped {
            // The integral's share of the force is the load's, which the demand keeps
            // compensating: dropped, it cannot pull the axis back to where the stop began.
            self.stopped = true;
            self.states.iter_mut().for_each(|s| s.integral = 0.0);
        }
        let t0 = self.time;
        let brake = self.parameters.brake;
        for i in 0..n {
            let t_end = t0 + i as f64 * dt + dt;
            let taps = self.taps(&shaper, t_end);
            for axis in Axis::ALL {
                let taps = if axis == Axis::Hoist {
                    Taps::identity(t_end)
                } else {
                    taps
                };
                let (k, p) = (axis as usize, self.parameters.axis(axis));
                let state = &mut self.states[k];
                if self.stopped {
                    p.step_to_rest(state, &measured[k], dt);
                } else {
                    p.step(state, taps.as_slice(), &measured[k], dt);
                }
                let (_, v_r, a_r) = p.reference(taps.as_slice(), state.origin);
                let at_rest = (self.stopped || (v_r == 0.0 && a_r == 0.0))
                    && measured[k].speed.abs() < brake.rest_speed;
                state.at_rest_for = if at_rest { state.at_rest_for + dt } else { 0.0 };
            }
        }
        self.time = t0 + h;
        Ok(())
    }

    /// Time since [`initialize`](Self::initialize) \[s\].
    pub fn time(&self) -> f64 {
        self.time
    }

    /// The outputs of `axis` now.
    pub fn axis_outputs(&self, axis: Axis) -> AxisOutputs {
        let p = self.parameters.axis(axis);
        let s = &self.states[axis as usize];
        let origin = if self.started {
            s.origin
        } else {
            self.inputs.position(axis)
        };
        let taps = self.axis_taps(axis, &self.shaper_now(), self.time);
        let (position_reference, speed_reference, _) = p.reference(taps.as_slice(), origin);
        // The hoist reports its forces as the rope's pull, against its +r axis.
        let sign = axis.reported_force_sign();
        AxisOutputs {
            acceleration_command: p.acceleration_command(s),
            drive_force: sign * s.force,
            load_force: sign * s.load,
            force_demand: sign * s.demand,
            position_reference,
            speed_reference,
            speed_profile: p.profile.at(self.time).1,
            limited: p.limited(s.demand),
            brake: self.brake_command(s),
        }
    }

    /// The brake command of an axis in `state`: engaged on an emergency stop, or after
    /// `brake.delay` at rest (to the rounding of the internal steps that add up to it).
    fn brake_command(&self, state: &AxisState) -> f64 {
        let delay = self.parameters.brake.delay;
        let rested = state.at_rest_for >= delay - 1e-9 * (1.0 + delay);
        f64::from(self.stopped || rested)
    }

    /// Whether an emergency stop was read since [`initialize`](Self::initialize).
    pub fn stopped(&self) -> bool {
        self.stopped
    }

    /// The pendulum period 2 pi / omega_d the shaper works with now (`shaper.period`) \[s\].
    pub fn shaper_period(&self) -> f64 {
        2.0 * std::f64::consts::PI / self.omega_d(self.time)
    }

    /// The delay the shaper adds to a move now, its last impulse's (`shaper.duration`) \[s\].
    pub fn shaper_duration(&self) -> f64 {
        let shaper = self.shaper_now();
        match &self.clock {
            Some(clock) => {
                let taps = clock.taps(&shaper, self.time);
                let last = taps.as_slice().last().expect("at least one tap");
                self.time - last.time
            }
            None => shaper.duration(),
        }
    }

    /// The shaper for the current parameters and cable length.
    pub fn design_shaper(&self) -> Result<Shaper, String> {
        let p = &self.parameters;
        let kind = ShaperKind::from_code(p.shaper_type).ok_or_else(|| {
            format!(
                "{} = {} is not a shaper code (0 none, 1 ZV, 2 ZVD)",
                names::SHAPER_TYPE,
                p.shaper_type
            )
        })?;
        let r = self.inputs.hoist_length;
        if r.is_nan() || r <= 0.0 {
            return Err(format!(
                "{} = {r} must be positive (the pendulum length)",
                names::HOIST_LENGTH
            ));
        }
        let omega = (p.g / r).sqrt();
        Ok(Shaper::new(kind, omega, p.shaper_damping))
    }

    /// Checks the hoist's move against the cable length it starts from and makes the phase
    /// clock of the tracking shaper.
    pub fn design_clock(&self) -> Result<Option<PhaseClock>, String> {
        let p = &self.parameters;
        let r0 = self.inputs.hoist_length;
        let profile = p.hoist.profile;
        let lowest = min::HOIST_LENGTH;
        if r0 + profile.distance < lowest {
            let (distance, length) = (names::HOIST_DISTANCE, names::HOIST_LENGTH);
            return Err(format!(
                "{distance} = {} would take the cable from {length} = {r0} m to {} m: \
                 it must leave at least {lowest} m ({distance} in [{}, {}])",
                profile.distance,
                r0 + profile.distance,
                lowest - r0,
                max::HOIST_DISTANCE
            ));
        }
        if !p.shaper_tracking {
            return Ok(None);
        }
        Ok(PhaseClock::new(p.g, p.shaper_damping, r0, profile))
    }

    fn shaper_now(&self) -> Shaper {
        self.shaper
            .or_else(|| self.design_shaper().ok())
            .unwrap_or_else(|| Shaper::new(ShaperKind::None, 1.0, 0.0))
    }

    /// The taps of the trolley and gantry shaper at `t`.
    fn taps(&self, shaper: &Shaper, t: f64) -> Taps {
        match &self.clock {
            Some(clock) => clock.taps(shaper, t),
            None => shaper.taps(t),
        }
    }

    /// The taps of `axis` at `t`: the hoist's own move is not shaped.
    fn axis_taps(&self, axis: Axis, shaper: &Shaper, t: f64) -> Taps {
        if axis == Axis::Hoist {
            Taps::identity(t)
        } else {
            self.taps(shaper, t)
        }
    }

    /// The damped pendulum frequency the shaper works with at `t`.
    fn omega_d(&self, t: f64) -> f64 {
        match &self.clock {
            Some(clock) => clock.omega(t).0,
            None => {
                let p = &self.parameters;
                let r = self.design_length.unwrap_or(self.inputs.hoist_length);
                (p.g / r).sqrt() * (1.0 - p.shaper_damping * p.shaper_damping).sqrt()
            }
        }
    }

    /// The cable's pull on the trolley against +X and on the gantry against +Y: `-F e`, with
    /// the cable direction e from the reported swing angles
    /// (`theta_X = atan2(e_X, -e_Z)`, `theta_Y = atan2(e_Y, -e_Z)`).
    pub fn cable_loads(&self) -> [f64; 2] {
        let i = &self.inputs;
        let (tx, ty) = (i.theta_x.tan(), i.theta_y.tan());
        let norm = (1.0 + tx * tx + ty * ty).sqrt();
        [-i.cable_tension * tx / norm, -i.cable_tension * ty / norm]
    }

    /// The hoist's load, the payload's pull along the cable in the +r (lowering) direction
    /// with the hoist at rest: `W = F + m r''`, from the measured tension F and the measured
    /// cable acceleration r'' (the crane's tension is `W - m_P r''`, docs/specification.md §4). As the
    /// axes' loads act against the direction of travel, the hoist's is `-W`; the axis filters
    /// it (`hoist.tauLoad`).
    pub fn hoist_load(&self) -> f64 {
        -(self.inputs.cable_tension + self.parameters.hoist.mass * self.inputs.hoist_acceleration)
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn the_start_values_make_a_valid_design() {
        let mut c = Controller::new();
        assert_eq!(
            c.do_step(0.01).unwrap_err(),
            "the controller is not initialized"
        );
        c.initialize().unwrap();
        assert_eq!(c.shaper, Some(c.design_shaper().unwrap()));
        // Tracking is on, but the hoist does not move: constant delays, no clock.
        assert!(c.parameters.shaper_tracking && c.clock.is_none());
        c.do_step(0.01).unwrap();
        assert!((c.time() - 0.01).abs() < 1e-15);
    }

    #[test]
    fn an_unknown_shaper_code_or_a_cable_length_of_zero_is_refused_naming_it() {
        let mut c = Controller::new();
        c.parameters.shaper_type = 3;
        let e = c.initialize().unwrap_err();
        assert!(
            e.starts_with(&format!("{} = 3 ", names::SHAPER_TYPE)),
            "{e}"
        );
        let mut c = Controller::new();
        c.inputs.hoist_length = 0.0;
        let e = c.initialize().unwrap_err();
        assert!(
            e.starts_with(&format!("{} = 0 ", names::HOIST_LENGTH)),
            "{e}"
        );
    }

    /// The crane's hoist as the controller sees it, the payload hanging still (no swing, a
    /// rigid support): `F = m_P (g - r'')` with r'' the command held over each step, the
    /// length integrated exactly. Jacobi coupling at h = 0.01 s, as in the drive system.
    /// Returns (t, r, r', F, the controller's rope force, limited) after each step.
    fn hoist_rig(c: &mut Controller, t_end: f64) -> Vec<(f64, f64, f64, f64, f64, bool)> {
        let (m_p, g, h) = (400.0, 9.81, 0.01);
        let (mut r, mut rd) = (c.inputs.hoist_length, 0.0);
        c.inputs.cable_tension = m_p * g;
        c.initialize().unwrap();
        let mut out = Vec::new();
        for k in 0..(t_end / h).round() as usize {
            let a = c.axis_outputs(Axis::Hoist).acceleration_command;
            c.do_step(h).unwrap();
            r += rd * h + 0.5 * a * h * h;
            rd += a * h;
            let tension = m_p * (g - a);
            c.inputs.hoist_length = r;
            c.inputs.hoist_rate = rd;
            c.inputs.hoist_acceleration = a;
            c.inputs.cable_tension = tension;
            let hoist = c.axis_outputs(Axis::Hoist);
            out.push((
                (k + 1) as f64 * h,
                r,
                rd,
                tension,
                hoist.drive_force,
                hoist.limited,
            ));
        }
        out
    }

    /// A hoist move of `distance` at `vmax` and `amax`.
    fn hoist_move(distance: f64, vmax: f64, amax: f64) -> Controller {
        let mut c = Controller::new();
        let profile = &mut c.parameters.hoist.profile;
        profile.distance = distance;
        profile.vmax = vmax;
        profile.amax = amax;
        c
    }

    #[test]
    fn the_hoist_lowers_on_its_profile_and_holds_the_payloads_weight() {
        let mut c = hoist_move(2.0, 0.2, 0.2);
        let run = hoist_rig(&mut c, 20.0);
        let profile = c.parameters.hoist.profile;
        for &(t, r, rd, tension, _, limited) in &run {
            let (ds, v, _) = profile.at(t);
            // The drive lag leaves the speed amax tau = 0.01 m/s behind, the PI's catching
            // up overshoots by about as much.
            assert!((rd - v).abs() < 0.015, "t = {t}: speed {rd} vs {v}");
            assert!(
                (r - 5.0 - ds).abs() < 5e-3,
                "t = {t}: length {r} vs {}",
                5.0 + ds
            );
            // The rope force: weight minus m_P r'' (m_P amax = 80 N, plus the speed loop's
            // catching up after the drive lag: 94 N at most).
            assert!((tension - 3924.0).abs() < 100.0, "t = {t}: {tension}");
            assert!(!limited);
        }
        let &(_, r, rd, tension, force, _) = run.last().unwrap();
        assert!((r - 7.0).abs() < 1e-3 && rd.abs() < 1e-4, "{r} {rd}");
        assert!((tension - 3924.0).abs() < 1e-2 && (force - 3924.0).abs() < 1e-2);
        let hoist = c.axis_outputs(Axis::Hoist);
        assert!((hoist.load_force - 3924.0).abs() < 1e-9);
        assert!((hoist.position_reference - 7.0).abs() < 1e-12);
    }

    #[test]
    fn holding_the_hoist_from_the_first_step_drops_nothing() {
        // The drive takes the weight at the first step: the cable keeps its length.
        let mut c = Controller::new();
        let run = hoist_rig(&mut c, 5.0);
        let drift = run.iter().map(|r| (r.1 - 5.0).abs()).fold(0.0, f64::max);
        assert!(drift < 1e-9, "{drift}");
    }

    #[test]
    fn a_binding_hoist_force_limit_caps_the_upward_acceleration() {
        // Hoisting up 2 m at 0.5 m/s^2 needs m_P (g + 0.5) = 4124 N; the limit leaves
        // 100 N above the weight: the payload rises at 100 N / 400 kg = 0.25 m/s^2.
        let mut c = hoist_move(-2.0, 0.5, 0.5);
        c.parameters.hoist.force_max = 4024.0;
        let run = hoist_rig(&mut c, 30.0);
        let max_force = run.iter().map(|r| r.4).fold(0.0, f64::max);
        // The limit is reached, and held to: the force peaks at it, not below.
        assert!((max_force - 4024.0).abs() < 1e-9, "{max_force}");
        let (a, b) = (150, 190); // t = 1.5 .. 1.9 s: limited, past the lag's rise
        assert!(run[a..b].iter().all(|r| r.5));
        let accel = (run[b].2 - run[a].2) / (run[b].0 - run[a].0);
        assert!((accel + 0.25).abs() < 1e-3, "{accel}");
        assert!(run[a..b].iter().all(|r| (r.3 - 4024.0).abs() < 1.0));
        // With pure speed control the length lost while the limit held the payload back is
        // not made up (anti-windup): it stops short, below the payload's start. The
        // position loop on the length reference (hoist.kpos) brings it to the target.
        let &(_, r, rd, _, _, _) = run.last().unwrap();
        assert!(r > 3.1 && r < 4.0 && rd.abs() < 1e-3, "{r}");
        let mut c = hoist_move(-2.0, 0.5, 0.5);
        c.parameters.hoist.force_max = 4024.0;
        c.parameters.hoist.kpos = 0.5;
        let &(_, r, _, _, _, _) = hoist_rig(&mut c, 30.0).last().unwrap();
        assert!((r - 3.0).abs() < 1e-2, "{r}");
    }

    #[test]
    fn a_hoist_move_past_the_cable_length_is_refused_naming_it() {
        let mut c = Controller::new();
        c.parameters.hoist.profile.distance = -6.0;
        let e = c.initialize().unwrap_err();
        // The bounds are the model description's: hoist.length >= 0.01 m, hoist.distance
        // <= 1000 m.
        assert!(
            e.contains(&format!("{} = -6 ", names::HOIST_DISTANCE))
                && e.contains(&format!("from {} = 5 m to -1 m", names::HOIST_LENGTH))
                && e.contains("at least 0.01 m")
                && e.contains("[-4.99, 1000]"),
            "{e}"
        );
    }

    /// The trolley as a rigid mass following the controller's acceleration command (the
    /// crane's `trolley.mode = 3`), Jacobi at h = 0.01 s, the emergency stop from `stop` on:
    /// (t, s, v, the trolley's outputs, the hoist's brake) after each step.
    fn trolley_rig(
        c: &mut Controller,
        t_end: f64,
        stop: f64,
    ) -> Vec<(f64, f64, f64, AxisOutputs, f64)> {
        let h = 0.01;
        let (mut s, mut v) = (c.inputs.trolley_position, 0.0);
        c.initialize().unwrap();
        let mut out = Vec::new();
        for k in 0..(t_end / h).round() as usize {
            let t = k as f64 * h;
            c.inputs.emergency_stop = t >= stop - 1e-9;
            let a = c.axis_outputs(Axis::Trolley).acceleration_command;
            c.do_step(h).unwrap();
            s += v * h + 0.5 * a * h * h;
            v += a * h;
            c.inputs.trolley_position = s;
            c.inputs.trolley_speed = v;
            let hoist = c.axis_outputs(Axis::Hoist).brake;
            out.push((
                (k + 1) as f64 * h,
                s,
                v,
                c.axis_outputs(Axis::Trolley),
                hoist,
            ));
        }
        out
    }

    fn trolley_there_and_back() -> Controller {
        let mut c = Controller::new();
        c.parameters.shaper_type = 0;
        let profile = &mut c.parameters.trolley.profile;
        (profile.distance, profile.vmax, profile.amax) = (4.0, 1.0, 0.5);
        (profile.t_start, profile.t_return) = (2.0, 12.0);
        c
    }

    #[test]
    fn the_brake_is_commanded_after_brake_delay_at_rest_and_released_as_the_reference_moves() {
        // Out 4 m from t = 2 s (6 s, the speed loop settling within about a second after),
        // back from t = 12 s: the brake engaged from 0.5 s at rest before the move, released
        // at 2 s, engaged again once the axis has rested 0.5 s after arriving, released at 12 s.
        let mut c = trolley_there_and_back();
        let run = trolley_rig(&mut c, 20.0, f64::INFINITY);
        let brake_at = |t: f64| run[(t / 0.01).round() as usize - 1].3.brake;
        assert_eq!(brake_at(0.49), 0.0);
        assert_eq!(brake_at(0.5), 1.0);
        assert_eq!(brake_at(1.99), 1.0);
        assert_eq!(brake_at(2.01), 0.0);
        assert_eq!(brake_at(11.99), 1.0);
        assert_eq!(brake_at(12.01), 0.0);
        // Engaged brake.delay after the axis came to rest (its reference at rest, its speed
        // below brake.restSpeed from then on), up to the step by which the measured speed lags.
        let brake = c.parameters.brake;
        let engaged = run
            .iter()
            .find(|r| r.0 > 8.0 && r.3.brake == 1.0)
            .unwrap()
            .0;
        let rested_from = run
            .iter()
            .rev()
            .filter(|r| r.0 < engaged)
            .take_while(|r| r.2.abs() < brake.rest_speed && r.3.speed_reference == 0.0)
            .last()
            .unwrap()
            .0;
        let waited = engaged - rested_from;
        assert!(
            waited >= brake.delay - 1e-9 && waited <= brake.delay + 0.02 + 1e-9,
            "{waited}"
        );
        // The hoist never moves: its brake is engaged from 0.5 s on.
        assert!(run.iter().all(|r| r.4 == f64::from(r.0 >= 0.5 - 1e-9)));
    }

    #[test]
    fn an_emergency_stop_brings_the_axis_to_rest_where_it_is_and_commands_every_brake() {
        // At t = 5 s the trolley cruises at 1 m/s. The stop: every brake output 1 at once,
        // the speed demand zero, so the drive brakes it to rest (within its force limit) and
        // it stays there, neither returning to where the stop began nor moving on to
        // the target; latched when the input falls back to false.
        let mut c = trolley_there_and_back();
        let run = trolley_rig(&mut c, 20.0, 5.0);
        let at = |t: f64| &run[(t / 0.01).round() as usize - 1];
        let (s_stop, v_stop) = (at(5.0).1, at(5.0).2);
        assert!((v_stop - 1.0).abs() < 1e-2, "{v_stop}");
        assert!(run
            .iter()
            .filter(|r| r.0 > 5.0 + 1e-9)
            .all(|r| r.3.brake == 1.0 && r.4 == 1.0));
        // The speed loop alone (kp = 4/s; the force limit, 200 m/s^2 on 10 kg, does not bind):
        // the speed decays as e^(-kp t) behind the drive's lag, the stop distance v / kp.
        let p = c.parameters.trolley;
        let settled = at(5.0 + 8.0 / p.kp);
        assert!(settled.2.abs() < 1e-3 * v_stop, "{}", settled.2);
        let travel = settled.1 - s_stop;
        let expected = v_stop / p.kp;
        assert!(
            travel > 0.8 * expected && travel < expected + v_stop * p.tau,
            "{travel}"
        );
        assert!(run.iter().all(|r| r.3.force_demand.abs() < p.force_max));
        let last = run.last().unwrap();
        assert!((last.1 - settled.1).abs() < 1e-3 && last.2.abs() < 1e-4);
        assert!(c.stopped());
        c.inputs.emergency_stop = false;
        c.do_step(0.01).unwrap();
        assert!(c.stopped() && c.axis_outputs(Axis::Trolley).brake == 1.0);
        // The hoist still holds its load (the weight compensated, no integral to lose).
        let hoist = c.axis_outputs(Axis::Hoist);
        assert!((hoist.drive_force - c.inputs.cable_tension).abs() < 1e-9);
    }
}
