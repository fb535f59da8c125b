//! The crate's one error type.
//!
//! Every fallible public function returns [`Result<T>`](Result), whose error is [`Error`]. Each
//! variant carries the data a caller needs to react (which argument, which index, which sizes)
//! and its message says what to do about it. The enum is `#[non_exhaustive]`: match the
//! variants you handle and keep a wildcard arm.
//!
//! The type is available without `std` (it holds only `&'static str` and numbers), so the
//! `no_std` controllers share it.
//!
//! # Example
//! ```
//! use kendali::{Error, TransferFunction};
//! match TransferFunction::new(&[1.0], &[0.0, 0.0]) {
//!     Err(Error::ZeroPolynomial { .. }) => {} // a zero denominator is rejected, not a panic
//!     other => panic!("unexpected {other:?}"),
//! }
//! ```

/// The result type of every fallible function in `kendali`.
pub type Result<T, E = Error> = core::result::Result<T, E>;

/// Everything that can go wrong in `kendali` on user data.
///
/// # Examples
/// ```
/// # #[cfg(feature = "std")] {
/// use kendali::{Error, TransferFunction};
/// let err = TransferFunction::new(&[1.0], &[0.0, 0.0]).unwrap_err();
/// assert!(matches!(err, Error::ZeroPolynomial { .. }));
/// # }
/// ```
#[derive(Debug, Clone, PartialEq, thiserror::Error)]
#[non_exhaustive]
pub enum Error {
    /// An input that must hold at least one element was empty.
    #[error("{what} is empty: give at least one element")]
    EmptyInput {
        /// Which input.
        what: &'static str,
    },

    /// An input held NaN or an infinity.
    #[error("{what} holds a non-finite value at index {index}: every entry must be finite")]
    NonFinite {
        /// Which input.
        what: &'static str,
        /// The first offending index (flattened, row-major for matrices).
        index: usize,
    },

    /// A polynomial that must not be identically zero was (for example a denominator).
    #[error("{what} is the zero polynomial: give at least one non-zero coefficient")]
    ZeroPolynomial {
        /// Which polynomial.
        what: &'static str,
    },

    /// Matrix or vector sizes do not fit together.
    #[error("{what}: expected {expected:?} (rows, columns), found {found:?}")]
    DimensionMismatch {
        /// What was being checked.
        what: &'static str,
        /// The size that would fit.
        expected: (usize, usize),
        /// The size that was given.
        found: (usize, usize),
    },

    /// An index (input, output, state) beyond the model's size.
    #[error("{what} index {index} is out of range: the model has {len}")]
    IndexOutOfRange {
        /// Which kind of index.
        what: &'static str,
        /// The index that was given.
        index: usize,
        /// How many there are.
        len: usize,
    },

    /// The operation needs a proper transfer function (deg num ≤ deg den).
    #[error("{operation} needs a proper transfer function (numerator degree {num_degree} > denominator degree {den_degree}): add filtering poles, e.g. a derivative filter")]
    Improper {
        /// The operation that was attempted.
        operation: &'static str,
        /// Degree of the numerator.
        num_degree: usize,
        /// Degree of the denominator.
        den_degree: usize,
    },

    /// Two systems with different sampling (continuous vs discrete, or different `Ts`) were combined.
    #[error("sample times differ ({} vs {}; None = continuous): discretise both with the same Ts first", SciOpt(*.left), SciOpt(*.right))]
    SampleTimeMismatch {
        /// Sample time of the left operand (`None` for continuous time).
        left: Option<f64>,
        /// Sample time of the right operand.
        right: Option<f64>,
    },

    /// The operation is defined only for continuous-time (or only for discrete-time) systems.
    #[error("{operation} needs a {needed}-time system")]
    WrongTimeDomain {
        /// The operation that was attempted.
        operation: &'static str,
        /// "continuous" or "discrete".
        needed: &'static str,
    },

    /// A scalar parameter is outside its valid range.
    #[error("parameter {name} = {} is invalid: {reason}", Sci(*.value))]
    InvalidParameter {
        /// The parameter's name.
        name: &'static str,
        /// The value that was given.
        value: f64,
        /// What the valid range is.
        reason: &'static str,
    },

    /// A final value was needed but the response has none.
    #[error("no steady state: {reason}")]
    NoSteadyState {
        /// Why (unstable pole, integrator, response still moving at the end of the grid).
        reason: &'static str,
    },

    /// A matrix that must be invertible is singular (to working precision).
    #[error("{what} is singular to working precision")]
    Singular {
        /// Which matrix.
        what: &'static str,
    },

    /// An iterative algorithm stopped before meeting its tolerance.
    #[error(
        "{what} did not converge in {iterations} iterations: raise the function's documented budget, loosen its tolerance, or start closer, where it has those options"
    )]
    NotConverged {
        /// Which algorithm.
        what: &'static str,
        /// How many iterations were made.
        iterations: usize,
    },

    /// A method's assumptions do not hold for these data (e.g. an identified dead time ≤ 0).
    #[error("{method} does not apply: {reason}")]
    MethodNotApplicable {
        /// The method that was asked for.
        method: &'static str,
        /// Which assumption failed, and what to use instead.
        reason: &'static str,
    },

    /// An identification gave a dead time `L ≤ 0`: the model line crosses the initial value
    /// at or before the step, so the FOPDT rules (which divide by `L`) do not apply. The
    /// computed values are carried so a caller can still report them.
    #[error("{method} gives a dead time L = {} <= 0 (T = {}): the response is too fast at the start for this method; use another method or a model with lag, not dead time", Sci(*.dead_time), Sci(*.time_constant))]
    NonPositiveDeadTime {
        /// The identification method.
        method: &'static str,
        /// The (non-positive) dead time it computed, seconds.
        dead_time: f64,
        /// The time constant it computed, seconds.
        time_constant: f64,
    },

    /// Integration produced NaN or an infinity.
    #[error("the state became non-finite at t = {}: the model diverged or the step is too large", Sci(*.t))]
    NonFiniteState {
        /// The time reached.
        t: f64,
    },

    /// The adaptive step size fell below what floating point can resolve.
    #[error(
        "step size underflow at t = {} (h = {}): the solution may blow up there (a finite-time singularity), or the problem is stiff for an explicit method (use Rodas4)",
        Sci(*.t),
        Sci(*.h)
    )]
    StepSizeUnderflow {
        /// The time reached.
        t: f64,
        /// The step size that was too small.
        h: f64,
    },

    /// The integrator hit its step budget.
    #[error("maximum number of steps ({max_steps}) reached at t = {}: raise max_steps or use a stiff method", Sci(*.t))]
    MaxStepsReached {
        /// The time reached.
        t: f64,
        /// The budget.
        max_steps: usize,
    },

    /// A matrix that must be symmetric is not (beyond rounding: `‖M − Mᵀ‖₁ > 100·ε·‖M‖₁`).
    #[error("{what} must be symmetric: pass (M + Mᵀ)/2 if the asymmetry is rounding")]
    NotSymmetric {
        /// Which matrix.
        what: &'static str,
    },

    /// A matrix that must be symmetric positive definite is not (its Cholesky factorisation
    /// fails), e.g. the input weight R of an LQR or the measurement noise covariance of a
    /// Kalman filter.
    #[error("{what} must be symmetric positive definite: every input or measurement needs a positive weight or noise variance")]
    NotPositiveDefinite {
        /// Which matrix.
        what: &'static str,
    },

    /// A Riccati equation has no stabilising solution (or it cannot be computed reliably).
    #[error("no stabilising solution of the {equation}: {reason}")]
    NoStabilizingSolution {
        /// Which equation ("continuous algebraic Riccati equation", …).
        equation: &'static str,
        /// Why, and what to check.
        reason: &'static str,
    },

    /// An operation needs a stable system (poles in the open left half-plane, or strictly
    /// inside the unit circle for a discrete system) and the system is not.
    #[error("{operation} needs a stable system (all poles with Re < 0, or |z| < 1 if discrete): stabilise it first or use a method for unstable systems")]
    NotStable {
        /// The operation that was attempted.
        operation: &'static str,
    },

    /// A pair (A, B) that must be controllable is not.
    #[error("{what} is not controllable (controllability rank {rank} < {states} states): every placed pole needs a reachable mode; remove or stabilise the unreachable modes first")]
    Uncontrollable {
        /// Which pair.
        what: &'static str,
        /// The numerical rank of the controllability matrix.
        rank: usize,
        /// The number of states.
        states: usize,
    },

    /// A set of poles for a real system is not closed under complex conjugation.
    #[error("pole {index} has no complex-conjugate partner in the list: a real feedback gain needs every complex pole together with its conjugate")]
    PolesNotConjugate {
        /// Index of the first pole without a partner.
        index: usize,
    },

    /// A pole is requested more often than the number of independent inputs allows.
    #[error("a pole is requested {multiplicity} times but rank(B) = {input_rank}: state feedback can place a pole at most rank(B) times; spread the poles apart")]
    PoleMultiplicity {
        /// How many times the pole appears.
        multiplicity: usize,
        /// The rank of B.
        input_rank: usize,
    },

    /// The time stamps of a record do not increase strictly.
    #[error("time stamps must increase strictly, but t[{index}] = {} does not exceed the sample before it: sort the record by time and remove repeated stamps", Sci(*.value))]
    NonIncreasingTime {
        /// The first offending index `k` (`t[k] <= t[k − 1]`).
        index: usize,
        /// `t[k]`.
        value: f64,
    },

    /// The input of a record never changes (by more than its noise), so no model can be
    /// identified from it.
    #[error("{what} does not excite the process (the input never changes by more than its noise): apply a step or another input change that moves the output")]
    NoExcitation {
        /// Which record or signal.
        what: &'static str,
    },

    /// A record holds too little to determine a model: too few samples, or it ends before
    /// the output responds (shorter than the dead time).
    #[error("the record is too short: {reason}")]
    RecordTooShort {
        /// What is missing, and what to record instead.
        reason: &'static str,
    },

    /// A line of CSV data could not be read.
    #[error("CSV line {line}: {reason}")]
    Csv {
        /// The 1-based line number in the text.
        line: usize,
        /// What is wrong with the line, and how to fix it.
        reason: &'static str,
    },

    /// A size derived from the input exceeds the limit the function documents (checked before
    /// allocating, so huge inputs fail fast instead of exhausting memory or time).
    #[error("{what} = {requested} exceeds the limit {limit}: reduce the problem size or raise the limit in the options")]
    TooLarge {
        /// Which size.
        what: &'static str,
        /// The size that was asked for.
        requested: usize,
        /// The documented limit.
        limit: usize,
    },

    // ---- issue 12, time-domain half (simulate, response, integrate, control, tuning) ----
    /// A computed signal (a response sample, a state) exceeds the range of `f64` although
    /// every input was finite: the true result is too large to represent.
    #[error("{what} overflows the range of f64 at t = {t:.4e}: the true value is too large to represent (an unstable system over a long horizon, or values near the f64 range); shorten the time grid or rescale the model's units")]
    SignalOverflow {
        /// Which signal.
        what: &'static str,
        /// The first time at which it is not finite, s.
        t: f64,
    },

    /// The user's model returned a non-finite derivative (NaN or ∞) from a finite state, for
    /// every step size tried: the fault is in the model (division by zero, a square root or
    /// logarithm of a negative number, an overflow inside the model), not the integrator.
    #[error("the model returned a non-finite derivative (NaN or infinity) near t = {t:.6e} from a finite state, for every step size tried: check the model for a division by zero or a function outside its domain at that state")]
    ModelNonFinite {
        /// The time reached (the last accepted step).
        t: f64,
    },

    /// A fixed step lies outside the explicit method's stability region for this system:
    /// the state is growing because of the step, not because of the dynamics, so the result
    /// would be meaningless (finite but wrong).
    #[error("the fixed step h = {h:.4e} at t = {t:.6e} is outside the method's stability region (estimated |h·λ| = {h_lambda:.3e}): use a step below {h_max:.3e} s or an adaptive method (Dopri5, Rodas4)")]
    StepOutsideStability {
        /// The time at the start of the step.
        t: f64,
        /// The step size.
        h: f64,
        /// The estimated |h·λ| of the fastest mode (λ from the stage derivatives).
        h_lambda: f64,
        /// The largest step the estimate allows.
        h_max: f64,
    },
    // ---- end of issue 12, time-domain half ----
    // ---- issue 12, numeric half (polynomial, transfer function, state space, analysis) ----
    /// A true result exceeds the range of f64 (about 1.8e308), so it cannot be returned as a
    /// finite number: e.g. a product of polynomials with coefficients near 1e200, or the
    /// roots of a polynomial whose coefficients over its leading one overflow.
    #[error("{what} overflows f64 (a magnitude above 1.8e308): rescale the model (change the time or frequency unit) or its gains")]
    Overflow {
        /// Which result.
        what: &'static str,
    },

    /// A result was computed but floating point lost its accuracy on the way (its error
    /// estimate exceeds what the function documents), so it is refused rather than returned
    /// wrong: e.g. roots of a high-degree polynomial that are not roots of any nearby one, or
    /// a Routh table whose first-column signs are rounding noise.
    #[error("{what} lost accuracy in floating point (relative error estimate {}): use a factored form (zpk or state space) or a lower order", Sci(*.estimate))]
    LostAccuracy {
        /// Which result.
        what: &'static str,
        /// The relative error estimate (≥ the documented tolerance; may be ∞).
        estimate: f64,
    },
    // ---- end issue 12, numeric half ----
}

/// Formats a number for a message: plain for moderate magnitudes, otherwise in scientific
/// notation with four significant digits (1e300 prints as `1.000e300`, not 301 digits).
#[derive(Clone, Copy)]
pub(crate) struct Sci(pub(crate) f64);

impl core::fmt::Display for Sci {
    fn fmt(&self, f: &mut core::fmt::Formatter<'_>) -> core::fmt::Result {
        let a = self.0.abs();
        if self.0 == 0.0 || !a.is_finite() || (1e-4..1e6).contains(&a) {
            write!(f, "{}", self.0)
        } else {
            write!(f, "{:.3e}", self.0)
        }
    }
}

/// [`Sci`] for an optional sample time (`None` prints as `None`).
#[derive(Clone, Copy)]
pub(crate) struct SciOpt(pub(crate) Option<f64>);

impl core::fmt::Display for SciOpt {
    fn fmt(&self, f: &mut core::fmt::Formatter<'_>) -> core::fmt::Result {
        match self.0 {
            Some(v) => write!(f, "Some({})", Sci(v)),
            None => f.write_str("None"),
        }
    }
}

/// A count computed in floating point (a duration over a step, plus one) as a `usize`:
/// [`Error::TooLarge`] when it is NaN or above `limit`, so that no `as usize` saturates and no
/// `+ 1` overflows before the limit is checked. Negative counts become 0.
#[cfg(feature = "std")]
pub(crate) fn check_count(what: &'static str, count: f64, limit: usize) -> Result<usize> {
    if count <= limit as f64 {
        Ok(count.max(0.0) as usize)
    } else {
        Err(Error::TooLarge {
            what,
            // NaN and counts beyond usize report usize::MAX
            requested: if count < usize::MAX as f64 {
                count as usize
            } else {
                usize::MAX
            },
            limit,
        })
    }
}

/// Checks that every value is finite; `what` names the input in the error.
#[cfg(feature = "std")]
pub(crate) fn check_finite(what: &'static str, values: &[f64]) -> Result<()> {
    // a branch-free (vectorised) pass first: long signals are checked on every call
    if values.iter().fold(true, |all, v| all & v.is_finite()) {
        return Ok(());
    }
    match values.iter().position(|v| !v.is_finite()) {
        Some(index) => Err(Error::NonFinite { what, index }),
        None => Ok(()),
    }
}

/// Errors with [`Error::NonIncreasingTime`] unless `t` increases strictly.
#[cfg(feature = "std")]
pub(crate) fn check_increasing(t: &[f64]) -> Result<()> {
    match t
        .windows(2)
        .position(|w| w[1].partial_cmp(&w[0]) != Some(core::cmp::Ordering::Greater))
    {
        Some(k) => Err(Error::NonIncreasingTime {
            index: k + 1,
            value: t[k + 1],
        }),
        None => Ok(()),
    }
}

#[cfg(all(test, feature = "std"))]
mod tests {
    use super::*;

    #[test]
    fn huge_and_tiny_numbers_print_in_scientific_notation() {
        let e = Error::InvalidParameter {
            name: "ts",
            value: 1e300,
            reason: "r",
        };
        assert_eq!(e.to_string(), "parameter ts = 1.000e300 is invalid: r");
        let e = Error::NonIncreasingTime {
            index: 1,
            value: -1e-300,
        };
        assert!(e.to_string().contains("t[1] = -1.000e-300 "), "{e}");
        assert!(Error::NonFiniteState { t: 0.5 }
            .to_string()
            .contains("t = 0.5:"));
        let e = Error::SampleTimeMismatch {
            left: None,
            right: Some(1e-12),
        };
        assert!(e.to_string().contains("(None vs Some(1.000e-12);"), "{e}");
        assert!(Error::LostAccuracy {
            what: "x",
            estimate: f64::INFINITY
        }
        .to_string()
        .contains("estimate inf)"));
    }

    #[test]
    fn messages_say_what_to_do() {
        let e = Error::NonFinite {
            what: "numerator",
            index: 2,
        };
        assert_eq!(
            e.to_string(),
            "numerator holds a non-finite value at index 2: every entry must be finite"
        );
        assert!(check_finite("x", &[1.0, f64::NAN]).is_err());
        assert!(check_finite("x", &[1.0, 2.0]).is_ok());
    }
}
