//! FMI 3.0 through the exported C functions: co-simulation of every model equal to FMI 2.0's to
//! the bit, arrays, time and event indicators as variables, model exchange against FMI 2.0's
//! derivatives, and the misuse the FMI 2.0 tests refuse, in FMI 3.0's words (wrong instantiation
//! token, calls in the wrong state, NaN, out of range, wrong array sizes, corrupt state), each
//! answered fmi3Error with a message and the instance unchanged.

use marine_fmus::fmi2::exports as f2;
use marine_fmus::fmi3::exports::*;
use marine_fmus::registry::{by_identifier, guid_of, token_of, MODELS};
use marine_fmus::variables::{grouped, indicator_reference, states, time_reference, Causality, VarType};
use std::ffi::{c_char, c_int, c_void, CStr, CString};
use std::sync::Mutex;

const OK: c_int = 0;
const DISCARD: c_int = 2;
const ERROR: c_int = 3;

type Messages = Mutex<Vec<(c_int, String)>>;

/// The test's logger: keeps every message (the only unsafe code here reads its arguments).
extern "C" fn record(env: *mut c_void, status: c_int, _category: *const c_char, message: *const c_char) {
    // SAFETY: env is the Box<Messages> the test passed as instanceEnvironment, alive until the
    // instance is freed; the message is NUL-terminated and lives for the call (FMI 3.0).
    let (messages, text) = unsafe { (&*(env as *const Messages), CStr::from_ptr(message).to_string_lossy()) };
    messages.lock().unwrap().push((status, text.into_owned()));
}

/// One FMI 3.0 instance and what it logged.
struct Inst {
    c: fmi3Instance,
    id: &'static str,
    log: Box<Messages>,
}

impl Inst {
    fn try_new(me: bool, token: &str) -> (fmi3Instance, Box<Messages>) {
        let log: Box<Messages> = Box::default();
        let env = &*log as *const Messages as *mut c_void;
        let (name, token) = (CString::new("t").unwrap(), CString::new(token).unwrap());
        let c = if me {
            fmi3InstantiateModelExchange(
                name.as_ptr(),
                token.as_ptr(),
                std::ptr::null(),
                false,
                false,
                env,
                Some(record),
            )
        } else {
            fmi3InstantiateCoSimulation(
                name.as_ptr(),
                token.as_ptr(),
                std::ptr::null(),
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
        (c, log)
    }
    fn new(id: &'static str, me: bool) -> Inst {
        let token = token_of(by_identifier(id).unwrap().info);
        let (c, log) = Inst::try_new(me, &token);
        assert!(!c.is_null(), "{:?}", log.lock().unwrap());
        Inst { c, id, log }
    }
    fn last(&self) -> String {
        self.log.lock().unwrap().last().map(|m| m.1.clone()).unwrap_or_default()
    }
    fn table(&self) -> &'static [marine_fmus::variables::Variable] {
        by_identifier(self.id).unwrap().info.variables
    }
    fn vr(&self, name: &str) -> u32 {
        self.table().iter().position(|v| v.name == name).unwrap() as u32
    }
    fn init(&self, stop: Option<f64>) {
        let status = fmi3EnterInitializationMode(self.c, false, 0.0, 0.0, stop.is_some(), stop.unwrap_or(0.0));
        assert_eq!(status, OK, "{}", self.last());
        assert_eq!(fmi3ExitInitializationMode(self.c), OK, "{}", self.last());
    }
    fn floats(&self, vrs: &[u32], n: usize) -> (c_int, Vec<f64>) {
        let mut out = vec![f64::NAN; n];
        let status = fmi3GetFloat64(self.c, vrs.as_ptr(), vrs.len(), out.as_mut_ptr(), n);
        (status, out)
    }
    fn step(&self, t: f64, h: f64) -> c_int {
        let (mut event, mut terminate, mut early, mut last) = (true, true, true, f64::NAN);
        let status = fmi3DoStep(self.c, t, h, true, &mut event, &mut terminate, &mut early, &mut last);
        if status == OK || status == DISCARD {
            // A step runs to its end or is rolled back to its start.
            assert_eq!((event, terminate, early), (false, false, false));
            let expected = if status == OK { t + h } else { t };
            assert!(
                (last - expected).abs() < 1e-12,
                "lastSuccessfulTime {last}, expected {expected}"
            );
        }
        status
    }
    /// The serialized FMU state: what a refused call must leave as it was.
    fn fingerprint(&self) -> Vec<u8> {
        let mut s: fmi3FMUState = std::ptr::null_mut();
        assert_eq!(fmi3GetFMUState(self.c, &mut s), OK);
        let mut size = 0usize;
        assert_eq!(fmi3SerializedFMUStateSize(self.c, s, &mut size), OK);
        let mut bytes = vec![0u8; size];
        assert_eq!(fmi3SerializeFMUState(self.c, s, bytes.as_mut_ptr(), size), OK);
        assert_eq!(fmi3FreeFMUState(self.c, &mut s), OK);
        bytes
    }
    /// `status` is fmi3Error, a message says `text`, and nothing changed since `before`.
    fn refused(&self, status: c_int, text: &str, before: &[u8]) {
        assert_eq!(status, ERROR, "expected a refusal about {text:?}");
        let last = self.last();
        assert!(last.contains(text), "{last:?} does not say {text:?}");
        assert_eq!(
            self.fingerprint(),
            before,
            "a refused call changed the instance: {last}"
        );
    }
}

impl Drop for Inst {
    fn drop(&mut self) {
        fmi3FreeInstance(self.c);
    }
}

/// An FMI 2.0 co-simulation instance of the same model, without a logger.
fn fmi2_instance(id: &str) -> f2::fmi2Component {
    let functions = f2::fmi2CallbackFunctions {
        logger: None,
        allocateMemory: None,
        freeMemory: None,
        stepFinished: None,
        componentEnvironment: std::ptr::null_mut(),
    };
    let (name, guid) = (
        CString::new("t").unwrap(),
        CString::new(guid_of(by_identifier(id).unwrap().info)).unwrap(),
    );
    let c = f2::fmi2Instantiate(name.as_ptr(), 1, guid.as_ptr(), std::ptr::null(), &functions, 0, 0);
    assert!(!c.is_null());
    c
}

/// The Real outputs of `id` after `n` steps of its default experiment in each standard.
fn both_standards(id: &'static str, n: usize) -> (Vec<u64>, Vec<u64>) {
    let info = by_identifier(id).unwrap().info;
    let h = info.default_experiment.step;
    let outputs: Vec<u32> = (0..info.variables.len() as u32)
        .filter(|&vr| {
            let v = &info.variables[vr as usize];
            v.causality == Causality::Output && v.var_type() == VarType::Real
        })
        .collect();
    let bits = |xs: &[f64]| xs.iter().map(|x| x.to_bits()).collect::<Vec<u64>>();
    let c2 = fmi2_instance(id);
    assert_eq!(f2::fmi2SetupExperiment(c2, 0, 0.0, 0.0, 0, 0.0), OK);
    assert_eq!(f2::fmi2EnterInitializationMode(c2), OK);
    assert_eq!(f2::fmi2ExitInitializationMode(c2), OK);
    let i3 = Inst::new(id, false);
    i3.init(None);
    let (mut a, mut b) = (Vec::new(), Vec::new());
    for k in 0..n {
        let t = k as f64 * h;
        assert_eq!(f2::fmi2DoStep(c2, t, h, 1), OK);
        assert_eq!(i3.step(t, h), OK, "{}", i3.last());
        let mut y2 = vec![0.0; outputs.len()];
        assert_eq!(
            f2::fmi2GetReal(c2, outputs.as_ptr(), outputs.len(), y2.as_mut_ptr()),
            OK
        );
        // The FMI 3.0 references of the scalar outputs are the table's.
        let scalars: Vec<u32> = outputs
            .iter()
            .copied()
            .filter(|vr| {
                grouped(info.variables, info.arrays)
                    .unwrap()
                    .iter()
                    .any(|g| g.vr == *vr && g.array.is_none())
            })
            .collect();
        let (status, y3) = i3.floats(&scalars, scalars.len());
        assert_eq!(status, OK, "{}", i3.last());
        let y2: Vec<f64> = outputs
            .iter()
            .zip(&y2)
            .filter(|(vr, _)| scalars.contains(vr))
            .map(|p| *p.1)
            .collect();
        a.extend(bits(&y2));
        b.extend(bits(&y3));
    }
    f2::fmi2FreeInstance(c2);
    (a, b)
}

#[test]
fn co_simulation_equals_fmi2_to_the_bit_on_every_model() {
    for e in MODELS {
        let (fmi2, fmi3) = both_standards(e.info.identifier, 12);
        assert!(!fmi2.is_empty());
        assert_eq!(fmi2, fmi3, "{}", e.info.identifier);
    }
}

#[test]
fn an_array_is_one_reference_holding_its_elements_values() {
    let i = Inst::new("cplane", false);
    let trim = i.vr("trim_start");
    let on = [1u8];
    assert_eq!(fmi3SetBoolean(i.c, &trim, 1, on.as_ptr(), 1), OK, "{}", i.last());
    i.init(None);
    let (first, second) = (i.vr("eig_re[1]"), i.vr("eig_re[2]"));
    let (status, block) = i.floats(&[first], 18);
    assert_eq!(status, OK, "{}", i.last());
    assert!(
        block.iter().any(|x| *x != 0.0) && block.windows(2).all(|w| w[0] <= w[1]),
        "{block:?}"
    );
    // The same numbers as FMI 2.0's eighteen scalars.
    let c2 = fmi2_instance("cplane");
    let mut t = 1;
    assert_eq!(f2::fmi2SetBoolean(c2, &trim, 1, &mut t), OK);
    assert_eq!(f2::fmi2SetupExperiment(c2, 0, 0.0, 0.0, 0, 0.0), OK);
    assert_eq!(f2::fmi2EnterInitializationMode(c2), OK);
    assert_eq!(f2::fmi2ExitInitializationMode(c2), OK);
    let vrs: Vec<u32> = (first..first + 18).collect();
    let mut scalars = vec![0.0; 18];
    assert_eq!(f2::fmi2GetReal(c2, vrs.as_ptr(), 18, scalars.as_mut_ptr()), OK);
    f2::fmi2FreeInstance(c2);
    assert_eq!(block, scalars);
    // An array and a scalar in one call; the later elements are not variables of their own.
    let depth = i.vr("depth");
    let (status, both) = i.floats(&[depth, first], 19);
    assert_eq!((status, &both[1..]), (OK, &block[..]));
    let before = i.fingerprint();
    i.refused(
        i.floats(&[second], 1).0,
        "is an element of the array at value reference",
        &before,
    );
    i.refused(
        i.floats(&[first], 17).0,
        "nValues = 17: the 1 value references hold 18 values",
        &before,
    );
}

#[test]
fn arrays_are_set_whole_and_checked_before_anything_changes() {
    let i = Inst::new("flying_yacht", false);
    i.init(None);
    let force = i.vr("f_foil1");
    let forces = [1.0e3, 2.0e3, 3.0e3, 4.0e3, 10.0, 20.0];
    assert_eq!(fmi3SetFloat64(i.c, &force, 1, forces.as_ptr(), 6), OK, "{}", i.last());
    let (status, back) = i.floats(&[force], 6);
    assert_eq!((status, back.as_slice()), (OK, &forces[..]));
    let before = i.fingerprint();
    let mut bad = forces;
    bad[3] = f64::NAN;
    i.refused(fmi3SetFloat64(i.c, &force, 1, bad.as_ptr(), 6), "f_foil4", &before);
    // (other values than the array holds: a refused call that wrote one would show)
    let other = [9.0; 6];
    i.refused(
        fmi3SetFloat64(i.c, &force, 1, other.as_ptr(), 5),
        "nValues = 5",
        &before,
    );
}

#[test]
fn time_and_event_indicators_are_float64_variables() {
    let i = Inst::new("cplane_depth", true);
    let table = i.table();
    i.init(None);
    let (t, z1) = (time_reference(table), indicator_reference(table, 0));
    let (status, got) = i.floats(&[t, z1, indicator_reference(table, 1)], 3);
    assert_eq!(status, OK, "{}", i.last());
    assert_eq!(got[0], 0.0);
    let mut z = [f64::NAN; 2];
    assert_eq!(fmi3GetEventIndicators(i.c, z.as_mut_ptr(), 2), OK, "{}", i.last());
    assert_eq!(&got[1..], &z[..]);
    let before = i.fingerprint();
    let one = [1.0];
    i.refused(
        fmi3SetFloat64(i.c, &t, 1, one.as_ptr(), 1),
        "time is the independent variable",
        &before,
    );
    i.refused(fmi3SetFloat64(i.c, &z1, 1, one.as_ptr(), 1), "event indicator", &before);
    let mut n = 0usize;
    assert_eq!(fmi3GetNumberOfEventIndicators(i.c, &mut n), OK);
    assert_eq!(n, 2);
    assert_eq!(fmi3GetNumberOfContinuousStates(i.c, &mut n), OK);
    assert_eq!(n, states(table).len());
}

#[test]
fn model_exchange_gives_fmi2s_derivatives() {
    for e in MODELS {
        let id = e.info.identifier;
        let nx = states(e.info.variables).len();
        let i = Inst::new(id, true);
        i.init(None);
        let (mut a, mut b, mut c, mut d, mut f, mut next) = (true, true, true, true, true, 0.0);
        assert_eq!(
            fmi3UpdateDiscreteStates(i.c, &mut a, &mut b, &mut c, &mut d, &mut f, &mut next),
            OK
        );
        assert_eq!((a, b, f), (false, false, false));
        assert_eq!(fmi3EnterContinuousTimeMode(i.c), OK);
        let mut dx3 = vec![f64::NAN; nx];
        assert_eq!(
            fmi3GetContinuousStateDerivatives(i.c, dx3.as_mut_ptr(), nx),
            OK,
            "{}",
            i.last()
        );
        let functions = f2::fmi2CallbackFunctions {
            logger: None,
            allocateMemory: None,
            freeMemory: None,
            stepFinished: None,
            componentEnvironment: std::ptr::null_mut(),
        };
        let (name, guid) = (CString::new("t").unwrap(), CString::new(guid_of(e.info)).unwrap());
        let c2 = f2::fmi2Instantiate(name.as_ptr(), 0, guid.as_ptr(), std::ptr::null(), &functions, 0, 0);
        assert_eq!(f2::fmi2SetupExperiment(c2, 0, 0.0, 0.0, 0, 0.0), OK);
        assert_eq!(f2::fmi2EnterInitializationMode(c2), OK);
        assert_eq!(f2::fmi2ExitInitializationMode(c2), OK);
        let mut info = f2::fmi2EventInfo::default();
        assert_eq!(f2::fmi2NewDiscreteStates(c2, &mut info), OK);
        assert_eq!(f2::fmi2EnterContinuousTimeMode(c2), OK);
        let mut dx2 = vec![f64::NAN; nx];
        assert_eq!(f2::fmi2GetDerivatives(c2, dx2.as_mut_ptr(), nx), OK);
        f2::fmi2FreeInstance(c2);
        let bits = |v: &[f64]| v.iter().map(|x| x.to_bits()).collect::<Vec<_>>();
        assert_eq!(bits(&dx2), bits(&dx3), "{id}");
        // A wrong count is refused by name.
        let before = i.fingerprint();
        let status = fmi3GetContinuousStateDerivatives(i.c, dx3.as_mut_ptr(), nx + 1);
        i.refused(
            status,
            &format!("nContinuousStates = {}: this model has {nx}", nx + 1),
            &before,
        );
    }
}

#[test]
fn misuse_is_refused_in_fmi3_words_and_changes_nothing() {
    // Instantiation: a wrong token, the FMI 2.0 GUID, event mode in co-simulation, scheduled execution.
    let guid = guid_of(by_identifier("yacht_pid").unwrap().info);
    for (token, expected) in [
        (
            "{nothing}",
            "instantiationToken {nothing} is not the instantiation token",
        ),
        (guid.as_str(), "is not the instantiation token"),
    ] {
        let (c, log) = Inst::try_new(false, token);
        assert!(c.is_null());
        assert!(
            log.lock()
                .unwrap()
                .iter()
                .any(|m| m.0 == ERROR && m.1.contains(expected)),
            "{:?}",
            log.lock().unwrap()
        );
    }
    let log: Box<Messages> = Box::default();
    let env = &*log as *const Messages as *mut c_void;
    let (name, token) = (
        CString::new("t").unwrap(),
        CString::new(token_of(by_identifier("ocean").unwrap().info)).unwrap(),
    );
    let c = fmi3InstantiateCoSimulation(
        name.as_ptr(),
        token.as_ptr(),
        std::ptr::null(),
        false,
        false,
        true,
        false,
        std::ptr::null(),
        0,
        env,
        Some(record),
        None,
    );
    assert!(c.is_null() && log.lock().unwrap()[0].1.contains("hasEventMode"));
    let c = fmi3InstantiateScheduledExecution(
        name.as_ptr(),
        token.as_ptr(),
        std::ptr::null(),
        false,
        false,
        env,
        Some(record),
        None,
        None,
        None,
    );
    assert!(c.is_null() && log.lock().unwrap()[1].1.contains("not Scheduled Execution"));

    let i = Inst::new("yacht_pid", false);
    let before = i.fingerprint();
    i.refused(
        i.step(0.0, 0.1),
        "fmi3DoStep: illegal call sequence: not allowed in state Instantiated; expected StepMode",
        &before,
    );
    i.init(Some(1.0));
    let before = i.fingerprint();
    // NaN, out of range, a type no variable has, an FMI 2.0 call, clocks, a step past the stop time.
    let kp = i.vr("kp");
    let theta = i.vr("theta");
    let nan = [f64::NAN];
    i.refused(fmi3SetFloat64(i.c, &theta, 1, nan.as_ptr(), 1), "theta", &before);
    let mut wide = [0u8];
    i.refused(
        fmi3GetUInt8(i.c, &kp, 1, wide.as_mut_ptr(), 1),
        "is kp of type Float64, not UInt8",
        &before,
    );
    let limit = i.vr("anti_windup");
    let on = [0i32];
    i.refused(
        fmi3SetInt32(i.c, &limit, 1, on.as_ptr(), 1),
        "of type Boolean, not Int32",
        &before,
    );
    i.refused(f2::fmi2Reset(i.c), "this instance was made by fmi3Instantiate", &before);
    let mut clock = [false];
    i.refused(
        fmi3GetClock(i.c, &kp, 1, clock.as_mut_ptr()),
        "not available: this FMU declares no clocks",
        &before,
    );
    i.refused(i.step(0.0, 2.0), "after the stop time 1 s", &before);
    i.refused(
        fmi3CompletedIntegratorStep(i.c, true, &mut clock[0], &mut false),
        "a function of Model Exchange only",
        &before,
    );
    // A corrupt state is refused when deserialized.
    let mut bytes = before.clone();
    let k = bytes.len() / 2;
    bytes[k] ^= 0x40;
    let mut s: fmi3FMUState = std::ptr::null_mut();
    i.refused(
        fmi3DeserializeFMUState(i.c, bytes.as_ptr(), bytes.len(), &mut s),
        "checksum",
        &before,
    );
    assert!(s.is_null());
    // Out of range: kp, a tunable parameter with minimum 0.
    let below = [-1.0];
    i.refused(
        fmi3SetFloat64(i.c, &kp, 1, below.as_ptr(), 1),
        "kp = -1: below its minimum 0",
        &before,
    );
    assert_eq!(i.step(0.0, 0.5), OK, "{}", i.last());
}

#[test]
fn a_discarded_step_answers_its_start_as_the_last_successful_time() {
    // yacht_pid accepts z_e = 1e300 (an input without a range); its forces would be infinite.
    let i = Inst::new("yacht_pid", false);
    let category = CString::new("logStatusDiscard").unwrap();
    assert_eq!(fmi3SetDebugLogging(i.c, true, 1, [category.as_ptr()].as_ptr()), OK);
    i.init(None);
    let mut t = 0.0;
    for _ in 0..10 {
        assert_eq!(i.step(t, 0.01), OK);
        t += 0.01;
    }
    let mut saved: fmi3FMUState = std::ptr::null_mut();
    assert_eq!(fmi3GetFMUState(i.c, &mut saved), OK);
    let z = i.vr("z_e");
    let huge = [1e300];
    assert_eq!(fmi3SetFloat64(i.c, &z, 1, huge.as_ptr(), 1), OK);
    let (mut event, mut terminate, mut early, mut last) = (true, true, true, f64::NAN);
    // (infinite through the derivative term at this step: 1e302 m/s)
    let status = fmi3DoStep(i.c, t, 0.01, false, &mut event, &mut terminate, &mut early, &mut last);
    assert_eq!(status, DISCARD, "{}", i.last());
    assert_eq!((event, terminate, early), (false, false, false));
    assert!(
        (last - t).abs() < 1e-12,
        "lastSuccessfulTime {last}: the step's start {t}"
    );
    assert!(i.last().contains("fmi3DoStep: step from t = 0.09"), "{}", i.last());
    let before = i.fingerprint();
    let expected = "not allowed in state StepDiscarded; expected StepMode";
    i.refused(i.step(t, 0.01), expected, &before);
    // Back to the saved state, the run goes on.
    assert_eq!(fmi3SetFMUState(i.c, saved), OK);
    assert_eq!(fmi3FreeFMUState(i.c, &mut saved), OK);
    assert!(saved.is_null());
    assert_eq!(i.step(t, 0.01), OK, "{}", i.last());
}
