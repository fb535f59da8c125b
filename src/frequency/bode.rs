//! Bode data (magnitude, unwrapped phase) and the raw frequency response for Nyquist plots.
//!
//! # Example
//! A lightly damped resonance G = 1/(s² + 0.2 s + 1) (ζ = 0.1): at ω = 1, G = 1/(0.2j), so
//! |G| = 5 (13.98 dB) and ∠G = −90°; at ω = 10, G = 1/(−99 + 2j), so ∠G = −180° + atan(2/99)
//! ≈ −178.84°, on its way to the −180° of a second-order lag. The magnitudes are |G(jω)| of
//! the raw frequency response.
//! ```rust
//! use kendali::{TransferFunction, frequency::{bode, frequency_response}};
//! let g = TransferFunction::new(&[1.0], &[1.0, 0.2, 1.0])?;
//! let w = [0.0, 1.0, 10.0];
//! let b = bode(&g, &w)?;
//! assert!((b.magnitude[1] - 5.0).abs() < 1e-12 && (b.phase_deg[1] + 90.0).abs() < 1e-9);
//! assert!((b.magnitude_db[1] - 20.0 * 5f64.log10()).abs() < 1e-12);
//! assert!((b.phase_deg[2] + 180.0 - (2.0f64 / 99.0).atan().to_degrees()).abs() < 1e-9);
//! let r = frequency_response(&g, &w);
//! assert!(b.magnitude.iter().zip(&r).all(|(m, z)| (m - z.norm()).abs() < 1e-15));
//! # Ok::<(), kendali::Error>(())
//! ```

use core::f64::consts::PI;

use num_complex::Complex64;

use crate::polynomial::robust_roots;
use crate::{Error, Result, TransferFunction};

/// `n` points from 10^`start` to 10^`stop`, equally spaced in log₁₀ (numpy's `logspace`).
///
/// # Panics
/// If `n < 2`, if `n` exceeds [`MAX_GRID_POINTS`](crate::response::MAX_GRID_POINTS)
/// (checked before allocating, so an absurd count is a message, not an abort), or if `start`
/// or `stop` is not finite or 10^start, 10^stop is not a finite positive number (|exponent|
/// above about 307).
///
/// ```
/// let w = kendali::frequency::logspace(-1.0, 1.0, 3);
/// assert!((w[0] - 0.1).abs() < 1e-15 && (w[1] - 1.0).abs() < 1e-15 && (w[2] - 10.0).abs() < 1e-13);
/// ```
#[must_use]
#[track_caller]
pub fn logspace(start: f64, stop: f64, n: usize) -> Vec<f64> {
    assert!(n >= 2, "logspace needs at least two points");
    let limit = crate::response::MAX_GRID_POINTS;
    assert!(
        n <= limit,
        "logspace: {n} points exceeds the limit {limit} (response::MAX_GRID_POINTS)"
    );
    for (name, e) in [("start", start), ("stop", stop)] {
        let v = 10f64.powf(e);
        assert!(
            e.is_finite() && v.is_finite() && v > 0.0,
            "logspace: 10^{name} must be a finite positive frequency, got 10^{e:e}"
        );
    }
    (0..n)
        .map(|i| 10f64.powf(start + (stop - start) * i as f64 / (n - 1) as f64))
        .collect()
}

/// G(jω) (or G(e^{jωTs})) at each frequency — the Nyquist plot's points.
///
/// ```
/// use kendali::{TransferFunction, frequency::frequency_response};
/// let g = TransferFunction::new(&[1.0], &[1.0, 1.0])?;
/// let r = frequency_response(&g, &[0.0, 1.0]);
/// assert_eq!(r[0].re, 1.0);
/// assert!((r[1].im + 0.5).abs() < 1e-15);
/// # Ok::<(), kendali::Error>(())
/// ```
#[must_use]
pub fn frequency_response(g: &TransferFunction, omega: &[f64]) -> Vec<Complex64> {
    omega.iter().map(|&w| g.freq_response(w)).collect()
}

/// Bode data on a frequency grid.
#[derive(Clone, Debug, PartialEq)]
pub struct Bode {
    /// Frequencies in rad/s.
    pub omega: Vec<f64>,
    /// |G| (absolute, not dB).
    pub magnitude: Vec<f64>,
    /// 20·log₁₀|G| in dB.
    pub magnitude_db: Vec<f64>,
    /// Phase in degrees, unwrapped continuously (see the [module docs](super)).
    pub phase_deg: Vec<f64>,
}

/// Bode magnitude and unwrapped phase of `g` at the frequencies `omega` (rad/s, ≥ 0).
///
/// The phase at each ω is the exact arg G(jω) moved by the multiple of 360° that brings it
/// nearest to the sum of the pole and zero contributions arg(jω − zᵢ) − arg(jω − pᵢ) (plus
/// 180° for a negative high-frequency gain), which is continuous in ω: integrators start at
/// −90° each, a first-order lag ends at −90°, and no ±360° jumps appear.
///
/// # Errors
/// [`Error::InvalidParameter`] for a negative or non-finite frequency; [`Error::NotConverged`]
/// from the root finder (not seen in practice).
///
/// # Examples
/// ```
/// use kendali::{TransferFunction, frequency::{bode, logspace}};
/// // 1/(s (s + 1)²): phase from −90° down to −270°, never wrapped to +90°.
/// let g = TransferFunction::new(&[1.0], &[1.0, 2.0, 1.0, 0.0])?;
/// let b = bode(&g, &logspace(-3.0, 3.0, 200))?;
/// assert!((b.phase_deg[0] + 90.0).abs() < 0.2);
/// assert!((b.phase_deg[199] + 270.0).abs() < 0.2);
/// assert!(b.phase_deg.windows(2).all(|w| (w[1] - w[0]).abs() < 10.0));
/// assert!((b.magnitude_db[0] - 60.0).abs() < 1e-3);
/// # Ok::<(), kendali::Error>(())
/// ```
pub fn bode<L: super::SisoLoop + ?Sized>(g: &L, omega: &[f64]) -> Result<Bode> {
    match g.as_loop() {
        super::LoopRef::Rational(tf) => rational_bode(tf, omega),
        super::LoopRef::Delayed(d) => super::delayed::bode(d, omega),
    }
}

pub(super) fn rational_bode(g: &TransferFunction, omega: &[f64]) -> Result<Bode> {
    if let Some(&w) = omega.iter().find(|w| !(w.is_finite() && **w >= 0.0)) {
        return Err(Error::InvalidParameter {
            name: "omega",
            value: w,
            reason: "frequencies must be finite and ≥ 0",
        });
    }
    let zeros = if g.num().is_zero() {
        Vec::new()
    } else {
        robust_roots(g.num())?
    };
    let poles = robust_roots(g.den())?;
    let gain_arg = if g.num().leading() / g.den().leading() < 0.0 {
        PI
    } else {
        0.0
    };
    let mut out = Bode {
        omega: omega.to_vec(),
        magnitude: Vec::with_capacity(omega.len()),
        magnitude_db: Vec::with_capacity(omega.len()),
        phase_deg: Vec::with_capacity(omega.len()),
    };
    let ts = g.sample_time();
    // The branch reference only has to be right to within ±π: it is a sum of continuous
    // factor phases (conjugate pairs merged into one quadratic factor) from a polynomial
    // arctangent accurate to 2e-5 rad, so one exact `atan2` per frequency (of G itself) is
    // left. Beyond 10⁴ factors the approximation errors could add up: exact then.
    let zf = Factors::new(&zeros);
    let pf = Factors::new(&poles);
    let exact_reference = zeros.len() + poles.len() > 10_000;
    for &w in omega {
        let x = match ts {
            None => Complex64::new(0.0, w),
            Some(ts) => Complex64::from_polar(1.0, w * ts),
        };
        let reference = if exact_reference {
            let contribution =
                |roots: &[Complex64]| roots.iter().map(|r| factor_arg(w, ts, *r)).sum::<f64>();
            gain_arg + contribution(&zeros) - contribution(&poles)
        } else {
            gain_arg + zf.phase(w, x, ts) - pf.phase(w, x, ts)
        };
        let v = g.eval(x);
        let exact = v.arg();
        let phase = exact + 2.0 * PI * ((reference - exact) / (2.0 * PI)).round();
        let mag2 = v.norm_sqr();
        let mag = if mag2.is_finite() && mag2 > f64::MIN_POSITIVE {
            mag2.sqrt()
        } else {
            v.norm()
        };
        out.magnitude.push(mag);
        out.magnitude_db.push(20.0 * mag.log10());
        out.phase_deg.push(phase.to_degrees());
    }
    Ok(out)
}

/// arctan(x) for |x| ≤ 1 to within 2e-5 rad (Abramowitz & Stegun 4.4.49).
fn atan_unit(x: f64) -> f64 {
    let x2 = x * x;
    x * (0.999_866 + x2 * (-0.330_299_5 + x2 * (0.180_141 + x2 * (-0.085_133 + x2 * 0.020_835_1))))
}

/// atan2(y, x) to within 2e-5 rad, principal value in [−π, π], with `atan2`'s signed-zero
/// convention (atan2(−0, −1) = −π).
fn fast_atan2(y: f64, x: f64) -> f64 {
    if x == 0.0 && y == 0.0 {
        return 0.0;
    }
    if x.abs() >= y.abs() {
        let a = atan_unit(y / x);
        if x.is_sign_positive() {
            a
        } else if y.is_sign_positive() {
            a + PI
        } else {
            a - PI
        }
    } else {
        let a = atan_unit(x / y);
        if y > 0.0 {
            0.5 * PI - a
        } else {
            -0.5 * PI - a
        }
    }
}

/// The roots of a polynomial as factors whose phase along the frequency axis is computed
/// continuously: real roots, and conjugate pairs (a ± jb) as one quadratic factor.
struct Factors {
    real: Vec<f64>,
    /// (a, b² + a², |r| ≤ 1) per conjugate pair
    pairs: Vec<(f64, f64, Complex64)>,
    /// roots without a conjugate partner (not produced for real polynomials)
    single: Vec<Complex64>,
}

impl Factors {
    fn new(roots: &[Complex64]) -> Factors {
        let mut f = Factors {
            real: Vec::new(),
            pairs: Vec::new(),
            single: Vec::new(),
        };
        let mut i = 0;
        while i < roots.len() {
            let r = roots[i];
            if r.im == 0.0 {
                f.real.push(r.re);
                i += 1;
            } else if i + 1 < roots.len() && roots[i + 1] == r.conj() {
                f.pairs.push((r.re, r.norm_sqr(), r));
                i += 2;
            } else {
                f.single.push(r);
                i += 1;
            }
        }
        f
    }

    /// Σ of the continuous factor phases at ω (x = jω or e^{jωTs}), to within 2e-5 rad each.
    fn phase(&self, w: f64, x: Complex64, ts: Option<f64>) -> f64 {
        let mut sum = 0.0;
        match ts {
            None => {
                for &r in &self.real {
                    sum += if r > 0.0 {
                        PI + fast_atan2(-w, r)
                    } else {
                        fast_atan2(w, -r)
                    };
                }
                for &(a, m2, _) in &self.pairs {
                    // (jω − r)(jω − r̄) = (|r|² − ω²) − 2aω·j
                    let re = m2 - w * w;
                    let im = -2.0 * a * w;
                    sum += if a > 0.0 {
                        2.0 * PI + fast_atan2(im, re)
                    } else {
                        fast_atan2(im.abs(), re)
                    };
                }
            }
            Some(ts) => {
                let th = w * ts;
                let xc = x.conj();
                for &r in &self.real {
                    let r = Complex64::from(r);
                    sum += discrete_factor(th, x, xc, r);
                }
                for &(_, m2, r) in &self.pairs {
                    if m2 <= 1.0 {
                        // 2θ + arg((1 − r·x̄)(1 − r̄·x̄)), each factor in the right half-plane
                        let p = (Complex64::new(1.0, 0.0) - r * xc)
                            * (Complex64::new(1.0, 0.0) - r.conj() * xc);
                        sum += 2.0 * th + fast_atan2(p.im, p.re);
                    } else {
                        let p = (Complex64::new(1.0, 0.0) - x / r)
                            * (Complex64::new(1.0, 0.0) - x / r.conj());
                        sum += fast_atan2(-r.im, -r.re)
                            + fast_atan2(r.im, -r.re)
                            + fast_atan2(p.im, p.re);
                    }
                }
            }
        }
        for &r in &self.single {
            sum += factor_arg(w, ts, r);
        }
        sum
    }
}

/// One discrete factor's continuous phase (see [`factor_arg`]), with the fast arctangent.
fn discrete_factor(th: f64, x: Complex64, xc: Complex64, r: Complex64) -> f64 {
    if r.norm_sqr() <= 1.0 {
        let p = Complex64::new(1.0, 0.0) - r * xc;
        th + fast_atan2(p.im, p.re)
    } else {
        let p = Complex64::new(1.0, 0.0) - x / r;
        fast_atan2(-r.im, -r.re) + fast_atan2(p.im, p.re)
    }
}

/// arg(x − r) on a branch that is continuous in ω ≥ 0, for x = jω (continuous time) or
/// x = e^{jωTs} (discrete time).
///
/// Continuous: for Re r ≤ 0, Re(jω − r) ≥ 0 and the principal value is continuous; for Re r > 0
/// use π + arg(r − jω). Discrete: for |r| ≤ 1, arg(e^{jθ} − r) = θ + arg(1 − r·e^{−jθ}) whose
/// second term has positive real part; for |r| > 1, arg(−r) + arg(1 − e^{jθ}/r).
pub(crate) fn factor_arg(w: f64, ts: Option<f64>, r: Complex64) -> f64 {
    match ts {
        None => {
            let x = Complex64::new(0.0, w);
            if r.re > 0.0 {
                PI + (r - x).arg()
            } else {
                (x - r).arg()
            }
        }
        Some(ts) => {
            let th = w * ts;
            let x = Complex64::from_polar(1.0, th);
            if r.norm() <= 1.0 {
                th + (Complex64::new(1.0, 0.0) - r * Complex64::from_polar(1.0, -th)).arg()
            } else {
                (-r).arg() + (Complex64::new(1.0, 0.0) - x / r).arg()
            }
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    /// The fast branch reference tracks the exact continuous factor phases to 2e-5 rad per
    /// factor, for stable, unstable, undamped and integrating roots, continuous and discrete.
    #[test]
    fn fast_reference_matches_the_exact_factor_phases() {
        let roots = [
            Complex64::new(-1.0, 0.0),
            Complex64::new(2.0, 0.0),
            Complex64::new(0.0, 0.0),
            Complex64::new(-0.3, 4.0),
            Complex64::new(-0.3, -4.0),
            Complex64::new(0.7, 1.5),
            Complex64::new(0.7, -1.5),
            Complex64::new(0.0, 2.0),
            Complex64::new(0.0, -2.0),
            Complex64::new(0.5, 0.6),
            Complex64::new(0.5, -0.6),
            Complex64::new(1.2, 0.9),
            Complex64::new(1.2, -0.9),
        ];
        let f = Factors::new(&roots);
        assert_eq!((f.real.len(), f.pairs.len(), f.single.len()), (3, 5, 0));
        for ts in [None, Some(0.1)] {
            for k in 0..2000 {
                let w = 0.013 * k as f64 + 1e-3;
                if ts.is_some() && w * 0.1 > PI {
                    break;
                }
                if ts.is_none() && (w - 2.0).abs() < 1e-9 {
                    continue;
                }
                let x = match ts {
                    None => Complex64::new(0.0, w),
                    Some(t) => Complex64::from_polar(1.0, w * t),
                };
                let exact: f64 = roots.iter().map(|r| factor_arg(w, ts, *r)).sum();
                let fast = f.phase(w, x, ts);
                // the undamped pair's phase jumps by π at ω = 2: compare modulo that jump
                let d = (exact - fast).abs();
                assert!(
                    d < 1e-4 || (ts.is_none() && (d - 2.0 * PI).abs() < 1e-4 && w > 2.0),
                    "ts {ts:?} ω {w}: exact {exact} fast {fast}"
                );
            }
        }
    }

    #[test]
    fn fast_atan2_is_within_2e5_of_atan2() {
        for i in 0..3600 {
            let t = i as f64 * PI / 1800.0 - PI;
            for r in [1e-300, 1e-3, 1.0, 1e200] {
                let (y, x) = (r * t.sin(), r * t.cos());
                let d = (fast_atan2(y, x) - y.atan2(x)).abs();
                assert!(d < 2e-5 || (d - 2.0 * PI).abs() < 2e-5, "{y:e} {x:e}");
            }
        }
    }
}
