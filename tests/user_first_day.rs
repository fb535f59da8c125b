//! A first day with the crate, written as a user would (issue 13): one sampled PID loop on a
//! plant given as a `TransferFunction`, as a `StateSpace` (a different realisation) and as a
//! `DelayedTransferFunction`, all through the same `simulate`; and a nonlinear model written
//! with constants on the left that linearises and simulates.

use kendali::control::{Controller, ParallelGains, Pid, PidOptions};
use kendali::integrate::Dopri5Options;
use kendali::linearize::{
    finite_difference_jacobians, jacobians, linearize, FiniteDifferenceOptions, NonlinearModel,
    Scalar,
};
use kendali::nalgebra::DMatrix;
use kendali::simulate::{simulate, Integrator, Signal, SimulationOptions};
use kendali::{DelayedTransferFunction, Discretization, StateSpace, TransferFunction};

/// G(s) = 2/((s + 1)(s + 2)).
fn plant_tf() -> TransferFunction {
    TransferFunction::new(&[2.0], &[1.0, 3.0, 2.0]).unwrap()
}

/// The same plant as two first-order lags in series: x1' = −x1 + 2u, x2' = x1 − 2·x2, y = x2
/// (not the realisation `TransferFunction::to_state_space` makes).
fn plant_ss() -> StateSpace {
    StateSpace::new(
        DMatrix::from_row_slice(2, 2, &[-1.0, 0.0, 1.0, -2.0]),
        DMatrix::from_row_slice(2, 1, &[2.0, 0.0]),
        DMatrix::from_row_slice(1, 2, &[0.0, 1.0]),
        DMatrix::zeros(1, 1),
    )
    .unwrap()
}

fn pid() -> Pid<f64> {
    Pid::new(
        ParallelGains {
            kp: 2.0,
            ki: 1.5,
            kd: 0.2,
        },
        PidOptions::default(),
    )
    .unwrap()
}

fn options() -> SimulationOptions<'static> {
    SimulationOptions {
        sample_time: 0.01,
        duration: 8.0,
        setpoint: vec![Signal::step(0.0, 1.0)],
        ..Default::default()
    }
}

#[test]
fn one_pid_loop_on_a_transfer_function_and_a_state_space_plant() {
    let from_tf = simulate(&plant_tf(), &mut pid(), [0.0; 2], &options()).unwrap();
    let from_ss = simulate(&plant_ss(), &mut pid(), [0.0; 2], &options()).unwrap();
    assert_eq!(from_tf.len(), 801);
    // RK4 applies the same polynomial in h·A to similar matrices: the outputs agree to rounding.
    let worst = from_tf
        .y(0)
        .iter()
        .zip(from_ss.y(0))
        .map(|(a, b)| (a - b).abs())
        .fold(0.0, f64::max);
    assert!(worst < 1e-9, "TF and SS loops differ by {worst}");
    // the loop settles on the set point (integral action)
    assert!((from_tf.y(0).last().unwrap() - 1.0).abs() < 1e-3);
    // a discrete plant is refused with the error that says why
    let discrete = plant_tf().c2d(0.01, Discretization::Zoh).unwrap();
    assert!(matches!(
        simulate(&discrete, &mut pid(), [0.0; 2], &options()),
        Err(kendali::Error::WrongTimeDomain { .. })
    ));
}

/// The sampled loop with the plant discretised exactly (ZOH) and the delay as whole samples,
/// written out by hand: x_(k+1) = Ad·x_k + Bd·u_(k−d), y_k = C·x_k, u_k = PID(r − y_k).
fn reference_loop(d: usize, samples: usize) -> Vec<f64> {
    let ts = 0.01;
    let dss = plant_ss().c2d(ts, Discretization::Zoh).unwrap();
    let (ad, bd, c) = (dss.a().clone(), dss.b().clone(), dss.c().clone());
    let mut x = DMatrix::zeros(2, 1);
    let mut u = vec![0.0; samples + 1];
    let mut pid = pid();
    let mut y = Vec::new();
    for k in 0..=samples {
        let yk = (&c * &x)[(0, 0)];
        y.push(yk);
        u[k] = pid.update(1.0, yk, ts).output;
        let applied = if k >= d { u[k - d] } else { 0.0 };
        x = &ad * &x + &bd * applied;
    }
    y
}

#[test]
fn one_pid_loop_on_a_delayed_plant() {
    // 0.3 s of dead time on a 10 ms sample: 30 whole samples.
    let delayed = DelayedTransferFunction::new(plant_tf(), 0.3).unwrap();
    // four RK4 steps per sample: the integrator's error (≈1e-9 with one) well below the check
    let o = SimulationOptions {
        integrator: Integrator::Rk4 { substeps: 4 },
        ..options()
    };
    let r = simulate(&delayed, &mut pid(), [0.0; 2], &o).unwrap();
    let reference = reference_loop(30, 800);
    let worst = r
        .y(0)
        .iter()
        .zip(&reference)
        .map(|(a, b)| (a - b).abs())
        .fold(0.0, f64::max);
    assert!(worst < 1e-9, "delayed loop vs exact discrete loop: {worst}");
    // no output before the delay has passed, then the loop still settles
    assert!(r.y(0)[..=30].iter().all(|&y| y == 0.0) && r.y(0)[31] > 0.0);
    assert!((r.y(0).last().unwrap() - 1.0).abs() < 1e-2);
    // without the delay the same call is the undelayed loop
    let none = DelayedTransferFunction::new(plant_tf(), 0.0).unwrap();
    let a = simulate(&none, &mut pid(), [0.0; 2], &options()).unwrap();
    let b = simulate(&plant_tf(), &mut pid(), [0.0; 2], &options()).unwrap();
    assert_eq!(a.y(0), b.y(0));
}

/// A controller that ignores the measurement: a unit step on the plant input (open loop).
struct OpenLoopStep;
impl Controller<f64> for OpenLoopStep {
    fn update(&mut self, _r: &[f64], _y: &[f64], _dt: f64, u: &mut [f64]) {
        u[0] = 1.0;
    }
    fn reset(&mut self) {}
}

#[test]
fn a_fractional_delay_is_applied_exactly() {
    // 0.125 s on a 10 ms sample: 12.5 samples; the input switches in the middle of intervals.
    let delayed = DelayedTransferFunction::new(plant_tf(), 0.125).unwrap();
    let o = SimulationOptions {
        sample_time: 0.01,
        duration: 3.0,
        ..Default::default()
    };
    let open = simulate(&delayed, &mut OpenLoopStep, [0.0; 2], &o).unwrap();
    // the exact ZOH response of G·e^(−0.125 s) to the recorded actuator sequence
    let exact = delayed
        .forced_response(open.t(), open.u(0))
        .unwrap()
        .output(0);
    let worst = open
        .y(0)
        .iter()
        .zip(&exact)
        .map(|(a, b)| (a - b).abs())
        .fold(0.0, f64::max);
    assert!(worst < 1e-9, "fractional delay vs exact: {worst}");
    // the adaptive integrator is restarted at the switch inside each interval as well
    let dopri = SimulationOptions {
        integrator: Integrator::Dopri5(Dopri5Options {
            rtol: 1e-10.into(),
            atol: 1e-12.into(),
            ..Default::default()
        }),
        sample_time: o.sample_time,
        duration: o.duration,
        ..Default::default()
    };
    let adaptive = simulate(&delayed, &mut OpenLoopStep, [0.0; 2], &dopri).unwrap();
    let worst = adaptive
        .y(0)
        .iter()
        .zip(&exact)
        .map(|(a, b)| (a - b).abs())
        .fold(0.0, f64::max);
    assert!(worst < 1e-8, "fractional delay (Dopri5) vs exact: {worst}");
    // and the undelayed open loop shifted by the delay, on the whole samples of 0.13 s
    let shifted = DelayedTransferFunction::new(plant_tf(), 0.13).unwrap();
    let a = simulate(&shifted, &mut OpenLoopStep, [0.0; 2], &o).unwrap();
    let b = simulate(&plant_tf(), &mut OpenLoopStep, [0.0; 2], &o).unwrap();
    for k in 13..a.len() {
        assert!((a.y(0)[k] - b.y(0)[k - 13]).abs() < 1e-12, "k = {k}");
    }
}

/// A rotary (Furuta) pendulum, written the way a controls engineer writes the equations:
/// constants on the left. States [θ, α, θ', α'] (arm angle, pendulum angle from upright,
/// rad, rad/s), input motor voltage V, outputs [θ, α]. Lagrange's equations of the arm and
/// pendulum with the motor torque τ = kt·(V − km·θ')/Rm (the usual Quanser-style model):
///
/// ```text
/// (Jr + mp·Lr² + ¼·mp·Lp²·sin²α)·θ'' − ½·mp·Lp·Lr·cos α·α''
///     = τ − Dr·θ' − ½·mp·Lp²·sin α·cos α·θ'·α' − ½·mp·Lp·Lr·sin α·α'²
/// −½·mp·Lp·Lr·cos α·θ'' + (Jp + ¼·mp·Lp²)·α''
///     = ½·mp·Lp·g·sin α − Dp·α' + ¼·mp·Lp²·sin α·cos α·θ'²
/// ```
struct RotaryPendulum {
    mp: f64,
    lp: f64,
    lr: f64,
    jr: f64,
    jp: f64,
    dr: f64,
    dp: f64,
    kt: f64,
    km: f64,
    rm: f64,
    g: f64,
}

impl RotaryPendulum {
    fn qube() -> Self {
        Self {
            mp: 0.024,
            lp: 0.129,
            lr: 0.085,
            jr: 5.7e-5,
            jp: 3.3e-5,
            dr: 5e-4,
            dp: 5e-5,
            kt: 0.042,
            km: 0.042,
            rm: 8.4,
            g: 9.81,
        }
    }
}

impl NonlinearModel for RotaryPendulum {
    fn states(&self) -> usize {
        4
    }
    fn inputs(&self) -> usize {
        1
    }
    fn outputs(&self) -> usize {
        2
    }
    fn dynamics<T: Scalar>(&self, x: &[T], u: &[T], dx: &mut [T]) {
        let (theta_dot, alpha, alpha_dot) = (x[2], x[1], x[3]);
        let (s, c) = alpha.sin_cos();
        let coupling = 0.5 * self.mp * self.lp * self.lr; // ½·mp·Lp·Lr, an f64
        let quarter = 0.25 * self.mp * self.lp * self.lp;
        let torque = self.kt / self.rm * (u[0] - self.km * theta_dot);
        // mass matrix [[m11, m12], [m12, m22]] and right-hand side
        let m11 = self.jr + self.mp * self.lr * self.lr + quarter * s * s;
        let m12 = -coupling * c;
        let m22 = T::from(self.jp + quarter);
        let r1 = torque
            - self.dr * theta_dot
            - 2.0 * quarter * s * c * theta_dot * alpha_dot
            - coupling * s * alpha_dot * alpha_dot;
        let r2 = 0.5 * self.mp * self.lp * self.g * s - self.dp * alpha_dot
            + quarter * s * c * theta_dot * theta_dot;
        let det = m11 * m22 - m12 * m12;
        dx[0] = theta_dot;
        dx[1] = alpha_dot;
        dx[2] = (m22 * r1 - m12 * r2) / det;
        dx[3] = (m11 * r2 - m12 * r1) / det;
    }
    fn output<T: Scalar>(&self, x: &[T], _u: &[T], y: &mut [T]) {
        y[0] = x[0];
        y[1] = x[1];
    }
}

#[test]
fn a_nonlinear_model_with_constants_on_the_left_linearises_and_simulates() {
    let p = RotaryPendulum::qube();
    // exact (dual-number) Jacobians agree with central differences away from the equilibrium
    let (x, u) = ([0.2, 0.3, -0.5, 0.7], [1.5]);
    let exact = jacobians(&p, &x, &u).unwrap();
    let fd = finite_difference_jacobians(&p, &x, &u, &FiniteDifferenceOptions::default()).unwrap();
    assert!(exact.max_abs_difference(&fd) < 1e-6);
    // upright: one unstable pole, at the closed form of the 2×2 small-angle model
    let lin = linearize(&p, &[0.0; 4], &[0.0]).unwrap();
    let poles = lin.poles().unwrap();
    let unstable: Vec<f64> = poles.iter().filter(|z| z.re > 1e-9).map(|z| z.re).collect();
    assert_eq!(unstable.len(), 1, "poles {poles:?}");
    assert!(unstable[0] > 5.0 && unstable[0] < 30.0, "{}", unstable[0]);
    // from a small tilt, the nonlinear model and its linearisation (a StateSpace plant)
    // leave upright together through the same simulate
    let o = SimulationOptions {
        sample_time: 1e-3,
        duration: 0.3,
        ..Default::default()
    };
    struct Off;
    impl Controller<f64> for Off {
        fn update(&mut self, _r: &[f64], _y: &[f64], _dt: f64, u: &mut [f64]) {
            u[0] = 0.0;
        }
        fn reset(&mut self) {}
        fn input_count(&self) -> usize {
            2
        }
    }
    let x0 = [0.0, 1e-4, 0.0, 0.0];
    let nonlinear = simulate(&p, &mut Off, x0, &o).unwrap();
    let linear = simulate(&lin, &mut Off, x0, &o).unwrap();
    let (a_nl, a_lin) = (
        *nonlinear.y(1).last().unwrap(),
        *linear.y(1).last().unwrap(),
    );
    assert!(a_nl > 1e-3, "the pendulum falls: α = {a_nl}");
    assert!(
        (a_nl - a_lin).abs() < 1e-3 * a_lin.abs(),
        "{a_nl} vs {a_lin}"
    );
}
