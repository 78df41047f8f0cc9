//! The one logger: which categories the host turned on, and the host's callback behind a
//! version-neutral sink. Each shell wraps its C callback in a [`Sink`]; the core decides what
//! goes out.

use std::ffi::CString;

use super::status::Status;
use crate::model::LOG_CATEGORIES;

/// The host's log callback as the core calls it: status, category, message. Each FMI version's
/// shell builds one from its C callback.
pub type Sink = Box<dyn Fn(Status, &str, &str)>;

/// An instance's logger.
pub struct Logger {
    /// The host's callback, if it gave one.
    sink: Option<Sink>,
    /// Which of [`LOG_CATEGORIES`] are on.
    pub categories: [bool; LOG_CATEGORIES.len()],
}

impl Logger {
    /// A logger through `sink`, every category on or off as `logging_on`.
    pub fn new(sink: Option<Sink>, logging_on: bool) -> Self {
        Logger {
            sink,
            categories: [logging_on; LOG_CATEGORIES.len()],
        }
    }

    fn enabled(&self, category: &str) -> bool {
        let i = LOG_CATEGORIES.iter().position(|(c, _)| *c == category);
        self.categories[LOG_CATEGORIES.len() - 1] || i.is_some_and(|i| self.categories[i])
    }

    /// Send a message to the host.
    pub fn log(&self, status: Status, category: &str, message: &str) {
        // Warnings and errors always go out: a host that turned logging off still wants to know
        // why a call failed, or what it was asked that it did not do (a parameter not used).
        if status < Status::Warning && !self.enabled(category) {
            return;
        }
        if let Some(sink) = &self.sink {
            sink(status, category, message);
        }
    }

    /// Log an error; the status to answer.
    pub fn error(&self, message: &str) -> Status {
        self.log(Status::Error, "logStatusError", message);
        Status::Error
    }

    /// fmiSetDebugLogging: turn the categories `names` (all, if none) on or off; why not, if a
    /// name is not a category.
    pub fn set_categories(&mut self, on: bool, names: &[Option<String>]) -> Result<(), String> {
        if names.is_empty() {
            self.categories = [on; LOG_CATEGORIES.len()];
        }
        for name in names {
            let Some(name) = name else {
                return Err("a category is NULL".into());
            };
            let Some(i) = LOG_CATEGORIES.iter().position(|(c, _)| c == name) else {
                let known = LOG_CATEGORIES.map(|c| c.0).join(", ");
                return Err(format!("unknown category {name:?} (known: {known})"));
            };
            self.categories[i] = on;
        }
        Ok(())
    }
}

/// `s` as a C string for the host: a NUL inside becomes a space.
pub fn c_text(s: &str) -> CString {
    CString::new(s.replace('\0', " ")).unwrap_or_default()
}
