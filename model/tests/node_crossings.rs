//! The trolley's node crossings in the cruise (docs/model.md, *The contact interpolation*).
//!
//! The default move from 4.2 to 5.9 s: the trolley cruises at 2 m/s over the 0.4 m elements, a
//! crossing every 0.2 s (at t = 2 + 0.2 j), the gantry cruises too, no corner within 0.2 s. The
//! fourth differences of each force at the master's 10 ms against the reference's (an L-stable
//! integration at 1 ms of the specification's model, which has the same crossings): a
//! ringing the 10 ms step leaves after a crossing shows there as a decaying period-2
//! component, the crossing's own jump (the bending cubics' N'') in the samples around it.

mod support;

use gantry_crane_model::{CraneOutputs, CraneParameters};
use support::forces::FORCES;
use support::reference::Reference;
use support::scenarios::run;

const CRUISE: (f64, f64) = (4.2, 5.9);
const SAMPLE: f64 = 0.01;

/// The samples just after the trolley crossed a node of the top beam: its element changed
/// since the sample before (a crossing on a sample counts on it).
fn crossings(history: &[(f64, CraneOutputs)], p: &CraneParameters) -> Vec<usize> {
    let element_length = p.portal.span / p.portal.top_elements as f64;
    let element = |k: usize| (history[k].1.trolley_s / element_length + 1e-9).floor();
    (1..history.len())
        .filter(|&k| element(k) != element(k - 1))
        .collect()
}

/// Fourth differences x_k - 4 x_{k+1} + 6 x_{k+2} - 4 x_{k+3} + x_{k+4} of the stencils inside
/// the cruise; with `between`, only those that hold neither a crossing's sample nor the one
/// after it.
fn fourth_differences(x: &[f64], crossings: &[usize], between: bool) -> Vec<f64> {
    let first = (CRUISE.0 / SAMPLE).round() as usize;
    let last = (CRUISE.1 / SAMPLE).round() as usize - 4;
    (first..=last)
        .filter(|&k| !between || !crossings.iter().any(|&c| c + 1 >= k && c <= k + 4))
        .map(|k| x[k] - 4.0 * x[k + 1] + 6.0 * x[k + 2] - 4.0 * x[k + 3] + x[k + 4])
        .collect()
}

fn rms(d: &[f64]) -> f64 {
    (d.iter().map(|v| v * v).sum::<f64>() / d.len() as f64).sqrt()
}

fn largest(d: &[f64]) -> f64 {
    d.iter().fold(0.0f64, |m, v| m.max(v.abs()))
}

/// Per force: our fourth differences' RMS between the crossings and largest over the whole
/// cruise, each over the reference's.
fn cruise_content(smooth: bool) -> Vec<(&'static str, f64, f64)> {
    let reference = Reference::load("default.csv");
    let mut p = CraneParameters::default();
    p.options.smooth_contact = smooth;
    let history = run(&p, CRUISE.1 + 0.1, SAMPLE);
    let crossings = crossings(&history, &p);
    // The cruise at trolley.vmax: a crossing every element length's travel (20 samples at
    // 2 m/s over 0.4 m), on a sample.
    let period = p.portal.span / p.portal.top_elements as f64 / p.trolley.max_speed / SAMPLE;
    let inside: Vec<usize> = crossings
        .iter()
        .copied()
        .filter(|&c| c as f64 * SAMPLE > CRUISE.0 && (c as f64 * SAMPLE) < CRUISE.1)
        .collect();
    assert!(inside.len() >= 8, "{crossings:?}");
    assert!((period - period.round()).abs() < 1e-9, "{period}");
    let period = period.round() as usize;
    assert!(
        inside.windows(2).all(|w| w[1] - w[0] == period),
        "{crossings:?}"
    );
    FORCES
        .iter()
        .map(|&(column, pick)| {
            let ours: Vec<f64> = history.iter().map(|(_, o)| pick(o)).collect();
            let theirs = &reference.column(column)[..ours.len()];
            let between = rms(&fourth_differences(&ours, &crossings, true))
                / rms(&fourth_differences(theirs, &crossings, true));
            let whole = largest(&fourth_differences(&ours, &crossings, false))
                / largest(&fourth_differences(theirs, &crossings, false));
            println!(
                "smooth contact {smooth} {column:>8}: between crossings {between:.2} x, whole \
                 cruise {whole:.2} x the reference's"
            );
            (column, between, whole)
        })
        .collect()
}

#[test]
fn the_smooth_axial_contact_leaves_no_ringing_between_the_crossings() {
    // Measured between the crossings 2.12, 2.13, 1.13, 1.07, 0.44, 2.31, 0.99 (tension, f_Z,
    // R_X, R_Z, M_v, the drive forces): the 10 ms step's own error at 1e-7 of each peak,
    // 1.02-1.10 at solver.dt = 5 ms. Over the whole cruise 0.62, 0.64, 0.71, 1.18, 1.59, 0.36,
    // 0.96: R_Z and M_v as with the element's functions (1.80, 1.59), the bending cubics' jump
    // in the samples next to the crossing, which sample the jump a step apart from the
    // reference.
    for (column, between, whole) in cruise_content(true) {
        assert!(
            between < 2.5,
            "{column}: {between:.2} x between the crossings"
        );
        let allowed = if matches!(column, "RZ" | "Mv_C") {
            1.7
        } else {
            1.0
        };
        assert!(whole < allowed, "{column}: {whole:.2} x over the cruise");
    }
}

#[test]
fn the_elements_own_axial_functions_ring_after_every_crossing() {
    // The specification's contact functions: the axial share of the contact force, distributed
    // linearly over the element, kinks at every node, and the beam's stiff axial modes answer
    // with a period-2 ringing that decays over 10-15 steps: 196, 30 and 27 times the
    // reference's content between the crossings in the drive force, the tension and f_Z.
    let content = cruise_content(false);
    for column in ["driveT", "tension", "fZ"] {
        let between = content.iter().find(|c| c.0 == column).unwrap().1;
        assert!(
            between > 20.0,
            "{column}: {between:.2} x between the crossings"
        );
    }
}
