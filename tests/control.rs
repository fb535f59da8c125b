//! Integration tests of `kendali::control`: the discrete PID against its own C(z), anti-windup
//! on a saturated loop, limits and bumpless transfer by proptest, sliding-mode chattering.

use kendali::control::{
    AntiWindup, Controller, DerivativeFilter, ParallelGains, Pid, PidDiscretization, PidOptions,
    SlidingMode, SlidingModeOptions, SlidingPid, SlidingPidOptions, StandardGains,
    SwitchingFunction,
};
use proptest::prelude::*;

/// Tolerances (policy: exact recurrences are compared at a few ulps of the signal size;
/// simulated metrics are compared by ordering, never by a tuned absolute number).
mod tol {
    pub const RECURRENCE: f64 = 1e-10;
}

const ALL: [PidDiscretization; 3] = [
    PidDiscretization::ForwardEuler,
    PidDiscretization::BackwardEuler,
    PidDiscretization::Tustin,
];

/// Runs the difference equation of C(z) on `e` from rest.
fn difference_equation(num: [f64; 3], den: [f64; 3], e: &[f64]) -> Vec<f64> {
    let mut u = vec![0.0; e.len()];
    for k in 0..e.len() {
        let at = |v: &[f64], j: usize| if k >= j { v[k - j] } else { 0.0 };
        u[k] = num[0] * e[k] + num[1] * at(e, 1) + num[2] * at(e, 2)
            - den[1] * at(&u, 1)
            - den[2] * at(&u, 2);
    }
    u
}

#[test]
fn discrete_step_response_matches_its_transfer_function() {
    let h = 0.01;
    // A zero sample first (the controller starts at rest), then a unit step in e.
    let e: Vec<f64> = (0..300).map(|k| if k == 0 { 0.0 } else { 1.0 }).collect();
    for disc in ALL {
        for filter in [
            DerivativeFilter::Ratio(8.0),
            DerivativeFilter::TimeConstant(0.03),
        ] {
            let options = PidOptions {
                derivative_filter: filter,
                discretization: disc,
                ..PidOptions::default()
            };
            let mut pid = Pid::new(
                StandardGains {
                    kp: 2.0,
                    ti: 0.7,
                    td: 0.2,
                },
                options,
            )
            .unwrap();
            let c = pid.discrete_coefficients(h).unwrap();
            let expected = difference_equation(c.numerator, c.denominator, &e);
            for (k, (&ek, &uk)) in e.iter().zip(&expected).enumerate() {
                let out = pid.update(ek, 0.0, h);
                assert!(
                    (out.output - uk).abs() <= tol::RECURRENCE * (1.0 + uk.abs()),
                    "{disc:?} {filter:?} k = {k}: controller {} vs C(z) {uk}",
                    out.output
                );
                assert!((out.unsaturated() - out.output).abs() < 1e-12);
            }
        }
    }
    // Backward Euler without a filter: C(z) = Kp + Ki·h/(1 − z⁻¹) + Kd·(1 − z⁻¹)/h.
    let options = PidOptions {
        derivative_filter: DerivativeFilter::None,
        ..PidOptions::default()
    };
    let mut pid = Pid::new(
        ParallelGains {
            kp: 1.0,
            ki: 2.0,
            kd: 0.05,
        },
        options,
    )
    .unwrap();
    let c = pid.discrete_coefficients(h).unwrap();
    let expected = difference_equation(c.numerator, c.denominator, &e);
    for (&ek, &uk) in e.iter().zip(&expected) {
        assert!((pid.update(ek, 0.0, h).output - uk).abs() <= tol::RECURRENCE * (1.0 + uk.abs()));
    }
}

#[test]
fn continuous_coefficients_match_the_stated_formula() {
    let options = PidOptions {
        derivative_filter: DerivativeFilter::TimeConstant(0.05),
        ..PidOptions::default()
    };
    let pid: Pid<f64> = Pid::new(
        ParallelGains {
            kp: 3.0,
            ki: 4.0,
            kd: 0.6,
        },
        options,
    )
    .unwrap();
    let c = pid.continuous_coefficients();
    // ((Kp·Tf + Kd) s² + (Kp + Ki·Tf) s + Ki) / (Tf s² + s)
    assert!((c.numerator[0] - 0.75).abs() < 1e-12);
    assert!((c.numerator[1] - 3.2).abs() < 1e-12);
    assert_eq!(c.numerator[2], 4.0);
    assert_eq!(c.denominator, [0.05, 1.0, 0.0]);
    // C(jω) at ω = 2 from the coefficients equals Kp + Ki/(jω) + Kd·jω/(Tf·jω + 1).
    let w: f64 = 2.0;
    let (num_re, num_im) = (c.numerator[2] - c.numerator[0] * w * w, c.numerator[1] * w);
    let (den_re, den_im) = (-c.denominator[0] * w * w, c.denominator[1] * w);
    let d = den_re * den_re + den_im * den_im;
    let (re, im) = (
        (num_re * den_re + num_im * den_im) / d,
        (num_im * den_re - num_re * den_im) / d,
    );
    let (fr, fi) = (1.0, 0.05 * w); // Tf·jω + 1
    let fd = fr * fr + fi * fi;
    let d_re = 0.6 * w * fi / fd;
    let d_im = 0.6 * w * fr / fd;
    assert!((re - (3.0 + d_re)).abs() < 1e-12);
    assert!((im - (-4.0 / w + d_im)).abs() < 1e-12);
}

/// PI on G(s) = 1/(s + 1), exact ZOH discretisation, u limited to ±1.2, set point 1.
/// Returns the overshoot in % and the final error.
fn saturated_loop(anti_windup: AntiWindup<f64>) -> (f64, f64) {
    let h: f64 = 0.01;
    let a = (-h).exp();
    let options = PidOptions {
        output_min: -1.2,
        output_max: 1.2,
        anti_windup,
        ..PidOptions::default()
    };
    let mut pid = Pid::new(
        ParallelGains {
            kp: 2.0,
            ki: 8.0,
            kd: 0.0,
        },
        options,
    )
    .unwrap();
    let mut y = 0.0;
    let mut peak: f64 = 0.0;
    for _ in 0..2000 {
        let u = pid.update(1.0, y, h).output;
        assert!(u.abs() <= 1.2);
        y = a * y + (1.0 - a) * u;
        peak = peak.max(y);
    }
    ((peak - 1.0) * 100.0, 1.0 - y)
}

#[test]
fn anti_windup_reduces_the_overshoot_of_a_saturated_loop() {
    let (none, e_none) = saturated_loop(AntiWindup::None);
    let (clamping, e_clamp) = saturated_loop(AntiWindup::Clamping);
    let (back, e_back) = saturated_loop(AntiWindup::BackCalculation {
        tracking_time: 0.25,
    });
    // Measured (h = 10 ms, 20 s): no anti-windup 19.19 %, clamping 2.59 %,
    // back-calculation (Tt = 0.25 s) 3.65 %.
    println!("overshoot: none {none:.2} %, clamping {clamping:.2} %, back-calculation {back:.2} %");
    assert!(clamping < none && back < none);
    // Each loop recovers: it settles on the set point.
    for e in [e_none, e_clamp, e_back] {
        assert!(e.abs() < 1e-4);
    }
}

#[test]
fn controller_trait_drives_pid_and_f32_works() {
    let mut pid: Pid<f32> = Pid::new(
        StandardGains {
            kp: 1.0,
            ti: 1.0,
            td: 0.0,
        },
        PidOptions::default(),
    )
    .unwrap();
    let c: &mut dyn Controller<f32> = &mut pid;
    let mut u = [0.0f32];
    c.update(&[1.0], &[0.0], 0.5, &mut u);
    assert_eq!(u[0], 1.5);
    c.reset();
    c.update(&[1.0], &[0.0], 0.5, &mut u);
    assert_eq!(u[0], 1.5);
}

/// Named bounded ranges for the property tests.
mod strategies {
    use proptest::prelude::*;
    pub fn gain() -> impl Strategy<Value = f64> {
        -50.0..50.0f64
    }
    pub fn nonneg_gain() -> impl Strategy<Value = f64> {
        0.0..20.0f64
    }
    pub fn signal() -> impl Strategy<Value = f64> {
        -100.0..100.0f64
    }
    pub fn dt() -> impl Strategy<Value = f64> {
        1e-4..0.5f64
    }
    pub fn discretization() -> impl Strategy<Value = super::PidDiscretization> {
        prop_oneof![
            Just(super::PidDiscretization::ForwardEuler),
            Just(super::PidDiscretization::BackwardEuler),
            Just(super::PidDiscretization::Tustin)
        ]
    }
    pub fn anti_windup() -> impl Strategy<Value = super::AntiWindup<f64>> {
        prop_oneof![
            Just(super::AntiWindup::None),
            Just(super::AntiWindup::Clamping),
            (0.01..10.0f64)
                .prop_map(|tracking_time| super::AntiWindup::BackCalculation { tracking_time })
        ]
    }
}

proptest! {
    #![proptest_config(ProptestConfig {
        cases: 128,
        failure_persistence: Some(Box::new(proptest::test_runner::FileFailurePersistence::Direct(
            "tests/proptest-regressions/control.txt",
        ))),
        ..ProptestConfig::default()
    })]

    #[test]
    fn output_never_leaves_the_limits(
        kp in strategies::gain(), ki in strategies::gain(), kd in strategies::gain(),
        lo in -10.0..0.0f64, width in 0.0..20.0f64,
        disc in strategies::discretization(), aw in strategies::anti_windup(),
        samples in prop::collection::vec((strategies::signal(), strategies::signal(), strategies::dt()), 1..60),
    ) {
        let options = PidOptions {
            derivative_filter: DerivativeFilter::TimeConstant(0.05),
            output_min: lo,
            output_max: lo + width,
            anti_windup: aw,
            discretization: disc,
            ..PidOptions::default()
        };
        let mut pid = Pid::new(ParallelGains { kp, ki, kd }, options).unwrap();
        for (r, y, dt) in samples {
            let u = pid.update(r, y, dt).output;
            prop_assert!(u >= lo && u <= lo + width, "u = {} outside [{}, {}]", u, lo, lo + width);
        }
    }

    #[test]
    fn gain_changes_are_bumpless(
        kp in strategies::gain(), ki in strategies::gain(), kd in strategies::nonneg_gain(),
        kp2 in strategies::gain(), ki2 in strategies::gain(), kd2 in strategies::nonneg_gain(),
        b in 0.0..1.0f64,
        disc in strategies::discretization(),
        samples in prop::collection::vec((strategies::signal(), strategies::signal()), 1..30),
        h in 1e-3..0.1f64,
    ) {
        let options = PidOptions {
            derivative_filter: DerivativeFilter::TimeConstant(0.05),
            proportional_setpoint_weight: b,
            discretization: disc,
            ..PidOptions::default()
        };
        let mut pid = Pid::new(ParallelGains { kp, ki, kd }, options).unwrap();
        for &(r, y) in &samples {
            pid.update(r, y, h);
        }
        let (r, y) = *samples.last().unwrap();
        let mut unchanged = pid.clone();
        pid.set_gains(ParallelGains { kp: kp2, ki: ki2, kd: kd2 }).unwrap();
        let after = pid.update(r, y, h).output;
        let reference = unchanged.update(r, y, h).output;
        // The only admissible difference is the changed integral increment of this sample.
        let allowed = match disc {
            PidDiscretization::ForwardEuler => 0.0,
            _ => (ki2 - ki).abs() * h * (r - y).abs(),
        };
        let scale = 1e-9 * (1.0 + reference.abs() + after.abs());
        prop_assert!((after - reference).abs() <= allowed + scale,
            "jump {} > allowed {}", (after - reference).abs(), allowed);
    }

    #[test]
    fn sliding_mode_output_stays_within_limits(
        lambda in 0.0..10.0f64, rho in 0.0..10.0f64, k in 0.0..10.0f64, phi in 1e-3..1.0f64,
        samples in prop::collection::vec((strategies::signal(), strategies::signal(), strategies::dt()), 1..40),
    ) {
        let mut smc = SlidingMode::new(SlidingModeOptions {
            surface_slope: lambda, integral_weight: 1.0, switching_gain: rho, linear_gain: k,
            switching: SwitchingFunction::Tanh { boundary_layer: phi },
            output_min: -2.0, output_max: 3.0,
        }).unwrap();
        for (r, y, dt) in samples {
            let u = smc.update(r, y, dt).output;
            prop_assert!((-2.0..=3.0).contains(&u));
        }
    }
}

/// The plant G(s) = 1/(s·(s + 1)) (position y, velocity v), exact ZOH step of length h.
fn plant_step(y: &mut f64, v: &mut f64, u: f64, h: f64) {
    let a = (-h).exp();
    let y_next = *y + (1.0 - a) * *v + (h - (1.0 - a)) * u;
    *v = a * *v + (1.0 - a) * u;
    *y = y_next;
}

/// Total variation Σ|u_k − u_{k−1}| of the control and the final error for one switching
/// function, set point 1, 5 s at h = 1 ms.
fn chattering(switching: SwitchingFunction<f64>) -> (f64, f64) {
    let h = 1e-3;
    let mut smc = SlidingMode::new(SlidingModeOptions {
        surface_slope: 2.0,
        switching_gain: 2.0,
        linear_gain: 0.0,
        switching,
        ..SlidingModeOptions::default()
    })
    .unwrap();
    let (mut y, mut v) = (0.0, 0.0);
    let mut previous = 0.0;
    let mut tv = 0.0;
    for k in 0..5000 {
        let mut u = [0.0];
        Controller::update(&mut smc, &[1.0, 0.0], &[y, v], h, &mut u);
        if k > 0 {
            tv += (u[0] - previous).abs();
        }
        previous = u[0];
        plant_step(&mut y, &mut v, u[0], h);
    }
    (tv, 1.0 - y)
}

#[test]
fn boundary_layer_reduces_chattering() {
    let (tv_sign, e_sign) = chattering(SwitchingFunction::Sign);
    let (tv_sat, e_sat) = chattering(SwitchingFunction::Saturation {
        boundary_layer: 0.05,
    });
    let (tv_tanh, e_tanh) = chattering(SwitchingFunction::Tanh {
        boundary_layer: 0.05,
    });
    // Measured: total variation of u over 5 s — sign 15144, sat(s/0.05) 3.84, tanh(s/0.05) 3.80;
    // final errors 1.1e-6 (sign), 9.0e-5 (sat, tanh): the boundary layer trades a small error
    // band for a smooth control.
    println!("TV(u): sign {tv_sign:.1}, saturation {tv_sat:.2}, tanh {tv_tanh:.2}; errors {e_sign:.2e} {e_sat:.2e} {e_tanh:.2e}");
    assert!(tv_sat < tv_sign / 10.0 && tv_tanh < tv_sign / 10.0);
    for e in [e_sign, e_sat, e_tanh] {
        assert!(e.abs() < 0.02);
    }
}

#[test]
fn sliding_pid_chatters_less_with_a_boundary_layer_and_tracks() {
    let run = |switching| {
        let h = 1e-3;
        let mut c: SlidingPid<f64> = SlidingPid::new(SlidingPidOptions {
            kp: 4.0,
            ki: 2.0,
            kd: 2.0,
            surface_constant: 0.5,
            switching,
            ..SlidingPidOptions::default()
        })
        .unwrap();
        let (mut y, mut v) = (0.0, 0.0);
        let (mut tv, mut prev) = (0.0f64, 0.0f64);
        for k in 0..20000 {
            let u = c.update_with_rates(1.0, y, 0.0, v, h).output;
            if k > 0 {
                tv += (u - prev).abs();
            }
            prev = u;
            plant_step(&mut y, &mut v, u, h);
        }
        (tv, 1.0 - y)
    };
    let (tv_sign, e_sign) = run(SwitchingFunction::Sign);
    let (tv_sat, e_sat) = run(SwitchingFunction::Saturation {
        boundary_layer: 0.05,
    });
    // Measured over 20 s: TV(u) sign 42.6, saturation 7.96; final errors 3.3e-5, 5.8e-5.
    println!("sliding-PID TV(u): sign {tv_sign:.3}, saturation {tv_sat:.3}; errors {e_sign:.2e} {e_sat:.2e}");
    assert!(tv_sat <= tv_sign);
    assert!(e_sign.abs() < 1e-2 && e_sat.abs() < 1e-2);
}
