//! From a logged step test to tuned gains: a data-logger record (CSV text with a baseline,
//! an input step at an unknown time and 1 % measurement noise) is read, the step is detected
//! from the input column, FOPDT and SOPDT models are fitted to the whole record by least
//! squares, and SIMC / AMIGO gains are computed from the fitted models.
//!
//! Run: `cargo run --example identification`

use kendali::simulate::Pcg32;
use kendali::tuning::csv::{Column, CsvColumns, LoggedRecord};
use kendali::tuning::{amigo, simc_pi, simc_pid, ControllerType, FitOptions, SopdtParameters};

fn main() -> Result<(), Box<dyn std::error::Error>> {
    // The "plant" behind the logger: 2.5·e^(−1.2 s)/((4 s + 1)(1.5 s + 1)), at rest at
    // u = 30 % valve, y = 61.0 °C; the operator steps the valve to 40 % at t = 12.3 s.
    let plant = SopdtParameters {
        gain: 2.5,
        dead_time: 1.2,
        time_constant: 4.0,
        second_time_constant: 1.5,
    }
    .to_model()?;
    let t: Vec<f64> = (0..1200).map(|k| k as f64 * 0.05).collect();
    let u: Vec<f64> = t
        .iter()
        .map(|&t| if t >= 12.3 { 40.0 } else { 30.0 })
        .collect();
    let du: Vec<f64> = u.iter().map(|v| v - 30.0).collect();
    let y = plant.forced_response(&t, &du)?.output(0);
    let mut noise = Pcg32::new(2024);
    let mut csv = String::from("# logger export\ntime_s;valve_pct;temp_C\n");
    for k in 0..t.len() {
        let temp = 61.0 + y[k] + 0.25 * noise.next_gaussian(); // 1 % of the 25 °C step
        csv += &format!("{:.2};{:.1};{:.3}\n", t[k], u[k], temp).replace('.', ",");
    }

    // 1. Read the log (semicolon-separated, decimal commas), columns by name.
    let columns = CsvColumns {
        t: Column::Name("time_s"),
        u: Column::Name("valve_pct"),
        y: Column::Name("temp_C"),
    };
    let record = LoggedRecord::from_csv_str(&csv, &columns)?;
    // 2. The step test: step time and size from the input, baseline from the samples before.
    let test = record.step_test()?;
    let ss = test.steady_state()?;
    println!(
        "step at t = {:.2} s of {:.1} %, baseline {:.3} °C, final {:.3} ± {:.3} °C, noise σ = {:.3}, settled: {}",
        test.step_time(),
        test.input_step(),
        test.initial_value(),
        ss.final_value,
        ss.final_value_std_error,
        ss.noise,
        ss.settled
    );
    // 3. Least-squares fits of the whole record.
    let opts = FitOptions::default();
    let fopdt = test.fit_fopdt(&opts)?;
    let sopdt = test.fit_sopdt(&opts)?;
    let (f, fs) = (fopdt.model, fopdt.std_errors.ok_or("FOPDT: no std errors")?);
    println!(
        "FOPDT: K = {:.4} ± {:.4}, L = {:.3} ± {:.3} s, T = {:.3} ± {:.3} s, fit {:.1} %, {} iterations",
        f.gain, fs.gain, f.dead_time, fs.dead_time, f.time_constant, fs.time_constant,
        fopdt.fit_percent, fopdt.iterations
    );
    let s = sopdt.model;
    println!(
        "SOPDT: K = {:.4}, θ = {:.3} s, τ1 = {:.3} s, τ2 = {:.3} s, fit {:.1} %, residual RMS {:.3} °C",
        s.gain, s.dead_time, s.time_constant, s.second_time_constant, sopdt.fit_percent,
        sopdt.residual_rms
    );
    println!("(true: K = 2.5, θ = 1.2 s, τ1 = 4 s, τ2 = 1.5 s)");
    // 4. Tuning rules take the fitted models directly.
    for tuning in [
        simc_pi(&f, None)?,
        amigo(ControllerType::Pid, &f)?,
        simc_pid(&s, None)?,
    ] {
        println!(
            "{:<52} Kp = {:.4}, Ti = {:.3} s, Td = {:.3} s",
            tuning.rule(),
            tuning.kp(),
            tuning.ti(),
            tuning.td()
        );
    }
    Ok(())
}
