//! Study 3 — the rotary inverted pendulum: PID versus sliding-mode PID.
//!
//! Everything is rebuilt from the published parameters through [`RotaryPendulum`]: the lumped
//! coefficients a … f, both transfer functions (and the linearisation of the nonlinear model
//! that decides which printed one is right), the open-loop divergence, Bode margins and the
//! Nyquist count, root-locus facts, the closed-loop poles of the published gains (continuous
//! and sampled), and PID against sliding-PID on the nonlinear pendulum.
//!
//! # The disturbance ("a 1° disturbance every 5 s")
//! The study does not say where the disturbance enters. We model it as the pendulum being
//! displaced 1° from upright (α = 1°, all rates zero) with the loop otherwise at rest, i.e. the
//! initial-condition response from x₀ = [0, 1°, 0, 0], recorded for 20 s (the published
//! sliding-PID settling times reach 9.5 s, longer than the 5 s period). The controllers start
//! with their memories set to the first sample (kendali's bumpless start), so the displacement
//! does not also produce a derivative kick. The metrics are those of `StepInfo` on this
//! recovery, read as a step from y₀ = 1° to the set point y_f = 0: settling time into ±2 % of the
//! 1° deviation (|α| ≤ 0.02°) for good, overshoot = swing past upright in % of 1°, delay time =
//! back to 0.5°, steady-state value α(20 s) and error e_ss = 0 − α(20 s).
//!
//! Literally repeating the displacement every 5 s with the controllers keeping their state is
//! also run (the kick lands just after a sample, the controllers see it at the next one): the
//! derivative then differentiates a 1° jump, which gives voltage spikes of 796 V (PID, filtered
//! derivative) and 5.8e4 V (sliding-PID, unfiltered derivative) — shown to justify the choice.
//!
//! # Sampling
//! The published gains need fast sampling: the two-loop closed loop (backward-Euler PID with the
//! derivative filter Tf = Td/10, zero-order hold) is stable only for Ts < 0.327 ms; we simulate
//! at Ts = 0.1 ms (10 kHz) and report the divergence at 1 kHz.
//!
//! # Sliding-PID
//! kendali's [`SlidingPid`]: s = ė + a·e, I_k = I_{k−1} + Ki·h·sign(s_k), u = Kp·e + I + Kd·ė
//! with ė the backward difference (see its docs); both loops use it with the same a.

use std::error::Error;
use std::f64::consts::PI;
use std::path::Path;

use kendali::control::{
    Controller, DerivativeFilter, ParallelGains, Pid, PidOptions, SlidingPid, SlidingPidOptions,
};
use kendali::frequency::{all_margins, logspace, margins, nyquist_stability};
use kendali::integrate::{Dopri5, Dopri5Options};
use kendali::linearize::{linearize, ModelOde};
use kendali::plants::RotaryPendulum;
use kendali::plot::{
    bode_svg_with, nyquist_svg_with, root_locus_svg_with, time_responses_svg_with, PlotOptions,
};
use kendali::simulate::{simulate, SimulationOptions, SimulationResult, SummedLoops};
use kendali::stability::root_locus::{asymptotes, root_locus, RootLocusOptions};
use kendali::stability::RouthTable;
use kendali::{
    Discretization, FeedbackSign, StateSpace, StepInfo, StepInfoOptions, TransferFunction,
};
use nalgebra::DMatrix;
use num_complex::Complex64;

use crate::report::Report;

type Res<T> = Result<T, Box<dyn Error>>;

const DEG: f64 = PI / 180.0;

/// Section "Gains after trial and error", α loop.
const ALPHA_GAINS: ParallelGains<f64> = ParallelGains {
    kp: 4193.5499,
    ki: 3673.0978,
    kd: 332.4668,
};
/// Section "Gains after trial and error", θ loop (= the autotuned θ PID).
const THETA_GAINS: ParallelGains<f64> = ParallelGains {
    kp: -221.2142,
    ki: -151.3717,
    kd: -80.8205,
};
/// Simulation sample time (10 kHz): the published gains need Ts < 0.327 ms.
pub const TS: f64 = 1e-4;
/// Simulated time after the disturbance.
pub const DURATION: f64 = 20.0;
/// The sliding-surface constants the study tries.
pub const SURFACE_CONSTANTS: [f64; 3] = [0.1, 0.5, 0.9];

/// Runs the study and returns its report (files go under `out`).
pub fn run(out: &Path) -> Res<Report> {
    let mut r = Report::new("Study 3 — rotary inverted pendulum: PID versus sliding-mode PID");
    let p = RotaryPendulum::published();
    transfer_functions(&mut r, &p, out)?;
    open_loop(&mut r, &p)?;
    frequency(&mut r, &p, out)?;
    root_loci(&mut r, &p, out)?;
    autotuned(&mut r, &p, out)?;
    sampling(&mut r, &p)?;
    simulations(&mut r, &p, out)?;
    modern_control(&mut r, &p, out)?;
    Ok(r)
}

// ---------------------------------------------------------------------------------------------
// Helpers

/// One-line "N(s) / D(s)".
fn one_line(g: &TransferFunction) -> String {
    format!("({}) / ({})", g.num().display("s"), g.den().display("s"))
}

/// Roots sorted by real part, e.g. "−13.5558, −4.7066, 7.4464".
fn roots_text(roots: &[Complex64]) -> String {
    let mut v = roots.to_vec();
    v.sort_by(|a, b| a.re.total_cmp(&b.re).then(a.im.total_cmp(&b.im)));
    let mut parts = Vec::new();
    let mut i = 0;
    while i < v.len() {
        let z = v[i];
        if z.im.abs() > 1e-9 * z.norm().max(1.0) {
            parts.push(format!("{:.4} ± {:.4}j", z.re, z.im.abs()));
            i += 2;
        } else {
            parts.push(format!("{:.4}", z.re + 0.0));
            i += 1;
        }
    }
    parts.join(", ")
}

/// Largest relative difference of two transfer functions on a few points of the plane.
fn tf_distance(g: &TransferFunction, h: &TransferFunction) -> f64 {
    [
        Complex64::new(0.3, 1.0),
        Complex64::new(0.0, 5.0),
        Complex64::new(-1.0, 20.0),
        Complex64::new(2.0, -0.5),
    ]
    .iter()
    .map(|&s| (g.eval(s) - h.eval(s)).norm() / h.eval(s).norm())
    .fold(0.0, f64::max)
}

fn pid(g: ParallelGains<f64>, filter: DerivativeFilter<f64>) -> Res<Pid<f64>> {
    Ok(Pid::new(
        g,
        PidOptions {
            derivative_filter: filter,
            ..PidOptions::default()
        },
    )?)
}

/// The study's PID (kendali's default: backward Euler, derivative filter Tf = Td/10).
fn study_pid(g: ParallelGains<f64>) -> Res<Pid<f64>> {
    pid(g, DerivativeFilter::Ratio(10.0))
}

fn sliding(g: ParallelGains<f64>, a: f64) -> Res<SlidingPid<f64>> {
    Ok(SlidingPid::new(SlidingPidOptions {
        kp: g.kp,
        ki: g.ki,
        kd: g.kd,
        surface_constant: a,
        ..SlidingPidOptions::default()
    })?)
}

/// The two-input controller u = C_θ(s)·e_θ + C_α(s)·e_α (inputs ordered as the plant outputs
/// [θ, α]) as one state-space block; both must share the time domain.
fn controller_pair(c_theta: &TransferFunction, c_alpha: &TransferFunction) -> Res<StateSpace> {
    let (a, b) = (c_theta.to_state_space()?, c_alpha.to_state_space()?);
    let (n1, n2) = (a.states(), b.states());
    let mut am = DMatrix::zeros(n1 + n2, n1 + n2);
    am.view_mut((0, 0), (n1, n1)).copy_from(a.a());
    am.view_mut((n1, n1), (n2, n2)).copy_from(b.a());
    let mut bm = DMatrix::zeros(n1 + n2, 2);
    bm.view_mut((0, 0), (n1, 1)).copy_from(a.b());
    bm.view_mut((n1, 1), (n2, 1)).copy_from(b.b());
    let mut cm = DMatrix::zeros(1, n1 + n2);
    cm.view_mut((0, 0), (1, n1)).copy_from(a.c());
    cm.view_mut((0, n1), (1, n2)).copy_from(b.c());
    let dm = DMatrix::from_row_slice(1, 2, &[a.d()[(0, 0)], b.d()[(0, 0)]]);
    Ok(match a.sample_time() {
        None => StateSpace::new(am, bm, cm, dm)?,
        Some(ts) => StateSpace::new_discrete(am, bm, cm, dm, ts)?,
    })
}

/// Closed-loop poles with one structural root removed: the two loops' integrators add into
/// one voltage, so only the sum of their states is observable — one pole sits at s = 0
/// (z = 1) for any gains. Returns the remaining poles and the distance of the removed one.
fn without_structural_pole(mut poles: Vec<Complex64>, at: Complex64) -> (Vec<Complex64>, f64) {
    let (k, d) = poles
        .iter()
        .enumerate()
        .map(|(k, z)| (k, (z - at).norm()))
        .min_by(|a, b| a.1.total_cmp(&b.1))
        .unwrap_or((0, f64::NAN));
    if !poles.is_empty() {
        poles.remove(k);
    }
    (poles, d)
}

/// Spectral radius of the sampled two-loop closed loop (plant ZOH at `ts`, controllers given
/// as discrete transfer functions), without the structural pole at z = 1 when `structural`.
fn sampled_radius(
    plant: &StateSpace,
    c_theta: &TransferFunction,
    c_alpha: &TransferFunction,
    structural: bool,
) -> Res<f64> {
    let ts = c_theta
        .sample_time()
        .ok_or("discrete controllers expected")?;
    let cl = plant
        .c2d(ts, Discretization::Zoh)?
        .feedback(&controller_pair(c_theta, c_alpha)?, FeedbackSign::Negative)?;
    let mut poles = cl.poles()?;
    if structural {
        poles = without_structural_pole(poles, Complex64::new(1.0, 0.0)).0;
    }
    Ok(poles.iter().map(|z| z.norm()).fold(0.0, f64::max))
}

/// The largest Ts in [lo, hi] with a stable sampled loop (bisection on ρ = 1).
fn max_stable_ts(f: &dyn Fn(f64) -> Res<f64>, mut lo: f64, mut hi: f64) -> Res<f64> {
    for _ in 0..50 {
        let m = 0.5 * (lo + hi);
        if f(m)? < 1.0 {
            lo = m;
        } else {
            hi = m;
        }
    }
    Ok(lo)
}

// ---------------------------------------------------------------------------------------------
// Model

fn transfer_functions(r: &mut Report, p: &RotaryPendulum, out: &Path) -> Res<()> {
    let k = p.coefficients();
    r.section("Model: lumped coefficients and transfer functions (published parameters)");
    r.num(
        "coef.a",
        "a = Jeq + m·r² + ηg·Kg²·Jm (kg·m²)",
        "–",
        k.a,
        9,
        "",
    );
    r.num("coef.b", "b = r·m·L (kg·m²)", "–", k.b, 9, "");
    r.num("coef.c", "c = (4/3)·m·L² (kg·m²)", "–", k.c, 9, "");
    r.num("coef.d", "d = m·g·L (N·m)", "–", k.d, 9, "");
    r.num(
        "coef.e",
        "e = Beq + ηm·ηg·Kt·Kg²·Km/Rm (N·m·s)",
        "–",
        k.e,
        9,
        "",
    );
    r.num("coef.f", "f = ηm·ηg·Kt·Kg/Rm (N·m/V)", "–", k.f, 9, "");

    let alpha = p.alpha_transfer_function()?;
    let theta = p.theta_transfer_function()?;
    let theta_pub = p.published_theta_transfer_function()?;
    let lin = linearize(p, &[0.0; 4], &[0.0])?;
    let lin_theta = lin.to_transfer_function(0, 0)?;
    let lin_alpha = lin.to_transfer_function(1, 0)?;

    r.text_row(
        "tf.alpha",
        "α/Vm (monic denominator)",
        "b·f·s / ((ac − b²)s³ + ce·s² − ad·s − de)",
        &one_line(&alpha),
        "",
    );
    r.num(
        "tf.alpha.vs_linearisation",
        "α/Vm: max rel. difference, printed formula vs linearised model",
        "–",
        tf_distance(&alpha, &lin_alpha),
        3,
        "",
    );
    r.text_row(
        "tf.theta.published",
        "θ/Vm as printed (monic denominator)",
        "(cf·s² − df) / (ac·s⁴ + ec·s³ − (ad + b²)s² − ed·s)",
        &one_line(&theta_pub),
        "printed denominator is wrong (b² misplaced); see next rows",
    );
    r.text_row(
        "tf.theta",
        "θ/Vm derived, f(cs² − d)/(s·D(s)) (monic)",
        "(cf·s² − df) / (ac·s⁴ + ec·s³ − (ad + b²)s² − ed·s)",
        &one_line(&theta),
        "correct denominator (ac − b²)s⁴ + ce·s³ − ad·s² − de·s",
    );
    r.num(
        "tf.theta.s4",
        "θ/Vm denominator, s⁴ coefficient (kg²·m⁴)",
        &format!("a·c = {:.6e}", k.a * k.c),
        k.a * k.c - k.b * k.b,
        10,
        "the determinant of the mass matrix is ac − b², not ac",
    );
    r.num(
        "tf.theta.s2",
        "θ/Vm denominator, s² coefficient",
        &format!("−(ad + b²) = {:.7}", -(k.a * k.d + k.b * k.b)),
        -k.a * k.d,
        7,
        "−b² belongs to s⁴ (ac − b²), not to s²",
    );
    r.num(
        "tf.theta.vs_linearisation",
        "θ/Vm derived: max rel. difference vs linearised model",
        "–",
        tf_distance(&theta, &lin_theta),
        3,
        "",
    );
    r.num(
        "tf.theta.published_vs_linearisation",
        "θ/Vm printed: max rel. difference vs linearised model",
        "0 (claimed)",
        tf_distance(&theta_pub, &lin_theta),
        3,
        "the printed θ/Vm is not the model's transfer function",
    );
    let rhp = |g: &TransferFunction| -> Res<f64> {
        Ok(g.poles()?.iter().map(|z| z.re).fold(f64::MIN, f64::max))
    };
    r.num(
        "tf.theta.rhp_pole",
        "θ/Vm derived: right-half-plane pole (rad/s)",
        "–",
        rhp(&theta)?,
        4,
        "",
    );
    r.num(
        "tf.theta_pub.rhp_pole",
        "θ/Vm printed: right-half-plane pole (rad/s)",
        "–",
        rhp(&theta_pub)?,
        4,
        "the printed denominator moves the unstable pole (true one 7.4464)",
    );
    r.paragraph(format!(
        "Transfer functions (from a…f):\n\nα/Vm =\n{alpha}\n\nθ/Vm (derived, = linearisation) =\n{theta}\n\nθ/Vm (as printed, wrong denominator) =\n{theta_pub}"
    ));
    let w = logspace(-2.0, 3.0, 600)?;
    let titled = |t: &str| PlotOptions::new().title(t);
    r.write_file(
        out,
        "bode_alpha.svg",
        &bode_svg_with(&alpha, &w, &titled("Pendulum: α/Vm, open loop"))?,
    )?;
    r.write_file(
        out,
        "bode_theta.svg",
        &bode_svg_with(&theta, &w, &titled("Pendulum: θ/Vm, open loop"))?,
    )?;
    Ok(())
}

// ---------------------------------------------------------------------------------------------
// Open loop

fn open_loop(r: &mut Report, p: &RotaryPendulum) -> Res<()> {
    r.section("Open loop, 25 s");
    let alpha = p.alpha_transfer_function()?;
    let theta = p.theta_transfer_function()?;
    let lin = linearize(p, &[0.0; 4], &[0.0])?;
    let t: Vec<f64> = (0..=2500).map(|i| i as f64 * 0.01).collect();
    let a_step = *alpha.step_response(&t)?.output(0).last().ok_or("empty")? / DEG;
    let th_step = *theta.step_response(&t)?.output(0).last().ok_or("empty")? / DEG;
    let ic = lin.initial_response(&[0.0, DEG, 0.0, 0.0], &t)?;
    let a_ic = *ic.output(1).last().ok_or("empty")? / DEG;
    let pub_alpha: f64 = 4.5239e226; // section "Published analysis", open loop 25 s
    let pub_theta: f64 = 76.1764;
    let growth = alpha.poles()?.iter().map(|z| z.re).fold(f64::MIN, f64::max);
    r.num(
        "ol.alpha.linear_step.log10",
        "log10 α(25 s) in deg, linear α/Vm, 1 V step",
        &format!("{:.4} (4.5239e226°)", pub_alpha.log10()),
        a_step.log10(),
        4,
        "not reproduced: the linear response grows as e^(7.4464·t), 2.90e81° at 25 s",
    );
    r.num(
        "ol.alpha.linear_ic.log10",
        "log10 α(25 s) in deg, linear model from α0 = 1°",
        &format!("{:.4}", pub_alpha.log10()),
        a_ic.log10(),
        4,
        "not reproduced either (3.76e80°)",
    );
    r.num(
        "ol.alpha.time_to_published",
        "time for the linear 1 V step response to reach 4.5239e226° (s)",
        "25",
        25.0 + (pub_alpha.ln() - a_step.ln()) / growth,
        2,
        "the printed figure would need ≈ 70 s of linear growth, not 25 s",
    );
    r.num(
        "ol.theta.linear_step.log10",
        "log10 θ(25 s) in deg, linear θ/Vm, 1 V step",
        &format!("{:.4} (76.1764°)", pub_theta.log10()),
        th_step.log10(),
        4,
        "the linear θ diverges with α (6.26e80°); 76.18° is bounded",
    );
    // Nonlinear model, Vm = 0 from a 1° tilt, and a 1 V step from rest.
    let opts = Dopri5Options {
        rtol: 1e-10.into(),
        atol: 1e-12.into(),
        max_steps: 1_000_000,
        ..Default::default()
    };
    let mut x = [0.0, DEG, 0.0, 0.0];
    Dopri5::new(opts.clone())?.advance(&ModelOde::with_input(*p, vec![0.0])?, 0.0, &mut x, 25.0)?;
    r.num(
        "ol.alpha.nonlinear_ic",
        "α(25 s), nonlinear model from α0 = 1°, Vm = 0 (deg)",
        "4.5239e226",
        x[1] / DEG,
        4,
        "the real pendulum falls and hangs down (180°): 4.5239e226 is a linear-model number",
    );
    r.num(
        "ol.theta.nonlinear_ic",
        "θ(25 s), nonlinear model from α0 = 1°, Vm = 0 (deg)",
        "76.1764",
        x[0] / DEG,
        6,
        "d/dt(a·θ' − b·cos α·α') = −e·θ' returns θ to its start once the swing dies out",
    );
    let mut x = [0.0; 4];
    Dopri5::new(opts)?.advance(&ModelOde::with_input(*p, vec![1.0])?, 0.0, &mut x, 25.0)?;
    r.num(
        "ol.theta.nonlinear_step",
        "θ(25 s), nonlinear model, 1 V step from rest (deg)",
        "76.1764",
        x[0] / DEG,
        2,
        "the arm turns at f·V/e = 1.76 rad/s; 76.1764 not reproduced by any input tried",
    );
    r.num(
        "ol.alpha.nonlinear_step",
        "α(25 s), nonlinear model, 1 V step from rest (deg)",
        "4.5239e226",
        x[1] / DEG,
        4,
        "bounded: the pendulum hangs down",
    );
    Ok(())
}

// ---------------------------------------------------------------------------------------------
// Frequency response

fn frequency(r: &mut Report, p: &RotaryPendulum, out: &Path) -> Res<()> {
    r.section("Bode margins and Nyquist (unity negative feedback around α/Vm and θ/Vm)");
    let alpha = p.alpha_transfer_function()?;
    let theta = p.theta_transfer_function()?;
    let theta_pub = p.published_theta_transfer_function()?;
    let ma = margins(&alpha)?;
    r.num(
        "bode.alpha.pm",
        "α: phase margin (deg)",
        "inf",
        ma.phase_margin_deg,
        2,
        "",
    );
    r.num(
        "bode.alpha.gm",
        "α: gain margin",
        "inf",
        ma.gain_margin,
        2,
        "",
    );
    let (w_peak, peak) = logspace(-3.0, 3.0, 6001)?
        .iter()
        .map(|&w| (w, alpha.freq_response(w).norm()))
        .fold((0.0, 0.0), |a, b| if b.1 > a.1 { b } else { a });
    r.num(
        "bode.alpha.peak",
        "α: max |L(jω)| (no gain crossover since < 1)",
        "–",
        peak,
        4,
        "",
    );
    r.num(
        "bode.alpha.peak_w",
        "α: frequency of that peak (rad/s)",
        "–",
        w_peak,
        2,
        "",
    );
    let na = nyquist_stability(&alpha)?;
    r.num(
        "nyq.alpha.p",
        "α: open-loop RHP poles P",
        "–",
        na.open_loop_unstable_poles as f64,
        0,
        "",
    );
    r.num(
        "nyq.alpha.n",
        "α: clockwise encirclements of −1, N",
        "–",
        na.encirclements as f64,
        0,
        "",
    );
    r.num(
        "nyq.alpha.z",
        "α: closed-loop RHP poles Z = N + P",
        "–",
        na.closed_loop_unstable_poles as f64,
        0,
        "",
    );
    let cl_rhp = RouthTable::new(&(alpha.den() + alpha.num()))?
        .root_distribution()
        .rhp;
    r.text_row(
        "nyq.alpha.verdict",
        "α loop stability (unity feedback)",
        "unstable because PM ≠ 60°",
        &format!(
            "unstable: Z = {} (Routh on D + N: {cl_rhp} RHP root)",
            na.closed_loop_unstable_poles
        ),
        "verdict right, reason wrong: with P = 1 the margins say nothing; N = 0 ≠ −P decides",
    );

    let mt = margins(&theta)?;
    r.num(
        "bode.theta.pm",
        "θ: phase margin (deg)",
        "90",
        mt.phase_margin_deg,
        2,
        "the only gain crossover is at 1.7065 rad/s; nothing crosses 0 dB at 0.0266",
    );
    r.num(
        "bode.theta.wc",
        "θ: gain-crossover frequency (rad/s)",
        "0.0266",
        mt.gain_crossover_frequency.unwrap_or(f64::NAN),
        4,
        "|L| ≈ f/(e·ω) at low ω crosses 1 near ω = f/e = 1.76 rad/s",
    );
    r.num(
        "bode.theta.mag_0266",
        "θ: |L(j·0.0266)|",
        "1 (claimed crossover)",
        theta.freq_response(0.0266).norm(),
        2,
        "0.0266 rad/s is not a gain crossover",
    );
    r.num(
        "bode.theta.gm",
        "θ: gain margin",
        "inf",
        mt.gain_margin,
        2,
        "",
    );
    let mp = margins(&theta_pub)?;
    r.num(
        "bode.theta_pub.pm",
        "θ with the printed (wrong) TF: phase margin (deg)",
        "90",
        mp.phase_margin_deg,
        2,
        "the printed TF does not explain 90° at 0.0266 rad/s either",
    );
    r.num(
        "bode.theta_pub.wc",
        "θ with the printed TF: gain crossover (rad/s)",
        "0.0266",
        mp.gain_crossover_frequency.unwrap_or(f64::NAN),
        4,
        "as above",
    );
    let nt = nyquist_stability(&theta)?;
    r.text_row(
        "nyq.theta.verdict",
        "θ loop stability (unity feedback)",
        "unstable because PM ≠ 60°",
        &format!(
            "unstable: P = {}, N = {}, Z = {}",
            nt.open_loop_unstable_poles, nt.encirclements, nt.closed_loop_unstable_poles
        ),
        "verdict right, reason wrong: PM 75.8° > 0 and still unstable, the Nyquist count decides",
    );
    let w = logspace(-2.0, 3.0, 600)?;
    let o = PlotOptions::new().title("Pendulum: Nyquist diagram of α/Vm");
    r.write_file(out, "nyquist_alpha.svg", &nyquist_svg_with(&alpha, &w, &o)?)?;
    Ok(())
}

// ---------------------------------------------------------------------------------------------
// Root locus

fn root_loci(r: &mut Report, p: &RotaryPendulum, out: &Path) -> Res<()> {
    r.section("Root locus of K·G, K ≥ 0 (zeros and open-loop poles)");
    let alpha = p.alpha_transfer_function()?;
    let theta = p.theta_transfer_function()?;
    let theta_pub = p.published_theta_transfer_function()?;
    let split = |g: &TransferFunction| -> Res<(String, usize, usize, usize)> {
        let poles = g.poles()?;
        let tol = 1e-9;
        let lhp = poles.iter().filter(|z| z.re < -tol).count();
        let origin = poles.iter().filter(|z| z.re.abs() <= tol).count();
        let rhp = poles.iter().filter(|z| z.re > tol).count();
        Ok((roots_text(&poles), lhp, origin, rhp))
    };
    let rows: [(&str, &str, &TransferFunction, &str, &str, &str); 3] = [
        (
            "rl.alpha",
            "α/Vm",
            &alpha,
            "one zero",
            "two LHP, one RHP",
            "",
        ),
        (
            "rl.theta",
            "θ/Vm derived",
            &theta,
            "two zeros",
            "two LHP, one at 0, one RHP",
            "",
        ),
        (
            "rl.theta_pub",
            "θ/Vm printed",
            &theta_pub,
            "two zeros",
            "two LHP, one at 0, one RHP",
            "same counts, other locations: its poles are not the model's",
        ),
    ];
    for (key, name, g, pub_zeros, pub_poles, note) in rows {
        let zeros = g.zeros()?;
        let (poles, lhp, origin, rhp) = split(g)?;
        let zkey: &'static str = match key {
            "rl.alpha" => "rl.alpha.zeros",
            "rl.theta" => "rl.theta.zeros",
            _ => "rl.theta_pub.zeros",
        };
        let pkey: &'static str = match key {
            "rl.alpha" => "rl.alpha.poles",
            "rl.theta" => "rl.theta.poles",
            _ => "rl.theta_pub.poles",
        };
        let zero_note = if key == "rl.theta_pub" {
            "the zeros ±√(d/c) are the same"
        } else {
            ""
        };
        r.text_row(
            zkey,
            &format!("{name}: zeros"),
            pub_zeros,
            &format!("{}: {}", zeros.len(), roots_text(&zeros)),
            zero_note,
        );
        let origin_text = if origin > 0 {
            format!(", {origin} at 0")
        } else {
            String::new()
        };
        r.text_row(
            pkey,
            &format!("{name}: poles"),
            pub_poles,
            &format!("{lhp} LHP{origin_text}, {rhp} RHP: {poles}"),
            note,
        );
    }
    for (key, name, g) in [
        ("rl.alpha.centroid", "α/Vm", &alpha),
        ("rl.theta.centroid", "θ/Vm derived", &theta),
    ] {
        let a = asymptotes(g)?;
        let angles: Vec<String> = a.angles_deg.iter().map(|v| format!("{v:.0}°")).collect();
        r.num(
            key,
            &format!("{name}: asymptote centroid (angles {})", angles.join(", ")),
            "–",
            a.centroid,
            4,
            "",
        );
    }
    // P control of α cannot stabilise: D(s) + K·N(s) keeps the constant term −d·e/(ac − b²).
    let k_p = 1216.553; // section "Autotuned gains", α loop, P
    let cl = alpha.den() + &alpha.num().scale(k_p);
    r.text_row(
        "rl.alpha.stabilising_k",
        "α: gains K > 0 with a stable closed loop",
        "P 1216.553 unstable",
        &format!(
            "none: constant term {:.3} < 0 for all K (at K = 1216.553: {} RHP root)",
            cl.coeff(0),
            RouthTable::new(&cl)?.root_distribution().rhp
        ),
        "",
    );
    let opts = RootLocusOptions::default();
    for (key, name, g, file) in [
        ("rl.alpha.min_max_re", "α", &alpha, "root_locus_alpha.svg"),
        ("rl.theta.min_max_re", "θ", &theta, "root_locus_theta.svg"),
    ] {
        let locus = root_locus(g, &opts)?;
        // The most stable closed loop along the locus: min over K of the largest Re.
        let best = (0..locus.gains().len())
            .map(|i| {
                locus
                    .branches()
                    .iter()
                    .map(|b| b[i].re)
                    .fold(f64::MIN, f64::max)
            })
            .fold(f64::INFINITY, f64::min);
        r.num(
            key,
            &format!(
                "{name}: min over the locus (0 ≤ K ≤ {:.3e}) of the largest closed-loop Re (> 0: no K stabilises)",
                locus.gains()[locus.gains().len() - 1]
            ),
            "–",
            best,
            4,
            "",
        );
        let o = PlotOptions::new().title(format!("Pendulum: root locus of {name}/Vm"));
        r.write_file(out, file, &root_locus_svg_with(g, &locus, &o)?)?;
    }
    Ok(())
}

// ---------------------------------------------------------------------------------------------
// Autotuned gains

/// The loop gain C·G with the common factor (the plant's zero at 0 against C's integrator)
/// cancelled, its Nyquist count and margins.
struct LoopCheck {
    z: i64,
    n: i64,
    p: usize,
    pm: f64,
    wc: f64,
    poles: Vec<Complex64>,
}

fn check_loop(c: &TransferFunction, g: &TransferFunction) -> Res<LoopCheck> {
    let l = c.series(g)?.minreal(1e-9)?;
    let n = nyquist_stability(&l)?;
    let m = margins(&l)?;
    let poles = (l.den() + l.num()).roots()?;
    Ok(LoopCheck {
        z: n.closed_loop_unstable_poles,
        n: n.encirclements,
        p: n.open_loop_unstable_poles,
        pm: m.phase_margin_deg,
        wc: m.gain_crossover_frequency.unwrap_or(f64::NAN),
        poles,
    })
}

fn autotuned(r: &mut Report, p: &RotaryPendulum, out: &Path) -> Res<()> {
    r.section("Autotuned gains on the linear loops (ideal parallel PID, no derivative filter)");
    let alpha = p.alpha_transfer_function()?;
    let theta = p.theta_transfer_function()?;
    // Section "Autotuned gains (Matlab, target phase margin 60°)".
    let cases: [(&str, &str, ParallelGains<f64>, &str, &str); 5] = [
        (
            "tune.alpha.p",
            "α P 1216.553",
            ParallelGains {
                kp: 1216.553,
                ki: 0.0,
                kd: 0.0,
            },
            "unstable",
            "",
        ),
        (
            "tune.alpha.i",
            "α I 17045.804",
            ParallelGains {
                kp: 0.0,
                ki: 17045.804,
                kd: 0.0,
            },
            "unstable",
            "",
        ),
        (
            "tune.alpha.pi",
            "α PI 1193.549/3299.088",
            ParallelGains {
                kp: 1193.549,
                ki: 3299.088,
                kd: 0.0,
            },
            "stable, PM 60",
            "",
        ),
        (
            "tune.alpha.pd",
            "α PD 1216.553/0",
            ParallelGains {
                kp: 1216.553,
                ki: 0.0,
                kd: 0.0,
            },
            "–",
            "Kd = 0 makes it the P controller",
        ),
        (
            "tune.alpha.pid",
            "α PID 1193.549/9673.098/32.467",
            ParallelGains {
                kp: 1193.549,
                ki: 9673.098,
                kd: 32.467,
            },
            "stable, PM 60",
            "",
        ),
    ];
    for (key, name, g, published, note) in cases {
        let c = pid(g, DerivativeFilter::None)?.to_transfer_function()?;
        let lc = check_loop(&c, &alpha)?;
        let verdict = if lc.z == 0 { "stable" } else { "unstable" };
        r.text_row(
            key,
            &format!("{name}: closed loop (Nyquist)"),
            published,
            &format!("{verdict}: P = {}, N = {}, Z = {}", lc.p, lc.n, lc.z),
            note,
        );
        let (pm_key, wc_key, poles_key): (&'static str, &'static str, &'static str) = match key {
            "tune.alpha.pi" => (
                "tune.alpha.pi.pm",
                "tune.alpha.pi.wc",
                "tune.alpha.pi.poles",
            ),
            "tune.alpha.pid" => (
                "tune.alpha.pid.pm",
                "tune.alpha.pid.wc",
                "tune.alpha.pid.poles",
            ),
            _ => continue,
        };
        r.num(
            pm_key,
            &format!("{name}: phase margin (deg)"),
            "60",
            lc.pm,
            2,
            "these gains on this α/Vm do not give 60° (the autotuner's target, not met)",
        );
        r.num(
            wc_key,
            &format!("{name}: gain crossover (rad/s)"),
            "–",
            lc.wc,
            2,
            "",
        );
        r.text_row(
            poles_key,
            &format!("{name}: closed-loop poles"),
            "–",
            &roots_text(&lc.poles),
            "",
        );
    }
    // With kendali's default derivative filter the autotuned PID has less margin still.
    let c = study_pid(ParallelGains {
        kp: 1193.549,
        ki: 9673.098,
        kd: 32.467,
    })?
    .to_transfer_function()?;
    let lc = check_loop(&c, &alpha)?;
    r.num(
        "tune.alpha.pid.filtered_pm",
        "α autotuned PID with filter Tf = Td/10: phase margin (deg)",
        "60",
        lc.pm,
        2,
        "a derivative filter lowers the margin further (Z still 0)",
    );
    let c = pid(
        ParallelGains {
            kp: 1193.549,
            ki: 9673.098,
            kd: 32.467,
        },
        DerivativeFilter::None,
    )?
    .to_transfer_function()?;
    let l = c.series(&alpha)?.minreal(1e-9)?;
    r.write_file(
        out,
        "nyquist_alpha_autotuned_pid.svg",
        &nyquist_svg_with(
            &l,
            &logspace(-2.0, 4.0, 800)?,
            &PlotOptions::new().title("Pendulum: α loop with the autotuned PID, Nyquist diagram"),
        )?,
    )?;
    let c = pid(THETA_GAINS, DerivativeFilter::None)?.to_transfer_function()?;
    let lc = check_loop(&c, &theta)?;
    r.text_row(
        "tune.theta.pid",
        "θ PID −221.214/−151.372/−80.8205 alone: closed loop",
        "unstable",
        &format!(
            "{}: P = {}, N = {}, Z = {}",
            if lc.z == 0 { "stable" } else { "unstable" },
            lc.p,
            lc.n,
            lc.z
        ),
        "",
    );
    Ok(())
}

// ---------------------------------------------------------------------------------------------
// The published trial-and-error gains in the linear closed loop

fn sampling(r: &mut Report, p: &RotaryPendulum) -> Res<()> {
    r.section("Trial-and-error gains: linear closed loop (both PIDs summed into Vm, Tf = Td/10)");
    let alpha = p.alpha_transfer_function()?;
    let lin = linearize(p, &[0.0; 4], &[0.0])?;
    // α loop alone, ideal and filtered.
    let lc = check_loop(
        &pid(ALPHA_GAINS, DerivativeFilter::None)?.to_transfer_function()?,
        &alpha,
    )?;
    r.text_row(
        "cl.alpha_only.ideal",
        "α loop alone, ideal PID: closed-loop poles",
        "–",
        &format!("Z = {}: {}", lc.z, roots_text(&lc.poles)),
        "",
    );
    r.num(
        "cl.alpha_only.ideal.pm",
        "α loop alone, ideal PID: phase margin (deg)",
        "–",
        lc.pm,
        2,
        "",
    );
    r.num(
        "cl.alpha_only.ideal.wc",
        "α loop alone, ideal PID: gain crossover (rad/s)",
        "–",
        lc.wc,
        1,
        "",
    );
    let a_pid = study_pid(ALPHA_GAINS)?;
    let t_pid = study_pid(THETA_GAINS)?;
    let lc = check_loop(&a_pid.to_transfer_function()?, &alpha)?;
    r.num(
        "cl.alpha_only.filtered.pm",
        "α loop alone, PID with Tf = Td/10: phase margin (deg)",
        "–",
        lc.pm,
        2,
        "",
    );
    r.num(
        "cl.alpha_only.filtered.wc",
        "α loop alone, PID with Tf = Td/10: gain crossover (rad/s)",
        "–",
        lc.wc,
        1,
        "",
    );
    // Both loops, continuous.
    let h = controller_pair(
        &t_pid.to_transfer_function()?,
        &a_pid.to_transfer_function()?,
    )?;
    let poles = lin.feedback(&h, FeedbackSign::Negative)?.poles()?;
    let (poles, d0) = without_structural_pole(poles, Complex64::new(0.0, 0.0));
    let max_re = poles.iter().map(|z| z.re).fold(f64::MIN, f64::max);
    r.text_row(
        "cl.both.poles",
        "both loops, continuous PIDs: closed-loop poles",
        "–",
        &roots_text(&poles),
        "",
    );
    r.num(
        "cl.both.max_re",
        "both loops, continuous: largest real part (1/s)",
        "–",
        max_re,
        4,
        "",
    );
    r.num(
        "cl.both.structural",
        "|s| of the structural pole at 0 (two integrators, one input)",
        "–",
        d0,
        3,
        "",
    );
    // Sampled (ZOH plant, backward-Euler PIDs as the simulator runs them).
    let radius = |ts: f64| -> Res<f64> {
        sampled_radius(
            &lin,
            &t_pid.to_discrete_transfer_function(ts)?,
            &a_pid.to_discrete_transfer_function(ts)?,
            true,
        )
    };
    r.num(
        "cl.both.rho_1khz",
        "sampled at 1 kHz: spectral radius (> 1 unstable)",
        "–",
        radius(1e-3)?,
        4,
        "",
    );
    r.num(
        "cl.both.rho_10khz",
        "sampled at 10 kHz: spectral radius",
        "–",
        radius(TS)?,
        6,
        "",
    );
    let ts_max = max_stable_ts(&radius, 1e-5, 1e-3)?;
    r.num(
        "cl.both.ts_max_ms",
        "largest stable sample time with the study's PIDs (ms)",
        "–",
        ts_max * 1e3,
        4,
        "",
    );
    // The sliding-PID's linear part: PD with an unfiltered backward-difference derivative.
    let pd = |g: ParallelGains<f64>, h: f64| {
        TransferFunction::new_discrete(&[g.kp + g.kd / h, -g.kd / h], &[1.0, 0.0], h)
    };
    let radius_pd = |ts: f64| -> Res<f64> {
        sampled_radius(&lin, &pd(THETA_GAINS, ts)?, &pd(ALPHA_GAINS, ts)?, false)
    };
    r.num(
        "cl.spid_linear.rho_10khz",
        "sliding-PID linear part (Kp + Kd·backward difference) at 10 kHz: spectral radius",
        "–",
        radius_pd(TS)?,
        6,
        "",
    );
    r.num(
        "cl.spid_linear.ts_max_ms",
        "sliding-PID linear part: largest stable sample time (ms)",
        "–",
        max_stable_ts(&radius_pd, 1e-5, 1e-3)? * 1e3,
        4,
        "",
    );
    let slow: Vec<Complex64> = poles.iter().copied().filter(|z| z.re > -5.0).collect();
    r.paragraph(format!(
        "The study's α gains do stabilise the linear model in continuous time (with the θ PID the \
         slowest closed-loop poles are at {}, besides the structural pole at 0 that comes from two \
         integrators feeding one input), but the α loop crosses over at {:.1} rad/s with the \
         filtered derivative ({:.1} rad/s without filter), so a sampled PID needs Ts < {:.4} ms. \
         At 1 kHz the loop is unstable, which is why the simulations below use Ts = 0.1 ms.",
        roots_text(&slow),
        r.value("cl.alpha_only.filtered.wc"),
        r.value("cl.alpha_only.ideal.wc"),
        ts_max * 1e3
    ));
    Ok(())
}

// ---------------------------------------------------------------------------------------------
// Nonlinear simulations

/// Holds the previous output for one call after a kick (the kick lands just after a sample).
struct HoldAfterKick<C> {
    inner: C,
    hold: bool,
    last: f64,
}

impl<C: Controller<f64>> Controller<f64> for HoldAfterKick<C> {
    fn update(&mut self, setpoint: &[f64], measurement: &[f64], dt: f64, output: &mut [f64]) {
        if self.hold {
            output[0] = self.last;
            self.hold = false;
        } else {
            self.inner.update(setpoint, measurement, dt, output);
            self.last = output[0];
        }
    }
    fn reset(&mut self) {
        self.inner.reset();
        self.hold = false;
        self.last = 0.0;
    }
    fn input_count(&self) -> usize {
        self.inner.input_count()
    }
}

/// One closed-loop record in degrees and volts.
pub struct Record {
    /// Time (s).
    pub t: Vec<f64>,
    /// Pendulum angle α (deg).
    pub alpha: Vec<f64>,
    /// Arm angle θ (deg).
    pub theta: Vec<f64>,
    /// Motor voltage (V).
    pub u: Vec<f64>,
}

impl Record {
    fn from_result(res: &SimulationResult<[f64; 4]>) -> Self {
        Record {
            t: res.t().to_vec(),
            alpha: res.x().iter().map(|x| x[1] / DEG).collect(),
            theta: res.x().iter().map(|x| x[0] / DEG).collect(),
            u: res.u(0).to_vec(),
        }
    }

    /// Total variation of u per second over samples from time `from` on.
    fn tv_per_second(&self, from: f64) -> f64 {
        let k0 = self.t.iter().position(|&t| t >= from).unwrap_or(0);
        let tv: f64 = self.u[k0..].windows(2).map(|w| (w[1] - w[0]).abs()).sum();
        tv / (self.t[self.t.len() - 1] - self.t[k0])
    }
}

/// Time after which |y| stays within `band` (interpolated), `None` if it ends outside.
fn settles_within(t: &[f64], y: &[f64], band: f64) -> Option<f64> {
    match y.iter().rposition(|v| v.abs() > band) {
        None => Some(0.0),
        Some(k) if k + 1 == y.len() => None,
        Some(k) => {
            let (e0, e1) = (y[k].abs(), y[k + 1].abs());
            let f = if e0 != e1 {
                (e0 - band) / (e0 - e1)
            } else {
                1.0
            };
            Some(t[k] + f * (t[k + 1] - t[k]))
        }
    }
}

fn options(ts: f64, duration: f64) -> SimulationOptions<'static> {
    SimulationOptions {
        sample_time: ts,
        duration,
        ..Default::default()
    }
}

/// The 1° displacement response (see the module docs).
fn displacement<C: Controller<f64>>(
    p: &RotaryPendulum,
    c: &mut C,
    ts: f64,
    duration: f64,
) -> kendali::Result<SimulationResult<[f64; 4]>> {
    simulate(p, c, [0.0, DEG, 0.0, 0.0], &options(ts, duration))
}

/// The literal "1° every 5 s": displacements at 0, 5, 10 and 15 s, the controllers keeping
/// their state (each kick lands just after a sample and is seen at the next one).
fn repeated_kicks<C: Controller<f64>>(p: &RotaryPendulum, c: C) -> Res<Record> {
    let mut c = HoldAfterKick {
        inner: c,
        hold: false,
        last: 0.0,
    };
    let mut u = [0.0];
    c.update(&[0.0, 0.0], &[0.0, 0.0], TS, &mut u); // one sample at rest before the first kick
    let mut x = [0.0; 4];
    let mut rec = Record {
        t: Vec::new(),
        alpha: Vec::new(),
        theta: Vec::new(),
        u: Vec::new(),
    };
    for k in 0..4 {
        x[1] += DEG;
        c.hold = true;
        let res = simulate(p, &mut c, x, &options(TS, 5.0))?;
        let seg = Record::from_result(&res);
        let keep = if k < 3 { seg.t.len() - 1 } else { seg.t.len() };
        rec.t
            .extend(seg.t[..keep].iter().map(|t| t + 5.0 * k as f64));
        rec.alpha.extend_from_slice(&seg.alpha[..keep]);
        rec.theta.extend_from_slice(&seg.theta[..keep]);
        rec.u.extend_from_slice(&seg.u[..keep]);
        x = *res.x().last().ok_or("empty record")?;
    }
    Ok(rec)
}

/// The study's figures for one controller (section "Published analysis").
struct Published {
    alpha_value: &'static str,
    alpha_ts: &'static str,
    alpha_mp: &'static str,
    alpha_td: &'static str,
    alpha_ess: &'static str,
    theta_value: &'static str,
    theta_ts: &'static str,
}

/// Report keys for one controller.
struct Keys {
    ts: &'static str,
    mp: &'static str,
    td: &'static str,
    yss: &'static str,
    ess: &'static str,
    theta_peak: &'static str,
    theta_ts: &'static str,
    theta_end: &'static str,
    u_peak: &'static str,
    tv: &'static str,
    tv_tail: &'static str,
    diverge_1khz: &'static str,
}

const NOTE_VALUE: &str =
    "no upright equilibrium has α ≠ 0 (d·sin α = 0 at rest); disturbance model/units not stated";
const NOTE_METRIC: &str =
    "published disturbance model, reference and band not stated; not reproducible";

/// A note only where there is a published figure to differ from.
fn note<'a>(published: &str, note: &'a str) -> &'a str {
    if published == "–" {
        ""
    } else {
        note
    }
}

fn report_run(r: &mut Report, name: &str, rec: &Record, k: &Keys, pb: &Published) -> Res<()> {
    let opts = StepInfoOptions {
        y_initial: Some(1.0),
        y_final: Some(0.0),
        setpoint: Some(0.0),
        ..Default::default()
    };
    let settled = StepInfo::from_samples(&rec.t, &rec.alpha, opts).and_then(|info| {
        if info.settling_time.is_some() {
            Ok(info)
        } else {
            Err(kendali::Error::NoSteadyState {
                reason: "the response is outside the settling band at the end of the record",
            })
        }
    });
    match settled {
        Ok(info) => {
            r.num(
                k.ts,
                &format!("{name}: α settling time, |α| ≤ 0.02° for good (s)"),
                pb.alpha_ts,
                info.settling_time.unwrap_or(f64::NAN),
                4,
                note(pb.alpha_ts, NOTE_METRIC),
            );
            r.num(
                k.mp,
                &format!("{name}: α overshoot past upright (% of 1°)"),
                pb.alpha_mp,
                info.overshoot,
                4,
                note(pb.alpha_mp, NOTE_METRIC),
            );
            r.num(
                k.td,
                &format!("{name}: α delay time, back to 0.5° (s)"),
                pb.alpha_td,
                info.delay_time,
                4,
                note(pb.alpha_td, NOTE_METRIC),
            );
        }
        Err(e) => {
            if !matches!(e, kendali::Error::NoSteadyState { .. }) {
                return Err(e.into());
            }
            let text = format!("not settled in {DURATION} s");
            r.text_row(
                k.ts,
                &format!("{name}: α settling time, |α| ≤ 0.02° for good (s)"),
                pb.alpha_ts,
                &text,
                note(pb.alpha_ts, NOTE_METRIC),
            );
            r.detail(crate::report::error_detail(&e));
            // Overshoot and delay time still exist when α has passed 0.5° and 0.1°.
            let past = rec.alpha.iter().copied().fold(f64::INFINITY, f64::min);
            r.num(
                k.mp,
                &format!("{name}: α overshoot past upright (% of 1°)"),
                pb.alpha_mp,
                100.0 * (-past).max(0.0),
                4,
                note(pb.alpha_mp, NOTE_METRIC),
            );
            let td = rec
                .t
                .iter()
                .zip(&rec.alpha)
                .find(|(_, a)| **a <= 0.5)
                .map_or(f64::NAN, |(t, _)| *t);
            r.num(
                k.td,
                &format!("{name}: α delay time, back to 0.5° (s, sample)"),
                pb.alpha_td,
                td,
                4,
                note(pb.alpha_td, NOTE_METRIC),
            );
        }
    }
    let last = rec.alpha.len() - 1;
    r.num(
        k.yss,
        &format!("{name}: α at {DURATION} s, the steady-state value (deg)"),
        pb.alpha_value,
        rec.alpha[last],
        6,
        note(pb.alpha_value, NOTE_VALUE),
    );
    r.num(
        k.ess,
        &format!("{name}: e_ss = 0 − α({DURATION} s), % of the 1° disturbance"),
        pb.alpha_ess,
        -100.0 * rec.alpha[last],
        4,
        note(pb.alpha_ess, NOTE_METRIC),
    );
    let (tp, peak) = rec
        .t
        .iter()
        .zip(&rec.theta)
        .fold((0.0_f64, 0.0_f64), |a, (t, th)| {
            if th.abs() > a.1.abs() {
                (*t, *th)
            } else {
                a
            }
        });
    r.num(
        k.theta_peak,
        &format!("{name}: θ peak excursion (deg, at {tp:.3} s)"),
        pb.theta_value,
        peak,
        4,
        if rec.theta[last].abs() < 0.02 {
            "θ swings and returns to its set point 0 under integral action"
        } else {
            "the arm runs away: sliding on α leaves θ without authority"
        },
    );
    match settles_within(&rec.t, &rec.theta, 0.02) {
        Some(ts) => r.num(
            k.theta_ts,
            &format!("{name}: θ settling time, |θ| ≤ 0.02° for good (s)"),
            pb.theta_ts,
            ts,
            4,
            note(pb.theta_ts, NOTE_METRIC),
        ),
        None => r.text_row(
            k.theta_ts,
            &format!("{name}: θ settling time, |θ| ≤ 0.02° for good (s)"),
            pb.theta_ts,
            &format!("not settled in {DURATION} s"),
            "the arm keeps turning (see θ at the end)",
        ),
    }
    r.num(
        k.theta_end,
        &format!("{name}: θ at {DURATION} s (deg)"),
        "–",
        rec.theta[last],
        4,
        "",
    );
    r.num(
        k.u_peak,
        &format!("{name}: peak |Vm| (V)"),
        "–",
        rec.u.iter().map(|v| v.abs()).fold(0.0, f64::max),
        3,
        "",
    );
    r.num(
        k.tv,
        &format!("{name}: chattering, total variation of Vm per second, 0–{DURATION} s (V/s)"),
        "–",
        rec.tv_per_second(0.0),
        2,
        "",
    );
    r.num(
        k.tv_tail,
        &format!("{name}: total variation of Vm per second, 10–{DURATION} s (V/s)"),
        "–",
        rec.tv_per_second(10.0),
        2,
        "",
    );
    Ok(())
}

/// Time at which a run at 1 kHz leaves the finite numbers (`NaN` if it does not diverge).
fn divergence_time<C: Controller<f64>>(p: &RotaryPendulum, c: &mut C) -> Res<f64> {
    match displacement(p, c, 1e-3, 5.0) {
        Ok(_) => Ok(f64::NAN),
        Err(kendali::Error::NonFiniteState { t }) => Ok(t),
        Err(e) => Err(e.into()),
    }
}

fn decimate(v: &[f64], step: usize) -> Vec<f64> {
    v.iter().step_by(step).copied().collect()
}

fn simulations(r: &mut Report, p: &RotaryPendulum, out: &Path) -> Res<()> {
    r.section(
        "Nonlinear pendulum: 1° displacement of α, Ts = 0.1 ms, 20 s (StepInfo from 1° to the set point 0)",
    );
    let keys = [
        Keys {
            ts: "sim.pid.ts",
            mp: "sim.pid.mp",
            td: "sim.pid.td",
            yss: "sim.pid.yss",
            ess: "sim.pid.ess",
            theta_peak: "sim.pid.theta_peak",
            theta_ts: "sim.pid.theta_ts",
            theta_end: "sim.pid.theta_end",
            u_peak: "sim.pid.u_peak",
            tv: "sim.pid.tv",
            tv_tail: "sim.pid.tv_tail",
            diverge_1khz: "sim.pid.diverge_1khz",
        },
        Keys {
            ts: "sim.spid01.ts",
            mp: "sim.spid01.mp",
            td: "sim.spid01.td",
            yss: "sim.spid01.yss",
            ess: "sim.spid01.ess",
            theta_peak: "sim.spid01.theta_peak",
            theta_ts: "sim.spid01.theta_ts",
            theta_end: "sim.spid01.theta_end",
            u_peak: "sim.spid01.u_peak",
            tv: "sim.spid01.tv",
            tv_tail: "sim.spid01.tv_tail",
            diverge_1khz: "sim.spid01.diverge_1khz",
        },
        Keys {
            ts: "sim.spid05.ts",
            mp: "sim.spid05.mp",
            td: "sim.spid05.td",
            yss: "sim.spid05.yss",
            ess: "sim.spid05.ess",
            theta_peak: "sim.spid05.theta_peak",
            theta_ts: "sim.spid05.theta_ts",
            theta_end: "sim.spid05.theta_end",
            u_peak: "sim.spid05.u_peak",
            tv: "sim.spid05.tv",
            tv_tail: "sim.spid05.tv_tail",
            diverge_1khz: "sim.spid05.diverge_1khz",
        },
        Keys {
            ts: "sim.spid09.ts",
            mp: "sim.spid09.mp",
            td: "sim.spid09.td",
            yss: "sim.spid09.yss",
            ess: "sim.spid09.ess",
            theta_peak: "sim.spid09.theta_peak",
            theta_ts: "sim.spid09.theta_ts",
            theta_end: "sim.spid09.theta_end",
            u_peak: "sim.spid09.u_peak",
            tv: "sim.spid09.tv",
            tv_tail: "sim.spid09.tv_tail",
            diverge_1khz: "sim.spid09.diverge_1khz",
        },
    ];
    // Section "Published analysis": PID, and sliding-PID per surface constant.
    let published = [
        Published {
            alpha_value: "5.19",
            alpha_ts: "0.5190",
            alpha_mp: "9.4664",
            alpha_td: "–",
            alpha_ess: "4.93",
            theta_value: "−4.73 (settles at), Mp 7.7107 %, e_ss 4.81 %",
            theta_ts: "0.4581",
        },
        Published {
            alpha_value: "–",
            alpha_ts: "–",
            alpha_mp: "–",
            alpha_td: "–",
            alpha_ess: "–",
            theta_value: "−4.58 (settles at)",
            theta_ts: "7.9936",
        },
        Published {
            alpha_value: "5.19",
            alpha_ts: "9.4766",
            alpha_mp: "0",
            alpha_td: "0.0788",
            alpha_ess: "4.98 (SPID)",
            theta_value: "−4.73 (settles at)",
            theta_ts: "8.5417",
        },
        Published {
            alpha_value: "5.10",
            alpha_ts: "5.1434",
            alpha_mp: "0",
            alpha_td: "0.0738",
            alpha_ess: "4.98 (SPID)",
            theta_value: "−4.88 (settles at)",
            theta_ts: "8.9735",
        },
    ];
    let mut records = Vec::new();
    let mut names = Vec::new();
    for (i, (k, pb)) in keys.iter().zip(&published).enumerate() {
        let (name, rec, t_div) = if i == 0 {
            let mut c = SummedLoops::new(study_pid(ALPHA_GAINS)?, 1, study_pid(THETA_GAINS)?, 0);
            let rec = Record::from_result(&displacement(p, &mut c, TS, DURATION)?);
            let mut c = SummedLoops::new(study_pid(ALPHA_GAINS)?, 1, study_pid(THETA_GAINS)?, 0);
            ("PID".to_string(), rec, divergence_time(p, &mut c)?)
        } else {
            let a = SURFACE_CONSTANTS[i - 1];
            let mk = || -> Res<_> {
                Ok(SummedLoops::new(
                    sliding(ALPHA_GAINS, a)?,
                    1,
                    sliding(THETA_GAINS, a)?,
                    0,
                ))
            };
            let rec = Record::from_result(&displacement(p, &mut mk()?, TS, DURATION)?);
            (
                format!("SPID a = {a}"),
                rec,
                divergence_time(p, &mut mk()?)?,
            )
        };
        report_run(r, &name, &rec, k, pb)?;
        r.num(
            k.diverge_1khz,
            &format!("{name} at Ts = 1 ms: time the state becomes non-finite (s)"),
            "–",
            t_div,
            3,
            "",
        );
        names.push(name);
        records.push(rec);
    }

    r.paragraph(format!(
        "Published comparison, PID vs sliding-PID: α t_s 0.5190 s vs 5.1597 s, Mp 9.4664 % vs 0 %, \
         e_ss 4.93 % vs 4.98 %; θ t_s 0.4581 s vs 5.8591 s, Mp 7.7107 % vs 0 %, e_ss 4.81 % vs \
         4.94 %. kendali, PID vs SPID a = 0.9 (the fastest sliding case): α t_s {:.4} s vs {:.4} s, \
         Mp {:.4} % vs {:.4} %, e_ss {:.4} % vs {:.4} %, t_d {:.4} s vs {:.4} s; θ settles in {:.4} s \
         under PID and is not held under SPID (θ(20 s) = {:.1}°); chattering {:.2} V/s vs {:.2} V/s \
         of total variation of Vm over 20 s.",
        r.value("sim.pid.ts"),
        r.value("sim.spid09.ts"),
        r.value("sim.pid.mp"),
        r.value("sim.spid09.mp"),
        r.value("sim.pid.ess"),
        r.value("sim.spid09.ess"),
        r.value("sim.pid.td"),
        r.value("sim.spid09.td"),
        r.value("sim.pid.theta_ts"),
        r.value("sim.spid09.theta_end"),
        r.value("sim.pid.tv"),
        r.value("sim.spid09.tv"),
    ));

    // α-SPID with the θ PID: the arm still runs away, so it is not the θ loop's sliding term.
    let mut c = SummedLoops::new(sliding(ALPHA_GAINS, 0.5)?, 1, study_pid(THETA_GAINS)?, 0);
    let mixed = Record::from_result(&displacement(p, &mut c, TS, DURATION)?);
    r.num(
        "sim.mixed05.theta_end",
        &format!("α SPID a = 0.5 with the θ PID: θ at {DURATION} s (deg)"),
        "–",
        mixed.theta[mixed.theta.len() - 1],
        4,
        "",
    );

    // The literal repeated kicks.
    r.section(
        "Literal \"1° every 5 s\" (kicks at 0, 5, 10, 15 s, controller state kept), Ts = 0.1 ms",
    );
    let kicked_pid = repeated_kicks(
        p,
        SummedLoops::new(study_pid(ALPHA_GAINS)?, 1, study_pid(THETA_GAINS)?, 0),
    )?;
    let kicked_spid = repeated_kicks(
        p,
        SummedLoops::new(sliding(ALPHA_GAINS, 0.5)?, 1, sliding(THETA_GAINS, 0.5)?, 0),
    )?;
    for (rec, name, ku, ka, kt) in [
        (
            &kicked_pid,
            "PID",
            "kick.pid.u_peak",
            "kick.pid.alpha_peak",
            "kick.pid.theta_end",
        ),
        (
            &kicked_spid,
            "SPID a = 0.5",
            "kick.spid05.u_peak",
            "kick.spid05.alpha_peak",
            "kick.spid05.theta_end",
        ),
    ] {
        r.num(
            ku,
            &format!("{name}: peak |Vm| (V)"),
            "–",
            rec.u.iter().map(|v| v.abs()).fold(0.0, f64::max),
            1,
            "",
        );
        r.num(
            ka,
            &format!("{name}: peak |α| (deg)"),
            "–",
            rec.alpha.iter().map(|v| v.abs()).fold(0.0, f64::max),
            4,
            "",
        );
        r.num(
            kt,
            &format!("{name}: θ at 20 s (deg)"),
            "–",
            rec.theta[rec.theta.len() - 1],
            4,
            "",
        );
    }
    r.paragraph(
        "Disturbance model. The study's \"1° disturbance every 5 s\" does not say where the \
         disturbance enters. Here it is a 1° displacement of the pendulum (α = 1°, rates zero) \
         with the loop at rest, simulated on the nonlinear model for 20 s at Ts = 0.1 ms (RK4, \
         zero-order hold); the controllers start with their memories on the first sample, so the \
         displacement does not also fire the derivative. The metrics are kendali's StepInfo on \
         the recovery read as a step from 1° to the set point 0: settling into ±0.02° (2 % of the \
         disturbance) for good, overshoot = swing past upright in % of 1°, delay time = back to \
         0.5°, steady-state value α(20 s), e_ss = 0 − α(20 s). Repeating the displacement every \
         5 s with the controller state kept makes the derivative differentiate a 1° jump: \
         hundreds of volts for the filtered PID, tens of kilovolts for the unfiltered sliding-PID \
         derivative — the table above — so the single displacement is used for the metrics."
            .to_string(),
    );
    r.paragraph(
        "Why the published metrics cannot be reproduced. A balanced pendulum has no equilibrium \
         with α ≠ 0 (at rest c·α'' − b·cos α·θ'' = d·sin α forces sin α = 0), and both loops \
         integrate their errors, so α and θ must return to 0: \"α settles at 5.19°\", \"θ at \
         −4.73°\" and e_ss ≈ 5 % cannot be steady states of the stated model and gains; the \
         study gives neither the disturbance model nor the reference of its percentages. The \
         published gains also diverge when the PIDs are sampled at 1 kHz (table above). With \
         kendali's sliding-PID the α integral channel slides on ė + a·e = 0, so α decays like e^(−a·t) (slow for a = 0.1) while the arm, whose loop \
         shares the one voltage, keeps turning: θ is not held (see θ at 20 s)."
            .to_string(),
    );

    // Plots: α and θ over 20 s (every 20th sample), Vm over the first 0.3 s (every sample).
    let t_dec = decimate(&records[0].t, 20);
    let alphas: Vec<Vec<f64>> = records.iter().map(|r| decimate(&r.alpha, 20)).collect();
    let thetas: Vec<Vec<f64>> = records.iter().map(|r| decimate(&r.theta, 20)).collect();
    let series = |ys: &[Vec<f64>]| -> Vec<(String, Vec<f64>)> {
        names.iter().cloned().zip(ys.iter().cloned()).collect()
    };
    let svg = |s: &[(String, Vec<f64>)], t: &[f64], o: PlotOptions| -> kendali::Result<String> {
        let v: Vec<(&str, &[f64], &[f64])> = s
            .iter()
            .map(|(n, y)| (n.as_str(), t, y.as_slice()))
            .collect();
        time_responses_svg_with(&v, &o)
    };
    let opts = |title: &str, y: &str| PlotOptions::new().title(title).y_label(y);
    r.write_file(
        out,
        "alpha_pid_vs_spid.svg",
        &svg(
            &series(&alphas),
            &t_dec,
            opts(
                "Pendulum after a 1° displacement: PID vs sliding-PID",
                "Pendulum angle α (deg)",
            ),
        )?,
    )?;
    r.write_file(
        out,
        "theta_pid_vs_spid.svg",
        &svg(
            &series(&thetas),
            &t_dec,
            opts(
                "Arm after a 1° displacement of the pendulum: PID vs sliding-PID",
                "Arm angle θ (deg)",
            ),
        )?,
    )?;
    let n_u = (0.3 / TS).round() as usize + 1;
    let t_u = records[0].t[..n_u].to_vec();
    let us: Vec<Vec<f64>> = records.iter().map(|r| r.u[..n_u].to_vec()).collect();
    let o = opts(
        "Motor voltage, first 0.3 s: PID vs sliding-PID",
        "Motor voltage Vm (V)",
    );
    r.write_file(out, "u_pid_vs_spid.svg", &svg(&series(&us), &t_u, o)?)?;
    Ok(())
}

// ---------------------------------------------------------------------------------------------
// Modern control: LQR with a Kalman filter

/// Sample time of the LQR + Kalman loop (1 kHz, where the study's PID gains diverge).
pub const TS_LQG: f64 = 1e-3;
/// Standard deviation of the angle sensors' noise in the noisy run (deg).
pub const SENSOR_NOISE_DEG: f64 = 0.02;
/// Motor voltage limit of the LQG loop (V).
pub const V_MAX: f64 = 10.0;

/// The loop gain at the plant input of a sampled output-feedback controller, `L = −R·G`
/// (R from y to u with its own sign), as a SISO transfer function.
fn input_loop(g: &StateSpace, reg: &StateSpace) -> Res<TransferFunction> {
    let l = g.series(reg)?; // u → y → u'
    let neg = StateSpace::with_sample_time(
        l.a().clone(),
        l.b().clone(),
        -l.c(),
        -l.d(),
        l.sample_time(),
    )?;
    Ok(neg
        .minimal_realization(f64::EPSILON.sqrt())?
        .to_transfer_function(0, 0)?)
}

/// The runtime controller of the LQG run: steady-state Kalman filter (current-estimator form)
/// and LQR state feedback, limited to ±V_MAX.
type Lqg = kendali::control::ObserverController<
    f64,
    kendali::control::KalmanFilter<f64, 4, 1, 2>,
    4,
    1,
    2,
    2,
>;

/// Study 3 with modern control: LQR on the upright linearisation and a steady-state Kalman
/// filter estimating the rates from the two measured angles, sampled at 1 kHz, on the
/// nonlinear pendulum with the same 1° displacement as the PID and sliding-PID runs.
fn modern_control(r: &mut Report, p: &RotaryPendulum, out: &Path) -> Res<()> {
    use kendali::control::{
        KalmanFilter, ObserverController, StateFeedback, StateFeedbackOptions, TrackedOutput,
    };
    use kendali::design::{dlqe, dlqr, fixed_matrix};
    use kendali::simulate::MeasurementNoise;
    r.section(
        "Modern control: LQR + Kalman filter at 1 kHz on the nonlinear pendulum (same 1° displacement, 20 s)",
    );
    let lin = linearize(p, &[0.0; 4], &[0.0])?;
    let sysd = lin.c2d(TS_LQG, Discretization::Zoh)?;
    // Bryson's rule: θ ≤ 30°, α ≤ 5°, θ' ≤ 2 rad/s, α' ≤ 10 rad/s; |Vm| ≤ 1 V (a gentle
    // loop: the 1° recovery then stays below half the voltage limit).
    let max = [30.0 * DEG, 5.0 * DEG, 2.0, 10.0];
    let q = DMatrix::from_diagonal(&nalgebra::DVector::from_iterator(
        4,
        max.iter().map(|m| 1.0 / (m * m)),
    ));
    let rw = DMatrix::from_element(1, 1, 1.0);
    let lq = dlqr(&sysd, &q, &rw)?;
    // Kalman filter: process noise on the accelerations, sensor noise on both angles.
    let sigma = SENSOR_NOISE_DEG * DEG;
    let qn = DMatrix::from_diagonal(&nalgebra::DVector::from_vec(vec![1e-9, 1e-9, 1e-4, 1e-4]));
    let rn = DMatrix::identity(2, 2) * (sigma * sigma);
    let kf = dlqe(&sysd, &qn, &rn)?;
    let m = kf
        .innovation_gain
        .clone()
        .ok_or("dlqe gives an innovation gain for a discrete model")?;
    let model = sysd.to_fixed::<4, 1, 2>()?;
    let (k_fixed, m_fixed) = (fixed_matrix::<1, 4>(&lq.k)?, fixed_matrix::<4, 2>(&m)?);
    let make = || -> Res<Lqg> {
        let filter = KalmanFilter::steady_state(model.clone(), m_fixed, [0.0; 4])?;
        let options = StateFeedbackOptions {
            output_min: [-V_MAX],
            output_max: [V_MAX],
            ..Default::default()
        };
        let feedback = StateFeedback::<f64, 4, 1, 2>::new(k_fixed, options)?;
        Ok(ObserverController::new(
            feedback,
            filter,
            TrackedOutput::Estimate,
        )?)
    };
    let k_text =
        lq.k.iter()
            .map(|v| format!("{v:.4}"))
            .collect::<Vec<_>>()
            .join(", ");
    r.text_row(
        "lqg.k",
        "LQR gain K = [k_θ, k_α, k_θ', k_α'] (V/rad, V·s/rad)",
        "–",
        &format!("[{k_text}]"),
        "",
    );
    r.num(
        "lqg.riccati_residual",
        "LQR: relative residual of the discrete Riccati solution",
        "–",
        lq.residual,
        17,
        "",
    );
    let slowest = lq
        .closed_loop_poles
        .iter()
        .map(|z| z.norm())
        .fold(0.0, f64::max);
    r.num(
        "lqg.lqr_tau",
        "LQR: slowest closed-loop time constant −Ts/ln|z| (s)",
        "–",
        -TS_LQG / slowest.ln(),
        4,
        "",
    );
    let est = kf
        .estimator_poles
        .iter()
        .map(|z| z.norm())
        .fold(0.0, f64::max);
    r.num(
        "lqg.kf_tau",
        "Kalman filter: slowest estimator time constant (s)",
        "–",
        -TS_LQG / est.ln(),
        4,
        "",
    );

    // Margins at the plant input of the implemented (current-estimator) controller:
    // x̂⁻[k+1] = (A − BK)(I − MC)·x̂⁻ + (A − BK)M·y, u = −K(I − MC)·x̂⁻ − KM·y.
    let (a, b, c) = (sysd.a(), sysd.b(), sysd.c());
    let i_mc = DMatrix::identity(4, 4) - &m * c;
    let abk = a - b * &lq.k;
    let reg = StateSpace::new_discrete(
        &abk * &i_mc,
        &abk * &m,
        -(&lq.k * &i_mc),
        -(&lq.k * &m),
        TS_LQG,
    )?;
    let l_lqg = input_loop(&sysd, &reg)?;
    let mg = margins(&l_lqg)?;
    // The study's two PIDs (continuous, with the derivative filter) at the same point.
    let t_pid = study_pid(THETA_GAINS)?.to_transfer_function()?;
    let a_pid = study_pid(ALPHA_GAINS)?.to_transfer_function()?;
    let h = controller_pair(&t_pid, &a_pid)?;
    let l_pid = lin
        .series(&h)?
        .minimal_realization(f64::EPSILON.sqrt())?
        .to_transfer_function(0, 0)?;
    let mp = margins(&l_pid)?;
    let (ag, ap) = (all_margins(&l_lqg)?, all_margins(&l_pid)?);
    for (key, name, m, a) in [
        ("lqg", "LQR + Kalman (1 kHz)", &mg, &ag),
        ("pidloop", "study PIDs (continuous)", &mp, &ap),
    ] {
        // Both sides of the gain interval: the open loops are unstable, so a gain decrease
        // destabilises them too (the phase crossovers with |L| > 1).
        let up = a
            .gain_margins
            .iter()
            .map(|g| g.gain_margin_db)
            .filter(|&d| d > 0.0)
            .fold(f64::INFINITY, f64::min);
        let down = a
            .gain_margins
            .iter()
            .filter(|g| g.frequency > 0.0)
            .map(|g| g.gain_margin_db)
            .filter(|&d| d < 0.0)
            .fold(f64::NEG_INFINITY, f64::max);
        r.num(
            format!("{key}.gm_up_db"),
            &format!("{name}: gain increase margin at the plant input (dB)"),
            "–",
            up,
            2,
            "",
        );
        r.num(
            format!("{key}.gm_down_db"),
            &format!("{name}: gain decrease margin at the plant input (dB)"),
            "–",
            down,
            2,
            "",
        );
        r.num(
            format!("{key}.gm_db"),
            &format!("{name}: gain margin at the plant input (dB)"),
            "–",
            m.gain_margin_db,
            2,
            "",
        );
        r.num(
            format!("{key}.pm"),
            &format!("{name}: phase margin at the plant input (deg)"),
            "–",
            m.phase_margin_deg,
            2,
            "",
        );
        r.num(
            format!("{key}.sm"),
            &format!("{name}: stability margin min |1 + L| at the plant input (1/Ms)"),
            "–",
            m.stability_margin,
            4,
            "",
        );
    }

    // The nonlinear runs: noise-free and with sensor noise, 1° displacement, 20 s.
    let opts = |noise: Option<MeasurementNoise>| SimulationOptions {
        sample_time: TS_LQG,
        duration: DURATION,
        noise,
        ..Default::default()
    };
    let clean = Record::from_result(&simulate(
        p,
        &mut make()?,
        [0.0, DEG, 0.0, 0.0],
        &opts(None),
    )?);
    let noisy_noise = MeasurementNoise {
        std_dev: vec![sigma],
        seed: 3,
    };
    let noisy = Record::from_result(&simulate(
        p,
        &mut make()?,
        [0.0, DEG, 0.0, 0.0],
        &opts(Some(noisy_noise)),
    )?);
    let none = Published {
        alpha_value: "–",
        alpha_ts: "–",
        alpha_mp: "–",
        alpha_td: "–",
        alpha_ess: "–",
        theta_value: "–",
        theta_ts: "–",
    };
    report_run(
        r,
        "LQR + Kalman",
        &clean,
        &Keys {
            ts: "lqg.ts",
            mp: "lqg.mp",
            td: "lqg.td",
            yss: "lqg.yss",
            ess: "lqg.ess",
            theta_peak: "lqg.theta_peak",
            theta_ts: "lqg.theta_ts",
            theta_end: "lqg.theta_end",
            u_peak: "lqg.u_peak",
            tv: "lqg.tv",
            tv_tail: "lqg.tv_tail",
            diverge_1khz: "lqg.diverge_1khz",
        },
        &none,
    )?;
    let tail_std = |v: &[f64]| {
        let k0 = v.len() / 2;
        let tail = &v[k0..];
        let mean = tail.iter().sum::<f64>() / tail.len() as f64;
        (tail.iter().map(|x| (x - mean) * (x - mean)).sum::<f64>() / tail.len() as f64).sqrt()
    };
    r.num(
        "lqg.noisy.alpha_std",
        &format!(
            "LQR + Kalman, {SENSOR_NOISE_DEG}° sensor noise: std of the true α over 10–20 s (deg)"
        ),
        "–",
        tail_std(&noisy.alpha),
        5,
        "",
    );
    r.num(
        "lqg.noisy.theta_std",
        &format!(
            "LQR + Kalman, {SENSOR_NOISE_DEG}° sensor noise: std of the true θ over 10–20 s (deg)"
        ),
        "–",
        tail_std(&noisy.theta),
        5,
        "",
    );
    r.num(
        "lqg.noisy.tv",
        &format!("LQR + Kalman, {SENSOR_NOISE_DEG}° sensor noise: total variation of Vm per second (V/s)"),
        "–",
        noisy.tv_per_second(0.0),
        2,
        "",
    );
    r.num(
        "lqg.noisy.u_peak",
        &format!("LQR + Kalman, {SENSOR_NOISE_DEG}° sensor noise: peak |Vm| (V)"),
        "–",
        noisy.u.iter().map(|v| v.abs()).fold(0.0, f64::max),
        3,
        "",
    );
    r.paragraph(format!(
        "Which wins. On the same 1° displacement of the nonlinear pendulum, the LQR with a \
         steady-state Kalman filter (both designed by the crate on the upright linearisation, \
         sampled at 1 kHz where the study's PID gains diverge) settles α in {:.3} s — swinging \
         {:.2} % of the 1° past upright, because the arm must run under the pendulum to catch it \
         — and brings the arm back (θ peak {:.2}°, θ(20 s) = {:.4}°), with a peak of \
         {:.2} V and {:.2} V/s of total variation of Vm; the study's PID needs 10 kHz and settles \
         α in {:.3} s ({:.2} % overshoot, {:.1} V/s), and the sliding-PID (a = 0.9) settles α in \
         {:.3} s but lets the arm run away with {:.0} V/s of chattering. At the plant input the \
         LQG loop tolerates gain changes from {:.1} dB to +{:.1} dB (the open loop is unstable, \
         so a gain decrease destabilises too), {:.1}° of phase margin and min |1 + L| = {:.3}, \
         against {:.1} dB to +{:.1} dB, {:.1}° and {:.3} for the two PIDs. With {SENSOR_NOISE_DEG}° noise on both angle sensors the LQG \
         holds α to {:.4}° (std) with {:.1} V/s of voltage activity. The LQR wins because it \
         uses both angles and both rates in one gain computed from the coupled model, so the \
         arm and the pendulum are controlled together instead of by two loops fighting over one \
         voltage; the Kalman filter supplies the rates without differentiating noisy angles.",
        r.value("lqg.ts"),
        r.value("lqg.mp"),
        r.value("lqg.theta_peak"),
        r.value("lqg.theta_end"),
        r.value("lqg.u_peak"),
        r.value("lqg.tv"),
        r.value("sim.pid.ts"),
        r.value("sim.pid.mp"),
        r.value("sim.pid.tv"),
        r.value("sim.spid09.ts"),
        r.value("sim.spid09.tv"),
        r.value("lqg.gm_down_db"),
        r.value("lqg.gm_up_db"),
        r.value("lqg.pm"),
        r.value("lqg.sm"),
        r.value("pidloop.gm_down_db"),
        r.value("pidloop.gm_up_db"),
        r.value("pidloop.pm"),
        r.value("pidloop.sm"),
        r.value("lqg.noisy.alpha_std"),
        r.value("lqg.noisy.tv"),
    ));
    let t_dec = decimate(&clean.t, 2);
    let a_clean = decimate(&clean.alpha, 2);
    let a_noisy = decimate(&noisy.alpha, 2);
    let th_clean = decimate(&clean.theta, 2);
    let v: Vec<(&str, &[f64], &[f64])> = vec![
        ("α, no noise (deg)", &t_dec, &a_clean),
        ("α, 0.02° sensor noise (deg)", &t_dec, &a_noisy),
        ("θ, no noise (deg)", &t_dec, &th_clean),
    ];
    let o = PlotOptions::new()
        .title("LQR with Kalman filter after a 1° displacement (nonlinear pendulum)")
        .y_label("Angle (deg)");
    r.write_file(
        out,
        "lqg_displacement.svg",
        &time_responses_svg_with(&v, &o)?,
    )?;
    Ok(())
}
