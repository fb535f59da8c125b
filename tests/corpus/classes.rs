//! The outcome classes shared by the numeric and design corpora: a case returns the finite
//! values it promises or a typed error, and must get its class.

use kendali::Error;

/// What a case must produce.
#[derive(Clone, Copy, Debug)]
pub enum Class {
    /// `Ok` with every promised value finite.
    Finite,
    /// `Err` of the named variant.
    Err(&'static str),
    /// `Ok` with finite values, or any typed error (never a panic, hang, or NaN/∞).
    Safe,
}

pub type Outcome = Result<Vec<f64>, Error>;
pub type Case = (String, Box<dyn Fn() -> Outcome + Send>, Class);

pub fn variant(e: &Error) -> &'static str {
    match e {
        Error::EmptyInput { .. } => "EmptyInput",
        Error::NonFinite { .. } => "NonFinite",
        Error::ZeroPolynomial { .. } => "ZeroPolynomial",
        Error::DimensionMismatch { .. } => "DimensionMismatch",
        Error::IndexOutOfRange { .. } => "IndexOutOfRange",
        Error::Improper { .. } => "Improper",
        Error::SampleTimeMismatch { .. } => "SampleTimeMismatch",
        Error::WrongTimeDomain { .. } => "WrongTimeDomain",
        Error::InvalidParameter { .. } => "InvalidParameter",
        Error::NoSteadyState { .. } => "NoSteadyState",
        Error::Singular { .. } => "Singular",
        Error::NotConverged { .. } => "NotConverged",
        Error::MethodNotApplicable { .. } => "MethodNotApplicable",
        Error::NotStable { .. } => "NotStable",
        Error::TooLarge { .. } => "TooLarge",
        Error::Overflow { .. } => "Overflow",
        Error::LostAccuracy { .. } => "LostAccuracy",
        _ => "other",
    }
}

/// `None` when `out` is of `class`, else what went wrong.
pub fn check(class: Class, out: &Outcome) -> Option<String> {
    match (class, out) {
        (Class::Finite | Class::Safe, Ok(vals)) => {
            if vals.iter().all(|v| v.is_finite()) {
                None
            } else {
                Some(format!("non-finite value in Ok: {vals:?}"))
            }
        }
        (Class::Safe, Err(_)) => None,
        (Class::Finite, Err(e)) => Some(format!("expected Ok(finite), got Err({e})")),
        (Class::Err(want), Ok(vals)) => Some(format!("expected Err({want}), got Ok({vals:?})")),
        (Class::Err(want), Err(e)) => (variant(e) != want)
            .then(|| format!("expected Err({want}), got Err({}: {e})", variant(e))),
    }
}
