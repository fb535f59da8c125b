//! SISO transfer functions N(s)/D(s) (or N(z)/D(z) in discrete time).
//!
//! Coefficients are in **descending** powers, as in MATLAB's `tf` and python-control's
//! `TransferFunction`. The denominator is normalised to be monic on construction (numerator and
//! denominator divided by the leading denominator coefficient), so two equal transfer functions
//! written with different scalings compare equal after construction.
//!
//! ```
//! use kendali::TransferFunction;
//! // The DC motor of study 4: ω/V = K / (L·J·s² + (B·L + R·J)·s + B·R + K²)
//! let g = TransferFunction::new(&[0.01], &[0.005, 0.06, 0.1001])?;
//! assert_eq!(g.den().coeffs(), &[1.0, 12.0, 20.02]);
//! assert!((g.dc_gain() - 0.01 / 0.1001).abs() < 1e-15);
//! let t = g.feedback_unity()?; // G / (1 + G)
//! assert!((t.dc_gain() - 0.01 / 0.1101).abs() < 1e-15);
//! # Ok::<(), kendali::Error>(())
//! ```
//!
//! Improper transfer functions (numerator degree above the denominator's, like an ideal PID
//! (Kd·s² + Kp·s + Ki)/s) can be built and combined; [`TransferFunction::is_proper`] reports
//! them and operations that need a proper system (state-space conversion, time responses)
//! return [`Error::Improper`].
//!
//! MIMO models as matrices of transfer functions are [`TransferFunctionMatrix`] (in
//! [`matrix`]), with matrix arithmetic, feedback and a minimal state-space realisation.

mod display;
mod interconnect;
pub mod matrix;
mod ops;
mod zpk;

pub use display::TransferFunctionDisplay;
pub use interconnect::FeedbackSign;
pub use matrix::TransferFunctionMatrix;
pub use zpk::Zpk;

use num_complex::Complex64;

use crate::{Error, Polynomial, Result};

/// A single-input single-output transfer function with a monic denominator.
///
/// `sample_time() == None` means continuous time (variable s); `Some(ts)` is discrete time with
/// sample period `ts` seconds (variable z). See the [module documentation](self).
#[derive(Clone, Debug, PartialEq)]
pub struct TransferFunction {
    num: Polynomial,
    den: Polynomial,
    ts: Option<f64>,
}

/// # Construction
impl TransferFunction {
    /// A continuous-time transfer function from numerator and denominator coefficients
    /// (descending powers of s).
    ///
    /// # Errors
    /// [`Error::EmptyInput`] for an empty slice, [`Error::NonFinite`] for NaN or ±∞ (also when
    /// normalising by a tiny leading denominator coefficient overflows),
    /// [`Error::ZeroPolynomial`] for a zero denominator.
    ///
    /// # Examples
    /// ```
    /// use kendali::TransferFunction;
    /// let g = TransferFunction::new(&[2.0], &[2.0, 4.0])?; // 2/(2s + 4) = 1/(s + 2)
    /// assert_eq!((g.num().coeffs(), g.den().coeffs()), (&[1.0][..], &[1.0, 2.0][..]));
    /// assert!(TransferFunction::new(&[1.0], &[0.0]).is_err());
    /// # Ok::<(), kendali::Error>(())
    /// ```
    pub fn new(num: &[f64], den: &[f64]) -> Result<Self> {
        Self::from_polynomials(Self::num_poly(num)?, Self::den_poly(den)?, None)
    }

    /// A discrete-time transfer function in z with sample time `ts` seconds.
    ///
    /// # Errors
    /// As [`TransferFunction::new`], plus [`Error::InvalidParameter`] unless `ts` is finite and > 0.
    ///
    /// ```
    /// let g = kendali::TransferFunction::new_discrete(&[0.5], &[1.0, -0.5], 0.1)?;
    /// assert_eq!(g.sample_time(), Some(0.1));
    /// assert!((g.dc_gain() - 1.0).abs() < 1e-15); // evaluated at z = 1
    /// # Ok::<(), kendali::Error>(())
    /// ```
    pub fn new_discrete(num: &[f64], den: &[f64], ts: f64) -> Result<Self> {
        Self::from_polynomials(Self::num_poly(num)?, Self::den_poly(den)?, Some(ts))
    }

    fn num_poly(c: &[f64]) -> Result<Polynomial> {
        if c.is_empty() {
            return Err(Error::EmptyInput { what: "numerator" });
        }
        crate::error::check_finite("numerator", c)?;
        Ok(Polynomial::from_vec_unchecked(c.to_vec()))
    }

    fn den_poly(c: &[f64]) -> Result<Polynomial> {
        if c.is_empty() {
            return Err(Error::EmptyInput {
                what: "denominator",
            });
        }
        crate::error::check_finite("denominator", c)?;
        Ok(Polynomial::from_vec_unchecked(c.to_vec()))
    }

    /// From numerator and denominator polynomials; `ts = None` for continuous time.
    ///
    /// # Errors
    /// [`Error::ZeroPolynomial`] for a zero denominator; [`Error::InvalidParameter`] for a
    /// sample time that is not finite and positive.
    pub fn from_polynomials(num: Polynomial, den: Polynomial, ts: Option<f64>) -> Result<Self> {
        if den.is_zero() {
            return Err(Error::ZeroPolynomial {
                what: "denominator",
            });
        }
        check_sample_time(ts)?;
        let tf = Self::from_parts(num, den, ts);
        // Dividing by a tiny leading coefficient can overflow.
        crate::error::check_finite("normalised numerator", tf.num.coeffs())?;
        crate::error::check_finite("normalised denominator", tf.den.coeffs())?;
        Ok(tf)
    }

    /// Internal constructor for results of arithmetic whose denominator is known non-zero.
    pub(crate) fn from_parts(num: Polynomial, den: Polynomial, ts: Option<f64>) -> Self {
        let lead = den.leading();
        debug_assert!(lead != 0.0);
        if lead == 1.0 {
            Self { num, den, ts }
        } else {
            Self {
                num: num.div_scalar(lead),
                den: den.div_scalar(lead),
                ts,
            }
        }
    }

    /// [`TransferFunction::from_parts`] for computed polynomials: [`Error::Overflow`] when
    /// normalising by the leading denominator coefficient overflows.
    pub(crate) fn from_parts_checked(
        what: &'static str,
        num: Polynomial,
        den: Polynomial,
        ts: Option<f64>,
    ) -> Result<Self> {
        let tf = Self::from_parts(num, den, ts);
        if tf
            .num
            .coeffs()
            .iter()
            .chain(tf.den.coeffs())
            .all(|c| c.is_finite())
        {
            Ok(tf)
        } else {
            Err(Error::Overflow { what })
        }
    }

    /// The constant (static gain) transfer function `k`, continuous time.
    ///
    /// # Panics
    /// If `k` is not finite.
    ///
    /// ```
    /// assert_eq!(kendali::TransferFunction::gain(3.0).dc_gain(), 3.0);
    /// ```
    #[must_use]
    #[track_caller]
    pub fn gain(k: f64) -> Self {
        Self {
            num: Polynomial::constant(k),
            den: Polynomial::constant(1.0),
            ts: None,
        }
    }

    /// The Laplace variable s as a transfer function, for building expressions.
    ///
    /// ```
    /// use kendali::TransferFunction as Tf;
    /// let s = Tf::s();
    /// let g = 1.0 / (&s * &s + &s * 3.0 + 2.0);
    /// assert_eq!(g.den().coeffs(), &[1.0, 3.0, 2.0]);
    /// ```
    #[must_use]
    pub fn s() -> Self {
        Self {
            num: Polynomial::s(),
            den: Polynomial::constant(1.0),
            ts: None,
        }
    }

    /// The discrete-time variable z with sample time `ts` seconds as a transfer function, for
    /// building discrete expressions (the counterpart of [`TransferFunction::s`]; MATLAB
    /// `tf('z', Ts)`, python-control `tf('z', dt)`).
    ///
    /// # Errors
    /// [`Error::InvalidParameter`] unless `ts` is finite and > 0.
    ///
    /// ```
    /// use kendali::TransferFunction as Tf;
    /// let z = Tf::z(0.1)?;
    /// let g = (&z - 0.5) / (&z * &z - &z + 0.3); // (z − 0.5)/(z² − z + 0.3)
    /// assert_eq!(g.sample_time(), Some(0.1));
    /// assert_eq!(g.num().coeffs(), &[1.0, -0.5]);
    /// assert_eq!(g.den().coeffs(), &[1.0, -1.0, 0.3]);
    /// assert!((g.dc_gain() - 0.5 / 0.3).abs() < 1e-15); // G(1)
    /// assert!(Tf::z(0.0).is_err());
    /// # Ok::<(), kendali::Error>(())
    /// ```
    pub fn z(ts: f64) -> Result<Self> {
        check_sample_time(Some(ts))?;
        Ok(Self {
            num: Polynomial::s(),
            den: Polynomial::constant(1.0),
            ts: Some(ts),
        })
    }

    /// The same numerator and denominator, with another sample time (`None` = continuous).
    ///
    /// This reinterprets the coefficients; to convert a continuous model use
    /// [`TransferFunction::c2d`].
    ///
    /// # Errors
    /// [`Error::InvalidParameter`] for a sample time that is not finite and positive.
    pub fn with_sample_time(&self, ts: Option<f64>) -> Result<Self> {
        check_sample_time(ts)?;
        Ok(Self { ts, ..self.clone() })
    }
}

pub(crate) fn check_sample_time(ts: Option<f64>) -> Result<()> {
    match ts {
        Some(t) if !(t.is_finite() && t > 0.0) => Err(Error::InvalidParameter {
            name: "sample time",
            value: t,
            reason: "must be finite and > 0 seconds",
        }),
        _ => Ok(()),
    }
}

/// # Inspection
impl TransferFunction {
    /// The numerator polynomial (descending powers).
    #[must_use]
    pub fn num(&self) -> &Polynomial {
        &self.num
    }

    /// The monic denominator polynomial (descending powers).
    #[must_use]
    pub fn den(&self) -> &Polynomial {
        &self.den
    }

    /// `None` for continuous time, `Some(ts)` (seconds) for discrete time.
    #[must_use]
    pub fn sample_time(&self) -> Option<f64> {
        self.ts
    }

    /// True for a discrete-time system.
    #[must_use]
    pub fn is_discrete(&self) -> bool {
        self.ts.is_some()
    }

    /// True if the numerator degree does not exceed the denominator degree.
    ///
    /// ```
    /// use kendali::TransferFunction;
    /// assert!(TransferFunction::new(&[1.0, 0.0], &[1.0, 1.0])?.is_proper());
    /// assert!(!TransferFunction::new(&[1.0, 2.0, 1.0], &[1.0, 0.0])?.is_proper()); // ideal PID
    /// # Ok::<(), kendali::Error>(())
    /// ```
    #[must_use]
    pub fn is_proper(&self) -> bool {
        self.num.is_zero() || self.num.degree() <= self.den.degree()
    }

    /// True if the numerator degree is below the denominator degree (or the numerator is zero).
    #[must_use]
    pub fn is_strictly_proper(&self) -> bool {
        self.num.is_zero() || self.num.degree() < self.den.degree()
    }

    /// The order: the degree of the denominator.
    #[must_use]
    pub fn order(&self) -> usize {
        self.den.degree()
    }

    pub(crate) fn require_proper(&self, operation: &'static str) -> Result<()> {
        if self.is_proper() {
            Ok(())
        } else {
            Err(Error::Improper {
                operation,
                num_degree: self.num.degree(),
                den_degree: self.den.degree(),
            })
        }
    }
}

/// # Analysis
impl TransferFunction {
    /// The poles: roots of the denominator (with multiplicity). See [`Polynomial::roots`] for the
    /// accuracy of repeated roots.
    ///
    /// # Errors
    /// Only [`Error::NotConverged`] from the eigenvalue iteration (not seen in practice).
    ///
    /// ```
    /// let g = kendali::TransferFunction::new(&[1.0], &[1.0, 3.0, 2.0])?;
    /// let mut p: Vec<f64> = g.poles()?.iter().map(|z| z.re).collect();
    /// p.sort_by(f64::total_cmp);
    /// assert!((p[0] + 2.0).abs() < 1e-14 && (p[1] + 1.0).abs() < 1e-14);
    /// # Ok::<(), kendali::Error>(())
    /// ```
    pub fn poles(&self) -> Result<Vec<Complex64>> {
        self.den.roots()
    }

    /// The zeros: roots of the numerator (none for a zero numerator).
    ///
    /// # Errors
    /// Only [`Error::NotConverged`] from the eigenvalue iteration (not seen in practice).
    pub fn zeros(&self) -> Result<Vec<Complex64>> {
        if self.num.is_zero() {
            return Ok(Vec::new());
        }
        self.num.roots()
    }

    /// The steady-state gain: G(0) in continuous time, G(1) in discrete time.
    ///
    /// With a pole at s = 0 (z = 1) and a non-zero numerator there, this is ±∞ with the sign of
    /// the numerator (python-control's convention); 0/0 gives NaN (cancel the common factor with
    /// [`TransferFunction::minreal`] first).
    ///
    /// ```
    /// let integrator = kendali::TransferFunction::new(&[9.5], &[1.0, 3.03, 0.0])?;
    /// assert_eq!(integrator.dc_gain(), f64::INFINITY);
    /// # Ok::<(), kendali::Error>(())
    /// ```
    #[must_use]
    pub fn dc_gain(&self) -> f64 {
        let x = if self.is_discrete() { 1.0 } else { 0.0 };
        let n = self.num.eval(x);
        let d = self.den.eval(x);
        if d == 0.0 {
            if n == 0.0 {
                f64::NAN
            } else {
                f64::INFINITY.copysign(n)
            }
        } else {
            n / d
        }
    }

    /// The value N(x)/D(x) at a complex point (s in continuous time, z in discrete time).
    ///
    /// ```
    /// use num_complex::Complex64 as C;
    /// let g = kendali::TransferFunction::new(&[1.0], &[1.0, 1.0])?;
    /// assert_eq!(g.eval(C::new(0.0, 1.0)), C::new(0.5, -0.5));
    /// # Ok::<(), kendali::Error>(())
    /// ```
    #[must_use]
    pub fn eval(&self, x: Complex64) -> Complex64 {
        self.num.eval_complex(x) / self.den.eval_complex(x)
    }

    /// The frequency response at ω rad/s: G(jω), or G(e^{jωTs}) in discrete time.
    ///
    /// ```
    /// let g = kendali::TransferFunction::new(&[1.0], &[1.0, 1.0])?;
    /// assert!((g.freq_response(1.0).norm() - 0.5f64.sqrt()).abs() < 1e-15);
    /// # Ok::<(), kendali::Error>(())
    /// ```
    #[must_use]
    pub fn freq_response(&self, omega: f64) -> Complex64 {
        match self.ts {
            None => self.num.eval_jw(omega) / self.den.eval_jw(omega),
            Some(ts) => self.eval(Complex64::from_polar(1.0, omega * ts)),
        }
    }

    /// True if every pole has negative real part (continuous) or modulus below one (discrete).
    ///
    /// # Errors
    /// As [`TransferFunction::poles`].
    ///
    /// ```
    /// use kendali::TransferFunction;
    /// assert!(TransferFunction::new(&[1.0], &[1.0, 2.0])?.is_stable()?);
    /// assert!(!TransferFunction::new(&[1.0], &[1.0, 0.0])?.is_stable()?);
    /// # Ok::<(), kendali::Error>(())
    /// ```
    pub fn is_stable(&self) -> Result<bool> {
        let p = self.poles()?;
        Ok(poles_stable(&p, self.ts))
    }
}

/// Strict stability of a pole set: Re p < 0 (continuous) or |p| < 1 (discrete).
pub(crate) fn poles_stable(p: &[Complex64], ts: Option<f64>) -> bool {
    match ts {
        None => p.iter().all(|z| z.re < 0.0),
        Some(_) => p.iter().all(|z| z.norm() < 1.0),
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn normalises_and_validates() {
        let g = TransferFunction::new(&[0.0, 2.0, 4.0], &[2.0, 0.0, 8.0]).unwrap();
        assert_eq!(g.num().coeffs(), &[1.0, 2.0]);
        assert_eq!(g.den().coeffs(), &[1.0, 0.0, 4.0]);
        assert_eq!(
            TransferFunction::new(&[], &[1.0]),
            Err(Error::EmptyInput { what: "numerator" })
        );
        assert_eq!(
            TransferFunction::new(&[1.0], &[1.0, f64::NAN]),
            Err(Error::NonFinite {
                what: "denominator",
                index: 1
            })
        );
        assert!(matches!(
            TransferFunction::new_discrete(&[1.0], &[1.0], 0.0),
            Err(Error::InvalidParameter { .. })
        ));
    }

    #[test]
    fn dc_gain_conventions() {
        let g = TransferFunction::new(&[-2.0], &[1.0, 1.0, 0.0]).unwrap();
        assert_eq!(g.dc_gain(), f64::NEG_INFINITY);
        let h = TransferFunction::new(&[1.0, 0.0], &[1.0, 0.0]).unwrap();
        assert!(h.dc_gain().is_nan());
        let d = TransferFunction::new_discrete(&[1.0], &[1.0, -1.0], 1.0).unwrap();
        assert_eq!(d.dc_gain(), f64::INFINITY);
    }
}
