//! Line charts in a grid of panels (FRF magnitude and phase, bearing coefficient maps,
//! harmonic spectra): each panel its axes with units, optionally a logarithmic y axis (decades
//! labelled 10^k), optionally a second x axis scaled from the first (e.g. Hz and rpm); one
//! legend for all panels beside them. A non-finite value breaks a line (phase wraps).

/// Insert a break (NaN) where a phase in degrees wraps by more than 180°.
pub fn break_wraps(points: Vec<(f64, f64)>) -> Vec<(f64, f64)> {
    let mut out = Vec::with_capacity(points.len());
    for (i, p) in points.iter().enumerate() {
        if i > 0 && (p.1 - points[i - 1].1).abs() > 180.0 {
            out.push((p.0, f64::NAN));
        }
        out.push(*p);
    }
    out
}

use super::{font, legend, palette, tick, title_style, Figure, Key, PlotResult};
use plotters::coord::Shift;
use plotters::prelude::*;

/// One series of a panel.
#[derive(Clone, Debug)]
pub struct Series {
    /// Legend entry (series with the same label share one entry; empty: none).
    pub label: String,
    pub points: Vec<(f64, f64)>,
    /// Colour index into the palette.
    pub color: usize,
    pub dashed: bool,
    /// Draw vertical stems from the axis bottom instead of a line (spectra).
    pub stems: bool,
    /// Mark the samples.
    pub markers: bool,
}

impl Series {
    pub fn line(label: impl Into<String>, points: Vec<(f64, f64)>, color: usize) -> Self {
        Series {
            label: label.into(),
            points,
            color,
            dashed: false,
            stems: false,
            markers: false,
        }
    }
}

/// One panel.
#[derive(Clone, Debug)]
pub struct Panel {
    pub title: String,
    pub x_name: String,
    pub y_name: String,
    pub log_y: bool,
    /// Secondary x axis on top: name and factor (top value = factor × bottom value).
    pub top_x: Option<(String, f64)>,
    pub x_range: Option<(f64, f64)>,
    pub y_range: Option<(f64, f64)>,
    pub series: Vec<Series>,
    /// Vertical reference lines (x, label) drawn dashed.
    pub marks: Vec<(f64, String)>,
}

impl Panel {
    pub fn new(title: impl Into<String>, x_name: impl Into<String>, y_name: impl Into<String>) -> Self {
        Panel {
            title: title.into(),
            x_name: x_name.into(),
            y_name: y_name.into(),
            log_y: false,
            top_x: None,
            x_range: None,
            y_range: None,
            series: Vec::new(),
            marks: Vec::new(),
        }
    }
}

/// The picture: panels in `columns` columns.
#[derive(Clone, Debug)]
pub struct Lines {
    pub title: String,
    pub panels: Vec<Panel>,
    pub columns: usize,
    pub notes: Vec<String>,
    /// Panel size in pixels.
    pub panel_size: (u32, u32),
}

const SIDE: u32 = 280;

fn data_range(v: impl Iterator<Item = f64>) -> Option<(f64, f64)> {
    let (lo, hi) = v
        .filter(|x| x.is_finite())
        .fold((f64::INFINITY, f64::NEG_INFINITY), |(a, b), x| (a.min(x), b.max(x)));
    (lo <= hi).then_some((lo, hi))
}

impl Figure for Lines {
    fn size(&self) -> (u32, u32) {
        let c = self.columns.max(1) as u32;
        let r = self.panels.len().div_ceil(self.columns.max(1)).max(1) as u32;
        (c * self.panel_size.0 + SIDE, r * self.panel_size.1 + 40)
    }

    fn draw<DB: DrawingBackend>(&self, root: &DrawingArea<DB, Shift>) -> PlotResult
    where
        DB::ErrorType: 'static,
    {
        root.fill(&WHITE)?;
        let root = root.titled(&self.title, title_style())?;
        let (w, _) = root.dim_in_pixel();
        let (grid, side) = root.split_horizontally(w as i32 - SIDE as i32);
        let cols = self.columns.max(1);
        let rows = self.panels.len().div_ceil(cols).max(1);
        let cells = grid.split_evenly((rows, cols));
        for (p, cell) in self.panels.iter().zip(cells.iter()) {
            let (x0, x1) = p
                .x_range
                .or_else(|| data_range(p.series.iter().flat_map(|s| s.points.iter().map(|q| q.0))))
                .unwrap_or((0.0, 1.0));
            let (x0, x1) = if x1 > x0 { (x0, x1) } else { (x0 - 0.5, x0 + 0.5) };
            let ys = p.series.iter().flat_map(|s| s.points.iter().map(|q| q.1));
            let (y0, y1) = if p.log_y {
                let (lo, hi) = data_range(ys.filter(|y| *y > 0.0).map(f64::log10)).unwrap_or((-1.0, 0.0));
                // at most 8 decades below the largest value (smaller ones are not drawn)
                let lo = lo.max(hi - 8.0);
                (
                    lo.floor(),
                    if hi.ceil() > lo.floor() {
                        hi.ceil()
                    } else {
                        lo.floor() + 1.0
                    },
                )
            } else {
                let (lo, hi) = p.y_range.or_else(|| data_range(ys)).unwrap_or((0.0, 1.0));
                let pad = if hi > lo {
                    0.05 * (hi - lo)
                } else {
                    lo.abs().max(1.0) * 0.1
                };
                if p.y_range.is_some() {
                    (lo, hi)
                } else {
                    (lo - pad, hi + pad)
                }
            };
            let mut b = ChartBuilder::on(cell);
            b.caption(&p.title, font(15))
                .margin(8)
                .margin_right(18)
                .x_label_area_size(42)
                .y_label_area_size(78);
            if p.top_x.is_some() {
                b.top_x_label_area_size(38);
            }
            let fac = p.top_x.as_ref().map_or(1.0, |t| t.1);
            let mut chart = b
                .build_cartesian_2d(x0..x1, y0..y1)?
                .set_secondary_coord(fac * x0..fac * x1, y0..y1);
            let (xs, ysp) = (x1 - x0, y1 - y0);
            let fx = |x: &f64| tick(*x, xs);
            let fy_lin = |y: &f64| tick(*y, ysp);
            let fy_log = |y: &f64| {
                if (y - y.round()).abs() < 1e-9 {
                    format!("1e{}", y.round() as i64)
                } else {
                    String::new()
                }
            };
            let fy: &dyn Fn(&f64) -> String = if p.log_y { &fy_log } else { &fy_lin };
            let mut mesh = chart.configure_mesh();
            mesh.x_label_formatter(&fx)
                .y_label_formatter(fy)
                .x_desc(p.x_name.as_str())
                .y_desc(p.y_name.as_str())
                .label_style(font(13))
                .axis_desc_style(font(14))
                .light_line_style(RGBColor(240, 240, 240))
                .bold_line_style(RGBColor(220, 220, 220));
            if p.log_y {
                mesh.y_labels(((y1 - y0).round() as usize + 1).min(13));
            }
            mesh.draw()?;
            if let Some((name, f)) = &p.top_x {
                let s2 = f * xs;
                let fx2 = |x: &f64| tick(*x, s2);
                chart
                    .configure_secondary_axes()
                    .x_label_formatter(&fx2)
                    .x_desc(name.as_str())
                    .label_style(font(13))
                    .axis_desc_style(font(14))
                    .draw()?;
            }
            let ty = |y: f64| {
                if p.log_y {
                    if y > 0.0 {
                        y.log10()
                    } else {
                        f64::NAN
                    }
                } else {
                    y
                }
            };
            for (x, _) in &p.marks {
                chart.draw_series(DashedLineSeries::new([(*x, y0), (*x, y1)], 6, 4, BLACK.stroke_width(1)))?;
            }
            for s in &p.series {
                let c = palette(s.color);
                // a non-finite y breaks the line
                let mut runs: Vec<Vec<(f64, f64)>> = vec![Vec::new()];
                for q in &s.points {
                    let y = ty(q.1);
                    if y.is_finite() && q.0.is_finite() && !(s.stems && y < y0) {
                        if let Some(r) = runs.last_mut() {
                            r.push((q.0, y.clamp(y0, y1)));
                        }
                    } else if runs.last().is_some_and(|r| !r.is_empty()) {
                        runs.push(Vec::new());
                    }
                }
                let pts: Vec<(f64, f64)> = runs.iter().flatten().copied().collect();
                if s.stems {
                    for q in &pts {
                        chart.draw_series(LineSeries::new([(q.0, y0), *q], c.stroke_width(2)))?;
                    }
                    chart.draw_series(pts.iter().map(|q| Circle::new(*q, 3, c.filled())))?;
                } else {
                    for r in runs.iter().filter(|r| !r.is_empty()) {
                        if s.dashed {
                            chart.draw_series(DashedLineSeries::new(r.clone(), 6, 4, c.stroke_width(2)))?;
                        } else {
                            chart.draw_series(LineSeries::new(r.clone(), c.stroke_width(2)))?;
                        }
                    }
                }
                if s.markers {
                    chart.draw_series(pts.iter().map(|q| Circle::new(*q, 3, c.filled())))?;
                }
            }
        }
        let mut keys = vec![Key::Text("Legend".into(), true)];
        let mut seen: Vec<(String, usize, bool)> = Vec::new();
        for s in self.panels.iter().flat_map(|p| p.series.iter()) {
            if s.label.is_empty() || seen.iter().any(|x| x.0 == s.label) {
                continue;
            }
            seen.push((s.label.clone(), s.color, s.dashed));
            keys.push(if s.stems || s.markers {
                Key::Marker('o', palette(s.color), true, s.label.clone())
            } else {
                Key::Line(palette(s.color), 2, s.dashed, s.label.clone())
            });
        }
        let mut marks: Vec<&String> = Vec::new();
        for (_, l) in self.panels.iter().flat_map(|p| p.marks.iter()) {
            if !marks.contains(&l) {
                marks.push(l);
            }
        }
        for l in marks {
            keys.push(Key::Line(BLACK, 1, true, l.clone()));
        }
        let y = legend(&side, 10, 20, &keys, 13)?;
        let notes: Vec<Key> = self.notes.iter().map(|n| Key::Text(n.clone(), false)).collect();
        legend(&side, 10, y + 14, &notes, 12)?;
        Ok(())
    }
}
