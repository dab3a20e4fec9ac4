//! A robust design rides every design over the same uncertain samples, and its objective is the
//! statistic of what each sample gives: checked against the same samples ridden one by one as
//! plain designs (the uncertain key then a variable of its own).

use halfcar_core::sweep::Control;
use halfcar_design::sensitivity::uncertainty::percentile;
use halfcar_design::{evaluate, DesignSettings, Statistic};
use halfcar_study::Study;

const BASE: &str = "\
model: {seat_offset: signed, motor_unbalance: true}
road: {kind: iso8608, class: C, length_m: 300}
speed_kmh: 60
solver: {method: spectral}
metrics: {iso2631: true}
";

fn study(robust: &str) -> Study {
    let text = format!(
        "{BASE}design:\n  variables: {{vehicle.battery.position_m: {{min: 0.0, max: 2.7}}}}\n  \
         objectives: [seat_acc_wk_rms_m_s2]\n  \
         constraints: {{front_tire_load_rms_ratio: {{max: 0.15}}, rear_tire_load_rms_ratio: {{min: 0.01}}}}\n  \
         seed: 3\n  uncertain:\n    vehicle.chassis.mass_kg: {{distribution: normal, mean: 725, sd: 40}}\n    \
         vehicle.front.suspension.damper.linear: {{min: 2800, max: 4400}}\n{robust}"
    );
    Study::from_yaml(&text, "robust").unwrap()
}

#[test]
fn a_robust_objective_is_the_statistic_of_the_same_samples_ridden_one_by_one() {
    for (statistic, name) in [
        (Statistic::Mean, "mean"),
        (Statistic::P90, "p90"),
        (Statistic::P95, "p95"),
    ] {
        let study = study(&format!("  robust: {{samples: 16, statistic: {name}}}\n"));
        let settings = DesignSettings::of(&study).unwrap();
        let robust = settings.robust.clone().unwrap();
        assert_eq!((robust.samples, robust.statistic), (16, statistic));
        let designs = vec![vec![0.4], vec![1.9]];
        let found = evaluate(&study, &settings, &designs, 0, &Control::new(), &|| {});

        // The same samples as plain designs of three variables.
        let mut plain = settings.clone();
        plain.robust = None;
        let mut widened = DesignSettings::of(&study).unwrap().variables;
        for f in &robust.factors {
            let (min, max) = f.law.extremes();
            let mut v = widened[0].clone();
            (v.key, v.path, v.min, v.max) = (f.key.clone(), f.path.clone(), min, max);
            widened.push(v);
        }
        plain.variables = widened;
        let uncertain = robust.sample_values();
        for (design, robust_design) in designs.iter().zip(&found) {
            let robust_design = robust_design.as_ref().unwrap();
            let each: Vec<Vec<f64>> = uncertain
                .iter()
                .map(|u| design.iter().chain(u).copied().collect())
                .collect();
            let ridden: Vec<_> = evaluate(&study, &plain, &each, 0, &Control::new(), &|| {})
                .into_iter()
                .map(Option::unwrap)
                .collect();
            let column = |f: &dyn Fn(&halfcar_design::Evaluated) -> f64| -> Vec<f64> {
                let mut v: Vec<f64> = ridden.iter().map(f).collect();
                v.sort_by(f64::total_cmp);
                v
            };
            let objective = column(&|e| e.objectives[0].unwrap());
            let front = column(&|e| e.constraints[0].unwrap());
            let rear = column(&|e| e.constraints[1].unwrap());
            let expected = |values: &[f64], upper: bool| match statistic {
                Statistic::Mean => values.iter().sum::<f64>() / values.len() as f64,
                Statistic::P90 => percentile(values, if upper { 90.0 } else { 10.0 }),
                Statistic::P95 => percentile(values, if upper { 95.0 } else { 5.0 }),
            };
            let close = |a: f64, b: f64| (a - b).abs() <= 1e-14 * b.abs();
            assert!(close(
                robust_design.objectives[0].unwrap(),
                expected(&objective, true)
            ));
            assert!(close(
                robust_design.constraints[0].unwrap(),
                expected(&front, true)
            ));
            assert!(close(
                robust_design.constraints[1].unwrap(),
                expected(&rear, false)
            ));
            let holds = robust_design.constraints[0].unwrap() <= 0.15
                && robust_design.constraints[1].unwrap() >= 0.01;
            assert_eq!(robust_design.feasible, holds);
        }
    }
    // The statistics of one set of values order as they should.
    let v = [3.0, 1.0, 2.0, 5.0, 4.0];
    assert!(Statistic::P95.of(&v, true) > Statistic::P90.of(&v, true));
    assert!(Statistic::P95.of(&v, false) < Statistic::P90.of(&v, false));
}

#[test]
fn the_uncertain_samples_spread_as_their_distributions_and_are_common_to_every_design() {
    let study = study("  robust: {samples: 512}\n");
    let robust = DesignSettings::of(&study).unwrap().robust.unwrap();
    let values = robust.sample_values();
    assert_eq!(values, robust.sample_values());
    let mass: Vec<f64> = values.iter().map(|v| v[0]).collect();
    let mean = mass.iter().sum::<f64>() / mass.len() as f64;
    let sd =
        (mass.iter().map(|m| (m - mean).powi(2)).sum::<f64>() / (mass.len() - 1) as f64).sqrt();
    assert!(
        (mean - 725.0).abs() < 1.0 && (sd - 40.0).abs() < 1.5,
        "{mean} {sd}"
    );
}

#[test]
fn a_robust_group_without_uncertainty_or_with_a_variable_uncertain_is_refused() {
    let text = format!(
        "{BASE}design:\n  variables: {{vehicle.battery.position_m: {{min: 0.0, max: 2.7}}}}\n  objectives: [seat_acc_wk_rms_m_s2]\n  robust: {{samples: 8}}\n"
    );
    let e = DesignSettings::of(&Study::from_yaml(&text, "r").unwrap()).unwrap_err();
    assert_eq!(e.path, "design.robust");
    let text = format!(
        "{BASE}design:\n  variables: {{vehicle.battery.position_m: {{min: 0.0, max: 2.7}}}}\n  objectives: [seat_acc_wk_rms_m_s2]\n  uncertain: {{vehicle.battery.position_m: {{min: 0.5, max: 1.0}}}}\n"
    );
    let e = DesignSettings::of(&Study::from_yaml(&text, "r").unwrap()).unwrap_err();
    assert_eq!(e.path, "design.uncertain.vehicle.battery.position_m");
    assert!(e.message.contains("is a design variable"), "{}", e.message);
}
