//! The PID controller: parallel, standard and series forms, derivative filter, set-point
//! weights, output limits, anti-windup, bumpless gain changes and three discretisations.
//!
//! # Formulation
//! In continuous time, with set-point weights `b` (proportional) and `c` (derivative) and
//! a first-order filter of time constant `Tf` on the derivative (Åström & Hägglund 2006,
//! *Advanced PID Control*, §3.4):
//!
//! ```text
//! u = Kp·(b·r − y) + Ki·∫(r − y) dt + Kd·s/(Tf·s + 1)·(c·r − y)
//! ```
//!
//! `c = 1` puts the derivative on the error, `c = 0` on the measurement (no derivative kick on
//! set-point steps). The three gain forms are
//!
//! | form | C(s) | type |
//! |---|---|---|
//! | parallel | `Kp + Ki/s + Kd·s` | [`ParallelGains`] |
//! | standard (ideal, ISA) | `Kp·(1 + 1/(Ti·s) + Td·s)` | [`StandardGains`] |
//! | series (interacting) | `Kp'·(1 + 1/(Ti'·s))·(1 + Td'·s)` | [`SeriesGains`] |
//!
//! with `Ki = Kp/Ti`, `Kd = Kp·Td`, and series → standard `Kp = Kp'·(1 + Td'/Ti')`,
//! `Ti = Ti' + Td'`, `Td = Ti'·Td'/(Ti' + Td')`; the converse exists only when `Ti ≥ 4·Td`.
//!
//! # Discrete control law
//! At sample `k` with step `h = dt`, `e_k = r_k − y_k`, `x_k = c·r_k − y_k`:
//!
//! ```text
//! P_k = Kp·(b·r_k − y_k)
//! D_k: forward Euler    Tf·D_k = (Tf − h)·D_{k−1} + Kd·(x_k − x_{k−1})
//!      backward Euler   (Tf + h)·D_k = Tf·D_{k−1} + Kd·(x_k − x_{k−1})
//!      Tustin           (2Tf + h)·D_k = (2Tf − h)·D_{k−1} + 2·Kd·(x_k − x_{k−1})
//! I_k: forward Euler    I_k = I_{k−1} + Ki·h·e_{k−1}
//!      backward Euler   I_k = I_{k−1} + Ki·h·e_k
//!      Tustin           I_k = I_{k−1} + Ki·h·(e_k + e_{k−1})/2
//! v_k = P_k + I_k + D_k,   u_k = min(max(v_k, u_min), u_max)
//! ```
//!
//! that is, `s` is replaced by `(z − 1)/h`, `(z − 1)/(h·z)` or `(2/h)·(z − 1)/(z + 1)`.
//! Anti-windup modifies the integral state:
//! - **clamping** (conditional integration): the increment `ΔI` of a step is dropped when
//!   `v > u_max` and `ΔI > 0`, or `v < u_min` and `ΔI < 0`;
//! - **back-calculation** with tracking time `Tt`: after the output is computed the state
//!   becomes `I ← I + (h/Tt)·(u_k − v_k)` (Åström & Hägglund 2006, §3.5).
//!
//! On the first update after construction or [`reset`](Pid::reset) the memories `x_{k−1}`
//! and `e_{k−1}` are set to the current sample, so a controller started on a non-zero
//! measurement gives no derivative kick. A sample with a non-finite set point, measurement or
//! `dt ≤ 0` is ignored: the state is kept and the previous output returned.
//!
//! # Transfer function
//! [`Pid::to_transfer_function`] (feature `std`) gives the feedback part C(s) (from `e` with
//! `b = c = 1`) as a [`TransferFunction`](crate::TransferFunction), and
//! [`Pid::continuous_coefficients`] its coefficient arrays (no allocation, also under
//! `no_std`):
//!
//! ```text
//! C(s) = ((Kp·Tf + Kd)·s² + (Kp + Ki·Tf)·s + Ki) / (Tf·s² + s)
//! ```
//!
//! which is `(Kd·s² + Kp·s + Ki)/s` when `Tf = 0`; [`Pid::to_discrete_transfer_function`]
//! and [`Pid::discrete_coefficients`] give `C(z)` of the chosen discretisation, whose
//! difference equation the controller reproduces
//! exactly while no limit is active.
//!
//! # Examples
//! ```
//! use kendali::control::{Pid, PidOptions, StandardGains, AntiWindup};
//!
//! let options = PidOptions { output_min: -1.0, output_max: 1.0, ..PidOptions::default() };
//! let mut pid = Pid::new(StandardGains { kp: 2.0, ti: 0.5, td: 0.0 }, options)?;
//! let out = pid.update(1.0, 0.0, 0.01); // r = 1, y = 0, dt = 10 ms
//! assert_eq!(out.proportional, 2.0);
//! assert_eq!(out.output, 1.0); // limited
//! # Ok::<(), kendali::Error>(())
//! ```

use num_traits::Float;

use super::{check_limits, clamp, constant, to_f64, Controller};
use crate::error::{Error, Result};

/// Gains of the parallel form `C(s) = Kp + Ki/s + Kd·s`.
///
/// # Examples
/// ```
/// use kendali::control::ParallelGains;
/// let g = ParallelGains { kp: 2.0, ki: 4.0, kd: 0.5 }.try_to_standard()?;
/// assert_eq!((g.kp, g.ti, g.td), (2.0, 0.5, 0.25));
/// # Ok::<(), kendali::Error>(())
/// ```
#[derive(Debug, Clone, Copy, PartialEq)]
#[cfg_attr(feature = "serde", derive(serde::Serialize, serde::Deserialize))]
pub struct ParallelGains<T> {
    /// Proportional gain `Kp`.
    pub kp: T,
    /// Integral gain `Ki` (1/s).
    pub ki: T,
    /// Derivative gain `Kd` (s).
    pub kd: T,
}

/// Gains of the standard (ideal, ISA) form `C(s) = Kp·(1 + 1/(Ti·s) + Td·s)`.
///
/// `ti = +∞` means no integral action.
///
/// # Examples
/// ```
/// use kendali::control::StandardGains;
/// let p = StandardGains { kp: 2.0, ti: 0.5, td: 0.25 }.to_parallel();
/// assert_eq!((p.kp, p.ki, p.kd), (2.0, 4.0, 0.5));
/// ```
#[derive(Debug, Clone, Copy, PartialEq)]
#[cfg_attr(feature = "serde", derive(serde::Serialize, serde::Deserialize))]
#[cfg_attr(
    feature = "serde",
    serde(bound(
        serialize = "T: num_traits::Float + serde::Serialize",
        deserialize = "T: num_traits::Float + serde::Deserialize<'de>"
    ))
)]
pub struct StandardGains<T> {
    /// Controller gain `Kp`.
    pub kp: T,
    /// Integral (reset) time `Ti` in seconds, `> 0`; `+∞` for no integral action.
    #[cfg_attr(feature = "serde", serde(with = "crate::serde_impls::float"))]
    pub ti: T,
    /// Derivative time `Td` in seconds, `≥ 0`.
    pub td: T,
}

/// Gains of the series (interacting) form `C(s) = Kp'·(1 + 1/(Ti'·s))·(1 + Td'·s)`.
///
/// # Examples
/// ```
/// use kendali::control::SeriesGains;
/// let s = SeriesGains { kp: 1.0, ti: 2.0, td: 2.0 }.to_standard();
/// assert_eq!((s.kp, s.ti, s.td), (2.0, 4.0, 1.0));
/// ```
#[derive(Debug, Clone, Copy, PartialEq)]
#[cfg_attr(feature = "serde", derive(serde::Serialize, serde::Deserialize))]
#[cfg_attr(
    feature = "serde",
    serde(bound(
        serialize = "T: num_traits::Float + serde::Serialize",
        deserialize = "T: num_traits::Float + serde::Deserialize<'de>"
    ))
)]
pub struct SeriesGains<T> {
    /// Series gain `Kp'`.
    pub kp: T,
    /// Series integral time `Ti'` in seconds, `> 0`; `+∞` for no integral action.
    #[cfg_attr(feature = "serde", serde(with = "crate::serde_impls::float"))]
    pub ti: T,
    /// Series derivative time `Td'` in seconds, `≥ 0`.
    pub td: T,
}

/// Gains in any of the three forms, for constructors that accept each.
///
/// # Examples
/// ```
/// use kendali::control::{Gains, SeriesGains};
/// let g: Gains<f64> = SeriesGains { kp: 1.0, ti: 2.0, td: 2.0 }.into();
/// assert_eq!(g.try_to_parallel()?.kd, 2.0);
/// # Ok::<(), kendali::Error>(())
/// ```
#[derive(Debug, Clone, Copy, PartialEq)]
#[cfg_attr(feature = "serde", derive(serde::Serialize, serde::Deserialize))]
#[cfg_attr(
    feature = "serde",
    serde(bound(
        serialize = "T: num_traits::Float + serde::Serialize",
        deserialize = "T: num_traits::Float + serde::Deserialize<'de>"
    ))
)]
pub enum Gains<T> {
    /// Parallel form.
    Parallel(ParallelGains<T>),
    /// Standard (ideal) form.
    Standard(StandardGains<T>),
    /// Series (interacting) form.
    Series(SeriesGains<T>),
}

impl<T> From<ParallelGains<T>> for Gains<T> {
    fn from(g: ParallelGains<T>) -> Self {
        Gains::Parallel(g)
    }
}
impl<T> From<StandardGains<T>> for Gains<T> {
    fn from(g: StandardGains<T>) -> Self {
        Gains::Standard(g)
    }
}
impl<T> From<SeriesGains<T>> for Gains<T> {
    fn from(g: SeriesGains<T>) -> Self {
        Gains::Series(g)
    }
}

fn invalid<T: Float>(name: &'static str, value: T, reason: &'static str) -> Error {
    Error::InvalidParameter {
        name,
        value: to_f64(value),
        reason,
    }
}

fn check_form_times<T: Float>(kp: T, ti: T, td: T) -> Result<()> {
    if !kp.is_finite() {
        return Err(invalid("kp", kp, "must be finite"));
    }
    if ti.is_nan() || ti <= T::zero() {
        return Err(invalid(
            "ti",
            ti,
            "must be > 0 (+infinity for no integral action)",
        ));
    }
    if !td.is_finite() || td < T::zero() {
        return Err(invalid("td", td, "must be finite and >= 0"));
    }
    Ok(())
}

impl<T: Float> ParallelGains<T> {
    /// Checks that every gain is finite.
    ///
    /// # Errors
    /// [`Error::InvalidParameter`] naming the first non-finite gain.
    ///
    /// # Examples
    /// ```
    /// use kendali::control::ParallelGains;
    /// assert!(ParallelGains { kp: 1.0, ki: f64::NAN, kd: 0.0 }.validate().is_err());
    /// ```
    pub fn validate(&self) -> Result<()> {
        for (name, v) in [("kp", self.kp), ("ki", self.ki), ("kd", self.kd)] {
            if !v.is_finite() {
                return Err(invalid(name, v, "must be finite"));
            }
        }
        Ok(())
    }

    /// Converts to the standard form: `Ti = Kp/Ki` (`+∞` when `Ki = 0`), `Td = Kd/Kp`.
    ///
    /// # Errors
    /// [`Error::MethodNotApplicable`] when `Kp = 0` with `Ki` or `Kd` non-zero, or when `Ki`
    /// or `Kd` has the opposite sign of `Kp` (`Ti`, `Td` would be negative);
    /// [`Error::InvalidParameter`] for non-finite gains.
    ///
    /// # Examples
    /// ```
    /// use kendali::control::ParallelGains;
    /// assert!(ParallelGains { kp: 0.0, ki: 1.0, kd: 0.0 }.try_to_standard().is_err());
    /// let s = ParallelGains { kp: 1.0_f64, ki: 0.0, kd: 0.0 }.try_to_standard()?;
    /// assert!(s.ti.is_infinite());
    /// # Ok::<(), kendali::Error>(())
    /// ```
    pub fn try_to_standard(&self) -> Result<StandardGains<T>> {
        self.validate()?;
        let zero = T::zero();
        if self.kp == zero {
            if self.ki == zero && self.kd == zero {
                return Ok(StandardGains {
                    kp: zero,
                    ti: T::infinity(),
                    td: zero,
                });
            }
            return Err(Error::MethodNotApplicable {
                method: "parallel to standard PID form",
                reason: "Kp = 0 while Ki or Kd is not: Ti = Kp/Ki and Td = Kd/Kp do not exist; keep the parallel form",
            });
        }
        let ti = if self.ki == zero {
            T::infinity()
        } else {
            self.kp / self.ki
        };
        let td = self.kd / self.kp;
        if ti < zero || td < zero {
            return Err(Error::MethodNotApplicable {
                method: "parallel to standard PID form",
                reason: "Ki or Kd has the opposite sign of Kp, so Ti or Td would be negative; keep the parallel form",
            });
        }
        Ok(StandardGains {
            kp: self.kp,
            ti,
            td,
        })
    }

    /// Converts to the series form through the standard form.
    ///
    /// # Errors
    /// As [`try_to_standard`](Self::try_to_standard), and [`Error::MethodNotApplicable`]
    /// when `Ti < 4·Td` (complex PID zeros; no series form exists).
    ///
    /// # Examples
    /// ```
    /// use kendali::control::ParallelGains;
    /// let s = ParallelGains { kp: 2.0, ki: 0.5, kd: 2.0 }.try_to_series()?; // Ti = 4 = 4·Td
    /// assert_eq!((s.kp, s.ti, s.td), (1.0, 2.0, 2.0));
    /// # Ok::<(), kendali::Error>(())
    /// ```
    pub fn try_to_series(&self) -> Result<SeriesGains<T>> {
        self.try_to_standard()?.try_to_series()
    }
}

impl<T: Float> StandardGains<T> {
    /// Checks `Kp` finite, `Ti > 0` (`+∞` allowed), `0 ≤ Td < ∞`.
    ///
    /// # Errors
    /// [`Error::InvalidParameter`] naming the offending value.
    ///
    /// # Examples
    /// ```
    /// use kendali::control::StandardGains;
    /// assert!(StandardGains { kp: 1.0, ti: 0.0, td: 0.0 }.validate().is_err());
    /// ```
    pub fn validate(&self) -> Result<()> {
        check_form_times(self.kp, self.ti, self.td)
    }

    /// Converts to the parallel form `Ki = Kp/Ti`, `Kd = Kp·Td` (`Ki = 0` when `Ti = ∞`).
    ///
    /// # Examples
    /// ```
    /// use kendali::control::StandardGains;
    /// let p = StandardGains { kp: 3.0, ti: f64::INFINITY, td: 0.0 }.to_parallel();
    /// assert_eq!(p.ki, 0.0);
    /// ```
    #[must_use]
    pub fn to_parallel(&self) -> ParallelGains<T> {
        let ki = if self.ti.is_infinite() {
            T::zero()
        } else {
            self.kp / self.ti
        };
        ParallelGains {
            kp: self.kp,
            ki,
            kd: self.kp * self.td,
        }
    }

    /// Converts to the series form (Åström & Hägglund 2006, eq. 3.9):
    /// with `q = √(1 − 4·Td/Ti)`, `Kp' = Kp·(1 + q)/2`, `Ti' = Ti·(1 + q)/2`,
    /// `Td' = Ti·(1 − q)/2`.
    ///
    /// # Errors
    /// [`Error::MethodNotApplicable`] when `Ti < 4·Td`; [`Error::InvalidParameter`] for
    /// invalid gains.
    ///
    /// # Examples
    /// ```
    /// use kendali::control::StandardGains;
    /// assert!(StandardGains { kp: 1.0, ti: 1.0, td: 0.5 }.try_to_series().is_err());
    /// let s = StandardGains { kp: 2.0, ti: 4.0, td: 1.0 }.try_to_series()?;
    /// assert_eq!((s.kp, s.ti, s.td), (1.0, 2.0, 2.0));
    /// # Ok::<(), kendali::Error>(())
    /// ```
    pub fn try_to_series(&self) -> Result<SeriesGains<T>> {
        self.validate()?;
        if self.ti.is_infinite() {
            return Ok(SeriesGains {
                kp: self.kp,
                ti: self.ti,
                td: self.td,
            });
        }
        let four: T = constant(4.0);
        let half: T = constant(0.5);
        let disc = T::one() - four * self.td / self.ti;
        if disc < T::zero() {
            return Err(Error::MethodNotApplicable {
                method: "standard to series PID form",
                reason: "Ti < 4·Td: the PID zeros are complex and no series (interacting) form exists; use the standard or parallel form",
            });
        }
        let q = disc.sqrt();
        Ok(SeriesGains {
            kp: self.kp * half * (T::one() + q),
            ti: self.ti * half * (T::one() + q),
            td: self.ti * half * (T::one() - q),
        })
    }
}

impl<T: Float> SeriesGains<T> {
    /// Checks `Kp'` finite, `Ti' > 0` (`+∞` allowed), `0 ≤ Td' < ∞`.
    ///
    /// # Errors
    /// [`Error::InvalidParameter`] naming the offending value.
    ///
    /// # Examples
    /// ```
    /// use kendali::control::SeriesGains;
    /// assert!(SeriesGains { kp: 1.0, ti: 1.0, td: -1.0 }.validate().is_err());
    /// ```
    pub fn validate(&self) -> Result<()> {
        check_form_times(self.kp, self.ti, self.td)
    }

    /// Converts to the standard form: `Kp = Kp'·(1 + Td'/Ti')`, `Ti = Ti' + Td'`,
    /// `Td = Ti'·Td'/(Ti' + Td')` (always exists).
    ///
    /// # Examples
    /// ```
    /// use kendali::control::SeriesGains;
    /// let s = SeriesGains { kp: 1.0, ti: f64::INFINITY, td: 0.5 }.to_standard();
    /// assert_eq!((s.kp, s.td), (1.0, 0.5));
    /// ```
    #[must_use]
    pub fn to_standard(&self) -> StandardGains<T> {
        if self.ti.is_infinite() {
            return StandardGains {
                kp: self.kp,
                ti: self.ti,
                td: self.td,
            };
        }
        let sum = self.ti + self.td;
        StandardGains {
            kp: self.kp * (T::one() + self.td / self.ti),
            ti: sum,
            td: self.ti * self.td / sum,
        }
    }

    /// Converts to the parallel form through the standard form.
    ///
    /// # Examples
    /// ```
    /// use kendali::control::SeriesGains;
    /// let p = SeriesGains { kp: 1.0, ti: 2.0, td: 2.0 }.to_parallel();
    /// assert_eq!((p.kp, p.ki, p.kd), (2.0, 0.5, 2.0));
    /// ```
    #[must_use]
    pub fn to_parallel(&self) -> ParallelGains<T> {
        self.to_standard().to_parallel()
    }
}

impl<T: Float> Gains<T> {
    /// Validates and converts to the parallel form the controller stores.
    ///
    /// # Errors
    /// [`Error::InvalidParameter`] for non-finite or out-of-range gains.
    ///
    /// # Examples
    /// ```
    /// use kendali::control::{Gains, StandardGains};
    /// let g = Gains::from(StandardGains { kp: 1.0, ti: 2.0, td: 0.0 });
    /// assert_eq!(g.try_to_parallel()?.ki, 0.5);
    /// # Ok::<(), kendali::Error>(())
    /// ```
    pub fn try_to_parallel(&self) -> Result<ParallelGains<T>> {
        let p = match self {
            Gains::Parallel(g) => *g,
            Gains::Standard(g) => {
                g.validate()?;
                g.to_parallel()
            }
            Gains::Series(g) => {
                g.validate()?;
                g.to_parallel()
            }
        };
        p.validate()?;
        Ok(p)
    }
}

/// The first-order filter on the derivative term, `Kd·s/(Tf·s + 1)`.
///
/// # Examples
/// ```
/// use kendali::control::{DerivativeFilter, Pid, PidOptions, StandardGains};
/// let options = PidOptions { derivative_filter: DerivativeFilter::Ratio(10.0), ..PidOptions::default() };
/// let pid = Pid::new(StandardGains { kp: 1.0, ti: 1.0, td: 0.5 }, options)?;
/// assert_eq!(pid.filter_time_constant(), 0.05); // Tf = Td/N
/// # Ok::<(), kendali::Error>(())
/// ```
#[derive(Debug, Clone, Copy, PartialEq)]
#[cfg_attr(feature = "serde", derive(serde::Serialize, serde::Deserialize))]
pub enum DerivativeFilter<T> {
    /// No filter (`Tf = 0`); only valid with [`PidDiscretization::BackwardEuler`].
    None,
    /// `Tf = Td/N` with `Td = Kd/Kp`; `N` (typically 2–20) must be `> 0`.
    Ratio(T),
    /// The filter time constant `Tf ≥ 0` in seconds, given directly.
    TimeConstant(T),
}

/// How the integral state is kept from winding up while the output is limited.
///
/// # Examples
/// ```
/// use kendali::control::AntiWindup;
/// let aw = AntiWindup::BackCalculation { tracking_time: 0.5 };
/// assert_ne!(aw, AntiWindup::<f64>::Clamping);
/// ```
#[derive(Debug, Clone, Copy, PartialEq)]
#[cfg_attr(feature = "serde", derive(serde::Serialize, serde::Deserialize))]
pub enum AntiWindup<T> {
    /// The integral keeps integrating whatever the limits (windup).
    None,
    /// Conditional integration: skip the increment that would push further into saturation.
    Clamping,
    /// Back-calculation `I ← I + (h/Tt)·(u − v)` with tracking time `Tt > 0` seconds
    /// (Åström & Hägglund suggest `Tt` between `Td` and `Ti`, e.g. `√(Ti·Td)`).
    BackCalculation {
        /// Tracking time `Tt` in seconds.
        tracking_time: T,
    },
}

/// How `s` is replaced to obtain the discrete controller (`h` the sample time).
///
/// # Examples
/// ```
/// use kendali::control::PidDiscretization;
/// assert_eq!(PidDiscretization::default(), PidDiscretization::BackwardEuler);
/// ```
#[derive(Debug, Clone, Copy, PartialEq, Eq, Default)]
#[cfg_attr(feature = "serde", derive(serde::Serialize, serde::Deserialize))]
pub enum PidDiscretization {
    /// `s → (z − 1)/h`; the derivative filter is stable only for `h < 2·Tf`.
    ForwardEuler,
    /// `s → (z − 1)/(h·z)`; stable for every `h`, works without a derivative filter.
    #[default]
    BackwardEuler,
    /// `s → (2/h)·(z − 1)/(z + 1)` (bilinear).
    Tustin,
}

/// Options of a [`Pid`]; every field has a default (see [`Default`]).
///
/// # Examples
/// ```
/// use kendali::control::PidOptions;
/// let o = PidOptions::<f64>::default();
/// assert_eq!((o.proportional_setpoint_weight, o.derivative_setpoint_weight), (1.0, 1.0));
/// assert!(o.output_max.is_infinite());
/// ```
#[derive(Debug, Clone, Copy, PartialEq)]
#[cfg_attr(feature = "serde", derive(serde::Serialize, serde::Deserialize))]
#[cfg_attr(
    feature = "serde",
    serde(bound(
        serialize = "T: num_traits::Float + serde::Serialize",
        deserialize = "T: num_traits::Float + serde::Deserialize<'de>"
    ))
)]
pub struct PidOptions<T> {
    /// Derivative filter; default `Ratio(10)` (`Tf = Td/10`).
    pub derivative_filter: DerivativeFilter<T>,
    /// Set-point weight `b` of the proportional term; default 1.
    pub proportional_setpoint_weight: T,
    /// Set-point weight `c` of the derivative term; default 1 (derivative on the error);
    /// 0 puts the derivative on the measurement.
    pub derivative_setpoint_weight: T,
    /// Lower output limit; default `−∞`.
    #[cfg_attr(feature = "serde", serde(with = "crate::serde_impls::float"))]
    pub output_min: T,
    /// Upper output limit; default `+∞`.
    #[cfg_attr(feature = "serde", serde(with = "crate::serde_impls::float"))]
    pub output_max: T,
    /// Anti-windup; default [`AntiWindup::Clamping`] (acts only when a limit is finite).
    pub anti_windup: AntiWindup<T>,
    /// PidDiscretization; default [`PidDiscretization::BackwardEuler`].
    pub discretization: PidDiscretization,
}

impl<T: Float> Default for PidOptions<T> {
    fn default() -> Self {
        Self {
            derivative_filter: DerivativeFilter::Ratio(constant(10.0)),
            proportional_setpoint_weight: T::one(),
            derivative_setpoint_weight: T::one(),
            output_min: T::neg_infinity(),
            output_max: T::infinity(),
            anti_windup: AntiWindup::Clamping,
            discretization: PidDiscretization::BackwardEuler,
        }
    }
}

/// One sample's output and the contribution of each term.
///
/// `proportional + integral + derivative` is the unsaturated output; `output` is that sum
/// limited to the output range.
///
/// # Examples
/// ```
/// use kendali::control::{ParallelGains, Pid, PidOptions};
/// let mut pid = Pid::new(ParallelGains { kp: 1.0, ki: 10.0, kd: 0.0 }, PidOptions::default())?;
/// let o = pid.update(1.0, 0.0, 0.1);
/// assert_eq!((o.proportional, o.integral, o.derivative), (1.0, 1.0, 0.0));
/// assert_eq!(o.unsaturated(), 2.0);
/// # Ok::<(), kendali::Error>(())
/// ```
#[derive(Debug, Clone, Copy, PartialEq)]
#[cfg_attr(feature = "serde", derive(serde::Serialize, serde::Deserialize))]
pub struct PidOutput<T> {
    /// The limited output `u_k`.
    pub output: T,
    /// `P_k = Kp·(b·r − y)`.
    pub proportional: T,
    /// `I_k`, the integral term used in this sample.
    pub integral: T,
    /// `D_k`, the filtered derivative term.
    pub derivative: T,
}

impl<T: Float> PidOutput<T> {
    /// `P + I + D` before the output limits.
    ///
    /// # Examples
    /// ```
    /// use kendali::control::PidOutput;
    /// let o = PidOutput { output: 1.0, proportional: 1.0, integral: 0.5, derivative: 0.25 };
    /// assert_eq!(o.unsaturated(), 1.75);
    /// ```
    #[must_use]
    pub fn unsaturated(&self) -> T {
        self.proportional + self.integral + self.derivative
    }
}

/// Coefficients of the continuous `C(s)`, descending powers of `s` (leading zeros possible:
/// without a filter the denominator is `[0, 1, 0]`).
///
/// # Examples
/// ```
/// use kendali::control::{ContinuousCoefficients, ParallelGains, Pid, PidOptions, DerivativeFilter};
/// let options = PidOptions { derivative_filter: DerivativeFilter::None, ..PidOptions::default() };
/// let pid = Pid::new(ParallelGains { kp: 2.0, ki: 3.0, kd: 1.0 }, options)?;
/// let c: ContinuousCoefficients<f64> = pid.continuous_coefficients();
/// assert_eq!(c.numerator, [1.0, 2.0, 3.0]);
/// assert_eq!(c.denominator, [0.0, 1.0, 0.0]);
/// # Ok::<(), kendali::Error>(())
/// ```
#[derive(Debug, Clone, Copy, PartialEq)]
#[cfg_attr(feature = "serde", derive(serde::Serialize, serde::Deserialize))]
pub struct ContinuousCoefficients<T> {
    /// Numerator, descending powers of `s`.
    pub numerator: [T; 3],
    /// Denominator, descending powers of `s`.
    pub denominator: [T; 3],
}

/// Coefficients of the discrete `C(z)`, descending powers of `z` (equivalently ascending
/// powers of `z⁻¹`), denominator monic; the difference equation is
/// `u_k = n0·e_k + n1·e_{k−1} + n2·e_{k−2} − d1·u_{k−1} − d2·u_{k−2}`.
///
/// # Examples
/// ```
/// use kendali::control::{ParallelGains, Pid, PidOptions};
/// let pid = Pid::new(ParallelGains { kp: 1.0_f64, ki: 2.0, kd: 0.0 }, PidOptions::default())?;
/// let c = pid.discrete_coefficients(0.1)?; // backward Euler: 1 + 0.2/(1 − z⁻¹)
/// assert!((c.numerator[0] - 1.2).abs() < 1e-12 && (c.numerator[1] + 1.0).abs() < 1e-12);
/// assert_eq!(c.denominator, [1.0, -1.0, 0.0]);
/// # Ok::<(), kendali::Error>(())
/// ```
#[derive(Debug, Clone, Copy, PartialEq)]
#[cfg_attr(feature = "serde", derive(serde::Serialize, serde::Deserialize))]
pub struct DiscreteCoefficients<T> {
    /// Numerator `[n0, n1, n2]`.
    pub numerator: [T; 3],
    /// Denominator `[1, d1, d2]`.
    pub denominator: [T; 3],
    /// The sample time `h` in seconds.
    pub sample_time: T,
}

/// A PID controller; see the [module documentation](self) for the exact law.
///
/// Construct with [`Pid::new`] from gains in any form and a [`PidOptions`]; every value is
/// checked there, so a `Pid` is always valid. `no_std`, no allocation, `f32` or `f64`.
///
/// # Examples
/// ```
/// use kendali::control::{Pid, PidOptions, StandardGains};
/// let mut pid = Pid::new(StandardGains { kp: 1.0_f32, ti: 1.0, td: 0.0 }, PidOptions::default())?;
/// let u = pid.update(1.0, 0.0, 0.5).output; // P = 1, I = 0.5 (backward Euler)
/// assert_eq!(u, 1.5);
/// # Ok::<(), kendali::Error>(())
/// ```
#[derive(Debug, Clone, PartialEq)]
pub struct Pid<T> {
    gains: ParallelGains<T>,
    options: PidOptions<T>,
    filter_time_constant: T,
    integral: T,
    derivative: T,
    previous_x: T,
    previous_error: T,
    last_setpoint: T,
    last_measurement: T,
    last_output: PidOutput<T>,
    started: bool,
}

fn filter_time_constant<T: Float>(g: &ParallelGains<T>, f: &DerivativeFilter<T>) -> Result<T> {
    match *f {
        DerivativeFilter::None => Ok(T::zero()),
        DerivativeFilter::TimeConstant(tf) => {
            if !tf.is_finite() || tf < T::zero() {
                Err(invalid(
                    "derivative filter time constant",
                    tf,
                    "must be finite and >= 0",
                ))
            } else {
                Ok(tf)
            }
        }
        DerivativeFilter::Ratio(n) => {
            if !n.is_finite() || n <= T::zero() {
                return Err(invalid(
                    "derivative filter ratio N",
                    n,
                    "must be finite and > 0",
                ));
            }
            if g.kd == T::zero() {
                return Ok(T::zero());
            }
            if g.kp == T::zero() {
                return Err(Error::MethodNotApplicable {
                    method: "derivative filter Tf = Td/N",
                    reason:
                        "Kp = 0, so Td = Kd/Kp does not exist: give DerivativeFilter::TimeConstant",
                });
            }
            let td = g.kd / g.kp;
            if td < T::zero() {
                return Err(Error::MethodNotApplicable {
                    method: "derivative filter Tf = Td/N",
                    reason: "Kd and Kp have opposite signs, so Td < 0: give DerivativeFilter::TimeConstant",
                });
            }
            Ok(td / n)
        }
    }
}

/// # Construction
impl<T: Float> Pid<T> {
    /// Builds a controller from gains in any form and options, checking every value.
    ///
    /// # Errors
    /// - [`Error::InvalidParameter`]: a non-finite gain, `Ti ≤ 0`, `Td < 0`, a non-finite
    ///   set-point weight, `output_max < output_min` or NaN limits, `N ≤ 0`, `Tf < 0`,
    ///   `Tt ≤ 0`;
    /// - [`Error::MethodNotApplicable`]: `Tf = Td/N` requested with `Kp = 0`, or forward
    ///   Euler / Tustin with a derivative term but no filter (`Tf = 0` makes the forward
    ///   difference non-causal and puts the Tustin pole on `z = −1`).
    ///
    /// # Examples
    /// ```
    /// use kendali::control::{DerivativeFilter, PidDiscretization, Pid, PidOptions, ParallelGains};
    /// let options = PidOptions {
    ///     derivative_filter: DerivativeFilter::None,
    ///     discretization: PidDiscretization::Tustin,
    ///     ..PidOptions::default()
    /// };
    /// let err = Pid::new(ParallelGains { kp: 1.0, ki: 0.0, kd: 1.0 }, options).unwrap_err();
    /// assert!(matches!(err, kendali::Error::MethodNotApplicable { .. }));
    /// ```
    pub fn new(gains: impl Into<Gains<T>>, options: PidOptions<T>) -> Result<Self> {
        let gains = gains.into().try_to_parallel()?;
        let tf = Self::check(&gains, &options)?;
        let zero = T::zero();
        Ok(Self {
            gains,
            options,
            filter_time_constant: tf,
            integral: zero,
            derivative: zero,
            previous_x: zero,
            previous_error: zero,
            last_setpoint: zero,
            last_measurement: zero,
            last_output: PidOutput {
                output: zero,
                proportional: zero,
                integral: zero,
                derivative: zero,
            },
            started: false,
        })
    }

    fn check(gains: &ParallelGains<T>, o: &PidOptions<T>) -> Result<T> {
        if !o.proportional_setpoint_weight.is_finite() {
            return Err(invalid(
                "proportional_setpoint_weight",
                o.proportional_setpoint_weight,
                "must be finite",
            ));
        }
        if !o.derivative_setpoint_weight.is_finite() {
            return Err(invalid(
                "derivative_setpoint_weight",
                o.derivative_setpoint_weight,
                "must be finite",
            ));
        }
        check_limits(o.output_min, o.output_max)?;
        if let AntiWindup::BackCalculation { tracking_time } = o.anti_windup {
            if !tracking_time.is_finite() || tracking_time <= T::zero() {
                return Err(invalid(
                    "tracking_time",
                    tracking_time,
                    "must be finite and > 0",
                ));
            }
        }
        let tf = filter_time_constant(gains, &o.derivative_filter)?;
        if gains.kd != T::zero()
            && tf == T::zero()
            && o.discretization != PidDiscretization::BackwardEuler
        {
            return Err(Error::MethodNotApplicable {
                method: "forward-Euler or Tustin derivative without filter",
                reason: "with Tf = 0 the forward difference is non-causal and the Tustin derivative rings at z = -1: add a derivative filter or use backward Euler",
            });
        }
        Ok(tf)
    }
}

/// # Operation
impl<T: Float> Pid<T> {
    /// Computes one sample: set point `r`, measurement `y`, `dt` seconds since the previous
    /// call. Returns the limited output and each term's contribution.
    ///
    /// A sample with non-finite `r`, `y` or `dt`, or `dt ≤ 0`, is ignored (state kept, the
    /// previous output returned).
    ///
    /// # Examples
    /// ```
    /// use kendali::control::{ParallelGains, Pid, PidOptions};
    /// let mut pid = Pid::new(ParallelGains { kp: 2.0, ki: 0.0, kd: 0.0 }, PidOptions::default())?;
    /// assert_eq!(pid.update(1.0, 0.5, 0.01).output, 1.0);
    /// assert_eq!(pid.update(1.0, 0.5, -1.0).output, 1.0); // ignored sample
    /// # Ok::<(), kendali::Error>(())
    /// ```
    pub fn update(&mut self, setpoint: T, measurement: T, dt: T) -> PidOutput<T> {
        if !(setpoint.is_finite() && measurement.is_finite() && dt.is_finite() && dt > T::zero()) {
            return self.last_output;
        }
        let h = dt;
        let g = self.gains;
        let o = &self.options;
        let zero = T::zero();
        let two: T = constant(2.0);
        let e = setpoint - measurement;
        let x = o.derivative_setpoint_weight * setpoint - measurement;
        if !self.started {
            self.previous_x = x;
            self.previous_error = e;
            self.started = true;
        }
        let p = g.kp * (o.proportional_setpoint_weight * setpoint - measurement);
        let tf = self.filter_time_constant;
        let dx = x - self.previous_x;
        let d = if g.kd == zero {
            zero
        } else {
            match o.discretization {
                PidDiscretization::ForwardEuler => ((tf - h) * self.derivative + g.kd * dx) / tf,
                PidDiscretization::BackwardEuler => (tf * self.derivative + g.kd * dx) / (tf + h),
                PidDiscretization::Tustin => {
                    ((two * tf - h) * self.derivative + two * g.kd * dx) / (two * tf + h)
                }
            }
        };
        let clamping = o.anti_windup == AntiWindup::Clamping;
        let (min, max) = (o.output_min, o.output_max);
        let winds = |v: T, inc: T| (v > max && inc > zero) || (v < min && inc < zero);
        let increment_now = match o.discretization {
            PidDiscretization::ForwardEuler => zero,
            PidDiscretization::BackwardEuler => g.ki * h * e,
            PidDiscretization::Tustin => g.ki * h * (e + self.previous_error) / two,
        };
        let mut i = self.integral + increment_now;
        let mut v = p + i + d;
        if clamping && winds(v, increment_now) {
            i = self.integral;
            v = p + i + d;
        }
        let u = clamp(v, min, max);
        let mut next = i;
        if o.discretization == PidDiscretization::ForwardEuler {
            let inc = g.ki * h * e;
            if !(clamping && winds(v, inc)) {
                next = next + inc;
            }
        }
        if let AntiWindup::BackCalculation { tracking_time } = o.anti_windup {
            next = next + h / tracking_time * (u - v);
        }
        self.integral = next;
        self.derivative = d;
        self.previous_x = x;
        self.previous_error = e;
        self.last_setpoint = setpoint;
        self.last_measurement = measurement;
        self.last_output = PidOutput {
            output: u,
            proportional: p,
            integral: i,
            derivative: d,
        };
        self.last_output
    }

    /// Returns the controller to its state right after construction (gains and options kept).
    ///
    /// # Examples
    /// ```
    /// use kendali::control::{ParallelGains, Pid, PidOptions};
    /// let mut pid = Pid::new(ParallelGains { kp: 0.0, ki: 1.0, kd: 0.0 }, PidOptions::default())?;
    /// pid.update(1.0, 0.0, 1.0);
    /// pid.reset();
    /// assert_eq!(pid.integral(), 0.0);
    /// # Ok::<(), kendali::Error>(())
    /// ```
    pub fn reset(&mut self) {
        let fresh = Self {
            gains: self.gains,
            options: self.options,
            filter_time_constant: self.filter_time_constant,
            integral: T::zero(),
            derivative: T::zero(),
            previous_x: T::zero(),
            previous_error: T::zero(),
            last_setpoint: T::zero(),
            last_measurement: T::zero(),
            last_output: PidOutput {
                output: T::zero(),
                proportional: T::zero(),
                integral: T::zero(),
                derivative: T::zero(),
            },
            started: false,
        };
        *self = fresh;
    }

    /// Changes the gains **bumplessly**: the integral state absorbs the change of the
    /// proportional term at the last sample, `I ← I + P_old − P_new`, so the next output
    /// with unchanged signals continues from the last one (exactly so with forward Euler;
    /// with backward Euler / Tustin it differs only by the new integral increment). The
    /// derivative state is kept. A `Ratio` filter's `Tf` follows the new `Td`.
    ///
    /// # Errors
    /// As [`Pid::new`]; on error the controller is unchanged.
    ///
    /// # Examples
    /// ```
    /// use kendali::control::{ParallelGains, Pid, PidOptions, PidDiscretization};
    /// let options = PidOptions { discretization: PidDiscretization::ForwardEuler, ..PidOptions::default() };
    /// let mut pid = Pid::new(ParallelGains { kp: 1.0_f64, ki: 1.0, kd: 0.0 }, options)?;
    /// pid.update(1.0, 0.0, 0.1);
    /// let before = pid.update(1.0, 0.0, 0.1).output;
    /// let mut same = pid.clone();
    /// pid.set_gains(ParallelGains { kp: 5.0, ki: 1.0, kd: 0.0 })?;
    /// assert!((pid.update(1.0, 0.0, 0.1).output - same.update(1.0, 0.0, 0.1).output).abs() < 1e-12);
    /// assert!(before > 0.0);
    /// # Ok::<(), kendali::Error>(())
    /// ```
    pub fn set_gains(&mut self, gains: impl Into<Gains<T>>) -> Result<()> {
        let new = gains.into().try_to_parallel()?;
        let tf = Self::check(&new, &self.options)?;
        if self.started {
            let b = self.options.proportional_setpoint_weight;
            let w = b * self.last_setpoint - self.last_measurement;
            self.integral = self.integral + (self.gains.kp - new.kp) * w;
        }
        self.gains = new;
        self.filter_time_constant = tf;
        Ok(())
    }
}

/// # Inspection and analysis
impl<T: Float> Pid<T> {
    /// The gains, in parallel form.
    ///
    /// # Examples
    /// ```
    /// use kendali::control::{Pid, PidOptions, StandardGains};
    /// let pid = Pid::new(StandardGains { kp: 2.0, ti: 4.0, td: 0.5 }, PidOptions::default())?;
    /// assert_eq!(pid.gains().ki, 0.5);
    /// # Ok::<(), kendali::Error>(())
    /// ```
    #[must_use]
    pub fn gains(&self) -> ParallelGains<T> {
        self.gains
    }

    /// The options given at construction.
    ///
    /// # Examples
    /// ```
    /// use kendali::control::{ParallelGains, Pid, PidOptions};
    /// let pid = Pid::new(ParallelGains { kp: 1.0, ki: 0.0, kd: 0.0 }, PidOptions::default())?;
    /// assert_eq!(pid.options(), &PidOptions::default());
    /// # Ok::<(), kendali::Error>(())
    /// ```
    #[must_use]
    pub fn options(&self) -> &PidOptions<T> {
        &self.options
    }

    /// The derivative filter time constant `Tf` in seconds (0 without filter).
    ///
    /// # Examples
    /// ```
    /// use kendali::control::{DerivativeFilter, ParallelGains, Pid, PidOptions};
    /// let o = PidOptions { derivative_filter: DerivativeFilter::TimeConstant(0.02), ..PidOptions::default() };
    /// assert_eq!(Pid::new(ParallelGains { kp: 1.0, ki: 0.0, kd: 0.1 }, o)?.filter_time_constant(), 0.02);
    /// # Ok::<(), kendali::Error>(())
    /// ```
    #[must_use]
    pub fn filter_time_constant(&self) -> T {
        self.filter_time_constant
    }

    /// The integral state: the integral term the next forward-Euler sample will use (for
    /// backward Euler and Tustin, the term before the next increment).
    ///
    /// # Examples
    /// ```
    /// use kendali::control::{ParallelGains, Pid, PidOptions};
    /// let mut pid = Pid::new(ParallelGains { kp: 0.0, ki: 2.0, kd: 0.0 }, PidOptions::default())?;
    /// pid.update(1.0, 0.0, 0.5);
    /// assert_eq!(pid.integral(), 1.0);
    /// # Ok::<(), kendali::Error>(())
    /// ```
    #[must_use]
    pub fn integral(&self) -> T {
        self.integral
    }

    /// The coefficient arrays of the continuous `C(s)` of the feedback part (from `e` with
    /// `b = c = 1`), descending powers (for a [`TransferFunction`](crate::TransferFunction),
    /// `Pid::to_transfer_function` under feature `std`): `((Kp·Tf + Kd)·s² + (Kp + Ki·Tf)·s + Ki) / (Tf·s² + s)`.
    ///
    /// Derivation: `Kp + Ki/s + Kd·s/(Tf·s + 1)` over the common denominator `s·(Tf·s + 1)`.
    ///
    /// # Examples
    /// ```
    /// use kendali::control::{DerivativeFilter, ParallelGains, Pid, PidOptions};
    /// let o = PidOptions { derivative_filter: DerivativeFilter::TimeConstant(0.1), ..PidOptions::default() };
    /// let c = Pid::new(ParallelGains { kp: 2.0_f64, ki: 3.0, kd: 1.0 }, o)?.continuous_coefficients();
    /// assert!((c.numerator[0] - 1.2).abs() < 1e-12 && (c.numerator[1] - 2.3).abs() < 1e-12);
    /// assert_eq!(c.denominator, [0.1, 1.0, 0.0]);
    /// # Ok::<(), kendali::Error>(())
    /// ```
    #[must_use]
    pub fn continuous_coefficients(&self) -> ContinuousCoefficients<T> {
        let g = self.gains;
        let tf = self.filter_time_constant;
        ContinuousCoefficients {
            numerator: [g.kp * tf + g.kd, g.kp + g.ki * tf, g.ki],
            denominator: [tf, T::one(), T::zero()],
        }
    }

    /// The coefficient arrays of the discrete `C(z)` of the chosen discretisation at sample
    /// time `h` (as a transfer function: `Pid::to_discrete_transfer_function`, feature `std`).
    ///
    /// With `I(z) = Ki·h·(g0 + g1·z⁻¹)/(1 − z⁻¹)` — `(g0, g1)` = (0, 1) forward Euler,
    /// (1, 0) backward Euler, (½, ½) Tustin — and `D(z) = (Kd/α)·(1 − z⁻¹)/(1 + p·z⁻¹)`
    /// with `p = β/α` and `(α, β)` = `(Tf, h − Tf)`, `(Tf + h, −Tf)`, `(Tf + h/2, h/2 − Tf)`:
    ///
    /// ```text
    /// n0 = Kp + Ki·h·g0 + Kd/α
    /// n1 = Kp·(p − 1) + Ki·h·(g0·p + g1) − 2·Kd/α
    /// n2 = −Kp·p + Ki·h·g1·p + Kd/α
    /// den = [1, p − 1, −p]
    /// ```
    /// (`p = 0`, `Kd/α = 0` when `Kd = 0`).
    ///
    /// # Errors
    /// [`Error::InvalidParameter`] when `h` is not finite and positive.
    ///
    /// # Examples
    /// ```
    /// use kendali::control::{PidDiscretization, ParallelGains, Pid, PidOptions};
    /// let o = PidOptions { discretization: PidDiscretization::Tustin, ..PidOptions::default() };
    /// let c = Pid::new(ParallelGains { kp: 0.0_f64, ki: 1.0, kd: 0.0 }, o)?.discrete_coefficients(0.2)?;
    /// assert!((c.numerator[0] - 0.1).abs() < 1e-12 && (c.numerator[1] - 0.1).abs() < 1e-12);
    /// # Ok::<(), kendali::Error>(())
    /// ```
    pub fn discrete_coefficients(&self, sample_time: T) -> Result<DiscreteCoefficients<T>> {
        let h = sample_time;
        if !h.is_finite() || h <= T::zero() {
            return Err(invalid("sample_time", h, "must be finite and > 0"));
        }
        let g = self.gains;
        let tf = self.filter_time_constant;
        let zero = T::zero();
        let one = T::one();
        let half: T = constant(0.5);
        let two: T = constant(2.0);
        let (g0, g1) = match self.options.discretization {
            PidDiscretization::ForwardEuler => (zero, one),
            PidDiscretization::BackwardEuler => (one, zero),
            PidDiscretization::Tustin => (half, half),
        };
        let (p, kd_a) = if g.kd == zero {
            (zero, zero)
        } else {
            let (alpha, beta) = match self.options.discretization {
                PidDiscretization::ForwardEuler => (tf, h - tf),
                PidDiscretization::BackwardEuler => (tf + h, -tf),
                PidDiscretization::Tustin => (tf + h * half, h * half - tf),
            };
            (beta / alpha, g.kd / alpha)
        };
        let kih = g.ki * h;
        Ok(DiscreteCoefficients {
            numerator: [
                g.kp + kih * g0 + kd_a,
                g.kp * (p - one) + kih * (g0 * p + g1) - two * kd_a,
                -g.kp * p + kih * g1 * p + kd_a,
            ],
            denominator: [one, p - one, -p],
            sample_time: h,
        })
    }
}

/// "Kp = 2.00000, Ki = 3.00000, Kd = 0.500000" (`Ki` in 1/s and `Kd` in s times the units
/// of `Kp`; numbers by the crate's rule: 6 significant digits, scientific outside 1e-4..1e6).
///
/// # Examples
/// ```
/// use kendali::control::ParallelGains;
/// let g = ParallelGains { kp: 2.0, ki: 3.0, kd: 0.5 };
/// assert_eq!(g.to_string(), "Kp = 2.00000, Ki = 3.00000, Kd = 0.500000");
/// ```
impl<T: Float> core::fmt::Display for ParallelGains<T> {
    fn fmt(&self, f: &mut core::fmt::Formatter<'_>) -> core::fmt::Result {
        use crate::format::Num;
        write!(
            f,
            "Kp = {}, Ki = {}, Kd = {}",
            Num(to_f64(self.kp)),
            Num(to_f64(self.ki)),
            Num(to_f64(self.kd))
        )
    }
}

/// "Kp = 2.00000, Ti = 0.500000 s, Td = 0.100000 s" (`Ti = ∞` for no integral action).
///
/// # Examples
/// ```
/// use kendali::control::StandardGains;
/// let g = StandardGains { kp: 2.0, ti: f64::INFINITY, td: 0.1 };
/// assert_eq!(g.to_string(), "Kp = 2.00000, Ti = ∞ s, Td = 0.100000 s");
/// ```
impl<T: Float> core::fmt::Display for StandardGains<T> {
    fn fmt(&self, f: &mut core::fmt::Formatter<'_>) -> core::fmt::Result {
        use crate::format::Num;
        write!(
            f,
            "Kp = {}, Ti = {} s, Td = {} s",
            Num(to_f64(self.kp)),
            Num(to_f64(self.ti)),
            Num(to_f64(self.td))
        )
    }
}

/// "Kp' = 2.00000, Ti' = 0.500000 s, Td' = 0.100000 s" (primes: the series form's gains).
///
/// # Examples
/// ```
/// use kendali::control::SeriesGains;
/// let g = SeriesGains { kp: 1.0, ti: 2.0, td: 0.5 };
/// assert_eq!(g.to_string(), "Kp' = 1.00000, Ti' = 2.00000 s, Td' = 0.500000 s");
/// ```
impl<T: Float> core::fmt::Display for SeriesGains<T> {
    fn fmt(&self, f: &mut core::fmt::Formatter<'_>) -> core::fmt::Result {
        use crate::format::Num;
        write!(
            f,
            "Kp' = {}, Ti' = {} s, Td' = {} s",
            Num(to_f64(self.kp)),
            Num(to_f64(self.ti)),
            Num(to_f64(self.td))
        )
    }
}

/// `setpoint[0]`, `measurement[0]` → `output[0]`.
///
/// # Panics
/// When a slice is empty.
impl<T: Float> Controller<T> for Pid<T> {
    #[track_caller]
    fn update(&mut self, setpoint: &[T], measurement: &[T], dt: T, output: &mut [T]) {
        output[0] = Pid::update(self, setpoint[0], measurement[0], dt).output;
    }

    fn reset(&mut self) {
        Pid::reset(self);
    }
}

/// # Analysis with transfer functions (feature `std`)
#[cfg(feature = "std")]
#[cfg_attr(docsrs, doc(cfg(feature = "std")))]
impl Pid<f64> {
    /// The continuous controller C(s) from error to output as a [`TransferFunction`](crate::TransferFunction)
    /// (set-point weights b = c = 1, no limits): see [`Pid::continuous_coefficients`]. With the
    /// default options the derivative is filtered (`Tf = Td/10`), so C(s) is proper; only
    /// with [`DerivativeFilter::None`] and Kd ≠ 0 is it
    /// the ideal, improper (Kd·s² + Kp·s + Ki)/s.
    ///
    /// # Errors
    /// None in practice (the gains were validated on construction).
    ///
    /// # Examples
    /// ```
    /// use kendali::control::{DerivativeFilter, ParallelGains, Pid, PidOptions};
    /// use kendali::TransferFunction;
    /// let o = PidOptions { derivative_filter: DerivativeFilter::None, ..PidOptions::default() };
    /// let c = Pid::new(ParallelGains { kp: 2.0, ki: 3.0, kd: 1.0 }, o)?.to_transfer_function()?;
    /// assert_eq!(c, TransferFunction::new(&[1.0, 2.0, 3.0], &[1.0, 0.0])?);
    /// # Ok::<(), kendali::Error>(())
    /// ```
    pub fn to_transfer_function(&self) -> Result<crate::TransferFunction> {
        let c = self.continuous_coefficients();
        crate::TransferFunction::new(&c.numerator, &c.denominator)
    }

    /// The discrete controller C(z) at sample time `h` seconds, for the chosen discretisation:
    /// see [`Pid::discrete_coefficients`].
    ///
    /// # Errors
    /// [`Error::InvalidParameter`] when `h` is not finite and positive.
    pub fn to_discrete_transfer_function(&self, h: f64) -> Result<crate::TransferFunction> {
        let c = self.discrete_coefficients(h)?;
        crate::TransferFunction::new_discrete(&c.numerator, &c.denominator, h)
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn series_round_trip() {
        let s = StandardGains {
            kp: 3.0,
            ti: 5.0,
            td: 0.7,
        };
        let back = s.try_to_series().unwrap().to_standard();
        assert!((back.kp - 3.0).abs() < 1e-12);
        assert!((back.ti - 5.0).abs() < 1e-12);
        assert!((back.td - 0.7).abs() < 1e-12);
    }

    #[test]
    fn invalid_options_are_rejected() {
        let g = ParallelGains {
            kp: 1.0,
            ki: 1.0,
            kd: 0.0,
        };
        let o = PidOptions {
            output_min: 1.0,
            output_max: 0.0,
            ..PidOptions::default()
        };
        assert!(Pid::new(g, o).is_err());
        let o = PidOptions {
            anti_windup: AntiWindup::BackCalculation { tracking_time: 0.0 },
            ..PidOptions::default()
        };
        assert!(Pid::new(g, o).is_err());
        let kd0 = ParallelGains {
            kp: 0.0,
            ki: 0.0,
            kd: 1.0,
        };
        assert!(matches!(
            Pid::new(kd0, PidOptions::default()),
            Err(Error::MethodNotApplicable { .. })
        ));
    }

    #[test]
    fn first_sample_has_no_derivative_kick() {
        let g = ParallelGains {
            kp: 0.0,
            ki: 0.0,
            kd: 1.0,
        };
        let o = PidOptions {
            derivative_filter: DerivativeFilter::TimeConstant(0.1),
            ..PidOptions::default()
        };
        let mut pid = Pid::new(g, o).unwrap();
        assert_eq!(pid.update(0.0, 5.0, 0.01).derivative, 0.0);
        // the second sample sees the change of measurement
        assert!(pid.update(0.0, 4.0, 0.01).derivative > 0.0);
    }
}
