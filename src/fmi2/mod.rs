//! The FMI 2.0 front end (common, co-simulation and model-exchange functions): its C types and
//! exports in `exports` (unsafe, thin: arguments converted, then the shared trampoline and safe
//! instance of [`crate::fmi`]), and its table of calls in `calls`.

pub mod calls;
#[allow(unsafe_code)] // the C entry points
pub mod exports;

pub use crate::fmi::{uri, Category, Status};
