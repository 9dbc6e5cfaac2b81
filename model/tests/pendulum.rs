//! The payload pendulum of the coupled crane model against analytic solutions (issue 3,
//! "Verification"; docs/specification.md §4).
//!
//! Tests 1-4 use the rigid-support limit: the frame's Young's modulus times 1e6 (all frame
//! frequencies x 1000, every support deflection x 1e-6, i.e. nanometres), no structural damping,
//! trolley and gantry at rest. The payload then is a pendulum hanging from a fixed point, whose
//! exact solutions are known. Test 5 uses the real (flexible, damped) planar frame of the paper's
//! 50 s case.
//!
//! Sampling: every test steps the crane with communication steps h = dt = 0.01 s (the default
//! internal step, so each sample is one internal step and nothing is interpolated inside the
//! model) and reads the exact swing state (`Crane::swing`), i.e. the angle *and* its rate, so the
//! zero crossings are located on the cubic Hermite interpolant through (theta, theta_d) at the two
//! samples around the sign change. Its error is h^4 max|theta''''| / 384; divided by the slope
//! |theta_d| ~ w theta0 at the crossing that is a timing error of w^3 h^4 / 384 ~ 6e-11 s for
//! w = sqrt(g / 5 m) = 1.4 rad/s (and still < 1e-9 s at the larger slopes of the 60 degree swing),
//! against periods of ~4.5 s measured over ~10 periods: a relative period error below 1e-10,
//! below the 1.4e-9 to 1.9e-9 measured (the integrator's own error) that the tests hold to
//! 5e-9. The period is the least-squares slope of the crossing
//! times against their index (half periods), which averages any residual jitter.
//!
//! A defect these tests found, now fixed: released from an angle, the 400 kg payload's cable
//! force was not the one the frame started in equilibrium under; the stiff, undamped frame then
//! rang at the Nyquist frequency of the Newmark step, and the linearly interpolated contact
//! acceleration the payload's RK4 integrates turned that into a spurious support zigzag
//! (~A dt^2 / 6): periods off by up to 4.6e-5, L_z drifting 1.4e-3. The initial equilibrium now
//! carries the initial cable force (docs/model.md).

// Reference values (mpmath) are quoted with all the digits printed, beyond f64 precision.
#![allow(clippy::excessive_precision)]

use gantry_crane_model::dynamics::statics::solve_static;
use gantry_crane_model::loads::payload::Swing;
use gantry_crane_model::parameters::{MotionMode, PayloadModel};
use gantry_crane_model::structure::assembly::StructuralMatrices;
use gantry_crane_model::structure::frame::{Dof, Frame};
use gantry_crane_model::{Crane, CraneParameters};
use std::f64::consts::PI;

/// Communication step and internal step [s] (see the module comment).
const H: f64 = 0.01;

// ---------------------------------------------------------------------------------------------
// Reference functions.

/// Arithmetic-geometric mean of a and b.
fn agm(mut a: f64, mut b: f64) -> f64 {
    for _ in 0..60 {
        if (a - b).abs() <= 1e-16 * a {
            break;
        }
        (a, b) = (0.5 * (a + b), (a * b).sqrt());
    }
    0.5 * (a + b)
}

/// Complete elliptic integral of the first kind K(k), modulus k (Abramowitz & Stegun 17.6:
/// K(k) = pi / (2 AGM(1, sqrt(1 - k^2)))).
fn elliptic_k(k: f64) -> f64 {
    PI / (2.0 * agm(1.0, (1.0 - k * k).sqrt()))
}

/// Period of the plane pendulum of length r released from rest at theta0 (exact):
/// T = 4 sqrt(r / g) K(sin(theta0 / 2)) (e.g. Landau & Lifshitz, Mechanics, §11 problem 1;
/// A&S 17.2 for K).
fn pendulum_period(r: f64, g: f64, theta0: f64) -> f64 {
    4.0 * (r / g).sqrt() * elliptic_k((0.5 * theta0).sin())
}

/// Bessel functions of large real argument by Hankel's asymptotic expansion (DLMF 10.17.3 and
/// 10.17.4, A&S 9.2.5-9.2.10): with w = z - nu pi / 2 - pi / 4 and
/// a_k(nu) = (4nu^2 - 1)(4nu^2 - 9)...(4nu^2 - (2k-1)^2) / (k! 8^k),
///   J_nu(z) = sqrt(2 / (pi z)) (P cos w - Q sin w),  Y_nu(z) = sqrt(2 / (pi z)) (P sin w + Q cos w),
///   P = sum (-1)^k a_2k / z^2k,  Q = sum (-1)^k a_2k+1 / z^2k+1.
/// The series is summed until its terms stop falling or drop below 1e-17; for z >= 50 and
/// nu <= 1 the smallest term is far below 1e-16, so J and Y are good to round-off (checked
/// against mpmath in `bessel_functions_of_large_argument_match_mpmath`).
fn bessel_jy(nu: f64, z: f64) -> (f64, f64) {
    assert!(
        z >= 50.0,
        "the asymptotic expansion is used for z >= 50 only (z = {z})"
    );
    let mu = 4.0 * nu * nu;
    let (mut p, mut q) = (0.0, 0.0);
    let mut term: f64 = 1.0; // a_k(nu) / z^k, without the sign
    let mut last = f64::INFINITY;
    for k in 0..60usize {
        if term.abs() > last || term.abs() < 1e-17 {
            break;
        }
        last = term.abs();
        // (-1)^k a_2k / z^2k for even index, (-1)^k a_2k+1 / z^2k+1 for odd.
        let sign = if (k / 2) % 2 == 0 { 1.0 } else { -1.0 };
        if k % 2 == 0 {
            p += sign * term;
        } else {
            q += sign * term;
        }
        let j = (2 * k + 1) as f64;
        term *= (mu - j * j) / ((k + 1) as f64 * 8.0 * z);
    }
    let w = z - (0.5 * nu + 0.25) * PI;
    let s = (2.0 / (PI * z)).sqrt();
    (
        s * (p * w.cos() - q * w.sin()),
        s * (p * w.sin() + q * w.cos()),
    )
}

/// The exact swing of the linear pendulum of uniformly changing length r = r0 + v t,
///   r theta'' + 2 r' theta' + g theta = 0  <=>  (r theta)'' + (g / r) (r theta) = 0.
/// With r as the variable (d/dt = v d/dr) u = r theta solves v^2 u_rr + (g / r) u = 0, whose
/// solutions are u = sqrt(r) C_1(2 sqrt(g r) / |v|) (C_1 any cylinder function of order 1; the
/// equation w'' + (a / x) w = 0 has w = sqrt(x) C_1(2 sqrt(a x)), a = g / v^2; e.g. Brearley,
/// "The simple pendulum with uniformly changing string length", Proc. Edinburgh Math. Soc. 15
/// (1966)). Hence
///   theta = r^(-1/2) (c1 J1(z) + c2 Y1(z)),  z = 2 sqrt(g r) / |v|,
/// and, with dz/dr = z / (2 r) and C_1'(z) = C_0(z) - C_1(z) / z,
///   d theta / dr = r^(-3/2) ((z / 2) C_0(z) - C_1(z)),  theta' = v d theta / dr
///   = v r^(-3/2) (c1 ((z/2) J0 - J1) + c2 ((z/2) Y0 - Y1)).
/// (dz/dt = v dz/dr = sqrt(g) v / (|v| sqrt(r)).) `varying_length_reference_solves_its_equation`
/// checks theta and theta' against the equation by finite differences.
struct VaryingLengthPendulum {
    r0: f64,
    v: f64,
    g: f64,
    c: [f64; 2],
}

impl VaryingLengthPendulum {
    /// The two basis solutions (J and Y parts) at length r: (theta, theta').
    fn basis(&self, r: f64) -> [(f64, f64); 2] {
        let z = 2.0 * (self.g * r).sqrt() / self.v.abs();
        let (j0, y0) = bessel_jy(0.0, z);
        let (j1, y1) = bessel_jy(1.0, z);
        let a = r.powf(-0.5);
        let b = self.v * r.powf(-1.5);
        [
            (a * j1, b * (0.5 * z * j0 - j1)),
            (a * y1, b * (0.5 * z * y0 - y1)),
        ]
    }

    /// The solution with theta(0) = theta0, theta'(0) = rate0.
    fn new(r0: f64, v: f64, g: f64, theta0: f64, rate0: f64) -> Self {
        let mut s = Self {
            r0,
            v,
            g,
            c: [0.0; 2],
        };
        let [(a1, b1), (a2, b2)] = s.basis(r0);
        let det = a1 * b2 - a2 * b1;
        s.c = [
            (theta0 * b2 - a2 * rate0) / det,
            (a1 * rate0 - theta0 * b1) / det,
        ];
        s
    }

    /// (theta, theta') at time t.
    fn at(&self, t: f64) -> (f64, f64) {
        let [(a1, b1), (a2, b2)] = self.basis(self.r0 + self.v * t);
        (
            self.c[0] * a1 + self.c[1] * a2,
            self.c[0] * b1 + self.c[1] * b2,
        )
    }
}

// ---------------------------------------------------------------------------------------------
// Running the crane.

/// The rigid-support limit: E x 1e6, no damping, trolley (at mid-span) and gantry at rest,
/// constant cable length 5 m unless `rate0` says otherwise.
fn rigid(model: PayloadModel, angle: [f64; 2], rate: [f64; 2], rate0: f64) -> CraneParameters {
    let mut p = CraneParameters::default();
    p.portal.material.youngs_modulus *= 1e6;
    p.damping.ratio = 0.0;
    p.trolley.mode = MotionMode::None;
    p.trolley.start = 0.5 * p.portal.span;
    p.gantry.mode = MotionMode::None;
    p.hoist.rate0 = rate0;
    p.payload.model = model;
    p.payload.initial_angle = angle;
    p.payload.initial_rate = rate;
    p.solver.dt = H;
    p
}

/// Swing angles (theta_X, theta_Y) and their rates from the swing state (docs/specification.md §4:
/// theta_X = atan2(e_X, -e_Z), so theta_X' = (e_dX (-e_Z) + e_X e_dZ) / (e_X^2 + e_Z^2)).
fn angles_and_rates(swing: &Swing) -> ([f64; 2], [f64; 2]) {
    match *swing {
        Swing::Linear { theta, theta_d } => ([theta.x, theta.y], [theta_d.x, theta_d.y]),
        Swing::Nonlinear { e, e_d } => {
            let angle = |a: f64, a_d: f64| {
                (
                    a.atan2(-e.z),
                    (a_d * -e.z + a * e_d.z) / (a * a + e.z * e.z),
                )
            };
            let (x, xd) = angle(e.x, e_d.x);
            let (y, yd) = angle(e.y, e_d.y);
            ([x, y], [xd, yd])
        }
    }
}

#[derive(Clone, Copy, Debug)]
struct Sample {
    t: f64,
    theta: [f64; 2],
    rate: [f64; 2],
    swing: Swing,
    length: f64,
}

fn sample(crane: &Crane) -> Sample {
    let swing = crane.swing();
    let (theta, rate) = angles_and_rates(&swing);
    Sample {
        t: crane.time(),
        theta,
        rate,
        swing,
        length: crane.cable().length,
    }
}

/// Runs the crane from t = 0 to `t_end` in steps of H; the samples include t = 0.
fn run(p: &CraneParameters, t_end: f64) -> Vec<Sample> {
    let mut crane = Crane::new(p).unwrap();
    let steps = (t_end / H).round() as usize;
    let mut out = Vec::with_capacity(steps + 1);
    out.push(sample(&crane));
    for _ in 0..steps {
        crane.do_step(H).unwrap();
        assert!(
            !crane.outputs().flag_not_converged,
            "coupling did not converge at t = {}",
            crane.time()
        );
        out.push(sample(&crane));
    }
    out
}

/// Times where theta_X crosses zero after `after`, each located on the cubic Hermite interpolant
/// through (theta_X, theta_X') at the two samples around the sign change (bisection to round-off).
fn zero_crossings(samples: &[Sample], after: f64) -> Vec<f64> {
    let mut out = Vec::new();
    for w in samples.windows(2) {
        let (a, b) = (&w[0], &w[1]);
        if a.t < after || a.theta[0] == 0.0 || (a.theta[0] > 0.0) == (b.theta[0] > 0.0) {
            continue;
        }
        let h = b.t - a.t;
        let (f0, f1, d0, d1) = (a.theta[0], b.theta[0], a.rate[0] * h, b.rate[0] * h);
        let cubic = |s: f64| {
            let (s2, s3) = (s * s, s * s * s);
            (2.0 * s3 - 3.0 * s2 + 1.0) * f0
                + (s3 - 2.0 * s2 + s) * d0
                + (-2.0 * s3 + 3.0 * s2) * f1
                + (s3 - s2) * d1
        };
        let (mut lo, mut hi) = (0.0, 1.0);
        for _ in 0..60 {
            let mid = 0.5 * (lo + hi);
            if (cubic(mid) > 0.0) == (f0 > 0.0) {
                lo = mid;
            } else {
                hi = mid;
            }
        }
        out.push(a.t + 0.5 * (lo + hi) * h);
    }
    out
}

/// Period from successive zero crossings (half a period apart): twice the least-squares slope
/// of the crossing times against their index.
fn period(crossings: &[f64]) -> f64 {
    let n = crossings.len();
    assert!(n >= 4, "too few zero crossings ({n})");
    let mean_k = 0.5 * (n - 1) as f64;
    let mean_t = crossings.iter().sum::<f64>() / n as f64;
    let (mut sxy, mut sxx) = (0.0, 0.0);
    for (k, t) in crossings.iter().enumerate() {
        let dk = k as f64 - mean_k;
        sxy += dk * (t - mean_t);
        sxx += dk * dk;
    }
    2.0 * sxy / sxx
}

/// Measured swing period of a free, planar swing from rest at theta0 in the rigid limit.
fn measured_period(model: PayloadModel, theta0: f64, t_end: f64) -> f64 {
    let p = rigid(model, [theta0, 0.0], [0.0, 0.0], 0.0);
    let samples = run(&p, t_end);
    period(&zero_crossings(&samples, 0.0))
}

// ---------------------------------------------------------------------------------------------
// Checks of the reference functions themselves.

#[test]
fn reference_functions_match_mpmath() {
    // K(sin(theta0/2)) from mpmath 1.3 (ellipk(m) with m = k^2), 30 digits.
    for (deg, k_ref) in [
        (5.0, 1.571_544_296_786_805_5),
        (20.0, 1.582_842_804_338_350_7),
        (30.0, 1.598_142_002_112_540_1),
        (60.0, 1.685_750_354_812_596_0),
    ] {
        let k = elliptic_k((0.5 * f64::to_radians(deg)).sin());
        assert!((k - k_ref).abs() < 1e-15, "K at {deg} deg: {k} vs {k_ref}");
    }
    // J0, J1, Y0, Y1 from mpmath 1.3 (besselj, bessely at 30 digits).
    let table = [
        (
            50.0,
            [
                0.055_812_327_669_251_815,
                -0.097_511_828_125_175_138,
                -0.098_064_995_470_077_079,
                -0.056_795_668_562_014_768,
            ],
        ),
        (
            100.0,
            [
                0.019_985_850_304_223_122,
                -0.077_145_352_014_112_158,
                -0.077_244_313_365_083_152,
                -0.020_372_312_002_759_793,
            ],
        ),
        (
            280.0,
            [
                -0.044_145_694_735_156_164,
                0.017_943_296_475_089_393,
                0.018_022_099_087_823_417,
                0.044_177_947_336_290_362,
            ],
        ),
    ];
    for (z, [j0r, j1r, y0r, y1r]) in table {
        let (j0, y0) = bessel_jy(0.0, z);
        let (j1, y1) = bessel_jy(1.0, z);
        for (got, want) in [(j0, j0r), (j1, j1r), (y0, y0r), (y1, y1r)] {
            // 1e-10 relative to the envelope sqrt(2 / (pi z)).
            let scale = (2.0 / (PI * z)).sqrt();
            assert!(
                (got - want).abs() < 1e-10 * scale,
                "Bessel at z = {z}: {got} vs {want}"
            );
        }
        // Wronskian J1 Y0 - J0 Y1 = 2 / (pi z) (DLMF 10.5.2 with C_1' = C_0 - C_1 / z).
        let w = j1 * y0 - j0 * y1;
        assert!(
            (w * PI * z / 2.0 - 1.0).abs() < 1e-13,
            "Wronskian at z = {z}: {w}"
        );
    }
}

#[test]
fn varying_length_reference_solves_its_equation() {
    // The closed form of `VaryingLengthPendulum` against r theta'' + 2 r' theta' + g theta = 0
    // and against its own derivative, by central differences. theta' with step 1e-4 s:
    // truncation w^2 d^2 / 6 < 2e-8 relative (w^2 = g / r <= 9.81 s^-2 here). theta'' needs a
    // larger step, the Bessel values carry a round-off of ~3e-14 (the phase z ~ 280 has an
    // absolute error ~ 280 eps), so Richardson's extrapolation of second differences with
    // d = 5e-3 and 2d: truncation ~ w^4 d^4 / 90 ~ 1e-9, round-off ~ 3e-14 * 5 / (w d)^2 < 1e-8.
    let (r0, v, g) = (5.0, -0.05, 9.81);
    let s = VaryingLengthPendulum::new(r0, v, g, 0.05, 0.02);
    let (th0, w0) = s.at(0.0);
    assert!((th0 - 0.05).abs() < 1e-14 && (w0 - 0.02).abs() < 1e-14);
    let theta = |t: f64| s.at(t).0;
    let mut worst = [0.0f64; 2];
    for i in 1..80 {
        let t = i as f64;
        let r = r0 + v * t;
        let (th, w) = s.at(t);
        let d = 1e-4;
        let w_fd = (theta(t + d) - theta(t - d)) / (2.0 * d);
        let second = |d: f64| (theta(t + d) - 2.0 * th + theta(t - d)) / (d * d);
        let a_fd = (4.0 * second(5e-3) - second(1e-2)) / 3.0;
        let amp = (th * th + w * w * r / g).sqrt();
        worst[0] = worst[0].max((w_fd - w).abs() / (amp * (g / r).sqrt()));
        worst[1] = worst[1].max((r * a_fd + 2.0 * v * w + g * th).abs() / (g * amp));
    }
    println!(
        "varying-length reference: derivative error {:.2e}, equation residual {:.2e}",
        worst[0], worst[1]
    );
    assert!(worst[0] < 1e-7 && worst[1] < 1e-7, "{worst:?}");
}

// ---------------------------------------------------------------------------------------------
// 1. Periods in the rigid-support limit.

#[test]
fn rigid_support_nonlinear_and_linear_periods() {
    let g = CraneParameters::default().gravity;
    let r = 5.0;
    // ~10 periods (see the module comment for the sampling error).
    let t_end = 48.0;
    // Nonlinear: T = 4 sqrt(r/g) K(sin(theta0/2)) (exact plane pendulum).
    for deg in [5.0, 30.0, 60.0] {
        let theta0 = f64::to_radians(deg);
        let measured = measured_period(PayloadModel::Nonlinear, theta0, t_end);
        let exact = pendulum_period(r, g, theta0);
        let error = measured / exact - 1.0;
        println!("nonlinear {deg:>4} deg: period {measured:.9} s, exact {exact:.9} s, rel. error {error:.2e}");
        // Measured 1.4e-9, 1.5e-9, 1.9e-9: held to 5e-9.
        assert!(
            error.abs() < 5e-9,
            "nonlinear period at {deg} deg off by {error:e}"
        );
    }
    // Measured 1.4e-9, 1.5e-9, 1.9e-9 at 5, 30, 60 degrees (before the initial equilibrium
    // carried the released swing's cable force: -4.9e-7, -9.0e-6, -4.6e-5, from the frame's
    // Nyquist ringing). A light payload, which hardly loads the frame, gives the same.
    let mut p = rigid(
        PayloadModel::Nonlinear,
        [f64::to_radians(60.0), 0.0],
        [0.0, 0.0],
        0.0,
    );
    p.payload.mass = 0.01;
    let measured = period(&zero_crossings(&run(&p, t_end), 0.0));
    let error = measured / pendulum_period(r, g, f64::to_radians(60.0)) - 1.0;
    println!("nonlinear   60 deg, 0.01 kg payload: period {measured:.9} s, rel. error {error:.2e}");
    // Measured 2.1e-10.
    assert!(
        error.abs() < 1e-9,
        "light-payload period at 60 deg off by {error:e}"
    );
    // Linear model: T = 2 pi sqrt(r/g) whatever the amplitude.
    for deg in [5.0, 30.0, 60.0] {
        let measured = measured_period(PayloadModel::Linear, f64::to_radians(deg), t_end);
        let exact = 2.0 * PI * (r / g).sqrt();
        let error = measured / exact - 1.0;
        println!("linear    {deg:>4} deg: period {measured:.9} s, exact {exact:.9} s, rel. error {error:.2e}");
        // Measured 1.4e-9 at every amplitude.
        assert!(
            error.abs() < 5e-9,
            "linear period at {deg} deg off by {error:e}"
        );
    }
}

// ---------------------------------------------------------------------------------------------
// 2. Spherical pendulum: energy and vertical angular momentum.

/// Payload energy per unit mass relative to the hanging rest position, and vertical angular
/// momentum per unit mass about the suspension point, from the swing state: with a fixed
/// support and constant r the payload is at r e from the suspension point, moving at r e_d.
fn energy_and_momentum(s: &Sample, g: f64) -> (f64, f64) {
    let Swing::Nonlinear { e, e_d } = s.swing else {
        panic!("nonlinear model expected")
    };
    let r = s.length;
    let energy = 0.5 * r * r * e_d.norm_squared() + g * r * (e.z + 1.0);
    let momentum = r * r * (e.x * e_d.y - e.y * e_d.x);
    (energy, momentum)
}

/// Largest relative drifts of energy and L_z over `t_end` for a payload of mass `mass`.
fn spherical_drifts(mass: f64, t_end: f64) -> (f64, f64) {
    spherical_drifts_on(mass, t_end, 1e6)
}

/// The same on a frame whose Young's modulus is `stiffening` times the default.
fn spherical_drifts_on(mass: f64, t_end: f64, stiffening: f64) -> (f64, f64) {
    let mut p = rigid(
        PayloadModel::Nonlinear,
        [f64::to_radians(20.0), 0.0],
        [0.0, 0.3],
        0.0,
    );
    p.portal.material.youngs_modulus =
        CraneParameters::default().portal.material.youngs_modulus * stiffening;
    p.payload.mass = mass;
    let g = p.gravity;
    let samples = run(&p, t_end);
    let (e0, l0) = energy_and_momentum(&samples[0], g);
    let mut drift = (0.0f64, 0.0f64);
    for s in &samples {
        let (e, l) = energy_and_momentum(s, g);
        drift.0 = drift.0.max((e / e0 - 1.0).abs());
        drift.1 = drift.1.max((l / l0 - 1.0).abs());
    }
    println!(
        "spherical, m_P = {mass} kg, {t_end} s: E0 = {e0:.6} J/kg (above rest), Lz0 = {l0:.6} m^2/s; \
         max drift of E {:.2e}, of Lz {:.2e}",
        drift.0, drift.1
    );
    drift
}

#[test]
fn spherical_pendulum_conserves_energy_and_vertical_angular_momentum() {
    // A spherical pendulum on a fixed support conserves E = m (r^2 |e_d|^2 / 2 + g r e_Z) and
    // L_Z = m r^2 (e x e_d)_Z (gravity is vertical, the cable force central). The energy is
    // measured from the hanging rest position (E + m g r), which is the oscillation energy
    // (~12 x stricter than relative to |E|). Expected integration error: RK4 at w dt = 0.014
    // drifts ~ w t (w dt)^4 / 100 ~ 5e-8 over 100 s.
    //
    // The support is made rigid by a light payload (0.01 kg: the frame's load, and with it its
    // motion, is 4e4 times smaller than with 400 kg): the next test says why the 400 kg payload
    // is not used. Measured: 1.1e-9 (E) and 1.1e-9 (L_z), held to 5e-9.
    let (energy, momentum) = spherical_drifts(0.01, 100.0);
    assert!(energy < 5e-9, "energy drift {energy:e}");
    assert!(momentum < 5e-9, "angular momentum drift {momentum:e}");
}

#[test]
fn spherical_pendulum_with_the_default_payload_exchanges_energy_only_with_the_flexible_frame() {
    // The default 400 kg payload. The payload alone conserves E and L_z only on a rigid
    // support; the frame at E x 1e6 still gives a few nanometres under the varying cable force,
    // and the exchange with it shows as a drift of 1.9e-7 (E) and 1.1e-6 (L_z) over 100 s. It is
    // physical: it falls as 1/E (E x 1e8: 2.5e-9 and 1.1e-8, held to 1e-8 and 4e-8). (Before the initial equilibrium
    // carried the released swing's cable force, a Nyquist ringing of the frame drove it to
    // 1.2e-3 and 1.4e-3.)
    let flexible = spherical_drifts_on(400.0, 100.0, 1e6);
    let stiffer = spherical_drifts_on(400.0, 100.0, 1e8);
    assert!(stiffer.0 < 1e-8 && stiffer.1 < 4e-8, "{stiffer:?}");
    let ratio = flexible.1 / stiffer.1;
    assert!(
        (30.0..300.0).contains(&ratio),
        "L_z drift does not fall as 1/E: ratio {ratio}"
    );
}

// ---------------------------------------------------------------------------------------------
// 3. Hoisting at constant speed.

/// Largest deviation of theta_X from the Bessel solution over [0, t_end], relative to the largest
/// |theta| of the solution there.
fn hoisting_deviation(model: PayloadModel, theta0: f64, rate0: f64, t_end: f64) -> f64 {
    let v = -0.05;
    let p = rigid(model, [theta0, 0.0], [rate0, 0.0], v);
    let exact = VaryingLengthPendulum::new(p.hoist.length0, v, p.gravity, theta0, rate0);
    let samples = run(&p, t_end);
    let (mut worst, mut amplitude) = (0.0f64, 0.0f64);
    for s in &samples {
        assert!((s.length - (p.hoist.length0 + v * s.t)).abs() < 1e-9);
        let (theta, _) = exact.at(s.t);
        worst = worst.max((s.theta[0] - theta).abs());
        amplitude = amplitude.max(theta.abs());
    }
    println!(
        "hoisting {model:?}, theta0 {theta0}, rate0 {rate0}, {t_end} s (r {} -> {} m): \
         max |theta| {amplitude:.6}, max deviation / amplitude {:.3e}",
        p.hoist.length0,
        p.hoist.length0 + v * t_end,
        worst / amplitude
    );
    worst / amplitude
}

#[test]
fn hoisting_at_constant_speed_follows_the_bessel_solution() {
    // r theta'' + 2 r' theta' + g theta = 0, r = 5 m - 0.05 m/s t (docs/specification.md §4, linear model, no
    // support motion), exact solution `VaryingLengthPendulum`. 80 s: r from 5 m to 1 m, above the
    // 0.5 m minimum; the amplitude grows as r^(-3/4) (adiabatic invariant) to ~3.3 x.
    //
    // The swing starts from the hanging position with a rate (a push): then the linear model's
    // cable force at t = 0, (m g theta, -m g), equals the weight the frame is in equilibrium
    // under, so the stiff frame does not ring (the next test releases it from an angle).
    let w0 = (9.81f64 / 5.0).sqrt();
    let linear = hoisting_deviation(PayloadModel::Linear, 0.0, f64::to_radians(4.0) * w0, 80.0);
    // Measured 6.8e-7 of the amplitude: held to 3e-6.
    assert!(
        linear < 3e-6,
        "linear model off the Bessel solution by {linear:e} of the amplitude"
    );

    // The nonlinear model at 2 degrees: its frequency is lower by ~theta_a^2 / 16, a phase lag
    // that accumulates to theta_a0^2 sqrt(g) r0^(3/2) / (16 |v|) (1/r - 1/r0) with
    // theta_a = theta_a0 (r0/r)^(3/4): 0.7 % of the amplitude after 40 s (r = 3 m), 4 % after
    // 80 s. So 40 s, where the models must agree within 1 %.
    let nonlinear = hoisting_deviation(
        PayloadModel::Nonlinear,
        0.0,
        f64::to_radians(2.0) * w0,
        40.0,
    );
    assert!(
        nonlinear < 0.01,
        "nonlinear model off by {nonlinear:e} of the amplitude"
    );
}

#[test]
fn hoisting_released_from_an_angle_follows_the_bessel_solution() {
    // As above, released from rest at 5 degrees. This caught a real defect: the frame started
    // in equilibrium under the hanging weight only, not under the released swing's cable force
    // (its horizontal part m g theta0), so the stiff undamped frame rang at the Nyquist frequency
    // (contact acceleration +-17 m/s^2 alternating every step) and the linearly interpolated a_c
    // of the payload's RK4 turned that into a swing-angle zigzag A dt^2 / (6 r): 7.8e-4 of the
    // amplitude. The initial equilibrium now carries the initial cable force: 6.4e-7.
    let linear = hoisting_deviation(PayloadModel::Linear, f64::to_radians(5.0), 0.0, 80.0);
    // Measured 6.4e-7: held to 3e-6.
    assert!(
        linear < 3e-6,
        "linear model off the Bessel solution by {linear:e} of the amplitude"
    );
}

// ---------------------------------------------------------------------------------------------
// 4. Linear against nonlinear.

#[test]
fn linear_and_nonlinear_models_agree_for_small_swings_and_part_by_the_elliptic_amount() {
    // Below 2 degrees: the two models' theta_X over 45 s (10 periods) agree within 1 % of the
    // amplitude. The nonlinear period is longer by K(sin(theta0/2)) 2/pi - 1 = 7.6e-5 at 2
    // degrees, a phase lag of 2 pi x 10 x 7.6e-5 = 0.48 % after 10 periods: expected ~0.5 %.
    let theta0 = f64::to_radians(2.0);
    let t_end = 45.0;
    let lin = run(
        &rigid(PayloadModel::Linear, [theta0, 0.0], [0.0, 0.0], 0.0),
        t_end,
    );
    let non = run(
        &rigid(PayloadModel::Nonlinear, [theta0, 0.0], [0.0, 0.0], 0.0),
        t_end,
    );
    let worst = lin
        .iter()
        .zip(&non)
        .map(|(a, b)| (a.theta[0] - b.theta[0]).abs())
        .fold(0.0, f64::max);
    let predicted = 2.0
        * PI
        * (t_end / pendulum_period(5.0, 9.81, 0.0))
        * (2.0 / PI * elliptic_k((0.5 * theta0).sin()) - 1.0);
    println!(
        "2 deg: max |theta_lin - theta_nonlin| / theta0 = {:.3e} (phase-lag estimate {predicted:.3e})",
        worst / theta0
    );
    assert!(
        worst < 0.01 * theta0,
        "models differ by {:e} of the amplitude",
        worst / theta0
    );

    // 20 degrees: the ratio of the periods is the elliptic one, 2 K(sin 10 deg) / pi
    // (T = 4 sqrt(r/g) K against 2 pi sqrt(r/g)).
    let theta0 = f64::to_radians(20.0);
    let ratio = measured_period(PayloadModel::Nonlinear, theta0, 48.0)
        / measured_period(PayloadModel::Linear, theta0, 48.0);
    let exact = 2.0 / PI * elliptic_k((0.5 * theta0).sin());
    println!(
        "20 deg: period ratio nonlinear / linear {ratio:.9}, elliptic {exact:.9}, difference {:.2e}",
        exact - ratio
    );
    assert!(ratio > 1.0);
    // Measured 2.2e-11.
    assert!(
        (exact - ratio).abs() < 1e-10 * ratio,
        "ratio {ratio} vs {exact}"
    );
}

// ---------------------------------------------------------------------------------------------
// 5. The swing frequency rises as the cable shortens (the paper's 50 s case).

#[test]
fn swing_period_follows_the_shortening_cable_on_the_flexible_frame() {
    // docs/specification.md §9, figs. 13-14: planar frame (default E and damping), gantry at rest, 400 kg
    // nonlinear payload, trolley V1 of Table 1 (0 -> 12 m, 0.5 m/s^2 to 1 m/s, t = 0-2-12-14 s),
    // hoist at the default -0.05 m/s from 5 m, 50 s. After the trolley stops (14 s) the payload
    // swings freely on a shortening cable: each zero-crossing period (between crossings in the
    // same direction) must be within 3 % of 2 pi sqrt(r / g) at the middle of that period, and
    // the periods must fall. Measured: +2.5e-3 (r = 4.17 m) rising to +4.6e-3 (r = 2.61 m). The
    // corrections to 2 pi sqrt(r/g) that explain it: the amplitude (8.4 to 11.9 degrees, period
    // longer by ~theta^2/16 = 1.3e-3 to 2.7e-3) and the frame's sway compliance at the corner
    // (delta = m_P g / k = 10.9 mm, period longer by delta / (2 r) = 1.3e-3 to 2.1e-3); the
    // changing length adds only (r_d / (r w))^2 ~ 6e-5 (WKB).
    let mut p = CraneParameters::default();
    p.portal.planar = true;
    p.gantry.mode = MotionMode::None;
    p.payload.mass = 400.0;
    p.payload.model = PayloadModel::Nonlinear;
    p.trolley.mode = MotionMode::Trapezoid;
    p.trolley.start = 0.0;
    p.trolley.end = 12.0;
    p.trolley.max_speed = 1.0;
    p.trolley.acceleration = 0.5;
    p.trolley.deceleration = 0.5;
    p.trolley.start_time = 0.0;
    let (g, r0, v) = (p.gravity, p.hoist.length0, p.hoist.rate0);
    // The frame's horizontal compliance at the right corner, where the trolley stops: the cable's
    // horizontal pull m_P g theta deflects it quasi-statically (sway 3.87 Hz >> 0.3 Hz) by
    // delta theta with delta = m_P g / k, so the pendulum is effectively r + delta long.
    let portal = p.portal.build().unwrap();
    let matrices = StructuralMatrices::assemble(&portal.frame);
    let corner_x = portal
        .frame
        .free_index(Frame::global_dof(portal.corners[1], Dof::Ux))
        .unwrap();
    let mut load = vec![0.0; matrices.dim()];
    load[corner_x] = 1.0;
    let delta = p.payload.mass * g * solve_static(&matrices, &load).unwrap().q[corner_x];
    println!("sway compliance at the right corner: delta = m_P g / k = {delta:.5} m");
    let samples = run(&p, 50.0);
    let crossings = zero_crossings(&samples, 14.0);
    assert!(crossings.len() >= 16, "{} crossings", crossings.len());
    let mut last = f64::INFINITY;
    let mut worst = 0.0f64;
    for w in crossings.windows(3) {
        let period = w[2] - w[0];
        let mid = 0.5 * (w[0] + w[2]);
        let r = r0 + v * mid;
        let expected = 2.0 * PI * (r / g).sqrt();
        let error = period / expected - 1.0;
        let amplitude = samples
            .iter()
            .filter(|s| s.t >= w[0] && s.t <= w[2])
            .map(|s| s.theta[0].abs())
            .fold(0.0, f64::max);
        // The refined estimate: elliptic period at this amplitude on the effective length.
        let refined = pendulum_period(r + delta, g, amplitude);
        println!(
            "t {mid:7.3} s  r {r:.4} m  amplitude {:5.2} deg  period {period:.5} s  \
             2 pi sqrt(r/g) {expected:.5} s  error {error:+.2e}  vs 4 sqrt((r+delta)/g) K: {:+.2e}",
            amplitude.to_degrees(),
            period / refined - 1.0
        );
        worst = worst.max(error.abs());
        assert!(error.abs() < 0.03, "period at t = {mid} off by {error}");
        // Sharper: the residual is explained by the amplitude (elliptic period) and the sway
        // compliance; what is left (measured -1e-4 to -2.1e-4) is the amplitude estimate (the
        // largest |theta| in the window, while the amplitude grows ~4 % per period) and the
        // hoisting (WKB, (r_d / (r w))^2 ~ 6e-5).
        assert!(
            (period / refined - 1.0).abs() < 5e-4,
            "period at t = {mid} off the refined estimate by {}",
            period / refined - 1.0
        );
        assert!(period < last, "period did not fall at t = {mid}");
        last = period;
    }
    println!("worst relative period error {worst:.2e}");
}
