//! The crane's load on the ground (the contact law in [`crate::loads::ground`], its physics in
//! docs/operating-events.md "Ground and set-down"): where the hanging body is, the ground's
//! force in the coupling, landing a load and lifting it off, the ground's energy.

use nalgebra::Vector3;

use super::{cable_of, ContactEnd, Crane};
use crate::energy::EnergyLevels;
use crate::error::ModelError;
use crate::loads::ground::{Ground, LandedLoad};
use crate::loads::payload::{Cable, Swing};
use crate::names;

impl Crane {
    /// The ground under the load, while the load is attached.
    pub(crate) fn ground(&self) -> Option<Ground> {
        self.ground_law.filter(|_| self.state.forcing.attached)
    }

    /// The hanging body's (hook, and the load unless it rests on the ground) height and
    /// vertical velocity now.
    pub(crate) fn hanging_height(&self) -> (f64, f64) {
        let s = &self.state;
        let cable = cable_of(&s.forcing.hoist);
        let contact = self.contact_motion();
        let z = contact.position.z + cable.length * s.swing.direction().z;
        (z, self.payload_velocity().z)
    }

    /// The ground's force on the hanging load at a step's end: its height and vertical rate
    /// from the contact point `end` and the swing and cable there.
    pub(crate) fn ground_force_at(
        &self,
        g: &Ground,
        end: &ContactEnd,
        swing: &Swing,
        cable: &Cable,
    ) -> f64 {
        let line = &self.structure.line;
        let along = line.position(1.0) - line.position(0.0);
        let (u, u_d) = end.displacement;
        let z = line.position(end.trolley.position).z + u.z + cable.length * swing.direction().z;
        let z_d = u_d.z
            + end.trolley.velocity * (along.z + end.slope.z)
            + swing.relative_velocity(cable).z;
        g.force(z, z_d)
    }

    /// True when the hanging load might touch the ground within `reach` of its cable length
    /// (the frame's deflection taken as less than 1 m): a cheap test before any contact work.
    pub(crate) fn ground_in_reach(&self, reach: f64) -> bool {
        let s = &self.state;
        match self.ground() {
            Some(g) if s.landed.is_none() => {
                let beam = self.structure.line.position(s.forcing.trolley.position).z;
                beam - (s.forcing.hoist.position + reach) - 1.0 < g.z
            }
            _ => false,
        }
    }

    /// The ground and the hanging load's height and vertical velocity now, while the load
    /// hangs within reach of the ground.
    fn hanging_contact(&self) -> Option<(Ground, f64, f64)> {
        let g = self.ground().filter(|_| self.ground_in_reach(0.0))?;
        let (z, z_d) = self.hanging_height();
        Some((g, z, z_d))
    }

    /// Holds the ground's force on the hanging load now (zero while it is off the ground or
    /// resting on it).
    pub(crate) fn hold_ground(&mut self) {
        self.load.payload.ground = self
            .hanging_contact()
            .map_or(0.0, |(g, z, z_d)| g.force(z, z_d));
    }

    /// The ground's force on the load now (hanging or resting on it).
    pub(crate) fn ground_force(&self) -> f64 {
        match (self.ground(), self.state.landed) {
            (Some(g), Some(load)) => g.force(load.position.z, load.velocity),
            _ => self.load.payload.ground,
        }
    }

    /// The damper's force and compression rate on the hanging load now.
    pub(crate) fn hanging_ground_damper(&self) -> (f64, f64) {
        self.hanging_contact()
            .map_or((0.0, 0.0), |(g, z, z_d)| g.damper(z, z_d))
    }

    /// The ground's part of the energy now: a resting load's kinetic and potential energy,
    /// and the spring's under the load wherever it is.
    pub(crate) fn ground_levels(&self) -> EnergyLevels {
        match (self.ground(), self.state.landed) {
            (Some(g), Some(load)) => {
                let m = self.parameters().payload.mass;
                EnergyLevels {
                    kinetic: 0.5 * m * load.velocity * load.velocity,
                    strain: g.energy(load.position.z),
                    potential: m * self.parameters().gravity * load.position.z,
                }
            }
            _ => EnergyLevels {
                strain: self.hanging_contact().map_or(0.0, |(g, z, _)| g.energy(z)),
                ..EnergyLevels::default()
            },
        }
    }

    /// A resting load's motion on the ground over an internal step of length `dt`, its
    /// damper's work dissipated.
    pub(crate) fn advance_landed_load(&mut self, dt: f64) {
        if let (Some(g), Some(load)) = (self.ground(), self.state.landed) {
            let p = self.parameters();
            let (load, work) = load.advance(&g, p.payload.mass, p.gravity, dt);
            self.state.landed = Some(load);
            self.state.energy.dissipated += work;
        }
    }

    /// At the end of an internal step: the load lands when the ground carries all of it, and
    /// lifts off when the hook is back up at it. Both change the hanging mass (a jump of the
    /// forcing: the next step restarts).
    pub(crate) fn ground_events(&mut self) -> Result<(), ModelError> {
        let Some(g) = self.ground() else {
            return Ok(());
        };
        match self.state.landed {
            None if self.load.payload.ground > 0.0 && self.sling_tension() <= 0.0 => self.land(&g),
            Some(load) if self.hanging_height().0 >= load.position.z => {
                self.lift_off(&load);
                Ok(())
            }
            _ => Ok(()),
        }
    }

    /// The slings' share of the cable's tension now: the tension less what the hook takes.
    fn sling_tension(&self) -> f64 {
        let s = &self.state;
        let payload = &self.load.payload;
        let cable = cable_of(&s.forcing.hoist);
        let tension = payload.tension(&s.swing, &cable, &s.contact_acceleration);
        // tension = m q - N s with s the ground force's share along the cable: q per unit mass.
        let per_mass = (tension + payload.ground * payload.ground_share(&s.swing)) / payload.mass;
        tension - self.parameters().hook_mass * per_mass
    }

    /// The load lands where it is, with its vertical velocity; the hook stays on the cable.
    fn land(&mut self, g: &Ground) -> Result<(), ModelError> {
        let p = *self.parameters();
        if self.force_driven_hoist() && p.hook_mass == 0.0 && p.hoist.drive_mass == 0.0 {
            return Err(ModelError::parameter(
                names::HOOK_MASS,
                0.0,
                "> 0 to set the load down with a force-driven hoist without hoist.driveMass \
                 (nothing would stay on the rope)",
            ));
        }
        let before = self.energy_levels().total();
        let velocity = self.payload_velocity();
        let (z, _) = self.hanging_height();
        let mut position = self.hanging_position();
        position.z = z;
        self.state.landed = Some(LandedLoad {
            position,
            velocity: velocity.z,
        });
        self.hold_load();
        self.hold_ground();
        // What the ground's friction takes: the load's sideways kinetic energy.
        let after = self.energy_levels().total();
        self.state.energy.dissipated += before - after;
        let depth = g.depth(z);
        self.push_event(
            crate::outputs::EventLevel::Info,
            format!(
                "t = {:.4} s: the load landed at z = {z:.4} m ({:.1} mm into the ground), the \
                 slings slack: the cable carries the hook alone",
                self.time(),
                1e3 * depth
            ),
        );
        Ok(())
    }

    /// The hook, back up at the resting load, lifts it: hook and load hang together, the load
    /// taking the hook's velocity (sideways the hook's momentum shared, along the cable the
    /// hoist's impulse).
    fn lift_off(&mut self, load: &LandedLoad) {
        let before = self.energy_levels().total();
        let m_load = self.parameters().payload.mass;
        let share = self.parameters().hook_mass / self.parameters().hanging_mass(true);
        self.state.landed = None;
        self.hold_load();
        self.state.swing = super::hook::caught(&self.state.swing, share);
        self.hold_ground();
        let e = self.state.swing.direction();
        let rope_speed = -e.dot(&self.payload_velocity());
        let was = -e.z * load.velocity;
        let impulse_work = m_load * (rope_speed - was) * rope_speed;
        let after = self.energy_levels().total();
        let account = &mut self.state.energy;
        account.hoist_work += impulse_work;
        account.dissipated += impulse_work - (after - before);
        self.push_event(
            crate::outputs::EventLevel::Info,
            format!(
                "t = {:.4} s: the load lifted off the ground at z = {:.4} m",
                self.time(),
                load.position.z
            ),
        );
    }

    /// The hanging body's position now (ground frame).
    pub(crate) fn hanging_position(&self) -> Vector3<f64> {
        let s = &self.state;
        let cable = cable_of(&s.forcing.hoist);
        self.contact_motion().position
            + cable.length * s.swing.direction()
            + Vector3::new(0.0, s.forcing.gantry.position, 0.0)
    }

    /// A load picked up with the hook at or below the ground's surface rests on the ground
    /// under the hook, at rest on the spring: the load it brings in (its potential and spring
    /// energy), or None when the hook is above the ground (the load is caught hanging).
    pub(crate) fn rest_picked_up_load(&mut self) -> Option<f64> {
        let g = self.ground_law?;
        let (z_hook, _) = self.hanging_height();
        if z_hook > g.z {
            return None;
        }
        let p = self.parameters();
        let weight = p.payload.mass * p.gravity;
        let mut position = self.hanging_position();
        position.z = g.z - g.static_depth(weight);
        self.state.landed = Some(LandedLoad {
            position,
            velocity: 0.0,
        });
        Some(weight * position.z + g.energy(position.z))
    }

    /// Refuses a ground at or above the hook at the start.
    pub(crate) fn check_ground_below_hook(&self) -> Result<(), ModelError> {
        let z = self.hanging_height().0;
        let ground = self.parameters().ground.z;
        if ground >= z {
            return Err(ModelError::parameter(
                names::GROUND_Z,
                ground,
                format!("a height below the hook's start (payload.z = {z:.4} m)"),
            ));
        }
        Ok(())
    }
}
