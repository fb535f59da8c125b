//! SVG charts on the `plotters` crate's SVG backend (cargo feature **`plot`**).
//!
//! Every function returns the SVG document as a `String`; write it with `std::fs::write`.
//! Each chart has a title, axis labels with units, a light major grid and one legend, placed
//! in the corner of the plot area that covers no data (outside the plot area when every corner
//! would). Each data series is one or more `<polyline>`s (lines) or markers, so a test or a
//! reader can find them. Every chart has a `…_with` variant taking [`PlotOptions`] (title, axis
//! labels, size, axis ranges, legend position, font size); the plain functions use the
//! defaults, which come from the data.
//!
//! * [`bode_svg`] — magnitude (dB) and unwrapped phase (degrees) against log ω, with the gain
//!   and phase margins and the crossover frequencies marked;
//! * [`sigma_svg`] — the singular values of a MIMO model in dB against log ω, with its H∞
//!   peak marked;
//! * [`nyquist_svg`] — G(jω) for ω ≥ 0 with arrows for increasing ω, its mirror image, the
//!   critical point −1 and the unit circle, on equal axis scales;
//! * [`root_locus_svg`] — the branches of a [`RootLocus`], poles (×) and zeros (○), on equal
//!   scales around the poles, zeros, axis crossings and breakaway points;
//! * [`pole_zero_svg`] — a pole-zero map (with the unit circle in discrete time);
//! * [`time_responses_svg`] — several time responses on one chart;
//! * [`step_responses_svg`] — the same with each response's step metrics marked (final value,
//!   ±band, 10 %/90 % rise points, peak, settling time) and listed in the legend.
//!
//! ```
//! use kendali::{TransferFunction, frequency::logspace, plot::{bode_svg_with, PlotOptions}};
//! let g = TransferFunction::new(&[1.0], &[1.0, 2.0, 1.0])?;
//! let svg = bode_svg_with(&g, &logspace(-2.0, 2.0, 200)?, &PlotOptions::new().title("Lag"))?;
//! assert!(svg.starts_with("<svg") && svg.contains("polyline") && svg.contains("Lag"));
//! # Ok::<(), kendali::Error>(())
//! ```

mod figure;

use num_complex::Complex64;
use plotters::style::text_anchor::{HPos, VPos};

use self::figure::{range, render, valid_range, Figure, Label, Mark, Panel, Series, GREY, PALETTE};
use crate::frequency::{bode, frequency_response, margins};
use crate::stability::root_locus::{breakaway_points, imaginary_axis_crossings};
use crate::stability::RootLocus;
use crate::{Error, Result, StateSpace, StepInfo, StepInfoOptions, TransferFunction};

/// Largest magnitude of an axis end (1e300): ranges beyond it, or whose span overflows f64,
/// are refused before plotting (plotters would loop subdividing them).
pub const MAX_AXIS_MAGNITUDE: f64 = 1e300;

/// Where a chart's legend goes.
#[derive(Clone, Copy, Debug, Default, PartialEq, Eq)]
pub enum LegendPosition {
    /// The corner of the plot area whose box covers the fewest data points, or outside the
    /// plot area (to its right) when every corner would cover some.
    #[default]
    Auto,
    /// Inside the plot area, upper left.
    UpperLeft,
    /// Inside the plot area, upper right.
    UpperRight,
    /// Inside the plot area, lower left.
    LowerLeft,
    /// Inside the plot area, lower right.
    LowerRight,
    /// Right of the plot area (which narrows to make room).
    Outside,
    /// No legend.
    Hidden,
}

/// How a chart is drawn: title, axis labels, size, axis ranges, legend position, font size.
/// `None` fields take defaults from the data (the chart's kind for the title, the quantity's
/// name and unit for the labels, the data's extent for the ranges).
///
/// ```
/// use kendali::plot::{LegendPosition, PlotOptions};
/// let o = PlotOptions::new()
///     .title("Arm voltage")
///     .y_label("Voltage (V)")
///     .size(800, 500)
///     .y_range(-12.0, 12.0)
///     .legend(LegendPosition::Outside);
/// assert_eq!(o.y_label.as_deref(), Some("Voltage (V)"));
/// assert_eq!(PlotOptions::default().size, (1000, 700));
/// ```
#[derive(Clone, Debug, PartialEq)]
pub struct PlotOptions {
    /// The title above the chart (default: the chart's kind, e.g. "Bode diagram").
    pub title: Option<String>,
    /// The x-axis label with its unit (default: e.g. "Frequency (rad/s)", "Time (s)").
    pub x_label: Option<String>,
    /// The y-axis label with its unit (default: e.g. "Magnitude (dB)", "Output"); on a Bode
    /// diagram it names the magnitude panel.
    pub y_label: Option<String>,
    /// Width and height in pixels (default 1000 × 700; at least 200 × 150).
    pub size: (u32, u32),
    /// The x-axis range in data units (rad/s on frequency charts); default from the data.
    pub x_range: Option<(f64, f64)>,
    /// The y-axis range in data units (on a Bode diagram, of the magnitude panel in dB).
    pub y_range: Option<(f64, f64)>,
    /// Where the legend goes (default [`LegendPosition::Auto`]).
    pub legend: LegendPosition,
    /// The font size of axis labels and the legend in pixels (default 16; the title is 1.25
    /// times as large, tick labels 0.9 times; 6 to 72).
    pub font_size: u32,
}

impl Default for PlotOptions {
    fn default() -> Self {
        PlotOptions {
            title: None,
            x_label: None,
            y_label: None,
            size: (1000, 700),
            x_range: None,
            y_range: None,
            legend: LegendPosition::Auto,
            font_size: 16,
        }
    }
}

impl PlotOptions {
    /// The defaults (the same as [`PlotOptions::default`]).
    #[must_use]
    pub fn new() -> Self {
        Self::default()
    }
    /// Sets the title.
    #[must_use]
    pub fn title(mut self, title: impl Into<String>) -> Self {
        self.title = Some(title.into());
        self
    }
    /// Sets the x-axis label (name and unit, e.g. "Time (s)").
    #[must_use]
    pub fn x_label(mut self, label: impl Into<String>) -> Self {
        self.x_label = Some(label.into());
        self
    }
    /// Sets the y-axis label (name and unit, e.g. "Voltage (V)").
    #[must_use]
    pub fn y_label(mut self, label: impl Into<String>) -> Self {
        self.y_label = Some(label.into());
        self
    }
    /// Sets the size in pixels.
    #[must_use]
    pub fn size(mut self, width: u32, height: u32) -> Self {
        self.size = (width, height);
        self
    }
    /// Sets the x-axis range.
    #[must_use]
    pub fn x_range(mut self, min: f64, max: f64) -> Self {
        self.x_range = Some((min, max));
        self
    }
    /// Sets the y-axis range.
    #[must_use]
    pub fn y_range(mut self, min: f64, max: f64) -> Self {
        self.y_range = Some((min, max));
        self
    }
    /// Sets the legend position.
    #[must_use]
    pub fn legend(mut self, position: LegendPosition) -> Self {
        self.legend = position;
        self
    }
    /// Sets the font size in pixels.
    #[must_use]
    pub fn font_size(mut self, px: u32) -> Self {
        self.font_size = px;
        self
    }

    /// Checks the options: a size of at least 200 × 150 pixels (at most 20000 each way), a font
    /// size from 6 to 72 pixels, and axis ranges finite with max > min.
    ///
    /// # Errors
    /// [`Error::InvalidParameter`] naming the offending option.
    ///
    /// ```
    /// use kendali::plot::PlotOptions;
    /// assert!(PlotOptions::new().validate().is_ok());
    /// assert!(PlotOptions::new().x_range(1.0, 1.0).validate().is_err());
    /// assert!(PlotOptions::new().y_range(0.0, f64::NAN).validate().is_err());
    /// assert!(PlotOptions::new().size(10, 10).validate().is_err());
    /// ```
    pub fn validate(&self) -> Result<()> {
        let (w, h) = self.size;
        if !(200..=20_000).contains(&w) || !(150..=20_000).contains(&h) {
            return Err(Error::InvalidParameter {
                name: "size",
                value: f64::from(w.min(h)),
                reason: "a chart needs 200 × 150 to 20000 × 20000 pixels",
            });
        }
        if !(6..=72).contains(&self.font_size) {
            return Err(Error::InvalidParameter {
                name: "font_size",
                value: f64::from(self.font_size),
                reason: "the font size must be 6 to 72 pixels",
            });
        }
        for (name, r) in [("x_range", self.x_range), ("y_range", self.y_range)] {
            if let Some(r) = r {
                if !valid_range(r) {
                    return Err(Error::InvalidParameter {
                        name,
                        value: r.0,
                        reason: "an axis range must be finite within ±1e300 with max > min",
                    });
                }
            }
        }
        Ok(())
    }

    fn title_or(&self, default: &str) -> String {
        self.title.clone().unwrap_or_else(|| default.to_string())
    }
    fn x_or(&self, default: &str) -> String {
        self.x_label.clone().unwrap_or_else(|| default.to_string())
    }
    fn y_or(&self, default: &str) -> String {
        self.y_label.clone().unwrap_or_else(|| default.to_string())
    }
    /// The x range on a log10 frequency axis.
    fn log_x_range(&self) -> Result<Option<(f64, f64)>> {
        match self.x_range {
            None => Ok(None),
            Some((a, b)) if a > 0.0 && b > a && b.is_finite() => Ok(Some((a.log10(), b.log10()))),
            Some((a, _)) => Err(Error::InvalidParameter {
                name: "x_range",
                value: a,
                reason: "a log frequency axis needs 0 < min < max < ∞",
            }),
        }
    }
}

/// Quantity names and units the charts use by default.
pub mod labels {
    /// Frequency axis.
    pub const FREQUENCY: &str = "Frequency (rad/s)";
    /// Bode magnitude.
    pub const MAGNITUDE_DB: &str = "Magnitude (dB)";
    /// Bode phase.
    pub const PHASE_DEG: &str = "Phase (deg)";
    /// Singular values.
    pub const SINGULAR_VALUES_DB: &str = "Singular values (dB)";
    /// Time axis.
    pub const TIME: &str = "Time (s)";
    /// A time response's value when the caller names none.
    pub const OUTPUT: &str = "Output";
    /// Complex plane, real part (Nyquist, z-plane).
    pub const REAL: &str = "Real axis";
    /// Complex plane, imaginary part (Nyquist, z-plane).
    pub const IMAGINARY: &str = "Imaginary axis";
    /// s-plane, real part.
    pub const REAL_S: &str = "Real axis (1/s)";
    /// s-plane, imaginary part.
    pub const IMAGINARY_S: &str = "Imaginary axis (rad/s)";
}

fn check_omega(omega: &[f64]) -> Result<(f64, f64)> {
    if omega.len() < 2 {
        return Err(Error::EmptyInput {
            what: "frequency grid (at least two points)",
        });
    }
    let lo = omega.iter().copied().fold(f64::INFINITY, f64::min);
    let hi = omega.iter().copied().fold(0.0, f64::max);
    if !(lo > 0.0 && hi > lo && hi.is_finite()) {
        return Err(Error::InvalidParameter {
            name: "omega",
            value: lo,
            reason: "a log axis needs finite frequencies > 0",
        });
    }
    Ok((lo, hi))
}

fn sig(x: f64, digits: usize) -> String {
    crate::polynomial::display::significant(x, digits)
}

/// `ys` at log10 ω = `x`, linearly interpolated in log ω (the grid may run either way).
fn interp(lw: &[f64], ys: &[f64], x: f64) -> Option<f64> {
    lw.windows(2).zip(ys.windows(2)).find_map(|(w, y)| {
        let (a, b) = (w[0].min(w[1]), w[0].max(w[1]));
        (x >= a && x <= b && b > a && y[0].is_finite() && y[1].is_finite())
            .then(|| y[0] + (y[1] - y[0]) * (x - w[0]) / (w[1] - w[0]))
    })
}

/// A label beside a point: right of it in the left 70 % of the x range, else left of it.
fn beside(text: String, at: (f64, f64), x: (f64, f64), color: plotters::style::RGBColor) -> Label {
    let right = at.0 < x.0 + 0.7 * (x.1 - x.0);
    Label {
        text,
        at,
        color,
        offset: (if right { 10 } else { -10 }, 0),
        h: if right { HPos::Left } else { HPos::Right },
        v: VPos::Center,
    }
}

/// How far below the largest singular value [`sigma_svg`] draws, in dB: lower values (and
/// σ = 0) sit on this floor, so the rounding-level singular values of a rank-deficient model
/// (1e-16 relative, −320 dB) do not squeeze the rest of the chart.
///
/// ```
/// assert_eq!(kendali::plot::SIGMA_FLOOR_DB, 120.0); // σ below 1e-6·σ_max is drawn at 1e-6·σ_max
/// ```
pub const SIGMA_FLOOR_DB: f64 = 120.0;
/// Bode magnitude and phase of `g` on the grid `omega` (rad/s, > 0), one panel each, with the
/// default [`PlotOptions`]; see [`bode_svg_with`].
///
/// # Errors
/// As [`bode_svg_with`].
///
/// ```
/// use kendali::{TransferFunction, frequency::logspace, plot::bode_svg};
/// let l = TransferFunction::new(&[4.0], &[1.0, 3.0, 3.0, 1.0])?; // 4/(s + 1)³
/// let svg = bode_svg(&l, &logspace(-2.0, 2.0, 400)?)?;
/// assert!(svg.contains("GM = 6.0 dB") && svg.contains("PM = 27.1°"));
/// # Ok::<(), kendali::Error>(())
/// ```
pub fn bode_svg(g: &TransferFunction, omega: &[f64]) -> Result<String> {
    bode_svg_with(g, omega, &PlotOptions::default())
}

/// Bode magnitude (dB) and unwrapped phase (degrees) of `g` against log ω on the grid `omega`
/// (rad/s, > 0), one panel each and one legend. Where the loop `g` has them within the grid
/// ([`margins()`](crate::frequency::margins())), the gain crossover ωc and the phase
/// crossover ω180 are dashed vertical lines through both panels (their frequencies in the
/// legend), the phase margin is a segment from
/// −180° to the phase at ωc labelled "PM = …°", and the gain margin a segment from the
/// magnitude at ω180 to 0 dB labelled "GM = … dB".
///
/// `options.y_label` and `y_range` apply to the magnitude panel, `x_range` (rad/s) to both.
///
/// # Errors
/// [`Error::EmptyInput`] for fewer than two frequencies, [`Error::InvalidParameter`] for
/// non-positive ones or invalid options; errors of [`bode()`]; [`Error::MethodNotApplicable`]
/// if drawing fails.
///
/// ```
/// use kendali::{TransferFunction, frequency::logspace, plot::{bode_svg_with, PlotOptions}};
/// let g = TransferFunction::new(&[1.0], &[1.0, 1.0])?;
/// let o = PlotOptions::new().title("First-order lag").x_range(0.1, 10.0);
/// let svg = bode_svg_with(&g, &logspace(-2.0, 2.0, 200)?, &o)?;
/// assert!(svg.contains("First-order lag") && svg.contains("Phase (deg)"));
/// # Ok::<(), kendali::Error>(())
/// ```
pub fn bode_svg_with(g: &TransferFunction, omega: &[f64], options: &PlotOptions) -> Result<String> {
    options.validate()?;
    check_omega(omega)?;
    let b = bode(g, omega)?;
    let lw: Vec<f64> = omega.iter().map(|w| w.log10()).collect();
    let x = match options.log_x_range()? {
        Some(r) => r,
        None => range(lw.iter().copied(), 0.0),
    };
    let m = margins(g).ok();
    let in_view = |w: f64| w.is_finite() && w > 0.0 && w.log10() >= x.0 && w.log10() <= x.1;
    let gc = m
        .and_then(|m| m.gain_crossover_frequency)
        .filter(|&w| in_view(w));
    let pc = m
        .and_then(|m| m.phase_crossover_frequency)
        .filter(|&w| in_view(w));
    let visible = |ys: &[f64]| -> Vec<f64> {
        lw.iter()
            .zip(ys)
            .filter(|(w, _)| **w >= x.0 && **w <= x.1)
            .map(|(_, y)| *y)
            .collect()
    };
    // Magnitude panel.
    let mag_vis = visible(&b.magnitude_db);
    let mut mag_y = range(
        mag_vis
            .iter()
            .copied()
            .chain(pc.map(|_| 0.0))
            .chain(gc.map(|_| 0.0)),
        0.06,
    );
    if let Some(r) = options.y_range {
        mag_y = r;
    }
    let mut mag = Panel::new("", &options.y_or(labels::MAGNITUDE_DB), x, mag_y);
    mag.x_log = true;
    let pts =
        |ys: &[f64]| -> Vec<(f64, f64)> { lw.iter().copied().zip(ys.iter().copied()).collect() };
    mag.series.push(Series::line(
        Some("G(jω)".into()),
        pts(&b.magnitude_db),
        PALETTE[0],
    ));
    // Phase panel.
    let ph_c = gc.and_then(|w| interp(&lw, &b.phase_deg, w.log10()));
    let reference = match (m, ph_c) {
        (Some(m), Some(p)) => Some(p - m.phase_margin_deg),
        _ => None,
    };
    let ph_vis = visible(&b.phase_deg);
    let ph_y = range(ph_vis.iter().copied().chain(reference), 0.08);
    let mut ph = Panel::new(&options.x_or(labels::FREQUENCY), labels::PHASE_DEG, x, ph_y);
    ph.x_log = true;
    ph.series.push(Series::line(
        Some("G(jω)".into()),
        pts(&b.phase_deg),
        PALETTE[0],
    ));
    let green = PALETTE[2];
    let red = PALETTE[3];
    if let (Some(w), Some(m)) = (gc, m) {
        let xc = w.log10();
        let label = format!("gain crossover ωc = {} rad/s", sig(w, 4));
        mag.series.push(Series::dashed(
            Some(label.clone()),
            vec![(xc, mag_y.0), (xc, mag_y.1)],
            GREY,
            (6, 4),
        ));
        ph.series.push(Series::dashed(
            Some(label),
            vec![(xc, ph_y.0), (xc, ph_y.1)],
            GREY,
            (6, 4),
        ));
        mag.series.push(Series::dashed(
            None,
            vec![(x.0, 0.0), (x.1, 0.0)],
            GREY,
            (2, 3),
        ));
        mag.series
            .push(Series::markers(None, vec![(xc, 0.0)], GREY, Mark::Dot));
        if let (Some(p), Some(r)) = (ph_c, reference) {
            ph.series
                .push(Series::dashed(None, vec![(x.0, r), (x.1, r)], GREY, (2, 3)));
            let mut seg = Series::line(None, vec![(xc, r), (xc, p)], green);
            seg.kind = figure::Kind::Line {
                width: 4,
                dash: None,
            };
            ph.series.push(seg);
            ph.labels.push(beside(
                format!("PM = {:.1}°", m.phase_margin_deg),
                (xc, 0.5 * (r + p)),
                x,
                green,
            ));
        }
    }
    if let (Some(w), Some(m)) = (pc, m) {
        let x180 = w.log10();
        let label = format!("phase crossover ω180 = {} rad/s", sig(w, 4));
        let c = PALETTE[4];
        mag.series.push(Series::dashed(
            Some(label.clone()),
            vec![(x180, mag_y.0), (x180, mag_y.1)],
            c,
            (6, 4),
        ));
        ph.series.push(Series::dashed(
            Some(label),
            vec![(x180, ph_y.0), (x180, ph_y.1)],
            c,
            (6, 4),
        ));
        if gc.is_none() {
            mag.series.push(Series::dashed(
                None,
                vec![(x.0, 0.0), (x.1, 0.0)],
                GREY,
                (2, 3),
            ));
        }
        if let Some(mv) = interp(&lw, &b.magnitude_db, x180) {
            let mut seg = Series::line(None, vec![(x180, mv), (x180, 0.0)], red);
            seg.kind = figure::Kind::Line {
                width: 4,
                dash: None,
            };
            mag.series.push(seg);
            mag.labels.push(beside(
                format!("GM = {:.1} dB", m.gain_margin_db),
                (x180, 0.5 * mv),
                x,
                red,
            ));
        }
        if let Some(pv) = interp(&lw, &b.phase_deg, x180) {
            ph.series
                .push(Series::markers(None, vec![(x180, pv)], c, Mark::Dot));
        }
    }
    let fig = Figure {
        title: options.title_or("Bode diagram"),
        panels: vec![mag, ph],
    };
    render(&fig, options)
}

/// The singular values of `sys` with the default [`PlotOptions`]; see [`sigma_svg_with`].
///
/// # Errors
/// As [`sigma_svg_with`].
///
/// # Examples
/// ```
/// use kendali::{frequency::logspace, plot::sigma_svg, StateSpace};
/// use nalgebra::dmatrix;
/// // diag(1/(s + 1), 10/(s² + 0.2s + 1)): σ1 peaks at 50 (34 dB) near 1 rad/s
/// let g = StateSpace::new(dmatrix![-1.0, 0.0, 0.0; 0.0, 0.0, 1.0; 0.0, -1.0, -0.2],
///                         dmatrix![1.0, 0.0; 0.0, 0.0; 0.0, 10.0],
///                         dmatrix![1.0, 0.0, 0.0; 0.0, 1.0, 0.0], dmatrix![0.0, 0.0; 0.0, 0.0])?;
/// let svg = sigma_svg(&g, &logspace(-2.0, 2.0, 400)?)?;
/// assert!(svg.contains("σ1") && svg.contains("σ2") && svg.contains("H∞ = 34.0"));
/// # Ok::<(), kendali::Error>(())
/// ```
pub fn sigma_svg(sys: &StateSpace, omega: &[f64]) -> Result<String> {
    sigma_svg_with(sys, omega, &PlotOptions::default())
}

/// The singular values of `sys` (MATLAB's `sigma` plot): σ₁ ≥ σ₂ ≥ … of G(jω) (G(e^{jωTs})
/// for a discrete model) in dB, 20·log₁₀σ, against log ω on the grid `omega` (rad/s, > 0);
/// one polyline per singular value, labelled "σ1", "σ2", …, and, for a stable model, the H∞
/// norm ([`StateSpace::hinf_norm`]) marked by a black dot at (peak frequency, 20·log₁₀‖G‖∞)
/// and labelled "H∞ = … dB at ω = … rad/s" (4 significant digits). A peak outside the grid
/// (at dc, at ∞, or beyond either end) is marked at the nearer end of the grid, its label
/// giving the true frequency; an unstable model has no H∞ norm and is labelled so instead.
/// Values more than [`SIGMA_FLOOR_DB`] below the largest are drawn on that floor.
///
/// # Errors
/// [`Error::EmptyInput`] for fewer than two frequencies, [`Error::InvalidParameter`] for
/// non-positive or infinite ones or invalid options; the errors of [`StateSpace::sigma`]
/// ([`Error::NonFinite`] for a NaN frequency, [`Error::Singular`] on an imaginary-axis pole)
/// and of [`StateSpace::hinf_norm`]; [`Error::MethodNotApplicable`] if drawing fails.
///
/// ```
/// use kendali::{frequency::logspace, plot::{sigma_svg_with, PlotOptions}, StateSpace};
/// use nalgebra::dmatrix;
/// let g = StateSpace::new(dmatrix![-1.0], dmatrix![1.0, 1.0], dmatrix![1.0; 2.0],
///                         dmatrix![0.0, 0.0; 0.0, 0.0])?;
/// let svg = sigma_svg_with(&g, &logspace(-2.0, 2.0, 100)?, &PlotOptions::new().title("Plant"))?;
/// assert!(svg.contains("Plant") && svg.contains("Singular values (dB)"));
/// # Ok::<(), kendali::Error>(())
/// ```
pub fn sigma_svg_with(sys: &StateSpace, omega: &[f64], options: &PlotOptions) -> Result<String> {
    options.validate()?;
    let (lo, hi) = check_omega(omega)?;
    let sv = sys.sigma(omega)?;
    let peak = match sys.hinf_norm() {
        Ok(h) => Some(h),
        Err(Error::NotStable { .. }) => None,
        Err(e) => return Err(e),
    };
    let peak_db = peak.map(|h| 20.0 * h.norm.log10());
    let count = sys.inputs().min(sys.outputs());
    let top = sv
        .iter()
        .flatten()
        .map(|&v| 20.0 * v.log10())
        .chain(peak_db)
        .filter(|v| v.is_finite())
        .fold(f64::NEG_INFINITY, f64::max);
    let floor = top - SIGMA_FLOOR_DB;
    let db = |v: f64| {
        let x = 20.0 * v.log10();
        if x.is_nan() || x < floor {
            floor
        } else {
            x
        }
    };
    let (y0, mut y1) = range(
        sv.iter()
            .flatten()
            .map(|&v| db(v))
            .chain(peak_db.filter(|v| v.is_finite())),
        0.05,
    );
    // Head-room for the peak's label above its dot.
    y1 += 0.08 * (y1 - y0);
    let y = options.y_range.unwrap_or((y0, y1));
    let x = options.log_x_range()?.unwrap_or((lo.log10(), hi.log10()));
    let mut p = Panel::new(
        &options.x_or(labels::FREQUENCY),
        &options.y_or(labels::SINGULAR_VALUES_DB),
        x,
        y,
    );
    p.x_log = true;
    for k in 0..count {
        let pts: Vec<(f64, f64)> = omega
            .iter()
            .zip(&sv)
            .map(|(&w, row)| (w.log10(), db(row[k])))
            .collect();
        p.series.push(Series::line(
            Some(format!("σ{}", k + 1)),
            pts,
            PALETTE[k % PALETTE.len()],
        ));
    }
    let black = plotters::style::RGBColor(0, 0, 0);
    match (peak, peak_db) {
        (Some(h), Some(level)) if level.is_finite() => {
            let at = h.peak_frequency.clamp(lo, hi).log10();
            let at_text = if h.peak_frequency.is_infinite() {
                "∞".to_string()
            } else {
                sig(h.peak_frequency, 4)
            };
            p.series
                .push(Series::markers(None, vec![(at, level)], black, Mark::Dot));
            // Above the dot, running right of it (left of it in the right half).
            let right = at < 0.5 * (x.0 + x.1);
            p.labels.push(Label {
                text: format!("H∞ = {level:.1} dB at ω = {at_text} rad/s"),
                at: (at, level),
                color: black,
                offset: (if right { 6 } else { -6 }, -8),
                h: if right { HPos::Left } else { HPos::Right },
                v: VPos::Bottom,
            });
        }
        _ => p.labels.push(Label {
            text: "unstable: no H∞ norm".to_string(),
            at: (x.0, y.1),
            color: black,
            offset: (10, 10),
            h: HPos::Left,
            v: VPos::Top,
        }),
    }
    let fig = Figure {
        title: options.title_or("Singular values"),
        panels: vec![p],
    };
    render(&fig, options)
}

/// The Nyquist plot of `g` on the grid `omega` with the default [`PlotOptions`]; see
/// [`nyquist_svg_with`].
///
/// # Errors
/// As [`nyquist_svg_with`].
///
/// ```
/// use kendali::{TransferFunction, frequency::logspace, plot::nyquist_svg};
/// let g = TransferFunction::new(&[2.0], &[1.0, 3.0, 3.0, 1.0])?;
/// let svg = nyquist_svg(&g, &logspace(-2.0, 2.0, 300)?)?;
/// assert!(svg.contains("G(jω), ω ≥ 0") && svg.contains("G(−jω)") && svg.contains("−1"));
/// # Ok::<(), kendali::Error>(())
/// ```
pub fn nyquist_svg(g: &TransferFunction, omega: &[f64]) -> Result<String> {
    nyquist_svg_with(g, omega, &PlotOptions::default())
}

/// How far from the origin the default Nyquist view reaches when the curve goes further: the
/// view holds the critical point, the unit circle and the part of the curve with
/// |G| ≤ this (pass `x_range`/`y_range` to see more).
///
/// ```
/// assert_eq!(kendali::plot::NYQUIST_VIEW_RADIUS, 4.0);
/// ```
pub const NYQUIST_VIEW_RADIUS: f64 = 4.0;

/// The Nyquist plot of `g` on the grid `omega` (rad/s, ≥ 0, in increasing order for the
/// arrows to point the right way): G(jω) (solid, with arrows for increasing ω), its mirror
/// G(−jω) (dashed), the critical point −1 (a red +) and the unit circle (dotted), on equal
/// axis scales. The default view holds −1, the unit circle and the curve, clipped to
/// |G| ≤ [`NYQUIST_VIEW_RADIUS`] when it reaches further (a loop with integrators).
///
/// # Errors
/// [`Error::EmptyInput`] for fewer than two frequencies; [`Error::InvalidParameter`] for
/// invalid options; [`Error::MethodNotApplicable`] if drawing fails.
///
/// ```
/// use kendali::{TransferFunction, frequency::logspace, plot::{nyquist_svg_with, PlotOptions}};
/// let l = TransferFunction::new(&[1.0], &[1.0, 1.0, 0.0])?; // 1/(s(s + 1)): G(j0) = ∞
/// let svg = nyquist_svg_with(&l, &logspace(-3.0, 2.0, 400)?, &PlotOptions::new().title("Loop"))?;
/// assert!(svg.contains("Loop") && svg.contains("unit circle"));
/// # Ok::<(), kendali::Error>(())
/// ```
pub fn nyquist_svg_with(
    g: &TransferFunction,
    omega: &[f64],
    options: &PlotOptions,
) -> Result<String> {
    options.validate()?;
    if omega.len() < 2 {
        return Err(Error::EmptyInput {
            what: "frequency grid (at least two points)",
        });
    }
    let r: Vec<Complex64> = frequency_response(g, omega)
        .into_iter()
        .map(|z| {
            if z.re.is_finite() && z.im.is_finite() {
                z
            } else {
                Complex64::new(f64::NAN, f64::NAN)
            }
        })
        .collect();
    let far = r
        .iter()
        .filter(|z| z.re.is_finite())
        .any(|z| z.norm() > NYQUIST_VIEW_RADIUS);
    let near: Vec<&Complex64> = r
        .iter()
        .filter(|z| z.re.is_finite() && (!far || z.norm() <= NYQUIST_VIEW_RADIUS))
        .collect();
    let xs = near.iter().map(|z| z.re).chain([-1.1, 1.05]);
    let ys = near.iter().flat_map(|z| [z.im, -z.im]).chain([-1.05, 1.05]);
    let x = options.x_range.unwrap_or(range(xs, 0.06));
    let y = options.y_range.unwrap_or(range(ys, 0.06));
    let mut p = Panel::new(
        &options.x_or(labels::REAL),
        &options.y_or(labels::IMAGINARY),
        x,
        y,
    );
    p.equal = options.x_range.is_none() && options.y_range.is_none();
    p.axes = true;
    let circle: Vec<(f64, f64)> = (0..=200)
        .map(|k| {
            let t = std::f64::consts::TAU * f64::from(k) / 200.0;
            (t.cos(), t.sin())
        })
        .collect();
    p.series.push(Series::dashed(
        Some("unit circle".into()),
        circle,
        plotters::style::RGBColor(160, 160, 160),
        (3, 3),
    ));
    let mut mirror = Series::dashed(
        Some("G(−jω)".into()),
        r.iter().map(|z| (z.re, -z.im)).collect(),
        PALETTE[0],
        (7, 5),
    );
    mirror.data = true;
    p.series.push(mirror);
    let mut main = Series::line(
        Some("G(jω), ω ≥ 0".into()),
        r.iter().map(|z| (z.re, z.im)).collect(),
        PALETTE[0],
    );
    main.arrows = true;
    p.series.push(main);
    let mut crit = Series::markers(
        Some("critical point −1".into()),
        vec![(-1.0, 0.0)],
        PALETTE[3],
        Mark::Plus,
    );
    crit.kind = figure::Kind::Markers {
        mark: Mark::Plus,
        size: 9,
    };
    p.series.push(crit);
    p.labels.push(Label {
        text: "−1".into(),
        at: (-1.0, 0.0),
        color: PALETTE[3],
        offset: (-6, 8),
        h: HPos::Right,
        v: VPos::Top,
    });
    let fig = Figure {
        title: options.title_or("Nyquist diagram"),
        panels: vec![p],
    };
    render(&fig, options)
}

/// The view of a complex-plane chart: the bounding box of the points of interest, widened by
/// a third of its size (at least ±0.5·scale around a single point).
fn plane_view(points: &[Complex64]) -> ((f64, f64), (f64, f64)) {
    let pts: Vec<&Complex64> = points
        .iter()
        .filter(|z| z.re.is_finite() && z.im.is_finite())
        .collect();
    let (x0, x1) = range(pts.iter().map(|z| z.re), 0.0);
    let (y0, y1) = range(pts.iter().map(|z| z.im), 0.0);
    let scale = pts.iter().map(|z| z.norm()).fold(0.0, f64::max).max(1e-3);
    let span = (x1 - x0).max(y1 - y0).max(0.5 * scale);
    let pad = span / 3.0;
    ((x0 - pad, x1 + pad), (y0 - pad, y1 + pad))
}

fn unit_circle() -> Vec<(f64, f64)> {
    (0..=200)
        .map(|k| {
            let t = std::f64::consts::TAU * f64::from(k) / 200.0;
            (t.cos(), t.sin())
        })
        .collect()
}

/// The branches of a computed [`RootLocus`] with the open-loop poles (×) and zeros (○) of
/// `g`, with the default [`PlotOptions`]; see [`root_locus_svg_with`].
///
/// # Errors
/// As [`root_locus_svg_with`].
///
/// ```
/// use kendali::{TransferFunction, plot::root_locus_svg, stability::{root_locus, RootLocusOptions}};
/// let g = TransferFunction::new(&[1.0], &[1.0, 3.0, 2.0, 0.0])?;
/// let rl = root_locus(&g, &RootLocusOptions { k_max: Some(20.0), ..Default::default() })?;
/// let svg = root_locus_svg(&g, &rl)?;
/// assert!(svg.matches("<polyline").count() >= 3 && svg.contains("branch 3"));
/// # Ok::<(), kendali::Error>(())
/// ```
pub fn root_locus_svg(g: &TransferFunction, locus: &RootLocus) -> Result<String> {
    root_locus_svg_with(g, locus, &PlotOptions::default())
}

/// The branches of a computed [`RootLocus`] (a polyline each, "branch 1", …), the open-loop
/// poles (×) and zeros (○) of `g`, the imaginary-axis crossings (◆) within the locus's gains,
/// both axes and, for a discrete `g`, the unit circle, on equal axis scales. The default view
/// is the box around the poles, zeros, crossings and breakaway points (widened by a third),
/// not the far asymptotes; branches are clipped to it.
///
/// # Errors
/// Root-finder errors; [`Error::InvalidParameter`] for invalid options;
/// [`Error::MethodNotApplicable`] if drawing fails.
///
/// ```
/// use kendali::{TransferFunction, plot::{root_locus_svg_with, PlotOptions}};
/// use kendali::stability::{root_locus, RootLocusOptions};
/// let g = TransferFunction::new(&[1.0, 3.0], &[1.0, 1.0, 0.0])?;
/// let rl = root_locus(&g, &RootLocusOptions { k_max: Some(50.0), ..Default::default() })?;
/// let svg = root_locus_svg_with(&g, &rl, &PlotOptions::new().x_range(-8.0, 2.0).y_range(-4.0, 4.0))?;
/// assert!(svg.contains("open-loop zeros"));
/// # Ok::<(), kendali::Error>(())
/// ```
pub fn root_locus_svg_with(
    g: &TransferFunction,
    locus: &RootLocus,
    options: &PlotOptions,
) -> Result<String> {
    options.validate()?;
    let poles = g.poles()?;
    let zeros = g.zeros()?;
    let k_top = locus.gains().last().copied().unwrap_or(f64::INFINITY);
    let crossings: Vec<Complex64> = if g.is_discrete() {
        Vec::new()
    } else {
        imaginary_axis_crossings(g)
            .unwrap_or_default()
            .into_iter()
            .filter(|c| c.gain <= k_top && c.gain > 0.0 && c.omega > 0.0)
            .flat_map(|c| [Complex64::new(0.0, c.omega), Complex64::new(0.0, -c.omega)])
            .collect()
    };
    let breaks: Vec<Complex64> = breakaway_points(g)
        .unwrap_or_default()
        .into_iter()
        .filter(|b| b.gain <= k_top)
        .map(|b| Complex64::new(b.s, 0.0))
        .collect();
    let mut key: Vec<Complex64> = poles
        .iter()
        .chain(&zeros)
        .chain(&crossings)
        .chain(&breaks)
        .copied()
        .collect();
    key.push(Complex64::new(0.0, 0.0));
    if g.is_discrete() {
        key.extend([Complex64::new(-1.0, -1.0), Complex64::new(1.0, 1.0)]);
    }
    if key.len() == 1 {
        key.extend(locus.branches().iter().flatten().copied());
    }
    let (vx, vy) = plane_view(&key);
    let (re, im) = if g.is_discrete() {
        (labels::REAL, labels::IMAGINARY)
    } else {
        (labels::REAL_S, labels::IMAGINARY_S)
    };
    let mut p = Panel::new(
        &options.x_or(re),
        &options.y_or(im),
        options.x_range.unwrap_or(vx),
        options.y_range.unwrap_or(vy),
    );
    p.equal = options.x_range.is_none() && options.y_range.is_none();
    p.axes = true;
    if g.is_discrete() {
        p.series.push(Series::dashed(
            Some("unit circle".into()),
            unit_circle(),
            plotters::style::RGBColor(160, 160, 160),
            (3, 3),
        ));
    }
    for (i, b) in locus.branches().iter().enumerate() {
        p.series.push(Series::line(
            Some(format!("branch {}", i + 1)),
            b.iter().map(|z| (z.re, z.im)).collect(),
            PALETTE[i % PALETTE.len()],
        ));
    }
    let black = plotters::style::RGBColor(0, 0, 0);
    p.series.push(Series::markers(
        Some("open-loop poles".into()),
        poles.iter().map(|z| (z.re, z.im)).collect(),
        black,
        Mark::Cross,
    ));
    if !zeros.is_empty() {
        p.series.push(Series::markers(
            Some("open-loop zeros".into()),
            zeros.iter().map(|z| (z.re, z.im)).collect(),
            black,
            Mark::Ring,
        ));
    }
    if !crossings.is_empty() {
        let mut s = Series::markers(
            Some("imaginary-axis crossings".into()),
            crossings.iter().map(|z| (z.re, z.im)).collect(),
            GREY,
            Mark::Diamond,
        );
        s.kind = figure::Kind::Markers {
            mark: Mark::Diamond,
            size: 5,
        };
        p.series.push(s);
    }
    let fig = Figure {
        title: options.title_or("Root locus"),
        panels: vec![p],
    };
    render(&fig, options)
}

/// A pole-zero map of `g` with the default [`PlotOptions`]; see [`pole_zero_svg_with`].
///
/// # Errors
/// As [`pole_zero_svg_with`].
///
/// ```
/// use kendali::{TransferFunction, plot::pole_zero_svg};
/// let svg = pole_zero_svg(&TransferFunction::new(&[1.0, 1.0], &[1.0, 2.0, 5.0])?)?;
/// assert!(svg.contains("<circle") && svg.contains("poles"));
/// # Ok::<(), kendali::Error>(())
/// ```
pub fn pole_zero_svg(g: &TransferFunction) -> Result<String> {
    pole_zero_svg_with(g, &PlotOptions::default())
}

/// A pole-zero map of `g`: poles (×), zeros (○), both axes and, for a discrete `g`, the unit
/// circle, on equal axis scales, the default view around the poles, zeros and the origin.
///
/// # Errors
/// Root-finder errors; [`Error::InvalidParameter`] for invalid options;
/// [`Error::MethodNotApplicable`] if drawing fails.
///
/// ```
/// use kendali::{TransferFunction, plot::{pole_zero_svg_with, PlotOptions}};
/// let gz = TransferFunction::new_discrete(&[1.0, 0.5], &[1.0, -1.2, 0.5], 0.1)?;
/// let svg = pole_zero_svg_with(&gz, &PlotOptions::new().title("Discrete plant"))?;
/// assert!(svg.contains("unit circle") && svg.contains("Discrete plant"));
/// # Ok::<(), kendali::Error>(())
/// ```
pub fn pole_zero_svg_with(g: &TransferFunction, options: &PlotOptions) -> Result<String> {
    options.validate()?;
    let poles = g.poles()?;
    let zeros = g.zeros()?;
    let mut key: Vec<Complex64> = poles.iter().chain(&zeros).copied().collect();
    key.push(Complex64::new(0.0, 0.0));
    if g.is_discrete() {
        key.extend([Complex64::new(-1.0, -1.0), Complex64::new(1.0, 1.0)]);
    }
    let (vx, vy) = plane_view(&key);
    let (re, im) = if g.is_discrete() {
        (labels::REAL, labels::IMAGINARY)
    } else {
        (labels::REAL_S, labels::IMAGINARY_S)
    };
    let mut p = Panel::new(
        &options.x_or(re),
        &options.y_or(im),
        options.x_range.unwrap_or(vx),
        options.y_range.unwrap_or(vy),
    );
    p.equal = options.x_range.is_none() && options.y_range.is_none();
    p.axes = true;
    if g.is_discrete() {
        p.series.push(Series::dashed(
            Some("unit circle".into()),
            unit_circle(),
            plotters::style::RGBColor(160, 160, 160),
            (3, 3),
        ));
    }
    p.series.push(Series::markers(
        Some(format!("poles ({})", poles.len())),
        poles.iter().map(|z| (z.re, z.im)).collect(),
        PALETTE[3],
        Mark::Cross,
    ));
    if !zeros.is_empty() {
        p.series.push(Series::markers(
            Some(format!("zeros ({})", zeros.len())),
            zeros.iter().map(|z| (z.re, z.im)).collect(),
            PALETTE[0],
            Mark::Ring,
        ));
    }
    let fig = Figure {
        title: options.title_or("Pole-zero map"),
        panels: vec![p],
    };
    render(&fig, options)
}

/// Several time responses on one chart with the default [`PlotOptions`]; see
/// [`time_responses_svg_with`].
///
/// # Errors
/// As [`time_responses_svg_with`].
///
/// ```
/// use kendali::plot::time_responses_svg;
/// let t: Vec<f64> = (0..100).map(|i| i as f64 * 0.05).collect();
/// let y1: Vec<f64> = t.iter().map(|t| 1.0 - (-t).exp()).collect();
/// let y2: Vec<f64> = t.iter().map(|t| 1.0 - (-2.0 * t).exp()).collect();
/// let svg = time_responses_svg(&[("tau = 1", &t, &y1), ("tau = 0.5", &t, &y2)])?;
/// assert!(svg.contains("tau = 0.5") && svg.matches("<polyline").count() >= 2);
/// # Ok::<(), kendali::Error>(())
/// ```
pub fn time_responses_svg(series: &[(&str, &[f64], &[f64])]) -> Result<String> {
    draw_time_responses(series, None, &PlotOptions::default())
}

/// Several time responses on one chart: `series` holds (label, t, y) with t and y of equal
/// length; x is "Time (s)", y "Output" unless `options` names them (e.g. "Voltage (V)").
/// Non-finite samples break a line.
///
/// # Errors
/// [`Error::EmptyInput`] without series; [`Error::DimensionMismatch`] when a t and y differ in
/// length; [`Error::InvalidParameter`] for invalid options; [`Error::MethodNotApplicable`] if
/// drawing fails.
///
/// ```
/// use kendali::plot::{time_responses_svg_with, PlotOptions};
/// let t: Vec<f64> = (0..100).map(|i| i as f64 * 0.05).collect();
/// let v: Vec<f64> = t.iter().map(|t| 12.0 * (-t).exp()).collect();
/// let o = PlotOptions::new().title("Motor voltage").y_label("Voltage (V)");
/// let svg = time_responses_svg_with(&[("Vm", &t, &v)], &o)?;
/// assert!(svg.contains("Voltage (V)") && svg.contains("Time (s)"));
/// # Ok::<(), kendali::Error>(())
/// ```
pub fn time_responses_svg_with(
    series: &[(&str, &[f64], &[f64])],
    options: &PlotOptions,
) -> Result<String> {
    draw_time_responses(series, None, options)
}

/// Step responses with their metrics, default [`PlotOptions`]; see [`step_responses_svg_with`].
///
/// # Errors
/// As [`time_responses_svg_with`].
///
/// ```
/// use kendali::plot::step_responses_svg;
/// use kendali::{StepInfoOptions, TransferFunction};
/// let g = TransferFunction::new(&[1.0], &[1.0, 0.8, 1.0])?;
/// let t: Vec<f64> = (0..=3000).map(|k| k as f64 * 0.01).collect();
/// let y = g.step_response(&t)?.output(0);
/// let opts = StepInfoOptions { y_final: Some(1.0), ..Default::default() };
/// let svg = step_responses_svg(&[("ζ = 0.4", &t, &y)], opts)?;
/// assert!(svg.contains("ζ = 0.4") && svg.contains("overshoot"));
/// # Ok::<(), kendali::Error>(())
/// ```
pub fn step_responses_svg(
    series: &[(&str, &[f64], &[f64])],
    options: StepInfoOptions,
) -> Result<String> {
    draw_time_responses(series, Some(options), &PlotOptions::default())
}

/// Several step responses on one chart with each one's [`StepInfo`] marked in its colour: the
/// final value (dashed) and the settling band (dotted), the rise-band crossings (○), the peak
/// (▲, when there is overshoot) and the settling time (a vertical line across the band). The
/// values — "overshoot … %" and "t_s … s" — are in the response's legend entry, so no label
/// can overlap another. A series whose metrics cannot be computed (e.g.
/// [`Error::NoSteadyState`]) is drawn without marks, so one unstable design does not hide the
/// others. The metrics use `metrics` as [`StepInfo::from_samples`] does.
///
/// # Errors
/// As [`time_responses_svg_with`].
///
/// ```
/// use kendali::plot::{step_responses_svg_with, PlotOptions};
/// use kendali::{StepInfoOptions, TransferFunction};
/// let g = TransferFunction::new(&[1.0], &[1.0, 0.8, 1.0])?;
/// let t: Vec<f64> = (0..=3000).map(|k| k as f64 * 0.01).collect();
/// let y = g.step_response(&t)?.output(0);
/// let o = PlotOptions::new().y_label("Speed (rad/s)");
/// let svg = step_responses_svg_with(&[("ζ = 0.4", &t, &y)], StepInfoOptions::default(), &o)?;
/// assert!(svg.contains("ζ = 0.4: overshoot 25.4 %, t_s"));
/// # Ok::<(), kendali::Error>(())
/// ```
pub fn step_responses_svg_with(
    series: &[(&str, &[f64], &[f64])],
    metrics: StepInfoOptions,
    options: &PlotOptions,
) -> Result<String> {
    draw_time_responses(series, Some(metrics), options)
}

fn draw_time_responses(
    series: &[(&str, &[f64], &[f64])],
    metrics: Option<StepInfoOptions>,
    options: &PlotOptions,
) -> Result<String> {
    options.validate()?;
    if series.is_empty() {
        return Err(Error::EmptyInput {
            what: "time-response series",
        });
    }
    for (_, t, y) in series {
        if t.len() != y.len() {
            return Err(Error::DimensionMismatch {
                what: "time and output of a series",
                expected: (t.len(), 1),
                found: (y.len(), 1),
            });
        }
    }
    let finite = |t: f64, y: f64| t.is_finite() && y.is_finite();
    let all = || {
        series
            .iter()
            .flat_map(|(_, t, y)| t.iter().copied().zip(y.iter().copied()))
            .filter(|&(t, y)| finite(t, y))
    };
    let x = options.x_range.unwrap_or(range(all().map(|p| p.0), 0.0));
    let y = options.y_range.unwrap_or(range(all().map(|p| p.1), 0.06));
    let mut p = Panel::new(
        &options.x_or(labels::TIME),
        &options.y_or(labels::OUTPUT),
        x,
        y,
    );
    for (i, (label, t, ys)) in series.iter().enumerate() {
        let c = PALETTE[i % PALETTE.len()];
        let pts: Vec<(f64, f64)> = t
            .iter()
            .zip(ys.iter())
            .map(|(&a, &b)| {
                if finite(a, b) {
                    (a, b)
                } else {
                    (f64::NAN, f64::NAN)
                }
            })
            .collect();
        let info = metrics.and_then(|o| StepInfo::from_samples(t, ys, o).ok().map(|i| (o, i)));
        let Some((opts, info)) = info else {
            p.series
                .push(Series::line(Some((*label).to_string()), pts, c));
            continue;
        };
        let ts_text = match info.settling_time {
            Some(ts) => format!("t_s {ts:.3} s"),
            None => "not settled".to_string(),
        };
        let text = if info.overshoot > 0.05 {
            format!("{label}: overshoot {:.1} %, {ts_text}", info.overshoot)
        } else {
            format!("{label}: {ts_text}")
        };
        p.series.push(Series::line(Some(text), pts, c));
        let (yi, yf) = (info.initial_value, info.steady_state);
        let step = yf - yi;
        let (ta, tb) = (t[0], t[t.len() - 1]);
        p.series
            .push(Series::dashed(None, vec![(ta, yf), (tb, yf)], c, (6, 4)));
        let band = opts.settling_band * step.abs();
        for level in [yf - band, yf + band] {
            p.series.push(Series::dashed(
                None,
                vec![(ta, level), (tb, level)],
                c,
                (2, 4),
            ));
        }
        // Rise-band crossings, interpolated as StepInfo interpolates them.
        let r: Vec<f64> = ys.iter().map(|&v| (v - yi) / step).collect();
        let rise: Vec<(f64, f64)> = [opts.rise_band.0, opts.rise_band.1]
            .iter()
            .filter_map(|&l| crate::metrics::first_crossing(t, &r, l).map(|tt| (tt, yi + l * step)))
            .collect();
        let mut rs = Series::markers(None, rise, c, Mark::Ring);
        rs.kind = figure::Kind::Markers {
            mark: Mark::Ring,
            size: 5,
        };
        p.series.push(rs);
        if info.overshoot > 0.05 {
            p.series.push(Series::markers(
                None,
                vec![(info.peak_time, info.peak)],
                c,
                Mark::Triangle,
            ));
        }
        if let Some(t_s) = info.settling_time {
            let mut ts = Series::line(
                None,
                vec![(t_s, yf - 3.0 * band), (t_s, yf + 3.0 * band)],
                c,
            );
            ts.data = false;
            p.series.push(ts);
        }
    }
    let default_title = if metrics.is_some() {
        "Step response"
    } else {
        "Time response"
    };
    let fig = Figure {
        title: options.title_or(default_title),
        panels: vec![p],
    };
    render(&fig, options)
}
