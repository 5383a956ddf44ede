//! What the run needs of an FMU in either standard: a loaded library and its co-simulation
//! instances, behind two small traits, so that src/main.rs holds the run once. Each method returns
//! the FMU's status with the name of the C function that gave it; the differences between the
//! standards (platform folders, the resource location's form, the calls' names and arguments)
//! live here, the unsafe code in src/ffi.rs and src/ffi3.rs.

use crate::ffi::{self, Fmi2, Message};
use crate::ffi3::{self, Fmi3, StepOutcome};
use crate::md::{Standard, Type};
use std::path::Path;

/// A call's name and the status it returned.
pub type Called = (&'static str, i32);

/// Err("fmiXCall returned s") unless `s` is OK.
pub fn ok((call, status): Called) -> Result<(), String> {
    if status == 0 {
        Ok(())
    } else {
        Err(format!("{call} returned {status}"))
    }
}

/// Values of one variable, by the type read.
#[derive(Debug, Clone, PartialEq)]
pub enum Values {
    Real(Vec<f64>),
    Integer(Vec<i32>),
    Boolean(Vec<bool>),
    String(Vec<String>),
}

impl Values {
    /// Each value as the host prints it: shortest round-trip decimals, strings quoted.
    pub fn texts(&self) -> Vec<String> {
        match self {
            Values::Real(x) => x.iter().map(|v| format!("{v:?}")).collect(),
            Values::Integer(x) => x.iter().map(i32::to_string).collect(),
            Values::Boolean(x) => x.iter().map(bool::to_string).collect(),
            Values::String(x) => x.iter().map(|v| format!("{v:?}")).collect(),
        }
    }
}

/// A loaded FMU binary.
pub trait Library {
    /// The lines that describe the library of model `identifier`: the functions found, the
    /// version it reports.
    fn describe(&self, identifier: &str) -> Vec<String>;
    /// A co-simulation instance; Err holds what the FMU logged when it refused.
    fn instantiate<'a>(
        &'a self,
        name: &str,
        token: &str,
        resources: &str,
    ) -> Result<Box<dyn Instance + 'a>, Vec<Message>>;
}

/// A live co-simulation instance, freed on drop.
pub trait Instance {
    /// What the FMU logged since the last call.
    fn take_messages(&self) -> Vec<Message>;
    /// Into and out of initialisation mode for an experiment from `start` to `stop`; the first
    /// call that does not return OK, or the last call.
    fn initialize(&self, start: f64, stop: f64) -> Called;
    /// Sets one Real variable: `values` are its elements (one for a scalar).
    fn set_real(&self, vr: u32, values: &[f64]) -> Called;
    /// Gets one variable of `n` values.
    fn get(&self, ty: &Type, vr: u32, n: usize) -> Result<(Called, Values), String>;
    /// One communication step from `t` of size `h`; Err if it is not OK, or (FMI 3.0) not answered
    /// as a completed step.
    fn do_step(&self, t: f64, h: f64) -> Result<(), String>;
    /// What every successful step was checked to answer besides OK.
    fn step_contract(&self) -> &'static str;
    /// The FMU state now: get, serialize, free.
    fn save(&self) -> Result<Vec<u8>, String>;
    /// Back to a serialized state: deserialize, set, free.
    fn restore(&self, bytes: &[u8]) -> Result<(), String>;
    fn terminate(&self) -> Called;
}

/// The platform folder and library extension of this build, in `standard`'s names; None for FMI
/// 2.0 on aarch64, which FMI 2.0 names no platform for.
pub fn platform(standard: Standard) -> Option<(&'static str, &'static str)> {
    let windows = cfg!(windows);
    let aarch64 = cfg!(target_arch = "aarch64");
    let ext = if windows { "dll" } else { "so" };
    let folder = match (standard, windows, aarch64) {
        (Standard::Fmi2, true, false) => "win64",
        (Standard::Fmi2, false, false) => "linux64",
        (Standard::Fmi2, _, true) => return None,
        (Standard::Fmi3, true, false) => "x86_64-windows",
        (Standard::Fmi3, false, false) => "x86_64-linux",
        (Standard::Fmi3, false, true) => "aarch64-linux",
        (Standard::Fmi3, true, true) => "aarch64-windows",
    };
    Some((folder, ext))
}

/// The name of the instantiation token in the check line: FMI 2.0's GUID, FMI 3.0's token.
pub fn token_check(standard: Standard) -> &'static str {
    match standard {
        Standard::Fmi2 => "wrong_guid",
        Standard::Fmi3 => "wrong_token",
    }
}

/// How `standard` names the resources folder `dir`: FMI 2.0 a `file:` URI (`file:///C:/a%20b` on
/// Windows, `file:///a%20b` elsewhere), FMI 3.0 the path itself with a trailing separator.
pub fn resource_location(standard: Standard, dir: &Path) -> String {
    match standard {
        Standard::Fmi2 => file_uri(dir),
        Standard::Fmi3 => format!("{}{}", dir.display(), std::path::MAIN_SEPARATOR),
    }
}

/// `file:` URI of an absolute path: `file:///C:/a%20b` on Windows, `file:///a%20b` elsewhere.
pub fn file_uri(path: &Path) -> String {
    let text = path.to_string_lossy().replace('\\', "/");
    let mut uri = String::from(if text.starts_with('/') { "file://" } else { "file:///" });
    for b in text.bytes() {
        if b.is_ascii_alphanumeric() || b"/:-._~".contains(&b) {
            uri.push(b as char);
        } else {
            uri += &format!("%{b:02X}");
        }
    }
    uri
}

/// A resource location that names no folder, on either file system, in `standard`'s form.
pub fn missing_resources(standard: Standard) -> String {
    let root = if cfg!(windows) { r"C:\" } else { "/" };
    resource_location(standard, &Path::new(root).join("no-such-folder").join("resources"))
}

/// Loads `binary` as an FMU of `standard`, with every function of the standard.
pub fn load(standard: Standard, binary: &Path) -> Result<Box<dyn Library>, String> {
    Ok(match standard {
        Standard::Fmi2 => Box::new(Fmi2::load(binary)?),
        Standard::Fmi3 => Box::new(Fmi3::load(binary)?),
    })
}

impl Library for Fmi2 {
    fn describe(&self, identifier: &str) -> Vec<String> {
        vec![
            format!(
                "loaded {identifier} with all {} fmi2 functions",
                ffi::ALL_FUNCTIONS.len()
            ),
            format!("version {}", self.version()),
            format!("types_platform {}", self.types_platform()),
        ]
    }

    fn instantiate<'a>(
        &'a self,
        name: &str,
        token: &str,
        resources: &str,
    ) -> Result<Box<dyn Instance + 'a>, Vec<Message>> {
        Ok(Box::new(Fmi2::instantiate(self, name, token, resources)?))
    }
}

impl Instance for ffi::Instance<'_> {
    fn take_messages(&self) -> Vec<Message> {
        ffi::Instance::take_messages(self)
    }

    fn initialize(&self, start: f64, stop: f64) -> Called {
        let s = self.setup_experiment(start, stop);
        if s != 0 {
            return ("fmi2SetupExperiment", s);
        }
        let s = self.enter_initialization_mode();
        if s != 0 {
            return ("fmi2EnterInitializationMode", s);
        }
        ("fmi2ExitInitializationMode", self.exit_initialization_mode())
    }

    fn set_real(&self, vr: u32, values: &[f64]) -> Called {
        assert_eq!(values.len(), 1, "FMI 2.0 has no arrays");
        ("fmi2SetReal", ffi::Instance::set_real(self, &[vr], values))
    }

    fn get(&self, ty: &Type, vr: u32, n: usize) -> Result<(Called, Values), String> {
        assert_eq!(n, 1, "FMI 2.0 has no arrays");
        let vr = [vr];
        Ok(match ty {
            Type::Real => {
                let (s, x) = self.get_real(&vr);
                (("fmi2GetReal", s), Values::Real(x))
            }
            Type::Integer => {
                let (s, x) = self.get_integer(&vr);
                (("fmi2GetInteger", s), Values::Integer(x))
            }
            Type::Boolean => {
                let (s, x) = self.get_boolean(&vr);
                (("fmi2GetBoolean", s), Values::Boolean(x))
            }
            Type::String => {
                let (s, x) = self.get_string(&vr);
                (("fmi2GetString", s), Values::String(x))
            }
            Type::Other(t) => return Err(format!("the host reads no FMI 2.0 {t}")),
        })
    }

    fn do_step(&self, t: f64, h: f64) -> Result<(), String> {
        ok(("fmi2DoStep", ffi::Instance::do_step(self, t, h)))
    }

    fn step_contract(&self) -> &'static str {
        "fmi2OK"
    }

    fn save(&self) -> Result<Vec<u8>, String> {
        let (s, state) = self.get_state();
        ok(("fmi2GetFMUstate", s))?;
        let (s, bytes) = self.serialize(&state);
        ok(("fmi2SerializeFMUstate", s))?;
        ok(("fmi2FreeFMUstate", self.free_state(state)))?;
        Ok(bytes)
    }

    fn restore(&self, bytes: &[u8]) -> Result<(), String> {
        let (s, state) = self.deserialize(bytes);
        ok(("fmi2DeSerializeFMUstate", s))?;
        ok(("fmi2SetFMUstate", self.set_state(&state)))?;
        ok(("fmi2FreeFMUstate", self.free_state(state)))
    }

    fn terminate(&self) -> Called {
        ("fmi2Terminate", ffi::Instance::terminate(self))
    }
}

impl Library for Fmi3 {
    fn describe(&self, identifier: &str) -> Vec<String> {
        vec![
            format!(
                "loaded {identifier} with all {} fmi3 functions",
                ffi3::ALL_FUNCTIONS.len()
            ),
            format!("version {}", self.version()),
        ]
    }

    fn instantiate<'a>(
        &'a self,
        name: &str,
        token: &str,
        resources: &str,
    ) -> Result<Box<dyn Instance + 'a>, Vec<Message>> {
        Ok(Box::new(Fmi3::instantiate(self, name, token, resources)?))
    }
}

/// Err unless fmi3DoStep from `t` of size `h` answered as a completed step: lastSuccessfulTime the
/// step's end (`t + h` to the bit, the time the next step starts from), no early return, no event
/// to handle, no request to terminate.
pub fn completed_step(t: f64, h: f64, outcome: &StepOutcome) -> Result<(), String> {
    let end = t + h;
    let mut wrong = Vec::new();
    if outcome.last_successful_time.to_bits() != end.to_bits() {
        wrong.push(format!(
            "lastSuccessfulTime = {:?}, not the step's end {end:?}",
            outcome.last_successful_time
        ));
    }
    for (flag, set) in [
        ("earlyReturn", outcome.early_return),
        ("eventHandlingNeeded", outcome.event_handling_needed),
        ("terminateSimulation", outcome.terminate_simulation),
    ] {
        if set {
            wrong.push(format!("{flag} = true"));
        }
    }
    if wrong.is_empty() {
        Ok(())
    } else {
        Err(format!("fmi3DoStep at t = {t:?}, h = {h:?}: {}", wrong.join(", ")))
    }
}

impl Instance for ffi3::Instance<'_> {
    fn take_messages(&self) -> Vec<Message> {
        ffi3::Instance::take_messages(self)
    }

    fn initialize(&self, start: f64, stop: f64) -> Called {
        let s = self.enter_initialization_mode(start, stop);
        if s != 0 {
            return ("fmi3EnterInitializationMode", s);
        }
        ("fmi3ExitInitializationMode", self.exit_initialization_mode())
    }

    fn set_real(&self, vr: u32, values: &[f64]) -> Called {
        ("fmi3SetFloat64", self.set_float64(vr, values))
    }

    fn get(&self, ty: &Type, vr: u32, n: usize) -> Result<(Called, Values), String> {
        Ok(match ty {
            Type::Real => {
                let (s, x) = self.get_float64(vr, n);
                (("fmi3GetFloat64", s), Values::Real(x))
            }
            Type::Integer => {
                let (s, x) = self.get_int32(vr, n);
                (("fmi3GetInt32", s), Values::Integer(x))
            }
            Type::Boolean => {
                let (s, x) = self.get_boolean(vr, n);
                (("fmi3GetBoolean", s), Values::Boolean(x))
            }
            Type::String => {
                let (s, x) = self.get_string(vr, n);
                (("fmi3GetString", s), Values::String(x))
            }
            Type::Other(t) => return Err(format!("the host reads no FMI 3.0 {t}")),
        })
    }

    fn do_step(&self, t: f64, h: f64) -> Result<(), String> {
        let (s, outcome) = ffi3::Instance::do_step(self, t, h);
        ok(("fmi3DoStep", s))?;
        completed_step(t, h, &outcome)
    }

    fn step_contract(&self) -> &'static str {
        "fmi3OK, lastSuccessfulTime the step's end, earlyReturn, eventHandlingNeeded and terminateSimulation false"
    }

    fn save(&self) -> Result<Vec<u8>, String> {
        let (s, state) = self.get_state();
        ok(("fmi3GetFMUState", s))?;
        let (s, bytes) = self.serialize(&state);
        ok(("fmi3SerializeFMUState", s))?;
        ok(("fmi3FreeFMUState", self.free_state(state)))?;
        Ok(bytes)
    }

    fn restore(&self, bytes: &[u8]) -> Result<(), String> {
        let (s, state) = self.deserialize(bytes);
        ok(("fmi3DeserializeFMUState", s))?;
        ok(("fmi3SetFMUState", self.set_state(&state)))?;
        ok(("fmi3FreeFMUState", self.free_state(state)))
    }

    fn terminate(&self) -> Called {
        ("fmi3Terminate", ffi3::Instance::terminate(self))
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn file_uris_of_both_file_systems() {
        assert_eq!(file_uri(Path::new("/tmp/a b/é")), "file:///tmp/a%20b/%C3%A9");
        assert_eq!(file_uri(Path::new(r"C:\fmu host\ocean")), "file:///C:/fmu%20host/ocean");
    }

    #[test]
    fn fmi3_names_resources_by_a_path_with_a_trailing_separator() {
        let sep = std::path::MAIN_SEPARATOR;
        let dir = Path::new("fmu host").join("resources");
        assert_eq!(
            resource_location(Standard::Fmi3, &dir),
            format!("fmu host{sep}resources{sep}")
        );
        assert!(missing_resources(Standard::Fmi3).ends_with(&format!("no-such-folder{sep}resources{sep}")));
        assert!(missing_resources(Standard::Fmi2).starts_with("file:///"));
    }

    #[test]
    fn a_step_is_complete_only_at_its_end_without_flags() {
        let done = StepOutcome {
            event_handling_needed: false,
            terminate_simulation: false,
            early_return: false,
            last_successful_time: 0.1 + 0.2,
        };
        assert_eq!(completed_step(0.1, 0.2, &done), Ok(()));
        let short = StepOutcome {
            last_successful_time: f64::from_bits((0.1f64 + 0.2).to_bits() - 1),
            ..done
        };
        assert!(completed_step(0.1, 0.2, &short)
            .unwrap_err()
            .contains("lastSuccessfulTime"));
        let nan = StepOutcome {
            last_successful_time: f64::NAN,
            ..done
        };
        assert!(completed_step(0.1, 0.2, &nan).is_err());
        let early = StepOutcome {
            early_return: true,
            ..done
        };
        assert!(completed_step(0.1, 0.2, &early)
            .unwrap_err()
            .contains("earlyReturn = true"));
        let event = StepOutcome {
            event_handling_needed: true,
            ..done
        };
        assert!(completed_step(0.1, 0.2, &event).is_err());
    }
}
