//! Crate-private dense linear-algebra kernels shared by the LTI, design and analysis modules:
//! balanced eigenvalues, a guarded matrix exponential, complex Schur and QZ decompositions with
//! eigenvalue reordering ([`schur`], [`qz`]), and the rotations they are built from.
//!
//! Why in-crate kernels: nalgebra 0.34 has a real Schur form but neither eigenvalue reordering
//! nor QZ (and its Schur and SVD can stall or return wrong vectors on defective or nearly
//! rank-deficient input); faer 0.23–0.24 has a generalised Schur decomposition (`gevd`) but
//! no public reordering, so adding it would still leave the reordering to write. The complex
//! Schur/QZ here, with their swaps, solve every CAREX/DAREX benchmark that has a solution
//! within 100·ε·cond (most more accurately than scipy/LAPACK) and a 10-state LQR in about
//! 0.5 ms (scipy: 0.73 ms); a real double-shift QZ would cut that further.

pub(crate) mod hqr;
pub(crate) mod logm;
pub(crate) mod qz;
pub(crate) mod rotation;
pub(crate) mod schur;

use nalgebra::{DMatrix, Schur};
use num_complex::Complex64;

use crate::{Error, Result};

/// Eigenvalues of the companion matrix of the monic polynomial `monic` = [1, a₁, …, aₙ]
/// (first row −a₁ … −aₙ, ones on the subdiagonal), balanced first; falls back to
/// [`eigenvalues`] if the iteration does not converge.
///
/// Scaling and balancing work on the companion's two non-zero lines (its first row and its
/// subdiagonal), which a diagonal similarity keeps: O(n) per balancing sweep instead of the
/// dense O(n²), the same scalings as [`balance_scaling`] up to the order of the sums.
pub(crate) fn companion_eigenvalues(monic: &[f64]) -> Result<Vec<Complex64>> {
    let n = monic.len().saturating_sub(1);
    if n == 0 {
        return Ok(Vec::new());
    }
    if let Some(index) = monic.iter().position(|v| !v.is_finite()) {
        return Err(Error::NonFinite {
            what: "companion matrix",
            index,
        });
    }
    // row[j] = entry (0, j); sub[i] = entry (i, i − 1) for i ≥ 1 (sub[0] unused)
    let mut row: Vec<f64> = monic[1..].iter().map(|a| -a).collect();
    let mut sub = vec![1.0f64; n];
    let unscale = unit_exponent(row.iter().fold(1.0f64, |m, v| m.max(v.abs())));
    if unscale != 0 {
        row.iter_mut().for_each(|v| *v = pow2_mul(*v, -unscale));
        sub.iter_mut().for_each(|v| *v = pow2_mul(*v, -unscale));
    }
    balance_companion(&mut row, &mut sub);
    let build = || {
        let mut h = DMatrix::zeros(n, n);
        for (j, &v) in row.iter().enumerate() {
            h[(0, j)] = v;
        }
        for i in 1..n {
            h[(i, i - 1)] = sub[i];
        }
        h
    };
    let ev = match hqr::eigenvalues_of_hessenberg(build()) {
        Ok(ev) => ev,
        Err(_) => eigenvalues(&build())?,
    };
    scale_back(ev, unscale)
}

/// [`balance_scaling`] on a companion matrix held as its first row and subdiagonal.
fn balance_companion(row: &mut [f64], sub: &mut [f64]) {
    let n = row.len();
    for _ in 0..64 {
        let mut converged = true;
        for i in 0..n {
            // off-diagonal column and row sums of line i
            let c = if i > 0 { row[i].abs() } else { 0.0 }
                + if i + 1 < n { sub[i + 1].abs() } else { 0.0 };
            let r = if i == 0 {
                row[1..].iter().map(|v| v.abs()).sum::<f64>()
            } else {
                sub[i].abs()
            };
            if let Some(f) = balance_factor(c, r) {
                converged = false;
                // column i times f, row i over f (the diagonal entry (0, 0) is unchanged)
                if i > 0 {
                    row[i] *= f;
                    sub[i] /= f;
                } else {
                    row[1..].iter_mut().for_each(|v| *v /= f);
                }
                if i + 1 < n {
                    sub[i + 1] *= f;
                }
            }
        }
        if converged {
            break;
        }
    }
}

/// Power of two 2ᵉ, split in two factors so that e up to ±2000 neither overflows nor
/// underflows in the intermediate (2¹⁰⁷⁴ alone is not finite).
pub(crate) fn pow2_mul(x: f64, e: i32) -> f64 {
    let h = e / 2;
    x * 2f64.powi(h) * 2f64.powi(e - h)
}

/// Scales `m` by a power of two (exact) so its largest entry is near 1 when that entry is
/// beyond 2^±400, and returns the exponent that undoes it (0 if unscaled). Eigenvalues scale
/// with the matrix, so eigenvalues of 1e300-sized matrices are computed without overflow.
fn scale_to_unit(m: &mut DMatrix<f64>) -> i32 {
    let e = unit_exponent(m.amax());
    if e != 0 {
        m.apply(|v| *v = pow2_mul(*v, -e));
    }
    e
}

/// The exponent e with 2⁻ᵉ·`big` near 1 when `big` is beyond 2^±400, else 0 (no scaling).
fn unit_exponent(big: f64) -> i32 {
    if !(big > 0.0 && big.is_finite()) || (2f64.powi(-400)..2f64.powi(400)).contains(&big) {
        return 0;
    }
    big.log2().round() as i32
}

/// Eigenvalues of a scaled matrix moved back; [`Error::Overflow`] if one exceeds f64.
fn scale_back(ev: Vec<Complex64>, e: i32) -> Result<Vec<Complex64>> {
    if e == 0 {
        return Ok(ev);
    }
    let ev: Vec<Complex64> = ev
        .into_iter()
        .map(|z| Complex64::new(pow2_mul(z.re, e), pow2_mul(z.im, e)))
        .collect();
    if ev.iter().all(|z| z.re.is_finite() && z.im.is_finite()) {
        Ok(ev)
    } else {
        Err(Error::Overflow {
            what: "eigenvalues",
        })
    }
}

/// Eigenvalues of a real square matrix, computed on a balanced copy (Parlett–Reinsch diagonal
/// scaling, which leaves eigenvalues unchanged but reduces their sensitivity to rounding).
///
/// Complex eigenvalues come in exact conjugate pairs (from the 2×2 blocks of the real Schur form).
pub(crate) fn eigenvalues(m: &DMatrix<f64>) -> Result<Vec<Complex64>> {
    let n = m.nrows();
    if n == 0 {
        return Ok(Vec::new());
    }
    if let Some(index) = m.iter().position(|v| !v.is_finite()) {
        return Err(Error::NonFinite {
            what: "matrix",
            index,
        });
    }
    let mut b = m.clone();
    let unscale = scale_to_unit(&mut b);
    if unscale != 0 {
        return scale_back(eigenvalues(&b)?, unscale);
    }
    balance(&mut b);
    // First choice: the bounded Francis double-shift iteration with exceptional shifts
    // (eigenvalues only); nalgebra's Schur and the complex QR are fallbacks.
    if let Ok(ev) = hqr::hessenberg_eigenvalues(&b) {
        return Ok(ev);
    }
    let max_iter = 100 * n.max(10);
    if let Some(schur) = Schur::try_new(b.clone(), f64::EPSILON, max_iter) {
        return Ok(schur.complex_eigenvalues().iter().copied().collect());
    }
    // nalgebra's Francis iteration has no exceptional shifts and can stall on symmetric
    // structures (the companion matrix of s⁴ + 1, for one). An orthogonal similarity with a
    // fixed, irregular Householder vector breaks the structure without changing eigenvalues.
    for k in 1..=3 {
        let v = nalgebra::DVector::from_fn(n, |i, _| {
            1.0 + ((i + 1) * (k + 2)) as f64 * 0.618_033_988_75 % 1.0
        });
        let h = DMatrix::identity(n, n) - (&v * v.transpose()) * (2.0 / v.norm_squared());
        let c = &h * &b * &h;
        if let Some(schur) = Schur::try_new(c, f64::EPSILON, max_iter) {
            return Ok(schur.complex_eigenvalues().iter().copied().collect());
        }
    }
    // Last resort: the crate's complex QR iteration (exceptional shifts every 10 sweeps),
    // with the conjugate pairs restored.
    if let Ok(cs) = schur::ComplexSchur::of_real(&b) {
        return Ok(conjugate_pairs(cs.eigenvalues()));
    }
    Err(Error::NotConverged {
        what: "Schur decomposition (eigenvalues)",
        iterations: max_iter,
    })
}

/// Eigenvalues of a real matrix from a complex computation: near-real values become real and
/// the others are matched into exact conjugate pairs (each pair's mean of `z` and `conj(w)`).
fn conjugate_pairs(mut ev: Vec<Complex64>) -> Vec<Complex64> {
    let scale = ev
        .iter()
        .map(|z| z.norm())
        .fold(0.0, f64::max)
        .max(f64::MIN_POSITIVE);
    let tol = 1e3 * f64::EPSILON * scale;
    let n = ev.len();
    let mut used = vec![false; n];
    for i in 0..n {
        if used[i] {
            continue;
        }
        used[i] = true;
        if ev[i].im.abs() <= tol {
            ev[i].im = 0.0;
            continue;
        }
        // the unused partner closest to conj(ev[i])
        let target = ev[i].conj();
        let partner = (0..n)
            .filter(|&j| !used[j])
            .min_by(|&a, &b| (ev[a] - target).norm().total_cmp(&(ev[b] - target).norm()));
        if let Some(j) = partner {
            used[j] = true;
            let z = (ev[i] + ev[j].conj()) * 0.5;
            let z = if z.im < 0.0 { z.conj() } else { z };
            ev[i] = z;
            ev[j] = z.conj();
        }
    }
    ev
}

/// Largest 1-norm accepted by [`expm`]: nalgebra's Padé scaling-and-squaring forms up to the
/// 8th power of the matrix for its norm estimates, which must not overflow.
const EXPM_MAX_NORM: f64 = 1e35;

/// The matrix exponential, with the guards nalgebra's `exp` lacks: a non-finite or huge input
/// (whose norm estimates overflow and make the squaring count unbounded) is an error, and so is
/// an overflowing result.
pub(crate) fn expm(m: &DMatrix<f64>) -> Result<DMatrix<f64>> {
    check_finite_matrix("matrix to exponentiate", m)?;
    let norm1 = (0..m.ncols())
        .map(|j| m.column(j).iter().map(|v| v.abs()).sum::<f64>())
        .fold(0.0, f64::max);
    if norm1 > EXPM_MAX_NORM {
        return Err(Error::InvalidParameter {
            name: "norm of A·Δt",
            value: norm1,
            reason: "too large for the matrix exponential (above 1e35): rescale the model's units or shorten the step",
        });
    }
    let e = m.exp();
    check_finite_matrix(
        "matrix exponential (overflow: the model grows too fast over one step)",
        &e,
    )?;
    Ok(e)
}

/// Parlett–Reinsch balancing (as LAPACK's `dgebal` without permutation): diagonal similarity
/// scaling by powers of two until row and column norms match within a factor of 2. Capped at
/// 64 sweeps, so extreme magnitudes (where the scaling would underflow) cannot loop forever.
fn balance(m: &mut DMatrix<f64>) {
    balance_scaling(m);
}

/// The Parlett–Reinsch power-of-two factor f for a line with off-diagonal column sum `c` and
/// row sum `r` (scaling the column by f and the row by 1/f brings them within a factor 2),
/// or `None` when it would not lower c + r by 5 % (or a sum is zero or not finite).
fn balance_factor(c: f64, r: f64) -> Option<f64> {
    if c == 0.0 || r == 0.0 || !(c.is_finite() && r.is_finite()) {
        return None;
    }
    let s = c + r;
    let mut f = 1.0f64;
    let (mut cc, mut rr) = (c, r);
    while cc < rr / 2.0 && f < 1e150 {
        cc *= 2.0;
        rr /= 2.0;
        f *= 2.0;
    }
    while cc >= rr * 2.0 && f > 1e-150 {
        cc /= 2.0;
        rr *= 2.0;
        f /= 2.0;
    }
    (cc + rr < 0.95 * s).then_some(f)
}

/// [`balance`], returning the scaling `d`: the balanced matrix is `diag(d)⁻¹·M·diag(d)`.
pub(crate) fn balance_scaling(m: &mut DMatrix<f64>) -> Vec<f64> {
    let n = m.nrows();
    let mut d = vec![1.0f64; n];
    for _ in 0..64 {
        let mut converged = true;
        for i in 0..n {
            let mut c = 0.0f64;
            let mut r = 0.0f64;
            for j in 0..n {
                if j != i {
                    c += m[(j, i)].abs();
                    r += m[(i, j)].abs();
                }
            }
            if let Some(f) = balance_factor(c, r) {
                converged = false;
                d[i] *= f;
                for j in 0..n {
                    m[(j, i)] *= f;
                    m[(i, j)] /= f;
                }
            }
        }
        if converged {
            break;
        }
    }
    d
}

/// An orthonormal basis of ℝʳ for the rows of `m` (r×c) ordered by the singular values of
/// `m` (descending), with those singular values (r of them, zeros appended when c < r):
/// `Uᵀ·m` has its first rank(m) rows non-zero and the rest negligible.
pub(crate) fn left_basis(m: &DMatrix<f64>) -> Result<(DMatrix<f64>, Vec<f64>)> {
    jacobi_right(&m.transpose())
}

/// An orthonormal basis of ℝᶜ for the columns of `m` (r×c) ordered by singular value
/// (descending), with the singular values (c of them): `m·V` has its first rank(m) columns
/// non-zero.
pub(crate) fn right_basis(m: &DMatrix<f64>) -> Result<(DMatrix<f64>, Vec<f64>)> {
    jacobi_right(m)
}

/// (U if asked, singular values descending, V if asked).
pub(crate) type SortedSvd = (Option<DMatrix<f64>>, Vec<f64>, Option<DMatrix<f64>>);

/// SVD `m = U·Σ·Vᵀ` with the singular values in descending order: V (c×c, full) from the
/// one-sided Jacobi method, U's k = min(r, c) columns from `m·V` normalised (a zero singular
/// value gives a zero column). Finite entries required.
pub(crate) fn sorted_svd(m: &DMatrix<f64>, want_u: bool, want_v: bool) -> Result<SortedSvd> {
    let (r, c) = m.shape();
    let k = r.min(c);
    let (v, sv) = jacobi_right(m)?;
    let sv_k: Vec<f64> = sv.iter().take(k).copied().collect();
    let u = want_u.then(|| {
        let w = m * v.columns(0, k);
        DMatrix::from_fn(r, k, |i, j| {
            if sv_k[j] > 0.0 {
                w[(i, j)] / sv_k[j]
            } else {
                0.0
            }
        })
    });
    Ok((u, sv_k, want_v.then_some(v)))
}

/// One-sided Jacobi (Hestenes 1958; Demmel & Veselić 1992): plane rotations V with the
/// columns of `x·V` mutually orthogonal; returns V (c×c, orthogonal, columns ordered by
/// decreasing column norm) and those norms, which are the singular values of x. Accurate for
/// every rank, unlike nalgebra's bidiagonal SVD, whose vectors can be wrong for nearly
/// rank-deficient matrices (a 2×2 of rank 1 + 1e-10 recomposes with a 0.9 relative error).
/// At most 60 sweeps, a sweep O(c²·r).
fn jacobi_right(x: &DMatrix<f64>) -> Result<(DMatrix<f64>, Vec<f64>)> {
    check_finite_matrix("matrix (SVD)", x)?;
    let (r, c) = x.shape();
    let mut v = DMatrix::<f64>::identity(c, c);
    if r == 0 || c == 0 {
        return Ok((v, vec![0.0; c]));
    }
    // Scale by a power of two so squares neither overflow nor underflow.
    let big = x.iter().fold(0.0f64, |a, &b| a.max(b.abs()));
    if big == 0.0 {
        return Ok((v, vec![0.0; c]));
    }
    let scale = 2f64.powi(-(big.log2().round() as i32));
    let mut w = x * scale;
    let tol = f64::EPSILON * (r as f64).max(1.0);
    // Columns below ε·‖x‖_F are numerically zero (a wide x must end with c − r of them): their
    // direction is rounding noise, so they are not rotated.
    let negligible = (f64::EPSILON * w.norm()).powi(2);
    let mut converged = false;
    for _ in 0..60 {
        let mut rotated = false;
        for p in 0..c {
            for q in p + 1..c {
                let (mut alpha, mut beta, mut gamma) = (0.0, 0.0, 0.0);
                for i in 0..r {
                    let (a, b) = (w[(i, p)], w[(i, q)]);
                    alpha += a * a;
                    beta += b * b;
                    gamma += a * b;
                }
                if alpha <= negligible
                    || beta <= negligible
                    || gamma.abs() <= tol * (alpha * beta).sqrt()
                {
                    continue;
                }
                rotated = true;
                let zeta = (beta - alpha) / (2.0 * gamma);
                let t = zeta.signum() / (zeta.abs() + (1.0 + zeta * zeta).sqrt());
                let cs = 1.0 / (1.0 + t * t).sqrt();
                let sn = cs * t;
                for i in 0..r {
                    let (a, b) = (w[(i, p)], w[(i, q)]);
                    w[(i, p)] = cs * a - sn * b;
                    w[(i, q)] = sn * a + cs * b;
                }
                for i in 0..c {
                    let (a, b) = (v[(i, p)], v[(i, q)]);
                    v[(i, p)] = cs * a - sn * b;
                    v[(i, q)] = sn * a + cs * b;
                }
            }
        }
        if !rotated {
            converged = true;
            break;
        }
    }
    if !converged {
        return Err(Error::NotConverged {
            what: "singular value decomposition (one-sided Jacobi)",
            iterations: 60,
        });
    }
    let norms: Vec<f64> = (0..c).map(|j| w.column(j).norm() / scale).collect();
    let mut order: Vec<usize> = (0..c).collect();
    order.sort_by(|&a, &b| norms[b].total_cmp(&norms[a]));
    let v_sorted = DMatrix::from_fn(c, c, |i, j| v[(i, order[j])]);
    Ok((v_sorted, order.iter().map(|&j| norms[j]).collect()))
}

/// Sorts complex numbers by real part, then imaginary part (a deterministic order for output).
pub(crate) fn sort_complex(v: &mut [Complex64]) {
    v.sort_by(|a, b| a.re.total_cmp(&b.re).then(a.im.total_cmp(&b.im)));
}

/// Checks that a matrix holds only finite values.
pub(crate) fn check_finite_matrix(what: &'static str, m: &DMatrix<f64>) -> Result<()> {
    // a branch-free (vectorised) pass first; the index search only if something is off
    if m.as_slice().iter().fold(true, |all, v| all & v.is_finite()) {
        return Ok(());
    }
    // Row-major index in the error, as documented on `Error::NonFinite`.
    for i in 0..m.nrows() {
        for j in 0..m.ncols() {
            if !m[(i, j)].is_finite() {
                return Err(Error::NonFinite {
                    what,
                    index: i * m.ncols() + j,
                });
            }
        }
    }
    Ok(())
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn eigenvalues_of_rotation_are_conjugate() {
        let m = DMatrix::from_row_slice(2, 2, &[0.0, -2.0, 2.0, 0.0]);
        let mut e = eigenvalues(&m).unwrap();
        sort_complex(&mut e);
        assert!((e[0] - Complex64::new(0.0, -2.0)).norm() < 1e-14);
        assert_eq!(e[0], e[1].conj());
    }

    #[test]
    fn stalled_francis_iteration_is_retried() {
        // companion matrix of s⁴ + 1, on which the plain iteration stalls
        let mut m = DMatrix::zeros(4, 4);
        m[(0, 3)] = -1.0;
        for i in 1..4 {
            m[(i, i - 1)] = 1.0;
        }
        let e = eigenvalues(&m).unwrap();
        assert_eq!(e.len(), 4);
        for z in e {
            assert!((z.powi(4) + 1.0).norm() < 1e-13, "{z}");
        }
    }

    #[test]
    fn nan_is_an_error() {
        let m = DMatrix::from_row_slice(1, 2, &[0.0, f64::NAN]);
        assert_eq!(
            check_finite_matrix("A", &m),
            Err(Error::NonFinite {
                what: "A",
                index: 1
            })
        );
    }
}

#[cfg(test)]
mod svd_tests {
    use super::*;

    #[test]
    fn jacobi_svd_recomposes_nearly_rank_deficient_matrices() {
        let mut worst: f64 = 0.0;
        let mut state = 12345u64;
        let mut next = || {
            state = state
                .wrapping_mul(6_364_136_223_846_793_005)
                .wrapping_add(1_442_695_040_888_963_407);
            ((state >> 11) as f64 / (1u64 << 53) as f64) * 2.0 - 1.0
        };
        for _ in 0..5000 {
            let (a, b, c) = (next(), next(), next());
            let e = next() * 10f64.powi(-((next().abs() * 16.0) as i32));
            let m = DMatrix::from_row_slice(2, 3, &[a, b, a * c, b * c + e, 0.5 * a, b - e]);
            for mm in [m.clone(), m.transpose()] {
                let (u, sv, v) = sorted_svd(&mm, true, true).unwrap();
                let (u, v) = (u.unwrap(), v.unwrap());
                let k = sv.len();
                assert!(sv.windows(2).all(|w| w[0] >= w[1]));
                let s = DMatrix::from_diagonal(&nalgebra::DVector::from_vec(sv.clone()));
                let rec = &u * s * v.columns(0, k).transpose();
                worst = worst.max((rec - &mm).norm() / mm.norm());
                let vv = v.transpose() * &v - DMatrix::identity(v.ncols(), v.ncols());
                worst = worst.max(vv.norm());
            }
        }
        assert!(worst < 1e-14, "{worst:e}");
    }
}
