//! Integration tests of `kendali::tuning::identification`: closed forms, study 4's tangent
//! tables recomputed from the stated plants, study 1's beam, typed errors, and a proptest on
//! random true FOPDTs.

use kendali::delay::DelayedTransferFunction;
use kendali::tuning::StepTest;
use kendali::{Error, StepInfo, StepInfoOptions, TransferFunction};
use proptest::prelude::*;

/// Tolerances. Policy: methods exact for an FOPDT are compared at 1e-6 relative on fine grids
/// (the crossings are interpolated linearly: error O(h²·y'')); the inflection tangent at the
/// O((w·h)²) of its local line fit; published figures at their printed precision or at the
/// stated, explained discrepancy.
mod tol {
    /// The final value is the mean of the record's last 5 %, still e^(−(t_end − L)/T) ≈ 1e-6
    /// short of K on these records; ln() amplifies it by a few.
    pub const EXACT_METHOD: f64 = 1e-5;
    pub const INFLECTION: f64 = 1e-4;
}

fn grid(t_end: f64, n: usize) -> Vec<f64> {
    (0..n).map(|k| t_end * k as f64 / (n - 1) as f64).collect()
}

#[test]
fn true_fopdt_is_recovered_by_every_method() {
    let (k, l, tc) = (2.5, 0.8, 1.7);
    let t = grid(25.0, 25_001);
    let y = DelayedTransferFunction::fopdt(k, l, tc)
        .unwrap()
        .step_response(&t)
        .unwrap()
        .output(0);
    let test = StepTest::new(&t, &y, 1.0).unwrap();
    for id in [test.smith().unwrap(), test.two_point(0.1, 0.9).unwrap()] {
        assert!((id.model.gain - k).abs() < tol::EXACT_METHOD * k, "{id:?}");
        assert!((id.model.dead_time - l).abs() < tol::EXACT_METHOD, "{id:?}");
        assert!(
            (id.model.time_constant - tc).abs() < tol::EXACT_METHOD,
            "{id:?}"
        );
    }
    // Area method: trapezoidal integrals, O(h) at the kink at t = L.
    let a = test.area().unwrap();
    assert!((a.model.dead_time - l).abs() < 1e-3 && (a.model.time_constant - tc).abs() < 1e-3);
    // Inflection tangent of an FOPDT: the steepest point is the kink at t = L, slope K/T.
    let i = test.inflection_tangent().unwrap();
    assert!((i.model.dead_time - l).abs() < 5e-3, "{i:?}");
    assert!((i.model.time_constant - tc).abs() < 5e-3, "{i:?}");
}

/// 1/(s + 1)²: y = 1 − (1 + t)e^(−t), inflection at t = 1 with slope 1/e and y = 1 − 2/e, so
/// the tangent gives L = 3 − e = 0.28172, T = e (Åström & Hägglund 1995, §2.7 construction).
#[test]
fn second_order_inflection_tangent_matches_analytic() {
    let t = grid(20.0, 8001);
    let y: Vec<f64> = t.iter().map(|&t| 1.0 - (1.0 + t) * (-t).exp()).collect();
    let id = StepTest::new(&t, &y, 1.0)
        .unwrap()
        .inflection_tangent()
        .unwrap();
    let e = std::f64::consts::E;
    assert!(
        (id.model.dead_time - (3.0 - e)).abs() < tol::INFLECTION,
        "{id:?}"
    );
    assert!(
        (id.model.time_constant - e).abs() < tol::INFLECTION,
        "{id:?}"
    );
}

/// Study 4, DC motor ω/V = K/(L·J·s² + (B·L + R·J)·s + B·R + K²) = 0.01/(0.005 s² + 0.06 s +
/// 0.1001). Every symmetric pair gives a line that crosses y₀ BEFORE the step: L < 0, so the
/// method does not apply and the identification returns `NonPositiveDeadTime` with the values.
/// The published L are the magnitudes of these (sign dropped): |L| agrees within 0.005 s and T
/// within 0.011 s; the residual differences (growing from 40/60 to 10/90) are the study's
/// crossing times read at sample instants of a coarse Matlab grid instead of interpolated
/// (reading at 1 ms samples reproduces 40/60 exactly: 0.0615, 1.0350). The gains then follow
/// from the study's gainless ZN table with |L|; they differ from the published ones by the same
/// relative amounts (Kp ∝ T/L up to 1.5 %, Ki ∝ T/L² up to 3 %).
#[test]
fn study4_dc_motor_tangent_table() {
    let g = TransferFunction::new(&[0.01], &[0.005, 0.06, 0.1001]).unwrap();
    let t = grid(10.0, 20_001);
    let y = g.step_response(&t).unwrap().output(0);
    let test = StepTest::new(&t, &y, 1.0).unwrap();
    // (lower, published L, T, Kp, Ki, Kd, computed L, T)
    let rows = [
        (
            0.4, 0.0615, 1.0350, 20.1951, 164.1880, 0.6210, -0.06242, 1.03510,
        ),
        (
            0.3, 0.0877, 1.0875, 14.8718, 84.7396, 0.6525, -0.08695, 1.08416,
        ),
        (
            0.2, 0.1390, 1.1900, 10.2734, 36.9546, 0.7140, -0.13852, 1.18728,
        ),
        (
            0.1, 0.2584, 1.4288, 6.6357, 12.8412, 0.8573, -0.25427, 1.41879,
        ),
    ];
    for (lower, l_pub, t_pub, kp_pub, ki_pub, kd_pub, l_ours, t_ours) in rows {
        let Err(Error::NonPositiveDeadTime {
            dead_time,
            time_constant,
            ..
        }) = test.symmetric_tangent(lower)
        else {
            panic!("pair {lower}: expected L <= 0");
        };
        assert!(
            (dead_time - l_ours).abs() < 1e-4 && (time_constant - t_ours).abs() < 1e-4,
            "{lower}: {dead_time} {time_constant}"
        );
        assert!(
            (dead_time.abs() - l_pub).abs() < 0.005,
            "|L| {dead_time} vs published {l_pub}"
        );
        assert!(
            (time_constant - t_pub).abs() < 0.011,
            "T {time_constant} vs published {t_pub}"
        );
        let l = dead_time.abs();
        let (kp, ti, td) = (1.2 * time_constant / l, 2.0 * l, 0.5 * l);
        assert!((kp / kp_pub - 1.0).abs() < 0.016, "Kp {kp} vs {kp_pub}");
        assert!(
            (kp / ti / ki_pub - 1.0).abs() < 0.031,
            "Ki {} vs {ki_pub}",
            kp / ti
        );
        assert!(
            (kp * td / kd_pub - 1.0).abs() < 0.008,
            "Kd {} vs {kd_pub}",
            kp * td
        );
        // The published gains are self-consistent with the published L, T (printed precision).
        assert!((1.2 * t_pub / l_pub / kp_pub - 1.0).abs() < 2e-3);
    }
}

/// The study's published closed-loop metrics of the DC motor with the published 20/80 gains
/// and the unfiltered PID (Kd·s² + Kp·s + Ki)/s: rise 0.6, settling 2.01, peak time 1.24,
/// overshoot 10.4 % — reproduced to their printed digits.
#[test]
fn study4_dc_motor_closed_loop_20_80() {
    let g = TransferFunction::new(&[0.01], &[0.005, 0.06, 0.1001]).unwrap();
    let c = TransferFunction::new(&[0.7140, 10.2734, 36.9546], &[1.0, 0.0]).unwrap();
    let cl = c.try_mul(&g).unwrap().feedback_unity().unwrap();
    let info = StepInfo::from_transfer_function(&cl, StepInfoOptions::default()).unwrap();
    assert!((info.rise_time - 0.6).abs() < 0.01, "{info:?}");
    assert!(
        (info.settling_time.unwrap() - 2.01).abs() < 0.01,
        "{info:?}"
    );
    assert!((info.peak_time - 1.24).abs() < 0.01, "{info:?}");
    assert!((info.overshoot - 10.4).abs() < 0.1, "{info:?}");
}

/// Study 4, AVR. Open loop 500·K_A/(s⁴ + 33.5 s³ + 307.5 s² + 775 s + 500): its normalised
/// step response does not depend on K_A (K_A only scales it), and the symmetric tangents give
/// L = 0.1249, 0.0746 s for 40/60 and 30/70 and L < 0 (typed error) for 20/80 and 10/90.
/// None of that matches the published table (L ≈ 0.16, T = 0.02, 0.01, 0.0067, 0.01).
/// The published L ≈ 0.16 s is instead the delay of the CLOSED loop with K_A = 10,
/// V_t/V_ref = (250 s + 5000)/(s⁴ + 33.5 s³ + 307.5 s² + 775 s + 5500): interpolated it gives
/// L = 0.1590, 0.1567, 0.1521, 0.1430 s against the published 0.1625, 0.1600, 0.1558, 0.1600
/// (read at the samples of a 10 ms grid: 0.185, 0.160, 0.160, 0.154 — 30/70 equal to the
/// published 0.1600). That response gives T = 0.285 … 0.317 s; the published
/// T is 15–45× smaller and follows from no stated plant (identical rows 30/70 and 10/90 point
/// to a slope read between two samples). The published Kp, Ti, Td, Ki, Kd do follow from the
/// published L, T by the study's gainless ZN table, which this test checks too.
#[test]
fn study4_avr_tangent_table() {
    let open = TransferFunction::new(&[5000.0], &[1.0, 33.5, 307.5, 775.0, 500.0]).unwrap();
    let t = grid(20.0, 40_001);
    let y = open.step_response(&t).unwrap().output(0);
    let test = StepTest::new(&t, &y, 1.0).unwrap();
    let a = test.symmetric_tangent(0.4).unwrap();
    assert!(
        (a.model.dead_time - 0.1249).abs() < 1e-3 && (a.model.time_constant - 2.3129).abs() < 1e-3
    );
    assert!((a.model.gain - 10.0).abs() < 1e-6);
    let b = test.symmetric_tangent(0.3).unwrap();
    assert!((b.model.dead_time - 0.0746).abs() < 1e-3);
    for (lower, l_expected) in [(0.2, -0.0314), (0.1, -0.2700)] {
        match test.symmetric_tangent(lower) {
            Err(Error::NonPositiveDeadTime { dead_time, .. }) => {
                assert!((dead_time - l_expected).abs() < 1e-3, "{dead_time}")
            }
            other => panic!("expected L <= 0, got {other:?}"),
        }
    }
    let closed =
        TransferFunction::new(&[250.0, 5000.0], &[1.0, 33.5, 307.5, 775.0, 5500.0]).unwrap();
    // Lightly damped (settling 19.1 s): a 100 s record for the final value.
    let t = grid(100.0, 100_001);
    let y = closed.step_response(&t).unwrap().output(0);
    let test = StepTest::new(&t, &y, 1.0).unwrap();
    for (lower, l_expected, t_expected) in [
        (0.4, 0.1590, 0.2847),
        (0.3, 0.1567, 0.2893),
        (0.2, 0.1521, 0.2984),
        (0.1, 0.1430, 0.3167),
    ] {
        let id = test.symmetric_tangent(lower).unwrap();
        assert!((id.model.dead_time - l_expected).abs() < 1e-3, "{id:?}");
        assert!((id.model.time_constant - t_expected).abs() < 1e-3, "{id:?}");
    }
    // Published rows: (L, T, Ti, Td, Kp, Ki, Kd) consistent with Kp = 1.2 T/L, Ti = 2L, Td = L/2.
    for (l, tc, ti, td, kp, ki, kd) in [
        (
            0.1625f64, 0.0200f64, 0.3250f64, 0.0813f64, 0.1477f64, 0.4544f64, 0.0120f64,
        ),
        (0.1600, 0.0100, 0.3200, 0.0800, 0.0750, 0.2344, 0.0060),
        (0.1558, 0.0067, 0.3117, 0.0779, 0.0513, 0.1647, 0.0040),
    ] {
        assert!((2.0 * l - ti).abs() < 1e-3 && (0.5 * l - td).abs() < 1e-3);
        assert!((1.2 * tc / l / kp - 1.0).abs() < 0.02);
        assert!((kp / ti / ki - 1.0).abs() < 0.02 && (kp * td - kd).abs() < 1e-3);
    }
}

/// Study 1's beam G = 0.9545/(s² + 3.0303 s) = 0.315/(s·(0.33 s + 1)) integrates: no FOPDT
/// applies (typed error `NoSteadyState`), the IPDT asymptote gives Kv = 0.315 and L = 0.33 s =
/// j/B — the lag shows up as the dead time, which is the study's L = 0.33. The study's
/// K = 6.326 is no steady-state gain (there is none); it equals y(t_end) of a finite record,
/// 0.315·(t − 0.33) = 6.326 at t ≈ 20.4 s (or, with the published 9.5/(s² + 3.0303 s), at
/// t ≈ 2.35 s) — which one cannot be told. T = 0.22 s follows from nothing we can reconstruct.
#[test]
fn study1_beam_is_integrating() {
    let beam = TransferFunction::new(&[0.9545], &[1.0, 3.0303, 0.0]).unwrap();
    let t = grid(20.0, 20_001);
    let y = beam.step_response(&t).unwrap().output(0);
    let test = StepTest::new(&t, &y, 1.0).unwrap();
    assert!(matches!(
        test.inflection_tangent(),
        Err(Error::NoSteadyState { .. })
    ));
    assert!(matches!(test.smith(), Err(Error::NoSteadyState { .. })));
    let id = test.ipdt().unwrap();
    assert!(
        (id.model.velocity_gain - 0.9545 / 3.0303).abs() < 1e-6,
        "{id:?}"
    );
    assert!((id.model.dead_time - 1.0 / 3.0303).abs() < 1e-5, "{id:?}");
    let t_at: f64 = 6.326 / (0.9545 / 3.0303) + 1.0 / 3.0303;
    assert!((t_at - 20.41).abs() < 0.01);
}

#[test]
fn typed_errors_when_methods_do_not_apply() {
    let t = grid(10.0, 1001);
    // First-order lag: every line through the start gives L <= 0.
    let y: Vec<f64> = t.iter().map(|&t| 1.0 - (-t).exp()).collect();
    let test = StepTest::new(&t, &y, 1.0).unwrap();
    assert!(matches!(
        test.inflection_tangent(),
        Err(Error::NonPositiveDeadTime { .. })
    ));
    // Too few samples.
    assert!(matches!(
        StepTest::new(&t[..5], &y[..5], 1.0),
        Err(Error::RecordTooShort { .. })
    ));
    // Too noisy: deterministic pseudo-noise of 20 % of the step.
    let mut s: u64 = 7;
    let noisy: Vec<f64> = y
        .iter()
        .map(|v| {
            s = s
                .wrapping_mul(6364136223846793005)
                .wrapping_add(1442695040888963407);
            v + 0.4 * ((s >> 11) as f64 / (1u64 << 53) as f64 - 0.5) * 2.0
        })
        .collect();
    let test = StepTest::new(&t, &noisy, 1.0).unwrap();
    assert!(
        matches!(test.smith(), Err(Error::MethodNotApplicable { .. })),
        "{:?}",
        test.smith()
    );
    // Still moving at the end.
    let short = grid(1.0, 101);
    let y: Vec<f64> = short.iter().map(|&t| 1.0 - (-t).exp()).collect();
    assert!(matches!(
        StepTest::new(&short, &y, 1.0).unwrap().area(),
        Err(Error::NoSteadyState { .. })
    ));
    // Bad pair.
    assert!(matches!(
        StepTest::new(&t, &t, 1.0).unwrap().symmetric_tangent(0.6),
        Err(Error::InvalidParameter { .. })
    ));
}

#[test]
fn offset_and_negative_steps() {
    let t = grid(60.0, 12_001);
    let g = DelayedTransferFunction::fopdt(1.5, 1.0, 2.0).unwrap();
    let y: Vec<f64> = g
        .step_response(&t)
        .unwrap()
        .output(0)
        .iter()
        .map(|v| 3.0 - 2.0 * v)
        .collect();
    let id = StepTest::new(&t, &y, -2.0).unwrap().smith().unwrap();
    assert!((id.model.gain - 1.5).abs() < 1e-6 && (id.model.dead_time - 1.0).abs() < 1e-5);
}

proptest! {
    #![proptest_config(ProptestConfig { cases: 24, ..ProptestConfig::default() })]
    /// Smith's and the general two-point method return a true FOPDT's parameters.
    #[test]
    fn random_fopdt_is_recovered(k in 0.1f64..10.0, l in 0.05f64..3.0, tc in 0.1f64..5.0) {
        let t = grid(l + 20.0 * tc, 6001);
        let y = DelayedTransferFunction::fopdt(k, l, tc).unwrap().step_response(&t).unwrap().output(0);
        let test = StepTest::new(&t, &y, 1.0).unwrap();
        let h = t[1];
        for id in [test.smith().unwrap(), test.two_point(0.2, 0.7).unwrap()] {
            prop_assert!((id.model.gain / k - 1.0).abs() < 1e-4);
            // Linear interpolation of the crossings: error ≤ h²/(8·T) per crossing.
            // Interpolated crossings (error ≤ h²/(8T) each) plus the final value's e^(−20).
            prop_assert!((id.model.dead_time - l).abs() < 4.0 * h * h / tc + 1e-6 * tc, "{:?}", id);
            prop_assert!((id.model.time_constant / tc - 1.0).abs() < 4.0 * h * h / (tc * tc) + 1e-6, "{:?}", id);
        }
    }
}

// ---------------------------------------------------------------------------------------
// Least-squares fits (tuning::fit) and step tests with a baseline.

use kendali::tuning::{FitOptions, IntegratorLagParameters, ProcessData};

/// Gaussian noise from a seeded xorshift64* and Box–Muller (no dependency).
fn noise(seed: u64, n: usize, sigma: f64) -> Vec<f64> {
    let mut s = seed.wrapping_mul(0x9E37_79B9_7F4A_7C15) | 1;
    let mut uniform = move || {
        s ^= s >> 12;
        s ^= s << 25;
        s ^= s >> 27;
        (s.wrapping_mul(0x2545_F491_4F6C_DD1D) >> 11) as f64 / (1u64 << 53) as f64
    };
    (0..n)
        .map(|_| {
            let (u1, u2) = (1.0 - uniform(), uniform());
            sigma * (-2.0 * u1.ln()).sqrt() * (std::f64::consts::TAU * u2).cos()
        })
        .collect()
}

/// An FOPDT step record with a baseline: closed form, step of `du` at `ts`.
fn fopdt_record(k: f64, l: f64, tc: f64, base: f64, du: f64, ts: f64, t: &[f64]) -> Vec<f64> {
    t.iter()
        .map(|&t| {
            let s = t - ts - l;
            base + if s > 0.0 {
                k * du * (1.0 - (-s / tc).exp())
            } else {
                0.0
            }
        })
        .collect()
}

#[test]
fn fits_recover_clean_models_with_fractional_dead_time() {
    // Dead time 0.8137 s on a 0.05 s grid (16.27 samples), step at 2.013 s (off the grid).
    let t = grid(30.0, 601);
    let y = fopdt_record(-1.7, 0.8137, 2.2, 3.0, 0.5, 2.013, &t);
    let test = StepTest::new(&t, &y, 0.5)
        .unwrap()
        .with_step_time(2.013)
        .unwrap();
    assert!((test.initial_value() - 3.0).abs() < 1e-12);
    let f = test.fit_fopdt(&FitOptions::default()).unwrap();
    assert!((f.model.gain + 1.7).abs() < 1e-7, "{f:?}");
    assert!((f.model.dead_time - 0.8137).abs() < 1e-7, "{f:?}");
    assert!((f.model.time_constant - 2.2).abs() < 1e-7, "{f:?}");
    assert!((f.output_offset - 3.0).abs() < 1e-9 && f.fit_percent > 99.9999);
    assert!(f.residual_rms < 1e-8 && f.residual_mean.abs() < 1e-8);
    assert!(f.iterations >= 1 && f.iterations < 200 && f.samples == 601);
    // SOPDT on the same FOPDT record: τ2 → 0, the rest unchanged.
    let s = test.fit_sopdt(&FitOptions::default()).unwrap();
    assert!((s.model.gain + 1.7).abs() < 1e-4, "{s:?}");
    assert!(s.model.second_time_constant < 1e-2, "{s:?}");
    assert!((s.model.dead_time + s.model.second_time_constant - 0.8137).abs() < 1e-2);
}

#[test]
fn fits_from_any_input_record() {
    // A random binary input (PRBS-like) through an SOPDT, sampled at 0.05 s.
    let t = grid(60.0, 1201);
    let mut level = 0.0;
    let flips = noise(3, t.len(), 1.0);
    let u: Vec<f64> = flips
        .iter()
        .enumerate()
        .map(|(k, v)| {
            if k % 40 == 0 && *v > 0.0 {
                level = 1.0 - level;
            }
            level
        })
        .collect();
    let g = kendali::tuning::SopdtParameters {
        gain: 2.0,
        dead_time: 0.37,
        time_constant: 3.0,
        second_time_constant: 0.9,
    }
    .to_model()
    .unwrap();
    let y = g.forced_response(&t, &u).unwrap().output(0);
    let data = ProcessData::new(&t, &u, &y).unwrap();
    let s = data.fit_sopdt(&FitOptions::default()).unwrap();
    assert!((s.model.gain - 2.0).abs() < 1e-5, "{s:?}");
    assert!((s.model.dead_time - 0.37).abs() < 1e-4, "{s:?}");
    assert!((s.model.time_constant - 3.0).abs() < 1e-4, "{s:?}");
    assert!((s.model.second_time_constant - 0.9).abs() < 1e-4, "{s:?}");
    let se = s.std_errors.unwrap();
    assert!(se.gain.is_finite() && se.dead_time >= 0.0);
    // An FOPDT fit of the same data is worse, but a usable approximation.
    let f = data.fit_fopdt(&FitOptions::default()).unwrap();
    assert!(
        f.fit_percent < s.fit_percent && f.fit_percent > 80.0,
        "{f:?}"
    );
    // Integrator plus lag through its own model.
    let truth = IntegratorLagParameters {
        velocity_gain: 0.25,
        dead_time: 0.6,
        time_constant: 1.5,
    };
    // At rest at u[0] = 0 (the integrator's balance input), then the binary input ±0.5.
    let u2: Vec<f64> = u
        .iter()
        .enumerate()
        .map(|(k, v)| if k < 40 { 0.0 } else { v - 0.5 })
        .collect();
    let y2 = truth
        .to_model()
        .unwrap()
        .forced_response(&t, &u2)
        .unwrap()
        .output(0);
    let il = ProcessData::new(&t, &u2, &y2)
        .unwrap()
        .fit_integrator_lag(&FitOptions::default())
        .unwrap();
    assert!((il.model.velocity_gain - 0.25).abs() < 1e-6, "{il:?}");
    assert!((il.model.dead_time - 0.6).abs() < 1e-5, "{il:?}");
    assert!((il.model.time_constant - 1.5).abs() < 1e-5, "{il:?}");
}

#[test]
fn noisy_step_test_baseline_and_settling_decision() {
    let t = grid(40.0, 2001);
    let clean = fopdt_record(2.0, 1.0, 3.0, -4.0, 1.0, 5.0, &t);
    for (seed, sigma) in [(1, 0.02), (2, 0.06), (3, 0.12)] {
        // Noise of 1 %, 3 % and 6 % of the output step (2): settled, never refused.
        let y: Vec<f64> = clean
            .iter()
            .zip(noise(seed, t.len(), sigma))
            .map(|(a, b)| a + b)
            .collect();
        let test = StepTest::new(&t, &y, 1.0)
            .unwrap()
            .with_step_time(5.0)
            .unwrap();
        let ss = test.steady_state().unwrap();
        assert!(ss.settled, "{sigma}: {ss:?}");
        assert!((ss.noise / sigma - 1.0).abs() < 0.15, "{ss:?}");
        // The baseline is the mean of 250 samples, not y[0].
        assert!((test.initial_value() + 4.0).abs() < 4.0 * sigma / 250f64.sqrt());
        let f = test.fit_fopdt(&FitOptions::default()).unwrap();
        let se = f.std_errors.unwrap();
        // Within four standard errors of the truth (and the standard errors are sane).
        assert!((f.model.gain - 2.0).abs() < 4.0 * se.gain, "{f:?}");
        assert!(
            (f.model.dead_time - 1.0).abs() < 4.0 * se.dead_time,
            "{f:?}"
        );
        assert!((f.model.time_constant - 3.0).abs() < 4.0 * se.time_constant);
        assert!(se.gain < 0.01 && se.dead_time < 0.05, "{se:?}");
        assert!((f.residual_rms / sigma - 1.0).abs() < 0.1);
    }
    // Still moving: the record stops at L + 2T after the step, 1 % noise: refused by the
    // graphical methods with the trend test, while the fit still works on it.
    let short: Vec<f64> = t.iter().copied().filter(|&v| v <= 12.0).collect();
    let y: Vec<f64> = clean[..short.len()]
        .iter()
        .zip(noise(4, short.len(), 0.02))
        .map(|(a, b)| a + b)
        .collect();
    let test = StepTest::new(&short, &y, 1.0)
        .unwrap()
        .with_step_time(5.0)
        .unwrap();
    assert!(!test.steady_state().unwrap().settled);
    assert!(matches!(test.smith(), Err(Error::NoSteadyState { .. })));
    let f = test.fit_fopdt(&FitOptions::default()).unwrap();
    assert!((f.model.gain - 2.0).abs() < 0.1, "{f:?}");
}

#[test]
fn step_detected_from_a_noisy_input_record() {
    let t = grid(30.0, 1501);
    let u: Vec<f64> = t
        .iter()
        .zip(noise(9, t.len(), 0.01))
        .map(|(&t, n)| if t >= 4.0 { 12.0 } else { 10.0 } + n)
        .collect();
    let y: Vec<f64> = fopdt_record(0.5, 0.7, 2.0, 1.0, 2.0, 4.0, &t)
        .iter()
        .zip(noise(10, t.len(), 0.01))
        .map(|(a, b)| a + b)
        .collect();
    let test = StepTest::from_input(&t, &u, &y).unwrap();
    assert!((test.step_time() - 4.0).abs() < 1e-9);
    assert!((test.input_step() - 2.0).abs() < 0.01);
    let f = test.fit_fopdt(&FitOptions::default()).unwrap();
    assert!((f.model.gain - 0.5).abs() < 0.01 && (f.model.dead_time - 0.7).abs() < 0.05);
}

#[test]
fn bad_input_gives_typed_errors_not_panics() {
    let t = grid(20.0, 401);
    let u: Vec<f64> = t
        .iter()
        .map(|&t| if t >= 2.0 { 1.0 } else { 0.0 })
        .collect();
    let y = fopdt_record(1.0, 1.0, 2.0, 0.0, 1.0, 2.0, &t);
    let opts = FitOptions::default();
    // NaN samples.
    let mut bad = y.clone();
    bad[17] = f64::NAN;
    assert!(matches!(
        ProcessData::new(&t, &u, &bad),
        Err(Error::NonFinite { index: 17, .. })
    ));
    assert!(matches!(
        StepTest::new(&t, &bad, 1.0),
        Err(Error::NonFinite { index: 17, .. })
    ));
    let mut bad_u = u.clone();
    bad_u[3] = f64::INFINITY;
    assert!(matches!(
        ProcessData::new(&t, &bad_u, &y),
        Err(Error::NonFinite { .. })
    ));
    assert!(matches!(
        StepTest::from_input(&t, &bad_u, &y),
        Err(Error::NonFinite { .. })
    ));
    // Non-monotone time (a repeated and a backwards stamp).
    let mut bad_t = t.clone();
    bad_t[100] = bad_t[99];
    assert!(matches!(
        ProcessData::new(&bad_t, &u, &y),
        Err(Error::NonIncreasingTime { index: 100, .. })
    ));
    bad_t[100] = bad_t[98];
    assert!(matches!(
        StepTest::new(&bad_t, &y, 1.0),
        Err(Error::NonIncreasingTime { index: 100, .. })
    ));
    // Constant input.
    let flat = vec![1.5; t.len()];
    assert!(matches!(
        ProcessData::new(&t, &flat, &y),
        Err(Error::NoExcitation { .. })
    ));
    assert!(matches!(
        StepTest::from_input(&t, &flat, &y),
        Err(Error::NoExcitation { .. })
    ));
    // Record shorter than the dead time: L = 30 s, the record ends 18 s after the step.
    let late: Vec<f64> = fopdt_record(1.0, 30.0, 2.0, 0.0, 1.0, 2.0, &t)
        .iter()
        .zip(noise(5, t.len(), 0.01))
        .map(|(a, b)| a + b)
        .collect();
    let r = ProcessData::new(&t, &u, &late).unwrap().fit_fopdt(&opts);
    assert!(matches!(r, Err(Error::RecordTooShort { .. })), "{r:?}");
    let step = StepTest::new(&t, &late, 1.0)
        .unwrap()
        .with_step_time(2.0)
        .unwrap();
    for r in [
        step.fit_fopdt(&opts).map(|_| ()),
        step.fit_sopdt(&opts).map(|_| ()),
        step.fit_ipdt(&opts).map(|_| ()),
    ] {
        assert!(matches!(r, Err(Error::RecordTooShort { .. })), "{r:?}");
    }
    // Too short records; a step time at the end of the record.
    assert!(matches!(
        ProcessData::new(&t[..5], &u[..5], &y[..5]),
        Err(Error::RecordTooShort { .. })
    ));
    assert!(matches!(
        StepTest::new(&t, &y, 1.0).unwrap().with_step_time(19.9),
        Err(Error::RecordTooShort { .. })
    ));
    assert!(matches!(
        StepTest::new(&t, &y, 1.0).unwrap().with_step_time(f64::NAN),
        Err(Error::InvalidParameter { .. })
    ));
    // Empty records.
    assert!(StepTest::from_input(&[], &[], &[]).is_err());
    assert!(ProcessData::new(&[], &[], &[]).is_err());
    assert!(StepTest::new(&[], &[], 1.0).is_err());
    assert!(StepInfo::from_noisy_samples(&[], &[], StepInfoOptions::default()).is_err());
    // Length mismatch.
    assert!(matches!(
        ProcessData::new(&t, &u[1..], &y),
        Err(Error::DimensionMismatch { .. })
    ));
    // Iteration limits.
    let data = ProcessData::new(&t, &u, &y).unwrap();
    let zero = FitOptions {
        max_iterations: 0,
        ..opts
    };
    assert!(matches!(
        data.fit_fopdt(&zero),
        Err(Error::InvalidParameter { .. })
    ));
    let one = FitOptions {
        max_iterations: 1,
        initial_dead_time: Some(0.1),
        initial_time_constant: Some(10.0),
    };
    let r = data.fit_sopdt(&one);
    assert!(matches!(r, Err(Error::NotConverged { .. })), "{r:?}");
    let bad_start = FitOptions {
        initial_dead_time: Some(f64::NAN),
        ..opts
    };
    assert!(matches!(
        data.fit_fopdt(&bad_start),
        Err(Error::InvalidParameter { .. })
    ));
}

proptest! {
    #![proptest_config(ProptestConfig::with_cases(32))]
    /// Whatever finite samples come in, a fit returns a finite model or a typed error.
    #[test]
    fn fits_never_panic_or_return_non_finite(
        y in proptest::collection::vec(-1e3f64..1e3, 12..80),
        jump in 1usize..10,
    ) {
        let t: Vec<f64> = (0..y.len()).map(|k| k as f64 * 0.1).collect();
        let u: Vec<f64> = (0..y.len()).map(|k| if k >= jump { 1.0 } else { 0.0 }).collect();
        let data = ProcessData::new(&t, &u, &y).unwrap();
        let opts = FitOptions { max_iterations: 50, ..FitOptions::default() };
        if let Ok(f) = data.fit_fopdt(&opts) {
            prop_assert!(f.model.gain.is_finite() && f.model.dead_time.is_finite());
            prop_assert!(f.model.time_constant > 0.0 && f.model.time_constant.is_finite());
            prop_assert!(f.fit_percent.is_finite() && f.residual_rms.is_finite());
        }
        if let Ok(f) = data.fit_ipdt(&opts) {
            prop_assert!(f.model.velocity_gain.is_finite() && f.output_offset.is_finite());
        }
        let test = StepTest::new(&t, &y, 1.0).unwrap();
        let _ = test.steady_state();
        let _ = test.smith();
    }

    /// Clean FOPDT records (random parameters, off-grid dead time) are fitted exactly.
    #[test]
    fn random_clean_fopdt_is_fitted(k in 0.2f64..5.0, l in 0.05f64..2.0, tc in 0.2f64..4.0) {
        let t = grid(1.0 + l + 8.0 * tc, 800);
        let y = fopdt_record(k, l, tc, 0.3, 1.0, 1.0, &t);
        let f = StepTest::new(&t, &y, 1.0).unwrap().with_step_time(1.0).unwrap()
            .fit_fopdt(&FitOptions::default()).unwrap();
        prop_assert!((f.model.gain / k - 1.0).abs() < 1e-6, "{:?}", f);
        prop_assert!((f.model.dead_time - l).abs() < 1e-6 * (l + tc), "{:?}", f);
        prop_assert!((f.model.time_constant / tc - 1.0).abs() < 1e-6, "{:?}", f);
    }
}

/// The case: a second-order closed loop's measured output with 0.5 % noise.
/// `from_samples` refuses it, and now says the tail is noise; `from_noisy_samples` gives the
/// clean record's metrics to within the noise.
#[test]
fn step_metrics_on_noisy_measurements() {
    let g = TransferFunction::new(&[1.0], &[1.0, 1.2, 1.0]).unwrap(); // ζ = 0.6, ωn = 1
    let t = grid(30.0, 3001);
    let clean = g.step_response(&t).unwrap().output(0);
    let opts = StepInfoOptions {
        y_initial: Some(0.0),
        ..StepInfoOptions::default()
    };
    let reference = StepInfo::from_samples(&t, &clean, opts).unwrap();
    let y: Vec<f64> = clean
        .iter()
        .zip(noise(21, t.len(), 0.005))
        .map(|(a, b)| a + b)
        .collect();
    match StepInfo::from_samples(&t, &y, opts) {
        Err(e @ Error::NoSteadyState { .. }) => {
            assert!(e.to_string().contains("noise"), "{e}")
        }
        other => panic!("expected a noise diagnosis, got {other:?}"),
    }
    let info = StepInfo::from_noisy_samples(&t, &y, opts).unwrap();
    assert!((info.steady_state - 1.0).abs() < 0.002, "{info:?}");
    assert!(
        (info.rise_time - reference.rise_time).abs() < 0.05,
        "{info:?}"
    );
    assert!(
        (info.overshoot - reference.overshoot).abs() < 0.5,
        "{info:?}"
    );
    assert!(
        (info.settling_time.unwrap() - reference.settling_time.unwrap()).abs() < 0.3,
        "{info:?} vs {reference:?}"
    );
    // A record that really is still moving is refused by both, and not blamed on noise.
    let moving: Vec<f64> = y.iter().take(600).copied().collect();
    let e = StepInfo::from_samples(&t[..600], &moving, opts).unwrap_err();
    assert!(!e.to_string().contains("noise"), "{e}");
    assert!(matches!(
        StepInfo::from_noisy_samples(&t[..600], &moving, opts),
        Err(Error::NoSteadyState { .. })
    ));
    // Noise-free data: the same metrics as from_samples with the tail mean.
    let same = StepInfo::from_noisy_samples(&t, &clean, opts).unwrap();
    assert!((same.rise_time - reference.rise_time).abs() < 1e-6);
}

/// The damping form fits oscillating responses: a true second order exactly, the study's
/// lightly damped AVR closed loop (4th order with a zero, 83 % overshoot) far better than
/// two real poles can; over-damped it agrees with the two-real-pole SOPDT.
#[test]
fn second_order_damping_form_fits() {
    let truth = kendali::tuning::SecondOrderParameters {
        gain: -0.7,
        dead_time: 0.45,
        natural_frequency: 1.3,
        damping_ratio: 0.15,
    };
    let t = grid(40.0, 2001);
    let u: Vec<f64> = t
        .iter()
        .map(|&t| if t >= 3.0 { 2.0 } else { 0.0 })
        .collect();
    let y = truth
        .to_model()
        .unwrap()
        .forced_response(&t, &u)
        .unwrap()
        .output(0);
    let f = ProcessData::new(&t, &u, &y)
        .unwrap()
        .fit_second_order(&FitOptions::default())
        .unwrap();
    assert!((f.model.gain + 0.7).abs() < 1e-6, "{f:?}");
    assert!((f.model.dead_time - 0.45).abs() < 1e-5, "{f:?}");
    assert!((f.model.natural_frequency - 1.3).abs() < 1e-6, "{f:?}");
    assert!((f.model.damping_ratio - 0.15).abs() < 1e-6, "{f:?}");
    assert!(f.model.to_sopdt().is_none());

    let closed =
        TransferFunction::new(&[250.0, 5000.0], &[1.0, 33.5, 307.5, 775.0, 5500.0]).unwrap();
    let t = grid(30.0, 3001);
    let y = closed.step_response(&t).unwrap().output(0);
    let test = StepTest::new(&t, &y, 1.0).unwrap();
    let so = test.fit_second_order(&FitOptions::default()).unwrap();
    let sopdt = test.fit_sopdt(&FitOptions::default()).unwrap();
    assert!(so.fit_percent > 90.0, "{so:?}");
    assert!(
        so.fit_percent > sopdt.fit_percent + 20.0,
        "{so:?} vs {sopdt:?}"
    );
    assert!(
        // The zero's fast initial rise is taken up by the offset: y₀ + K is the final value.
        so.model.damping_ratio < 0.2
            && (so.model.gain + so.output_offset - 10.0 / 11.0).abs() < 0.01,
        "{so:?}"
    );

    // Over-damped: the same model as the two-real-pole fit.
    let g = TransferFunction::new(&[1.0], &[2.0, 3.0, 1.0]).unwrap(); // (2s + 1)(s + 1)
    let t = grid(30.0, 1501);
    let y = g.step_response(&t).unwrap().output(0);
    let so = StepTest::new(&t, &y, 1.0)
        .unwrap()
        .fit_second_order(&FitOptions::default())
        .unwrap();
    let s = so.model.to_sopdt().unwrap();
    assert!((s.time_constant - 2.0).abs() < 1e-5 && (s.second_time_constant - 1.0).abs() < 1e-5);
}

/// Every fitted model feeds its tuning rule, and the loops closed around the TRUE plants are
/// stable with sensible margins: SIMC PID from the SOPDT fit of a noisy record, AMIGO from
/// the FOPDT fit, SIMC PID for an integrating process from study 1's beam.
#[test]
fn fitted_models_feed_the_tuning_rules() {
    use kendali::frequency::max_sensitivity;
    use kendali::tuning::{amigo, simc_pid, simc_pid_integrating, ControllerType};
    use kendali::{Pid, PidOptions};
    let loop_ms = |gains: kendali::control::StandardGains<f64>, plant: &TransferFunction| {
        let pid = Pid::new(gains, PidOptions::default()).unwrap();
        let l = pid.to_transfer_function().unwrap().try_mul(plant).unwrap();
        assert!(l.feedback_unity().unwrap().is_stable().unwrap());
        max_sensitivity(&l).unwrap().ms
    };
    // SOPDT plant 1/((4s + 1)(s + 1)) with a 0.5 s delay (Padé 4 for the loop analysis).
    let truth = kendali::tuning::SopdtParameters {
        gain: 1.0,
        dead_time: 0.5,
        time_constant: 4.0,
        second_time_constant: 1.0,
    }
    .to_model()
    .unwrap();
    let t = grid(40.0, 2001);
    let u: Vec<f64> = t
        .iter()
        .map(|&t| if t >= 2.0 { 1.0 } else { 0.0 })
        .collect();
    let y: Vec<f64> = truth
        .forced_response(&t, &u)
        .unwrap()
        .output(0)
        .iter()
        .zip(noise(31, t.len(), 0.01))
        .map(|(a, b)| a + b)
        .collect();
    let test = StepTest::from_input(&t, &u, &y).unwrap();
    let plant = truth.pade_approximation(4).unwrap();
    let sopdt = test.fit_sopdt(&FitOptions::default()).unwrap();
    let ms = loop_ms(simc_pid(&sopdt.model, None).unwrap().to_standard(), &plant);
    assert!(ms < 2.0, "SIMC Ms {ms}");
    let fopdt = test.fit_fopdt(&FitOptions::default()).unwrap();
    let ms = loop_ms(
        amigo(ControllerType::Pid, &fopdt.model)
            .unwrap()
            .to_standard(),
        &plant,
    );
    assert!(ms < 2.0, "AMIGO Ms {ms}");
    // Study 1's beam 0.315/(s·(0.33 s + 1)): integrator plus lag, θ ≈ 0, so τc is given.
    let beam = TransferFunction::new(&[0.9545], &[1.0, 3.0303, 0.0]).unwrap();
    let t = grid(10.0, 2001);
    let y = beam.step_response(&t).unwrap().output(0);
    let il = StepTest::new(&t, &y, 1.0)
        .unwrap()
        .fit_integrator_lag(&FitOptions::default())
        .unwrap();
    let pid = simc_pid_integrating(&il.model, Some(0.5)).unwrap();
    let ms = loop_ms(pid.to_standard(), &beam);
    assert!(ms < 2.0, "SIMC integrating Ms {ms}");
}

proptest! {
    #![proptest_config(ProptestConfig::with_cases(16))]
    /// The damping-form simulation is exact for every damping (the trigonometric, the
    /// hyperbolic and the critically damped branches): clean records are fitted exactly.
    #[test]
    fn random_clean_second_order_is_fitted(
        zeta in 0.05f64..3.0,
        wn in 0.5f64..4.0,
        l in 0.0f64..1.0,
    ) {
        let truth = kendali::tuning::SecondOrderParameters {
            gain: 1.3, dead_time: l, natural_frequency: wn, damping_ratio: zeta,
        };
        let span = 1.0 + l + 12.0 * (zeta / wn + 1.0 / (zeta * wn)).min(60.0);
        let t = grid(span, 1500);
        let u: Vec<f64> = t.iter().map(|&t| if t >= 1.0 { 1.0 } else { 0.0 }).collect();
        let y = truth.to_model().unwrap().forced_response(&t, &u).unwrap().output(0);
        let f = ProcessData::new(&t, &u, &y).unwrap()
            .fit_second_order(&FitOptions::default()).unwrap();
        prop_assert!(f.fit_percent > 99.99, "{:?}", f);
        prop_assert!((f.model.gain / 1.3 - 1.0).abs() < 1e-4, "{:?}", f);
        prop_assert!((f.model.natural_frequency / wn - 1.0).abs() < 1e-3, "{:?}", f);
        prop_assert!((f.model.damping_ratio / zeta - 1.0).abs() < 1e-3, "{:?}", f);
    }
}

/// A jittered (non-uniform) time grid starting at a negative time, a large output offset and
/// a small gain: the event-based simulation needs no uniform grid, and the scaling holds.
#[test]
fn non_uniform_grid_large_offset_small_gain() {
    let jitter = noise(41, 900, 1.0);
    let mut t = Vec::with_capacity(900);
    let mut now = -3.0;
    for j in &jitter {
        t.push(now);
        now += 0.02 * (1.0 + 0.4 * j.tanh());
    }
    let k_step = t.iter().position(|&v| v >= 0.5).unwrap();
    let ts = t[k_step];
    let u: Vec<f64> = (0..t.len())
        .map(|k| if k >= k_step { 3.0 } else { 0.0 })
        .collect();
    let (k, l, tc, base) = (2e-3, 0.77, 1.9, 1.0e6);
    let y = fopdt_record(k, l, tc, base, 3.0, ts, &t);
    let f = ProcessData::new(&t, &u, &y)
        .unwrap()
        .fit_fopdt(&FitOptions::default())
        .unwrap();
    assert!((f.model.gain / k - 1.0).abs() < 1e-6, "{f:?}");
    assert!((f.model.dead_time - l).abs() < 1e-5, "{f:?}");
    assert!((f.model.time_constant / tc - 1.0).abs() < 1e-5, "{f:?}");
    assert!((f.output_offset - base).abs() < 1e-6, "{f:?}");
}

proptest! {
    #![proptest_config(ProptestConfig::with_cases(32))]
    /// Arbitrary text never panics the CSV reader; what it accepts is finite and increasing.
    #[test]
    fn csv_reader_never_panics(text in "[0-9a-z,;.# \\t\\n\"eE+-]{0,300}", i in 0usize..4) {
        use kendali::tuning::csv::{CsvColumns, LoggedRecord};
        if let Ok(r) = LoggedRecord::from_csv_str(&text, &CsvColumns::by_index(i, 1, 0)) {
            prop_assert!(r.t.iter().chain(&r.u).chain(&r.y).all(|v| v.is_finite()));
            prop_assert!(r.t.windows(2).all(|w| w[1] > w[0]));
        }
    }
}
