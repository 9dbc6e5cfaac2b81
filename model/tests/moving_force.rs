//! A constant force crossing a simply supported beam at constant speed, undamped, against
//! Fryba's modal series (L. Fryba, Vibration of Solids and Structures under Moving Loads,
//! 3rd ed. 1999, §1.3, eq. 1.26):
//! w(x, t) = w0 sum_j 1/(j^2 (j^2 - a^2)) [sin(j w t) - (a / j) sin(w_j t)] sin(j pi x / l),
//! w0 = 2 P l^3 / (pi^4 E I), w = pi v / l, a = v / (2 f1 l), deflection positive downwards.

use std::sync::Arc;

use gantry_crane_model::dynamics::damping::Rayleigh;
use gantry_crane_model::dynamics::generalized_alpha::{
    GeneralizedAlpha, GeneralizedAlphaParameters, StructuralState,
};
use gantry_crane_model::moving_contact::contact::{BeamLine, Travel};
use gantry_crane_model::structure::assembly::StructuralMatrices;
use gantry_crane_model::structure::section::{Material, Section};
use gantry_crane_model::structure::structures::{straight_beam, BeamSupports};
use nalgebra::Vector3;

const L: f64 = 12.0;
const P: f64 = 10_000.0;
const PI: f64 = std::f64::consts::PI;

struct Beam {
    line: BeamLine,
    matrices: Arc<StructuralMatrices>,
    /// Exact first angular frequency (Euler–Bernoulli).
    w1: f64,
    w0: f64,
}

fn beam() -> Beam {
    let (frame, elements) = straight_beam(
        L,
        20,
        Material::STEEL,
        Section::IPE_300,
        BeamSupports::SimplySupported,
        true,
    )
    .unwrap();
    let line = BeamLine::new(&frame, &elements).unwrap();
    let matrices = Arc::new(StructuralMatrices::assemble(&frame));
    let (e, s, rho) = (
        Material::STEEL.youngs_modulus,
        Section::IPE_300,
        Material::STEEL.density,
    );
    let ei = e * s.inertia_in_plane;
    let w1 = PI * PI / (L * L) * (ei / (rho * s.area)).sqrt();
    Beam {
        line,
        matrices,
        w1,
        w0: 2.0 * P * L.powi(3) / (PI.powi(4) * ei),
    }
}

/// Fryba's series at mid-span, downwards positive, divided by w0.
fn series_midspan(a: f64, w1: f64, t: f64) -> f64 {
    let w = a * w1;
    (1..=199)
        .step_by(2) // sin(j pi / 2) vanishes for even j
        .map(|j| {
            let jf = j as f64;
            let sign = if (j / 2) % 2 == 0 { 1.0 } else { -1.0 };
            let term = if j == 1 && (a - 1.0).abs() < 1e-12 {
                // Resonance limit a -> 1 of the first term.
                0.5 * ((w1 * t).sin() - w1 * t * (w1 * t).cos())
            } else {
                ((jf * w * t).sin() - a / jf * (jf * jf * w1 * t).sin())
                    / (jf * jf * (jf * jf - a * a))
            };
            sign * term
        })
        .sum()
}

/// Mid-span deflection history (downwards positive) of the FE beam while the force crosses.
fn finite_element_history(b: &Beam, a: f64, steps: usize) -> Vec<(f64, f64)> {
    let speed = a * b.w1 * L / PI;
    let crossing = L / speed;
    let dt = crossing / steps as f64;
    let mut scheme = GeneralizedAlpha::new(
        b.matrices.clone(),
        Rayleigh::NONE,
        GeneralizedAlphaParameters::default(),
    )
    .unwrap();
    let n = b.matrices.dim();
    let mut state = StructuralState::at_rest(n);
    let mut load = vec![0.0; n];
    let midspan = b.line.contact_point(L / 2.0, Travel::Forward);
    let mut history = vec![(0.0, 0.0)];
    for step in 1..=steps {
        let t = step as f64 * dt;
        load.iter_mut().for_each(|v| *v = 0.0);
        let s = (speed * t).min(L);
        b.line
            .contact_point(s, Travel::Forward)
            .shape
            .distribute(&Vector3::new(0.0, 0.0, -P), &mut load);
        scheme.step(&mut state, dt, &load).unwrap();
        history.push((t, -midspan.shape.interpolate(&state.q)[2]));
    }
    history
}

#[test]
fn midspan_history_follows_frybas_series() {
    let b = beam();
    for a in [0.25, 0.5, 1.0] {
        let history = finite_element_history(&b, a, 4000);
        let fe_peak = history.iter().map(|h| h.1).fold(f64::MIN, f64::max);
        let series: Vec<f64> = history
            .iter()
            .map(|&(t, _)| b.w0 * series_midspan(a, b.w1, t))
            .collect();
        let series_peak = series.iter().copied().fold(f64::MIN, f64::max);
        let worst = history
            .iter()
            .zip(&series)
            .map(|(h, s)| (h.1 - s).abs())
            .fold(0.0, f64::max);
        let peak_error = (fe_peak - series_peak).abs() / series_peak;
        println!(
            "a = {a}: peak FE {fe_peak:.6e}, series {series_peak:.6e} (error {peak_error:.2e}), \
             history error {:.2e} of the peak",
            worst / series_peak
        );
        // Measured: the peak within 1.4e-6 to 5.5e-6, the history within 1.0e-5 to 2.8e-5 of
        // the peak (the mesh's and the step's discretization error, the same at every run):
        // held to about 3.5 times the largest.
        assert!(peak_error < 2e-5, "peak error {peak_error:e}");
        assert!(
            worst < 1e-4 * series_peak,
            "history error {:e} of the peak",
            worst / series_peak
        );
    }
}

#[test]
fn largest_midspan_amplification_is_1_73_near_a_0_62() {
    // Fryba, fig. 1.4: the dynamic coefficient max w(l/2) / w_static over the crossing,
    // w_static = P l^3 / (48 E I), peaks at about 1.73 near a = 0.62.
    let b = beam();
    let w_static = b.w0 * PI.powi(4) / 96.0;
    let mut best = (0.0, 0.0);
    for i in 0..=30 {
        let a = 0.45 + 0.01 * i as f64;
        let peak = finite_element_history(&b, a, 1500)
            .iter()
            .map(|h| h.1)
            .fold(f64::MIN, f64::max);
        if peak / w_static > best.0 {
            best = (peak / w_static, a);
        }
    }
    println!("largest amplification {:.4} at a = {:.2}", best.0, best.1);
    assert!((best.0 - 1.73).abs() < 0.01, "amplification {}", best.0);
    assert!((best.1 - 0.62).abs() < 0.04, "at a = {}", best.1);
}
