//! Sliding-mode control on the surface `s = ė + λ·e (+ λᵢ·∫e)` and the sliding-PID of study 3.
//!
//! # Sliding mode
//! With `e = r − y` and its rate `ė` (measured, or the backward difference
//! `(e_k − e_{k−1})/h`, 0 on the first sample), [`SlidingMode`] computes
//!
//! ```text
//! σ_k = σ_{k−1} + h·e_k                      (only when λᵢ ≠ 0)
//! s_k = ė_k + λ·e_k + λᵢ·σ_k
//! u_k = sat_[u_min, u_max]( k·s_k + ρ·ψ(s_k) )
//! ```
//!
//! where `ψ` is the [`SwitchingFunction`]: `sign(s)` (ideal sliding mode, chatters),
//! `sat(s/φ)` (boundary layer of width φ: no chattering, the error stays within a band of
//! order φ), or `tanh(s/φ)` (smooth). The integral `σ` is not advanced while the output is
//! limited in the direction the increment would push (conditional integration).
//!
//! # Sliding-PID (study 3)
//! The study replaces the PID's integral channel by a sliding-mode term with surface
//! constant `a`, without stating the law. [`SlidingPid`] uses
//!
//! ```text
//! s_k = ė_k + a·e_k
//! I_k = I_{k−1} + Ki·h·ψ(s_k)                 (backward Euler; conditional integration)
//! u_k = sat_[u_min, u_max]( Kp·e_k + I_k + Kd·ė_k )
//! ```
//!
//! i.e. the integrator integrates the switching function of the surface instead of the error;
//! its rate is bounded by `|Ki|`, so the integral term is continuous even with `sign`, and the
//! steady state has `s = 0`, hence `e → 0` along `ė = −a·e`.
//!
//! # Examples
//! ```
//! use kendali::control::{SlidingMode, SlidingModeOptions, SwitchingFunction};
//! let mut smc = SlidingMode::new(SlidingModeOptions {
//!     surface_slope: 2.0,
//!     switching_gain: 1.0,
//!     switching: SwitchingFunction::Saturation { boundary_layer: 0.5 },
//!     ..SlidingModeOptions::default()
//! })?;
//! let out = smc.update_with_rates(1.0, 0.0, 0.0, 0.0, 0.01); // e = 1, ė = 0 → s = 2
//! assert_eq!((out.surface, out.output), (2.0, 1.0));
//! # Ok::<(), kendali::Error>(())
//! ```

use num_traits::Float;

use super::{check_limits, clamp, to_f64, Controller};
use crate::error::{Error, Result};

/// The switching function `ψ(s)` of a sliding-mode law.
///
/// # Examples
/// ```
/// use kendali::control::SwitchingFunction;
/// assert_eq!(SwitchingFunction::Sign.evaluate(-0.1), -1.0);
/// assert_eq!(SwitchingFunction::Saturation { boundary_layer: 0.5 }.evaluate(0.25), 0.5);
/// assert!((SwitchingFunction::Tanh { boundary_layer: 1.0 }.evaluate(1.0) - 1.0f64.tanh()).abs() < 1e-15);
/// ```
#[derive(Debug, Clone, Copy, PartialEq)]
#[cfg_attr(feature = "serde", derive(serde::Serialize, serde::Deserialize))]
pub enum SwitchingFunction<T> {
    /// `sign(s)` (0 at `s = 0`).
    Sign,
    /// `sat(s/φ) = clamp(s/φ, −1, 1)`, boundary layer `φ > 0`.
    Saturation {
        /// Boundary-layer width `φ`.
        boundary_layer: T,
    },
    /// `tanh(s/φ)`, `φ > 0`.
    Tanh {
        /// Boundary-layer width `φ`.
        boundary_layer: T,
    },
}

impl<T: Float> SwitchingFunction<T> {
    /// Evaluates `ψ(s)`; the result lies in `[−1, 1]`.
    ///
    /// # Examples
    /// ```
    /// use kendali::control::SwitchingFunction;
    /// assert_eq!(SwitchingFunction::Saturation { boundary_layer: 0.1 }.evaluate(3.0), 1.0);
    /// ```
    #[must_use]
    pub fn evaluate(&self, s: T) -> T {
        match *self {
            SwitchingFunction::Sign => {
                if s > T::zero() {
                    T::one()
                } else if s < T::zero() {
                    -T::one()
                } else {
                    T::zero()
                }
            }
            SwitchingFunction::Saturation { boundary_layer } => {
                clamp(s / boundary_layer, -T::one(), T::one())
            }
            SwitchingFunction::Tanh { boundary_layer } => (s / boundary_layer).tanh(),
        }
    }

    fn validate(&self) -> Result<()> {
        match *self {
            SwitchingFunction::Sign => Ok(()),
            SwitchingFunction::Saturation { boundary_layer }
            | SwitchingFunction::Tanh { boundary_layer } => {
                if boundary_layer.is_finite() && boundary_layer > T::zero() {
                    Ok(())
                } else {
                    Err(Error::InvalidParameter {
                        name: "boundary_layer",
                        value: to_f64(boundary_layer),
                        reason: "must be finite and > 0",
                    })
                }
            }
        }
    }
}

fn finite<T: Float>(name: &'static str, v: T) -> Result<()> {
    if v.is_finite() {
        Ok(())
    } else {
        Err(Error::InvalidParameter {
            name,
            value: to_f64(v),
            reason: "must be finite",
        })
    }
}

/// Options of a [`SlidingMode`] controller.
///
/// # Examples
/// ```
/// use kendali::control::{SlidingModeOptions, SwitchingFunction};
/// let o = SlidingModeOptions::<f64>::default();
/// assert_eq!(o.switching, SwitchingFunction::Sign);
/// assert_eq!((o.surface_slope, o.integral_weight), (1.0, 0.0));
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
pub struct SlidingModeOptions<T> {
    /// Surface slope `λ` (1/s), default 1.
    pub surface_slope: T,
    /// Weight `λᵢ` of the integral term in the surface (1/s²), default 0 (no integral).
    pub integral_weight: T,
    /// Switching gain `ρ ≥ 0`, default 1.
    pub switching_gain: T,
    /// Linear gain `k ≥ 0` on `s`, default 0.
    pub linear_gain: T,
    /// Switching function, default [`SwitchingFunction::Sign`].
    pub switching: SwitchingFunction<T>,
    /// Lower output limit, default `−∞`.
    #[cfg_attr(feature = "serde", serde(with = "crate::serde_impls::float"))]
    pub output_min: T,
    /// Upper output limit, default `+∞`.
    #[cfg_attr(feature = "serde", serde(with = "crate::serde_impls::float"))]
    pub output_max: T,
}

impl<T: Float> Default for SlidingModeOptions<T> {
    fn default() -> Self {
        Self {
            surface_slope: T::one(),
            integral_weight: T::zero(),
            switching_gain: T::one(),
            linear_gain: T::zero(),
            switching: SwitchingFunction::Sign,
            output_min: T::neg_infinity(),
            output_max: T::infinity(),
        }
    }
}

/// One sample of a sliding-mode controller.
///
/// # Examples
/// ```
/// use kendali::control::SlidingModeOutput;
/// let o = SlidingModeOutput { output: 1.0, surface: 0.5 };
/// assert_eq!(o.surface, 0.5);
/// ```
#[derive(Debug, Clone, Copy, PartialEq)]
#[cfg_attr(feature = "serde", derive(serde::Serialize, serde::Deserialize))]
pub struct SlidingModeOutput<T> {
    /// The limited output `u_k`.
    pub output: T,
    /// The surface value `s_k`.
    pub surface: T,
}

/// Shared error-rate memory: backward difference of `e`.
#[derive(Debug, Clone, Copy, PartialEq)]
struct RateMemory<T> {
    previous_error: T,
    started: bool,
}

impl<T: Float> RateMemory<T> {
    fn new() -> Self {
        Self {
            previous_error: T::zero(),
            started: false,
        }
    }
    fn rate(&mut self, e: T, h: T) -> T {
        let r = if self.started {
            (e - self.previous_error) / h
        } else {
            T::zero()
        };
        self.previous_error = e;
        self.started = true;
        r
    }
}

fn usable<T: Float>(values: &[T], dt: T) -> bool {
    dt.is_finite() && dt > T::zero() && values.iter().all(|v| v.is_finite())
}

/// A sliding-mode controller; see the [module documentation](self) for the law.
///
/// # Examples
/// ```
/// use kendali::control::{SlidingMode, SlidingModeOptions};
/// let mut smc = SlidingMode::new(SlidingModeOptions::default())?; // sign, ρ = 1
/// assert_eq!(smc.update(1.0, 0.0, 0.01).output, 1.0);
/// # Ok::<(), kendali::Error>(())
/// ```
#[derive(Debug, Clone, PartialEq)]
pub struct SlidingMode<T> {
    options: SlidingModeOptions<T>,
    integral: T,
    rate: RateMemory<T>,
    last: SlidingModeOutput<T>,
}

/// # Construction
impl<T: Float> SlidingMode<T> {
    /// Builds the controller, checking the options.
    ///
    /// # Errors
    /// [`Error::InvalidParameter`] for a non-finite value, `ρ < 0`, `k < 0`, `φ ≤ 0`, or
    /// `output_max < output_min`.
    ///
    /// # Examples
    /// ```
    /// use kendali::control::{SlidingMode, SlidingModeOptions};
    /// let o = SlidingModeOptions { switching_gain: -1.0, ..SlidingModeOptions::default() };
    /// assert!(SlidingMode::new(o).is_err());
    /// ```
    pub fn new(options: SlidingModeOptions<T>) -> Result<Self> {
        finite("surface_slope", options.surface_slope)?;
        finite("integral_weight", options.integral_weight)?;
        for (name, v) in [
            ("switching_gain", options.switching_gain),
            ("linear_gain", options.linear_gain),
        ] {
            if !v.is_finite() || v < T::zero() {
                return Err(Error::InvalidParameter {
                    name,
                    value: to_f64(v),
                    reason: "must be finite and >= 0",
                });
            }
        }
        options.switching.validate()?;
        check_limits(options.output_min, options.output_max)?;
        Ok(Self {
            options,
            integral: T::zero(),
            rate: RateMemory::new(),
            last: SlidingModeOutput {
                output: T::zero(),
                surface: T::zero(),
            },
        })
    }
}

/// # Operation
impl<T: Float> SlidingMode<T> {
    /// One sample with `ė` from the backward difference of `e` (0 on the first sample).
    /// Non-finite inputs or `dt ≤ 0` are ignored (previous output returned).
    ///
    /// # Examples
    /// ```
    /// use kendali::control::{SlidingMode, SlidingModeOptions};
    /// let mut smc = SlidingMode::new(SlidingModeOptions::<f64>::default())?;
    /// smc.update(1.0, 0.0, 0.1);
    /// let o = smc.update(1.0, 0.5, 0.1); // e = 0.5, ė = −5, s = −4.5
    /// assert!((o.surface + 4.5).abs() < 1e-12 && o.output == -1.0);
    /// # Ok::<(), kendali::Error>(())
    /// ```
    pub fn update(&mut self, setpoint: T, measurement: T, dt: T) -> SlidingModeOutput<T> {
        if !usable(&[setpoint, measurement], dt) {
            return self.last;
        }
        let e = setpoint - measurement;
        let e_rate = self.rate.rate(e, dt);
        self.step(e, e_rate, dt)
    }

    /// One sample with measured rates: `ė = ṙ − ẏ`.
    ///
    /// # Examples
    /// ```
    /// use kendali::control::{SlidingMode, SlidingModeOptions};
    /// let mut smc = SlidingMode::new(SlidingModeOptions::default())?;
    /// assert_eq!(smc.update_with_rates(0.0, 0.0, 0.0, 2.0, 0.1).surface, -2.0);
    /// # Ok::<(), kendali::Error>(())
    /// ```
    pub fn update_with_rates(
        &mut self,
        setpoint: T,
        measurement: T,
        setpoint_rate: T,
        measurement_rate: T,
        dt: T,
    ) -> SlidingModeOutput<T> {
        if !usable(
            &[setpoint, measurement, setpoint_rate, measurement_rate],
            dt,
        ) {
            return self.last;
        }
        let e = setpoint - measurement;
        self.rate.previous_error = e;
        self.rate.started = true;
        self.step(e, setpoint_rate - measurement_rate, dt)
    }

    fn step(&mut self, e: T, e_rate: T, h: T) -> SlidingModeOutput<T> {
        let o = &self.options;
        let zero = T::zero();
        let increment = h * e;
        let mut sigma = self.integral;
        if o.integral_weight != zero {
            sigma = sigma + increment;
        }
        let surface_of = |sigma: T| e_rate + o.surface_slope * e + o.integral_weight * sigma;
        let law = |s: T| o.linear_gain * s + o.switching_gain * o.switching.evaluate(s);
        let mut s = surface_of(sigma);
        let mut v = law(s);
        let inc_effect = o.integral_weight * increment;
        if o.integral_weight != zero
            && ((v > o.output_max && inc_effect > zero) || (v < o.output_min && inc_effect < zero))
        {
            sigma = self.integral;
            s = surface_of(sigma);
            v = law(s);
        }
        self.integral = sigma;
        self.last = SlidingModeOutput {
            output: clamp(v, o.output_min, o.output_max),
            surface: s,
        };
        self.last
    }

    /// Returns to the state right after construction.
    ///
    /// # Examples
    /// ```
    /// use kendali::control::{SlidingMode, SlidingModeOptions};
    /// let mut smc = SlidingMode::new(SlidingModeOptions::default())?;
    /// smc.update(1.0, 0.0, 0.1);
    /// smc.reset();
    /// assert_eq!(smc.update(1.0, 0.0, 0.1).surface, 1.0); // no rate memory
    /// # Ok::<(), kendali::Error>(())
    /// ```
    pub fn reset(&mut self) {
        self.integral = T::zero();
        self.rate = RateMemory::new();
        self.last = SlidingModeOutput {
            output: T::zero(),
            surface: T::zero(),
        };
    }

    /// The options given at construction.
    ///
    /// # Examples
    /// ```
    /// use kendali::control::{SlidingMode, SlidingModeOptions};
    /// let smc = SlidingMode::new(SlidingModeOptions::<f32>::default())?;
    /// assert_eq!(smc.options().switching_gain, 1.0);
    /// # Ok::<(), kendali::Error>(())
    /// ```
    #[must_use]
    pub fn options(&self) -> &SlidingModeOptions<T> {
        &self.options
    }
}

/// `measurement = [y]` (rate by backward difference) or `[y, ẏ]` (measured rate, with
/// `ṙ = setpoint[1]` when given, else 0).
///
/// # Panics
/// When `setpoint`, `measurement` or `output` is empty.
impl<T: Float> Controller<T> for SlidingMode<T> {
    #[track_caller]
    fn update(&mut self, setpoint: &[T], measurement: &[T], dt: T, output: &mut [T]) {
        output[0] = if measurement.len() >= 2 {
            let r_rate = setpoint.get(1).copied().unwrap_or_else(T::zero);
            self.update_with_rates(setpoint[0], measurement[0], r_rate, measurement[1], dt)
                .output
        } else {
            SlidingMode::update(self, setpoint[0], measurement[0], dt).output
        };
    }

    fn reset(&mut self) {
        SlidingMode::reset(self);
    }
}

/// Options of a [`SlidingPid`].
///
/// # Examples
/// ```
/// use kendali::control::SlidingPidOptions;
/// let o = SlidingPidOptions::<f64>::default();
/// assert_eq!((o.kp, o.ki, o.kd, o.surface_constant), (1.0, 0.0, 0.0, 0.5));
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
pub struct SlidingPidOptions<T> {
    /// Proportional gain `Kp`, default 1.
    pub kp: T,
    /// Gain `Ki` of the sliding-mode integral channel (output units per second), default 0.
    pub ki: T,
    /// Derivative gain `Kd` (s), default 0.
    pub kd: T,
    /// Surface constant `a` in `s = ė + a·e` (1/s), default 0.5.
    pub surface_constant: T,
    /// Switching function, default [`SwitchingFunction::Sign`].
    pub switching: SwitchingFunction<T>,
    /// Lower output limit, default `−∞`.
    #[cfg_attr(feature = "serde", serde(with = "crate::serde_impls::float"))]
    pub output_min: T,
    /// Upper output limit, default `+∞`.
    #[cfg_attr(feature = "serde", serde(with = "crate::serde_impls::float"))]
    pub output_max: T,
}

impl<T: Float> Default for SlidingPidOptions<T> {
    fn default() -> Self {
        Self {
            kp: T::one(),
            ki: T::zero(),
            kd: T::zero(),
            surface_constant: num_traits::cast(0.5).unwrap_or_else(T::nan),
            switching: SwitchingFunction::Sign,
            output_min: T::neg_infinity(),
            output_max: T::infinity(),
        }
    }
}

/// The sliding-PID of study 3: PID whose integral channel integrates `ψ(ė + a·e)`; see the
/// [module documentation](self) for the exact law.
///
/// # Examples
/// ```
/// use kendali::control::{SlidingPid, SlidingPidOptions};
/// let mut c = SlidingPid::new(SlidingPidOptions { kp: 2.0, ki: 10.0, ..SlidingPidOptions::default() })?;
/// let o = c.update(1.0, 0.0, 0.1); // s = 0.5 > 0 → I = 10·0.1·1 = 1
/// assert_eq!(o.output, 3.0);
/// # Ok::<(), kendali::Error>(())
/// ```
#[derive(Debug, Clone, PartialEq)]
pub struct SlidingPid<T> {
    options: SlidingPidOptions<T>,
    integral: T,
    rate: RateMemory<T>,
    last: SlidingModeOutput<T>,
}

impl<T: Float> SlidingPid<T> {
    /// Builds the controller, checking the options.
    ///
    /// # Errors
    /// [`Error::InvalidParameter`] for a non-finite gain or surface constant, `φ ≤ 0`, or
    /// `output_max < output_min`.
    ///
    /// # Examples
    /// ```
    /// use kendali::control::{SlidingPid, SlidingPidOptions};
    /// let o = SlidingPidOptions { surface_constant: f64::NAN, ..SlidingPidOptions::default() };
    /// assert!(SlidingPid::new(o).is_err());
    /// ```
    pub fn new(options: SlidingPidOptions<T>) -> Result<Self> {
        finite("kp", options.kp)?;
        finite("ki", options.ki)?;
        finite("kd", options.kd)?;
        finite("surface_constant", options.surface_constant)?;
        options.switching.validate()?;
        check_limits(options.output_min, options.output_max)?;
        Ok(Self {
            options,
            integral: T::zero(),
            rate: RateMemory::new(),
            last: SlidingModeOutput {
                output: T::zero(),
                surface: T::zero(),
            },
        })
    }

    /// One sample with `ė` from the backward difference of `e` (0 on the first sample).
    /// Non-finite inputs or `dt ≤ 0` are ignored (previous output returned).
    ///
    /// # Examples
    /// ```
    /// use kendali::control::{SlidingPid, SlidingPidOptions};
    /// let mut c = SlidingPid::new(SlidingPidOptions::<f64>::default())?;
    /// assert_eq!(c.update(1.0, 0.0, 0.1).output, 1.0); // Kp·e
    /// # Ok::<(), kendali::Error>(())
    /// ```
    pub fn update(&mut self, setpoint: T, measurement: T, dt: T) -> SlidingModeOutput<T> {
        if !usable(&[setpoint, measurement], dt) {
            return self.last;
        }
        let e = setpoint - measurement;
        let e_rate = self.rate.rate(e, dt);
        self.step(e, e_rate, dt)
    }

    /// One sample with measured rates: `ė = ṙ − ẏ`.
    ///
    /// # Examples
    /// ```
    /// use kendali::control::{SlidingPid, SlidingPidOptions};
    /// let mut c = SlidingPid::new(SlidingPidOptions { kd: 1.0, ..SlidingPidOptions::default() })?;
    /// assert_eq!(c.update_with_rates(0.0, 0.0, 0.0, 1.0, 0.1).output, -1.0); // Kd·ė
    /// # Ok::<(), kendali::Error>(())
    /// ```
    pub fn update_with_rates(
        &mut self,
        setpoint: T,
        measurement: T,
        setpoint_rate: T,
        measurement_rate: T,
        dt: T,
    ) -> SlidingModeOutput<T> {
        if !usable(
            &[setpoint, measurement, setpoint_rate, measurement_rate],
            dt,
        ) {
            return self.last;
        }
        let e = setpoint - measurement;
        self.rate.previous_error = e;
        self.rate.started = true;
        self.step(e, setpoint_rate - measurement_rate, dt)
    }

    fn step(&mut self, e: T, e_rate: T, h: T) -> SlidingModeOutput<T> {
        let o = &self.options;
        let zero = T::zero();
        let s = e_rate + o.surface_constant * e;
        let increment = o.ki * h * o.switching.evaluate(s);
        let base = o.kp * e + o.kd * e_rate;
        let mut i = self.integral + increment;
        let mut v = base + i;
        if (v > o.output_max && increment > zero) || (v < o.output_min && increment < zero) {
            i = self.integral;
            v = base + i;
        }
        self.integral = i;
        self.last = SlidingModeOutput {
            output: clamp(v, o.output_min, o.output_max),
            surface: s,
        };
        self.last
    }

    /// Returns to the state right after construction.
    ///
    /// # Examples
    /// ```
    /// use kendali::control::{SlidingPid, SlidingPidOptions};
    /// let mut c = SlidingPid::new(SlidingPidOptions { ki: 1.0, ..SlidingPidOptions::default() })?;
    /// c.update(1.0, 0.0, 1.0);
    /// c.reset();
    /// assert_eq!(c.integral(), 0.0);
    /// # Ok::<(), kendali::Error>(())
    /// ```
    pub fn reset(&mut self) {
        self.integral = T::zero();
        self.rate = RateMemory::new();
        self.last = SlidingModeOutput {
            output: T::zero(),
            surface: T::zero(),
        };
    }

    /// The integral-channel state `I`.
    ///
    /// # Examples
    /// ```
    /// use kendali::control::{SlidingPid, SlidingPidOptions};
    /// let mut c = SlidingPid::new(SlidingPidOptions { ki: 2.0, ..SlidingPidOptions::default() })?;
    /// c.update(-1.0, 0.0, 0.5);
    /// assert_eq!(c.integral(), -1.0);
    /// # Ok::<(), kendali::Error>(())
    /// ```
    #[must_use]
    pub fn integral(&self) -> T {
        self.integral
    }

    /// The options given at construction.
    ///
    /// # Examples
    /// ```
    /// use kendali::control::{SlidingPid, SlidingPidOptions};
    /// let c = SlidingPid::new(SlidingPidOptions::<f64>::default())?;
    /// assert_eq!(c.options().surface_constant, 0.5);
    /// # Ok::<(), kendali::Error>(())
    /// ```
    #[must_use]
    pub fn options(&self) -> &SlidingPidOptions<T> {
        &self.options
    }
}

/// Same slice convention as [`SlidingMode`]'s implementation.
///
/// # Panics
/// When `setpoint`, `measurement` or `output` is empty.
impl<T: Float> Controller<T> for SlidingPid<T> {
    #[track_caller]
    fn update(&mut self, setpoint: &[T], measurement: &[T], dt: T, output: &mut [T]) {
        output[0] = if measurement.len() >= 2 {
            let r_rate = setpoint.get(1).copied().unwrap_or_else(T::zero);
            self.update_with_rates(setpoint[0], measurement[0], r_rate, measurement[1], dt)
                .output
        } else {
            SlidingPid::update(self, setpoint[0], measurement[0], dt).output
        };
    }

    fn reset(&mut self) {
        SlidingPid::reset(self);
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn switching_functions_are_bounded() {
        for s in [-10.0, -0.01, 0.0, 0.01, 10.0] {
            for f in [
                SwitchingFunction::Sign,
                SwitchingFunction::Saturation {
                    boundary_layer: 0.1,
                },
                SwitchingFunction::Tanh {
                    boundary_layer: 0.1,
                },
            ] {
                assert!(f.evaluate(s).abs() <= 1.0);
            }
        }
    }

    #[test]
    fn integral_surface_accumulates() {
        let o = SlidingModeOptions {
            integral_weight: 1.0,
            switching_gain: 0.0,
            linear_gain: 1.0,
            ..SlidingModeOptions::default()
        };
        let mut c = SlidingMode::new(o).unwrap();
        c.update_with_rates(1.0, 0.0, 0.0, 0.0, 0.5);
        let out = c.update_with_rates(1.0, 0.0, 0.0, 0.0, 0.5);
        assert!((out.surface - 2.0).abs() < 1e-12); // λe + λi·σ = 1 + 1
    }
}
