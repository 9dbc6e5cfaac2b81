//! The state at t = 0 (docs/specification.md §6): the frame in static equilibrium under trolley and payload,
//! everything at rest or at the initial swing the parameters give.

use nalgebra::Vector3;

use super::crane::Structure;
use super::energy::EnergyAccount;
use super::error::ModelError;
use super::outputs::{CraneInputs, CraneOutputs};
use super::parameters::CraneParameters;
use super::state::{fingerprint, Alarms, CraneState, Forcing, Maxima};
use crate::drives::motion::{Drive, Kinematics};
use crate::dynamics::generalized_alpha::StructuralState;
use crate::loads::payload::{Cable, Payload, Swing};

/// The force the structure carries at t = 0 (docs/specification.md §6): the trolley and payload weight
/// f0 = (0, 0, -(m_T + m_P) g) for a payload hanging at rest; for an initial swing, the trolley's
/// weight plus the cable force that holds the payload at its initial angle and rate (so the
/// frame does not start with a sudden load it was never in equilibrium with).
fn initial_contact_force(params: &CraneParameters, swing: &Swing, attached: bool) -> Vector3<f64> {
    let p = &params.payload;
    let g = params.gravity;
    let hanging = p.initial_angle == [0.0; 2] && p.initial_rate == [0.0; 2];
    let mass = params.hanging_mass(attached);
    if hanging || mass == 0.0 {
        return Vector3::new(0.0, 0.0, -(params.trolley_mass + mass) * g);
    }
    let payload = Payload {
        mass,
        model: p.model,
        gravity: Vector3::new(0.0, 0.0, -g),
        external: Vector3::zeros(),
        ground: 0.0,
    };
    let cable = Cable {
        length: params.hoist.length0,
        rate: 0.0,
        acceleration: 0.0,
    };
    payload.cable_force(swing, &cable, &Vector3::zeros())
        + Vector3::new(0.0, 0.0, -params.trolley_mass * g)
}

impl CraneState {
    /// The state at t = 0: static equilibrium under trolley and payload (docs/specification.md §6), at rest;
    /// the load on the hook if `attached`, else the hook alone.
    pub(super) fn initial(
        params: &CraneParameters,
        structure: &Structure,
        attached: bool,
    ) -> Result<Self, ModelError> {
        let n = structure.matrices.dim();
        let line_end = structure.line.length();
        let p = &params.payload;
        let swing = Swing::initial(p.model, p.initial_angle, p.initial_rate);
        let mut state = StructuralState::at_rest(n);
        if params.options.initial_equilibrium {
            let force = initial_contact_force(params, &swing, attached);
            state.q = structure.static_deflection(params.trolley.start, &force)?;
        }
        let rest = Kinematics::default();
        Ok(Self {
            fingerprint: fingerprint(params),
            time: 0.0,
            inputs: CraneInputs {
                payload_attached: attached,
                ..CraneInputs::default()
            },
            structure: state,
            swing,
            landed: None,
            trolley: Drive::from_profile(&params.trolley, 0.0, line_end),
            gantry: Drive::from_profile(
                &params.gantry,
                params.gantry_rails[0],
                params.gantry_rails[1],
            ),
            hoist: Drive::hoist(&params.hoist),
            contact_acceleration: Vector3::zeros(),
            contact_force: Vector3::zeros(),
            forcing: Forcing {
                element: usize::MAX,
                trolley: rest,
                gantry: rest,
                hoist: rest,
                trolley_force: 0.0,
                gantry_force: 0.0,
                buffers: [false; 2],
                rope_buffer: false,
                wind: [0.0; 2],
                attached,
                landed: false,
            },
            maxima: Maxima::default(),
            alarms: Alarms::default(),
            energy: EnergyAccount::default(),
            restart_pending: true,
            outputs: CraneOutputs::default(),
        })
    }
}
