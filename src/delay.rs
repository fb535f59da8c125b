//! Dead time as a first-class part of a model: [`DelayedTransferFunction`] = `G(s)·e^(−L·s)`,
//! and the Padé approximation [`pade`] of `e^(−L·s)`.
//!
//! # Exact simulation of the delay
//! The input is held constant between samples (zero-order hold) on a uniform grid of step `h`,
//! `u(t) = u_k` on `[t_k, t_k + h)`. Write `L = (m + f)·h` with an integer `m ≥ 0` and a
//! fraction `0 ≤ f < 1`. The delayed input `v(t) = u(t − L)` is then piecewise constant too,
//! but its switching instants lie at `t_k + f·h`: on `[t_k, t_k + f·h)` it equals `u_(k−m−1)`
//! and on `[t_k + f·h, t_(k+1))` it equals `u_(k−m)`. Splitting each sample interval there and
//! discretising each piece exactly (`Φ(τ) = e^(Aτ)`, `Γ(τ) = ∫₀^τ e^(As) ds·B`) gives
//!
//! ```text
//! x_(k+1) = Φ(h)·x_k + Φ(h − f·h)·Γ(f·h)·u_(k−m−1) + Γ(h − f·h)·u_(k−m)
//! y_k     = C·x_k + D·v(t_k)
//! ```
//!
//! with a delay line of `m + 1` past inputs (`u_j = 0` for `j < 0`). For a ZOH input this is
//! exact to rounding for any delay, integer or fractional — no Padé approximation, no
//! interpolation. A step applied at `t_0` is such an input.
//!
//! # Frequency response
//! `G(jω)·e^(−jωL)`: the delay keeps the gain and lowers the phase by `ω·L` radians.
//!
//! # Padé approximation
//! The `(n, n)` Padé approximant of `e^(−L·s)` (e.g. Franklin, Powell & Emami-Naeini,
//! *Feedback Control of Dynamic Systems*, §5.6.3; Golub & Van Loan §11.3):
//!
//! ```text
//! e^(−Ls) ≈ Σ c_k·(−Ls)^k / Σ c_k·(Ls)^k,    c_k = (2n − k)!·n! / ((2n)!·k!·(n − k)!)
//! ```
//!
//! | n | approximant |
//! |---|---|
//! | 1 | (1 − Ls/2)/(1 + Ls/2) |
//! | 2 | (1 − Ls/2 + L²s²/12)/(1 + Ls/2 + L²s²/12) |
//! | 3 | (1 − Ls/2 + L²s²/10 − L³s³/120)/(1 + Ls/2 + L²s²/10 + L³s³/120) |
//!
//! It is all-pass (`|·| = 1` on the imaginary axis) and matches the phase `−ωL` to
//! `O(ω^(2n+1))` at low frequency.
//!
//! ```
//! use kendali::delay::{pade, DelayedTransferFunction};
//! use kendali::TransferFunction;
//! let g = DelayedTransferFunction::new(TransferFunction::new(&[1.0], &[1.0, 1.0])?, 0.5)?;
//! let t: Vec<f64> = (0..=300).map(|k| k as f64 * 0.01).collect();
//! let y = g.step_response(&t)?.output(0);
//! assert_eq!(y[50], 0.0);                                 // nothing before t = L
//! assert!((y[150] - (1.0 - (-1.0f64).exp())).abs() < 1e-12); // 1 − e^(−(t − L))
//! let p = pade(0.5, 1)?;                                   // (1 − s/4)/(1 + s/4)
//! assert!((p.num().coeffs()[0] + 1.0).abs() < 1e-15 && (p.den().coeffs()[1] - 4.0).abs() < 1e-12);
//! # Ok::<(), kendali::Error>(())
//! ```

use nalgebra::{DMatrix, DVector};
use num_complex::Complex64;

use crate::{Error, Result, TimeResponse, TransferFunction};

/// A continuous-time transfer function with an input (dead-time) delay: `G(s)·e^(−L·s)`.
///
/// See the [module documentation](self) for how the delay is simulated exactly.
///
/// # Examples
/// ```
/// use kendali::delay::DelayedTransferFunction;
/// use kendali::TransferFunction;
/// let g = DelayedTransferFunction::new(TransferFunction::new(&[2.0], &[3.0, 1.0])?, 0.4)?;
/// let w = 1.5;
/// let h = g.freq_response(w);
/// assert!((h.norm() - 2.0 / (1.0f64 + 9.0 * w * w).sqrt()).abs() < 1e-12);
/// assert!((h.arg() - (-(3.0 * w).atan() - 0.4 * w)).abs() < 1e-12);
/// # Ok::<(), kendali::Error>(())
/// ```
#[derive(Clone, Debug, PartialEq)]
pub struct DelayedTransferFunction {
    tf: TransferFunction,
    delay: f64,
}

/// # Construction
impl DelayedTransferFunction {
    /// `tf·e^(−delay·s)`.
    ///
    /// # Errors
    /// [`Error::WrongTimeDomain`] for a discrete `tf`; [`Error::InvalidParameter`] unless the
    /// delay is finite and ≥ 0.
    ///
    /// # Examples
    /// ```
    /// use kendali::delay::DelayedTransferFunction;
    /// use kendali::TransferFunction;
    /// let g = TransferFunction::new(&[1.0], &[1.0, 1.0])?;
    /// assert!(DelayedTransferFunction::new(g.clone(), -1.0).is_err());
    /// assert_eq!(DelayedTransferFunction::new(g, 0.2)?.delay(), 0.2);
    /// # Ok::<(), kendali::Error>(())
    /// ```
    pub fn new(tf: TransferFunction, delay: f64) -> Result<Self> {
        if tf.is_discrete() {
            return Err(Error::WrongTimeDomain {
                operation: "DelayedTransferFunction::new",
                needed: "continuous",
            });
        }
        if !delay.is_finite() || delay < 0.0 {
            return Err(Error::InvalidParameter {
                name: "delay",
                value: delay,
                reason: "the dead time must be finite and >= 0 (seconds)",
            });
        }
        Ok(Self { tf, delay })
    }

    /// The first-order-plus-dead-time model `K·e^(−L·s)/(T·s + 1)`.
    ///
    /// # Errors
    /// [`Error::InvalidParameter`] for a non-finite or zero gain, `T ≤ 0` or `L < 0`.
    ///
    /// # Examples
    /// ```
    /// let g = kendali::delay::DelayedTransferFunction::fopdt(2.0, 0.5, 4.0)?;
    /// assert_eq!(g.dc_gain(), 2.0);
    /// # Ok::<(), kendali::Error>(())
    /// ```
    pub fn fopdt(gain: f64, dead_time: f64, time_constant: f64) -> Result<Self> {
        if !gain.is_finite() || gain == 0.0 {
            return Err(Error::InvalidParameter {
                name: "gain",
                value: gain,
                reason: "the process gain must be finite and non-zero",
            });
        }
        if !time_constant.is_finite() || time_constant <= 0.0 {
            return Err(Error::InvalidParameter {
                name: "time_constant",
                value: time_constant,
                reason: "the time constant must be finite and > 0",
            });
        }
        Self::new(
            TransferFunction::new(&[gain], &[time_constant, 1.0])?,
            dead_time,
        )
    }

    /// The integrator-plus-dead-time model `Kv·e^(−L·s)/s` (`Kv` = velocity gain, output
    /// units per input unit per second).
    ///
    /// # Errors
    /// [`Error::InvalidParameter`] for a non-finite or zero gain or `L < 0`.
    ///
    /// # Examples
    /// ```
    /// let g = kendali::delay::DelayedTransferFunction::ipdt(0.5, 1.0)?;
    /// let y = g.step_response(&[0.0, 1.0, 2.0, 3.0])?.output(0);
    /// assert_eq!(y, vec![0.0, 0.0, 0.5, 1.0]);
    /// # Ok::<(), kendali::Error>(())
    /// ```
    pub fn ipdt(gain: f64, dead_time: f64) -> Result<Self> {
        if !gain.is_finite() || gain == 0.0 {
            return Err(Error::InvalidParameter {
                name: "gain",
                value: gain,
                reason: "the velocity gain must be finite and non-zero",
            });
        }
        Self::new(TransferFunction::new(&[gain], &[1.0, 0.0])?, dead_time)
    }
}

/// # Analysis
impl DelayedTransferFunction {
    /// The rational part `G(s)`.
    ///
    /// # Examples
    /// ```
    /// let g = kendali::delay::DelayedTransferFunction::fopdt(1.0, 0.5, 2.0)?;
    /// assert_eq!(g.rational().den().coeffs(), &[1.0, 0.5]);
    /// # Ok::<(), kendali::Error>(())
    /// ```
    #[must_use]
    pub fn rational(&self) -> &TransferFunction {
        &self.tf
    }

    /// The dead time `L` in seconds.
    ///
    /// # Examples
    /// ```
    /// assert_eq!(kendali::delay::DelayedTransferFunction::fopdt(1.0, 0.5, 2.0)?.delay(), 0.5);
    /// # Ok::<(), kendali::Error>(())
    /// ```
    #[must_use]
    pub fn delay(&self) -> f64 {
        self.delay
    }

    /// The dc gain `G(0)` (the delay does not change it; ±∞ with an integrator).
    ///
    /// # Examples
    /// ```
    /// assert_eq!(kendali::delay::DelayedTransferFunction::fopdt(3.0, 0.5, 2.0)?.dc_gain(), 3.0);
    /// # Ok::<(), kendali::Error>(())
    /// ```
    #[must_use]
    pub fn dc_gain(&self) -> f64 {
        self.tf.dc_gain()
    }

    /// `G(jω)·e^(−jωL)`.
    ///
    /// # Examples
    /// ```
    /// let g = kendali::delay::DelayedTransferFunction::fopdt(1.0, 1.0, 1.0)?;
    /// let h = g.freq_response(1.0);
    /// assert!((h.arg() - (-std::f64::consts::FRAC_PI_4 - 1.0)).abs() < 1e-12);
    /// # Ok::<(), kendali::Error>(())
    /// ```
    #[must_use]
    pub fn freq_response(&self, omega: f64) -> Complex64 {
        let (s, c) = (omega * self.delay).sin_cos();
        self.tf.freq_response(omega) * Complex64::new(c, -s)
    }

    /// The rational approximation `G(s)·P_n(s)` with the order-`n` Padé approximant of the
    /// delay (see [`pade`]).
    ///
    /// # Errors
    /// As [`pade`] and [`TransferFunction::try_mul`].
    ///
    /// # Examples
    /// ```
    /// let g = kendali::delay::DelayedTransferFunction::fopdt(1.0, 0.2, 1.0)?;
    /// let r = g.pade_approximation(3)?;
    /// assert_eq!(r.order(), 4);
    /// assert!((r.freq_response(0.5) - g.freq_response(0.5)).norm() < 1e-8);
    /// # Ok::<(), kendali::Error>(())
    /// ```
    pub fn pade_approximation(&self, order: usize) -> Result<TransferFunction> {
        self.tf.try_mul(&pade(self.delay, order)?)
    }
}

/// # Time responses
impl DelayedTransferFunction {
    /// The response to a unit step applied at `t[0]`, on a uniform grid, with the delay
    /// simulated exactly (see the [module documentation](self)).
    ///
    /// # Errors
    /// [`Error::EmptyInput`], [`Error::NonFinite`], [`Error::InvalidParameter`] for a grid that
    /// is not uniform and increasing; [`Error::Improper`] for an improper `G`.
    ///
    /// # Examples
    /// ```
    /// // L = 0.25 on a grid of 0.1: a fractional delay of 2.5 samples, still exact.
    /// let g = kendali::delay::DelayedTransferFunction::fopdt(1.0, 0.25, 1.0)?;
    /// let t: Vec<f64> = (0..=20).map(|k| k as f64 * 0.1).collect();
    /// let y = g.step_response(&t)?.output(0);
    /// assert_eq!(y[2], 0.0);
    /// assert!((y[3] - (1.0 - (-0.05f64).exp())).abs() < 1e-14);
    /// # Ok::<(), kendali::Error>(())
    /// ```
    pub fn step_response(&self, t: &[f64]) -> Result<TimeResponse> {
        let u = vec![1.0; t.len()];
        self.forced_response(t, &u)
    }

    /// The response to the input samples `u` held constant between samples (ZOH), from rest,
    /// with the delay simulated exactly.
    ///
    /// # Errors
    /// As [`DelayedTransferFunction::step_response`]; [`Error::DimensionMismatch`] when `u`
    /// and `t` differ in length.
    ///
    /// # Examples
    /// ```
    /// // A pure delay of 0.3 s on a 0.1 s grid: the input comes out three samples later.
    /// let g = kendali::delay::DelayedTransferFunction::new(kendali::TransferFunction::gain(1.0), 0.3)?;
    /// let y = g.forced_response(&[0.0, 0.1, 0.2, 0.3, 0.4], &[1.0, 2.0, 3.0, 4.0, 5.0])?.output(0);
    /// assert_eq!(y, vec![0.0, 0.0, 0.0, 1.0, 2.0]);
    /// # Ok::<(), kendali::Error>(())
    /// ```
    pub fn forced_response(&self, t: &[f64], u: &[f64]) -> Result<TimeResponse> {
        Ok(TimeResponse::single_output(t, self.forced_samples(t, u)?))
    }

    /// [`DelayedTransferFunction::forced_response`]'s output samples.
    pub(crate) fn forced_samples(&self, t: &[f64], u: &[f64]) -> Result<Vec<f64>> {
        if t.len() != u.len() {
            return Err(Error::DimensionMismatch {
                what: "t and u",
                expected: (t.len(), 1),
                found: (u.len(), 1),
            });
        }
        let h = uniform_step(t)?;
        crate::error::check_finite("input", u)?;
        let mut sim = DelaySimulator::new(&self.tf, self.delay, h)?;
        Ok(u.iter().map(|&uk| sim.step(uk)).collect())
    }
}

/// Most internal steps [`DelayedTransferFunction::feedback_step_response`] takes (a bound
/// on its run time; its memory is one delay's worth of steps plus the outputs).
pub const MAX_FEEDBACK_STEPS: usize = 20_000_000;

impl DelayedTransferFunction {
    /// The unit-step response y(t) of the unity negative-feedback loop around this loop
    /// transfer function, y = L/(1 + L)·r with L = G(s)·e^(−sτ), on a uniform grid `t`
    /// (the step applied at `t[0]`), simulating the delay differential equation directly.
    ///
    /// # Method
    /// With G = C(sI − A)⁻¹B + D: ẋ = A·x + B·v, v(t) = e(t − τ), e = 1 − y, y = C·x + D·v.
    /// The delayed error v is known from the history, so the loop is stepped with an internal
    /// step h = τ/M (M an integer, h ≤ Δt/4 and ≤ τ/64) that puts the breakpoints t = kτ
    /// (where e jumps when D ≠ 0, and at t = 0) on the grid; between grid points v is
    /// interpolated linearly from one-sided limits and propagated by the exact first-order-
    /// hold matrices (one matrix exponential of the Van Loan block [[A, B, 0], [0, 0, I/h],
    /// [0, 0, 0]]·h). The result is second-order accurate, ~(h/T)² relative for the fastest
    /// time constant T; outputs between internal points are interpolated linearly.
    ///
    /// # Errors
    /// [`Error::Improper`] for an improper G; the grid errors of
    /// [`DelayedTransferFunction::step_response`]; [`Error::TooLarge`] when the horizon needs
    /// more than [`MAX_FEEDBACK_STEPS`] internal steps; [`Error::NonFiniteState`] if the loop
    /// diverges past the f64 range.
    ///
    /// # Examples
    /// ```
    /// // K·e^(−τs)/(Ts + 1): on [τ, 2τ) the loop is still open, y = K(1 − e^(−(t−τ)/T)).
    /// let g = kendali::delay::DelayedTransferFunction::fopdt(0.5, 1.0, 2.0)?;
    /// let t: Vec<f64> = (0..=300).map(|k| k as f64 * 0.01).collect();
    /// let y = g.feedback_step_response(&t)?.output(0);
    /// assert_eq!(y[50], 0.0);
    /// assert!((y[150] - 0.5 * (1.0 - (-0.25f64).exp())).abs() < 1e-9);
    /// # Ok::<(), kendali::Error>(())
    /// ```
    pub fn feedback_step_response(&self, t: &[f64]) -> Result<TimeResponse> {
        Ok(TimeResponse::single_output(
            t,
            self.feedback_step_samples(t)?,
        ))
    }

    /// [`DelayedTransferFunction::feedback_step_response`]'s output samples.
    pub(crate) fn feedback_step_samples(&self, t: &[f64]) -> Result<Vec<f64>> {
        let dt = uniform_step(t)?;
        if !self.tf.is_proper() {
            return Err(Error::Improper {
                operation: "feedback_step_response",
                num_degree: self.tf.num().degree(),
                den_degree: self.tf.den().degree(),
            });
        }
        if self.delay == 0.0 {
            let cl = self.tf.feedback_unity()?;
            let t0: Vec<f64> = t.iter().map(|&v| v - t[0]).collect();
            return Ok(cl.step_response(&t0)?.output(0));
        }
        let tau = self.delay;
        let horizon = t[t.len() - 1] - t[0];
        let per_tau = ((4.0 * tau / dt).ceil()).max(64.0);
        let steps = (horizon / tau * per_tau).ceil() + 1.0;
        if !(steps.is_finite() && per_tau <= MAX_FEEDBACK_STEPS as f64)
            || steps > MAX_FEEDBACK_STEPS as f64
        {
            return Err(Error::TooLarge {
                what: "internal steps of feedback_step_response (horizon/τ·M)",
                requested: if steps.is_finite() {
                    steps as usize
                } else {
                    usize::MAX
                },
                limit: MAX_FEEDBACK_STEPS,
            });
        }
        let m = per_tau as usize;
        let h = tau / m as f64;
        let total = steps as usize;
        let ss = self.tf.to_state_space()?;
        let n = ss.states();
        let (a, b) = (ss.a(), ss.b());
        let c = ss.c().row(0).transpose();
        let d = ss.d()[(0, 0)];
        // Van Loan: expm([[A, B, 0], [0, 0, 1/h], [0, 0, 0]]·h) = [[Φ, Γ1, Γ2], [0, 1, 1], …]
        let mut big = DMatrix::zeros(n + 2, n + 2);
        big.view_mut((0, 0), (n, n)).copy_from(&(a * h));
        big.view_mut((0, n), (n, 1)).copy_from(&(b * h));
        big[(n, n + 1)] = 1.0;
        let e = crate::linalg::expm(&big)?;
        let phi = e.view((0, 0), (n, n)).into_owned();
        let g1 = e.view((0, n), (n, 1)).column(0).into_owned();
        let g2 = e.view((0, n + 1), (n, 1)).column(0).into_owned();
        // One-sided limits of the error at the internal grid points, e⁻ (left) and e⁺
        // (right), for the last delay's worth of points only: a ring of m + 1 (step k reads
        // k − m and k − m + 1 and writes k). The outputs are interpolated as the loop passes
        // them, so memory is O(m + outputs), not O(internal steps).
        let ring = m + 1;
        let mut e_minus = vec![0.0; ring];
        let mut e_plus = vec![0.0; ring];
        let hist = |v: &[f64], j: isize| {
            if j < 0 {
                0.0
            } else {
                v[j as usize % ring]
            }
        };
        let mut out = Vec::with_capacity(t.len());
        let mut next = 0; // the next output sample to produce
        let mut y_prev = 0.0; // y(t_(k−1)⁺)
        let mut x = DVector::zeros(n);
        let mut tmp = DVector::zeros(n);
        for k in 0..=total {
            let j = k as isize - m as isize;
            let (v_minus, v_plus) = (hist(&e_minus, j), hist(&e_plus, j));
            let cx = c.dot(&x);
            let (ym, yp) = (cx + d * v_minus, cx + d * v_plus);
            if !yp.is_finite() {
                return Err(Error::NonFiniteState {
                    t: t[0] + k as f64 * h,
                });
            }
            // outputs on [t_(k−1), t_k): y is continuous there (it jumps only at grid points,
            // by D·Δv), from y(t_(k−1)⁺) to the left limit y(t_k⁻) = C·x + D·v⁻
            if k > 0 {
                while next < t.len() {
                    let s = (t[next] - t[0]) / h;
                    if s >= k as f64 {
                        break;
                    }
                    let f = s - (k - 1) as f64;
                    out.push(y_prev + f * (ym - y_prev));
                    next += 1;
                }
            }
            // r = 1 from t = 0⁺ on
            e_minus[k % ring] = if k == 0 { 0.0 } else { 1.0 - ym };
            e_plus[k % ring] = 1.0 - yp;
            y_prev = yp;
            if k == total {
                break;
            }
            // v on [t_k, t_k+1]: from e⁺ at j to e⁻ at j + 1
            let v0 = v_plus;
            let v1 = hist(&e_minus, j + 1);
            phi.mul_to(&x, &mut tmp);
            tmp.axpy(v0, &g1, 1.0);
            tmp.axpy(v1 - v0, &g2, 1.0);
            std::mem::swap(&mut x, &mut tmp);
        }
        // samples at or past the last internal point
        out.resize(t.len(), y_prev);
        Ok(out)
    }
}

/// The uniform step of a grid (1 for a single sample).
pub(crate) fn uniform_step(t: &[f64]) -> Result<f64> {
    if t.is_empty() {
        return Err(Error::EmptyInput { what: "time grid" });
    }
    crate::error::check_finite("time grid", t)?;
    if t.len() == 1 {
        return Ok(1.0);
    }
    let h = (t[t.len() - 1] - t[0]) / (t.len() - 1) as f64;
    if h <= 0.0 {
        return Err(Error::InvalidParameter {
            name: "time grid spacing",
            value: h,
            reason: "the time grid must be strictly increasing",
        });
    }
    for w in t.windows(2) {
        if ((w[1] - w[0]) - h).abs() > 1e-6 * h {
            return Err(Error::InvalidParameter {
                name: "time grid step",
                value: w[1] - w[0],
                reason: "the time grid must be uniform (use response::linspace)",
            });
        }
    }
    Ok(h)
}

/// Sample-by-sample simulator of `G(s)·e^(−Ls)` under a ZOH input of step `h` (exact, see the
/// module docs). `step(u_k)` returns `y_k` and advances to `k + 1`.
pub(crate) struct DelaySimulator {
    phi: DMatrix<f64>,
    g1: DVector<f64>,
    g2: DVector<f64>,
    c: DVector<f64>,
    d: f64,
    x: DVector<f64>,
    tmp: DVector<f64>,
    /// Past inputs, ring buffer of length m + 2: line[(head − j) mod len] = u_(k−j).
    line: Vec<f64>,
    head: usize,
    m: usize,
    fractional: bool,
}

impl DelaySimulator {
    pub(crate) fn new(tf: &TransferFunction, delay: f64, h: f64) -> Result<Self> {
        let ss = tf.to_state_space()?;
        let n = ss.states();
        let ratio = delay / h;
        // Snap ratios within rounding of an integer to it, so L = 3h is an integer delay.
        let rounded = ratio.round();
        let ratio = if (ratio - rounded).abs() < 1e-9 * ratio.max(1.0) {
            rounded
        } else {
            ratio
        };
        let m = ratio.floor() as usize;
        let f = ratio - m as f64;
        let fractional = f > 0.0;
        let (phi, g1, g2) = if n == 0 {
            (DMatrix::zeros(0, 0), DVector::zeros(0), DVector::zeros(0))
        } else {
            let (phi, gam) = crate::state_space::zoh_matrices(ss.a(), ss.b(), h)?;
            if fractional {
                let tau = f * h;
                let (_, gam_a) = crate::state_space::zoh_matrices(ss.a(), ss.b(), tau)?;
                let (phi_b, gam_b) = crate::state_space::zoh_matrices(ss.a(), ss.b(), h - tau)?;
                (
                    phi,
                    (&phi_b * &gam_a).column(0).into_owned(),
                    gam_b.column(0).into_owned(),
                )
            } else {
                (phi, DVector::zeros(n), gam.column(0).into_owned())
            }
        };
        Ok(Self {
            phi,
            g1,
            g2,
            c: ss.c().row(0).transpose(),
            d: ss.d()[(0, 0)],
            x: DVector::zeros(n),
            tmp: DVector::zeros(n),
            line: vec![0.0; m + 2],
            head: 0,
            m,
            fractional,
        })
    }

    /// u_(k−j) from the line (0 before the start).
    #[inline]
    fn past(&self, j: usize) -> f64 {
        let len = self.line.len();
        self.line[(self.head + len - j) % len]
    }

    /// Feeds u_k, returns y_k, advances the state to k + 1.
    pub(crate) fn step(&mut self, u: f64) -> f64 {
        let len = self.line.len();
        self.head = (self.head + 1) % len;
        self.line[self.head] = u;
        let u_m = self.past(self.m);
        let u_m1 = self.past(self.m + 1);
        let v_now = if self.fractional { u_m1 } else { u_m };
        let y = self.c.dot(&self.x) + self.d * v_now;
        self.phi.mul_to(&self.x, &mut self.tmp);
        if self.fractional {
            self.tmp.axpy(u_m1, &self.g1, 1.0);
        }
        self.tmp.axpy(u_m, &self.g2, 1.0);
        std::mem::swap(&mut self.x, &mut self.tmp);
        y
    }
}

/// The `(order, order)` Padé approximant of `e^(−delay·s)` as a transfer function (monic
/// denominator); see the [module documentation](self) for the coefficient formula and table.
///
/// `delay = 0` or `order = 0` give the gain 1.
///
/// # Errors
/// [`Error::InvalidParameter`] for a negative or non-finite delay, or an order above 20 (the
/// coefficients then span more than the double range can hold usefully).
///
/// # Examples
/// ```
/// use kendali::delay::pade;
/// // Order 2 with L = 1: (s² − 6s + 12)/(s² + 6s + 12) after dividing by L²/12.
/// let p = pade(1.0, 2)?;
/// assert_eq!(p.num().coeffs(), &[1.0, -6.0, 12.0]);
/// assert_eq!(p.den().coeffs(), &[1.0, 6.0, 12.0]);
/// assert!((p.freq_response(3.0).norm() - 1.0).abs() < 1e-14);   // all-pass
/// # Ok::<(), kendali::Error>(())
/// ```
pub fn pade(delay: f64, order: usize) -> Result<TransferFunction> {
    if !delay.is_finite() || delay < 0.0 {
        return Err(Error::InvalidParameter {
            name: "delay",
            value: delay,
            reason: "the dead time must be finite and >= 0",
        });
    }
    if order > 20 {
        return Err(Error::InvalidParameter {
            name: "order",
            value: order as f64,
            reason: "use a Padé order of at most 20",
        });
    }
    if delay == 0.0 || order == 0 {
        return Ok(TransferFunction::gain(1.0));
    }
    let n = order;
    // c_k·L^k in ascending powers of s, c_0 = 1, c_(k+1) = c_k·(n − k)/((2n − k)(k + 1)).
    let mut asc = Vec::with_capacity(n + 1);
    let mut c = 1.0;
    let mut lk = 1.0;
    for k in 0..=n {
        asc.push(c * lk);
        c *= (n - k) as f64 / (((2 * n - k) * (k + 1)) as f64);
        lk *= delay;
    }
    let den: Vec<f64> = asc.iter().rev().copied().collect();
    let num: Vec<f64> = asc
        .iter()
        .enumerate()
        .rev()
        .map(|(k, &a)| if k % 2 == 1 { -a } else { a })
        .collect();
    TransferFunction::new(&num, &den)
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn pade_order_three_matches_the_table() {
        // (1 − s/2 + s²/10 − s³/120)/(1 + s/2 + s²/10 + s³/120), monic: ×120.
        let p = pade(1.0, 3).unwrap();
        let expect_den = [1.0, 12.0, 60.0, 120.0];
        for (a, b) in p.den().coeffs().iter().zip(expect_den) {
            assert!((a - b).abs() < 1e-12, "{a} vs {b}");
        }
        let expect_num = [-1.0, 12.0, -60.0, 120.0];
        for (a, b) in p.num().coeffs().iter().zip(expect_num) {
            assert!((a - b).abs() < 1e-12, "{a} vs {b}");
        }
    }

    #[test]
    fn integer_and_fractional_delays_on_the_grid() {
        let g = TransferFunction::new(&[1.0], &[1.0, 1.0]).unwrap();
        let h = 0.01;
        for delay in [0.0, 0.05, 0.053, 0.1234] {
            let mut sim = DelaySimulator::new(&g, delay, h).unwrap();
            for k in 0..300 {
                let y = sim.step(1.0);
                let t = k as f64 * h;
                let exact = if t > delay {
                    1.0 - (-(t - delay)).exp()
                } else {
                    0.0
                };
                assert!((y - exact).abs() < 1e-13, "L={delay} k={k}: {y} vs {exact}");
            }
        }
    }
}
