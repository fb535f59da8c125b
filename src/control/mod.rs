//! Feedback controllers that run on a microcontroller: PID, sliding mode, and the runtime
//! half of state-space control (state feedback, observers, Kalman filters, LQG).
//!
//! Everything in this module is `no_std` and allocation-free, generic over the scalar
//! `T: num_traits::Float` (use `f32` on an FPU-less target, `f64` elsewhere). The
//! state-space types have their sizes as const generics (`N` states, `M` inputs, `P`
//! measurements or references) and take matrices as row-major arrays `[[T; columns]; rows]`
//! (`k[i][j]` is row `i`, column `j`), so they run on a target without an allocator.
//!
//! # Conventions
//! - **Sign**: the control error is `e = r − y` (set point minus measurement). A positive error
//!   drives a positive output for positive gains, so a plant with positive static gain is
//!   stabilised by positive gains in unity negative feedback.
//! - **Units**: `dt` is the time since the previous sample, in **seconds**; gains carry the
//!   matching units (`Ki` in 1/s, `Kd` in s, time constants in s).
//! - **Calling pattern**: the closed-loop simulator (or the firmware's timer interrupt) calls
//!   [`Controller::update`] once per sample with the latest set point and measurement and
//!   applies the output until the next call.
//!
//! # Contents
//! - [`Controller`]: the trait the simulator calls once per sample.
//! - [`pid`]: [`Pid`] in parallel, standard and series forms, filters, set-point weights,
//!   limits, anti-windup, bumpless gain changes, three discretisations and its own `C(s)`,
//!   `C(z)` coefficients.
//! - [`sliding_mode`]: [`SlidingMode`] on `s = ė + λ·e` and the [`SlidingPid`] of study 3.
//! - [`state_feedback`]: [`StateFeedback`] `u = sat(Nr·r − K·x − Ki·z)` with per-input limits
//!   and LQI integral action (MATLAB `lqr`/`lqi` signs, clamping anti-windup).
//! - [`discrete_state_space`]: [`DiscreteStateSpace`], the fixed-size discrete plant model
//!   the estimators run.
//! - [`observer`]: the Luenberger [`Observer`] in predictor form.
//! - [`kalman`]: the [`KalmanFilter`], time-varying (Joseph-form covariance update, gain by
//!   a square-root-free Cholesky solve) or with a precomputed steady-state gain (MATLAB
//!   `kalman`/`dlqe` `M`).
//! - [`state_estimator`]: the [`StateEstimator`] trait both estimators implement.
//! - [`observer_controller`]: [`ObserverController`], output feedback from an estimator and
//!   a state feedback (LQG), runnable by the closed-loop simulator.
//!
//! # Example
//! A PID in standard form with output limits, stepped by hand as firmware would (f32, no
//! allocation; the same code runs under `no_std`):
//! ```
//! use kendali::control::{AntiWindup, Pid, PidOptions, StandardGains};
//! let gains = StandardGains { kp: 2.0_f32, ti: 0.5, td: 0.05 };
//! let options = PidOptions {
//!     output_min: -1.0,
//!     output_max: 1.0,
//!     anti_windup: AntiWindup::BackCalculation { tracking_time: 0.15 },
//!     ..PidOptions::default()
//! };
//! let mut pid = Pid::new(gains, options)?;
//! let (mut y, dt) = (0.0_f32, 0.01);
//! for _ in 0..500 {
//!     let u = pid.update(1.0, y, dt).output; // set point 1, measurement y
//!     assert!((-1.0..=1.0).contains(&u));
//!     y += dt * (u - y); // plant y' = u − y, Euler step
//! }
//! assert!((y - 1.0).abs() < 0.05);
//! # Ok::<(), kendali::Error>(())
//! ```

use num_traits::Float;

pub mod discrete_state_space;
pub mod kalman;
pub(crate) mod matrix;
pub mod observer;
pub mod observer_controller;
pub mod pid;
pub mod sliding_mode;
pub mod state_estimator;
pub mod state_feedback;

pub use discrete_state_space::DiscreteStateSpace;
pub use kalman::{KalmanFilter, NoiseCovariances};
pub use observer::Observer;
pub use observer_controller::{ObserverController, TrackedOutput};

pub use pid::{
    AntiWindup, ContinuousCoefficients, DerivativeFilter, DiscreteCoefficients, Gains,
    ParallelGains, Pid, PidDiscretization, PidOptions, PidOutput, SeriesGains, StandardGains,
};
pub use sliding_mode::{
    SlidingMode, SlidingModeOptions, SlidingModeOutput, SlidingPid, SlidingPidOptions,
    SwitchingFunction,
};
pub use state_estimator::StateEstimator;
pub use state_feedback::{IntegralAction, StateFeedback, StateFeedbackOptions};

/// A discrete-time feedback controller, called once per sample.
///
/// One required method computes the outputs from the set points and measurements and writes
/// them into `output`; [`reset`](Controller::reset) returns the controller to its initial
/// state. The slices let one trait serve SISO and MIMO controllers; the sizes a controller
/// expects are reported by [`input_count`](Controller::input_count) and
/// [`output_count`](Controller::output_count) (both 1 by default).
///
/// Sign convention `e = r − y`; `dt` in seconds since the previous call.
///
/// # Examples
/// A proportional controller written by a user, driven like the simulator drives it:
/// ```
/// use kendali::control::Controller;
///
/// struct Proportional { gain: f64 }
///
/// impl Controller<f64> for Proportional {
///     fn update(&mut self, setpoint: &[f64], measurement: &[f64], _dt: f64, output: &mut [f64]) {
///         output[0] = self.gain * (setpoint[0] - measurement[0]);
///     }
///     fn reset(&mut self) {}
/// }
///
/// let mut c = Proportional { gain: 2.0 };
/// let mut u = [0.0];
/// c.update(&[1.0], &[0.25], 0.01, &mut u);
/// assert_eq!(u[0], 1.5);
/// assert_eq!((c.input_count(), c.output_count()), (1, 1));
/// ```
pub trait Controller<T: Float> {
    /// Computes the outputs for one sample and writes them into `output`.
    ///
    /// `setpoint` and `measurement` hold at least [`input_count`](Controller::input_count)
    /// values, `output` at least [`output_count`](Controller::output_count); `dt` is the time
    /// since the previous call in seconds.
    fn update(&mut self, setpoint: &[T], measurement: &[T], dt: T, output: &mut [T]);

    /// Returns the controller to the state it had right after construction.
    fn reset(&mut self);

    /// How many set points and measurements [`update`](Controller::update) reads (default 1).
    fn input_count(&self) -> usize {
        1
    }

    /// How many outputs [`update`](Controller::update) writes (default 1).
    fn output_count(&self) -> usize {
        1
    }
}

/// Converts an `f64` constant to `T`; infallible for `f32` and `f64` (NaN otherwise).
#[inline]
pub(crate) fn constant<T: Float>(x: f64) -> T {
    <T as num_traits::NumCast>::from(x).unwrap_or_else(T::nan)
}

/// Converts `T` to `f64` for error reporting (NaN if impossible).
#[inline]
pub(crate) fn to_f64<T: Float>(x: T) -> f64 {
    x.to_f64().unwrap_or(f64::NAN)
}

/// Clamps `v` into `[min, max]` (NaN stays NaN; callers never pass NaN).
#[inline]
pub(crate) fn clamp<T: Float>(v: T, min: T, max: T) -> T {
    if v > max {
        max
    } else if v < min {
        min
    } else {
        v
    }
}

/// Validates output limits `min ≤ max`, neither NaN.
pub(crate) fn check_limits<T: Float>(min: T, max: T) -> crate::Result<()> {
    if min.is_nan() {
        return Err(crate::Error::InvalidParameter {
            name: "output_min",
            value: f64::NAN,
            reason: "must not be NaN (use -infinity for no lower limit)",
        });
    }
    if max.is_nan() || max < min {
        return Err(crate::Error::InvalidParameter {
            name: "output_max",
            value: to_f64(max),
            reason: "must be >= output_min and not NaN (use +infinity for no upper limit)",
        });
    }
    Ok(())
}
