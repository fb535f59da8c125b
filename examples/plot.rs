//! SVG charts (feature `plot`, on by default): Bode and Nyquist plots of a PID loop on the
//! DC motor, the root locus of K/(s(s+1)(s+2)), a pole-zero map of the closed loop and step
//! responses, written to `target/examples-plot/` (under `$CARGO_TARGET_DIR` when that is set).
//!
//! Run: `cargo run --release --example plot`

use std::error::Error;
use std::path::{Path, PathBuf};

use kendali::control::{ParallelGains, Pid, PidOptions};
use kendali::frequency::logspace;
use kendali::plants::DcMotor;
use kendali::plot::{
    bode_svg_with, nyquist_svg_with, pole_zero_svg_with, root_locus_svg_with, sigma_svg_with,
    step_responses_svg_with, PlotOptions,
};
use kendali::response::linspace;
use kendali::stability::{root_locus, RootLocusOptions};
use kendali::{StepInfoOptions, TransferFunction};

fn main() -> Result<(), Box<dyn Error>> {
    let target = std::env::var_os("CARGO_TARGET_DIR")
        .map(PathBuf::from)
        .unwrap_or_else(|| Path::new(env!("CARGO_MANIFEST_DIR")).join("target"));
    let out = target.join("examples-plot");
    std::fs::create_dir_all(&out)?;

    // The loop of the quickstart: PID (Tf = Td/10) on the study-4 DC motor.
    let motor = DcMotor::published().transfer_function()?;
    let gains = ParallelGains {
        kp: 100.0,
        ki: 200.0,
        kd: 10.0,
    };
    let c = Pid::new(gains, PidOptions::default())?.to_transfer_function()?;
    let l = &c * &motor;
    let closed = l.feedback_unity()?;
    let omega = logspace(-2.0, 3.0, 400)?; // rad/s
    let cubic = TransferFunction::new(&[1.0], &[1.0, 3.0, 2.0, 0.0])?;
    // Up to K = 30, five times Ku = 6, so the axis crossing at ±j√2 is in view.
    let locus = root_locus(
        &cubic,
        &RootLocusOptions {
            k_max: Some(30.0),
            ..Default::default()
        },
    )?;

    let t = linspace(0.0, 3.0, 601)?; // s
    let y_open = motor.step_response(&t)?.output(0);
    let y_closed = closed.step_response(&t)?.output(0);
    let y_open_scaled: Vec<f64> = y_open.iter().map(|v| v / motor.dc_gain()).collect();
    let series: [(&str, &[f64], &[f64]); 2] = [
        ("motor, normalised to its dc gain", &t, &y_open_scaled),
        ("PID closed loop", &t, &y_closed),
    ];

    // A 2×2 MIMO model (two lightly coupled modes): its singular values over frequency.
    let mimo = kendali::StateSpace::new(
        nalgebra::dmatrix![-0.5, 4.0, 0.0; -4.0, -0.5, 0.0; 0.0, 0.0, -2.0],
        nalgebra::dmatrix![1.0, 0.0; 0.0, 0.5; 1.0, 1.0],
        nalgebra::dmatrix![1.0, 0.0, 1.0; 0.0, 1.0, -1.0],
        nalgebra::dmatrix![0.0, 0.0; 0.0, 0.1],
    )?;
    let titled = |t: &str| PlotOptions::new().title(t);
    let charts = [
        (
            "bode.svg",
            bode_svg_with(
                &l,
                &omega,
                &titled("Bode diagram: PID and DC motor, open loop"),
            )?,
        ),
        (
            "nyquist.svg",
            nyquist_svg_with(&l, &omega, &titled("Nyquist diagram: PID and DC motor"))?,
        ),
        (
            "root_locus.svg",
            root_locus_svg_with(&cubic, &locus, &titled("Root locus of K/(s(s + 1)(s + 2))"))?,
        ),
        (
            "pole_zero.svg",
            pole_zero_svg_with(&closed, &titled("Pole-zero map: PID closed loop"))?,
        ),
        (
            "step.svg",
            step_responses_svg_with(
                &series,
                StepInfoOptions::default(),
                &titled("Step responses: DC motor").y_label("Speed, normalised"),
            )?,
        ),
        (
            "sigma.svg",
            sigma_svg_with(&mimo, &omega, &titled("Singular values of a 2×2 model"))?,
        ),
    ];
    println!("writing {} charts to {}:", charts.len(), out.display());
    for (name, svg) in &charts {
        let path = out.join(name);
        std::fs::write(&path, svg)?;
        println!("  {name:<15} {:6.1} kB", svg.len() as f64 / 1e3);
    }
    println!(
        "root locus: {} branches over {} gains up to K = {:.0}",
        locus.branches().len(),
        locus.gains().len(),
        locus.gains().last().copied().unwrap_or(0.0)
    );
    Ok(())
}
