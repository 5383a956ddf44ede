//! The exported model-exchange functions of fmi2Functions.h (section 3.2.2), over the same
//! trampoline, pointer checks and safe instance as the common and co-simulation ones.
#![allow(non_snake_case, non_camel_case_types)]

use super::{enter, shown, slice, slice_mut, Call, Status};
use super::{fmi2Boolean, fmi2Component, fmi2Real, fmi2Status};
use crate::fmi::ffi;
use crate::fmi::instance::Instance;
use crate::fmi2::calls as machine;
use libc::size_t;

/// fmi2EventInfo.
#[repr(C)]
#[derive(Clone, Copy, Debug, Default)]
pub struct fmi2EventInfo {
    pub newDiscreteStatesNeeded: fmi2Boolean,
    pub terminateSimulation: fmi2Boolean,
    pub nominalsOfContinuousStatesChanged: fmi2Boolean,
    pub valuesOfContinuousStatesChanged: fmi2Boolean,
    pub nextEventTimeDefined: fmi2Boolean,
    pub nextEventTime: fmi2Real,
}

// ---- the function types of fmi2FunctionTypes.h, model-exchange part ----------------------------------

pub type fmi2EnterEventModeTYPE = unsafe extern "C" fn(fmi2Component) -> fmi2Status;
pub type fmi2NewDiscreteStatesTYPE = unsafe extern "C" fn(fmi2Component, *mut fmi2EventInfo) -> fmi2Status;
pub type fmi2EnterContinuousTimeModeTYPE = unsafe extern "C" fn(fmi2Component) -> fmi2Status;
pub type fmi2CompletedIntegratorStepTYPE =
    unsafe extern "C" fn(fmi2Component, fmi2Boolean, *mut fmi2Boolean, *mut fmi2Boolean) -> fmi2Status;
pub type fmi2SetTimeTYPE = unsafe extern "C" fn(fmi2Component, fmi2Real) -> fmi2Status;
pub type fmi2SetContinuousStatesTYPE = unsafe extern "C" fn(fmi2Component, *const fmi2Real, size_t) -> fmi2Status;
pub type fmi2GetDerivativesTYPE = unsafe extern "C" fn(fmi2Component, *mut fmi2Real, size_t) -> fmi2Status;
pub type fmi2GetEventIndicatorsTYPE = unsafe extern "C" fn(fmi2Component, *mut fmi2Real, size_t) -> fmi2Status;
pub type fmi2GetContinuousStatesTYPE = unsafe extern "C" fn(fmi2Component, *mut fmi2Real, size_t) -> fmi2Status;
pub type fmi2GetNominalsOfContinuousStatesTYPE =
    unsafe extern "C" fn(fmi2Component, *mut fmi2Real, size_t) -> fmi2Status;

fn flag(b: bool) -> fmi2Boolean {
    fmi2Boolean::from(b)
}

#[no_mangle]
pub extern "C" fn fmi2EnterEventMode(c: fmi2Component) -> fmi2Status {
    enter(c, &machine::ENTER_EVENT_MODE, String::new, |s| {
        s.instance.enter_event_mode()
    })
}
const _: fmi2EnterEventModeTYPE = fmi2EnterEventMode;

#[no_mangle]
pub extern "C" fn fmi2NewDiscreteStates(c: fmi2Component, eventInfo: *mut fmi2EventInfo) -> fmi2Status {
    const CALL: Call = machine::NEW_DISCRETE_STATES;
    enter(c, &CALL, String::new, |s| {
        let Some([target]) = slice_mut(eventInfo, 1) else {
            return s.instance.refuse(CALL.name, "eventInfo is null");
        };
        let (status, info) = s.instance.new_discrete_states();
        *target = fmi2EventInfo {
            newDiscreteStatesNeeded: flag(info.new_discrete_states_needed),
            terminateSimulation: flag(info.terminate_simulation),
            nominalsOfContinuousStatesChanged: flag(info.nominals_changed),
            valuesOfContinuousStatesChanged: flag(info.values_changed),
            nextEventTimeDefined: flag(info.next_event_time.is_some()),
            nextEventTime: info.next_event_time.unwrap_or(0.0),
        };
        status
    })
}
const _: fmi2NewDiscreteStatesTYPE = fmi2NewDiscreteStates;

#[no_mangle]
pub extern "C" fn fmi2EnterContinuousTimeMode(c: fmi2Component) -> fmi2Status {
    enter(c, &machine::ENTER_CONTINUOUS_TIME_MODE, String::new, |s| {
        s.instance.enter_continuous_time_mode()
    })
}
const _: fmi2EnterContinuousTimeModeTYPE = fmi2EnterContinuousTimeMode;

#[no_mangle]
pub extern "C" fn fmi2CompletedIntegratorStep(
    c: fmi2Component,
    noSetFMUStatePriorToCurrentPoint: fmi2Boolean,
    enterEventMode: *mut fmi2Boolean,
    terminateSimulation: *mut fmi2Boolean,
) -> fmi2Status {
    const CALL: Call = machine::COMPLETED_INTEGRATOR_STEP;
    let args = || format!("noSetFMUStatePriorToCurrentPoint = {noSetFMUStatePriorToCurrentPoint}");
    enter(c, &CALL, args, |s| {
        let (Some([event]), Some([terminate])) = (slice_mut(enterEventMode, 1), slice_mut(terminateSimulation, 1))
        else {
            return s
                .instance
                .refuse(CALL.name, "enterEventMode or terminateSimulation is null");
        };
        let status = s.instance.completed_integrator_step(CALL.name);
        *event = flag(false);
        *terminate = flag(false);
        status
    })
}
const _: fmi2CompletedIntegratorStepTYPE = fmi2CompletedIntegratorStep;

#[no_mangle]
pub extern "C" fn fmi2SetTime(c: fmi2Component, time: fmi2Real) -> fmi2Status {
    enter(
        c,
        &machine::SET_TIME,
        || format!("time = {time}"),
        |s| s.instance.set_time(machine::SET_TIME.name, time),
    )
}
const _: fmi2SetTimeTYPE = fmi2SetTime;

#[no_mangle]
pub extern "C" fn fmi2SetContinuousStates(c: fmi2Component, x: *const fmi2Real, nx: size_t) -> fmi2Status {
    const CALL: Call = machine::SET_CONTINUOUS_STATES;
    enter(
        c,
        &CALL,
        || format!("x = {}", shown(x, nx)),
        |s| {
            let Some(x) = slice(x, nx) else {
                return s.instance.refuse(CALL.name, "x is null but nx > 0");
            };
            s.instance.set_continuous_states(CALL.name, x)
        },
    )
}
const _: fmi2SetContinuousStatesTYPE = fmi2SetContinuousStates;

fn get_array(
    c: fmi2Component,
    call: &Call,
    out: *mut fmi2Real,
    n: size_t,
    get: impl FnOnce(&mut Instance, &str, &mut [f64]) -> Status,
) -> fmi2Status {
    ffi::get_array(c, call, out, n, get) as fmi2Status
}

#[no_mangle]
pub extern "C" fn fmi2GetDerivatives(c: fmi2Component, derivatives: *mut fmi2Real, nx: size_t) -> fmi2Status {
    get_array(c, &machine::GET_DERIVATIVES, derivatives, nx, |i, call, out| {
        i.get_derivatives(call, out)
    })
}
const _: fmi2GetDerivativesTYPE = fmi2GetDerivatives;

#[no_mangle]
pub extern "C" fn fmi2GetEventIndicators(c: fmi2Component, eventIndicators: *mut fmi2Real, ni: size_t) -> fmi2Status {
    get_array(
        c,
        &machine::GET_EVENT_INDICATORS,
        eventIndicators,
        ni,
        |i, call, out| i.get_event_indicators(call, out),
    )
}
const _: fmi2GetEventIndicatorsTYPE = fmi2GetEventIndicators;

#[no_mangle]
pub extern "C" fn fmi2GetContinuousStates(c: fmi2Component, x: *mut fmi2Real, nx: size_t) -> fmi2Status {
    get_array(c, &machine::GET_CONTINUOUS_STATES, x, nx, |i, call, out| {
        i.get_continuous_states(call, out)
    })
}
const _: fmi2GetContinuousStatesTYPE = fmi2GetContinuousStates;

#[no_mangle]
pub extern "C" fn fmi2GetNominalsOfContinuousStates(
    c: fmi2Component,
    x_nominal: *mut fmi2Real,
    nx: size_t,
) -> fmi2Status {
    get_array(
        c,
        &machine::GET_NOMINALS_OF_CONTINUOUS_STATES,
        x_nominal,
        nx,
        |i, call, out| i.get_nominals(call, out),
    )
}
const _: fmi2GetNominalsOfContinuousStatesTYPE = fmi2GetNominalsOfContinuousStates;
