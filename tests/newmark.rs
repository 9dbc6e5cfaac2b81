//! The Newmark average-acceleration integrator: energy conservation, second-order
//! convergence on a damped oscillator, Rayleigh damping ratios on the fitted modes, and the
//! Woodbury point inertia against the same inertia assembled into M.

use std::sync::Arc;

use gantry_crane::model::assembly::StructuralMatrices;
use gantry_crane::model::contact::{BeamLine, Travel};
use gantry_crane::model::damping::Rayleigh;
use gantry_crane::model::modal::lowest_modes;
use gantry_crane::model::newmark::{Newmark, NewmarkParameters, StructuralState};
use gantry_crane::model::point::PointShape;
use gantry_crane::model::sparse::Pattern;
use gantry_crane::model::statics::solve_static;
use gantry_crane::model::structures::{PortalFrame, PortalParameters};
use nalgebra::{Matrix3, Vector3};

fn portal(planar: bool) -> (PortalFrame, Arc<StructuralMatrices>) {
    let portal = PortalParameters {
        planar,
        ..Default::default()
    }
    .build()
    .unwrap();
    let matrices = Arc::new(StructuralMatrices::assemble(&portal.frame));
    (portal, matrices)
}

fn integrator(matrices: &Arc<StructuralMatrices>, damping: Rayleigh) -> Newmark {
    Newmark::new(matrices.clone(), damping, NewmarkParameters::default()).unwrap()
}

#[test]
fn undamped_free_vibration_conserves_energy_over_10000_steps() {
    // The trapezoidal rule conserves 1/2 v^T M v + 1/2 q^T K q exactly for linear undamped
    // systems (Hughes, The Finite Element Method, §9.1); only round-off remains.
    let (portal, matrices) = portal(false);
    let line = BeamLine::new(&portal.frame, &portal.top_beam).unwrap();
    let n = matrices.dim();
    let mut load = vec![0.0; n];
    line.contact_point(4.1, Travel::Forward)
        .shape
        .distribute(&Vector3::new(3e3, 2e3, -1e4), &mut load);
    let mut state = StructuralState::at_rest(n);
    state.q = solve_static(&matrices, &load).unwrap().q;
    let zero = vec![0.0; n];
    let mut newmark = integrator(&matrices, Rayleigh::NONE);
    newmark.equilibrate_acceleration(&mut state, &zero, None);
    let e0 = state.mechanical_energy(&matrices);
    let mut drift: f64 = 0.0;
    for _ in 0..10_000 {
        newmark.step(&mut state, 0.01, &zero).unwrap();
        drift = drift.max((state.mechanical_energy(&matrices) - e0).abs() / e0);
    }
    println!("largest relative energy drift over 10 000 steps: {drift:.2e}");
    assert!(drift < 1e-9);
    assert_eq!(
        newmark.factorisation_count(),
        1,
        "one step length, one factorisation"
    );
}

/// A single-DOF structure m u'' + c u' + k u = f, as 1 x 1 "sparse" matrices.
fn oscillator(mass: f64, stiffness: f64) -> Arc<StructuralMatrices> {
    Arc::new(StructuralMatrices {
        pattern: Pattern::from_entries(1, [(0, 0)]),
        stiffness: vec![stiffness],
        mass: vec![mass],
        supports: Default::default(),
        dofs: Vec::new(),
    })
}

#[test]
fn damped_oscillator_converges_at_second_order() {
    // u'' + 2 xi w u' + w^2 u = F0 sin(W t), u(0) = u0, u'(0) = 0; damping split between
    // the mass and stiffness terms of Rayleigh's form. Exact: transient + steady state.
    let (w, xi, f0, big_w, u0) = (2.0 * std::f64::consts::PI, 0.05, 3.0, 4.0, 0.1);
    let damping = Rayleigh {
        alpha_m: xi * w,
        beta_k: xi / w,
    };
    let matrices = oscillator(1.0, w * w);
    let exact = |t: f64| {
        let wd = w * (1.0 - xi * xi).sqrt();
        let den = (w * w - big_w * big_w).powi(2) + (2.0 * xi * w * big_w).powi(2);
        let (a, b) = (
            f0 * (w * w - big_w * big_w) / den,
            -f0 * 2.0 * xi * w * big_w / den,
        );
        // Particular solution a sin(Wt) + b cos(Wt); homogeneous part from the initial values.
        let (c1, v_p0) = (u0 - b, a * big_w);
        let c2 = (-v_p0 + xi * w * c1) / wd;
        (-xi * w * t).exp() * (c1 * (wd * t).cos() + c2 * (wd * t).sin())
            + a * (big_w * t).sin()
            + b * (big_w * t).cos()
    };
    let run = |dt: f64| {
        let mut newmark = integrator(&matrices, damping);
        let mut state = StructuralState::at_rest(1);
        state.q[0] = u0;
        newmark.equilibrate_acceleration(&mut state, &[0.0], None);
        let steps = (3.0 / dt).round() as usize;
        let mut err: f64 = 0.0;
        for i in 1..=steps {
            let t = i as f64 * dt;
            newmark
                .step(&mut state, dt, &[f0 * (big_w * t).sin()])
                .unwrap();
            err = err.max((state.q[0] - exact(t)).abs());
        }
        err
    };
    let dts = [0.02, 0.01, 0.005, 0.0025];
    let errors: Vec<f64> = dts.iter().map(|&dt| run(dt)).collect();
    let orders: Vec<f64> = errors.windows(2).map(|e| (e[0] / e[1]).log2()).collect();
    println!("errors {errors:?}, observed orders {orders:?}");
    assert!(orders.iter().all(|&p| (p - 2.0).abs() < 0.05), "{orders:?}");
}

#[test]
fn rayleigh_damping_gives_the_requested_ratio_on_both_fitted_modes() {
    let (_, matrices) = portal(true);
    let modes = lowest_modes(&matrices, 2).unwrap();
    let (w1, w2) = (modes.angular_frequency(0), modes.angular_frequency(1));
    let xi = 0.03;
    let damping = Rayleigh::fit_equal(w1, w2, xi).unwrap();
    let p = &matrices.pattern;

    // Modal projection: phi^T C phi / (2 w) for M-normalised phi.
    for (i, w) in [w1, w2].into_iter().enumerate() {
        let phi = &modes.shapes[i];
        let c = damping.alpha_m * p.bilinear(&matrices.mass, phi, phi)
            + damping.beta_k * p.bilinear(&matrices.stiffness, phi, phi);
        let ratio = c / (2.0 * w);
        println!("mode {}: modal damping ratio {ratio:.12}", i + 1);
        assert!((ratio - xi).abs() < 1e-10);
    }

    // Logarithmic decrement of a free decay started in each mode shape.
    for (i, w) in [w1, w2].into_iter().enumerate() {
        let phi = &modes.shapes[i];
        let n = matrices.dim();
        let mut state = StructuralState::at_rest(n);
        state.q = phi.iter().map(|v| 1e-3 * v).collect();
        let mut newmark = integrator(&matrices, damping);
        let zero = vec![0.0; n];
        newmark.equilibrate_acceleration(&mut state, &zero, None);
        let dt = 2.0 * std::f64::consts::PI / w / 400.0;
        let modal = |s: &StructuralState| p.bilinear(&matrices.mass, phi, &s.q);
        let mut samples = vec![modal(&state)];
        for _ in 0..(400 * 6) {
            newmark.step(&mut state, dt, &zero).unwrap();
            samples.push(modal(&state));
        }
        let peaks = interpolated_peaks(&samples);
        let delta = (peaks[0] / peaks[peaks.len() - 1]).ln() / (peaks.len() - 1) as f64;
        let measured = delta / (4.0 * std::f64::consts::PI.powi(2) + delta * delta).sqrt();
        println!(
            "mode {}: ratio from the logarithmic decrement {measured:.8}",
            i + 1
        );
        // The trapezoidal rule adds no numerical damping; what remains is its O((w dt)^2)
        // period error (w dt = 2 pi / 400 here).
        assert!((measured - xi).abs() < 1e-4 * xi, "{measured}");
    }
}

/// Maxima of a sampled signal, refined by a parabola through the three samples around each.
fn interpolated_peaks(x: &[f64]) -> Vec<f64> {
    x.windows(3)
        .filter(|w| w[1] > w[0] && w[1] >= w[2] && w[1] > 0.0)
        .map(|w| {
            let (a, b, c) = (w[0], w[1], w[2]);
            let d = a - 2.0 * b + c;
            b - 0.125 * (a - c).powi(2) / d
        })
        .collect()
}

#[test]
fn woodbury_point_inertia_equals_the_mass_assembled_into_m() {
    // A rigid 3 x 3 point inertia (trolley m I plus a payload m_P e e^T along a tilted cable)
    // between two nodes of the top beam: the implicit rank-3 update must reproduce, to round-off,
    // the run with N M_p N^T added to the mass matrix itself.
    let (portal, matrices) = portal(false);
    let line = BeamLine::new(&portal.frame, &portal.top_beam).unwrap();
    let cp = line.contact_point(5.3, Travel::Forward);
    let e = Vector3::new(0.1, -0.2, -1.0).normalize();
    let inertia = Matrix3::identity() * 10.0 + 400.0 * e * e.transpose();
    let force = Vector3::new(0.0, 0.0, -410.0 * 9.81);

    // Stiffness-proportional damping only: the assembled variant would otherwise damp the
    // point mass through alpha_M M, which the structure's Rayleigh damping must not do.
    let damping = Rayleigh {
        alpha_m: 0.0,
        beta_k: 1e-3,
    };
    let augmented = Arc::new(with_point_inertia(&matrices, &cp.shape, &inertia));

    let n = matrices.dim();
    let mut load = vec![0.0; n];
    cp.shape.distribute(&force, &mut load);
    let mut a = StructuralState::at_rest(n);
    let mut b = StructuralState::at_rest(n);
    let mut with_point = integrator(&matrices, damping);
    let mut assembled = integrator(&augmented, damping);
    let zero = vec![0.0; n];
    with_point.equilibrate_acceleration(&mut a, &zero, Some((&cp.shape, &inertia, &force)));
    assembled.equilibrate_acceleration(&mut b, &load, None);
    let scale = b.q_dd.iter().fold(0.0f64, |m, v| m.max(v.abs()));
    assert!(max_difference(&a.q_dd, &b.q_dd) < 1e-9 * scale);

    for step in 0..200 {
        let dt = if step % 7 == 3 { 0.0037 } else { 0.01 };
        with_point.prepare(&a, dt, &zero, Some(&cp.shape)).unwrap();
        let response = with_point.point_response(&inertia, &force);
        with_point.finish(&mut a, &response.force);
        assembled.step(&mut b, dt, &load).unwrap();
        assert!((response.displacement - cp.shape.interpolate(&a.q)).norm() < 1e-15);
        assert!((response.acceleration - cp.shape.interpolate(&a.q_dd)).norm() < 1e-9);
    }
    let scale = b.q.iter().fold(0.0f64, |m, v| m.max(v.abs()));
    let diff = max_difference(&a.q, &b.q);
    println!("after 200 steps: largest difference {diff:.2e} of {scale:.2e}");
    assert!(diff < 1e-10 * scale);
    assert_eq!(
        with_point.factorisation_count(),
        2,
        "two step lengths, two factorisations"
    );
}

/// K and M with N M_p N^T added to M, on a pattern widened by the point's DOF pairs (the
/// structural pattern leaves out pairs no element couples, such as u_X with u_Z).
fn with_point_inertia(
    m: &StructuralMatrices,
    shape: &PointShape,
    inertia: &Matrix3<f64>,
) -> StructuralMatrices {
    let n = m.dim();
    let (col_ptr, rows) = m.pattern.raw();
    let stored = |c: usize| {
        rows[col_ptr[c]..col_ptr[c + 1]]
            .iter()
            .map(move |&r| (r, c))
    };
    let mut entries: Vec<(usize, usize)> = (0..n).flat_map(stored).collect();
    entries.extend(
        shape
            .entries()
            .flat_map(|(i, _)| shape.entries().map(move |(j, _)| (i, j))),
    );
    let pattern = Pattern::from_entries(n, entries);
    let (mut stiffness, mut mass) = (vec![0.0; pattern.nnz()], vec![0.0; pattern.nnz()]);
    for c in 0..n {
        let range = col_ptr[c]..col_ptr[c + 1];
        let values = m.stiffness[range.clone()]
            .iter()
            .zip(&m.mass[range.clone()]);
        for (&r, (&k, &mv)) in rows[range].iter().zip(values) {
            let q = pattern.position(r, c).unwrap();
            stiffness[q] = k;
            mass[q] = mv;
        }
    }
    for (i, ri) in shape.entries() {
        for (j, rj) in shape.entries() {
            let p = pattern
                .position(i, j)
                .expect("point pairs are in the pattern");
            mass[p] += (ri.transpose() * inertia * rj)[(0, 0)];
        }
    }
    StructuralMatrices {
        pattern,
        stiffness,
        mass,
        supports: m.supports.clone(),
        dofs: m.dofs.clone(),
    }
}

fn max_difference(a: &[f64], b: &[f64]) -> f64 {
    a.iter()
        .zip(b)
        .map(|(x, y)| (x - y).abs())
        .fold(0.0, f64::max)
}
