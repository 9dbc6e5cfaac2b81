//! Second-order convergence in dt of the coupled generalized-α–RK4 scheme (issue 3, check 6;
//! issue 13): runs at dt = 0.01, 0.005, 0.0025, 0.00125 against a dt = 0.0003 run; the order is
//! the least-squares slope of log(max error) against log(dt).

mod support;

use gantry_crane_model::parameters::MotionMode;
use gantry_crane_model::{CraneOutputs, CraneParameters};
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

type Pick = fn(&CraneOutputs) -> f64;

/// Fitted orders of the named outputs over [0, duration], sampled every 0.01 s, for the runs
/// at `dts` against one at `truth_dt`.
fn orders_at(
    p: &CraneParameters,
    duration: f64,
    dts: &[f64],
    truth_dt: f64,
    picks: &[(&str, Pick)],
) -> Vec<f64> {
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
            let order = fitted_order(dts, &errors);
            println!("{name}: max errors {errors:?}, fitted order {order:.3}");
            order
        })
        .collect()
}

fn orders(p: &CraneParameters, duration: f64, picks: &[(&str, Pick)]) -> Vec<f64> {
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
    assert!(o[0] >= 1.9 && o[1] >= 1.9, "{o:?}");
    // theta_X's error is tiny (1e-7 rad) and not monotone there.
    assert!(o[2] >= 1.8, "{o:?}");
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
        println!("rhoInf {rho_inf}: orders {o:?}");
        assert!(o.iter().all(|&v| v >= 1.8), "rhoInf {rho_inf}: {o:?}");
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
    assert!(o.iter().all(|&v| v >= 1.9), "{o:?}");
}

#[test]
fn braking_moving_mass_converges_at_second_order() {
    // docs/specification.md §9, fig. 8: 500 kg, 9 m/s, 900 m/s^2 braking to rest at L/2. The 10 ms pulse
    // excites modes with w tau ~ pi; the asymptotic dt^2 regime starts once dt resolves it
    // (dt <= tau / 8): at dt = 0.01..0.00125 z_C's error after the pulse still falls only by
    // about 3.1 per halving (order 1.6); from 0.00125 down it falls by 3.9 to 4.15. (With a
    // 0.1 s braking, 90 m/s^2, the ratios are 4.0 already at dt = 0.005.)
    let p = braking_mass(500.0);
    assert_eq!(p.trolley.mode, MotionMode::ConstantSpeedThenStop);
    let picks: [(&str, Pick); 2] = [("z_C", |o| o.midspan_z), ("x_C", |o| o.midspan_x)];
    let o = orders_at(&p, 1.2, &[0.00125, 0.000625, 0.0003125], 0.00005, &picks);
    assert!(o.iter().all(|&v| v >= 1.9), "{o:?}");
    // At the coarse steps it converges still, faster than first order (docs/specification.md §7: without
    // the cuts at the pulse's corners and the node crossings it drops to first order).
    let o = orders(&p, 1.2, &picks);
    assert!(o.iter().all(|&v| v >= 1.5), "{o:?}");
}
