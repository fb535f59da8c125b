//! Tuning: identify an FOPDT model from a step test of a third-order plant with dead time,
//! tune PID/PI controllers from it with the classic rules (ZN, CHR, AMIGO, SIMC) and from Ku/Tu,
//! then optimise IAE under Ms ≤ 1.4; every design is evaluated on the true plant.
//!
//! Run: `cargo run --release --example tuning`

use kendali::delay::DelayedTransferFunction;
use kendali::tuning::{amigo, chien_hrones_reswick, simc_pi, ziegler_nichols_closed_loop};
use kendali::tuning::{
    evaluate_design, optimal_pid, ultimate_from_model, ziegler_nichols_open_loop,
};
use kendali::tuning::{
    ChrOvershoot, ChrResponse, ControllerType, OptimalOptions, StepTest, Tuning,
};
use kendali::{Polynomial, TransferFunction};

fn main() -> Result<(), kendali::Error> {
    // True plant 2 e^(−0.3 s) / ((s + 1)(0.5 s + 1)(0.2 s + 1)), time in seconds.
    let den = Polynomial::from_real_roots(&[-1.0, -2.0, -5.0])?.scale(0.1);
    let plant = DelayedTransferFunction::new(
        TransferFunction::from_polynomials(Polynomial::constant(2.0), den, None)?,
        0.3,
    )?;
    let t: Vec<f64> = (0..=1500).map(|k| k as f64 * 0.01).collect();
    let y = plant.step_response(&t)?.output(0); // a unit input step at t = 0, 10 ms samples
    let test = StepTest::new(&t, &y, 1.0)?;
    println!("step test of 2 e^(-0.3s)/((s+1)(0.5s+1)(0.2s+1)), 0…15 s; FOPDT K e^(-Ls)/(Ts+1):");
    for id in [test.inflection_tangent()?, test.smith()?, test.area()?] {
        let m = id.model;
        println!(
            "  {:<33} K = {:.4}, L = {:.4} s, T = {:.4} s",
            id.method, m.gain, m.dead_time, m.time_constant
        );
    }
    let model = test.smith()?.model;

    // Rules on the Smith model (and ZN closed loop on Ku, Tu of the model), scored on the plant.
    let ultimate = ultimate_from_model(&model.to_model()?)?;
    println!(
        "model Ku = {:.4}, Tu = {:.4} s\n",
        ultimate.ultimate_gain, ultimate.ultimate_period
    );
    let opts = OptimalOptions::default(); // IAE of a set-point step, derivative filter Td/10
    let pid = ControllerType::Pid;
    let rules: Vec<Tuning> = vec![
        ziegler_nichols_open_loop(pid, &model)?,
        ziegler_nichols_closed_loop(pid, &ultimate)?,
        chien_hrones_reswick(pid, ChrResponse::SetPoint, ChrOvershoot::Zero, &model)?,
        amigo(pid, &model)?,
        simc_pi(&model, None)?,
    ];
    println!(
        "rule                                             Kp      Ti (s)  Td (s)   IAE (s)  Ms"
    );
    for r in &rules {
        let e = evaluate_design(&plant, &r.to_parallel(), &opts)?;
        println!(
            "{:<47} {:6.3}  {:6.3}  {:6.3}  {:7.4}  {:.3}",
            r.rule(),
            r.kp(),
            r.ti(),
            r.td(),
            e.criterion,
            e.ms
        );
    }

    // Optimisation on the identified model, then scored on the true plant.
    let best = optimal_pid(&model.to_model()?, &opts)?;
    let g = best.gains;
    let on_plant = evaluate_design(&plant, &g, &opts)?;
    let (ti, td) = (g.kp / g.ki, g.kd / g.kp);
    println!(
        "{:<47} {:6.3}  {:6.3}  {:6.3}  {:7.4}  {:.3}",
        "IAE-optimal PID, Ms ≤ 1.4 (on the model)", g.kp, ti, td, on_plant.criterion, on_plant.ms
    );
    println!(
        "  on the model itself: IAE {:.4} s, Ms {:.3}, {} evaluations",
        best.criterion, best.ms, best.evaluations
    );
    Ok(())
}
