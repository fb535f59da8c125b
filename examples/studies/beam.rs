//! Study 1 — the twin-propeller balancing beam tuned with Chien-Hrones-Reswick (CHR),
//! redone from its stated inputs (`dual-rotor-beam.md`).
//!
//! Steps, each printed as "published | kendali | note":
//! 1. the linearisation G(s) = (L/j)/(s² + (B/j)·s) of the published beam, and how the
//!    study's 9.5 arose (L = 3.15 instead of 0.315);
//! 2. the reaction curve: the plant integrates, so `K = y_ss/x_ss` does not exist
//!    (kendali returns `NoSteadyState`); what the plant does give (an IPDT model whose dead
//!    time is the study's L = 0.33 = j/B), and why K = 6.326, T = 0.22 cannot be read from it;
//! 3. CHR from the study's K, L, T by the correct table (Åström & Hägglund 1995, Tables 4.4,
//!    4.5: all four variants, P/PI/PID), the study's own arithmetic reproduced by name
//!    ([`chr_pid_as_the_study_computed`]), and CHR from the identified IPDT model;
//! 4. closed-loop step metrics on the linear loop and on the nonlinear beam with an unequal
//!    load, for the study's published gains and kendali's, set points 1, 3, 4;
//! 5. the study's sampled response, its abstract and its open-loop table against all this.
//!
//! Every published number is copied below as a literal, with the study section it is from.

use crate::report::{self, Report};
use kendali::control::{DerivativeFilter, ParallelGains, Pid, PidOptions};
use kendali::frequency::{logspace, margins, max_sensitivity};
use kendali::linearize;
use kendali::plants::DualRotorBeam;
use kendali::plot::{bode_svg_with, pole_zero_svg_with, time_responses_svg_with, PlotOptions};
use kendali::simulate::{simulate, Signal, SimulationOptions};
use kendali::tuning::{
    chien_hrones_reswick, ChrOvershoot, ChrResponse, ControllerType, FopdtParameters, StepTest,
};
use kendali::{Error as KError, StepInfo, StepInfoOptions, TransferFunction};
use std::error::Error;
use std::path::Path;

// ---- Published figures (dual-rotor-beam.md) ------------------------------------------------

/// § Linearisation: the published transfer function 9.5/(s² + 3.0303·s).
const PUBLISHED_NUMERATOR: f64 = 9.5;
/// § Linearisation: the published pole coefficient B/j.
const PUBLISHED_POLE: f64 = 3.0303;
/// § Linearisation: the study's own arithmetic, "(3.15/0.33)": L entered as 3.15.
const STUDY_L_AS_ENTERED: f64 = 3.15;

/// § Method: the reaction-curve reading. K = y_ss/x_ss.
pub const K_STUDY: f64 = 6.326;
/// § Method: dead time L (s).
pub const L_STUDY: f64 = 0.33;
/// § Method: time constant T (s).
pub const T_STUDY: f64 = 0.22;
/// § Method: a = K·L/T.
const A_STUDY: f64 = 9.489;
/// § Method: the study's "Kp = 0.95 × a".
const KP_STUDY_COMPUTED: f64 = 9.014;
/// § Method: the study's "Ti = 2.4 × 0.22".
const TI_STUDY_COMPUTED: f64 = 0.528;
/// § Method: the study's "Td = 0.42 × 0.33".
const TD_STUDY_COMPUTED: f64 = 0.138;
/// § Method: the gains the study reports and simulates: Kp 9.01, Ki 0.52, Kd 0.13.
pub const STUDY_GAINS: ParallelGains<f64> = ParallelGains {
    kp: 9.01,
    ki: 0.52,
    kd: 0.13,
};

/// § Published results, closed loop: (set point, Mp, t_p, t_r, e_ss, t_s, t_d).
pub const TABLE: [[f64; 7]; 3] = [
    [1.0, 1.17, 5.51, 3.4, 0.99, 13.8, 1.8],
    [3.0, 3.54, 6.6, 4.16, 0.99, 14.0, 2.41],
    [4.0, 4.7, 7.3, 4.3, 0.99, 17.6, 3.16],
];
/// § Published results, open loop vs closed loop: open-loop Mp, t_r, t_p.
const OPEN_LOOP: [(&str, f64); 3] = [("Mp", 8.0), ("t_r", 3.6), ("t_p", 24.7)];
/// § Published results: the sampled closed-loop step response (t, y).
pub const SAMPLES: [(f64, f64); 15] = [
    (0.1, 0.17),
    (0.2, 0.59),
    (0.3, 0.91),
    (0.4, 1.08),
    (0.5, 1.16),
    (0.6, 1.18),
    (0.7, 1.17),
    (0.8, 1.14),
    (0.9, 1.11),
    (1.0, 1.09),
    (1.1, 1.06),
    (1.2, 1.04),
    (1.3, 1.02),
    (1.4, 1.01),
    (1.5, 1.00),
];
/// § Published results, abstract: Ess 0.99 %, max overshoot 3.13 %, t_d 2.45 s, t_r 3.95 s,
/// t_s(5 %) 0.75 s.
const ABSTRACT: [f64; 5] = [0.99, 3.13, 2.45, 3.95, 0.75];

// ---- Choices of this example (not in the study) ----------------------------------------------

/// The extra load on the left arm for the nonlinear runs, kg (the study names a load case
/// but gives no mass).
pub const LOAD_MASS: f64 = 0.1;
/// Set points of the table, in the model's unit (rad; the study gives none).
pub const SETPOINTS: [f64; 3] = [1.0, 3.0, 4.0];

// ---- Helpers -----------------------------------------------------------------------------------

/// `x` cut (not rounded) to `decimals` decimals, as the study prints.
pub fn truncate(x: f64, decimals: i32) -> f64 {
    let f = 10f64.powi(decimals);
    (x * f + 1e-9).floor() / f
}

/// Whether `value` rounds to `published` at the published number of decimals.
fn agrees(published: f64, value: f64, decimals: i32) -> bool {
    let f = 10f64.powi(decimals);
    ((value * f).round() - (published * f).round()).abs() < 0.5
}

/// The PID gains as the study computed them from a = K·L/T: `Kp = 0.95·a` (multiplied
/// instead of divided), `Ti = 2.4·T` (its table's time base), `Td = 0.42·L`. Offered under
/// this explicit name only to reproduce the study's 9.014 / 0.528 / 0.138; the correct rule is
/// [`chien_hrones_reswick`].
pub fn chr_pid_as_the_study_computed(model: &FopdtParameters) -> (f64, f64, f64) {
    let a = model.gain * model.dead_time / model.time_constant;
    (0.95 * a, 2.4 * model.time_constant, 0.42 * model.dead_time)
}

/// The ideal PID C(s) = (Kd·s² + Kp·s + Ki)/s.
fn pid_tf(g: ParallelGains<f64>) -> Result<TransferFunction, KError> {
    TransferFunction::new(&[g.kd, g.kp, g.ki], &[1.0, 0.0])
}

/// Loop L = C·G and closed loop T = L/(1 + L).
fn loops(
    plant: &TransferFunction,
    g: ParallelGains<f64>,
) -> Result<(TransferFunction, TransferFunction), KError> {
    let l = pid_tf(g)?.series(plant)?;
    let t = l.feedback_unity()?;
    Ok((l, t))
}

/// Step metrics with both settling bands, conventions as in `kendali::metrics`.
#[derive(Clone, Copy, Debug)]
pub struct Metrics {
    /// Peak value y_max (in set-point units).
    pub peak: f64,
    /// Overshoot, % of the step.
    pub overshoot: f64,
    /// Peak time.
    pub peak_time: f64,
    /// Rise time 0–100 % (first crossing of the final value), NaN if never reached.
    pub rise_0_100: f64,
    /// Rise time 10–90 %.
    pub rise_10_90: f64,
    /// Delay time (50 %).
    pub delay: f64,
    /// Settling time ±2 %.
    pub settling_2: f64,
    /// Settling time ±5 %.
    pub settling_5: f64,
    /// Steady-state error r − y(∞) (end of record for simulations).
    pub error: f64,
}

fn metrics_from(i2: StepInfo, i5: StepInfo, error: f64) -> Metrics {
    Metrics {
        peak: i2.peak,
        overshoot: i2.overshoot,
        peak_time: i2.peak_time,
        rise_0_100: i2.rise_time_0_100.unwrap_or(f64::NAN),
        rise_10_90: i2.rise_time,
        delay: i2.delay_time,
        settling_2: i2.settling_time.unwrap_or(f64::NAN),
        settling_5: i5.settling_time.unwrap_or(f64::NAN),
        error,
    }
}

/// Metrics of a closed-loop transfer function's unit step (exact LTI response).
pub fn metrics_of(cl: &TransferFunction) -> Result<Metrics, KError> {
    let opts = |band| StepInfoOptions {
        settling_band: band,
        setpoint: Some(1.0),
        ..Default::default()
    };
    let i2 = StepInfo::from_transfer_function(cl, opts(0.02))?;
    let i5 = StepInfo::from_transfer_function(cl, opts(0.05))?;
    let error = i2.steady_state_error.unwrap_or(f64::NAN);
    Ok(metrics_from(i2, i5, error))
}

/// Metrics of a sampled response to a step of size `r`, measured against y_f = r.
pub fn metrics_of_samples(t: &[f64], y: &[f64], r: f64) -> Result<Metrics, KError> {
    let opts = |band| StepInfoOptions {
        settling_band: band,
        y_final: Some(r),
        y_initial: Some(0.0),
        setpoint: Some(r),
        ..Default::default()
    };
    let i2 = StepInfo::from_samples(t, y, opts(0.02))?;
    let i5 = StepInfo::from_samples(t, y, opts(0.05))?;
    if i2.settling_time.is_none() {
        // the study's tables need a settling time: an unsettled run is reported as such
        return Err(KError::NoSteadyState {
            reason: "the response is outside the settling band at the end of the record",
        });
    }
    Ok(metrics_from(i2, i5, r - y[y.len() - 1]))
}

/// One gain set of the closed-loop comparison.
struct GainSet {
    key: &'static str,
    label: &'static str,
    gains: ParallelGains<f64>,
    /// Controller sample time and simulated time of the nonlinear runs.
    sample_time: f64,
    duration: f64,
}

/// The nonlinear beam with `r` as set point: ideal PID (no derivative filter, derivative on
/// the error like the linear loop), sampled at `ts`, the set-point step at t = ts so the
/// derivative acts on it as in the linear loop; the trim thrust (M1 − M2)·g at θ = 0 is fed
/// forward as a constant input disturbance, so the beam starts at rest. Returns (t, θ) from
/// the step on (t from 0).
pub fn nonlinear_step(
    beam: &DualRotorBeam,
    gains: ParallelGains<f64>,
    r: f64,
    ts: f64,
    duration: f64,
) -> Result<(Vec<f64>, Vec<f64>), Box<dyn Error>> {
    let options = PidOptions {
        derivative_filter: DerivativeFilter::None,
        ..PidOptions::default()
    };
    let mut pid = Pid::new(gains, options)?;
    let sim = SimulationOptions {
        sample_time: ts,
        duration: duration + ts,
        setpoint: vec![Signal::step(ts, r)],
        input_disturbance: vec![Signal::step(0.0, beam.equilibrium_input(0.0))],
        ..Default::default()
    };
    let res = simulate(beam, &mut pid, [0.0, 0.0], &sim)?;
    let t: Vec<f64> = res.t()[1..].iter().map(|v| v - ts).collect();
    Ok((t, res.y(0)[1..].to_vec()))
}

/// The open-loop unit-step response y(t) = Kv·(t − τ·(1 − e^(−t/τ))) of (L/j)/(s² + (B/j)s),
/// Kv = L/B, τ = j/B, and its slope y'(t) = Kv·(1 − e^(−t/τ)).
fn open_loop_closed_form(kv: f64, tau: f64, t: f64) -> (f64, f64) {
    let e = (-t / tau).exp();
    (kv * (t - tau * (1.0 - e)), kv * (1.0 - e))
}

/// The time at which the open-loop step response reaches `level` (bisection on the closed form).
pub fn time_to_reach(kv: f64, tau: f64, level: f64) -> f64 {
    let (mut lo, mut hi) = (0.0, 1.0);
    while open_loop_closed_form(kv, tau, hi).0 < level {
        hi *= 2.0;
    }
    for _ in 0..200 {
        let mid = 0.5 * (lo + hi);
        if open_loop_closed_form(kv, tau, mid).0 < level {
            lo = mid;
        } else {
            hi = mid;
        }
    }
    0.5 * (lo + hi)
}

/// A value cell for an error (a short phrase; its full text goes in the row's footnote).
fn err_text(e: &KError) -> String {
    report::short_error(e)
}

/// Attaches the full text of a failed value to the last row.
fn err_detail<T>(r: &mut Report, result: &Result<T, KError>) {
    if let Err(e) = result {
        r.detail(report::error_detail(e));
    }
}

// ---- The study -----------------------------------------------------------------------------

/// Runs the study and returns its report (files go under `out`).
pub fn run(out: &Path) -> Result<Report, Box<dyn Error>> {
    let mut r =
        Report::new("Study 1 — twin-propeller balancing beam tuned with Chien-Hrones-Reswick");
    let beam = DualRotorBeam::published();
    let (lh, j, b) = (beam.half_length(), beam.inertia(), beam.damping());

    // ---- 1. Model and linearisation -------------------------------------------------------
    r.section("Linearisation at θ0 = 0 (§ Linearisation): G(s) = (L/j)/(s² + (B/j)·s), L = 0.315 m, j = 0.33 kg·m², B = 1");
    let g = linearize(&beam, &[0.0, 0.0], &[0.0])?.to_transfer_function(0, 0)?;
    let (num, den) = (g.num().coeffs(), g.den().coeffs());
    let gain = num[num.len() - 1] / den[0];
    let pole = den[1] / den[0];
    r.num(
        "lin.gain",
        "numerator L/j = 0.315/0.33 (1/(kg·m))",
        &format!("{PUBLISHED_NUMERATOR}"),
        gain,
        4,
        "the study divided 3.15 by 0.33: L = 31.5 cm entered as 3.15 instead of 0.315 m (factor 10)",
    );
    let study_gain = STUDY_L_AS_ENTERED / j;
    r.num(
        "lin.gain_as_study",
        "the study's arithmetic 3.15/0.33",
        &format!("{PUBLISHED_NUMERATOR}"),
        study_gain,
        3,
        if agrees(PUBLISHED_NUMERATOR, study_gain, 1) {
            ""
        } else {
            "does not reproduce the published numerator"
        },
    );
    r.num(
        "lin.pole",
        "pole coefficient B/j (1/s)",
        &format!("{PUBLISHED_POLE}"),
        pole,
        4,
        "",
    );
    r.num(
        "lin.dc_den",
        "constant denominator coefficient (0 ⇒ pole at s = 0)",
        "0",
        den[2],
        4,
        "",
    );
    let loaded = beam.with_masses(LOAD_MASS, 0.0)?;
    let theta0: f64 = 0.3;
    let a21 = linearize(&loaded, &[theta0, 0.0], &[loaded.equilibrium_input(theta0)])?.a()[(1, 0)];
    let a21_formula = lh * 9.81 * theta0.sin() * LOAD_MASS / j;
    r.num(
        "lin.a21_loaded",
        "A(2,1) at θ0 = 0.3 rad, M1 − M2 = 0.1 kg (1/s²)",
        &format!("L·g·sinθ0·(M1−M2)/j = {a21_formula:.4}"),
        a21,
        4,
        "",
    );
    r.paragraph(format!(
        "G(s), kendali's linearisation of the published beam:\n{:.4}\n\nthe study's G(s):\n{}",
        g.display(),
        TransferFunction::new(&[PUBLISHED_NUMERATOR], &[1.0, PUBLISHED_POLE, 0.0])?.display()
    ));

    // ---- 2. Reaction curve ------------------------------------------------------------------
    r.section("Reaction curve (§ Method): K, L, T from the open-loop step response");
    let kv = lh / b; // velocity gain of the asymptote, rad/(N·s)
    let tau = j / b;
    let ol_step = StepInfo::from_transfer_function(&g, StepInfoOptions::default());
    r.text_row(
        "ol.stepinfo",
        "StepInfo of the open-loop step (y_ss)",
        "K = y_ss/x_ss = 6.326",
        &match &ol_step {
            Ok(i) => format!("y_ss = {:.4}", i.steady_state),
            Err(e) => err_text(e),
        },
        "G has a pole at s = 0 (integrator): the step response is a ramp, y_ss does not exist",
    );
    err_detail(&mut r, &ol_step);
    let t_rec = kendali::response::linspace(0.0, 10.0, 2001)?;
    let y_rec = g.step_response(&t_rec)?.output(0);
    let closed_form_dev = t_rec
        .iter()
        .zip(&y_rec)
        .map(|(&t, &y)| (open_loop_closed_form(kv, tau, t).0 - y).abs())
        .fold(0.0, f64::max);
    r.num(
        "ol.closed_form_dev",
        "max |Kv·(t − τ(1 − e^(−t/τ))) − kendali step response|, 0–10 s",
        "–",
        closed_form_dev,
        12,
        "",
    );
    let test = StepTest::new(&t_rec, &y_rec, 1.0)?;
    let tangent = test.inflection_tangent();
    r.text_row(
        "ol.tangent",
        "tangent at the inflection point (StepTest)",
        "L = 0.33, T = 0.22",
        &match &tangent {
            Ok(id) => format!(
                "K = {:.4}, L = {:.4}, T = {:.4}",
                id.model.gain, id.model.dead_time, id.model.time_constant
            ),
            Err(e) => err_text(e),
        },
        "a ramp has no final value and no inflection point (y'' = (Kv/τ)·e^(−t/τ) > 0 for all t)",
    );
    err_detail(&mut r, &tangent);
    let ipdt = test.ipdt()?.model;
    r.num(
        "ipdt.kv",
        "IPDT velocity gain Kv = slope of the asymptote = L/B (rad/(N·s))",
        "–",
        ipdt.velocity_gain,
        4,
        "",
    );
    r.num(
        "ipdt.l",
        "IPDT dead time = asymptote's intercept = j/B (s)",
        &format!("L = {L_STUDY}"),
        ipdt.dead_time,
        4,
        "",
    );
    let pub_rec = TransferFunction::new(&[PUBLISHED_NUMERATOR], &[1.0, PUBLISHED_POLE, 0.0])?
        .step_response(&t_rec)?
        .output(0);
    let ipdt_pub = StepTest::new(&t_rec, &pub_rec, 1.0)?.ipdt()?.model;
    r.num(
        "ipdt.kv_published_g",
        "IPDT Kv of the study's G = 9.5/3.0303",
        "–",
        ipdt_pub.velocity_gain,
        4,
        "",
    );
    r.num(
        "ipdt.l_published_g",
        "IPDT dead time of the study's G",
        &format!("L = {L_STUDY}"),
        ipdt_pub.dead_time,
        4,
        "",
    );
    let t_k = time_to_reach(kv, tau, K_STUDY);
    r.num(
        "ol.t_at_k",
        "record length at which y(t) = 6.326 (correct G), s",
        "K = 6.326",
        t_k,
        3,
        "not a natural horizon: K = 6.326 is not reproducible from the stated plant",
    );
    let kv_pub = PUBLISHED_NUMERATOR / PUBLISHED_POLE;
    let t_k_pub = time_to_reach(kv_pub, 1.0 / PUBLISHED_POLE, K_STUDY);
    r.num(
        "ol.t_at_k_published_g",
        "record length at which y(t) = 6.326 (study's G), s",
        "K = 6.326",
        t_k_pub,
        3,
        "not a natural horizon either: not reproducible from the study's own G",
    );
    // A tangent drawn at the end t_e of a finite record (where a ramp is steepest):
    // L' = t_e − y/y', T' = y/y', so L' + T' = t_e. L = 0.33 and T = 0.22 need t_e = 0.55 s.
    let t_e = L_STUDY + T_STUDY;
    let (y_e, s_e) = open_loop_closed_form(kv, tau, t_e);
    r.num(
        "ol.end_tangent_l",
        "tangent at the record end t_e = L + T = 0.55 s: L' = t_e − y/y' (s)",
        &format!("{L_STUDY}"),
        t_e - y_e / s_e,
        3,
        "no record end gives L = 0.33 and T = 0.22 together: not reproducible from the stated plant",
    );
    r.num(
        "ol.end_tangent_t",
        "same tangent: T' = y/y' (s)",
        &format!("{T_STUDY}"),
        y_e / s_e,
        3,
        "as above",
    );
    let study_model = FopdtParameters {
        gain: K_STUDY,
        dead_time: L_STUDY,
        time_constant: T_STUDY,
    };
    let a = study_model.normalised_dead_time();
    r.num(
        "chr.a",
        "a = K·L/T from the study's K = 6.326, L = 0.33, T = 0.22",
        &format!("{A_STUDY}"),
        a,
        3,
        "",
    );
    r.paragraph(format!(
        "The open-loop plant is an integrator: y(t) = {kv:.4}·(t − {tau:.4}·(1 − e^(−t/{tau:.4}))) \
         for a unit step of F. It has no steady state (K = y_ss/x_ss undefined) and no inflection \
         point. What it does give is an integrator-plus-dead-time model Kv·e^(−L·s)/s with \
         Kv = L/B = {:.4} rad/(N·s) and L = j/B = {:.4} s — the study's L = 0.33 is this \
         apparent dead time (really the lag j/B). K = 6.326 and T = 0.22 are not reproducible \
         from the stated plant; the CHR step below uses them as given, as the study does.",
        ipdt.velocity_gain, ipdt.dead_time
    ));

    // ---- 3. CHR ------------------------------------------------------------------------------
    r.section("CHR PID, load disturbance, 0 % overshoot (the study's row), K = 6.326, L = 0.33 s, T = 0.22 s");
    let chr = chien_hrones_reswick(
        ControllerType::Pid,
        ChrResponse::LoadDisturbance,
        ChrOvershoot::Zero,
        &study_model,
    )?;
    r.num(
        "chr.kp",
        "Kp = 0.95/a",
        &format!("{KP_STUDY_COMPUTED}"),
        chr.kp(),
        4,
        "the study multiplied (0.95 × a = 9.014) instead of dividing; see chr.study.kp",
    );
    r.num(
        "chr.ti",
        "Ti = 2.4·L (s)",
        &format!("{TI_STUDY_COMPUTED}"),
        chr.ti(),
        4,
        "the study's table (Sheel & Gupta 2012) writes 2.4·T; CHR 1952 / Å&H 1995 Table 4.4: 2.4·L",
    );
    r.num(
        "chr.td",
        "Td = 0.42·L (s)",
        &format!("{TD_STUDY_COMPUTED}"),
        chr.td(),
        4,
        "published value truncated (0.1386 → 0.138), not rounded",
    );
    r.num(
        "chr.ki",
        "Ki = Kp/Ti (1/s)",
        &format!("{}", STUDY_GAINS.ki),
        chr.ki(),
        4,
        "the published 0.52 is the study's Ti = 0.528 truncated, not Kp/Ti (see chr.study.ki_reported)",
    );
    r.num(
        "chr.kd",
        "Kd = Kp·Td (s)",
        &format!("{}", STUDY_GAINS.kd),
        chr.kd(),
        5,
        "the published 0.13 is the study's Td = 0.1386 truncated, not Kp·Td (see chr.study.kd_reported)",
    );
    r.paragraph(format!(
        "kendali rule: {}; source: {}",
        chr.rule(),
        chr.source()
    ));

    r.section("The study's arithmetic, reproduced by name (chr_pid_as_the_study_computed: Kp = 0.95·a, Ti = 2.4·T, Td = 0.42·L)");
    let (kp_s, ti_s, td_s) = chr_pid_as_the_study_computed(&study_model);
    r.num(
        "chr.study.kp",
        "0.95 × a",
        &format!("{KP_STUDY_COMPUTED}"),
        kp_s,
        5,
        "9.01455 truncated to 9.014, not rounded",
    );
    r.num(
        "chr.study.ti",
        "2.4 × T (s)",
        &format!("{TI_STUDY_COMPUTED}"),
        ti_s,
        4,
        "",
    );
    r.num(
        "chr.study.td",
        "0.42 × L (s)",
        &format!("{TD_STUDY_COMPUTED}"),
        td_s,
        4,
        "truncated 0.1386 → 0.138",
    );
    r.num(
        "chr.study.kp_reported",
        "reported Kp = 0.95·a truncated to 2 decimals",
        &format!("{}", STUDY_GAINS.kp),
        truncate(kp_s, 2),
        2,
        "",
    );
    r.num(
        "chr.study.ki_reported",
        "reported \"Ki\" = Ti = 2.4·T truncated to 2 decimals",
        &format!("{}", STUDY_GAINS.ki),
        truncate(ti_s, 2),
        2,
        "",
    );
    r.num(
        "chr.study.kd_reported",
        "reported \"Kd\" = Td = 0.42·L truncated to 2 decimals",
        &format!("{}", STUDY_GAINS.kd),
        truncate(td_s, 2),
        2,
        "",
    );
    r.num(
        "chr.study.ki_own",
        "Ki = Kp/Ti from the study's own Kp = 9.014, Ti = 0.528",
        &format!("{}", STUDY_GAINS.ki),
        KP_STUDY_COMPUTED / TI_STUDY_COMPUTED,
        3,
        "even the study's own Kp and Ti give Ki = 17.07, not 0.52",
    );
    r.num(
        "chr.study.kd_own",
        "Kd = Kp·Td from the study's own Kp = 9.014, Td = 0.1386",
        &format!("{}", STUDY_GAINS.kd),
        KP_STUDY_COMPUTED * td_s,
        3,
        "even the study's own Kp and Td give Kd = 1.249, not 0.13",
    );

    r.section("All four CHR variants (Å&H 1995 Tables 4.4, 4.5), K = 6.326, L = 0.33 s, T = 0.22 s, a = 9.489; published = the study's table (load disturbance only)");
    chr_all_variants(&mut r, &study_model)?;

    r.section("CHR (load disturbance, 0 %) from the identified IPDT model: a = Kv·L (max slope × dead time, Å&H 1995 §4.3)");
    // A reaction-curve rule needs only the steepest slope R = K/T and L: a = K·L/T = R·L.
    // An IPDT model is the limit T → ∞ with K/T = Kv; any T gives the same a, and the
    // load-disturbance table uses only L for Ti and Td. (The set-point table needs T: not
    // applicable to an integrating plant.)
    let t_any = 1.0;
    let ipdt_as_fopdt = FopdtParameters {
        gain: ipdt.velocity_gain * t_any,
        dead_time: ipdt.dead_time,
        time_constant: t_any,
    };
    let chr_ipdt = chien_hrones_reswick(
        ControllerType::Pid,
        ChrResponse::LoadDisturbance,
        ChrOvershoot::Zero,
        &ipdt_as_fopdt,
    )?;
    r.num(
        "ipdt.chr.a",
        "a = Kv·L",
        "–",
        ipdt_as_fopdt.normalised_dead_time(),
        5,
        "",
    );
    r.num(
        "ipdt.chr.kp",
        "Kp = 0.95/a",
        &format!("{KP_STUDY_COMPUTED}"),
        chr_ipdt.kp(),
        4,
        "the study's 0.95·a(K, L, T) is close by coincidence: 0.95·9.489 vs 0.95/0.10395",
    );
    r.num(
        "ipdt.chr.ti",
        "Ti = 2.4·L (s)",
        &format!("{TI_STUDY_COMPUTED}"),
        chr_ipdt.ti(),
        4,
        "the study used 2.4·T",
    );
    r.num(
        "ipdt.chr.td",
        "Td = 0.42·L (s)",
        &format!("{TD_STUDY_COMPUTED}"),
        chr_ipdt.td(),
        4,
        "published value truncated (0.1386 → 0.138)",
    );
    r.num(
        "ipdt.chr.ki",
        "Ki = Kp/Ti (1/s)",
        &format!("{}", STUDY_GAINS.ki),
        chr_ipdt.ki(),
        4,
        "the published 0.52 is Ti truncated",
    );
    r.num(
        "ipdt.chr.kd",
        "Kd = Kp·Td (s)",
        &format!("{}", STUDY_GAINS.kd),
        chr_ipdt.kd(),
        4,
        "the published 0.13 is Td truncated",
    );

    // ---- 4. Closed loop ----------------------------------------------------------------------
    let sets = [
        GainSet {
            key: "study",
            label: "study's gains Kp 9.01, Ki 0.52, Kd 0.13",
            gains: STUDY_GAINS,
            // The slow closed-loop pole at −0.059 (τ = 17 s) takes the load's gravity torque
            // off the integrator slowly.
            sample_time: 1e-3,
            duration: 200.0,
        },
        GainSet {
            key: "chr",
            label: "kendali CHR from K, L, T (Kp 0.1001, Ki 0.1264, Kd 0.01388)",
            gains: chr.to_parallel(),
            sample_time: 1e-2,
            duration: 1000.0,
        },
        GainSet {
            key: "ipdt",
            label: "kendali CHR from the IPDT model (Kp 9.139, Ki 11.54, Kd 1.267)",
            gains: chr_ipdt.to_parallel(),
            sample_time: 1e-3,
            duration: 30.0,
        },
    ];
    let mut linear = Vec::new();
    for set in &sets {
        let (l, cl) = loops(&g, set.gains)?;
        let m = metrics_of(&cl)?;
        linear_rows(&mut r, set, &cl, &m)?;
        let mg = margins(&l)?;
        let ms = max_sensitivity(&l)?;
        r.num(
            format!("cl.{}.pm", set.key),
            "phase margin (deg)",
            "–",
            mg.phase_margin_deg,
            2,
            "",
        );
        r.num(
            format!("cl.{}.wc", set.key),
            "gain-crossover frequency (rad/s)",
            "–",
            mg.gain_crossover_frequency.unwrap_or(f64::NAN),
            4,
            "",
        );
        r.num(
            format!("cl.{}.ms", set.key),
            "maximum sensitivity Ms",
            "–",
            ms.ms,
            3,
            "",
        );
        linear.push((l, cl, m));
    }

    // The nonlinear beam: with M1 = M2 it is exactly the linear model (the gravity term
    // vanishes), so its metrics cannot depend on the set point.
    r.section("Check: the nonlinear beam with M1 = M2 is the linear loop (study's gains, set point 4, sampled PID at 1 ms)");
    let (tn, yn) = nonlinear_step(&beam, STUDY_GAINS, 4.0, 1e-3, 10.0)?;
    let y_lin = linear[0].1.step_response(&tn)?.output(0);
    let dev = yn
        .iter()
        .zip(&y_lin)
        .map(|(a, b)| (a / 4.0 - b).abs())
        .fold(0.0, f64::max);
    r.num(
        "nl.equal_masses.dev",
        "max |θ(t)/4 − y_linear(t)|, 0–10 s",
        "–",
        dev,
        5,
        "",
    );

    let mut nl_study = Vec::new();
    for set in &sets {
        r.section(&format!(
            "Nonlinear beam, load M1 = {LOAD_MASS} kg, M2 = 0 (trim thrust fed forward), {}, set points 1, 3, 4 rad",
            set.label
        ));
        let mut tp = Vec::new();
        for (i, &sp) in SETPOINTS.iter().enumerate() {
            let (t, y) = nonlinear_step(&loaded, set.gains, sp, set.sample_time, set.duration)?;
            match metrics_of_samples(&t, &y, sp) {
                Ok(m) => {
                    nonlinear_rows(&mut r, set, i, &m);
                    tp.push(m.peak_time);
                }
                Err(e) => {
                    let ymax = y.iter().copied().fold(f64::NEG_INFINITY, f64::max);
                    let ymin = y.iter().copied().fold(f64::INFINITY, f64::min);
                    r.text_row(
                        format!("nl.{}.r{sp}.settles", set.key),
                        &format!("r = {sp}: settles within {} s", set.duration),
                        "–",
                        &format!(
                            "no: θ swings over [{ymin:.2}, {ymax:.2}] rad, θ({}) = {:.3} ({})",
                            set.duration,
                            y[y.len() - 1],
                            err_text(&e)
                        ),
                        "Kp = 0.1 N/rad cannot hold the load's gravity torque: the gains come from a K, L, T the plant does not have",
                    );
                    r.detail(report::error_detail(&e));
                }
            }
            if set.key == "study" {
                nl_study.push((t, y));
            }
        }
        if let [tp1, _, tp4] = tp[..] {
            r.num(
                format!("nl.{}.tp_change", set.key),
                "t_p(r = 4)/t_p(r = 1) − 1 (%)",
                &format!("{:.1}", 100.0 * (TABLE[2][2] / TABLE[0][2] - 1.0)),
                100.0 * (tp4 / tp1 - 1.0),
                1,
                "the study's set-point dependence is not that of the stated nonlinearity with this load",
            );
        }
        if set.key == "study" {
            // The same in degrees: the gravity term hardly changes over 1°–4°.
            let deg = std::f64::consts::PI / 180.0;
            let (t1, y1) = nonlinear_step(&loaded, set.gains, deg, set.sample_time, set.duration)?;
            let (t4, y4) =
                nonlinear_step(&loaded, set.gains, 4.0 * deg, set.sample_time, set.duration)?;
            let m1 = metrics_of_samples(&t1, &y1, deg)?;
            let m4 = metrics_of_samples(&t4, &y4, 4.0 * deg)?;
            r.num(
                "nl.study.tp_change_degrees",
                "same with set points 1° and 4°: t_p(4°)/t_p(1°) − 1 (%)",
                &format!("{:.1}", 100.0 * (TABLE[2][2] / TABLE[0][2] - 1.0)),
                100.0 * (m4.peak_time / m1.peak_time - 1.0),
                2,
                "in degrees the gravity term is nearly linear (1 − cos 4° = 0.0024): no set-point dependence",
            );
        }
    }
    r.paragraph(
        "A linear loop's step metrics do not depend on the set point (the response scales with \
         it). The published times grow with the set point (t_p 5.51 → 7.3 s, t_d 1.8 → 3.16 s), \
         which the stated model can produce only through the gravity term with unequal end \
         masses (computed above with an assumed 0.1 kg load; the study gives none) or through an \
         actuator limit the study does not state. The published Mp grows in proportion to the \
         set point (1.17, 3.54, 4.7 ≈ 1.17·r): it is the peak value, not a percentage.",
    );

    // ---- 5. The study's sampled response, abstract, open-loop table -----------------------
    r.section("Sampled closed-loop response (§ Published results) vs kendali, study's gains, correct G (linear)");
    let ts: Vec<f64> = (0..=15).map(|k| k as f64 * 0.1).collect();
    let y_k = linear[0].1.step_response(&ts)?.output(0);
    let g_pub = TransferFunction::new(&[PUBLISHED_NUMERATOR], &[1.0, PUBLISHED_POLE, 0.0])?;
    let (_, cl_pub) = loops(&g_pub, STUDY_GAINS)?;
    let y_p = cl_pub.step_response(&ts)?.output(0);
    let sample_keys = [
        "samples.y0.1",
        "samples.y0.2",
        "samples.y0.3",
        "samples.y0.4",
        "samples.y0.5",
        "samples.y0.6",
        "samples.y0.7",
        "samples.y0.8",
        "samples.y0.9",
        "samples.y1.0",
        "samples.y1.1",
        "samples.y1.2",
        "samples.y1.3",
        "samples.y1.4",
        "samples.y1.5",
    ];
    let (mut rms_k, mut rms_p) = (0.0, 0.0);
    for (i, &(t, y)) in SAMPLES.iter().enumerate() {
        let v = y_k[i + 1];
        rms_k += (v - y).powi(2);
        rms_p += (y_p[i + 1] - y).powi(2);
        r.num(
            sample_keys[i],
            &format!("y({t:.1} s)"),
            &format!("{y:.2}"),
            v,
            2,
            if agrees(y, v, 2) {
                ""
            } else {
                "kendali's loop is about 2× slower than the published samples (peak 1.161 at 1.265 s vs 1.18 at 0.6 s)"
            },
        );
    }
    let n = SAMPLES.len() as f64;
    r.num(
        "samples.rms_correct_g",
        "rms difference, correct G = 0.9545/(s² + 3.0303 s)",
        "0",
        (rms_k / n).sqrt(),
        3,
        "the published samples do not come from the stated plant with the stated gains",
    );
    r.num(
        "samples.rms_published_g",
        "rms difference, the study's G = 9.5/(s² + 3.0303 s)",
        "0",
        (rms_p / n).sqrt(),
        3,
        "nor from the study's own G (that loop overshoots 49 %)",
    );
    // Metrics of the published samples themselves, and their time axis × 10 against the table.
    let mut t_s = vec![0.0];
    let mut y_s = vec![0.0];
    for &(t, y) in &SAMPLES {
        t_s.push(t);
        y_s.push(y);
    }
    let ms = metrics_of_samples(&t_s, &y_s, 1.0)?;
    let row = TABLE[0];
    let scaled = [
        (
            "samples.x10.td",
            "delay time 50 % of the samples × 10 (s)",
            row[6],
            ms.delay,
        ),
        (
            "samples.x10.tr",
            "rise time 0–100 % of the samples × 10 (s)",
            row[3],
            ms.rise_0_100,
        ),
        (
            "samples.x10.tp",
            "peak time of the samples × 10 (s)",
            row[2],
            ms.peak_time,
        ),
        (
            "samples.x10.ts",
            "settling time ±2 % of the samples × 10 (s)",
            row[5],
            ms.settling_2,
        ),
    ];
    for (k, q, p, v) in scaled {
        r.num(
            k,
            q,
            &format!("{p}"),
            10.0 * v,
            2,
            if agrees(p, 10.0 * v, 1) {
                ""
            } else {
                "close, not equal: the table fits the sampled response only with its time axis × 10"
            },
        );
    }
    r.num(
        "samples.peak",
        "peak value of the samples",
        &format!("Mp {}", row[1]),
        ms.peak,
        2,
        "the samples peak at 1.18, the table says 1.17",
    );
    r.num(
        "samples.ts5",
        "settling time ±5 % of the samples (s, unscaled)",
        &format!("abstract t_s(5 %) {}", ABSTRACT[4]),
        ms.settling_5,
        3,
        "the abstract's 0.75 s contradicts the samples (still 1.06 at 1.1 s) and the table (13.8 s)",
    );

    r.section("Abstract (§ Published results): the means of the three set-point rows");
    let mean = |c: usize| TABLE.iter().map(|row| row[c]).sum::<f64>() / 3.0;
    r.num(
        "abstract.mp",
        "mean of the table's Mp 1.17, 3.54, 4.7",
        &format!("max overshoot {} %", ABSTRACT[1]),
        mean(1),
        4,
        "the abstract's \"3.13 %\" is this mean truncated: a mean of peak values, not an overshoot in %",
    );
    r.num(
        "abstract.td",
        "mean of the table's t_d (s)",
        &format!("{}", ABSTRACT[2]),
        mean(6),
        4,
        "truncated 2.4567 → 2.45",
    );
    r.num(
        "abstract.tr",
        "mean of the table's t_r (s)",
        &format!("{}", ABSTRACT[3]),
        mean(3),
        4,
        "",
    );
    r.num(
        "abstract.ess",
        "mean of the table's e_ss",
        &format!("{} %", ABSTRACT[0]),
        mean(4),
        2,
        "0.99 is a final value y/r, not an error in %; kendali's loops have e_ss = 0 (type 2)",
    );
    r.num(
        "abstract.ts",
        "mean of the table's t_s (s)",
        &format!("t_s(5 %) {}", ABSTRACT[4]),
        mean(5),
        2,
        "the abstract's t_s(5 %) = 0.75 s contradicts the table's 13.8–17.6 s",
    );

    r.section("Open loop vs closed loop (§ Published results): the open loop is an integrator");
    let ol_text = match &ol_step {
        Ok(_) => "defined".to_string(),
        Err(e) => format!("not defined: {}", err_text(e)),
    };
    for (k, (q, p)) in ["ol.mp", "ol.tr", "ol.tp"].into_iter().zip(OPEN_LOOP) {
        r.text_row(
            k,
            &format!("open-loop {q}"),
            &format!("{p:.1}"),
            &ol_text,
            "the open-loop step response is a ramp (pole at s = 0): no overshoot, rise or peak time exists",
        );
        err_detail(&mut r, &ol_step);
    }

    // ---- Plots -------------------------------------------------------------------------------
    let t_plot = kendali::response::linspace(0.0, 30.0, 3001)?;
    let ys: Vec<Vec<f64>> = linear
        .iter()
        .map(|(_, cl, _)| cl.step_response(&t_plot).map(|resp| resp.output(0)))
        .collect::<Result<_, _>>()?;
    let (t_nl, y_nl) = &nl_study[0];
    let cut = t_nl.partition_point(|&t| t <= 30.0);
    let (t_nl, y_nl) = (&t_nl[..cut], &y_nl[..cut]);
    let t_s10: Vec<f64> = t_s.iter().map(|t| 10.0 * t).collect();
    let svg = time_responses_svg_with(
        &[
            (
                "study's gains (9.01, 0.52, 0.13), correct G",
                &t_plot,
                &ys[0],
            ),
            ("kendali CHR from K, L, T", &t_plot, &ys[1]),
            ("kendali CHR from the IPDT model", &t_plot, &ys[2]),
            ("study's gains, nonlinear beam with load, r = 1", t_nl, y_nl),
            ("published samples", &t_s, &y_s),
            ("published samples, time × 10", &t_s10, &y_s),
        ],
        &PlotOptions::new()
            .title("Beam: closed-loop step responses, set point 1 rad")
            .y_label("Beam angle θ (rad)"),
    )?;
    r.write_file(out, "closed_loop_steps.svg", &svg)?;
    let omega = logspace(-3.0, 2.0, 400)?;
    r.write_file(
        out,
        "bode_loop_study_gains.svg",
        &bode_svg_with(
            &linear[0].0,
            &omega,
            &PlotOptions::new()
                .title("Beam: open loop with the study's gains (Kp 9.01, Ki 0.52, Kd 0.13)"),
        )?,
    )?;
    r.write_file(
        out,
        "bode_loop_chr_gains.svg",
        &bode_svg_with(
            &linear[1].0,
            &omega,
            &PlotOptions::new().title("Beam: open loop with kendali's CHR gains from K, L, T"),
        )?,
    )?;
    r.write_file(
        out,
        "pole_zero_closed_loop_study_gains.svg",
        &pole_zero_svg_with(
            &linear[0].1,
            &PlotOptions::new().title("Beam: closed-loop poles and zeros, study's gains"),
        )?,
    )?;
    Ok(r)
}

/// Rows of the four CHR tables, with the study's (load-disturbance, time base T) formulas as
/// the published column.
fn chr_all_variants(r: &mut Report, model: &FopdtParameters) -> Result<(), KError> {
    use ChrOvershoot::{Twenty, Zero};
    use ChrResponse::{LoadDisturbance as Load, SetPoint as Set};
    use ControllerType::{Pi, Pid, P};
    let a = model.normalised_dead_time();
    let (l, t) = (model.dead_time, model.time_constant);
    // (response, overshoot, type, key prefix, the study's table: a·Kp, Ti/T, Td/L)
    let rows = [
        (Load, Zero, P, "chr.load0.p", Some((0.3, None, None))),
        (Load, Zero, Pi, "chr.load0.pi", Some((0.6, Some(4.0), None))),
        (
            Load,
            Zero,
            Pid,
            "chr.load0.pid",
            Some((0.95, Some(2.4), Some(0.42))),
        ),
        (Load, Twenty, P, "chr.load20.p", Some((0.7, None, None))),
        (
            Load,
            Twenty,
            Pi,
            "chr.load20.pi",
            Some((0.7, Some(2.3), None)),
        ),
        (
            Load,
            Twenty,
            Pid,
            "chr.load20.pid",
            Some((1.2, Some(2.0), Some(0.42))),
        ),
        (Set, Zero, P, "chr.set0.p", None),
        (Set, Zero, Pi, "chr.set0.pi", None),
        (Set, Zero, Pid, "chr.set0.pid", None),
        (Set, Twenty, P, "chr.set20.p", None),
        (Set, Twenty, Pi, "chr.set20.pi", None),
        (Set, Twenty, Pid, "chr.set20.pid", None),
    ];
    for (resp, os, ty, prefix, study) in rows {
        let tu = chien_hrones_reswick(ty, resp, os, model)?;
        let name = format!("{resp:?} {os:?} {ty:?}");
        let (pk, pti, ptd) = match study {
            None => ("–".to_string(), "–".to_string(), "–".to_string()),
            Some((ak, ti, td)) => (
                format!("{ak}/a = {:.4}", ak / a),
                ti.map_or("–".into(), |c| format!("{c}·T = {:.3}", c * t)),
                td.map_or("–".into(), |c| format!("{c}·L = {:.4}", c * l)),
            ),
        };
        let ti_note = match study {
            Some((_, Some(_), _)) => {
                "the study's table writes Ti in T; CHR 1952 (Å&H Table 4.4): in L"
            }
            _ => "",
        };
        r.num(
            format!("{prefix}.kp"),
            &format!("{name}: Kp"),
            &pk,
            tu.kp(),
            4,
            "",
        );
        r.num(
            format!("{prefix}.ti"),
            &format!("{name}: Ti (s)"),
            &pti,
            tu.ti(),
            4,
            ti_note,
        );
        r.num(
            format!("{prefix}.td"),
            &format!("{name}: Td (s)"),
            &ptd,
            tu.td(),
            4,
            "",
        );
    }
    Ok(())
}

/// Why a closed-loop metric differs from the table, by metric.
fn closed_loop_note(set: &GainSet, metric: &str) -> &'static str {
    if set.key != "study" {
        return "other gains: the published figures are for Kp 9.01, Ki 0.52, Kd 0.13";
    }
    match metric {
        "overshoot" => "the published Mp is the peak value (≈ 1.17·r at r = 1, 3, 4), not % overshoot",
        "ess" => "0.99 is the final value y(∞)/r, not the error; an integrating plant with PI(D) gives e_ss = 0",
        "rise_10_90" => "different convention (the table's t_r is 0–100 %), and the table is not reproducible",
        _ => "the table does not follow from the stated plant and gains (it fits the study's own samples with time × 10)",
    }
}

fn metric_rows(
    r: &mut Report,
    set: &GainSet,
    prefix: &str,
    label: &str,
    published: [f64; 7],
    m: &Metrics,
) {
    // (metric, quantity, published, value, digits)
    let rows = [
        (
            "peak",
            "peak value y_max (Mp in the table)",
            Some(published[1]),
            m.peak,
            3,
        ),
        (
            "overshoot",
            "overshoot (% of the step)",
            Some(published[1]),
            m.overshoot,
            2,
        ),
        (
            "tp",
            "peak time t_p (s)",
            Some(published[2]),
            m.peak_time,
            3,
        ),
        (
            "tr",
            "rise time 0–100 % t_r (s)",
            Some(published[3]),
            m.rise_0_100,
            3,
        ),
        (
            "rise_10_90",
            "rise time 10–90 % (s)",
            Some(published[3]),
            m.rise_10_90,
            3,
        ),
        (
            "td",
            "delay time 50 % t_d (s)",
            Some(published[6]),
            m.delay,
            3,
        ),
        (
            "ts2",
            "settling time ±2 % (s)",
            Some(published[5]),
            m.settling_2,
            3,
        ),
        ("ts5", "settling time ±5 % (s)", None, m.settling_5, 3),
        (
            "ess",
            "steady-state error r − y(∞)",
            Some(published[4]),
            m.error,
            4,
        ),
    ];
    for (metric, q, p, v, d) in rows {
        let (ps, note) = match p {
            Some(p) => {
                let decimals = format!("{p}").split('.').nth(1).map_or(0, |s| s.len()) as i32;
                let note = if agrees(p, v, decimals) {
                    ""
                } else {
                    closed_loop_note(set, metric)
                };
                (format!("{p}"), note)
            }
            None => ("–".to_string(), ""),
        };
        let ps = if metric == "overshoot" {
            format!("{ps} (%?)")
        } else {
            ps
        };
        r.num(
            format!("{prefix}.{metric}"),
            &format!("{label}{q}"),
            &ps,
            v,
            d,
            note,
        );
    }
}

fn linear_rows(
    r: &mut Report,
    set: &GainSet,
    cl: &TransferFunction,
    m: &Metrics,
) -> Result<(), KError> {
    r.section(&format!(
        "Closed loop, linear (exact LTI step), {}, set point 1 (published: table row r = 1)",
        set.label
    ));
    let poles: Vec<String> = cl
        .poles()?
        .iter()
        .map(|p| {
            if p.im.abs() < 1e-12 {
                format!("{:.4}", p.re)
            } else {
                format!(
                    "{:.4} {} {:.4}j",
                    p.re,
                    if p.im < 0.0 { "−" } else { "+" },
                    p.im.abs()
                )
            }
        })
        .collect();
    r.text_row(
        format!("cl.{}.poles", set.key),
        "closed-loop poles",
        "–",
        &poles.join(", "),
        "",
    );
    metric_rows(r, set, &format!("cl.{}", set.key), "", TABLE[0], m);
    for row in TABLE.iter().skip(1) {
        r.num(
            format!("cl.{}.peak_r{}", set.key, row[0]),
            &format!(
                "peak value at set point {} (linear: {}·y_max; times unchanged)",
                row[0], row[0]
            ),
            &format!("{}", row[1]),
            m.peak * row[0],
            3,
            if agrees(row[1], m.peak * row[0], 2) {
                ""
            } else if set.key == "study" {
                "the table does not follow from the stated plant and gains"
            } else {
                "other gains: the published figures are for Kp 9.01, Ki 0.52, Kd 0.13"
            },
        );
    }
    Ok(())
}

fn nonlinear_rows(r: &mut Report, set: &GainSet, i: usize, m: &Metrics) {
    let row = TABLE[i];
    metric_rows(
        r,
        set,
        &format!("nl.{}.r{}", set.key, row[0]),
        &format!("r = {}: ", row[0]),
        row,
        m,
    );
}
