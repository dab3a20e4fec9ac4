//! The spectral method against the time domain on long ISO 8608 roads, and the realisations'
//! variance: every seed carries its class exactly.

use halfcar_core::road::random::N0;
use halfcar_core::sweep::run_all;
use halfcar_core::{simulate, Case, Iso8608Road, Method, Outcome, Road};

/// A realisation's mean square over its own length: its nodes are a uniform grid over one period.
fn mean_square(road: &Iso8608Road) -> f64 {
    let table = road.tabulate(0.01);
    let nodes = (road.length_m / 0.01).round() as usize;
    let dx = road.length_m / nodes as f64;
    // Nodes 1 … N: one period (node N is node 0 again; the table is level before x = 0).
    let heights: Vec<f64> = (1..=nodes).map(|k| table.at(k as f64 * dx).0).collect();
    let mean = heights.iter().sum::<f64>() / nodes as f64;
    heights.iter().map(|h| (h - mean).powi(2)).sum::<f64>() / nodes as f64
}

fn band_variance(road: &Iso8608Road) -> f64 {
    road.gd_n0().unwrap()
        * N0
        * N0
        * (1.0 / road.band_min_cycles_per_m - 1.0 / road.band_max_cycles_per_m)
}

#[test]
fn every_seed_of_a_300_m_class_c_road_carries_the_class_variance() {
    // The realisation itself (no fade-in): its harmonics are orthogonal over the road, so its mean
    // square is the band's to rounding, whatever the seed.
    for seed in 1..=10 {
        let road = Iso8608Road {
            class: "C".into(),
            seed,
            length_m: 300.0,
            fade_in_m: 0.0,
            ..Iso8608Road::default()
        };
        let (measured, expected) = (mean_square(&road), band_variance(&road));
        assert!(
            (measured / expected - 1.0).abs() < 1e-9,
            "seed {seed}: {measured:e} m² against {expected:e} m²"
        );
    }
}

/// The metrics the spectral method gives, by name, from an outcome.
fn spectral_metrics(o: &Outcome) -> [(&'static str, f64); 7] {
    let c = &o.metrics.chassis;
    [
        ("seat_acc_rms", o.metrics.seat_acc_rms_m_s2),
        (
            "seat_acc_wk_rms",
            o.metrics.comfort.map_or(f64::NAN, |c| c.wk_rms_m_s2),
        ),
        ("body_pitch_acc_rms", c.body_pitch_acc_rms_rad_s2),
        (
            "front_suspension_travel_rms",
            c.front_suspension_travel_rms_m,
        ),
        ("rear_suspension_travel_rms", c.rear_suspension_travel_rms_m),
        ("front_tire_load_rms_ratio", c.front_tire_load_rms_ratio),
        ("rear_tire_load_rms_ratio", c.rear_tire_load_rms_ratio),
    ]
}

/// The largest relative difference between the time domain and the spectrum over 10 km roads of
/// classes A and C, four battery positions and two speeds, under tyres with a patch of
/// `footprint_m` (0: a point), printed case by case.
fn worst_gap(nonlinear: bool, motor_unbalance: bool, footprint_m: f64) -> f64 {
    let mut cases = Vec::new();
    for class in ["A", "C"] {
        for speed_kmh in [40.0, 90.0] {
            for position_m in [0.3, 1.1, 1.9, 2.7] {
                let mut case = Case {
                    speed_kmh,
                    road: Road::Iso8608(Iso8608Road {
                        class: class.into(),
                        length_m: 10_000.0,
                        ..Iso8608Road::default()
                    }),
                    ..Case::default()
                };
                case.vehicle.battery.position_m = position_m;
                case.model.nonlinear = nonlinear;
                case.model.motor_unbalance = motor_unbalance;
                case.vehicle.front.tire.footprint_m = footprint_m;
                case.vehicle.rear.tire.footprint_m = footprint_m;
                case.metrics.iso2631 = true;
                case.solver.method = Method::Dopri5;
                case.solver.rtol = 1e-7;
                case.validate().unwrap();
                cases.push(case);
            }
        }
    }
    let time_domain = run_all(&cases);
    let mut worst = 0.0_f64;
    for (case, ride) in cases.iter().zip(time_domain) {
        let ride = ride.unwrap();
        let mut by_spectrum = case.clone();
        by_spectrum.solver.method = Method::Spectral;
        let spectral = simulate(&by_spectrum).unwrap();
        let mut line = format!(
            "{} {:>3} km/h {:.1} m:",
            case.road.name().unwrap_or(match &case.road {
                Road::Iso8608(r) => r.class.as_str(),
                _ => "",
            }),
            case.speed_kmh,
            case.vehicle.battery.position_m
        );
        for ((name, t), (_, s)) in spectral_metrics(&ride)
            .iter()
            .zip(spectral_metrics(&spectral))
        {
            let gap = s / t - 1.0;
            worst = worst.max(gap.abs());
            line += &format!(" {name} {:+.2} %", 100.0 * gap);
        }
        println!("{line}");
    }
    println!(
        "{} model, unbalance {}: worst gap {:.2} %",
        if nonlinear { "nonlinear" } else { "linear" },
        if motor_unbalance { "on" } else { "off" },
        100.0 * worst
    );
    worst
}

#[test]
fn the_spectral_rms_is_the_nonlinear_time_domain_rms_within_two_percent() {
    // The road alone: with the motors' unbalance on, the cubic isolators and suspensions answer
    // the unbalance line differently from their tangents (up to 3.4 % in pitch on class A at
    // 90 km/h, where the road excites least) — the nonlinearity, which no linear method gives.
    let worst = worst_gap(true, false, 0.0);
    assert!(worst < 0.02, "worst gap {:.2} %", 100.0 * worst);
}

#[test]
fn on_the_linear_model_the_spectral_and_time_domain_rms_agree_within_half_a_percent() {
    // Road and unbalance together. What remains is the road's fade-in, the start from rest and
    // the rear axle's first τ on level ground: the spectrum and the linear ride are otherwise the
    // same integral.
    let worst = worst_gap(false, true, 0.0);
    assert!(worst < 0.005, "worst gap {:.2} %", 100.0 * worst);
}

#[test]
fn under_a_15_cm_patch_the_spectral_and_linear_time_domain_rms_agree_within_half_a_percent() {
    // The time domain rides the exact mean of the road over each patch; the spectrum multiplies
    // each tyre's input by the patch's sinc(f L / V). The two must meet as the point contact's do.
    let worst = worst_gap(false, true, 0.15);
    assert!(worst < 0.005, "worst gap {:.2} %", 100.0 * worst);
}
