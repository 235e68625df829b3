//! Pictures of the analyses (`--plot FILE.svg|FILE.png`), drawn with `plotters`.
//!
//! Every picture is a [`Figure`]: plain data (speeds, frequencies, orbits, gaps …) built by the
//! command from the analysis results, and a `draw` that renders it on any plotters backend. The
//! same figure gives an SVG (text kept as text) or a PNG (text rasterised from the embedded
//! DejaVu Sans subset in `font/`, so no system font or fontconfig is needed). The plotting
//! crate lives only in this binary: the library and the FMU's shared object do not link it.
//!
//! Conventions of all pictures: axes carry their quantity and unit, legends and labels sit in
//! their own panels beside the plot (they never cover data), speeds are given in rpm and Hz
//! where both are read.

pub mod airgap;
pub mod campbell;
pub mod lines;
pub mod mode_shape;
pub mod orbit;

use plotters::coord::Shift;
use plotters::element::DashedPathElement;
use plotters::prelude::*;
use plotters::style::text_anchor::{HPos, Pos, VPos};
use std::path::Path;

/// Error of a drawing step (the backends' errors boxed).
pub type PlotError = Box<dyn std::error::Error>;
/// Result of a drawing step.
pub type PlotResult = Result<(), PlotError>;

/// The embedded font (see `font/LICENSE.txt`).
static FONT: &[u8] = include_bytes!("font/DejaVuSans-subset.ttf");
/// Font family name every text style uses.
pub const FAMILY: &str = "sans-serif";

/// A picture: its size in pixels and how to draw it.
pub trait Figure {
    fn size(&self) -> (u32, u32) {
        (1200, 800)
    }
    fn draw<DB: DrawingBackend>(&self, root: &DrawingArea<DB, Shift>) -> PlotResult
    where
        DB::ErrorType: 'static;
}

fn register_font() {
    static ONCE: std::sync::Once = std::sync::Once::new();
    ONCE.call_once(|| {
        // The embedded file is a valid TrueType font (a test renders a PNG with text).
        let _ = plotters::style::register_font(FAMILY, FontStyle::Normal, FONT);
        let _ = plotters::style::register_font(FAMILY, FontStyle::Bold, FONT);
    });
}

/// Image format chosen by the file name.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum Format {
    Svg,
    Png,
}

impl Format {
    pub fn of(path: &Path) -> Result<Format, String> {
        match path
            .extension()
            .and_then(|e| e.to_str())
            .map(str::to_ascii_lowercase)
            .as_deref()
        {
            Some("svg") => Ok(Format::Svg),
            Some("png") => Ok(Format::Png),
            _ => Err(format!(
                "--plot {}: the file name must end in .svg or .png",
                path.display()
            )),
        }
    }
}

/// Write `fig` to `path` (SVG or PNG by the extension).
pub fn save(path: &Path, fig: &impl Figure) -> Result<(), String> {
    register_font();
    let fmt = Format::of(path)?;
    let size = fig.size();
    let ctx = |e: PlotError| format!("--plot {}: {e}", path.display());
    match fmt {
        Format::Svg => {
            let root = SVGBackend::new(path, size).into_drawing_area();
            fig.draw(&root).map_err(ctx)?;
            root.present().map_err(|e| ctx(e.into()))?;
        }
        Format::Png => {
            let root = BitMapBackend::new(path, size).into_drawing_area();
            fig.draw(&root).map_err(ctx)?;
            root.present().map_err(|e| ctx(e.into()))?;
        }
    }
    Ok(())
}

/// Write `frames` as one animated SVG that shows them in turn, `period` [s] for all, repeating
/// (SMIL `<animate>` of each frame's visibility, discrete: browsers play it, a viewer without
/// SMIL shows the first frame).
pub fn save_animated_svg(path: &Path, frames: &[impl Figure], period: f64) -> Result<(), String> {
    register_font();
    if Format::of(path)? != Format::Svg {
        return Err(format!("--animate {}: an animation is written as .svg", path.display()));
    }
    let Some(first) = frames.first() else {
        return Err("--animate: no frames".into());
    };
    let size = first.size();
    let n = frames.len();
    let mut out = format!(
        "<svg width=\"{w}\" height=\"{h}\" viewBox=\"0 0 {w} {h}\" xmlns=\"http://www.w3.org/2000/svg\">\n",
        w = size.0,
        h = size.1
    );
    for (k, fig) in frames.iter().enumerate() {
        let mut s = String::new();
        {
            let root = SVGBackend::with_string(&mut s, size).into_drawing_area();
            fig.draw(&root)
                .map_err(|e| format!("--animate {}: {e}", path.display()))?;
            root.present()
                .map_err(|e| format!("--animate {}: {e}", path.display()))?;
        }
        // the frame's content without its own <svg> element
        let body = s
            .split_once('>')
            .and_then(|(_, rest)| rest.rsplit_once("</svg>"))
            .map_or("", |(b, _)| b);
        let (a, b) = (k as f64 / n as f64, (k + 1) as f64 / n as f64);
        let (values, times) = match (k, k + 1 == n) {
            (0, true) => ("visible".to_string(), "0".to_string()),
            (0, false) => ("visible;hidden".to_string(), format!("0;{b:.6}")),
            (_, true) => ("hidden;visible".to_string(), format!("0;{a:.6}")),
            _ => ("hidden;visible;hidden".to_string(), format!("0;{a:.6};{b:.6}")),
        };
        let _ = std::fmt::Write::write_fmt(
            &mut out,
            format_args!(
                "<g visibility=\"{}\"><animate attributeName=\"visibility\" values=\"{values}\" keyTimes=\"{times}\" calcMode=\"discrete\" dur=\"{period}s\" repeatCount=\"indefinite\"/>{body}</g>\n",
                if k == 0 { "visible" } else { "hidden" }
            ),
        );
    }
    out.push_str("</svg>\n");
    std::fs::write(path, out).map_err(|e| format!("--animate {}: {e}", path.display()))
}

/// Text style of the given size.
pub fn font(size: u32) -> TextStyle<'static> {
    (FAMILY, size).into_font().color(&BLACK)
}

/// Title above a picture.
pub fn title_style() -> TextStyle<'static> {
    (FAMILY, 22).into_font().color(&BLACK)
}

/// Colours of categorical series (colour-blind friendly, Okabe–Ito).
pub const PALETTE: [RGBColor; 8] = [
    RGBColor(0, 114, 178),
    RGBColor(213, 94, 0),
    RGBColor(0, 158, 115),
    RGBColor(204, 121, 167),
    RGBColor(230, 159, 0),
    RGBColor(86, 180, 233),
    RGBColor(120, 120, 120),
    RGBColor(0, 0, 0),
];

/// Colour `i` of [`PALETTE`] (cycling).
pub fn palette(i: usize) -> RGBColor {
    PALETTE[i % PALETTE.len()]
}

/// Colour of a damping ratio on the scale [0, `zmax`]: dark red (no damping) through orange,
/// green and blue to violet (well damped); magenta for negative damping (unstable).
pub fn damping_color(zeta: f64, zmax: f64) -> RGBColor {
    const ANCHORS: [(f64, [f64; 3]); 5] = [
        (0.0, [165.0, 0.0, 38.0]),
        (0.25, [244.0, 109.0, 67.0]),
        (0.5, [60.0, 160.0, 70.0]),
        (0.75, [40.0, 110.0, 200.0]),
        (1.0, [90.0, 40.0, 140.0]),
    ];
    if !zeta.is_finite() {
        return RGBColor(128, 128, 128);
    }
    if zeta < 0.0 {
        return RGBColor(255, 0, 255);
    }
    let t = (zeta / zmax.max(1e-12)).clamp(0.0, 1.0);
    let k = ANCHORS
        .iter()
        .position(|a| a.0 >= t)
        .unwrap_or(ANCHORS.len() - 1)
        .max(1);
    let (t0, c0) = ANCHORS[k - 1];
    let (t1, c1) = ANCHORS[k];
    let w = if t1 > t0 { (t - t0) / (t1 - t0) } else { 0.0 };
    let ch = |i: usize| (c0[i] + w * (c1[i] - c0[i])).round().clamp(0.0, 255.0) as u8;
    RGBColor(ch(0), ch(1), ch(2))
}

/// Smallest of 1, 2, 2.5, 5 × 10^k not below `x` (> 0).
pub fn nice_ceil(x: f64) -> f64 {
    if !x.is_finite() || x <= 0.0 {
        return 1.0;
    }
    let p = 10f64.powf(x.log10().floor());
    for m in [1.0, 2.0, 2.5, 5.0, 10.0] {
        if m * p >= x * (1.0 - 1e-12) {
            return m * p;
        }
    }
    10.0 * p
}

/// Axis end for data up to `x` (> 0): a multiple of a 1-2-2.5-5 step of about a sixth of `x`.
pub fn nice_max(x: f64) -> f64 {
    if !x.is_finite() || x <= 0.0 {
        return 1.0;
    }
    let step = nice_ceil(x / 6.0);
    step * (x / step * (1.0 - 1e-12)).ceil()
}

/// Tick label: the shortest of a few fixed formats that shows `x` to within a thousandth of
/// the axis `span`.
pub fn tick(x: f64, span: f64) -> String {
    for d in 0..6 {
        let s = format!("{x:.d$}");
        if let Ok(y) = s.parse::<f64>() {
            if (y - x).abs() <= 1e-3 * span.abs().max(1e-300) {
                return if s == "-0" { "0".into() } else { s };
            }
        }
    }
    format!("{x:.3e}")
}

/// Engineering number: three significant digits, exponent form outside [1e-3, 1e5).
pub fn eng(x: f64) -> String {
    let a = x.abs();
    if x == 0.0 {
        "0".into()
    } else if !(1e-3..1e5).contains(&a) {
        format!("{x:.2e}")
    } else if a >= 100.0 {
        format!("{x:.0}")
    } else if a >= 10.0 {
        format!("{x:.1}")
    } else if a >= 1.0 {
        format!("{x:.2}")
    } else {
        format!("{x:.3}")
    }
}

/// One row of a side legend.
pub enum Key {
    /// A line of colour, width, dashed or not.
    Line(RGBColor, u32, bool, String),
    /// A marker: 'o' circle, 'x' cross, 's' square, 'd' diamond (filled when the bool is true).
    Marker(char, RGBColor, bool, String),
    /// Plain text (a heading when the bool is true).
    Text(String, bool),
}

/// Draw a marker of `shape` centred at pixel `c` with half-size `r`.
pub fn marker<DB: DrawingBackend>(
    area: &DrawingArea<DB, Shift>,
    shape: char,
    c: (i32, i32),
    r: i32,
    color: RGBColor,
    filled: bool,
) -> PlotResult
where
    DB::ErrorType: 'static,
{
    let style = if filled { color.filled() } else { color.stroke_width(2) };
    match shape {
        'x' => {
            area.draw(&PathElement::new(
                vec![(c.0 - r, c.1 - r), (c.0 + r, c.1 + r)],
                color.stroke_width(2),
            ))?;
            area.draw(&PathElement::new(
                vec![(c.0 - r, c.1 + r), (c.0 + r, c.1 - r)],
                color.stroke_width(2),
            ))?;
        }
        's' => area.draw(&Rectangle::new([(c.0 - r, c.1 - r), (c.0 + r, c.1 + r)], style))?,
        'd' => {
            let pts = vec![
                (c.0, c.1 - r - 1),
                (c.0 + r + 1, c.1),
                (c.0, c.1 + r + 1),
                (c.0 - r - 1, c.1),
            ];
            if filled {
                area.draw(&Polygon::new(pts, style))?;
            } else {
                let mut p = pts.clone();
                p.push(pts[0]);
                area.draw(&PathElement::new(p, style))?;
            }
        }
        _ => area.draw(&Circle::new(c, r, style))?,
    }
    Ok(())
}

/// Draw the rows of a legend from the top-left pixel `(x, y)` downwards; returns the y below.
pub fn legend<DB: DrawingBackend>(
    area: &DrawingArea<DB, Shift>,
    x: i32,
    y: i32,
    keys: &[Key],
    size: u32,
) -> Result<i32, PlotError>
where
    DB::ErrorType: 'static,
{
    let row = (size as f64 * 1.45).round() as i32;
    let mut y = y;
    for k in keys {
        let mid = y + row / 2;
        match k {
            Key::Line(c, w, dashed, label) => {
                if *dashed {
                    area.draw(&DashedPathElement::new(
                        vec![(x, mid), (x + 28, mid)],
                        5,
                        3,
                        c.stroke_width(*w),
                    ))?;
                } else {
                    area.draw(&PathElement::new(vec![(x, mid), (x + 28, mid)], c.stroke_width(*w)))?;
                }
                area.draw_text(
                    label,
                    &font(size).pos(Pos::new(HPos::Left, VPos::Center)),
                    (x + 36, mid),
                )?;
            }
            Key::Marker(s, c, filled, label) => {
                marker(area, *s, (x + 14, mid), 5, *c, *filled)?;
                area.draw_text(
                    label,
                    &font(size).pos(Pos::new(HPos::Left, VPos::Center)),
                    (x + 36, mid),
                )?;
            }
            Key::Text(t, heading) => {
                let st = if *heading {
                    (FAMILY, size + 1).into_font().style(FontStyle::Bold).color(&BLACK)
                } else {
                    font(size)
                };
                area.draw_text(t, &st.pos(Pos::new(HPos::Left, VPos::Center)), (x, mid))?;
            }
        }
        y += row;
    }
    Ok(y)
}

/// Vertical colour bar of the damping scale [0, zmax] in `area` (pixel box `x0..x0+w`,
/// `y0..y1`), labelled at the side.
pub fn damping_bar<DB: DrawingBackend>(
    area: &DrawingArea<DB, Shift>,
    (x0, y0): (i32, i32),
    (w, h): (i32, i32),
    zmax: f64,
) -> PlotResult
where
    DB::ErrorType: 'static,
{
    let n = h.max(1);
    for i in 0..n {
        let z = zmax * (n - 1 - i) as f64 / (n - 1).max(1) as f64;
        area.draw(&Rectangle::new(
            [(x0, y0 + i), (x0 + w, y0 + i + 1)],
            damping_color(z, zmax).filled(),
        ))?;
    }
    area.draw(&Rectangle::new([(x0, y0), (x0 + w, y0 + h)], BLACK.stroke_width(1)))?;
    for k in 0..=4 {
        let z = zmax * k as f64 / 4.0;
        let y = y0 + h - (h as f64 * k as f64 / 4.0).round() as i32;
        area.draw(&PathElement::new(
            vec![(x0 + w, y), (x0 + w + 4, y)],
            BLACK.stroke_width(1),
        ))?;
        let label = if k == 4 { format!("≥ {}", eng(z)) } else { eng(z) };
        area.draw_text(
            &label,
            &font(13).pos(Pos::new(HPos::Left, VPos::Center)),
            (x0 + w + 7, y),
        )?;
    }
    Ok(())
}

/// Lay out labels at wanted pixel heights `want` (sorted or not) in `[lo, hi]` with at least
/// `gap` pixels between them; returns the heights in the input order (a simple push-apart).
pub fn spread_labels(want: &[i32], gap: i32, lo: i32, hi: i32) -> Vec<i32> {
    let mut idx: Vec<usize> = (0..want.len()).collect();
    idx.sort_by_key(|&i| want[i]);
    let mut pos: Vec<i32> = idx.iter().map(|&i| want[i].clamp(lo, hi)).collect();
    for k in 1..pos.len() {
        if pos[k] < pos[k - 1] + gap {
            pos[k] = pos[k - 1] + gap;
        }
    }
    // pushed past the bottom: shift back up, keeping the spacing
    if let Some(&last) = pos.last() {
        if last > hi {
            let over = last - hi;
            for p in pos.iter_mut() {
                *p -= over;
            }
            for k in (0..pos.len().saturating_sub(1)).rev() {
                if pos[k] > pos[k + 1] - gap {
                    pos[k] = pos[k + 1] - gap;
                }
            }
        }
    }
    let mut out = vec![0; want.len()];
    for (k, &i) in idx.iter().enumerate() {
        out[i] = pos[k];
    }
    out
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn nice_ceilings() {
        assert_eq!(nice_ceil(0.17), 0.2);
        assert_eq!(nice_ceil(3.0), 5.0);
        assert_eq!(nice_ceil(1.0), 1.0);
        assert_eq!(nice_ceil(260.0), 500.0);
        assert_eq!(nice_max(368.0), 400.0);
        assert_eq!(nice_max(20.0), 20.0);
        assert_eq!(tick(50.0, 250.0), "50");
        assert_eq!(tick(0.25, 1.0), "0.25");
    }

    #[test]
    fn damping_colours_run_from_red_to_violet() {
        assert_eq!(damping_color(0.0, 0.2), RGBColor(165, 0, 38));
        assert_eq!(damping_color(0.2, 0.2), RGBColor(90, 40, 140));
        assert_eq!(damping_color(-0.01, 0.2), RGBColor(255, 0, 255));
    }

    #[test]
    fn labels_are_pushed_apart_within_bounds() {
        let p = spread_labels(&[100, 101, 102, 300], 10, 0, 400);
        assert_eq!(p, vec![100, 110, 120, 300]);
        let q = spread_labels(&[395, 396, 397], 10, 0, 400);
        assert_eq!(q, vec![380, 390, 400]);
    }
}
