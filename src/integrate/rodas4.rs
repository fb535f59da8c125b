//! Rodas4: an adaptive, L-stable Rosenbrock method of order 4 (embedded order 3) for stiff
//! systems.
//!
//! # Formula
//! A Rosenbrock method replaces the Newton iterations of an implicit Runge–Kutta method by one
//! linear solve per stage with the matrix `W = I/(γh) − J`, J = ∂f/∂x at the step start
//! (Hairer & Wanner, *Solving ODEs II*, 2nd ed., §IV.7, in the form (7.25) with the stage
//! unknowns scaled by h). For stage i = 1…6:
//! `W·k_i = f(t + c_i h, x + Σ_j a_ij k_j) + Σ_j (c_ij/h)·k_j + h·d_i·∂f/∂t`,
//! and the solution is `x₁ = x + Σ a_6j k_j + k₆`, with `k₆` itself the error estimate
//! (stiffly accurate: the last two stages are the embedded and the main solution).
//!
//! Coefficients: RODAS, `METH = 1`, from `rodas.f` by E. Hairer and G. Wanner (the code
//! accompanying *Solving ODEs II*; subroutine `ROCOE`), `γ = 1/4`, with its third-order dense
//! output `x(t₀ + θh) = (1−θ)x₀ + θ(x₁ + (1−θ)(r₃ + θ r₄))`, `r₃ = Σ d_2j k_j`, `r₄ = Σ d_3j k_j`.
//!
//! Step sizes: Gustafsson's predictive controller as in `rodas.f` (exponent 1/4, safety 0.9,
//! step ratio in [1/6, 5]). The Jacobian comes from [`OdeSystem::jacobian`] once per accepted
//! step (it is reused after a rejection); the method's order assumes it is exact, so give the
//! exact Jacobian where you can. ∂f/∂t is a forward difference unless
//! [`OdeSystem::is_autonomous`] is true.
//!
//! Cost per step: one Jacobian, one LU decomposition of the n×n matrix W (nalgebra `LU`, which
//! owns a fresh copy of W: one n×n allocation per decomposition), six `rhs` calls, six
//! triangular solves.
//!
//! # Example
//! The Prothero–Robinson problem x' = λ(x − sin t) + cos t with λ = −10⁶ has the smooth solution
//! x = sin t next to a mode of time constant 1 µs; with the exact Jacobian J = λ, Rodas4 follows
//! the smooth solution with steps far above the explicit stability limit |hλ| ≲ 3.
//! ```rust
//! use kendali::integrate::{OdeSystem, Rodas4, Rodas4Options};
//! use nalgebra::DMatrix;
//! struct ProtheroRobinson;
//! impl OdeSystem for ProtheroRobinson {
//!     fn dimension(&self) -> usize { 1 }
//!     fn rhs(&self, t: f64, x: &[f64], dx: &mut [f64]) { dx[0] = -1e6 * (x[0] - t.sin()) + t.cos(); }
//!     fn jacobian(&self, _t: f64, _x: &[f64], jac: &mut DMatrix<f64>) { jac[(0, 0)] = -1e6; }
//! }
//! let opts = Rodas4Options { rtol: 1e-8.into(), atol: 1e-10.into(), ..Default::default() };
//! let mut solver = Rodas4::new(opts)?;
//! let mut x = [0.0];
//! solver.advance(&ProtheroRobinson, 0.0, &mut x, 10.0)?;
//! assert!((x[0] - 10f64.sin()).abs() < 1e-8);
//! assert!(solver.stats().accepted_steps < 1000);
//! # Ok::<(), kendali::Error>(())
//! ```

// The coefficients below keep all the digits printed in rodas.f.
#![allow(clippy::excessive_precision)]

use nalgebra::{DMatrix, DVectorViewMut, LU};

use super::dopri5::ignore_length;
use super::{
    check_dimension, check_initial, check_span, drive_at_times, drive_events, drive_steps,
    error_norm, initial_step, Adaptive, DenseStep, Event, Flow, IntegrationStats, Observer,
    OdeSystem, Solution, StateVector, Tolerance,
};
use crate::{Error, Result};

// RODAS (METH = 1) coefficients, from ROCOE in Hairer & Wanner's rodas.f (digits as printed there).
const GAMMA: f64 = 0.25;
const C2: f64 = 0.386;
const C3: f64 = 0.21;
const C4: f64 = 0.63;
const D1: f64 = 0.25;
const D2: f64 = -0.1043;
const D3: f64 = 0.1035;
const D4: f64 = -0.03620000000000023;
const A21: f64 = 1.544;
const A31: f64 = 0.9466785280815826;
const A32: f64 = 0.2557011698983284;
const A41: f64 = 3.314825187068521;
const A42: f64 = 2.896124015972201;
const A43: f64 = 0.9986419139977817;
const A51: f64 = 1.221224509226641;
const A52: f64 = 6.019134481288629;
const A53: f64 = 12.53708332932087;
const A54: f64 = -0.6878860361058950;
const C21: f64 = -5.6688;
const C31: f64 = -2.430093356833875;
const C32: f64 = -0.2063599157091915;
const C41: f64 = -0.1073529058151375;
const C42: f64 = -9.594562251023355;
const C43: f64 = -20.47028614809616;
const C51: f64 = 7.496443313967647;
const C52: f64 = -10.24680431464352;
const C53: f64 = -33.99990352819905;
const C54: f64 = 11.70890893206160;
const C61: f64 = 8.083246795921522;
const C62: f64 = -7.981132988064893;
const C63: f64 = -31.52159432874371;
const C64: f64 = 16.31930543123136;
const C65: f64 = -6.058818238834054;
const D21: f64 = 10.12623508344586;
const D22: f64 = -7.487995877610167;
const D23: f64 = -34.80091861555747;
const D24: f64 = -7.992771707568823;
const D25: f64 = 1.025137723295662;
const D31: f64 = -0.6762803392801253;
const D32: f64 = 6.087714651680015;
const D33: f64 = 16.43084320892478;
const D34: f64 = 24.76722511418386;
const D35: f64 = -6.594389125716872;

// Step-size controller of rodas.f.
const SAFETY: f64 = 0.9;
const FAC_MAX: f64 = 5.0; // h_new/h ≤ 6 … written as 1/fac with fac ≥ 1/6
const FAC_MIN_INV: f64 = 1.0 / 6.0;

/// Options of [`Rodas4`]. Construct with struct-update syntax from [`Default`].
///
/// # Examples
/// ```
/// use kendali::integrate::Rodas4Options;
/// let o = Rodas4Options { rtol: 1e-8.into(), ..Default::default() };
/// assert_eq!(o.max_steps, 100_000);
/// ```
#[derive(Debug, Clone, PartialEq)]
pub struct Rodas4Options {
    /// Relative tolerance (scalar or per component), > 0. Default 1e-6.
    pub rtol: Tolerance,
    /// Absolute tolerance (scalar or per component), ≥ 0. Default 1e-9.
    pub atol: Tolerance,
    /// First step size; `None` (default) chooses it by Hairer's algorithm.
    pub h_init: Option<f64>,
    /// Largest step size, > 0. Default ∞.
    pub h_max: f64,
    /// Budget of attempted steps per call (checked at once against `h_max`). Default 100 000.
    pub max_steps: usize,
}

impl Default for Rodas4Options {
    fn default() -> Self {
        Self {
            rtol: Tolerance::Scalar(1e-6),
            atol: Tolerance::Scalar(1e-9),
            h_init: None,
            h_max: f64::INFINITY,
            max_steps: 100_000,
        }
    }
}

/// Adaptive Rosenbrock method Rodas4 for stiff systems (see the [module docs](self)).
///
/// # Examples
/// ```
/// use kendali::integrate::{ClosureSystem, Rodas4, Rodas4Options};
/// // A stiff linear system: a fast mode (−10⁶) next to a slow one (−1).
/// let sys = ClosureSystem::new(2, |_t, x: &[f64], dx: &mut [f64]| {
///     dx[0] = -1e6 * (x[0] - x[1]);
///     dx[1] = -x[1];
/// });
/// let mut solver = Rodas4::new(Rodas4Options { rtol: 1e-8.into(), atol: 1e-10.into(), ..Default::default() })?;
/// let mut x = vec![0.0, 1.0];
/// solver.advance(&sys, 0.0, &mut x, 10.0)?;
/// assert!((x[1] - (-10.0f64).exp()).abs() < 1e-9);
/// // An explicit method would need ~10⁷ steps here (stability bound |hλ| ≲ 3 with λ = −10⁶).
/// assert!(solver.stats().accepted_steps < 1000);
/// # Ok::<(), kendali::Error>(())
/// ```
#[derive(Debug, Clone)]
pub struct Rodas4<S> {
    options: Rodas4Options,
    k: [S; 6],
    f0: S,
    dfdt: S,
    dy: S,
    ytmp: S,
    y1: S,
    cont: [S; 4],
    jac: DMatrix<f64>,
    w: DMatrix<f64>,
    stats: IntegrationStats,
}

struct Dense<'a, S> {
    cont: &'a [S; 4],
    t_old: f64,
    h: f64,
}

impl<S: StateVector> DenseStep for Dense<'_, S> {
    fn interval(&self) -> (f64, f64) {
        (self.t_old, self.t_old + self.h)
    }
    fn state_at(&self, t: f64, out: &mut [f64]) {
        let s = (t - self.t_old) / self.h;
        let s1 = 1.0 - s;
        let [c1, c2, c3, c4] = self.cont;
        let (c1, c2, c3, c4) = (c1.as_slice(), c2.as_slice(), c3.as_slice(), c4.as_slice());
        for i in 0..out.len() {
            out[i] = c1[i] * s1 + s * (c2[i] + s1 * (c3[i] + s * c4[i]));
        }
    }
}

/// Solves `lu · v = v` in place; false if singular.
fn solve(lu: &LU<f64, nalgebra::Dyn, nalgebra::Dyn>, v: &mut [f64]) -> bool {
    let n = v.len();
    let mut view = DVectorViewMut::from_slice(v, n);
    lu.solve_mut(&mut view)
}

impl<S: StateVector> Rodas4<S> {
    /// # Construction
    ///
    /// A solver with the given options.
    ///
    /// # Errors
    /// [`Error::InvalidParameter`] naming the first option out of range.
    ///
    /// # Examples
    /// ```
    /// use kendali::integrate::{Rodas4, Rodas4Options};
    /// assert!(Rodas4::<Vec<f64>>::new(Rodas4Options { max_steps: 0, ..Default::default() }).is_err());
    /// ```
    pub fn new(options: Rodas4Options) -> Result<Self> {
        let bad = |name, value, reason| {
            Err(Error::InvalidParameter {
                name,
                value,
                reason,
            })
        };
        if let Some(h) = options.h_init {
            if !(h.is_finite() && h > 0.0) {
                return bad("h_init", h, "the initial step must be finite and positive");
            }
        }
        if options.h_max.is_nan() || options.h_max <= 0.0 {
            return bad(
                "h_max",
                options.h_max,
                "the maximum step must be positive (may be infinite)",
            );
        }
        if options.max_steps == 0 {
            return bad("max_steps", 0.0, "allow at least one step");
        }
        options
            .rtol
            .validate("rtol", usize::MAX, false)
            .or_else(ignore_length)?;
        options
            .atol
            .validate("atol", usize::MAX, true)
            .or_else(ignore_length)?;
        let z = || S::zeros(0);
        Ok(Self {
            options,
            k: [z(), z(), z(), z(), z(), z()],
            f0: z(),
            dfdt: z(),
            dy: z(),
            ytmp: z(),
            y1: z(),
            cont: [z(), z(), z(), z()],
            jac: DMatrix::zeros(0, 0),
            w: DMatrix::zeros(0, 0),
            stats: IntegrationStats::default(),
        })
    }

    /// The options in use.
    ///
    /// # Examples
    /// ```
    /// use kendali::integrate::{Rodas4, Rodas4Options};
    /// let s = Rodas4::<[f64; 2]>::new(Rodas4Options::default())?;
    /// assert_eq!(s.options().h_init, None);
    /// # Ok::<(), kendali::Error>(())
    /// ```
    #[must_use]
    pub fn options(&self) -> &Rodas4Options {
        &self.options
    }

    /// Work counters of the last call, also when it failed.
    ///
    /// # Examples
    /// ```
    /// use kendali::integrate::{ClosureSystem, Rodas4, Rodas4Options};
    /// let sys = ClosureSystem::new(1, |_t, x: &[f64], dx: &mut [f64]| dx[0] = -x[0]);
    /// let mut s = Rodas4::new(Rodas4Options::default())?;
    /// s.advance(&sys, 0.0, &mut [1.0], 1.0)?;
    /// let st = s.stats();
    /// assert_eq!(st.lu_decompositions, st.steps());
    /// assert_eq!(st.jacobian_evaluations, st.accepted_steps);
    /// # Ok::<(), kendali::Error>(())
    /// ```
    #[must_use]
    pub fn stats(&self) -> IntegrationStats {
        self.stats
    }

    /// # Integration
    ///
    /// Integrates `x` in place from `t0` to `t_end`, with no output on the way.
    ///
    /// # Errors
    /// - [`Error::InvalidParameter`] for a non-finite `t0`/`t_end` or `t_end < t0`;
    /// - [`Error::DimensionMismatch`] if `x` or a per-component tolerance does not have
    ///   `sys.dimension()` entries; [`Error::NonFinite`] if `x` is not finite;
    /// - [`Error::NonFiniteState`], [`Error::StepSizeUnderflow`] (also after repeated singular
    ///   stage matrices), [`Error::MaxStepsReached`] with the time reached (then `x` holds the
    ///   state there; at once when `h_max · max_steps` cannot cover the span);
    /// - [`Error::ModelNonFinite`] when the model returns NaN/∞ (derivative or Jacobian) from a
    ///   finite state for every step size tried.
    ///
    /// # Examples
    /// ```
    /// use kendali::integrate::{ClosureSystem, Rodas4, Rodas4Options};
    /// let sys = ClosureSystem::new(1, |t, _x: &[f64], dx: &mut [f64]| dx[0] = t.cos());
    /// let mut x = [0.0];
    /// Rodas4::new(Rodas4Options { rtol: 1e-9.into(), atol: 1e-12.into(), ..Default::default() })?
    ///     .advance(&sys, 0.0, &mut x, 2.0)?;
    /// assert!((x[0] - 2.0f64.sin()).abs() < 1e-8);
    /// # Ok::<(), kendali::Error>(())
    /// ```
    pub fn advance<T: OdeSystem + ?Sized>(
        &mut self,
        sys: &T,
        t0: f64,
        x: &mut S,
        t_end: f64,
    ) -> Result<()> {
        self.run(sys, t0, x, t_end, &mut |_, _| Flow::Continue)
            .map(|_| ())
    }

    /// Integrates from `(t0, x0)` to `t_end`, recording the state after every accepted step.
    ///
    /// # Errors
    /// As [`advance`](Rodas4::advance).
    ///
    /// # Examples
    /// ```
    /// use kendali::integrate::{ClosureSystem, Rodas4, Rodas4Options};
    /// let sys = ClosureSystem::new(1, |_t, x: &[f64], dx: &mut [f64]| dx[0] = -1e4 * (x[0] - 1.0));
    /// let sol = Rodas4::new(Rodas4Options::default())?.integrate(&sys, 0.0, &[0.0], 1.0)?;
    /// assert!((sol.states().last().unwrap()[0] - 1.0).abs() < 1e-8);
    /// # Ok::<(), kendali::Error>(())
    /// ```
    pub fn integrate<T: OdeSystem + ?Sized>(
        &mut self,
        sys: &T,
        t0: f64,
        x0: &S,
        t_end: f64,
    ) -> Result<Solution<S>> {
        drive_steps(self, sys, t0, x0, t_end)
    }

    /// Integrates from `(t0, x0)` and returns the state at each of `times` from the dense output.
    ///
    /// # Errors
    /// As [`advance`](Rodas4::advance), plus [`Error::EmptyInput`] / [`Error::InvalidParameter`]
    /// for empty or invalid `times`.
    ///
    /// # Examples
    /// ```
    /// use kendali::integrate::{ClosureSystem, Rodas4, Rodas4Options};
    /// let sys = ClosureSystem::new(1, |_t, x: &[f64], dx: &mut [f64]| dx[0] = -x[0]);
    /// let opts = Rodas4Options { rtol: 1e-8.into(), atol: 1e-10.into(), ..Default::default() };
    /// let sol = Rodas4::new(opts)?.integrate_at(&sys, 0.0, &[1.0], &[0.25, 0.5, 1.0])?;
    /// assert!((sol.states()[1][0] - (-0.5f64).exp()).abs() < 1e-6);
    /// # Ok::<(), kendali::Error>(())
    /// ```
    pub fn integrate_at<T: OdeSystem + ?Sized>(
        &mut self,
        sys: &T,
        t0: f64,
        x0: &S,
        times: &[f64],
    ) -> Result<Solution<S>> {
        drive_at_times(self, sys, t0, x0, times)
    }

    /// Integrates from `(t0, x0)` to `t_end`, watching the `events` (see
    /// [`Dopri5::integrate_with_events`](super::Dopri5::integrate_with_events); crossings are
    /// located on Rodas4's third-order dense output).
    ///
    /// # Errors
    /// As [`advance`](Rodas4::advance), plus [`Error::InvalidParameter`] for a bad event tolerance.
    ///
    /// # Examples
    /// ```
    /// use kendali::integrate::{ClosureSystem, Event, Rodas4, Rodas4Options};
    /// let sys = ClosureSystem::new(1, |_t, x: &[f64], dx: &mut [f64]| dx[0] = -x[0]);
    /// let events = [Event::new(|_t, x: &[f64]| x[0] - 0.5)];
    /// let opts = Rodas4Options { rtol: 1e-10.into(), atol: 1e-12.into(), ..Default::default() };
    /// let sol = Rodas4::new(opts)?.integrate_with_events(&sys, 0.0, &[1.0], 5.0, &events)?;
    /// assert!((sol.events()[0].t - 2f64.ln()).abs() < 1e-8);
    /// # Ok::<(), kendali::Error>(())
    /// ```
    pub fn integrate_with_events<T: OdeSystem + ?Sized>(
        &mut self,
        sys: &T,
        t0: f64,
        x0: &S,
        t_end: f64,
        events: &[Event<'_>],
    ) -> Result<Solution<S>> {
        drive_events(self, sys, t0, x0, t_end, events)
    }
}

impl<S: StateVector> Adaptive<S> for Rodas4<S> {
    fn stats(&self) -> IntegrationStats {
        self.stats
    }

    fn run<T: OdeSystem + ?Sized>(
        &mut self,
        sys: &T,
        t0: f64,
        x: &mut S,
        t_end: f64,
        observe: Observer<'_, S>,
    ) -> Result<f64> {
        self.stats = IntegrationStats::default();
        check_span(t0, t_end)?;
        let n = sys.dimension();
        check_dimension(n, x, "x0 (state length vs system dimension)")?;
        check_initial(x)?;
        let o = &self.options;
        o.rtol.validate("rtol", n, false)?;
        o.atol.validate("atol", n, true)?;
        let (rtol, atol) = (&o.rtol, &o.atol);
        let h_max = o.h_max.min(t_end - t0);
        let max_steps = o.max_steps;
        // Fail fast: steps of at most h_max cannot cover the span within the budget (h_max =
        // 1e-300 would otherwise run max_steps steps before saying so).
        if t_end - t0 > h_max * max_steps as f64 * (1.0 + 1e-12) {
            return Err(Error::MaxStepsReached { t: t0, max_steps });
        }
        for b in self.k.iter_mut().chain(self.cont.iter_mut()) {
            b.set_dimension(n);
        }
        for b in [
            &mut self.f0,
            &mut self.dfdt,
            &mut self.dy,
            &mut self.ytmp,
            &mut self.y1,
        ] {
            b.set_dimension(n);
        }
        if self.jac.shape() != (n, n) {
            self.jac = DMatrix::zeros(n, n);
            self.w = DMatrix::zeros(n, n);
        }
        let mut t = t0;
        if t_end == t0 {
            return Ok(t);
        }
        let autonomous = sys.is_autonomous();
        let stats = &mut self.stats;
        let [k1, k2, k3, k4, k5, k6] = &mut self.k;
        let (k1, k2, k3, k4, k5, k6) = (
            k1.as_mut_slice(),
            k2.as_mut_slice(),
            k3.as_mut_slice(),
            k4.as_mut_slice(),
            k5.as_mut_slice(),
            k6.as_mut_slice(),
        );
        let f0 = self.f0.as_mut_slice();
        let dfdt = self.dfdt.as_mut_slice();
        let dy = self.dy.as_mut_slice();
        let ytmp = self.ytmp.as_mut_slice();
        let y1 = &mut self.y1;

        sys.rhs(t, x.as_slice(), f0);
        stats.rhs_evaluations += 1;
        let mut h = match o.h_init {
            Some(h) => h.min(h_max),
            None => {
                stats.rhs_evaluations += 1;
                initial_step(sys, t, x.as_slice(), f0, ytmp, dy, 4, h_max, rtol, atol)
            }
        };
        let mut need_jacobian = true;
        let mut first = true;
        let mut reject = false;
        let mut h_old = h;
        let mut err_old: f64 = 1.0;
        let mut failures = 0usize;
        let mut non_finite_failures = 0usize;

        loop {
            if stats.steps() >= max_steps {
                return Err(Error::MaxStepsReached { t, max_steps });
            }
            if 0.1 * h.abs() <= f64::EPSILON * t.abs() || h <= 0.0 || !h.is_finite() {
                // shrunk by non-finite stages from a finite state: the model's fault
                return Err(if non_finite_failures > 0 {
                    Error::ModelNonFinite { t }
                } else {
                    Error::StepSizeUnderflow { t, h }
                });
            }
            let mut last = false;
            if t + 1.01 * h >= t_end {
                h = t_end - t;
                last = true;
            }
            let y = x.as_slice();
            if need_jacobian {
                sys.jacobian(t, y, &mut self.jac);
                stats.jacobian_evaluations += 1;
                if autonomous {
                    dfdt.fill(0.0);
                } else {
                    let delta = (f64::EPSILON * t.abs().max(1e-5)).sqrt();
                    sys.rhs(t + delta, y, dfdt);
                    stats.rhs_evaluations += 1;
                    for i in 0..n {
                        dfdt[i] = (dfdt[i] - f0[i]) / delta;
                    }
                }
                need_jacobian = false;
            }
            // W = I/(γh) − J
            let fac = 1.0 / (GAMMA * h);
            self.w.copy_from(&self.jac);
            self.w.neg_mut();
            for i in 0..n {
                self.w[(i, i)] += fac;
            }
            let lu = LU::new(self.w.clone());
            stats.lu_decompositions += 1;
            let t_new = if last { t_end } else { t + h };
            let ok = 'stages: {
                for i in 0..n {
                    k1[i] = f0[i] + h * D1 * dfdt[i];
                }
                if !solve(&lu, k1) {
                    break 'stages false;
                }
                for i in 0..n {
                    ytmp[i] = y[i] + A21 * k1[i];
                }
                sys.rhs(t + C2 * h, ytmp, dy);
                for i in 0..n {
                    k2[i] = dy[i] + h * D2 * dfdt[i] + C21 * k1[i] / h;
                }
                if !solve(&lu, k2) {
                    break 'stages false;
                }
                for i in 0..n {
                    ytmp[i] = y[i] + A31 * k1[i] + A32 * k2[i];
                }
                sys.rhs(t + C3 * h, ytmp, dy);
                for i in 0..n {
                    k3[i] = dy[i] + h * D3 * dfdt[i] + (C31 * k1[i] + C32 * k2[i]) / h;
                }
                if !solve(&lu, k3) {
                    break 'stages false;
                }
                for i in 0..n {
                    ytmp[i] = y[i] + A41 * k1[i] + A42 * k2[i] + A43 * k3[i];
                }
                sys.rhs(t + C4 * h, ytmp, dy);
                for i in 0..n {
                    k4[i] =
                        dy[i] + h * D4 * dfdt[i] + (C41 * k1[i] + C42 * k2[i] + C43 * k3[i]) / h;
                }
                if !solve(&lu, k4) {
                    break 'stages false;
                }
                for i in 0..n {
                    ytmp[i] = y[i] + A51 * k1[i] + A52 * k2[i] + A53 * k3[i] + A54 * k4[i];
                }
                sys.rhs(t_new, ytmp, dy);
                for i in 0..n {
                    k5[i] = dy[i] + (C51 * k1[i] + C52 * k2[i] + C53 * k3[i] + C54 * k4[i]) / h;
                }
                if !solve(&lu, k5) {
                    break 'stages false;
                }
                for i in 0..n {
                    ytmp[i] += k5[i];
                }
                sys.rhs(t_new, ytmp, dy);
                for i in 0..n {
                    k6[i] = dy[i]
                        + (C61 * k1[i] + C62 * k2[i] + C63 * k3[i] + C64 * k4[i] + C65 * k5[i]) / h;
                }
                if !solve(&lu, k6) {
                    break 'stages false;
                }
                true
            };
            stats.rhs_evaluations += 5;
            let err = if ok {
                let y1s = y1.as_mut_slice();
                for i in 0..n {
                    y1s[i] = ytmp[i] + k6[i];
                }
                error_norm(k6, y, y1s, rtol, atol)
            } else {
                f64::INFINITY
            };
            if !err.is_finite() {
                // Singular W or a non-finite stage: halve the step, bounded number of times.
                failures += 1;
                if ok || f0.iter().any(|v| !v.is_finite()) || self.w.iter().any(|v| !v.is_finite())
                {
                    non_finite_failures += 1;
                }
                if failures > 30 {
                    let model_fault =
                        f0.iter().any(|v| !v.is_finite()) || self.w.iter().any(|v| !v.is_finite());
                    return Err(if ok || model_fault {
                        // the state at t is finite (checked when accepted): the model
                        // returned NaN/∞ (derivative or Jacobian) for every step tried
                        Error::ModelNonFinite { t }
                    } else {
                        Error::StepSizeUnderflow { t, h }
                    });
                }
                stats.rejected_steps += 1;
                h *= 0.5;
                reject = true;
                continue;
            }
            failures = 0;
            non_finite_failures = 0;
            let mut fac = (err.powf(0.25) / SAFETY).clamp(FAC_MIN_INV, FAC_MAX);
            if err <= 1.0 {
                if !first {
                    let facpred = ((h_old / h) * (err * err / err_old).powf(0.25) / SAFETY)
                        .clamp(FAC_MIN_INV, FAC_MAX);
                    fac = fac.max(facpred);
                }
                let mut h_new = (h / fac).min(h_max);
                if reject {
                    h_new = h_new.min(h);
                }
                first = false;
                h_old = h;
                err_old = err.max(1e-2);
                reject = false;
                stats.accepted_steps += 1;
                {
                    let y1s = y1.as_slice();
                    let [c1, c2, c3, c4] = &mut self.cont;
                    let (c1, c2, c3, c4) = (
                        c1.as_mut_slice(),
                        c2.as_mut_slice(),
                        c3.as_mut_slice(),
                        c4.as_mut_slice(),
                    );
                    for i in 0..n {
                        c1[i] = y[i];
                        c2[i] = y1s[i];
                        c3[i] = D21 * k1[i] + D22 * k2[i] + D23 * k3[i] + D24 * k4[i] + D25 * k5[i];
                        c4[i] = D31 * k1[i] + D32 * k2[i] + D33 * k3[i] + D34 * k4[i] + D35 * k5[i];
                    }
                }
                let t_old = t;
                t = t_new;
                core::mem::swap(x, y1);
                sys.rhs(t, x.as_slice(), f0);
                stats.rhs_evaluations += 1;
                need_jacobian = true;
                let dense = Dense {
                    cont: &self.cont,
                    t_old,
                    h,
                };
                if let Flow::StopAt(ts) = observe(&dense, x) {
                    if ts < t {
                        dense.state_at(ts, x.as_mut_slice());
                    }
                    return Ok(ts);
                }
                if last {
                    return Ok(t);
                }
                h = h_new;
            } else {
                h /= fac;
                reject = true;
                stats.rejected_steps += 1;
            }
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::integrate::ClosureSystem;

    #[test]
    fn fourth_order_on_smooth_problem() {
        // Fixed steps (h_init, tolerance loose enough to accept all) on x' = −x + sin t.
        // Exact: x = 1.5 e^{−t} + (sin t − cos t)/2 for x(0) = 1.
        let sys = ClosureSystem::new(1, |t, x: &[f64], dx: &mut [f64]| dx[0] = -x[0] + t.sin());
        let exact = |t: f64| 1.5 * (-t).exp() + 0.5 * (t.sin() - t.cos());
        let mut errs = Vec::new();
        for &h in &[0.1, 0.05] {
            let mut s = Rodas4::new(Rodas4Options {
                rtol: 1.0.into(),
                atol: 1.0.into(),
                h_init: Some(h),
                h_max: h,
                ..Default::default()
            })
            .unwrap();
            let mut x = [1.0];
            s.advance(&sys, 0.0, &mut x, 2.0).unwrap();
            errs.push((x[0] - exact(2.0)).abs());
        }
        let order = (errs[0] / errs[1]).log2();
        assert!((order - 4.0).abs() < 0.4, "order {order}, errors {errs:?}");
    }

    #[test]
    fn dense_output_hits_the_step_end() {
        let cont = [vec![1.0], vec![2.0], vec![0.3], vec![-0.7]];
        let d = Dense {
            cont: &cont,
            t_old: 0.0,
            h: 1.0,
        };
        let mut out = [0.0];
        d.state_at(1.0, &mut out);
        assert_eq!(out[0], 2.0);
        d.state_at(0.0, &mut out);
        assert_eq!(out[0], 1.0);
    }
}
