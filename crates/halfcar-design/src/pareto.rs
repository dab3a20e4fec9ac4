//! The feasible designs no other feasible design beats in every objective, and the area a
//! two-objective front dominates.

use crate::evaluate::Evaluated;

/// Whether `a` dominates `b`: no worse in every objective and better in one.
pub fn dominates(a: &[f64], b: &[f64]) -> bool {
    a.iter().zip(b).all(|(x, y)| x <= y) && a.iter().zip(b).any(|(x, y)| x < y)
}

/// The objectives of a design that rode, every one known.
fn objectives(design: &Evaluated) -> Option<Vec<f64>> {
    design.objectives.iter().copied().collect()
}

/// The indices into `designs` of the feasible, non-dominated ones, in their order; of designs with
/// identical objectives only the first.
pub fn front(designs: &[Evaluated]) -> Vec<usize> {
    let feasible: Vec<(usize, Vec<f64>)> = designs
        .iter()
        .enumerate()
        .filter(|(_, d)| d.feasible)
        .filter_map(|(i, d)| Some((i, objectives(d)?)))
        .collect();
    feasible
        .iter()
        .enumerate()
        .filter(|(k, (_, f))| {
            !feasible
                .iter()
                .enumerate()
                .any(|(j, (_, g))| dominates(g, f) || (j < *k && g == f))
        })
        .map(|(_, (i, _))| *i)
        .collect()
}

/// The area two-objective points dominate up to `reference` (each point's objectives below it):
/// the hypervolume of a front in two dimensions.
pub fn hypervolume_2d(points: &[[f64; 2]], reference: [f64; 2]) -> f64 {
    let mut inside: Vec<[f64; 2]> = points
        .iter()
        .copied()
        .filter(|p| p[0] < reference[0] && p[1] < reference[1])
        .collect();
    inside.sort_by(|a, b| a[0].total_cmp(&b[0]).then(a[1].total_cmp(&b[1])));
    let mut area = 0.0;
    let mut ceiling = reference[1];
    for p in inside {
        if p[1] < ceiling {
            area += (reference[0] - p[0]) * (ceiling - p[1]);
            ceiling = p[1];
        }
    }
    area
}

#[cfg(test)]
mod tests {
    use super::*;

    fn design(f: [f64; 2], feasible: bool) -> Evaluated {
        Evaluated {
            values: vec![f[0]],
            objectives: vec![Some(f[0]), Some(f[1])],
            constraints: vec![],
            feasible,
            failed_cases: 0,
            generation: 0,
            first_failure: None,
        }
    }

    #[test]
    fn the_front_keeps_the_feasible_non_dominated_designs_once() {
        let designs = [
            design([1.0, 3.0], true),
            design([2.0, 2.0], true),
            design([2.0, 2.5], true),  // dominated by the second
            design([0.5, 0.5], false), // infeasible
            design([3.0, 1.0], true),
            design([2.0, 2.0], true), // a repeat
        ];
        assert_eq!(front(&designs), [0, 1, 4]);
    }

    #[test]
    fn the_hypervolume_of_a_staircase_is_its_area() {
        // Squares of the staircase (1,3), (2,2), (3,1) under the reference (4, 4): 3·1 + 2·1 + 1·1.
        let area = hypervolume_2d(
            &[[2.0, 2.0], [1.0, 3.0], [3.0, 1.0], [3.5, 3.5]],
            [4.0, 4.0],
        );
        assert_eq!(area, 3.0 + 2.0 + 1.0);
        assert_eq!(hypervolume_2d(&[[5.0, 0.0]], [4.0, 4.0]), 0.0);
    }
}
