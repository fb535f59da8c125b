//! Real polynomials in one variable, with coefficients in **descending** powers.
//!
//! The convention is MATLAB's and numpy's: `[1.0, 3.03, 0.0]` is s² + 3.03 s. Leading zeros are
//! trimmed on construction, so [`Polynomial::degree`] and [`Polynomial::leading`] always refer to
//! a non-zero coefficient (except for the zero polynomial, which is stored as `[0.0]` and has
//! degree 0).
//!
//! ```
//! use kendali::Polynomial;
//! let p = Polynomial::new(&[0.0, 1.0, 3.0, 2.0])?; // leading zero trimmed
//! assert_eq!(p.coeffs(), &[1.0, 3.0, 2.0]);
//! assert_eq!(p.eval(1.0), 6.0);
//! let mut r = p.roots()?;
//! r.sort_by(|a, b| a.re.total_cmp(&b.re));
//! assert!((r[0].re + 2.0).abs() < 1e-12 && (r[1].re + 1.0).abs() < 1e-12);
//! assert_eq!(p.to_string(), "s^2 + 3 s + 2");
//! # Ok::<(), kendali::Error>(())
//! ```

mod bilinear;
pub(crate) mod display;
mod jw;
mod ops;
mod roots;

pub(crate) use bilinear::bilinear_image;
pub(crate) use jw::{jw_abs2, jw_parts, JwSplit};
pub use roots::MAX_ROOT_BACKWARD_ERROR;
pub(crate) use roots::{real_roots, real_roots_within, robust_roots};

pub use display::PolynomialDisplay;
pub use ops::MAX_POLYNOMIAL_DEGREE;

use num_complex::Complex64;

use crate::error::check_finite;
use crate::{Error, Result};

/// A real polynomial, coefficients in descending powers.
///
/// See the [module documentation](self) for the convention. Invariants: at least one
/// coefficient, all finite, the first non-zero unless the polynomial is zero.
#[derive(Clone, Debug, PartialEq)]
pub struct Polynomial {
    coeffs: Vec<f64>,
}

/// # Construction
impl Polynomial {
    /// A polynomial from coefficients in descending powers; leading zeros are trimmed.
    ///
    /// # Errors
    /// [`Error::EmptyInput`] for an empty slice, [`Error::NonFinite`] for NaN or ±∞.
    ///
    /// # Examples
    /// ```
    /// use kendali::Polynomial;
    /// assert_eq!(Polynomial::new(&[0.0, 2.0, 1.0])?.degree(), 1);
    /// assert!(Polynomial::new(&[]).is_err());
    /// # Ok::<(), kendali::Error>(())
    /// ```
    pub fn new(coeffs: &[f64]) -> Result<Self> {
        if coeffs.is_empty() {
            return Err(Error::EmptyInput {
                what: "polynomial coefficients",
            });
        }
        check_finite("polynomial coefficients", coeffs)?;
        Ok(Self::from_vec_unchecked(coeffs.to_vec()))
    }

    /// Builds from an owned vector that is known to be finite; trims leading zeros.
    pub(crate) fn from_vec_unchecked(mut coeffs: Vec<f64>) -> Self {
        let first = coeffs.iter().position(|&c| c != 0.0);
        match first {
            Some(0) => {}
            Some(k) => {
                coeffs.drain(..k);
            }
            None => {
                coeffs.clear();
                coeffs.push(0.0);
            }
        }
        if coeffs.is_empty() {
            coeffs.push(0.0);
        }
        Self { coeffs }
    }

    /// The zero polynomial.
    ///
    /// ```
    /// assert!(kendali::Polynomial::zero().is_zero());
    /// ```
    #[must_use]
    pub fn zero() -> Self {
        Self { coeffs: vec![0.0] }
    }

    /// The constant polynomial `c`.
    ///
    /// # Panics
    /// If `c` is not finite (a programmer error: constants are not user data).
    ///
    /// ```
    /// assert_eq!(kendali::Polynomial::constant(2.5).eval(7.0), 2.5);
    /// ```
    #[must_use]
    #[track_caller]
    pub fn constant(c: f64) -> Self {
        assert!(
            c.is_finite(),
            "Polynomial::constant needs a finite value, got {c}"
        );
        Self { coeffs: vec![c] }
    }

    /// The polynomial `s` (or `z`): coefficients `[1, 0]`.
    ///
    /// ```
    /// assert_eq!(kendali::Polynomial::s().coeffs(), &[1.0, 0.0]);
    /// ```
    #[must_use]
    pub fn s() -> Self {
        Self {
            coeffs: vec![1.0, 0.0],
        }
    }

    /// The monic polynomial with the given roots, ∏(s − rᵢ).
    ///
    /// Complex roots must come in conjugate pairs for the result to be real; the imaginary parts
    /// of the expanded coefficients are then rounding noise and are discarded.
    ///
    /// # Errors
    /// [`Error::NonFinite`] for a non-finite root; [`Error::InvalidParameter`] when the
    /// roots are not closed under conjugation (an imaginary coefficient part larger than
    /// 1e-8 relative to the coefficient size); [`Error::Overflow`] when a coefficient of
    /// the product exceeds f64 (e.g. 200 roots at −100).
    ///
    /// # Examples
    /// ```
    /// use kendali::Polynomial;
    /// use num_complex::Complex64 as C;
    /// let p = Polynomial::from_roots(&[C::new(-1.0, 2.0), C::new(-1.0, -2.0)])?;
    /// assert_eq!(p.coeffs(), &[1.0, 2.0, 5.0]);
    /// # Ok::<(), kendali::Error>(())
    /// ```
    pub fn from_roots(roots: &[Complex64]) -> Result<Self> {
        if let Some(index) = roots
            .iter()
            .position(|r| !(r.re.is_finite() && r.im.is_finite()))
        {
            return Err(Error::NonFinite {
                what: "roots",
                index,
            });
        }
        let c = complex_poly_from_roots(roots);
        if c.iter().any(|z| !(z.re.is_finite() && z.im.is_finite())) {
            return Err(Error::Overflow {
                what: "polynomial expanded from its roots",
            });
        }
        let scale = c.iter().map(|z| z.norm()).fold(1.0, f64::max);
        let worst = c.iter().map(|z| z.im.abs()).fold(0.0, f64::max);
        if worst > 1e-8 * scale {
            return Err(Error::InvalidParameter {
                name: "roots",
                value: worst,
                reason: "complex roots must come in conjugate pairs for a real polynomial",
            });
        }
        Ok(Self::from_vec_unchecked(c.iter().map(|z| z.re).collect()))
    }

    /// The monic polynomial with the given real roots.
    ///
    /// # Errors
    /// [`Error::NonFinite`] for a non-finite root; [`Error::Overflow`] when a coefficient of
    /// the product exceeds f64.
    ///
    /// ```
    /// let p = kendali::Polynomial::from_real_roots(&[-1.0, -2.0])?;
    /// assert_eq!(p.coeffs(), &[1.0, 3.0, 2.0]);
    /// # Ok::<(), kendali::Error>(())
    /// ```
    pub fn from_real_roots(roots: &[f64]) -> Result<Self> {
        check_finite("roots", roots)?;
        let mut c = vec![1.0];
        for &r in roots {
            c.push(0.0);
            for k in (1..c.len()).rev() {
                c[k] -= r * c[k - 1];
            }
        }
        ops::checked("polynomial expanded from its roots", c)
    }
}

/// # Inspection
impl Polynomial {
    /// The coefficients in descending powers (never empty).
    #[must_use]
    pub fn coeffs(&self) -> &[f64] {
        &self.coeffs
    }

    /// Consumes the polynomial, returning its coefficients in descending powers.
    #[must_use]
    pub fn into_coeffs(self) -> Vec<f64> {
        self.coeffs
    }

    /// The degree; 0 for constants, including the zero polynomial.
    ///
    /// ```
    /// assert_eq!(kendali::Polynomial::new(&[1.0, 0.0, 0.0])?.degree(), 2);
    /// # Ok::<(), kendali::Error>(())
    /// ```
    #[must_use]
    pub fn degree(&self) -> usize {
        self.coeffs.len() - 1
    }

    /// The coefficient of the highest power (0 only for the zero polynomial).
    #[must_use]
    pub fn leading(&self) -> f64 {
        self.coeffs[0]
    }

    /// True for the zero polynomial.
    #[must_use]
    pub fn is_zero(&self) -> bool {
        self.coeffs.len() == 1 && self.coeffs[0] == 0.0
    }

    /// The coefficient of sᵏ (0 beyond the degree).
    ///
    /// ```
    /// let p = kendali::Polynomial::new(&[1.0, 3.0, 2.0])?;
    /// assert_eq!((p.coeff(0), p.coeff(2), p.coeff(5)), (2.0, 1.0, 0.0));
    /// # Ok::<(), kendali::Error>(())
    /// ```
    #[must_use]
    pub fn coeff(&self, k: usize) -> f64 {
        let n = self.coeffs.len();
        if k < n {
            self.coeffs[n - 1 - k]
        } else {
            0.0
        }
    }
}

/// # Evaluation and calculus
impl Polynomial {
    /// Value at a real point (Horner's scheme).
    #[must_use]
    pub fn eval(&self, x: f64) -> f64 {
        self.coeffs.iter().fold(0.0, |acc, &c| acc * x + c)
    }

    /// Value at a complex point (Horner's scheme).
    ///
    /// ```
    /// use num_complex::Complex64 as C;
    /// let p = kendali::Polynomial::new(&[1.0, 0.0, 1.0])?; // s² + 1
    /// assert_eq!(p.eval_complex(C::new(0.0, 1.0)), C::new(0.0, 0.0));
    /// # Ok::<(), kendali::Error>(())
    /// ```
    #[must_use]
    pub fn eval_complex(&self, z: Complex64) -> Complex64 {
        self.coeffs
            .iter()
            .fold(Complex64::new(0.0, 0.0), |acc, &c| acc * z + c)
    }

    /// Value at `jω` on the imaginary axis: Horner's scheme with the product by `jω` written
    /// out (`(a + jb)·jω = −bω + jaω`), the same operations as
    /// [`eval_complex`](Self::eval_complex) at `0 + jω` without the products by zero.
    #[must_use]
    pub(crate) fn eval_jw(&self, w: f64) -> Complex64 {
        let (mut re, mut im) = (0.0f64, 0.0f64);
        for &c in &self.coeffs {
            let r = -im * w + c;
            im = re * w;
            re = r;
        }
        Complex64::new(re, im)
    }

    /// The derivative d/ds.
    ///
    /// ```
    /// let p = kendali::Polynomial::new(&[1.0, 3.0, 2.0])?;
    /// assert_eq!(p.derivative().coeffs(), &[2.0, 3.0]);
    /// # Ok::<(), kendali::Error>(())
    /// ```
    ///
    /// # Panics
    /// If a coefficient times its power overflows f64 (coefficients near 1.8e308 over the
    /// degree); [`Polynomial::try_derivative`] returns an error instead.
    #[must_use]
    #[track_caller]
    pub fn derivative(&self) -> Self {
        match self.try_derivative() {
            Ok(d) => d,
            Err(e) => panic!("{e}"),
        }
    }

    /// The derivative dp/ds, checked: [`Error::Overflow`] when a coefficient times its power
    /// exceeds f64 (the checked form of [`Polynomial::derivative`]).
    ///
    /// # Errors
    /// [`Error::Overflow`] as above.
    ///
    /// ```
    /// let p = kendali::Polynomial::new(&[1.0, 3.0, 2.0])?;
    /// assert_eq!(p.try_derivative()?.coeffs(), &[2.0, 3.0]);
    /// assert!(kendali::Polynomial::new(&[1e308, 0.0, 0.0])?.try_derivative().is_err());
    /// # Ok::<(), kendali::Error>(())
    /// ```
    pub fn try_derivative(&self) -> Result<Self> {
        let n = self.degree();
        if n == 0 {
            return Ok(Self::zero());
        }
        let c: Vec<f64> = self.coeffs[..n]
            .iter()
            .enumerate()
            .map(|(i, &c)| c * (n - i) as f64)
            .collect();
        ops::checked("derivative", c)
    }

    /// Division with remainder: `self = q·divisor + r` with deg r < deg divisor.
    ///
    /// # Errors
    /// [`Error::ZeroPolynomial`] when the divisor is zero; [`Error::Overflow`] when a
    /// coefficient of the quotient or remainder exceeds f64 (a tiny leading divisor
    /// coefficient).
    ///
    /// ```
    /// use kendali::Polynomial;
    /// let (q, r) = Polynomial::new(&[1.0, 3.0, 3.0])?.div_rem(&Polynomial::new(&[1.0, 1.0])?)?;
    /// assert_eq!((q.coeffs(), r.coeffs()), (&[1.0, 2.0][..], &[1.0][..]));
    /// # Ok::<(), kendali::Error>(())
    /// ```
    pub fn div_rem(&self, divisor: &Polynomial) -> Result<(Polynomial, Polynomial)> {
        if divisor.is_zero() {
            return Err(Error::ZeroPolynomial { what: "divisor" });
        }
        let n = self.degree();
        let m = divisor.degree();
        if n < m || self.is_zero() {
            return Ok((Self::zero(), self.clone()));
        }
        let mut r = self.coeffs.clone();
        let mut q = vec![0.0; n - m + 1];
        let lead = divisor.leading();
        for i in 0..=(n - m) {
            let f = r[i] / lead;
            q[i] = f;
            for (j, &d) in divisor.coeffs.iter().enumerate() {
                r[i + j] -= f * d;
            }
            r[i] = 0.0;
        }
        let rem = r[(n - m + 1)..].to_vec();
        Ok((
            ops::checked("quotient of a polynomial division", q)?,
            ops::checked("remainder of a polynomial division", rem)?,
        ))
    }

    /// The polynomial divided by its leading coefficient.
    ///
    /// # Errors
    /// [`Error::ZeroPolynomial`] for the zero polynomial; [`Error::NonFinite`] when a
    /// coefficient divided by a tiny leading one overflows f64 (e.g. 5e-324·s + 1).
    ///
    /// ```
    /// let p = kendali::Polynomial::new(&[2.0, 4.0])?;
    /// assert_eq!(p.monic()?.coeffs(), &[1.0, 2.0]);
    /// assert!(kendali::Polynomial::new(&[5e-324, 1.0])?.monic().is_err());
    /// # Ok::<(), kendali::Error>(())
    /// ```
    pub fn monic(&self) -> Result<Self> {
        if self.is_zero() {
            return Err(Error::ZeroPolynomial { what: "polynomial" });
        }
        // divide (not multiply by 1/lead, which overflows for a subnormal lead)
        let m = self.div_scalar(self.leading());
        check_finite(
            "monic polynomial (coefficients over a tiny leading one)",
            m.coeffs(),
        )?;
        Ok(m)
    }

    /// Every coefficient multiplied by `k`.
    ///
    /// # Panics
    /// If `k` is not finite, or a product overflows f64 ([`Polynomial::try_scale`] returns
    /// an error instead).
    #[must_use]
    #[track_caller]
    pub fn scale(&self, k: f64) -> Self {
        assert!(
            k.is_finite(),
            "Polynomial::scale needs a finite factor, got {k}"
        );
        match self.try_scale(k) {
            Ok(p) => p,
            Err(e) => panic!("{e}"),
        }
    }

    /// Every coefficient multiplied by `k`.
    ///
    /// # Errors
    /// [`Error::NonFinite`] for a non-finite `k`; [`Error::Overflow`] when a product exceeds
    /// f64.
    ///
    /// ```
    /// let p = kendali::Polynomial::new(&[1.0, 2.0])?;
    /// assert_eq!(p.try_scale(3.0)?.coeffs(), &[3.0, 6.0]);
    /// assert!(p.try_scale(1e308).is_err()); // 2e308 overflows
    /// # Ok::<(), kendali::Error>(())
    /// ```
    pub fn try_scale(&self, k: f64) -> Result<Self> {
        check_finite("scale factor", &[k])?;
        ops::checked(
            "scaled polynomial",
            self.coeffs.iter().map(|c| c * k).collect(),
        )
    }

    /// Every coefficient divided by `d` (no finiteness check: for normalisation by a
    /// coefficient the caller has checked is non-zero).
    pub(crate) fn div_scalar(&self, d: f64) -> Self {
        Self::from_vec_unchecked(self.coeffs.iter().map(|c| c / d).collect())
    }

    /// p(a·s) — substitutes a·s for s (frequency scaling).
    ///
    /// # Panics
    /// If `a` is not finite, or a coefficient overflows f64
    /// ([`Polynomial::try_scale_variable`] returns an error instead).
    #[must_use]
    #[track_caller]
    pub fn scale_variable(&self, a: f64) -> Self {
        assert!(
            a.is_finite(),
            "Polynomial::scale_variable needs a finite factor, got {a}"
        );
        match self.try_scale_variable(a) {
            Ok(p) => p,
            Err(e) => panic!("{e}"),
        }
    }

    /// p(a·s) — substitutes a·s for s (frequency scaling).
    ///
    /// # Errors
    /// [`Error::NonFinite`] for a non-finite `a`; [`Error::Overflow`] when a coefficient
    /// cₖ·aᵏ exceeds f64.
    ///
    /// ```
    /// let p = kendali::Polynomial::new(&[1.0, 2.0, 3.0])?;
    /// assert_eq!(p.try_scale_variable(2.0)?.coeffs(), &[4.0, 4.0, 3.0]);
    /// assert!(p.try_scale_variable(1e200).is_err());
    /// # Ok::<(), kendali::Error>(())
    /// ```
    pub fn try_scale_variable(&self, a: f64) -> Result<Self> {
        check_finite("variable scale factor", &[a])?;
        let n = self.degree();
        // aᵏ built by repeated multiplication from the constant term up; a zero coefficient
        // stays zero even where aᵏ overflows (0·∞ would be NaN)
        let mut c = self.coeffs.clone();
        let mut power = 1.0;
        for i in (0..=n).rev() {
            if c[i] != 0.0 {
                c[i] *= power;
            }
            power *= a;
        }
        ops::checked("polynomial with a scaled variable", c)
    }

    /// The number of exact zero coefficients at the low end: the multiplicity of the root s = 0.
    #[must_use]
    pub fn zero_root_multiplicity(&self) -> usize {
        if self.is_zero() {
            return 0;
        }
        self.coeffs.iter().rev().take_while(|&&c| c == 0.0).count()
    }
}

/// Expands ∏(s − rᵢ) with complex arithmetic, descending coefficients.
pub(crate) fn complex_poly_from_roots(roots: &[Complex64]) -> Vec<Complex64> {
    let mut c = vec![Complex64::new(1.0, 0.0)];
    for &r in roots {
        c.push(Complex64::new(0.0, 0.0));
        for k in (1..c.len()).rev() {
            let prev = c[k - 1];
            c[k] -= r * prev;
        }
    }
    c
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn trims_and_reports_degree() {
        let p = Polynomial::new(&[0.0, 0.0, 3.0, 0.0]).unwrap();
        assert_eq!(p.coeffs(), &[3.0, 0.0]);
        assert_eq!(p.degree(), 1);
        assert_eq!(p.zero_root_multiplicity(), 1);
        let z = Polynomial::new(&[0.0, 0.0]).unwrap();
        assert!(z.is_zero());
        assert_eq!(z.degree(), 0);
    }

    #[test]
    fn rejects_bad_input() {
        assert_eq!(
            Polynomial::new(&[]),
            Err(Error::EmptyInput {
                what: "polynomial coefficients"
            })
        );
        assert_eq!(
            Polynomial::new(&[1.0, f64::INFINITY]),
            Err(Error::NonFinite {
                what: "polynomial coefficients",
                index: 1
            })
        );
        let r = Polynomial::from_roots(&[Complex64::new(0.0, 1.0)]);
        assert!(matches!(r, Err(Error::InvalidParameter { .. })));
        assert!(Polynomial::zero().monic().is_err());
        assert!(Polynomial::s().div_rem(&Polynomial::zero()).is_err());
    }

    #[test]
    fn division_reconstructs() {
        let a = Polynomial::new(&[2.0, -3.0, 0.5, 7.0, 1.0]).unwrap();
        let b = Polynomial::new(&[1.5, 0.25, -1.0]).unwrap();
        let (q, r) = a.div_rem(&b).unwrap();
        assert!(r.degree() < b.degree());
        let back = &(&q * &b) + &r;
        for (x, y) in back.coeffs().iter().zip(a.coeffs()) {
            assert!((x - y).abs() < 1e-12);
        }
    }

    #[test]
    fn scale_variable_matches_substitution() {
        let p = Polynomial::new(&[1.0, 2.0, 3.0]).unwrap();
        let q = p.scale_variable(2.0);
        assert_eq!(q.eval(1.5), p.eval(3.0));
    }
}
