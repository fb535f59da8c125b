//! Issue 12, design half: special-float and extreme-magnitude properties for `design`
//! (lqr, lqe, place, acker, lqg), `matrix_equations` (Lyapunov, Sylvester, Riccati) and the
//! MIMO analysis (norms, zeros, gramians, balanced reduction, transfer-function matrices),
//! plus the checked polynomial derivative and Hurwitz test. Each property: never panics,
//! and returns either a typed error or a finite result (32 cases each, sizes ≤ 3).

use kendali::design::{acker, lqe, lqg, lqr, place};
use kendali::matrix_equations::{care, dare, dlyap, lyap, sylvester};
use kendali::stability::try_is_hurwitz;
use kendali::state_space::Truncation;
use kendali::{Polynomial, StateSpace, TransferFunctionMatrix};
use nalgebra::DMatrix;
use num_complex::Complex64 as C;
use proptest::prelude::*;

/// Special floats and magnitudes across the whole f64 range, plus ordinary values.
fn extreme() -> impl Strategy<Value = f64> + Clone {
    prop_oneof![
        4 => -10.0f64..10.0,
        1 => Just(0.0),
        1 => Just(f64::NAN),
        1 => Just(f64::INFINITY),
        1 => Just(f64::NEG_INFINITY),
        1 => Just(5e-324),
        1 => Just(f64::MAX),
        2 => (-308i32..=308, prop::bool::ANY).prop_map(|(e, neg)| if neg { -(10f64.powi(e)) } else { 10f64.powi(e) }),
    ]
}

fn finite_extreme() -> impl Strategy<Value = f64> + Clone {
    extreme().prop_filter("finite", |v| v.is_finite())
}

/// An n×n matrix (n in 1..=3) of extreme entries.
fn square(entry: impl Strategy<Value = f64> + Clone) -> impl Strategy<Value = DMatrix<f64>> {
    (1usize..=3).prop_flat_map(move |n| {
        prop::collection::vec(entry.clone(), n * n)
            .prop_map(move |v| DMatrix::from_row_slice(n, n, &v))
    })
}

fn m_finite(m: &DMatrix<f64>) -> bool {
    m.iter().all(|v| v.is_finite())
}
fn c_finite(v: &[C]) -> bool {
    v.iter().all(|z| z.re.is_finite() && z.im.is_finite())
}

/// A symmetric matrix with a dominant diagonal of the same order as `a`.
fn spd_like(a: &DMatrix<f64>, k: f64) -> DMatrix<f64> {
    DMatrix::from_diagonal_element(a.nrows(), a.nrows(), k)
}

proptest! {
    #![proptest_config(ProptestConfig::with_cases(32))]

    #[test]
    fn lyapunov_and_sylvester(a in square(extreme()), k in extreme(), b in square(finite_extreme())) {
        let q = spd_like(&a, k);
        for x in [lyap(&a, &q), dlyap(&a, &q)].into_iter().flatten() {
            prop_assert!(m_finite(&x));
            prop_assert!(m_finite(&a) && k.is_finite());
        }
        let c = DMatrix::from_element(a.nrows(), b.nrows(), k);
        if let Ok(x) = sylvester(&a, &b, &c) {
            prop_assert!(m_finite(&x));
        }
    }

    #[test]
    fn riccati(a in square(extreme()), bk in extreme(), qk in extreme(), r in extreme()) {
        let n = a.nrows();
        let b = DMatrix::from_element(n, 1, bk);
        let q = spd_like(&a, qk);
        let rr = DMatrix::from_element(1, 1, r);
        for s in [care(&a, &b, &q, &rr), dare(&a, &b, &q, &rr)].into_iter().flatten() {
            prop_assert!(m_finite(&s.x) && m_finite(&s.k) && c_finite(&s.closed_loop_poles));
            prop_assert!(s.residual.is_finite());
        }
    }

    #[test]
    fn lqr_lqe_lqg(a in square(finite_extreme()), bk in finite_extreme(), qk in extreme(), r in extreme()) {
        let n = a.nrows();
        let sys = StateSpace::new(a.clone(), DMatrix::from_element(n, 1, bk), DMatrix::from_element(1, n, 1.0), DMatrix::zeros(1, 1));
        if let Ok(sys) = sys {
            let q = spd_like(&a, qk);
            let rr = DMatrix::from_element(1, 1, r);
            if let Ok(s) = lqr(&sys, &q, &rr) {
                prop_assert!(m_finite(&s.k));
            }
            if let Ok(s) = lqe(&sys, &q, &rr) {
                prop_assert!(m_finite(&s.l));
            }
            if let Ok(g) = lqg(&sys, &q, &rr, &q, &rr) {
                prop_assert!(m_finite(g.regulator.a()));
            }
        }
    }

    #[test]
    fn pole_placement(a in square(extreme()), bk in extreme(), p in prop::collection::vec(extreme(), 3)) {
        let n = a.nrows();
        let b = DMatrix::from_element(n, 1, bk);
        let poles: Vec<C> = p[..n].iter().map(|&x| C::new(x, 0.0)).collect();
        if let Ok(pp) = place(&a, &b, &poles) {
            prop_assert!(m_finite(&pp.gain) && c_finite(&pp.poles));
        }
        if let Ok(k) = acker(&a, &b, &poles) {
            prop_assert!(m_finite(&k));
        }
    }

    #[test]
    fn mimo_analysis(a in square(finite_extreme()), bk in finite_extreme(), d in finite_extreme()) {
        let n = a.nrows();
        let sys = StateSpace::new(a, DMatrix::from_element(n, 1, bk), DMatrix::from_element(1, n, 1.0), DMatrix::from_element(1, 1, d)).unwrap();
        if let Ok(h) = sys.h2_norm() {
            prop_assert!(h.is_finite() || (h == f64::INFINITY && d != 0.0));
        }
        if let Ok(h) = sys.hinf_norm() {
            prop_assert!(h.norm.is_finite());
        }
        if let Ok(z) = sys.zeros() {
            prop_assert!(c_finite(&z));
        }
        if let Ok(h) = sys.hankel_singular_values() {
            prop_assert!(h.iter().all(|v| v.is_finite()));
        }
        if let Ok(t) = sys.balanced_truncation(1, Truncation::Truncate) {
            prop_assert!(m_finite(t.model.a()));
        }
        for g in [sys.controllability_gramian(), sys.observability_gramian()].into_iter().flatten() {
            prop_assert!(m_finite(&g));
        }
        if let Ok(s) = sys.sigma(&[0.0, 1.0, 1e6]) {
            prop_assert!(s.iter().flatten().all(|v| v.is_finite()));
        }
    }

    #[test]
    fn transfer_function_matrix(a in square(finite_extreme()), bk in finite_extreme(), w in extreme()) {
        let n = a.nrows();
        let sys = StateSpace::new(a, DMatrix::from_element(n, 1, bk), DMatrix::from_element(1, n, 1.0), DMatrix::zeros(1, 1)).unwrap();
        if let Ok(g) = TransferFunctionMatrix::from_state_space(&sys) {
            if let Ok(s) = g.sigma(&[w]) {
                prop_assert!(s.iter().flatten().all(|v| v.is_finite()));
            }
            if let Ok(p) = g.poles() {
                prop_assert!(c_finite(&p));
            }
            if let Ok(s) = g.to_state_space() {
                prop_assert!(m_finite(s.a()) && m_finite(s.b()) && m_finite(s.c()));
            }
            if let Ok(m) = g.minreal(1e-9) {
                prop_assert!(m.shape() == (1, 1));
            }
        }
    }

    #[test]
    fn derivative_and_hurwitz(c in prop::collection::vec(finite_extreme(), 1..8)) {
        let p = Polynomial::new(&c).unwrap();
        if let Ok(d) = p.try_derivative() {
            prop_assert!(d.coeffs().iter().all(|v| v.is_finite()));
        } else {
            prop_assert!(c.iter().any(|v| v.abs() > 1e307 / 8.0));
        }
        match try_is_hurwitz(&c) {
            Ok(true) => prop_assert!(kendali::stability::is_hurwitz(&c)),
            Ok(false) | Err(_) => prop_assert!(!kendali::stability::is_hurwitz(&c)),
        }
    }
}
