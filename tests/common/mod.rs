//! The crane's side of the FMI tests: the GantryCrane cdylib loaded through the workspace's
//! master-side loader (fmi2-master), and helpers that know its variables.
#![allow(dead_code)]

pub use fmi2_master::*;

/// The GantryCrane cdylib cargo built for this test run.
pub fn library_path() -> std::path::PathBuf {
    beside_this_test("libgantry_crane.so")
}

/// Loading the crane's FMU: `Fmu::load()`.
pub trait LoadCrane {
    /// The GantryCrane binary of this build.
    fn load() -> Self;
}

impl LoadCrane for Fmu {
    fn load() -> Fmu {
        Fmu::load_from(&library_path(), gantry_crane::fmi::GUID)
    }
}

/// The value reference of a variable, from the generated table.
pub fn vr(name: &str) -> Vr {
    gantry_crane::fmi::VARIABLES
        .iter()
        .find(|v| v.name == name)
        .unwrap_or_else(|| panic!("no variable {name}"))
        .vr
}

/// Value references of every variable of one type and causality.
pub fn vrs(
    ty: gantry_crane::fmi::Kind,
    causality: Option<gantry_crane::fmi::Causality>,
) -> Vec<Vr> {
    gantry_crane::fmi::VARIABLES
        .iter()
        .filter(|v| v.kind == ty && causality.is_none_or(|c| v.causality == c))
        .map(|v| v.vr)
        .collect()
}

/// Value references of the scalar outputs of one type: every output but the frame stations'
/// arrays (`frame.ux[k]` ..., 213 values that are the displacements q read at fixed points;
/// [`station_bits`] reads them, in the tests that compare them).
fn scalar_output_vrs(ty: gantry_crane::fmi::Kind) -> Vec<Vr> {
    use gantry_crane::fmi::{Causality, Var};
    gantry_crane::fmi::VARIABLES
        .iter()
        .filter(|v| v.kind == ty && v.causality == Causality::Output && Var::element(v) == 0)
        .map(|v| v.vr)
        .collect()
}

/// Every scalar Real and Boolean output of an instance, as bit patterns.
pub fn output_bits(inst: &Instance) -> Vec<u64> {
    use gantry_crane::fmi::Kind;
    let (s, reals) = inst.get_real(&scalar_output_vrs(Kind::Real));
    assert_eq!(s, OK);
    let (s, bools) = inst.get_boolean(&scalar_output_vrs(Kind::Boolean));
    assert_eq!(s, OK);
    reals
        .iter()
        .map(|x| x.to_bits())
        .chain(bools.iter().map(|&b| b as u64))
        .collect()
}

/// The frame stations' displacements of an instance, as bit patterns.
pub fn station_bits(inst: &Instance) -> Vec<u64> {
    use gantry_crane::fmi::{Causality, Kind, Var};
    let stations: Vec<Vr> = gantry_crane::fmi::VARIABLES
        .iter()
        .filter(|v| v.kind == Kind::Real && v.causality == Causality::Output)
        .filter(|v| Var::element(v) > 0)
        .map(|v| v.vr)
        .collect();
    let (s, values) = inst.get_real(&stations);
    assert_eq!(s, OK);
    values.iter().map(|x| x.to_bits()).collect()
}

/// The same of the in-process model, in the same order.
pub fn model_station_bits(crane: &gantry_crane::model::Crane) -> Vec<u64> {
    use gantry_crane::model::structure::deformed_shape::STATIONS;
    let along = |axis: usize| (0..STATIONS).map(move |k| crane.station_displacement(k)[axis]);
    along(0)
        .chain(along(1))
        .chain(along(2))
        .map(f64::to_bits)
        .collect()
}

/// Every scalar output of the in-process model, in the same order as [`output_bits`].
pub fn model_output_bits(crane: &gantry_crane::model::Crane) -> Vec<u64> {
    use gantry_crane::fmi::bindings::{model_value, Value};
    use gantry_crane::fmi::{Causality, Kind, Var};
    let mut reals = Vec::new();
    let mut bools = Vec::new();
    for v in gantry_crane::fmi::VARIABLES
        .iter()
        .filter(|v| v.causality == Causality::Output && Var::element(v) == 0)
    {
        match (v.kind, model_value(crane, v).expect("an output")) {
            (Kind::Real, Value::Real(x)) => reals.push(x.to_bits()),
            (Kind::Boolean, Value::Boolean(b)) => bools.push(u64::from(b)),
            _ => unreachable!(),
        }
    }
    reals.into_iter().chain(bools).collect()
}

/// Steps `n` times by `h` from the instance's time `t0`, returning the outputs after each.
pub fn run(inst: &Instance, t0: f64, h: f64, n: usize) -> Vec<Vec<u64>> {
    let mut t = t0;
    (0..n)
        .map(|_| {
            assert_eq!(inst.do_step(t, h), OK, "{:?}", inst.log.take());
            t += h;
            output_bits(inst)
        })
        .collect()
}

/// The model (no FMI) stepped at `h` for `n` steps from t = 0, the inputs of step k from
/// `input(k)`: the outputs at t = 0 and after each step.
pub fn model_run(
    p: &gantry_crane::model::CraneParameters,
    h: f64,
    n: usize,
    input: impl Fn(usize) -> gantry_crane::model::CraneInputs,
) -> Vec<gantry_crane::model::CraneOutputs> {
    let mut crane = gantry_crane::model::Crane::new(p).unwrap();
    let mut out = vec![*crane.outputs()];
    for k in 0..n {
        crane.set_inputs(input(k)).unwrap();
        crane.do_step_from(k as f64 * h, h).unwrap();
        out.push(*crane.outputs());
    }
    out
}

/// Times at which `x`, sampled every `h` from t = 0, crosses zero upwards (interpolated).
pub fn upward_crossings(x: &[f64], h: f64) -> Vec<f64> {
    (1..x.len())
        .filter(|&k| x[k - 1] < 0.0 && x[k] >= 0.0)
        .map(|k| h * ((k - 1) as f64 + x[k - 1] / (x[k - 1] - x[k])))
        .collect()
}
