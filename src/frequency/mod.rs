//! Frequency-domain analysis: Bode and Nyquist data, stability margins, sensitivity, bandwidth
//! and the Nyquist stability criterion, for continuous- and discrete-time SISO systems; disk
//! margins ([`disk`]: simultaneous gain and phase variations, Seiler, Packard & Gahinet 2020);
//! and the margins of multivariable loops ([`loop_margins`]: loop-at-a-time classical and disk
//! margins of each channel, and a conservative multiloop disk-margin bound).
//!
//! # Conventions
//! * Frequencies ω are in rad/s; a discrete system is evaluated at z = e^{jωTs} for
//!   0 ≤ ω ≤ π/Ts.
//! * Magnitudes in dB are 20·log₁₀|G|; phases are in degrees and **unwrapped continuously**
//!   along ω: each pole and zero contributes arg(jω − root) (or arg(e^{jωTs} − root)), so k
//!   integrators start at −90°·k and a negative gain adds +180°.
//! * The gain margin is reported both as a ratio (`gain_margin`, what python-control's
//!   `margin` returns — its issue #947) and in dB (`gain_margin_db`); the phase margin is
//!   PM = (∠L mod 360°) − 180° as in python-control and MATLAB.
//!
//! # Method (continuous time)
//! With N(jω) = Nᵣ(ω) + j·Nᵢ(ω) and D(jω) likewise (real polynomials in ω):
//! * gain crossovers are the positive real roots of |N(jω)|² − |D(jω)|², a polynomial in ω²;
//! * phase crossovers are the non-negative real roots of Im(N(jω)·conj D(jω)) = Nᵢ·Dᵣ − Nᵣ·Dᵢ
//!   at which L(jω) is real and negative;
//! * the extremes of |S| = |D|/|N + D| are roots of (|D|²)'·|N+D|² − |D|²·(|N+D|²)'.
//!
//! Every root is polished by Newton steps, so the frequencies are accurate to ~1e-12 relative
//! for simple crossings. In discrete time the same conditions are located on a dense grid in
//! ω (4000 points, log-spaced towards 0) and refined by bisection to machine precision.
//!
//! ```
//! use kendali::{TransferFunction, frequency::margins};
//! // L = 4/(s + 1)³ : phase crossover at √3 rad/s with |L| = 1/2, so GM = 2 (6.02 dB).
//! let l = TransferFunction::new(&[4.0], &[1.0, 3.0, 3.0, 1.0])?;
//! let m = margins(&l)?;
//! assert!((m.gain_margin - 2.0).abs() < 1e-12);
//! assert!((m.gain_margin_db - 20.0 * 2f64.log10()).abs() < 1e-12);
//! assert!((m.phase_crossover_frequency.unwrap() - 3f64.sqrt()).abs() < 1e-12);
//! # Ok::<(), kendali::Error>(())
//! ```

pub mod bode;
pub mod delayed;
pub mod disk;
mod fastmath;
pub mod loop_margins;
pub mod margins;
pub mod nyquist;

pub use bode::{bode, frequency_response, logspace, Bode};
pub use disk::{disk_margin, DiskMargin};
pub use loop_margins::{
    loop_at_a_time_margins, loop_at_a_time_margins_with, multiloop_disk_margin_bound, LoopMargins,
    LoopSide,
};
pub use margins::{
    all_margins, bandwidth, bandwidth_db, margins, margins_for_ms, max_sensitivity, AllMargins,
    GainCrossing, GuaranteedMargins, Margins, MaxSensitivity, PhaseCrossing, RealAxisCrossing,
    SensitivityPeak,
};
pub use nyquist::{nyquist_stability, NyquistStability};

use crate::delay::DelayedTransferFunction;
use crate::TransferFunction;

/// A SISO loop the frequency analyses ([`margins()`], [`all_margins`], [`max_sensitivity`],
/// [`bandwidth`], [`bode()`], [`nyquist_stability`]) accept: a rational [`TransferFunction`]
/// (continuous or discrete) or a [`DelayedTransferFunction`] with its exact dead time (see
/// [`delayed`]). Sealed: implemented by the crate's model types only.
///
/// ```
/// use kendali::delay::DelayedTransferFunction;
/// use kendali::frequency::margins;
/// // FOPDT loop 2·e^(−0.5 s)/(s + 1): |L| = 1 at ω = √3; PM = 180° − 60° − 0.5·√3 rad.
/// let l = DelayedTransferFunction::fopdt(2.0, 0.5, 1.0)?;
/// let m = margins(&l)?;
/// let wc = 3f64.sqrt();
/// assert!((m.gain_crossover_frequency.unwrap() - wc).abs() < 1e-12);
/// assert!((m.phase_margin_deg - (120.0 - (0.5 * wc).to_degrees())).abs() < 1e-9);
/// # Ok::<(), kendali::Error>(())
/// ```
pub trait SisoLoop: sealed::Sealed {
    /// The loop as one of the supported model kinds.
    #[doc(hidden)]
    fn as_loop(&self) -> LoopRef<'_>;
}

/// The model kinds behind [`SisoLoop`] (an implementation detail of the dispatch).
#[doc(hidden)]
#[derive(Clone, Copy, Debug)]
pub enum LoopRef<'a> {
    /// A rational transfer function.
    Rational(&'a TransferFunction),
    /// A rational transfer function with a dead time.
    Delayed(&'a DelayedTransferFunction),
}

mod sealed {
    pub trait Sealed {}
    impl Sealed for crate::TransferFunction {}
    impl Sealed for crate::delay::DelayedTransferFunction {}
}

impl SisoLoop for TransferFunction {
    fn as_loop(&self) -> LoopRef<'_> {
        LoopRef::Rational(self)
    }
}

impl SisoLoop for DelayedTransferFunction {
    fn as_loop(&self) -> LoopRef<'_> {
        LoopRef::Delayed(self)
    }
}
