//! Root locus of D(s) + K·N(s) = 0 over K ≥ 0 (the closed-loop poles of K·G, G = N/D), and the
//! classical construction rules.
//!
//! # Branch tracking
//! Starting from the poles at K = 0, the gain is stepped adaptively: after each step the new
//! roots are assigned to the branches by the optimal (minimum total squared distance)
//! matching to the previous roots, and the step is accepted only if every root moved less than
//! `max_move` (relative to the locus scale) **and** less than a third of the distance from its
//! previous position to the nearest other root — so two roots approaching a breakaway point
//! force small steps and cannot be swapped. Accepted steps grow by 1.5×, rejected ones halve.
//!
//! # Rules (Ogata, *Modern Control Engineering*, §6-2)
//! * n − m asymptotes at angles (2l + 1)·180°/(n − m) from the centroid σ = (Σpᵢ − Σzⱼ)/(n − m).
//! * Breakaway/break-in points: real roots of N·D′ − N′·D = 0 with K = −D/N ≥ 0.
//! * Imaginary-axis crossings: D(jω) + K·N(jω) = 0 with real K ≥ 0, i.e. the real roots of
//!   Im(D(jω)·conj N(jω)) = 0 with K = −Re(D·conj N)/|N|² ≥ 0. They are the ends of the
//!   intervals found by the parametric Routh test.
//! * Departure angle from a simple pole pₖ: 180° + Σ∠(pₖ − zⱼ) − Σ_{i≠k}∠(pₖ − pᵢ); arrival
//!   angle at a simple zero zₖ: 180° − Σ_{j≠k}∠(zₖ − zⱼ) + Σ∠(zₖ − pᵢ) (add 180° to both when
//!   the leading coefficients of N and D have opposite signs).
//!
//! ```
//! use kendali::{TransferFunction, stability::root_locus::{root_locus, RootLocusOptions}};
//! let g = TransferFunction::new(&[1.0], &[1.0, 3.0, 2.0, 0.0])?; // 1/(s(s+1)(s+2))
//! let rl = root_locus(&g, &RootLocusOptions::default())?;
//! assert_eq!(rl.branches().len(), 3);
//! assert_eq!(rl.gains()[0], 0.0);
//! # Ok::<(), kendali::Error>(())
//! ```

use core::f64::consts::PI;

use num_complex::Complex64;

use crate::polynomial::{jw_parts, real_roots, robust_roots};
use crate::{Error, Polynomial, Result, TransferFunction};

/// Tuning knobs of [`root_locus`].
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct RootLocusOptions {
    /// Largest gain; `None` picks one where the finite branches are close to the zeros and
    /// the others far out (1000 × the largest characteristic gain, see [`root_locus`]).
    pub k_max: Option<f64>,
    /// Largest root movement per step, relative to the locus scale (1 + the largest |pole| or
    /// |zero|), or to the root's own modulus where that is larger (branches going to infinity).
    pub max_move: f64,
    /// Budget of gain values.
    pub max_points: usize,
}

impl Default for RootLocusOptions {
    fn default() -> Self {
        Self {
            k_max: None,
            max_move: 0.02,
            max_points: 20_000,
        }
    }
}

/// Root-locus branches: `branches()[b][i]` is root b at gain `gains()[i]`.
#[derive(Clone, Debug, PartialEq)]
pub struct RootLocus {
    gains: Vec<f64>,
    branches: Vec<Vec<Complex64>>,
    scale: f64,
}

impl RootLocus {
    /// The gains, increasing from 0.
    #[must_use]
    pub fn gains(&self) -> &[f64] {
        &self.gains
    }

    /// One vector of roots per branch, aligned with [`RootLocus::gains`].
    #[must_use]
    pub fn branches(&self) -> &[Vec<Complex64>] {
        &self.branches
    }

    /// The locus scale used for step control: 1 + max |pole|, |zero|.
    #[must_use]
    pub fn scale(&self) -> f64 {
        self.scale
    }
}

/// The locus algebra is the same in s and z; only a proper G is accepted (so the number of
/// branches is the degree of D).
fn check_proper(g: &TransferFunction, what: &'static str) -> Result<()> {
    if !g.is_proper() {
        return Err(Error::Improper {
            operation: what,
            num_degree: g.num().degree(),
            den_degree: g.den().degree(),
        });
    }
    Ok(())
}

/// Optimal assignment of `new` to `old` (minimum total squared distance): exact by
/// permutations up to 7 roots, greedy on sorted pair distances above.
fn assign(old: &[Complex64], new: &[Complex64]) -> Vec<Complex64> {
    let n = old.len();
    let cost = |i: usize, j: usize| (old[i] - new[j]).norm_sqr();
    if n <= 7 {
        let mut best = (f64::INFINITY, Vec::new());
        let mut perm: Vec<usize> = (0..n).collect();
        permute(&mut perm, 0, &mut |p| {
            let c: f64 = p.iter().enumerate().map(|(i, &j)| cost(i, j)).sum();
            if c < best.0 {
                best = (c, p.to_vec());
            }
        });
        return best.1.iter().map(|&j| new[j]).collect();
    }
    let mut pairs: Vec<(f64, usize, usize)> = (0..n)
        .flat_map(|i| (0..n).map(move |j| (i, j)))
        .map(|(i, j)| (cost(i, j), i, j))
        .collect();
    pairs.sort_by(|a, b| a.0.total_cmp(&b.0));
    let mut out = vec![Complex64::new(f64::NAN, 0.0); n];
    let (mut ui, mut uj) = (vec![false; n], vec![false; n]);
    for (_, i, j) in pairs {
        if !ui[i] && !uj[j] {
            out[i] = new[j];
            ui[i] = true;
            uj[j] = true;
        }
    }
    out
}

fn permute(p: &mut Vec<usize>, k: usize, f: &mut dyn FnMut(&[usize])) {
    if k == p.len() {
        f(p);
        return;
    }
    for i in k..p.len() {
        p.swap(k, i);
        permute(p, k + 1, f);
        p.swap(k, i);
    }
}

/// Branches of the closed-loop poles of K·G(s) for 0 ≤ K ≤ k_max, tracked continuously.
///
/// With `k_max = None` the largest gain is 1000 × max(1, the breakaway and axis-crossing gains,
/// |D/N| at the locus scale), enough for the finite branches to approach the zeros.
///
/// # Errors
/// [`Error::Improper`] for an improper G; [`Error::InvalidParameter`] for a bad option;
/// [`Error::NotConverged`] when the step shrinks below 1e-14 of K or the point budget
/// (`max_points`) runs out; [`Error::Overflow`] when the automatic gain range exceeds f64
/// (e.g. G = 1e-306/(s + 1): give `k_max`).
///
/// # Examples
/// ```
/// use kendali::{TransferFunction, stability::root_locus::{root_locus, RootLocusOptions}};
/// // 1/(s(s + 2)): the two branches meet at s = −1 (K = 1) and leave vertically.
/// let g = TransferFunction::new(&[1.0], &[1.0, 2.0, 0.0])?;
/// let rl = root_locus(&g, &RootLocusOptions { k_max: Some(10.0), ..Default::default() })?;
/// let last = rl.branches().iter().map(|b| *b.last().unwrap()).collect::<Vec<_>>();
/// assert!(last.iter().all(|z| (z.re + 1.0).abs() < 1e-9 && (z.im.abs() - 3.0).abs() < 1e-9));
/// # Ok::<(), kendali::Error>(())
/// ```
pub fn root_locus(g: &TransferFunction, options: &RootLocusOptions) -> Result<RootLocus> {
    check_proper(g, "root_locus")?;
    if !(options.max_move > 0.0 && options.max_move.is_finite()) {
        return Err(Error::InvalidParameter {
            name: "max_move",
            value: options.max_move,
            reason: "must be finite and > 0",
        });
    }
    let (n, d) = (g.num(), g.den());
    if n.is_zero() {
        return Err(Error::ZeroPolynomial {
            what: "numerator of the root-locus system",
        });
    }
    let poles = robust_roots(d)?;
    let zeros = robust_roots(n)?;
    let scale = 1.0
        + poles
            .iter()
            .chain(&zeros)
            .map(|z| z.norm())
            .fold(0.0, f64::max);
    let k_max = match options.k_max {
        Some(k) if k > 0.0 && k.is_finite() => k,
        Some(k) => {
            return Err(Error::InvalidParameter {
                name: "k_max",
                value: k,
                reason: "must be finite and > 0",
            })
        }
        None => {
            let mut k: f64 = 1.0;
            for b in breakaway_points(g)? {
                k = k.max(b.gain);
            }
            for c in imaginary_axis_crossings(g)? {
                k = k.max(c.gain);
            }
            let ratio = (d.eval(scale) / n.eval(scale)).abs();
            if ratio.is_finite() {
                k = k.max(ratio);
            }
            1000.0 * k
        }
    };
    if !(k_max.is_finite() && k_max > 0.0) {
        return Err(Error::Overflow {
            what: "automatic root-locus gain range (1000·|D/N| at the locus scale; pass RootLocusOptions::k_max)",
        });
    }
    let roots_at =
        |k: f64| -> Result<Vec<Complex64>> { robust_roots(&d.try_add(&n.try_scale(k)?)?) };
    let mut gains = vec![0.0];
    let mut current = poles.clone();
    let mut branches: Vec<Vec<Complex64>> = current.iter().map(|&p| vec![p]).collect();
    let mut k = 0.0;
    let mut h = k_max * 1e-6;
    let move_abs = options.max_move * scale;
    while k < k_max {
        if gains.len() >= options.max_points {
            return Err(Error::NotConverged {
                what: "root locus (the point budget RootLocusOptions::max_points ran out: raise it or max_move, or lower k_max)",
                iterations: gains.len(),
            });
        }
        let kn = (k + h).min(k_max);
        let cand = assign(&current, &roots_at(kn)?);
        let ok = cand.iter().enumerate().all(|(i, z)| {
            let moved = (z - current[i]).norm();
            let nearest = current
                .iter()
                .enumerate()
                .filter(|&(j, _)| j != i)
                .map(|(_, w)| (w - current[i]).norm())
                .fold(f64::INFINITY, f64::min);
            // Far from the poles and zeros (a branch on its way to infinity) the allowed move
            // grows with |z|, so an asymptote is followed in geometric, not uniform, steps.
            let limit = move_abs.max(options.max_move * current[i].norm());
            moved <= limit && (moved <= nearest / 3.0 || moved <= 5e-3 * move_abs)
        });
        if ok {
            k = kn;
            current = cand;
            gains.push(k);
            for (b, z) in branches.iter_mut().zip(&current) {
                b.push(*z);
            }
            h *= 1.5;
        } else {
            h *= 0.5;
            if h < 1e-15 * k.max(1.0) {
                return Err(Error::NotConverged {
                    what: "root locus (the gain step fell below 1e-15 of K: branches collide; raise max_move or lower k_max)",
                    iterations: gains.len(),
                });
            }
        }
    }
    Ok(RootLocus {
        gains,
        branches,
        scale,
    })
}

/// Asymptotes of the root locus: centroid and angles.
#[derive(Clone, Debug, PartialEq)]
pub struct Asymptotes {
    /// σ = (Σpᵢ − Σzⱼ)/(n − m), on the real axis.
    pub centroid: f64,
    /// Angles in degrees, (2l + 1)·180°/(n − m) for l = 0 … n − m − 1 (l·360°/(n − m) when
    /// the leading coefficients of N and D have opposite signs).
    pub angles_deg: Vec<f64>,
}

/// The n − m asymptotes (none when n = m).
///
/// # Errors
/// [`Error::Improper`] for an improper G.
///
/// ```
/// use kendali::{TransferFunction, stability::root_locus::asymptotes};
/// let a = asymptotes(&TransferFunction::new(&[1.0], &[1.0, 3.0, 2.0, 0.0])?)?;
/// assert_eq!(a.angles_deg, vec![60.0, 180.0, 300.0]);
/// assert!((a.centroid + 1.0).abs() < 1e-15);
/// # Ok::<(), kendali::Error>(())
/// ```
pub fn asymptotes(g: &TransferFunction) -> Result<Asymptotes> {
    check_proper(g, "asymptotes")?;
    let (n, d) = (g.num(), g.den());
    let q = d.degree() - n.degree();
    if q == 0 {
        return Ok(Asymptotes {
            centroid: f64::NAN,
            angles_deg: Vec::new(),
        });
    }
    // Σ roots = −a_{n−1}/a_n.
    let sum = |p: &Polynomial| {
        if p.degree() == 0 {
            0.0
        } else {
            -p.coeff(p.degree() - 1) / p.leading()
        }
    };
    let centroid = (sum(d) - sum(n)) / q as f64;
    let flip = n.leading() / d.leading() < 0.0;
    let angles_deg = (0..q)
        .map(|l| {
            if flip {
                360.0 * l as f64 / q as f64
            } else {
                180.0 * (2 * l + 1) as f64 / q as f64
            }
        })
        .collect();
    Ok(Asymptotes {
        centroid,
        angles_deg,
    })
}

/// A breakaway or break-in point on the real axis and its gain.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct BreakPoint {
    /// The point s = σ.
    pub s: f64,
    /// The gain K = −D(σ)/N(σ) ≥ 0.
    pub gain: f64,
}

/// Breakaway and break-in points: real roots of N·D′ − N′·D with K = −D/N ≥ 0, sorted by σ.
///
/// # Errors
/// As [`asymptotes`].
///
/// ```
/// use kendali::{TransferFunction, stability::root_locus::breakaway_points};
/// let b = breakaway_points(&TransferFunction::new(&[1.0], &[1.0, 2.0, 0.0])?)?; // 1/(s(s+2))
/// assert_eq!(b.len(), 1);
/// assert!((b[0].s + 1.0).abs() < 1e-15 && (b[0].gain - 1.0).abs() < 1e-15);
/// # Ok::<(), kendali::Error>(())
/// ```
pub fn breakaway_points(g: &TransferFunction) -> Result<Vec<BreakPoint>> {
    check_proper(g, "breakaway_points")?;
    let (n, d) = (g.num(), g.den());
    let p = n
        .try_mul(&d.try_derivative()?)?
        .try_sub(&n.try_derivative()?.try_mul(d)?)?;
    if p.is_zero() {
        return Ok(Vec::new());
    }
    let mut out: Vec<BreakPoint> = real_roots(&p)?
        .into_iter()
        .filter_map(|s| {
            let nv = n.eval(s);
            if nv == 0.0 {
                return None;
            }
            let k = -d.eval(s) / nv;
            (k >= -1e-12 * (d.eval(s).abs() + nv.abs()).max(1e-300) && k.is_finite()).then_some(
                BreakPoint {
                    s,
                    gain: k.max(0.0),
                },
            )
        })
        .collect();
    out.sort_by(|a, b| a.s.total_cmp(&b.s));
    out.dedup_by(|a, b| (a.s - b.s).abs() <= 1e-9 * a.s.abs().max(1.0));
    Ok(out)
}

/// A crossing of the imaginary axis by the locus.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct AxisCrossing {
    /// The gain K ≥ 0.
    pub gain: f64,
    /// The crossing frequency ω ≥ 0 (the poles are at ±jω).
    pub omega: f64,
}

/// Gains K ≥ 0 at which a branch is on the imaginary axis, sorted by gain (continuous time).
///
/// # Errors
/// [`Error::WrongTimeDomain`] for a discrete-time G (the boundary there is the unit circle:
/// use [`unit_circle_crossings`]); as [`asymptotes`].
///
/// ```
/// use kendali::{TransferFunction, stability::root_locus::imaginary_axis_crossings};
/// let c = imaginary_axis_crossings(&TransferFunction::new(&[1.0], &[1.0, 3.0, 2.0, 0.0])?)?;
/// // K = 0 (the pole at the origin) and K = 6 at ω = √2.
/// assert_eq!(c.len(), 2);
/// assert!((c[1].gain - 6.0).abs() < 1e-12 && (c[1].omega - 2f64.sqrt()).abs() < 1e-12);
/// # Ok::<(), kendali::Error>(())
/// ```
pub fn imaginary_axis_crossings(g: &TransferFunction) -> Result<Vec<AxisCrossing>> {
    if g.is_discrete() {
        return Err(Error::WrongTimeDomain {
            operation: "imaginary_axis_crossings",
            needed: "continuous",
        });
    }
    check_proper(g, "imaginary_axis_crossings")?;
    let (nr, ni) = jw_parts(g.num());
    let (dr, di) = jw_parts(g.den());
    // Im(D · conj N) = Di·Nr − Dr·Ni
    let h = di.try_mul(&nr)?.try_sub(&dr.try_mul(&ni)?)?;
    let mut w: Vec<f64> = if h.is_zero() {
        Vec::new()
    } else {
        real_roots(&h)?.into_iter().filter(|&w| w >= 0.0).collect()
    };
    w.sort_by(f64::total_cmp);
    w.dedup_by(|a, b| (*a - *b).abs() <= 1e-10 * a.abs().max(1.0));
    let mut out = Vec::new();
    for w in w {
        let (a, b) = (nr.eval(w), ni.eval(w));
        let n2 = a * a + b * b;
        if n2 == 0.0 {
            continue;
        }
        let k = -(dr.eval(w) * a + di.eval(w) * b) / n2;
        if k >= -1e-12 && k.is_finite() {
            out.push(AxisCrossing {
                gain: k.max(0.0),
                omega: w,
            });
        }
    }
    out.sort_by(|a, b| a.gain.total_cmp(&b.gain));
    Ok(out)
}

/// Gains K ≥ 0 at which a branch of a discrete-time locus is on the unit circle (the
/// stability boundary in z), sorted by gain; `omega` is the crossing's frequency in rad/s,
/// z = e^(jω·Ts), 0 ≤ ω ≤ π/Ts.
///
/// With z on the unit circle, conj N(z) = N(1/z), so 1 + K·G(z) = 0 has a real K exactly where
/// Im(D(z)·N(1/z)) = 0, i.e. at the unit-circle roots of the polynomial
/// z^(n−m)·D(z)·Ñ(z) − N(z)·D̃(z) (Ñ, D̃ the coefficient-reversed N and D of degrees m, n);
/// K = −D(z)/N(z) there. The crossings agree with the gains at which the Jury/Routh count of
/// the bilinear-mapped closed loop changes.
///
/// # Errors
/// [`Error::WrongTimeDomain`] for a continuous-time G (use [`imaginary_axis_crossings`]); as
/// [`asymptotes`].
///
/// ```
/// use kendali::{TransferFunction, stability::root_locus::unit_circle_crossings};
/// // G(z) = 1/(z (z − 0.5)), Ts = 1: closed loop z² − 0.5 z + K, |roots|² = K → K = 1.
/// let g = TransferFunction::new_discrete(&[1.0], &[1.0, -0.5, 0.0], 1.0)?;
/// let c = unit_circle_crossings(&g)?;
/// let k1 = c.iter().find(|c| (c.gain - 1.0).abs() < 1e-9).unwrap();
/// assert!((k1.omega - 0.25f64.acos()).abs() < 1e-9); // z = 0.25 ± j·0.968
/// # Ok::<(), kendali::Error>(())
/// ```
pub fn unit_circle_crossings(g: &TransferFunction) -> Result<Vec<AxisCrossing>> {
    let Some(ts) = g.sample_time() else {
        return Err(Error::WrongTimeDomain {
            operation: "unit_circle_crossings",
            needed: "discrete",
        });
    };
    check_proper(g, "unit_circle_crossings")?;
    let (num, den) = (g.num(), g.den());
    if num.is_zero() {
        return Ok(Vec::new());
    }
    let (m, n) = (num.degree(), den.degree());
    // z^k·N(1/z) as a polynomial: the coefficients reversed (leading zeros trimmed, same value).
    let reversed = |p: &Polynomial| -> Result<Polynomial> {
        let mut c = p.coeffs().to_vec();
        c.reverse();
        Polynomial::new(&c)
    };
    // zⁿ·[D(z)N(1/z) − D(1/z)N(z)] = z^(n−m)·D(z)·Ñ(z) − N(z)·D̃(z), n ≥ m (proper).
    let mut shifted = den.try_mul(&reversed(num)?)?.coeffs().to_vec();
    shifted.extend(core::iter::repeat_n(0.0, n - m));
    let q = Polynomial::new(&shifted)?.try_sub(&num.try_mul(&reversed(den)?)?)?;
    let candidates: Vec<Complex64> = if q.is_zero() {
        Vec::new()
    } else {
        robust_roots(&q)?
    };
    let mut out: Vec<AxisCrossing> = Vec::new();
    for z in candidates {
        if (z.norm() - 1.0).abs() > 1e-6 || z.im < -1e-9 {
            continue;
        }
        let z = z / z.norm();
        let nz = num.eval_complex(z);
        if nz.norm() == 0.0 {
            continue;
        }
        let k = -den.eval_complex(z) / nz;
        if k.im.abs() > 1e-7 * k.norm().max(1.0) || k.re < -1e-12 || !k.re.is_finite() {
            continue;
        }
        let omega = z.im.atan2(z.re).abs() / ts;
        let gain = k.re.max(0.0);
        if !out.iter().any(|c| {
            (c.gain - gain).abs() <= 1e-9 * gain.max(1.0) && (c.omega - omega).abs() <= 1e-9 / ts
        }) {
            out.push(AxisCrossing { gain, omega });
        }
    }
    out.sort_by(|a, b| a.gain.total_cmp(&b.gain));
    Ok(out)
}

/// Departure angles (degrees, in (−180°, 180°]) of the locus from each pole, in the order of
/// `G::poles()`. A pole of multiplicity m (roots within 1e-4 relative of each other) leaves
/// along m directions θ_l = (180° + Σ∠(p − zⱼ) − Σ∠(p − pᵢ) + 360°·l)/m, l = 0 … m−1, the
/// sums over the zeros and the other distinct poles (Ogata, *Modern Control Engineering*,
/// §6-3); its m copies carry the m angles in turn. For a negative loop gain the 180° is 0°.
///
/// # Errors
/// As [`asymptotes`].
///
/// ```
/// use kendali::{TransferFunction, stability::root_locus::departure_angles};
/// // (s + 2)/(s² + 2s + 2): poles −1 ± j; departure at ±(180° + 45° − 90°) = ±135°.
/// let g = TransferFunction::new(&[1.0, 2.0], &[1.0, 2.0, 2.0])?;
/// let a = departure_angles(&g)?;
/// let up = a.iter().find(|(p, _)| p.im > 0.0).unwrap();
/// assert!((up.1 - 135.0).abs() < 1e-9);
/// // A double pole at the origin of 1/(s²(s + 2)) leaves at ±90°.
/// let g = TransferFunction::new(&[1.0], &[1.0, 2.0, 0.0, 0.0])?;
/// let mut d: Vec<f64> = departure_angles(&g)?.iter().filter(|(p, _)| p.norm() < 1e-9).map(|a| a.1).collect();
/// d.sort_by(f64::total_cmp);
/// assert!((d[0] + 90.0).abs() < 1e-9 && (d[1] - 90.0).abs() < 1e-9);
/// # Ok::<(), kendali::Error>(())
/// ```
pub fn departure_angles(g: &TransferFunction) -> Result<Vec<(Complex64, f64)>> {
    check_proper(g, "departure_angles")?;
    let poles = robust_roots(g.den())?;
    let zeros = if g.num().is_zero() {
        Vec::new()
    } else {
        robust_roots(g.num())?
    };
    let flip = g.num().leading() / g.den().leading() < 0.0;
    Ok(angles(&poles, &zeros, flip))
}

/// Arrival angles (degrees, in (−180°, 180°]) of the locus at each finite zero, in the order of
/// `G::zeros()`: θ = 180° + Σ∠(z − pᵢ) − Σ∠(z − zⱼ), split over the multiplicity of a repeated
/// zero as in [`departure_angles`].
///
/// # Errors
/// As [`asymptotes`].
///
/// ```
/// use kendali::{TransferFunction, stability::root_locus::arrival_angles};
/// // (s² + 2s + 2)/(s (s + 3)²)... zeros −1 ± j.
/// let g = TransferFunction::new(&[1.0, 2.0, 2.0], &[1.0, 6.0, 9.0, 0.0])?;
/// let a = arrival_angles(&g)?;
/// assert_eq!(a.len(), 2);
/// assert!(a.iter().all(|(_, th)| th.is_finite()));
/// # Ok::<(), kendali::Error>(())
/// ```
pub fn arrival_angles(g: &TransferFunction) -> Result<Vec<(Complex64, f64)>> {
    check_proper(g, "arrival_angles")?;
    let poles = robust_roots(g.den())?;
    let zeros = if g.num().is_zero() {
        Vec::new()
    } else {
        robust_roots(g.num())?
    };
    let flip = g.num().leading() / g.den().leading() < 0.0;
    Ok(angles(&zeros, &poles, flip))
}

fn angles(own: &[Complex64], other: &[Complex64], flip: bool) -> Vec<(Complex64, f64)> {
    // A root of multiplicity m comes out of floating point as a cluster of radius ~ε^(1/m)
    // (8e-6 for a triple root); their centroid is accurate to ~ε.
    let tol = |a: Complex64, b: Complex64| (a - b).norm() <= 1e-4 * a.norm().max(1.0);
    // Group coincident roots: a root of multiplicity m leaves along m directions.
    let mut cluster: Vec<usize> = (0..own.len()).collect();
    for k in 0..own.len() {
        if let Some(first) = (0..k).find(|&i| tol(own[i], own[k])) {
            cluster[k] = cluster[first];
        }
    }
    let mut out = Vec::with_capacity(own.len());
    for k in 0..own.len() {
        let members: Vec<usize> = (0..own.len())
            .filter(|&i| cluster[i] == cluster[k])
            .collect();
        let m = members.len() as f64;
        let l = members.iter().position(|&i| i == k).unwrap_or(0) as f64;
        let p = members.iter().map(|&i| own[i]).sum::<Complex64>() / m;
        // m·θ = base + Σ∠(p − other) − Σ_{own roots not in the cluster}∠(p − q) + 360°·l
        let same: f64 = (0..own.len())
            .filter(|&i| cluster[i] != cluster[k])
            .map(|i| (p - own[i]).arg())
            .sum();
        let cross: f64 = other.iter().map(|&z| (p - z).arg()).sum();
        let base = if flip { 0.0 } else { PI };
        let th = (base + cross - same + 2.0 * PI * l) / m;
        let mut deg = th.to_degrees().rem_euclid(360.0);
        if deg > 180.0 + 1e-9 {
            deg -= 360.0;
        }
        out.push((own[k], deg));
    }
    out
}
