//! Linear state-space models ẋ = A·x + B·u, y = C·x + D·u (or `x[k+1] = A·x[k] + B·u[k]`).
//!
//! Matrices are nalgebra [`DMatrix<f64>`]: A is n×n, B n×m, C p×n, D p×m for n states,
//! m inputs and p outputs. Sizes and finiteness are checked on construction.
//!
//! ```
//! use kendali::{StateSpace, TransferFunction};
//! let g = TransferFunction::new(&[1.0, 3.0], &[1.0, 3.0, 2.0])?;
//! let ss = StateSpace::from_transfer_function(&g)?; // controllable canonical form
//! assert_eq!(ss.a().as_slice(), &[-3.0, 1.0, -2.0, 0.0]); // column-major: [[-3, -2], [1, 0]]
//! let back = ss.to_transfer_function(0, 0)?;
//! assert!((back.num().coeffs()[1] - 3.0).abs() < 1e-12);
//! # Ok::<(), kendali::Error>(())
//! ```

mod convert;
mod damp;
mod discretize;
mod gramian;
mod interconnect;
mod norms;
mod reduction;
mod zeros;

pub use damp::{Damping, PoleDamping};
pub use discretize::Discretization;
pub(crate) use discretize::{zoh_foh, zoh_matrices};
pub use norms::HinfNorm;
pub use reduction::{BalancedTruncation, Truncation};

use nalgebra::DMatrix;
use num_complex::Complex64;

use crate::linalg::{check_finite_matrix, eigenvalues};
use crate::transfer_function::check_sample_time;
use crate::{Error, Result};

/// A linear time-invariant state-space model, continuous (`sample_time() == None`) or discrete.
#[derive(Clone, Debug, PartialEq)]
pub struct StateSpace {
    a: DMatrix<f64>,
    b: DMatrix<f64>,
    c: DMatrix<f64>,
    d: DMatrix<f64>,
    ts: Option<f64>,
}

/// # Construction
impl StateSpace {
    /// A continuous-time model from A (n×n), B (n×m), C (p×n), D (p×m).
    ///
    /// A model with no states (n = 0) is a static gain D.
    ///
    /// # Errors
    /// [`Error::DimensionMismatch`] when the sizes do not fit, [`Error::NonFinite`] for NaN/∞.
    ///
    /// # Examples
    /// ```
    /// use kendali::StateSpace;
    /// use nalgebra::dmatrix;
    /// let ss = StateSpace::new(dmatrix![0.0, 1.0; -2.0, -3.0], dmatrix![0.0; 1.0],
    ///                          dmatrix![1.0, 0.0], dmatrix![0.0])?;
    /// assert_eq!((ss.states(), ss.inputs(), ss.outputs()), (2, 1, 1));
    /// assert!(StateSpace::new(dmatrix![0.0, 1.0], dmatrix![1.0], dmatrix![1.0], dmatrix![0.0]).is_err());
    /// # Ok::<(), kendali::Error>(())
    /// ```
    pub fn new(a: DMatrix<f64>, b: DMatrix<f64>, c: DMatrix<f64>, d: DMatrix<f64>) -> Result<Self> {
        Self::with_sample_time(a, b, c, d, None)
    }

    /// A discrete-time model with sample time `ts` seconds.
    ///
    /// # Errors
    /// As [`StateSpace::new`], plus [`Error::InvalidParameter`] unless `ts` is finite and > 0.
    pub fn new_discrete(
        a: DMatrix<f64>,
        b: DMatrix<f64>,
        c: DMatrix<f64>,
        d: DMatrix<f64>,
        ts: f64,
    ) -> Result<Self> {
        Self::with_sample_time(a, b, c, d, Some(ts))
    }

    /// A model with an explicit sample time (`None` = continuous).
    ///
    /// # Errors
    /// As [`StateSpace::new_discrete`].
    pub fn with_sample_time(
        a: DMatrix<f64>,
        b: DMatrix<f64>,
        c: DMatrix<f64>,
        d: DMatrix<f64>,
        ts: Option<f64>,
    ) -> Result<Self> {
        let n = a.nrows();
        if a.ncols() != n {
            return Err(Error::DimensionMismatch {
                what: "A must be square",
                expected: (n, n),
                found: a.shape(),
            });
        }
        let m = b.ncols();
        if b.nrows() != n {
            return Err(Error::DimensionMismatch {
                what: "B rows = states",
                expected: (n, m),
                found: b.shape(),
            });
        }
        let p = c.nrows();
        if c.ncols() != n {
            return Err(Error::DimensionMismatch {
                what: "C columns = states",
                expected: (p, n),
                found: c.shape(),
            });
        }
        if d.shape() != (p, m) {
            return Err(Error::DimensionMismatch {
                what: "D is outputs x inputs",
                expected: (p, m),
                found: d.shape(),
            });
        }
        if m == 0 || p == 0 {
            return Err(Error::EmptyInput {
                what: "inputs/outputs of the state-space model",
            });
        }
        check_finite_matrix("A", &a)?;
        check_finite_matrix("B", &b)?;
        check_finite_matrix("C", &c)?;
        check_finite_matrix("D", &d)?;
        check_sample_time(ts)?;
        Ok(Self { a, b, c, d, ts })
    }

    pub(crate) fn from_parts(
        a: DMatrix<f64>,
        b: DMatrix<f64>,
        c: DMatrix<f64>,
        d: DMatrix<f64>,
        ts: Option<f64>,
    ) -> Self {
        Self { a, b, c, d, ts }
    }
}

/// # Inspection
impl StateSpace {
    /// The state matrix A (n×n).
    #[must_use]
    pub fn a(&self) -> &DMatrix<f64> {
        &self.a
    }
    /// The input matrix B (n×m).
    #[must_use]
    pub fn b(&self) -> &DMatrix<f64> {
        &self.b
    }
    /// The output matrix C (p×n).
    #[must_use]
    pub fn c(&self) -> &DMatrix<f64> {
        &self.c
    }
    /// The feedthrough matrix D (p×m).
    #[must_use]
    pub fn d(&self) -> &DMatrix<f64> {
        &self.d
    }
    /// Number of states n.
    #[must_use]
    pub fn states(&self) -> usize {
        self.a.nrows()
    }
    /// Number of inputs m.
    #[must_use]
    pub fn inputs(&self) -> usize {
        self.b.ncols()
    }
    /// Number of outputs p.
    #[must_use]
    pub fn outputs(&self) -> usize {
        self.c.nrows()
    }
    /// `None` for continuous time, else the sample time in seconds.
    #[must_use]
    pub fn sample_time(&self) -> Option<f64> {
        self.ts
    }
    /// True for a discrete-time model.
    #[must_use]
    pub fn is_discrete(&self) -> bool {
        self.ts.is_some()
    }

    /// Refuses models above [`MAX_ORDER`](crate::matrix_equations::MAX_ORDER) states for the
    /// dense O(n³) analyses (zeros, norms, reduction), before any work is done.
    pub(crate) fn check_dense_order(&self) -> Result<()> {
        let limit = crate::matrix_equations::MAX_ORDER;
        if self.states() > limit || self.inputs() > limit || self.outputs() > limit {
            return Err(Error::TooLarge {
                what: "model size (states, inputs or outputs) for a dense analysis",
                requested: self.states().max(self.inputs()).max(self.outputs()),
                limit,
            });
        }
        Ok(())
    }

    pub(crate) fn check_io(&self, output: usize, input: usize) -> Result<()> {
        if output >= self.outputs() {
            return Err(Error::IndexOutOfRange {
                what: "output",
                index: output,
                len: self.outputs(),
            });
        }
        if input >= self.inputs() {
            return Err(Error::IndexOutOfRange {
                what: "input",
                index: input,
                len: self.inputs(),
            });
        }
        Ok(())
    }
}

/// # Analysis
impl StateSpace {
    /// The poles: eigenvalues of A (computed on a balanced copy).
    ///
    /// # Errors
    /// Only [`Error::NotConverged`] from the eigenvalue iteration.
    ///
    /// ```
    /// use kendali::StateSpace;
    /// use nalgebra::dmatrix;
    /// let ss = StateSpace::new(dmatrix![0.0, 1.0; -2.0, -3.0], dmatrix![0.0; 1.0],
    ///                          dmatrix![1.0, 0.0], dmatrix![0.0])?;
    /// let mut p: Vec<f64> = ss.poles()?.iter().map(|z| z.re).collect();
    /// p.sort_by(f64::total_cmp);
    /// assert!((p[0] + 2.0).abs() < 1e-14 && (p[1] + 1.0).abs() < 1e-14);
    /// # Ok::<(), kendali::Error>(())
    /// ```
    pub fn poles(&self) -> Result<Vec<Complex64>> {
        eigenvalues(&self.a)
    }

    /// True if every pole is strictly stable (Re < 0, or |z| < 1 in discrete time).
    ///
    /// # Errors
    /// As [`StateSpace::poles`].
    pub fn is_stable(&self) -> Result<bool> {
        Ok(crate::transfer_function::poles_stable(
            &self.poles()?,
            self.ts,
        ))
    }

    /// The steady-state gain matrix (p×m): D − C·A⁻¹·B in continuous time, D + C·(I − A)⁻¹·B in
    /// discrete time. Where A (or I − A) is singular, each entry is taken from that channel's
    /// transfer function (±∞ for an integrating channel, as python-control returns).
    ///
    /// ```
    /// use kendali::StateSpace;
    /// use nalgebra::dmatrix;
    /// let ss = StateSpace::new(dmatrix![-2.0], dmatrix![1.0], dmatrix![4.0], dmatrix![0.5])?;
    /// assert_eq!(ss.dc_gain()[(0, 0)], 2.5);
    /// # Ok::<(), kendali::Error>(())
    /// ```
    #[must_use]
    pub fn dc_gain(&self) -> DMatrix<f64> {
        let n = self.states();
        let m = match self.ts {
            None => -self.a.clone(),
            Some(_) => DMatrix::identity(n, n) - &self.a,
        };
        if n == 0 {
            return self.d.clone();
        }
        let lu = m.clone().lu();
        // Reject numerically singular A as well as exactly singular.
        let rcond_ok = {
            let u = lu.u();
            let diag_max = u.diagonal().iter().fold(0.0f64, |a, v| a.max(v.abs()));
            let diag_min = u
                .diagonal()
                .iter()
                .fold(f64::INFINITY, |a, v| a.min(v.abs()));
            diag_max > 0.0 && diag_min > diag_max * 1e-14
        };
        if rcond_ok {
            if let Some(x) = lu.solve(&self.b) {
                return &self.d + &self.c * x;
            }
        }
        let mut g = DMatrix::zeros(self.outputs(), self.inputs());
        for i in 0..self.outputs() {
            for j in 0..self.inputs() {
                g[(i, j)] = match self
                    .to_transfer_function(i, j)
                    .and_then(|tf| tf.minreal(1e-8))
                {
                    Ok(tf) => tf.dc_gain(),
                    Err(_) => f64::NAN,
                };
            }
        }
        g
    }

    /// The controllability matrix [B, A·B, …, Aⁿ⁻¹·B] (n × n·m).
    #[must_use]
    pub fn controllability_matrix(&self) -> DMatrix<f64> {
        let (n, m) = (self.states(), self.inputs());
        let mut w = DMatrix::zeros(n, n * m);
        let mut blk = self.b.clone();
        for k in 0..n {
            w.view_mut((0, k * m), (n, m)).copy_from(&blk);
            blk = &self.a * blk;
        }
        w
    }

    /// The observability matrix [C; C·A; …; C·Aⁿ⁻¹] (n·p × n).
    #[must_use]
    pub fn observability_matrix(&self) -> DMatrix<f64> {
        let (n, p) = (self.states(), self.outputs());
        let mut w = DMatrix::zeros(n * p, n);
        let mut blk = self.c.clone();
        for k in 0..n {
            w.view_mut((k * p, 0), (p, n)).copy_from(&blk);
            blk *= &self.a;
        }
        w
    }

    /// The rank of the controllability matrix (MATLAB's tolerance: max(size)·ε·σ_max).
    ///
    /// ```
    /// use kendali::StateSpace;
    /// use nalgebra::dmatrix;
    /// // the second state is not reached by the input
    /// let ss = StateSpace::new(dmatrix![-1.0, 0.0; 0.0, -2.0], dmatrix![1.0; 0.0],
    ///                          dmatrix![1.0, 1.0], dmatrix![0.0])?;
    /// assert_eq!(ss.controllability_rank(), 1);
    /// assert_eq!(ss.observability_rank(), 2);
    /// # Ok::<(), kendali::Error>(())
    /// ```
    ///
    /// The rank is computed on a scaled Krylov matrix [B̂, Â·B̂, …] with Â = A/max|A| and each
    /// block divided by its largest entry (a column scaling, which leaves the rank unchanged),
    /// so entries near 1e±300 neither overflow nor underflow; the singular values come from
    /// the crate's bounded one-sided Jacobi SVD (at most 60 sweeps).
    #[must_use]
    pub fn controllability_rank(&self) -> usize {
        numerical_rank(&scaled_krylov(&self.a, &self.b))
    }

    /// The rank of the observability matrix (computed as the controllability rank of
    /// (Aᵀ, Cᵀ), with the same scaling).
    #[must_use]
    pub fn observability_rank(&self) -> usize {
        numerical_rank(&scaled_krylov(&self.a.transpose(), &self.c.transpose()))
    }

    /// True if the model is controllable (full-rank controllability matrix).
    #[must_use]
    pub fn is_controllable(&self) -> bool {
        self.controllability_rank() == self.states()
    }

    /// True if the model is observable (full-rank observability matrix).
    #[must_use]
    pub fn is_observable(&self) -> bool {
        self.observability_rank() == self.states()
    }
}

/// A matrix divided by its largest absolute entry (unchanged if that is 0).
fn unit_scaled(m: DMatrix<f64>) -> DMatrix<f64> {
    let big = m.amax();
    if big > 0.0 && big.is_finite() {
        m / big
    } else {
        m
    }
}

/// [B, A·B, …, Aⁿ⁻¹·B] up to a column scaling that keeps every entry at most 1 in magnitude.
fn scaled_krylov(a: &DMatrix<f64>, b: &DMatrix<f64>) -> DMatrix<f64> {
    let (n, m) = (a.nrows(), b.ncols());
    let a = unit_scaled(a.clone());
    let mut w = DMatrix::zeros(n, n * m);
    let mut blk = unit_scaled(b.clone());
    for k in 0..n {
        w.view_mut((0, k * m), (n, m)).copy_from(&blk);
        blk = unit_scaled(&a * blk);
    }
    w
}

fn numerical_rank(m: &DMatrix<f64>) -> usize {
    if m.is_empty() {
        return 0;
    }
    if m.iter().any(|v| !v.is_finite()) {
        // not reached for the scaled Krylov matrices of a validated model
        return 0;
    }
    let sv: Vec<f64> = match crate::linalg::sorted_svd(m, false, false) {
        Ok((_, sv, _)) => sv,
        // finite input: nalgebra's SVD neither panics nor loops here
        Err(_) => m.singular_values().iter().copied().collect(),
    };
    let smax = sv.iter().fold(0.0f64, |a, &v| a.max(v));
    let tol = m.nrows().max(m.ncols()) as f64 * f64::EPSILON * smax;
    sv.iter().filter(|&&s| s > tol).count()
}

/// The four matrices as aligned text blocks, entries to 6 significant digits (or the precision
/// given, `{:.3}`), then the sample time for a discrete model.
///
/// ```
/// use kendali::StateSpace;
/// use nalgebra::DMatrix;
/// let ss = StateSpace::new(
///     DMatrix::from_row_slice(2, 2, &[0.0, 1.0, -2.0, -3.0]),
///     DMatrix::from_row_slice(2, 1, &[0.0, 1.0]),
///     DMatrix::from_row_slice(1, 2, &[1.0, 0.0]),
///     DMatrix::zeros(1, 1),
/// )?;
/// let text = ss.to_string();
/// assert!(text.starts_with("A =\n  [  0   1 ]\n  [ -2  -3 ]\n"));
/// assert!(text.contains("D =\n  [ 0 ]"));
/// # Ok::<(), kendali::Error>(())
/// ```
impl core::fmt::Display for StateSpace {
    fn fmt(&self, f: &mut core::fmt::Formatter<'_>) -> core::fmt::Result {
        let sig = f.precision().unwrap_or(6);
        for (name, m) in [
            ("A", &self.a),
            ("B", &self.b),
            ("C", &self.c),
            ("D", &self.d),
        ] {
            writeln!(f, "{name} =")?;
            if m.nrows() == 0 || m.ncols() == 0 {
                writeln!(f, "  [] ({}×{})", m.nrows(), m.ncols())?;
                continue;
            }
            let cells: Vec<Vec<String>> = (0..m.nrows())
                .map(|i| {
                    (0..m.ncols())
                        .map(|j| crate::polynomial::display::significant(m[(i, j)], sig))
                        .collect()
                })
                .collect();
            let widths: Vec<usize> = (0..m.ncols())
                .map(|j| {
                    cells
                        .iter()
                        .map(|r| r[j].chars().count())
                        .max()
                        .unwrap_or(0)
                })
                .collect();
            for row in &cells {
                write!(f, "  [")?;
                for (j, c) in row.iter().enumerate() {
                    write!(f, " {c:>w$}", w = widths[j])?;
                    if j + 1 < row.len() {
                        write!(f, " ")?;
                    }
                }
                writeln!(f, " ]")?;
            }
        }
        if let Some(ts) = self.ts {
            writeln!(f, "Ts = {ts} s")?;
        }
        Ok(())
    }
}
