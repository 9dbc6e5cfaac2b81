//! The structural integrator (generalized-alpha; rhoInf = 1 is Newmark's average-acceleration
//! rule): energy conservation, second-order convergence on a damped oscillator for every
//! spectral radius, the decay of unresolved modes by rhoInf per step, exactness on steps of any
//! length, Rayleigh damping ratios on the fitted modes, the Woodbury point inertia against
//! the same inertia assembled into M, and the period correction of the resolved modes on a free
//! sway.

use std::sync::Arc;

use gantry_crane_model::dynamics::damping::Rayleigh;
use gantry_crane_model::dynamics::generalized_alpha::{
    GeneralizedAlpha, GeneralizedAlphaParameters, StructuralState,
};
use gantry_crane_model::dynamics::modal::lowest_modes;
use gantry_crane_model::dynamics::period_correction::{period_error_coefficient, PeriodCorrection};
use gantry_crane_model::dynamics::statics::solve_static;
use gantry_crane_model::linalg::sparse::Pattern;
use gantry_crane_model::moving_contact::contact::{BeamLine, Travel};
use gantry_crane_model::moving_contact::point::PointShape;
use gantry_crane_model::structure::assembly::StructuralMatrices;
use gantry_crane_model::structure::structures::{PortalFrame, PortalParameters};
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

fn integrator(matrices: &Arc<StructuralMatrices>, damping: Rayleigh) -> GeneralizedAlpha {
    GeneralizedAlpha::new(
        matrices.clone(),
        damping,
        GeneralizedAlphaParameters::default(),
    )
    .unwrap()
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
    let mut scheme = integrator(&matrices, Rayleigh::NONE);
    scheme.equilibrate_acceleration(&mut state, &zero, None);
    let e0 = state.mechanical_energy(&matrices);
    let mut drift: f64 = 0.0;
    for _ in 0..10_000 {
        scheme.step(&mut state, 0.01, &zero).unwrap();
        drift = drift.max((state.mechanical_energy(&matrices) - e0).abs() / e0);
    }
    println!("largest relative energy drift over 10 000 steps: {drift:.2e}");
    // Measured 1.1e-10: round-off accumulated over 10 000 steps; three times that allowed.
    assert!(drift < 3e-10);
    assert_eq!(
        scheme.factorisation_count(),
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

/// u'' + 2 xi w u' + w^2 u = F0 sin(W t), u(0) = u0, u'(0) = 0: the exact displacement,
/// velocity and acceleration (transient plus steady state).
fn forced_oscillator_exact(t: f64) -> [f64; 3] {
    let (w, xi, f0, big_w, u0) = OSCILLATOR;
    let wd = w * (1.0 - xi * xi).sqrt();
    let den = (w * w - big_w * big_w).powi(2) + (2.0 * xi * w * big_w).powi(2);
    let (a, b) = (
        f0 * (w * w - big_w * big_w) / den,
        -f0 * 2.0 * xi * w * big_w / den,
    );
    // Particular solution a sin(Wt) + b cos(Wt); homogeneous part from the initial values.
    let (c1, v_p0) = (u0 - b, a * big_w);
    let c2 = (-v_p0 + xi * w * c1) / wd;
    let (s, c) = ((wd * t).sin(), (wd * t).cos());
    let decay = (-xi * w * t).exp();
    let h = decay * (c1 * c + c2 * s);
    let h_d = decay * ((c2 * wd - xi * w * c1) * c - (c1 * wd + xi * w * c2) * s);
    let u = h + a * (big_w * t).sin() + b * (big_w * t).cos();
    let v = h_d + a * big_w * (big_w * t).cos() - b * big_w * (big_w * t).sin();
    // From the equation of motion itself.
    let acc = f0 * (big_w * t).sin() - 2.0 * xi * w * v - w * w * u;
    [u, v, acc]
}

/// (w, xi, F0, W, u0) of the forced oscillator.
const OSCILLATOR: (f64, f64, f64, f64, f64) = (2.0 * std::f64::consts::PI, 0.05, 3.0, 4.0, 0.1);

/// Largest errors in u, u' and u'' over 3 s at step dt with spectral radius rho_inf.
fn forced_oscillator_errors(rho_inf: f64, dt: f64) -> [f64; 3] {
    let (w, xi, f0, big_w, u0) = OSCILLATOR;
    // Damping split between the mass and stiffness terms of Rayleigh's form.
    let damping = Rayleigh {
        alpha_m: xi * w,
        beta_k: xi / w,
    };
    let matrices = oscillator(1.0, w * w);
    let method = GeneralizedAlphaParameters::generalized_alpha(rho_inf);
    let mut scheme = GeneralizedAlpha::new(matrices, damping, method).unwrap();
    let mut state = StructuralState::at_rest(1);
    state.q[0] = u0;
    scheme.equilibrate_acceleration(&mut state, &[0.0], None);
    let steps = (3.0 / dt).round() as usize;
    let mut err = [0.0f64; 3];
    for i in 1..=steps {
        let t = i as f64 * dt;
        scheme
            .step(&mut state, dt, &[f0 * (big_w * t).sin()])
            .unwrap();
        let exact = forced_oscillator_exact(t);
        let got = [state.q[0], state.q_d[0], state.q_dd[0]];
        for k in 0..3 {
            err[k] = err[k].max((got[k] - exact[k]).abs());
        }
    }
    err
}

#[test]
fn damped_oscillator_converges_at_second_order_for_every_spectral_radius() {
    // Chung & Hulbert's parameters are second order for any rhoInf in [0, 1]; in Arnold and
    // Bruls' form the accelerations satisfy the equation of motion, so they converge as well.
    let dts = [0.02, 0.01, 0.005, 0.0025];
    for rho_inf in [1.0, 0.9, 0.5, 0.0] {
        let errors: Vec<[f64; 3]> = dts
            .iter()
            .map(|&dt| forced_oscillator_errors(rho_inf, dt))
            .collect();
        for (k, what) in ["displacement", "velocity", "acceleration"]
            .iter()
            .enumerate()
        {
            let orders: Vec<f64> = errors
                .windows(2)
                .map(|e| (e[0][k] / e[1][k]).log2())
                .collect();
            println!("rhoInf {rho_inf}: {what} orders {orders:?}");
            let last = *orders.last().unwrap();
            assert!(
                (last - 2.0).abs() < 0.01, // measured within 1.5e-3 (rhoInf 0)
                "rhoInf {rho_inf} {what}: {orders:?}"
            );
            assert!(
                orders.iter().all(|&p| p > 1.95), // measured 1.971 and up
                "rhoInf {rho_inf} {what}: {orders:?}"
            );
        }
    }
}

#[test]
fn an_unresolved_mode_decays_by_rho_inf_per_step() {
    // w dt = 1e4: the mode is far beyond what the step resolves. Its amplitude must fall by
    // the spectral radius rhoInf per step (period-2 sign change), and not at all for rhoInf = 1
    // (the average-acceleration rule's undamped ringing).
    let w = 1e6;
    let dt = 0.01;
    for rho_inf in [1.0, 0.9, 0.6, 0.3] {
        let method = GeneralizedAlphaParameters::generalized_alpha(rho_inf);
        let mut scheme =
            GeneralizedAlpha::new(oscillator(1.0, w * w), Rayleigh::NONE, method).unwrap();
        let mut state = StructuralState::at_rest(1);
        state.q[0] = 1.0;
        scheme.equilibrate_acceleration(&mut state, &[0.0], None);
        // Three roots meet at -rhoInf for w dt -> infinity, so the amplitude goes as
        // n^2 rhoInf^n: measure from step 300 to 600, where n^2 changes the rate by 0.5 %,
        // renormalising the (linear) state so that rhoInf^600 does not underflow.
        let mut log_amplitude = 0.0;
        let mut sign_changes = 0;
        for k in 0..600 {
            let before = state.q_dd[0];
            scheme.step(&mut state, dt, &[0.0]).unwrap();
            let scale = state.q_dd[0].abs();
            if k >= 300 {
                log_amplitude += (scale / before.abs()).ln();
                sign_changes += (before * state.q_dd[0] < 0.0) as usize;
            }
            for v in [
                &mut state.q,
                &mut state.q_d,
                &mut state.q_dd,
                &mut state.pseudo_acceleration,
            ] {
                v[0] /= scale;
            }
        }
        let per_step = (log_amplitude / 300.0).exp();
        println!(
            "rhoInf {rho_inf}: amplitude ratio per step {per_step:.4}, {sign_changes} sign changes"
        );
        // Measured 0.0039 above rho_inf at most: the double root gives n rho^n, whose n adds
        // to the fitted ratio.
        assert!((per_step - rho_inf).abs() < 0.005, "{per_step}");
        // Period 2, but for where the n^2 factor's polynomial itself changes sign.
        assert!(
            sign_changes >= 298,
            "period 2: {sign_changes} sign changes in 300 steps"
        );
    }
}

#[test]
fn a_picosecond_step_is_as_exact_as_an_equilibrium_solve() {
    // The step is solved for the new accelerations, so a 1e-12 s sub-step (a cut a rounding
    // error away from a step end) leaves q and q_d unchanged to round-off and gives the
    // accelerations in equilibrium with the new load; in the displacement form its
    // q_dd = (q - q_hat) / (beta dt^2) would amplify round-off in q by 4e24.
    let (portal, matrices) = portal(false);
    let line = BeamLine::new(&portal.frame, &portal.top_beam).unwrap();
    let n = matrices.dim();
    let damping = Rayleigh {
        alpha_m: 0.1,
        beta_k: 1e-3,
    };
    for rho_inf in [1.0, 0.9] {
        let method = GeneralizedAlphaParameters::generalized_alpha(rho_inf);
        let mut scheme = GeneralizedAlpha::new(matrices.clone(), damping, method).unwrap();
        let mut load = vec![0.0; n];
        line.contact_point(4.1, Travel::Forward)
            .shape
            .distribute(&Vector3::new(3e3, 2e3, -1e4), &mut load);
        let mut state = StructuralState::at_rest(n);
        scheme.equilibrate_acceleration(&mut state, &load, None);
        for _ in 0..20 {
            scheme.step(&mut state, 0.01, &load).unwrap();
        }
        let before = state.clone();
        // A new load, then sliver steps of 1e-9 .. 1e-15 s.
        let mut jumped = load.clone();
        line.contact_point(7.3, Travel::Forward)
            .shape
            .distribute(&Vector3::new(0.0, 0.0, -2e4), &mut jumped);
        let scale = |v: &[f64]| v.iter().fold(0.0f64, |m, x| m.max(x.abs()));
        let mut at_rest_of_time = vec![];
        for h in [1e-9, 1e-12, 1e-15] {
            let mut state = before.clone();
            scheme.step(&mut state, h, &jumped).unwrap();
            assert!(state.q_dd.iter().all(|a| a.is_finite()));
            // Equation of motion at the step's end: the accelerations in equilibrium with the
            // new load at the new q and q_d.
            let mut equilibrium = state.clone();
            scheme.equilibrate_acceleration(&mut equilibrium, &jumped, None);
            let residual =
                max_difference(&state.q_dd, &equilibrium.q_dd) / scale(&equilibrium.q_dd);
            // Measured 2e-12 to 4e-12: round-off of the 414-DOF residual.
            assert!(residual < 2e-11, "h = {h:e}: {residual:e}");
            // q and q_d move by h q_d and h q_dd: continuous in h.
            let dq = max_difference(&state.q, &before.q);
            assert!(
                dq <= 2.0 * h * scale(&before.q_d),
                "h = {h:e}: q moved {dq:e}"
            );
            // Against the equilibrium at the step's start, the accelerations differ by O(h)
            // (the stiffest modes' q_ddd times h), so the sliver is a continuous limit.
            let mut start = before.clone();
            scheme.equilibrate_acceleration(&mut start, &jumped, None);
            at_rest_of_time.push(max_difference(&state.q_dd, &start.q_dd) / scale(&start.q_dd));
            println!("rhoInf {rho_inf}, h = {h:e}: residual {residual:.1e}, q moved {dq:.1e}, q_dd - start {:.1e}", at_rest_of_time.last().unwrap());
        }
        for pair in at_rest_of_time.windows(2) {
            let ratio = pair[1] / pair[0];
            assert!(
                ratio > 0.5e-3 && ratio < 2e-3,
                "not linear in h: {at_rest_of_time:?}"
            );
        }
    }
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
        let mut scheme = integrator(&matrices, damping);
        let zero = vec![0.0; n];
        scheme.equilibrate_acceleration(&mut state, &zero, None);
        let dt = 2.0 * std::f64::consts::PI / w / 400.0;
        let modal = |s: &StructuralState| p.bilinear(&matrices.mass, phi, &s.q);
        let mut samples = vec![modal(&state)];
        for _ in 0..(400 * 6) {
            scheme.step(&mut state, dt, &zero).unwrap();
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
    // Measured 2.2e-11 of the peak: the two factorisations round differently.
    assert!(diff < 5e-11 * scale);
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

#[test]
fn step_lengths_a_few_ulps_apart_share_one_factor_and_one_length() {
    // fmpy's t(k+1) - t(k) and the sub-steps between cut points differ from each other in
    // their last bits: each such length is integrated as one canonical length, within 2^-41 of
    // it, so they share one factorisation (docs/model.md, "How a communication step is split").
    let (_, matrices) = portal(false);
    let n = matrices.dim();
    let mut scheme = integrator(&matrices, Rayleigh::NONE);
    scheme.set_nominal_step(0.01);
    let state = StructuralState::at_rest(n);
    let zero = vec![0.0; n];
    let base = 0.0037;
    let mut lengths = Vec::new();
    for k in -40..=40 {
        let dt = base * (1.0 + k as f64 * f64::EPSILON);
        scheme.prepare(&state, dt, &zero, None).unwrap();
        let h = scheme.prepared_step();
        assert!((h - dt).abs() <= dt * 2f64.powi(-41), "{dt:e} -> {h:e}");
        lengths.push(h);
    }
    assert!(lengths.iter().all(|&h| h == lengths[0]), "{lengths:?}");
    assert_eq!(scheme.factorisation_count(), 1);
    // Within 1e-12 of the nominal step: the nominal step itself.
    scheme
        .prepare(&state, 0.01 * (1.0 + 5e-13), &zero, None)
        .unwrap();
    assert_eq!(scheme.prepared_step(), 0.01);
}

/// The period of the planar portal's free sway, started in its mode shape, from the upward zero
/// crossings of its modal coordinate φ^T M q (linearly interpolated) over 40 periods at 10 ms
/// steps (ω h = 0.24), with and without the period correction (docs/model.md, "Period of the
/// resolved modes"), as a relative error against 2π/ω.
fn sway_period_error(rho_inf: f64, corrected: bool) -> (f64, f64) {
    let (_, matrices) = portal(true);
    let n = matrices.dim();
    let modes = lowest_modes(&matrices, 6).unwrap();
    let method = GeneralizedAlphaParameters::generalized_alpha(rho_inf);
    let mut scheme = GeneralizedAlpha::new(matrices.clone(), Rayleigh::NONE, method).unwrap();
    let dt = 0.01;
    scheme.set_nominal_step(dt);
    if corrected {
        scheme.set_period_correction(PeriodCorrection::new(&matrices, &modes, &method));
        scheme.set_period_step(dt);
    }
    let (shape, omega) = (&modes.shapes[0], modes.angular_frequency(0));
    let mut state = StructuralState::at_rest(n);
    state.q = shape.iter().map(|v| 1e-3 * v).collect();
    let zero = vec![0.0; n];
    scheme.equilibrate_acceleration(&mut state, &zero, None);
    let mut m_phi = vec![0.0; n];
    matrices.pattern.mul_vec(&matrices.mass, shape, &mut m_phi);
    let modal = |q: &[f64]| q.iter().zip(&m_phi).map(|(a, b)| a * b).sum::<f64>();
    let period = 2.0 * std::f64::consts::PI / omega;
    let steps = (40.0 * period / dt) as usize;
    let (mut previous, mut crossings) = (modal(&state.q), Vec::new());
    for k in 1..=steps {
        scheme.step(&mut state, dt, &zero).unwrap();
        let now = modal(&state.q);
        if previous < 0.0 && now >= 0.0 {
            crossings.push(dt * ((k - 1) as f64 + previous / (previous - now)));
        }
        previous = now;
    }
    let measured = (crossings.last().unwrap() - crossings[0]) / (crossings.len() - 1) as f64;
    (measured / period - 1.0, omega * dt)
}

#[test]
fn the_period_correction_keeps_a_free_sway_in_phase() {
    // The plain step lengthens the sway's period (3.874 Hz, ω h = 0.243) by c (ω h)², c = 1/12
    // for the average-acceleration rule and 0.0844 at rhoInf = 0.9: 4.9e-3 and 5.0e-3. The
    // corrected step leaves O((ω h)^4), 2.7e-5 and 2.8e-5 from the amplification matrix of a
    // single mode (`period_correction.rs`); measured 2.82e-5 and 2.91e-5.
    for rho_inf in [1.0, 0.9] {
        let ((plain, omega_h), (corrected, _)) = (
            sway_period_error(rho_inf, false),
            sway_period_error(rho_inf, true),
        );
        println!("rhoInf {rho_inf}: period error {plain:.3e} plain, {corrected:.3e} corrected");
        let method = GeneralizedAlphaParameters::generalized_alpha(rho_inf);
        let expected = period_error_coefficient(&method) * omega_h * omega_h;
        assert!(
            (plain / expected - 1.0).abs() < 0.05,
            "{plain} against {expected}"
        );
        assert!(corrected.abs() < 4e-5, "{corrected}");
    }
}
