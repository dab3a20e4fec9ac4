//! `halfcar.fmu()`: the configured vehicle as an FMI 2.0 FMU, written by the same code as
//! `halfcar fmu`.

use std::path::Path;

use halfcar_fmi::{write_fmu, write_fmu_of, FmuKind, PackageError};
use halfcar_study::config::yaml::parse;
use pyo3::prelude::*;
use pyo3::types::PyDict;

use crate::convert::to_node;
use crate::errors::Error;

/// Writes the FMU of `config` — a path when `is_path`, else YAML text or a dict — offering the
/// interfaces `kind` names, its binary the file `binary`, to `out`. Returns what was written.
#[pyfunction]
pub fn write_fmu_file(
    py: Python<'_>,
    config: &Bound<'_, PyAny>,
    is_path: bool,
    out: &str,
    kind: &str,
    binary: &str,
) -> Result<Py<PyDict>, Error> {
    let kind = FmuKind::from_name(kind).ok_or_else(|| {
        Error::Argument(format!(
            "kind = {kind:?} is not an FMU kind; valid: {}",
            FmuKind::NAMES.join(", ")
        ))
    })?;
    let (binary, out) = (Path::new(binary), Path::new(out));
    let written = if is_path {
        let path: String = config.extract()?;
        py.detach(|| write_fmu(Path::new(&path), kind, binary, out))
    } else if let Ok(dict) = config.cast::<PyDict>() {
        let node = to_node(dict.as_any(), "").map_err(|e| e.in_source("<dict>"))?;
        py.detach(|| write_fmu_of(node, Path::new(""), "<dict>", kind, binary, out))
    } else {
        let text: String = config.extract()?;
        let node = parse(&text).map_err(|e| e.in_source("<string>"))?;
        py.detach(|| write_fmu_of(node, Path::new(""), "<string>", kind, binary, out))
    }
    .map_err(|e| match e {
        PackageError::Config(e) => Error::Config(e),
        PackageError::File(message) => Error::Unsuitable(message),
    })?;
    let summary = PyDict::new(py);
    summary.set_item("path", written.path.display().to_string())?;
    summary.set_item("variables", written.variables)?;
    summary.set_item("parameters", written.parameters)?;
    summary.set_item("external_road", written.external_road)?;
    Ok(summary.unbind())
}
