//! An FMU's variable table as its build generates it from the model description
//! (`fmi2-build`): the model's facts ([`Info`]) and one [`Variable`] per scalar variable, with
//! the types every FMU of the workspace shares.

/// The type of a variable.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum Kind {
    Real,
    Integer,
    Boolean,
}

impl Kind {
    /// The FMI type name.
    pub fn name(self) -> &'static str {
        match self {
            Kind::Real => "Real",
            Kind::Integer => "Integer",
            Kind::Boolean => "Boolean",
        }
    }
}

/// A variable's causality (the ones a small Co-Simulation model needs).
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum Causality {
    Parameter,
    CalculatedParameter,
    Input,
    Output,
}

impl Causality {
    /// The FMI causality name.
    pub fn name(self) -> &'static str {
        match self {
            Causality::Parameter => "parameter",
            Causality::CalculatedParameter => "calculatedParameter",
            Causality::Input => "input",
            Causality::Output => "output",
        }
    }
}

/// One variable as the model description declares it (a row of the generated table).
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Variable {
    /// Position in the model description (its ScalarVariable index - 1).
    pub index: usize,
    pub name: &'static str,
    pub vr: u32,
    pub kind: Kind,
    pub causality: Causality,
    /// Start value of parameters and inputs (Booleans as 0 / 1, Integers exactly).
    pub start: Option<f64>,
    pub min: Option<f64>,
    pub max: Option<f64>,
    pub unit: Option<&'static str>,
    pub description: &'static str,
}

/// A value of one variable.
#[derive(Clone, Copy, Debug, PartialEq)]
pub enum Value {
    Real(f64),
    Integer(i32),
    Boolean(bool),
}

impl Value {
    /// The value's type.
    pub fn kind(self) -> Kind {
        match self {
            Value::Real(_) => Kind::Real,
            Value::Integer(_) => Kind::Integer,
            Value::Boolean(_) => Kind::Boolean,
        }
    }

    /// The value as a number (Booleans as 0 / 1), for range checks and start values.
    pub fn number(self) -> f64 {
        match self {
            Value::Real(x) => x,
            Value::Integer(n) => f64::from(n),
            Value::Boolean(b) => f64::from(u8::from(b)),
        }
    }

    /// The value of a `kind` variable given as a number (the start values of the table).
    pub fn of(kind: Kind, x: f64) -> Value {
        match kind {
            Kind::Real => Value::Real(x),
            Kind::Integer => Value::Integer(x as i32),
            Kind::Boolean => Value::Boolean(x != 0.0),
        }
    }
}

/// The model description's DefaultExperiment \[s\].
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct DefaultExperiment {
    pub start: f64,
    pub stop: f64,
    pub step: f64,
}

/// What the model description says of the model besides its variables.
#[derive(Clone, Copy, Debug)]
pub struct Info {
    pub model_name: &'static str,
    pub model_identifier: &'static str,
    /// The guid of this build.
    pub guid: &'static str,
    /// The model description with this build's guid, as the FMU archive carries it.
    pub model_description: &'static str,
    /// The log categories, in the file's order.
    pub log_categories: &'static [&'static str],
    /// canGetAndSetFMUstate (and canSerializeFMUstate, which must equal it).
    pub fmu_states: bool,
    pub default_experiment: DefaultExperiment,
}

impl Variable {
    /// The start value as the model description writes it.
    pub fn start_text(&self) -> Option<String> {
        self.start.map(|x| match self.kind {
            Kind::Real => format!("{x}"),
            Kind::Integer => format!("{}", x as i64),
            Kind::Boolean => (x != 0.0).to_string(),
        })
    }
}
