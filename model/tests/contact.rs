//! The moving contact point: element search at nodes, continuity of N and N' across nodes,
//! rigid-body interpolation, and N, N', N'' against the exact deflection of a simply supported
//! beam under a mid-span load (Timoshenko & Gere: w = P x (3 L^2 - 4 x^2) / (48 E I)).

use gantry_crane_model::dynamics::statics::{add_nodal_load, solve_static};
use gantry_crane_model::moving_contact::contact::{BeamLine, Travel};
use gantry_crane_model::structure::assembly::StructuralMatrices;
use gantry_crane_model::structure::frame::Dof;
use gantry_crane_model::structure::section::{Material, Section};
use gantry_crane_model::structure::structures::{straight_beam, BeamSupports, PortalParameters};
use nalgebra::Vector3;

#[test]
fn at_a_node_the_element_ahead_in_the_direction_of_travel_is_chosen() {
    let portal = PortalParameters::default().build().unwrap();
    let line = BeamLine::new(&portal.frame, &portal.top_beam).unwrap();
    let nodes = line.node_positions();
    assert_eq!(nodes.len(), 31);
    assert_eq!(line.locate(nodes[5], Travel::Forward), (5, 0.0));
    assert_eq!(line.locate(nodes[5], Travel::Backward), (4, 1.0));
    assert_eq!(line.locate(0.0, Travel::Backward), (0, 0.0));
    assert_eq!(line.locate(12.0, Travel::Forward), (29, 1.0));
    let (e, xi) = line.locate(6.1, Travel::Forward);
    assert_eq!(e, 15);
    assert!((xi - 0.25).abs() < 1e-12);
}

fn pseudo_random(n: usize) -> Vec<f64> {
    (0..n)
        .map(|i| ((i as f64 * 12.9898).sin() * 43758.5453).fract())
        .collect()
}

#[test]
fn displacement_and_slope_are_continuous_across_nodes() {
    let portal = PortalParameters::default().build().unwrap();
    let line = BeamLine::new(&portal.frame, &portal.top_beam).unwrap();
    let q = pseudo_random(portal.frame.free_dof_count());
    for &s in &line.node_positions()[1..30] {
        let ahead = line.contact_point(s, Travel::Forward);
        let behind = line.contact_point(s, Travel::Backward);
        assert_ne!(ahead.element, behind.element);
        let du = ahead.shape.interpolate(&q) - behind.shape.interpolate(&q);
        assert!(du.norm() < 1e-14, "displacement jumps at s = {s}");
        // Hermite cubics are C1 in the bending displacements (Y, Z); the axial slope jumps.
        let ds = ahead.slope.interpolate(&q) - behind.slope.interpolate(&q);
        assert!(
            ds[1].abs() < 1e-12 && ds[2].abs() < 1e-12,
            "slope jumps at s = {s}: {ds}"
        );
    }
}

#[test]
fn rigid_motions_are_interpolated_exactly() {
    // Free a beam (no supports would make K singular, but interpolation needs no K):
    // translation t and small rotation omega about the origin, u = t + omega x x.
    let portal = PortalParameters::default().build().unwrap();
    let frame = &portal.frame;
    let line = BeamLine::new(frame, &portal.top_beam).unwrap();
    let t = Vector3::new(0.3, -0.2, 0.5);
    let omega = Vector3::new(0.0, 0.02, -0.01);
    let mut q = vec![0.0; frame.free_dof_count()];
    for (i, &g) in frame.free_dofs().iter().enumerate() {
        let (node, dof) = (g / 6, g % 6);
        let u = t + omega.cross(&frame.nodes[node]);
        q[i] = if dof < 3 { u[dof] } else { omega[dof - 3] };
    }
    for s in [0.7, 3.3, 6.0, 8.123, 11.9] {
        let cp = line.contact_point(s, Travel::Forward);
        let x = line.position(s);
        let expected = t + omega.cross(&x);
        assert!(
            (cp.shape.interpolate(&q) - expected).norm() < 1e-13,
            "at s = {s}"
        );
        // d/ds of u along +X: omega x e_X.
        let slope = omega.cross(&Vector3::x());
        assert!(
            (cp.slope.interpolate(&q) - slope).norm() < 1e-12,
            "slope at s = {s}"
        );
        assert!(
            cp.curvature.interpolate(&q).norm() < 1e-10,
            "curvature at s = {s}"
        );
    }
}

#[test]
fn interpolation_reproduces_the_exact_simply_supported_deflection_curve() {
    // The exact solution is cubic between nodes and Hermite elements are nodally exact, so N,
    // N' and N'' give the exact w, w' and the exact curvature w'' = M / (E I) everywhere.
    let (l, p, n) = (12.0, 1e4, 20);
    let (frame, elements) = straight_beam(
        l,
        n,
        Material::STEEL,
        Section::IPE_300,
        BeamSupports::SimplySupported,
        false,
    )
    .unwrap();
    let line = BeamLine::new(&frame, &elements).unwrap();
    let matrices = StructuralMatrices::assemble(&frame);
    let mid = frame.elements[n / 2].nodes[0];
    let mut load = vec![0.0; frame.free_dof_count()];
    add_nodal_load(&frame, mid, Dof::Uz, -p, &mut load);
    add_nodal_load(&frame, mid, Dof::Uy, p, &mut load);
    let q = solve_static(&matrices, &load).unwrap().q;
    let (e, s) = (Material::STEEL.youngs_modulus, Section::IPE_300);
    for x in [0.37, 1.9, 4.444, 5.99] {
        let cp = line.contact_point(x, Travel::Forward);
        let shape = |ei: f64| -> [f64; 3] {
            [
                p * x * (3.0 * l * l - 4.0 * x * x) / (48.0 * ei),
                p * (3.0 * l * l - 12.0 * x * x) / (48.0 * ei),
                p * x / (2.0 * ei),
            ]
        };
        let vertical = shape(e * s.inertia_in_plane);
        let lateral = shape(e * s.inertia_out_of_plane);
        let (u, du, ddu) = (
            cp.shape.interpolate(&q),
            cp.slope.interpolate(&q),
            cp.curvature.interpolate(&q),
        );
        let close = |a: f64, b: f64| (a - b).abs() <= 1e-9 * b.abs();
        // Downward load: w = -shape; sagging moment M_v = E I w'' > 0.
        assert!(
            close(-u[2], vertical[0]) && close(-du[2], vertical[1]),
            "w at x = {x}"
        );
        assert!(
            close(ddu[2], vertical[2]),
            "w'' at x = {x}: {} vs {}",
            ddu[2],
            vertical[2]
        );
        assert!(
            close(u[1], lateral[0]) && close(du[1], lateral[1]),
            "v at x = {x}"
        );
        assert!(close(-ddu[1], lateral[2]), "v'' at x = {x}");
    }
}
