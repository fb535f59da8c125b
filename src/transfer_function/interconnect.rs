//! Interconnection: series, parallel, feedback, and pole-zero cancellation.

use num_complex::Complex64;

use super::TransferFunction;
use crate::{Error, Polynomial, Result};

/// The sign with which the feedback path is added at the summing junction.
///
/// `Negative` (the default, as in MATLAB's `feedback`) gives G/(1 + G·H).
#[derive(Clone, Copy, Debug, Default, PartialEq, Eq)]
pub enum FeedbackSign {
    /// u = r − H·y: closed loop G/(1 + G·H).
    #[default]
    Negative,
    /// u = r + H·y: closed loop G/(1 − G·H).
    Positive,
}

impl TransferFunction {
    /// `other` after `self`: the product other·self.
    ///
    /// # Errors
    /// [`Error::SampleTimeMismatch`] for different sample times.
    pub fn series(&self, other: &TransferFunction) -> Result<TransferFunction> {
        other.try_mul(self)
    }

    /// The sum self + other.
    ///
    /// # Errors
    /// [`Error::SampleTimeMismatch`] for different sample times.
    pub fn parallel(&self, other: &TransferFunction) -> Result<TransferFunction> {
        self.try_add(other)
    }

    /// The closed loop with `self` in the forward path and `h` in the feedback path:
    /// G/(1 + G·H) for [`FeedbackSign::Negative`], G/(1 − G·H) for positive feedback.
    ///
    /// Computed as N_G·D_H / (D_G·D_H ± N_G·N_H) without cancellation (as MATLAB and
    /// python-control do); call [`TransferFunction::minreal`] to cancel common factors.
    ///
    /// # Errors
    /// [`Error::SampleTimeMismatch`] for different sample times; [`Error::ZeroPolynomial`] when the
    /// closed-loop denominator vanishes identically (an algebraic loop such as G = H = 1 with
    /// positive feedback); [`Error::Overflow`] when a coefficient exceeds f64.
    ///
    /// # Examples
    /// ```
    /// use kendali::{FeedbackSign, TransferFunction as Tf};
    /// let g = Tf::new(&[1.0], &[1.0, 0.0])?;          // 1/s
    /// let t = g.feedback(&Tf::gain(2.0), FeedbackSign::Negative)?;
    /// assert_eq!(t.den().coeffs(), &[1.0, 2.0]);        // 1/(s + 2)
    /// # Ok::<(), kendali::Error>(())
    /// ```
    pub fn feedback(&self, h: &TransferFunction, sign: FeedbackSign) -> Result<TransferFunction> {
        let ts = self.try_mul(h)?.ts;
        const WHAT: &str = "closed loop of transfer functions";
        let over = |_| Error::Overflow { what: WHAT };
        let num = self.num.try_mul(&h.den).map_err(over)?;
        let loop_num = self.num.try_mul(&h.num).map_err(over)?;
        let dd = self.den.try_mul(&h.den).map_err(over)?;
        let den = match sign {
            FeedbackSign::Negative => dd.try_add(&loop_num),
            FeedbackSign::Positive => dd.try_sub(&loop_num),
        }
        .map_err(over)?;
        if den.is_zero() {
            return Err(Error::ZeroPolynomial {
                what: "closed-loop denominator (algebraic loop)",
            });
        }
        Self::from_parts_checked(WHAT, num, den, ts)
    }

    /// Unity negative feedback: G/(1 + G).
    ///
    /// # Errors
    /// As [`TransferFunction::feedback`].
    ///
    /// ```
    /// let t = kendali::TransferFunction::new(&[10.0], &[1.0, 1.0])?.feedback_unity()?;
    /// assert_eq!(t.den().coeffs(), &[1.0, 11.0]);
    /// # Ok::<(), kendali::Error>(())
    /// ```
    pub fn feedback_unity(&self) -> Result<TransferFunction> {
        let one = TransferFunction {
            ts: self.ts,
            ..TransferFunction::gain(1.0)
        };
        self.feedback(&one, FeedbackSign::Negative)
    }

    /// Cancels pole-zero pairs closer than `tol` (relative to max(1, |pole|)) and rebuilds the
    /// polynomials from the remaining roots, keeping the high-frequency gain.
    /// python-control's default tolerance is about 1e-8 (its `minreal` uses `sqrt(eps)`).
    ///
    /// # Errors
    /// [`Error::InvalidParameter`] unless `tol` is finite and ≥ 0; the errors of
    /// [`Polynomial::roots`] (root finding) and [`Error::Overflow`] when the rebuilt
    /// polynomials overflow f64.
    ///
    /// ```
    /// use kendali::TransferFunction as Tf;
    /// assert!(Tf::new(&[1.0], &[1.0, 1.0])?.minreal(-1.0).is_err());
    /// let g = Tf::new(&[1.0, 1.0], &[1.0, 3.0, 2.0])?.minreal(1e-8)?; // (s+1)/((s+1)(s+2))
    /// assert_eq!(g.den().coeffs().len(), 2);
    /// assert!((g.den().coeffs()[1] - 2.0).abs() < 1e-12);
    /// # Ok::<(), kendali::Error>(())
    /// ```
    pub fn minreal(&self, tol: f64) -> Result<TransferFunction> {
        if !(tol.is_finite() && tol >= 0.0) {
            return Err(Error::InvalidParameter {
                name: "minreal tolerance",
                value: tol,
                reason: "must be finite and >= 0 (relative distance of a pole-zero pair; python-control uses about 1e-8)",
            });
        }
        if self.num.is_zero() {
            return Ok(TransferFunction {
                num: Polynomial::zero(),
                den: Polynomial::constant(1.0),
                ts: self.ts,
            });
        }
        let mut zeros = self.zeros()?;
        let mut poles = self.poles()?;
        let mut kept_poles: Vec<Complex64> = Vec::with_capacity(poles.len());
        for p in poles.drain(..) {
            let best = zeros
                .iter()
                .enumerate()
                .map(|(i, z)| (i, (z - p).norm()))
                .min_by(|a, b| a.1.total_cmp(&b.1));
            match best {
                Some((i, d)) if d <= tol * p.norm().max(1.0) => {
                    zeros.swap_remove(i);
                }
                _ => kept_poles.push(p),
            }
        }
        let k = self.num.leading() / self.den.leading();
        let num = Polynomial::from_roots(&pair_up(zeros))?.try_scale(k)?;
        let den = Polynomial::from_roots(&pair_up(kept_poles))?;
        Self::from_parts_checked(
            "minimal realisation of a transfer function",
            num,
            den,
            self.ts,
        )
    }
}

/// Makes a root set exactly conjugate-symmetric after cancellation may have split a pair.
fn pair_up(mut r: Vec<Complex64>) -> Vec<Complex64> {
    for z in r.iter_mut() {
        if z.im.abs() <= 1e-12 * z.norm().max(1.0) {
            z.im = 0.0;
        }
    }
    r
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn feedback_positive_and_algebraic_loop() {
        let g = TransferFunction::new(&[1.0], &[1.0, 1.0]).unwrap();
        let t = g
            .feedback(&TransferFunction::gain(0.5), FeedbackSign::Positive)
            .unwrap();
        assert_eq!(t.den().coeffs(), &[1.0, 0.5]);
        let one = TransferFunction::gain(1.0);
        assert!(matches!(
            one.feedback(&one, FeedbackSign::Positive),
            Err(Error::ZeroPolynomial { .. })
        ));
    }

    #[test]
    fn series_order() {
        let a = TransferFunction::new(&[1.0], &[1.0, 1.0]).unwrap();
        let b = TransferFunction::new(&[2.0], &[1.0, 3.0]).unwrap();
        assert_eq!(a.series(&b).unwrap(), b.try_mul(&a).unwrap());
        assert_eq!(a.parallel(&b).unwrap().num().coeffs(), &[3.0, 5.0]);
    }

    #[test]
    fn minreal_keeps_gain_and_complex_pairs() {
        let g = TransferFunction::new(&[2.0, 2.0], &[1.0, 3.0, 4.0, 2.0]).unwrap(); // 2(s+1)/((s+1)(s²+2s+2))
        let m = g.minreal(1e-8).unwrap();
        assert_eq!(m.order(), 2);
        assert!((m.num().coeffs()[0] - 2.0).abs() < 1e-12);
        assert!((m.den().coeffs()[1] - 2.0).abs() < 1e-10);
        assert!((m.dc_gain() - g.dc_gain()).abs() < 1e-10);
    }
}
