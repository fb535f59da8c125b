//! Process models fitted to a whole measured record by output-error least squares:
//! FOPDT, SOPDT (two real poles), IPDT and integrator-plus-lag, from a step test
//! ([`StepTest`](crate::tuning::StepTest)) or from any recorded input ([`ProcessData`]).
//!
//! # Model and criterion
//! The record is `(t_k, u_k, y_k)`, `k = 0 … N − 1`, on a strictly increasing (not necessarily
//! uniform) time grid. The input is held between samples (zero-order hold: `u(t) = u_k` on
//! `[t_k, t_(k+1))`, `u(t) = u_0` before `t_0`, the process at rest there), or, for a step
//! test, a step of `Δu` at the step time `t_s`. The model output is
//!
//! ```text
//! ŷ(t) = y₀ + G(s)·e^(−L·s)·(u − u_0)
//! ```
//!
//! with the output offset `y₀` a fitted parameter, and the parameters minimise the sum of
//! squared output errors `Σ (y_k − ŷ(t_k))²` over the **whole** record — the output-error
//! ("simulation") criterion of Ljung, *System Identification: Theory for the User* (2nd ed.
//! 1999), §4.2 and §7.3, and of MATLAB's `procest`. The dead time `L` is a real parameter:
//! the delayed input switches at `t_k + L`, and the simulation propagates the model state
//! **exactly** (closed-form exponentials) from event to event, so `ŷ(t_k)` is exact for any
//! real `L`, with no grid rounding of the delay and no Padé approximation.
//!
//! | model | `G(s)` | function | parameters | MATLAB `procest` type |
//! |---|---|---|---|---|
//! | FOPDT | `K/(T·s + 1)` | [`ProcessData::fit_fopdt`] | `K`, `L`, `T` | `P1D` |
//! | SOPDT | `K/((τ1·s + 1)(τ2·s + 1))`, `τ1 ≥ τ2 ≥ 0` | [`ProcessData::fit_sopdt`] | `K`, `θ = L`, `τ1`, `τ2` | `P2D` |
//! | second order | `K·ωn²/(s² + 2ζωn·s + ωn²)`, `0.01 ≤ ζ ≤ 100` | [`ProcessData::fit_second_order`] | `K`, `L`, `ωn`, `ζ` | `P2DU` |
//! | IPDT | `Kv/s` | [`ProcessData::fit_ipdt`] | `Kv`, `L` | `P0DI` |
//! | integrator plus lag | `Kv/(s·(T·s + 1))` | [`ProcessData::fit_integrator_lag`] | `Kv`, `L`, `T` | `P1DI` |
//!
//! The same fits exist on a [`StepTest`](crate::tuning::StepTest) (`fit_fopdt`, …), which
//! simulates the step at the step time exactly instead of a sampled input. The interface
//! follows `procest` (one call per model structure, the output offset estimated, a fit % and
//! parameter uncertainties returned) and the output-error setting of
//! ControlSystemIdentification.jl; the code is the crate's own.
//!
//! # Algorithm
//! Levenberg–Marquardt (Marquardt 1963) with Marquardt's diagonal scaling, Nielsen's damping
//! update and the gain-ratio test, as in Madsen, Nielsen & Tingleff, *Methods for Non-linear
//! Least Squares Problems* (2004), Algorithm 3.16; bounds (`L ≥ 0`, time constants `> 0`,
//! `L` inside the record) by projecting each step onto the box. The Jacobian is by central
//! differences (one-sided at a bound). The start is the best of: the graphical methods of
//! [`StepTest`](crate::tuning::StepTest) where they apply, and a coarse grid over the
//! nonlinear parameters with the gain and offset solved linearly at each point
//! (separable least squares, Golub & Pereyra 1973). The iteration stops when a step changes
//! every parameter by less than `1e-8` relative, or the cost by less than `1e-10`
//! relative, or the residual is at rounding level (`‖y − ŷ‖ ≤ 1e-10·‖y − mean(y)‖`), or no
//! step can lower the cost any more; it is bounded by
//! [`FitOptions::max_iterations`].
//!
//! # Quality measures
//! Every fit returns a [`ModelFit`]: the parameters; the fit percentage of MATLAB's
//! `compare`, `100·(1 − ‖y − ŷ‖/‖y − mean(y)‖)` (NRMSE; 100 is a perfect fit, 0 no better
//! than the mean, negative worse); the residual RMS and mean; approximate standard errors of
//! the parameters from the linearised covariance `σ²·(JᵀJ)⁻¹` with `σ² = SSR/(N − p)`
//! (Ljung 1999, §9.3 — valid for white measurement noise and a model of the right
//! structure); and the iteration count.
//!
//! # Limits and errors
//! At most [`MAX_FIT_SAMPLES`] samples ([`Error::TooLarge`], checked before allocating); at
//! least [`MIN_SAMPLES`] and more than twice the
//! number of parameters. [`Error::NonFinite`] for NaN or infinite samples (with the index),
//! [`Error::NonIncreasingTime`] for time stamps that do not increase, [`Error::NoExcitation`]
//! for an input that never changes, [`Error::RecordTooShort`] when the output does not
//! respond before the record ends (shorter than the dead time) or the fitted dead time
//! reaches the end of the record, [`Error::NotConverged`] when the iteration limit is reached.
//! No result holds NaN or an infinity.
//!
//! # Monte-Carlo accuracy
//! `tests/identification_monte_carlo.rs` (`monte_carlo_full`, `#[ignore]`d; a seeded
//! 20-record version runs in the normal suite) draws 200 records per noise level. FOPDT:
//! `|K| ∈ [0.5, 5]` (sign random), `L ∈ [0.2, 2]`, `T ∈ [0.5, 5]`; SOPDT: `τ1 ∈ [1, 5]`,
//! `τ2/τ1 ∈ [0.1, 0.7]`, `θ ∈ [0.2, 2]`; second order: `ωn ∈ [0.5, 3]` rad/s,
//! `ζ ∈ [0.2, 0.9]`, `L ∈ [0.2, 2]`; a random baseline in `[−10, 10]`, step
//! `|Δu| ∈ [0.5, 2]` at a random step time `t_s ∈ [1, 10]` (given to the fit), the record to
//! `t_s + L + 10·(T or τ1 + τ2)` (second order: `t_s + L + 10/(ζωn)`) sampled at
//! `h = (L + T)/200` (or `(θ + τ1 + τ2)/200`, `(L + 1/ωn)/200`), white Gaussian noise of
//! σ = the given % of the output step `|K·Δu|`. The fits are
//! [`StepTest::fit_fopdt`](crate::tuning::StepTest::fit_fopdt),
//! [`StepTest::fit_sopdt`](crate::tuning::StepTest::fit_sopdt) and
//! [`StepTest::fit_second_order`](crate::tuning::StepTest::fit_second_order) with default
//! options. Relative errors `|p̂/p − 1|` in %, median / 95th percentile (measured, seeds 1, 2
//! and 3):
//!
//! | FOPDT noise % | K | L | T | K from means | refused / failed | max RMS/σ |
//! |---|---|---|---|---|---|---|
//! | 0.5 | 0.02 / 0.07 | 0.15 / 0.77 | 0.09 / 0.29 | 0.05 / 0.14 | 0 / 0 | 1.045 |
//! | 1 | 0.04 / 0.13 | 0.30 / 1.32 | 0.18 / 0.57 | 0.09 / 0.25 | 0 / 0 | 1.047 |
//! | 2 | 0.09 / 0.28 | 0.65 / 3.40 | 0.37 / 1.20 | 0.20 / 0.51 | 0 / 0 | 1.043 |
//! | 3 | 0.13 / 0.38 | 0.87 / 3.89 | 0.56 / 1.76 | 0.26 / 0.88 | 0 / 0 | 1.053 |
//! | 5 | 0.21 / 0.68 | 1.17 / 8.25 | 0.93 / 2.90 | 0.43 / 1.39 | 0 / 0 | 1.042 |
//!
//! | SOPDT noise % | K | θ | τ1 | τ2 | θ + τ2 | K from means | refused / failed | max RMS/σ |
//! |---|---|---|---|---|---|---|---|---|
//! | 0.5 | 0.02 / 0.08 | 0.53 / 3.44 | 0.24 / 1.54 | 1.16 / 4.29 | 0.26 / 1.38 | 0.05 / 0.14 | 0 / 0 | 1.040 |
//! | 1 | 0.05 / 0.16 | 1.21 / 5.72 | 0.61 / 2.95 | 2.31 / 7.34 | 0.67 / 3.01 | 0.10 / 0.28 | 0 / 0 | 1.052 |
//! | 2 | 0.10 / 0.29 | 1.65 / 12.35 | 1.04 / 4.87 | 4.25 / 13.83 | 1.08 / 5.64 | 0.20 / 0.54 | 0 / 0 | 1.046 |
//! | 3 | 0.14 / 0.49 | 3.70 / 16.48 | 1.67 / 7.65 | 7.21 / 27.86 | 1.78 / 8.22 | 0.29 / 0.84 | 0 / 0 | 1.047 |
//! | 5 | 0.25 / 0.81 | 4.57 / 30.81 | 2.45 / 16.30 | 10.60 / 40.56 | 2.83 / 14.08 | 0.53 / 1.27 | 0 / 0 | 1.068 |
//!
//! | second order noise % | K | L | ωn | ζ | K from means | refused / failed | max RMS/σ |
//! |---|---|---|---|---|---|---|---|
//! | 0.5 | 0.02 / 0.06 | 0.08 / 0.48 | 0.07 / 0.39 | 0.09 / 0.34 | 0.03 / 0.12 | 0 / 0 | 1.048 |
//! | 1 | 0.03 / 0.10 | 0.16 / 0.84 | 0.15 / 0.80 | 0.17 / 0.55 | 0.09 / 0.24 | 0 / 0 | 1.041 |
//! | 2 | 0.07 / 0.21 | 0.28 / 1.77 | 0.24 / 1.46 | 0.30 / 1.17 | 0.17 / 0.47 | 0 / 0 | 1.052 |
//! | 3 | 0.10 / 0.30 | 0.40 / 1.95 | 0.35 / 2.17 | 0.41 / 1.89 | 0.25 / 0.75 | 0 / 0 | 1.049 |
//! | 5 | 0.21 / 0.58 | 0.78 / 3.03 | 0.61 / 3.04 | 0.88 / 3.19 | 0.41 / 1.23 | 0 / 0 | 1.040 |
//!
//! "K from means" is the gain the graphical methods use, `(y_f − y₀)/Δu` with `y₀` the mean
//! of the baseline and `y_f` of the last 5 % (the issue measured a 5.9 % worst case at 1 %
//! noise with `y₀ = y[0]`). "Refused" counts records the settled test of
//! [`StepTest::steady_state`](crate::tuning::StepTest::steady_state) called still moving (all
//! are settled); "max RMS/σ" is the largest residual RMS over the noise σ — near 1, as the
//! truth itself scores, so every fit reached the least-squares minimum.
//!
//! **The spread is the information in the record, not the optimiser.** The same run divides
//! each error by the fit's own standard error ([`ModelFit::std_errors`]). For an efficient
//! estimator with honest standard errors that ratio is `|N(0, 1)|`: median 0.67, 95th
//! percentile 1.96. Measured (median / 95th percentile of `|p̂ − p|/se`, and the share of
//! records whose own 95 % interval `1.96·se` is wider than 5 % of the parameter):
//!
//! | noise % | FOPDT L | SOPDT K | SOPDT θ | SOPDT τ1 | SOPDT τ2 | 2nd-order ζ |
//! |---|---|---|---|---|---|---|
//! | 0.5 | 0.70 / 1.89, 0 % | 0.70 / 2.12, 0 % | 0.69 / 1.88, 5 % | 0.53 / 1.99, 0 % | 0.65 / 2.04, 12 % | 0.71 / 1.94, 0 % |
//! | 1 | 0.66 / 1.80, 1 % | 0.70 / 1.99, 0 % | 0.76 / 1.99, 24 % | 0.66 / 1.81, 4 % | 0.65 / 1.76, 100 % | 0.71 / 1.89, 0 % |
//! | 2 | 0.72 / 2.04, 12 % | 0.63 / 1.87, 0 % | 0.59 / 1.90, 62 % | 0.57 / 1.80, 32 % | 0.63 / 1.77, 100 % | 0.64 / 1.88, 0 % |
//! | 3 | 0.70 / 1.87, 24 % | 0.67 / 2.13, 0 % | 0.71 / 2.12, 83 % | 0.62 / 1.79, 51 % | 0.63 / 1.85, 100 % | 0.61 / 1.85, 0 % |
//! | 5 | 0.58 / 1.81, 42 % | 0.70 / 2.05, 0 % | 0.53 / 2.08, 99 % | 0.45 / 1.87, 80 % | 0.48 / 1.84, 100 % | 0.71 / 1.76, 6 % |
//!
//! Every column is `|N(0, 1)|` to within sampling error, so the fits reach the Cramér–Rao
//! limit of these records and their standard errors can be trusted. For the SOPDT the dead
//! time and the small lag trade off (a lag `τ2` delays the response much as dead time does):
//! at 2 % noise 62 % of the records carry too little information to pin `θ` to 5 % at 95 %
//! confidence, and none can pin `τ2`, so no unbiased method can meet a 5 % bound on them; their
//! sum `θ + τ2` is determined about as well as an FOPDT's `L`. With white noise the bound
//! scales as `σ/√N` over a record of fixed length, so a denser log (or a longer,
//! repeated test) is what buys SOPDT accuracy, not a different fit: logged ten times as
//! densely (`monte_carlo_dense_sopdt`), the 95th percentiles at 2 % noise fall to 3.9 % for
//! `θ` and 5.05 % for `τ2` (12.35 % and 13.83 % above). The
//! FOPDT and the second-order model (`K`, `L`, `ωn`, `ζ`) meet 1 % on the gain and 5 % on
//! the rest at ≤ 2 % noise; the SOPDT meets them for `K` and `τ1`.
//!
//! # Examples
//! ```
//! use kendali::delay::DelayedTransferFunction;
//! use kendali::tuning::{FitOptions, ProcessData};
//! let g = DelayedTransferFunction::fopdt(2.0, 0.7, 1.5)?;
//! let t: Vec<f64> = (0..600).map(|k| k as f64 * 0.02).collect();
//! // A pulse input, not a step: any recorded input will do.
//! let u: Vec<f64> = t.iter().map(|&t| if (1.0..4.0).contains(&t) { 1.0 } else { 0.0 }).collect();
//! let y = g.forced_response(&t, &u)?.output(0);
//! let fit = ProcessData::new(&t, &u, &y)?.fit_fopdt(&FitOptions::default())?;
//! assert!((fit.model.gain - 2.0).abs() < 1e-6 && (fit.model.dead_time - 0.7).abs() < 1e-6);
//! assert!(fit.fit_percent > 99.99);
//! # Ok::<(), kendali::Error>(())
//! ```

// Negated comparisons are deliberate: a NaN must take the error branch.
#![allow(clippy::neg_cmp_op_on_partial_ord)]

use nalgebra::{DMatrix, DVector};

use crate::tuning::identification::{IpdtParameters, MIN_SAMPLES};
pub use crate::tuning::rules::IntegratorLagParameters;
use crate::tuning::{FopdtParameters, SopdtParameters};
use crate::{Error, Result};

/// The most samples a record may hold for a fit (the Jacobian holds `N × p` values).
pub const MAX_FIT_SAMPLES: usize = 1_000_000;

/// The largest [`FitOptions::max_iterations`] accepted.
const MAX_ITERATIONS_LIMIT: usize = 10_000;

/// Options of the least-squares fits.
///
/// # Examples
/// ```
/// use kendali::tuning::FitOptions;
/// let o = FitOptions { max_iterations: 50, ..FitOptions::default() };
/// assert_eq!(o.max_iterations, 50);
/// assert!(o.initial_dead_time.is_none());
/// ```
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct FitOptions {
    /// Levenberg–Marquardt iterations at most (default 200, at most 10 000); reaching it is
    /// [`Error::NotConverged`].
    pub max_iterations: usize,
    /// A starting dead time, seconds (default: found by the start search).
    pub initial_dead_time: Option<f64>,
    /// A starting (dominant) time constant, seconds (default: found by the start search).
    pub initial_time_constant: Option<f64>,
}

impl Default for FitOptions {
    fn default() -> Self {
        Self {
            max_iterations: 200,
            initial_dead_time: None,
            initial_time_constant: None,
        }
    }
}

impl IntegratorLagParameters {
    /// The model as a [`DelayedTransferFunction`](crate::delay::DelayedTransferFunction).
    ///
    /// # Errors
    /// [`Error::InvalidParameter`] for a zero or non-finite gain, `T ≤ 0` or `L < 0`.
    ///
    /// # Examples
    /// ```
    /// use kendali::tuning::IntegratorLagParameters;
    /// let g = IntegratorLagParameters { velocity_gain: 1.0, dead_time: 0.5, time_constant: 2.0 }.to_model()?;
    /// assert_eq!(g.delay(), 0.5);
    /// # Ok::<(), kendali::Error>(())
    /// ```
    pub fn to_model(&self) -> Result<crate::delay::DelayedTransferFunction> {
        check_model(self.velocity_gain, self.dead_time, &[self.time_constant])?;
        let tf =
            crate::TransferFunction::new(&[self.velocity_gain], &[self.time_constant, 1.0, 0.0])?;
        crate::delay::DelayedTransferFunction::new(tf, self.dead_time)
    }
}

impl SopdtParameters {
    /// The model `K·e^(−θs)/((τ1·s + 1)(τ2·s + 1))` as a
    /// [`DelayedTransferFunction`](crate::delay::DelayedTransferFunction).
    ///
    /// # Errors
    /// [`Error::InvalidParameter`] as [`SopdtParameters::validate`].
    ///
    /// # Examples
    /// ```
    /// use kendali::tuning::SopdtParameters;
    /// let m = SopdtParameters { gain: 2.0, dead_time: 0.5, time_constant: 3.0, second_time_constant: 1.0 };
    /// assert!((m.to_model()?.dc_gain() - 2.0).abs() < 1e-12);
    /// # Ok::<(), kendali::Error>(())
    /// ```
    pub fn to_model(&self) -> Result<crate::delay::DelayedTransferFunction> {
        self.validate()?;
        let (t1, t2) = (self.time_constant, self.second_time_constant);
        let tf = crate::TransferFunction::new(&[self.gain], &[t1 * t2, t1 + t2, 1.0])?;
        crate::delay::DelayedTransferFunction::new(tf, self.dead_time)
    }
}

fn check_model(gain: f64, dead_time: f64, taus: &[f64]) -> Result<()> {
    if !(gain.is_finite() && gain != 0.0) {
        return Err(Error::InvalidParameter {
            name: "gain",
            value: gain,
            reason: "must be finite and non-zero",
        });
    }
    if !(dead_time.is_finite() && dead_time >= 0.0) {
        return Err(Error::InvalidParameter {
            name: "dead_time",
            value: dead_time,
            reason: "must be finite and >= 0",
        });
    }
    for &t in taus {
        if !(t.is_finite() && t > 0.0) {
            return Err(Error::InvalidParameter {
                name: "time_constant",
                value: t,
                reason: "must be finite and > 0",
            });
        }
    }
    Ok(())
}

/// A fitted model with its quality measures; see the [module documentation](self).
///
/// `std_errors` holds, in the same struct as the model, the approximate standard error of
/// each parameter (same units); it is `None` when `JᵀJ` is singular at the solution (the
/// record cannot tell some parameters apart).
///
/// # Examples
/// ```
/// use kendali::tuning::{FitOptions, StepTest};
/// use kendali::delay::DelayedTransferFunction;
/// let t: Vec<f64> = (0..500).map(|k| k as f64 * 0.05).collect();
/// let y = DelayedTransferFunction::fopdt(1.5, 1.0, 2.0)?.step_response(&t)?.output(0);
/// let fit = StepTest::new(&t, &y, 1.0)?.fit_fopdt(&FitOptions::default())?;
/// assert!(fit.fit_percent > 99.99 && fit.residual_rms < 1e-6 && fit.iterations > 0);
/// # Ok::<(), kendali::Error>(())
/// ```
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct ModelFit<P> {
    /// The fitted model.
    pub model: P,
    /// Approximate standard errors of the model's parameters (same layout and units).
    pub std_errors: Option<P>,
    /// The fitted output offset `y₀` (the output at rest, before the input moves).
    pub output_offset: f64,
    /// Standard error of `y₀`, if `std_errors` is available (else 0).
    pub output_offset_std_error: f64,
    /// `100·(1 − ‖y − ŷ‖/‖y − mean(y)‖)`, % (MATLAB `compare`).
    pub fit_percent: f64,
    /// `√(Σ r_k²/N)` of the residuals `r = y − ŷ`, output units.
    pub residual_rms: f64,
    /// `Σ r_k/N`, output units.
    pub residual_mean: f64,
    /// Samples used, `N`.
    pub samples: usize,
    /// Levenberg–Marquardt iterations made.
    pub iterations: usize,
}

/// "`model`: fit 99.9900 %, residual RMS 1.00000e-6 (500 samples, 7 iterations)".
///
/// # Examples
/// ```
/// use kendali::tuning::{FitOptions, StepTest};
/// use kendali::delay::DelayedTransferFunction;
/// let t: Vec<f64> = (0..500).map(|k| k as f64 * 0.05).collect();
/// let y = DelayedTransferFunction::fopdt(1.5, 1.0, 2.0)?.step_response(&t)?.output(0);
/// let text = StepTest::new(&t, &y, 1.0)?.fit_fopdt(&FitOptions::default())?.to_string();
/// assert!(text.starts_with("K = 1.50000, L = 1.00000 s, T = 2.00000 s: fit "), "{text}");
/// # Ok::<(), kendali::Error>(())
/// ```
impl<P: core::fmt::Display> core::fmt::Display for ModelFit<P> {
    fn fmt(&self, f: &mut core::fmt::Formatter<'_>) -> core::fmt::Result {
        use crate::format::Num;
        write!(
            f,
            "{}: fit {} %, residual RMS {} ({} samples, {} iterations)",
            self.model,
            Num(self.fit_percent),
            Num(self.residual_rms),
            self.samples,
            self.iterations
        )
    }
}

/// A recorded input/output experiment `(t, u, y)` with any input; see the
/// [module documentation](self).
///
/// # Examples
/// ```
/// use kendali::tuning::ProcessData;
/// let t = [0.0, 1.0, 1.0];
/// assert!(matches!(ProcessData::new(&t, &t, &t), Err(kendali::Error::RecordTooShort { .. })));
/// ```
#[derive(Clone, Copy, Debug)]
pub struct ProcessData<'a> {
    t: &'a [f64],
    u: &'a [f64],
    y: &'a [f64],
}

/// Validates the time vector and one signal: lengths, limits, finite, strictly increasing.
pub(crate) fn check_record(t: &[f64], signals: &[(&'static str, &[f64])]) -> Result<()> {
    for (what, s) in signals {
        if s.len() != t.len() {
            return Err(Error::DimensionMismatch {
                what,
                expected: (t.len(), 1),
                found: (s.len(), 1),
            });
        }
    }
    if t.len() > MAX_FIT_SAMPLES {
        return Err(Error::TooLarge {
            what: "record samples",
            requested: t.len(),
            limit: MAX_FIT_SAMPLES,
        });
    }
    if t.len() < MIN_SAMPLES {
        return Err(Error::RecordTooShort {
            reason: "fewer than 10 samples: record at least 10, better several hundred",
        });
    }
    crate::error::check_finite("time vector", t)?;
    for (what, s) in signals {
        crate::error::check_finite(what, s)?;
    }
    if let Some(k) = (1..t.len()).find(|&k| !(t[k] > t[k - 1])) {
        return Err(Error::NonIncreasingTime {
            index: k,
            value: t[k],
        });
    }
    Ok(())
}

impl<'a> ProcessData<'a> {
    /// A record: output `y` at strictly increasing times `t` for the input `u` (held between
    /// samples; the process at rest at `u[0]` before `t[0]`).
    ///
    /// # Errors
    /// [`Error::DimensionMismatch`]; [`Error::RecordTooShort`] for fewer than
    /// [`MIN_SAMPLES`] samples;
    /// [`Error::TooLarge`] above [`MAX_FIT_SAMPLES`]; [`Error::NonFinite`];
    /// [`Error::NonIncreasingTime`]; [`Error::NoExcitation`] for an input that never
    /// changes.
    ///
    /// # Examples
    /// ```
    /// use kendali::tuning::ProcessData;
    /// let t: Vec<f64> = (0..20).map(f64::from).collect();
    /// let u = vec![1.0; 20];
    /// assert!(matches!(ProcessData::new(&t, &u, &t), Err(kendali::Error::NoExcitation { .. })));
    /// ```
    pub fn new(t: &'a [f64], u: &'a [f64], y: &'a [f64]) -> Result<Self> {
        check_record(t, &[("input", u), ("output", y)])?;
        let u0 = u[0];
        let scale = u.iter().fold(0.0f64, |m, v| m.max(v.abs()));
        if !u.iter().any(|&v| (v - u0).abs() > 1e-12 * scale) {
            return Err(Error::NoExcitation { what: "the input" });
        }
        Ok(Self { t, u, y })
    }

    /// FOPDT `K·e^(−Ls)/(Ts + 1)` by output-error least squares.
    ///
    /// # Errors
    /// See the [module documentation](self#limits-and-errors).
    ///
    /// # Examples
    /// See the [module documentation](self#examples).
    pub fn fit_fopdt(&self, options: &FitOptions) -> Result<ModelFit<FopdtParameters>> {
        let p = self.problem(Kind::Fopdt)?;
        let (th, q) = p.fit(options, &[])?;
        Ok(fopdt_fit(&th, &q))
    }

    /// SOPDT `K·e^(−θs)/((τ1·s + 1)(τ2·s + 1))` with two real poles, `τ1 ≥ τ2 ≥ 0`.
    ///
    /// # Errors
    /// See the [module documentation](self#limits-and-errors).
    ///
    /// # Examples
    /// ```
    /// use kendali::delay::DelayedTransferFunction;
    /// use kendali::tuning::{FitOptions, ProcessData};
    /// use kendali::TransferFunction;
    /// let g = DelayedTransferFunction::new(TransferFunction::new(&[1.0], &[2.0, 3.0, 1.0])?, 0.5)?;
    /// let t: Vec<f64> = (0..1500).map(|k| k as f64 * 0.02).collect();
    /// let u: Vec<f64> = t.iter().map(|&t| if t >= 1.0 { 2.0 } else { 0.0 }).collect();
    /// let y = g.forced_response(&t, &u)?.output(0);
    /// let m = ProcessData::new(&t, &u, &y)?.fit_sopdt(&FitOptions::default())?.model;
    /// assert!((m.time_constant - 2.0).abs() < 1e-4 && (m.second_time_constant - 1.0).abs() < 1e-4);
    /// # Ok::<(), kendali::Error>(())
    /// ```
    pub fn fit_sopdt(&self, options: &FitOptions) -> Result<ModelFit<SopdtParameters>> {
        let first = self.fit_fopdt(options)?;
        let p = self.problem(Kind::Sopdt)?;
        let starts = sopdt_starts(&first);
        let (th, q) = p.fit(options, &starts)?;
        Ok(sopdt_fit(&th, &q))
    }

    /// Second order in damping form `K·ωn²·e^(−Ls)/(s² + 2ζωn·s + ωn²)`, any damping
    /// (`0.01 ≤ ζ ≤ 100`) — for an oscillating response, which two real poles cannot fit.
    ///
    /// # Errors
    /// See the [module documentation](self#limits-and-errors).
    ///
    /// # Examples
    /// ```
    /// use kendali::tuning::{FitOptions, ProcessData, SecondOrderParameters};
    /// let truth = SecondOrderParameters { gain: 1.5, dead_time: 0.3, natural_frequency: 2.0, damping_ratio: 0.3 };
    /// let t: Vec<f64> = (0..1000).map(|k| k as f64 * 0.01).collect();
    /// let u: Vec<f64> = t.iter().map(|&t| if t >= 0.5 { 1.0 } else { 0.0 }).collect();
    /// let y = truth.to_model()?.forced_response(&t, &u)?.output(0);
    /// let m = ProcessData::new(&t, &u, &y)?.fit_second_order(&FitOptions::default())?.model;
    /// assert!((m.damping_ratio - 0.3).abs() < 1e-6 && (m.natural_frequency - 2.0).abs() < 1e-6);
    /// # Ok::<(), kendali::Error>(())
    /// ```
    pub fn fit_second_order(
        &self,
        options: &FitOptions,
    ) -> Result<ModelFit<SecondOrderParameters>> {
        let first = self.fit_fopdt(options)?;
        let p = self.problem(Kind::SecondOrder)?;
        let (th, q) = p.fit(options, &second_order_starts(&first))?;
        Ok(second_order_fit(&th, &q))
    }

    /// IPDT `Kv·e^(−Ls)/s`.
    ///
    /// # Errors
    /// See the [module documentation](self#limits-and-errors).
    ///
    /// # Examples
    /// ```
    /// use kendali::delay::DelayedTransferFunction;
    /// use kendali::tuning::{FitOptions, ProcessData};
    /// let t: Vec<f64> = (0..400).map(|k| k as f64 * 0.05).collect();
    /// let u: Vec<f64> = t.iter().map(|&t| if (2.0..5.0).contains(&t) { 1.0 } else { 0.0 }).collect();
    /// let y = DelayedTransferFunction::ipdt(0.4, 1.3)?.forced_response(&t, &u)?.output(0);
    /// let m = ProcessData::new(&t, &u, &y)?.fit_ipdt(&FitOptions::default())?.model;
    /// assert!((m.velocity_gain - 0.4).abs() < 1e-6 && (m.dead_time - 1.3).abs() < 1e-6);
    /// # Ok::<(), kendali::Error>(())
    /// ```
    pub fn fit_ipdt(&self, options: &FitOptions) -> Result<ModelFit<IpdtParameters>> {
        let p = self.problem(Kind::Ipdt)?;
        let (th, q) = p.fit(options, &[])?;
        Ok(ipdt_fit(&th, &q))
    }

    /// Integrator plus lag plus dead time `Kv·e^(−Ls)/(s·(Ts + 1))`.
    ///
    /// # Errors
    /// See the [module documentation](self#limits-and-errors).
    ///
    /// # Examples
    /// ```
    /// use kendali::tuning::{FitOptions, IntegratorLagParameters, ProcessData};
    /// let truth = IntegratorLagParameters { velocity_gain: 0.5, dead_time: 0.4, time_constant: 1.2 };
    /// let t: Vec<f64> = (0..600).map(|k| k as f64 * 0.02).collect();
    /// let u: Vec<f64> = t.iter().map(|&t| if (1.0..3.0).contains(&t) { 1.0 } else { 0.0 }).collect();
    /// let y = truth.to_model()?.forced_response(&t, &u)?.output(0);
    /// let m = ProcessData::new(&t, &u, &y)?.fit_integrator_lag(&FitOptions::default())?.model;
    /// assert!((m.time_constant - 1.2).abs() < 1e-5 && (m.dead_time - 0.4).abs() < 1e-5);
    /// # Ok::<(), kendali::Error>(())
    /// ```
    pub fn fit_integrator_lag(
        &self,
        options: &FitOptions,
    ) -> Result<ModelFit<IntegratorLagParameters>> {
        let p = self.problem(Kind::IntegratorLag)?;
        let (th, q) = p.fit(options, &[])?;
        Ok(integrator_lag_fit(&th, &q))
    }

    fn problem(&self, kind: Kind) -> Result<Problem<'a>> {
        let first = (1..self.u.len())
            .find(|&k| self.u[k] != self.u[k - 1])
            .ok_or(Error::NoExcitation { what: "the input" })?;
        Problem::new(
            self.t,
            self.y,
            Input::Zoh { u: self.u },
            kind,
            self.t[first],
        )
    }
}

/// The input the simulation sees.
#[derive(Clone, Copy, Debug)]
pub(crate) enum Input<'a> {
    /// A step of `size` at `time`.
    Step { time: f64, size: f64 },
    /// Samples held between sample times.
    Zoh { u: &'a [f64] },
}

#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub(crate) enum Kind {
    /// [K, L, T, y0]
    Fopdt,
    /// [K, L, τ1, τ2, y0]
    Sopdt,
    /// [Kv, L, y0]
    Ipdt,
    /// [Kv, L, T, y0]
    IntegratorLag,
    /// [K, L, ωn, ζ, y0]
    SecondOrder,
}

impl Kind {
    fn params(self) -> usize {
        match self {
            Kind::Fopdt | Kind::IntegratorLag => 4,
            Kind::Sopdt | Kind::SecondOrder => 5,
            Kind::Ipdt => 3,
        }
    }
    fn name(self) -> &'static str {
        match self {
            Kind::Fopdt => "FOPDT least-squares fit (Levenberg-Marquardt)",
            Kind::Sopdt => "SOPDT least-squares fit (Levenberg-Marquardt)",
            Kind::Ipdt => "IPDT least-squares fit (Levenberg-Marquardt)",
            Kind::IntegratorLag => "integrator-plus-lag least-squares fit (Levenberg-Marquardt)",
            Kind::SecondOrder => "second-order (ζ, ωn) least-squares fit (Levenberg-Marquardt)",
        }
    }
}

/// What a fit returns besides the parameters.
pub(crate) struct Quality {
    cov_diag: Option<Vec<f64>>,
    fit_percent: f64,
    rms: f64,
    mean: f64,
    samples: usize,
    iterations: usize,
}

fn fopdt_fit(th: &[f64], q: &Quality) -> ModelFit<FopdtParameters> {
    let m = |p: &[f64]| FopdtParameters {
        gain: p[0],
        dead_time: p[1],
        time_constant: p[2],
    };
    finish_fit(m(th), th[3], q, m, 3)
}

fn sopdt_fit(th: &[f64], q: &Quality) -> ModelFit<SopdtParameters> {
    // Order τ1 ≥ τ2 (the model is symmetric in them).
    let swap = th[3] > th[2];
    let m = move |p: &[f64]| {
        let (a, b) = if swap { (p[3], p[2]) } else { (p[2], p[3]) };
        SopdtParameters {
            gain: p[0],
            dead_time: p[1],
            time_constant: a,
            second_time_constant: b,
        }
    };
    finish_fit(m(th), th[4], q, m, 4)
}

fn ipdt_fit(th: &[f64], q: &Quality) -> ModelFit<IpdtParameters> {
    let m = |p: &[f64]| IpdtParameters {
        velocity_gain: p[0],
        dead_time: p[1],
    };
    finish_fit(m(th), th[2], q, m, 2)
}

fn integrator_lag_fit(th: &[f64], q: &Quality) -> ModelFit<IntegratorLagParameters> {
    let m = |p: &[f64]| IntegratorLagParameters {
        velocity_gain: p[0],
        dead_time: p[1],
        time_constant: p[2],
    };
    finish_fit(m(th), th[3], q, m, 3)
}

fn finish_fit<P>(
    model: P,
    offset: f64,
    q: &Quality,
    make: impl Fn(&[f64]) -> P,
    offset_index: usize,
) -> ModelFit<P> {
    let se: Option<Vec<f64>> = q
        .cov_diag
        .as_ref()
        .map(|d| d.iter().map(|v| v.max(0.0).sqrt()).collect());
    ModelFit {
        model,
        std_errors: se.as_ref().map(|s| make(s)),
        output_offset: offset,
        output_offset_std_error: se.as_ref().map_or(0.0, |s| s[offset_index]),
        fit_percent: q.fit_percent,
        residual_rms: q.rms,
        residual_mean: q.mean,
        samples: q.samples,
        iterations: q.iterations,
    }
}

/// SOPDT starting points around an FOPDT fit: keep the mean residence time `L + τ1 + τ2`,
/// spread it over dead time and the two lags.
fn sopdt_starts(f: &ModelFit<FopdtParameters>) -> Vec<Vec<f64>> {
    let (k, l, t) = (f.model.gain, f.model.dead_time, f.model.time_constant);
    let tar = l + t;
    let mut v = Vec::new();
    for r in [0.05, 0.15, 0.3, 0.5, 0.75, 1.0] {
        for q in [0.0, 0.1, 0.2, 0.35, 0.5, 0.65, 0.8] {
            let tau1 = (1.0 - q) * tar / (1.0 + r);
            v.push(vec![k, q * tar, tau1, r * tau1, f.output_offset]);
        }
    }
    v
}

/// One least-squares problem: data, input, model structure, bounds.
pub(crate) struct Problem<'a> {
    t: &'a [f64],
    y: &'a [f64],
    input: Input<'a>,
    kind: Kind,
    lower: Vec<f64>,
    upper: Vec<f64>,
    /// Typical magnitude of each parameter (finite-difference steps, start grid).
    typical: Vec<f64>,
    /// Time span from the first input change to the end of the record.
    span: f64,
}

impl<'a> Problem<'a> {
    pub(crate) fn new(
        t: &'a [f64],
        y: &'a [f64],
        input: Input<'a>,
        kind: Kind,
        t_first: f64,
    ) -> Result<Self> {
        let n = t.len();
        let p = kind.params();
        if n <= 2 * p {
            return Err(Error::RecordTooShort {
                reason: "fewer samples than twice the model's parameters: record several hundred",
            });
        }
        let span = t[n - 1] - t_first;
        let after = t.iter().filter(|&&v| v > t_first).count();
        if !(span > 0.0) || after < p + 2 {
            return Err(Error::RecordTooShort {
                reason:
                    "the record ends (almost) at the input change: record the response after it",
            });
        }
        let y_scale = y.iter().fold(0.0f64, |m, v| m.max(v.abs())).max(1e-300);
        let inf = f64::INFINITY;
        let tau_min = 1e-9 * span;
        let tau_max = 1e3 * span;
        let (lower, upper, typical) = match kind {
            Kind::Fopdt => (
                vec![-inf, 0.0, tau_min, -inf],
                vec![inf, span, tau_max, inf],
                vec![1.0, span, span, y_scale],
            ),
            Kind::Sopdt => (
                vec![-inf, 0.0, tau_min, 0.0, -inf],
                vec![inf, span, tau_max, tau_max, inf],
                vec![1.0, span, span, span, y_scale],
            ),
            Kind::Ipdt => (
                vec![-inf, 0.0, -inf],
                vec![inf, span, inf],
                vec![1.0, span, y_scale],
            ),
            Kind::IntegratorLag => (
                vec![-inf, 0.0, tau_min, -inf],
                vec![inf, span, tau_max, inf],
                vec![1.0, span, span, y_scale],
            ),
            Kind::SecondOrder => (
                vec![-inf, 0.0, 1.0 / tau_max, MIN_DAMPING, -inf],
                vec![inf, span, 1.0 / tau_min, MAX_DAMPING, inf],
                vec![1.0, span, 1.0 / span, 1.0, y_scale],
            ),
        };
        Ok(Self {
            t,
            y,
            input,
            kind,
            lower,
            upper,
            typical,
            span,
        })
    }

    /// Simulates the model with parameters `p` into `out`.
    pub(crate) fn simulate(&self, p: &[f64], out: &mut [f64]) {
        let t = self.t;
        let l = p[1];
        let gain = p[0];
        let y0 = p[self.kind.params() - 1];
        let mut st = [0.0f64; 2];
        let mut v = 0.0;
        let mut tc = t[0];
        let mut j = 1usize; // next switch (ZOH: sample index; step: 0 = pending, else done)
        let (step_time, step_size) = match self.input {
            Input::Step { time, size } => (time, size),
            Input::Zoh { .. } => (0.0, 0.0),
        };
        let mut step_done = false;
        for (i, &ti) in t.iter().enumerate() {
            loop {
                let (ts, du) = match self.input {
                    Input::Step { .. } => {
                        if step_done {
                            break;
                        }
                        (step_time, step_size)
                    }
                    Input::Zoh { u } => {
                        // Skip samples at which the input does not change.
                        while j < u.len() && u[j] == u[j - 1] {
                            j += 1;
                        }
                        if j >= u.len() {
                            break;
                        }
                        (t[j], u[j] - u[j - 1])
                    }
                };
                let te = ts + l;
                if te > ti {
                    break;
                }
                if te > tc {
                    self.propagate(p, &mut st, v, te - tc);
                    tc = te;
                }
                v += du;
                match self.input {
                    Input::Step { .. } => step_done = true,
                    Input::Zoh { .. } => j += 1,
                }
            }
            if ti > tc {
                self.propagate(p, &mut st, v, ti - tc);
                tc = ti;
            }
            let x = match self.kind {
                Kind::Fopdt => st[0],
                Kind::Sopdt | Kind::IntegratorLag => st[1],
                Kind::Ipdt | Kind::SecondOrder => st[0],
            };
            out[i] = y0 + gain * x;
        }
    }

    /// Exact propagation of the unit-gain state over `dt > 0` with the input `v` constant.
    fn propagate(&self, p: &[f64], st: &mut [f64; 2], v: f64, dt: f64) {
        match self.kind {
            Kind::Fopdt => {
                let e = (-dt / p[2]).exp();
                st[0] = v + (st[0] - v) * e;
            }
            Kind::Sopdt => {
                let (t1, t2) = (p[2], p[3]);
                let e1 = (-dt / t1).exp();
                let e2 = if t2 > 0.0 { (-dt / t2).exp() } else { 0.0 };
                let phi = sopdt_phi(dt, t1, t2);
                st[1] = e2 * st[1] + v * (1.0 - e2) + (st[0] - v) * phi;
                st[0] = v + (st[0] - v) * e1;
            }
            Kind::Ipdt => st[0] += v * dt,
            Kind::IntegratorLag => {
                let t1 = p[2];
                let one_minus_e = -(-dt / t1).exp_m1();
                st[1] += v * dt + (st[0] - v) * t1 * one_minus_e;
                st[0] = v + (st[0] - v) * (1.0 - one_minus_e);
            }
            Kind::SecondOrder => {
                // x'' + 2ζω x' + ω² x = ω² v; z = (x − v, x'), z(dt) = e^(A·dt) z with
                // e^(At) = e^(−σt)·(C·I + S·(A + σI)), σ = ζω, C, S = cos, sin/ωd (ζ < 1),
                // cosh, sinh/μ (ζ > 1) or 1, t (ζ = 1) — one formula for every damping.
                let (w, z) = (p[2], p[3]);
                let sigma = z * w;
                let (c, sn) = second_order_cs(sigma, w * w * (1.0 - z * z), dt);
                let (z0, z1) = (st[0] - v, st[1]);
                st[0] = v + (c + sigma * sn) * z0 + sn * z1;
                st[1] = -w * w * sn * z0 + (c - sigma * sn) * z1;
            }
        }
    }

    fn project(&self, p: &mut [f64]) {
        for ((v, lo), hi) in p.iter_mut().zip(&self.lower).zip(&self.upper) {
            *v = v.clamp(*lo, *hi);
        }
    }

    /// Sum of squared residuals at `p` (the residuals left in `out`).
    fn cost(&self, p: &[f64], sim: &mut [f64]) -> f64 {
        self.simulate(p, sim);
        let mut s = 0.0;
        for (yh, y) in sim.iter().zip(self.y) {
            let r = y - yh;
            s += r * r;
        }
        s
    }

    /// Gain and offset by linear least squares for fixed nonlinear parameters; returns the
    /// completed parameter vector and its cost.
    fn linear_start(&self, p: &mut [f64], sim: &mut [f64]) -> f64 {
        let last = self.kind.params() - 1;
        p[0] = 1.0;
        p[last] = 0.0;
        self.simulate(p, sim);
        let n = sim.len() as f64;
        let (mut sx, mut sy, mut sxx, mut sxy) = (0.0, 0.0, 0.0, 0.0);
        for (x, y) in sim.iter().zip(self.y) {
            sx += x;
            sy += y;
            sxx += x * x;
            sxy += x * y;
        }
        let det = n * sxx - sx * sx;
        if !(det.abs() > 1e-12 * n * sxx.max(1e-300)) {
            return f64::INFINITY;
        }
        let k = (n * sxy - sx * sy) / det;
        let c = (sy - k * sx) / n;
        if !(k.is_finite() && k != 0.0 && c.is_finite()) {
            return f64::INFINITY;
        }
        p[0] = k;
        p[last] = c;
        self.cost(p, sim)
    }

    /// The starting grid over the nonlinear parameters.
    fn grid_starts(&self, options: &FitOptions) -> Vec<Vec<f64>> {
        let span = self.span;
        let h_min = self
            .t
            .windows(2)
            .map(|w| w[1] - w[0])
            .fold(f64::INFINITY, f64::min);
        let dead: Vec<f64> = match options.initial_dead_time {
            Some(l) => vec![l],
            None => (0..12).map(|i| span * 0.6 * i as f64 / 11.0).collect(),
        };
        let taus: Vec<f64> = match options.initial_time_constant {
            Some(t) => vec![t],
            None => {
                let lo = (2.0 * h_min).min(span / 100.0).max(span * 1e-6);
                let hi = 2.0 * span;
                (0..16)
                    .map(|i| lo * (hi / lo).powf(i as f64 / 15.0))
                    .collect()
            }
        };
        let mut v = Vec::new();
        match self.kind {
            Kind::Ipdt => {
                for &l in &dead {
                    v.push(vec![1.0, l, 0.0]);
                }
            }
            Kind::Fopdt | Kind::IntegratorLag => {
                for &l in &dead {
                    for &tau in &taus {
                        v.push(vec![1.0, l, tau, 0.0]);
                    }
                }
            }
            Kind::Sopdt => {
                for &l in dead.iter().step_by(2) {
                    for &tau in taus.iter().step_by(2) {
                        for r in [0.1, 0.4, 1.0] {
                            v.push(vec![1.0, l, tau, r * tau, 0.0]);
                        }
                    }
                }
            }
            Kind::SecondOrder => {
                for &l in dead.iter().step_by(2) {
                    for &tau in taus.iter().step_by(2) {
                        for z in [0.2, 0.5, 1.0, 2.0] {
                            // Mean residence time of ωn²/(s² + 2ζωn s + ωn²) is 2ζ/ωn.
                            v.push(vec![1.0, l, 2.0 * z / tau, z, 0.0]);
                        }
                    }
                }
            }
        }
        v
    }

    /// Fits from the best of `extra` starts (complete vectors) and the grid.
    pub(crate) fn fit(
        &self,
        options: &FitOptions,
        extra: &[Vec<f64>],
    ) -> Result<(Vec<f64>, Quality)> {
        if options.max_iterations == 0 || options.max_iterations > MAX_ITERATIONS_LIMIT {
            return Err(Error::InvalidParameter {
                name: "max_iterations",
                value: options.max_iterations as f64,
                reason: "must lie in 1..=10000",
            });
        }
        for v in [options.initial_dead_time, options.initial_time_constant]
            .into_iter()
            .flatten()
        {
            if !(v.is_finite() && v >= 0.0) {
                return Err(Error::InvalidParameter {
                    name: "initial_dead_time / initial_time_constant",
                    value: v,
                    reason: "a starting time must be finite and >= 0",
                });
            }
        }
        let n = self.t.len();
        let mut sim = vec![0.0; n];
        let mut best: Option<(f64, Vec<f64>)> = None;
        let mut consider = |mut p: Vec<f64>, linear: bool, sim: &mut [f64]| {
            self.project(&mut p);
            let c = if linear {
                self.linear_start(&mut p, sim)
            } else {
                self.cost(&p, sim)
            };
            if c.is_finite() && best.as_ref().is_none_or(|(b, _)| c < *b) {
                best = Some((c, p));
            }
        };
        for p in extra {
            if p.len() == self.kind.params() && p.iter().all(|v| v.is_finite()) {
                consider(p.clone(), false, &mut sim);
                consider(p.clone(), true, &mut sim);
            }
        }
        for p in self.grid_starts(options) {
            consider(p, true, &mut sim);
        }
        let Some((_, start)) = best else {
            return Err(Error::NotConverged {
                what: self.kind.name(),
                iterations: 0,
            });
        };
        let (theta, iterations, jac) = self.levenberg_marquardt(start, options.max_iterations)?;
        self.quality(theta, iterations, jac)
    }

    /// Central-difference Jacobian `∂ŷ/∂θ` (N × p, column-major).
    fn jacobian(&self, p: &[f64], jac: &mut DMatrix<f64>, a: &mut [f64], b: &mut [f64]) {
        let np = p.len();
        let mut q = p.to_vec();
        for j in 0..np {
            let h = 1e-6 * p[j].abs().max(1e-3 * self.typical[j]).max(1e-300);
            let up = (p[j] + h).min(self.upper[j]);
            let dn = (p[j] - h).max(self.lower[j]);
            q[j] = up;
            self.simulate(&q, a);
            q[j] = dn;
            self.simulate(&q, b);
            q[j] = p[j];
            let d = up - dn;
            let mut col = jac.column_mut(j);
            for k in 0..a.len() {
                col[k] = (a[k] - b[k]) / d;
            }
        }
    }

    /// Levenberg–Marquardt (Madsen, Nielsen & Tingleff 2004, Alg. 3.16) with Marquardt's
    /// diagonal scaling and projection onto the bounds.
    fn levenberg_marquardt(
        &self,
        mut p: Vec<f64>,
        max_iterations: usize,
    ) -> Result<(Vec<f64>, usize, DMatrix<f64>)> {
        let n = self.t.len();
        let np = p.len();
        let mut sim = vec![0.0; n];
        let mut a_buf = vec![0.0; n];
        let mut b_buf = vec![0.0; n];
        let mut jac = DMatrix::<f64>::zeros(n, np);
        let mut cost = self.cost(&p, &mut sim);
        // A residual at rounding level: ‖y − ŷ‖ ≤ 1e-10·‖y − mean(y)‖ (fit % = 100 − 1e-8).
        let mean_y = self.y.iter().sum::<f64>() / n as f64;
        let negligible = 1e-20 * self.y.iter().map(|v| (v - mean_y).powi(2)).sum::<f64>();
        let mut resid: Vec<f64> = self.y.iter().zip(&sim).map(|(y, s)| y - s).collect();
        self.jacobian(&p, &mut jac, &mut a_buf, &mut b_buf);
        let mut a = jac.tr_mul(&jac);
        let mut g = jac.tr_mul(&DVector::from_column_slice(&resid));
        // Marquardt's scaling D = diag(JᵀJ) makes μ dimensionless; a column without effect
        // gets a floor so the damped matrix stays positive definite.
        let mut mu = 1e-3;
        let mut nu = 2.0;
        let mut trial = vec![0.0; np];
        for it in 1..=max_iterations {
            // (A + μ·diag(A)) δ = g
            let mut m = a.clone();
            let floor = 1e-12 * (0..np).map(|i| a[(i, i)]).fold(0.0f64, f64::max) + 1e-300;
            for i in 0..np {
                m[(i, i)] = a[(i, i)] + mu * a[(i, i)].max(floor);
            }
            let mut step = m.clone().cholesky().map(|c| c.solve(&g));
            // Active set: a parameter on a bound that the step pushes outward is held there
            // and the others re-solved (projecting the full step instead would leave them
            // at a step computed for a move that cannot happen).
            if let Some(delta) = &step {
                let held: Vec<usize> = (0..np)
                    .filter(|&i| {
                        (p[i] <= self.lower[i] && delta[i] < 0.0)
                            || (p[i] >= self.upper[i] && delta[i] > 0.0)
                    })
                    .collect();
                if !held.is_empty() {
                    let mut gr = g.clone();
                    for &i in &held {
                        for j in 0..np {
                            m[(i, j)] = 0.0;
                            m[(j, i)] = 0.0;
                        }
                        m[(i, i)] = 1.0;
                        gr[i] = 0.0;
                    }
                    step = m.cholesky().map(|c| c.solve(&gr));
                }
            }
            let Some(delta) = step else {
                mu *= nu;
                nu *= 2.0;
                if mu > 1e30 {
                    return Ok((p, it, jac));
                }
                continue;
            };
            for i in 0..np {
                trial[i] = p[i] + delta[i];
            }
            self.project(&mut trial);
            let d = DVector::from_iterator(np, (0..np).map(|i| trial[i] - p[i]));
            let pred = g.dot(&d) - 0.5 * d.dot(&(&a * &d));
            let new_cost = self.cost(&trial, &mut sim);
            let small_step =
                (0..np).all(|i| d[i].abs() <= 1e-8 * (p[i].abs() + 1e-6 * self.typical[i]));
            if new_cost.is_finite() && pred > 0.0 && new_cost < cost {
                // Gain ratio: actual over predicted decrease of ½‖r‖².
                let rho = 0.5 * (cost - new_cost) / pred;
                let rel = (cost - new_cost) / cost.max(1e-300);
                p.copy_from_slice(&trial);
                cost = new_cost;
                for (r, (y, s)) in resid.iter_mut().zip(self.y.iter().zip(&sim)) {
                    *r = y - s;
                }
                self.jacobian(&p, &mut jac, &mut a_buf, &mut b_buf);
                a = jac.tr_mul(&jac);
                g = jac.tr_mul(&DVector::from_column_slice(&resid));
                let f = 1.0 - (2.0 * rho - 1.0).powi(3);
                mu *= f.max(1.0 / 3.0);
                nu = 2.0;
                if small_step || rel < 1e-10 || cost <= negligible {
                    return Ok((p, it, jac));
                }
            } else {
                if small_step {
                    return Ok((p, it, jac));
                }
                mu *= nu;
                nu *= 2.0;
                if mu > 1e30 {
                    // No step lowers the cost: a minimum to working precision.
                    return Ok((p, it, jac));
                }
            }
        }
        Err(Error::NotConverged {
            what: self.kind.name(),
            iterations: max_iterations,
        })
    }

    fn quality(
        &self,
        p: Vec<f64>,
        iterations: usize,
        jac: DMatrix<f64>,
    ) -> Result<(Vec<f64>, Quality)> {
        let n = self.t.len();
        let np = p.len();
        let mut sim = vec![0.0; n];
        let ssr = self.cost(&p, &mut sim);
        let mean_y = self.y.iter().sum::<f64>() / n as f64;
        let sst: f64 = self.y.iter().map(|v| (v - mean_y) * (v - mean_y)).sum();
        let mean_r = self.y.iter().zip(&sim).map(|(y, s)| y - s).sum::<f64>() / n as f64;
        let fit_percent = if sst > 0.0 {
            100.0 * (1.0 - (ssr / sst).sqrt())
        } else {
            0.0
        };
        let sigma2 = ssr / (n - np) as f64;
        // cov = σ²·(JᵀJ)⁻¹ through the scaled matrix S·JᵀJ·S, S = diag(1/√(JᵀJ)ᵢᵢ).
        let a = jac.tr_mul(&jac);
        let s: Vec<f64> = (0..np)
            .map(|i| {
                let d = a[(i, i)];
                if d > 0.0 {
                    1.0 / d.sqrt()
                } else {
                    0.0
                }
            })
            .collect();
        let cov_diag = if s.iter().all(|&v| v > 0.0 && v.is_finite()) {
            let scaled = DMatrix::from_fn(np, np, |i, j| a[(i, j)] * s[i] * s[j]);
            scaled.cholesky().and_then(|c| {
                let inv = c.inverse();
                let d: Vec<f64> = (0..np)
                    .map(|i| sigma2 * inv[(i, i)] * s[i] * s[i])
                    .collect();
                // Reject a numerically singular problem (condition beyond ~1e14).
                let max_inv = (0..np).map(|i| inv[(i, i)]).fold(0.0f64, f64::max);
                (d.iter().all(|v| v.is_finite()) && max_inv < 1e14).then_some(d)
            })
        } else {
            None
        };
        let all_finite = p.iter().all(|v| v.is_finite())
            && fit_percent.is_finite()
            && ssr.is_finite()
            && mean_r.is_finite();
        if !all_finite || p[0] == 0.0 {
            return Err(Error::NotConverged {
                what: self.kind.name(),
                iterations,
            });
        }
        // The dead time may not reach the end of the record, and the output must respond.
        if p[1] >= 0.98 * self.span {
            return Err(Error::RecordTooShort {
                reason: "the fitted dead time reaches the end of the record: the output does not respond before it ends; record longer after the input change",
            });
        }
        // A response the noise cannot explain: a gain four standard errors from zero, or
        // (when the covariance is singular) a modelled output change of five residual RMS.
        let y0 = p[np - 1];
        let amplitude = sim.iter().fold(0.0f64, |m, v| m.max((v - y0).abs()));
        let rms = (ssr / n as f64).sqrt();
        let responds = match &cov_diag {
            Some(d) => p[0].abs() > 4.0 * d[0].sqrt(),
            None => amplitude > 5.0 * rms,
        };
        if !responds {
            return Err(Error::RecordTooShort {
                reason: "the output does not respond to the input above the noise: the record may be shorter than the dead time, or the input change too small",
            });
        }
        Ok((
            p,
            Quality {
                cov_diag,
                fit_percent,
                rms: (ssr / n as f64).sqrt(),
                mean: mean_r,
                samples: n,
                iterations,
            },
        ))
    }
}

/// Smallest and largest damping ratio a second-order fit may reach.
const MIN_DAMPING: f64 = 0.01;
const MAX_DAMPING: f64 = 100.0;

/// `(e^(−σt)·C(t), e^(−σt)·S(t))` for `q = ωn²(1 − ζ²)`: `C, S = cos(√q t), sin(√q t)/√q`
/// (q > 0), `cosh(μt), sinh(μt)/μ` with `μ = √−q` (q < 0), `1, t` (q = 0); without overflow
/// or cancellation.
fn second_order_cs(sigma: f64, q: f64, t: f64) -> (f64, f64) {
    if q > 0.0 {
        let w = q.sqrt();
        let e = (-sigma * t).exp();
        (e * (w * t).cos(), e * (w * t).sin() / w)
    } else {
        let mu = (-q).sqrt();
        let x = mu * t;
        if x < 0.5 {
            let e = (-sigma * t).exp();
            let sinhc = if x == 0.0 { 1.0 } else { x.sinh() / x };
            (e * x.cosh(), e * t * sinhc)
        } else {
            let a = ((mu - sigma) * t).exp();
            let b = (-(mu + sigma) * t).exp();
            (0.5 * (a + b), 0.5 * (a - b) / mu)
        }
    }
}

/// `(τ1/(τ1 − τ2))·(e^(−dt/τ1) − e^(−dt/τ2))`, stable at `τ1 = τ2` and as `τ2 → 0`.
fn sopdt_phi(dt: f64, t1: f64, t2: f64) -> f64 {
    if !(t2 > 0.0) {
        return (-dt / t1).exp();
    }
    let a = dt / t2 - dt / t1;
    if a.abs() < 1.0 {
        let ratio = if a == 0.0 { 1.0 } else { a.exp_m1() / a };
        (dt / t2) * (-dt / t2).exp() * ratio
    } else {
        (t1 / (t1 - t2)) * ((-dt / t1).exp() - (-dt / t2).exp())
    }
}

/// Fits from a step test (used by [`StepTest`](crate::tuning::StepTest)'s fit methods).
pub(crate) fn fit_step(
    t: &[f64],
    y: &[f64],
    step_time: f64,
    step_size: f64,
    kind: Kind,
    options: &FitOptions,
    starts: &[Vec<f64>],
) -> Result<(Vec<f64>, Quality)> {
    let p = Problem::new(
        t,
        y,
        Input::Step {
            time: step_time,
            size: step_size,
        },
        kind,
        step_time,
    )?;
    p.fit(options, starts)
}

pub(crate) fn fopdt_from(th: &[f64], q: &Quality) -> ModelFit<FopdtParameters> {
    fopdt_fit(th, q)
}
pub(crate) fn sopdt_from(th: &[f64], q: &Quality) -> ModelFit<SopdtParameters> {
    sopdt_fit(th, q)
}
pub(crate) fn ipdt_from(th: &[f64], q: &Quality) -> ModelFit<IpdtParameters> {
    ipdt_fit(th, q)
}
pub(crate) fn integrator_lag_from(th: &[f64], q: &Quality) -> ModelFit<IntegratorLagParameters> {
    integrator_lag_fit(th, q)
}
pub(crate) fn sopdt_starts_from(f: &ModelFit<FopdtParameters>) -> Vec<Vec<f64>> {
    sopdt_starts(f)
}
pub(crate) fn second_order_from(th: &[f64], q: &Quality) -> ModelFit<SecondOrderParameters> {
    second_order_fit(th, q)
}
pub(crate) fn second_order_starts_from(f: &ModelFit<FopdtParameters>) -> Vec<Vec<f64>> {
    second_order_starts(f)
}

fn second_order_fit(th: &[f64], q: &Quality) -> ModelFit<SecondOrderParameters> {
    let m = |p: &[f64]| SecondOrderParameters {
        gain: p[0],
        dead_time: p[1],
        natural_frequency: p[2],
        damping_ratio: p[3],
    };
    finish_fit(m(th), th[4], q, m, 4)
}

/// Second-order starts around an FOPDT fit: the residence time `L + 2ζ/ωn` kept.
fn second_order_starts(f: &ModelFit<FopdtParameters>) -> Vec<Vec<f64>> {
    let (k, l, t) = (f.model.gain, f.model.dead_time, f.model.time_constant);
    let tar = l + t;
    let mut v = Vec::new();
    for z in [0.15, 0.3, 0.5, 0.7, 0.9, 1.2, 2.0, 4.0] {
        for q in [0.0, 0.15, 0.3, 0.5, 0.7] {
            v.push(vec![
                k,
                q * tar,
                2.0 * z / ((1.0 - q) * tar),
                z,
                f.output_offset,
            ]);
        }
    }
    v
}

/// A second-order-plus-dead-time model in damping form,
/// `K·ωn²·e^(−L·s)/(s² + 2ζ·ωn·s + ωn²)`: under- (`ζ < 1`), critically or over-damped.
///
/// # Examples
/// ```
/// use kendali::tuning::SecondOrderParameters;
/// let m = SecondOrderParameters { gain: 2.0, dead_time: 0.1, natural_frequency: 1.0, damping_ratio: 1.25 };
/// let s = m.to_sopdt().unwrap(); // two real poles: τ = 1/(ωn·(ζ ∓ √(ζ² − 1))) = 2, 0.5
/// assert!((s.time_constant - 2.0).abs() < 1e-12 && (s.second_time_constant - 0.5).abs() < 1e-12);
/// assert!((m.to_model()?.dc_gain() - 2.0).abs() < 1e-12);
/// # Ok::<(), kendali::Error>(())
/// ```
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct SecondOrderParameters {
    /// Static gain `K`.
    pub gain: f64,
    /// Dead time `L`, seconds.
    pub dead_time: f64,
    /// Natural frequency `ωn`, rad/s.
    pub natural_frequency: f64,
    /// Damping ratio `ζ` (dimensionless).
    pub damping_ratio: f64,
}

impl SecondOrderParameters {
    /// The model as a [`DelayedTransferFunction`](crate::delay::DelayedTransferFunction).
    ///
    /// # Errors
    /// [`Error::InvalidParameter`] for a zero or non-finite gain, `L < 0`, `ωn ≤ 0` or
    /// `ζ ≤ 0`.
    ///
    /// # Examples
    /// ```
    /// use kendali::tuning::SecondOrderParameters;
    /// let m = SecondOrderParameters { gain: 1.0, dead_time: 0.0, natural_frequency: 2.0, damping_ratio: 0.5 };
    /// assert!((m.to_model()?.freq_response(2.0).norm() - 1.0).abs() < 1e-12); // 1/(2ζ) at ωn
    /// # Ok::<(), kendali::Error>(())
    /// ```
    pub fn to_model(&self) -> Result<crate::delay::DelayedTransferFunction> {
        check_model(self.gain, self.dead_time, &[])?;
        for (name, v) in [
            ("natural_frequency", self.natural_frequency),
            ("damping_ratio", self.damping_ratio),
        ] {
            if !(v.is_finite() && v > 0.0) {
                return Err(Error::InvalidParameter {
                    name,
                    value: v,
                    reason: "must be finite and > 0",
                });
            }
        }
        let (w, z) = (self.natural_frequency, self.damping_ratio);
        let tf = crate::TransferFunction::new(&[self.gain * w * w], &[1.0, 2.0 * z * w, w * w])?;
        crate::delay::DelayedTransferFunction::new(tf, self.dead_time)
    }

    /// The same model with two real time constants, `τ1,2 = 1/(ωn·(ζ ∓ √(ζ² − 1)))`, for
    /// [`simc_pid`](crate::tuning::simc_pid); `None` when `ζ < 1` (complex poles).
    ///
    /// # Examples
    /// ```
    /// use kendali::tuning::SecondOrderParameters;
    /// let m = SecondOrderParameters { gain: 1.0, dead_time: 0.0, natural_frequency: 1.0, damping_ratio: 0.7 };
    /// assert!(m.to_sopdt().is_none());
    /// ```
    #[must_use]
    pub fn to_sopdt(&self) -> Option<SopdtParameters> {
        let (w, z) = (self.natural_frequency, self.damping_ratio);
        if !(z >= 1.0 && w > 0.0) {
            return None;
        }
        let r = (z * z - 1.0).sqrt();
        // τ1 = (ζ + r)/ωn (the product of the roots is 1/ωn²), stable for large ζ.
        let tau1 = (z + r) / w;
        let tau2 = 1.0 / (w * w * tau1);
        Some(SopdtParameters {
            gain: self.gain,
            dead_time: self.dead_time,
            time_constant: tau1,
            second_time_constant: tau2,
        })
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn phi_is_continuous_across_its_branches() {
        let cases: [(f64, f64); 5] = [
            (2.0, 2.0),
            (2.0, 1.999_999),
            (2.0, 1e-9),
            (2.0, 0.0),
            (1.0, 3.0),
        ];
        for &(t1, t2) in &cases {
            let dt = 0.1;
            let exact: f64 = if t2 == 0.0 {
                (-dt / t1).exp()
            } else if (t1 - t2).abs() < 1e-12 {
                dt / t1 * (-dt / t1).exp()
            } else {
                (t1 / (t1 - t2)) * ((-dt / t1).exp() - (-dt / t2).exp())
            };
            let got = sopdt_phi(dt, t1, t2);
            assert!((got - exact).abs() < 1e-8, "{t1} {t2}: {got} vs {exact}");
        }
    }
}
