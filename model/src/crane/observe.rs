//! What the crane reports (docs/specification.md §8): mid-span response, payload, forces, reactions, drive
//! forces, running maxima and alarms, all derived from the dynamic state.

use nalgebra::Vector3;

use super::{cable_of, Crane};
use crate::loads::payload::Cable;
use crate::outputs::{EventLevel, MechanicalEnergy};

/// A station's value on a frame without stations.
const NOT_A_PORTAL: Vector3<f64> = Vector3::new(f64::NAN, f64::NAN, f64::NAN);

/// Displacement and section forces at mid-span C_P.
struct Midspan {
    displacement: Vector3<f64>,
    /// M_v = E I_v w'', sagging positive.
    moment: f64,
    /// M_l = E I_l v''.
    lateral_moment: f64,
    /// N = E A u'.
    axial_force: f64,
    stress: f64,
}

impl Crane {
    fn midspan(&self) -> Midspan {
        let q = &self.state.structure.q;
        let [behind, ahead] = &self.structure.midspan;
        // Where C_P is a node, N' and N'' differ on its two sides: average the two elements.
        let mean = |f: &dyn Fn(&crate::moving_contact::contact::ContactPoint) -> Vector3<f64>| {
            0.5 * (f(behind) + f(ahead))
        };
        let displacement = mean(&|cp| cp.shape.interpolate(q));
        let curvature = mean(&|cp| cp.curvature.interpolate(q));
        let strain = mean(&|cp| cp.slope.interpolate(q)).x;
        let p = self.parameters();
        let (e, s) = (p.portal.material.youngs_modulus, &p.portal.top_beam);
        let moment = e * s.inertia_in_plane * curvature.z;
        let lateral_moment = e * s.inertia_out_of_plane * curvature.y;
        let axial_force = e * s.area * strain;
        let stress = moment.abs() * s.depth / (2.0 * s.inertia_in_plane)
            + lateral_moment.abs() * s.width / (2.0 * s.inertia_out_of_plane)
            + axial_force.abs() / s.area;
        Midspan {
            displacement,
            moment,
            lateral_moment,
            axial_force,
            stress,
        }
    }

    fn tension(&self, cable: &Cable) -> f64 {
        self.hoist_tension(&self.state.swing, cable, &self.state.contact_acceleration)
    }

    /// After an internal step: running maxima and the slack-cable and minimum-length alarms,
    /// each logged once per episode (see [`Alarms`](crate::state::Alarms)).
    pub(super) fn track_extremes(&mut self, cable: &Cable) {
        let mid = self.midspan();
        let tension = self.tension(cable);
        let swing = (-self.state.swing.direction().z).clamp(-1.0, 1.0).acos();
        let m = &mut self.state.maxima;
        m.midspan_z = m.midspan_z.max(mid.displacement.z.abs());
        m.stress = m.stress.max(mid.stress);
        m.swing = m.swing.max(swing);
        m.tension = m.tension.max(tension);
        let alarms = &mut self.state.alarms;
        if tension < 0.0 {
            alarms.slack = true;
            if !alarms.slack_reported {
                alarms.slack_reported = true;
                self.push_event(
                    EventLevel::Warning,
                    format!(
                        "the cable went slack (cable.tension = {tension:.1} N < 0): the model \
                         does not represent a slack cable, results are not physical until it is \
                         taut again"
                    ),
                );
            }
        }
        let hoist = &self.parameters().hoist;
        let (min, max) = (hoist.min_length, hoist.max_length);
        let at_min = cable.length <= min && cable.rate == 0.0;
        let at_max = cable.length >= max && cable.rate == 0.0;
        let alarms = &mut self.state.alarms;
        alarms.min_length = at_min;
        alarms.max_length = at_max;
        let report_min = at_min && !std::mem::replace(&mut alarms.min_length_reported, at_min);
        let report_max = at_max && !std::mem::replace(&mut alarms.max_length_reported, at_max);
        if report_min {
            self.push_event(
                EventLevel::Info,
                format!(
                    "the cable reached its minimum length hoist.minLength = {min} m: the hoist \
                     stopped"
                ),
            );
        }
        if report_max {
            self.push_event(
                EventLevel::Info,
                format!(
                    "the cable reached its maximum length hoist.maxLength = {max} m: the hoist \
                     stopped paying out"
                ),
            );
        }
    }

    /// True when solver.dt exceeds a tenth of the payload's swing period 2 pi sqrt(r/g) at
    /// cable length r (which shortens the period as the cable is hoisted in).
    pub(super) fn step_too_coarse_for_swing(&self, cable: &Cable) -> bool {
        let p = self.parameters();
        self.load.payload.is_present() && p.solver.dt > 0.1 * swing_period(cable, p.gravity)
    }

    /// Warns once per episode when solver.dt is too coarse for the swing at the cable length
    /// now (after a communication step, and at t = 0).
    pub(super) fn check_step_resolves_swing(&mut self) {
        let cable = cable_of(&self.state.forcing.hoist);
        let coarse = self.step_too_coarse_for_swing(&cable);
        if coarse && !self.state.alarms.coarse_step_reported {
            self.state.alarms.coarse_step_reported = true;
            let p = self.parameters();
            let period = swing_period(&cable, p.gravity);
            let dt = p.solver.dt;
            self.push_event(
                EventLevel::Warning,
                format!(
                    "solver.dt = {dt} s exceeds a tenth of the payload's swing period \
                     2 pi sqrt(r/g) = {period:.3} s at cable length {:.3} m: the swing is \
                     under-resolved, reduce solver.dt below {:.4} s",
                    cable.length,
                    0.1 * period
                ),
            );
        }
        self.state.alarms.coarse_step_reported &= coarse;
    }

    /// Warns once per episode when the coupling did not converge in the last communication step.
    pub(super) fn report_not_converged(&mut self) {
        let alarms = self.state.alarms;
        if alarms.not_converged && !alarms.not_converged_reported {
            self.state.alarms.not_converged_reported = true;
            let s = self.parameters().solver;
            self.push_event(
                EventLevel::Warning,
                format!(
                    "the structure–payload coupling did not converge to solver.tolerance = {} \
                     within solver.maxIterations = {} in some internal step",
                    s.tolerance, s.max_iterations
                ),
            );
        }
    }

    /// Recomputes every output from the state (at the end of a step, after a restore).
    pub(super) fn update_outputs(&mut self) {
        // The tension and the forces now carry the load and the wind's drag of the state now.
        self.hold_load();
        self.hold_wind();
        let mid = self.midspan();
        let reactions = self.base_reactions();
        let s = &self.state;
        let f = s.forcing;
        let cable = cable_of(&f.hoist);
        let tension = self.tension(&cable);
        let a_c = s.contact_acceleration;
        let hoist_force = self.hoist_drive_force(&s.swing, &cable, &a_c);
        let cable_force = self.cable_pull(&s.swing, &cable, &a_c);
        let m_t = self.load.trolley_mass;
        let st = &self.structure;
        let q = &s.structure;
        let element = f.element.min(st.line.element_count() - 1);
        let cp = self.last_contact.at(&st.line, element, f.trolley.position);
        let u_c = cp.shape.interpolate(&q.q);
        let base = Vector3::new(0.0, f.gantry.position, 0.0);
        let contact = st.line.position(f.trolley.position) + base + u_c;
        let payload_position = match (self.ground(), s.landed) {
            (Some(_), Some(load)) => load.position,
            _ => contact + cable.length * s.swing.direction(),
        };
        let ground_force = self.ground_force();
        let angles = s.swing.angles();
        // A force-driven gantry's drive force is its input; else what the motion needs.
        let buffers = self.buffer_forces();
        let rope_buffer = self.rope_buffer_force(&f.hoist, f.rope_buffer);
        let gantry_force = if self.force_driven_gantry() {
            f.gantry_force
        } else {
            self.gantry_force(&cable_force) - buffers[1] - self.member_wind.total.y
        };
        let levels = self.energy_levels();
        let account = s.energy;
        let alarms = s.alarms;
        let coarse = self.step_too_coarse_for_swing(&cable);
        let maxima = s.maxima;
        // A force-driven cable's acceleration now, not the mean over the last internal step.
        let cable_acceleration = if self.force_driven_hoist() {
            self.cable_acceleration_now()
        } else {
            cable.acceleration
        };
        // A force-driven trolley's drive force is its input; else what moves the trolley.
        let trolley_force = if self.force_driven_trolley() {
            f.trolley_force
        } else {
            m_t * a_c.x - cable_force.x - buffers[0]
        };
        let o = &mut self.state.outputs;
        o.midspan_x = mid.displacement.x;
        o.midspan_y = mid.displacement.y;
        o.midspan_z = mid.displacement.z;
        o.midspan_moment = mid.moment;
        o.midspan_lateral_moment = mid.lateral_moment;
        o.midspan_axial_force = mid.axial_force;
        o.midspan_stress = mid.stress;
        (o.trolley_s, o.trolley_v, o.trolley_a) = (
            f.trolley.position,
            f.trolley.velocity,
            f.trolley.acceleration,
        );
        (o.gantry_y, o.gantry_v, o.gantry_a) =
            (f.gantry.position, f.gantry.velocity, f.gantry.acceleration);
        (o.hoist_length, o.hoist_rate, o.hoist_acceleration) =
            (cable.length, cable.rate, cable_acceleration);
        (o.payload_theta_x, o.payload_theta_y) = (angles.x, angles.y);
        (o.payload_x, o.payload_y, o.payload_z) =
            (payload_position.x, payload_position.y, payload_position.z);
        o.cable_tension = tension;
        o.payload_ground_force = ground_force;
        let fc = self.state.contact_force;
        (o.contact_fx, o.contact_fy, o.contact_fz) = (fc.x, fc.y, fc.z);
        o.drive_trolley_force = trolley_force;
        o.drive_gantry_force = gantry_force;
        o.drive_hoist_force = hoist_force;
        (o.trolley_buffer_force, o.gantry_buffer_force) = (buffers[0], buffers[1]);
        o.hoist_buffer_force = rope_buffer;
        (o.base_rx, o.base_ry, o.base_rz) = (reactions[0], reactions[1], reactions[2]);
        o.max_midspan_z = maxima.midspan_z;
        o.max_swing = maxima.swing;
        o.max_tension = maxima.tension;
        o.max_stress = maxima.stress;
        (o.trolley_power, o.gantry_power, o.hoist_power) = (
            account.rates.trolley,
            account.rates.gantry,
            account.rates.hoist,
        );
        (o.trolley_work, o.gantry_work, o.hoist_work) = (
            account.trolley_work,
            account.gantry_work,
            account.hoist_work,
        );
        o.energy_kinetic = levels.kinetic;
        o.energy_strain = levels.strain;
        o.energy_potential = levels.potential - account.potential_origin;
        o.energy_dissipated = account.dissipated;
        o.wind_work = account.wind_work;
        o.energy_released = account.released;
        o.flag_slack_cable = alarms.slack;
        o.flag_end_stop = alarms.end_stop;
        o.flag_not_converged = alarms.not_converged;
        o.flag_min_length = alarms.min_length;
        o.flag_max_length = alarms.max_length;
        o.flag_coarse_step = coarse;
    }

    /// The frame's elastic displacement at station `k` (0-based, below
    /// [`crate::structure::deformed_shape::STATIONS`]) now, relative to the moving base \[m\]: evaluated
    /// when asked, so that a master not reading the shape pays nothing for it. NaN on a frame
    /// that is not a portal (only the model's own test beams).
    pub fn station_displacement(&self, k: usize) -> Vector3<f64> {
        self.structure.shape.as_ref().map_or(NOT_A_PORTAL, |shape| {
            shape.displacement(k, &self.state.structure.q)
        })
    }

    /// The undeformed position of station `k` in the gantry's frame \[m\] (NaN as above).
    pub fn station_position(&self, k: usize) -> Vector3<f64> {
        self.structure
            .shape
            .as_ref()
            .map_or(NOT_A_PORTAL, |shape| shape.position(k))
    }

    /// Mechanical energy now, in the gantry's frame: frame, trolley, payload, gravity.
    pub fn energy(&self) -> MechanicalEnergy {
        let s = &self.state;
        let contact = self.contact_motion();
        let cable = cable_of(&s.forcing.hoist);
        let (m_t, m_p, g) = (
            self.load.trolley_mass,
            self.load.payload.mass,
            self.parameters().gravity,
        );
        let p = contact.position + cable.length * s.swing.direction();
        let p_d = contact.velocity + s.swing.relative_velocity(&cable);
        MechanicalEnergy {
            structure: s.structure.mechanical_energy(&self.structure.matrices),
            trolley_kinetic: 0.5 * m_t * contact.velocity.norm_squared(),
            payload_kinetic: 0.5 * m_p * p_d.norm_squared(),
            potential: g * (m_t * contact.position.z + m_p * p.z),
        }
    }

    /// Power the trolley drive and the hoist put in now, in the gantry's frame:
    /// -s_d f.(e_X + N'^T q) (f the force on the beam, along the deformed beam) - F r_d (F the
    /// force the hoist delivers to the rope). With the gantry at rest this is the rate of
    /// [`energy`](Self::energy) up to the damping's dissipation.
    pub fn drive_power(&self) -> f64 {
        let rates = self.energy_rates(&self.state.energy.forms);
        rates.trolley + rates.hoist
    }

    /// Sum of both base reactions: restrained rows of K q + C q_d + M (q_dd + r_Y a_G), the
    /// gantry's part a_G (M_rf r_f + M_rr r_r) from the reactions per unit gantry acceleration.
    fn base_reactions(&mut self) -> [f64; 3] {
        let st = &self.structure;
        let q = &self.state.structure;
        let a_g = self.state.forcing.gantry.acceleration;
        let damping = self.damping();
        let supports = &st.matrices.supports;
        let work = &mut self.reaction_work;
        if work.per_gantry_acceleration.len() != supports.len() {
            let still = vec![0.0; q.q.len()];
            work.restrained_at_rest = vec![0.0; supports.len()];
            work.per_gantry_acceleration = vec![0.0; supports.len()];
            work.reactions = vec![0.0; supports.len()];
            let (a_f, a_r) = (&st.r_free, &st.r_restrained);
            let unit = &mut work.per_gantry_acceleration;
            supports.reactions(&still, &still, a_f, a_r, damping, unit);
        }
        let at_rest = &work.restrained_at_rest;
        supports.reactions(&q.q, &q.q_d, &q.q_dd, at_rest, damping, &mut work.reactions);
        let unit = &work.per_gantry_acceleration;
        for (r, u) in work.reactions.iter_mut().zip(unit) {
            *r += a_g * u;
        }
        // The wind's share lumped at the supported ends goes to the supports directly.
        let mut total = supports.resultant_force(&work.reactions);
        for (r, w) in total.iter_mut().zip(self.member_wind.on_supports.iter()) {
            *r -= w;
        }
        total
    }
}

/// Buffers of the support reactions, kept so that outputs are computed without allocating
/// (sized at the first evaluation).
#[derive(Clone, Debug, Default)]
pub(crate) struct ReactionWork {
    /// Zero accelerations of the restrained DOFs relative to the base.
    restrained_at_rest: Vec<f64>,
    /// Reactions per unit gantry acceleration of the undeformed frame, M_rf r_f + M_rr r_r.
    per_gantry_acceleration: Vec<f64>,
    reactions: Vec<f64>,
}

/// The small-swing period 2 pi sqrt(r/g) of the payload on a cable of length r.
fn swing_period(cable: &Cable, gravity: f64) -> f64 {
    2.0 * std::f64::consts::PI * (cable.length / gravity).sqrt()
}

/// a . b, summed in four independent lanes: a single running sum is one chain of dependent
/// additions, four of them vectorise.
pub(super) fn dot(a: &[f64], b: &[f64]) -> f64 {
    let ((a4, a_rest), (b4, b_rest)) = (a.as_chunks::<4>(), b.as_chunks::<4>());
    let mut lanes = [0.0; 4];
    for (x, y) in a4.iter().zip(b4) {
        for (lane, (x, y)) in lanes.iter_mut().zip(x.iter().zip(y)) {
            *lane += x * y;
        }
    }
    let rest: f64 = a_rest.iter().zip(b_rest).map(|(x, y)| x * y).sum();
    (lanes[0] + lanes[1]) + (lanes[2] + lanes[3]) + rest
}
