//! Roots by companion-matrix eigenvalues with Newton polishing.

use num_complex::Complex64;

use super::Polynomial;
use crate::linalg::companion_eigenvalues;
use crate::{Error, Result};

impl Polynomial {
    /// All complex roots, with multiplicity (`degree()` of them).
    ///
    /// # Method
    /// Exact zero roots (trailing zero coefficients) are split off first; degrees 1 and 2 use
    /// closed forms (the quadratic in its cancellation-free form); higher degrees take the
    /// eigenvalues of the balanced companion matrix, then up to four Newton steps on the
    /// original polynomial, each kept only if it lowers |p(z)|. Complex roots come in exact
    /// conjugate pairs.
    ///
    /// # Accuracy
    /// Simple, well-separated roots are accurate to a few ulps relative to the root size. A root
    /// of multiplicity m is only determined to about ε^(1/m) (ε ≈ 2.2e-16): 1e-8 for a double
    /// root, 6e-6 for a triple one. This is a property of the floating-point coefficients, not
    /// of the algorithm; keep repeated poles in factored (zpk or state-space) form when that
    /// matters. Coefficient form also loses accuracy quickly with degree (beyond ~10).
    ///
    /// # Checked accuracy
    /// Every returned root `z` is checked to be a root of a nearby polynomial: its relative
    /// backward error η(z) = |p(z)| / Σ|aₖ|·|z|ᵏ (Higham, *Accuracy and Stability of Numerical
    /// Algorithms*, 2nd ed., §5.1) must not exceed [`MAX_ROOT_BACKWARD_ERROR`]. At high degree
    /// (hundreds) the eigenvalues of the companion matrix can violate this, and then the roots
    /// are refused with [`Error::LostAccuracy`] rather than returned as roots. A small η does
    /// not make a root accurate (see *Accuracy* above for clusters); it makes it a root.
    ///
    /// # Errors
    /// [`Error::ZeroPolynomial`] for the zero polynomial (every point is a root);
    /// [`Error::Overflow`] when the coefficients over the leading one exceed f64 (roots that
    /// span more than the range of f64); [`Error::LostAccuracy`] when a computed root fails
    /// the backward-error check; [`Error::NotConverged`] if the eigenvalue iteration fails
    /// (not seen in practice). The work is O(n³) in the degree n, bounded by the size of the
    /// input.
    ///
    /// # Examples
    /// ```
    /// use kendali::Polynomial;
    /// let p = Polynomial::new(&[1.0, 0.0, 0.0, -1.0])?; // s³ − 1
    /// let r = p.roots()?;
    /// assert_eq!(r.len(), 3);
    /// assert!(r.iter().all(|z| (z.norm() - 1.0).abs() < 1e-14));
    /// # Ok::<(), kendali::Error>(())
    /// ```
    pub fn roots(&self) -> Result<Vec<Complex64>> {
        let r = self.roots_with(true)?;
        check_backward_error(self, &r)?;
        Ok(r)
    }

    /// [`Polynomial::roots`], with the Newton polishing of every root optional (callers that
    /// keep only the real roots polish those themselves).
    pub(crate) fn roots_with(&self, polish_all: bool) -> Result<Vec<Complex64>> {
        if self.is_zero() {
            return Err(Error::ZeroPolynomial {
                what: "polynomial whose roots were asked for",
            });
        }
        let k = self.zero_root_multiplicity();
        let c = &self.coeffs[..self.coeffs.len() - k];
        let lead = c[0];
        let monic: Vec<f64> = c.iter().map(|v| v / lead).collect();
        if monic.iter().any(|v| !v.is_finite()) {
            return Err(Error::Overflow {
                what: "polynomial coefficients over the leading one (for its roots)",
            });
        }
        let n = monic.len() - 1;
        let mut roots = vec![Complex64::new(0.0, 0.0); k];
        match n {
            0 => {}
            1 => roots.push(Complex64::new(-monic[1], 0.0)),
            2 => roots.extend_from_slice(&quadratic_roots(monic[1], monic[2])),
            _ => {
                let mut r = companion_eigenvalues(&monic)?;
                if polish_all {
                    let p = Polynomial::from_vec_unchecked(monic);
                    polish(&p, &mut r);
                }
                roots.extend(r);
            }
        }
        Ok(roots)
    }
}

/// Largest relative backward error η(z) = |p(z)| / Σ|aₖ|·|z|ᵏ accepted for a root returned
/// by [`Polynomial::roots`]: 1e-8, about 10⁸ ulps (a backward-stable root finder gives a few
/// ulps times the degree; a value above this means the computed number is not a root of any
/// polynomial within 1e-8 relative of the given one).
pub const MAX_ROOT_BACKWARD_ERROR: f64 = 1e-8;

/// The relative backward error of `z` as a root of `p` (Higham §5.1), evaluated on the
/// reversed polynomial at 1/z for |z| > 1 so that neither sum overflows.
pub(crate) fn backward_error(p: &Polynomial, z: Complex64) -> f64 {
    let c = p.coeffs();
    let big = c.iter().map(|v| v.abs()).fold(0.0, f64::max);
    if big == 0.0 {
        return 0.0;
    }
    let r = z.norm();
    if !r.is_finite() {
        return f64::INFINITY;
    }
    let (w, coeffs): (Complex64, Box<dyn Iterator<Item = &f64>>) = if r > 1.0 {
        // 1/z as conj(z)/|z|/|z|: z.inv() forms |z|², which overflows for |z| > 1e154
        ((z.conj() / r) / r, Box::new(c.iter().rev()))
    } else {
        (z, Box::new(c.iter()))
    };
    let wr = w.norm();
    let mut value = Complex64::new(0.0, 0.0);
    let mut size = 0.0;
    for &a in coeffs {
        let a = a / big;
        value = value * w + a;
        size = size * wr + a.abs();
    }
    if size == 0.0 {
        return if value.norm() == 0.0 {
            0.0
        } else {
            f64::INFINITY
        };
    }
    let eta = value.norm() / size;
    if eta.is_nan() {
        f64::INFINITY
    } else {
        eta
    }
}

/// [`Error::LostAccuracy`] unless every root passes [`MAX_ROOT_BACKWARD_ERROR`].
pub(crate) fn check_backward_error(p: &Polynomial, roots: &[Complex64]) -> Result<()> {
    let worst = roots
        .iter()
        .map(|&z| backward_error(p, z))
        .fold(0.0, f64::max);
    if worst <= MAX_ROOT_BACKWARD_ERROR {
        Ok(())
    } else {
        Err(Error::LostAccuracy {
            what: "polynomial roots (companion-matrix eigenvalues)",
            estimate: worst,
        })
    }
}

/// Roots of s² + b·s + c without cancellation.
fn quadratic_roots(b: f64, c: f64) -> [Complex64; 2] {
    if b.abs() > 1e150 || c.abs() > 1e300 {
        // b² or 4c overflows: work with b/2 and the discriminant scaled by (b/2)²
        let h = 0.5 * b;
        let ratio = c / h / h;
        if ratio <= 1.0 {
            // real roots: q = −h·(1 + √(1 − c/h²)), roots q and c/q
            let q = -h * (1.0 + (1.0 - ratio).sqrt());
            return [Complex64::new(q, 0.0), Complex64::new(c / q, 0.0)];
        }
        let im = h.abs() * (ratio - 1.0).sqrt();
        return [Complex64::new(-h, im), Complex64::new(-h, -im)];
    }
    let disc = b * b - 4.0 * c;
    if disc >= 0.0 {
        let q = -0.5 * (b + b.signum() * disc.sqrt());
        if q == 0.0 {
            return [Complex64::new(0.0, 0.0); 2];
        }
        let r1 = q;
        let r2 = c / q;
        [Complex64::new(r1, 0.0), Complex64::new(r2, 0.0)]
    } else {
        let re = -0.5 * b;
        let im = 0.5 * (-disc).sqrt();
        [Complex64::new(re, im), Complex64::new(re, -im)]
    }
}

/// Newton polishing that keeps conjugate pairs exact and only accepts improving steps.
fn polish(p: &Polynomial, roots: &mut [Complex64]) {
    let Ok(dp) = p.try_derivative() else {
        return; // a derivative beyond f64: keep the unpolished roots
    };
    let mut i = 0;
    while i < roots.len() {
        let z = roots[i];
        if z.im == 0.0 {
            roots[i] = Complex64::new(newton_real(p, &dp, z.re), 0.0);
            i += 1;
        } else if i + 1 < roots.len() && roots[i + 1] == z.conj() {
            let w = newton_complex(p, &dp, z);
            roots[i] = w;
            roots[i + 1] = w.conj();
            i += 2;
        } else {
            roots[i] = newton_complex(p, &dp, z);
            i += 1;
        }
    }
}

fn newton_real(p: &Polynomial, dp: &Polynomial, mut x: f64) -> f64 {
    let mut fx = p.eval(x).abs();
    for _ in 0..4 {
        let d = dp.eval(x);
        if d == 0.0 || fx == 0.0 {
            break;
        }
        let xn = x - p.eval(x) / d;
        let fxn = p.eval(xn).abs();
        if fxn.partial_cmp(&fx) != Some(core::cmp::Ordering::Less) {
            break;
        }
        x = xn;
        fx = fxn;
    }
    x
}

fn newton_complex(p: &Polynomial, dp: &Polynomial, mut z: Complex64) -> Complex64 {
    let mut fz = p.eval_complex(z).norm();
    for _ in 0..4 {
        let d = dp.eval_complex(z);
        if d.norm() == 0.0 || fz == 0.0 {
            break;
        }
        let zn = z - p.eval_complex(z) / d;
        let fzn = p.eval_complex(zn).norm();
        if fzn.partial_cmp(&fz) != Some(core::cmp::Ordering::Less) {
            break;
        }
        z = zn;
        fz = fzn;
    }
    z
}

/// Roots, retrying on a shifted variable when the eigenvalue iteration stalls.
///
/// Companion matrices of polynomials like s⁴ + 1 are orthogonal up to scaling, a classic case
/// where unshifted-exceptional Francis QR does not converge; p(t + c) with a small real shift c
/// breaks the symmetry. The shifted roots are moved back and polished by Newton on p.
pub(crate) fn robust_roots(p: &Polynomial) -> Result<Vec<Complex64>> {
    robust_roots_with(p, true)
}

fn robust_roots_with(p: &Polynomial, polish_all: bool) -> Result<Vec<Complex64>> {
    match p.roots_with(polish_all) {
        Ok(r) => Ok(r),
        Err(crate::Error::NotConverged { .. }) => {
            let scale = p.coeffs().iter().map(|c| c.abs()).fold(0.0, f64::max) / p.leading().abs();
            let c = 0.1037 * scale.powf(1.0 / p.degree().max(1) as f64).max(1e-3);
            let q = shift(p, c);
            let dp = p.try_derivative()?;
            Ok(q.roots()?
                .into_iter()
                .map(|t| {
                    let mut z = t + c;
                    for _ in 0..3 {
                        let d = dp.eval_complex(z);
                        if d.norm() == 0.0 {
                            break;
                        }
                        let nz = z - p.eval_complex(z) / d;
                        if p.eval_complex(nz).norm() >= p.eval_complex(z).norm() {
                            break;
                        }
                        z = nz;
                    }
                    z
                })
                .collect())
        }
        Err(e) => Err(e),
    }
}

/// p(t + c) by repeated synthetic division (Taylor shift).
pub(crate) fn shift(p: &Polynomial, c: f64) -> Polynomial {
    let mut a = p.coeffs().to_vec();
    let n = a.len();
    for i in 0..n {
        for j in 1..(n - i) {
            a[j] += c * a[j - 1];
        }
    }
    Polynomial::new(&a).unwrap_or_else(|_| Polynomial::zero())
}

/// Real roots of a univariate polynomial (|Im| ≤ 1e-7 relative), polished by Newton steps.
pub(crate) fn real_roots(p: &Polynomial) -> Result<Vec<f64>> {
    real_roots_within(p, 1e-7)
}

/// The real parts of the roots within `tol` (relative, |Im| ≤ tol·max(|z|, 1)) of the real
/// axis, polished by Newton steps on the real line where those lower |p|: for callers that
/// treat the roots as proposals and check them on a better-conditioned function (a real
/// root of an ill-conditioned polynomial can come out of the eigenvalue iteration as a
/// complex pair well beyond 1e-7).
pub(crate) fn real_roots_within(p: &Polynomial, tol: f64) -> Result<Vec<f64>> {
    if p.degree() == 0 {
        return Ok(Vec::new());
    }
    let dp = p.try_derivative()?;
    let mut out = Vec::new();
    for z in robust_roots_with(p, false)? {
        if z.im.abs() > tol * z.norm().max(1.0) {
            continue;
        }
        let mut x = z.re;
        for _ in 0..3 {
            let d = dp.eval(x);
            if d == 0.0 {
                break;
            }
            let nx = x - p.eval(x) / d;
            if !nx.is_finite() || p.eval(nx).abs() >= p.eval(x).abs() {
                break;
            }
            x = nx;
        }
        out.push(x);
    }
    Ok(out)
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::linalg::sort_complex;

    #[test]
    fn quadratic_no_cancellation() {
        // roots 1e8 and 1e-8: the naive formula loses the small one entirely
        let p = Polynomial::from_real_roots(&[1e8, 1e-8]).unwrap();
        let mut r = p.roots().unwrap();
        sort_complex(&mut r);
        assert!((r[0].re - 1e-8).abs() < 1e-22);
        assert!((r[1].re - 1e8).abs() < 1e-6);
    }

    #[test]
    fn zero_roots_split_off() {
        let p = Polynomial::new(&[1.0, 3.0303, 0.0]).unwrap();
        let mut r = p.roots().unwrap();
        sort_complex(&mut r);
        assert_eq!(r[1], Complex64::new(0.0, 0.0));
        assert!((r[0].re + 3.0303).abs() < 1e-15);
    }

    #[test]
    fn repeated_root_to_documented_accuracy() {
        let p = Polynomial::from_real_roots(&[-1.0, -1.0, -1.0, -2.0, -3.0]).unwrap();
        let r = p.roots().unwrap();
        let near: Vec<_> = r.iter().filter(|z| (z.re + 1.0).abs() < 0.1).collect();
        assert_eq!(near.len(), 3);
        // triple root: eps^(1/3) ≈ 6e-6, with a constant factor
        assert!(near
            .iter()
            .all(|z| (*z - Complex64::new(-1.0, 0.0)).norm() < 1e-4));
    }

    #[test]
    fn wilkinson_like_clustered_roots() {
        let roots: Vec<f64> = (1..=10).map(|k| -(k as f64)).collect();
        let p = Polynomial::from_real_roots(&roots).unwrap();
        let mut r = p.roots().unwrap();
        sort_complex(&mut r);
        for (k, z) in r.iter().enumerate() {
            assert!((z.re + (10 - k) as f64).abs() < 1e-7, "{z}");
            assert!(z.im.abs() < 1e-7);
        }
    }

    #[test]
    fn symmetric_companion_converges() {
        // s⁴ + 1 and s⁸ + 1 stall a Francis iteration without exceptional shifts
        for n in [4usize, 8] {
            let mut c = vec![0.0; n + 1];
            c[0] = 1.0;
            c[n] = 1.0;
            let r = Polynomial::new(&c).unwrap().roots().unwrap();
            assert_eq!(r.len(), n);
            assert!(r.iter().all(|z| (z.norm() - 1.0).abs() < 1e-13));
        }
    }

    #[test]
    fn conjugate_pairs_are_exact() {
        let p = Polynomial::new(&[1.0, 0.4, 2.0, 0.3, 1.0]).unwrap();
        let r = p.roots().unwrap();
        for z in &r {
            assert!(r.contains(&z.conj()));
            assert!(p.eval_complex(*z).norm() < 1e-13);
        }
    }
}
