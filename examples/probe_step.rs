use gantry_crane::model::assembly::StructuralMatrices;
use gantry_crane::model::contact::{BeamLine, Travel};
use gantry_crane::model::damping::Rayleigh;
use gantry_crane::model::newmark::{Newmark, NewmarkParameters, StructuralState};
use gantry_crane::model::structures::PortalParameters;
use nalgebra::{Matrix3, Vector3};
use std::sync::Arc;
use std::time::Instant;
fn main() {
    let portal = PortalParameters::default().build().unwrap();
    let line = BeamLine::new(&portal.frame, &portal.top_beam).unwrap();
    let m = Arc::new(StructuralMatrices::assemble(&portal.frame));
    let n = m.dim();
    let mut nm = Newmark::new(
        m.clone(),
        Rayleigh {
            alpha_m: 0.1,
            beta_k: 1e-3,
        },
        NewmarkParameters::default(),
    )
    .unwrap();
    let mut st = StructuralState::at_rest(n);
    let zero = vec![0.0; n];
    let inertia = Matrix3::identity() * 410.0;
    let force = Vector3::new(0.0, 0.0, -4000.0);
    let cp = line.contact_point(3.0, Travel::Forward);
    let (mut tc, mut tp, mut tr, mut tf) = (0.0, 0.0, 0.0, 0.0);
    let reps = 20000;
    let mut x = vec![0.0; n];
    let mut y = vec![0.0; n];
    let t = Instant::now();
    for _ in 0..reps {
        m.pattern
            .mul_vec_add_pair(&m.mass, &zero, &m.stiffness, &x, &mut y);
    }
    let tm = t.elapsed().as_secs_f64();
    x[0] = 1.0;
    for i in 0..reps {
        let t = Instant::now();
        let cp2 = line.contact_point(3.0 + 1e-6 * (i % 2) as f64, Travel::Forward);
        tc += t.elapsed().as_secs_f64();
        let t = Instant::now();
        nm.prepare(&st, 0.01, &zero, Some(&cp.shape)).unwrap();
        tp += t.elapsed().as_secs_f64();
        let t = Instant::now();
        let r = nm.point_response(&inertia, &force);
        tr += t.elapsed().as_secs_f64();
        let t = Instant::now();
        nm.finish(&mut st, &r.force);
        tf += t.elapsed().as_secs_f64();
        std::hint::black_box(cp2);
    }
    let us = |x: f64| x * 1e6 / reps as f64;
    println!(
        "contact {:.2} prepare {:.2} response {:.2} finish {:.2} pair-matvec {:.2} (us)",
        us(tc),
        us(tp),
        us(tr),
        us(tf),
        us(tm)
    );
}
