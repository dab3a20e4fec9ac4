//! `halfcar fmu`: the configured vehicle as an FMI 2.0 FMU.

use std::path::{Path, PathBuf};

use halfcar_fmi::{write_fmu, FmuKind, PackageError};

use crate::commands::{exit, CommandError};

/// The environment variable that names the FMU's binary, when it is not beside `halfcar`.
pub const LIBRARY_VARIABLE: &str = "HALFCAR_FMI_LIBRARY";

/// The file name cargo gives the FMU's binary (`crates/halfcar-fmi`, a `cdylib`).
const LIBRARY_FILE: &str = "libhalfcar_fmi.so";

/// Writes the FMU of `config` to `out` offering the interfaces `kind` names.
pub fn fmu(config: &Path, out: &Path, kind: &str) -> Result<u8, CommandError> {
    let kind = FmuKind::from_name(kind).ok_or_else(|| {
        CommandError::BadInput(format!(
            "--kind {kind} is not an FMU kind; valid: {}",
            FmuKind::NAMES.join(", ")
        ))
    })?;
    let binary = library()?;
    let written = write_fmu(config, kind, &binary, out).map_err(|e| match e {
        PackageError::Config(e) => CommandError::from(e),
        PackageError::File(message) => CommandError::Other(anyhow::anyhow!(message)),
    })?;
    eprintln!(
        "halfcar: {} written: {} variables ({} parameters), the road {}",
        written.path.display(),
        written.variables,
        written.parameters,
        if written.external_road {
            "from the inputs u_front_m, u_rear_m, u_front_rate_m_s, u_rear_rate_m_s"
        } else {
            "built in as configured"
        }
    );
    Ok(exit::OK)
}

/// The FMU's binary: `HALFCAR_FMI_LIBRARY`, else `libhalfcar_fmi.so` beside this executable
/// (where `cargo build` puts both) or in the `deps/` folder beside it (where `cargo test`
/// leaves it).
fn library() -> Result<PathBuf, CommandError> {
    if let Some(path) = std::env::var_os(LIBRARY_VARIABLE) {
        return Ok(PathBuf::from(path));
    }
    let folder = std::env::current_exe()
        .ok()
        .and_then(|exe| exe.parent().map(Path::to_path_buf));
    let found = folder.and_then(|dir| {
        [dir.join(LIBRARY_FILE), dir.join("deps").join(LIBRARY_FILE)]
            .into_iter()
            .find(|path| path.is_file())
    });
    match found {
        Some(path) => Ok(path),
        _ => Err(CommandError::BadInput(format!(
            "the FMU's binary {LIBRARY_FILE} is not beside halfcar: build it with `cargo build \
             --release -p halfcar-fmi` (it lands beside target/release/halfcar), or name it \
             with {LIBRARY_VARIABLE}"
        ))),
    }
}
