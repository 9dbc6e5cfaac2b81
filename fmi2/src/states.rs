//! The FMI 2.0 Co-Simulation state machine as data: the states an instance can be in and, per
//! function, the states in which a call is allowed (FMI 2.0.4 §4.2.4, as Reference-FMUs lays it
//! out). [`Function::allowed`] is checked in one place, before any function body runs.

/// State of an instance. `StepInProgress` does not exist: this FMU steps synchronously.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum Phase {
    /// After fmi2Instantiate or fmi2Reset: parameters may be set.
    Instantiated = 1,
    /// Between fmi2EnterInitializationMode and fmi2ExitInitializationMode.
    InitializationMode = 2,
    /// Ready for fmi2DoStep (the standard's stepComplete).
    StepComplete = 4,
    /// After fmi2Terminate: values may be read.
    Terminated = 8,
    /// After an internal fault: only reading, restoring a state, reset and free are allowed.
    Error = 16,
}

impl Phase {
    /// The name used in log messages.
    pub fn name(self) -> &'static str {
        match self {
            Phase::Instantiated => "instantiated",
            Phase::InitializationMode => "initialization mode",
            Phase::StepComplete => "step complete",
            Phase::Terminated => "terminated",
            Phase::Error => "error",
        }
    }

    const ALL: [Phase; 5] = [
        Phase::Instantiated,
        Phase::InitializationMode,
        Phase::StepComplete,
        Phase::Terminated,
        Phase::Error,
    ];
}

const INST: u8 = Phase::Instantiated as u8;
const INIT: u8 = Phase::InitializationMode as u8;
const STEP: u8 = Phase::StepComplete as u8;
const TERM: u8 = Phase::Terminated as u8;
const ERR: u8 = Phase::Error as u8;
const ANY: u8 = INST | INIT | STEP | TERM | ERR;

/// The fmi2 functions that act on an instance (fmi2GetTypesPlatform, fmi2GetVersion and
/// fmi2Instantiate have none and are always allowed).
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum Function {
    SetDebugLogging,
    FreeInstance,
    SetupExperiment,
    EnterInitializationMode,
    ExitInitializationMode,
    Terminate,
    Reset,
    GetReal,
    GetInteger,
    GetBoolean,
    GetString,
    SetReal,
    SetInteger,
    SetBoolean,
    SetString,
    GetFMUstate,
    SetFMUstate,
    FreeFMUstate,
    SerializedFMUstateSize,
    SerializeFMUstate,
    DeSerializeFMUstate,
    GetDirectionalDerivative,
    SetRealInputDerivatives,
    GetRealOutputDerivatives,
    DoStep,
    CancelStep,
    GetStatus,
    GetRealStatus,
    GetIntegerStatus,
    GetBooleanStatus,
    GetStringStatus,
}

/// One row of the table: the function's C name and the states it may be called in.
pub struct Rule {
    pub function: Function,
    pub name: &'static str,
    pub allowed: u8,
}

const fn rule(function: Function, name: &'static str, allowed: u8) -> Rule {
    Rule {
        function,
        name,
        allowed,
    }
}

/// The allowed states of every function, in [`Function`] order.
pub const RULES: [Rule; 31] = [
    rule(Function::SetDebugLogging, "fmi2SetDebugLogging", ANY),
    rule(Function::FreeInstance, "fmi2FreeInstance", ANY),
    rule(Function::SetupExperiment, "fmi2SetupExperiment", INST),
    rule(
        Function::EnterInitializationMode,
        "fmi2EnterInitializationMode",
        INST,
    ),
    rule(
        Function::ExitInitializationMode,
        "fmi2ExitInitializationMode",
        INIT,
    ),
    rule(Function::Terminate, "fmi2Terminate", STEP),
    rule(Function::Reset, "fmi2Reset", ANY),
    rule(Function::GetReal, "fmi2GetReal", INIT | STEP | TERM | ERR),
    rule(
        Function::GetInteger,
        "fmi2GetInteger",
        INIT | STEP | TERM | ERR,
    ),
    rule(
        Function::GetBoolean,
        "fmi2GetBoolean",
        INIT | STEP | TERM | ERR,
    ),
    rule(
        Function::GetString,
        "fmi2GetString",
        INIT | STEP | TERM | ERR,
    ),
    // Which variables may be set in which state is checked per variable on top of this.
    rule(Function::SetReal, "fmi2SetReal", INST | INIT | STEP),
    rule(Function::SetInteger, "fmi2SetInteger", INST | INIT | STEP),
    rule(Function::SetBoolean, "fmi2SetBoolean", INST | INIT | STEP),
    rule(Function::SetString, "fmi2SetString", INST | INIT | STEP),
    rule(
        Function::GetFMUstate,
        "fmi2GetFMUstate",
        INST | INIT | STEP | TERM,
    ),
    rule(Function::SetFMUstate, "fmi2SetFMUstate", ANY),
    rule(Function::FreeFMUstate, "fmi2FreeFMUstate", ANY),
    rule(
        Function::SerializedFMUstateSize,
        "fmi2SerializedFMUstateSize",
        ANY,
    ),
    rule(Function::SerializeFMUstate, "fmi2SerializeFMUstate", ANY),
    rule(
        Function::DeSerializeFMUstate,
        "fmi2DeSerializeFMUstate",
        ANY,
    ),
    rule(
        Function::GetDirectionalDerivative,
        "fmi2GetDirectionalDerivative",
        INIT | STEP | TERM | ERR,
    ),
    rule(
        Function::SetRealInputDerivatives,
        "fmi2SetRealInputDerivatives",
        INST | INIT | STEP,
    ),
    rule(
        Function::GetRealOutputDerivatives,
        "fmi2GetRealOutputDerivatives",
        STEP | TERM | ERR,
    ),
    rule(Function::DoStep, "fmi2DoStep", STEP),
    // Only while an asynchronous step is in progress, which never happens here.
    rule(Function::CancelStep, "fmi2CancelStep", 0),
    rule(Function::GetStatus, "fmi2GetStatus", STEP | TERM),
    rule(Function::GetRealStatus, "fmi2GetRealStatus", STEP | TERM),
    rule(
        Function::GetIntegerStatus,
        "fmi2GetIntegerStatus",
        STEP | TERM,
    ),
    rule(
        Function::GetBooleanStatus,
        "fmi2GetBooleanStatus",
        STEP | TERM,
    ),
    rule(
        Function::GetStringStatus,
        "fmi2GetStringStatus",
        STEP | TERM,
    ),
];

impl Function {
    /// This function's row of [`RULES`].
    pub fn rule(self) -> &'static Rule {
        &RULES[self as usize]
    }

    /// The C name, for log messages.
    pub fn name(self) -> &'static str {
        self.rule().name
    }

    /// Whether a call is allowed in `phase`.
    pub fn allowed(self, phase: Phase) -> bool {
        self.rule().allowed & phase as u8 != 0
    }

    /// The message for a refused call: which state the instance is in and which it needs.
    pub fn refusal(self, phase: Phase) -> String {
        let allowed: Vec<&str> = Phase::ALL
            .iter()
            .filter(|p| self.allowed(**p))
            .map(|p| p.name())
            .collect();
        let allowed = if allowed.is_empty() {
            "no state of this FMU (it steps synchronously: no step is ever in progress)".to_string()
        } else {
            allowed.join(", ")
        };
        format!(
            "{} is not allowed in state {}; allowed in: {allowed}",
            self.name(),
            phase.name()
        )
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn rules_are_indexed_by_function() {
        for (i, r) in RULES.iter().enumerate() {
            assert_eq!(r.function as usize, i, "{}", r.name);
        }
    }

    #[test]
    fn do_step_is_allowed_only_after_initialization() {
        assert!(Function::DoStep.allowed(Phase::StepComplete));
        for p in [
            Phase::Instantiated,
            Phase::InitializationMode,
            Phase::Terminated,
            Phase::Error,
        ] {
            assert!(!Function::DoStep.allowed(p));
        }
        assert!(Function::DoStep
            .refusal(Phase::Terminated)
            .contains("terminated"));
    }
}
