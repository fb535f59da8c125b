//! Gain, phase and delay margins (all crossings, like MATLAB's `allmargin`), maximum
//! sensitivity and bandwidth. See the [module docs](super) for the method.
//!
//! # Example
//! L = k/(s(s + 1)(s + 2)) with k = √10: |L(j)| = √10/(1·√2·√5) = 1, so the gain crossover is
//! at ω_c = 1 rad/s with PM = 90° − 45° − atan(1/2) and delay margin PM/ω_c (PM in rad);
//! ∠L = −180° at ω = √2, where |L| = k/6, so GM = 6/k.
//! ```rust
//! use kendali::{TransferFunction, frequency::margins};
//! let k = 10f64.sqrt();
//! let l = TransferFunction::new(&[k], &[1.0, 3.0, 2.0, 0.0])?;
//! let m = margins(&l)?;
//! let pm = 45.0 - 0.5f64.atan().to_degrees();
//! assert!((m.gain_crossover_frequency.unwrap() - 1.0).abs() < 1e-12);
//! assert!((m.phase_margin_deg - pm).abs() < 1e-10);
//! assert!((m.delay_margin - pm.to_radians()).abs() < 1e-10);
//! assert!((m.phase_crossover_frequency.unwrap() - 2f64.sqrt()).abs() < 1e-12);
//! assert!((m.gain_margin - 6.0 / k).abs() < 1e-12);
//! # Ok::<(), kendali::Error>(())
//! ```

use core::f64::consts::PI;

use num_complex::Complex64;

use crate::polynomial::{bilinear_image, jw_abs2, real_roots, real_roots_within, JwSplit};
use crate::{Error, Polynomial, Result, TransferFunction};

/// A phase crossover (L real and negative) and the gain margin there.
#[derive(Clone, Copy, Debug, PartialEq)]
#[cfg_attr(feature = "serde", derive(serde::Serialize, serde::Deserialize))]
pub struct GainCrossing {
    /// Phase-crossover frequency in rad/s.
    pub frequency: f64,
    /// Gain margin as a ratio, 1/|L(jω)| (python-control's `gm`).
    #[cfg_attr(feature = "serde", serde(with = "crate::serde_impls::float"))]
    pub gain_margin: f64,
    /// Gain margin in dB, −20·log₁₀|L(jω)|.
    #[cfg_attr(feature = "serde", serde(with = "crate::serde_impls::float"))]
    pub gain_margin_db: f64,
}

/// A gain crossover (|L| = 1) with the phase margin and delay margin there.
#[derive(Clone, Copy, Debug, PartialEq)]
#[cfg_attr(feature = "serde", derive(serde::Serialize, serde::Deserialize))]
pub struct PhaseCrossing {
    /// Gain-crossover frequency in rad/s.
    pub frequency: f64,
    /// Phase margin in degrees, (∠L mod 360°) − 180°, in [−180°, 180°).
    pub phase_margin_deg: f64,
    /// Delay margin in seconds: the smallest extra delay that moves this crossing onto −1,
    /// ((PM mod 360°) in rad)/ω.
    #[cfg_attr(feature = "serde", serde(with = "crate::serde_impls::float"))]
    pub delay_margin: f64,
}

/// A local minimum of |1 + L(jω)| at ω > 0 (python-control's stability margin `sm`).
#[derive(Clone, Copy, Debug, PartialEq)]
#[cfg_attr(feature = "serde", derive(serde::Serialize, serde::Deserialize))]
pub struct SensitivityPeak {
    /// Frequency in rad/s.
    pub frequency: f64,
    /// |1 + L(jω)| there (1/|S|).
    pub distance: f64,
}

/// Every crossing of a loop transfer function (MATLAB's `allmargin`, python-control's
/// `stability_margins(returnall=True)`), each list sorted by frequency.
#[derive(Clone, Debug, PartialEq)]
#[cfg_attr(feature = "serde", derive(serde::Serialize, serde::Deserialize))]
pub struct AllMargins {
    /// Phase crossovers with their gain margins.
    pub gain_margins: Vec<GainCrossing>,
    /// Gain crossovers with their phase and delay margins.
    pub phase_margins: Vec<PhaseCrossing>,
    /// Local minima of |1 + L| at ω > 0.
    pub sensitivity_peaks: Vec<SensitivityPeak>,
    /// Every frequency ω ≥ 0 at which L(jω) is real, on either side of the origin (the
    /// negative ones are the phase crossovers of `gain_margins`; a positive one, L = r > 0,
    /// is where a sign inversion of the loop would meet −1 at gain 1/r). Discrete loops
    /// include the Nyquist frequency π/Ts, where L is always real.
    pub real_axis_crossings: Vec<RealAxisCrossing>,
}

/// A frequency at which the loop's response is real (a crossing of the real axis).
#[derive(Clone, Copy, Debug, PartialEq)]
#[cfg_attr(feature = "serde", derive(serde::Serialize, serde::Deserialize))]
pub struct RealAxisCrossing {
    /// Frequency in rad/s.
    pub frequency: f64,
    /// L(jω) there (real; negative on the critical side).
    pub value: f64,
}

/// The critical margins of a loop transfer function, chosen as python-control does.
///
/// Missing crossings give an infinite margin and no frequency (`None`).
#[derive(Clone, Copy, Debug, PartialEq)]
#[cfg_attr(feature = "serde", derive(serde::Serialize, serde::Deserialize))]
pub struct Margins {
    /// Gain margin as a ratio: of all phase crossovers, the one with |log GM| smallest.
    #[cfg_attr(feature = "serde", serde(with = "crate::serde_impls::float"))]
    pub gain_margin: f64,
    /// The same gain margin in dB.
    #[cfg_attr(feature = "serde", serde(with = "crate::serde_impls::float"))]
    pub gain_margin_db: f64,
    /// Its phase-crossover frequency in rad/s; `None` when L never crosses the negative real
    /// axis (the gain margin is then ∞).
    pub phase_crossover_frequency: Option<f64>,
    /// Phase margin in degrees: of all gain crossovers, the one with |PM| smallest.
    #[cfg_attr(feature = "serde", serde(with = "crate::serde_impls::float"))]
    pub phase_margin_deg: f64,
    /// Its gain-crossover frequency in rad/s; `None` when |L| never equals 1 (the phase
    /// margin is then ∞).
    pub gain_crossover_frequency: Option<f64>,
    /// The smallest delay margin over all gain crossovers, in seconds.
    #[cfg_attr(feature = "serde", serde(with = "crate::serde_impls::float"))]
    pub delay_margin: f64,
    /// Stability margin: min |1 + L| over the local minima at ω > 0 (∞ if none).
    #[cfg_attr(feature = "serde", serde(with = "crate::serde_impls::float"))]
    pub stability_margin: f64,
}

/// Maximum sensitivity Ms = max over ω ≥ 0 of |S(jω)| = |1/(1 + L(jω))|.
#[derive(Clone, Copy, Debug, PartialEq)]
#[cfg_attr(feature = "serde", derive(serde::Serialize, serde::Deserialize))]
pub struct MaxSensitivity {
    /// Ms (∞ when 1 + L vanishes on the imaginary axis).
    #[cfg_attr(feature = "serde", serde(with = "crate::serde_impls::float"))]
    pub ms: f64,
    /// Where it occurs in rad/s (∞ for the high-frequency limit).
    #[cfg_attr(feature = "serde", serde(with = "crate::serde_impls::float"))]
    pub frequency: f64,
}

/// The loop in the variable in which its critical frequencies are polynomial roots: s = jω
/// for a continuous loop, and for a discrete one the exact bilinear image v = (z − 1)/(z + 1),
/// on whose imaginary axis v = j·tan(ωTs/2) the discrete response is read without the
/// cancellation of expanded z-polynomials near z = 1 (see `polynomial::bilinear_image`).
pub(super) struct Frame {
    num: Polynomial,
    den: Polynomial,
    /// `Some(Ts)` for a discrete loop.
    ts: Option<f64>,
    /// N(jx) and D(jx) split into polynomials in x².
    n_split: JwSplit,
    d_split: JwSplit,
    /// M(jx) = N(jx) + D(jx) split likewise (the sensitivity slope); `None` if N + D
    /// overflowed.
    m_split: Option<JwSplit>,
    /// |N(jx)|² and |D(jx)|² in x², shared by the crossing and sensitivity conditions;
    /// `None` if forming them overflowed.
    abs2: Option<(Polynomial, Polynomial)>,
}

impl Frame {
    pub(super) fn of(l: &TransferFunction) -> Frame {
        let (num, den, ts) = match l.sample_time() {
            None => (l.num().clone(), l.den().clone(), None),
            Some(ts) => {
                let n = l.num().degree().max(l.den().degree());
                (
                    bilinear_image(l.num(), n),
                    bilinear_image(l.den(), n),
                    Some(ts),
                )
            }
        };
        let (n_split, d_split) = (JwSplit::of(&num), JwSplit::of(&den));
        let abs2 = n_split.abs2().ok().zip(d_split.abs2().ok());
        let m_split = num.try_add(&den).ok().map(|m| JwSplit::of(&m));
        Frame {
            n_split,
            d_split,
            m_split,
            abs2,
            num,
            den,
            ts,
        }
    }

    /// The frame frequency (ω, or tan(ωTs/2)) → ω in rad/s.
    fn omega(&self, x: f64) -> f64 {
        match self.ts {
            None => x,
            Some(ts) => 2.0 * x.atan() / ts,
        }
    }

    /// (|N(jx)|², |D(jx)|²) as polynomials in x².
    ///
    /// # Errors
    /// [`Error::Overflow`] when a coefficient exceeded f64.
    fn abs2(&self) -> Result<(&Polynomial, &Polynomial)> {
        self.abs2
            .as_ref()
            .map(|(n, d)| (n, d))
            .ok_or(Error::Overflow {
                what: "|N(jω)|² or |D(jω)|² of the loop (for its margins)",
            })
    }

    /// M = N + D split into polynomials in x².
    ///
    /// # Errors
    /// [`Error::Overflow`] when N + D exceeded f64.
    fn m_split(&self) -> Result<&JwSplit> {
        self.m_split.as_ref().ok_or(Error::Overflow {
            what: "N + D of the loop (for its sensitivity)",
        })
    }

    /// The frame frequency of ω in rad/s (the inverse of [`Frame::omega`]).
    fn frame_of(&self, w: f64) -> f64 {
        match self.ts {
            None => w,
            Some(ts) => (0.5 * w * ts).tan(),
        }
    }

    /// L at the frame frequency x (num/den at jx).
    fn eval(&self, x: f64) -> Complex64 {
        let s = Complex64::new(0.0, x);
        self.num.eval_complex(s) / self.den.eval_complex(s)
    }

    /// The Nyquist frequency π/Ts and L(−1) there (the frame's v = ∞), for a discrete loop.
    fn nyquist(&self) -> Option<(f64, Complex64)> {
        let ts = self.ts?;
        let (n, d) = (&self.num, &self.den);
        let v = match n.degree().cmp(&d.degree()) {
            core::cmp::Ordering::Less => 0.0,
            core::cmp::Ordering::Equal => n.leading() / d.leading(),
            core::cmp::Ordering::Greater => f64::INFINITY,
        };
        Some((PI / ts, Complex64::new(v, 0.0)))
    }
}

/// Keeps only even powers: p(ω) = q(ω²) → q.
fn compress_even(p: &Polynomial) -> Polynomial {
    let n = p.degree();
    let m = n / 2;
    let c: Vec<f64> = (0..=m).rev().map(|k| p.coeff(2 * k)).collect();
    Polynomial::from_vec_unchecked(c)
}

/// The positive roots ω of p(ω) = q(ω²), from the positive real roots of q (a polynomial
/// half the degree, without the ±ω symmetry that stalls the eigenvalue iteration).
fn roots_in_square(q: &Polynomial) -> Result<Vec<f64>> {
    if q.is_zero() || q.degree() == 0 {
        return Ok(Vec::new());
    }
    check_polynomial(q)?;
    Ok(real_roots(q)?
        .into_iter()
        .filter(|&x| x > 0.0)
        .map(f64::sqrt)
        .collect())
}

/// A polynomial built from the loop's coefficients overflowed (|coefficients| near 1e±150
/// square out of range).
fn check_polynomial(q: &Polynomial) -> Result<()> {
    if q.coeffs().iter().all(|c| c.is_finite()) {
        Ok(())
    } else {
        Err(Error::MethodNotApplicable {
            method: "margins",
            reason: "the crossing conditions overflow f64 (coefficients beyond ~1e150): rescale \
                     the loop's numerator and denominator, or the time unit",
        })
    }
}

/// Polishes a root estimate x₀ > 0 of a condition on the frame function itself (evaluated
/// from N and D by Horner, well conditioned) rather than on the expanded condition polynomial,
/// whose coefficients carry the cancellation of forming it: the first bracket
/// x₀·(1 ± 10⁻¹⁰·4ᵏ) with a sign change, then bisection to adjacent doubles. An estimate with
/// no sign change within ±1 % (a tangency or double root) is returned unchanged.
fn refine(f: &dyn Fn(f64) -> f64, x0: f64) -> f64 {
    let f0 = f(x0);
    if f0 == 0.0 || !f0.is_finite() || x0 <= 0.0 {
        return x0;
    }
    let mut delta = 1e-10;
    let (mut a, mut b) = (x0, x0);
    let mut found = false;
    for _ in 0..12 {
        let (lo, hi) = (x0 * (1.0 - delta), x0 * (1.0 + delta));
        let (flo, fhi) = (f(lo), f(hi));
        if (fhi > 0.0) != (f0 > 0.0) && fhi.is_finite() && fhi != 0.0 || fhi == 0.0 {
            (a, b, found) = (x0, hi, true);
            if fhi == 0.0 {
                return hi;
            }
            break;
        }
        if (flo > 0.0) != (f0 > 0.0) && flo.is_finite() || flo == 0.0 {
            (a, b, found) = (lo, x0, true);
            if flo == 0.0 {
                return lo;
            }
            break;
        }
        delta *= 4.0;
        if delta > 1e-2 {
            break;
        }
    }
    if !found {
        return x0;
    }
    solve_bracket(f, a, b, x0)
}

/// Illinois regula falsi for f(x) = 0 on a bracket [a, b] with a sign change (superlinear,
/// ~5 evaluations where bisection takes ~25), stopped when the iterate moves by less than
/// 2 ulps or the bracket is 4 ulps wide; at most 100 steps. `start` is the iterate the first
/// move is measured from.
pub(super) fn solve_bracket(f: &dyn Fn(f64) -> f64, mut a: f64, mut b: f64, start: f64) -> f64 {
    let (mut fa, mut fb) = (f(a), f(b));
    let mut side = 0i8;
    let mut c = start;
    for _ in 0..100 {
        let mut next = (a * fb - b * fa) / (fb - fa);
        if !(next > a && next < b) {
            next = 0.5 * (a + b);
        }
        let fc = f(next);
        let moved = (next - c).abs();
        c = next;
        if fc == 0.0 || !fc.is_finite() {
            return c;
        }
        if (fc > 0.0) == (fb > 0.0) {
            b = c;
            fb = fc;
            if side == -1 {
                fa *= 0.5;
            }
            side = -1;
        } else {
            a = c;
            fa = fc;
            if side == 1 {
                fb *= 0.5;
            }
            side = 1;
        }
        if moved <= 2.0 * f64::EPSILON * c.abs() || b - a <= 4.0 * f64::EPSILON * b {
            break;
        }
    }
    c
}

/// P(s) and P'(s) by Horner.
pub(super) fn eval_with_derivative(p: &Polynomial, s: Complex64) -> (Complex64, Complex64) {
    let mut v = Complex64::new(0.0, 0.0);
    let mut dv = Complex64::new(0.0, 0.0);
    for &c in p.coeffs() {
        dv = dv * s + v;
        v = v * s + c;
    }
    (v, dv)
}

/// The gain margins of the crossings of the negative real axis.
pub(super) fn gain_margins_of(real_axis: &[RealAxisCrossing]) -> Vec<GainCrossing> {
    real_axis
        .iter()
        .filter(|c| c.value < 0.0)
        .map(|c| {
            let g = 1.0 / c.value.abs();
            GainCrossing {
                frequency: c.frequency,
                gain_margin: g,
                gain_margin_db: 20.0 * g.log10(),
            }
        })
        .collect()
}

/// The phase and delay margins at a gain crossover ω where L = `l`.
pub(super) fn phase_crossing(w: f64, l: Complex64) -> PhaseCrossing {
    let pm = l.arg().to_degrees().rem_euclid(360.0) - 180.0;
    PhaseCrossing {
        frequency: w,
        phase_margin_deg: pm,
        delay_margin: pm.rem_euclid(360.0).to_radians() / w,
    }
}

fn dedup(v: &mut Vec<f64>) {
    v.sort_by(f64::total_cmp);
    v.dedup_by(|a, b| (*a - *b).abs() <= 1e-10 * a.abs().max(b.abs()).max(1e-300));
}

/// Frame frequencies x ≥ 0 where L(jx) is real: Im(N·conj D) = Nᵢ·Dᵣ − Nᵣ·Dᵢ = x·q(x²), so
/// x = 0 and the positive roots of q.
fn phase_crossings(f: &Frame) -> Result<Vec<f64>> {
    let q = f.n_split.im_times_conj_over_omega(&f.d_split)?;
    let im = |x: f64| {
        let s = Complex64::new(0.0, x);
        (f.num.eval_complex(s) * f.den.eval_complex(s).conj()).im
    };
    let mut w: Vec<f64> = roots_in_square(&q)?
        .into_iter()
        .map(|x| refine(&im, x))
        .collect();
    w.push(0.0);
    dedup(&mut w);
    Ok(w)
}

/// Frame frequencies x > 0 where |L(jx)| = 1: |N|² − |D|², a polynomial in x².
pub(super) fn gain_crossings(f: &Frame) -> Result<Vec<f64>> {
    let (n2, d2) = f.abs2()?;
    let p = n2.try_sub(d2)?;
    let g = |x: f64| {
        let s = Complex64::new(0.0, x);
        f.num.eval_complex(s).norm() - f.den.eval_complex(s).norm()
    };
    let mut w: Vec<f64> = roots_in_square(&p)?
        .into_iter()
        .map(|x| refine(&g, x))
        // a root of |N|² − |D|² where D vanishes too (a jω pole cancelled by N, or N ≡ 0)
        // is not a crossover: |L| is 0/0 there
        .filter(|&x| {
            let s = Complex64::new(0.0, x);
            let size: f64 = f
                .den
                .coeffs()
                .iter()
                .fold(0.0, |acc, c| acc * x.abs() + c.abs());
            f.den.eval_complex(s).norm() > 1e-12 * size
        })
        .collect();
    dedup(&mut w);
    Ok(w)
}

/// Critical points x > 0 of |1 + L(jx)|² = b/a (a = |D|², b = |N + D|², polynomials in
/// x² = ω²): roots of b'·a − b·a' (derivatives in x², the ω-derivative over 2ω).
fn sensitivity_critical(f: &Frame) -> Result<Vec<f64>> {
    // b = a + c with c = |N|² + 2·Re(N·conj D) formed directly: in b'·a − b·a' the a'·a
    // terms cancel exactly, and forming them in floating point leaves rounding noise whose
    // roots are spurious extrema (far out where |1 + L| → 1 is flat).
    let (a, c) = sensitivity_parts(f)?;
    let t = c
        .try_derivative()?
        .try_mul(a)?
        .try_sub(&c.try_mul(&a.try_derivative()?)?)?;
    let m = f.m_split()?;
    let slope = |x: f64| sensitivity_slope(f, m, x);
    let mut w: Vec<f64> = roots_in_square(&t)?
        .into_iter()
        .map(|x| refine(&slope, x))
        .collect();
    dedup(&mut w);
    Ok(w)
}

/// a = |D|² and c = |N + D|² − |D|² = |N|² + 2·Re(N·conj D) as polynomials in x², c formed
/// directly (not as a difference of nearly equal polynomials where |1 + L| ≈ 1).
fn sensitivity_parts(f: &Frame) -> Result<(&Polynomial, Polynomial)> {
    let (n2, d2) = f.abs2()?;
    let cross = f.n_split.re_times_conj(&f.d_split)?.try_scale(2.0)?;
    Ok((d2, n2.try_add(&cross)?))
}

/// A slope of |1 + L(jx)| with its sign (positive where it rises): d/dy ln|M|² − d/dy ln|D|²
/// in y = x² (M = N + D split in `m`), which is d/dx ln|1 + L(jx)|² over 2x; real
/// arithmetic on the half-length split polynomials.
fn sensitivity_slope(f: &Frame, m: &JwSplit, x: f64) -> f64 {
    let y = x * x;
    log_abs2_slope(m, y) - log_abs2_slope(&f.d_split, y)
}

/// d/dy ln|P|² = (2·E·E′ + O² + 2y·O·O′)/(E² + y·O²) at y = ω², for P(jω) = E(y) + jω·O(y).
fn log_abs2_slope(p: &JwSplit, y: f64) -> f64 {
    let (e, de) = eval_real_with_derivative(&p.even, y);
    let (o, d_o) = eval_real_with_derivative(&p.odd, y);
    (2.0 * e * de + o * o + 2.0 * y * o * d_o) / (e * e + y * o * o)
}

/// p(y) and p′(y) by Horner.
fn eval_real_with_derivative(p: &Polynomial, y: f64) -> (f64, f64) {
    let (mut v, mut dv) = (0.0, 0.0);
    for &c in p.coeffs() {
        dv = dv * y + v;
        v = v * y + c;
    }
    (v, dv)
}

/// Relative depth under the best value found at which [`stability_margin_level_set`] takes
/// its next level set: a lower minimum is missed only if it is within this of the one found.
const LEVEL_MARGIN: f64 = 1e-13;

/// The smallest |1 + L| over the frame frequencies x > 0 and where it is, (x, value), when
/// it is attained at an interior point (a local minimum), by level sets (the SISO form of the
/// Boyd–Balakrishnan / Bruinsma–Steinbuch iteration for ‖S‖∞: Boyd & Balakrishnan, *Systems
/// & Control Letters* 15 (1990) 1–7; Bruinsma & Steinbuch, *Systems & Control Letters* 14
/// (1990) 287–293). With γ just under the best value found and under the end values at
/// x → 0 and ∞, the real roots of |N + D|² − γ²·|D|² (a polynomial in x², half the degree of
/// the critical-point condition) bound every interval where |1 + L| < γ; the critical point
/// inside each is solved on the well-conditioned slope and lowers γ, until no interval is
/// left. `None` when the infimum is approached at x → 0 or x → ∞ (or the iteration does not
/// settle in 32 rounds): the caller classifies the critical points instead. The roots only
/// propose intervals; every value kept is |N + D|/|D| evaluated directly.
fn stability_margin_level_set(f: &Frame, seeds: &[f64]) -> Result<Option<(f64, f64)>> {
    let m = f.m_split()?;
    // (a, c and the level polynomials below come from checked operations: finite)
    let (a, c) = sensitivity_parts(f)?;
    let at_zero = distance(f, 0.0);
    let at_infinity = high_frequency_distance(f);
    let (mut best_x, mut best) = (f64::NAN, f64::INFINITY);
    for &x in seeds.iter().chain(&[1.0]) {
        if x > 0.0 && x.is_finite() {
            let v = distance(f, x);
            if v < best {
                (best_x, best) = (x, v);
            }
        }
    }
    if at_zero.is_nan() || at_infinity.is_nan() {
        return Ok(None); // 0/0 at x = 0: classified the long way
    }
    // downhill from the lowest seed first: when that reaches the global minimum (the usual
    // case, near the crossover) the first level set is already the certificate
    if best_x.is_finite() {
        if let Some((x, v)) = descend(f, m, best_x) {
            if v < best {
                (best_x, best) = (x, v);
            }
        }
    }
    for _ in 0..32 {
        // below the end values too, so that every interval of the level set is bounded and
        // holds an interior minimum (a dip under the high-frequency limit, say)
        let level = best.min(at_zero).min(at_infinity);
        if !level.is_finite() {
            return Ok(None);
        }
        let gamma = level * (1.0 - LEVEL_MARGIN);
        // |N + D|² − γ²·|D|² = c + (1 − γ²)·a
        let e = c.try_add(&a.try_scale((1.0 - gamma) * (1.0 + gamma))?)?;
        if e.is_zero() || e.degree() == 0 {
            return Ok(None);
        }
        // proposals only (near-real roots too: on ill-conditioned loops a crossing can come
        // out as a complex pair); each interval is judged by |1 + L| at its midpoint
        let mut roots: Vec<f64> = real_roots_within(&e, 1e-2)?
            .into_iter()
            .filter(|&x| x > 0.0)
            .map(f64::sqrt)
            .collect();
        roots.sort_by(f64::total_cmp);
        let mut improved = false;
        for w in roots.windows(2) {
            // the geometric mean: on a wide interval (up to a far high-frequency end) the
            // arithmetic one lies where |1 + L| is within rounding of γ
            let mid = (w[0] * w[1]).sqrt();
            let v = distance(f, mid);
            if v.is_nan() || v >= gamma {
                continue;
            }
            let (x, v) = local_minimum(f, m, w[0], w[1]).unwrap_or((mid, v));
            if v < best {
                (best_x, best) = (x, v);
                improved = true;
            }
        }
        if !improved {
            // an interior minimum indistinguishable from an end value is left to the
            // classification, which drops critical points within 1e-12 of the limit
            let clear = best < at_zero.min(at_infinity) * (1.0 - 1e-9);
            return Ok(clear.then_some((best_x, best)));
        }
    }
    Ok(None)
}

/// The local minimum of |1 + L(jx)| downhill from x₀ > 0, (x, value): geometric steps in
/// the direction the slope falls (1 %, doubling up to a factor 2, at most 64) until it
/// rises, then [`local_minimum`] in that bracket. `None` when the slope is zero or not finite
/// at x₀, or no rise is met (the function falls towards x → 0 or ∞). A heuristic that may
/// step over a narrow dip: the level sets that follow find what it missed.
fn descend(f: &Frame, m: &JwSplit, x0: f64) -> Option<(f64, f64)> {
    let slope = |x: f64| sensitivity_slope(f, m, x);
    let s0 = slope(x0);
    if !(s0.is_finite() && s0 != 0.0) {
        return None;
    }
    let right = s0 < 0.0;
    let (mut a, mut h) = (x0, 0.01);
    for _ in 0..64 {
        let b = if right { a * (1.0 + h) } else { a / (1.0 + h) };
        let sb = slope(b);
        if !(b > 0.0 && b.is_finite() && sb.is_finite()) {
            return None;
        }
        if (sb > 0.0) == right {
            let (lo, hi) = if right { (a, b) } else { (b, a) };
            return local_minimum(f, m, lo, hi);
        }
        a = b;
        h = (2.0 * h).min(1.0);
    }
    None
}

/// The lowest |1 + L(jx)| found at a critical point in [lo, hi] (an interval of the level
/// set, |1 + L| below γ inside): the slope's root when it falls at `lo` and rises at `hi`;
/// otherwise (ends misplaced by an ill-conditioned level polynomial) the best of 33
/// log-spaced samples, refined in its neighbours' bracket when the slope changes sign there.
/// Returns (x, |1 + L(jx)|), `None` for a degenerate interval.
fn local_minimum(f: &Frame, m: &JwSplit, lo: f64, hi: f64) -> Option<(f64, f64)> {
    let slope = |x: f64| sensitivity_slope(f, m, x);
    if slope(lo) < 0.0 && slope(hi) > 0.0 {
        // bisection in log x down to a factor 2 (regula falsi stalls at the end of a wide
        // bracket where the slope is tiny), then the superlinear solve
        let (mut a, mut b) = (lo, hi);
        for _ in 0..64 {
            if b <= 2.0 * a {
                break;
            }
            let c = (a * b).sqrt();
            if slope(c) < 0.0 {
                a = c;
            } else {
                b = c;
            }
        }
        let x = solve_bracket(&slope, a, b, 0.5 * (a + b));
        return Some((x, distance(f, x)));
    }
    if !(lo > 0.0 && hi > lo && hi.is_finite()) {
        return None;
    }
    const SAMPLES: usize = 33;
    let ratio = (hi / lo).powf(1.0 / (SAMPLES - 1) as f64);
    let xs: Vec<f64> = (0..SAMPLES).map(|k| lo * ratio.powi(k as i32)).collect();
    let (k, v) =
        xs.iter()
            .map(|&x| distance(f, x))
            .enumerate()
            .fold(
                (0, f64::INFINITY),
                |acc, (k, v)| if v < acc.1 { (k, v) } else { acc },
            );
    let (a, b) = (xs[k.saturating_sub(1)], xs[(k + 1).min(SAMPLES - 1)]);
    if slope(a) < 0.0 && slope(b) > 0.0 {
        let x = solve_bracket(&slope, a, b, xs[k]);
        let vx = distance(f, x);
        if vx <= v {
            return Some((x, vx));
        }
    }
    Some((xs[k], v))
}

/// lim |1 + L(jx)| as x → ∞ (for a discrete loop, at the Nyquist frequency).
fn high_frequency_distance(f: &Frame) -> f64 {
    let (n, d) = (&f.num, &f.den);
    match n.degree().cmp(&d.degree()) {
        core::cmp::Ordering::Less => 1.0,
        core::cmp::Ordering::Equal => (1.0 + n.leading() / d.leading()).abs(),
        core::cmp::Ordering::Greater => f64::INFINITY,
    }
}

/// |1 + L| at frame frequency x, finite at poles of L (computed as |N + D|/|D|).
fn distance(f: &Frame, x: f64) -> f64 {
    let s = Complex64::new(0.0, x);
    let d = f.den.eval_complex(s);
    (f.num.eval_complex(s) + d).norm() / d.norm()
}

/// Local minima of |1 + L| at ω > 0 (frame frequencies), with the Nyquist frequency of a
/// discrete loop (where |1 + L(e^{jωTs})| is symmetric) when |1 + L| decreases towards it.
fn sensitivity_minima(f: &Frame) -> Result<Vec<(f64, f64)>> {
    // |1 + L| is monotone between consecutive critical points, so each one is classified by
    // the midpoints to its neighbours (0, and twice the last one or the Nyquist end).
    let d_inf = high_frequency_distance(f);
    // A critical point within 1e-12 of the high-frequency limit is indistinguishable from it
    // in double precision: rounding of the condition polynomial fakes such extrema far out
    // where |1 + L| is flat, so they are dropped before classifying the others.
    let mut crit = sensitivity_critical(f)?;
    crit.retain(|&x| (distance(f, x) - d_inf).abs() > 1e-12 * d_inf);
    let mut ends = Vec::with_capacity(crit.len() + 2);
    ends.push(0.0);
    ends.extend_from_slice(&crit);
    ends.push(crit.last().map_or(1.0, |x| 2.0 * x));
    let mut out = Vec::new();
    for (i, &x) in crit.iter().enumerate() {
        let v = distance(f, x);
        let left = distance(f, 0.5 * (ends[i] + x));
        let right = distance(f, 0.5 * (x + ends[i + 2]));
        if left >= v && right >= v {
            out.push((f.omega(x), v));
        }
    }
    if let Some((wn, lv)) = f.nyquist() {
        // π/Ts is a critical point by symmetry: a minimum when |1 + L| is lower there than
        // midway (in ωTs) from the last interior critical point.
        let v = (lv + 1.0).norm();
        let last = crit.last().map_or(0.0, |&x| 2.0 * x.atan());
        let mid = (0.5 * (last + PI) * 0.5).tan();
        if v.is_finite() && distance(f, mid) >= v {
            out.push((wn, v));
        }
    }
    Ok(out)
}

/// Every gain margin, phase margin (with delay margin) and local sensitivity peak of the loop
/// transfer function `l`.
///
/// # Errors
/// [`Error::NotConverged`] from the root finder (not seen in practice).
///
/// # Examples
/// ```
/// use kendali::{TransferFunction, frequency::all_margins};
/// // L = 2/(s (s + 1)): one gain crossover at ω² = √5 − 1... i.e. ω⁴ + ω² − 4 = 0.
/// let l = TransferFunction::new(&[2.0], &[1.0, 1.0, 0.0])?;
/// let a = all_margins(&l)?;
/// assert_eq!(a.phase_margins.len(), 1);
/// let wc = ((17f64.sqrt() - 1.0) / 2.0).sqrt();
/// assert!((a.phase_margins[0].frequency - wc).abs() < 1e-12);
/// assert!((a.phase_margins[0].phase_margin_deg - (1.0 / wc).atan().to_degrees()).abs() < 1e-10);
/// assert!(a.gain_margins.is_empty());
/// # Ok::<(), kendali::Error>(())
/// ```
pub fn all_margins<L: super::SisoLoop + ?Sized>(l: &L) -> Result<AllMargins> {
    match l.as_loop() {
        super::LoopRef::Rational(tf) => rational_all_margins(tf),
        super::LoopRef::Delayed(d) if d.delay() == 0.0 => rational_all_margins(d.rational()),
        super::LoopRef::Delayed(d) => super::delayed::all_margins(d),
    }
}

fn rational_all_margins(l: &TransferFunction) -> Result<AllMargins> {
    let f = Frame::of(l);
    let (mut a, mut seeds) = rational_crossings(&f)?;
    let minima = sensitivity_minima(&f)?;
    // The critical-point condition has twice the degree of the level polynomials and can
    // lose a minimum to rounding on ill-conditioned loops: the level set, seeded with the
    // classified minima, confirms the lowest one or finds the one missed.
    seeds.extend(
        minima
            .iter()
            .filter(|(w, _)| f.ts.is_none_or(|ts| *w < PI / ts))
            .map(|&(w, _)| f.frame_of(w)),
    );
    let lowest = minima.iter().map(|m| m.1).fold(f64::INFINITY, f64::min);
    let mut peaks: Vec<SensitivityPeak> = minima
        .into_iter()
        .map(|(w, d)| SensitivityPeak {
            frequency: w,
            distance: d,
        })
        .collect();
    if let Some((x, v)) = stability_margin_level_set(&f, &seeds)? {
        if v < lowest * (1.0 - 1e-12) {
            let w = f.omega(x);
            peaks.push(SensitivityPeak {
                frequency: w,
                distance: v,
            });
            peaks.sort_by(|p, q| p.frequency.total_cmp(&q.frequency));
        }
    }
    a.sensitivity_peaks = peaks;
    Ok(a)
}

/// The real-axis crossings, gain margins and phase margins of a rational loop (no
/// sensitivity peaks), with the frame frequencies at which |1 + L| was evaluated on the way
/// (the seeds of [`stability_margin_level_set`]).
fn rational_crossings(f: &Frame) -> Result<(AllMargins, Vec<f64>)> {
    let mut real_axis = Vec::new();
    let mut seeds = Vec::new();
    for x in phase_crossings(f)? {
        if f.den.eval_complex(Complex64::new(0.0, x)).norm() == 0.0 {
            continue; // a pole on the axis: L is not real there, it passes through ∞
        }
        let v = f.eval(x);
        if v.im.abs() <= 1e-6 * v.norm() && v.re.is_finite() {
            real_axis.push(RealAxisCrossing {
                frequency: f.omega(x),
                value: v.re,
            });
            seeds.push(x);
        }
    }
    if let Some((wn, v)) = f.nyquist() {
        if v.re.is_finite()
            && real_axis
                .last()
                .is_none_or(|c| c.frequency < wn * (1.0 - 1e-12))
        {
            real_axis.push(RealAxisCrossing {
                frequency: wn,
                value: v.re,
            });
        }
    }
    let gm = gain_margins_of(&real_axis);
    let crossings = gain_crossings(f)?;
    let pm = crossings
        .iter()
        .map(|&x| phase_crossing(f.omega(x), f.eval(x)))
        .collect();
    seeds.extend_from_slice(&crossings);
    Ok((
        AllMargins {
            gain_margins: gm,
            phase_margins: pm,
            sensitivity_peaks: Vec::new(),
            real_axis_crossings: real_axis,
        },
        seeds,
    ))
}

/// [`margins`] of a rational loop: the crossings, and the stability margin by level sets
/// (the full classification of critical points when the infimum is not interior).
fn rational_margins(l: &TransferFunction) -> Result<(AllMargins, f64)> {
    let f = Frame::of(l);
    let (a, seeds) = rational_crossings(&f)?;
    let sm = match stability_margin_level_set(&f, &seeds)? {
        Some((_, v)) => v,
        None => sensitivity_minima(&f)?
            .into_iter()
            .map(|(_, d)| d)
            .fold(f64::INFINITY, f64::min),
    };
    Ok((a, sm))
}

/// The critical gain, phase, delay and stability margins of the loop `l` (python-control's
/// `stability_margins` choice: the gain margin nearest 1 in log scale, the phase margin
/// smallest in magnitude).
///
/// # Errors
/// As [`all_margins`].
///
/// ```
/// use kendali::{TransferFunction, frequency::margins};
/// let m = margins(&TransferFunction::new(&[1.0], &[1.0, 1.0])?)?; // 1/(s + 1)
/// assert_eq!(m.gain_margin, f64::INFINITY);
/// assert_eq!(m.phase_crossover_frequency, None);
/// assert_eq!(m.phase_margin_deg, f64::INFINITY); // |L| < 1 for every ω > 0
/// # Ok::<(), kendali::Error>(())
/// ```
pub fn margins<L: super::SisoLoop + ?Sized>(l: &L) -> Result<Margins> {
    let (a, sm) = match l.as_loop() {
        super::LoopRef::Rational(tf) => rational_margins(tf)?,
        super::LoopRef::Delayed(d) if d.delay() == 0.0 => rational_margins(d.rational())?,
        super::LoopRef::Delayed(_) => {
            let a = all_margins(l)?;
            let sm = a
                .sensitivity_peaks
                .iter()
                .map(|p| p.distance)
                .fold(f64::INFINITY, f64::min);
            (a, sm)
        }
    };
    let g = a
        .gain_margins
        .iter()
        .filter(|g| g.gain_margin.is_finite() && g.gain_margin > 0.0)
        .min_by(|x, y| {
            x.gain_margin
                .ln()
                .abs()
                .total_cmp(&y.gain_margin.ln().abs())
        });
    let p = a.phase_margins.iter().min_by(|x, y| {
        x.phase_margin_deg
            .abs()
            .total_cmp(&y.phase_margin_deg.abs())
    });
    let dm = a
        .phase_margins
        .iter()
        .map(|p| p.delay_margin)
        .fold(f64::INFINITY, f64::min);
    Ok(Margins {
        gain_margin: g.map_or(f64::INFINITY, |g| g.gain_margin),
        gain_margin_db: g.map_or(f64::INFINITY, |g| g.gain_margin_db),
        phase_crossover_frequency: g.map(|g| g.frequency),
        phase_margin_deg: p.map_or(f64::INFINITY, |p| p.phase_margin_deg),
        gain_crossover_frequency: p.map(|p| p.frequency),
        delay_margin: dm,
        stability_margin: sm,
    })
}

/// Maximum sensitivity Ms = max |1/(1 + L(jω))| over 0 ≤ ω ≤ ∞ (≤ π/Ts in discrete time),
/// from the exact critical points of |S|² (continuous) or a refined grid (discrete). The usual
/// robustness target is Ms ≤ 1.4–2 (Åström & Hägglund, *Advanced PID Control*, §4.6).
///
/// # Errors
/// As [`all_margins`].
///
/// ```
/// use kendali::{TransferFunction, frequency::max_sensitivity};
/// // L = 1/s: S = s/(s + 1), |S| increases to 1 at ω → ∞.
/// let m = max_sensitivity(&TransferFunction::new(&[1.0], &[1.0, 0.0])?)?;
/// assert!((m.ms - 1.0).abs() < 1e-15 && m.frequency == f64::INFINITY);
/// # Ok::<(), kendali::Error>(())
/// ```
pub fn max_sensitivity<L: super::SisoLoop + ?Sized>(l: &L) -> Result<MaxSensitivity> {
    match l.as_loop() {
        super::LoopRef::Rational(tf) => rational_max_sensitivity(tf),
        super::LoopRef::Delayed(d) if d.delay() == 0.0 => rational_max_sensitivity(d.rational()),
        super::LoopRef::Delayed(d) => super::delayed::max_sensitivity(d),
    }
}

fn rational_max_sensitivity(l: &TransferFunction) -> Result<MaxSensitivity> {
    let f = Frame::of(l);
    // an interior minimum of |1 + L| below both end values is the peak of |S|: the level
    // sets find it with polynomials of half the degree of the critical-point condition
    if let Some((x, v)) = stability_margin_level_set(&f, &[])? {
        return Ok(MaxSensitivity {
            ms: 1.0 / v,
            frequency: f.omega(x),
        });
    }
    // |S| = |D|/|N + D|, finite at the poles of L (where S = 0).
    let s_abs = |x: f64| 1.0 / distance(&f, x);
    let mut best = MaxSensitivity {
        ms: s_abs(0.0),
        frequency: 0.0,
    };
    let top = {
        let (n, d) = (&f.num, &f.den);
        let v = match n.degree().cmp(&d.degree()) {
            core::cmp::Ordering::Less => 1.0,
            core::cmp::Ordering::Equal => 1.0 / (1.0 + n.leading() / d.leading()).abs(),
            core::cmp::Ordering::Greater => 0.0,
        };
        (v, f.nyquist().map_or(f64::INFINITY, |(wn, _)| wn))
    };
    if top.0 > best.ms {
        best = MaxSensitivity {
            ms: top.0,
            frequency: top.1,
        };
    }
    for x in sensitivity_critical(&f)? {
        let v = s_abs(x);
        if v > best.ms {
            best = MaxSensitivity {
                ms: v,
                frequency: f.omega(x),
            };
        }
    }
    if best.ms.is_nan() {
        best.ms = f64::INFINITY;
    }
    Ok(best)
}

/// The classical margins guaranteed by a maximum-sensitivity bound Ms (the Nyquist curve keeps
/// a distance ≥ 1/Ms from −1): the loop gain may be multiplied by any factor in
/// [Ms/(Ms + 1), Ms/(Ms − 1)] and the phase shifted by up to 2·arcsin(1/(2·Ms)) without
/// losing stability (Skogestad & Postlethwaite, *Multivariable Feedback Control*, eq. 2.40;
/// Åström & Hägglund, *Advanced PID Control*, §4.6). Ms = 2 guarantees GM ≥ 2 (6.02 dB) and
/// PM ≥ 28.96°; Ms = 1.4: GM ≥ 3.5 and PM ≥ 41.8°.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct GuaranteedMargins {
    /// The bound Ms it was computed for.
    pub ms: f64,
    /// Smallest safe gain factor Ms/(Ms + 1) (a gain-reduction margin, < 1).
    pub gain_lower: f64,
    /// Largest safe gain factor Ms/(Ms − 1) (∞ for Ms ≤ 1): the guaranteed gain margin.
    pub gain_upper: f64,
    /// `gain_upper` in dB.
    pub gain_margin_db: f64,
    /// Guaranteed phase margin 2·arcsin(1/(2·Ms)) in degrees (60° for Ms = 1).
    pub phase_margin_deg: f64,
}

/// The margins an Ms bound guarantees; see [`GuaranteedMargins`].
///
/// # Errors
/// [`Error::InvalidParameter`] unless `ms` is finite and ≥ 1 (|S| = 1 at high frequency for
/// any strictly proper loop, so no loop has Ms < 1).
///
/// ```
/// use kendali::frequency::margins_for_ms;
/// let g = margins_for_ms(2.0)?;
/// assert!((g.gain_upper - 2.0).abs() < 1e-15 && (g.gain_lower - 2.0 / 3.0).abs() < 1e-15);
/// assert!((g.phase_margin_deg - 2.0 * 0.25f64.asin().to_degrees()).abs() < 1e-12);
/// # Ok::<(), kendali::Error>(())
/// ```
pub fn margins_for_ms(ms: f64) -> Result<GuaranteedMargins> {
    if !(ms.is_finite() && ms >= 1.0) {
        return Err(Error::InvalidParameter {
            name: "ms",
            value: ms,
            reason: "a maximum sensitivity must be finite and >= 1",
        });
    }
    let upper = if ms == 1.0 {
        f64::INFINITY
    } else {
        ms / (ms - 1.0)
    };
    Ok(GuaranteedMargins {
        ms,
        gain_lower: ms / (ms + 1.0),
        gain_upper: upper,
        gain_margin_db: 20.0 * upper.log10(),
        phase_margin_deg: (2.0 * (0.5 / ms).asin()).to_degrees(),
    })
}

impl MaxSensitivity {
    /// The margins this Ms guarantees ([`margins_for_ms`]); `None` when Ms is infinite (the
    /// curve passes through −1) or below 1.
    ///
    /// ```
    /// use kendali::{TransferFunction, frequency::max_sensitivity};
    /// let l = TransferFunction::new(&[4.0], &[1.0, 3.0, 3.0, 1.0])?; // GM = 2 exactly
    /// let m = max_sensitivity(&l)?;
    /// let g = m.guaranteed_margins().unwrap();
    /// assert!(g.gain_upper <= 2.0); // the guarantee never exceeds the true margin
    /// # Ok::<(), kendali::Error>(())
    /// ```
    #[must_use]
    pub fn guaranteed_margins(&self) -> Option<GuaranteedMargins> {
        margins_for_ms(self.ms).ok()
    }
}

/// The −3 dB bandwidth of `g`: the smallest ω > 0 with |G(jω)| = 10^(−3/20)·|G(0)|
/// (70.79 %, exactly −3 dB as in MATLAB's and python-control's `bandwidth`; not 1/√2 =
/// −3.0103 dB), or `None` when |G| never drops that far (MATLAB returns ∞ there).
///
/// # Errors
/// As [`bandwidth_db`].
///
/// ```
/// use kendali::{TransferFunction, frequency::bandwidth};
/// let g = TransferFunction::new(&[1.0], &[1.0, 1.0])?; // python-control: 0.99762834511
/// let exact = (10f64.powf(0.3) - 1.0).sqrt(); // 1/(1 + ω²) = 10^(−0.3)
/// assert!((bandwidth(&g)?.unwrap() - exact).abs() < 1e-15);
/// # Ok::<(), kendali::Error>(())
/// ```
pub fn bandwidth<L: super::SisoLoop + ?Sized>(g: &L) -> Result<Option<f64>> {
    bandwidth_db(g, -3.0)
}

/// The smallest ω > 0 at which |G(jω)| has dropped by `drop_db` (negative, in dB) from the DC
/// gain: the smallest positive real root of |N(jω)|² − 10^(drop_db/10)·G(0)²·|D(jω)|², a
/// polynomial in ω² (continuous), or a refined grid search (discrete). `None` when the gain
/// never drops that far.
///
/// # Errors
/// [`Error::InvalidParameter`] unless `drop_db` is finite and negative;
/// [`Error::MethodNotApplicable`] when the DC gain is zero, infinite or undefined.
///
/// ```
/// use kendali::{TransferFunction, frequency::bandwidth_db};
/// let g = TransferFunction::new(&[3.0], &[1.0, 3.0])?; // 3/(s + 3): 1/√2 at ω = 3
/// let w = bandwidth_db(&g, -10.0 * 2f64.log10())?.unwrap();
/// assert!((w - 3.0).abs() < 1e-12);
/// # Ok::<(), kendali::Error>(())
/// ```
pub fn bandwidth_db<L: super::SisoLoop + ?Sized>(g: &L, drop_db: f64) -> Result<Option<f64>> {
    // A dead time does not change |G|: the bandwidth is that of the rational part.
    let g = match g.as_loop() {
        super::LoopRef::Rational(tf) => tf,
        super::LoopRef::Delayed(d) => d.rational(),
    };
    if !(drop_db.is_finite() && drop_db < 0.0) {
        return Err(Error::InvalidParameter {
            name: "drop_db",
            value: drop_db,
            reason: "must be finite and negative (dB)",
        });
    }
    let g0 = g.dc_gain();
    if !(g0.is_finite() && g0 != 0.0) {
        return Err(Error::MethodNotApplicable {
            method: "bandwidth",
            reason: "the DC gain is zero or infinite; the drop is relative to it",
        });
    }
    // |N/g0|² − 10^(drop/10)·|D|²: the DC gain divides the numerator rather than squaring
    // (g0² overflows beyond ~1e154).
    let f = Frame::of(g);
    let level = 10f64.powf(drop_db / 10.0);
    let g0f = f.num.coeff(0) / f.den.coeff(0);
    let p = jw_abs2(&f.num.div_scalar(g0f))?.try_sub(&jw_abs2(&f.den)?.try_scale(level)?)?;
    let mut w: Vec<f64> = roots_in_square(&compress_even(&p))?
        .into_iter()
        .map(|x| f.omega(x))
        .collect();
    dedup(&mut w);
    Ok(w.first().copied())
}

/// One line per kind of crossing, each crossing as "value at ω rad/s" (numbers by the crate's
/// rule), "none" for an empty list:
/// ```text
/// gain margins:      6.02060 dB (2.00000) at 1.73205 rad/s
/// phase margins:     none
/// sensitivity peaks: |1 + L| = 0.500000 at 1.70000 rad/s
/// real-axis points:  L = 4.00000 at 0 rad/s, L = -0.500000 at 1.73205 rad/s
/// ```
///
/// ```
/// use kendali::{TransferFunction, frequency::all_margins};
/// let a = all_margins(&TransferFunction::new(&[4.0], &[1.0, 3.0, 3.0, 1.0])?)?;
/// let text = a.to_string();
/// assert!(text.starts_with("gain margins:      6.02060 dB (2.00000) at 1.73205 rad/s\n"), "{text}");
/// assert_eq!(text.lines().count(), 4);
/// # Ok::<(), kendali::Error>(())
/// ```
impl core::fmt::Display for AllMargins {
    fn fmt(&self, f: &mut core::fmt::Formatter<'_>) -> core::fmt::Result {
        use crate::format::Num;
        fn list<T>(
            f: &mut core::fmt::Formatter<'_>,
            label: &str,
            items: &[T],
            one: impl Fn(&mut core::fmt::Formatter<'_>, &T) -> core::fmt::Result,
        ) -> core::fmt::Result {
            write!(f, "{label:<19}")?;
            if items.is_empty() {
                f.write_str("none")?;
            }
            for (i, item) in items.iter().enumerate() {
                if i > 0 {
                    f.write_str(", ")?;
                }
                one(f, item)?;
            }
            writeln!(f)
        }
        list(f, "gain margins:", &self.gain_margins, |f, g| {
            write!(
                f,
                "{} dB ({}) at {} rad/s",
                Num(g.gain_margin_db),
                Num(g.gain_margin),
                Num(g.frequency)
            )
        })?;
        list(f, "phase margins:", &self.phase_margins, |f, p| {
            write!(
                f,
                "{}° (delay margin {} s) at {} rad/s",
                Num(p.phase_margin_deg),
                Num(p.delay_margin),
                Num(p.frequency)
            )
        })?;
        list(f, "sensitivity peaks:", &self.sensitivity_peaks, |f, p| {
            write!(
                f,
                "|1 + L| = {} at {} rad/s",
                Num(p.distance),
                Num(p.frequency)
            )
        })?;
        list(f, "real-axis points:", &self.real_axis_crossings, |f, r| {
            write!(f, "L = {} at {} rad/s", Num(r.value), Num(r.frequency))
        })
    }
}

/// "Ms 1.23456 (5.10000 dB) at 1.00000 rad/s".
///
/// ```
/// use kendali::{TransferFunction, frequency::max_sensitivity};
/// let m = max_sensitivity(&TransferFunction::new(&[4.0], &[1.0, 3.0, 3.0, 1.0])?)?;
/// assert!(m.to_string().starts_with("Ms ") && m.to_string().ends_with(" rad/s"));
/// # Ok::<(), kendali::Error>(())
/// ```
impl core::fmt::Display for MaxSensitivity {
    fn fmt(&self, f: &mut core::fmt::Formatter<'_>) -> core::fmt::Result {
        use crate::format::Num;
        write!(
            f,
            "Ms {} ({} dB) at {} rad/s",
            Num(self.ms),
            Num(20.0 * self.ms.log10()),
            Num(self.frequency)
        )
    }
}

/// "GM 6.02 dB (2.000) at 1.7321 rad/s, PM 45.00° at 1.0000 rad/s, DM 0.7854 s, SM 0.5000";
/// a missing crossing prints as "∞ (no crossing)".
///
/// ```
/// use kendali::{TransferFunction, frequency::margins};
/// let m = margins(&TransferFunction::new(&[4.0], &[1.0, 3.0, 3.0, 1.0])?)?;
/// assert!(m.to_string().starts_with("GM 6.02 dB (2.000) at 1.7321 rad/s"), "{m}");
/// # Ok::<(), kendali::Error>(())
/// ```
impl core::fmt::Display for Margins {
    fn fmt(&self, f: &mut core::fmt::Formatter<'_>) -> core::fmt::Result {
        if let Some(w) = self.phase_crossover_frequency {
            write!(
                f,
                "GM {:.2} dB ({:.3}) at {:.4} rad/s",
                self.gain_margin_db, self.gain_margin, w
            )?;
        } else {
            f.write_str("GM ∞ (no phase crossover)")?;
        }
        if let Some(w) = self.gain_crossover_frequency {
            write!(
                f,
                ", PM {:.2}° at {:.4} rad/s, DM {:.4} s",
                self.phase_margin_deg, w, self.delay_margin
            )?;
        } else {
            f.write_str(", PM ∞ (no gain crossover)")?;
        }
        write!(f, ", SM {:.4}", self.stability_margin)
    }
}
