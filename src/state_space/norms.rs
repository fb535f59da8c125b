//! System norms and the singular-value frequency response: H2, H∞, sigma.

use nalgebra::DMatrix;
use num_complex::Complex64;

use super::StateSpace;
use crate::linalg::schur::ComplexSchur;
use crate::{Error, Result};

/// The H∞ norm of a stable model and the frequency where it is attained.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct HinfNorm {
    /// `‖G‖∞ = sup_ω σ_max(G(jω))` (or over the unit circle for a discrete model).
    pub norm: f64,
    /// A frequency (rad/s) where the supremum is attained: 0 for a peak at dc, ∞ when the
    /// supremum is approached only as ω → ∞ (σ_max(D)); at most π/Ts for a discrete model.
    pub peak_frequency: f64,
}

/// # Frequency response and norms
impl StateSpace {
    /// The transfer matrix `G(s) = C·(sI − A)⁻¹·B + D` (p×m) at a complex point s (z for a
    /// discrete model).
    ///
    /// # Errors
    /// [`Error::Singular`] when s is a pole (sI − A singular); [`Error::NonFinite`] for a
    /// non-finite s or an overflowing result.
    ///
    /// # Examples
    /// ```
    /// use kendali::StateSpace;
    /// use nalgebra::dmatrix;
    /// use num_complex::Complex64;
    /// let ss = StateSpace::new(dmatrix![-2.0], dmatrix![1.0], dmatrix![4.0], dmatrix![0.0])?;
    /// let g = ss.evaluate(Complex64::new(0.0, 2.0))?; // 4/(2j + 2)
    /// assert!((g[(0, 0)] - Complex64::new(1.0, -1.0)).norm() < 1e-15);
    /// # Ok::<(), kendali::Error>(())
    /// ```
    pub fn evaluate(&self, s: Complex64) -> Result<DMatrix<Complex64>> {
        if !(s.re.is_finite() && s.im.is_finite()) {
            return Err(Error::NonFinite {
                what: "evaluation point",
                index: 0,
            });
        }
        let n = self.states();
        let d = self.d.map(|v| Complex64::new(v, 0.0));
        if n == 0 {
            return Ok(d);
        }
        let m = DMatrix::from_fn(n, n, |i, j| {
            let a = Complex64::new(-self.a[(i, j)], 0.0);
            if i == j {
                a + s
            } else {
                a
            }
        });
        let b = self.b.map(|v| Complex64::new(v, 0.0));
        let lu = m.lu();
        let x = lu.solve(&b).ok_or(Error::Singular {
            what: "sI − A (the evaluation point is a pole)",
        })?;
        let g = self.c.map(|v| Complex64::new(v, 0.0)) * x + d;
        if g.iter().any(|z| !(z.re.is_finite() && z.im.is_finite())) {
            return Err(Error::Singular {
                what: "sI − A (the evaluation point is at or too close to a pole)",
            });
        }
        Ok(g)
    }

    /// The frequency response `G(jω)` (continuous) or `G(e^{jωTs})` (discrete) at ω rad/s.
    ///
    /// # Errors
    /// As [`StateSpace::evaluate`]; [`Error::NonFinite`] for a non-finite ω.
    ///
    /// # Examples
    /// ```
    /// use kendali::StateSpace;
    /// use nalgebra::dmatrix;
    /// let ss = StateSpace::new(dmatrix![-1.0], dmatrix![1.0], dmatrix![1.0], dmatrix![0.0])?;
    /// assert!((ss.freq_response(1.0)?[(0, 0)].norm() - 0.5f64.sqrt()).abs() < 1e-15);
    /// # Ok::<(), kendali::Error>(())
    /// ```
    pub fn freq_response(&self, omega: f64) -> Result<DMatrix<Complex64>> {
        if !omega.is_finite() {
            return Err(Error::NonFinite {
                what: "frequency",
                index: 0,
            });
        }
        let s = match self.ts {
            None => Complex64::new(0.0, omega),
            Some(ts) => Complex64::from_polar(1.0, omega * ts),
        };
        self.evaluate(s)
    }

    /// The singular values of the frequency response at each ω (rad/s), largest first: the
    /// MIMO generalisation of the Bode magnitude (MATLAB's and python-control's `sigma`).
    /// Row k holds the min(p, m) singular values at `omega[k]`.
    ///
    /// # Errors
    /// As [`StateSpace::freq_response`] (a frequency on a pole on the imaginary axis);
    /// [`Error::TooLarge`] for more than 10⁷ frequencies.
    ///
    /// # Examples
    /// ```
    /// use kendali::StateSpace;
    /// use nalgebra::dmatrix;
    /// // diag(1/(s + 1), 2/(s + 1)): singular values 2/|jω + 1| and 1/|jω + 1|
    /// let ss = StateSpace::new(dmatrix![-1.0, 0.0; 0.0, -1.0], dmatrix![1.0, 0.0; 0.0, 2.0],
    ///                          dmatrix![1.0, 0.0; 0.0, 1.0], dmatrix![0.0, 0.0; 0.0, 0.0])?;
    /// let sv = ss.sigma(&[0.0, 1.0])?;
    /// assert!((sv[0][0] - 2.0).abs() < 1e-15 && (sv[0][1] - 1.0).abs() < 1e-15);
    /// assert!((sv[1][0] - 2f64.sqrt()).abs() < 1e-15);
    /// # Ok::<(), kendali::Error>(())
    /// ```
    pub fn sigma(&self, omega: &[f64]) -> Result<Vec<Vec<f64>>> {
        const MAX_FREQUENCIES: usize = 10_000_000;
        if omega.len() > MAX_FREQUENCIES {
            return Err(Error::TooLarge {
                what: "number of frequencies",
                requested: omega.len(),
                limit: MAX_FREQUENCIES,
            });
        }
        omega
            .iter()
            .map(|&w| Ok(singular_values(&self.freq_response(w)?)))
            .collect()
    }

    /// The H2 norm: `√trace(C·W_c·Cᵀ)` for a stable continuous model with D = 0 (∞ when
    /// D ≠ 0: the impulse response then holds a Dirac impulse), `√trace(C·W_c·Cᵀ + D·Dᵀ)` for
    /// a stable discrete model (W_c the controllability Gramian). It is the RMS response to
    /// unit white noise, and `‖g‖₂ = (∫ g(t)² dt)^½` for a SISO impulse response g.
    ///
    /// # Errors
    /// [`Error::NotStable`] for an unstable model (the norm is infinite); [`Error::Overflow`]
    /// when the norm (or an intermediate trace) exceeds f64; the errors of the Gramian.
    ///
    /// # Examples
    /// ```
    /// use kendali::StateSpace;
    /// use nalgebra::dmatrix;
    /// // 1/(s + a): ‖G‖₂² = ∫ e^{−2at} dt = 1/(2a)
    /// let ss = StateSpace::new(dmatrix![-2.0], dmatrix![1.0], dmatrix![1.0], dmatrix![0.0])?;
    /// assert!((ss.h2_norm()? - 0.5).abs() < 1e-15);
    /// let with_d = StateSpace::new(dmatrix![-2.0], dmatrix![1.0], dmatrix![1.0], dmatrix![1.0])?;
    /// assert_eq!(with_d.h2_norm()?, f64::INFINITY);
    /// # Ok::<(), kendali::Error>(())
    /// ```
    pub fn h2_norm(&self) -> Result<f64> {
        if self.states() == 0 {
            return Ok(if self.is_discrete() {
                // scaled Frobenius norm: `d.norm()` squares the entries and overflows for
                // entries above 1e154 although the norm itself is representable
                let scale = self.d.amax();
                if scale == 0.0 {
                    0.0
                } else {
                    let h2 = scale * (&self.d / scale).norm();
                    if !h2.is_finite() {
                        return Err(Error::Overflow { what: "H2 norm" });
                    }
                    h2
                }
            } else if self.d.iter().all(|&v| v == 0.0) {
                0.0
            } else {
                f64::INFINITY
            });
        }
        if !self.is_stable()? {
            return Err(Error::NotStable {
                operation: "H2 norm",
            });
        }
        let wc = self.controllability_gramian()?;
        if !self.is_discrete() && self.d.iter().any(|&v| v != 0.0) {
            return Ok(f64::INFINITY);
        }
        // C and D scaled to unit magnitude so that the trace does not overflow for entries
        // above 1e154 when the norm itself is representable
        let scale = if self.is_discrete() {
            self.c.amax().max(self.d.amax())
        } else {
            self.c.amax()
        };
        if scale == 0.0 {
            return Ok(0.0);
        }
        let cs = &self.c / scale;
        let mut t = (&cs * wc * cs.transpose()).trace();
        if self.is_discrete() {
            t += (&self.d / scale).norm_squared();
        }
        // rounding can make a tiny trace negative
        let h2 = scale * t.max(0.0).sqrt();
        if !h2.is_finite() {
            return Err(Error::Overflow { what: "H2 norm" });
        }
        Ok(h2)
    }

    /// The H∞ norm `sup_ω σ_max(G(jω))` and its peak frequency, by the level-set method of
    /// Boyd & Balakrishnan (1990) in the two-step form of Bruinsma & Steinbuch ("A fast
    /// algorithm to compute the H∞-norm of a transfer function matrix", Systems & Control
    /// Letters 14, 1990): for a level γ the Hamiltonian
    /// `[[A − BR⁻¹DᵀC, −γBR⁻¹Bᵀ], [γCᵀS⁻¹C, −Aᵀ + CᵀDR⁻¹Bᵀ]]` (R = DᵀD − γ²I,
    /// S = DDᵀ − γ²I) has imaginary eigenvalues jω exactly where a singular value of G(jω)
    /// equals γ; the lower bound is raised to the largest σ_max between consecutive crossings
    /// until no crossing is left, and the peak is then polished by a golden-section search.
    /// The initial lower bound is the largest σ_max at dc, ∞, the least damped pole and a
    /// coarse sweep (20 points per decade around the poles). A discrete model is mapped by
    /// the bilinear transform z = (1 + s)/(1 − s), which keeps the norm. The relative
    /// accuracy is about 1e-12 for well-separated peaks; levels are never tested closer than
    /// 1e-6 (relative) to σ_max(D), where R is nearly singular and the Hamiltonian loses its
    /// imaginary eigenvalues, so a finite-frequency peak within 1e-6 of σ_max(D) that the
    /// sweep does not see is reported as σ_max(D) at ω = ∞.
    ///
    /// # Errors
    /// [`Error::NotStable`] for an unstable model (or poles on the boundary);
    /// [`Error::NotConverged`] if the level-set iteration does not settle in 100 steps;
    /// [`Error::TooLarge`] above [`MAX_ORDER`](crate::matrix_equations::MAX_ORDER) states.
    ///
    /// # Examples
    /// ```
    /// use kendali::StateSpace;
    /// use nalgebra::dmatrix;
    /// // ω² / (s² + 2ζωs + ω²), ζ = 0.1: peak 1/(2ζ√(1 − ζ²)) at ω√(1 − 2ζ²)
    /// let (w, z) = (3.0, 0.1);
    /// let ss = StateSpace::new(dmatrix![0.0, 1.0; -w * w, -2.0 * z * w], dmatrix![0.0; w * w],
    ///                          dmatrix![1.0, 0.0], dmatrix![0.0])?;
    /// let h = ss.hinf_norm()?;
    /// assert!((h.norm - 1.0 / (2.0 * z * (1.0 - z * z).sqrt())).abs() < 1e-12);
    /// assert!((h.peak_frequency - w * (1.0 - 2.0 * z * z).sqrt()).abs() < 1e-6);
    /// # Ok::<(), kendali::Error>(())
    /// ```
    pub fn hinf_norm(&self) -> Result<HinfNorm> {
        self.check_dense_order()?;
        if self.states() == 0 {
            return Ok(HinfNorm {
                norm: max_singular_value(&self.d.map(|v| Complex64::new(v, 0.0))),
                peak_frequency: 0.0,
            });
        }
        if !self.is_stable()? {
            return Err(Error::NotStable {
                operation: "H∞ norm",
            });
        }
        match self.ts {
            None => hinf_continuous(self),
            Some(ts) => {
                let c = bilinear_to_continuous(self)?;
                let h = hinf_continuous(&c)?;
                // ω_c = tan(θ/2) ↔ θ = 2·atan(ω_c), ω_d = θ/Ts
                let theta = if h.peak_frequency.is_infinite() {
                    core::f64::consts::PI
                } else {
                    2.0 * h.peak_frequency.atan()
                };
                Ok(HinfNorm {
                    norm: h.norm,
                    peak_frequency: theta / ts,
                })
            }
        }
    }
}

/// Singular values, largest first.
fn singular_values(g: &DMatrix<Complex64>) -> Vec<f64> {
    if g.is_empty() {
        return Vec::new();
    }
    if g.iter().any(|z| !(z.re.is_finite() && z.im.is_finite())) {
        // nalgebra's SVD panics or loops on non-finite input; an overflowing response is
        // an unbounded gain
        return vec![f64::INFINITY];
    }
    let mut sv: Vec<f64> = g.clone().singular_values().iter().copied().collect();
    sv.sort_by(|a, b| b.total_cmp(a));
    sv
}

fn max_singular_value(g: &DMatrix<Complex64>) -> f64 {
    singular_values(g).first().copied().unwrap_or(0.0)
}

/// σ_max(G(jω)), or −∞ where it cannot be evaluated.
fn sigma_max_at(sys: &StateSpace, omega: f64) -> f64 {
    sys.freq_response(omega)
        .map(|g| max_singular_value(&g))
        .unwrap_or(f64::NEG_INFINITY)
}

/// The continuous model with the same H∞ norm: `G_c(s) = G_d((1 + s)/(1 − s))`.
fn bilinear_to_continuous(sys: &StateSpace) -> Result<StateSpace> {
    let n = sys.states();
    let (a, b, c, d) = (sys.a(), sys.b(), sys.c(), sys.d());
    let ap = a + DMatrix::identity(n, n);
    let lu = ap.lu();
    let inv = lu.try_inverse().ok_or(Error::Singular {
        what: "A + I (a discrete pole at z = −1)",
    })?;
    let r2 = core::f64::consts::SQRT_2;
    let ac = &inv * (a - DMatrix::identity(n, n));
    let bc = &inv * b * r2;
    let cc = c * &inv * r2;
    let dc = d - c * &inv * b;
    StateSpace::new(ac, bc, cc, dc)
}

fn hinf_continuous(sys: &StateSpace) -> Result<HinfNorm> {
    let (a, b, c, d) = (sys.a(), sys.b(), sys.c(), sys.d());
    let n = a.nrows();
    let (p, m) = d.shape();
    let dc = d.map(|v| Complex64::new(v, 0.0));
    let sigma_d = max_singular_value(&dc);
    // Initial lower bound: dc, infinity, and the frequency of the least damped pole.
    let mut best = (sigma_max_at(sys, 0.0), 0.0f64);
    if sigma_d > best.0 {
        best = (sigma_d, f64::INFINITY);
    }
    let poles = sys.poles()?;
    let mut candidate = None;
    let mut worst_damping = f64::INFINITY;
    for pl in &poles {
        let w = pl.norm();
        if w == 0.0 {
            continue;
        }
        let damping = -pl.re / w;
        if pl.im != 0.0 && damping < worst_damping {
            worst_damping = damping;
            candidate = Some(pl.im.abs().max(w * 1e-3));
        }
    }
    let candidate =
        candidate.unwrap_or_else(|| poles.iter().map(|z| z.norm()).fold(f64::INFINITY, f64::min));
    if candidate.is_finite() {
        let v = sigma_max_at(sys, candidate);
        if v > best.0 {
            best = (v, candidate);
        }
    }
    // A coarse sweep over the poles' frequency range (and every pole's |p| and |Im p|): a lower
    // bound stuck at σ_max(D) would put the first level at γ ≈ σ_max(D), where R = DᵀD − γ²I
    // is nearly singular, the Hamiltonian's entries are ~1/(γ² − σ_max(D)²) and its
    // imaginary eigenvalues drift off the axis beyond detection — a peak at finite frequency
    // would be missed entirely (S + c of a stable loop: 0.7 reported for 0.82).
    for w in initial_sweep(&poles) {
        let v = sigma_max_at(sys, w);
        if v > best.0 {
            best = (v, w);
        }
    }
    if best.0.is_nan() || best.0 <= 0.0 {
        return Ok(HinfNorm {
            norm: 0.0,
            peak_frequency: 0.0,
        });
    }
    let tol = 1e-12;
    let mut converged = false;
    for _ in 0..100 {
        // Never test a level closer than 1e-6 (relative) to σ_max(D), for the reason above.
        let gamma = ((1.0 + 2.0 * tol) * best.0).max((1.0 + D_LEVEL_GAP) * sigma_d);
        let crossings = imaginary_crossings(a, b, c, d, gamma, n, p, m)?;
        if crossings.is_empty() {
            converged = true;
            break;
        }
        let mut improved = best;
        // ω = 0 bounds the first interval: a crossing next to 0 comes out of the eigenvalue
        // solver as a real pair as often as an imaginary one.
        let mut bounds = Vec::with_capacity(crossings.len() + 1);
        if crossings[0] > 0.0 {
            bounds.push(0.0);
        }
        bounds.extend_from_slice(&crossings);
        let mut points: Vec<f64> = bounds.windows(2).map(|w| 0.5 * (w[0] + w[1])).collect();
        // beyond the last crossing (σ_max(D) bounds it from below there)
        points.push(2.0 * bounds[bounds.len() - 1]);
        for w in points {
            let v = sigma_max_at(sys, w);
            if v > improved.0 {
                improved = (v, w);
            }
        }
        if improved.0 <= best.0 * (1.0 + tol) {
            // crossings that rounding creates at the level of the peak: done
            converged = true;
            break;
        }
        best = improved;
    }
    if !converged {
        return Err(Error::NotConverged {
            what: "H∞ norm (level-set iteration)",
            iterations: 100,
        });
    }
    // Polish the peak: golden-section search on σ_max in log ω around the best frequency.
    if best.1 > 0.0 && best.1.is_finite() {
        let f = |lw: f64| sigma_max_at(sys, lw.exp());
        let (mut lo, mut hi) = (best.1.ln() - 0.05, best.1.ln() + 0.05);
        let g = 0.5 * (5f64.sqrt() - 1.0);
        let mut x1 = hi - g * (hi - lo);
        let mut x2 = lo + g * (hi - lo);
        let (mut f1, mut f2) = (f(x1), f(x2));
        for _ in 0..80 {
            if f1 > f2 {
                hi = x2;
                x2 = x1;
                f2 = f1;
                x1 = hi - g * (hi - lo);
                f1 = f(x1);
            } else {
                lo = x1;
                x1 = x2;
                f1 = f2;
                x2 = lo + g * (hi - lo);
                f2 = f(x2);
            }
        }
        let (fx, x) = if f1 > f2 { (f1, x1) } else { (f2, x2) };
        if fx > best.0 {
            best = (fx, x.exp());
        }
    }
    Ok(HinfNorm {
        norm: best.0,
        peak_frequency: best.1,
    })
}

/// The closest (relative) the level-set test comes to σ_max(D).
const D_LEVEL_GAP: f64 = 1e-6;

/// Frequencies for the initial lower bound: every pole's |p| and |Im p|, and 20 points per
/// decade from a decade below the slowest pole to a decade above the fastest (at most 400).
fn initial_sweep(poles: &[Complex64]) -> Vec<f64> {
    let mut w: Vec<f64> = poles
        .iter()
        .flat_map(|p| [p.norm(), p.im.abs()])
        .filter(|&x| x > 0.0 && x.is_finite())
        .collect();
    let (lo, hi) = w
        .iter()
        .fold((f64::INFINITY, 0.0f64), |(a, b), &x| (a.min(x), b.max(x)));
    if lo.is_finite() && hi > 0.0 {
        let (l0, l1) = ((lo / 10.0).log10(), (hi * 10.0).log10());
        let count = ((20.0 * (l1 - l0)).ceil() as usize).clamp(2, 400);
        w.extend((0..count).map(|i| 10f64.powf(l0 + (l1 - l0) * i as f64 / (count - 1) as f64)));
    }
    w
}

/// The positive frequencies ω where the level-γ Hamiltonian has eigenvalues jω, sorted.
#[allow(clippy::too_many_arguments)]
fn imaginary_crossings(
    a: &DMatrix<f64>,
    b: &DMatrix<f64>,
    c: &DMatrix<f64>,
    d: &DMatrix<f64>,
    gamma: f64,
    n: usize,
    p: usize,
    m: usize,
) -> Result<Vec<f64>> {
    let g2 = gamma * gamma;
    let r = d.transpose() * d - DMatrix::identity(m, m) * g2;
    let s = d * d.transpose() - DMatrix::identity(p, p) * g2;
    let rl = r.lu();
    let sl = s.lu();
    let (Some(rinv_dtc), Some(rinv_bt)) =
        (rl.solve(&(d.transpose() * c)), rl.solve(&b.transpose()))
    else {
        return Err(Error::Singular {
            what: "DᵀD − γ²I in the H∞ level-set test",
        });
    };
    let Some(sinv_c) = sl.solve(c) else {
        return Err(Error::Singular {
            what: "DDᵀ − γ²I in the H∞ level-set test",
        });
    };
    let mut h = DMatrix::zeros(2 * n, 2 * n);
    h.view_mut((0, 0), (n, n)).copy_from(&(a - b * &rinv_dtc));
    h.view_mut((0, n), (n, n))
        .copy_from(&(-(b * &rinv_bt) * gamma));
    h.view_mut((n, 0), (n, n))
        .copy_from(&(c.transpose() * &sinv_c * gamma));
    h.view_mut((n, n), (n, n))
        .copy_from(&(-a.transpose() + c.transpose() * d * &rinv_bt));
    let schur = ComplexSchur::of_real(&h)?;
    let scale = h.norm();
    // Generous on purpose: a spurious crossing only adds a test point (the midpoints of its
    // intervals cannot beat the bound), a missed one loses a peak. Crossings of a flat peak are
    // ill-conditioned: 4e-10 off the axis at |λ| = 0.2 with ‖H‖ ~ 100 has been seen.
    let mut w: Vec<f64> = schur
        .eigenvalues()
        .into_iter()
        .filter(|l| l.re.abs() <= 1e-6 * (l.norm() + 1e-6 * scale) && l.im >= 0.0)
        .map(|l| l.im)
        .collect();
    w.sort_by(f64::total_cmp);
    w.dedup_by(|x, y| (*x - *y).abs() <= 1e-12 * (1.0 + x.abs()));
    Ok(w)
}
