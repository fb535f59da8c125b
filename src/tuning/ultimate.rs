//! The ultimate gain `Ku` and period `Tu` — from a model, or from a relay experiment run on a
//! simulation of it.
//!
//! # From a model
//! [`ultimate_from_model`] finds the phase-crossover frequency `ω₁₈₀` where the phase of
//! `G(jω)·e^(−jωL)` first reaches −180° and returns `Ku = 1/|G(jω₁₈₀)|`, `Tu = 2π/ω₁₈₀`:
//! the gain at which a proportional loop oscillates, and the period of that oscillation. The
//! phase is unwrapped along a log-spaced grid (4 000 points spanning four decades beyond the
//! model's slowest and fastest poles, zeros and `1/L`), the first grid interval where it
//! crosses −π is located, and bisection on the continuous phase refines `ω₁₈₀` to rounding.
//!
//! # From a relay experiment (Åström & Hägglund 1984)
//! [`relay_experiment`] closes the loop with a relay `u = ±d` (with hysteresis `ε`:
//! switch to `+d` when `e > ε`, to `−d` when `e < −ε`) around the plant simulated exactly
//! (delay included, see [`crate::delay`]) and measures the limit cycle's amplitude `a` and
//! period `Tosc`. The describing function of the ideal relay, `N(a) = 4d/(π·a)`, gives the
//! estimates
//!
//! ```text
//! Ku ≈ 4d/(π·a),   Tu ≈ Tosc.
//! ```
//!
//! **Approximation error.** The describing function keeps only the fundamental of the square
//! wave `u`; the harmonics (1/3, 1/5, … of it) pass the plant attenuated by `|G(3jω)|/|G(jω)|`,
//! … and shift the output's peak and zero crossings. For a low-pass plant such as
//! `1/(s + 1)³` (harmonics attenuated by ≥ 1/10) the estimates are within a few per cent —
//! measured (tests/delay.rs): Ku 7.79 vs 8 (−2.7 %), Tu 3.684 vs 3.628 (+1.6 %). For an FOPDT
//! the square wave passes with its corners and the error grows with `L/T` in either direction:
//! K = T = L = 1: Ku 2.013 vs 2.262 (−11 %), Tu 2.982 vs 3.097 (−3.7 %); L/T = 0.2: Ku −17 %;
//! L/T = 10: Ku +22 %, Tu −2.5 %. With hysteresis the
//! oscillation lies where `G(jω) = −1/N(a)`, i.e. at a phase of `−π + asin(ε/a)`: the
//! returned `Ku = 4d/(π·a)` is the gain at that point and `Tu` its period, not those at −180°.
//!
//! # Examples
//! ```
//! use kendali::delay::DelayedTransferFunction;
//! use kendali::tuning::{relay_experiment, ultimate_from_model, RelayOptions};
//! use kendali::TransferFunction;
//! let g = DelayedTransferFunction::new(TransferFunction::new(&[1.0], &[1.0, 3.0, 3.0, 1.0])?, 0.0)?;
//! let exact = ultimate_from_model(&g)?;
//! assert!((exact.ultimate_gain - 8.0).abs() < 1e-10);
//! assert!((exact.ultimate_period - 2.0 * std::f64::consts::PI / 3f64.sqrt()).abs() < 1e-10);
//! let relay = relay_experiment(&g, &RelayOptions::default())?;
//! assert!((relay.ultimate.ultimate_gain / 8.0 - 1.0).abs() < 0.1);
//! assert!((relay.ultimate.ultimate_period / exact.ultimate_period - 1.0).abs() < 0.03);
//! # Ok::<(), kendali::Error>(())
//! ```

// Negated comparisons are deliberate: a NaN must take the error branch.
#![allow(clippy::neg_cmp_op_on_partial_ord)]

use crate::delay::{DelaySimulator, DelayedTransferFunction};
use crate::tuning::UltimateParameters;
use crate::{Error, Result};

const METHOD: &str = "ultimate gain from a model";

/// Slowest and fastest characteristic frequencies of a model (poles, zeros, 1/L), for grids.
pub(crate) fn frequency_span(plant: &DelayedTransferFunction) -> Result<(f64, f64)> {
    let mut lo = f64::INFINITY;
    let mut hi: f64 = 0.0;
    let g = plant.rational();
    for r in g.poles()?.into_iter().chain(g.zeros()?) {
        let w = r.norm();
        if w > 1e-12 {
            lo = lo.min(w);
            hi = hi.max(w);
        }
    }
    if plant.delay() > 0.0 {
        lo = lo.min(1.0 / plant.delay());
        hi = hi.max(1.0 / plant.delay());
    }
    if !lo.is_finite() {
        lo = 1.0;
        hi = 1.0;
    }
    Ok((lo, hi))
}

/// Number of integrators (poles at s = 0) of the rational part.
fn integrators(plant: &DelayedTransferFunction) -> usize {
    plant
        .rational()
        .den()
        .coeffs()
        .iter()
        .rev()
        .take_while(|&&c| c == 0.0)
        .count()
}

/// `Ku` and `Tu` at the first phase crossover of `G(jω)·e^(−jωL)`; see the
/// [module documentation](self).
///
/// # Errors
/// [`Error::MethodNotApplicable`] when the phase never reaches −180° (e.g. a first- or
/// second-order lag without delay: `Ku = ∞`) or the low-frequency phase shows a negative
/// gain; errors of the pole and zero computation.
///
/// # Examples
/// ```
/// use kendali::delay::DelayedTransferFunction;
/// use kendali::tuning::ultimate_from_model;
/// // FOPDT with K = T = L = 1: ω₁₈₀ solves atan(ω) + ω = π (ω ≈ 2.0288).
/// let u = ultimate_from_model(&DelayedTransferFunction::fopdt(1.0, 1.0, 1.0)?)?;
/// let w = 2.0 * std::f64::consts::PI / u.ultimate_period;
/// assert!((w.atan() + w - std::f64::consts::PI).abs() < 1e-12);
/// assert!((u.ultimate_gain - (1.0 + w * w).sqrt()).abs() < 1e-10);
/// # Ok::<(), kendali::Error>(())
/// ```
pub fn ultimate_from_model(plant: &DelayedTransferFunction) -> Result<UltimateParameters> {
    let (lo, hi) = frequency_span(plant)?;
    let (w0, w1) = (lo * 1e-4, hi * 1e4);
    const N: usize = 4000;
    let ratio = (w1 / w0).powf(1.0 / (N - 1) as f64);
    let q = integrators(plant);
    let h0 = plant.freq_response(w0);
    // Pick the branch of the initial phase nearest to −q·π/2 (positive gain).
    let target = -(q as f64) * std::f64::consts::FRAC_PI_2;
    let mut phase = h0.arg();
    phase +=
        (2.0 * std::f64::consts::PI) * ((target - phase) / (2.0 * std::f64::consts::PI)).round();
    if (phase - target).abs() > std::f64::consts::FRAC_PI_2 {
        return Err(Error::MethodNotApplicable {
            method: METHOD,
            reason: "the low-frequency phase shows a negative process gain: change the sign of the loop first",
        });
    }
    let mut w_prev = w0;
    let mut h_prev = h0;
    for _ in 1..N {
        let w = w_prev * ratio;
        let h = plant.freq_response(w);
        let next = phase + (h / h_prev).arg();
        if next <= -std::f64::consts::PI {
            // Bisection on the continuous phase φ(ω) = phase + arg(H(ω)/H(w_prev)).
            let (mut a, mut b) = (w_prev, w);
            for _ in 0..200 {
                let m = 0.5 * (a + b);
                if m <= a || m >= b {
                    break;
                }
                let pm = phase + (plant.freq_response(m) / h_prev).arg();
                if pm > -std::f64::consts::PI {
                    a = m;
                } else {
                    b = m;
                }
            }
            let w180 = 0.5 * (a + b);
            let gain = plant.freq_response(w180).norm();
            return Ok(UltimateParameters {
                ultimate_gain: 1.0 / gain,
                ultimate_period: 2.0 * std::f64::consts::PI / w180,
            });
        }
        phase = next;
        w_prev = w;
        h_prev = h;
    }
    Err(Error::MethodNotApplicable {
        method: METHOD,
        reason: "the phase never reaches -180 degrees: a proportional loop cannot oscillate (Ku is infinite)",
    })
}

/// The most samples [`relay_experiment`] simulates (and stores, 8 bytes each),
/// ⌈duration/h⌉ + 1, checked before allocating; the defaults (h = τ/4000 over 80·τ) take
/// 320 001.
pub const MAX_RELAY_SAMPLES: usize = 20_000_000;

/// The shortest oscillation period, in samples, that [`relay_experiment`] accepts as the
/// plant's: shorter is the relay chattering at the sample rate.
pub const MIN_RELAY_PERIOD_SAMPLES: f64 = 20.0;

/// Options of [`relay_experiment`].
///
/// # Examples
/// ```
/// let o = kendali::tuning::RelayOptions::default();
/// assert_eq!((o.amplitude, o.hysteresis, o.periods), (1.0, 0.0, 5));
/// ```
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct RelayOptions {
    /// Relay output amplitude `d` (the input switches between `+d` and `−d`).
    pub amplitude: f64,
    /// Hysteresis `ε ≥ 0` on the error, in output units.
    pub hysteresis: f64,
    /// Simulation step `h`; `None` = `τ/4000` with `τ = L + Σ 1/|pᵢ|` over the non-zero poles.
    pub sample_time: Option<f64>,
    /// Simulated duration; `None` = `80·τ`.
    pub duration: Option<f64>,
    /// Full periods at the end of the record averaged for `Tu` and `a`.
    pub periods: usize,
}

impl Default for RelayOptions {
    fn default() -> Self {
        Self {
            amplitude: 1.0,
            hysteresis: 0.0,
            sample_time: None,
            duration: None,
            periods: 5,
        }
    }
}

/// The outcome of a relay experiment: the estimates and what was measured.
///
/// # Examples
/// ```
/// use kendali::delay::DelayedTransferFunction;
/// use kendali::tuning::{relay_experiment, RelayOptions};
/// let r = relay_experiment(&DelayedTransferFunction::fopdt(1.0, 1.0, 1.0)?, &RelayOptions::default())?;
/// assert!((r.ultimate.ultimate_gain - 4.0 / (std::f64::consts::PI * r.oscillation_amplitude)).abs() < 1e-12);
/// assert_eq!(r.ultimate.ultimate_period, r.oscillation_period);
/// # Ok::<(), kendali::Error>(())
/// ```
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct RelayExperiment {
    /// `Ku ≈ 4d/(π·a)`, `Tu ≈` the oscillation period.
    pub ultimate: UltimateParameters,
    /// Output amplitude `a` (half the peak-to-peak value).
    pub oscillation_amplitude: f64,
    /// Oscillation period, seconds.
    pub oscillation_period: f64,
    /// Simulation step used, seconds.
    pub sample_time: f64,
}

/// Runs a relay feedback experiment on a simulation of `plant` and returns the
/// describing-function estimates of `Ku`, `Tu`; see the [module documentation](self).
///
/// # Errors
/// [`Error::InvalidParameter`] for a non-positive or non-finite amplitude, step or duration,
/// a negative hysteresis or `periods = 0`; [`Error::TooLarge`] for more than
/// [`MAX_RELAY_SAMPLES`] samples; [`Error::MethodNotApplicable`] when no sustained
/// oscillation of at least `periods + 1` cycles appears in the second half of the record, or
/// its period is under [`MIN_RELAY_PERIOD_SAMPLES`] samples (sample-rate chattering).
///
/// # Examples
/// ```
/// use kendali::delay::DelayedTransferFunction;
/// use kendali::tuning::{relay_experiment, RelayOptions};
/// let g = DelayedTransferFunction::fopdt(1.0, 0.5, 1.0)?;
/// let bad = RelayOptions { amplitude: 0.0, ..RelayOptions::default() };
/// assert!(matches!(relay_experiment(&g, &bad), Err(kendali::Error::InvalidParameter { .. })));
/// # Ok::<(), kendali::Error>(())
/// ```
pub fn relay_experiment(
    plant: &DelayedTransferFunction,
    options: &RelayOptions,
) -> Result<RelayExperiment> {
    let d = options.amplitude;
    if !(d.is_finite() && d > 0.0) {
        return Err(Error::InvalidParameter {
            name: "amplitude",
            value: d,
            reason: "the relay amplitude must be finite and > 0",
        });
    }
    let eps = options.hysteresis;
    if !(eps.is_finite() && eps >= 0.0) {
        return Err(Error::InvalidParameter {
            name: "hysteresis",
            value: eps,
            reason: "the hysteresis must be finite and >= 0",
        });
    }
    if options.periods == 0 {
        return Err(Error::InvalidParameter {
            name: "periods",
            value: 0.0,
            reason: "average over at least one period",
        });
    }
    let tau = plant.delay()
        + plant
            .rational()
            .poles()?
            .iter()
            .filter(|p| p.norm() > 1e-12)
            .map(|p| 1.0 / p.norm())
            .sum::<f64>();
    let tau = if tau > 0.0 { tau } else { 1.0 };
    let h = options.sample_time.unwrap_or(tau / 4000.0);
    let duration = options.duration.unwrap_or(80.0 * tau);
    for (name, v) in [("sample_time", h), ("duration", duration)] {
        if !(v.is_finite() && v > 0.0) {
            return Err(Error::InvalidParameter {
                name,
                value: v,
                reason: "must be finite and > 0",
            });
        }
    }
    let steps = (duration / h).ceil() + 1.0;
    crate::error::check_count(
        "samples of the relay experiment (duration / sample_time + 1)",
        steps,
        MAX_RELAY_SAMPLES,
    )?;
    let n = steps as usize;
    let mut sim = DelaySimulator::new(plant.rational(), plant.delay(), h, n)?;
    let mut y = Vec::with_capacity(n);
    let mut u = d;
    let mut yk = sim.step(u);
    y.push(yk);
    for _ in 1..n {
        let e = -yk;
        if e > eps {
            u = d;
        } else if e < -eps {
            u = -d;
        }
        yk = sim.step(u);
        if !yk.is_finite() {
            return Err(Error::NonFiniteState {
                t: y.len() as f64 * h,
            });
        }
        y.push(yk);
    }
    let tail = &y[n / 2..];
    let (ymin, ymax) = tail
        .iter()
        .fold((f64::INFINITY, f64::NEG_INFINITY), |(a, b), &v| {
            (a.min(v), b.max(v))
        });
    let centre = 0.5 * (ymin + ymax);
    let mut ups = Vec::new();
    for (k, w) in tail.windows(2).enumerate() {
        let (a, b) = (w[0] - centre, w[1] - centre);
        if a < 0.0 && b >= 0.0 {
            ups.push((k as f64 + a / (a - b)) * h);
        }
    }
    let need = options.periods + 1;
    if ups.len() < need || ymax - ymin <= 1e-9 * d {
        return Err(Error::MethodNotApplicable {
            method: "relay experiment",
            reason: "no sustained oscillation: the plant's phase never reaches -180 degrees, or lengthen the duration",
        });
    }
    let last = &ups[ups.len() - need..];
    let period = (last[need - 1] - last[0]) / options.periods as f64;
    if !(period >= MIN_RELAY_PERIOD_SAMPLES * h) {
        // A relay that switches every sample or two is chattering at the sample rate, the
        // sampled loop's own limit cycle, not the plant's phase crossover.
        return Err(Error::MethodNotApplicable {
            method: "relay experiment",
            reason: "the oscillation is the relay chattering at the sample rate (period under 20 samples): the plant's phase does not reach -180 degrees (no dead time and order below 3), or reduce sample_time",
        });
    }
    let from = n / 2 + (last[0] / h).floor() as usize;
    let to = (n / 2 + (last[need - 1] / h).ceil() as usize).min(n - 1);
    let (lo, hi) = y[from..=to]
        .iter()
        .fold((f64::INFINITY, f64::NEG_INFINITY), |(a, b), &v| {
            (a.min(v), b.max(v))
        });
    let a = 0.5 * (hi - lo);
    Ok(RelayExperiment {
        ultimate: UltimateParameters {
            ultimate_gain: 4.0 * d / (std::f64::consts::PI * a),
            ultimate_period: period,
        },
        oscillation_amplitude: a,
        oscillation_period: period,
        sample_time: h,
    })
}
