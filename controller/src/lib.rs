//! CraneDriveController: an FMI 2.0 Co-Simulation FMU of the gantry crane's drives, meant to
//! run in the loop with GantryCrane.fmu (its `trolley.mode = 3`, `gantry.mode = 3` inputs).
//! Per axis (trolley, gantry): a trapezoidal move profile, an input shaper (ZV or ZVD on the
//! pendulum frequency sqrt(g / r)), a PI speed controller with acceleration feed-forward and
//! load compensation, and a first-order drive lag with a force limit ([`axis`], [`shaper`]).
//!
//! The FMI plumbing is the workspace's `fmi2` crate: [`Controller`] implements its
//! [`fmi2::shell::Model`]; the crate `controller/fmu` invokes `fmi2::export_fmi2!` on it and
//! is the cdylib that goes into the FMU (this library has no exported symbols, so that the
//! packaging tool can link it beside GantryCrane). The variables are one table ([`variables::VARIABLES`]); the model description is
//! generated from it ([`model_description`]).

pub mod axis;
pub mod shaper;
pub mod variables;

use fmi2::shell::{Info, Model, Unit, Value, Variable};

use axis::{AxisParameters, AxisState, Measured, Profile};
use shaper::{Shaper, ShaperKind};

/// This build's guid (build.rs: a hash of the sources and the variable table).
pub const GUID: &str = env!("CONTROLLER_GUID");

/// The model description of this build.
pub fn model_description() -> String {
    fmi2::model_description::<Controller>()
}

const AXES: [&str; 2] = ["trolley", "gantry"];

/// The controller: parameters, inputs and state of both axes.
#[derive(Clone, Debug)]
pub struct Controller {
    g: f64,
    shaper_code: i32,
    shaper_damping: f64,
    dt: f64,
    axes: [AxisParameters; 2],
    measured: [Measured; 2],
    states: [AxisState; 2],
    hoist_length: f64,
    /// Cable tension and swing angles (inputs).
    tension: f64,
    theta: [f64; 2],
    /// The shaper designed at fmi2ExitInitializationMode (before: at the current inputs).
    shaper: Option<Shaper>,
    /// Whether the axes' start positions have been taken from the inputs (at the first step,
    /// when every master has set them).
    started: bool,
    time: f64,
}

impl Controller {
    fn start(name: &str) -> f64 {
        let v = variables::VARIABLES
            .iter()
            .find(|v| v.name == name)
            .unwrap_or_else(|| panic!("no variable {name}"));
        v.start
            .unwrap_or_else(|| panic!("{name} has no start value"))
    }

    fn axis_start(axis: &str) -> AxisParameters {
        let s = |field: &str| Self::start(&format!("{axis}.{field}"));
        AxisParameters {
            profile: Profile {
                distance: s("distance"),
                vmax: s("vmax"),
                amax: s("amax"),
                t_start: s("tStart"),
            },
            mass: s("mass"),
            kp: s("kp"),
            ki: s("ki"),
            kpos: s("kpos"),
            tau: s("tau"),
            force_max: s("forceMax"),
        }
    }

    /// The shaper for the current parameters and cable length.
    pub fn design_shaper(&self) -> Result<Shaper, String> {
        let kind = ShaperKind::from_code(self.shaper_code).ok_or_else(|| {
            format!(
                "shaper.type = {} is not a shaper code (0 none, 1 ZV, 2 ZVD)",
                self.shaper_code
            )
        })?;
        if self.hoist_length.is_nan() || self.hoist_length <= 0.0 {
            return Err(format!(
                "hoist.length = {} must be positive (the pendulum length)",
                self.hoist_length
            ));
        }
        let omega = (self.g / self.hoist_length).sqrt();
        Ok(Shaper::new(kind, omega, self.shaper_damping))
    }

    fn shaper_now(&self) -> Shaper {
        self.shaper
            .or_else(|| self.design_shaper().ok())
            .unwrap_or_else(|| Shaper::new(ShaperKind::None, 1.0, 0.0))
    }

    fn impulses(shaper: &Shaper) -> Vec<(f64, f64)> {
        shaper.impulses().collect()
    }

    /// The cable's pull on the trolley against +X and on the gantry against +Y: `-F e`, with
    /// the cable direction e from the reported swing angles
    /// (`theta_X = atan2(e_X, -e_Z)`, `theta_Y = atan2(e_Y, -e_Z)`).
    pub fn cable_loads(&self) -> [f64; 2] {
        let (tx, ty) = (self.theta[0].tan(), self.theta[1].tan());
        let norm = (1.0 + tx * tx + ty * ty).sqrt();
        [-self.tension * tx / norm, -self.tension * ty / norm]
    }

    /// Axis index and field of an axis variable's name.
    fn axis_field(name: &str) -> Option<(usize, &str)> {
        let (axis, field) = name.split_once('.')?;
        Some((AXES.iter().position(|a| *a == axis)?, field))
    }
}

impl Model for Controller {
    const INFO: Info = Info {
        model_name: "CraneDriveController",
        model_identifier: "CraneDriveController",
        description: "Drives of a gantry crane: per axis a move profile, an input shaper \
            (ZV / ZVD on sqrt(g / r)), PI speed control with load compensation, a first-order \
            drive lag and a force limit; acceleration commands out for GantryCrane.fmu",
        guid: GUID,
        generation_tool: "crane-drive-controller (fmi2 crate)",
        default_experiment: (0.0, 30.0, 0.01),
    };
    const VARIABLES: &'static [Variable] = &variables::VARIABLES;
    const UNITS: &'static [Unit] = &[
        Unit {
            name: "m",
            base: "m=\"1\"",
        },
        Unit {
            name: "s",
            base: "s=\"1\"",
        },
        Unit {
            name: "kg",
            base: "kg=\"1\"",
        },
        Unit {
            name: "N",
            base: "kg=\"1\" m=\"1\" s=\"-2\"",
        },
        Unit {
            name: "m/s",
            base: "m=\"1\" s=\"-1\"",
        },
        Unit {
            name: "m/s2",
            base: "m=\"1\" s=\"-2\"",
        },
        Unit {
            name: "1/s",
            base: "s=\"-1\"",
        },
        Unit {
            name: "1/s2",
            base: "s=\"-2\"",
        },
        Unit {
            name: "rad",
            base: "rad=\"1\"",
        },
    ];

    fn new() -> Self {
        Self {
            g: Self::start("g"),
            shaper_code: Self::start("shaper.type") as i32,
            shaper_damping: Self::start("shaper.damping"),
            dt: Self::start("controller.dt"),
            axes: AXES.map(Self::axis_start),
            measured: [Measured::default(); 2],
            states: [AxisState::default(); 2],
            hoist_length: Self::start("hoist.length"),
            tension: Self::start("cable.tension"),
            theta: [Self::start("payload.thetaX"), Self::start("payload.thetaY")],
            shaper: None,
            started: false,
            time: 0.0,
        }
    }

    fn get(&self, v: &Variable) -> Value {
        let real = Value::Real;
        match v.name {
            "g" => return real(self.g),
            "shaper.type" => return Value::Integer(self.shaper_code),
            "shaper.damping" => return real(self.shaper_damping),
            "controller.dt" => return real(self.dt),
            "hoist.length" => return real(self.hoist_length),
            "cable.tension" => return real(self.tension),
            "payload.thetaX" => return real(self.theta[0]),
            "payload.thetaY" => return real(self.theta[1]),
            "shaper.period" => {
                let omega_d = (self.g / self.hoist_length).sqrt()
                    * (1.0 - self.shaper_damping * self.shaper_damping).sqrt();
                return real(2.0 * std::f64::consts::PI / omega_d);
            }
            "shaper.duration" => return real(self.shaper_now().duration()),
            _ => {}
        }
        let (k, field) = Self::axis_field(v.name).expect("every variable is bound");
        let (p, m, s) = (&self.axes[k], &self.measured[k], &self.states[k]);
        let origin = if self.started { s.origin } else { m.position };
        let reference = || p.reference(&Self::impulses(&self.shaper_now()), origin, self.time);
        match field {
            "distance" => real(p.profile.distance),
            "vmax" => real(p.profile.vmax),
            "amax" => real(p.profile.amax),
            "tStart" => real(p.profile.t_start),
            "mass" => real(p.mass),
            "kp" => real(p.kp),
            "ki" => real(p.ki),
            "kpos" => real(p.kpos),
            "tau" => real(p.tau),
            "forceMax" => real(p.force_max),
            "sMeasured" => real(m.position),
            "vMeasured" => real(m.speed),
            "accelerationCmd" => real(p.acceleration_command(s)),
            "driveForce" => real(s.force),
            "loadForce" => real(s.load),
            "forceDemand" => real(s.demand),
            "sReference" => real(reference().0),
            "vReference" => real(reference().1),
            "vProfile" => real(p.profile.at(self.time).1),
            "limited" => Value::Boolean(p.limited(s.demand)),
            other => unreachable!("unbound variable field {other}"),
        }
    }

    fn set(&mut self, v: &Variable, value: Value) -> Result<(), String> {
        let x = value.number();
        match v.name {
            "g" => self.g = x,
            "shaper.type" => self.shaper_code = x as i32,
            "shaper.damping" => self.shaper_damping = x,
            "controller.dt" => self.dt = x,
            "hoist.length" => self.hoist_length = x,
            "cable.tension" => self.tension = x,
            "payload.thetaX" => self.theta[0] = x,
            "payload.thetaY" => self.theta[1] = x,
            name => {
                let (k, field) =
                    Self::axis_field(name).ok_or_else(|| format!("{name} cannot be set"))?;
                let (p, m) = (&mut self.axes[k], &mut self.measured[k]);
                let slot = match field {
                    "distance" => &mut p.profile.distance,
                    "vmax" => &mut p.profile.vmax,
                    "amax" => &mut p.profile.amax,
                    "tStart" => &mut p.profile.t_start,
                    "mass" => &mut p.mass,
                    "kp" => &mut p.kp,
                    "ki" => &mut p.ki,
                    "kpos" => &mut p.kpos,
                    "tau" => &mut p.tau,
                    "forceMax" => &mut p.force_max,
                    "sMeasured" => &mut m.position,
                    "vMeasured" => &mut m.speed,
                    _ => return Err(format!("{name} cannot be set")),
                };
                *slot = x;
            }
        }
        debug_assert_eq!(v.kind, value.kind());
        Ok(())
    }

    fn initialize(&mut self) -> Result<(), String> {
        // Ranges of single variables are checked at the set; what is left is the design.
        let shaper = self.design_shaper()?;
        self.states = [AxisState::default(); 2];
        self.started = false;
        self.shaper = Some(shaper);
        self.time = 0.0;
        Ok(())
    }

    fn do_step(&mut self, h: f64) -> Result<(), String> {
        let shaper = self.shaper.ok_or("the controller is not initialized")?;
        let impulses = Self::impulses(&shaper);
        let n = (h / self.dt - 1e-9).ceil().max(1.0);
        if n > 1e8 {
            return Err(format!(
                "communicationStepSize = {h} needs more than 1e8 internal steps of \
                 controller.dt = {}",
                self.dt
            ));
        }
        let n = n as usize;
        let dt = h / n as f64;
        if !self.started {
            for (state, measured) in self.states.iter_mut().zip(&self.measured) {
                state.origin = measured.position;
            }
            self.started = true;
        }
        let loads = self.cable_loads();
        for (m, load) in self.measured.iter_mut().zip(loads) {
            m.load = load;
        }
        let t0 = self.time;
        for i in 0..n {
            let t = t0 + i as f64 * dt;
            for k in 0..2 {
                self.axes[k].step(&mut self.states[k], &impulses, &self.measured[k], t, dt);
            }
        }
        self.time = t0 + h;
        Ok(())
    }

    fn time(&self) -> f64 {
        self.time
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn every_variable_is_bound_and_starts_at_its_start_value() {
        let c = Controller::new();
        for v in &variables::VARIABLES {
            let got = c.get(v);
            assert_eq!(got.kind(), v.kind, "{}", v.name);
            if let Some(start) = v.start {
                assert_eq!(got.number(), start, "{}", v.name);
                let mut d = c.clone();
                d.set(v, Value::of(v.kind, start)).expect(v.name);
                assert_eq!(d.get(v), got, "{}", v.name);
            }
        }
    }

    #[test]
    fn the_table_is_consistent() {
        use fmi2::shell::{Causality, Kind};
        let vars = &variables::VARIABLES;
        for (i, a) in vars.iter().enumerate() {
            for b in &vars[i + 1..] {
                assert_ne!(a.vr, b.vr, "{} {}", a.name, b.name);
                assert_ne!(a.name, b.name);
            }
            let settable = matches!(a.causality, Causality::Parameter | Causality::Input);
            assert_eq!(a.start.is_some(), settable, "{}", a.name);
            if let (Some(s), Some(lo)) = (a.start, a.min) {
                assert!(s >= lo, "{}", a.name);
            }
            if let (Some(s), Some(hi)) = (a.start, a.max) {
                assert!(s <= hi, "{}", a.name);
            }
            if let Some(u) = a.unit {
                assert!(Controller::UNITS.iter().any(|d| d.name == u), "{u}");
            }
            assert!(a.kind != Kind::Integer || a.start.is_none_or(|s| s.fract() == 0.0));
        }
    }

    #[test]
    fn the_model_description_carries_the_guid_and_every_variable() {
        let xml = model_description();
        assert!(xml.contains(&format!("guid=\"{GUID}\"")));
        assert!(xml.contains("modelIdentifier=\"CraneDriveController\""));
        for v in &variables::VARIABLES {
            assert!(xml.contains(&format!("name=\"{}\" valueReference=\"{}\"", v.name, v.vr)));
        }
    }
}
