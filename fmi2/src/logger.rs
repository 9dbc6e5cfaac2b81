//! Messages to the master's logger: pre-formatted, non-NULL category, the master's
//! `componentEnvironment` passed back, categories switched by `loggingOn` and
//! fmi2SetDebugLogging. Errors are always passed on, so that every fmi2Error has its reason.

use std::ffi::CString;

use crate::types::{Fmi2CallbackLogger, Fmi2ComponentEnvironment, Fmi2Status};

/// The log categories every FMU of the workspace declares, in this order.
pub const LOG_CATEGORIES: [&str; 5] = [
    "logStatusWarning",
    "logStatusError",
    "logEvents",
    "logCalls",
    "logAll",
];

/// A log category of the model description.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum Category {
    StatusWarning,
    StatusError,
    Events,
    Calls,
}

impl Category {
    /// The name declared in the model description.
    pub fn name(self) -> &'static str {
        match self {
            Category::StatusWarning => "logStatusWarning",
            Category::StatusError => "logStatusError",
            Category::Events => "logEvents",
            Category::Calls => "logCalls",
        }
    }

    const ALL: [Category; 4] = [
        Category::StatusWarning,
        Category::StatusError,
        Category::Events,
        Category::Calls,
    ];
}

/// The master's logger and what it wants to hear.
pub struct Logger {
    callback: Option<Fmi2CallbackLogger>,
    environment: Fmi2ComponentEnvironment,
    instance_name: CString,
    enabled: [bool; 4],
}

/// Makes `text` safe for a C printf format and a C string: no `%` directive, no NUL.
pub fn c_message(text: &str) -> CString {
    let cleaned: String = text
        .chars()
        .map(|c| match c {
            '%' => '\u{FF05}',
            '\0' => ' ',
            c => c,
        })
        .collect();
    CString::new(cleaned).expect("NUL bytes were replaced")
}

impl Logger {
    /// A logger; `callback` may be absent (then nothing is logged).
    pub fn new(
        callback: Option<Fmi2CallbackLogger>,
        environment: Fmi2ComponentEnvironment,
        instance_name: &str,
        logging_on: bool,
    ) -> Self {
        Self {
            callback,
            environment,
            instance_name: c_message(instance_name),
            enabled: Self::defaults(logging_on),
        }
    }

    /// The categories `loggingOn` (or fmi2SetDebugLogging without names) switches: all but
    /// logCalls, which traces every call and is switched on only by name or by logAll.
    fn defaults(on: bool) -> [bool; 4] {
        [on, on, on, false]
    }

    /// Switches every category (`categories` empty) or the named ones; an unknown name is an
    /// error naming it and the declared categories.
    pub fn set_debug_logging(&mut self, on: bool, categories: &[String]) -> Result<(), String> {
        if categories.is_empty() {
            self.enabled = Self::defaults(on);
            return Ok(());
        }
        let mut enabled = self.enabled;
        for name in categories {
            if name == "logAll" {
                enabled = [on; 4];
                continue;
            }
            let k = Category::ALL
                .iter()
                .position(|c| c.name() == name)
                .ok_or_else(|| {
                    format!(
                        "unknown log category {name:?}; declared: {}",
                        LOG_CATEGORIES.join(", ")
                    )
                })?;
            enabled[k] = on;
        }
        self.enabled = enabled;
        Ok(())
    }

    /// Whether messages of `category` reach the master.
    pub fn enabled(&self, category: Category) -> bool {
        self.callback.is_some()
            && (category == Category::StatusError || self.enabled[category as usize])
    }

    /// Passes one message on, if its category is enabled.
    pub fn log(&self, status: Fmi2Status, category: Category, message: &str) {
        if !self.enabled(category) {
            return;
        }
        let Some(callback) = self.callback else {
            return;
        };
        let message = c_message(message);
        let category = c_message(category.name());
        // SAFETY: the master gave us this logger for this instance; every string argument is a
        // valid NUL-terminated C string that lives across the call, the message contains no
        // `%`, so a printf-style logger reads no variadic argument.
        unsafe {
            callback(
                self.environment,
                self.instance_name.as_ptr(),
                status,
                category.as_ptr(),
                message.as_ptr(),
            )
        }
    }
}
