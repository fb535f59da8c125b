//! Disk margins (SISO) and multivariable loop margins: closed forms, the published examples,
//! the classical-margin inequalities that every disk margin must satisfy, and the spinning
//! satellite, whose loop-at-a-time margins are perfect while a 10 % simultaneous gain change
//! destabilises it.
//!
//! Tolerance policy: closed forms are matched to `CLOSED` (1e-9, relative): the H∞ level-set
//! method is accurate to ~1e-12 and the realisation of S adds a few ulps per coefficient.
//! Published numbers are matched to the digits they are printed with. Sampled checks use the
//! exact relations α·|S(jω₀) + (σ − 1)/2| = 1 at the reported frequency (`CLOSED`) and
//! max over a grid ≤ 1/α (`CLOSED` slack). Stability checks of perturbed loops use gains
//! `NUDGE` (1e-6, relative) inside the guaranteed interval or outside the destabilising one.

use kendali::frequency::{
    all_margins, disk_margin, logspace, loop_at_a_time_margins, loop_at_a_time_margins_with,
    margins, max_sensitivity, multiloop_disk_margin_bound, DiskMargin, LoopSide,
};
use kendali::{Discretization, Error, FeedbackSign, Polynomial, StateSpace, TransferFunction};
use nalgebra::{dmatrix, DMatrix};
use num_complex::Complex64;
use proptest::prelude::*;

/// Relative tolerance for closed forms and exact relations.
const CLOSED: f64 = 1e-9;
/// Relative step inside (or outside) a gain interval for the stability checks.
const NUDGE: f64 = 1e-6;

fn rel(a: f64, b: f64) -> f64 {
    if a == b {
        0.0
    } else {
        (a - b).abs() / a.abs().max(b.abs())
    }
}

fn tf(num: &[f64], den: &[f64]) -> TransferFunction {
    TransferFunction::new(num, den).unwrap()
}

/// |S + (σ − 1)/2| at ω from S = D/(N + D) (finite at the poles of L; ∞ allowed: the limit
/// from the leading coefficients).
fn shifted_sensitivity(l: &TransferFunction, skew: f64, omega: f64) -> f64 {
    let c = 0.5 * (skew - 1.0);
    let (n, d) = (l.num(), l.den());
    if omega.is_infinite() {
        let l_inf = if n.degree() < d.degree() {
            0.0
        } else {
            n.leading() / d.leading()
        };
        return (1.0 / (1.0 + l_inf) + c).abs();
    }
    let x = match l.sample_time() {
        None => Complex64::new(0.0, omega),
        Some(ts) => Complex64::from_polar(1.0, omega * ts),
    };
    let (nv, dv) = (n.eval_complex(x), d.eval_complex(x));
    (dv / (nv + dv) + c).norm()
}

/// The margin of a loop that is not stable (NaN frequency, so not compared with `==`).
fn assert_unstable(dm: &DiskMargin, context: &str) {
    let u = DiskMargin::unstable(dm.skew);
    assert!(
        dm.alpha == 0.0
            && (dm.gain_min, dm.gain_max, dm.phase_margin_deg) == (u.gain_min, u.gain_max, 0.0)
            && dm.frequency.is_none(),
        "{context}: {dm:?}"
    );
}

fn static_gain(d: DMatrix<f64>) -> StateSpace {
    let (p, m) = d.shape();
    StateSpace::new(
        DMatrix::zeros(0, 0),
        DMatrix::zeros(0, m),
        DMatrix::zeros(p, 0),
        d,
    )
    .unwrap()
}

/// The spinning satellite (Doyle & Stein; Skogestad & Postlethwaite Example 3.10):
/// G = [[s − a², a(s + 1)], [−a(s + 1), s − a²]]/(s² + a²).
fn satellite(a: f64) -> StateSpace {
    StateSpace::new(
        dmatrix![0.0, a; -a, 0.0],
        DMatrix::identity(2, 2),
        dmatrix![1.0, a; -a, 1.0],
        DMatrix::zeros(2, 2),
    )
    .unwrap()
}

/// Closed-loop stability of G·diag(f) in negative feedback with K (input gains f).
fn stable_with_input_gains(g: &StateSpace, k: &StateSpace, f: &[f64]) -> bool {
    let gf = static_gain(DMatrix::from_diagonal(&nalgebra::DVector::from_row_slice(
        f,
    )))
    .series(g)
    .unwrap();
    gf.feedback(k, FeedbackSign::Negative)
        .unwrap()
        .is_stable()
        .unwrap()
}

// ---------------------------------------------------------------------------------------
// SISO closed forms

/// L = k/s: S + (σ − 1)/2 = ((1 + c)s + ck)/(s + k) runs monotonically from |c| (dc) to
/// |1 + c| (∞), so α = 1/max(|σ − 1|, |σ + 1|)·2 = 2/(1 + |σ|), at ω = 0 for σ < 0 and at
/// ω = ∞ for σ > 0. Balanced: α = 2, gains [0, ∞), 90°: the classical margins of an
/// integrator.
#[test]
fn integrator_loop_closed_form() {
    for &k in &[0.1, 1.0, 7.5] {
        let l = tf(&[k], &[1.0, 0.0]);
        let dm = disk_margin(&l, 0.0).unwrap();
        assert!(rel(dm.alpha, 2.0) < CLOSED, "{dm:?}");
        assert!(dm.gain_min < 1e-9 && dm.gain_max > 1e8, "{dm:?}");
        assert!((dm.phase_margin_deg - 90.0).abs() < 1e-7);
        let classical = margins(&l).unwrap();
        assert_eq!(classical.gain_margin, f64::INFINITY);
        assert!((classical.phase_margin_deg - 90.0).abs() < 1e-9);
        for &skew in &[-2.0, -1.0, -0.3, 0.4, 1.0, 3.0] {
            let dm = disk_margin(&l, skew).unwrap();
            assert!(
                rel(dm.alpha, 2.0 / (1.0 + f64::abs(skew))) < CLOSED,
                "σ = {skew}: {dm:?}"
            );
            if skew > 0.0 {
                assert_eq!(dm.frequency, Some(f64::INFINITY), "σ = {skew}");
            } else {
                assert_eq!(dm.frequency, Some(0.0), "σ = {skew}");
            }
        }
    }
}

/// A static loop L = k (k > −1): S = 1/(1 + k), α = 1/|1/(1 + k) + (σ − 1)/2|. For k = 3 the
/// balanced α = 4: the only destabilising factor is f = −1/3, so every positive gain is
/// tolerated and the phase margin is acos(−12/20) = 126.87°, although |L| never crosses 1
/// (classical PM = ∞).
#[test]
fn static_loop_closed_form() {
    for &(k, skew) in &[(3.0, 0.0), (0.5, 0.0), (-0.5, 0.0), (2.0, 1.0), (2.0, -1.0)] {
        let dm = disk_margin(&TransferFunction::gain(k), skew).unwrap();
        let want = 1.0 / (1.0 / (1.0 + k) + 0.5 * (skew - 1.0)).abs();
        assert!(rel(dm.alpha, want) < CLOSED, "k = {k}, σ = {skew}: {dm:?}");
    }
    let dm = disk_margin(&TransferFunction::gain(3.0), 0.0).unwrap();
    assert!(rel(dm.alpha, 4.0) < CLOSED);
    assert_eq!((dm.gain_min, dm.gain_max), (0.0, f64::INFINITY));
    assert!((dm.phase_margin_deg - (-0.6f64).acos().to_degrees()).abs() < 1e-9);
}

/// σ = 1 is the classical stability margin 1/Ms, computed independently by
/// `max_sensitivity` (exact critical points of |S|²); σ = −1 is 1/‖T‖∞ (sampled).
#[test]
fn skew_one_is_the_inverse_peak_sensitivity() {
    let loops = [
        tf(&[25.0], &[1.0, 10.0, 10.0, 10.0]),
        tf(&[4.0], &[1.0, 3.0, 3.0, 1.0]),
        tf(&[2.0, 1.0], &[1.0, 1.0, 0.0]),
        tf(&[10.0f64.sqrt()], &[1.0, 3.0, 2.0, 0.0]),
    ];
    for l in &loops {
        let ms = max_sensitivity(l).unwrap().ms;
        let dm = disk_margin(l, 1.0).unwrap();
        assert!(rel(dm.alpha, 1.0 / ms) < CLOSED, "{l}: {dm:?} vs Ms = {ms}");
        let t_peak = logspace(-3.0, 3.0, 20_001)
            .unwrap()
            .iter()
            .map(|&w| {
                let v = l.freq_response(w);
                (v / (v + 1.0)).norm()
            })
            .fold(0.0, f64::max);
        let dt = disk_margin(l, -1.0).unwrap();
        assert!(dt.alpha <= (1.0 + CLOSED) / t_peak, "{l}");
        assert!(
            rel(dt.alpha, 1.0 / t_peak) < 1e-5,
            "{l}: {dt:?} vs {t_peak}"
        );
    }
}

/// Seiler, Packard & Gahinet (2020), the example L = 25/(s³ + 10s² + 10s + 10): α = 0.46,
/// disk-based gain margin [0.63, 1.59], phase margin ±25.8°, against the classical GM = 3.6
/// (at √10 rad/s) and PM = 29.1°. The paper's worst-case frequency (≈ 1.94 rad/s) is read off
/// a grid; the exact peak is at 1.9550 rad/s.
#[test]
fn published_siso_example() {
    let l = tf(&[25.0], &[1.0, 10.0, 10.0, 10.0]);
    let dm = disk_margin(&l, 0.0).unwrap();
    assert!((dm.alpha - 0.46).abs() < 5e-3, "{dm:?}");
    assert!((dm.gain_min - 0.63).abs() < 5e-3 && (dm.gain_max - 1.59).abs() < 5e-3);
    assert!((dm.phase_margin_deg - 25.8).abs() < 0.05);
    assert!((dm.frequency.unwrap() - 1.955).abs() < 1e-3);
    assert!(rel(dm.gain_min * dm.gain_max, 1.0) < 1e-12); // balanced: γ_min = 1/γ_max
    assert!(rel(dm.gain_max_db, -dm.gain_min_db) < 1e-12);
    // α·|S − ½| = 1 at the reported frequency, and nowhere larger.
    assert!(
        rel(
            dm.alpha * shifted_sensitivity(&l, 0.0, dm.frequency.unwrap()),
            1.0
        ) < CLOSED
    );
    let classical = margins(&l).unwrap();
    assert!(rel(classical.gain_margin, 3.6) < 1e-12);
    assert!((classical.phase_margin_deg - 29.1).abs() < 0.05);
    assert!(dm.gain_max < classical.gain_margin);
    assert!(dm.phase_margin_deg < classical.phase_margin_deg);
}

/// MATLAB's `dm2gm` documentation examples (disk → gain interval and phase margin).
#[test]
fn disk_to_gain_and_phase_matches_matlab() {
    let cases = [
        (0.5, 0.0, 1.0 / 1.6667, 1.6667, 28.0725),
        (0.6, 0.75, 0.6066, 2.2632, 34.2267),
        (0.75, -0.5, 0.3684, 1.9231, 41.7908),
        (0.75, 0.0, 0.4545, 2.2000, f64::NAN),
        (0.75, 0.5, 0.5200, 2.7143, f64::NAN),
    ];
    for (alpha, skew, lo, hi, pm) in cases {
        let d = DiskMargin::from_alpha(alpha, skew, 0.0).unwrap();
        assert!((d.gain_min - lo).abs() < 6e-5, "{d:?}");
        assert!((d.gain_max - hi).abs() < 6e-5, "{d:?}");
        if pm.is_finite() {
            assert!((d.phase_margin_deg - pm).abs() < 6e-5, "{d:?}");
        }
    }
    // gm2dm(db2mag(6)) = 0.6646: the disk of a factor-2 gain change holds ±37°.
    let d = DiskMargin::from_alpha(0.6646, 0.0, 0.0).unwrap();
    assert!((d.gain_max_db - 6.0).abs() < 2e-3 && (d.phase_margin_deg - 37.0).abs() < 0.5);
    // The unified phase formula against (1 + γ_min·γ_max)/(γ_min + γ_max) where both are finite.
    for &skew in &[-0.8, -0.2, 0.0, 0.3, 0.9] {
        for &alpha in &[0.1, 0.5, 0.9] {
            let d = DiskMargin::from_alpha(alpha, skew, 0.0).unwrap();
            let c = (1.0 + d.gain_min * d.gain_max) / (d.gain_min + d.gain_max);
            assert!((d.phase_margin_deg - c.acos().to_degrees()).abs() < 1e-9);
        }
    }
}

/// Unstable and ill-posed loops have disk margin 0 (a value, not an error); invalid skews
/// are typed errors.
#[test]
fn unstable_loops_have_zero_disk_margin() {
    let cases = [
        tf(&[1.0], &[1.0, -1.0]),            // 1 + L = s/(s − 1): pole at 0
        tf(&[1.0], &[1.0, 0.0, 0.0]),        // 1/s²: closed-loop poles ±j
        tf(&[10.0], &[1.0, 3.0, 3.0, 1.0]),  // beyond the gain margin 8
        tf(&[-1.0, 1.0], &[1.0, 2.0]),       // 1 + L(∞) = 0: ill-posed
        tf(&[1.0, -1.0], &[1.0, 1.0, -2.0]), // (s − 1)/((s − 1)(s + 2)): hidden unstable mode
        TransferFunction::gain(-1.0),        // 1 + L ≡ 0
    ];
    for l in &cases {
        assert_unstable(&disk_margin(l, 0.0).unwrap(), &l.to_string());
    }
    // The same loop with the cancellation removed is stable.
    let ok = disk_margin(&tf(&[1.0], &[1.0, 2.0]), 0.0).unwrap();
    assert!(ok.alpha > 0.0);
    assert!(matches!(
        disk_margin(&tf(&[1.0], &[1.0, 1.0]), f64::INFINITY),
        Err(Error::InvalidParameter { name: "skew", .. })
    ));
}

/// A discrete loop: the margin over 0 ≤ ω ≤ π/Ts against a dense sweep of the unit circle,
/// and the classical inequalities.
#[test]
fn discrete_loop_against_a_sweep() {
    let ts = 0.1;
    // 0.2·(z + 0.5)/((z − 1)(z − 0.5)): an integrating loop.
    let l = TransferFunction::new_discrete(&[0.2, 0.1], &[1.0, -1.5, 0.5], ts).unwrap();
    assert!(l.feedback_unity().unwrap().is_stable().unwrap());
    for &skew in &[0.0, 0.5, -0.5] {
        let dm = disk_margin(&l, skew).unwrap();
        assert!(
            dm.frequency.unwrap() >= 0.0
                && dm.frequency.unwrap() <= core::f64::consts::PI / ts + 1e-12
        );
        let wn = core::f64::consts::PI / ts;
        let peak = (0..=200_000)
            .map(|i| shifted_sensitivity(&l, skew, wn * f64::from(i) / 200_000.0))
            .filter(|v| v.is_finite())
            .fold(0.0, f64::max);
        assert!(dm.alpha * peak <= 1.0 + CLOSED, "σ = {skew}");
        assert!(
            rel(dm.alpha * peak, 1.0) < 1e-7,
            "σ = {skew}: {dm:?} vs {peak}"
        );
        assert!(
            rel(
                dm.alpha * shifted_sensitivity(&l, skew, dm.frequency.unwrap()),
                1.0
            ) < CLOSED
        );
        check_against_classical(&l, &dm);
    }
}

/// Every classical margin lies outside the disk-based one: a phase crossover's gain margin
/// is outside (γ_min, γ_max), every gain crossover's |PM| ≥ the disk phase margin; and real
/// gains just inside [γ_min, γ_max] keep the loop stable.
fn check_against_classical(l: &TransferFunction, dm: &DiskMargin) {
    let all = all_margins(l).unwrap();
    for g in &all.gain_margins {
        assert!(
            g.gain_margin <= dm.gain_min * (1.0 + CLOSED)
                || g.gain_margin >= dm.gain_max * (1.0 - CLOSED),
            "{l}: classical GM {} inside the disk interval {dm:?}",
            g.gain_margin
        );
    }
    for p in &all.phase_margins {
        assert!(
            p.phase_margin_deg.abs() >= dm.phase_margin_deg * (1.0 - CLOSED) - 1e-9,
            "{l}: classical PM {} below the disk PM {dm:?}",
            p.phase_margin_deg
        );
    }
    let m = margins(l).unwrap();
    assert!(m.phase_margin_deg.abs() >= dm.phase_margin_deg * (1.0 - CLOSED) - 1e-9);
    let scaled_stable = |k: f64| {
        l.try_mul(
            &TransferFunction::gain(k)
                .with_sample_time(l.sample_time())
                .unwrap(),
        )
        .unwrap()
        .feedback_unity()
        .unwrap()
        .is_stable()
        .unwrap()
    };
    if dm.gain_max.is_finite() {
        assert!(scaled_stable(dm.gain_max * (1.0 - NUDGE)), "{l}: {dm:?}");
    } else {
        assert!(scaled_stable(1e3), "{l}: {dm:?}");
    }
    if dm.gain_min > 0.0 {
        assert!(scaled_stable(dm.gain_min * (1.0 + NUDGE)), "{l}: {dm:?}");
    }
}

/// The paper's second loop, 6.25(s + 3)(s + 5)/(s(s + 1)²(s² + 0.18s + 100)), with a lightly
/// damped mode at 10 rad/s, and a few other shapes.
#[test]
fn disk_margins_are_inside_the_classical_margins() {
    let den = &Polynomial::new(&[1.0, 2.0, 1.0, 0.0]).unwrap()
        * &Polynomial::new(&[1.0, 0.18, 100.0]).unwrap();
    let loops = [
        TransferFunction::new(&[6.25, 50.0, 93.75], den.coeffs()).unwrap(),
        tf(&[25.0], &[1.0, 10.0, 10.0, 10.0]),
        tf(&[-1.0, 2.0], &[1.0, 3.0, 2.0, 0.0]), // non-minimum phase
        tf(&[2.0, 1.0], &[1.0, -0.5, 2.0]),      // open-loop unstable, closed-loop stable
    ];
    for l in &loops {
        assert!(l.feedback_unity().unwrap().is_stable().unwrap(), "{l}");
        for &skew in &[-1.5, -1.0, -0.4, 0.0, 0.4, 1.0, 2.0] {
            let dm = disk_margin(l, skew).unwrap();
            assert!(dm.alpha > 0.0, "{l}");
            check_against_classical(l, &dm);
        }
    }
}

/// Random stable loops k·Π(s − z)/Π(s − p) of order ≤ 4.
fn stable_loop() -> impl Strategy<Value = TransferFunction> {
    (
        prop::collection::vec(-5.0f64..-0.1, 1..=3),
        prop::option::of((-3.0f64..-0.05, 0.2f64..5.0)),
        prop::collection::vec(-6.0f64..6.0, 0..=2),
        0.05f64..20.0,
        any::<bool>(),
    )
        .prop_map(|(real, pair, zeros, k, integrator)| {
            let mut poles: Vec<Complex64> = real.iter().map(|&r| Complex64::new(r, 0.0)).collect();
            if let Some((re, im)) = pair {
                poles.push(Complex64::new(re, im));
                poles.push(Complex64::new(re, -im));
            }
            if integrator {
                poles[0] = Complex64::new(0.0, 0.0);
            }
            let zeros: Vec<f64> = zeros.into_iter().take(poles.len() - 1).collect();
            let den = Polynomial::from_roots(&poles).unwrap();
            // Halve the gain (at most 12 times) until the closed loop is stable.
            let mut k = k;
            let mut l = None;
            for _ in 0..12 {
                let num = Polynomial::from_real_roots(&zeros).unwrap().scale(k);
                let tf = TransferFunction::from_polynomials(num, den.clone(), None).unwrap();
                let stable = tf.feedback_unity().unwrap().is_stable().unwrap();
                l = Some(tf);
                if stable {
                    break;
                }
                k *= 0.5;
            }
            l.unwrap()
        })
}

proptest! {
    #![proptest_config(ProptestConfig { cases: 96, ..ProptestConfig::default() })]

    /// For random stable loops and skews: α·|S + (σ − 1)/2| = 1 at the reported frequency and
    /// ≤ 1 on a grid, and the classical inequalities hold.
    #[test]
    fn disk_margin_properties(l in stable_loop(), skew in -2.0f64..2.0) {
        prop_assume!(l.feedback_unity().unwrap().is_stable().unwrap());
        let dm = disk_margin(&l, skew).unwrap();
        prop_assert!(dm.alpha > 0.0);
        let at_peak = dm.alpha * shifted_sensitivity(&l, skew, dm.frequency.unwrap());
        prop_assert!(rel(at_peak, 1.0) < 1e-8, "{l}: {dm:?}, α·|S + c| = {at_peak}");
        let grid_peak = logspace(-3.0, 3.0, 3000).unwrap()
            .iter()
            .map(|&w| shifted_sensitivity(&l, skew, w))
            .fold(0.0, f64::max);
        prop_assert!(dm.alpha * grid_peak <= 1.0 + CLOSED, "{l}: {dm:?}");
        check_against_classical(&l, &dm);
    }
}

// ---------------------------------------------------------------------------------------
// MIMO

/// A diagonal plant with a diagonal controller decouples: at either side, channel i's loop
/// gain is the i-th diagonal loop and its margins are that loop's SISO margins.
#[test]
fn diagonal_loops_give_the_siso_margins() {
    // G = diag(2/(s + 1)², 5/(s(s + 2))), K = diag((1.5s + 1)/(0.2s + 1), 0.8)
    let g1 = tf(&[2.0], &[1.0, 2.0, 1.0]);
    let g2 = tf(&[5.0], &[1.0, 2.0, 0.0]);
    let k1 = tf(&[1.5, 1.0], &[0.2, 1.0]);
    let k2 = TransferFunction::gain(0.8);
    let block = |a: &TransferFunction, b: &TransferFunction| {
        let (sa, sb) = (a.to_state_space().unwrap(), b.to_state_space().unwrap());
        let (na, nb) = (sa.states(), sb.states());
        let mut am = DMatrix::zeros(na + nb, na + nb);
        am.view_mut((0, 0), (na, na)).copy_from(sa.a());
        am.view_mut((na, na), (nb, nb)).copy_from(sb.a());
        let mut bm = DMatrix::zeros(na + nb, 2);
        bm.view_mut((0, 0), (na, 1)).copy_from(sa.b());
        bm.view_mut((na, 1), (nb, 1)).copy_from(sb.b());
        let mut cm = DMatrix::zeros(2, na + nb);
        cm.view_mut((0, 0), (1, na)).copy_from(sa.c());
        cm.view_mut((1, na), (1, nb)).copy_from(sb.c());
        let dm = dmatrix![sa.d()[(0, 0)], 0.0; 0.0, sb.d()[(0, 0)]];
        StateSpace::new(am, bm, cm, dm).unwrap()
    };
    let g = block(&g1, &g2);
    let k = block(&k1, &k2);
    let siso = [k1.try_mul(&g1).unwrap(), k2.try_mul(&g2).unwrap()];
    for side in [LoopSide::Input, LoopSide::Output] {
        let lm = loop_at_a_time_margins(&g, &k, side).unwrap();
        assert_eq!(lm.len(), 2);
        for (i, l) in siso.iter().enumerate() {
            assert_eq!(lm[i].channel, i);
            assert_eq!(lm[i].loop_transfer.order(), l.order(), "{side:?} {i}");
            for w in [0.01, 0.3, 1.0, 4.0, 50.0] {
                let (a, b) = (lm[i].loop_transfer.freq_response(w), l.freq_response(w));
                assert!((a - b).norm() <= 1e-10 * b.norm(), "{side:?} {i} at {w}");
            }
            let (m, want) = (lm[i].margins, margins(l).unwrap());
            assert!(
                rel(m.gain_margin, want.gain_margin) < 1e-8,
                "{side:?} {i}: {m:?} {want:?}"
            );
            assert!(rel(m.phase_margin_deg, want.phase_margin_deg) < 1e-8);
            assert!(
                rel(
                    m.gain_crossover_frequency.unwrap(),
                    want.gain_crossover_frequency.unwrap()
                ) < 1e-8
            );
            let d = disk_margin(l, 0.0).unwrap();
            assert!(rel(lm[i].disk.alpha, d.alpha) < 1e-8, "{side:?} {i}");
            assert!(rel(lm[i].disk.frequency.unwrap(), d.frequency.unwrap()) < 1e-5);
        }
        // The multiloop bound of a decoupled loop is the worse of the two channels.
        let mm = multiloop_disk_margin_bound(&g, &k, side, 0.0).unwrap();
        let worst = lm
            .iter()
            .map(|x| x.disk.alpha)
            .fold(f64::INFINITY, f64::min);
        assert!(rel(mm.alpha, worst) < 1e-8, "{mm:?} vs {worst}");
    }
}

/// One channel: loop-at-a-time and the multiloop bound are the SISO disk margin.
#[test]
fn siso_plant_gives_the_siso_margins() {
    let g = tf(&[1.0], &[1.0, 3.0, 3.0, 1.0]);
    let k = tf(&[2.0, 1.0], &[1.0, 0.0]); // PI: 2 + 1/s
    let l = k.try_mul(&g).unwrap();
    let (gs, ks) = (g.to_state_space().unwrap(), k.to_state_space().unwrap());
    for skew in [0.0, 0.7, -0.7] {
        let direct = disk_margin(&l, skew).unwrap();
        for side in [LoopSide::Input, LoopSide::Output] {
            let lm = loop_at_a_time_margins_with(&gs, &ks, side, skew).unwrap();
            assert!(rel(lm[0].disk.alpha, direct.alpha) < 1e-8);
            assert!(rel(lm[0].margins.gain_margin, margins(&l).unwrap().gain_margin) < 1e-8);
            let mm = multiloop_disk_margin_bound(&gs, &ks, side, skew).unwrap();
            assert!(rel(mm.alpha, direct.alpha) < 1e-8, "{mm:?} vs {direct:?}");
            assert!(rel(mm.gain_max, direct.gain_max) < 1e-7);
        }
    }
}

/// The spinning satellite with K = I: L_1 = L_2 = 1/s at both sides, so each loop alone has
/// infinite gain margin, 90° phase margin and disk margin 2. But S = [[s, −a], [a, s]]/(s + 1)
/// and ‖S − I/2‖∞ = (2a + √(4a² + 4))/4 at ω = √(a² + 1) − a: the multiloop bound is
/// α_lb = 2(√(a² + 1) − a) = 0.0998 (gains [0.905, 1.105] = ±0.87 dB, ±5.7°, in both channels
/// at once). The characteristic polynomial with input gains (1 + ε₁, 1 + ε₂) is
/// s² + (2 + ε₁ + ε₂)s + 1 + ε₁ + ε₂ + (a² + 1)ε₁ε₂, so ε₁ = −ε₂ = ε destabilises for
/// ε > 1/√(a² + 1) = 0.0995 — just outside the guaranteed box.
#[test]
fn spinning_satellite() {
    let a = 10.0;
    let g = satellite(a);
    let k = static_gain(DMatrix::identity(2, 2));
    for side in [LoopSide::Input, LoopSide::Output] {
        let lm = loop_at_a_time_margins(&g, &k, side).unwrap();
        for x in &lm {
            let l = &x.loop_transfer;
            assert_eq!(
                (l.num().coeffs().len(), l.den().coeffs().len()),
                (1, 2),
                "{l}"
            );
            assert!(
                rel(l.num().coeffs()[0], 1.0) < 1e-12 && l.den().coeffs()[1] == 0.0,
                "{l}"
            );
            assert_eq!(x.margins.gain_margin, f64::INFINITY);
            assert!((x.margins.phase_margin_deg - 90.0).abs() < 1e-9);
            assert!(rel(x.disk.alpha, 2.0) < CLOSED);
            assert!((x.disk.phase_margin_deg - 90.0).abs() < 1e-7);
        }
        let mm = multiloop_disk_margin_bound(&g, &k, side, 0.0).unwrap();
        let alpha = 2.0 * ((a * a + 1.0f64).sqrt() - a);
        assert!(rel(mm.alpha, alpha) < CLOSED, "{mm:?}");
        assert!(
            rel(mm.frequency.unwrap(), (a * a + 1.0f64).sqrt() - a) < 1e-6,
            "{mm:?}"
        );
        assert!((mm.gain_max - 1.105).abs() < 1e-3 && (mm.gain_min - 0.905).abs() < 1e-3);
        assert!((mm.phase_margin_deg - 5.71).abs() < 0.01);
        // the bound is never above any loop-at-a-time margin
        assert!(lm.iter().all(|x| mm.alpha <= x.disk.alpha));
    }
    // Every corner of the guaranteed box of simultaneous input gains is stable …
    let mm = multiloop_disk_margin_bound(&g, &k, LoopSide::Input, 0.0).unwrap();
    let (lo, hi) = (mm.gain_min * (1.0 + NUDGE), mm.gain_max * (1.0 - NUDGE));
    for f in [[lo, lo], [lo, hi], [hi, lo], [hi, hi]] {
        assert!(stable_with_input_gains(&g, &k, &f), "{f:?}");
    }
    // … one channel at a time any positive gain is, and (1 + ε, 1 − ε) is not for ε > 1/√101.
    for f in [[1e-3, 1.0], [1.0, 1e3], [50.0, 1.0]] {
        assert!(stable_with_input_gains(&g, &k, &f), "{f:?}");
    }
    let eps = 1.0 / (a * a + 1.0f64).sqrt();
    assert!(stable_with_input_gains(
        &g,
        &k,
        &[1.0 + eps * (1.0 - 1e-3), 1.0 - eps * (1.0 - 1e-3)]
    ));
    assert!(!stable_with_input_gains(
        &g,
        &k,
        &[1.0 + eps * (1.0 + 1e-3), 1.0 - eps * (1.0 + 1e-3)]
    ));
}

/// MATLAB's `diskmargin` documentation example: plant (A = [[0, 10], [−10, 0]], B = I,
/// C = [[1, 10], [−10, 1]]) with K = [[1, −2], [0, 1]]. At the output MATLAB reports
/// loop-at-a-time disk margins 2 and 2 (at ω = ∞ and ω = 0) and the μ-based multiloop margin
/// 0.3754 (gains [0.6839, 1.4621]); the unstructured bound must lie below it.
#[test]
fn matlab_diskmargin_example() {
    let g = satellite(10.0);
    let k = static_gain(dmatrix![1.0, -2.0; 0.0, 1.0]);
    let lm = loop_at_a_time_margins(&g, &k, LoopSide::Output).unwrap();
    assert!(rel(lm[0].disk.alpha, 2.0) < CLOSED && rel(lm[1].disk.alpha, 2.0) < CLOSED);
    // L_1 = 1/(s + 20): |S − ½| = |s + 19|/(2|s + 21|) peaks at ∞, as MATLAB reports. L_2 =
    // 21/s makes S − ½ all-pass, so every frequency is a worst case (MATLAB reports 0).
    assert_eq!(lm[0].disk.frequency, Some(f64::INFINITY));
    assert!(rel(lm[0].loop_transfer.den().coeffs()[1], 20.0) < 1e-12);
    assert!(rel(lm[1].loop_transfer.num().coeffs()[0], 21.0) < 1e-12);
    assert_eq!(lm[1].loop_transfer.den().coeffs(), &[1.0, 0.0]);
    // No spurious phase crossover at ω = 0 from an integrator left at p ≈ 1e-16.
    assert_eq!(lm[1].margins.gain_margin, f64::INFINITY);
    let mm = multiloop_disk_margin_bound(&g, &k, LoopSide::Output, 0.0).unwrap();
    assert!(mm.alpha > 0.05 && mm.alpha <= 0.3754, "{mm:?}");
    assert!(mm.gain_max <= 1.4621 && mm.gain_min >= 0.6839);
}

/// A discretised satellite (ZOH, Ts = 0.05) with K = I: the multiloop bound against a sweep
/// of σ_max(S − I/2) over the unit circle, and the channels against their SISO disk margins.
#[test]
fn discrete_mimo_loop() {
    let ts = 0.05;
    let g = satellite(10.0).c2d(ts, Discretization::Zoh).unwrap();
    let k = StateSpace::new_discrete(
        DMatrix::zeros(0, 0),
        DMatrix::zeros(0, 2),
        DMatrix::zeros(2, 0),
        DMatrix::identity(2, 2) * 0.5,
        ts,
    )
    .unwrap();
    let lm = loop_at_a_time_margins(&g, &k, LoopSide::Input).unwrap();
    for x in &lm {
        assert_eq!(x.loop_transfer.sample_time(), Some(ts));
        assert!(
            x.disk.alpha > 0.0 && x.disk.frequency.unwrap() <= core::f64::consts::PI / ts + 1e-12
        );
        check_against_classical(&x.loop_transfer, &x.disk);
    }
    let mm = multiloop_disk_margin_bound(&g, &k, LoopSide::Input, 0.0).unwrap();
    // S = (I + K·G)⁻¹ on the unit circle
    let wn = core::f64::consts::PI / ts;
    let peak = (0..=20_000)
        .map(|i| {
            let w = wn * f64::from(i) / 20_000.0;
            let gj = g.freq_response(w).unwrap() * Complex64::new(0.5, 0.0);
            let s = (DMatrix::identity(2, 2) + gj).try_inverse().unwrap();
            let m = s - DMatrix::identity(2, 2) * Complex64::new(0.5, 0.0);
            m.singular_values().max()
        })
        .fold(0.0, f64::max);
    assert!(mm.alpha * peak <= 1.0 + CLOSED);
    assert!(rel(mm.alpha * peak, 1.0) < 1e-5, "{mm:?} vs {peak}");
    assert!(lm.iter().all(|x| mm.alpha <= x.disk.alpha * (1.0 + CLOSED)));
}

/// An internally unstable loop — the controller's unstable pole cancels the plant's zero — has
/// disk margin 0 in every channel although the cancelled loop gain 1/(s + 1) looks robust.
#[test]
fn internal_instability_gives_zero_disk_margins() {
    let g = tf(&[1.0, -1.0], &[1.0, 2.0, 1.0]).to_state_space().unwrap(); // (s − 1)/(s + 1)²
    let k = tf(&[1.0, 1.0], &[1.0, -1.0]).to_state_space().unwrap(); // (s + 1)/(s − 1)
    let lm = loop_at_a_time_margins(&g, &k, LoopSide::Input).unwrap();
    assert_unstable(&lm[0].disk, "cancelled loop, channel 0");
    let mm = multiloop_disk_margin_bound(&g, &k, LoopSide::Output, 0.0).unwrap();
    assert_unstable(&mm, "cancelled loop, multiloop bound");
    // An unstable closed loop (diag(1/(s − 1)) with K = 0.5·I) likewise; the classical
    // crossings are still reported.
    let g = StateSpace::new(
        DMatrix::identity(2, 2),
        DMatrix::identity(2, 2),
        DMatrix::identity(2, 2),
        DMatrix::zeros(2, 2),
    )
    .unwrap();
    let k = static_gain(DMatrix::identity(2, 2) * 0.5);
    for x in loop_at_a_time_margins(&g, &k, LoopSide::Output).unwrap() {
        assert_eq!(x.disk.alpha, 0.0);
        assert!(x.loop_transfer.poles().unwrap()[0].re > 0.0);
    }
}

#[test]
fn mimo_typed_errors() {
    let g = satellite(10.0);
    let wrong = static_gain(DMatrix::identity(3, 2));
    assert!(matches!(
        loop_at_a_time_margins(&g, &wrong, LoopSide::Input),
        Err(Error::DimensionMismatch { .. })
    ));
    let k = static_gain(DMatrix::identity(2, 2));
    let gd = g.c2d(0.1, Discretization::Zoh).unwrap();
    assert!(matches!(
        multiloop_disk_margin_bound(&gd, &k, LoopSide::Output, 0.0),
        Err(Error::SampleTimeMismatch { .. })
    ));
    assert!(matches!(
        loop_at_a_time_margins_with(&g, &k, LoopSide::Input, f64::NAN),
        Err(Error::InvalidParameter { name: "skew", .. })
    ));
    // an algebraic loop: D_G·D_K = −I
    let gs = static_gain(DMatrix::identity(2, 2));
    let ks = static_gain(-DMatrix::identity(2, 2));
    assert!(matches!(
        multiloop_disk_margin_bound(&gs, &ks, LoopSide::Input, 0.0),
        Err(Error::Singular { .. })
    ));
}
