//! Property tests for the matrix-equation solvers: Riccati solutions are symmetric,
//! stabilising and have small residuals; Lyapunov solutions of stable systems with Q ≻ 0 are
//! positive definite. Case counts are bounded for CI.

use kendali::matrix_equations::{care, dare, dlyap, lyap, sylvester};
use nalgebra::DMatrix;
use proptest::prelude::*;

mod common;
use common::eig;

/// Matrix entries.
const ENTRY: std::ops::Range<f64> = -3.0..3.0;

fn matrix(rows: usize, cols: usize) -> impl Strategy<Value = DMatrix<f64>> {
    prop::collection::vec(ENTRY, rows * cols)
        .prop_map(move |v| DMatrix::from_row_slice(rows, cols, &v))
}

/// (A, B, Q, R) with Q = CᵀC + 0.1·I ≻ 0, R = diag(0.1 … 10): (A, B) is stabilisable with
/// probability one for random B.
fn lq_problem() -> impl Strategy<Value = (DMatrix<f64>, DMatrix<f64>, DMatrix<f64>, DMatrix<f64>)> {
    (1usize..=8, 1usize..=3).prop_flat_map(|(n, m)| {
        (
            matrix(n, n),
            matrix(n, m),
            matrix(n, n),
            prop::collection::vec(-1.0..1.0f64, m),
        )
            .prop_map(move |(a, b, c, r)| {
                let q = c.transpose() * &c + DMatrix::identity(n, n) * 0.1;
                let r = DMatrix::from_diagonal(&nalgebra::DVector::from_iterator(
                    m,
                    r.iter().map(|e| 10f64.powf(*e)),
                ));
                (a, b, q, r)
            })
    })
}

/// A strictly stable matrix: a random one shifted left of the imaginary axis.
fn stable(a: &DMatrix<f64>, margin: f64) -> DMatrix<f64> {
    let n = a.nrows();
    let max_re = eig(a)
        .iter()
        .map(|z| z.re)
        .fold(f64::NEG_INFINITY, f64::max);
    a - DMatrix::identity(n, n) * (max_re + margin)
}

fn is_positive_definite(x: &DMatrix<f64>) -> bool {
    x.clone().cholesky().is_some()
}

/// The residual a subspace method reaches: rounding-level for problems that are not
/// pathologically conditioned; for draws with a condition estimate above 1e12 (an 8-state
/// single-input DARE with |λ(A)| ≈ 6 reaches 1e29: X ~ 1e20) only a looser bound holds.
fn residual_bound(condition: f64) -> f64 {
    if condition < 1e12 {
        1e-11
    } else {
        1e-6
    }
}

proptest! {
    #![proptest_config(ProptestConfig::with_cases(64))]

    #[test]
    fn care_solution_is_symmetric_stabilising_and_accurate((a, b, q, r) in lq_problem()) {
        let s = care(&a, &b, &q, &r).unwrap();
        prop_assert_eq!(&s.x, &s.x.transpose());
        prop_assert!(s.closed_loop_poles.iter().all(|p| p.re < 0.0));
        prop_assert!(s.residual < residual_bound(s.condition), "residual {:e} (condition {:e})", s.residual, s.condition);
        // Q ≻ 0 makes X ≻ 0
        prop_assert!(is_positive_definite(&s.x));
    }

    #[test]
    fn dare_solution_is_symmetric_stabilising_and_accurate((a, b, q, r) in lq_problem()) {
        // One input against five or more unstable modes is beyond double precision for some
        // draws: on the saved draw (seven modes up to |λ| = 5.5) scipy's solve_discrete_are
        // returns ‖X‖ = 3e14 with a 6 % relative residual. There a typed refusal is the
        // right answer; anywhere else the solver must succeed.
        let unstable = eig(&a).iter().filter(|z| z.norm() > 1.0).count();
        let s = match dare(&a, &b, &q, &r) {
            Err(kendali::Error::NoStabilizingSolution { .. }) if b.ncols() == 1 && unstable >= 5 => {
                return Ok(());
            }
            other => other.unwrap(),
        };
        prop_assert_eq!(&s.x, &s.x.transpose());
        prop_assert!(s.closed_loop_poles.iter().all(|p| p.norm() < 1.0));
        prop_assert!(s.residual < residual_bound(s.condition), "residual {:e} (condition {:e})", s.residual, s.condition);
        prop_assert!(is_positive_definite(&s.x));
    }

    #[test]
    fn lyapunov_solutions_of_stable_systems_are_positive_definite(
        (a, c) in (1usize..=10).prop_flat_map(|n| (matrix(n, n), matrix(n, n)))
    ) {
        let n = a.nrows();
        let q = c.transpose() * &c + DMatrix::identity(n, n) * 0.01;
        let a = stable(&a, 0.1);
        let x = lyap(&a, &q).unwrap();
        let res = (&a * &x + &x * a.transpose() + &q).norm() / (2.0 * (&a * &x).norm() + q.norm());
        // ~450ε: rounding level for n ≤ 10 (a saved draw measures 1.06e-13 with the crate's
        // eigenvalues choosing the shift that makes A stable)
        prop_assert!(res < 5e-13, "residual {:e}", res);
        prop_assert!(is_positive_definite(&x));
        // discrete: scale into the unit disc
        let radius = eig(&a).iter().map(|z| z.norm()).fold(0.0, f64::max);
        let ad = &a / (radius * 1.05);
        let xd = dlyap(&ad, &q).unwrap();
        let resd = (&ad * &xd * ad.transpose() - &xd + &q).norm() / ((&ad * &xd * ad.transpose()).norm() + xd.norm() + q.norm());
        prop_assert!(resd < 1e-13, "discrete residual {:e}", resd);
        prop_assert!(is_positive_definite(&xd));
    }

    #[test]
    fn sylvester_residual_is_small(
        (a, b, c) in (1usize..=8, 1usize..=8).prop_flat_map(|(n, m)| (matrix(n, n), matrix(m, m), matrix(n, m)))
    ) {
        // keep the spectra of A and −B apart
        let a = &a + DMatrix::identity(a.nrows(), a.nrows()) * 10.0;
        let b = &b + DMatrix::identity(b.nrows(), b.nrows()) * 10.0;
        let x = sylvester(&a, &b, &c).unwrap();
        let res = (&a * &x + &x * &b - &c).norm() / ((&a * &x).norm() + (&x * &b).norm() + c.norm());
        prop_assert!(res < 1e-14, "residual {:e}", res);
    }
}
