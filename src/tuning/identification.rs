//! Process models from a step test: first-order-plus-dead-time (FOPDT) `K·e^(−Ls)/(Ts + 1)` and
//! integrator-plus-dead-time (IPDT) `Kv·e^(−Ls)/s`.
//!
//! A [`StepTest`] holds the samples `(t, y)` of the response to an input step of size `Δu`
//! applied at the step time `t_s` (default `t[0]`), and the initial value `y₀`: the mean of
//! the pre-step baseline `t ≤ t_s` ([`StepTest::with_step_time`]; `y[0]` when the record
//! starts at the step). [`StepTest::from_input`] finds `t_s` and `Δu` in a logged input
//! record. The final value `y_f` is the mean of the last 5 % of the samples after the step,
//! accepted by the statistical settled test of [`StepTest::steady_state`]. With
//! `Δy = y_f − y₀`, the process gain is `K = Δy/Δu`; every graphical method then differs only
//! in how it reads `L` and `T` (measured from `t_s`, crossings searched after `t_s`):
//!
//! | method | function | L, T | source |
//! |---|---|---|---|
//! | tangent at the inflection point | [`StepTest::inflection_tangent`] | line of maximum slope `m` through the inflection point: `L` where it crosses `y₀`, `T = Δy/m` | Ziegler & Nichols 1942; Åström & Hägglund 1995 §2.7 |
//! | symmetric-pair tangent (study 4) | [`StepTest::symmetric_tangent`] | slope `m = (y_b − y_a)/(t_b − t_a)` of the pair `a`, `b = 1 − a`, line through `(t₅₀, y₅₀)`: `L = t₅₀ − Δy/(2m)`, `T = Δy/m` | study 4 (`tangent-method.md`) |
//! | two points | [`StepTest::two_point`] | times `t₁`, `t₂` at fractions `p₁ < p₂`: `T = (t₂ − t₁)/ln((1 − p₁)/(1 − p₂))`, `L = t₂ + T·ln(1 − p₂)` | exact for an FOPDT |
//! | Smith | [`StepTest::smith`] | `p₁ = 1 − e^(−1/3)` (28.3 %), `p₂ = 1 − e^(−1)` (63.2 %): `T = 1.5·(t₂ − t₁)`, `L = t₂ − T` | Smith 1972, *Digital Computer Process Control* |
//! | areas | [`StepTest::area`] | `A₀ = ∫(y_f − y)dt`, `T_ar = A₀/Δy = L + T`, `A₁ = ∫₀^(T_ar)(y − y₀)dt`, `T = e·A₁/Δy`, `L = T_ar − T` | Åström & Hägglund 1995 §2.7 |
//! | IPDT | [`StepTest::ipdt`] | asymptote `y₀ + Kv·Δu·(t − L)` fitted to the last third of the record | Åström & Hägglund 1995 §2.7 |
//!
//! Crossing times `t_p` (first time the response reaches `y₀ + p·Δy`) are interpolated linearly
//! between samples.
//!
//! # Maximum slope
//! The slope at sample `k` is the least-squares slope of a straight line fitted to the `2w + 1`
//! samples around it (`w` = [`StepTest::with_slope_half_width`], default 2) — a local
//! polynomial (Savitzky–Golay) derivative that averages the noise down by `√(Σ(tᵢ − t̄)²)`. The
//! maximum over `k` is taken at a sample (the slope is flat to second order there), and the line
//! passes through the local mean of that window. On a smooth curve sampled at `h` the
//! error is `O((w·h)²·y‴)`.
//!
//! The graphical methods read a few points of the curve, so noise enters them directly; for
//! a noisy record the least-squares fits of the whole record
//! ([`StepTest::fit_fopdt`] and the others, see [`fit`]) are far more accurate, and they
//! estimate `y₀` as a parameter even when the record starts at the step.
//!
//! # Errors (when a method does not apply)
//! - fewer than [`MIN_SAMPLES`] samples: [`Error::RecordTooShort`]; noise above 10 % of
//!   the step (estimated from the median absolute second difference):
//!   [`Error::MethodNotApplicable`] (the fits have no such limit);
//! - no steady state (the trend over the last 20 % of the record exceeds five standard
//!   errors of the noise and 0.5 % of the step, see [`StepTest::steady_state`]):
//!   [`Error::NoSteadyState`] — lengthen the record, use [`StepTest::ipdt`] for an
//!   integrating process, or fit the record with [`StepTest::fit_fopdt`];
//! - `L ≤ 0` (the line crosses `y₀` at or before the step): [`Error::NonPositiveDeadTime`],
//!   carrying the `L` and `T` computed.
//!
//! # Examples
//! ```
//! use kendali::delay::DelayedTransferFunction;
//! use kendali::tuning::StepTest;
//! let plant = DelayedTransferFunction::fopdt(2.0, 0.5, 1.5)?;
//! let t: Vec<f64> = (0..=2000).map(|k| k as f64 * 0.01).collect();
//! let y = plant.step_response(&t)?.output(0);
//! let id = StepTest::new(&t, &y, 1.0)?.smith()?;
//! assert!((id.model.gain - 2.0).abs() < 1e-5);
//! assert!((id.model.dead_time - 0.5).abs() < 1e-5 && (id.model.time_constant - 1.5).abs() < 1e-5);
//! # Ok::<(), kendali::Error>(())
//! ```

// Negated comparisons are deliberate: a NaN must take the error branch.
#![allow(clippy::neg_cmp_op_on_partial_ord)]

use crate::delay::DelayedTransferFunction;
use crate::tuning::fit::{
    self, FitOptions, IntegratorLagParameters, ModelFit, SecondOrderParameters,
};
pub use crate::tuning::rules::IpdtParameters;
use crate::tuning::{FopdtParameters, SopdtParameters};
use crate::{Error, Result};

/// The fewest samples a step test may hold.
pub const MIN_SAMPLES: usize = 10;

/// Noise (standard deviation) above this fraction of the step makes a test "too noisy" for
/// the graphical methods.
const MAX_NOISE: f64 = 0.10;

/// An identified FOPDT model and the method that produced it.
///
/// # Examples
/// ```
/// use kendali::tuning::StepTest;
/// let t: Vec<f64> = (0..=1000).map(|k| k as f64 * 0.01).collect();
/// let y: Vec<f64> = t.iter().map(|&t| 1.0 - (-t).exp()).collect();
/// let id = StepTest::new(&t, &y, 1.0)?.symmetric_tangent(0.1);
/// // A first-order lag: the 10/90 line crosses y₀ before the step, L < 0 is rejected.
/// assert!(matches!(id, Err(kendali::Error::NonPositiveDeadTime { .. })));
/// # Ok::<(), kendali::Error>(())
/// ```
#[derive(Clone, Copy, Debug, PartialEq)]
#[cfg_attr(feature = "serde", derive(serde::Serialize))]
pub struct Identification {
    /// The model `K·e^(−Ls)/(Ts + 1)`.
    pub model: FopdtParameters,
    /// The method's name, e.g. `"Smith two-point (28.3 %, 63.2 %)"`.
    pub method: &'static str,
}

impl IpdtParameters {
    /// The model as a [`DelayedTransferFunction`].
    ///
    /// # Errors
    /// [`Error::InvalidParameter`] for a zero or non-finite gain or a negative dead time.
    ///
    /// # Examples
    /// ```
    /// use kendali::tuning::IpdtParameters;
    /// let g = IpdtParameters { velocity_gain: 2.0, dead_time: 0.0 }.to_model()?;
    /// assert!((g.freq_response(2.0).norm() - 1.0).abs() < 1e-12);
    /// # Ok::<(), kendali::Error>(())
    /// ```
    pub fn to_model(&self) -> Result<DelayedTransferFunction> {
        DelayedTransferFunction::ipdt(self.velocity_gain, self.dead_time)
    }
}

impl FopdtParameters {
    /// The model `K·e^(−Ls)/(Ts + 1)` as a [`DelayedTransferFunction`].
    ///
    /// # Errors
    /// [`Error::InvalidParameter`] for a zero or non-finite gain, `T ≤ 0` or `L < 0`.
    ///
    /// # Examples
    /// ```
    /// use kendali::tuning::FopdtParameters;
    /// let g = FopdtParameters { gain: 2.0, dead_time: 0.5, time_constant: 1.0 }.to_model()?;
    /// assert_eq!(g.dc_gain(), 2.0);
    /// # Ok::<(), kendali::Error>(())
    /// ```
    pub fn to_model(&self) -> Result<DelayedTransferFunction> {
        DelayedTransferFunction::fopdt(self.gain, self.dead_time, self.time_constant)
    }
}

/// The identified IPDT model and the method name.
///
/// # Examples
/// ```
/// use kendali::tuning::StepTest;
/// let t: Vec<f64> = (0..=500).map(|k| k as f64 * 0.02).collect();
/// let y: Vec<f64> = t.iter().map(|&t| if t > 1.0 { 0.5 * (t - 1.0) } else { 0.0 }).collect();
/// let id = StepTest::new(&t, &y, 1.0)?.ipdt()?;
/// assert!((id.model.velocity_gain - 0.5).abs() < 1e-12 && (id.model.dead_time - 1.0).abs() < 1e-12);
/// # Ok::<(), kendali::Error>(())
/// ```
#[derive(Clone, Copy, Debug, PartialEq)]
#[cfg_attr(feature = "serde", derive(serde::Serialize))]
pub struct IpdtIdentification {
    /// The model `Kv·e^(−Ls)/s`.
    pub model: IpdtParameters,
    /// The method's name.
    pub method: &'static str,
}

/// The samples of a step test; see the [module documentation](self).
///
/// # Examples
/// ```
/// use kendali::tuning::StepTest;
/// assert!(StepTest::new(&[0.0, 1.0], &[0.0, 1.0], 1.0).is_err()); // too few samples
/// ```
#[derive(Clone, Copy, Debug)]
pub struct StepTest<'a> {
    t: &'a [f64],
    y: &'a [f64],
    input_step: f64,
    y_initial: f64,
    half_width: usize,
    /// The step time `t_s`.
    step_time: f64,
    /// The first sample at or after `t_s`.
    first: usize,
}

/// The steady-state decision of a step test: the final value and the statistical test of
/// whether the record has settled; see [`StepTest::steady_state`].
///
/// # Examples
/// ```
/// use kendali::tuning::StepTest;
/// let t: Vec<f64> = (0..100).map(f64::from).collect();
/// let s = StepTest::new(&t, &t, 1.0)?.steady_state()?; // a ramp
/// assert!(!s.settled && s.drift > 10.0 * s.drift_std_error);
/// # Ok::<(), kendali::Error>(())
/// ```
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct SteadyState {
    /// The final value `y_f`: the mean of the last 5 % of the samples after the step (at
    /// least 3).
    pub final_value: f64,
    /// The standard error of `y_f` from the noise estimate, `σ/√n`.
    pub final_value_std_error: f64,
    /// The change of the least-squares line through the last 20 % of the samples after the
    /// step over that window, output units (signed).
    pub drift: f64,
    /// Its standard error, `σ·D/√Σ(tᵢ − t̄)²` for the window duration `D`.
    pub drift_std_error: f64,
    /// The noise level `σ` used: the larger of [`StepTest::noise_level`] and the residual
    /// standard deviation of the line fit.
    pub noise: f64,
    /// `false` when the record is still moving: `|drift| > 5·drift_std_error` **and**
    /// `|drift| > 0.5 %` of the step `|y_f − y₀|`.
    pub settled: bool,
}

/// # Construction
impl<'a> StepTest<'a> {
    /// A step test: response `y` at increasing times `t` to an input step of `input_step`
    /// applied at `t[0]`.
    ///
    /// # Errors
    /// [`Error::DimensionMismatch`] for lengths that differ; [`Error::RecordTooShort`]
    /// for fewer than [`MIN_SAMPLES`] samples; [`Error::NonFinite`];
    /// [`Error::InvalidParameter`] for a zero step; [`Error::NonIncreasingTime`] for times
    /// that do not increase.
    ///
    /// # Examples
    /// ```
    /// use kendali::tuning::StepTest;
    /// let t: Vec<f64> = (0..20).map(f64::from).collect();
    /// assert!(StepTest::new(&t, &t, 0.0).is_err());
    /// assert!(StepTest::new(&t, &t, 1.0).is_ok());
    /// ```
    pub fn new(t: &'a [f64], y: &'a [f64], input_step: f64) -> Result<Self> {
        if t.len() > crate::tuning::fit::MAX_FIT_SAMPLES {
            return Err(Error::TooLarge {
                what: "step-test samples",
                requested: t.len(),
                limit: crate::tuning::fit::MAX_FIT_SAMPLES,
            });
        }
        if t.len() != y.len() {
            return Err(Error::DimensionMismatch {
                what: "t and y",
                expected: (t.len(), 1),
                found: (y.len(), 1),
            });
        }
        if t.len() < MIN_SAMPLES {
            return Err(Error::RecordTooShort {
                reason: "fewer than 10 samples: record at least 10, better several hundred",
            });
        }
        crate::error::check_finite("time vector", t)?;
        crate::error::check_finite("response", y)?;
        if !input_step.is_finite() || input_step == 0.0 {
            return Err(Error::InvalidParameter {
                name: "input_step",
                value: input_step,
                reason: "the input step must be finite and non-zero",
            });
        }
        if let Some(k) = (1..t.len()).find(|&k| !(t[k] > t[k - 1])) {
            return Err(Error::NonIncreasingTime {
                index: k,
                value: t[k],
            });
        }
        Ok(Self {
            t,
            y,
            input_step,
            y_initial: y[0],
            half_width: 2,
            step_time: t[0],
            first: 0,
        })
    }

    /// Sets the step time `t_s` (default `t[0]`): the samples at `t ≤ t_s` are the pre-step
    /// baseline, and the initial value `y₀` becomes their mean. Dead times are measured from
    /// `t_s`.
    ///
    /// # Errors
    /// [`Error::InvalidParameter`] for a non-finite `t_s` or one before `t[0]`;
    /// [`Error::RecordTooShort`] when fewer than
    /// [`MIN_SAMPLES`] samples follow it.
    ///
    /// # Examples
    /// ```
    /// use kendali::tuning::StepTest;
    /// let t: Vec<f64> = (0..40).map(f64::from).collect();
    /// let y: Vec<f64> = t.iter().map(|&t| if t < 10.0 { 5.0 } else { 6.0 }).collect();
    /// let s = StepTest::new(&t, &y, 1.0)?.with_step_time(9.5)?;
    /// assert_eq!((s.initial_value(), s.step_time()), (5.0, 9.5));
    /// # Ok::<(), kendali::Error>(())
    /// ```
    pub fn with_step_time(mut self, step_time: f64) -> Result<Self> {
        if !(step_time.is_finite() && step_time >= self.t[0]) {
            return Err(Error::InvalidParameter {
                name: "step_time",
                value: step_time,
                reason: "the step time must be finite and not before the first sample",
            });
        }
        let first = self.t.partition_point(|&v| v < step_time);
        if self.t.len() - first < MIN_SAMPLES {
            return Err(Error::RecordTooShort {
                reason:
                    "fewer than 10 samples after the step time: record the response after the step",
            });
        }
        let base = self.t.partition_point(|&v| v <= step_time).max(1);
        self.y_initial = self.y[..base].iter().sum::<f64>() / base as f64;
        self.step_time = step_time;
        self.first = first;
        Ok(self)
    }

    /// A step test from a logged input record `u`: the step time is the first sample at
    /// which `u` has moved more than half-way from its initial level `u[0]` to its final
    /// level (the median of the last 10 % of the record); the step size `Δu` is the
    /// difference of the input's means after and before it, and `y₀` the mean of the output
    /// before it (see [`StepTest::with_step_time`]).
    ///
    /// The logged input is taken as held (ZOH): the first sample at the new level is the step
    /// time, so the dead time absorbs up to one sample period of the unknown true switching
    /// instant. An input that is not close to a step is better fitted as a whole record with
    /// [`ProcessData`](crate::tuning::ProcessData).
    ///
    /// # Errors
    /// As [`StepTest::new`] and [`StepTest::with_step_time`]; [`Error::NoExcitation`] when
    /// the input never changes by more than ten times its noise.
    ///
    /// # Examples
    /// ```
    /// use kendali::delay::DelayedTransferFunction;
    /// use kendali::tuning::StepTest;
    /// let t: Vec<f64> = (0..1000).map(|k| k as f64 * 0.02).collect();
    /// let u: Vec<f64> = t.iter().map(|&t| if t >= 2.0 { 3.0 } else { 1.0 }).collect();
    /// let y: Vec<f64> = DelayedTransferFunction::fopdt(0.5, 1.0, 1.5)?
    ///     .forced_response(&t, &u.iter().map(|v| v - 1.0).collect::<Vec<_>>())?.output(0);
    /// let s = StepTest::from_input(&t, &u, &y)?;
    /// assert!((s.step_time() - 2.0).abs() < 1e-12 && s.input_step() == 2.0);
    /// assert!((s.smith()?.model.dead_time - 1.0).abs() < 1e-3);
    /// # Ok::<(), kendali::Error>(())
    /// ```
    pub fn from_input(t: &'a [f64], u: &'a [f64], y: &'a [f64]) -> Result<Self> {
        if u.len() != t.len() {
            return Err(Error::DimensionMismatch {
                what: "t and u",
                expected: (t.len(), 1),
                found: (u.len(), 1),
            });
        }
        crate::error::check_finite("input", u)?;
        let n = u.len();
        if n < MIN_SAMPLES {
            return Err(Error::RecordTooShort {
                reason: "fewer than 10 samples: record at least 10, better several hundred",
            });
        }
        let u0 = u[0];
        let tail = (n / 10).max(1);
        let mut last: Vec<f64> = u[n - tail..].to_vec();
        let mid = last.len() / 2;
        let (_, u1, _) = last.select_nth_unstable_by(mid, f64::total_cmp);
        let u1 = *u1;
        let noise = second_difference_noise(u);
        if !((u1 - u0).abs() > 10.0 * noise) || u1 == u0 {
            return Err(Error::NoExcitation {
                what: "the step test's input",
            });
        }
        let half = 0.5 * (u1 - u0);
        let k = u
            .iter()
            .position(|&v| (v - u0) * half.signum() >= half.abs())
            .ok_or(Error::NoExcitation {
                what: "the step test's input",
            })?;
        let before = u[..k].iter().sum::<f64>() / k.max(1) as f64;
        let after = u[k..].iter().sum::<f64>() / (n - k) as f64;
        let step = Self::new(t, y, after - before)?;
        step.with_step_time(t[k])
    }

    /// Sets the initial (pre-step) value `y₀` (default: the first sample).
    ///
    /// # Examples
    /// ```
    /// use kendali::tuning::StepTest;
    /// let t: Vec<f64> = (0..20).map(f64::from).collect();
    /// assert_eq!(StepTest::new(&t, &t, 1.0)?.with_initial_value(-1.0).initial_value(), -1.0);
    /// # Ok::<(), kendali::Error>(())
    /// ```
    #[must_use]
    pub fn with_initial_value(mut self, y0: f64) -> Self {
        self.y_initial = y0;
        self
    }

    /// Sets the half-width `w ≥ 1` of the local line fit of the slope estimate (see
    /// [Maximum slope](self#maximum-slope)); widen it for noisy data.
    ///
    /// # Examples
    /// ```
    /// use kendali::tuning::StepTest;
    /// let t: Vec<f64> = (0..20).map(f64::from).collect();
    /// assert_eq!(StepTest::new(&t, &t, 1.0)?.with_slope_half_width(0).slope_half_width(), 1);
    /// # Ok::<(), kendali::Error>(())
    /// ```
    #[must_use]
    pub fn with_slope_half_width(mut self, w: usize) -> Self {
        self.half_width = w.max(1);
        self
    }

    /// The initial value `y₀` used.
    ///
    /// # Examples
    /// ```
    /// use kendali::tuning::StepTest;
    /// let t: Vec<f64> = (0..20).map(f64::from).collect();
    /// assert_eq!(StepTest::new(&t, &t, 1.0)?.initial_value(), 0.0);
    /// # Ok::<(), kendali::Error>(())
    /// ```
    #[must_use]
    pub fn initial_value(&self) -> f64 {
        self.y_initial
    }

    /// The slope-fit half-width `w`.
    ///
    /// # Examples
    /// ```
    /// use kendali::tuning::StepTest;
    /// let t: Vec<f64> = (0..20).map(f64::from).collect();
    /// assert_eq!(StepTest::new(&t, &t, 1.0)?.slope_half_width(), 2);
    /// # Ok::<(), kendali::Error>(())
    /// ```
    #[must_use]
    pub fn slope_half_width(&self) -> usize {
        self.half_width
    }

    /// The step time `t_s` (default `t[0]`).
    ///
    /// # Examples
    /// ```
    /// use kendali::tuning::StepTest;
    /// let t: Vec<f64> = (0..20).map(f64::from).collect();
    /// assert_eq!(StepTest::new(&t, &t, 1.0)?.step_time(), 0.0);
    /// # Ok::<(), kendali::Error>(())
    /// ```
    #[must_use]
    pub fn step_time(&self) -> f64 {
        self.step_time
    }

    /// The input step `Δu`.
    ///
    /// # Examples
    /// ```
    /// use kendali::tuning::StepTest;
    /// let t: Vec<f64> = (0..20).map(f64::from).collect();
    /// assert_eq!(StepTest::new(&t, &t, -2.0)?.input_step(), -2.0);
    /// # Ok::<(), kendali::Error>(())
    /// ```
    #[must_use]
    pub fn input_step(&self) -> f64 {
        self.input_step
    }
}

/// `σ ≈ 1.4826·median|Δ²y|/√6`: white-noise standard deviation from second differences.
pub(crate) fn second_difference_noise(y: &[f64]) -> f64 {
    let mut d2: Vec<f64> = y
        .windows(3)
        .map(|w| (w[2] - 2.0 * w[1] + w[0]).abs())
        .collect();
    if d2.is_empty() {
        return 0.0;
    }
    let mid = d2.len() / 2;
    let (_, m, _) = d2.select_nth_unstable_by(mid, f64::total_cmp);
    1.4826 * *m / 6f64.sqrt()
}

/// Least-squares line through `(t, y)`: (slope, residual standard deviation, Σ(t − t̄)²).
pub(crate) fn line_fit(t: &[f64], y: &[f64]) -> (f64, f64, f64) {
    let n = t.len() as f64;
    let tm = t.iter().sum::<f64>() / n;
    let ym = y.iter().sum::<f64>() / n;
    let (mut sty, mut stt) = (0.0, 0.0);
    for (ti, yi) in t.iter().zip(y) {
        sty += (ti - tm) * (yi - ym);
        stt += (ti - tm) * (ti - tm);
    }
    let slope = if stt > 0.0 { sty / stt } else { 0.0 };
    let ssr: f64 = t
        .iter()
        .zip(y)
        .map(|(ti, yi)| {
            let r = yi - ym - slope * (ti - tm);
            r * r
        })
        .sum();
    let dof = (t.len() as f64 - 2.0).max(1.0);
    (slope, (ssr / dof).sqrt(), stt)
}

/// # Analysis
impl StepTest<'_> {
    /// The noise standard deviation estimated from the median absolute second difference
    /// (`σ ≈ 1.4826·median|Δ²y|/√6` for white noise; a smooth response contributes little).
    ///
    /// # Examples
    /// ```
    /// use kendali::tuning::StepTest;
    /// let t: Vec<f64> = (0..100).map(f64::from).collect();
    /// assert_eq!(StepTest::new(&t, &t, 1.0)?.noise_level(), 0.0); // a straight line
    /// # Ok::<(), kendali::Error>(())
    /// ```
    #[must_use]
    pub fn noise_level(&self) -> f64 {
        second_difference_noise(self.y)
    }

    /// The final value and the settled / still-moving decision, a statistical test against
    /// the noise level (see [`SteadyState`]): a least-squares line through the last 20 % of
    /// the samples after the step (at least 5) gives the drift over that window and its
    /// standard error `σ·D/√Σ(tᵢ − t̄)²`; the record is still moving when the drift exceeds
    /// five standard errors (a false alarm on a settled record with white Gaussian noise has
    /// probability 6·10⁻⁷) and is also larger than 0.5 % of the step (so a clean record whose
    /// last 20 % still creeps by less than that is accepted).
    ///
    /// # Errors
    /// [`Error::RecordTooShort`] with fewer than 10 samples after the step.
    ///
    /// # Examples
    /// ```
    /// use kendali::tuning::StepTest;
    /// let t: Vec<f64> = (0..=1000).map(|k| k as f64 * 0.01).collect();
    /// let y: Vec<f64> = t.iter().map(|&t| 2.0 * (1.0 - (-t).exp())).collect();
    /// let s = StepTest::new(&t, &y, 1.0)?.steady_state()?;
    /// assert!(s.settled && (s.final_value - 2.0).abs() < 1e-3);
    /// # Ok::<(), kendali::Error>(())
    /// ```
    pub fn steady_state(&self) -> Result<SteadyState> {
        let (t, y) = (&self.t[self.first..], &self.y[self.first..]);
        let n = y.len();
        if n < MIN_SAMPLES {
            return Err(Error::RecordTooShort {
                reason:
                    "fewer than 10 samples after the step time: record the response after the step",
            });
        }
        let m = (n / 20).max(3);
        let final_value = y[n - m..].iter().sum::<f64>() / m as f64;
        let w = (n / 5).max(5);
        let (tw, yw) = (&t[n - w..], &y[n - w..]);
        let (slope, resid_sd, stt) = line_fit(tw, yw);
        let duration = tw[w - 1] - tw[0];
        let noise = self.noise_level().max(resid_sd);
        let drift = slope * duration;
        let drift_std_error = noise * duration / stt.sqrt();
        let step = (final_value - self.y_initial).abs();
        let settled = !(drift.abs() > 5.0 * drift_std_error && drift.abs() > 0.005 * step);
        Ok(SteadyState {
            final_value,
            final_value_std_error: noise / (m as f64).sqrt(),
            drift,
            drift_std_error,
            noise,
            settled,
        })
    }

    /// The final value `y_f`: the mean of the last 5 % of the record (at least 3 samples).
    ///
    /// # Errors
    /// [`Error::NoSteadyState`] when the record is still moving at its end (see the
    /// [module documentation](self#errors-when-a-method-does-not-apply));
    /// [`Error::MethodNotApplicable`] when no step is visible or the data are too noisy.
    ///
    /// # Examples
    /// ```
    /// use kendali::tuning::StepTest;
    /// let t: Vec<f64> = (0..100).map(f64::from).collect();
    /// let ramp = StepTest::new(&t, &t, 1.0)?;
    /// assert!(matches!(ramp.final_value(), Err(kendali::Error::NoSteadyState { .. })));
    /// # Ok::<(), kendali::Error>(())
    /// ```
    pub fn final_value(&self) -> Result<f64> {
        let ss = self.steady_state()?;
        let last = ss.final_value;
        let step = last - self.y_initial;
        if step == 0.0 || step.abs() <= 10.0 * self.noise_level() {
            return Err(Error::MethodNotApplicable {
                method: "step-response identification",
                reason: "no step is visible in the response (final value = initial value to within the noise)",
            });
        }
        if !ss.settled {
            return Err(Error::NoSteadyState {
                reason: "the response is still moving at the end of the record (its trend over the last 20 % exceeds five standard errors of the noise): lengthen it, or use the IPDT model for an integrating process",
            });
        }
        self.check_noise(step)?;
        Ok(last)
    }

    fn check_noise(&self, step: f64) -> Result<()> {
        if self.noise_level() > MAX_NOISE * step.abs() {
            return Err(Error::MethodNotApplicable {
                method: "step-response identification",
                reason: "too noisy: the noise exceeds 10 % of the step; make a larger step, or fit the whole record (fit_fopdt)",
            });
        }
        Ok(())
    }

    /// First time the response reaches `y₀ + p·Δy`, interpolated.
    fn crossing(&self, p: f64, dy: f64) -> Result<f64> {
        let level = self.y_initial + p * dy;
        let s = dy.signum();
        let k = self.first
            + self.y[self.first..]
                .iter()
                .position(|&v| s * (v - level) >= 0.0)
                .ok_or(Error::NoSteadyState {
                    reason: "the response never reaches the level the method needs",
                })?;
        if k == self.first {
            return Ok(self.t[k].max(self.step_time));
        }
        let (y0, y1) = (self.y[k - 1], self.y[k]);
        let f = if y1 != y0 {
            (level - y0) / (y1 - y0)
        } else {
            1.0
        };
        Ok(self.t[k - 1] + f * (self.t[k] - self.t[k - 1]))
    }

    fn finish(&self, method: &'static str, dy: f64, l: f64, t: f64) -> Result<Identification> {
        if !(t.is_finite() && t > 0.0) {
            return Err(Error::MethodNotApplicable {
                method,
                reason: "the time constant came out <= 0: the response does not look like a first-order lag",
            });
        }
        if !(l > 0.0) {
            return Err(Error::NonPositiveDeadTime {
                method,
                dead_time: l,
                time_constant: t,
            });
        }
        Ok(Identification {
            model: FopdtParameters {
                gain: dy / self.input_step,
                dead_time: l,
                time_constant: t,
            },
            method,
        })
    }

    /// Least-squares slope and centre (t̄, ȳ) of the samples `lo..=hi`.
    fn local_line(&self, lo: usize, hi: usize) -> (f64, f64, f64) {
        let n = (hi - lo + 1) as f64;
        let tm = self.t[lo..=hi].iter().sum::<f64>() / n;
        let ym = self.y[lo..=hi].iter().sum::<f64>() / n;
        let (mut sty, mut stt) = (0.0, 0.0);
        for i in lo..=hi {
            let dt = self.t[i] - tm;
            sty += dt * (self.y[i] - ym);
            stt += dt * dt;
        }
        (sty / stt, tm, ym)
    }
}

/// # Identification
impl StepTest<'_> {
    /// FOPDT from the tangent at the inflection point (the line of maximum slope); see the
    /// [module documentation](self#maximum-slope) for the slope estimate.
    ///
    /// # Errors
    /// As [`StepTest::final_value`]; [`Error::NonPositiveDeadTime`] when the tangent crosses
    /// `y₀` at or before `t[0]` (e.g. a first-order lag, whose steepest point is the start).
    ///
    /// # Examples
    /// ```
    /// use kendali::tuning::StepTest;
    /// // 1/(s + 1)²: inflection at t = 1 with slope 1/e and y = 1 − 2/e, so L = 3 − e, T = e.
    /// let t: Vec<f64> = (0..=4000).map(|k| k as f64 * 0.005).collect();
    /// let y: Vec<f64> = t.iter().map(|&t| 1.0 - (1.0 + t) * (-t).exp()).collect();
    /// let id = StepTest::new(&t, &y, 1.0)?.inflection_tangent()?;
    /// let e = std::f64::consts::E;
    /// assert!((id.model.time_constant - e).abs() < 1e-4);
    /// assert!((id.model.dead_time - (3.0 - e)).abs() < 1e-4);
    /// # Ok::<(), kendali::Error>(())
    /// ```
    pub fn inflection_tangent(&self) -> Result<Identification> {
        const METHOD: &str = "tangent at the inflection point";
        let yf = self.final_value()?;
        let dy = yf - self.y_initial;
        let n = self.y.len();
        let f = self.first;
        let w = self.half_width.min((n - f - 1) / 2);
        let s = dy.signum();
        let slopes: Vec<(f64, f64, f64)> = (f + w..n - w)
            .map(|k| self.local_line(k - w, k + w))
            .collect();
        let (kmax, _) =
            slopes
                .iter()
                .enumerate()
                .fold((0, f64::NEG_INFINITY), |(ki, m), (i, v)| {
                    if s * v.0 > m {
                        (i, s * v.0)
                    } else {
                        (ki, m)
                    }
                });
        // No sub-sample refinement: near a maximum the slope is flat to second order, and a
        // parabola through three slopes extrapolates past the true maximum at a kink (an
        // FOPDT's t = L).
        let (m, tc, yc) = slopes[kmax];
        if s * m <= 0.0 {
            return Err(Error::MethodNotApplicable {
                method: METHOD,
                reason: "the response never moves towards its final value",
            });
        }
        let l = tc - (yc - self.y_initial) / m - self.step_time;
        self.finish(METHOD, dy, l, dy / m)
    }

    /// FOPDT from study 4's tangent: slope from the pair `lower`, `1 − lower` (e.g. 0.3 for
    /// 30/70 %), line through the 50 % point; `L` where it crosses `y₀`, `T` from `L` until
    /// it reaches `y_f`.
    ///
    /// # Errors
    /// [`Error::InvalidParameter`] unless `0 < lower < 0.5`; as [`StepTest::final_value`];
    /// [`Error::NonPositiveDeadTime`] when the line crosses `y₀` at or before `t[0]`.
    ///
    /// # Examples
    /// ```
    /// use kendali::delay::DelayedTransferFunction;
    /// use kendali::tuning::StepTest;
    /// let t: Vec<f64> = (0..=3000).map(|k| k as f64 * 0.01).collect();
    /// let y = DelayedTransferFunction::fopdt(1.0, 1.0, 2.0)?.step_response(&t)?.output(0);
    /// let id = StepTest::new(&t, &y, 1.0)?.symmetric_tangent(0.3)?;
    /// // The secant of an exponential is flatter than its initial slope: T > 2, L < 1.
    /// assert!(id.model.time_constant > 2.0 && id.model.dead_time < 1.0);
    /// # Ok::<(), kendali::Error>(())
    /// ```
    pub fn symmetric_tangent(&self, lower: f64) -> Result<Identification> {
        if !(lower > 0.0 && lower < 0.5) {
            return Err(Error::InvalidParameter {
                name: "lower",
                value: lower,
                reason: "the lower fraction of the pair must lie in (0, 0.5), e.g. 0.3 for 30/70 %",
            });
        }
        let method = match (lower * 100.0).round() as u32 {
            40 => "symmetric tangent 40/60 %",
            30 => "symmetric tangent 30/70 %",
            20 => "symmetric tangent 20/80 %",
            10 => "symmetric tangent 10/90 %",
            _ => "symmetric tangent",
        };
        let yf = self.final_value()?;
        let dy = yf - self.y_initial;
        let ta = self.crossing(lower, dy)?;
        let tb = self.crossing(1.0 - lower, dy)?;
        let t50 = self.crossing(0.5, dy)?;
        let m = (1.0 - 2.0 * lower) * dy / (tb - ta);
        let l = t50 - 0.5 * dy / m - self.step_time;
        self.finish(method, dy, l, dy / m)
    }

    /// FOPDT through two points: the times `t₁`, `t₂` at which the response reaches the
    /// fractions `p1 < p2` of the step; exact for an FOPDT.
    ///
    /// # Errors
    /// [`Error::InvalidParameter`] unless `0 < p1 < p2 < 1`; as [`StepTest::final_value`];
    /// [`Error::NonPositiveDeadTime`].
    ///
    /// # Examples
    /// ```
    /// use kendali::delay::DelayedTransferFunction;
    /// use kendali::tuning::StepTest;
    /// let t: Vec<f64> = (0..=3000).map(|k| k as f64 * 0.01).collect();
    /// let y = DelayedTransferFunction::fopdt(1.0, 1.0, 2.0)?.step_response(&t)?.output(0);
    /// let id = StepTest::new(&t, &y, 1.0)?.two_point(0.35, 0.85)?;
    /// assert!((id.model.time_constant - 2.0).abs() < 1e-5 && (id.model.dead_time - 1.0).abs() < 1e-5);
    /// # Ok::<(), kendali::Error>(())
    /// ```
    pub fn two_point(&self, p1: f64, p2: f64) -> Result<Identification> {
        if !(p1 > 0.0 && p1 < p2 && p2 < 1.0) {
            return Err(Error::InvalidParameter {
                name: "p1, p2",
                value: p1,
                reason: "need 0 < p1 < p2 < 1",
            });
        }
        self.two_point_named("two-point", p1, p2)
    }

    /// Smith's two-point method: 28.3 % and 63.2 % (exactly `1 − e^(−1/3)` and `1 − e^(−1)`),
    /// `T = 1.5·(t₆₃ − t₂₈)`, `L = t₆₃ − T`.
    ///
    /// # Errors
    /// As [`StepTest::two_point`].
    ///
    /// # Examples
    /// ```
    /// use kendali::delay::DelayedTransferFunction;
    /// use kendali::tuning::StepTest;
    /// let t: Vec<f64> = (0..=3000).map(|k| k as f64 * 0.01).collect();
    /// let y = DelayedTransferFunction::fopdt(3.0, 0.7, 2.0)?.step_response(&t)?.output(0);
    /// let id = StepTest::new(&t, &y, 2.0)?.smith()?;
    /// assert!((id.model.gain - 1.5).abs() < 1e-6 && (id.model.dead_time - 0.7).abs() < 1e-5);
    /// # Ok::<(), kendali::Error>(())
    /// ```
    pub fn smith(&self) -> Result<Identification> {
        self.two_point_named(
            "Smith two-point (28.3 %, 63.2 %)",
            1.0 - (-1.0f64 / 3.0).exp(),
            1.0 - (-1.0f64).exp(),
        )
    }

    fn two_point_named(&self, method: &'static str, p1: f64, p2: f64) -> Result<Identification> {
        let yf = self.final_value()?;
        let dy = yf - self.y_initial;
        let t1 = self.crossing(p1, dy)?;
        let t2 = self.crossing(p2, dy)?;
        let tc = (t2 - t1) / ((1.0 - p1) / (1.0 - p2)).ln();
        let l = t2 + tc * (1.0 - p2).ln() - self.step_time;
        self.finish(method, dy, l, tc)
    }

    /// FOPDT by the area method of Åström & Hägglund (trapezoidal integrals; the partial
    /// interval up to `T_ar` interpolated linearly).
    ///
    /// # Errors
    /// As [`StepTest::final_value`]; [`Error::NonPositiveDeadTime`].
    ///
    /// # Examples
    /// ```
    /// use kendali::delay::DelayedTransferFunction;
    /// use kendali::tuning::StepTest;
    /// let t: Vec<f64> = (0..=3000).map(|k| k as f64 * 0.01).collect();
    /// let y = DelayedTransferFunction::fopdt(1.0, 1.0, 2.0)?.step_response(&t)?.output(0);
    /// let id = StepTest::new(&t, &y, 1.0)?.area()?;
    /// assert!((id.model.time_constant - 2.0).abs() < 1e-3 && (id.model.dead_time - 1.0).abs() < 1e-3);
    /// # Ok::<(), kendali::Error>(())
    /// ```
    pub fn area(&self) -> Result<Identification> {
        const METHOD: &str = "area method (Åström & Hägglund)";
        let yf = self.final_value()?;
        let dy = yf - self.y_initial;
        let (t, y, y0) = (&self.t[self.first..], &self.y[self.first..], self.y_initial);
        // From the step time to the first sample after it the output is still at y₀.
        let lead = t[0] - self.step_time;
        let a0: f64 = lead * (yf - y0)
            + t.windows(2)
                .zip(y.windows(2))
                .map(|(tw, yw)| 0.5 * (tw[1] - tw[0]) * ((yf - yw[0]) + (yf - yw[1])))
                .sum::<f64>();
        let tar = a0 / dy;
        let t_end = self.step_time + tar;
        if !(tar > 0.0) || t_end > t[t.len() - 1] {
            return Err(Error::MethodNotApplicable {
                method: METHOD,
                reason: "the area above the response is not positive or exceeds the record: the response overshoots or is too short",
            });
        }
        let mut a1 = 0.0;
        for k in 0..t.len() - 1 {
            let (ta, tb) = (t[k], t[k + 1]);
            let (za, zb) = (y[k] - y0, y[k + 1] - y0);
            if tb <= t_end {
                a1 += 0.5 * (tb - ta) * (za + zb);
            } else {
                let f = (t_end - ta) / (tb - ta);
                let zc = za + f * (zb - za);
                a1 += 0.5 * (t_end - ta) * (za + zc);
                break;
            }
        }
        let tc = std::f64::consts::E * a1 / dy;
        self.finish(METHOD, dy, tar - tc, tc)
    }

    /// IPDT model `Kv·e^(−Ls)/s` from the asymptote of an integrating response: a
    /// least-squares line through the last third of the record, `Kv = slope/Δu`, `L` where
    /// the line crosses `y₀`.
    ///
    /// # Errors
    /// [`Error::MethodNotApplicable`] when the response settles (use an FOPDT method), when
    /// the slope is not constant over the last third (the two halves differ by more than
    /// 5 %: lengthen the record), or the data are too noisy; [`Error::NonPositiveDeadTime`]
    /// (with `time_constant` = NaN) when the asymptote crosses `y₀` at or before `t[0]`.
    ///
    /// # Examples
    /// ```
    /// use kendali::tuning::StepTest;
    /// let t: Vec<f64> = (0..=1000).map(|k| k as f64 * 0.01).collect();
    /// let y: Vec<f64> = t.iter().map(|&t| 1.0 - (-t).exp()).collect();
    /// assert!(StepTest::new(&t, &y, 1.0)?.ipdt().is_err()); // it settles
    /// # Ok::<(), kendali::Error>(())
    /// ```
    pub fn ipdt(&self) -> Result<IpdtIdentification> {
        const METHOD: &str = "integrator plus dead time (asymptote)";
        let n = self.y.len();
        let lo = n - (n - self.first) / 3;
        let mid = (lo + n - 1) / 2;
        let (s_all, tm, ym) = self.local_line(lo, n - 1);
        let (s1, _, _) = self.local_line(lo, mid);
        let (s2, _, _) = self.local_line(mid, n - 1);
        let rise = s_all * (self.t[n - 1] - self.t[lo]);
        if !(rise.abs() > 10.0 * self.noise_level()) || (s1 - s2).abs() > 0.05 * s_all.abs() {
            let settles = self.final_value().is_ok();
            return Err(Error::MethodNotApplicable {
                method: METHOD,
                reason: if settles {
                    "the response settles: identify an FOPDT model instead"
                } else {
                    "the slope is not constant over the last third of the record: lengthen it"
                },
            });
        }
        self.check_noise(rise)?;
        let l = tm - (ym - self.y_initial) / s_all - self.step_time;
        if !(l > 0.0) {
            return Err(Error::NonPositiveDeadTime {
                method: METHOD,
                dead_time: l,
                time_constant: f64::NAN,
            });
        }
        Ok(IpdtIdentification {
            model: IpdtParameters {
                velocity_gain: s_all / self.input_step,
                dead_time: l,
            },
            method: METHOD,
        })
    }
}

/// # Least-squares fits
///
/// Output-error fits on the whole record (baseline included), with the step at the step time
/// and the dead time a real parameter; see [`fit`]. They start from the
/// graphical methods above where those apply, and need neither a settled record nor a noise
/// level below their limit (a record that stops early gives a larger standard error of the
/// gain instead).
impl StepTest<'_> {
    fn graphical_starts(&self) -> Vec<Vec<f64>> {
        [
            self.smith(),
            self.area(),
            self.inflection_tangent(),
            self.two_point(0.1, 0.9),
        ]
        .into_iter()
        .flatten()
        .map(|id| {
            vec![
                id.model.gain,
                id.model.dead_time,
                id.model.time_constant,
                self.y_initial,
            ]
        })
        .collect()
    }

    /// A second-order start `[K, L, ωn, ζ, y₀]` read off an overshooting record, or `None`
    /// when the (smoothed) response does not overshoot its final value and come back below
    /// it. The response of `ωn²/(s² + 2ζωn·s + ωn²)` crosses its final value at times
    /// spaced exactly `π/ωd` apart and peaks `π/ωd` after the dead time, with overshoot
    /// `Mp = exp(−ζπ/√(1 − ζ²))` (Ogata, *Modern Control Engineering*, 5th ed., §5-3), so the
    /// first upward and downward crossings give `ωd`, the peak gives `L` and `Mp` gives `ζ`.
    /// Without such a start a lightly damped record (ζ ≈ 0.2) can leave the least-squares
    /// fit in a local minimum a period away in dead time.
    fn oscillation_start(&self, gain: f64) -> Option<Vec<f64>> {
        let y_final = self.steady_state().ok()?.final_value;
        let step = y_final - self.y_initial;
        let n = self.t.len();
        let first = self.first.min(n);
        if !(step.abs() > 0.0) || n - first < 3 * MIN_SAMPLES {
            return None;
        }
        // Moving average over 1 % of the record after the step (at least 1 sample each side),
        // normalised so that the baseline is 0 and the final value 1.
        let w = ((n - first) / 200).max(1);
        let mut acc = 0.0;
        let mut r = Vec::with_capacity(n - first);
        for k in first..n {
            acc += self.y[k];
            if k > first + 2 * w {
                acc -= self.y[k - 2 * w - 1];
            }
            if k >= first + 2 * w {
                r.push(((acc / (2 * w + 1) as f64) - self.y_initial) / step);
            }
        }
        let at = |i: usize| self.t[first + w + i];
        let up = r.iter().position(|&v| v > 1.0)?;
        let (peak, &r_peak) = r[up..]
            .iter()
            .enumerate()
            .take_while(|&(_, &v)| v > 1.0)
            .max_by(|a, b| a.1.total_cmp(b.1))?;
        let peak = up + peak;
        let down = peak + r[peak..].iter().position(|&v| v < 1.0)?;
        let half_period = at(down) - at(up);
        let overshoot = r_peak - 1.0;
        if !(half_period > 0.0 && overshoot > 0.0 && overshoot < 1.0) {
            return None;
        }
        let ln = overshoot.ln();
        let zeta = (-ln / (core::f64::consts::PI.powi(2) + ln * ln).sqrt()).clamp(0.01, 0.99);
        let wd = core::f64::consts::PI / half_period;
        let wn = wd / (1.0 - zeta * zeta).sqrt();
        let dead = (at(peak) - self.step_time - half_period).max(0.0);
        let start = vec![gain, dead, wn, zeta, self.y_initial];
        start.iter().all(|v| v.is_finite()).then_some(start)
    }

    /// FOPDT `K·e^(−Ls)/(Ts + 1)` fitted to the whole record.
    ///
    /// # Errors
    /// See [`fit`](crate::tuning::fit#limits-and-errors).
    ///
    /// # Examples
    /// ```
    /// use kendali::delay::DelayedTransferFunction;
    /// use kendali::tuning::{FitOptions, StepTest};
    /// // A record with 2 s of baseline at y = 4 before a step of 0.5 at t = 2 s.
    /// let t: Vec<f64> = (0..1200).map(|k| k as f64 * 0.02).collect();
    /// let y0 = DelayedTransferFunction::fopdt(3.0, 0.8, 2.5)?.step_response(&t)?.output(0);
    /// let y: Vec<f64> = t.iter().map(|&tk| {
    ///     let k = ((tk - 2.0) / 0.02).round();
    ///     4.0 + if k >= 0.0 { 0.5 * y0[k as usize] } else { 0.0 }
    /// }).collect();
    /// let fit = StepTest::new(&t, &y, 0.5)?.with_step_time(2.0)?.fit_fopdt(&FitOptions::default())?;
    /// assert!((fit.model.gain - 3.0).abs() < 1e-6 && (fit.model.dead_time - 0.8).abs() < 1e-6);
    /// assert!((fit.output_offset - 4.0).abs() < 1e-9);
    /// # Ok::<(), kendali::Error>(())
    /// ```
    pub fn fit_fopdt(&self, options: &FitOptions) -> Result<ModelFit<FopdtParameters>> {
        let (th, q) = fit::fit_step(
            self.t,
            self.y,
            self.step_time,
            self.input_step,
            fit::Kind::Fopdt,
            options,
            &self.graphical_starts(),
        )?;
        Ok(fit::fopdt_from(&th, &q))
    }

    /// SOPDT `K·e^(−θs)/((τ1·s + 1)(τ2·s + 1))`, `τ1 ≥ τ2 ≥ 0`, fitted to the whole record
    /// (started from the FOPDT fit, the mean residence time `θ + τ1 + τ2` kept).
    ///
    /// # Errors
    /// See [`fit`](crate::tuning::fit#limits-and-errors).
    ///
    /// # Examples
    /// ```
    /// use kendali::tuning::{simc_pid, FitOptions, StepTest};
    /// use kendali::TransferFunction;
    /// let g = TransferFunction::new(&[1.0], &[3.0, 4.0, 1.0])?; // 1/((3s + 1)(s + 1))
    /// let t: Vec<f64> = (0..2000).map(|k| k as f64 * 0.02).collect();
    /// let y = g.step_response(&t)?.output(0);
    /// let fit = StepTest::new(&t, &y, 1.0)?.fit_sopdt(&FitOptions::default())?;
    /// assert!((fit.model.time_constant - 3.0).abs() < 1e-4 && (fit.model.second_time_constant - 1.0).abs() < 1e-4);
    /// let pid = simc_pid(&fit.model, Some(1.0))?; // SIMC needs exactly this model
    /// assert!(pid.kp() > 0.0);
    /// # Ok::<(), kendali::Error>(())
    /// ```
    pub fn fit_sopdt(&self, options: &FitOptions) -> Result<ModelFit<SopdtParameters>> {
        let first = self.fit_fopdt(options)?;
        let (th, q) = fit::fit_step(
            self.t,
            self.y,
            self.step_time,
            self.input_step,
            fit::Kind::Sopdt,
            options,
            &fit::sopdt_starts_from(&first),
        )?;
        Ok(fit::sopdt_from(&th, &q))
    }

    /// Second order in damping form `K·ωn²·e^(−Ls)/(s² + 2ζωn·s + ωn²)` fitted to the whole
    /// record (started from the FOPDT fit) — for responses that overshoot.
    ///
    /// # Errors
    /// See [`fit`](crate::tuning::fit#limits-and-errors).
    ///
    /// # Examples
    /// ```
    /// use kendali::tuning::{FitOptions, StepTest};
    /// use kendali::TransferFunction;
    /// // The AVR's closed loop overshoots by 83 %: two real poles cannot follow it.
    /// let g = TransferFunction::new(&[4.0], &[1.0, 0.8, 4.0])?; // ωn = 2, ζ = 0.2
    /// let t: Vec<f64> = (0..3000).map(|k| k as f64 * 0.01).collect();
    /// let y = g.step_response(&t)?.output(0);
    /// let m = StepTest::new(&t, &y, 1.0)?.fit_second_order(&FitOptions::default())?.model;
    /// assert!((m.damping_ratio - 0.2).abs() < 1e-6 && (m.natural_frequency - 2.0).abs() < 1e-6);
    /// # Ok::<(), kendali::Error>(())
    /// ```
    pub fn fit_second_order(
        &self,
        options: &FitOptions,
    ) -> Result<ModelFit<SecondOrderParameters>> {
        let first = self.fit_fopdt(options)?;
        let mut starts = fit::second_order_starts_from(&first);
        if let Some(p) = self.oscillation_start(first.model.gain) {
            // The dead time read off the peak is only as good as the smoothing: also a
            // quarter period either side.
            let quarter = 0.5 * core::f64::consts::PI / p[2];
            for dl in [0.0, -quarter, quarter] {
                let mut q = p.clone();
                q[1] = (q[1] + dl).max(0.0);
                starts.push(q);
            }
        }
        let (th, q) = fit::fit_step(
            self.t,
            self.y,
            self.step_time,
            self.input_step,
            fit::Kind::SecondOrder,
            options,
            &starts,
        )?;
        Ok(fit::second_order_from(&th, &q))
    }

    /// IPDT `Kv·e^(−Ls)/s` fitted to the whole record (started from [`StepTest::ipdt`] when
    /// it applies).
    ///
    /// # Errors
    /// See [`fit`](crate::tuning::fit#limits-and-errors).
    ///
    /// # Examples
    /// ```
    /// use kendali::tuning::{FitOptions, StepTest};
    /// let t: Vec<f64> = (0..=500).map(|k| k as f64 * 0.02).collect();
    /// let y: Vec<f64> = t.iter().map(|&t| if t > 1.0 { 0.5 * (t - 1.0) } else { 0.0 }).collect();
    /// let fit = StepTest::new(&t, &y, 1.0)?.fit_ipdt(&FitOptions::default())?;
    /// assert!((fit.model.velocity_gain - 0.5).abs() < 1e-8 && (fit.model.dead_time - 1.0).abs() < 1e-6);
    /// # Ok::<(), kendali::Error>(())
    /// ```
    pub fn fit_ipdt(&self, options: &FitOptions) -> Result<ModelFit<IpdtParameters>> {
        let starts: Vec<Vec<f64>> = self
            .ipdt()
            .map(|id| vec![id.model.velocity_gain, id.model.dead_time, self.y_initial])
            .into_iter()
            .collect();
        let (th, q) = fit::fit_step(
            self.t,
            self.y,
            self.step_time,
            self.input_step,
            fit::Kind::Ipdt,
            options,
            &starts,
        )?;
        Ok(fit::ipdt_from(&th, &q))
    }

    /// Integrator plus lag plus dead time `Kv·e^(−Ls)/(s·(Ts + 1))` fitted to the whole
    /// record.
    ///
    /// # Errors
    /// See [`fit`](crate::tuning::fit#limits-and-errors).
    ///
    /// # Examples
    /// ```
    /// use kendali::tuning::{FitOptions, StepTest};
    /// use kendali::TransferFunction;
    /// // Study 1's beam 0.9545/(s² + 3.0303 s) = 0.315/(s·(0.33 s + 1)).
    /// let beam = TransferFunction::new(&[0.9545], &[1.0, 3.0303, 0.0])?;
    /// let t: Vec<f64> = (0..=2000).map(|k| k as f64 * 0.005).collect();
    /// let y = beam.step_response(&t)?.output(0);
    /// let m = StepTest::new(&t, &y, 1.0)?.fit_integrator_lag(&FitOptions::default())?.model;
    /// assert!((m.velocity_gain - 0.9545 / 3.0303).abs() < 1e-5 && (m.time_constant - 1.0 / 3.0303).abs() < 1e-5);
    /// assert!(m.dead_time < 1e-4);
    /// # Ok::<(), kendali::Error>(())
    /// ```
    pub fn fit_integrator_lag(
        &self,
        options: &FitOptions,
    ) -> Result<ModelFit<IntegratorLagParameters>> {
        let (th, q) = fit::fit_step(
            self.t,
            self.y,
            self.step_time,
            self.input_step,
            fit::Kind::IntegratorLag,
            options,
            &[],
        )?;
        Ok(fit::integrator_lag_from(&th, &q))
    }
}
