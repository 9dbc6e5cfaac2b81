//! The energy account in the ground frame (docs/interface.md "Force-causal axes and energy"): the
//! power each drive delivers, the kinetic, strain and potential energy, and the work of the
//! Rayleigh damping. The work of the drives equals the change of kinetic + strain + potential
//! energy plus the dissipated energy, up to the integration error.
//!
//! The powers and the dissipation rate are integrated by the trapezoidal rule over every
//! internal step; the rates are taken again after each re-equilibration, so that no trapezoid
//! spans a jump of the forcing. Not counted: the impulse of a jump in a drive's speed (the start
//! of motion mode 2 at full speed, an end stop).
//!
//! The crane's booking of it is in `crane/energy.rs`.

/// What the drives deliver and the damping takes, at one instant \[W\].
#[derive(Clone, Copy, Debug, Default, PartialEq)]
pub struct EnergyRates {
    /// The trolley drive: its force along the deformed beam times the trolley's speed along it.
    pub trolley: f64,
    /// The gantry drive: the Y force that moves frame, trolley and payload, times gantry.v.
    pub gantry: f64,
    /// The hoist: the force it delivers to the rope (the cable tension, or a force-driven
    /// hoist's pull) times the hoisting speed -r_d.
    pub hoist: f64,
    /// The Rayleigh damping, q_d^T C q_d.
    pub dissipation: f64,
}

/// The frame's quadratic forms at the state's time: q_d^T M q_d, q_d^T K q_d and q^T K q
/// (kinetic energy, the stiffness part of the damping rate, strain energy), taken in one pass
/// after each internal step and kept with the state they belong to.
#[derive(Clone, Copy, Debug, Default, PartialEq)]
pub struct FrameForms {
    pub velocity_mass: f64,
    pub velocity_stiffness: f64,
    pub displacement_stiffness: f64,
}

/// The work of the drives and of the damping since t = 0 \[J\], the rates and the frame's
/// forms at the state's time, and the potential energy at t = 0, from which
/// `energy.potential` is measured.
#[derive(Clone, Copy, Debug, Default, PartialEq)]
pub struct EnergyAccount {
    pub trolley_work: f64,
    pub gantry_work: f64,
    pub hoist_work: f64,
    pub dissipated: f64,
    /// The wind's work on the load \[J\].
    pub wind_work: f64,
    /// The energy released loads took away, less that picked-up loads brought \[J\].
    pub released: f64,
    pub rates: EnergyRates,
    pub forms: FrameForms,
    pub potential_origin: f64,
}

impl EnergyAccount {
    /// Adds one internal step of length `dt` that ends at the rates `end` (trapezoidal rule).
    pub(crate) fn advance(&mut self, end: EnergyRates, dt: f64) {
        let start = self.rates;
        let trapezoid = |a: f64, b: f64| 0.5 * dt * (a + b);
        self.trolley_work += trapezoid(start.trolley, end.trolley);
        self.gantry_work += trapezoid(start.gantry, end.gantry);
        self.hoist_work += trapezoid(start.hoist, end.hoist);
        self.dissipated += trapezoid(start.dissipation, end.dissipation);
        self.rates = end;
    }

    /// The work of all drives \[J\].
    pub fn drive_work(&self) -> f64 {
        self.trolley_work + self.gantry_work + self.hoist_work
    }
}

/// Kinetic, strain and gravity potential energy in the ground frame \[J\] (the potential from
/// z = 0 at the column bases, and -f_w^T q of the frame's self-weight).
#[derive(Clone, Copy, Debug, Default, PartialEq)]
pub struct EnergyLevels {
    pub kinetic: f64,
    pub strain: f64,
    pub potential: f64,
}

impl EnergyLevels {
    /// Kinetic + strain + potential \[J\].
    pub fn total(&self) -> f64 {
        self.kinetic + self.strain + self.potential
    }
}
