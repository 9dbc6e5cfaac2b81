//! FMU states through the real cdylib (get, set, free, serialize, deserialize: exact replay,
//! also in another instance; corrupted, truncated, foreign and stale states refused), and
//! many instances in parallel threads agreeing with one.

mod common;

use std::ffi::c_void;

use common::*;

const H: f64 = 0.01;

fn initialized<'a>(fmu: &'a Fmu, name: &str) -> Instance<'a> {
    let inst = fmu.instantiate(name);
    assert_eq!(inst.set_integer(&[vr("trolley.mode")], &[3]), OK);
    inst.initialize();
    inst
}

/// A reproducible input signal so that the state includes inputs that matter.
fn drive(inst: &Instance, k: usize) {
    let a = ((k as f64) * 0.37).sin() * 0.5;
    assert_eq!(inst.set_real(&[vr("trolley.accelerationIn")], &[a]), OK);
}

/// Steps k0 .. k0 + n at the master's times t = k H (the FMU steps from the point it is given,
/// so a replay must name the same times, bit for bit, to reproduce a run bit for bit).
fn run_driven(inst: &Instance, k0: usize, n: usize) -> Vec<Vec<u64>> {
    (0..n)
        .map(|k| {
            drive(inst, k0 + k);
            let t = (k0 + k) as f64 * H;
            assert_eq!(inst.do_step(t, H), OK, "{:?}", inst.log.take());
            output_bits(inst)
        })
        .collect()
}

#[test]
fn the_drive_input_reaches_the_model() {
    // Otherwise the replays below would prove less than they claim.
    let fmu = Fmu::load();
    let driven = initialized(&fmu, "driven");
    let idle = initialized(&fmu, "idle");
    let a = run_driven(&driven, 0, 20);
    let b = run(&idle, 0.0, H, 20);
    assert_ne!(a.last(), b.last());
}

#[test]
fn get_and_set_state_replays_bit_for_bit() {
    let fmu = Fmu::load();
    let inst = initialized(&fmu, "replay");
    run_driven(&inst, 0, 20);
    let mut state: State = std::ptr::null_mut();
    assert_eq!(inst.get_state(&mut state), OK);
    assert!(!state.is_null());
    let t = inst.real_status(2).1;
    let first = run_driven(&inst, 20, 30);
    assert_eq!(inst.set_state(state), OK);
    assert_eq!(inst.real_status(2).1.to_bits(), t.to_bits());
    assert_eq!(run_driven(&inst, 20, 30), first);
    // Reusing the handle overwrites the state in place.
    let again = state;
    assert_eq!(inst.get_state(&mut state), OK);
    assert_eq!(state, again);
    assert_eq!(inst.free_state(&mut state), OK);
    assert!(state.is_null());
}

#[test]
fn serialized_state_replays_in_another_instance() {
    let fmu = Fmu::load();
    let a = initialized(&fmu, "a");
    run_driven(&a, 0, 15);
    let mut state: State = std::ptr::null_mut();
    assert_eq!(a.get_state(&mut state), OK);
    let (s, bytes) = a.serialize(state);
    assert_eq!(s, OK);
    let t = a.real_status(2).1;
    let expected = run_driven(&a, 15, 25);
    assert!((t - 15.0 * H).abs() < 1e-12, "the FMU's clock at step 15");

    // A fresh instance, with other parameters still at their defaults and in another state.
    let b = fmu.instantiate("b");
    let mut restored: State = std::ptr::null_mut();
    assert_eq!(
        b.deserialize(&bytes, &mut restored),
        OK,
        "{:?}",
        b.log.take()
    );
    assert_eq!(b.set_state(restored), OK, "{:?}", b.log.take());
    assert_eq!(
        b.get_integer(&[vr("trolley.mode")]),
        (OK, vec![3]),
        "parameters travel with the state"
    );
    assert_eq!(run_driven(&b, 15, 25), expected);
    assert_eq!(b.free_state(&mut restored), OK);
    assert_eq!(a.free_state(&mut state), OK);
}

#[test]
fn a_state_taken_in_initialization_mode_restores_that_mode() {
    let fmu = Fmu::load();
    let inst = fmu.instantiate("init state");
    assert_eq!(inst.enter(), OK);
    assert_eq!(inst.set_real(&[vr("payload.mass")], &[250.0]), OK);
    let mut state: State = std::ptr::null_mut();
    assert_eq!(inst.get_state(&mut state), OK);
    assert_eq!(inst.exit(), OK);
    assert_eq!(inst.do_step(0.0, H), OK);
    assert_eq!(inst.set_state(state), OK);
    assert_eq!(
        inst.set_real(&[vr("payload.mass")], &[300.0]),
        OK,
        "parameters are settable again"
    );
    assert_eq!(inst.exit(), OK);
    assert_eq!(inst.get_real(&[vr("payload.mass")]), (OK, vec![300.0]));
}

#[test]
fn corrupted_truncated_and_foreign_blobs_are_errors_not_crashes() {
    let fmu = Fmu::load();
    let inst = initialized(&fmu, "blobs");
    run_driven(&inst, 0, 5);
    let mut state: State = std::ptr::null_mut();
    assert_eq!(inst.get_state(&mut state), OK);
    let (_, bytes) = inst.serialize(state);
    let mut out: State = std::ptr::null_mut();
    for n in [0, 1, 8, 12, bytes.len() / 2, bytes.len() - 1] {
        assert_eq!(
            inst.deserialize(&bytes[..n], &mut out),
            ERROR,
            "truncated to {n}"
        );
        assert!(out.is_null());
    }
    let _ = inst.log.take();
    for i in (0..bytes.len()).step_by(7) {
        let mut b = bytes.clone();
        b[i] ^= 0x01;
        assert_eq!(inst.deserialize(&b, &mut out), ERROR, "byte {i} flipped");
    }
    let _ = inst.log.take();
    assert_eq!(
        inst.deserialize(b"not an FMU state at all, just text", &mut out),
        ERROR
    );
    inst.expect_error(&["magic"]);
    let mut other_version = bytes.clone();
    other_version[8] = 99;
    assert_eq!(inst.deserialize(&other_version, &mut out), ERROR);
    inst.expect_error(&["format version 99"]);
    let mut longer = bytes.clone();
    longer.push(0);
    assert_eq!(inst.deserialize(&longer, &mut out), ERROR);
    inst.expect_error(&["checksum"]);
    // Still usable afterwards.
    assert_eq!(inst.deserialize(&bytes, &mut out), OK);
    assert_eq!(inst.set_state(out), OK);
}

#[test]
fn stale_and_foreign_state_pointers_are_refused_without_being_read() {
    let fmu = Fmu::load();
    let a = initialized(&fmu, "a");
    let b = initialized(&fmu, "b");
    let mut state: State = std::ptr::null_mut();
    assert_eq!(a.get_state(&mut state), OK);
    assert_eq!(
        b.set_state(state),
        ERROR,
        "a raw state belongs to its instance"
    );
    b.expect_error(&["fmi2SetFMUstate", "not a live state"]);
    let mut bogus = 0x1234usize as *mut c_void;
    assert_eq!(a.set_state(bogus), ERROR);
    a.expect_error(&["fmi2SetFMUstate"]);
    assert_eq!(a.get_state(&mut bogus), ERROR);
    a.expect_error(&["fmi2GetFMUstate", "neither NULL nor a state"]);
    let stale = state;
    assert_eq!(a.free_state(&mut state), OK);
    assert_eq!(a.set_state(stale), ERROR);
    let (s, _) = a.serialize(stale);
    assert_eq!(s, ERROR);
    let mut stale_handle = stale;
    assert_eq!(
        a.free_state(&mut stale_handle),
        ERROR,
        "double free is refused"
    );
    let mut none: State = std::ptr::null_mut();
    assert_eq!(a.free_state(&mut none), OK, "freeing NULL is a no-op");
    assert_eq!(a.set_state(std::ptr::null_mut()), ERROR);
}

#[test]
fn states_left_unfreed_are_released_with_their_instance() {
    let fmu = Fmu::load();
    for _ in 0..50 {
        let inst = initialized(&fmu, "leak");
        let mut state: State = std::ptr::null_mut();
        assert_eq!(inst.get_state(&mut state), OK);
        let (_, bytes) = inst.serialize(state);
        let mut copy: State = std::ptr::null_mut();
        assert_eq!(inst.deserialize(&bytes, &mut copy), OK);
        assert_ne!(copy, state);
    }
}

#[test]
fn eight_instances_in_threads_agree_with_one() {
    let fmu = Fmu::load();
    let single = {
        let inst = initialized(&fmu, "single");
        run_driven(&inst, 0, 100)
    };
    let results: Vec<_> = std::thread::scope(|scope| {
        let handles: Vec<_> = (0..8)
            .map(|k| {
                let fmu = &fmu;
                scope.spawn(move || {
                    let inst = initialized(fmu, &format!("thread {k}"));
                    run_driven(&inst, 0, 100)
                })
            })
            .collect();
        handles.into_iter().map(|h| h.join().unwrap()).collect()
    });
    for (k, r) in results.iter().enumerate() {
        assert_eq!(r, &single, "thread {k}");
    }
}

#[test]
fn interleaved_instances_do_not_share_state() {
    let fmu = Fmu::load();
    let a = initialized(&fmu, "a");
    let b = fmu.instantiate("b");
    assert_eq!(b.set_real(&[vr("payload.mass")], &[50.0]), OK);
    b.initialize();
    for k in 0..20 {
        drive(&a, k);
        assert_eq!(b.set_real(&[vr("trolley.accelerationIn")], &[9.0]), OK);
        assert_eq!(a.do_step(k as f64 * H, H), OK);
        assert_eq!(b.do_step(k as f64 * H, H), OK);
    }
    let fresh = initialized(&fmu, "fresh");
    let expected = run_driven(&fresh, 0, 20);
    assert_eq!(&output_bits(&a), expected.last().unwrap());
    assert_eq!(a.get_real(&[vr("payload.mass")]), (OK, vec![400.0]));
    assert_eq!(b.get_real(&[vr("payload.mass")]), (OK, vec![50.0]));
}

#[test]
fn a_save_and_restore_at_any_step_replays_exactly() {
    let fmu = Fmu::load();
    let inst = initialized(&fmu, "any step");
    let reference = run_driven(&inst, 0, 60);
    assert_eq!(inst.reset(), OK);
    assert_eq!(inst.set_integer(&[vr("trolley.mode")], &[3]), OK);
    inst.initialize();
    let mut state: State = std::ptr::null_mut();
    for k in 0..55 {
        assert_eq!(inst.get_state(&mut state), OK);
        let ahead = run_driven(&inst, k, 5);
        assert_eq!(ahead, reference[k..k + 5], "replay from step {k}");
        assert_eq!(inst.set_state(state), OK);
        assert_eq!(
            run_driven(&inst, k, 1),
            reference[k..k + 1],
            "after restore at {k}"
        );
    }
    assert_eq!(inst.free_state(&mut state), OK);
}

#[test]
fn serialized_bytes_are_deterministic_and_round_trip() {
    let fmu = Fmu::load();
    let inst = initialized(&fmu, "bytes");
    run_driven(&inst, 0, 10);
    let mut state: State = std::ptr::null_mut();
    assert_eq!(inst.get_state(&mut state), OK);
    let (_, first) = inst.serialize(state);
    let (_, second) = inst.serialize(state);
    assert_eq!(first, second);
    let mut copy: State = std::ptr::null_mut();
    assert_eq!(inst.deserialize(&first, &mut copy), OK);
    assert_eq!(inst.serialize(copy).1, first);
    let other = initialized(&fmu, "other");
    run_driven(&other, 0, 10);
    let mut theirs: State = std::ptr::null_mut();
    assert_eq!(other.get_state(&mut theirs), OK);
    assert_eq!(other.serialize(theirs).1, first, "same run, same bytes");
}
