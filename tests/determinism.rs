//! Determinism through the real cdylib (docs/guard-rails.md): the same inputs give bit-identical
//! outputs across runs, instances, threads, fmi2Reset, and a save/restore (fmi2GetFMUstate /
//! fmi2SetFMUstate, and fmi2SerializeFMUstate / fmi2DeSerializeFMUstate into this or another
//! instance) at any step, under the long run's random signal on trolley and hoist.

mod common;
mod support;

use common::*;
use support::long_run;

/// Inputs of the long run's random signal (trolley and hoist) for `n` steps, with the model's
/// outputs after each.
fn recorded(seed: u64, n: usize) -> (Vec<[f64; 3]>, Vec<gantry_crane::model::CraneOutputs>) {
    let (mut inputs, mut outputs) = (Vec::new(), Vec::new());
    long_run::run(seed, n as f64 * long_run::H, |k, u, crane| {
        if k < n {
            inputs.push([
                u.trolley_acceleration,
                u.gantry_acceleration,
                u.hoist_acceleration,
            ]);
            outputs.push(*crane.outputs());
        }
    });
    (inputs, outputs)
}

fn prepared<'a>(fmu: &'a Fmu, name: &str) -> Instance<'a> {
    let inst = fmu.instantiate(name);
    configure(&inst);
    inst.initialize();
    inst
}

fn configure(inst: &Instance) {
    let modes = [vr("trolley.mode"), vr("gantry.mode"), vr("hoist.mode")];
    assert_eq!(inst.set_integer(&modes, &[3, 0, 1]), OK);
    let p = long_run::parameters();
    let names = [vr("trolley.s0"), vr("hoist.length0"), vr("hoist.minLength")];
    let values = [p.trolley.start, p.hoist.length0, p.hoist.min_length];
    assert_eq!(inst.set_real(&names, &values), OK);
}

fn step(inst: &Instance, k: usize, u: &[f64; 3]) -> Vec<u64> {
    let names = [
        vr("trolley.accelerationIn"),
        vr("gantry.accelerationIn"),
        vr("hoist.accelerationIn"),
    ];
    assert_eq!(inst.set_real(&names, u), OK);
    // The master's clock t = k H, as in long_run::run; the FMU's time after the last step,
    // (k - 1) H + H, differs from it only by rounding.
    let t = time(k);
    assert!((inst.real_status(2).1 - t).abs() < 1e-12, "step {k}");
    assert_eq!(inst.do_step(t, long_run::H), OK, "{:?}", inst.log.take());
    output_bits(inst)
}

/// The FMU's time before step k, accumulated as the FMU does.
fn time(k: usize) -> f64 {
    k as f64 * long_run::H
}

fn replay(inst: &Instance, inputs: &[[f64; 3]]) -> Vec<Vec<u64>> {
    inputs
        .iter()
        .enumerate()
        .map(|(k, u)| step(inst, k, u))
        .collect()
}

const STEPS: usize = 2000;

#[test]
fn runs_instances_reset_and_threads_give_bit_identical_outputs() {
    let (inputs, _) = recorded(11, STEPS);
    let fmu = Fmu::load();
    let a = prepared(&fmu, "a");
    let first = replay(&a, &inputs);
    let b = prepared(&fmu, "b");
    assert_eq!(replay(&b, &inputs), first, "a second instance");
    assert_eq!(a.reset(), OK);
    configure(&a);
    a.initialize();
    assert_eq!(
        replay(&a, &inputs),
        first,
        "the same instance after fmi2Reset"
    );
    let threads: Vec<_> = std::thread::scope(|scope| {
        let handles: Vec<_> = (0..4)
            .map(|k| {
                let (fmu, inputs) = (&fmu, &inputs);
                scope.spawn(move || replay(&prepared(fmu, &format!("thread {k}")), inputs))
            })
            .collect();
        handles.into_iter().map(|h| h.join().unwrap()).collect()
    });
    for (k, r) in threads.iter().enumerate() {
        assert_eq!(r, &first, "thread {k}");
    }
}

#[test]
fn the_fmu_equals_the_in_process_model_bit_for_bit() {
    let (inputs, outputs) = recorded(12, STEPS);
    let fmu = Fmu::load();
    let inst = prepared(&fmu, "fmu");
    let crane = gantry_crane::model::Crane::new(&long_run::parameters()).unwrap();
    let mut crane = crane;
    for (k, u) in inputs.iter().enumerate() {
        let bits = step(&inst, k, u);
        let _ = crane.set_inputs(gantry_crane::model::CraneInputs {
            trolley_acceleration: u[0],
            gantry_acceleration: u[1],
            hoist_acceleration: u[2],
            ..gantry_crane::model::CraneInputs::default()
        });
        crane.do_step_from(time(k), long_run::H).unwrap();
        assert_eq!(crane.outputs(), &outputs[k], "the model replays itself");
        assert_eq!(bits, model_output_bits(&crane), "step {k}");
    }
}

#[test]
fn a_save_and_restore_at_every_seventh_step_replays_bit_for_bit() {
    let (inputs, _) = recorded(13, STEPS);
    let fmu = Fmu::load();
    let reference = replay(&prepared(&fmu, "reference"), &inputs);
    let inst = prepared(&fmu, "saved");
    let other = fmu.instantiate("other");
    let (mut state, mut copy, mut foreign): (State, State, State) = (
        std::ptr::null_mut(),
        std::ptr::null_mut(),
        std::ptr::null_mut(),
    );
    let ahead = 5;
    let mut checked = 0;
    for k in 0..STEPS {
        if k % 7 == 0 && k + ahead <= STEPS {
            // Save, run ahead, come back by each route, and check the same future each time.
            assert_eq!(inst.get_state(&mut state), OK);
            let (s, bytes) = inst.serialize(state);
            assert_eq!(s, OK);
            let future = &reference[k..k + ahead];
            let run_ahead = |i: &Instance| -> Vec<Vec<u64>> {
                (k..k + ahead).map(|j| step(i, j, &inputs[j])).collect()
            };
            assert_eq!(run_ahead(&inst), future, "from step {k}");
            assert_eq!(inst.set_state(state), OK);
            assert_eq!(run_ahead(&inst), future, "after fmi2SetFMUstate at {k}");
            assert_eq!(inst.deserialize(&bytes, &mut copy), OK);
            assert_eq!(inst.set_state(copy), OK);
            assert_eq!(run_ahead(&inst), future, "after deserialize at {k}");
            assert_eq!(other.deserialize(&bytes, &mut foreign), OK);
            assert_eq!(other.set_state(foreign), OK, "{:?}", other.log.take());
            assert_eq!(run_ahead(&other), future, "in another instance from {k}");
            assert_eq!(inst.set_state(state), OK);
            checked += 1;
        }
        assert_eq!(step(&inst, k, &inputs[k]), reference[k], "step {k}");
    }
    assert!(checked > 280, "{checked} restore points");
    for (i, s) in [
        (&inst, &mut state),
        (&inst, &mut copy),
        (&other, &mut foreign),
    ] {
        assert_eq!(i.free_state(s), OK);
    }
}
