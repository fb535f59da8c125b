//! Issue 12, time-domain half: special-float and extreme-magnitude properties of every
//! constructor and main function of simulate, response, delay, integrate, control, tuning,
//! linearize, metrics and plants (never a panic; either a typed error or a finite, valid
//! result), and a bounded "fuzz" of the controllers (random gains, limits and measurement
//! sequences with NaN/∞: the output is always finite and inside the limits).

// `for r in [a, b] { if let Ok(r) = r { .. } }` reads as "each result that is Ok".
#![allow(clippy::manual_flatten)]

use kendali::control::{
    AntiWindup, DerivativeFilter, ParallelGains, Pid, PidDiscretization as Discretization,
    PidOptions, SlidingMode, SlidingModeOptions, SlidingPid, SlidingPidOptions, StateFeedback,
    StateFeedbackOptions, SwitchingFunction,
};
use kendali::delay::{pade, DelayedTransferFunction};
use kendali::integrate::{ClosureSystem, Dopri5, Dopri5Options, Euler, FixedStep, Heun, Rk4};
use kendali::linearize::{linearize, trim, NonlinearModel, Scalar, TrimOptions, TrimSpec};
use kendali::plants::{DcMotor, DualRotorBeam, Quadrotor};
use kendali::simulate::{simulate, Actuator, Signal, SimulationOptions};
use kendali::tuning::{
    amigo, chien_hrones_reswick, cohen_coon, imc, simc_pi, ziegler_nichols_open_loop, ChrOvershoot,
    ChrResponse, ControllerType, DesignSweep, FopdtParameters, PidDesign, StepTest, SweepOptions,
};
use kendali::{IntegralCriteria, StepInfo, StepInfoOptions, TransferFunction};
use proptest::prelude::*;

/// Ordinary values mixed with every special float and extreme magnitude.
fn wild() -> impl Strategy<Value = f64> {
    prop_oneof![
        6 => -1e3f64..1e3,
        1 => Just(0.0),
        1 => Just(-0.0),
        1 => Just(f64::NAN),
        1 => Just(f64::INFINITY),
        1 => Just(f64::NEG_INFINITY),
        1 => Just(5e-324),
        1 => Just(1e-300),
        1 => Just(-1e-300),
        1 => Just(1e300),
        1 => Just(-1e300),
        1 => Just(f64::MAX),
    ]
}

/// Positive values over the whole range, with the specials.
fn wild_positive() -> impl Strategy<Value = f64> {
    prop_oneof![
        6 => (-12.0f64..12.0).prop_map(|e| 10f64.powf(e)),
        1 => Just(0.0),
        1 => Just(f64::NAN),
        1 => Just(f64::INFINITY),
        1 => Just(5e-324),
        1 => Just(1e300),
        1 => Just(-1.0),
    ]
}

/// Cases per property: `KENDALI_EXTREMES_CASES`, default 64.
fn cases() -> u32 {
    std::env::var("KENDALI_EXTREMES_CASES")
        .ok()
        .and_then(|v| v.parse().ok())
        .unwrap_or(64)
}

fn finite(v: &[f64]) -> bool {
    v.iter().all(|x| x.is_finite())
}

fn limits() -> impl Strategy<Value = (f64, f64)> {
    (wild(), wild()).prop_map(|(a, b)| {
        let (lo, hi) = if a <= b { (a, b) } else { (b, a) };
        (lo, hi)
    })
}

fn in_limits(u: f64, lo: f64, hi: f64) -> bool {
    u.is_finite() && u >= lo && u <= hi
}

struct Scaled(f64);
impl NonlinearModel for Scaled {
    fn states(&self) -> usize {
        2
    }
    fn inputs(&self) -> usize {
        1
    }
    fn outputs(&self) -> usize {
        1
    }
    fn dynamics<T: Scalar>(&self, x: &[T], u: &[T], dx: &mut [T]) {
        let c = T::from_f64(self.0);
        dx[0] = c * x[1];
        dx[1] = c * (u[0] - x[0]) - x[1].sin();
    }
    fn output<T: Scalar>(&self, x: &[T], _u: &[T], y: &mut [T]) {
        y[0] = x[0];
    }
}

proptest! {
    // 64 cases each in `cargo test`; `.ci/run` runs a deeper, still bounded pass
    // (KENDALI_EXTREMES_CASES=2000) as the fuzz stand-in on machines without nightly.
    #![proptest_config(ProptestConfig::with_cases(cases()))]

    // ------------------------------------------------------------------ control (fuzz)

    #[test]
    fn pid_output_stays_in_its_limits(
        kp in wild(), ki in wild(), kd in wild(), tf in wild_positive(), tt in wild_positive(),
        (lo, hi) in limits(), aw in 0usize..3, disc in 0usize..3,
        samples in prop::collection::vec((wild(), wild(), wild_positive()), 1..40),
    ) {
        let options = PidOptions {
            output_min: lo,
            output_max: hi,
            derivative_filter: DerivativeFilter::TimeConstant(tf),
            anti_windup: [AntiWindup::Clamping, AntiWindup::None, AntiWindup::BackCalculation { tracking_time: tt }][aw],
            discretization: [Discretization::BackwardEuler, Discretization::ForwardEuler, Discretization::Tustin][disc],
            ..PidOptions::default()
        };
        if let Ok(mut pid) = Pid::new(ParallelGains { kp, ki, kd }, options) {
            let (lo, hi) = (options.output_min, options.output_max);
            for (k, &(r, y, dt)) in samples.iter().enumerate() {
                let u = pid.update(r, y, dt).output;
                prop_assert!(in_limits(u, lo, hi), "sample {k}: u = {u} outside [{lo}, {hi}]");
                prop_assert!(pid.integral().is_finite());
            }
            prop_assert!(pid.fault_count() as usize <= samples.len() * 2);
        }
    }

    #[test]
    fn pid_recovers_after_faults(kp in 0.1f64..10.0, ki in 0.0f64..10.0, bad in wild()) {
        let mut pid = Pid::new(ParallelGains { kp, ki, kd: 0.0 }, PidOptions::default()).unwrap();
        let _ = pid.update(bad, bad, 0.01);
        let _ = pid.update(1.0, bad, bad);
        // a finite sample afterwards gives a finite, correct P term
        let out = pid.update(1.0, 0.0, 0.01);
        prop_assert!(out.output.is_finite());
        prop_assert!((out.proportional - kp).abs() <= 1e-12 * kp);
    }

    #[test]
    fn sliding_mode_output_stays_in_its_limits(
        slope in wild(), weight in wild(), gain in wild(), linear in wild(), phi in wild_positive(),
        (lo, hi) in limits(), sw in 0usize..3,
        samples in prop::collection::vec((wild(), wild(), wild_positive()), 1..40),
    ) {
        let switching = [SwitchingFunction::Sign, SwitchingFunction::Saturation { boundary_layer: phi }, SwitchingFunction::Tanh { boundary_layer: phi }][sw];
        let o = SlidingModeOptions { surface_slope: slope, integral_weight: weight, switching_gain: gain, linear_gain: linear, switching, output_min: lo, output_max: hi };
        if let Ok(mut c) = SlidingMode::new(o) {
            for &(r, y, dt) in &samples {
                let u = c.update(r, y, dt).output;
                prop_assert!(in_limits(u, lo, hi), "u = {u} outside [{lo}, {hi}]");
            }
        }
        let o = SlidingPidOptions { kp: slope, ki: weight, kd: gain, surface_constant: linear, switching, output_min: lo, output_max: hi };
        if let Ok(mut c) = SlidingPid::new(o) {
            for &(r, y, dt) in &samples {
                let u = c.update(r, y, dt).output;
                prop_assert!(in_limits(u, lo, hi), "u = {u} outside [{lo}, {hi}]");
                prop_assert!(c.integral().is_finite());
            }
        }
    }

    #[test]
    fn state_feedback_output_stays_in_its_limits(
        k in prop::collection::vec(wild(), 2), nr in wild(), (lo, hi) in limits(),
        samples in prop::collection::vec((wild(), wild(), wild(), wild_positive()), 1..30),
    ) {
        let o = StateFeedbackOptions { reference_gain: [[nr]], output_min: [lo], output_max: [hi], ..Default::default() };
        if let Ok(mut sf) = StateFeedback::<f64, 2, 1, 1>::new([[k[0], k[1]]], o) {
            for &(r, x0, x1, dt) in &samples {
                let u = sf.update(&[r], &[x0, x1], dt)[0];
                prop_assert!(in_limits(u, lo, hi), "u = {u} outside [{lo}, {hi}]");
            }
        }
    }

    // ------------------------------------------------------------------ simulate

    #[test]
    fn simulate_is_typed_and_bounded(
        ts in wild_positive(), duration in wild_positive(), (lo, hi) in limits(), rate in wild_positive(),
        kp in wild(), r in wild(),
    ) {
        let mut pid = match Pid::new(ParallelGains { kp, ki: 0.0, kd: 0.0 }, PidOptions::default()) {
            Ok(p) => p,
            Err(_) => return Ok(()),
        };
        let step = if r.is_finite() { vec![Signal::step(0.0, r)] } else { vec![] };
        let o = SimulationOptions {
            sample_time: ts,
            duration,
            setpoint: step,
            actuator: Actuator { min: lo, max: hi, rate },
            max_samples: 5_000,
            ..Default::default()
        };
        if let Ok(res) = simulate(&DcMotor::published(), &mut pid, [0.0, 0.0], &o) {
            prop_assert!(res.len() <= 5_000);
            prop_assert!(finite(res.y(0)) && finite(res.t()));
            prop_assert!(res.u(0).iter().all(|&u| in_limits(u, lo, hi)));
        }
    }

    // ------------------------------------------------------------------ response, delay

    #[test]
    fn responses_are_finite_or_typed(
        num in prop::collection::vec(wild(), 1..3), den in prop::collection::vec(wild(), 1..4),
        dt in wild_positive(), n in 1usize..200,
    ) {
        if let Ok(g) = TransferFunction::new(&num, &den) {
            let t: Vec<f64> = (0..n).map(|k| k as f64 * dt).collect();
            if finite(&t) {
                for r in [g.step_response(&t), g.impulse_response(&t), g.forced_response(&t, &vec![1.0; n])] {
                    if let Ok(r) = r {
                        prop_assert!(finite(&r.output(0)));
                    }
                }
            }
        }
    }

    #[test]
    fn delayed_responses_are_finite_or_typed(
        gain in wild(), dead in wild_positive(), tau in wild_positive(), dt in wild_positive(), n in 1usize..100,
    ) {
        let t: Vec<f64> = (0..n).map(|k| k as f64 * dt).collect();
        if let Ok(g) = DelayedTransferFunction::fopdt(gain, dead, tau) {
            if let Ok(y) = g.step_response(&t) {
                prop_assert!(finite(&y.output(0)));
            }
            if let Ok(y) = g.feedback_step_response(&t) {
                prop_assert!(finite(&y.output(0)));
            }
            if let Ok(p) = g.pade_approximation(3) {
                prop_assert!(finite(p.num().coeffs()) && finite(p.den().coeffs()));
            }
        }
        if let Ok(g) = DelayedTransferFunction::ipdt(gain, dead) {
            if let Ok(y) = g.step_response(&t) {
                prop_assert!(finite(&y.output(0)));
            }
        }
    }

    #[test]
    fn pade_is_finite_or_typed(delay in wild(), order in 0usize..30) {
        if let Ok(p) = pade(delay, order) {
            prop_assert!(finite(p.num().coeffs()) && finite(p.den().coeffs()));
        }
    }

    // ------------------------------------------------------------------ integrate

    #[test]
    fn fixed_step_results_are_finite_or_typed(a in wild(), b in wild(), x0 in wild(), h in wild_positive(), n in 1usize..200) {
        let sys = ClosureSystem::new(1, move |_t, x: &[f64], dx: &mut [f64]| dx[0] = a * x[0] + b);
        let t: Vec<f64> = (0..=n).map(|k| k as f64 * h).collect();
        for r in [
            Euler::new().integrate(&sys, &[x0], &t),
            Heun::new().integrate(&sys, &[x0], &t),
            Rk4::new().integrate(&sys, &[x0], &t),
        ] {
            if let Ok(s) = r {
                prop_assert!(s.states().iter().all(|x| x[0].is_finite()));
            }
        }
    }

    #[test]
    fn dopri5_is_finite_or_typed(a in wild(), x0 in wild(), t_end in wild_positive(), rtol in wild_positive()) {
        let sys = ClosureSystem::new(1, move |_t, x: &[f64], dx: &mut [f64]| dx[0] = a * x[0].sin() - x[0]);
        let o = Dopri5Options { rtol: rtol.into(), max_steps: 20_000, ..Dopri5Options::default() };
        if let Ok(mut d) = Dopri5::new(o) {
            let mut x = [x0];
            if d.advance(&sys, 0.0, &mut x, t_end).is_ok() {
                prop_assert!(x[0].is_finite());
            }
        }
    }

    // ------------------------------------------------------------------ metrics

    #[test]
    fn metrics_are_finite_or_typed(y in prop::collection::vec(wild(), 0..60), scale in wild_positive()) {
        let t: Vec<f64> = (0..y.len()).map(|k| k as f64 * scale).collect();
        if let Ok(s) = StepInfo::from_samples(&t, &y, StepInfoOptions::default()) {
            prop_assert!(finite(&[s.rise_time, s.delay_time, s.peak, s.peak_time, s.steady_state, s.initial_value]));
            prop_assert!(s.rise_time >= 0.0 && s.peak_time >= t[0]);
        }
        if let Ok(c) = IntegralCriteria::new(&t, &y) {
            prop_assert!(finite(&[c.iae, c.ise, c.itae, c.itse]));
            prop_assert!(c.iae >= 0.0 && c.ise >= 0.0);
        }
    }

    // ------------------------------------------------------------------ tuning

    #[test]
    fn tuning_rules_give_finite_gains_or_errors(gain in wild(), dead in wild(), tau in wild(), lambda in wild()) {
        let m = FopdtParameters { gain, dead_time: dead, time_constant: tau };
        for c in [ControllerType::P, ControllerType::Pi, ControllerType::Pid] {
            for t in [
                ziegler_nichols_open_loop(c, &m),
                cohen_coon(c, &m),
                amigo(c, &m),
                chien_hrones_reswick(c, ChrResponse::SetPoint, ChrOvershoot::Zero, &m),
                imc(c, &m, lambda),
            ] {
                if let Ok(t) = t {
                    prop_assert!(t.kp().is_finite() && t.kp() != 0.0, "{t:?}");
                    prop_assert!(t.ki().is_finite() && t.kd().is_finite(), "{t:?}");
                }
            }
        }
        if let Ok(t) = simc_pi(&m, Some(lambda)) {
            prop_assert!(t.kp().is_finite() && t.ki().is_finite());
        }
    }

    #[test]
    fn step_test_identification_is_finite_or_typed(k in wild(), scale in wild_positive(), y0 in wild()) {
        let t: Vec<f64> = (0..100).map(|i| i as f64 * 0.1 * scale).collect();
        let y: Vec<f64> = t.iter().map(|&ti| y0 + k * (1.0 - (-(ti / scale - 1.0).max(0.0)).exp())).collect();
        if let Ok(st) = StepTest::new(&t, &y, 1.0) {
            for id in [st.two_point(0.283, 0.632), st.smith(), st.inflection_tangent()] {
                if let Ok(id) = id {
                    prop_assert!(finite(&[id.model.gain, id.model.dead_time, id.model.time_constant]));
                }
            }
        }
    }

    #[test]
    fn design_sweep_ms_is_at_least_one(a in wild_positive(), kp in wild(), ki in wild()) {
        if let Ok(g) = TransferFunction::new(&[1.0], &[1.0, a]) {
            if let Ok(s) = DesignSweep::new(&g, SweepOptions { samples: 200, ..SweepOptions::default() }) {
                let d = PidDesign { gains: ParallelGains { kp, ki, kd: 0.0 }, filter_time_constant: 0.0 };
                let m = s.evaluate(&[d]);
                prop_assert!(m[0].ms.is_some_and(|ms| ms >= 1.0) || m[0].step.is_err(), "{:?}", m[0]);
            }
        }
    }

    // ------------------------------------------------------------------ linearize, plants

    #[test]
    fn trim_and_linearize_are_finite_or_typed(c in wild(), x0 in wild(), x1 in wild(), u in wild(), iters in 0usize..60) {
        let spec = TrimSpec { x: vec![x0, x1], u: vec![u], free_states: vec![1], free_inputs: vec![0], ..Default::default() };
        if let Ok(p) = trim(&Scaled(c), &spec, TrimOptions { max_iterations: iters, ..TrimOptions::default() }) {
            prop_assert!(finite(&p.x) && finite(&p.u) && p.residual <= 1e-9);
        }
        if let Ok(ss) = linearize(&Scaled(c), &[x0, x1], &[u]) {
            prop_assert!(finite(ss.a().as_slice()) && finite(ss.b().as_slice()));
        }
    }

    #[test]
    fn plant_constructors_are_finite_or_typed(p in prop::collection::vec(wild(), 5)) {
        if let Ok(m) = DcMotor::new(p[0], p[1], p[2], p[3], p[4]) {
            if let Ok(g) = m.transfer_function() {
                prop_assert!(finite(g.num().coeffs()) && finite(g.den().coeffs()));
            }
        }
        if let Ok(b) = DualRotorBeam::new(p[0], p[1], p[2], p[3]) {
            if let Ok(g) = b.transfer_function(p[4]) {
                prop_assert!(finite(g.den().coeffs()));
            }
            if let Ok(b) = b.with_masses(p[2], p[3]) {
                let _ = b.equilibrium_input(p[4]);
            }
        }
        if let Ok(q) = Quadrotor::published().with_arm_length(p[0]) {
            prop_assert!(q.arm_length().is_finite() && q.hover_speed().is_finite());
        }
    }
}
