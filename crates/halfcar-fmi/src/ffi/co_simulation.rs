//! Co-simulation: `fmi2DoStep` and the status queries.

use super::*;

#[no_mangle]
/// `fmi2DoStep`.
pub extern "C" fn fmi2DoStep(
    c: Component,
    current_communication_point: f64,
    communication_step_size: f64,
    _no_set_state_prior: Boolean,
) -> Status {
    with(c, "fmi2DoStep", |h| {
        h.instance
            .do_step(current_communication_point, communication_step_size)
            .map(|_| OK)
    })
}

/// `fmi2StatusKind`: `fmi2LastSuccessfulTime`, `fmi2Terminated`.
const LAST_SUCCESSFUL_TIME: c_int = 2;
const TERMINATED: c_int = 3;

#[no_mangle]
/// `fmi2GetStatus`: steps never pend.
///
/// # Safety
/// `value` must be null or point to an `fmi2Status`.
pub unsafe extern "C" fn fmi2GetStatus(c: Component, _kind: c_int, value: *mut Status) -> Status {
    with(c, "fmi2GetStatus", |_| {
        // SAFETY: null or the importer's fmi2Status, by the C contract.
        let value = unsafe { value.as_mut() }.ok_or_else(|| null("value"))?;
        *value = OK;
        Ok(OK)
    })
}

#[no_mangle]
/// `fmi2GetRealStatus`: `fmi2LastSuccessfulTime` is the time reached.
///
/// # Safety
/// `value` must be null or point to an `fmi2Real`.
pub unsafe extern "C" fn fmi2GetRealStatus(c: Component, kind: c_int, value: *mut f64) -> Status {
    with(c, "fmi2GetRealStatus", |h| {
        // SAFETY: null or the importer's fmi2Real, by the C contract.
        let value = unsafe { value.as_mut() }.ok_or_else(|| null("value"))?;
        if kind != LAST_SUCCESSFUL_TIME {
            return Ok(DISCARD);
        }
        *value = h.instance.time();
        Ok(OK)
    })
}

#[no_mangle]
/// `fmi2GetIntegerStatus`: none.
pub extern "C" fn fmi2GetIntegerStatus(c: Component, _kind: c_int, _value: *mut c_int) -> Status {
    with(c, "fmi2GetIntegerStatus", |_| Ok(DISCARD))
}

#[no_mangle]
/// `fmi2GetBooleanStatus`: `fmi2Terminated` is never asked of the importer.
///
/// # Safety
/// `value` must be null or point to an `fmi2Boolean`.
pub unsafe extern "C" fn fmi2GetBooleanStatus(
    c: Component,
    kind: c_int,
    value: *mut Boolean,
) -> Status {
    with(c, "fmi2GetBooleanStatus", |_| {
        // SAFETY: null or the importer's fmi2Boolean, by the C contract.
        let value = unsafe { value.as_mut() }.ok_or_else(|| null("value"))?;
        if kind != TERMINATED {
            return Ok(DISCARD);
        }
        *value = 0;
        Ok(OK)
    })
}

#[no_mangle]
/// `fmi2GetStringStatus`: none.
pub extern "C" fn fmi2GetStringStatus(
    c: Component,
    _kind: c_int,
    _value: *mut *const c_char,
) -> Status {
    with(c, "fmi2GetStringStatus", |_| Ok(DISCARD))
}
