//! Structural-core benchmark (issue 2): assembly, factorisation, eigen solve and one GeneralizedAlpha
//! step with the rank-3 point inertia, for the default 414-DOF frame and meshes 4x and 10x
//! finer. Prints medians; run with `cargo bench --bench structure`.

use std::hint::black_box;
use std::sync::Arc;
use std::time::{Duration, Instant};

use gantry_crane::model::dynamics::damping::Rayleigh;
use gantry_crane::model::dynamics::generalized_alpha::{
    GeneralizedAlpha, GeneralizedAlphaParameters, StructuralState,
};
use gantry_crane::model::dynamics::modal::lowest_modes;
use gantry_crane::model::moving_contact::contact::{BeamLine, Travel};
use gantry_crane::model::structure::assembly::StructuralMatrices;
use gantry_crane::model::structure::structures::PortalParameters;
use nalgebra::{Matrix3, Vector3};

/// Median wall time of `f` over `runs` runs (after one warm-up run).
fn median(runs: usize, mut f: impl FnMut()) -> Duration {
    f();
    let mut times: Vec<Duration> = (0..runs)
        .map(|_| {
            let t = Instant::now();
            f();
            t.elapsed()
        })
        .collect();
    times.sort();
    times[runs / 2]
}

fn micros(d: Duration) -> f64 {
    d.as_secs_f64() * 1e6
}

fn main() {
    let cores = std::thread::available_parallelism().map_or(1, |n| n.get());
    println!(
        "structural core benchmark: medians, release build, {cores} cores, single-threaded code"
    );
    println!(
        "{:>6} {:>6} {:>12} {:>14} {:>12} {:>14} {:>14} {:>12}",
        "mesh",
        "DOFs",
        "assembly",
        "factorisation",
        "eigen (2)",
        "setup total",
        "step (rank 3)",
        "step/DOF"
    );
    for refinement in [1usize, 4, 10] {
        let params = PortalParameters {
            top_elements: 30 * refinement,
            leg_elements: 20 * refinement,
            ..Default::default()
        };
        let portal = params.build().unwrap();
        let runs = if refinement == 10 { 5 } else { 21 };
        let assembly = median(runs, || {
            black_box(StructuralMatrices::assemble(&portal.frame));
        });
        let matrices = Arc::new(StructuralMatrices::assemble(&portal.frame));
        let n = matrices.dim();
        let eigen = median(runs, || {
            black_box(lowest_modes(&matrices, 2).unwrap());
        });
        let modes = lowest_modes(&matrices, 2).unwrap();
        let damping =
            Rayleigh::fit_equal(modes.angular_frequency(0), modes.angular_frequency(1), 0.03)
                .unwrap();
        let dt = 0.01;
        let state = StructuralState::at_rest(n);
        let zero = vec![0.0; n];
        // Analysis (AMD, symbolic), mass factor and the first K_eff factor.
        let factorisation = median(runs, || {
            let mut nm = GeneralizedAlpha::new(
                matrices.clone(),
                damping,
                GeneralizedAlphaParameters::default(),
            )
            .unwrap();
            nm.prepare(&state, dt, &zero, None).unwrap();
            black_box(nm);
        });

        let line = BeamLine::new(&portal.frame, &portal.top_beam).unwrap();
        let mut newmark = GeneralizedAlpha::new(
            matrices.clone(),
            damping,
            GeneralizedAlphaParameters::default(),
        )
        .unwrap();
        let mut state = StructuralState::at_rest(n);
        let inertia =
            Matrix3::identity() * 10.0 + Matrix3::from_diagonal(&Vector3::new(0.0, 0.0, 400.0));
        let force = Vector3::new(0.0, 0.0, -410.0 * 9.81);
        let steps = 2000;
        let mut s = 0.0;
        let step = median(runs, || {
            for _ in 0..steps {
                s = (s + 0.003) % 12.0;
                let cp = line.contact_point(s, Travel::Forward);
                newmark.prepare(&state, dt, &zero, Some(&cp.shape)).unwrap();
                let r = newmark.point_response(&inertia, &force);
                newmark.finish(&mut state, &r.force);
            }
        }) / steps as u32;
        let setup = assembly + eigen + factorisation;
        println!(
            "{:>5}x {:>6} {:>10.0}us {:>12.0}us {:>10.0}us {:>12.2}ms {:>12.2}us {:>10.2}ns",
            refinement,
            n,
            micros(assembly),
            micros(factorisation),
            micros(eigen),
            setup.as_secs_f64() * 1e3,
            micros(step),
            micros(step) * 1e3 / n as f64
        );
    }
    println!("step = contact-point search + load (K, M products) + 1 sparse solve + Woodbury 3x3 on cached K_eff^-1 columns + state update; dt = 0.01 s");
}
