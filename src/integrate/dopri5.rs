//! Adaptive Dormand–Prince 5(4) with dense output.
//!
//! # Formula
//! Seven stages k₁…k₇ (Dormand & Prince 1980; coefficients as printed in Hairer, Nørsett &
//! Wanner, *Solving ODEs I*, 2nd ed., Table II.5.2, and in their code `dopri5.f`):
//! `k_i = f(t + c_i h, x + h Σ_j a_ij k_j)`, `x₁ = x + h Σ b_i k_i` (order 5). The last stage is
//! evaluated at x₁ itself (b = a₇·, "first same as last"), so an accepted step costs six `rhs`
//! calls. The embedded order-4 solution gives the error estimate `err = h Σ e_i k_i`.
//!
//! # Step-size control
//! PI controller of `dopri5.f` (HNW I, §IV.2): with the error norm `‖err‖` of the step and that
//! of the previous accepted step, `h_new = h · 1/clamp(‖err‖^(0.2−0.75β) / ‖err_old‖^β / safety,
//! 1/fac_max, 1/fac_min)`, β = 0.04, safety 0.9, fac_min 0.2, fac_max 10. After a rejection the
//! next step may not grow. The first step comes from Hairer's algorithm (`HINIT`).
//!
//! # Dense output
//! The fourth-order continuous extension of `dopri5.f` (`CONTD5`): with θ = (t − t₀)/h,
//! `x(t) ≈ r₁ + θ(r₂ + (1−θ)(r₃ + θ(r₄ + (1−θ) r₅)))` where `r₁ = x₀`, `r₂ = x₁ − x₀`,
//! `r₃ = h k₁ − r₂`, `r₄ = r₂ − h k₇ − r₃`, `r₅ = h Σ d_i k_i`. It costs no extra `rhs` calls.
//!
//! # Example
//! The logistic equation x' = x(1 − x), x(0) = 0.1, has x(t) = 1/(1 + 9e^(−t)). The 201 outputs
//! on [0, 10] come from the dense output, so far fewer steps are taken than there are outputs.
//! ```rust
//! use kendali::integrate::{ClosureSystem, Dopri5, Dopri5Options};
//! let sys = ClosureSystem::new(1, |_t, x: &[f64], dx: &mut [f64]| dx[0] = x[0] * (1.0 - x[0]));
//! let opts = Dopri5Options { rtol: 1e-8.into(), atol: 1e-10.into(), ..Default::default() };
//! let times: Vec<f64> = (0..=200).map(|i| 0.05 * i as f64).collect();
//! let sol = Dopri5::new(opts)?.integrate_at(&sys, 0.0, &[0.1], &times)?;
//! for (t, x) in sol.times().iter().zip(sol.states()) {
//!     assert!((x[0] - 1.0 / (1.0 + 9.0 * (-t).exp())).abs() < 1e-7);
//! }
//! assert!(sol.stats().accepted_steps < times.len() / 2);
//! # Ok::<(), kendali::Error>(())
//! ```

use super::{
    check_dimension, check_initial, check_span, drive_at_times, drive_events, drive_steps,
    error_norm, initial_step, Adaptive, DenseStep, Event, Flow, IntegrationStats, Observer,
    OdeSystem, Solution, StateVector, Tolerance,
};
use crate::{Error, Result};

// Dormand–Prince 5(4) tableau (HNW I, Table II.5.2; dopri5.f).
const C2: f64 = 1.0 / 5.0;
const C3: f64 = 3.0 / 10.0;
const C4: f64 = 4.0 / 5.0;
const C5: f64 = 8.0 / 9.0;
const A21: f64 = 1.0 / 5.0;
const A31: f64 = 3.0 / 40.0;
const A32: f64 = 9.0 / 40.0;
const A41: f64 = 44.0 / 45.0;
const A42: f64 = -56.0 / 15.0;
const A43: f64 = 32.0 / 9.0;
const A51: f64 = 19372.0 / 6561.0;
const A52: f64 = -25360.0 / 2187.0;
const A53: f64 = 64448.0 / 6561.0;
const A54: f64 = -212.0 / 729.0;
const A61: f64 = 9017.0 / 3168.0;
const A62: f64 = -355.0 / 33.0;
const A63: f64 = 46732.0 / 5247.0;
const A64: f64 = 49.0 / 176.0;
const A65: f64 = -5103.0 / 18656.0;
const A71: f64 = 35.0 / 384.0;
const A73: f64 = 500.0 / 1113.0;
const A74: f64 = 125.0 / 192.0;
const A75: f64 = -2187.0 / 6784.0;
const A76: f64 = 11.0 / 84.0;
const E1: f64 = 71.0 / 57600.0;
const E3: f64 = -71.0 / 16695.0;
const E4: f64 = 71.0 / 1920.0;
const E5: f64 = -17253.0 / 339200.0;
const E6: f64 = 22.0 / 525.0;
const E7: f64 = -1.0 / 40.0;
const D1: f64 = -12715105075.0 / 11282082432.0;
const D3: f64 = 87487479700.0 / 32700410799.0;
const D4: f64 = -10690763975.0 / 1880347072.0;
const D5: f64 = 701980252875.0 / 199316789632.0;
const D6: f64 = -1453857185.0 / 822651844.0;
const D7: f64 = 69997945.0 / 29380423.0;

/// Options of [`Dopri5`]. Construct with struct-update syntax from [`Default`].
///
/// # Examples
/// ```
/// use kendali::integrate::Dopri5Options;
/// let o = Dopri5Options { rtol: 1e-8.into(), atol: vec![1e-10, 1e-12].into(), ..Default::default() };
/// assert_eq!(o.max_steps, 100_000);
/// ```
#[derive(Debug, Clone, PartialEq)]
pub struct Dopri5Options {
    /// Relative tolerance (scalar or per component), > 0. Default 1e-6.
    pub rtol: Tolerance,
    /// Absolute tolerance (scalar or per component), ≥ 0, in the state's units. Default 1e-9.
    pub atol: Tolerance,
    /// First step size; `None` (default) chooses it by Hairer's algorithm.
    pub h_init: Option<f64>,
    /// Largest step size, > 0. Default ∞ (in practice the span).
    pub h_max: f64,
    /// Budget of attempted steps per call; exceeding it returns [`Error::MaxStepsReached`] (at
    /// once if `h_max · max_steps` is shorter than the span).
    /// Default 100 000.
    pub max_steps: usize,
    /// Safety factor of the controller, in (0, 1). Default 0.9.
    pub safety: f64,
    /// Smallest step ratio h_new/h, in (0, 1]. Default 0.2.
    pub fac_min: f64,
    /// Largest step ratio h_new/h, ≥ 1. Default 10.
    pub fac_max: f64,
    /// β of the PI controller, in [0, 0.2). Default 0.04 (0 gives the classic I controller).
    pub beta: f64,
}

impl Default for Dopri5Options {
    fn default() -> Self {
        Self {
            rtol: Tolerance::Scalar(1e-6),
            atol: Tolerance::Scalar(1e-9),
            h_init: None,
            h_max: f64::INFINITY,
            max_steps: 100_000,
            safety: 0.9,
            fac_min: 0.2,
            fac_max: 10.0,
            beta: 0.04,
        }
    }
}

impl Dopri5Options {
    fn validate(&self) -> Result<()> {
        let bad = |name, value, reason| {
            Err(Error::InvalidParameter {
                name,
                value,
                reason,
            })
        };
        if let Some(h) = self.h_init {
            if !(h.is_finite() && h > 0.0) {
                return bad("h_init", h, "the initial step must be finite and positive");
            }
        }
        if self.h_max.is_nan() || self.h_max <= 0.0 {
            return bad(
                "h_max",
                self.h_max,
                "the maximum step must be positive (may be infinite)",
            );
        }
        if self.max_steps == 0 {
            return bad("max_steps", 0.0, "allow at least one step");
        }
        if !(self.safety > 0.0 && self.safety < 1.0) {
            return bad("safety", self.safety, "the safety factor must be in (0, 1)");
        }
        if !(self.fac_min > 0.0 && self.fac_min <= 1.0) {
            return bad("fac_min", self.fac_min, "fac_min must be in (0, 1]");
        }
        if !(self.fac_max >= 1.0 && self.fac_max.is_finite()) {
            return bad("fac_max", self.fac_max, "fac_max must be finite and ≥ 1");
        }
        if !(self.beta >= 0.0 && self.beta < 0.2) {
            return bad("beta", self.beta, "beta must be in [0, 0.2)");
        }
        // Lengths are checked against the system when integrating; values here.
        self.rtol
            .validate("rtol", usize::MAX, false)
            .or_else(ignore_length)?;
        self.atol
            .validate("atol", usize::MAX, true)
            .or_else(ignore_length)?;
        Ok(())
    }
}

/// Treats a length mismatch as success (used when the dimension is not yet known).
pub(crate) fn ignore_length(e: Error) -> Result<()> {
    match e {
        Error::DimensionMismatch { .. } => Ok(()),
        other => Err(other),
    }
}

/// Adaptive Dormand–Prince 5(4) integrator (see the [module docs](self) for the formulas).
///
/// Generic over the state storage: `Dopri5<[f64; N]>` never allocates while integrating with
/// [`advance`](Dopri5::advance); `Dopri5<Vec<f64>>` sizes its buffers once per dimension.
///
/// # Examples
/// ```
/// use kendali::integrate::{ClosureSystem, Dopri5, Dopri5Options};
/// let sys = ClosureSystem::new(1, |_t, x: &[f64], dx: &mut [f64]| dx[0] = -x[0]);
/// let mut solver = Dopri5::<[f64; 1]>::new(Dopri5Options::default())?;
/// let sol = solver.integrate_at(&sys, 0.0, &[1.0], &[0.5, 1.0, 2.0])?;
/// assert!((sol.states()[1][0] - (-1.0f64).exp()).abs() < 1e-6);
/// assert!(sol.stats().rhs_evaluations < 100);
/// # Ok::<(), kendali::Error>(())
/// ```
#[derive(Debug, Clone)]
pub struct Dopri5<S> {
    options: Dopri5Options,
    k: [S; 7],
    y1: S,
    tmp: S,
    rcont: [S; 5],
    stats: IntegrationStats,
}

/// Dense-output view of the last accepted step.
struct Dense<'a, S> {
    rcont: &'a [S; 5],
    t_old: f64,
    h: f64,
}

impl<S: StateVector> DenseStep for Dense<'_, S> {
    fn interval(&self) -> (f64, f64) {
        (self.t_old, self.t_old + self.h)
    }
    fn state_at(&self, t: f64, out: &mut [f64]) {
        let theta = (t - self.t_old) / self.h;
        let theta1 = 1.0 - theta;
        let [r1, r2, r3, r4, r5] = self.rcont;
        let (r1, r2, r3, r4, r5) = (
            r1.as_slice(),
            r2.as_slice(),
            r3.as_slice(),
            r4.as_slice(),
            r5.as_slice(),
        );
        for i in 0..out.len() {
            out[i] = r1[i] + theta * (r2[i] + theta1 * (r3[i] + theta * (r4[i] + theta1 * r5[i])));
        }
    }
}

impl<S: StateVector> Dopri5<S> {
    /// # Construction
    ///
    /// A solver with the given options.
    ///
    /// # Errors
    /// [`Error::InvalidParameter`] naming the first option out of range (tolerances must be
    /// finite, `rtol > 0`, `atol ≥ 0`; see each field of [`Dopri5Options`]).
    ///
    /// # Examples
    /// ```
    /// use kendali::integrate::{Dopri5, Dopri5Options};
    /// assert!(Dopri5::<Vec<f64>>::new(Dopri5Options { rtol: 0.0.into(), ..Default::default() }).is_err());
    /// ```
    pub fn new(options: Dopri5Options) -> Result<Self> {
        options.validate()?;
        let z = || S::zeros(0);
        Ok(Self {
            options,
            k: [z(), z(), z(), z(), z(), z(), z()],
            y1: z(),
            tmp: z(),
            rcont: [z(), z(), z(), z(), z()],
            stats: IntegrationStats::default(),
        })
    }

    /// The options in use.
    ///
    /// # Examples
    /// ```
    /// use kendali::integrate::{Dopri5, Dopri5Options};
    /// let s = Dopri5::<[f64; 2]>::new(Dopri5Options::default())?;
    /// assert_eq!(s.options().beta, 0.04);
    /// # Ok::<(), kendali::Error>(())
    /// ```
    #[must_use]
    pub fn options(&self) -> &Dopri5Options {
        &self.options
    }

    /// Work counters of the last call (`advance`, `integrate`, `integrate_at`,
    /// `integrate_with_events`), also when it failed.
    ///
    /// # Examples
    /// ```
    /// use kendali::integrate::{ClosureSystem, Dopri5, Dopri5Options};
    /// let sys = ClosureSystem::new(1, |_t, _x: &[f64], dx: &mut [f64]| dx[0] = 1.0);
    /// let mut s = Dopri5::new(Dopri5Options::default())?;
    /// let mut x = [0.0];
    /// s.advance(&sys, 0.0, &mut x, 1.0)?;
    /// assert!(s.stats().accepted_steps >= 1);
    /// # Ok::<(), kendali::Error>(())
    /// ```
    #[must_use]
    pub fn stats(&self) -> IntegrationStats {
        self.stats
    }

    /// # Integration
    ///
    /// Integrates `x` in place from `t0` to `t_end`, with no output on the way (and, for
    /// `[f64; N]`, no allocation). The cheapest call: use it in a simulation loop.
    ///
    /// # Errors
    /// - [`Error::InvalidParameter`] for a non-finite `t0`/`t_end` or `t_end < t0`;
    /// - [`Error::DimensionMismatch`] if `x` or a per-component tolerance does not have
    ///   `sys.dimension()` entries; [`Error::NonFinite`] if `x` is not finite;
    /// - [`Error::NonFiniteState`], [`Error::StepSizeUnderflow`], [`Error::MaxStepsReached`] with
    ///   the time reached (then `x` holds the state at that time); `MaxStepsReached` at once
    ///   when `h_max · max_steps` cannot cover the span;
    /// - [`Error::ModelNonFinite`] when the model returns NaN/∞ from a finite state for every
    ///   step size tried.
    ///
    /// # Examples
    /// ```
    /// use kendali::integrate::{ClosureSystem, Dopri5, Dopri5Options};
    /// let sys = ClosureSystem::new(1, |t, _x: &[f64], dx: &mut [f64]| dx[0] = 2.0 * t);
    /// let mut x = [0.0];
    /// Dopri5::new(Dopri5Options::default())?.advance(&sys, 0.0, &mut x, 3.0)?;
    /// assert!((x[0] - 9.0).abs() < 1e-9);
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

    /// Integrates from `(t0, x0)` to `t_end`, recording the state after every accepted step
    /// (the first record is `(t0, x0)`, the last `t_end`).
    ///
    /// # Errors
    /// As [`advance`](Dopri5::advance).
    ///
    /// # Examples
    /// ```
    /// use kendali::integrate::{ClosureSystem, Dopri5, Dopri5Options};
    /// let sys = ClosureSystem::new(1, |_t, x: &[f64], dx: &mut [f64]| dx[0] = x[0]);
    /// let sol = Dopri5::new(Dopri5Options::default())?.integrate(&sys, 0.0, &[1.0], 1.0)?;
    /// assert_eq!(sol.times()[0], 0.0);
    /// assert_eq!(*sol.times().last().unwrap(), 1.0);
    /// assert!((sol.states().last().unwrap()[0] - 1f64.exp()).abs() < 1e-5);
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

    /// Integrates from `(t0, x0)` and returns the state at each of `times` (non-decreasing,
    /// ≥ t0), from the dense output; the steps are chosen by the tolerances alone, not by the
    /// output grid.
    ///
    /// # Errors
    /// As [`advance`](Dopri5::advance), plus [`Error::EmptyInput`] for empty `times` and
    /// [`Error::InvalidParameter`] for times that are not finite, decreasing or before `t0`.
    ///
    /// # Examples
    /// ```
    /// use kendali::integrate::{ClosureSystem, Dopri5, Dopri5Options};
    /// let sys = ClosureSystem::new(2, |_t, x: &[f64], dx: &mut [f64]| {
    ///     dx[0] = x[1];
    ///     dx[1] = -x[0];
    /// });
    /// let opts = Dopri5Options { rtol: 1e-9.into(), atol: 1e-12.into(), ..Default::default() };
    /// let times: Vec<f64> = (0..=100).map(|i| i as f64 * 0.05).collect();
    /// let sol = Dopri5::new(opts)?.integrate_at(&sys, 0.0, &vec![0.0, 1.0], &times)?;
    /// for (t, x) in sol.times().iter().zip(sol.states()) {
    ///     assert!((x[0] - t.sin()).abs() < 1e-8);
    /// }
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

    /// Integrates from `(t0, x0)` to `t_end`, watching the `events`; records the state after
    /// every accepted step, and each event crossing (located to the event's tolerance on the
    /// dense output). A terminal event ([`EventAction::Stop`](super::EventAction::Stop)) ends
    /// the integration at the crossing, which is then the last record.
    ///
    /// # Errors
    /// As [`advance`](Dopri5::advance), plus [`Error::InvalidParameter`] for a non-positive or
    /// non-finite event tolerance.
    ///
    /// # Examples
    /// ```
    /// use kendali::integrate::{ClosureSystem, Direction, Dopri5, Dopri5Options, Event};
    /// // A ball thrown up at 10 m/s; stop when it lands (height falls through 0).
    /// let sys = ClosureSystem::new(2, |_t, x: &[f64], dx: &mut [f64]| {
    ///     dx[0] = x[1];
    ///     dx[1] = -9.81;
    /// });
    /// let events = [Event::new(|_t, x: &[f64]| x[0]).with_direction(Direction::Falling)];
    /// let sol = Dopri5::new(Dopri5Options::default())?
    ///     .integrate_with_events(&sys, 0.0, &[0.0, 10.0], 10.0, &events)?;
    /// assert_eq!(sol.stopped_by(), Some(0));
    /// let (t_land, _) = sol.last().unwrap();
    /// assert!((t_land - 20.0 / 9.81).abs() < 1e-9);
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

impl<S: StateVector> Adaptive<S> for Dopri5<S> {
    fn stats(&self) -> IntegrationStats {
        self.stats
    }

    /// The core loop: integrates `x` from `t0` towards `t_end`, calling `observe` after every
    /// accepted step; returns the time reached.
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
        let (safety, beta) = (o.safety, o.beta);
        let expo1 = 0.2 - 0.75 * beta;
        let (facc1, facc2) = (1.0 / o.fac_min, 1.0 / o.fac_max);
        let max_steps = o.max_steps;
        // Fail fast: steps of at most h_max cannot cover the span within the budget (h_max =
        // 1e-300 would otherwise run max_steps steps before saying so).
        if t_end - t0 > h_max * max_steps as f64 * (1.0 + 1e-12) {
            return Err(Error::MaxStepsReached { t: t0, max_steps });
        }

        for k in &mut self.k {
            k.set_dimension(n);
        }
        for r in &mut self.rcont {
            r.set_dimension(n);
        }
        self.y1.set_dimension(n);
        self.tmp.set_dimension(n);

        let mut t = t0;
        if t_end == t0 {
            return Ok(t);
        }
        // From here on n is a compile-time constant on the fixed-size path, and every slice is
        // cut to exactly n, so the loops unroll without bounds checks.
        let n = S::working_len(n);
        let [k1, k2, k3, k4, k5, k6, k7] = &mut self.k;
        let (k1, k2, k3, k4, k5, k6, k7) = (
            &mut k1.as_mut_slice()[..n],
            &mut k2.as_mut_slice()[..n],
            &mut k3.as_mut_slice()[..n],
            &mut k4.as_mut_slice()[..n],
            &mut k5.as_mut_slice()[..n],
            &mut k6.as_mut_slice()[..n],
            &mut k7.as_mut_slice()[..n],
        );
        let y1 = &mut self.y1;
        let ytmp = &mut self.tmp.as_mut_slice()[..n];
        let stats = &mut self.stats;

        sys.rhs(t, x.as_slice(), k1);
        stats.rhs_evaluations += 1;
        let mut h = match o.h_init {
            Some(h) => h.min(h_max),
            None => {
                stats.rhs_evaluations += 1;
                initial_step(sys, t, x.as_slice(), k1, ytmp, k2, 5, h_max, rtol, atol)
            }
        };
        let mut fac_old: f64 = 1e-4;
        let mut reject = false;
        let mut last = false;
        let mut non_finite_retries = 0;

        loop {
            if stats.steps() >= max_steps {
                return Err(Error::MaxStepsReached { t, max_steps });
            }
            if 0.1 * h.abs() <= f64::EPSILON * t.abs() || h <= 0.0 || !h.is_finite() {
                // shrunk by non-finite stages: the model's fault, not stiffness
                return Err(if non_finite_retries > 0 {
                    Error::ModelNonFinite { t }
                } else {
                    Error::StepSizeUnderflow { t, h }
                });
            }
            if t + 1.01 * h >= t_end {
                h = t_end - t;
                last = true;
            }
            let y = &x.as_slice()[..n];
            let y1s = &mut y1.as_mut_slice()[..n];
            for i in 0..n {
                ytmp[i] = y[i] + h * A21 * k1[i];
            }
            sys.rhs(t + C2 * h, ytmp, k2);
            for i in 0..n {
                ytmp[i] = y[i] + h * (A31 * k1[i] + A32 * k2[i]);
            }
            sys.rhs(t + C3 * h, ytmp, k3);
            for i in 0..n {
                ytmp[i] = y[i] + h * (A41 * k1[i] + A42 * k2[i] + A43 * k3[i]);
            }
            sys.rhs(t + C4 * h, ytmp, k4);
            for i in 0..n {
                ytmp[i] = y[i] + h * (A51 * k1[i] + A52 * k2[i] + A53 * k3[i] + A54 * k4[i]);
            }
            sys.rhs(t + C5 * h, ytmp, k5);
            for i in 0..n {
                ytmp[i] = y[i]
                    + h * (A61 * k1[i] + A62 * k2[i] + A63 * k3[i] + A64 * k4[i] + A65 * k5[i]);
            }
            let t_new = if last { t_end } else { t + h };
            sys.rhs(t_new, ytmp, k6);
            for i in 0..n {
                y1s[i] = y[i]
                    + h * (A71 * k1[i] + A73 * k3[i] + A74 * k4[i] + A75 * k5[i] + A76 * k6[i]);
            }
            sys.rhs(t_new, y1s, k7);
            stats.rhs_evaluations += 6;
            // Error estimate, into ytmp.
            for i in 0..n {
                ytmp[i] = h
                    * (E1 * k1[i] + E3 * k3[i] + E4 * k4[i] + E5 * k5[i] + E6 * k6[i] + E7 * k7[i]);
            }
            let err = error_norm(ytmp, y, y1s, rtol, atol);
            if !err.is_finite() {
                // A NaN/inf stage: shrink hard and retry, a bounded number of times.
                non_finite_retries += 1;
                if non_finite_retries > 20 {
                    // the state at t is finite (checked when accepted): the model returned
                    // NaN/∞ for every step tried from it
                    return Err(Error::ModelNonFinite { t });
                }
                stats.rejected_steps += 1;
                h *= o.fac_min;
                reject = true;
                last = false;
                continue;
            }
            non_finite_retries = 0;
            let fac11 = err.powf(expo1);
            let fac = (fac11 / fac_old.powf(beta) / safety).clamp(facc2, facc1);
            let mut h_new = h / fac;
            if err <= 1.0 {
                fac_old = err.max(1e-4);
                stats.accepted_steps += 1;
                h_new = h_new.min(h_max);
                if reject {
                    h_new = h_new.min(h);
                }
                reject = false;
                // Dense output coefficients.
                {
                    let [r1, r2, r3, r4, r5] = &mut self.rcont;
                    let (r1, r2, r3, r4, r5) = (
                        &mut r1.as_mut_slice()[..n],
                        &mut r2.as_mut_slice()[..n],
                        &mut r3.as_mut_slice()[..n],
                        &mut r4.as_mut_slice()[..n],
                        &mut r5.as_mut_slice()[..n],
                    );
                    for i in 0..n {
                        let ydiff = y1s[i] - y[i];
                        let bspl = h * k1[i] - ydiff;
                        r1[i] = y[i];
                        r2[i] = ydiff;
                        r3[i] = bspl;
                        r4[i] = ydiff - h * k7[i] - bspl;
                        r5[i] = h
                            * (D1 * k1[i]
                                + D3 * k3[i]
                                + D4 * k4[i]
                                + D5 * k5[i]
                                + D6 * k6[i]
                                + D7 * k7[i]);
                    }
                }
                k1.copy_from_slice(k7);
                let t_old = t;
                t = t_new;
                core::mem::swap(x, y1);
                if x.as_slice().iter().any(|v| !v.is_finite()) {
                    return Err(Error::NonFiniteState { t });
                }
                let dense = Dense {
                    rcont: &self.rcont,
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
            } else {
                h_new = h / facc1.min(fac11 / safety);
                reject = true;
                last = false;
                // (dopri5.f does not count rejections before the first accepted step; we do,
                // so that max_steps bounds all work.)
                stats.rejected_steps += 1;
            }
            h = h_new;
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::integrate::ClosureSystem;

    #[test]
    fn dense_output_matches_endpoints_and_is_fourth_order() {
        // On x' = x the dense output between steps should be accurate to ~ tol.
        let sys = ClosureSystem::new(1, |_t, x: &[f64], dx: &mut [f64]| dx[0] = x[0]);
        let opts = Dopri5Options {
            rtol: 1e-10.into(),
            atol: 1e-12.into(),
            ..Default::default()
        };
        let times: Vec<f64> = (0..=200).map(|i| i as f64 * 0.01).collect();
        let sol = Dopri5::new(opts)
            .unwrap()
            .integrate_at(&sys, 0.0, &[1.0], &times)
            .unwrap();
        for (t, x) in sol.times().iter().zip(sol.states()) {
            assert!((x[0] - t.exp()).abs() < 1e-8 * t.exp(), "t = {t}");
        }
    }

    #[test]
    fn tableau_consistency() {
        // Row sums equal the nodes; the weights sum to 1; the error weights sum to 0.
        assert!((A21 - C2).abs() < 1e-15);
        assert!((A31 + A32 - C3).abs() < 1e-15);
        assert!((A41 + A42 + A43 - C4).abs() < 1e-15);
        assert!((A51 + A52 + A53 + A54 - C5).abs() < 1e-14);
        assert!((A61 + A62 + A63 + A64 + A65 - 1.0).abs() < 1e-14);
        assert!((A71 + A73 + A74 + A75 + A76 - 1.0).abs() < 1e-15);
        assert!((E1 + E3 + E4 + E5 + E6 + E7).abs() < 1e-15);
        assert!((D1 + D3 + D4 + D5 + D6 + D7).abs() < 1e-12);
    }

    #[test]
    fn max_steps_and_bad_options_are_typed_errors() {
        let sys = ClosureSystem::new(1, |_t, x: &[f64], dx: &mut [f64]| dx[0] = -x[0]);
        let mut s = Dopri5::new(Dopri5Options {
            max_steps: 3,
            ..Default::default()
        })
        .unwrap();
        let mut x = [1.0];
        let err = s.advance(&sys, 0.0, &mut x, 100.0).unwrap_err();
        assert!(matches!(err, Error::MaxStepsReached { t, max_steps: 3 } if t > 0.0));
        assert!(Dopri5::<[f64; 1]>::new(Dopri5Options {
            h_max: 0.0,
            ..Default::default()
        })
        .is_err());
        let mut s = Dopri5::new(Dopri5Options {
            atol: vec![1e-9, 1e-9].into(),
            ..Default::default()
        })
        .unwrap();
        assert!(matches!(
            s.advance(&sys, 0.0, &mut x, 1.0),
            Err(Error::DimensionMismatch { .. })
        ));
        assert!(matches!(
            s.advance(&sys, 1.0, &mut x, 0.0),
            Err(Error::InvalidParameter { .. })
        ));
    }

    #[test]
    fn blow_up_is_reported_with_time() {
        // x' = x², x(0) = 1 blows up at t = 1.
        let sys = ClosureSystem::new(1, |_t, x: &[f64], dx: &mut [f64]| dx[0] = x[0] * x[0]);
        let mut s = Dopri5::new(Dopri5Options::default()).unwrap();
        let mut x = [1.0];
        let err = s.advance(&sys, 0.0, &mut x, 2.0).unwrap_err();
        match err {
            Error::StepSizeUnderflow { t, .. }
            | Error::NonFiniteState { t }
            | Error::MaxStepsReached { t, .. } => {
                assert!((t - 1.0).abs() < 1e-2, "t = {t}")
            }
            other => panic!("unexpected {other:?}"),
        }
    }
}
