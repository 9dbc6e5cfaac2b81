//! What the beam feels at the contact point: the trolley (a moving mass) and the payload on
//! its cable (docs/specification.md §3).
//!
//! Contact acceleration: `a_c = s_dd e_X + a_G e_Y + N^T q_dd + [2 s_d N'^T q_d + s_d^2 N''^T q +
//! s_dd N'^T q]` (the convective terms in brackets are switchable). Force on the beam:
//! `f = T + m_T (g - a_c)`, affine in a_c; its a_c-part `-M_c a_c` with `M_c = m_T I` plus the
//! payload's inertia is put in the structure's implicit solve, never lagged as an explicit force.

use nalgebra::{Matrix3, Vector3};

use crate::drives::motion::Kinematics;
use crate::loads::payload::{Cable, Payload, Swing};

/// Trolley and gantry motion at one instant.
#[derive(Clone, Copy, Debug, Default, PartialEq)]
pub struct CarriageMotion {
    /// Trolley along the beam (s, s_d, s_dd).
    pub trolley: Kinematics,
    /// Gantry along the rails (y_G, speed, a_G).
    pub gantry: Kinematics,
}

/// The beam's motion at the contact point, seen through N' and N'' (relative to the base).
#[derive(Clone, Copy, Debug, Default, PartialEq)]
pub struct ContactDeformation {
    /// N'^T q.
    pub slope: Vector3<f64>,
    /// N'^T q_d.
    pub slope_rate: Vector3<f64>,
    /// N''^T q.
    pub curvature: Vector3<f64>,
}

/// Trolley and payload as a load on the beam.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct ContactLoad {
    pub trolley_mass: f64,
    pub payload: Payload,
    /// Keep the convective terms of a_c (`options.convectiveTerms`).
    pub convective: bool,
}

impl ContactLoad {
    /// The part of a_c that is not N^T q_dd: carriage accelerations plus convective terms.
    pub fn rigid_acceleration(
        &self,
        motion: &CarriageMotion,
        deformation: &ContactDeformation,
    ) -> Vector3<f64> {
        let t = &motion.trolley;
        let mut a = Vector3::new(t.acceleration, motion.gantry.acceleration, 0.0);
        if self.convective {
            a += 2.0 * t.velocity * deformation.slope_rate
                + t.velocity * t.velocity * deformation.curvature
                + t.acceleration * deformation.slope;
        }
        a
    }

    /// M_c = m_T I + payload inertia along the cable (docs/specification.md §7).
    pub fn inertia(&self, swing: &Swing) -> Matrix3<f64> {
        let mut m = Matrix3::identity() * self.trolley_mass;
        if self.payload.is_present() {
            m += self.payload.contact_inertia(swing);
        }
        m
    }

    /// f = T + m_T (g - a_c): the force of trolley and cable on the beam.
    pub fn force_on_beam(&self, swing: &Swing, cable: &Cable, a_c: &Vector3<f64>) -> Vector3<f64> {
        self.payload.cable_force(swing, cable, a_c)
            + self.trolley_mass * (self.payload.gravity - a_c)
    }
}
