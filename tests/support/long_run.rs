//! The long run of issue 6: the crane in input mode under a seeded, bounded random drive signal
//! (trolley moves between random targets, now and then into an end stop; the hoist between
//! random lengths, now and then down to hoist.minLength, and rarely paid out faster than free
//! fall so that the cable goes slack), then an anti-sway stop and a rest, checked at every
//! communication step:
//!
//! - every output finite;
//! - each flag raised exactly when its condition holds, computed independently from the outputs;
//! - each alarm's message logged once per episode (a run of steps with the flag raised);
//! - the mechanical energy below E(0) plus the positive work the drives put in;
//! - after the rest, mid-span deflection and base reactions equal to a fresh crane's static
//!   equilibrium at the same trolley position and cable length.
//!
//! Used by `tests/long_run.rs` (bounded, in CI) and `examples/long_run.rs` (`scripts/long-run`).

use gantry_crane::model::parameters::{HoistMode, MotionMode};
use gantry_crane::model::{Crane, CraneInputs, CraneOutputs, CraneParameters};

/// The communication step and the internal step [s].
pub const H: f64 = 0.01;
/// Cable lengths the random signal stays within (hoist.minLength is its lower limit) [m].
pub const CABLE_MIN: f64 = 0.5;
pub const CABLE_MAX: f64 = 8.0;
/// Largest trolley speed and acceleration the signal commands [m/s, m/s^2].
pub const TROLLEY_VMAX: f64 = 1.5;
pub const TROLLEY_AMAX: f64 = 1.0;
/// Largest hoist rate and acceleration of ordinary moves [m/s, m/s^2].
pub const HOIST_VMAX: f64 = 0.4;
pub const HOIST_AMAX: f64 = 0.3;
/// The slack-cable kick: paying out at this acceleration (more than g) for KICK_STEPS steps.
pub const KICK_ACCELERATION: f64 = 12.0;
pub const KICK_STEPS: usize = 3;
/// Length of the anti-sway stop and of the rest after it [s].
pub const SETTLE: f64 = 60.0;
pub const REST: f64 = 60.0;

/// What a long run measured.
#[derive(Clone, Debug, Default)]
pub struct Report {
    pub steps: usize,
    pub simulated: f64,
    /// Largest mechanical energy above its value at t = 0, and the bound there [J].
    pub max_energy_rise: f64,
    pub bound_at_max: f64,
    /// Smallest margin bound - (E - E0) over the run [J].
    pub min_margin: f64,
    pub min_margin_time: f64,
    /// E0 + W - E at the end: the energy damping took out (W the signed drive work) [J].
    pub dissipated: f64,
    /// Smallest E0 + W - E over the run [J] (the dissipation so far).
    pub min_dissipated: f64,
    /// Positive drive work over the run [J].
    pub positive_work: f64,
    /// Smallest dissipation so far as a share of the positive work so far.
    pub min_dissipated_share: f64,
    /// The trapezoid of the power sampled at the communication points less the drives' account
    /// of their work, at the end [J].
    pub sampled_work_error: f64,
    /// Rising edges (episodes) of each flag and the steps it was raised.
    pub end_stop_episodes: usize,
    pub end_stop_steps: usize,
    pub slack_episodes: usize,
    pub slack_steps: usize,
    pub min_length_episodes: usize,
    pub min_length_steps: usize,
    pub not_converged_steps: usize,
    pub coarse_steps: usize,
    /// Logged messages of each alarm.
    pub end_stop_messages: usize,
    pub slack_messages: usize,
    pub min_length_messages: usize,
    /// Steps with the slack flag raised while the tension at the communication point is not
    /// negative (the cable was slack only at an earlier internal step of that step).
    pub slack_flag_with_taut_output: usize,
    /// Mismatches between a flag and its condition (must be empty).
    pub mismatches: Vec<String>,
    /// Largest |theta| of the swing at the end of the anti-sway stop and of the rest [rad].
    pub swing_after_settle: f64,
    pub swing_at_end: f64,
    /// Relative differences from a fresh crane's static equilibrium at the end.
    pub equilibrium_midspan_z: f64,
    pub equilibrium_base_rz: f64,
    pub equilibrium_base_rx: f64,
    pub equilibrium_moment: f64,
    /// |base.Rz| difference of the last two steps, relative: the alternating-sign ringing.
    pub ringing_base_rz: f64,
    /// Trolley position and cable length of that comparison.
    pub final_s: f64,
    pub final_length: f64,
    pub max_swing: f64,
    pub min_tension: f64,
    pub max_tension: f64,
}

/// The crane of the long run: 3D frame, trolley and hoist in input mode, the gantry at rest
/// (so the gantry's frame is inertial and the energy balance has no fictitious forces).
pub fn parameters() -> CraneParameters {
    let mut p = CraneParameters::default();
    p.trolley.mode = MotionMode::Input;
    p.trolley.start = 3.0;
    p.gantry.mode = MotionMode::None;
    p.hoist.mode = HoistMode::Input;
    p.hoist.length0 = 5.0;
    p.hoist.min_length = CABLE_MIN;
    p.solver.dt = H;
    p
}

/// xorshift64*: small and deterministic.
pub struct Rng(pub u64);

impl Rng {
    pub fn next(&mut self) -> u64 {
        self.0 ^= self.0 >> 12;
        self.0 ^= self.0 << 25;
        self.0 ^= self.0 >> 27;
        self.0.wrapping_mul(0x2545_f491_4f6c_dd1d)
    }
    /// Uniform in [a, b).
    pub fn uniform(&mut self, a: f64, b: f64) -> f64 {
        a + (b - a) * (self.next() >> 11) as f64 / (1u64 << 53) as f64
    }
    pub fn chance(&mut self, p: f64) -> bool {
        self.uniform(0.0, 1.0) < p
    }
}

/// A move of one drive to a target with a speed and an acceleration limit: the acceleration
/// that tracks the braking curve v = sqrt(2 a d), clipped to +-a (bounded, piecewise smooth).
#[derive(Clone, Copy, Debug)]
struct Move {
    target: f64,
    speed: f64,
    accel: f64,
    /// Steps left before the move is given up (a target past an end stop is never reached).
    left: usize,
}

impl Move {
    fn command(&self, x: f64, v: f64) -> f64 {
        let d = self.target - x;
        let v_des = d.signum() * self.speed.min((2.0 * self.accel * d.abs()).sqrt());
        ((v_des - v) / (4.0 * H)).clamp(-self.accel, self.accel)
    }
    /// Close to the target and slow (braked to rest within a step at most 2 m/s^2), or timed out.
    fn arrived(&mut self, x: f64, v: f64) -> bool {
        self.left = self.left.saturating_sub(1);
        ((self.target - x).abs() < 5e-3 && v.abs() < 2e-2) || self.left == 0
    }
}

/// The random drive signal: trolley and hoist moves with dwells, occasional end stops, hoist
/// minimum and slack kicks.
pub struct Signal {
    rng: Rng,
    span: f64,
    trolley: Option<Move>,
    trolley_dwell: f64,
    hoist: Option<Move>,
    hoist_dwell: f64,
    kick: usize,
}

impl Signal {
    pub fn new(seed: u64, span: f64) -> Self {
        Self {
            rng: Rng(seed.wrapping_mul(0x9e37_79b9_7f4a_7c15) | 1),
            span,
            trolley: None,
            trolley_dwell: 0.0,
            hoist: None,
            hoist_dwell: 0.0,
            kick: 0,
        }
    }

    /// The inputs for the next communication step from the outputs now and the swing rate
    /// (the trolley drive damps the swing as an anti-sway drive does, c theta_d with
    /// c = 2 zeta sqrt(g r), zeta = 0.2; without it an undamped pendulum under random moves
    /// gathers swing without end, as a real one would).
    pub fn inputs(&mut self, o: &CraneOutputs, theta_rate: f64, g: f64) -> CraneInputs {
        let r = &mut self.rng;
        // Trolley: a new move after each dwell; one in eight aims past an end stop.
        if self.trolley.is_none() {
            self.trolley_dwell -= H;
            if self.trolley_dwell <= 0.0 {
                let target = if r.chance(0.125) {
                    if r.chance(0.5) {
                        -1.0
                    } else {
                        self.span + 1.0
                    }
                } else {
                    r.uniform(0.5, self.span - 0.5)
                };
                self.trolley = Some(Move {
                    target,
                    speed: r.uniform(0.2, TROLLEY_VMAX),
                    accel: r.uniform(0.1, TROLLEY_AMAX),
                    left: r.uniform(200.0, 4000.0) as usize,
                });
            }
        }
        let sway = 2.0 * 0.2 * (g * o.hoist_length).sqrt() * theta_rate;
        let mut trolley = 0.0;
        if let Some(m) = self.trolley.as_mut() {
            if m.arrived(o.trolley_s, o.trolley_v) {
                self.trolley = None;
                self.trolley_dwell = r.uniform(0.0, 8.0);
                trolley = -o.trolley_v / H;
            } else {
                trolley = m.command(o.trolley_s, o.trolley_v);
            }
        }
        let trolley = (trolley + sway).clamp(-TROLLEY_AMAX, TROLLEY_AMAX);
        // Hoist: moves between random lengths; one in three down to the minimum; rare slack kicks.
        if self.kick == 0 && self.hoist.is_none() {
            self.hoist_dwell -= H;
            if self.hoist_dwell <= 0.0 {
                let target = if r.chance(1.0 / 3.0) {
                    0.0
                } else {
                    r.uniform(1.0, CABLE_MAX - 1.0)
                };
                self.hoist = Some(Move {
                    target,
                    speed: r.uniform(0.1, HOIST_VMAX),
                    accel: r.uniform(0.05, HOIST_AMAX),
                    left: 12_000,
                });
            }
        }
        let at_min = o.hoist_length <= CABLE_MIN && o.hoist_rate == 0.0;
        let hoist = if self.kick > 0 {
            self.kick -= 1;
            KICK_ACCELERATION
        } else if o.hoist_length < CABLE_MAX - 1.5 && o.hoist_rate.abs() < 0.5 && r.chance(2e-4) {
            self.kick = KICK_STEPS - 1;
            self.hoist = None;
            self.hoist_dwell = r.uniform(0.0, 4.0);
            KICK_ACCELERATION
        } else if let Some(m) = self.hoist.as_mut() {
            let reached_min = m.target < CABLE_MIN && at_min && r.chance(0.02);
            if m.arrived(o.hoist_length, o.hoist_rate) || reached_min {
                self.hoist = None;
                self.hoist_dwell = r.uniform(0.0, 5.0);
                -o.hoist_rate / H
            } else {
                m.command(o.hoist_length, o.hoist_rate)
            }
        } else {
            // After a kick or a dwell: brake to rest (harder than an ordinary move).
            (-o.hoist_rate / H).clamp(-2.0, 2.0)
        };
        CraneInputs {
            trolley_acceleration: trolley,
            gantry_acceleration: 0.0,
            hoist_acceleration: hoist,
            ..CraneInputs::default()
        }
    }
}

/// The stop at the end: the trolley acceleration c theta_d - k_v v - k_s (s - s*) (c = 2 zeta
/// sqrt(g r)) damps the swing r theta_dd + g theta = -a while it brings the trolley to rest at s*;
/// the hoist goes to rest at r* the same way.
fn stop_at_rest(o: &CraneOutputs, theta_rate: f64, g: f64) -> CraneInputs {
    let c = 2.0 * 0.7 * (g * o.hoist_length).sqrt();
    let (s_rest, r_rest) = (4.7, 4.0);
    let trolley = c * theta_rate - 0.5 * o.trolley_v - 0.1 * (o.trolley_s - s_rest);
    let hoist = -0.9 * o.hoist_rate - 0.2 * (o.hoist_length - r_rest);
    CraneInputs {
        trolley_acceleration: trolley.clamp(-0.5, 0.5),
        gantry_acceleration: 0.0,
        hoist_acceleration: hoist.clamp(-0.3, 0.3),
        ..CraneInputs::default()
    }
}

/// Counts a flag's episodes and steps.
#[derive(Default)]
struct Episodes {
    raised: bool,
    episodes: usize,
    steps: usize,
}

impl Episodes {
    fn record(&mut self, flag: bool) {
        if flag {
            self.steps += 1;
            if !self.raised {
                self.episodes += 1;
            }
        }
        self.raised = flag;
    }
}

fn all_finite(o: &CraneOutputs) -> bool {
    let v = [
        o.midspan_x,
        o.midspan_y,
        o.midspan_z,
        o.midspan_moment,
        o.midspan_lateral_moment,
        o.midspan_axial_force,
        o.midspan_stress,
        o.trolley_s,
        o.trolley_v,
        o.trolley_a,
        o.gantry_y,
        o.gantry_v,
        o.gantry_a,
        o.hoist_length,
        o.hoist_rate,
        o.hoist_acceleration,
        o.payload_theta_x,
        o.payload_theta_y,
        o.payload_x,
        o.payload_y,
        o.payload_z,
        o.cable_tension,
        o.contact_fx,
        o.contact_fy,
        o.contact_fz,
        o.drive_trolley_force,
        o.drive_gantry_force,
        o.drive_hoist_force,
        o.base_rx,
        o.base_ry,
        o.base_rz,
        o.max_midspan_z,
        o.max_swing,
        o.max_tension,
        o.max_stress,
    ];
    v.iter().all(|x| x.is_finite())
}

/// Runs `duration` seconds of random drive, then the anti-sway stop and the rest; `observe` sees
/// the inputs before and the outputs after every communication step (to run another copy in
/// lockstep, say through the FMI).
pub fn run(
    seed: u64,
    duration: f64,
    mut observe: impl FnMut(usize, &CraneInputs, &Crane),
) -> Report {
    let p = parameters();
    let span = p.portal.span;
    let mut crane = Crane::new(&p).expect("long-run parameters are valid");
    let mut signal = Signal::new(seed, span);
    let mut report = Report {
        min_margin: f64::INFINITY,
        min_dissipated: f64::INFINITY,
        min_dissipated_share: f64::INFINITY,
        min_tension: f64::INFINITY,
        ..Report::default()
    };
    let e0 = crane.energy().total();
    let (mut positive_work, mut work) = (0.0, 0.0);
    let (mut end_stop, mut slack, mut min_length) = (
        Episodes::default(),
        Episodes::default(),
        Episodes::default(),
    );
    let random_steps = (duration / H).round() as usize;
    let settle_steps = (SETTLE / H).round() as usize;
    let rest_steps = (REST / H).round() as usize;
    let total = random_steps + settle_steps + rest_steps;
    let mut theta_prev = crane.outputs().payload_theta_x;
    let mut previous = *crane.outputs();
    let mut theta_rate = 0.0;
    for k in 0..total {
        let before = *crane.outputs();
        let power_before = crane.drive_power();
        let inputs = if k < random_steps {
            signal.inputs(&before, theta_rate, p.gravity)
        } else {
            stop_at_rest(&before, theta_rate, p.gravity)
        };
        crane.set_inputs(inputs).unwrap();
        // From the master's point k H, as the FMU steps (so the two agree bit for bit).
        crane
            .do_step_from(k as f64 * H, H)
            .unwrap_or_else(|e| panic!("step {k}: {e}"));
        let o = *crane.outputs();
        observe(k, &inputs, &crane);
        if k + 1 < total {
            previous = o;
        }
        let t = (k + 1) as f64 * H;
        theta_rate = (o.payload_theta_x - theta_prev) / H;
        theta_prev = o.payload_theta_x;
        if !all_finite(&o) {
            report
                .mismatches
                .push(format!("t = {t}: a non-finite output"));
        }
        // Flags against their conditions, from the outputs alone.
        let at_end = o.trolley_s == 0.0 || o.trolley_s == span;
        let at_min = o.hoist_length <= p.hoist.min_length && o.hoist_rate == 0.0;
        if o.flag_end_stop != at_end {
            report.mismatches.push(format!(
                "t = {t}: flag.endStop = {} at trolley.s = {}",
                o.flag_end_stop, o.trolley_s
            ));
        }
        if o.flag_min_length != at_min {
            report.mismatches.push(format!(
                "t = {t}: flag.minLength = {} at hoist.length = {}, rate {}",
                o.flag_min_length, o.hoist_length, o.hoist_rate
            ));
        }
        if o.cable_tension < 0.0 && !o.flag_slack_cable {
            report.mismatches.push(format!(
                "t = {t}: cable.tension = {} without flag.slackCable",
                o.cable_tension
            ));
        }
        if o.flag_slack_cable && o.cable_tension >= 0.0 {
            report.slack_flag_with_taut_output += 1;
        }
        let period = 2.0 * std::f64::consts::PI * (o.hoist_length / p.gravity).sqrt();
        if o.flag_coarse_step != (H > 0.1 * period) {
            report
                .mismatches
                .push(format!("t = {t}: flag.coarseStep = {}", o.flag_coarse_step));
        }
        end_stop.record(o.flag_end_stop);
        slack.record(o.flag_slack_cable);
        min_length.record(o.flag_min_length);
        report.not_converged_steps += o.flag_not_converged as usize;
        report.coarse_steps += o.flag_coarse_step as usize;
        for event in crane.take_events() {
            let m = &event.message;
            if m.contains("end stop") {
                report.end_stop_messages += 1;
            } else if m.contains("slack") {
                report.slack_messages += 1;
            } else if m.contains("minimum length") {
                report.min_length_messages += 1;
            } else {
                report
                    .mismatches
                    .push(format!("t = {t}: unexpected event {m}"));
            }
        }
        // Energy: E - E0 <= the work the drives put in, bounded above by the upper sum of the
        // power's positive part (the larger end value of each step).
        let (p0, p1) = (power_before, crane.drive_power());
        positive_work += H * p0.max(p1).max(0.0);
        work += 0.5 * H * (p0 + p1);
        let rise = crane.energy().total() - e0;
        let margin = positive_work - rise;
        if margin < report.min_margin {
            report.min_margin = margin;
            report.min_margin_time = t;
        }
        if rise > report.max_energy_rise {
            report.max_energy_rise = rise;
            report.bound_at_max = positive_work;
        }
        if margin < 0.0 {
            report.mismatches.push(format!(
                "t = {t}: energy rise {rise} J above the drives' positive work {positive_work} J"
            ));
        }
        // The tighter bound, by the signed work: what the drives put in less what the crane
        // holds is what was dissipated so far, which never falls below zero. The work is the
        // drives' own account (`*.work`, integrated over every internal step from the power
        // just after each input change): the trapezoid of the power sampled here takes its
        // value before the change, off by H/2 times the jump at every step (the inputs change
        // at every step), which for seed 3 put it 0.46 J below the energy at t = 8.6 s.
        let account = o.trolley_work + o.gantry_work + o.hoist_work;
        let dissipated_so_far = account - rise;
        report.min_dissipated = report.min_dissipated.min(dissipated_so_far);
        report.min_dissipated_share = report
            .min_dissipated_share
            .min(dissipated_so_far / positive_work.max(1.0));
        // Not to round-off: the discrete energy of generalized-alpha follows the exact one only
        // to the integration's accuracy, and while little has been dissipated yet that shows.
        // Measured over seeds 1-8 (600 s): at worst -1.0e-4 of the positive work (seed 3,
        // t = 8.6 s, -0.92 J), -1.9e-6 (seed 8), positive for the others; allowed -2e-4.
        // Closing the account to 1e-4 is issue 22's.
        if dissipated_so_far < -DISSIPATION_TOLERANCE * positive_work.max(1.0) {
            report.mismatches.push(format!(
                "t = {t}: energy rise {rise} J above the drives' signed work {account} J"
            ));
        }
        report.max_swing = report.max_swing.max(o.payload_theta_x.abs());
        report.min_tension = report.min_tension.min(o.cable_tension);
        report.max_tension = report.max_tension.max(o.cable_tension);
        // Largest swing in the last 5 s of the stop and of the rest.
        let settled = random_steps + settle_steps;
        if (settled.saturating_sub(500)..settled).contains(&k) {
            report.swing_after_settle = report.swing_after_settle.max(o.payload_theta_x.abs());
        }
        if k + 500 >= total {
            report.swing_at_end = report.swing_at_end.max(o.payload_theta_x.abs());
        }
    }
    report.steps = total;
    report.simulated = total as f64 * H;
    report.positive_work = positive_work;
    let o = crane.outputs();
    let account = o.trolley_work + o.gantry_work + o.hoist_work;
    report.dissipated = e0 + account - crane.energy().total();
    report.sampled_work_error = work - account;
    // Rayleigh damping and the integrator's numerical damping take energy, never give it: what
    // the drives put in and the crane no longer holds was dissipated, to the accuracy the
    // running check above allows at every step (seed 3 over 20 s ends at -0.39 J, -1e-4 of the
    // 3920 J of positive work, where a check without that allowance failed).
    if report.dissipated < -DISSIPATION_TOLERANCE * positive_work.max(1.0) {
        report.mismatches.push(format!(
            "dissipated energy {} J < 0 at the end: the crane made energy (work {account} J)",
            report.dissipated
        ));
    }
    report.end_stop_episodes = end_stop.episodes;
    report.end_stop_steps = end_stop.steps;
    report.slack_episodes = slack.episodes;
    report.slack_steps = slack.steps;
    report.min_length_episodes = min_length.episodes;
    report.min_length_steps = min_length.steps;

    // No drift of the static equilibrium: a fresh crane at rest at the same place.
    let o = *crane.outputs();
    let mut fresh = p;
    fresh.trolley.mode = MotionMode::None;
    fresh.trolley.start = o.trolley_s;
    fresh.hoist.mode = HoistMode::ConstantRate;
    fresh.hoist.length0 = o.hoist_length;
    fresh.hoist.rate0 = 0.0;
    let statics = *Crane::new(&fresh).unwrap().outputs();
    let rel = |a: f64, b: f64| (a - b).abs() / b.abs();
    report.final_s = o.trolley_s;
    report.final_length = o.hoist_length;
    report.equilibrium_midspan_z = rel(o.midspan_z, statics.midspan_z);
    // The reactions contain accelerations, which carry the average-acceleration rule's
    // undamped alternating-sign ringing of the stiffest modes (docs/model.md): compare the mean
    // of the last two steps, which cancels it; displacements and moments carry none.
    let mean = |a: f64, b: f64| 0.5 * (a + b);
    report.equilibrium_base_rz = rel(mean(previous.base_rz, o.base_rz), statics.base_rz);
    report.equilibrium_moment = rel(o.midspan_moment, statics.midspan_moment);
    // base.Rx is zero at rest: relative to the vertical reaction.
    report.equilibrium_base_rx =
        (mean(previous.base_rx, o.base_rx) - statics.base_rx).abs() / statics.base_rz.abs();
    report.ringing_base_rz = (o.base_rz - previous.base_rz).abs() / statics.base_rz.abs();
    report
}

impl Report {
    /// The figures, one per line.
    pub fn print(&self, wall: std::time::Duration) {
        println!(
            "simulated            {:.0} s in {} steps of {H} s",
            self.simulated, self.steps
        );
        println!(
            "wall time            {:.2} s ({:.0}x real time)",
            wall.as_secs_f64(),
            self.simulated / wall.as_secs_f64()
        );
        println!(
            "energy               max rise {:.1} J over E(0); positive drive work then {:.1} J; \
             smallest margin {:.2} J (t = {} s); drive work {:.1} J in all; dissipated {:.1} J \
             (smallest on the way {:.3e} J, {:.1e} of the positive work then); the sampled power's trapezoid {:+.2} J off the \
             drives' account",
            self.max_energy_rise,
            self.bound_at_max,
            self.min_margin,
            self.min_margin_time,
            self.positive_work,
            self.dissipated,
            self.min_dissipated,
            self.min_dissipated_share,
            self.sampled_work_error
        );
        println!(
            "swing, tension       max |thetaX| {:.4} rad; tension {:.1} .. {:.1} N",
            self.max_swing, self.min_tension, self.max_tension
        );
        println!(
            "flag.endStop         {} episodes, {} steps, {} messages",
            self.end_stop_episodes, self.end_stop_steps, self.end_stop_messages
        );
        println!(
            "flag.slackCable      {} episodes, {} steps ({} with a taut cable at the step's end), {} messages",
            self.slack_episodes, self.slack_steps, self.slack_flag_with_taut_output, self.slack_messages
        );
        println!(
            "flag.minLength       {} episodes, {} steps, {} messages",
            self.min_length_episodes, self.min_length_steps, self.min_length_messages
        );
        println!(
            "flag.notConverged    {} steps; flag.coarseStep {} steps",
            self.not_converged_steps, self.coarse_steps
        );
        println!(
            "swing after stop     {:.2e} rad after the anti-sway stop, {:.2e} rad after the rest",
            self.swing_after_settle, self.swing_at_end
        );
        println!(
            "equilibrium at end   s = {:.4} m, r = {:.4} m: relative error midspan.z {:.2e}, \
             base.Rz {:.2e} (two-step mean; step-to-step ringing {:.2e}), midspan.moment \
             {:.2e}, base.Rx/Rz {:.2e}",
            self.final_s,
            self.final_length,
            self.equilibrium_midspan_z,
            self.equilibrium_base_rz,
            self.ringing_base_rz,
            self.equilibrium_moment,
            self.equilibrium_base_rx
        );
        println!("mismatches           {}", self.mismatches.len());
        for m in self.mismatches.iter().take(20) {
            println!("  {m}");
        }
    }
}

/// How far the energy may rise above the drives' signed work, as a share of their positive work.
const DISSIPATION_TOLERANCE: f64 = 2e-4;

/// Simulated time [s] from which a run must have raised every guard rail's flag.
const COVERING_RUN: f64 = 600.0;

/// Relative error allowed between the rested crane and a fresh crane's static equilibrium, per
/// output: about five times the largest of nine measured runs (seeds 1-8 over 600 s, seed 1 over
/// an hour: docs/guard-rails.md). What is left is round-off and the stiffest modes' residual
/// ringing, which the moment (a curvature) and the reactions (accelerations) show most.
const EQUILIBRIUM_TOLERANCE: [(&str, f64); 4] = [
    ("midspan.z", 2e-11),      // measured up to 3.7e-12
    ("base.Rz", 2e-11),        // 4.4e-12
    ("midspan.moment", 3e-10), // 6.7e-11
    ("base.Rx", 4e-12),        // 7.4e-13
];

/// The long run's pass criteria: no mismatch, every alarm exercised and logged once per
/// episode, the equilibrium regained.
pub fn check(r: &Report) -> Result<(), String> {
    let fail = |what: String| Err(what);
    if !r.mismatches.is_empty() {
        return fail(format!(
            "{} mismatches, first {}",
            r.mismatches.len(),
            r.mismatches[0]
        ));
    }
    for (name, episodes, messages) in [
        ("flag.endStop", r.end_stop_episodes, r.end_stop_messages),
        ("flag.slackCable", r.slack_episodes, r.slack_messages),
        (
            "flag.minLength",
            r.min_length_episodes,
            r.min_length_messages,
        ),
    ] {
        // A run this long drives into every guard rail (seeds 1-8 raise each within 600 s);
        // a shorter one may not, and is checked for everything else.
        if episodes == 0 && r.simulated >= COVERING_RUN {
            return fail(format!("{name} was never raised"));
        }
        if messages != episodes {
            return fail(format!(
                "{name}: {episodes} episodes but {messages} messages"
            ));
        }
    }
    if r.not_converged_steps > 0 {
        return fail(format!("{} steps did not converge", r.not_converged_steps));
    }
    let errors = [
        r.equilibrium_midspan_z,
        r.equilibrium_base_rz,
        r.equilibrium_moment,
        r.equilibrium_base_rx,
    ];
    for ((what, tolerance), e) in EQUILIBRIUM_TOLERANCE.into_iter().zip(errors) {
        if e.is_nan() || e > tolerance {
            return fail(format!(
                "{what} is {e:e} (relative) off its static value, allowed {tolerance:e}"
            ));
        }
    }
    Ok(())
}
