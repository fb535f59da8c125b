//! Step-response metrics ([`StepInfo`]) and integral error criteria (IAE, ISE, ITAE, ITSE).
//!
//! # Conventions
//! All metrics are computed on the normalised response r(t) = (y(t) − y₀)/(y_f − y₀), where y₀
//! is the initial value (default: the first sample) and y_f the final value (default: the dc
//! gain for a system, the last sample for data). Times are measured from the first sample.
//! Crossing times are **interpolated linearly between samples**, which removes most of the grid
//! dependence; peak values are sample values.
//!
//! | field | definition | compared with MATLAB `stepinfo` / python-control `step_info` |
//! |---|---|---|
//! | `rise_time` | first crossing of r = 0.9 minus first crossing of r = 0.1 (band configurable) | same definition; both take sample times, not interpolated crossings |
//! | `rise_time_0_100` | first crossing of r = 1 (Ogata's underdamped rise time) | not in either |
//! | `delay_time` | first crossing of r = 0.5 (Ogata's t_d) | not in either |
//! | `settling_time` | time after which \|y − y_f\| ≤ 2 % of \|y_f − y₀\| for good; the crossing is interpolated | MATLAB: same; python-control: the first sample after the last one outside the band, band relative to \|y_f\| |
//! | `overshoot` | 100·(max excursion beyond y_f)/\|y_f − y₀\|, % | same (python-control with y₀ = 0) |
//! | `undershoot` | 100·(max excursion below y₀ against the step)/\|y_f − y₀\|, % | same (python-control with y₀ = 0) |
//! | `peak`, `peak_time` | max \|y\| and its first time | same |
//! | `settling_min`, `settling_max` | min and max of y once r has reached the upper rise level | same |
//!
//! The textbook metrics of Ogata (*Modern Control Engineering*, §5-3) are t_d = `delay_time`,
//! t_r = `rise_time_0_100` (underdamped) or `rise_time` (overdamped), t_p = `peak_time`,
//! M_p = `overshoot`, t_s = `settling_time` (2 % or, with `settling_band: 0.05`, 5 %).
//!
//! ```
//! use kendali::{StepInfo, StepInfoOptions, TransferFunction};
//! // The DC motor of study 4 (speed output)
//! let g = TransferFunction::new(&[0.01], &[0.005, 0.06, 0.1001])?;
//! let info = StepInfo::from_transfer_function(&g, StepInfoOptions::default())?;
//! assert!((info.delay_time - 0.4551).abs() < 1e-3);
//! assert!((info.rise_time - 1.1353).abs() < 1e-3);
//! assert!((info.settling_time.unwrap() - 2.0652).abs() < 1e-3);
//! assert!((info.steady_state - 0.0999).abs() < 1e-4);
//! # Ok::<(), kendali::Error>(())
//! ```

use crate::{Error, Result, StateSpace, TimeResponse, TransferFunction};

/// Options for [`StepInfo`].
#[derive(Clone, Copy, Debug, PartialEq)]
#[cfg_attr(feature = "serde", derive(serde::Serialize, serde::Deserialize))]
pub struct StepInfoOptions {
    /// Lower and upper rise-time levels as fractions of the step (default (0.1, 0.9)).
    pub rise_band: (f64, f64),
    /// Settling band as a fraction of the step (default 0.02, i.e. ±2 %).
    pub settling_band: f64,
    /// The final value; `None` = the dc gain (systems) or the last sample (data).
    pub y_final: Option<f64>,
    /// The initial value; `None` = the first sample.
    pub y_initial: Option<f64>,
    /// The set-point, for [`StepInfo::steady_state_error`]; `None` leaves it out.
    pub setpoint: Option<f64>,
}

impl Default for StepInfoOptions {
    fn default() -> Self {
        Self {
            rise_band: (0.1, 0.9),
            settling_band: 0.02,
            y_final: None,
            y_initial: None,
            setpoint: None,
        }
    }
}

/// Step-response metrics; see the [module documentation](self) for each definition.
///
/// Times are in the units of the time vector (seconds), measured from its first sample;
/// overshoot and undershoot are percentages of the step size |y_f − y₀|.
#[derive(Clone, Copy, Debug, PartialEq)]
#[cfg_attr(feature = "serde", derive(serde::Serialize, serde::Deserialize))]
#[non_exhaustive]
pub struct StepInfo {
    /// Rise time between the two levels of `rise_band` (default 10 %→90 %).
    pub rise_time: f64,
    /// Time of the first crossing of the final value (0 %→100 % rise time); `None` if the
    /// response never reaches it (overdamped).
    pub rise_time_0_100: Option<f64>,
    /// Time of the first crossing of 50 % of the step (delay time t_d).
    pub delay_time: f64,
    /// Settling time into the band `settling_band` for good; `None` when the record ends
    /// outside the band (the response did not settle on it: MATLAB's `stepinfo` reports NaN,
    /// python-control the last sample time). The other metrics are still reported.
    pub settling_time: Option<f64>,
    /// Minimum of y once the response has risen (reached the upper rise level).
    pub settling_min: f64,
    /// Maximum of y once the response has risen.
    pub settling_max: f64,
    /// Overshoot beyond the final value, % of the step.
    pub overshoot: f64,
    /// Undershoot against the step direction below the initial value, % of the step.
    pub undershoot: f64,
    /// Peak absolute value of y.
    pub peak: f64,
    /// Time of the peak.
    pub peak_time: f64,
    /// The final (steady-state) value y_f used.
    pub steady_state: f64,
    /// The initial value y₀ used.
    pub initial_value: f64,
    /// Set-point minus final value, if a set-point was given (absolute; multiply by
    /// 100/setpoint for %).
    pub steady_state_error: Option<f64>,
}

/// The checks every step-metrics entry point makes: equal lengths, at least `min_len`
/// samples, finite and strictly increasing times, finite samples, valid bands.
fn check_record(
    t: &[f64],
    y: &[f64],
    opts: &StepInfoOptions,
    min_len: usize,
    what: &'static str,
) -> Result<()> {
    if t.len() != y.len() {
        return Err(Error::DimensionMismatch {
            what: "t and y",
            expected: (t.len(), 1),
            found: (y.len(), 1),
        });
    }
    if t.is_empty() {
        return Err(Error::EmptyInput { what });
    }
    if t.len() < min_len {
        // not empty, too short: a different fix (record longer), a different error
        return Err(Error::RecordTooShort { reason: what });
    }
    crate::error::check_finite("time vector", t)?;
    crate::error::check_finite("response", y)?;
    crate::error::check_increasing(t)?;
    let (lo, hi) = opts.rise_band;
    if !(0.0 < lo && lo < hi && hi < 1.0) {
        return Err(Error::InvalidParameter {
            name: "rise_band",
            value: lo,
            reason: "need 0 < lower < upper < 1",
        });
    }
    let band = opts.settling_band;
    if !(band > 0.0 && band < 1.0) {
        return Err(Error::InvalidParameter {
            name: "settling_band",
            value: band,
            reason: "need 0 < band < 1",
        });
    }
    Ok(())
}

/// Linear interpolation of the time where `r` first reaches `level` (r rising).
pub(crate) fn first_crossing(t: &[f64], r: &[f64], level: f64) -> Option<f64> {
    let k = r.iter().position(|&v| v >= level)?;
    if k == 0 {
        return Some(t[0]);
    }
    let (r0, r1) = (r[k - 1], r[k]);
    let f = if r1 != r0 {
        (level - r0) / (r1 - r0)
    } else {
        1.0
    };
    // A sample whose normalised value overflowed (r0 = −∞ for a dip of 1e300 against a
    // step of 1e-300) makes the fraction NaN: the crossing is then at the later sample.
    let f = if f.is_finite() {
        f.clamp(0.0, 1.0)
    } else {
        1.0
    };
    Some(t[k - 1] + f * (t[k] - t[k - 1]))
}

impl StepInfo {
    /// Metrics of a sampled step response `y` at times `t` (simulated or measured).
    ///
    /// With no `y_final` given, the last sample is used, and the last 10 % of the record must
    /// stay within a quarter of the settling band of it (otherwise the response is still
    /// moving and the numbers would mean nothing).
    ///
    /// # Errors
    /// [`Error::DimensionMismatch`] if `t` and `y` differ in length; [`Error::EmptyInput`] for
    /// no samples, [`Error::RecordTooShort`] for one; [`Error::NonFinite`]; [`Error::NonIncreasingTime`]; [`Error::InvalidParameter`] for bands
    /// outside (0, 1) or a zero step (y_f = y₀); [`Error::NoSteadyState`] when no `y_final`
    /// is given and the record is still moving at its end. A record that ends outside the
    /// settling band of a given `y_final` is not an error: `settling_time` is `None`.
    ///
    /// # Examples
    /// ```
    /// use kendali::{StepInfo, StepInfoOptions};
    /// let t: Vec<f64> = (0..=1000).map(|k| k as f64 * 0.01).collect();
    /// let y: Vec<f64> = t.iter().map(|&t| 1.0 - (-t).exp()).collect();
    /// let opts = StepInfoOptions { y_final: Some(1.0), ..Default::default() };
    /// let info = StepInfo::from_samples(&t, &y, opts)?;
    /// assert!((info.rise_time - 9f64.ln()).abs() < 1e-4);      // ln 0.9/0.1
    /// assert!((info.settling_time.unwrap() - 50f64.ln()).abs() < 1e-4); // e^-t = 0.02
    /// assert_eq!(info.overshoot, 0.0);
    /// # Ok::<(), kendali::Error>(())
    /// ```
    pub fn from_samples(t: &[f64], y: &[f64], opts: StepInfoOptions) -> Result<StepInfo> {
        check_record(t, y, &opts, 2, "step response (needs at least 2 samples)")?;
        let (lo, hi) = opts.rise_band;
        let band = opts.settling_band;
        let n = y.len();
        let y0 = opts.y_initial.unwrap_or(y[0]);
        let yf = match opts.y_final {
            Some(v) => v,
            None => {
                let last = y[n - 1];
                let tail = (n / 10).max(2).min(n);
                let step = (last - y0).abs();
                if y[n - tail..]
                    .iter()
                    .any(|&v| (v - last).abs() > 0.25 * band * step)
                {
                    return Err(Error::NoSteadyState {
                        reason: if tail_is_noise(&t[n - tail..], &y[n - tail..]) {
                            "the last 10 % of the record fluctuates by its measurement noise, it is not moving: for measured data use StepInfo::from_noisy_samples, or pass y_final"
                        } else {
                            "the response is still moving over the last 10 % of the record: lengthen it or pass y_final"
                        },
                    });
                }
                last
            }
        };
        crate::error::check_finite("final/initial value", &[yf, y0])?;
        let delta = yf - y0;
        if delta == 0.0 {
            return Err(Error::InvalidParameter {
                name: "y_final - y_initial",
                value: 0.0,
                reason: "the response shows no step: the final value equals the initial value",
            });
        }
        let r: Vec<f64> = y.iter().map(|&v| (v - y0) / delta).collect();
        let t0 = t[0];
        let rel = |x: Option<f64>| x.map(|v| v - t0);
        let never = Error::NoSteadyState {
            reason: "the response never reaches the rise/delay levels on this record",
        };
        let t_lo = first_crossing(t, &r, lo).ok_or(never.clone())?;
        let t_hi = first_crossing(t, &r, hi).ok_or(never.clone())?;
        let t_50 = first_crossing(t, &r, 0.5).ok_or(never)?;
        let t_100 = rel(first_crossing(t, &r, 1.0));

        // Settling: last sample outside the band, interpolated to the band edge.
        let err: Vec<f64> = r.iter().map(|v| (v - 1.0).abs()).collect();
        let settling_time = match err.iter().rposition(|&e| e > band) {
            None => Some(0.0),
            Some(k) if k == n - 1 => None,
            Some(k) => {
                let (e0, e1) = (err[k], err[k + 1]);
                let f = if e0 != e1 {
                    (e0 - band) / (e0 - e1)
                } else {
                    1.0
                };
                let f = if f.is_finite() {
                    f.clamp(0.0, 1.0)
                } else {
                    1.0
                };
                Some(t[k] + f * (t[k + 1] - t[k]) - t0)
            }
        };

        let k_hi = r.iter().position(|&v| v >= hi).unwrap_or(n - 1);
        let (settling_min, settling_max) = y[k_hi..]
            .iter()
            .fold((f64::INFINITY, f64::NEG_INFINITY), |(a, b), &v| {
                (a.min(v), b.max(v))
            });
        let rmax = r.iter().copied().fold(f64::NEG_INFINITY, f64::max);
        let rmin = r.iter().copied().fold(f64::INFINITY, f64::min);
        let (kp, peak) = y
            .iter()
            .enumerate()
            .fold((0, f64::NEG_INFINITY), |(ki, m), (i, &v)| {
                if v.abs() > m {
                    (i, v.abs())
                } else {
                    (ki, m)
                }
            });
        Ok(StepInfo {
            rise_time: t_hi - t_lo,
            rise_time_0_100: t_100,
            delay_time: t_50 - t0,
            settling_time,
            settling_min,
            settling_max,
            // `+ 0.0` turns a −0 (from max(−0, 0)) into +0: never print "-0"
            overshoot: 100.0 * (rmax - 1.0).max(0.0) + 0.0,
            undershoot: 100.0 * (-rmin).max(0.0) + 0.0,
            peak,
            peak_time: t[kp] - t0,
            steady_state: yf,
            initial_value: y0,
            steady_state_error: opts.setpoint.map(|s| s - yf),
        })
    }

    /// Metrics of output `output` of a computed response.
    ///
    /// # Errors
    /// As [`StepInfo::from_samples`]; [`Error::IndexOutOfRange`] for a bad output index.
    pub fn from_response(
        resp: &TimeResponse,
        output: usize,
        opts: StepInfoOptions,
    ) -> Result<StepInfo> {
        if output >= resp.y().nrows() {
            return Err(Error::IndexOutOfRange {
                what: "output",
                index: output,
                len: resp.y().nrows(),
            });
        }
        StepInfo::from_samples(resp.t(), &resp.output(output), opts)
    }

    /// Metrics of a system's unit-step response, with the final value from its dc gain and a
    /// grid over the horizon of [`default_time_grid`](crate::response::default_time_grid) with at
    /// least 5 001 samples (continuous time), lengthened until the response has settled.
    ///
    /// # Errors
    /// [`Error::NoSteadyState`] for an unstable or integrating system (no final value), plus
    /// those of [`StepInfo::from_samples`] and [`Error::Improper`].
    pub fn from_transfer_function(
        tf: &TransferFunction,
        opts: StepInfoOptions,
    ) -> Result<StepInfo> {
        StepInfo::from_state_space(&tf.to_state_space()?, 0, 0, opts)
    }

    /// Metrics of the step response from `input` to `output` of a state-space model; see
    /// [`StepInfo::from_transfer_function`].
    ///
    /// # Errors
    /// As [`StepInfo::from_transfer_function`], plus [`Error::IndexOutOfRange`].
    pub fn from_state_space(
        ss: &StateSpace,
        output: usize,
        input: usize,
        opts: StepInfoOptions,
    ) -> Result<StepInfo> {
        ss.check_io(output, input)?;
        require_steady_state(ss)?;
        let yf = opts.y_final.unwrap_or(ss.dc_gain()[(output, input)]);
        let opts = StepInfoOptions {
            y_final: Some(yf),
            y_initial: Some(opts.y_initial.unwrap_or(0.0)),
            ..opts
        };
        let mut t = crate::response::default_time_grid(ss)?;
        if ss.sample_time().is_none() && t.len() < METRIC_SAMPLES {
            t = crate::response::linspace(0.0, t[t.len() - 1], METRIC_SAMPLES)?;
        }
        let mut attempt = 0;
        let (t, y, info) = loop {
            let resp = ss.step_response(input, &t)?;
            let y = resp.output(output);
            let info = StepInfo::from_samples(&t, &y, opts)?;
            attempt += 1;
            if info.settling_time.is_some() || attempt == 7 {
                break (t, y, info);
            }
            // not settled on this horizon: double it (same spacing, at most 200 001 samples)
            let tf = t[t.len() - 1] * 2.0;
            let dt = t[1] - t[0];
            let n = ((tf / dt) as usize + 1).min(200_001);
            t = match ss.sample_time() {
                Some(ts) => (0..n).map(|k| k as f64 * ts).collect(),
                None => crate::response::linspace(0.0, tf, n)?,
            };
        };
        if ss.sample_time().is_some() {
            return Ok(info);
        }
        refine_early_events(ss, output, input, opts, t, y, info)
    }
}

/// Re-resolves metrics whose events fall in the first samples of a continuous grid.
///
/// The default horizon follows the slowest pole, so a fast response with a nearly cancelled
/// slow pole (python-control's regression case (1.067e5 s + 5.791e4)/(10.67 s² + 1.067e5 s +
/// 5.791e4)) rises inside the first sample. While the earliest positive event time (delay,
/// rise, settling, or peak with overshoot) is shorter than 50 samples, the first 50 samples
/// are replaced by a 5 001-sample grid over the same span (100× finer, the response is exact
/// at any t), at most 8 times (10¹⁶×).
fn refine_early_events(
    ss: &StateSpace,
    output: usize,
    input: usize,
    opts: StepInfoOptions,
    mut t: Vec<f64>,
    mut y: Vec<f64>,
    mut info: StepInfo,
) -> Result<StepInfo> {
    let mut dt = t[1] - t[0];
    for _ in 0..8 {
        let peak = if info.overshoot > 0.0 {
            info.peak_time
        } else {
            f64::INFINITY
        };
        let earliest = [
            info.delay_time,
            info.rise_time,
            info.settling_time.unwrap_or(f64::INFINITY),
            peak,
        ]
        .into_iter()
        .filter(|&v| v > 0.0)
        .fold(f64::INFINITY, f64::min);
        if earliest.is_nan() || earliest >= 50.0 * dt {
            break;
        }
        let span = 50.0 * dt;
        let fine = crate::response::linspace(0.0, span, METRIC_SAMPLES)?;
        let yf = ss.step_response(input, &fine)?.output(output);
        let keep = t.iter().position(|&v| v > span).unwrap_or(t.len());
        let mut t2 = fine;
        let mut y2 = yf;
        t2.extend_from_slice(&t[keep..]);
        y2.extend_from_slice(&y[keep..]);
        t = t2;
        y = y2;
        dt = span / (METRIC_SAMPLES - 1) as f64;
        info = StepInfo::from_samples(&t, &y, opts)?;
    }
    Ok(info)
}

/// Whether a tail that fails the "settled" check is noise rather than motion: its
/// least-squares trend is within five standard errors (from the second-difference noise
/// estimate, see [`StepInfo::from_noisy_samples`]) and the noise is visible at all.
fn tail_is_noise(t: &[f64], y: &[f64]) -> bool {
    if t.len() < 5 {
        return false;
    }
    let sigma = crate::tuning::identification::second_difference_noise(y);
    let (slope, resid, stt) = crate::tuning::identification::line_fit(t, y);
    let d = t[t.len() - 1] - t[0];
    sigma > 0.0
        && resid > 0.5 * sigma
        && (slope * d).abs() <= 5.0 * sigma.max(resid) * d / stt.sqrt()
}

/// The most samples [`StepInfo::from_noisy_samples`] averages over on each side.
const MAX_SMOOTHING_HALF_WIDTH: usize = 500;

impl StepInfo {
    /// Metrics of a **measured** (noisy) step response: the noise standard deviation `σ` is
    /// estimated from the median absolute second difference (`σ ≈ 1.4826·median|Δ²y|/√6`),
    /// the record is smoothed by a centred moving average of half-width `w` — the smallest
    /// for which the averaged noise `σ/√(2w + 1)` is at most a tenth of the settling band
    /// (`w ≤ n/50` and `≤ 500`; shrinking windows at the ends) — and the metrics of
    /// [`StepInfo::from_samples`] are taken of the smoothed record. Unless given, `y_final`
    /// is the mean of the last 10 % of the raw samples, accepted when their least-squares
    /// trend is within five standard errors of the noise (or below a quarter of the band):
    /// a settling decision against the noise level, not against single noisy samples.
    ///
    /// The smoothing blurs features shorter than about `2w` samples (a rise time or peak
    /// that fast is flattened): sample fast enough that `2w` samples are short against the
    /// rise time. On noise-free data `w = 0` and the result equals
    /// [`StepInfo::from_samples`] with `y_final` the mean of the last 10 %.
    ///
    /// `y_initial` defaults to the first sample, as in [`StepInfo::from_samples`]; for a
    /// measured record pass the mean of the pre-step baseline (e.g.
    /// [`StepTest::initial_value`](crate::tuning::StepTest::initial_value) after
    /// [`with_step_time`](crate::tuning::StepTest::with_step_time)).
    ///
    /// # Errors
    /// As [`StepInfo::from_samples`]; [`Error::NoSteadyState`] when the last 10 % trends by
    /// more than the noise explains.
    ///
    /// # Examples
    /// ```
    /// use kendali::{StepInfo, StepInfoOptions};
    /// let t: Vec<f64> = (0..=2000).map(|k| k as f64 * 0.005).collect();
    /// // 1 − e^(−t) plus 0.5 % white Gaussian noise.
    /// let mut noise = kendali::simulate::Pcg32::new(7);
    /// let y: Vec<f64> = t.iter().map(|&t| 1.0 - (-t).exp() + 0.005 * noise.next_gaussian()).collect();
    /// let opts = StepInfoOptions { y_initial: Some(0.0), ..Default::default() };
    /// assert!(StepInfo::from_samples(&t, &y, opts).is_err()); // the noisy tail
    /// let info = StepInfo::from_noisy_samples(&t, &y, opts)?;
    /// assert!((info.rise_time - 9f64.ln()).abs() < 0.05, "{info:?}");
    /// assert!((info.settling_time.unwrap() - 50f64.ln()).abs() < 0.3, "{info:?}");
    /// # Ok::<(), kendali::Error>(())
    /// ```
    pub fn from_noisy_samples(t: &[f64], y: &[f64], opts: StepInfoOptions) -> Result<StepInfo> {
        check_record(
            t,
            y,
            &opts,
            10,
            "noisy step response (needs at least 10 samples)",
        )?;
        let band = opts.settling_band;
        let n = y.len();
        let tail = (n / 10).max(5);
        let (tt, yt) = (&t[n - tail..], &y[n - tail..]);
        let sigma = crate::tuning::identification::second_difference_noise(y);
        let y0_raw = opts.y_initial.unwrap_or(y[0]);
        let yf = match opts.y_final {
            Some(v) => v,
            None => {
                let mean = yt.iter().sum::<f64>() / tail as f64;
                let (slope, resid, stt) = crate::tuning::identification::line_fit(tt, yt);
                let d = tt[tail - 1] - tt[0];
                let drift = (slope * d).abs();
                let se = sigma.max(resid) * d / stt.sqrt();
                if drift > 5.0 * se && drift > 0.25 * band * (mean - y0_raw).abs() {
                    return Err(Error::NoSteadyState {
                        reason: "the response is still moving over the last 10 % of the record (its trend exceeds what the noise explains): lengthen it or pass y_final",
                    });
                }
                mean
            }
        };
        let step = (yf - y0_raw).abs();
        let target = 0.1 * band * step;
        let cap = (n / 50).min(MAX_SMOOTHING_HALF_WIDTH);
        let w = if sigma > 0.0 && target > 0.0 {
            let need = ((sigma / target).powi(2) - 1.0) / 2.0;
            (need.max(0.0).ceil() as usize).min(cap)
        } else {
            0
        };
        let smooth = moving_average(y, w);
        let opts = StepInfoOptions {
            y_final: Some(yf),
            y_initial: Some(opts.y_initial.unwrap_or(smooth[0])),
            ..opts
        };
        StepInfo::from_samples(t, &smooth, opts)
    }
}

/// Centred moving average of half-width `w`, windows shrinking symmetrically at the ends
/// (so the first and last samples stay unsmoothed and no end is shifted).
fn moving_average(y: &[f64], w: usize) -> Vec<f64> {
    if w == 0 {
        return y.to_vec();
    }
    let n = y.len();
    let mut prefix = Vec::with_capacity(n + 1);
    prefix.push(0.0);
    for v in y {
        let last = prefix[prefix.len() - 1];
        prefix.push(last + v);
    }
    (0..n)
        .map(|k| {
            let h = w.min(k).min(n - 1 - k);
            (prefix[k + h + 1] - prefix[k - h]) / (2 * h + 1) as f64
        })
        .collect()
}

/// Samples used for metrics of a continuous system: interpolated crossings are then accurate
/// to about 1e-6 of the horizon.
const METRIC_SAMPLES: usize = 5001;

/// Errors unless the model is strictly stable (a final value exists).
pub(crate) fn require_steady_state(ss: &StateSpace) -> Result<()> {
    let poles = ss.poles()?;
    let (integrator, unstable) = match ss.sample_time() {
        None => (
            poles.iter().any(|p| p.norm() <= 1e-12),
            poles.iter().any(|p| p.re >= 0.0),
        ),
        Some(_) => (
            poles.iter().any(|p| (p - 1.0).norm() <= 1e-12),
            poles.iter().any(|p| p.norm() >= 1.0),
        ),
    };
    if integrator {
        Err(Error::NoSteadyState {
            reason: "the system integrates (a pole at s = 0 or z = 1): its step response grows without bound; close a loop or use a ramp model",
        })
    } else if unstable {
        Err(Error::NoSteadyState {
            reason: "the system is unstable (a pole with Re s >= 0 or |z| >= 1): stabilise it before asking for step metrics",
        })
    } else {
        Ok(())
    }
}

/// Integral error criteria of an error signal e(t), by the trapezoidal rule.
///
/// IAE = ∫|e| dt, ISE = ∫e² dt, ITAE = ∫t·|e| dt, ITSE = ∫t·e² dt, with t measured from the
/// first sample. The grid may be non-uniform.
#[derive(Clone, Copy, Debug, PartialEq)]
#[cfg_attr(feature = "serde", derive(serde::Serialize, serde::Deserialize))]
#[non_exhaustive]
pub struct IntegralCriteria {
    /// Integral of the absolute error.
    pub iae: f64,
    /// Integral of the squared error.
    pub ise: f64,
    /// Integral of time-weighted absolute error.
    pub itae: f64,
    /// Integral of time-weighted squared error.
    pub itse: f64,
}

impl IntegralCriteria {
    /// Computes all four criteria.
    ///
    /// # Errors
    /// [`Error::DimensionMismatch`] if `t` and `e` differ in length, [`Error::EmptyInput`] for
    /// no samples, [`Error::RecordTooShort`] for one, [`Error::SignalOverflow`] when a
    /// criterion exceeds the range of f64 (e.g. e = 1e200: e² overflows), [`Error::NonFinite`], [`Error::NonIncreasingTime`] unless `t`
    /// increases strictly.
    ///
    /// ```
    /// use kendali::IntegralCriteria;
    /// let t: Vec<f64> = (0..=20000).map(|k| k as f64 * 1e-3).collect();
    /// let e: Vec<f64> = t.iter().map(|&t| (-t).exp()).collect();
    /// let c = IntegralCriteria::new(&t, &e)?;
    /// assert!((c.iae - 1.0).abs() < 1e-6 && (c.ise - 0.5).abs() < 1e-6);
    /// assert!((c.itae - 1.0).abs() < 1e-6 && (c.itse - 0.25).abs() < 1e-6);
    /// # Ok::<(), kendali::Error>(())
    /// ```
    pub fn new(t: &[f64], e: &[f64]) -> Result<IntegralCriteria> {
        if t.len() != e.len() {
            return Err(Error::DimensionMismatch {
                what: "t and e",
                expected: (t.len(), 1),
                found: (e.len(), 1),
            });
        }
        if t.is_empty() {
            return Err(Error::EmptyInput {
                what: "error signal",
            });
        }
        if t.len() < 2 {
            return Err(Error::RecordTooShort {
                reason: "an integral needs at least 2 samples of the error signal",
            });
        }
        crate::error::check_finite("time vector", t)?;
        crate::error::check_finite("error signal", e)?;
        crate::error::check_increasing(t)?;
        let t0 = t[0];
        let mut c = IntegralCriteria {
            iae: 0.0,
            ise: 0.0,
            itae: 0.0,
            itse: 0.0,
        };
        for k in 1..t.len() {
            let h = 0.5 * (t[k] - t[k - 1]);
            let (a, b) = (e[k - 1], e[k]);
            let (ta, tb) = (t[k - 1] - t0, t[k] - t0);
            c.iae += h * (a.abs() + b.abs());
            c.ise += h * (a * a + b * b);
            c.itae += h * (ta * a.abs() + tb * b.abs());
            c.itse += h * (ta * a * a + tb * b * b);
            if !c.itse.is_finite() || !c.ise.is_finite() || !c.itae.is_finite() {
                // finite inputs whose integral exceeds f64 (e² or t·e² overflow first)
                return Err(Error::SignalOverflow {
                    what: "an integral criterion (ISE, ITAE or ITSE)",
                    t: t[k],
                });
            }
        }
        Ok(c)
    }
}

/// A number for a table: the crate's rule (6 significant digits, scientific notation
/// outside 1e-4..1e6, never "-0"; see `crate::format`).
fn fmt_num(x: f64) -> String {
    crate::format::Num(x).to_string()
}

/// A MATLAB-`stepinfo`-like table, one metric per line (times in the time vector's units,
/// shown as s); an unsettled record says so.
///
/// ```
/// use kendali::{StepInfo, StepInfoOptions, TransferFunction};
/// let g = TransferFunction::new(&[1.0], &[1.0, 1.0, 1.0])?;
/// let text = StepInfo::from_transfer_function(&g, StepInfoOptions::default())?.to_string();
/// assert!(text.contains("Overshoot") && text.contains("16.30"));
/// # Ok::<(), kendali::Error>(())
/// ```
impl core::fmt::Display for StepInfo {
    fn fmt(&self, f: &mut core::fmt::Formatter<'_>) -> core::fmt::Result {
        let row = |f: &mut core::fmt::Formatter<'_>, k: &str, v: String| writeln!(f, "{k:<16}{v}");
        row(f, "RiseTime", format!("{} s", fmt_num(self.rise_time)))?;
        match self.rise_time_0_100 {
            Some(t) => row(f, "RiseTime0_100", format!("{} s", fmt_num(t)))?,
            None => row(f, "RiseTime0_100", "never reaches the final value".into())?,
        }
        row(f, "DelayTime", format!("{} s", fmt_num(self.delay_time)))?;
        match self.settling_time {
            Some(t) => row(f, "SettlingTime", format!("{} s", fmt_num(t)))?,
            None => row(f, "SettlingTime", "not settled on this record".into())?,
        }
        row(f, "SettlingMin", fmt_num(self.settling_min))?;
        row(f, "SettlingMax", fmt_num(self.settling_max))?;
        row(f, "Overshoot", format!("{} %", fmt_num(self.overshoot)))?;
        row(f, "Undershoot", format!("{} %", fmt_num(self.undershoot)))?;
        row(f, "Peak", fmt_num(self.peak))?;
        row(f, "PeakTime", format!("{} s", fmt_num(self.peak_time)))?;
        row(f, "SteadyState", fmt_num(self.steady_state))?;
        if let Some(e) = self.steady_state_error {
            row(f, "SteadyStateErr", fmt_num(e))?;
        }
        Ok(())
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn second_order_closed_forms() {
        // ζ = 0.5, ωn = 1: Mp = exp(-πζ/sqrt(1-ζ²)) = 16.303 %, tp = π/ωd
        let g = TransferFunction::new(&[1.0], &[1.0, 1.0, 1.0]).unwrap();
        let info = StepInfo::from_transfer_function(&g, StepInfoOptions::default()).unwrap();
        let zeta: f64 = 0.5;
        let wd = (1.0 - zeta * zeta).sqrt();
        let mp = 100.0 * (-core::f64::consts::PI * zeta / wd).exp();
        assert!((info.overshoot - mp).abs() < 1e-3, "{}", info.overshoot);
        assert!((info.peak_time - core::f64::consts::PI / wd).abs() < 0.02);
        // 0-100 % rise time: (π - atan(wd/ζ))/wd
        let tr = (core::f64::consts::PI - (wd / zeta).atan()) / wd;
        assert!((info.rise_time_0_100.unwrap() - tr).abs() < 1e-4);
    }

    #[test]
    fn typed_errors() {
        let integ = TransferFunction::new(&[1.0], &[1.0, 1.0, 0.0]).unwrap();
        assert!(matches!(
            StepInfo::from_transfer_function(&integ, StepInfoOptions::default()),
            Err(Error::NoSteadyState { .. })
        ));
        let unstable = TransferFunction::new(&[1.0], &[1.0, -1.0]).unwrap();
        assert!(matches!(
            StepInfo::from_transfer_function(&unstable, StepInfoOptions::default()),
            Err(Error::NoSteadyState { .. })
        ));
        let t = [0.0, 1.0, 2.0, 3.0];
        let ramp = [0.0, 1.0, 2.0, 3.0];
        assert!(matches!(
            StepInfo::from_samples(&t, &ramp, StepInfoOptions::default()),
            Err(Error::NoSteadyState { .. })
        ));
        assert!(StepInfo::from_samples(&t, &[1.0; 4], StepInfoOptions::default()).is_err());
        assert!(StepInfo::from_samples(&t, &[1.0; 3], StepInfoOptions::default()).is_err());
    }

    #[test]
    fn negative_step_and_undershoot() {
        // non-minimum phase (1 - s)/(s+1)^2: undershoot, then rises to 1
        let g = TransferFunction::new(&[-1.0, 1.0], &[1.0, 2.0, 1.0]).unwrap();
        let info = StepInfo::from_transfer_function(&g, StepInfoOptions::default()).unwrap();
        // y = 1 - e^-t - 2 t e^-t; minimum at t = 0.5: y = 1 - 2 e^-0.5
        assert!((info.undershoot - 100.0 * (2.0 * (-0.5f64).exp() - 1.0)).abs() < 0.05);
        let neg = -&g;
        let n = StepInfo::from_transfer_function(&neg, StepInfoOptions::default()).unwrap();
        assert!((n.rise_time - info.rise_time).abs() < 1e-12);
        assert!((n.undershoot - info.undershoot).abs() < 1e-12);
    }
}
