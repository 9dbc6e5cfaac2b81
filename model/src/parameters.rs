//! Every parameter of the crane model (docs/interface.md), with the defaults of docs/specification.md and
//! validation that names the public variable and its allowed range.

use super::error::{check_finite, check_non_negative, check_positive, ModelError};
use crate::names;
use crate::structure::structures::PortalParameters;
use crate::variables::{max, min, start};

/// How a drive (trolley, gantry) moves.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum MotionMode {
    /// At rest at the start position.
    None = 0,
    /// Accelerate, cruise, decelerate from start to end (the paper's Tables 1 and 2).
    Trapezoid = 1,
    /// At the start position with the cruise speed at t = 0, braking to rest at the end.
    ConstantSpeedThenStop = 2,
    /// Acceleration from the FMU input, held over each communication step.
    Input = 3,
    /// Driven by a force from the FMU input (`trolley.forceIn`, `gantry.forceIn`): the
    /// acceleration follows from the force balance along the beam or the rails.
    Force = 4,
}

impl MotionMode {
    /// The mode with integer code `code`, or an error naming `name` and the allowed codes.
    pub fn from_code(name: &str, code: i32) -> Result<Self, ModelError> {
        match code {
            0 => Ok(MotionMode::None),
            1 => Ok(MotionMode::Trapezoid),
            2 => Ok(MotionMode::ConstantSpeedThenStop),
            3 => Ok(MotionMode::Input),
            4 => Ok(MotionMode::Force),
            _ => Err(ModelError::parameter(
                name,
                code,
                "0 (none), 1 (trapezoid), 2 (constant speed then stop), 3 (input) or 4 (force)",
            )),
        }
    }
}

/// Which payload equations are integrated (docs/specification.md §4).
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum PayloadModel {
    Nonlinear = 0,
    Linear = 1,
}

impl PayloadModel {
    /// The model with integer code `code` (`payload.model`).
    pub fn from_code(code: i32) -> Result<Self, ModelError> {
        match code {
            0 => Ok(PayloadModel::Nonlinear),
            1 => Ok(PayloadModel::Linear),
            _ => Err(ModelError::parameter(
                names::PAYLOAD_MODEL,
                code,
                "0 (nonlinear) or 1 (linear)",
            )),
        }
    }
}

/// How the cable length is driven.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum HoistMode {
    /// r(t) = r0 + rate0 t, stopped at the minimum length.
    ConstantRate = 0,
    /// r_dd from the FMU input.
    Input = 1,
    /// The cable length moves under the rope pull `hoist.forceIn` against the payload's
    /// inertia and weight.
    Force = 2,
}

impl HoistMode {
    /// The mode with integer code `code` (`hoist.mode`).
    pub fn from_code(code: i32) -> Result<Self, ModelError> {
        match code {
            0 => Ok(HoistMode::ConstantRate),
            1 => Ok(HoistMode::Input),
            2 => Ok(HoistMode::Force),
            _ => Err(ModelError::parameter(
                names::HOIST_MODE,
                code,
                "0 (constant rate), 1 (input) or 2 (force)",
            )),
        }
    }
}

/// A drive's motion profile (positions along the beam for the trolley, the rails for the gantry).
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct DriveProfile {
    pub mode: MotionMode,
    /// Start position \[m\].
    pub start: f64,
    /// End position \[m\].
    pub end: f64,
    /// Cruise speed [m/s].
    pub max_speed: f64,
    /// Acceleration [m/s^2].
    pub acceleration: f64,
    /// Deceleration [m/s^2].
    pub deceleration: f64,
    /// Start time \[s\].
    pub start_time: f64,
    /// Deceleration of an emergency stop [m/s^2] (`*.brakeDecel`).
    pub brake_deceleration: f64,
}

/// Rayleigh damping specification.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct DampingParameters {
    /// Damping ratio on both fitted modes (`damping.ratio`).
    pub ratio: f64,
    /// 1-based mode numbers (`damping.mode1`, `damping.mode2`).
    pub modes: [usize; 2],
    /// Fit to the frequencies below instead of two modes (`damping.byFrequency`).
    pub by_frequency: bool,
    /// Frequencies \[Hz\] (`damping.freq1`, `damping.freq2`).
    pub frequencies: [f64; 2],
}

/// Model switches (`options.*`).
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct ModelOptions {
    pub convective_terms: bool,
    /// The moving contact's axial field C² along the top beam (`options.smoothContact`;
    /// docs/model.md, *The contact interpolation*); false: the element's linear functions.
    pub smooth_contact: bool,
    pub gantry_inertia: bool,
    pub self_weight: bool,
    pub initial_equilibrium: bool,
}

/// Internal time stepping and coupling iteration (`solver.*`).
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct SolverParameters {
    /// Internal step dt \[s\].
    pub dt: f64,
    /// Coupling iterations per internal step (1 = the paper's single pass).
    pub max_iterations: usize,
    /// Convergence tolerance of the coupling iteration (relative).
    pub tolerance: f64,
    /// Spectral radius ρ∞ of the generalized-α integrator at infinite frequency (1 = Newmark's
    /// average-acceleration rule, no numerical dissipation; below 1 the unresolved high modes
    /// are damped out after a forcing jump instead of ringing).
    pub rho_inf: f64,
    /// Whether the step corrects the period of the resolved low modes (docs/model.md, "Period
    /// of the resolved modes"); false gives the plain generalized-α step.
    pub period_correction: bool,
}

/// Trolley, cable and payload.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct PayloadParameters {
    /// Payload mass m_P \[kg\]; 0 = no payload.
    pub mass: f64,
    pub model: PayloadModel,
    /// Initial swing angles \[rad\] towards +X and +Y.
    pub initial_angle: [f64; 2],
    /// Initial swing rates [rad/s].
    pub initial_rate: [f64; 2],
}

/// The hoist.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct HoistParameters {
    pub mode: HoistMode,
    /// Cable length at t = 0 \[m\].
    pub length0: f64,
    /// Rate of the constant-rate mode [m/s].
    pub rate0: f64,
    /// Length at which the hoist stops hauling in \[m\].
    pub min_length: f64,
    /// Length at which the hoist stops paying out \[m\] (`hoist.maxLength`).
    pub max_length: f64,
    /// Deceleration of the cable length in an emergency stop [m/s^2] (`hoist.brakeDecel`).
    pub brake_deceleration: f64,
    /// Drum, gearbox and motor inertia reflected to the rope \[kg\] (force mode).
    pub drive_mass: f64,
}

/// The end buffers of the trolley (at both ends of the top beam) and of the gantry (at both
/// rail ends): the last `stroke` of the travel before each hard end stop; a stiffness of 0
/// means no buffers (docs/operating-events.md).
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct BufferParameters {
    /// `buffer.trolleyStroke`, `buffer.gantryStroke` \[m\].
    pub trolley_stroke: f64,
    pub gantry_stroke: f64,
    /// `buffer.trolleyStiffness`, `buffer.gantryStiffness` \[N/m\].
    pub trolley_stiffness: f64,
    pub gantry_stiffness: f64,
    /// `buffer.hoistStroke`, `buffer.hoistStiffness`: the rope-limit buffers of a
    /// force-driven hoist \[m\], \[N/m\].
    pub hoist_stroke: f64,
    pub hoist_stiffness: f64,
    /// `buffer.dampingRatio`: c = 2 ratio sqrt(k m) \[-\].
    pub damping_ratio: f64,
}

/// The drag of the in-service wind on the load (docs/operating-events.md).
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct WindParameters {
    /// `wind.payloadArea` \[m2\] (0: no drag).
    pub payload_area: f64,
    /// `wind.payloadCd` \[-\].
    pub payload_cd: f64,
    /// `wind.airDensity` [kg/m3].
    pub air_density: f64,
    /// `wind.memberWidth` \[m\] (0: no drag on the frame) and `wind.memberCd` \[-\].
    pub member_width: f64,
    pub member_cd: f64,
}

/// The landing surface under the load (docs/operating-events.md "Ground and set-down").
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct GroundParameters {
    /// `ground.z`: its height in the ground frame \[m\].
    pub z: f64,
    /// `ground.stiffness` \[N/m\].
    pub stiffness: f64,
    /// `ground.dampingRatio`: c = 2 ratio sqrt(k m_L) \[-\].
    pub damping_ratio: f64,
}

/// All parameters of the crane model.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct CraneParameters {
    pub portal: PortalParameters,
    pub damping: DampingParameters,
    /// Gravity g [m/s^2].
    pub gravity: f64,
    /// Trolley mass m_T \[kg\].
    pub trolley_mass: f64,
    /// The hook block's mass, always on the cable (`hook.mass`) \[kg\].
    pub hook_mass: f64,
    /// Wheel, gearbox and motor inertia of the trolley drive reflected to the trolley's travel
    /// m_d \[kg\] (force mode; `trolley.driveMass`).
    pub trolley_drive_mass: f64,
    /// The same of the gantry drives, reflected to its travel \[kg\] (`gantry.driveMass`).
    pub gantry_drive_mass: f64,
    pub trolley: DriveProfile,
    pub gantry: DriveProfile,
    pub payload: PayloadParameters,
    pub hoist: HoistParameters,
    pub options: ModelOptions,
    pub solver: SolverParameters,
    pub buffers: BufferParameters,
    pub wind: WindParameters,
    pub ground: GroundParameters,
    /// The gantry's rail ends, its hard end stops (`gantry.yMin`, `gantry.yMax`) \[m\].
    pub gantry_rails: [f64; 2],
}

impl CraneParameters {
    /// The mass on the cable: the hook, and the load while `attached` \[kg\].
    pub fn hanging_mass(&self, attached: bool) -> f64 {
        self.hook_mass + if attached { self.payload.mass } else { 0.0 }
    }
}

impl Default for CraneParameters {
    /// The docs/interface.md defaults: 3D frame, Table 1 V2 trolley, Table 2 gantry, 400 kg payload.
    fn default() -> Self {
        let mode = |name, code| MotionMode::from_code(name, code).expect("a mode of the XML");
        Self {
            portal: PortalParameters::default(),
            damping: DampingParameters {
                ratio: start::DAMPING_RATIO,
                modes: [start::DAMPING_MODE1 as usize, start::DAMPING_MODE2 as usize],
                by_frequency: start::DAMPING_BY_FREQUENCY,
                frequencies: [start::DAMPING_FREQ1, start::DAMPING_FREQ2],
            },
            gravity: start::G,
            trolley_mass: start::TROLLEY_MASS,
            hook_mass: start::HOOK_MASS,
            trolley_drive_mass: start::TROLLEY_DRIVE_MASS,
            gantry_drive_mass: start::GANTRY_DRIVE_MASS,
            trolley: DriveProfile {
                mode: mode(names::TROLLEY_MODE, start::TROLLEY_MODE),
                start: start::TROLLEY_S0,
                end: start::TROLLEY_S1,
                max_speed: start::TROLLEY_VMAX,
                acceleration: start::TROLLEY_ACCEL,
                deceleration: start::TROLLEY_DECEL,
                start_time: start::TROLLEY_T_START,
                brake_deceleration: start::TROLLEY_BRAKE_DECEL,
            },
            gantry: DriveProfile {
                mode: mode(names::GANTRY_MODE, start::GANTRY_MODE),
                start: start::GANTRY_Y0,
                end: start::GANTRY_Y1,
                max_speed: start::GANTRY_VMAX,
                acceleration: start::GANTRY_ACCEL,
                deceleration: start::GANTRY_DECEL,
                start_time: start::GANTRY_T_START,
                brake_deceleration: start::GANTRY_BRAKE_DECEL,
            },
            payload: PayloadParameters {
                mass: start::PAYLOAD_MASS,
                model: PayloadModel::from_code(start::PAYLOAD_MODEL).expect("a model of the XML"),
                initial_angle: [start::PAYLOAD_THETA0_X, start::PAYLOAD_THETA0_Y],
                initial_rate: [start::PAYLOAD_OMEGA0_X, start::PAYLOAD_OMEGA0_Y],
            },
            hoist: HoistParameters {
                mode: HoistMode::from_code(start::HOIST_MODE).expect("a mode of the XML"),
                length0: start::HOIST_LENGTH0,
                rate0: start::HOIST_RATE0,
                min_length: start::HOIST_MIN_LENGTH,
                max_length: start::HOIST_MAX_LENGTH,
                brake_deceleration: start::HOIST_BRAKE_DECEL,
                drive_mass: start::HOIST_DRIVE_MASS,
            },
            options: ModelOptions {
                convective_terms: start::OPTIONS_CONVECTIVE_TERMS,
                smooth_contact: start::OPTIONS_SMOOTH_CONTACT,
                gantry_inertia: start::OPTIONS_GANTRY_INERTIA,
                self_weight: start::OPTIONS_SELF_WEIGHT,
                initial_equilibrium: start::OPTIONS_INITIAL_EQUILIBRIUM,
            },
            solver: SolverParameters {
                dt: start::SOLVER_DT,
                max_iterations: start::SOLVER_MAX_ITERATIONS as usize,
                tolerance: start::SOLVER_TOLERANCE,
                rho_inf: start::SOLVER_RHO_INF,
                period_correction: start::SOLVER_PERIOD_CORRECTION,
            },
            buffers: BufferParameters {
                trolley_stroke: start::BUFFER_TROLLEY_STROKE,
                gantry_stroke: start::BUFFER_GANTRY_STROKE,
                trolley_stiffness: start::BUFFER_TROLLEY_STIFFNESS,
                gantry_stiffness: start::BUFFER_GANTRY_STIFFNESS,
                hoist_stroke: start::BUFFER_HOIST_STROKE,
                hoist_stiffness: start::BUFFER_HOIST_STIFFNESS,
                damping_ratio: start::BUFFER_DAMPING_RATIO,
            },
            wind: WindParameters {
                payload_area: start::WIND_PAYLOAD_AREA,
                payload_cd: start::WIND_PAYLOAD_CD,
                air_density: start::WIND_AIR_DENSITY,
                member_width: start::WIND_MEMBER_WIDTH,
                member_cd: start::WIND_MEMBER_CD,
            },
            ground: GroundParameters {
                z: start::GROUND_Z,
                stiffness: start::GROUND_STIFFNESS,
                damping_ratio: start::GROUND_DAMPING_RATIO,
            },
            gantry_rails: [start::GANTRY_Y_MIN, start::GANTRY_Y_MAX],
        }
    }
}

/// Smallest internal step accepted \[s\].
pub const MIN_DT: f64 = 1e-6;

impl DriveProfile {
    /// Checks the profile; `prefix` is `trolley` or `gantry`, `names` the position names.
    fn validate(&self, prefix: &str, names: [&str; 2]) -> Result<(), ModelError> {
        check_finite(&format!("{prefix}.{}", names[0]), self.start)?;
        check_finite(&format!("{prefix}.{}", names[1]), self.end)?;
        check_non_negative(&format!("{prefix}.tStart"), self.start_time)?;
        check_positive(&format!("{prefix}.brakeDecel"), self.brake_deceleration)?;
        if matches!(
            self.mode,
            MotionMode::Trapezoid | MotionMode::ConstantSpeedThenStop
        ) {
            check_positive(&format!("{prefix}.vmax"), self.max_speed)?;
            check_positive(&format!("{prefix}.decel"), self.deceleration)?;
        }
        if self.mode == MotionMode::Trapezoid {
            check_positive(&format!("{prefix}.accel"), self.acceleration)?;
        }
        if self.mode == MotionMode::ConstantSpeedThenStop {
            if self.start_time != 0.0 {
                return Err(ModelError::parameter(
                    format!("{prefix}.tStart"),
                    self.start_time,
                    "0 in mode 2 (constant speed then stop)",
                ));
            }
            let braking = self.max_speed.powi(2) / (2.0 * self.deceleration);
            if braking > (self.end - self.start).abs() {
                return Err(ModelError::parameter(
                    format!("{prefix}.decel"),
                    self.deceleration,
                    format!(
                        "a deceleration whose braking distance vmax^2/(2 decel) = {braking} m \
                         fits within |{0}.{1} - {0}.{2}| = {3} m",
                        prefix,
                        names[1],
                        names[0],
                        (self.end - self.start).abs()
                    ),
                ));
            }
        }
        Ok(())
    }
}

impl CraneParameters {
    /// Checks every parameter, naming the public variable of the first bad one.
    pub fn validate(&self) -> Result<(), ModelError> {
        self.portal.validate()?;
        self.check_damping()?;
        self.check_drives()?;
        self.check_rails_and_buffers()?;
        self.check_wind()?;
        self.check_payload_and_ground()?;
        self.check_hoist()?;
        if self.portal.planar {
            self.check_planar()?;
        }
        self.check_solver()
    }

    /// Rayleigh damping: the ratio, the two modes or frequencies it is fitted to.
    fn check_damping(&self) -> Result<(), ModelError> {
        let d = &self.damping;
        check_non_negative(names::DAMPING_RATIO, d.ratio)?;
        if d.ratio >= 1.0 {
            return Err(ModelError::parameter(
                names::DAMPING_RATIO,
                d.ratio,
                "a ratio in [0, 1)",
            ));
        }
        for (name, m) in [names::DAMPING_MODE1, names::DAMPING_MODE2]
            .iter()
            .zip(d.modes)
        {
            let (lowest, highest) = (min::DAMPING_MODE1 as usize, max::DAMPING_MODE1 as usize);
            if !(lowest..=highest).contains(&m) {
                return Err(ModelError::parameter(
                    *name,
                    m,
                    format!("a mode number from {lowest} to {highest}"),
                ));
            }
        }
        if d.modes[0] == d.modes[1] {
            return Err(ModelError::parameter(
                names::DAMPING_MODE2,
                d.modes[1],
                "a mode other than damping.mode1",
            ));
        }
        if d.by_frequency {
            check_positive(names::DAMPING_FREQ1, d.frequencies[0])?;
            check_positive(names::DAMPING_FREQ2, d.frequencies[1])?;
            if d.frequencies[0] == d.frequencies[1] {
                return Err(ModelError::parameter(
                    names::DAMPING_FREQ2,
                    d.frequencies[1],
                    "a frequency other than damping.freq1",
                ));
            }
        }
        Ok(())
    }

    /// Gravity, the carriages' masses, the trolley's and the gantry's profiles, the trolley's
    /// positions on the top beam.
    fn check_drives(&self) -> Result<(), ModelError> {
        check_positive(names::G, self.gravity)?;
        check_positive(names::TROLLEY_MASS, self.trolley_mass)?;
        check_non_negative(names::TROLLEY_DRIVE_MASS, self.trolley_drive_mass)?;
        check_non_negative(names::GANTRY_DRIVE_MASS, self.gantry_drive_mass)?;
        self.trolley.validate("trolley", ["s0", "s1"])?;
        self.gantry.validate("gantry", ["y0", "y1"])?;
        let span = self.portal.span;
        for (name, s) in [
            (names::TROLLEY_S0, self.trolley.start),
            (names::TROLLEY_S1, self.trolley.end),
        ] {
            if !(0.0..=span).contains(&s) {
                return Err(ModelError::parameter(
                    name,
                    s,
                    format!("a position on the top beam, 0 to frame.L = {span} m"),
                ));
            }
        }
        Ok(())
    }

    /// The wind's areas, drag coefficients, air density and member width.
    fn check_wind(&self) -> Result<(), ModelError> {
        check_non_negative(names::WIND_PAYLOAD_AREA, self.wind.payload_area)?;
        check_non_negative(names::WIND_PAYLOAD_CD, self.wind.payload_cd)?;
        check_non_negative(names::WIND_AIR_DENSITY, self.wind.air_density)?;
        check_non_negative(names::WIND_MEMBER_WIDTH, self.wind.member_width)?;
        check_non_negative(names::WIND_MEMBER_CD, self.wind.member_cd)?;
        Ok(())
    }

    /// The payload and the hook, the ground under them, the payload's initial swing.
    fn check_payload_and_ground(&self) -> Result<(), ModelError> {
        let p = &self.payload;
        check_non_negative(names::PAYLOAD_MASS, p.mass)?;
        check_non_negative(names::HOOK_MASS, self.hook_mass)?;
        check_finite(names::GROUND_Z, self.ground.z)?;
        check_positive(names::GROUND_STIFFNESS, self.ground.stiffness)?;
        check_non_negative(names::GROUND_DAMPING_RATIO, self.ground.damping_ratio)?;
        let names = [names::PAYLOAD_THETA0_X, names::PAYLOAD_THETA0_Y];
        for (name, a) in names.iter().zip(p.initial_angle) {
            check_finite(name, a)?;
            if a.abs() >= std::f64::consts::FRAC_PI_2 {
                return Err(ModelError::parameter(
                    *name,
                    a,
                    "an angle in (-pi/2, pi/2) rad",
                ));
            }
        }
        check_finite(names::PAYLOAD_OMEGA0_X, p.initial_rate[0])?;
        check_finite(names::PAYLOAD_OMEGA0_Y, p.initial_rate[1])?;
        Ok(())
    }

    /// The cable's lengths and their limits, the hoist's drive and brake, its mode.
    fn check_hoist(&self) -> Result<(), ModelError> {
        let h = &self.hoist;
        check_positive(names::HOIST_LENGTH0, h.length0)?;
        check_finite(names::HOIST_RATE0, h.rate0)?;
        check_positive(names::HOIST_MIN_LENGTH, h.min_length)?;
        check_non_negative(names::HOIST_DRIVE_MASS, h.drive_mass)?;
        check_positive(names::HOIST_BRAKE_DECEL, h.brake_deceleration)?;
        if h.min_length > h.length0 {
            return Err(ModelError::parameter(
                names::HOIST_MIN_LENGTH,
                h.min_length,
                format!("a length up to hoist.length0 = {} m", h.length0),
            ));
        }
        if !(h.max_length >= h.length0 && h.max_length.is_finite()) {
            return Err(ModelError::parameter(
                names::HOIST_MAX_LENGTH,
                h.max_length,
                format!(
                    "a finite length of at least hoist.length0 = {} m",
                    h.length0
                ),
            ));
        }
        if h.mode == HoistMode::Force && self.hanging_mass(true) == 0.0 {
            return Err(ModelError::parameter(
                names::HOIST_MODE,
                HoistMode::Force as i32,
                "0 or 1 without a payload (payload.mass = 0): the rope force of mode 2 moves the \
                 payload",
            ));
        }
        Ok(())
    }

    /// The internal step, the coupling's iterations and tolerance, the spectral radius.
    fn check_solver(&self) -> Result<(), ModelError> {
        let s = &self.solver;
        check_positive(names::SOLVER_DT, s.dt)?;
        if s.dt < MIN_DT {
            return Err(ModelError::parameter(
                names::SOLVER_DT,
                s.dt,
                format!("an internal step of at least {MIN_DT} s"),
            ));
        }
        let (fewest, most) = (
            min::SOLVER_MAX_ITERATIONS as usize,
            max::SOLVER_MAX_ITERATIONS as usize,
        );
        if !(fewest..=most).contains(&s.max_iterations) {
            return Err(ModelError::parameter(
                names::SOLVER_MAX_ITERATIONS,
                s.max_iterations,
                format!("an integer from {fewest} to {most}"),
            ));
        }
        check_positive(names::SOLVER_TOLERANCE, s.tolerance)?;
        if !(min::SOLVER_RHO_INF..=max::SOLVER_RHO_INF).contains(&s.rho_inf) {
            return Err(ModelError::parameter(
                names::SOLVER_RHO_INF,
                s.rho_inf,
                format!(
                    "a spectral radius from {} to {} (1 = average acceleration, no numerical \
                     damping)",
                    min::SOLVER_RHO_INF,
                    max::SOLVER_RHO_INF
                ),
            ));
        }
        Ok(())
    }

    /// The gantry's rail ends around its profile, and each buffer's stroke within its travel.
    fn check_rails_and_buffers(&self) -> Result<(), ModelError> {
        let [y_min, y_max] = self.gantry_rails;
        check_finite(names::GANTRY_Y_MIN, y_min)?;
        check_finite(names::GANTRY_Y_MAX, y_max)?;
        if y_max <= y_min {
            return Err(ModelError::parameter(
                names::GANTRY_Y_MAX,
                y_max,
                format!("a rail end beyond gantry.yMin = {y_min} m"),
            ));
        }
        for (name, y) in [
            (names::GANTRY_Y0, self.gantry.start),
            (names::GANTRY_Y1, self.gantry.end),
        ] {
            if !(y_min..=y_max).contains(&y) {
                return Err(ModelError::parameter(
                    name,
                    y,
                    format!("a position on the rails, gantry.yMin = {y_min} m to gantry.yMax = {y_max} m"),
                ));
            }
        }
        let b = &self.buffers;
        check_non_negative(names::BUFFER_DAMPING_RATIO, b.damping_ratio)?;
        let axes = [
            (
                names::BUFFER_TROLLEY_STIFFNESS,
                b.trolley_stiffness,
                names::BUFFER_TROLLEY_STROKE,
                b.trolley_stroke,
                self.portal.span,
            ),
            (
                names::BUFFER_GANTRY_STIFFNESS,
                b.gantry_stiffness,
                names::BUFFER_GANTRY_STROKE,
                b.gantry_stroke,
                y_max - y_min,
            ),
            (
                names::BUFFER_HOIST_STIFFNESS,
                b.hoist_stiffness,
                names::BUFFER_HOIST_STROKE,
                b.hoist_stroke,
                self.hoist.max_length - self.hoist.min_length,
            ),
        ];
        for (stiffness_name, stiffness, stroke_name, stroke, travel) in axes {
            check_non_negative(stiffness_name, stiffness)?;
            if stiffness > 0.0 && !(stroke > 0.0 && stroke <= 0.5 * travel) {
                return Err(ModelError::parameter(
                    stroke_name,
                    stroke,
                    format!(
                        "a stroke > 0 of at most half the travel ({} m) for a buffer of \
                         {stiffness_name} = {stiffness} N/m",
                        0.5 * travel
                    ),
                ));
            }
        }
        Ok(())
    }

    /// docs/specification.md §2: in planar mode gantry motion or an out-of-plane swing is an error.
    fn check_planar(&self) -> Result<(), ModelError> {
        let moving = match self.gantry.mode {
            MotionMode::None => false,
            MotionMode::Input | MotionMode::Force => true,
            _ => self.gantry.end != self.gantry.start,
        };
        if moving {
            return Err(ModelError::parameter(
                names::GANTRY_MODE,
                self.gantry.mode as i32,
                "0 (none), or a profile with gantry.y1 = gantry.y0, when options.planar is on",
            ));
        }
        let p = &self.payload;
        if p.initial_angle[1] != 0.0 {
            return Err(ModelError::parameter(
                names::PAYLOAD_THETA0_Y,
                p.initial_angle[1],
                "0 when options.planar is on",
            ));
        }
        if p.initial_rate[1] != 0.0 {
            return Err(ModelError::parameter(
                names::PAYLOAD_OMEGA0_Y,
                p.initial_rate[1],
                "0 when options.planar is on",
            ));
        }
        Ok(())
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn defaults_are_valid() {
        CraneParameters::default().validate().unwrap();
    }

    fn error_names(p: CraneParameters) -> String {
        match p.validate() {
            Err(ModelError::InvalidParameter { name, .. }) => name,
            other => panic!("expected an invalid parameter, got {other:?}"),
        }
    }

    #[test]
    fn bad_values_name_their_variable() {
        let d = CraneParameters::default;
        let mut p = d();
        p.payload.mass = -1.0;
        assert_eq!(error_names(p), "payload.mass");
        let mut p = d();
        p.portal.top_elements = 0;
        assert_eq!(error_names(p), "frame.nTop");
        let mut p = d();
        p.hoist.length0 = 0.0;
        assert_eq!(error_names(p), "hoist.length0");
        let mut p = d();
        p.trolley_mass = f64::NAN;
        assert_eq!(error_names(p), "trolley.mass");
        for m in [-1.0, f64::NAN] {
            let mut p = d();
            p.trolley_drive_mass = m;
            assert_eq!(error_names(p), "trolley.driveMass");
        }
        let mut p = d();
        p.gantry_drive_mass = -1.0;
        assert_eq!(error_names(p), "gantry.driveMass");
        let mut p = d();
        p.solver.dt = 1e-9;
        assert_eq!(error_names(p), "solver.dt");
        for rho in [-0.1, 1.01, f64::NAN] {
            let mut p = d();
            p.solver.rho_inf = rho;
            assert_eq!(error_names(p), "solver.rhoInf");
        }
        assert!(MotionMode::from_code("trolley.mode", 7).is_err());
    }

    #[test]
    fn planar_mode_rejects_gantry_motion_and_out_of_plane_swing() {
        let mut p = CraneParameters::default();
        p.portal.planar = true;
        assert_eq!(error_names(p), "gantry.mode");
        p.gantry.mode = MotionMode::None;
        p.validate().unwrap();
        p.payload.initial_angle[1] = 0.1;
        assert_eq!(error_names(p), "payload.theta0Y");
    }

    #[test]
    fn braking_distance_longer_than_the_travel_is_rejected() {
        let mut p = CraneParameters::default();
        p.trolley.mode = MotionMode::ConstantSpeedThenStop;
        p.trolley.max_speed = 9.0;
        p.trolley.end = 6.0;
        p.trolley.deceleration = 900.0;
        p.validate().unwrap();
        p.trolley.deceleration = 5.0;
        assert_eq!(error_names(p), "trolley.decel");
    }

    #[test]
    fn every_mode_code_of_the_model_description_is_a_mode_and_no_other_is() {
        use crate::variables::{max, min};
        let motion = |code| MotionMode::from_code(names::TROLLEY_MODE, code).is_ok();
        for (lowest, highest) in [
            (min::TROLLEY_MODE, max::TROLLEY_MODE),
            (min::GANTRY_MODE, max::GANTRY_MODE),
        ] {
            assert!((lowest..=highest).all(motion));
            assert!(!motion(lowest - 1) && !motion(highest + 1));
        }
        let payload = |code| PayloadModel::from_code(code).is_ok();
        assert!((min::PAYLOAD_MODEL..=max::PAYLOAD_MODEL).all(payload));
        assert!(!payload(min::PAYLOAD_MODEL - 1) && !payload(max::PAYLOAD_MODEL + 1));
        let hoist = |code| HoistMode::from_code(code).is_ok();
        assert!((min::HOIST_MODE..=max::HOIST_MODE).all(hoist));
        assert!(!hoist(min::HOIST_MODE - 1) && !hoist(max::HOIST_MODE + 1));
    }

    #[test]
    fn the_default_frame_is_the_papers_steel_ipe_300_on_upn_200_columns() {
        // The defaults are the model description's start values; docs/specification.md §2 names them.
        use crate::structure::section::{Material, Section};
        let portal = CraneParameters::default().portal;
        assert_eq!(portal.material, Material::STEEL);
        assert_eq!(portal.top_beam, Section::IPE_300);
        assert_eq!(portal.legs, Section::UPN_200);
        assert_eq!((portal.span, portal.height), (12.0, 6.0));
    }
}
