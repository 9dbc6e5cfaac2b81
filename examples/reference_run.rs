//! The in-process reference for the FMU tests: runs the default crane with the step sequence
//! fmpy's simulate_fmu uses (t_k = k h, steps t_(k+1) - t_k) and prints, per step, the time and
//! every output as the hexadecimal bits of an f64 (Booleans as 0.0/1.0), in model-description
//! order, so that a test can compare the FMU's results bit for bit.
//!
//! `cargo run --release --example reference_run -- STOP_TIME STEP`

use gantry_crane::fmi::bindings::{model_value, Value};
use gantry_crane::fmi::{Causality, VARIABLES};
use gantry_crane_model::{Crane, CraneParameters};

fn main() {
    let args: Vec<f64> = std::env::args()
        .skip(1)
        .map(|a| a.parse().expect("numbers: STOP_TIME STEP"))
        .collect();
    let (stop, h) = match args[..] {
        [stop, h] => (stop, h),
        _ => (30.0, 0.01),
    };
    let outputs: Vec<_> = VARIABLES
        .iter()
        .filter(|v| v.causality == Causality::Output)
        .collect();
    let names: Vec<&str> = outputs.iter().map(|v| v.name).collect();
    println!("time,{}", names.join(","));
    let mut crane = Crane::new(&CraneParameters::default()).expect("default parameters are valid");
    let n = (stop / h).round() as usize;
    let mut t = 0.0;
    for k in 0..n {
        let next = (k + 1) as f64 * h;
        crane.do_step(next - t).expect("the default run steps");
        t = next;
        let row: Vec<String> = outputs
            .iter()
            .map(|v| {
                let x = match model_value(&crane, v).expect("an output") {
                    Value::Real(x) => x,
                    Value::Boolean(b) => f64::from(u8::from(b)),
                    Value::Integer(i) => f64::from(i),
                };
                format!("{:016x}", x.to_bits())
            })
            .collect();
        println!("{:016x},{}", t.to_bits(), row.join(","));
    }
}
