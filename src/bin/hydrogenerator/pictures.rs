//! The commands' results turned into the figures of [`crate::plot`] (what is drawn from
//! which analysis), shared by the commands that draw the same picture.

use crate::plot::airgap::{AirGap, GapPole, PoleLayer};
use crate::plot::mode_shape::{ModeShapes, Panel, Part};
use crate::plot::orbit::fmt_len;
use hydrogenerator::analysis::modal::Mode;
use hydrogenerator::analysis::rim_modes::RimMode;
use hydrogenerator::magnetics::shapes::Edge;
use hydrogenerator::mechanics::rigid4dof::magnetic::RigidMagnetics;
use hydrogenerator::mechanics::rigid4dof::Rigid4DofParams;
use hydrogenerator::mechanics::rim::RimParams;
use hydrogenerator::mechanics::rim::{dof, RimModel};
use nalgebra::Vector4;
use num_complex::Complex64;
use std::f64::consts::PI;

/// Samples of the bore deviation over the circumference.
const BORE_SAMPLES: usize = 1440;
/// Drawn width of a pole face as a share of the pole pitch (display only).
const POLE_ARC_SHARE: f64 = 0.7;

/// Air gap of the flexible rim from its per-pole gaps `(δ_j, stator angle α_j)`
/// (`mechanics::rim::magnetic::gaps`).
pub fn rim_airgap(title: String, p: &RimParams, gaps: &[(f64, f64)], notes: Vec<String>) -> AirGap {
    let hw = POLE_ARC_SHARE * PI / p.pole_count.max(1) as f64;
    AirGap {
        title,
        bore_radius: p.stator_radius,
        nominal_gap: p.stator_radius - p.pole_face_radius,
        bore_deviation: (0..BORE_SAMPLES)
            .map(|k| p.stator_bore(2.0 * PI * k as f64 / BORE_SAMPLES as f64) - p.stator_radius)
            .collect(),
        layers: vec![PoleLayer {
            label: "rim".into(),
            poles: gaps
                .iter()
                .map(|&(g, a)| GapPole {
                    angle: a,
                    half_width: hw,
                    gap: g,
                })
                .collect(),
        }],
        notes,
    }
}

/// Air gap of the rigid 4-DOF rotor at q = (x, y, θx, θy) and rotor angle Θ, at the upper and
/// the lower pole edge: δ = δ₀ − u_x cos α − u_y sin α − Δgap(α, θ_j, edge), with the edge's
/// displacement u = (x + ξθy, y − ξθx) at its height ξ above the rotor centre (the gap of
/// `RigidMagnetics::min_gap`, evaluated at the pole centres α = Θ + 2πj/n).
pub fn rigid_airgap(title: String, mag: &RigidMagnetics, q: &Vector4<f64>, theta: f64, notes: Vec<String>) -> AirGap {
    let n = mag.geom.poles.max(1) as usize;
    let d0 = mag.geom.delta0();
    let hw = POLE_ARC_SHARE * PI / n as f64;
    let h = mag.geom.length;
    let layer = |edge: Edge, xr: f64, label: &str| {
        let xi = mag.offset + xr * h;
        let (ux, uy) = (q[0] + xi * q[3], q[1] - xi * q[2]);
        PoleLayer {
            label: label.into(),
            poles: (0..n)
                .map(|j| {
                    let th = 2.0 * PI * j as f64 / n as f64;
                    let a = theta + th;
                    GapPole {
                        angle: a,
                        half_width: hw,
                        gap: d0 - ux * a.cos() - uy * a.sin() - mag.shapes.gap_reduction(a, th, edge),
                    }
                })
                .collect(),
        }
    };
    let bore = (0..BORE_SAMPLES)
        .map(|k| {
            let a = 2.0 * PI * k as f64 / BORE_SAMPLES as f64;
            0.5 * (mag.shapes.stator_deviation(a, Edge::Upper) + mag.shapes.stator_deviation(a, Edge::Lower))
        })
        .collect::<Vec<f64>>();
    let mut notes = notes;
    if bore.iter().any(|d| *d != 0.0) {
        notes.push("bore drawn as the mean of its upper and lower edge".into());
    }
    AirGap {
        title,
        bore_radius: mag.geom.stator_radius,
        nominal_gap: d0,
        bore_deviation: bore,
        layers: vec![
            layer(Edge::Upper, 0.5, "upper edge"),
            layer(Edge::Lower, -0.5, "lower edge"),
        ],
        notes,
    }
}

/// "name value unit" notes of an operating point.
pub fn speed_note(omega: f64) -> String {
    format!(
        "speed {:.2} rpm ({:.4} Hz, {:.4} rad/s)",
        omega * 30.0 / PI,
        omega / (2.0 * PI),
        omega
    )
}

/// A length note.
pub fn len_note(name: &str, x: f64) -> String {
    format!("{name} {}", fmt_len(x))
}

/// Panels of the flexible rim's modes (rotating frame, the real part of the eigenvector scaled
/// so that the largest displacement is 15 % of the rim radius): the deformed rim through its
/// nodes (hub translation included), the poles as radial ticks from the rim to the pole face
/// turned with the section rotation, the plates from the hub, over the undeformed machine.
pub fn rim_mode_shapes(title: String, model: &RimModel, modes: &[RimMode], count: usize) -> ModeShapes {
    rim_mode_shapes_at(title, model, modes, count, 0.0)
}

/// The rim modes at the phase `phase` [rad] of their oscillation: the shape Re(ŝ e^{iφ}) (ŝ
/// normalised by its largest translation), the frames of the animated picture.
pub fn rim_mode_shapes_at(title: String, model: &RimModel, modes: &[RimMode], count: usize, phase: f64) -> ModeShapes {
    let p = &model.p;
    let rr = p.rim_radius;
    let nn = p.ring_nodes();
    let hub_r = 0.3;
    let face = p.pole_face_radius / rr;
    let amp = 0.15;
    let angle = |i: usize| 2.0 * PI * i as f64 / nn as f64;
    let at = |r: f64, t: f64, a: f64| (r * a.cos() - t * a.sin(), r * a.sin() + t * a.cos());
    let undeformed = {
        let rim: Vec<(f64, f64)> = (0..nn).map(|i| at(1.0, 0.0, angle(i))).collect();
        let hub: Vec<(f64, f64)> = (0..72).map(|k| at(hub_r, 0.0, 2.0 * PI * k as f64 / 72.0)).collect();
        let poles: Vec<[(f64, f64); 2]> = (0..p.pole_count)
            .map(|j| {
                let a = angle(p.pole_node(j));
                [at(1.0, 0.0, a), at(face, 0.0, a)]
            })
            .collect();
        vec![
            Part::Line(rim, true, 1, 1, false),
            Part::Line(hub, true, 1, 1, false),
            Part::Segments(poles, 1, 1),
        ]
    };
    let mut panels = Vec::new();
    for (k, m) in modes
        .iter()
        .enumerate()
        .filter(|(_, m)| !m.overdamped && m.kind != "rigid_body")
        .take(count)
    {
        let s = &m.shape;
        if s.len() < dof::psi(nn.saturating_sub(1)) + 1 {
            continue;
        }
        // normalise by the largest translation-like entry (hub and ring u, v)
        let idx = std::iter::once(dof::XI)
            .chain(std::iter::once(dof::ETA))
            .chain((0..nn).flat_map(|i| [dof::u(i), dof::v(i)]))
            .max_by(|a, b| s[*a].norm().total_cmp(&s[*b].norm()))
            .unwrap_or(0);
        let c = s[idx];
        if c.norm() == 0.0 {
            continue;
        }
        let rot = Complex64::from_polar(1.0, phase);
        let re = |i: usize| (s[i] / c * rot).re;
        let (hx, hy) = (amp * re(dof::XI), amp * re(dof::ETA));
        let node = |i: usize, r: f64, lever: f64| {
            let a = angle(i);
            let (x, y) = at(
                r + amp * re(dof::u(i)),
                amp * (re(dof::v(i)) + lever * re(dof::psi(i)) * rr),
                a,
            );
            (x + hx, y + hy)
        };
        let rim: Vec<(f64, f64)> = (0..nn).map(|i| node(i, 1.0, 0.0)).collect();
        let poles: Vec<[(f64, f64); 2]> = (0..p.pole_count)
            .map(|j| {
                let i = p.pole_node(j);
                [node(i, 1.0, 0.0), node(i, face, face - 1.0)]
            })
            .collect();
        let twist = amp * re(dof::TWIST) * rr;
        let hub: Vec<(f64, f64)> = (0..72)
            .map(|q| {
                let (x, y) = at(hub_r, 0.0, 2.0 * PI * q as f64 / 72.0);
                (x + hx, y + hy)
            })
            .collect();
        let plates: Vec<[(f64, f64); 2]> = p
            .plate_poles()
            .into_iter()
            .map(|j| {
                let i = p.pole_node(j);
                let a = angle(i);
                let (x, y) = at(hub_r, twist * hub_r, a);
                [(x + hx, y + hy), node(i, 1.0, 0.0)]
            })
            .collect();
        let mut parts = undeformed.clone();
        parts.push(Part::Segments(plates, 4, 1));
        parts.push(Part::Line(hub, true, 3, 2, false));
        parts.push(Part::Line(rim, true, 2, 2, false));
        parts.push(Part::Segments(poles, 3, 2));
        parts.push(Part::Dots(vec![node(p.pole_node(0), face, face - 1.0)], 0, 3));
        let dir = match m.direction.as_str() {
            "forward" => " FW",
            "backward" => " BW",
            _ => "",
        };
        panels.push(Panel {
            title: vec![
                format!(
                    "#{}  {:.2} Hz rotor, {:.2} Hz stator",
                    k + 1,
                    m.frequency_hz,
                    m.fixed_frame_frequency_hz
                ),
                format!(
                    "ζ {:.4}, {} n={}{dir}",
                    m.damping_ratio,
                    m.kind.replace('_', " "),
                    m.wave_number
                ),
            ],
            parts,
        });
    }
    ModeShapes {
        title,
        panels,
        x_range: (-1.3, 1.3),
        y_range: (-1.3, 1.3),
        axes: None,
        keys: vec![
            (1, 1, false, "undeformed".into()),
            (2, 2, false, "rim (deformed)".into()),
            (3, 2, false, "poles and hub".into()),
            (4, 1, false, "connection plates".into()),
        ],
        notes: vec![
            "rotating frame; real part of the".into(),
            format!("mode at phase {:.0}°; largest", phase.to_degrees()),
            "displacement drawn as 15 % of".into(),
            format!("the rim radius ({} m)", rr),
            "black dot: pole 1".into(),
            "FW/BW: whirl seen from the stator".into(),
        ],
        columns: 4,
    }
}

/// Two levels of the rotor axis at which a rigid rotor's whirl is drawn: their names (e.g.
/// "upper pole edge") and heights ξ [m] along the axis from the rotor's reference point.
pub struct AxisLevels {
    pub upper: (String, f64),
    pub lower: (String, f64),
}

impl AxisLevels {
    /// The upper and lower pole edges of the rigid 4-DOF machine.
    pub fn pole_edges(p: &Rigid4DofParams) -> Self {
        let h = p.pole_height;
        AxisLevels {
            upper: ("upper pole edge".into(), p.pole_offset + 0.5 * h),
            lower: ("lower pole edge".into(), p.pole_offset - 0.5 * h),
        }
    }
}

/// Panels of a rigid rotor's modes (the linearised machine's modes, rotor DOFs x, y, θx, θy
/// first): the whirl orbits of the rotor axis at two levels over one period (equal in a
/// translation, opposed in a tilt), scaled to the largest, with the axis at phase 0 joining
/// them. Only the rotor's modes (`translation`, `tilt`) are drawn, not real ones: the rotor
/// hardly moves in a journal, housing or electromechanical mode; at most `count` panels.
pub fn rigid_mode_shapes(title: String, levels: &AxisLevels, modes: &[Mode], count: usize) -> ModeShapes {
    let mut panels = Vec::new();
    for (k, m) in modes
        .iter()
        .enumerate()
        .filter(|(_, m)| !m.overdamped && (m.kind == "translation" || m.kind == "tilt"))
        .take(count)
    {
        let s = &m.shape;
        if s.len() < 4 {
            continue;
        }
        let edge = |xi: f64| (s[0] + s[3] * xi, s[1] - s[2] * xi);
        let (up, lo) = (edge(levels.upper.1), edge(levels.lower.1));
        let scale = [up.0, up.1, lo.0, lo.1].iter().map(|z| z.norm()).fold(0.0f64, f64::max);
        if scale == 0.0 {
            continue;
        }
        let orbit = |(x, y): (Complex64, Complex64)| -> Vec<(f64, f64)> {
            (0..72)
                .map(|q| {
                    let e = Complex64::from_polar(1.0 / scale, 2.0 * PI * q as f64 / 72.0);
                    ((x * e).re, (y * e).re)
                })
                .collect()
        };
        let (ou, ol) = (orbit(up), orbit(lo));
        let axis = vec![[ou[0], ol[0]]];
        panels.push(Panel {
            title: vec![
                format!("#{}  {:.3} Hz, ζ {:.4}", k + 1, m.frequency_hz, m.damping_ratio),
                format!("{}, whirl {}", m.kind, m.whirl),
            ],
            parts: vec![
                Part::Line(vec![(-1.1, 0.0), (1.1, 0.0)], false, 1, 1, false),
                Part::Line(vec![(0.0, -1.1), (0.0, 1.1)], false, 1, 1, false),
                Part::Line(ou.clone(), true, 2, 2, false),
                Part::Line(ol.clone(), true, 3, 2, true),
                Part::Segments(axis, 0, 1),
                Part::Dots(vec![ou[0]], 2, 4),
                Part::Dots(vec![ol[0]], 3, 4),
            ],
        });
    }
    ModeShapes {
        title,
        panels,
        x_range: (-1.15, 1.15),
        y_range: (-1.15, 1.15),
        axes: None,
        keys: vec![
            (2, 2, false, levels.upper.0.clone()),
            (3, 2, true, levels.lower.0.clone()),
            (0, 1, false, "axis at phase 0 (dots)".into()),
        ],
        notes: vec![
            "whirl of the rotor axis seen".into(),
            "from above, stator frame,".into(),
            "scaled to the largest orbit".into(),
            "rotor modes (translation, tilt);".into(),
            "journal, housing, swing modes in".into(),
            "the table".into(),
        ],
        columns: 4,
    }
}
