//! The coupled crane: portal frame, moving trolley, hoisted payload, drives (docs/specification.md §3–§8).
//!
//! This is the model the FMU wraps. Build it from [`CraneParameters`], set [`CraneInputs`],
//! advance by communication steps with [`Crane::do_step_from`] from the master's communication
//! point (all or nothing: on an error the state is left at the last good step), read
//! [`CraneOutputs`], save and restore a [`CraneState`].
//!
//! Each communication step is split into equal internal steps, cut further wherever the forcing
//! jumps (a drive's corner, an input change, the trolley crossing a node; the rule is in
//! [`crate::drives::step_plan`]). Per internal step the structure (generalized-α) and the payload (RK4)
//! are iterated to convergence at the contact point, with trolley and payload inertia implicit in
//! the structure's solve (docs/specification.md §7).

use crate::names;
use std::sync::Arc;

use nalgebra::{Matrix3, Vector3};

use super::error::ModelError;
use super::outputs::{CalculatedParameters, CraneInputs, CraneOutputs, EventLevel, ModelEvent};
use super::parameters::MotionMode;
use super::parameters::{CraneParameters, HoistMode};
use super::state::{CraneState, Forcing};
use crate::drives::buffer::EndBuffers;
use crate::drives::motion::{Kinematics, LimitHit};
use crate::drives::step_plan::{internal_steps, StepEnds};
use crate::dynamics::damping::Rayleigh;
use crate::dynamics::generalized_alpha::{
    GeneralizedAlpha, GeneralizedAlphaParameters, ScalarFunctional,
};
use crate::dynamics::modal::lowest_modes;
use crate::dynamics::period_correction::{PeriodCorrection, CORRECTED_MODES};
use crate::dynamics::settling::Settling;
use crate::dynamics::statics::solve_static;
use crate::loads::ground::Ground;
use crate::loads::payload::{Cable, Payload, Swing};
use crate::loads::wind::{MemberLoad, WindMembers};
use crate::moving_contact::contact::{BeamLine, ContactPoint, Interpolation, LastContact, Travel};
use crate::moving_contact::coupling::{CarriageMotion, ContactDeformation, ContactLoad};
use crate::structure::assembly::StructuralMatrices;
use crate::structure::deformed_shape::DeformedShape;
use crate::structure::frame::Frame;

mod energy;
mod ground;
mod hook;
mod observe;
mod step;

use observe::ReactionWork;

/// Most internal steps one communication step may take (bounds the work of a single call).
pub const MAX_INTERNAL_STEPS: usize = 10_000_000;

/// How far (relative to 1 + |t|) a master's communication point may lie from the model's time.
pub const TIME_TOLERANCE: f64 = 1e-9;

/// Passes of the resolved-mode balance at a jump of the forcing: a mode with
/// x = 2 ζ ω h γ' + β' ω² h² (docs/model.md) misses (x / (1 + x))^4 of its acceleration jump:
/// 7e-5 of it at x = 0.1 (an undamped 10 Hz mode at h = 10 ms, β' = 0.25), 0.3 % at x = 0.3
/// (17 Hz), half at x = 5 (70 Hz), two thirds at x = 10 (100 Hz). Three passes left the braked
/// mass of fig. 8 further from the reference than the paper's scheme; six were no better.
pub(super) const RESOLVED_PASSES: usize = 4;

/// A jump of the drives alone (an input's new sample) whose first pass moves the contact
/// point's acceleration by at most this fraction of g takes that pass alone: a master's held
/// samples of a smooth signal (0.2-0.3 % of g per 10 ms step), whose one-pass restart leaves
/// every output within 1.7 times the four passes' distance to a fine solution of the same held
/// inputs (docs/model.md) at a quarter of the solves. A profile's corner fed as an input (15 %
/// of g) takes all four, as does every other jump (a buffer's contact, the hook, the ground,
/// the wind, a node crossing), whose load need not reach the contact point at once.
const SMALL_JUMP: f64 = 0.01;

/// A step after a jump shorter than this fraction of the communication step's regular one
/// would resolve modes the following steps cannot: its restart keeps quasi-static what the
/// regular steps do not resolve, and the next step restarts from zero accelerations.
const SHORT_SUB_STEP: f64 = 0.5;

/// The parts of the model that do not change while it runs.
#[derive(Debug)]
pub(super) struct Structure {
    pub matrices: Arc<StructuralMatrices>,
    pub line: BeamLine,
    /// Interior node positions along the beam (where N' and N'' jump).
    pub interior_nodes: Vec<f64>,
    /// Free-DOF load per unit gantry acceleration, -(M r_Y) (zero with gantry inertia off).
    pub gantry_load: Vec<f64>,
    /// M_ff r_f + M_fr r_r: the structure's Y momentum per unit free acceleration.
    pub gantry_momentum: Vec<f64>,
    /// r_Y^T M r_Y: the structure's mass moved by the gantry drive.
    pub structural_mass: f64,
    pub self_weight: Vec<f64>,
    /// Free and restrained Y-translation influence vectors.
    pub r_free: Vec<f64>,
    pub r_restrained: Vec<f64>,
    /// The contact evaluated just behind and just ahead of mid-span (one element or two).
    pub midspan: [ContactPoint; 2],
    /// The stations of the deformed shape (`frame.ux[k]` ...), on a portal frame.
    pub shape: Option<DeformedShape>,
    /// The members as the wind sees them.
    pub wind_members: WindMembers,
}

/// The grid of a communication step: its regular internal step, the settling window after a
/// planned jump, and the merge distance of its step ends ([`StepEnds`]).
struct GridStep {
    regular: f64,
    settling: Settling,
    merge: f64,
}

/// The crane model.
#[derive(Debug)]
pub struct Crane {
    params: CraneParameters,
    calculated: CalculatedParameters,
    pub(super) structure: Structure,
    integrator: GeneralizedAlpha,
    pub(super) load: ContactLoad,
    pub(super) state: CraneState,
    /// The state before the communication step in progress, put back if the step fails.
    backup: CraneState,
    pub(super) reaction_work: ReactionWork,
    pub(super) last_contact: LastContact,
    events: Vec<ModelEvent>,
    external: Vec<f64>,
    cuts: Vec<f64>,
    /// The trolley's and the gantry's end buffers.
    pub(super) buffers: AxisBuffers,
    /// The wind's load on the frame, held over the internal step.
    pub(super) member_wind: MemberLoad,
    /// The ground's contact law under the load (none without a load).
    pub(super) ground_law: Option<Ground>,
    statistics: SolverStatistics,
    /// Test switch: lag the payload's cable force from the last iterate instead of putting its
    /// inertia in the implicit solve, to show why docs/specification.md §7 forbids it.
    #[cfg(test)]
    explicit_payload_inertia: bool,
}

/// The end buffers of the trolley's and the gantry's travel, where the parameters give them.
#[derive(Clone, Copy, Debug, Default)]
pub(super) struct AxisBuffers {
    pub trolley: Option<EndBuffers>,
    pub gantry: Option<EndBuffers>,
    /// The rope-limit buffers of a force-driven hoist, over its length.
    pub hoist: Option<EndBuffers>,
}

impl AxisBuffers {
    /// The buffers of `params` on `structure` (the gantry's moves the whole crane).
    fn new(params: &CraneParameters, structure: &Structure) -> Self {
        let b = &params.buffers;
        let carried = params.trolley_mass + params.hanging_mass(true);
        Self {
            trolley: EndBuffers::new(
                (0.0, structure.line.length()),
                b.trolley_stroke,
                b.trolley_stiffness,
                b.damping_ratio,
                params.trolley_mass + params.trolley_drive_mass,
            ),
            gantry: EndBuffers::new(
                (params.gantry_rails[0], params.gantry_rails[1]),
                b.gantry_stroke,
                b.gantry_stiffness,
                b.damping_ratio,
                structure.structural_mass + carried + params.gantry_drive_mass,
            ),
            hoist: EndBuffers::new(
                (params.hoist.min_length, params.hoist.max_length),
                b.hoist_stroke,
                b.hoist_stiffness,
                b.damping_ratio,
                params.hanging_mass(true) + params.hoist.drive_mass,
            )
            .filter(|_| params.hoist.mode == HoistMode::Force),
        }
    }
}

/// A buffer's force on an axis and its slope with the axis's acceleration in the step's
/// implicit balance (0 at an instant).
#[derive(Clone, Copy, Debug, Default)]
pub(super) struct BufferPush {
    pub force: f64,
    pub slope: f64,
    /// The acceleration the force was evaluated at.
    pub at: f64,
}

impl BufferPush {
    /// The push of `buffers` on an axis at `k`, in contact if `engaged` (a force-driven axis
    /// is in contact over a whole step, or not, as its path planned at the step's middle
    /// says: a contact a rounding error deep at a step's end must not bring the damper's
    /// whole force into that step); with `step`, at the end of a step of that length whose end acceleration is the unknown (the
    /// average-acceleration rule moves the end position by h²/4 and the speed by h/2 per unit
    /// of it).
    fn of(buffers: Option<&EndBuffers>, k: &Kinematics, engaged: bool, step: Option<f64>) -> Self {
        let Some(b) = buffers else {
            return Self::default();
        };
        let slope = step.map_or(0.0, |h| {
            let (stiffness, damping) = b.gradient(k.position, k.velocity, engaged);
            stiffness * 0.25 * h * h + damping * 0.5 * h
        });
        Self {
            force: b.force(k.position, k.velocity, engaged),
            slope,
            at: k.acceleration,
        }
    }

    /// The force at acceleration `a`, linearised about where it was evaluated.
    fn at(&self, a: f64) -> f64 {
        self.force + self.slope * (a - self.at)
    }
}

/// The ground's force on a hanging load as the coupling iteration solves it: the force an
/// iterate gives back, g(N), is nearly affine in the force N it was given, with a slope of
/// -k times the frame's and the cable's flexibility at the step, which for a stiff ground is
/// below -1 and makes the plain iteration N <- g(N) diverge (a 1e7 N/m ground at 10 ms did);
/// the secant through the last two iterates solves g(N) = N for any slope.
#[derive(Default)]
struct GroundSecant {
    last: Option<(f64, f64)>,
}

impl GroundSecant {
    /// The next force from the force `given` and what it gave back, `got`.
    fn next(&mut self, given: f64, got: f64) -> f64 {
        let next = match self.last {
            Some((x, g)) if given != x => {
                let slope = (got - g) / (given - x);
                if slope < 1.0 {
                    given + (got - given) / (1.0 - slope)
                } else {
                    got
                }
            }
            _ => got,
        };
        self.last = Some((given, got));
        // The ground pushes and never pulls.
        next.max(0.0)
    }
}

/// The contact point at a step's end as an iterate has it: the trolley's kinematics and the
/// beam's displacement, its rate and slope there.
pub(super) struct ContactEnd<'a> {
    pub trolley: &'a Kinematics,
    pub displacement: (Vector3<f64>, Vector3<f64>),
    pub slope: Vector3<f64>,
}

/// Work counters since the crane was built (diagnostics, not part of the state).
#[derive(Clone, Copy, Debug, Default, PartialEq, Eq)]
pub struct SolverStatistics {
    /// Internal steps taken.
    pub internal_steps: u64,
    /// Coupling iterations over all internal steps.
    pub coupling_iterations: u64,
    /// Re-equilibrations at jumps of the forcing.
    pub equilibrations: u64,
    /// Passes of the resolved-mode balance over all restarts at jumps: four each, one for a
    /// small jump of the drives (docs/model.md, "At a jump of the forcing").
    pub restart_passes: u64,
    /// Numeric factorisations of the effective stiffness.
    pub factorisations: u64,
}

impl Crane {
    /// Builds the model and its initial state from validated parameters.
    pub fn new(params: &CraneParameters) -> Result<Self, ModelError> {
        Self::with_load(params, true)
    }

    /// The model with its first inputs, which choose what hangs at the start
    /// (`payload.attached`: the load on the hook, or the hook alone, as
    /// [`set_inputs`](Self::set_inputs) before the first step does).
    pub fn with_inputs(params: &CraneParameters, inputs: CraneInputs) -> Result<Self, ModelError> {
        let mut crane = Self::with_load(params, inputs.payload_attached)?;
        crane.set_inputs(inputs)?;
        Ok(crane)
    }

    /// As [`with_inputs`](Self::with_inputs), for reading values while the inputs may still
    /// change (an FMU in initialization mode): a ground above the hook, which `payload.attached`
    /// false may yet allow, is not refused here (the start refuses it).
    pub fn for_inspection(
        params: &CraneParameters,
        inputs: CraneInputs,
    ) -> Result<Self, ModelError> {
        Self::with_inputs(params, inputs).or_else(|e| {
            if e.names(names::GROUND_Z) {
                // Read with the hook alone (its inputs say so: the start builds anew).
                let alone = CraneInputs {
                    payload_attached: false,
                    ..inputs
                };
                Self::with_inputs(params, alone).map_err(|_| e)
            } else {
                Err(e)
            }
        })
    }

    fn with_load(params: &CraneParameters, attached: bool) -> Result<Self, ModelError> {
        params.validate()?;
        let portal = params.portal.build()?;
        Self::build(params, &portal.frame, &portal.top_beam, attached)
    }

    /// The coupled model on another frame: the trolley travels the straight chain of elements
    /// `beam` (a simply supported beam, say); `params.portal` then only gives the section used
    /// for the moments and stresses at mid-span of that chain.
    pub fn on_frame(
        params: &CraneParameters,
        frame: &Frame,
        beam: &[usize],
    ) -> Result<Self, ModelError> {
        Self::build(params, frame, beam, true)
    }

    fn build(
        params: &CraneParameters,
        frame: &Frame,
        beam: &[usize],
        attached: bool,
    ) -> Result<Self, ModelError> {
        params.validate()?;
        let matrices = Arc::new(StructuralMatrices::assemble(frame));
        let count = 2.max(params.damping.modes[0]).max(params.damping.modes[1]);
        if count > matrices.dim() {
            return Err(ModelError::parameter(
                names::DAMPING_MODE2,
                count,
                format!("a mode number up to frame.nDof = {}", matrices.dim()),
            ));
        }
        // The period correction keeps the six lowest modes; each grid step corrects those it
        // resolves.
        let corrected = if params.solver.period_correction {
            CORRECTED_MODES.min(matrices.dim())
        } else {
            0
        };
        let modes = lowest_modes(&matrices, count.max(corrected))?;
        let d = &params.damping;
        let damping = if d.by_frequency {
            let w = d.frequencies.map(|f| 2.0 * std::f64::consts::PI * f);
            Rayleigh::fit_equal(w[0], w[1], d.ratio)?
        } else {
            let w = d.modes.map(|m| modes.angular_frequency(m - 1));
            Rayleigh::fit_equal(w[0], w[1], d.ratio)?
        };
        let method = GeneralizedAlphaParameters::generalized_alpha(params.solver.rho_inf);
        let mut integrator = GeneralizedAlpha::new(matrices.clone(), damping, method)?;
        integrator.set_nominal_step(params.solver.dt);
        if params.solver.period_correction {
            integrator.set_period_correction(PeriodCorrection::new(&matrices, &modes, &method));
        }
        let structure = Structure::new(frame, beam, matrices, params)?;
        if params.gantry.mode == MotionMode::Force && params.options.gantry_inertia {
            // The gantry's acceleration is an unknown of each step: its inertial load on the
            // frame enters the solve as a column of its own.
            integrator.set_base_load(&structure.gantry_load);
        }
        let gravity = Vector3::new(0.0, 0.0, -params.gravity);
        let load = ContactLoad {
            trolley_mass: params.trolley_mass,
            payload: Payload {
                mass: params.hanging_mass(true),
                model: params.payload.model,
                gravity,
                external: Vector3::zeros(),
                ground: 0.0,
            },
            convective: params.options.convective_terms,
        };
        let calculated = CalculatedParameters {
            n_dof: structure.matrices.dim(),
            f1: modes.frequency_hz(0),
            f2: modes.frequency_hz(1),
            alpha_m: damping.alpha_m,
            beta_k: damping.beta_k,
            static_midspan_z: structure.static_midspan_deflection(params)?,
        };
        let state = CraneState::initial(params, &structure, attached)?;
        let n = structure.matrices.dim();
        let buffers = AxisBuffers::new(params, &structure);
        let mut crane = Self {
            params: *params,
            calculated,
            structure,
            integrator,
            load,
            backup: state.clone(),
            reaction_work: ReactionWork::default(),
            last_contact: LastContact::default(),
            state,
            events: Vec::new(),
            external: vec![0.0; n],
            // Room for the grid, breakpoint and node-crossing cuts of usual steps.
            cuts: Vec::with_capacity(64),
            buffers,
            member_wind: MemberLoad::default(),
            ground_law: Ground::of(params),
            statistics: SolverStatistics::default(),
            #[cfg(test)]
            explicit_payload_inertia: false,
        };
        crane.start()?;
        Ok(crane)
    }

    /// The start at t = 0 from the initial state: equilibrated, the account opened.
    fn start(&mut self) -> Result<(), ModelError> {
        let inside = 0.5 * self.params.solver.dt;
        self.hold_load();
        self.hold_wind();
        let start = self.forcing(0.0, inside);
        self.equilibrate(&start);
        if self.state.forcing.attached {
            self.check_ground_below_hook()?;
        }
        self.open_energy_account();
        self.check_step_resolves_swing();
        self.update_outputs();
        Ok(())
    }

    /// Before the first step, `payload.attached` chooses what hangs at the start: the load on
    /// the hook (the default) or the hook alone, each in its own static equilibrium (a load
    /// released at t = 0 would instead set the frame swinging).
    fn start_with_load(&mut self, attached: bool) -> Result<(), ModelError> {
        self.state = CraneState::initial(&self.params, &self.structure, attached)?;
        self.start()?;
        self.backup.clone_from(&self.state);
        Ok(())
    }

    /// The parameters the model was built with.
    pub fn parameters(&self) -> &CraneParameters {
        &self.params
    }

    /// Values derived from the parameters (frequencies, damping, static deflection).
    pub fn calculated(&self) -> &CalculatedParameters {
        &self.calculated
    }

    /// Outputs at the current time.
    pub fn outputs(&self) -> &CraneOutputs {
        &self.state.outputs
    }

    /// Current simulation time \[s\].
    pub fn time(&self) -> f64 {
        self.state.time
    }

    /// The payload's swing state (unit vector or angles, with rates).
    pub fn swing(&self) -> crate::loads::payload::Swing {
        self.state.swing
    }

    /// Cable length, rate and acceleration now.
    pub fn cable(&self) -> Cable {
        cable_of(&self.state.forcing.hoist)
    }

    /// Acceleration of the contact point (trolley) in the ground frame now.
    pub fn contact_acceleration(&self) -> Vector3<f64> {
        self.state.contact_acceleration
    }

    /// The drive inputs in effect.
    pub fn inputs(&self) -> CraneInputs {
        self.state.inputs
    }

    /// Sets the drive inputs, held constant over the next communication step.
    pub fn set_inputs(&mut self, inputs: CraneInputs) -> Result<(), ModelError> {
        let named = [
            (names::TROLLEY_ACCELERATION_IN, inputs.trolley_acceleration),
            (names::GANTRY_ACCELERATION_IN, inputs.gantry_acceleration),
            (names::HOIST_ACCELERATION_IN, inputs.hoist_acceleration),
            (names::HOIST_FORCE_IN, inputs.hoist_force),
            (names::TROLLEY_FORCE_IN, inputs.trolley_force),
            (names::GANTRY_FORCE_IN, inputs.gantry_force),
            (names::WIND_SPEED, inputs.wind_speed),
            (names::WIND_DIRECTION, inputs.wind_direction),
        ];
        for (name, value) in named {
            if !value.is_finite() {
                return Err(ModelError::parameter(name, value, "a finite value"));
            }
        }
        if !inputs.payload_attached && self.params.hook_mass == 0.0 {
            return Err(ModelError::parameter(
                names::PAYLOAD_ATTACHED,
                false,
                "true while hook.mass = 0 (releasing the load would leave nothing on the cable; \
                 give the hook block its mass)",
            ));
        }
        let at_start = self.state.time == 0.0 && self.statistics.internal_steps == 0;
        if at_start && inputs.payload_attached != self.state.forcing.attached {
            self.start_with_load(inputs.payload_attached)?;
        }
        self.state.inputs = inputs;
        Ok(())
    }

    /// Advances by one communication step of length `h` > 0.
    pub fn do_step(&mut self, h: f64) -> Result<(), ModelError> {
        self.do_step_from(self.state.time, h)
    }

    /// Advances by one communication step of length `h` > 0 from the master's communication
    /// point `t0`, which may differ from the model's time by the master's rounding (at most
    /// [`TIME_TOLERANCE`]): the step is [t0, t0 + h], so that masters that name the same times
    /// up to rounding see the same cut points, and the model's time never drifts from theirs.
    pub fn do_step_from(&mut self, t0: f64, h: f64) -> Result<(), ModelError> {
        let now = self.state.time;
        let tolerance = TIME_TOLERANCE * (1.0 + now.abs());
        if (t0 - now).abs().is_nan() || (t0 - now).abs() > tolerance {
            return Err(ModelError::parameter(
                "communication point",
                t0,
                format!("the model's time {now} s within {tolerance:e} s"),
            ));
        }
        if !(h.is_finite() && h > 0.0) {
            return Err(ModelError::parameter(
                "communication step",
                h,
                "a finite value > 0",
            ));
        }
        let dt = self.params.solver.dt;
        let steps = internal_steps(h, dt);
        if steps > MAX_INTERNAL_STEPS as f64 {
            return Err(ModelError::parameter(
                "communication step",
                h,
                format!(
                    "at most {MAX_INTERNAL_STEPS} internal steps of solver.dt = {dt} s per step"
                ),
            ));
        }
        self.backup.clone_from(&self.state);
        self.state.time = t0;
        let events_before = self.events.len();
        match self.advance(h, steps as usize) {
            Ok(()) => Ok(()),
            Err(e) => {
                std::mem::swap(&mut self.state, &mut self.backup);
                self.events.truncate(events_before);
                Err(e)
            }
        }
    }

    fn advance(&mut self, h: f64, steps: usize) -> Result<(), ModelError> {
        let (t0, t1) = (self.state.time, self.state.time + h);
        self.state.alarms.begin_step();
        self.plan_inputs(t0, t1);
        self.cut_points(t0, t1);
        let cuts = std::mem::take(&mut self.cuts);
        let mut ta = t0;
        let regular = h / steps as f64;
        let mut ends = StepEnds::new(t0, t1, steps, &cuts);
        let grid = GridStep {
            regular,
            settling: Settling::new(self.damping(), regular),
            merge: ends.merge(),
        };
        let result = ends.try_for_each(|tb| {
            let r = self.grid_step(ta, tb, &grid);
            ta = tb;
            r
        });
        self.cuts = cuts;
        result?;
        self.state.time = t1;
        self.check_finite()?;
        self.report_not_converged();
        self.check_step_resolves_swing();
        self.state.alarms.end_step();
        self.update_outputs();
        Ok(())
    }

    /// One step [ta, tb] of the communication step's grid: an internal step, or, when it starts
    /// in the settling window of a planned jump, the window's parts of it
    /// ([`Settling::parts`]). The integrator restarts ã at each change of the step
    /// length; with the average-acceleration rule the first regular step after a window also
    /// restarts from zero accelerations.
    fn grid_step(&mut self, ta: f64, tb: f64, grid: &GridStep) -> Result<(), ModelError> {
        let parts = self.settling_parts(ta, grid);
        if parts == 1 {
            return self.internal_step(ta, tb, grid.regular);
        }
        if parts != self.settling_parts(ta - grid.regular, grid) {
            self.state.structure.restart_pseudo_acceleration();
        }
        let part = grid.regular / parts as f64;
        let n = internal_steps(tb - ta, part) as usize;
        let mut a = ta;
        StepEnds::new(ta, tb, n, &[]).try_for_each(|b| {
            let r = self.internal_step(a, b, part);
            a = b;
            r
        })?;
        if self.settling_parts(tb, grid) == 1 {
            self.state.structure.restart_pseudo_acceleration();
            // What the window leaves in the modes the regular step does not follow (at most
            // 15 % of their transient) the dissipative method damps as it goes; the
            // average-acceleration rule would keep it ringing (150-500 times the reference's
            // after the default's stop at 8 s), so there it is made quasi-static at once.
            self.state.restart_pending = self.params.solver.rho_inf >= 1.0;
        }
        Ok(())
    }

    /// The parts a grid step starting at `t` is divided into: those of the most recent
    /// corner of a prescribed drive (one a merge distance ahead counts: the step ends were
    /// moved onto it), 1 outside every settling window.
    fn settling_parts(&self, t: f64, grid: &GridStep) -> usize {
        let s = &self.state;
        let at = t + grid.merge;
        [&s.trolley, &s.gantry, &s.hoist]
            .into_iter()
            .filter_map(|drive| drive.last_corner(at).map(|corner| (drive, corner)))
            .map(|(drive, corner)| {
                let window = grid.settling.parts(grid.settling.steps_since(corner, t));
                window.max(grid.settling.pulse_parts(corner, drive.next_corner(at)))
            })
            .max()
            .unwrap_or(1)
    }

    /// Input-mode drives take their acceleration for [t0, t1]; end stops are reported once per
    /// episode (the hoist's minimum length is reported by the internal step that reaches it).
    fn plan_inputs(&mut self, t0: f64, t1: f64) {
        let inputs = self.state.inputs;
        let hoist_acceleration = if self.force_driven_hoist() {
            // The rope force's acceleration now: the predictor each internal step corrects.
            self.cable_acceleration_now()
        } else {
            inputs.hoist_acceleration
        };
        let (force_driven, base_driven) = (self.force_driven_trolley(), self.force_driven_gantry());
        let s = &mut self.state;
        // A force-driven trolley: the acceleration now as the predictor each internal step
        // corrects (and reports an end stop from).
        let trolley_acceleration = if force_driven {
            s.forcing.trolley.acceleration
        } else {
            inputs.trolley_acceleration
        };
        let gantry_acceleration = if base_driven {
            s.forcing.gantry.acceleration
        } else {
            inputs.gantry_acceleration
        };
        // An emergency stop brakes every axis that is not force-driven (a force-driven one
        // is braked by its drive train, outside this model).
        let stop = inputs.emergency_stop;
        let p = &self.params;
        let axes = [
            (
                &mut s.trolley,
                trolley_acceleration,
                p.trolley.brake_deceleration,
                force_driven,
            ),
            (
                &mut s.gantry,
                gantry_acceleration,
                p.gantry.brake_deceleration,
                base_driven,
            ),
            (
                &mut s.hoist,
                hoist_acceleration,
                p.hoist.brake_deceleration,
                p.hoist.mode == HoistMode::Force,
            ),
        ];
        let mut hits = axes.map(|(drive, input, brake_deceleration, forced)| {
            if !forced && (stop || drive.is_braked()) {
                drive.brake(t0, t1, brake_deceleration)
            } else {
                drive.plan(t0, t1, input)
            }
        });
        let hit = hits[0].take();
        let held = s.trolley.held_at_limit();
        if !force_driven {
            self.note_end_stop(hit, held, t0);
        }
    }

    /// Raises the end-stop alarm when the trolley reached a stop (`hit`) or stands at one
    /// (`held`, from time `t0`), with a warning once per episode.
    fn note_end_stop(&mut self, hit: Option<LimitHit>, held: bool, t0: f64) {
        let s = &mut self.state;
        if hit.is_none() && !held {
            return;
        }
        s.alarms.end_stop = true;
        if s.alarms.end_stop_reported {
            return;
        }
        s.alarms.end_stop_reported = true;
        let (time, position) = match hit {
            Some(h) => (h.time, h.position),
            None => (t0, s.trolley.kinematics(t0, t0).position),
        };
        let (lower, upper) = s.trolley.limits();
        let input = if self.force_driven_trolley() {
            names::TROLLEY_FORCE_IN
        } else {
            names::TROLLEY_ACCELERATION_IN
        };
        self.events.push(ModelEvent {
            level: EventLevel::Warning,
            time,
            message: format!(
                "the trolley reached its end stop at s = {position} m (travel limited to \
                 {lower} m .. frame.L = {upper} m) and stopped there; it stays until the \
                 {input} points back"
            ),
        });
    }

    /// Where the forcing jumps inside (t0, t1), sorted: drive corners, node crossings, the
    /// planned paths reaching a buffer (the equal split is merged in by [`StepEnds`], so no
    /// step holds a vector of its internal steps).
    fn cut_points(&mut self, t0: f64, t1: f64) {
        // (A prescribed axis's buffer does not change the motion: no cut for it.)
        let forced = (self.force_driven_trolley(), self.force_driven_gantry());
        let cuts = &mut self.cuts;
        cuts.clear();
        let s = &self.state;
        for drive in [&s.trolley, &s.gantry, &s.hoist] {
            cuts.extend(drive.breakpoints(t0, t1));
        }
        s.trolley
            .crossings(t0, t1, &self.structure.interior_nodes, cuts);
        let rope = self.params.hoist.mode == HoistMode::Force;
        for (buffers, drive, forced) in [
            (&self.buffers.trolley, &s.trolley, forced.0),
            (&self.buffers.gantry, &s.gantry, forced.1),
            (&self.buffers.hoist, &s.hoist, rope),
        ] {
            if let Some(b) = buffers.filter(|_| forced) {
                drive.crossings(t0, t1, &b.faces(), cuts);
            }
        }
        cuts.sort_by(f64::total_cmp);
    }

    /// Drive kinematics and contact element at time t on the segments in force at `inside`.
    /// A force-driven trolley or gantry keeps the acceleration of the last step end (its
    /// balance is solved in the step) and carries its drive force.
    fn forcing(&self, t: f64, inside: f64) -> Forcing {
        let s = &self.state;
        let force_driven = self.force_driven_trolley();
        let mut trolley = s.trolley.kinematics(t, inside);
        if force_driven {
            trolley.acceleration = s.forcing.trolley.acceleration;
        }
        let base_driven = self.force_driven_gantry();
        let mut gantry = s.gantry.kinematics(t, inside);
        if base_driven {
            gantry.acceleration = s.forcing.gantry.acceleration;
        }
        let mid = s.trolley.kinematics(inside, inside);
        let travel = Travel::of_speed(mid.velocity);
        let (element, _) = self.structure.line.locate(mid.position, travel);
        Forcing {
            element,
            trolley,
            gantry,
            hoist: s.hoist.kinematics(t, inside),
            trolley_force: if force_driven {
                s.inputs.trolley_force
            } else {
                0.0
            },
            gantry_force: if base_driven {
                s.inputs.gantry_force
            } else {
                0.0
            },
            attached: s.inputs.payload_attached,
            landed: s.landed.is_some(),
            wind: if (self.params.wind.payload_area > 0.0 && self.load.payload.is_present())
                || self.params.wind.member_width > 0.0
            {
                [s.inputs.wind_speed, s.inputs.wind_direction]
            } else {
                [0.0; 2]
            },
            // In contact over the step (at its middle), for the axes whose motion the buffers
            // change: a prescribed axis's buffer changes only what its drive must deliver.
            rope_buffer: self
                .buffers
                .hoist
                .is_some_and(|b| b.engaged(s.hoist.kinematics(inside, inside).position)),
            buffers: [
                force_driven
                    && self
                        .buffers
                        .trolley
                        .is_some_and(|b| b.engaged(mid.position)),
                base_driven
                    && self
                        .buffers
                        .gantry
                        .is_some_and(|b| b.engaged(s.gantry.kinematics(inside, inside).position)),
            ],
        }
    }

    fn free_load(&mut self, gantry_acceleration: f64) {
        let st = &self.structure;
        for ((f, w), g) in self
            .external
            .iter_mut()
            .zip(&st.self_weight)
            .zip(&st.gantry_load)
        {
            *f = w + g * gantry_acceleration;
        }
        if !self.member_wind.free.is_empty() {
            for (f, w) in self.external.iter_mut().zip(&self.member_wind.free) {
                *f += w;
            }
        }
    }

    /// Accelerations in equilibrium with the forcing just after a jump (the state's a_n^+),
    /// with the payload keeping its absolute velocity if the contact point's speed jumped:
    /// the outputs at t = 0.
    fn equilibrate(&mut self, start: &Forcing) {
        self.balance_accelerations(start, None)
            .expect("the mass matrix is factorised once, at construction");
        self.retake_energy_rates();
        self.statistics.equilibrations += 1;
    }

    /// At a jump of the forcing before a step of length `dt`: the accelerations' jump in the
    /// modes that step resolves ([`GeneralizedAlpha::prepare_resolved_equilibrium`], in
    /// [`RESOLVED_PASSES`] passes; one for a [`SMALL_JUMP`] of the `drives_only`); the
    /// unresolved modes stay quasi-static.
    fn restart_at_jump(
        &mut self,
        start: &Forcing,
        dt: f64,
        drives_only: bool,
    ) -> Result<(), ModelError> {
        for pass in 0..RESOLVED_PASSES {
            let before = self.state.contact_acceleration;
            self.balance_accelerations(start, Some(dt))?;
            self.statistics.restart_passes += 1;
            let moved = (self.state.contact_acceleration - before).norm();
            if pass == 0 && drives_only && moved <= SMALL_JUMP * self.params.gravity {
                break;
            }
        }
        self.retake_energy_rates();
        self.statistics.equilibrations += 1;
        Ok(())
    }

    /// One balance of the accelerations with the forcing `start`: with M (`step` None) or in
    /// the modes a step of that length resolves.
    fn balance_accelerations(
        &mut self,
        start: &Forcing,
        step: Option<f64>,
    ) -> Result<(), ModelError> {
        let previous = self.state.forcing;
        let dv = Vector3::new(
            start.trolley.velocity - previous.trolley.velocity,
            start.gantry.velocity - previous.gantry.velocity,
            0.0,
        );
        if previous.element != usize::MAX && dv != Vector3::zeros() {
            self.state.swing = self
                .state
                .swing
                .after_support_velocity_jump(&dv, start.hoist.position);
        }
        // Kept for the restart's later passes and the energy rates after them.
        let cp = self
            .last_contact
            .at(&self.structure.line, start.element, start.trolley.position);
        let q = &self.state.structure;
        let deformation = ContactDeformation {
            slope: cp.slope.interpolate(&q.q),
            slope_rate: cp.slope.interpolate(&q.q_d),
            curvature: cp.curvature.interpolate(&q.q),
        };
        let mut motion = CarriageMotion {
            trolley: start.trolley,
            gantry: start.gantry,
        };
        let swing = self.state.swing;
        let cable = cable_of(&start.hoist);
        let base_driven = self.force_driven_gantry();
        self.free_load(if base_driven {
            0.0
        } else {
            start.gantry.acceleration
        });
        let (q, shape) = (&self.state.structure, Some(&cp.shape));
        match step {
            Some(dt) => {
                self.integrator
                    .prepare_resolved_equilibrium(q, &self.external, shape, dt)?
            }
            None => self
                .integrator
                .prepare_equilibrium(q, &self.external, shape),
        }
        // The frame's Y momentum rate, only where the gantry's balance needs it.
        let momentum = base_driven.then(|| {
            self.integrator
                .scalar_functional(&self.structure.gantry_momentum)
        });
        let axes = (self.force_driven_trolley(), base_driven);
        // The force-driven axes, coupled only through the frame: solved in turn (Gauss-Seidel)
        // until neither acceleration moves by more than the coupling tolerance.
        let solver = self.params.solver;
        for _ in 0..solver.max_iterations {
            let before = (motion.trolley.acceleration, motion.gantry.acceleration);
            let base = self.base_amplitude(&motion);
            if axes.0 {
                let buffers = self.buffers.trolley.as_ref();
                let buffer = BufferPush::of(buffers, &motion.trolley, start.buffers[0], None);
                let balanced = self.balanced_trolley_acceleration(
                    &motion,
                    &deformation,
                    (&swing, &cable),
                    base,
                    buffer,
                );
                motion.trolley.acceleration = if self.stop_holds(&start.trolley, balanced) {
                    0.0
                } else {
                    balanced
                };
            }
            if let Some(momentum) = &momentum {
                let buffers = self.buffers.gantry.as_ref();
                let buffer = BufferPush::of(buffers, &motion.gantry, start.buffers[1], None);
                motion.gantry.acceleration = self.balanced_gantry_acceleration(
                    &motion,
                    &deformation,
                    (&swing, &cable),
                    (momentum, buffer),
                );
            }
            let change = (motion.trolley.acceleration - before.0)
                .abs()
                .max((motion.gantry.acceleration - before.1).abs());
            if axes != (true, true) || change <= solver.tolerance * self.params.gravity {
                break;
            }
        }
        let base = self.base_amplitude(&motion);
        let a_rigid = self.load.rigid_acceleration(&motion, &deformation);
        let inertia = self.point_inertia(&swing);
        let force = self.point_force(&swing, &cable, &a_rigid);
        let (acceleration, total_force) = self.integrator.point_balance(&inertia, &force, base);
        self.integrator
            .finish_equilibrium(&mut self.state.structure, &total_force, base);
        self.state.contact_acceleration = a_rigid + acceleration;
        self.state.contact_force = total_force;
        self.state.forcing = *start;
        self.state.forcing.trolley = motion.trolley;
        self.state.forcing.gantry = motion.gantry;
        Ok(())
    }

    fn check_finite(&self) -> Result<(), ModelError> {
        let s = &self.state;
        let q = &s.structure;
        if !(all_finite(&q.q) && all_finite(&q.q_d) && all_finite(&q.q_dd)) {
            return Err(ModelError::NonFinite("structural displacement".into()));
        }
        if !(s.contact_acceleration.iter().all(|x| x.is_finite()) && s.swing.is_finite()) {
            return Err(ModelError::NonFinite("payload swing".into()));
        }
        Ok(())
    }

    /// Work done so far: internal steps, coupling iterations, re-equilibrations, factorisations.
    pub fn statistics(&self) -> SolverStatistics {
        SolverStatistics {
            factorisations: self.integrator.factorisation_count() as u64,
            ..self.statistics
        }
    }

    /// Rayleigh damping in use.
    pub fn damping(&self) -> Rayleigh {
        self.integrator.damping()
    }

    /// The complete dynamic state.
    pub fn save_state(&self) -> CraneState {
        self.state.clone()
    }

    /// Restores a state taken from a crane with the same parameters.
    pub fn restore_state(&mut self, state: &CraneState) -> Result<(), ModelError> {
        state.check_compatible(&self.params, self.structure.matrices.dim())?;
        self.state = state.clone();
        self.update_outputs();
        Ok(())
    }

    /// Events (warnings, notes) raised since the last call, oldest first.
    pub fn take_events(&mut self) -> Vec<ModelEvent> {
        std::mem::take(&mut self.events)
    }

    pub(super) fn push_event(&mut self, level: EventLevel, message: String) {
        self.events.push(ModelEvent {
            level,
            time: self.state.time,
            message,
        });
    }
}

/// A force-driven trolley at an end stop within an internal step: reached, or held there.
#[derive(Clone, Copy, Debug, Default)]
struct TrolleyStop {
    hit: Option<LimitHit>,
    held: bool,
}

/// The cable as the hoist's kinematics.
pub(super) fn cable_of(hoist: &Kinematics) -> Cable {
    Cable {
        length: hoist.position,
        rate: hoist.velocity,
        acceleration: hoist.acceleration,
    }
}

impl Structure {
    fn new(
        frame: &Frame,
        beam: &[usize],
        matrices: Arc<StructuralMatrices>,
        params: &CraneParameters,
    ) -> Result<Self, ModelError> {
        let interpolation = if params.options.smooth_contact {
            Interpolation::SmoothAxial
        } else {
            Interpolation::Element
        };
        let line = BeamLine::new(frame, beam)?.with_interpolation(interpolation);
        let shape = DeformedShape::new(frame, beam)?;
        let nodes = line.node_positions();
        let interior_nodes = nodes[1..nodes.len() - 1].to_vec();
        let unit_gantry = matrices.rigid_body_inertia_load(frame, 1, 1.0);
        let gantry_momentum: Vec<f64> = unit_gantry.iter().map(|v| -v).collect();
        let gantry_load = if params.options.gantry_inertia {
            unit_gantry
        } else {
            vec![0.0; matrices.dim()]
        };
        let self_weight = if params.options.self_weight {
            matrices.rigid_body_inertia_load(frame, 2, params.gravity)
        } else {
            vec![0.0; matrices.dim()]
        };
        let r_free = frame.translation_influence(1);
        let r_restrained = matrices.supports.translation_influence(1);
        let structural_mass = structural_mass(frame);
        let half = 0.5 * line.length();
        let midspan = [
            line.contact_point(half, Travel::Backward),
            line.contact_point(half, Travel::Forward),
        ];
        Ok(Self {
            matrices,
            line,
            interior_nodes,
            gantry_load,
            gantry_momentum,
            structural_mass,
            self_weight,
            r_free,
            r_restrained,
            midspan,
            shape,
            wind_members: WindMembers::new(frame),
        })
    }

    /// Static mid-span deflection with trolley and payload at mid-span (`static.midspanZ`).
    fn static_midspan_deflection(&self, params: &CraneParameters) -> Result<f64, ModelError> {
        let weight = (params.trolley_mass + params.hanging_mass(true)) * params.gravity;
        let q =
            self.static_deflection(0.5 * self.line.length(), &Vector3::new(0.0, 0.0, -weight))?;
        Ok(self.midspan[1].shape.interpolate(&q)[2])
    }

    /// K q = N(s) f (+ self-weight): the deflection under a contact force f at s.
    pub(super) fn static_deflection(
        &self,
        s: f64,
        force: &Vector3<f64>,
    ) -> Result<Vec<f64>, ModelError> {
        let mut load = self.self_weight.clone();
        self.line
            .contact_point(s, Travel::Forward)
            .shape
            .distribute(force, &mut load);
        Ok(solve_static(&self.matrices, &load)?.q)
    }
}

/// Total mass of the frame (rho A l over all elements): r_Y^T M r_Y of the consistent mass.
fn structural_mass(frame: &Frame) -> f64 {
    frame
        .elements
        .iter()
        .map(|e| e.element.material.density * e.element.section.area * e.element.length)
        .sum()
}

/// True when no value is NaN or infinite: x * 0 is zero exactly when x is finite, and the
/// products summed in four independent lanes vectorise (a short-circuiting search does not).
fn all_finite(values: &[f64]) -> bool {
    let (chunks, rest) = values.as_chunks::<4>();
    let mut lanes = [0.0; 4];
    for chunk in chunks {
        for (lane, x) in lanes.iter_mut().zip(chunk) {
            *lane += x * 0.0;
        }
    }
    lanes.iter().chain(rest).all(|x| x.is_finite())
}

impl Crane {
    /// Whether the cable length moves under the rope force (`hoist.mode = 2`).
    pub(super) fn force_driven_hoist(&self) -> bool {
        self.params.hoist.mode == HoistMode::Force && self.load.payload.is_present()
    }

    /// The cable tension: that of a force-driven hoist's rope (the pull plus the drum's
    /// inertia), else what the payload's motion on the prescribed cable needs.
    pub(super) fn hoist_tension(&self, swing: &Swing, cable: &Cable, a_c: &Vector3<f64>) -> f64 {
        let payload = &self.load.payload;
        match (payload.is_present(), self.force_driven_hoist()) {
            (false, _) => 0.0,
            (true, true) => payload.rope_tension(
                swing,
                cable.length,
                a_c,
                self.rope_pull_now(),
                self.params.hoist.drive_mass,
            ),
            (true, false) => payload.tension(swing, cable, a_c),
        }
    }

    /// The force the hoist drive delivers to the rope: the pull of a force-driven hoist, else
    /// the cable tension (`drive.hoistForce`).
    pub(super) fn hoist_drive_force(
        &self,
        swing: &Swing,
        cable: &Cable,
        a_c: &Vector3<f64>,
    ) -> f64 {
        if self.force_driven_hoist() {
            self.state.inputs.hoist_force
        } else {
            self.hoist_tension(swing, cable, a_c)
        }
    }

    /// The cable's force on the trolley (see [`hoist_tension`](Self::hoist_tension)).
    pub(super) fn cable_pull(
        &self,
        swing: &Swing,
        cable: &Cable,
        a_c: &Vector3<f64>,
    ) -> Vector3<f64> {
        let payload = &self.load.payload;
        if self.force_driven_hoist() {
            payload.cable_force_of_tension(swing, self.hoist_tension(swing, cable, a_c))
        } else {
            payload.cable_force(swing, cable, a_c)
        }
    }

    /// The inertia the contact point carries in the implicit solve: the trolley's, and the
    /// payload's along a prescribed cable, or along a force-driven one the payload and the
    /// drum in series.
    fn point_inertia(&self, swing: &Swing) -> Matrix3<f64> {
        if self.force_driven_hoist() {
            Matrix3::identity() * self.load.trolley_mass
                + self
                    .load
                    .payload
                    .rope_inertia(swing, self.params.hoist.drive_mass)
        } else {
            self.load.inertia(swing)
        }
    }

    /// The force of trolley and cable on the beam, f = T + m_T (g - a_c).
    fn point_force(&self, swing: &Swing, cable: &Cable, a_c: &Vector3<f64>) -> Vector3<f64> {
        self.cable_pull(swing, cable, a_c)
            + self.load.trolley_mass * (self.load.payload.gravity - a_c)
    }

    /// The cable's acceleration under the rope force now (force-driven hoist).
    pub(super) fn cable_acceleration_now(&self) -> f64 {
        let s = &self.state;
        self.load.payload.cable_acceleration(
            &s.swing,
            s.forcing.hoist.position,
            &s.contact_acceleration,
            self.rope_pull_now(),
            self.params.hoist.drive_mass,
        )
    }

    /// What pulls the rope of a force-driven hoist with its kinematics `k`: the drive's pull
    /// (`hoist.forceIn`) less the rope-limit buffers' force along the rope (+ paying out), in
    /// contact if `engaged` (as the step's middle has it: contact begins with the damper's
    /// force, a jump).
    pub(super) fn rope_pull(&self, k: &Kinematics, engaged: bool) -> f64 {
        self.state.inputs.hoist_force - self.rope_buffer_force(k, engaged)
    }

    /// [`rope_pull`](Self::rope_pull) now.
    fn rope_pull_now(&self) -> f64 {
        let f = &self.state.forcing;
        self.rope_pull(&f.hoist, f.rope_buffer)
    }

    /// The rope-limit buffers' force along the rope (+ paying out) at `k`, in contact if
    /// `engaged`.
    pub(super) fn rope_buffer_force(&self, k: &Kinematics, engaged: bool) -> f64 {
        self.buffers
            .hoist
            .map_or(0.0, |b| b.force(k.position, k.velocity, engaged))
    }

    /// Whether the trolley moves under its drive force (`trolley.mode = 4`).
    pub(super) fn force_driven_trolley(&self) -> bool {
        self.params.trolley.mode == MotionMode::Force
    }

    /// Force mode: the trolley acceleration s_dd that balances the drive along the beam,
    /// `F_in - m_d s_dd + f(s_dd) . tau = 0`, with tau = e_X + N'^T q the deformed tangent and
    /// f the force of trolley and cable on the beam (after the structure's implicit response),
    /// with the end buffers' push F_b (linearised in s_dd). f is affine in s_dd, so its values
    /// at s_dd = 0 and 1 give the root exactly.
    fn balanced_trolley_acceleration(
        &self,
        motion: &CarriageMotion,
        deformation: &ContactDeformation,
        (swing, cable): (&Swing, &Cable),
        base: f64,
        buffer: BufferPush,
    ) -> f64 {
        let inertia = self.point_inertia(swing);
        let force_on_beam = |s_dd: f64| {
            let mut m = *motion;
            m.trolley.acceleration = s_dd;
            self.total_point_force(&m, deformation, (swing, cable), &inertia, base)
        };
        let tangent = Vector3::x() + deformation.slope;
        let (f0, f1) = (force_on_beam(0.0), force_on_beam(1.0));
        // The trolley's, the drive's and the carried payload's inertia along the beam (> 0),
        // and the buffer's stiffness in s_dd.
        let inertia_along = self.params.trolley_drive_mass - (f1 - f0).dot(&tangent) - buffer.slope;
        (self.state.inputs.trolley_force + buffer.at(0.0) + f0.dot(&tangent)) / inertia_along
    }

    /// The total force of trolley and cable on the beam for carriage motion `motion`, after
    /// the structure's implicit response in the prepared step or equilibrium (base amplitude
    /// `base`): what the force modes' balances are affine functions of.
    fn total_point_force(
        &self,
        motion: &CarriageMotion,
        deformation: &ContactDeformation,
        (swing, cable): (&Swing, &Cable),
        inertia: &Matrix3<f64>,
        base: f64,
    ) -> Vector3<f64> {
        let a_rigid = self.load.rigid_acceleration(motion, deformation);
        let force = self.point_force(swing, cable, &a_rigid);
        self.integrator.point_balance(inertia, &force, base).1
    }

    /// Whether the gantry moves under its drive force (`gantry.mode = 4`).
    pub(super) fn force_driven_gantry(&self) -> bool {
        self.params.gantry.mode == MotionMode::Force
    }

    /// The amplitude of the structure's base load column: the gantry's acceleration when it is
    /// an unknown of the step (force mode), else 0 (a prescribed one is in the load).
    fn base_amplitude(&self, motion: &CarriageMotion) -> f64 {
        if self.force_driven_gantry() {
            motion.gantry.acceleration
        } else {
            0.0
        }
    }

    /// Force mode of the gantry: the acceleration a_G that balances its drive against the Y
    /// momentum rate of everything it carries, `F_G - m_dG a_G = m^T q_dd + M_s a_G - f_Y`
    /// (frame, with m the frame's Y momentum per unit free acceleration and M_s its mass;
    /// trolley and payload through the force f they put on the beam, `m_T a_cY - T_Y = -f_Y`).
    /// Everything is affine in a_G through the base load column, so two evaluations give it.
    fn balanced_gantry_acceleration(
        &self,
        motion: &CarriageMotion,
        deformation: &ContactDeformation,
        (swing, cable): (&Swing, &Cable),
        (momentum, buffer): (&ScalarFunctional, BufferPush),
    ) -> f64 {
        let inertia = self.point_inertia(swing);
        let (drive, drive_mass) = (
            self.state.inputs.gantry_force,
            self.params.gantry_drive_mass,
        );
        let structural_mass = self.structure.structural_mass;
        let residual = |a_g: f64| {
            let mut m = *motion;
            m.gantry.acceleration = a_g;
            let f = self.total_point_force(&m, deformation, (swing, cable), &inertia, a_g);
            drive + buffer.at(a_g) + self.member_wind.total.y
                - drive_mass * a_g
                - (momentum.at(&f, a_g) + structural_mass * a_g - f.y)
        };
        let (r0, r1) = (residual(0.0), residual(1.0));
        r0 / (r0 - r1)
    }

    /// True when the trolley stands at an end stop (`k`) and `s_dd` would push it further
    /// out: the stop takes the drive's force and the trolley stays.
    fn stop_holds(&self, k: &Kinematics, s_dd: f64) -> bool {
        let (lower, upper) = self.state.trolley.limits();
        (k.position <= lower && k.velocity <= 0.0 && s_dd < 0.0)
            || (k.position >= upper && k.velocity >= 0.0 && s_dd > 0.0)
    }

    /// One coupling iteration's trolley motion at the end of [ta, tb] in force mode: the
    /// balanced acceleration s_dd_end, and the path with the mean acceleration
    /// (s_dd_start + s_dd_end) / 2 (the average-acceleration rule for the trolley's own DOF).
    /// A stop reached in the step holds the trolley for the rest of it.
    fn trolley_step_acceleration(
        &mut self,
        (ta, tb): (f64, f64),
        (start, in_buffer): (&Kinematics, bool),
        (motion, deformation): (&CarriageMotion, &ContactDeformation),
        (swing, cable): (&Swing, &Cable),
        stop: &mut TrolleyStop,
    ) -> Kinematics {
        if stop.hit.is_some() {
            // Kept for the rest of the step: re-planning could lose the stop between iterations.
            return Kinematics {
                acceleration: 0.0,
                ..self.state.trolley.kinematics(tb, tb)
            };
        }
        let base = self.base_amplitude(motion);
        let buffers = self.buffers.trolley.as_ref();
        let buffer = BufferPush::of(buffers, &motion.trolley, in_buffer, Some(tb - ta));
        let balanced =
            self.balanced_trolley_acceleration(motion, deformation, (swing, cable), base, buffer);
        stop.held = self.stop_holds(start, balanced);
        let s_dd = if stop.held { 0.0 } else { balanced };
        let (end, hit) = self
            .state
            .trolley
            .plan_average(ta, tb, start.acceleration, s_dd);
        stop.hit = hit;
        end
    }

    /// Whether the coupling lags the payload's inertia (only the divergence test sets this).
    fn lags_payload_inertia(&self) -> bool {
        #[cfg(test)]
        return self.explicit_payload_inertia;
        #[cfg(not(test))]
        false
    }
}

#[cfg(test)]
mod tests {
    use super::{all_finite, Crane};
    use crate::CraneParameters;

    #[test]
    fn all_finite_finds_every_non_finite_value_wherever_it_is() {
        // In the four-lane chunks and in the remainder, and next to huge finite values
        // (whose products with zero must not overflow into a false alarm).
        let mut v = vec![f64::MAX; 11];
        assert!(all_finite(&v));
        for i in 0..v.len() {
            for bad in [f64::NAN, f64::INFINITY, f64::NEG_INFINITY] {
                let keep = v[i];
                v[i] = bad;
                assert!(!all_finite(&v), "{bad} at {i}");
                v[i] = keep;
            }
        }
        assert!(all_finite(&[]));
    }

    #[test]
    fn a_lagged_cable_inertia_diverges_as_model_md_warns() {
        // docs/specification.md §7: lagging the payload's inertia as an explicit force from the last
        // iterate (an added-mass scheme) diverges for a 400 kg payload on this frame.
        let mut crane = Crane::new(&CraneParameters::default()).unwrap();
        crane.explicit_payload_inertia = true;
        let diverged = (0..200).any(|_| match crane.do_step(0.01) {
            Ok(()) => crane.outputs().flag_not_converged,
            Err(_) => true,
        });
        assert!(
            diverged,
            "the lagged added-mass iteration should not converge"
        );
    }

    #[test]
    fn the_implicit_cable_inertia_converges_where_the_lagged_one_diverges() {
        // The control of the test above: the same run with the payload in the implicit solve.
        let mut crane = Crane::new(&CraneParameters::default()).unwrap();
        for _ in 0..200 {
            crane.do_step(0.01).unwrap();
            assert!(!crane.outputs().flag_not_converged);
        }
    }
}
