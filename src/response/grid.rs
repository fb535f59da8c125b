//! Time grids.

use crate::{Error, Result, StateSpace};

/// Most points [`linspace`] makes (10⁹, 8 GB of f64): a count beyond it is a typed error
/// before any allocation.
pub const MAX_GRID_POINTS: usize = 1_000_000_000;

/// `n` evenly spaced points from `start` to `end` inclusive (numpy's `linspace`).
///
/// The last point is exactly `end`.
///
/// # Errors
/// [`Error::NonFinite`] for non-finite ends, [`Error::InvalidParameter`] for `n < 2` or
/// `end ≤ start`, [`Error::TooLarge`] for `n` above [`MAX_GRID_POINTS`].
///
/// ```
/// let t = kendali::response::linspace(0.0, 1.0, 5)?;
/// assert_eq!(t, vec![0.0, 0.25, 0.5, 0.75, 1.0]);
/// # Ok::<(), kendali::Error>(())
/// ```
pub fn linspace(start: f64, end: f64, n: usize) -> Result<Vec<f64>> {
    crate::error::check_finite("linspace ends", &[start, end])?;
    if n < 2 {
        return Err(Error::InvalidParameter {
            name: "n",
            value: n as f64,
            reason: "linspace needs at least 2 points",
        });
    }
    if end <= start {
        return Err(Error::InvalidParameter {
            name: "end",
            value: end,
            reason: "must be greater than start",
        });
    }
    if n > MAX_GRID_POINTS {
        return Err(Error::TooLarge {
            what: "linspace points",
            requested: n,
            limit: MAX_GRID_POINTS,
        });
    }
    let step = (end - start) / (n - 1) as f64;
    let mut t: Vec<f64> = if step.is_finite() {
        (0..n).map(|k| start + step * k as f64).collect()
    } else {
        // end − start overflows (ends near ∓1.8e308): interpolate without the difference
        let last = (n - 1) as f64;
        (0..n)
            .map(|k| {
                let f = k as f64 / last;
                start * (1.0 - f) + end * f
            })
            .collect()
    };
    t[n - 1] = end;
    Ok(t)
}

/// A time grid from 0 that shows the whole step response, after python-control's heuristic
/// (`_ideal_tfinal_and_dt`, itself from the harold library):
///
/// - each stable mode p contributes t_final = ln(1000)/|Re p| (decay to 0.1 %) and
///   Δt = min(t_final/50, 2π/(25·|p|)) (25 points per oscillation period);
/// - undamped oscillatory modes contribute 5 periods; poles at the origin multiply t_final by 5;
/// - unstable modes contribute ln(1000)/Re p (growth by 1000×);
/// - N = t_final/Δt + 1 is clipped to [100, 5000] (continuous) or [20, 5000] samples
///   (discrete, where Δt is the sample time);
/// - a static gain or a model with only integrators gets t_final = 25 s, Δt = 0.5 s.
///
/// Unlike python-control this does not weight modes by their residues (so a mode that barely
/// shows in the output still lengthens the grid): t_final is never shorter than python-control's.
///
/// # Errors
/// Only [`Error::NotConverged`] from the eigenvalue iteration.
///
/// ```
/// use kendali::TransferFunction;
/// let ss = TransferFunction::new(&[1.0], &[1.0, 1.0])?.to_state_space()?;
/// let t = kendali::response::default_time_grid(&ss)?;
/// assert!((t[t.len() - 1] - 1000f64.ln()).abs() < 1e-12);
/// # Ok::<(), kendali::Error>(())
/// ```
pub fn default_time_grid(sys: &StateSpace) -> Result<Vec<f64>> {
    let (tf, dt) = ideal_tfinal_and_dt(sys)?;
    match sys.sample_time() {
        Some(ts) => {
            let n = ((tf / ts).ceil() as usize + 1).clamp(20, 5000);
            Ok((0..n).map(|k| k as f64 * ts).collect())
        }
        None => {
            let n = ((tf / dt).ceil() as usize + 1).clamp(100, 5000);
            linspace(0.0, tf, n)
        }
    }
}

fn ideal_tfinal_and_dt(sys: &StateSpace) -> Result<(f64, f64)> {
    const DEFAULT_TFINAL: f64 = 5.0;
    let log_decay = 1000f64.ln();
    let sqrt_eps = f64::EPSILON.sqrt();
    let poles = sys.poles()?;
    if poles.is_empty() {
        return Ok((DEFAULT_TFINAL * 5.0, 0.5));
    }
    // Map discrete poles to continuous equivalents s = ln(z)/Ts.
    let (poles, ts): (Vec<_>, _) = match sys.sample_time() {
        None => (poles, None),
        Some(ts) => (
            poles
                .iter()
                .filter(|z| z.norm() > sqrt_eps)
                .map(|z| z.ln() / ts)
                .collect(),
            Some(ts),
        ),
    };
    let mut tfinal: f64 = 0.0;
    let mut dt = f64::INFINITY;
    let mut integrator = false;
    for p in &poles {
        let wn = p.norm();
        if wn < sqrt_eps {
            integrator = true;
            continue;
        }
        if p.re.abs() <= sqrt_eps * wn.max(1.0) {
            // undamped oscillation: 5 periods
            tfinal = tfinal.max(5.0 * 2.0 * core::f64::consts::PI / wn);
            dt = dt.min(2.0 * core::f64::consts::PI / 25.0 / wn);
        } else {
            let texp = log_decay / p.re.abs();
            tfinal = tfinal.max(texp);
            dt = dt.min((texp / 50.0).min(2.0 * core::f64::consts::PI / 25.0 / wn));
        }
    }
    if tfinal == 0.0 {
        return Ok((DEFAULT_TFINAL * 5.0, ts.unwrap_or(0.5)));
    }
    if integrator {
        tfinal *= 5.0;
    }
    if ts.is_some() {
        tfinal = tfinal.max(DEFAULT_TFINAL);
    }
    Ok((tfinal, dt))
}
