//! One FMU instance in safe Rust, for either standard and either interface: the state machine's
//! transitions (which call is allowed in which state is the standard's table of calls, checked by
//! the trampoline in `ffi` before any method here runs), the checks on every call, and the
//! bookkeeping between the host and the model. The C entry points only convert arguments and call
//! these methods, passing their own name for the messages.
//!
//! A rejected call (wrong state, unknown or wrong-typed value reference, NaN, out of range, bad step,
//! a step past the stop time) returns `Error` with a log message and changes nothing, so a host can
//! correct itself and go on. A step that fails inside the model, or gives a NaN or infinite output,
//! is rolled back to its start; outputs that would not be finite are never handed out with fmi2OK.

use super::machine::{Call, Interface, State};
use super::state::{self, Snapshot};
use super::{Category, Standard, Status};
use crate::model::{Constructor, Log, Message, Model, StepError};
use crate::variables::{check_value, Causality, Value, Values, VarType, Variability, Variable};
use std::any::Any;
use std::panic::{catch_unwind, AssertUnwindSafe};
use std::path::PathBuf;

/// How far past the stop time of the experiment a step may end: 1e-9 relative to the stop time
/// (absolute below 1 s), the same roundoff the communication point is allowed, so a host that sums
/// its step sizes still reaches the stop time.
const STOP_TOLERANCE: f64 = 1e-9;

/// The text of a panic's payload: `panic!` gives a `&str` or a `String`.
pub fn panic_text(payload: &(dyn Any + Send)) -> &str {
    if let Some(s) = payload.downcast_ref::<&str>() {
        s
    } else if let Some(s) = payload.downcast_ref::<String>() {
        s
    } else {
        "(a panic payload that is not a string)"
    }
}

/// Where log messages go: the host's callback, wrapped by the C layer.
pub type Logger = Box<dyn Fn(Status, &str, &str) + Send>;

/// `fmi2GetStatus` kinds (fmi2StatusKind).
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum StatusKind {
    DoStepStatus,
    PendingStatus,
    LastSuccessfulTime,
    Terminated,
}

mod exchange;
mod served;
pub use exchange::EventInfo;
pub use served::fmi3_type;

pub struct Instance {
    pub name: String,
    /// The GUID (FMI 2.0) or instantiation token (FMI 3.0) the host instantiated with.
    guid: String,
    standard: Standard,
    interface: Interface,
    construct: Constructor,
    resources: Option<PathBuf>,
    model: Box<dyn Model>,
    values: Values,
    state: State,
    time: f64,
    start_time: f64,
    /// fmi2SetupExperiment's stop time, when the host defined one: no step may end after it. Part
    /// of the experiment, not of an FMU state.
    stop_time: Option<f64>,
    /// The variables a model computes (outputs, locals, calculated parameters): the only ones a
    /// step writes, so the only ones its undo record holds and its output check reads.
    computed: Vec<u32>,
    /// The continuous states as (state, derivative) value references, in the state vector's order
    /// (from the table, once: model exchange asks on every right-hand side).
    pairs: Vec<(u32, u32)>,
    /// Their values before the step in progress (the undo record), kept between steps so that
    /// taking it allocates nothing.
    undo: Vec<Value>,
    /// FMI 3.0: what each value reference stands for (arrays, time, event indicators); empty for
    /// FMI 2.0, whose references are the table's.
    served: Vec<served::Served>,
    /// Inputs or parameters changed since the outputs were last computed.
    dirty: bool,
    /// The local derivative variables in `values` belong to the current states, time and inputs
    /// (they are computed only when read).
    derivatives_fresh: bool,
    /// In initialisation mode, the outcome of the model's initialisation on the current values
    /// (`None` once one changes): a failed initialisation (a trim with no equilibrium, say) is
    /// answered again from here on each read instead of being solved again, and a successful one
    /// is not repeated by fmi2ExitInitializationMode. Not part of an FMU state.
    init_outcome: Option<Result<(), String>>,
    last_step: Status,
    logger: Logger,
    enabled: [bool; Category::ALL.len()],
}

/// Outcome of a call that is refused: already logged, carries the status to return.
type Refused = Status;

impl Instance {
    /// Instantiation, after the C layer has found the model by GUID or token and the resources.
    #[allow(clippy::too_many_arguments)]
    pub fn new(
        name: &str,
        guid: &str,
        standard: Standard,
        interface: Interface,
        construct: Constructor,
        resources: Option<PathBuf>,
        logging_on: bool,
        logger: Logger,
    ) -> Result<Instance, (Logger, String)> {
        let model = match catch_unwind(|| construct(resources.as_deref())) {
            Ok(Ok(m)) => m,
            Ok(Err(e)) => return Err((logger, e)),
            Err(p) => {
                let text = format!("panic in instantiation: {} (constructing the model)", panic_text(&*p));
                return Err((logger, text));
            }
        };
        let table = model.info().variables;
        let served = match standard {
            Standard::Fmi2 => Vec::new(),
            Standard::Fmi3 => match served::layout(model.info()) {
                Ok(s) => s,
                Err(e) => return Err((logger, e)),
            },
        };
        let values = Values::from_table(table);
        let computed = (0..table.len() as u32)
            .filter(|&vr| {
                matches!(
                    table[vr as usize].causality,
                    Causality::Output | Causality::CalculatedParameter | Causality::Local
                )
            })
            .collect();
        Ok(Instance {
            computed,
            pairs: crate::variables::states(table),
            served,
            undo: Vec::new(),
            name: name.to_string(),
            guid: guid.to_string(),
            standard,
            interface,
            construct,
            resources,
            model,
            values,
            state: State::Instantiated,
            time: 0.0,
            start_time: 0.0,
            stop_time: None,
            dirty: true,
            derivatives_fresh: false,
            init_outcome: None,
            last_step: Status::Ok,
            logger,
            enabled: [logging_on; Category::ALL.len()],
        })
    }

    pub fn guid(&self) -> &str {
        &self.guid
    }
    pub fn state(&self) -> State {
        self.state
    }
    pub fn time(&self) -> f64 {
        self.time
    }
    pub fn table(&self) -> &'static [Variable] {
        self.model.info().variables
    }

    pub fn interface(&self) -> Interface {
        self.interface
    }
    pub fn standard(&self) -> Standard {
        self.standard
    }

    // ---- logging -------------------------------------------------------------------------------

    /// Sends a message to the host if its category is enabled. Errors and fatal errors always go.
    pub fn log(&self, status: Status, category: Category, message: &str) {
        let always = matches!(category, Category::Error | Category::Fatal);
        if always || self.enabled[category as usize] {
            (self.logger)(status, category.name(), message);
        }
    }

    /// Logs `message` under `call` as an error and returns the status to hand back.
    pub fn refuse(&self, call: &str, message: &str) -> Refused {
        self.log_error(&format!("{call}: {message}"))
    }

    /// Logs a caught panic, keeping its message: "panic in <call>: <message>; <what happened>".
    pub fn panicked(&self, call: &str, payload: &(dyn Any + Send), what: &str) -> Refused {
        self.log_error(&format!("panic in {call}: {}; {what}", panic_text(payload)))
    }

    fn forward(&self, log: Log) {
        for m in log.messages {
            match m {
                Message::Info(t) => self.log(Status::Ok, Category::Events, &t),
                Message::Warning(t) => self.log(Status::Warning, Category::Warning, &t),
            }
        }
    }

    /// Is the host listening to `logCalls`? (Callers build the text of a call only then.)
    pub fn logs_calls(&self) -> bool {
        self.enabled[Category::Calls as usize]
    }

    /// Logs a call for the `logCalls` category.
    pub fn trace(&self, text: &str) {
        if self.logs_calls() {
            (self.logger)(Status::Ok, Category::Calls.name(), text);
        }
    }

    /// Refuses `call` unless the table of calls allows it in the current state. The trampoline
    /// asks this before every call; the methods below assume it was asked.
    pub fn check_state(&self, call: &Call) -> Result<(), Refused> {
        let standard = self.standard;
        if call.standard != standard {
            return Err(self.refuse(
                call.name,
                &format!("this instance was made by {}Instantiate*", standard.prefix()),
            ));
        }
        if let Some(only) = call.only.filter(|i| *i != self.interface) {
            return Err(self.refuse(
                call.name,
                &format!(
                    "a function of {} only: this instance was instantiated as {}",
                    only.name(standard),
                    self.interface.name(standard)
                ),
            ));
        }
        if call.allowed == 0 {
            return Err(self.refuse(call.name, &format!("not available: {}", call.never)));
        }
        if call.allows(self.state) {
            Ok(())
        } else {
            Err(self.refuse(
                call.name,
                &format!(
                    "illegal call sequence: not allowed in state {}; expected {}",
                    self.state.name(standard),
                    call.expected()
                ),
            ))
        }
    }

    /// The first Real output, calculated parameter or local variable in `values` that is NaN or
    /// infinite, in words; `None` when all are finite. No such value may leave with fmi2OK.
    fn non_finite(&self, values: &Values) -> Option<String> {
        let (table, all) = (self.table(), values.as_slice());
        self.computed.iter().find_map(|&vr| match &all[vr as usize] {
            Value::Real(x) if !x.is_finite() => Some(format!(
                "{} (value reference {vr}) came out as {x}, not a finite number",
                table[vr as usize].name
            )),
            _ => None,
        })
    }

    // ---- the calls -----------------------------------------------------------------------------

    /// FMI 2.0 section 2.1.5 (FMI 3.0 alike): with `loggingOn` and no categories every category is on; with
    /// `loggingOn` and categories "only debug messages according to the categories argument shall be
    /// printed", so exactly the listed ones are on afterwards (a second call narrows as well as
    /// widens; Reference-FMUs instead switch on the listed ones and keep the rest). Without
    /// `loggingOn` the listed categories, or all when none is listed, are switched off.
    pub fn set_debug_logging(&mut self, call: &str, on: bool, categories: &[String]) -> Status {
        if categories.is_empty() {
            self.enabled = [on; Category::ALL.len()];
            return Status::Ok;
        }
        let mut enabled = if on { [false; Category::ALL.len()] } else { self.enabled };
        for c in categories {
            match Category::ALL.iter().find(|k| k.name() == c) {
                Some(k) => enabled[*k as usize] = on,
                None => {
                    let names: Vec<_> = Category::ALL.iter().map(|k| k.name()).collect();
                    return self.refuse(
                        call,
                        &format!("unknown log category \"{c}\"; expected one of {}", names.join(", ")),
                    );
                }
            }
        }
        self.enabled = enabled;
        Status::Ok
    }

    pub fn setup_experiment(&mut self, call: &str, start: f64, stop: Option<f64>) -> Status {
        if !start.is_finite() {
            return self.refuse(call, &format!("startTime = {start}: expected a finite number"));
        }
        if let Some(stop) = stop {
            if stop.is_nan() || stop < start {
                return self.refuse(
                    call,
                    &format!("stopTime = {stop}: expected a number >= startTime {start}"),
                );
            }
        }
        self.start_time = start;
        self.time = start;
        self.stop_time = stop.filter(|s| s.is_finite());
        Status::Ok
    }

    pub fn enter_initialization_mode(&mut self) -> Status {
        self.state = State::InitializationMode;
        self.touch();
        Status::Ok
    }

    pub fn exit_initialization_mode(&mut self, call: &str) -> Status {
        match self.initialize_transactionally(call) {
            Ok(()) => {
                self.state = match self.interface {
                    Interface::CoSimulation => State::StepComplete,
                    Interface::ModelExchange => State::EventMode,
                };
                Status::Ok
            }
            Err(s) => s,
        }
    }

    /// An input or parameter changed (or the instance started again): outputs and initialisation
    /// are out of date.
    fn touch(&mut self) {
        self.dirty = true;
        self.derivatives_fresh = false;
        self.init_outcome = None;
    }

    /// Runs the model's initialisation on the current values, once for each set of them; on
    /// failure nothing changes.
    fn initialize_transactionally(&mut self, call: &str) -> Result<(), Refused> {
        let outcome = match self.init_outcome.take() {
            Some(Err(e)) => {
                let text = format!("{e} (at {call}, with no input or parameter changed since)");
                self.init_outcome = Some(Err(e));
                return Err(self.log_error(&text));
            }
            Some(Ok(())) => Ok(()),
            None => self.run_initialization(call),
        };
        self.init_outcome = Some(outcome.clone());
        outcome.map_err(|text| self.log_error(&text))
    }

    /// Runs a call that may initialise the model first (a getter in initialisation mode, on values
    /// not initialised yet); when the call is then refused (`refused` of its result), the
    /// initialisation is undone with it: a refused call changes nothing.
    fn unchanged_on_refusal<R>(&mut self, refused: fn(&R) -> bool, body: impl FnOnce(&mut Self) -> R) -> R {
        if !(self.state == State::InitializationMode && self.init_outcome.is_none()) {
            return body(self);
        }
        let before = (self.values.clone(), self.model.clone_box(), self.time, self.dirty);
        let result = body(self);
        if refused(&result) && matches!(self.init_outcome, Some(Ok(()))) {
            (self.values, self.model, self.time, self.dirty) = before;
            self.init_outcome = None;
            self.derivatives_fresh = false;
        }
        result
    }

    fn log_error(&self, text: &str) -> Refused {
        self.log(Status::Error, Category::Error, text);
        Status::Error
    }

    /// The model's initialisation on a copy of the values and of the model, kept only on success;
    /// `Err` carries the message to log.
    fn run_initialization(&mut self, call: &str) -> Result<(), String> {
        let mut values = self.values.clone();
        let mut log = Log::default();
        let (mut model, time) = (self.model.clone_box(), self.start_time);
        let result = catch_unwind(AssertUnwindSafe(|| model.initialize(&mut values, time, &mut log)));
        self.forward(log);
        match result {
            Ok(Ok(())) => {
                if let Some(bad) = self.non_finite(&values) {
                    return Err(format!("{call}: initialisation failed: {bad}"));
                }
                self.model = model;
                self.values = values;
                self.time = time;
                self.dirty = false;
                Ok(())
            }
            Ok(Err(e)) => Err(format!("{call}: initialisation failed: {e}")),
            Err(p) => Err(format!(
                "panic in {call}: {}; in the model's initialisation; nothing was changed",
                panic_text(&*p)
            )),
        }
    }

    pub fn terminate(&mut self) -> Status {
        self.state = State::Terminated;
        Status::Ok
    }

    pub fn reset(&mut self, call: &str) -> Status {
        let fresh = match catch_unwind(|| (self.construct)(self.resources.as_deref())) {
            Ok(Ok(m)) => m,
            Ok(Err(e)) => return self.refuse(call, &e),
            Err(p) => return self.panicked(call, &*p, "constructing the model; nothing was changed"),
        };
        self.values = Values::from_table(fresh.info().variables);
        self.model = fresh;
        self.state = State::Instantiated;
        self.time = 0.0;
        self.start_time = 0.0;
        self.stop_time = None;
        self.touch();
        self.last_step = Status::Ok;
        Status::Ok
    }

    /// Brings the outputs up to date with the inputs before they are read.
    fn refresh(&mut self, call: &str) -> Result<(), Refused> {
        if !self.dirty {
            return Ok(());
        }
        if self.state == State::InitializationMode {
            return self.initialize_transactionally(call);
        }
        if !matches!(
            self.state,
            State::StepComplete | State::EventMode | State::ContinuousTimeMode
        ) {
            return Ok(()); // after a failed step or termination: the last values stand
        }
        let mut values = self.values.clone();
        let (model, time) = (&mut self.model, self.time);
        match catch_unwind(AssertUnwindSafe(|| model.evaluate(&mut values, time))) {
            Ok(Ok(())) => {
                if let Some(bad) = self.non_finite(&values) {
                    let text = format!("could not compute the outputs: {bad}; nothing was changed");
                    return Err(self.refuse(call, &text));
                }
                self.values = values;
                self.dirty = false;
                Ok(())
            }
            Ok(Err(e)) => Err(self.refuse(call, &format!("could not compute the outputs: {e}"))),
            Err(p) => Err(self.panicked(call, &*p, "in the model computing the outputs; nothing was changed")),
        }
    }

    /// Getting values of table variables: every reference is checked before anything is read.
    pub fn get(&mut self, call: &str, ty: VarType, vrs: &[u32]) -> Result<Vec<Value>, Refused> {
        for &vr in vrs {
            self.variable(call, vr, ty)?;
        }
        self.refresh(call)?;
        if !self.derivatives_fresh && vrs.iter().any(|&vr| self.is_local_derivative(vr)) {
            self.update_derivatives(call)?;
        }
        let values: Vec<Value> = vrs
            .iter()
            .map(|&vr| self.values.get(vr).cloned().expect("checked above"))
            .collect();
        // The last guard of "no NaN or infinity leaves with fmi2OK", whatever put it there.
        for (&vr, v) in vrs.iter().zip(&values) {
            if let Value::Real(x) = v {
                if !x.is_finite() {
                    let name = self.table()[vr as usize].name;
                    return Err(self.refuse(
                        call,
                        &format!("{name} (value reference {vr}) is {x}, not a finite number"),
                    ));
                }
            }
        }
        Ok(values)
    }

    /// Setting values of table variables: all values are checked first, then all are written, so
    /// a refused call leaves every variable as it was.
    pub fn set(&mut self, call: &str, ty: VarType, vrs: &[u32], new: Vec<Value>) -> Status {
        for (&vr, value) in vrs.iter().zip(&new) {
            let var = match self.variable(call, vr, ty) {
                Ok(v) => v,
                Err(s) => return s,
            };
            let continuous_input = var.causality == Causality::Input && var.variability == Variability::Continuous;
            let settable = match self.state {
                State::StepComplete | State::EventMode => var.settable_when_running(),
                State::ContinuousTimeMode => continuous_input,
                _ => var.settable_before_init(),
            };
            if !settable {
                let why = match var.causality {
                    Causality::Parameter if self.state == State::ContinuousTimeMode && var.settable_when_running() => {
                        "a tunable parameter: set it in event mode (enter event mode first), not in continuous-time mode"
                    }
                    Causality::Parameter => "a fixed parameter: set it before initialisation mode is left",
                    Causality::Input if self.state == State::ContinuousTimeMode => {
                        "a discrete input: set it in event mode (enter event mode first), not in continuous-time mode"
                    }
                    _ => "not settable (only inputs and parameters are)",
                };
                return self.refuse(call, &format!("{} (value reference {vr}) is {why}", var.name));
            }
            if let Err(e) = check_value(var, value) {
                return self.refuse(call, &format!("{e} (value reference {vr})"));
            }
        }
        for (&vr, value) in vrs.iter().zip(new) {
            *self.values.get_mut(vr).expect("checked above") = value;
        }
        self.touch();
        Status::Ok
    }

    /// A type's name in the host's standard.
    fn type_name(&self, ty: VarType) -> &'static str {
        match self.standard {
            Standard::Fmi2 => ty.name(),
            Standard::Fmi3 => fmi3_type(ty),
        }
    }

    fn variable(&self, call: &str, vr: u32, ty: VarType) -> Result<&'static Variable, Refused> {
        let table = self.table();
        match table.get(vr as usize) {
            None => Err(self.refuse(
                call,
                &format!(
                    "unknown value reference {vr}: this model has references 0 to {}",
                    table.len() - 1
                ),
            )),
            Some(v) if v.var_type() != ty => Err(self.refuse(
                call,
                &format!(
                    "value reference {vr} is {} of type {}, not {}",
                    v.name,
                    self.type_name(v.var_type()),
                    self.type_name(ty)
                ),
            )),
            Some(v) => Ok(v),
        }
    }

    pub fn do_step(&mut self, call: &str, t: f64, h: f64) -> Status {
        if !(h.is_finite() && h > 0.0) {
            return self.refuse(
                call,
                &format!("communicationStepSize = {h}: expected a finite number > 0"),
            );
        }
        let tolerance = 1e-9 * self.time.abs().max(1.0);
        if !t.is_finite() || (t - self.time).abs() > tolerance {
            return self.refuse(
                call,
                &format!(
                    "currentCommunicationPoint = {t}: expected the instance's time {}",
                    self.time
                ),
            );
        }
        if let Some(stop) = self.stop_time {
            if t + h > stop + STOP_TOLERANCE * stop.abs().max(1.0) {
                return self.refuse(
                    call,
                    &format!(
                        "communicationStepSize = {h}: the step from t = {t} s would end at {} s, \
                         after the stop time {stop} s of the experiment",
                        t + h
                    ),
                );
            }
        }
        // The undo record: what a failed or panicking step must not lose (a step writes only the
        // computed variables; inputs and parameters are the host's).
        self.values.gather(&self.computed, &mut self.undo);
        let saved_state = self.model.save_state();
        let mut log = Log::default();
        let (model, values) = (&mut self.model, &mut self.values);
        let result = catch_unwind(AssertUnwindSafe(|| model.step(values, t, h, &mut log)));
        self.forward(log);
        // A step that gives a non-finite output is discarded like a solver failure.
        let result = match result {
            Ok(Ok(())) => match self.non_finite(&self.values) {
                Some(bad) => Ok(Err(StepError::Discard(format!("{bad}; rolled back to t = {t} s")))),
                None => Ok(Ok(())),
            },
            other => other,
        };
        let status = match result {
            Ok(Ok(())) => {
                self.time = t + h;
                self.dirty = false;
                self.derivatives_fresh = false;
                Status::Ok
            }
            Ok(Err(StepError::Discard(e))) => {
                self.log(
                    Status::Discard,
                    Category::Discard,
                    &format!("{call}: step from t = {t} s discarded: {e}"),
                );
                self.state = State::StepFailed;
                Status::Discard
            }
            Ok(Err(StepError::Error(e))) => self.refuse(call, &format!("step from t = {t} s failed: {e}")),
            Err(p) => self.panicked(call, &*p, &format!("in the model's step from t = {t} s; rolled back")),
        };
        if status != Status::Ok {
            self.values.scatter(&self.computed, &self.undo);
            if let Err(e) = self.model.restore_state(&self.values, true, &saved_state) {
                self.state = State::Error;
                return self.refuse(call, &format!("could not roll back the failed step: {e}"));
            }
        }
        self.last_step = status;
        status
    }

    pub fn status(&self, call: &str, kind: StatusKind) -> Result<Value, Refused> {
        Ok(match kind {
            StatusKind::DoStepStatus => Value::Integer(self.last_step as i32),
            StatusKind::LastSuccessfulTime => Value::Real(self.time),
            StatusKind::Terminated => Value::Boolean(self.state == State::Terminated),
            StatusKind::PendingStatus => {
                return Err(self.refuse(
                    call,
                    "fmi2PendingStatus: no step is ever pending (doStep is synchronous)",
                ))
            }
        })
    }

    // ---- FMU state -----------------------------------------------------------------------------

    /// The instance as a serialized FMU state (see [`state`]).
    pub fn snapshot(&self) -> Vec<u8> {
        state::encode(&Snapshot {
            guid: self.guid.clone(),
            state: self.state,
            dirty: self.dirty,
            time: self.time,
            start_time: self.start_time,
            values: self.values.clone(),
            internal: self.model.save_state(),
        })
    }

    /// Checks serialized bytes against this model's GUID and variable table.
    pub fn check_snapshot(&self, bytes: &[u8]) -> Result<Snapshot, String> {
        state::decode(bytes, &self.guid, self.table())
    }

    /// Restores a snapshot taken by [`Instance::snapshot`] of an instance of the same model. Every
    /// byte is checked before anything changes. The stop time stays this instance's.
    pub fn restore(&mut self, call: &str, bytes: &[u8]) -> Status {
        let decoded = match self.check_snapshot(bytes) {
            Ok(d) => d,
            Err(e) => return self.refuse(call, &format!("rejected FMU state: {e}")),
        };
        let foreign: &[State] = match self.interface {
            Interface::CoSimulation => &[State::EventMode, State::ContinuousTimeMode],
            Interface::ModelExchange => &[State::StepComplete, State::StepFailed, State::StepCanceled],
        };
        if foreign.contains(&decoded.state) {
            return self.refuse(
                call,
                &format!(
                    "rejected FMU state: saved in state {:?}, which an instance of {} never enters",
                    decoded.state,
                    self.interface.name(self.standard)
                ),
            );
        }
        let initialized = !matches!(decoded.state, State::Instantiated | State::InitializationMode);
        let mut model = self.model.clone_box();
        let restored = catch_unwind(AssertUnwindSafe(|| {
            model.restore_state(&decoded.values, initialized, &decoded.internal)
        }));
        match restored {
            Ok(Ok(())) => {}
            Ok(Err(e)) => return self.refuse(call, &format!("rejected FMU state: {e}")),
            Err(p) => return self.panicked(call, &*p, "in the model restoring the FMU state; nothing was changed"),
        }
        self.model = model;
        self.values = decoded.values;
        self.state = decoded.state;
        self.time = decoded.time;
        self.start_time = decoded.start_time;
        self.dirty = decoded.dirty;
        self.derivatives_fresh = false;
        self.init_outcome = None;
        self.last_step = Status::Ok;
        Status::Ok
    }
}

#[cfg(test)]
mod tests {
    //! The instance with a toy model (not a ship): y = u^2, a step counter as internal state, a
    //! panic on u = 13 in a step and on u = 7 when the outputs are computed.
    use super::*;
    use crate::model::{DefaultExperiment, ModelInfo};
    use std::sync::{Arc, Mutex};

    static VARIABLES: &[Variable] = &[Variable::real_input("u", 1.0), Variable::real_output("y")];
    static INFO: ModelInfo = ModelInfo {
        identifier: "toy",
        name: "toy",
        description: "",
        version: "0",
        variables: VARIABLES,
        default_experiment: DefaultExperiment {
            start: 0.0,
            stop: 1.0,
            step: 0.1,
        },
        reference: "",
        documentation: "",
        resources: &[],
        osp_groups: &[],
        direct_feedthrough: true,
        event_indicators: &[],
        arrays: &[],
    };

    thread_local! {
        /// How often a toy was initialised on this test's thread.
        static INITIALIZATIONS: std::cell::Cell<usize> = const { std::cell::Cell::new(0) };
    }

    fn initializations() -> usize {
        INITIALIZATIONS.with(|n| n.get())
    }

    #[derive(Clone)]
    struct Toy {
        steps: f64,
    }

    impl Model for Toy {
        fn info(&self) -> &'static ModelInfo {
            &INFO
        }
        fn initialize(&mut self, v: &mut Values, _time: f64, _log: &mut Log) -> Result<(), String> {
            INITIALIZATIONS.with(|n| n.set(n.get() + 1));
            self.steps = 0.0;
            self.evaluate(v, 0.0)
        }
        fn evaluate(&mut self, v: &mut Values, _time: f64) -> Result<(), String> {
            let u = v.real(0);
            if u == 7.0 {
                panic!("seven is not allowed");
            }
            v.set_real(1, u * u);
            Ok(())
        }
        fn step(&mut self, v: &mut Values, time: f64, _h: f64, _log: &mut Log) -> Result<(), StepError> {
            self.steps += 1.0;
            let u = v.real(0);
            if u == 13.0 {
                panic!("unlucky input {u} at t = {time}");
            }
            v.set_real(1, u * u);
            Ok(())
        }
        fn save_state(&self) -> Vec<f64> {
            vec![self.steps]
        }
        fn restore_state(&mut self, _v: &Values, _initialized: bool, s: &[f64]) -> Result<(), String> {
            self.steps = s[0];
            Ok(())
        }
        fn clone_box(&self) -> Box<dyn Model> {
            Box::new(self.clone())
        }
    }

    fn construct(_: Option<&std::path::Path>) -> Result<Box<dyn Model>, String> {
        Ok(Box::new(Toy { steps: 0.0 }))
    }

    type Messages = Arc<Mutex<Vec<(Status, String, String)>>>;

    /// A toy instance, initialised with the stop time `stop`, and what it logs.
    fn toy(stop: Option<f64>) -> (Instance, Messages) {
        let log: Messages = Arc::default();
        let sink = log.clone();
        let logger: Logger = Box::new(move |s, c, m| sink.lock().unwrap().push((s, c.into(), m.into())));
        let mut inst = Instance::new(
            "toy",
            "{toy}",
            Standard::Fmi2,
            Interface::CoSimulation,
            construct,
            None,
            true,
            logger,
        )
        .map_err(|e| e.1)
        .unwrap();
        assert_eq!(inst.setup_experiment("fmi2SetupExperiment", 0.0, stop), Status::Ok);
        assert_eq!(inst.enter_initialization_mode(), Status::Ok);
        assert_eq!(inst.exit_initialization_mode("fmi2ExitInitializationMode"), Status::Ok);
        (inst, log)
    }

    fn last(log: &Messages) -> String {
        log.lock().unwrap().last().map(|m| m.2.clone()).unwrap_or_default()
    }

    fn set_u(inst: &mut Instance, u: f64) {
        assert_eq!(
            inst.set("fmi2SetReal", VarType::Real, &[0], vec![Value::Real(u)]),
            Status::Ok
        );
    }

    fn y(inst: &mut Instance) -> Result<f64, Status> {
        match inst.get("fmi2GetReal", VarType::Real, &[1])?.as_slice() {
            [Value::Real(y)] => Ok(*y),
            other => panic!("{other:?}"),
        }
    }

    #[test]
    fn an_initialisation_runs_once_for_each_set_of_values() {
        let log: Messages = Arc::default();
        let sink = log.clone();
        let logger: Logger = Box::new(move |s, c, m| sink.lock().unwrap().push((s, c.into(), m.into())));
        let mut inst = Instance::new(
            "toy",
            "{toy}",
            Standard::Fmi2,
            Interface::CoSimulation,
            construct,
            None,
            true,
            logger,
        )
        .map_err(|e| e.1)
        .unwrap();
        assert_eq!(inst.enter_initialization_mode(), Status::Ok);
        let n0 = initializations();
        // A failing initialisation (u = 7 panics) is tried once, then answered from memory.
        set_u(&mut inst, 7.0);
        assert_eq!(y(&mut inst), Err(Status::Error));
        assert!(
            last(&log).starts_with("panic in fmi2GetReal: seven is not allowed"),
            "{}",
            last(&log)
        );
        assert_eq!(y(&mut inst), Err(Status::Error));
        assert_eq!(
            inst.exit_initialization_mode("fmi2ExitInitializationMode"),
            Status::Error
        );
        assert_eq!(initializations(), n0 + 1);
        let text = last(&log);
        assert!(text.starts_with("panic in fmi2GetReal: seven"), "{text}");
        assert!(
            text.ends_with("(at fmi2ExitInitializationMode, with no input or parameter changed since)"),
            "{text}"
        );
        // A changed input tries again; a success is not repeated by fmi2ExitInitializationMode.
        set_u(&mut inst, 3.0);
        assert_eq!(y(&mut inst), Ok(9.0));
        assert_eq!(inst.exit_initialization_mode("fmi2ExitInitializationMode"), Status::Ok);
        assert_eq!(initializations(), n0 + 2);
        assert_eq!(y(&mut inst), Ok(9.0));
    }

    #[test]
    fn a_panic_in_the_model_is_logged_with_its_message_and_rolled_back() {
        let (mut inst, log) = toy(None);
        assert_eq!(inst.do_step("fmi2DoStep", 0.0, 0.5), Status::Ok);
        let before = inst.snapshot();
        set_u(&mut inst, 13.0);
        let after_set = inst.snapshot();
        assert_eq!(inst.do_step("fmi2DoStep", 0.5, 0.5), Status::Error);
        let text = last(&log);
        assert!(
            text.starts_with("panic in fmi2DoStep: unlucky input 13 at t = 0.5"),
            "{text}"
        );
        assert!(text.contains("rolled back"), "{text}");
        assert_eq!(
            inst.snapshot(),
            after_set,
            "time, values and the step counter as before the step"
        );
        assert_ne!(before, after_set);
        assert_eq!(inst.state(), State::StepComplete);
        // A &str payload, from computing the outputs.
        set_u(&mut inst, 7.0);
        assert_eq!(y(&mut inst), Err(Status::Error));
        assert_eq!(
            last(&log),
            "panic in fmi2GetReal: seven is not allowed; in the model computing the outputs; nothing was changed"
        );
        set_u(&mut inst, 2.0);
        assert_eq!(y(&mut inst), Ok(4.0));
        assert_eq!(inst.do_step("fmi2DoStep", 0.5, 0.5), Status::Ok);
    }

    #[test]
    fn panic_text_reads_str_and_string_payloads() {
        let p = catch_unwind(|| panic!("plain")).unwrap_err();
        assert_eq!(panic_text(&*p), "plain");
        let p = catch_unwind(|| panic!("formatted {}", 42)).unwrap_err();
        assert_eq!(panic_text(&*p), "formatted 42");
        let p = catch_unwind(|| std::panic::panic_any(3_u8)).unwrap_err();
        assert!(panic_text(&*p).contains("not a string"));
    }

    #[test]
    fn non_finite_outputs_are_refused_and_steps_discarded() {
        let (mut inst, log) = toy(None);
        assert_eq!(inst.do_step("fmi2DoStep", 0.0, 0.1), Status::Ok);
        set_u(&mut inst, 1e300); // y = 1e600 = inf
        assert_eq!(y(&mut inst), Err(Status::Error));
        let text = last(&log);
        assert!(
            text.contains("fmi2GetReal") && text.contains("y (value reference 1)") && text.contains("inf"),
            "{text}"
        );
        assert_eq!(inst.state(), State::StepComplete);
        let start = inst.snapshot();
        assert_eq!(inst.do_step("fmi2DoStep", 0.1, 0.1), Status::Discard);
        let (status, category, text) = log.lock().unwrap().last().cloned().unwrap();
        assert_eq!((status, category.as_str()), (Status::Discard, "logStatusDiscard"));
        assert!(
            text.contains("y (value reference 1)") && text.contains("rolled back to t = 0.1 s"),
            "{text}"
        );
        assert_eq!(inst.state(), State::StepFailed);
        assert!((inst.time() - 0.1).abs() < 1e-15);
        // Rolled back: as at the start of the step, apart from the FMI state.
        let mut undone = state::decode(&inst.snapshot(), "{toy}", VARIABLES).unwrap();
        undone.state = State::StepComplete;
        assert_eq!(undone, state::decode(&start, "{toy}", VARIABLES).unwrap());
        // NaN too: u = NaN cannot be set, but an initialisation that makes one is refused.
        let (mut fresh, _) = toy(None);
        assert_eq!(fresh.reset("fmi2Reset"), Status::Ok);
        assert_eq!(fresh.enter_initialization_mode(), Status::Ok);
        set_u(&mut fresh, -1e200);
        assert_eq!(
            fresh.exit_initialization_mode("fmi2ExitInitializationMode"),
            Status::Error
        );
        assert_eq!(fresh.state(), State::InitializationMode);
        set_u(&mut fresh, 3.0);
        assert_eq!(fresh.exit_initialization_mode("fmi2ExitInitializationMode"), Status::Ok);
        assert_eq!(y(&mut fresh), Ok(9.0));
    }

    #[test]
    fn the_stop_time_limits_steps_up_to_roundoff() {
        let (mut inst, log) = toy(Some(1.0));
        let mut t = 0.0;
        for _ in 0..10 {
            assert_eq!(inst.do_step("fmi2DoStep", t, 0.1), Status::Ok, "{}", last(&log));
            t += 0.1; // 0.9999999999999999 after ten
        }
        assert_eq!(inst.do_step("fmi2DoStep", t, 1e-8), Status::Error);
        assert!(last(&log).contains("after the stop time 1 s"), "{}", last(&log));
        assert_eq!(inst.time(), t);
        // Within 1e-9 relative: accepted (a host's summed steps).
        let (mut inst, _) = toy(Some(1000.0));
        assert_eq!(inst.do_step("fmi2DoStep", 0.0, 1000.0 + 5e-7), Status::Ok);
        let (mut inst, _) = toy(Some(1000.0));
        assert_eq!(inst.do_step("fmi2DoStep", 0.0, 1000.0 + 2e-6), Status::Error);
        // An undefined stop time does not limit.
        let (mut inst, _) = toy(None);
        assert_eq!(inst.do_step("fmi2DoStep", 0.0, 1e9), Status::Ok);
    }
}
