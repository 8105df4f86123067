//! Figures as SVG documents, drawn with `plotters` (SVG backend): panels on a grid, each a
//! cartesian chart with a mesh, axis labels, a caption, a legend, line, dashed and point
//! series, filled rectangles (soil patches) and free text notes.
//!
//! Data is clipped to the axis ranges before it reaches plotters, values that are not
//! finite (or beyond ±[`LIMIT`]) lift the pen, and consecutive points that fall on the same
//! pixel are drawn once, so a long run stays a small file. [`render`] never panics.
use std::path::Path;

use plotters::coord::types::RangedCoordf64;
use plotters::element::DashedPathElement;
use plotters::prelude::*;
use plotters::style::text_anchor::{HPos, Pos, VPos};

// Colours for `Series::color`.
pub const BLUE: &str = "#1f5fbf";
pub const RED: &str = "#c0392b";
pub const BLACK: &str = "#222222";
pub const GREEN: &str = "#2e8b57";
pub const ORANGE: &str = "#e67e22";
pub const PURPLE: &str = "#7d3c98";
pub const GREY: &str = "#888888";

/// Data values whose magnitude is above this are treated like NaN (missing): the tick
/// computation of plotters loops forever on an infinite span.
pub const LIMIT: f64 = 1e100;

/// Height of the figure title band [px].
const TITLE_BAND: u32 = 34;
/// Blank border around each panel [px].
const MARGIN: u32 = 8;
/// Height of the x tick labels and description below the plot area [px].
const X_LABEL_AREA: u32 = 42;
/// Width of the y tick labels and description left of the plot area [px].
const Y_LABEL_AREA: u32 = 72;
/// Largest panel side [px]; larger requests are reduced to it (plotters' dashes are
/// computed in f32 pixels and stop advancing far from the origin).
const MAX_SIDE: f64 = 20_000.0;
/// Most columns of the grid.
const MAX_COLS: usize = 100;
/// Dash and gap of a dashed series [px].
const DASH: (u32, u32) = (6, 3);
/// Relative padding added on each side of the data range.
const PAD: f64 = 0.04;

type Chart<'a, 'b> = ChartContext<'a, SVGBackend<'b>, Cartesian2d<RangedCoordf64, RangedCoordf64>>;
type Cell<'a> = DrawingArea<SVGBackend<'a>, plotters::coord::Shift>;
type Failure = Box<dyn std::error::Error>;
/// A point in data units.
type Point = (f64, f64);

/// How a series is drawn.
#[derive(Clone, Copy, Debug, PartialEq)]
pub enum Style {
    Line,
    Dashed,
    Points,
}

/// One data series of a panel.
#[derive(Clone, Debug)]
pub struct Series {
    /// Legend text; an empty label keeps the series out of the legend.
    pub label: String,
    /// `#rrggbb`; anything else is drawn black.
    pub color: &'static str,
    pub style: Style,
    pub x: Vec<f64>,
    pub y: Vec<f64>,
    /// Point radius or line width [px], rounded to whole pixels (at least 1) by plotters.
    pub size: f64,
}

impl Series {
    /// A solid line, 1.4 px wide.
    pub fn line(label: &str, color: &'static str, x: Vec<f64>, y: Vec<f64>) -> Series {
        Series {
            label: label.into(),
            color,
            style: Style::Line,
            x,
            y,
            size: 1.4,
        }
    }
    /// A dashed line, 1.4 px wide.
    pub fn dashed(label: &str, color: &'static str, x: Vec<f64>, y: Vec<f64>) -> Series {
        Series {
            style: Style::Dashed,
            ..Series::line(label, color, x, y)
        }
    }
    /// Filled circles of radius 1.6 px.
    pub fn points(label: &str, color: &'static str, x: Vec<f64>, y: Vec<f64>) -> Series {
        Series {
            style: Style::Points,
            size: 1.6,
            ..Series::line(label, color, x, y)
        }
    }
    /// The line width or point radius [px].
    pub fn width(mut self, w: f64) -> Series {
        self.size = w;
        self
    }
}

/// One chart of a figure.
#[derive(Clone, Debug, Default)]
pub struct Panel {
    pub title: String,
    pub xlabel: String,
    pub ylabel: String,
    pub series: Vec<Series>,
    /// Filled rectangles [x0, x1, y0, y1] in data units.
    pub rects: Vec<[f64; 4]>,
    /// Axis ranges; `None` takes the data range (series and rectangles) with a small padding.
    pub xrange: Option<(f64, f64)>,
    pub yrange: Option<(f64, f64)>,
    /// Same scale on both axes (paths): one axis is widened so that a unit is as long on both.
    pub equal: bool,
    /// Free text lines drawn in the top-left corner of the plot area.
    pub notes: Vec<String>,
}

impl Panel {
    pub fn new(title: &str, xlabel: &str, ylabel: &str) -> Panel {
        Panel {
            title: title.into(),
            xlabel: xlabel.into(),
            ylabel: ylabel.into(),
            ..Default::default()
        }
    }
    /// The panel with one more series.
    pub fn with(mut self, s: Series) -> Panel {
        self.series.push(s);
        self
    }
    /// The panel with one more note line.
    pub fn note(mut self, text: &str) -> Panel {
        self.notes.push(text.into());
        self
    }
}

/// Render panels on a `cols`-wide grid (at least 1, at most 100 columns), each `w` x `h`
/// pixels, below a figure title. A side that is not a positive finite number gives an empty
/// figure of that side; a panel too small for its axes is left blank.
pub fn render(title: &str, panels: &[Panel], cols: usize, w: f64, h: f64) -> String {
    let cols = cols.clamp(1, MAX_COLS);
    let rows = panels.len().div_ceil(cols);
    let (cw, ch) = (pixels(w), pixels(h));
    // cols <= 100 and cw <= 20 000, so the width fits; the height saturates.
    let width = cw * cols as u32;
    let rows_u32 = u32::try_from(rows).unwrap_or(u32::MAX);
    let height = TITLE_BAND.saturating_add(ch.saturating_mul(rows_u32));
    let mut out = String::new();
    {
        let root = SVGBackend::with_string(&mut out, (width, height)).into_drawing_area();
        // Errors from a String backend can only come from plotters' own checks; the panel
        // that raised one is left as far as it got.
        let _ = root.fill(&WHITE);
        let _ = root.draw(&Text::new(
            title.to_string(),
            ((width / 2) as i32, 8),
            ("sans-serif", 22, FontStyle::Bold)
                .into_font()
                .color(&rgb(BLACK))
                .pos(Pos::new(HPos::Center, VPos::Top)),
        ));
        if rows > 0 && cw > 0 && ch > 0 {
            let (_, body) = root.split_vertically(TITLE_BAND);
            for (cell, p) in body.split_evenly((rows, cols)).iter().zip(panels) {
                let _ = panel(cell, p);
            }
        }
        let _ = root.present();
    }
    out
}

/// Write an SVG file, creating its folder.
pub fn save(path: &Path, svg: &str) -> Result<(), String> {
    if let Some(d) = path.parent() {
        std::fs::create_dir_all(d).map_err(|e| format!("cannot create {}: {e}", d.display()))?;
    }
    std::fs::write(path, svg).map_err(|e| format!("cannot write {}: {e}", path.display()))
}

/// A requested side in whole pixels: 0 for anything not positive and finite.
fn pixels(v: f64) -> u32 {
    if v.is_finite() && v >= 0.5 {
        v.min(MAX_SIDE).round() as u32
    } else {
        0
    }
}

/// `#rrggbb` as a colour; black for anything else.
fn rgb(hex: &str) -> RGBColor {
    let byte = |i: usize| {
        hex.get(i..i + 2)
            .and_then(|s| u8::from_str_radix(s, 16).ok())
    };
    match (hex.len(), hex.starts_with('#'), byte(1), byte(3), byte(5)) {
        (7, true, Some(r), Some(g), Some(b)) => RGBColor(r, g, b),
        _ => RGBColor(0, 0, 0),
    }
}

fn usable(v: f64) -> bool {
    v.is_finite() && v.abs() <= LIMIT
}

/// The smallest interval holding `values`, if any value is usable.
fn extent(values: impl Iterator<Item = f64>) -> Option<(f64, f64)> {
    values
        .filter(|v| usable(*v))
        .fold(None, |acc, v| match acc {
            None => Some((v, v)),
            Some((lo, hi)) => Some((lo.min(v), hi.max(v))),
        })
}

/// A data interval widened by `PAD` on each side; a (nearly) constant one gets ±10 % of
/// its value (±1 around zero), an empty one is [0, 1].
fn padded(range: Option<(f64, f64)>) -> (f64, f64) {
    let Some((lo, hi)) = range else {
        return (0.0, 1.0);
    };
    let scale = lo.abs().max(hi.abs());
    if hi - lo <= 1e-9 * scale || hi - lo < 1e-90 {
        let c = 0.5 * (lo + hi);
        let m = if c.abs() > 1e-90 { 0.1 * c.abs() } else { 1.0 };
        return (c - m, c + m);
    }
    let s = hi - lo;
    (lo - PAD * s, hi + PAD * s)
}

/// A range given by the caller, ordered; `None` if it is not a usable interval.
fn given(range: Option<(f64, f64)>) -> Option<(f64, f64)> {
    let (a, b) = range?;
    let (lo, hi) = (a.min(b), a.max(b));
    (usable(lo) && usable(hi) && hi - lo > 1e-9 * lo.abs().max(hi.abs()) && hi - lo >= 1e-90)
        .then_some((lo, hi))
}

/// The axis ranges of a panel before `equal` is applied.
fn ranges(p: &Panel) -> ((f64, f64), (f64, f64)) {
    let pairs = || {
        p.series
            .iter()
            .flat_map(|s| s.x.iter().zip(&s.y))
            .filter(|(x, y)| usable(**x) && usable(**y))
    };
    let rects = || p.rects.iter().filter(|r| r.iter().all(|v| usable(*v)));
    let xs = pairs()
        .map(|(x, _)| *x)
        .chain(rects().flat_map(|r| [r[0], r[1]]));
    let ys = pairs()
        .map(|(_, y)| *y)
        .chain(rects().flat_map(|r| [r[2], r[3]]));
    let x = given(p.xrange).unwrap_or_else(|| padded(extent(xs)));
    let y = given(p.yrange).unwrap_or_else(|| padded(extent(ys)));
    (x, y)
}

/// Widen one of the ranges so that a unit spans as many pixels on x (`pw` px wide) as on y
/// (`ph` px high), keeping its centre.
fn equalize(x: (f64, f64), y: (f64, f64), pw: u32, ph: u32) -> ((f64, f64), (f64, f64)) {
    if pw == 0 || ph == 0 {
        return (x, y);
    }
    let (pw, ph) = (f64::from(pw), f64::from(ph));
    let per_px_x = (x.1 - x.0) / pw;
    let per_px_y = (y.1 - y.0) / ph;
    let widen = |r: (f64, f64), half: f64| {
        let c = 0.5 * (r.0 + r.1);
        (c - half, c + half)
    };
    if per_px_x > per_px_y {
        (x, widen(y, 0.5 * per_px_x * ph))
    } else {
        (widen(x, 0.5 * per_px_y * pw), y)
    }
}

/// The chart layout shared by the measuring pass and the drawing pass.
fn builder<'a, 'b>(cell: &'a Cell<'b>, p: &Panel) -> ChartBuilder<'a, 'b, SVGBackend<'b>> {
    let mut b = ChartBuilder::on(cell);
    b.margin(MARGIN)
        .x_label_area_size(X_LABEL_AREA)
        .y_label_area_size(Y_LABEL_AREA);
    if !p.title.is_empty() {
        b.caption(&p.title, ("sans-serif", 17).into_font().color(&rgb(BLACK)));
    }
    b
}

/// The plot area of a panel in a cell of `dims` pixels, laid out on a scratch backend.
fn plot_area_size(dims: (u32, u32), p: &Panel) -> Result<(u32, u32), Failure> {
    let mut scratch = String::new();
    let cell = SVGBackend::with_string(&mut scratch, dims).into_drawing_area();
    let chart = builder(&cell, p).build_cartesian_2d(0.0..1.0, 0.0..1.0)?;
    let size = chart.plotting_area().dim_in_pixel();
    Ok(size)
}

fn panel(cell: &Cell, p: &Panel) -> Result<(), Failure> {
    let (w, h) = cell.dim_in_pixel();
    // Below this the margins and label areas leave no room for a plot.
    if w < 2 * MARGIN + Y_LABEL_AREA + 10 || h < 2 * MARGIN + X_LABEL_AREA + 10 {
        return Ok(());
    }
    let (mut xr, mut yr) = ranges(p);
    if p.equal {
        let (pw, ph) = plot_area_size((w, h), p)?;
        (xr, yr) = equalize(xr, yr, pw, ph);
    }
    let mut chart = builder(cell, p).build_cartesian_2d(xr.0..xr.1, yr.0..yr.1)?;
    let x_tick = |v: &f64| tick(*v, xr.1 - xr.0);
    let y_tick = |v: &f64| tick(*v, yr.1 - yr.0);
    chart
        .configure_mesh()
        .x_label_formatter(&x_tick)
        .y_label_formatter(&y_tick)
        .x_desc(p.xlabel.as_str())
        .y_desc(p.ylabel.as_str())
        .label_style(("sans-serif", 13))
        .axis_desc_style(("sans-serif", 15))
        .bold_line_style(RGBColor(220, 220, 220))
        .light_line_style(TRANSPARENT)
        .draw()?;
    let fill = rgb(GREEN).mix(0.18).filled();
    for r in p.rects.iter().filter(|r| r.iter().all(|v| usable(*v))) {
        let (x0, x1) = (r[0].min(r[1]).max(xr.0), r[0].max(r[1]).min(xr.1));
        let (y0, y1) = (r[2].min(r[3]).max(yr.0), r[2].max(r[3]).min(yr.1));
        if x0 < x1 && y0 < y1 {
            chart.draw_series(std::iter::once(Rectangle::new([(x0, y0), (x1, y1)], fill)))?;
        }
    }
    for s in &p.series {
        series(&mut chart, s, xr, yr)?;
    }
    if p.series.iter().any(|s| !s.label.is_empty()) {
        chart
            .configure_series_labels()
            .position(legend_corner(p, xr, yr))
            .label_font(("sans-serif", 13))
            .background_style(WHITE.mix(0.75))
            .border_style(RGBColor(150, 150, 150))
            .draw()?;
    }
    let area = chart.plotting_area().strip_coord_spec();
    for (i, n) in p.notes.iter().enumerate() {
        area.draw(&Text::new(
            n.clone(),
            (6, 6 + 15 * i as i32),
            ("sans-serif", 13).into_font().color(&rgb(BLACK)),
        ))?;
    }
    Ok(())
}

fn series(chart: &mut Chart, s: &Series, xr: (f64, f64), yr: (f64, f64)) -> Result<(), Failure> {
    let color = rgb(s.color);
    let px = s.size.round().clamp(1.0, 100.0) as u32;
    let stroke = color.stroke_width(px);
    let pairs = s.x.iter().copied().zip(s.y.iter().copied());
    match s.style {
        Style::Line | Style::Dashed => {
            for run in clip(pairs, xr, yr) {
                let run = thin(chart, run);
                if s.style == Style::Line {
                    chart.draw_series(LineSeries::new(run, stroke))?;
                } else {
                    chart.draw_series(DashedLineSeries::new(run, DASH.0, DASH.1, stroke))?;
                }
            }
        }
        Style::Points => {
            let inside = pairs.filter(|&(x, y)| within(x, xr) && within(y, yr));
            let mut seen = std::collections::HashSet::new();
            let dots: Vec<_> = inside
                .filter(|p| seen.insert(chart.backend_coord(p)))
                .collect();
            chart.draw_series(dots.into_iter().map(|p| Circle::new(p, px, color.filled())))?;
        }
    }
    if !s.label.is_empty() {
        // The legend entry hangs on an empty series of its own, so that it is there once
        // however many pieces the data was cut into (and also when none is visible).
        let anchor = chart.draw_series(std::iter::empty::<Circle<(f64, f64), u32>>())?;
        let anchor = anchor.label(s.label.as_str());
        let entry = color.stroke_width(2);
        match s.style {
            Style::Line => {
                anchor.legend(move |(x, y)| PathElement::new([(x, y), (x + 20, y)], entry));
            }
            Style::Dashed => {
                anchor.legend(move |(x, y)| {
                    DashedPathElement::new([(x, y), (x + 20, y)], 5, 3, entry)
                });
            }
            Style::Points => {
                anchor.legend(move |(x, y)| Circle::new((x + 10, y), 3, color.filled()));
            }
        }
    }
    Ok(())
}

/// The corner of the plot area with the fewest data points for the legend: upper right,
/// upper left (only without notes, which take that corner), lower right, lower left, the
/// first one on a tie. A corner is the outer 40 % of the width and 30 % of the height.
fn legend_corner(p: &Panel, xr: (f64, f64), yr: (f64, f64)) -> SeriesLabelPosition {
    use SeriesLabelPosition::{LowerLeft, LowerRight, UpperLeft, UpperRight};
    let (cx, cy) = (0.4 * (xr.1 - xr.0), 0.3 * (yr.1 - yr.0));
    // (corner, on the right, at the top)
    let corners = [
        (UpperRight, true, true),
        (UpperLeft, false, true),
        (LowerRight, true, false),
        (LowerLeft, false, false),
    ];
    let inside = |x: f64, y: f64, right: bool, high: bool| {
        let in_x = if right {
            x >= xr.1 - cx
        } else {
            x <= xr.0 + cx
        };
        let in_y = if high { y >= yr.1 - cy } else { y <= yr.0 + cy };
        in_x && in_y
    };
    let count = |right: bool, high: bool| {
        p.series
            .iter()
            .flat_map(|s| s.x.iter().zip(&s.y))
            .filter(|(x, y)| within(**x, xr) && within(**y, yr) && inside(**x, **y, right, high))
            .count()
    };
    corners
        .into_iter()
        .filter(|(corner, _, _)| p.notes.is_empty() || !matches!(corner, UpperLeft))
        .map(|(corner, right, high)| (count(right, high), corner))
        .min_by_key(|(n, _)| *n)
        .map_or(UpperRight, |(_, corner)| corner)
}

/// A tick label on an axis spanning `span`: enough decimals for ticks a twentieth of the
/// span apart, "0" for rounding noise around zero, exponent form for very large or small
/// magnitudes.
fn tick(v: f64, span: f64) -> String {
    if v.abs() <= 1e-9 * span {
        return "0".into();
    }
    let trim = |s: String| {
        if s.contains('.') {
            s.trim_end_matches('0').trim_end_matches('.').to_string()
        } else {
            s
        }
    };
    let span_digit = span.log10().floor();
    if v.abs() >= 1e6 || span < 1e-4 {
        // Significant digits down to a twentieth of the span.
        let digits = (v.abs().log10().floor() - span_digit + 2.0).clamp(0.0, 12.0) as usize;
        let s = format!("{v:.digits$e}");
        let (mantissa, exponent) = s.split_once('e').unwrap_or((&s, "0"));
        return format!("{}e{exponent}", trim(mantissa.to_string()));
    }
    let decimals = (2.0 - span_digit).clamp(0.0, 12.0) as usize;
    trim(format!("{v:.decimals$}"))
}

fn within(v: f64, r: (f64, f64)) -> bool {
    usable(v) && r.0 <= v && v <= r.1
}

/// The polyline through `points` cut to the box `xr` x `yr`: one run per visible piece,
/// a new run after every unusable value.
fn clip(
    points: impl Iterator<Item = (f64, f64)>,
    xr: (f64, f64),
    yr: (f64, f64),
) -> Vec<Vec<(f64, f64)>> {
    let mut runs = Vec::new();
    let mut run: Vec<(f64, f64)> = Vec::new();
    let mut prev: Option<(f64, f64)> = None;
    fn flush(run: &mut Vec<(f64, f64)>, runs: &mut Vec<Vec<(f64, f64)>>) {
        if run.len() > 1 {
            runs.push(std::mem::take(run));
        }
        run.clear();
    }
    for q in points {
        if !(usable(q.0) && usable(q.1)) {
            flush(&mut run, &mut runs);
            prev = None;
            continue;
        }
        match prev.map(|p| clip_segment(p, q, xr, yr)) {
            None => {
                if within(q.0, xr) && within(q.1, yr) {
                    run.push(q);
                }
            }
            Some(None) => flush(&mut run, &mut runs),
            Some(Some((a, b, a_moved, b_moved))) => {
                if a_moved || run.is_empty() {
                    flush(&mut run, &mut runs);
                    run.push(a);
                }
                run.push(b);
                if b_moved {
                    flush(&mut run, &mut runs);
                }
            }
        }
        prev = Some(q);
    }
    flush(&mut run, &mut runs);
    runs
}

/// The part of the segment p-q inside the box (Liang–Barsky): its ends, and whether each end
/// was moved onto the border.
fn clip_segment(
    p: Point,
    q: Point,
    xr: (f64, f64),
    yr: (f64, f64),
) -> Option<(Point, Point, bool, bool)> {
    let (dx, dy) = (q.0 - p.0, q.1 - p.1);
    let (mut t0, mut t1) = (0.0_f64, 1.0_f64);
    // Each side: the point is inside while t * a <= b.
    for (a, b) in [
        (-dx, p.0 - xr.0),
        (dx, xr.1 - p.0),
        (-dy, p.1 - yr.0),
        (dy, yr.1 - p.1),
    ] {
        if a == 0.0 {
            if b < 0.0 {
                return None;
            }
        } else {
            let t = b / a;
            if a < 0.0 {
                t0 = t0.max(t);
            } else {
                t1 = t1.min(t);
            }
        }
    }
    if t0 > t1 {
        return None;
    }
    let at = |t: f64| (p.0 + t * dx, p.1 + t * dy);
    let a = if t0 > 0.0 { at(t0) } else { p };
    let b = if t1 < 1.0 { at(t1) } else { q };
    Some((a, b, t0 > 0.0, t1 < 1.0))
}

/// Drop the points that land on the same pixel as the point kept before them.
fn thin(chart: &Chart, run: Vec<(f64, f64)>) -> Vec<(f64, f64)> {
    let mut last = None;
    run.into_iter()
        .filter(|p| {
            let px = Some(chart.backend_coord(p));
            let keep = px != last;
            last = px;
            keep
        })
        .collect()
}

#[cfg(test)]
mod tests {
    use super::*;

    /// Every `<polyline>` of `stroke` colour (as plotters writes it, `#RRGGBB`) as pixel points.
    fn polylines(svg: &str, stroke: &str) -> Vec<Vec<(i32, i32)>> {
        let want = format!("stroke=\"{}\"", stroke.to_uppercase());
        svg.lines()
            .filter(|l| l.starts_with("<polyline") && l.contains(&want))
            .map(|l| {
                let pts = l
                    .split("points=\"")
                    .nth(1)
                    .unwrap()
                    .split('"')
                    .next()
                    .unwrap();
                pts.split_whitespace()
                    .map(|xy| {
                        let (x, y) = xy.split_once(',').unwrap();
                        (x.parse().unwrap(), y.parse().unwrap())
                    })
                    .collect()
            })
            .collect()
    }

    /// The integer attribute `name` of an SVG element written on one line.
    fn int_attr(line: &str, name: &str) -> i32 {
        let key = format!(" {name}=\"");
        line.split(&key)
            .nth(1)
            .unwrap()
            .split('"')
            .next()
            .unwrap()
            .parse()
            .unwrap()
    }

    /// Every `<circle>` of `fill` colour as pixel centres.
    fn circles(svg: &str, fill: &str) -> Vec<(i32, i32)> {
        let want = format!("fill=\"{}\"", fill.to_uppercase());
        let attr = int_attr;
        svg.lines()
            .filter(|l| l.starts_with("<circle") && l.contains(&want))
            .map(|l| (attr(l, "cx"), attr(l, "cy")))
            .collect()
    }

    fn ramp(n: usize, a: f64, b: f64) -> Vec<f64> {
        (0..n)
            .map(|i| a + (b - a) * i as f64 / (n - 1) as f64)
            .collect()
    }

    #[test]
    fn every_text_is_in_the_figure_and_escaped() {
        let p = Panel::new("path & heading", "x_G [m]", "y < 2 [m]")
            .with(Series::line("R_A", BLUE, vec![0.0, 1.0], vec![0.0, 1.0]))
            .with(Series::dashed("R_B", RED, vec![0.0, 1.0], vec![1.0, 0.0]))
            .with(Series::points("samples", BLACK, vec![0.5], vec![0.5]))
            .note("rho = 0.3 rad");
        let q = Panel::new("second", "t [s]", "T [K]");
        let svg = render("Figure 11", &[p, q], 2, 500.0, 360.0);
        assert!(svg.starts_with("<svg") && svg.trim_end().ends_with("</svg>"));
        for text in [
            "Figure 11",
            "path &amp; heading",
            "x_G [m]",
            "y &lt; 2 [m]",
            "R_A",
            "R_B",
            "samples",
            "rho = 0.3 rad",
            "second",
            "t [s]",
            "T [K]",
        ] {
            assert!(
                svg.contains(&format!(">\n{text}\n</text>")),
                "{text} is missing"
            );
        }
        assert!(svg.contains("width=\"1000\" height=\"394\""));
    }

    #[test]
    fn unlabelled_series_stay_out_of_the_legend() {
        let p =
            Panel::new("t", "x", "y").with(Series::line("", BLUE, vec![0.0, 1.0], vec![0.0, 1.0]));
        let svg = render("", &[p], 1, 400.0, 300.0);
        // One polyline for the data, none for a legend sample.
        assert_eq!(polylines(&svg, BLUE).len(), 1);
    }

    #[test]
    fn series_land_inside_their_grid_cell_plot_area() {
        let (w, h) = (420.0, 300.0);
        let x = ramp(200, -3.0, 7.0);
        let y: Vec<f64> = x.iter().map(|v| v * v).collect();
        let mut p = Panel::new("clipped", "x", "y")
            .with(Series::line("", RED, x.clone(), y.clone()))
            .with(Series::points("", PURPLE, x.clone(), y.clone()));
        // Ranges that cut the parabola on three sides.
        p.xrange = Some((-1.0, 5.0));
        p.yrange = Some((0.5, 20.0));
        let panels = [Panel::default(), Panel::default(), Panel::default(), p];
        let svg = render("grid", &panels, 2, w, h);
        // Cell (row 1, column 1); its plot area ends at the margin (right) and the label
        // areas (left, bottom), and has the size plotters lays out for it.
        let (cx, cy) = (w as i32, (TITLE_BAND as f64 + h) as i32);
        let (pw, ph) = plot_area_size((w as u32, h as u32), &panels[3]).unwrap();
        let right = cx + w as i32 - MARGIN as i32;
        let left = right - pw as i32;
        let bottom = cy + h as i32 - (MARGIN + X_LABEL_AREA) as i32;
        let top = bottom - ph as i32;
        assert_eq!(left, cx + (MARGIN + Y_LABEL_AREA) as i32);
        assert!(top > cy + MARGIN as i32 + 10, "room for the caption");
        let lines = polylines(&svg, RED);
        // The 0.5 floor cuts the parabola into two pieces around its vertex; the left one
        // starts on the left border, the right one ends on the top border.
        assert_eq!(lines.len(), 2, "{lines:?}");
        let dots = circles(&svg, PURPLE);
        assert!(!dots.is_empty());
        for &(px, py) in lines.iter().flatten().chain(&dots) {
            assert!(
                (left..=right).contains(&px) && (top..=bottom).contains(&py),
                "({px}, {py}) outside [{left}, {right}] x [{top}, {bottom}]"
            );
        }
        let ends = lines.iter().flatten();
        assert!(ends.clone().map(|p| p.0).min().unwrap() <= left + 1);
        assert!(ends.map(|p| p.1).min().unwrap() <= top + 1);
    }

    /// Pixel lengths of a 1 m horizontal (red) and a 1 m vertical (blue) segment.
    fn metre_in_pixels(equal: bool) -> (i32, i32) {
        let mut p = Panel::new("path", "X [m]", "Y [m]")
            .with(Series::line("", GREY, vec![0.0, 10.0], vec![0.0, 2.0]))
            .with(Series::line("", RED, vec![1.0, 2.0], vec![1.0, 1.0]))
            .with(Series::line("", BLUE, vec![1.0, 1.0], vec![0.5, 1.5]));
        p.equal = equal;
        let svg = render("", &[p], 1, 600.0, 400.0);
        let dx = polylines(&svg, RED)[0]
            .windows(2)
            .map(|s| (s[1].0 - s[0].0).abs())
            .sum();
        let dy = polylines(&svg, BLUE)[0]
            .windows(2)
            .map(|s| (s[1].1 - s[0].1).abs())
            .sum();
        (dx, dy)
    }

    #[test]
    fn equal_axes_give_a_metre_the_same_length() {
        let (dx, dy) = metre_in_pixels(true);
        assert!(dx > 20 && (dx - dy).abs() <= 1, "dx {dx} px, dy {dy} px");
        // Without `equal` the 2 m of y fill as much height as the 10 m of x fill width.
        let (dx, dy) = metre_in_pixels(false);
        assert!(dy > 2 * dx, "dx {dx} px, dy {dy} px");
    }

    #[test]
    fn non_finite_data_lifts_the_pen_and_never_reaches_the_output() {
        let x = vec![0.0, 1.0, f64::NAN, 3.0, 4.0, f64::INFINITY, 6.0, 7.0, 1e300];
        let y = vec![0.0, 1.0, 2.0, 3.0, f64::NEG_INFINITY, 5.0, 6.0, 7.0, 8.0];
        let p = Panel::new("gaps", "x", "y")
            .with(Series::line("", RED, x.clone(), y.clone()))
            .with(Series::dashed("dashed", BLUE, x.clone(), y.clone()))
            .with(Series::points("", GREEN, x, y));
        let nan = Panel::new("all missing", "x", "y").with(Series::line(
            "nothing",
            ORANGE,
            vec![f64::NAN; 5],
            vec![f64::NAN; 5],
        ));
        let mut bad_range = Panel::new("bad ranges", "x", "y").with(Series::line(
            "",
            BLACK,
            vec![0.0, 1.0],
            vec![0.0, 1.0],
        ));
        bad_range.xrange = Some((f64::NAN, 1.0));
        bad_range.yrange = Some((2.0, 2.0));
        bad_range.rects.push([f64::NAN, 1.0, 0.0, 1.0]);
        let svg = render("missing values", &[p, nan, bad_range], 3, 400.0, 300.0);
        for word in ["NaN", "nan", "inf"] {
            assert!(!svg.contains(word), "{word} in the output");
        }
        // Pieces (0,0)-(1,1) and (6,6)-(7,7); (3,3) alone between gaps draws no line, and
        // 1e300 is beyond LIMIT.
        let pieces = polylines(&svg, RED);
        assert_eq!(pieces.len(), 2, "{pieces:?}");
        assert!(pieces.iter().all(|l| l.len() == 2));
        assert_eq!(circles(&svg, GREEN).len(), 5);
    }

    #[test]
    fn a_dashed_series_is_drawn_in_pieces() {
        let p = Panel::new("dashes", "x", "y").with(Series::dashed(
            "",
            BLUE,
            ramp(50, 0.0, 1.0),
            ramp(50, 0.0, 1.0),
        ));
        let svg = render("", &[p], 1, 500.0, 400.0);
        assert!(polylines(&svg, BLUE).len() > 20);
    }

    #[test]
    fn constant_and_empty_series_get_a_real_range() {
        let flat = Panel::new("flat", "t", "T").with(Series::line(
            "T",
            RED,
            vec![0.0, 1.0, 2.0],
            vec![300.0; 3],
        ));
        let zero = Panel::new("zero", "t", "y").with(Series::points(
            "0",
            BLUE,
            vec![0.0; 3],
            vec![0.0; 3],
        ));
        let empty =
            Panel::new("empty", "t", "y").with(Series::line("none", ORANGE, vec![], vec![]));
        let svg = render("", &[flat, zero, empty], 3, 400.0, 300.0);
        assert!(!svg.contains("NaN"));
        let flat = polylines(&svg, RED);
        assert_eq!(
            flat.len(),
            2,
            "one data line and one legend sample: {flat:?}"
        );
        assert!(flat.iter().all(|l| l.iter().all(|p| p.1 == l[0].1)));
        assert_eq!(padded(Some((300.0, 300.0))), (270.0, 330.0));
        assert_eq!(padded(Some((0.0, 0.0))), (-1.0, 1.0));
        assert_eq!(padded(None), (0.0, 1.0));
    }

    #[test]
    fn rectangles_are_filled_and_kept_inside_the_ranges() {
        let mut p = Panel::new("soil", "x", "y").with(Series::line(
            "",
            BLACK,
            vec![0.0, 10.0],
            vec![0.0, 1.0],
        ));
        p.rects.push([2.0, 4.0, -5.0, 5.0]);
        p.yrange = Some((0.0, 1.0));
        let svg = render("", &[p], 1, 500.0, 300.0);
        let fill = format!("fill=\"{}\"", GREEN.to_uppercase());
        let rect = svg
            .lines()
            .find(|l| l.starts_with("<rect") && l.contains(&fill))
            .expect("a filled rectangle");
        let attr = |name: &str| int_attr(rect, name);
        let top = TITLE_BAND + MARGIN;
        let bottom = TITLE_BAND + 300 - MARGIN - X_LABEL_AREA;
        assert!(attr("y") >= top as i32 && attr("y") + attr("height") <= bottom as i32 + 1);
        assert!(attr("width") > 10);
    }

    #[test]
    fn odd_inputs_never_panic() {
        let full = Panel::new("p", "x", "y")
            .with(Series::line(
                "a",
                RED,
                ramp(30, 0.0, 1.0),
                ramp(30, 0.0, 1.0),
            ))
            .with(Series::dashed(
                "b",
                BLUE,
                ramp(30, 0.0, 1.0),
                ramp(30, 1.0, 0.0),
            ))
            .note("n");
        let mut equal = full.clone();
        equal.equal = true;
        let panels = [full, Panel::default(), equal];
        for (w, h) in [
            (0.0, 0.0),
            (-5.0, 300.0),
            (f64::NAN, f64::INFINITY),
            (1e12, 1.0),
        ] {
            let svg = render("x", &panels, 2, w, h);
            assert!(svg.starts_with("<svg"));
        }
        for side in (0..200).step_by(7) {
            render("x", &panels, 2, side as f64, side as f64 * 0.7);
        }
        assert!(render("no panels", &[], 0, 400.0, 300.0).contains("no panels"));
        assert!(render("", &panels, usize::MAX, 50.0, 50.0).starts_with("<svg"));
        // Unequal lengths and a colour that is not #rrggbb.
        let odd = Panel::new("", "", "").with(Series {
            color: "blue",
            ..Series::points("", BLUE, vec![1.0, 2.0, 3.0], vec![1.0])
        });
        assert!(render("", &[odd], 1, 300.0, 300.0).contains("<circle"));
    }

    #[test]
    fn the_legend_takes_the_emptiest_corner() {
        let rising = Panel::new("", "", "").with(Series::line(
            "up",
            RED,
            ramp(20, 0.0, 1.0),
            ramp(20, 0.0, 1.0),
        ));
        let ((x, y), p) = (ranges(&rising), &rising);
        // The diagonal crosses the upper-right and lower-left corners.
        assert!(matches!(
            legend_corner(p, x, y),
            SeriesLabelPosition::UpperLeft
        ));
        let noted = rising.clone().note("n");
        assert!(matches!(
            legend_corner(&noted, x, y),
            SeriesLabelPosition::LowerRight
        ));
        let empty = Panel::new("", "", "");
        assert!(matches!(
            legend_corner(&empty, x, y),
            SeriesLabelPosition::UpperRight
        ));
    }

    #[test]
    fn tick_labels_are_short() {
        assert_eq!(tick(-1.1e-17, 1.4), "0");
        assert_eq!(tick(0.25, 1.0), "0.25");
        assert_eq!(tick(2.0, 10.8), "2");
        assert_eq!(tick(0.0125, 0.02), "0.0125");
        assert_eq!(tick(300.0, 90.0), "300");
        assert_eq!(tick(-2.5, 10.0), "-2.5");
        assert_eq!(tick(2.5e7, 1e7), "2.5e7");
        assert_eq!(tick(1.5e-5, 2e-5), "1.5e-5");
    }

    #[test]
    fn save_creates_the_folder() {
        let dir = std::env::temp_dir().join(format!("plot-save-{}", std::process::id()));
        let path = dir.join("a/b/figure.svg");
        save(&path, "<svg/>").unwrap();
        assert_eq!(std::fs::read_to_string(&path).unwrap(), "<svg/>");
        std::fs::remove_dir_all(&dir).unwrap();
    }
}
