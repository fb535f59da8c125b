//! Conversions between state space and transfer functions.

use nalgebra::DMatrix;

use super::StateSpace;
use crate::linalg::eigenvalues;
use crate::{Polynomial, Result, TransferFunction};

impl StateSpace {
    /// A realisation of a proper transfer function in controllable canonical form (MATLAB's
    /// `tf2ss` convention): for G = (b₀sⁿ + … + bₙ)/(sⁿ + a₁sⁿ⁻¹ + … + aₙ),
    /// A has first row [−a₁ … −aₙ] and ones on the subdiagonal, B = e₁,
    /// C = [b₁ − a₁b₀, …, bₙ − aₙb₀], D = b₀.
    ///
    /// # Errors
    /// [`Error::Improper`](crate::Error::Improper) for an improper transfer function;
    /// [`Error::Overflow`](crate::Error::Overflow) when an entry of C = bₖ − aₖ·b₀ exceeds
    /// f64.
    pub fn from_transfer_function(tf: &TransferFunction) -> Result<Self> {
        tf.require_proper("conversion to state space")?;
        let den = tf.den().coeffs();
        let n = den.len() - 1;
        let mut b = vec![0.0; n + 1];
        let num = tf.num().coeffs();
        b[n + 1 - num.len()..].copy_from_slice(num);
        let d0 = b[0];
        let mut a = DMatrix::zeros(n, n);
        for j in 0..n {
            a[(0, j)] = -den[j + 1];
        }
        for i in 1..n {
            a[(i, i - 1)] = 1.0;
        }
        let mut bm = DMatrix::zeros(n, 1);
        if n > 0 {
            bm[(0, 0)] = 1.0;
        }
        let c = DMatrix::from_fn(1, n, |_, j| b[j + 1] - den[j + 1] * d0);
        if c.iter().any(|v| !v.is_finite()) {
            return Err(crate::Error::Overflow {
                what: "output matrix C of the state-space realisation",
            });
        }
        let d = DMatrix::from_element(1, 1, d0);
        Ok(Self::from_parts(a, bm, c, d, tf.sample_time()))
    }

    /// The transfer function from input `input` to output `output`.
    ///
    /// # Method
    /// The denominator is det(sI − A) from the eigenvalues of A; the numerator uses
    /// c·adj(sI − A)·b = det(sI − A + b·c) − det(sI − A), i.e.
    /// N = det(sI − (A − b·c)) + (d − 1)·det(sI − A), both characteristic polynomials from
    /// balanced eigenvalues. Numerator coefficients above the true relative degree (known
    /// from the Markov parameters c·Aᵏ·b) are cancellation noise and are set to exactly zero,
    /// so no spurious far-away zeros appear. The result is not reduced: use
    /// [`TransferFunction::minreal`] to cancel uncontrollable or unobservable modes.
    ///
    /// # Accuracy
    /// The denominator is accurate to a few ulps of its coefficients. The numerator is a
    /// difference of two characteristic polynomials, so its coefficients carry an absolute error
    /// of a few ulps of the *denominator's* largest coefficient: small numerator coefficients of
    /// a system with large denominator coefficients (high order, fast poles) are correspondingly
    /// less accurate. MATLAB's and scipy's `ss2tf` use the same formula. Measured on modal
    /// models up to order 20 (`tests/high_order.rs`): the result's frequency response matches
    /// the state-space model to 1e-11 and no spurious zeros appear, but roots recomputed from
    /// the coefficients are only as good as the polynomial's conditioning — for poles
    /// −1, −2, …, −16 they move by 7e-7 (5e-4 at order 20), while [`StateSpace::poles`] stays
    /// exact. Beyond order ~10 keep models in state-space form when poles or zeros matter.
    ///
    /// # Errors
    /// [`Error::IndexOutOfRange`](crate::Error::IndexOutOfRange) for a bad index.
    ///
    /// # Examples
    /// ```
    /// use kendali::StateSpace;
    /// use nalgebra::dmatrix;
    /// let ss = StateSpace::new(dmatrix![0.0, 1.0; -2.0, -3.0], dmatrix![0.0; 1.0],
    ///                          dmatrix![1.0, 0.0], dmatrix![0.0])?;
    /// let g = ss.to_transfer_function(0, 0)?;
    /// assert_eq!(g.num().coeffs(), &[1.0]);
    /// assert!((g.den().coeffs()[1] - 3.0).abs() < 1e-14 && (g.den().coeffs()[2] - 2.0).abs() < 1e-14);
    /// # Ok::<(), kendali::Error>(())
    /// ```
    pub fn to_transfer_function(&self, output: usize, input: usize) -> Result<TransferFunction> {
        self.check_io(output, input)?;
        let n = self.states();
        let d = self.d[(output, input)];
        let ts = self.ts;
        if n == 0 {
            return TransferFunction::from_polynomials(
                Polynomial::constant(d),
                Polynomial::constant(1.0),
                ts,
            );
        }
        let b = self.b.column(input).into_owned();
        let c = self.c.row(output).into_owned();
        let den = char_poly(&self.a)?;
        let abc = &self.a - &b * &c;
        if abc.iter().any(|v| !v.is_finite()) {
            return Err(crate::Error::Overflow {
                what: "A − b·c in the state-space to transfer-function conversion",
            });
        }
        let p2 = char_poly(&abc)?;
        let mut num: Vec<f64> = p2
            .coeffs()
            .iter()
            .zip(den.coeffs())
            .map(|(x, y)| x + (d - 1.0) * y)
            .collect();
        // Exact leading structure from the Markov parameters:
        // N = d·D(s) + (c·b)·sⁿ⁻¹ + (c·A·b + a₁·c·b)·sⁿ⁻² + …; up to the relative degree the
        // coefficients are d·aₖ exactly, and the first non-zero Markov parameter adds to it.
        let dc = den.coeffs();
        num[0] = d;
        // Rounding-error bound of c·Aᵏ⁻¹·b: a few ulps of |c|·|A|ᵏ⁻¹·|b| (entrywise absolute
        // values), so structurally zero Markov parameters are recognised exactly.
        let abs_a = self.a.abs();
        let abs_c = c.abs();
        let mut ak_b = b.clone();
        let mut bound_v = b.abs();
        for k in 1..=n {
            let markov = (&c * &ak_b)[(0, 0)];
            let bound = (&abs_c * &bound_v)[(0, 0)];
            if markov.abs() > 16.0 * (n as f64) * f64::EPSILON * bound {
                num[k] = d * dc[k] + markov;
                break;
            }
            num[k] = d * dc[k];
            ak_b = &self.a * ak_b;
            bound_v = &abs_a * bound_v;
        }
        if num.iter().any(|v| !v.is_finite()) {
            return Err(crate::Error::Overflow {
                what: "numerator of the transfer function from state space",
            });
        }
        TransferFunction::from_polynomials(Polynomial::from_vec_unchecked(num), den, ts)
    }

    /// The transfer function of a single-input single-output model.
    ///
    /// # Errors
    /// [`Error::DimensionMismatch`](crate::Error::DimensionMismatch) for a MIMO model (use
    /// [`StateSpace::to_transfer_function`] with indices).
    pub fn to_siso_transfer_function(&self) -> Result<TransferFunction> {
        if self.inputs() != 1 || self.outputs() != 1 {
            return Err(crate::Error::DimensionMismatch {
                what: "a SISO model (outputs, inputs)",
                expected: (1, 1),
                found: (self.outputs(), self.inputs()),
            });
        }
        self.to_transfer_function(0, 0)
    }
}

/// det(sI − M) from the balanced eigenvalues of M.
pub(crate) fn char_poly(m: &DMatrix<f64>) -> Result<Polynomial> {
    Polynomial::from_roots(&eigenvalues(m)?)
}

impl TryFrom<&TransferFunction> for StateSpace {
    type Error = crate::Error;
    fn try_from(tf: &TransferFunction) -> Result<Self> {
        StateSpace::from_transfer_function(tf)
    }
}

impl TransferFunction {
    /// The controllable-canonical state-space realisation; see
    /// [`StateSpace::from_transfer_function`].
    ///
    /// # Errors
    /// [`Error::Improper`](crate::Error::Improper) for an improper transfer function.
    pub fn to_state_space(&self) -> Result<StateSpace> {
        StateSpace::from_transfer_function(self)
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn relative_degree_two_has_no_spurious_zero() {
        let g = TransferFunction::new(&[3.0], &[1.0, 6.0, 11.0, 6.0]).unwrap();
        let ss = StateSpace::from_transfer_function(&g).unwrap();
        let back = ss.to_transfer_function(0, 0).unwrap();
        assert_eq!(back.num().degree(), 0);
        assert!((back.num().coeffs()[0] - 3.0).abs() < 1e-12);
    }

    #[test]
    fn biproper_round_trip() {
        let g = TransferFunction::new(&[2.0, 1.0, 5.0], &[1.0, 0.5, 3.0]).unwrap();
        let back = g
            .to_state_space()
            .unwrap()
            .to_transfer_function(0, 0)
            .unwrap();
        for (x, y) in back.num().coeffs().iter().zip(g.num().coeffs()) {
            assert!((x - y).abs() < 1e-12, "{back}");
        }
    }

    #[test]
    fn improper_is_an_error() {
        let pid = TransferFunction::new(&[1.0, 2.0, 1.0], &[1.0, 0.0]).unwrap();
        assert!(matches!(
            pid.to_state_space(),
            Err(crate::Error::Improper { .. })
        ));
    }
}
