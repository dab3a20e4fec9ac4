//! The part of a sweep that some question depends on: the combinations of only the swept keys it
//! reads (the road's keys for a road's description, the vehicle's and the model's for the modes
//! and the equilibrium), each answered once for all the cases that share it.

use halfcar_core::grid::Grid;

use crate::config::Study;

/// The swept keys a question depends on, and their combinations (the last key fastest).
#[derive(Clone, Debug, PartialEq)]
pub struct SubSweep {
    /// The study's axes that are kept, in axis order.
    pub axes: Vec<usize>,
    /// Their combinations.
    pub grid: Grid,
}

impl SubSweep {
    /// The axes of `study` whose key `depends` on, in axis order.
    pub fn of(study: &Study, depends: impl Fn(&str) -> bool) -> Self {
        let axes: Vec<usize> = (0..study.axes().len())
            .filter(|&a| study.axes()[a].members().any(|m| depends(&m.key)))
            .collect();
        let grid = Grid::new(axes.iter().map(|&a| study.axes()[a].values.len()).collect());
        Self { axes, grid }
    }

    /// How many combinations there are (1 when none of the keys is swept).
    pub fn len(&self) -> usize {
        self.grid.len()
    }

    /// Whether there is none (never: a study has at least one case).
    pub fn is_empty(&self) -> bool {
        self.grid.is_empty()
    }

    /// The first case of the study with combination `r` (every other swept key at its first value).
    pub fn case_of(&self, study: &Study, r: usize) -> usize {
        let picked = self.grid.unravel(r);
        let mut index = vec![0; study.axes().len()];
        for (&axis, &i) in self.axes.iter().zip(&picked) {
            index[axis] = i;
        }
        study.grid().ravel(&index)
    }

    /// The combination case `flat` has.
    pub fn combination_of(&self, study: &Study, flat: usize) -> usize {
        let index = study.grid().unravel(flat);
        self.grid
            .ravel(&self.axes.iter().map(|&a| index[a]).collect::<Vec<_>>())
    }

    /// The kept keys (with those zipped with them) and their labels in combination `r`.
    pub fn labels(&self, study: &Study, r: usize) -> Vec<(String, String)> {
        self.axes
            .iter()
            .zip(self.grid.unravel(r))
            .flat_map(|(&a, i)| {
                study.axes()[a]
                    .members()
                    .map(move |m| (m.key.clone(), m.labels[i].clone()))
            })
            .collect()
    }
}

/// Whether the swept key `key` changes the vehicle or the model: all that the static equilibrium
/// and the modes depend on (the road, speed, solver and metrics do not).
pub fn is_vehicle_key(key: &str) -> bool {
    key.starts_with("vehicle.") || key.starts_with("model.")
}
