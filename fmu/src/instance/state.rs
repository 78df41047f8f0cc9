//! The FMI state machine, written once for both versions: the states, the sets of states in
//! which each function may be called, and the two interfaces.

/// The states of the FMI 2.0 state machine (standard, section 3.2.3 and 4.2.4); FMI 3.0's map
/// onto them (Step Mode is `StepComplete`, Step Discarded `StepFailed`).
#[derive(Debug, Clone, Copy, PartialEq, Eq, serde::Serialize, serde::Deserialize)]
pub enum ModelState {
    Instantiated = 1 << 0,
    InitializationMode = 1 << 1,
    EventMode = 1 << 2,
    ContinuousTimeMode = 1 << 3,
    StepComplete = 1 << 4,
    StepFailed = 1 << 5,
    StepCanceled = 1 << 6,
    Terminated = 1 << 7,
    Error = 1 << 8,
    Fatal = 1 << 9,
}

impl ModelState {
    /// The state's name, as the logs give it.
    pub fn name(self) -> &'static str {
        match self {
            ModelState::Instantiated => "Instantiated",
            ModelState::InitializationMode => "InitializationMode",
            ModelState::EventMode => "EventMode",
            ModelState::ContinuousTimeMode => "ContinuousTimeMode",
            ModelState::StepComplete => "StepComplete",
            ModelState::StepFailed => "StepFailed",
            ModelState::StepCanceled => "StepCanceled",
            ModelState::Terminated => "Terminated",
            ModelState::Error => "Error",
            ModelState::Fatal => "Fatal",
        }
    }
}

/// Sets of states in which a function may be called (after the Reference FMUs' masks).
pub mod mask {
    use super::ModelState::*;
    const fn m(s: super::ModelState) -> u32 {
        s as u32
    }
    pub const ANY: u32 = m(Instantiated)
        | m(InitializationMode)
        | m(EventMode)
        | m(ContinuousTimeMode)
        | m(StepComplete)
        | m(StepFailed)
        | m(StepCanceled)
        | m(Terminated)
        | m(Error);
    pub const SETUP: u32 = m(Instantiated);
    pub const EXIT_INIT: u32 = m(InitializationMode);
    pub const TERMINATE: u32 =
        m(EventMode) | m(ContinuousTimeMode) | m(StepComplete) | m(StepFailed);
    /// Every state but Instantiated.
    pub const GET: u32 = ANY & !m(Instantiated);
    pub const SET_REAL: u32 = m(Instantiated)
        | m(InitializationMode)
        | m(EventMode)
        | m(ContinuousTimeMode)
        | m(StepComplete);
    pub const SET_DISCRETE: u32 =
        m(Instantiated) | m(InitializationMode) | m(EventMode) | m(StepComplete);
    pub const ENTER_EVENT: u32 = m(EventMode) | m(ContinuousTimeMode);
    pub const EVENT: u32 = m(EventMode);
    pub const CONTINUOUS: u32 = m(ContinuousTimeMode);
    pub const SET_TIME: u32 = m(EventMode) | m(ContinuousTimeMode);
    pub const GET_STATES: u32 =
        m(InitializationMode) | m(EventMode) | m(ContinuousTimeMode) | m(Terminated) | m(Error);
    pub const GET_DERIVATIVES: u32 =
        m(EventMode) | m(ContinuousTimeMode) | m(Terminated) | m(Error);
    pub const NOMINALS: u32 =
        m(Instantiated) | m(EventMode) | m(ContinuousTimeMode) | m(Terminated) | m(Error);
    pub const INPUT_DERIVATIVES: u32 = m(Instantiated) | m(InitializationMode) | m(StepComplete);
    pub const OUTPUT_DERIVATIVES: u32 =
        m(StepComplete) | m(StepFailed) | m(StepCanceled) | m(Terminated) | m(Error);
    pub const DO_STEP: u32 = m(StepComplete);
    /// FMI 3.0 co-simulation's step mode.
    pub const STEP_MODE: u32 = m(StepComplete);
    /// fmi3EnterEventMode: from continuous-time mode (model exchange) or step mode
    /// (co-simulation with event mode).
    pub const ENTER_EVENT_FMI3: u32 = ENTER_EVENT | STEP_MODE;
    pub const STATUS: u32 = m(StepComplete) | m(StepFailed) | m(Terminated);
    pub const NONE: u32 = 0;
}

/// Model exchange or co-simulation.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum Interface {
    ModelExchange,
    CoSimulation,
}
