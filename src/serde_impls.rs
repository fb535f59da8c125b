//! `Serialize`/`Deserialize` (feature `serde`) for the types whose fields are private.
//!
//! Plain data (gains, options, metrics, margins) derives both traits beside its definition.
//! The types with invariants — [`Polynomial`](crate::Polynomial),
//! [`TransferFunction`](crate::TransferFunction), [`StateSpace`](crate::StateSpace),
//! [`DelayedTransferFunction`](crate::DelayedTransferFunction), [`Zpk`](crate::Zpk),
//! [`Pid`](crate::Pid), [`SlidingMode`](crate::SlidingMode),
//! [`SlidingPid`](crate::SlidingPid) — are written as a plain *wire form* and read back through
//! their checked constructor, so a deserialised value is exactly as valid as a constructed
//! one: a zero denominator, a matrix of the wrong size or a negative `Ti` is a serde error
//! carrying the constructor's message, never an invalid object.
//!
//! Wire forms (field names as written):
//! - `Polynomial`: the coefficient array, descending powers (`[1.0, 2.0]` is `s + 2`).
//! - `TransferFunction`: `{ "num": [..], "den": [..], "sample_time": null | ts }`; the
//!   denominator is monic after reading, as after [`TransferFunction::new`](crate::TransferFunction::new).
//! - `StateSpace`: `{ "a": M, "b": M, "c": M, "d": M, "sample_time": .. }`, each matrix
//!   `M = { "rows": r, "cols": c, "data": [..] }` with `data` in row-major order (the sizes are
//!   explicit so that a model without states keeps its input and output counts).
//! - `DelayedTransferFunction`: `{ "tf": TransferFunction, "delay": L }`.
//! - `Zpk`: `{ "zeros": [[re, im], ..], "poles": [..], "gain": k, "sample_time": .. }`.
//! - `Pid`: `{ "gains": ParallelGains, "options": PidOptions }` — the configuration, not the
//!   run-time state: a controller read back starts as [`Pid::new`](crate::Pid::new) does
//!   (reset), so a saved tuning produces the same outputs as the original from its start.
//! - `SlidingMode`, `SlidingPid`: their options, likewise without the run-time state.
//!
//! Non-finite numbers: the fields documented to hold an infinity (output limits `±∞`,
//! `Ti = +∞` for no integral action, infinite margins) are written by human-readable formats
//! such as JSON, which have no infinity, as the strings `"inf"` / `"-inf"` (and NaN as
//! `"NaN"`), and read back from either a number or one of those strings; binary formats
//! write the float itself.

use num_traits::Float;
use serde::de::{self, Deserialize, Deserializer, Visitor};
use serde::ser::{Serialize, Serializer};

/// `#[serde(with = "crate::serde_impls::float")]` for a float field that may be non-finite.
pub(crate) mod float {
    use super::*;

    pub(crate) fn serialize<T, S>(value: &T, serializer: S) -> Result<S::Ok, S::Error>
    where
        T: Float + Serialize,
        S: Serializer,
    {
        if serializer.is_human_readable() && !value.is_finite() {
            let name = if value.is_nan() {
                "NaN"
            } else if *value > T::zero() {
                "inf"
            } else {
                "-inf"
            };
            serializer.serialize_str(name)
        } else {
            value.serialize(serializer)
        }
    }

    pub(crate) fn deserialize<'de, T, D>(deserializer: D) -> Result<T, D::Error>
    where
        T: Float + Deserialize<'de>,
        D: Deserializer<'de>,
    {
        if deserializer.is_human_readable() {
            deserializer.deserialize_any(FloatVisitor(core::marker::PhantomData))
        } else {
            T::deserialize(deserializer)
        }
    }

    struct FloatVisitor<T>(core::marker::PhantomData<T>);

    impl<T: Float> FloatVisitor<T> {
        fn cast<E: de::Error>(v: f64) -> Result<T, E> {
            num_traits::cast(v).ok_or_else(|| E::custom("number out of range"))
        }
    }

    impl<'de, T: Float> Visitor<'de> for FloatVisitor<T> {
        type Value = T;

        fn expecting(&self, f: &mut core::fmt::Formatter) -> core::fmt::Result {
            f.write_str("a number or one of the strings \"inf\", \"-inf\", \"NaN\"")
        }

        fn visit_f64<E: de::Error>(self, v: f64) -> Result<T, E> {
            Self::cast(v)
        }

        fn visit_f32<E: de::Error>(self, v: f32) -> Result<T, E> {
            num_traits::cast(v).ok_or_else(|| E::custom("number out of range"))
        }

        fn visit_i64<E: de::Error>(self, v: i64) -> Result<T, E> {
            Self::cast(v as f64)
        }

        fn visit_u64<E: de::Error>(self, v: u64) -> Result<T, E> {
            Self::cast(v as f64)
        }

        fn visit_str<E: de::Error>(self, v: &str) -> Result<T, E> {
            match v {
                "inf" | "+inf" | "Infinity" => Ok(T::infinity()),
                "-inf" | "-Infinity" => Ok(T::neg_infinity()),
                "NaN" | "nan" => Ok(T::nan()),
                _ => Err(E::invalid_value(de::Unexpected::Str(v), &self)),
            }
        }
    }
}

/// Controllers: written as their configuration, read back through `new`.
mod controllers {
    use super::*;
    use crate::control::{
        ParallelGains, Pid, PidOptions, SlidingMode, SlidingModeOptions, SlidingPid,
        SlidingPidOptions,
    };

    #[derive(serde::Serialize, serde::Deserialize)]
    #[serde(bound(
        serialize = "T: Float + Serialize",
        deserialize = "T: Float + Deserialize<'de>"
    ))]
    struct PidWire<T> {
        gains: ParallelGains<T>,
        options: PidOptions<T>,
    }

    impl<T: Float + Serialize> Serialize for Pid<T> {
        fn serialize<S: Serializer>(&self, serializer: S) -> Result<S::Ok, S::Error> {
            PidWire {
                gains: self.gains(),
                options: *self.options(),
            }
            .serialize(serializer)
        }
    }

    impl<'de, T: Float + Deserialize<'de>> Deserialize<'de> for Pid<T> {
        fn deserialize<D: Deserializer<'de>>(deserializer: D) -> Result<Self, D::Error> {
            let w = PidWire::<T>::deserialize(deserializer)?;
            Pid::new(w.gains, w.options).map_err(de::Error::custom)
        }
    }

    impl<T: Float + Serialize> Serialize for SlidingMode<T> {
        fn serialize<S: Serializer>(&self, serializer: S) -> Result<S::Ok, S::Error> {
            self.options().serialize(serializer)
        }
    }

    impl<'de, T: Float + Deserialize<'de>> Deserialize<'de> for SlidingMode<T> {
        fn deserialize<D: Deserializer<'de>>(deserializer: D) -> Result<Self, D::Error> {
            SlidingMode::new(SlidingModeOptions::deserialize(deserializer)?)
                .map_err(de::Error::custom)
        }
    }

    impl<T: Float + Serialize> Serialize for SlidingPid<T> {
        fn serialize<S: Serializer>(&self, serializer: S) -> Result<S::Ok, S::Error> {
            self.options().serialize(serializer)
        }
    }

    impl<'de, T: Float + Deserialize<'de>> Deserialize<'de> for SlidingPid<T> {
        fn deserialize<D: Deserializer<'de>>(deserializer: D) -> Result<Self, D::Error> {
            SlidingPid::new(SlidingPidOptions::deserialize(deserializer)?)
                .map_err(de::Error::custom)
        }
    }
}

/// Models: written as a wire form, read back through the checked constructor.
#[cfg(feature = "std")]
mod models {
    use super::*;
    use crate::{DelayedTransferFunction, Polynomial, StateSpace, TransferFunction, Zpk};
    use nalgebra::DMatrix;
    use num_complex::Complex64;

    impl Serialize for Polynomial {
        fn serialize<S: Serializer>(&self, serializer: S) -> Result<S::Ok, S::Error> {
            self.coeffs().serialize(serializer)
        }
    }

    impl<'de> Deserialize<'de> for Polynomial {
        fn deserialize<D: Deserializer<'de>>(deserializer: D) -> Result<Self, D::Error> {
            let c = Vec::<f64>::deserialize(deserializer)?;
            Polynomial::new(&c).map_err(de::Error::custom)
        }
    }

    #[derive(serde::Serialize, serde::Deserialize)]
    #[serde(deny_unknown_fields)]
    struct TransferFunctionWire {
        num: Vec<f64>,
        den: Vec<f64>,
        #[serde(default)]
        sample_time: Option<f64>,
    }

    impl Serialize for TransferFunction {
        fn serialize<S: Serializer>(&self, serializer: S) -> Result<S::Ok, S::Error> {
            TransferFunctionWire {
                num: self.num().coeffs().to_vec(),
                den: self.den().coeffs().to_vec(),
                sample_time: self.sample_time(),
            }
            .serialize(serializer)
        }
    }

    impl<'de> Deserialize<'de> for TransferFunction {
        fn deserialize<D: Deserializer<'de>>(deserializer: D) -> Result<Self, D::Error> {
            let w = TransferFunctionWire::deserialize(deserializer)?;
            match w.sample_time {
                None => TransferFunction::new(&w.num, &w.den),
                Some(ts) => TransferFunction::new_discrete(&w.num, &w.den, ts),
            }
            .map_err(de::Error::custom)
        }
    }

    #[derive(serde::Serialize, serde::Deserialize)]
    #[serde(deny_unknown_fields)]
    struct MatrixWire {
        rows: usize,
        cols: usize,
        /// Row-major.
        data: Vec<f64>,
    }

    impl MatrixWire {
        fn from_matrix(m: &DMatrix<f64>) -> Self {
            Self {
                rows: m.nrows(),
                cols: m.ncols(),
                data: m.transpose().as_slice().to_vec(),
            }
        }

        fn into_matrix<E: de::Error>(self, name: &str) -> Result<DMatrix<f64>, E> {
            if self.rows.checked_mul(self.cols) != Some(self.data.len()) {
                return Err(E::custom(format_args!(
                    "matrix {name}: {} entries for {}×{} (give rows·cols values, row-major)",
                    self.data.len(),
                    self.rows,
                    self.cols
                )));
            }
            Ok(DMatrix::from_row_slice(self.rows, self.cols, &self.data))
        }
    }

    #[derive(serde::Serialize, serde::Deserialize)]
    #[serde(deny_unknown_fields)]
    struct StateSpaceWire {
        a: MatrixWire,
        b: MatrixWire,
        c: MatrixWire,
        d: MatrixWire,
        #[serde(default)]
        sample_time: Option<f64>,
    }

    impl Serialize for StateSpace {
        fn serialize<S: Serializer>(&self, serializer: S) -> Result<S::Ok, S::Error> {
            StateSpaceWire {
                a: MatrixWire::from_matrix(self.a()),
                b: MatrixWire::from_matrix(self.b()),
                c: MatrixWire::from_matrix(self.c()),
                d: MatrixWire::from_matrix(self.d()),
                sample_time: self.sample_time(),
            }
            .serialize(serializer)
        }
    }

    impl<'de> Deserialize<'de> for StateSpace {
        fn deserialize<D: Deserializer<'de>>(deserializer: D) -> Result<Self, D::Error> {
            let w = StateSpaceWire::deserialize(deserializer)?;
            let a = w.a.into_matrix("A")?;
            let b = w.b.into_matrix("B")?;
            let c = w.c.into_matrix("C")?;
            let d = w.d.into_matrix("D")?;
            match w.sample_time {
                None => StateSpace::new(a, b, c, d),
                Some(ts) => StateSpace::new_discrete(a, b, c, d, ts),
            }
            .map_err(de::Error::custom)
        }
    }

    #[derive(serde::Serialize, serde::Deserialize)]
    #[serde(deny_unknown_fields)]
    struct DelayedWire {
        tf: TransferFunction,
        delay: f64,
    }

    impl Serialize for DelayedTransferFunction {
        fn serialize<S: Serializer>(&self, serializer: S) -> Result<S::Ok, S::Error> {
            DelayedWire {
                tf: self.rational().clone(),
                delay: self.delay(),
            }
            .serialize(serializer)
        }
    }

    impl<'de> Deserialize<'de> for DelayedTransferFunction {
        fn deserialize<D: Deserializer<'de>>(deserializer: D) -> Result<Self, D::Error> {
            let w = DelayedWire::deserialize(deserializer)?;
            DelayedTransferFunction::new(w.tf, w.delay).map_err(de::Error::custom)
        }
    }

    #[derive(serde::Serialize, serde::Deserialize)]
    #[serde(deny_unknown_fields)]
    struct ZpkWire {
        zeros: Vec<[f64; 2]>,
        poles: Vec<[f64; 2]>,
        gain: f64,
        #[serde(default)]
        sample_time: Option<f64>,
    }

    fn pairs(v: &[Complex64]) -> Vec<[f64; 2]> {
        v.iter().map(|z| [z.re, z.im]).collect()
    }

    fn complexes(v: &[[f64; 2]]) -> Vec<Complex64> {
        v.iter().map(|&[re, im]| Complex64::new(re, im)).collect()
    }

    impl Serialize for Zpk {
        fn serialize<S: Serializer>(&self, serializer: S) -> Result<S::Ok, S::Error> {
            ZpkWire {
                zeros: pairs(self.zeros()),
                poles: pairs(self.poles()),
                gain: self.gain(),
                sample_time: self.sample_time(),
            }
            .serialize(serializer)
        }
    }

    impl<'de> Deserialize<'de> for Zpk {
        fn deserialize<D: Deserializer<'de>>(deserializer: D) -> Result<Self, D::Error> {
            let w = ZpkWire::deserialize(deserializer)?;
            Zpk::new(
                complexes(&w.zeros),
                complexes(&w.poles),
                w.gain,
                w.sample_time,
            )
            .map_err(de::Error::custom)
        }
    }
}
