//! The default gantry portal frame of docs/specification.md §2: size, natural frequencies, planar switch.

use gantry_crane_model::dynamics::modal::{lowest_modes, Modes};
use gantry_crane_model::structure::assembly::StructuralMatrices;
use gantry_crane_model::structure::frame::{Dof, Frame};
use gantry_crane_model::structure::structures::PortalParameters;

fn modes(planar: bool, count: usize) -> (Frame, Modes) {
    let portal = PortalParameters {
        planar,
        ..Default::default()
    }
    .build()
    .unwrap();
    let matrices = StructuralMatrices::assemble(&portal.frame);
    let modes = lowest_modes(&matrices, count).unwrap();
    (portal.frame, modes)
}

#[test]
fn default_frame_has_71_nodes_and_414_free_dofs() {
    // docs/specification.md §2: 30 + 20 + 20 elements, 71 nodes, 69 free, 414 DOFs; 207 planar.
    let portal = PortalParameters::default().build().unwrap();
    assert_eq!(portal.frame.node_count(), 71);
    assert_eq!(portal.frame.free_dof_count(), 414);
    let planar = PortalParameters {
        planar: true,
        ..Default::default()
    }
    .build()
    .unwrap();
    assert_eq!(planar.frame.free_dof_count(), 207);
}

#[test]
fn lowest_modes_match_model_md() {
    // docs/specification.md §2: 3D modes 1 and 2 are out-of-plane sways at 0.59 and 0.96 Hz; planar:
    // sway 3.87 Hz and vertical bending 8.79 Hz (values quoted to the digits given).
    let (_, m3) = modes(false, 2);
    let (_, m2) = modes(true, 2);
    let f = |m: &Modes, i| m.frequency_hz(i);
    println!(
        "3D: {} {}  planar: {} {}",
        f(&m3, 0),
        f(&m3, 1),
        f(&m2, 0),
        f(&m2, 1)
    );
    assert!((f(&m3, 0) - 0.59).abs() < 0.005);
    assert!((f(&m3, 1) - 0.96).abs() < 0.005);
    assert!((f(&m2, 0) - 3.87).abs() < 0.005);
    assert!((f(&m2, 1) - 8.79).abs() < 0.005);
}

/// Fraction of a mode's kinetic energy (M-norm) in the out-of-plane DOFs.
fn out_of_plane_share(frame: &Frame, shape: &[f64]) -> f64 {
    let mut out = 0.0;
    let mut total = 0.0;
    for (i, &g) in frame.free_dofs().iter().enumerate() {
        let dof = g % 6;
        total += shape[i] * shape[i];
        if Dof::OUT_OF_PLANE.iter().any(|&d| d as usize == dof) {
            out += shape[i] * shape[i];
        }
    }
    out / total
}

#[test]
fn planar_frequencies_are_the_in_plane_subset_of_the_3d_frame() {
    // The frame is symmetric about its plane, so in-plane and out-of-plane modes decouple
    // exactly: the planar frame's spectrum is the 3D spectrum's in-plane part.
    let (frame3, m3) = modes(false, 40);
    let (_, m2) = modes(true, 6);
    let in_plane: Vec<f64> = (0..m3.len())
        .filter(|&i| out_of_plane_share(&frame3, &m3.shapes[i]) < 1e-8)
        .map(|i| m3.frequency_hz(i))
        .collect();
    assert!(in_plane.len() >= 6, "in-plane modes among 40: {in_plane:?}");
    for (i, &f3) in in_plane.iter().enumerate().take(6) {
        let f2 = m2.frequency_hz(i);
        assert!(
            (f3 - f2).abs() / f2 < 1e-9,
            "mode {i}: 3D {f3} vs planar {f2}"
        );
    }
    // and every other 3D mode is purely out of plane.
    for i in 0..m3.len() {
        let share = out_of_plane_share(&frame3, &m3.shapes[i]);
        assert!(
            !(1e-8..=1.0 - 1e-8).contains(&share),
            "mode {i} mixes planes: {share}"
        );
    }
}
