//! Model exchange: time, states, derivatives and the (eventless) event iteration.

use super::*;

#[no_mangle]
/// `fmi2EnterEventMode`.
pub extern "C" fn fmi2EnterEventMode(c: Component) -> Status {
    with(c, "fmi2EnterEventMode", |h| {
        h.instance.enter_event_mode().map(|_| OK)
    })
}

#[no_mangle]
/// `fmi2NewDiscreteStates`: no discrete state, no event ahead.
///
/// # Safety
/// `info` must be null or point to an `fmi2EventInfo`.
pub unsafe extern "C" fn fmi2NewDiscreteStates(c: Component, info: *mut EventInfo) -> Status {
    with(c, "fmi2NewDiscreteStates", |h| {
        // SAFETY: null or the importer's fmi2EventInfo, by the C contract.
        let info = unsafe { info.as_mut() }.ok_or_else(|| null("eventInfo"))?;
        h.instance.new_discrete_states()?;
        *info = EventInfo {
            new_discrete_states_needed: 0,
            terminate_simulation: 0,
            nominals_of_continuous_states_changed: 0,
            values_of_continuous_states_changed: 0,
            next_event_time_defined: 0,
            next_event_time: 0.0,
        };
        Ok(OK)
    })
}

#[no_mangle]
/// `fmi2EnterContinuousTimeMode`.
pub extern "C" fn fmi2EnterContinuousTimeMode(c: Component) -> Status {
    with(c, "fmi2EnterContinuousTimeMode", |h| {
        h.instance.enter_continuous_time_mode().map(|_| OK)
    })
}

#[no_mangle]
/// `fmi2CompletedIntegratorStep`: nothing to do after a step (no step event).
///
/// # Safety
/// The two flags must be null or point to an `fmi2Boolean` each.
pub unsafe extern "C" fn fmi2CompletedIntegratorStep(
    c: Component,
    _no_set_state_prior: Boolean,
    enter_event_mode: *mut Boolean,
    terminate_simulation: *mut Boolean,
) -> Status {
    with(c, "fmi2CompletedIntegratorStep", |_| {
        // SAFETY: null or the importer's flags, by the C contract.
        let (event, terminate) =
            unsafe { (enter_event_mode.as_mut(), terminate_simulation.as_mut()) };
        *event.ok_or_else(|| null("enterEventMode"))? = 0;
        *terminate.ok_or_else(|| null("terminateSimulation"))? = 0;
        Ok(OK)
    })
}

#[no_mangle]
/// `fmi2SetTime`.
pub extern "C" fn fmi2SetTime(c: Component, time: f64) -> Status {
    with(c, "fmi2SetTime", |h| h.instance.set_time(time).map(|_| OK))
}

#[no_mangle]
/// `fmi2SetContinuousStates`.
///
/// # Safety
/// `x` must be null or hold `nx` elements.
pub unsafe extern "C" fn fmi2SetContinuousStates(c: Component, x: *const f64, nx: usize) -> Status {
    with(c, "fmi2SetContinuousStates", |h| {
        let n = count(nx, "nx")?;
        // SAFETY: `nx` elements, by the C contract; null is refused.
        let x = unsafe { slice(x, n) }.ok_or_else(|| null("x"))?;
        h.instance.set_states(x).map(|_| OK)
    })
}

#[no_mangle]
/// `fmi2GetContinuousStates`.
///
/// # Safety
/// `x` must be null or hold `nx` elements.
pub unsafe extern "C" fn fmi2GetContinuousStates(c: Component, x: *mut f64, nx: usize) -> Status {
    with(c, "fmi2GetContinuousStates", |h| {
        let n = count(nx, "nx")?;
        // SAFETY: `nx` elements, by the C contract; null is refused.
        let x = unsafe { slice_mut(x, n) }.ok_or_else(|| null("x"))?;
        h.instance.get_states(x).map(|_| OK)
    })
}

#[no_mangle]
/// `fmi2GetDerivatives`.
///
/// # Safety
/// `dx` must be null or hold `nx` elements.
pub unsafe extern "C" fn fmi2GetDerivatives(c: Component, dx: *mut f64, nx: usize) -> Status {
    with(c, "fmi2GetDerivatives", |h| {
        let n = count(nx, "nx")?;
        // SAFETY: `nx` elements, by the C contract; null is refused.
        let dx = unsafe { slice_mut(dx, n) }.ok_or_else(|| null("derivatives"))?;
        h.instance.get_derivatives(dx).map(|_| OK)
    })
}

#[no_mangle]
/// `fmi2GetEventIndicators`: the half-car has none.
pub extern "C" fn fmi2GetEventIndicators(c: Component, _indicators: *mut f64, ni: usize) -> Status {
    with(c, "fmi2GetEventIndicators", |_| {
        if ni == 0 {
            return Ok(OK);
        }
        Err(FmiError(format!(
            "this FMU has no event indicators, not {ni} (numberOfEventIndicators=\"0\")"
        )))
    })
}

#[no_mangle]
/// `fmi2GetNominalsOfContinuousStates`.
///
/// # Safety
/// `x_nominal` must be null or hold `nx` elements.
pub unsafe extern "C" fn fmi2GetNominalsOfContinuousStates(
    c: Component,
    x_nominal: *mut f64,
    nx: usize,
) -> Status {
    with(c, "fmi2GetNominalsOfContinuousStates", |h| {
        let n = count(nx, "nx")?;
        // SAFETY: `nx` elements, by the C contract; null is refused.
        let x = unsafe { slice_mut(x_nominal, n) }.ok_or_else(|| null("x_nominal"))?;
        h.instance.get_nominals(x).map(|_| OK)
    })
}
