//! The state machines of FMI 2.0 and FMI 3.0, co-simulation and model exchange, as data: the states
//! of all four, and the shape of a table of calls (each function's name with the states it is
//! allowed in); each standard's table is in its front end (`fmi2::calls`, `fmi3::calls`). The
//! trampoline in `ffi` checks every call against its table before anything else runs. The
//! interfaces share Instantiated, InitializationMode, Terminated, Error and Fatal; the step states
//! are co-simulation's alone and the event and continuous-time modes model exchange's, so a call of
//! one interface is refused by the states of an instance of the other. FMI 3.0's states are FMI
//! 2.0's under other names (Step Mode is StepComplete, a discarded step StepFailed).

use super::Standard;

/// The states of co-simulation and model exchange. `StepInProgress` never arises: every step
/// completes before doStep returns. The values are bits of a [`Call::allowed`] mask; they
/// are also the state's code in a serialized FMU state.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum State {
    Instantiated = 1,
    InitializationMode = 2,
    StepComplete = 4,
    StepFailed = 8,
    StepCanceled = 16,
    Terminated = 32,
    Error = 64,
    Fatal = 128,
    EventMode = 256,
    ContinuousTimeMode = 512,
}

impl State {
    pub const ALL: [State; 10] = [
        State::Instantiated,
        State::InitializationMode,
        State::StepComplete,
        State::StepFailed,
        State::StepCanceled,
        State::Terminated,
        State::Error,
        State::Fatal,
        State::EventMode,
        State::ContinuousTimeMode,
    ];

    pub fn from_bits(b: u16) -> Option<State> {
        State::ALL.into_iter().find(|s| *s as u16 == b)
    }

    /// The state's name in the standard's text.
    pub fn name(self, standard: Standard) -> &'static str {
        match (standard, self) {
            (Standard::Fmi3, State::StepComplete) => "StepMode",
            (Standard::Fmi3, State::StepFailed) => "StepDiscarded",
            (_, s) => s.debug_name(),
        }
    }

    fn debug_name(self) -> &'static str {
        match self {
            State::Instantiated => "Instantiated",
            State::InitializationMode => "InitializationMode",
            State::StepComplete => "StepComplete",
            State::StepFailed => "StepFailed",
            State::StepCanceled => "StepCanceled",
            State::Terminated => "Terminated",
            State::Error => "Error",
            State::Fatal => "Fatal",
            State::EventMode => "EventMode",
            State::ContinuousTimeMode => "ContinuousTimeMode",
        }
    }
}

/// The interface an instance was instantiated for (fmi2Type; FMI 3.0's instantiate functions).
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum Interface {
    ModelExchange = 0,
    CoSimulation = 1,
}

impl Interface {
    pub fn name(self, standard: Standard) -> &'static str {
        match (standard, self) {
            (Standard::Fmi2, Interface::ModelExchange) => "fmi2ModelExchange",
            (Standard::Fmi2, Interface::CoSimulation) => "fmi2CoSimulation",
            (Standard::Fmi3, Interface::ModelExchange) => "Model Exchange",
            (Standard::Fmi3, Interface::CoSimulation) => "Co-Simulation",
        }
    }
}

/// One C function: its standard and name, the states it may be called in (a bit mask of
/// [`State`]s), and the one interface it belongs to, if it is not common to both.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub struct Call {
    pub standard: Standard,
    pub name: &'static str,
    pub allowed: u16,
    pub only: Option<Interface>,
    /// Why a call allowed in no state is refused (empty for the others).
    pub never: &'static str,
}

impl Call {
    pub fn allows(&self, state: State) -> bool {
        self.allowed & state as u16 != 0
    }

    /// The allowed states in words, for the message that refuses a call.
    pub fn expected(&self) -> String {
        let names: Vec<&str> = State::ALL
            .iter()
            .filter(|s| self.allows(**s))
            .map(|s| s.name(self.standard))
            .collect();
        if names.is_empty() {
            // fmi2CancelStep: only StepInProgress, which this FMU never enters; FMI 3.0's clocks.
            self.never.into()
        } else {
            names.join(" or ")
        }
    }
}

pub const fn mask(states: &[State]) -> u16 {
    let mut bits = 0;
    let mut i = 0;
    while i < states.len() {
        bits |= states[i] as u16;
        i += 1;
    }
    bits
}

/// A call of `standard` common to both interfaces (`only` None), of one otherwise.
pub const fn call(standard: Standard, name: &'static str, allowed: u16, only: Option<Interface>) -> Call {
    Call {
        standard,
        name,
        allowed,
        only,
        never: "",
    }
}

/// A call that no state allows, and why.
pub const fn never(standard: Standard, name: &'static str, only: Option<Interface>, why: &'static str) -> Call {
    Call {
        standard,
        name,
        allowed: 0,
        only,
        never: why,
    }
}

use State::*;

/// Every state but Fatal: reset, free, FMU state and logging calls.
pub const LIVE: u16 = mask(&[
    Instantiated,
    InitializationMode,
    StepComplete,
    StepFailed,
    StepCanceled,
    Terminated,
    Error,
    EventMode,
    ContinuousTimeMode,
]);
/// Once initialisation has begun.
pub const GETTERS: u16 = LIVE & !(Instantiated as u16);
/// Setting Reals: in continuous-time mode too (for continuous inputs only, which the instance checks).
pub const SET_REALS: u16 = mask(&[
    Instantiated,
    InitializationMode,
    StepComplete,
    EventMode,
    ContinuousTimeMode,
]);
/// Setting the other types: not in continuous-time mode.
pub const SETTERS: u16 = mask(&[Instantiated, InitializationMode, StepComplete, EventMode]);
/// Terminating: from a step or a mode of either interface.
pub const RUNNING: u16 = mask(&[StepComplete, StepFailed, StepCanceled, EventMode, ContinuousTimeMode]);
/// Model exchange, once initialisation is over and until the instance is freed.
pub const ME_AFTER_INIT: u16 = mask(&[EventMode, ContinuousTimeMode, Terminated, Error]);
#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn state_bits_round_trip_and_fmi3_names_its_step_states() {
        for s in State::ALL {
            assert_eq!(State::from_bits(s as u16), Some(s));
            assert_eq!(s.name(Standard::Fmi2), format!("{s:?}"));
        }
        assert_eq!(State::from_bits(3), None);
        assert_eq!(State::StepComplete.name(Standard::Fmi3), "StepMode");
        assert_eq!(State::StepFailed.name(Standard::Fmi3), "StepDiscarded");
        assert!(State::ALL.iter().all(|s| (LIVE & *s as u16 != 0) != (*s == Fatal)));
    }
}
