//! On the model's linear limit the spectrum and the time domain are the same integral (their RMS
//! agree within half a percent on long roads), so a Sobol study of either path must rank and size
//! the factors alike (measured: within 0.003 on a 1 km class C road); and a road's seed is a
//! factor the spectrum cannot see (every realisation has the class's spectrum) while the time
//! domain does, a little.

use halfcar_core::sweep::Control;
use halfcar_design::sensitivity::{analyse, ride, samples, Analysis, SensitivitySettings};
use halfcar_study::Study;

fn indices(solver: &str, factors: &str, n: usize) -> Vec<(Vec<f64>, Vec<f64>)> {
    let text = format!(
        "model: {{seat_offset: signed, motor_unbalance: false, nonlinear: false}}\n\
         road: {{kind: iso8608, class: C, length_m: 1000}}\nspeed_kmh: 60\n\
         solver: {{{solver}}}\nmetrics: {{iso2631: true}}\n\
         sensitivity:\n  method: sobol\n  samples: {n}\n  bootstrap: 0\n  factors:\n{factors}  \
         outputs: [seat_acc_wk_rms_m_s2, front_tire_load_rms_ratio]\n"
    );
    let study = Study::from_yaml(&text, "linear-limit").unwrap();
    let settings = SensitivitySettings::of(&study).unwrap();
    let drawn = samples(&settings);
    let done = ride(
        &study,
        &settings,
        &drawn,
        Vec::new(),
        &Control::new(),
        &|| {},
        &|_| {},
    );
    let Analysis::Sobol(per_output) = analyse(&settings, &drawn, &done.evaluated) else {
        panic!("a Sobol study");
    };
    per_output
        .into_iter()
        .map(|s| {
            let s = s.expect("every sample rode");
            (s.s1, s.st)
        })
        .collect()
}

#[test]
fn on_the_linear_model_the_spectral_and_time_domain_indices_agree() {
    let factors = "    vehicle.battery.position_m: {min: 0.0, max: 2.7}\n    \
                   vehicle.front.suspension.damper.linear: {min: 2800, max: 4400}\n    \
                   vehicle.front.tire.spring.linear: {min: 252000, max: 308000}\n";
    let spectral = indices("method: spectral", factors, 32);
    let time = indices("method: dopri5, rtol: 1.0e-7", factors, 32);
    let mut worst = 0.0f64;
    for ((s1_s, st_s), (s1_t, st_t)) in spectral.iter().zip(&time) {
        for j in 0..3 {
            println!(
                "factor {j}: S1 {:.4} / {:.4}, ST {:.4} / {:.4} (spectral / time domain)",
                s1_s[j], s1_t[j], st_s[j], st_t[j]
            );
            worst = worst
                .max((s1_s[j] - s1_t[j]).abs())
                .max((st_s[j] - st_t[j]).abs());
        }
    }
    println!("worst difference {worst:.4}");
    assert!(worst < 0.01, "worst difference {worst:.4}");
}

#[test]
fn a_roads_seed_is_a_factor_the_spectrum_cannot_see_and_that_barely_moves_the_time_domain() {
    // Every realisation of a class carries the class's variance exactly (its harmonics are
    // orthogonal over the road), so on a 1 km road the seed moves the ride by what the phases
    // alone do: a share of the variance that is not zero, but small beside the battery's.
    let factors = "    vehicle.battery.position_m: {min: 0.0, max: 2.7}\n    \
                   road.seed: {realisations: 8}\n";
    for (s1, st) in indices("method: spectral", factors, 16) {
        assert_eq!((s1[1], st[1]), (0.0, 0.0), "the seed under the spectrum");
        assert!(st[0] > 0.99);
    }
    for (_, st) in indices("method: dopri5", factors, 16) {
        assert!(
            st[1] > 0.0 && st[1] < 0.01,
            "the seed in the time domain: ST {}",
            st[1]
        );
    }
}
