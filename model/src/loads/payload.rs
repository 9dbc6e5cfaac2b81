//! The payload: a point mass on an inextensible, massless cable of prescribed length r(t)
//! hanging from the trolley (docs/specification.md §4).
//!
//! Nonlinear model: the unit vector e from trolley to payload, regular everywhere (the
//! paper's spherical angles are singular at rest):
//!   e_dd = (P (g - a_c) - 2 r_d e_d) / r - |e_d|^2 e,  P = I - e e^T,
//!   F = m_P (e . (g - a_c) - r_dd + r |e_d|^2),  T = F e (cable force on the trolley).
//! Linear model: swing angles, r theta_dd + 2 r_d theta_d + g theta = -a_c (horizontal),
//!   T = (m_P g theta_X, m_P g theta_Y, -m_P (g + a_cZ - r_dd)).
//! Both forces are affine in the contact acceleration a_c; their a_c-part is the payload's
//! inertia seen by the beam, which the coupling puts in the structure's implicit solve.

use nalgebra::{Matrix3, Vector2, Vector3};

use crate::drives::motion::Segment;
use crate::parameters::PayloadModel;

/// The swing state.
#[derive(Clone, Copy, Debug, PartialEq)]
pub enum Swing {
    /// Unit vector e and its rate (|e| = 1, e . e_d = 0).
    Nonlinear { e: Vector3<f64>, e_d: Vector3<f64> },
    /// Swing angles towards +X, +Y and their rates.
    Linear {
        theta: Vector2<f64>,
        theta_d: Vector2<f64>,
    },
}

/// Cable length, rate and acceleration at an instant.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Cable {
    pub length: f64,
    pub rate: f64,
    pub acceleration: f64,
}

impl Cable {
    /// The cable on a hoist segment at time t.
    pub fn on(segment: &Segment, t: f64) -> Self {
        let k = segment.at(t);
        Self {
            length: k.position,
            rate: k.velocity,
            acceleration: k.acceleration,
        }
    }
}

/// The payload's parameters.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Payload {
    pub mass: f64,
    pub model: PayloadModel,
    pub gravity: Vector3<f64>,
    /// The acceleration the load's other external forces give it (the wind's drag / m_P),
    /// held over an internal step \[m/s^2\].
    pub external: Vector3<f64>,
    /// The ground's upward force on the load while the cable holds it in the ground \[N\]
    /// (docs/operating-events.md "Ground and set-down").
    pub ground: f64,
}

impl Swing {
    /// The swing state from initial angles and rates (docs/specification.md §4: theta_X = atan2(e_X, -e_Z)).
    pub fn initial(model: PayloadModel, angle: [f64; 2], rate: [f64; 2]) -> Self {
        let (theta, theta_d) = (Vector2::from(angle), Vector2::from(rate));
        match model {
            PayloadModel::Linear => Swing::Linear { theta, theta_d },
            PayloadModel::Nonlinear => {
                // e = w / |w|, w = (tan thX, tan thY, -1); e_d by the chain rule.
                let w = Vector3::new(theta.x.tan(), theta.y.tan(), -1.0);
                let w_d = Vector3::new(
                    theta_d.x / theta.x.cos().powi(2),
                    theta_d.y / theta.y.cos().powi(2),
                    0.0,
                );
                let norm = w.norm();
                let e = w / norm;
                let e_d = (w_d - e * e.dot(&w_d)) / norm;
                Swing::Nonlinear { e, e_d }
            }
        }
    }

    /// Unit vector from trolley to payload.
    pub fn direction(&self) -> Vector3<f64> {
        match *self {
            Swing::Nonlinear { e, .. } => e,
            Swing::Linear { theta, .. } => {
                Vector3::new(theta.x.tan(), theta.y.tan(), -1.0).normalize()
            }
        }
    }

    /// Swing angles (theta_X, theta_Y) = (atan2(e_X, -e_Z), atan2(e_Y, -e_Z)).
    pub fn angles(&self) -> Vector2<f64> {
        match *self {
            Swing::Nonlinear { e, .. } => Vector2::new(e.x.atan2(-e.z), e.y.atan2(-e.z)),
            Swing::Linear { theta, .. } => theta,
        }
    }

    /// Velocity of the payload relative to the trolley's contact point: r_d e + r e_d.
    pub fn relative_velocity(&self, cable: &Cable) -> Vector3<f64> {
        match *self {
            Swing::Nonlinear { e, e_d } => cable.rate * e + cable.length * e_d,
            Swing::Linear { theta, theta_d } => Vector3::new(
                cable.rate * theta.x + cable.length * theta_d.x,
                cable.rate * theta.y + cable.length * theta_d.y,
                -cable.rate,
            ),
        }
    }

    /// True when every component is a finite number.
    pub fn is_finite(&self) -> bool {
        match self {
            Swing::Nonlinear { e, e_d } => e.iter().chain(e_d.iter()).all(|v| v.is_finite()),
            Swing::Linear { theta, theta_d } => {
                theta.iter().chain(theta_d.iter()).all(|v| v.is_finite())
            }
        }
    }

    /// The swing just after the suspension point's velocity jumps by `dv` (an end stop): the
    /// payload keeps its velocity across the cable (only the radial part is an impulse the
    /// inextensible cable takes), so r e_d loses the tangential part of dv.
    pub fn after_support_velocity_jump(&self, dv: &Vector3<f64>, length: f64) -> Swing {
        match *self {
            Swing::Nonlinear { e, e_d } => Swing::Nonlinear {
                e,
                e_d: e_d - (dv - e * e.dot(dv)) / length,
            },
            Swing::Linear { theta, theta_d } => Swing::Linear {
                theta,
                theta_d: theta_d - Vector2::new(dv.x, dv.y) / length,
            },
        }
    }

    fn scaled_add(&self, k: &Swing, h: f64) -> Swing {
        match (*self, *k) {
            (Swing::Nonlinear { e, e_d }, Swing::Nonlinear { e: k1, e_d: k2 }) => {
                Swing::Nonlinear {
                    e: e + k1 * h,
                    e_d: e_d + k2 * h,
                }
            }
            (
                Swing::Linear { theta, theta_d },
                Swing::Linear {
                    theta: k1,
                    theta_d: k2,
                },
            ) => Swing::Linear {
                theta: theta + k1 * h,
                theta_d: theta_d + k2 * h,
            },
            _ => unreachable!("one payload model per run"),
        }
    }

    /// Back onto the constraint manifold |e| = 1, e . e_d = 0 (nonlinear model).
    fn projected(self) -> Swing {
        match self {
            Swing::Nonlinear { e, e_d } => {
                let e = e.normalize();
                Swing::Nonlinear {
                    e,
                    e_d: e_d - e * e.dot(&e_d),
                }
            }
            linear => linear,
        }
    }
}

impl Payload {
    /// True when there is a payload at all.
    pub fn is_present(&self) -> bool {
        self.mass > 0.0
    }

    /// What pulls the load besides the cable, per unit mass: gravity and the external forces.
    fn pull(&self) -> Vector3<f64> {
        let mut pull = self.gravity + self.external;
        if self.ground != 0.0 {
            pull.z += self.ground / self.mass;
        }
        pull
    }

    /// The share of the ground's upward force that relieves the tension: tension =
    /// m q - share N, q the tension per unit mass without the ground (-e_Z nonlinear, 1 in the
    /// linear model, whose tension is vertical).
    pub fn ground_share(&self, swing: &Swing) -> f64 {
        match *swing {
            Swing::Nonlinear { e, .. } => -e.z,
            Swing::Linear { .. } => 1.0,
        }
    }

    /// Cable tension F for contact-point acceleration `a_c`.
    pub fn tension(&self, swing: &Swing, cable: &Cable, a_c: &Vector3<f64>) -> f64 {
        let m = self.mass;
        match *swing {
            Swing::Nonlinear { e, e_d } => {
                m * (e.dot(&(self.pull() - a_c)) - cable.acceleration
                    + cable.length * e_d.norm_squared())
            }
            Swing::Linear { .. } => m * (-self.pull().z + a_c.z - cable.acceleration),
        }
    }

    /// The cable's acceleration r_dd under the rope pull F of a force-driven hoist whose drum,
    /// gearbox and motor add `drive_mass` m_d at the rope: the payload's radial equation
    /// r_dd = e . (g - a_c) + r |e_d|^2 - T / m_P with the rope tension T = F + m_d r_dd, so
    /// r_dd = (m_P (e . (g - a_c) + r |e_d|^2) - F) / (m_P + m_d) (linear model:
    /// e . (g - a_c) + r |e_d|^2 = g + a_cZ).
    pub fn cable_acceleration(
        &self,
        swing: &Swing,
        length: f64,
        a_c: &Vector3<f64>,
        pull: f64,
        drive_mass: f64,
    ) -> f64 {
        let m = self.mass;
        let radial = match *swing {
            Swing::Nonlinear { e, e_d } => {
                e.dot(&(self.pull() - a_c)) + length * e_d.norm_squared()
            }
            Swing::Linear { .. } => -self.pull().z + a_c.z,
        };
        (m * radial - pull) / (m + drive_mass)
    }

    /// The rope tension of a force-driven hoist, T = F + m_d r_dd: affine in a_c with the slope
    /// -m_P m_d / (m_P + m_d) e, the inertia of the payload and the drum in series.
    pub fn rope_tension(
        &self,
        swing: &Swing,
        length: f64,
        a_c: &Vector3<f64>,
        pull: f64,
        drive_mass: f64,
    ) -> f64 {
        pull + drive_mass * self.cable_acceleration(swing, length, a_c, pull, drive_mass)
    }

    /// The cable force on the trolley under a given tension F: F e (linear model:
    /// F (theta_X, theta_Y, -1)).
    pub fn cable_force_of_tension(&self, swing: &Swing, tension: f64) -> Vector3<f64> {
        match *swing {
            Swing::Nonlinear { e, .. } => tension * e,
            Swing::Linear { theta, .. } => tension * Vector3::new(theta.x, theta.y, -1.0),
        }
    }

    /// The inertia a force-driven cable adds at the contact point: the payload and the drum in
    /// series, m_P m_d / (m_P + m_d), along the cable (zero without a drum).
    pub fn rope_inertia(&self, swing: &Swing, drive_mass: f64) -> Matrix3<f64> {
        let reduced = self.mass * drive_mass / (self.mass + drive_mass);
        self.contact_inertia(swing) * (reduced / self.mass)
    }

    /// Cable force on the trolley, T.
    pub fn cable_force(&self, swing: &Swing, cable: &Cable, a_c: &Vector3<f64>) -> Vector3<f64> {
        if !self.is_present() {
            return Vector3::zeros();
        }
        let f = self.tension(swing, cable, a_c);
        match *swing {
            Swing::Nonlinear { e, .. } => f * e,
            Swing::Linear { theta, .. } => {
                let mg = -self.mass * self.pull().z;
                Vector3::new(mg * theta.x, mg * theta.y, -f)
            }
        }
    }

    /// d T / d a_c = -(this matrix): the payload inertia felt at the contact point
    /// (m_P e e^T nonlinear, m_P e_Z e_Z^T linear).
    pub fn contact_inertia(&self, swing: &Swing) -> Matrix3<f64> {
        match *swing {
            Swing::Nonlinear { e, .. } => self.mass * e * e.transpose(),
            Swing::Linear { .. } => Matrix3::from_diagonal(&Vector3::new(0.0, 0.0, self.mass)),
        }
    }

    /// Time derivative of the swing state.
    fn rate(&self, swing: &Swing, cable: &Cable, pull: &Vector3<f64>, a_c: &Vector3<f64>) -> Swing {
        let rel = pull - a_c;
        match *swing {
            Swing::Nonlinear { e, e_d } => {
                let tangential = rel - e * e.dot(&rel);
                let e_dd =
                    (tangential - 2.0 * cable.rate * e_d) / cable.length - e_d.norm_squared() * e;
                Swing::Nonlinear { e: e_d, e_d: e_dd }
            }
            Swing::Linear { theta, theta_d } => {
                let g = -pull.z;
                let forcing = Vector2::new(rel.x, rel.y);
                let theta_dd = (forcing - 2.0 * cable.rate * theta_d - g * theta) / cable.length;
                Swing::Linear {
                    theta: theta_d,
                    theta_d: theta_dd,
                }
            }
        }
    }

    /// Classical RK4 over [t0, t0 + dt] with a_c linear from `a_start` to `a_end` and the cable
    /// on `hoist` (constant r_dd within the step), then projection onto |e| = 1, e . e_d = 0.
    pub fn advance(
        &self,
        swing: &Swing,
        hoist: &Segment,
        t0: f64,
        dt: f64,
        a_start: &Vector3<f64>,
        a_end: &Vector3<f64>,
    ) -> Swing {
        let at = |fraction: f64| {
            let a = a_start + (a_end - a_start) * fraction;
            (Cable::on(hoist, t0 + fraction * dt), a)
        };
        let (c0, a0) = at(0.0);
        let (c1, a1) = at(0.5);
        let (c2, a2) = at(1.0);
        // What pulls the load is held over the step.
        let pull = self.pull();
        let k1 = self.rate(swing, &c0, &pull, &a0);
        let k2 = self.rate(&swing.scaled_add(&k1, 0.5 * dt), &c1, &pull, &a1);
        let k3 = self.rate(&swing.scaled_add(&k2, 0.5 * dt), &c1, &pull, &a1);
        let k4 = self.rate(&swing.scaled_add(&k3, dt), &c2, &pull, &a2);
        swing
            .scaled_add(&k1, dt / 6.0)
            .scaled_add(&k2, dt / 3.0)
            .scaled_add(&k3, dt / 3.0)
            .scaled_add(&k4, dt / 6.0)
            .projected()
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn initial_direction_reproduces_the_angles_and_rates() {
        let s = Swing::initial(PayloadModel::Nonlinear, [0.3, -0.2], [0.1, 0.05]);
        let a = s.angles();
        assert!((a.x - 0.3).abs() < 1e-15 && (a.y + 0.2).abs() < 1e-15);
        let Swing::Nonlinear { e, e_d } = s else {
            panic!()
        };
        assert!((e.norm() - 1.0).abs() < 1e-15 && e.dot(&e_d).abs() < 1e-15);
        // d/dt atan2(e_X, -e_Z) = (e_dX (-e_Z) + e_X e_dZ) / (e_X^2 + e_Z^2).
        let rate_x = (e_d.x * -e.z + e.x * e_d.z) / (e.x * e.x + e.z * e.z);
        assert!((rate_x - 0.1).abs() < 1e-14);
    }

    #[test]
    fn the_linear_models_relative_velocity_is_the_rate_of_its_relative_position() {
        // p - c = r e(theta) while the cable pays out and the payload swings; at small angles
        // the linear model's r_d (theta, -1) + r (theta_d, 0) is its time derivative up to the
        // vertical r theta theta_d it linearises away (1.5e-5 m/s here, allowed twice that).
        // Central differences of the position over +-1e-4 s are exact for its quadratic part.
        let (theta, theta_d) = (Vector2::new(1e-4, -2e-4), Vector2::new(0.01, 0.02));
        let (r, r_d) = (5.0, 0.05);
        let at = |t: f64| {
            let swing = Swing::Linear {
                theta: theta + theta_d * t,
                theta_d,
            };
            (r + r_d * t) * swing.direction()
        };
        let h = 1e-4;
        let rate = (at(h) - at(-h)) / (2.0 * h);
        let cable = Cable {
            length: r,
            rate: r_d,
            acceleration: 0.0,
        };
        let v = Swing::Linear { theta, theta_d }.relative_velocity(&cable);
        let neglected = r * theta.norm() * theta_d.norm();
        assert!((v - rate).norm() < 2.0 * neglected, "{v} vs {rate}");
    }

    #[test]
    fn hanging_payload_at_rest_carries_its_weight() {
        let p = Payload {
            mass: 400.0,
            model: PayloadModel::Nonlinear,
            gravity: Vector3::new(0.0, 0.0, -9.81),
            external: Vector3::zeros(),
            ground: 0.0,
        };
        let s = Swing::initial(PayloadModel::Nonlinear, [0.0, 0.0], [0.0, 0.0]);
        let cable = Cable {
            length: 5.0,
            rate: 0.0,
            acceleration: 0.0,
        };
        let t = p.cable_force(&s, &cable, &Vector3::zeros());
        assert!((t - Vector3::new(0.0, 0.0, -400.0 * 9.81)).norm() < 1e-12);
        // The affine dependence on a_c is exactly the contact inertia.
        let a = Vector3::new(0.3, -0.1, 0.7);
        let dt = p.cable_force(&s, &cable, &a) - t;
        assert!((dt + p.contact_inertia(&s) * a).norm() < 1e-10);
    }
}
