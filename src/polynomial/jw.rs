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
