//! Continuous ↔ discrete conversion: [`StateSpace::c2d`], [`StateSpace::d2c`],
//! [`TransferFunction::c2d`] and [`TransferFunction::d2c`] (MATLAB `c2d`/`d2c`, scipy
//! `cont2discrete`, python-control `sample_system`).
//!
//! Every state-space formula below is scipy 1.17's `cont2discrete` realisation, so the
//! matrices (not only the transfer functions) agree with scipy; `tests/discretize.rs` checks
//! them against `tests/fixtures/discretize.json` (made by `tools/gen_discretize_fixtures.py`).

use nalgebra::DMatrix;
use num_complex::Complex64;

use super::StateSpace;
use crate::{Error, Polynomial, Result, TransferFunction};

/// How to convert between continuous and discrete time (MATLAB `c2d`/`d2c` methods, scipy
/// `cont2discrete` methods, python-control `sample_system` methods).
///
/// Ts is the sample time, n the number of states, m the number of inputs. The bilinear family
/// ([`Tustin`](Self::Tustin), [`TustinPrewarp`](Self::TustinPrewarp),
/// [`ForwardEuler`](Self::ForwardEuler), [`BackwardEuler`](Self::BackwardEuler),
/// [`Bilinear`](Self::Bilinear)) is scipy's generalised bilinear transform (`gbt`) with weight
/// α: s ≈ (z − 1)/(Ts·(α·z + 1 − α)), realised as
/// Ad = (I − α·Ts·A)⁻¹(I + (1 − α)·Ts·A), Bd = (I − α·Ts·A)⁻¹·B·Ts,
/// Cd = C·(I − α·Ts·A)⁻¹, Dd = D + α·C·Bd (Zhang, Chen & Chen, *Int. J. Control* 82(4), 2009).
///
/// ```
/// use kendali::{Discretization, TransferFunction};
/// let g = TransferFunction::new(&[1.0], &[1.0, 1.0])?; // 1/(s + 1)
/// let gd = g.c2d(0.1, Discretization::BackwardEuler)?; // s ≈ (z − 1)/(Ts·z)
/// // 0.1·z/(1.1·z − 1): monic denominator z − 1/1.1
/// assert!((gd.den().coeffs()[1] + 1.0 / 1.1).abs() < 1e-15);
/// assert_eq!(Discretization::default(), Discretization::Zoh);
/// # Ok::<(), kendali::Error>(())
/// ```
#[derive(Clone, Copy, Debug, Default, PartialEq)]
#[cfg_attr(feature = "serde", derive(serde::Serialize, serde::Deserialize))]
#[non_exhaustive]
pub enum Discretization {
    /// Zero-order hold: exact for piecewise-constant inputs. Ad = e^{A·Ts},
    /// Bd = ∫₀^Ts e^{A·τ} dτ·B, from one matrix exponential of [[A, B], [0, 0]]·Ts (Van Loan);
    /// Cd = C, Dd = D. Poles map as z = e^{p·Ts}. MATLAB/scipy/python-control `zoh`.
    ///
    /// Its inverse ([`StateSpace::d2c`]) is the principal matrix logarithm of
    /// [[Ad, Bd], [0, I]], which exists only when Ad has no eigenvalue at 0 or on the negative
    /// real axis (as MATLAB's `d2c`).
    #[default]
    Zoh,
    /// Bilinear (Tustin) transform s = (2/Ts)·(z − 1)/(z + 1): the generalised bilinear
    /// transform with α = 1/2, as scipy's `cont2discrete` `bilinear`:
    /// Ad = (I − A·Ts/2)⁻¹(I + A·Ts/2), Bd = (I − A·Ts/2)⁻¹·B·Ts,
    /// Cd = C·(I − A·Ts/2)⁻¹, Dd = D + C·(I − A·Ts/2)⁻¹·B·Ts/2. Poles map as
    /// z = (1 + p·Ts/2)/(1 − p·Ts/2). Stability is preserved.
    Tustin,
    /// Tustin with frequency prewarping at ω rad/s: the response at ω is matched exactly
    /// (Ts is replaced by 2·tan(ω·Ts/2)/ω in the [`Tustin`](Self::Tustin) formulas, as
    /// python-control's `prewarp_frequency` and MATLAB's `c2dOptions('PrewarpFrequency', ω)`).
    /// ω must lie in (0, π/Ts).
    TustinPrewarp(f64),
    /// First-order (triangle, non-causal linear interpolation) hold: exact for piecewise-linear
    /// inputs (Franklin, Powell & Workman, *Digital Control of Dynamic Systems*, 3rd ed.,
    /// §6.3.2; MATLAB and scipy `foh`). With E = exp([[A·Ts, B·Ts, 0], [0, 0, I], [0, 0, 0]])
    /// and its blocks Φ = E₁₁, Γ₁ = E₁₂, Γ₂ = E₁₃ (scipy's realisation):
    /// Ad = Φ, Bd = Γ₁ − Γ₂ + Φ·Γ₂, Cd = C, Dd = D + C·Γ₂.
    Foh,
    /// Impulse invariance, scaled by Ts as scipy's `cont2discrete` `impulse`: the discrete
    /// impulse response is Ts times the samples of the continuous one,
    /// hd\[k\] = Ts·h(k·Ts) for k ≥ 0 (including hd\[0\] = Ts·C·B, with no half-sample correction
    /// at the jump at t = 0). Ad = e^{A·Ts}, Bd = Ad·B·Ts, Cd = C, Dd = C·B·Ts. The Ts
    /// factor makes the gain comparable with the continuous model (Σ hd ≈ ∫ h for small Ts).
    /// Only for strictly proper models (D = 0 exactly); no inverse.
    Impulse,
    /// Forward Euler (forward difference) s ≈ (z − 1)/Ts, scipy `euler`: the generalised
    /// bilinear transform with α = 0, Ad = I + A·Ts, Bd = B·Ts, Cd = C, Dd = D. Stable
    /// continuous poles may map outside the unit circle (|1 + p·Ts| > 1).
    ForwardEuler,
    /// Backward Euler (backward difference) s ≈ (z − 1)/(Ts·z), scipy `backward_diff`: the
    /// generalised bilinear transform with α = 1, Ad = (I − A·Ts)⁻¹, Bd = (I − A·Ts)⁻¹·B·Ts,
    /// Cd = C·(I − A·Ts)⁻¹, Dd = D + C·Bd. Needs I − A·Ts invertible (no pole at s = 1/Ts).
    BackwardEuler,
    /// The generalised bilinear transform with weight α ∈ [0, 1] (scipy `gbt`, formulas in the
    /// [type documentation](Self)): 0 is [`ForwardEuler`](Self::ForwardEuler), 1/2
    /// [`Tustin`](Self::Tustin), 1 [`BackwardEuler`](Self::BackwardEuler).
    Bilinear(f64),
    /// Matched pole-zero mapping, as python-control 0.10.2's `sample_system(…, 'matched')`
    /// (Franklin, Powell & Workman §6.2): every pole p and every *finite* zero q maps by
    /// z = e^{p·Ts}, z = e^{q·Ts}, and the gain matches the dc gain, Gd(1) = G(0). Like
    /// python-control (and unlike MATLAB's `matched`, which puts zeros at infinity at
    /// z = −1), zeros at infinity are not mapped, so the relative degree is kept.
    ///
    /// Extension: python-control returns NaN coefficients for a pole or zero at s = 0 (its
    /// gain is ∞/∞ or 0/0). Here the k = (#poles − #zeros at s = 0) integrators map to
    /// (z − 1) factors and the low-frequency asymptotes are matched instead:
    /// lim_{z→1} ((z − 1)/Ts)ᵏ·Gd(z) = lim_{s→0} sᵏ·G(s), which is the dc gain match when k = 0.
    ///
    /// SISO only (transfer functions and single-input single-output state space, which is
    /// converted to its transfer function and back to controllable canonical form); no inverse.
    Matched,
}

/// (α, effective sample time) of the bilinear family, validated; `None` for other methods.
fn bilinear_parameters(method: Discretization, ts: f64) -> Result<Option<(f64, f64)>> {
    Ok(match method {
        Discretization::Tustin => Some((0.5, ts)),
        Discretization::TustinPrewarp(w) => {
            if !(w.is_finite() && w > 0.0 && w * ts < core::f64::consts::PI) {
                return Err(Error::InvalidParameter {
                    name: "prewarp frequency",
                    value: w,
                    reason: "must be finite, > 0 and below the Nyquist frequency pi/Ts",
                });
            }
            Some((0.5, 2.0 * (w * ts / 2.0).tan() / w))
        }
        Discretization::ForwardEuler => Some((0.0, ts)),
        Discretization::BackwardEuler => Some((1.0, ts)),
        Discretization::Bilinear(alpha) => {
            if !(alpha.is_finite() && (0.0..=1.0).contains(&alpha)) {
                return Err(Error::InvalidParameter {
                    name: "alpha",
                    value: alpha,
                    reason: "must be in [0, 1] (0 forward Euler, 1/2 Tustin, 1 backward Euler)",
                });
            }
            Some((alpha, ts))
        }
        _ => None,
    })
}

/// LU factors of `m`, or [`Error::Singular`] when a pivot is below n·ε·max|mᵢⱼ|.
fn checked_lu(
    m: DMatrix<f64>,
    what: &'static str,
) -> Result<nalgebra::LU<f64, nalgebra::Dyn, nalgebra::Dyn>> {
    let n = m.nrows();
    let tol = n as f64 * f64::EPSILON * m.amax();
    let lu = m.lu();
    let u = lu.u();
    if (0..n).any(|i| u[(i, i)].is_nan() || u[(i, i)].abs() <= tol) {
        return Err(Error::Singular { what });
    }
    Ok(lu)
}

/// `lu⁻¹·rhs`, or [`Error::Singular`].
fn lu_solve(
    lu: &nalgebra::LU<f64, nalgebra::Dyn, nalgebra::Dyn>,
    rhs: &DMatrix<f64>,
    what: &'static str,
) -> Result<DMatrix<f64>> {
    lu.solve(rhs).ok_or(Error::Singular { what })
}

/// The first non-finite entry of the four matrices, as an error.
fn check_finite_result(
    what: &'static str,
    a: &DMatrix<f64>,
    b: &DMatrix<f64>,
    c: &DMatrix<f64>,
    d: &DMatrix<f64>,
) -> Result<()> {
    let all = a.iter().chain(b.iter()).chain(c.iter()).chain(d.iter());
    match all.into_iter().position(|v| !v.is_finite()) {
        Some(index) => Err(Error::NonFinite { what, index }),
        None => Ok(()),
    }
}

type Matrices = (DMatrix<f64>, DMatrix<f64>, DMatrix<f64>, DMatrix<f64>);

/// The generalised bilinear transform with weight `alpha` and sample time `t` (scipy `gbt`).
fn gbt(ss: &StateSpace, t: f64, alpha: f64) -> Result<Matrices> {
    let n = ss.states();
    let ident = DMatrix::<f64>::identity(n, n);
    let what = if alpha == 0.5 {
        "I - A·Ts/2 (a pole at s = 2/Ts)"
    } else if alpha == 1.0 {
        "I - A·Ts (a pole at s = 1/Ts)"
    } else {
        "I - alpha·A·Ts (a pole at s = 1/(alpha·Ts))"
    };
    let ima = &ident - &ss.a * (alpha * t);
    let lu = checked_lu(ima.clone(), what)?;
    let ad = lu_solve(&lu, &(&ident + &ss.a * ((1.0 - alpha) * t)), what)?;
    let bd = lu_solve(&lu, &(&ss.b * t), what)?;
    // Cd = C (I - alpha A t)^-1  ->  solve (I - alpha A t)^T Cd^T = C^T
    let lut = checked_lu(ima.transpose(), what)?;
    let cd = lu_solve(&lut, &ss.c.transpose(), what)?.transpose();
    let dd = &ss.d + &ss.c * &bd * alpha;
    Ok((ad, bd, cd, dd))
}

/// The inverse of [`gbt`]: with W = α·Ad + (1 − α)·I, A = W⁻¹(Ad − I)/t, B = W⁻¹·Bd/t,
/// C = Cd·W⁻¹, D = Dd − α·C·Bd.
fn gbt_inverse(ss: &StateSpace, t: f64, alpha: f64) -> Result<Matrices> {
    let n = ss.states();
    let ident = DMatrix::<f64>::identity(n, n);
    let what = if alpha == 0.5 {
        "Ad + I (an eigenvalue of Ad at z = -1)"
    } else {
        "alpha·Ad + (1 - alpha)·I (an eigenvalue of Ad at z = -(1 - alpha)/alpha)"
    };
    let w = &ss.a * alpha + &ident * (1.0 - alpha);
    let lu = checked_lu(w.clone(), what)?;
    let a = lu_solve(&lu, &((&ss.a - &ident) / t), what)?;
    let b = lu_solve(&lu, &(&ss.b / t), what)?;
    let lut = checked_lu(w.transpose(), what)?;
    let c = lu_solve(&lut, &ss.c.transpose(), what)?.transpose();
    let d = &ss.d - &c * &ss.b * alpha;
    Ok((a, b, c, d))
}

impl StateSpace {
    /// The discrete-time model with sample time `ts` seconds; see [`Discretization`] for each
    /// method's formulas and sources.
    ///
    /// # Errors
    /// [`Error::WrongTimeDomain`] for a model that is already discrete;
    /// [`Error::InvalidParameter`] for a sample time (or prewarp frequency) that is not finite
    /// and positive, a prewarp frequency at or above the Nyquist frequency π/Ts, or a
    /// [`Bilinear`](Discretization::Bilinear) weight outside [0, 1];
    /// [`Error::Singular`] when I − α·A·Ts is singular to working precision (the bilinear
    /// family: Tustin with a pole at s = 2/Ts, backward Euler with a pole at s = 1/Ts);
    /// [`Error::MethodNotApplicable`] for [`Impulse`](Discretization::Impulse) with D ≠ 0
    /// and for [`Matched`](Discretization::Matched) on a MIMO model (SISO `Matched` has the
    /// errors of [`TransferFunction::c2d`]);
    /// [`Error::InvalidParameter`] or [`Error::NonFinite`] when the matrix exponential or the
    /// result overflows.
    ///
    /// # Examples
    /// ```
    /// use kendali::{Discretization, StateSpace};
    /// use nalgebra::dmatrix;
    /// let ss = StateSpace::new(dmatrix![-1.0], dmatrix![1.0], dmatrix![1.0], dmatrix![0.0])?;
    /// let d = ss.c2d(0.1, Discretization::Zoh)?;
    /// assert!((d.a()[(0, 0)] - (-0.1f64).exp()).abs() < 1e-15);
    /// assert!((d.b()[(0, 0)] - (1.0 - (-0.1f64).exp())).abs() < 1e-15);
    /// let e = ss.c2d(0.1, Discretization::ForwardEuler)?;
    /// assert!((e.a()[(0, 0)] - 0.9).abs() < 1e-15);
    /// # Ok::<(), kendali::Error>(())
    /// ```
    pub fn c2d(&self, ts: f64, method: Discretization) -> Result<StateSpace> {
        if self.is_discrete() {
            return Err(Error::WrongTimeDomain {
                operation: "c2d",
                needed: "continuous",
            });
        }
        crate::transfer_function::check_sample_time(Some(ts))?;
        let bilinear = bilinear_parameters(method, ts)?;
        match method {
            Discretization::Impulse if self.d.iter().any(|&v| v != 0.0) => {
                return Err(Error::MethodNotApplicable {
                    method: "impulse-invariant discretisation",
                    reason: "it needs a strictly proper model (D = 0), as scipy's cont2discrete; discretise the strictly proper part and add D separately",
                });
            }
            Discretization::Matched => {
                if self.inputs() != 1 || self.outputs() != 1 {
                    return Err(Error::MethodNotApplicable {
                        method: "matched pole-zero discretisation",
                        reason: "it is defined for SISO models only (as python-control); discretise each channel's transfer function, or use Zoh",
                    });
                }
                return self
                    .to_transfer_function(0, 0)?
                    .c2d(ts, method)?
                    .to_state_space();
            }
            _ => {}
        }
        let n = self.states();
        if n == 0 {
            // A static gain is the same in both domains (D = 0 for the impulse method).
            return Ok(StateSpace::from_parts(
                self.a.clone(),
                self.b.clone(),
                self.c.clone(),
                self.d.clone(),
                Some(ts),
            ));
        }
        let (ad, bd, cd, dd) = if let Some((alpha, t)) = bilinear {
            gbt(self, t, alpha)?
        } else {
            match method {
                Discretization::Foh => {
                    let (ad, b0, g2) = zoh_foh(&self.a, &self.b, ts)?;
                    let bd = b0 + &ad * &g2;
                    let dd = &self.d + &self.c * &g2;
                    (ad, bd, self.c.clone(), dd)
                }
                Discretization::Impulse => {
                    let ad = crate::linalg::expm(&(&self.a * ts))?;
                    let bd = &ad * &self.b * ts;
                    let dd = &self.c * &self.b * ts;
                    (ad, bd, self.c.clone(), dd)
                }
                // Zoh, and any future method without its own arm.
                _ => {
                    let (ad, bd) = zoh_matrices(&self.a, &self.b, ts)?;
                    (ad, bd, self.c.clone(), self.d.clone())
                }
            }
        };
        check_finite_result("discretised model (overflow)", &ad, &bd, &cd, &dd)?;
        Ok(StateSpace::from_parts(ad, bd, cd, dd, Some(ts)))
    }

    /// The continuous-time model whose discretisation with `method` at this model's sample
    /// time is this model (MATLAB `d2c`): the inverse of [`StateSpace::c2d`].
    ///
    /// * [`Zoh`](Discretization::Zoh): the principal matrix logarithm
    ///   L = log([[Ad, Bd], [0, I]]) (inverse scaling and squaring on the complex Schur form,
    ///   Higham 2008 §11.5), A = L₁₁/Ts, B = L₁₂/Ts, C = Cd, D = Dd.
    /// * The bilinear family ([`Tustin`](Discretization::Tustin),
    ///   [`TustinPrewarp`](Discretization::TustinPrewarp),
    ///   [`ForwardEuler`](Discretization::ForwardEuler),
    ///   [`BackwardEuler`](Discretization::BackwardEuler),
    ///   [`Bilinear`](Discretization::Bilinear)): the exact inverse of the realisation in
    ///   [`Discretization`], with W = α·Ad + (1 − α)·I and T the (prewarped) sample time:
    ///   A = W⁻¹(Ad − I)/T, B = W⁻¹·Bd/T, C = Cd·W⁻¹, D = Dd − α·C·Bd.
    ///
    /// `c2d` then `d2c` (or the reverse) returns the original matrices to rounding. For
    /// `Zoh`, continuous poles with |Im p| > π/Ts alias: the principal logarithm returns the
    /// pole with |Im p| < π/Ts that gives the same Ad (as MATLAB).
    ///
    /// # Errors
    /// [`Error::WrongTimeDomain`] for a continuous model; [`Error::InvalidParameter`] for a bad
    /// prewarp frequency or α; [`Error::MethodNotApplicable`] for
    /// [`Foh`](Discretization::Foh), [`Impulse`](Discretization::Impulse) and
    /// [`Matched`](Discretization::Matched) (no inverse here), and for
    /// [`Zoh`](Discretization::Zoh) when Ad has an eigenvalue at 0 or on the negative real
    /// axis (no real continuous model gives it, as MATLAB's `d2c`); [`Error::Singular`] when W
    /// is singular (Tustin: an eigenvalue of Ad at z = −1); [`Error::NotConverged`] or
    /// [`Error::NonFinite`] if the logarithm fails or overflows.
    ///
    /// # Examples
    /// ```
    /// use kendali::{Discretization, StateSpace};
    /// use nalgebra::dmatrix;
    /// let ss = StateSpace::new(dmatrix![0.0, 1.0; -4.0, -0.4], dmatrix![0.0; 1.0],
    ///                          dmatrix![1.0, 0.0], dmatrix![0.0])?;
    /// for method in [Discretization::Zoh, Discretization::Tustin] {
    ///     let back = ss.c2d(0.1, method)?.d2c(method)?;
    ///     assert!((back.a() - ss.a()).amax() < 1e-12);
    ///     assert!((back.b() - ss.b()).amax() < 1e-12);
    ///     assert_eq!(back.sample_time(), None);
    /// }
    /// # Ok::<(), kendali::Error>(())
    /// ```
    pub fn d2c(&self, method: Discretization) -> Result<StateSpace> {
        let Some(ts) = self.ts else {
            return Err(Error::WrongTimeDomain {
                operation: "d2c",
                needed: "discrete",
            });
        };
        let bilinear = bilinear_parameters(method, ts)?;
        if bilinear.is_none() && method != Discretization::Zoh {
            return Err(Error::MethodNotApplicable {
                method: "d2c",
                reason: "only Zoh and the bilinear family (Tustin, TustinPrewarp, ForwardEuler, BackwardEuler, Bilinear) are inverted; Foh, Impulse and Matched have no inverse here",
            });
        }
        let n = self.states();
        if n == 0 {
            return Ok(StateSpace::from_parts(
                self.a.clone(),
                self.b.clone(),
                self.c.clone(),
                self.d.clone(),
                None,
            ));
        }
        let (a, b, c, d) = if let Some((alpha, t)) = bilinear {
            gbt_inverse(self, t, alpha)?
        } else {
            let m = self.inputs();
            let mut aug = DMatrix::<f64>::zeros(n + m, n + m);
            aug.view_mut((0, 0), (n, n)).copy_from(&self.a);
            // log of diag(I, σI)⁻¹·M·diag(I, σI) = [[L₁₁, L₁₂/σ], [0, 0]]: scaling Bd by a
            // power of two σ⁻¹ (exact) keeps the augmented matrix close to normal, so fewer
            // square roots are needed when Bd is large.
            let bmax = self.b.amax();
            let sigma = if bmax > 1.0 {
                2f64.powi(bmax.log2().floor() as i32)
            } else {
                1.0
            };
            aug.view_mut((0, n), (n, m)).copy_from(&(&self.b / sigma));
            aug.view_mut((n, n), (m, m))
                .copy_from(&DMatrix::identity(m, m));
            let log = crate::linalg::logm::logm(&aug).map_err(|e| match e {
                crate::linalg::logm::LogmError::NegativeRealEigenvalue => {
                    Error::MethodNotApplicable {
                        method: "zero-order-hold d2c",
                        reason: "Ad has an eigenvalue at 0 or on the negative real axis, so no real continuous model gives it under a zero-order hold (as MATLAB's d2c); use Tustin, or reduce the model",
                    }
                }
                crate::linalg::logm::LogmError::Other(e) => e,
            })?;
            let a = log.view((0, 0), (n, n)) / ts;
            let b = log.view((0, n), (n, m)) * (sigma / ts);
            (a, b, self.c.clone(), self.d.clone())
        };
        check_finite_result("continuous model (overflow)", &a, &b, &c, &d)?;
        Ok(StateSpace::from_parts(a, b, c, d, None))
    }
}

impl TransferFunction {
    /// The discrete-time transfer function with sample time `ts`; see [`Discretization`].
    ///
    /// [`Matched`](Discretization::Matched) maps poles and zeros directly (python-control's
    /// `sample_system`); every other method goes through the controllable canonical
    /// realisation and [`StateSpace::c2d`] (as python-control and scipy do).
    ///
    /// # Errors
    /// [`Error::Improper`] for an improper transfer function, and those of [`StateSpace::c2d`]
    /// ([`Error::MethodNotApplicable`] for [`Impulse`](Discretization::Impulse) on a biproper
    /// transfer function); for `Matched`, [`Error::NotConverged`] from root finding and
    /// [`Error::NonFinite`] when a pole or zero maps to z = 1 without lying at s = 0.
    ///
    /// ```
    /// use kendali::{Discretization, TransferFunction};
    /// let g = TransferFunction::new(&[1.0], &[1.0, 1.0])?;
    /// let gd = g.c2d(0.1, Discretization::Zoh)?;
    /// let p = (-0.1f64).exp();
    /// assert!((gd.den().coeffs()[1] + p).abs() < 1e-15);
    /// assert!((gd.num().coeffs()[0] - (1.0 - p)).abs() < 1e-15);
    /// // Matched: the same pole, no zero, the same dc gain.
    /// let gm = g.c2d(0.1, Discretization::Matched)?;
    /// assert!((gm.den().coeffs()[1] + p).abs() < 1e-15 && (gm.dc_gain() - 1.0).abs() < 1e-14);
    /// # Ok::<(), kendali::Error>(())
    /// ```
    pub fn c2d(&self, ts: f64, method: Discretization) -> Result<TransferFunction> {
        if self.is_discrete() {
            return Err(Error::WrongTimeDomain {
                operation: "c2d",
                needed: "continuous",
            });
        }
        if method == Discretization::Matched {
            crate::transfer_function::check_sample_time(Some(ts))?;
            return matched(self, ts);
        }
        self.to_state_space()?
            .c2d(ts, method)?
            .to_transfer_function(0, 0)
    }

    /// The continuous-time transfer function whose discretisation with `method` at this
    /// transfer function's sample time is this one (MATLAB `d2c`), through the controllable
    /// canonical realisation and [`StateSpace::d2c`].
    ///
    /// # Errors
    /// [`Error::Improper`] for an improper transfer function, and those of [`StateSpace::d2c`]
    /// (for [`Zoh`](Discretization::Zoh): [`Error::MethodNotApplicable`] for a pole at z = 0,
    /// e.g. a pure delay, or on the negative real axis).
    ///
    /// ```
    /// use kendali::{Discretization, TransferFunction};
    /// let gd = TransferFunction::new_discrete(&[0.1], &[1.0, -0.9], 0.1)?;
    /// let g = gd.d2c(Discretization::Zoh)?;
    /// let p = 0.9f64.ln() / 0.1; // the pole at z = 0.9 comes from s = ln(0.9)/Ts
    /// assert!((g.den().coeffs()[1] + p).abs() < 1e-13);
    /// assert!((g.dc_gain() - gd.dc_gain()).abs() < 1e-13);
    /// # Ok::<(), kendali::Error>(())
    /// ```
    pub fn d2c(&self, method: Discretization) -> Result<TransferFunction> {
        if !self.is_discrete() {
            return Err(Error::WrongTimeDomain {
                operation: "d2c",
                needed: "discrete",
            });
        }
        self.to_state_space()?
            .d2c(method)?
            .to_transfer_function(0, 0)
    }
}

/// The polynomial without its `k` trailing (exactly zero) coefficients: p(s)/sᵏ.
fn strip_zero_roots(p: &Polynomial, k: usize) -> Polynomial {
    let c = p.coeffs();
    Polynomial::from_vec_unchecked(c[..c.len() - k].to_vec())
}

/// Matched pole-zero discretisation (python-control 0.10.2 `_c2d_matched`, with integrators
/// handled by matching the low-frequency asymptote; see [`Discretization::Matched`]).
fn matched(g: &TransferFunction, ts: f64) -> Result<TransferFunction> {
    g.require_proper("matched pole-zero discretisation")?;
    let one = Complex64::new(1.0, 0.0);
    let den_zero = g.den().zero_root_multiplicity();
    let den0 = strip_zero_roots(g.den(), den_zero);
    let poles: Vec<Complex64> = den0.roots()?.iter().map(|p| (p * ts).exp()).collect();
    let pole_gain: Complex64 = poles.iter().map(|z| one - z).product();
    if g.num().is_zero() {
        let den = Polynomial::from_roots(
            &poles
                .iter()
                .copied()
                .chain(core::iter::repeat_n(one, den_zero))
                .collect::<Vec<_>>(),
        )?;
        return TransferFunction::from_polynomials(Polynomial::zero(), den, Some(ts));
    }
    let num_zero = g.num().zero_root_multiplicity();
    let num0 = strip_zero_roots(g.num(), num_zero);
    let zeros: Vec<Complex64> = num0.roots()?.iter().map(|q| (q * ts).exp()).collect();
    let zero_gain: Complex64 = zeros.iter().map(|z| one - z).product();
    // G0(0) = N0(0)/D0(0), both trailing coefficients non-zero after stripping.
    let g0 = num0.coeff(0) / den0.coeff(0);
    let integrators = den_zero as i32 - num_zero as i32;
    let k = g0 / (zero_gain / pole_gain).re * ts.powi(integrators);
    if !k.is_finite() {
        return Err(Error::NonFinite {
            what: "matched gain (a pole or zero maps to z = 1 without lying at s = 0)",
            index: 0,
        });
    }
    let all_zeros: Vec<Complex64> = zeros
        .iter()
        .copied()
        .chain(core::iter::repeat_n(one, num_zero))
        .collect();
    let all_poles: Vec<Complex64> = poles
        .iter()
        .copied()
        .chain(core::iter::repeat_n(one, den_zero))
        .collect();
    let num = Polynomial::from_roots(&all_zeros)?.try_scale(k)?;
    let den = Polynomial::from_roots(&all_poles)?;
    TransferFunction::from_polynomials(num, den, Some(ts))
}

/// (Ad, Bd) of a zero-order hold from exp([[A, B], [0, 0]]·Ts).
pub(crate) fn zoh_matrices(
    a: &DMatrix<f64>,
    b: &DMatrix<f64>,
    ts: f64,
) -> Result<(DMatrix<f64>, DMatrix<f64>)> {
    let n = a.nrows();
    let m = b.ncols();
    let mut aug = DMatrix::zeros(n + m, n + m);
    aug.view_mut((0, 0), (n, n)).copy_from(&(a * ts));
    aug.view_mut((0, n), (n, m)).copy_from(&(b * ts));
    let e = crate::linalg::expm(&aug)?;
    Ok((
        e.view((0, 0), (n, n)).into_owned(),
        e.view((0, n), (n, m)).into_owned(),
    ))
}

/// (Ad, B0, B1) of a first-order (linear) hold: x[k+1] = Ad·x[k] + B0·u[k] + B1·u[k+1],
/// from exp([[A·h, B·h, 0], [0, 0, I], [0, 0, 0]]) (Van Loan's block form).
pub(crate) fn zoh_foh(
    a: &DMatrix<f64>,
    b: &DMatrix<f64>,
    h: f64,
) -> Result<(DMatrix<f64>, DMatrix<f64>, DMatrix<f64>)> {
    let n = a.nrows();
    let m = b.ncols();
    let mut aug = DMatrix::zeros(n + 2 * m, n + 2 * m);
    aug.view_mut((0, 0), (n, n)).copy_from(&(a * h));
    aug.view_mut((0, n), (n, m)).copy_from(&(b * h));
    aug.view_mut((n, n + m), (m, m))
        .copy_from(&DMatrix::identity(m, m));
    let e = crate::linalg::expm(&aug)?;
    let ad = e.view((0, 0), (n, n)).into_owned();
    let g0 = e.view((0, n), (n, m)).into_owned();
    let g1 = e.view((0, n + m), (n, m)).into_owned();
    Ok((ad, &g0 - &g1, g1))
}
