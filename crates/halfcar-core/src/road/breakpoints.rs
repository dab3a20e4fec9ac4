//! The instants where a road input's derivative jumps, merged where two sources meet.

/// Breakpoints closer than this fraction of their time are one breakpoint: two sources of kinks
/// (the front and the rear axle over stations that divide the wheelbase, an obstacle's end and a
/// profile station) that coincide up to the rounding of `x / V + τ` would otherwise ask the
/// integrator for a step of 1e-16 s between them. At 100 km/h it is 3 nm of road per second.
pub const BREAKPOINT_MERGE: f64 = 1e-9;

/// The breakpoints of `points` inside `(0, duration_s)`, sorted, with every cluster that lies
/// within [`BREAKPOINT_MERGE`] (relative) of its first point kept as that first point alone, and
/// any that close to the end dropped. Every source of breakpoints goes through here.
pub fn merged_breakpoints(mut points: Vec<f64>, duration_s: f64) -> Vec<f64> {
    let close = |a: f64, b: f64| (b - a).abs() <= BREAKPOINT_MERGE * a.abs().max(b.abs());
    points.retain(|&t| t > 0.0 && t < duration_s && !close(t, duration_s));
    points.sort_by(f64::total_cmp);
    // `dedup_by` compares each point with the last one kept, so a cluster keeps its first point.
    points.dedup_by(|later, kept| close(*kept, *later));
    points
}

#[cfg(test)]
mod tests {
    use std::sync::Arc;

    use super::*;
    use crate::road::profile::Stations;
    use crate::road::{ProfileRoad, Road, RoadSignal};

    #[test]
    fn breakpoints_that_coincide_up_to_rounding_are_one() {
        let merged = merged_breakpoints(vec![0.5, 0.2 + 1e-16, 0.2, 0.3, 0.3 + 1e-12, 0.9999], 1.0);
        assert_eq!(merged, vec![0.2, 0.3, 0.5, 0.9999]);
        // Close to the end of the road: the end itself is the breakpoint.
        assert_eq!(merged_breakpoints(vec![0.4, 1.0 - 1e-15], 1.0), vec![0.4]);
        // A real gap, however small in the road, stays two breakpoints.
        assert_eq!(merged_breakpoints(vec![0.2, 0.2 + 1e-6], 1.0).len(), 2);
    }

    #[test]
    fn a_profile_whose_stations_divide_the_wheelbase_has_no_breakpoint_pair_within_rounding() {
        let rows: Vec<(f64, f64)> = (0..=400).map(|i| (i as f64 * 0.05, 0.0)).collect();
        let road = Road::Profile(ProfileRoad {
            stations: Arc::new(Stations::new("p.csv", &rows).unwrap()),
            ..ProfileRoad::default()
        });
        let signal = RoadSignal::new(&road, 50.0 / 3.6, 2.7);
        let points = signal.breakpoints();
        let closest = points
            .windows(2)
            .map(|w| (w[1] - w[0]) / w[1])
            .fold(f64::INFINITY, f64::min);
        assert!(closest > BREAKPOINT_MERGE, "{closest:e}");
        // One breakpoint per station and axle, the coinciding pairs counted once.
        assert!(points.len() < 2 * rows.len() - 40, "{}", points.len());
    }
}
