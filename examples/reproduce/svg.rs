//! A small SVG plotter: panels in a grid, each with axes, ticks, labels, a legend, line and
//! point series and filled rectangles (soil patches).
use std::fmt::Write as _;
use std::path::Path;

pub const BLUE: &str = "#1f5fbf";
pub const RED: &str = "#c0392b";
pub const BLACK: &str = "#222222";
pub const GREEN: &str = "#2e8b57";
pub const ORANGE: &str = "#e67e22";
pub const PURPLE: &str = "#7d3c98";
pub const GREY: &str = "#888888";

#[derive(Clone, Copy, Debug, PartialEq)]
pub enum Style {
    Line,
    Dashed,
    Points,
}

#[derive(Clone, Debug)]
pub struct Series {
    pub label: String,
    pub color: &'static str,
    pub style: Style,
    pub x: Vec<f64>,
    pub y: Vec<f64>,
    /// Point radius or line width [px].
    pub size: f64,
}

impl Series {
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
    pub fn dashed(label: &str, color: &'static str, x: Vec<f64>, y: Vec<f64>) -> Series {
        Series {
            style: Style::Dashed,
            ..Series::line(label, color, x, y)
        }
    }
    pub fn points(label: &str, color: &'static str, x: Vec<f64>, y: Vec<f64>) -> Series {
        Series {
            style: Style::Points,
            size: 1.6,
            ..Series::line(label, color, x, y)
        }
    }
    pub fn width(mut self, w: f64) -> Series {
        self.size = w;
        self
    }
}

#[derive(Clone, Debug, Default)]
pub struct Panel {
    pub title: String,
    pub xlabel: String,
    pub ylabel: String,
    pub series: Vec<Series>,
    /// Filled rectangles [x0, x1, y0, y1] in data units.
    pub rects: Vec<[f64; 4]>,
    pub xrange: Option<(f64, f64)>,
    pub yrange: Option<(f64, f64)>,
    /// Same scale on both axes (paths).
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
    pub fn with(mut self, s: Series) -> Panel {
        self.series.push(s);
        self
    }
    pub fn note(mut self, text: &str) -> Panel {
        self.notes.push(text.into());
        self
    }
}

fn nice_step(span: f64, target: usize) -> f64 {
    let raw = span / target as f64;
    let mag = 10f64.powf(raw.log10().floor());
    let f = raw / mag;
    let nice = if f < 1.5 {
        1.0
    } else if f < 3.0 {
        2.0
    } else if f < 7.0 {
        5.0
    } else {
        10.0
    };
    nice * mag
}

fn fmt_tick(v: f64, step: f64) -> String {
    let decimals = (-step.log10().floor()).max(0.0) as usize;
    if v.abs() < step * 1e-6 {
        return "0".into();
    }
    if v.abs() >= 1e5 || (v.abs() < 1e-3 && v != 0.0) {
        return format!("{v:.1e}");
    }
    format!("{v:.decimals$}")
}

fn esc(s: &str) -> String {
    s.replace('&', "&amp;")
        .replace('<', "&lt;")
        .replace('>', "&gt;")
}

fn data_range(p: &Panel) -> ((f64, f64), (f64, f64)) {
    let (mut x0, mut x1, mut y0, mut y1) =
        (f64::INFINITY, -f64::INFINITY, f64::INFINITY, -f64::INFINITY);
    for s in &p.series {
        for (&x, &y) in s.x.iter().zip(&s.y) {
            if x.is_finite() && y.is_finite() {
                x0 = x0.min(x);
                x1 = x1.max(x);
                y0 = y0.min(y);
                y1 = y1.max(y);
            }
        }
    }
    for r in &p.rects {
        x0 = x0.min(r[0]);
        x1 = x1.max(r[1]);
        y0 = y0.min(r[2]);
        y1 = y1.max(r[3]);
    }
    if !x0.is_finite() {
        (x0, x1, y0, y1) = (0.0, 1.0, 0.0, 1.0);
    }
    let pad = |a: f64, b: f64| {
        // A (nearly) constant series gets +-10 % of its value, not a microscopic range.
        if (b - a).abs() <= 1e-6 * a.abs().max(b.abs()) {
            let m = 0.1 * a.abs().max(1e-12);
            return (a - m, b + m);
        }
        let s = b - a;
        (a - 0.04 * s, b + 0.04 * s)
    };
    let xr = p.xrange.unwrap_or_else(|| pad(x0, x1));
    let yr = p.yrange.unwrap_or_else(|| pad(y0, y1));
    (xr, yr)
}

/// Render panels on a `cols`-wide grid, each `w` x `h` pixels, with a figure title.
pub fn render(title: &str, panels: &[Panel], cols: usize, w: f64, h: f64) -> String {
    let rows = panels.len().div_ceil(cols);
    let top = 34.0;
    let width = cols as f64 * w;
    let height = top + rows as f64 * h;
    let mut o = String::new();
    let _ = writeln!(
        o,
        "<svg xmlns=\"http://www.w3.org/2000/svg\" width=\"{width}\" height=\"{height}\" \
         viewBox=\"0 0 {width} {height}\" font-family=\"DejaVu Sans, Arial, sans-serif\">"
    );
    let _ = writeln!(o, "<rect width=\"100%\" height=\"100%\" fill=\"white\"/>");
    let _ = writeln!(
        o,
        "<text x=\"{}\" y=\"22\" font-size=\"16\" text-anchor=\"middle\" font-weight=\"bold\">{}</text>",
        width / 2.0,
        esc(title)
    );
    for (k, p) in panels.iter().enumerate() {
        let ox = (k % cols) as f64 * w;
        let oy = top + (k / cols) as f64 * h;
        panel(&mut o, p, ox, oy, w, h, k);
    }
    o.push_str("</svg>\n");
    o
}

fn panel(o: &mut String, p: &Panel, ox: f64, oy: f64, w: f64, h: f64, id: usize) {
    let (ml, mr, mt, mb) = (70.0, 16.0, 28.0, 46.0);
    let (pw, ph) = (w - ml - mr, h - mt - mb);
    let ((mut x0, mut x1), (mut y0, mut y1)) = data_range(p);
    if p.equal {
        // Widen one axis so that one metre is as long on both.
        let sx = (x1 - x0) / pw;
        let sy = (y1 - y0) / ph;
        if sx > sy {
            let c = 0.5 * (y0 + y1);
            y0 = c - 0.5 * sx * ph;
            y1 = c + 0.5 * sx * ph;
        } else {
            let c = 0.5 * (x0 + x1);
            x0 = c - 0.5 * sy * pw;
            x1 = c + 0.5 * sy * pw;
        }
    }
    let px = |x: f64| ox + ml + (x - x0) / (x1 - x0) * pw;
    let py = |y: f64| oy + mt + ph - (y - y0) / (y1 - y0) * ph;
    let _ = writeln!(
        o,
        "<text x=\"{}\" y=\"{}\" font-size=\"13\" text-anchor=\"middle\">{}</text>",
        ox + ml + pw / 2.0,
        oy + 18.0,
        esc(&p.title)
    );
    let _ = writeln!(
        o,
        "<defs><clipPath id=\"c{id}\"><rect x=\"{}\" y=\"{}\" width=\"{pw}\" height=\"{ph}\"/></clipPath></defs>",
        ox + ml,
        oy + mt
    );
    // Ticks and grid.
    let sx = nice_step(x1 - x0, 6);
    let sy = nice_step(y1 - y0, 5);
    let mut v = (x0 / sx).ceil() * sx;
    while v <= x1 + 1e-9 * sx {
        let qx = px(v);
        let _ = writeln!(
            o,
            "<line x1=\"{qx:.1}\" y1=\"{:.1}\" x2=\"{qx:.1}\" y2=\"{:.1}\" stroke=\"#e6e6e6\"/>\
             <text x=\"{qx:.1}\" y=\"{:.1}\" font-size=\"11\" text-anchor=\"middle\">{}</text>",
            oy + mt,
            oy + mt + ph,
            oy + mt + ph + 15.0,
            fmt_tick(v, sx)
        );
        v += sx;
    }
    let mut v = (y0 / sy).ceil() * sy;
    while v <= y1 + 1e-9 * sy {
        let qy = py(v);
        let _ = writeln!(
            o,
            "<line x1=\"{:.1}\" y1=\"{qy:.1}\" x2=\"{:.1}\" y2=\"{qy:.1}\" stroke=\"#e6e6e6\"/>\
             <text x=\"{:.1}\" y=\"{:.1}\" font-size=\"11\" text-anchor=\"end\">{}</text>",
            ox + ml,
            ox + ml + pw,
            ox + ml - 5.0,
            qy + 4.0,
            fmt_tick(v, sy)
        );
        v += sy;
    }
    let _ = writeln!(
        o,
        "<text x=\"{}\" y=\"{}\" font-size=\"12\" text-anchor=\"middle\">{}</text>",
        ox + ml + pw / 2.0,
        oy + h - 10.0,
        esc(&p.xlabel)
    );
    let (lx, ly) = (ox + 16.0, oy + mt + ph / 2.0);
    let _ = writeln!(
        o,
        "<text x=\"{lx}\" y=\"{ly}\" font-size=\"12\" text-anchor=\"middle\" \
         transform=\"rotate(-90 {lx} {ly})\">{}</text>",
        esc(&p.ylabel)
    );
    let _ = writeln!(o, "<g clip-path=\"url(#c{id})\">");
    for r in &p.rects {
        let _ = writeln!(
            o,
            "<rect x=\"{:.1}\" y=\"{:.1}\" width=\"{:.1}\" height=\"{:.1}\" fill=\"#d9c8a0\" \
             fill-opacity=\"0.6\" stroke=\"#8a6d3b\" stroke-dasharray=\"4 2\"/>",
            px(r[0]),
            py(r[3]),
            px(r[1]) - px(r[0]),
            py(r[2]) - py(r[3])
        );
    }
    for s in &p.series {
        match s.style {
            Style::Line | Style::Dashed => {
                let mut d = String::new();
                let mut pen = false;
                let mut last = (f64::NAN, f64::NAN);
                for (&x, &y) in s.x.iter().zip(&s.y) {
                    if !(x.is_finite() && y.is_finite()) {
                        pen = false;
                        continue;
                    }
                    let (qx, qy) = (px(x), py(y));
                    // Thin out points closer than 0.6 px to the last one drawn.
                    if pen && (qx - last.0).abs() < 0.6 && (qy - last.1).abs() < 0.6 {
                        continue;
                    }
                    let _ = write!(d, "{}{qx:.1},{qy:.1} ", if pen { "L" } else { "M" });
                    pen = true;
                    last = (qx, qy);
                }
                let dash = if s.style == Style::Dashed {
                    " stroke-dasharray=\"6 3\""
                } else {
                    ""
                };
                let _ = writeln!(
                    o,
                    "<path d=\"{d}\" fill=\"none\" stroke=\"{}\" stroke-width=\"{}\"{dash}/>",
                    s.color, s.size
                );
            }
            Style::Points => {
                let _ = write!(o, "<g fill=\"{}\">", s.color);
                // One circle per half pixel is enough.
                let mut seen = std::collections::HashSet::new();
                for (&x, &y) in s.x.iter().zip(&s.y) {
                    let key = ((px(x) * 2.0).round() as i64, (py(y) * 2.0).round() as i64);
                    if x.is_finite() && y.is_finite() && seen.insert(key) {
                        let _ = write!(
                            o,
                            "<circle cx=\"{:.1}\" cy=\"{:.1}\" r=\"{}\"/>",
                            px(x),
                            py(y),
                            s.size
                        );
                    }
                }
                o.push_str("</g>\n");
            }
        }
    }
    o.push_str("</g>\n");
    let _ = writeln!(
        o,
        "<rect x=\"{}\" y=\"{}\" width=\"{pw}\" height=\"{ph}\" fill=\"none\" stroke=\"#444\"/>",
        ox + ml,
        oy + mt
    );
    // Legend (top right) and notes (top left).
    let labelled: Vec<&Series> = p.series.iter().filter(|s| !s.label.is_empty()).collect();
    for (i, s) in labelled.iter().enumerate() {
        let y = oy + mt + 14.0 + 15.0 * i as f64;
        let x = ox + ml + pw - 8.0;
        let _ = writeln!(
            o,
            "<text x=\"{:.1}\" y=\"{:.1}\" font-size=\"11\" text-anchor=\"end\" \
             stroke=\"white\" stroke-width=\"3\" paint-order=\"stroke\">{}</text>",
            x - 22.0,
            y + 4.0,
            esc(&s.label)
        );
        match s.style {
            Style::Points => {
                let _ = writeln!(
                    o,
                    "<circle cx=\"{:.1}\" cy=\"{y:.1}\" r=\"3\" fill=\"{}\"/>",
                    x - 9.0,
                    s.color
                );
            }
            _ => {
                let dash = if s.style == Style::Dashed {
                    " stroke-dasharray=\"4 2\""
                } else {
                    ""
                };
                let _ = writeln!(
                    o,
                    "<line x1=\"{:.1}\" y1=\"{y:.1}\" x2=\"{x:.1}\" y2=\"{y:.1}\" stroke=\"{}\" stroke-width=\"2\"{dash}/>",
                    x - 18.0,
                    s.color
                );
            }
        }
    }
    for (i, n) in p.notes.iter().enumerate() {
        let _ = writeln!(
            o,
            "<text x=\"{:.1}\" y=\"{:.1}\" font-size=\"11\" stroke=\"white\" stroke-width=\"3\" \
             paint-order=\"stroke\">{}</text>",
            ox + ml + 6.0,
            oy + mt + 14.0 + 14.0 * i as f64,
            esc(n)
        );
    }
}

/// Write an SVG file, creating its folder.
pub fn save(path: &Path, svg: &str) -> Result<(), String> {
    if let Some(d) = path.parent() {
        std::fs::create_dir_all(d).map_err(|e| format!("cannot create {}: {e}", d.display()))?;
    }
    std::fs::write(path, svg).map_err(|e| format!("cannot write {}: {e}", path.display()))
}
