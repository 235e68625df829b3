//! Orbit plot: the steady path of the hub and of each bearing journal over one revolution, in
//! the stator frame, at equal scale in x and y, with the bearing clearance circles.

use super::{font, legend, marker, nice_max, palette, tick, title_style, Figure, Key, PlotResult};
use plotters::coord::Shift;
use plotters::prelude::*;

/// One orbit [m]: a steady one sampled in the order of the rotor angle (first sample: Θ = 0,
/// closed), or a time-domain path (first sample: its start).
#[derive(Clone, Debug)]
pub struct OrbitCurve {
    pub label: String,
    pub points: Vec<(f64, f64)>,
}

/// A reference circle [m] (bearing clearance, air gap …).
#[derive(Clone, Debug)]
pub struct RefCircle {
    pub label: String,
    pub radius: f64,
}

/// The orbit picture.
#[derive(Clone, Debug)]
pub struct Orbit {
    pub title: String,
    pub curves: Vec<OrbitCurve>,
    pub circles: Vec<RefCircle>,
    /// Lines of text under the legend (speed, unbalance, radii …).
    pub notes: Vec<String>,
    /// Steady orbits are closed (last sample joined to the first); a time-domain path is not.
    pub closed: bool,
    /// What the dot on each curve's first sample marks ("rotor angle Θ = 0", "t = 0.3 s").
    pub start_label: String,
}

/// Whether curve `b` lies on curve `a` (same samples within `tol` [m]). Coinciding curves are
/// drawn as nested bands (the earlier one wider underneath), so that every one stays visible,
/// and the legend says which lies on which.
fn coincides(a: &[(f64, f64)], b: &[(f64, f64)], tol: f64) -> bool {
    a.len() == b.len() && a.iter().zip(b).all(|(p, q)| (p.0 - q.0).hypot(p.1 - q.1) <= tol)
}

/// Orbits with a largest radius below this [m] are drawn as a point.
const POINT_ORBIT: f64 = 1e-9;

/// Unit for lengths up to `x` [m]: (name, metres per unit).
pub fn length_unit(x: f64) -> (&'static str, f64) {
    if x < 1e-3 {
        ("µm", 1e-6)
    } else if x < 1.0 {
        ("mm", 1e-3)
    } else {
        ("m", 1.0)
    }
}

impl Figure for Orbit {
    fn size(&self) -> (u32, u32) {
        (1150, 800)
    }

    fn draw<DB: DrawingBackend>(&self, root: &DrawingArea<DB, Shift>) -> PlotResult
    where
        DB::ErrorType: 'static,
    {
        root.fill(&WHITE)?;
        let root = root.titled(&self.title, title_style())?;
        let (main, side) = root.split_horizontally(760);
        let rmax_orbit = self
            .curves
            .iter()
            .flat_map(|c| c.points.iter())
            .map(|p| p.0.hypot(p.1))
            .filter(|r| r.is_finite())
            .fold(0.0f64, f64::max);
        // an orbit below a nanometre is a point (a centred, balanced machine): the scale is
        // then the clearance, or a micrometre, not the rounding noise of the solution
        let point = rmax_orbit < POINT_ORBIT;
        // circles far outside the orbits (more than 20x) are stated in the notes, not drawn
        let drawn: Vec<&RefCircle> = self
            .circles
            .iter()
            .filter(|c| c.radius > 0.0 && (point || c.radius <= 20.0 * rmax_orbit))
            .collect();
        let floor = if point { 1e-6 } else { 1e-12 };
        let rmax = drawn.iter().map(|c| c.radius).fold(rmax_orbit, f64::max).max(floor);
        let (uname, u) = length_unit(rmax);
        let lim = nice_max(1.08 * rmax / u);
        let mut chart = ChartBuilder::on(&main)
            .margin(15)
            .x_label_area_size(50)
            .y_label_area_size(70)
            .build_cartesian_2d(-lim..lim, -lim..lim)?;
        let fmt = |x: &f64| tick(*x, 2.0 * lim);
        chart
            .configure_mesh()
            .x_label_formatter(&fmt)
            .y_label_formatter(&fmt)
            .x_desc(format!("x, stator frame [{uname}]"))
            .y_desc(format!("y, stator frame [{uname}]"))
            .label_style(font(15))
            .axis_desc_style(font(17))
            .light_line_style(RGBColor(238, 238, 238))
            .bold_line_style(RGBColor(215, 215, 215))
            .draw()?;
        // axes through the bearing centre
        chart.draw_series(LineSeries::new(
            [(-lim, 0.0), (lim, 0.0)],
            RGBColor(150, 150, 150).stroke_width(1),
        ))?;
        chart.draw_series(LineSeries::new(
            [(0.0, -lim), (0.0, lim)],
            RGBColor(150, 150, 150).stroke_width(1),
        ))?;
        let mut keys = vec![Key::Text("Legend".into(), true)];
        for (i, c) in drawn.iter().enumerate() {
            let col = if i == 0 { BLACK } else { RGBColor(120, 120, 120) };
            let pts: Vec<(f64, f64)> = (0..=360)
                .map(|k| {
                    let a = (k as f64).to_radians();
                    (c.radius / u * a.cos(), c.radius / u * a.sin())
                })
                .collect();
            chart.draw_series(DashedLineSeries::new(pts, 8, 5, col.stroke_width(2)))?;
            keys.push(Key::Line(
                col,
                2,
                true,
                format!("{} ({} {uname})", c.label, tick(c.radius / u, c.radius / u)),
            ));
        }
        let area = chart.plotting_area().strip_coord_spec();
        let base = chart.plotting_area().get_base_pixel();
        let extent = self
            .curves
            .iter()
            .flat_map(|c| c.points.iter())
            .map(|p| p.0.hypot(p.1))
            .fold(0.0f64, f64::max);
        let tol = 5e-3 * extent.max(f64::MIN_POSITIVE);
        for (i, c) in self.curves.iter().enumerate() {
            let col = palette(i);
            let mut pts: Vec<(f64, f64)> = c.points.iter().map(|p| (p.0 / u, p.1 / u)).collect();
            if self.closed {
                if let Some(&p0) = pts.first() {
                    pts.push(p0);
                }
            }
            let under = self.curves[..i].iter().find(|e| coincides(&e.points, &c.points, tol));
            let above = self.curves[i + 1..]
                .iter()
                .filter(|e| coincides(&e.points, &c.points, tol))
                .count();
            let width = 2 + 3 * u32::try_from(above).unwrap_or(0).min(4);
            let label = match under {
                Some(e) => format!("{} (on {})", c.label, e.label),
                None => c.label.clone(),
            };
            chart.draw_series(LineSeries::new(pts.clone(), col.stroke_width(width)))?;
            if let Some(&(x0, y0)) = pts.first() {
                let p = chart.backend_coord(&(x0, y0));
                marker(&area, 'o', (p.0 - base.0, p.1 - base.1), 5, col, true)?;
            }
            // direction of travel: an arrowhead a tenth of the way round
            if pts.len() > 12 {
                let k = pts.len() / 10;
                let a = chart.backend_coord(&pts[k - 1]);
                let b = chart.backend_coord(&pts[k + 1]);
                let (dx, dy) = ((b.0 - a.0) as f64, (b.1 - a.1) as f64);
                let l = dx.hypot(dy);
                if l > 0.5 {
                    let (ux, uy) = (dx / l, dy / l);
                    let tip = chart.backend_coord(&pts[k]);
                    let s = 11.0;
                    let p1 = (
                        tip.0 - (s * ux - 0.5 * s * uy) as i32,
                        tip.1 - (s * uy + 0.5 * s * ux) as i32,
                    );
                    let p2 = (
                        tip.0 - (s * ux + 0.5 * s * uy) as i32,
                        tip.1 - (s * uy - 0.5 * s * ux) as i32,
                    );
                    area.draw(&Polygon::new(
                        vec![
                            (tip.0 - base.0, tip.1 - base.1),
                            (p1.0 - base.0, p1.1 - base.1),
                            (p2.0 - base.0, p2.1 - base.1),
                        ],
                        col.filled(),
                    ))?;
                }
            }
            keys.push(Key::Line(col, width, false, label));
        }
        keys.push(Key::Marker('o', BLACK, true, self.start_label.clone()));
        keys.push(Key::Text("arrow: direction of travel".into(), false));
        let y = legend(&side, 10, 20, &keys, 14)?;
        let notes: Vec<Key> = std::iter::once(Key::Text("Operating point".into(), true))
            .chain(self.notes.iter().map(|n| Key::Text(n.clone(), false)))
            .chain(point.then(|| Key::Text("every orbit below 1 nm: drawn as a point".into(), false)))
            .chain(
                self.circles
                    .iter()
                    .filter(|c| !drawn.iter().any(|d| std::ptr::eq(*d, *c)))
                    .map(|c| {
                        Key::Text(
                            format!("{}: {} (not drawn: > 20× the orbit)", c.label, fmt_len(c.radius)),
                            false,
                        )
                    }),
            )
            .collect();
        legend(&side, 10, y + 20, &notes, 13)?;
        Ok(())
    }
}

/// A length with a readable unit.
pub fn fmt_len(x: f64) -> String {
    let (n, u) = length_unit(x.abs());
    format!("{} {n}", tick(x / u, x.abs() / u))
}
