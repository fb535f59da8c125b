//! Integration tests of dead time: exact delayed responses, Padé coefficients against the
//! textbook table and python-control, all-pass property, and Ku/Tu from a model and a relay.

mod common;

use kendali::delay::{pade, DelayedTransferFunction};
use kendali::tuning::{relay_experiment, ultimate_from_model, RelayOptions};
use kendali::TransferFunction;
use proptest::prelude::*;

#[test]
fn pade_matches_python_control() {
    let fx = common::load("tuning.json");
    for case in fx["pade"].as_array().unwrap() {
        let (l, n) = (
            common::f(&case["delay"]),
            case["order"].as_u64().unwrap() as usize,
        );
        let p = pade(l, n).unwrap();
        let (num, den) = (common::vec(&case["num"]), common::vec(&case["den"]));
        let scale = den.iter().fold(0.0f64, |m, v| m.max(v.abs()));
        for (a, b) in p
            .num()
            .coeffs()
            .iter()
            .zip(&num)
            .chain(p.den().coeffs().iter().zip(&den))
        {
            assert!(
                (a - b).abs() <= common::REL * scale,
                "L={l} n={n}: {a} vs {b}"
            );
        }
        assert_eq!(p.den().coeffs().len(), den.len());
    }
}

/// Textbook table (Franklin, Powell & Emami-Naeini §5.6.3): order 1 (1 − sL/2)/(1 + sL/2),
/// order 2 (1 − sL/2 + s²L²/12)/(1 + sL/2 + s²L²/12), written monic.
#[test]
fn pade_textbook_orders_one_and_two() {
    let l = 0.4;
    let p1 = pade(l, 1).unwrap();
    assert_eq!(p1.num().coeffs(), &[-1.0, 2.0 / l]);
    assert_eq!(p1.den().coeffs(), &[1.0, 2.0 / l]);
    let p2 = pade(l, 2).unwrap();
    let (a1, a0) = (6.0 / l, 12.0 / (l * l));
    let want = kendali::TransferFunction::new(&[1.0, -a1, a0], &[1.0, a1, a0]).unwrap();
    kendali::approx::assert_relative_eq!(p2, want, max_relative = 1e-12);
}

#[test]
fn ku_tu_from_model_match_python_control_margins() {
    let fx = common::load("tuning.json");
    for case in fx["margin"].as_array().unwrap() {
        let g =
            TransferFunction::new(&common::vec(&case["num"]), &common::vec(&case["den"])).unwrap();
        let d = DelayedTransferFunction::new(g, common::f(&case["delay"])).unwrap();
        let u = ultimate_from_model(&d).unwrap();
        let gm = common::f(&case["gain_margin"]);
        let tu = 2.0 * std::f64::consts::PI / common::f(&case["phase_crossover"]);
        // Rational plants: same quantity, 1e-8. Delayed plants: python-control sees a 10th-order
        // Padé of the delay, whose phase error at ω·L ≈ 2 is below 1e-9.
        assert!(
            (u.ultimate_gain / gm - 1.0).abs() < 1e-7,
            "{}: {} vs {gm}",
            case["name"],
            u.ultimate_gain
        );
        assert!(
            (u.ultimate_period / tu - 1.0).abs() < 1e-7,
            "{}: {} vs {tu}",
            case["name"],
            u.ultimate_period
        );
    }
}

/// Relay (describing function) vs exact on 1/(s + 1)³ (Ku = 8, Tu = 2π/√3 = 3.6276) and on
/// FOPDTs. Measured: lag³ Ku 7.79 (−2.7 %), Tu 3.684 (+1.6 %); FOPDT K = T = L = 1: Ku 2.013
/// vs 2.262 (−11 %), Tu 2.982 vs 3.097 (−3.7 %). The bounds are the describing function's
/// known error: harmonics filtered well by lag³, poorly by a dead-time loop.
#[test]
fn relay_experiment_vs_exact_ultimate() {
    let lag3 = DelayedTransferFunction::new(
        TransferFunction::new(&[1.0], &[1.0, 3.0, 3.0, 1.0]).unwrap(),
        0.0,
    )
    .unwrap();
    let r = relay_experiment(&lag3, &RelayOptions::default()).unwrap();
    let tu = 2.0 * std::f64::consts::PI / 3f64.sqrt();
    assert!((r.ultimate.ultimate_gain / 8.0 - 1.0).abs() < 0.04, "{r:?}");
    assert!(
        (r.ultimate.ultimate_period / tu - 1.0).abs() < 0.02,
        "{r:?}"
    );
    let f = DelayedTransferFunction::fopdt(1.0, 1.0, 1.0).unwrap();
    let exact = ultimate_from_model(&f).unwrap();
    let r = relay_experiment(&f, &RelayOptions::default()).unwrap();
    assert!(
        (r.ultimate.ultimate_gain / exact.ultimate_gain - 1.0).abs() < 0.15,
        "{r:?}"
    );
    assert!(
        (r.ultimate.ultimate_period / exact.ultimate_period - 1.0).abs() < 0.05,
        "{r:?}"
    );
    // Amplitude scales the oscillation, not the estimates (a linear plant).
    let r2 = relay_experiment(
        &f,
        &RelayOptions {
            amplitude: 3.0,
            ..RelayOptions::default()
        },
    )
    .unwrap();
    assert!((r2.ultimate.ultimate_gain / r.ultimate.ultimate_gain - 1.0).abs() < 1e-6);
    // Hysteresis lengthens the period (the point moves to a phase above −180°).
    let r3 = relay_experiment(
        &f,
        &RelayOptions {
            hysteresis: 0.1,
            ..RelayOptions::default()
        },
    )
    .unwrap();
    assert!(r3.oscillation_period > r.oscillation_period);
}

#[test]
fn delayed_response_equals_shifted_undelayed_response() {
    let g = TransferFunction::new(&[1.0, 2.0], &[1.0, 0.8, 4.0]).unwrap();
    let t: Vec<f64> = (0..=2000).map(|k| k as f64 * 0.005).collect();
    let base = DelayedTransferFunction::new(g.clone(), 0.0)
        .unwrap()
        .step_response(&t)
        .unwrap()
        .output(0);
    let shifted = DelayedTransferFunction::new(g, 0.35)
        .unwrap()
        .step_response(&t)
        .unwrap()
        .output(0);
    for k in 70..t.len() {
        assert!((shifted[k] - base[k - 70]).abs() < 1e-12, "k={k}");
    }
    assert!(shifted[..70].iter().all(|&v| v == 0.0));
}

proptest! {
    #![proptest_config(ProptestConfig { cases: 48, ..ProptestConfig::default() })]
    /// Padé approximants are all-pass, and their phase matches −ωL at low frequency with the
    /// error of order (ωL)^(2n+1).
    #[test]
    fn pade_is_all_pass_with_the_right_low_frequency_phase(l in 0.01f64..5.0, n in 1usize..8, x in 0.0f64..10.0) {
        let p = pade(l, n).unwrap();
        let w = x / l;
        prop_assert!((p.freq_response(w).norm() - 1.0).abs() < 1e-10);
        let wl = 0.2 * x.min(1.0);
        let ph = p.freq_response(wl / l).arg();
        // Order 1: −2·atan(ωL/2) = −ωL + (ωL)³/12 − …; the constant only falls with n.
        prop_assert!((ph + wl).abs() < wl.powi(2 * n as i32 + 1) / 11.0 + 1e-12, "{} vs {}", ph, -wl);
    }

    /// A fractional delay on the grid: the response is the analytic delayed first-order step.
    #[test]
    fn fractional_delay_is_exact(l in 0.0f64..2.0, tc in 0.1f64..3.0) {
        let t: Vec<f64> = (0..=400).map(|k| k as f64 * 0.013).collect();
        let y = DelayedTransferFunction::fopdt(1.0, l, tc).unwrap().step_response(&t).unwrap().output(0);
        for (ti, yi) in t.iter().zip(&y) {
            let exact = if *ti > l { 1.0 - (-(ti - l) / tc).exp() } else { 0.0 };
            prop_assert!((yi - exact).abs() < 1e-12);
        }
    }
}
