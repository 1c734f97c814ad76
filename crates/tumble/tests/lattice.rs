//! Lattice reduction against brute force: the reduced basis spans exactly the terms' lattice, and
//! no basis reachable by a small unimodular change has a smaller objective (the Lagrange-reduced
//! dual basis attains both successive minima, so it is optimal among all bases).

use std::sync::atomic::{AtomicUsize, Ordering};

use proptest::prelude::*;
use tumble::lattice::{IBasis, IVec, coefficients, det, reduce, small_bases, span_basis};

/// `sum_t w_t |B^-1 t|^2` for an integer basis `B` of the lattice (the coefficients are integral).
fn objective(b: &IBasis, terms: &[IVec], w: &[f64]) -> f64 {
    terms
        .iter()
        .zip(w)
        .map(|(t, &wt)| {
            let c = coefficients(b, *t).expect("every term is in the lattice");
            wt * ((c[0] * c[0] + c[1] * c[1]) as f64)
        })
        .sum()
}

/// Every unimodular 2 x 2 integer matrix with entries in `-k..=k`.
fn unimodular(k: i64) -> Vec<[[i64; 2]; 2]> {
    let mut out = Vec::new();
    for a in -k..=k {
        for b in -k..=k {
            for c in -k..=k {
                for d in -k..=k {
                    if (a * d - b * c).abs() == 1 {
                        out.push([[a, b], [c, d]]);
                    }
                }
            }
        }
    }
    out
}

fn apply(b: &IBasis, u: &[[i64; 2]; 2]) -> IBasis {
    // Columns b1' = u00 b1 + u10 b2, b2' = u01 b1 + u11 b2.
    [0, 1].map(|k| {
        [
            u[0][k] * b[0][0] + u[1][k] * b[1][0],
            u[0][k] * b[0][1] + u[1][k] * b[1][1],
        ]
    })
}

/// Cases that reached the optimality check (the test fails if proptest's filters left too few).
static CHECKED: AtomicUsize = AtomicUsize::new(0);

fn term_strategy() -> impl Strategy<Value = Vec<(IVec, f64)>> {
    prop::collection::vec(((-6i64..=6, -6i64..=6), 0.01f64..1.0), 2..8)
        .prop_map(|v| v.into_iter().map(|((j, k), w)| ([j, k], w)).collect())
}

proptest! {
    #![proptest_config(ProptestConfig { cases: 400, rng_seed: proptest::test_runner::RngSeed::Fixed(7), ..ProptestConfig::default() })]

    #[test]
    fn reduced_basis_spans_the_lattice_and_is_optimal(tw in term_strategy(), f1 in 0.3f64..3.0, f2 in 0.3f64..3.0) {
        let terms: Vec<IVec> = tw.iter().map(|x| x.0).collect();
        let w: Vec<f64> = tw.iter().map(|x| x.1).collect();
        prop_assume!(span_basis(&terms).is_some());
        prop_assume!((f1 - f2).abs() > 1e-3);
        let f = [f1, f2];
        let Some(r) = reduce(f, &terms, &w) else {
            // Only when a reduced basis vector has zero frequency (a degenerate pair).
            return Ok(());
        };
        let hnf = span_basis(&terms).unwrap();
        // Same lattice: same index, each basis in the other's lattice.
        prop_assert_eq!(det(&r.basis).abs(), det(&hnf).abs());
        for v in r.basis {
            prop_assert!(coefficients(&hnf, v).is_some());
        }
        prop_assert!(r.g_cpd[0] > 0.0 && r.g_cpd[0] <= r.g_cpd[1]);
        // Optimal among every basis reachable by a unimodular change with entries up to 3.
        CHECKED.fetch_add(1, Ordering::Relaxed);
        let best = objective(&r.basis, &terms, &w);
        for u in unimodular(3) {
            let other = apply(&r.basis, &u);
            let o = objective(&other, &terms, &w);
            prop_assert!(best <= o * (1.0 + 1e-12) + 1e-12, "reduced {best} > {o} for {u:?}");
        }
    }

    #[test]
    fn small_bases_are_bases_with_positive_frequencies(tw in term_strategy(), f1 in 0.3f64..3.0, f2 in 0.3f64..3.0) {
        let terms: Vec<IVec> = tw.iter().map(|x| x.0).collect();
        let w: Vec<f64> = tw.iter().map(|x| x.1).collect();
        let f = [f1, f2];
        let Some(r) = reduce(f, &terms, &w) else { return Ok(()); };
        let index = det(&r.basis).abs();
        for b in small_bases(&r, f, 2) {
            prop_assert_eq!(det(&b).abs(), index);
            let g = b.map(|v| v[0] as f64 * f1 + v[1] as f64 * f2);
            prop_assert!(g[0] > 0.0 && g[1] > 0.0 && g[0] <= g[1] + 1e-12, "{g:?}");
            for t in &terms {
                prop_assert!(coefficients(&b, *t).is_some());
            }
        }
    }
}

#[test]
fn optimality_was_checked_on_most_cases() {
    // Runs the property first in this thread, so the counter is filled whatever the test order.
    reduced_basis_spans_the_lattice_and_is_optimal();
    let n = CHECKED.load(Ordering::Relaxed);
    assert!(n >= 300, "only {n} of 400 cases reached the check");
}
