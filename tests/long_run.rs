//! The long run of issue 6 in its bounded form (docs/guard-rails.md): ten minutes of simulated
//! time under a seeded random drive signal, then a stop at rest, through the in-process model
//! (which exposes the energy) and, in lockstep, the real cdylib through its C API, whose every
//! output must be bit-identical. `scripts/long-run` runs the full hour in a release build.

mod common;
mod support;

use common::*;
use support::long_run;

#[test]
fn ten_minutes_of_random_drive_keep_flags_energy_and_equilibrium_and_the_fmu_agrees() {
    let fmu = Fmu::load();
    let inst = fmu.instantiate("long run");
    assert_eq!(
        inst.set_integer(
            &[vr("trolley.mode"), vr("gantry.mode"), vr("hoist.mode")],
            &[3, 0, 1]
        ),
        OK
    );
    let p = long_run::parameters();
    assert_eq!(
        inst.set_real(
            &[vr("trolley.s0"), vr("hoist.length0"), vr("hoist.minLength")],
            &[p.trolley.start, p.hoist.length0, p.hoist.min_length]
        ),
        OK
    );
    inst.initialize();
    let inputs = [
        vr("trolley.accelerationIn"),
        vr("gantry.accelerationIn"),
        vr("hoist.accelerationIn"),
    ];
    let mut fmu_messages = 0;
    let start = std::time::Instant::now();
    let report = long_run::run(7, 600.0, |k, u, crane| {
        let values = [
            u.trolley_acceleration,
            u.gantry_acceleration,
            u.hoist_acceleration,
        ];
        assert_eq!(inst.set_real(&inputs, &values), OK);
        assert_eq!(inst.do_step(k as f64 * long_run::H, long_run::H), OK);
        assert_eq!(output_bits(&inst), model_output_bits(crane), "step {k}");
        // The 213 station displacements (q read at fixed points) every 100th step.
        if k % 100 == 0 {
            assert_eq!(station_bits(&inst), model_station_bits(crane), "step {k}");
        }
        fmu_messages += inst.log.take().len();
    });
    report.print(start.elapsed());
    long_run::check(&report).unwrap();
    let model_messages =
        report.end_stop_messages + report.slack_messages + report.min_length_messages;
    assert_eq!(
        fmu_messages, model_messages,
        "the FMU logs what the model reports"
    );
}
