//! EN 13001-2's buffer case on the default crane (docs/operating-events.md): the trolley with
//! its 400 kg payload on 5 m of cable runs into its end buffer at 0.7 of its rated speed, the
//! drive switched off (force mode, no force) just before the impact; what the buffer, the
//! frame and the payload then see.
//!
//! Used by `tests/operating_events.rs` and `examples/buffer_case.rs`.

use gantry_crane::model::parameters::MotionMode;
use gantry_crane::model::{Crane, CraneInputs, CraneOutputs, CraneParameters};

/// The trolley's rated speed (the default profile's cruise) and the impact speed [m/s].
pub const V_RATED: f64 = 2.0;
pub const V_IMPACT: f64 = 0.7 * V_RATED;
/// The buffers: stroke [m], stiffness [N/m], damping ratio.
pub const STROKE: f64 = 0.1;
pub const STIFFNESS: f64 = 2e4;
pub const DAMPING_RATIO: f64 = 0.3;
/// The drive's acceleration towards the buffer [m/s^2] and the communication step [s].
pub const ACCELERATION: f64 = 0.25;
pub const H: f64 = 0.01;

/// What the case measured.
#[derive(Clone, Debug, Default)]
pub struct Report {
    pub dt: f64,
    pub impact_speed: f64,
    pub rebound_speed: f64,
    pub deepest: f64,
    pub peak_buffer_force: f64,
    pub peak_base_rx: f64,
    pub peak_midspan_moment: f64,
    pub max_swing_after: f64,
    /// The worst W - (dE + D) over the energy moved (drive and buffer powers).
    pub account: f64,
}

/// The crane: the default 3D frame and 400 kg payload, the trolley force-driven with the
/// drive train's reflected mass (14.1 kg), its buffers [`STIFFNESS`] over [`STROKE`].
pub fn parameters(dt: f64) -> CraneParameters {
    let mut p = CraneParameters::default();
    p.trolley.mode = MotionMode::Force;
    p.trolley.start = 1.0;
    p.trolley_drive_mass = 14.1;
    p.gantry.mode = MotionMode::None;
    p.hoist.rate0 = 0.0;
    p.buffers.trolley_stroke = STROKE;
    p.buffers.trolley_stiffness = STIFFNESS;
    p.buffers.damping_ratio = DAMPING_RATIO;
    p.solver.dt = dt;
    p
}

/// Runs the case at the internal step `dt`: the drive accelerates trolley and payload at
/// [`ACCELERATION`] (the force that gives the whole mass that acceleration) until the
/// trolley reaches [`V_IMPACT`], holds that speed (a speed loop on the trolley) until it is
/// 5 mm from the buffer, and is switched off (the limit switch before the buffer); then 6 s.
pub fn run(dt: f64) -> Report {
    let p = parameters(dt);
    let mass = p.trolley_mass + p.trolley_drive_mass + p.payload.mass;
    let face = p.portal.span - STROKE;
    let mut crane = Crane::new(&p).unwrap();
    let energy = |o: &CraneOutputs| o.energy_kinetic + o.energy_strain + o.energy_potential;
    let power =
        |o: &CraneOutputs| o.trolley_power.abs() + (o.trolley_buffer_force * o.trolley_v).abs();
    let e0 = energy(crane.outputs());
    let mut before = power(crane.outputs());
    let (mut r, mut moved, mut drive_off) = (Report::default(), 0.0, false);
    r.dt = dt;
    let mut touched = None::<f64>;
    for k in 0..3000 {
        let t = k as f64 * H;
        let o = *crane.outputs();
        drive_off |= o.trolley_s > face - 0.005;
        let force = if drive_off {
            0.0
        } else if o.trolley_v < V_IMPACT {
            mass * ACCELERATION
        } else {
            // Cruise: a speed loop (time constant 0.5 s) holds the speed.
            mass * (V_IMPACT - o.trolley_v) / 0.5
        };
        crane
            .set_inputs(CraneInputs {
                trolley_force: force,
                ..crane.inputs()
            })
            .unwrap();
        crane.do_step_from(t, H).unwrap();
        let o = *crane.outputs();
        moved += 0.5 * H * (before + power(&o));
        before = power(&o);
        let residual = o.trolley_work - (energy(&o) - e0 + o.energy_dissipated);
        r.account = r.account.max(residual.abs());
        if o.trolley_buffer_force != 0.0 {
            touched.get_or_insert(t);
        }
        if touched.is_some() {
            r.deepest = r.deepest.max(o.trolley_s - face);
            r.peak_buffer_force = r.peak_buffer_force.max(-o.trolley_buffer_force);
            r.peak_base_rx = r.peak_base_rx.max(o.base_rx.abs());
            r.peak_midspan_moment = r.peak_midspan_moment.max(o.midspan_moment.abs());
            let swing = o.payload_theta_x.hypot(o.payload_theta_y);
            r.max_swing_after = r.max_swing_after.max(swing);
            if o.trolley_s < face && r.rebound_speed == 0.0 {
                r.rebound_speed = -o.trolley_v;
            }
        } else {
            // The speed at the last communication point before contact.
            r.impact_speed = o.trolley_v;
        }
        if touched.is_some_and(|t0| t > t0 + 6.0) {
            break;
        }
    }
    r.account /= moved;
    r
}

impl Report {
    pub fn print(&self) {
        println!(
            "EN 13001-2 buffer case (default crane, 400 kg on 5 m, solver.dt = {} s):",
            self.dt
        );
        println!(
            "  impact speed            {:8.4} m/s (0.7 x {V_RATED} m/s)",
            self.impact_speed
        );
        println!("  rebound speed           {:8.4} m/s", self.rebound_speed);
        println!(
            "  deepest compression     {:8.4} m of {STROKE} m",
            self.deepest
        );
        println!("  peak buffer force       {:8.1} N", self.peak_buffer_force);
        println!("  peak base.Rx            {:8.1} N", self.peak_base_rx);
        println!(
            "  peak midspan.moment     {:8.1} N m",
            self.peak_midspan_moment
        );
        println!("  largest swing after     {:8.4} rad", self.max_swing_after);
        println!(
            "  energy account          {:8.2e} of the energy moved",
            self.account
        );
    }
}
