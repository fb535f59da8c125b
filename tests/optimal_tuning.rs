//! Integration tests of optimisation-based tuning and design sweeps.

use kendali::control::ParallelGains;
use kendali::delay::DelayedTransferFunction;
use kendali::tuning::{
    amigo, evaluate_design, optimal_pid, ziegler_nichols_open_loop, ControllerType, Criterion,
    DesignSweep, Excitation, FopdtParameters, OptimalOptions, PidDesign, SweepOptions,
};
use kendali::{StepInfo, StepInfoOptions, TransferFunction};
use num_complex::Complex64;

/// Ms on an independent fine grid (20 000 log points over 1e-3..1e3 rad/s), not the
/// optimiser's routine.
fn ms_fine(plant: &DelayedTransferFunction, g: &ParallelGains<f64>, tf: f64) -> f64 {
    (0..20_000)
        .map(|k| {
            let w = 10f64.powf(-3.0 + 6.0 * k as f64 / 19_999.0);
            let s = Complex64::new(0.0, w);
            let mut c = Complex64::new(g.kp, 0.0) + g.ki / s;
            if g.kd != 0.0 {
                c += g.kd * s / (tf * s + 1.0);
            }
            1.0 / (1.0 + c * plant.freq_response(w)).norm()
        })
        .fold(0.0, f64::max)
}

/// FOPDT K = T = L = 1 (τ = 0.5). Optimum under Ms ≤ 1.4, measured:
/// PI load-IAE Kp 0.366, Ki 0.373 (IAE 2.68); AMIGO PI (Kp = Ki = 0.25, Ms 1.25) gives 4.00;
/// ZN PI (0.9, 0.27, Ms 1.79) 3.70. AMIGO approximates MIGO (max Ki s.t. Ms ≤ 1.4) with a
/// margin, so its Ms here is 1.25 and its Ki lower; no published MIGO value for this exact
/// plant was checked (left undone).
#[test]
fn optimal_pi_beats_rules_and_respects_ms() {
    let plant = DelayedTransferFunction::fopdt(1.0, 1.0, 1.0).unwrap();
    let m = FopdtParameters {
        gain: 1.0,
        dead_time: 1.0,
        time_constant: 1.0,
    };
    let o = OptimalOptions {
        controller: ControllerType::Pi,
        excitation: Excitation::LoadDisturbance,
        ..OptimalOptions::default()
    };
    let best = optimal_pid(&plant, &o).unwrap();
    assert!(ms_fine(&plant, &best.gains, 0.0) <= 1.4 + 1e-6, "{best:?}");
    assert!(
        (best.gains.kp - 0.366).abs() < 0.02 && (best.gains.ki - 0.373).abs() < 0.02,
        "{best:?}"
    );
    for rule in [
        amigo(ControllerType::Pi, &m).unwrap(),
        ziegler_nichols_open_loop(ControllerType::Pi, &m).unwrap(),
    ] {
        let e = evaluate_design(&plant, &rule.to_parallel(), &o).unwrap();
        assert!(
            best.criterion < e.criterion,
            "{}: {} vs {}",
            rule.rule(),
            best.criterion,
            e.criterion
        );
    }
}

/// PID, set-point ITAE, Ms ≤ 1.4: measured Kp 0.62, Ki 0.53, Kd 0.19 (ITAE 2.71) against
/// AMIGO's 2.79 (Ms 1.44) and ZN's 5.08 (Ms 3.17).
#[test]
fn optimal_pid_itae_set_point() {
    let plant = DelayedTransferFunction::fopdt(1.0, 1.0, 1.0).unwrap();
    let m = FopdtParameters {
        gain: 1.0,
        dead_time: 1.0,
        time_constant: 1.0,
    };
    let o = OptimalOptions {
        criterion: Criterion::Itae,
        ..OptimalOptions::default()
    };
    let best = optimal_pid(&plant, &o).unwrap();
    assert!(
        ms_fine(&plant, &best.gains, best.filter_time_constant) <= 1.4 + 1e-6,
        "{best:?}"
    );
    for rule in [
        amigo(ControllerType::Pid, &m).unwrap(),
        ziegler_nichols_open_loop(ControllerType::Pid, &m).unwrap(),
    ] {
        let e = evaluate_design(&plant, &rule.to_parallel(), &o).unwrap();
        assert!(
            best.criterion < e.criterion,
            "{}: {} vs {}",
            rule.rule(),
            best.criterion,
            e.criterion
        );
    }
}

/// A rational plant (no delay): 1/(s + 1)³, PI, set-point IAE, Ms ≤ 1.6.
#[test]
fn optimal_pi_on_rational_plant() {
    let g = TransferFunction::new(&[1.0], &[1.0, 3.0, 3.0, 1.0]).unwrap();
    let plant = DelayedTransferFunction::new(g, 0.0).unwrap();
    let o = OptimalOptions {
        controller: ControllerType::Pi,
        ms_limit: 1.6,
        max_evaluations: 600,
        ..OptimalOptions::default()
    };
    let best = optimal_pid(&plant, &o).unwrap();
    assert!(ms_fine(&plant, &best.gains, 0.0) <= 1.6 + 1e-6, "{best:?}");
    assert!(best.gains.kp > 0.3 && best.gains.kp < 3.0, "{best:?}");
}

/// The sweep's direct closed-loop state space agrees with the general transfer-function path.
#[test]
fn sweep_matches_the_transfer_function_path() {
    let motor = TransferFunction::new(&[0.01], &[0.005, 0.06, 0.1001]).unwrap();
    let sweep = DesignSweep::new(&motor, SweepOptions::default()).unwrap();
    let designs: Vec<PidDesign> = [
        (20.1951, 164.188, 0.621),
        (10.2734, 36.9546, 0.714),
        (6.6357, 12.8412, 0.8573),
        (5.0, 10.0, 0.0),
    ]
    .iter()
    .map(|&(kp, ki, kd)| PidDesign {
        gains: ParallelGains { kp, ki, kd },
        filter_time_constant: if kd > 0.0 { kd / (10.0 * kp) } else { 0.0 },
    })
    .collect();
    let out = sweep.evaluate(&designs);
    for (d, m) in designs.iter().zip(&out) {
        let tf = d.filter_time_constant;
        let c = if d.gains.kd > 0.0 {
            TransferFunction::new(
                &[
                    d.gains.kp * tf + d.gains.kd,
                    d.gains.kp + d.gains.ki * tf,
                    d.gains.ki,
                ],
                &[tf, 1.0, 0.0],
            )
            .unwrap()
        } else {
            TransferFunction::new(&[d.gains.kp, d.gains.ki], &[1.0, 0.0]).unwrap()
        };
        let cl = c.try_mul(&motor).unwrap().feedback_unity().unwrap();
        let y = cl.step_response(sweep.time()).unwrap().output(0);
        let info = StepInfo::from_samples(
            sweep.time(),
            &y,
            StepInfoOptions {
                y_final: Some(1.0),
                ..Default::default()
            },
        )
        .unwrap();
        let s = m.step.as_ref().unwrap();
        assert!(
            (s.overshoot - info.overshoot).abs() < 1e-6,
            "{s:?} vs {info:?}"
        );
        assert!((s.settling_time.unwrap() - info.settling_time.unwrap()).abs() < 1e-6);
        assert!((s.rise_time - info.rise_time).abs() < 1e-6);
        let plant = DelayedTransferFunction::new(motor.clone(), 0.0).unwrap();
        let ms = ms_fine(&plant, &d.gains, tf);
        let m_ms = m.ms.unwrap();
        assert!((m_ms - ms).abs() < 1e-3 * ms, "{m_ms} vs {ms}");
        assert!(m.iae.unwrap() > 0.0);
    }
}

#[cfg(feature = "parallel")]
#[test]
fn parallel_sweep_equals_serial() {
    let motor = TransferFunction::new(&[0.01], &[0.005, 0.06, 0.1001]).unwrap();
    let sweep = DesignSweep::new(&motor, SweepOptions::default()).unwrap();
    let designs: Vec<PidDesign> = (1..50)
        .map(|k| PidDesign {
            gains: ParallelGains {
                kp: k as f64,
                ki: 2.0 * k as f64,
                kd: 0.1,
            },
            filter_time_constant: 0.01,
        })
        .collect();
    assert_eq!(sweep.evaluate(&designs), sweep.evaluate_parallel(&designs));
}
