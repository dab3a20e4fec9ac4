//! An instance's life: instantiation from the FMU's resources, the experiment's set-up,
//! initialisation, termination, reset and freeing.

use super::*;

#[no_mangle]
/// `fmi2GetTypesPlatform`.
pub extern "C" fn fmi2GetTypesPlatform() -> *const c_char {
    c"default".as_ptr()
}

#[no_mangle]
/// `fmi2GetVersion`.
pub extern "C" fn fmi2GetVersion() -> *const c_char {
    c"2.0".as_ptr()
}

#[no_mangle]
/// `fmi2Instantiate`: loads the configuration from the FMU's resources and checks that it is the
/// one the model description was written for.
///
/// # Safety
/// The strings must be null or NUL-terminated; `functions` null or a valid callback table.
pub unsafe extern "C" fn fmi2Instantiate(
    instance_name: *const c_char,
    fmu_type: c_int,
    fmu_guid: *const c_char,
    resource_location: *const c_char,
    functions: *const CallbackFunctions,
    _visible: Boolean,
    logging_on: Boolean,
) -> Component {
    // SAFETY: `functions` is null or the importer's callback table (the C contract).
    let (logger, environment) = match unsafe { functions.as_ref() } {
        Some(f) => (f.logger, f.component_environment),
        None => (None, std::ptr::null_mut()),
    };
    // SAFETY: null or NUL-terminated, by the C contract.
    let text = |p: *const c_char| (!p.is_null()).then(|| unsafe { CStr::from_ptr(p) });
    let name = text(instance_name)
        .map(CStr::to_owned)
        .unwrap_or_else(|| c"halfcar".to_owned());
    let refuse = |message: String| {
        log_with(
            logger,
            environment,
            &name,
            ERROR,
            &format!("fmi2Instantiate: {message}"),
        );
        std::ptr::null_mut()
    };
    let interface = match fmu_type {
        0 => Interface::ModelExchange,
        1 => Interface::CoSimulation,
        other => {
            return refuse(format!(
                "fmuType = {other} is neither model exchange (0) nor co-simulation (1)"
            ))
        }
    };
    let Some(location) = text(resource_location).and_then(|s| s.to_str().ok()) else {
        return refuse(
            "fmuResourceLocation is missing: it is the URI of the FMU's resources folder".into(),
        );
    };
    let wanted = text(fmu_guid).and_then(|s| s.to_str().ok()).unwrap_or("");
    let made = catch_unwind(|| -> Result<Instance, String> {
        let folder: PathBuf = uri_to_path(location)?;
        let setup = Setup::from_file(&resources_config(&folder)).map_err(|e| e.to_string())?;
        let variables = Variables::of(&setup);
        let own = guid(&setup, &variables);
        if own != wanted {
            return Err(format!(
                "fmuGUID {wanted} is not this FMU's {own}: the model description and the \
                 configuration in its resources do not belong together"
            ));
        }
        Ok(Instance::new(setup, interface))
    });
    let instance = match made {
        Ok(Ok(instance)) => instance,
        Ok(Err(message)) => return refuse(message),
        Err(_) => return refuse("an internal error stopped the instantiation".into()),
    };
    let handle = Box::new(Handle {
        instance,
        name,
        logger,
        environment,
        logging_on: logging_on != 0,
        strings: Vec::new(),
    });
    let c = Box::into_raw(handle) as Component;
    live().insert(c as usize);
    c
}

#[no_mangle]
/// `fmi2FreeInstance`: a null, freed or unknown component is ignored.
pub extern "C" fn fmi2FreeInstance(c: Component) {
    if c.is_null() || !live().remove(&(c as usize)) {
        return;
    }
    // SAFETY: the registry held `c`, so it came from Box::into_raw in fmi2Instantiate and has not
    // been freed; removing it first makes this the only reclaim.
    drop(unsafe { Box::from_raw(c as *mut Handle) });
}

#[no_mangle]
/// `fmi2SetDebugLogging`.
pub extern "C" fn fmi2SetDebugLogging(
    c: Component,
    logging_on: Boolean,
    _n_categories: usize,
    _categories: *const *const c_char,
) -> Status {
    with(c, "fmi2SetDebugLogging", |h| {
        h.logging_on = logging_on != 0;
        Ok(OK)
    })
}

#[no_mangle]
/// `fmi2SetupExperiment`: the start time; the tolerance and stop time are the configuration's
/// (the solver's) and the importer's.
pub extern "C" fn fmi2SetupExperiment(
    c: Component,
    _tolerance_defined: Boolean,
    _tolerance: f64,
    start_time: f64,
    _stop_time_defined: Boolean,
    _stop_time: f64,
) -> Status {
    with(c, "fmi2SetupExperiment", |h| {
        h.instance.setup_experiment(start_time).map(|_| OK)
    })
}

#[no_mangle]
/// `fmi2EnterInitializationMode`.
pub extern "C" fn fmi2EnterInitializationMode(c: Component) -> Status {
    with(c, "fmi2EnterInitializationMode", |h| {
        h.instance.enter_initialization().map(|_| OK)
    })
}

#[no_mangle]
/// `fmi2ExitInitializationMode`.
pub extern "C" fn fmi2ExitInitializationMode(c: Component) -> Status {
    with(c, "fmi2ExitInitializationMode", |h| {
        h.instance.exit_initialization().map(|_| OK)
    })
}

#[no_mangle]
/// `fmi2Terminate`.
pub extern "C" fn fmi2Terminate(c: Component) -> Status {
    with(c, "fmi2Terminate", |h| h.instance.terminate().map(|_| OK))
}

#[no_mangle]
/// `fmi2Reset`.
pub extern "C" fn fmi2Reset(c: Component) -> Status {
    with(c, "fmi2Reset", |h| {
        h.instance.reset();
        Ok(OK)
    })
}
