//! The public types a user moves between threads are `Send + Sync` (issue 13's audit):
//! models, controllers, options (including a `Signal::Function` closure), results.

fn send_sync<T: Send + Sync>() {}

#[test]
fn public_types_are_send_and_sync() {
    use kendali::control::{KalmanFilter, Pid, PidOptions, SlidingPid, StateFeedback};
    use kendali::delay::DelayedTransferFunction;
    use kendali::frequency::{AllMargins, Bode, Margins, MaxSensitivity, NyquistStability};
    use kendali::simulate::{Signal, SimulationOptions};
    use kendali::*;
    send_sync::<Polynomial>();
    send_sync::<TransferFunction>();
    send_sync::<TransferFunctionMatrix>();
    send_sync::<StateSpace>();
    send_sync::<Zpk>();
    send_sync::<DelayedTransferFunction>();
    send_sync::<TimeResponse>();
    send_sync::<StepInfo>();
    send_sync::<Margins>();
    send_sync::<AllMargins>();
    send_sync::<MaxSensitivity>();
    send_sync::<Bode>();
    send_sync::<NyquistStability>();
    send_sync::<Pid<f64>>();
    send_sync::<PidOptions<f32>>();
    send_sync::<SlidingPid<f64>>();
    send_sync::<StateFeedback<f64, 4, 1, 1>>();
    send_sync::<KalmanFilter<f64, 4, 1, 2>>();
    send_sync::<Signal<'static>>();
    send_sync::<SimulationOptions<'static>>();
    send_sync::<Error>();
    // the closure signal really crosses a thread
    let opts = SimulationOptions {
        setpoint: vec![Signal::function(|t| t.min(1.0))],
        ..Default::default()
    };
    let v = std::thread::spawn(move || opts.setpoint[0].value(2.0))
        .join()
        .unwrap();
    assert_eq!(v, 1.0);
}

/// The types issue 13's API half touched or added.
#[test]
fn issue_13_api_types_are_send_and_sync() {
    use kendali::control::{ParallelGains, PidDiscretization, SeriesGains, StandardGains};
    use kendali::frequency::DiskMargin;
    use kendali::linearize::{Dual, LtiModel};
    use kendali::simulate::SimulationResult;
    use kendali::tuning::{
        ControllerType, DesignEvaluation, DesignMetrics, FopdtParameters, ModelFit, OptimalTuning,
        Tuning,
    };
    send_sync::<PidDiscretization>();
    send_sync::<ParallelGains<f64>>();
    send_sync::<StandardGains<f32>>();
    send_sync::<SeriesGains<f64>>();
    send_sync::<DiskMargin>();
    send_sync::<Dual>();
    send_sync::<LtiModel>();
    send_sync::<SimulationResult<[f64; 2]>>();
    send_sync::<SimulationResult<Vec<f64>>>();
    send_sync::<ControllerType>();
    send_sync::<Tuning>();
    send_sync::<FopdtParameters>();
    send_sync::<ModelFit<FopdtParameters>>();
    send_sync::<DesignMetrics>();
    send_sync::<DesignEvaluation>();
    send_sync::<OptimalTuning>();
    // the realisation simulate makes of an LTI plant crosses threads too
    let g = kendali::TransferFunction::new(&[1.0], &[1.0, 1.0]).unwrap();
    let states = std::thread::spawn(move || {
        use kendali::simulate::Plant;
        g.realize().map(|m| kendali::NumericModel::states(&*m))
    })
    .join()
    .unwrap()
    .unwrap();
    assert_eq!(states, 1);
}
