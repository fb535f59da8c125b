//! Closed-loop simulation: a plant, a sampled (or continuous) controller, set points,
//! disturbances, actuator limits and measurement noise.
//!
//! # The loop (sampled controller, zero-order hold)
//! With sample time Ts and t_k = k·Ts, k = 0, 1, …, N (N = round(duration/Ts)):
//! ```text
//! y_k   = h(x_k, u_{k−1} + d_in(t_k)) + d_out(t_k)          plant output (u_{−1} = 0)
//! ym_k  = y_k + n_k                                         measurement, n_k ~ N(0, σ²) seeded
//! v_k   = controller.update(r(t_k), ym_k, Ts)                the controller's command
//! u_k   = clamp(v_k limited to |u_k − u_{k−1}| ≤ rate·Ts, u_min, u_max)   actuator
//! x(t)  on [t_k, t_{k+1}]:  x' = f(x, u_k + d_in(t))         integrated by RK4 or Dopri5
//! ```
//! The actuator holds u_k over the interval (ZOH); input disturbances d_in(t) are evaluated
//! inside the integration (a step inside an interval is resolved by Dopri5's step control and
//! smeared by RK4 over one substep); output disturbances and noise are sampled at t_k. The
//! output map is evaluated with the input held at the previous sample (no algebraic loop
//! through a feed-through D). Every record (t, y, u, r, x) has N + 1 samples; u_k is the
//! actuator value applied from t_k on, so `StepInfo::from_samples(result.t(), result.y(0), ..)`
//! reads the response directly.
//!
//! # Plants
//! The plant is anything that implements [`Plant`]: a [`NumericModel`] (a nonlinear model, a
//! study plant, an [`LtiModel`]) or, directly, a continuous [`StateSpace`],
//! [`TransferFunction`] or [`DelayedTransferFunction`]. A plant with dead time L sees the
//! actuator output and the input disturbance delayed, w(t) = u(t − L) + d_in(t − L). With
//! L = (d + f)·Ts (d whole samples, 0 ≤ f < 1) the delayed held input switches inside each
//! interval at t_k + f·Ts, from u_(k−d−1) to u_(k−d); the loop integrates the two pieces
//! separately, so the delay is applied exactly (no Padé approximation) and only the
//! integrator's error remains. The last d + 2 actuator values are kept, at most
//! [`MAX_DELAY_SAMPLES`] + 2.
//!
//! # Two sets of limits
//! The [`Actuator`] limits model the hardware and act after the controller; a controller
//! never sees them. A [`Pid`](crate::Pid)'s anti-windup acts on its *own* output limits
//! (`PidOptions::output_min/max`): set both to the actuator's range, or limiting only the
//! actuator gives integrator windup.
//!
//! # A continuous controller
//! [`simulate_continuous`] integrates a controller given as a [`NumericModel`] (inputs: the
//! errors r − y, one per plant output; outputs: the plant inputs) together with the plant,
//! u = sat(h_c(x_c, r − y)), with the plant output evaluated at u = 0 (the plant must have no
//! feed-through). Noise and output disturbances are sampled and held per Ts; rate limits
//! need an actuator state and are not supported there.
//!
//! # Allocation
//! All buffers (records, solver storage) are allocated before the loop. With a fixed-size
//! state `[f64; N]`, a model and controller that do not allocate, the loop itself does not
//! touch the heap (`tests/simulate_alloc.rs` counts).
//!
//! # Example
//! ```
//! use kendali::control::{ParallelGains, Pid, PidOptions};
//! use kendali::plants::DcMotor;
//! use kendali::simulate::{simulate, Signal, SimulationOptions};
//! use kendali::{StepInfo, StepInfoOptions};
//! let motor = DcMotor::published();
//! let mut pid = Pid::new(ParallelGains { kp: 10.0, ki: 40.0, kd: 0.5 }, PidOptions::default())?;
//! let options = SimulationOptions {
//!     sample_time: 1e-3,
//!     duration: 5.0,
//!     setpoint: vec![Signal::step(0.0, 1.0)],
//!     ..Default::default()
//! };
//! let result = simulate(&motor, &mut pid, [0.0, 0.0], &options)?;
//! let info = StepInfo::from_samples(result.t(), result.y(0), StepInfoOptions::default())?;
//! assert!((result.y(0).last().unwrap() - 1.0).abs() < 1e-3 && info.settling_time.unwrap() < 3.0);
//! # Ok::<(), kendali::Error>(())
//! ```

use crate::control::Controller;
use crate::delay::DelayedTransferFunction;
use crate::integrate::{
    check_dimension, max_abs, Dopri5, Dopri5Options, FixedStep, IntegrationStats, OdeSystem, Rk4,
    StabilityGuard, StateVector,
};
use crate::linearize::{LtiModel, NumericModel, MAX_INPUTS};
use crate::{Error, Result, StateSpace, TransferFunction};

/// The most plant outputs the simulator keeps on the stack.
pub const MAX_OUTPUTS: usize = 16;

/// Default of [`SimulationOptions::max_samples`]: the most samples N + 1 = round(duration/Ts) + 1
/// a run records (10⁷: 1 h at 0.36 ms). The records take about
/// `8·(1 + 3·outputs + inputs + states)` bytes per sample (≈ 0.5 GB at this limit for a
/// 2-state SISO plant); the count is checked before anything is allocated.
pub const MAX_SIMULATION_SAMPLES: usize = 10_000_000;

/// The most integrator steps a run may take in total (a bound on its run time): with RK4,
/// samples × substeps, checked before the run; with Dopri5, accepted plus rejected steps
/// summed over the intervals (each interval's `max_steps` is capped at this too).
pub const MAX_SIMULATION_STEPS: usize = 1_000_000_000;

/// The most samples a plant's input delay may span ([`simulate`] keeps that many past
/// actuator values; a delay longer than the run costs only the run's length).
pub const MAX_DELAY_SAMPLES: usize = 1_000_000;

/// What [`simulate`] and [`simulate_continuous`] accept as the plant: any [`NumericModel`]
/// (every [`NonlinearModel`](crate::NonlinearModel), e.g. the [`plants`](crate::plants) and
/// [`LtiModel`]), and the LTI model types directly — a continuous [`StateSpace`], a
/// [`TransferFunction`] (through [`TransferFunction::to_state_space`]) and a
/// [`DelayedTransferFunction`] (its rational part, with the dead time on the input).
///
/// The simulator calls [`realize`](Plant::realize) once, before the loop. For an LTI plant
/// the state `x0` is that of the realisation: for a transfer function, the controllable
/// canonical form of [`TransferFunction::to_state_space`] (zeros for a plant at rest).
///
/// # Examples
/// The same plant as a transfer function and as a state-space model gives the same loop:
/// ```
/// use kendali::control::{ParallelGains, Pid, PidOptions};
/// use kendali::simulate::{simulate, Signal, SimulationOptions};
/// use kendali::{DelayedTransferFunction, TransferFunction};
/// let g = TransferFunction::new(&[1.0], &[1.0, 3.0, 2.0])?; // 1/((s + 1)(s + 2))
/// let o = SimulationOptions { sample_time: 0.01, duration: 5.0, setpoint: vec![Signal::step(0.0, 1.0)], ..Default::default() };
/// let pid = Pid::new(ParallelGains { kp: 4.0, ki: 3.0, kd: 0.5 }, PidOptions::default())?;
/// let a = simulate(&g, &mut pid.clone(), [0.0; 2], &o)?;
/// let b = simulate(&g.to_state_space()?, &mut pid.clone(), [0.0; 2], &o)?;
/// assert_eq!(a.y(0), b.y(0));
/// // With 0.2 s of dead time nothing arrives before t = 0.2 s (sample 20).
/// let d = simulate(&DelayedTransferFunction::new(g, 0.2)?, &mut pid.clone(), [0.0; 2], &o)?;
/// assert!(d.y(0)[..=20].iter().all(|&y| y == 0.0) && d.y(0)[21] > 0.0);
/// # Ok::<(), kendali::Error>(())
/// ```
pub trait Plant {
    /// The model integrated between samples.
    type Model: NumericModel + ?Sized;
    /// What [`realize`](Plant::realize) returns: a reference for a model, an owned
    /// realisation for an LTI type.
    type Realization<'a>: core::ops::Deref<Target = Self::Model>
    where
        Self: 'a;
    /// The model to integrate.
    ///
    /// # Errors
    /// For the LTI types: [`Error::WrongTimeDomain`] for a discrete-time model,
    /// [`Error::Improper`] for an improper transfer function.
    fn realize(&self) -> Result<Self::Realization<'_>>;
    /// Dead time on every input, seconds (≥ 0); 0 unless the plant has one.
    fn input_delay(&self) -> f64 {
        0.0
    }
}

impl<M: NumericModel + ?Sized> Plant for M {
    type Model = M;
    type Realization<'a>
        = &'a M
    where
        M: 'a;
    fn realize(&self) -> Result<&M> {
        Ok(self)
    }
}

impl Plant for StateSpace {
    type Model = LtiModel;
    type Realization<'a> = Box<LtiModel>;
    fn realize(&self) -> Result<Box<LtiModel>> {
        Ok(Box::new(LtiModel::new(self.clone())?))
    }
}

impl Plant for TransferFunction {
    type Model = LtiModel;
    type Realization<'a> = Box<LtiModel>;
    fn realize(&self) -> Result<Box<LtiModel>> {
        if self.is_discrete() {
            return Err(Error::WrongTimeDomain {
                operation: "simulate (a plant integrated in continuous time)",
                needed: "continuous",
            });
        }
        Ok(Box::new(LtiModel::new(self.to_state_space()?)?))
    }
}

impl Plant for DelayedTransferFunction {
    type Model = LtiModel;
    type Realization<'a> = Box<LtiModel>;
    fn realize(&self) -> Result<Box<LtiModel>> {
        self.rational().realize()
    }
    fn input_delay(&self) -> f64 {
        self.delay()
    }
}

/// The input delay L = (d + f)·Ts as whole samples d and a fraction f ∈ [0, 1) (a ratio
/// within 1e-9 of an integer counts as that integer, so 0.3 s on 0.1 s is 3 samples).
fn split_delay(delay: f64, ts: f64) -> Result<(usize, f64)> {
    if !(delay.is_finite() && delay >= 0.0) {
        return Err(Error::InvalidParameter {
            name: "input delay",
            value: delay,
            reason: "a plant's dead time must be finite and >= 0 (seconds)",
        });
    }
    let ratio = delay / ts;
    let nearest = ratio.round();
    let (whole, fraction) = if (ratio - nearest).abs() <= 1e-9 * nearest.max(1.0) {
        (nearest, 0.0)
    } else {
        (
            ratio.floor(),
            (ratio - ratio.floor()).clamp(0.0, 1.0 - f64::EPSILON),
        )
    };
    crate::error::check_count(
        "input delay in samples (delay / sample_time)",
        whole,
        MAX_DELAY_SAMPLES,
    )?;
    Ok((whole as usize, fraction))
}

/// A scalar signal of time: set points and disturbances.
///
/// # Examples
/// ```
/// use kendali::simulate::Signal;
/// let s = Signal::Steps(vec![(1.0, 2.0), (3.0, -0.5)]);
/// assert_eq!((s.value(0.5), s.value(1.0), s.value(4.0)), (0.0, 2.0, 1.5));
/// let p = Signal::PulseTrain { amplitude: 1.0, period: 5.0, width: 0.1, start: 1.0 };
/// assert_eq!((p.value(1.05), p.value(1.2), p.value(6.0)), (1.0, 0.0, 1.0));
/// let f = Signal::function(|t| 2.0 * t);
/// assert_eq!(f.value(3.0), 6.0);
/// ```
pub enum Signal<'a> {
    /// Zero for all t.
    Zero,
    /// A sum of steps `(time, size)`: the value is Σ size over the steps with time ≤ t.
    Steps(Vec<(f64, f64)>),
    /// Rectangular pulses of `amplitude` lasting `width` seconds, one every `period`
    /// seconds from `start` on (e.g. "1° every 5 s").
    PulseTrain {
        /// Height.
        amplitude: f64,
        /// Time between pulse starts, s (> 0).
        period: f64,
        /// Duration of each pulse, s (0 < width ≤ period).
        width: f64,
        /// Start of the first pulse, s.
        start: f64,
    },
    /// Any function of time (must not allocate for the allocation-free path); `Send + Sync`
    /// so that options holding it can cross threads.
    Function(Box<dyn Fn(f64) -> f64 + Send + Sync + 'a>),
}

impl core::fmt::Debug for Signal<'_> {
    fn fmt(&self, f: &mut core::fmt::Formatter<'_>) -> core::fmt::Result {
        match self {
            Signal::Zero => f.write_str("Zero"),
            Signal::Steps(s) => f.debug_tuple("Steps").field(s).finish(),
            Signal::PulseTrain {
                amplitude,
                period,
                width,
                start,
            } => f
                .debug_struct("PulseTrain")
                .field("amplitude", amplitude)
                .field("period", period)
                .field("width", width)
                .field("start", start)
                .finish(),
            Signal::Function(_) => f.write_str("Function(..)"),
        }
    }
}

impl<'a> Signal<'a> {
    /// One step of `size` at `time`.
    ///
    /// # Examples
    /// ```
    /// use kendali::simulate::Signal;
    /// assert_eq!(Signal::step(2.0, 5.0).value(2.0), 5.0);
    /// ```
    #[must_use]
    pub fn step(time: f64, size: f64) -> Self {
        Signal::Steps(vec![(time, size)])
    }

    /// A signal from a closure.
    ///
    /// # Examples
    /// ```
    /// use kendali::simulate::Signal;
    /// assert_eq!(Signal::function(|t| t * t).value(3.0), 9.0);
    /// ```
    pub fn function(f: impl Fn(f64) -> f64 + Send + Sync + 'a) -> Self {
        Signal::Function(Box::new(f))
    }

    /// The value at time `t`.
    ///
    /// # Examples
    /// ```
    /// use kendali::simulate::Signal;
    /// assert_eq!(Signal::Zero.value(1.0), 0.0);
    /// ```
    #[inline]
    #[must_use]
    pub fn value(&self, t: f64) -> f64 {
        match self {
            Signal::Zero => 0.0,
            Signal::Steps(steps) => steps
                .iter()
                .filter(|(time, _)| t >= *time)
                .map(|(_, size)| size)
                .sum(),
            Signal::PulseTrain {
                amplitude,
                period,
                width,
                start,
            } => {
                if t < *start {
                    return 0.0;
                }
                let phase = (t - start) % period;
                if phase < *width {
                    *amplitude
                } else {
                    0.0
                }
            }
            Signal::Function(f) => f(t),
        }
    }

    fn validate(&self) -> Result<()> {
        let bad = |name, value, reason| {
            Err(Error::InvalidParameter {
                name,
                value,
                reason,
            })
        };
        match self {
            Signal::Steps(steps) => {
                for &(t, s) in steps {
                    if !(t.is_finite() && s.is_finite()) {
                        return bad(
                            "step",
                            if t.is_finite() { s } else { t },
                            "step times and sizes must be finite",
                        );
                    }
                }
                Ok(())
            }
            Signal::PulseTrain {
                amplitude,
                period,
                width,
                start,
            } => {
                if !(period.is_finite() && *period > 0.0) {
                    return bad("period", *period, "the pulse period must be finite and > 0");
                }
                if !(width.is_finite() && *width > 0.0 && width <= period) {
                    return bad("width", *width, "the pulse width must be in (0, period]");
                }
                if !(amplitude.is_finite() && start.is_finite()) {
                    return bad(
                        "amplitude",
                        *amplitude,
                        "amplitude and start must be finite",
                    );
                }
                Ok(())
            }
            _ => Ok(()),
        }
    }
}

#[inline]
fn channel(signals: &[Signal<'_>], i: usize, t: f64) -> f64 {
    signals.get(i).map_or(0.0, |s| s.value(t))
}

/// Actuator limits, applied to every plant input.
///
/// # Examples
/// ```
/// use kendali::simulate::Actuator;
/// let a = Actuator { min: -5.0, max: 5.0, ..Default::default() };
/// assert!(a.rate.is_infinite());
/// ```
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Actuator {
    /// Lower limit; default −∞.
    pub min: f64,
    /// Upper limit; default +∞.
    pub max: f64,
    /// Largest |du/dt| (units per second), > 0; default ∞. Applied per sample as
    /// |u_k − u_{k−1}| ≤ rate·Ts.
    pub rate: f64,
}

impl Default for Actuator {
    fn default() -> Self {
        Self {
            min: f64::NEG_INFINITY,
            max: f64::INFINITY,
            rate: f64::INFINITY,
        }
    }
}

/// Gaussian measurement noise from a seeded [`Pcg32`] generator.
///
/// # Examples
/// ```
/// use kendali::simulate::MeasurementNoise;
/// let n = MeasurementNoise { std_dev: vec![0.01], seed: 7 };
/// assert_eq!(n.std_dev.len(), 1);
/// ```
#[derive(Debug, Clone, PartialEq)]
pub struct MeasurementNoise {
    /// Standard deviation per output (one value = the same for every output).
    pub std_dev: Vec<f64>,
    /// Seed of the generator; the same seed gives the same noise sequence.
    pub seed: u64,
}

/// How the plant is integrated between samples.
///
/// # Examples
/// ```
/// use kendali::simulate::Integrator;
/// assert_eq!(Integrator::default(), Integrator::Rk4 { substeps: 1 });
/// ```
#[derive(Debug, Clone, PartialEq)]
pub enum Integrator {
    /// Classic RK4 with `substeps` equal steps per sample interval (≥ 1).
    Rk4 {
        /// Steps per sample interval.
        substeps: usize,
    },
    /// Adaptive Dormand–Prince 5(4), restarted at every sample (the input jumps there).
    Dopri5(Dopri5Options),
}

impl Default for Integrator {
    fn default() -> Self {
        Integrator::Rk4 { substeps: 1 }
    }
}

/// Options of [`simulate`] and [`simulate_continuous`]; construct with struct-update syntax
/// from [`Default`].
///
/// Signal vectors are per channel (set points and output disturbances per plant output,
/// input disturbances per plant input); missing channels are zero.
///
/// # Examples
/// ```
/// use kendali::simulate::SimulationOptions;
/// let o = SimulationOptions::default();
/// assert_eq!((o.sample_time, o.duration), (1e-3, 10.0));
/// ```
#[derive(Debug)]
pub struct SimulationOptions<'a> {
    /// Controller sample time Ts, s (> 0). Default 1e-3.
    pub sample_time: f64,
    /// Simulated time, s (≥ Ts). Default 10.
    pub duration: f64,
    /// Set point per plant output. Default none (zero).
    pub setpoint: Vec<Signal<'a>>,
    /// Additive disturbance per plant input, at the plant (after the actuator).
    pub input_disturbance: Vec<Signal<'a>>,
    /// Additive disturbance per plant output.
    pub output_disturbance: Vec<Signal<'a>>,
    /// Actuator saturation and rate limit.
    pub actuator: Actuator,
    /// Measurement noise (default none).
    pub noise: Option<MeasurementNoise>,
    /// Integrator between samples (default RK4, one step per sample).
    pub integrator: Integrator,
    /// The most samples a run may record (checked before allocating). Default
    /// [`MAX_SIMULATION_SAMPLES`]; raise it for longer runs if the memory is there.
    pub max_samples: usize,
}

impl Default for SimulationOptions<'_> {
    fn default() -> Self {
        Self {
            sample_time: 1e-3,
            duration: 10.0,
            setpoint: Vec::new(),
            input_disturbance: Vec::new(),
            output_disturbance: Vec::new(),
            actuator: Actuator::default(),
            noise: None,
            integrator: Integrator::default(),
            max_samples: MAX_SIMULATION_SAMPLES,
        }
    }
}

impl SimulationOptions<'_> {
    fn samples(&self) -> Result<usize> {
        let ts = self.sample_time;
        if !(ts.is_finite() && ts > 0.0) {
            return Err(Error::InvalidParameter {
                name: "sample_time",
                value: ts,
                reason: "the sample time must be finite and > 0",
            });
        }
        if !(self.duration.is_finite() && self.duration >= ts * (1.0 - 1e-12)) {
            return Err(Error::InvalidParameter {
                name: "duration",
                value: self.duration,
                reason: "the duration must be finite and at least one sample time",
            });
        }
        let a = self.actuator;
        if a.min.is_nan() || a.max.is_nan() || a.max < a.min || a.min == f64::INFINITY {
            return Err(Error::InvalidParameter {
                name: "actuator.max",
                value: a.max,
                reason: "actuator limits must satisfy min <= max (use infinities for none)",
            });
        }
        if a.max == f64::NEG_INFINITY {
            return Err(Error::InvalidParameter {
                name: "actuator.max",
                value: a.max,
                reason: "the upper actuator limit must be above -infinity",
            });
        }
        if a.rate.is_nan() || a.rate <= 0.0 {
            return Err(Error::InvalidParameter {
                name: "actuator.rate",
                value: a.rate,
                reason: "the rate limit must be > 0 (infinity for none)",
            });
        }
        if let Integrator::Rk4 { substeps: 0 } = self.integrator {
            return Err(Error::InvalidParameter {
                name: "substeps",
                value: 0.0,
                reason: "RK4 needs at least one step per sample",
            });
        }
        if let Some(noise) = &self.noise {
            if let Some(&s) = noise
                .std_dev
                .iter()
                .find(|s| !(s.is_finite() && **s >= 0.0))
            {
                return Err(Error::InvalidParameter {
                    name: "noise.std_dev",
                    value: s,
                    reason: "a standard deviation must be finite and >= 0",
                });
            }
        }
        for s in self
            .setpoint
            .iter()
            .chain(&self.input_disturbance)
            .chain(&self.output_disturbance)
        {
            s.validate()?;
        }
        // The count in floating point first: duration/Ts may be far beyond usize (1e300/1e-10)
        // and an `as usize` would saturate, and N + 1 overflow.
        let intervals = (self.duration / ts).round();
        let limit = self.max_samples.min(usize::MAX - 1);
        let intervals = crate::error::check_count(
            "samples of the simulation (round(duration / sample_time) + 1)",
            intervals + 1.0,
            limit,
        )?
        .saturating_sub(1);
        if let Integrator::Rk4 { substeps } = self.integrator {
            let steps = intervals.checked_mul(substeps);
            if steps.is_none_or(|s| s > MAX_SIMULATION_STEPS) {
                return Err(Error::TooLarge {
                    what: "RK4 steps of the simulation (samples x substeps)",
                    requested: steps.unwrap_or(usize::MAX),
                    limit: MAX_SIMULATION_STEPS,
                });
            }
        }
        Ok(intervals)
    }
}

/// The recorded closed-loop run: N + 1 samples at t_k = k·Ts.
///
/// # Examples
/// ```
/// use kendali::control::{ParallelGains, Pid, PidOptions};
/// use kendali::plants::DualRotorBeam;
/// use kendali::simulate::{simulate, Signal, SimulationOptions};
/// let mut pid = Pid::new(ParallelGains { kp: 20.0, ki: 5.0, kd: 5.0 }, PidOptions::default())?;
/// let o = SimulationOptions { duration: 1.0, setpoint: vec![Signal::step(0.0, 0.1)], ..Default::default() };
/// let r = simulate(&DualRotorBeam::published(), &mut pid, [0.0, 0.0], &o)?;
/// assert_eq!((r.len(), r.t()[1000], r.r(0)[5]), (1001, 1.0, 0.1));
/// assert_eq!(r.x().len(), 1001);
/// assert_eq!(r.stats().rhs_evaluations, 4000); // RK4, one step per sample
/// # Ok::<(), kendali::Error>(())
/// ```
#[derive(Debug, Clone)]
pub struct SimulationResult<S> {
    t: Vec<f64>,
    y: Vec<Vec<f64>>,
    measured: Vec<Vec<f64>>,
    u: Vec<Vec<f64>>,
    r: Vec<Vec<f64>>,
    x: Vec<S>,
    stats: IntegrationStats,
}

impl<S> SimulationResult<S> {
    /// Sample times.
    ///
    /// # Examples
    /// ```
    /// use kendali::control::{ParallelGains, Pid, PidOptions};
    /// use kendali::plants::DcMotor;
    /// use kendali::simulate::{simulate, Signal, SimulationOptions};
    /// let mut pid = Pid::new(ParallelGains { kp: 1.0, ki: 0.0, kd: 0.0 }, PidOptions::default())?;
    /// let o = SimulationOptions { duration: 0.01, setpoint: vec![Signal::step(0.0, 1.0)], ..Default::default() };
    /// let r = simulate(&DcMotor::published(), &mut pid, [0.0, 0.0], &o)?;
    /// assert_eq!(r.t()[1], 0.001);
    /// # Ok::<(), kendali::Error>(())
    /// ```
    #[must_use]
    pub fn t(&self) -> &[f64] {
        &self.t
    }
    /// Number of samples.
    ///
    /// # Examples
    /// ```
    /// use kendali::control::{ParallelGains, Pid, PidOptions};
    /// use kendali::plants::DcMotor;
    /// use kendali::simulate::{simulate, Signal, SimulationOptions};
    /// let mut pid = Pid::new(ParallelGains { kp: 1.0, ki: 0.0, kd: 0.0 }, PidOptions::default())?;
    /// let o = SimulationOptions { duration: 0.01, setpoint: vec![Signal::step(0.0, 1.0)], ..Default::default() };
    /// let r = simulate(&DcMotor::published(), &mut pid, [0.0, 0.0], &o)?;
    /// assert_eq!(r.len(), 11);
    /// # Ok::<(), kendali::Error>(())
    /// ```
    #[must_use]
    pub fn len(&self) -> usize {
        self.t.len()
    }
    /// Whether there are no samples (never, for a successful run).
    ///
    /// # Examples
    /// ```
    /// use kendali::control::{ParallelGains, Pid, PidOptions};
    /// use kendali::plants::DcMotor;
    /// use kendali::simulate::{simulate, Signal, SimulationOptions};
    /// let mut pid = Pid::new(ParallelGains { kp: 1.0, ki: 0.0, kd: 0.0 }, PidOptions::default())?;
    /// let o = SimulationOptions { duration: 0.01, setpoint: vec![Signal::step(0.0, 1.0)], ..Default::default() };
    /// let r = simulate(&DcMotor::published(), &mut pid, [0.0, 0.0], &o)?;
    /// assert!(!r.is_empty());
    /// # Ok::<(), kendali::Error>(())
    /// ```
    #[must_use]
    pub fn is_empty(&self) -> bool {
        self.t.is_empty()
    }
    /// Plant output `i` (with the output disturbance, without noise).
    ///
    /// # Panics
    /// If `i` is not below the number of plant outputs.
    ///
    /// # Examples
    /// ```
    /// use kendali::control::{ParallelGains, Pid, PidOptions};
    /// use kendali::plants::DcMotor;
    /// use kendali::simulate::{simulate, Signal, SimulationOptions};
    /// let mut pid = Pid::new(ParallelGains { kp: 1.0, ki: 0.0, kd: 0.0 }, PidOptions::default())?;
    /// let o = SimulationOptions { duration: 0.01, setpoint: vec![Signal::step(0.0, 1.0)], ..Default::default() };
    /// let r = simulate(&DcMotor::published(), &mut pid, [0.0, 0.0], &o)?;
    /// assert_eq!(r.y(0)[0], 0.0);
    /// # Ok::<(), kendali::Error>(())
    /// ```
    #[track_caller]
    #[must_use]
    pub fn y(&self, i: usize) -> &[f64] {
        &self.y[i]
    }
    /// What the controller measured on output `i` (plant output plus noise).
    ///
    /// # Panics
    /// If `i` is not below the number of plant outputs.
    ///
    /// # Examples
    /// ```
    /// use kendali::control::{ParallelGains, Pid, PidOptions};
    /// use kendali::plants::DcMotor;
    /// use kendali::simulate::{simulate, Signal, SimulationOptions};
    /// let mut pid = Pid::new(ParallelGains { kp: 1.0, ki: 0.0, kd: 0.0 }, PidOptions::default())?;
    /// let o = SimulationOptions { duration: 0.01, setpoint: vec![Signal::step(0.0, 1.0)], ..Default::default() };
    /// let r = simulate(&DcMotor::published(), &mut pid, [0.0, 0.0], &o)?;
    /// assert_eq!(r.measured(0), r.y(0)); // no noise
    /// # Ok::<(), kendali::Error>(())
    /// ```
    #[track_caller]
    #[must_use]
    pub fn measured(&self, i: usize) -> &[f64] {
        &self.measured[i]
    }
    /// Actuator value on plant input `i` (after the limits; held from each t_k).
    ///
    /// # Panics
    /// If `i` is not below the number of plant inputs.
    ///
    /// # Examples
    /// ```
    /// use kendali::control::{ParallelGains, Pid, PidOptions};
    /// use kendali::plants::DcMotor;
    /// use kendali::simulate::{simulate, Signal, SimulationOptions};
    /// let mut pid = Pid::new(ParallelGains { kp: 1.0, ki: 0.0, kd: 0.0 }, PidOptions::default())?;
    /// let o = SimulationOptions { duration: 0.01, setpoint: vec![Signal::step(0.0, 1.0)], ..Default::default() };
    /// let r = simulate(&DcMotor::published(), &mut pid, [0.0, 0.0], &o)?;
    /// assert_eq!(r.u(0)[0], 1.0); // P = 1·(1 − 0)
    /// # Ok::<(), kendali::Error>(())
    /// ```
    #[track_caller]
    #[must_use]
    pub fn u(&self, i: usize) -> &[f64] {
        &self.u[i]
    }
    /// Set point of output `i`.
    ///
    /// # Panics
    /// If `i` is not below the number of plant outputs.
    ///
    /// # Examples
    /// ```
    /// use kendali::control::{ParallelGains, Pid, PidOptions};
    /// use kendali::plants::DcMotor;
    /// use kendali::simulate::{simulate, Signal, SimulationOptions};
    /// let mut pid = Pid::new(ParallelGains { kp: 1.0, ki: 0.0, kd: 0.0 }, PidOptions::default())?;
    /// let o = SimulationOptions { duration: 0.01, setpoint: vec![Signal::step(0.0, 1.0)], ..Default::default() };
    /// let r = simulate(&DcMotor::published(), &mut pid, [0.0, 0.0], &o)?;
    /// assert_eq!(r.r(0)[3], 1.0);
    /// # Ok::<(), kendali::Error>(())
    /// ```
    #[track_caller]
    #[must_use]
    pub fn r(&self, i: usize) -> &[f64] {
        &self.r[i]
    }
    /// Plant states (for [`simulate_continuous`], plant then controller states).
    ///
    /// # Examples
    /// ```
    /// use kendali::control::{ParallelGains, Pid, PidOptions};
    /// use kendali::plants::DcMotor;
    /// use kendali::simulate::{simulate, Signal, SimulationOptions};
    /// let mut pid = Pid::new(ParallelGains { kp: 1.0, ki: 0.0, kd: 0.0 }, PidOptions::default())?;
    /// let o = SimulationOptions { duration: 0.01, setpoint: vec![Signal::step(0.0, 1.0)], ..Default::default() };
    /// let r = simulate(&DcMotor::published(), &mut pid, [0.0, 0.0], &o)?;
    /// assert_eq!(r.x()[0], [0.0, 0.0]);
    /// # Ok::<(), kendali::Error>(())
    /// ```
    #[must_use]
    pub fn x(&self) -> &[S] {
        &self.x
    }
    /// Integration work summed over the run.
    ///
    /// # Examples
    /// ```
    /// use kendali::control::{ParallelGains, Pid, PidOptions};
    /// use kendali::plants::DcMotor;
    /// use kendali::simulate::{simulate, Signal, SimulationOptions};
    /// let mut pid = Pid::new(ParallelGains { kp: 1.0, ki: 0.0, kd: 0.0 }, PidOptions::default())?;
    /// let o = SimulationOptions { duration: 0.01, setpoint: vec![Signal::step(0.0, 1.0)], ..Default::default() };
    /// let r = simulate(&DcMotor::published(), &mut pid, [0.0, 0.0], &o)?;
    /// assert_eq!(r.stats().rhs_evaluations, 40);
    /// # Ok::<(), kendali::Error>(())
    /// ```
    #[must_use]
    pub fn stats(&self) -> IntegrationStats {
        self.stats
    }
}

/// The plant over one sample interval with a held input (plus the input disturbance, both
/// delayed by the plant's input delay).
struct HeldPlant<'p, 's, M: ?Sized> {
    plant: &'p M,
    u: [f64; MAX_INPUTS],
    m: usize,
    disturbance: &'p [Signal<'s>],
    delay: f64,
}

impl<M: NumericModel + ?Sized> OdeSystem for HeldPlant<'_, '_, M> {
    fn dimension(&self) -> usize {
        self.plant.states()
    }
    #[inline]
    fn rhs(&self, t: f64, x: &[f64], dxdt: &mut [f64]) {
        let mut u = self.u;
        if !self.disturbance.is_empty() {
            for (i, ui) in u.iter_mut().enumerate().take(self.m) {
                *ui += channel(self.disturbance, i, t - self.delay);
            }
        }
        self.plant.dynamics(x, &u[..self.m], dxdt);
    }
    fn is_autonomous(&self) -> bool {
        self.disturbance.is_empty()
    }
}

fn check_sizes(m: usize, p: usize, o: &SimulationOptions<'_>) -> Result<()> {
    if m > MAX_INPUTS || p > MAX_OUTPUTS {
        return Err(Error::DimensionMismatch {
            what: "plant (outputs, inputs) within (MAX_OUTPUTS, MAX_INPUTS)",
            expected: (MAX_OUTPUTS, MAX_INPUTS),
            found: (p, m),
        });
    }
    for (what, len, limit) in [
        (
            "setpoint signals (one per plant output)",
            o.setpoint.len(),
            p,
        ),
        (
            "output_disturbance signals (one per plant output)",
            o.output_disturbance.len(),
            p,
        ),
        (
            "input_disturbance signals (one per plant input)",
            o.input_disturbance.len(),
            m,
        ),
    ] {
        if len > limit {
            return Err(Error::DimensionMismatch {
                what,
                expected: (limit, 1),
                found: (len, 1),
            });
        }
    }
    if let Some(n) = &o.noise {
        if n.std_dev.len() != 1 && n.std_dev.len() != p {
            return Err(Error::DimensionMismatch {
                what: "noise.std_dev (one value, or one per output)",
                expected: (p, 1),
                found: (n.std_dev.len(), 1),
            });
        }
    }
    Ok(())
}

/// A non-finite state inside an interval: blame an input disturbance that is not finite
/// there (sampled at both ends and the middle) rather than the model or the step.
fn blame_disturbance(e: Error, d: &[Signal<'_>], m: usize, t0: f64, t1: f64) -> Error {
    if !matches!(
        e,
        Error::NonFiniteState { .. } | Error::ModelNonFinite { .. }
    ) {
        return e;
    }
    for (i, signal) in d.iter().enumerate().take(m) {
        if [t0, 0.5 * (t0 + t1), t1]
            .iter()
            .any(|&t| !signal.value(t).is_finite())
        {
            return Error::NonFinite {
                what: "input disturbance signal value (index = input channel)",
                index: i,
            };
        }
    }
    e
}

/// Errors if a signal function returned a non-finite value at this sample (a set point, an
/// output disturbance, or an input disturbance seen through `uy`), or the output is not finite.
fn check_signal_values(r: &[f64], y: &[f64], uy: &[f64]) -> Result<()> {
    if let Some(index) = r.iter().position(|v| !v.is_finite()) {
        return Err(Error::NonFinite {
            what: "set point signal value (index = output channel)",
            index,
        });
    }
    if let Some(index) = uy.iter().position(|v| !v.is_finite()) {
        return Err(Error::NonFinite {
            what: "input disturbance signal value (index = input channel)",
            index,
        });
    }
    if let Some(index) = y.iter().position(|v| !v.is_finite()) {
        return Err(Error::NonFinite {
            what: "plant output plus output disturbance (index = output channel)",
            index,
        });
    }
    Ok(())
}

/// [`check_signal_values`] for the set point and the input disturbance of a continuous
/// simulation at a time between samples (the integrator evaluates them there).
fn check_signals_at(options: &SimulationOptions<'_>, p: usize, m: usize, t: f64) -> Result<()> {
    let (mut r, mut ud) = ([0.0; MAX_OUTPUTS], [0.0; MAX_INPUTS]);
    for (i, v) in r.iter_mut().enumerate().take(p) {
        *v = channel(&options.setpoint, i, t);
    }
    for (i, v) in ud.iter_mut().enumerate().take(m) {
        *v = channel(&options.input_disturbance, i, t);
    }
    check_signal_values(&r[..p], &[], &ud[..m])
}

/// Records sized for `samples` entries, allocated up front; an allocation the system refuses
/// (a raised `max_samples`) is [`Error::TooLarge`], not an abort.
fn records<S>(samples: usize, p: usize, m: usize) -> Result<SimulationResult<S>> {
    fn buffer<T>(samples: usize) -> Result<Vec<T>> {
        let mut v = Vec::new();
        v.try_reserve_exact(samples).map_err(|_| Error::TooLarge {
            what: "samples of the simulation records (the allocation was refused)",
            requested: samples,
            limit: MAX_SIMULATION_SAMPLES,
        })?;
        Ok(v)
    }
    let rows = |k: usize| (0..k).map(|_| buffer(samples)).collect::<Result<Vec<_>>>();
    Ok(SimulationResult {
        t: buffer(samples)?,
        y: rows(p)?,
        measured: rows(p)?,
        u: rows(m)?,
        r: rows(p)?,
        x: buffer(samples)?,
        stats: IntegrationStats::default(),
    })
}

fn add_stats(total: &mut IntegrationStats, s: IntegrationStats) -> Result<()> {
    total.rhs_evaluations = total.rhs_evaluations.saturating_add(s.rhs_evaluations);
    total.accepted_steps = total.accepted_steps.saturating_add(s.accepted_steps);
    total.rejected_steps = total.rejected_steps.saturating_add(s.rejected_steps);
    if total.steps() > MAX_SIMULATION_STEPS {
        return Err(Error::TooLarge {
            what: "Dopri5 steps of the simulation (summed over the sample intervals)",
            requested: total.steps(),
            limit: MAX_SIMULATION_STEPS,
        });
    }
    Ok(())
}

/// Dopri5 options with the per-interval step budget capped at [`MAX_SIMULATION_STEPS`].
fn bounded(o: &Dopri5Options) -> Dopri5Options {
    let mut o = o.clone();
    o.max_steps = o.max_steps.min(MAX_SIMULATION_STEPS);
    o
}

/// Simulates `plant` under the sampled `controller` from `x0`; see the
/// [module documentation](self) for the loop. The controller is called with
/// `setpoint`/`measurement` slices of length p (plant outputs) and writes m outputs (plant
/// inputs); it is not reset first.
///
/// `plant` is any [`Plant`]: a model, or a continuous [`StateSpace`], [`TransferFunction`]
/// or [`DelayedTransferFunction`] (dead time applied exactly on the input, see the
/// [module documentation](self#plants)). `x0` may be `[f64; N]` (allocation-free loop) or
/// `Vec<f64>`; for an LTI plant it is the state of its realisation (see [`Plant`]).
///
/// # Errors
/// - [`Error::WrongTimeDomain`] for a discrete-time LTI plant, [`Error::Improper`] for an
///   improper transfer function, [`Error::TooLarge`] for a dead time of more than
///   [`MAX_DELAY_SAMPLES`] samples;
/// - [`Error::InvalidParameter`] for invalid options (sample time, limits, signals, noise);
/// - [`Error::DimensionMismatch`] when `x0` or a signal/noise vector does not fit the plant, or
///   the plant has more than [`MAX_INPUTS`] inputs / [`MAX_OUTPUTS`] outputs;
/// - [`Error::NonFinite`] for a non-finite `x0`, a controller that returns NaN, or a signal
///   (set point, disturbance) or plant output that is not finite at a sample;
/// - [`Error::TooLarge`] when the run would record more than
///   [`SimulationOptions::max_samples`] samples (default [`MAX_SIMULATION_SAMPLES`]), or RK4
///   would take more than [`MAX_SIMULATION_STEPS`] steps (both checked before allocating), or
///   Dopri5 takes more than that in total, or the system refuses the records' allocation;
/// - integration errors ([`Error::NonFiniteState`], [`Error::MaxStepsReached`], …) with the
///   time reached, when the loop diverges.
// Channel loops index several parallel buffers at once.
#[allow(clippy::needless_range_loop)]
pub fn simulate<P, C, S>(
    plant: &P,
    controller: &mut C,
    x0: S,
    options: &SimulationOptions<'_>,
) -> Result<SimulationResult<S>>
where
    P: Plant + ?Sized,
    C: Controller<f64> + ?Sized,
    S: StateVector,
{
    let samples = options.samples()?;
    let (delay_samples, delay_fraction) = split_delay(plant.input_delay(), options.sample_time)?;
    let realization = plant.realize()?;
    let plant: &P::Model = &realization;
    let (m, p) = (plant.inputs(), plant.outputs());
    check_sizes(m, p, options)?;
    check_dimension(plant.states(), &x0, "x0 (state length vs plant states)")?;
    crate::error::check_finite("x0", x0.as_slice())?;
    let ts = options.sample_time;
    let act = options.actuator;
    let mut out = records::<S>(samples + 1, p, m)?;
    let mut rk4 = Rk4::<S>::new();
    let mut guard = StabilityGuard::default();
    let mut dopri = match &options.integrator {
        Integrator::Dopri5(o) => Some(Dopri5::<S>::new(bounded(o))?),
        Integrator::Rk4 { .. } => None,
    };
    let substeps = match options.integrator {
        Integrator::Rk4 { substeps } => substeps,
        Integrator::Dopri5(_) => 1,
    };
    let mut rng = options.noise.as_ref().map(|n| Pcg32::new(n.seed));
    let delay = plant_delay(delay_samples, delay_fraction, ts);
    let mut held = HeldPlant {
        plant,
        u: [0.0; MAX_INPUTS],
        m,
        disturbance: &options.input_disturbance,
        delay,
    };
    // The delay line: actuator values u_j at slot j mod len, for the last len samples
    // (u_j = 0 for j < 0); a delay longer than the run never delivers, so len is capped.
    let line_len = delay_samples.min(samples + 1) + 2;
    let mut line = vec![0.0; line_len * m];
    let delayed = |line: &[f64], j: isize, i: usize| -> f64 {
        if j < 0 {
            0.0
        } else {
            line[(j as usize % line_len) * m + i]
        }
    };
    let mut actuator = [0.0; MAX_INPUTS];
    let mut x = x0;
    let mut uy = [0.0; MAX_INPUTS];
    let mut y = [0.0; MAX_OUTPUTS];
    let mut ym = [0.0; MAX_OUTPUTS];
    let mut r = [0.0; MAX_OUTPUTS];
    let mut v = [0.0; MAX_INPUTS];
    for k in 0..=samples {
        let t = k as f64 * ts;
        // Output with the input held at the previous sample.
        for (i, ui) in uy.iter_mut().enumerate().take(m) {
            *ui = held.u[i] + channel(&options.input_disturbance, i, t - delay);
        }
        plant.output(x.as_slice(), &uy[..m], &mut y[..p]);
        for i in 0..p {
            y[i] += channel(&options.output_disturbance, i, t);
            ym[i] = y[i];
            r[i] = channel(&options.setpoint, i, t);
        }
        check_signal_values(&r[..p], &y[..p], &uy[..m])?;
        if let (Some(rng), Some(noise)) = (rng.as_mut(), options.noise.as_ref()) {
            for (i, v) in ym.iter_mut().enumerate().take(p) {
                let s = if noise.std_dev.len() == 1 {
                    noise.std_dev[0]
                } else {
                    noise.std_dev[i]
                };
                *v += s * rng.next_gaussian();
            }
        }
        controller.update(&r[..p], &ym[..p], ts, &mut v[..m]);
        for i in 0..m {
            if v[i].is_nan() {
                // clamp passes NaN through: refuse instead of feeding it to the plant
                return Err(Error::NonFinite {
                    what: "controller output (a NaN command; index = plant input)",
                    index: i,
                });
            }
            // rate first, range last: the range always holds, also from u₋₁ = 0 outside it
            // (for a previous value inside the range the order does not matter)
            let mut ui = v[i];
            if act.rate.is_finite() {
                let du = act.rate * ts;
                ui = ui.clamp(actuator[i] - du, actuator[i] + du);
            }
            let ui = ui.clamp(act.min, act.max);
            actuator[i] = ui;
            line[(k % line_len) * m + i] = ui;
            out.u[i].push(ui);
        }
        out.t.push(t);
        for i in 0..p {
            out.y[i].push(y[i]);
            out.measured[i].push(ym[i]);
            out.r[i].push(r[i]);
        }
        out.x.push(x.clone());
        if k == samples {
            break;
        }
        let t_next = (k + 1) as f64 * ts;
        // The plant input over [t_k, t_k+1): u(t − L) switches from u_(k−d−1) to u_(k−d)
        // at t_k + f·Ts (see `Plant`); without a delay one piece with u_k.
        let newest = k as isize - delay_samples as isize;
        let switch = delay_fraction * ts;
        let pieces: [(f64, f64, f64, isize); 2] = [
            (t, t + switch, switch, newest - 1),
            (t + switch, t_next, ts - switch, newest),
        ];
        for &(start, end, length, j) in &pieces {
            if length <= 0.0 {
                continue;
            }
            for i in 0..m {
                held.u[i] = delayed(&line, j, i);
            }
            match dopri.as_mut() {
                Some(d) => {
                    let res = d.advance(&held, start, &mut x, end);
                    let budget = add_stats(&mut out.stats, d.stats());
                    res.map_err(|e| {
                        blame_disturbance(e, &options.input_disturbance, m, start, end)
                    })?;
                    budget?;
                }
                None => {
                    let h = length / substeps as f64;
                    for step in 0..substeps {
                        let before = max_abs(x.as_slice());
                        rk4.step(&held, start + step as f64 * h, &mut x, h);
                        if x.as_slice().iter().any(|v| !v.is_finite()) {
                            return Err(blame_disturbance(
                                Error::NonFiniteState { t: end },
                                &options.input_disturbance,
                                m,
                                start,
                                end,
                            ));
                        }
                        guard.check(
                            FixedStep::<S>::stability_estimate(&rk4),
                            max_abs(x.as_slice()) > before,
                            start + step as f64 * h,
                            h,
                        )?;
                    }
                    out.stats.rhs_evaluations += 4 * substeps;
                    out.stats.accepted_steps += substeps;
                }
            }
        }
    }
    Ok(out)
}

/// The delay L = (d + f)·Ts as seconds, exact for a whole number of samples.
fn plant_delay(samples: usize, fraction: f64, ts: f64) -> f64 {
    (samples as f64 + fraction) * ts
}

/// Plant and continuous controller integrated together.
struct Augmented<'p, 's, P: ?Sized, K: ?Sized> {
    plant: &'p P,
    controller: &'p K,
    setpoint: &'p [Signal<'s>],
    input_disturbance: &'p [Signal<'s>],
    /// Output disturbance plus noise of the current sample, held.
    offset: [f64; MAX_OUTPUTS],
    actuator: Actuator,
}

impl<P: NumericModel + ?Sized, K: NumericModel + ?Sized> Augmented<'_, '_, P, K> {
    /// Plant output (at u = 0) plus the held offset, the error e = r − y, and the command u.
    fn signals(&self, t: f64, z: &[f64], y: &mut [f64], e: &mut [f64], u: &mut [f64]) {
        let (n, p, m) = (
            self.plant.states(),
            self.plant.outputs(),
            self.plant.inputs(),
        );
        let zero = [0.0; MAX_INPUTS];
        self.plant.output(&z[..n], &zero[..m], &mut y[..p]);
        for i in 0..p {
            y[i] += self.offset[i];
            e[i] = channel(self.setpoint, i, t) - y[i];
        }
        self.controller.output(&z[n..], &e[..p], &mut u[..m]);
        for v in u.iter_mut().take(m) {
            *v = v.clamp(self.actuator.min, self.actuator.max);
        }
    }
}

impl<P: NumericModel + ?Sized, K: NumericModel + ?Sized> OdeSystem for Augmented<'_, '_, P, K> {
    fn dimension(&self) -> usize {
        self.plant.states() + self.controller.states()
    }
    fn rhs(&self, t: f64, z: &[f64], dz: &mut [f64]) {
        let (n, p, m) = (
            self.plant.states(),
            self.plant.outputs(),
            self.plant.inputs(),
        );
        let (mut y, mut e, mut u) = ([0.0; MAX_OUTPUTS], [0.0; MAX_OUTPUTS], [0.0; MAX_INPUTS]);
        self.signals(t, z, &mut y, &mut e, &mut u);
        self.controller.dynamics(&z[n..], &e[..p], &mut dz[n..]);
        for (i, ui) in u.iter_mut().enumerate().take(m) {
            *ui += channel(self.input_disturbance, i, t);
        }
        self.plant.dynamics(&z[..n], &u[..m], &mut dz[..n]);
    }
}

/// Simulates `plant` under a continuous-time `controller` (a [`Plant`] from the errors
/// r − y to the plant inputs: a [`TransferFunction`] or [`StateSpace`] such as a filtered
/// PID's `Pid::to_transfer_function`, or any [`NumericModel`]); see the
/// [module documentation](self). `z0` holds the plant states followed by the controller
/// states; the records are still taken every `sample_time`.
///
/// # Errors
/// As [`simulate`] (including its per-sample [`Error::NonFinite`] checks of the set point,
/// the disturbances, the output and the controller command), plus
/// [`Error::DimensionMismatch`] when the controller's inputs/outputs do
/// not match the plant's outputs/inputs, and [`Error::MethodNotApplicable`] for a finite rate
/// limit or a plant or controller with dead time (a delay needs a history of the continuous
/// signal: use [`simulate`] with a sampled controller).
///
/// # Examples
/// ```
/// use kendali::plants::DcMotor;
/// use kendali::simulate::{simulate_continuous, Signal, SimulationOptions};
/// use kendali::TransferFunction;
/// // PI controller 10 + 40/s, a one-state model.
/// let pi = TransferFunction::new(&[10.0, 40.0], &[1.0, 0.0])?;
/// let o = SimulationOptions { duration: 10.0, sample_time: 0.01, setpoint: vec![Signal::step(0.0, 1.0)], ..Default::default() };
/// let r = simulate_continuous(&DcMotor::published(), &pi, vec![0.0; 3], &o)?;
/// assert!((r.y(0).last().unwrap() - 1.0).abs() < 1e-3);
/// # Ok::<(), kendali::Error>(())
/// ```
// Channel loops index several parallel buffers at once.
#[allow(clippy::needless_range_loop)]
pub fn simulate_continuous<P, K, S>(
    plant: &P,
    controller: &K,
    z0: S,
    options: &SimulationOptions<'_>,
) -> Result<SimulationResult<S>>
where
    P: Plant + ?Sized,
    K: Plant + ?Sized,
    S: StateVector,
{
    let samples = options.samples()?;
    for (what, delay) in [
        ("plant", plant.input_delay()),
        ("controller", controller.input_delay()),
    ] {
        if delay != 0.0 {
            return Err(Error::MethodNotApplicable {
                method: "simulate_continuous with a dead time",
                reason: if what == "plant" {
                    "the plant has an input delay: use simulate with a sampled controller, or a Padé approximation (DelayedTransferFunction::pade_approximation)"
                } else {
                    "the controller has an input delay: use a Padé approximation (DelayedTransferFunction::pade_approximation)"
                },
            });
        }
    }
    let (plant_realization, controller_realization) = (plant.realize()?, controller.realize()?);
    let (plant, controller): (&P::Model, &K::Model) = (&plant_realization, &controller_realization);
    let (m, p) = (plant.inputs(), plant.outputs());
    check_sizes(m, p, options)?;
    if controller.inputs() != p || controller.outputs() != m {
        return Err(Error::DimensionMismatch {
            what: "controller (outputs, inputs) vs plant (inputs, outputs)",
            expected: (m, p),
            found: (controller.outputs(), controller.inputs()),
        });
    }
    if options.actuator.rate.is_finite() {
        return Err(Error::MethodNotApplicable {
            method: "rate limit with a continuous controller",
            reason: "a rate limit needs an actuator state: model it in the plant, or use a sampled controller",
        });
    }
    let mut sys = Augmented {
        plant,
        controller,
        setpoint: &options.setpoint,
        input_disturbance: &options.input_disturbance,
        offset: [0.0; MAX_OUTPUTS],
        actuator: options.actuator,
    };
    check_dimension(
        sys.dimension(),
        &z0,
        "z0 (plant states then controller states)",
    )?;
    crate::error::check_finite("z0", z0.as_slice())?;
    let ts = options.sample_time;
    let mut out = records::<S>(samples + 1, p, m)?;
    let mut rk4 = Rk4::<S>::new();
    let mut dopri = match &options.integrator {
        Integrator::Dopri5(o) => Some(Dopri5::<S>::new(bounded(o))?),
        Integrator::Rk4 { .. } => None,
    };
    let substeps = match options.integrator {
        Integrator::Rk4 { substeps } => substeps,
        Integrator::Dopri5(_) => 1,
    };
    let mut rng = options.noise.as_ref().map(|n| Pcg32::new(n.seed));
    let mut z = z0;
    let (mut y, mut e, mut u) = ([0.0; MAX_OUTPUTS], [0.0; MAX_OUTPUTS], [0.0; MAX_INPUTS]);
    for k in 0..=samples {
        let t = k as f64 * ts;
        for i in 0..p {
            let mut off = channel(&options.output_disturbance, i, t);
            if let (Some(rng), Some(noise)) = (rng.as_mut(), options.noise.as_ref()) {
                let s = if noise.std_dev.len() == 1 {
                    noise.std_dev[0]
                } else {
                    noise.std_dev[i]
                };
                off += s * rng.next_gaussian();
            }
            sys.offset[i] = off;
        }
        sys.signals(t, z.as_slice(), &mut y, &mut e, &mut u);
        // the same per-sample checks as `simulate`: a non-finite signal is named here
        // rather than ending as an integrator error
        let (mut r, mut ud) = ([0.0; MAX_OUTPUTS], [0.0; MAX_INPUTS]);
        for i in 0..p {
            r[i] = channel(&options.setpoint, i, t);
        }
        for i in 0..m {
            ud[i] = channel(&options.input_disturbance, i, t);
        }
        check_signal_values(&r[..p], &y[..p], &ud[..m])?;
        if let Some(index) = u[..m].iter().position(|v| v.is_nan()) {
            return Err(Error::NonFinite {
                what: "controller output (a NaN command; index = plant input)",
                index,
            });
        }
        out.t.push(t);
        for i in 0..p {
            let noise_free = y[i] - sys.offset[i] + channel(&options.output_disturbance, i, t);
            out.y[i].push(noise_free);
            out.measured[i].push(y[i]);
            out.r[i].push(r[i]);
        }
        for i in 0..m {
            out.u[i].push(u[i]);
        }
        out.x.push(z.clone());
        if k == samples {
            break;
        }
        let t_next = (k + 1) as f64 * ts;
        match dopri.as_mut() {
            Some(d) => {
                let res = d.advance(&sys, t, &mut z, t_next);
                let budget = add_stats(&mut out.stats, d.stats());
                if res.is_err() {
                    // name a non-finite signal inside the step rather than the integrator
                    check_signals_at(options, p, m, t + 0.5 * ts)?;
                    check_signals_at(options, p, m, t_next)?;
                }
                res?;
                budget?;
            }
            None => {
                let h = ts / substeps as f64;
                for j in 0..substeps {
                    let tj = t + j as f64 * h;
                    // the RK4 stages sample the signals at tj + h/2 and tj + h
                    check_signals_at(options, p, m, tj + 0.5 * h)?;
                    check_signals_at(options, p, m, tj + h)?;
                    rk4.step(&sys, tj, &mut z, h);
                }
                out.stats.rhs_evaluations += 4 * substeps;
                out.stats.accepted_steps += substeps;
                if z.as_slice().iter().any(|v| !v.is_finite()) {
                    return Err(Error::NonFiniteState { t: t_next });
                }
            }
        }
    }
    Ok(out)
}

/// Two SISO controllers on two measured channels whose outputs add into one actuator:
/// `u = first(r[i], y[i]) + second(r[j], y[j])` — e.g. study 3's α and θ PID loops on one
/// motor voltage.
///
/// # Examples
/// ```
/// use kendali::control::{Controller, ParallelGains, Pid, PidOptions};
/// use kendali::simulate::SummedLoops;
/// let p = |kp| Pid::new(ParallelGains { kp, ki: 0.0, kd: 0.0 }, PidOptions::default()).unwrap();
/// let mut c = SummedLoops::new(p(2.0), 1, p(-1.0), 0);
/// let mut u = [0.0];
/// c.update(&[0.0, 0.0], &[0.5, 0.25], 0.01, &mut u); // 2·(0 − 0.25) − 1·(0 − 0.5)
/// assert_eq!(u[0], 0.0);
/// assert_eq!(c.input_count(), 2);
/// ```
#[derive(Debug, Clone)]
pub struct SummedLoops<A, B> {
    first: A,
    first_channel: usize,
    second: B,
    second_channel: usize,
}

impl<A, B> SummedLoops<A, B> {
    /// `first` acts on channel `first_channel`, `second` on `second_channel`.
    ///
    /// # Examples
    /// ```
    /// use kendali::control::{Controller, ParallelGains, Pid, PidOptions};
    /// use kendali::simulate::SummedLoops;
    /// let p = Pid::new(ParallelGains { kp: 1.0, ki: 0.0, kd: 0.0 }, PidOptions::default())?;
    /// let c = SummedLoops::new(p.clone(), 0, p, 3);
    /// assert_eq!(c.input_count(), 4);
    /// # Ok::<(), kendali::Error>(())
    /// ```
    pub fn new(first: A, first_channel: usize, second: B, second_channel: usize) -> Self {
        Self {
            first,
            first_channel,
            second,
            second_channel,
        }
    }
}

impl<A: Controller<f64>, B: Controller<f64>> Controller<f64> for SummedLoops<A, B> {
    #[track_caller]
    fn update(&mut self, setpoint: &[f64], measurement: &[f64], dt: f64, output: &mut [f64]) {
        let (i, j) = (self.first_channel, self.second_channel);
        let (mut a, mut b) = ([0.0], [0.0]);
        self.first
            .update(&setpoint[i..=i], &measurement[i..=i], dt, &mut a);
        self.second
            .update(&setpoint[j..=j], &measurement[j..=j], dt, &mut b);
        output[0] = a[0] + b[0];
    }
    fn reset(&mut self) {
        self.first.reset();
        self.second.reset();
    }
    fn input_count(&self) -> usize {
        self.first_channel.max(self.second_channel) + 1
    }
}

/// PCG32 (XSH-RR variant; O'Neill, "PCG: A Family of Simple Fast Space-Efficient
/// Statistically Good Algorithms for Random Number Generation", 2014): a 64-bit LCG state,
/// 32-bit permuted output. Seeded deterministically; not for cryptography.
///
/// # Examples
/// ```
/// use kendali::simulate::Pcg32;
/// let (mut a, mut b) = (Pcg32::new(42), Pcg32::new(42));
/// assert_eq!(a.next_u32(), b.next_u32());
/// let x = a.next_f64();
/// assert!((0.0..1.0).contains(&x));
/// ```
#[derive(Debug, Clone, PartialEq, Eq)]
pub struct Pcg32 {
    state: u64,
    spare: Option<u64>,
}

impl Pcg32 {
    const MULTIPLIER: u64 = 6_364_136_223_846_793_005;
    const INCREMENT: u64 = 1_442_695_040_888_963_407;

    /// A generator from a seed (the reference `pcg32_srandom` with the default stream).
    ///
    /// # Examples
    /// ```
    /// use kendali::simulate::Pcg32;
    /// assert_ne!(Pcg32::new(1).next_u32(), Pcg32::new(2).next_u32());
    /// ```
    #[must_use]
    pub fn new(seed: u64) -> Self {
        let mut g = Self {
            state: 0,
            spare: None,
        };
        g.next_u32();
        g.state = g.state.wrapping_add(seed);
        g.next_u32();
        g
    }

    /// The next 32 random bits.
    ///
    /// # Examples
    /// ```
    /// use kendali::simulate::Pcg32;
    /// let mut g = Pcg32::new(0);
    /// let (a, b) = (g.next_u32(), g.next_u32());
    /// assert_ne!(a, b);
    /// ```
    pub fn next_u32(&mut self) -> u32 {
        let old = self.state;
        self.state = old
            .wrapping_mul(Self::MULTIPLIER)
            .wrapping_add(Self::INCREMENT);
        let xorshifted = (((old >> 18) ^ old) >> 27) as u32;
        let rot = (old >> 59) as u32;
        xorshifted.rotate_right(rot)
    }

    /// Uniform in [0, 1) with 53 random bits.
    ///
    /// # Examples
    /// ```
    /// use kendali::simulate::Pcg32;
    /// let mut g = Pcg32::new(9);
    /// assert!((0..1000).map(|_| g.next_f64()).all(|x| (0.0..1.0).contains(&x)));
    /// ```
    pub fn next_f64(&mut self) -> f64 {
        let hi = u64::from(self.next_u32()) << 21;
        let lo = u64::from(self.next_u32()) >> 11;
        ((hi | lo) as f64) * (1.0 / (1u64 << 53) as f64)
    }

    /// Standard normal by the Box–Muller transform (the second value of each pair is kept
    /// for the next call).
    ///
    /// # Examples
    /// ```
    /// use kendali::simulate::Pcg32;
    /// let mut g = Pcg32::new(1);
    /// let n = 20_000;
    /// let mean = (0..n).map(|_| g.next_gaussian()).sum::<f64>() / n as f64;
    /// assert!(mean.abs() < 0.03);
    /// ```
    pub fn next_gaussian(&mut self) -> f64 {
        if let Some(bits) = self.spare.take() {
            return f64::from_bits(bits);
        }
        let u1 = 1.0 - self.next_f64(); // (0, 1]
        let u2 = self.next_f64();
        let radius = (-2.0 * u1.ln()).sqrt();
        let (s, c) = (core::f64::consts::TAU * u2).sin_cos();
        self.spare = Some((radius * s).to_bits());
        radius * c
    }
}
