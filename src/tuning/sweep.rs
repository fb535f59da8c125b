//! Design sweeps: closed-loop step metrics, IAE and Ms of many PID designs on one plant.
//!
//! [`DesignSweep`] takes a strictly proper rational plant `G(s) = C_p(sI − A_p)⁻¹B_p` and, for
//! each [`PidDesign`] `C(s) = Kp + Ki/s + Kd·s/(Tf·s + 1)` in unity feedback, builds the
//! closed loop's state space **directly** (no polynomial arithmetic, no root finding): with
//! `z = [x_p; x_i; x_f]`, `e = r − C_p·x_p`, `k_d = Kd/Tf`,
//!
//! ```text
//! x_p' = (A_p − (Kp + k_d)·B_p·C_p)·x_p + Ki·B_p·x_i − k_d·B_p·x_f + (Kp + k_d)·B_p·r
//! x_i' = −C_p·x_p + r
//! x_f' = (−C_p·x_p − x_f + r)/Tf
//! y    = C_p·x_p
//! ```
//!
//! (order `n + 2`; `x_f` is decoupled when `Kd = 0`). The unit set-point step is then sampled
//! exactly by the zero-order-hold discretisation `exp([[A, B], [0, 0]]·h)` — computed on the
//! stack by scaling and squaring with a degree-12 Taylor polynomial (‖·‖₁ ≤ 1/4 after scaling,
//! truncation below 1e-17) — and a fixed-size state loop. Per design: [`StepInfo`] on the
//! samples (final value 1 when `Ki > 0`), the IAE `∫|1 − y|dt` (trapezoidal) and Ms on a
//! log grid of the plant's frequency range (the plant's `G(jω)` precomputed once) refined by
//! golden-section search. Plants up to 6 states.
//!
//! With the `parallel` feature, `DesignSweep::evaluate_parallel` spreads the designs over
//! rayon's thread pool.
//!
//! # Examples
//! ```
//! use kendali::control::ParallelGains;
//! use kendali::tuning::{DesignSweep, PidDesign, SweepOptions};
//! use kendali::TransferFunction;
//! let motor = TransferFunction::new(&[0.01], &[0.005, 0.06, 0.1001])?;
//! let sweep = DesignSweep::new(&motor, SweepOptions::default())?;
//! let designs = [PidDesign { gains: ParallelGains { kp: 10.27, ki: 36.95, kd: 0.714 }, filter_time_constant: 0.007 }];
//! let m = &sweep.evaluate(&designs)[0];
//! let info = m.step.as_ref().unwrap();
//! assert!(info.overshoot > 0.0 && info.settling_time.unwrap() < 5.0);
//! assert!(m.iae.unwrap() > 0.0 && m.ms.unwrap() > 1.0);
//! # Ok::<(), kendali::Error>(())
//! ```

// Index loops over the small fixed-size matrices read like the formulas.
#![allow(clippy::needless_range_loop, clippy::nonminimal_bool)]

use num_complex::Complex64;

use crate::control::ParallelGains;
use crate::tuning::optimal::max_on_log_grid;
use crate::{Error, Result, StepInfo, StepInfoOptions, TransferFunction};

/// Largest plant order the sweep handles.
pub const MAX_PLANT_STATES: usize = 6;
const MAX_N: usize = MAX_PLANT_STATES + 2;

/// One PID design: parallel gains and the derivative filter time constant `Tf`.
///
/// # Examples
/// ```
/// use kendali::control::ParallelGains;
/// let d = kendali::tuning::PidDesign { gains: ParallelGains { kp: 1.0, ki: 0.5, kd: 0.0 }, filter_time_constant: 0.0 };
/// assert_eq!(d.gains.kd, 0.0);
/// ```
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct PidDesign {
    /// `Kp`, `Ki`, `Kd`.
    pub gains: ParallelGains<f64>,
    /// `Tf > 0` when `Kd ≠ 0` (ignored when `Kd = 0`).
    pub filter_time_constant: f64,
}

/// Options of [`DesignSweep`].
///
/// # Examples
/// ```
/// let o = kendali::tuning::SweepOptions::default();
/// assert_eq!((o.t_final, o.samples, o.ms_points), (5.0, 2001, 100));
/// ```
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct SweepOptions {
    /// End of the time grid `[0, t_final]`, seconds.
    pub t_final: f64,
    /// Number of samples (≥ 2).
    pub samples: usize,
    /// Options of the step metrics (`y_final` defaults to 1 when `Ki > 0`).
    pub step_info: StepInfoOptions,
    /// Points of the Ms frequency grid (0 = skip Ms; reported as `None`).
    pub ms_points: usize,
}

impl Default for SweepOptions {
    fn default() -> Self {
        Self {
            t_final: 5.0,
            samples: 2001,
            step_info: StepInfoOptions::default(),
            ms_points: 100,
        }
    }
}

/// The metrics of one design.
///
/// # Examples
/// See [`DesignSweep`].
#[derive(Clone, Debug, PartialEq)]
pub struct DesignMetrics {
    /// Step metrics, or why there are none (e.g. [`Error::NoSteadyState`] for an unstable or
    /// unsettled loop).
    pub step: Result<StepInfo>,
    /// `∫|1 − y|dt` over the grid (`+∞` when the response diverges); `None` when the
    /// response could not be computed (`step` holds why).
    pub iae: Option<f64>,
    /// Maximum sensitivity; `None` when `ms_points = 0` (not computed).
    pub ms: Option<f64>,
}

/// A plant prepared for evaluating many PID designs; see the [module documentation](self).
///
/// # Examples
/// ```
/// use kendali::tuning::{DesignSweep, SweepOptions};
/// let g = kendali::TransferFunction::new(&[1.0, 0.0], &[1.0, 1.0])?; // biproper: rejected
/// assert!(DesignSweep::new(&g, SweepOptions::default()).is_err());
/// # Ok::<(), kendali::Error>(())
/// ```
#[derive(Clone, Debug)]
pub struct DesignSweep {
    n: usize,
    a: [[f64; MAX_PLANT_STATES]; MAX_PLANT_STATES],
    b: [f64; MAX_PLANT_STATES],
    c: [f64; MAX_PLANT_STATES],
    t: Vec<f64>,
    h: f64,
    options: SweepOptions,
    plant: TransferFunction,
    omega: Vec<f64>,
    g_omega: Vec<Complex64>,
}

impl DesignSweep {
    /// Prepares the sweep for `plant`.
    ///
    /// # Errors
    /// [`Error::WrongTimeDomain`] for a discrete plant; [`Error::Improper`] unless strictly
    /// proper; [`Error::InvalidParameter`] for more than [`MAX_PLANT_STATES`] states, fewer
    /// than 2 samples or a non-positive `t_final`.
    pub fn new(plant: &TransferFunction, options: SweepOptions) -> Result<Self> {
        if plant.is_discrete() {
            return Err(Error::WrongTimeDomain {
                operation: "DesignSweep::new",
                needed: "continuous",
            });
        }
        if !plant.is_strictly_proper() {
            return Err(Error::Improper {
                operation: "DesignSweep (needs a strictly proper plant)",
                num_degree: plant.num().degree(),
                den_degree: plant.den().degree(),
            });
        }
        if options.samples < 2 || !(options.t_final.is_finite() && options.t_final > 0.0) {
            return Err(Error::InvalidParameter {
                name: "samples / t_final",
                value: options.t_final,
                reason: "need at least 2 samples and a finite t_final > 0",
            });
        }
        let ss = plant.to_state_space()?;
        let n = ss.states();
        if n > MAX_PLANT_STATES || n == 0 {
            return Err(Error::InvalidParameter {
                name: "plant order",
                value: n as f64,
                reason: "the sweep handles plants of order 1 to 6",
            });
        }
        let mut a = [[0.0; MAX_PLANT_STATES]; MAX_PLANT_STATES];
        let mut b = [0.0; MAX_PLANT_STATES];
        let mut c = [0.0; MAX_PLANT_STATES];
        for i in 0..n {
            for j in 0..n {
                a[i][j] = ss.a()[(i, j)];
            }
            b[i] = ss.b()[(i, 0)];
            c[i] = ss.c()[(0, i)];
        }
        let t = crate::response::linspace(0.0, options.t_final, options.samples)?;
        let h = options.t_final / (options.samples - 1) as f64;
        let (mut lo, mut hi) = (f64::INFINITY, 0.0f64);
        for p in plant.poles()?.into_iter().chain(plant.zeros()?) {
            let w = p.norm();
            if w > 1e-12 {
                lo = lo.min(w);
                hi = hi.max(w);
            }
        }
        if !lo.is_finite() {
            (lo, hi) = (1.0, 1.0);
        }
        let (lo, hi) = (lo * 1e-2, hi.max(1.0 / h) * 1e2);
        let m = options.ms_points;
        let omega: Vec<f64> = (0..m)
            .map(|k| (lo.ln() + (hi / lo).ln() * k as f64 / (m.max(2) - 1) as f64).exp())
            .collect();
        let g_omega = omega.iter().map(|&w| plant.freq_response(w)).collect();
        Ok(Self {
            n,
            a,
            b,
            c,
            t,
            h,
            options,
            plant: plant.clone(),
            omega,
            g_omega,
        })
    }

    /// The time grid.
    ///
    /// # Examples
    /// ```
    /// let g = kendali::TransferFunction::new(&[1.0], &[1.0, 1.0])?;
    /// let s = kendali::tuning::DesignSweep::new(&g, kendali::tuning::SweepOptions::default())?;
    /// assert_eq!(s.time().len(), 2001);
    /// # Ok::<(), kendali::Error>(())
    /// ```
    #[must_use]
    pub fn time(&self) -> &[f64] {
        &self.t
    }

    /// The closed-loop step response of one design into `y` (length = samples); returns
    /// `false` when it diverges (|y| > 1e12 or non-finite).
    ///
    /// # Errors
    /// [`Error::InvalidParameter`] for non-finite gains or `Kd ≠ 0` with `Tf ≤ 0`;
    /// [`Error::DimensionMismatch`] for a wrong `y` length.
    ///
    /// # Examples
    /// ```
    /// use kendali::control::ParallelGains;
    /// use kendali::tuning::{DesignSweep, PidDesign, SweepOptions};
    /// let g = kendali::TransferFunction::new(&[1.0], &[1.0, 1.0])?;
    /// let s = DesignSweep::new(&g, SweepOptions::default())?;
    /// let mut y = vec![0.0; 2001];
    /// // P control, Kp = 1: y = 0.5·(1 − e^(−2t)).
    /// s.step_response_into(&PidDesign { gains: ParallelGains { kp: 1.0, ki: 0.0, kd: 0.0 }, filter_time_constant: 0.0 }, &mut y)?;
    /// assert!((y[400] - 0.5 * (1.0 - (-2.0f64).exp())).abs() < 1e-12);
    /// # Ok::<(), kendali::Error>(())
    /// ```
    pub fn step_response_into(&self, design: &PidDesign, y: &mut [f64]) -> Result<bool> {
        if y.len() != self.t.len() {
            return Err(Error::DimensionMismatch {
                what: "output buffer",
                expected: (self.t.len(), 1),
                found: (y.len(), 1),
            });
        }
        let g = design.gains;
        for (name, v) in [("kp", g.kp), ("ki", g.ki), ("kd", g.kd)] {
            if !v.is_finite() {
                return Err(Error::InvalidParameter {
                    name,
                    value: v,
                    reason: "gains must be finite",
                });
            }
        }
        let tf = design.filter_time_constant;
        if g.kd != 0.0 && !(tf.is_finite() && tf > 0.0) {
            return Err(Error::InvalidParameter {
                name: "filter_time_constant",
                value: tf,
                reason: "a derivative term needs a filter Tf > 0 (an unfiltered PID is improper)",
            });
        }
        let n = self.n;
        let nn = n + 2;
        // Augmented [[A, B], [0, 0]]·h of size nn + 1, row-major on the stack.
        let mut m = [[0.0; MAX_N + 1]; MAX_N + 1];
        let (kdf, tinv) = if g.kd != 0.0 {
            (g.kd / tf, 1.0 / tf)
        } else {
            (0.0, 1.0)
        };
        let kpe = g.kp + kdf;
        let h = self.h;
        for i in 0..n {
            for j in 0..n {
                m[i][j] = (self.a[i][j] - kpe * self.b[i] * self.c[j]) * h;
            }
            m[i][n] = g.ki * self.b[i] * h;
            m[i][n + 1] = -kdf * self.b[i] * h;
            m[i][nn] = kpe * self.b[i] * h;
        }
        for j in 0..n {
            m[n][j] = -self.c[j] * h;
            m[n + 1][j] = if g.kd != 0.0 {
                -self.c[j] * tinv * h
            } else {
                0.0
            };
        }
        m[n][nn] = h;
        m[n + 1][n + 1] = -tinv * h;
        m[n + 1][nn] = if g.kd != 0.0 { tinv * h } else { 0.0 };
        let e = expm(&m, nn + 1);
        macro_rules! run {
            ($($k:literal)*) => {
                match nn {
                    $($k => run_fixed::<$k>(&e, &self.c, n, y),)*
                    _ => unreachable!("plant order checked at construction"),
                }
            };
        }
        Ok(run!(3 4 5 6 7 8))
    }

    fn metrics(&self, design: &PidDesign, y: &mut [f64]) -> DesignMetrics {
        let ms = self.ms(design);
        match self.step_response_into(design, y) {
            Err(e) => DesignMetrics {
                step: Err(e),
                iae: None,
                ms,
            },
            Ok(false) => DesignMetrics {
                step: Err(Error::NoSteadyState {
                    reason: "the closed loop diverges",
                }),
                iae: Some(f64::INFINITY),
                ms,
            },
            Ok(true) => {
                // Trapezoid: Σ|e| − (|e_0| + |e_n|)/2, summed in four lanes (the reduction is
                // otherwise latency-bound).
                let mut acc = [0.0; 4];
                let mut chunks = y.chunks_exact(4);
                for c in &mut chunks {
                    for (a, &v) in acc.iter_mut().zip(c) {
                        *a += (1.0 - v).abs();
                    }
                }
                let mut total: f64 = acc.iter().sum::<f64>()
                    + chunks
                        .remainder()
                        .iter()
                        .map(|v| (1.0 - v).abs())
                        .sum::<f64>();
                total -= 0.5 * ((1.0 - y[0]).abs() + (1.0 - y[y.len() - 1]).abs());
                let iae = 2.0 * total;
                let opts = self.options.step_info;
                let yf = match opts.y_final {
                    Some(v) => Some(v),
                    None if design.gains.ki != 0.0 => Some(1.0),
                    None => None,
                };
                let step = match yf {
                    Some(yf) => step_info_known_final(&self.t, y, yf, &opts),
                    None => StepInfo::from_samples(&self.t, y, opts),
                };
                DesignMetrics {
                    step,
                    iae: Some(0.5 * self.h * iae),
                    ms,
                }
            }
        }
    }

    fn ms(&self, design: &PidDesign) -> Option<f64> {
        if self.omega.is_empty() {
            return None;
        }
        let g = design.gains;
        let tf = design.filter_time_constant;
        let c_of = |w: f64| {
            let s = Complex64::new(0.0, w);
            let mut c = Complex64::new(g.kp, 0.0) + g.ki / s;
            if g.kd != 0.0 {
                c += g.kd * s / (tf * s + 1.0);
            }
            c
        };
        let s_of = |w: f64, gw: Complex64| 1.0 / (1.0 + c_of(w) * gw).norm();
        let (mut kbest, mut best) = (0, f64::NEG_INFINITY);
        for (k, (&w, &gw)) in self.omega.iter().zip(&self.g_omega).enumerate() {
            let v = s_of(w, gw);
            if v > best {
                best = v;
                kbest = k;
            }
        }
        let lo = self.omega[kbest.saturating_sub(1)];
        let hi = self.omega[(kbest + 1).min(self.omega.len() - 1)];
        let refined = max_on_log_grid(|w| s_of(w, self.plant.freq_response(w)), lo, hi, 3, 25);
        Some(best.max(refined))
    }

    /// Metrics of every design, in order, on the calling thread (one reused buffer).
    ///
    /// # Examples
    /// See the [module documentation](self).
    #[must_use]
    pub fn evaluate(&self, designs: &[PidDesign]) -> Vec<DesignMetrics> {
        let mut y = vec![0.0; self.t.len()];
        designs.iter().map(|d| self.metrics(d, &mut y)).collect()
    }

    /// As [`DesignSweep::evaluate`], spread over rayon's thread pool (feature `parallel`);
    /// the results are identical and in the same order.
    ///
    /// # Examples
    /// ```
    /// use kendali::control::ParallelGains;
    /// use kendali::tuning::{DesignSweep, PidDesign, SweepOptions};
    /// let g = kendali::TransferFunction::new(&[1.0], &[1.0, 2.0, 1.0])?;
    /// let s = DesignSweep::new(&g, SweepOptions { t_final: 20.0, ..SweepOptions::default() })?;
    /// let d: Vec<PidDesign> = (1..=8).map(|k| PidDesign { gains: ParallelGains { kp: k as f64 * 0.2, ki: 0.3, kd: 0.0 }, filter_time_constant: 0.0 }).collect();
    /// assert_eq!(s.evaluate_parallel(&d), s.evaluate(&d));
    /// # Ok::<(), kendali::Error>(())
    /// ```
    #[cfg(feature = "parallel")]
    #[cfg_attr(docsrs, doc(cfg(feature = "parallel")))]
    #[must_use]
    pub fn evaluate_parallel(&self, designs: &[PidDesign]) -> Vec<DesignMetrics> {
        use rayon::prelude::*;
        designs
            .par_iter()
            .map_init(|| vec![0.0; self.t.len()], |y, d| self.metrics(d, y))
            .collect()
    }
}

type Mat = [[f64; MAX_N + 1]; MAX_N + 1];

/// exp(M) of the leading `k × k` block by scaling and squaring with a degree-12 Taylor
/// polynomial (Horner), after scaling to ‖M‖₁ ≤ 1/4.
fn expm(m: &Mat, k: usize) -> Mat {
    let norm = (0..k)
        .map(|j| (0..k).map(|i| m[i][j].abs()).sum::<f64>())
        .fold(0.0, f64::max);
    let mut s = 0;
    if norm > 0.25 {
        s = (norm / 0.25).log2().ceil() as i32;
    }
    let scale = 0.5f64.powi(s);
    let mut x = [[0.0; MAX_N + 1]; MAX_N + 1];
    for i in 0..k {
        for j in 0..k {
            x[i][j] = m[i][j] * scale;
        }
    }
    // Horner: E = I + X/1·(I + X/2·(I + … (I + X/12)))
    let mut e = [[0.0; MAX_N + 1]; MAX_N + 1];
    for (i, row) in e.iter_mut().enumerate().take(k) {
        row[i] = 1.0;
    }
    for d in (1..=12).rev() {
        let inv = 1.0 / d as f64;
        let p = mul(&x, &e, k);
        for i in 0..k {
            for j in 0..k {
                e[i][j] = p[i][j] * inv + if i == j { 1.0 } else { 0.0 };
            }
        }
    }
    for _ in 0..s {
        e = mul(&e, &e, k);
    }
    e
}

fn mul(a: &Mat, b: &Mat, k: usize) -> Mat {
    let mut c = [[0.0; MAX_N + 1]; MAX_N + 1];
    for i in 0..k {
        for l in 0..k {
            let ail = a[i][l];
            for j in 0..k {
                c[i][j] += ail * b[l][j];
            }
        }
    }
    c
}

/// The sample loop z ← Φ·z + Γ (unit step), y = C·z, with N states known at compile time.
///
/// The recursion is latency-bound, so it runs as four interleaved independent chains
/// `z_(k+4) = Φ⁴·z_k + (Φ³ + Φ² + Φ + I)·Γ` started from `z_0 … z_3`: the same samples, four
/// times the instruction-level parallelism.
fn run_fixed<const N: usize>(
    e: &Mat,
    c: &[f64; MAX_PLANT_STATES],
    n: usize,
    y: &mut [f64],
) -> bool {
    let mut phi = [[0.0; N]; N];
    let mut gam = [0.0; N];
    let mut cc = [0.0; N];
    for i in 0..N {
        for j in 0..N {
            phi[i][j] = e[i][j];
        }
        gam[i] = e[i][N];
    }
    cc[..n].copy_from_slice(&c[..n]);
    let step = |m: &[[f64; N]; N], g: &[f64; N], z: &[f64; N]| {
        let mut next = *g;
        for i in 0..N {
            for j in 0..N {
                next[i] += m[i][j] * z[j];
            }
        }
        next
    };
    let out = |z: &[f64; N]| {
        let mut o = 0.0;
        for i in 0..N {
            o += cc[i] * z[i];
        }
        o
    };
    // z_0..z_3 and the four-step map.
    let mut z = [[0.0; N]; 4];
    for k in 1..4 {
        z[k] = step(&phi, &gam, &z[k - 1]);
    }
    let mut phi2 = [[0.0; N]; N];
    let mut phi4 = [[0.0; N]; N];
    for i in 0..N {
        for j in 0..N {
            for l in 0..N {
                phi2[i][j] += phi[i][l] * phi[l][j];
            }
        }
    }
    for i in 0..N {
        for j in 0..N {
            for l in 0..N {
                phi4[i][j] += phi2[i][l] * phi2[l][j];
            }
        }
    }
    // Γ4 = z_4 − Φ⁴·z_0 = z_4 (z_0 = 0).
    let gam4 = step(&phi, &gam, &z[3]);
    let mut chunks = y.chunks_exact_mut(4);
    for chunk in &mut chunks {
        for k in 0..4 {
            chunk[k] = out(&z[k]);
        }
        let (a, b, c2, d) = (
            step(&phi4, &gam4, &z[0]),
            step(&phi4, &gam4, &z[1]),
            step(&phi4, &gam4, &z[2]),
            step(&phi4, &gam4, &z[3]),
        );
        z = [a, b, c2, d];
    }
    for (k, yk) in chunks.into_remainder().iter_mut().enumerate() {
        *yk = out(&z[k]);
    }
    let (lo, hi) = min_max(y);
    lo > -1e12 && hi < 1e12 && y.last().is_some_and(|v| v.is_finite())
}

/// [`StepInfo::from_samples`] in one pass for a known final value `yf` (same definitions;
/// checked against it in the tests).
fn step_info_known_final(t: &[f64], y: &[f64], yf: f64, o: &StepInfoOptions) -> Result<StepInfo> {
    let n = y.len();
    let y0 = o.y_initial.unwrap_or(y[0]);
    let delta = yf - y0;
    let (lo, hi) = o.rise_band;
    if !(0.0 < lo && lo < hi && hi < 1.0)
        || !(o.settling_band > 0.0 && o.settling_band < 1.0)
        || delta == 0.0
    {
        return StepInfo::from_samples(
            t,
            y,
            StepInfoOptions {
                y_final: Some(yf),
                ..*o
            },
        );
    }
    let band = o.settling_band;
    let inv = 1.0 / delta;
    // Short scans in y units: r ≥ l  ⇔  s·(y − y0 − l·Δ) ≥ 0 with s = sign(Δ).
    let sg = delta.signum();
    let crossing = |l: f64| -> Option<(usize, f64)> {
        let level = y0 + l * delta;
        let k = y.iter().position(|&v| sg * (v - level) >= 0.0)?;
        Some(if k == 0 {
            (0, t[0])
        } else {
            let (r0, r1) = ((y[k - 1] - y0) * inv, (y[k] - y0) * inv);
            let f = if r1 != r0 { (l - r0) / (r1 - r0) } else { 1.0 };
            (k, t[k - 1] + f * (t[k] - t[k - 1]))
        })
    };
    let never = Error::NoSteadyState {
        reason: "the response never reaches the rise/delay levels on this record",
    };
    let (_, t_lo) = crossing(lo).ok_or(never.clone())?;
    let (k_hi, t_hi) = crossing(hi).ok_or(never.clone())?;
    let (_, t_50) = crossing(0.5).ok_or(never)?;
    let cross = [t_lo, t_hi, t_50, crossing(1.0).map_or(f64::NAN, |c| c.1)];
    let tol = band * delta.abs();
    let last_out = y.iter().rposition(|&v| (v - yf).abs() > tol);
    let (smin, smax) = min_max(&y[k_hi..]);
    let (pmin, pmax) = min_max(&y[..k_hi]);
    let (ymin, ymax) = (smin.min(pmin), smax.max(pmax));
    let (rmax, rmin) = if sg > 0.0 {
        ((ymax - y0) * inv, (ymin - y0) * inv)
    } else {
        ((ymin - y0) * inv, (ymax - y0) * inv)
    };
    let peak = ymax.abs().max(ymin.abs());
    let kp = y.iter().position(|&v| v.abs() == peak).unwrap_or(0);
    let t0 = t[0];
    let settling_time = match last_out {
        None => Some(0.0),
        Some(k) if k == n - 1 => None,
        Some(k) => {
            let e0 = ((y[k] - y0) * inv - 1.0).abs();
            let e1 = ((y[k + 1] - y0) * inv - 1.0).abs();
            let f = if e0 != e1 {
                (e0 - band) / (e0 - e1)
            } else {
                1.0
            };
            Some(t[k] + f * (t[k + 1] - t[k]) - t0)
        }
    };
    Ok(StepInfo {
        rise_time: cross[1] - cross[0],
        rise_time_0_100: if cross[3].is_nan() {
            None
        } else {
            Some(cross[3] - t0)
        },
        delay_time: cross[2] - t0,
        settling_time,
        settling_min: smin,
        settling_max: smax,
        overshoot: 100.0 * (rmax - 1.0).max(0.0),
        undershoot: 100.0 * (-rmin).max(0.0),
        peak,
        peak_time: t[kp] - t0,
        steady_state: yf,
        initial_value: y0,
        steady_state_error: o.setpoint.map(|s| s - yf),
    })
}

/// (min, max) in four lanes.
fn min_max(y: &[f64]) -> (f64, f64) {
    let mut lo = [f64::INFINITY; 4];
    let mut hi = [f64::NEG_INFINITY; 4];
    let mut chunks = y.chunks_exact(4);
    for c in &mut chunks {
        for k in 0..4 {
            lo[k] = lo[k].min(c[k]);
            hi[k] = hi[k].max(c[k]);
        }
    }
    for &v in chunks.remainder() {
        lo[0] = lo[0].min(v);
        hi[0] = hi[0].max(v);
    }
    (
        lo.iter().copied().fold(f64::INFINITY, f64::min),
        hi.iter().copied().fold(f64::NEG_INFINITY, f64::max),
    )
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn one_pass_step_info_equals_from_samples() {
        let motor = TransferFunction::new(&[0.01], &[0.005, 0.06, 0.1001]).unwrap();
        let sweep = DesignSweep::new(&motor, SweepOptions::default()).unwrap();
        let mut y = vec![0.0; 2001];
        for (kp, ki, kd) in [
            (10.27, 36.95, 0.714),
            (20.0, 164.0, 0.62),
            (6.6, 12.8, 0.86),
            (3.0, 5.0, 0.0),
        ] {
            let d = PidDesign {
                gains: ParallelGains { kp, ki, kd },
                filter_time_constant: kd / (10.0 * kp),
            };
            assert!(sweep.step_response_into(&d, &mut y).unwrap());
            let o = StepInfoOptions {
                y_final: Some(1.0),
                ..StepInfoOptions::default()
            };
            let a = step_info_known_final(sweep.time(), &y, 1.0, &o);
            let b = StepInfo::from_samples(sweep.time(), &y, o);
            assert_eq!(a, b, "Kp {kp}");
        }
    }

    #[test]
    fn expm_matches_nalgebra() {
        let mut m = [[0.0; MAX_N + 1]; MAX_N + 1];
        let vals = [[-3.0, 1.0, 0.5], [0.2, -8.0, 2.0], [0.0, 0.0, 0.0]];
        for i in 0..3 {
            for j in 0..3 {
                m[i][j] = vals[i][j] * 0.7;
            }
        }
        let e = expm(&m, 3);
        let d = nalgebra::DMatrix::from_fn(3, 3, |i, j| vals[i][j] * 0.7).exp();
        for i in 0..3 {
            for j in 0..3 {
                assert!((e[i][j] - d[(i, j)]).abs() < 1e-14, "{i},{j}");
            }
        }
    }
}
