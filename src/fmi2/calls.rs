//! The FMI 2.0 table of calls (sections 4.2.4 and 3.2.3, the calling sequences): every fmi2
//! function that takes an instance, with the states it is allowed in. The trampoline checks each
//! call against its entry here before anything else runs.

use crate::fmi::machine::{
    self, mask, Call, Interface, State::*, GETTERS, LIVE, ME_AFTER_INIT, RUNNING, SETTERS, SET_REALS,
};
use crate::fmi::Standard::Fmi2;

const fn call(name: &'static str, allowed: u16) -> Call {
    machine::call(Fmi2, name, allowed, None)
}

const fn cs(name: &'static str, allowed: u16) -> Call {
    machine::call(Fmi2, name, allowed, Some(Interface::CoSimulation))
}

const fn me(name: &'static str, allowed: u16) -> Call {
    machine::call(Fmi2, name, allowed, Some(Interface::ModelExchange))
}

const STATUS: u16 = mask(&[StepComplete, StepFailed, StepCanceled, Terminated]);

// ---- the table (FMI 2.0, sections 4.2.4 and 3.2.3, the calling sequences) --------------------------

pub const SET_DEBUG_LOGGING: Call = call("fmi2SetDebugLogging", LIVE);
pub const FREE_INSTANCE: Call = call("fmi2FreeInstance", LIVE);
pub const SETUP_EXPERIMENT: Call = call("fmi2SetupExperiment", mask(&[Instantiated]));
pub const ENTER_INITIALIZATION_MODE: Call = call("fmi2EnterInitializationMode", mask(&[Instantiated]));
pub const EXIT_INITIALIZATION_MODE: Call = call("fmi2ExitInitializationMode", mask(&[InitializationMode]));
pub const TERMINATE: Call = call("fmi2Terminate", RUNNING);
pub const RESET: Call = call("fmi2Reset", LIVE);
pub const GET_REAL: Call = call("fmi2GetReal", GETTERS);
pub const GET_INTEGER: Call = call("fmi2GetInteger", GETTERS);
pub const GET_BOOLEAN: Call = call("fmi2GetBoolean", GETTERS);
pub const GET_STRING: Call = call("fmi2GetString", GETTERS);
pub const SET_REAL: Call = call("fmi2SetReal", SET_REALS);
pub const SET_INTEGER: Call = call("fmi2SetInteger", SETTERS);
pub const SET_BOOLEAN: Call = call("fmi2SetBoolean", SETTERS);
pub const SET_STRING: Call = call("fmi2SetString", SETTERS);
pub const GET_FMU_STATE: Call = call("fmi2GetFMUstate", LIVE);
pub const SET_FMU_STATE: Call = call("fmi2SetFMUstate", LIVE);
pub const FREE_FMU_STATE: Call = call("fmi2FreeFMUstate", LIVE);
pub const SERIALIZED_FMU_STATE_SIZE: Call = call("fmi2SerializedFMUstateSize", LIVE);
pub const SERIALIZE_FMU_STATE: Call = call("fmi2SerializeFMUstate", LIVE);
pub const DESERIALIZE_FMU_STATE: Call = call("fmi2DeSerializeFMUstate", LIVE);
pub const GET_DIRECTIONAL_DERIVATIVE: Call = call("fmi2GetDirectionalDerivative", GETTERS);
pub const SET_REAL_INPUT_DERIVATIVES: Call = cs("fmi2SetRealInputDerivatives", SETTERS);
pub const GET_REAL_OUTPUT_DERIVATIVES: Call = cs(
    "fmi2GetRealOutputDerivatives",
    mask(&[StepComplete, StepFailed, StepCanceled, Terminated, Error]),
);
pub const DO_STEP: Call = cs("fmi2DoStep", mask(&[StepComplete]));
/// Allowed only in StepInProgress, which never arises here: always refused.
pub const CANCEL_STEP: Call = machine::never(
    Fmi2,
    "fmi2CancelStep",
    Some(Interface::CoSimulation),
    "only a step in progress can be canceled, and fmi2DoStep always completes before it returns",
);
pub const GET_STATUS: Call = cs("fmi2GetStatus", STATUS);
pub const GET_REAL_STATUS: Call = cs("fmi2GetRealStatus", STATUS);
pub const GET_INTEGER_STATUS: Call = cs("fmi2GetIntegerStatus", STATUS);
pub const GET_BOOLEAN_STATUS: Call = cs("fmi2GetBooleanStatus", STATUS);
pub const GET_STRING_STATUS: Call = cs("fmi2GetStringStatus", STATUS);

// Model exchange (section 3.2.3).
pub const ENTER_EVENT_MODE: Call = me("fmi2EnterEventMode", mask(&[EventMode, ContinuousTimeMode]));
pub const NEW_DISCRETE_STATES: Call = me("fmi2NewDiscreteStates", mask(&[EventMode]));
pub const ENTER_CONTINUOUS_TIME_MODE: Call = me("fmi2EnterContinuousTimeMode", mask(&[EventMode]));
pub const COMPLETED_INTEGRATOR_STEP: Call = me("fmi2CompletedIntegratorStep", mask(&[ContinuousTimeMode]));
pub const SET_TIME: Call = me("fmi2SetTime", mask(&[EventMode, ContinuousTimeMode]));
pub const SET_CONTINUOUS_STATES: Call = me("fmi2SetContinuousStates", mask(&[ContinuousTimeMode]));
pub const GET_DERIVATIVES: Call = me("fmi2GetDerivatives", ME_AFTER_INIT);
pub const GET_EVENT_INDICATORS: Call = me("fmi2GetEventIndicators", ME_AFTER_INIT | InitializationMode as u16);
pub const GET_CONTINUOUS_STATES: Call = me("fmi2GetContinuousStates", ME_AFTER_INIT | InitializationMode as u16);
pub const GET_NOMINALS_OF_CONTINUOUS_STATES: Call = me(
    "fmi2GetNominalsOfContinuousStates",
    ME_AFTER_INIT | Instantiated as u16 | InitializationMode as u16,
);

/// Every call that takes an instance (fmi2Instantiate, fmi2GetTypesPlatform and fmi2GetVersion do
/// not), in the order of fmi2Functions.h.
pub const ALL_CALLS: [Call; 41] = [
    SET_DEBUG_LOGGING,
    FREE_INSTANCE,
    SETUP_EXPERIMENT,
    ENTER_INITIALIZATION_MODE,
    EXIT_INITIALIZATION_MODE,
    TERMINATE,
    RESET,
    GET_REAL,
    GET_INTEGER,
    GET_BOOLEAN,
    GET_STRING,
    SET_REAL,
    SET_INTEGER,
    SET_BOOLEAN,
    SET_STRING,
    GET_FMU_STATE,
    SET_FMU_STATE,
    FREE_FMU_STATE,
    SERIALIZED_FMU_STATE_SIZE,
    SERIALIZE_FMU_STATE,
    DESERIALIZE_FMU_STATE,
    GET_DIRECTIONAL_DERIVATIVE,
    SET_REAL_INPUT_DERIVATIVES,
    GET_REAL_OUTPUT_DERIVATIVES,
    DO_STEP,
    CANCEL_STEP,
    GET_STATUS,
    GET_REAL_STATUS,
    GET_INTEGER_STATUS,
    GET_BOOLEAN_STATUS,
    GET_STRING_STATUS,
    ENTER_EVENT_MODE,
    NEW_DISCRETE_STATES,
    ENTER_CONTINUOUS_TIME_MODE,
    COMPLETED_INTEGRATOR_STEP,
    SET_TIME,
    SET_CONTINUOUS_STATES,
    GET_DERIVATIVES,
    GET_EVENT_INDICATORS,
    GET_CONTINUOUS_STATES,
    GET_NOMINALS_OF_CONTINUOUS_STATES,
];

#[cfg(test)]
mod tests {
    use super::*;
    use crate::fmi::machine::State;

    #[test]
    fn names_are_unique() {
        let mut names: Vec<_> = ALL_CALLS.iter().map(|c| c.name).collect();
        names.sort();
        names.dedup();
        assert_eq!(names.len(), ALL_CALLS.len());
    }

    #[test]
    fn no_call_but_none_is_allowed_in_fatal_and_the_expected_states_read_well() {
        assert!(ALL_CALLS.iter().all(|c| !c.allows(State::Fatal)));
        assert!(DO_STEP.allows(State::StepComplete) && !DO_STEP.allows(State::StepFailed));
        assert_eq!(
            TERMINATE.expected(),
            "StepComplete or StepFailed or StepCanceled or EventMode or ContinuousTimeMode"
        );
        // The interfaces' own states keep each other's calls out.
        assert!(!DO_STEP.allows(State::EventMode) && !DO_STEP.allows(State::ContinuousTimeMode));
        for c in [
            SET_TIME,
            SET_CONTINUOUS_STATES,
            NEW_DISCRETE_STATES,
            COMPLETED_INTEGRATOR_STEP,
        ] {
            assert!(!c.allows(State::StepComplete), "{}", c.name);
        }
        assert!(SET_REAL.allows(State::ContinuousTimeMode) && !SET_INTEGER.allows(State::ContinuousTimeMode));
        assert!(CANCEL_STEP.expected().contains("step in progress"));
    }
}
