//! Every parameter of the crane model (INTERFACE.md), with the defaults of MODEL.md and
//! validation that names the public variable and its allowed range.

use super::error::{check_finite, check_non_negative, check_positive, ModelError};
use super::structures::PortalParameters;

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
}

impl MotionMode {
    /// The mode with integer code `code`, or an error naming `name` and the allowed codes.
    pub fn from_code(name: &str, code: i32) -> Result<Self, ModelError> {
        match code {
            0 => Ok(MotionMode::None),
            1 => Ok(MotionMode::Trapezoid),
            2 => Ok(MotionMode::ConstantSpeedThenStop),
            3 => Ok(MotionMode::Input),
            _ => Err(ModelError::parameter(
                name,
                code,
                "0 (none), 1 (trapezoid), 2 (constant speed then stop) or 3 (input)",
            )),
        }
    }
}

/// Which payload equations are integrated (MODEL.md §4).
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
                "payload.model",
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
}

impl HoistMode {
    /// The mode with integer code `code` (`hoist.mode`).
    pub fn from_code(code: i32) -> Result<Self, ModelError> {
        match code {
            0 => Ok(HoistMode::ConstantRate),
            1 => Ok(HoistMode::Input),
            _ => Err(ModelError::parameter(
                "hoist.mode",
                code,
                "0 (constant rate) or 1 (input)",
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
    /// Test switch, not a user option: lag the payload's cable force from the last iterate
    /// instead of putting its inertia in the implicit solve, to show why MODEL.md §7 forbids it.
    pub explicit_payload_inertia: bool,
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
    /// Length at which the hoist stops \[m\].
    pub min_length: f64,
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
    pub trolley: DriveProfile,
    pub gantry: DriveProfile,
    pub payload: PayloadParameters,
    pub hoist: HoistParameters,
    pub options: ModelOptions,
    pub solver: SolverParameters,
}

impl Default for CraneParameters {
    /// The INTERFACE.md defaults: 3D frame, Table 1 V2 trolley, Table 2 gantry, 400 kg payload.
    fn default() -> Self {
        Self {
            portal: PortalParameters::default(),
            damping: DampingParameters {
                ratio: 0.03,
                modes: [1, 2],
                by_frequency: false,
                frequencies: [1.0, 10.0],
            },
            gravity: 9.81,
            trolley_mass: 10.0,
            trolley: DriveProfile {
                mode: MotionMode::Trapezoid,
                start: 0.0,
                end: 12.0,
                max_speed: 2.0,
                acceleration: 1.0,
                deceleration: 1.0,
                start_time: 0.0,
            },
            gantry: DriveProfile {
                mode: MotionMode::Trapezoid,
                start: 0.0,
                end: 9.6,
                max_speed: 1.2,
                acceleration: 0.3,
                deceleration: 0.3,
                start_time: 0.0,
            },
            payload: PayloadParameters {
                mass: 400.0,
                model: PayloadModel::Nonlinear,
                initial_angle: [0.0, 0.0],
                initial_rate: [0.0, 0.0],
            },
            hoist: HoistParameters {
                mode: HoistMode::ConstantRate,
                length0: 5.0,
                rate0: -0.05,
                min_length: 0.5,
            },
            options: ModelOptions {
                convective_terms: true,
                gantry_inertia: true,
                self_weight: false,
                initial_equilibrium: true,
            },
            solver: SolverParameters {
                dt: 0.01,
                max_iterations: 20,
                tolerance: 1e-10,
                rho_inf: 0.9,
                explicit_payload_inertia: false,
            },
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
        let d = &self.damping;
        check_non_negative("damping.ratio", d.ratio)?;
        if d.ratio >= 1.0 {
            return Err(ModelError::parameter(
                "damping.ratio",
                d.ratio,
                "a ratio in [0, 1)",
            ));
        }
        for (name, m) in ["damping.mode1", "damping.mode2"].iter().zip(d.modes) {
            if !(1..=100).contains(&m) {
                return Err(ModelError::parameter(
                    *name,
                    m,
                    "a mode number from 1 to 100",
                ));
            }
        }
        if d.modes[0] == d.modes[1] {
            return Err(ModelError::parameter(
                "damping.mode2",
                d.modes[1],
                "a mode other than damping.mode1",
            ));
        }
        if d.by_frequency {
            check_positive("damping.freq1", d.frequencies[0])?;
            check_positive("damping.freq2", d.frequencies[1])?;
            if d.frequencies[0] == d.frequencies[1] {
                return Err(ModelError::parameter(
                    "damping.freq2",
                    d.frequencies[1],
                    "a frequency other than damping.freq1",
                ));
            }
        }
        check_positive("g", self.gravity)?;
        check_positive("trolley.mass", self.trolley_mass)?;
        self.trolley.validate("trolley", ["s0", "s1"])?;
        self.gantry.validate("gantry", ["y0", "y1"])?;
        let span = self.portal.span;
        for (name, s) in [
            ("trolley.s0", self.trolley.start),
            ("trolley.s1", self.trolley.end),
        ] {
            if !(0.0..=span).contains(&s) {
                return Err(ModelError::parameter(
                    name,
                    s,
                    format!("a position on the top beam, 0 to frame.L = {span} m"),
                ));
            }
        }
        let p = &self.payload;
        check_non_negative("payload.mass", p.mass)?;
        let names = ["payload.theta0X", "payload.theta0Y"];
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
        check_finite("payload.omega0X", p.initial_rate[0])?;
        check_finite("payload.omega0Y", p.initial_rate[1])?;
        let h = &self.hoist;
        check_positive("hoist.length0", h.length0)?;
        check_finite("hoist.rate0", h.rate0)?;
        check_positive("hoist.minLength", h.min_length)?;
        if h.min_length > h.length0 {
            return Err(ModelError::parameter(
                "hoist.minLength",
                h.min_length,
                format!("a length up to hoist.length0 = {} m", h.length0),
            ));
        }
        if self.portal.planar {
            self.check_planar()?;
        }
        let s = &self.solver;
        check_positive("solver.dt", s.dt)?;
        if s.dt < MIN_DT {
            return Err(ModelError::parameter(
                "solver.dt",
                s.dt,
                format!("an internal step of at least {MIN_DT} s"),
            ));
        }
        if !(1..=1000).contains(&s.max_iterations) {
            return Err(ModelError::parameter(
                "solver.maxIterations",
                s.max_iterations,
                "an integer from 1 to 1000",
            ));
        }
        check_positive("solver.tolerance", s.tolerance)?;
        if !(0.0..=1.0).contains(&s.rho_inf) {
            return Err(ModelError::parameter(
                "solver.rhoInf",
                s.rho_inf,
                "a spectral radius from 0 to 1 (1 = average acceleration, no numerical damping)",
            ));
        }
        Ok(())
    }

    /// MODEL.md §2: in planar mode gantry motion or an out-of-plane swing is an error.
    fn check_planar(&self) -> Result<(), ModelError> {
        let moving = match self.gantry.mode {
            MotionMode::None => false,
            MotionMode::Input => true,
            _ => self.gantry.end != self.gantry.start,
        };
        if moving {
            return Err(ModelError::parameter(
                "gantry.mode",
                self.gantry.mode as i32,
                "0 (none), or a profile with gantry.y1 = gantry.y0, when options.planar is on",
            ));
        }
        let p = &self.payload;
        if p.initial_angle[1] != 0.0 {
            return Err(ModelError::parameter(
                "payload.theta0Y",
                p.initial_angle[1],
                "0 when options.planar is on",
            ));
        }
        if p.initial_rate[1] != 0.0 {
            return Err(ModelError::parameter(
                "payload.omega0Y",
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
}
