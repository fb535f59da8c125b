//! Arithmetic between transfer functions and with `f64` scalars.
//!
//! `+ − × ÷` are implemented for owned values and references. The fallible forms
//! ([`TransferFunction::try_add`] etc.) return an error for mismatched sample times; the
//! operators panic on it instead (combining a continuous and a discrete model in an
//! expression is a programmer error). A static gain (order 0) combines with either domain.
//! A result whose coefficients overflow f64 is [`Error::Overflow`] from the `try_` forms
//! (and a panic with that message from the operators).

use core::ops::{Add, Div, Mul, Neg, Sub};

use super::TransferFunction;
use crate::{Error, Result};

fn combine_ts(a: &TransferFunction, b: &TransferFunction) -> Result<Option<f64>> {
    if a.ts == b.ts {
        return Ok(a.ts);
    }
    let a_static = a.den.degree() == 0 && a.num.degree() == 0;
    let b_static = b.den.degree() == 0 && b.num.degree() == 0;
    match (a_static, b_static) {
        (true, _) => Ok(b.ts),
        (_, true) => Ok(a.ts),
        _ => Err(Error::SampleTimeMismatch {
            left: a.ts,
            right: b.ts,
        }),
    }
}

impl TransferFunction {
    /// `self + other` (parallel connection).
    ///
    /// # Errors
    /// [`Error::SampleTimeMismatch`] unless both have the same sample time (or one is a static
    /// gain); [`Error::Overflow`] when a coefficient of the result exceeds f64.
    ///
    /// ```
    /// use kendali::TransferFunction as Tf;
    /// let g = Tf::new(&[1.0], &[1.0, 1.0])?.try_add(&Tf::new(&[1.0], &[1.0, 2.0])?)?;
    /// assert_eq!(g.num().coeffs(), &[2.0, 3.0]);
    /// # Ok::<(), kendali::Error>(())
    /// ```
    pub fn try_add(&self, other: &TransferFunction) -> Result<TransferFunction> {
        let ts = combine_ts(self, other)?;
        const WHAT: &str = "sum of transfer functions";
        let over = |_| Error::Overflow { what: WHAT };
        if self.den == other.den {
            let num = self.num.try_add(&other.num).map_err(over)?;
            return Self::from_parts_checked(WHAT, num, self.den.clone(), ts);
        }
        let num = (self.num.try_mul(&other.den).map_err(over)?)
            .try_add(&other.num.try_mul(&self.den).map_err(over)?)
            .map_err(over)?;
        let den = self.den.try_mul(&other.den).map_err(over)?;
        Self::from_parts_checked(WHAT, num, den, ts)
    }

    /// `self − other`.
    ///
    /// # Errors
    /// As [`TransferFunction::try_add`].
    pub fn try_sub(&self, other: &TransferFunction) -> Result<TransferFunction> {
        self.try_add(&-other)
    }

    /// `self × other` (series connection). No pole-zero cancellation is made; see
    /// [`TransferFunction::minreal`].
    ///
    /// # Errors
    /// As [`TransferFunction::try_add`].
    pub fn try_mul(&self, other: &TransferFunction) -> Result<TransferFunction> {
        let ts = combine_ts(self, other)?;
        const WHAT: &str = "product of transfer functions";
        let over = |_| Error::Overflow { what: WHAT };
        let num = self.num.try_mul(&other.num).map_err(over)?;
        let den = self.den.try_mul(&other.den).map_err(over)?;
        Self::from_parts_checked(WHAT, num, den, ts)
    }

    /// `self ÷ other`.
    ///
    /// # Errors
    /// As [`TransferFunction::try_add`], plus [`Error::ZeroPolynomial`] when `other` is zero.
    pub fn try_div(&self, other: &TransferFunction) -> Result<TransferFunction> {
        let ts = combine_ts(self, other)?;
        if other.num.is_zero() {
            return Err(Error::ZeroPolynomial {
                what: "divisor transfer function",
            });
        }
        const WHAT: &str = "quotient of transfer functions";
        let over = |_| Error::Overflow { what: WHAT };
        let num = self.num.try_mul(&other.den).map_err(over)?;
        let den = self.den.try_mul(&other.num).map_err(over)?;
        Self::from_parts_checked(WHAT, num, den, ts)
    }
}

macro_rules! tf_binop {
    ($trait:ident, $method:ident, $try:ident) => {
        impl $trait<&TransferFunction> for &TransferFunction {
            type Output = TransferFunction;
            /// # Panics
            /// On mismatched sample times (or division by zero); use the `try_` method to get an error instead.
            #[track_caller]
            fn $method(self, rhs: &TransferFunction) -> TransferFunction {
                match self.$try(rhs) {
                    Ok(v) => v,
                    Err(e) => panic!("{e}"),
                }
            }
        }
        impl $trait<TransferFunction> for TransferFunction {
            type Output = TransferFunction;
            #[track_caller]
            fn $method(self, rhs: TransferFunction) -> TransferFunction {
                (&self).$method(&rhs)
            }
        }
        impl $trait<&TransferFunction> for TransferFunction {
            type Output = TransferFunction;
            #[track_caller]
            fn $method(self, rhs: &TransferFunction) -> TransferFunction {
                (&self).$method(rhs)
            }
        }
        impl $trait<TransferFunction> for &TransferFunction {
            type Output = TransferFunction;
            #[track_caller]
            fn $method(self, rhs: TransferFunction) -> TransferFunction {
                self.$method(&rhs)
            }
        }
        impl $trait<f64> for &TransferFunction {
            type Output = TransferFunction;
            #[track_caller]
            fn $method(self, rhs: f64) -> TransferFunction {
                self.$method(&TransferFunction::gain(rhs))
            }
        }
        impl $trait<f64> for TransferFunction {
            type Output = TransferFunction;
            #[track_caller]
            fn $method(self, rhs: f64) -> TransferFunction {
                (&self).$method(&TransferFunction::gain(rhs))
            }
        }
        impl $trait<&TransferFunction> for f64 {
            type Output = TransferFunction;
            #[track_caller]
            fn $method(self, rhs: &TransferFunction) -> TransferFunction {
                (&TransferFunction::gain(self)).$method(rhs)
            }
        }
        impl $trait<TransferFunction> for f64 {
            type Output = TransferFunction;
            #[track_caller]
            fn $method(self, rhs: TransferFunction) -> TransferFunction {
                (&TransferFunction::gain(self)).$method(&rhs)
            }
        }
    };
}

tf_binop!(Add, add, try_add);
tf_binop!(Sub, sub, try_sub);
tf_binop!(Mul, mul, try_mul);
tf_binop!(Div, div, try_div);

impl Neg for &TransferFunction {
    type Output = TransferFunction;
    fn neg(self) -> TransferFunction {
        TransferFunction {
            num: -&self.num,
            den: self.den.clone(),
            ts: self.ts,
        }
    }
}

impl Neg for TransferFunction {
    type Output = TransferFunction;
    fn neg(self) -> TransferFunction {
        -&self
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn operators() {
        let s = TransferFunction::s();
        let g = 1.0 / (&s + 1.0);
        assert_eq!(g.den().coeffs(), &[1.0, 1.0]);
        let h = &g * &g;
        assert_eq!(h.den().coeffs(), &[1.0, 2.0, 1.0]);
        let d = &g - &g;
        assert!(d.num().is_zero());
        let q = &g / &g;
        assert_eq!(q.num().coeffs(), q.den().coeffs());
        let pid = 2.0 + 3.0 / &s + 0.5 * &s;
        assert!(!pid.is_proper());
        assert_eq!(pid.num().coeffs(), &[0.5, 2.0, 3.0]);
    }

    #[test]
    fn sample_time_rules() {
        let c = TransferFunction::new(&[1.0], &[1.0, 1.0]).unwrap();
        let d = TransferFunction::new_discrete(&[1.0], &[1.0, -0.5], 0.1).unwrap();
        assert_eq!(
            c.try_mul(&d),
            Err(Error::SampleTimeMismatch {
                left: None,
                right: Some(0.1)
            })
        );
        assert_eq!((2.0 * &d).sample_time(), Some(0.1));
        assert!(c.try_div(&TransferFunction::gain(0.0)).is_err());
    }

    #[test]
    fn overflow_is_an_error() {
        let g = TransferFunction::new(&[1e200], &[1.0, 1.0]).unwrap();
        assert!(matches!(g.try_mul(&g), Err(Error::Overflow { .. })));
        let h = TransferFunction::new(&[1.5e308], &[1.0, 2.0]).unwrap();
        let k = TransferFunction::new(&[1.5e308], &[1.0, 1.0]).unwrap();
        assert!(matches!(h.try_add(&k), Err(Error::Overflow { .. })));
    }

    #[test]
    #[should_panic(expected = "sample times differ")]
    fn operator_panics_on_mismatch() {
        let c = TransferFunction::new(&[1.0], &[1.0, 1.0]).unwrap();
        let d = TransferFunction::new_discrete(&[1.0], &[1.0, -0.5], 0.1).unwrap();
        let _ = c + d;
    }
}
