//! The FMI 3.0 front end (common, co-simulation and model-exchange functions): its C types and
//! exports in `exports` (unsafe, thin: arguments converted, then the shared trampoline and safe
//! instance of [`crate::fmi`], the same ones FMI 2.0 uses), and its table of calls in `calls`.
//! Scheduled execution, clocks and structural parameters are not provided: their functions are
//! exported and refuse with the reason.

pub mod calls;
#[allow(unsafe_code)] // the C entry points
pub mod exports;
