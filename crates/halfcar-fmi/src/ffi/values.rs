//! `fmi2Get…` and `fmi2Set…`: the variables by value reference.

use super::*;

#[no_mangle]
/// `fmi2GetReal`.
///
/// # Safety
/// `vr` and `value` must be null or hold `nvr` elements.
pub unsafe extern "C" fn fmi2GetReal(
    c: Component,
    vr: *const Reference,
    nvr: usize,
    value: *mut f64,
) -> Status {
    with(c, "fmi2GetReal", |h| {
        let n = count(nvr, "nvr")?;
        // SAFETY: `nvr` elements each, by the C contract; nulls are refused.
        let (vr, value) = unsafe { (slice(vr, n), slice_mut(value, n)) };
        let (vr, value) = (
            vr.ok_or_else(|| null("vr"))?,
            value.ok_or_else(|| null("value"))?,
        );
        h.instance.get_real(vr, value).map(|_| OK)
    })
}

#[no_mangle]
/// `fmi2SetReal`.
///
/// # Safety
/// `vr` and `value` must be null or hold `nvr` elements.
pub unsafe extern "C" fn fmi2SetReal(
    c: Component,
    vr: *const Reference,
    nvr: usize,
    value: *const f64,
) -> Status {
    with(c, "fmi2SetReal", |h| {
        let n = count(nvr, "nvr")?;
        // SAFETY: `nvr` elements each, by the C contract; nulls are refused.
        let (vr, value) = unsafe { (slice(vr, n), slice(value, n)) };
        let (vr, value) = (
            vr.ok_or_else(|| null("vr"))?,
            value.ok_or_else(|| null("value"))?,
        );
        h.instance.set_real(vr, value).map(|_| OK)
    })
}

#[no_mangle]
/// `fmi2GetInteger`: the half-car has no Integer variable.
///
/// # Safety
/// `vr` and `value` must be null or hold `nvr` elements.
pub unsafe extern "C" fn fmi2GetInteger(
    c: Component,
    _vr: *const Reference,
    nvr: usize,
    _value: *mut c_int,
) -> Status {
    with(c, "fmi2GetInteger", |_| {
        if nvr == 0 {
            return Ok(OK);
        }
        Err(FmiError("this FMU has no Integer variable".into()))
    })
}

#[no_mangle]
/// `fmi2SetInteger`: the half-car has no Integer variable.
///
/// # Safety
/// `vr` and `value` must be null or hold `nvr` elements.
pub unsafe extern "C" fn fmi2SetInteger(
    c: Component,
    _vr: *const Reference,
    nvr: usize,
    _value: *const c_int,
) -> Status {
    with(c, "fmi2SetInteger", |_| {
        if nvr == 0 {
            return Ok(OK);
        }
        Err(FmiError("this FMU has no Integer variable".into()))
    })
}

#[no_mangle]
/// `fmi2GetBoolean`.
///
/// # Safety
/// `vr` and `value` must be null or hold `nvr` elements.
pub unsafe extern "C" fn fmi2GetBoolean(
    c: Component,
    vr: *const Reference,
    nvr: usize,
    value: *mut Boolean,
) -> Status {
    with(c, "fmi2GetBoolean", |h| {
        let n = count(nvr, "nvr")?;
        // SAFETY: `nvr` elements each, by the C contract; nulls are refused.
        let (vr, value) = unsafe { (slice(vr, n), slice_mut(value, n)) };
        let (vr, value) = (
            vr.ok_or_else(|| null("vr"))?,
            value.ok_or_else(|| null("value"))?,
        );
        let mut flags = vec![false; n];
        h.instance.get_boolean(vr, &mut flags)?;
        for (out, flag) in value.iter_mut().zip(flags) {
            *out = Boolean::from(flag);
        }
        Ok(OK)
    })
}

#[no_mangle]
/// `fmi2SetBoolean`.
///
/// # Safety
/// `vr` and `value` must be null or hold `nvr` elements.
pub unsafe extern "C" fn fmi2SetBoolean(
    c: Component,
    vr: *const Reference,
    nvr: usize,
    value: *const Boolean,
) -> Status {
    with(c, "fmi2SetBoolean", |h| {
        let n = count(nvr, "nvr")?;
        // SAFETY: `nvr` elements each, by the C contract; nulls are refused.
        let (vr, value) = unsafe { (slice(vr, n), slice(value, n)) };
        let (vr, value) = (
            vr.ok_or_else(|| null("vr"))?,
            value.ok_or_else(|| null("value"))?,
        );
        let flags: Vec<bool> = value.iter().map(|&b| b != 0).collect();
        h.instance.set_boolean(vr, &flags).map(|_| OK)
    })
}

#[no_mangle]
/// `fmi2GetString`: the strings stay valid until the next call on this instance.
///
/// # Safety
/// `vr` and `value` must be null or hold `nvr` elements.
pub unsafe extern "C" fn fmi2GetString(
    c: Component,
    vr: *const Reference,
    nvr: usize,
    value: *mut *const c_char,
) -> Status {
    with(c, "fmi2GetString", |h| {
        let n = count(nvr, "nvr")?;
        // SAFETY: `nvr` elements each, by the C contract; nulls are refused.
        let (vr, value) = unsafe { (slice(vr, n), slice_mut(value, n)) };
        let (vr, value) = (
            vr.ok_or_else(|| null("vr"))?,
            value.ok_or_else(|| null("value"))?,
        );
        let mut strings = Vec::with_capacity(n);
        for &reference in vr {
            let text = h.instance.get_string(reference)?;
            strings.push(CString::new(text).unwrap_or_default());
        }
        h.strings = strings;
        for (out, s) in value.iter_mut().zip(&h.strings) {
            *out = s.as_ptr();
        }
        Ok(OK)
    })
}

#[no_mangle]
/// `fmi2SetString`.
///
/// # Safety
/// `vr` and `value` must be null or hold `nvr` elements, each string null or NUL-terminated.
pub unsafe extern "C" fn fmi2SetString(
    c: Component,
    vr: *const Reference,
    nvr: usize,
    value: *const *const c_char,
) -> Status {
    with(c, "fmi2SetString", |h| {
        let n = count(nvr, "nvr")?;
        // SAFETY: `nvr` elements each, by the C contract; nulls are refused.
        let (vr, value) = unsafe { (slice(vr, n), slice(value, n)) };
        let (vr, value) = (
            vr.ok_or_else(|| null("vr"))?,
            value.ok_or_else(|| null("value"))?,
        );
        for (&reference, &text) in vr.iter().zip(value) {
            if text.is_null() {
                return Err(null("a string"));
            }
            // SAFETY: non-null and NUL-terminated, by the C contract.
            let text = unsafe { CStr::from_ptr(text) };
            let text = text
                .to_str()
                .map_err(|_| FmiError("a string is not UTF-8".into()))?;
            h.instance.set_string(reference, text)?;
        }
        Ok(OK)
    })
}
