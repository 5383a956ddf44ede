//! `fmu_host DIR`: runs the FMU unpacked in DIR as a host on this platform would, through the
//! standard its modelDescription.xml names (FMI 2.0 or 3.0), and prints what it saw, one fact a line:
//!
//! - loads `binaries/<platform>/<id>.<dll|so>` (LoadLibraryW / dlopen), the platform in the
//!   standard's names (FMI 2.0 `win64`, `linux64`; FMI 3.0 `x86_64-windows`, `x86_64-linux`,
//!   `aarch64-linux`), and looks up every function of the standard (GetProcAddress / dlsym): 34
//!   fmi2 (common and co-simulation), 75 fmi3;
//! - refusals: instantiation with a wrong GUID / instantiation token, a resource location naming
//!   no folder, a NaN input; and (FMI 2.0) how a resource location that is not a `file:` URI is
//!   answered;
//! - the run: instantiate (co-simulation) with the archive's token and its resources
//!   (FMI 2.0 `file:///<DIR>/resources`, on Windows `file:///C:/...`; FMI 3.0 the path
//!   `<DIR>/resources/`), set the first Real parameter and the first Real input a little off
//!   their start values, initialise, step through the default experiment, get every output at
//!   eleven times (`out` lines, shortest round-trip decimals). An FMI 3.0 array is read in one
//!   call and printed element by element under its elements' FMI 2.0 names, and the parameter and
//!   input chosen are the FMI 2.0 run's even where they are an array's element, so that the two
//!   standards print comparable lines. Every FMI 3.0 step must answer lastSuccessfulTime = its
//!   end, earlyReturn, eventHandlingNeeded and terminateSimulation false;
//! - the FMU state at half time: get, serialize, deserialize, set, and the second half once more,
//!   which must end bit-identical; terminate, free.
//!
//! Lines starting with `FAIL` say what went wrong; the exit code is 1 if there is any.
//! tests/python/test_windows_host.py runs the Windows build under wine, the aarch64 build under
//! qemu-aarch64 and the Linux build natively, on both archives of each model, and compares them.

mod ffi;
mod ffi3;
mod host;
mod md;

use ffi::Message;
use host::{ok, Instance};
use md::{ModelDescription, Standard, Type, Variable};
use std::path::{Path, PathBuf};
use std::process::ExitCode;

const ERROR: i32 = 3;

fn main() -> ExitCode {
    let Some(dir) = std::env::args_os().nth(1).map(PathBuf::from) else {
        eprintln!("usage: fmu_host UNPACKED_FMU_DIR");
        return ExitCode::from(2);
    };
    let mut failures = 0;
    let mut report = |line: String| {
        if line.starts_with("FAIL") {
            failures += 1;
        }
        println!("{line}");
    };
    if let Err(e) = run(&dir, &mut report) {
        report(format!("FAIL {e}"));
    }
    if failures == 0 {
        ExitCode::SUCCESS
    } else {
        ExitCode::FAILURE
    }
}

/// A value a little off `start` and inside [min, max].
fn nudge(start: f64, min: Option<f64>, max: Option<f64>) -> f64 {
    let inside = |v: f64| min.is_none_or(|m| v >= m) && max.is_none_or(|m| v <= m);
    let candidates = if start != 0.0 {
        [start * 1.01, start * 0.99]
    } else {
        [0.01, -0.01]
    };
    candidates.into_iter().find(|v| inside(*v)).unwrap_or(start)
}

/// The first value of a Real variable: a scalar, or an FMI 3.0 array's first element (where the
/// FMI 2.0 order of the values has it), with the start values of all of the variable's elements
/// (an array is set whole).
struct RealValue<'a> {
    variable: &'a Variable,
    starts: Vec<f64>,
}

impl RealValue<'_> {
    fn name(&self) -> &str {
        self.variable.value_names()[0]
    }

    fn start(&self) -> f64 {
        self.starts[0]
    }

    /// Its variable's values at their starts, this one replaced by `x`.
    fn with(&self, x: f64) -> Vec<f64> {
        let mut values = self.starts.clone();
        values[0] = x;
        values
    }
}

/// The first Real value of `causality` with a numeric start, in the FMI 2.0 order of the values.
fn first_real<'a>(md: &'a ModelDescription, causality: &str) -> Option<RealValue<'a>> {
    md.variables
        .iter()
        .filter(|v| v.ty == Type::Real && v.causality == causality && v.variability != "constant")
        .find_map(|v| v.numeric_starts().map(|starts| RealValue { variable: v, starts }))
}

fn first_error(messages: &[Message]) -> Option<String> {
    messages.iter().find(|(s, _, _)| *s >= ERROR).map(|(_, _, m)| m.clone())
}

/// `result`, or its error with what the FMU logged.
fn logged<T>(inst: &dyn Instance, result: Result<T, String>) -> Result<T, String> {
    result.map_err(|e| format!("{e}: {:?}", inst.take_messages()))
}

/// The outputs of `md`, read by type, formatted `name value`; an array's values one by one under
/// its elements' names.
fn outputs(inst: &dyn Instance, md: &ModelDescription) -> Result<Vec<(String, String)>, String> {
    let mut out = Vec::new();
    for v in md.variables.iter().filter(|v| v.causality == "output") {
        let ((call, status), values) = inst.get(&v.ty, v.vr, v.len())?;
        if status != 0 {
            return Err(format!("{call} of {} returned {status}", v.name));
        }
        for (name, text) in v.value_names().into_iter().zip(values.texts()) {
            out.push((name.to_string(), text));
        }
    }
    Ok(out)
}

fn run(dir: &Path, report: &mut dyn FnMut(String)) -> Result<(), String> {
    let dir = std::path::absolute(dir).map_err(|e| format!("{}: {e}", dir.display()))?;
    let xml_path = dir.join("modelDescription.xml");
    let xml = std::fs::read_to_string(&xml_path).map_err(|e| format!("{}: {e}", xml_path.display()))?;
    let md = md::parse(&xml).map_err(|e| format!("modelDescription.xml: {e}"))?;
    let standard = md.standard;
    let (folder, ext) = host::platform(standard)
        .ok_or("FMI 2.0 names no platform for this processor: run the model's FMI 3.0 archive")?;
    let binary = dir
        .join("binaries")
        .join(folder)
        .join(format!("{}.{ext}", md.identifier));
    let fmi = host::load(standard, &binary)?;
    report(format!("platform {folder}"));
    for line in fmi.describe(&md.identifier) {
        report(line);
    }
    let resources = host::resource_location(standard, &dir.join("resources"));
    report(format!("resources {resources}"));

    // Refusals, each with a message.
    let wrong_token = host::token_check(standard);
    match fmi.instantiate(wrong_token, "{00000000-0000-0000-0000-000000000000}", &resources) {
        Ok(_) => report(format!("FAIL check {wrong_token}: instantiated")),
        Err(m) => match first_error(&m) {
            Some(msg) => report(format!("check {wrong_token} refused: {msg}")),
            None => report(format!(
                "FAIL check {wrong_token}: null without an error message: {m:?}"
            )),
        },
    }
    match fmi.instantiate("missing_resources", &md.token, &host::missing_resources(standard)) {
        Err(m) => match first_error(&m) {
            Some(msg) => report(format!("check missing_resources refused at instantiation: {msg}")),
            None => report(format!(
                "FAIL check missing_resources: null without an error message: {m:?}"
            )),
        },
        Ok(inst) => {
            let (_, s) = inst.initialize(md.start, md.stop);
            let m = inst.take_messages();
            match (s >= ERROR, first_error(&m)) {
                (true, Some(msg)) => report(format!("check missing_resources refused at initialisation: {msg}")),
                (true, None) => report(format!("FAIL check missing_resources: error without a message: {m:?}")),
                (false, _) => report("check missing_resources accepted: reads no resource at its start values".into()),
            }
        }
    }

    // FMI 2.0: not a file: URI at all, reported as the FMU answers it (a warning, no resources).
    // FMI 3.0 passes a path, so there is no URI to get wrong.
    if standard == Standard::Fmi2 {
        match fmi.instantiate("not_a_file_uri", &md.token, "http://example.invalid/resources") {
            Err(m) => match first_error(&m) {
                Some(msg) => report(format!("check not_a_file_uri refused at instantiation: {msg}")),
                None => report(format!(
                    "FAIL check not_a_file_uri: null without an error message: {m:?}"
                )),
            },
            Ok(inst) => match inst.take_messages().first() {
                Some((status, _, msg)) => report(format!("check not_a_file_uri accepted with status {status}: {msg}")),
                None => report("FAIL check not_a_file_uri: accepted without a word".into()),
            },
        }
    }

    let instance = fmi
        .instantiate(&format!("{}_host", md.identifier), &md.token, &resources)
        .map_err(|m| format!("instantiation with the archive's token and {resources} failed: {m:?}"))?;
    let inst = &*instance;
    let input = first_real(&md, "input");
    if let Some(value) = &input {
        let (call, s) = inst.set_real(value.variable.vr, &value.with(f64::NAN));
        let m = inst.take_messages();
        match (s, first_error(&m)) {
            (ERROR, Some(msg)) => report(format!("check nan_input refused: {msg}")),
            _ => report(format!(
                "FAIL check nan_input: {call}({}, NaN) returned {s}: {m:?}",
                value.name()
            )),
        }
    } else {
        report("check nan_input: no Real input".into());
    }
    for (what, chosen) in [("parameter", first_real(&md, "parameter")), ("input", input)] {
        if let Some(value) = chosen {
            let v = value.variable;
            let x = nudge(value.start(), v.min, v.max);
            let (call, s) = inst.set_real(v.vr, &value.with(x));
            logged(inst, ok((call, s)).map_err(|e| format!("{e} for {}", value.name())))?;
            report(format!("set {what} {} {x:?}", value.name()));
        }
    }
    logged(inst, ok(inst.initialize(md.start, md.stop)))?;

    let h = md.step;
    let n = ((md.stop - md.start) / h).round() as usize;
    let every = (n / 10).max(1);
    let half = n / 2;
    let mut t = md.start;
    let print = |t: f64, report: &mut dyn FnMut(String)| -> Result<(), String> {
        for (name, value) in outputs(inst, &md)? {
            report(format!("out {t:?} {name} {value}"));
        }
        Ok(())
    };
    print(t, report)?;
    let mut saved = None;
    for k in 0..n {
        if k == half {
            let bytes = logged(inst, inst.save())?;
            report(format!("state at {t:?}: {} bytes", bytes.len()));
            saved = Some((t, bytes));
        }
        logged(
            inst,
            inst.do_step(t, h).map_err(|e| format!("{e} (step from t = {t:?})")),
        )?;
        t += h;
        if (k + 1) % every == 0 || k + 1 == n {
            print(t, report)?;
        }
    }
    report(format!("check steps {n} answered {}", inst.step_contract()));
    let end = outputs(inst, &md)?;

    // Back to half time from the serialized bytes; the second half again must end the same.
    let (mut t, bytes) = saved.ok_or("no state saved (fewer than two steps)")?;
    logged(inst, inst.restore(&bytes))?;
    for _ in half..n {
        let step = inst.do_step(t, h);
        logged(inst, step.map_err(|e| format!("{e} (step from t = {t:?}, restored)")))?;
        t += h;
    }
    if outputs(inst, &md)? == end {
        report("state restored: the second half ends bit-identical".into());
    } else {
        report("FAIL state restored: the second half ends differently".into());
    }
    logged(inst, ok(inst.terminate()))?;
    drop(instance);
    report("freed".into());
    Ok(())
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn a_nudge_stays_in_range_and_moves() {
        assert_eq!(nudge(10.0, Some(0.01), None), 10.1);
        assert_eq!(nudge(1.0, None, Some(1.0)), 0.99);
        assert_eq!(nudge(0.0, None, None), 0.01);
        assert_eq!(nudge(0.0, Some(0.0), Some(0.0)), 0.0);
    }
}
