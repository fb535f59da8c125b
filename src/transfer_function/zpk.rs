//! Zero-pole-gain form.

use num_complex::Complex64;

use super::{check_sample_time, TransferFunction};
use crate::{Error, Polynomial, Result};

/// A transfer function as k·∏(s − zᵢ)/∏(s − pᵢ) (MATLAB's `zpk` convention: `gain` multiplies
/// the monic factored polynomials, so it is the ratio of leading coefficients, not the dc gain).
///
/// ```
/// use kendali::{TransferFunction, Zpk};
/// use num_complex::Complex64 as C;
/// let z = Zpk::new(vec![C::new(-1.0, 0.0)], vec![C::new(-2.0, 0.0), C::new(-3.0, 0.0)], 4.0, None)?;
/// let g = z.to_transfer_function()?;
/// assert_eq!(g.num().coeffs(), &[4.0, 4.0]);
/// assert_eq!(g.den().coeffs(), &[1.0, 5.0, 6.0]);
/// let back = g.zpk()?;
/// assert!((back.gain() - 4.0).abs() < 1e-15);
/// # Ok::<(), kendali::Error>(())
/// ```
#[derive(Clone, Debug, PartialEq)]
pub struct Zpk {
    zeros: Vec<Complex64>,
    poles: Vec<Complex64>,
    gain: f64,
    ts: Option<f64>,
}

impl Zpk {
    /// A zpk model; complex zeros and poles must come in conjugate pairs.
    ///
    /// # Errors
    /// [`Error::NonFinite`] for non-finite data, [`Error::InvalidParameter`] for roots that are
    /// not closed under conjugation or a bad sample time.
    pub fn new(
        zeros: Vec<Complex64>,
        poles: Vec<Complex64>,
        gain: f64,
        ts: Option<f64>,
    ) -> Result<Self> {
        if !gain.is_finite() {
            return Err(Error::NonFinite {
                what: "gain",
                index: 0,
            });
        }
        check_sample_time(ts)?;
        // Validates finiteness and conjugate symmetry.
        Polynomial::from_roots(&zeros)?;
        Polynomial::from_roots(&poles)?;
        Ok(Self {
            zeros,
            poles,
            gain,
            ts,
        })
    }

    /// The zeros.
    #[must_use]
    pub fn zeros(&self) -> &[Complex64] {
        &self.zeros
    }

    /// The poles.
    #[must_use]
    pub fn poles(&self) -> &[Complex64] {
        &self.poles
    }

    /// The gain k (ratio of leading coefficients).
    #[must_use]
    pub fn gain(&self) -> f64 {
        self.gain
    }

    /// `None` for continuous time, else the sample time in seconds.
    #[must_use]
    pub fn sample_time(&self) -> Option<f64> {
        self.ts
    }

    /// Expands into polynomial form.
    ///
    /// # Errors
    /// None in practice (the data were validated on construction).
    pub fn to_transfer_function(&self) -> Result<TransferFunction> {
        let num = Polynomial::from_roots(&self.zeros)?.try_scale(self.gain)?;
        let den = Polynomial::from_roots(&self.poles)?;
        TransferFunction::from_polynomials(num, den, self.ts)
    }
}

impl TransferFunction {
    /// The zero-pole-gain form.
    ///
    /// # Errors
    /// Only [`Error::NotConverged`] from root finding.
    pub fn zpk(&self) -> Result<Zpk> {
        Ok(Zpk {
            zeros: self.zeros()?,
            poles: self.poles()?,
            gain: self.num.leading() / self.den.leading(),
            ts: self.ts,
        })
    }

    /// From zeros, poles and gain k: k·∏(s − zᵢ)/∏(s − pᵢ).
    ///
    /// # Errors
    /// As [`Zpk::new`].
    pub fn from_zpk(
        zeros: &[Complex64],
        poles: &[Complex64],
        k: f64,
        ts: Option<f64>,
    ) -> Result<Self> {
        Zpk::new(zeros.to_vec(), poles.to_vec(), k, ts)?.to_transfer_function()
    }
}

/// "gain 4, zeros [-1], poles [-2, -1 ± 2j]" (numbers by the crate's rule, conjugate pairs
/// once as `a ± bj`), with ", Ts = 0.1 s" for a discrete model.
///
/// # Examples
/// ```
/// use kendali::TransferFunction;
/// let z = TransferFunction::new(&[4.0, 4.0], &[1.0, 4.0, 13.0])?.zpk()?;
/// assert_eq!(z.to_string(), "gain 4.00000, zeros [-1.00000], poles [-2.00000 ± 3.00000j]");
/// # Ok::<(), kendali::Error>(())
/// ```
impl core::fmt::Display for Zpk {
    fn fmt(&self, f: &mut core::fmt::Formatter<'_>) -> core::fmt::Result {
        use crate::format::{Num, Roots};
        let list = |v: &[Complex64]| {
            if v.is_empty() {
                String::new()
            } else {
                Roots(v).to_string()
            }
        };
        write!(
            f,
            "gain {}, zeros [{}], poles [{}]",
            Num(self.gain),
            list(&self.zeros),
            list(&self.poles)
        )?;
        if let Some(ts) = self.ts {
            write!(f, ", Ts = {} s", Num(ts))?;
        }
        Ok(())
    }
}
