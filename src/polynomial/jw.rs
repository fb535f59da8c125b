//! Splitting P(jω) into real polynomials in ω.

use super::Polynomial;

/// P(jω) = R(ω) + j·I(ω): the real and imaginary parts as real polynomials in ω.
pub(crate) fn jw_parts(p: &Polynomial) -> (Polynomial, Polynomial) {
    let n = p.degree();
    let mut re = vec![0.0; n + 1];
    let mut im = vec![0.0; n + 1];
    for k in 0..=n {
        let a = p.coeff(k);
        let idx = n - k;
        match k % 4 {
            0 => re[idx] = a,
            1 => im[idx] = a,
            2 => re[idx] = -a,
            _ => im[idx] = -a,
        }
    }
    (
        Polynomial::from_vec_unchecked(re),
        Polynomial::from_vec_unchecked(im),
    )
}

/// |P(jω)|² as a polynomial in ω.
///
/// # Errors
/// [`crate::Error::Overflow`] when a coefficient exceeds f64.
pub(crate) fn jw_abs2(p: &Polynomial) -> crate::Result<Polynomial> {
    let (r, i) = jw_parts(p);
    r.try_mul(&r)?.try_add(&i.try_mul(&i)?)
}

/// P(jω) = E(ω²) + jω·O(ω²): the even and odd parts of P on the imaginary axis as
/// polynomials in x = ω² (half the length of [`jw_parts`]'s, so products of them cost a
/// quarter).
pub(crate) struct JwSplit {
    /// E, with P(jω)'s real part E(ω²).
    pub(crate) even: Polynomial,
    /// O, with P(jω)'s imaginary part ω·O(ω²).
    pub(crate) odd: Polynomial,
}

impl JwSplit {
    /// The split of `p`: s^{2i} → (−1)^i·x^i into E and s^{2i+1} → (−1)^i·x^i into O.
    pub(crate) fn of(p: &Polynomial) -> JwSplit {
        let n = p.degree();
        let sign = |i: usize| if i.is_multiple_of(2) { 1.0 } else { -1.0 };
        let even: Vec<f64> = (0..=n / 2)
            .rev()
            .map(|i| sign(i) * p.coeff(2 * i))
            .collect();
        let odd: Vec<f64> = (0..=n / 2)
            .rev()
            .map(|i| sign(i) * p.coeff(2 * i + 1))
            .collect();
        JwSplit {
            even: Polynomial::from_vec_unchecked(even),
            odd: Polynomial::from_vec_unchecked(odd),
        }
    }

    /// |P(jω)|² = E² + x·O² in x = ω².
    ///
    /// # Errors
    /// [`crate::Error::Overflow`] when a coefficient exceeds f64.
    pub(crate) fn abs2(&self) -> crate::Result<Polynomial> {
        self.even
            .try_mul(&self.even)?
            .try_add(&times_x(&self.odd.try_mul(&self.odd)?))
    }

    /// Re(P·conj Q)(jω) = E_P·E_Q + x·O_P·O_Q in x = ω².
    ///
    /// # Errors
    /// As [`JwSplit::abs2`].
    pub(crate) fn re_times_conj(&self, q: &JwSplit) -> crate::Result<Polynomial> {
        self.even
            .try_mul(&q.even)?
            .try_add(&times_x(&self.odd.try_mul(&q.odd)?))
    }

    /// Im(P·conj Q)(jω) / ω = O_P·E_Q − E_P·O_Q in x = ω².
    ///
    /// # Errors
    /// As [`JwSplit::abs2`].
    pub(crate) fn im_times_conj_over_omega(&self, q: &JwSplit) -> crate::Result<Polynomial> {
        self.odd
            .try_mul(&q.even)?
            .try_sub(&self.even.try_mul(&q.odd)?)
    }
}

/// x·p(x).
fn times_x(p: &Polynomial) -> Polynomial {
    if p.is_zero() {
        return p.clone();
    }
    let mut c = p.coeffs().to_vec();
    c.push(0.0);
    Polynomial::from_vec_unchecked(c)
}
