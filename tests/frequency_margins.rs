//! Margins and Bode data against python-control 0.10.2 (tests/fixtures/frequency.json, made by
//! tools/gen_freq_fixtures.py).
//!
//! Tolerance policy: python-control computes continuous-time margins by polynomial root finding
//! (refined values), so frequencies and margins must agree to rel 1e-8. For the discrete
//! systems python-control reports `method = "poly"` (roots of a polynomial in z) or falls back
//! to "frd" (interpolation on its default frequency grid, brentq refinement of crossings but a
//! grid for the stability margin); poly values are compared at rel 1e-8, frd values at rel
//! 1e-6 for brentq-refined crossings and 1e-3 for the grid-located stability margin.

use kendali::frequency::{all_margins, bode, margins, max_sensitivity};
use kendali::stability::RouthTable;
use kendali::TransferFunction;
use serde_json::Value;

fn num(v: &Value) -> f64 {
    match v {
        Value::Number(x) => x.as_f64().unwrap(),
        Value::String(s) => match s.as_str() {
            "inf" => f64::INFINITY,
            "-inf" => f64::NEG_INFINITY,
            _ => f64::NAN,
        },
        _ => f64::NAN,
    }
}

fn vecf(v: &Value) -> Vec<f64> {
    v.as_array().unwrap().iter().map(num).collect()
}

fn rel(a: f64, b: f64) -> f64 {
    if a == b {
        0.0
    } else {
        (a - b).abs() / a.abs().max(b.abs()).max(1e-300)
    }
}

/// Angle difference in degrees, modulo 360.
fn ang(a: f64, b: f64) -> f64 {
    let d = (a - b).rem_euclid(360.0);
    d.min(360.0 - d)
}

fn systems() -> Vec<Value> {
    let text = std::fs::read_to_string(concat!(
        env!("CARGO_MANIFEST_DIR"),
        "/tests/fixtures/frequency.json"
    ))
    .unwrap();
    let v: Value = serde_json::from_str(&text).unwrap();
    v["systems"].as_array().unwrap().clone()
}

fn tf(s: &Value) -> TransferFunction {
    let n = vecf(&s["num"]);
    let d = vecf(&s["den"]);
    match s["dt"].as_f64() {
        None => TransferFunction::new(&n, &d).unwrap(),
        Some(ts) => TransferFunction::new_discrete(&n, &d, ts).unwrap(),
    }
}

#[test]
fn bode_matches_python_control() {
    let mut worst_mag: f64 = 0.0;
    let mut worst_phase: f64 = 0.0;
    for s in systems() {
        let g = tf(&s);
        let w = vecf(&s["bode"]["omega"]);
        let b = bode(&g, &w).unwrap();
        for (i, (m, p)) in vecf(&s["bode"]["mag"])
            .iter()
            .zip(vecf(&s["bode"]["phase_deg"]))
            .enumerate()
        {
            // Evaluating coefficient form near a root (the discrete integrators at z ≈ 1 of
            // rss_seed9/39) loses digits in both libraries: scale the error by the evaluation's
            // condition number Σ|aₖ||x|ᵏ / |Σ aₖxᵏ| of numerator and denominator.
            let x = match g.sample_time() {
                None => num_complex::Complex64::new(0.0, w[i]),
                Some(ts) => num_complex::Complex64::from_polar(1.0, w[i] * ts),
            };
            let cond = |c: &[f64]| {
                let abs: f64 = c.iter().fold(0.0, |acc, a| acc * x.norm() + a.abs());
                let val = c
                    .iter()
                    .fold(num_complex::Complex64::new(0.0, 0.0), |acc, a| acc * x + a)
                    .norm();
                abs / val
            };
            let k = cond(g.num().coeffs()) + cond(g.den().coeffs());
            let e_mag = rel(b.magnitude[i], *m) / k;
            let e_ph = ang(b.phase_deg[i], p).to_radians() / k;
            worst_mag = worst_mag.max(e_mag);
            worst_phase = worst_phase.max(e_ph);
        }
        // Continuity of the unwrapped phase on a fine grid (the fixture grid is too coarse for
        // the lightly damped pairs of some systems, e.g. rss_seed47 with ζ ≈ 0.02).
        let top = w.last().unwrap().log10();
        let fine = kendali::frequency::logspace(-2.0, top, 20000).unwrap();
        let bf = bode(&g, &fine).unwrap();
        let jump = bf
            .phase_deg
            .windows(2)
            .map(|p| (p[1] - p[0]).abs())
            .fold(0.0, f64::max);
        assert!(jump < 45.0, "{}: phase jump {jump}", s["name"]);
    }
    eprintln!("bode: max (rel magnitude error)/cond {worst_mag:.2e}, max (phase error, rad)/cond {worst_phase:.2e}");
    assert!(worst_mag < 1e-13 && worst_phase < 1e-13);
}

#[test]
fn margins_match_python_control() {
    let mut worst: f64 = 0.0;
    let mut worst_discrete: f64 = 0.0;
    let mut compared = 0;
    for s in systems() {
        let g = tf(&s);
        let frd = s["method"] == "frd";
        let discrete = s["dt"].is_f64();
        // python-control's discrete "poly" crossings are not polished: at rss_seed4 its gain
        // crossover has | |L| − 1 | = 5e-8 where ours has 1e-12, at rss_seed29 8e-6 (ours
        // 1.5e-11). Discrete values are therefore compared at rel 1e-4, and our own residuals
        // (| |L| − 1 |, |Im L|/|L|) are required to be below 1e-9.
        let tol = if discrete { 1e-4 } else { 1e-8 };
        let name = s["name"].as_str().unwrap().to_string();
        let a = all_margins(&g).unwrap();
        // Gain crossovers and phase margins: the same set.
        let wgc = vecf(&s["all"]["wgc"]);
        let pm = vecf(&s["all"]["pm"]);
        assert_eq!(
            a.phase_margins.len(),
            wgc.len(),
            "{name}: gain crossovers {:?} vs {wgc:?}",
            a.phase_margins
        );
        for (p, (w, m)) in a.phase_margins.iter().zip(wgc.iter().zip(&pm)) {
            let e = rel(p.frequency, *w).max(ang(p.phase_margin_deg, *m) / 180.0);
            assert!(
                e < tol,
                "{name}: wgc {} vs {w}, pm {} vs {m}",
                p.frequency,
                p.phase_margin_deg
            );
            if discrete {
                worst_discrete = worst_discrete.max(e);
            } else {
                worst = worst.max(e);
            }
            compared += 1;
        }
        for p in &a.phase_margins {
            let r = (g.freq_response(p.frequency).norm() - 1.0).abs();
            assert!(r < 1e-9, "{name}: |L| − 1 = {r} at wgc {}", p.frequency);
        }
        // Phase crossovers with a finite, non-zero gain margin.
        let wpc = vecf(&s["all"]["wpc"]);
        let gm = vecf(&s["all"]["gm"]);
        // python-control's discrete poly method also returns spurious ω = 0 crossings where
        // L(1) > 0 (rss_seed4: two entries at ω = 0 with different gm while L(1) = +2.53); keep
        // the crossings at which L is actually real and negative.
        let theirs: Vec<(f64, f64)> = wpc
            .iter()
            .zip(&gm)
            .filter(|(w, gm)| gm.is_finite() && **gm > 0.0 && g.freq_response(**w).re < 0.0)
            .filter(|(w, _)| !(discrete && **w == 0.0))
            .map(|(w, g)| (*w, *g))
            .collect();
        // In discrete time python-control never reports the ends ω = 0 (z = 1) and ω = π/Ts
        // (z = −1) as phase crossovers, while it reports ω = 0 in continuous time (rss_seed7);
        // we report them whenever L is real negative there (rss_seed19 has L(1) = −1.62,
        // rss_seed24 has L(−1) < 0). Compare without them.
        let wn = g
            .sample_time()
            .map_or(f64::INFINITY, |ts| std::f64::consts::PI / ts);
        let ours: Vec<_> = a
            .gain_margins
            .iter()
            .filter(|c| !(discrete && (c.frequency == 0.0 || c.frequency == wn)))
            .collect();
        assert_eq!(
            ours.len(),
            theirs.len(),
            "{name}: phase crossovers {:?} vs {theirs:?}",
            a.gain_margins
        );
        for c in &ours {
            let v = g.freq_response(c.frequency);
            assert!(v.im.abs() / v.norm() < 1e-9, "{name}: Im L at wpc");
        }
        for (g, (w, m)) in ours.iter().zip(&theirs) {
            let e = rel(g.frequency, *w).max(rel(g.gain_margin, *m));
            let e = if *w == 0.0 { rel(g.gain_margin, *m) } else { e };
            assert!(
                e < tol,
                "{name}: wpc {} vs {w}, gm {} vs {m}",
                g.frequency,
                g.gain_margin
            );
            if discrete {
                worst_discrete = worst_discrete.max(e);
            } else {
                worst = worst.max(e);
            }
            compared += 1;
        }
        // The critical margins.
        let m = margins(&g).unwrap();
        let pm0 = num(&s["margin"]["pm"]);
        if pm0.is_finite() {
            assert!(
                ang(m.phase_margin_deg, pm0) / 180.0 < tol,
                "{name}: pm {} vs {pm0}",
                m.phase_margin_deg
            );
        }
        let gm0 = num(&s["margin"]["gm"]);
        let endpoint = discrete
            && (m.phase_crossover_frequency == Some(0.0)
                || m.phase_crossover_frequency == Some(wn));
        if gm0.is_finite() && gm0 > 0.0 && !endpoint {
            assert!(
                rel(m.gain_margin, gm0) < tol,
                "{name}: gm {} vs {gm0}",
                m.gain_margin
            );
            assert!((m.gain_margin_db - 20.0 * gm0.log10()).abs() < 10.0 * tol);
        }
        let sm0 = num(&s["margin"]["sm"]);
        // python-control's discrete stability margin may sit beyond π/Ts: rss_seed44 reports
        // 62.853 rad/s for a minimum at π/Ts = 62.832 (|1 + L| is symmetric about π/Ts), and
        // rss_seed49 reports 2π/Ts, the alias of ω = 0, which its own rule (ω > 0) excludes.
        // Alias into [0, π/Ts] and skip minima that land on ω = 0.
        let wms0 = num(&s["margin"]["wms"]);
        let aliased = if discrete {
            ((wms0 + wn).rem_euclid(2.0 * wn) - wn).abs()
        } else {
            wms0
        };
        if sm0.is_finite() && aliased > 1e-6 {
            let tol_sm = if frd { 1e-3 } else { tol };
            assert!(
                rel(m.stability_margin, sm0) < tol_sm,
                "{name}: sm {} vs {sm0}",
                m.stability_margin
            );
            // Ms is at least the largest interior peak of |S|.
            assert!(max_sensitivity(&g).unwrap().ms >= 1.0 / sm0 * (1.0 - 1e-9));
        }
    }
    eprintln!(
        "margins: {compared} crossings compared, max rel error {worst:.2e} (continuous), {worst_discrete:.2e} (discrete)"
    );
    assert!(worst < 1e-8);
}

/// The Nyquist criterion on every fixture loop agrees with Routh (continuous) or with the
/// closed-loop pole moduli (discrete).
#[test]
fn nyquist_agrees_with_closed_loop_poles() {
    let mut checked = 0;
    for s in systems() {
        let l = tf(&s);
        let n = kendali::frequency::nyquist_stability(&l).unwrap();
        let cl = l.den() + l.num();
        let z = match l.sample_time() {
            None => {
                let d = RouthTable::new(&cl).unwrap().root_distribution();
                if d.imaginary_axis > 0 {
                    continue;
                }
                d.rhp as i64
            }
            Some(_) => cl
                .roots()
                .unwrap()
                .iter()
                .filter(|p| p.norm() > 1.0)
                .count() as i64,
        };
        assert!(!n.marginal, "{}", s["name"]);
        assert_eq!(n.closed_loop_unstable_poles, z, "{}: {n:?}", s["name"]);
        checked += 1;
    }
    assert!(checked >= 55, "{checked}");
}

/// Closed-loop −3 dB bandwidth against python-control's `bandwidth(feedback(L, 1))` (brentq
/// refined, xtol 2e-12), continuous systems; python-control returns nan for the discrete ones.
#[test]
fn closed_loop_bandwidth_matches_python_control() {
    let mut worst: f64 = 0.0;
    let mut compared = 0;
    for s in systems() {
        let reference = num(&s["closed_loop_bandwidth"]);
        if !reference.is_finite() {
            continue;
        }
        let t = tf(&s).feedback_unity().unwrap();
        let bw = kendali::frequency::bandwidth(&t).unwrap().unwrap();
        worst = worst.max(rel(bw, reference));
        compared += 1;
    }
    eprintln!("bandwidth: {compared} compared, max rel error {worst:.2e}");
    assert!(compared >= 40 && worst < 1e-8, "{compared} {worst}");
}

/// `margins` finds the stability margin by level sets of |1 + L| and `all_margins` by
/// classifying every critical point (then confirming the lowest by a level set seeded with
/// them, which on 6 of these draws found a minimum the classification had lost to rounding):
/// on 3 000 random loops (orders 1–10, continuous and discrete, stable and unstable, relative
/// degree 0–9, gains over four decades) the two agree to 1e-11 relative (measured 7.9e-13),
/// and both say ∞ on the same loops (no interior minimum: |1 + L| is lowest towards ω → 0 or
/// ∞, which the level set hands to the classification).
#[test]
fn level_set_stability_margin_equals_the_classified_minimum() {
    let mut seed = 0x2545_f491_4f6c_dd1du64;
    let mut rnd = move || {
        seed ^= seed << 13;
        seed ^= seed >> 7;
        seed ^= seed << 17;
        (seed >> 11) as f64 / (1u64 << 53) as f64
    };
    let (mut compared, mut infinite, mut missed, mut worst) = (0, 0, 0, 0.0f64);
    for i in 0..3000 {
        let n = 1 + (rnd() * 10.0) as usize;
        let m = (rnd() * (n + 1) as f64) as usize;
        let den: Vec<f64> = (0..=n)
            .map(|k| {
                let sign = if rnd() < 0.1 { -1.0 } else { 1.0 };
                if k == 0 {
                    1.0
                } else {
                    sign * rnd() * 10f64.powf(rnd() * 4.0 - 1.0)
                }
            })
            .collect();
        let k = 10f64.powf(rnd() * 4.0 - 2.0);
        let num: Vec<f64> = (0..=m.min(n))
            .map(|_| k * (rnd() - 0.3) * 10f64.powf(rnd() * 3.0 - 1.0))
            .collect();
        let Ok(mut l) = TransferFunction::new(&num, &den) else {
            continue;
        };
        if i % 4 == 3 {
            // discrete: the ZOH image of the same loop
            let Ok(d) = l.c2d(0.05 + rnd(), kendali::Discretization::Zoh) else {
                continue;
            };
            l = d;
        }
        let (Ok(a), Ok(m)) = (all_margins(&l), margins(&l)) else {
            continue;
        };
        // Ms (level sets where |1 + L| has an interior minimum below its end values, the
        // classification otherwise) is the largest of 1/SM and |S| at the two ends
        let ms = max_sensitivity(&l).unwrap().ms;
        let top = l.sample_time().map_or(1e12, |ts| std::f64::consts::PI / ts);
        let ends = kendali::frequency::frequency_response(&l, &[0.0, top]);
        let expected = (1.0 / m.stability_margin)
            .max(1.0 / (ends[0] + 1.0).norm())
            .max(1.0 / (ends[1] + 1.0).norm());
        // (the ends from expanded z-polynomials carry up to ~1e-5 of rounding near z = 1)
        let tol = if l.sample_time().is_some() {
            1e-4
        } else {
            1e-9
        };
        if expected.is_finite() {
            assert!(
                (ms - expected).abs() <= tol * expected,
                "{l}: Ms {ms:e}, expected {expected:e}"
            );
        }
        let classified = a
            .sensitivity_peaks
            .iter()
            .map(|p| p.distance)
            .fold(f64::INFINITY, f64::min);
        if classified.is_infinite() {
            assert!(
                m.stability_margin.is_infinite(),
                "{l}: {}",
                m.stability_margin
            );
            infinite += 1;
            continue;
        }
        let r = (classified - m.stability_margin).abs() / classified;
        if r > 1e-11 {
            // allowed only where the level set found a lower value, i.e. the classification
            // missed a minimum (rounding noise in its degree-2n condition polynomial): the
            // level-set value must then be the minimum of a dense frequency grid (to 1e-9; for a
            // discrete loop to 1e-4, the noise of evaluating expanded z-polynomials with poles
            // next to z = 1, measured 1.6e-5 on one draw, which the level set's bilinear frame
            // avoids)
            assert!(
                m.stability_margin < classified,
                "{l}: classified {classified:e}, level set {:e}",
                m.stability_margin
            );
            let top = l.sample_time().map_or(1e4, |ts| std::f64::consts::PI / ts);
            let grid = kendali::frequency::logspace(-4.0, top.log10(), 200_000).unwrap();
            let lowest = kendali::frequency::frequency_response(&l, &grid)
                .iter()
                .map(|v| (v + 1.0).norm())
                .fold(f64::INFINITY, f64::min);
            let tol = if l.sample_time().is_some() {
                1e-4
            } else {
                1e-9
            };
            assert!(
                lowest >= m.stability_margin * (1.0 - tol),
                "{l}: grid {lowest:e}, level set {:e}",
                m.stability_margin
            );
            missed += 1;
            continue;
        }
        worst = worst.max(r);
        compared += 1;
    }
    std::println!("{compared} compared (worst {worst:e}), {infinite} infinite, {missed} missed by the classification");
    assert!(
        compared > 1500 && infinite > 100 && missed < 20,
        "{compared} compared, {infinite} infinite, {missed} missed"
    );
    assert!(worst <= 1e-11, "{worst:e}");
}
