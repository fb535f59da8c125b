//! Arithmetic and interconnection of transfer-function matrices.
//!
//! The fallible forms ([`TransferFunctionMatrix::try_add`] etc.) return an error for
//! mismatched sizes or sample times; the operators `+ − ×` panic on them instead (combining
//! incompatible models in an expression is a programmer error), as for
//! [`TransferFunction`]. A matrix of static gains only combines with either time domain.

use core::ops::{Add, Mul, Neg, Sub};

use super::TransferFunctionMatrix;
use crate::transfer_function::{FeedbackSign, TransferFunction};
use crate::{Error, Polynomial, Result};

/// The sample time of a combination: equal sample times, or the other one's when one side is
/// a matrix of static gains.
fn combine_ts(a: &TransferFunctionMatrix, b: &TransferFunctionMatrix) -> Result<Option<f64>> {
    if a.ts == b.ts {
        Ok(a.ts)
    } else if a.is_static() {
        Ok(b.ts)
    } else if b.is_static() {
        Ok(a.ts)
    } else {
        Err(Error::SampleTimeMismatch {
            left: a.ts,
            right: b.ts,
        })
    }
}

fn is_finite(tf: &TransferFunction) -> bool {
    tf.num
        .coeffs()
        .iter()
        .chain(tf.den.coeffs())
        .all(|v| v.is_finite())
}

/// Wraps computed entries, rejecting coefficients that overflowed.
fn finish(
    entries: Vec<TransferFunction>,
    outputs: usize,
    inputs: usize,
    ts: Option<f64>,
) -> Result<TransferFunctionMatrix> {
    if let Some(index) = entries.iter().position(|tf| !is_finite(tf)) {
        return Err(Error::NonFinite {
            what: "coefficients of the result (overflow)",
            index,
        });
    }
    Ok(TransferFunctionMatrix::from_entries(
        entries, outputs, inputs, ts,
    ))
}

/// # Arithmetic and interconnection
impl TransferFunctionMatrix {
    /// The entry-wise sum `self + other` (the parallel connection).
    ///
    /// # Errors
    /// [`Error::DimensionMismatch`] unless both have the same shape;
    /// [`Error::SampleTimeMismatch`] unless both have the same sample time (or one holds only
    /// static gains); [`Error::NonFinite`] if a coefficient overflows.
    ///
    /// ```
    /// use kendali::{TransferFunction as Tf, TransferFunctionMatrix};
    /// let a = TransferFunctionMatrix::from(Tf::new(&[1.0], &[1.0, 1.0])?);
    /// let b = TransferFunctionMatrix::from(Tf::new(&[1.0], &[1.0, 2.0])?);
    /// let s = a.try_add(&b)?;
    /// assert_eq!(s[(0, 0)].num().coeffs(), &[2.0, 3.0]); // (2s + 3)/((s + 1)(s + 2))
    /// assert!(a.try_add(&TransferFunctionMatrix::identity(2, None)?).is_err());
    /// # Ok::<(), kendali::Error>(())
    /// ```
    pub fn try_add(&self, other: &TransferFunctionMatrix) -> Result<TransferFunctionMatrix> {
        if self.shape() != other.shape() {
            return Err(Error::DimensionMismatch {
                what: "sum of transfer-function matrices (outputs, inputs) must agree",
                expected: self.shape(),
                found: other.shape(),
            });
        }
        let ts = combine_ts(self, other)?;
        let entries = self
            .entries
            .iter()
            .zip(&other.entries)
            .map(|(x, y)| x.try_add(y))
            .collect::<Result<Vec<_>>>()?;
        finish(entries, self.outputs, self.inputs, ts)
    }

    /// The entry-wise difference `self − other`.
    ///
    /// # Errors
    /// As [`TransferFunctionMatrix::try_add`].
    ///
    /// ```
    /// use kendali::{TransferFunction as Tf, TransferFunctionMatrix};
    /// let a = TransferFunctionMatrix::from(Tf::new(&[1.0], &[1.0, 1.0])?);
    /// assert!(a.try_sub(&a)?[(0, 0)].num().is_zero());
    /// # Ok::<(), kendali::Error>(())
    /// ```
    pub fn try_sub(&self, other: &TransferFunctionMatrix) -> Result<TransferFunctionMatrix> {
        self.try_add(&-other)
    }

    /// The matrix product `self · other`, (p×k)·(k×m) → p×m: `other` first, then `self`
    /// (the series connection u → other → self → y). Entry (i, j) is Σₗ selfᵢₗ·otherₗⱼ in
    /// polynomial arithmetic, without cancellation (terms with a zero numerator are skipped).
    ///
    /// # Errors
    /// [`Error::DimensionMismatch`] unless `self.inputs() == other.outputs()`; as
    /// [`TransferFunctionMatrix::try_add`] for sample times and overflow.
    ///
    /// ```
    /// use kendali::{TransferFunction as Tf, TransferFunctionMatrix};
    /// let g = Tf::new(&[1.0], &[1.0, 1.0])?;
    /// let row = TransferFunctionMatrix::new(vec![vec![g.clone(), g.clone()]])?; // 1×2
    /// let col = TransferFunctionMatrix::new(vec![vec![g.clone()], vec![g]])?;  // 2×1
    /// assert_eq!(row.try_mul(&col)?.shape(), (1, 1)); // 2/(s + 1)²
    /// assert_eq!(col.try_mul(&row)?.shape(), (2, 2));
    /// assert!(row.try_mul(&row).is_err());
    /// # Ok::<(), kendali::Error>(())
    /// ```
    pub fn try_mul(&self, other: &TransferFunctionMatrix) -> Result<TransferFunctionMatrix> {
        if self.inputs != other.outputs {
            return Err(Error::DimensionMismatch {
                what:
                    "product of transfer-function matrices: rows of the right = columns of the left",
                expected: (self.inputs, other.inputs),
                found: other.shape(),
            });
        }
        let ts = combine_ts(self, other)?;
        let (p, k, m) = (self.outputs, self.inputs, other.inputs);
        let mut entries = Vec::with_capacity(p * m);
        for i in 0..p {
            for j in 0..m {
                let mut sum: Option<TransferFunction> = None;
                for l in 0..k {
                    let x = &self.entries[i * k + l];
                    let y = &other.entries[l * m + j];
                    if x.num.is_zero() || y.num.is_zero() {
                        continue;
                    }
                    let term = x.try_mul(y)?;
                    sum = Some(match sum {
                        None => term,
                        Some(s) => s.try_add(&term)?,
                    });
                }
                entries.push(sum.unwrap_or_else(|| {
                    TransferFunction::from_parts(Polynomial::zero(), Polynomial::constant(1.0), ts)
                }));
            }
        }
        finish(entries, p, m, ts)
    }

    /// Every entry multiplied by the scalar `k`.
    ///
    /// # Errors
    /// [`Error::NonFinite`] for a non-finite `k` or an overflowing coefficient.
    ///
    /// ```
    /// use kendali::TransferFunctionMatrix;
    /// let i = TransferFunctionMatrix::identity(2, None)?;
    /// assert_eq!(i.try_scale(3.0)?.dc_gain()[(1, 1)], 3.0);
    /// assert!(i.try_scale(f64::NAN).is_err());
    /// # Ok::<(), kendali::Error>(())
    /// ```
    pub fn try_scale(&self, k: f64) -> Result<TransferFunctionMatrix> {
        if !k.is_finite() {
            return Err(Error::NonFinite {
                what: "scale factor",
                index: 0,
            });
        }
        let entries = self
            .entries
            .iter()
            .map(|tf| {
                Ok(TransferFunction {
                    num: tf.num.try_scale(k)?,
                    den: tf.den.clone(),
                    ts: tf.ts,
                })
            })
            .collect::<Result<Vec<_>>>()?;
        finish(entries, self.outputs, self.inputs, self.ts)
    }

    /// The transpose: entry (i, j) of the result is entry (j, i) of `self`, so inputs and
    /// outputs swap.
    ///
    /// ```
    /// use kendali::TransferFunctionMatrix;
    /// let k = TransferFunctionMatrix::gain(&nalgebra::dmatrix![1.0, 2.0, 3.0], None)?;
    /// let t = k.transpose();
    /// assert_eq!((t.shape(), t[(2, 0)].dc_gain()), ((3, 1), 3.0));
    /// # Ok::<(), kendali::Error>(())
    /// ```
    #[must_use]
    pub fn transpose(&self) -> TransferFunctionMatrix {
        let (p, m) = self.shape();
        let mut entries = Vec::with_capacity(p * m);
        for j in 0..m {
            for i in 0..p {
                entries.push(self.entries[i * m + j].clone());
            }
        }
        TransferFunctionMatrix::from_entries(entries, m, p, self.ts)
    }

    /// `other` after `self` (u → self → other → y): the product `other · self`.
    ///
    /// # Errors
    /// As [`TransferFunctionMatrix::try_mul`] (`other.inputs()` must equal `self.outputs()`).
    ///
    /// ```
    /// use kendali::{TransferFunction as Tf, TransferFunctionMatrix};
    /// let plant = TransferFunctionMatrix::new(vec![vec![Tf::new(&[1.0], &[1.0, 1.0])?],
    ///                                              vec![Tf::new(&[1.0], &[1.0, 2.0])?]])?; // 2×1
    /// let sensor = TransferFunctionMatrix::gain(&nalgebra::dmatrix![1.0, 1.0], None)?;  // 1×2
    /// let y = plant.series(&sensor)?;
    /// assert_eq!(y.shape(), (1, 1));
    /// assert!((y.dc_gain()[(0, 0)] - 1.5).abs() < 1e-15);
    /// # Ok::<(), kendali::Error>(())
    /// ```
    pub fn series(&self, other: &TransferFunctionMatrix) -> Result<TransferFunctionMatrix> {
        other.try_mul(self)
    }

    /// The parallel connection `self + other` (same inputs, outputs added).
    ///
    /// # Errors
    /// As [`TransferFunctionMatrix::try_add`].
    ///
    /// ```
    /// use kendali::TransferFunctionMatrix;
    /// let i = TransferFunctionMatrix::identity(2, None)?;
    /// assert_eq!(i.parallel(&i)?.dc_gain()[(0, 0)], 2.0);
    /// # Ok::<(), kendali::Error>(())
    /// ```
    pub fn parallel(&self, other: &TransferFunctionMatrix) -> Result<TransferFunctionMatrix> {
        self.try_add(other)
    }

    /// The closed loop with `self` (G, p×m) forward and `h` (H, m×p) in the feedback path:
    /// `G·(I + H·G)⁻¹` for [`FeedbackSign::Negative`], `G·(I − H·G)⁻¹` for positive feedback.
    ///
    /// Computed through state space: both are realised minimally
    /// ([`TransferFunctionMatrix::to_state_space`]), closed with [`StateSpace::feedback`]
    /// and converted back with [`TransferFunctionMatrix::from_state_space`]. Every entry of
    /// the result therefore has the closed-loop characteristic polynomial as denominator (of
    /// degree = the sum of the two McMillan degrees), without cancellation; call
    /// [`TransferFunctionMatrix::minreal`] to cancel per entry.
    ///
    /// # Accuracy
    /// That of [`StateSpace::to_transfer_function`] on the closed loop. Near an algebraic
    /// loop — `‖(I ± D_G·D_H)⁻¹‖` large — the closed-loop matrices are amplified by that
    /// factor and the coefficients lose accuracy with it (a random 2×2 loop with
    /// `‖(I + D_G·D_H)⁻¹‖ ≈ 700` gave 1e-5 relative error in the frequency response of the
    /// result); keep such loops in state-space form.
    ///
    /// [`StateSpace::feedback`]: crate::StateSpace::feedback
    /// [`StateSpace::to_transfer_function`]: crate::StateSpace::to_transfer_function
    ///
    /// # Errors
    /// [`Error::DimensionMismatch`] unless `h` is `inputs() × outputs()`;
    /// [`Error::SampleTimeMismatch`]; [`Error::Improper`] for an improper entry in either;
    /// [`Error::Singular`] for an ill-posed algebraic loop (I ± D_G·D_H singular).
    ///
    /// ```
    /// use kendali::{FeedbackSign, TransferFunction as Tf, TransferFunctionMatrix};
    /// // diag(1/s, 2/s) with unity negative feedback: diag(1/(s + 1), 2/(s + 2))
    /// let g = TransferFunctionMatrix::new(vec![
    ///     vec![Tf::new(&[1.0], &[1.0, 0.0])?, Tf::gain(0.0)],
    ///     vec![Tf::gain(0.0), Tf::new(&[2.0], &[1.0, 0.0])?],
    /// ])?;
    /// let t = g.feedback(&TransferFunctionMatrix::identity(2, None)?, FeedbackSign::Negative)?;
    /// let k = t.dc_gain();
    /// assert!((k[(0, 0)] - 1.0).abs() < 1e-12 && k[(0, 1)].abs() < 1e-12);
    /// assert_eq!(t.minreal(1e-8)?[(1, 1)].order(), 1);
    /// # Ok::<(), kendali::Error>(())
    /// ```
    pub fn feedback(
        &self,
        h: &TransferFunctionMatrix,
        sign: FeedbackSign,
    ) -> Result<TransferFunctionMatrix> {
        if h.shape() != (self.inputs, self.outputs) {
            return Err(Error::DimensionMismatch {
                what: "feedback: H must be (inputs of G) × (outputs of G)",
                expected: (self.inputs, self.outputs),
                found: h.shape(),
            });
        }
        let ts = combine_ts(self, h)?;
        let g_ss = self.retimed(ts).to_state_space()?;
        let h_ss = h.retimed(ts).to_state_space()?;
        let closed = g_ss.feedback(&h_ss, sign)?;
        TransferFunctionMatrix::from_state_space(&closed)
    }

    /// The same entries with the sample time `ts` (used where a static matrix adopts the
    /// other operand's time domain).
    fn retimed(&self, ts: Option<f64>) -> TransferFunctionMatrix {
        if self.ts == ts {
            return self.clone();
        }
        TransferFunctionMatrix::from_entries(self.entries.clone(), self.outputs, self.inputs, ts)
    }
}

/// Entry-wise negation.
impl Neg for &TransferFunctionMatrix {
    type Output = TransferFunctionMatrix;
    fn neg(self) -> TransferFunctionMatrix {
        let entries = self.entries.iter().map(|tf| -tf).collect();
        TransferFunctionMatrix::from_entries(entries, self.outputs, self.inputs, self.ts)
    }
}

/// Entry-wise negation.
impl Neg for TransferFunctionMatrix {
    type Output = TransferFunctionMatrix;
    fn neg(self) -> TransferFunctionMatrix {
        -&self
    }
}

macro_rules! tfm_binop {
    ($trait:ident, $method:ident, $try:ident) => {
        impl $trait<&TransferFunctionMatrix> for &TransferFunctionMatrix {
            type Output = TransferFunctionMatrix;
            /// # Panics
            /// On mismatched sizes or sample times, or an overflowing coefficient; use the
            /// `try_` method to get an error instead.
            #[track_caller]
            fn $method(self, rhs: &TransferFunctionMatrix) -> TransferFunctionMatrix {
                match self.$try(rhs) {
                    Ok(v) => v,
                    Err(e) => panic!("{e}"),
                }
            }
        }
        impl $trait<TransferFunctionMatrix> for TransferFunctionMatrix {
            type Output = TransferFunctionMatrix;
            #[track_caller]
            fn $method(self, rhs: TransferFunctionMatrix) -> TransferFunctionMatrix {
                (&self).$method(&rhs)
            }
        }
        impl $trait<&TransferFunctionMatrix> for TransferFunctionMatrix {
            type Output = TransferFunctionMatrix;
            #[track_caller]
            fn $method(self, rhs: &TransferFunctionMatrix) -> TransferFunctionMatrix {
                (&self).$method(rhs)
            }
        }
        impl $trait<TransferFunctionMatrix> for &TransferFunctionMatrix {
            type Output = TransferFunctionMatrix;
            #[track_caller]
            fn $method(self, rhs: TransferFunctionMatrix) -> TransferFunctionMatrix {
                self.$method(&rhs)
            }
        }
    };
}

tfm_binop!(Add, add, try_add);
tfm_binop!(Sub, sub, try_sub);
tfm_binop!(Mul, mul, try_mul);

#[track_caller]
fn scale_or_panic(g: &TransferFunctionMatrix, k: f64) -> TransferFunctionMatrix {
    match g.try_scale(k) {
        Ok(v) => v,
        Err(e) => panic!("{e}"),
    }
}

impl Mul<f64> for &TransferFunctionMatrix {
    type Output = TransferFunctionMatrix;
    /// # Panics
    /// For a non-finite scalar or an overflowing coefficient; use
    /// [`TransferFunctionMatrix::try_scale`] to get an error instead.
    #[track_caller]
    fn mul(self, k: f64) -> TransferFunctionMatrix {
        scale_or_panic(self, k)
    }
}

impl Mul<f64> for TransferFunctionMatrix {
    type Output = TransferFunctionMatrix;
    #[track_caller]
    fn mul(self, k: f64) -> TransferFunctionMatrix {
        scale_or_panic(&self, k)
    }
}

impl Mul<&TransferFunctionMatrix> for f64 {
    type Output = TransferFunctionMatrix;
    #[track_caller]
    fn mul(self, g: &TransferFunctionMatrix) -> TransferFunctionMatrix {
        scale_or_panic(g, self)
    }
}

impl Mul<TransferFunctionMatrix> for f64 {
    type Output = TransferFunctionMatrix;
    #[track_caller]
    fn mul(self, g: TransferFunctionMatrix) -> TransferFunctionMatrix {
        scale_or_panic(&g, self)
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::TransferFunction as Tf;

    fn lag(a: f64) -> Tf {
        Tf::new(&[1.0], &[1.0, a]).unwrap()
    }

    #[test]
    fn operators_match_try_forms() {
        let a = TransferFunctionMatrix::new(vec![vec![lag(1.0), lag(2.0)]]).unwrap();
        let b = TransferFunctionMatrix::new(vec![vec![lag(3.0)], vec![Tf::gain(2.0)]]).unwrap();
        assert_eq!(&a * &b, a.try_mul(&b).unwrap());
        assert_eq!(a.clone() + a.clone(), a.try_add(&a).unwrap());
        assert_eq!(&a - &a, a.try_sub(&a).unwrap());
        assert_eq!(2.0 * &a, a.try_scale(2.0).unwrap());
        assert_eq!(&a * 2.0, 2.0 * a.clone());
        assert_eq!(-(-a.clone()), a);
        // 1/((s+1)(s+3)) + 2/(s+2)
        let p = a.try_mul(&b).unwrap();
        assert!((p.dc_gain()[(0, 0)] - (1.0 / 3.0 + 1.0)).abs() < 1e-15);
    }

    #[test]
    fn static_matrices_adopt_the_sample_time() {
        let d = Tf::new_discrete(&[0.5], &[1.0, -0.5], 0.1).unwrap();
        let g = TransferFunctionMatrix::from(d);
        let k = TransferFunctionMatrix::gain(&nalgebra::dmatrix![2.0], None).unwrap();
        let s = g.try_mul(&k).unwrap();
        assert_eq!(s.sample_time(), Some(0.1));
        assert!(s.rows().flatten().all(|tf| tf.sample_time() == Some(0.1)));
        let c = TransferFunctionMatrix::from(lag(1.0));
        assert_eq!(
            c.try_add(&g),
            Err(Error::SampleTimeMismatch {
                left: None,
                right: Some(0.1)
            })
        );
        let fb = g.feedback(&k, FeedbackSign::Negative).unwrap();
        assert_eq!(fb.sample_time(), Some(0.1));
    }

    #[test]
    fn zero_terms_do_not_grow_the_order() {
        let i = TransferFunctionMatrix::identity(2, None).unwrap();
        let g =
            TransferFunctionMatrix::new(vec![vec![lag(1.0), lag(2.0)], vec![lag(3.0), lag(4.0)]])
                .unwrap();
        let p = i.try_mul(&g).unwrap();
        assert_eq!(p, g);
    }

    #[test]
    fn overflow_and_mismatch_are_errors() {
        let big = TransferFunctionMatrix::from(Tf::new(&[1e300], &[1.0, 1.0]).unwrap());
        assert!(matches!(big.try_scale(1e10), Err(Error::Overflow { .. })));
        let g = TransferFunctionMatrix::identity(2, None).unwrap();
        assert!(matches!(
            g.feedback(
                &TransferFunctionMatrix::identity(3, None).unwrap(),
                FeedbackSign::Negative
            ),
            Err(Error::DimensionMismatch { .. })
        ));
        // I with unity positive feedback: I − I singular
        assert!(matches!(
            g.feedback(&g, FeedbackSign::Positive),
            Err(Error::Singular { .. })
        ));
    }

    #[test]
    #[should_panic(expected = "product of transfer-function matrices")]
    fn operator_panics_on_size_mismatch() {
        let a = TransferFunctionMatrix::zeros(1, 2, None).unwrap();
        let _ = &a * &a;
    }
}
