//! What the FMI 2.0 and FMI 3.0 front ends share, below both: the safe [`instance::Instance`] (the
//! checks of every call, the bookkeeping between host and model, model exchange on it), the
//! states and the shape of a table of calls ([`machine`]), the serialized FMU state ([`state`]),
//! URI handling ([`uri`]), and in [`ffi`] the one trampoline every C entry point of either
//! standard goes through, with the pointer checks and the FMU-state bodies both standards call.
//! `ffi` and the two standards' `exports` are the only unsafe code in the crate. Nothing here knows
//! what a ship is; the models know nothing of this module.

#[allow(unsafe_code)] // the trampoline and the pointer checks; see ffi.rs
pub(crate) mod ffi;
pub mod instance;
pub mod machine;
pub mod state;
pub mod uri;

/// The standard a C entry point belongs to: it names the calls, states and statuses in messages.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum Standard {
    Fmi2,
    Fmi3,
}

impl Standard {
    /// "fmi2" or "fmi3", the prefix of every C name.
    pub fn prefix(self) -> &'static str {
        match self {
            Standard::Fmi2 => "fmi2",
            Standard::Fmi3 => "fmi3",
        }
    }
}

/// fmi2Status and fmi3Status (the same values).
#[derive(Clone, Copy, Debug, PartialEq, Eq, PartialOrd, Ord)]
pub enum Status {
    Ok = 0,
    Warning = 1,
    Discard = 2,
    Error = 3,
    Fatal = 4,
}

impl Status {
    /// The C name, as `logCalls` reports a call's result.
    pub fn name(self, standard: Standard) -> String {
        let word = match self {
            Status::Ok => "OK",
            Status::Warning => "Warning",
            Status::Discard => "Discard",
            Status::Error => "Error",
            Status::Fatal => "Fatal",
        };
        format!("{}{word}", standard.prefix())
    }
}

/// The log categories every FMU declares in its modelDescription; fmi2SetDebugLogging and
/// fmi3SetDebugLogging switch them by these names. Errors and fatal errors are always reported.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum Category {
    Events = 0,
    Warning = 1,
    Discard = 2,
    Error = 3,
    Fatal = 4,
    Calls = 5,
}

impl Category {
    pub const ALL: [Category; 6] = [
        Category::Events,
        Category::Warning,
        Category::Discard,
        Category::Error,
        Category::Fatal,
        Category::Calls,
    ];

    pub fn name(self) -> &'static str {
        match self {
            Category::Events => "logEvents",
            Category::Warning => "logStatusWarning",
            Category::Discard => "logStatusDiscard",
            Category::Error => "logStatusError",
            Category::Fatal => "logStatusFatal",
            Category::Calls => "logCalls",
        }
    }

    pub fn description(self) -> &'static str {
        match self {
            Category::Events => "what the model reports as it runs (initialisation results, surfacing, stall)",
            Category::Warning => "messages with status Warning",
            Category::Discard => "messages with status Discard (a step that could not be computed)",
            Category::Error => {
                "messages with status Error (always reported): the call, the variable, what was expected"
            }
            Category::Fatal => "messages with status Fatal (always reported)",
            Category::Calls => "every function call, with its arguments and results",
        }
    }
}
