//! The gantry crane's three drive axes ([`Axis`]) and the one sign convention of the
//! workspace's three FMUs (GantryCrane, CraneDriveController, CraneDriveTrain), written once:
//!
//! - **Trolley**: along the top beam, the crane's +X; positions, speeds, accelerations and
//!   forces all positive in +X.
//! - **Gantry**: along the rails, the crane's +Y; likewise all positive in +Y.
//! - **Hoist**: the axis's position is the cable length r, so positions, rates and
//!   accelerations grow when lowering (the crane's `hoist.length`, `hoist.rate`,
//!   `hoist.accelerationIn`, the controller's `hoist.*` kinematics); its forces are rope
//!   forces, positive pulling the load up (`cable.tension`, `drive.hoistForce`,
//!   `hoist.forceIn`, the controller's `hoist.driveForce`, the drive train's `hoist.force`).
//!   A power port pairs a force with the speed it does work along, so the hoist's port speed
//!   is the lifting speed −ṙ (the crane's `hoist.liftSpeed`, the drive train's `hoist.speed`):
//!   rope force × lifting speed is the power the drive delivers.
//!
//! The drive train sees every axis through its power port only (force and speed, positive in
//! the same direction), so for it the hoist is positive up throughout; the crane and the
//! controller, which also move the axis's position, measure it as the cable length.

#![forbid(unsafe_code)]

/// One of the crane's three drive axes.
#[derive(Clone, Copy, Debug, PartialEq, Eq, Hash)]
pub enum Axis {
    /// Along the top beam (the crane's X, `trolley.*`), on the trolley's wheel.
    Trolley,
    /// Along the rails (the crane's Y, `gantry.*`), on the gantry's wheels, lumped as one.
    Gantry,
    /// The cable, on the hoist's drum (`hoist.*`): position the cable length r (+ lowering),
    /// forces rope forces (+ up), the port's speed the lifting speed −ṙ (+ up).
    Hoist,
}

impl Axis {
    /// Every axis, in the order of the FMUs' arrays.
    pub const ALL: [Axis; 3] = [Axis::Trolley, Axis::Gantry, Axis::Hoist];

    /// The sign that turns a force along the axis's position coordinate into the force as the
    /// FMUs report it: +1, and −1 for the hoist (a force along +r pushes the load down; the
    /// FMUs report the rope's pull, up). The port's speed is the coordinate's rate times the
    /// same sign (the lifting speed −ṙ), so that force × speed stays the power.
    pub fn reported_force_sign(self) -> f64 {
        match self {
            Axis::Trolley | Axis::Gantry => 1.0,
            Axis::Hoist => -1.0,
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn only_the_hoist_reports_its_forces_against_its_position_coordinate() {
        // The convention of the module docs: a force along +X or +Y is reported as is; a
        // force along +r (down the cable) is the negative of the rope's pull.
        let reported: Vec<f64> = Axis::ALL.iter().map(|a| a.reported_force_sign()).collect();
        assert_eq!(reported, [1.0, 1.0, -1.0]);
        assert_eq!(Axis::ALL, [Axis::Trolley, Axis::Gantry, Axis::Hoist]);
    }
}
