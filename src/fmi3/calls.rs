//! The FMI 3.0 table of calls (the state machines of sections 3.2 and 4.2 of the standard, with
//! FMI 2.0's state names where the states are the same: Step Mode is `StepComplete`, a discarded
//! step `StepFailed`): every fmi3 function that takes an instance, with the states it is allowed
//! in. The trampoline checks each call against its entry here before anything else runs.

use crate::fmi::machine::{
    self, mask, Call, Interface, State::*, GETTERS, LIVE, ME_AFTER_INIT, RUNNING, SETTERS, SET_REALS,
};
use crate::fmi::Standard::Fmi3;

const fn call(name: &'static str, allowed: u16) -> Call {
    machine::call(Fmi3, name, allowed, None)
}

const fn cs(name: &'static str, allowed: u16) -> Call {
    machine::call(Fmi3, name, allowed, Some(Interface::CoSimulation))
}

const fn me(name: &'static str, allowed: u16) -> Call {
    machine::call(Fmi3, name, allowed, Some(Interface::ModelExchange))
}

const fn never(name: &'static str, why: &'static str) -> Call {
    machine::never(Fmi3, name, None, why)
}

const NO_CLOCKS: &str = "this FMU declares no clocks";

pub const SET_DEBUG_LOGGING: Call = call("fmi3SetDebugLogging", LIVE);
pub const FREE_INSTANCE: Call = call("fmi3FreeInstance", LIVE);
pub const ENTER_INITIALIZATION_MODE: Call = call("fmi3EnterInitializationMode", mask(&[Instantiated]));
pub const EXIT_INITIALIZATION_MODE: Call = call("fmi3ExitInitializationMode", mask(&[InitializationMode]));
/// Model exchange's event mode; co-simulation declares hasEventMode="false" and never enters it.
pub const ENTER_EVENT_MODE: Call = call("fmi3EnterEventMode", mask(&[EventMode, ContinuousTimeMode]));
pub const TERMINATE: Call = call("fmi3Terminate", RUNNING);
pub const RESET: Call = call("fmi3Reset", LIVE);

pub const GET_FLOAT64: Call = call("fmi3GetFloat64", GETTERS);
pub const GET_INT32: Call = call("fmi3GetInt32", GETTERS);
pub const GET_BOOLEAN: Call = call("fmi3GetBoolean", GETTERS);
pub const GET_STRING: Call = call("fmi3GetString", GETTERS);
pub const SET_FLOAT64: Call = call("fmi3SetFloat64", SET_REALS);
pub const SET_INT32: Call = call("fmi3SetInt32", SETTERS);
pub const SET_BOOLEAN: Call = call("fmi3SetBoolean", SETTERS);
pub const SET_STRING: Call = call("fmi3SetString", SETTERS);

// The types no variable here has: allowed where their kind is, and refused by the instance with
// what the value reference is.
pub const GET_FLOAT32: Call = call("fmi3GetFloat32", GETTERS);
pub const GET_INT8: Call = call("fmi3GetInt8", GETTERS);
pub const GET_UINT8: Call = call("fmi3GetUInt8", GETTERS);
pub const GET_INT16: Call = call("fmi3GetInt16", GETTERS);
pub const GET_UINT16: Call = call("fmi3GetUInt16", GETTERS);
pub const GET_UINT32: Call = call("fmi3GetUInt32", GETTERS);
pub const GET_INT64: Call = call("fmi3GetInt64", GETTERS);
pub const GET_UINT64: Call = call("fmi3GetUInt64", GETTERS);
pub const GET_BINARY: Call = call("fmi3GetBinary", GETTERS);
pub const SET_FLOAT32: Call = call("fmi3SetFloat32", SET_REALS);
pub const SET_INT8: Call = call("fmi3SetInt8", SETTERS);
pub const SET_UINT8: Call = call("fmi3SetUInt8", SETTERS);
pub const SET_INT16: Call = call("fmi3SetInt16", SETTERS);
pub const SET_UINT16: Call = call("fmi3SetUInt16", SETTERS);
pub const SET_UINT32: Call = call("fmi3SetUInt32", SETTERS);
pub const SET_INT64: Call = call("fmi3SetInt64", SETTERS);
pub const SET_UINT64: Call = call("fmi3SetUInt64", SETTERS);
pub const SET_BINARY: Call = call("fmi3SetBinary", SETTERS);

pub const GET_NUMBER_OF_VARIABLE_DEPENDENCIES: Call = never(
    "fmi3GetNumberOfVariableDependencies",
    "the modelDescription declares no dependencies (every unknown may depend on every known)",
);
pub const GET_VARIABLE_DEPENDENCIES: Call = never(
    "fmi3GetVariableDependencies",
    "the modelDescription declares no dependencies (every unknown may depend on every known)",
);

pub const GET_FMU_STATE: Call = call("fmi3GetFMUState", LIVE);
pub const SET_FMU_STATE: Call = call("fmi3SetFMUState", LIVE);
pub const FREE_FMU_STATE: Call = call("fmi3FreeFMUState", LIVE);
pub const SERIALIZED_FMU_STATE_SIZE: Call = call("fmi3SerializedFMUStateSize", LIVE);
pub const SERIALIZE_FMU_STATE: Call = call("fmi3SerializeFMUState", LIVE);
pub const DESERIALIZE_FMU_STATE: Call = call("fmi3DeserializeFMUState", LIVE);

pub const GET_DIRECTIONAL_DERIVATIVE: Call = call("fmi3GetDirectionalDerivative", GETTERS);
pub const GET_ADJOINT_DERIVATIVE: Call = never(
    "fmi3GetAdjointDerivative",
    "providesAdjointDerivatives is false (fmi3GetDirectionalDerivative is provided)",
);

pub const ENTER_CONFIGURATION_MODE: Call = never("fmi3EnterConfigurationMode", "this FMU has no structural parameters");
pub const EXIT_CONFIGURATION_MODE: Call = never("fmi3ExitConfigurationMode", "this FMU has no structural parameters");

pub const GET_CLOCK: Call = never("fmi3GetClock", NO_CLOCKS);
pub const SET_CLOCK: Call = never("fmi3SetClock", NO_CLOCKS);
pub const GET_INTERVAL_DECIMAL: Call = never("fmi3GetIntervalDecimal", NO_CLOCKS);
pub const GET_INTERVAL_FRACTION: Call = never("fmi3GetIntervalFraction", NO_CLOCKS);
pub const GET_SHIFT_DECIMAL: Call = never("fmi3GetShiftDecimal", NO_CLOCKS);
pub const GET_SHIFT_FRACTION: Call = never("fmi3GetShiftFraction", NO_CLOCKS);
pub const SET_INTERVAL_DECIMAL: Call = never("fmi3SetIntervalDecimal", NO_CLOCKS);
pub const SET_INTERVAL_FRACTION: Call = never("fmi3SetIntervalFraction", NO_CLOCKS);
pub const SET_SHIFT_DECIMAL: Call = never("fmi3SetShiftDecimal", NO_CLOCKS);
pub const SET_SHIFT_FRACTION: Call = never("fmi3SetShiftFraction", NO_CLOCKS);

/// Discrete states: none, so evaluating them changes nothing.
pub const EVALUATE_DISCRETE_STATES: Call = call("fmi3EvaluateDiscreteStates", mask(&[EventMode]));
pub const UPDATE_DISCRETE_STATES: Call = call("fmi3UpdateDiscreteStates", mask(&[EventMode]));

// Model exchange.
pub const ENTER_CONTINUOUS_TIME_MODE: Call = me("fmi3EnterContinuousTimeMode", mask(&[EventMode]));
pub const COMPLETED_INTEGRATOR_STEP: Call = me("fmi3CompletedIntegratorStep", mask(&[ContinuousTimeMode]));
pub const SET_TIME: Call = me("fmi3SetTime", mask(&[EventMode, ContinuousTimeMode]));
pub const SET_CONTINUOUS_STATES: Call = me("fmi3SetContinuousStates", mask(&[ContinuousTimeMode]));
pub const GET_CONTINUOUS_STATE_DERIVATIVES: Call = me("fmi3GetContinuousStateDerivatives", ME_AFTER_INIT);
pub const GET_EVENT_INDICATORS: Call = me("fmi3GetEventIndicators", ME_AFTER_INIT | InitializationMode as u16);
pub const GET_CONTINUOUS_STATES: Call = me("fmi3GetContinuousStates", ME_AFTER_INIT | InitializationMode as u16);
pub const GET_NOMINALS_OF_CONTINUOUS_STATES: Call = me(
    "fmi3GetNominalsOfContinuousStates",
    ME_AFTER_INIT | Instantiated as u16 | InitializationMode as u16,
);
pub const GET_NUMBER_OF_EVENT_INDICATORS: Call = me("fmi3GetNumberOfEventIndicators", LIVE);
pub const GET_NUMBER_OF_CONTINUOUS_STATES: Call = me("fmi3GetNumberOfContinuousStates", LIVE);

// Co-simulation.
/// From event mode, which co-simulation here never enters (hasEventMode="false").
pub const ENTER_STEP_MODE: Call = cs("fmi3EnterStepMode", mask(&[EventMode]));
pub const GET_OUTPUT_DERIVATIVES: Call = machine::never(
    Fmi3,
    "fmi3GetOutputDerivatives",
    Some(Interface::CoSimulation),
    "maxOutputDerivativeOrder is 0",
);
pub const DO_STEP: Call = cs("fmi3DoStep", mask(&[StepComplete]));

// Scheduled execution.
pub const ACTIVATE_MODEL_PARTITION: Call =
    never("fmi3ActivateModelPartition", "this FMU provides no Scheduled Execution");

/// Every call that takes an instance, in the order of fmi3Functions.h.
pub const ALL_CALLS: &[Call] = &[
    SET_DEBUG_LOGGING,
    FREE_INSTANCE,
    ENTER_INITIALIZATION_MODE,
    EXIT_INITIALIZATION_MODE,
    ENTER_EVENT_MODE,
    TERMINATE,
    RESET,
    GET_FLOAT32,
    GET_FLOAT64,
    GET_INT8,
    GET_UINT8,
    GET_INT16,
    GET_UINT16,
    GET_INT32,
    GET_UINT32,
    GET_INT64,
    GET_UINT64,
    GET_BOOLEAN,
    GET_STRING,
    GET_BINARY,
    GET_CLOCK,
    SET_FLOAT32,
    SET_FLOAT64,
    SET_INT8,
    SET_UINT8,
    SET_INT16,
    SET_UINT16,
    SET_INT32,
    SET_UINT32,
    SET_INT64,
    SET_UINT64,
    SET_BOOLEAN,
    SET_STRING,
    SET_BINARY,
    SET_CLOCK,
    GET_NUMBER_OF_VARIABLE_DEPENDENCIES,
    GET_VARIABLE_DEPENDENCIES,
    GET_FMU_STATE,
    SET_FMU_STATE,
    FREE_FMU_STATE,
    SERIALIZED_FMU_STATE_SIZE,
    SERIALIZE_FMU_STATE,
    DESERIALIZE_FMU_STATE,
    GET_DIRECTIONAL_DERIVATIVE,
    GET_ADJOINT_DERIVATIVE,
    ENTER_CONFIGURATION_MODE,
    EXIT_CONFIGURATION_MODE,
    GET_INTERVAL_DECIMAL,
    GET_INTERVAL_FRACTION,
    GET_SHIFT_DECIMAL,
    GET_SHIFT_FRACTION,
    SET_INTERVAL_DECIMAL,
    SET_INTERVAL_FRACTION,
    SET_SHIFT_DECIMAL,
    SET_SHIFT_FRACTION,
    EVALUATE_DISCRETE_STATES,
    UPDATE_DISCRETE_STATES,
    ENTER_CONTINUOUS_TIME_MODE,
    COMPLETED_INTEGRATOR_STEP,
    SET_TIME,
    SET_CONTINUOUS_STATES,
    GET_CONTINUOUS_STATE_DERIVATIVES,
    GET_EVENT_INDICATORS,
    GET_CONTINUOUS_STATES,
    GET_NOMINALS_OF_CONTINUOUS_STATES,
    GET_NUMBER_OF_EVENT_INDICATORS,
    GET_NUMBER_OF_CONTINUOUS_STATES,
    ENTER_STEP_MODE,
    GET_OUTPUT_DERIVATIVES,
    DO_STEP,
    ACTIVATE_MODEL_PARTITION,
];

#[cfg(test)]
mod tests {
    use super::*;
    use crate::fmi::machine::State;

    #[test]
    fn every_fmi3_function_with_an_instance_is_in_the_table_once() {
        let mut names: Vec<_> = ALL_CALLS.iter().map(|c| c.name).collect();
        names.sort();
        names.dedup();
        assert_eq!(names.len(), ALL_CALLS.len());
        // fmi3Functions.h declares 75 functions: these, fmi3GetVersion and the three instantiate
        // functions.
        assert_eq!(ALL_CALLS.len(), 71);
        assert!(ALL_CALLS
            .iter()
            .all(|c| c.name.starts_with("fmi3") && !c.allows(State::Fatal)));
    }

    #[test]
    fn the_refusals_read_in_fmi3_words() {
        assert_eq!(DO_STEP.expected(), "StepMode");
        assert_eq!(
            TERMINATE.expected(),
            "StepMode or StepDiscarded or StepCanceled or EventMode or ContinuousTimeMode"
        );
        assert!(GET_CLOCK.expected().contains("no clocks"));
        assert!(!SET_INT32.allows(State::ContinuousTimeMode) && SET_FLOAT64.allows(State::ContinuousTimeMode));
    }
}
