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

/// `n` points from 10^`start` to 10^`stop`, equally spaced in log₁₀ (numpy's `logspace`);
/// the frequency counterpart of [`response::linspace`](crate::response::linspace), with the
/// same checks.
///
/// # Errors
/// [`Error::NonFinite`] for non-finite exponents, [`Error::InvalidParameter`] for `n < 2` or
/// `stop ≤ start`, [`Error::TooLarge`] for `n` above
/// [`MAX_GRID_POINTS`](crate::response::MAX_GRID_POINTS) (checked before allocating),
/// [`Error::Overflow`] when 10^`start` or 10^`stop` is not a finite positive f64 (an
/// exponent beyond about ±308).
///
/// ```
/// let w = kendali::frequency::logspace(-1.0, 1.0, 3)?;
/// assert!((w[0] - 0.1).abs() < 1e-15 && (w[1] - 1.0).abs() < 1e-15 && (w[2] - 10.0).abs() < 1e-13);
/// assert!(kendali::frequency::logspace(0.0, 1.0, 1).is_err());
/// # Ok::<(), kendali::Error>(())
/// ```
pub fn logspace(start: f64, stop: f64, n: usize) -> Result<Vec<f64>> {
    let exponents = crate::response::linspace(start, stop, n)?;
    for e in [start, stop] {
        let w = 10f64.powf(e);
        if !(w.is_finite() && w > 0.0) {
            return Err(Error::Overflow {
                what: "logspace frequency 10^exponent (beyond the range of f64)",
            });
        }
    }
    Ok(exponents.into_iter().map(|e| 10f64.powf(e)).collect())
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
/// |G| is that of [`frequency_response`] bit for bit; the principal arg and the log₁₀ of the
/// dB come from the crate's own branch-free `atan2` and `log10` (within 2 ulp of libm's; in
/// continuous time the frequencies go through a vectorised kernel, built for AVX-512F or AVX2
/// where the CPU has them, with identical results on every CPU).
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
/// let b = bode(&g, &logspace(-3.0, 3.0, 200)?)?;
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
    // a reduction without early exit (it vectorises), then the first offender
    if !all_finite_non_negative(omega) {
        if let Some(&w) = omega.iter().find(|w| !(w.is_finite() && **w >= 0.0)) {
            return Err(Error::InvalidParameter {
                name: "omega",
                value: w,
                reason: "frequencies must be finite and ≥ 0",
            });
        }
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
    let n = omega.len();
    // The kernel writes |G|, 20·log₁₀|G| and the principal arg (radians, into `phase_deg`)
    // for every frequency; the unwrapping pass below then turns the arg into the unwrapped
    // phase in degrees in place. No allocation beyond the output vectors.
    let mut out = Bode {
        omega: omega.to_vec(),
        magnitude: Vec::with_capacity(n),
        magnitude_db: Vec::with_capacity(n),
        phase_deg: Vec::with_capacity(n),
    };
    let ts = g.sample_time();
    match ts {
        None => continuous_kernel(
            g.num().coeffs(),
            g.den().coeffs(),
            omega,
            [
                &mut out.magnitude,
                &mut out.magnitude_db,
                &mut out.phase_deg,
            ],
        ),
        Some(ts) => {
            for &w in omega {
                let v = g.eval(Complex64::from_polar(1.0, w * ts));
                let (mag, db, arg) = polar_db(v.re, v.im);
                out.magnitude.push(mag);
                out.magnitude_db.push(db);
                out.phase_deg.push(arg);
            }
        }
    }
    // The branch reference only has to be right to within ±π: it is a sum of continuous
    // factor phases (conjugate pairs merged into one quadratic factor) from a polynomial
    // arctangent accurate to 2e-5 rad, so one exact `atan2` per frequency (of G itself, in
    // the kernel) is left, and the reference is needed only where the phase cannot be
    // carried (below). Beyond 10⁴ factors the approximation errors could add up: exact then.
    let zf = Factors::new(&zeros);
    let pf = Factors::new(&poles);
    let exact_reference = zeros.len() + poles.len() > 10_000;
    let reference = |w: f64| {
        if exact_reference {
            let contribution =
                |roots: &[Complex64]| roots.iter().map(|r| factor_arg(w, ts, *r)).sum::<f64>();
            gain_arg + contribution(&zeros) - contribution(&poles)
        } else {
            let x = match ts {
                None => Complex64::new(0.0, w),
                Some(ts) => Complex64::from_polar(1.0, w * ts),
            };
            gain_arg + zf.phase(w, x, ts) - pf.phase(w, x, ts)
        }
    };
    // Continuous time: between neighbouring frequencies the phase of the factor jω − r
    // (r = a + jb) moves by at most Δω·|a|/(a² + d²), d the distance from b to the interval
    // (the largest slope of arctan((ω − b)/a) on it). When the sum over all factors is
    // below `STEP_BOUND` < π, the true change is the principal value of the change of arg G
    // and the phase is carried from the previous frequency with no reference needed.
    // `slow_sum` = Σ 1/|a| bounds the sum with d = 0 (∞ with a root on the axis). Next
    // cheapest: over a block of `BLOCK` steps, d is at least the distance from b to the
    // block's whole range of ω, so one sum per block bounds every step in it.
    let axis: Vec<(f64, f64)> = zeros
        .iter()
        .chain(&poles)
        .map(|r| (r.re.abs(), r.im))
        .collect();
    let slow_sum: f64 = axis.iter().map(|&(a, _)| 1.0 / a).sum();
    let mut block: Option<(usize, f64)> = None; // (block index, slope sum over its range)
    let continuous = ts.is_none();
    // By chunks of `CHUNK` frequencies: first (vectorised) the principal step of arg G from
    // the previous frequency and whether the cheap bound Δω·Σ 1/|a| allows carrying it, then
    // the sequential pass that carries the phase or takes the reference.
    const CHUNK: usize = 64;
    // the previous frequency, its principal arg and its phase (NaN: none yet)
    let (mut w0, mut arg0, mut phase0) = (0.0, 0.0, f64::NAN);
    let mut k0 = 0;
    while k0 < n {
        let m = CHUNK.min(n - k0);
        let (ws, args) = (&omega[k0..k0 + m], &out.phase_deg[k0..k0 + m]);
        let mut step = [0.0f64; CHUNK];
        let mut cheap = [false; CHUNK];
        let principal_step = |exact: f64, previous: f64| {
            let step = exact - previous;
            let wrap = if step >= PI {
                2.0 * PI
            } else if step <= -PI {
                -2.0 * PI
            } else {
                0.0
            };
            step - wrap
        };
        step[0] = principal_step(args[0], arg0);
        cheap[0] = (ws[0] - w0).abs() * slow_sum < STEP_BOUND;
        for i in 1..m {
            step[i] = principal_step(args[i], args[i - 1]);
            cheap[i] = (ws[i] - ws[i - 1]).abs() * slow_sum < STEP_BOUND;
        }
        arg0 = args[m - 1];
        for i in 0..m {
            let k = k0 + i;
            let (w, exact) = (omega[k], out.phase_deg[k]);
            let carry = continuous
                && exact.is_finite()
                && phase0.is_finite()
                && (cheap[i] || slow_step_ok(omega, &axis, &mut block, k, w0));
            let phase = if carry {
                phase0 + step[i]
            } else {
                let reference = reference(w);
                exact + 2.0 * PI * ((reference - exact) / (2.0 * PI)).round()
            };
            (w0, phase0) = (w, phase);
            out.phase_deg[k] = phase;
        }
        k0 += m;
    }
    for p in &mut out.phase_deg {
        *p = p.to_degrees();
    }
    Ok(out)
}

/// See [`rational_bode`]: below it, a step of the phase carried between neighbouring
/// frequencies is the principal value of the step of arg G.
const STEP_BOUND: f64 = 2.5;
/// Steps per block of [`slow_step_ok`]'s block bound.
const BLOCK: usize = 32;

/// Σ a/(a² + d²) over the roots (a, b) = (|Re r|, Im r), d the distance from b to [lo, hi]:
/// the largest slope of the phase on [lo, hi] (see [`rational_bode`]). NaN for a root on the
/// axis inside the interval (a = d = 0), which fails every `< STEP_BOUND` test.
fn slope_sum(axis: &[(f64, f64)], lo: f64, hi: f64) -> f64 {
    let mut sum = 0.0;
    for &(a, b) in axis {
        let d = (lo - b).max(b - hi).max(0.0);
        sum += a / (a * a + d * d);
    }
    sum
}

/// Whether the step from `w0` to ω = `omega[k]` may be carried when Δω·Σ 1/|a| is too large:
/// first the slope sum over the whole block of `BLOCK` steps around k (computed once per block,
/// cached in `block`), then the step's own. Kept out of line: the cheap test passes nearly
/// always.
#[cold]
#[inline(never)]
fn slow_step_ok(
    omega: &[f64],
    axis: &[(f64, f64)],
    block: &mut Option<(usize, f64)>,
    k: usize,
    w0: f64,
) -> bool {
    let w = omega[k];
    let dw = (w - w0).abs();
    let b = k / BLOCK;
    let s = match *block {
        Some((i, s)) if i == b => s,
        _ => {
            // the block's steps end at k' ∈ [b·BLOCK, (b+1)·BLOCK) and start one frequency
            // earlier
            let range = &omega[(b * BLOCK).saturating_sub(1)..omega.len().min((b + 1) * BLOCK)];
            let lo = range.iter().copied().fold(f64::INFINITY, f64::min);
            let hi = range.iter().copied().fold(f64::NEG_INFINITY, f64::max);
            let s = slope_sum(axis, lo, hi);
            *block = Some((b, s));
            s
        }
    };
    dw * s < STEP_BOUND || dw * slope_sum(axis, w0.min(w), w0.max(w)) < STEP_BOUND
}

/// True when every ω is finite and ≥ 0 (−0 included). Arithmetic on four lane accumulators
/// instead of comparisons with an early exit, so that it vectorises: Σ 0·ω is 0 unless
/// some ω is ±∞ or NaN, and the lane minima are ≥ 0 unless some ω is negative.
fn all_finite_non_negative(omega: &[f64]) -> bool {
    let (chunks, rest) = omega.as_chunks::<4>();
    let (mut nan, mut low) = ([0.0f64; 4], [0.0f64; 4]);
    for c in chunks {
        for l in 0..4 {
            nan[l] += c[l] * 0.0;
            low[l] = low[l].min(c[l]);
        }
    }
    for (l, &w) in rest.iter().enumerate() {
        nan[l] += w * 0.0;
        low[l] = low[l].min(w);
    }
    (0..4).all(|l| nan[l] == 0.0 && low[l] >= 0.0)
}

/// Frequencies per chunk of the continuous-time kernel: each step below is written once per
/// lane on plain arrays, which LLVM turns into vector instructions (two f64 per SSE2
/// register, four per AVX2 one, eight per AVX-512 one).
const LANES: usize = 16;

/// |G(jω)|, 20·log₁₀|G(jω)| and the principal arg G(jω) (radians) of G = N/D for every ω,
/// `LANES` frequencies at a time, appended to `out` = [magnitude, dB, arg]. Bit for bit the values of
/// [`TransferFunction::freq_response`] (the same Horner recurrence and complex division) up
/// to the final `hypot`/`log10`/`atan2`, which are [`super::fastmath`]'s (within 2 ulp of
/// libm).
///
/// On x86-64 CPUs with AVX-512F or AVX2 the same code runs compiled for those (eight or four
/// f64 per register, three-operand instructions), chosen at run time: the same IEEE
/// operations in the same order (Rust never fuses a·b + c into an FMA, nor uses approximate
/// reciprocals), so the results are identical on every CPU.
fn continuous_kernel(num: &[f64], den: &[f64], omega: &[f64], out: [&mut Vec<f64>; 3]) {
    #[cfg(target_arch = "x86_64")]
    {
        if std::is_x86_feature_detected!("avx512f") {
            // SAFETY: `continuous_kernel_avx512` only requires the CPU to support AVX-512F
            // (its `#[target_feature]`), which was detected at run time just above.
            unsafe { continuous_kernel_avx512(num, den, omega, out) };
            return;
        }
        if std::is_x86_feature_detected!("avx2") {
            // SAFETY: `continuous_kernel_avx2` only requires the CPU to support AVX2 (its
            // `#[target_feature]`), which was detected at run time just above.
            unsafe { continuous_kernel_avx2(num, den, omega, out) };
            return;
        }
    }
    continuous_kernel_body(num, den, omega, out);
}

/// [`continuous_kernel_body`] compiled for AVX-512F (eight f64 per register).
#[cfg(target_arch = "x86_64")]
#[target_feature(enable = "avx512f")]
fn continuous_kernel_avx512(num: &[f64], den: &[f64], omega: &[f64], out: [&mut Vec<f64>; 3]) {
    continuous_kernel_body(num, den, omega, out);
}

/// [`continuous_kernel_body`] compiled for AVX2 (four f64 per register).
#[cfg(target_arch = "x86_64")]
#[target_feature(enable = "avx2")]
fn continuous_kernel_avx2(num: &[f64], den: &[f64], omega: &[f64], out: [&mut Vec<f64>; 3]) {
    continuous_kernel_body(num, den, omega, out);
}

/// [`continuous_kernel`]'s three passes: G(jω) by chunks of `LANES` frequencies (|G| into
/// `magnitude`, Re G and Im G parked in `magnitude_db` and `arg`), then arg G, then the dB.
/// Short passes keep the dependency chain of each loop iteration short, so the CPU overlaps
/// many iterations (one pass with everything is latency-bound).
#[inline(always)]
fn continuous_kernel_body(num: &[f64], den: &[f64], omega: &[f64], out: [&mut Vec<f64>; 3]) {
    let [magnitude, magnitude_db, arg] = out;
    let n = omega.len();
    let mut k = 0;
    while k < n {
        let m = LANES.min(n - k);
        // the last, partial chunk is padded with its own first frequency
        let mut w = [omega[k]; LANES];
        w[..m].copy_from_slice(&omega[k..k + m]);
        let (mag, re, im) = continuous_lanes(num, den, &w);
        magnitude.extend_from_slice(&mag[..m]);
        magnitude_db.extend_from_slice(&re[..m]);
        arg.extend_from_slice(&im[..m]);
        k += m;
    }
    for (a, &re) in arg.iter_mut().zip(magnitude_db.iter()) {
        *a = super::fastmath::atan2(*a, re);
    }
    for (db, &mag) in magnitude_db.iter_mut().zip(magnitude.iter()) {
        *db = 20.0 * super::fastmath::log10(mag);
    }
}

/// |G|, Re G and Im G on one chunk: `Polynomial::eval_jw`'s recurrence for N(jω) and D(jω)
/// and num-complex's division, lane by lane.
#[inline(always)]
#[allow(clippy::type_complexity)]
fn continuous_lanes(
    num: &[f64],
    den: &[f64],
    w: &[f64; LANES],
) -> ([f64; LANES], [f64; LANES], [f64; LANES]) {
    let horner = |c: &[f64]| {
        let (mut re, mut im) = ([0.0f64; LANES], [0.0f64; LANES]);
        for &c in c {
            for l in 0..LANES {
                let r = -im[l] * w[l] + c;
                im[l] = re[l] * w[l];
                re[l] = r;
            }
        }
        (re, im)
    };
    let (nr, ni) = horner(num);
    let (dr, di) = horner(den);
    let (mut mag, mut vre, mut vim) = ([0.0; LANES], [0.0; LANES], [0.0; LANES]);
    let mut slow = false;
    for l in 0..LANES {
        // (a + jb)/(c + jd) = ((ac + bd) + j(bc − ad))/(c² + d²)
        let norm_sqr = dr[l] * dr[l] + di[l] * di[l];
        let re = (nr[l] * dr[l] + ni[l] * di[l]) / norm_sqr;
        let im = (ni[l] * dr[l] - nr[l] * di[l]) / norm_sqr;
        let mag2 = re * re + im * im;
        slow |= !(mag2.is_finite() && mag2 > f64::MIN_POSITIVE);
        mag[l] = mag2.sqrt();
        vre[l] = re;
        vim[l] = im;
    }
    // |G|² over- or underflowed in some lane: `hypot` there (rare; a jump, not a select)
    if slow {
        for l in 0..LANES {
            mag[l] = polar_db(vre[l], vim[l]).0;
        }
    }
    (mag, vre, vim)
}

/// (|v|, 20·log₁₀|v|, arg v) of v = re + j·im: |v| as √(re² + im²) where that neither over-
/// nor underflows, `hypot` otherwise.
#[inline(always)]
fn polar_db(re: f64, im: f64) -> (f64, f64, f64) {
    let mag2 = re * re + im * im;
    let mag = if mag2.is_finite() && mag2 > f64::MIN_POSITIVE {
        mag2.sqrt()
    } else {
        re.hypot(im)
    };
    (
        mag,
        20.0 * super::fastmath::log10(mag),
        super::fastmath::atan2(im, re),
    )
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

    /// The phase carried between neighbouring frequencies (when the slope bound allows) is
    /// the phase the per-frequency branch reference gives, on random continuous systems with
    /// lightly damped, unstable, integrating and imaginary-axis roots, on sorted, reversed,
    /// shuffled and repeated grids.
    #[test]
    fn carried_phase_equals_the_reference_phase() {
        let mut seed = 0x2545_F491_4F6C_DD1Du64;
        let mut next = move || {
            seed ^= seed << 13;
            seed ^= seed >> 7;
            seed ^= seed << 17;
            (seed >> 11) as f64 / (1u64 << 53) as f64
        };
        for case in 0..200 {
            let roots = |n: usize, next: &mut dyn FnMut() -> f64| {
                let mut r = Vec::new();
                while r.len() < n {
                    let kind = next();
                    let re = if kind < 0.1 {
                        0.0
                    } else if kind < 0.3 {
                        -1e-3 * next()
                    } else {
                        (next() - 0.7) * 10.0
                    };
                    if r.len() + 2 <= n && next() < 0.6 {
                        let im = 10.0 * next();
                        r.push(Complex64::new(re, im));
                        r.push(Complex64::new(re, -im));
                    } else {
                        r.push(Complex64::new(re, 0.0));
                    }
                }
                r
            };
            let nz = (next() * 5.0) as usize;
            let np = nz + 1 + (next() * 6.0) as usize;
            let zeros = roots(nz, &mut next);
            let poles = roots(np, &mut next);
            let num = crate::Polynomial::from_roots(&zeros).unwrap();
            let den = crate::Polynomial::from_roots(&poles).unwrap();
            let g = TransferFunction::from_polynomials(num, den, None).unwrap();
            let mut w = logspace(-3.0, 2.0, 400).unwrap();
            match case % 4 {
                1 => w.reverse(),
                2 => {
                    for i in (1..w.len()).rev() {
                        let j = (next() * (i + 1) as f64) as usize;
                        w.swap(i, j.min(i));
                    }
                }
                3 => {
                    let dup = w.clone();
                    w.extend(dup);
                }
                _ => {}
            }
            let b = rational_bode(&g, &w).unwrap();
            let (zeros, poles) = (
                robust_roots(g.num()).unwrap(),
                robust_roots(g.den()).unwrap(),
            );
            for (k, &wk) in w.iter().enumerate() {
                let v = g.freq_response(wk);
                if !(v.norm() > 1e-300 && v.norm() < 1e300) {
                    continue;
                }
                let reference: f64 = zeros.iter().map(|r| factor_arg(wk, None, *r)).sum::<f64>()
                    - poles.iter().map(|r| factor_arg(wk, None, *r)).sum::<f64>()
                    + if g.num().leading() / g.den().leading() < 0.0 {
                        PI
                    } else {
                        0.0
                    };
                let exact = v.arg();
                let want = exact + 2.0 * PI * ((reference - exact) / (2.0 * PI)).round();
                assert!(
                    (b.phase_deg[k] - want.to_degrees()).abs() < 1e-9,
                    "case {case}, ω = {wk}: {} vs {}",
                    b.phase_deg[k],
                    want.to_degrees()
                );
            }
        }
    }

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

    /// A build of `continuous_kernel_body`.
    type Kernel = dyn Fn(&[f64], &[f64], &[f64], [&mut Vec<f64>; 3]);

    /// The kernel builds chosen at run time (AVX-512F, AVX2, where the CPU has them) give
    /// the baseline build's results bit for bit, on random systems and frequencies; and the
    /// magnitudes are those of `frequency_response` bit for bit.
    #[test]
    fn kernel_builds_agree_bit_for_bit() {
        let mut seed = 0x0123_4567_89AB_CDEFu64;
        let mut next = move || {
            seed ^= seed << 13;
            seed ^= seed >> 7;
            seed ^= seed << 17;
            (seed >> 11) as f64 / (1u64 << 53) as f64
        };
        for case in 0..50 {
            let coeffs = |n: usize, next: &mut dyn FnMut() -> f64| {
                (0..n)
                    .map(|_| (next() - 0.5) * 10f64.powf(6.0 * next() - 3.0))
                    .collect::<Vec<f64>>()
            };
            let nn = 1 + (next() * 6.0) as usize;
            let nd = nn + (next() * 8.0) as usize;
            let (mut num, mut den) = (coeffs(nn, &mut next), coeffs(nd, &mut next));
            num[0] = num[0].abs().max(1e-3);
            den[0] = den[0].abs().max(1e-3);
            let g = TransferFunction::new(&num, &den).unwrap();
            let (num, den) = (g.num().coeffs(), g.den().coeffs());
            let w: Vec<f64> = (0..37 + case)
                .map(|_| 10f64.powf(8.0 * next() - 4.0))
                .collect();
            let run = |f: &Kernel| {
                let (mut a, mut b, mut c) = (Vec::new(), Vec::new(), Vec::new());
                f(num, den, &w, [&mut a, &mut b, &mut c]);
                let bits = |v: &[f64]| v.iter().map(|x| x.to_bits()).collect::<Vec<u64>>();
                (bits(&a), bits(&b), bits(&c))
            };
            let base = run(&|n, d, w, o| continuous_kernel_body(n, d, w, o));
            assert_eq!(run(&|n, d, w, o| continuous_kernel(n, d, w, o)), base);
            #[cfg(target_arch = "x86_64")]
            {
                if std::is_x86_feature_detected!("avx2") {
                    // SAFETY: AVX2 detected just above.
                    let avx2 = run(&|n, d, w, o| unsafe { continuous_kernel_avx2(n, d, w, o) });
                    assert_eq!(avx2, base, "case {case}");
                }
                if std::is_x86_feature_detected!("avx512f") {
                    // SAFETY: AVX-512F detected just above.
                    let avx512 = run(&|n, d, w, o| unsafe { continuous_kernel_avx512(n, d, w, o) });
                    assert_eq!(avx512, base, "case {case}");
                }
            }
            let r = frequency_response(&g, &w);
            for (k, z) in r.iter().enumerate() {
                let m2 = z.norm_sqr();
                if m2.is_finite() && m2 > f64::MIN_POSITIVE {
                    assert_eq!(base.0[k], m2.sqrt().to_bits(), "case {case}, ω = {}", w[k]);
                }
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
