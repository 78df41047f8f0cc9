//! One error type for everything a calibration can refuse, each on one line.

/// What a calibration can refuse.
///
/// Every message is one line that names the file, the place in it (line, row or variable) and
/// the field, so that a user can find and fix the input.
#[derive(Debug, thiserror::Error)]
pub enum FitError {
    /// A record or experiment file that cannot be used.
    #[error("{0}")]
    Input(String),
    /// The core refused a scenario or a run; `context` says which trial and fields.
    #[error("{context}: {source}")]
    Model {
        /// The trial or file the scenario came from.
        context: String,
        /// The core's own error.
        #[source]
        source: gannet_core::Error,
    },
    /// The least squares could not proceed.
    #[error("fit: {0}")]
    Fit(String),
}

/// The crate's result.
pub type Result<T> = std::result::Result<T, FitError>;

/// An input error with its message folded onto one line.
pub fn input(message: impl AsRef<str>) -> FitError {
    FitError::Input(one_line(message.as_ref()))
}

/// A core error in `context`, on one line.
pub fn model(context: impl Into<String>, source: gannet_core::Error) -> FitError {
    FitError::Model {
        context: one_line(&context.into()),
        source,
    }
}

/// `text` with its line breaks replaced by `"; "`.
pub fn one_line(text: &str) -> String {
    text.lines()
        .map(str::trim)
        .filter(|l| !l.is_empty())
        .collect::<Vec<_>>()
        .join("; ")
}

/// An I/O error as a user reads it, without the OS's error number: `no such file`.
pub fn io_message(e: &std::io::Error) -> String {
    match e.kind() {
        std::io::ErrorKind::NotFound => "no such file".into(),
        std::io::ErrorKind::PermissionDenied => "permission denied".into(),
        std::io::ErrorKind::IsADirectory => "a folder, not a file".into(),
        kind => kind.to_string(),
    }
}
