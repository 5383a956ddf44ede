//! The FMI 3.0 C types (fmi3PlatformTypes.h, fmi3FunctionTypes.h) and one safe method per fmi3
//! call the host uses, which passes only pointers to live Rust values; loading and the message
//! store are src/ffi.rs's.
#![allow(non_camel_case_types)]

use crate::ffi::{keep, load, text, Message, Messages};
use std::ffi::{c_char, c_int, c_void, CString};
use std::path::Path;

type fmi3Instance = *mut c_void;
type fmi3FMUState = *mut c_void;
type fmi3Status = c_int;
type fmi3ValueReference = u32;
/// C99 `bool`, which Rust's `bool` matches in size, alignment and values.
type fmi3Boolean = bool;

/// Every function of FMI 3.0 (fmi3Functions.h, in its order); all must be exported.
pub const ALL_FUNCTIONS: [&str; 75] = [
    "fmi3GetVersion",
    "fmi3SetDebugLogging",
    "fmi3InstantiateModelExchange",
    "fmi3InstantiateCoSimulation",
    "fmi3InstantiateScheduledExecution",
    "fmi3FreeInstance",
    "fmi3EnterInitializationMode",
    "fmi3ExitInitializationMode",
    "fmi3EnterEventMode",
    "fmi3Terminate",
    "fmi3Reset",
    "fmi3GetFloat32",
    "fmi3GetFloat64",
    "fmi3GetInt8",
    "fmi3GetUInt8",
    "fmi3GetInt16",
    "fmi3GetUInt16",
    "fmi3GetInt32",
    "fmi3GetUInt32",
    "fmi3GetInt64",
    "fmi3GetUInt64",
    "fmi3GetBoolean",
    "fmi3GetString",
    "fmi3GetBinary",
    "fmi3GetClock",
    "fmi3SetFloat32",
    "fmi3SetFloat64",
    "fmi3SetInt8",
    "fmi3SetUInt8",
    "fmi3SetInt16",
    "fmi3SetUInt16",
    "fmi3SetInt32",
    "fmi3SetUInt32",
    "fmi3SetInt64",
    "fmi3SetUInt64",
    "fmi3SetBoolean",
    "fmi3SetString",
    "fmi3SetBinary",
    "fmi3SetClock",
    "fmi3GetNumberOfVariableDependencies",
    "fmi3GetVariableDependencies",
    "fmi3GetFMUState",
    "fmi3SetFMUState",
    "fmi3FreeFMUState",
    "fmi3SerializedFMUStateSize",
    "fmi3SerializeFMUState",
    "fmi3DeserializeFMUState",
    "fmi3GetDirectionalDerivative",
    "fmi3GetAdjointDerivative",
    "fmi3EnterConfigurationMode",
    "fmi3ExitConfigurationMode",
    "fmi3GetIntervalDecimal",
    "fmi3GetIntervalFraction",
    "fmi3GetShiftDecimal",
    "fmi3GetShiftFraction",
    "fmi3SetIntervalDecimal",
    "fmi3SetIntervalFraction",
    "fmi3SetShiftDecimal",
    "fmi3SetShiftFraction",
    "fmi3EvaluateDiscreteStates",
    "fmi3UpdateDiscreteStates",
    "fmi3EnterContinuousTimeMode",
    "fmi3CompletedIntegratorStep",
    "fmi3SetTime",
    "fmi3SetContinuousStates",
    "fmi3GetContinuousStateDerivatives",
    "fmi3GetEventIndicators",
    "fmi3GetContinuousStates",
    "fmi3GetNominalsOfContinuousStates",
    "fmi3GetNumberOfEventIndicators",
    "fmi3GetNumberOfContinuousStates",
    "fmi3EnterStepMode",
    "fmi3GetOutputDerivatives",
    "fmi3DoStep",
    "fmi3ActivateModelPartition",
];

/// fmi3LogMessageCallback: not variadic in FMI 3.0 (the FMU formats the message).
type LogMessage = unsafe extern "C" fn(*mut c_void, fmi3Status, *const c_char, *const c_char);
/// fmi3IntermediateUpdateCallback (never passed: the host asks for no intermediate updates).
type IntermediateUpdate = unsafe extern "C" fn(
    *mut c_void,
    f64,
    fmi3Boolean,
    fmi3Boolean,
    fmi3Boolean,
    fmi3Boolean,
    *mut fmi3Boolean,
    *mut f64,
);

extern "C" fn record(env: *mut c_void, status: fmi3Status, category: *const c_char, message: *const c_char) {
    // SAFETY: env is the instanceEnvironment we passed (a Messages the Instance owns); the FMI 3.0
    // logger's strings are NUL-terminated and live for the call.
    unsafe { keep(env, status, category, message) }
}

/// The loaded binary and the fmi3 functions the host calls, with their C types.
pub struct Fmi3 {
    get_version: unsafe extern "C" fn() -> *const c_char,
    instantiate_co_simulation: unsafe extern "C" fn(
        *const c_char,
        *const c_char,
        *const c_char,
        fmi3Boolean,
        fmi3Boolean,
        fmi3Boolean,
        fmi3Boolean,
        *const fmi3ValueReference,
        usize,
        *mut c_void,
        Option<LogMessage>,
        Option<IntermediateUpdate>,
    ) -> fmi3Instance,
    free_instance: unsafe extern "C" fn(fmi3Instance),
    enter_initialization_mode:
        unsafe extern "C" fn(fmi3Instance, fmi3Boolean, f64, f64, fmi3Boolean, f64) -> fmi3Status,
    exit_initialization_mode: unsafe extern "C" fn(fmi3Instance) -> fmi3Status,
    terminate: unsafe extern "C" fn(fmi3Instance) -> fmi3Status,
    get_float64: unsafe extern "C" fn(fmi3Instance, *const fmi3ValueReference, usize, *mut f64, usize) -> fmi3Status,
    get_int32: unsafe extern "C" fn(fmi3Instance, *const fmi3ValueReference, usize, *mut i32, usize) -> fmi3Status,
    get_boolean:
        unsafe extern "C" fn(fmi3Instance, *const fmi3ValueReference, usize, *mut fmi3Boolean, usize) -> fmi3Status,
    get_string:
        unsafe extern "C" fn(fmi3Instance, *const fmi3ValueReference, usize, *mut *const c_char, usize) -> fmi3Status,
    set_float64: unsafe extern "C" fn(fmi3Instance, *const fmi3ValueReference, usize, *const f64, usize) -> fmi3Status,
    get_fmu_state: unsafe extern "C" fn(fmi3Instance, *mut fmi3FMUState) -> fmi3Status,
    set_fmu_state: unsafe extern "C" fn(fmi3Instance, fmi3FMUState) -> fmi3Status,
    free_fmu_state: unsafe extern "C" fn(fmi3Instance, *mut fmi3FMUState) -> fmi3Status,
    serialized_fmu_state_size: unsafe extern "C" fn(fmi3Instance, fmi3FMUState, *mut usize) -> fmi3Status,
    serialize_fmu_state: unsafe extern "C" fn(fmi3Instance, fmi3FMUState, *mut u8, usize) -> fmi3Status,
    deserialize_fmu_state: unsafe extern "C" fn(fmi3Instance, *const u8, usize, *mut fmi3FMUState) -> fmi3Status,
    do_step: unsafe extern "C" fn(
        fmi3Instance,
        f64,
        f64,
        fmi3Boolean,
        *mut fmi3Boolean,
        *mut fmi3Boolean,
        *mut fmi3Boolean,
        *mut f64,
    ) -> fmi3Status,
}

/// What fmi3DoStep answered besides its status.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct StepOutcome {
    pub event_handling_needed: bool,
    pub terminate_simulation: bool,
    pub early_return: bool,
    pub last_successful_time: f64,
}

impl Fmi3 {
    /// Loads `binary` and looks up every fmi3 function (see [`load`]).
    // Each transmute's target type is the struct field it initialises, the C type of the function.
    #[allow(clippy::missing_transmute_annotations)]
    pub fn load(binary: &Path) -> Result<Fmi3, String> {
        let lookup = load(binary, &ALL_FUNCTIONS)?;
        macro_rules! f {
            ($name:literal) => {
                // SAFETY: the symbol exists (checked by `load`) and is the FMI 3.0 function of
                // that name, whose C type (fmi3FunctionTypes.h) is the field's type; function and
                // data pointers have one size on the platforms we build for.
                unsafe { std::mem::transmute::<*mut c_void, _>(lookup($name)) }
            };
        }
        Ok(Fmi3 {
            get_version: f!("fmi3GetVersion"),
            instantiate_co_simulation: f!("fmi3InstantiateCoSimulation"),
            free_instance: f!("fmi3FreeInstance"),
            enter_initialization_mode: f!("fmi3EnterInitializationMode"),
            exit_initialization_mode: f!("fmi3ExitInitializationMode"),
            terminate: f!("fmi3Terminate"),
            get_float64: f!("fmi3GetFloat64"),
            get_int32: f!("fmi3GetInt32"),
            get_boolean: f!("fmi3GetBoolean"),
            get_string: f!("fmi3GetString"),
            set_float64: f!("fmi3SetFloat64"),
            get_fmu_state: f!("fmi3GetFMUState"),
            set_fmu_state: f!("fmi3SetFMUState"),
            free_fmu_state: f!("fmi3FreeFMUState"),
            serialized_fmu_state_size: f!("fmi3SerializedFMUStateSize"),
            serialize_fmu_state: f!("fmi3SerializeFMUState"),
            deserialize_fmu_state: f!("fmi3DeserializeFMUState"),
            do_step: f!("fmi3DoStep"),
        })
    }

    pub fn version(&self) -> String {
        // SAFETY: no arguments (fmi3GetVersionTYPE); a static string.
        text(unsafe { (self.get_version)() })
    }

    /// fmi3InstantiateCoSimulation (not visible, logging off: errors are sent all the same; no
    /// event mode, no early return, no intermediate update). Err holds what the FMU logged when it
    /// returned null.
    pub fn instantiate<'a>(&'a self, name: &str, token: &str, resources: &str) -> Result<Instance<'a>, Vec<Message>> {
        let messages: Box<Messages> = Box::default();
        let cstr = |s: &str| CString::new(s).unwrap_or_default();
        let (name, token, resources) = (cstr(name), cstr(token), cstr(resources));
        let env = &*messages as *const Messages as *mut c_void;
        // SAFETY: NUL-terminated strings that outlive the call; no required intermediate
        // variables (null, 0); env is a Messages in a box the Instance keeps until after
        // fmi3FreeInstance, which is what `record` reads.
        let c = unsafe {
            (self.instantiate_co_simulation)(
                name.as_ptr(),
                token.as_ptr(),
                resources.as_ptr(),
                false,
                false,
                false,
                false,
                std::ptr::null(),
                0,
                env,
                Some(record),
                None,
            )
        };
        if c.is_null() {
            return Err(messages.into_inner().unwrap_or_default());
        }
        Ok(Instance { fmi: self, c, messages })
    }
}

/// A live FMI 3.0 co-simulation instance; freed (fmi3FreeInstance) on drop.
pub struct Instance<'a> {
    fmi: &'a Fmi3,
    c: fmi3Instance,
    messages: Box<Messages>,
}

/// An FMU state the instance gave; free it with [`Instance::free_state`].
pub struct FmuState(fmi3FMUState);

impl Instance<'_> {
    /// Takes what the FMU logged since the last call.
    pub fn take_messages(&self) -> Vec<Message> {
        self.messages
            .lock()
            .map(|mut m| std::mem::take(&mut *m))
            .unwrap_or_default()
    }

    /// fmi3EnterInitializationMode without a tolerance, with the stop time.
    pub fn enter_initialization_mode(&self, start: f64, stop: f64) -> i32 {
        // SAFETY: c is our live instance; the rest are numbers.
        unsafe { (self.fmi.enter_initialization_mode)(self.c, false, 0.0, start, true, stop) }
    }

    pub fn exit_initialization_mode(&self) -> i32 {
        // SAFETY: c is our live instance.
        unsafe { (self.fmi.exit_initialization_mode)(self.c) }
    }

    pub fn terminate(&self) -> i32 {
        // SAFETY: c is our live instance.
        unsafe { (self.fmi.terminate)(self.c) }
    }

    /// fmi3DoStep with noSetFMUStatePriorToCurrentPoint = false (the host restores a state later).
    pub fn do_step(&self, t: f64, h: f64) -> (i32, StepOutcome) {
        // Values the FMU must overwrite: a step that leaves them is caught by the host's check.
        let (mut event, mut terminate, mut early, mut last) = (true, true, true, f64::NAN);
        // SAFETY: c is our live instance; four out-arguments that live for the call.
        let s = unsafe { (self.fmi.do_step)(self.c, t, h, false, &mut event, &mut terminate, &mut early, &mut last) };
        let outcome = StepOutcome {
            event_handling_needed: event,
            terminate_simulation: terminate,
            early_return: early,
            last_successful_time: last,
        };
        (s, outcome)
    }

    /// fmi3SetFloat64 of one variable: `values` are its elements (one for a scalar).
    pub fn set_float64(&self, vr: u32, values: &[f64]) -> i32 {
        // SAFETY: one value reference and values.len() values, alive for the call.
        unsafe { (self.fmi.set_float64)(self.c, &vr, 1, values.as_ptr(), values.len()) }
    }

    /// fmi3GetFloat64 of one variable of `n` elements.
    pub fn get_float64(&self, vr: u32, n: usize) -> (i32, Vec<f64>) {
        let mut out = vec![f64::NAN; n];
        // SAFETY: one value reference and room for n values, alive for the call.
        let s = unsafe { (self.fmi.get_float64)(self.c, &vr, 1, out.as_mut_ptr(), n) };
        (s, out)
    }

    pub fn get_int32(&self, vr: u32, n: usize) -> (i32, Vec<i32>) {
        let mut out = vec![0; n];
        // SAFETY: as in get_float64.
        let s = unsafe { (self.fmi.get_int32)(self.c, &vr, 1, out.as_mut_ptr(), n) };
        (s, out)
    }

    pub fn get_boolean(&self, vr: u32, n: usize) -> (i32, Vec<bool>) {
        let mut out = vec![false; n];
        // SAFETY: as in get_float64; the FMU writes C99 bools (0 or 1), which are valid Rust bools.
        let s = unsafe { (self.fmi.get_boolean)(self.c, &vr, 1, out.as_mut_ptr(), n) };
        (s, out)
    }

    pub fn get_string(&self, vr: u32, n: usize) -> (i32, Vec<String>) {
        let mut out = vec![std::ptr::null(); n];
        // SAFETY: as in get_float64; the strings returned stay valid until the next call on c, and
        // are copied before it.
        let s = unsafe { (self.fmi.get_string)(self.c, &vr, 1, out.as_mut_ptr(), n) };
        (s, out.iter().map(|p| text(*p)).collect())
    }

    pub fn get_state(&self) -> (i32, FmuState) {
        let mut state: fmi3FMUState = std::ptr::null_mut();
        // SAFETY: a null state pointer asks the FMU for a new state (FMI 3.0 section 3.2.4).
        let s = unsafe { (self.fmi.get_fmu_state)(self.c, &mut state) };
        (s, FmuState(state))
    }

    pub fn set_state(&self, state: &FmuState) -> i32 {
        // SAFETY: a state this instance gave or deserialized.
        unsafe { (self.fmi.set_fmu_state)(self.c, state.0) }
    }

    pub fn free_state(&self, mut state: FmuState) -> i32 {
        // SAFETY: a state this instance gave; not used after.
        unsafe { (self.fmi.free_fmu_state)(self.c, &mut state.0) }
    }

    pub fn serialize(&self, state: &FmuState) -> (i32, Vec<u8>) {
        let mut size = 0usize;
        // SAFETY: a state this instance gave, and a place for the size.
        let s = unsafe { (self.fmi.serialized_fmu_state_size)(self.c, state.0, &mut size) };
        if s != 0 {
            return (s, Vec::new());
        }
        let mut bytes = vec![0u8; size];
        // SAFETY: a buffer of exactly `size` bytes, as the FMU asked for.
        let s = unsafe { (self.fmi.serialize_fmu_state)(self.c, state.0, bytes.as_mut_ptr(), size) };
        (s, bytes)
    }

    pub fn deserialize(&self, bytes: &[u8]) -> (i32, FmuState) {
        let mut state: fmi3FMUState = std::ptr::null_mut();
        // SAFETY: bytes.len() bytes that live for the call, and a place for the new state.
        let s = unsafe { (self.fmi.deserialize_fmu_state)(self.c, bytes.as_ptr(), bytes.len(), &mut state) };
        (s, FmuState(state))
    }
}

impl Drop for Instance<'_> {
    fn drop(&mut self) {
        // SAFETY: c is our live instance, freed once; the messages box outlives the call.
        unsafe { (self.fmi.free_instance)(self.c) }
    }
}
