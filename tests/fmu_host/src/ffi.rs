//! The host's unsafe code, with src/ffi3.rs: loading the FMU's binary (LoadLibraryW/GetProcAddress on
//! Windows, dlopen/dlsym on Linux) and the logger's message store, which both standards share; the
//! FMI 2.0 C types (fmi2TypesPlatform.h, fmi2FunctionTypes.h), and one safe method per fmi2 call
//! used, which passes only pointers to live Rust values.
#![allow(non_camel_case_types)]

use std::ffi::{c_char, c_int, c_uint, c_void, CStr, CString};
use std::path::Path;
use std::sync::Mutex;

type fmi2Component = *mut c_void;
type fmi2FMUstate = *mut c_void;
type fmi2Status = c_int;
type fmi2ValueReference = c_uint;

/// Every common and co-simulation function of FMI 2.0 (fmi2Functions.h); all must be exported.
pub const ALL_FUNCTIONS: [&str; 34] = [
    "fmi2GetTypesPlatform",
    "fmi2GetVersion",
    "fmi2SetDebugLogging",
    "fmi2Instantiate",
    "fmi2FreeInstance",
    "fmi2SetupExperiment",
    "fmi2EnterInitializationMode",
    "fmi2ExitInitializationMode",
    "fmi2Terminate",
    "fmi2Reset",
    "fmi2GetReal",
    "fmi2GetInteger",
    "fmi2GetBoolean",
    "fmi2GetString",
    "fmi2SetReal",
    "fmi2SetInteger",
    "fmi2SetBoolean",
    "fmi2SetString",
    "fmi2GetFMUstate",
    "fmi2SetFMUstate",
    "fmi2FreeFMUstate",
    "fmi2SerializedFMUstateSize",
    "fmi2SerializeFMUstate",
    "fmi2DeSerializeFMUstate",
    "fmi2GetDirectionalDerivative",
    "fmi2SetRealInputDerivatives",
    "fmi2GetRealOutputDerivatives",
    "fmi2DoStep",
    "fmi2CancelStep",
    "fmi2GetStatus",
    "fmi2GetRealStatus",
    "fmi2GetIntegerStatus",
    "fmi2GetBooleanStatus",
    "fmi2GetStringStatus",
];

type Logger = unsafe extern "C" fn(*mut c_void, *const c_char, fmi2Status, *const c_char, *const c_char, ...);

#[repr(C)]
struct CallbackFunctions {
    logger: Option<Logger>,
    allocate_memory: Option<unsafe extern "C" fn(usize, usize) -> *mut c_void>,
    free_memory: Option<unsafe extern "C" fn(*mut c_void)>,
    step_finished: Option<unsafe extern "C" fn(*mut c_void, fmi2Status)>,
    component_environment: *mut c_void,
}

/// One thing the FMU logged: (status, category, message).
pub type Message = (i32, String, String);
/// What the FMU logged.
pub type Messages = Mutex<Vec<Message>>;

/// Keeps a logged message in the store `env` points to (either standard's logger).
///
/// # Safety
/// `env` is the environment pointer the host passed at instantiation, a `Messages` inside a Box
/// the instance owns, which outlives the FMU instance (freed first in Drop); `category` and
/// `message` are null or NUL-terminated strings that live for the call (FMI 2.0 and 3.0 loggers).
pub(crate) unsafe fn keep(env: *mut c_void, status: c_int, category: *const c_char, message: *const c_char) {
    let text = |p: *const c_char| {
        if p.is_null() {
            String::new()
        } else {
            // SAFETY: non-null, NUL-terminated and alive for the call (the function's contract).
            unsafe { CStr::from_ptr(p) }.to_string_lossy().into_owned()
        }
    };
    // SAFETY: env points to a live Messages (the function's contract).
    let messages = unsafe { &*(env as *const Messages) };
    if let Ok(mut m) = messages.lock() {
        m.push((status, text(category), text(message)));
    }
}

extern "C" fn record(
    env: *mut c_void,
    _name: *const c_char,
    status: c_int,
    category: *const c_char,
    message: *const c_char,
) {
    // SAFETY: env is the componentEnvironment we passed (a Messages the Instance owns); the FMI
    // 2.0 logger's strings are NUL-terminated and live for the call.
    unsafe { keep(env, status, category, message) }
}

/// A NUL-terminated string the FMU returned, copied; "(null)" for a null pointer.
pub(crate) fn text(p: *const c_char) -> String {
    if p.is_null() {
        return "(null)".into();
    }
    // SAFETY: FMI returns NUL-terminated strings that stay valid until the next call on the
    // instance (or forever, for the version inquiries); copied at once.
    unsafe { CStr::from_ptr(p) }.to_string_lossy().into_owned()
}

/// Loads `binary` and checks it exports every function of `names`; then looks symbols up by name.
/// The library stays loaded for the life of the process (unloading a Rust library with
/// thread-local destructors is not worth the risk in a test host). Err names the functions missing.
pub(crate) fn load(binary: &Path, names: &[&str]) -> Result<impl Fn(&str) -> *mut c_void, String> {
    let h = os::open(binary).map_err(|e| format!("{}: {e}", binary.display()))?;
    let lookup = move |name: &str| -> *mut c_void { os::symbol(h, &CString::new(name).expect("no NUL")) };
    let missing: Vec<&str> = names.iter().copied().filter(|f| lookup(f).is_null()).collect();
    if !missing.is_empty() {
        return Err(format!("{} does not export {}", binary.display(), missing.join(", ")));
    }
    Ok(lookup)
}

/// The loaded binary and the fmi2 functions the host calls, with their C types.
pub struct Fmi2 {
    get_version: unsafe extern "C" fn() -> *const c_char,
    get_types_platform: unsafe extern "C" fn() -> *const c_char,
    instantiate: unsafe extern "C" fn(
        *const c_char,
        c_int,
        *const c_char,
        *const c_char,
        *const CallbackFunctions,
        c_int,
        c_int,
    ) -> fmi2Component,
    free_instance: unsafe extern "C" fn(fmi2Component),
    setup_experiment: unsafe extern "C" fn(fmi2Component, c_int, f64, f64, c_int, f64) -> fmi2Status,
    enter_initialization_mode: unsafe extern "C" fn(fmi2Component) -> fmi2Status,
    exit_initialization_mode: unsafe extern "C" fn(fmi2Component) -> fmi2Status,
    terminate: unsafe extern "C" fn(fmi2Component) -> fmi2Status,
    get_real: unsafe extern "C" fn(fmi2Component, *const fmi2ValueReference, usize, *mut f64) -> fmi2Status,
    get_integer: unsafe extern "C" fn(fmi2Component, *const fmi2ValueReference, usize, *mut c_int) -> fmi2Status,
    get_boolean: unsafe extern "C" fn(fmi2Component, *const fmi2ValueReference, usize, *mut c_int) -> fmi2Status,
    get_string: unsafe extern "C" fn(fmi2Component, *const fmi2ValueReference, usize, *mut *const c_char) -> fmi2Status,
    set_real: unsafe extern "C" fn(fmi2Component, *const fmi2ValueReference, usize, *const f64) -> fmi2Status,
    get_fmu_state: unsafe extern "C" fn(fmi2Component, *mut fmi2FMUstate) -> fmi2Status,
    set_fmu_state: unsafe extern "C" fn(fmi2Component, fmi2FMUstate) -> fmi2Status,
    free_fmu_state: unsafe extern "C" fn(fmi2Component, *mut fmi2FMUstate) -> fmi2Status,
    serialized_fmu_state_size: unsafe extern "C" fn(fmi2Component, fmi2FMUstate, *mut usize) -> fmi2Status,
    serialize_fmu_state: unsafe extern "C" fn(fmi2Component, fmi2FMUstate, *mut c_char, usize) -> fmi2Status,
    de_serialize_fmu_state: unsafe extern "C" fn(fmi2Component, *const c_char, usize, *mut fmi2FMUstate) -> fmi2Status,
    do_step: unsafe extern "C" fn(fmi2Component, f64, f64, c_int) -> fmi2Status,
}

#[cfg(windows)]
mod os {
    use std::ffi::{c_char, c_void, CStr};
    use std::os::windows::ffi::OsStrExt;
    use std::path::Path;

    #[link(name = "kernel32")]
    extern "system" {
        fn LoadLibraryW(name: *const u16) -> *mut c_void;
        fn GetProcAddress(module: *mut c_void, name: *const c_char) -> *mut c_void;
        fn GetLastError() -> u32;
    }

    pub fn open(path: &Path) -> Result<*mut c_void, String> {
        let wide: Vec<u16> = path.as_os_str().encode_wide().chain([0]).collect();
        // SAFETY: a NUL-terminated UTF-16 path that lives for the call.
        let h = unsafe { LoadLibraryW(wide.as_ptr()) };
        if h.is_null() {
            // SAFETY: no arguments; reads the calling thread's last error.
            return Err(format!("LoadLibraryW failed, error {}", unsafe { GetLastError() }));
        }
        Ok(h)
    }

    pub fn symbol(h: *mut c_void, name: &CStr) -> *mut c_void {
        // SAFETY: h is a module LoadLibraryW returned, name is NUL-terminated.
        unsafe { GetProcAddress(h, name.as_ptr()) }
    }
}

#[cfg(unix)]
mod os {
    use std::ffi::{c_char, c_int, c_void, CStr, CString};
    use std::os::unix::ffi::OsStrExt;
    use std::path::Path;

    const RTLD_NOW: c_int = 2;

    #[link(name = "dl")]
    extern "C" {
        fn dlopen(file: *const c_char, mode: c_int) -> *mut c_void;
        fn dlsym(handle: *mut c_void, name: *const c_char) -> *mut c_void;
        fn dlerror() -> *const c_char;
    }

    pub fn open(path: &Path) -> Result<*mut c_void, String> {
        let c = CString::new(path.as_os_str().as_bytes()).map_err(|e| e.to_string())?;
        // SAFETY: a NUL-terminated path that lives for the call.
        let h = unsafe { dlopen(c.as_ptr(), RTLD_NOW) };
        if h.is_null() {
            // SAFETY: dlerror returns null or a NUL-terminated message valid until the next dl call.
            let e = unsafe { dlerror() };
            let msg = if e.is_null() {
                String::new()
            } else {
                // SAFETY: non-null, NUL-terminated (above).
                unsafe { CStr::from_ptr(e) }.to_string_lossy().into_owned()
            };
            return Err(format!("dlopen failed: {msg}"));
        }
        Ok(h)
    }

    pub fn symbol(h: *mut c_void, name: &CStr) -> *mut c_void {
        // SAFETY: h is a handle dlopen returned, name is NUL-terminated.
        unsafe { dlsym(h, name.as_ptr()) }
    }
}

impl Fmi2 {
    /// Loads `binary` and looks up every fmi2 function (see [`load`]).
    // Each transmute's target type is the struct field it initialises, the C type of the function.
    #[allow(clippy::missing_transmute_annotations)]
    pub fn load(binary: &Path) -> Result<Fmi2, String> {
        let lookup = load(binary, &ALL_FUNCTIONS)?;
        macro_rules! f {
            ($name:literal) => {
                // SAFETY: the symbol exists (checked above) and is the FMI 2.0 function of that
                // name, whose C type (fmi2FunctionTypes.h) is the field's type; function and data
                // pointers have one size on the platforms we build for.
                unsafe { std::mem::transmute::<*mut c_void, _>(lookup($name)) }
            };
        }
        Ok(Fmi2 {
            get_version: f!("fmi2GetVersion"),
            get_types_platform: f!("fmi2GetTypesPlatform"),
            instantiate: f!("fmi2Instantiate"),
            free_instance: f!("fmi2FreeInstance"),
            setup_experiment: f!("fmi2SetupExperiment"),
            enter_initialization_mode: f!("fmi2EnterInitializationMode"),
            exit_initialization_mode: f!("fmi2ExitInitializationMode"),
            terminate: f!("fmi2Terminate"),
            get_real: f!("fmi2GetReal"),
            get_integer: f!("fmi2GetInteger"),
            get_boolean: f!("fmi2GetBoolean"),
            get_string: f!("fmi2GetString"),
            set_real: f!("fmi2SetReal"),
            get_fmu_state: f!("fmi2GetFMUstate"),
            set_fmu_state: f!("fmi2SetFMUstate"),
            free_fmu_state: f!("fmi2FreeFMUstate"),
            serialized_fmu_state_size: f!("fmi2SerializedFMUstateSize"),
            serialize_fmu_state: f!("fmi2SerializeFMUstate"),
            de_serialize_fmu_state: f!("fmi2DeSerializeFMUstate"),
            do_step: f!("fmi2DoStep"),
        })
    }

    pub fn version(&self) -> String {
        // SAFETY: no arguments (fmi2GetVersionTYPE).
        text(unsafe { (self.get_version)() })
    }

    pub fn types_platform(&self) -> String {
        // SAFETY: no arguments (fmi2GetTypesPlatformTYPE).
        text(unsafe { (self.get_types_platform)() })
    }

    /// fmi2Instantiate (co-simulation, not visible, logging off: errors are sent all the same).
    /// Err holds what the FMU logged when it returned null.
    pub fn instantiate<'a>(&'a self, name: &str, guid: &str, resources: &str) -> Result<Instance<'a>, Vec<Message>> {
        let messages: Box<Messages> = Box::default();
        let logger_fn = record as extern "C" fn(*mut c_void, *const c_char, c_int, *const c_char, *const c_char);
        // SAFETY: the FMI logger is declared variadic; `record` takes exactly its fixed arguments,
        // which the x86_64 System V and Windows x64 conventions pass as for a variadic callee (all
        // are integers or pointers, the first four in registers, the fifth on the stack).
        let logger = unsafe {
            std::mem::transmute::<extern "C" fn(*mut c_void, *const c_char, c_int, *const c_char, *const c_char), Logger>(
                logger_fn,
            )
        };
        let callbacks = Box::new(CallbackFunctions {
            logger: Some(logger),
            allocate_memory: None,
            free_memory: None,
            step_finished: None,
            component_environment: &*messages as *const Messages as *mut c_void,
        });
        let cstr = |s: &str| CString::new(s).unwrap_or_default();
        let (name, guid, resources) = (cstr(name), cstr(guid), cstr(resources));
        // SAFETY: NUL-terminated strings and a callbacks struct that outlive the call; the
        // callbacks and messages live in boxes the Instance keeps until after fmi2FreeInstance.
        let c = unsafe { (self.instantiate)(name.as_ptr(), 1, guid.as_ptr(), resources.as_ptr(), &*callbacks, 0, 0) };
        if c.is_null() {
            return Err(messages.into_inner().unwrap_or_default());
        }
        Ok(Instance {
            fmi: self,
            c,
            messages,
            _callbacks: callbacks,
        })
    }
}

/// A live FMU instance; freed (fmi2FreeInstance) on drop.
pub struct Instance<'a> {
    fmi: &'a Fmi2,
    c: fmi2Component,
    messages: Box<Messages>,
    _callbacks: Box<CallbackFunctions>,
}

/// An FMU state the instance gave; free it with [`Instance::free_state`].
pub struct FmuState(fmi2FMUstate);

impl Instance<'_> {
    /// Takes what the FMU logged since the last call.
    pub fn take_messages(&self) -> Vec<Message> {
        self.messages
            .lock()
            .map(|mut m| std::mem::take(&mut *m))
            .unwrap_or_default()
    }

    pub fn setup_experiment(&self, start: f64, stop: f64) -> i32 {
        // SAFETY: c is our live instance; the rest are numbers.
        unsafe { (self.fmi.setup_experiment)(self.c, 0, 0.0, start, 1, stop) }
    }

    pub fn enter_initialization_mode(&self) -> i32 {
        // SAFETY: c is our live instance.
        unsafe { (self.fmi.enter_initialization_mode)(self.c) }
    }

    pub fn exit_initialization_mode(&self) -> i32 {
        // SAFETY: c is our live instance.
        unsafe { (self.fmi.exit_initialization_mode)(self.c) }
    }

    pub fn terminate(&self) -> i32 {
        // SAFETY: c is our live instance.
        unsafe { (self.fmi.terminate)(self.c) }
    }

    /// fmi2DoStep with noSetFMUStatePriorToCurrentPoint = false (the host restores a state later).
    pub fn do_step(&self, t: f64, h: f64) -> i32 {
        // SAFETY: c is our live instance; the rest are numbers.
        unsafe { (self.fmi.do_step)(self.c, t, h, 0) }
    }

    pub fn set_real(&self, vr: &[u32], values: &[f64]) -> i32 {
        assert_eq!(vr.len(), values.len());
        // SAFETY: two arrays of vr.len() elements that live for the call.
        unsafe { (self.fmi.set_real)(self.c, vr.as_ptr(), vr.len(), values.as_ptr()) }
    }

    pub fn get_real(&self, vr: &[u32]) -> (i32, Vec<f64>) {
        let mut out = vec![f64::NAN; vr.len()];
        // SAFETY: vr and out have vr.len() elements and live for the call.
        let s = unsafe { (self.fmi.get_real)(self.c, vr.as_ptr(), vr.len(), out.as_mut_ptr()) };
        (s, out)
    }

    pub fn get_integer(&self, vr: &[u32]) -> (i32, Vec<i32>) {
        let mut out = vec![0; vr.len()];
        // SAFETY: as in get_real.
        let s = unsafe { (self.fmi.get_integer)(self.c, vr.as_ptr(), vr.len(), out.as_mut_ptr()) };
        (s, out)
    }

    pub fn get_boolean(&self, vr: &[u32]) -> (i32, Vec<bool>) {
        let mut out = vec![0; vr.len()];
        // SAFETY: as in get_real.
        let s = unsafe { (self.fmi.get_boolean)(self.c, vr.as_ptr(), vr.len(), out.as_mut_ptr()) };
        (s, out.iter().map(|b| *b != 0).collect())
    }

    pub fn get_string(&self, vr: &[u32]) -> (i32, Vec<String>) {
        let mut out = vec![std::ptr::null(); vr.len()];
        // SAFETY: as in get_real; the strings returned stay valid until the next call on c, and
        // are copied before it.
        let s = unsafe { (self.fmi.get_string)(self.c, vr.as_ptr(), vr.len(), out.as_mut_ptr()) };
        (s, out.iter().map(|p| text(*p)).collect())
    }

    pub fn get_state(&self) -> (i32, FmuState) {
        let mut state: fmi2FMUstate = std::ptr::null_mut();
        // SAFETY: a null state pointer asks the FMU for a new state (FMI 2.0 section 2.1.8).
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
        let s = unsafe { (self.fmi.serialize_fmu_state)(self.c, state.0, bytes.as_mut_ptr() as *mut c_char, size) };
        (s, bytes)
    }

    pub fn deserialize(&self, bytes: &[u8]) -> (i32, FmuState) {
        let mut state: fmi2FMUstate = std::ptr::null_mut();
        // SAFETY: bytes.len() bytes that live for the call, and a place for the new state.
        let s = unsafe {
            (self.fmi.de_serialize_fmu_state)(self.c, bytes.as_ptr() as *const c_char, bytes.len(), &mut state)
        };
        (s, FmuState(state))
    }
}

impl Drop for Instance<'_> {
    fn drop(&mut self) {
        // SAFETY: c is our live instance, freed once; the callbacks outlive the call.
        unsafe { (self.fmi.free_instance)(self.c) }
    }
}
