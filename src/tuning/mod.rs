//! Tuning: process models from step tests, classic rules that turn a model into PID gains,
//! the ultimate gain and period, optimisation-based tuning and design sweeps.
//!
//! See [`rules`]. Every rule returns a [`Tuning`]: the gains in standard form with their
//! controller type, the rule's name and its source. With `std`: [`identification`] (FOPDT and
//! IPDT models from a step test by the graphical methods), [`fit`] (FOPDT, SOPDT, IPDT and
//! integrator-plus-lag models fitted to a whole measured record), [`csv`] (logged records), [`ultimate`] (Ku, Tu from a model or a relay experiment),
//! [`optimal`] (IAE/ITAE-optimal PI/PID under a maximum-sensitivity limit) and [`sweep`]
//! (closed-loop metrics of many designs at once).
//!
//! # Example
//! Ziegler-Nichols and Chien-Hrones-Reswick PID gains for one FOPDT model
//! `K·e^(−L·s)/(T·s + 1)` (times in seconds):
//! ```
//! use kendali::tuning::{
//!     chien_hrones_reswick, ziegler_nichols_open_loop, ChrOvershoot, ChrResponse,
//!     ControllerType, FopdtParameters,
//! };
//! let model = FopdtParameters { gain: 2.0, dead_time: 0.5, time_constant: 4.0 };
//! let zn = ziegler_nichols_open_loop(ControllerType::Pid, &model)?;
//! assert!((zn.kp() - 1.2 * 4.0 / (2.0 * 0.5)).abs() < 1e-12); // 1.2·T/(K·L)
//! assert_eq!((zn.ti(), zn.td()), (1.0, 0.25));                // 2L, L/2
//! let chr = chien_hrones_reswick(
//!     ControllerType::Pid,
//!     ChrResponse::SetPoint,
//!     ChrOvershoot::Zero,
//!     &model,
//! )?;
//! assert!((chr.kp() - 0.6 * 4.0 / (2.0 * 0.5)).abs() < 1e-12); // 0.6·T/(K·L)
//! println!("{} ({})", chr.rule(), chr.source());
//! # Ok::<(), kendali::Error>(())
//! ```
//!
//! # From a logged step test to tuned gains
//! With `std`. A data-logger record — a baseline, an input step at some time, measurement
//! noise, maybe stopped early — goes through four calls:
//!
//! 1. **Read it**: [`csv::LoggedRecord`] reads `(t, u, y)` columns by header name or index
//!    (comma, semicolon with decimal commas, or whitespace), with [`Error::Csv`](crate::Error::Csv) naming the
//!    bad line.
//! 2. **The step test**: [`StepTest::from_input`] finds the step time and size in the input
//!    column and takes the baseline `y₀` as the mean of the samples before it (or
//!    [`StepTest::with_step_time`] when the time is known); [`StepTest::steady_state`] gives
//!    the final value, the noise level and a settled / still-moving decision that is a
//!    statistical test against that noise.
//! 3. **Fit a model to the whole record** by output-error least squares ([`fit`]):
//!    [`StepTest::fit_fopdt`], [`fit_sopdt`](StepTest::fit_sopdt),
//!    [`fit_ipdt`](StepTest::fit_ipdt), [`fit_integrator_lag`](StepTest::fit_integrator_lag)
//!    (or [`ProcessData`] for an input that is not a step). Each [`ModelFit`] carries the
//!    model, its approximate standard errors, the fit % and residual statistics — check them
//!    before tuning: a fit % well below the noise-limited value or large standard errors say
//!    the model or the record is not adequate.
//! 4. **Tune**: every rule takes the fitted model as it is — the FOPDT rules
//!    ([`simc_pi`], [`amigo`], [`ziegler_nichols_open_loop`], [`imc`], …) the
//!    [`FopdtParameters`], [`simc_pid`] the [`SopdtParameters`], [`simc_pi_integrating`]
//!    the [`IpdtParameters`] and [`simc_pid_integrating`] the [`IntegratorLagParameters`].
//!
//! ```
//! use kendali::tuning::csv::{CsvColumns, LoggedRecord};
//! use kendali::tuning::{amigo, simc_pid, ControllerType, FitOptions};
//! // A logged record: valve u (%) stepped from 20 to 30 at t = 5 s, temperature y (°C)
//! // responding as 0.8·e^(−1.5 s)/((3 s + 1)(s + 1)), ±0.05 °C of pseudo-noise.
//! let mut text = String::from("t,u,y\n");
//! for k in 0..800 {
//!     let t = k as f64 * 0.05;
//!     let s = t - 5.0 - 1.5;
//!     let unit = if s > 0.0 { 1.0 - (3.0 * (-s / 3.0).exp() - (-s).exp()) / 2.0 } else { 0.0 };
//!     let n = 0.05 * (((k * 7919) % 101) as f64 / 50.0 - 1.0);
//!     text += &format!("{t},{},{}\n", if t >= 5.0 { 30 } else { 20 }, 50.0 + 8.0 * unit + n);
//! }
//! let record = LoggedRecord::from_csv_str(&text, &CsvColumns::by_index(0, 1, 2))?;
//! let test = record.step_test()?;
//! assert_eq!((test.step_time(), test.input_step()), (5.0, 10.0));
//! assert!(test.steady_state()?.settled);
//! let fopdt = test.fit_fopdt(&FitOptions::default())?;
//! let sopdt = test.fit_sopdt(&FitOptions::default())?;
//! assert!(sopdt.fit_percent > fopdt.fit_percent && sopdt.fit_percent > 98.0);
//! assert!((sopdt.model.gain - 0.8).abs() < 0.01 && (sopdt.model.time_constant - 3.0).abs() < 0.2);
//! let pid = simc_pid(&sopdt.model, None)?;          // Skogestad 2003, τc = θ
//! let pid2 = amigo(ControllerType::Pid, &fopdt.model)?;
//! assert!(pid.kp() > 0.0 && pid2.kp() > 0.0);
//! # Ok::<(), kendali::Error>(())
//! ```

pub mod rules;

pub use rules::{
    amigo, chien_hrones_reswick, cohen_coon, imc, simc_pi, simc_pi_integrating, simc_pid,
    simc_pid_integrating, tyreus_luyben, ziegler_nichols_closed_loop, ziegler_nichols_open_loop,
    ziegler_nichols_open_loop_without_gain, ChrOvershoot, ChrResponse, ControllerType,
    FopdtParameters, IntegratorLagParameters, IpdtParameters, SopdtParameters, Tuning,
    UltimateParameters,
};

#[cfg(feature = "std")]
#[cfg_attr(docsrs, doc(cfg(feature = "std")))]
pub mod identification;
#[cfg(feature = "std")]
#[cfg_attr(docsrs, doc(cfg(feature = "std")))]
pub use identification::{Identification, IpdtIdentification, SteadyState, StepTest};
#[cfg(feature = "std")]
#[cfg_attr(docsrs, doc(cfg(feature = "std")))]
pub mod csv;
#[cfg(feature = "std")]
#[cfg_attr(docsrs, doc(cfg(feature = "std")))]
pub mod fit;
#[cfg(feature = "std")]
#[cfg_attr(docsrs, doc(cfg(feature = "std")))]
pub use fit::{FitOptions, ModelFit, ProcessData, SecondOrderParameters, MAX_FIT_SAMPLES};
#[cfg(feature = "std")]
#[cfg_attr(docsrs, doc(cfg(feature = "std")))]
pub mod ultimate;
#[cfg(feature = "std")]
#[cfg_attr(docsrs, doc(cfg(feature = "std")))]
pub use ultimate::{relay_experiment, ultimate_from_model, RelayExperiment, RelayOptions};
#[cfg(feature = "std")]
#[cfg_attr(docsrs, doc(cfg(feature = "std")))]
pub mod optimal;
#[cfg(feature = "std")]
#[cfg_attr(docsrs, doc(cfg(feature = "std")))]
pub use optimal::{
    evaluate_design, optimal_pid, Criterion, DesignEvaluation, Excitation, OptimalOptions,
    OptimalTuning,
};
#[cfg(feature = "std")]
#[cfg_attr(docsrs, doc(cfg(feature = "std")))]
pub mod sweep;
#[cfg(feature = "std")]
#[cfg_attr(docsrs, doc(cfg(feature = "std")))]
pub use sweep::{DesignMetrics, DesignSweep, PidDesign, SweepOptions};
