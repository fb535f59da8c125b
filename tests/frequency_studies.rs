//! Study 3 (rotary inverted pendulum): both transfer functions rebuilt from a … f, their
//! margins, and the published Bode claims. Source: ../shared/studies/rotary-pendulum.md.

use kendali::frequency::{all_margins, margins, nyquist_stability};
use kendali::stability::RouthTable;
use kendali::TransferFunction;

mod common;
use common::{pendulum_constants as parameters, PendulumConstants as Abcdef};

/// From a θ'' − b α'' + e θ' = f V and −b θ'' + c α'' − d α = 0 (Laplace, zero initial state):
/// det = (a s² + e s)(c s² − d) − b² s⁴ = s·((ac − b²)s³ + ce s² − ad s − de), so
/// α/V = b f s²/det = b f s/((ac − b²)s³ + ce s² − ad s − de) (the published one is RIGHT) and
/// θ/V = f (c s² − d)/det. The published θ/V denominator a c s⁴ + e c s³ − (a d + b²) s² − e d s
/// is WRONG: it has ac for ac − b² and −(ad + b²) for −ad (the b² term is misplaced).
fn plants() -> (TransferFunction, TransferFunction, TransferFunction) {
    let Abcdef { a, b, c, d, e, f } = parameters();
    let den3 = [a * c - b * b, c * e, -a * d, -d * e];
    let alpha = TransferFunction::new(&[b * f, 0.0], &den3).unwrap();
    let theta = TransferFunction::new(
        &[c * f, 0.0, -d * f],
        &[a * c - b * b, c * e, -a * d, -d * e, 0.0],
    )
    .unwrap();
    let theta_published = TransferFunction::new(
        &[c * f, 0.0, -d * f],
        &[a * c, e * c, -(a * d + b * b), -e * d, 0.0],
    )
    .unwrap();
    (alpha, theta, theta_published)
}

#[test]
fn pendulum_transfer_functions() {
    let (alpha, theta, theta_pub) = plants();
    // α/V: poles −13.556, −4.707, +7.446 and a zero at the origin ("one zero, two poles left,
    // one right": RIGHT).
    let mut p: Vec<f64> = alpha.poles().unwrap().iter().map(|z| z.re).collect();
    p.sort_by(f64::total_cmp);
    assert!((p[0] + 13.555_773_636_81).abs() < 1e-8 && (p[1] + 4.706_645_420_67).abs() < 1e-8);
    assert!((p[2] - 7.446_407_635_74).abs() < 1e-8);
    // θ/V: the same three poles plus the origin; zeros ±√(d/c) = ±6.6276 ("two zeros, two
    // poles left, one at the origin, one right": RIGHT).
    assert!((theta.zeros().unwrap()[0].re.abs() - 6.627_621_981_85).abs() < 1e-8);
    assert_eq!(
        RouthTable::new(theta.den())
            .unwrap()
            .root_distribution()
            .imaginary_axis,
        1
    );
    // The published θ/V denominator has different poles (+6.642 instead of +7.446).
    let rhp: Vec<f64> = theta_pub
        .poles()
        .unwrap()
        .iter()
        .filter(|z| z.re > 0.0)
        .map(|z| z.re)
        .collect();
    assert_eq!(rhp.len(), 1);
    assert!((rhp[0] - 6.642_441_533).abs() < 1e-6);
}

/// Published: α — "phase margin inf, gain margin inf"; θ — "phase margin 90° at 0.0266 rad/s,
/// gain margin inf"; "both unstable because phase margin ≠ 60°".
///
/// * α: |L(jω)| < 1 for every ω (peak 0.103 at 5.17 rad/s) and L is never real negative, so
///   PM = ∞ and GM = ∞ — the published numbers are RIGHT as numbers. But L has an open-loop
///   RHP pole (P = 1) and the Nyquist plot makes no encirclement (N = 0), so Z = 1: the unity
///   loop is unstable because of the Nyquist criterion, not because PM ≠ 60° (margins of an
///   open-loop-unstable loop do not measure stability). The published reasoning is WRONG.
/// * θ: one gain crossover at 1.7065 rad/s with PM = 75.80° (delay margin 0.775 s), no phase
///   crossover (GM = ∞). The published "PM 90° at 0.0266 rad/s" is WRONG (|L(j0.0266)| = 66,
///   far from 1); with the published (wrong) θ/V denominator the result would be 75.37° at
///   1.7032 rad/s, not that either. Again P = 1, N = 0, Z = 1: unstable in unity feedback.
#[test]
fn pendulum_margins() {
    let (alpha, theta, theta_pub) = plants();
    let m = margins(&alpha).unwrap();
    assert_eq!(m.gain_margin, f64::INFINITY);
    assert_eq!(m.phase_margin_deg, f64::INFINITY);
    let peak = kendali::frequency::logspace(-3.0, 3.0, 6001)
        .unwrap()
        .iter()
        .map(|&w| alpha.freq_response(w).norm())
        .fold(0.0, f64::max);
    assert!((peak - 0.1031).abs() < 1e-3, "{peak}");
    let a = all_margins(&alpha).unwrap();
    assert!(a.gain_margins.is_empty() && a.phase_margins.is_empty());
    let n = nyquist_stability(&alpha).unwrap();
    assert_eq!(
        (
            n.encirclements,
            n.open_loop_unstable_poles,
            n.closed_loop_unstable_poles
        ),
        (0, 1, 1)
    );
    let cl = RouthTable::new(&(alpha.den() + alpha.num()))
        .unwrap()
        .root_distribution();
    assert_eq!(cl.rhp, 1);

    let m = margins(&theta).unwrap();
    assert_eq!(m.gain_margin, f64::INFINITY);
    assert!(
        (m.gain_crossover_frequency.unwrap() - 1.706_516_553_9).abs() < 1e-8,
        "{}",
        m.gain_crossover_frequency.unwrap()
    );
    assert!(
        (m.phase_margin_deg - 75.803_195_300).abs() < 1e-6,
        "{}",
        m.phase_margin_deg
    );
    assert!((m.delay_margin - 0.775_272_492).abs() < 1e-6);
    assert!((theta.freq_response(0.0266).norm() - 1.0).abs() > 10.0);
    let n = nyquist_stability(&theta).unwrap();
    assert_eq!(
        (
            n.encirclements,
            n.open_loop_unstable_poles,
            n.closed_loop_unstable_poles
        ),
        (0, 1, 1)
    );
    let cl = RouthTable::new(&(theta.den() + theta.num()))
        .unwrap()
        .root_distribution();
    assert_eq!(cl.rhp, 1);

    let mp = margins(&theta_pub).unwrap();
    assert!(
        (mp.phase_margin_deg - 75.374).abs() < 1e-3
            && (mp.gain_crossover_frequency.unwrap() - 1.7032).abs() < 1e-4
    );
}
