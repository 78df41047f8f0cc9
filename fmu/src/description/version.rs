//! Which FMI version a description or an FMU is written for: the switch every writer takes.

/// The FMI version a description or an FMU is written for.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Hash)]
pub enum FmiVersion {
    /// FMI 2.0: `guid`, `ScalarVariable`, ModelStructure by index.
    Fmi2,
    /// FMI 3.0: `instantiationToken`, typed variables, ModelStructure by value reference.
    Fmi3,
}
