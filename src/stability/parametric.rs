//! Routh-Hurwitz with parameters: the exact stable set of one gain, and the Routh first column
//! as rational expressions in several gains.
//!
//! # Formula
//! The Routh first column of p(s) = aₙsⁿ + … + a₀ is
//!
//! ```text
//! aₙ,  Δ₁,  Δ₂/Δ₁,  Δ₃/Δ₂,  …,  Δₙ/Δₙ₋₁ = a₀
//! ```
//!
//! where Δₖ is the k-th leading principal minor of the Hurwitz matrix Hᵢⱼ = aₙ₋₍₂ⱼ₋ᵢ₎
//! (1-based, a_m = 0 outside 0..=n) — Gantmacher, *The Theory of Matrices* II, ch. XV. When the
//! coefficients are affine in gains the minors Δₖ are polynomials in the gains (computed
//! exactly here by cofactor expansion over column subsets), so the entries are rational
//! expressions. p is Hurwitz iff aₙ and every Δₖ have the same strict sign.
//!
//! # One gain
//! For p(s, K) = p₀(s) + K·p₁(s) the stable set is a union of open intervals whose ends are
//! among the real roots of aₙ(K) and of Δ₁(K) … Δₙ(K) (a stability boundary is a root
//! crossing the imaginary axis — Δₙ₋₁ = 0 for a pair ±jω, a₀ = 0 for s = 0 — or a root
//! escaping through infinity, aₙ = 0). Every candidate interval is then verified at an interior
//! point with the numeric test [`is_hurwitz`], and a candidate end where p is itself stable is
//! merged away. Ends are roots of polynomials in K found by the crate's root finder with Newton
//! polishing: about 1e-12 relative for simple roots.
//!
//! ```
//! use kendali::{Polynomial, stability::stable_gains};
//! // s³ + 3s² + 3s + 1 + K: stable for −1 < K < 8.
//! let set = stable_gains(&Polynomial::new(&[1.0, 3.0, 3.0, 1.0])?, &Polynomial::constant(1.0))?;
//! let i = set.intervals()[0];
//! assert!((i.lower + 1.0).abs() < 1e-12 && (i.upper - 8.0).abs() < 1e-12);
//! assert!(set.contains(0.0) && !set.contains(8.5));
//! # Ok::<(), kendali::Error>(())
//! ```

use core::fmt;

use super::multivariate::{MultiPolynomial, RationalExpression};
use super::routh::is_hurwitz;
use crate::polynomial::real_roots;
use crate::{Error, Polynomial, Result, TransferFunction};

/// An open interval (lower, upper) of a gain; the ends may be ±∞.
///
/// ```
/// use kendali::stability::GainInterval;
/// let i = GainInterval { lower: -1.0, upper: f64::INFINITY };
/// assert!(i.contains(1e9) && !i.contains(-1.0));
/// ```
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct GainInterval {
    /// Lower end (excluded), possibly −∞.
    pub lower: f64,
    /// Upper end (excluded), possibly +∞.
    pub upper: f64,
}

impl GainInterval {
    /// True when `lower < k < upper`.
    #[must_use]
    pub fn contains(&self, k: f64) -> bool {
        self.lower < k && k < self.upper
    }
}

/// The set of gains for which a characteristic polynomial is Hurwitz: disjoint open intervals
/// in increasing order.
#[derive(Clone, Debug, PartialEq)]
pub struct StableGainSet {
    intervals: Vec<GainInterval>,
}

impl StableGainSet {
    /// The intervals, in increasing order (empty when no gain stabilises).
    #[must_use]
    pub fn intervals(&self) -> &[GainInterval] {
        &self.intervals
    }

    /// True when `k` is in one of the intervals.
    ///
    /// ```
    /// use kendali::{Polynomial, stability::stable_gains};
    /// // s² + K·(s + 1): stable for every K > 0.
    /// let set = stable_gains(&Polynomial::new(&[1.0, 0.0, 0.0])?, &Polynomial::new(&[1.0, 1.0])?)?;
    /// assert!(set.contains(1e-6) && set.contains(1e6) && !set.contains(0.0));
    /// # Ok::<(), kendali::Error>(())
    /// ```
    #[must_use]
    pub fn contains(&self, k: f64) -> bool {
        self.intervals.iter().any(|i| i.contains(k))
    }

    /// True when no gain stabilises.
    #[must_use]
    pub fn is_empty(&self) -> bool {
        self.intervals.is_empty()
    }
}

/// Intervals joined by ∪ (∅ when empty); a precision applies to every endpoint:
/// `format!("{set:.3}")` gives `(-1.000, 12.157)`.
///
/// ```
/// use kendali::{stability::stable_gains, Polynomial};
/// let den = Polynomial::new(&[1.0, 33.5, 307.5, 775.0, 500.0])?; // the AVR of study 4
/// let set = stable_gains(&den, &Polynomial::constant(500.0))?;
/// assert_eq!(format!("{set:.3}"), "(-1.000, 12.157)");
/// # Ok::<(), kendali::Error>(())
/// ```
impl fmt::Display for StableGainSet {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        if self.intervals.is_empty() {
            return f.write_str("∅");
        }
        let parts: Vec<String> = self
            .intervals
            .iter()
            .map(|i| match f.precision() {
                Some(p) => format!("({:.p$}, {:.p$})", i.lower, i.upper),
                None => format!("({}, {})", i.lower, i.upper),
            })
            .collect();
        f.write_str(&parts.join(" ∪ "))
    }
}

/// Hurwitz leading principal minors Δ₁ … Δₙ of a polynomial whose coefficients (descending,
/// aₙ first) are multivariate polynomials.
pub(crate) fn hurwitz_minors(a: &[MultiPolynomial]) -> Vec<MultiPolynomial> {
    let n = a.len() - 1;
    let nvars = a[0].nvars();
    let coef = |m: isize| -> Option<&MultiPolynomial> {
        // coefficient of s^m
        if m < 0 || m > n as isize {
            None
        } else {
            Some(&a[n - m as usize])
        }
    };
    (1..=n)
        .map(|k| {
            // entry (i, j), 0-based: a_{n − (2(j+1) − (i+1))} = a_{n − 2j + i − 1}
            let entry = |i: usize, j: usize| coef(n as isize - 2 * j as isize + i as isize - 1);
            let full = (1usize << k) - 1;
            let mut g: Vec<Option<MultiPolynomial>> = vec![None; full + 1];
            g[0] = Some(MultiPolynomial::constant(nvars, 1.0));
            // Masks in order of popcount; row = k − popcount.
            for mask in 1..=full {
                let m = mask.count_ones() as usize;
                let row = k - m;
                let mut acc: Option<MultiPolynomial> = None;
                let mut pos = 0usize;
                for c in 0..k {
                    if mask & (1 << c) == 0 {
                        continue;
                    }
                    let sign = if pos.is_multiple_of(2) { 1.0 } else { -1.0 };
                    pos += 1;
                    let Some(e) = entry(row, c) else { continue };
                    if e.is_zero() {
                        continue;
                    }
                    let Some(sub) = &g[mask & !(1 << c)] else {
                        continue;
                    };
                    let t = (e * sub).scale(sign);
                    acc = Some(match acc {
                        None => t,
                        Some(x) => &x + &t,
                    });
                }
                g[mask] = acc.filter(|p| !p.is_zero());
            }
            g[full]
                .take()
                .unwrap_or_else(|| MultiPolynomial::zero(nvars))
        })
        .collect()
}

/// The stable set of K for p₀ + K·p₁ from the candidate ends and a stability oracle.
fn assemble(mut cand: Vec<f64>, stable: &dyn Fn(f64) -> bool) -> StableGainSet {
    cand.retain(|x| x.is_finite());
    cand.sort_by(f64::total_cmp);
    cand.dedup_by(|a, b| (*a - *b).abs() <= 1e-13 * a.abs().max(b.abs()).max(1e-300));
    let mut ends = vec![f64::NEG_INFINITY];
    ends.extend_from_slice(&cand);
    ends.push(f64::INFINITY);
    let mut out: Vec<GainInterval> = Vec::new();
    for w in ends.windows(2) {
        let (lo, hi) = (w[0], w[1]);
        let probe = match (lo.is_finite(), hi.is_finite()) {
            (true, true) => 0.5 * (lo + hi),
            (false, true) => hi - hi.abs().max(1.0),
            (true, false) => lo + lo.abs().max(1.0),
            (false, false) => 0.0,
        };
        if !stable(probe) {
            continue;
        }
        if let Some(last) = out.last_mut() {
            if last.upper == lo && stable(lo) {
                last.upper = hi;
                continue;
            }
        }
        out.push(GainInterval {
            lower: lo,
            upper: hi,
        });
    }
    StableGainSet { intervals: out }
}

/// The exact set of K for which p₀(s) + K·p₁(s) has every root in the open left half-plane.
/// See the [module documentation](self) for the method.
///
/// # Errors
/// [`Error::ZeroPolynomial`] if both are zero; [`Error::MethodNotApplicable`] above degree 20
/// (the exact minors grow as 2ⁿ).
///
/// # Examples
/// ```
/// use kendali::{Polynomial, stability::stable_gains};
/// // (s − 1)(s + 2) + K(s + 3) = s² + (1 + K)s + 3K − 2: stable for K > 2/3.
/// let set = stable_gains(&Polynomial::new(&[1.0, 1.0, -2.0])?, &Polynomial::new(&[1.0, 3.0])?)?;
/// assert_eq!(set.intervals().len(), 1);
/// assert!((set.intervals()[0].lower - 2.0 / 3.0).abs() < 1e-15);
/// assert_eq!(set.intervals()[0].upper, f64::INFINITY);
/// # Ok::<(), kendali::Error>(())
/// ```
pub fn stable_gains(p0: &Polynomial, p1: &Polynomial) -> Result<StableGainSet> {
    if p0.is_zero() && p1.is_zero() {
        return Err(Error::ZeroPolynomial {
            what: "characteristic polynomial p0 + K p1",
        });
    }
    let n = p0.degree().max(p1.degree());
    if n > 20 {
        return Err(Error::MethodNotApplicable {
            method: "exact parametric Routh-Hurwitz",
            reason: "degree above 20: sweep the gain with RouthTable instead",
        });
    }
    let coeff_at = |k: f64, out: &mut [f64]| {
        for (m, o) in out.iter_mut().enumerate() {
            let power = n - m;
            *o = p0.coeff(power) + k * p1.coeff(power);
        }
    };
    let a: Vec<MultiPolynomial> = (0..=n)
        .rev()
        .map(|m| MultiPolynomial::affine(p0.coeff(m), &[p1.coeff(m)]))
        .collect();
    let mut cand = Vec::new();
    let lead = a[0].univariate(0, &[0.0]);
    cand.extend(real_roots(&lead)?);
    for d in hurwitz_minors(&a) {
        let u = d.univariate(0, &[0.0]);
        if !u.is_zero() {
            cand.extend(real_roots(&u)?);
        }
    }
    let stable = |k: f64| {
        let mut b = vec![0.0; n + 1];
        coeff_at(k, &mut b);
        is_hurwitz(&b)
    };
    Ok(assemble(cand, &stable))
}

/// The stable set of K ∈ ℝ for the unity negative-feedback loop K·G(s): roots of D + K·N.
///
/// # Errors
/// [`Error::WrongTimeDomain`] for a discrete-time G; as [`stable_gains`].
///
/// ```
/// use kendali::{TransferFunction, stability::loop_stable_gains};
/// let g = TransferFunction::new(&[1.0], &[1.0, 3.0, 3.0, 1.0])?; // 1/(s + 1)³
/// let set = loop_stable_gains(&g)?;
/// assert!((set.intervals()[0].upper - 8.0).abs() < 1e-12);
/// # Ok::<(), kendali::Error>(())
/// ```
pub fn loop_stable_gains(g: &TransferFunction) -> Result<StableGainSet> {
    if g.is_discrete() {
        return Err(Error::WrongTimeDomain {
            operation: "loop_stable_gains",
            needed: "continuous",
        });
    }
    stable_gains(g.den(), g.num())
}

/// Ziegler–Nichols' ultimate gain and period of a loop K·G(s).
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct UltimateGain {
    /// Ku: the gain at which the closed loop first becomes marginally stable with a pair of
    /// imaginary-axis poles ±jωu.
    pub gain: f64,
    /// ωu in rad/s.
    pub frequency: f64,
    /// Tu = 2π/ωu in seconds.
    pub period: f64,
}

/// The ultimate gain Ku, frequency ωu and period Tu of K·G(s): the smallest positive end of a
/// stable interval of K (from [`loop_stable_gains`]) at which the closed-loop poles cross the
/// imaginary axis at ±jωu with ωu > 0.
///
/// # Errors
/// [`Error::MethodNotApplicable`] when no positive gain leads to an oscillatory boundary (e.g.
/// a first-order plant); as [`loop_stable_gains`].
///
/// ```
/// use kendali::{TransferFunction, stability::ultimate_gain};
/// let g = TransferFunction::new(&[1.0], &[1.0, 3.0, 3.0, 1.0])?; // (s+1)³ + 8 = 0 at s = ±j√3
/// let u = ultimate_gain(&g)?;
/// assert!((u.gain - 8.0).abs() < 1e-12 && (u.frequency - 3f64.sqrt()).abs() < 1e-12);
/// assert!((u.period - 2.0 * std::f64::consts::PI / 3f64.sqrt()).abs() < 1e-12);
/// # Ok::<(), kendali::Error>(())
/// ```
pub fn ultimate_gain(g: &TransferFunction) -> Result<UltimateGain> {
    let set = loop_stable_gains(g)?;
    for i in set.intervals() {
        let k = i.upper;
        if !(k.is_finite() && k > 0.0) {
            continue;
        }
        let p = g.den().try_add(&g.num().try_scale(k)?)?;
        if let Some(w) = crossing_frequency(&p)? {
            return Ok(UltimateGain {
                gain: k,
                frequency: w,
                period: 2.0 * core::f64::consts::PI / w,
            });
        }
    }
    Err(Error::MethodNotApplicable {
        method: "ultimate gain",
        reason: "no positive gain puts a pair of closed-loop poles on the imaginary axis",
    })
}

/// The ω > 0 of a root pair ±jω of p (the root with the smallest |Re| relative to its size),
/// refined by Newton on p(jω) = 0; `None` if the nearest root is real.
fn crossing_frequency(p: &Polynomial) -> Result<Option<f64>> {
    let r = crate::polynomial::robust_roots(p)?;
    let best = r
        .iter()
        .filter(|z| z.im > 0.0)
        .min_by(|a, b| (a.re.abs() / a.norm()).total_cmp(&(b.re.abs() / b.norm())));
    let Some(z) = best else { return Ok(None) };
    if z.re.abs() > 1e-6 * z.norm() {
        return Ok(None);
    }
    // Refine ω: p(jω) = 0 ⇒ Re and Im vanish; Newton on the complex derivative.
    let dp = p.try_derivative()?;
    let mut s = num_complex::Complex64::new(0.0, z.im);
    for _ in 0..3 {
        let d = dp.eval_complex(s);
        if d.norm() == 0.0 {
            break;
        }
        let ns = s - p.eval_complex(s) / d;
        if p.eval_complex(ns).norm() >= p.eval_complex(s).norm() {
            break;
        }
        s = ns;
    }
    Ok(Some(s.im))
}

/// A characteristic polynomial whose coefficients are affine in named gains:
/// p(s) = p₀(s) + Σᵢ Kᵢ·pᵢ(s).
///
/// ```
/// use kendali::{Polynomial, stability::AffinePolynomial};
/// // Study 2's planar modes: s⁴ + 20 s³ + (84 + Kd) s² + Kp s + Ki.
/// let p = AffinePolynomial::new(
///     &Polynomial::new(&[1.0, 20.0, 84.0, 0.0, 0.0])?,
///     &[("Kp", &Polynomial::new(&[1.0, 0.0])?), ("Ki", &Polynomial::constant(1.0)),
///       ("Kd", &Polynomial::new(&[1.0, 0.0, 0.0])?)],
/// )?;
/// assert!(p.is_stable(&[100.0, 10.0, 0.0]));
/// assert!(!p.is_stable(&[100.0, -1.0, 0.0]));
/// # Ok::<(), kendali::Error>(())
/// ```
#[derive(Clone, Debug, PartialEq)]
pub struct AffinePolynomial {
    names: Vec<String>,
    /// Coefficients, descending, all of length degree + 1: base first, then one per gain.
    rows: Vec<Vec<f64>>,
}

/// Degree and gain count handled by [`AffinePolynomial::is_stable`] without allocating.
const STACK: usize = 64;

/// # Construction
impl AffinePolynomial {
    /// p₀ + Σ Kᵢ·pᵢ with the gains named as given.
    ///
    /// # Errors
    /// [`Error::EmptyInput`] without gains; [`Error::ZeroPolynomial`] if every polynomial is zero.
    pub fn new(base: &Polynomial, gains: &[(&str, &Polynomial)]) -> Result<Self> {
        if gains.is_empty() {
            return Err(Error::EmptyInput {
                what: "gains of the affine polynomial",
            });
        }
        if base.is_zero() && gains.iter().all(|(_, p)| p.is_zero()) {
            return Err(Error::ZeroPolynomial {
                what: "affine characteristic polynomial",
            });
        }
        let n = gains
            .iter()
            .map(|(_, p)| p.degree())
            .fold(base.degree(), usize::max);
        let expand = |p: &Polynomial| (0..=n).rev().map(|m| p.coeff(m)).collect::<Vec<f64>>();
        let mut rows = vec![expand(base)];
        rows.extend(gains.iter().map(|(_, p)| expand(p)));
        Ok(Self {
            names: gains.iter().map(|(s, _)| (*s).to_string()).collect(),
            rows,
        })
    }

    /// The characteristic polynomial of a plant G = N/D under an ideal PID
    /// C(s) = (Kd·s² + Kp·s + Ki)/s in unity negative feedback: s·D + (Kd s² + Kp s + Ki)·N,
    /// with the gains named and ordered `Kp, Ki, Kd`.
    ///
    /// # Errors
    /// [`Error::WrongTimeDomain`] for a discrete-time plant.
    ///
    /// ```
    /// use kendali::{TransferFunction, stability::AffinePolynomial};
    /// let g = TransferFunction::new(&[1.0], &[1.0, 1.0])?;
    /// let p = AffinePolynomial::pid_loop(&g)?; // s² + s + Kd s² + Kp s + Ki
    /// assert_eq!(p.polynomial(&[2.0, 3.0, 1.0]).coeffs(), &[2.0, 3.0, 3.0]);
    /// # Ok::<(), kendali::Error>(())
    /// ```
    pub fn pid_loop(plant: &TransferFunction) -> Result<Self> {
        if plant.is_discrete() {
            return Err(Error::WrongTimeDomain {
                operation: "AffinePolynomial::pid_loop",
                needed: "continuous",
            });
        }
        let s = Polynomial::s();
        let n = plant.num();
        // multiplying by s shifts coefficients: no overflow is possible
        let base = plant.den().try_mul(&s)?;
        let ns = n.try_mul(&s)?;
        let nss = ns.try_mul(&s)?;
        Self::new(&base, &[("Kp", &ns), ("Ki", n), ("Kd", &nss)])
    }
}

/// # Analysis
impl AffinePolynomial {
    /// The degree in s.
    #[must_use]
    pub fn degree(&self) -> usize {
        self.rows[0].len() - 1
    }

    /// The gain names, in order.
    #[must_use]
    pub fn names(&self) -> Vec<&str> {
        self.names.iter().map(String::as_str).collect()
    }

    /// The polynomial at a gain vector.
    ///
    /// # Panics
    /// If `gains.len()` differs from the number of gains.
    #[must_use]
    #[track_caller]
    pub fn polynomial(&self, gains: &[f64]) -> Polynomial {
        assert_eq!(gains.len(), self.names.len(), "one value per gain");
        let c: Vec<f64> = (0..=self.degree()).map(|m| self.coeff(m, gains)).collect();
        Polynomial::from_vec_unchecked(c)
    }

    fn coeff(&self, m: usize, gains: &[f64]) -> f64 {
        self.rows[0][m]
            + gains
                .iter()
                .zip(&self.rows[1..])
                .map(|(k, r)| k * r[m])
                .sum::<f64>()
    }

    /// Fast strict stability test of a gain vector (no allocation up to degree 63): the Routh
    /// first column of the evaluated polynomial, as [`is_hurwitz`].
    ///
    /// # Panics
    /// If `gains.len()` differs from the number of gains.
    #[must_use]
    #[track_caller]
    pub fn is_stable(&self, gains: &[f64]) -> bool {
        assert_eq!(gains.len(), self.names.len(), "one value per gain");
        let n = self.degree();
        if n < STACK {
            let mut c = [0.0; STACK];
            for (m, v) in c[..=n].iter_mut().enumerate() {
                *v = self.coeff(m, gains);
            }
            is_hurwitz(&c[..=n])
        } else {
            is_hurwitz(self.polynomial(gains).coeffs())
        }
    }

    /// The exact stable set of gain number `index` with the other gains fixed at `gains`
    /// (`gains[index]` is ignored).
    ///
    /// # Errors
    /// [`Error::IndexOutOfRange`] for a bad index; as [`stable_gains`].
    ///
    /// # Panics
    /// If `gains.len()` differs from the number of gains.
    ///
    /// ```
    /// use kendali::{Polynomial, stability::AffinePolynomial};
    /// let p = AffinePolynomial::new(&Polynomial::new(&[1.0, 3.0, 3.0, 1.0])?, &[("K", &Polynomial::constant(1.0))])?;
    /// let set = p.stable_interval(0, &[0.0])?;
    /// assert!((set.intervals()[0].upper - 8.0).abs() < 1e-12);
    /// # Ok::<(), kendali::Error>(())
    /// ```
    #[track_caller]
    pub fn stable_interval(&self, index: usize, gains: &[f64]) -> Result<StableGainSet> {
        assert_eq!(gains.len(), self.names.len(), "one value per gain");
        if index >= self.names.len() {
            return Err(Error::IndexOutOfRange {
                what: "gain",
                index,
                len: self.names.len(),
            });
        }
        let mut g = gains.to_vec();
        g[index] = 0.0;
        let p0 = self.polynomial(&g);
        let p1 = Polynomial::from_vec_unchecked(self.rows[index + 1].clone());
        stable_gains(&p0, &p1)
    }

    /// The Routh first column as rational expressions in the gains.
    ///
    /// # Errors
    /// [`Error::MethodNotApplicable`] above degree 16, or when a Hurwitz minor is identically
    /// zero (the symbolic column has a structural zero; use the numeric table at fixed gains).
    pub fn routh(&self) -> Result<ParametricRouth> {
        let n = self.degree();
        if n > 16 {
            return Err(Error::MethodNotApplicable {
                method: "symbolic Routh first column",
                reason: "degree above 16: evaluate RouthTable at fixed gains instead",
            });
        }
        let a: Vec<MultiPolynomial> = (0..=n)
            .map(|m| {
                let c: Vec<f64> = self.rows[1..].iter().map(|r| r[m]).collect();
                MultiPolynomial::affine(self.rows[0][m], &c)
            })
            .collect();
        let minors = hurwitz_minors(&a);
        let nv = self.names.len();
        let one = MultiPolynomial::constant(nv, 1.0);
        let mut col = vec![RationalExpression::new(a[0].clone(), one.clone())];
        for k in 1..=n {
            if k == n {
                col.push(RationalExpression::new(a[n].clone(), one.clone()));
                break;
            }
            if minors[k - 1].is_zero() {
                return Err(Error::MethodNotApplicable {
                    method: "symbolic Routh first column",
                    reason: "a Hurwitz minor is identically zero (structural special case)",
                });
            }
            let den = if k == 1 {
                one.clone()
            } else {
                minors[k - 2].clone()
            };
            col.push(RationalExpression::new(minors[k - 1].clone(), den));
        }
        Ok(ParametricRouth {
            names: self.names.clone(),
            column: col,
            minors,
        })
    }
}

/// The Routh first column of an [`AffinePolynomial`] as rational expressions in its gains.
///
/// ```
/// use kendali::{Polynomial, stability::AffinePolynomial};
/// let p = AffinePolynomial::new(
///     &Polynomial::new(&[1.0, 30.0, 284.0, 840.0, 0.0, 0.0])?,
///     &[("Kp", &Polynomial::new(&[1.0, 0.0])?), ("Ki", &Polynomial::constant(1.0)),
///       ("Kd", &Polynomial::new(&[1.0, 0.0, 0.0])?)],
/// )?;
/// let r = p.routh()?;
/// assert_eq!(r.entry_string(2), "(7680 - Kd)/30");
/// assert_eq!(r.entry_string(3), "(6451200 - 900 Kp + 30 Ki + 6840 Kd - Kd^2)/(7680 - Kd)");
/// # Ok::<(), kendali::Error>(())
/// ```
#[derive(Clone, Debug, PartialEq)]
pub struct ParametricRouth {
    names: Vec<String>,
    column: Vec<RationalExpression>,
    minors: Vec<MultiPolynomial>,
}

impl ParametricRouth {
    /// The first column, row sⁿ first.
    #[must_use]
    pub fn first_column(&self) -> &[RationalExpression] {
        &self.column
    }

    /// The Hurwitz minors Δ₁ … Δₙ (polynomials in the gains).
    #[must_use]
    pub fn hurwitz_minors(&self) -> &[MultiPolynomial] {
        &self.minors
    }

    /// The entry of row `i` (0 = sⁿ) as text with the gain names.
    ///
    /// # Panics
    /// If `i` is beyond the last row.
    #[must_use]
    #[track_caller]
    pub fn entry_string(&self, i: usize) -> String {
        let names: Vec<&str> = self.names.iter().map(String::as_str).collect();
        self.column[i].display(&names).to_string()
    }

    /// The first-column values at a gain vector.
    #[must_use]
    pub fn evaluate(&self, gains: &[f64]) -> Vec<f64> {
        self.column.iter().map(|r| r.eval(gains)).collect()
    }
}

/// One row per power, `s^k | entry`.
impl fmt::Display for ParametricRouth {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        let n = self.column.len() - 1;
        let w = format!("s^{n}").len();
        for i in 0..=n {
            let label = format!("s^{}", n - i);
            writeln!(f, "{label:<w$} | {}", self.entry_string(i))?;
        }
        Ok(())
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn hurwitz_minors_of_a_cubic() {
        // a3 s³ + a2 s² + a1 s + a0 with numbers: Δ1 = a2, Δ2 = a2 a1 − a3 a0, Δ3 = a0 Δ2.
        let a: Vec<MultiPolynomial> = [2.0, 3.0, 5.0, 7.0]
            .iter()
            .map(|&c| MultiPolynomial::constant(1, c))
            .collect();
        let d: Vec<f64> = hurwitz_minors(&a).iter().map(|m| m.eval(&[0.0])).collect();
        assert_eq!(d, vec![3.0, 15.0 - 14.0, 7.0]);
    }

    #[test]
    fn assemble_merges_across_stable_candidates() {
        // A spurious candidate at 0 inside (−1, 1) must not split the interval.
        let set = assemble(vec![-1.0, 0.0, 1.0], &|k: f64| k.abs() < 1.0);
        assert_eq!(
            set.intervals(),
            &[GainInterval {
                lower: -1.0,
                upper: 1.0
            }]
        );
        assert_eq!(set.to_string(), "(-1, 1)");
    }
}
