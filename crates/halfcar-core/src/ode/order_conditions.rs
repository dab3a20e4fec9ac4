//! Butcher's order conditions, for the tests of every tableau: a Runge–Kutta method with weights
//! `b` is of order `p` when `Σ_i b_i Φ_i(τ) = 1/γ(τ)` for every rooted tree `τ` of at most `p`
//! vertices (Hairer, Nørsett & Wanner, *Solving ODEs I*, §II.2, Theorem 2.13), where the elementary
//! weight of a tree whose root has subtrees `τ₁ … τ_m` is `Φ_i(τ) = Π_k (A Φ(τ_k))_i` and its density
//! `γ(τ) = |τ| Π_k γ(τ_k)`.

use std::collections::BTreeSet;

/// A rooted tree: the subtrees of its root, in a canonical order.
#[derive(Clone, Debug, PartialEq, Eq, PartialOrd, Ord)]
struct Tree(Vec<Tree>);

impl Tree {
    fn order(&self) -> usize {
        1 + self.0.iter().map(Tree::order).sum::<usize>()
    }

    fn density(&self) -> f64 {
        self.order() as f64 * self.0.iter().map(Tree::density).product::<f64>()
    }

    /// Sorted subtrees all the way down, so that equal trees compare equal.
    fn canonical(mut self) -> Self {
        self.0 = self.0.into_iter().map(Tree::canonical).collect();
        self.0.sort();
        self
    }

    /// Every tree one vertex larger: a leaf grafted on each vertex in turn.
    fn grown(&self) -> Vec<Tree> {
        let mut out = vec![Tree({
            let mut children = self.0.clone();
            children.push(Tree(Vec::new()));
            children
        })];
        for (k, child) in self.0.iter().enumerate() {
            for bigger in child.grown() {
                let mut children = self.0.clone();
                children[k] = bigger;
                out.push(Tree(children));
            }
        }
        out
    }

    /// `Φ_i(τ)` for every stage `i`.
    fn elementary_weights<const S: usize>(&self, a: &[[f64; S]; S]) -> [f64; S] {
        let mut phi = [1.0; S];
        for child in &self.0 {
            let inner = child.elementary_weights(a);
            for (i, p) in phi.iter_mut().enumerate() {
                *p *= (0..S).map(|j| a[i][j] * inner[j]).sum::<f64>();
            }
        }
        phi
    }
}

/// Every rooted tree of exactly `order` vertices (1, 1, 2, 4, 9, 20, 48 of them for orders 1 to 7).
fn trees_of_order(order: usize) -> Vec<Tree> {
    let mut trees: BTreeSet<Tree> = BTreeSet::from([Tree(Vec::new())]);
    for _ in 1..order {
        trees = trees
            .iter()
            .flat_map(Tree::grown)
            .map(Tree::canonical)
            .collect();
    }
    trees.into_iter().collect()
}

/// The largest `|Σ b_i Φ_i(τ) − 1/γ(τ)|` over the trees of exactly `order` vertices.
pub(crate) fn defect<const S: usize>(a: &[[f64; S]; S], b: &[f64; S], order: usize) -> f64 {
    trees_of_order(order)
        .iter()
        .map(|tree| {
            let phi = tree.elementary_weights(a);
            let sum: f64 = (0..S).map(|i| b[i] * phi[i]).sum();
            (sum - 1.0 / tree.density()).abs()
        })
        .fold(0.0, f64::max)
}

/// The order of the weights `b`: the largest `p ≤ max_order` whose conditions all hold to `tol`.
pub(crate) fn order_of<const S: usize>(
    a: &[[f64; S]; S],
    b: &[f64; S],
    max_order: usize,
    tol: f64,
) -> usize {
    (1..=max_order)
        .take_while(|&p| defect(a, b, p) <= tol)
        .last()
        .unwrap_or(0)
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn there_are_as_many_trees_as_butcher_counts() {
        let counts: Vec<usize> = (1..=7).map(|p| trees_of_order(p).len()).collect();
        assert_eq!(counts, [1, 1, 2, 4, 9, 20, 48]);
    }

    #[test]
    fn the_classic_rk4_is_of_order_four_exactly() {
        let a = [
            [0.0, 0.0, 0.0, 0.0],
            [0.5, 0.0, 0.0, 0.0],
            [0.0, 0.5, 0.0, 0.0],
            [0.0, 0.0, 1.0, 0.0],
        ];
        let b = [1.0 / 6.0, 1.0 / 3.0, 1.0 / 3.0, 1.0 / 6.0];
        assert_eq!(order_of(&a, &b, 6, 1e-15), 4);
    }
}
