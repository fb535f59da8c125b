//! The Routh array of a real polynomial, with both special cases handled exactly.
//!
//! # Formula
//! For p(s) = aₙsⁿ + aₙ₋₁sⁿ⁻¹ + … + a₀ the first two rows are the coefficients taken
//! alternately (aₙ, aₙ₋₂, …) and (aₙ₋₁, aₙ₋₃, …); every further row is
//!
//! ```text
//! cⱼ = (b₀·aⱼ₊₁ − a₀·bⱼ₊₁) / b₀
//! ```
//!
//! with a the row two above and b the row above (Ogata, *Modern Control Engineering*, 5th ed.,
//! §5-6). The number of sign changes in the first column is the number of roots in the open
//! right half-plane (RHP).
//!
//! # Special cases
//! * **Zero first element, row not all zero** — the zero is replaced by ε and the table is
//!   continued with every entry a truncated Laurent series in ε; signs are read as ε → 0⁺
//!   from the lowest-order term. No tiny float is plugged in, so the answer does not depend on
//!   a choice of ε.
//! * **Row of zeros** — the polynomial has a factor with roots symmetric about the origin. The
//!   *auxiliary polynomial* A(s) is built from the row above (powers sᵏ, sᵏ⁻², …), its
//!   derivative replaces the zero row, and the table continues. The sign changes from the
//!   auxiliary row downward count the RHP roots of A; by symmetry A has as many LHP roots, and
//!   the rest of its k roots are on the imaginary axis. [`RouthTable::auxiliary_polynomial`]
//!   reports A; [`RouthTable::imaginary_axis_roots`] its imaginary-axis roots.
//!
//! # Zero tests
//! Input coefficients below 1e-13 of the largest (after a frequency scaling that balances the
//! first and last coefficient) are rounding noise and count as zero. An entry is treated as zero when the subtraction that produced it cancelled to within
//! `1e-9` of the size of its two products (relative), so factors such as (s² + a²) built in
//! floating point are still recognised. Polynomials with roots within about 1e-9 (relative) of
//! the imaginary axis are therefore classified as having roots on it.
//!
//! ```
//! use kendali::{Polynomial, stability::RouthTable};
//! // (s + 1)(s² + 4): one LHP root and the pair ±2j on the imaginary axis.
//! let p = Polynomial::new(&[1.0, 1.0, 4.0, 4.0])?;
//! let t = RouthTable::new(&p)?;
//! let d = t.root_distribution();
//! assert_eq!((d.rhp, d.lhp, d.imaginary_axis), (0, 1, 2));
//! assert_eq!(t.auxiliary_polynomial().unwrap().coeffs(), &[1.0, 0.0, 4.0]); // s² + 4
//! # Ok::<(), kendali::Error>(())
//! ```

use core::fmt;

use num_complex::Complex64;

use crate::{Error, Polynomial, Result};

/// Largest relative rounding-error bound of a first-column entry accepted by
/// [`RouthTable::new`] (0.5: beyond it the entry's sign is not determined by the data).
pub const ROUTH_MAX_RELATIVE_ERROR: f64 = 0.5;

/// Relative cancellation threshold below which a Routh entry counts as zero.
pub(crate) const ROUTH_ZERO_TOL: f64 = 1e-9;

/// A truncated Laurent series Σ cᵢ·ε^(order+i); `c` empty means zero.
#[derive(Clone, Debug, PartialEq)]
struct Series {
    order: i32,
    c: Vec<f64>,
}

impl Series {
    fn constant(x: f64) -> Self {
        if x == 0.0 {
            Self::zero()
        } else {
            Self {
                order: 0,
                c: vec![x],
            }
        }
    }
    fn zero() -> Self {
        Self {
            order: 0,
            c: Vec::new(),
        }
    }
    fn epsilon() -> Self {
        Self {
            order: 1,
            c: vec![1.0],
        }
    }
    fn is_zero(&self) -> bool {
        self.c.is_empty()
    }
    fn leading(&self) -> f64 {
        self.c.first().copied().unwrap_or(0.0)
    }
    /// The value as ε → 0⁺ (±∞ for negative order).
    fn limit(&self) -> f64 {
        match self.c.first() {
            None => 0.0,
            Some(&x) if self.order == 0 => x,
            Some(_) if self.order > 0 => 0.0,
            Some(&x) => f64::INFINITY.copysign(x),
        }
    }
    fn mul(&self, o: &Series, len: usize) -> Series {
        if self.is_zero() || o.is_zero() {
            return Series::zero();
        }
        let n = (self.c.len() + o.c.len() - 1).min(len);
        let mut c = vec![0.0; n];
        for (i, &x) in self.c.iter().enumerate() {
            for (j, &y) in o.c.iter().enumerate() {
                if i + j < n {
                    c[i + j] += x * y;
                }
            }
        }
        Series {
            order: self.order + o.order,
            c,
        }
    }
    fn scale(&self, k: f64) -> Series {
        if k == 0.0 {
            return Series::zero();
        }
        Series {
            order: self.order,
            c: self.c.iter().map(|x| x * k).collect(),
        }
    }
    fn inv(&self, len: usize) -> Series {
        // 1/(c0 + c1 ε + …) by the usual recurrence.
        let c0 = self.c[0];
        let mut r = vec![0.0; len];
        r[0] = 1.0 / c0;
        for k in 1..len {
            let mut s = 0.0;
            for j in 1..=k.min(self.c.len() - 1) {
                s += self.c[j] * r[k - j];
            }
            r[k] = -s / c0;
        }
        if self.c.len() == 1 {
            r.truncate(1);
        }
        Series {
            order: -self.order,
            c: r,
        }
    }
    /// a − b with cancellation to below `ROUTH_ZERO_TOL` of the operands set to exactly 0.
    fn sub(a: &Series, b: &Series, len: usize) -> Series {
        if b.is_zero() {
            return a.clone();
        }
        if a.is_zero() {
            return b.scale(-1.0);
        }
        let lo = a.order.min(b.order);
        let hi = (a.order + a.c.len() as i32).max(b.order + b.c.len() as i32);
        let mut c = Vec::with_capacity((hi - lo) as usize);
        for e in lo..hi {
            let x = a.coeff_at(e);
            let y = b.coeff_at(e);
            let d = x - y;
            c.push(if d.abs() <= ROUTH_ZERO_TOL * (x.abs() + y.abs()) {
                0.0
            } else {
                d
            });
        }
        let first = c.iter().position(|&v| v != 0.0);
        match first {
            None => Series::zero(),
            Some(k) => {
                let mut c = c.split_off(k);
                c.truncate(len);
                while c.last() == Some(&0.0) {
                    c.pop();
                }
                Series {
                    order: lo + k as i32,
                    c,
                }
            }
        }
    }
    fn coeff_at(&self, e: i32) -> f64 {
        let i = e - self.order;
        if i < 0 {
            0.0
        } else {
            self.c.get(i as usize).copied().unwrap_or(0.0)
        }
    }
}

/// How the roots of a polynomial split between the half-planes, from a Routh table.
///
/// ```
/// use kendali::{Polynomial, stability::RouthTable};
/// let d = RouthTable::new(&Polynomial::new(&[1.0, -1.0, 2.0])?)?.root_distribution();
/// assert_eq!((d.rhp, d.lhp, d.imaginary_axis), (2, 0, 0));
/// # Ok::<(), kendali::Error>(())
/// ```
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub struct RootDistribution {
    /// Roots with positive real part.
    pub rhp: usize,
    /// Roots with negative real part.
    pub lhp: usize,
    /// Roots on the imaginary axis (including s = 0), with multiplicity.
    pub imaginary_axis: usize,
}

impl RootDistribution {
    /// True when every root is in the open left half-plane.
    ///
    /// ```
    /// use kendali::stability::RootDistribution;
    /// assert!(RootDistribution { rhp: 0, lhp: 3, imaginary_axis: 0 }.is_stable());
    /// ```
    #[must_use]
    pub fn is_stable(&self) -> bool {
        self.rhp == 0 && self.imaginary_axis == 0
    }
}

/// The Routh array of a real polynomial. See the [module documentation](self).
#[derive(Clone, Debug)]
pub struct RouthTable {
    degree: usize,
    rows: Vec<Vec<Series>>,
    epsilon_rows: Vec<usize>,
    zero_rows: Vec<usize>,
    auxiliary: Option<Polynomial>,
    aux_row: Option<usize>,
    /// The worst first-column relative error bound, when it reaches
    /// [`ROUTH_MAX_RELATIVE_ERROR`].
    lost_accuracy: Option<f64>,
}

/// # Construction
impl RouthTable {
    /// The Routh array of `p`.
    ///
    /// # Accuracy
    /// Alongside the entries, a first-order bound on their rounding error is propagated
    /// through the recursion (each entry's error from the errors of the four it is formed
    /// from, plus one rounding per operation; the standard model of Higham, *Accuracy and
    /// Stability of Numerical Algorithms*, §2.2). If a first-column entry's bound reaches
    /// [`ROUTH_MAX_RELATIVE_ERROR`] of its magnitude its sign is not determined by the
    /// coefficients and the table is refused: high-degree polynomials such as (s + 1)⁵⁰ lose
    /// the first column's signs to cancellation, and a count from them would be wrong. The
    /// bound is followed until the first ε replacement or row of zeros.
    ///
    /// # Errors
    /// [`Error::ZeroPolynomial`] for the zero polynomial; [`Error::LostAccuracy`] when the
    /// sign of a first-column entry is within its rounding error (see *Accuracy*);
    /// [`Error::Overflow`] when the coefficients span more than the range of f64 (one
    /// underflows to 0 once the largest is scaled to 1) or an entry overflows. The work
    /// and memory are O(n²) in the degree n (the size of the input).
    ///
    /// # Examples
    /// ```
    /// use kendali::{Polynomial, stability::RouthTable};
    /// // s⁴ + s³ + 2s² + 2s + 3: zero first element in the s² row (ε method), two RHP roots.
    /// let t = RouthTable::new(&Polynomial::new(&[1.0, 1.0, 2.0, 2.0, 3.0])?)?;
    /// assert_eq!(t.epsilon_rows(), &[2]);
    /// assert_eq!(t.root_distribution().rhp, 2);
    /// # Ok::<(), kendali::Error>(())
    /// ```
    pub fn new(p: &Polynomial) -> Result<Self> {
        if p.is_zero() {
            return Err(Error::ZeroPolynomial {
                what: "polynomial of the Routh table",
            });
        }
        let c = p.coeffs();
        let big = c.iter().map(|v| v.abs()).fold(0.0, f64::max);
        let e = -big.log2().round() as i32;
        if c.iter()
            .any(|&v| v != 0.0 && crate::linalg::pow2_mul(v, e) == 0.0)
        {
            return Err(Error::Overflow {
                what: "Routh table (the coefficients span more than the range of f64)",
            });
        }
        let t = Self::build(c);
        if t.rows
            .iter()
            .flatten()
            .any(|s| s.c.iter().any(|v| !v.is_finite()))
        {
            return Err(Error::Overflow {
                what: "Routh table entries",
            });
        }
        match t.lost_accuracy {
            Some(estimate) => Err(Error::LostAccuracy {
                what: "Routh table (the sign of a first-column entry is within its rounding error)",
                estimate,
            }),
            None => Ok(t),
        }
    }

    /// The Routh array from coefficients in descending powers (leading zeros are trimmed).
    ///
    /// # Errors
    /// [`Error::EmptyInput`], [`Error::NonFinite`] for NaN or ±∞, [`Error::ZeroPolynomial`]
    /// when every coefficient is zero.
    ///
    /// ```
    /// use kendali::{Error, stability::RouthTable};
    /// assert!(matches!(RouthTable::from_coeffs(&[1.0, f64::NAN]), Err(Error::NonFinite { .. })));
    /// assert!(matches!(RouthTable::from_coeffs(&[0.0, 0.0]), Err(Error::ZeroPolynomial { .. })));
    /// assert!(RouthTable::from_coeffs(&[1.0, 2.0, 1.0])?.is_stable());
    /// # Ok::<(), kendali::Error>(())
    /// ```
    pub fn from_coeffs(coeffs: &[f64]) -> Result<Self> {
        Self::new(&Polynomial::new(coeffs)?)
    }

    fn build(coeffs: &[f64]) -> Self {
        // Every Routh entry is homogeneous of degree 1 in the coefficients, so the table is
        // built on coefficients scaled by a power of two (exact) to a largest magnitude near
        // 1 — products of 1e300-sized entries would overflow and of 1e-300-sized ones
        // underflow, making the sign count depend on the scale — and scaled back.
        let big = coeffs.iter().map(|c| c.abs()).fold(0.0, f64::max);
        let e = if big > 0.0 && big.is_finite() {
            -big.log2().round() as i32
        } else {
            0
        };
        let scaled: Vec<f64> = coeffs
            .iter()
            .map(|&c| crate::linalg::pow2_mul(c, e))
            .collect();
        let mut t = Self::build_unit(&scaled);
        if e != 0 {
            let down = |x: f64| crate::linalg::pow2_mul(x, -e);
            for row in &mut t.rows {
                for entry in row.iter_mut() {
                    // the ε placeholders (order > 0) are scale-free markers
                    if entry.order == 0 {
                        entry.c.iter_mut().for_each(|x| *x = down(*x));
                    }
                }
            }
            t.auxiliary = t.auxiliary.map(|a| {
                Polynomial::from_vec_unchecked(a.coeffs().iter().map(|&x| down(x)).collect())
            });
        }
        t
    }

    fn build_unit(coeffs: &[f64]) -> Self {
        let (cleaned, dropped) = clean_coefficients(coeffs);
        let coeffs = &cleaned[..];
        let n = coeffs.len() - 1;
        let len = 2 * n + 8;
        let mut rows: Vec<Vec<Series>> = Vec::with_capacity(n + 1);
        rows.push(
            coeffs
                .iter()
                .step_by(2)
                .map(|&c| Series::constant(c))
                .collect(),
        );
        let mut epsilon_rows = Vec::new();
        let mut zero_rows = Vec::new();
        let mut auxiliary = None;
        let mut aux_row = None;
        // absolute rounding-error bounds of the entries (while every entry is a constant)
        let u = f64::EPSILON / 2.0;
        let mut bounds: Vec<Vec<f64>> = vec![vec![0.0; rows[0].len()], vec![0.0; n / 2 + 1]];
        let mut tracking = true;
        // a dropped coefficient far above rounding level changes the polynomial
        let mut worst: f64 = if dropped > 64.0 * coeffs.len() as f64 * f64::EPSILON {
            f64::INFINITY
        } else {
            0.0
        };
        for i in 1..=n {
            let row_len = (n - i) / 2 + 1;
            let mut pending: Option<(f64, Vec<bool>)> = None;
            let mut row: Vec<Series> = if i == 1 {
                (0..row_len)
                    .map(|j| Series::constant(coeffs.get(1 + 2 * j).copied().unwrap_or(0.0)))
                    .collect()
            } else {
                let a = &rows[i - 2];
                let b = &rows[i - 1];
                tracking = tracking && a.iter().chain(b).all(|e| e.order == 0 && e.c.len() <= 1);
                if tracking {
                    let val = |r: &[Series], j: usize| r.get(j).map_or(0.0, Series::limit);
                    let (da, db) = (&bounds[i - 2], &bounds[i - 1]);
                    let dev = |r: &[f64], j: usize| r.get(j).copied().unwrap_or(0.0);
                    let (a0, b0) = (val(a, 0), val(b, 0));
                    // bound of each numerator relative to its two products: above
                    // ROUTH_ZERO_TOL, the cancellation-to-zero test cannot be trusted
                    let mut noisy_zero = vec![false; row_len];
                    let big_of =
                        |r: &[Series]| r.iter().map(|e| e.limit().abs()).fold(0.0, f64::max);
                    let row_scale = b0.abs() * big_of(a) + a0.abs() * big_of(b);
                    let row_bounds: Vec<f64> = (0..row_len)
                        .map(|j| {
                            let (a1, b1) = (val(a, j + 1), val(b, j + 1));
                            let (p1, p2) = ((b0 * a1).abs(), (a0 * b1).abs());
                            let c = (b0 * a1 - a0 * b1) / b0;
                            let num = a1.abs() * db[0]
                                + b0.abs() * dev(da, j + 1)
                                + b1.abs() * da[0]
                                + a0.abs() * dev(db, j + 1)
                                + 2.0 * u * (p1 + p2);
                            let limit = ROUTH_ZERO_TOL * (p1 + p2).max(row_scale);
                            noisy_zero[j] = num > limit || num.is_nan();
                            num / b0.abs() + c.abs() * (db[0] / b0.abs() + u)
                        })
                        .collect();
                    let c0 = (b0 * val(a, 1) - a0 * val(b, 1)) / b0;
                    pending = Some((row_bounds[0] / c0.abs(), noisy_zero));
                    bounds.push(row_bounds);
                }
                let b0inv = b[0].inv(len);
                (0..row_len)
                    .map(|j| {
                        let a1 = a.get(j + 1).cloned().unwrap_or_else(Series::zero);
                        let b1 = b.get(j + 1).cloned().unwrap_or_else(Series::zero);
                        let t1 = b[0].mul(&a1, len);
                        let t2 = a[0].mul(&b1, len);
                        Series::sub(&t1, &t2, len).mul(&b0inv, len)
                    })
                    .collect()
            };
            // A row that vanishes as ε → 0⁺ is a row of zeros in the limit (the ε method alone
            // would misread imaginary-axis roots here).
            if row.iter().all(|e| e.is_zero() || e.order > 0) {
                // Row of zeros: derivative of the auxiliary polynomial from the row above.
                zero_rows.push(i);
                let k = n - i + 1; // power of the row above
                let above = &rows[i - 1];
                if auxiliary.is_none() {
                    let mut c = vec![0.0; k + 1];
                    for (j, e) in above.iter().enumerate() {
                        c[2 * j] = e.limit();
                    }
                    auxiliary = Some(Polynomial::from_vec_unchecked(c));
                    aux_row = Some(i - 1);
                }
                row = (0..row_len)
                    .map(|j| {
                        let power = k as f64 - 2.0 * j as f64;
                        above.get(j).map_or_else(Series::zero, |e| e.scale(power))
                    })
                    .collect();
            }
            // a kept first-column entry must have a determined sign; an entry the
            // cancellation test set to zero (then handled exactly by ε or an auxiliary row)
            // must be zero beyond its rounding error
            if let Some((rel, noisy_zero)) = pending {
                let lost = if zero_rows.contains(&i) {
                    noisy_zero.iter().any(|&z| z)
                } else if row[0].is_zero() {
                    noisy_zero[0]
                } else {
                    rel.partial_cmp(&ROUTH_MAX_RELATIVE_ERROR) != Some(core::cmp::Ordering::Less)
                };
                if lost {
                    worst = worst.max(if rel.is_nan() { f64::INFINITY } else { rel });
                }
            }
            if row[0].is_zero() {
                epsilon_rows.push(i);
                row[0] = Series::epsilon();
            }
            if !(epsilon_rows.is_empty() && zero_rows.is_empty()) {
                tracking = false;
            }
            rows.push(row);
        }
        Self {
            degree: n,
            rows,
            epsilon_rows,
            zero_rows,
            auxiliary,
            aux_row,
            lost_accuracy: (worst > 0.0).then_some(worst),
        }
    }
}

/// # Analysis
impl RouthTable {
    /// The degree n of the polynomial; the table has n + 1 rows (sⁿ … s⁰).
    #[must_use]
    pub fn degree(&self) -> usize {
        self.degree
    }

    /// The entries as ε → 0⁺ (0 for entries that vanish with ε, ±∞ for entries like 1/ε),
    /// row by row from sⁿ down to s⁰.
    ///
    /// ```
    /// let t = kendali::stability::RouthTable::from_coeffs(&[1.0, 2.0, 3.0, 4.0])?;
    /// assert_eq!(t.rows()[2], vec![1.0]); // (2·3 − 1·4)/2
    /// # Ok::<(), kendali::Error>(())
    /// ```
    #[must_use]
    pub fn rows(&self) -> Vec<Vec<f64>> {
        self.rows
            .iter()
            .map(|r| r.iter().map(Series::limit).collect())
            .collect()
    }

    /// The sign (+1 or −1) of each first-column entry as ε → 0⁺.
    ///
    /// ```
    /// let t = kendali::stability::RouthTable::from_coeffs(&[1.0, -1.0, 2.0])?;
    /// assert_eq!(t.first_column_signs(), vec![1, -1, 1]);
    /// # Ok::<(), kendali::Error>(())
    /// ```
    #[must_use]
    pub fn first_column_signs(&self) -> Vec<i8> {
        self.rows
            .iter()
            .map(|r| if r[0].leading() > 0.0 { 1 } else { -1 })
            .collect()
    }

    /// Row indices (0 = sⁿ) whose zero first element was replaced by ε.
    #[must_use]
    pub fn epsilon_rows(&self) -> &[usize] {
        &self.epsilon_rows
    }

    /// Row indices (0 = sⁿ) that were entirely zero and were replaced by the derivative of an
    /// auxiliary polynomial.
    ///
    /// ```
    /// let t = kendali::stability::RouthTable::from_coeffs(&[1.0, 0.0, 1.0])?; // s² + 1
    /// assert_eq!(t.zero_rows(), &[1]);
    /// # Ok::<(), kendali::Error>(())
    /// ```
    #[must_use]
    pub fn zero_rows(&self) -> &[usize] {
        &self.zero_rows
    }

    /// The auxiliary polynomial of the first row of zeros (a factor of p with roots symmetric
    /// about the origin), if any.
    #[must_use]
    pub fn auxiliary_polynomial(&self) -> Option<&Polynomial> {
        self.auxiliary.as_ref()
    }

    /// The imaginary-axis roots jω (ω ≥ 0 first of each pair, then −ω) implied by the auxiliary
    /// polynomial: its roots with real part within 1e-7 (relative) of zero.
    ///
    /// # Errors
    /// Only [`Error::NotConverged`] from the root finder (not seen in practice).
    ///
    /// ```
    /// let t = kendali::stability::RouthTable::from_coeffs(&[1.0, 1.0, 4.0, 4.0])?;
    /// let r = t.imaginary_axis_roots()?;
    /// assert_eq!(r.len(), 2);
    /// assert!(r.iter().all(|z| (z.im.abs() - 2.0).abs() < 1e-12));
    /// # Ok::<(), kendali::Error>(())
    /// ```
    pub fn imaginary_axis_roots(&self) -> Result<Vec<Complex64>> {
        let Some(a) = &self.auxiliary else {
            return Ok(Vec::new());
        };
        let mut r: Vec<Complex64> = crate::polynomial::robust_roots(a)?
            .into_iter()
            .filter(|z| z.re.abs() <= 1e-7 * z.norm().max(1e-300) || z.norm() == 0.0)
            .map(|z| Complex64::new(0.0, z.im))
            .collect();
        r.sort_by(|a, b| b.im.total_cmp(&a.im));
        Ok(r)
    }

    /// Counts of RHP, LHP and imaginary-axis roots.
    ///
    /// RHP = sign changes of the whole first column; of the auxiliary polynomial's k roots,
    /// as many are in the LHP as in the RHP (the sign changes from the auxiliary row down), and
    /// the rest are on the imaginary axis.
    #[must_use]
    pub fn root_distribution(&self) -> RootDistribution {
        let signs = self.first_column_signs();
        let changes = |s: &[i8]| s.windows(2).filter(|w| w[0] != w[1]).count();
        let rhp = changes(&signs);
        let imaginary_axis = match self.aux_row {
            Some(r) => {
                let k = self.degree - r;
                k.saturating_sub(2 * changes(&signs[r..]))
            }
            None => 0,
        };
        RootDistribution {
            rhp,
            lhp: self.degree.saturating_sub(rhp + imaginary_axis),
            imaginary_axis,
        }
    }

    /// True when every root is in the open left half-plane.
    #[must_use]
    pub fn is_stable(&self) -> bool {
        self.root_distribution().is_stable()
    }
}

/// Sets coefficients that are rounding noise to exactly zero: after the scaling s → α·s with
/// α = (|a₀|/|aₙ|)^(1/n) that balances the end coefficients, any |aₖ|·αᵏ below 1e-13 of the
/// largest scaled coefficient is dropped. The test is invariant under frequency scaling, so
/// legitimately small coefficients of polynomials with widely spread roots are kept.
/// Also returns the largest dropped scaled coefficient relative to the largest (0 if none).
fn clean_coefficients(c: &[f64]) -> (Vec<f64>, f64) {
    let n = c.len() - 1;
    let (lead, last) = (c[0].abs(), c[n].abs());
    if n == 0 || last == 0.0 {
        return (c.to_vec(), 0.0);
    }
    let alpha = (last / lead).powf(1.0 / n as f64);
    let scaled: Vec<f64> = c
        .iter()
        .enumerate()
        .map(|(i, a)| a.abs() * alpha.powi((n - i) as i32))
        .collect();
    let big = scaled.iter().copied().fold(0.0, f64::max);
    if !(big.is_finite() && big > 0.0) {
        return (c.to_vec(), 0.0);
    }
    // noise relative to the largest coefficient *and* to its neighbours: an exact small
    // coefficient beside small ones (the s⁹⁹ term of (s + 1)¹⁰⁰ beside 1 and 4950) is data
    let noise = |k: usize| {
        let near = scaled[k.saturating_sub(1)].max(scaled[(k + 1).min(n)]);
        scaled[k] <= 1e-13 * big && scaled[k] <= 1e-13 * near
    };
    let dropped = (0..=n)
        .filter(|&k| noise(k))
        .fold(0.0, |m: f64, k| m.max(scaled[k] / big));
    let kept = (0..=n).map(|k| if noise(k) { 0.0 } else { c[k] }).collect();
    (kept, dropped)
}

/// Formats a number like C's `%g` with `sig` significant digits.
pub(crate) fn fmt_g(x: f64, sig: usize) -> String {
    if x == 0.0 {
        return "0".into();
    }
    if !x.is_finite() {
        return format!("{x}");
    }
    let e = x.abs().log10().floor() as i32;
    let s = if (-5..(sig as i32)).contains(&e) {
        let decimals = (sig as i32 - 1 - e).max(0) as usize;
        let s = format!("{x:.decimals$}");
        if s.contains('.') {
            s.trim_end_matches('0').trim_end_matches('.').to_string()
        } else {
            s
        }
    } else {
        let s = format!("{:.*e}", sig - 1, x);
        match s.split_once('e') {
            Some((m, ex)) => {
                let m = if m.contains('.') {
                    m.trim_end_matches('0').trim_end_matches('.')
                } else {
                    m
                };
                format!("{m}e{ex}")
            }
            None => s,
        }
    };
    if s == "-0" {
        "0".into()
    } else {
        s
    }
}

fn fmt_series(s: &Series, sig: usize) -> String {
    let Some(&c) = s.c.first() else {
        return "0".into();
    };
    match s.order {
        0 => fmt_g(c, sig),
        k => {
            let mag = c.abs();
            let sign = if c < 0.0 { "-" } else { "" };
            let m = if mag == 1.0 {
                String::new()
            } else {
                fmt_g(mag, sig)
            };
            if k > 0 {
                let p = if k == 1 {
                    String::new()
                } else {
                    format!("^{k}")
                };
                format!("{sign}{m}ε{p}")
            } else {
                let m = if m.is_empty() { "1".into() } else { m };
                let p = if k == -1 {
                    String::new()
                } else {
                    format!("^{}", -k)
                };
                format!("{sign}{m}/ε{p}")
            }
        }
    }
}

/// An aligned textbook table: one row per power, `s^n | …`, entries to 6 significant digits
/// (or the precision given, `{:.3}`), ε entries shown by their leading term.
///
/// ```
/// let t = kendali::stability::RouthTable::from_coeffs(&[1.0, 2.0, 3.0, 4.0])?;
/// assert_eq!(t.to_string(), "s^3 | 1  3\ns^2 | 2  4\ns^1 | 1\ns^0 | 4\n");
/// // A row of zeros is replaced, and marked, with the auxiliary polynomial's derivative:
/// let t = kendali::stability::RouthTable::from_coeffs(&[1.0, 0.0, 4.0])?; // aux. s² + 4 → 2s
/// assert!(t.to_string().lines().nth(1).unwrap().contains("row of zeros"));
/// # Ok::<(), kendali::Error>(())
/// ```
impl fmt::Display for RouthTable {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        let sig = f.precision().unwrap_or(6);
        let cells: Vec<Vec<String>> = self
            .rows
            .iter()
            .map(|r| r.iter().map(|e| fmt_series(e, sig)).collect())
            .collect();
        let ncol = cells.iter().map(Vec::len).max().unwrap_or(0);
        let widths: Vec<usize> = (0..ncol)
            .map(|j| {
                cells
                    .iter()
                    .filter_map(|r| r.get(j))
                    .map(|s| s.chars().count())
                    .max()
                    .unwrap_or(0)
            })
            .collect();
        let label_w = format!("s^{}", self.degree).len();
        for (i, row) in cells.iter().enumerate() {
            let label = format!("s^{}", self.degree - i);
            write!(f, "{label:<label_w$} |")?;
            for (j, c) in row.iter().enumerate() {
                if j + 1 == row.len() {
                    write!(f, " {c}")?;
                } else {
                    let pad = widths[j] - c.chars().count();
                    write!(f, " {c}{} ", " ".repeat(pad))?;
                }
            }
            if self.zero_rows.contains(&i) {
                write!(
                    f,
                    "   ← row of zeros: coefficients of d/ds of the auxiliary polynomial"
                )?;
            }
            writeln!(f)?;
        }
        Ok(())
    }
}

/// Maximum degree for which [`is_hurwitz`] works without allocating.
const STACK_DEGREE: usize = 63;

/// Strict Hurwitz test of a coefficient slice (descending powers): true when every root is in
/// the open left half-plane. Leading zeros are skipped; the zero polynomial is not Hurwitz.
///
/// This is the hot-path form of the Routh test: every first-column entry must be non-zero and
/// of the leading coefficient's sign (for a Hurwitz polynomial no special case can occur). It
/// does not allocate for degrees up to 63. An entry that cancels to within 1e-9 (relative) of
/// zero counts as zero, as in [`RouthTable`], so polynomials within rounding of the stability
/// boundary are reported as not stable.
///
/// `true` is certain. Where floating point cannot determine a first-column sign (high
/// degree, e.g. (s + 1)⁵⁰, see [`RouthTable`]'s *Accuracy*) the answer is `false` ("not
/// shown to be Hurwitz"), never a wrong `true`; [`try_is_hurwitz`] tells this case apart with
/// [`Error::LostAccuracy`].
///
/// ```
/// use kendali::stability::is_hurwitz;
/// assert!(is_hurwitz(&[1.0, 3.0, 3.0, 1.0]));
/// assert!(!is_hurwitz(&[1.0, 0.0, 1.0]));           // ±j
/// assert!(!is_hurwitz(&[1.0, 1.0, 4.0, 6.0]));      // two RHP roots
/// assert!(is_hurwitz(&[-2.0, -1.0]));               // −2s − 1
/// ```
#[must_use]
pub fn is_hurwitz(coeffs: &[f64]) -> bool {
    try_is_hurwitz(coeffs).unwrap_or(false)
}

/// [`is_hurwitz`] with the rounding-error check of [`RouthTable`]: `Ok(true)` when every
/// root of `coeffs[0]·sⁿ + … + coeffs[n]` is certainly in the open left half-plane, `Ok(false)`
/// when the polynomial is certainly not Hurwitz (a first-column entry of the wrong sign or
/// zero, a non-finite or zero input), [`Error::LostAccuracy`] when the sign of a
/// first-column entry is within its propagated rounding-error bound (at least
/// [`ROUTH_MAX_RELATIVE_ERROR`] of its magnitude, e.g. for (s + 1)⁵⁰), so neither answer
/// can be given. Like `is_hurwitz` it does not allocate for degrees up to 63.
///
/// # Errors
/// [`Error::LostAccuracy`] as above; [`Error::Overflow`] when an entry of the table
/// overflows f64.
///
/// ```
/// use kendali::stability::try_is_hurwitz;
/// use kendali::Polynomial;
/// assert!(try_is_hurwitz(&[1.0, 3.0, 3.0, 1.0])?);
/// assert!(!try_is_hurwitz(&[1.0, 1.0, 4.0, 6.0])?);
/// let p = Polynomial::new(&[1.0, 1.0])?.try_pow(50)?;
/// assert!(try_is_hurwitz(p.coeffs()).is_err()); // signs lost to cancellation
/// # Ok::<(), kendali::Error>(())
/// ```
pub fn try_is_hurwitz(coeffs: &[f64]) -> crate::Result<bool> {
    let Some(first) = coeffs.iter().position(|&c| c != 0.0) else {
        return Ok(false);
    };
    let c = &coeffs[first..];
    if c.iter().any(|v| !v.is_finite()) {
        return Ok(false);
    }
    let n = c.len() - 1;
    if n == 0 {
        return Ok(true);
    }
    let w = n / 2 + 1;
    if n <= STACK_DEGREE {
        let mut buf = [[0.0f64; STACK_DEGREE / 2 + 2]; 4];
        let [a, b, da, db] = &mut buf;
        hurwitz_rows(
            c,
            [
                &mut a[..w + 1],
                &mut b[..w + 1],
                &mut da[..w + 1],
                &mut db[..w + 1],
            ],
        )
    } else {
        let mut a = vec![0.0; w + 1];
        let mut b = vec![0.0; w + 1];
        let mut da = vec![0.0; w + 1];
        let mut db = vec![0.0; w + 1];
        hurwitz_rows(c, [&mut a, &mut b, &mut da, &mut db])
    }
}

fn hurwitz_rows(c: &[f64], [a, b, da, db]: [&mut [f64]; 4]) -> crate::Result<bool> {
    let lost = |estimate: f64| Error::LostAccuracy {
        what: "Hurwitz test (the sign of a first-column entry is within its rounding error)",
        estimate,
    };
    let u = f64::EPSILON / 2.0;
    let n = c.len() - 1;
    let sign = c[0].signum();
    for r in [&mut *a, &mut *b, &mut *da, &mut *db] {
        r.fill(0.0);
    }
    for (j, v) in c.iter().step_by(2).enumerate() {
        a[j] = *v;
    }
    for (j, v) in c.iter().skip(1).step_by(2).enumerate() {
        b[j] = *v;
    }
    // a = row i−2, b = row i−1; da, db their absolute rounding-error bounds
    let (mut a, mut b, mut da, mut db) = (a, b, da, db);
    for i in 1..=n {
        // the bound of b[0] must leave its sign determined
        let rel = db[0] / b[0].abs();
        if rel.is_nan() || rel >= ROUTH_MAX_RELATIVE_ERROR {
            return if b[0] == 0.0 && db[0] == 0.0 {
                Ok(false)
            } else {
                Err(lost(if rel.is_nan() { f64::INFINITY } else { rel }))
            };
        }
        if b[0] * sign <= 0.0 {
            return Ok(false);
        }
        if i == n {
            break;
        }
        let len = (n - i - 1) / 2 + 1;
        let (a0, b0, da0, db0) = (a[0], b[0], da[0], db[0]);
        for j in 0..len {
            let (a1, b1) = (a[j + 1], b[j + 1]);
            let (t1, t2) = (b0 * a1, a0 * b1);
            let d = t1 - t2;
            let num = a1.abs() * db0
                + b0.abs() * da[j + 1]
                + b1.abs() * da0
                + a0.abs() * db[j + 1]
                + 2.0 * u * (t1.abs() + t2.abs());
            // Same zero test as RouthTable: cancellation below ROUTH_ZERO_TOL is a zero.
            let (v, e) = if d.abs() <= ROUTH_ZERO_TOL * (t1.abs() + t2.abs()) {
                (0.0, 0.0)
            } else {
                let v = d / b0;
                (v, num / b0.abs() + v.abs() * (db0 / b0.abs() + u))
            };
            if !v.is_finite() {
                return Err(Error::Overflow {
                    what: "Hurwitz test (a Routh-table entry)",
                });
            }
            a[j] = v;
            da[j] = e;
        }
        a[len..].fill(0.0);
        da[len..].fill(0.0);
        core::mem::swap(&mut a, &mut b);
        core::mem::swap(&mut da, &mut db);
    }
    Ok(true)
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn series_arithmetic() {
        let e = Series::epsilon();
        let two = Series::constant(2.0);
        // (2 + ε)·(1/ε) = 2/ε + 1
        let s = Series::sub(&two, &e.scale(-1.0), 8).mul(&e.inv(8), 8);
        assert_eq!((s.order, s.c.clone()), (-1, vec![2.0, 1.0]));
        assert_eq!(s.limit(), f64::INFINITY);
        // Exact cancellation leaves the next order: (1 + ε) − 1 = ε.
        let one = Series::constant(1.0);
        let d = Series::sub(&Series::sub(&one, &e.scale(-1.0), 8), &one, 8);
        assert_eq!((d.order, d.leading()), (1, 1.0));
        // 1/(1 − ε) = 1 + ε + ε² + …
        let inv = Series::sub(&one, &e, 8).inv(4);
        assert_eq!(inv.c, vec![1.0, 1.0, 1.0, 1.0]);
    }

    #[test]
    fn noise_coefficients_are_dropped_scale_invariantly() {
        assert_eq!(
            clean_coefficients(&[1.0, 1e-17, 2.0]).0,
            vec![1.0, 0.0, 2.0]
        );
        // (s + 1e-16)(s + 1): small but genuine.
        let c = [1.0, 1.0 + 1e-16, 1e-16];
        assert_eq!(clean_coefficients(&c).0, c.to_vec());
        // Frequency scaling does not change the verdict: p(1000 s).
        assert_eq!(
            clean_coefficients(&[1e6, 1e-14, 2.0]).0,
            vec![1e6, 0.0, 2.0]
        );
    }

    #[test]
    fn display_marks_epsilon_entries() {
        let t = RouthTable::from_coeffs(&[1.0, 1.0, 2.0, 2.0, 3.0]).unwrap();
        let s = t.to_string();
        assert!(s.lines().nth(2).unwrap().starts_with("s^2 | ε"), "{s}");
        assert!(s.lines().nth(3).unwrap().contains("/ε"), "{s}");
        assert_eq!(fmt_g(284.365_671_641_791, 6), "284.366");
        assert_eq!(fmt_g(-2.5e-7, 3), "-2.5e-7");
    }
}
