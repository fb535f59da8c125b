//! Issue 12's adversarial corpus, time-domain half: simulate, response, delay, integrate,
//! control, tuning, linearize, metrics and plants.
//!
//! Each case is (name, closure, expected class). The closure returns the numbers a call
//! produced (which must all be finite) or the error it gave; the class is `Finite`, `Within`
//! a range (controllers: every output inside the limits), or `Err` naming the error variant.
//! All cases run, each under `catch_unwind` (a panic is a mismatch with its message) and a
//! watchdog (a case running over `corpus::WATCHDOG` aborts the process naming it, so a hang is a named
//! failure, not a CI timeout); the test fails listing every mismatch.

mod corpus;

use kendali::control::{
    AntiWindup, Controller, DerivativeFilter, DiscreteStateSpace, KalmanFilter, NoiseCovariances,
    Observer, ParallelGains, Pid, PidDiscretization as Discretization, PidOptions, SlidingMode,
    SlidingModeOptions, SlidingPid, SlidingPidOptions, StandardGains, StateFeedback,
    StateFeedbackOptions, SwitchingFunction,
};
use kendali::delay::{pade, DelayedTransferFunction};
use kendali::integrate::{
    ClosureSystem, Dopri5, Dopri5Options, Euler, FixedStep, Heun, Rk4, Rodas4, Rodas4Options,
};
use kendali::linearize::{
    linearize, trim, LtiModel, NonlinearModel, Scalar, TrimOptions, TrimSpec,
};
use kendali::plants::{Avr, DcMotor, DualRotorBeam, Quadrotor};
use kendali::simulate::{
    simulate, simulate_continuous, Actuator, Integrator, MeasurementNoise, Signal,
    SimulationOptions,
};
use kendali::tuning::{
    amigo, cohen_coon, evaluate_design, optimal_pid, relay_experiment, simc_pi,
    ultimate_from_model, ziegler_nichols_open_loop, ControllerType, DesignSweep, FopdtParameters,
    OptimalOptions, PidDesign, RelayOptions, StepTest, SweepOptions,
};
use kendali::{Error, IntegralCriteria, StateSpace, StepInfo, StepInfoOptions, TransferFunction};
use nalgebra::{dmatrix, DMatrix};

type Outcome = Result<Vec<f64>, Error>;

#[derive(Debug, Clone, Copy, PartialEq)]
enum Class {
    /// `Ok`, every number finite.
    Finite,
    /// `Ok`, every number finite and in `[lo, hi]`.
    Within(f64, f64),
    /// `Err` of this variant.
    Err(&'static str),
}
use Class::{Finite, Within};

struct Case {
    name: String,
    run: Box<dyn Fn() -> Outcome>,
    class: Class,
}

struct Corpus(Vec<Case>);

impl Corpus {
    fn add(&mut self, name: impl Into<String>, class: Class, run: impl Fn() -> Outcome + 'static) {
        self.0.push(Case {
            name: name.into(),
            run: Box::new(run),
            class,
        });
    }
}

/// The variant name of an error (the Debug text up to its fields).
fn variant(e: &Error) -> String {
    let d = format!("{e:?}");
    d.split([' ', '{', '(']).next().unwrap_or("").to_string()
}

fn judge(class: Class, out: &Outcome) -> Option<String> {
    match (class, out) {
        (Finite, Ok(v)) if v.iter().all(|x| x.is_finite()) => None,
        (Within(lo, hi), Ok(v)) if v.iter().all(|x| x.is_finite() && *x >= lo && *x <= hi) => None,
        (Class::Err(k), Err(e)) if variant(e) == k => None,
        (_, Ok(v)) => {
            let bad: Vec<&f64> = v
                .iter()
                .filter(|x| {
                    !x.is_finite() || matches!(class, Within(lo, hi) if **x < lo || **x > hi)
                })
                .take(3)
                .collect();
            Some(format!("Ok({} values, bad: {bad:?})", v.len()))
        }
        (_, Err(e)) => Some(format!("Err({}: {e})", variant(e))),
    }
}

#[test]
fn adversarial_corpus_time_half() {
    let mut c = Corpus(Vec::new());
    simulate_cases(&mut c);
    response_cases(&mut c);
    delay_cases(&mut c);
    integrate_cases(&mut c);
    control_cases(&mut c);
    tuning_cases(&mut c);
    linearize_cases(&mut c);
    metrics_cases(&mut c);
    plants_cases(&mut c);
    more_cases(&mut c);
    let cases = c.0;
    assert!(cases.len() >= 160, "only {} cases", cases.len());

    corpus::run(
        "time half",
        &cases,
        |case| case.name.clone(),
        |case| {
            judge(case.class, &(case.run)()).map(|p| format!("expected {:?}, got {p}", case.class))
        },
    );
}

// ---------------------------------------------------------------------------------------
// helpers

const SPECIALS: [(&str, f64); 9] = [
    ("nan", f64::NAN),
    ("+inf", f64::INFINITY),
    ("-inf", f64::NEG_INFINITY),
    ("1e300", 1e300),
    ("-1e300", -1e300),
    ("1e-300", 1e-300),
    ("subnormal", 5e-324),
    ("-0", -0.0),
    ("0", 0.0),
];

fn p_ctl() -> Pid<f64> {
    Pid::new(
        ParallelGains {
            kp: 1.0,
            ki: 0.0,
            kd: 0.0,
        },
        PidOptions::default(),
    )
    .unwrap()
}

fn run_sim(o: SimulationOptions<'static>) -> Outcome {
    let r = simulate(&DcMotor::published(), &mut p_ctl(), [0.0, 0.0], &o)?;
    Ok(r.y(0).to_vec())
}

fn grid(n: usize, dt: f64) -> Vec<f64> {
    (0..n).map(|k| k as f64 * dt).collect()
}

fn lag() -> TransferFunction {
    TransferFunction::new(&[1.0], &[1.0, 1.0]).unwrap()
}

fn unstable() -> TransferFunction {
    TransferFunction::new(&[1.0], &[1.0, -10.0]).unwrap()
}

fn fopdt(gain: f64, dead_time: f64, time_constant: f64) -> FopdtParameters {
    FopdtParameters {
        gain,
        dead_time,
        time_constant,
    }
}

/// Runs a controller over a measurement sequence and returns its outputs.
fn drive(mut f: impl FnMut(f64, f64, f64) -> f64, r: &[f64], y: &[f64], dt: &[f64]) -> Vec<f64> {
    (0..r.len().max(y.len()).max(dt.len()))
        .map(|k| f(r[k % r.len()], y[k % y.len()], dt[k % dt.len()]))
        .collect()
}

const NASTY: [f64; 12] = [
    0.0,
    f64::NAN,
    1e300,
    -1e300,
    f64::INFINITY,
    1.0,
    f64::NEG_INFINITY,
    5e-324,
    -1.0,
    1e-300,
    f64::NAN,
    2.0,
];

// ---------------------------------------------------------------------------------------
// simulate

fn simulate_cases(c: &mut Corpus) {
    c.add(
        "simulate max_samples raised, 1e19 samples",
        Class::Err("TooLarge"),
        || {
            // the limit raised by the user: the allocation (8e19 bytes) is refused, not aborted
            run_sim(SimulationOptions {
                sample_time: 1.0,
                duration: 1e19,
                max_samples: usize::MAX,
                ..Default::default()
            })
        },
    );
    c.add(
        "simulate dopri5 max_steps usize::MAX, h_max 1e-300",
        Class::Err("MaxStepsReached"),
        || {
            run_sim(SimulationOptions {
                duration: 0.01,
                integrator: Integrator::Dopri5(Dopri5Options {
                    h_max: 1e-300,
                    max_steps: usize::MAX,
                    ..Dopri5Options::default()
                }),
                ..Default::default()
            })
        },
    );
    for (name, v) in SPECIALS {
        let class = match name {
            "1e-300" | "subnormal" => Class::Err("TooLarge"),
            _ => Class::Err("InvalidParameter"),
        };
        c.add(format!("simulate sample_time {name}"), class, move || {
            run_sim(SimulationOptions {
                sample_time: v,
                duration: 1.0,
                ..Default::default()
            })
        });
        let class = match name {
            "1e300" => Class::Err("TooLarge"),
            _ => Class::Err("InvalidParameter"),
        };
        c.add(format!("simulate duration {name}"), class, move || {
            run_sim(SimulationOptions {
                duration: v,
                ..Default::default()
            })
        });
    }
    c.add(
        "simulate Ts 1e-10 over 1e300 s",
        Class::Err("TooLarge"),
        || {
            run_sim(SimulationOptions {
                sample_time: 1e-10,
                duration: 1e300,
                ..Default::default()
            })
        },
    );
    c.add(
        "simulate Ts 1e-12 over 10 s",
        Class::Err("TooLarge"),
        || {
            run_sim(SimulationOptions {
                sample_time: 1e-12,
                duration: 10.0,
                ..Default::default()
            })
        },
    );
    c.add("simulate max_samples 0", Class::Err("TooLarge"), || {
        run_sim(SimulationOptions {
            max_samples: 0,
            ..Default::default()
        })
    });
    c.add("simulate max_samples usize::MAX", Finite, || {
        run_sim(SimulationOptions {
            duration: 0.1,
            max_samples: usize::MAX,
            setpoint: vec![Signal::step(0.0, 1.0)],
            ..Default::default()
        })
    });
    for (name, a) in [
        (
            "min nan",
            Actuator {
                min: f64::NAN,
                ..Default::default()
            },
        ),
        (
            "max < min",
            Actuator {
                min: 1.0,
                max: 0.0,
                ..Default::default()
            },
        ),
        (
            "min +inf",
            Actuator {
                min: f64::INFINITY,
                max: f64::INFINITY,
                ..Default::default()
            },
        ),
        (
            "max -inf",
            Actuator {
                min: f64::NEG_INFINITY,
                max: f64::NEG_INFINITY,
                ..Default::default()
            },
        ),
        (
            "rate 0",
            Actuator {
                rate: 0.0,
                ..Default::default()
            },
        ),
        (
            "rate nan",
            Actuator {
                rate: f64::NAN,
                ..Default::default()
            },
        ),
        (
            "rate -1",
            Actuator {
                rate: -1.0,
                ..Default::default()
            },
        ),
    ] {
        c.add(
            format!("simulate actuator {name}"),
            Class::Err("InvalidParameter"),
            move || {
                run_sim(SimulationOptions {
                    actuator: a,
                    duration: 0.01,
                    ..Default::default()
                })
            },
        );
    }
    c.add("simulate actuator limits hold", Within(-1e9, 1e9), || {
        let o = SimulationOptions {
            duration: 1.0,
            setpoint: vec![Signal::step(0.0, 1e6)],
            actuator: Actuator {
                min: -2.0,
                max: 2.0,
                rate: 100.0,
            },
            ..Default::default()
        };
        let r = simulate(&DcMotor::published(), &mut p_ctl(), [0.0, 0.0], &o)?;
        assert!(r.u(0).iter().all(|u| u.abs() <= 2.0));
        Ok(r.u(0).to_vec())
    });
    c.add(
        "simulate substeps 0",
        Class::Err("InvalidParameter"),
        || {
            run_sim(SimulationOptions {
                integrator: Integrator::Rk4 { substeps: 0 },
                ..Default::default()
            })
        },
    );
    c.add(
        "simulate substeps usize::MAX",
        Class::Err("TooLarge"),
        || {
            run_sim(SimulationOptions {
                integrator: Integrator::Rk4 {
                    substeps: usize::MAX,
                },
                ..Default::default()
            })
        },
    );
    c.add(
        "simulate two set points for one output",
        Class::Err("DimensionMismatch"),
        || {
            run_sim(SimulationOptions {
                setpoint: vec![Signal::Zero, Signal::Zero],
                ..Default::default()
            })
        },
    );
    c.add(
        "simulate noise std nan",
        Class::Err("InvalidParameter"),
        || {
            run_sim(SimulationOptions {
                noise: Some(MeasurementNoise {
                    std_dev: vec![f64::NAN],
                    seed: 1,
                }),
                ..Default::default()
            })
        },
    );
    c.add(
        "simulate noise std of three",
        Class::Err("DimensionMismatch"),
        || {
            run_sim(SimulationOptions {
                noise: Some(MeasurementNoise {
                    std_dev: vec![0.1; 3],
                    seed: 1,
                }),
                ..Default::default()
            })
        },
    );
    c.add(
        "simulate x0 wrong length",
        Class::Err("DimensionMismatch"),
        || {
            let r = simulate(
                &DcMotor::published(),
                &mut p_ctl(),
                vec![0.0; 3],
                &SimulationOptions::default(),
            )?;
            Ok(r.y(0).to_vec())
        },
    );
    c.add("simulate x0 nan", Class::Err("NonFinite"), || {
        let r = simulate(
            &DcMotor::published(),
            &mut p_ctl(),
            [f64::NAN, 0.0],
            &SimulationOptions::default(),
        )?;
        Ok(r.y(0).to_vec())
    });
    c.add(
        "simulate step of nan size",
        Class::Err("InvalidParameter"),
        || {
            run_sim(SimulationOptions {
                setpoint: vec![Signal::step(0.0, f64::NAN)],
                ..Default::default()
            })
        },
    );
    c.add(
        "simulate pulse period 0",
        Class::Err("InvalidParameter"),
        || {
            run_sim(SimulationOptions {
                setpoint: vec![Signal::PulseTrain {
                    amplitude: 1.0,
                    period: 0.0,
                    width: 0.0,
                    start: 0.0,
                }],
                ..Default::default()
            })
        },
    );
    c.add(
        "simulate set point function gives inf",
        Class::Err("NonFinite"),
        || {
            run_sim(SimulationOptions {
                duration: 0.1,
                setpoint: vec![Signal::function(
                    |t| if t > 0.05 { f64::INFINITY } else { 0.0 },
                )],
                ..Default::default()
            })
        },
    );
    c.add(
        "simulate input disturbance gives nan",
        Class::Err("NonFinite"),
        || {
            run_sim(SimulationOptions {
                duration: 0.1,
                input_disturbance: vec![Signal::function(
                    |t| if t > 0.05 { f64::NAN } else { 0.0 },
                )],
                ..Default::default()
            })
        },
    );
    c.add(
        "simulate controller returns nan",
        Class::Err("NonFinite"),
        || {
            struct Nan;
            impl Controller<f64> for Nan {
                fn update(&mut self, _r: &[f64], _y: &[f64], _dt: f64, out: &mut [f64]) {
                    out[0] = f64::NAN;
                }
                fn reset(&mut self) {}
            }
            let r = simulate(
                &DcMotor::published(),
                &mut Nan,
                [0.0, 0.0],
                &SimulationOptions::default(),
            )?;
            Ok(r.y(0).to_vec())
        },
    );
    c.add("simulate baseline", Finite, || {
        run_sim(SimulationOptions {
            duration: 1.0,
            setpoint: vec![Signal::step(0.0, 1.0)],
            ..Default::default()
        })
    });
    c.add("simulate dopri5 baseline", Finite, || {
        run_sim(SimulationOptions {
            duration: 0.5,
            setpoint: vec![Signal::step(0.0, 1.0)],
            integrator: Integrator::Dopri5(Dopri5Options::default()),
            ..Default::default()
        })
    });
    c.add(
        "simulate RK4 step far too large",
        Class::Err("StepOutsideStability"),
        || {
            // the motor's poles are −2 and −10 /s; Ts = 0.5 puts h·λ = 5 outside RK4's region
            run_sim(SimulationOptions {
                sample_time: 0.5,
                duration: 100.0,
                setpoint: vec![Signal::step(0.0, 1.0)],
                ..Default::default()
            })
        },
    );
    c.add(
        "simulate_continuous with a rate limit",
        Class::Err("MethodNotApplicable"),
        || {
            let pi = LtiModel::new(
                TransferFunction::new(&[10.0, 40.0], &[1.0, 0.0])?.to_state_space()?,
            )?;
            let o = SimulationOptions {
                actuator: Actuator {
                    rate: 1.0,
                    ..Default::default()
                },
                ..Default::default()
            };
            let r = simulate_continuous(&DcMotor::published(), &pi, vec![0.0; 3], &o)?;
            Ok(r.y(0).to_vec())
        },
    );
    c.add(
        "simulate_continuous Ts 1e-300",
        Class::Err("TooLarge"),
        || {
            let pi = LtiModel::new(
                TransferFunction::new(&[10.0, 40.0], &[1.0, 0.0])?.to_state_space()?,
            )?;
            let o = SimulationOptions {
                sample_time: 1e-300,
                ..Default::default()
            };
            let r = simulate_continuous(&DcMotor::published(), &pi, vec![0.0; 3], &o)?;
            Ok(r.y(0).to_vec())
        },
    );
    for (name, in_setpoint) in [("set point", true), ("input disturbance", false)] {
        c.add(
            format!("simulate_continuous non-finite {name} at t = 0.6"),
            Class::Err("NonFinite"),
            move || {
                let pi = LtiModel::new(
                    TransferFunction::new(&[10.0, 40.0], &[1.0, 0.0])?.to_state_space()?,
                )?;
                let bad = |t: f64| if t > 0.55 { f64::NAN } else { 1.0 };
                let (sp, di) = if in_setpoint {
                    (Signal::function(bad), Signal::Zero)
                } else {
                    (
                        Signal::step(0.0, 1.0),
                        Signal::function(move |t| bad(t) - 1.0),
                    )
                };
                let o = SimulationOptions {
                    duration: 1.0,
                    sample_time: 0.1,
                    setpoint: vec![sp],
                    input_disturbance: vec![di],
                    ..Default::default()
                };
                let r = simulate_continuous(&DcMotor::published(), &pi, vec![0.0; 3], &o)?;
                Ok(r.y(0).to_vec())
            },
        );
    }
}

// ---------------------------------------------------------------------------------------
// response

fn response_cases(c: &mut Corpus) {
    let y0 = |r: kendali::response::TimeResponse| -> Vec<f64> { r.output(0) };
    c.add("tf step empty grid", Class::Err("EmptyInput"), move || {
        Ok(y0(lag().step_response(&[])?))
    });
    c.add(
        "tf impulse empty grid",
        Class::Err("EmptyInput"),
        move || Ok(y0(lag().impulse_response(&[])?)),
    );
    c.add(
        "tf forced empty grid",
        Class::Err("EmptyInput"),
        move || Ok(y0(lag().forced_response(&[], &[])?)),
    );
    c.add("tf step nan in grid", Class::Err("NonFinite"), move || {
        Ok(y0(lag().step_response(&[0.0, f64::NAN, 2.0])?))
    });
    c.add("tf step inf in grid", Class::Err("NonFinite"), move || {
        Ok(y0(lag().step_response(&[0.0, 1.0, f64::INFINITY])?))
    });
    c.add(
        "tf step non-uniform grid",
        Class::Err("InvalidParameter"),
        move || Ok(y0(lag().step_response(&[0.0, 1.0, 3.0])?)),
    );
    c.add(
        "tf step decreasing grid",
        Class::Err("InvalidParameter"),
        move || Ok(y0(lag().step_response(&[2.0, 1.0, 0.0])?)),
    );
    c.add("tf step single sample", Finite, move || {
        Ok(y0(lag().step_response(&[0.0])?))
    });
    c.add("tf step improper", Class::Err("Improper"), || {
        let g = TransferFunction::new(&[1.0, 0.0, 0.0], &[1.0, 1.0])?;
        Ok(g.step_response(&[0.0, 1.0])?.output(0))
    });
    c.add(
        "tf step unstable over 100 s",
        Class::Err("SignalOverflow"),
        move || Ok(y0(unstable().step_response(&grid(1001, 0.1))?)),
    );
    c.add(
        "tf impulse unstable over 100 s",
        Class::Err("SignalOverflow"),
        move || Ok(y0(unstable().impulse_response(&grid(1001, 0.1))?)),
    );
    c.add(
        "tf forced unstable over 100 s",
        Class::Err("SignalOverflow"),
        move || {
            Ok(y0(
                unstable().forced_response(&grid(1001, 0.1), &[1.0; 1001])?
            ))
        },
    );
    c.add(
        "ss initial unstable over 100 s",
        Class::Err("SignalOverflow"),
        || {
            let ss = unstable().to_state_space()?;
            Ok(ss.initial_response(&[1.0], &grid(1001, 0.1))?.output(0))
        },
    );
    c.add("tf step unstable over 1 s", Finite, move || {
        Ok(y0(unstable().step_response(&grid(11, 0.1))?))
    });
    c.add(
        "tf step stable over 1e300 s",
        Class::Err("InvalidParameter"),
        move || Ok(y0(lag().step_response(&[0.0, 1e300])?)),
    );
    c.add("tf step on a 1e-300 grid", Finite, move || {
        Ok(y0(lag().step_response(&[0.0, 1e-300, 2e-300])?))
    });
    c.add(
        "tf forced u length mismatch",
        Class::Err("DimensionMismatch"),
        move || Ok(y0(lag().forced_response(&[0.0, 1.0], &[1.0])?)),
    );
    c.add("tf forced u nan", Class::Err("NonFinite"), move || {
        Ok(y0(lag().forced_response(&[0.0, 1.0], &[1.0, f64::NAN])?))
    });
    c.add("tf forced u 1e300", Finite, move || {
        Ok(y0(lag().forced_response(&[0.0, 1.0], &[1e300, 1e300])?))
    });
    c.add(
        "ss step input out of range",
        Class::Err("IndexOutOfRange"),
        || {
            let ss = lag().to_state_space()?;
            Ok(ss.step_response(3, &[0.0, 1.0])?.output(0))
        },
    );
    c.add(
        "ss forced wrong u shape",
        Class::Err("DimensionMismatch"),
        || {
            let ss = lag().to_state_space()?;
            Ok(ss
                .forced_response(&[0.0, 1.0], &DMatrix::zeros(2, 2), None)?
                .output(0))
        },
    );
    c.add(
        "ss initial wrong x0",
        Class::Err("DimensionMismatch"),
        || {
            let ss = lag().to_state_space()?;
            Ok(ss.initial_response(&[1.0, 2.0], &[0.0, 1.0])?.output(0))
        },
    );
    c.add("ss initial nan x0", Class::Err("NonFinite"), || {
        let ss = lag().to_state_space()?;
        Ok(ss.initial_response(&[f64::NAN], &[0.0, 1.0])?.output(0))
    });
    c.add(
        "discrete ss grid not at Ts",
        Class::Err("InvalidParameter"),
        || {
            let ss = StateSpace::new_discrete(
                dmatrix![0.5],
                dmatrix![1.0],
                dmatrix![1.0],
                dmatrix![0.0],
                0.1,
            )?;
            Ok(ss.step_response(0, &[0.0, 0.2, 0.4])?.output(0))
        },
    );
    c.add("discrete ss step", Finite, || {
        let ss = StateSpace::new_discrete(
            dmatrix![0.5],
            dmatrix![1.0],
            dmatrix![1.0],
            dmatrix![0.0],
            0.1,
        )?;
        Ok(ss.step_response(0, &grid(50, 0.1))?.output(0))
    });
    c.add(
        "discrete unstable ss over 2000 samples",
        Class::Err("SignalOverflow"),
        || {
            let ss = StateSpace::new_discrete(
                dmatrix![2.0],
                dmatrix![1.0],
                dmatrix![1.0],
                dmatrix![0.0],
                0.1,
            )?;
            Ok(ss.step_response(0, &grid(2000, 0.1))?.output(0))
        },
    );
    c.add("tf step auto stable", Finite, move || {
        Ok(y0(lag().step_response_auto()?))
    });
}

// ---------------------------------------------------------------------------------------
// delay

fn delay_cases(c: &mut Corpus) {
    for (name, v) in [("nan", f64::NAN), ("-1", -1.0), ("+inf", f64::INFINITY)] {
        c.add(
            format!("delay new {name}"),
            Class::Err("InvalidParameter"),
            move || {
                let g = DelayedTransferFunction::new(lag(), v)?;
                Ok(vec![g.delay()])
            },
        );
        c.add(
            format!("pade delay {name}"),
            Class::Err("InvalidParameter"),
            move || Ok(pade(v, 3)?.num().coeffs().to_vec()),
        );
    }
    c.add("pade order 21", Class::Err("InvalidParameter"), || {
        Ok(pade(1.0, 21)?.num().coeffs().to_vec())
    });
    c.add("pade order 20", Finite, || {
        Ok(pade(1.0, 20)?.den().coeffs().to_vec())
    });
    c.add("pade delay 1e300", Finite, || {
        Ok(pade(1e300, 1)?.den().coeffs().to_vec())
    });
    c.add("pade delay 0", Finite, || {
        Ok(pade(0.0, 5)?.den().coeffs().to_vec())
    });
    c.add("fopdt gain nan", Class::Err("InvalidParameter"), || {
        Ok(vec![
            DelayedTransferFunction::fopdt(f64::NAN, 1.0, 1.0)?.delay()
        ])
    });
    c.add(
        "fopdt time constant 0",
        Class::Err("InvalidParameter"),
        || Ok(vec![DelayedTransferFunction::fopdt(1.0, 1.0, 0.0)?.delay()]),
    );
    c.add("ipdt gain inf", Class::Err("InvalidParameter"), || {
        Ok(vec![
            DelayedTransferFunction::ipdt(f64::INFINITY, 1.0)?.delay()
        ])
    });
    c.add("delay step empty grid", Class::Err("EmptyInput"), || {
        DelayedTransferFunction::fopdt(1.0, 1.0, 1.0)?
            .step_response(&[])
            .map(|r| r.output(0))
    });
    c.add(
        "delay step non-uniform",
        Class::Err("InvalidParameter"),
        || {
            DelayedTransferFunction::fopdt(1.0, 1.0, 1.0)?
                .step_response(&[0.0, 1.0, 5.0])
                .map(|r| r.output(0))
        },
    );
    c.add("delay step dead time 1e6 s, 3 samples", Finite, || {
        DelayedTransferFunction::fopdt(1.0, 1e6, 1.0)?
            .step_response(&[0.0, 1e-3, 2e-3])
            .map(|r| r.output(0))
    });
    c.add(
        "delay step dead time 1e300 s on 1e-300 grid",
        Finite,
        || {
            DelayedTransferFunction::fopdt(1.0, 1e300, 1.0)?
                .step_response(&[0.0, 1e-300, 2e-300])
                .map(|r| r.output(0))
        },
    );
    c.add(
        "delay forced length mismatch",
        Class::Err("DimensionMismatch"),
        || {
            DelayedTransferFunction::fopdt(1.0, 1.0, 1.0)?
                .forced_response(&[0.0, 1.0], &[1.0])
                .map(|r| r.output(0))
        },
    );
    c.add("delay forced u nan", Class::Err("NonFinite"), || {
        DelayedTransferFunction::fopdt(1.0, 1.0, 1.0)?
            .forced_response(&[0.0, 1.0], &[1.0, f64::NAN])
            .map(|r| r.output(0))
    });
    c.add(
        "delay step unstable rational part",
        Class::Err("SignalOverflow"),
        || {
            let y = DelayedTransferFunction::new(unstable(), 0.5)?
                .step_response(&grid(2001, 0.1))?
                .output(0);
            if let Some(k) = y.iter().position(|v| !v.is_finite()) {
                return Err(Error::SignalOverflow {
                    what: "(corpus: unchecked)",
                    t: k as f64,
                });
            }
            Ok(y)
        },
    );
    c.add(
        "delay feedback tiny delay, long horizon",
        Class::Err("TooLarge"),
        || {
            DelayedTransferFunction::fopdt(1.0, 1e-9, 1.0)?
                .feedback_step_response(&grid(101, 10.0))
                .map(|r| r.output(0))
        },
    );
    c.add("delay feedback improper", Class::Err("Improper"), || {
        let g = TransferFunction::new(&[1.0, 0.0, 0.0], &[1.0, 1.0])?;
        DelayedTransferFunction::new(g, 1.0)?
            .feedback_step_response(&[0.0, 1.0])
            .map(|r| r.output(0))
    });
    c.add(
        "delay feedback unstable loop diverges",
        Class::Err("NonFiniteState"),
        || {
            DelayedTransferFunction::fopdt(10.0, 1.0, 1.0)?
                .feedback_step_response(&grid(2001, 1.0))
                .map(|r| r.output(0))
        },
    );
    c.add("delay feedback stable", Finite, || {
        DelayedTransferFunction::fopdt(0.5, 1.0, 1.0)?
            .feedback_step_response(&grid(101, 0.1))
            .map(|r| r.output(0))
    });
    c.add("delay pade_approximation order 0", Finite, || {
        Ok(DelayedTransferFunction::fopdt(1.0, 1.0, 1.0)?
            .pade_approximation(0)?
            .den()
            .coeffs()
            .to_vec())
    });
}

// ---------------------------------------------------------------------------------------
// integrate

fn decay(rate: f64) -> ClosureSystem<impl Fn(f64, &[f64], &mut [f64])> {
    ClosureSystem::new(1, move |_t, x: &[f64], dx: &mut [f64]| dx[0] = -rate * x[0])
}

fn last(sol: kendali::integrate::Solution<[f64; 1]>) -> Vec<f64> {
    sol.states().iter().map(|x| x[0]).collect()
}

fn integrate_cases(c: &mut Corpus) {
    c.add("euler empty times", Class::Err("EmptyInput"), || {
        Ok(last(Euler::new().integrate(&decay(1.0), &[1.0], &[])?))
    });
    c.add("heun nan time", Class::Err("InvalidParameter"), || {
        Ok(last(Heun::new().integrate(
            &decay(1.0),
            &[1.0],
            &[0.0, f64::NAN],
        )?))
    });
    c.add(
        "rk4 decreasing times",
        Class::Err("InvalidParameter"),
        || {
            Ok(last(Rk4::new().integrate(
                &decay(1.0),
                &[1.0],
                &[1.0, 0.0],
            )?))
        },
    );
    c.add("rk4 x0 nan", Class::Err("NonFinite"), || {
        Ok(last(Rk4::new().integrate(
            &decay(1.0),
            &[f64::NAN],
            &[0.0, 1.0],
        )?))
    });
    c.add(
        "rk4 x0 wrong dimension",
        Class::Err("DimensionMismatch"),
        || {
            let s = Rk4::new().integrate(&decay(1.0), &vec![1.0, 2.0], &[0.0, 1.0])?;
            Ok(s.states().iter().map(|x| x[0]).collect())
        },
    );
    c.add(
        "rk4 outside stability (h·λ = 10)",
        Class::Err("StepOutsideStability"),
        || {
            Ok(last(Rk4::new().integrate(
                &decay(100.0),
                &[1.0],
                &grid(101, 0.1),
            )?))
        },
    );
    c.add(
        "heun outside stability (h·λ = 10)",
        Class::Err("StepOutsideStability"),
        || {
            Ok(last(Heun::new().integrate(
                &decay(100.0),
                &[1.0],
                &grid(101, 0.1),
            )?))
        },
    );
    c.add(
        "euler outside stability overflows",
        Class::Err("NonFiniteState"),
        || {
            Ok(last(Euler::new().integrate(
                &decay(100.0),
                &[1.0],
                &grid(1001, 0.1),
            )?))
        },
    );
    c.add("rk4 inside stability", Finite, || {
        Ok(last(Rk4::new().integrate(
            &decay(100.0),
            &[1.0],
            &grid(101, 0.01),
        )?))
    });
    c.add("rk4 x0 1e300 decays", Finite, || {
        Ok(last(Rk4::new().integrate(
            &decay(1.0),
            &[1e300],
            &grid(11, 0.1),
        )?))
    });
    c.add("rk4 true growth x' = x is fine", Finite, || {
        let g = ClosureSystem::new(1, |_t, x: &[f64], dx: &mut [f64]| dx[0] = x[0]);
        Ok(last(Rk4::new().integrate(&g, &[1.0], &grid(101, 0.1))?))
    });
    let nan_model = || {
        ClosureSystem::new(1, |t: f64, _x: &[f64], dx: &mut [f64]| {
            dx[0] = (1.0 - t).sqrt()
        })
    };
    c.add(
        "dopri5 model nan past t = 1",
        Class::Err("ModelNonFinite"),
        move || {
            let mut x = [0.0];
            Dopri5::new(Dopri5Options::default())?.advance(&nan_model(), 0.0, &mut x, 2.0)?;
            Ok(x.to_vec())
        },
    );
    c.add(
        "rodas4 model nan past t = 1",
        Class::Err("ModelNonFinite"),
        move || {
            let mut x = [0.0];
            Rodas4::new(Rodas4Options::default())?.advance(&nan_model(), 0.0, &mut x, 2.0)?;
            Ok(x.to_vec())
        },
    );
    c.add("dopri5 t_end nan", Class::Err("InvalidParameter"), || {
        let mut x = [1.0];
        Dopri5::new(Dopri5Options::default())?.advance(&decay(1.0), 0.0, &mut x, f64::NAN)?;
        Ok(x.to_vec())
    });
    c.add(
        "dopri5 t_end before t0",
        Class::Err("InvalidParameter"),
        || {
            let mut x = [1.0];
            Dopri5::new(Dopri5Options::default())?.advance(&decay(1.0), 1.0, &mut x, 0.0)?;
            Ok(x.to_vec())
        },
    );
    c.add(
        "dopri5 max_steps 1 on a long run",
        Class::Err("MaxStepsReached"),
        || {
            let mut x = [1.0];
            let o = Dopri5Options {
                max_steps: 1,
                ..Dopri5Options::default()
            };
            Dopri5::new(o)?.advance(&decay(1.0), 0.0, &mut x, 100.0)?;
            Ok(x.to_vec())
        },
    );
    c.add(
        "dopri5 finite-time blow-up x' = x²",
        Class::Err("StepSizeUnderflow"),
        || {
            let sys = ClosureSystem::new(1, |_t, x: &[f64], dx: &mut [f64]| dx[0] = x[0] * x[0]);
            let mut x = [1.0];
            Dopri5::new(Dopri5Options::default())?.advance(&sys, 0.0, &mut x, 2.0)?;
            Ok(x.to_vec())
        },
    );
    c.add(
        "dopri5 h_max 1e-300 fails fast",
        Class::Err("MaxStepsReached"),
        || {
            let mut x = [1.0];
            let o = Dopri5Options {
                h_max: 1e-300,
                ..Dopri5Options::default()
            };
            Dopri5::new(o)?.advance(&decay(1.0), 0.0, &mut x, 1.0)?;
            Ok(x.to_vec())
        },
    );
    c.add(
        "rodas4 h_max 1e-300 fails fast",
        Class::Err("MaxStepsReached"),
        || {
            let mut x = [1.0];
            let o = Rodas4Options {
                h_max: 1e-300,
                ..Rodas4Options::default()
            };
            Rodas4::new(o)?.advance(&decay(1.0), 0.0, &mut x, 1.0)?;
            Ok(x.to_vec())
        },
    );
    c.add("dopri5 x0 1e300 decays", Finite, || {
        let mut x = [1e300];
        Dopri5::new(Dopri5Options::default())?.advance(&decay(1.0), 0.0, &mut x, 1.0)?;
        Ok(x.to_vec())
    });
    c.add("rodas4 stiff baseline", Finite, || {
        let mut x = [1.0];
        Rodas4::new(Rodas4Options::default())?.advance(&decay(1e6), 0.0, &mut x, 1.0)?;
        Ok(x.to_vec())
    });
}

// ---------------------------------------------------------------------------------------
// control

fn pid_with(g: (f64, f64, f64), o: PidOptions<f64>) -> Result<Pid<f64>, Error> {
    Pid::new(
        ParallelGains {
            kp: g.0,
            ki: g.1,
            kd: g.2,
        },
        o,
    )
}

fn control_cases(c: &mut Corpus) {
    for (name, v) in [("nan", f64::NAN), ("+inf", f64::INFINITY)] {
        c.add(
            format!("pid kp {name}"),
            Class::Err("InvalidParameter"),
            move || pid_with((v, 0.0, 0.0), PidOptions::default()).map(|p| vec![p.gains().kp]),
        );
        c.add(
            format!("pid output_max {name} below"),
            Class::Err("InvalidParameter"),
            move || {
                let o = PidOptions {
                    output_min: 0.0,
                    output_max: if v.is_nan() { v } else { -v },
                    ..PidOptions::default()
                };
                pid_with((1.0, 0.0, 0.0), o).map(|p| vec![p.gains().kp])
            },
        );
    }
    c.add("pid ti 0", Class::Err("InvalidParameter"), || {
        Pid::new(
            StandardGains {
                kp: 1.0,
                ti: 0.0,
                td: 0.0,
            },
            PidOptions::default(),
        )
        .map(|p| vec![p.gains().kp])
    });
    c.add(
        "pid tracking time 0",
        Class::Err("InvalidParameter"),
        || {
            let o = PidOptions {
                anti_windup: AntiWindup::BackCalculation { tracking_time: 0.0 },
                ..PidOptions::default()
            };
            pid_with((1.0, 1.0, 0.0), o).map(|p| vec![p.gains().kp])
        },
    );
    c.add("pid filter tf -1", Class::Err("InvalidParameter"), || {
        let o = PidOptions {
            derivative_filter: DerivativeFilter::TimeConstant(-1.0),
            ..PidOptions::default()
        };
        pid_with((1.0, 1.0, 1.0), o).map(|p| vec![p.gains().kp])
    });
    c.add(
        "pid forward euler without filter",
        Class::Err("MethodNotApplicable"),
        || {
            let o = PidOptions {
                derivative_filter: DerivativeFilter::None,
                discretization: Discretization::ForwardEuler,
                ..PidOptions::default()
            };
            pid_with((1.0, 1.0, 1.0), o).map(|p| vec![p.gains().kp])
        },
    );
    // Runs: every output inside the limits whatever the inputs.
    let limited = |aw: AntiWindup<f64>, disc: Discretization| PidOptions {
        output_min: -2.0,
        output_max: 5.0,
        anti_windup: aw,
        discretization: disc,
        derivative_filter: DerivativeFilter::TimeConstant(0.01),
        ..PidOptions::default()
    };
    for (aname, aw) in [
        ("clamping", AntiWindup::Clamping),
        ("none", AntiWindup::None),
        (
            "back-calc 1e-12",
            AntiWindup::BackCalculation {
                tracking_time: 1e-12,
            },
        ),
    ] {
        for (dname, disc) in [
            ("backward", Discretization::BackwardEuler),
            ("forward", Discretization::ForwardEuler),
            ("tustin", Discretization::Tustin),
        ] {
            for (gname, g) in [("unit", (1.0, 1.0, 0.1)), ("huge", (1e300, 1e300, 1e300))] {
                c.add(
                    format!("pid run {aname}/{dname}/{gname} on nasty measurements"),
                    Within(-2.0, 5.0),
                    move || {
                        let mut p = pid_with(g, limited(aw, disc))?;
                        Ok(drive(
                            |r, y, dt| p.update(r, y, dt).output,
                            &[1.0, -1e300, 1e300, f64::NAN],
                            &NASTY,
                            &[0.01, 0.0, -1.0, f64::INFINITY, 1e-300, 1e300, 0.02],
                        ))
                    },
                );
            }
        }
    }
    c.add(
        "pid limits [2, 5] first sample ignored",
        Within(2.0, 5.0),
        || {
            let o = PidOptions {
                output_min: 2.0,
                output_max: 5.0,
                ..PidOptions::default()
            };
            let mut p = pid_with((1.0, 1.0, 0.0), o)?;
            Ok(vec![p.update(f64::NAN, 0.0, 0.1).output])
        },
    );
    c.add("pid unlimited, overflowing gains never NaN", Finite, || {
        let mut p = pid_with((1e300, 1e300, 0.0), PidOptions::default())?;
        Ok(drive(
            |r, y, dt| p.update(r, y, dt).output,
            &[1e300],
            &NASTY,
            &[1e10],
        ))
    });
    c.add(
        "pid forward euler dt >= 2 Tf refused",
        Class::Err("MethodNotApplicable"),
        || {
            let o = PidOptions {
                derivative_filter: DerivativeFilter::TimeConstant(1e-3),
                discretization: Discretization::ForwardEuler,
                ..PidOptions::default()
            };
            let p = pid_with((1.0, 0.0, 1.0), o)?;
            p.check_sample_time(0.01).map(|_| vec![])
        },
    );
    c.add("pid set_gains nan", Class::Err("InvalidParameter"), || {
        let mut p = pid_with((1.0, 0.0, 0.0), PidOptions::default())?;
        p.set_gains(ParallelGains {
            kp: f64::NAN,
            ki: 0.0,
            kd: 0.0,
        })?;
        Ok(vec![])
    });
    c.add("sliding mode phi 0", Class::Err("InvalidParameter"), || {
        SlidingMode::new(SlidingModeOptions {
            switching: SwitchingFunction::Saturation {
                boundary_layer: 0.0,
            },
            ..SlidingModeOptions::default()
        })
        .map(|_| vec![])
    });
    c.add(
        "sliding mode gain -1",
        Class::Err("InvalidParameter"),
        || {
            SlidingMode::new(SlidingModeOptions {
                switching_gain: -1.0,
                ..SlidingModeOptions::default()
            })
            .map(|_| vec![])
        },
    );
    c.add("sliding pid kp nan", Class::Err("InvalidParameter"), || {
        SlidingPid::new(SlidingPidOptions {
            kp: f64::NAN,
            ..SlidingPidOptions::default()
        })
        .map(|_| vec![])
    });
    for (gname, k) in [("unit", 1.0), ("huge", 1e300), ("zero", 0.0)] {
        c.add(
            format!("sliding mode run {gname} on nasty"),
            Within(-1.0, 3.0),
            move || {
                let mut s = SlidingMode::new(SlidingModeOptions {
                    linear_gain: k,
                    switching_gain: k,
                    integral_weight: k,
                    surface_slope: k,
                    output_min: -1.0,
                    output_max: 3.0,
                    ..SlidingModeOptions::default()
                })?;
                Ok(drive(
                    |r, y, dt| s.update(r, y, dt).output,
                    &[1.0, 1e300],
                    &NASTY,
                    &[0.01, 1e-300, f64::NAN],
                ))
            },
        );
        c.add(
            format!("sliding pid run {gname} on nasty"),
            Within(0.5, 3.0),
            move || {
                let mut s = SlidingPid::new(SlidingPidOptions {
                    kp: k,
                    ki: k,
                    kd: k,
                    surface_constant: k,
                    output_min: 0.5,
                    output_max: 3.0,
                    ..SlidingPidOptions::default()
                })?;
                Ok(drive(
                    |r, y, dt| s.update(r, y, dt).output,
                    &[1.0, -1e300],
                    &NASTY,
                    &[0.01, 1e-300, -1.0],
                ))
            },
        );
    }
    c.add("sliding mode unlimited overflow never NaN", Finite, || {
        let mut s = SlidingMode::new(SlidingModeOptions {
            linear_gain: 1e300,
            ..SlidingModeOptions::default()
        })?;
        Ok(drive(
            |r, y, dt| s.update(r, y, dt).output,
            &[1e300],
            &NASTY,
            &[1e-300],
        ))
    });
    c.add("state feedback gain nan", Class::Err("NonFinite"), || {
        StateFeedback::<f64, 1, 1, 1>::new([[f64::NAN]], StateFeedbackOptions::default())
            .map(|_| vec![])
    });
    c.add("state feedback run on nasty", Within(-1.0, 1.0), || {
        let o = StateFeedbackOptions {
            output_min: [-1.0],
            output_max: [1.0],
            reference_gain: [[1e300]],
            ..Default::default()
        };
        let mut sf = StateFeedback::<f64, 1, 1, 1>::new([[1e300]], o)?;
        Ok(drive(
            |r, y, dt| sf.update(&[r], &[y], dt)[0],
            &[1.0, f64::NAN],
            &NASTY,
            &[0.1],
        ))
    });
    c.add("discrete ss N = 0", Class::Err("EmptyInput"), || {
        DiscreteStateSpace::<f64, 0, 1, 1>::new([], [], [[]], [[0.0]]).map(|_| vec![])
    });
    c.add("discrete ss A inf", Class::Err("NonFinite"), || {
        DiscreteStateSpace::new([[f64::INFINITY]], [[1.0]], [[1.0]], [[0.0]]).map(|_| vec![])
    });
    c.add("observer update y nan", Class::Err("NonFinite"), || {
        let m = DiscreteStateSpace::new([[0.5]], [[1.0]], [[1.0]], [[0.0]])?;
        let mut o = Observer::new(m, [[0.1]], [0.0])?;
        o.update(&[0.0], &[f64::NAN])?;
        Ok(o.state().to_vec())
    });
    c.add(
        "observer unstable blows up typed",
        Class::Err("NonFinite"),
        || {
            let m = DiscreteStateSpace::new([[1e200]], [[1.0]], [[1.0]], [[0.0]])?;
            let mut o = Observer::new(m, [[0.0]], [1.0])?;
            for _ in 0..10 {
                o.update(&[0.0], &[0.0])?;
            }
            Ok(o.state().to_vec())
        },
    );
    c.add("kalman Rv = 0", Class::Err("NotPositiveDefinite"), || {
        let m = DiscreteStateSpace::new([[1.0]], [[0.0]], [[1.0]], [[0.0]])?;
        let noise = NoiseCovariances {
            process: [[1.0]],
            measurement: [[0.0]],
        };
        KalmanFilter::new(m, noise, [0.0], [[1.0]]).map(|_| vec![])
    });
    c.add("kalman update y inf", Class::Err("NonFinite"), || {
        let m = DiscreteStateSpace::new([[1.0]], [[0.0]], [[1.0]], [[0.0]])?;
        let noise = NoiseCovariances {
            process: [[1.0]],
            measurement: [[1.0]],
        };
        let mut k = KalmanFilter::new(m, noise, [0.0], [[1.0]])?;
        k.update(&[0.0], &[f64::INFINITY])?;
        Ok(k.state().to_vec())
    });
}

// ---------------------------------------------------------------------------------------
// tuning

fn more_cases(c: &mut Corpus) {
    use kendali::linearize::{
        finite_difference_jacobians, jacobians, linearize_numeric, FiniteDifferenceOptions,
    };
    use kendali::tuning::{
        simc_pi_integrating, ziegler_nichols_closed_loop, FitOptions, IpdtParameters, ProcessData,
        UltimateParameters,
    };
    // PID analysis
    for (name, h, class) in [
        ("nan", f64::NAN, Class::Err("InvalidParameter")),
        ("0", 0.0, Class::Err("InvalidParameter")),
        ("-1", -1.0, Class::Err("InvalidParameter")),
        ("1e-300", 1e-300, Finite),
        ("0.01", 0.01, Finite),
    ] {
        c.add(
            format!("pid discrete_transfer_function h {name}"),
            class,
            move || {
                let p = pid_with((1.0, 1.0, 0.1), PidOptions::default())?;
                let d = p.discrete_coefficients(h)?;
                let mut v = d.numerator.to_vec();
                v.extend(d.denominator);
                Ok(v)
            },
        );
    }
    c.add("pid continuous_coefficients huge gains", Finite, || {
        let p = pid_with((1e300, 1e300, 1e300), PidOptions::default())?;
        let c = p.continuous_coefficients();
        let mut v = c.numerator.to_vec();
        v.extend(c.denominator);
        Ok(v)
    });
    // rules on ultimate / integrating models
    for (name, ku, tu, class) in [
        ("ku nan", f64::NAN, 1.0, Class::Err("InvalidParameter")),
        ("ku 0", 0.0, 1.0, Class::Err("InvalidParameter")),
        ("tu inf", 1.0, f64::INFINITY, Class::Err("InvalidParameter")),
        ("tu 5e-324", 1.0, 5e-324, Class::Err("MethodNotApplicable")),
        ("ordinary", 4.0, 2.0, Finite),
    ] {
        c.add(format!("zn closed loop {name}"), class, move || {
            let u = UltimateParameters {
                ultimate_gain: ku,
                ultimate_period: tu,
            };
            let t = ziegler_nichols_closed_loop(ControllerType::Pid, &u)?;
            Ok(vec![t.kp(), t.ki(), t.kd()])
        });
    }
    for (name, kv, l, class) in [
        ("kv nan", f64::NAN, 1.0, Class::Err("InvalidParameter")),
        ("kv 0", 0.0, 1.0, Class::Err("InvalidParameter")),
        ("L -1", 1.0, -1.0, Class::Err("InvalidParameter")),
        ("ordinary", 0.5, 1.0, Finite),
    ] {
        c.add(format!("simc pi integrating {name}"), class, move || {
            let m = IpdtParameters {
                velocity_gain: kv,
                dead_time: l,
            };
            let t = simc_pi_integrating(&m, None)?;
            Ok(vec![t.kp(), t.ki()])
        });
    }
    // identification methods and fits
    let record = || {
        let t = grid(400, 0.05);
        let y = DelayedTransferFunction::fopdt(2.0, 1.0, 3.0)
            .unwrap()
            .step_response(&t)
            .unwrap()
            .output(0);
        (t, y)
    };
    let fo = |m: FopdtParameters| vec![m.gain, m.dead_time, m.time_constant];
    c.add("step test smith", Finite, move || {
        let (t, y) = record();
        Ok(fo(StepTest::new(&t, &y, 1.0)?.smith()?.model))
    });
    c.add("step test area", Finite, move || {
        let (t, y) = record();
        Ok(fo(StepTest::new(&t, &y, 1.0)?.area()?.model))
    });
    c.add(
        "step test two-point p1 > p2",
        Class::Err("InvalidParameter"),
        move || {
            let (t, y) = record();
            Ok(fo(StepTest::new(&t, &y, 1.0)?.two_point(0.7, 0.3)?.model))
        },
    );
    c.add(
        "step test two-point p nan",
        Class::Err("InvalidParameter"),
        move || {
            let (t, y) = record();
            Ok(fo(StepTest::new(&t, &y, 1.0)?
                .two_point(f64::NAN, 0.3)?
                .model))
        },
    );
    c.add(
        "step test symmetric tangent nan",
        Class::Err("InvalidParameter"),
        move || {
            let (t, y) = record();
            Ok(fo(StepTest::new(&t, &y, 1.0)?
                .symmetric_tangent(f64::NAN)?
                .model))
        },
    );
    c.add(
        "step test ipdt on a settling record",
        Class::Err("MethodNotApplicable"),
        move || {
            let (t, y) = record();
            let m = StepTest::new(&t, &y, 1.0)?.ipdt()?;
            Ok(vec![m.model.velocity_gain, m.model.dead_time])
        },
    );
    c.add("step test fit fopdt", Finite, move || {
        let (t, y) = record();
        Ok(fo(StepTest::new(&t, &y, 1.0)?
            .fit_fopdt(&FitOptions::default())?
            .model))
    });
    c.add(
        "step test fit max_iterations 0",
        Class::Err("InvalidParameter"),
        move || {
            let (t, y) = record();
            let o = FitOptions {
                max_iterations: 0,
                ..FitOptions::default()
            };
            Ok(fo(StepTest::new(&t, &y, 1.0)?.fit_fopdt(&o)?.model))
        },
    );
    c.add(
        "step test with_step_time nan",
        Class::Err("InvalidParameter"),
        move || {
            let (t, y) = record();
            let s = StepTest::new(&t, &y, 1.0)?.with_step_time(f64::NAN)?;
            Ok(vec![s.step_time()])
        },
    );
    c.add(
        "process data constant input",
        Class::Err("NoExcitation"),
        move || {
            let (t, y) = record();
            let u = vec![1.0; t.len()];
            Ok(fo(ProcessData::new(&t, &u, &y)?
                .fit_fopdt(&FitOptions::default())?
                .model))
        },
    );
    c.add("process data u nan", Class::Err("NonFinite"), move || {
        let (t, y) = record();
        let mut u = vec![1.0; t.len()];
        u[0] = 0.0;
        u[3] = f64::NAN;
        Ok(fo(ProcessData::new(&t, &u, &y)?
            .fit_fopdt(&FitOptions::default())?
            .model))
    });
    c.add("csv file that does not exist", Class::Err("Csv"), || {
        let cols = kendali::tuning::csv::CsvColumns::by_index(0, 1, 2);
        kendali::tuning::csv::LoggedRecord::from_csv_file("/nonexistent/kendali.csv", &cols)
            .map(|_| vec![])
    });
    // linearize variants
    c.add("jacobians at inf", Class::Err("NonFinite"), || {
        let j = jacobians(&Scaled(1.0), &[f64::INFINITY, 0.0], &[0.0])?;
        Ok(j.a.as_slice().to_vec())
    });
    c.add(
        "jacobians wrong x length",
        Class::Err("DimensionMismatch"),
        || {
            let j = jacobians(&Scaled(1.0), &[0.0], &[0.0])?;
            Ok(j.a.as_slice().to_vec())
        },
    );
    c.add(
        "finite differences step nan",
        Class::Err("InvalidParameter"),
        || {
            let o = FiniteDifferenceOptions {
                relative_step: f64::NAN,
                ..FiniteDifferenceOptions::default()
            };
            let j = finite_difference_jacobians(&DcMotor::published(), &[0.0, 0.0], &[0.0], &o)?;
            Ok(j.a.as_slice().to_vec())
        },
    );
    c.add("finite differences at 1e300", Finite, || {
        let j = finite_difference_jacobians(
            &DcMotor::published(),
            &[1e300, 0.0],
            &[0.0],
            &FiniteDifferenceOptions::default(),
        )?;
        Ok(j.a.as_slice().to_vec())
    });
    c.add("linearize_numeric ordinary", Finite, || {
        let ss = linearize_numeric(
            &DcMotor::published(),
            &[0.0, 0.0],
            &[0.0],
            &FiniteDifferenceOptions::default(),
        )?;
        Ok(ss.a().as_slice().to_vec())
    });
    c.add(
        "lti model of an improper tf",
        Class::Err("Improper"),
        || {
            let ss = TransferFunction::new(&[1.0, 0.0, 0.0], &[1.0, 1.0])?.to_state_space()?;
            LtiModel::new(ss).map(|_| vec![])
        },
    );
    // metrics from a response object
    c.add("step info from_response", Finite, || {
        let r = lag().step_response(&grid(200, 0.05))?;
        let s = StepInfo::from_response(&r, 0, StepInfoOptions::default())?;
        Ok(vec![s.rise_time, s.peak])
    });
}

fn tuning_cases(c: &mut Corpus) {
    let kp = |t: kendali::tuning::Tuning| vec![t.kp(), t.ti(), t.td()];
    for (name, m, class) in [
        (
            "gain nan",
            fopdt(f64::NAN, 1.0, 1.0),
            Class::Err("InvalidParameter"),
        ),
        (
            "gain 0",
            fopdt(0.0, 1.0, 1.0),
            Class::Err("InvalidParameter"),
        ),
        (
            "dead time 0",
            fopdt(1.0, 0.0, 1.0),
            Class::Err("InvalidParameter"),
        ),
        (
            "dead time -1",
            fopdt(1.0, -1.0, 1.0),
            Class::Err("InvalidParameter"),
        ),
        (
            "T inf",
            fopdt(1.0, 1.0, f64::INFINITY),
            Class::Err("InvalidParameter"),
        ),
        (
            "dead time 1e-300",
            fopdt(1.0, 1e-300, 1e10),
            Class::Err("MethodNotApplicable"),
        ),
        ("ordinary", fopdt(2.0, 1.0, 5.0), Finite),
    ] {
        c.add(format!("ziegler nichols {name}"), class, move || {
            Ok(kp(ziegler_nichols_open_loop(ControllerType::Pid, &m)?))
        });
        let class_amigo = class;
        c.add(format!("amigo {name}"), class_amigo, move || {
            Ok(kp(amigo(ControllerType::Pi, &m)?))
        });
    }
    c.add(
        "cohen coon huge gain ratio",
        Class::Err("MethodNotApplicable"),
        move || {
            Ok(kp(cohen_coon(
                ControllerType::Pid,
                &fopdt(1.0, 1e-300, 1e10),
            )?))
        },
    );
    c.add(
        "simc pi tc nan",
        Class::Err("InvalidParameter"),
        move || Ok(kp(simc_pi(&fopdt(1.0, 1.0, 1.0), Some(f64::NAN))?)),
    );
    let plant = || DelayedTransferFunction::fopdt(1.0, 1.0, 1.0).unwrap();
    c.add(
        "relay amplitude 0",
        Class::Err("InvalidParameter"),
        move || {
            let r = relay_experiment(
                &plant(),
                &RelayOptions {
                    amplitude: 0.0,
                    ..RelayOptions::default()
                },
            )?;
            Ok(vec![r.ultimate.ultimate_gain])
        },
    );
    c.add(
        "relay hysteresis -1",
        Class::Err("InvalidParameter"),
        move || {
            let r = relay_experiment(
                &plant(),
                &RelayOptions {
                    hysteresis: -1.0,
                    ..RelayOptions::default()
                },
            )?;
            Ok(vec![r.ultimate.ultimate_gain])
        },
    );
    c.add(
        "relay periods 0",
        Class::Err("InvalidParameter"),
        move || {
            let r = relay_experiment(
                &plant(),
                &RelayOptions {
                    periods: 0,
                    ..RelayOptions::default()
                },
            )?;
            Ok(vec![r.ultimate.ultimate_gain])
        },
    );
    c.add(
        "relay sample time 1e-12",
        Class::Err("TooLarge"),
        move || {
            let r = relay_experiment(
                &plant(),
                &RelayOptions {
                    sample_time: Some(1e-12),
                    ..RelayOptions::default()
                },
            )?;
            Ok(vec![r.ultimate.ultimate_gain])
        },
    );
    c.add(
        "relay duration inf",
        Class::Err("InvalidParameter"),
        move || {
            let r = relay_experiment(
                &plant(),
                &RelayOptions {
                    duration: Some(f64::INFINITY),
                    ..RelayOptions::default()
                },
            )?;
            Ok(vec![r.ultimate.ultimate_gain])
        },
    );
    c.add(
        "relay first order chatters",
        Class::Err("MethodNotApplicable"),
        || {
            let g = DelayedTransferFunction::new(lag(), 0.0)?;
            let r = relay_experiment(&g, &RelayOptions::default())?;
            Ok(vec![r.ultimate.ultimate_gain])
        },
    );
    c.add("relay fopdt", Finite, move || {
        let r = relay_experiment(&plant(), &RelayOptions::default())?;
        Ok(vec![r.ultimate.ultimate_gain, r.ultimate.ultimate_period])
    });
    c.add(
        "ultimate first order no crossing",
        Class::Err("MethodNotApplicable"),
        || {
            let u = ultimate_from_model(&DelayedTransferFunction::new(lag(), 0.0)?)?;
            Ok(vec![u.ultimate_gain])
        },
    );
    c.add("ultimate fopdt", Finite, move || {
        let u = ultimate_from_model(&plant())?;
        Ok(vec![u.ultimate_gain, u.ultimate_period])
    });
    c.add(
        "optimal ms_limit 1",
        Class::Err("InvalidParameter"),
        move || {
            let o = OptimalOptions {
                ms_limit: 1.0,
                ..OptimalOptions::default()
            };
            Ok(vec![optimal_pid(&plant(), &o)?.criterion])
        },
    );
    c.add(
        "optimal sample time 1e-9",
        Class::Err("TooLarge"),
        move || {
            let o = OptimalOptions {
                sample_time: Some(1e-9),
                ..OptimalOptions::default()
            };
            Ok(vec![optimal_pid(&plant(), &o)?.criterion])
        },
    );
    c.add(
        "optimal max_evaluations usize::MAX",
        Class::Err("TooLarge"),
        move || {
            let o = OptimalOptions {
                max_evaluations: usize::MAX,
                ..OptimalOptions::default()
            };
            Ok(vec![optimal_pid(&plant(), &o)?.criterion])
        },
    );
    c.add(
        "optimal P controller",
        Class::Err("MethodNotApplicable"),
        move || {
            let o = OptimalOptions {
                controller: ControllerType::P,
                ..OptimalOptions::default()
            };
            Ok(vec![optimal_pid(&plant(), &o)?.criterion])
        },
    );
    c.add("optimal PI baseline", Finite, move || {
        let o = OptimalOptions {
            controller: ControllerType::Pi,
            max_evaluations: 60,
            ..OptimalOptions::default()
        };
        let t = optimal_pid(&plant(), &o)?;
        Ok(vec![t.gains.kp, t.gains.ki, t.criterion, t.ms])
    });
    c.add(
        "evaluate_design kp nan",
        Class::Err("InvalidParameter"),
        move || {
            let g = ParallelGains {
                kp: f64::NAN,
                ki: 1.0,
                kd: 0.0,
            };
            Ok(vec![
                evaluate_design(&plant(), &g, &OptimalOptions::default())?.ms,
            ])
        },
    );
    c.add(
        "sweep discrete plant",
        Class::Err("WrongTimeDomain"),
        || {
            let g = TransferFunction::new_discrete(&[1.0], &[1.0, -0.5], 0.1)?;
            DesignSweep::new(&g, SweepOptions::default()).map(|_| vec![])
        },
    );
    c.add("sweep biproper plant", Class::Err("Improper"), || {
        let g = TransferFunction::new(&[1.0, 0.0], &[1.0, 1.0])?;
        DesignSweep::new(&g, SweepOptions::default()).map(|_| vec![])
    });
    c.add("sweep one sample", Class::Err("InvalidParameter"), || {
        DesignSweep::new(
            &lag(),
            SweepOptions {
                samples: 1,
                ..SweepOptions::default()
            },
        )
        .map(|_| vec![])
    });
    c.add("sweep samples usize::MAX", Class::Err("TooLarge"), || {
        DesignSweep::new(
            &lag(),
            SweepOptions {
                samples: usize::MAX,
                ..SweepOptions::default()
            },
        )
        .map(|_| vec![])
    });
    c.add(
        "sweep wrong buffer",
        Class::Err("DimensionMismatch"),
        || {
            let s = DesignSweep::new(&lag(), SweepOptions::default())?;
            let d = PidDesign {
                gains: ParallelGains {
                    kp: 1.0,
                    ki: 0.0,
                    kd: 0.0,
                },
                filter_time_constant: 0.0,
            };
            let mut y = vec![0.0; 3];
            s.step_response_into(&d, &mut y)?;
            Ok(y)
        },
    );
    c.add(
        "sweep Kd/Tf overflows (was 2^31 squarings)",
        Class::Err("SignalOverflow"),
        || {
            let s = DesignSweep::new(&lag(), SweepOptions::default())?;
            let d = PidDesign {
                gains: ParallelGains {
                    kp: 1.0,
                    ki: 1.0,
                    kd: f64::MAX,
                },
                filter_time_constant: 1e-3,
            };
            let mut y = vec![0.0; s.time().len()];
            s.step_response_into(&d, &mut y)?;
            Ok(y)
        },
    );
    for kp in [1e-6, 1.0, 1e4, 1e8, 1e12] {
        c.add(
            format!("sweep Ms >= 1 at kp {kp:e}"),
            Within(1.0, 1e6),
            move || {
                let s = DesignSweep::new(&lag(), SweepOptions::default())?;
                let d = PidDesign {
                    gains: ParallelGains {
                        kp,
                        ki: 0.1,
                        kd: 0.0,
                    },
                    filter_time_constant: 0.0,
                };
                Ok(vec![s.evaluate(&[d])[0].ms.unwrap_or(f64::NAN)])
            },
        );
    }
    let record = || {
        let t = grid(400, 0.05);
        let y = DelayedTransferFunction::fopdt(2.0, 1.0, 3.0)
            .unwrap()
            .step_response(&t)
            .unwrap()
            .output(0);
        (t, y)
    };
    c.add("step test empty", Class::Err("EmptyInput"), || {
        StepTest::new(&[], &[], 1.0).map(|s| vec![s.input_step()])
    });
    c.add(
        "step test length mismatch",
        Class::Err("DimensionMismatch"),
        || StepTest::new(&[0.0, 1.0], &[0.0], 1.0).map(|s| vec![s.input_step()]),
    );
    c.add("step test nan output", Class::Err("NonFinite"), move || {
        let (t, mut y) = record();
        y[10] = f64::NAN;
        StepTest::new(&t, &y, 1.0).map(|s| vec![s.input_step()])
    });
    c.add(
        "step test input step 0",
        Class::Err("InvalidParameter"),
        move || {
            let (t, y) = record();
            StepTest::new(&t, &y, 0.0).map(|s| vec![s.input_step()])
        },
    );
    c.add(
        "step test decreasing time",
        Class::Err("NonIncreasingTime"),
        move || {
            let (mut t, y) = record();
            t.reverse();
            StepTest::new(&t, &y, 1.0).map(|s| vec![s.input_step()])
        },
    );
    c.add("step test two-point fopdt", Finite, move || {
        let (t, y) = record();
        let id = StepTest::new(&t, &y, 1.0)?.two_point(0.283, 0.632)?;
        Ok(vec![
            id.model.gain,
            id.model.dead_time,
            id.model.time_constant,
        ])
    });
    c.add(
        "step test flat record",
        Class::Err("MethodNotApplicable"),
        || {
            let t = grid(100, 0.1);
            let y = vec![1.0; 100];
            let id = StepTest::new(&t, &y, 1.0)?.two_point(0.283, 0.632)?;
            Ok(vec![id.model.gain])
        },
    );
    c.add("csv empty text", Class::Err("Csv"), || {
        let cols = kendali::tuning::csv::CsvColumns::by_index(0, 1, 2);
        kendali::tuning::csv::LoggedRecord::from_csv_str("", &cols).map(|_| vec![])
    });
    c.add("csv bad number", Class::Err("Csv"), || {
        let cols = kendali::tuning::csv::CsvColumns::by_index(0, 1, 2);
        kendali::tuning::csv::LoggedRecord::from_csv_str("t,u,y\n0,1,x\n1,1,2\n", &cols)
            .map(|_| vec![])
    });
}

// ---------------------------------------------------------------------------------------
// linearize

struct Scaled(f64);
impl NonlinearModel for Scaled {
    fn states(&self) -> usize {
        2
    }
    fn inputs(&self) -> usize {
        1
    }
    fn outputs(&self) -> usize {
        1
    }
    fn dynamics<T: Scalar>(&self, x: &[T], u: &[T], dx: &mut [T]) {
        let c = T::from_f64(self.0);
        dx[0] = c * x[1];
        dx[1] = c * (u[0] - x[0]);
    }
    fn output<T: Scalar>(&self, x: &[T], _u: &[T], y: &mut [T]) {
        y[0] = x[0];
    }
}

fn trim_spec() -> TrimSpec {
    TrimSpec {
        x: vec![1.0, 0.5],
        u: vec![0.0],
        free_states: vec![1],
        free_inputs: vec![0],
        ..Default::default()
    }
}

fn linearize_cases(c: &mut Corpus) {
    let tp = |p: kendali::linearize::TrimPoint| {
        let mut v = p.x.clone();
        v.extend(&p.u);
        v
    };
    c.add("trim scale 1", Finite, move || {
        Ok(tp(trim(
            &Scaled(1.0),
            &trim_spec(),
            TrimOptions::default(),
        )?))
    });
    c.add("trim scale 1e200", Finite, move || {
        Ok(tp(trim(
            &Scaled(1e200),
            &trim_spec(),
            TrimOptions::default(),
        )?))
    });
    c.add("trim scale 1e-200", Finite, move || {
        Ok(tp(trim(
            &Scaled(1e-200),
            &trim_spec(),
            TrimOptions::default(),
        )?))
    });
    c.add("trim scale nan", Class::Err("NonFinite"), move || {
        Ok(tp(trim(
            &Scaled(f64::NAN),
            &trim_spec(),
            TrimOptions::default(),
        )?))
    });
    c.add("trim scale inf", Class::Err("NonFinite"), move || {
        Ok(tp(trim(
            &Scaled(f64::INFINITY),
            &trim_spec(),
            TrimOptions::default(),
        )?))
    });
    c.add("trim scale 0 already at rest", Finite, move || {
        let mut s = trim_spec();
        s.x = vec![1.0, 0.5];
        Ok(tp(trim(
            &Scaled(0.0),
            &s,
            TrimOptions {
                residual_tolerance: 1e-300,
                ..TrimOptions::default()
            },
        )?))
    });
    c.add(
        "trim max_iterations 0",
        Class::Err("InvalidParameter"),
        move || {
            Ok(tp(trim(
                &Scaled(1.0),
                &trim_spec(),
                TrimOptions {
                    max_iterations: 0,
                    ..TrimOptions::default()
                },
            )?))
        },
    );
    c.add(
        "trim max_iterations usize::MAX",
        Class::Err("InvalidParameter"),
        move || {
            Ok(tp(trim(
                &Scaled(1.0),
                &trim_spec(),
                TrimOptions {
                    max_iterations: usize::MAX,
                    ..TrimOptions::default()
                },
            )?))
        },
    );
    c.add(
        "trim tolerance nan",
        Class::Err("InvalidParameter"),
        move || {
            Ok(tp(trim(
                &Scaled(1.0),
                &trim_spec(),
                TrimOptions {
                    residual_tolerance: f64::NAN,
                    ..TrimOptions::default()
                },
            )?))
        },
    );
    c.add(
        "trim free state out of range",
        Class::Err("IndexOutOfRange"),
        move || {
            let s = TrimSpec {
                free_states: vec![7],
                ..trim_spec()
            };
            Ok(tp(trim(&Scaled(1.0), &s, TrimOptions::default())?))
        },
    );
    c.add(
        "trim free state twice",
        Class::Err("InvalidParameter"),
        move || {
            let s = TrimSpec {
                free_states: vec![1, 1],
                free_inputs: vec![],
                ..trim_spec()
            };
            Ok(tp(trim(&Scaled(1.0), &s, TrimOptions::default())?))
        },
    );
    c.add("trim nothing free", Class::Err("EmptyInput"), move || {
        let s = TrimSpec {
            free_states: vec![],
            free_inputs: vec![],
            ..trim_spec()
        };
        Ok(tp(trim(&Scaled(1.0), &s, TrimOptions::default())?))
    });
    c.add("trim x nan", Class::Err("NonFinite"), move || {
        let s = TrimSpec {
            x: vec![f64::NAN, 0.0],
            ..trim_spec()
        };
        Ok(tp(trim(&Scaled(1.0), &s, TrimOptions::default())?))
    });
    c.add(
        "trim x wrong length",
        Class::Err("DimensionMismatch"),
        move || {
            let s = TrimSpec {
                x: vec![0.0],
                ..trim_spec()
            };
            Ok(tp(trim(&Scaled(1.0), &s, TrimOptions::default())?))
        },
    );
    c.add("linearize at nan", Class::Err("NonFinite"), || {
        let ss = linearize(&Scaled(1.0), &[f64::NAN, 0.0], &[0.0])?;
        Ok(ss.a().as_slice().to_vec())
    });
    c.add("linearize scale inf", Class::Err("NonFinite"), || {
        let ss = linearize(&Scaled(f64::INFINITY), &[1.0, 0.0], &[0.0])?;
        Ok(ss.a().as_slice().to_vec())
    });
    c.add("linearize ordinary", Finite, || {
        let ss = linearize(&Scaled(2.0), &[1.0, 0.0], &[0.0])?;
        Ok(ss.a().as_slice().to_vec())
    });
    c.add("quadrotor hover trim", Finite, move || {
        Ok(tp(Quadrotor::published().trim_hover()?))
    });
}

// ---------------------------------------------------------------------------------------
// metrics

fn metrics_cases(c: &mut Corpus) {
    let info = |s: StepInfo| vec![s.rise_time, s.overshoot, s.peak];
    let t10 = grid(200, 0.05);
    let y10: Vec<f64> = t10.iter().map(|t| 1.0 - (-2.0 * t).exp()).collect();
    let (t, y) = (t10.clone(), y10.clone());
    c.add("step info ordinary", Finite, move || {
        Ok(info(StepInfo::from_samples(
            &t,
            &y,
            StepInfoOptions::default(),
        )?))
    });
    c.add("step info empty", Class::Err("EmptyInput"), move || {
        Ok(info(StepInfo::from_samples(
            &[],
            &[],
            StepInfoOptions::default(),
        )?))
    });
    c.add(
        "step info one sample",
        Class::Err("RecordTooShort"),
        move || {
            Ok(info(StepInfo::from_samples(
                &[0.0],
                &[1.0],
                StepInfoOptions::default(),
            )?))
        },
    );
    c.add(
        "step info length mismatch",
        Class::Err("DimensionMismatch"),
        move || {
            Ok(info(StepInfo::from_samples(
                &[0.0, 1.0],
                &[1.0],
                StepInfoOptions::default(),
            )?))
        },
    );
    let (t, mut y) = (t10.clone(), y10.clone());
    y[5] = f64::NAN;
    c.add("step info nan", Class::Err("NonFinite"), move || {
        Ok(info(StepInfo::from_samples(
            &t,
            &y,
            StepInfoOptions::default(),
        )?))
    });
    let (mut t, y) = (t10.clone(), y10.clone());
    t.reverse();
    c.add(
        "step info decreasing time",
        Class::Err("NonIncreasingTime"),
        move || {
            Ok(info(StepInfo::from_samples(
                &t,
                &y,
                StepInfoOptions::default(),
            )?))
        },
    );
    let (t, y) = (t10.clone(), y10.clone());
    c.add(
        "step info band 2",
        Class::Err("InvalidParameter"),
        move || {
            let o = StepInfoOptions {
                settling_band: 2.0,
                ..StepInfoOptions::default()
            };
            Ok(info(StepInfo::from_samples(&t, &y, o)?))
        },
    );
    let t = t10.clone();
    c.add(
        "step info still moving",
        Class::Err("NoSteadyState"),
        move || {
            let y: Vec<f64> = t.iter().map(|t| t * t).collect();
            Ok(info(StepInfo::from_samples(
                &t,
                &y,
                StepInfoOptions::default(),
            )?))
        },
    );
    let t = t10.clone();
    c.add("step info 1e300 response", Finite, move || {
        let y: Vec<f64> = t.iter().map(|t| 1e300 * (1.0 - (-2.0 * t).exp())).collect();
        Ok(info(StepInfo::from_samples(
            &t,
            &y,
            StepInfoOptions::default(),
        )?))
    });
    let t = t10.clone();
    c.add(
        "noisy step info 5 samples",
        Class::Err("RecordTooShort"),
        move || {
            Ok(info(StepInfo::from_noisy_samples(
                &t[..5],
                &[0.0; 5],
                StepInfoOptions::default(),
            )?))
        },
    );
    c.add(
        "step info unstable tf",
        Class::Err("NoSteadyState"),
        move || {
            Ok(info(StepInfo::from_transfer_function(
                &unstable(),
                StepInfoOptions::default(),
            )?))
        },
    );
    c.add(
        "step info integrator tf",
        Class::Err("NoSteadyState"),
        move || {
            let g = TransferFunction::new(&[1.0], &[1.0, 0.0])?;
            Ok(info(StepInfo::from_transfer_function(
                &g,
                StepInfoOptions::default(),
            )?))
        },
    );
    c.add(
        "step info state space output out of range",
        Class::Err("IndexOutOfRange"),
        move || {
            let ss = lag().to_state_space()?;
            Ok(info(StepInfo::from_state_space(
                &ss,
                0,
                5,
                StepInfoOptions::default(),
            )?))
        },
    );
    let ic = |c: IntegralCriteria| vec![c.iae, c.ise, c.itae, c.itse];
    c.add("criteria empty", Class::Err("EmptyInput"), move || {
        Ok(ic(IntegralCriteria::new(&[], &[])?))
    });
    c.add(
        "criteria one sample",
        Class::Err("RecordTooShort"),
        move || Ok(ic(IntegralCriteria::new(&[0.0], &[1.0])?)),
    );
    c.add("criteria nan", Class::Err("NonFinite"), move || {
        Ok(ic(IntegralCriteria::new(&[0.0, 1.0], &[1.0, f64::NAN])?))
    });
    c.add(
        "criteria e 1e200 overflows",
        Class::Err("SignalOverflow"),
        move || Ok(ic(IntegralCriteria::new(&[0.0, 1.0], &[1e200, 1e200])?)),
    );
    c.add(
        "criteria t 1e300",
        Class::Err("SignalOverflow"),
        move || Ok(ic(IntegralCriteria::new(&[0.0, 1e300], &[1e10, 1e10])?)),
    );
    c.add("criteria subnormal", Finite, move || {
        Ok(ic(IntegralCriteria::new(
            &[0.0, 1.0, 2.0],
            &[5e-324, -5e-324, 0.0],
        )?))
    });
}

// ---------------------------------------------------------------------------------------
// plants

fn plants_cases(c: &mut Corpus) {
    for (name, v) in [
        ("nan", f64::NAN),
        ("0", 0.0),
        ("-1", -1.0),
        ("+inf", f64::INFINITY),
    ] {
        c.add(
            format!("dc motor inertia {name}"),
            Class::Err("InvalidParameter"),
            move || DcMotor::new(v, 0.1, 0.01, 1.0, 0.5).map(|_| vec![]),
        );
        c.add(
            format!("beam inertia {name}"),
            Class::Err("InvalidParameter"),
            move || DualRotorBeam::new(0.5, v, 0.1, 9.81).map(|_| vec![]),
        );
        c.add(
            format!("quadrotor arm {name}"),
            Class::Err("InvalidParameter"),
            move || Quadrotor::published().with_arm_length(v).map(|_| vec![]),
        );
    }
    c.add(
        "avr amplifier gain nan",
        Class::Err("InvalidParameter"),
        || Avr::published(f64::NAN).map(|_| vec![]),
    );
    c.add("beam masses nan", Class::Err("InvalidParameter"), || {
        DualRotorBeam::published()
            .with_masses(f64::NAN, 0.1)
            .map(|_| vec![])
    });
    c.add("beam tf theta nan", Class::Err("NonFinite"), || {
        Ok(DualRotorBeam::published()
            .transfer_function(f64::NAN)?
            .den()
            .coeffs()
            .to_vec())
    });
    c.add("dc motor published tf", Finite, || {
        Ok(DcMotor::published()
            .transfer_function()?
            .den()
            .coeffs()
            .to_vec())
    });
    c.add("dc motor huge constants", Finite, || {
        Ok(DcMotor::new(1e150, 1e150, 1e150, 1e150, 1e150)?
            .transfer_function()?
            .den()
            .coeffs()
            .to_vec())
    });
}
