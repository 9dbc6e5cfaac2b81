//! Linear statics against closed forms: a cantilever (Timoshenko & Gere, Mechanics of
//! Materials) and the fixed-base portal frame (Kleinlogel's frame formulas).

use gantry_crane_model::dynamics::statics::{add_nodal_load, nodal_value, solve_static};
use gantry_crane_model::moving_contact::contact::{BeamLine, Travel};
use gantry_crane_model::structure::assembly::StructuralMatrices;
use gantry_crane_model::structure::frame::{Dof, Frame};
use gantry_crane_model::structure::section::{Material, Section};
use gantry_crane_model::structure::structures::{straight_beam, BeamSupports, PortalParameters};
use nalgebra::Vector3;

fn rel(a: f64, b: f64) -> f64 {
    (a - b).abs() / b.abs()
}

#[test]
fn cantilever_tip_deflection_is_pl3_over_3ei_and_twist_tl_over_gj() {
    let (l, p, t) = (12.0, 1000.0, 250.0);
    let (frame, _) = straight_beam(
        l,
        20,
        Material::STEEL,
        Section::IPE_300,
        BeamSupports::Cantilever,
        false,
    )
    .unwrap();
    let tip = frame.node_count() - 1;
    let matrices = StructuralMatrices::assemble(&frame);
    let mut load = vec![0.0; frame.free_dof_count()];
    add_nodal_load(&frame, tip, Dof::Uz, -p, &mut load);
    add_nodal_load(&frame, tip, Dof::Uy, p, &mut load);
    add_nodal_load(&frame, tip, Dof::RotX, t, &mut load);
    let sol = solve_static(&matrices, &load).unwrap();

    let (e, s) = (Material::STEEL.youngs_modulus, Section::IPE_300);
    let g = Material::STEEL.shear_modulus();
    // Cubic Hermite elements are exact for a tip-loaded cantilever: what remains is the
    // round-off of the solve (measured 1e-11 in bending, 1e-14 in torsion), allowed 5e-11.
    let w = nodal_value(&frame, &sol.q, tip, Dof::Uz);
    let v = nodal_value(&frame, &sol.q, tip, Dof::Uy);
    let phi = nodal_value(&frame, &sol.q, tip, Dof::RotX);
    println!(
        "tip w, v, twist: relative errors {:.1e} {:.1e} {:.1e}",
        rel(w, -p * l.powi(3) / (3.0 * e * s.inertia_in_plane)),
        rel(v, p * l.powi(3) / (3.0 * e * s.inertia_out_of_plane)),
        rel(phi, t * l / (g * s.torsion_constant))
    );
    assert!(
        rel(w, -p * l.powi(3) / (3.0 * e * s.inertia_in_plane)) < 5e-11,
        "w = {w}"
    );
    assert!(
        rel(v, p * l.powi(3) / (3.0 * e * s.inertia_out_of_plane)) < 5e-11,
        "v = {v}"
    );
    assert!(
        rel(phi, t * l / (g * s.torsion_constant)) < 5e-11,
        "twist = {phi}"
    );
    // Tip slope P L^2 / (2 E I), dw/dx = -theta_Y.
    let slope = -nodal_value(&frame, &sol.q, tip, Dof::RotY);
    assert!(rel(slope, -p * l * l / (2.0 * e * s.inertia_in_plane)) < 5e-11);
    // The support carries the load: R_Z = +P, R_Y = -P, and the fixed-end moment.
    let r = matrices.supports.resultant_force(&sol.reactions);
    assert!(
        rel(r[2], p) < 1e-9 && rel(r[1], -p) < 1e-9 && r[0].abs() < 1e-9 * p,
        "{r:?}"
    );
}

struct Portal {
    frame: Frame,
    matrices: StructuralMatrices,
    line: BeamLine,
    corner: usize,
    midspan: usize,
}

fn portal(axial_stiffening: f64) -> Portal {
    portal_with(axial_stiffening, axial_stiffening)
}

/// The default portal with the top beam's and the legs' EA multiplied by the factors.
fn portal_with(beam_axial_stiffening: f64, legs_axial_stiffening: f64) -> Portal {
    let mut params = PortalParameters::default();
    params.top_beam.area *= beam_axial_stiffening;
    params.legs.area *= legs_axial_stiffening;
    let portal = params.build().unwrap();
    let matrices = StructuralMatrices::assemble(&portal.frame);
    let line = BeamLine::new(&portal.frame, &portal.top_beam).unwrap();
    let midspan = portal.frame.elements[portal.top_beam[15]].nodes[0];
    Portal {
        matrices,
        line,
        corner: portal.corners[0],
        midspan,
        frame: portal.frame,
    }
}

/// k = (I_c / H) / (I_b / L) of the default frame.
fn stiffness_ratio() -> f64 {
    let p = PortalParameters::default();
    (p.legs.inertia_in_plane / p.height) / (p.top_beam.inertia_in_plane / p.span)
}

/// The mid-span deflection under a point load P and its closed form
/// delta = P L^3 / (96 E I_b) (2 + k) / (1 + 2 k) + P H / (2 E A_c), with the top beam's EA
/// multiplied by `beam_axial_stiffening`.
/// Returns the portal, the load vector, the displacements, the deflection and the closed form.
fn midspan_deflection(beam_axial_stiffening: f64) -> (Portal, Vec<f64>, Vec<f64>, f64, f64) {
    let pf = portal_with(beam_axial_stiffening, 1.0);
    let p = 10_000.0;
    let d = PortalParameters::default();
    let e = d.material.youngs_modulus;
    let k = stiffness_ratio();
    let bending =
        p * d.span.powi(3) / (96.0 * e * d.top_beam.inertia_in_plane) * (2.0 + k) / (1.0 + 2.0 * k);
    let shortening = p * d.height / (2.0 * e * d.legs.area);

    let mut load = vec![0.0; pf.frame.free_dof_count()];
    add_nodal_load(&pf.frame, pf.midspan, Dof::Uz, -p, &mut load);
    let sol = solve_static(&pf.matrices, &load).unwrap();
    let w = -nodal_value(&pf.frame, &sol.q, pf.midspan, Dof::Uz);
    println!(
        "top beam EA x {beam_axial_stiffening}: mid-span deflection {w:.6e}, closed form {:.6e} \
         (shortening {shortening:.2e}), relative {:.2e}",
        bending + shortening,
        rel(w, bending + shortening)
    );
    (pf, load, sol.q, w, bending + shortening)
}

#[test]
fn portal_midspan_deflection_matches_the_closed_form_with_column_shortening() {
    let (pf, load, q, w, closed) = midspan_deflection(1.0);
    // Measured 2.6e-4: the closed form neglects the top beam's axial strain under the frame's
    // thrust; with that beam axially near-rigid it agrees to round-off (below).
    assert!(rel(w, closed) < 1e-3);
    let (_, _, _, w_rigid, closed_rigid) = midspan_deflection(1e3);
    assert!(rel(w_rigid, closed_rigid) < 1e-6);
    let (p, d) = (10_000.0, PortalParameters::default());

    // The same load applied through the contact shape functions at s = L/2 is the nodal load.
    let cp = pf.line.contact_point(d.span / 2.0, Travel::Forward);
    let mut distributed = vec![0.0; pf.frame.free_dof_count()];
    cp.shape
        .distribute(&Vector3::new(0.0, 0.0, -p), &mut distributed);
    assert!(distributed
        .iter()
        .zip(&load)
        .all(|(a, b)| (a - b).abs() < 1e-9 * p));
    // and the contact interpolation reads the same deflection.
    assert!(rel(-cp.shape.interpolate(&q)[2], w) < 1e-12);

    let r = pf
        .matrices
        .supports
        .resultant_force(&solve_static(&pf.matrices, &load).unwrap().reactions);
    assert!(rel(r[2], p) < 1e-10, "{r:?}");
}

fn sway(axial_stiffening: f64) -> (f64, f64) {
    let pf = portal(axial_stiffening);
    let f = 10_000.0;
    let d = PortalParameters::default();
    let k = stiffness_ratio();
    let closed = f * d.height.powi(3) * (2.0 * k + 3.0)
        / (12.0 * d.material.youngs_modulus * d.legs.inertia_in_plane * (k + 6.0));
    let mut load = vec![0.0; pf.frame.free_dof_count()];
    add_nodal_load(&pf.frame, pf.corner, Dof::Ux, f, &mut load);
    let sol = solve_static(&pf.matrices, &load).unwrap();
    // Equilibrium of the reactions; with a stiffened EA the reaction K_rf q multiplies tiny axial
    // strains by huge stiffnesses and keeps only about 1e-16 x 1e6 x cond(K) of its digits.
    let r = pf.matrices.supports.resultant_force(&sol.reactions);
    let tolerance = if axial_stiffening == 1.0 { 1e-10 } else { 1e-4 };
    assert!(rel(r[0], -f) < tolerance, "{r:?}");
    (nodal_value(&pf.frame, &sol.q, pf.corner, Dof::Ux), closed)
}

#[test]
fn portal_sway_matches_the_closed_form_and_axial_strain_explains_the_rest() {
    // Delta = F H^3 (2k + 3) / (12 E I_c (k + 6)), a formula that neglects axial strain.
    let (fe, closed) = sway(1.0);
    println!(
        "sway {fe:.6e}, closed form {closed:.6e}, relative {:.2e}",
        rel(fe, closed)
    );
    assert!(rel(fe, closed) < 5e-3);
    // The remaining difference is axial strain: it falls as 1/EA (x100 stiffer, x100 closer) ...
    let (fe100, closed100) = sway(100.0);
    let ratio = rel(fe, closed) / rel(fe100, closed100);
    println!(
        "EA x 100: relative {:.3e}, ratio {ratio:.2}",
        rel(fe100, closed100)
    );
    assert!(
        (ratio - 100.0).abs() < 0.3, // measured 99.94: the O(1/EA^2) remainder
        "discrepancy is not axial: ratio {ratio}"
    );
    // ... and an axially near-rigid frame, as the formula assumes, agrees to better than 1e-6
    // (measured 6.2e-7, the round-off floor: 2.1e-7 before faer summed in another order).
    // EA x 1e5 is used, not 1e6: at 1e6 the agreement stops at 1.2e-5, the round-off floor of
    // the solve (eps x cond(K), with cond(K) ~ 1e13 once EA/l is 1e6 x the bending stiffness).
    let (fe, closed) = sway(1e5);
    println!("EA x 1e5: relative {:.2e}", rel(fe, closed));
    assert!(rel(fe, closed) < 1e-6);
}
