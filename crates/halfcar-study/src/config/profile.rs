//! Reading measured roads: a CSV of `x_m,height_m` rows, or a cut of an OpenCRG surface.

use std::collections::BTreeMap;
use std::io::Read;
use std::path::{Path, PathBuf};
use std::sync::{Arc, Mutex};

use halfcar_core::road::profile::Stations;

use crate::crg::{self, Surface};
use crate::fingerprint::Fnv1a;
use crate::regular_file;

/// The most of a profile CSV read, bytes (some ten million stations).
pub const MAX_PROFILE_BYTES: u64 = 512 << 20;

/// The stations of the CSV at `path` (named `shown` in messages), or what is wrong with it.
pub fn read(path: &Path, shown: &str) -> Result<Stations, String> {
    let file = regular_file::open(path, &format!("the road profile {shown}"))?;
    // Through a limit, so that a device or a pipe named as the profile cannot exhaust memory; a
    // file cut there ends in a short row or an unfinished number, and is refused as such.
    let mut reader = csv::ReaderBuilder::new()
        .trim(csv::Trim::All)
        .from_reader(file.take(MAX_PROFILE_BYTES));
    let headers = reader
        .headers()
        .map_err(|e| format!("{shown}: {e}"))?
        .iter()
        .map(str::to_owned)
        .collect::<Vec<_>>();
    if headers != ["x_m", "height_m"] {
        // What the file has, shown printable and short: it may not be a CSV at all.
        let found: String = headers
            .join(",")
            .chars()
            .map(|c| if c.is_control() { '?' } else { c })
            .collect();
        let shown_found = if found.chars().count() > 60 {
            format!("{}…", found.chars().take(60).collect::<String>())
        } else {
            found
        };
        return Err(format!(
            "{shown}: the header must be `x_m,height_m`, not `{shown_found}`"
        ));
    }
    let mut rows = Vec::new();
    for (i, record) in reader.records().enumerate() {
        let record = record.map_err(|e| format!("{shown}, data row {}: {e}", i + 1))?;
        let number = |k: usize| -> Result<f64, String> {
            let text = record.get(k).unwrap_or("");
            text.parse::<f64>()
                .map_err(|_| format!("{shown}, data row {}: `{text}` is not a number", i + 1))
        };
        rows.push((number(0)?, number(1)?));
    }
    Stations::new(shown, &rows).map_err(|e| e.to_string())
}

/// Measured road profiles by file name (an OpenCRG cut by file name and offset), read on first
/// use and shared by every case (and every clone of the study) that names them.
#[derive(Clone, Debug, Default)]
pub(crate) struct Profiles {
    /// The folder relative file names are taken from.
    base: PathBuf,
    read: Arc<Mutex<BTreeMap<String, Arc<Stations>>>>,
    /// OpenCRG surfaces by file name: each read once, however many offsets are cut from it.
    surfaces: Arc<Mutex<BTreeMap<String, Arc<Surface>>>>,
}

impl Profiles {
    /// No profile read yet; relative file names are taken from `base`.
    pub(crate) fn new(base: &Path) -> Self {
        Self {
            base: base.to_path_buf(),
            read: Arc::default(),
            surfaces: Arc::default(),
        }
    }

    pub(crate) fn stations(&self, file: &str) -> Result<Arc<Stations>, String> {
        let mut cache = self
            .read
            .lock()
            .map_err(|_| "a profile reader panicked".to_owned())?;
        if let Some(stations) = cache.get(file) {
            return Ok(Arc::clone(stations));
        }
        let stations = Arc::new(read(&self.base.join(file), file)?);
        cache.insert(file.to_owned(), Arc::clone(&stations));
        Ok(stations)
    }

    /// The stations of the cut at lateral offset `v_m` of the OpenCRG surface in `file`.
    pub(crate) fn crg_cut(&self, file: &str, v_m: f64) -> Result<Arc<Stations>, String> {
        let key = format!("{file} @ v = {v_m:?} m");
        if let Some(stations) = self.lock_read()?.get(&key) {
            return Ok(Arc::clone(stations));
        }
        let surface = self.crg_surface(file)?;
        let stations = Arc::new(crg::cut_stations(&surface, v_m, file)?);
        self.lock_read()?.insert(key, Arc::clone(&stations));
        Ok(stations)
    }

    /// The OpenCRG surface in `file`, read on first use.
    pub(crate) fn crg_surface(&self, file: &str) -> Result<Arc<Surface>, String> {
        let mut surfaces = self
            .surfaces
            .lock()
            .map_err(|_| "an OpenCRG reader panicked".to_owned())?;
        if let Some(surface) = surfaces.get(file) {
            return Ok(Arc::clone(surface));
        }
        let surface = Arc::new(crg::read(&self.base.join(file), file)?);
        surfaces.insert(file.to_owned(), Arc::clone(&surface));
        Ok(surface)
    }

    fn lock_read(
        &self,
    ) -> Result<std::sync::MutexGuard<'_, BTreeMap<String, Arc<Stations>>>, String> {
        self.read
            .lock()
            .map_err(|_| "a profile reader panicked".to_owned())
    }

    /// Feeds every profile read so far (file name, positions and heights, bit for bit) to `hash`,
    /// in file-name order.
    pub(crate) fn feed(&self, hash: &mut Fnv1a) {
        let Ok(cache) = self.read.lock() else {
            return;
        };
        for (file, stations) in cache.iter() {
            hash.bytes(file.as_bytes());
            for (&x, &h) in stations.positions().iter().zip(stations.heights()) {
                hash.bytes(&x.to_bits().to_le_bytes());
                hash.bytes(&h.to_bits().to_le_bytes());
            }
        }
    }
}
