//! The simulation loop on the fixed-size path does not touch the heap: a counting global
//! allocator sees the same number of allocations (the records and solver set-up, made before
//! the loop) for a run of 1 000 samples and one of 10 000.
//!
//! Only the measuring thread is counted (tests/alloc_counter), so other test threads cannot
//! disturb the count.

use kendali::control::{ParallelGains, Pid, PidOptions};
use kendali::integrate::Dopri5Options;
use kendali::plants::RotaryPendulum;
use kendali::simulate::{
    simulate, Actuator, Integrator, MeasurementNoise, Signal, SimulationOptions, SummedLoops,
};

mod alloc_counter;
use alloc_counter::allocations_during;

#[global_allocator]
static GLOBAL: alloc_counter::Counting = alloc_counter::Counting;

fn run(duration: f64, integrator: Integrator) {
    let p = RotaryPendulum::published();
    let pid = |kp, ki, kd| {
        Pid::new(ParallelGains { kp, ki, kd }, PidOptions::default()).expect("valid gains")
    };
    let mut c = SummedLoops::new(
        pid(0.3 * 4193.5499, 0.3 * 3673.0978, 0.3 * 332.4668),
        1,
        pid(-221.2142, -151.3717, -80.8205),
        0,
    );
    let options = SimulationOptions {
        sample_time: 1e-3,
        duration,
        output_disturbance: vec![
            Signal::Zero,
            Signal::PulseTrain {
                amplitude: 0.01,
                period: 0.5,
                width: 0.01,
                start: 0.1,
            },
        ],
        input_disturbance: vec![Signal::Steps(vec![(0.2, 0.1)])],
        actuator: Actuator {
            min: -20.0,
            max: 20.0,
            rate: 1e4,
        },
        noise: Some(MeasurementNoise {
            std_dev: vec![1e-4],
            seed: 3,
        }),
        integrator,
        ..Default::default()
    };
    let r = simulate(&p, &mut c, [0.0; 4], &options).expect("the loop is stable");
    assert!(r.x().last().expect("samples")[1].abs() < 0.1);
}

/// A PID loop on a transfer-function plant with 0.125 s of dead time (a fractional 12.5
/// samples): the delay line is allocated before the loop.
fn run_delayed(duration: f64) {
    let g = kendali::DelayedTransferFunction::new(
        kendali::TransferFunction::new(&[2.0], &[1.0, 3.0, 2.0]).expect("valid"),
        0.125,
    )
    .expect("valid delay");
    let mut pid = Pid::new(
        ParallelGains {
            kp: 1.0,
            ki: 0.5,
            kd: 0.1,
        },
        PidOptions::default(),
    )
    .expect("valid gains");
    let options = SimulationOptions {
        sample_time: 1e-3,
        duration,
        setpoint: vec![Signal::step(0.0, 1.0)],
        input_disturbance: vec![Signal::Steps(vec![(0.5, 0.1)])],
        ..Default::default()
    };
    let r = simulate(&g, &mut pid, [0.0; 2], &options).expect("the loop is stable");
    assert!(r.y(0).last().expect("samples").is_finite());
}

#[test]
fn delayed_transfer_function_loop_does_not_allocate() {
    let short = allocations_during(|| run_delayed(1.0));
    let long = allocations_during(|| run_delayed(10.0));
    println!("delayed TF: {short} allocations for 1 000 samples, {long} for 10 000");
    assert_eq!(short, long, "allocations inside the loop");
}

#[test]
fn simulation_loop_does_not_allocate() {
    let dopri = || {
        Integrator::Dopri5(Dopri5Options {
            rtol: 1e-8.into(),
            atol: 1e-10.into(),
            ..Default::default()
        })
    };
    for (label, make) in [
        (
            "RK4",
            &(|| Integrator::Rk4 { substeps: 2 }) as &dyn Fn() -> Integrator,
        ),
        ("Dopri5", &dopri),
    ] {
        let short = allocations_during(|| run(1.0, make()));
        let long = allocations_during(|| run(10.0, make()));
        println!("{label}: {short} allocations for 1 000 samples, {long} for 10 000");
        assert_eq!(short, long, "{label}: allocations inside the loop");
    }
}
