//! The exported model-exchange functions of fmi3Functions.h, and the event-mode calls FMI 3.0
//! shares between the interfaces, over the same trampoline and safe instance as FMI 2.0's.
#![allow(non_snake_case)]

use super::{calls, fmi3Boolean, fmi3Float64, fmi3Instance, fmi3InstanceTYPE, fmi3Status, run, status};
use crate::fmi::ffi::{self, out, shown, slice};
use crate::fmi::machine::Call;
use crate::fmi::Status;
use libc::size_t;

pub type fmi3UpdateDiscreteStatesTYPE = unsafe extern "C" fn(
    fmi3Instance,
    *mut fmi3Boolean,
    *mut fmi3Boolean,
    *mut fmi3Boolean,
    *mut fmi3Boolean,
    *mut fmi3Boolean,
    *mut fmi3Float64,
) -> fmi3Status;
pub type fmi3CompletedIntegratorStepTYPE =
    unsafe extern "C" fn(fmi3Instance, fmi3Boolean, *mut fmi3Boolean, *mut fmi3Boolean) -> fmi3Status;
pub type fmi3SetTimeTYPE = unsafe extern "C" fn(fmi3Instance, fmi3Float64) -> fmi3Status;
pub type fmi3SetContinuousStatesTYPE = unsafe extern "C" fn(fmi3Instance, *const fmi3Float64, size_t) -> fmi3Status;
/// fmi3GetContinuousStateDerivatives, -EventIndicators, -ContinuousStates, -NominalsOfContinuousStates.
pub type fmi3GetArrayTYPE = unsafe extern "C" fn(fmi3Instance, *mut fmi3Float64, size_t) -> fmi3Status;
pub type fmi3GetNumberTYPE = unsafe extern "C" fn(fmi3Instance, *mut size_t) -> fmi3Status;

#[no_mangle]
pub extern "C" fn fmi3EnterEventMode(instance: fmi3Instance) -> fmi3Status {
    run(instance, &calls::ENTER_EVENT_MODE, String::new, |s| {
        s.instance.enter_event_mode()
    })
}
const _: fmi3InstanceTYPE = fmi3EnterEventMode;

/// No discrete states here: nothing to evaluate.
#[no_mangle]
pub extern "C" fn fmi3EvaluateDiscreteStates(instance: fmi3Instance) -> fmi3Status {
    run(instance, &calls::EVALUATE_DISCRETE_STATES, String::new, |_| Status::Ok)
}
const _: fmi3InstanceTYPE = fmi3EvaluateDiscreteStates;

#[no_mangle]
pub extern "C" fn fmi3UpdateDiscreteStates(
    instance: fmi3Instance,
    discreteStatesNeedUpdate: *mut fmi3Boolean,
    terminateSimulation: *mut fmi3Boolean,
    nominalsOfContinuousStatesChanged: *mut fmi3Boolean,
    valuesOfContinuousStatesChanged: *mut fmi3Boolean,
    nextEventTimeDefined: *mut fmi3Boolean,
    nextEventTime: *mut fmi3Float64,
) -> fmi3Status {
    const CALL: Call = calls::UPDATE_DISCRETE_STATES;
    run(instance, &CALL, String::new, |s| {
        let (Some(update), Some(terminate), Some(nominals), Some(values), Some(defined), Some(next)) = (
            out(discreteStatesNeedUpdate),
            out(terminateSimulation),
            out(nominalsOfContinuousStatesChanged),
            out(valuesOfContinuousStatesChanged),
            out(nextEventTimeDefined),
            out(nextEventTime),
        ) else {
            return s.instance.refuse(CALL.name, "an output argument is null");
        };
        let (result, info) = s.instance.new_discrete_states();
        *update = info.new_discrete_states_needed;
        *terminate = info.terminate_simulation;
        *nominals = info.nominals_changed;
        *values = info.values_changed;
        *defined = info.next_event_time.is_some();
        *next = info.next_event_time.unwrap_or(0.0);
        result
    })
}
const _: fmi3UpdateDiscreteStatesTYPE = fmi3UpdateDiscreteStates;

#[no_mangle]
pub extern "C" fn fmi3EnterContinuousTimeMode(instance: fmi3Instance) -> fmi3Status {
    run(instance, &calls::ENTER_CONTINUOUS_TIME_MODE, String::new, |s| {
        s.instance.enter_continuous_time_mode()
    })
}
const _: fmi3InstanceTYPE = fmi3EnterContinuousTimeMode;

#[no_mangle]
pub extern "C" fn fmi3CompletedIntegratorStep(
    instance: fmi3Instance,
    noSetFMUStatePriorToCurrentPoint: fmi3Boolean,
    enterEventMode: *mut fmi3Boolean,
    terminateSimulation: *mut fmi3Boolean,
) -> fmi3Status {
    const CALL: Call = calls::COMPLETED_INTEGRATOR_STEP;
    let args = || format!("noSetFMUStatePriorToCurrentPoint = {noSetFMUStatePriorToCurrentPoint}");
    run(instance, &CALL, args, |s| {
        let (Some(event), Some(terminate)) = (out(enterEventMode), out(terminateSimulation)) else {
            return s
                .instance
                .refuse(CALL.name, "enterEventMode or terminateSimulation is null");
        };
        let result = s.instance.completed_integrator_step(CALL.name);
        (*event, *terminate) = (false, false);
        result
    })
}
const _: fmi3CompletedIntegratorStepTYPE = fmi3CompletedIntegratorStep;

#[no_mangle]
pub extern "C" fn fmi3SetTime(instance: fmi3Instance, time: fmi3Float64) -> fmi3Status {
    const CALL: Call = calls::SET_TIME;
    run(
        instance,
        &CALL,
        || format!("time = {time}"),
        |s| s.instance.set_time(CALL.name, time),
    )
}
const _: fmi3SetTimeTYPE = fmi3SetTime;

#[no_mangle]
pub extern "C" fn fmi3SetContinuousStates(
    instance: fmi3Instance,
    continuousStates: *const fmi3Float64,
    nContinuousStates: size_t,
) -> fmi3Status {
    const CALL: Call = calls::SET_CONTINUOUS_STATES;
    let (x, n) = (continuousStates, nContinuousStates);
    run(
        instance,
        &CALL,
        || format!("x = {}", shown(x, n)),
        |s| match slice(x, n) {
            Some(x) => s.instance.set_continuous_states(CALL.name, x),
            None => s
                .instance
                .refuse(CALL.name, "continuousStates is null but nContinuousStates > 0"),
        },
    )
}
const _: fmi3SetContinuousStatesTYPE = fmi3SetContinuousStates;

#[no_mangle]
pub extern "C" fn fmi3GetContinuousStateDerivatives(
    instance: fmi3Instance,
    derivatives: *mut fmi3Float64,
    nContinuousStates: size_t,
) -> fmi3Status {
    let call = &calls::GET_CONTINUOUS_STATE_DERIVATIVES;
    status(ffi::get_array(
        instance,
        call,
        derivatives,
        nContinuousStates,
        |i, c, o| i.get_derivatives(c, o),
    ))
}
const _: fmi3GetArrayTYPE = fmi3GetContinuousStateDerivatives;

#[no_mangle]
pub extern "C" fn fmi3GetEventIndicators(
    instance: fmi3Instance,
    eventIndicators: *mut fmi3Float64,
    nEventIndicators: size_t,
) -> fmi3Status {
    let call = &calls::GET_EVENT_INDICATORS;
    status(ffi::get_array(
        instance,
        call,
        eventIndicators,
        nEventIndicators,
        |i, c, o| i.get_event_indicators(c, o),
    ))
}
const _: fmi3GetArrayTYPE = fmi3GetEventIndicators;

#[no_mangle]
pub extern "C" fn fmi3GetContinuousStates(
    instance: fmi3Instance,
    continuousStates: *mut fmi3Float64,
    nContinuousStates: size_t,
) -> fmi3Status {
    let call = &calls::GET_CONTINUOUS_STATES;
    status(ffi::get_array(
        instance,
        call,
        continuousStates,
        nContinuousStates,
        |i, c, o| i.get_continuous_states(c, o),
    ))
}
const _: fmi3GetArrayTYPE = fmi3GetContinuousStates;

#[no_mangle]
pub extern "C" fn fmi3GetNominalsOfContinuousStates(
    instance: fmi3Instance,
    nominals: *mut fmi3Float64,
    nContinuousStates: size_t,
) -> fmi3Status {
    let call = &calls::GET_NOMINALS_OF_CONTINUOUS_STATES;
    status(ffi::get_array(
        instance,
        call,
        nominals,
        nContinuousStates,
        |i, c, o| i.get_nominals(c, o),
    ))
}
const _: fmi3GetArrayTYPE = fmi3GetNominalsOfContinuousStates;

/// The shared body of the two counts.
fn get_number(
    instance: fmi3Instance,
    call: &Call,
    n: *mut size_t,
    count: fn(&crate::fmi::instance::Instance) -> usize,
) -> fmi3Status {
    run(instance, call, String::new, |s| match out(n) {
        Some(target) => {
            *target = count(&s.instance);
            if s.instance.logs_calls() {
                s.returned = format!("n = {target}");
            }
            Status::Ok
        }
        None => s.instance.refuse(call.name, "the count's pointer is null"),
    })
}

#[no_mangle]
pub extern "C" fn fmi3GetNumberOfEventIndicators(instance: fmi3Instance, nEventIndicators: *mut size_t) -> fmi3Status {
    get_number(
        instance,
        &calls::GET_NUMBER_OF_EVENT_INDICATORS,
        nEventIndicators,
        |i| i.event_indicator_count(),
    )
}
const _: fmi3GetNumberTYPE = fmi3GetNumberOfEventIndicators;

#[no_mangle]
pub extern "C" fn fmi3GetNumberOfContinuousStates(
    instance: fmi3Instance,
    nContinuousStates: *mut size_t,
) -> fmi3Status {
    get_number(
        instance,
        &calls::GET_NUMBER_OF_CONTINUOUS_STATES,
        nContinuousStates,
        |i| i.state_count(),
    )
}
const _: fmi3GetNumberTYPE = fmi3GetNumberOfContinuousStates;
