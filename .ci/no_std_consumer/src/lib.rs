//! A `no_std` consumer of kendali: one control step of a sampled loop with a PID, a
//! sliding-mode PID and a steady-state Kalman filter, in `f32`, without an allocator.
//!
//! The `#[panic_handler]` below proves that the standard library is not linked: with `std` in
//! the dependency graph it would clash with std's own (`duplicate lang item panic_impl`).
//! Built on the host (no embedded target is installed in CI); the same source builds for
//! e.g. `thumbv7em-none-eabihf`.
#![no_std]

use kendali::control::{
    DiscreteStateSpace, KalmanFilter, NoiseCovariances, Pid, PidOptions, SlidingPid,
    SlidingPidOptions, StandardGains,
};

/// The controllers of one loop.
pub struct Loop {
    pid: Pid<f32>,
    sliding: SlidingPid<f32>,
    filter: KalmanFilter<f32, 2, 1, 1>,
}

impl Loop {
    /// Builds the loop: a PID, a sliding-mode PID and a 2-state Kalman filter at 1 kHz.
    pub fn new() -> Result<Self, kendali::Error> {
        let options = PidOptions {
            output_min: -12.0,
            output_max: 12.0,
            ..PidOptions::default()
        };
        let pid = Pid::new(
            StandardGains {
                kp: 2.0,
                ti: 0.5,
                td: 0.05,
            },
            options,
        )?;
        let sliding = SlidingPid::new(SlidingPidOptions {
            kp: 1.0,
            ki: 5.0,
            ..SlidingPidOptions::default()
        })?;
        let h = 1e-3;
        let model = DiscreteStateSpace::new([[1.0, h], [0.0, 1.0]], [[0.0], [h]], [[1.0, 0.0]], [[0.0]])?;
        let noise = NoiseCovariances {
            process: [[1e-8, 0.0], [0.0, 1e-6]],
            measurement: [[1e-4]],
        };
        let filter = KalmanFilter::new(model, noise, [0.0, 0.0], [[1.0, 0.0], [0.0, 1.0]])?;
        Ok(Self {
            pid,
            sliding,
            filter,
        })
    }

    /// One sample: filter the measurement, then both control laws on the estimate.
    pub fn step(&mut self, setpoint: f32, measurement: f32, u_applied: f32) -> Result<f32, kendali::Error> {
        self.filter.update(&[u_applied], &[measurement])?;
        let position = self.filter.state()[0];
        self.filter.predict(&[u_applied])?;
        let u = self.pid.update(setpoint, position, 1e-3).output;
        let v = self.sliding.update(setpoint, position, 1e-3).output;
        Ok(0.5 * (u + v))
    }
}

#[panic_handler]
fn panic(_: &core::panic::PanicInfo) -> ! {
    loop {}
}
