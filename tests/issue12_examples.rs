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

// ===================================================================================
// Issue 12, time-domain half (branch i12time): simulate, response, delay, integrate,
// control, tuning, linearize. One test per listed example of these modules.
// ===================================================================================
mod time_half {
    use kendali::control::{
        AntiWindup, DerivativeFilter, ParallelGains, Pid, PidDiscretization as Discretization,
        PidOptions,
    };
    use kendali::delay::DelayedTransferFunction;
    use kendali::integrate::{ClosureSystem, Dopri5, Dopri5Options, FixedStep, Rk4};
    use kendali::plants::DcMotor;
    use kendali::simulate::{simulate, Signal, SimulationOptions};
    use kendali::{Error, TransferFunction};

    fn p_controller() -> Pid<f64> {
        Pid::new(
            ParallelGains {
                kp: 1.0,
                ki: 0.0,
                kd: 0.0,
            },
            PidOptions::default(),
        )
        .unwrap()
    }

    #[test]
    fn simulate_with_a_count_beyond_usize_is_too_large_not_a_hang() {
        // Ts = 1e-10 over 1e300 s: (duration/Ts) saturated `as usize`, then N + 1 overflowed
        // (panic with overflow checks) or wrapped to 0 (an endless loop in release)
        let o = SimulationOptions {
            sample_time: 1e-10,
            duration: 1e300,
            ..Default::default()
        };
        let r = simulate(&DcMotor::published(), &mut p_controller(), [0.0, 0.0], &o);
        assert!(matches!(r, Err(Error::TooLarge { .. })), "{r:?}");
    }

    #[test]
    fn simulate_checks_the_sample_count_before_allocating() {
        // Ts = 1e-12 over 10 s: 1e13 samples, 80 TB of records asked for up front
        let o = SimulationOptions {
            sample_time: 1e-12,
            duration: 10.0,
            ..Default::default()
        };
        let r = simulate(&DcMotor::published(), &mut p_controller(), [0.0, 0.0], &o);
        match r {
            Err(Error::TooLarge {
                requested, limit, ..
            }) => assert!(requested > limit && limit == kendali::simulate::MAX_SIMULATION_SAMPLES),
            other => panic!("{other:?}"),
        }
        // the limit can be raised
        let o = SimulationOptions {
            sample_time: 1e-3,
            duration: 1.0,
            max_samples: 500,
            ..Default::default()
        };
        let r = simulate(&DcMotor::published(), &mut p_controller(), [0.0, 0.0], &o);
        assert!(
            matches!(
                r,
                Err(Error::TooLarge {
                    requested: 1001,
                    ..
                })
            ),
            "{r:?}"
        );
    }

    #[test]
    fn a_step_response_that_overflows_is_an_error() {
        let g = TransferFunction::new(&[1.0], &[1.0, -10.0]).unwrap(); // e^(10t)
        let t = kendali::response::linspace(0.0, 100.0, 1001).unwrap();
        let r = g.step_response(&t);
        match r {
            Err(Error::SignalOverflow { t, .. }) => assert!(t > 60.0 && t < 80.0, "{t}"),
            other => panic!("{other:?}"),
        }
    }

    #[test]
    fn a_huge_dead_time_does_not_allocate_its_delay_line() {
        // 1e6 s on a 1 ms grid was a 1e9-sample (8 GB) line for a 3-sample answer
        let g = DelayedTransferFunction::fopdt(1.0, 1e6, 1.0).unwrap();
        let y = g.step_response(&[0.0, 1e-3, 2e-3]).unwrap().output(0);
        assert_eq!(y, vec![0.0; 3]);
        // and one at the far end of the grid still arrives on time
        let g = DelayedTransferFunction::new(TransferFunction::gain(1.0), 2.0).unwrap();
        let y = g.step_response(&[0.0, 1.0, 2.0, 3.0]).unwrap().output(0);
        assert_eq!(y, vec![0.0, 0.0, 1.0, 1.0]);
    }

    #[test]
    fn rk4_outside_its_stability_region_is_an_error_not_a_huge_ok() {
        // x' = −100 x with h = 0.1: |h·λ| = 10, the RK4 amplification is 291 per step, and
        // the result was |x| ~ 1e246 returned as Ok
        let sys = ClosureSystem::new(1, |_t, x: &[f64], dx: &mut [f64]| dx[0] = -100.0 * x[0]);
        let t: Vec<f64> = (0..=100).map(|k| k as f64 * 0.1).collect();
        let r = Rk4::new().integrate(&sys, &[1.0], &t);
        match r {
            Err(e @ Error::StepOutsideStability { .. }) => {
                let Error::StepOutsideStability {
                    h_lambda, h_max, ..
                } = e
                else {
                    unreachable!()
                };
                assert!((h_lambda - 10.0).abs() < 1e-9 && h_max < 0.0283, "{e}");
            }
            other => panic!("{other:?}"),
        }
        // a pendulum with a large step (|ω| grew to 1e297 before)
        let pend = ClosureSystem::new(2, |_t, x: &[f64], dx: &mut [f64]| {
            dx[0] = x[1];
            dx[1] = -400.0 * x[0].sin() - 40.0 * x[1];
        });
        let t: Vec<f64> = (0..=2000).map(|k| k as f64 * 0.2).collect();
        let r = Rk4::new().integrate(&pend, &[1.0, 0.0], &t);
        assert!(
            matches!(
                r,
                Err(Error::StepOutsideStability { .. }) | Err(Error::NonFiniteState { .. })
            ),
            "{:?}",
            r.map(|s| s.states().last().copied())
        );
        // a step inside the region still integrates
        let t: Vec<f64> = (0..=100).map(|k| k as f64 * 0.01).collect();
        assert!(Rk4::new().integrate(&sys, &[1.0], &t).is_ok());
    }

    #[test]
    fn a_model_returning_nan_is_named_not_called_stiff() {
        // f(x) = sqrt(1 − t) is NaN past t = 1 whatever the step
        let sys = ClosureSystem::new(1, |t: f64, _x: &[f64], dx: &mut [f64]| {
            dx[0] = (1.0 - t).sqrt()
        });
        let mut x = [0.0];
        let r = Dopri5::new(Dopri5Options::default())
            .unwrap()
            .advance(&sys, 0.0, &mut x, 2.0);
        match r {
            Err(e @ Error::ModelNonFinite { .. }) => {
                let msg = e.to_string();
                assert!(!msg.contains("stiff") && msg.contains("model"), "{msg}");
            }
            other => panic!("{other:?}"),
        }
    }

    fn pid(g: (f64, f64, f64), o: PidOptions<f64>) -> Pid<f64> {
        Pid::new(
            ParallelGains {
                kp: g.0,
                ki: g.1,
                kd: g.2,
            },
            o,
        )
        .unwrap()
    }

    #[test]
    fn a_huge_ki_without_anti_windup_never_gives_nan() {
        let o = PidOptions {
            output_min: -1.0,
            output_max: 1.0,
            anti_windup: AntiWindup::None,
            ..PidOptions::default()
        };
        let mut c = pid((1.0, 1e300, 0.0), o);
        for k in 0..200 {
            let y = if k < 100 { 0.0 } else { 2.0 };
            let u = c.update(1.0, y, 1e10).output;
            assert!(u.is_finite() && (-1.0..=1.0).contains(&u), "k = {k}: {u}");
        }
        assert!(c.integral().is_finite());
    }

    #[test]
    fn back_calculation_with_a_tiny_tracking_time_stays_bounded() {
        let o = PidOptions {
            output_min: -1.0,
            output_max: 1.0,
            anti_windup: AntiWindup::BackCalculation {
                tracking_time: 1e-9,
            },
            ..PidOptions::default()
        };
        let mut c = pid((1.0, 10.0, 0.0), o);
        for _ in 0..2000 {
            let u = c.update(10.0, 0.0, 0.01).output;
            assert!(u.is_finite() && (-1.0..=1.0).contains(&u));
        }
        // dead-beat tracking: the integral makes v = u exactly
        // P = 10, ΔI = Ki·h·e = 1: I ← I + 1 + (u − v) = u − P = −9
        assert!((c.integral() + 9.0).abs() < 1e-9, "{}", c.integral());
        assert_eq!(c.fault_count(), 0);
    }

    #[test]
    fn an_unstable_forward_euler_filter_is_refused() {
        let o = PidOptions {
            discretization: Discretization::ForwardEuler,
            derivative_filter: DerivativeFilter::TimeConstant(1e-3),
            ..PidOptions::default()
        };
        let mut c = pid((1.0, 0.0, 1.0), o);
        assert!(matches!(
            c.check_sample_time(0.01),
            Err(Error::MethodNotApplicable { .. })
        ));
        for k in 0..100 {
            let u = c.update((k % 2) as f64, 0.0, 0.01).output;
            assert!(u.is_finite() && u.abs() < 1e-12, "{u}");
        }
        assert_eq!(c.fault_count(), 100);
    }

    #[test]
    fn a_limited_pid_never_returns_a_value_outside_its_limits() {
        let o = PidOptions {
            output_min: 2.0,
            output_max: 5.0,
            ..PidOptions::default()
        };
        let mut c = pid((1.0, 1.0, 0.0), o);
        assert_eq!(c.update(f64::NAN, 0.0, 0.1).output, 2.0); // ignored first sample
        assert_eq!(c.fault_count(), 1);
        c.reset();
        assert_eq!(c.update(0.0, 0.0, -1.0).output, 2.0);
    }

    #[test]
    fn nan_set_points_are_rejected() {
        let mut c = pid((1.0, 1.0, 0.0), PidOptions::default());
        let before = c.update(1.0, 0.0, 0.1).output;
        assert_eq!(c.update(f64::NAN, 0.0, 0.1).output, before);
        assert_eq!(c.fault_count(), 1);
        let o = SimulationOptions {
            duration: 0.1,
            setpoint: vec![Signal::function(|t| if t > 0.05 { f64::NAN } else { 1.0 })],
            ..Default::default()
        };
        let r = simulate(&DcMotor::published(), &mut p_controller(), [0.0, 0.0], &o);
        assert!(matches!(r, Err(Error::NonFinite { .. })), "{r:?}");
    }

    #[test]
    fn a_relay_that_chatters_at_the_sample_rate_reports_no_ku() {
        // 1/(s + 1): the phase never reaches −180°; the sampled relay chatters every sample
        let g =
            DelayedTransferFunction::new(TransferFunction::new(&[1.0], &[1.0, 1.0]).unwrap(), 0.0)
                .unwrap();
        let r = kendali::tuning::relay_experiment(&g, &kendali::tuning::RelayOptions::default());
        assert!(matches!(r, Err(Error::MethodNotApplicable { .. })), "{r:?}");
    }

    #[test]
    fn design_sweep_never_reports_ms_below_one() {
        use kendali::tuning::{DesignSweep, PidDesign, SweepOptions};
        let g = TransferFunction::new(&[1.0], &[1.0, 1.0]).unwrap();
        let s = DesignSweep::new(&g, SweepOptions::default()).unwrap();
        for kp in [1e-3, 1.0, 1e3, 1e6, 1e9] {
            let d = PidDesign {
                gains: ParallelGains {
                    kp,
                    ki: 0.0,
                    kd: 0.0,
                },
                filter_time_constant: 0.0,
            };
            let m = s.evaluate(&[d]);
            assert!(
                m[0].ms.is_some_and(|ms| ms >= 1.0),
                "kp = {kp}: Ms = {:?}",
                m[0].ms
            );
        }
    }

    #[test]
    fn optimal_pid_bounds_its_total_work() {
        use kendali::tuning::{optimal_pid, OptimalOptions};
        let g = DelayedTransferFunction::fopdt(1.0, 1.0, 1.0).unwrap();
        let o = OptimalOptions {
            sample_time: Some(1e-9),
            ..OptimalOptions::default()
        };
        assert!(matches!(optimal_pid(&g, &o), Err(Error::TooLarge { .. })));
        let o = OptimalOptions {
            max_evaluations: usize::MAX,
            ..OptimalOptions::default()
        };
        assert!(matches!(optimal_pid(&g, &o), Err(Error::TooLarge { .. })));
    }

    struct Scaled(f64);
    impl kendali::linearize::NonlinearModel for Scaled {
        fn states(&self) -> usize {
            2
        }
        fn inputs(&self) -> usize {
            1
        }
        fn outputs(&self) -> usize {
            1
        }
        fn dynamics<T: kendali::linearize::Scalar>(&self, x: &[T], u: &[T], dx: &mut [T]) {
            let c = T::from_f64(self.0);
            dx[0] = c * x[1];
            dx[1] = c * (u[0] - x[0]);
        }
        fn output<T: kendali::linearize::Scalar>(&self, x: &[T], _u: &[T], y: &mut [T]) {
            y[0] = x[0];
        }
    }

    #[test]
    fn trim_on_overflowing_or_nan_jacobians_is_typed() {
        use kendali::linearize::{trim, TrimOptions, TrimSpec};
        let spec = TrimSpec {
            x: vec![1.0, 0.5],
            u: vec![0.0],
            free_states: vec![1],
            free_inputs: vec![0],
            ..Default::default()
        };
        // entries 1e200: nalgebra's SVD squares them; scaled first, Newton still converges
        let p = std::panic::catch_unwind(|| trim(&Scaled(1e200), &spec, TrimOptions::default()));
        let p = p.expect("trim panicked");
        assert!(
            p.is_ok() || matches!(p, Err(Error::NonFinite { .. })),
            "{p:?}"
        );
        let nan =
            std::panic::catch_unwind(|| trim(&Scaled(f64::NAN), &spec, TrimOptions::default()))
                .expect("trim panicked");
        assert!(matches!(nan, Err(Error::NonFinite { .. })), "{nan:?}");
        let zero = TrimOptions {
            max_iterations: 0,
            ..TrimOptions::default()
        };
        assert!(matches!(
            trim(&Scaled(1.0), &spec, zero),
            Err(Error::InvalidParameter {
                name: "max_iterations",
                ..
            })
        ));
    }

    #[test]
    fn new_messages_print_extreme_numbers_in_scientific_notation() {
        let m = Error::SignalOverflow {
            what: "the response",
            t: 1.234_567e300,
        }
        .to_string();
        assert!(m.contains("t = 1.2346e300") && m.len() < 300, "{m}");
        let m = Error::StepOutsideStability {
            t: 1e-300,
            h: 0.1,
            h_lambda: 10.0,
            h_max: 0.02547,
        }
        .to_string();
        assert!(m.contains("h = 1.0000e-1") && m.contains("2.547e-2"), "{m}");
        let m = Error::ModelNonFinite { t: 5e-324 }.to_string();
        assert!(!m.contains("stiff") && m.contains("4.940656e-324"), "{m}");
    }
}
// ======================== end of the time-domain half ==============================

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
