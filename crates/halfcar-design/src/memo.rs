//! Every design evaluated, by its exact values: a search asks again for designs it has seen (NSGA-II
//! re-ranks its parents each generation, Brent's method may return to a point), and a resumed search
//! replays from the start, answered from here until it reaches what was never evaluated — so that
//! it continues exactly as an uninterrupted search would, for any thread count.

use std::collections::HashMap;

use halfcar_study::fingerprint::Fnv1a;
use halfcar_study::Study;

use crate::evaluate::Evaluated;
use crate::settings::DesignSettings;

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

/// A fingerprint of everything that changes a design's numbers: the study's own (its resolved
/// cases, roads and their files, zipped keys), the weights of its duty cycle and every design
/// setting (variables and bounds, objectives, constraints and their limits, aggregate, method,
/// seed, population …). A resumed search refuses designs remembered under any other.
pub fn fingerprint(study: &Study, settings: &DesignSettings) -> String {
    let mut hash = Fnv1a::default();
    hash.bytes(study.fingerprint().as_bytes());
    hash.bytes(format!("weights {:?}", study.weights()).as_bytes());
    hash.bytes(format!("design {settings:?}").as_bytes());
    format!("{:016x}", hash.finish())
}
