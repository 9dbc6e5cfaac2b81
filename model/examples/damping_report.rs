//! Prints the frame's lowest frequencies and the damping ratio Rayleigh damping gives each.
use gantry_crane_model::dynamics::modal::lowest_modes;
use gantry_crane_model::structure::assembly::StructuralMatrices;
use gantry_crane_model::{Crane, CraneParameters};
fn main() {
    for planar in [false, true] {
        let mut p = CraneParameters::default();
        p.portal.planar = planar;
        if planar {
            p.gantry.mode = gantry_crane_model::parameters::MotionMode::None;
        }
        let crane = Crane::new(&p).unwrap();
        let c = crane.calculated();
        let portal = p.portal.build().unwrap();
        let m = StructuralMatrices::assemble(&portal.frame);
        let modes = lowest_modes(&m, 8).unwrap();
        println!(
            "{} frame: nDof {}, alpha_M {:.4} 1/s, beta_K {:.3e} s, static midspan {:.4e} m",
            if planar { "planar" } else { "3D" },
            c.n_dof,
            c.alpha_m,
            c.beta_k,
            c.static_midspan_z
        );
        for i in 0..8 {
            let w = modes.angular_frequency(i);
            println!(
                "  mode {}: {:.3} Hz, xi = {:.4}",
                i + 1,
                modes.frequency_hz(i),
                crane.damping().ratio_at(w)
            );
        }
    }
}
