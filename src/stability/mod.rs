//! Stability analysis: Routh-Hurwitz tables (numeric and parametric) and the root locus.
//!
//! * [`RouthTable`] — the Routh array of a real polynomial with both special cases (ε method,
//!   rows of zeros), the root count per half-plane, an aligned textbook display.
//! * [`is_hurwitz`] — an allocation-free strict stability test for a coefficient slice.
//! * [`stable_gains`], [`loop_stable_gains`] — the exact set of one gain K for which
//!   p₀(s) + K·p₁(s) (or D + K·N for a loop K·G) is Hurwitz, as a union of open intervals.
//! * [`AffinePolynomial`] and [`ParametricRouth`] — several gains: the Routh first column as
//!   rational expressions in the gains, a fast test for a gain vector, one gain's interval with
//!   the others fixed.
//! * [`ultimate_gain`] — Ziegler–Nichols' Ku and Tu from the stable range of K·G.
//! * [`root_locus`](mod@root_locus) — branches of D + K·N over K ≥ 0 and the classical
//!   construction rules (asymptotes, breakaway points, axis crossings, departure angles).
//!
//! ```
//! use kendali::{Polynomial, stability::stable_gains};
//! // Study 4's AVR: s⁴ + 33.5 s³ + 307.5 s² + 775 s + 500 + 500·K_A.
//! let p0 = Polynomial::new(&[1.0, 33.5, 307.5, 775.0, 500.0])?;
//! let p1 = Polynomial::constant(500.0);
//! let set = stable_gains(&p0, &p1)?;
//! assert_eq!(set.intervals().len(), 1);
//! let i = set.intervals()[0];
//! assert!((i.lower + 1.0).abs() < 1e-12 && (i.upper - 12.157217643127645).abs() < 1e-10);
//! # Ok::<(), kendali::Error>(())
//! ```

pub mod multivariate;
pub mod parametric;
pub mod root_locus;
pub use root_locus::{root_locus, RootLocus, RootLocusOptions};
pub mod routh;

pub use multivariate::{MultiPolynomial, RationalExpression};
pub use parametric::{
    loop_stable_gains, stable_gains, ultimate_gain, AffinePolynomial, GainInterval,
    ParametricRouth, StableGainSet, UltimateGain,
};
pub use routh::{is_hurwitz, try_is_hurwitz, RootDistribution, RouthTable};
