//! The fmi3 functions of what these FMUs do not have: variables of the types no model uses
//! (Float32, the 8-, 16- and 64-bit integers, UInt32, Binary), clocks, structural parameters,
//! adjoint derivatives, variable dependencies, output derivatives and scheduled execution.
//! Importers require every function to be exported; each answers fmi3Error with the reason (for
//! the types, naming what the value reference asked for is).
#![allow(non_snake_case)]

use super::{calls, fmi3Float64, fmi3Instance, fmi3InstanceEnvironment, fmi3InstanceTYPE, fmi3Int32};
use super::{fmi3LogMessageCallback, fmi3Status, fmi3String, fmi3ValueReference, logger_of, refuse_instantiation, run};
use super::{Common, Status};
use crate::fmi::ffi::{shown, slice};
use crate::fmi::machine::Call;
use libc::{c_void, size_t};

/// The shared body of the typed getters and setters of types no variable has.
fn refuse_typed(
    instance: fmi3Instance,
    call: &Call,
    vr: *const fmi3ValueReference,
    nvr: size_t,
    ty: &str,
) -> fmi3Status {
    run(
        instance,
        call,
        || format!("vr = {}", shown(vr, nvr)),
        |s| match slice(vr, nvr) {
            Some(vrs) => s.instance.refuse_type(call.name, vrs, ty),
            None => s
                .instance
                .refuse(call.name, "valueReferences is null but nValueReferences > 0"),
        },
    )
}

/// One getter and one setter of a type no variable has, each checked against its C function type.
macro_rules! no_variables_of {
    ($ty:literal, $t:ty, $get:ident, $get_call:ident, $set:ident, $set_call:ident) => {
        #[no_mangle]
        pub extern "C" fn $get(
            instance: fmi3Instance,
            valueReferences: *const fmi3ValueReference,
            nValueReferences: size_t,
            _values: *mut $t,
            _nValues: size_t,
        ) -> fmi3Status {
            refuse_typed(
                instance,
                &calls::$get_call,
                valueReferences,
                nValueReferences,
                $ty,
            )
        }
        const _: unsafe extern "C" fn(fmi3Instance, *const fmi3ValueReference, size_t, *mut $t, size_t) -> fmi3Status =
            $get;

        #[no_mangle]
        pub extern "C" fn $set(
            instance: fmi3Instance,
            valueReferences: *const fmi3ValueReference,
            nValueReferences: size_t,
            _values: *const $t,
            _nValues: size_t,
        ) -> fmi3Status {
            refuse_typed(
                instance,
                &calls::$set_call,
                valueReferences,
                nValueReferences,
                $ty,
            )
        }
        const _: unsafe extern "C" fn(
            fmi3Instance,
            *const fmi3ValueReference,
            size_t,
            *const $t,
            size_t,
        ) -> fmi3Status = $set;
    };
}

no_variables_of!("Float32", f32, fmi3GetFloat32, GET_FLOAT32, fmi3SetFloat32, SET_FLOAT32);
no_variables_of!("Int8", i8, fmi3GetInt8, GET_INT8, fmi3SetInt8, SET_INT8);
no_variables_of!("UInt8", u8, fmi3GetUInt8, GET_UINT8, fmi3SetUInt8, SET_UINT8);
no_variables_of!("Int16", i16, fmi3GetInt16, GET_INT16, fmi3SetInt16, SET_INT16);
no_variables_of!("UInt16", u16, fmi3GetUInt16, GET_UINT16, fmi3SetUInt16, SET_UINT16);
no_variables_of!("UInt32", u32, fmi3GetUInt32, GET_UINT32, fmi3SetUInt32, SET_UINT32);
no_variables_of!("Int64", i64, fmi3GetInt64, GET_INT64, fmi3SetInt64, SET_INT64);
no_variables_of!("UInt64", u64, fmi3GetUInt64, GET_UINT64, fmi3SetUInt64, SET_UINT64);

#[no_mangle]
pub extern "C" fn fmi3GetBinary(
    instance: fmi3Instance,
    valueReferences: *const fmi3ValueReference,
    nValueReferences: size_t,
    _valueSizes: *mut size_t,
    _values: *mut *const u8,
    _nValues: size_t,
) -> fmi3Status {
    refuse_typed(
        instance,
        &calls::GET_BINARY,
        valueReferences,
        nValueReferences,
        "Binary",
    )
}
const _: unsafe extern "C" fn(
    fmi3Instance,
    *const fmi3ValueReference,
    size_t,
    *mut size_t,
    *mut *const u8,
    size_t,
) -> fmi3Status = fmi3GetBinary;

#[no_mangle]
pub extern "C" fn fmi3SetBinary(
    instance: fmi3Instance,
    valueReferences: *const fmi3ValueReference,
    nValueReferences: size_t,
    _valueSizes: *const size_t,
    _values: *const *const u8,
    _nValues: size_t,
) -> fmi3Status {
    refuse_typed(
        instance,
        &calls::SET_BINARY,
        valueReferences,
        nValueReferences,
        "Binary",
    )
}
const _: unsafe extern "C" fn(
    fmi3Instance,
    *const fmi3ValueReference,
    size_t,
    *const size_t,
    *const *const u8,
    size_t,
) -> fmi3Status = fmi3SetBinary;

/// A call the table allows in no state: the trampoline refuses it with the table's reason.
fn refused(instance: fmi3Instance, call: &Call) -> fmi3Status {
    run(instance, call, String::new, |_| Status::Error)
}

/// Functions that take value references and arrays the FMU would fill or read; `$args` are their
/// parameters after the instance, each checked against its C function type.
macro_rules! never_allowed {
    ($($name:ident($($arg:ident: $t:ty),*) = $call:ident;)*) => {$(
        #[no_mangle]
        pub extern "C" fn $name(instance: fmi3Instance, $($arg: $t),*) -> fmi3Status {
            $(let _ = $arg;)*
            refused(instance, &calls::$call)
        }
        const _: unsafe extern "C" fn(fmi3Instance, $($t),*) -> fmi3Status = $name;
    )*};
}

never_allowed! {
    fmi3GetClock(vr: *const fmi3ValueReference, n: size_t, values: *mut bool) = GET_CLOCK;
    fmi3SetClock(vr: *const fmi3ValueReference, n: size_t, values: *const u8) = SET_CLOCK;
    fmi3GetIntervalDecimal(vr: *const fmi3ValueReference, n: size_t, intervals: *mut fmi3Float64, qualifiers: *mut i32) = GET_INTERVAL_DECIMAL;
    fmi3GetIntervalFraction(vr: *const fmi3ValueReference, n: size_t, counters: *mut u64, resolutions: *mut u64, qualifiers: *mut i32) = GET_INTERVAL_FRACTION;
    fmi3GetShiftDecimal(vr: *const fmi3ValueReference, n: size_t, shifts: *mut fmi3Float64) = GET_SHIFT_DECIMAL;
    fmi3GetShiftFraction(vr: *const fmi3ValueReference, n: size_t, counters: *mut u64, resolutions: *mut u64) = GET_SHIFT_FRACTION;
    fmi3SetIntervalDecimal(vr: *const fmi3ValueReference, n: size_t, intervals: *const fmi3Float64) = SET_INTERVAL_DECIMAL;
    fmi3SetIntervalFraction(vr: *const fmi3ValueReference, n: size_t, counters: *const u64, resolutions: *const u64) = SET_INTERVAL_FRACTION;
    fmi3SetShiftDecimal(vr: *const fmi3ValueReference, n: size_t, shifts: *const fmi3Float64) = SET_SHIFT_DECIMAL;
    fmi3SetShiftFraction(vr: *const fmi3ValueReference, n: size_t, counters: *const u64, resolutions: *const u64) = SET_SHIFT_FRACTION;
    fmi3GetNumberOfVariableDependencies(dependent: fmi3ValueReference, n: *mut size_t) = GET_NUMBER_OF_VARIABLE_DEPENDENCIES;
    fmi3GetVariableDependencies(dependent: fmi3ValueReference, element_indices: *mut size_t, independents: *mut fmi3ValueReference, independent_indices: *mut size_t, kinds: *mut i32, n: size_t) = GET_VARIABLE_DEPENDENCIES;
    fmi3GetAdjointDerivative(unknowns: *const fmi3ValueReference, n_unknowns: size_t, knowns: *const fmi3ValueReference, n_knowns: size_t, seed: *const fmi3Float64, n_seed: size_t, sensitivity: *mut fmi3Float64, n_sensitivity: size_t) = GET_ADJOINT_DERIVATIVE;
    fmi3GetOutputDerivatives(vr: *const fmi3ValueReference, n: size_t, orders: *const fmi3Int32, values: *mut fmi3Float64, n_values: size_t) = GET_OUTPUT_DERIVATIVES;
    fmi3ActivateModelPartition(clock: fmi3ValueReference, time: fmi3Float64) = ACTIVATE_MODEL_PARTITION;
}

#[no_mangle]
pub extern "C" fn fmi3EnterConfigurationMode(instance: fmi3Instance) -> fmi3Status {
    refused(instance, &calls::ENTER_CONFIGURATION_MODE)
}
const _: fmi3InstanceTYPE = fmi3EnterConfigurationMode;

#[no_mangle]
pub extern "C" fn fmi3ExitConfigurationMode(instance: fmi3Instance) -> fmi3Status {
    refused(instance, &calls::EXIT_CONFIGURATION_MODE)
}
const _: fmi3InstanceTYPE = fmi3ExitConfigurationMode;

pub type fmi3ClockUpdateCallback = Option<unsafe extern "C" fn(fmi3InstanceEnvironment)>;
pub type fmi3PreemptionCallback = Option<unsafe extern "C" fn()>;

/// Scheduled execution is not provided: no instance, and the reason logged.
#[no_mangle]
pub extern "C" fn fmi3InstantiateScheduledExecution(
    instanceName: fmi3String,
    instantiationToken: fmi3String,
    resourcePath: fmi3String,
    _visible: bool,
    loggingOn: bool,
    instanceEnvironment: fmi3InstanceEnvironment,
    logMessage: fmi3LogMessageCallback,
    _clockUpdate: fmi3ClockUpdateCallback,
    _lockPreemption: fmi3PreemptionCallback,
    _unlockPreemption: fmi3PreemptionCallback,
) -> fmi3Instance {
    let common = Common::new(
        instanceName,
        instantiationToken,
        resourcePath,
        loggingOn,
        instanceEnvironment,
        logMessage,
    );
    std::panic::catch_unwind(|| {
        let text = "this FMU provides Model Exchange and Co-Simulation, not Scheduled Execution";
        refuse_instantiation(&logger_of(&common), "fmi3InstantiateScheduledExecution", text)
    })
    .unwrap_or(std::ptr::null_mut::<c_void>())
}
const _: unsafe extern "C" fn(
    fmi3String,
    fmi3String,
    fmi3String,
    bool,
    bool,
    fmi3InstanceEnvironment,
    fmi3LogMessageCallback,
    fmi3ClockUpdateCallback,
    fmi3PreemptionCallback,
    fmi3PreemptionCallback,
) -> fmi3Instance = fmi3InstantiateScheduledExecution;
