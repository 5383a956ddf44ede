//! The exported `fmi3*` C functions (fmi3Functions.h): common and co-simulation functions here,
//! model exchange in `model_exchange`, what these FMUs do not provide (clocks, configuration,
//! scheduled execution, the types no variable has) in `unsupported`.
//!
//! Every entry point goes through the shared trampoline [`ffi::enter`], the same one FMI 2.0 uses,
//! and maps its status to an `fmi3Status`; arrays (`<Dimension>`) are expanded into their elements
//! by the instance ([`crate::fmi::instance::Instance::get_served`]). Each export is checked against
//! the function type of fmi3FunctionTypes.h at compile time (`const _: fmi3...TYPE = fmi3...;`).
#![allow(non_snake_case, non_camel_case_types, clippy::missing_safety_doc)]
#![deny(clippy::undocumented_unsafe_blocks)]

use super::calls;
use crate::fmi::ffi::{self, brief, c_str, enter, out, shown, slice, slice_mut, Slot};
use crate::fmi::instance::Logger;
use crate::fmi::machine::{Call, Interface};
use crate::fmi::{Category, Standard, Status};
use crate::variables::{Value, VarType};
use libc::{c_char, c_int, c_void, size_t};
use std::ffi::CString;
use std::panic::catch_unwind;
use std::path::PathBuf;

pub type fmi3Instance = *mut c_void;
pub type fmi3InstanceEnvironment = *mut c_void;
pub type fmi3FMUState = *mut c_void;
pub type fmi3ValueReference = u32;
pub type fmi3Float64 = f64;
pub type fmi3Int32 = i32;
/// C99 `bool`. Arrays of it coming from the host are read as bytes (any non-zero byte is true),
/// so that a host's stray value is never a Rust `bool` other than 0 or 1.
pub type fmi3Boolean = bool;
pub type fmi3Char = c_char;
pub type fmi3String = *const fmi3Char;
pub type fmi3Byte = u8;
/// C enum (`int`).
pub type fmi3Status = c_int;

mod model_exchange;
mod unsupported;
pub use model_exchange::*;
pub use unsupported::*;

pub type fmi3LogMessageCallback =
    Option<unsafe extern "C" fn(fmi3InstanceEnvironment, fmi3Status, fmi3String, fmi3String)>;
pub type fmi3IntermediateUpdateCallback = Option<
    unsafe extern "C" fn(
        fmi3InstanceEnvironment,
        fmi3Float64,
        fmi3Boolean,
        fmi3Boolean,
        fmi3Boolean,
        fmi3Boolean,
        *mut fmi3Boolean,
        *mut fmi3Float64,
    ),
>;

// ---- the function types of fmi3FunctionTypes.h (FMI 3.0), common and co-simulation parts ----------

pub type fmi3GetVersionTYPE = unsafe extern "C" fn() -> *const c_char;
pub type fmi3SetDebugLoggingTYPE =
    unsafe extern "C" fn(fmi3Instance, fmi3Boolean, size_t, *const fmi3String) -> fmi3Status;
pub type fmi3InstantiateModelExchangeTYPE = unsafe extern "C" fn(
    fmi3String,
    fmi3String,
    fmi3String,
    fmi3Boolean,
    fmi3Boolean,
    fmi3InstanceEnvironment,
    fmi3LogMessageCallback,
) -> fmi3Instance;
pub type fmi3InstantiateCoSimulationTYPE = unsafe extern "C" fn(
    fmi3String,
    fmi3String,
    fmi3String,
    fmi3Boolean,
    fmi3Boolean,
    fmi3Boolean,
    fmi3Boolean,
    *const fmi3ValueReference,
    size_t,
    fmi3InstanceEnvironment,
    fmi3LogMessageCallback,
    fmi3IntermediateUpdateCallback,
) -> fmi3Instance;
pub type fmi3FreeInstanceTYPE = unsafe extern "C" fn(fmi3Instance);
pub type fmi3EnterInitializationModeTYPE =
    unsafe extern "C" fn(fmi3Instance, fmi3Boolean, fmi3Float64, fmi3Float64, fmi3Boolean, fmi3Float64) -> fmi3Status;
pub type fmi3InstanceTYPE = unsafe extern "C" fn(fmi3Instance) -> fmi3Status;
pub type fmi3GetFloat64TYPE =
    unsafe extern "C" fn(fmi3Instance, *const fmi3ValueReference, size_t, *mut fmi3Float64, size_t) -> fmi3Status;
pub type fmi3GetInt32TYPE =
    unsafe extern "C" fn(fmi3Instance, *const fmi3ValueReference, size_t, *mut fmi3Int32, size_t) -> fmi3Status;
pub type fmi3GetBooleanTYPE =
    unsafe extern "C" fn(fmi3Instance, *const fmi3ValueReference, size_t, *mut fmi3Boolean, size_t) -> fmi3Status;
pub type fmi3GetStringTYPE =
    unsafe extern "C" fn(fmi3Instance, *const fmi3ValueReference, size_t, *mut fmi3String, size_t) -> fmi3Status;
pub type fmi3SetFloat64TYPE =
    unsafe extern "C" fn(fmi3Instance, *const fmi3ValueReference, size_t, *const fmi3Float64, size_t) -> fmi3Status;
pub type fmi3SetInt32TYPE =
    unsafe extern "C" fn(fmi3Instance, *const fmi3ValueReference, size_t, *const fmi3Int32, size_t) -> fmi3Status;
/// `const fmi3Boolean values[]`, read as bytes (see [`fmi3Boolean`]).
pub type fmi3SetBooleanTYPE =
    unsafe extern "C" fn(fmi3Instance, *const fmi3ValueReference, size_t, *const u8, size_t) -> fmi3Status;
pub type fmi3SetStringTYPE =
    unsafe extern "C" fn(fmi3Instance, *const fmi3ValueReference, size_t, *const fmi3String, size_t) -> fmi3Status;
pub type fmi3GetFMUStateTYPE = unsafe extern "C" fn(fmi3Instance, *mut fmi3FMUState) -> fmi3Status;
pub type fmi3SetFMUStateTYPE = unsafe extern "C" fn(fmi3Instance, fmi3FMUState) -> fmi3Status;
pub type fmi3FreeFMUStateTYPE = unsafe extern "C" fn(fmi3Instance, *mut fmi3FMUState) -> fmi3Status;
pub type fmi3SerializedFMUStateSizeTYPE = unsafe extern "C" fn(fmi3Instance, fmi3FMUState, *mut size_t) -> fmi3Status;
pub type fmi3SerializeFMUStateTYPE =
    unsafe extern "C" fn(fmi3Instance, fmi3FMUState, *mut fmi3Byte, size_t) -> fmi3Status;
pub type fmi3DeserializeFMUStateTYPE =
    unsafe extern "C" fn(fmi3Instance, *const fmi3Byte, size_t, *mut fmi3FMUState) -> fmi3Status;
pub type fmi3GetDirectionalDerivativeTYPE = unsafe extern "C" fn(
    fmi3Instance,
    *const fmi3ValueReference,
    size_t,
    *const fmi3ValueReference,
    size_t,
    *const fmi3Float64,
    size_t,
    *mut fmi3Float64,
    size_t,
) -> fmi3Status;
pub type fmi3DoStepTYPE = unsafe extern "C" fn(
    fmi3Instance,
    fmi3Float64,
    fmi3Float64,
    fmi3Boolean,
    *mut fmi3Boolean,
    *mut fmi3Boolean,
    *mut fmi3Boolean,
    *mut fmi3Float64,
) -> fmi3Status;

/// An `fmi3Status` from the shared layer's status (the same values).
fn status(s: Status) -> fmi3Status {
    s as fmi3Status
}

/// The shared trampoline, answering with an `fmi3Status`.
fn run(
    c: fmi3Instance,
    call: &Call,
    args: impl FnOnce() -> String,
    body: impl FnOnce(&mut Slot) -> Status,
) -> fmi3Status {
    status(enter(c, call, args, body))
}

/// The host's logger (fmi3LogMessageCallback), callable from safe code.
struct HostLogger {
    callback: unsafe extern "C" fn(fmi3InstanceEnvironment, fmi3Status, fmi3String, fmi3String),
    environment: fmi3InstanceEnvironment,
}

// SAFETY: FMI 3.0 requires the callback and the instance environment to stay valid for the
// instance's life, and calls on one instance are never concurrent, so moving the logger with the
// instance to another thread is sound.
unsafe impl Send for HostLogger {}

impl HostLogger {
    fn log(&self, status: Status, category: &str, message: &str) {
        // FMI 3.0's message is plain text, not a printf format: only NULs are dropped.
        let text = CString::new(message.replace('\0', " ")).expect("NULs removed");
        let category = CString::new(category).unwrap_or_default();
        // SAFETY: the callback is the host's logger, valid for the instance's life (see above); both
        // strings are NUL-terminated and outlive the call.
        unsafe { (self.callback)(self.environment, status as fmi3Status, category.as_ptr(), text.as_ptr()) }
    }
}

// ---- inquiry, creation and destruction ------------------------------------------------------------

#[no_mangle]
pub extern "C" fn fmi3GetVersion() -> *const c_char {
    c"3.0".as_ptr()
}
const _: fmi3GetVersionTYPE = fmi3GetVersion;

/// The arguments both instantiate functions have.
struct Common {
    name: fmi3String,
    token: fmi3String,
    resource_path: fmi3String,
    logging_on: bool,
    environment: fmi3InstanceEnvironment,
    log_message: fmi3LogMessageCallback,
}

impl Common {
    fn new(
        name: fmi3String,
        token: fmi3String,
        resource_path: fmi3String,
        logging_on: bool,
        environment: fmi3InstanceEnvironment,
        log_message: fmi3LogMessageCallback,
    ) -> Common {
        Common {
            name,
            token,
            resource_path,
            logging_on,
            environment,
            log_message,
        }
    }
}

fn logger_of(c: &Common) -> Logger {
    match c.log_message {
        Some(callback) => {
            let host = HostLogger {
                callback,
                environment: c.environment,
            };
            Box::new(move |s, cat, msg| host.log(s, cat, msg))
        }
        None => Box::new(|_, _, _| {}),
    }
}

/// FMI 3.0 passes the resources as a path (with a trailing separator), not a URI; `None` without.
fn resources_of(path: fmi3String) -> Option<PathBuf> {
    c_str(path).filter(|p| !p.is_empty()).map(PathBuf::from)
}

/// A refusal before any instance exists: logged through the host's logger, null returned.
fn refuse_instantiation(logger: &Logger, call: &str, message: &str) -> fmi3Instance {
    logger(Status::Error, Category::Error.name(), &format!("{call}: {message}"));
    std::ptr::null_mut()
}

fn instantiate(call: &'static str, interface: Interface, c: Common, refusal: Option<String>) -> fmi3Instance {
    let logger = logger_of(&c);
    if let Some(why) = refusal {
        return refuse_instantiation(&logger, call, &why);
    }
    ffi::instantiate(ffi::Request {
        standard: Standard::Fmi3,
        call,
        name: c_str(c.name),
        interface,
        token: c_str(c.token),
        resources: resources_of(c.resource_path),
        logging_on: c.logging_on,
        logger,
    })
}

#[no_mangle]
pub extern "C" fn fmi3InstantiateModelExchange(
    instanceName: fmi3String,
    instantiationToken: fmi3String,
    resourcePath: fmi3String,
    _visible: fmi3Boolean,
    loggingOn: fmi3Boolean,
    instanceEnvironment: fmi3InstanceEnvironment,
    logMessage: fmi3LogMessageCallback,
) -> fmi3Instance {
    let common = Common::new(
        instanceName,
        instantiationToken,
        resourcePath,
        loggingOn,
        instanceEnvironment,
        logMessage,
    );
    catch_unwind(|| instantiate("fmi3InstantiateModelExchange", Interface::ModelExchange, common, None))
        .unwrap_or(std::ptr::null_mut())
}
const _: fmi3InstantiateModelExchangeTYPE = fmi3InstantiateModelExchange;

#[no_mangle]
pub extern "C" fn fmi3InstantiateCoSimulation(
    instanceName: fmi3String,
    instantiationToken: fmi3String,
    resourcePath: fmi3String,
    _visible: fmi3Boolean,
    loggingOn: fmi3Boolean,
    eventModeUsed: fmi3Boolean,
    _earlyReturnAllowed: fmi3Boolean,
    _requiredIntermediateVariables: *const fmi3ValueReference,
    _nRequiredIntermediateVariables: size_t,
    instanceEnvironment: fmi3InstanceEnvironment,
    logMessage: fmi3LogMessageCallback,
    _intermediateUpdate: fmi3IntermediateUpdateCallback,
) -> fmi3Instance {
    let common = Common::new(
        instanceName,
        instantiationToken,
        resourcePath,
        loggingOn,
        instanceEnvironment,
        logMessage,
    );
    // Early return is allowed but never used (every step completes); intermediate updates are not
    // provided (providesIntermediateUpdate="false"), so the callback and its variables are unused.
    let refusal = eventModeUsed.then(|| {
        "eventModeUsed = true, but this FMU declares hasEventMode=\"false\": instantiate with false".to_string()
    });
    catch_unwind(|| instantiate("fmi3InstantiateCoSimulation", Interface::CoSimulation, common, refusal))
        .unwrap_or(std::ptr::null_mut())
}
const _: fmi3InstantiateCoSimulationTYPE = fmi3InstantiateCoSimulation;

#[no_mangle]
pub extern "C" fn fmi3FreeInstance(instance: fmi3Instance) {
    ffi::free_instance(instance, &calls::FREE_INSTANCE)
}
const _: fmi3FreeInstanceTYPE = fmi3FreeInstance;

#[no_mangle]
pub extern "C" fn fmi3SetDebugLogging(
    instance: fmi3Instance,
    loggingOn: fmi3Boolean,
    nCategories: size_t,
    categories: *const fmi3String,
) -> fmi3Status {
    status(ffi::set_debug_logging(
        instance,
        &calls::SET_DEBUG_LOGGING,
        loggingOn,
        nCategories,
        categories,
    ))
}
const _: fmi3SetDebugLoggingTYPE = fmi3SetDebugLogging;

// ---- initialisation, termination, reset ----------------------------------------------------------

#[no_mangle]
pub extern "C" fn fmi3EnterInitializationMode(
    instance: fmi3Instance,
    toleranceDefined: fmi3Boolean,
    tolerance: fmi3Float64,
    startTime: fmi3Float64,
    stopTimeDefined: fmi3Boolean,
    stopTime: fmi3Float64,
) -> fmi3Status {
    const CALL: Call = calls::ENTER_INITIALIZATION_MODE;
    let args = || {
        format!(
            "toleranceDefined = {toleranceDefined}, tolerance = {tolerance}, startTime = {startTime}, \
             stopTimeDefined = {stopTimeDefined}, stopTime = {stopTime}"
        )
    };
    run(instance, &CALL, args, |s| {
        match s
            .instance
            .setup_experiment(CALL.name, startTime, stopTimeDefined.then_some(stopTime))
        {
            Status::Ok => s.instance.enter_initialization_mode(),
            refused => refused,
        }
    })
}
const _: fmi3EnterInitializationModeTYPE = fmi3EnterInitializationMode;

#[no_mangle]
pub extern "C" fn fmi3ExitInitializationMode(instance: fmi3Instance) -> fmi3Status {
    const CALL: Call = calls::EXIT_INITIALIZATION_MODE;
    run(instance, &CALL, String::new, |s| {
        s.instance.exit_initialization_mode(CALL.name)
    })
}
const _: fmi3InstanceTYPE = fmi3ExitInitializationMode;

#[no_mangle]
pub extern "C" fn fmi3Terminate(instance: fmi3Instance) -> fmi3Status {
    run(instance, &calls::TERMINATE, String::new, |s| s.instance.terminate())
}
const _: fmi3InstanceTYPE = fmi3Terminate;

#[no_mangle]
pub extern "C" fn fmi3Reset(instance: fmi3Instance) -> fmi3Status {
    const CALL: Call = calls::RESET;
    run(instance, &CALL, String::new, |s| s.instance.reset(CALL.name))
}
const _: fmi3InstanceTYPE = fmi3Reset;

// ---- getting and setting variables (arrays as their elements' values, in order) --------------------

#[no_mangle]
pub extern "C" fn fmi3GetFloat64(
    instance: fmi3Instance,
    valueReferences: *const fmi3ValueReference,
    nValueReferences: size_t,
    values: *mut fmi3Float64,
    nValues: size_t,
) -> fmi3Status {
    let (vr, nvr) = (valueReferences, nValueReferences);
    status(ffi::get_values(
        instance,
        &calls::GET_FLOAT64,
        VarType::Real,
        vr,
        nvr,
        values,
        nValues,
        |_, o, v| {
            if let Value::Real(x) = v {
                *o = x
            }
        },
    ))
}
const _: fmi3GetFloat64TYPE = fmi3GetFloat64;

#[no_mangle]
pub extern "C" fn fmi3GetInt32(
    instance: fmi3Instance,
    valueReferences: *const fmi3ValueReference,
    nValueReferences: size_t,
    values: *mut fmi3Int32,
    nValues: size_t,
) -> fmi3Status {
    let (vr, nvr) = (valueReferences, nValueReferences);
    status(ffi::get_values(
        instance,
        &calls::GET_INT32,
        VarType::Integer,
        vr,
        nvr,
        values,
        nValues,
        |_, o, v| {
            if let Value::Integer(x) = v {
                *o = x
            }
        },
    ))
}
const _: fmi3GetInt32TYPE = fmi3GetInt32;

#[no_mangle]
pub extern "C" fn fmi3GetBoolean(
    instance: fmi3Instance,
    valueReferences: *const fmi3ValueReference,
    nValueReferences: size_t,
    values: *mut fmi3Boolean,
    nValues: size_t,
) -> fmi3Status {
    let (vr, nvr) = (valueReferences, nValueReferences);
    status(ffi::get_values(
        instance,
        &calls::GET_BOOLEAN,
        VarType::Boolean,
        vr,
        nvr,
        values,
        nValues,
        |_, o, v| {
            if let Value::Boolean(x) = v {
                *o = x
            }
        },
    ))
}
const _: fmi3GetBooleanTYPE = fmi3GetBoolean;

#[no_mangle]
pub extern "C" fn fmi3GetString(
    instance: fmi3Instance,
    valueReferences: *const fmi3ValueReference,
    nValueReferences: size_t,
    values: *mut fmi3String,
    nValues: size_t,
) -> fmi3Status {
    let (vr, nvr) = (valueReferences, nValueReferences);
    status(ffi::get_values(
        instance,
        &calls::GET_STRING,
        VarType::String,
        vr,
        nvr,
        values,
        nValues,
        |s, o, v| {
            if let Value::String(text) = v {
                *o = ffi::hand_out(s, text)
            }
        },
    ))
}
const _: fmi3GetStringTYPE = fmi3GetString;

#[no_mangle]
pub extern "C" fn fmi3SetFloat64(
    instance: fmi3Instance,
    valueReferences: *const fmi3ValueReference,
    nValueReferences: size_t,
    values: *const fmi3Float64,
    nValues: size_t,
) -> fmi3Status {
    let refs = (valueReferences, nValueReferences);
    let read = |x| Some(Value::Real(x));
    status(ffi::set_values(
        instance,
        &calls::SET_FLOAT64,
        VarType::Real,
        refs,
        (values, nValues),
        read,
    ))
}
const _: fmi3SetFloat64TYPE = fmi3SetFloat64;

#[no_mangle]
pub extern "C" fn fmi3SetInt32(
    instance: fmi3Instance,
    valueReferences: *const fmi3ValueReference,
    nValueReferences: size_t,
    values: *const fmi3Int32,
    nValues: size_t,
) -> fmi3Status {
    let refs = (valueReferences, nValueReferences);
    let read = |x| Some(Value::Integer(x));
    status(ffi::set_values(
        instance,
        &calls::SET_INT32,
        VarType::Integer,
        refs,
        (values, nValues),
        read,
    ))
}
const _: fmi3SetInt32TYPE = fmi3SetInt32;

#[no_mangle]
pub extern "C" fn fmi3SetBoolean(
    instance: fmi3Instance,
    valueReferences: *const fmi3ValueReference,
    nValueReferences: size_t,
    values: *const u8,
    nValues: size_t,
) -> fmi3Status {
    let refs = (valueReferences, nValueReferences);
    let read = |x: u8| Some(Value::Boolean(x != 0));
    status(ffi::set_values(
        instance,
        &calls::SET_BOOLEAN,
        VarType::Boolean,
        refs,
        (values, nValues),
        read,
    ))
}
const _: fmi3SetBooleanTYPE = fmi3SetBoolean;

#[no_mangle]
pub extern "C" fn fmi3SetString(
    instance: fmi3Instance,
    valueReferences: *const fmi3ValueReference,
    nValueReferences: size_t,
    values: *const fmi3String,
    nValues: size_t,
) -> fmi3Status {
    let refs = (valueReferences, nValueReferences);
    let read = |p| c_str(p).map(|t| Value::String(t.to_string()));
    status(ffi::set_values(
        instance,
        &calls::SET_STRING,
        VarType::String,
        refs,
        (values, nValues),
        read,
    ))
}
const _: fmi3SetStringTYPE = fmi3SetString;

// ---- FMU state -----------------------------------------------------------------------------------

#[no_mangle]
pub extern "C" fn fmi3GetFMUState(instance: fmi3Instance, FMUState: *mut fmi3FMUState) -> fmi3Status {
    status(ffi::get_fmu_state(instance, &calls::GET_FMU_STATE, FMUState))
}
const _: fmi3GetFMUStateTYPE = fmi3GetFMUState;

#[no_mangle]
pub extern "C" fn fmi3SetFMUState(instance: fmi3Instance, FMUState: fmi3FMUState) -> fmi3Status {
    status(ffi::set_fmu_state(instance, &calls::SET_FMU_STATE, FMUState))
}
const _: fmi3SetFMUStateTYPE = fmi3SetFMUState;

#[no_mangle]
pub extern "C" fn fmi3FreeFMUState(instance: fmi3Instance, FMUState: *mut fmi3FMUState) -> fmi3Status {
    status(ffi::free_fmu_state(instance, &calls::FREE_FMU_STATE, FMUState))
}
const _: fmi3FreeFMUStateTYPE = fmi3FreeFMUState;

#[no_mangle]
pub extern "C" fn fmi3SerializedFMUStateSize(
    instance: fmi3Instance,
    FMUState: fmi3FMUState,
    size: *mut size_t,
) -> fmi3Status {
    status(ffi::serialized_size(
        instance,
        &calls::SERIALIZED_FMU_STATE_SIZE,
        FMUState,
        size,
    ))
}
const _: fmi3SerializedFMUStateSizeTYPE = fmi3SerializedFMUStateSize;

#[no_mangle]
pub extern "C" fn fmi3SerializeFMUState(
    instance: fmi3Instance,
    FMUState: fmi3FMUState,
    serializedState: *mut fmi3Byte,
    size: size_t,
) -> fmi3Status {
    status(ffi::serialize(
        instance,
        &calls::SERIALIZE_FMU_STATE,
        FMUState,
        serializedState,
        size,
    ))
}
const _: fmi3SerializeFMUStateTYPE = fmi3SerializeFMUState;

#[no_mangle]
pub extern "C" fn fmi3DeserializeFMUState(
    instance: fmi3Instance,
    serializedState: *const fmi3Byte,
    size: size_t,
    FMUState: *mut fmi3FMUState,
) -> fmi3Status {
    status(ffi::deserialize(
        instance,
        &calls::DESERIALIZE_FMU_STATE,
        serializedState,
        size,
        FMUState,
    ))
}
const _: fmi3DeserializeFMUStateTYPE = fmi3DeserializeFMUState;

// ---- directional derivatives (both interfaces) -----------------------------------------------------

#[no_mangle]
pub extern "C" fn fmi3GetDirectionalDerivative(
    instance: fmi3Instance,
    unknowns: *const fmi3ValueReference,
    nUnknowns: size_t,
    knowns: *const fmi3ValueReference,
    nKnowns: size_t,
    seed: *const fmi3Float64,
    nSeed: size_t,
    sensitivity: *mut fmi3Float64,
    nSensitivity: size_t,
) -> fmi3Status {
    const CALL: Call = calls::GET_DIRECTIONAL_DERIVATIVE;
    let args = || {
        format!(
            "unknowns = {}, knowns = {}, seed = {}",
            shown(unknowns, nUnknowns),
            shown(knowns, nKnowns),
            shown(seed, nSeed)
        )
    };
    run(instance, &CALL, args, |s| {
        let (Some(u), Some(k), Some(dv), Some(target)) = (
            slice(unknowns, nUnknowns),
            slice(knowns, nKnowns),
            slice(seed, nSeed),
            slice_mut(sensitivity, nSensitivity),
        ) else {
            return s.instance.refuse(CALL.name, "a null array with a non-zero length");
        };
        let refs = s
            .instance
            .table_references(CALL.name, u, nSensitivity)
            .and_then(|u| Ok((u, s.instance.table_references(CALL.name, k, nSeed)?)));
        let (u, k) = match refs {
            Ok(r) => r,
            Err(st) => return st,
        };
        match s.instance.directional_derivative(CALL.name, &u, &k, dv) {
            Ok(d) => {
                target.copy_from_slice(&d);
                if s.instance.logs_calls() {
                    s.returned = format!("sensitivity = {}", brief(d.iter().map(|x| x.to_string())));
                }
                Status::Ok
            }
            Err(st) => st,
        }
    })
}
const _: fmi3GetDirectionalDerivativeTYPE = fmi3GetDirectionalDerivative;

// ---- co-simulation --------------------------------------------------------------------------------

#[no_mangle]
pub extern "C" fn fmi3DoStep(
    instance: fmi3Instance,
    currentCommunicationPoint: fmi3Float64,
    communicationStepSize: fmi3Float64,
    noSetFMUStatePriorToCurrentPoint: fmi3Boolean,
    eventHandlingNeeded: *mut fmi3Boolean,
    terminateSimulation: *mut fmi3Boolean,
    earlyReturn: *mut fmi3Boolean,
    lastSuccessfulTime: *mut fmi3Float64,
) -> fmi3Status {
    const CALL: Call = calls::DO_STEP;
    let args = || {
        format!(
            "currentCommunicationPoint = {currentCommunicationPoint}, communicationStepSize = \
             {communicationStepSize}, noSetFMUStatePriorToCurrentPoint = {noSetFMUStatePriorToCurrentPoint}"
        )
    };
    run(instance, &CALL, args, |s| {
        let (Some(event), Some(terminate), Some(early), Some(last)) = (
            out(eventHandlingNeeded),
            out(terminateSimulation),
            out(earlyReturn),
            out(lastSuccessfulTime),
        ) else {
            return s.instance.refuse(
                CALL.name,
                "eventHandlingNeeded, terminateSimulation, earlyReturn or lastSuccessfulTime is null",
            );
        };
        let result = s
            .instance
            .do_step(CALL.name, currentCommunicationPoint, communicationStepSize);
        // Every step runs to its end or is rolled back to its start: no early return, no events,
        // and the last successful time is the instance's time either way.
        (*event, *terminate, *early, *last) = (false, false, false, s.instance.time());
        if s.instance.logs_calls() {
            s.returned = format!("lastSuccessfulTime = {}", s.instance.time());
        }
        result
    })
}
const _: fmi3DoStepTYPE = fmi3DoStep;

/// Refused by the table: co-simulation here never enters event mode (hasEventMode="false").
#[no_mangle]
pub extern "C" fn fmi3EnterStepMode(instance: fmi3Instance) -> fmi3Status {
    run(instance, &calls::ENTER_STEP_MODE, String::new, |_| Status::Ok)
}
const _: fmi3InstanceTYPE = fmi3EnterStepMode;
