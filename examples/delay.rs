//! Dead time: an FOPDT plant e^(−s)/(2s + 1) simulated exactly (ZOH input, fractional delay)
//! against rational Padé approximations of orders 1, 2, 3 and 6 — step-response error, the
//! non-minimum-phase undershoot, and the phase error at three frequencies.
//!
//! Run: `cargo run --release --example delay`

use kendali::delay::{pade, DelayedTransferFunction};

fn main() -> Result<(), kendali::Error> {
    let (k, l, tau) = (1.0, 1.0, 2.0);
    let plant = DelayedTransferFunction::fopdt(k, l, tau)?;
    let t: Vec<f64> = (0..=1000).map(|i| i as f64 * 0.01).collect();
    let exact = |t: f64| {
        if t < l {
            0.0
        } else {
            k * (1.0 - (-(t - l) / tau).exp())
        }
    };
    let y = plant.step_response(&t)?.output(0);
    let worst = t
        .iter()
        .zip(&y)
        .map(|(&ti, yi)| (yi - exact(ti)).abs())
        .fold(0.0, f64::max);
    println!("FOPDT K = {k}, L = {l} s, T = {tau} s on a 10 ms grid; exact delayed step, worst error {worst:.1e}");
    println!(
        "  y(0.99 s) = {:.3}, y(1.5 s) = {:.6} (closed form {:.6})",
        y[99],
        y[150],
        exact(1.5)
    );

    // A delay that is not a multiple of the grid: 0.255 s on a 0.1 s grid is still exact.
    let fractional = DelayedTransferFunction::fopdt(k, 0.255, tau)?;
    let coarse: Vec<f64> = (0..=10).map(|i| i as f64 * 0.1).collect();
    let yf = fractional.step_response(&coarse)?.output(0);
    let exact_f = 1.0 - (-(0.5 - 0.255) / tau).exp();
    println!(
        "  L = 0.255 s on a 100 ms grid: y(0.5 s) = {:.12} (closed form {exact_f:.12})",
        yf[5]
    );

    println!(
        "\nPadé   max |step error|  undershoot   phase error at ω = 0.5, 2, 5 rad/s (degrees)"
    );
    for order in [1, 2, 3, 6] {
        let approx = plant.pade_approximation(order)?;
        let ya = approx.step_response(&t)?.output(0);
        let err = ya
            .iter()
            .zip(&t)
            .map(|(yi, &ti)| (yi - exact(ti)).abs())
            .fold(0.0, f64::max);
        let undershoot = -ya.iter().fold(0.0_f64, |a, &v| a.min(v));
        let phase: Vec<String> = [0.5, 2.0, 5.0]
            .iter()
            .map(|&w| {
                let ratio = approx.freq_response(w) / plant.freq_response(w);
                format!("{:+8.3}", ratio.arg().to_degrees())
            })
            .collect();
        println!(
            "  {order}      {err:10.4}      {undershoot:8.4}   {}",
            phase.join("  ")
        );
    }
    // All-pass: the Padé approximant keeps |e^(−jωL)| = 1 exactly.
    let p3 = pade(l, 3)?;
    println!(
        "\norder-3 approximant of e^(-s):\n{p3}\n  |P(j5)| = {:.15}",
        p3.freq_response(5.0).norm()
    );
    Ok(())
}
