//! The ground under the load (docs/operating-events.md "Ground and set-down"): a landing surface
//! at `ground.z` that pushes the load up through a unilateral contact, a linear spring with a
//! compression-only damper as the end buffers have, N = k δ + c max(δ̇, 0), c = 2 ζ √(k m_L),
//! δ = ground.z - z the load's depth in it.
//!
//! The load's slings pull and never push. While the cable holds the load above the ground, the
//! hanging body (hook and load) feels N in its tension and swing, in the same fixed-point
//! iteration as the frame's response (the cable is inextensible, so the load's height follows
//! the hoist and the girder). When the ground carries all of the load (the slings' share of the
//! tension reaches zero) the load lands: it stays where it is, a mass on the ground's spring
//! moving vertically only (friction holds it sideways: its sideways kinetic energy, small after
//! a careful set-down, is dissipated), and the hook alone stays on the cable. When the hook comes
//! back up to the load, the load lifts off: hook and load hang together again, the spring still
//! compressed, so the tension goes on from the hook's weight without a jump (the damper acts
//! only in compression). The load takes the hook's speed at once, an inextensible sling's catch:
//! the hoist's impulse does m_L w², half kinetic energy, half dissipated (w the hoisting speed;
//! lift off at creep speed, as cranes do). The hook itself never touches the ground.

use nalgebra::Vector3;

use crate::parameters::CraneParameters;

/// The ground's contact law for a load of a given mass.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Ground {
    /// Height of the surface \[m\].
    pub z: f64,
    pub stiffness: f64,
    /// c = 2 ζ √(k m_L) \[N s/m\].
    pub damping: f64,
}

impl Ground {
    /// The ground of `params` under its load (none without a load).
    pub fn of(params: &CraneParameters) -> Option<Self> {
        let (m, g) = (params.payload.mass, params.ground);
        (m > 0.0).then(|| Self {
            z: g.z,
            stiffness: g.stiffness,
            damping: 2.0 * g.damping_ratio * (g.stiffness * m).sqrt(),
        })
    }

    /// The depth of a point at height `z` in the ground (0 above it).
    pub fn depth(&self, z: f64) -> f64 {
        (self.z - z).max(0.0)
    }

    /// The ground's upward force on a load at height `z` moving up at `z_d`.
    pub fn force(&self, z: f64, z_d: f64) -> f64 {
        let (force, _) = self.damper(z, z_d);
        self.stiffness * self.depth(z) + force
    }

    /// The damper's force and the compression rate it works on (zeros off the ground or
    /// while the contact opens).
    pub fn damper(&self, z: f64, z_d: f64) -> (f64, f64) {
        if self.depth(z) > 0.0 && z_d < 0.0 {
            (-self.damping * z_d, -z_d)
        } else {
            (0.0, 0.0)
        }
    }

    /// The spring's energy with the load at height `z`.
    pub fn energy(&self, z: f64) -> f64 {
        0.5 * self.stiffness * self.depth(z).powi(2)
    }

    /// The depth at which the spring carries a weight `weight` at rest.
    pub fn static_depth(&self, weight: f64) -> f64 {
        weight / self.stiffness
    }
}

/// A load resting on the ground, its slings slack: where it is (ground frame) and its
/// vertical velocity.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct LandedLoad {
    pub position: Vector3<f64>,
    pub velocity: f64,
}

impl LandedLoad {
    /// Its acceleration under gravity `g` and the ground, the damper on while `compressing`.
    fn acceleration(&self, ground: &Ground, mass: f64, g: f64, compressing: bool) -> f64 {
        let z = self.position.z;
        let damper = if compressing { ground.damping } else { 0.0 };
        if ground.depth(z) > 0.0 {
            -g + (ground.stiffness * ground.depth(z) - damper * self.velocity) / mass
        } else {
            -g
        }
    }

    /// The load after `dt`, and the damper's work over it: in sub-steps short enough to
    /// resolve the contact's oscillation (ω h ≤ 0.2, ω = √(k / m); a stiff ground under a step
    /// of the frame's 10 ms rings at tens of hertz and opens and closes within a step).
    pub fn advance(&self, ground: &Ground, mass: f64, g: f64, dt: f64) -> (LandedLoad, f64) {
        let omega = (ground.stiffness / mass).sqrt();
        let n = (omega * dt / 0.2).ceil().max(1.0);
        let h = dt / n;
        let (mut load, mut work) = (*self, 0.0);
        for _ in 0..n as usize {
            let (next, w) = load.sub_step(ground, mass, g, h);
            (load, work) = (next, work + w);
        }
        (load, work)
    }

    /// One sub-step by the average-acceleration rule (unconditionally stable, exact in the
    /// spring's energy), the contact and the damper as at its start; and the damper's work
    /// over it, c v_mean² h (exact for that rule).
    fn sub_step(&self, ground: &Ground, mass: f64, g: f64, dt: f64) -> (LandedLoad, f64) {
        let in_contact = ground.depth(self.position.z) > 0.0;
        let compressing = in_contact && self.velocity < 0.0;
        let a0 = self.acceleration(ground, mass, g, compressing);
        let (k, c) = if in_contact {
            let c = if compressing { ground.damping } else { 0.0 };
            (ground.stiffness / mass, c / mass)
        } else {
            (0.0, 0.0)
        };
        let (z0, v0) = (self.position.z, self.velocity);
        // a1 = -g + k (z_g - z1) - c v1 with z1 = z0 + dt v0 + dt²/4 (a0 + a1),
        // v1 = v0 + dt/2 (a0 + a1).
        let rest = if in_contact { ground.z } else { z0 };
        let rhs = -g + k * (rest - z0 - dt * v0 - 0.25 * dt * dt * a0) - c * (v0 + 0.5 * dt * a0);
        let a1 = rhs / (1.0 + 0.25 * k * dt * dt + 0.5 * c * dt);
        let v1 = v0 + 0.5 * dt * (a0 + a1);
        let z1 = z0 + dt * v0 + 0.25 * dt * dt * (a0 + a1);
        let mean = 0.5 * (v0 + v1);
        let work = c * mass * mean * mean * dt;
        let mut position = self.position;
        position.z = z1;
        (
            LandedLoad {
                position,
                velocity: v1,
            },
            work,
        )
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    fn ground() -> Ground {
        Ground {
            z: 0.0,
            stiffness: 1e6,
            damping: 2.0 * 0.3 * (1e6f64 * 400.0).sqrt(),
        }
    }

    #[test]
    fn the_contact_pushes_only_in_the_ground_and_damps_only_in_compression() {
        let g = ground();
        assert_eq!(g.force(0.01, -1.0), 0.0);
        assert_eq!(g.force(-0.002, 0.5), 2000.0);
        assert!((g.force(-0.002, -0.1) - (2000.0 + 0.1 * g.damping)).abs() < 1e-9);
        assert_eq!(g.energy(-0.002), 0.5 * 1e6 * 4e-6);
    }

    #[test]
    fn a_dropped_load_settles_at_its_static_depth_and_its_energy_balances() {
        // 400 kg put on the ground at 0.2 m/s: it settles at m g / k, and the energy it had
        // (kinetic + potential + spring) less the damper's work is what it keeps.
        let g = ground();
        let (m, grav, dt) = (400.0, 9.81, 1e-3);
        let energy = |l: &LandedLoad| {
            0.5 * m * l.velocity * l.velocity + m * grav * l.position.z + g.energy(l.position.z)
        };
        // Just in contact, so that every step has the spring (a step entering the contact
        // would book 1/2 k (v dt)^2 of spring energy the rule did not store).
        let mut load = LandedLoad {
            position: Vector3::new(0.0, 0.0, -1e-12),
            velocity: -0.2,
        };
        let (e0, mut dissipated) = (energy(&load), 0.0);
        for _ in 0..3000 {
            let (next, work) = load.advance(&g, m, grav, dt);
            (load, dissipated) = (next, dissipated + work);
            let drift = (energy(&load) + dissipated - e0).abs();
            assert!(drift < 1e-9 * m * grav, "{drift}");
        }
        let rest = -g.static_depth(m * grav);
        assert!(
            (load.position.z - rest).abs() < 1e-6 * rest.abs(),
            "{load:?}"
        );
        assert!((g.force(load.position.z, load.velocity) - m * grav).abs() < 1e-3);
    }
}
