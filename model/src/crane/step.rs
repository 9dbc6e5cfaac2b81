//! One internal step of the coupled crane, in the stages of a structural solver (OpenSees'
//! `newStep / solveCurrentStep / commit`):
//!
//! 1. [`Crane::begin_step`]: the forcing at the step's start, a release or pick-up of the
//!    load, and the restart of the accelerations at a jump;
//! 2. [`Crane::predict`]: the force-driven axes planned over the step, the frame's step matrix
//!    prepared with the contact point's shape, and what the balances hold fixed ([`StepFrame`]);
//! 3. [`Crane::iterate_coupling`]: frame, trolley, payload, ground and the force-driven axes
//!    balanced at the step's end until they agree ([`Iterate`]);
//! 4. [`Crane::commit`]: the result into the state, the step's energy booked, the ground's
//!    events.
//!
//! Per internal step the structure (generalized-α) and the payload (RK4) are iterated to
//! convergence at the contact point, with trolley and payload inertia implicit in the
//! structure's solve (docs/specification.md §7).

use nalgebra::{Matrix3, Vector3};

use super::{cable_of, ContactEnd, Crane, GroundSecant, TrolleyStop, SHORT_SUB_STEP};
use crate::drives::motion::Segment;
use crate::dynamics::generalized_alpha::{PointFunctional, ScalarFunctional};
use crate::error::ModelError;
use crate::loads::ground::Ground;
use crate::loads::payload::{Cable, Payload, Swing};
use crate::moving_contact::coupling::{CarriageMotion, ContactDeformation};
use crate::state::Forcing;

/// What one internal step holds fixed while the coupling iterates: its interval, the forcing
/// at its start, the frame's response functionals at the contact point, and the start values
/// the force-driven axes' averages need.
struct StepFrame {
    ta: f64,
    tb: f64,
    mid: f64,
    start: Forcing,
    /// The contact point's slope and curvature as functions of the point force.
    slope: PointFunctional,
    curvature: PointFunctional,
    /// The frame's Y momentum rate (a force-driven gantry's balance).
    momentum: Option<ScalarFunctional>,
    /// The ground under a hanging load within reach, and the contact point's displacement
    /// that carries the load's height.
    ground: Option<(Ground, PointFunctional)>,
    ground_start: f64,
    contact_acceleration: Vector3<f64>,
    swing: Swing,
    /// A force-driven hoist's cable acceleration at the step's start.
    cable_acceleration: f64,
    axes: ForceDriven,
}

/// Which axes the drives' forces move (the others follow their profiles or inputs).
#[derive(Clone, Copy)]
struct ForceDriven {
    trolley: bool,
    gantry: bool,
    hoist: bool,
}

/// The coupling's iterate: the step's end as the last pass left it.
struct Iterate {
    end: Forcing,
    hoist: Segment,
    cable: Cable,
    motion: CarriageMotion,
    trolley_stop: TrolleyStop,
    payload: Payload,
    contact_acceleration: Vector3<f64>,
    force: Vector3<f64>,
    swing: Swing,
    ground_end: f64,
    ground_secant: GroundSecant,
    /// A force-driven hoist's mean cable acceleration over the step.
    hoist_acceleration: f64,
}

/// How far one pass moved the iterate: the contact acceleration, a force-driven hoist's and
/// the other axes' accelerations and the ground's force (per unit of the load's mass).
struct PassChange {
    contact: f64,
    hoist: f64,
    axes: f64,
}

/// What the step books at its end from values at its start: the buffers' dampers, the wind's
/// reach, the ground's damper.
struct StartBookings {
    dampers: [(f64, f64); 3],
    wind: f64,
    ground_damper: (f64, f64),
}

impl StepFrame {
    /// The contact point's deformation for the point force `force` and base amplitude `base`.
    fn deformation(&self, force: &Vector3<f64>, base: f64) -> ContactDeformation {
        let (slope, slope_rate, _) = self.slope.at_base(force, base);
        ContactDeformation {
            slope,
            slope_rate,
            curvature: self.curvature.at_base(force, base).0,
        }
    }

    fn dt(&self) -> f64 {
        self.tb - self.ta
    }
}

impl Crane {
    /// One internal step [ta, tb] with no jump inside, of a communication step divided into
    /// steps of length `regular` (and cut where the forcing jumps).
    pub(super) fn internal_step(
        &mut self,
        ta: f64,
        tb: f64,
        regular: f64,
    ) -> Result<(), ModelError> {
        self.integrator.set_period_step(regular);
        let start = self.begin_step(ta, tb, regular)?;
        let bookings = StartBookings {
            dampers: self.buffer_dampers(),
            wind: self.held_wind_reach(),
            ground_damper: self.hanging_ground_damper(),
        };
        let (frame, first) = self.predict(start, ta, tb)?;
        let (iterate, converged) = self.iterate_coupling(&frame, first);
        self.commit(&frame, iterate, converged, bookings)
    }

    /// Stage 1: the forcing at `ta`, with the load changed by a release or pick-up and the
    /// accelerations restarted at a jump (or after a jump's short sub-step).
    fn begin_step(&mut self, ta: f64, tb: f64, regular: f64) -> Result<Forcing, ModelError> {
        let (dt, mid) = (tb - ta, 0.5 * (ta + tb));
        self.hold_load();
        let mut start = self.forcing(ta, mid);
        // A release or a pick-up changes the load now (and is a jump).
        let load_changed = start.attached != self.state.forcing.attached;
        if load_changed {
            self.change_load(start.attached);
        }
        self.hold_wind();
        if self.state.restart_pending {
            // The drives' start from rest at t = 0, or the step after a jump's short sub-step:
            // the accelerations restart from zero, so the modes this step cannot follow are
            // quasi-static again (the short sub-step resolved and released them).
            self.state.restart_pending = false;
            self.state.structure.release_accelerations();
            self.restart_at_jump(&start, dt, false)?;
        } else if load_changed || start.jumps_from(&self.state.forcing) {
            // A short sub-step up to the next step end: the modes the regular steps after it
            // cannot follow stay quasi-static through it, and it releases what it resolved.
            let short = dt < SHORT_SUB_STEP * regular;
            let drives_only = !load_changed && start.only_drives_jump_from(&self.state.forcing);
            self.restart_at_jump(&start, if short { regular } else { dt }, drives_only)?;
            self.state.restart_pending = short;
        } else {
            return Ok(start);
        }
        start.trolley = self.state.forcing.trolley;
        start.gantry = self.state.forcing.gantry;
        Ok(start)
    }

    /// Stage 2: the force-driven axes planned with their accelerations now held over the step
    /// (for the contact point's shape, which the step keeps; the iteration corrects the path),
    /// the frame's step matrix prepared, and the first iterate.
    fn predict(
        &mut self,
        start: Forcing,
        ta: f64,
        tb: f64,
    ) -> Result<(StepFrame, Iterate), ModelError> {
        let (dt, mid) = (tb - ta, 0.5 * (ta + tb));
        let axes = ForceDriven {
            trolley: self.force_driven_trolley(),
            gantry: self.force_driven_gantry(),
            hoist: self.force_driven_hoist(),
        };
        if axes.trolley {
            self.state.trolley.plan(ta, tb, start.trolley.acceleration);
        }
        if axes.gantry {
            self.state.gantry.plan(ta, tb, start.gantry.acceleration);
        }
        let end = self.forcing(tb, mid);
        let cp = self
            .last_contact
            .at(&self.structure.line, start.element, end.trolley.position);
        self.free_load(if axes.gantry {
            0.0
        } else {
            end.gantry.acceleration
        });
        self.integrator
            .prepare(&self.state.structure, dt, &self.external, Some(&cp.shape))?;
        let momentum = axes.gantry.then(|| {
            self.integrator
                .scalar_functional(&self.structure.gantry_momentum)
        });
        let payload = self.load.payload;
        // The ground under a hanging load: its force at the step's end from the frame's
        // response to the iterate (the load's height follows the girder and the cable).
        let reach = (end.hoist.position - start.hoist.position).max(0.0);
        let ground = self.ground().filter(|_| self.ground_in_reach(reach));
        let ground = ground.map(|g| (g, self.integrator.functional(&cp.shape)));
        let (a_start, swing_start) = (self.state.contact_acceleration, self.state.swing);
        let cable_acceleration = if axes.hoist {
            let rope = self.rope_pull(&start.hoist, start.rope_buffer);
            let drum = self.params.hoist.drive_mass;
            payload.cable_acceleration(&swing_start, start.hoist.position, &a_start, rope, drum)
        } else {
            0.0
        };
        let hoist = *self.state.hoist.segment_at(mid);
        let first = Iterate {
            end,
            hoist,
            cable: cable_of(&end.hoist),
            motion: CarriageMotion {
                trolley: end.trolley,
                gantry: end.gantry,
            },
            trolley_stop: TrolleyStop::default(),
            payload,
            contact_acceleration: a_start,
            force: self.state.contact_force,
            swing: swing_start,
            ground_end: payload.ground,
            ground_secant: GroundSecant::default(),
            hoist_acceleration: hoist.acceleration,
        };
        let frame = StepFrame {
            ta,
            tb,
            mid,
            start,
            slope: self.integrator.functional(&cp.slope),
            curvature: self.integrator.functional(&cp.curvature),
            momentum,
            ground,
            ground_start: payload.ground,
            contact_acceleration: a_start,
            swing: swing_start,
            cable_acceleration,
            axes,
        };
        Ok((frame, first))
    }

    /// Stage 3: passes over the coupled balances until the contact acceleration, the
    /// force-driven axes and the ground's force stop moving (relative to the solver's
    /// tolerance); whether they did within `solver.maxIterations`.
    fn iterate_coupling(&mut self, frame: &StepFrame, mut it: Iterate) -> (Iterate, bool) {
        let solver = self.params.solver;
        let mut converged = solver.max_iterations == 1;
        for _ in 0..solver.max_iterations {
            self.statistics.coupling_iterations += 1;
            let change = self.coupling_pass(frame, &mut it);
            let scale = solver.tolerance * (it.contact_acceleration.norm() + self.params.gravity);
            if change.contact <= scale && change.hoist <= scale && change.axes <= scale {
                converged = true;
                break;
            }
        }
        (it, converged)
    }

    /// One pass: the hoist's plan, the payload's swing over the step, the force-driven
    /// trolley and gantry, the frame's response at the contact point, the ground's force and
    /// the hoist's cable acceleration, each from the iterate the previous ones left.
    fn coupling_pass(&mut self, frame: &StepFrame, it: &mut Iterate) -> PassChange {
        if frame.axes.hoist {
            self.plan_hoist(frame, it);
        }
        if it.payload.is_present() {
            self.swing_payload(frame, it);
        }
        let guess = frame.deformation(&it.force, self.base_amplitude(&it.motion));
        let trolley = self.balance::<TrolleyBalance>(frame, it, &guess);
        let gantry = self.balance::<GantryBalance>(frame, it, &guess);
        let contact = self.respond_at_contact(frame, it, &guess);
        let ground = match &frame.ground {
            Some((ground, height)) => self.press_ground(frame, it, ground, height),
            None => 0.0,
        };
        let axes = trolley.max(gantry).max(ground);
        let hoist = self.balance::<HoistBalance>(frame, it, &guess);
        PassChange {
            contact,
            hoist,
            axes,
        }
    }

    /// A force-driven hoist's path over the step with the iterate's mean cable acceleration.
    fn plan_hoist(&mut self, frame: &StepFrame, it: &mut Iterate) {
        self.state
            .hoist
            .plan(frame.ta, frame.tb, it.hoist_acceleration);
        it.hoist = *self.state.hoist.segment_at(frame.mid);
        it.end.hoist = self.state.hoist.kinematics(frame.tb, frame.mid);
        it.cable = cable_of(&it.end.hoist);
    }

    /// The payload's swing over the step (RK4) under the support's motion from the step's start
    /// to the iterate, with the ground's force at the step's middle.
    fn swing_payload(&mut self, frame: &StepFrame, it: &mut Iterate) {
        it.payload.ground = 0.5 * (frame.ground_start + it.ground_end);
        it.swing = it.payload.advance(
            &frame.swing,
            &it.hoist,
            frame.ta,
            frame.dt(),
            &frame.contact_acceleration,
            &it.contact_acceleration,
        );
        it.payload.ground = it.ground_end;
        self.load.payload.ground = it.ground_end;
    }

    /// Balances axis `B` against the iterate if the step drives it by its force; how far its
    /// acceleration moved (0 for an axis that follows its profile or input).
    fn balance<B: ForceBalance>(
        &mut self,
        frame: &StepFrame,
        it: &mut Iterate,
        guess: &ContactDeformation,
    ) -> f64 {
        if B::drives(frame) {
            B::balance(self, frame, it, guess)
        } else {
            0.0
        }
    }

    /// The frame's response to the trolley's and the payload's load at the contact point (their
    /// inertia in the step's solve; the rigid part of the contact acceleration from the pass's
    /// first `guess` of the deformation): the new point force and contact acceleration; how far
    /// the acceleration moved.
    fn respond_at_contact(
        &mut self,
        frame: &StepFrame,
        it: &mut Iterate,
        guess: &ContactDeformation,
    ) -> f64 {
        let base = self.base_amplitude(&it.motion);
        let a_rigid = self.load.rigid_acceleration(&it.motion, guess);
        let (inertia, point_force) = self.point_load(it, &a_rigid);
        let response = self
            .integrator
            .point_response_at(&inertia, &point_force, base);
        it.force = response.force;
        let a_new = self
            .load
            .rigid_acceleration(&it.motion, &frame.deformation(&it.force, base))
            + response.acceleration;
        let change = (a_new - it.contact_acceleration).norm();
        it.contact_acceleration = a_new;
        change
    }

    /// The trolley's and the payload's inertia and force at the contact point for the rigid
    /// contact acceleration `a_rigid`.
    fn point_load(&self, it: &Iterate, a_rigid: &Vector3<f64>) -> (Matrix3<f64>, Vector3<f64>) {
        if self.lags_payload_inertia() {
            // Test switch: the cable force lagged from the last iterate (added-mass scheme).
            let lagged =
                self.load
                    .payload
                    .cable_force(&it.swing, &it.cable, &it.contact_acceleration);
            let m_t = self.load.trolley_mass;
            let trolley = m_t * (self.load.payload.gravity - a_rigid);
            return (Matrix3::identity() * m_t, lagged + trolley);
        }
        let inertia = self.point_inertia(&it.swing);
        (inertia, self.point_force(&it.swing, &it.cable, a_rigid))
    }

    /// The ground's force on the hanging load at the step's end, from the contact point's
    /// displacement the iterate gives, taken by a secant; how far it moved per unit of the
    /// load's mass.
    fn press_ground(
        &self,
        frame: &StepFrame,
        it: &mut Iterate,
        ground: &Ground,
        height: &PointFunctional,
    ) -> f64 {
        let base = self.base_amplitude(&it.motion);
        let (u, u_d, _) = height.at_base(&it.force, base);
        let slope = frame.deformation(&it.force, base).slope;
        let end = ContactEnd {
            trolley: &it.motion.trolley,
            displacement: (u, u_d),
            slope,
        };
        let n = self.ground_force_at(ground, &end, &it.swing, &it.cable);
        let change = (n - it.ground_end).abs() / it.payload.mass;
        it.ground_end = it.ground_secant.next(it.ground_end, n);
        change
    }

    /// Stage 4: the iterate into the state, the step's energy booked, the landed load's own
    /// step, the ground's events and the extremes.
    fn commit(
        &mut self,
        frame: &StepFrame,
        it: Iterate,
        converged: bool,
        bookings: StartBookings,
    ) -> Result<(), ModelError> {
        let base = self.base_amplitude(&it.motion);
        self.integrator
            .finish_at(&mut self.state.structure, &it.force, base);
        self.statistics.internal_steps += 1;
        let s = &mut self.state;
        s.swing = it.swing;
        s.contact_acceleration = it.contact_acceleration;
        s.contact_force = it.force;
        s.forcing = it.end;
        s.forcing.element = frame.start.element;
        if !converged {
            s.alarms.not_converged = true;
        }
        if frame.axes.trolley {
            self.note_end_stop(it.trolley_stop.hit, it.trolley_stop.held, frame.ta);
        }
        let dt = frame.dt();
        self.advance_landed_load(dt);
        self.hold_ground();
        self.book_internal_step(dt);
        self.book_buffer_dampers(&bookings.dampers, dt);
        self.book_ground_damper(bookings.ground_damper, dt);
        self.book_wind(bookings.wind);
        // A landing first: the step that ends with the ground carrying all of the load may end
        // with the slings pushing (its share of the tension crossed zero inside it); landed,
        // they are slack.
        self.ground_events()?;
        self.track_extremes(&it.cable);
        Ok(())
    }
}

/// A force-driven axis in the coupling pass: its acceleration from the balance of the drive's
/// force with the iterate (the trolley's along the beam, the frame's Y momentum for the
/// gantry, the rope's pull along the cable for the hoist). The trolley and the gantry are
/// balanced before the frame responds at the contact point, the hoist after it (its cable
/// acceleration needs the new contact acceleration).
trait ForceBalance {
    /// Whether the step drives the axis by its force.
    fn drives(frame: &StepFrame) -> bool;
    /// The axis's acceleration into the iterate, from the pass's `guess` of the contact
    /// point's deformation; how far it moved.
    fn balance(
        crane: &mut Crane,
        frame: &StepFrame,
        it: &mut Iterate,
        guess: &ContactDeformation,
    ) -> f64;
}

/// The trolley's drive force against its inertia, the cable's pull and the beam's slope.
struct TrolleyBalance;

/// The gantry's drive force against the Y momentum rate of frame, trolley and payload.
struct GantryBalance;

/// The rope's pull against the payload's inertia along the cable and the drum's.
struct HoistBalance;

impl ForceBalance for TrolleyBalance {
    fn drives(frame: &StepFrame) -> bool {
        frame.axes.trolley
    }

    /// The trolley's acceleration at the step's end.
    fn balance(
        crane: &mut Crane,
        frame: &StepFrame,
        it: &mut Iterate,
        guess: &ContactDeformation,
    ) -> f64 {
        let s_dd = crane.trolley_step_acceleration(
            (frame.ta, frame.tb),
            (&frame.start.trolley, frame.start.buffers[0]),
            (&it.motion, guess),
            (&it.swing, &it.cable),
            &mut it.trolley_stop,
        );
        let change = (s_dd.acceleration - it.end.trolley.acceleration).abs();
        it.end.trolley = s_dd;
        it.motion.trolley = s_dd;
        change
    }
}

impl ForceBalance for GantryBalance {
    fn drives(frame: &StepFrame) -> bool {
        frame.axes.gantry
    }

    /// The gantry's acceleration at the step's end, its path over the step averaged.
    fn balance(
        crane: &mut Crane,
        frame: &StepFrame,
        it: &mut Iterate,
        guess: &ContactDeformation,
    ) -> f64 {
        let momentum = frame.momentum.as_ref().expect("a force-driven gantry");
        let buffer = super::BufferPush::of(
            crane.buffers.gantry.as_ref(),
            &it.motion.gantry,
            frame.start.buffers[1],
            Some(frame.dt()),
        );
        let a_g = crane.balanced_gantry_acceleration(
            &it.motion,
            guess,
            (&it.swing, &it.cable),
            (momentum, buffer),
        );
        let change = (a_g - it.end.gantry.acceleration).abs();
        (it.end.gantry, _) = crane.state.gantry.plan_average(
            frame.ta,
            frame.tb,
            frame.start.gantry.acceleration,
            a_g,
        );
        it.motion.gantry = it.end.gantry;
        change
    }
}

impl ForceBalance for HoistBalance {
    fn drives(frame: &StepFrame) -> bool {
        frame.axes.hoist
    }

    /// The cable acceleration over the step: the mean of its values at the ends (second
    /// order), iterated with the contact acceleration.
    fn balance(
        crane: &mut Crane,
        frame: &StepFrame,
        it: &mut Iterate,
        _guess: &ContactDeformation,
    ) -> f64 {
        let rope = crane.rope_pull(&it.end.hoist, frame.start.rope_buffer);
        let drum = crane.params.hoist.drive_mass;
        let r_dd_end = it.payload.cable_acceleration(
            &it.swing,
            it.cable.length,
            &it.contact_acceleration,
            rope,
            drum,
        );
        let mean = 0.5 * (frame.cable_acceleration + r_dd_end);
        let change = (mean - it.hoist_acceleration).abs();
        it.hoist_acceleration = mean;
        change
    }
}
