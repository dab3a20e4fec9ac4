//! A Cartesian sweep as a row-major grid (last axis fastest), and the reductions a battery study asks
//! of it: the best value along one axis, and the mean over another.

/// The shape of a Cartesian sweep: one length per axis, the last axis varying fastest.
#[derive(Clone, Debug, PartialEq, Eq)]
pub struct Grid {
    lengths: Vec<usize>,
}

impl Grid {
    /// A grid with the given axis lengths (sweep order).
    pub fn new(lengths: Vec<usize>) -> Self {
        Self { lengths }
    }

    /// The axis lengths.
    pub fn lengths(&self) -> &[usize] {
        &self.lengths
    }

    /// Number of points: the product of the lengths (1 for no axes).
    pub fn len(&self) -> usize {
        self.lengths.iter().product()
    }

    /// `true` when some axis is empty.
    pub fn is_empty(&self) -> bool {
        self.len() == 0
    }

    /// The per-axis indices of flat point `flat`.
    pub fn unravel(&self, mut flat: usize) -> Vec<usize> {
        let mut index = vec![0; self.lengths.len()];
        for (axis, &n) in self.lengths.iter().enumerate().rev() {
            index[axis] = flat % n;
            flat /= n;
        }
        index
    }

    /// The flat index of per-axis indices `index`.
    pub fn ravel(&self, index: &[usize]) -> usize {
        index
            .iter()
            .zip(&self.lengths)
            .fold(0, |flat, (&i, &n)| flat * n + i)
    }

    /// The grid with `axis` removed.
    pub fn without(&self, axis: usize) -> Grid {
        let mut lengths = self.lengths.clone();
        lengths.remove(axis);
        Grid { lengths }
    }

    /// For every point of the grid without `axis` (in its own row-major order), the flat indices of
    /// this grid's points along `axis`.
    pub fn lines_along(&self, axis: usize) -> Vec<Vec<usize>> {
        let rest = self.without(axis);
        (0..rest.len())
            .map(|r| {
                let mut index = rest.unravel(r);
                index.insert(axis, 0);
                (0..self.lengths[axis])
                    .map(|i| {
                        index[axis] = i;
                        self.ravel(&index)
                    })
                    .collect()
            })
            .collect()
    }
}

/// The lowest of the present values and its position (the first one on a tie); `None` when no value
/// is present. A missing value is a failed case and never wins.
pub fn argmin(values: &[Option<f64>]) -> Option<(usize, f64)> {
    values
        .iter()
        .enumerate()
        .filter_map(|(i, v)| v.map(|v| (i, v)))
        .fold(None, |best: Option<(usize, f64)>, (i, v)| match best {
            Some((_, b)) if b <= v => best,
            _ => Some((i, v)),
        })
}

/// The arithmetic mean, or `None` when any value is missing (a mean with a failed case in it would
/// not compare with the others).
pub fn mean(values: &[Option<f64>]) -> Option<f64> {
    let mut sum = 0.0;
    for v in values {
        sum += (*v)?;
    }
    if values.is_empty() {
        None
    } else {
        Some(sum / values.len() as f64)
    }
}

/// Reduces `axis` out of `values` (one per grid point) by the mean along it.
pub fn mean_along(grid: &Grid, axis: usize, values: &[Option<f64>]) -> Vec<Option<f64>> {
    grid.lines_along(axis)
        .iter()
        .map(|line| mean(&line.iter().map(|&i| values[i]).collect::<Vec<_>>()))
        .collect()
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn ravel_inverts_unravel_with_the_last_axis_fastest() {
        let g = Grid::new(vec![3, 4, 2]);
        assert_eq!(g.len(), 24);
        assert_eq!(g.unravel(1), vec![0, 0, 1]);
        assert_eq!(g.unravel(2), vec![0, 1, 0]);
        for k in 0..24 {
            assert_eq!(g.ravel(&g.unravel(k)), k);
        }
    }

    #[test]
    fn lines_along_the_middle_axis_step_by_the_last_length() {
        let g = Grid::new(vec![2, 3, 2]);
        let lines = g.lines_along(1);
        assert_eq!(lines.len(), 4);
        assert_eq!(lines[0], vec![0, 2, 4]);
        assert_eq!(lines[1], vec![1, 3, 5]);
        assert_eq!(lines[3], vec![7, 9, 11]);
    }

    #[test]
    fn argmin_skips_failures_and_keeps_the_first_tie() {
        assert_eq!(
            argmin(&[Some(2.0), None, Some(1.0), Some(1.0)]),
            Some((2, 1.0))
        );
        assert_eq!(argmin(&[None, None]), None);
        assert_eq!(mean(&[Some(1.0), Some(3.0)]), Some(2.0));
        assert_eq!(mean(&[Some(1.0), None]), None);
    }
}
