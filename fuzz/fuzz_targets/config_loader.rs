//! The configuration loader must never panic, whatever the bytes: every input is either a study or
//! a `ConfigError` that names where it went wrong.
#![no_main]

use libfuzzer_sys::fuzz_target;

fuzz_target!(|data: &[u8]| {
    if let Ok(text) = std::str::from_utf8(data) {
        match halfcar_study::Study::from_yaml(text, "fuzz.yaml") {
            Ok(study) => assert!(study.case_count() > 0),
            Err(e) => assert!(!e.to_string().is_empty()),
        }
    }
});
