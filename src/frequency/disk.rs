//! Disk margins of a SISO loop: how much simultaneous gain **and** phase variation the loop
//! tolerates, after Seiler, Packard & Gahinet, "An introduction to disk margins", IEEE Control
//! Systems Magazine 40(5), 78–95, 2020 (arXiv:2003.04771). Numbered equations below are theirs.
//!
//! # The disk of perturbations
//! The nominal loop `L` (negative feedback, `S = 1/(1 + L)`, `T = L/(1 + L)`) is perturbed to
//! `L·f` by a complex factor `f` in the disk
//!
//! ```text
//! D(α, σ) = { f = (1 + (1 − σ)/2·δ) / (1 − (1 + σ)/2·δ)  :  δ ∈ ℂ, |δ| < α }
//! ```
//!
//! `f = 1` (δ = 0) is the nominal loop. The size α ≥ 0 scales the disk and the **skew** σ
//! (any real number) biases it towards gain increase (σ > 0) or decrease (σ < 0): σ = 0 is the
//! balanced disk, σ = 1 the disk of the classical "stability margin" `1/‖S‖∞`, σ = −1 that of
//! `1/‖T‖∞`.
//!
//! # The disk margin
//! Substituting f into `1 + L·f = 0` gives `1 − δ·(S + (σ − 1)/2) = 0`, so by the small-gain
//! theorem the perturbed loop is stable for every f in D(α, σ) exactly when the nominal loop
//! is stable and α ≤ α_max with
//!
//! ```text
//! α_max = 1 / ‖S + (σ − 1)/2‖∞        (balanced σ = 0: 1/‖S − ½‖∞ = 2/‖S − T‖∞)
//! ```
//!
//! (the paper's eq. (16); MATLAB's `diskmargin` and python-control's `disk_margins` use the
//! same definition). The frequency where the supremum is attained is the worst-case frequency
//! ω₀; there `f₀ = f(δ₀)` with `δ₀ = 1/(S(jω₀) + (σ − 1)/2)` is a destabilising factor on the
//! boundary of the disk.
//!
//! # Disk-based gain and phase margins
//! Every real `f` in the disk is a gain the loop tolerates, every `e^{jθ}` in it a phase. With
//! `a = (1 − σ)/2`, `b = (1 + σ)/2` (so a + b = 1) the real-axis intercepts are
//!
//! ```text
//! γ_min = (2 − α(1 − σ)) / (2 + α(1 + σ)),    γ_max = (2 + α(1 − σ)) / (2 − α(1 + σ)),
//! ```
//!
//! with `γ_max = ∞` once `α(1 + σ) ≥ 2` (the disk becomes a half-plane or the outside of a
//! circle). [`DiskMargin`] reports the interval of **positive** gains around 1 inside the
//! disk: `γ_min` is clamped at 0 (a disk reaching past 0 tolerates switching the loop off) and,
//! for σ < −1 where the disk turns inside out on the left, the bound that applies is kept.
//! The phase margin follows from `|δ(e^{jθ})| < α` with `δ(f) = (f − 1)/(a + b·f)`:
//!
//! ```text
//! cos φ = (4 − α²(1 + σ²)) / (4 + α²(1 − σ²))     (= (1 + γ_min·γ_max)/(γ_min + γ_max))
//! ```
//!
//! and φ = 180° when the right-hand side is ≤ −1 or its denominator is ≤ 0 (the whole unit
//! circle lies in the disk); the balanced case reduces to φ = 2·atan(α/2). python-control
//! reports ∞ instead of 180° in that case and 90° whenever γ_max = ∞; both are special cases
//! of the formula above only for σ = 0.
//!
//! # Method
//! `S + (σ − 1)/2 = (D + (σ − 1)/2·(N + D)) / (N + D)` for `L = N/D` is realised in
//! controllable canonical form and its H∞ norm is computed by
//! [`StateSpace::hinf_norm`] (level-set method, relative accuracy ~1e-12; discrete loops by
//! the bilinear map, the frequency in rad/s ≤ π/Ts). Where `|S + (σ − 1)/2|` is flat (e.g.
//! L = k/s, balanced) every frequency is a worst case and the one reported is the one the
//! H∞ algorithm settles on.
//!
//! # An unstable loop has disk margin 0
//! The margin measures the distance to instability of a stable loop. When the closed loop is
//! not strictly stable (a root of N + D with Re ≥ 0, or |z| ≥ 1 in discrete time) or is
//! ill-posed (`1 + L(∞) = 0`), [`disk_margin`] returns [`DiskMargin::unstable`]: α = 0, the
//! degenerate gain interval [1, 1] (not even the nominal gain is tolerated), φ = 0 and a NaN
//! frequency. This is a value rather than an error so that loop-at-a-time tables stay
//! complete; test `alpha > 0`. Common factors of N and D count as modes of the loop: an unstable
//! pole-zero cancellation gives 0 (the loop is internally unstable).
//!
//! # Example
//! The paper's example L = 25/(s³ + 10s² + 10s + 10): the balanced disk margin is α ≈ 0.46,
//! i.e. gains [0.63, 1.59] (±4.05 dB) together with ±25.8°, against the classical GM = 3.6 and
//! PM = 29.1°. The paper reads the worst-case frequency off a grid as ≈ 1.94 rad/s; the peak
//! of |S − ½| is at 1.9550 rad/s (α = 0.458093, confirmed by sampling at 1e-6 rad/s steps).
//! ```
//! use kendali::{TransferFunction, frequency::{disk_margin, margins}};
//! let l = TransferFunction::new(&[25.0], &[1.0, 10.0, 10.0, 10.0])?;
//! let dm = disk_margin(&l, 0.0)?;
//! assert!((dm.alpha - 0.458093).abs() < 1e-6 && (dm.frequency.unwrap() - 1.9550).abs() < 1e-3);
//! assert!((dm.gain_min - 0.63).abs() < 5e-3 && (dm.gain_max - 1.59).abs() < 5e-3);
//! assert!((dm.phase_margin_deg - 25.8).abs() < 0.05);
//! let classical = margins(&l)?;
//! assert!(dm.gain_max < classical.gain_margin && dm.phase_margin_deg < classical.phase_margin_deg);
//! # Ok::<(), kendali::Error>(())
//! ```

use core::f64::consts::PI;

use crate::{Error, Result, StateSpace, TransferFunction};

/// A disk margin: the largest disk D(α, σ) of simultaneous gain and phase variations the loop
/// tolerates, with the gain interval and phase margin it guarantees and the worst-case
/// frequency. See the [module docs](self) for the formulas.
///
/// # Examples
/// ```
/// use kendali::{TransferFunction, frequency::disk_margin};
/// // L = 2/(s + 1): S − ½ = (s − 1)/(2(s + 3)) peaks at ∞ with ½, so α = 2 and every
/// // positive gain, with ±90°, is tolerated.
/// let dm = disk_margin(&TransferFunction::new(&[2.0], &[1.0, 1.0])?, 0.0)?;
/// assert!((dm.alpha - 2.0).abs() < 1e-12 && dm.frequency == Some(f64::INFINITY));
/// assert_eq!(dm.gain_max, f64::INFINITY);
/// assert!(dm.gain_min.abs() < 1e-12 && (dm.phase_margin_deg - 90.0).abs() < 1e-9);
/// # Ok::<(), kendali::Error>(())
/// ```
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct DiskMargin {
    /// The disk margin α_max = 1/‖S + (σ − 1)/2‖∞ (0 for an unstable loop, ∞ when
    /// S + (σ − 1)/2 vanishes identically).
    pub alpha: f64,
    /// The skew σ the disk was computed with.
    pub skew: f64,
    /// Lower end of the disk-based gain margin, in [0, 1]: every gain in
    /// [`gain_min`](Self::gain_min), [`gain_max`](Self::gain_max) keeps the loop stable.
    pub gain_min: f64,
    /// Upper end of the disk-based gain margin, in [1, ∞].
    pub gain_max: f64,
    /// `20·log₁₀(gain_min)` in dB (−∞ when `gain_min` = 0).
    pub gain_min_db: f64,
    /// `20·log₁₀(gain_max)` in dB (∞ when `gain_max` = ∞).
    pub gain_max_db: f64,
    /// Disk-based phase margin in degrees, in [0°, 180°]: every phase change within ± this
    /// value keeps the loop stable.
    pub phase_margin_deg: f64,
    /// The worst-case frequency ω₀ in rad/s, where `|S + (σ − 1)/2|` peaks (0 for dc, ∞ for
    /// the high-frequency limit, ≤ π/Ts for a discrete loop); `None` for an unstable loop,
    /// which has no worst-case frequency.
    pub frequency: Option<f64>,
}

impl DiskMargin {
    /// The gain interval and phase margin of the disk D(α, σ), reported at `frequency`
    /// (MATLAB's `dm2gm`; see the [module docs](self) for the formulas). A NaN frequency is
    /// stored as `None` (no worst-case frequency).
    ///
    /// # Errors
    /// [`Error::InvalidParameter`] unless α ≥ 0 (∞ allowed) and σ is finite.
    ///
    /// # Examples
    /// MATLAB's `dm2gm(0.6, 0.75)` documentation example: gains [0.6066, 2.2632], ±34.2267°.
    /// ```
    /// use kendali::frequency::DiskMargin;
    /// let d = DiskMargin::from_alpha(0.6, 0.75, 1.0)?;
    /// assert!((d.gain_min - 1.85 / 3.05).abs() < 1e-15 && (d.gain_max - 2.15 / 0.95).abs() < 1e-15);
    /// assert!((d.phase_margin_deg - 34.2267).abs() < 1e-4);
    /// // balanced: γ_max = 1/γ_min = (2 + α)/(2 − α) and φ = 2·atan(α/2)
    /// let b = DiskMargin::from_alpha(0.5, 0.0, 1.0)?;
    /// assert!((b.gain_max - 2.5 / 1.5).abs() < 1e-15 && (b.gain_min * b.gain_max - 1.0).abs() < 1e-15);
    /// assert!((b.phase_margin_deg - 2.0 * 0.25f64.atan().to_degrees()).abs() < 1e-12);
    /// # Ok::<(), kendali::Error>(())
    /// ```
    pub fn from_alpha(alpha: f64, skew: f64, frequency: f64) -> Result<DiskMargin> {
        if alpha.is_nan() || alpha < 0.0 {
            return Err(Error::InvalidParameter {
                name: "alpha",
                value: alpha,
                reason: "the disk size must be >= 0 (infinity allowed)",
            });
        }
        if !skew.is_finite() {
            return Err(Error::InvalidParameter {
                name: "skew",
                value: skew,
                reason: "the skew sigma must be finite (0 = balanced, 1 = S, -1 = T)",
            });
        }
        let (gain_min, gain_max) = gain_interval(alpha, skew);
        Ok(DiskMargin {
            alpha,
            skew,
            gain_min,
            gain_max,
            gain_min_db: 20.0 * gain_min.log10(),
            gain_max_db: 20.0 * gain_max.log10(),
            phase_margin_deg: phase_margin_deg(alpha, skew),
            frequency: (!frequency.is_nan()).then_some(frequency),
        })
    }

    /// The margin of a loop that is not stable: α = 0, gains [1, 1] (0 dB), 0° and no
    /// frequency.
    ///
    /// # Examples
    /// ```
    /// use kendali::{TransferFunction, frequency::{disk_margin, DiskMargin}};
    /// let l = TransferFunction::new(&[1.0], &[1.0, -1.0])?; // 1/(s − 1): 1 + L = s/(s − 1)
    /// let dm = disk_margin(&l, 0.0)?;
    /// assert_eq!(dm.alpha, 0.0);
    /// assert_eq!((dm.gain_min, dm.gain_max, dm.phase_margin_deg), (1.0, 1.0, 0.0));
    /// assert!(dm.frequency.is_none() && DiskMargin::unstable(0.0).alpha == 0.0);
    /// # Ok::<(), kendali::Error>(())
    /// ```
    #[must_use]
    pub fn unstable(skew: f64) -> DiskMargin {
        DiskMargin {
            alpha: 0.0,
            skew,
            gain_min: 1.0,
            gain_max: 1.0,
            gain_min_db: 0.0,
            gain_max_db: 0.0,
            phase_margin_deg: 0.0,
            frequency: None,
        }
    }
}

/// "disk margin α = 0.458093 (σ = 0): gains [0.626, 1.597] ([-4.07, 4.07] dB), ±25.6° at
/// 1.955 rad/s" with every number by the crate's rule; "at no frequency (unstable loop)"
/// when there is none.
///
/// ```
/// use kendali::{TransferFunction, frequency::disk_margin};
/// let l = TransferFunction::new(&[1.0], &[1.0, -1.0])?;
/// let text = disk_margin(&l, 0.0)?.to_string();
/// assert!(text.starts_with("disk margin α = 0 (σ = 0)") && text.ends_with("(unstable loop)"), "{text}");
/// # Ok::<(), kendali::Error>(())
/// ```
impl core::fmt::Display for DiskMargin {
    fn fmt(&self, f: &mut core::fmt::Formatter<'_>) -> core::fmt::Result {
        use crate::format::Num;
        write!(
            f,
            "disk margin α = {} (σ = {}): gains [{}, {}] ([{}, {}] dB), ±{}°",
            Num(self.alpha),
            Num(self.skew),
            Num(self.gain_min),
            Num(self.gain_max),
            Num(self.gain_min_db),
            Num(self.gain_max_db),
            Num(self.phase_margin_deg)
        )?;
        match self.frequency {
            Some(w) => write!(f, " at {} rad/s", Num(w)),
            None => f.write_str(" at no frequency (unstable loop)"),
        }
    }
}

/// f(δ) = (1 + a·δ)/(1 − b·δ).
fn disk_map(a: f64, b: f64, delta: f64) -> f64 {
    (1.0 + a * delta) / (1.0 - b * delta)
}

/// The interval of positive real gains around 1 inside D(α, σ). f(δ) is increasing in real δ
/// between its poles (f′ = (a + b)/(1 − bδ)² = 1/(1 − bδ)²), so sweeping δ from 0 to ±α gives
/// the two ends unless the pole δ = 1/b is met first.
fn gain_interval(alpha: f64, skew: f64) -> (f64, f64) {
    let a = 0.5 * (1.0 - skew);
    let b = 0.5 * (1.0 + skew);
    if alpha == 0.0 {
        return (1.0, 1.0);
    }
    // δ → +α
    let upper = if b > 0.0 && b * alpha >= 1.0 {
        f64::INFINITY
    } else if alpha.is_infinite() {
        if b == 0.0 {
            f64::INFINITY
        } else {
            -a / b
        }
    } else {
        disk_map(a, b, alpha)
    };
    // δ → −α: through the pole (b < 0) f runs to −∞, so it crosses 0 first.
    let lower = if b < 0.0 && -b * alpha >= 1.0 {
        0.0
    } else if alpha.is_infinite() {
        if b == 0.0 {
            0.0
        } else {
            (-a / b).max(0.0)
        }
    } else {
        disk_map(a, b, -alpha).max(0.0)
    };
    (lower, upper)
}

/// The half-width of the arc of the unit circle inside D(α, σ), in degrees:
/// e^{jθ} ∈ D ⇔ P·cos θ > Q with P = 4 + α²(1 − σ²), Q = 4 − α²(1 + σ²).
fn phase_margin_deg(alpha: f64, skew: f64) -> f64 {
    if alpha == 0.0 {
        return 0.0;
    }
    if alpha.is_infinite() {
        // Q/P → −(1 + σ²)/(1 − σ²) ≤ −1, or P → −∞: the whole circle.
        return 180.0;
    }
    let a2 = alpha * alpha;
    let p = 4.0 + a2 * (1.0 - skew * skew);
    let q = 4.0 - a2 * (1.0 + skew * skew);
    if p <= 0.0 {
        return 180.0;
    }
    (q / p).clamp(-1.0, 1.0).acos() * 180.0 / PI
}

/// The disk margin of the SISO loop `l` with skew `skew` (σ = 0 balanced, the usual choice;
/// σ = 1 gives 1/‖S‖∞, σ = −1 gives 1/‖T‖∞): α_max = 1/‖S + (σ − 1)/2‖∞ by the H∞ norm of a
/// state-space realisation, with the disk-based gain interval, phase margin and worst-case
/// frequency. Continuous or discrete. An unstable or ill-posed closed loop gives
/// [`DiskMargin::unstable`] (α = 0). See the [module docs](self) for the formulas and source.
///
/// The disk-based margins are never larger than the classical ones: every gain in
/// [γ_min, γ_max] and every phase within ±φ is tolerated on its own, so the classical gain
/// margins lie outside the interval and the classical phase margin is at least φ.
///
/// # Errors
/// [`Error::InvalidParameter`] for a non-finite skew; [`Error::NotConverged`] from the
/// eigenvalue or H∞ iterations.
///
/// # Examples
/// L = k/s: S = s/(s + k), S − ½ = (s − k)/(2(s + k)) is all-pass with gain ½, so α = 2: the
/// balanced disk is the half-plane Re f > 0, i.e. gains [0, ∞) and ±90°, as classically.
/// ```
/// use kendali::{TransferFunction, frequency::disk_margin};
/// let dm = disk_margin(&TransferFunction::new(&[3.0], &[1.0, 0.0])?, 0.0)?;
/// assert!((dm.alpha - 2.0).abs() < 1e-10);
/// assert!(dm.gain_min < 1e-10 && dm.gain_max > 1e9);
/// assert!((dm.phase_margin_deg - 90.0).abs() < 1e-8);
/// // σ = 1: α = 1/‖S‖∞ = 1 (|S| → 1 as ω → ∞), gains [1/2, ∞)
/// let s = disk_margin(&TransferFunction::new(&[3.0], &[1.0, 0.0])?, 1.0)?;
/// assert!((s.alpha - 1.0).abs() < 1e-10 && (s.gain_min - 0.5).abs() < 1e-10);
/// assert_eq!(s.gain_max, f64::INFINITY);
/// # Ok::<(), kendali::Error>(())
/// ```
pub fn disk_margin(l: &TransferFunction, skew: f64) -> Result<DiskMargin> {
    // validate σ before any work
    DiskMargin::from_alpha(0.0, skew, f64::NAN)?;
    let (n, d) = (l.num(), l.den());
    let closed = n.try_add(d)?; // numerator of 1 + L
    if closed.is_zero() || closed.degree() < d.degree() {
        // 1 + L ≡ 0, or 1 + L(∞) = 0: S is not proper, the loop is ill-posed.
        return Ok(DiskMargin::unstable(skew));
    }
    let c = 0.5 * (skew - 1.0);
    let shifted = TransferFunction::from_polynomials(
        d.try_add(&closed.try_scale(c)?)?,
        closed,
        l.sample_time(),
    )?;
    let ss = StateSpace::from_transfer_function(&shifted)?;
    if !ss.is_stable()? {
        return Ok(DiskMargin::unstable(skew));
    }
    let h = ss.hinf_norm()?;
    let alpha = if h.norm > 0.0 {
        1.0 / h.norm
    } else {
        f64::INFINITY
    };
    DiskMargin::from_alpha(alpha, skew, h.peak_frequency)
}

#[cfg(test)]
mod tests {
    use super::*;

    /// The boundary of the disk, sampled: every boundary point's gain/phase lies on or
    /// outside the reported interval and arc.
    #[test]
    fn interval_and_arc_match_the_sampled_disk() {
        for &skew in &[-3.0, -1.5, -1.0, -0.5, 0.0, 0.4, 1.0, 2.5] {
            for &alpha in &[0.05, 0.3, 0.9, 1.3, 2.0, 2.7, 6.0] {
                let dm = DiskMargin::from_alpha(alpha, skew, 0.0).unwrap();
                let (a, b) = (0.5 * (1.0 - skew), 0.5 * (1.0 + skew));
                // Points strictly inside the disk along the positive real axis and the circle.
                let inside = |f: num_complex::Complex64| {
                    let delta = (f - 1.0) / (f * b + a);
                    delta.norm() < alpha
                };
                let g = |x: f64| num_complex::Complex64::new(x, 0.0);
                if dm.gain_max.is_finite() {
                    assert!(inside(g(dm.gain_max * (1.0 - 1e-9))), "{skew} {alpha}");
                    assert!(!inside(g(dm.gain_max * (1.0 + 1e-9))), "{skew} {alpha}");
                } else {
                    assert!(inside(g(1e9)) || b < 0.0, "{skew} {alpha}");
                }
                if dm.gain_min > 0.0 {
                    assert!(inside(g(dm.gain_min * (1.0 + 1e-9))), "{skew} {alpha}");
                    assert!(!inside(g(dm.gain_min * (1.0 - 1e-9))), "{skew} {alpha}");
                } else {
                    assert!(inside(g(1e-9)), "{skew} {alpha}");
                }
                let phi = dm.phase_margin_deg.to_radians();
                let e = |t: f64| num_complex::Complex64::from_polar(1.0, t);
                assert!(inside(e(phi * (1.0 - 1e-7))), "{skew} {alpha}");
                if dm.phase_margin_deg < 180.0 {
                    assert!(!inside(e(phi * (1.0 + 1e-7))), "{skew} {alpha}");
                }
            }
        }
    }

    #[test]
    fn invalid_arguments_are_typed_errors() {
        assert!(matches!(
            DiskMargin::from_alpha(-1.0, 0.0, 0.0),
            Err(Error::InvalidParameter { name: "alpha", .. })
        ));
        let l = TransferFunction::new(&[1.0], &[1.0, 1.0]).unwrap();
        assert!(matches!(
            disk_margin(&l, f64::NAN),
            Err(Error::InvalidParameter { name: "skew", .. })
        ));
    }
}
