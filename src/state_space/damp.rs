//! Natural frequency, damping ratio and time constant of every pole (MATLAB's `damp`).

use core::fmt;

use num_complex::Complex64;

use super::StateSpace;
use crate::{Result, TransferFunction};

/// One pole with its natural frequency, damping ratio and time constant.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct PoleDamping {
    /// The pole (s-plane, or z-plane for a discrete model).
    pub pole: Complex64,
    /// Natural frequency ωₙ = |s| in rad/s, with `s = ln(z)/Ts` for a discrete pole z
    /// (∞ for z = 0).
    pub natural_frequency: f64,
    /// Damping ratio ζ = −cos(arg s) = −Re(s)/|s| (MATLAB's convention: −1 for a pole at
    /// s = 0, negative for unstable poles, 1 for z = 0).
    pub damping_ratio: f64,
    /// Time constant τ = 1/(ζ·ωₙ) = −1/Re(s) in seconds: negative for an unstable pole, ∞ for
    /// a pole on the stability boundary, 0 for z = 0.
    pub time_constant: f64,
}

/// The poles of a model with their damping, sorted by natural frequency (as MATLAB prints
/// them); `Display` prints MATLAB's table.
#[derive(Clone, Debug, PartialEq)]
pub struct Damping {
    /// One entry per pole.
    pub poles: Vec<PoleDamping>,
    /// The model's sample time (`None` for continuous time).
    pub sample_time: Option<f64>,
}

impl Damping {
    /// Damping of the given poles (s-plane, or z-plane with a sample time).
    pub(crate) fn from_poles(poles: &[Complex64], ts: Option<f64>) -> Self {
        let mut out: Vec<PoleDamping> = poles
            .iter()
            .map(|&p| {
                let s = match ts {
                    None => Some(p),
                    Some(ts) if p.norm() > 0.0 => Some(p.ln() / ts),
                    Some(_) => None, // z = 0: infinitely fast
                };
                match s {
                    None => PoleDamping {
                        pole: p,
                        natural_frequency: f64::INFINITY,
                        damping_ratio: 1.0,
                        time_constant: 0.0,
                    },
                    Some(s) => {
                        let wn = s.norm();
                        let zeta = if wn > 0.0 { -s.re / wn } else { -1.0 };
                        let tau = if s.re != 0.0 {
                            -1.0 / s.re
                        } else {
                            f64::INFINITY
                        };
                        PoleDamping {
                            pole: p,
                            natural_frequency: wn,
                            damping_ratio: zeta,
                            time_constant: tau,
                        }
                    }
                }
            })
            .collect();
        out.sort_by(|a, b| {
            a.natural_frequency
                .total_cmp(&b.natural_frequency)
                .then(a.pole.im.total_cmp(&b.pole.im))
        });
        Damping {
            poles: out,
            sample_time: ts,
        }
    }
}

impl fmt::Display for Damping {
    /// MATLAB's `damp` table: pole, damping, frequency (rad/s), time constant (s), with the
    /// pole's magnitude column for a discrete model.
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        let discrete = self.sample_time.is_some();
        let pole_text = |p: Complex64| {
            if p.im == 0.0 {
                format!("{:.3e}", p.re)
            } else {
                let sign = if p.im < 0.0 { '-' } else { '+' };
                format!("{:.3e} {sign} {:.3e}j", p.re, p.im.abs())
            }
        };
        let w = self
            .poles
            .iter()
            .map(|p| pole_text(p.pole).len())
            .max()
            .unwrap_or(4)
            .max(4);
        if discrete {
            writeln!(
                f,
                "{:>w$}  {:>10}  {:>10}  {:>16}  {:>17}",
                "Pole", "Magnitude", "Damping", "Frequency(rad/s)", "Time Constant(s)"
            )?;
        } else {
            writeln!(
                f,
                "{:>w$}  {:>10}  {:>16}  {:>17}",
                "Pole", "Damping", "Frequency(rad/s)", "Time Constant(s)"
            )?;
        }
        for p in &self.poles {
            let pole = pole_text(p.pole);
            if discrete {
                writeln!(
                    f,
                    "{pole:>w$}  {:>10.3e}  {:>10.3e}  {:>16.3e}  {:>17.3e}",
                    p.pole.norm(),
                    p.damping_ratio,
                    p.natural_frequency,
                    p.time_constant
                )?;
            } else {
                writeln!(
                    f,
                    "{pole:>w$}  {:>10.3e}  {:>16.3e}  {:>17.3e}",
                    p.damping_ratio, p.natural_frequency, p.time_constant
                )?;
            }
        }
        if let Some(ts) = self.sample_time {
            writeln!(f, "(sample time {ts} s)")?;
        }
        Ok(())
    }
}

/// # Damping
impl StateSpace {
    /// Natural frequency, damping ratio and time constant of every pole (MATLAB's `damp`,
    /// python-control's `damp`): continuous poles directly, discrete poles z through
    /// `s = ln(z)/Ts`.
    ///
    /// # Errors
    /// As [`StateSpace::poles`].
    ///
    /// # Examples
    /// ```
    /// use kendali::StateSpace;
    /// use nalgebra::dmatrix;
    /// // s² + 2ζωs + ω² with ω = 2, ζ = 0.25
    /// let ss = StateSpace::new(dmatrix![0.0, 1.0; -4.0, -1.0], dmatrix![0.0; 1.0],
    ///                          dmatrix![1.0, 0.0], dmatrix![0.0])?;
    /// let d = ss.damp()?;
    /// assert!((d.poles[0].natural_frequency - 2.0).abs() < 1e-14);
    /// assert!((d.poles[0].damping_ratio - 0.25).abs() < 1e-14);
    /// assert!((d.poles[0].time_constant - 2.0).abs() < 1e-13);
    /// println!("{d}");
    /// # Ok::<(), kendali::Error>(())
    /// ```
    pub fn damp(&self) -> Result<Damping> {
        Ok(Damping::from_poles(&self.poles()?, self.sample_time()))
    }
}

impl TransferFunction {
    /// [`StateSpace::damp`] for the poles of a transfer function.
    ///
    /// # Errors
    /// As [`TransferFunction::poles`].
    ///
    /// # Examples
    /// ```
    /// use kendali::TransferFunction;
    /// // discrete pole z = 0.5 at Ts = 0.1 s: s = ln 0.5 / 0.1, ωₙ = 6.93 rad/s, ζ = 1
    /// let g = TransferFunction::new_discrete(&[1.0], &[1.0, -0.5], 0.1)?;
    /// let d = g.damp()?;
    /// assert!((d.poles[0].natural_frequency - 2f64.ln() / 0.1).abs() < 1e-12);
    /// assert!((d.poles[0].damping_ratio - 1.0).abs() < 1e-15);
    /// # Ok::<(), kendali::Error>(())
    /// ```
    pub fn damp(&self) -> Result<Damping> {
        Ok(Damping::from_poles(&self.poles()?, self.sample_time()))
    }
}
