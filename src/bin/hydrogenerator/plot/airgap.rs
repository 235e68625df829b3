//! Air-gap polar plot: the stator bore and the rotor's pole faces around the circumference,
//! with the gap magnified so that millimetres show on a machine metres across (the
//! convention of air-gap monitoring displays), and the smallest gap marked.
//!
//! Display radius ρ = 1 + m·Δs(α) for the bore (Δs its deviation from the nominal bore radius,
//! outward positive) and ρ = ρ_bore(α) − (¼ + m·(δ − δ₀)) for a pole face with gap δ: the
//! nominal gap δ₀ is drawn as a quarter of the bore radius and the deviations from it with the
//! magnification m, at least ¼/δ₀ (true to the gap) and more when the deviations are small, so
//! that the largest of them spans an eighth of the radius. The grey circles are constant gaps
//! under a round bore, labelled with the gap.

use super::orbit::fmt_len;
use super::{font, legend, title_style, Figure, Key, PlotResult};
use plotters::coord::Shift;
use plotters::prelude::*;
use plotters::style::text_anchor::{HPos, Pos, VPos};
use std::f64::consts::PI;

/// One pole face: centre angle in the stator frame [rad], half of its angular width [rad],
/// and its air gap [m].
#[derive(Clone, Copy, Debug)]
pub struct GapPole {
    pub angle: f64,
    pub half_width: f64,
    pub gap: f64,
}

/// A set of pole gaps (e.g. the upper or the lower edge of the rim).
#[derive(Clone, Debug)]
pub struct PoleLayer {
    pub label: String,
    pub poles: Vec<GapPole>,
}

/// The air-gap picture.
#[derive(Clone, Debug)]
pub struct AirGap {
    pub title: String,
    /// Nominal bore radius R_s [m] and nominal gap δ₀ [m].
    pub bore_radius: f64,
    pub nominal_gap: f64,
    /// Bore deviation Δs(α) [m] at the angles α = 2πk/N, k = 0…N−1 (empty: round bore).
    pub bore_deviation: Vec<f64>,
    pub layers: Vec<PoleLayer>,
    pub notes: Vec<String>,
}

const GAP_SHARE: f64 = 0.25;

impl AirGap {
    /// Magnification m of the deviations (display radius per metre).
    fn scale(&self) -> f64 {
        let d0 = self.nominal_gap.max(1e-12);
        let dev = self
            .layers
            .iter()
            .flat_map(|l| l.poles.iter().map(|p| (p.gap - d0).abs()))
            .chain(self.bore_deviation.iter().map(|d| d.abs()))
            .filter(|d| d.is_finite())
            .fold(0.0f64, f64::max);
        (GAP_SHARE / d0).max(if dev > 0.0 { 0.125 / dev } else { 0.0 })
    }

    /// Display radius of a pole face with gap `g` at `a`.
    fn rho_face(&self, a: f64, g: f64) -> f64 {
        self.rho_bore(a) - (GAP_SHARE + self.scale() * (g - self.nominal_gap))
    }

    fn bore_at(&self, a: f64) -> f64 {
        let n = self.bore_deviation.len();
        if n == 0 {
            return 0.0;
        }
        // linear interpolation of the periodic uniform samples
        let t = a.rem_euclid(2.0 * PI) / (2.0 * PI) * n as f64;
        let k = (t.floor() as usize).min(n - 1);
        let w = t - k as f64;
        (1.0 - w) * self.bore_deviation[k] + w * self.bore_deviation[(k + 1) % n]
    }

    fn rho_bore(&self, a: f64) -> f64 {
        1.0 + self.scale() * self.bore_at(a)
    }
}

/// An angle in degrees in [0, 360), rounded to 0.1° without showing 360.0.
pub fn deg360(a: f64) -> f64 {
    let d = (a.to_degrees().rem_euclid(360.0) * 10.0).round() / 10.0;
    if d >= 360.0 {
        0.0
    } else {
        d
    }
}

fn xy(rho: f64, a: f64) -> (f64, f64) {
    (rho * a.cos(), rho * a.sin())
}

impl Figure for AirGap {
    fn size(&self) -> (u32, u32) {
        (1200, 820)
    }

    fn draw<DB: DrawingBackend>(&self, root: &DrawingArea<DB, Shift>) -> PlotResult
    where
        DB::ErrorType: 'static,
    {
        root.fill(&WHITE)?;
        let root = root.titled(&self.title, title_style())?;
        let (main, side) = root.split_horizontally(790);
        let lim = 1.22;
        let mut chart = ChartBuilder::on(&main)
            .margin(10)
            .build_cartesian_2d(-lim..lim, -lim..lim)?;
        let s = self.scale();
        let grey = RGBColor(200, 200, 200);
        // constant-gap rings (round bore) at a 1-2-2.5-5 step about the nominal gap, and rays
        let d0 = self.nominal_gap;
        let step = super::nice_ceil(0.1 / s);
        let (un, u) = super::orbit::length_unit(d0);
        let ring = |g: f64| 1.0 - (GAP_SHARE + s * (g - d0));
        let mut g = (d0 / step).round() * step;
        while ring(g - step) < 1.1 && g - step >= 0.0 {
            g -= step;
        }
        while ring(g) > 0.35 {
            let rho = ring(g);
            let pts: Vec<(f64, f64)> = (0..=360).map(|k| xy(rho, (k as f64).to_radians())).collect();
            chart.draw_series(LineSeries::new(pts, grey.stroke_width(1)))?;
            let p = chart.backend_coord(&xy(rho, 15f64.to_radians()));
            let label = format!("{} {un}", super::tick(g / u, 10.0 * step / u));
            root.draw_text(
                &label,
                &font(12)
                    .color(&RGBColor(100, 100, 100))
                    .pos(Pos::new(HPos::Left, VPos::Bottom)),
                (p.0 - root.get_base_pixel().0 + 2, p.1 - root.get_base_pixel().1 - 1),
            )?;
            g += step;
        }
        for k in 0..12 {
            let a = (30.0 * k as f64).to_radians();
            chart.draw_series(LineSeries::new([xy(0.3, a), xy(1.12, a)], grey.stroke_width(1)))?;
            let p = chart.backend_coord(&xy(1.17, a));
            root.draw_text(
                &format!("{}°", 30 * k),
                &font(14).pos(Pos::new(HPos::Center, VPos::Center)),
                (p.0 - root.get_base_pixel().0, p.1 - root.get_base_pixel().1),
            )?;
        }
        // nominal rotor surface
        let pts: Vec<(f64, f64)> = (0..=720).map(|k| xy(ring(d0), (k as f64 * 0.5).to_radians())).collect();
        chart.draw_series(DashedLineSeries::new(
            pts,
            4,
            4,
            RGBColor(120, 120, 120).stroke_width(1),
        ))?;
        // stator bore
        let bore: Vec<(f64, f64)> = (0..=1440)
            .map(|k| {
                let a = 2.0 * PI * k as f64 / 1440.0;
                xy(self.rho_bore(a), a)
            })
            .collect();
        let stator = RGBColor(40, 40, 40);
        chart.draw_series(LineSeries::new(bore, stator.stroke_width(2)))?;
        // poles
        let fills = [RGBColor(0, 114, 178), RGBColor(213, 94, 0)];
        let mut min: Option<(f64, GapPole, usize)> = None;
        for (li, layer) in self.layers.iter().enumerate() {
            let col = fills[li % 2];
            for p in &layer.poles {
                if min.is_none_or(|m| p.gap < m.0) {
                    min = Some((p.gap, *p, li));
                }
                let arc: Vec<(f64, f64)> = (0..=12)
                    .map(|k| {
                        let a = p.angle - p.half_width + 2.0 * p.half_width * k as f64 / 12.0;
                        xy(self.rho_face(a, p.gap), a)
                    })
                    .collect();
                let depth = 0.045;
                let mut poly = arc.clone();
                let inner: Vec<(f64, f64)> = arc
                    .iter()
                    .rev()
                    .map(|&(x, y)| {
                        let r = x.hypot(y);
                        (x * (r - depth) / r, y * (r - depth) / r)
                    })
                    .collect();
                poly.extend(inner);
                if li == 0 {
                    chart.draw_series(std::iter::once(Polygon::new(poly, col.mix(0.35).filled())))?;
                    chart.draw_series(LineSeries::new(arc, col.stroke_width(2)))?;
                } else {
                    chart.draw_series(LineSeries::new(arc, col.stroke_width(2)))?;
                }
            }
            // pole 1 labelled
            if li == 0 {
                if let Some(p) = layer.poles.first() {
                    let r = self.rho_face(p.angle, p.gap) - 0.09;
                    let q = chart.backend_coord(&xy(r, p.angle));
                    root.draw_text(
                        "pole 1",
                        &font(13).pos(Pos::new(HPos::Center, VPos::Center)),
                        (q.0 - root.get_base_pixel().0, q.1 - root.get_base_pixel().1),
                    )?;
                }
            }
        }
        // smallest gap
        let red = RGBColor(200, 0, 0);
        if let Some((g, p, li)) = min {
            let rb = self.rho_bore(p.angle);
            chart.draw_series(LineSeries::new(
                [xy(self.rho_face(p.angle, g) - 0.12, p.angle), xy(rb + 0.04, p.angle)],
                red.stroke_width(3),
            ))?;
            let q = chart.backend_coord(&xy(0.3, p.angle));
            root.draw_text(
                &format!("min {}", fmt_len(g)),
                &font(15).color(&red).pos(Pos::new(HPos::Center, VPos::Center)),
                (q.0 - root.get_base_pixel().0, q.1 - root.get_base_pixel().1),
            )?;
            let _ = li;
        }
        // side panel
        let mut keys = vec![Key::Text("Legend".into(), true)];
        keys.push(Key::Line(stator, 3, false, "stator bore".into()));
        for (li, l) in self.layers.iter().enumerate() {
            keys.push(Key::Line(fills[li % 2], 2, false, format!("pole faces: {}", l.label)));
        }
        keys.push(Key::Line(
            RGBColor(120, 120, 120),
            1,
            true,
            format!("nominal rotor (gap {})", fmt_len(d0)),
        ));
        keys.push(Key::Line(red, 3, false, "smallest gap".into()));
        keys.push(Key::Line(grey, 1, false, "constant gap, labelled (round bore)".into()));
        let mut y = legend(&side, 10, 20, &keys, 14)?;
        let mut notes = vec![Key::Text("Scale".into(), true)];
        notes.push(Key::Text(
            format!("nominal gap δ₀ = {} drawn as {:.0} %", fmt_len(d0), 100.0 * GAP_SHARE),
            false,
        ));
        notes.push(Key::Text(
            format!("of the bore radius {}; deviations", fmt_len(self.bore_radius)),
            false,
        ));
        notes.push(Key::Text(
            format!("from δ₀ magnified {:.1}× more", s * d0 / GAP_SHARE),
            false,
        ));
        notes.push(Key::Text("angles: stator frame, from +x,".into(), false));
        notes.push(Key::Text("counter-clockwise (direction of rotation)".into(), false));
        if let Some((g, p, li)) = min {
            notes.push(Key::Text("Smallest gap".into(), true));
            notes.push(Key::Text(
                format!(
                    "{} at {:.1}° ({})",
                    fmt_len(g),
                    p.angle.to_degrees().rem_euclid(360.0),
                    self.layers[li].label
                ),
                false,
            ));
            let gmax = self
                .layers
                .iter()
                .flat_map(|l| l.poles.iter())
                .map(|p| p.gap)
                .fold(f64::NEG_INFINITY, f64::max);
            notes.push(Key::Text(
                format!(
                    "largest {}; {:.1} % of δ₀ to {:.1} %",
                    fmt_len(gmax),
                    100.0 * g / d0,
                    100.0 * gmax / d0
                ),
                false,
            ));
        }
        y = legend(&side, 10, y + 14, &notes, 13)?;
        let extra: Vec<Key> = std::iter::once(Key::Text("Operating point".into(), true))
            .chain(self.notes.iter().map(|n| Key::Text(n.clone(), false)))
            .collect();
        legend(&side, 10, y + 14, &extra, 13)?;
        Ok(())
    }
}
