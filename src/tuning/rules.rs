//! Classic PID tuning rules from a process model or an ultimate-gain experiment.
//!
//! Every rule returns a [`Tuning`]: the gains in **standard form** `Kp·(1 + 1/(Ti·s) + Td·s)`
//! (with `Ti = +∞` for no integral action), the [`ControllerType`], the rule's name and its
//! source; [`Tuning::ki`], [`Tuning::kd`] and [`Tuning::to_parallel`] give the parallel form
//! `Ki = Kp/Ti`, `Kd = Kp·Td`.
//!
//! The model is the first-order-plus-dead-time (FOPDT) process
//! `G(s) = K·e^(−L·s)/(T·s + 1)` in [`FopdtParameters`], with the normalised dead time
//! `a = K·L/T` of the reaction-curve rules; the closed-loop rules take the ultimate gain `Ku`
//! and period `Tu` in [`UltimateParameters`]. All times are in seconds. The arguments are
//! named structs so a call reads like the table: `dead_time: 0.33, time_constant: 0.22`.
//!
//! | rule | function | types | source |
//! |---|---|---|---|
//! | Ziegler-Nichols step response | [`ziegler_nichols_open_loop`] | P, PI, PID | Ziegler & Nichols 1942 |
//! | same, process gain omitted (study 4) | [`ziegler_nichols_open_loop_without_gain`] | P, PI, PID | the study's table |
//! | Ziegler-Nichols ultimate gain | [`ziegler_nichols_closed_loop`] | P, PI, PID | Ziegler & Nichols 1942 |
//! | Chien-Hrones-Reswick, 4 variants | [`chien_hrones_reswick`] | P, PI, PID | CHR 1952; Åström & Hägglund 1995 Tables 4.4, 4.5 |
//! | Cohen-Coon | [`cohen_coon`] | P, PI, PID | Cohen & Coon 1953 |
//! | AMIGO | [`amigo`] | PI, PID | Åström & Hägglund 2004, 2006 |
//! | Skogestad SIMC | [`simc_pi`], [`simc_pid`] (SOPDT) | PI, PID | Skogestad 2003 |
//! | SIMC, integrating processes | [`simc_pi_integrating`] (IPDT), [`simc_pid_integrating`] (integrator plus lag) | PI, PID | Skogestad 2003, Table 1 |
//! | IMC (λ) | [`imc`] | PI, PID | Rivera, Morari & Skogestad 1986 |
//! | Tyreus-Luyben | [`tyreus_luyben`] | PI, PID | Tyreus & Luyben 1992 |
//!
//! # Errors
//! Every rule returns [`Error::InvalidParameter`] for a process gain `K = 0` or non-finite,
//! a dead time `L ≤ 0`, a time constant `T ≤ 0`, `Ku = 0`, `Tu ≤ 0` or any non-finite
//! value, and [`Error::MethodNotApplicable`] for a controller type the rule does not define.
//!
//! # Examples
//! ```
//! use kendali::tuning::{chien_hrones_reswick, ChrOvershoot, ChrResponse, ControllerType, FopdtParameters};
//! let model = FopdtParameters { gain: 6.326, dead_time: 0.33, time_constant: 0.22 };
//! let t = chien_hrones_reswick(ControllerType::Pid, ChrResponse::LoadDisturbance, ChrOvershoot::Zero, &model)?;
//! assert!((t.kp() - 0.95 / 9.489).abs() < 1e-4);
//! assert_eq!(t.rule(), "Chien-Hrones-Reswick, load disturbance, 0 % overshoot");
//! # Ok::<(), kendali::Error>(())
//! ```

use crate::control::{ParallelGains, StandardGains};
use crate::error::{Error, Result};

/// Which terms a tuning rule is asked for.
///
/// # Examples
/// ```
/// use kendali::tuning::ControllerType;
/// assert_ne!(ControllerType::Pi, ControllerType::Pid);
/// ```
#[derive(Debug, Clone, Copy, PartialEq, Eq, Hash)]
#[cfg_attr(feature = "serde", derive(serde::Serialize, serde::Deserialize))]
pub enum ControllerType {
    /// Proportional only.
    P,
    /// Proportional-integral.
    Pi,
    /// Proportional-integral-derivative.
    Pid,
}

/// "P", "PI" or "PID".
///
/// # Examples
/// ```
/// assert_eq!(kendali::tuning::ControllerType::Pid.to_string(), "PID");
/// ```
impl core::fmt::Display for ControllerType {
    fn fmt(&self, f: &mut core::fmt::Formatter<'_>) -> core::fmt::Result {
        f.write_str(match self {
            ControllerType::P => "P",
            ControllerType::Pi => "PI",
            ControllerType::Pid => "PID",
        })
    }
}

/// Gains produced by a tuning rule, in standard form, with the rule's name and source.
///
/// # Examples
/// ```
/// use kendali::tuning::{ziegler_nichols_closed_loop, ControllerType, UltimateParameters};
/// let t = ziegler_nichols_closed_loop(ControllerType::Pid, &UltimateParameters { ultimate_gain: 10.0, ultimate_period: 2.0 })?;
/// assert_eq!((t.kp(), t.ti(), t.td()), (6.0, 1.0, 0.25));
/// assert_eq!((t.ki(), t.kd()), (6.0, 1.5));
/// assert!(t.source().contains("Ziegler"));
/// # Ok::<(), kendali::Error>(())
/// ```
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Tuning {
    controller: ControllerType,
    kp: f64,
    ti: f64,
    td: f64,
    rule: &'static str,
    source: &'static str,
}

/// "PID by `rule`: Kp = …, Ti = … s, Td = … s (`source`)"; a PI omits Td and a P both times.
///
/// # Examples
/// ```
/// use kendali::tuning::{ziegler_nichols_closed_loop, ControllerType, UltimateParameters};
/// let u = UltimateParameters { ultimate_gain: 10.0, ultimate_period: 2.0 };
/// let t = ziegler_nichols_closed_loop(ControllerType::Pid, &u)?;
/// let text = t.to_string();
/// assert!(text.starts_with("PID by ") && text.contains("Kp = 6.00000, Ti = 1.00000 s, Td = 0.250000 s"), "{text}");
/// let pi = ziegler_nichols_closed_loop(ControllerType::Pi, &u)?.to_string();
/// assert!(pi.starts_with("PI by ") && !pi.contains("Td"), "{pi}");
/// # Ok::<(), kendali::Error>(())
/// ```
impl core::fmt::Display for Tuning {
    fn fmt(&self, f: &mut core::fmt::Formatter<'_>) -> core::fmt::Result {
        use crate::format::Num;
        write!(
            f,
            "{} by {}: Kp = {}",
            self.controller,
            self.rule,
            Num(self.kp)
        )?;
        if self.controller != ControllerType::P {
            write!(f, ", Ti = {} s", Num(self.ti))?;
        }
        if self.controller == ControllerType::Pid {
            write!(f, ", Td = {} s", Num(self.td))?;
        }
        write!(f, " ({})", self.source)
    }
}

/// "K = 2.00000, L = 0.500000 s, T = 4.00000 s" (the model K·e^(−Ls)/(Ts + 1)).
///
/// # Examples
/// ```
/// use kendali::tuning::FopdtParameters;
/// let m = FopdtParameters { gain: 2.0, dead_time: 0.5, time_constant: 4.0 };
/// assert_eq!(m.to_string(), "K = 2.00000, L = 0.500000 s, T = 4.00000 s");
/// ```
impl core::fmt::Display for FopdtParameters {
    fn fmt(&self, f: &mut core::fmt::Formatter<'_>) -> core::fmt::Result {
        use crate::format::Num;
        write!(
            f,
            "K = {}, L = {} s, T = {} s",
            Num(self.gain),
            Num(self.dead_time),
            Num(self.time_constant)
        )
    }
}

/// The gains a rule returns, validated: Kp finite and non-zero, Ti > 0 (∞ for P), Td finite
/// and ≥ 0. A model at the edge of the f64 range (e.g. a 1e-200 s dead time) can make a rule's
/// formula overflow; that is a typed error, not an infinite gain.
fn checked(t: Tuning) -> Result<Tuning> {
    let ok = t.kp.is_finite()
        && t.kp != 0.0
        && t.ti > 0.0
        && (t.ti.is_finite() || t.controller == ControllerType::P)
        && t.td.is_finite()
        && t.td >= 0.0;
    if ok {
        Ok(t)
    } else {
        Err(Error::MethodNotApplicable {
            method: t.rule,
            reason: "the rule's gains are not finite for this model (a parameter near the edge of the f64 range, e.g. a vanishing dead time): rescale the model or use another rule",
        })
    }
}

impl Tuning {
    fn new(
        controller: ControllerType,
        kp: f64,
        ti: f64,
        td: f64,
        rule: &'static str,
        source: &'static str,
    ) -> Self {
        Self {
            controller,
            kp,
            ti,
            td,
            rule,
            source,
        }
    }

    /// The controller type the gains are for.
    ///
    /// # Examples
    /// ```
    /// use kendali::tuning::{tyreus_luyben, ControllerType, UltimateParameters};
    /// let t = tyreus_luyben(ControllerType::Pi, &UltimateParameters { ultimate_gain: 3.2, ultimate_period: 1.0 })?;
    /// assert_eq!(t.controller(), ControllerType::Pi);
    /// # Ok::<(), kendali::Error>(())
    /// ```
    #[must_use]
    pub fn controller(&self) -> ControllerType {
        self.controller
    }

    /// Controller gain `Kp`.
    ///
    /// # Examples
    /// ```
    /// use kendali::tuning::{tyreus_luyben, ControllerType, UltimateParameters};
    /// let t = tyreus_luyben(ControllerType::Pi, &UltimateParameters { ultimate_gain: 3.2, ultimate_period: 1.0 })?;
    /// assert_eq!(t.kp(), 1.0);
    /// # Ok::<(), kendali::Error>(())
    /// ```
    #[must_use]
    pub fn kp(&self) -> f64 {
        self.kp
    }

    /// Integral time `Ti` in seconds (`+∞` for a P or PD controller).
    ///
    /// # Examples
    /// ```
    /// use kendali::tuning::{ziegler_nichols_closed_loop, ControllerType, UltimateParameters};
    /// let t = ziegler_nichols_closed_loop(ControllerType::P, &UltimateParameters { ultimate_gain: 2.0, ultimate_period: 1.0 })?;
    /// assert!(t.ti().is_infinite());
    /// # Ok::<(), kendali::Error>(())
    /// ```
    #[must_use]
    pub fn ti(&self) -> f64 {
        self.ti
    }

    /// Derivative time `Td` in seconds (0 without derivative action).
    ///
    /// # Examples
    /// ```
    /// use kendali::tuning::{ziegler_nichols_closed_loop, ControllerType, UltimateParameters};
    /// let t = ziegler_nichols_closed_loop(ControllerType::Pid, &UltimateParameters { ultimate_gain: 2.0, ultimate_period: 8.0 })?;
    /// assert_eq!(t.td(), 1.0);
    /// # Ok::<(), kendali::Error>(())
    /// ```
    #[must_use]
    pub fn td(&self) -> f64 {
        self.td
    }

    /// Integral gain `Ki = Kp/Ti` (0 when `Ti = ∞`).
    ///
    /// # Examples
    /// ```
    /// use kendali::tuning::{ziegler_nichols_closed_loop, ControllerType, UltimateParameters};
    /// let t = ziegler_nichols_closed_loop(ControllerType::P, &UltimateParameters { ultimate_gain: 2.0, ultimate_period: 1.0 })?;
    /// assert_eq!(t.ki(), 0.0);
    /// # Ok::<(), kendali::Error>(())
    /// ```
    #[must_use]
    pub fn ki(&self) -> f64 {
        if self.ti.is_infinite() {
            0.0
        } else {
            self.kp / self.ti
        }
    }

    /// Derivative gain `Kd = Kp·Td`.
    ///
    /// # Examples
    /// ```
    /// use kendali::tuning::{ziegler_nichols_closed_loop, ControllerType, UltimateParameters};
    /// let t = ziegler_nichols_closed_loop(ControllerType::Pid, &UltimateParameters { ultimate_gain: 2.0, ultimate_period: 8.0 })?;
    /// assert_eq!(t.kd(), 1.2);
    /// # Ok::<(), kendali::Error>(())
    /// ```
    #[must_use]
    pub fn kd(&self) -> f64 {
        self.kp * self.td
    }

    /// The rule's name, e.g. `"Ziegler-Nichols open loop"`.
    ///
    /// # Examples
    /// ```
    /// use kendali::tuning::{ziegler_nichols_closed_loop, ControllerType, UltimateParameters};
    /// let t = ziegler_nichols_closed_loop(ControllerType::P, &UltimateParameters { ultimate_gain: 2.0, ultimate_period: 1.0 })?;
    /// assert_eq!(t.rule(), "Ziegler-Nichols closed loop (ultimate gain)");
    /// # Ok::<(), kendali::Error>(())
    /// ```
    #[must_use]
    pub fn rule(&self) -> &'static str {
        self.rule
    }

    /// The published source of the rule.
    ///
    /// # Examples
    /// ```
    /// use kendali::tuning::{amigo, ControllerType, FopdtParameters};
    /// let t = amigo(ControllerType::Pi, &FopdtParameters { gain: 1.0, dead_time: 1.0, time_constant: 1.0 })?;
    /// assert!(t.source().contains("2004"));
    /// # Ok::<(), kendali::Error>(())
    /// ```
    #[must_use]
    pub fn source(&self) -> &'static str {
        self.source
    }

    /// The gains as [`StandardGains`] for [`Pid::new`](crate::control::Pid::new).
    ///
    /// # Examples
    /// ```
    /// use kendali::tuning::{ziegler_nichols_closed_loop, ControllerType, UltimateParameters};
    /// let t = ziegler_nichols_closed_loop(ControllerType::Pi, &UltimateParameters { ultimate_gain: 2.0, ultimate_period: 1.2 })?;
    /// let g = t.to_standard();
    /// assert!((g.kp - 0.9).abs() < 1e-15 && (g.ti - 1.0).abs() < 1e-15);
    /// # Ok::<(), kendali::Error>(())
    /// ```
    #[must_use]
    pub fn to_standard(&self) -> StandardGains<f64> {
        StandardGains {
            kp: self.kp,
            ti: self.ti,
            td: self.td,
        }
    }

    /// The gains in parallel form, `Ki = Kp/Ti`, `Kd = Kp·Td`.
    ///
    /// # Examples
    /// ```
    /// use kendali::tuning::{ziegler_nichols_closed_loop, ControllerType, UltimateParameters};
    /// let t = ziegler_nichols_closed_loop(ControllerType::Pid, &UltimateParameters { ultimate_gain: 10.0, ultimate_period: 2.0 })?;
    /// let p = t.to_parallel();
    /// assert_eq!((p.kp, p.ki, p.kd), (6.0, 6.0, 1.5));
    /// # Ok::<(), kendali::Error>(())
    /// ```
    #[must_use]
    pub fn to_parallel(&self) -> ParallelGains<f64> {
        ParallelGains {
            kp: self.kp,
            ki: self.ki(),
            kd: self.kd(),
        }
    }
}

/// A first-order-plus-dead-time model `K·e^(−L·s)/(T·s + 1)` (or the reaction-curve
/// parameters K, L, T read from a step response).
///
/// # Examples
/// ```
/// use kendali::tuning::FopdtParameters;
/// let m = FopdtParameters { gain: 2.0, dead_time: 0.5, time_constant: 4.0 };
/// assert_eq!(m.normalised_dead_time(), 0.25); // a = K·L/T
/// assert!(m.validate().is_ok());
/// ```
#[derive(Debug, Clone, Copy, PartialEq)]
#[cfg_attr(feature = "serde", derive(serde::Serialize, serde::Deserialize))]
pub struct FopdtParameters {
    /// Static process gain `K` (non-zero; negative for a reverse-acting process).
    pub gain: f64,
    /// Dead time (apparent delay) `L` in seconds, `> 0`.
    pub dead_time: f64,
    /// Time constant `T` in seconds, `> 0`.
    pub time_constant: f64,
}

impl FopdtParameters {
    /// `a = K·L/T`, the intercept of the reaction-curve tangent with the vertical axis.
    ///
    /// # Examples
    /// ```
    /// use kendali::tuning::FopdtParameters;
    /// let a = FopdtParameters { gain: 6.326, dead_time: 0.33, time_constant: 0.22 }.normalised_dead_time();
    /// assert!((a - 9.489).abs() < 1e-12);
    /// ```
    #[must_use]
    pub fn normalised_dead_time(&self) -> f64 {
        self.gain * self.dead_time / self.time_constant
    }

    /// Checks `K ≠ 0`, `L > 0`, `T > 0`, all finite.
    ///
    /// # Errors
    /// [`Error::InvalidParameter`] naming the first offending value.
    ///
    /// # Examples
    /// ```
    /// use kendali::tuning::FopdtParameters;
    /// let e = FopdtParameters { gain: 1.0, dead_time: 0.0, time_constant: 1.0 }.validate().unwrap_err();
    /// assert!(matches!(e, kendali::Error::InvalidParameter { name: "dead_time", .. }));
    /// ```
    pub fn validate(&self) -> Result<()> {
        nonzero("gain", self.gain)?;
        positive("dead_time", self.dead_time)?;
        positive("time_constant", self.time_constant)
    }
}

/// A second-order-plus-dead-time model `K·e^(−θ·s)/((τ1·s + 1)(τ2·s + 1))`, for [`simc_pid`].
///
/// # Examples
/// ```
/// use kendali::tuning::SopdtParameters;
/// let m = SopdtParameters { gain: 1.0, dead_time: 1.0, time_constant: 10.0, second_time_constant: 2.0 };
/// assert!(m.validate().is_ok());
/// ```
#[derive(Debug, Clone, Copy, PartialEq)]
#[cfg_attr(feature = "serde", derive(serde::Serialize, serde::Deserialize))]
pub struct SopdtParameters {
    /// Static gain `K` (non-zero).
    pub gain: f64,
    /// Dead time `θ ≥ 0` in seconds.
    pub dead_time: f64,
    /// Dominant time constant `τ1 > 0` in seconds.
    pub time_constant: f64,
    /// Second time constant `τ2 ≥ 0` in seconds.
    pub second_time_constant: f64,
}

impl SopdtParameters {
    /// Checks `K ≠ 0`, `θ ≥ 0`, `τ1 > 0`, `τ2 ≥ 0`, all finite.
    ///
    /// # Errors
    /// [`Error::InvalidParameter`] naming the first offending value.
    ///
    /// # Examples
    /// ```
    /// use kendali::tuning::SopdtParameters;
    /// let m = SopdtParameters { gain: 1.0, dead_time: 1.0, time_constant: 0.0, second_time_constant: 0.0 };
    /// assert!(m.validate().is_err());
    /// ```
    pub fn validate(&self) -> Result<()> {
        nonzero("gain", self.gain)?;
        non_negative("dead_time", self.dead_time)?;
        positive("time_constant", self.time_constant)?;
        non_negative("second_time_constant", self.second_time_constant)
    }
}

/// An integrator-plus-dead-time model `Kv·e^(−L·s)/s`.
///
/// # Examples
/// ```
/// use kendali::tuning::IpdtParameters;
/// let m = IpdtParameters { velocity_gain: 0.5, dead_time: 1.0 };
/// assert_eq!(m.to_model()?.delay(), 1.0);
/// # Ok::<(), kendali::Error>(())
/// ```
#[derive(Clone, Copy, Debug, PartialEq)]
#[cfg_attr(feature = "serde", derive(serde::Serialize, serde::Deserialize))]
pub struct IpdtParameters {
    /// `Kv`: output units per input unit per second.
    pub velocity_gain: f64,
    /// `L`, seconds.
    pub dead_time: f64,
}

/// An integrator-plus-lag-plus-dead-time model `Kv·e^(−L·s)/(s·(T·s + 1))`.
///
/// # Examples
/// ```
/// use kendali::tuning::IntegratorLagParameters;
/// let m = IntegratorLagParameters { velocity_gain: 0.3, dead_time: 0.1, time_constant: 0.33 };
/// assert!((m.to_model()?.freq_response(1e-4).norm() - 0.3e4).abs() < 1.0);
/// # Ok::<(), kendali::Error>(())
/// ```
#[derive(Clone, Copy, Debug, PartialEq)]
#[cfg_attr(feature = "serde", derive(serde::Serialize, serde::Deserialize))]
pub struct IntegratorLagParameters {
    /// `Kv`: output units per input unit per second.
    pub velocity_gain: f64,
    /// `L`, seconds.
    pub dead_time: f64,
    /// `T`, seconds.
    pub time_constant: f64,
}

/// The ultimate gain `Ku` and period `Tu` of a P-controlled loop at its stability limit
/// (from a model or a relay experiment).
///
/// # Examples
/// ```
/// use kendali::tuning::UltimateParameters;
/// assert!(UltimateParameters { ultimate_gain: 2.0, ultimate_period: 0.0 }.validate().is_err());
/// ```
#[derive(Debug, Clone, Copy, PartialEq)]
#[cfg_attr(feature = "serde", derive(serde::Serialize, serde::Deserialize))]
pub struct UltimateParameters {
    /// Ultimate gain `Ku` (non-zero).
    pub ultimate_gain: f64,
    /// Ultimate period `Tu` in seconds, `> 0`.
    pub ultimate_period: f64,
}

impl UltimateParameters {
    /// Checks `Ku ≠ 0`, `Tu > 0`, both finite.
    ///
    /// # Errors
    /// [`Error::InvalidParameter`] naming the offending value.
    ///
    /// # Examples
    /// ```
    /// use kendali::tuning::UltimateParameters;
    /// assert!(UltimateParameters { ultimate_gain: 2.0, ultimate_period: 1.0 }.validate().is_ok());
    /// ```
    pub fn validate(&self) -> Result<()> {
        nonzero("ultimate_gain", self.ultimate_gain)?;
        positive("ultimate_period", self.ultimate_period)
    }
}

fn nonzero(name: &'static str, v: f64) -> Result<()> {
    if v.is_finite() && v != 0.0 {
        Ok(())
    } else {
        Err(Error::InvalidParameter {
            name,
            value: v,
            reason: "must be finite and non-zero",
        })
    }
}

fn positive(name: &'static str, v: f64) -> Result<()> {
    if v.is_finite() && v > 0.0 {
        Ok(())
    } else {
        Err(Error::InvalidParameter {
            name,
            value: v,
            reason: "must be finite and > 0",
        })
    }
}

fn non_negative(name: &'static str, v: f64) -> Result<()> {
    if v.is_finite() && v >= 0.0 {
        Ok(())
    } else {
        Err(Error::InvalidParameter {
            name,
            value: v,
            reason: "must be finite and >= 0",
        })
    }
}

fn not_defined(method: &'static str, reason: &'static str) -> Error {
    Error::MethodNotApplicable { method, reason }
}

const ZN_SOURCE: &str =
    "Ziegler & Nichols 1942, Optimum settings for automatic controllers, Trans. ASME 64:759-768 (Astrom & Hagglund 1995, PID Controllers: Theory, Design and Tuning, Tables 4.1-4.2)";

/// Ziegler-Nichols step-response (reaction-curve, "open loop") rule, textbook form with the
/// process gain: with `a = K·L/T`,
///
/// | type | Kp | Ti | Td |
/// |---|---|---|---|
/// | P | 1/a | ∞ | 0 |
/// | PI | 0.9/a | L/0.3 | 0 |
/// | PID | 1.2/a | 2·L | L/2 |
///
/// Source: Ziegler & Nichols 1942 (reset rate 0.3/L for PI, i.e. `Ti = 3.33·L`; Åström &
/// Hägglund 1995, Table 4.1, round it to `3·L`).
///
/// # Errors
/// [`Error::InvalidParameter`] for `K = 0`, `L ≤ 0`, `T ≤ 0` or non-finite values.
///
/// # Examples
/// ```
/// use kendali::tuning::{ziegler_nichols_open_loop, ControllerType, FopdtParameters};
/// let m = FopdtParameters { gain: 1.25, dead_time: 0.9, time_constant: 4.0 };
/// let t = ziegler_nichols_open_loop(ControllerType::Pid, &m)?;
/// assert!((t.kp() - 4.266_666_666_666_667).abs() < 1e-12);
/// assert!((t.ti() - 1.8).abs() < 1e-12 && (t.td() - 0.45).abs() < 1e-12);
/// # Ok::<(), kendali::Error>(())
/// ```
pub fn ziegler_nichols_open_loop(
    controller: ControllerType,
    model: &FopdtParameters,
) -> Result<Tuning> {
    model.validate()?;
    checked(zn_open(
        controller,
        model.normalised_dead_time(),
        model.dead_time,
        "Ziegler-Nichols open loop",
        ZN_SOURCE,
    ))
}

fn zn_open(
    controller: ControllerType,
    a: f64,
    l: f64,
    rule: &'static str,
    source: &'static str,
) -> Tuning {
    match controller {
        ControllerType::P => Tuning::new(controller, 1.0 / a, f64::INFINITY, 0.0, rule, source),
        ControllerType::Pi => Tuning::new(controller, 0.9 / a, l / 0.3, 0.0, rule, source),
        ControllerType::Pid => Tuning::new(controller, 1.2 / a, 2.0 * l, 0.5 * l, rule, source),
    }
}

/// The Ziegler-Nichols step-response table **with the process gain omitted**
/// (`Kp = T/L`, `0.9·T/L`, `1.2·T/L`), as printed by study 4 (tangent method). Equal to
/// [`ziegler_nichols_open_loop`] only when `K = 1`; offered under this explicit name so the
/// study's tables can be reproduced, not as a recommendation.
///
/// # Errors
/// [`Error::InvalidParameter`] for `L ≤ 0`, `T ≤ 0` or non-finite values.
///
/// # Examples
/// ```
/// use kendali::tuning::{ziegler_nichols_open_loop_without_gain, ControllerType};
/// // Study 4, DC motor, 40–60 % pair: L = 0.0615, T = 1.0350 → Kp = 20.1951
/// let t = ziegler_nichols_open_loop_without_gain(ControllerType::Pid, 0.0615, 1.0350)?;
/// assert!((t.kp() - 20.1951).abs() < 1e-4);
/// # Ok::<(), kendali::Error>(())
/// ```
pub fn ziegler_nichols_open_loop_without_gain(
    controller: ControllerType,
    dead_time: f64,
    time_constant: f64,
) -> Result<Tuning> {
    positive("dead_time", dead_time)?;
    positive("time_constant", time_constant)?;
    checked(zn_open(
        controller,
        dead_time / time_constant,
        dead_time,
        "Ziegler-Nichols open loop without process gain (study 4 variant)",
        "study 4 (tangent-method.md) table: Ziegler & Nichols 1942 with K omitted",
    ))
}

/// Ziegler-Nichols ultimate-gain ("closed loop", frequency response) rule:
///
/// | type | Kp | Ti | Td |
/// |---|---|---|---|
/// | P | 0.5·Ku | ∞ | 0 |
/// | PI | 0.45·Ku | Tu/1.2 | 0 |
/// | PID | 0.6·Ku | Tu/2 | Tu/8 |
///
/// Source: Ziegler & Nichols 1942 (Åström & Hägglund 1995, Table 4.2, give the PI row as
/// `0.4·Ku`, `0.8·Tu`).
///
/// # Errors
/// [`Error::InvalidParameter`] for `Ku = 0`, `Tu ≤ 0` or non-finite values.
///
/// # Examples
/// ```
/// use kendali::tuning::{ziegler_nichols_closed_loop, ControllerType, UltimateParameters};
/// let t = ziegler_nichols_closed_loop(ControllerType::Pi, &UltimateParameters { ultimate_gain: 4.0, ultimate_period: 6.0 })?;
/// assert!((t.kp() - 1.8).abs() < 1e-12 && (t.ti() - 5.0).abs() < 1e-12);
/// # Ok::<(), kendali::Error>(())
/// ```
pub fn ziegler_nichols_closed_loop(
    controller: ControllerType,
    ultimate: &UltimateParameters,
) -> Result<Tuning> {
    ultimate.validate()?;
    let (ku, tu) = (ultimate.ultimate_gain, ultimate.ultimate_period);
    let rule = "Ziegler-Nichols closed loop (ultimate gain)";
    checked(match controller {
        ControllerType::P => Tuning::new(controller, 0.5 * ku, f64::INFINITY, 0.0, rule, ZN_SOURCE),
        ControllerType::Pi => Tuning::new(controller, 0.45 * ku, tu / 1.2, 0.0, rule, ZN_SOURCE),
        ControllerType::Pid => {
            Tuning::new(controller, 0.6 * ku, tu / 2.0, tu / 8.0, rule, ZN_SOURCE)
        }
    })
}

/// Which response the Chien-Hrones-Reswick table optimises.
///
/// # Examples
/// ```
/// use kendali::tuning::ChrResponse;
/// assert_ne!(ChrResponse::SetPoint, ChrResponse::LoadDisturbance);
/// ```
#[derive(Debug, Clone, Copy, PartialEq, Eq, Hash)]
#[cfg_attr(feature = "serde", derive(serde::Serialize, serde::Deserialize))]
pub enum ChrResponse {
    /// Set-point (servo) response; integral times in units of `T`.
    SetPoint,
    /// Load-disturbance (regulator) response; integral times in units of `L`.
    LoadDisturbance,
}

/// Which overshoot the Chien-Hrones-Reswick table aims at.
///
/// # Examples
/// ```
/// use kendali::tuning::ChrOvershoot;
/// assert_ne!(ChrOvershoot::Zero, ChrOvershoot::Twenty);
/// ```
#[derive(Debug, Clone, Copy, PartialEq, Eq, Hash)]
#[cfg_attr(feature = "serde", derive(serde::Serialize, serde::Deserialize))]
pub enum ChrOvershoot {
    /// The fastest response without overshoot ("0 %").
    Zero,
    /// The fastest response with 20 % overshoot.
    Twenty,
}

const CHR_SOURCE: &str = "Chien, Hrones & Reswick 1952, On the automatic control of generalized passive systems, Trans. ASME 74:175-185; values as in Astrom & Hagglund 1995, PID Controllers: Theory, Design and Tuning, Tables 4.4 (load disturbance) and 4.5 (set point)";

/// Chien-Hrones-Reswick (1952) rules, all four variants; `a = K·L/T`:
///
/// Load disturbance (Åström & Hägglund 1995, Table 4.4):
///
/// | type | 0 %: Kp | Ti | Td | 20 %: Kp | Ti | Td |
/// |---|---|---|---|---|---|---|
/// | P | 0.3/a | ∞ | 0 | 0.7/a | ∞ | 0 |
/// | PI | 0.6/a | 4·L | 0 | 0.7/a | 2.3·L | 0 |
/// | PID | 0.95/a | 2.4·L | 0.42·L | 1.2/a | 2·L | 0.42·L |
///
/// Set point (Åström & Hägglund 1995, Table 4.5):
///
/// | type | 0 %: Kp | Ti | Td | 20 %: Kp | Ti | Td |
/// |---|---|---|---|---|---|---|
/// | P | 0.3/a | ∞ | 0 | 0.7/a | ∞ | 0 |
/// | PI | 0.35/a | 1.2·T | 0 | 0.6/a | T | 0 |
/// | PID | 0.6/a | T | 0.5·L | 0.95/a | 1.4·T | 0.47·L |
///
/// Note the time bases: the load-disturbance integral times are multiples of the dead time
/// `L`, the set-point ones multiples of the time constant `T`. (The table study 1 quotes from
/// Sheel & Gupta 2012 writes the load-disturbance `Ti` as multiples of `T`.)
///
/// # Errors
/// [`Error::InvalidParameter`] for `K = 0`, `L ≤ 0`, `T ≤ 0` or non-finite values.
///
/// # Examples
/// ```
/// use kendali::tuning::{chien_hrones_reswick, ChrOvershoot, ChrResponse, ControllerType, FopdtParameters};
/// let m = FopdtParameters { gain: 1.0, dead_time: 1.0, time_constant: 10.0 }; // a = 0.1
/// let t = chien_hrones_reswick(ControllerType::Pi, ChrResponse::SetPoint, ChrOvershoot::Zero, &m)?;
/// assert!((t.kp() - 3.5).abs() < 1e-12 && (t.ti() - 12.0).abs() < 1e-12);
/// # Ok::<(), kendali::Error>(())
/// ```
pub fn chien_hrones_reswick(
    controller: ControllerType,
    response: ChrResponse,
    overshoot: ChrOvershoot,
    model: &FopdtParameters,
) -> Result<Tuning> {
    model.validate()?;
    let a = model.normalised_dead_time();
    let (l, t) = (model.dead_time, model.time_constant);
    use ChrOvershoot::{Twenty, Zero};
    use ChrResponse::{LoadDisturbance, SetPoint};
    use ControllerType::{Pi, Pid, P};
    let rule = match (response, overshoot) {
        (SetPoint, Zero) => "Chien-Hrones-Reswick, set point, 0 % overshoot",
        (SetPoint, Twenty) => "Chien-Hrones-Reswick, set point, 20 % overshoot",
        (LoadDisturbance, Zero) => "Chien-Hrones-Reswick, load disturbance, 0 % overshoot",
        (LoadDisturbance, Twenty) => "Chien-Hrones-Reswick, load disturbance, 20 % overshoot",
    };
    let inf = f64::INFINITY;
    // (a·Kp, Ti, Td)
    let (ak, ti, td) = match (response, overshoot, controller) {
        // Åström & Hägglund 1995, Table 4.4 (load disturbance): Ti, Td in units of L.
        (LoadDisturbance, Zero, P) => (0.3, inf, 0.0),
        (LoadDisturbance, Zero, Pi) => (0.6, 4.0 * l, 0.0),
        (LoadDisturbance, Zero, Pid) => (0.95, 2.4 * l, 0.42 * l),
        (LoadDisturbance, Twenty, P) => (0.7, inf, 0.0),
        (LoadDisturbance, Twenty, Pi) => (0.7, 2.3 * l, 0.0),
        (LoadDisturbance, Twenty, Pid) => (1.2, 2.0 * l, 0.42 * l),
        // Åström & Hägglund 1995, Table 4.5 (set point): Ti in units of T, Td of L.
        (SetPoint, Zero, P) => (0.3, inf, 0.0),
        (SetPoint, Zero, Pi) => (0.35, 1.2 * t, 0.0),
        (SetPoint, Zero, Pid) => (0.6, t, 0.5 * l),
        (SetPoint, Twenty, P) => (0.7, inf, 0.0),
        (SetPoint, Twenty, Pi) => (0.6, t, 0.0),
        (SetPoint, Twenty, Pid) => (0.95, 1.4 * t, 0.47 * l),
    };
    checked(Tuning::new(controller, ak / a, ti, td, rule, CHR_SOURCE))
}

/// Cohen-Coon (1953) rules, with `r = L/T`:
///
/// | type | Kp | Ti | Td |
/// |---|---|---|---|
/// | P | (T/(K·L))·(1 + r/3) | ∞ | 0 |
/// | PI | (T/(K·L))·(0.9 + r/12) | L·(30 + 3r)/(9 + 20r) | 0 |
/// | PID | (T/(K·L))·(4/3 + r/4) | L·(32 + 6r)/(13 + 8r) | 4L/(11 + 2r) |
///
/// Source: Cohen & Coon 1953, Theoretical consideration of retarded control, Trans. ASME 75;
/// as tabulated in O'Dwyer 2009, *Handbook of PI and PID Controller Tuning Rules*, and
/// Seborg, Edgar & Mellichamp, *Process Dynamics and Control*.
///
/// # Errors
/// [`Error::InvalidParameter`] for `K = 0`, `L ≤ 0`, `T ≤ 0` or non-finite values.
///
/// # Examples
/// ```
/// use kendali::tuning::{cohen_coon, ControllerType, FopdtParameters};
/// let m = FopdtParameters { gain: 1.0, dead_time: 1.0, time_constant: 1.0 }; // r = 1
/// let t = cohen_coon(ControllerType::Pi, &m)?;
/// assert!((t.kp() - (0.9 + 1.0 / 12.0)).abs() < 1e-12 && (t.ti() - 33.0 / 29.0).abs() < 1e-12);
/// # Ok::<(), kendali::Error>(())
/// ```
pub fn cohen_coon(controller: ControllerType, model: &FopdtParameters) -> Result<Tuning> {
    model.validate()?;
    let (k, l, t) = (model.gain, model.dead_time, model.time_constant);
    let r = l / t;
    let base = t / (k * l);
    let rule = "Cohen-Coon";
    let source = "Cohen & Coon 1953, Trans. ASME 75:827-834; as tabulated in O'Dwyer 2009, Handbook of PI and PID Controller Tuning Rules";
    checked(match controller {
        ControllerType::P => Tuning::new(
            controller,
            base * (1.0 + r / 3.0),
            f64::INFINITY,
            0.0,
            rule,
            source,
        ),
        ControllerType::Pi => Tuning::new(
            controller,
            base * (0.9 + r / 12.0),
            l * (30.0 + 3.0 * r) / (9.0 + 20.0 * r),
            0.0,
            rule,
            source,
        ),
        ControllerType::Pid => Tuning::new(
            controller,
            base * (4.0 / 3.0 + r / 4.0),
            l * (32.0 + 6.0 * r) / (13.0 + 8.0 * r),
            4.0 * l / (11.0 + 2.0 * r),
            rule,
            source,
        ),
    })
}

/// AMIGO (Approximate M-constrained Integral Gain Optimisation) rules for an FOPDT model:
///
/// ```text
/// PI:  Kp = 0.15/K + (0.35 − L·T/(L + T)²)·T/(K·L)
///      Ti = 0.35·L + 13·L·T²/(T² + 12·L·T + 7·L²)
/// PID: Kp = (0.2 + 0.45·T/L)/K
///      Ti = L·(0.4·L + 0.8·T)/(L + 0.1·T)
///      Td = 0.5·L·T/(0.3·L + T)
/// ```
///
/// Source: Åström & Hägglund 2004, Revisiting the Ziegler-Nichols step response method for
/// PID control, J. Process Control 14:635-650; Åström & Hägglund 2006, *Advanced PID
/// Control*, §7.6. The rules target a maximum sensitivity of about 1.4; the authors use
/// set-point weight `b = 0` for PI when `L/(L + T) < 0.5`.
///
/// # Errors
/// [`Error::MethodNotApplicable`] for a P controller; [`Error::InvalidParameter`] for
/// `K = 0`, `L ≤ 0`, `T ≤ 0` or non-finite values.
///
/// # Examples
/// ```
/// use kendali::tuning::{amigo, ControllerType, FopdtParameters};
/// let m = FopdtParameters { gain: 1.0, dead_time: 1.0, time_constant: 1.0 };
/// let t = amigo(ControllerType::Pi, &m)?;
/// assert!((t.kp() - 0.25).abs() < 1e-12 && (t.ti() - 1.0).abs() < 1e-12);
/// # Ok::<(), kendali::Error>(())
/// ```
pub fn amigo(controller: ControllerType, model: &FopdtParameters) -> Result<Tuning> {
    model.validate()?;
    let (k, l, t) = (model.gain, model.dead_time, model.time_constant);
    let source = "Astrom & Hagglund 2004, J. Process Control 14:635-650; Astrom & Hagglund 2006, Advanced PID Control, sec. 7.6";
    let rule = "AMIGO";
    match controller {
        ControllerType::P => Err(not_defined("AMIGO", "the rule defines PI and PID only")),
        ControllerType::Pi => {
            let lt = l + t;
            let kp = 0.15 / k + (0.35 - l * t / (lt * lt)) * t / (k * l);
            let ti = 0.35 * l + 13.0 * l * t * t / (t * t + 12.0 * l * t + 7.0 * l * l);
            checked(Tuning::new(controller, kp, ti, 0.0, rule, source))
        }
        ControllerType::Pid => {
            let kp = (0.2 + 0.45 * t / l) / k;
            let ti = l * (0.4 * l + 0.8 * t) / (l + 0.1 * t);
            let td = 0.5 * l * t / (0.3 * l + t);
            checked(Tuning::new(controller, kp, ti, td, rule, source))
        }
    }
}

const SIMC_SOURCE: &str =
    "Skogestad 2003, Simple analytic rules for model reduction and PID controller tuning, J. Process Control 13:291-309, eqs. (25)-(27)";

fn simc_times(k: f64, theta: f64, tau1: f64, tau_c: Option<f64>) -> Result<(f64, f64)> {
    let tc = match tau_c {
        Some(tc) => {
            non_negative("closed_loop_time_constant", tc)?;
            tc
        }
        None => theta,
    };
    if tc + theta <= 0.0 {
        return Err(Error::InvalidParameter {
            name: "closed_loop_time_constant",
            value: tc,
            reason: "must be > 0 when the dead time is 0",
        });
    }
    let kc = tau1 / (k * (tc + theta));
    let four = 4.0 * (tc + theta);
    let ti = if tau1 < four { tau1 } else { four };
    Ok((kc, ti))
}

/// Skogestad's SIMC PI rule for an FOPDT model, closed-loop time constant `τc`
/// (default `τc = θ`, "tight control with good robustness", Ms ≈ 1.6–1.7):
///
/// ```text
/// Kp = T/(K·(τc + L)),   Ti = min(T, 4·(τc + L))
/// ```
///
/// Source: Skogestad 2003, J. Process Control 13:291-309, eqs. (25)-(27).
///
/// # Errors
/// [`Error::InvalidParameter`] for `K = 0`, `L ≤ 0`, `T ≤ 0`, `τc < 0` or non-finite values.
///
/// # Examples
/// ```
/// use kendali::tuning::{simc_pi, FopdtParameters};
/// let m = FopdtParameters { gain: 1.0, dead_time: 1.0, time_constant: 10.0 };
/// let t = simc_pi(&m, None)?; // τc = θ = 1
/// assert!((t.kp() - 5.0).abs() < 1e-12 && (t.ti() - 8.0).abs() < 1e-12);
/// # Ok::<(), kendali::Error>(())
/// ```
pub fn simc_pi(model: &FopdtParameters, closed_loop_time_constant: Option<f64>) -> Result<Tuning> {
    model.validate()?;
    let (kc, ti) = simc_times(
        model.gain,
        model.dead_time,
        model.time_constant,
        closed_loop_time_constant,
    )?;
    checked(Tuning::new(
        ControllerType::Pi,
        kc,
        ti,
        0.0,
        "Skogestad SIMC",
        SIMC_SOURCE,
    ))
}

/// Skogestad's SIMC PID rule for a second-order-plus-dead-time model. SIMC gives the
/// **series** form `Kc·(1 + 1/(τI·s))·(1 + τD·s)` with `Kc = τ1/(K·(τc + θ))`,
/// `τI = min(τ1, 4·(τc + θ))`, `τD = τ2`; this function returns it converted to the
/// standard form (`Kp = Kc·(1 + τD/τI)`, `Ti = τI + τD`, `Td = τI·τD/(τI + τD)`).
/// Default `τc = θ`.
///
/// # Errors
/// [`Error::InvalidParameter`] for `K = 0`, `θ < 0`, `τ1 ≤ 0`, `τ2 < 0`, `τc < 0`,
/// `τc + θ = 0` or non-finite values.
///
/// # Examples
/// ```
/// use kendali::tuning::{simc_pid, SopdtParameters};
/// let m = SopdtParameters { gain: 1.0, dead_time: 1.0, time_constant: 10.0, second_time_constant: 2.0 };
/// let t = simc_pid(&m, None)?; // series Kc = 5, τI = 8, τD = 2
/// assert!((t.kp() - 6.25).abs() < 1e-12 && (t.ti() - 10.0).abs() < 1e-12 && (t.td() - 1.6).abs() < 1e-12);
/// # Ok::<(), kendali::Error>(())
/// ```
pub fn simc_pid(model: &SopdtParameters, closed_loop_time_constant: Option<f64>) -> Result<Tuning> {
    model.validate()?;
    let (kc, ti) = simc_times(
        model.gain,
        model.dead_time,
        model.time_constant,
        closed_loop_time_constant,
    )?;
    let td = model.second_time_constant;
    let standard = crate::control::SeriesGains { kp: kc, ti, td }.to_standard();
    checked(Tuning::new(
        ControllerType::Pid,
        standard.kp,
        standard.ti,
        standard.td,
        "Skogestad SIMC (series form converted to standard)",
        SIMC_SOURCE,
    ))
}

/// Skogestad's SIMC PI rule for an integrating process `Kv·e^(−θ·s)/s` ([`IpdtParameters`]),
/// closed-loop time constant `τc` (default `τc = θ`):
///
/// ```text
/// Kp = 1/(Kv·(τc + θ)),   Ti = 4·(τc + θ)
/// ```
///
/// Source: Skogestad 2003, J. Process Control 13:291-309, Table 1 (integrating process).
///
/// # Errors
/// [`Error::InvalidParameter`] for `Kv = 0`, `θ < 0`, `τc < 0`, `τc + θ = 0` or non-finite
/// values.
///
/// # Examples
/// ```
/// use kendali::tuning::{simc_pi_integrating, IpdtParameters};
/// let m = IpdtParameters { velocity_gain: 0.5, dead_time: 1.0 };
/// let t = simc_pi_integrating(&m, None)?; // τc = θ = 1
/// assert!((t.kp() - 1.0).abs() < 1e-12 && (t.ti() - 8.0).abs() < 1e-12);
/// # Ok::<(), kendali::Error>(())
/// ```
pub fn simc_pi_integrating(
    model: &IpdtParameters,
    closed_loop_time_constant: Option<f64>,
) -> Result<Tuning> {
    nonzero("velocity_gain", model.velocity_gain)?;
    non_negative("dead_time", model.dead_time)?;
    let (kc, ti) = simc_integrating(
        model.velocity_gain,
        model.dead_time,
        closed_loop_time_constant,
    )?;
    checked(Tuning::new(
        ControllerType::Pi,
        kc,
        ti,
        0.0,
        "Skogestad SIMC, integrating process",
        SIMC_TABLE_SOURCE,
    ))
}

/// Skogestad's SIMC PID rule for an integrating process with lag
/// `Kv·e^(−θ·s)/(s·(τ2·s + 1))` ([`IntegratorLagParameters`]): series form
/// `Kc = 1/(Kv·(τc + θ))`, `τI = 4·(τc + θ)`, `τD = τ2`, returned converted to the standard
/// form like [`simc_pid`]. Default `τc = θ`.
///
/// Source: Skogestad 2003, J. Process Control 13:291-309, Table 1 (integrating process with
/// lag).
///
/// # Errors
/// [`Error::InvalidParameter`] for `Kv = 0`, `θ < 0`, `τ2 ≤ 0`, `τc < 0`, `τc + θ = 0` or
/// non-finite values.
///
/// # Examples
/// ```
/// use kendali::tuning::{simc_pid_integrating, IntegratorLagParameters};
/// let m = IntegratorLagParameters { velocity_gain: 0.5, dead_time: 1.0, time_constant: 2.0 };
/// let t = simc_pid_integrating(&m, None)?; // series Kc = 1, τI = 8, τD = 2
/// assert!((t.kp() - 1.25).abs() < 1e-12 && (t.ti() - 10.0).abs() < 1e-12 && (t.td() - 1.6).abs() < 1e-12);
/// # Ok::<(), kendali::Error>(())
/// ```
pub fn simc_pid_integrating(
    model: &IntegratorLagParameters,
    closed_loop_time_constant: Option<f64>,
) -> Result<Tuning> {
    nonzero("velocity_gain", model.velocity_gain)?;
    non_negative("dead_time", model.dead_time)?;
    positive("time_constant", model.time_constant)?;
    let (kc, ti) = simc_integrating(
        model.velocity_gain,
        model.dead_time,
        closed_loop_time_constant,
    )?;
    let standard = crate::control::SeriesGains {
        kp: kc,
        ti,
        td: model.time_constant,
    }
    .to_standard();
    checked(Tuning::new(
        ControllerType::Pid,
        standard.kp,
        standard.ti,
        standard.td,
        "Skogestad SIMC, integrating process with lag (series form converted to standard)",
        SIMC_TABLE_SOURCE,
    ))
}

const SIMC_TABLE_SOURCE: &str =
    "Skogestad 2003, Simple analytic rules for model reduction and PID controller tuning, J. Process Control 13:291-309, Table 1";

fn simc_integrating(kv: f64, theta: f64, tau_c: Option<f64>) -> Result<(f64, f64)> {
    let tc = match tau_c {
        Some(tc) => {
            non_negative("closed_loop_time_constant", tc)?;
            tc
        }
        None => theta,
    };
    if tc + theta <= 0.0 {
        return Err(Error::InvalidParameter {
            name: "closed_loop_time_constant",
            value: tc,
            reason: "must be > 0 when the dead time is 0",
        });
    }
    Ok((1.0 / (kv * (tc + theta)), 4.0 * (tc + theta)))
}

/// IMC (λ-tuning) rules for an FOPDT model with closed-loop time constant `λ > 0`:
///
/// | type | Kp | Ti | Td |
/// |---|---|---|---|
/// | PI (delay ≈ 1 − L·s) | T/(K·(λ + L)) | T | 0 |
/// | PID (first-order Padé of the delay) | (T + L/2)/(K·(λ + L/2)) | T + L/2 | T·L/(2T + L) |
///
/// Source: Rivera, Morari & Skogestad 1986, Internal model control. 4. PID controller
/// design, Ind. Eng. Chem. Process Des. Dev. 25:252-265; as tabulated in Seborg, Edgar &
/// Mellichamp, *Process Dynamics and Control*, Table 12.1 (`τc` there is `λ`). Seborg et al.
/// recommend `λ > 0.8·L` (PID) and `λ ≥ L` (PI).
///
/// # Errors
/// [`Error::MethodNotApplicable`] for a P controller; [`Error::InvalidParameter`] for
/// `λ ≤ 0`, `K = 0`, `L ≤ 0`, `T ≤ 0` or non-finite values.
///
/// # Examples
/// ```
/// use kendali::tuning::{imc, ControllerType, FopdtParameters};
/// let m = FopdtParameters { gain: 2.0, dead_time: 1.0, time_constant: 4.0 };
/// let t = imc(ControllerType::Pid, &m, 1.5)?;
/// assert!((t.kp() - 1.125).abs() < 1e-12 && (t.ti() - 4.5).abs() < 1e-12 && (t.td() - 4.0 / 9.0).abs() < 1e-12);
/// # Ok::<(), kendali::Error>(())
/// ```
pub fn imc(controller: ControllerType, model: &FopdtParameters, lambda: f64) -> Result<Tuning> {
    model.validate()?;
    positive("lambda", lambda)?;
    let (k, l, t) = (model.gain, model.dead_time, model.time_constant);
    let source = "Rivera, Morari & Skogestad 1986, Ind. Eng. Chem. Process Des. Dev. 25:252-265; Seborg, Edgar & Mellichamp, Process Dynamics and Control, Table 12.1";
    match controller {
        ControllerType::P => Err(not_defined("IMC", "the rule defines PI and PID only")),
        ControllerType::Pi => checked(Tuning::new(
            controller,
            t / (k * (lambda + l)),
            t,
            0.0,
            "IMC (lambda) PI",
            source,
        )),
        ControllerType::Pid => checked(Tuning::new(
            controller,
            (t + 0.5 * l) / (k * (lambda + 0.5 * l)),
            t + 0.5 * l,
            t * l / (2.0 * t + l),
            "IMC (lambda) PID",
            source,
        )),
    }
}

/// Tyreus-Luyben ultimate-gain rules (more conservative than Ziegler-Nichols):
///
/// | type | Kp | Ti | Td |
/// |---|---|---|---|
/// | PI | Ku/3.2 | 2.2·Tu | 0 |
/// | PID | Ku/2.2 | 2.2·Tu | Tu/6.3 |
///
/// Source: Tyreus & Luyben 1992, Tuning PI controllers for integrator/dead time processes,
/// Ind. Eng. Chem. Res. 31:2625-2628; Luyben & Luyben 1997, *Essentials of Process Control*.
///
/// # Errors
/// [`Error::MethodNotApplicable`] for a P controller; [`Error::InvalidParameter`] for
/// `Ku = 0`, `Tu ≤ 0` or non-finite values.
///
/// # Examples
/// ```
/// use kendali::tuning::{tyreus_luyben, ControllerType, UltimateParameters};
/// let t = tyreus_luyben(ControllerType::Pid, &UltimateParameters { ultimate_gain: 2.2, ultimate_period: 6.3 })?;
/// assert!((t.kp() - 1.0).abs() < 1e-12 && (t.ti() - 13.86).abs() < 1e-12 && (t.td() - 1.0).abs() < 1e-12);
/// # Ok::<(), kendali::Error>(())
/// ```
pub fn tyreus_luyben(controller: ControllerType, ultimate: &UltimateParameters) -> Result<Tuning> {
    ultimate.validate()?;
    let (ku, tu) = (ultimate.ultimate_gain, ultimate.ultimate_period);
    let rule = "Tyreus-Luyben";
    let source = "Tyreus & Luyben 1992, Ind. Eng. Chem. Res. 31:2625-2628; Luyben & Luyben 1997, Essentials of Process Control";
    match controller {
        ControllerType::P => Err(not_defined(
            "Tyreus-Luyben",
            "the rule defines PI and PID only",
        )),
        ControllerType::Pi => checked(Tuning::new(
            controller,
            ku / 3.2,
            2.2 * tu,
            0.0,
            rule,
            source,
        )),
        ControllerType::Pid => checked(Tuning::new(
            controller,
            ku / 2.2,
            2.2 * tu,
            tu / 6.3,
            rule,
            source,
        )),
    }
}

/// Every rule's output on fixed sample models: the (name, source) pairs a serialised
/// [`Tuning`] may name. Generated by running the rules, so the list cannot fall out of step
/// with them.
#[cfg(feature = "serde")]
fn known_rules() -> impl Iterator<Item = Tuning> {
    use ChrOvershoot::{Twenty, Zero};
    use ChrResponse::{LoadDisturbance, SetPoint};
    let fopdt = FopdtParameters {
        gain: 1.0,
        dead_time: 0.5,
        time_constant: 2.0,
    };
    let ultimate = UltimateParameters {
        ultimate_gain: 4.0,
        ultimate_period: 2.0,
    };
    let types = [ControllerType::P, ControllerType::Pi, ControllerType::Pid];
    let per_type = types.into_iter().flat_map(move |c| {
        [
            ziegler_nichols_open_loop(c, &fopdt),
            ziegler_nichols_open_loop_without_gain(c, 0.5, 2.0),
            ziegler_nichols_closed_loop(c, &ultimate),
            chien_hrones_reswick(c, SetPoint, Zero, &fopdt),
            chien_hrones_reswick(c, SetPoint, Twenty, &fopdt),
            chien_hrones_reswick(c, LoadDisturbance, Zero, &fopdt),
            chien_hrones_reswick(c, LoadDisturbance, Twenty, &fopdt),
            cohen_coon(c, &fopdt),
            amigo(c, &fopdt),
            imc(c, &fopdt, 1.0),
            tyreus_luyben(c, &ultimate),
        ]
    });
    let single = [
        simc_pi(&fopdt, None),
        simc_pid(
            &SopdtParameters {
                gain: 1.0,
                dead_time: 0.5,
                time_constant: 2.0,
                second_time_constant: 1.0,
            },
            None,
        ),
        simc_pi_integrating(
            &IpdtParameters {
                velocity_gain: 1.0,
                dead_time: 0.5,
            },
            None,
        ),
        simc_pid_integrating(
            &IntegratorLagParameters {
                velocity_gain: 1.0,
                dead_time: 0.5,
                time_constant: 2.0,
            },
            None,
        ),
    ];
    per_type.chain(single).filter_map(|t| t.ok())
}

/// Serialised as `{ "controller", "kp", "ti", "td", "rule", "source" }` (`ti` may be `"inf"`
/// for a P controller in JSON). Reading checks the gains as the rules do and looks the rule up
/// by name among the crate's rules: an unknown rule name is an error.
#[cfg(feature = "serde")]
#[cfg_attr(docsrs, doc(cfg(feature = "serde")))]
impl serde::Serialize for Tuning {
    fn serialize<S: serde::Serializer>(
        &self,
        serializer: S,
    ) -> core::result::Result<S::Ok, S::Error> {
        TuningWire {
            controller: self.controller,
            kp: self.kp,
            ti: self.ti,
            td: self.td,
            rule: self.rule,
            source: self.source,
        }
        .serialize(serializer)
    }
}

#[cfg(feature = "serde")]
#[cfg_attr(docsrs, doc(cfg(feature = "serde")))]
impl<'de> serde::Deserialize<'de> for Tuning {
    fn deserialize<D: serde::Deserializer<'de>>(
        deserializer: D,
    ) -> core::result::Result<Self, D::Error> {
        use serde::de::Error as _;
        let w = TuningWireIn::deserialize(deserializer)?;
        let t = Tuning::new(
            w.controller,
            w.kp,
            w.ti,
            w.td,
            w.rule.0.rule,
            w.rule.0.source,
        );
        checked(t).map_err(|_| {
            D::Error::custom(format_args!(
                "the gains of tuning rule {:?} are invalid: Kp finite and non-zero, Ti > 0 (inf only for P), Td finite and >= 0",
                t.rule
            ))
        })
    }
}

#[cfg(feature = "serde")]
#[derive(serde::Serialize)]
struct TuningWire<'a> {
    controller: ControllerType,
    kp: f64,
    #[serde(with = "crate::serde_impls::float")]
    ti: f64,
    td: f64,
    rule: &'a str,
    source: &'a str,
}

#[cfg(feature = "serde")]
#[derive(serde::Deserialize)]
struct TuningWireIn {
    controller: ControllerType,
    kp: f64,
    #[serde(with = "crate::serde_impls::float")]
    ti: f64,
    td: f64,
    rule: KnownRule,
    /// Recovered from the rule's name; whatever was written is not trusted.
    #[serde(default)]
    #[allow(dead_code)]
    source: serde::de::IgnoredAny,
}

/// A rule name read from a serialised [`Tuning`], resolved to the crate's own (name, source)
/// without allocating (the name is compared, not kept).
#[cfg(feature = "serde")]
struct KnownRule(Tuning);

#[cfg(feature = "serde")]
impl<'de> serde::Deserialize<'de> for KnownRule {
    fn deserialize<D: serde::Deserializer<'de>>(
        deserializer: D,
    ) -> core::result::Result<Self, D::Error> {
        struct Name;
        impl serde::de::Visitor<'_> for Name {
            type Value = KnownRule;
            fn expecting(&self, f: &mut core::fmt::Formatter) -> core::fmt::Result {
                f.write_str("the name of a kendali tuning rule (as Tuning::rule reports it)")
            }
            fn visit_str<E: serde::de::Error>(self, v: &str) -> core::result::Result<KnownRule, E> {
                known_rules()
                    .find(|t| t.rule == v)
                    .map(KnownRule)
                    .ok_or_else(|| E::invalid_value(serde::de::Unexpected::Str(v), &self))
            }
        }
        deserializer.deserialize_str(Name)
    }
}

/// "K = 1.00000, L = 0.200000 s, T1 = 2.00000 s, T2 = 0.500000 s".
///
/// # Examples
/// ```
/// use kendali::tuning::SopdtParameters;
/// let m = SopdtParameters { gain: 1.0, dead_time: 0.2, time_constant: 2.0, second_time_constant: 0.5 };
/// assert_eq!(m.to_string(), "K = 1.00000, L = 0.200000 s, T1 = 2.00000 s, T2 = 0.500000 s");
/// ```
impl core::fmt::Display for SopdtParameters {
    fn fmt(&self, f: &mut core::fmt::Formatter<'_>) -> core::fmt::Result {
        use crate::format::Num;
        write!(
            f,
            "K = {}, L = {} s, T1 = {} s, T2 = {} s",
            Num(self.gain),
            Num(self.dead_time),
            Num(self.time_constant),
            Num(self.second_time_constant)
        )
    }
}

/// "Kv = 0.500000 1/s, L = 1.00000 s" (the model Kv·e^(−Ls)/s).
///
/// # Examples
/// ```
/// use kendali::tuning::IpdtParameters;
/// let m = IpdtParameters { velocity_gain: 0.5, dead_time: 1.0 };
/// assert_eq!(m.to_string(), "Kv = 0.500000 1/s, L = 1.00000 s");
/// ```
impl core::fmt::Display for IpdtParameters {
    fn fmt(&self, f: &mut core::fmt::Formatter<'_>) -> core::fmt::Result {
        use crate::format::Num;
        write!(
            f,
            "Kv = {} 1/s, L = {} s",
            Num(self.velocity_gain),
            Num(self.dead_time)
        )
    }
}

/// "Ku = 10.0000, Pu = 2.00000 s".
///
/// # Examples
/// ```
/// use kendali::tuning::UltimateParameters;
/// let u = UltimateParameters { ultimate_gain: 10.0, ultimate_period: 2.0 };
/// assert_eq!(u.to_string(), "Ku = 10.0000, Pu = 2.00000 s");
/// ```
impl core::fmt::Display for UltimateParameters {
    fn fmt(&self, f: &mut core::fmt::Formatter<'_>) -> core::fmt::Result {
        use crate::format::Num;
        write!(
            f,
            "Ku = {}, Pu = {} s",
            Num(self.ultimate_gain),
            Num(self.ultimate_period)
        )
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn typed_errors_on_bad_models() {
        let bad = [
            FopdtParameters {
                gain: 0.0,
                dead_time: 1.0,
                time_constant: 1.0,
            },
            FopdtParameters {
                gain: 1.0,
                dead_time: -1.0,
                time_constant: 1.0,
            },
            FopdtParameters {
                gain: 1.0,
                dead_time: 1.0,
                time_constant: 0.0,
            },
            FopdtParameters {
                gain: f64::NAN,
                dead_time: 1.0,
                time_constant: 1.0,
            },
        ];
        for m in bad {
            assert!(matches!(
                ziegler_nichols_open_loop(ControllerType::Pid, &m),
                Err(Error::InvalidParameter { .. })
            ));
            assert!(matches!(
                cohen_coon(ControllerType::Pi, &m),
                Err(Error::InvalidParameter { .. })
            ));
        }
        let m = FopdtParameters {
            gain: 1.0,
            dead_time: 1.0,
            time_constant: 1.0,
        };
        assert!(matches!(
            amigo(ControllerType::P, &m),
            Err(Error::MethodNotApplicable { .. })
        ));
    }
}
