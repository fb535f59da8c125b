//! Exact time responses of LTI models on a uniform grid.
//!
//! Continuous models are discretised once for the grid spacing Δt (zero-order hold by a
//! matrix exponential, see [`Discretization::Zoh`]) and then stepped with
//! `x[k+1] = Ad·x[k] + Bd·u[k]`, `y[k] = C·x[k] + D·u[k]`. For piecewise-constant inputs (steps) this
//! is exact up to rounding, whatever Δt is: the grid decides only where the response is
//! sampled, not its accuracy. This is also how python-control's `forced_response` works; a
//! general ODE solver is neither needed nor as accurate.
//!
//! ```
//! use kendali::TransferFunction;
//! let g = TransferFunction::new(&[1.0], &[1.0, 1.0])?; // 1/(s+1)
//! let t = kendali::response::linspace(0.0, 5.0, 501)?;
//! let r = g.step_response(&t)?;
//! let y = r.output(0);
//! assert!((y[100] - (1.0 - (-1.0f64).exp())).abs() < 1e-14); // t = 1 s
//! # Ok::<(), kendali::Error>(())
//! ```
//!
//! # Conventions
//! - Time vectors must be uniform and increasing; `t[0]` is the time at which the input is
//!   applied and the state equals the initial state (zero for step and impulse responses).
//! - A step response is the response to u = 1 on one input from a zero state; an impulse
//!   response (continuous time) is the response from x(0⁺) = B·eⱼ, which drops the Dirac
//!   component D·δ(t) of the output (python-control does the same and warns). In discrete time
//!   the impulse is the pulse `u[0] = 1/Ts` (python-control's convention, so that the discrete
//!   impulse response approximates the continuous one).
//! - Discrete models need Δt equal to their sample time.
//! - Outputs are stored outputs × samples; states (optional) states × samples.

mod grid;
mod simulate;

pub use grid::{default_time_grid, linspace, MAX_GRID_POINTS};

use nalgebra::DMatrix;

use crate::state_space::zoh_foh;
#[allow(unused_imports)]
use crate::Discretization;
use crate::{Error, Result, StateSpace, TransferFunction};

/// A sampled time response: times, outputs and (optionally) states.
#[derive(Clone, Debug, PartialEq)]
pub struct TimeResponse {
    t: Vec<f64>,
    y: DMatrix<f64>,
    x: Option<DMatrix<f64>>,
}

impl TimeResponse {
    /// A one-output response from its samples (`y.len() == t.len()`).
    pub(crate) fn single_output(t: &[f64], y: Vec<f64>) -> Self {
        debug_assert_eq!(t.len(), y.len());
        Self {
            t: t.to_vec(),
            y: DMatrix::from_row_slice(1, y.len(), &y),
            x: None,
        }
    }

    /// The sample times, seconds.
    #[must_use]
    pub fn t(&self) -> &[f64] {
        &self.t
    }

    /// The outputs, one row per output, one column per sample.
    #[must_use]
    pub fn y(&self) -> &DMatrix<f64> {
        &self.y
    }

    /// The states (one row per state), if they were asked for.
    #[must_use]
    pub fn x(&self) -> Option<&DMatrix<f64>> {
        self.x.as_ref()
    }

    /// One output's samples as a vector.
    ///
    /// # Panics
    /// If `i` is not below the number of outputs.
    #[must_use]
    #[track_caller]
    pub fn output(&self, i: usize) -> Vec<f64> {
        assert!(
            i < self.y.nrows(),
            "output index {i} out of range ({} outputs)",
            self.y.nrows()
        );
        self.y.row(i).iter().copied().collect()
    }

    /// The number of samples.
    #[must_use]
    pub fn len(&self) -> usize {
        self.t.len()
    }

    /// True if there are no samples (never, for responses made by this crate).
    #[must_use]
    pub fn is_empty(&self) -> bool {
        self.t.is_empty()
    }
}

/// How a sampled input is interpolated between grid points in [`StateSpace::forced_response`].
#[derive(Clone, Copy, Debug, Default, PartialEq, Eq)]
pub enum InputHold {
    /// Held constant over each interval (zero-order hold) — what a sampled controller does.
    #[default]
    Zoh,
    /// Linear between samples (first-order hold) — python-control's `forced_response` convention.
    Linear,
}

/// Options for the state-space responses.
#[derive(Clone, Copy, Debug, Default, PartialEq)]
pub struct ResponseOptions {
    /// Keep the state trajectory in [`TimeResponse::x`].
    pub store_states: bool,
    /// Input interpolation for forced responses.
    pub hold: InputHold,
}

/// Checks a time grid and returns its spacing.
fn check_grid(t: &[f64], ts: Option<f64>) -> Result<f64> {
    if t.is_empty() {
        return Err(Error::EmptyInput { what: "time grid" });
    }
    crate::error::check_finite("time grid", t)?;
    if t.len() == 1 {
        return Ok(ts.unwrap_or(1.0));
    }
    let dt = (t[t.len() - 1] - t[0]) / (t.len() - 1) as f64;
    if dt <= 0.0 {
        return Err(Error::InvalidParameter {
            name: "time grid spacing",
            value: dt,
            reason: "the time grid must be strictly increasing",
        });
    }
    let tol = 1e-9 * dt.max(t[0].abs().max(t[t.len() - 1].abs()) * 1e-6);
    let bad =
        |(&a, &b): (&f64, &f64)| ((b - a) - dt).abs() > 1e3 * tol.max(f64::EPSILON * b.abs() * 4.0);
    // A branch-free pass (vectorised; this check is a visible part of a 2-state response),
    // then the first bad step only if there is one.
    let steps = || t.iter().zip(&t[1..]);
    if steps().fold(false, |any, w| any | bad(w)) {
        if let Some(k) = steps().position(bad) {
            return Err(Error::InvalidParameter {
                name: "time grid step",
                value: t[k + 1] - t[k],
                reason: if k == 0 {
                    "the time grid must be uniform"
                } else {
                    "the time grid must be uniform (use linspace)"
                },
            });
        }
    }
    if let Some(ts) = ts {
        if ((dt - ts) / ts).abs() > 1e-9 {
            return Err(Error::InvalidParameter {
                name: "time grid step",
                value: dt,
                reason: "a discrete model needs a grid spaced by its sample time",
            });
        }
    }
    Ok(dt)
}

/// # Time responses
impl StateSpace {
    /// The unit-step response from input `input`, zero initial state, on the uniform grid `t`.
    ///
    /// # Errors
    /// [`Error::IndexOutOfRange`] for a bad input; [`Error::EmptyInput`], [`Error::NonFinite`]
    /// or [`Error::InvalidParameter`] for a grid that is empty, non-finite, non-uniform or (for
    /// a discrete model) not spaced by the sample time.
    ///
    /// # Examples
    /// ```
    /// use kendali::StateSpace;
    /// use nalgebra::dmatrix;
    /// let ss = StateSpace::new(dmatrix![-2.0], dmatrix![2.0], dmatrix![1.0], dmatrix![0.0])?;
    /// let r = ss.step_response(0, &[0.0, 0.5, 1.0])?;
    /// assert!((r.y()[(0, 2)] - (1.0 - (-2.0f64).exp())).abs() < 1e-15);
    /// # Ok::<(), kendali::Error>(())
    /// ```
    pub fn step_response(&self, input: usize, t: &[f64]) -> Result<TimeResponse> {
        self.step_response_with(input, t, ResponseOptions::default())
    }

    /// [`StateSpace::step_response`] with options (e.g. to keep the states).
    ///
    /// # Errors
    /// As [`StateSpace::step_response`].
    pub fn step_response_with(
        &self,
        input: usize,
        t: &[f64],
        opts: ResponseOptions,
    ) -> Result<TimeResponse> {
        self.check_io(0, input)?;
        let dt = check_grid(t, self.sample_time())?;
        let (ad, bd) = self.discrete_matrices(dt)?;
        let mut u = nalgebra::DVector::zeros(self.inputs());
        u[input] = 1.0;
        let x0 = nalgebra::DVector::zeros(self.states());
        let (y, x) = simulate::constant_input(
            &ad,
            &bd,
            self.c(),
            self.d(),
            &x0,
            &u,
            t.len(),
            opts.store_states,
        );
        Ok(TimeResponse {
            t: t.to_vec(),
            y,
            x,
        })
    }

    /// The impulse response from input `input` (see the [module conventions](self)).
    ///
    /// # Errors
    /// As [`StateSpace::step_response`].
    pub fn impulse_response(&self, input: usize, t: &[f64]) -> Result<TimeResponse> {
        self.check_io(0, input)?;
        let dt = check_grid(t, self.sample_time())?;
        let (p, n) = (self.outputs(), t.len());
        let mut y = DMatrix::zeros(p, n);
        match self.sample_time() {
            None => {
                let (ad, _) = self.discrete_matrices(dt)?;
                let x0 = self.b().column(input).into_owned();
                simulate::free_into(&ad, self.c(), x0.as_slice(), n, y.as_mut_slice());
            }
            Some(ts) => {
                // The pulse u[0] = 1/Ts: y[0] = D·u[0], x[1] = B·u[0], then the free response.
                let u0 = 1.0 / ts;
                for (yi, &di) in y
                    .column_mut(0)
                    .iter_mut()
                    .zip(self.d().column(input).iter())
                {
                    *yi = di * u0;
                }
                let x1: Vec<f64> = self.b().column(input).iter().map(|&b| b * u0).collect();
                if let Some(rest) = y.as_mut_slice().get_mut(p..) {
                    simulate::free_into(self.a(), self.c(), &x1, n - 1, rest);
                }
            }
        }
        Ok(TimeResponse {
            t: t.to_vec(),
            y,
            x: None,
        })
    }

    /// The free response from the initial state `x0` (zero input).
    ///
    /// # Errors
    /// [`Error::DimensionMismatch`] if `x0` does not have one entry per state, plus the grid
    /// errors of [`StateSpace::step_response`].
    pub fn initial_response(&self, x0: &[f64], t: &[f64]) -> Result<TimeResponse> {
        let dt = check_grid(t, self.sample_time())?;
        self.check_x0(x0)?;
        let (ad, _) = self.discrete_matrices(dt)?;
        let mut y = DMatrix::zeros(self.outputs(), t.len());
        simulate::free_into(&ad, self.c(), x0, t.len(), y.as_mut_slice());
        Ok(TimeResponse {
            t: t.to_vec(),
            y,
            x: None,
        })
    }

    /// Checks an initial state's length and values.
    fn check_x0(&self, v: &[f64]) -> Result<()> {
        if v.len() != self.states() {
            return Err(Error::DimensionMismatch {
                what: "initial state (states x 1)",
                expected: (self.states(), 1),
                found: (v.len(), 1),
            });
        }
        crate::error::check_finite("initial state", v)
    }

    /// The response to sampled inputs `u` (inputs × samples, one column per time in `t`) from
    /// the initial state `x0` (zero if `None`), with the inputs held constant between samples.
    ///
    /// # Errors
    /// [`Error::DimensionMismatch`] for a `u` or `x0` of the wrong size, [`Error::NonFinite`]
    /// for non-finite inputs, plus the grid errors of [`StateSpace::step_response`].
    pub fn forced_response(
        &self,
        t: &[f64],
        u: &DMatrix<f64>,
        x0: Option<&[f64]>,
    ) -> Result<TimeResponse> {
        self.forced_response_with(t, u, x0, ResponseOptions::default())
    }

    /// [`StateSpace::forced_response`] with options: keep the states, or interpolate the input
    /// linearly between samples ([`InputHold::Linear`], python-control's convention).
    ///
    /// # Errors
    /// As [`StateSpace::forced_response`].
    pub fn forced_response_with(
        &self,
        t: &[f64],
        u: &DMatrix<f64>,
        x0: Option<&[f64]>,
        opts: ResponseOptions,
    ) -> Result<TimeResponse> {
        let dt = check_grid(t, self.sample_time())?;
        if u.shape() != (self.inputs(), t.len()) {
            return Err(Error::DimensionMismatch {
                what: "input samples (inputs x samples)",
                expected: (self.inputs(), t.len()),
                found: u.shape(),
            });
        }
        crate::linalg::check_finite_matrix("input samples", u)?;
        self.forced_samples(t, dt, u.as_slice(), x0, opts)
    }

    /// The forced response to column-major inputs × samples `u`, already checked.
    fn forced_samples(
        &self,
        t: &[f64],
        dt: f64,
        u: &[f64],
        x0: Option<&[f64]>,
        opts: ResponseOptions,
    ) -> Result<TimeResponse> {
        let zeros;
        let x0 = match x0 {
            Some(v) => {
                self.check_x0(v)?;
                v
            }
            None => {
                zeros = vec![0.0; self.states()];
                &zeros
            }
        };
        let linear = opts.hold == InputHold::Linear && !self.is_discrete();
        let (ad, b0, b1) = if linear {
            zoh_foh(self.a(), self.b(), dt)?
        } else {
            let (ad, bd) = self.discrete_matrices(dt)?;
            (ad, bd, DMatrix::zeros(0, 0))
        };
        let (y, x) = simulate::sampled_input(
            &ad,
            &b0,
            &b1,
            self.c(),
            self.d(),
            x0,
            u,
            self.inputs(),
            t.len(),
            opts.store_states,
        );
        Ok(TimeResponse {
            t: t.to_vec(),
            y,
            x,
        })
    }

    /// (Ad, Bd) for spacing dt: the model itself if discrete, its ZOH equivalent if continuous.
    fn discrete_matrices(&self, dt: f64) -> Result<(DMatrix<f64>, DMatrix<f64>)> {
        match self.sample_time() {
            Some(_) => Ok((self.a().clone(), self.b().clone())),
            None => crate::state_space::zoh_matrices(self.a(), self.b(), dt),
        }
    }
}

/// # Time responses
impl TransferFunction {
    /// The unit-step response on the uniform grid `t` (one output row).
    ///
    /// # Errors
    /// [`Error::Improper`] for an improper transfer function, plus the grid errors of
    /// [`StateSpace::step_response`].
    pub fn step_response(&self, t: &[f64]) -> Result<TimeResponse> {
        self.to_state_space()?.step_response(0, t)
    }

    /// The impulse response (see the [module conventions](self)).
    ///
    /// # Errors
    /// As [`TransferFunction::step_response`].
    ///
    /// ```
    /// let g = kendali::TransferFunction::new(&[1.0], &[1.0, 2.0])?;
    /// let y = g.impulse_response(&[0.0, 1.0])?.output(0);
    /// assert!((y[0] - 1.0).abs() < 1e-15 && (y[1] - (-2.0f64).exp()).abs() < 1e-15);
    /// # Ok::<(), kendali::Error>(())
    /// ```
    pub fn impulse_response(&self, t: &[f64]) -> Result<TimeResponse> {
        self.to_state_space()?.impulse_response(0, t)
    }

    /// The response to the input samples `u` (one per time in `t`), held between samples.
    ///
    /// # Errors
    /// [`Error::DimensionMismatch`] if `u` and `t` differ in length, plus those of
    /// [`TransferFunction::step_response`].
    pub fn forced_response(&self, t: &[f64], u: &[f64]) -> Result<TimeResponse> {
        let ss = self.to_state_space()?;
        let dt = check_grid(t, ss.sample_time())?;
        if u.len() != t.len() {
            return Err(Error::DimensionMismatch {
                what: "input samples (inputs x samples)",
                expected: (1, t.len()),
                found: (1, u.len()),
            });
        }
        // a 1 × n matrix is its row: the same data and (row-major) error index
        crate::error::check_finite("input samples", u)?;
        ss.forced_samples(t, dt, u, None, ResponseOptions::default())
    }

    /// The step response on [`default_time_grid`].
    ///
    /// # Errors
    /// As [`TransferFunction::step_response`].
    pub fn step_response_auto(&self) -> Result<TimeResponse> {
        let ss = self.to_state_space()?;
        let t = default_time_grid(&ss)?;
        ss.step_response(0, &t)
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn grid_checks() {
        assert!(check_grid(&[], None).is_err());
        assert!(check_grid(&[0.0, 1.0, 3.0], None).is_err());
        assert!(check_grid(&[0.0, f64::NAN], None).is_err());
        assert!(check_grid(&[0.0, 0.1, 0.2], Some(0.2)).is_err());
        let t = linspace(0.0, 10.0, 10001).unwrap();
        assert!((check_grid(&t, None).unwrap() - 1e-3).abs() < 1e-15);
    }

    #[test]
    fn discrete_step_is_the_difference_equation() {
        let g = TransferFunction::new_discrete(&[0.5], &[1.0, -0.5], 0.1).unwrap();
        let t: Vec<f64> = (0..5).map(|k| k as f64 * 0.1).collect();
        let y = g.step_response(&t).unwrap().output(0);
        // y[k] = 0.5 y[k-1] + 0.5 u[k-1]
        let mut want = [0.0; 5];
        for k in 1..5 {
            want[k] = 0.5 * want[k - 1] + 0.5;
        }
        for (a, b) in y.iter().zip(want) {
            assert!((a - b).abs() < 1e-15);
        }
    }

    #[test]
    fn linear_hold_matches_ramp_exactly() {
        // 1/s driven by a ramp u = t: y = t²/2 exactly with linear hold, not with ZOH
        let ss = TransferFunction::new(&[1.0], &[1.0, 0.0])
            .unwrap()
            .to_state_space()
            .unwrap();
        let t = linspace(0.0, 1.0, 11).unwrap();
        let u = DMatrix::from_row_slice(1, 11, &t);
        let opts = ResponseOptions {
            hold: InputHold::Linear,
            ..Default::default()
        };
        let r = ss.forced_response_with(&t, &u, None, opts).unwrap();
        assert!((r.y()[(0, 10)] - 0.5).abs() < 1e-14);
        let z = ss.forced_response(&t, &u, None).unwrap();
        assert!((z.y()[(0, 10)] - 0.45).abs() < 1e-14); // left Riemann sum
    }
}
