//! Optimisation-based PI/PID tuning: gains that minimise IAE or ITAE of a set-point or
//! load-disturbance step subject to a maximum-sensitivity limit `Ms ≤ Ms_max` (default 1.4).
//!
//! # Problem
//! For the plant `P(s) = G(s)·e^(−Ls)` ([`DelayedTransferFunction`]) and the controller
//! `C(s) = Kp + Ki/s + Kd·s/(Tf·s + 1)` with `Tf = Kd/(N·Kp)` (the derivative filter `Td/N`),
//!
//! ```text
//! minimise  J(Kp, Ki, Kd) = ∫₀^(t_f) w(t)·|e(t)| dt        (w = 1: IAE, w = t: ITAE)
//! subject to Ms = max_ω |1/(1 + C(jω)·P(jω))| ≤ Ms_max,  closed loop stable,
//! ```
//!
//! where `e = r − y` after a unit set-point step ([`Excitation::SetPoint`]) or `e = −y` after a
//! unit step `d` at the plant input ([`Excitation::LoadDisturbance`]).
//!
//! # Method
//! - **Simulation.** The loop is simulated as a sampled-data system with step `h` (default
//!   `τ/200`, `τ = L + Σ 1/|pᵢ|`): the plant and its delay exactly under a zero-order hold
//!   (see [`crate::delay`]), the integral by forward Euler and the derivative filter by its
//!   exact exponential update. The error relative to the continuous loop is `O(h)`; it is
//!   the same for every candidate, so it moves the optimum by `O(h)` too. A candidate whose
//!   response diverges or still has a mean error above 2 % over the last 10 % of the horizon
//!   (default `t_f = 40·τ`) counts as unstable.
//! - **Ms.** A private routine (to be swapped for the crate's margins module): `|S(jω)|` on 400
//!   log-spaced frequencies spanning two decades beyond the plant's and the controller's
//!   corner frequencies, then golden-section search on `log ω` between the neighbours of the
//!   largest sample (60 iterations).
//! - **Optimiser.** Nelder–Mead (Lagarias et al. 1998 coefficients 1, 2, ½, ½) on
//!   `(ln Kp, ln Ki[, ln Kd])` with an extreme barrier (`J = +∞` when `Ms > Ms_max` or the loop is
//!   unstable), started from a feasible design — Ziegler–Nichols-like gains from
//!   [`ultimate_from_model`] scaled down until `Ms ≤ Ms_max` — and restarted twice from the
//!   best point to escape simplex collapse at the constraint. Fully deterministic.
//!
//! # Examples
//! ```
//! use kendali::delay::DelayedTransferFunction;
//! use kendali::tuning::{optimal_pid, ControllerType, OptimalOptions};
//! let plant = DelayedTransferFunction::fopdt(1.0, 1.0, 1.0)?;
//! let opts = OptimalOptions { controller: ControllerType::Pi, max_evaluations: 300, ..OptimalOptions::default() };
//! let best = optimal_pid(&plant, &opts)?;
//! assert!(best.ms <= 1.4 + 1e-9);
//! assert!(best.gains.kp > 0.0 && best.gains.ki > 0.0 && best.gains.kd == 0.0);
//! # Ok::<(), kendali::Error>(())
//! ```

// Negated comparisons are deliberate: a NaN must take the error branch.
#![allow(clippy::neg_cmp_op_on_partial_ord)]

use num_complex::Complex64;

use crate::control::ParallelGains;
use crate::delay::{DelaySimulator, DelayedTransferFunction};
use crate::tuning::ultimate::{frequency_span, ultimate_from_model};
use crate::tuning::ControllerType;
use crate::{Error, Result};

/// The integral criterion to minimise.
///
/// # Examples
/// ```
/// assert_ne!(kendali::tuning::Criterion::Iae, kendali::tuning::Criterion::Itae);
/// ```
#[derive(Clone, Copy, Debug, PartialEq, Eq, Hash)]
#[cfg_attr(feature = "serde", derive(serde::Serialize, serde::Deserialize))]
pub enum Criterion {
    /// `∫|e| dt`.
    Iae,
    /// `∫t·|e| dt`.
    Itae,
}

/// Which step excites the loop.
///
/// # Examples
/// ```
/// assert_ne!(kendali::tuning::Excitation::SetPoint, kendali::tuning::Excitation::LoadDisturbance);
/// ```
#[derive(Clone, Copy, Debug, PartialEq, Eq, Hash)]
#[cfg_attr(feature = "serde", derive(serde::Serialize, serde::Deserialize))]
pub enum Excitation {
    /// Unit step of the set-point `r`.
    SetPoint,
    /// Unit step of a load disturbance at the plant input.
    LoadDisturbance,
}

/// Options of [`optimal_pid`] and [`evaluate_design`].
///
/// # Examples
/// ```
/// let o = kendali::tuning::OptimalOptions::default();
/// assert_eq!((o.ms_limit, o.derivative_filter_ratio), (1.4, 10.0));
/// ```
#[derive(Clone, Copy, Debug, PartialEq)]
#[cfg_attr(feature = "serde", derive(serde::Serialize, serde::Deserialize))]
pub struct OptimalOptions {
    /// PI or PID (P is rejected).
    pub controller: ControllerType,
    /// IAE or ITAE.
    pub criterion: Criterion,
    /// Set-point or load-disturbance step.
    pub excitation: Excitation,
    /// Upper limit on the maximum sensitivity Ms (default 1.4).
    pub ms_limit: f64,
    /// `N` of the derivative filter `Tf = Td/N` (default 10).
    pub derivative_filter_ratio: f64,
    /// Simulation step; `None` = `τ/200`.
    pub sample_time: Option<f64>,
    /// Horizon `t_f` of the criterion; `None` = `40·τ`.
    pub horizon: Option<f64>,
    /// Budget of criterion evaluations (default 1500).
    pub max_evaluations: usize,
}

impl Default for OptimalOptions {
    fn default() -> Self {
        Self {
            controller: ControllerType::Pid,
            criterion: Criterion::Iae,
            excitation: Excitation::SetPoint,
            ms_limit: 1.4,
            derivative_filter_ratio: 10.0,
            sample_time: None,
            horizon: None,
            max_evaluations: 1500,
        }
    }
}

/// An evaluated design: the criterion and the maximum sensitivity.
///
/// # Examples
/// ```
/// use kendali::control::ParallelGains;
/// use kendali::delay::DelayedTransferFunction;
/// use kendali::tuning::{evaluate_design, OptimalOptions};
/// let plant = DelayedTransferFunction::fopdt(1.0, 1.0, 1.0)?;
/// let e = evaluate_design(&plant, &ParallelGains { kp: 0.5, ki: 0.5, kd: 0.0 }, &OptimalOptions::default())?;
/// assert!(e.stable && e.ms > 1.0 && e.criterion > 1.0);
/// # Ok::<(), kendali::Error>(())
/// ```
#[derive(Clone, Copy, Debug, PartialEq)]
#[cfg_attr(feature = "serde", derive(serde::Serialize, serde::Deserialize))]
pub struct DesignEvaluation {
    /// The criterion value (`+∞` when unstable).
    #[cfg_attr(feature = "serde", serde(with = "crate::serde_impls::float"))]
    pub criterion: f64,
    /// Maximum sensitivity.
    #[cfg_attr(feature = "serde", serde(with = "crate::serde_impls::float"))]
    pub ms: f64,
    /// Whether the simulated loop settled.
    pub stable: bool,
}

/// The result of [`optimal_pid`].
///
/// # Examples
/// ```
/// use kendali::delay::DelayedTransferFunction;
/// use kendali::tuning::{optimal_pid, ControllerType, OptimalOptions};
/// let o = OptimalOptions { controller: ControllerType::Pi, max_evaluations: 200, ..OptimalOptions::default() };
/// let r = optimal_pid(&DelayedTransferFunction::fopdt(1.0, 0.5, 1.0)?, &o)?;
/// assert!(r.evaluations <= 200 + 10 && r.criterion.is_finite());
/// # Ok::<(), kendali::Error>(())
/// ```
#[derive(Clone, Copy, Debug, PartialEq)]
#[cfg_attr(feature = "serde", derive(serde::Serialize, serde::Deserialize))]
pub struct OptimalTuning {
    /// The optimal gains (parallel form).
    pub gains: ParallelGains<f64>,
    /// The derivative filter time constant `Tf = Kd/(N·Kp)` (0 for PI).
    pub filter_time_constant: f64,
    /// The criterion at the optimum.
    #[cfg_attr(feature = "serde", serde(with = "crate::serde_impls::float"))]
    pub criterion: f64,
    /// Ms at the optimum (≤ the limit).
    #[cfg_attr(feature = "serde", serde(with = "crate::serde_impls::float"))]
    pub ms: f64,
    /// Criterion evaluations used.
    pub evaluations: usize,
}

/// "criterion 1.23456, Ms 1.40000, stable" (or "unstable").
///
/// # Examples
/// ```
/// use kendali::control::ParallelGains;
/// use kendali::delay::DelayedTransferFunction;
/// use kendali::tuning::{evaluate_design, OptimalOptions};
/// let plant = DelayedTransferFunction::fopdt(1.0, 1.0, 1.0)?;
/// let e = evaluate_design(&plant, &ParallelGains { kp: 0.5, ki: 0.5, kd: 0.0 }, &OptimalOptions::default())?;
/// assert!(e.to_string().starts_with("criterion ") && e.to_string().ends_with(", stable"));
/// # Ok::<(), kendali::Error>(())
/// ```
impl core::fmt::Display for DesignEvaluation {
    fn fmt(&self, f: &mut core::fmt::Formatter<'_>) -> core::fmt::Result {
        use crate::format::Num;
        write!(
            f,
            "criterion {}, Ms {}, {}",
            Num(self.criterion),
            Num(self.ms),
            if self.stable { "stable" } else { "unstable" }
        )
    }
}

/// "Kp = …, Ki = …, Kd = …, Tf = … s: criterion …, Ms … (… evaluations)".
///
/// # Examples
/// ```
/// use kendali::delay::DelayedTransferFunction;
/// use kendali::tuning::{optimal_pid, ControllerType, OptimalOptions};
/// let o = OptimalOptions { controller: ControllerType::Pi, max_evaluations: 200, ..OptimalOptions::default() };
/// let r = optimal_pid(&DelayedTransferFunction::fopdt(1.0, 0.5, 1.0)?, &o)?;
/// let text = r.to_string();
/// assert!(text.starts_with("Kp = ") && text.contains("Ms ") && text.ends_with("evaluations)"), "{text}");
/// # Ok::<(), kendali::Error>(())
/// ```
impl core::fmt::Display for OptimalTuning {
    fn fmt(&self, f: &mut core::fmt::Formatter<'_>) -> core::fmt::Result {
        use crate::format::Num;
        write!(
            f,
            "{}, Tf = {} s: criterion {}, Ms {} ({} evaluations)",
            self.gains,
            Num(self.filter_time_constant),
            Num(self.criterion),
            Num(self.ms),
            self.evaluations
        )
    }
}

fn validate(options: &OptimalOptions) -> Result<()> {
    if !(options.ms_limit.is_finite() && options.ms_limit > 1.0) {
        return Err(Error::InvalidParameter {
            name: "ms_limit",
            value: options.ms_limit,
            reason: "the Ms limit must be finite and > 1 (1.2 to 2 are usual)",
        });
    }
    if !(options.derivative_filter_ratio.is_finite() && options.derivative_filter_ratio > 0.0) {
        return Err(Error::InvalidParameter {
            name: "derivative_filter_ratio",
            value: options.derivative_filter_ratio,
            reason: "N must be finite and > 0 (2 to 20 are usual)",
        });
    }
    for (name, v) in [
        ("sample_time", options.sample_time),
        ("horizon", options.horizon),
    ] {
        if let Some(v) = v {
            if !(v.is_finite() && v > 0.0) {
                return Err(Error::InvalidParameter {
                    name,
                    value: v,
                    reason: "must be finite and > 0",
                });
            }
        }
    }
    Ok(())
}

/// Precomputed loop data shared by all evaluations.
struct Problem<'a> {
    plant: &'a DelayedTransferFunction,
    h: f64,
    steps: usize,
    options: OptimalOptions,
    w_lo: f64,
    w_hi: f64,
    evaluations: usize,
}

impl Problem<'_> {
    fn filter(&self, g: &ParallelGains<f64>) -> f64 {
        if g.kd == 0.0 {
            0.0
        } else {
            g.kd / (self.options.derivative_filter_ratio * g.kp)
        }
    }

    /// The criterion by sampled-data simulation (`None` when unstable).
    fn criterion(&self, g: &ParallelGains<f64>) -> Result<Option<f64>> {
        let tf = self.filter(g);
        let h = self.h;
        let mut sim =
            DelaySimulator::new(self.plant.rational(), self.plant.delay(), h, self.steps)?;
        let (r, d) = match self.options.excitation {
            Excitation::SetPoint => (1.0, 0.0),
            Excitation::LoadDisturbance => (0.0, 1.0),
        };
        let alpha = if tf > 0.0 { 1.0 - (-h / tf).exp() } else { 1.0 };
        let (mut xi, mut xf) = (0.0, 0.0);
        let mut y: f64 = 0.0;
        let mut j = 0.0;
        let mut tail = 0.0;
        let tail_from = self.steps - self.steps / 10;
        for k in 0..self.steps {
            let e = r - y;
            let t = k as f64 * h;
            let w = match self.options.criterion {
                Criterion::Iae => 1.0,
                Criterion::Itae => t,
            };
            j += w * e.abs() * h;
            if k >= tail_from {
                tail += e.abs();
            }
            let deriv = if tf > 0.0 { (e - xf) / tf } else { 0.0 };
            let u = g.kp * e + g.ki * xi + g.kd * deriv;
            xi += h * e;
            xf += alpha * (e - xf);
            y = sim.step(u + d);
            if !y.is_finite() || y.abs() > 1e6 {
                return Ok(None);
            }
        }
        let tail = tail / (self.steps - tail_from) as f64;
        Ok(if tail > 0.02 { None } else { Some(j) })
    }

    fn sensitivity(&self, g: &ParallelGains<f64>, tf: f64, w: f64) -> f64 {
        let s = Complex64::new(0.0, w);
        let c = Complex64::new(g.kp, 0.0) + g.ki / s + g.kd * s / (tf * s + 1.0);
        1.0 / (1.0 + c * self.plant.freq_response(w)).norm()
    }

    /// Ms: log grid + golden section around the largest sample.
    fn ms(&self, g: &ParallelGains<f64>) -> f64 {
        let tf = self.filter(g);
        let mut lo = self.w_lo;
        let mut hi = self.w_hi;
        if g.ki > 0.0 && g.kp > 0.0 {
            lo = lo.min(0.01 * g.ki / g.kp);
        }
        if tf > 0.0 {
            hi = hi.max(100.0 / tf);
        }
        max_on_log_grid(|w| self.sensitivity(g, tf, w), lo, hi, 400, 60)
    }

    fn evaluate(&mut self, g: &ParallelGains<f64>) -> Result<DesignEvaluation> {
        self.evaluations += 1;
        let ms = self.ms(g);
        let c = self.criterion(g)?;
        Ok(DesignEvaluation {
            criterion: c.unwrap_or(f64::INFINITY),
            ms,
            stable: c.is_some(),
        })
    }
}

/// Maximum of `f` over `[lo, hi]`: `n` log-spaced samples, then golden-section search on
/// `log ω` between the neighbours of the largest one.
pub(crate) fn max_on_log_grid(
    f: impl Fn(f64) -> f64,
    lo: f64,
    hi: f64,
    n: usize,
    iterations: usize,
) -> f64 {
    let (llo, lhi) = (lo.ln(), hi.ln());
    let step = (lhi - llo) / (n - 1) as f64;
    let (mut kbest, mut best) = (0, f64::NEG_INFINITY);
    for k in 0..n {
        let v = f((llo + k as f64 * step).exp());
        if v > best {
            best = v;
            kbest = k;
        }
    }
    let mut a = llo + kbest.saturating_sub(1) as f64 * step;
    let mut b = llo + (kbest + 1).min(n - 1) as f64 * step;
    let gr = 0.5 * (5f64.sqrt() - 1.0);
    let mut x1 = b - gr * (b - a);
    let mut x2 = a + gr * (b - a);
    let (mut f1, mut f2) = (f(x1.exp()), f(x2.exp()));
    for _ in 0..iterations {
        if f1 > f2 {
            b = x2;
            x2 = x1;
            f2 = f1;
            x1 = b - gr * (b - a);
            f1 = f(x1.exp());
        } else {
            a = x1;
            x1 = x2;
            f1 = f2;
            x2 = a + gr * (b - a);
            f2 = f(x2.exp());
        }
    }
    best.max(f1).max(f2)
}

/// The most simulation steps one criterion evaluation may take, ⌈horizon/h⌉ + 1 (checked
/// before simulating; the default h = τ/200 over 40·τ takes 8 001).
pub const MAX_CRITERION_STEPS: usize = 10_000_000;

/// The most simulation steps [`optimal_pid`] may take in total,
/// `max_evaluations × (⌈horizon/h⌉ + 1)` (a bound on its run time; the defaults take 1.2·10⁷).
pub const MAX_OPTIMAL_WORK: usize = 1_000_000_000;

fn problem<'a>(
    plant: &'a DelayedTransferFunction,
    options: &OptimalOptions,
) -> Result<Problem<'a>> {
    validate(options)?;
    let tau = plant.delay()
        + plant
            .rational()
            .poles()?
            .iter()
            .filter(|p| p.norm() > 1e-12)
            .map(|p| 1.0 / p.norm())
            .sum::<f64>();
    let tau = if tau > 0.0 { tau } else { 1.0 };
    let h = options.sample_time.unwrap_or(tau / 200.0);
    let horizon = options.horizon.unwrap_or(40.0 * tau);
    let steps = (horizon / h).ceil() + 1.0;
    crate::error::check_count(
        "simulation steps of one criterion evaluation (horizon / sample_time + 1)",
        steps,
        MAX_CRITERION_STEPS,
    )?;
    let (lo, hi) = frequency_span(plant)?;
    Ok(Problem {
        plant,
        h,
        steps: steps as usize,
        options: *options,
        w_lo: lo * 1e-2,
        w_hi: hi * 1e2,
        evaluations: 0,
    })
}

/// Evaluates one design on the criterion and Ms exactly as [`optimal_pid`] does, so a rule's
/// gains can be compared with the optimum on the same terms. The derivative filter is
/// `Tf = Kd/(N·Kp)`.
///
/// # Errors
/// [`Error::InvalidParameter`] for invalid options or negative or non-finite gains.
///
/// # Examples
/// See [`DesignEvaluation`].
pub fn evaluate_design(
    plant: &DelayedTransferFunction,
    gains: &ParallelGains<f64>,
    options: &OptimalOptions,
) -> Result<DesignEvaluation> {
    for (name, v) in [("kp", gains.kp), ("ki", gains.ki), ("kd", gains.kd)] {
        if !(v.is_finite() && v >= 0.0) {
            return Err(Error::InvalidParameter {
                name,
                value: v,
                reason: "gains must be finite and >= 0",
            });
        }
    }
    if gains.kd > 0.0 && gains.kp <= 0.0 {
        return Err(Error::InvalidParameter {
            name: "kp",
            value: gains.kp,
            reason: "the derivative filter Kd/(N Kp) needs Kp > 0",
        });
    }
    problem(plant, options)?.evaluate(gains)
}

/// PI or PID gains minimising the criterion under `Ms ≤ ms_limit`; see the
/// [module documentation](self).
///
/// # Errors
/// [`Error::InvalidParameter`] for invalid options; [`Error::TooLarge`] when one evaluation
/// would simulate more than [`MAX_CRITERION_STEPS`] steps or the whole search more than
/// [`MAX_OPTIMAL_WORK`] (checked before any simulation); [`Error::MethodNotApplicable`] for
/// `ControllerType::P`, or when the plant has no phase crossover (no starting point from Ku)
/// or no feasible start is found; errors of the pole computation.
///
/// # Examples
/// See the [module documentation](self).
pub fn optimal_pid(
    plant: &DelayedTransferFunction,
    options: &OptimalOptions,
) -> Result<OptimalTuning> {
    if options.controller == ControllerType::P {
        return Err(Error::MethodNotApplicable {
            method: "optimal_pid",
            reason: "only PI and PID are optimised; for P use a rule",
        });
    }
    let mut p = problem(plant, options)?;
    // the search's budget, plus up to 30 evaluations for a feasible start and one for Ms
    let evaluations = options.max_evaluations.max(12).saturating_add(31);
    let work = evaluations.checked_mul(p.steps);
    if work.is_none_or(|w| w > MAX_OPTIMAL_WORK) {
        return Err(Error::TooLarge {
            what: "simulation steps of optimal_pid (max_evaluations x steps per evaluation)",
            requested: work.unwrap_or(usize::MAX),
            limit: MAX_OPTIMAL_WORK,
        });
    }
    let pid = options.controller == ControllerType::Pid;
    let ult = ultimate_from_model(plant)?;
    let (ku, tu) = (ult.ultimate_gain, ult.ultimate_period);
    // Start: Ziegler-Nichols-like shape, scaled down until feasible.
    let mut start = if pid {
        ParallelGains {
            kp: 0.3 * ku,
            ki: 0.3 * ku / (0.5 * tu),
            kd: 0.3 * ku * tu / 8.0,
        }
    } else {
        ParallelGains {
            kp: 0.2 * ku,
            ki: 0.2 * ku / (0.8 * tu),
            kd: 0.0,
        }
    };
    let mut feasible = None;
    for _ in 0..30 {
        let e = p.evaluate(&start)?;
        if e.stable && e.ms <= options.ms_limit {
            feasible = Some(e);
            break;
        }
        start.kp *= 0.7;
        start.ki *= 0.7 * 0.7;
        start.kd *= 0.7;
    }
    if feasible.is_none() {
        return Err(Error::MethodNotApplicable {
            method: "optimal_pid",
            reason: "no feasible starting design found: relax ms_limit",
        });
    }
    let to_gains = |x: &[f64]| ParallelGains {
        kp: x[0].exp(),
        ki: x[1].exp(),
        kd: if pid { x[2].exp() } else { 0.0 },
    };
    let dim = if pid { 3 } else { 2 };
    let mut x0 = vec![start.kp.ln(), start.ki.ln()];
    if pid {
        x0.push(start.kd.ln());
    }
    let limit = options.ms_limit;
    let mut error = None;
    let mut cost = |x: &[f64], p: &mut Problem<'_>| -> f64 {
        match p.evaluate(&to_gains(x)) {
            Ok(e) if e.stable && e.ms <= limit => e.criterion,
            Ok(_) => f64::INFINITY,
            Err(err) => {
                error = Some(err);
                f64::INFINITY
            }
        }
    };
    let budget = options.max_evaluations.max(4 * dim);
    let mut best = (x0.clone(), cost(&x0, &mut p));
    for (round, scale) in [0.5, 0.2, 0.05].into_iter().enumerate() {
        let remaining = budget.saturating_sub(p.evaluations);
        if remaining < 2 * dim || (round > 0 && remaining < 10) {
            break;
        }
        best = nelder_mead(&mut cost, &mut p, &best.0, best.1, scale, remaining);
    }
    if let Some(err) = error {
        return Err(err);
    }
    let gains = to_gains(&best.0);
    let ms = p.ms(&gains);
    Ok(OptimalTuning {
        gains,
        filter_time_constant: p.filter(&gains),
        criterion: best.1,
        ms,
        evaluations: p.evaluations,
    })
}

/// Nelder–Mead minimisation from `x0` (cost `f0`) with initial simplex edge `scale`.
fn nelder_mead<P>(
    f: &mut impl FnMut(&[f64], &mut P) -> f64,
    p: &mut P,
    x0: &[f64],
    f0: f64,
    scale: f64,
    budget: usize,
) -> (Vec<f64>, f64) {
    let n = x0.len();
    let mut simplex: Vec<(Vec<f64>, f64)> = vec![(x0.to_vec(), f0)];
    let mut used = 0;
    for i in 0..n {
        let mut x = x0.to_vec();
        x[i] += scale;
        let fx = f(&x, p);
        used += 1;
        simplex.push((x, fx));
    }
    let centroid = |s: &[(Vec<f64>, f64)]| -> Vec<f64> {
        let mut c = vec![0.0; n];
        for (x, _) in &s[..n] {
            for (ci, xi) in c.iter_mut().zip(x) {
                *ci += xi / n as f64;
            }
        }
        c
    };
    let along = |c: &[f64], x: &[f64], t: f64| -> Vec<f64> {
        c.iter().zip(x).map(|(ci, xi)| ci + t * (xi - ci)).collect()
    };
    while used < budget {
        simplex.sort_by(|a, b| a.1.total_cmp(&b.1));
        let spread = simplex[n].1 - simplex[0].1;
        let size = simplex[1..]
            .iter()
            .map(|(x, _)| {
                x.iter()
                    .zip(&simplex[0].0)
                    .map(|(a, b)| (a - b).abs())
                    .fold(0.0, f64::max)
            })
            .fold(0.0, f64::max);
        if size < 1e-7 || (spread.is_finite() && spread <= 1e-12 * simplex[0].1.abs()) {
            break;
        }
        let c = centroid(&simplex);
        let worst = simplex[n].clone();
        let xr = along(&c, &worst.0, -1.0);
        let fr = f(&xr, p);
        used += 1;
        if fr < simplex[0].1 {
            let xe = along(&c, &worst.0, -2.0);
            let fe = f(&xe, p);
            used += 1;
            simplex[n] = if fe < fr { (xe, fe) } else { (xr, fr) };
        } else if fr < simplex[n - 1].1 {
            simplex[n] = (xr, fr);
        } else {
            let (xc, fc) = if fr < worst.1 {
                let x = along(&c, &worst.0, -0.5);
                let fx = f(&x, p);
                (x, fx)
            } else {
                let x = along(&c, &worst.0, 0.5);
                let fx = f(&x, p);
                (x, fx)
            };
            used += 1;
            if fc < worst.1.min(fr) {
                simplex[n] = (xc, fc);
            } else {
                let best = simplex[0].0.clone();
                for item in simplex.iter_mut().skip(1) {
                    let x = along(&best, &item.0, 0.5);
                    let fx = f(&x, p);
                    used += 1;
                    *item = (x, fx);
                }
            }
        }
    }
    simplex.sort_by(|a, b| a.1.total_cmp(&b.1));
    simplex.swap_remove(0)
}
