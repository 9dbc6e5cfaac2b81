//! The checks every FMU's calls pass, written once for all of them: the experiment's times
//! ([`Experiment`]), the look-up of a value reference ([`lookup`]) and whether a value may be
//! set ([`check_set`]: causality and phase, finiteness, the model description's range).

use super::{error, Outcome};
use crate::states::Phase;
use crate::table::{Causality, Kind, Value, Variable};

/// Absolute and relative tolerance on a communication point: masters' times differ in the
/// last bits (fmpy multiplies, libcosim rounds to nanoseconds, Ecos accumulates).
const TIME_ABS_TOL: f64 = 1e-9;
const TIME_REL_TOL: f64 = 1e-9;

/// How far a master's time may lie from the FMU's time `t` \[s\].
pub fn time_tolerance(t: f64) -> f64 {
    TIME_ABS_TOL + TIME_REL_TOL * t.abs()
}

/// The experiment of fmi2SetupExperiment: start time and optional stop time \[s\].
#[derive(Clone, Copy, Debug, Default, PartialEq)]
pub struct Experiment {
    pub start: f64,
    pub stop: Option<f64>,
}

impl Experiment {
    /// The experiment from startTime and (if stopTimeDefined) stopTime.
    pub fn new(start: f64, stop: Option<f64>) -> Outcome<Self> {
        if !start.is_finite() {
            return error(format!(
                "startTime = {start} is invalid: expected a finite time"
            ));
        }
        if let Some(stop) = stop {
            if !(stop.is_finite() && stop >= start) {
                return error(format!(
                    "stopTime = {stop} is invalid: expected a finite time >= startTime = {start}"
                ));
            }
        }
        Ok(Self { start, stop })
    }

    /// Checks an fmi2DoStep from the master's `point` by `h` against the FMU's time `now`.
    pub fn check_step(&self, now: f64, point: f64, h: f64) -> Outcome<()> {
        if !(h.is_finite() && h > 0.0) {
            return error(format!(
                "communicationStepSize = {h} is invalid: expected a finite step > 0 s"
            ));
        }
        // Relative to the time since the start, as the model's own check (the model runs on
        // t - startTime): one tolerance, whatever the start time.
        let tolerance = time_tolerance(now - self.start);
        let offset = (point - now).abs();
        if offset.is_nan() || offset > tolerance {
            return error(format!(
                "currentCommunicationPoint = {point} s is not the FMU's time {now} s \
                 (tolerance {tolerance:e} s)"
            ));
        }
        if let Some(stop) = self.stop {
            if point + h > stop + time_tolerance(stop) {
                return error(format!(
                    "a step of {h} s from t = {now} s would pass stopTime = {stop} s"
                ));
            }
        }
        Ok(())
    }
}

/// The variable `found` for value reference `vr`, which a `kind` call names.
pub fn lookup(found: Option<&'static Variable>, vr: u32, kind: Kind) -> Outcome<&'static Variable> {
    let Some(v) = found else {
        return error(format!(
            "unknown value reference {vr}: it does not exist in this FMU"
        ));
    };
    if v.kind != kind {
        return error(format!(
            "value reference {vr} ({}) is {} variable, not {}",
            v.name,
            article(v.kind),
            article(kind)
        ));
    }
    Ok(v)
}

/// Whether `value` may be set on `v` in `phase`: a parameter before
/// fmi2ExitInitializationMode, an input at any time, a finite value within the model
/// description's min and max.
pub fn check_set(v: &Variable, value: Value, phase: Phase) -> Outcome<()> {
    match (v.causality, phase) {
        (Causality::Parameter, Phase::Instantiated | Phase::InitializationMode) => {}
        (Causality::Parameter, phase) => {
            return error(format!(
                "{} is a fixed parameter: it can be set only before \
                 fmi2ExitInitializationMode (the instance is in {})",
                v.name,
                phase.name()
            ))
        }
        (Causality::Input, _) => {}
        _ => return error(not_settable(v)),
    }
    let x = value.number();
    if !x.is_finite() {
        return error(format!("{} = {x} is not a finite number", v.name));
    }
    if v.min.is_some_and(|m| x < m) || v.max.is_some_and(|m| x > m) {
        let bound = |b: Option<f64>| b.map_or("unbounded".to_string(), |b| b.to_string());
        // An Integer's description lists its codes (a mode's meanings): say them.
        let codes = match v.kind {
            Kind::Integer if !v.description.is_empty() => format!(" ({})", v.description),
            _ => String::new(),
        };
        return error(format!(
            "{} = {x} is outside its range [{}, {}]{codes}",
            v.name,
            bound(v.min),
            bound(v.max)
        ));
    }
    Ok(())
}

/// Why a calculated parameter or an output cannot be set.
pub fn not_settable(v: &Variable) -> String {
    format!(
        "{} has causality {}: it cannot be set",
        v.name,
        v.causality.name()
    )
}

/// "a Real", "an Integer", "a Boolean".
fn article(kind: Kind) -> String {
    match kind {
        Kind::Integer => "an Integer".into(),
        k => format!("a {}", k.name()),
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    fn variable(causality: Causality, min: Option<f64>, max: Option<f64>) -> Variable {
        Variable {
            index: 0,
            name: "trolley.mass",
            vr: 7,
            kind: Kind::Real,
            causality,
            start: Some(1.0),
            min,
            max,
            unit: Some("kg"),
            description: "",
        }
    }

    fn message<T: std::fmt::Debug>(outcome: Outcome<T>) -> String {
        outcome.expect_err("refused").message
    }

    #[test]
    fn an_experiment_needs_finite_ordered_times() {
        assert!(message(Experiment::new(f64::NAN, None)).contains("startTime = NaN"));
        assert!(message(Experiment::new(1.0, Some(0.5))).contains("stopTime = 0.5"));
        assert!(message(Experiment::new(0.0, Some(f64::INFINITY))).contains("stopTime = inf"));
        assert_eq!(Experiment::new(2.0, Some(2.0)).unwrap().stop, Some(2.0));
    }

    #[test]
    fn a_step_is_checked_against_the_fmus_time_within_the_masters_rounding() {
        let e = Experiment::new(0.0, Some(10.0)).unwrap();
        let now = 3.0;
        e.check_step(now, now + 0.5 * time_tolerance(now), 0.001)
            .unwrap();
        assert!(
            message(e.check_step(now, now + 2.0 * time_tolerance(now), 0.001))
                .contains("is not the FMU's time 3 s")
        );
        assert!(message(e.check_step(now, f64::NAN, 0.001)).contains("NaN"));
        // From a start time of 1000 s the tolerance is that of the time since the start.
        let late = Experiment::new(1000.0, None).unwrap();
        let now = 1003.0;
        late.check_step(now, now + 0.5 * time_tolerance(3.0), 0.001)
            .unwrap();
        assert!(
            message(late.check_step(now, now + 2.0 * time_tolerance(3.0), 0.001))
                .contains("is not the FMU's time")
        );
        for h in [0.0, -1.0, f64::NAN, f64::INFINITY] {
            assert!(message(e.check_step(now, now, h)).contains("communicationStepSize"));
        }
        // The stop time, up to the same rounding.
        e.check_step(9.9, 9.9, 0.1 + 1e-12).unwrap();
        assert!(message(e.check_step(9.9, 9.9, 0.2)).contains("would pass stopTime = 10 s"));
        Experiment::default().check_step(9.9, 9.9, 1e9).unwrap();
    }

    #[test]
    fn a_look_up_finds_the_variable_only_with_its_own_type() {
        static V: Variable = Variable {
            index: 0,
            name: "g",
            vr: 1,
            kind: Kind::Real,
            causality: Causality::Parameter,
            start: Some(9.81),
            min: None,
            max: None,
            unit: None,
            description: "",
        };
        assert_eq!(lookup(Some(&V), 1, Kind::Real).unwrap().name, "g");
        assert!(message(lookup(Some(&V), 1, Kind::Integer))
            .contains("(g) is a Real variable, not an Integer"));
        assert!(message(lookup(None, 9999, Kind::Real)).contains("unknown value reference 9999"));
    }

    #[test]
    fn a_set_obeys_causality_phase_finiteness_and_range() {
        let p = variable(Causality::Parameter, Some(0.1), Some(100.0));
        check_set(&p, Value::Real(5.0), Phase::Instantiated).unwrap();
        check_set(&p, Value::Real(0.1), Phase::InitializationMode).unwrap();
        assert!(
            message(check_set(&p, Value::Real(5.0), Phase::StepComplete))
                .contains("trolley.mass is a fixed parameter")
        );
        assert!(
            message(check_set(&p, Value::Real(-5.0), Phase::Instantiated))
                .contains("trolley.mass = -5 is outside its range [0.1, 100]")
        );
        assert!(
            message(check_set(&p, Value::Real(f64::NAN), Phase::Instantiated))
                .contains("trolley.mass = NaN is not a finite number")
        );
        let open = variable(Causality::Input, None, Some(1.0));
        check_set(&open, Value::Real(-1e300), Phase::StepComplete).unwrap();
        assert!(
            message(check_set(&open, Value::Real(2.0), Phase::StepComplete))
                .contains("[unbounded, 1]")
        );
        let out = variable(Causality::Output, None, None);
        assert!(
            message(check_set(&out, Value::Real(1.0), Phase::StepComplete))
                .contains("causality output: it cannot be set")
        );
    }
}
