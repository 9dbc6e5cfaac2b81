//! CraneDriveController: an FMI 2.0 Co-Simulation FMU of the gantry crane's drives, meant to
//! run in the loop with GantryCrane.fmu (its `trolley.mode = 3`, `gantry.mode = 3`,
//! `hoist.mode = 1` inputs). Per axis (trolley, gantry, hoist): a trapezoidal move profile, a
//! PI speed controller with acceleration feed-forward and load compensation, and a
//! first-order drive lag with a force limit ([`axis`]); trolley and gantry moves go through an
//! input shaper (ZV or ZVD on the pendulum frequency sqrt(g / r), its impulses placed in the
//! pendulum's phase while the hoist changes r: [`shaper`]).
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
use shaper::{PhaseClock, Shaper, ShaperKind, Taps};

/// This build's guid (build.rs: a hash of the sources and the variable table).
pub const GUID: &str = env!("CONTROLLER_GUID");

/// The model description of this build.
pub fn model_description() -> String {
    fmi2::model_description::<Controller>()
}

const AXES: [&str; 3] = ["trolley", "gantry", "hoist"];
/// The hoist's index in the axis arrays; its measured position is `hoist.length`.
const HOIST: usize = 2;

/// The controller: parameters, inputs and state of the three axes.
#[derive(Clone, Debug)]
pub struct Controller {
    g: f64,
    shaper_code: i32,
    shaper_damping: f64,
    /// `shaper.tracking`: 1 places the impulses in the pendulum's phase along the hoist's
    /// reference length, 0 keeps the delays of the length at initialization.
    shaper_tracking: i32,
    dt: f64,
    axes: [AxisParameters; 3],
    measured: [Measured; 3],
    states: [AxisState; 3],
    /// Cable tension, swing angles, the hoist's acceleration (inputs).
    tension: f64,
    theta: [f64; 2],
    hoist_acceleration: f64,
    /// The shaper designed at fmi2ExitInitializationMode (before: at the current inputs).
    shaper: Option<Shaper>,
    /// The pendulum's phase along the hoist's move (tracking and a hoist move only).
    clock: Option<PhaseClock>,
    /// The cable length the shaper was designed at (fmi2ExitInitializationMode).
    design_length: Option<f64>,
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
            // Only the hoist filters its load (trolley and gantry: the cable's pull as it is).
            load_tau: if axis == "hoist" { s("tauLoad") } else { 0.0 },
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
        let r = self.hoist_length();
        if r.is_nan() || r <= 0.0 {
            return Err(format!(
                "hoist.length = {r} must be positive (the pendulum length)"
            ));
        }
        let omega = (self.g / r).sqrt();
        Ok(Shaper::new(kind, omega, self.shaper_damping))
    }

    /// The measured cable length (`hoist.length`).
    fn hoist_length(&self) -> f64 {
        self.measured[HOIST].position
    }

    /// Checks the hoist's move against the cable length it starts from and makes the phase
    /// clock of the tracking shaper.
    pub fn design_clock(&self) -> Result<Option<PhaseClock>, String> {
        let r0 = self.hoist_length();
        let profile = self.axes[HOIST].profile;
        let lowest = variables::VARIABLES
            .iter()
            .find(|v| v.name == "hoist.length")
            .and_then(|v| v.min)
            .expect("hoist.length has a minimum");
        if r0 + profile.distance < lowest {
            return Err(format!(
                "hoist.distance = {} would take the cable from hoist.length = {r0} m to {} m: \
                 it must leave at least {lowest} m (hoist.distance in [{}, 1000])",
                profile.distance,
                r0 + profile.distance,
                lowest - r0
            ));
        }
        if self.shaper_tracking == 0 {
            return Ok(None);
        }
        Ok(PhaseClock::new(self.g, self.shaper_damping, r0, profile))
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

    /// The taps of axis `k` at `t`: the hoist's own move is not shaped.
    fn axis_taps(&self, k: usize, shaper: &Shaper, t: f64) -> Taps {
        if k == HOIST {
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
                let r = self.design_length.unwrap_or_else(|| self.hoist_length());
                (self.g / r).sqrt() * (1.0 - self.shaper_damping * self.shaper_damping).sqrt()
            }
        }
    }

    /// The cable's pull on the trolley against +X and on the gantry against +Y: `-F e`, with
    /// the cable direction e from the reported swing angles
    /// (`theta_X = atan2(e_X, -e_Z)`, `theta_Y = atan2(e_Y, -e_Z)`).
    pub fn cable_loads(&self) -> [f64; 2] {
        let (tx, ty) = (self.theta[0].tan(), self.theta[1].tan());
        let norm = (1.0 + tx * tx + ty * ty).sqrt();
        [-self.tension * tx / norm, -self.tension * ty / norm]
    }

    /// The hoist's load, the payload's pull along the cable in the +r (lowering) direction
    /// with the hoist at rest: `W = F + m r''`, from the measured tension F and the measured
    /// cable acceleration r'' (the crane's tension is `W - m_P r''`, MODEL.md §4). As the
    /// axes' loads act against the direction of travel, the hoist's is `-W`; the axis filters
    /// it (`hoist.tauLoad`).
    pub fn hoist_load(&self) -> f64 {
        -(self.tension + self.axes[HOIST].mass * self.hoist_acceleration)
    }

    /// Axis index and field of an axis variable's name (`hoist.length` is the hoist's
    /// `sMeasured`).
    fn axis_field(name: &str) -> Option<(usize, &str)> {
        if name == "hoist.length" {
            return Some((HOIST, "sMeasured"));
        }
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
            shaper_tracking: Self::start("shaper.tracking") as i32,
            dt: Self::start("controller.dt"),
            axes: AXES.map(Self::axis_start),
            measured: [
                Measured::default(),
                Measured::default(),
                Measured {
                    position: Self::start("hoist.length"),
                    ..Measured::default()
                },
            ],
            states: [AxisState::default(); 3],
            tension: Self::start("cable.tension"),
            theta: [Self::start("payload.thetaX"), Self::start("payload.thetaY")],
            hoist_acceleration: Self::start("hoist.aMeasured"),
            shaper: None,
            clock: None,
            design_length: None,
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
            "shaper.tracking" => return Value::Integer(self.shaper_tracking),
            "controller.dt" => return real(self.dt),
            "cable.tension" => return real(self.tension),
            "payload.thetaX" => return real(self.theta[0]),
            "payload.thetaY" => return real(self.theta[1]),
            "hoist.aMeasured" => return real(self.hoist_acceleration),
            "shaper.period" => {
                return real(2.0 * std::f64::consts::PI / self.omega_d(self.time));
            }
            "shaper.duration" => {
                let shaper = self.shaper_now();
                return real(match &self.clock {
                    Some(clock) => {
                        let taps = clock.taps(&shaper, self.time);
                        let last = taps.as_slice().last().expect("at least one tap");
                        self.time - last.time
                    }
                    None => shaper.duration(),
                });
            }
            _ => {}
        }
        let (k, field) = Self::axis_field(v.name).expect("every variable is bound");
        let (p, m, s) = (&self.axes[k], &self.measured[k], &self.states[k]);
        let origin = if self.started { s.origin } else { m.position };
        let reference = || {
            let taps = self.axis_taps(k, &self.shaper_now(), self.time);
            p.reference(taps.as_slice(), origin)
        };
        // The hoist reports its forces as the rope's pull (positive holding the payload,
        // the crane's drive.hoistForce), the opposite of its +r (lowering) axis direction.
        let sign = if k == HOIST { -1.0 } else { 1.0 };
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
            "tauLoad" => real(p.load_tau),
            "sMeasured" => real(m.position),
            "vMeasured" => real(m.speed),
            "accelerationCmd" => real(p.acceleration_command(s)),
            "driveForce" => real(sign * s.force),
            "loadForce" => real(sign * s.load),
            "forceDemand" => real(sign * s.demand),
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
            "shaper.tracking" => self.shaper_tracking = x as i32,
            "controller.dt" => self.dt = x,
            "hoist.aMeasured" => self.hoist_acceleration = x,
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
                    "tauLoad" => &mut p.load_tau,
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
        self.clock = self.design_clock()?;
        self.design_length = Some(self.hoist_length());
        self.states = [AxisState::default(); 3];
        self.started = false;
        self.shaper = Some(shaper);
        self.time = 0.0;
        Ok(())
    }

    fn do_step(&mut self, h: f64) -> Result<(), String> {
        let shaper = self.shaper.ok_or("the controller is not initialized")?;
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
        let [trolley, gantry] = self.cable_loads();
        let loads = [trolley, gantry, self.hoist_load()];
        for (m, load) in self.measured.iter_mut().zip(loads) {
            m.load = load;
        }
        if !self.started {
            // The axes start from where they are, their drives holding the load they find
            // (a hoist takes the payload's weight before its brake opens).
            for (state, measured) in self.states.iter_mut().zip(&self.measured) {
                state.origin = measured.position;
                state.force = measured.load;
                state.load = measured.load;
            }
            self.started = true;
        }
        let t0 = self.time;
        for i in 0..n {
            let t_end = t0 + i as f64 * dt + dt;
            let taps = self.taps(&shaper, t_end);
            for k in 0..3 {
                let taps = if k == HOIST {
                    Taps::identity(t_end)
                } else {
                    taps
                };
                self.axes[k].step(&mut self.states[k], taps.as_slice(), &self.measured[k], dt);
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

    fn var(name: &str) -> &'static Variable {
        variables::VARIABLES
            .iter()
            .find(|v| v.name == name)
            .unwrap_or_else(|| panic!("no variable {name}"))
    }

    fn set(c: &mut Controller, name: &str, x: f64) {
        let v = var(name);
        c.set(v, Value::of(v.kind, x)).expect(name);
    }

    fn get(c: &Controller, name: &str) -> f64 {
        c.get(var(name)).number()
    }

    /// The crane's hoist as the controller sees it, the payload hanging still (no swing, a
    /// rigid support): `F = m_P (g - r'')` with r'' the command held over each step, the
    /// length integrated exactly. Jacobi coupling at h = 0.01 s, as in the drive system.
    /// Returns (t, r, r', F, the controller's rope force, limited) after each step.
    fn hoist_rig(c: &mut Controller, t_end: f64) -> Vec<(f64, f64, f64, f64, f64, bool)> {
        let (m_p, g, h) = (400.0, 9.81, 0.01);
        let (mut r, mut rd) = (get(c, "hoist.length"), 0.0);
        set(c, "cable.tension", m_p * g);
        c.initialize().unwrap();
        let mut out = Vec::new();
        for k in 0..(t_end / h).round() as usize {
            let a = get(c, "hoist.accelerationCmd");
            c.do_step(h).unwrap();
            r += rd * h + 0.5 * a * h * h;
            rd += a * h;
            let tension = m_p * (g - a);
            set(c, "hoist.length", r);
            set(c, "hoist.vMeasured", rd);
            set(c, "hoist.aMeasured", a);
            set(c, "cable.tension", tension);
            let limited = c.get(var("hoist.limited")) == Value::Boolean(true);
            out.push((
                (k + 1) as f64 * h,
                r,
                rd,
                tension,
                get(c, "hoist.driveForce"),
                limited,
            ));
        }
        out
    }

    #[test]
    fn the_hoist_lowers_on_its_profile_and_holds_the_payloads_weight() {
        let mut c = Controller::new();
        set(&mut c, "hoist.distance", 2.0);
        set(&mut c, "hoist.vmax", 0.2);
        set(&mut c, "hoist.amax", 0.2);
        let run = hoist_rig(&mut c, 20.0);
        let profile = c.axes[HOIST].profile;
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
        assert!((get(&c, "hoist.loadForce") - 3924.0).abs() < 1e-9);
        assert!((get(&c, "hoist.sReference") - 7.0).abs() < 1e-12);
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
        let mut c = Controller::new();
        set(&mut c, "hoist.distance", -2.0);
        set(&mut c, "hoist.vmax", 0.5);
        set(&mut c, "hoist.amax", 0.5);
        set(&mut c, "hoist.forceMax", 4024.0);
        let run = hoist_rig(&mut c, 30.0);
        let max_force = run.iter().map(|r| r.4).fold(0.0, f64::max);
        assert!(max_force <= 4024.0 + 1e-9, "{max_force}");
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
        let mut c = Controller::new();
        set(&mut c, "hoist.distance", -2.0);
        set(&mut c, "hoist.vmax", 0.5);
        set(&mut c, "hoist.amax", 0.5);
        set(&mut c, "hoist.forceMax", 4024.0);
        set(&mut c, "hoist.kpos", 0.5);
        let &(_, r, _, _, _, _) = hoist_rig(&mut c, 30.0).last().unwrap();
        assert!((r - 3.0).abs() < 1e-2, "{r}");
    }

    #[test]
    fn a_hoist_move_past_the_cable_length_is_refused_naming_it() {
        let mut c = Controller::new();
        set(&mut c, "hoist.distance", -6.0);
        let e = c.initialize().unwrap_err();
        assert!(
            e.contains("hoist.distance = -6") && e.contains("[-4.99, 1000]"),
            "{e}"
        );
    }
}
