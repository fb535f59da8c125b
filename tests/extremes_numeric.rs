//! Issue 12, numeric half: special-float and extreme-magnitude properties for the
//! constructors and main functions of the polynomial, transfer-function, state-space,
//! stability, frequency and grid modules. Each property: never panics, and returns either a
//! typed error or a finite, valid result (64 cases each, bounded sizes).

use kendali::frequency::{bandwidth, margins, max_sensitivity, nyquist_stability};
use kendali::stability::{root_locus, RootLocusOptions, RouthTable};
use kendali::{Discretization, Polynomial, StateSpace, TransferFunction};
use nalgebra::DMatrix;
use num_complex::Complex64 as C;
use proptest::prelude::*;

/// Special floats and magnitudes across the whole f64 range, plus ordinary values.
fn extreme() -> impl Strategy<Value = f64> {
    prop_oneof![
        3 => -10.0f64..10.0,
        1 => Just(0.0),
        1 => Just(-0.0),
        1 => Just(f64::NAN),
        1 => Just(f64::INFINITY),
        1 => Just(f64::NEG_INFINITY),
        1 => Just(5e-324),
        1 => Just(f64::MIN_POSITIVE),
        1 => Just(f64::MAX),
        1 => Just(-f64::MAX),
        2 => (-308i32..=308, prop::bool::ANY).prop_map(|(e, neg)| if neg { -(10f64.powi(e)) } else { 10f64.powi(e) }),
    ]
}

fn finite_extreme() -> impl Strategy<Value = f64> {
    extreme().prop_filter("finite", |v| v.is_finite())
}

fn all_finite(v: &[f64]) -> bool {
    v.iter().all(|x| x.is_finite())
}
fn c_finite(v: &[C]) -> bool {
    v.iter().all(|z| z.re.is_finite() && z.im.is_finite())
}
fn tf_finite(g: &TransferFunction) -> bool {
    all_finite(g.num().coeffs()) && all_finite(g.den().coeffs())
}

proptest! {
    #![proptest_config(ProptestConfig::with_cases(64))]

    #[test]
    fn polynomial_constructors(c in prop::collection::vec(extreme(), 0..7), r in prop::collection::vec(finite_extreme(), 0..6)) {
        if let Ok(p) = Polynomial::new(&c) {
            prop_assert!(all_finite(p.coeffs()));
            prop_assert!(c.iter().all(|v| v.is_finite()));
        } else {
            prop_assert!(c.is_empty() || c.iter().any(|v| !v.is_finite()));
        }
        if let Ok(p) = Polynomial::from_real_roots(&r) {
            prop_assert!(all_finite(p.coeffs()));
            prop_assert_eq!(p.degree(), r.len());
        }
        let rc: Vec<C> = r.iter().map(|&x| C::new(x, 0.0)).collect();
        if let Ok(p) = Polynomial::from_roots(&rc) {
            prop_assert!(all_finite(p.coeffs()));
        }
    }

    #[test]
    fn polynomial_arithmetic(a in prop::collection::vec(finite_extreme(), 1..6), b in prop::collection::vec(finite_extreme(), 1..6), k in extreme(), n in 0u32..40) {
        let (p, q) = (Polynomial::new(&a).unwrap(), Polynomial::new(&b).unwrap());
        for r in [p.try_add(&q), p.try_sub(&q), p.try_mul(&q), p.try_pow(n), p.try_scale(k), p.try_scale_variable(k), p.monic()].into_iter().flatten() {
            prop_assert!(all_finite(r.coeffs()));
        }
        if let Ok((qq, rr)) = p.div_rem(&q) {
            prop_assert!(all_finite(qq.coeffs()) && all_finite(rr.coeffs()));
            prop_assert!(rr.is_zero() || rr.degree() < q.degree().max(1) || q.degree() == 0);
        }
    }

    #[test]
    fn polynomial_roots(a in prop::collection::vec(finite_extreme(), 1..8)) {
        let p = Polynomial::new(&a).unwrap();
        if let Ok(r) = p.roots() {
            prop_assert!(c_finite(&r));
            prop_assert_eq!(r.len(), p.degree());
        }
    }

    #[test]
    fn transfer_function_construction_and_arithmetic(n in prop::collection::vec(extreme(), 0..4), d in prop::collection::vec(extreme(), 0..4), ts in extreme()) {
        let g = TransferFunction::new(&n, &d);
        if let Ok(g) = &g {
            prop_assert!(tf_finite(g));
            for h in [g.try_add(g), g.try_mul(g), g.try_div(g), g.feedback_unity(), g.minreal(1e-8)].into_iter().flatten() {
                prop_assert!(tf_finite(&h));
            }
            if let Ok(p) = g.poles() { prop_assert!(c_finite(&p)); }
            if let Ok(z) = g.zeros() { prop_assert!(c_finite(&z)); }
            if let Ok(s) = g.to_state_space() {
                prop_assert!(all_finite(s.a().as_slice()) && all_finite(s.b().as_slice()) && all_finite(s.c().as_slice()) && all_finite(s.d().as_slice()));
            }
            if let Ok(h) = g.c2d(0.1, Discretization::Tustin) { prop_assert!(tf_finite(&h)); }
            let _ = g.to_string();
        }
        if let Ok(h) = TransferFunction::new_discrete(&[1.0], &[1.0, 0.5], ts) {
            prop_assert!(ts.is_finite() && ts > 0.0);
            prop_assert_eq!(h.sample_time(), Some(ts));
        }
    }

    #[test]
    fn state_space_construction_and_analysis(a in prop::collection::vec(extreme(), 4), b in prop::collection::vec(extreme(), 2)) {
        let s = StateSpace::new(DMatrix::from_row_slice(2, 2, &a), DMatrix::from_row_slice(2, 1, &b), DMatrix::from_row_slice(1, 2, &[1.0, 0.0]), DMatrix::zeros(1, 1));
        if let Ok(s) = s {
            prop_assert!(all_finite(&a) && all_finite(&b));
            prop_assert!(s.controllability_rank() <= 2 && s.observability_rank() <= 2);
            if let Ok(p) = s.poles() { prop_assert!(c_finite(&p)); }
            if let Ok(z) = s.zeros() { prop_assert!(c_finite(&z)); }
            if let Ok(g) = s.to_transfer_function(0, 0) { prop_assert!(tf_finite(&g)); }
            if let Ok(d) = s.c2d(0.1, Discretization::Zoh) { prop_assert!(all_finite(d.a().as_slice()) && all_finite(d.b().as_slice())); }
            if let Ok(r) = s.step_response(0, &[0.0, 0.5, 1.0]) { prop_assert!(all_finite(r.y().as_slice())); }
            if let Ok(h) = s.hinf_norm() { prop_assert!(h.norm.is_finite() || h.norm == f64::INFINITY); }
        } else {
            prop_assert!(!(all_finite(&a) && all_finite(&b)));
        }
    }

    #[test]
    fn routh(c in prop::collection::vec(finite_extreme(), 1..8)) {
        if let Ok(t) = RouthTable::from_coeffs(&c) {
            let d = t.root_distribution();
            prop_assert_eq!(d.rhp + d.lhp + d.imaginary_axis, t.degree());
        }
    }

    #[test]
    fn frequency_analyses(k in finite_extreme(), p in finite_extreme()) {
        if let Ok(g) = TransferFunction::new(&[k], &[1.0, p.abs().max(1e-300), 1.0]) {
            if let Ok(m) = margins(&g) {
                prop_assert!(!m.gain_margin.is_nan() && !m.phase_margin_deg.is_nan());
            }
            if let Ok(Some(w)) = bandwidth(&g) { prop_assert!(w.is_finite() && w > 0.0); }
            if let Ok(m) = max_sensitivity(&g) { prop_assert!(m.ms.is_finite() || m.ms == f64::INFINITY); }
            if let Ok(n) = nyquist_stability(&g) { prop_assert!(n.closed_loop_unstable_poles >= 0); }
        }
    }

    #[test]
    fn root_locus_extremes(k in finite_extreme(), p in finite_extreme()) {
        if let Ok(g) = TransferFunction::new(&[k], &[1.0, p]) {
            if let Ok(r) = root_locus(&g, &RootLocusOptions { max_points: 2000, ..Default::default() }) {
                prop_assert!(all_finite(r.gains()));
                prop_assert!(r.branches().iter().all(|b| c_finite(b)));
            }
        }
    }

    #[test]
    fn grids(a in extreme(), b in extreme(), n in prop_oneof![Just(0usize), Just(1), 2usize..50, Just(usize::MAX)]) {
        if let Ok(t) = kendali::response::linspace(a, b, n) {
            prop_assert!(all_finite(&t));
            prop_assert_eq!(t.len(), n);
            prop_assert!(t.windows(2).all(|w| w[1] >= w[0]));
        }
    }
}
