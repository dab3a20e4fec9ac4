//! Every design evaluated, by its exact values: a search asks again for designs it has seen (NSGA-II
//! re-ranks its parents each generation, Brent's method may return to a point), and a resumed search
//! replays from the start, answered from here until it reaches what was never evaluated — so that
//! it continues exactly as an uninterrupted search would, for any thread count.

use std::collections::HashMap;

use crate::evaluate::Evaluated;

/// The evaluated designs, in the order first evaluated.
#[derive(Clone, Debug, Default)]
pub struct Memo {
    designs: Vec<Evaluated>,
    by_values: HashMap<Vec<u64>, usize>,
}

/// A design's identity: its values' bits.
pub(crate) fn key(values: &[f64]) -> Vec<u64> {
    // −0 and 0 are one design.
    values.iter().map(|&x| (x + 0.0).to_bits()).collect()
}

impl Memo {
    /// An empty memo.
    pub fn new() -> Self {
        Self::default()
    }

    /// A memo holding `designs` (read back from an interrupted search's `design.csv`, say); a
    /// design given twice is kept once.
    pub fn from_designs(designs: impl IntoIterator<Item = Evaluated>) -> Self {
        let mut memo = Self::new();
        for design in designs {
            memo.insert(design);
        }
        memo
    }

    /// What design `values` gave, if it was evaluated.
    pub fn get(&self, values: &[f64]) -> Option<&Evaluated> {
        self.by_values.get(&key(values)).map(|&i| &self.designs[i])
    }

    /// Remembers `design` (a design already held is left as first evaluated).
    pub fn insert(&mut self, design: Evaluated) {
        let k = key(&design.values);
        if !self.by_values.contains_key(&k) {
            self.by_values.insert(k, self.designs.len());
            self.designs.push(design);
        }
    }

    /// Every design, in the order first evaluated.
    pub fn designs(&self) -> &[Evaluated] {
        &self.designs
    }

    /// How many designs it holds.
    pub fn len(&self) -> usize {
        self.designs.len()
    }

    /// Whether it holds none.
    pub fn is_empty(&self) -> bool {
        self.designs.is_empty()
    }
}
