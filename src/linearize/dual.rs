//! The scalar types a model is written over: [`Scalar`], implemented for `f64` and [`Dual`].
//!
//! A forward-mode dual number `a + b·ε` with `ε² = 0` carries a value `a` and a derivative `b`
//! through every operation: `f(a + b·ε) = f(a) + f'(a)·b·ε`. Seeding one input with `b = 1`
//! and the others with `b = 0` makes the ε-part of each output the exact partial derivative
//! with respect to that input — no step size, no truncation error, only the rounding of the
//! derivative formulas themselves (Griewank & Walther, *Evaluating Derivatives*, 2nd ed.,
//! SIAM 2008, ch. 3). Unlike the complex step, `abs`, comparisons and branches are fine: they
//! act on the value part.
//!
//! # Example
//! Partial derivatives of f(x, y) = y·sin x by seeding one input at a time: ∂f/∂x = y·cos x and
//! ∂f/∂y = sin x, exactly (to the last bit, no step size involved).
//! ```rust
//! use kendali::linearize::{Dual, Scalar};
//! fn f<T: Scalar>(x: T, y: T) -> T { x.sin() * y }
//! let (x, y) = (0.7, 3.0);
//! let dfdx = f(Dual::variable(x), Dual::constant(y));
//! let dfdy = f(Dual::constant(x), Dual::variable(y));
//! assert_eq!(dfdx.value(), f(x, y));
//! assert_eq!(dfdx.derivative(), x.cos() * y);
//! assert_eq!(dfdy.derivative(), x.sin());
//! ```

use core::fmt;
use core::ops::{Add, AddAssign, Div, DivAssign, Mul, MulAssign, Neg, Sub, SubAssign};

/// The constant type a [`Scalar`] mixes with — `f64` for every scalar of the crate.
///
/// It exists so that `f64` may stand on the *left* of an operator in generic model code
/// (`2.0 * x`, `self.g / l * x`, `1.0 - x`, `0.0 < x`): Rust does not carry a bound such as
/// `where f64: Mul<Self>` from a trait's definition to the places that use the trait
/// (rust-lang/rust#20671), but it does carry bounds written on a supertrait's associated
/// type. [`Scalar`] requires `ScalarConstant<Constant = f64>` and states the operator bounds
/// on `Constant`, so inside `fn dynamics<T: Scalar>(..)` the compiler knows
/// `f64: Mul<T, Output = T>` and the rest.
///
/// A bound on `f64` in scope hides `f64`'s other operator impls from type inference in that
/// body, so the bounds restate `f64 ∘ f64 → f64` (`+ − × /`, `==`, `<`): f64 arithmetic
/// beside the model's scalars keeps compiling. Only `f64` with a third type (`f64 * &f64`,
/// `f64 * Complex64`) inside a generic model body needs a dereference or an explicit type.
///
/// # Examples
/// ```
/// use kendali::linearize::{Dual, Scalar, ScalarConstant};
/// fn is_f64<T: ScalarConstant<Constant = f64>>() {}
/// is_f64::<Dual>();
/// fn g<T: Scalar>(x: T) -> T { 2.0 * x - 1.0 / x }
/// assert_eq!(g(2.0), 3.5);
/// ```
pub trait ScalarConstant {
    /// Always `f64`.
    type Constant;
}

impl ScalarConstant for f64 {
    type Constant = f64;
}

/// The number type a [`NonlinearModel`](super::NonlinearModel) is written over: `f64` for
/// simulation, [`Dual`] for exact Jacobians.
///
/// # Writing model code
/// Write the model as you would for `f64`:
/// - arithmetic between scalars and with `f64` constants **on either side**: `x * 2.0`,
///   `2.0 * x`, `self.g / l * x.sin()`, `1.0 - x`, `x += 1.0` (for `f64` on the left see
///   [`ScalarConstant`]);
/// - comparisons between scalars and with `f64` (`x > 0.0`, `0.0 < x`), which look at the
///   [`value`](Scalar::value) only, so a model may branch on its state;
/// - constants as `T::from(0.5)` or [`Scalar::from_f64`] where a `T` is needed (a sum's start,
///   an array initialiser);
/// - the usual functions below, with the same names and arguments as `f64`'s; the binary ones
///   (`min`, `max`, `atan2`, `hypot`) take a scalar or an `f64`.
///
/// ```
/// use kendali::linearize::{jacobians, NonlinearModel, Scalar};
/// /// A damped pendulum with a saturated torque: θ'' = −(g/ℓ)·sin θ − c·θ' + sat(u).
/// struct Pendulum { g: f64, l: f64, c: f64 }
/// impl NonlinearModel for Pendulum {
///     fn states(&self) -> usize { 2 }
///     fn inputs(&self) -> usize { 1 }
///     fn outputs(&self) -> usize { 1 }
///     fn dynamics<T: Scalar>(&self, x: &[T], u: &[T], dx: &mut [T]) {
///         dx[0] = x[1];
///         dx[1] = -self.g / self.l * x[0].sin() - self.c * x[1] + u[0].max(-2.0).min(2.0);
///     }
///     fn output<T: Scalar>(&self, x: &[T], _u: &[T], y: &mut [T]) {
///         y[0] = 180.0 / std::f64::consts::PI * x[0]; // degrees
///     }
/// }
/// let j = jacobians(&Pendulum { g: 9.81, l: 0.5, c: 0.1 }, &[0.0, 0.0], &[0.0])?;
/// assert!((j.a[(1, 0)] + 9.81 / 0.5).abs() < 1e-12 && j.b[(1, 0)] == 1.0);
/// # Ok::<(), kendali::Error>(())
/// ```
///
/// # Derivatives
/// On [`Dual`] every function carries its exact derivative. Where a function is not
/// differentiable the derivative is a one-sided or conventional value: `abs` takes +1 at 0,
/// `min`/`max` the derivative of the argument they return (the first on a tie), `clamp` that
/// of the bound it returns, `signum` 0, `hypot` 0 at (0, 0); `sqrt`, `cbrt`, `asin`, `acos`,
/// `acosh`, `atanh` have an infinite derivative at the ends of their domains.
///
/// # Examples
/// ```
/// use kendali::linearize::{Dual, Scalar};
/// fn f<T: Scalar>(x: T) -> T { 3.0 * x.sin() * x + 1.0 }
/// let d = f(Dual::variable(0.5));
/// assert_eq!(d.value(), f(0.5));
/// assert!((d.derivative() - 3.0 * (0.5f64.cos() * 0.5 + 0.5f64.sin())).abs() < 1e-15);
/// ```
pub trait Scalar:
    Copy
    + fmt::Debug
    + From<f64>
    + PartialOrd
    + PartialEq<f64>
    + PartialOrd<f64>
    + Add<Output = Self>
    + Sub<Output = Self>
    + Mul<Output = Self>
    + Div<Output = Self>
    + Neg<Output = Self>
    + Add<f64, Output = Self>
    + Sub<f64, Output = Self>
    + Mul<f64, Output = Self>
    + Div<f64, Output = Self>
    + AddAssign
    + SubAssign
    + MulAssign
    + DivAssign
    + AddAssign<f64>
    + SubAssign<f64>
    + MulAssign<f64>
    + DivAssign<f64>
    + ScalarConstant<Constant = f64>
    + ScalarConstant<
        Constant: Add<Self, Output = Self>
                      + Sub<Self, Output = Self>
                      + Mul<Self, Output = Self>
                      + Div<Self, Output = Self>
                      + PartialEq<Self>
                      + PartialOrd<Self>
                      // restated so that f64-with-f64 code in a generic body still compiles
                      + Add<f64, Output = f64>
                      + Sub<f64, Output = f64>
                      + Mul<f64, Output = f64>
                      + Div<f64, Output = f64>
                      + PartialEq<f64>
                      + PartialOrd<f64>,
    >
{
    /// A constant (derivative zero); the same as `T::from(v)`.
    fn from_f64(v: f64) -> Self;
    /// The value part.
    fn value(self) -> f64;
    /// Sine (radians).
    fn sin(self) -> Self;
    /// Cosine (radians).
    fn cos(self) -> Self;
    /// (sin, cos), computed together.
    fn sin_cos(self) -> (Self, Self) {
        (self.sin(), self.cos())
    }
    /// Tangent (radians).
    fn tan(self) -> Self;
    /// Arc sine in [−π/2, π/2] (NaN outside [−1, 1]).
    fn asin(self) -> Self;
    /// Arc cosine in [0, π] (NaN outside [−1, 1]).
    fn acos(self) -> Self;
    /// Arc tangent in (−π/2, π/2).
    fn atan(self) -> Self;
    /// Arc tangent of self/x in (−π, π] (the quadrant from both signs).
    fn atan2(self, x: impl Into<Self>) -> Self;
    /// Hyperbolic sine.
    fn sinh(self) -> Self;
    /// Hyperbolic cosine.
    fn cosh(self) -> Self;
    /// Hyperbolic tangent.
    fn tanh(self) -> Self;
    /// Inverse hyperbolic sine.
    fn asinh(self) -> Self;
    /// Inverse hyperbolic cosine (NaN below 1).
    fn acosh(self) -> Self;
    /// Inverse hyperbolic tangent (NaN outside [−1, 1]).
    fn atanh(self) -> Self;
    /// e^x.
    fn exp(self) -> Self;
    /// e^x − 1, accurate near 0.
    fn exp_m1(self) -> Self;
    /// Natural logarithm (NaN for x < 0, −∞ at 0).
    fn ln(self) -> Self;
    /// ln(1 + x), accurate near 0.
    fn ln_1p(self) -> Self;
    /// Base-10 logarithm.
    fn log10(self) -> Self;
    /// Square root (the derivative is infinite at 0).
    fn sqrt(self) -> Self;
    /// Cube root (defined for negative x; the derivative is infinite at 0).
    fn cbrt(self) -> Self;
    /// √(self² + y²) without overflow.
    fn hypot(self, y: impl Into<Self>) -> Self;
    /// 1/x.
    fn recip(self) -> Self;
    /// Integer power.
    fn powi(self, n: i32) -> Self;
    /// Real power x^p (x > 0 for a finite derivative).
    fn powf(self, p: f64) -> Self;
    /// Absolute value (derivative sign(x); at 0 the derivative is taken as +1).
    fn abs(self) -> Self;
    /// The sign, ±1 (as `f64::signum`: +1 for +0, NaN for NaN); derivative 0.
    fn signum(self) -> Self;
    /// The smaller of the two (by value; `self` on a tie, the other if `self` is NaN).
    fn min(self, other: impl Into<Self>) -> Self;
    /// The larger of the two (by value; `self` on a tie, the other if `self` is NaN).
    fn max(self, other: impl Into<Self>) -> Self;
    /// `self` limited to [`lo`, `hi`] (by value).
    ///
    /// # Panics
    /// If `lo > hi` or either is NaN (as `f64::clamp`).
    #[track_caller]
    fn clamp(self, lo: impl Into<Self>, hi: impl Into<Self>) -> Self {
        let (lo, hi) = (lo.into(), hi.into());
        assert!(lo <= hi, "clamp needs lo <= hi, got {lo:?} > {hi:?}");
        if self < lo {
            lo
        } else if self > hi {
            hi
        } else {
            self
        }
    }
}

impl Scalar for f64 {
    #[inline(always)]
    fn from_f64(v: f64) -> Self {
        v
    }
    #[inline(always)]
    fn value(self) -> f64 {
        self
    }
    #[inline(always)]
    fn sin(self) -> Self {
        num_traits::Float::sin(self)
    }
    #[inline(always)]
    fn cos(self) -> Self {
        num_traits::Float::cos(self)
    }
    #[inline(always)]
    fn sin_cos(self) -> (Self, Self) {
        num_traits::Float::sin_cos(self)
    }
    #[inline(always)]
    fn tan(self) -> Self {
        num_traits::Float::tan(self)
    }
    #[inline(always)]
    fn asin(self) -> Self {
        num_traits::Float::asin(self)
    }
    #[inline(always)]
    fn acos(self) -> Self {
        num_traits::Float::acos(self)
    }
    #[inline(always)]
    fn atan(self) -> Self {
        num_traits::Float::atan(self)
    }
    #[inline(always)]
    fn atan2(self, x: impl Into<Self>) -> Self {
        num_traits::Float::atan2(self, x.into())
    }
    #[inline(always)]
    fn sinh(self) -> Self {
        num_traits::Float::sinh(self)
    }
    #[inline(always)]
    fn cosh(self) -> Self {
        num_traits::Float::cosh(self)
    }
    #[inline(always)]
    fn tanh(self) -> Self {
        num_traits::Float::tanh(self)
    }
    #[inline(always)]
    fn asinh(self) -> Self {
        num_traits::Float::asinh(self)
    }
    #[inline(always)]
    fn acosh(self) -> Self {
        num_traits::Float::acosh(self)
    }
    #[inline(always)]
    fn atanh(self) -> Self {
        num_traits::Float::atanh(self)
    }
    #[inline(always)]
    fn exp(self) -> Self {
        num_traits::Float::exp(self)
    }
    #[inline(always)]
    fn exp_m1(self) -> Self {
        num_traits::Float::exp_m1(self)
    }
    #[inline(always)]
    fn ln(self) -> Self {
        num_traits::Float::ln(self)
    }
    #[inline(always)]
    fn ln_1p(self) -> Self {
        num_traits::Float::ln_1p(self)
    }
    #[inline(always)]
    fn log10(self) -> Self {
        num_traits::Float::log10(self)
    }
    #[inline(always)]
    fn sqrt(self) -> Self {
        num_traits::Float::sqrt(self)
    }
    #[inline(always)]
    fn cbrt(self) -> Self {
        num_traits::Float::cbrt(self)
    }
    #[inline(always)]
    fn hypot(self, y: impl Into<Self>) -> Self {
        num_traits::Float::hypot(self, y.into())
    }
    #[inline(always)]
    fn recip(self) -> Self {
        1.0 / self
    }
    #[inline(always)]
    fn powi(self, n: i32) -> Self {
        num_traits::Float::powi(self, n)
    }
    #[inline(always)]
    fn powf(self, p: f64) -> Self {
        num_traits::Float::powf(self, p)
    }
    #[inline(always)]
    fn abs(self) -> Self {
        num_traits::Float::abs(self)
    }
    #[inline(always)]
    fn signum(self) -> Self {
        num_traits::Float::signum(self)
    }
    #[inline(always)]
    fn min(self, other: impl Into<Self>) -> Self {
        let other = other.into();
        // not f64::min: the same tie and NaN rule as Dual's
        if other < self || self.is_nan() {
            other
        } else {
            self
        }
    }
    #[inline(always)]
    fn max(self, other: impl Into<Self>) -> Self {
        let other = other.into();
        if other > self || self.is_nan() {
            other
        } else {
            self
        }
    }
}

/// A forward-mode dual number `value + derivative·ε`, `ε² = 0`.
///
/// # Examples
/// ```
/// use kendali::linearize::{Dual, Scalar};
/// let x = Dual::variable(2.0);
/// let y = x * x * 3.0 + x.exp();
/// assert_eq!(y.value(), 12.0 + 2f64.exp());
/// assert_eq!(y.derivative(), 12.0 + 2f64.exp());
/// ```
#[derive(Clone, Copy, Debug, Default, PartialEq)]
pub struct Dual {
    value: f64,
    derivative: f64,
}

impl Dual {
    /// `value + derivative·ε`.
    ///
    /// # Examples
    /// ```
    /// use kendali::linearize::Dual;
    /// assert_eq!(Dual::new(1.0, 2.0).derivative(), 2.0);
    /// ```
    #[must_use]
    pub const fn new(value: f64, derivative: f64) -> Self {
        Self { value, derivative }
    }

    /// The independent variable at `value` (derivative 1).
    ///
    /// # Examples
    /// ```
    /// use kendali::linearize::Dual;
    /// assert_eq!(Dual::variable(3.0).derivative(), 1.0);
    /// ```
    #[must_use]
    pub const fn variable(value: f64) -> Self {
        Self::new(value, 1.0)
    }

    /// A constant (derivative 0).
    ///
    /// # Examples
    /// ```
    /// use kendali::linearize::Dual;
    /// assert_eq!(Dual::constant(3.0).derivative(), 0.0);
    /// ```
    #[must_use]
    pub const fn constant(value: f64) -> Self {
        Self::new(value, 0.0)
    }

    /// The derivative (ε) part.
    ///
    /// # Examples
    /// ```
    /// use kendali::linearize::{Dual, Scalar};
    /// assert_eq!((Dual::variable(3.0) * 2.0).derivative(), 2.0);
    /// ```
    #[must_use]
    pub const fn derivative(self) -> f64 {
        self.derivative
    }

    #[inline(always)]
    fn chain(self, f: f64, df: f64) -> Self {
        Self::new(f, df * self.derivative)
    }
}

impl PartialOrd for Dual {
    fn partial_cmp(&self, other: &Self) -> Option<core::cmp::Ordering> {
        self.value.partial_cmp(&other.value)
    }
}

impl fmt::Display for Dual {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        write!(f, "{} + {}ε", self.value, self.derivative)
    }
}

impl Add for Dual {
    type Output = Self;
    #[inline(always)]
    fn add(self, o: Self) -> Self {
        Self::new(self.value + o.value, self.derivative + o.derivative)
    }
}
impl Sub for Dual {
    type Output = Self;
    #[inline(always)]
    fn sub(self, o: Self) -> Self {
        Self::new(self.value - o.value, self.derivative - o.derivative)
    }
}
impl Mul for Dual {
    type Output = Self;
    #[inline(always)]
    fn mul(self, o: Self) -> Self {
        Self::new(
            self.value * o.value,
            self.derivative * o.value + self.value * o.derivative,
        )
    }
}
impl Div for Dual {
    type Output = Self;
    #[inline(always)]
    fn div(self, o: Self) -> Self {
        let q = self.value / o.value;
        Self::new(q, (self.derivative - q * o.derivative) / o.value)
    }
}
impl Neg for Dual {
    type Output = Self;
    #[inline(always)]
    fn neg(self) -> Self {
        Self::new(-self.value, -self.derivative)
    }
}
impl Add<f64> for Dual {
    type Output = Self;
    #[inline(always)]
    fn add(self, o: f64) -> Self {
        Self::new(self.value + o, self.derivative)
    }
}
impl Sub<f64> for Dual {
    type Output = Self;
    #[inline(always)]
    fn sub(self, o: f64) -> Self {
        Self::new(self.value - o, self.derivative)
    }
}
impl Mul<f64> for Dual {
    type Output = Self;
    #[inline(always)]
    fn mul(self, o: f64) -> Self {
        Self::new(self.value * o, self.derivative * o)
    }
}
impl Div<f64> for Dual {
    type Output = Self;
    #[inline(always)]
    fn div(self, o: f64) -> Self {
        Self::new(self.value / o, self.derivative / o)
    }
}
macro_rules! assign {
    ($tr:ident, $m:ident, $op:tt) => {
        impl $tr for Dual {
            #[inline(always)]
            fn $m(&mut self, o: Self) {
                *self = *self $op o;
            }
        }
    };
}
assign!(AddAssign, add_assign, +);
assign!(SubAssign, sub_assign, -);
assign!(MulAssign, mul_assign, *);
assign!(DivAssign, div_assign, /);
macro_rules! assign_f64 {
    ($tr:ident, $m:ident, $op:tt) => {
        impl $tr<f64> for Dual {
            #[inline(always)]
            fn $m(&mut self, o: f64) {
                *self = *self $op o;
            }
        }
    };
}
assign_f64!(AddAssign, add_assign, +);
assign_f64!(SubAssign, sub_assign, -);
assign_f64!(MulAssign, mul_assign, *);
assign_f64!(DivAssign, div_assign, /);

// f64 on the left: c + x, c − x, c·x, c/x (d(c/x) = −c·dx/x²).
impl Add<Dual> for f64 {
    type Output = Dual;
    #[inline(always)]
    fn add(self, o: Dual) -> Dual {
        Dual::new(self + o.value, o.derivative)
    }
}
impl Sub<Dual> for f64 {
    type Output = Dual;
    #[inline(always)]
    fn sub(self, o: Dual) -> Dual {
        Dual::new(self - o.value, -o.derivative)
    }
}
impl Mul<Dual> for f64 {
    type Output = Dual;
    #[inline(always)]
    fn mul(self, o: Dual) -> Dual {
        Dual::new(self * o.value, self * o.derivative)
    }
}
impl Div<Dual> for f64 {
    type Output = Dual;
    #[inline(always)]
    fn div(self, o: Dual) -> Dual {
        let q = self / o.value;
        Dual::new(q, -q * o.derivative / o.value)
    }
}

impl From<f64> for Dual {
    /// A constant (derivative 0).
    #[inline(always)]
    fn from(v: f64) -> Self {
        Self::constant(v)
    }
}

impl ScalarConstant for Dual {
    type Constant = f64;
}

// Comparisons with constants look at the value, as Dual–Dual comparisons do.
impl PartialEq<f64> for Dual {
    #[inline(always)]
    fn eq(&self, o: &f64) -> bool {
        self.value == *o
    }
}
impl PartialOrd<f64> for Dual {
    #[inline(always)]
    fn partial_cmp(&self, o: &f64) -> Option<core::cmp::Ordering> {
        self.value.partial_cmp(o)
    }
}
impl PartialEq<Dual> for f64 {
    #[inline(always)]
    fn eq(&self, o: &Dual) -> bool {
        *self == o.value
    }
}
impl PartialOrd<Dual> for f64 {
    #[inline(always)]
    fn partial_cmp(&self, o: &Dual) -> Option<core::cmp::Ordering> {
        self.partial_cmp(&o.value)
    }
}

// Derivative formulas: the standard tables (e.g. Abramowitz & Stegun, Handbook of
// Mathematical Functions, §4.4.51–4.4.53 for the inverse circular and §4.6 for the
// hyperbolic functions); each is f(a + b·ε) = f(a) + f'(a)·b·ε.
impl Scalar for Dual {
    #[inline(always)]
    fn from_f64(v: f64) -> Self {
        Self::constant(v)
    }
    #[inline(always)]
    fn value(self) -> f64 {
        self.value
    }
    fn sin(self) -> Self {
        let (s, c) = self.value.sin_cos();
        self.chain(s, c)
    }
    fn cos(self) -> Self {
        let (s, c) = self.value.sin_cos();
        self.chain(c, -s)
    }
    fn sin_cos(self) -> (Self, Self) {
        let (s, c) = self.value.sin_cos();
        (self.chain(s, c), self.chain(c, -s))
    }
    fn tan(self) -> Self {
        let t = self.value.tan();
        self.chain(t, 1.0 + t * t)
    }
    fn asin(self) -> Self {
        let v = self.value;
        self.chain(v.asin(), 1.0 / (1.0 - v * v).sqrt())
    }
    fn acos(self) -> Self {
        let v = self.value;
        self.chain(v.acos(), -1.0 / (1.0 - v * v).sqrt())
    }
    fn atan(self) -> Self {
        let v = self.value;
        self.chain(v.atan(), 1.0 / (1.0 + v * v))
    }
    fn atan2(self, x: impl Into<Self>) -> Self {
        let x = x.into();
        let r2 = self.value * self.value + x.value * x.value;
        let d = if r2 == 0.0 {
            0.0
        } else {
            (x.value * self.derivative - self.value * x.derivative) / r2
        };
        Self::new(self.value.atan2(x.value), d)
    }
    fn sinh(self) -> Self {
        self.chain(self.value.sinh(), self.value.cosh())
    }
    fn cosh(self) -> Self {
        self.chain(self.value.cosh(), self.value.sinh())
    }
    fn tanh(self) -> Self {
        let t = self.value.tanh();
        self.chain(t, 1.0 - t * t)
    }
    fn asinh(self) -> Self {
        let v = self.value;
        self.chain(v.asinh(), 1.0 / (v * v + 1.0).sqrt())
    }
    fn acosh(self) -> Self {
        let v = self.value;
        self.chain(v.acosh(), 1.0 / ((v - 1.0).sqrt() * (v + 1.0).sqrt()))
    }
    fn atanh(self) -> Self {
        let v = self.value;
        self.chain(v.atanh(), 1.0 / (1.0 - v * v))
    }
    fn exp(self) -> Self {
        let e = self.value.exp();
        self.chain(e, e)
    }
    fn exp_m1(self) -> Self {
        self.chain(self.value.exp_m1(), self.value.exp())
    }
    fn ln(self) -> Self {
        self.chain(self.value.ln(), 1.0 / self.value)
    }
    fn ln_1p(self) -> Self {
        self.chain(self.value.ln_1p(), 1.0 / (1.0 + self.value))
    }
    fn log10(self) -> Self {
        self.chain(
            self.value.log10(),
            1.0 / (self.value * core::f64::consts::LN_10),
        )
    }
    fn sqrt(self) -> Self {
        let r = self.value.sqrt();
        self.chain(r, 0.5 / r)
    }
    fn cbrt(self) -> Self {
        let r = self.value.cbrt();
        self.chain(r, 1.0 / (3.0 * r * r))
    }
    fn hypot(self, y: impl Into<Self>) -> Self {
        let y = y.into();
        let h = self.value.hypot(y.value);
        let d = if h == 0.0 {
            0.0
        } else {
            (self.value * self.derivative + y.value * y.derivative) / h
        };
        Self::new(h, d)
    }
    fn recip(self) -> Self {
        let r = 1.0 / self.value;
        self.chain(r, -r * r)
    }
    fn powi(self, n: i32) -> Self {
        if n == 0 {
            return Self::constant(1.0);
        }
        self.chain(self.value.powi(n), f64::from(n) * self.value.powi(n - 1))
    }
    fn powf(self, p: f64) -> Self {
        if p == 0.0 {
            return Self::constant(1.0);
        }
        self.chain(self.value.powf(p), p * self.value.powf(p - 1.0))
    }
    fn abs(self) -> Self {
        if self.value < 0.0 {
            -self
        } else {
            self
        }
    }
    fn signum(self) -> Self {
        Self::constant(self.value.signum())
    }
    fn min(self, other: impl Into<Self>) -> Self {
        let other = other.into();
        if other.value < self.value || self.value.is_nan() {
            other
        } else {
            self
        }
    }
    fn max(self, other: impl Into<Self>) -> Self {
        let other = other.into();
        if other.value > self.value || self.value.is_nan() {
            other
        } else {
            self
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    fn d(f: impl Fn(Dual) -> Dual, x: f64) -> f64 {
        f(Dual::variable(x)).derivative()
    }

    #[test]
    fn elementary_derivatives() {
        let x = 0.7;
        assert!((d(|v| v.sin(), x) - x.cos()).abs() < 1e-16);
        assert!((d(|v| v.cos(), x) + x.sin()).abs() < 1e-16);
        assert!((d(|v| v.tan(), x) - 1.0 / (x.cos() * x.cos())).abs() < 1e-15);
        assert!((d(|v| v.exp(), x) - x.exp()).abs() < 1e-15);
        assert!((d(|v| v.ln(), x) - 1.0 / x).abs() < 1e-15);
        assert!((d(|v| v.sqrt(), x) - 0.5 / x.sqrt()).abs() < 1e-15);
        assert!((d(|v| v.powi(3), x) - 3.0 * x * x).abs() < 1e-15);
        assert!((d(|v| v.powf(2.5), x) - 2.5 * x.powf(1.5)).abs() < 1e-15);
        assert_eq!(d(|v| v.abs(), -x), -1.0);
        assert!((d(|v| v.tanh(), x) - (1.0 - x.tanh().powi(2))).abs() < 1e-15);
        assert!((d(|v| v.atan2(Dual::constant(2.0)), x) - 2.0 / (4.0 + x * x)).abs() < 1e-15);
        assert!((d(|v| Dual::constant(1.0) / v, x) + 1.0 / (x * x)).abs() < 1e-15);
        assert_eq!(d(|v| v.powi(0), x), 0.0);
        let mut v = Dual::variable(x);
        v += Dual::constant(1.0);
        v *= Dual::variable(x);
        v -= Dual::constant(0.5);
        v /= Dual::constant(2.0);
        assert!((v.derivative() - (2.0 * x + 1.0) / 2.0).abs() < 1e-15);
        assert!(Dual::constant(1.0) < Dual::new(2.0, -5.0));
        assert_eq!(format!("{}", Dual::new(1.0, 2.0)), "1 + 2ε");
    }
    /// Each function's dual derivative against a central difference (step 1e-6, error
    /// about h²·|f‴| ≈ 1e-11 here) at points inside its domain, and its value against f64's.
    #[test]
    fn every_function_matches_central_differences() {
        type F = fn(Dual) -> Dual;
        type G = fn(f64) -> f64;
        let cases: [(&str, F, G, &[f64]); 27] = [
            ("sin", |v| v.sin(), |v| v.sin(), &[-2.0, 0.3, 1.7]),
            ("cos", |v| v.cos(), |v| v.cos(), &[-2.0, 0.3, 1.7]),
            ("sin_cos.0", |v| v.sin_cos().0, |v| v.sin(), &[0.4]),
            ("sin_cos.1", |v| v.sin_cos().1, |v| v.cos(), &[0.4]),
            ("tan", |v| v.tan(), |v| v.tan(), &[-1.0, 0.2, 1.2]),
            ("asin", |v| v.asin(), |v| v.asin(), &[-0.9, 0.0, 0.6]),
            ("acos", |v| v.acos(), |v| v.acos(), &[-0.9, 0.0, 0.6]),
            ("atan", |v| v.atan(), |v| v.atan(), &[-3.0, 0.0, 0.6]),
            (
                "atan2(y, 1.5)",
                |v| v.atan2(1.5),
                |v| v.atan2(1.5),
                &[-2.0, 0.5],
            ),
            (
                "atan2(0.7, x)",
                |v| Dual::constant(0.7).atan2(v),
                |v| 0.7f64.atan2(v),
                &[-2.0, 0.5],
            ),
            ("sinh", |v| v.sinh(), |v| v.sinh(), &[-1.5, 0.0, 2.0]),
            ("cosh", |v| v.cosh(), |v| v.cosh(), &[-1.5, 0.1, 2.0]),
            ("tanh", |v| v.tanh(), |v| v.tanh(), &[-1.5, 0.0, 2.0]),
            ("asinh", |v| v.asinh(), |v| v.asinh(), &[-1.5, 0.0, 2.0]),
            ("acosh", |v| v.acosh(), |v| v.acosh(), &[1.2, 3.0]),
            ("atanh", |v| v.atanh(), |v| v.atanh(), &[-0.7, 0.0, 0.5]),
            ("exp", |v| v.exp(), |v| v.exp(), &[-1.0, 0.5, 2.0]),
            ("exp_m1", |v| v.exp_m1(), |v| v.exp_m1(), &[-1.0, 1e-3, 2.0]),
            ("ln", |v| v.ln(), |v| v.ln(), &[0.2, 1.0, 7.0]),
            ("ln_1p", |v| v.ln_1p(), |v| v.ln_1p(), &[-0.5, 1e-3, 7.0]),
            ("log10", |v| v.log10(), |v| v.log10(), &[0.2, 1.0, 7.0]),
            ("sqrt", |v| v.sqrt(), |v| v.sqrt(), &[0.2, 1.0, 7.0]),
            ("cbrt", |v| v.cbrt(), |v| v.cbrt(), &[-8.0, 0.2, 7.0]),
            (
                "hypot(x, -1.2)",
                |v| v.hypot(-1.2),
                |v| v.hypot(-1.2),
                &[-2.0, 0.0, 0.5],
            ),
            ("recip", |v| v.recip(), |v| v.recip(), &[-2.0, 0.5]),
            ("powi(-3)", |v| v.powi(-3), |v| v.powi(-3), &[-2.0, 0.5]),
            ("powf(1.7)", |v| v.powf(1.7), |v| v.powf(1.7), &[0.3, 2.0]),
        ];
        let h = 1e-6;
        for (name, f, g, points) in cases {
            for &x in points {
                let d = f(Dual::variable(x));
                assert_eq!(d.value(), g(x), "{name} value at {x}");
                let fd = (g(x + h) - g(x - h)) / (2.0 * h);
                let tol = 1e-8 * fd.abs().max(1.0);
                assert!(
                    (d.derivative() - fd).abs() < tol,
                    "{name}'({x}) = {} vs central difference {fd}",
                    d.derivative()
                );
            }
        }
    }

    #[test]
    fn piecewise_functions_and_constants_on_the_left() {
        let x = Dual::variable(0.7);
        // min / max / clamp return one argument, with its derivative
        assert_eq!(x.min(2.0), x);
        assert_eq!(x.min(0.5), Dual::constant(0.5));
        assert_eq!(x.max(0.5), x);
        assert_eq!(x.max(Dual::new(3.0, 2.0)).derivative(), 2.0);
        assert_eq!(x.clamp(-1.0, 0.5), Dual::constant(0.5));
        assert_eq!(x.clamp(-1.0, 1.0), x);
        assert_eq!(Scalar::max(f64::NAN, 1.0), 1.0);
        assert_eq!(Scalar::min(1.0, f64::NAN), 1.0);
        assert_eq!(Scalar::min(-1.0f64, 2.0), -1.0);
        // signum, abs, hypot at the origin
        assert_eq!(Dual::variable(-2.0).signum(), Dual::constant(-1.0));
        assert_eq!(Dual::variable(-2.0).abs().derivative(), -1.0);
        assert_eq!(Dual::variable(0.0).hypot(0.0).derivative(), 0.0);
        // f64 on the left: c + x, c − x, c·x, c/x
        assert_eq!(2.0 + x, Dual::new(2.7, 1.0));
        assert_eq!(2.0 - x, Dual::new(2.0 - 0.7, -1.0));
        assert_eq!(2.0 * x, Dual::new(1.4, 2.0));
        let q = 2.0 / x;
        assert_eq!(q.value(), 2.0 / 0.7);
        assert!((q.derivative() + 2.0 / (0.7 * 0.7)).abs() < 1e-15);
        assert!(1.0 < x * 2.0);
        assert!(x > 0.5);
        assert!(x == 0.7);
        assert!(0.7 == x);
        assert!(x != 0.8);
        let mut y = x;
        y += 1.0;
        y *= 2.0;
        y -= 0.5;
        y /= 4.0;
        assert_eq!(y, Dual::new((1.7 * 2.0 - 0.5) / 4.0, 0.5));
        assert_eq!(Dual::from(3.0), Dual::constant(3.0));
    }

    /// The natural generic code: constants on the left, comparisons with f64; the f64 and
    /// Dual evaluations agree.
    #[test]
    fn generic_code_with_constants_on_the_left() {
        fn f<T: Scalar>(x: T) -> T {
            let k = 3.0;
            let mut z = k * x * x - 1.0 / x + (2.0 - x).max(0.0) * 0.5;
            if 0.0 < x {
                z += 1.0;
            }
            z
        }
        let x = 1.3;
        let d = f(Dual::variable(x));
        assert_eq!(d.value(), f(x));
        assert!((d.derivative() - (6.0 * x + 1.0 / (x * x) - 0.5)).abs() < 1e-14);
    }
}
