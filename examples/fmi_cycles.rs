//! Instantiate / set up / simulate / free cycles through the exported fmi2 functions, with the
//! process's resident memory sampled: run under AddressSanitizer and LeakSanitizer for errors
//! and leaks (`scripts/asan`), and in release for flat memory (`scripts/fmi-cycles`).
//!
//!   cargo run --release --example fmi_cycles -- [CYCLES] [--max-growth-kib N]
//!
//! Each cycle: fmi2Instantiate with a logger, set parameters and an input, set up, enter and
//! exit initialization mode, ten communication steps, FMU states got, serialized,
//! deserialized and set (one left for fmi2FreeInstance to release), a refused call,
//! fmi2Terminate, fmi2Reset, fmi2FreeInstance. Resident memory (VmRSS) is sampled 40 times;
//! after the first tenth of the cycles (the warm-up: allocator pools, lazily built tables) it
//! may grow by at most `--max-growth-kib` (default 2048), or the program fails.

use std::ffi::{c_char, c_void, CString};

use gantry_crane::fmi::api::*;
use gantry_crane::fmi::types::*;
use gantry_crane::fmi::{GUID, VARIABLES};

/// fmi2CallbackFunctions of the workspace's one loader, with a logger that counts messages.
use fmi2_master::Callbacks;

unsafe extern "C" fn count(
    env: *mut c_void,
    _instance: *const c_char,
    _status: std::ffi::c_int,
    _category: *const c_char,
    _message: *const c_char,
) {
    // SAFETY: the environment is the `u64` counter `cycle` passes, alive for the instance.
    unsafe { *(env as *mut u64) += 1 };
}

fn vr(name: &str) -> u32 {
    VARIABLES
        .iter()
        .find(|v| v.name == name)
        .unwrap_or_else(|| panic!("{name}"))
        .vr
}

fn ok(status: Fmi2Status, what: &str) {
    assert_eq!(status, Fmi2Status::Ok, "{what}");
}

/// One full life of an instance; returns the last midspan deflection and the messages logged.
fn cycle(k: usize, guid: &CString) -> (f64, u64) {
    let mut messages = 0u64;
    let callbacks = Callbacks::with_logger(count, (&mut messages as *mut u64).cast());
    let name = CString::new(format!("cycle {k}")).expect("no NUL");
    let mesh = [vr("frame.nTop"), vr("frame.nLeg")];
    let (mass, input, z) = (
        [vr("payload.mass")],
        [vr("trolley.accelerationIn")],
        [vr("midspan.z")],
    );
    let mut midspan = 0.0;
    // SAFETY (the whole cycle): every pointer is to a live local that outlives the call, every
    // array holds as many elements as its count says, `c` is used only between
    // fmi2Instantiate and fmi2FreeInstance, and the callback table outlives the instance.
    unsafe {
        let c = fmi2Instantiate(
            name.as_ptr(),
            FMI2_CO_SIMULATION,
            guid.as_ptr(),
            c"file:///tmp/GantryCrane/resources".as_ptr(),
            (&callbacks as *const Callbacks).cast(),
            FMI2_FALSE,
            FMI2_TRUE,
        );
        assert!(!c.is_null(), "fmi2Instantiate");
        ok(fmi2SetInteger(c, mesh.as_ptr(), 2, [6, 3].as_ptr()), "mesh");
        ok(
            fmi2SetReal(c, mass.as_ptr(), 1, [400.0 + k as f64 % 7.0].as_ptr()),
            "mass",
        );
        ok(
            fmi2SetupExperiment(c, FMI2_FALSE, 0.0, 0.0, FMI2_TRUE, 1.0),
            "setup",
        );
        ok(fmi2EnterInitializationMode(c), "enter");
        ok(fmi2ExitInitializationMode(c), "exit");
        let mut t = 0.0;
        let mut kept: Fmi2FmuState = std::ptr::null_mut();
        let mut loose: Fmi2FmuState = std::ptr::null_mut();
        for step in 0..10 {
            ok(fmi2SetReal(c, input.as_ptr(), 1, [0.1].as_ptr()), "input");
            ok(fmi2DoStep(c, t, 0.01, FMI2_TRUE), "fmi2DoStep");
            t += 0.01;
            ok(fmi2GetReal(c, z.as_ptr(), 1, &mut midspan), "fmi2GetReal");
            if step == 4 {
                ok(fmi2GetFMUstate(c, &mut kept), "fmi2GetFMUstate");
                ok(fmi2GetFMUstate(c, &mut loose), "fmi2GetFMUstate");
            }
        }
        let mut size = 0;
        ok(fmi2SerializedFMUstateSize(c, kept, &mut size), "size");
        let mut bytes = vec![0 as Fmi2Byte; size];
        ok(
            fmi2SerializeFMUstate(c, kept, bytes.as_mut_ptr(), size),
            "serialize",
        );
        let mut copy: Fmi2FmuState = std::ptr::null_mut();
        ok(
            fmi2DeSerializeFMUstate(c, bytes.as_ptr(), size, &mut copy),
            "deserialize",
        );
        ok(fmi2SetFMUstate(c, copy), "fmi2SetFMUstate");
        ok(fmi2FreeFMUstate(c, &mut copy), "free copy");
        ok(fmi2FreeFMUstate(c, &mut kept), "free kept");
        // A refused call logs an error message; `loose` is left for fmi2FreeInstance.
        assert_eq!(fmi2DoStep(c, 99.0, 0.01, FMI2_TRUE), Fmi2Status::Error);
        ok(fmi2Terminate(c), "fmi2Terminate");
        ok(fmi2Reset(c), "fmi2Reset");
        fmi2FreeInstance(c);
    }
    (midspan, messages)
}

/// This process's resident memory, kB (VmRSS of /proc/self/status); 0 where there is none.
fn resident_kib() -> u64 {
    std::fs::read_to_string("/proc/self/status")
        .ok()
        .and_then(|s| {
            s.lines()
                .find(|l| l.starts_with("VmRSS:"))
                .and_then(|l| l.split_whitespace().nth(1)?.parse().ok())
        })
        .unwrap_or(0)
}

fn main() {
    let mut args = std::env::args().skip(1);
    let mut cycles = 1000usize;
    let mut max_growth = 2048u64;
    while let Some(a) = args.next() {
        match a.as_str() {
            "--max-growth-kib" => {
                max_growth = args
                    .next()
                    .and_then(|s| s.parse().ok())
                    .expect("--max-growth-kib N")
            }
            n => cycles = n.parse().expect("CYCLES is a number"),
        }
    }
    let guid = CString::new(GUID).expect("no NUL");
    let samples = 40.min(cycles.max(1));
    let every = (cycles / samples).max(1);
    let warm_up = cycles / 10;
    let start = std::time::Instant::now();
    let mut rss = Vec::new();
    let mut baseline = None;
    let mut first = None;
    for k in 0..cycles {
        let (z, messages) = cycle(k, &guid);
        assert!(
            z.is_finite() && messages >= 1,
            "cycle {k}: z {z}, {messages} messages"
        );
        let first = *first.get_or_insert(z.to_bits());
        if k % 7 == 0 {
            assert_eq!(z.to_bits(), first, "cycle {k} differs from cycle 0");
        }
        if k + 1 == warm_up.max(1) {
            baseline = Some(resident_kib());
        }
        if (k + 1) % every == 0 || k + 1 == cycles {
            rss.push((k + 1, resident_kib()));
        }
    }
    let elapsed = start.elapsed().as_secs_f64();
    let base = baseline.unwrap_or_else(resident_kib);
    let after: Vec<u64> = rss
        .iter()
        .filter(|(k, _)| *k > warm_up)
        .map(|&(_, r)| r)
        .collect();
    let peak = rss.iter().map(|&(_, r)| r).max().unwrap_or(0);
    let last = rss.last().map_or(0, |&(_, r)| r);
    let growth = after
        .iter()
        .max()
        .copied()
        .unwrap_or(base)
        .saturating_sub(base);
    println!(
        "fmi_cycles: {cycles} cycles in {elapsed:.1} s ({:.2} ms each)",
        1e3 * elapsed / cycles as f64
    );
    println!(
        "fmi_cycles: VmRSS after the warm-up ({warm_up} cycles) {base} kB, at the end {last} kB, \
         peak {peak} kB; growth after the warm-up {growth} kB (bound {max_growth} kB)"
    );
    let trace: Vec<String> = rss.iter().map(|(k, r)| format!("{k}:{r}")).collect();
    println!("fmi_cycles: samples (cycle:kB) {}", trace.join(" "));
    if growth > max_growth {
        eprintln!("fmi_cycles: FAILED: resident memory grew by {growth} kB after the warm-up");
        std::process::exit(1);
    }
}
