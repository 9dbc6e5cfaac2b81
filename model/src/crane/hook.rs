//! The hook block and its load (docs/operating-events.md): the cable always carries the hook
//! (`hook.mass`), and the load while `payload.attached` is true. A release leaves the hook
//! alone on the cable at once, with its velocity (EN 13001-2's hoist-load release: the frame,
//! relieved of the load, springs back past its unloaded position); the load takes its kinetic
//! energy and its potential energy above z = 0 away (`energy.released`). A pick-up attaches a
//! load at rest at the hook: a plastic catch that shares the hook's swing momentum with the
//! load (the support's own motion neglected, exact for a trolley at rest), its kinetic-energy
//! loss dissipated.

use super::Crane;
use crate::loads::payload::Swing;

impl Crane {
    /// The mass on the cable as the state has the load (attached or not).
    pub(crate) fn hold_load(&mut self) {
        self.load.payload.mass = self.parameters().hanging_mass(self.load_on_hook());
        self.hold_ground();
    }

    /// Whether the load hangs on the hook now (attached, and not resting on the ground).
    pub(crate) fn load_on_hook(&self) -> bool {
        self.state.forcing.attached && self.state.landed.is_none()
    }

    /// Releases the load (`attached` false) or picks one up (true), with the energy it takes
    /// away or brings in the account.
    pub(crate) fn change_load(&mut self, attached: bool) {
        let p = *self.parameters();
        let before = self.energy_levels().total();
        let mut carried_in = self.load_potential(p.payload.mass);
        let hook = p.hanging_mass(false);
        let with_load = p.hanging_mass(true);
        self.state.forcing.attached = attached;
        if attached {
            // On the ground the load is picked up where it rests; in the air, caught.
            match self.rest_picked_up_load() {
                Some(brought) => carried_in = brought,
                None if with_load > 0.0 => {
                    self.state.swing = caught(&self.state.swing, hook / with_load);
                }
                None => {}
            }
        } else {
            self.state.landed = None;
        }
        self.hold_load();
        let after = self.energy_levels().total();
        let change = after - before;
        let account = &mut self.state.energy;
        if attached {
            // The load brings its potential energy; what the catch loses is dissipated.
            account.released -= carried_in;
            account.dissipated += carried_in - change;
        } else {
            account.released -= change;
        }
    }

    /// m g z of a load of mass `mass` at the hook now (z in the ground frame).
    fn load_potential(&self, mass: f64) -> f64 {
        mass * self.parameters().gravity * self.hanging_position().z
    }
}

/// The swing after a load at rest is caught: its rates scaled by the hook's share of the mass.
pub(crate) fn caught(swing: &Swing, share: f64) -> Swing {
    match *swing {
        Swing::Nonlinear { e, e_d } => Swing::Nonlinear {
            e,
            e_d: e_d * share,
        },
        Swing::Linear { theta, theta_d } => Swing::Linear {
            theta,
            theta_d: theta_d * share,
        },
    }
}
