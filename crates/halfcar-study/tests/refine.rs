//! The refinement of many scenarios in one run: each scenario's refined optimum is exactly what
//! refining it alone gives, on one thread or two (the searches share threads, never answers).

use halfcar_core::ode::Stop;
use halfcar_core::simulate::simulate;
use halfcar_study::refine::{refine, Refined};
use halfcar_study::Study;

const POSITIONS_M: [f64; 6] = [0.6, 0.9, 1.2, 1.5, 1.8, 2.1];

fn study(amplitudes_m: &str, wavelengths_m: &str) -> Study {
    let yaml = format!(
        "road: {{kind: sine, amplitude_m: {amplitudes_m}, wavelength_m: {wavelengths_m}, length_m: 8.0}}\n\
         speed_kmh: 50.0\n\
         vehicle: {{battery: {{position_m: {POSITIONS_M:?}}}}}\n\
         model: {{seat_offset: signed, motor_unbalance: false}}\n\
         solver: {{method: dopri5, rtol: 1.0e-6, atol: 1.0e-9}}\n"
    );
    Study::from_yaml(&yaml, "refine.yaml").unwrap()
}

/// The refined optima of `study` after its sweep, on `threads` threads.
fn refined(study: &Study, threads: usize) -> Vec<Option<Refined>> {
    let rms: Vec<Option<f64>> = (0..study.case_count())
        .map(|i| Some(simulate(&study.case(i)).ok()?.metrics.seat_acc_rms_m_s2))
        .collect();
    refine(study, &rms, Some(threads), Stop::NEVER)
}

#[test]
fn scenarios_refined_together_find_exactly_what_each_finds_alone() {
    let amplitudes = [0.01, 0.04];
    let wavelengths = [0.5, 1.0, 3.0];
    let together = study(&format!("{amplitudes:?}"), &format!("{wavelengths:?}"));
    let all = refined(&together, 2);
    assert_eq!(all, refined(&together, 1));
    assert_eq!(all.len(), amplitudes.len() * wavelengths.len());
    let mut moved = 0;
    for (a, amplitude) in amplitudes.iter().enumerate() {
        for (w, wavelength) in wavelengths.iter().enumerate() {
            let alone = refined(&study(&amplitude.to_string(), &wavelength.to_string()), 1);
            let line = all[a * wavelengths.len() + w];
            assert_eq!(alone, vec![line], "A = {amplitude} m, λ = {wavelength} m");
            let found = line.expect("a refined optimum");
            moved += usize::from(!POSITIONS_M.contains(&found.position_m));
        }
    }
    // The searches did search: optima between the grid's points.
    assert!(moved >= 3, "{all:?}");
}
