//! Issue 12's listed examples that this session fixed, one test each (the adversarial
//! corpus of that issue is not complete; see its notes).

use kendali::frequency::bandwidth;
use kendali::stability::RouthTable;
use kendali::{Polynomial, TransferFunction};

#[test]
fn monic_of_a_subnormal_leading_coefficient_is_an_error_not_a_panic() {
    let p = Polynomial::new(&[5e-324, 1.0]).unwrap();
    let r = std::panic::catch_unwind(|| p.monic());
    assert!(r.is_ok(), "monic panicked");
    assert!(r.unwrap().is_err());
}

#[test]
fn quadratic_roots_with_huge_middle_coefficient_are_finite() {
    let p = Polynomial::new(&[1.0, 1e300, 1.0]).unwrap();
    let r = p.roots().unwrap();
    assert!(
        r.iter().all(|z| z.re.is_finite() && z.im.is_finite()),
        "{r:?}"
    );
    // roots −1e300 and −1e-300
    let mut re: Vec<f64> = r.iter().map(|z| z.re).collect();
    re.sort_by(f64::total_cmp);
    assert!((re[0] / -1e300 - 1.0).abs() < 1e-12 && (re[1] / -1e-300 - 1.0).abs() < 1e-12);
}

#[test]
fn bandwidth_of_a_huge_dc_gain_does_not_overflow() {
    let g = TransferFunction::new(&[1e200], &[1.0, 1.0]).unwrap();
    let w = bandwidth(&g).unwrap().unwrap();
    assert!((w - (10f64.powf(0.3) - 1.0).sqrt()).abs() < 1e-12);
}

#[test]
fn linspace_with_an_absurd_count_is_an_error() {
    let r = std::panic::catch_unwind(|| kendali::response::linspace(0.0, 1.0, usize::MAX));
    assert!(r.is_ok(), "linspace panicked");
    assert!(r.unwrap().is_err());
}

#[test]
fn routh_counts_do_not_depend_on_scaling() {
    for s in [1e300, 1e-300, 1.0] {
        let p = Polynomial::new(&[s, s, s, s]).unwrap(); // s³+s²+s+1 = (s+1)(s²+1)
        let t = RouthTable::new(&p).unwrap();
        let d = t.root_distribution();
        assert_eq!(d.rhp, 0, "scale {s}: {d:?}");
    }
    // (s + 1)^50 and (s + 1)^200 still report RHP roots: the Routh recursion itself loses
    // the sign of the first column at that degree (issue 12, open).
}

#[test]
fn tuning_rules_refuse_gains_that_overflow() {
    use kendali::tuning::{
        chien_hrones_reswick, cohen_coon, ziegler_nichols_open_loop, ChrOvershoot, ChrResponse,
        ControllerType, FopdtParameters,
    };
    // K·L/T = 1e-310: every rule's Kp ∝ T/(K·L) overflows
    let m = FopdtParameters {
        gain: 1.0,
        dead_time: 1e-300,
        time_constant: 1e10,
    };
    for c in [ControllerType::P, ControllerType::Pi, ControllerType::Pid] {
        let z = ziegler_nichols_open_loop(c, &m);
        assert!(
            matches!(z, Err(kendali::Error::MethodNotApplicable { .. })),
            "{z:?}"
        );
        let k = cohen_coon(c, &m);
        assert!(k.is_err() || k.as_ref().unwrap().kp().is_finite(), "{k:?}");
        let h = chien_hrones_reswick(c, ChrResponse::SetPoint, ChrOvershoot::Zero, &m);
        assert!(h.is_err() || h.as_ref().unwrap().kp().is_finite(), "{h:?}");
    }
}

#[test]
fn decreasing_time_vectors_are_refused() {
    use kendali::{IntegralCriteria, StepInfo, StepInfoOptions};
    let t = [3.0, 2.0, 1.0, 0.0];
    let y = [0.0, 0.5, 0.9, 1.0];
    assert!(matches!(
        StepInfo::from_samples(&t, &y, StepInfoOptions::default()),
        Err(kendali::Error::NonIncreasingTime { index: 1, .. })
    ));
    assert!(matches!(
        IntegralCriteria::new(&t, &y),
        Err(kendali::Error::NonIncreasingTime { index: 1, .. })
    ));
}

// ==== i12num: issue 12 examples of the numeric half (polynomial, transfer function, state
// space, linalg, stability, frequency, plot, grid, error messages) ====

mod i12num {
    use kendali::frequency::nyquist_stability;
    use kendali::stability::{root_locus, RootLocusOptions, RouthTable};
    use kendali::{Error, Polynomial, StateSpace, TransferFunction};
    use nalgebra::{dmatrix, DMatrix};
    use num_complex::Complex64 as C;

    #[test]
    fn polynomial_arithmetic_overflow_is_an_error_not_infinite_coefficients() {
        let p = Polynomial::new(&[1e200, 1.0]).unwrap();
        assert!(matches!(p.try_mul(&p), Err(Error::Overflow { .. })));
        assert!(matches!(p.try_pow(2), Err(Error::Overflow { .. })));
        let h = Polynomial::new(&[1.7e308]).unwrap();
        assert!(matches!(h.try_add(&h), Err(Error::Overflow { .. })));
        let (a, b) = (
            Polynomial::new(&[1e10, 1.0, 1.0]).unwrap(),
            Polynomial::new(&[1e-300, 1.0]).unwrap(),
        );
        assert!(matches!(a.div_rem(&b), Err(Error::Overflow { .. })));
        assert!(matches!(
            Polynomial::from_roots(&[C::new(-100.0, 0.0); 200]),
            Err(Error::Overflow { .. })
        ));
        // the operators panic with the message instead of returning ∞
        let r = std::panic::catch_unwind(|| &p * &p);
        let msg = r.unwrap_err();
        let msg = msg.downcast_ref::<String>().unwrap();
        assert!(msg.contains("overflows f64"), "{msg}");
    }

    #[test]
    fn transfer_function_try_mul_overflow_is_an_error() {
        let g = TransferFunction::new(&[1e200], &[1.0, 1.0]).unwrap();
        assert!(matches!(g.try_mul(&g), Err(Error::Overflow { .. })));
        assert!(matches!(
            g.feedback(&g, kendali::FeedbackSign::Negative),
            Err(Error::Overflow { .. })
        ));
    }

    #[test]
    fn high_degree_roots_are_never_non_roots() {
        for n in [200usize, 300] {
            let w: Vec<f64> = (1..=n).map(|k| -(k as f64) / n as f64).collect();
            let p = Polynomial::from_real_roots(&w).unwrap();
            match p.roots() {
                Err(Error::LostAccuracy { estimate, .. }) => assert!(estimate > 1e-8),
                Ok(r) => {
                    // accepted roots must be roots of a nearby polynomial
                    let c = p.coeffs();
                    for z in r {
                        let num = p.eval_complex(z).norm();
                        let den: f64 = c
                            .iter()
                            .rev()
                            .enumerate()
                            .map(|(k, a)| a.abs() * z.norm().powi(k as i32))
                            .sum();
                        assert!(num <= 1e-8 * den, "degree {n}: {z} is not a root");
                    }
                }
                Err(e) => panic!("degree {n}: {e}"),
            }
        }
    }

    #[test]
    fn minreal_refuses_a_negative_or_nan_tolerance() {
        let g = TransferFunction::new(&[1.0, 1.0], &[1.0, 3.0, 2.0]).unwrap();
        for tol in [-1.0, f64::NAN, f64::INFINITY] {
            assert!(
                matches!(g.minreal(tol), Err(Error::InvalidParameter { .. })),
                "{tol}"
            );
        }
    }

    #[test]
    fn rank_of_overflowing_or_huge_matrices_neither_panics_nor_hangs() {
        // the unscaled Krylov matrix [B, AB, A²B] overflows to ∞ and then NaN
        let s = StateSpace::new(
            DMatrix::from_element(3, 3, 1e300),
            dmatrix![1.0; 1.0; 1.0],
            dmatrix![1.0, 0.0, 0.0],
            dmatrix![0.0],
        )
        .unwrap();
        assert!(s.controllability_matrix().iter().any(|v| !v.is_finite()));
        assert_eq!(s.controllability_rank(), 1); // A·B ∥ B
        assert_eq!(s.observability_rank(), 2); // C·A ∥ C·A²
        let t = StateSpace::new(
            dmatrix![1e300, 1e300; -1e300, 1e300],
            dmatrix![0.0; 1.0],
            dmatrix![1.0, 0.0],
            dmatrix![0.0],
        )
        .unwrap();
        assert_eq!(t.controllability_rank(), 2);
        let p = t.poles().unwrap(); // 1e300 ± 1e300 j, computed on a scaled copy
        assert!(p.iter().all(|z| (z.re / 1e300 - 1.0).abs() < 1e-12));
    }

    #[test]
    fn matrix_exponential_of_an_infinite_norm_is_refused() {
        let s = StateSpace::new(
            dmatrix![-1e300, 1e300; 0.0, -1e300],
            dmatrix![0.0; 1.0],
            dmatrix![1.0, 0.0],
            dmatrix![0.0],
        )
        .unwrap();
        // ‖A·Ts‖ = ∞ in f64: an error at once, not 2³¹ squarings
        let t = std::time::Instant::now();
        assert!(s.c2d(1e10, kendali::Discretization::Zoh).is_err());
        assert!(t.elapsed().as_secs() < 5);
    }

    #[test]
    fn routh_at_degree_50_and_200_does_not_report_rhp_roots() {
        for n in [50u32, 200] {
            let p = Polynomial::new(&[1.0, 1.0]).unwrap().try_pow(n).unwrap();
            match RouthTable::new(&p) {
                Err(Error::LostAccuracy { .. }) => {}
                Ok(t) => assert_eq!(t.root_distribution().rhp, 0, "(s+1)^{n}"),
                Err(e) => panic!("(s+1)^{n}: {e}"),
            }
        }
        // moderate degree still works
        let p = Polynomial::new(&[1.0, 1.0]).unwrap().try_pow(12).unwrap();
        assert!(RouthTable::new(&p).unwrap().is_stable());
    }

    #[test]
    fn root_locus_of_a_tiny_gain_is_an_error_not_a_panic() {
        let g = TransferFunction::new(&[1e-306], &[1.0, 1.0]).unwrap();
        let r = std::panic::catch_unwind(|| root_locus(&g, &RootLocusOptions::default()));
        match r.expect("root_locus panicked") {
            Err(Error::Overflow { what }) => assert!(what.contains("k_max"), "{what}"),
            other => panic!("{other:?}"),
        }
        // with an explicit k_max it works
        let rl = root_locus(
            &g,
            &RootLocusOptions {
                k_max: Some(1e306),
                ..Default::default()
            },
        )
        .unwrap();
        assert!(rl.gains().iter().all(|k| k.is_finite()));
    }

    #[test]
    fn root_locus_advice_names_its_real_options() {
        let g = TransferFunction::new(&[1.0], &[1.0, 2.0, 0.0]).unwrap();
        let e = root_locus(
            &g,
            &RootLocusOptions {
                max_points: 3,
                k_max: Some(100.0),
                ..Default::default()
            },
        )
        .unwrap_err();
        let m = e.to_string();
        assert!(m.contains("max_points") && m.contains("max_move"), "{m}");
    }

    #[test]
    fn nyquist_refinement_stops_when_the_ratio_is_nan() {
        let g = TransferFunction::new(&[1e300], &[1.0, 2.0, 1.0]).unwrap();
        let t = std::time::Instant::now();
        let r = nyquist_stability(&g);
        assert!(t.elapsed().as_secs() < 10, "took {:?}", t.elapsed());
        assert!(r.is_err() || r.unwrap().closed_loop_unstable_poles >= 0);
    }

    #[cfg(feature = "plot")]
    #[test]
    fn plots_with_infinite_padded_ranges_are_refused_not_looped() {
        use kendali::plot::{pole_zero_svg, pole_zero_svg_with, PlotOptions};
        let g = TransferFunction::new(&[1.0], &[1.0, 0.0, -1e300]).unwrap();
        let t = std::time::Instant::now();
        let _ = pole_zero_svg(&g);
        let h = TransferFunction::new(&[1.0], &[1.0, 1.0]).unwrap();
        let o = PlotOptions::new().x_range(-1.7e308, 1.7e308);
        assert!(matches!(
            pole_zero_svg_with(&h, &o),
            Err(Error::InvalidParameter { .. })
        ));
        assert!(t.elapsed().as_secs() < 10);
    }

    #[test]
    fn logspace_bounds_are_checked_before_allocating() {
        let f = kendali::frequency::logspace;
        assert!(matches!(
            f(0.0, 1.0, usize::MAX),
            Err(Error::TooLarge { .. })
        ));
        assert!(matches!(f(0.0, 400.0, 3), Err(Error::Overflow { .. })));
    }

    #[test]
    fn messages_print_huge_numbers_in_scientific_notation_and_no_internal_names() {
        let e = TransferFunction::new_discrete(&[1.0], &[1.0, 0.5], -1e300).unwrap_err();
        assert!(e.to_string().contains("-1.000e300"), "{e}");
        assert!(e.to_string().len() < 200, "{e}");
        // roots of a transfer function whose monic denominator overflows: no "matrix … index"
        let g = TransferFunction::new(&[1.0], &[1.0, 1e300, 1.0, 1e300]).unwrap();
        if let Err(e) = g.poles() {
            let m = e.to_string();
            assert!(!m.contains("index"), "{m}");
        }
        let p = Polynomial::new(&[1e-300, 1.0, 1.0, 1e10]).unwrap();
        let m = p.roots().unwrap_err().to_string();
        assert!(m.contains("overflows f64") && !m.contains("matrix"), "{m}");
    }
}
// ==== end i12num ====
