//! The optional capabilities this FMU declines (its model description says so): saving and
//! restoring its state, directional derivatives, interpolated inputs, output derivatives and
//! asynchronous steps. Each answers `fmi2Error` with the reason.

use super::*;

fn no_state(call: &str) -> Result<Status, FmiError> {
    Err(FmiError(format!(
        "{call}: this FMU cannot get, set or serialise its state (canGetAndSetFMUstate=\"false\")"
    )))
}

#[no_mangle]
/// `fmi2GetFMUstate`: not offered.
pub extern "C" fn fmi2GetFMUstate(c: Component, _state: *mut Component) -> Status {
    with(c, "fmi2GetFMUstate", |_| no_state("fmi2GetFMUstate"))
}

#[no_mangle]
/// `fmi2SetFMUstate`: not offered.
pub extern "C" fn fmi2SetFMUstate(c: Component, _state: Component) -> Status {
    with(c, "fmi2SetFMUstate", |_| no_state("fmi2SetFMUstate"))
}

#[no_mangle]
/// `fmi2FreeFMUstate`: not offered.
pub extern "C" fn fmi2FreeFMUstate(c: Component, _state: *mut Component) -> Status {
    with(c, "fmi2FreeFMUstate", |_| no_state("fmi2FreeFMUstate"))
}

#[no_mangle]
/// `fmi2SerializedFMUstateSize`: not offered.
pub extern "C" fn fmi2SerializedFMUstateSize(
    c: Component,
    _state: Component,
    _size: *mut usize,
) -> Status {
    with(c, "fmi2SerializedFMUstateSize", |_| {
        no_state("fmi2SerializedFMUstateSize")
    })
}

#[no_mangle]
/// `fmi2SerializeFMUstate`: not offered.
pub extern "C" fn fmi2SerializeFMUstate(
    c: Component,
    _state: Component,
    _bytes: *mut c_char,
    _size: usize,
) -> Status {
    with(c, "fmi2SerializeFMUstate", |_| {
        no_state("fmi2SerializeFMUstate")
    })
}

#[no_mangle]
/// `fmi2DeSerializeFMUstate`: not offered.
pub extern "C" fn fmi2DeSerializeFMUstate(
    c: Component,
    _bytes: *const c_char,
    _size: usize,
    _state: *mut Component,
) -> Status {
    with(c, "fmi2DeSerializeFMUstate", |_| {
        no_state("fmi2DeSerializeFMUstate")
    })
}

#[no_mangle]
/// `fmi2GetDirectionalDerivative`: not offered (providesDirectionalDerivative="false").
pub extern "C" fn fmi2GetDirectionalDerivative(
    c: Component,
    _unknowns: *const Reference,
    _n_unknowns: usize,
    _knowns: *const Reference,
    _n_knowns: usize,
    _dv_known: *const f64,
    _dv_unknown: *mut f64,
) -> Status {
    with(c, "fmi2GetDirectionalDerivative", |_| {
        Err(FmiError(
            "this FMU gives no directional derivatives (providesDirectionalDerivative=\"false\")"
                .into(),
        ))
    })
}

#[no_mangle]
/// `fmi2SetRealInputDerivatives`: not offered (canInterpolateInputs="false").
pub extern "C" fn fmi2SetRealInputDerivatives(
    c: Component,
    _vr: *const Reference,
    _nvr: usize,
    _order: *const c_int,
    _value: *const f64,
) -> Status {
    with(c, "fmi2SetRealInputDerivatives", |_| {
        Err(FmiError(
            "this FMU holds its inputs over a step (canInterpolateInputs=\"false\")".into(),
        ))
    })
}

#[no_mangle]
/// `fmi2GetRealOutputDerivatives`: not offered (maxOutputDerivativeOrder="0").
pub extern "C" fn fmi2GetRealOutputDerivatives(
    c: Component,
    _vr: *const Reference,
    _nvr: usize,
    _order: *const c_int,
    _value: *mut f64,
) -> Status {
    with(c, "fmi2GetRealOutputDerivatives", |_| {
        Err(FmiError(
            "this FMU gives no output derivatives (maxOutputDerivativeOrder=\"0\")".into(),
        ))
    })
}

#[no_mangle]
/// `fmi2CancelStep`: steps are synchronous, so there is nothing to cancel.
pub extern "C" fn fmi2CancelStep(c: Component) -> Status {
    with(c, "fmi2CancelStep", |_| {
        Err(FmiError(
            "fmi2DoStep returns when its step is done: nothing to cancel".into(),
        ))
    })
}
