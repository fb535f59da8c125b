//! Continuous and discrete algebraic Riccati equations (stabilising solutions).

use nalgebra::DMatrix;
use num_complex::Complex64;

use super::{
    check_square, dlyap_with_schur, lyap_with_schur, norm1, positive_definite, symmetric,
    symmetrize,
};
use crate::linalg::qz::GeneralizedSchur;
use crate::linalg::rotation::{qr_left, CMatrix};
use crate::linalg::schur::ComplexSchur;
use crate::linalg::{balance_scaling, check_finite_matrix, eigenvalues};
use crate::{Error, Result};

const CARE: &str = "continuous algebraic Riccati equation";
const DARE: &str = "discrete algebraic Riccati equation";

/// Options of [`care_with`] and [`dare_with`].
#[derive(Clone, Debug, PartialEq)]
pub struct RiccatiOptions {
    /// The cross weight N (n×m) of `2·xᵀ·N·u` in the cost; `None` for N = 0.
    pub cross_term: Option<DMatrix<f64>>,
    /// Scale the states by powers of two before the subspace computation (default `true`);
    /// the solution is returned in the original coordinates.
    pub balance: bool,
    /// At most this many Newton refinement steps (default 2); a step is kept only if it lowers
    /// the residual.
    pub refinement_steps: usize,
}

impl Default for RiccatiOptions {
    fn default() -> Self {
        Self {
            cross_term: None,
            balance: true,
            refinement_steps: 2,
        }
    }
}

/// The stabilising solution of an algebraic Riccati equation, with the gain it defines.
#[derive(Clone, Debug, PartialEq)]
pub struct RiccatiSolution {
    /// The solution X (n×n, symmetric).
    pub x: DMatrix<f64>,
    /// The gain K (m×n): `R⁻¹(BᵀX + Nᵀ)` for the CARE, `(R + BᵀXB)⁻¹(BᵀXA + Nᵀ)` for the
    /// DARE, so that `A − B·K` is stable (the LQR state-feedback gain of `u = −K·x`).
    pub k: DMatrix<f64>,
    /// Eigenvalues of `A − B·K`, sorted by real part then imaginary part.
    pub closed_loop_poles: Vec<Complex64>,
    /// Relative residual `‖Res(X)‖_F / (sum of the Frobenius norms of the equation's terms)`.
    pub residual: f64,
    /// Condition estimate of X (relative perturbation of X per relative perturbation of the
    /// data), after Kenney & Hewer (1990) / Byers (1985): for the CARE
    /// `(‖Q₀‖ + 2‖A₀‖‖X‖ + ‖G‖‖X‖²)·‖H‖/‖X‖` with `A₀ = A − BR⁻¹Nᵀ`, `Q₀ = Q − NR⁻¹Nᵀ`,
    /// `G = BR⁻¹Bᵀ` and H solving `A_cᵀH + HA_c + I = 0` (`A_c = A − BK`; 2-norms); for the
    /// DARE `(‖Q₀‖ + ‖A₀‖²‖X‖(1 + ‖G‖‖X‖))·‖H‖/‖X‖` with `A_cᵀHA_c − H + I = 0`. Above about
    /// 1e12 expect few correct digits.
    pub condition: f64,
    /// How many Newton refinement steps were kept.
    pub refinement_steps: usize,
}

/// Solves the continuous algebraic Riccati equation **`AᵀX + XA − XBR⁻¹BᵀX + Q = 0`** for its
/// stabilising solution (the LQR Riccati equation; scipy's `solve_continuous_are(A, B, Q, R)`).
/// With a cross term use [`care_with`].
///
/// # Errors
/// See [`care_with`].
///
/// # Examples
/// ```
/// use kendali::matrix_equations::care;
/// use nalgebra::dmatrix;
/// // ẋ = x + u, Q = 1, R = 1: X = 1 + √2, K = 1 + √2, closed-loop pole −√2
/// let s = care(&dmatrix![1.0], &dmatrix![1.0], &dmatrix![1.0], &dmatrix![1.0])?;
/// assert!((s.x[(0, 0)] - (1.0 + 2f64.sqrt())).abs() < 1e-15);
/// assert!((s.closed_loop_poles[0].re + 2f64.sqrt()).abs() < 1e-15);
/// # Ok::<(), kendali::Error>(())
/// ```
pub fn care(
    a: &DMatrix<f64>,
    b: &DMatrix<f64>,
    q: &DMatrix<f64>,
    r: &DMatrix<f64>,
) -> Result<RiccatiSolution> {
    care_with(a, b, q, r, &RiccatiOptions::default())
}

/// Solves **`AᵀX + XA − (XB + N)R⁻¹(BᵀX + Nᵀ) + Q = 0`** for its stabilising solution X
/// (every eigenvalue of `A − BK`, `K = R⁻¹(BᵀX + Nᵀ)`, in the open left half-plane).
///
/// Q (n×n) and R (m×m) must be symmetric and R positive definite; Q need not be
/// semidefinite. A stabilising solution exists when (A, B) is stabilisable and the
/// Hamiltonian has no eigenvalue on the imaginary axis (for `[[Q, N], [Nᵀ, R]] ⪰ 0`: when
/// (Q₀, A₀) has no unobservable mode on the imaginary axis). Method and accuracy: see the
/// [module docs](super).
///
/// # Errors
/// - [`Error::EmptyInput`], [`Error::DimensionMismatch`], [`Error::NonFinite`] for empty,
///   mis-sized or non-finite data; [`Error::TooLarge`] above [`MAX_ORDER`](super::MAX_ORDER)
///   states;
/// - [`Error::NotSymmetric`] for a non-symmetric Q or R; [`Error::NotPositiveDefinite`] for R;
/// - [`Error::NoStabilizingSolution`] when the Hamiltonian has eigenvalues on (or within
///   rounding of) the imaginary axis, when (A, B) is not stabilisable, or when the computed X
///   does not stabilise `A − BK`;
/// - [`Error::NotConverged`] if the QZ iteration fails (not seen in testing).
///
/// # Examples
/// ```
/// use kendali::matrix_equations::{care_with, RiccatiOptions};
/// use nalgebra::dmatrix;
/// let (a, b) = (dmatrix![0.0, 1.0; -2.0, -3.0], dmatrix![0.0; 1.0]);
/// let (q, r) = (dmatrix![4.0, 0.0; 0.0, 1.0], dmatrix![1.0]);
/// let n = dmatrix![0.5; 0.0];
/// let opts = RiccatiOptions { cross_term: Some(n.clone()), ..Default::default() };
/// let s = care_with(&a, &b, &q, &r, &opts)?;
/// let xb_n = &s.x * &b + &n;
/// let res = a.transpose() * &s.x + &s.x * &a - &xb_n * xb_n.transpose() + &q; // R = 1
/// assert!(res.norm() < 1e-13);
/// # Ok::<(), kendali::Error>(())
/// ```
pub fn care_with(
    a: &DMatrix<f64>,
    b: &DMatrix<f64>,
    q: &DMatrix<f64>,
    r: &DMatrix<f64>,
    options: &RiccatiOptions,
) -> Result<RiccatiSolution> {
    let p = Problem::new(a, b, q, r, options.cross_term.as_ref(), false)?;
    p.solve(false, options)
}

/// Solves the discrete algebraic Riccati equation
/// **`AᵀXA − X − AᵀXB(R + BᵀXB)⁻¹BᵀXA + Q = 0`** for its stabilising solution (the discrete
/// LQR Riccati equation; scipy's `solve_discrete_are(A, B, Q, R)`). With a cross term use
/// [`dare_with`].
///
/// # Errors
/// See [`dare_with`].
///
/// # Examples
/// ```
/// use kendali::matrix_equations::dare;
/// use nalgebra::dmatrix;
/// // x⁺ = 2x + u, Q = R = 1: X = 2 + √5 (from X² − 4X − 1 = 0)
/// let s = dare(&dmatrix![2.0], &dmatrix![1.0], &dmatrix![1.0], &dmatrix![1.0])?;
/// assert!((s.x[(0, 0)] - (2.0 + 5f64.sqrt())).abs() < 1e-14);
/// assert!(s.closed_loop_poles[0].norm() < 1.0);
/// # Ok::<(), kendali::Error>(())
/// ```
pub fn dare(
    a: &DMatrix<f64>,
    b: &DMatrix<f64>,
    q: &DMatrix<f64>,
    r: &DMatrix<f64>,
) -> Result<RiccatiSolution> {
    dare_with(a, b, q, r, &RiccatiOptions::default())
}

/// Solves **`AᵀXA − X − (AᵀXB + N)(R + BᵀXB)⁻¹(BᵀXA + Nᵀ) + Q = 0`** for its stabilising
/// solution X (every eigenvalue of `A − BK`, `K = (R + BᵀXB)⁻¹(BᵀXA + Nᵀ)`, strictly inside
/// the unit circle). A may be singular, and R only needs to be symmetric positive
/// *semi*definite as long as `R + BᵀXB` is positive definite at the solution (the DAREX
/// benchmarks with R = 0 are solved).
///
/// # Errors
/// As [`care_with`], with the unit circle in place of the imaginary axis;
/// [`Error::NotPositiveDefinite`] for an R with a negative eigenvalue, and
/// [`Error::NoStabilizingSolution`] if `R + BᵀXB` is singular at the computed X.
///
/// # Examples
/// ```
/// use kendali::matrix_equations::{dare_with, RiccatiOptions};
/// use nalgebra::dmatrix;
/// // a singular A (a pure delay chain) is fine
/// let a = dmatrix![0.0, 1.0; 0.0, 0.0];
/// let b = dmatrix![0.0; 1.0];
/// let s = dare_with(&a, &b, &dmatrix![1.0, 0.0; 0.0, 1.0], &dmatrix![1.0], &RiccatiOptions::default())?;
/// assert!(s.residual < 1e-14);
/// assert!(s.closed_loop_poles.iter().all(|p| p.norm() < 1.0));
/// # Ok::<(), kendali::Error>(())
/// ```
pub fn dare_with(
    a: &DMatrix<f64>,
    b: &DMatrix<f64>,
    q: &DMatrix<f64>,
    r: &DMatrix<f64>,
    options: &RiccatiOptions,
) -> Result<RiccatiSolution> {
    let p = Problem::new(a, b, q, r, options.cross_term.as_ref(), true)?;
    p.solve(true, options)
}

/// A validated Riccati problem.
struct Problem {
    a: DMatrix<f64>,
    b: DMatrix<f64>,
    q: DMatrix<f64>,
    r: DMatrix<f64>,
    /// The Cholesky factor of R when R ≻ 0 (always for the CARE; a DARE may have R ⪰ 0).
    r_chol: Option<nalgebra::Cholesky<f64, nalgebra::Dyn>>,
    n_cross: DMatrix<f64>,
}

impl Problem {
    fn new(
        a: &DMatrix<f64>,
        b: &DMatrix<f64>,
        q: &DMatrix<f64>,
        r: &DMatrix<f64>,
        cross: Option<&DMatrix<f64>>,
        discrete: bool,
    ) -> Result<Self> {
        let n = check_square("A", a)?;
        let m = b.ncols();
        if b.nrows() != n || m == 0 {
            return Err(Error::DimensionMismatch {
                what: "B must be states x inputs (at least one input)",
                expected: (n, m.max(1)),
                found: b.shape(),
            });
        }
        if q.shape() != (n, n) {
            return Err(Error::DimensionMismatch {
                what: "Q must be states x states",
                expected: (n, n),
                found: q.shape(),
            });
        }
        if r.shape() != (m, m) {
            return Err(Error::DimensionMismatch {
                what: "R must be inputs x inputs",
                expected: (m, m),
                found: r.shape(),
            });
        }
        if m > super::MAX_ORDER {
            return Err(Error::TooLarge {
                what: "number of inputs",
                requested: m,
                limit: super::MAX_ORDER,
            });
        }
        check_finite_matrix("A", a)?;
        check_finite_matrix("B", b)?;
        check_finite_matrix("Q", q)?;
        check_finite_matrix("R", r)?;
        let n_cross = match cross {
            Some(nc) => {
                if nc.shape() != (n, m) {
                    return Err(Error::DimensionMismatch {
                        what: "the cross term N must be states x inputs",
                        expected: (n, m),
                        found: nc.shape(),
                    });
                }
                check_finite_matrix("N", nc)?;
                nc.clone()
            }
            None => DMatrix::zeros(n, m),
        };
        let q = symmetric("Q", q)?;
        let r = symmetric("R", r)?;
        let r_chol = if discrete {
            // The DARE needs only R + BᵀXB ≻ 0 (checked at the solution): R ⪰ 0 suffices.
            let min_eig = r.clone().symmetric_eigen().eigenvalues.min();
            if min_eig < -1e2 * f64::EPSILON * norm1(&r) {
                return Err(Error::NotPositiveDefinite {
                    what: "R (the discrete Riccati equation needs R positive semidefinite)",
                });
            }
            positive_definite("R", &r).ok()
        } else {
            Some(positive_definite("R", &r)?)
        };
        Ok(Self {
            a: a.clone(),
            b: b.clone(),
            q,
            r,
            r_chol,
            n_cross,
        })
    }

    fn equation(discrete: bool) -> &'static str {
        if discrete {
            DARE
        } else {
            CARE
        }
    }

    fn solve(&self, discrete: bool, options: &RiccatiOptions) -> Result<RiccatiSolution> {
        let equation = Self::equation(discrete);
        let n = self.a.nrows();
        let m = self.b.ncols();
        // Scale the weights (X scales with them; K does not) to keep magnitudes near 1.
        let w = norm1(&self.q).max(norm1(&self.r)).max(norm1(&self.n_cross));
        let wscale = pow2_near(if w > 0.0 { w } else { 1.0 });
        let (q, r, nc) = (&self.q / wscale, &self.r / wscale, &self.n_cross / wscale);
        // State scaling x = D·x̃ (balancing): Ã = D⁻¹AD, B̃ = D⁻¹B, Q̃ = DQD, Ñ = DN.
        let d = if options.balance {
            self.balancing(&q, &r)?
        } else {
            vec![1.0; n]
        };
        let at = DMatrix::from_fn(n, n, |i, j| self.a[(i, j)] * d[j] / d[i]);
        let bt = DMatrix::from_fn(n, m, |i, j| self.b[(i, j)] / d[i]);
        let qt = DMatrix::from_fn(n, n, |i, j| q[(i, j)] * d[i] * d[j]);
        let nt = DMatrix::from_fn(n, m, |i, j| nc[(i, j)] * d[i]);
        let xt = subspace_solution(&at, &bt, &qt, &r, &nt, discrete)?;
        let mut x = DMatrix::from_fn(n, n, |i, j| xt[(i, j)] / (d[i] * d[j]) * wscale);
        symmetrize(&mut x);
        check_finite_matrix("Riccati solution (overflow)", &x)?;
        let mut eval = self.evaluate(&x, discrete)?;
        let mut steps = 0;
        for _ in 0..options.refinement_steps {
            if eval.residual == 0.0 {
                break;
            }
            let Ok(next) = self.newton_step(&x, &eval, discrete) else {
                break;
            };
            let Ok(next_eval) = self.evaluate(&next, discrete) else {
                break;
            };
            if next_eval.residual < eval.residual
                && is_stable_with_margin(&next_eval.poles, discrete)
            {
                x = next;
                eval = next_eval;
                steps += 1;
            } else {
                break;
            }
        }
        if !is_stable_with_margin(&eval.poles, discrete) {
            return Err(Error::NoStabilizingSolution {
                equation,
                reason: "the computed solution does not stabilise A − B·K: the problem is at the edge of solvability (a mode of (A, B) nearly unstabilisable, or of (Q, A) nearly unobservable on the stability boundary)",
            });
        }
        let condition = self.condition(&x, &eval, discrete);
        let mut poles = eval.poles;
        crate::linalg::sort_complex(&mut poles);
        Ok(RiccatiSolution {
            x,
            k: eval.k,
            closed_loop_poles: poles,
            residual: eval.residual,
            condition,
            refinement_steps: steps,
        })
    }

    /// Power-of-two state scaling from balancing the Hamiltonian's magnitudes, restricted to
    /// the symplectic form diag(D, D⁻¹) (D = √(S₁/S₂) for the free balancing diag(S₁, S₂)).
    fn balancing(&self, q: &DMatrix<f64>, r: &DMatrix<f64>) -> Result<Vec<f64>> {
        let n = self.a.nrows();
        // Magnitudes only: G = B·R⁻¹·Bᵀ, or |B|·|B|ᵀ/‖R‖ when R is singular (DARE).
        let g = match positive_definite("R", r) {
            Ok(chol) => &self.b * chol.solve(&self.b.transpose()),
            Err(_) => {
                let ab = self.b.abs();
                let bb = &ab * ab.transpose();
                let scale = norm1(r).max(norm1(&bb)).max(f64::MIN_POSITIVE);
                bb / scale
            }
        };
        let mut h = DMatrix::zeros(2 * n, 2 * n);
        for i in 0..n {
            for j in 0..n {
                h[(i, j)] = self.a[(i, j)].abs();
                h[(i, n + j)] = g[(i, j)].abs();
                h[(n + i, j)] = q[(i, j)].abs();
                h[(n + i, n + j)] = self.a[(j, i)].abs();
            }
        }
        let s = balance_scaling(&mut h);
        Ok((0..n)
            .map(|i| {
                let e = ((s[i].log2() - s[n + i].log2()) / 2.0).round();
                if e.is_finite() {
                    2f64.powi(e.clamp(-500.0, 500.0) as i32)
                } else {
                    1.0
                }
            })
            .collect())
    }

    /// Gain, closed-loop poles and relative residual of a candidate X.
    fn evaluate(&self, x: &DMatrix<f64>, discrete: bool) -> Result<Evaluation> {
        let (a, b, q, r, nc) = (&self.a, &self.b, &self.q, &self.r, &self.n_cross);
        let (k, res, scale) = if discrete {
            let xa = x * a;
            let xb = x * b;
            let s = r + b.transpose() * &xb;
            let rhs = b.transpose() * &xa + nc.transpose();
            // R + BᵀXB need only be invertible (it is indefinite for an indefinite Q, e.g.
            // DAREX 1.2); LU with a conditioning check.
            let lu = s.clone().lu();
            let k = lu.solve(&rhs).filter(|k| k.iter().all(|v| v.is_finite()));
            let smax = s.abs().max();
            let umin = lu
                .u()
                .diagonal()
                .iter()
                .fold(f64::INFINITY, |m, v| m.min(v.abs()));
            let k = match k {
                Some(k) if umin > 1e2 * f64::EPSILON * smax => k,
                _ => {
                    return Err(Error::NoStabilizingSolution {
                        equation: DARE,
                        reason: "R + BᵀXB is singular at the computed X",
                    })
                }
            };
            let atxa = a.transpose() * &xa;
            let quad = rhs.transpose() * &k;
            let res = &atxa - x - &quad + q;
            let scale = atxa.norm() + x.norm() + quad.norm() + q.norm();
            (k, res, scale)
        } else {
            let chol = self
                .r_chol
                .as_ref()
                .ok_or(Error::NotPositiveDefinite { what: "R" })?;
            let xb_n = x * b + nc;
            let k = chol.solve(&xb_n.transpose());
            let atx = a.transpose() * x;
            let quad = &xb_n * &k;
            let res = &atx + atx.transpose() - &quad + q;
            let scale = 2.0 * atx.norm() + quad.norm() + q.norm();
            (k, res, scale)
        };
        let ac = a - b * &k;
        let poles = eigenvalues(&ac)?;
        let residual = if scale > 0.0 { res.norm() / scale } else { 0.0 };
        if !residual.is_finite() {
            return Err(Error::NoStabilizingSolution {
                equation: Self::equation(discrete),
                reason: "the solution overflows: rescale the model or the weights",
            });
        }
        Ok(Evaluation {
            k,
            ac,
            res,
            poles,
            residual,
        })
    }

    /// One Newton step: solve the Lyapunov equation of the closed loop for the correction.
    fn newton_step(
        &self,
        x: &DMatrix<f64>,
        e: &Evaluation,
        discrete: bool,
    ) -> Result<DMatrix<f64>> {
        let act = e.ac.transpose();
        let schur = ComplexSchur::of_real(&act)?;
        // CARE: A_cᵀΔ + ΔA_c + Res = 0; DARE: A_cᵀΔA_c − Δ + Res = 0.
        let delta = if discrete {
            dlyap_with_schur(&schur, &e.res, true)?
        } else {
            lyap_with_schur(&schur, &e.res, true)?
        };
        let mut next = x + delta;
        symmetrize(&mut next);
        check_finite_matrix("Riccati refinement", &next)?;
        Ok(next)
    }

    fn condition(&self, x: &DMatrix<f64>, e: &Evaluation, discrete: bool) -> f64 {
        let n = x.nrows();
        // R, or R + BᵀXB for a DARE with a singular R.
        let r_used = if discrete && self.r_chol.is_none() {
            &self.r + self.b.transpose() * x * &self.b
        } else {
            self.r.clone()
        };
        let lu = r_used.lu();
        let (Some(rinv_nt), Some(rinv_bt)) = (
            lu.solve(&self.n_cross.transpose()),
            lu.solve(&self.b.transpose()),
        ) else {
            return f64::INFINITY;
        };
        let a0 = &self.a - &self.b * &rinv_nt;
        let q0 = &self.q - &self.n_cross * &rinv_nt;
        let g = &self.b * rinv_bt;
        let Ok(schur) = ComplexSchur::of_real(&e.ac.transpose()) else {
            return f64::INFINITY;
        };
        let eye = DMatrix::identity(n, n);
        let h = if discrete {
            dlyap_with_schur(&schur, &eye, true)
        } else {
            lyap_with_schur(&schur, &eye, true)
        };
        let Ok(h) = h else {
            return f64::INFINITY;
        };
        let nx = norm2(x);
        if nx == 0.0 {
            return norm2(&h);
        }
        let (na, nq, ng) = (norm2(&a0), norm2(&q0), norm2(&g));
        let num = if discrete {
            nq + na * na * nx * (1.0 + ng * nx)
        } else {
            nq + 2.0 * na * nx + ng * nx * nx
        };
        let c = num * norm2(&h) / nx;
        if c.is_finite() {
            c
        } else {
            f64::INFINITY
        }
    }
}

struct Evaluation {
    k: DMatrix<f64>,
    ac: DMatrix<f64>,
    res: DMatrix<f64>,
    poles: Vec<Complex64>,
    residual: f64,
}

/// Stability with a margin: a pole counts as stable when its damping ratio exceeds
/// 10·√ε ≈ 1.5e-7 — `−Re p / |p|` for a continuous pole, the same for `s = ln z` of a discrete
/// one (so a slow real discrete pole at 1 − 1e-9 is stable, an undamped pair on the unit circle
/// is not). Closer to the boundary, floating point cannot tell the pole from it (a defective
/// pair of Hamiltonian eigenvalues on the axis splits by O(√ε)), so it does not count as
/// stabilised. Scale-free: state and time scaling leave the test unchanged.
fn is_stable_with_margin(poles: &[Complex64], discrete: bool) -> bool {
    let margin = 10.0 * f64::EPSILON.sqrt();
    poles.iter().all(|&p| {
        if discrete {
            if p.norm() >= 1.0 {
                return false;
            }
            if p.norm() == 0.0 {
                return true;
            }
            let s = p.ln();
            s.re < -margin * s.norm()
        } else {
            p.re < 0.0 && p.re < -margin * p.norm()
        }
    })
}

/// Spectral norm (largest singular value) of a finite matrix.
fn norm2(m: &DMatrix<f64>) -> f64 {
    if m.is_empty() {
        return 0.0;
    }
    if m.iter().any(|v| !v.is_finite()) {
        return f64::INFINITY;
    }
    crate::linalg::sorted_svd(m, false, false)
        .ok()
        .and_then(|(_, sv, _)| sv.first().copied())
        .unwrap_or_else(|| m.norm())
}

/// The power of two nearest to `w` (w > 0, finite).
fn pow2_near(w: f64) -> f64 {
    let e = w.log2().round().clamp(-1000.0, 1000.0) as i32;
    2f64.powi(e)
}

/// X from the stable deflating subspace of the compressed extended pencil.
fn subspace_solution(
    a: &DMatrix<f64>,
    b: &DMatrix<f64>,
    q: &DMatrix<f64>,
    r: &DMatrix<f64>,
    nc: &DMatrix<f64>,
    discrete: bool,
) -> Result<DMatrix<f64>> {
    let equation = Problem::equation(discrete);
    let n = a.nrows();
    let m = b.ncols();
    let size = 2 * n + m;
    let c = |v: f64| Complex64::new(v, 0.0);
    let mut big_m = CMatrix::zeros(size, 2 * n);
    let mut big_l = CMatrix::zeros(size, 2 * n);
    let mut last = CMatrix::zeros(size, m);
    for i in 0..n {
        for j in 0..n {
            big_m[(i, j)] = c(a[(i, j)]);
            big_m[(n + i, j)] = c(-q[(i, j)]);
            if discrete {
                big_l[(n + i, n + j)] = c(a[(j, i)]);
            } else {
                big_m[(n + i, n + j)] = c(-a[(j, i)]);
            }
        }
        big_l[(i, i)] = c(1.0);
        if discrete {
            big_m[(n + i, n + i)] = c(1.0);
        } else {
            big_l[(n + i, n + i)] = c(1.0);
        }
        for j in 0..m {
            last[(i, j)] = c(b[(i, j)]);
            last[(n + i, j)] = c(-nc[(i, j)]);
            big_m[(2 * n + j, i)] = c(nc[(i, j)]);
            if discrete {
                big_l[(2 * n + j, n + i)] = c(-b[(i, j)]);
            } else {
                big_m[(2 * n + j, n + i)] = c(b[(i, j)]);
            }
        }
    }
    for i in 0..m {
        for j in 0..m {
            last[(2 * n + i, j)] = c(r[(i, j)]);
        }
    }
    // Compress: Qᴴ·[B; −N; R] = [R_c; 0] — the last 2n rows of Qᴴ·(M, L) form the pencil.
    qr_left(&mut last, None, &mut [&mut big_m, &mut big_l]);
    let pm = big_m.rows(m, 2 * n).into_owned();
    let pl = big_l.rows(m, 2 * n).into_owned();
    let mut qz = GeneralizedSchur::with_vectors(pm, pl, false, true)?;
    // Which eigenvalues are stable; refuse eigenvalues on (or within rounding of) the boundary.
    let pairs = qz.eigenpairs();
    let mut stable = 0;
    let mut boundary = false;
    let norm_s = qz.s.norm();
    let norm_t = qz.t.norm();
    for p in &pairs {
        let Some(l) = p.finite() else {
            continue;
        };
        // On the boundary within first-order rounding, in the homogeneous form (α, β) so that
        // near-infinite eigenvalues (tiny β) are judged as accurately as the others:
        // Re λ = Re(α·β̄)/|β|², |λ| − 1 ∝ |α|² − |β|².
        let (al, be) = (p.alpha, p.beta);
        let tol = 1e2 * f64::EPSILON;
        let on_boundary = if discrete {
            (al.norm_sqr() - be.norm_sqr()).abs()
                <= tol * 2.0 * (norm_s * al.norm() + norm_t * be.norm())
        } else {
            (al * be.conj()).re.abs() <= tol * (norm_s * be.norm() + norm_t * al.norm())
        };
        if on_boundary {
            boundary = true;
        }
        let inside = if discrete { l.norm() < 1.0 } else { l.re < 0.0 };
        if inside {
            stable += 1;
        }
    }
    if boundary {
        return Err(Error::NoStabilizingSolution {
            equation,
            reason: if discrete {
                "the symplectic pencil has eigenvalues on the unit circle: (Q, A) has an unobservable mode on the unit circle or (A, B) an uncontrollable one there; move it (e.g. add weight on that mode) or check the model"
            } else {
                "the Hamiltonian has eigenvalues on the imaginary axis: (Q, A) has an unobservable mode on the imaginary axis or (A, B) an uncontrollable one there; weight that mode in Q or check the model"
            },
        });
    }
    if stable != n {
        return Err(Error::NoStabilizingSolution {
            equation,
            reason: "the pencil does not split into n stable and n unstable eigenvalues: (A, B) is not stabilisable or the data are degenerate",
        });
    }
    let selected = qz.reorder(|p| match p.finite() {
        Some(l) => {
            if discrete {
                l.norm() < 1.0
            } else {
                l.re < 0.0
            }
        }
        None => false,
    });
    debug_assert_eq!(selected, n);
    let u1 = qz.z.view((0, 0), (n, n)).into_owned();
    let u2 = qz.z.view((n, 0), (n, n)).into_owned();
    // U₁ must be well conditioned: its smallest singular value measures how far (A, B) is from
    // losing stabilisability.
    // nalgebra's SVD panics or loops on non-finite input: check first
    let sv = u1
        .iter()
        .all(|v| v.is_finite())
        .then(|| u1.clone().try_svd(false, false, f64::EPSILON, 1000))
        .flatten()
        .map(|s| s.singular_values);
    let smin = sv.as_ref().map(|s| s.min()).unwrap_or(0.0);
    if smin.is_nan() || smin <= (n as f64) * f64::EPSILON {
        return Err(Error::NoStabilizingSolution {
            equation,
            reason: "the stable subspace has no graph form (U₁ singular): (A, B) is not stabilisable, or the solution is unbounded",
        });
    }
    // X = U₂·U₁⁻¹  ⇔  U₁ᵀ·Xᵀ = U₂ᵀ
    let lu = u1.transpose().lu();
    let xt = lu
        .solve(&u2.transpose())
        .ok_or(Error::NoStabilizingSolution {
            equation,
            reason:
                "the stable subspace has no graph form (U₁ singular): (A, B) is not stabilisable",
        })?;
    let xc = xt.transpose();
    let x = xc.map(|z| z.re);
    Ok(x)
}
