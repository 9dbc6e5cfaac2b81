//! Second-order convergence in dt of the coupled generalized-α–RK4 scheme (issue 3, check 6;
//! issue 13): runs at dt = 0.01, 0.005, 0.0025, 0.00125 against a dt = 0.0003 run; the order is
//! the least-squares slope of log(max error) against log(dt).

mod support;

use gantry_crane_model::parameters::MotionMode;
use gantry_crane_model::CraneParameters;
use support::forces::Pick;
use support::scenarios::{braking_mass, planar_without_gantry, run, table1};

const DTS: [f64; 4] = [0.01, 0.005, 0.0025, 0.00125];

/// Least-squares slope of log e against log dt.
fn fitted_order(dts: &[f64], errors: &[f64]) -> f64 {
    let xs: Vec<f64> = dts.iter().map(|d| d.ln()).collect();
    let ys: Vec<f64> = errors.iter().map(|e| e.ln()).collect();
    let n = xs.len() as f64;
    let (mx, my) = (xs.iter().sum::<f64>() / n, ys.iter().sum::<f64>() / n);
    let sxy: f64 = xs.iter().zip(&ys).map(|(x, y)| (x - mx) * (y - my)).sum();
    let sxx: f64 = xs.iter().map(|x| (x - mx).powi(2)).sum();
    sxy / sxx
}

/// Convergence of one output: its largest error at each dt against the finest run.
#[derive(Debug)]
struct Convergence {
    errors: Vec<f64>,
    /// The least-squares order over all dts.
    fitted: f64,
    /// The order between the two finest dts.
    finest: f64,
}

impl Convergence {
    /// Second order as the settling windows after the corners leave it (docs/model.md): they
    /// refine a share of the steps that falls with dt (a window lasts 0.15 s at 10 and 5 ms,
    /// 31 ms at 1.25 ms), so they take most off the coarse runs' errors and the fitted order
    /// over all dts drops below 2 (the default's z_C: 1.55, errors 7.6e-7 to 3.0e-8; 1.97,
    /// 1.86e-6 to 3.1e-8, without windows). The order that tells is the asymptotic one,
    /// between the two finest dts, where the windows have shrunk to a step or two.
    fn assert_second_order(&self, order: f64, what: &str) {
        assert!(
            self.finest >= order,
            "{what}: order {:.3} between the finest dts (fitted {:.3}), errors {:?}",
            self.finest,
            self.fitted,
            self.errors
        );
    }
}

/// Convergence of the named outputs over [0, duration], sampled every 0.01 s, for the runs at
/// `dts` against one at `truth_dt`.
fn orders_at(
    p: &CraneParameters,
    duration: f64,
    dts: &[f64],
    truth_dt: f64,
    picks: &[(&str, Pick)],
) -> Vec<Convergence> {
    let mut fine = *p;
    fine.solver.dt = truth_dt;
    let truth = run(&fine, duration, 0.01);
    let runs: Vec<_> = dts
        .iter()
        .map(|&dt| {
            let mut q = *p;
            q.solver.dt = dt;
            run(&q, duration, 0.01)
        })
        .collect();
    picks
        .iter()
        .map(|(name, pick)| {
            let errors: Vec<f64> = runs
                .iter()
                .map(|r| {
                    r.iter()
                        .zip(&truth)
                        .map(|((_, a), (_, b))| (pick(a) - pick(b)).abs())
                        .fold(0.0, f64::max)
                })
                .collect();
            let fitted = fitted_order(dts, &errors);
            let n = errors.len();
            let finest = (errors[n - 2] / errors[n - 1]).ln() / (dts[n - 2] / dts[n - 1]).ln();
            println!("{name}: max errors {errors:?}, fitted order {fitted:.3}, finest {finest:.3}");
            Convergence {
                errors,
                fitted,
                finest,
            }
        })
        .collect()
}

fn orders(p: &CraneParameters, duration: f64, picks: &[(&str, Pick)]) -> Vec<Convergence> {
    orders_at(p, duration, &DTS, 0.0003, picks)
}

#[test]
fn default_3d_scenario_converges_at_second_order() {
    let o = orders(
        &CraneParameters::default(),
        14.0,
        &[
            ("z_C", |o| o.midspan_z),
            ("y_C", |o| o.midspan_y),
            ("theta_X", |o| o.payload_theta_x),
        ],
    );
    for (c, what) in o.iter().zip(["z_C", "y_C", "theta_X"]) {
        // theta_X's error is tiny, 1.2e-8 rad at the finest.
        c.assert_second_order(1.9, what);
    }
}

#[test]
fn the_coupled_scenario_converges_at_second_order_at_the_ends_of_the_rho_inf_range() {
    // solver.rhoInf = 0 (the most dissipative) and 1 (the paper's average-acceleration rule):
    // the default scenario's first 9 s, through the trolley's stop.
    for rho_inf in [0.0, 1.0] {
        let mut p = CraneParameters::default();
        p.solver.rho_inf = rho_inf;
        let o = orders(
            &p,
            9.0,
            &[
                ("z_C", |o| o.midspan_z),
                ("y_C", |o| o.midspan_y),
                ("theta_X", |o| o.payload_theta_x),
            ],
        );
        for (c, what) in o.iter().zip(["z_C", "y_C", "theta_X"]) {
            c.assert_second_order(1.8, &format!("rhoInf {rho_inf} {what}"));
        }
    }
}

#[test]
fn moving_mass_with_profile_v3_converges_at_second_order() {
    // docs/specification.md §9, fig. 9: planar, 500 kg moving mass, no payload, Table 1 V3.
    let mut p = planar_without_gantry();
    p.payload.mass = 0.0;
    p.trolley_mass = 500.0;
    p.trolley = table1(3);
    let o = orders(
        &p,
        8.0,
        &[("z_C", |o| o.midspan_z), ("x_C", |o| o.midspan_x)],
    );
    assert!(o.iter().all(|c| c.fitted >= 1.9), "{o:?}");
    for (c, what) in o.iter().zip(["z_C", "x_C"]) {
        c.assert_second_order(1.9, what);
    }
}

#[test]
fn braking_moving_mass_converges_at_second_order() {
    // docs/specification.md §9, fig. 8: 500 kg, 9 m/s, 900 m/s^2 braking to rest at L/2. The 10 ms pulse
    // excites modes with w tau ~ pi; the asymptotic dt^2 regime starts once dt resolves it
    // (dt <= tau / 8): at dt = 0.01..0.00125 z_C's error after the pulse still fell only by
    // about 3.1 per halving before the settling windows (order 1.6), from 0.00125 down by 3.9
    // to 4.15. (With a 0.1 s braking, 90 m/s^2, the ratios are 4.0 already at dt = 0.005.)
    // That is the plain step's (solver.periodCorrection = false). The period correction
    // changes the dt^2 term's constant, not the order: it takes the sways' period error out,
    // so what is left after the pulse is the pulse's own error and the correction's opposite
    // share, which partly cancel down to dt = 40 us (x_C's largest error falls by 5.3, 1.1 and
    // 1.5 per halving from 0.3 ms, by 4.0 for the plain step); its errors are held to at most
    // the plain step's at every dt instead.
    let mut plain = braking_mass(500.0);
    assert_eq!(plain.trolley.mode, MotionMode::ConstantSpeedThenStop);
    plain.solver.period_correction = false;
    let picks: [(&str, Pick); 2] = [("z_C", |o| o.midspan_z), ("x_C", |o| o.midspan_x)];
    let fine = [0.00125, 0.000625, 0.0003125];
    let o = orders_at(&plain, 1.2, &fine, 0.00005, &picks);
    for (c, what) in o.iter().zip(["z_C", "x_C"]) {
        c.assert_second_order(1.9, what);
    }
    let corrected = orders_at(&braking_mass(500.0), 1.2, &fine, 0.00005, &picks);
    for ((c, p), what) in corrected.iter().zip(&o).zip(["z_C", "x_C"]) {
        for (e, e_plain) in c.errors.iter().zip(&p.errors) {
            assert!(
                e <= e_plain,
                "{what}: {:?} against the plain step's {:?}",
                c.errors,
                p.errors
            );
        }
    }
    // At the coarse steps it converges still, faster than first order (docs/specification.md
    // §7: without the cuts at the pulse's corners and the node crossings it drops to first
    // order).
    for p in [plain, braking_mass(500.0)] {
        let o = orders(&p, 1.2, &picks);
        assert!(o.iter().all(|c| c.fitted >= 1.5), "{o:?}");
    }
}
