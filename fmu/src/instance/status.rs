//! The status a function of the core answers, in neither version's C type: each shell
//! translates it to its own (`fmi2Status`, `fmi3Status`), whose first five values are these.

/// How a call went (FMI 2.0 section 2.1.3, FMI 3.0 section 2.2.3).
#[derive(Debug, Clone, Copy, PartialEq, Eq, PartialOrd, Ord)]
pub enum Status {
    /// All well.
    Ok = 0,
    /// Done, but the host should look at the log.
    Warning = 1,
    /// Not done; the instance is as before.
    Discard = 2,
    /// Not done; the instance must be reset or freed.
    Error = 3,
    /// The model cannot go on.
    Fatal = 4,
}
