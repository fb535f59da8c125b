//! Numerical integration of ordinary differential equations x' = f(t, x).
//!
//! # The pieces
//! - [`OdeSystem`]: the model. Two required methods (state dimension, in-place right-hand side),
//!   two optional hooks (an exact Jacobian for the stiff solver, autonomy). A closure becomes a
//!   system through [`ClosureSystem`].
//! - Fixed-step methods ([`Euler`], [`Heun`], [`Rk4`]) behind the [`FixedStep`] trait: a `step`
//!   for your own loop (a sampled controller, a hardware-in-the-loop tick) and `integrate` over a
//!   time grid.
//! - [`Dopri5`]: adaptive explicit Runge–Kutta 5(4), the default for non-stiff plants.
//! - [`Rodas4`]: adaptive linearly implicit (Rosenbrock) method of order 4 for stiff plants.
//! - [`Event`]: zero crossings of a user function g(t, x), located on the dense output.
//!
//! Each method's formula, coefficients and source are in its module: [`fixed`], [`dopri5`],
//! [`rodas4`], [`events`] (the types are re-exported here).
//!
//! # Storage: fixed-size and dynamic states
//! Every solver is generic over the state storage `S: StateVector`, implemented for `[f64; N]`
//! and `Vec<f64>`. The algorithm code is the same for both (it works on slices), so the two
//! paths give bit-identical results. With `[f64; N]` the explicit solvers keep their work
//! buffers inline and allocate nothing, ever, while stepping; with `Vec<f64>` the buffers are
//! sized once (when the solver first meets a state of a given length) and reused.
//!
//! # Conventions
//! Time `t` is in the model's unit (seconds for the studies' plants); integration runs forward
//! (`t_end ≥ t0`). The error of an adaptive step is measured, per component i, against
//! `sc_i = atol_i + rtol_i·max(|x_i(t)|, |x_i(t + h)|)` and combined as a root mean square; a
//! step is accepted when that norm is ≤ 1 (Hairer, Nørsett & Wanner, *Solving Ordinary
//! Differential Equations I*, 2nd ed., §II.4). The tolerances bound the *local* error per step;
//! the global error is typically a small multiple of them.
//!
//! # Example
//! ```
//! use kendali::integrate::{ClosureSystem, Dopri5, Dopri5Options};
//! // Harmonic oscillator x'' = −x from x = 1, x' = 0: x(t) = cos t.
//! let sys = ClosureSystem::new(2, |_t, x: &[f64], dx: &mut [f64]| {
//!     dx[0] = x[1];
//!     dx[1] = -x[0];
//! });
//! let mut solver = Dopri5::new(Dopri5Options { rtol: 1e-10.into(), atol: 1e-12.into(), ..Default::default() })?;
//! let mut x = [1.0, 0.0];
//! solver.advance(&sys, 0.0, &mut x, 3.0)?;
//! assert!((x[0] - 3.0f64.cos()).abs() < 1e-9);
//! # Ok::<(), kendali::Error>(())
//! ```

use nalgebra::DMatrix;

use crate::{Error, Result};

pub mod dopri5;
pub mod events;
pub mod fixed;
pub mod rodas4;

pub use dopri5::{Dopri5, Dopri5Options};
pub use events::{Direction, Event, EventAction, EventRecord};
pub(crate) use fixed::{max_abs, StabilityGuard};
pub use fixed::{Euler, FixedStep, Heun, Rk4, UNSTABLE_STEPS_LIMIT};
pub use rodas4::{Rodas4, Rodas4Options};

/// A system of first-order ordinary differential equations x' = f(t, x).
///
/// Implement [`dimension`](OdeSystem::dimension) and [`rhs`](OdeSystem::rhs); override
/// [`jacobian`](OdeSystem::jacobian) when you have the exact Jacobian (the stiff solver
/// [`Rodas4`] uses it every step, and its order relies on it being accurate) and
/// [`is_autonomous`](OdeSystem::is_autonomous) when f does not depend on t.
///
/// `rhs` must not allocate if you want the fixed-size path to be allocation-free, and must write
/// every entry of `dxdt` (its previous contents are unspecified).
///
/// # Examples
/// ```
/// use kendali::integrate::{FixedStep, OdeSystem, Rk4};
///
/// /// Exponential decay x' = −k·x.
/// struct Decay {
///     k: f64,
/// }
///
/// impl OdeSystem for Decay {
///     fn dimension(&self) -> usize {
///         1
///     }
///     fn rhs(&self, _t: f64, x: &[f64], dxdt: &mut [f64]) {
///         dxdt[0] = -self.k * x[0];
///     }
///     fn is_autonomous(&self) -> bool {
///         true
///     }
/// }
///
/// let sys = Decay { k: 2.0 };
/// let mut x = [1.0];
/// let mut rk4 = Rk4::new();
/// let h = 1e-3;
/// for i in 0..1000 {
///     rk4.step(&sys, i as f64 * h, &mut x, h);
/// }
/// assert!((x[0] - (-2.0f64).exp()).abs() < 1e-12);
/// ```
pub trait OdeSystem {
    /// Number of states n; `x` and `dxdt` passed to [`rhs`](OdeSystem::rhs) have this length.
    fn dimension(&self) -> usize;

    /// Writes f(t, x) into `dxdt` (both of length [`dimension`](OdeSystem::dimension)).
    fn rhs(&self, t: f64, x: &[f64], dxdt: &mut [f64]);

    /// Writes the Jacobian ∂f/∂x (n×n, `jac[(i, j)] = ∂f_i/∂x_j`) at (t, x) into `jac`.
    ///
    /// The default uses forward differences, column j perturbed by
    /// `δ_j = √ε·max(|x_j|, 1)` (n + 1 calls of `rhs`, relative accuracy about 1e-8; allocates
    /// three n-vectors). Override it with the exact Jacobian where you have one.
    ///
    /// # Examples
    /// ```
    /// use kendali::integrate::{ClosureSystem, OdeSystem};
    /// use nalgebra::DMatrix;
    /// let sys = ClosureSystem::new(2, |_t, x: &[f64], dx: &mut [f64]| {
    ///     dx[0] = x[1];
    ///     dx[1] = -x[0] * x[0];
    /// });
    /// let mut jac = DMatrix::zeros(2, 2);
    /// sys.jacobian(0.0, &[3.0, 0.0], &mut jac);
    /// assert!((jac[(1, 0)] + 6.0).abs() < 1e-6);
    /// assert!((jac[(0, 1)] - 1.0).abs() < 1e-12);
    /// ```
    fn jacobian(&self, t: f64, x: &[f64], jac: &mut DMatrix<f64>) {
        finite_difference_jacobian(self, t, x, jac);
    }

    /// Whether f does not depend on t. The default, `false`, makes [`Rodas4`] estimate ∂f/∂t by
    /// a forward difference (one extra `rhs` call per step); return `true` to skip it.
    ///
    /// # Examples
    /// ```
    /// use kendali::integrate::{ClosureSystem, OdeSystem};
    /// let sys = ClosureSystem::new(1, |_t, x: &[f64], dx: &mut [f64]| dx[0] = -x[0]);
    /// assert!(!sys.is_autonomous());
    /// ```
    fn is_autonomous(&self) -> bool {
        false
    }
}

impl<T: OdeSystem + ?Sized> OdeSystem for &T {
    fn dimension(&self) -> usize {
        (**self).dimension()
    }
    fn rhs(&self, t: f64, x: &[f64], dxdt: &mut [f64]) {
        (**self).rhs(t, x, dxdt)
    }
    fn jacobian(&self, t: f64, x: &[f64], jac: &mut DMatrix<f64>) {
        (**self).jacobian(t, x, jac)
    }
    fn is_autonomous(&self) -> bool {
        (**self).is_autonomous()
    }
}

/// Forward-difference Jacobian of `sys` at (t, x), written into `jac` (resized to n×n).
///
/// Column j uses the step `δ_j = √ε·max(|x_j|, 1)`: `jac[(i, j)] = (f_i(x + δ_j e_j) − f_i(x))/δ_j`.
/// This is the default of [`OdeSystem::jacobian`].
///
/// # Examples
/// ```
/// use kendali::integrate::{finite_difference_jacobian, ClosureSystem};
/// use nalgebra::DMatrix;
/// let sys = ClosureSystem::new(1, |_t, x: &[f64], dx: &mut [f64]| dx[0] = x[0].sin());
/// let mut jac = DMatrix::zeros(1, 1);
/// finite_difference_jacobian(&sys, 0.0, &[0.5], &mut jac);
/// assert!((jac[(0, 0)] - 0.5f64.cos()).abs() < 1e-7);
/// ```
pub fn finite_difference_jacobian<T: OdeSystem + ?Sized>(
    sys: &T,
    t: f64,
    x: &[f64],
    jac: &mut DMatrix<f64>,
) {
    let n = x.len();
    if jac.shape() != (n, n) {
        *jac = DMatrix::zeros(n, n);
    }
    let mut f0 = vec![0.0; n];
    let mut f1 = vec![0.0; n];
    let mut xp = x.to_vec();
    sys.rhs(t, x, &mut f0);
    let sqrt_eps = f64::EPSILON.sqrt();
    for j in 0..n {
        let delta = sqrt_eps * x[j].abs().max(1.0);
        xp[j] = x[j] + delta;
        // The step actually taken, exactly representable.
        let delta = xp[j] - x[j];
        sys.rhs(t, &xp, &mut f1);
        for i in 0..n {
            jac[(i, j)] = (f1[i] - f0[i]) / delta;
        }
        xp[j] = x[j];
    }
}

/// Adapter that makes a closure `f(t, x, dxdt)` an [`OdeSystem`] of a given dimension.
///
/// # Examples
/// ```
/// use kendali::integrate::{ClosureSystem, OdeSystem};
/// let sys = ClosureSystem::new(1, |t, _x: &[f64], dx: &mut [f64]| dx[0] = t);
/// let mut dx = [0.0];
/// sys.rhs(2.0, &[0.0], &mut dx);
/// assert_eq!(dx[0], 2.0);
/// assert_eq!(sys.dimension(), 1);
/// ```
#[derive(Clone, Copy)]
pub struct ClosureSystem<F> {
    dimension: usize,
    f: F,
}

impl<F: Fn(f64, &[f64], &mut [f64])> ClosureSystem<F> {
    /// Wraps `f` as a system with `dimension` states.
    ///
    /// # Examples
    /// ```
    /// use kendali::integrate::{ClosureSystem, OdeSystem};
    /// let sys = ClosureSystem::new(3, |_t, x: &[f64], dx: &mut [f64]| dx.copy_from_slice(x));
    /// assert_eq!(sys.dimension(), 3);
    /// ```
    pub fn new(dimension: usize, f: F) -> Self {
        Self { dimension, f }
    }
}

impl<F> core::fmt::Debug for ClosureSystem<F> {
    fn fmt(&self, f: &mut core::fmt::Formatter<'_>) -> core::fmt::Result {
        f.debug_struct("ClosureSystem")
            .field("dimension", &self.dimension)
            .finish_non_exhaustive()
    }
}

impl<F: Fn(f64, &[f64], &mut [f64])> OdeSystem for ClosureSystem<F> {
    fn dimension(&self) -> usize {
        self.dimension
    }
    fn rhs(&self, t: f64, x: &[f64], dxdt: &mut [f64]) {
        (self.f)(t, x, dxdt)
    }
}

mod sealed {
    pub trait Sealed {}
    impl<const N: usize> Sealed for [f64; N] {}
    impl Sealed for Vec<f64> {}
}

/// Storage of a state vector: `[f64; N]` (fixed size, no heap) or `Vec<f64>` (dynamic size).
///
/// Sealed: the solvers rely on the exact behaviour of these two implementations.
///
/// # Examples
/// ```
/// use kendali::integrate::StateVector;
/// let v = <Vec<f64> as StateVector>::zeros(3);
/// assert_eq!(v.as_slice(), &[0.0; 3]);
/// let a = <[f64; 2] as StateVector>::zeros(2);
/// assert_eq!(a.as_slice().len(), 2);
/// ```
pub trait StateVector: Clone + core::fmt::Debug + sealed::Sealed {
    /// A zero state of length `dimension` (for `[f64; N]` the length is always N).
    fn zeros(dimension: usize) -> Self;
    /// The entries.
    fn as_slice(&self) -> &[f64];
    /// The entries, mutably.
    fn as_mut_slice(&mut self) -> &mut [f64];
    /// Makes the length `dimension` (a no-op for `[f64; N]`; for `Vec` it allocates only when
    /// the length changes).
    #[doc(hidden)]
    fn set_dimension(&mut self, dimension: usize);
    /// Whether this storage can hold `dimension` entries.
    #[doc(hidden)]
    fn fits(dimension: usize) -> bool;
    /// The length known at compile time (N for `[f64; N]`, 0 for `Vec`), so that the solvers'
    /// loops over fixed-size states have constant trip counts (unrolled, no bounds checks).
    #[doc(hidden)]
    const STATIC_LEN: usize;
    /// The working length: the static one if there is one, else `dimension`.
    #[doc(hidden)]
    #[inline(always)]
    fn working_len(dimension: usize) -> usize {
        if Self::STATIC_LEN != 0 {
            Self::STATIC_LEN
        } else {
            dimension
        }
    }
}

impl<const N: usize> StateVector for [f64; N] {
    fn zeros(_dimension: usize) -> Self {
        [0.0; N]
    }
    fn as_slice(&self) -> &[f64] {
        self
    }
    fn as_mut_slice(&mut self) -> &mut [f64] {
        self
    }
    fn set_dimension(&mut self, _dimension: usize) {}
    fn fits(dimension: usize) -> bool {
        dimension == N
    }
    const STATIC_LEN: usize = N;
}

impl StateVector for Vec<f64> {
    fn zeros(dimension: usize) -> Self {
        vec![0.0; dimension]
    }
    fn as_slice(&self) -> &[f64] {
        self
    }
    fn as_mut_slice(&mut self) -> &mut [f64] {
        self
    }
    fn set_dimension(&mut self, dimension: usize) {
        if self.len() != dimension {
            self.resize(dimension, 0.0);
        }
    }
    fn fits(_dimension: usize) -> bool {
        true
    }
    const STATIC_LEN: usize = 0;
}

/// Checks that the system's dimension, the state's length and the storage agree.
pub(crate) fn check_dimension<S: StateVector>(
    sys_dimension: usize,
    x: &S,
    what: &'static str,
) -> Result<()> {
    let len = x.as_slice().len();
    if len != sys_dimension || !S::fits(sys_dimension) {
        return Err(Error::DimensionMismatch {
            what,
            expected: (sys_dimension, 1),
            found: (len, 1),
        });
    }
    Ok(())
}

/// A relative or absolute tolerance: one value for every component, or one per component.
///
/// Converts from `f64` (scalar) and `Vec<f64>` (per component).
///
/// # Examples
/// ```
/// use kendali::integrate::Tolerance;
/// let scalar: Tolerance = 1e-6.into();
/// let vector: Tolerance = vec![1e-6, 1e-9].into();
/// assert_eq!(scalar.component(5), 1e-6);
/// assert_eq!(vector.component(1), 1e-9);
/// ```
#[derive(Debug, Clone, PartialEq)]
pub enum Tolerance {
    /// The same value for every component.
    Scalar(f64),
    /// One value per component (length = the system's dimension).
    PerComponent(Vec<f64>),
}

impl Tolerance {
    /// The value for component `i`.
    ///
    /// # Panics
    /// If the tolerance is per component and `i` is out of range (the solvers check the length
    /// against the system's dimension before integrating).
    ///
    /// # Examples
    /// ```
    /// use kendali::integrate::Tolerance;
    /// assert_eq!(Tolerance::Scalar(1e-3).component(0), 1e-3);
    /// ```
    #[track_caller]
    #[must_use]
    pub fn component(&self, i: usize) -> f64 {
        match self {
            Tolerance::Scalar(v) => *v,
            Tolerance::PerComponent(v) => v[i],
        }
    }

    /// Checks positivity/finiteness (`allow_zero` for absolute tolerances) and the length.
    pub(crate) fn validate(
        &self,
        name: &'static str,
        dimension: usize,
        allow_zero: bool,
    ) -> Result<()> {
        let check = |v: f64| -> Result<()> {
            let ok = v.is_finite() && (v > 0.0 || (allow_zero && v == 0.0));
            if ok {
                Ok(())
            } else {
                Err(Error::InvalidParameter {
                    name,
                    value: v,
                    reason: "a tolerance must be finite and positive (an absolute one may be zero)",
                })
            }
        };
        match self {
            Tolerance::Scalar(v) => check(*v),
            Tolerance::PerComponent(values) => {
                if values.len() != dimension {
                    return Err(Error::DimensionMismatch {
                        what: name,
                        expected: (dimension, 1),
                        found: (values.len(), 1),
                    });
                }
                values.iter().try_for_each(|&v| check(v))
            }
        }
    }
}

impl From<f64> for Tolerance {
    fn from(v: f64) -> Self {
        Tolerance::Scalar(v)
    }
}

impl From<Vec<f64>> for Tolerance {
    fn from(v: Vec<f64>) -> Self {
        Tolerance::PerComponent(v)
    }
}

/// Work counters of an integration.
///
/// Explicit methods leave the Jacobian and LU counters at zero. Rejected steps count steps
/// whose error estimate exceeded the tolerance (their work is included in `rhs_evaluations`).
///
/// # Examples
/// ```
/// use kendali::integrate::IntegrationStats;
/// let s = IntegrationStats::default();
/// assert_eq!(s.accepted_steps + s.rejected_steps, 0);
/// ```
#[derive(Debug, Clone, Copy, Default, PartialEq, Eq)]
pub struct IntegrationStats {
    /// Calls of [`OdeSystem::rhs`] made by the solver (including those for the initial step
    /// size and for the ∂f/∂t estimate; not those inside a default finite-difference Jacobian).
    pub rhs_evaluations: usize,
    /// Accepted steps.
    pub accepted_steps: usize,
    /// Rejected steps (error too large, or a singular stage matrix).
    pub rejected_steps: usize,
    /// Calls of [`OdeSystem::jacobian`].
    pub jacobian_evaluations: usize,
    /// LU decompositions of the stage matrix.
    pub lu_decompositions: usize,
}

impl IntegrationStats {
    /// Total steps attempted (accepted + rejected).
    ///
    /// # Examples
    /// ```
    /// use kendali::integrate::IntegrationStats;
    /// let s = IntegrationStats { accepted_steps: 3, rejected_steps: 1, ..Default::default() };
    /// assert_eq!(s.steps(), 4);
    /// ```
    #[must_use]
    pub fn steps(&self) -> usize {
        self.accepted_steps + self.rejected_steps
    }
}

/// A computed trajectory: times, states, recorded events and the work counters.
///
/// # Examples
/// ```
/// use kendali::integrate::{ClosureSystem, FixedStep, Rk4};
/// let sys = ClosureSystem::new(1, |_t, x: &[f64], dx: &mut [f64]| dx[0] = -x[0]);
/// let sol = Rk4::new().integrate(&sys, &[1.0], &[0.0, 0.5, 1.0])?;
/// assert_eq!(sol.times(), &[0.0, 0.5, 1.0]);
/// assert!((sol.states()[2][0] - (-1.0f64).exp()).abs() < 1e-3);
/// assert_eq!(sol.stats().rhs_evaluations, 8);
/// # Ok::<(), kendali::Error>(())
/// ```
#[derive(Debug, Clone)]
pub struct Solution<S> {
    times: Vec<f64>,
    states: Vec<S>,
    events: Vec<EventRecord<S>>,
    stopped_by: Option<usize>,
    stats: IntegrationStats,
}

impl<S: StateVector> Solution<S> {
    pub(crate) fn new() -> Self {
        Self {
            times: Vec::new(),
            states: Vec::new(),
            events: Vec::new(),
            stopped_by: None,
            stats: IntegrationStats::default(),
        }
    }

    pub(crate) fn push(&mut self, t: f64, x: &S) {
        self.times.push(t);
        self.states.push(x.clone());
    }

    /// The output times.
    ///
    /// # Examples
    /// ```
    /// use kendali::integrate::{ClosureSystem, Euler, FixedStep};
    /// let sys = ClosureSystem::new(1, |_t, _x: &[f64], dx: &mut [f64]| dx[0] = 1.0);
    /// let sol = Euler::new().integrate(&sys, &[0.0], &[0.0, 2.0])?;
    /// assert_eq!(sol.times(), &[0.0, 2.0]);
    /// # Ok::<(), kendali::Error>(())
    /// ```
    #[must_use]
    pub fn times(&self) -> &[f64] {
        &self.times
    }

    /// The states at [`times`](Solution::times), one per time.
    ///
    /// # Examples
    /// ```
    /// use kendali::integrate::{ClosureSystem, Euler, FixedStep};
    /// let sys = ClosureSystem::new(1, |_t, _x: &[f64], dx: &mut [f64]| dx[0] = 1.0);
    /// let sol = Euler::new().integrate(&sys, &[0.0], &[0.0, 2.0])?;
    /// assert_eq!(sol.states()[1], [2.0]);
    /// # Ok::<(), kendali::Error>(())
    /// ```
    #[must_use]
    pub fn states(&self) -> &[S] {
        &self.states
    }

    /// The last time and state (the end of the integration, or where a terminal event stopped it).
    ///
    /// # Examples
    /// ```
    /// use kendali::integrate::{ClosureSystem, Euler, FixedStep};
    /// let sys = ClosureSystem::new(1, |_t, _x: &[f64], dx: &mut [f64]| dx[0] = 1.0);
    /// let sol = Euler::new().integrate(&sys, &[0.0], &[0.0, 1.0, 3.0])?;
    /// assert_eq!(sol.last(), Some((3.0, &[3.0])));
    /// # Ok::<(), kendali::Error>(())
    /// ```
    #[must_use]
    pub fn last(&self) -> Option<(f64, &S)> {
        Some((*self.times.last()?, self.states.last()?))
    }

    /// Events recorded, in time order (both recorded and terminal ones).
    ///
    /// # Examples
    /// ```
    /// use kendali::integrate::{ClosureSystem, Euler, FixedStep};
    /// let sys = ClosureSystem::new(1, |_t, _x: &[f64], dx: &mut [f64]| dx[0] = 1.0);
    /// let sol = Euler::new().integrate(&sys, &[0.0], &[0.0, 1.0])?;
    /// assert!(sol.events().is_empty());
    /// # Ok::<(), kendali::Error>(())
    /// ```
    #[must_use]
    pub fn events(&self) -> &[EventRecord<S>] {
        &self.events
    }

    /// The index (in the slice given to the solver) of the terminal event that stopped the
    /// integration, if one did.
    ///
    /// # Examples
    /// ```
    /// use kendali::integrate::{ClosureSystem, Euler, FixedStep};
    /// let sys = ClosureSystem::new(1, |_t, _x: &[f64], dx: &mut [f64]| dx[0] = 1.0);
    /// let sol = Euler::new().integrate(&sys, &[0.0], &[0.0, 1.0])?;
    /// assert_eq!(sol.stopped_by(), None);
    /// # Ok::<(), kendali::Error>(())
    /// ```
    #[must_use]
    pub fn stopped_by(&self) -> Option<usize> {
        self.stopped_by
    }

    /// Work counters of the integration that produced this solution.
    ///
    /// # Examples
    /// ```
    /// use kendali::integrate::{ClosureSystem, Heun, FixedStep};
    /// let sys = ClosureSystem::new(1, |_t, _x: &[f64], dx: &mut [f64]| dx[0] = 1.0);
    /// let sol = Heun::new().integrate(&sys, &[0.0], &[0.0, 1.0, 2.0])?;
    /// assert_eq!(sol.stats().rhs_evaluations, 4);
    /// # Ok::<(), kendali::Error>(())
    /// ```
    #[must_use]
    pub fn stats(&self) -> IntegrationStats {
        self.stats
    }

    /// Splits into (times, states).
    ///
    /// # Examples
    /// ```
    /// use kendali::integrate::{ClosureSystem, Euler, FixedStep};
    /// let sys = ClosureSystem::new(1, |_t, _x: &[f64], dx: &mut [f64]| dx[0] = 1.0);
    /// let (t, x) = Euler::new().integrate(&sys, &[0.0], &[0.0, 1.0])?.into_parts();
    /// assert_eq!((t.len(), x.len()), (2, 2));
    /// # Ok::<(), kendali::Error>(())
    /// ```
    #[must_use]
    pub fn into_parts(self) -> (Vec<f64>, Vec<S>) {
        (self.times, self.states)
    }
}

/// Weighted RMS norm √(1/n Σ (e_i/sc_i)²), sc_i = atol_i + rtol_i·max(|a_i|, |b_i|).
#[inline]
pub(crate) fn error_norm(
    err: &[f64],
    a: &[f64],
    b: &[f64],
    rtol: &Tolerance,
    atol: &Tolerance,
) -> f64 {
    let n = err.len();
    let mut sum = 0.0;
    match (rtol, atol) {
        (Tolerance::Scalar(r), Tolerance::Scalar(at)) => {
            for i in 0..n {
                let sc = at + r * a[i].abs().max(b[i].abs());
                let e = err[i] / sc;
                sum += e * e;
            }
        }
        _ => {
            for i in 0..n {
                let sc = atol.component(i) + rtol.component(i) * a[i].abs().max(b[i].abs());
                let e = err[i] / sc;
                sum += e * e;
            }
        }
    }
    (sum / n.max(1) as f64).sqrt()
}

/// Hairer's starting step size (HNW I, §II.4, and `HINIT` in dopri5.f) for a method of `order`.
///
/// `f0` is f(t0, x0); `x1`, `f1` are scratch. Makes one `rhs` call.
#[allow(clippy::too_many_arguments)]
pub(crate) fn initial_step<T: OdeSystem + ?Sized>(
    sys: &T,
    t0: f64,
    x0: &[f64],
    f0: &[f64],
    x1: &mut [f64],
    f1: &mut [f64],
    order: i32,
    h_max: f64,
    rtol: &Tolerance,
    atol: &Tolerance,
) -> f64 {
    let n = x0.len();
    let mut dnf = 0.0;
    let mut dny = 0.0;
    for i in 0..n {
        let sk = atol.component(i) + rtol.component(i) * x0[i].abs();
        dnf += (f0[i] / sk).powi(2);
        dny += (x0[i] / sk).powi(2);
    }
    let mut h = if dnf <= 1e-10 || dny <= 1e-10 {
        1e-6
    } else {
        (dny / dnf).sqrt() * 0.01
    };
    h = h.min(h_max);
    for i in 0..n {
        x1[i] = x0[i] + h * f0[i];
    }
    sys.rhs(t0 + h, x1, f1);
    let mut der2 = 0.0;
    for i in 0..n {
        let sk = atol.component(i) + rtol.component(i) * x0[i].abs();
        der2 += ((f1[i] - f0[i]) / sk).powi(2);
    }
    let der2 = der2.sqrt() / h;
    let der12 = der2.abs().max(dnf.sqrt());
    let h1 = if der12 <= 1e-15 {
        (h * 1e-3).max(1e-6)
    } else {
        (0.01 / der12).powf(1.0 / f64::from(order))
    };
    (100.0 * h).min(h1).min(h_max)
}

/// Validates a time span: finite, `t_end ≥ t0`.
pub(crate) fn check_span(t0: f64, t_end: f64) -> Result<()> {
    if !t0.is_finite() {
        return Err(Error::InvalidParameter {
            name: "t0",
            value: t0,
            reason: "the start time must be finite",
        });
    }
    if !t_end.is_finite() || t_end < t0 {
        return Err(Error::InvalidParameter {
            name: "t_end",
            value: t_end,
            reason: "the end time must be finite and not before t0 (integration runs forward)",
        });
    }
    Ok(())
}

/// Validates a grid of output times: finite, non-decreasing, not before `t0`.
pub(crate) fn check_times(t0: f64, times: &[f64]) -> Result<()> {
    let mut prev = t0;
    for &t in times {
        if !t.is_finite() || t < prev {
            return Err(Error::InvalidParameter {
                name: "times",
                value: t,
                reason: "output times must be finite, non-decreasing and not before t0",
            });
        }
        prev = t;
    }
    Ok(())
}

/// Checks that the initial state is finite.
pub(crate) fn check_initial<S: StateVector>(x0: &S) -> Result<()> {
    crate::error::check_finite("x0", x0.as_slice())
}

/// A view of one accepted step, with its continuous extension.
pub(crate) trait DenseStep {
    /// Start and end of the step.
    fn interval(&self) -> (f64, f64);
    /// State at t ∈ [t_old, t_new] from the continuous extension.
    fn state_at(&self, t: f64, out: &mut [f64]);
}

/// What the per-step observer tells the driver.
pub(crate) enum Flow {
    /// Go on.
    Continue,
    /// Stop at this time (inside the last step); the driver sets the state from the dense output.
    StopAt(f64),
}

/// The per-step observer of an adaptive driver.
pub(crate) type Observer<'o, S> = &'o mut dyn FnMut(&dyn DenseStep, &S) -> Flow;

/// An adaptive solver's core loop, shared by the output modes.
pub(crate) trait Adaptive<S: StateVector> {
    /// Integrates `x` from `t0` towards `t_end`, calling `observe` after every accepted step;
    /// returns the time reached (t_end, or a stop time chosen by the observer, with `x` set to
    /// the state there).
    fn run<T: OdeSystem + ?Sized>(
        &mut self,
        sys: &T,
        t0: f64,
        x: &mut S,
        t_end: f64,
        observe: Observer<'_, S>,
    ) -> Result<f64>;
    /// Counters of the last run.
    fn stats(&self) -> IntegrationStats;
}

/// Records every accepted step.
pub(crate) fn drive_steps<A: Adaptive<S>, S: StateVector, T: OdeSystem + ?Sized>(
    solver: &mut A,
    sys: &T,
    t0: f64,
    x0: &S,
    t_end: f64,
) -> Result<Solution<S>> {
    let mut solution = Solution::new();
    solution.push(t0, x0);
    let mut x = x0.clone();
    solver.run(sys, t0, &mut x, t_end, &mut |step, x_new| {
        solution.push(step.interval().1, x_new);
        Flow::Continue
    })?;
    solution.stats = solver.stats();
    Ok(solution)
}

/// Records the state at requested times from the dense output.
pub(crate) fn drive_at_times<A: Adaptive<S>, S: StateVector, T: OdeSystem + ?Sized>(
    solver: &mut A,
    sys: &T,
    t0: f64,
    x0: &S,
    times: &[f64],
) -> Result<Solution<S>> {
    let Some(&t_end) = times.last() else {
        return Err(Error::EmptyInput { what: "times" });
    };
    check_times(t0, times)?;
    let mut solution = Solution::new();
    let mut next = 0;
    while next < times.len() && times[next] == t0 {
        solution.push(t0, x0);
        next += 1;
    }
    let mut x = x0.clone();
    let mut buffer = S::zeros(x0.as_slice().len());
    solver.run(sys, t0, &mut x, t_end, &mut |step, x_new| {
        let (_, t_new) = step.interval();
        while next < times.len() && times[next] <= t_new {
            let t = times[next];
            if t == t_new {
                solution.push(t, x_new);
            } else {
                step.state_at(t, buffer.as_mut_slice());
                solution.push(t, &buffer);
            }
            next += 1;
        }
        Flow::Continue
    })?;
    solution.stats = solver.stats();
    Ok(solution)
}

/// Records every accepted step and the events; stops at a terminal event.
pub(crate) fn drive_events<A: Adaptive<S>, S: StateVector, T: OdeSystem + ?Sized>(
    solver: &mut A,
    sys: &T,
    t0: f64,
    x0: &S,
    t_end: f64,
    events: &[Event<'_>],
) -> Result<Solution<S>> {
    check_dimension(sys.dimension(), x0, "x0 (state length vs system dimension)")?;
    let mut driver = events::EventDriver::new(events, t0, x0)?;
    let mut solution = Solution::new();
    solution.push(t0, x0);
    let mut records: Vec<EventRecord<S>> = Vec::new();
    let mut x = x0.clone();
    let t_reached = solver.run(sys, t0, &mut x, t_end, &mut |step, x_new| {
        let flow = driver.observe(step, x_new, &mut records);
        if let Flow::Continue = flow {
            solution.push(step.interval().1, x_new);
        }
        flow
    })?;
    if driver.stopped_by().is_some() {
        solution.push(t_reached, &x);
    }
    solution.stopped_by = driver.stopped_by();
    solution.events = records;
    solution.stats = solver.stats();
    Ok(solution)
}
