//! [`approx`]'s `AbsDiffEq`, `RelativeEq` and `UlpsEq` for the model and gain types, so that
//! `approx::assert_relative_eq!` (re-exported as [`crate::approx`]) compares them.
//!
//! Conventions (each comparison is coefficient- or element-wise, with the tolerance applied
//! to every number as approx does for `f64`):
//! - [`Polynomial`](crate::Polynomial): coefficients in descending powers, the shorter one
//!   padded with leading zeros, so `1e-17·s² + s + 2` is close to `s + 2`.
//! - [`TransferFunction`](crate::TransferFunction): numerator and denominator as polynomials,
//!   after the normalisation every transfer function already has (monic denominator), plus the
//!   sample time (both continuous, or both discrete with close sample times). It compares
//!   representations, not rational functions up to cancellation: `(s + 1)/((s + 1)(s + 2))`
//!   is not close to `1/(s + 2)` — call `minreal` first when that is meant.
//! - [`StateSpace`](crate::StateSpace): the same dimensions, then A, B, C, D element-wise and
//!   the sample time. This is **not** invariant under a change of state coordinates: two
//!   realisations of the same transfer function are generally far apart; compare their
//!   transfer functions (or responses) instead.
//! - [`DelayedTransferFunction`](crate::DelayedTransferFunction): the rational part as above
//!   and the delay.
//! - [`ParallelGains`], [`StandardGains`], [`SeriesGains`], [`Gains`]: each gain; equal
//!   infinities (`Ti = +∞`, no integral action) compare equal; [`Gains`] of different forms
//!   are never close (convert first).
//!
//! ```
//! use approx::assert_relative_eq;
//! use kendali::TransferFunction;
//! let g = TransferFunction::new(&[2.0], &[1.0, 3.0, 2.0])?;
//! let h = TransferFunction::new(&[2.0 + 1e-14], &[1.0, 3.0, 2.0])?;
//! assert_relative_eq!(g, h, max_relative = 1e-12);
//! assert!(approx::relative_ne!(g, h, max_relative = 1e-16));
//! # Ok::<(), kendali::Error>(())
//! ```

use approx::{AbsDiffEq, RelativeEq, UlpsEq};

use crate::control::{Gains, ParallelGains, SeriesGains, StandardGains};

/// `a == b` (equal infinities) or within tolerance.
fn close<T: PartialEq>(a: &T, b: &T, within: impl Fn(&T, &T) -> bool) -> bool {
    a == b || within(a, b)
}

macro_rules! gains_approx {
    ($ty:ident, $($field:ident),+) => {
        /// Each gain within the tolerance (equal infinities are equal).
        impl<T: AbsDiffEq> AbsDiffEq for $ty<T>
        where
            T::Epsilon: Copy,
        {
            type Epsilon = T::Epsilon;

            fn default_epsilon() -> T::Epsilon {
                T::default_epsilon()
            }

            fn abs_diff_eq(&self, other: &Self, epsilon: T::Epsilon) -> bool {
                $(close(&self.$field, &other.$field, |a, b| a.abs_diff_eq(b, epsilon)))&&+
            }
        }

        /// Each gain within the relative tolerance (equal infinities are equal).
        impl<T: RelativeEq> RelativeEq for $ty<T>
        where
            T::Epsilon: Copy,
        {
            fn default_max_relative() -> T::Epsilon {
                T::default_max_relative()
            }

            fn relative_eq(&self, other: &Self, epsilon: T::Epsilon, max_relative: T::Epsilon) -> bool {
                $(close(&self.$field, &other.$field, |a, b| a.relative_eq(b, epsilon, max_relative)))&&+
            }
        }

        /// Each gain within `max_ulps` units in the last place (equal infinities are equal).
        impl<T: UlpsEq> UlpsEq for $ty<T>
        where
            T::Epsilon: Copy,
        {
            fn default_max_ulps() -> u32 {
                T::default_max_ulps()
            }

            fn ulps_eq(&self, other: &Self, epsilon: T::Epsilon, max_ulps: u32) -> bool {
                $(close(&self.$field, &other.$field, |a, b| a.ulps_eq(b, epsilon, max_ulps)))&&+
            }
        }
    };
}

gains_approx!(ParallelGains, kp, ki, kd);
gains_approx!(StandardGains, kp, ti, td);
gains_approx!(SeriesGains, kp, ti, td);

/// The same form and each gain within the tolerance.
impl<T: AbsDiffEq> AbsDiffEq for Gains<T>
where
    T::Epsilon: Copy,
{
    type Epsilon = T::Epsilon;

    fn default_epsilon() -> T::Epsilon {
        T::default_epsilon()
    }

    fn abs_diff_eq(&self, other: &Self, epsilon: T::Epsilon) -> bool {
        match (self, other) {
            (Gains::Parallel(a), Gains::Parallel(b)) => a.abs_diff_eq(b, epsilon),
            (Gains::Standard(a), Gains::Standard(b)) => a.abs_diff_eq(b, epsilon),
            (Gains::Series(a), Gains::Series(b)) => a.abs_diff_eq(b, epsilon),
            _ => false,
        }
    }
}

/// The same form and each gain within the relative tolerance.
impl<T: RelativeEq> RelativeEq for Gains<T>
where
    T::Epsilon: Copy,
{
    fn default_max_relative() -> T::Epsilon {
        T::default_max_relative()
    }

    fn relative_eq(&self, other: &Self, epsilon: T::Epsilon, max_relative: T::Epsilon) -> bool {
        match (self, other) {
            (Gains::Parallel(a), Gains::Parallel(b)) => a.relative_eq(b, epsilon, max_relative),
            (Gains::Standard(a), Gains::Standard(b)) => a.relative_eq(b, epsilon, max_relative),
            (Gains::Series(a), Gains::Series(b)) => a.relative_eq(b, epsilon, max_relative),
            _ => false,
        }
    }
}

/// Model types (feature `std`).
#[cfg(feature = "std")]
mod models {
    use super::*;
    use crate::{DelayedTransferFunction, Polynomial, StateSpace, TransferFunction};

    /// Coefficient pairs of two descending-power lists, the shorter padded with leading zeros.
    fn padded_all(a: &[f64], b: &[f64], f: impl Fn(f64, f64) -> bool) -> bool {
        let n = a.len().max(b.len());
        let at = |c: &[f64], k: usize| {
            let pad = n - c.len();
            if k < pad {
                0.0
            } else {
                c[k - pad]
            }
        };
        (0..n).all(|k| f(at(a, k), at(b, k)))
    }

    fn sample_times(a: Option<f64>, b: Option<f64>, f: impl Fn(f64, f64) -> bool) -> bool {
        match (a, b) {
            (None, None) => true,
            (Some(x), Some(y)) => f(x, y),
            _ => false,
        }
    }

    macro_rules! model_approx {
        ($ty:ty, |$a:ident, $b:ident, $f:ident| $body:expr) => {
            /// Coefficient- or element-wise, each number within `epsilon`; see
            /// [Comparing models with `approx`](crate#comparing-models-with-approx).
            impl AbsDiffEq for $ty {
                type Epsilon = f64;

                fn default_epsilon() -> f64 {
                    f64::EPSILON
                }

                fn abs_diff_eq(&self, other: &Self, epsilon: f64) -> bool {
                    let ($a, $b) = (self, other);
                    let $f = |x: f64, y: f64| close(&x, &y, |x, y| x.abs_diff_eq(y, epsilon));
                    $body
                }
            }

            /// Coefficient- or element-wise, each number with `relative_eq`; see
            /// [Comparing models with `approx`](crate#comparing-models-with-approx).
            impl RelativeEq for $ty {
                fn default_max_relative() -> f64 {
                    f64::EPSILON
                }

                fn relative_eq(&self, other: &Self, epsilon: f64, max_relative: f64) -> bool {
                    let ($a, $b) = (self, other);
                    let $f = |x: f64, y: f64| {
                        close(&x, &y, |x, y| x.relative_eq(y, epsilon, max_relative))
                    };
                    $body
                }
            }

            /// Coefficient- or element-wise, each number with `ulps_eq`; see
            /// [Comparing models with `approx`](crate#comparing-models-with-approx).
            impl UlpsEq for $ty {
                fn default_max_ulps() -> u32 {
                    4
                }

                fn ulps_eq(&self, other: &Self, epsilon: f64, max_ulps: u32) -> bool {
                    let ($a, $b) = (self, other);
                    let $f = |x: f64, y: f64| close(&x, &y, |x, y| x.ulps_eq(y, epsilon, max_ulps));
                    $body
                }
            }
        };
    }

    model_approx!(Polynomial, |a, b, f| padded_all(a.coeffs(), b.coeffs(), f));

    model_approx!(TransferFunction, |a, b, f| {
        padded_all(a.num().coeffs(), b.num().coeffs(), f)
            && padded_all(a.den().coeffs(), b.den().coeffs(), f)
            && sample_times(a.sample_time(), b.sample_time(), f)
    });

    model_approx!(DelayedTransferFunction, |a, b, f| {
        let (g, h) = (a.rational(), b.rational());
        padded_all(g.num().coeffs(), h.num().coeffs(), f)
            && padded_all(g.den().coeffs(), h.den().coeffs(), f)
            && sample_times(g.sample_time(), h.sample_time(), f)
            && f(a.delay(), b.delay())
    });

    model_approx!(StateSpace, |a, b, f| {
        let same = |x: &nalgebra::DMatrix<f64>, y: &nalgebra::DMatrix<f64>| {
            x.shape() == y.shape() && x.iter().zip(y.iter()).all(|(&p, &q)| f(p, q))
        };
        same(a.a(), b.a())
            && same(a.b(), b.b())
            && same(a.c(), b.c())
            && same(a.d(), b.d())
            && sample_times(a.sample_time(), b.sample_time(), f)
    });
}
