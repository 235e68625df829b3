//! Campbell diagram: natural frequencies over rotor speed, coloured by damping ratio, with the
//! excitation lines k × speed, their crossings with the modes (critical speeds) numbered and
//! listed, and the running (and any other) speeds marked.
//!
//! The figure takes plain data — speeds, one frequency/damping track per mode, orders,
//! crossings — so any analysis (today's grid-frequency sweep with its label tracking, or a
//! speed sweep with MAC tracking) can fill it.

use super::{
    damping_bar, damping_color, eng, font, legend, marker, nice_ceil, nice_max, spread_labels, tick, title_style,
    Figure, Key, PlotResult,
};
use plotters::coord::Shift;
use plotters::prelude::*;
use plotters::style::text_anchor::{HPos, Pos, VPos};

/// One tracked mode: frequency and damping ratio at every speed (NaN where it is absent).
#[derive(Clone, Debug)]
pub struct Track {
    pub label: String,
    pub frequency_hz: Vec<f64>,
    pub damping_ratio: Vec<f64>,
}

/// A crossing of a mode with an excitation line: a critical speed.
#[derive(Clone, Debug, serde::Serialize)]
pub struct Crossing {
    pub rpm: f64,
    pub frequency_hz: f64,
    pub order: f64,
    pub mode: String,
    pub damping_ratio: f64,
}

/// A marked speed (running, runaway …).
#[derive(Clone, Debug)]
pub struct SpeedMark {
    pub label: String,
    pub rpm: f64,
    pub dashed: bool,
}

/// The Campbell picture.
#[derive(Clone, Debug)]
pub struct Campbell {
    pub title: String,
    /// What the frequencies are (e.g. "natural frequency, stator frame").
    pub frequency_name: String,
    pub speeds_rpm: Vec<f64>,
    pub tracks: Vec<Track>,
    pub orders: Vec<f64>,
    pub crossings: Vec<Crossing>,
    pub marks: Vec<SpeedMark>,
    /// Highest frequency shown (None: from the tracks).
    pub max_frequency_hz: Option<f64>,
}

/// Crossings of every track with every order line k·n/60 between neighbouring speeds
/// (linear interpolation of f − k·n/60; a track that touches a line at a sample counts once).
pub fn crossings(speeds_rpm: &[f64], tracks: &[Track], orders: &[f64]) -> Vec<Crossing> {
    let mut out = Vec::new();
    for t in tracks {
        for &k in orders {
            let d: Vec<f64> = speeds_rpm
                .iter()
                .zip(&t.frequency_hz)
                .map(|(n, f)| f - k * n / 60.0)
                .collect();
            for i in 1..d.len() {
                let (a, b) = (d[i - 1], d[i]);
                if !(a.is_finite() && b.is_finite()) || a == b {
                    continue;
                }
                // sign change, or an exact touch at the right end (counted once there)
                if (a < 0.0 && b >= 0.0) || (a > 0.0 && b <= 0.0) {
                    let w = a / (a - b);
                    let n = speeds_rpm[i - 1] + w * (speeds_rpm[i] - speeds_rpm[i - 1]);
                    let z = t.damping_ratio[i - 1] + w * (t.damping_ratio[i] - t.damping_ratio[i - 1]);
                    out.push(Crossing {
                        rpm: n,
                        frequency_hz: k * n / 60.0,
                        order: k,
                        mode: t.label.clone(),
                        damping_ratio: z,
                    });
                }
            }
        }
    }
    out.sort_by(|a, b| a.rpm.total_cmp(&b.rpm));
    out
}

/// A mode at one speed as [`track_by_label`] sees it.
#[derive(Clone, Debug)]
pub struct Sample {
    /// Family of the mode (kind and wave number), e.g. "ring_bending n=3".
    pub family: String,
    /// "forward", "backward", or "standing"/"none" (matches either).
    pub direction: String,
    pub frequency_hz: f64,
    pub damping_ratio: f64,
}

fn dir_short(d: &str) -> &str {
    match d {
        "forward" => "FW",
        "backward" => "BW",
        _ => "",
    }
}

/// Follow the modes from speed to speed by their label: a mode continues the track of the same
/// family and a compatible whirl direction (standing/none matches either) with the nearest
/// frequency, if within 25 %; otherwise it starts a track. Labels of veering modes can swap
/// between neighbouring speeds; a tracking by mode-shape correlation (MAC) does not have that
/// weakness and fills [`Track`]s the same way.
pub fn track_by_label(points: &[Vec<Sample>]) -> Vec<Track> {
    struct Open {
        family: String,
        direction: String,
        f: Vec<f64>,
        z: Vec<f64>,
    }
    let np = points.len();
    let mut tracks: Vec<Open> = Vec::new();
    for (i, pt) in points.iter().enumerate() {
        let mut taken = vec![false; tracks.len()];
        let span = pt.iter().map(|s| s.frequency_hz.abs()).fold(0.0f64, f64::max);
        let mut order: Vec<usize> = (0..pt.len()).collect();
        order.sort_by(|a, b| pt[*a].frequency_hz.total_cmp(&pt[*b].frequency_hz));
        for k in order {
            let s = &pt[k];
            let compatible = |d: &str| {
                d == s.direction
                    || matches!(d, "standing" | "none")
                    || matches!(s.direction.as_str(), "standing" | "none")
            };
            let best = tracks
                .iter()
                .enumerate()
                .filter(|(j, t)| {
                    !taken[*j] && t.family == s.family && compatible(&t.direction) && i > 0 && t.f[i - 1].is_finite()
                })
                .map(|(j, t)| (j, (t.f[i - 1] - s.frequency_hz).abs()))
                .filter(|(_, d)| *d <= (0.25 * s.frequency_hz.abs()).max(0.02 * span))
                .min_by(|a, b| a.1.total_cmp(&b.1))
                .map(|(j, _)| j);
            let j = match best {
                Some(j) => j,
                None => {
                    tracks.push(Open {
                        family: s.family.clone(),
                        direction: s.direction.clone(),
                        f: vec![f64::NAN; np],
                        z: vec![f64::NAN; np],
                    });
                    taken.push(false);
                    tracks.len() - 1
                }
            };
            taken[j] = true;
            let t = &mut tracks[j];
            t.f[i] = s.frequency_hz;
            t.z[i] = s.damping_ratio;
            if matches!(t.direction.as_str(), "standing" | "none") {
                t.direction.clone_from(&s.direction);
            }
        }
    }
    tracks
        .into_iter()
        .map(|t| Track {
            label: format!("{} {}", t.family, dir_short(&t.direction))
                .trim_end()
                .to_string(),
            frequency_hz: t.f,
            damping_ratio: t.z,
        })
        .collect()
}

/// Top of the damping colour scale: a 1-2-2.5-5 ceiling of the 80th percentile of the
/// finite damping ratios, within [0.02, 1] (higher ratios take the top colour).
pub fn damping_scale(z: impl Iterator<Item = f64>) -> f64 {
    let mut v: Vec<f64> = z.filter(|z| z.is_finite() && *z >= 0.0).collect();
    if v.is_empty() {
        return 0.1;
    }
    v.sort_by(f64::total_cmp);
    let p80 = v[((v.len() - 1) as f64 * 0.8).round() as usize];
    nice_ceil(p80.clamp(0.02, 1.0)).min(1.0)
}

fn order_label(k: f64) -> String {
    if (k - k.round()).abs() < 1e-9 {
        format!("{}×", k.round() as i64)
    } else {
        format!("{k}×")
    }
}

impl Figure for Campbell {
    fn size(&self) -> (u32, u32) {
        (1400, 860)
    }

    fn draw<DB: DrawingBackend>(&self, root: &DrawingArea<DB, Shift>) -> PlotResult
    where
        DB::ErrorType: 'static,
    {
        root.fill(&WHITE)?;
        // `full` draws in absolute pixels (what `backend_coord` returns)
        let full = root;
        let root = root.titled(&self.title, title_style())?;
        let (main, side) = root.split_horizontally(1400 - 330);
        let n0 = self.speeds_rpm.iter().copied().fold(f64::INFINITY, f64::min);
        let n1 = self.speeds_rpm.iter().copied().fold(f64::NEG_INFINITY, f64::max);
        let (n0, n1) = if n1 > n0 { (n0, n1) } else { (n0 - 1.0, n0 + 1.0) };
        let fmax_data = self
            .tracks
            .iter()
            .flat_map(|t| t.frequency_hz.iter().copied())
            .filter(|f| f.is_finite())
            .fold(0.0f64, f64::max);
        let fmax = self
            .max_frequency_hz
            .unwrap_or_else(|| nice_max(1.03 * fmax_data.max(1e-3)));
        let zmax = damping_scale(self.tracks.iter().flat_map(|t| t.damping_ratio.iter().copied()));
        let mut chart = ChartBuilder::on(&main)
            .margin_left(10)
            .margin_top(12)
            .margin_right(170)
            .margin_bottom(5)
            .x_label_area_size(55)
            .y_label_area_size(75)
            .top_x_label_area_size(50)
            .build_cartesian_2d(n0..n1, 0.0..fmax)?
            .set_secondary_coord(n0 / 60.0..n1 / 60.0, 0.0..fmax);
        let (xs, ys, xs2) = (n1 - n0, fmax, (n1 - n0) / 60.0);
        let fx = |x: &f64| tick(*x, xs);
        let fy = |y: &f64| tick(*y, ys);
        let fx2 = |x: &f64| tick(*x, xs2);
        chart
            .configure_mesh()
            .x_label_formatter(&fx)
            .y_label_formatter(&fy)
            .x_desc("rotor speed [rpm]")
            .y_desc(format!("{} [Hz]", self.frequency_name))
            .label_style(font(15))
            .axis_desc_style(font(17))
            .light_line_style(RGBColor(235, 235, 235))
            .bold_line_style(RGBColor(215, 215, 215))
            .draw()?;
        chart
            .configure_secondary_axes()
            .x_label_formatter(&fx2)
            .x_desc("rotational frequency [Hz]")
            .label_style(font(15))
            .axis_desc_style(font(17))
            .draw()?;
        let area = chart.plotting_area().strip_coord_spec();
        // excitation lines; the labels of lines ending at the right edge are pushed apart
        // vertically (1× and 2× end close together when the modes reach far above them)
        let grey = RGBColor(110, 110, 110);
        let mut right: Vec<(f64, (i32, i32))> = Vec::new();
        for &k in &self.orders {
            let n_top = if k > 0.0 { (60.0 * fmax / k).min(n1) } else { n1 };
            let pts = [(n0, k * n0 / 60.0), (n_top, k * n_top / 60.0)];
            chart.draw_series(LineSeries::new(pts, grey.stroke_width(1)))?;
            let (px, py) = chart.backend_coord(&(n_top, k * n_top / 60.0));
            // at the top edge above the plot, or at the right end inside it
            if n_top < n1 {
                let pos = Pos::new(HPos::Center, VPos::Bottom);
                full.draw_text(&order_label(k), &font(14).color(&grey).pos(pos), (px, py - 3))?;
            } else {
                right.push((k, (px - 3, py - 3)));
            }
        }
        let want: Vec<i32> = right.iter().map(|r| r.1 .1).collect();
        let lo = chart.plotting_area().get_base_pixel().1 + 14;
        let hi = chart.backend_coord(&(n1, 0.0)).1 - 2;
        let got = spread_labels(&want, 14, lo, hi);
        for (&(k, (px, _)), y) in right.iter().zip(got) {
            let pos = Pos::new(HPos::Right, VPos::Bottom);
            full.draw_text(&order_label(k), &font(14).color(&grey).pos(pos), (px, y))?;
        }
        // marked speeds
        for m in &self.marks {
            if m.rpm < n0 || m.rpm > n1 {
                continue;
            }
            let pts = [(m.rpm, 0.0), (m.rpm, fmax)];
            if m.dashed {
                chart.draw_series(DashedLineSeries::new(pts, 10, 5, BLACK.stroke_width(1)))?;
            } else {
                chart.draw_series(LineSeries::new(pts, BLACK.stroke_width(1)))?;
            }
        }
        // mode tracks coloured by damping, samples dotted
        for t in &self.tracks {
            for i in 1..self.speeds_rpm.len() {
                let (fa, fb) = (t.frequency_hz[i - 1], t.frequency_hz[i]);
                if !(fa.is_finite() && fb.is_finite()) {
                    continue;
                }
                let z = 0.5 * (t.damping_ratio[i - 1] + t.damping_ratio[i]);
                let c = damping_color(z, zmax);
                chart.draw_series(LineSeries::new(
                    [(self.speeds_rpm[i - 1], fa), (self.speeds_rpm[i], fb)],
                    c.stroke_width(2),
                ))?;
            }
            chart.draw_series(
                self.speeds_rpm
                    .iter()
                    .zip(&t.frequency_hz)
                    .zip(&t.damping_ratio)
                    .filter(|((_, f), _)| f.is_finite() && **f <= fmax)
                    .map(|((n, f), z)| Circle::new((*n, *f), 2, damping_color(*z, zmax).filled())),
            )?;
        }
        // labels of the tracks at their last sample, pushed apart, with leader lines
        let base = chart.plotting_area().get_base_pixel();
        let (_, ph) = chart.plotting_area().dim_in_pixel();
        let ends: Vec<(usize, (i32, i32))> = self
            .tracks
            .iter()
            .enumerate()
            .filter_map(|(i, t)| {
                let k = (0..t.frequency_hz.len())
                    .rev()
                    .find(|&k| t.frequency_hz[k].is_finite())?;
                (t.frequency_hz[k] <= fmax).then(|| (i, chart.backend_coord(&(self.speeds_rpm[k], t.frequency_hz[k]))))
            })
            .collect();
        let want: Vec<i32> = ends.iter().map(|e| e.1 .1).collect();
        let got = spread_labels(&want, 14, base.1, base.1 + ph as i32);
        let xr = chart.backend_coord(&(n1, 0.0)).0 + 12;
        for ((i, (px, py)), y) in ends.iter().zip(&got) {
            full.draw(&PathElement::new(
                vec![(*px, *py), (xr, *y), (xr + 8, *y)],
                RGBColor(160, 160, 160).stroke_width(1),
            ))?;
            full.draw_text(
                &self.tracks[*i].label,
                &font(12).pos(Pos::new(HPos::Left, VPos::Center)),
                (xr + 11, *y),
            )?;
        }
        // crossings, numbered; crossings closer than a marker share one label "3,4"
        let mut groups: Vec<((i32, i32), Vec<usize>)> = Vec::new();
        for (j, c) in self.crossings.iter().enumerate() {
            if c.frequency_hz > fmax || c.rpm < n0 || c.rpm > n1 {
                continue;
            }
            let p = chart.backend_coord(&(c.rpm, c.frequency_hz));
            match groups
                .iter_mut()
                .find(|g| (g.0 .0 - p.0).abs() <= 8 && (g.0 .1 - p.1).abs() <= 8)
            {
                Some(g) => g.1.push(j),
                None => groups.push((p, vec![j])),
            }
        }
        for (k, ((px, py), js)) in groups.iter().enumerate() {
            for j in js {
                let p = chart.backend_coord(&(self.crossings[*j].rpm, self.crossings[*j].frequency_hz));
                marker(&area, 'o', (p.0 - base.0, p.1 - base.1), 7, BLACK, false)?;
            }
            let text: Vec<String> = js.iter().map(|j| (j + 1).to_string()).collect();
            // alternate above-right and below-right so neighbouring groups do not collide
            let (dy, vp) = if k % 2 == 0 { (-6, VPos::Bottom) } else { (6, VPos::Top) };
            full.draw_text(
                &text.join(","),
                &font(13).pos(Pos::new(HPos::Left, vp)),
                (px + 7, py + dy),
            )?;
        }
        // side panel: legend, damping bar, list of crossings
        let mut keys = vec![Key::Text("Legend".into(), true)];
        keys.push(Key::Line(grey, 1, false, "excitation k × speed".into()));
        keys.push(Key::Marker('o', BLACK, false, "crossing (critical speed)".into()));
        for m in &self.marks {
            keys.push(Key::Line(BLACK, 1, m.dashed, format!("{} {:.1} rpm", m.label, m.rpm)));
        }
        keys.push(Key::Marker('o', RGBColor(255, 0, 255), true, "ζ < 0: unstable".into()));
        let mut y = legend(&side, 10, 10, &keys, 14)?;
        side.draw_text(
            "damping ratio ζ [-]",
            &font(14).pos(Pos::new(HPos::Left, VPos::Top)),
            (10, y + 6),
        )?;
        y += 28;
        damping_bar(&side, (14, y), (22, 180), zmax)?;
        y += 200;
        let mut rows = vec![Key::Text("Crossings".into(), true)];
        if self.crossings.is_empty() {
            rows.push(Key::Text("none in the speed range".into(), false));
        }
        let max_rows = ((860 - 40 - y) / 19).max(1) as usize;
        for (j, c) in self.crossings.iter().enumerate().take(max_rows.saturating_sub(2)) {
            rows.push(Key::Text(
                format!(
                    "{}: {} rpm, {} {}, ζ {}",
                    j + 1,
                    eng(c.rpm),
                    order_label(c.order),
                    c.mode,
                    eng(c.damping_ratio)
                ),
                false,
            ));
        }
        if self.crossings.len() + 2 > max_rows {
            rows.push(Key::Text(
                format!("… {} more (see --json)", self.crossings.len() + 2 - max_rows),
                false,
            ));
        }
        legend(&side, 10, y, &rows, 12)?;
        Ok(())
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn crossing_of_a_flat_mode_with_the_first_order() {
        // 10 Hz mode: 1× crosses at 600 rpm, 2× at 300 rpm
        let speeds: Vec<f64> = (0..=10).map(|i| 100.0 * i as f64).collect();
        let t = Track {
            label: "m".into(),
            frequency_hz: vec![10.0; 11],
            damping_ratio: (0..=10).map(|i| 0.01 * i as f64).collect(),
        };
        let c = crossings(&speeds, &[t], &[1.0, 2.0]);
        assert_eq!(c.len(), 2);
        assert!((c[0].rpm - 300.0).abs() < 1e-9 && c[0].order == 2.0);
        assert!((c[1].rpm - 600.0).abs() < 1e-9 && (c[1].damping_ratio - 0.06).abs() < 1e-12);
    }
}
