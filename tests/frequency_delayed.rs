//! Frequency analyses of loops with an exact dead time (issue 11): closed forms for FOPDT and
//! IPDT loops, convergence of Padé approximations of rising order to the exact answer, a dense
//! grid for Ms, the Nyquist criterion against the gain margin.

use kendali::delay::DelayedTransferFunction;
use kendali::frequency::{
    all_margins, bandwidth, bode, margins, max_sensitivity, nyquist_stability,
};
use kendali::TransferFunction;
use std::f64::consts::PI;

/// Root of a monotone increasing f on [a, b] by bisection (test-side, independent).
fn bisect(f: impl Fn(f64) -> f64, mut a: f64, mut b: f64) -> f64 {
    for _ in 0..200 {
        let m = 0.5 * (a + b);
        if f(m) > 0.0 {
            b = m;
        } else {
            a = m;
        }
    }
    0.5 * (a + b)
}

#[test]
fn fopdt_margins_match_closed_forms() {
    for &(k, l, t) in &[(2.0, 0.5, 1.0), (5.0, 0.1, 3.0), (1.5, 2.0, 0.7)] {
        let g = DelayedTransferFunction::fopdt(k, l, t).unwrap();
        let a = all_margins(&g).unwrap();
        // |L| = 1: ω_c = √(K² − 1)/T; PM = π − atan(ω_c T) − ω_c L
        let wc = (k * k - 1.0f64).sqrt() / t;
        assert_eq!(a.phase_margins.len(), 1);
        let pm = (PI - (wc * t).atan() - wc * l).to_degrees();
        assert!((a.phase_margins[0].frequency - wc).abs() < 1e-12 * wc);
        assert!(
            (a.phase_margins[0].phase_margin_deg - pm).abs() < 1e-9,
            "{a:?}"
        );
        // phase crossings: atan(ωT) + ωL = (2j + 1)π, GM = √(1 + ω²T²)/K
        for (j, gmc) in a.gain_margins.iter().take(5).enumerate() {
            let level = (2 * j + 1) as f64 * PI;
            let w = bisect(|w| (w * t).atan() + w * l - level, 0.0, (level + 1.0) / l);
            assert!((gmc.frequency - w).abs() < 1e-12 * w, "{j}: {gmc:?} vs {w}");
            let gm = (1.0 + w * w * t * t).sqrt() / k;
            assert!((gmc.gain_margin - gm).abs() < 1e-11 * gm);
        }
        // every crossing down to GM = 60 dB is listed, in order
        let last = a.gain_margins.last().unwrap();
        assert!(last.gain_margin_db > 60.0 - 1e-9 || a.gain_margins.len() > 100);
        assert!(a
            .gain_margins
            .windows(2)
            .all(|w| w[0].frequency < w[1].frequency));
        // Nyquist: stable exactly when the first gain margin exceeds 1
        let n = nyquist_stability(&g).unwrap();
        assert_eq!(n.is_stable(), a.gain_margins[0].gain_margin > 1.0, "{n:?}");
    }
}

#[test]
fn ipdt_margins_match_closed_forms() {
    // K e^(−Ls)/s: ω_c = K, PM = 90° − K·L (rad → deg), ω180 = π/(2L), GM = π/(2KL)
    let (k, l) = (0.8, 0.6);
    let g = DelayedTransferFunction::ipdt(k, l).unwrap();
    let m = margins(&g).unwrap();
    assert!((m.gain_crossover_frequency.unwrap() - k).abs() < 1e-12);
    assert!((m.phase_margin_deg - (90.0 - (k * l).to_degrees())).abs() < 1e-9);
    assert!((m.phase_crossover_frequency.unwrap() - PI / (2.0 * l)).abs() < 1e-12);
    assert!((m.gain_margin - PI / (2.0 * k * l)).abs() < 1e-12);
    // delay margin: PM/ω_c
    assert!((m.delay_margin - (PI / 2.0 - k * l) / k).abs() < 1e-12);
    assert!(nyquist_stability(&g).unwrap().is_stable());
    let unstable = DelayedTransferFunction::ipdt(3.0, 0.6).unwrap(); // K·L > π/2
    let n = nyquist_stability(&unstable).unwrap();
    assert!(!n.is_stable() && n.closed_loop_unstable_poles == 2, "{n:?}");
}

#[test]
fn pade_approximations_converge_to_the_exact_margins() {
    let g = DelayedTransferFunction::new(
        TransferFunction::new(&[4.0, 2.0], &[1.0, 3.0, 3.0, 1.0]).unwrap(),
        0.3,
    )
    .unwrap();
    let exact = margins(&g).unwrap();
    let mut last = f64::INFINITY;
    for order in [1usize, 2, 4, 6, 8] {
        let p = margins(&g.pade_approximation(order).unwrap()).unwrap();
        let e = (p.gain_margin - exact.gain_margin).abs()
            + (p.phase_margin_deg - exact.phase_margin_deg).abs() / 180.0
            + (p.phase_crossover_frequency.unwrap() - exact.phase_crossover_frequency.unwrap())
                .abs()
            + (p.stability_margin - exact.stability_margin).abs();
        assert!(e < last, "order {order}: {e} (previous {last})");
        last = e;
    }
    assert!(last < 1e-9, "order 8 differs by {last}");
}

#[test]
fn ms_and_sensitivity_minima_against_a_dense_grid() {
    let g = DelayedTransferFunction::new(
        TransferFunction::new(&[1.2, 1.0], &[0.5, 1.5, 1.0, 0.0]).unwrap(),
        0.4,
    )
    .unwrap();
    let ms = max_sensitivity(&g).unwrap();
    let grid_max = (1..200_000)
        .map(|i| 1e-3 * i as f64 * 1e-1)
        .map(|w| 1.0 / (g.freq_response(w) + 1.0).norm())
        .fold(0.0, f64::max);
    assert!(ms.ms >= grid_max * (1.0 - 1e-12));
    assert!((ms.ms - grid_max) / grid_max < 1e-6, "{ms:?} vs {grid_max}");
    let a = all_margins(&g).unwrap();
    let sm = a
        .sensitivity_peaks
        .iter()
        .map(|p| p.distance)
        .fold(f64::INFINITY, f64::min);
    assert!((sm - 1.0 / ms.ms).abs() < 1e-12, "{sm} vs 1/{}", ms.ms);
}

#[test]
fn bode_phase_keeps_going_and_bandwidth_ignores_the_delay() {
    let g = DelayedTransferFunction::fopdt(1.0, 2.0, 1.0).unwrap();
    let w: Vec<f64> = (0..=400).map(|i| 0.05 * i as f64).collect();
    let b = bode(&g, &w).unwrap();
    for (i, &wi) in w.iter().enumerate() {
        let want = -(wi.atan() + 2.0 * wi).to_degrees();
        assert!((b.phase_deg[i] - want).abs() < 1e-9, "{wi}");
        assert!((b.magnitude[i] - 1.0 / (1.0 + wi * wi).sqrt()).abs() < 1e-15);
    }
    let rational = TransferFunction::new(&[1.0], &[1.0, 1.0]).unwrap();
    assert_eq!(bandwidth(&g).unwrap(), bandwidth(&rational).unwrap());
}

#[test]
fn zero_delay_is_the_rational_loop_and_biproper_nyquist_is_refused() {
    let r = TransferFunction::new(&[3.0], &[1.0, 2.0, 1.0]).unwrap();
    let g = DelayedTransferFunction::new(r.clone(), 0.0).unwrap();
    assert_eq!(all_margins(&g).unwrap(), all_margins(&r).unwrap());
    let bi = DelayedTransferFunction::new(
        TransferFunction::new(&[0.5, 1.0], &[1.0, 2.0]).unwrap(),
        0.1,
    )
    .unwrap();
    assert!(matches!(
        nyquist_stability(&bi),
        Err(kendali::Error::MethodNotApplicable { .. })
    ));
    // but its margins exist (the crossings of the first 100 turns)
    assert!(!all_margins(&bi).unwrap().real_axis_crossings.is_empty());
}

/// The closed-loop step of K·e^(−τs)/(Ts + 1) by the method of steps: y = 0 on [0, τ),
/// y = K(1 − e^(−(t−τ)/T)) on [τ, 2τ), and on [2τ, 3τ) with s = t − 2τ:
/// y = y(2τ)·e^(−s/T) + K(1 − K)(1 − e^(−s/T)) + (K²/T)·s·e^(−s/T).
#[test]
fn delayed_closed_loop_step_matches_the_method_of_steps() {
    let (k, tau, t_c) = (0.8, 0.7, 1.3);
    let g = DelayedTransferFunction::fopdt(k, tau, t_c).unwrap();
    let t: Vec<f64> = (0..=2100).map(|i| i as f64 * 1e-3).collect();
    let y = g.feedback_step_response(&t).unwrap().output(0);
    let y2 = k * (1.0 - (-tau / t_c).exp());
    let mut worst = 0.0f64;
    for (&ti, &yi) in t.iter().zip(&y) {
        let want = if ti < tau {
            0.0
        } else if ti < 2.0 * tau {
            k * (1.0 - (-(ti - tau) / t_c).exp())
        } else {
            let s = ti - 2.0 * tau;
            let e = (-s / t_c).exp();
            y2 * e + k * (1.0 - k) * (1.0 - e) + k * k / t_c * s * e
        };
        worst = worst.max((yi - want).abs());
    }
    assert!(worst < 1e-7, "worst {worst:e}");
    // and the long run settles at K/(1 + K)
    let t: Vec<f64> = (0..=4000).map(|i| i as f64 * 0.01).collect();
    let y = g.feedback_step_response(&t).unwrap().output(0);
    assert!((y[4000] - k / (1.0 + k)).abs() < 1e-6);
    // Padé approximations of rising order, closed through a rational feedback, approach it
    // (slowly: a Padé all-pass is biproper, so its step jumps at t = 0)
    let mut last = f64::INFINITY;
    for order in [2usize, 4, 8, 16] {
        let p = g
            .pade_approximation(order)
            .unwrap()
            .feedback_unity()
            .unwrap();
        let yp = p.step_response(&t).unwrap().output(0);
        // mean absolute difference over the record
        let diff = y.iter().zip(&yp).map(|(a, b)| (a - b).abs()).sum::<f64>() / y.len() as f64;
        assert!(diff < last, "order {order}: {diff} (previous {last})");
        last = diff;
    }
    assert!(last < 1e-3, "Padé 16 differs by {last} on average");
}

#[test]
fn delayed_closed_loop_with_feedthrough_and_bad_grids() {
    // G = 0.5 (pure gain) with τ = 1: y jumps by 0.5·Δe at each multiple of τ:
    // y = 0.5, then 0.5·(1 − 0.5) = 0.25, then 0.5·(1 − 0.25) = 0.375, …
    let g = DelayedTransferFunction::new(TransferFunction::gain(0.5), 1.0).unwrap();
    let t: Vec<f64> = (0..=35).map(|i| i as f64 * 0.1).collect();
    let y = g.feedback_step_response(&t).unwrap().output(0);
    assert!(y[5].abs() < 1e-12 && (y[15] - 0.5).abs() < 1e-12);
    assert!((y[25] - 0.25).abs() < 1e-12 && (y[35] - 0.375).abs() < 1e-12);
    // a horizon that would need too many internal steps is refused, not allocated
    let tiny = DelayedTransferFunction::fopdt(1.0, 1e-9, 1.0).unwrap();
    let long: Vec<f64> = (0..=10).map(|i| i as f64 * 100.0).collect();
    assert!(matches!(
        tiny.feedback_step_response(&long),
        Err(kendali::Error::TooLarge { .. })
    ));
}
