//! Mode shapes as small multiples: one panel per mode with the deformed structure drawn over
//! the undeformed one (flexible rim: the rim, its poles, the plates and the hub in the plane;
//! rigid rotor: the rotor axis over its height). Amplitudes are scaled for display; every
//! panel states its frequency, damping ratio and classification.

use super::{font, legend, palette, title_style, Figure, Key, PlotResult};
use plotters::coord::Shift;
use plotters::prelude::*;
use plotters::style::text_anchor::{HPos, Pos, VPos};

/// A drawn element of a panel, in panel coordinates.
#[derive(Clone, Debug)]
pub enum Part {
    /// A polyline (closed when the bool is true), colour index, width, dashed.
    Line(Vec<(f64, f64)>, bool, usize, u32, bool),
    /// Separate segments, colour index, width.
    Segments(Vec<[(f64, f64); 2]>, usize, u32),
    /// Filled dots, colour index, radius [px].
    Dots(Vec<(f64, f64)>, usize, i32),
}

/// One mode.
#[derive(Clone, Debug)]
pub struct Panel {
    pub title: Vec<String>,
    pub parts: Vec<Part>,
}

/// The mode-shape picture.
#[derive(Clone, Debug)]
pub struct ModeShapes {
    pub title: String,
    pub panels: Vec<Panel>,
    /// Panel coordinates: x range, y range; equal scale when `equal` (polar pictures).
    pub x_range: (f64, f64),
    pub y_range: (f64, f64),
    /// Axis names when the panels have axes (None: no axes, as for the rim in the plane).
    pub axes: Option<(String, String)>,
    /// Legend: (colour index, width, dashed, label).
    pub keys: Vec<(usize, u32, bool, String)>,
    pub notes: Vec<String>,
    pub columns: usize,
}

/// Colour `i` of the parts: 0 black, 1 grey, then the palette.
fn col(i: usize) -> RGBColor {
    match i {
        0 => BLACK,
        1 => RGBColor(170, 170, 170),
        k => palette(k - 2),
    }
}

impl Figure for ModeShapes {
    fn size(&self) -> (u32, u32) {
        let rows = self.panels.len().div_ceil(self.columns.max(1)).max(1) as u32;
        (self.columns.max(1) as u32 * 330 + 260, 40 + rows * 350)
    }

    fn draw<DB: DrawingBackend>(&self, root: &DrawingArea<DB, Shift>) -> PlotResult
    where
        DB::ErrorType: 'static,
    {
        root.fill(&WHITE)?;
        let root = root.titled(&self.title, title_style())?;
        let (w, _) = root.dim_in_pixel();
        let (grid, side) = root.split_horizontally(w as i32 - 260);
        let cols = self.columns.max(1);
        let rows = self.panels.len().div_ceil(cols).max(1);
        let cells = grid.split_evenly((rows, cols));
        for (p, cell) in self.panels.iter().zip(cells.iter()) {
            let (head, body) = cell.split_vertically(18 * p.title.len() as i32 + 8);
            for (k, t) in p.title.iter().enumerate() {
                head.draw_text(
                    t,
                    &font(13).pos(Pos::new(HPos::Center, VPos::Top)),
                    (head.dim_in_pixel().0 as i32 / 2, 4 + 18 * k as i32),
                )?;
            }
            let mut b = ChartBuilder::on(&body);
            b.margin(6);
            if self.axes.is_some() {
                b.x_label_area_size(34).y_label_area_size(44);
            }
            let (mut xr, mut yr) = (self.x_range, self.y_range);
            if self.axes.is_none() {
                // equal scale in x and y: widen the range of the longer pixel side
                let (pw, ph) = body.dim_in_pixel();
                let (pw, ph) = ((pw as f64 - 12.0).max(1.0), (ph as f64 - 12.0).max(1.0));
                let (sx, sy) = ((xr.1 - xr.0) / pw, (yr.1 - yr.0) / ph);
                if sx < sy {
                    let c = 0.5 * (xr.0 + xr.1);
                    let h = 0.5 * sy * pw;
                    xr = (c - h, c + h);
                } else {
                    let c = 0.5 * (yr.0 + yr.1);
                    let h = 0.5 * sx * ph;
                    yr = (c - h, c + h);
                }
            }
            let mut chart = b.build_cartesian_2d(xr.0..xr.1, yr.0..yr.1)?;
            if let Some((xn, yn)) = &self.axes {
                chart
                    .configure_mesh()
                    .x_desc(xn.as_str())
                    .y_desc(yn.as_str())
                    .x_labels(3)
                    .y_labels(5)
                    .label_style(font(11))
                    .axis_desc_style(font(12))
                    .light_line_style(RGBColor(240, 240, 240))
                    .draw()?;
            }
            for part in &p.parts {
                match part {
                    Part::Line(pts, closed, c, wd, dashed) => {
                        let mut v = pts.clone();
                        if *closed {
                            if let Some(&f) = pts.first() {
                                v.push(f);
                            }
                        }
                        if *dashed {
                            chart.draw_series(DashedLineSeries::new(v, 4, 4, col(*c).stroke_width(*wd)))?;
                        } else {
                            chart.draw_series(LineSeries::new(v, col(*c).stroke_width(*wd)))?;
                        }
                    }
                    Part::Segments(segs, c, wd) => {
                        for s in segs {
                            chart.draw_series(LineSeries::new(s.to_vec(), col(*c).stroke_width(*wd)))?;
                        }
                    }
                    Part::Dots(pts, c, r) => {
                        chart.draw_series(pts.iter().map(|p| Circle::new(*p, *r, col(*c).filled())))?;
                    }
                }
            }
        }
        let mut keys = vec![Key::Text("Legend".into(), true)];
        keys.extend(
            self.keys
                .iter()
                .map(|(c, w, d, l)| Key::Line(col(*c), *w, *d, l.clone())),
        );
        let y = legend(&side, 10, 20, &keys, 13)?;
        let notes: Vec<Key> = self.notes.iter().map(|n| Key::Text(n.clone(), false)).collect();
        legend(&side, 10, y + 14, &notes, 12)?;
        Ok(())
    }
}
