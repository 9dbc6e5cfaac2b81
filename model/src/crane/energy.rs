//! The crane's energy bookkeeping (the account's terms in [`crate::energy`]): the drives'
//! powers and the damping's rate at the state's time, the work of buffers, ground and wind,
//! the levels (kinetic, strain, potential), booked over every internal step.

use nalgebra::Vector3;

use super::observe::dot;
use super::{cable_of, Crane};
use crate::drives::buffer::EndBuffers;
use crate::drives::motion::Kinematics;
use crate::energy::{EnergyAccount, EnergyLevels, EnergyRates, FrameForms};

/// The contact point's position and velocity relative to the gantry, and the beam's tangent
/// there (unnormalised, e_X + N'^T q), at the state's time.
pub(super) struct ContactMotion {
    pub position: Vector3<f64>,
    pub velocity: Vector3<f64>,
    pub tangent: Vector3<f64>,
}

impl Crane {
    pub(super) fn contact_motion(&self) -> ContactMotion {
        let s = &self.state;
        let f = s.forcing;
        let st = &self.structure;
        let q = &s.structure;
        // The step's end point, kept by the step (evaluated afresh only before the first).
        let element = f.element.min(st.line.element_count() - 1);
        let evaluated;
        let cp = match self.last_contact.cached(element, f.trolley.position) {
            Some(cp) => cp,
            None => {
                evaluated = st.line.contact_point_in(element, f.trolley.position);
                &evaluated
            }
        };
        let along = st.line.position(1.0) - st.line.position(0.0);
        let tangent = along + cp.slope.interpolate(&q.q);
        ContactMotion {
            position: st.line.position(f.trolley.position) + cp.shape.interpolate(&q.q),
            velocity: cp.shape.interpolate(&q.q_d) + f.trolley.velocity * tangent,
            tangent,
        }
    }

    /// The Y force that moves the frame, the trolley and the payload with the gantry: the rate
    /// of their Y momentum (`drive.gantryForce`).
    pub(super) fn gantry_force(&self, cable_force: &Vector3<f64>) -> f64 {
        let s = &self.state;
        let st = &self.structure;
        dot(&st.gantry_momentum, &s.structure.q_dd)
            + st.structural_mass * s.forcing.gantry.acceleration
            + self.load.trolley_mass * s.contact_acceleration.y
            - cable_force.y
    }

    /// The frame's quadratic forms now (one pass over M and K).
    fn frame_forms(&self) -> FrameForms {
        let m = &self.structure.matrices;
        let q = &self.state.structure;
        let [velocity_mass, velocity_stiffness, displacement_stiffness] = m
            .pattern
            .quadratic_forms(&m.mass, &m.stiffness, &q.q_d, &q.q);
        FrameForms {
            velocity_mass,
            velocity_stiffness,
            displacement_stiffness,
        }
    }

    /// The end buffers of the trolley and the gantry with their kinematics now and whether
    /// they are in contact: for a force-driven axis as its step has it (the forcing's flag),
    /// for a prescribed one when compressed.
    fn buffer_states(&self) -> [(Option<&EndBuffers>, Kinematics, bool); 2] {
        let f = &self.state.forcing;
        let engaged = |b: Option<&EndBuffers>, k: &Kinematics, forced: bool, flag: bool| {
            if forced {
                flag
            } else {
                b.is_some_and(|b| b.engaged(k.position))
            }
        };
        let (t, g) = (self.buffers.trolley.as_ref(), self.buffers.gantry.as_ref());
        let (t_forced, g_forced) = (self.force_driven_trolley(), self.force_driven_gantry());
        [
            (t, f.trolley, engaged(t, &f.trolley, t_forced, f.buffers[0])),
            (g, f.gantry, engaged(g, &f.gantry, g_forced, f.buffers[1])),
        ]
    }

    /// The end buffers' forces on the trolley (+X) and the gantry (+Y) now.
    pub(super) fn buffer_forces(&self) -> [f64; 2] {
        self.buffer_states()
            .map(|(b, k, engaged)| b.map_or(0.0, |b| b.force(k.position, k.velocity, engaged)))
    }

    /// The end buffers' springs' energy now.
    fn buffer_energy(&self) -> f64 {
        let rope = self
            .buffers
            .hoist
            .map_or(0.0, |b| b.energy(self.state.forcing.hoist.position));
        self.buffer_states()
            .iter()
            .filter_map(|(b, k, _)| b.map(|b| b.energy(k.position)))
            .sum::<f64>()
            + rope
    }

    /// The buffers' dampers' work over the internal step of length `dt` from the forcing
    /// `start` to now, as the step's rule does it: a force-driven axis moves by the mean of
    /// its speeds under the mean of its forces (the average-acceleration rule), so its damper
    /// takes the mean force times the mean compression rate (the trapezoid of c δ̇² would
    /// differ from that by c dt Δδ̇² / 4 per step); a prescribed axis's, the trapezoid of its
    /// power, as its drive's work is booked.
    pub(super) fn book_buffer_dampers(&mut self, start: &[(f64, f64); 3], dt: f64) {
        // The rope's: its length moves by the mean of its rates, under the mean force.
        let forced = [
            self.force_driven_trolley(),
            self.force_driven_gantry(),
            true,
        ];
        let end = self.buffer_dampers();
        let mut work = 0.0;
        for i in 0..3 {
            let ((f0, r0), (f1, r1)) = (start[i], end[i]);
            work += if forced[i] {
                0.25 * (f0 + f1) * (r0 + r1) * dt
            } else {
                0.5 * (f0 * r0 + f1 * r1) * dt
            };
        }
        self.state.energy.dissipated += work;
    }

    /// The ground's damper's work on a hanging load over the internal step of length `dt`
    /// from `start` (its force and compression rate then) to now: the trapezoid of its power,
    /// as the hoist's work is booked.
    pub(super) fn book_ground_damper(&mut self, start: (f64, f64), dt: f64) {
        let (f1, r1) = self.hanging_ground_damper();
        self.state.energy.dissipated += 0.5 * (start.0 * start.1 + f1 * r1) * dt;
    }

    /// Each buffer's damper force and compression rate now ([`EndBuffers::damper`]).
    pub(super) fn buffer_dampers(&self) -> [(f64, f64); 3] {
        let [trolley, gantry] = self.buffer_states().map(|(b, k, engaged)| {
            b.map_or((0.0, 0.0), |b| b.damper(k.position, k.velocity, engaged))
        });
        let f = &self.state.forcing;
        let rope = self.buffers.hoist.map_or((0.0, 0.0), |b| {
            b.damper(f.hoist.position, f.hoist.velocity, f.rope_buffer)
        });
        [trolley, gantry, rope]
    }

    /// The drives' powers now, and the damping's dissipation rate from the frame's forms
    /// (and the buffers' dampers'). In profile and acceleration modes a drive delivers what
    /// moves its axis less what the axis's buffer pushes.
    pub(super) fn energy_rates(&self, forms: &FrameForms) -> EnergyRates {
        let s = &self.state;
        let f = s.forcing;
        let cable = cable_of(&f.hoist);
        let a_c = &s.contact_acceleration;
        let cable_force = self.cable_pull(&s.swing, &cable, a_c);
        let drive_force = self.hoist_drive_force(&s.swing, &cable, a_c);
        let contact = self.contact_motion();
        let damping = self.damping();
        let [trolley_buffer, gantry_buffer] = self.buffer_forces();
        EnergyRates {
            trolley: if self.force_driven_trolley() {
                // The drive's force times the speed; the wheels' inertia is kinetic energy.
                f.trolley_force * f.trolley.velocity
            } else {
                -f.trolley.velocity * (s.contact_force.dot(&contact.tangent) + trolley_buffer)
            },
            gantry: if self.force_driven_gantry() {
                f.gantry_force * f.gantry.velocity
            } else {
                (self.gantry_force(&cable_force) - gantry_buffer - self.member_wind.total.y)
                    * f.gantry.velocity
            },
            hoist: -drive_force * cable.rate,
            dissipation: damping.alpha_m * forms.velocity_mass
                + damping.beta_k * forms.velocity_stiffness,
        }
    }

    /// The load's velocity in the ground frame now.
    pub(super) fn payload_velocity(&self) -> Vector3<f64> {
        let s = &self.state;
        let cable = cable_of(&s.forcing.hoist);
        let carried = Vector3::new(0.0, s.forcing.gantry.velocity, 0.0);
        self.contact_motion().velocity + carried + s.swing.relative_velocity(&cable)
    }

    /// The wind's drag on the load now, 0.5 rho C_d A |u| u with u the wind relative to the
    /// load (zero without a load or an area).
    pub(super) fn wind_drag(&self) -> Vector3<f64> {
        let w = &self.parameters().wind;
        // The area is the load's (the hook's own is neglected): none without it on the cable.
        if !self.load_on_hook() || !self.load.payload.is_present() || w.payload_area == 0.0 {
            return Vector3::zeros();
        }
        let u = self.wind_velocity() - self.payload_velocity();
        0.5 * w.air_density * w.payload_cd * w.payload_area * u.norm() * u
    }

    /// Holds the wind's drag on the load and on the frame's members now over the next internal
    /// step (explicitly: its change within a step is a small fraction of it, the drag's time
    /// constant m_P / (rho C_d A |u|) being seconds).
    pub(super) fn hold_wind(&mut self) {
        let m = self.load.payload.mass;
        self.load.payload.external = if m > 0.0 {
            self.wind_drag() / m
        } else {
            Vector3::zeros()
        };
        let w = self.parameters().wind;
        if w.member_width > 0.0 {
            let factor = 0.5 * w.air_density * w.member_cd * w.member_width;
            let s = &self.state;
            self.structure.wind_members.load(
                &self.wind_velocity(),
                factor,
                &s.structure.q_d,
                s.forcing.gantry.velocity,
                &mut self.member_wind,
            );
        }
    }

    /// The held drags' work over an internal step from `start`, the value of
    /// [`held_wind_reach`](Self::held_wind_reach) at its start: a force held over the step does
    /// its force times the displacement (exactly, whatever the integrators; the trapezoid of
    /// the power missed it by 1e-4 to 4e-4 of the wind's work, generalized-α's displacement
    /// not being the mean velocity times the step).
    pub(super) fn book_wind(&mut self, start: f64) {
        let end = self.held_wind_reach();
        self.state.energy.wind_work += end - start;
    }

    /// The wind's velocity now (ground frame).
    fn wind_velocity(&self) -> Vector3<f64> {
        let i = &self.state.inputs;
        let (sin, cos) = i.wind_direction.sin_cos();
        i.wind_speed * Vector3::new(cos, sin, 0.0)
    }

    /// The held drags times the positions now: the load's, and the frame's nodes' in the
    /// ground frame (displacement plus the gantry's travel along Y); its change over a step is
    /// the drags' work.
    pub(super) fn held_wind_reach(&self) -> f64 {
        let p = &self.load.payload;
        let s = &self.state;
        let on_load = if p.external == Vector3::zeros() {
            0.0
        } else {
            (p.mass * p.external).dot(&self.hanging_position())
        };
        let frame = &self.member_wind;
        let on_frame = if frame.free.is_empty() {
            0.0
        } else {
            let q = &s.structure.q;
            frame.free.iter().zip(q).map(|(f, x)| f * x).sum::<f64>()
                + frame.total.y * s.forcing.gantry.position
        };
        on_load + on_frame
    }

    /// Kinetic, strain and potential energy now, in the ground frame.
    pub fn energy_levels(&self) -> EnergyLevels {
        let s = &self.state;
        let st = &self.structure;
        let q = &s.structure;
        let forms = s.energy.forms;
        let v_g = s.forcing.gantry.velocity;
        let frame_kinetic = 0.5 * forms.velocity_mass
            + v_g * dot(&st.gantry_momentum, &q.q_d)
            + 0.5 * st.structural_mass * v_g * v_g;
        let contact = self.contact_motion();
        let carried = Vector3::new(0.0, v_g, 0.0);
        let cable = cable_of(&s.forcing.hoist);
        let (m_t, m_p, g) = (
            self.load.trolley_mass,
            self.load.payload.mass,
            self.parameters().gravity,
        );
        let payload_position = contact.position + cable.length * s.swing.direction();
        let payload_velocity = contact.velocity + s.swing.relative_velocity(&cable);
        // A force-driven hoist's drum turns with the rope, a force-driven trolley's or
        // gantry's wheels with its travel: 1/2 m_d r_d^2, 1/2 m_d s_d^2, 1/2 m_dG v_G^2.
        let drum = if self.force_driven_hoist() {
            0.5 * self.parameters().hoist.drive_mass * cable.rate * cable.rate
        } else {
            0.0
        };
        let v_t = s.forcing.trolley.velocity;
        let mut wheels = 0.0;
        if self.force_driven_trolley() {
            wheels += 0.5 * self.parameters().trolley_drive_mass * v_t * v_t;
        }
        if self.force_driven_gantry() {
            wheels += 0.5 * self.parameters().gantry_drive_mass * v_g * v_g;
        }
        let ground = self.ground_levels();
        EnergyLevels {
            kinetic: frame_kinetic
                + drum
                + wheels
                + 0.5 * m_t * (contact.velocity + carried).norm_squared()
                + 0.5 * m_p * (payload_velocity + carried).norm_squared()
                + ground.kinetic,
            strain: 0.5 * forms.displacement_stiffness + self.buffer_energy() + ground.strain,
            potential: g * (m_t * contact.position.z + m_p * payload_position.z)
                - dot(&st.self_weight, &q.q)
                + ground.potential,
        }
    }

    /// Opens the account at t = 0: the rates of the initial state, the potential's origin.
    pub(super) fn open_energy_account(&mut self) {
        let forms = self.frame_forms();
        self.state.energy = EnergyAccount {
            rates: self.energy_rates(&forms),
            forms,
            ..EnergyAccount::default()
        };
        self.state.energy.potential_origin = self.energy_levels().potential;
    }

    /// After an internal step of length `dt`: its work and dissipation.
    pub(super) fn book_internal_step(&mut self, dt: f64) {
        let forms = self.frame_forms();
        let end = self.energy_rates(&forms);
        self.state.energy.forms = forms;
        self.state.energy.advance(end, dt);
    }

    /// After a re-equilibration (the accelerations change, the displacements and velocities
    /// do not): the rates the next trapezoid starts from.
    pub(super) fn retake_energy_rates(&mut self) {
        let forms = self.state.energy.forms;
        self.state.energy.rates = self.energy_rates(&forms);
    }

    /// The account: drive work and dissipation since t = 0.
    pub fn energy_account(&self) -> EnergyAccount {
        self.state.energy
    }
}
