//! Feature `serde`: round trips of every serialisable type through JSON, and invalid JSON
//! rejected by the checked constructors (run with `cargo test --features serde --test serde`).
#![cfg(feature = "serde")]

use kendali::control::{
    AntiWindup, DerivativeFilter, Gains, ParallelGains, Pid, PidDiscretization, PidOptions,
    SeriesGains, SlidingMode, SlidingModeOptions, SlidingPid, SlidingPidOptions, StandardGains,
    SwitchingFunction,
};
use kendali::frequency::{all_margins, margins};
use kendali::tuning::{
    chien_hrones_reswick, simc_pi, ziegler_nichols_closed_loop, ChrOvershoot, ChrResponse,
    ControllerType, FopdtParameters, UltimateParameters,
};
use kendali::{
    DelayedTransferFunction, Polynomial, StateSpace, StepInfo, StepInfoOptions, TransferFunction,
    Tuning, Zpk,
};
use nalgebra::dmatrix;
use num_complex::Complex64;
use serde::{de::DeserializeOwned, Serialize};

fn round_trip<T: Serialize + DeserializeOwned + PartialEq + std::fmt::Debug>(value: &T) -> String {
    let text = serde_json::to_string(value).unwrap();
    let back: T = serde_json::from_str(&text).unwrap();
    assert_eq!(&back, value, "{text}");
    text
}

fn error_of<T: DeserializeOwned + std::fmt::Debug>(text: &str) -> String {
    serde_json::from_str::<T>(text)
        .expect_err("invalid JSON must not deserialise")
        .to_string()
}

#[test]
fn models_round_trip() {
    let p = Polynomial::new(&[1.0, -2.5, 0.125]).unwrap();
    assert_eq!(round_trip(&p), "[1.0,-2.5,0.125]");
    let g = TransferFunction::new(&[2.0, 1.0], &[3.0, 1.0, 0.2]).unwrap();
    round_trip(&g);
    let gd = TransferFunction::new_discrete(&[0.5], &[1.0, -0.5], 0.1).unwrap();
    assert!(round_trip(&gd).contains("\"sample_time\":0.1"));
    let ss = StateSpace::new(
        dmatrix![0.0, 1.0; -2.0, -3.0],
        dmatrix![0.0, 1.0; 1.0, 0.0],
        dmatrix![1.0, 0.0],
        dmatrix![0.0, 0.5],
    )
    .unwrap();
    let text = round_trip(&ss);
    assert!(
        text.contains(r#""b":{"rows":2,"cols":2,"data":[0.0,1.0,1.0,0.0]}"#),
        "{text}"
    );
    // a static gain: no states, but the input and output counts survive
    let gain = StateSpace::new(
        nalgebra::DMatrix::zeros(0, 0),
        nalgebra::DMatrix::zeros(0, 3),
        nalgebra::DMatrix::zeros(2, 0),
        nalgebra::DMatrix::from_element(2, 3, 1.5),
    )
    .unwrap();
    let back: StateSpace = serde_json::from_str(&round_trip(&gain)).unwrap();
    assert_eq!((back.inputs(), back.outputs()), (3, 2));
    round_trip(&ss.c2d(0.01, kendali::Discretization::Zoh).unwrap());
    round_trip(&DelayedTransferFunction::fopdt(2.0, 0.3, 1.5).unwrap());
    let z = Zpk::new(
        vec![Complex64::new(-1.0, 0.0)],
        vec![Complex64::new(-1.0, 2.0), Complex64::new(-1.0, -2.0)],
        4.0,
        None,
    )
    .unwrap();
    round_trip(&z);
}

#[test]
fn json_that_breaks_an_invariant_is_a_serde_error_not_an_invalid_model() {
    // zero denominator
    let e = error_of::<TransferFunction>(r#"{"num":[1.0],"den":[0.0,0.0]}"#);
    assert!(e.contains("zero polynomial"), "{e}");
    // empty numerator, bad sample time, unknown field
    assert!(error_of::<TransferFunction>(r#"{"num":[],"den":[1.0]}"#).contains("empty"));
    let e = error_of::<TransferFunction>(r#"{"num":[1.0],"den":[1.0,1.0],"sample_time":-0.1}"#);
    assert!(e.contains("sample"), "{e}");
    assert!(error_of::<TransferFunction>(r#"{"num":[1.0],"den":[1.0],"gain":2}"#).contains("gain"));
    assert!(error_of::<Polynomial>("[]").contains("empty"));
    // mismatched dimensions: C has 3 columns for 2 states
    let e = error_of::<StateSpace>(
        r#"{"a":{"rows":2,"cols":2,"data":[0,1,-2,-3]},"b":{"rows":2,"cols":1,"data":[0,1]},
            "c":{"rows":1,"cols":3,"data":[1,0,0]},"d":{"rows":1,"cols":1,"data":[0]}}"#,
    );
    assert!(e.contains("expected"), "{e}");
    // a matrix whose data does not fill rows × cols
    let e = error_of::<StateSpace>(
        r#"{"a":{"rows":2,"cols":2,"data":[0,1,-2]},"b":{"rows":2,"cols":1,"data":[0,1]},
            "c":{"rows":1,"cols":2,"data":[1,0]},"d":{"rows":1,"cols":1,"data":[0]}}"#,
    );
    assert!(e.contains("matrix A"), "{e}");
    // rows × cols overflowing usize is refused before anything is allocated
    let e = error_of::<StateSpace>(
        r#"{"a":{"rows":18446744073709551615,"cols":2,"data":[]},"b":{"rows":0,"cols":0,"data":[]},
            "c":{"rows":0,"cols":0,"data":[]},"d":{"rows":0,"cols":0,"data":[]}}"#,
    );
    assert!(e.contains("matrix A"), "{e}");
    // a negative delay, and complex zeros without their conjugates
    let e =
        error_of::<DelayedTransferFunction>(r#"{"tf":{"num":[1.0],"den":[1.0,1.0]},"delay":-1.0}"#);
    assert!(e.contains("delay"), "{e}");
    assert!(!error_of::<Zpk>(r#"{"zeros":[[-1.0,1.0]],"poles":[],"gain":1.0}"#).is_empty());
}

#[test]
fn controllers_round_trip_and_bad_options_are_refused() {
    for gains in [
        Gains::Parallel(ParallelGains {
            kp: 1.0,
            ki: 2.0,
            kd: 0.1,
        }),
        Gains::Standard(StandardGains {
            kp: 1.0,
            ti: f64::INFINITY,
            td: 0.0,
        }),
        Gains::Series(SeriesGains {
            kp: 1.0,
            ti: 2.0,
            td: 0.5,
        }),
    ] {
        round_trip(&gains);
    }
    let options = PidOptions {
        derivative_filter: DerivativeFilter::TimeConstant(0.02),
        anti_windup: AntiWindup::BackCalculation { tracking_time: 0.3 },
        discretization: PidDiscretization::Tustin,
        output_min: -5.0,
        ..PidOptions::default()
    };
    let text = round_trip(&options);
    assert!(text.contains(r#""output_max":"inf""#), "{text}");
    let pid = Pid::new(
        StandardGains {
            kp: 2.0,
            ti: 1.0,
            td: 0.2,
        },
        options,
    )
    .unwrap();
    round_trip(&pid);
    // an f32 controller too
    let pid32 = Pid::new(
        ParallelGains {
            kp: 2.0f32,
            ki: 1.0,
            kd: 0.0,
        },
        PidOptions::default(),
    )
    .unwrap();
    round_trip(&pid32);
    // limits the wrong way round in a saved controller are refused by Pid::new
    let saved = serde_json::to_string(&pid).unwrap();
    let e = error_of::<Pid<f64>>(&text_with(
        &saved,
        r#""output_max":"inf""#,
        r#""output_max":-50.0"#,
    ));
    assert!(e.contains("output"), "{e}");
    let sm = SlidingMode::new(SlidingModeOptions {
        switching: SwitchingFunction::Tanh {
            boundary_layer: 0.1,
        },
        ..SlidingModeOptions::default()
    })
    .unwrap();
    round_trip(&sm);
    let sp = SlidingPid::new(SlidingPidOptions {
        kp: 2.0,
        ki: 3.0,
        ..SlidingPidOptions::default()
    })
    .unwrap();
    let text = round_trip(&sp);
    let bad = text_with(
        &text,
        "\"Sign\"",
        r#"{"Saturation":{"boundary_layer":-1.0}}"#,
    );
    let e = error_of::<SlidingPid<f64>>(&bad);
    assert!(e.contains("boundary_layer"), "{e}");
}

fn text_with(text: &str, from: &str, to: &str) -> String {
    assert!(text.contains(from), "{text}");
    text.replace(from, to)
}

#[test]
fn tunings_round_trip_and_unknown_rules_are_refused() {
    let fopdt = FopdtParameters {
        gain: 1.5,
        dead_time: 0.3,
        time_constant: 2.0,
    };
    let tunings: Vec<Tuning> = vec![
        ziegler_nichols_closed_loop(
            ControllerType::P,
            &UltimateParameters {
                ultimate_gain: 4.0,
                ultimate_period: 1.0,
            },
        )
        .unwrap(),
        chien_hrones_reswick(
            ControllerType::Pid,
            ChrResponse::LoadDisturbance,
            ChrOvershoot::Twenty,
            &fopdt,
        )
        .unwrap(),
        simc_pi(&fopdt, Some(0.5)).unwrap(),
    ];
    for t in &tunings {
        let text = round_trip(t);
        let back: Tuning = serde_json::from_str(&text).unwrap();
        assert_eq!((back.rule(), back.source()), (t.rule(), t.source()));
    }
    let text = serde_json::to_string(&tunings[1]).unwrap();
    let e = error_of::<Tuning>(&text_with(&text, "Chien-Hrones-Reswick", "Someone else"));
    assert!(e.contains("Someone else"), "{e}");
    let e = error_of::<Tuning>(&text_with(&text, r#""kp":"#, r#""kp":0.0,"x":"#));
    assert!(!e.is_empty());
    // a P controller's Ti = ∞ survives JSON
    assert!(round_trip(&tunings[0]).contains(r#""ti":"inf""#));
}

#[test]
fn metrics_and_margins_round_trip() {
    let g = TransferFunction::new(&[1.0], &[1.0, 0.8, 1.0]).unwrap();
    let info = StepInfo::from_transfer_function(&g, StepInfoOptions::default()).unwrap();
    round_trip(&info);
    round_trip(&StepInfoOptions::default());
    let l = TransferFunction::new(&[4.0], &[1.0, 3.0, 3.0, 1.0]).unwrap();
    round_trip(&margins(&l).unwrap());
    round_trip(&all_margins(&l).unwrap());
    // no crossings at all: infinite margins survive JSON as "inf"
    let m = margins(&TransferFunction::new(&[0.1], &[1.0, 1.0]).unwrap()).unwrap();
    assert!(m.gain_margin.is_infinite());
    assert!(round_trip(&m).contains(r#""gain_margin":"inf""#));
}

#[test]
fn every_rule_on_other_models_round_trips() {
    use kendali::tuning::{
        amigo, cohen_coon, imc, simc_pi_integrating, simc_pid, simc_pid_integrating, tyreus_luyben,
        ziegler_nichols_open_loop, ziegler_nichols_open_loop_without_gain, IntegratorLagParameters,
        IpdtParameters, SopdtParameters,
    };
    // models unlike the ones the rule lookup runs on: the name, not the numbers, is matched
    let fopdt = FopdtParameters {
        gain: 0.3,
        dead_time: 1.7,
        time_constant: 0.9,
    };
    let ultimate = UltimateParameters {
        ultimate_gain: 12.0,
        ultimate_period: 0.4,
    };
    let mut tunings = Vec::new();
    for c in [ControllerType::P, ControllerType::Pi, ControllerType::Pid] {
        tunings.extend(ziegler_nichols_open_loop(c, &fopdt));
        tunings.extend(ziegler_nichols_open_loop_without_gain(c, 1.7, 0.9));
        tunings.extend(cohen_coon(c, &fopdt));
        tunings.extend(amigo(c, &fopdt));
        tunings.extend(imc(c, &fopdt, 0.5));
        tunings.extend(tyreus_luyben(c, &ultimate));
    }
    let sopdt = SopdtParameters {
        gain: 2.0,
        dead_time: 0.1,
        time_constant: 5.0,
        second_time_constant: 0.7,
    };
    tunings.extend(simc_pid(&sopdt, Some(0.3)));
    tunings.extend(simc_pi_integrating(
        &IpdtParameters {
            velocity_gain: 0.2,
            dead_time: 2.0,
        },
        None,
    ));
    tunings.extend(simc_pid_integrating(
        &IntegratorLagParameters {
            velocity_gain: 0.2,
            dead_time: 2.0,
            time_constant: 4.0,
        },
        None,
    ));
    assert!(tunings.len() >= 14, "{}", tunings.len());
    for t in &tunings {
        round_trip(t);
    }
}
