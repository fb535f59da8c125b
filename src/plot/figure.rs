//! The drawing layer under the public charts: a chart is described as a [`Figure`] (panels of
//! series, markers and labels in data coordinates) and [`render`] lays it out on plotters' SVG
//! backend — title, axis labels, a light major grid, margins wide enough for the tick labels,
//! equal axis scales where asked, lines clipped to the view, direction arrows, and one legend
//! placed where it covers no data.

use plotters::coord::types::RangedCoordf64;
use plotters::prelude::*;
use plotters::style::text_anchor::{HPos, Pos, VPos};

use super::{LegendPosition, PlotOptions};
use crate::{Error, Result};

pub(super) const PALETTE: [RGBColor; 6] = [
    RGBColor(31, 119, 180),
    RGBColor(255, 127, 14),
    RGBColor(44, 160, 44),
    RGBColor(214, 39, 40),
    RGBColor(148, 103, 189),
    RGBColor(140, 86, 75),
];
pub(super) const GREY: RGBColor = RGBColor(110, 110, 110);
const GRID: RGBColor = RGBColor(225, 225, 225);
const AXIS: RGBColor = RGBColor(90, 90, 90);
/// The legend box's border: tests find the legend by it.
pub(super) const LEGEND_BORDER: RGBColor = RGBColor(150, 150, 150);

fn fail<E>(_: E) -> Error {
    Error::MethodNotApplicable {
        method: "SVG plot",
        reason: "the plotters SVG backend reported a drawing error",
    }
}

/// A marker's shape.
#[derive(Clone, Copy, Debug, PartialEq)]
pub(super) enum Mark {
    Cross,
    Ring,
    Dot,
    Triangle,
    Plus,
    Diamond,
}

#[derive(Clone, Copy, Debug, PartialEq)]
pub(super) enum Kind {
    /// A polyline; `dash` = (on, off) pixels.
    Line {
        width: u32,
        dash: Option<(u32, u32)>,
    },
    /// One marker per point.
    Markers { mark: Mark, size: u32 },
}

#[derive(Clone, Debug)]
pub(super) struct Series {
    pub label: Option<String>,
    pub points: Vec<(f64, f64)>,
    pub color: RGBColor,
    pub kind: Kind,
    /// Arrowheads along the line in the direction of its points.
    pub arrows: bool,
    /// Whether the legend must keep clear of these points (false for reference lines).
    pub data: bool,
}

impl Series {
    pub fn line(label: Option<String>, points: Vec<(f64, f64)>, color: RGBColor) -> Self {
        Series {
            label,
            points,
            color,
            kind: Kind::Line {
                width: 2,
                dash: None,
            },
            arrows: false,
            data: true,
        }
    }
    pub fn dashed(
        label: Option<String>,
        points: Vec<(f64, f64)>,
        color: RGBColor,
        dash: (u32, u32),
    ) -> Self {
        Series {
            label,
            points,
            color,
            kind: Kind::Line {
                width: 1,
                dash: Some(dash),
            },
            arrows: false,
            data: false,
        }
    }
    pub fn markers(
        label: Option<String>,
        points: Vec<(f64, f64)>,
        color: RGBColor,
        mark: Mark,
    ) -> Self {
        Series {
            label,
            points,
            color,
            kind: Kind::Markers { mark, size: 7 },
            arrows: false,
            data: true,
        }
    }
}

/// Text at a data point, shifted by `offset` pixels, anchored at `pos`.
#[derive(Clone)]
pub(super) struct Label {
    pub text: String,
    pub at: (f64, f64),
    pub color: RGBColor,
    pub offset: (i32, i32),
    pub h: HPos,
    pub v: VPos,
}

#[derive(Clone)]
pub(super) struct Panel {
    pub x_label: String,
    pub y_label: String,
    /// The x data are log10 of the quantity: ticks are labelled 10^x.
    pub x_log: bool,
    pub x: (f64, f64),
    pub y: (f64, f64),
    /// One data unit is as long on both axes (x widened or y heightened to fit).
    pub equal: bool,
    /// Draw the lines x = 0 and y = 0.
    pub axes: bool,
    pub series: Vec<Series>,
    pub labels: Vec<Label>,
}

impl Panel {
    pub fn new(x_label: &str, y_label: &str, x: (f64, f64), y: (f64, f64)) -> Self {
        Panel {
            x_label: x_label.to_string(),
            y_label: y_label.to_string(),
            x_log: false,
            x,
            y,
            equal: false,
            axes: false,
            series: Vec::new(),
            labels: Vec::new(),
        }
    }
}

#[derive(Clone)]
pub(super) struct Figure {
    pub title: String,
    pub panels: Vec<Panel>,
}

/// (min, max) of finite values, padded by `pad` of the span (±1 around a flat value; (−1, 1)
/// when there is none).
pub(super) fn range(values: impl Iterator<Item = f64>, pad: f64) -> (f64, f64) {
    let (lo, hi) = values
        .filter(|v| v.is_finite())
        .fold((f64::INFINITY, f64::NEG_INFINITY), |(a, b), v| {
            (a.min(v), b.max(v))
        });
    if !lo.is_finite() {
        return (-1.0, 1.0);
    }
    let span = hi - lo;
    let (a, b) = if span > 1e-12 * lo.abs().max(hi.abs()) && span.is_finite() {
        (lo - pad * span, hi + pad * span)
    } else {
        let d = 0.5 * lo.abs().max(1.0);
        (lo - d, hi + d)
    };
    // the padding must not carry a range of huge data beyond what plotters can subdivide
    // (data beyond the limit leave the range invalid, and rendering refuses it)
    let m = super::MAX_AXIS_MAGNITUDE;
    (
        if lo >= -m { a.max(-m) } else { a },
        if hi <= m { b.min(m) } else { b },
    )
}

/// A usable axis range: finite ends within ±[`MAX_AXIS_MAGNITUDE`](super::MAX_AXIS_MAGNITUDE),
/// ordered and not degenerate (plotters loops without end on a range whose span is not
/// finite).
pub(super) fn valid_range(r: (f64, f64)) -> bool {
    let m = super::MAX_AXIS_MAGNITUDE;
    r.0.is_finite()
        && r.1.is_finite()
        && r.0 >= -m
        && r.1 <= m
        && r.1 > r.0
        && (r.1 - r.0) > 1e-12 * r.0.abs().max(r.1.abs())
}

/// The pixel font size plotters needs for `px` pixels in the SVG (it writes size/1.24).
fn font(px: f64) -> FontDesc<'static> {
    FontDesc::new(FontFamily::SansSerif, px * 1.24, FontStyle::Normal)
}

/// Estimated width of `text` in pixels at font size `px`.
pub(super) fn text_width(text: &str, px: f64) -> f64 {
    text.chars().count() as f64 * px * 0.56
}

/// The geometry of a laid-out chart, for placing the legend.
struct Drawn {
    /// Plot rectangles (x0, y0, x1, y1) in pixels, one per panel.
    plots: Vec<(i32, i32, i32, i32)>,
    /// Pixel positions of data points, per panel.
    points: Vec<Vec<(i32, i32)>>,
}

/// A tick label of a log10 axis: 10^v written out.
fn pow10_label(v: f64) -> String {
    let r = v.round();
    if (v - r).abs() < 1e-6 {
        let e = r as i32;
        if (-4..=5).contains(&e) {
            let x = 10f64.powi(e);
            if e < 0 {
                format!("{x:.*}", (-e) as usize)
            } else {
                format!("{x:.0}")
            }
        } else {
            format!("1e{e}")
        }
    } else {
        crate::polynomial::display::significant(10f64.powf(v), 2)
    }
}

/// Clips the segment a–b to the rectangle (Liang–Barsky); None when it is outside.
fn clip(
    a: (f64, f64),
    b: (f64, f64),
    (x0, x1): (f64, f64),
    (y0, y1): (f64, f64),
) -> Option<((f64, f64), (f64, f64))> {
    let (dx, dy) = (b.0 - a.0, b.1 - a.1);
    let (mut t0, mut t1) = (0.0f64, 1.0f64);
    for (p, q) in [
        (-dx, a.0 - x0),
        (dx, x1 - a.0),
        (-dy, a.1 - y0),
        (dy, y1 - a.1),
    ] {
        if p == 0.0 {
            if q < 0.0 {
                return None;
            }
        } else {
            let t = q / p;
            if p < 0.0 {
                t0 = t0.max(t);
            } else {
                t1 = t1.min(t);
            }
        }
    }
    // The ends themselves when not clipped: a + 1·(b − a) need not round to b.
    let at = |t: f64| {
        if t <= 0.0 {
            a
        } else if t >= 1.0 {
            b
        } else {
            (a.0 + t * dx, a.1 + t * dy)
        }
    };
    (t0 <= t1).then(|| (at(t0), at(t1)))
}

/// The parts of a polyline inside the view, as runs of points (NaN breaks a line).
pub(super) fn visible_runs(
    points: &[(f64, f64)],
    x: (f64, f64),
    y: (f64, f64),
) -> Vec<Vec<(f64, f64)>> {
    let inside = |p: (f64, f64)| p.0 >= x.0 && p.0 <= x.1 && p.1 >= y.0 && p.1 <= y.1;
    let finite = |p: (f64, f64)| p.0.is_finite() && p.1.is_finite();
    let mut runs = Vec::new();
    let mut cur: Vec<(f64, f64)> = Vec::new();
    if points.len() == 1 && finite(points[0]) && inside(points[0]) {
        return vec![points.to_vec()];
    }
    for w in points.windows(2) {
        let (a, b) = (w[0], w[1]);
        if !(finite(a) && finite(b)) {
            if cur.len() > 1 {
                runs.push(std::mem::take(&mut cur));
            }
            cur.clear();
            continue;
        }
        match clip(a, b, x, y) {
            Some((p, q)) => {
                if cur.is_empty() {
                    cur.push(p);
                } else if cur.last() != Some(&p) {
                    // entered again after leaving
                    runs.push(std::mem::take(&mut cur));
                    cur.push(p);
                }
                cur.push(q);
                if q != b {
                    runs.push(std::mem::take(&mut cur));
                }
            }
            None => {
                if cur.len() > 1 {
                    runs.push(std::mem::take(&mut cur));
                }
                cur.clear();
            }
        }
    }
    if cur.len() > 1 {
        runs.push(cur);
    }
    runs
}

type Chart<'a, 'b> = ChartContext<'a, SVGBackend<'b>, Cartesian2d<RangedCoordf64, RangedCoordf64>>;

/// The figure as an SVG document.
pub(super) fn render(fig: &Figure, opts: &PlotOptions) -> Result<String> {
    opts.validate()?;
    for p in &fig.panels {
        if !(valid_range(p.x) && valid_range(p.y)) {
            return Err(Error::InvalidParameter {
                name: "axis range",
                value: p.x.0,
                reason: "an axis range must be finite within ±1e300 with max > min: the data are too large (or too flat) to plot; rescale them or give x_range/y_range",
            });
        }
    }
    match opts.legend {
        LegendPosition::Auto => {
            let (svg, clear) = render_with(fig, opts, LegendPosition::Auto)?;
            if clear {
                Ok(svg)
            } else {
                Ok(render_with(fig, opts, LegendPosition::Outside)?.0)
            }
        }
        other => Ok(render_with(fig, opts, other)?.0),
    }
}

struct Entry<'s> {
    label: &'s str,
    color: RGBColor,
    kind: Kind,
}

fn entries(fig: &Figure) -> Vec<Entry<'_>> {
    let mut out: Vec<Entry> = Vec::new();
    for s in fig.panels.iter().flat_map(|p| &p.series) {
        if let Some(l) = &s.label {
            if !out.iter().any(|e| e.label == l) {
                out.push(Entry {
                    label: l,
                    color: s.color,
                    kind: s.kind,
                });
            }
        }
    }
    out
}

/// Renders with the legend at `legend`; the flag says whether the legend covers no data point
/// (always true outside the plot or without a legend).
fn render_with(fig: &Figure, opts: &PlotOptions, legend: LegendPosition) -> Result<(String, bool)> {
    let (w, h) = opts.size;
    let fs = f64::from(opts.font_size);
    let items = entries(fig);
    let line_h = (fs * 1.45).round() as i32;
    let sample = (fs * 2.0).round() as i32;
    let pad = (fs * 0.5).round() as i32;
    let cell_w = items
        .iter()
        .map(|e| text_width(e.label, fs))
        .fold(0.0, f64::max)
        .round() as i32
        + sample
        + 3 * pad;
    let show_legend = !items.is_empty() && legend != LegendPosition::Hidden;
    let outside = show_legend && legend == LegendPosition::Outside;
    // Outside: right of the plot when the legend is narrow, else below it in columns.
    let below = outside && f64::from(cell_w) > 0.3 * f64::from(w);
    let cols = if below {
        ((w as i32 - 2 * pad) / cell_w).clamp(1, items.len().max(1) as i32)
    } else {
        1
    };
    let rows = (items.len() as i32 + cols - 1) / cols;
    let box_w = cols * cell_w;
    let box_h = rows * line_h + pad;
    let right_room = if outside && !below {
        box_w as u32 + 2 * pad as u32
    } else {
        0
    };
    let bottom_room = if below { box_h as u32 + pad as u32 } else { 0 };
    let title_h = if fig.title.is_empty() {
        (fs * 0.6) as u32
    } else {
        (fs * 2.4) as u32
    };
    let mut out = String::new();
    let clear;
    {
        let root = SVGBackend::with_string(&mut out, (w, h)).into_drawing_area();
        root.fill(&WHITE).map_err(fail)?;
        if !fig.title.is_empty() {
            let style = font(fs * 1.25)
                .color(&BLACK)
                .pos(Pos::new(HPos::Center, VPos::Center));
            root.draw(&Text::new(
                fig.title.clone(),
                (
                    (w.saturating_sub(right_room) / 2) as i32,
                    (title_h / 2) as i32 + 2,
                ),
                style,
            ))
            .map_err(fail)?;
        }
        let body = root.margin(title_h, bottom_room, 0, right_room);
        let areas = body.split_evenly((fig.panels.len(), 1));
        let mut drawn = Drawn {
            plots: Vec::new(),
            points: Vec::new(),
        };
        for (area, panel) in areas.iter().zip(&fig.panels) {
            let (plot, pts) = draw_panel(&root, area, panel, fs)?;
            drawn.plots.push(plot);
            drawn.points.push(pts);
        }
        // The legend.
        clear = if show_legend {
            let (x, y, covered) = if below {
                ((w as i32 - box_w) / 2, h as i32 - box_h - pad / 2, 0)
            } else if outside {
                let (_, y0, x1, _) = drawn.plots[0];
                (x1 + 2 * pad, y0, 0)
            } else {
                place_legend(&drawn, legend, box_w, box_h)
            };
            draw_legend(
                &root,
                &items,
                (x, y),
                (box_w, box_h),
                fs,
                (cols, cell_w, line_h),
                sample,
                pad,
            )?;
            covered == 0
        } else {
            true
        };
        root.present().map_err(fail)?;
    }
    Ok((out, clear))
}

/// The corner of a panel's plot area for the legend: the asked one, or (Auto) the one whose box
/// covers the fewest data points (upper right, upper left, lower right, lower left on ties).
/// Returns the box's top-left pixel and how many points it covers.
fn place_legend(d: &Drawn, legend: LegendPosition, bw: i32, bh: i32) -> (i32, i32, usize) {
    let inset = 8;
    let corner = |panel: usize, c: LegendPosition| {
        let (x0, y0, x1, y1) = d.plots[panel];
        match c {
            LegendPosition::UpperLeft => (x0 + inset, y0 + inset),
            LegendPosition::LowerLeft => (x0 + inset, y1 - inset - bh),
            LegendPosition::LowerRight => (x1 - inset - bw, y1 - inset - bh),
            _ => (x1 - inset - bw, y0 + inset),
        }
    };
    let count = |panel: usize, (x, y): (i32, i32)| {
        // a few pixels of clearance round the box
        let m = 4;
        d.points[panel]
            .iter()
            .filter(|p| p.0 >= x - m && p.0 <= x + bw + m && p.1 >= y - m && p.1 <= y + bh + m)
            .count()
    };
    let corners = [
        LegendPosition::UpperRight,
        LegendPosition::UpperLeft,
        LegendPosition::LowerRight,
        LegendPosition::LowerLeft,
    ];
    if legend == LegendPosition::Auto {
        let mut best = (0, 0, usize::MAX);
        for panel in 0..d.plots.len() {
            let (x0, y0, x1, y1) = d.plots[panel];
            if x1 - x0 < bw + 2 * inset || y1 - y0 < bh + 2 * inset {
                continue;
            }
            for c in corners {
                let at = corner(panel, c);
                let n = count(panel, at);
                if n < best.2 {
                    best = (at.0, at.1, n);
                }
            }
        }
        best
    } else {
        let at = corner(0, legend);
        (at.0, at.1, count(0, at))
    }
}

#[allow(clippy::too_many_arguments)]
fn draw_legend(
    root: &DrawingArea<SVGBackend<'_>, plotters::coord::Shift>,
    items: &[Entry<'_>],
    (x, y): (i32, i32),
    (bw, bh): (i32, i32),
    fs: f64,
    (cols, cell_w, line_h): (i32, i32, i32),
    sample: i32,
    pad: i32,
) -> Result<()> {
    root.draw(&Rectangle::new(
        [(x, y), (x + bw, y + bh)],
        WHITE.mix(0.92).filled(),
    ))
    .map_err(fail)?;
    root.draw(&Rectangle::new(
        [(x, y), (x + bw, y + bh)],
        LEGEND_BORDER.stroke_width(1),
    ))
    .map_err(fail)?;
    for (i, e) in items.iter().enumerate() {
        let (col, row) = (i as i32 % cols, i as i32 / cols);
        let cy = y + pad / 2 + line_h / 2 + row * line_h + 1;
        let (sx0, sx1) = (x + col * cell_w + pad, x + col * cell_w + pad + sample);
        match e.kind {
            Kind::Line { width, dash } => {
                let style = e.color.stroke_width(width.max(2));
                match dash {
                    None => root
                        .draw(&PathElement::new(vec![(sx0, cy), (sx1, cy)], style))
                        .map_err(fail)?,
                    Some(_) => {
                        let n = 3;
                        let seg = (sx1 - sx0) / (2 * n - 1);
                        for k in 0..n {
                            let a = sx0 + 2 * k * seg;
                            root.draw(&PathElement::new(vec![(a, cy), (a + seg, cy)], style))
                                .map_err(fail)?;
                        }
                    }
                }
            }
            Kind::Markers { mark, size } => {
                draw_mark(root, ((sx0 + sx1) / 2, cy), mark, size, e.color)?;
            }
        }
        let style = font(fs)
            .color(&BLACK)
            .pos(Pos::new(HPos::Left, VPos::Center));
        root.draw(&Text::new(e.label.to_string(), (sx1 + pad, cy), style))
            .map_err(fail)?;
    }
    Ok(())
}

fn draw_mark(
    root: &DrawingArea<SVGBackend<'_>, plotters::coord::Shift>,
    (x, y): (i32, i32),
    mark: Mark,
    size: u32,
    c: RGBColor,
) -> Result<()> {
    let s = size as i32;
    match mark {
        Mark::Cross => {
            root.draw(&PathElement::new(
                vec![(x - s, y - s), (x + s, y + s)],
                c.stroke_width(2),
            ))
            .map_err(fail)?;
            root.draw(&PathElement::new(
                vec![(x - s, y + s), (x + s, y - s)],
                c.stroke_width(2),
            ))
            .map_err(fail)?;
        }
        Mark::Plus => {
            root.draw(&PathElement::new(
                vec![(x - s, y), (x + s, y)],
                c.stroke_width(2),
            ))
            .map_err(fail)?;
            root.draw(&PathElement::new(
                vec![(x, y - s), (x, y + s)],
                c.stroke_width(2),
            ))
            .map_err(fail)?;
        }
        Mark::Ring => root
            .draw(&Circle::new((x, y), s, c.stroke_width(2)))
            .map_err(fail)?,
        Mark::Dot => root
            .draw(&Circle::new((x, y), (s * 2) / 3, c.filled()))
            .map_err(fail)?,
        Mark::Triangle => root
            .draw(&Polygon::new(
                vec![(x, y - s), (x - s, y + s * 2 / 3), (x + s, y + s * 2 / 3)],
                c.filled(),
            ))
            .map_err(fail)?,
        Mark::Diamond => root
            .draw(&Polygon::new(
                vec![(x, y - s), (x + s, y), (x, y + s), (x - s, y)],
                c.filled(),
            ))
            .map_err(fail)?,
    }
    Ok(())
}

/// Draws one panel; returns its plot rectangle and the pixels of its data points.
#[allow(clippy::type_complexity)]
fn draw_panel(
    root: &DrawingArea<SVGBackend<'_>, plotters::coord::Shift>,
    area: &DrawingArea<SVGBackend<'_>, plotters::coord::Shift>,
    p: &Panel,
    fs: f64,
) -> Result<((i32, i32, i32, i32), Vec<(i32, i32)>)> {
    let (aw, ah) = area.dim_in_pixel();
    let (mt, mb, ml, mr) = (
        (fs * 0.6) as u32,
        (fs * 0.4) as u32,
        (fs * 0.6) as u32,
        (fs * 2.2) as u32,
    );
    let x_area = (fs * 3.4) as u32;
    let y_area = (fs * 5.4) as u32;
    let pw = f64::from(aw.saturating_sub(ml + mr + y_area).max(10));
    let ph = f64::from(ah.saturating_sub(mt + mb + x_area).max(10));
    let (mut x, mut y) = (p.x, p.y);
    if p.equal {
        let (sx, sy) = ((x.1 - x.0) / pw, (y.1 - y.0) / ph);
        if sx > sy {
            let c = 0.5 * (y.0 + y.1);
            y = (c - 0.5 * sx * ph, c + 0.5 * sx * ph);
        } else {
            let c = 0.5 * (x.0 + x.1);
            x = (c - 0.5 * sy * pw, c + 0.5 * sy * pw);
        }
        // the equal-aspect widening can carry a huge range beyond what plotters subdivides
        if !(valid_range(x) && valid_range(y)) {
            return Err(Error::InvalidParameter {
                name: "axis range",
                value: x.0.min(y.0),
                reason: "an equal-aspect axis range must be finite within ±1e300: the data are too large to plot; rescale them or give x_range/y_range",
            });
        }
    }
    let mut chart: Chart = ChartBuilder::on(area)
        .margin_top(mt)
        .margin_bottom(mb)
        .margin_left(ml)
        .margin_right(mr)
        .x_label_area_size(x_area)
        .y_label_area_size(y_area)
        .build_cartesian_2d(x.0..x.1, y.0..y.1)
        .map_err(fail)?;
    // (saturating: a float-to-usize cast saturates, and + 1 must not overflow)
    let decades = ((x.1.floor() - x.0.ceil()).max(0.0) as usize).saturating_add(1);
    let x_labels = if p.x_log && decades >= 2 {
        decades.min(12)
    } else {
        ((pw / (fs * 6.0)) as usize).clamp(3, 10)
    };
    let y_labels = ((ph / (fs * 2.8)) as usize).clamp(3, 10);
    let log = p.x_log;
    let xfmt = move |v: &f64| {
        if log {
            pow10_label(*v)
        } else {
            tick(*v)
        }
    };
    let yfmt = |v: &f64| tick(*v);
    chart
        .configure_mesh()
        .bold_line_style(GRID.stroke_width(1))
        .light_line_style(TRANSPARENT)
        .axis_style(AXIS.stroke_width(1))
        .x_labels(x_labels)
        .y_labels(y_labels)
        .x_label_formatter(&xfmt)
        .y_label_formatter(&yfmt)
        .label_style(font(fs * 0.9).color(&BLACK))
        .axis_desc_style(font(fs).color(&BLACK))
        .x_desc(p.x_label.as_str())
        .y_desc(p.y_label.as_str())
        .draw()
        .map_err(fail)?;
    if p.axes {
        if x.0 < 0.0 && x.1 > 0.0 {
            chart
                .draw_series(LineSeries::new(
                    vec![(0.0, y.0), (0.0, y.1)],
                    AXIS.stroke_width(1),
                ))
                .map_err(fail)?;
        }
        if y.0 < 0.0 && y.1 > 0.0 {
            chart
                .draw_series(LineSeries::new(
                    vec![(x.0, 0.0), (x.1, 0.0)],
                    AXIS.stroke_width(1),
                ))
                .map_err(fail)?;
        }
    }
    let (xr, yr) = chart.plotting_area().get_pixel_range();
    let plot = (xr.start, yr.start, xr.end, yr.end);
    let mut data_px = Vec::new();
    // Reference lines first, data over them.
    let mut order: Vec<&Series> = p.series.iter().filter(|s| !s.data).collect();
    order.extend(p.series.iter().filter(|s| s.data));
    for s in order {
        match s.kind {
            Kind::Line { width, dash } => {
                let runs = visible_runs(&s.points, x, y);
                for run in &runs {
                    if s.data {
                        data_px.extend(run.iter().map(|q| chart.backend_coord(q)));
                    }
                    match dash {
                        None => {
                            chart
                                .draw_series(LineSeries::new(
                                    run.iter().copied(),
                                    s.color.stroke_width(width),
                                ))
                                .map_err(fail)?;
                        }
                        Some((on, off)) => {
                            chart
                                .draw_series(DashedLineSeries::new(
                                    run.iter().copied(),
                                    on,
                                    off,
                                    s.color.stroke_width(width),
                                ))
                                .map_err(fail)?;
                        }
                    }
                }
                if s.arrows {
                    for run in &runs {
                        let px: Vec<(i32, i32)> =
                            run.iter().map(|q| chart.backend_coord(q)).collect();
                        draw_arrows(root, &px, s.color, fs)?;
                    }
                }
            }
            Kind::Markers { mark, size } => {
                for q in &s.points {
                    let inside = q.0 >= x.0 && q.0 <= x.1 && q.1 >= y.0 && q.1 <= y.1;
                    if inside {
                        let px = chart.backend_coord(q);
                        if s.data {
                            data_px.push(px);
                        }
                        draw_mark(root, px, mark, size, s.color)?;
                    }
                }
            }
        }
    }
    // Labels: the first of a ring of positions round the preferred one that covers no data
    // point and no other label and stays in the plot area (the least covering one otherwise).
    let th = (fs * 0.95 * 1.25).round() as i32;
    let mut placed: Vec<(i32, i32, i32, i32)> = Vec::new();
    for l in &p.labels {
        let inside = l.at.0 >= x.0 && l.at.0 <= x.1 && l.at.1 >= y.0 && l.at.1 <= y.1;
        if !inside {
            continue;
        }
        let (px, py) = chart.backend_coord(&l.at);
        let tw = text_width(&l.text, fs * 0.95).round() as i32;
        let bbox = |(ox, oy): (i32, i32), h: HPos| {
            let (ax, ay) = (px + ox, py + oy);
            let x0 = match h {
                HPos::Left => ax,
                HPos::Right => ax - tw,
                HPos::Center => ax - tw / 2,
            };
            let y0 = match l.v {
                VPos::Top => ay,
                VPos::Bottom => ay - th,
                VPos::Center => ay - th / 2,
            };
            (x0, y0, x0 + tw, y0 + th)
        };
        let flip = |h: HPos| match h {
            HPos::Left => HPos::Right,
            HPos::Right => HPos::Left,
            HPos::Center => HPos::Center,
        };
        let mut candidates = vec![(l.offset, l.h), ((-l.offset.0, l.offset.1), flip(l.h))];
        for dy in [20, -20, 40, -40, 60, -60, 90, -90, 120, -120, 160, -160] {
            candidates.push(((l.offset.0, l.offset.1 + dy), l.h));
            candidates.push(((-l.offset.0, l.offset.1 + dy), flip(l.h)));
        }
        let cost = |b: (i32, i32, i32, i32)| {
            let m = 3;
            let covered = data_px
                .iter()
                .filter(|q| q.0 >= b.0 - m && q.0 <= b.2 + m && q.1 >= b.1 - m && q.1 <= b.3 + m)
                .count();
            let overlaps = placed
                .iter()
                .filter(|o| b.0 < o.2 && o.0 < b.2 && b.1 < o.3 && o.1 < b.3)
                .count();
            let out = b.0 < plot.0 || b.2 > plot.2 || b.1 < plot.1 || b.3 > plot.3;
            covered + 1000 * overlaps + if out { 10_000 } else { 0 }
        };
        let (off, h) = candidates
            .iter()
            .copied()
            .min_by_key(|&(o, h)| cost(bbox(o, h)))
            .unwrap_or((l.offset, l.h));
        placed.push(bbox(off, h));
        let style = font(fs * 0.95).color(&l.color).pos(Pos::new(h, l.v));
        root.draw(&Text::new(l.text.clone(), (px + off.0, py + off.1), style))
            .map_err(fail)?;
    }
    Ok((plot, data_px))
}

/// A tick label: up to 4 significant digits, no trailing zeros, no "-0".
fn tick(v: f64) -> String {
    if v == 0.0 || v.abs() < 1e-12 {
        return "0".to_string();
    }
    let a = v.abs();
    if !(1e-3..1e5).contains(&a) {
        return format!("{v:.1e}");
    }
    let decimals = (3 - a.log10().floor() as i32).clamp(0, 6) as usize;
    let s = format!("{v:.decimals$}");
    let s = if s.contains('.') {
        s.trim_end_matches('0').trim_end_matches('.').to_string()
    } else {
        s
    };
    if s == "-0" {
        "0".to_string()
    } else {
        s
    }
}

/// Arrowheads along a pixel polyline at 1/4, 1/2 and 3/4 of its length (at least 60 px apart).
fn draw_arrows(
    root: &DrawingArea<SVGBackend<'_>, plotters::coord::Shift>,
    px: &[(i32, i32)],
    c: RGBColor,
    fs: f64,
) -> Result<()> {
    let seg: Vec<f64> = px
        .windows(2)
        .map(|w| f64::from(w[1].0 - w[0].0).hypot(f64::from(w[1].1 - w[0].1)))
        .collect();
    let total: f64 = seg.iter().sum();
    if total < 60.0 {
        return Ok(());
    }
    let n = ((total / 150.0) as usize).clamp(1, 3);
    let size = fs * 0.7;
    for k in 1..=n {
        let target = total * k as f64 / (n + 1) as f64;
        let mut acc = 0.0;
        for (i, &l) in seg.iter().enumerate() {
            if acc + l >= target && l > 0.0 {
                let t = (target - acc) / l;
                let (a, b) = (px[i], px[i + 1]);
                let (dx, dy) = (f64::from(b.0 - a.0) / l, f64::from(b.1 - a.1) / l);
                let tip = (
                    f64::from(a.0) + t * f64::from(b.0 - a.0) + dx * size * 0.5,
                    f64::from(a.1) + t * f64::from(b.1 - a.1) + dy * size * 0.5,
                );
                let back = (tip.0 - dx * size, tip.1 - dy * size);
                let (nx, ny) = (-dy * size * 0.45, dx * size * 0.45);
                let pts = vec![
                    (tip.0.round() as i32, tip.1.round() as i32),
                    ((back.0 + nx).round() as i32, (back.1 + ny).round() as i32),
                    ((back.0 - nx).round() as i32, (back.1 - ny).round() as i32),
                ];
                root.draw(&Polygon::new(pts, c.filled())).map_err(fail)?;
                break;
            }
            acc += l;
        }
    }
    Ok(())
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn clipping_keeps_inside_runs() {
        let pts = [(0.0, 0.0), (1.0, 1.0), (3.0, 3.0), (1.0, 1.0), (0.5, 0.5)];
        let runs = visible_runs(&pts, (-1.0, 2.0), (-1.0, 2.0));
        assert_eq!(runs.len(), 2);
        assert_eq!(runs[0], vec![(0.0, 0.0), (1.0, 1.0), (2.0, 2.0)]);
        assert_eq!(runs[1], vec![(2.0, 2.0), (1.0, 1.0), (0.5, 0.5)]);
        let nan = [(0.0, 0.0), (f64::NAN, 1.0), (0.5, 0.5), (1.0, 1.0)];
        assert_eq!(visible_runs(&nan, (-1.0, 2.0), (-1.0, 2.0)).len(), 1);
    }

    #[test]
    fn ticks_and_ranges() {
        assert_eq!(tick(1000.0), "1000");
        assert_eq!(tick(-0.5), "-0.5");
        assert_eq!(tick(2.25), "2.25");
        assert_eq!(pow10_label(3.0), "1000");
        assert_eq!(pow10_label(-2.0), "0.01");
        assert_eq!(range([2.0, 2.0].into_iter(), 0.05), (1.0, 3.0));
        assert_eq!(range([f64::NAN].into_iter(), 0.05), (-1.0, 1.0));
        assert!(!valid_range((1.0, 1.0)) && !valid_range((0.0, f64::INFINITY)));
        // a finite range whose span overflows, or ends beyond 1e300, would make plotters loop
        assert!(!valid_range((-1.7e308, 1.7e308)) && !valid_range((0.0, 1e301)));
        assert!(valid_range(range([0.0, 1e300].into_iter(), 0.06)));
        assert!(!valid_range(range([-1.7e308, 1.7e308].into_iter(), 0.06)));
    }
}
