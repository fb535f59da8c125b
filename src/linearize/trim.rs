//! Equilibrium search ("trim"): solve f(x, u) = 0 for chosen free states and inputs.
//!
//! # Method
//! Collect the free variables in z (free states first, then free inputs, in the order given)
//! and the chosen rows of f in r(z). Each iteration solves the linearised equations
//! `J·δ = −r` with the exact Jacobian `J = ∂r/∂z` (dual numbers) in the least-squares sense
//! (SVD; for a square nonsingular J this is Newton's step, for more equations than unknowns
//! Gauss–Newton), then halves the step until ‖r‖₂ decreases (at most 30 halvings). It stops
//! when ‖r‖∞ ≤ `residual_tolerance`. Newton converges quadratically from a close enough guess
//! (Dennis & Schnabel, *Numerical Methods for Unconstrained Optimization and Nonlinear
//! Equations*, SIAM 1996, ch. 5–6); the guess also selects the root (a rotor speed of
//! −Ω₀ balances gravity as well as +Ω₀).
//!
//! # Errors
//! A rank-deficient J (some free variable does not affect the chosen equations at the
//! current point, or two act identically) is [`Error::Singular`]; no convergence within the
//! iteration budget (for example an over-determined system with no exact solution) is
//! [`Error::NotConverged`].
//!
//! # Example
//! A tank h' = u − √h (output h) balances a constant inflow u = 1.5 at h = u² = 2.25. The level is
//! the free state; Newton starts from the guess h = 1 and the inflow stays fixed.
//! ```rust
//! use kendali::linearize::{trim, NonlinearModel, Scalar, TrimOptions, TrimSpec};
//! struct Tank;
//! impl NonlinearModel for Tank {
//!     fn states(&self) -> usize { 1 }
//!     fn inputs(&self) -> usize { 1 }
//!     fn outputs(&self) -> usize { 1 }
//!     fn dynamics<T: Scalar>(&self, x: &[T], u: &[T], dx: &mut [T]) { dx[0] = u[0] - x[0].sqrt(); }
//!     fn output<T: Scalar>(&self, x: &[T], _u: &[T], y: &mut [T]) { y[0] = x[0]; }
//! }
//! let spec = TrimSpec { x: vec![1.0], u: vec![1.5], free_states: vec![0], ..Default::default() };
//! let p = trim(&Tank, &spec, TrimOptions::default())?;
//! assert!((p.x[0] - 2.25).abs() < 1e-9 && p.u == [1.5]);
//! assert!(p.residual <= 1e-9);
//! # Ok::<(), kendali::Error>(())
//! ```

use nalgebra::{DMatrix, DVector};

use super::{check_point, Dual, NonlinearModel};
use crate::{Error, Result};

/// What to solve for: the starting point, which variables are free, which equations to zero.
///
/// Fixed variables keep their values from `x`/`u`; free ones start there.
///
/// # Examples
/// ```
/// use kendali::linearize::TrimSpec;
/// let spec = TrimSpec { x: vec![0.3, 0.0], u: vec![0.0], free_inputs: vec![0], ..Default::default() };
/// assert!(spec.free_states.is_empty() && spec.equations.is_none());
/// ```
#[derive(Debug, Clone, Default, PartialEq)]
pub struct TrimSpec {
    /// State: fixed values and guesses of the free states (length n).
    pub x: Vec<f64>,
    /// Input: fixed values and guesses of the free inputs (length m).
    pub u: Vec<f64>,
    /// Indices of the free states.
    pub free_states: Vec<usize>,
    /// Indices of the free inputs.
    pub free_inputs: Vec<usize>,
    /// Rows of f to drive to zero; `None` (default) means all n rows.
    pub equations: Option<Vec<usize>>,
}

/// The largest [`TrimOptions::max_iterations`] [`trim`] accepts (a bound on its run time;
/// Newton converges in a handful of iterations when it converges at all).
pub const MAX_TRIM_ITERATIONS: usize = 10_000;

/// Stopping rules of [`trim`].
///
/// # Examples
/// ```
/// use kendali::linearize::TrimOptions;
/// assert_eq!(TrimOptions::default().max_iterations, 50);
/// ```
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct TrimOptions {
    /// Converged when max |f_i| over the chosen rows is ≤ this (model units). Default 1e-9.
    pub residual_tolerance: f64,
    /// Iteration budget, 1 to [`MAX_TRIM_ITERATIONS`]. Default 50.
    pub max_iterations: usize,
    /// Singular values below `singular_tolerance·σ_max` count as zero. Default 1e-12.
    pub singular_tolerance: f64,
}

impl Default for TrimOptions {
    fn default() -> Self {
        Self {
            residual_tolerance: 1e-9,
            max_iterations: 50,
            singular_tolerance: 1e-12,
        }
    }
}

/// An equilibrium found by [`trim`].
///
/// # Examples
/// ```
/// use kendali::linearize::{trim, TrimOptions, TrimSpec};
/// use kendali::plants::DualRotorBeam;
/// let beam = DualRotorBeam::published().with_masses(0.2, 0.1)?;
/// let spec = TrimSpec { x: vec![0.3, 0.0], u: vec![0.0], free_inputs: vec![0], ..Default::default() };
/// let p = trim(&beam, &spec, TrimOptions::default())?;
/// assert!((p.u[0] - 0.1 * 9.81 * 0.3f64.cos()).abs() < 1e-12); // F = (M1 − M2)·g·cos θ0
/// assert!(p.residual <= 1e-9 && p.iterations >= 1);
/// # Ok::<(), kendali::Error>(())
/// ```
#[derive(Debug, Clone, PartialEq)]
pub struct TrimPoint {
    /// The state at equilibrium.
    pub x: Vec<f64>,
    /// The input at equilibrium.
    pub u: Vec<f64>,
    /// max |f_i| over the chosen rows at (x, u).
    pub residual: f64,
    /// Newton iterations taken.
    pub iterations: usize,
}

fn check_indices(what: &'static str, idx: &[usize], len: usize) -> Result<()> {
    for (k, &i) in idx.iter().enumerate() {
        if i >= len {
            return Err(Error::IndexOutOfRange {
                what,
                index: i,
                len,
            });
        }
        if idx[..k].contains(&i) {
            return Err(Error::InvalidParameter {
                name: what,
                value: i as f64,
                reason: "an index is listed twice",
            });
        }
    }
    Ok(())
}

/// Finds (x, u) with f(x, u) = 0 on the chosen rows by varying the free variables of `spec`;
/// see the [module documentation](self) for the method.
///
/// # Errors
/// - [`Error::DimensionMismatch`], [`Error::NonFinite`] for a bad starting point;
/// - [`Error::IndexOutOfRange`] / [`Error::InvalidParameter`] for bad or repeated indices,
///   [`Error::EmptyInput`] when nothing is free or no equation is chosen;
/// - [`Error::Singular`] when the Jacobian of the chosen rows with respect to the free
///   variables is rank-deficient at an iterate;
/// - [`Error::InvalidParameter`] for `max_iterations` outside 1..=[`MAX_TRIM_ITERATIONS`]
///   or a tolerance that is not finite and positive;
/// - [`Error::NonFinite`] when the residual or the Jacobian becomes non-finite at an iterate;
/// - [`Error::NotConverged`] after `max_iterations`.
///
/// # Examples
/// ```
/// use kendali::linearize::{trim, TrimOptions, TrimSpec};
/// use kendali::plants::Quadrotor;
/// let q = Quadrotor::published();
/// let mut x = vec![0.0; 16];
/// x[12..].fill(100.0); // rotor-speed guesses
/// let spec = TrimSpec { x, u: vec![0.0; 4], free_states: vec![12, 13, 14, 15],
///                       free_inputs: vec![0, 1, 2, 3], ..Default::default() };
/// let hover = trim(&q, &spec, TrimOptions::default())?;
/// let omega0 = (1.07 * 9.81 / (4.0 * 1.5108e-5)) as f64;
/// assert!((hover.x[12] - omega0.sqrt()).abs() < 1e-9);
/// # Ok::<(), kendali::Error>(())
/// ```
pub fn trim<M: NonlinearModel + ?Sized>(
    model: &M,
    spec: &TrimSpec,
    options: TrimOptions,
) -> Result<TrimPoint> {
    let (n, m) = (model.states(), model.inputs());
    check_point(n, m, &spec.x, &spec.u)?;
    check_indices("free state", &spec.free_states, n)?;
    check_indices("free input", &spec.free_inputs, m)?;
    let all: Vec<usize> = (0..n).collect();
    let rows: &[usize] = spec.equations.as_deref().unwrap_or(&all);
    check_indices("equation", rows, n)?;
    let k = spec.free_states.len() + spec.free_inputs.len();
    if k == 0 {
        return Err(Error::EmptyInput {
            what: "free variables (free_states and free_inputs)",
        });
    }
    if rows.is_empty() {
        return Err(Error::EmptyInput { what: "equations" });
    }
    if options.max_iterations == 0 || options.max_iterations > MAX_TRIM_ITERATIONS {
        return Err(Error::InvalidParameter {
            name: "max_iterations",
            value: options.max_iterations as f64,
            reason: "trim needs between 1 and MAX_TRIM_ITERATIONS (10000) Newton iterations",
        });
    }
    for (name, v) in [
        ("residual_tolerance", options.residual_tolerance),
        ("singular_tolerance", options.singular_tolerance),
    ] {
        if !(v.is_finite() && v > 0.0) {
            return Err(Error::InvalidParameter {
                name,
                value: v,
                reason: "must be finite and positive",
            });
        }
    }
    let mut x = spec.x.clone();
    let mut u = spec.u.clone();
    let mut fx = vec![0.0; n];
    let residual = |x: &[f64], u: &[f64], fx: &mut [f64]| -> DVector<f64> {
        model.dynamics::<f64>(x, u, fx);
        DVector::from_iterator(rows.len(), rows.iter().map(|&i| fx[i]))
    };
    let set = |x: &mut [f64], u: &mut [f64], j: usize, v: f64| {
        if j < spec.free_states.len() {
            x[spec.free_states[j]] = v;
        } else {
            u[spec.free_inputs[j - spec.free_states.len()]] = v;
        }
    };
    let get = |x: &[f64], u: &[f64], j: usize| -> f64 {
        if j < spec.free_states.len() {
            x[spec.free_states[j]]
        } else {
            u[spec.free_inputs[j - spec.free_states.len()]]
        }
    };
    let mut r = residual(&x, &u, &mut fx);
    let mut xd = vec![Dual::default(); n];
    let mut ud = vec![Dual::default(); m];
    let mut fd = vec![Dual::default(); n];
    for iteration in 0..=options.max_iterations {
        let norm_inf = r.amax();
        if !norm_inf.is_finite() {
            return Err(Error::NonFinite {
                what: "trim residual f(x, u)",
                index: r.iter().position(|v| !v.is_finite()).unwrap_or(0),
            });
        }
        if norm_inf <= options.residual_tolerance {
            return Ok(TrimPoint {
                x,
                u,
                residual: norm_inf,
                iterations: iteration,
            });
        }
        if iteration == options.max_iterations {
            break;
        }
        // Jacobian of the chosen rows with respect to the free variables.
        let mut jac = DMatrix::zeros(rows.len(), k);
        for j in 0..k {
            for (d, &v) in xd.iter_mut().zip(&x) {
                *d = Dual::constant(v);
            }
            for (d, &v) in ud.iter_mut().zip(&u) {
                *d = Dual::constant(v);
            }
            if j < spec.free_states.len() {
                let i = spec.free_states[j];
                xd[i] = Dual::variable(x[i]);
            } else {
                let i = spec.free_inputs[j - spec.free_states.len()];
                ud[i] = Dual::variable(u[i]);
            }
            model.dynamics(&xd, &ud, &mut fd);
            for (row, &i) in rows.iter().enumerate() {
                jac[(row, j)] = fd[i].derivative();
            }
        }
        // nalgebra's SVD panics or loops on non-finite entries, and squares overflow for
        // entries near 1e154: check, then scale J s = −r by the largest |J_ij|.
        if let Some(index) = jac.iter().position(|v| !v.is_finite()) {
            return Err(Error::NonFinite {
                what: "trim Jacobian (chosen equations vs free variables, column-major)",
                index,
            });
        }
        let scale = jac.amax();
        if scale.is_nan() || scale <= 0.0 {
            return Err(Error::Singular {
                what: "trim Jacobian (chosen equations vs free variables)",
            });
        }
        let svd = (jac / scale).svd(true, true);
        let smax = svd.singular_values.max();
        let smin = svd.singular_values.min();
        if smax.is_nan() || smax <= 0.0 || smin <= options.singular_tolerance * smax {
            return Err(Error::Singular {
                what: "trim Jacobian (chosen equations vs free variables)",
            });
        }
        let step = svd
            .solve(&(-&r / scale), 0.0)
            .map_err(|_| Error::Singular {
                what: "trim Jacobian (chosen equations vs free variables)",
            })?;
        if !step.iter().all(|v| v.is_finite()) {
            return Err(Error::Singular {
                what: "trim Jacobian (the Newton step overflows)",
            });
        }
        let z0: Vec<f64> = (0..k).map(|j| get(&x, &u, j)).collect();
        let norm0 = r.norm();
        let mut alpha = 1.0;
        let mut accepted = false;
        for _ in 0..30 {
            for j in 0..k {
                set(&mut x, &mut u, j, z0[j] + alpha * step[j]);
            }
            let r_new = residual(&x, &u, &mut fx);
            if r_new.norm() < norm0 || r_new.amax() <= options.residual_tolerance {
                r = r_new;
                accepted = true;
                break;
            }
            alpha *= 0.5;
        }
        if !accepted {
            // No descent along the Newton direction: a local minimum of ‖r‖ that is not a root.
            return Err(Error::NotConverged {
                what: "trim (Newton line search found no decrease)",
                iterations: iteration + 1,
            });
        }
    }
    Err(Error::NotConverged {
        what: "trim (Newton on f(x, u) = 0)",
        iterations: options.max_iterations,
    })
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::linearize::Scalar;

    struct Two;
    impl NonlinearModel for Two {
        fn states(&self) -> usize {
            1
        }
        fn inputs(&self) -> usize {
            2
        }
        fn outputs(&self) -> usize {
            1
        }
        fn dynamics<T: Scalar>(&self, x: &[T], u: &[T], dx: &mut [T]) {
            dx[0] = x[0] * x[0] - u[0] + u[1] * 0.0;
        }
        fn output<T: Scalar>(&self, x: &[T], _u: &[T], y: &mut [T]) {
            y[0] = x[0];
        }
    }

    #[test]
    fn errors_are_typed() {
        let o = TrimOptions::default();
        let spec = TrimSpec {
            x: vec![1.0],
            u: vec![4.0, 0.0],
            free_states: vec![0],
            ..Default::default()
        };
        let p = trim(&Two, &spec, o).unwrap();
        assert!((p.x[0] - 2.0).abs() < 1e-12);
        // u[1] has no effect: singular.
        let s = TrimSpec {
            free_states: vec![],
            free_inputs: vec![1],
            ..spec.clone()
        };
        assert!(matches!(trim(&Two, &s, o), Err(Error::Singular { .. })));
        // x² = −1 has no real root.
        let s = TrimSpec {
            u: vec![-1.0, 0.0],
            ..spec.clone()
        };
        assert!(matches!(
            trim(&Two, &s, o),
            Err(Error::NotConverged { .. }) | Err(Error::Singular { .. })
        ));
        let s = TrimSpec {
            free_states: vec![3],
            ..spec.clone()
        };
        assert!(matches!(
            trim(&Two, &s, o),
            Err(Error::IndexOutOfRange { .. })
        ));
        let s = TrimSpec {
            free_states: vec![],
            ..spec
        };
        assert!(matches!(trim(&Two, &s, o), Err(Error::EmptyInput { .. })));
    }
}
