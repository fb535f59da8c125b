//! Number formatting shared by the `Display` impls of the result types: one rule everywhere,
//! and public so that a program prints its own numbers, poles and zeros the same way.
//!
//! A real number prints with 6 significant digits, in scientific notation outside
//! 1e-4 ≤ |x| < 1e6, and never as "-0". A complex number prints as `a + bj` / `a − bj`
//! (`a` alone when real), and a list of roots pairs conjugates as `a ± bj`. Everything writes
//! into the formatter, so the rule also serves the `no_std` controllers.
//!
//! ```
//! use kendali::format::{Num, Roots};
//! use kendali::TransferFunction;
//! let g = TransferFunction::new(&[1.0], &[1.0, 2.0, 5.0])?; // poles −1 ± 2j
//! assert_eq!(Roots(&g.poles()?).to_string(), "-1.00000 ± 2.00000j");
//! assert_eq!(format!("{}", Num(-0.0)), "0");
//! # Ok::<(), kendali::Error>(())
//! ```

use core::fmt;

/// A real number by the crate's rule (see the [module docs](self)).
///
/// ```
/// use kendali::format::Num;
/// assert_eq!(Num(1234.5678).to_string(), "1234.57");
/// assert_eq!(Num(2.5e-7).to_string(), "2.50000e-7");
/// assert_eq!(Num(f64::INFINITY).to_string(), "∞");
/// ```
#[derive(Clone, Copy, Debug)]
pub struct Num(pub f64);

impl fmt::Display for Num {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        let x = self.0;
        if x == 0.0 {
            return f.write_str("0");
        }
        if x.is_nan() {
            return f.write_str("NaN");
        }
        if x.is_infinite() {
            return f.write_str(if x > 0.0 { "∞" } else { "-∞" });
        }
        let a = x.abs();
        if (1e-4..1e6).contains(&a) {
            let digits = (5 - num_traits::Float::floor(num_traits::Float::log10(a)) as i32)
                .clamp(0, 10) as usize;
            write!(f, "{x:.digits$}")
        } else {
            write!(f, "{x:.5e}")
        }
    }
}

/// A complex number `a + bj` (`a` when the imaginary part is zero, `bj` when the real part is).
///
/// ```
/// use kendali::format::Cplx;
/// use kendali::num_complex::Complex64;
/// assert_eq!(Cplx(Complex64::new(-0.5, -3.0)).to_string(), "-0.500000 - 3.00000j");
/// ```
#[cfg(feature = "std")]
#[derive(Clone, Copy, Debug)]
pub struct Cplx(pub num_complex::Complex64);

#[cfg(feature = "std")]
impl fmt::Display for Cplx {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        let z = self.0;
        if z.im == 0.0 {
            return write!(f, "{}", Num(z.re));
        }
        if z.re == 0.0 {
            return write!(f, "{}j", Num(z.im));
        }
        let sign = if z.im < 0.0 { '-' } else { '+' };
        write!(f, "{} {sign} {}j", Num(z.re), Num(z.im.abs()))
    }
}

/// Roots as a comma-separated list, each conjugate pair once as `a ± bj` (in the order of the
/// member with positive imaginary part, or of the first met); `none` for an empty list.
/// Two roots pair when one is the conjugate of the other to within 1e-12 relative.
///
/// ```
/// use kendali::format::Roots;
/// use kendali::num_complex::Complex64 as C;
/// let r = [C::new(-2.0, 0.0), C::new(0.0, 1.0), C::new(0.0, -1.0)];
/// assert_eq!(Roots(&r).to_string(), "-2.00000, ±1.00000j");
/// assert_eq!(Roots(&[]).to_string(), "none");
/// ```
#[cfg(feature = "std")]
#[derive(Clone, Copy, Debug)]
pub struct Roots<'a>(pub &'a [num_complex::Complex64]);

#[cfg(feature = "std")]
impl fmt::Display for Roots<'_> {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        let r = self.0;
        if r.is_empty() {
            return f.write_str("none");
        }
        let mut used = vec![false; r.len()];
        let mut first = true;
        for i in 0..r.len() {
            if used[i] {
                continue;
            }
            used[i] = true;
            if !first {
                f.write_str(", ")?;
            }
            first = false;
            let z = r[i];
            if z.im == 0.0 {
                write!(f, "{}", Num(z.re))?;
                continue;
            }
            // the conjugate partner: the nearest unused root to conj(z)
            let partner = (i + 1..r.len())
                .filter(|&j| !used[j])
                .min_by(|&a, &b| {
                    let (da, db) = ((r[a] - z.conj()).norm(), (r[b] - z.conj()).norm());
                    da.total_cmp(&db)
                })
                .filter(|&j| (r[j] - z.conj()).norm() <= 1e-12 * z.norm().max(1.0));
            match partner {
                Some(j) => {
                    used[j] = true;
                    if z.re == 0.0 {
                        write!(f, "±{}j", Num(z.im.abs()))?;
                    } else {
                        write!(f, "{} ± {}j", Num(z.re), Num(z.im.abs()))?;
                    }
                }
                None => write!(f, "{}", Cplx(z))?,
            }
        }
        Ok(())
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn numbers_follow_one_rule() {
        let s = |x: f64| Num(x).to_string();
        assert_eq!(s(0.0), "0");
        assert_eq!(s(-0.0), "0");
        assert_eq!(s(16.303), "16.3030");
        assert_eq!(s(-2.5), "-2.50000");
        assert_eq!(s(1.5e-7), "1.50000e-7");
        assert_eq!(s(2e6), "2.00000e6");
        assert_eq!(s(f64::INFINITY), "∞");
        assert_eq!(s(f64::NAN), "NaN");
    }

    #[cfg(feature = "std")]
    #[test]
    fn complex_and_roots() {
        use num_complex::Complex64 as C;
        assert_eq!(Cplx(C::new(-1.0, 2.0)).to_string(), "-1.00000 + 2.00000j");
        assert_eq!(Cplx(C::new(-1.0, -2.0)).to_string(), "-1.00000 - 2.00000j");
        assert_eq!(Cplx(C::new(3.0, 0.0)).to_string(), "3.00000");
        let r = [C::new(-1.0, 2.0), C::new(-3.0, 0.0), C::new(-1.0, -2.0)];
        assert_eq!(Roots(&r).to_string(), "-1.00000 ± 2.00000j, -3.00000");
        assert_eq!(
            Roots(&[C::new(0.0, -1.0), C::new(0.0, 1.0)]).to_string(),
            "±1.00000j"
        );
        assert_eq!(Roots(&[]).to_string(), "none");
    }
}
