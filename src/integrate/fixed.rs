//! Fixed-step explicit Runge–Kutta methods: Euler, Heun and the classic RK4.
//!
//! For x' = f(t, x) and a step h (HNW I, §II.1):
//! - **Euler** (order 1): `x₁ = x₀ + h·f(t₀, x₀)`.
//! - **Heun** (explicit trapezoid, order 2): `k₁ = f(t₀, x₀)`, `k₂ = f(t₀ + h, x₀ + h·k₁)`,
//!   `x₁ = x₀ + h/2·(k₁ + k₂)`.
//! - **RK4** (Kutta 1901, order 4): `k₁ = f(t₀, x₀)`, `k₂ = f(t₀ + h/2, x₀ + h/2·k₁)`,
//!   `k₃ = f(t₀ + h/2, x₀ + h/2·k₂)`, `k₄ = f(t₀ + h, x₀ + h·k₃)`,
//!   `x₁ = x₀ + h/6·(k₁ + 2k₂ + 2k₃ + k₄)`.
//!
//! The global error after a fixed time is O(h^p) with p the order; `tests/integrate.rs`
//! measures p. There is no error control: choose h well below the fastest time constant.
//!
//! # Example
//! The order shows in the error: on x' = −x (x(1) = e^(−1)), halving h divides the error of
//! Euler by about 2 and that of RK4 by about 2⁴ = 16.
//! ```rust
//! use kendali::integrate::{ClosureSystem, Euler, FixedStep, Rk4};
//! let sys = ClosureSystem::new(1, |_t, x: &[f64], dx: &mut [f64]| dx[0] = -x[0]);
//! let grid = |n: usize| (0..=n).map(|i| i as f64 / n as f64).collect::<Vec<f64>>();
//! let err = |x: &[[f64; 1]]| (x.last().unwrap()[0] - (-1.0f64).exp()).abs();
//! let euler = err(Euler::new().integrate(&sys, &[1.0], &grid(100))?.states())
//!     / err(Euler::new().integrate(&sys, &[1.0], &grid(200))?.states());
//! let rk4 = err(Rk4::new().integrate(&sys, &[1.0], &grid(20))?.states())
//!     / err(Rk4::new().integrate(&sys, &[1.0], &grid(40))?.states());
//! assert!((euler - 2.0).abs() < 0.05 && (rk4 - 16.0).abs() < 0.5);
//! # Ok::<(), kendali::Error>(())
//! ```

use super::{
    check_dimension, check_initial, check_times, IntegrationStats, OdeSystem, Solution, StateVector,
};
use crate::{Error, Result};

/// A fixed-step one-step method.
///
/// # Examples
/// ```
/// use kendali::integrate::{ClosureSystem, FixedStep, Heun};
/// let sys = ClosureSystem::new(1, |t, _x: &[f64], dx: &mut [f64]| dx[0] = t);
/// let mut x = [0.0];
/// Heun::new().step(&sys, 0.0, &mut x, 1.0);
/// assert_eq!(x[0], 0.5); // Heun integrates linear-in-t right-hand sides exactly
/// ```
pub trait FixedStep<S: StateVector> {
    /// Order of accuracy p (global error O(hᵖ)).
    const ORDER: u32;
    /// Calls of [`OdeSystem::rhs`] per step.
    const RHS_PER_STEP: usize;

    /// Advances `x` from t to t + h in place. Does not check the result for finiteness (the
    /// caller's loop decides; [`integrate`](FixedStep::integrate) does check).
    ///
    /// # Panics
    /// If `x.len() != sys.dimension()`.
    #[track_caller]
    fn step<T: OdeSystem + ?Sized>(&mut self, sys: &T, t: f64, x: &mut S, h: f64);

    /// After a [`step`](FixedStep::step): the estimate of |h·λ| for the fastest mode the step
    /// saw, and the radius of the method's stability region along the real and imaginary
    /// axes, or `None` if the method cannot tell (Euler). λ is estimated from the stage
    /// derivatives as ‖f(g₃) − f(g₂)‖/‖g₃ − g₂‖ (Hairer & Wanner, *Solving ODEs II*, §IV.2,
    /// stiffness detection). [`integrate`](FixedStep::integrate) refuses a run whose
    /// estimate stays above the radius while the state grows (see
    /// [`UNSTABLE_STEPS_LIMIT`]).
    ///
    /// # Examples
    /// ```
    /// use kendali::integrate::{ClosureSystem, FixedStep, Rk4};
    /// let sys = ClosureSystem::new(1, |_t, x: &[f64], dx: &mut [f64]| dx[0] = -10.0 * x[0]);
    /// let mut rk4 = Rk4::new();
    /// let mut x = [1.0];
    /// rk4.step(&sys, 0.0, &mut x, 0.5);
    /// let (h_lambda, radius) = rk4.stability_estimate().unwrap();
    /// assert!((h_lambda - 5.0).abs() < 1e-12 && h_lambda > radius);
    /// ```
    fn stability_estimate(&self) -> Option<(f64, f64)> {
        None
    }

    /// Integrates from `x0` at `times[0]` through the grid `times`, one step per interval, and
    /// returns the state at every grid time (the first being `x0`).
    ///
    /// # Errors
    /// - [`Error::EmptyInput`] if `times` is empty;
    /// - [`Error::InvalidParameter`] if `times` is not finite and non-decreasing;
    /// - [`Error::DimensionMismatch`] if `x0` does not have `sys.dimension()` entries;
    /// - [`Error::NonFinite`] if `x0` is not finite;
    /// - [`Error::NonFiniteState`] with the time reached if the state becomes NaN or infinite;
    /// - [`Error::StepOutsideStability`] when, for [`UNSTABLE_STEPS_LIMIT`] steps in a row,
    ///   the state grows while the step lies outside the method's stability region (by
    ///   [`stability_estimate`](FixedStep::stability_estimate)): a growth caused by the step,
    ///   whose result would be finite but wrong.
    ///
    /// # Examples
    /// ```
    /// use kendali::integrate::{ClosureSystem, Euler, FixedStep};
    /// let sys = ClosureSystem::new(1, |_t, x: &[f64], dx: &mut [f64]| dx[0] = x[0]);
    /// let sol = Euler::new().integrate(&sys, &[1.0], &[0.0, 0.5, 1.0])?;
    /// assert_eq!(sol.states()[2][0], 2.25); // (1 + 0.5)²
    /// # Ok::<(), kendali::Error>(())
    /// ```
    fn integrate<T: OdeSystem + ?Sized>(
        &mut self,
        sys: &T,
        x0: &S,
        times: &[f64],
    ) -> Result<Solution<S>> {
        let Some(&t0) = times.first() else {
            return Err(Error::EmptyInput { what: "times" });
        };
        check_times(t0, times)?;
        check_dimension(sys.dimension(), x0, "x0 (state length vs system dimension)")?;
        check_initial(x0)?;
        let mut solution = Solution::new();
        let mut x = x0.clone();
        solution.push(t0, &x);
        let mut guard = StabilityGuard::default();
        for w in times.windows(2) {
            let before = max_abs(x.as_slice());
            self.step(sys, w[0], &mut x, w[1] - w[0]);
            if x.as_slice().iter().any(|v| !v.is_finite()) {
                return Err(Error::NonFiniteState { t: w[1] });
            }
            guard.check(
                self.stability_estimate(),
                max_abs(x.as_slice()) > before,
                w[0],
                w[1] - w[0],
            )?;
            solution.push(w[1], &x);
        }
        let steps = times.len() - 1;
        solution.stats = IntegrationStats {
            rhs_evaluations: steps * Self::RHS_PER_STEP,
            accepted_steps: steps,
            ..IntegrationStats::default()
        };
        Ok(solution)
    }
}

/// Consecutive steps outside the stability region, with the state growing, after which a
/// fixed-step run is refused with [`Error::StepOutsideStability`].
pub const UNSTABLE_STEPS_LIMIT: usize = 8;

/// The largest |component| of a state.
pub(crate) fn max_abs(x: &[f64]) -> f64 {
    x.iter().fold(0.0, |m, v| m.max(v.abs()))
}

/// Counts consecutive growing steps outside the stability region.
#[derive(Default)]
pub(crate) struct StabilityGuard {
    count: usize,
}

impl StabilityGuard {
    /// Updates the count after a step from `t` of size `h`; errors once it reaches the limit.
    pub(crate) fn check(
        &mut self,
        estimate: Option<(f64, f64)>,
        grew: bool,
        t: f64,
        h: f64,
    ) -> Result<()> {
        match estimate {
            Some((h_lambda, radius)) if grew && h_lambda > radius => {
                self.count += 1;
                if self.count >= UNSTABLE_STEPS_LIMIT {
                    return Err(Error::StepOutsideStability {
                        t,
                        h,
                        h_lambda,
                        h_max: 0.9 * h * radius / h_lambda,
                    });
                }
            }
            _ => self.count = 0,
        }
        Ok(())
    }
}

/// ‖a − b‖₂ / ‖c − d‖₂ (0 when the numerator is 0); `d = None` stands for zeros.
fn difference_ratio(a: &[f64], b: &[f64], c: &[f64], d: Option<&[f64]>) -> f64 {
    let num: f64 = a.iter().zip(b).map(|(x, y)| (x - y) * (x - y)).sum();
    let den: f64 = match d {
        Some(d) => c.iter().zip(d).map(|(x, y)| (x - y) * (x - y)).sum(),
        None => c.iter().map(|x| x * x).sum(),
    };
    if num == 0.0 {
        0.0
    } else {
        (num / den).sqrt()
    }
}

#[track_caller]
fn assert_len(len: usize, dimension: usize) {
    assert_eq!(
        len, dimension,
        "state length must equal the system's dimension"
    );
}

/// Forward Euler, order 1 (one `rhs` call per step).
///
/// # Examples
/// ```
/// use kendali::integrate::{ClosureSystem, Euler, FixedStep};
/// let sys = ClosureSystem::new(1, |_t, x: &[f64], dx: &mut [f64]| dx[0] = -x[0]);
/// let mut x = vec![1.0];
/// Euler::new().step(&sys, 0.0, &mut x, 0.1);
/// assert_eq!(x[0], 0.9);
/// ```
#[derive(Debug, Clone)]
pub struct Euler<S> {
    k1: S,
}

/// Heun's method (explicit trapezoid), order 2 (two `rhs` calls per step).
///
/// # Examples
/// ```
/// use kendali::integrate::{ClosureSystem, FixedStep, Heun};
/// let sys = ClosureSystem::new(1, |_t, x: &[f64], dx: &mut [f64]| dx[0] = -x[0]);
/// let mut x = [1.0];
/// Heun::new().step(&sys, 0.0, &mut x, 0.1);
/// assert!((x[0] - 0.905).abs() < 1e-15); // 1 − h + h²/2
/// ```
#[derive(Debug, Clone)]
pub struct Heun<S> {
    k1: S,
    k2: S,
    tmp: S,
}

/// The classic fourth-order Runge–Kutta method (four `rhs` calls per step).
///
/// # Examples
/// ```
/// use kendali::integrate::{ClosureSystem, FixedStep, Rk4};
/// let sys = ClosureSystem::new(2, |_t, x: &[f64], dx: &mut [f64]| {
///     dx[0] = x[1];
///     dx[1] = -x[0];
/// });
/// let mut rk4 = Rk4::new();
/// let mut x = [1.0, 0.0];
/// let h = 0.01;
/// for i in 0..100 {
///     rk4.step(&sys, i as f64 * h, &mut x, h);
/// }
/// assert!((x[0] - 1.0f64.cos()).abs() < 1e-9);
/// ```
#[derive(Debug, Clone)]
pub struct Rk4<S> {
    k1: S,
    k2: S,
    k3: S,
    k4: S,
    tmp: S,
}

macro_rules! constructors {
    ($name:ident { $($field:ident),* }) => {
        impl<S: StateVector> $name<S> {
            /// A stepper with empty work buffers (sized on the first step; for `[f64; N]` they
            /// are inline and never allocate).
            ///
            /// # Examples
            /// ```
            #[doc = concat!("use kendali::integrate::", stringify!($name), ";")]
            #[doc = concat!("let _stepper = ", stringify!($name), "::<[f64; 3]>::new();")]
            /// ```
            #[must_use]
            pub fn new() -> Self {
                Self { $($field: S::zeros(0)),* }
            }

            fn size_buffers(&mut self, n: usize) {
                $(self.$field.set_dimension(n);)*
            }
        }

        impl<S: StateVector> Default for $name<S> {
            fn default() -> Self {
                Self::new()
            }
        }
    };
}

constructors!(Euler { k1 });
constructors!(Heun { k1, k2, tmp });
constructors!(Rk4 {
    k1,
    k2,
    k3,
    k4,
    tmp
});

impl<S: StateVector> FixedStep<S> for Euler<S> {
    const ORDER: u32 = 1;
    const RHS_PER_STEP: usize = 1;

    #[track_caller]
    fn step<T: OdeSystem + ?Sized>(&mut self, sys: &T, t: f64, x: &mut S, h: f64) {
        let n = sys.dimension();
        assert_len(x.as_slice().len(), n);
        self.size_buffers(n);
        let n = S::working_len(n);
        let k1 = &mut self.k1.as_mut_slice()[..n];
        let x = &mut x.as_mut_slice()[..n];
        sys.rhs(t, x, k1);
        for i in 0..n {
            x[i] += h * k1[i];
        }
    }
}

impl<S: StateVector> FixedStep<S> for Heun<S> {
    const ORDER: u32 = 2;
    const RHS_PER_STEP: usize = 2;

    #[track_caller]
    fn step<T: OdeSystem + ?Sized>(&mut self, sys: &T, t: f64, x: &mut S, h: f64) {
        let n = sys.dimension();
        assert_len(x.as_slice().len(), n);
        self.size_buffers(n);
        let n = S::working_len(n);
        let (k1, k2, tmp) = (
            &mut self.k1.as_mut_slice()[..n],
            &mut self.k2.as_mut_slice()[..n],
            &mut self.tmp.as_mut_slice()[..n],
        );
        let x = &mut x.as_mut_slice()[..n];
        sys.rhs(t, x, k1);
        for i in 0..n {
            tmp[i] = x[i] + h * k1[i];
        }
        sys.rhs(t + h, tmp, k2);
        let half = 0.5 * h;
        for i in 0..n {
            x[i] += half * (k1[i] + k2[i]);
        }
    }

    fn stability_estimate(&self) -> Option<(f64, f64)> {
        // g₂ − g₁ = h·k₁, so |h·λ| ≈ ‖k₂ − k₁‖/‖k₁‖; Heun's region reaches −2 on the real axis
        let k1 = self.k1.as_slice();
        Some((difference_ratio(self.k2.as_slice(), k1, k1, None), 2.0))
    }
}

impl<S: StateVector> FixedStep<S> for Rk4<S> {
    const ORDER: u32 = 4;
    const RHS_PER_STEP: usize = 4;

    #[track_caller]
    fn step<T: OdeSystem + ?Sized>(&mut self, sys: &T, t: f64, x: &mut S, h: f64) {
        let n = sys.dimension();
        assert_len(x.as_slice().len(), n);
        self.size_buffers(n);
        let n = S::working_len(n);
        let k1 = &mut self.k1.as_mut_slice()[..n];
        let k2 = &mut self.k2.as_mut_slice()[..n];
        let k3 = &mut self.k3.as_mut_slice()[..n];
        let k4 = &mut self.k4.as_mut_slice()[..n];
        let tmp = &mut self.tmp.as_mut_slice()[..n];
        let x = &mut x.as_mut_slice()[..n];
        let half = 0.5 * h;
        sys.rhs(t, x, k1);
        for i in 0..n {
            tmp[i] = x[i] + half * k1[i];
        }
        sys.rhs(t + half, tmp, k2);
        for i in 0..n {
            tmp[i] = x[i] + half * k2[i];
        }
        sys.rhs(t + half, tmp, k3);
        for i in 0..n {
            tmp[i] = x[i] + h * k3[i];
        }
        sys.rhs(t + h, tmp, k4);
        let sixth = h / 6.0;
        for i in 0..n {
            x[i] += sixth * (k1[i] + 2.0 * (k2[i] + k3[i]) + k4[i]);
        }
    }

    fn stability_estimate(&self) -> Option<(f64, f64)> {
        // g₃ − g₂ = h/2·(k₂ − k₁), so |h·λ| ≈ 2‖k₃ − k₂‖/‖k₂ − k₁‖; the RK4 region reaches
        // −2.785 on the real axis and ±2.828i on the imaginary one
        let (k1, k2, k3) = (self.k1.as_slice(), self.k2.as_slice(), self.k3.as_slice());
        Some((2.0 * difference_ratio(k3, k2, k2, Some(k1)), 2.83))
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::integrate::ClosureSystem;

    #[test]
    fn rk4_is_exact_for_cubic_in_t() {
        // x' = 4t³ → x = t⁴; RK4 (Simpson's rule here) integrates cubics exactly.
        let sys = ClosureSystem::new(1, |t, _x: &[f64], dx: &mut [f64]| dx[0] = 4.0 * t * t * t);
        let mut x = [0.0];
        Rk4::new().step(&sys, 0.0, &mut x, 1.0);
        assert!((x[0] - 1.0).abs() < 1e-15);
    }

    #[test]
    fn integrate_reports_non_finite_state_with_time() {
        let sys = ClosureSystem::new(1, |_t, x: &[f64], dx: &mut [f64]| dx[0] = x[0] * x[0]);
        let times: Vec<f64> = (0..200).map(|i| i as f64 * 0.1).collect();
        let err = Rk4::new().integrate(&sys, &[1.0], &times).unwrap_err();
        assert!(matches!(err, Error::NonFiniteState { t } if t > 0.9));
    }

    #[test]
    fn integrate_rejects_bad_input() {
        let sys = ClosureSystem::new(2, |_t, _x: &[f64], dx: &mut [f64]| dx.fill(0.0));
        assert!(matches!(
            Euler::new().integrate(&sys, &vec![0.0], &[0.0, 1.0]),
            Err(Error::DimensionMismatch { .. })
        ));
        assert!(matches!(
            Euler::new().integrate(&sys, &[0.0, 0.0], &[]),
            Err(Error::EmptyInput { .. })
        ));
        assert!(matches!(
            Euler::new().integrate(&sys, &[0.0, 0.0], &[1.0, 0.0]),
            Err(Error::InvalidParameter { .. })
        ));
        assert!(matches!(
            Euler::new().integrate(&sys, &[f64::NAN, 0.0], &[0.0, 1.0]),
            Err(Error::NonFinite { .. })
        ));
    }

    #[test]
    #[should_panic(expected = "state length")]
    fn step_panics_on_wrong_length() {
        let sys = ClosureSystem::new(2, |_t, _x: &[f64], dx: &mut [f64]| dx.fill(0.0));
        Rk4::new().step(&sys, 0.0, &mut vec![0.0], 0.1);
    }
}
