//! The FMI 2.0 C interface (`fmi2Functions.h`): the only `unsafe` code of the workspace outside
//! the audited AVX2 block. Every function
//!
//! - checks its component against the registry of live instances, so that a null, a freed or a
//!   made-up component is answered with `fmi2Error`, never dereferenced;
//! - checks every pointer it reads or writes for null, and the counts that size them;
//! - runs the instance's safe Rust inside `catch_unwind`, so that no panic crosses into C;
//! - logs why it failed through the importer's logger.
//!
//! What cannot be checked is the C contract itself: that a non-null array holds as many
//! elements as its count says, that strings end in NUL, and that one instance is not called
//! from two threads at once (FMI 2.0, §2.1.5). Those are the importer's to keep.

use std::collections::BTreeSet;
use std::ffi::{c_char, c_int, c_uint, c_void, CStr, CString};
use std::panic::{catch_unwind, AssertUnwindSafe};
use std::path::PathBuf;
use std::sync::Mutex;

use crate::description::guid;
use crate::instance::{FmiError, Instance, Interface};
use crate::package::{resources_config, uri_to_path};
use crate::setup::Setup;
use crate::variables::Variables;

mod co_simulation;
mod declined;
mod lifecycle;
mod model_exchange;
mod values;

/// `fmi2Status`.
type Status = c_int;
const OK: Status = 0;
const DISCARD: Status = 2;
const ERROR: Status = 3;
const FATAL: Status = 4;

/// `fmi2Component`, `fmi2FMUstate`.
type Component = *mut c_void;
/// `fmi2ValueReference`.
type Reference = c_uint;
/// `fmi2Boolean`.
type Boolean = c_int;

/// `fmi2CallbackLogger`: variadic, called with the format `"%s"` and the message only.
type Logger =
    unsafe extern "C" fn(*mut c_void, *const c_char, Status, *const c_char, *const c_char, ...);

/// `fmi2CallbackFunctions`.
#[repr(C)]
pub struct CallbackFunctions {
    logger: Option<Logger>,
    allocate_memory: Option<unsafe extern "C" fn(usize, usize) -> *mut c_void>,
    free_memory: Option<unsafe extern "C" fn(*mut c_void)>,
    step_finished: Option<unsafe extern "C" fn(*mut c_void, Status)>,
    component_environment: *mut c_void,
}

/// `fmi2EventInfo`.
#[repr(C)]
pub struct EventInfo {
    new_discrete_states_needed: Boolean,
    terminate_simulation: Boolean,
    nominals_of_continuous_states_changed: Boolean,
    values_of_continuous_states_changed: Boolean,
    next_event_time_defined: Boolean,
    next_event_time: f64,
}

/// An instance as the importer holds it: the model, and what logging needs.
struct Handle {
    instance: Instance,
    name: CString,
    logger: Option<Logger>,
    environment: *mut c_void,
    logging_on: bool,
    /// The last string `fmi2GetString` handed out, alive until the next call.
    strings: Vec<CString>,
}

impl Handle {
    fn log(&self, status: Status, message: &str) {
        if status == OK && !self.logging_on {
            return;
        }
        log_with(self.logger, self.environment, &self.name, status, message);
    }
}

fn log_with(
    logger: Option<Logger>,
    environment: *mut c_void,
    name: &CStr,
    status: Status,
    message: &str,
) {
    let Some(logger) = logger else { return };
    // The message is the format itself, every `%` doubled: an importer that formats it prints
    // the message, and one whose callback is not variadic (ctypes, say) reads it all the same.
    let format = message.replace('\0', " ").replace('%', "%%");
    let format = CString::new(format).unwrap_or_default();
    let category: &CStr = if status >= ERROR {
        c"logStatusError"
    } else {
        c"logAll"
    };
    // SAFETY: the logger is the importer's, given to fmi2Instantiate for this purpose; every
    // string passed is NUL-terminated and outlives the call, and the format has no conversion
    // (each `%` is doubled), so it reads no argument beyond those given.
    unsafe {
        logger(
            environment,
            name.as_ptr(),
            status,
            category.as_ptr(),
            format.as_ptr(),
        );
    }
}

/// The addresses of the live instances.
static LIVE: Mutex<BTreeSet<usize>> = Mutex::new(BTreeSet::new());

fn live() -> std::sync::MutexGuard<'static, BTreeSet<usize>> {
    LIVE.lock().unwrap_or_else(|poisoned| poisoned.into_inner())
}

/// Runs `work` on the instance behind `c`, turning its error into a logged `fmi2Error`.
fn with(
    c: Component,
    call: &str,
    work: impl FnOnce(&mut Handle) -> Result<Status, FmiError>,
) -> Status {
    if c.is_null() || !live().contains(&(c as usize)) {
        return ERROR;
    }
    // SAFETY: `c` is in the registry, so it is a pointer that fmi2Instantiate made from a Box
    // and fmi2FreeInstance has not yet reclaimed; the importer calls one instance from one
    // thread at a time (FMI 2.0, §2.1.5), so this is the only reference to it.
    let handle = unsafe { &mut *(c as *mut Handle) };
    match catch_unwind(AssertUnwindSafe(|| work(handle))) {
        Ok(Ok(status)) => status,
        Ok(Err(error)) => {
            handle.log(ERROR, &format!("{call}: {error}"));
            ERROR
        }
        Err(_) => {
            // Whatever the panic left half done, the instance answers nothing more but a reset
            // or its freeing.
            handle.instance.mark_failed();
            handle.log(
                FATAL,
                &format!("{call}: an internal error stopped the instance"),
            );
            FATAL
        }
    }
}

/// The `n` elements at `pointer` as a slice; `None` for a null pointer with `n > 0`.
///
/// # Safety
/// A non-null `pointer` must point to `n` initialised elements that stay valid and unaliased
/// for the returned lifetime (the C contract of every FMI array argument).
unsafe fn slice<'a, T>(pointer: *const T, n: usize) -> Option<&'a [T]> {
    if n == 0 {
        return Some(&[]);
    }
    if pointer.is_null() {
        return None;
    }
    // SAFETY: non-null, and `n` elements by the caller's contract.
    Some(unsafe { std::slice::from_raw_parts(pointer, n) })
}

/// As [`slice`], for an array the function writes.
///
/// # Safety
/// As [`slice`], and the elements must be writable.
unsafe fn slice_mut<'a, T>(pointer: *mut T, n: usize) -> Option<&'a mut [T]> {
    if n == 0 {
        return Some(&mut []);
    }
    if pointer.is_null() {
        return None;
    }
    // SAFETY: non-null, `n` writable elements by the caller's contract.
    Some(unsafe { std::slice::from_raw_parts_mut(pointer, n) })
}

fn null(what: &str) -> FmiError {
    FmiError(format!("{what} is a null pointer"))
}

/// A limit on any count an importer passes: more value references than that are a mistake, not
/// a request (and would make the slices below absurd).
const MAX_COUNT: usize = 1 << 24;

fn count(n: usize, what: &str) -> Result<usize, FmiError> {
    if n > MAX_COUNT {
        return Err(FmiError(format!(
            "{what} = {n} is beyond any FMU's variables"
        )));
    }
    Ok(n)
}

#[cfg(test)]
mod tests {
    use super::co_simulation::fmi2DoStep;
    use super::lifecycle::{fmi2EnterInitializationMode, fmi2FreeInstance, fmi2Instantiate};
    use super::*;

    #[test]
    fn a_missing_or_freed_component_is_an_error() {
        let bogus = 0x1234_5678usize as Component;
        assert_eq!(fmi2EnterInitializationMode(std::ptr::null_mut()), ERROR);
        assert_eq!(fmi2EnterInitializationMode(bogus), ERROR);
        assert_eq!(fmi2DoStep(bogus, 0.0, 1e-3, 0), ERROR);
        fmi2FreeInstance(bogus);
        fmi2FreeInstance(std::ptr::null_mut());
        // SAFETY: every pointer is null: the function must refuse without reading any.
        let made = unsafe {
            fmi2Instantiate(
                std::ptr::null(),
                1,
                std::ptr::null(),
                std::ptr::null(),
                std::ptr::null(),
                0,
                0,
            )
        };
        assert!(made.is_null());
    }
}
