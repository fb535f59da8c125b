//! The Nyquist stability criterion, Z = N + P, by tracking arg(1 + L) along the Nyquist contour.
//!
//! # Method
//! Continuous time: the contour runs up the imaginary axis from −jR to +jR, passing to the
//! right of open-loop poles on the axis on small semicircles, and returns clockwise along the
//! half-circle |s| = R (R ten times a Cauchy bound on every root of D and of D + N). Discrete
//! time: the unit circle, counter-clockwise, passing outside poles on it. Along the path the
//! phase of F = 1 + L is accumulated with adaptive bisection (no step may turn F by more than
//! 0.3 rad or change |F| by more than a factor 2). The winding gives N, the clockwise
//! encirclements of −1 by L; with P open-loop poles in the RHP (outside the unit circle), the
//! closed loop has Z = N + P unstable poles (Nyquist 1932; Åström & Murray, *Feedback Systems*,
//! 2nd ed., §10.2).
//!
//! # Example
//! L = k/((s − 1)(s + 2)) has one open-loop pole in the RHP (P = 1); the closed loop
//! s² + s + k − 2 is stable iff k > 2. For k = 1 the plot misses −1 (N = 0, Z = 1); for k = 3
//! it circles −1 once counter-clockwise (N = −1, Z = 0).
//! ```rust
//! use kendali::{TransferFunction, frequency::nyquist_stability};
//! for (k, n, z) in [(1.0, 0, 1), (3.0, -1, 0)] {
//!     let l = TransferFunction::new(&[k], &[1.0, 1.0, -2.0])?;
//!     let ny = nyquist_stability(&l)?;
//!     assert_eq!(ny.open_loop_unstable_poles, 1);
//!     assert_eq!((ny.encirclements, ny.closed_loop_unstable_poles), (n, z));
//!     assert_eq!(ny.is_stable(), l.feedback_unity()?.is_stable()?);
//! }
//! # Ok::<(), kendali::Error>(())
//! ```

use core::f64::consts::PI;

use num_complex::Complex64;

use crate::polynomial::robust_roots;
use crate::{Error, Polynomial, Result, TransferFunction};

/// The outcome of the Nyquist criterion for unity negative feedback around L.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub struct NyquistStability {
    /// N: clockwise encirclements of −1 by L along the contour (negative = counter-clockwise).
    pub encirclements: i64,
    /// P: open-loop poles in the open RHP (outside the unit circle in discrete time).
    pub open_loop_unstable_poles: usize,
    /// Z = N + P: closed-loop poles in the RHP (outside the unit circle).
    pub closed_loop_unstable_poles: i64,
    /// True when the contour passes (to working precision) through −1: closed-loop poles on the
    /// stability boundary; the counts are then not meaningful.
    pub marginal: bool,
}

impl NyquistStability {
    /// True when Z = 0 and the plot does not pass through −1.
    ///
    /// ```
    /// use kendali::{TransferFunction, frequency::nyquist_stability};
    /// let l = TransferFunction::new(&[10.0], &[1.0, 3.0, 3.0, 1.0])?; // 10/(s + 1)³: Ku = 8
    /// let n = nyquist_stability(&l)?;
    /// assert_eq!((n.encirclements, n.open_loop_unstable_poles), (2, 0));
    /// assert!(!n.is_stable());
    /// # Ok::<(), kendali::Error>(())
    /// ```
    #[must_use]
    pub fn is_stable(&self) -> bool {
        !self.marginal && self.closed_loop_unstable_poles == 0
    }
}

fn cauchy_bound(p: &Polynomial) -> f64 {
    let c = p.coeffs();
    1.0 + c[1..].iter().map(|a| (a / c[0]).abs()).fold(0.0, f64::max)
}

/// Most evaluations of 1 + L along the Nyquist contour (the initial pieces plus adaptive
/// bisection); beyond it [`nyquist_stability`] returns [`Error::NotConverged`] instead of
/// refining without end.
pub const MAX_NYQUIST_EVALUATIONS: usize = 2_000_000;

struct Tracker<'a> {
    f: &'a dyn Fn(Complex64) -> Complex64,
    total: f64,
    min_abs: f64,
    scale: f64,
    evaluations: usize,
    /// Set when 1 + L was not finite (or its phase step undefined) on the contour.
    non_finite: bool,
}

impl Tracker<'_> {
    /// Adds the change of arg F along path(t), t ∈ [t0, t1], starting from value f0.
    fn segment(&mut self, path: &dyn Fn(f64) -> Complex64, t0: f64, t1: f64, pieces: usize) {
        let mut prev_t = t0;
        let mut prev_f = self.eval(path(t0));
        for i in 1..=pieces {
            let t = t0 + (t1 - t0) * i as f64 / pieces as f64;
            let ft = self.eval(path(t));
            self.refine(path, prev_t, prev_f, t, ft, 0);
            prev_t = t;
            prev_f = ft;
        }
    }

    fn refine(
        &mut self,
        path: &dyn Fn(f64) -> Complex64,
        ta: f64,
        fa: Complex64,
        tb: f64,
        fb: Complex64,
        depth: u32,
    ) {
        let d = (fb / fa).arg();
        let ratio = fb.norm() / fa.norm();
        if !(d.is_finite() && ratio.is_finite()) {
            // a NaN ratio never satisfies the acceptance test: stop instead of splitting
            self.non_finite = true;
            return;
        }
        if self.evaluations >= MAX_NYQUIST_EVALUATIONS {
            return;
        }
        if depth < 60 && (d.abs() > 0.3 || !(0.5..=2.0).contains(&ratio)) {
            let tm = 0.5 * (ta + tb);
            let fm = self.eval(path(tm));
            self.refine(path, ta, fa, tm, fm, depth + 1);
            self.refine(path, tm, fm, tb, fb, depth + 1);
            return;
        }
        self.min_abs = self.min_abs.min(fb.norm() / self.scale);
        self.total += d;
    }

    fn eval(&mut self, s: Complex64) -> Complex64 {
        self.evaluations += 1;
        (self.f)(s)
    }
}

/// The Nyquist criterion for unity negative feedback around the loop transfer function `l`.
/// See the [module documentation](self).
///
/// # Errors
/// [`Error::Improper`] for an improper `l`; [`Error::NotConverged`] from the root finder or
/// when the contour needs more than [`MAX_NYQUIST_EVALUATIONS`] evaluations;
/// [`Error::Overflow`] when 1 + L is not finite on the contour (coefficients so large that
/// L overflows on the large semicircle).
///
/// # Examples
/// ```
/// use kendali::{TransferFunction, frequency::nyquist_stability};
/// // L = 2/(s − 1): P = 1; the plot circles −1 once counter-clockwise, N = −1, Z = 0.
/// let n = nyquist_stability(&TransferFunction::new(&[2.0], &[1.0, -1.0])?)?;
/// assert_eq!((n.encirclements, n.open_loop_unstable_poles, n.closed_loop_unstable_poles), (-1, 1, 0));
/// assert!(n.is_stable());
/// # Ok::<(), kendali::Error>(())
/// ```
pub fn nyquist_stability<L: super::SisoLoop + ?Sized>(l: &L) -> Result<NyquistStability> {
    match l.as_loop() {
        super::LoopRef::Rational(tf) => nyquist_with_delay(tf, 0.0, 0.0),
        super::LoopRef::Delayed(d) if d.delay() == 0.0 => {
            nyquist_with_delay(d.rational(), 0.0, 0.0)
        }
        super::LoopRef::Delayed(d) => super::delayed::nyquist_stability(d),
    }
}

/// The criterion for L = l·e^(−s·delay); the contour's radius is at least `min_radius`.
pub(super) fn nyquist_with_delay(
    l: &TransferFunction,
    delay: f64,
    min_radius: f64,
) -> Result<NyquistStability> {
    if !l.is_proper() {
        return Err(Error::Improper {
            operation: "nyquist_stability",
            num_degree: l.num().degree(),
            den_degree: l.den().degree(),
        });
    }
    let (n, d) = (l.num().clone(), l.den().clone());
    let f = move |s: Complex64| {
        let dv = d.eval_complex(s);
        if delay == 0.0 {
            (n.eval_complex(s) + dv) / dv
        } else {
            n.eval_complex(s) / dv * (-s * delay).exp() + 1.0
        }
    };
    let poles = robust_roots(l.den())?;
    let discrete = l.is_discrete();
    let on_boundary = |p: &Complex64| {
        if discrete {
            (p.norm() - 1.0).abs() <= 1e-9
        } else {
            p.re.abs() <= 1e-9 * p.norm().max(1.0)
        }
    };
    let unstable = poles
        .iter()
        .filter(|p| !on_boundary(p) && if discrete { p.norm() > 1.0 } else { p.re > 0.0 })
        .count();
    let mut tracker = Tracker {
        f: &f,
        total: 0.0,
        min_abs: f64::INFINITY,
        scale: 1.0,
        evaluations: 0,
        non_finite: false,
    };
    // F's typical size, so that "passes through zero" is relative.
    tracker.scale = 1.0;
    if discrete {
        let mut angles: Vec<f64> = poles
            .iter()
            .filter(|p| on_boundary(p))
            .map(|p| p.arg())
            .collect();
        angles.sort_by(f64::total_cmp);
        angles.dedup_by(|a, b| (*a - *b).abs() < 1e-9);
        let r = 1e-6;
        // Break points: −π … π with gaps around boundary poles.
        let mut start = -PI;
        let mut arcs: Vec<(f64, f64)> = Vec::new();
        for &a in &angles {
            if a - r > start {
                arcs.push((start, a - r));
            }
            let center = Complex64::from_polar(1.0, a);
            let bump = move |t: f64| center + Complex64::from_polar(r, a + t);
            tracker.segment(&bump, -PI / 2.0, PI / 2.0, 16);
            start = a + r;
        }
        if start < PI {
            arcs.push((start, PI));
        }
        for (a, b) in arcs {
            tracker.segment(&|t: f64| Complex64::from_polar(1.0, t), a, b, 2000);
        }
    } else {
        let mut axis: Vec<f64> = poles
            .iter()
            .filter(|p| on_boundary(p))
            .map(|p| p.im)
            .collect();
        axis.sort_by(f64::total_cmp);
        axis.dedup_by(|a, b| (*a - *b).abs() < 1e-9 * a.abs().max(1.0));
        let big = 10.0
            * cauchy_bound(l.den())
                .max(cauchy_bound(&l.num().try_add(l.den())?))
                .max(axis.iter().fold(1.0, |m, w| m.max(w.abs())))
                .max(min_radius);
        // sinh map spreads points logarithmically at large |ω|.
        let u_of = |w: f64| w.asinh();
        let mut start = -big;
        for &w0 in &axis {
            let r = 1e-6 * w0.abs().max(1.0);
            if w0 - r > start {
                let (a, b) = (u_of(start), u_of(w0 - r));
                tracker.segment(&|u: f64| Complex64::new(0.0, u.sinh()), a, b, 2000);
            }
            let bump = move |t: f64| Complex64::new(0.0, w0) + Complex64::from_polar(r, t);
            tracker.segment(&bump, -PI / 2.0, PI / 2.0, 16);
            start = w0 + r;
        }
        if start < big {
            tracker.segment(
                &|u: f64| Complex64::new(0.0, u.sinh()),
                u_of(start),
                u_of(big),
                2000,
            );
        }
        tracker.segment(
            &|t: f64| Complex64::from_polar(big, t),
            PI / 2.0,
            -PI / 2.0,
            256,
        );
    }
    if tracker.non_finite {
        return Err(Error::Overflow {
            what: "1 + L(s) on the Nyquist contour",
        });
    }
    if tracker.evaluations >= MAX_NYQUIST_EVALUATIONS {
        return Err(Error::NotConverged {
            what: "Nyquist contour refinement (evaluation budget MAX_NYQUIST_EVALUATIONS)",
            iterations: tracker.evaluations,
        });
    }
    let winding = tracker.total / (2.0 * PI);
    let enc = -winding.round() as i64;
    let marginal = tracker.min_abs < 1e-7 || (winding - winding.round()).abs() > 0.05;
    Ok(NyquistStability {
        encirclements: enc,
        open_loop_unstable_poles: unstable,
        closed_loop_unstable_poles: enc + unstable as i64,
        marginal,
    })
}
