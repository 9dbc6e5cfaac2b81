//! Random call sequences through the real cdylib, a bounded first taste of issue 6's fuzzer:
//! any order of lifecycle calls, random value references and values (NaN, infinities, huge,
//! negative, out-of-range codes), odd communication points and steps, FMU states got, set,
//! freed, serialized, corrupted. Invariants: every call returns a defined status and nothing
//! panics or crashes; after all that, fmi2Reset gives a run identical to a fresh instance's.

mod common;

use common::*;
use gantry_crane::fmi::VARIABLES;

/// xorshift64*: small, deterministic, good enough to pick calls.
struct Rng(u64);

impl Rng {
    fn next(&mut self) -> u64 {
        self.0 ^= self.0 >> 12;
        self.0 ^= self.0 << 25;
        self.0 ^= self.0 >> 27;
        self.0.wrapping_mul(0x2545_f491_4f6c_dd1d)
    }
    fn below(&mut self, n: u64) -> u64 {
        self.next() % n
    }
    fn real(&mut self) -> f64 {
        match self.below(8) {
            0 => f64::NAN,
            1 => f64::INFINITY,
            2 => -1e300,
            3 => 0.0,
            4 => -(self.below(1000) as f64) / 100.0,
            _ => (self.below(100_000) as f64) / 1000.0,
        }
    }
    fn integer(&mut self) -> i32 {
        match self.below(4) {
            0 => i32::MIN,
            1 => -(self.below(5) as i32),
            _ => self.below(40) as i32,
        }
    }
    fn vr(&mut self) -> u32 {
        if self.below(10) == 0 {
            self.below(1000) as u32
        } else {
            VARIABLES[self.below(VARIABLES.len() as u64) as usize].vr
        }
    }
}

fn defined(status: Status) {
    assert!((0..=3).contains(&status), "undefined status {status}");
}

fn clean_run(inst: &Instance) -> Vec<Vec<u64>> {
    inst.initialize();
    run(inst, 0.0, 0.01, 20)
}

#[test]
fn random_call_sequences_never_crash_and_reset_restores_a_clean_run() {
    let fmu = Fmu::load();
    let reference = clean_run(&fmu.instantiate("reference"));
    for seed in 1..=12u64 {
        let mut rng = Rng(seed.wrapping_mul(0x9e37_79b9_7f4a_7c15) | 1);
        let inst = fmu.instantiate(&format!("random {seed}"));
        let mut states: Vec<State> = Vec::new();
        let mut blob: Vec<u8> = Vec::new();
        let mut t = 0.0;
        for _ in 0..400 {
            match rng.below(16) {
                0 => defined(inst.setup(rng.real(), None)),
                1 => defined(inst.enter()),
                2 => defined(inst.exit()),
                3 | 4 => {
                    let h = if rng.below(4) == 0 { rng.real() } else { 0.01 };
                    let point = if rng.below(5) == 0 { rng.real() } else { t };
                    let before = inst.real_status(2);
                    let status = inst.do_step(point, h);
                    defined(status);
                    if status == OK {
                        t = inst.real_status(2).1;
                    } else if before.0 == OK {
                        assert_eq!(inst.real_status(2).1.to_bits(), before.1.to_bits());
                    }
                }
                5 => defined(inst.set_real(&[rng.vr()], &[rng.real()])),
                6 => defined(inst.set_integer(&[rng.vr()], &[rng.integer()])),
                7 => defined(inst.set_boolean(&[rng.vr()], &[rng.integer()])),
                8 => {
                    let vr = rng.vr();
                    defined(inst.get_real(&[vr]).0);
                    defined(inst.get_integer(&[vr]).0);
                    defined(inst.get_boolean(&[vr]).0);
                }
                9 => {
                    let mut s: State = std::ptr::null_mut();
                    if inst.get_state(&mut s) == OK {
                        states.push(s);
                    }
                }
                10 if !states.is_empty() => {
                    let k = rng.below(states.len() as u64) as usize;
                    defined(inst.set_state(states[k]));
                    t = inst.real_status(2).1;
                }
                11 if !states.is_empty() => {
                    let k = rng.below(states.len() as u64) as usize;
                    let mut s = states.swap_remove(k);
                    defined(inst.free_state(&mut s));
                    // A stale pointer afterwards is refused, never read.
                    assert_eq!(inst.set_state(s), ERROR);
                }
                12 if !states.is_empty() => {
                    let (status, bytes) = inst.serialize(states[0]);
                    defined(status);
                    blob = bytes;
                }
                13 if !blob.is_empty() => {
                    let mut b = blob.clone();
                    match rng.below(3) {
                        0 => b.truncate(rng.below(b.len() as u64) as usize),
                        1 => {
                            let i = rng.below(b.len() as u64) as usize;
                            b[i] ^= 1 << rng.below(8);
                        }
                        _ => {}
                    }
                    let mut s: State = std::ptr::null_mut();
                    if inst.deserialize(&b, &mut s) == OK {
                        states.push(s);
                    }
                }
                14 => defined(inst.terminate()),
                15 => {
                    defined(inst.reset());
                    t = 0.0;
                }
                _ => {}
            }
        }
        let _ = inst.log.take();
        assert_eq!(inst.reset(), OK, "seed {seed}");
        assert_eq!(
            clean_run(&inst),
            reference,
            "seed {seed}: reset gives a clean run"
        );
        for mut s in states {
            assert_eq!(inst.free_state(&mut s), OK);
        }
    }
}
