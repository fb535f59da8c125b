//! The SVG charts (feature `plot`): well-formed XML holding the expected series.
#![cfg(feature = "plot")]

use kendali::frequency::logspace;
use kendali::frequency::margins;
use kendali::plot::{
    bode_svg, bode_svg_with, nyquist_svg, nyquist_svg_with, pole_zero_svg, pole_zero_svg_with,
    root_locus_svg, root_locus_svg_with, sigma_svg, step_responses_svg, step_responses_svg_with,
    time_responses_svg, time_responses_svg_with, LegendPosition, PlotOptions,
};
use kendali::stability::{root_locus, RootLocusOptions};
use kendali::{Error, StateSpace, StepInfo, StepInfoOptions, TransferFunction};
use nalgebra::{dmatrix, DMatrix};

/// A minimal well-formedness check: every tag closes in order, attributes are quoted, and the
/// root element is `<svg>`.
fn assert_well_formed(svg: &str) {
    let mut stack: Vec<String> = Vec::new();
    let mut rest = svg;
    let mut saw_root = false;
    while let Some(start) = rest.find('<') {
        let end = rest[start..].find('>').expect("unterminated tag") + start;
        let tag = &rest[start + 1..end];
        rest = &rest[end + 1..];
        if tag.starts_with('?') || tag.starts_with('!') {
            continue;
        }
        if let Some(name) = tag.strip_prefix('/') {
            assert_eq!(
                stack.pop().as_deref(),
                Some(name.trim()),
                "mismatched </{name}>"
            );
            continue;
        }
        let name: String = tag
            .chars()
            .take_while(|c| !c.is_whitespace() && *c != '/')
            .collect();
        if !saw_root {
            assert_eq!(name, "svg", "root element");
            saw_root = true;
        }
        assert_eq!(
            tag.matches('"').count() % 2,
            0,
            "unbalanced quotes in <{tag}>"
        );
        if !tag.ends_with('/') {
            stack.push(name);
        }
    }
    assert!(saw_root && stack.is_empty(), "unclosed: {stack:?}");
}

/// Point counts of every `<polyline points="…">`.
fn polylines(svg: &str) -> Vec<usize> {
    svg.match_indices("<polyline")
        .map(|(i, _)| {
            let s = &svg[i..];
            let p = s.find("points=\"").unwrap() + 8;
            let e = s[p..].find('"').unwrap();
            s[p..p + e].split_whitespace().count()
        })
        .collect()
}

#[test]
fn bode_chart_holds_both_panels() {
    let g = TransferFunction::new(&[1.0], &[1.0, 0.4, 1.0, 0.0]).unwrap();
    let w = logspace(-2.0, 2.0, 400).unwrap();
    let svg = bode_svg(&g, &w).unwrap();
    assert_well_formed(&svg);
    let lines = polylines(&svg);
    // Magnitude and phase series (≥ 100 distinct pixels each) plus legend marks.
    assert_eq!(lines.iter().filter(|&&n| n >= 100).count(), 2, "{lines:?}");
    assert!(svg.contains("Magnitude (dB)") && svg.contains("Phase (deg)"));
    assert!(svg.contains("Frequency (rad/s)") && has_text(&svg, "Bode diagram"));
    // One legend for both panels: one "G(jω)" entry.
    assert_eq!(texts(&svg).iter().filter(|(_, t)| t == "G(jω)").count(), 1);
}

#[test]
fn nyquist_root_locus_pole_zero_and_time_charts() {
    let g = TransferFunction::new(&[2.0], &[1.0, 3.0, 3.0, 1.0]).unwrap();
    let svg = nyquist_svg(&g, &logspace(-2.0, 2.0, 300).unwrap()).unwrap();
    assert_well_formed(&svg);
    // G(jω) solid (the mirror and the unit circle are dashed: many short pieces)
    assert_eq!(polylines(&svg).iter().filter(|&&n| n >= 50).count(), 1);

    let h = TransferFunction::new(&[1.0, 3.0], &[1.0, 1.0, 0.0]).unwrap();
    let rl = root_locus(
        &h,
        &RootLocusOptions {
            k_max: Some(100.0),
            ..Default::default()
        },
    )
    .unwrap();
    let svg = root_locus_svg(&h, &rl).unwrap();
    assert_well_formed(&svg);
    assert!(
        polylines(&svg).iter().filter(|&&n| n >= 20).count() >= 2,
        "two branches"
    );
    assert!(svg.contains("branch 1") && svg.contains("branch 2"));
    assert!(svg.contains("<circle"), "the zero at −3");

    let svg = pole_zero_svg(&h).unwrap();
    assert_well_formed(&svg);
    // the zero and its legend entry
    assert_eq!(svg.matches("<circle").count(), 2);
    assert!(svg.contains("poles (2)") && svg.contains("zeros (1)"));

    let t: Vec<f64> = (0..200).map(|i| f64::from(i) * 0.05).collect();
    let ys: Vec<Vec<f64>> = [1.0f64, 2.0, 4.0]
        .iter()
        .map(|a| t.iter().map(|t| 1.0 - (-a * t).exp()).collect())
        .collect();
    let svg = time_responses_svg(&[
        ("a = 1", &t, &ys[0]),
        ("a = 2", &t, &ys[1]),
        ("a = 4", &t, &ys[2]),
    ])
    .unwrap();
    assert_well_formed(&svg);
    assert_eq!(polylines(&svg).iter().filter(|&&n| n >= 50).count(), 3);
    assert!(["a = 1", "a = 2", "a = 4"].iter().all(|l| svg.contains(l)));
    assert!(time_responses_svg(&[]).is_err());
    assert!(time_responses_svg(&[("bad", &t, &ys[0][..10])]).is_err());
}

/// The step-metrics chart: each response is a polyline, its metrics are marked and labelled
/// with the values StepInfo computes, and a response without a steady state is drawn unmarked.
#[test]
fn step_chart_marks_the_metrics() {
    let t: Vec<f64> = (0..=3000).map(|k| k as f64 * 0.01).collect();
    let g = TransferFunction::new(&[1.0], &[1.0, 0.8, 1.0]).unwrap();
    let y = g.step_response(&t).unwrap().output(0);
    let ramp: Vec<f64> = t.clone(); // no steady state
    let opts = StepInfoOptions {
        y_final: None,
        ..Default::default()
    };
    let svg = step_responses_svg(&[("underdamped", &t, &y), ("ramp", &t, &ramp)], opts).unwrap();
    assert_well_formed(&svg);
    let info = StepInfo::from_samples(&t, &y, opts).unwrap();
    assert!(svg.contains(&format!("overshoot {:.1} %", info.overshoot)));
    assert!(svg.contains(&format!("t_s {:.3} s", info.settling_time.unwrap())));
    // One label of each kind: the ramp has none.
    assert_eq!(svg.matches("overshoot ").count(), 1);
    assert!(svg.contains("underdamped") && svg.contains("ramp"));
    // Two rise-band markers for the marked response.
    assert!(svg.matches("<circle").count() >= 2);
    assert!(polylines(&svg).iter().filter(|&&n| n >= 1000).count() >= 2);
}

/// The vertices of every `<polyline>` with at least `min` points, in pixels, in drawing order.
fn polyline_points(svg: &str, min: usize) -> Vec<Vec<(f64, f64)>> {
    svg.match_indices("<polyline")
        .filter_map(|(i, _)| {
            let s = &svg[i..];
            let p = s.find("points=\"").unwrap() + 8;
            let e = s[p..].find('"').unwrap();
            let pts: Vec<(f64, f64)> = s[p..p + e]
                .split_whitespace()
                .map(|xy| {
                    let (x, y) = xy.split_once(',').unwrap();
                    (x.parse().unwrap(), y.parse().unwrap())
                })
                .collect();
            (pts.len() >= min).then_some(pts)
        })
        .collect()
}

/// (cx, cy) of every `<circle>`.
fn circles(svg: &str) -> Vec<(f64, f64)> {
    let attr = |s: &str, name: &str| -> f64 {
        let p = s.find(&format!(" {name}=\"")).unwrap() + name.len() + 3;
        let e = s[p..].find('"').unwrap();
        s[p..p + e].parse().unwrap()
    };
    svg.match_indices("<circle")
        .map(|(i, _)| {
            let s = &svg[i..i + svg[i..].find('>').unwrap()];
            (attr(s, "cx"), attr(s, "cy"))
        })
        .collect()
}

/// Least-squares line v = a + b·u.
fn fit(u: &[f64], v: &[f64]) -> (f64, f64) {
    let n = u.len() as f64;
    let (mu, mv) = (u.iter().sum::<f64>() / n, v.iter().sum::<f64>() / n);
    let suv: f64 = u.iter().zip(v).map(|(a, b)| (a - mu) * (b - mv)).sum();
    let suu: f64 = u.iter().map(|a| (a - mu).powi(2)).sum();
    let b = suv / suu;
    (mv - b * mu, b)
}

/// The singular-value chart: one polyline per singular value over the whole grid, labelled
/// σ1, σ2, …, and the H∞ peak's dot at its data coordinates — recovered by inverting the
/// pixel mapping that σ1's own vertices define (log ω → x, dB → y, fitted by least squares).
#[test]
fn sigma_chart_marks_the_hinf_peak() {
    // diag(1/(s + 1), 10/(s² + 2ζs + 1)), ζ = 0.1: ‖G‖∞ = 10/(2ζ√(1 − ζ²)) at √(1 − 2ζ²)
    let z = 0.1;
    let g = StateSpace::new(
        dmatrix![-1.0, 0.0, 0.0; 0.0, 0.0, 1.0; 0.0, -1.0, -2.0 * z],
        dmatrix![1.0, 0.0; 0.0, 0.0; 0.0, 10.0],
        dmatrix![1.0, 0.0, 0.0; 0.0, 1.0, 0.0],
        DMatrix::zeros(2, 2),
    )
    .unwrap();
    let peak = 10.0 / (2.0 * z * (1.0 - z * z).sqrt());
    let peak_w = (1.0 - 2.0 * z * z).sqrt();
    let w = logspace(-2.0, 2.0, 400).unwrap();
    let svg = sigma_svg(&g, &w).unwrap();
    assert_well_formed(&svg);
    let series = polyline_points(&svg, w.len());
    assert_eq!(series.len(), 2, "one polyline per singular value");
    assert!(series.iter().all(|s| s.len() == w.len()));
    assert!(svg.contains("σ1"));
    assert!(svg.contains("σ2") && !svg.contains("σ3"));
    // 50.25 (34.0 dB) at 0.98995 rad/s, to 4 significant digits
    assert!(svg.contains("H∞ = 34.0 dB at ω = 0.9899 rad/s"));
    // pixel mapping from σ1's vertices
    let sv = g.sigma(&w).unwrap();
    let lw: Vec<f64> = w.iter().map(|x| x.log10()).collect();
    let db: Vec<f64> = sv.iter().map(|r| 20.0 * r[0].log10()).collect();
    let xs: Vec<f64> = series[0].iter().map(|p| p.0).collect();
    let ys: Vec<f64> = series[0].iter().map(|p| p.1).collect();
    let (x0, xk) = fit(&lw, &xs);
    let (y0, yk) = fit(&db, &ys);
    // the fit is exact to the pixel rounding
    for (i, (x, y)) in series[0].iter().enumerate() {
        assert!((x - (x0 + xk * lw[i])).abs() <= 1.0 && (y - (y0 + yk * db[i])).abs() <= 1.0);
    }
    let dots = circles(&svg);
    assert_eq!(dots.len(), 1, "one peak marker");
    let (cx, cy) = dots[0];
    let (mw, mdb) = (10f64.powf((cx - x0) / xk), (cy - y0) / yk);
    assert!(
        (mw.log10() - peak_w.log10()).abs() <= 1.5 / xk,
        "ω {mw} vs {peak_w}"
    );
    assert!(
        (mdb - 20.0 * peak.log10()).abs() <= 1.5 / yk.abs(),
        "{mdb} dB vs {peak}"
    );
    // the dot sits on σ1's curve, at its highest point
    let top = ys.iter().copied().fold(f64::INFINITY, f64::min);
    assert!(cy <= top + 1.0);

    // Three singular values; a peak at dc is marked at the left end of the grid.
    let h = StateSpace::new(
        DMatrix::identity(3, 3) * -1.0,
        DMatrix::identity(3, 3),
        DMatrix::from_diagonal(&nalgebra::DVector::from_row_slice(&[3.0, 2.0, 1.0])),
        DMatrix::zeros(3, 3),
    )
    .unwrap();
    let svg = sigma_svg(&h, &w).unwrap();
    assert_well_formed(&svg);
    let series = polyline_points(&svg, w.len());
    assert_eq!(series.len(), 3);
    assert!(["σ1", "σ2", "σ3"].iter().all(|l| svg.contains(l)));
    assert!(svg.contains("H∞ = 9.5 dB at ω = 0 rad/s"));
    let (cx, _) = circles(&svg)[0];
    assert!((cx - series[0][0].0).abs() <= 1.0);

    // An unstable model has no H∞ norm: no marker, a label instead.
    let u = StateSpace::new(
        dmatrix![1.0],
        dmatrix![1.0, 2.0],
        dmatrix![1.0; 0.5],
        DMatrix::zeros(2, 2),
    )
    .unwrap();
    let svg = sigma_svg(&u, &w).unwrap();
    assert_well_formed(&svg);
    assert!(circles(&svg).is_empty() && svg.contains("unstable: no H∞ norm"));
    assert_eq!(polyline_points(&svg, w.len()).len(), 2);

    assert!(matches!(
        sigma_svg(&g, &[1.0]),
        Err(Error::EmptyInput { .. })
    ));
    assert!(matches!(
        sigma_svg(&g, &[-1.0, 1.0]),
        Err(Error::InvalidParameter { .. })
    ));
}

/// The `(x, y, width, height)` of the legend box (the rectangle with the legend's grey border).
fn legend_box(svg: &str) -> Option<(f64, f64, f64, f64)> {
    let i = svg.find("stroke=\"#969696\"")?;
    let start = svg[..i].rfind("<rect")?;
    let tag = &svg[start..start + svg[start..].find('>')?];
    let attr = |name: &str| -> f64 {
        let p = tag.find(&format!(" {name}=\"")).unwrap() + name.len() + 3;
        let e = tag[p..].find('"').unwrap();
        tag[p..p + e].parse().unwrap()
    };
    Some((attr("x"), attr("y"), attr("width"), attr("height")))
}

/// Whether some `<text>` reads exactly `s`.
fn has_text(svg: &str, s: &str) -> bool {
    texts(svg).iter().any(|(_, t)| t == s)
}

/// Every `<text>`'s font size and content.
fn texts(svg: &str) -> Vec<(f64, String)> {
    svg.match_indices("<text")
        .map(|(i, _)| {
            let s = &svg[i..];
            let p = s.find("font-size=\"").unwrap() + 11;
            let e = s[p..].find('"').unwrap();
            let close = s.find('>').unwrap();
            let end = s.find("</text>").unwrap();
            (
                s[p..p + e].parse().unwrap(),
                s[close + 1..end].trim().to_string(),
            )
        })
        .collect()
}

/// The data a legend must not cover: vertices of long polylines and marker centres.
#[track_caller]
fn assert_legend_clear(svg: &str, min_points: usize) {
    let (x, y, w, h) = legend_box(svg).expect("a legend");
    let inside = |p: &(f64, f64)| p.0 >= x && p.0 <= x + w && p.1 >= y && p.1 <= y + h;
    for line in polyline_points(svg, min_points) {
        assert!(!line.iter().any(inside), "the legend covers a data line");
    }
    let legend_marks = circles(svg).into_iter().filter(|c| inside(c)).count();
    assert!(legend_marks <= 2, "markers under the legend");
}

#[test]
fn every_chart_has_a_title_axis_labels_and_readable_text() {
    let g = TransferFunction::new(&[4.0], &[1.0, 3.0, 3.0, 1.0]).unwrap();
    let w = logspace(-2.0, 2.0, 300).unwrap();
    let rl = root_locus(&g, &RootLocusOptions::default()).unwrap();
    let t: Vec<f64> = (0..=1000).map(|k| f64::from(k) * 0.02).collect();
    let y = g
        .feedback_unity()
        .unwrap()
        .step_response(&t)
        .unwrap()
        .output(0);
    let charts = [
        (
            bode_svg(&g, &w).unwrap(),
            "Bode diagram",
            ["Frequency (rad/s)", "Magnitude (dB)"],
        ),
        (
            nyquist_svg(&g, &w).unwrap(),
            "Nyquist diagram",
            ["Real axis", "Imaginary axis"],
        ),
        (
            root_locus_svg(&g, &rl).unwrap(),
            "Root locus",
            ["Real axis (1/s)", "Imaginary axis (rad/s)"],
        ),
        (
            pole_zero_svg(&g).unwrap(),
            "Pole-zero map",
            ["Real axis (1/s)", "Imaginary axis (rad/s)"],
        ),
        (
            step_responses_svg(&[("loop", &t, &y)], StepInfoOptions::default()).unwrap(),
            "Step response",
            ["Time (s)", "Output"],
        ),
        (
            time_responses_svg(&[("loop", &t, &y)]).unwrap(),
            "Time response",
            ["Time (s)", "Output"],
        ),
    ];
    for (svg, title, axes) in &charts {
        assert_well_formed(svg);
        assert!(
            svg.starts_with("<svg width=\"1000\" height=\"700\""),
            "{title}"
        );
        let tx = texts(svg);
        assert!(tx.iter().any(|(_, s)| s == title), "{title} missing");
        for a in axes {
            assert!(tx.iter().any(|(_, s)| s == a), "{title}: no axis label {a}");
        }
        for (size, s) in &tx {
            assert!(*size >= 14.0, "{title}: {s:?} at {size} px");
        }
        assert!(legend_box(svg).is_some(), "{title}: a legend");
    }
    // The caller's labels replace the defaults.
    let o = PlotOptions::new()
        .title("Arm voltage")
        .y_label("Voltage (V)")
        .font_size(20);
    let svg = time_responses_svg_with(&[("Vm", &t, &y)], &o).unwrap();
    let tx = texts(&svg);
    assert!(tx.iter().any(|(_, s)| s == "Arm voltage"));
    assert!(tx.iter().any(|(_, s)| s == "Voltage (V)"));
    assert!(!tx.iter().any(|(_, s)| s == "Output"));
    assert!(tx.iter().all(|(size, _)| *size >= 18.0));
}

/// Bode: the margins labelled with the values `margins` computes, at the crossovers.
#[test]
fn bode_marks_the_margins_and_crossovers() {
    let g = TransferFunction::new(&[4.0], &[1.0, 3.0, 3.0, 1.0]).unwrap();
    let m = margins(&g).unwrap();
    let w = logspace(-2.0, 2.0, 400).unwrap();
    let svg = bode_svg(&g, &w).unwrap();
    assert!(svg.contains(&format!("GM = {:.1} dB", m.gain_margin_db)));
    assert!(svg.contains(&format!("PM = {:.1}°", m.phase_margin_deg)));
    assert!(svg.contains("gain crossover ωc = 1.233 rad/s"));
    assert!(svg.contains("phase crossover ω180 = 1.732 rad/s"));
    // The magnitude polyline's pixel mapping (log ω → x) puts the GM segment at ω180.
    let mag = &polyline_points(&svg, 300)[0];
    let lw: Vec<f64> = w.iter().map(|x| x.log10()).collect();
    let xs: Vec<f64> = mag.iter().map(|p| p.0).collect();
    let (x0, xk) = fit(&lw, &xs);
    let gm_x = x0 + xk * m.phase_crossover_frequency.unwrap().log10();
    // the GM segment is a vertical 4-px polyline at that x
    let seg = svg
        .match_indices("stroke-width=\"4\"")
        .map(|(i, _)| {
            let s = &svg[i..];
            let p = s.find("points=\"").unwrap() + 8;
            let e = s[p..].find('"').unwrap();
            let first = s[p..p + e].split_whitespace().next().unwrap().to_string();
            first.split_once(',').unwrap().0.parse::<f64>().unwrap()
        })
        .collect::<Vec<_>>();
    assert_eq!(seg.len(), 2, "a PM and a GM segment");
    assert!(
        seg.iter().any(|x| (x - gm_x).abs() <= 1.5),
        "{seg:?} vs {gm_x}"
    );
    assert_legend_clear(&svg, 100);
    // No crossover, no marks: a first-order lag has infinite margins.
    let lag = TransferFunction::new(&[0.5], &[1.0, 1.0]).unwrap();
    let svg = bode_svg(&lag, &w).unwrap();
    assert!(!svg.contains("GM =") && !svg.contains("PM ="));
}

/// Nyquist: −1 marked where it belongs, equal scales, arrows, a legend clear of the curve.
#[test]
fn nyquist_marks_the_critical_point_on_equal_scales() {
    // A loop with an integrator: G(j0) is infinite, the view stays on the critical region.
    let g = TransferFunction::new(&[2.0], &[1.0, 2.0, 1.0, 0.0]).unwrap();
    let w = logspace(-3.0, 2.0, 600).unwrap();
    let svg = nyquist_svg(&g, &w).unwrap();
    assert_well_formed(&svg);
    assert!(has_text(&svg, "critical point −1") && has_text(&svg, "unit circle"));
    assert!(svg.matches("<polygon").count() >= 1, "direction arrows");
    // pixel mapping from the visible part of G(jω): the run that ends at G(j100) ≈ 0, its
    // first vertex where it enters the view
    let r = kendali::frequency::frequency_response(&g, &w);
    let curve = polyline_points(&svg, 50)
        .into_iter()
        .max_by_key(Vec::len)
        .unwrap();
    let tail = &r[r.len() + 1 - curve.len()..];
    let (xs, ys): (Vec<f64>, Vec<f64>) = curve[1..].iter().copied().unzip();
    let re: Vec<f64> = tail.iter().map(|z| z.re).collect();
    let im: Vec<f64> = tail.iter().map(|z| z.im).collect();
    let (x0, xk) = fit(&re, &xs);
    let (y0, yk) = fit(&im, &ys);
    assert!(
        (xk + yk).abs() <= 0.01 * xk.abs(),
        "equal scales: {xk} vs {yk}"
    );
    // the red plus: its horizontal stroke is centred on −1
    let red = svg
        .match_indices("stroke=\"#D62728\"")
        .find_map(|(i, _)| {
            let s = &svg[i..];
            let p = s.find("points=\"").unwrap() + 8;
            let e = s[p..].find('"').unwrap();
            let pts: Vec<(f64, f64)> = s[p..p + e]
                .split_whitespace()
                .map(|xy| {
                    let (x, y) = xy.split_once(',').unwrap();
                    (x.parse().unwrap(), y.parse().unwrap())
                })
                .collect();
            (pts.len() == 2 && pts[0].1 == pts[1].1)
                .then(|| (0.5 * (pts[0].0 + pts[1].0), pts[0].1))
        })
        .unwrap();
    assert!(
        (red.0 - (x0 - xk)).abs() <= 1.5 && (red.1 - y0).abs() <= 1.5,
        "{red:?}"
    );
    assert_legend_clear(&svg, 50);
    // The caller's range replaces the view.
    let svg = nyquist_svg_with(
        &g,
        &w,
        &PlotOptions::new().x_range(-50.0, 5.0).y_range(-50.0, 50.0),
    )
    .unwrap();
    assert_well_formed(&svg);
}

/// Root locus and pole-zero map: equal scales, both axes, the unit circle in discrete time,
/// and a view around the poles rather than the asymptotes.
#[test]
fn complex_plane_views() {
    let g = TransferFunction::new(&[1.0], &[1.0, 3.0, 2.0, 0.0]).unwrap();
    let rl = root_locus(
        &g,
        &RootLocusOptions {
            k_max: Some(1000.0),
            ..Default::default()
        },
    )
    .unwrap();
    let svg = root_locus_svg(&g, &rl).unwrap();
    assert_well_formed(&svg);
    assert!(svg.contains("imaginary-axis crossings") && svg.contains("open-loop poles"));
    // At K = 1000 the branches reach |s| ≈ 10; the view stops near the poles and crossings
    // (±j√2): no tick label beyond ±6.
    let ticks: Vec<f64> = texts(&svg)
        .iter()
        .filter_map(|(_, s)| s.replace('−', "-").parse::<f64>().ok())
        .collect();
    assert!(ticks.iter().all(|t| t.abs() <= 6.0), "{ticks:?}");
    assert_legend_clear(&svg, 20);

    let gz = TransferFunction::new_discrete(&[1.0, 0.5], &[1.0, -1.2, 0.5], 0.1).unwrap();
    let svg = pole_zero_svg(&gz).unwrap();
    assert!(has_text(&svg, "unit circle"));
    let svg = pole_zero_svg_with(&gz, &PlotOptions::new().legend(LegendPosition::Hidden)).unwrap();
    assert!(legend_box(&svg).is_none());
    let svg =
        root_locus_svg_with(&g, &rl, &PlotOptions::new().legend(LegendPosition::Outside)).unwrap();
    assert_well_formed(&svg);
    // outside: the legend box is right of every data point
    let (lx, ..) = legend_box(&svg).unwrap();
    for line in polyline_points(&svg, 20) {
        assert!(line.iter().all(|p| p.0 < lx));
    }
}

/// Step charts: the metrics are in the legend (no label can overlap another), which covers no
/// response; overlapping responses with near-equal overshoots stay legible.
#[test]
fn step_labels_never_overlap() {
    let t: Vec<f64> = (0..=4000).map(|k| f64::from(k) * 0.01).collect();
    let ys: Vec<Vec<f64>> = [0.25, 0.2501]
        .iter()
        .map(|z| {
            let g = TransferFunction::new(&[1.0], &[1.0, 2.0 * z, 1.0]).unwrap();
            g.step_response(&t).unwrap().output(0)
        })
        .collect();
    let svg = step_responses_svg_with(
        &[("a", &t, &ys[0]), ("b", &t, &ys[1])],
        StepInfoOptions::default(),
        &PlotOptions::new(),
    )
    .unwrap();
    assert_well_formed(&svg);
    let tx = texts(&svg);
    let labels: Vec<&String> = tx
        .iter()
        .map(|(_, s)| s)
        .filter(|s| s.contains("overshoot"))
        .collect();
    assert_eq!(labels.len(), 2);
    // legend rows are one per line: distinct y positions
    let ys_of: Vec<f64> = svg
        .match_indices("<text")
        .filter(|(i, _)| {
            svg[*i..]
                .split("</text>")
                .next()
                .unwrap()
                .contains("overshoot")
        })
        .map(|(i, _)| {
            let s = &svg[i..];
            let p = s.find(" y=\"").unwrap() + 4;
            let e = s[p..].find('"').unwrap();
            s[p..p + e].parse().unwrap()
        })
        .collect();
    assert!((ys_of[0] - ys_of[1]).abs() >= 14.0, "{ys_of:?}");
    assert_legend_clear(&svg, 100);
}

/// Bad input gives a typed error or a defined drawing, never a panic or a hang.
#[test]
fn degenerate_input_is_an_error_or_a_drawing() {
    let t = [0.0, 1.0, 2.0];
    let flat = [1.0, 1.0, 1.0];
    let nan = [f64::NAN, f64::INFINITY, 1.0];
    assert_well_formed(&time_responses_svg(&[("flat", &t, &flat)]).unwrap());
    assert_well_formed(&time_responses_svg(&[("nan", &t, &nan)]).unwrap());
    let all_nan = [f64::NAN; 3];
    assert_well_formed(&time_responses_svg(&[("nan", &all_nan, &all_nan)]).unwrap());
    let one = [0.0];
    assert_well_formed(&time_responses_svg(&[("one", &one, &one)]).unwrap());
    for bad in [
        PlotOptions::new().x_range(1.0, 1.0),
        PlotOptions::new().y_range(f64::NEG_INFINITY, 0.0),
        PlotOptions::new().size(0, 0),
        PlotOptions::new().font_size(0),
    ] {
        assert!(matches!(
            time_responses_svg_with(&[("flat", &t, &flat)], &bad),
            Err(Error::InvalidParameter { .. })
        ));
    }
    let g = TransferFunction::new(&[1.0], &[1.0, 1.0]).unwrap();
    let w = logspace(-1.0, 1.0, 50).unwrap();
    assert!(bode_svg_with(&g, &w, &PlotOptions::new().x_range(-1.0, 1.0)).is_err());
    assert!(bode_svg(&g, &[1.0]).is_err());
    // The smallest chart with a long legend outside it, and huge fonts: drawn or refused.
    let long = "a very long series label that is wider than the whole chart";
    for o in [
        PlotOptions::new()
            .size(200, 150)
            .legend(LegendPosition::Outside),
        PlotOptions::new().size(200, 150).font_size(72),
        PlotOptions::new()
            .size(200, 150)
            .legend(LegendPosition::LowerLeft),
    ] {
        if let Ok(svg) = time_responses_svg_with(&[(long, &t, &flat), ("b", &t, &flat)], &o) {
            assert_well_formed(&svg);
        }
        if let Ok(svg) = bode_svg_with(&g, &w, &o) {
            assert_well_formed(&svg);
        }
    }
    // a pure gain: no poles, no zeros
    let k = TransferFunction::new(&[2.0], &[1.0]).unwrap();
    assert_well_formed(&pole_zero_svg(&k).unwrap());
    assert_well_formed(&nyquist_svg(&k, &w).unwrap());
}
