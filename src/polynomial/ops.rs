//! Arithmetic: `+`, `−`, `×` between polynomials and with `f64` scalars.
//!
//! Operators are implemented for both owned values and references, so `&p + &q` does not
//! consume its operands. Scalar operands must be finite (they are programmer-supplied); a
//! non-finite scalar panics.
//!
//! A [`Polynomial`] holds finite coefficients only, so a result whose true coefficients
//! exceed f64 (about 1.8e308: e.g. a product of two polynomials with coefficients near
//! 1e200) cannot be represented. The fallible forms ([`Polynomial::try_add`],
//! [`Polynomial::try_sub`], [`Polynomial::try_mul`], [`Polynomial::try_pow`]) return
//! [`Error::Overflow`] for it; the operators panic with that message instead, as integer
//! arithmetic does in Rust. Use the `try_` forms on data you do not control.

use core::ops::{Add, Mul, Neg, Sub};

use super::Polynomial;
use crate::{Error, Result};

/// Largest degree a polynomial built by [`Polynomial::try_pow`] may have (checked before
/// allocating): 2²⁰, far beyond any degree whose coefficients are meaningful in f64.
pub const MAX_POLYNOMIAL_DEGREE: usize = 1 << 20;

/// A polynomial from computed coefficients, or [`Error::Overflow`] if one is not finite.
pub(crate) fn checked(what: &'static str, c: Vec<f64>) -> Result<Polynomial> {
    if c.iter().all(|v| v.is_finite()) {
        Ok(Polynomial::from_vec_unchecked(c))
    } else {
        Err(Error::Overflow { what })
    }
}

fn add_coeffs(a: &[f64], b: &[f64], sign: f64) -> Vec<f64> {
    let n = a.len().max(b.len());
    let mut c = vec![0.0; n];
    for (k, &v) in a.iter().enumerate() {
        c[n - a.len() + k] += v;
    }
    for (k, &v) in b.iter().enumerate() {
        c[n - b.len() + k] += sign * v;
    }
    c
}

fn mul_coeffs(a: &[f64], b: &[f64]) -> Vec<f64> {
    let mut c = vec![0.0; a.len() + b.len() - 1];
    for (i, &x) in a.iter().enumerate() {
        for (j, &y) in b.iter().enumerate() {
            c[i + j] += x * y;
        }
    }
    c
}

macro_rules! poly_binop {
    ($trait:ident, $method:ident, $try:ident) => {
        impl $trait<&Polynomial> for &Polynomial {
            type Output = Polynomial;
            /// # Panics
            /// If a coefficient of the result overflows f64; the `try_` method returns
            /// [`Error::Overflow`] instead.
            #[track_caller]
            fn $method(self, rhs: &Polynomial) -> Polynomial {
                match self.$try(rhs) {
                    Ok(p) => p,
                    Err(e) => panic!("{e}"),
                }
            }
        }
        impl $trait<Polynomial> for Polynomial {
            type Output = Polynomial;
            #[track_caller]
            fn $method(self, rhs: Polynomial) -> Polynomial {
                (&self).$method(&rhs)
            }
        }
        impl $trait<&Polynomial> for Polynomial {
            type Output = Polynomial;
            #[track_caller]
            fn $method(self, rhs: &Polynomial) -> Polynomial {
                (&self).$method(rhs)
            }
        }
        impl $trait<Polynomial> for &Polynomial {
            type Output = Polynomial;
            #[track_caller]
            fn $method(self, rhs: Polynomial) -> Polynomial {
                self.$method(&rhs)
            }
        }
        impl $trait<f64> for &Polynomial {
            type Output = Polynomial;
            #[track_caller]
            fn $method(self, rhs: f64) -> Polynomial {
                self.$method(&Polynomial::constant(rhs))
            }
        }
        impl $trait<f64> for Polynomial {
            type Output = Polynomial;
            #[track_caller]
            fn $method(self, rhs: f64) -> Polynomial {
                (&self).$method(&Polynomial::constant(rhs))
            }
        }
    };
}

poly_binop!(Add, add, try_add);
poly_binop!(Sub, sub, try_sub);
poly_binop!(Mul, mul, try_mul);

impl Neg for &Polynomial {
    type Output = Polynomial;
    fn neg(self) -> Polynomial {
        Polynomial::from_vec_unchecked(self.coeffs.iter().map(|c| -c).collect())
    }
}

impl Neg for Polynomial {
    type Output = Polynomial;
    fn neg(self) -> Polynomial {
        -&self
    }
}

/// # Fallible arithmetic
impl Polynomial {
    /// `self + other`.
    ///
    /// # Errors
    /// [`Error::Overflow`] if a coefficient of the sum exceeds f64 (both near ±1.8e308).
    ///
    /// ```
    /// use kendali::Polynomial;
    /// let p = Polynomial::new(&[1.0, 2.0])?.try_add(&Polynomial::new(&[3.0])?)?;
    /// assert_eq!(p.coeffs(), &[1.0, 5.0]);
    /// let big = Polynomial::new(&[1.5e308])?;
    /// assert!(big.try_add(&big).is_err());
    /// # Ok::<(), kendali::Error>(())
    /// ```
    pub fn try_add(&self, other: &Polynomial) -> Result<Polynomial> {
        checked(
            "polynomial sum",
            add_coeffs(&self.coeffs, &other.coeffs, 1.0),
        )
    }

    /// `self − other`.
    ///
    /// # Errors
    /// As [`Polynomial::try_add`].
    ///
    /// ```
    /// use kendali::Polynomial;
    /// let p = Polynomial::new(&[1.0, 2.0])?.try_sub(&Polynomial::new(&[1.0, 0.0])?)?;
    /// assert_eq!(p.coeffs(), &[2.0]);
    /// # Ok::<(), kendali::Error>(())
    /// ```
    pub fn try_sub(&self, other: &Polynomial) -> Result<Polynomial> {
        checked(
            "polynomial difference",
            add_coeffs(&self.coeffs, &other.coeffs, -1.0),
        )
    }

    /// `self × other`. Work is `(deg self + 1)·(deg other + 1)` multiply-adds, bounded by the
    /// sizes of the operands.
    ///
    /// # Errors
    /// [`Error::Overflow`] if a coefficient of the product exceeds f64.
    ///
    /// ```
    /// use kendali::Polynomial;
    /// let p = Polynomial::new(&[1.0, 1.0])?;
    /// assert_eq!(p.try_mul(&p)?.coeffs(), &[1.0, 2.0, 1.0]);
    /// let big = Polynomial::new(&[1e200, 1.0])?;
    /// assert!(matches!(big.try_mul(&big), Err(kendali::Error::Overflow { .. })));
    /// # Ok::<(), kendali::Error>(())
    /// ```
    pub fn try_mul(&self, other: &Polynomial) -> Result<Polynomial> {
        checked(
            "polynomial product",
            mul_coeffs(&self.coeffs, &other.coeffs),
        )
    }

    /// pⁿ by repeated multiplication (p⁰ = 1).
    ///
    /// # Errors
    /// [`Error::TooLarge`] if the degree `n·deg p` exceeds [`MAX_POLYNOMIAL_DEGREE`] (checked
    /// before any work), [`Error::Overflow`] if a coefficient exceeds f64 (e.g. (s + 1)¹⁰⁸⁰).
    ///
    /// ```
    /// use kendali::Polynomial;
    /// let p = Polynomial::new(&[1.0, 1.0])?;
    /// assert_eq!(p.try_pow(2)?.coeffs(), &[1.0, 2.0, 1.0]);
    /// assert!(p.try_pow(u32::MAX).is_err()); // degree 4e9: refused before allocating
    /// # Ok::<(), kendali::Error>(())
    /// ```
    pub fn try_pow(&self, n: u32) -> Result<Polynomial> {
        let degree = (n as usize).saturating_mul(self.degree());
        if degree > MAX_POLYNOMIAL_DEGREE {
            return Err(Error::TooLarge {
                what: "degree of the polynomial power",
                requested: degree,
                limit: MAX_POLYNOMIAL_DEGREE,
            });
        }
        if self.degree() == 0 {
            // a constant: one power (exact sign for a negative base), no loop over n
            return checked("polynomial power", vec![self.coeffs[0].powf(f64::from(n))]);
        }
        let mut acc = Polynomial::constant(1.0);
        for _ in 0..n {
            acc = acc.try_mul(self).map_err(|_| Error::Overflow {
                what: "polynomial power",
            })?;
        }
        Ok(acc)
    }

    /// pⁿ by repeated multiplication.
    ///
    /// # Panics
    /// Where [`Polynomial::try_pow`] returns an error (a degree above
    /// [`MAX_POLYNOMIAL_DEGREE`] or an overflowing coefficient).
    ///
    /// ```
    /// let p = kendali::Polynomial::new(&[1.0, 1.0])?.pow(2);
    /// assert_eq!(p.coeffs(), &[1.0, 2.0, 1.0]);
    /// # Ok::<(), kendali::Error>(())
    /// ```
    #[must_use]
    #[track_caller]
    pub fn pow(&self, n: u32) -> Polynomial {
        match self.try_pow(n) {
            Ok(p) => p,
            Err(e) => panic!("{e}"),
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn arithmetic() {
        let p = Polynomial::new(&[1.0, 2.0]).unwrap();
        let q = Polynomial::new(&[1.0, 0.0, -1.0]).unwrap();
        assert_eq!((&p + &q).coeffs(), &[1.0, 1.0, 1.0]);
        assert_eq!((&q - &p).coeffs(), &[1.0, -1.0, -3.0]);
        assert_eq!((&p * &q).coeffs(), &[1.0, 2.0, -1.0, -2.0]);
        assert_eq!((-&p).coeffs(), &[-1.0, -2.0]);
        assert_eq!((&p * 2.0).coeffs(), &[2.0, 4.0]);
        assert_eq!((&p + 1.0).coeffs(), &[1.0, 3.0]);
        // cancellation of the leading term trims the result
        assert_eq!((&q - &q).coeffs(), &[0.0]);
        assert_eq!((p.clone() - Polynomial::s()).coeffs(), &[2.0]);
    }

    #[test]
    fn overflow_is_an_error() {
        let big = Polynomial::new(&[1e200, 1.0]).unwrap();
        assert!(matches!(big.try_mul(&big), Err(Error::Overflow { .. })));
        assert!(matches!(big.try_pow(2), Err(Error::Overflow { .. })));
        let huge = Polynomial::new(&[1.7e308]).unwrap();
        assert!(huge.try_add(&huge).is_err());
        assert!(huge.try_sub(&-&huge).is_err());
        assert_eq!(
            Polynomial::constant(2.0).try_pow(3).unwrap().coeffs(),
            &[8.0]
        );
        assert_eq!(Polynomial::s().try_pow(0).unwrap().coeffs(), &[1.0]);
        assert!(matches!(
            Polynomial::s().try_pow(u32::MAX),
            Err(Error::TooLarge { .. })
        ));
    }
}
