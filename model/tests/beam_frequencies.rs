//! Natural frequencies of textbook beams against Euler–Bernoulli theory
//! (Blevins, "Formulas for Natural Frequency and Mode Shape", table 8-1):
//! w_n = (beta_n L)^2 sqrt(E I / (rho A L^4)).

use gantry_crane_model::dynamics::modal::lowest_modes;
use gantry_crane_model::structure::assembly::StructuralMatrices;
use gantry_crane_model::structure::section::{Material, Section};
use gantry_crane_model::structure::structures::{straight_beam, BeamSupports};

const LENGTH: f64 = 12.0;

fn beam_frequencies(supports: BeamSupports, elements: usize) -> Vec<f64> {
    let (frame, _) = straight_beam(
        LENGTH,
        elements,
        Material::STEEL,
        Section::IPE_300,
        supports,
        true,
    )
    .unwrap();
    let matrices = StructuralMatrices::assemble(&frame);
    let modes = lowest_modes(&matrices, 3).unwrap();
    (0..3).map(|i| modes.angular_frequency(i)).collect()
}

fn euler_bernoulli(beta_l: [f64; 3]) -> Vec<f64> {
    let s = Section::IPE_300;
    let m = Material::STEEL;
    let scale =
        (m.youngs_modulus * s.inertia_in_plane / (m.density * s.area * LENGTH.powi(4))).sqrt();
    beta_l.iter().map(|b| b * b * scale).collect()
}

const PI: f64 = std::f64::consts::PI;
const SIMPLY_SUPPORTED: [f64; 3] = [PI, 2.0 * PI, 3.0 * PI];
// Roots of cos(bL) cosh(bL) = 1 and cos(bL) cosh(bL) = -1 to 11 digits (Blevins' table
// rounds them to 7, which alone moves the cantilever's first frequency by 7.5e-8).
const CLAMPED_CLAMPED: [f64; 3] = [4.730_040_744_9, 7.853_204_624_1, 10.995_607_838_0];
const CANTILEVER: [f64; 3] = [1.875_104_068_7, 4.694_091_132_97, 7.854_757_438_2];

fn relative_errors(supports: BeamSupports, beta_l: [f64; 3], elements: usize) -> Vec<f64> {
    let exact = euler_bernoulli(beta_l);
    beam_frequencies(supports, elements)
        .iter()
        .zip(&exact)
        .map(|(fe, ex)| (fe - ex) / ex)
        .collect()
}

/// The leading term of the discretisation error of cubic Hermite elements with consistent mass:
/// omega_h / omega - 1 = (beta_n h)^4 / 1440 (Strang & Fix, §6.3: the eigenvalue error is
/// (beta_n h)^4 / 720), the same for every support condition once h is small.
fn leading_error(beta_l: f64, elements: usize) -> f64 {
    (beta_l / elements as f64).powi(4) / 1440.0
}

fn check_case(supports: BeamSupports, beta_l: [f64; 3]) {
    let errors = relative_errors(supports, beta_l, 20);
    println!("{supports:?}, 20 elements: relative errors {errors:?}");
    for (n, e) in errors.iter().enumerate() {
        let expected = leading_error(beta_l[n], 20);
        // The next term is O((beta h)^6): a fraction of order (beta h)^2 of the leading one.
        // Measured: 0.04 % (cantilever, mode 1) to 0.9 % (mode 3) below it, 0.016 (clamped)
        // to 0.083 (cantilever, mode 2) of (beta h)^2; allowed 0.15 (beta h)^2.
        let beta_h = beta_l[n] / 20.0;
        let deviation = e / expected - 1.0;
        println!(
            "  mode {}: {e:.3e} = leading term x (1 {deviation:+.4}), {:.3} (beta h)^2",
            n + 1,
            deviation / beta_h.powi(2)
        );
        assert!(
            deviation.abs() < 0.15 * beta_h.powi(2),
            "{supports:?} mode {}: error {e:.3e}, leading term {expected:.3e}",
            n + 1
        );
        // The consistent mass bounds the frequencies from above (Rayleigh–Ritz).
        assert!(
            *e > 0.0,
            "{supports:?} mode {}: below the exact value, {e}",
            n + 1
        );
    }
}

#[test]
fn simply_supported_frequency_errors_are_the_leading_discretisation_term() {
    check_case(BeamSupports::SimplySupported, SIMPLY_SUPPORTED);
}

#[test]
fn clamped_clamped_frequency_errors_are_the_leading_discretisation_term() {
    check_case(BeamSupports::ClampedClamped, CLAMPED_CLAMPED);
}

#[test]
fn cantilever_frequency_errors_are_the_leading_discretisation_term() {
    check_case(BeamSupports::Cantilever, CANTILEVER);
}

#[test]
fn frequency_error_falls_as_h_to_the_fourth() {
    // Cubic Hermite elements with consistent mass: eigenvalue error O(h^4) (Strang & Fix, §6.3),
    // so halving h divides the error by about 16. The simply supported beta_n L are exact,
    // which keeps the table's rounding out of the ratio.
    let coarse = relative_errors(BeamSupports::SimplySupported, SIMPLY_SUPPORTED, 5);
    let fine = relative_errors(BeamSupports::SimplySupported, SIMPLY_SUPPORTED, 10);
    let finer = relative_errors(BeamSupports::SimplySupported, SIMPLY_SUPPORTED, 20);
    for n in 0..3 {
        let (r1, r2) = (coarse[n] / fine[n], fine[n] / finer[n]);
        let order = r2.log2();
        println!(
            "mode {}: errors {:.3e} {:.3e} {:.3e}, ratios {r1:.2} {r2:.2}, order {order:.3}",
            n + 1,
            coarse[n],
            fine[n],
            finer[n]
        );
        assert!(
            (order - 4.0).abs() < 0.1,
            "mode {}: observed order {order}",
            n + 1
        );
    }
}
