//! Nonlinear models ẋ = f(x, u), y = h(x, u): exact and finite-difference Jacobians,
//! linearisation to a [`StateSpace`], equilibrium search (trim), and an [`OdeSystem`] adapter.
//!
//! # Writing a model once
//! Implement [`NonlinearModel`]: its two methods are generic over the number type
//! `T: `[`Scalar`], so the same code runs on `f64` (simulation) and on [`Dual`] numbers (exact
//! derivatives). A model available only for `f64` (a lookup table, foreign code) implements
//! [`NumericModel`] instead and is differentiated by central differences. Every
//! `NonlinearModel` is a `NumericModel`.
//!
//! # Linearisation
//! About an operating point (x₀, u₀) the small-signal model δẋ = A·δx + B·δu,
//! δy = C·δx + D·δu has
//! ```text
//! A = ∂f/∂x,  B = ∂f/∂u,  C = ∂h/∂x,  D = ∂h/∂u   (all at x₀, u₀)
//! ```
//! [`jacobians`] computes them exactly with forward-mode dual numbers (one model evaluation
//! per state and per input, each seeded with ε on one variable; accurate to rounding), and
//! [`finite_difference_jacobians`] by central differences
//! `∂f/∂z_j ≈ (f(z + h_j·e_j) − f(z − h_j·e_j)) / (2·h_j)` with the per-component step
//! `h_j = ε^{1/3}·max(|z_j|, 1)` (truncation O(h²), rounding O(ε/h): total error about
//! ε^{2/3} ≈ 4e-11 relative for smooth f of unit scale; Nocedal & Wright, *Numerical
//! Optimization*, 2nd ed., §8.1). [`linearize`] and [`linearize_numeric`] wrap them into a
//! [`StateSpace`]. The operating point need not be an equilibrium (if f(x₀, u₀) ≠ 0 the
//! model is the tangent model about a moving point); use [`trim()`] to find one.
//!
//! # Trim
//! [`trim()`] solves f(x, u) = 0 (or a chosen subset of its rows) for a chosen set of free
//! states and inputs by Newton's method — Gauss–Newton in the least-squares sense when there
//! are more equations than unknowns — with the exact Jacobian and a backtracking line search.
//! See [`TrimSpec`].
//!
//! # Example
//! ```
//! use kendali::linearize::{linearize, NonlinearModel, Scalar};
//! /// A pendulum θ'' = −(g/ℓ)·sin θ + u, output θ.
//! struct Pendulum { g_over_l: f64 }
//! impl NonlinearModel for Pendulum {
//!     fn states(&self) -> usize { 2 }
//!     fn inputs(&self) -> usize { 1 }
//!     fn outputs(&self) -> usize { 1 }
//!     fn dynamics<T: Scalar>(&self, x: &[T], u: &[T], dx: &mut [T]) {
//!         dx[0] = x[1];
//!         dx[1] = -x[0].sin() * self.g_over_l + u[0];
//!     }
//!     fn output<T: Scalar>(&self, x: &[T], _u: &[T], y: &mut [T]) {
//!         y[0] = x[0];
//!     }
//! }
//! let p = Pendulum { g_over_l: 9.81 };
//! // Upright (θ = π): A(2,1) = −(g/ℓ)·cos π = +g/ℓ, an unstable pole at +√(g/ℓ).
//! let ss = linearize(&p, &[std::f64::consts::PI, 0.0], &[0.0])?;
//! assert!((ss.a()[(1, 0)] - 9.81).abs() < 1e-12);
//! assert_eq!(ss.b()[(1, 0)], 1.0);
//! # Ok::<(), kendali::Error>(())
//! ```

use nalgebra::DMatrix;

use crate::integrate::OdeSystem;
use crate::{Error, Result, StateSpace};

pub mod dual;
pub mod trim;

pub use dual::{Dual, Scalar, ScalarConstant};
pub use trim::{trim, TrimOptions, TrimPoint, TrimSpec};

/// The most inputs an [`ModelOde`] (and the simulator) keeps on the stack.
pub const MAX_INPUTS: usize = 16;

/// A nonlinear model ẋ = f(x, u), y = h(x, u), written once for every [`Scalar`] type.
///
/// Both methods must write every entry of their output slice and must not allocate if the
/// model is to be simulated on the allocation-free path. Slice lengths are
/// [`states`](NonlinearModel::states), [`inputs`](NonlinearModel::inputs) and
/// [`outputs`](NonlinearModel::outputs).
///
/// # Examples
/// ```
/// use kendali::linearize::{jacobians, NonlinearModel, Scalar};
/// struct Tank; // h' = u − √h, output h
/// impl NonlinearModel for Tank {
///     fn states(&self) -> usize { 1 }
///     fn inputs(&self) -> usize { 1 }
///     fn outputs(&self) -> usize { 1 }
///     fn dynamics<T: Scalar>(&self, x: &[T], u: &[T], dx: &mut [T]) { dx[0] = u[0] - x[0].sqrt(); }
///     fn output<T: Scalar>(&self, x: &[T], _u: &[T], y: &mut [T]) { y[0] = x[0]; }
/// }
/// let j = jacobians(&Tank, &[4.0], &[2.0])?;
/// assert_eq!(j.a[(0, 0)], -0.25); // −1/(2√h)
/// # Ok::<(), kendali::Error>(())
/// ```
pub trait NonlinearModel {
    /// Number of states n.
    fn states(&self) -> usize;
    /// Number of inputs m.
    fn inputs(&self) -> usize;
    /// Number of outputs p.
    fn outputs(&self) -> usize;
    /// Writes f(x, u) into `dxdt`.
    fn dynamics<T: Scalar>(&self, x: &[T], u: &[T], dxdt: &mut [T]);
    /// Writes h(x, u) into `y`.
    fn output<T: Scalar>(&self, x: &[T], u: &[T], y: &mut [T]);
}

impl<M: NonlinearModel + ?Sized> NonlinearModel for &M {
    fn states(&self) -> usize {
        (**self).states()
    }
    fn inputs(&self) -> usize {
        (**self).inputs()
    }
    fn outputs(&self) -> usize {
        (**self).outputs()
    }
    fn dynamics<T: Scalar>(&self, x: &[T], u: &[T], dxdt: &mut [T]) {
        (**self).dynamics(x, u, dxdt)
    }
    fn output<T: Scalar>(&self, x: &[T], u: &[T], y: &mut [T]) {
        (**self).output(x, u, y)
    }
}

/// A model ẋ = f(x, u), y = h(x, u) available only for `f64` (differentiated by central
/// differences). Every [`NonlinearModel`] implements it.
///
/// # Examples
/// ```
/// use kendali::linearize::{linearize_numeric, FiniteDifferenceOptions, NumericModel};
/// struct Cubic; // x' = −x³ + u
/// impl NumericModel for Cubic {
///     fn states(&self) -> usize { 1 }
///     fn inputs(&self) -> usize { 1 }
///     fn outputs(&self) -> usize { 1 }
///     fn dynamics(&self, x: &[f64], u: &[f64], dx: &mut [f64]) { dx[0] = -x[0].powi(3) + u[0]; }
///     fn output(&self, x: &[f64], _u: &[f64], y: &mut [f64]) { y[0] = x[0]; }
/// }
/// let ss = linearize_numeric(&Cubic, &[2.0], &[8.0], &FiniteDifferenceOptions::default())?;
/// assert!((ss.a()[(0, 0)] + 12.0).abs() < 1e-8);
/// # Ok::<(), kendali::Error>(())
/// ```
pub trait NumericModel {
    /// Number of states n.
    fn states(&self) -> usize;
    /// Number of inputs m.
    fn inputs(&self) -> usize;
    /// Number of outputs p.
    fn outputs(&self) -> usize;
    /// Writes f(x, u) into `dxdt`.
    fn dynamics(&self, x: &[f64], u: &[f64], dxdt: &mut [f64]);
    /// Writes h(x, u) into `y`.
    fn output(&self, x: &[f64], u: &[f64], y: &mut [f64]);
}

impl<M: NonlinearModel> NumericModel for M {
    #[inline]
    fn states(&self) -> usize {
        NonlinearModel::states(self)
    }
    #[inline]
    fn inputs(&self) -> usize {
        NonlinearModel::inputs(self)
    }
    #[inline]
    fn outputs(&self) -> usize {
        NonlinearModel::outputs(self)
    }
    #[inline]
    fn dynamics(&self, x: &[f64], u: &[f64], dxdt: &mut [f64]) {
        NonlinearModel::dynamics::<f64>(self, x, u, dxdt)
    }
    #[inline]
    fn output(&self, x: &[f64], u: &[f64], y: &mut [f64]) {
        NonlinearModel::output::<f64>(self, x, u, y)
    }
}

/// The four Jacobians of a model at an operating point.
///
/// # Examples
/// ```
/// use kendali::linearize::Jacobians;
/// use nalgebra::DMatrix;
/// let j = Jacobians { a: DMatrix::zeros(1, 1), b: DMatrix::zeros(1, 1), c: DMatrix::zeros(1, 1), d: DMatrix::zeros(1, 1) };
/// assert_eq!(j.into_state_space()?.states(), 1);
/// # Ok::<(), kendali::Error>(())
/// ```
#[derive(Debug, Clone, PartialEq)]
pub struct Jacobians {
    /// ∂f/∂x (n×n).
    pub a: DMatrix<f64>,
    /// ∂f/∂u (n×m).
    pub b: DMatrix<f64>,
    /// ∂h/∂x (p×n).
    pub c: DMatrix<f64>,
    /// ∂h/∂u (p×m).
    pub d: DMatrix<f64>,
}

impl Jacobians {
    /// The continuous-time [`StateSpace`] (A, B, C, D).
    ///
    /// # Errors
    /// [`Error::NonFinite`] when a Jacobian entry is NaN or infinite (the model is not
    /// differentiable at the point).
    ///
    /// # Examples
    /// ```
    /// use kendali::linearize::jacobians;
    /// use kendali::plants::DcMotor;
    /// let ss = jacobians(&DcMotor::published(), &[0.0; 2], &[0.0])?.into_state_space()?;
    /// assert_eq!(ss.states(), 2);
    /// # Ok::<(), kendali::Error>(())
    /// ```
    pub fn into_state_space(self) -> Result<StateSpace> {
        StateSpace::new(self.a, self.b, self.c, self.d)
    }

    /// The largest absolute entry difference to another set of Jacobians of the same sizes
    /// (∞ if the sizes differ).
    ///
    /// # Examples
    /// ```
    /// use kendali::linearize::Jacobians;
    /// use nalgebra::dmatrix;
    /// let j = Jacobians { a: dmatrix![1.0], b: dmatrix![1.0], c: dmatrix![1.0], d: dmatrix![0.0] };
    /// let mut k = j.clone();
    /// k.b[(0, 0)] = 1.5;
    /// assert_eq!(j.max_abs_difference(&k), 0.5);
    /// ```
    #[must_use]
    pub fn max_abs_difference(&self, other: &Jacobians) -> f64 {
        let pairs = [
            (&self.a, &other.a),
            (&self.b, &other.b),
            (&self.c, &other.c),
            (&self.d, &other.d),
        ];
        let mut worst: f64 = 0.0;
        for (p, q) in pairs {
            if p.shape() != q.shape() {
                return f64::INFINITY;
            }
            for (x, y) in p.iter().zip(q.iter()) {
                worst = worst.max((x - y).abs());
            }
        }
        worst
    }
}

/// Checks the lengths and finiteness of an operating point.
pub(crate) fn check_point(n: usize, m: usize, x0: &[f64], u0: &[f64]) -> Result<()> {
    if x0.len() != n {
        return Err(Error::DimensionMismatch {
            what: "x0 (operating-point state)",
            expected: (n, 1),
            found: (x0.len(), 1),
        });
    }
    if u0.len() != m {
        return Err(Error::DimensionMismatch {
            what: "u0 (operating-point input)",
            expected: (m, 1),
            found: (u0.len(), 1),
        });
    }
    crate::error::check_finite("x0", x0)?;
    crate::error::check_finite("u0", u0)
}

/// The exact Jacobians A = ∂f/∂x, B = ∂f/∂u, C = ∂h/∂x, D = ∂h/∂u at (x₀, u₀), by forward-mode
/// dual numbers (n + m evaluations of f and h).
///
/// # Errors
/// [`Error::DimensionMismatch`] when `x0`/`u0` do not have `states()`/`inputs()` entries;
/// [`Error::NonFinite`] for a non-finite operating point.
///
/// # Examples
/// ```
/// use kendali::linearize::jacobians;
/// use kendali::plants::DualRotorBeam;
/// let beam = DualRotorBeam::published();
/// let j = jacobians(&beam, &[0.0, 0.0], &[0.0])?;
/// assert!((j.b[(1, 0)] - 0.315 / 0.33).abs() < 1e-15); // L/j
/// # Ok::<(), kendali::Error>(())
/// ```
// Index loops over (row, column) read more like the maths here.
#[allow(clippy::needless_range_loop)]
pub fn jacobians<M: NonlinearModel + ?Sized>(
    model: &M,
    x0: &[f64],
    u0: &[f64],
) -> Result<Jacobians> {
    let (n, m, p) = (model.states(), model.inputs(), model.outputs());
    check_point(n, m, x0, u0)?;
    let mut x: Vec<Dual> = x0.iter().map(|&v| Dual::constant(v)).collect();
    let mut u: Vec<Dual> = u0.iter().map(|&v| Dual::constant(v)).collect();
    let mut f = vec![Dual::default(); n];
    let mut h = vec![Dual::default(); p];
    let mut jac = Jacobians {
        a: DMatrix::zeros(n, n),
        b: DMatrix::zeros(n, m),
        c: DMatrix::zeros(p, n),
        d: DMatrix::zeros(p, m),
    };
    for j in 0..n + m {
        if j < n {
            x[j] = Dual::variable(x0[j]);
        } else {
            u[j - n] = Dual::variable(u0[j - n]);
        }
        model.dynamics(&x, &u, &mut f);
        model.output(&x, &u, &mut h);
        for i in 0..n {
            if j < n {
                jac.a[(i, j)] = f[i].derivative();
            } else {
                jac.b[(i, j - n)] = f[i].derivative();
            }
        }
        for i in 0..p {
            if j < n {
                jac.c[(i, j)] = h[i].derivative();
            } else {
                jac.d[(i, j - n)] = h[i].derivative();
            }
        }
        if j < n {
            x[j] = Dual::constant(x0[j]);
        } else {
            u[j - n] = Dual::constant(u0[j - n]);
        }
    }
    Ok(jac)
}

/// The exact linearisation at (x₀, u₀) as a continuous-time [`StateSpace`]: see [`jacobians`].
///
/// # Errors
/// As [`jacobians`], plus [`Error::NonFinite`] when a derivative is not finite.
///
/// # Examples
/// ```
/// use kendali::linearize::linearize;
/// use kendali::plants::DcMotor;
/// let ss = linearize(&DcMotor::published(), &[0.0, 0.0], &[0.0])?;
/// assert!((ss.to_transfer_function(0, 0)?.dc_gain() - 0.01 / 0.1001).abs() < 1e-12);
/// # Ok::<(), kendali::Error>(())
/// ```
pub fn linearize<M: NonlinearModel + ?Sized>(
    model: &M,
    x0: &[f64],
    u0: &[f64],
) -> Result<StateSpace> {
    jacobians(model, x0, u0)?.into_state_space()
}

/// Steps of the central-difference Jacobian.
///
/// Variable j (states first, then inputs) is perturbed by
/// `h_j = relative_step·max(|z_j|, 1)` unless an explicit step is given for it.
///
/// # Examples
/// ```
/// use kendali::linearize::FiniteDifferenceOptions;
/// let o = FiniteDifferenceOptions { state_steps: Some(vec![1e-6, 1e-4]), ..Default::default() };
/// assert!((o.relative_step - f64::EPSILON.cbrt()).abs() < 1e-20);
/// ```
#[derive(Debug, Clone, PartialEq)]
pub struct FiniteDifferenceOptions {
    /// Relative step; default ε^{1/3} ≈ 6.06e-6 (optimal for central differences).
    pub relative_step: f64,
    /// Absolute steps per state (length n), overriding the relative rule.
    pub state_steps: Option<Vec<f64>>,
    /// Absolute steps per input (length m), overriding the relative rule.
    pub input_steps: Option<Vec<f64>>,
}

impl Default for FiniteDifferenceOptions {
    fn default() -> Self {
        Self {
            relative_step: f64::EPSILON.cbrt(),
            state_steps: None,
            input_steps: None,
        }
    }
}

fn check_steps(what: &'static str, steps: &Option<Vec<f64>>, len: usize) -> Result<()> {
    if let Some(s) = steps {
        if s.len() != len {
            return Err(Error::DimensionMismatch {
                what,
                expected: (len, 1),
                found: (s.len(), 1),
            });
        }
        if let Some(&bad) = s.iter().find(|v| !(v.is_finite() && **v > 0.0)) {
            return Err(Error::InvalidParameter {
                name: what,
                value: bad,
                reason: "a finite-difference step must be finite and positive",
            });
        }
    }
    Ok(())
}

/// Jacobians by central differences with per-component steps (2·(n + m) evaluations of f
/// and h); see [`FiniteDifferenceOptions`] for the steps and the module docs for the error.
///
/// # Errors
/// As [`jacobians`], plus [`Error::InvalidParameter`] / [`Error::DimensionMismatch`] for bad
/// steps.
///
/// # Examples
/// ```
/// use kendali::linearize::{finite_difference_jacobians, jacobians, FiniteDifferenceOptions};
/// use kendali::plants::RotaryPendulum;
/// let p = RotaryPendulum::published();
/// let (x0, u0) = ([0.1, 0.2, 0.3, -0.4], [1.0]);
/// let fd = finite_difference_jacobians(&p, &x0, &u0, &FiniteDifferenceOptions::default())?;
/// assert!(fd.max_abs_difference(&jacobians(&p, &x0, &u0)?) < 1e-7);
/// # Ok::<(), kendali::Error>(())
/// ```
// Index loops over (row, column) read more like the maths here.
#[allow(clippy::needless_range_loop)]
pub fn finite_difference_jacobians<M: NumericModel + ?Sized>(
    model: &M,
    x0: &[f64],
    u0: &[f64],
    options: &FiniteDifferenceOptions,
) -> Result<Jacobians> {
    let (n, m, p) = (model.states(), model.inputs(), model.outputs());
    check_point(n, m, x0, u0)?;
    if !(options.relative_step.is_finite() && options.relative_step > 0.0) {
        return Err(Error::InvalidParameter {
            name: "relative_step",
            value: options.relative_step,
            reason: "the relative step must be finite and positive (ε^(1/3) is a good choice)",
        });
    }
    check_steps("state_steps", &options.state_steps, n)?;
    check_steps("input_steps", &options.input_steps, m)?;
    let mut x = x0.to_vec();
    let mut u = u0.to_vec();
    let (mut fp, mut fm) = (vec![0.0; n], vec![0.0; n]);
    let (mut hp, mut hm) = (vec![0.0; p], vec![0.0; p]);
    let mut jac = Jacobians {
        a: DMatrix::zeros(n, n),
        b: DMatrix::zeros(n, m),
        c: DMatrix::zeros(p, n),
        d: DMatrix::zeros(p, m),
    };
    for j in 0..n + m {
        let (z, explicit) = if j < n {
            (x0[j], options.state_steps.as_ref().map(|s| s[j]))
        } else {
            (u0[j - n], options.input_steps.as_ref().map(|s| s[j - n]))
        };
        let h = explicit.unwrap_or(options.relative_step * z.abs().max(1.0));
        let (zp, zm) = (z + h, z - h);
        let set = |x: &mut [f64], u: &mut [f64], v: f64| {
            if j < n {
                x[j] = v;
            } else {
                u[j - n] = v;
            }
        };
        set(&mut x, &mut u, zp);
        model.dynamics(&x, &u, &mut fp);
        model.output(&x, &u, &mut hp);
        set(&mut x, &mut u, zm);
        model.dynamics(&x, &u, &mut fm);
        model.output(&x, &u, &mut hm);
        set(&mut x, &mut u, z);
        // The step actually taken (both perturbed points are representable).
        let width = zp - zm;
        for i in 0..n {
            let v = (fp[i] - fm[i]) / width;
            if j < n {
                jac.a[(i, j)] = v;
            } else {
                jac.b[(i, j - n)] = v;
            }
        }
        for i in 0..p {
            let v = (hp[i] - hm[i]) / width;
            if j < n {
                jac.c[(i, j)] = v;
            } else {
                jac.d[(i, j - n)] = v;
            }
        }
    }
    Ok(jac)
}

/// The central-difference linearisation at (x₀, u₀) as a [`StateSpace`]; see
/// [`finite_difference_jacobians`].
///
/// # Errors
/// As [`finite_difference_jacobians`], plus [`Error::NonFinite`] for a non-finite derivative.
/// # Examples
/// ```
/// use kendali::linearize::{linearize, linearize_numeric, FiniteDifferenceOptions};
/// use kendali::plants::RotaryPendulum;
/// let p = RotaryPendulum::published();
/// let fd = linearize_numeric(&p, &[0.0; 4], &[0.0], &FiniteDifferenceOptions::default())?;
/// let exact = linearize(&p, &[0.0; 4], &[0.0])?;
/// assert!((fd.a() - exact.a()).amax() < 1e-7);
/// # Ok::<(), kendali::Error>(())
/// ```
pub fn linearize_numeric<M: NumericModel + ?Sized>(
    model: &M,
    x0: &[f64],
    u0: &[f64],
    options: &FiniteDifferenceOptions,
) -> Result<StateSpace> {
    finite_difference_jacobians(model, x0, u0, options)?.into_state_space()
}

/// A continuous LTI [`StateSpace`] as a [`NonlinearModel`] (ẋ = A·x + B·u, y = C·x + D·u), so
/// the simulator and [`trim()`] accept linear plants too.
///
/// # Examples
/// ```
/// use kendali::linearize::{linearize, LtiModel};
/// use kendali::TransferFunction;
/// let ss = TransferFunction::new(&[2.0], &[1.0, 3.0])?.to_state_space()?;
/// let model = LtiModel::new(ss.clone())?;
/// assert_eq!(linearize(&model, &[0.0], &[0.0])?, ss); // its own linearisation
/// # Ok::<(), kendali::Error>(())
/// ```
#[derive(Debug, Clone, PartialEq)]
pub struct LtiModel {
    ss: StateSpace,
}

impl LtiModel {
    /// Wraps a continuous-time model.
    ///
    /// # Errors
    /// [`Error::WrongTimeDomain`] for a discrete-time model.
    ///
    /// # Examples
    /// ```
    /// use kendali::linearize::LtiModel;
    /// use kendali::TransferFunction;
    /// let d = TransferFunction::new_discrete(&[1.0], &[1.0, -0.5], 0.1)?.to_state_space()?;
    /// assert!(LtiModel::new(d).is_err());
    /// # Ok::<(), kendali::Error>(())
    /// ```
    pub fn new(ss: StateSpace) -> Result<Self> {
        if ss.is_discrete() {
            return Err(Error::WrongTimeDomain {
                operation: "LtiModel (a differential-equation model)",
                needed: "continuous",
            });
        }
        Ok(Self { ss })
    }

    /// The wrapped model.
    ///
    /// # Examples
    /// ```
    /// use kendali::linearize::LtiModel;
    /// use kendali::TransferFunction;
    /// let m = LtiModel::new(TransferFunction::new(&[1.0], &[1.0, 1.0])?.to_state_space()?)?;
    /// assert_eq!(m.state_space().states(), 1);
    /// # Ok::<(), kendali::Error>(())
    /// ```
    #[must_use]
    pub fn state_space(&self) -> &StateSpace {
        &self.ss
    }
}

#[inline]
fn mat_vec<T: Scalar>(m: &DMatrix<f64>, v: &[T], out: &mut [T], accumulate: bool) {
    let (rows, cols) = m.shape();
    for (i, o) in out.iter_mut().enumerate().take(rows) {
        let mut acc = if accumulate { *o } else { T::from_f64(0.0) };
        for (j, &vj) in v.iter().enumerate().take(cols) {
            let a = m[(i, j)];
            if a != 0.0 {
                acc += vj * a;
            }
        }
        *o = acc;
    }
}

impl NonlinearModel for LtiModel {
    fn states(&self) -> usize {
        self.ss.states()
    }
    fn inputs(&self) -> usize {
        self.ss.inputs()
    }
    fn outputs(&self) -> usize {
        self.ss.outputs()
    }
    fn dynamics<T: Scalar>(&self, x: &[T], u: &[T], dxdt: &mut [T]) {
        mat_vec(self.ss.a(), x, dxdt, false);
        mat_vec(self.ss.b(), u, dxdt, true);
    }
    fn output<T: Scalar>(&self, x: &[T], u: &[T], y: &mut [T]) {
        mat_vec(self.ss.c(), x, y, false);
        mat_vec(self.ss.d(), u, y, true);
    }
}

/// Where a [`ModelOde`] takes its input from.
///
/// # Examples
/// ```
/// use kendali::linearize::InputSignal;
/// let mut u = [0.0];
/// vec![2.5].input(0.0, &[], &mut u);
/// assert_eq!(u[0], 2.5);
/// ```
pub trait InputSignal {
    /// Writes u(t, x) into `u`.
    fn input(&self, t: f64, x: &[f64], u: &mut [f64]);
    /// Whether the input depends on neither t nor x (a constant).
    fn is_constant(&self) -> bool {
        false
    }
}

impl InputSignal for Vec<f64> {
    fn input(&self, _t: f64, _x: &[f64], u: &mut [f64]) {
        u.copy_from_slice(self);
    }
    fn is_constant(&self) -> bool {
        true
    }
}

/// An input u(t, x) given by a closure writing into its last argument (a state-feedback law,
/// a time signal, a controller behind a `RefCell`).
///
/// # Examples
/// ```
/// use kendali::linearize::{InputFn, InputSignal};
/// let s = InputFn(|t: f64, _x: &[f64], u: &mut [f64]| u[0] = t);
/// let mut u = [0.0];
/// s.input(3.0, &[], &mut u);
/// assert_eq!(u[0], 3.0);
/// ```
#[derive(Clone, Copy)]
pub struct InputFn<F>(pub F);

impl<F> core::fmt::Debug for InputFn<F> {
    fn fmt(&self, f: &mut core::fmt::Formatter<'_>) -> core::fmt::Result {
        f.write_str("InputFn(..)")
    }
}

impl<F: Fn(f64, &[f64], &mut [f64])> InputSignal for InputFn<F> {
    fn input(&self, t: f64, x: &[f64], u: &mut [f64]) {
        (self.0)(t, x, u)
    }
}

/// A [`NumericModel`] with its input supplied by an [`InputSignal`], as an [`OdeSystem`]
/// (x' = f(x, u(t, x))), for the integrators.
///
/// The input is built on the stack (up to [`MAX_INPUTS`] inputs), so `rhs` does not allocate.
///
/// # Examples
/// ```
/// use kendali::integrate::{Dopri5, Dopri5Options};
/// use kendali::linearize::ModelOde;
/// use kendali::plants::DualRotorBeam;
/// // The beam with a constant thrust difference F = 0.1 N from rest:
/// // θ' → F·L/B = 0.0315 rad/s.
/// let ode = ModelOde::with_input(DualRotorBeam::published(), vec![0.1])?;
/// let mut x = [0.0, 0.0];
/// Dopri5::new(Dopri5Options::default())?.advance(&ode, 0.0, &mut x, 5.0)?;
/// assert!((x[1] - 0.0315).abs() < 1e-8);
/// # Ok::<(), kendali::Error>(())
/// ```
#[derive(Debug, Clone)]
pub struct ModelOde<M, I> {
    model: M,
    input: I,
}

impl<M: NumericModel> ModelOde<M, Vec<f64>> {
    /// The model with a constant input `u`.
    ///
    /// # Errors
    /// [`Error::DimensionMismatch`] when `u` does not have `model.inputs()` entries or there
    /// are more than [`MAX_INPUTS`]; [`Error::NonFinite`] for a non-finite input.
    pub fn with_input(model: M, u: Vec<f64>) -> Result<Self> {
        if u.len() != model.inputs() {
            return Err(Error::DimensionMismatch {
                what: "u (input of the model)",
                expected: (model.inputs(), 1),
                found: (u.len(), 1),
            });
        }
        crate::error::check_finite("u", &u)?;
        Self::new(model, u)
    }
}

impl<M: NumericModel, I: InputSignal> ModelOde<M, I> {
    /// The model driven by `input`.
    ///
    /// # Errors
    /// [`Error::DimensionMismatch`] when the model has more than [`MAX_INPUTS`] inputs.
    ///
    /// # Examples
    /// ```
    /// use kendali::integrate::OdeSystem;
    /// use kendali::linearize::{InputFn, ModelOde};
    /// use kendali::plants::DualRotorBeam;
    /// let ode = ModelOde::new(DualRotorBeam::published(), InputFn(|_t, x: &[f64], u: &mut [f64]| u[0] = -x[0]))?;
    /// let mut dx = [0.0; 2];
    /// ode.rhs(0.0, &[1.0, 0.0], &mut dx);
    /// assert!((dx[1] + 0.315 / 0.33).abs() < 1e-12);
    /// # Ok::<(), kendali::Error>(())
    /// ```
    pub fn new(model: M, input: I) -> Result<Self> {
        if model.inputs() > MAX_INPUTS {
            return Err(Error::DimensionMismatch {
                what: "model inputs (at most MAX_INPUTS)",
                expected: (MAX_INPUTS, 1),
                found: (model.inputs(), 1),
            });
        }
        Ok(Self { model, input })
    }

    /// The model.
    ///
    /// # Examples
    /// ```
    /// use kendali::linearize::ModelOde;
    /// use kendali::plants::DcMotor;
    /// let ode = ModelOde::with_input(DcMotor::published(), vec![1.0])?;
    /// assert_eq!(ode.model(), &DcMotor::published());
    /// # Ok::<(), kendali::Error>(())
    /// ```
    #[must_use]
    pub fn model(&self) -> &M {
        &self.model
    }
}

impl<M: NumericModel, I: InputSignal> OdeSystem for ModelOde<M, I> {
    fn dimension(&self) -> usize {
        self.model.states()
    }
    #[inline]
    fn rhs(&self, t: f64, x: &[f64], dxdt: &mut [f64]) {
        let mut u = [0.0; MAX_INPUTS];
        let u = &mut u[..self.model.inputs()];
        self.input.input(t, x, u);
        self.model.dynamics(x, u, dxdt);
    }
    fn is_autonomous(&self) -> bool {
        self.input.is_constant()
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    struct Sq;
    impl NonlinearModel for Sq {
        fn states(&self) -> usize {
            2
        }
        fn inputs(&self) -> usize {
            1
        }
        fn outputs(&self) -> usize {
            1
        }
        fn dynamics<T: Scalar>(&self, x: &[T], u: &[T], dx: &mut [T]) {
            dx[0] = x[0] * x[1];
            dx[1] = u[0].powi(2) + x[0].exp();
        }
        fn output<T: Scalar>(&self, x: &[T], u: &[T], y: &mut [T]) {
            y[0] = x[1].sin() + u[0] * 3.0;
        }
    }

    #[test]
    fn exact_and_central_jacobians() {
        let (x, u) = ([0.5, -2.0], [1.5]);
        let j = jacobians(&Sq, &x, &u).unwrap();
        let hand = Jacobians {
            a: DMatrix::from_row_slice(2, 2, &[-2.0, 0.5, 0.5f64.exp(), 0.0]),
            b: DMatrix::from_row_slice(2, 1, &[0.0, 3.0]),
            c: DMatrix::from_row_slice(1, 2, &[0.0, (-2.0f64).cos()]),
            d: DMatrix::from_row_slice(1, 1, &[3.0]),
        };
        assert!(j.max_abs_difference(&hand) < 1e-15);
        let fd =
            finite_difference_jacobians(&Sq, &x, &u, &FiniteDifferenceOptions::default()).unwrap();
        assert!(fd.max_abs_difference(&hand) < 1e-9);
        assert!(jacobians(&Sq, &[0.0], &u).is_err());
        assert!(finite_difference_jacobians(
            &Sq,
            &x,
            &u,
            &FiniteDifferenceOptions {
                input_steps: Some(vec![0.0]),
                ..Default::default()
            }
        )
        .is_err());
    }
}
