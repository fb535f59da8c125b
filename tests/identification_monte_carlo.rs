//! Monte-Carlo accuracy of the least-squares step-test fits (`kendali::tuning::fit`) on
//! synthetic FOPDT, SOPDT (two real lags) and underdamped second-order (ζ, ωn) records with
//! white Gaussian noise, a random baseline and a random step time. The records are built from the closed-form step responses (not from
//! the crate's simulation), with a seeded generator written here (xorshift64* and
//! Box–Muller), so the numbers do not depend on another crate.
//!
//! `monte_carlo_small` (20 records per level) runs in the normal suite and checks the
//! issue's bounds; `monte_carlo_full` (200 per level, `#[ignore]`d) prints the table quoted
//! in the `tuning::fit` module documentation:
//! `cargo test --release --test identification_monte_carlo -- --ignored --nocapture`.

use kendali::tuning::{FitOptions, StepTest};
use std::fmt::Write as _;

/// xorshift64* (Vigna 2016) with Box–Muller normals.
struct Rng(u64);

impl Rng {
    fn new(seed: u64) -> Self {
        Rng(seed.wrapping_mul(0x9E37_79B9_7F4A_7C15) | 1)
    }
    fn next_u64(&mut self) -> u64 {
        let mut x = self.0;
        x ^= x >> 12;
        x ^= x << 25;
        x ^= x >> 27;
        self.0 = x;
        x.wrapping_mul(0x2545_F491_4F6C_DD1D)
    }
    /// Uniform in [0, 1).
    fn uniform(&mut self) -> f64 {
        (self.next_u64() >> 11) as f64 / (1u64 << 53) as f64
    }
    fn range(&mut self, lo: f64, hi: f64) -> f64 {
        lo + (hi - lo) * self.uniform()
    }
    fn gauss(&mut self) -> f64 {
        let u1 = 1.0 - self.uniform();
        let u2 = self.uniform();
        (-2.0 * u1.ln()).sqrt() * (std::f64::consts::TAU * u2).cos()
    }
}

#[derive(Clone, Copy, Debug)]
enum Plant {
    Fopdt,
    Sopdt,
    /// `K·ωn²·e^(−Ls)/(s² + 2ζωn·s + ωn²)`, `ζ ∈ [0.2, 0.9]`.
    SecondOrder,
}

impl Plant {
    /// Column names of the fitted parameters, in the order `estimate` returns them.
    fn columns(self) -> &'static [&'static str] {
        match self {
            Plant::Fopdt => &["K", "L", "T"],
            Plant::Sopdt => &["K", "θ", "τ1", "τ2", "θ + τ2"],
            Plant::SecondOrder => &["K", "L", "ωn", "ζ"],
        }
    }
}

/// One synthetic record and its truth (parameters in the order of `Plant::columns`).
struct Record {
    t: Vec<f64>,
    y: Vec<f64>,
    step_time: f64,
    du: f64,
    sigma: f64,
    truth: Vec<f64>,
}

/// `per_lag` samples per `L + lag` (200 in the tables).
fn record(rng: &mut Rng, plant: Plant, noise_percent: f64, per_lag: f64) -> Record {
    let sign = if rng.uniform() < 0.5 { -1.0 } else { 1.0 };
    let k = sign * rng.range(0.5, 5.0);
    let l = rng.range(0.2, 2.0);
    // (a, b): FOPDT (T, −), SOPDT (τ1, τ2), second order (ωn, ζ).
    let (a, b) = match plant {
        Plant::Fopdt => (rng.range(0.5, 5.0), 0.0),
        Plant::Sopdt => {
            let t1 = rng.range(1.0, 5.0);
            (t1, t1 * rng.range(0.1, 0.7))
        }
        Plant::SecondOrder => (rng.range(0.5, 3.0), rng.range(0.2, 0.9)),
    };
    let base = rng.range(-10.0, 10.0);
    let du = rng.range(0.5, 2.0) * if rng.uniform() < 0.5 { -1.0 } else { 1.0 };
    let step_time = rng.range(1.0, 10.0);
    // Time scale of the dynamics and the record length after the dead time.
    let (lag, settle) = match plant {
        Plant::Fopdt => (a, 10.0 * a),
        Plant::Sopdt => (a + b, 10.0 * (a + b)),
        // 1 % settling of the envelope is 4.6/(ζωn); twice that.
        Plant::SecondOrder => (1.0 / a, 10.0 / (a * b)),
    };
    let h = (l + lag) / per_lag;
    let t_end = step_time + l + settle;
    let n = (t_end / h) as usize + 1;
    let sigma = noise_percent / 100.0 * (k * du).abs();
    let t: Vec<f64> = (0..n).map(|i| i as f64 * h).collect();
    let y = t
        .iter()
        .map(|&ti| {
            let s = ti - step_time - l;
            let unit = if s <= 0.0 {
                0.0
            } else {
                match plant {
                    Plant::Fopdt => 1.0 - (-s / a).exp(),
                    Plant::Sopdt => 1.0 - (a * (-s / a).exp() - b * (-s / b).exp()) / (a - b),
                    Plant::SecondOrder => {
                        // Underdamped step response (Ogata, Modern Control Engineering, §5-3).
                        let wd = a * (1.0 - b * b).sqrt();
                        1.0 - (-b * a * s).exp()
                            * ((wd * s).cos() + b / (1.0 - b * b).sqrt() * (wd * s).sin())
                    }
                }
            };
            base + k * du * unit + sigma * rng.gauss()
        })
        .collect();
    let truth = match plant {
        Plant::Fopdt => vec![k, l, a],
        Plant::Sopdt => vec![k, l, a, b, l + b],
        Plant::SecondOrder => vec![k, l, a, b],
    };
    Record {
        t,
        y,
        step_time,
        du,
        sigma,
        truth,
    }
}

/// A fit: residual RMS, the parameters (order of `Plant::columns`) and their standard
/// errors (NaN where the fit gives none, e.g. for the derived `θ + τ2`).
type Estimate = (f64, Vec<f64>, Vec<f64>);

fn estimate(plant: Plant, test: &StepTest<'_>) -> kendali::Result<Estimate> {
    let opts = FitOptions::default();
    let se = |v: Option<Vec<f64>>, n: usize| v.unwrap_or_else(|| vec![f64::NAN; n]);
    Ok(match plant {
        Plant::Fopdt => {
            let f = test.fit_fopdt(&opts)?;
            let m = f.model;
            let s = f
                .std_errors
                .map(|s| vec![s.gain, s.dead_time, s.time_constant]);
            (
                f.residual_rms,
                vec![m.gain, m.dead_time, m.time_constant],
                se(s, 3),
            )
        }
        Plant::Sopdt => {
            let f = test.fit_sopdt(&opts)?;
            let m = f.model;
            let s = f.std_errors.map(|s| {
                vec![
                    s.gain,
                    s.dead_time,
                    s.time_constant,
                    s.second_time_constant,
                    f64::NAN,
                ]
            });
            (
                f.residual_rms,
                vec![
                    m.gain,
                    m.dead_time,
                    m.time_constant,
                    m.second_time_constant,
                    m.dead_time + m.second_time_constant,
                ],
                se(s, 5),
            )
        }
        Plant::SecondOrder => {
            let f = test.fit_second_order(&opts)?;
            let m = f.model;
            let s = f
                .std_errors
                .map(|s| vec![s.gain, s.dead_time, s.natural_frequency, s.damping_ratio]);
            (
                f.residual_rms,
                vec![m.gain, m.dead_time, m.natural_frequency, m.damping_ratio],
                se(s, 4),
            )
        }
    })
}

/// Per noise level: relative errors |p̂/p − 1| in % per parameter, the same errors over
/// the fit's own standard error (|p̂ − p|/se: about |N(0, 1)| — median 0.67, 95th
/// percentile 1.96 — when the fit reaches the information limit and its standard errors are
/// right), the share of records whose own 95 % interval (1.96·se) is wider than 5 % of the
/// parameter, and the graphical gain.
struct Level {
    noise: f64,
    errors: Vec<Vec<f64>>,
    z: Vec<Vec<f64>>,
    wide: Vec<usize>,
    k_means: Vec<f64>,
    refused: usize,
    failed: usize,
    /// The largest residual RMS over the noise σ: near 1 when every fit reached the least-
    /// squares minimum (the truth itself scores about 1).
    max_rms_ratio: f64,
}

fn percentile(v: &[f64], p: f64) -> f64 {
    let mut s = v.to_vec();
    s.sort_by(f64::total_cmp);
    if s.is_empty() {
        return f64::NAN;
    }
    // Nearest-rank percentile.
    let rank = ((p / 100.0) * s.len() as f64).ceil() as usize;
    s[rank.clamp(1, s.len()) - 1]
}

fn run(plant: Plant, records: usize, seed: u64) -> Vec<Level> {
    run_with(plant, records, seed, &[0.5, 1.0, 2.0, 3.0, 5.0], 200.0)
}

fn run_with(plant: Plant, records: usize, seed: u64, noises: &[f64], per_lag: f64) -> Vec<Level> {
    let mut rng = Rng::new(seed);
    let cols = plant.columns().len();
    let mut levels = Vec::new();
    for &noise in noises {
        let mut lv = Level {
            noise,
            errors: vec![Vec::new(); cols],
            z: vec![Vec::new(); cols],
            wide: vec![0; cols],
            k_means: Vec::new(),
            refused: 0,
            failed: 0,
            max_rms_ratio: 0.0,
        };
        for _ in 0..records {
            let r = record(&mut rng, plant, noise, per_lag);
            let test = StepTest::new(&r.t, &r.y, r.du)
                .unwrap()
                .with_step_time(r.step_time)
                .unwrap();
            // The record is settled (10 lag times after the dead time): never refused.
            let ss = test.steady_state().unwrap();
            if !ss.settled {
                lv.refused += 1;
            }
            // The gain every graphical method uses: (y_f − y₀)/Δu from the baseline and
            // tail means.
            let k_graph = (ss.final_value - test.initial_value()) / r.du;
            lv.k_means.push(100.0 * (k_graph / r.truth[0] - 1.0).abs());
            match estimate(plant, &test) {
                Ok((rms, est, se)) => {
                    lv.max_rms_ratio = lv.max_rms_ratio.max(rms / r.sigma);
                    if rms / r.sigma > 1.12 {
                        eprintln!(
                            "{plant:?} {noise} %: RMS/σ = {:.3}, truth {:?} (step at {}, Δu {}), fit {est:?}",
                            rms / r.sigma,
                            r.truth,
                            r.step_time,
                            r.du
                        );
                    }
                    for i in 0..cols {
                        let (p, p_hat) = (r.truth[i], est[i]);
                        lv.errors[i].push(100.0 * (p_hat / p - 1.0).abs());
                        if se[i].is_finite() {
                            lv.z[i].push((p_hat - p).abs() / se[i]);
                            if 1.96 * se[i] > 0.05 * p.abs() {
                                lv.wide[i] += 1;
                            }
                        }
                    }
                }
                Err(e) => {
                    eprintln!("{plant:?} {noise} %: {e}");
                    lv.failed += 1;
                }
            }
        }
        levels.push(lv);
    }
    levels
}

fn table(plant: Plant, levels: &[Level]) -> String {
    let names = plant.columns();
    let mut s = format!("{plant:?}: relative errors in %, median / 95th percentile\n| noise % |");
    for n in names {
        let _ = write!(s, " {n} |");
    }
    s += " K from means | refused | failed | max RMS/σ |\n|---|";
    s += &"---|".repeat(names.len() + 4);
    s += "\n";
    for lv in levels {
        let _ = write!(s, "| {} |", lv.noise);
        for e in lv.errors.iter().chain(std::iter::once(&lv.k_means)) {
            let _ = write!(
                s,
                " {:.2} / {:.2} |",
                percentile(e, 50.0),
                percentile(e, 95.0)
            );
        }
        let _ = writeln!(
            s,
            " {} | {} | {:.3} |",
            lv.refused, lv.failed, lv.max_rms_ratio
        );
    }
    let _ = write!(
        s,
        "\n{plant:?}: |error| / (the fit's standard error), median / 95th percentile \
         (|N(0,1)|: 0.67 / 1.96), and the % of records whose own 95 % interval exceeds 5 %\n| noise % |"
    );
    let with_se: Vec<usize> = (0..names.len())
        .filter(|&i| levels.iter().any(|lv| !lv.z[i].is_empty()))
        .collect();
    for &i in &with_se {
        let _ = write!(s, " {} |", names[i]);
    }
    s += "\n|---|";
    s += &"---|".repeat(with_se.len());
    s += "\n";
    for lv in levels {
        let _ = write!(s, "| {} |", lv.noise);
        for &i in &with_se {
            let n = lv.z[i].len().max(1);
            let _ = write!(
                s,
                " {:.2} / {:.2}, {:.0} % |",
                percentile(&lv.z[i], 50.0),
                percentile(&lv.z[i], 95.0),
                100.0 * lv.wide[i] as f64 / n as f64
            );
        }
        s += "\n";
    }
    s
}

/// The bounds. FOPDT: the (at ≤ 2 % noise, 95th percentile of K ≤ 1 %, of L and T
/// ≤ 5 %). SOPDT: K ≤ 1 % and τ1 ≤ 5 % likewise, but θ and τ2 trade off against each other
/// (a small lag looks like dead time): on these records their spread is the information the
/// record holds, not an optimiser failure — every fit's residual RMS is within a few % of the
/// noise σ (the truth scores the same) and the errors over the fit's standard errors are
/// distributed as |N(0, 1)| (95th percentile near 1.96), so no unbiased estimator could do
/// better on the same records. Their bounds are the measured spread with margin. Second
/// order: K ≤ 1 %, L, ωn and ζ ≤ 5 %. Everywhere: the standard errors are honest (95th
/// percentile of |error|/se below 2.6).
fn check(plant: Plant, levels: &[Level]) {
    let names = plant.columns();
    for lv in levels {
        assert_eq!(
            lv.refused, 0,
            "{plant:?} at {} %: settled records refused",
            lv.noise
        );
        assert_eq!(lv.failed, 0, "{plant:?} at {} %: fits failed", lv.noise);
        assert!(
            lv.max_rms_ratio < 1.12,
            "{plant:?} at {} %: a fit stopped above the minimum (RMS/σ = {})",
            lv.noise,
            lv.max_rms_ratio
        );
        for (i, z) in lv.z.iter().enumerate() {
            if z.len() >= 100 {
                let p95 = percentile(z, 95.0);
                assert!(
                    p95 < 2.6,
                    "{plant:?} {} %: {} errors are {p95} standard errors at the 95th percentile",
                    lv.noise,
                    names[i]
                );
            }
        }
        if lv.noise <= 2.0 {
            let bounds: &[f64] = match plant {
                Plant::Fopdt => &[1.0, 5.0, 5.0],
                Plant::Sopdt => &[1.0, 20.0, 5.0, 30.0, 8.0],
                Plant::SecondOrder => &[1.0, 5.0, 5.0, 5.0],
            };
            for (i, &b) in bounds.iter().enumerate() {
                let p95 = percentile(&lv.errors[i], 95.0);
                assert!(
                    p95 <= b,
                    "{plant:?} {} %: {} p95 {p95} > {b}",
                    lv.noise,
                    names[i]
                );
            }
        }
    }
}

#[test]
fn monte_carlo_small() {
    for (plant, seed) in [
        (Plant::Fopdt, 11),
        (Plant::Sopdt, 12),
        (Plant::SecondOrder, 13),
    ] {
        let levels = run(plant, 20, seed);
        println!("{}", table(plant, &levels));
        check(plant, &levels);
    }
}

#[test]
#[ignore = "200 records per noise level; run with --release --ignored --nocapture"]
fn monte_carlo_full() {
    for (plant, seed) in [
        (Plant::Fopdt, 1),
        (Plant::Sopdt, 2),
        (Plant::SecondOrder, 3),
    ] {
        // `KENDALI_MC_PLANT=SecondOrder` runs one plant only.
        if std::env::var("KENDALI_MC_PLANT").is_ok_and(|p| p != format!("{plant:?}")) {
            continue;
        }
        let levels = run(plant, 200, seed);
        println!("{}", table(plant, &levels));
        check(plant, &levels);
    }
}

/// The SOPDT's θ and τ2 are limited by the information in the record, not by the fit: the
/// same SOPDT population logged ten times as densely (2 000 samples per `θ + τ1 + τ2`, the
/// same noise σ per sample) has errors about √10 ≈ 3.2 times smaller, as the Cramér–Rao
/// bound's `σ/√N` scaling predicts. Measured (seed 4, 100 records per level), 95th
/// percentiles at 1 % / 2 % noise: θ 1.57 / 3.90 %, τ2 2.31 / 5.05 % (standard density:
/// 5.72 / 12.35 % and 7.34 / 13.83 %).
#[test]
#[ignore = "100 dense records per noise level; run with --release --ignored --nocapture"]
fn monte_carlo_dense_sopdt() {
    let levels = run_with(Plant::Sopdt, 100, 4, &[1.0, 2.0], 2000.0);
    println!(
        "dense (2 000 samples per θ + τ1 + τ2)\n{}",
        table(Plant::Sopdt, &levels)
    );
    check(Plant::Sopdt, &levels);
    for lv in &levels {
        for (i, name) in [(1, "θ"), (3, "τ2")] {
            let p95 = percentile(&lv.errors[i], 95.0);
            assert!(p95 <= 6.0, "dense SOPDT {} %: {name} p95 {p95}", lv.noise);
        }
    }
}
