//! Checks every FMU's binding must pass (an [`fmi2::shell::Model`] over its generated
//! table), for the FMU crates' unit tests: every variable bound with its type and start value,
//! every settable variable reading back what was set and nothing else.

use fmi2::shell::{Causality, Kind, Model, Value, Variable};

/// A parameter or an input.
pub fn settable(v: &Variable) -> bool {
    matches!(v.causality, Causality::Parameter | Causality::Input)
}

/// Equal values, Reals to the bit.
pub fn same(a: Value, b: Value) -> bool {
    match (a, b) {
        (Value::Real(a), Value::Real(b)) => a.to_bits() == b.to_bits(),
        (a, b) => a == b,
    }
}

/// Every variable of `variables` reads as its type, finite, and at its start value if it has
/// one, from a new `M`; every settable variable has one. Returns how many started.
pub fn every_variable_is_bound_at_its_start<M: Model>(variables: &[Variable]) -> usize {
    let mut model = M::new();
    let mut started = 0;
    for v in variables {
        let got = model.get(v).unwrap_or_else(|e| panic!("{}: {e}", v.name));
        assert_eq!(got.kind(), v.kind, "{}", v.name);
        assert!(got.number().is_finite(), "{}: {got:?}", v.name);
        if let Some(start) = v.start {
            assert!(same(got, Value::of(v.kind, start)), "{}: {got:?}", v.name);
            started += 1;
        }
    }
    assert_eq!(started, variables.iter().filter(|v| settable(v)).count());
    started
}

/// A value of its own for each settable variable, within its range and off its start: Reals
/// an irrational step away (no two start values differ by a multiple of it), Integer and
/// Boolean codes the other end of their range (a count without a maximum one more).
fn distinct_values(variables: &[Variable]) -> Vec<(&Variable, Value)> {
    variables
        .iter()
        .filter(|v| settable(v))
        .map(|v| {
            let start = v.start.expect("settable variables start");
            let value = match v.kind {
                Kind::Real => {
                    let delta = (v.index + 1) as f64 * std::f64::consts::PI * 1e-3;
                    let up = start + delta;
                    Value::Real(if v.max.is_some_and(|m| up > m) {
                        start - delta
                    } else {
                        up
                    })
                }
                Kind::Integer => {
                    // A code: the other end of its range; a count without a maximum: one more.
                    let other = if Some(start) == v.max { v.min } else { v.max };
                    Value::of(v.kind, other.unwrap_or(start + 1.0))
                }
                Kind::Boolean => Value::of(v.kind, f64::from(start == 0.0)),
            };
            (v, value)
        })
        .collect()
}

/// Setting every settable variable to a value of its own reads each back: two variables
/// bound to one field would make the later set overwrite the earlier.
pub fn every_settable_variable_reads_back_what_was_set<M: Model>(variables: &[Variable]) {
    let values = distinct_values(variables);
    for (k, (a, x)) in values.iter().enumerate() {
        assert!(!same(*x, Value::of(a.kind, a.start.unwrap())), "{}", a.name);
        let n = x.number();
        assert!(a.min.is_none_or(|m| n >= m) && a.max.is_none_or(|m| n <= m));
        for (b, y) in &values[k + 1..] {
            assert!(
                a.kind != Kind::Real || !same(*x, *y),
                "{} {}",
                a.name,
                b.name
            );
        }
    }
    let mut model = M::new();
    for &(v, value) in &values {
        model
            .set(v, value)
            .unwrap_or_else(|e| panic!("{}: {e}", v.name));
    }
    for &(v, value) in &values {
        let got = model.get(v).unwrap_or_else(|e| panic!("{}: {e}", v.name));
        assert!(same(got, value), "{}: {got:?}", v.name);
    }
}
