//! What the in-process examples (`examples/integrators.rs`, `flying_yacht_integrators.rs`,
//! `flying_yacht_isolate.rs`) share: a model from the registry started with parameters set by
//! name, value references by name, and the thread's CPU time.

use marine_fmus::model::{Log, Model};
use marine_fmus::registry;
use marine_fmus::variables::{Value, Values};

/// CPU time of this thread (s): steadier than wall time on a shared machine.
pub fn cpu_seconds() -> f64 {
    let mut ts = libc::timespec { tv_sec: 0, tv_nsec: 0 };
    // SAFETY: `ts` is a valid, writable timespec; the clock id is a constant the call accepts.
    #[allow(unsafe_code)]
    unsafe {
        libc::clock_gettime(libc::CLOCK_THREAD_CPUTIME_ID, &mut ts);
    }
    ts.tv_sec as f64 + ts.tv_nsec as f64 * 1e-9
}

/// The value reference of variable `name` of model `id`; panics if there is none.
pub fn vr(id: &str, name: &str) -> u32 {
    let info = registry::by_identifier(id).unwrap().info;
    info.variables
        .iter()
        .position(|v| v.name == name)
        .unwrap_or_else(|| panic!("no {name} in {id}")) as u32
}

/// Model `id` constructed without resources and initialised at t = 0 after `setup` has set its
/// values (starting from the variable table's start values).
pub fn start_with(id: &str, setup: impl FnOnce(&mut Values)) -> (Box<dyn Model>, Values) {
    let entry = registry::by_identifier(id).unwrap();
    let mut model = (entry.construct)(None).unwrap();
    let mut v = Values::from_table(entry.info.variables);
    setup(&mut v);
    model.initialize(&mut v, 0.0, &mut Log::default()).unwrap();
    (model, v)
}

/// [`start_with`] the given values set by name.
pub fn start(id: &str, params: &[(&str, Value)]) -> (Box<dyn Model>, Values) {
    start_with(id, |v| {
        for (name, value) in params {
            *v.get_mut(vr(id, name)).unwrap() = value.clone();
        }
    })
}
