//! The FMU archive (FMI 2.0, §2.3): `modelDescription.xml`, the binary for x86-64 Linux
//! (`binaries/linux64/halfcar.so`) and, in `resources/`, the configuration the binary loads
//! with the road profile it names.

use std::fs;
use std::io::Write as _;
use std::path::{Path, PathBuf};

use halfcar_study::config::error::ConfigError;
use halfcar_study::config::node::{Node, Value};
use halfcar_study::config::read_document;
use zip::write::SimpleFileOptions;
use zip::{CompressionMethod, ZipWriter};

use crate::description::{model_description, FmuKind, MODEL_IDENTIFIER};
use crate::setup::Setup;
use crate::variables::Variables;

/// The configuration's name in the FMU's `resources/`.
pub const RESOURCES_CONFIG: &str = "halfcar.yaml";

/// The configuration file in the resources folder `folder`.
pub fn resources_config(folder: &Path) -> PathBuf {
    folder.join(RESOURCES_CONFIG)
}

/// The groups of a configuration that say how to study its cases, not what an FMU is: left out
/// of its resources.
const STUDY_GROUPS: [&str; 5] = ["output", "frf", "weights", "design", "sensitivity"];

/// Why an FMU could not be written.
#[derive(Debug, thiserror::Error)]
pub enum PackageError {
    /// The configuration is not valid (or is not one vehicle).
    #[error(transparent)]
    Config(#[from] ConfigError),
    /// A file could not be read or written.
    #[error("{0}")]
    File(String),
}

/// What was written.
#[derive(Clone, Debug, PartialEq)]
pub struct Written {
    /// The archive's path.
    pub path: PathBuf,
    /// How many variables it describes.
    pub variables: usize,
    /// How many of them are parameters.
    pub parameters: usize,
    /// Whether its road is external.
    pub external_road: bool,
}

/// Writes the FMU of the configuration at `config`, with the interfaces of `kind` and the
/// binary at `binary`, to `out` (atomically: a failed write leaves no partial archive).
pub fn write_fmu(
    config: &Path,
    kind: FmuKind,
    binary: &Path,
    out: &Path,
) -> Result<Written, PackageError> {
    let name = config.display().to_string();
    let base = config.parent().map(Path::to_path_buf).unwrap_or_default();
    write_fmu_of(read_document(config)?, &base, &name, kind, binary, out)
}

/// [`write_fmu`] of a parsed configuration whose road profiles are found relative to `base`;
/// `source_name` labels its errors.
pub fn write_fmu_of(
    root: Node,
    base: &Path,
    source_name: &str,
    kind: FmuKind,
    binary: &Path,
    out: &Path,
) -> Result<Written, PackageError> {
    let mut root = root;
    // Validate as written first, so that errors name the user's own file and lines.
    Setup::from_node_in(root.clone(), base, source_name)?;
    for group in STUDY_GROUPS {
        root.take(group);
    }
    let mut resources: Vec<(String, Vec<u8>)> = Vec::new();
    if let Some(file) = road_file(&root) {
        let source = base.join(&file);
        let bytes = fs::read(&source)
            .map_err(|e| PackageError::File(format!("cannot read {}: {e}", source.display())))?;
        let copied = format!(
            "road-{}",
            Path::new(&file)
                .file_name()
                .map(|n| n.to_string_lossy().into_owned())
                .unwrap_or_else(|| "profile".into())
        );
        set_road_file(&mut root, &copied);
        resources.push((copied, bytes));
    }
    let document = serde_json::to_string_pretty(&root.to_json())
        .map_err(|e| PackageError::File(format!("cannot write the configuration: {e}")))?;
    resources.push((RESOURCES_CONFIG.to_owned(), document.into_bytes()));
    let library = fs::read(binary).map_err(|e| {
        PackageError::File(format!(
            "cannot read the FMU's binary {}: {e}",
            binary.display()
        ))
    })?;
    // The setup exactly as the binary will load it: from the resources folder.
    let staging = Staging::new(&resources)?;
    let setup = Setup::from_file(&resources_config(staging.path()))?;
    let description = model_description(&setup, kind);
    let variables = Variables::of(&setup);
    let written = Written {
        path: out.to_path_buf(),
        variables: variables.all().len(),
        parameters: setup.parameters.len(),
        external_road: setup.external_road,
    };
    let mut entries: Vec<(String, Vec<u8>)> = vec![
        ("modelDescription.xml".into(), description.into_bytes()),
        (format!("binaries/linux64/{MODEL_IDENTIFIER}.so"), library),
    ];
    entries.extend(
        resources
            .into_iter()
            .map(|(name, bytes)| (format!("resources/{name}"), bytes)),
    );
    write_archive(out, &entries)?;
    Ok(written)
}

/// The road's `file`, when the road reads one (a profile or a CRG surface).
fn road_file(root: &Node) -> Option<String> {
    match &root.get("road")?.get("file")?.value {
        Value::Str(file) => Some(file.clone()),
        _ => None,
    }
}

fn set_road_file(root: &mut Node, file: &str) {
    if let Some(slot) = root.get_mut("road").and_then(|road| road.get_mut("file")) {
        slot.value = Value::Str(file.to_owned());
    }
}

/// A folder of its own under the system's temporary folder, removed when dropped.
struct Staging(PathBuf);

impl Staging {
    fn new(files: &[(String, Vec<u8>)]) -> Result<Self, PackageError> {
        let cannot = |e: std::io::Error| PackageError::File(format!("cannot stage the FMU: {e}"));
        let mut path;
        let mut attempt = 0u32;
        loop {
            path =
                std::env::temp_dir().join(format!("halfcar-fmu-{}-{attempt}", std::process::id()));
            match fs::create_dir(&path) {
                Ok(()) => break,
                Err(e) if e.kind() == std::io::ErrorKind::AlreadyExists && attempt < 1000 => {
                    attempt += 1
                }
                Err(e) => return Err(cannot(e)),
            }
        }
        let staging = Staging(path);
        for (name, bytes) in files {
            fs::write(staging.0.join(name), bytes).map_err(cannot)?;
        }
        Ok(staging)
    }

    fn path(&self) -> &Path {
        &self.0
    }
}

impl Drop for Staging {
    fn drop(&mut self) {
        let _ = fs::remove_dir_all(&self.0);
    }
}

/// Writes the zip archive of `entries` to `out` by way of a temporary file beside it.
fn write_archive(out: &Path, entries: &[(String, Vec<u8>)]) -> Result<(), PackageError> {
    let cannot = |e: String| PackageError::File(format!("cannot write {}: {e}", out.display()));
    let partial = out.with_extension("fmu.partial");
    let result = (|| -> Result<(), String> {
        let file = fs::File::create(&partial).map_err(|e| e.to_string())?;
        let mut zip = ZipWriter::new(file);
        for (name, bytes) in entries {
            let options = SimpleFileOptions::default()
                .compression_method(CompressionMethod::Deflated)
                .unix_permissions(if name.ends_with(".so") { 0o755 } else { 0o644 });
            zip.start_file(name.as_str(), options)
                .map_err(|e| e.to_string())?;
            zip.write_all(bytes).map_err(|e| e.to_string())?;
        }
        let file = zip.finish().map_err(|e| e.to_string())?;
        file.sync_all().map_err(|e| e.to_string())?;
        fs::rename(&partial, out).map_err(|e| e.to_string())
    })();
    if let Err(e) = result {
        let _ = fs::remove_file(&partial);
        return Err(cannot(e));
    }
    Ok(())
}

/// The folder a `file:` URI names (`file:///a/b`, `file://localhost/a/b`, `file:/a/b`, with
/// `%20` and the like decoded); a plain absolute path is taken as it is.
pub fn uri_to_path(uri: &str) -> Result<PathBuf, String> {
    let rest = if let Some(rest) = uri.strip_prefix("file://") {
        let rest = rest.strip_prefix("localhost").unwrap_or(rest);
        if !rest.starts_with('/') {
            return Err(format!(
                "fmuResourceLocation {uri} names a host; only local files are read"
            ));
        }
        rest
    } else if let Some(rest) = uri.strip_prefix("file:") {
        rest
    } else if uri.starts_with('/') {
        uri
    } else {
        return Err(format!(
            "fmuResourceLocation {uri} is not a file: URI of the FMU's resources folder"
        ));
    };
    let bytes = rest.as_bytes();
    let mut decoded = Vec::with_capacity(bytes.len());
    let mut i = 0;
    while i < bytes.len() {
        if bytes[i] == b'%' && i + 2 < bytes.len() {
            let hex = std::str::from_utf8(&bytes[i + 1..i + 3]).ok();
            if let Some(b) = hex.and_then(|h| u8::from_str_radix(h, 16).ok()) {
                decoded.push(b);
                i += 3;
                continue;
            }
        }
        decoded.push(bytes[i]);
        i += 1;
    }
    let path = String::from_utf8(decoded)
        .map_err(|_| format!("fmuResourceLocation {uri} is not UTF-8 once decoded"))?;
    Ok(PathBuf::from(path))
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn file_uris_become_paths() {
        assert_eq!(
            uri_to_path("file:///tmp/a%20b/resources").unwrap(),
            PathBuf::from("/tmp/a b/resources")
        );
        assert_eq!(
            uri_to_path("file://localhost/x").unwrap(),
            PathBuf::from("/x")
        );
        assert_eq!(uri_to_path("file:/x/y/").unwrap(), PathBuf::from("/x/y/"));
        assert_eq!(uri_to_path("/plain").unwrap(), PathBuf::from("/plain"));
        assert_eq!(uri_to_path("file:///50%").unwrap(), PathBuf::from("/50%"));
        assert!(uri_to_path("http://example/x").is_err());
        assert!(uri_to_path("file://server/share").is_err());
    }

    #[test]
    fn an_fmu_holds_its_description_binary_and_configuration() {
        let dir = tempfile::tempdir().unwrap();
        let config = dir.path().join("car.yaml");
        fs::write(
            dir.path().join("bumps.csv"),
            "x_m,height_m\n0,0\n5,0.02\n10,0\n20,0\n",
        )
        .unwrap();
        fs::write(
            &config,
            "speed_kmh: 40\nroad: {kind: profile, file: bumps.csv}\noutput: {dir: elsewhere}\n",
        )
        .unwrap();
        let binary = dir.path().join("lib.so");
        fs::write(&binary, b"\x7fELF stand-in").unwrap();
        let out = dir.path().join("car.fmu");
        let written = write_fmu(&config, FmuKind::Both, &binary, &out).unwrap();
        assert!(!written.external_road);
        let mut archive = zip::ZipArchive::new(fs::File::open(&out).unwrap()).unwrap();
        let mut names: Vec<String> = archive.file_names().map(str::to_owned).collect();
        names.sort();
        assert_eq!(
            names,
            [
                "binaries/linux64/halfcar.so",
                "modelDescription.xml",
                "resources/halfcar.yaml",
                "resources/road-bumps.csv"
            ]
        );
        let mut text = String::new();
        std::io::Read::read_to_string(
            &mut archive.by_name("resources/halfcar.yaml").unwrap(),
            &mut text,
        )
        .unwrap();
        assert!(
            text.contains("road-bumps.csv") && !text.contains("elsewhere"),
            "{text}"
        );
        assert!(!dir.path().join("car.fmu.partial").exists());
        // A bad configuration writes nothing.
        fs::write(&config, "speed_kmh: -4\n").unwrap();
        let bad = dir.path().join("bad.fmu");
        assert!(matches!(
            write_fmu(&config, FmuKind::Both, &binary, &bad),
            Err(PackageError::Config(_))
        ));
        assert!(!bad.exists());
    }
}
