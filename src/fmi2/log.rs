//! Logging through the importer's `fmi2CallbackLogger`, filtered by category.

use super::types::{Fmi2ComponentEnvironment, Logger, Status};
use std::ffi::{c_int, CString};

/// The log categories declared in modelDescription.xml: `(name, description)`.
pub const CATEGORIES: &[(&str, &str)] = &[
    ("logStatusWarning", "Warnings: a call succeeded with a remark"),
    ("logStatusDiscard", "A step could not be completed and was rolled back; always reported"),
    ("logStatusError", "A call was refused or failed; always reported"),
    ("logStatusFatal", "The instance is unusable; always reported"),
    ("logCalls", "Trace of every FMI function call with its arguments"),
];

pub fn category_for(status: Status) -> &'static str {
    match status {
        Status::Warning => "logStatusWarning",
        Status::Discard => "logStatusDiscard",
        Status::Error => "logStatusError",
        Status::Fatal => "logStatusFatal",
        Status::Ok | Status::Pending => "logCalls",
    }
}

pub struct Log {
    logger: Logger,
    environment: Fmi2ComponentEnvironment,
    instance_name: CString,
    enabled: [bool; CATEGORIES.len()],
}

// The environment pointer belongs to the importer, which calls one instance from
// one thread at a time; the instance may move between threads (FMI 2.0, 2.1.4).
unsafe impl Send for Log {}

impl Log {
    pub fn new(logger: Logger, environment: Fmi2ComponentEnvironment, instance_name: &str, on: bool) -> Log {
        Log {
            logger,
            environment,
            instance_name: to_c_string(instance_name),
            enabled: [on; CATEGORIES.len()],
        }
    }

    pub fn instance_name(&self) -> &str {
        self.instance_name.to_str().unwrap_or("?")
    }

    /// fmi2SetDebugLogging: with no categories named, `on` applies to all.
    pub fn set_debug_logging(&mut self, on: bool, categories: &[String]) -> Result<(), String> {
        let indices = categories
            .iter()
            .map(|name| {
                CATEGORIES.iter().position(|(c, _)| c == name).ok_or_else(|| {
                    let known: Vec<_> = CATEGORIES.iter().map(|c| c.0).collect();
                    format!("unknown log category \"{name}\" (known: {})", known.join(", "))
                })
            })
            .collect::<Result<Vec<_>, _>>()?;
        if indices.is_empty() {
            self.enabled = [on; CATEGORIES.len()];
        }
        for i in indices {
            self.enabled[i] = on;
        }
        Ok(())
    }

    pub fn is_enabled(&self, category: &str) -> bool {
        CATEGORIES
            .iter()
            .position(|(c, _)| *c == category)
            .is_some_and(|i| self.enabled[i])
    }

    /// Discards, errors and fatal errors are always reported: an importer must
    /// be able to tell why a step or a call failed even with debug logging off.
    pub fn message(&self, status: Status, message: &str) {
        let category = category_for(status);
        if matches!(status, Status::Discard | Status::Error | Status::Fatal) || self.is_enabled(category) {
            self.emit(status, category, message);
        }
    }

    fn emit(&self, status: Status, category: &str, message: &str) {
        // The logger is printf-style: escape '%' so it prints as written.
        let message = to_c_string(&message.replace('%', "%%"));
        let category = to_c_string(category);
        unsafe {
            (self.logger)(
                self.environment,
                self.instance_name.as_ptr(),
                status as c_int,
                category.as_ptr(),
                message.as_ptr(),
            )
        };
    }
}

fn to_c_string(s: &str) -> CString {
    CString::new(s.replace('\0', " ")).expect("NUL bytes were replaced")
}
