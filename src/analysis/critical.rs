//! Campbell diagram over rotor speed and critical speeds, on the time-domain model's own
//! equations.
//!
//! # Sweep
//! At every rotor speed N of the sweep the machine is initialised as `simulate` initialises
//! it at that speed (a grid-synchronous machine through `f_grid = N n / 120`, `n` poles; the
//! rig through its drive, [`crate::sim::equations::Equations::impose_speed`]), linearised about
//! its static operating point ([`super::operating`]) and its modes computed
//! ([`super::modal`]). A speed at which the machine is refused (e.g. tilting pads at standstill,
//! which carry no film) is reported with the reason and leaves a gap in the tracks.
//!
//! # Tracking by eigenvector continuity
//! Modes are followed from speed to speed by the modal assurance criterion of their
//! eigenvectors (q, y) [AB03],
//!
//! MAC(φ_a, φ_b) = |φ_aᴴ φ_b|² / ((φ_aᴴ φ_a)(φ_bᴴ φ_b)),
//!
//! the pairs of a track's last shape and the next speed's modes assigned greedily in
//! descending MAC (each mode to at most one track) when MAC ≥ [`MAC_MIN`]. Labels thus stay with
//! the mode through veering, where the frequency order and the energy class (`kind`) swap. The
//! sweep is tracked from the highest speed down: there gyroscopic and speed-dependent terms
//! split the forward and backward whirl of each pair, whose eigenvectors are then distinct
//! (x ± i y), while at standstill the pair is degenerate and its eigenvectors arbitrary
//! combinations. A track's label is its kind, whirl and wave number at the tracked speed
//! nearest the running speed (where `modes` names it so).
//!
//! # Critical speeds
//! An excitation of order k (k per revolution, seen from the stator: 1× unbalance, 2×,
//! pole passing …) resonates with a mode where its line f = k N / 60 crosses the mode's
//! stator-frame frequency. A crossing is found between neighbouring speeds of a track where
//! f_mode − k N/60 changes sign, and located by linear interpolation (error O(ΔN²) of the
//! curvature of the track); the mode's damping ratio and frequency are interpolated there.
//!
//! # Separation margin
//! Against a speed N_op (the running speed, the runaway speed) the separation margin of a
//! critical speed N_c is SM = |N_c − N_op| / N_op [API684]; the amplification factor of its
//! mode is AF = 1/(2ζ) (the half-power estimate for light damping, [API684]). The required
//! margin from the running speed ([API617], Chapter 1 §2.6.2.10, explained in [API684]):
//!
//! - AF < 2.5: critically damped, no margin required;
//! - a critical speed below the running speed: SM_req = min(17 (1 − 1/(AF − 1.5)), 16) %;
//! - above it: SM_req = min(10 + 17 (1 − 1/(AF − 1.5)), 26) %.
//!
//! API 617 writes the rule for a machine with a speed range (below its minimum speed, above
//! its maximum continuous speed); a synchronous generator runs at one speed, which is both.
//! A critical speed passes when its margin from the running speed is at least SM_req. The
//! standard has no rule for the runaway speed, a transient: its margin is reported, and a
//! critical speed between the running and the runaway speed is flagged (the unit passes
//! through it when it runs away).
//!
//! # Runaway speed
//! `rotor.runaway_speed` [rad/s] of the machine, or, when it is 0 (the default),
//! [`RUNAWAY_RATIO`] times the running speed: the Francis unit's 2× ([USBR20]: 200–220 % of
//! normal speed; [TI-BM4406]: 1.5–2×), an assumption that Kaplan and bulb units (2.5–3×,
//! [USBR20], [ASME61]) should replace by their value.

use super::linear::AnalysisError;
use super::modal::Mode;
use super::operating::Prepared;
use crate::limits;
use crate::sim::equations::SpeedSource;
use num_complex::Complex64;
use serde::Serialize;
use std::f64::consts::PI;

/// Smallest MAC with which a mode continues a track.
pub const MAC_MIN: f64 = 0.5;

/// Amplification factor below which a resonance is critically damped [API684].
pub const AF_CRITICALLY_DAMPED: f64 = 2.5;

/// Runaway speed over the running speed when the machine gives none (`rotor.runaway_speed`
/// = 0): a Francis unit's ([USBR20]: 200–220 %; [TI-BM4406]: 1.5–2×), module doc.
pub const RUNAWAY_RATIO: f64 = 2.0;

/// The runaway speed [rpm] of a machine whose `rotor.runaway_speed` is `runaway_rad_s` (None:
/// the machine has no such parameter, e.g. the test rig) running at `running_rpm`: the
/// parameter when it is > 0, else [`RUNAWAY_RATIO`] times a running speed > 0 (module doc).
pub fn runaway_speed_rpm(runaway_rad_s: Option<f64>, running_rpm: f64) -> Option<(f64, RunawaySource)> {
    match runaway_rad_s {
        Some(w) if w > 0.0 => Some((w * 30.0 / PI, RunawaySource::Parameter)),
        Some(_) if running_rpm > 0.0 => Some((RUNAWAY_RATIO * running_rpm, RunawaySource::Assumed)),
        _ => None,
    }
}

/// Where the runaway speed of a sweep comes from.
#[derive(Clone, Copy, Debug, PartialEq, Eq, Serialize)]
#[serde(rename_all = "snake_case")]
pub enum RunawaySource {
    /// `campbell --runaway-rpm`.
    Option,
    /// The machine's `rotor.runaway_speed`.
    Parameter,
    /// `rotor.runaway_speed` = 0: [`RUNAWAY_RATIO`] times the running speed.
    Assumed,
}

/// Required separation margin (a fraction) of a critical speed whose mode has the
/// amplification factor `af`, below (`above` = false) or above the running speed ([API617]
/// Chapter 1 §2.6.2.10, module doc): 0 for AF < 2.5, else
/// min(0.17 (1 − 1/(AF − 1.5)), 0.16) below and min(0.10 + 0.17 (1 − 1/(AF − 1.5)), 0.26)
/// above. An undamped mode (AF = ∞) needs the caps. NaN for a NaN AF.
pub fn required_separation_margin(af: f64, above: bool) -> f64 {
    if af.is_nan() {
        return f64::NAN;
    }
    if af < AF_CRITICALLY_DAMPED {
        return 0.0;
    }
    let r = 0.17 * (1.0 - 1.0 / (af - 1.5));
    if above {
        (0.10 + r).min(0.26)
    } else {
        r.min(0.16)
    }
}

/// MAC of two complex shapes (module doc).
pub fn mac(a: &nalgebra::DVector<Complex64>, b: &nalgebra::DVector<Complex64>) -> f64 {
    let ab = a.dotc(b).norm_sqr();
    let aa = a.dotc(a).re;
    let bb = b.dotc(b).re;
    if aa > 0.0 && bb > 0.0 {
        (ab / (aa * bb)).clamp(0.0, 1.0)
    } else {
        0.0
    }
}

/// One point of a track.
#[derive(Clone, Debug, Serialize)]
pub struct TrackPoint {
    pub rpm: f64,
    /// Frequency seen from the stator [Hz] (what the excitation lines are compared with).
    pub frequency_hz: f64,
    pub natural_frequency_hz: f64,
    pub damping_ratio: f64,
    /// The mode's class and whirl at this speed (the label stays the track's).
    pub kind: String,
    pub whirl: String,
    #[serde(skip_serializing_if = "Option::is_none")]
    pub wave_number: Option<usize>,
    pub unstable: bool,
    /// MAC with the track's shape at the neighbouring (higher) speed; 1 at the first point.
    pub mac: f64,
}

/// One mode followed over the speeds.
#[derive(Clone, Debug, Serialize)]
pub struct Track {
    /// Kind, whirl (and wave number) at the tracked speed nearest the running speed, numbered
    /// when repeated.
    pub label: String,
    /// One entry per speed of the sweep (`null`: the mode was not found at that speed).
    pub points: Vec<Option<TrackPoint>>,
}

/// A crossing of an excitation line with a track.
#[derive(Clone, Debug, Serialize)]
pub struct CriticalSpeed {
    pub rpm: f64,
    /// Excitation order k (per revolution).
    pub order: f64,
    /// The track's label.
    pub mode: String,
    pub frequency_hz: f64,
    pub damping_ratio: f64,
    /// AF = 1/(2ζ).
    pub amplification_factor: f64,
    /// |N_c − N_run| / N_run.
    pub separation_margin_running: f64,
    /// |N_c − N_runaway| / N_runaway, when a runaway speed is given.
    #[serde(skip_serializing_if = "Option::is_none")]
    pub separation_margin_runaway: Option<f64>,
    /// AF < 2.5: critically damped, no margin needed.
    pub critically_damped: bool,
    /// `below` or `above` the running speed.
    pub side: &'static str,
    /// Required margin from the running speed ([`required_separation_margin`]).
    pub required_separation_margin: f64,
    /// The margin from the running speed is at least the required one.
    pub separation_margin_passes: bool,
    /// Above the running speed and below the runaway speed: passed through when the unit runs
    /// away.
    pub below_runaway: bool,
}

/// A speed at which the machine was refused.
#[derive(Clone, Debug, Serialize)]
pub struct Gap {
    pub rpm: f64,
    pub reason: String,
}

/// The Campbell diagram over rotor speed.
#[derive(Clone, Debug, Serialize)]
pub struct CampbellSweep {
    pub speeds_rpm: Vec<f64>,
    pub orders: Vec<f64>,
    pub running_speed_rpm: f64,
    #[serde(skip_serializing_if = "Option::is_none")]
    pub runaway_speed_rpm: Option<f64>,
    /// Where the runaway speed comes from.
    #[serde(skip_serializing_if = "Option::is_none")]
    pub runaway_speed_source: Option<RunawaySource>,
    pub tracks: Vec<Track>,
    pub critical_speeds: Vec<CriticalSpeed>,
    pub refused: Vec<Gap>,
}

/// What a sweep is asked for.
#[derive(Clone, Debug)]
pub struct SweepRequest {
    pub speeds_rpm: Vec<f64>,
    pub orders: Vec<f64>,
    /// Tracks started at the highest speed: the lowest modes by natural frequency.
    pub tracks: usize,
    /// The runaway speed [rpm] and where it comes from (None: no runaway margins).
    pub runaway_speed_rpm: Option<(f64, RunawaySource)>,
}

/// Modes that can carry a track: oscillating (damped, neutral or unstable), not rigid-body.
fn candidates(ms: Vec<Mode>) -> Vec<Mode> {
    ms.into_iter()
        .filter(|m| !m.overdamped && m.kind != "rigid_body" && m.frequency_hz > 0.0)
        .collect()
}

/// Set the machine's speed to `rpm` and return its modes at its static point.
fn modes_at(prep: &mut Prepared, rpm: f64) -> Result<Vec<Mode>, AnalysisError> {
    let omega = rpm * PI / 30.0;
    match prep.equations().speed_source() {
        SpeedSource::Grid { poles } => {
            let mut inputs = prep.inputs;
            inputs.f_grid = omega * poles as f64 / (4.0 * PI);
            prep.reinitialize(&inputs)?;
        }
        SpeedSource::Imposed => {
            prep.equations()
                .impose_speed(omega)
                .map_err(|e| AnalysisError::Refused(e.to_string()))?;
        }
    }
    let l = prep.linearise(super::operating::About::Static)?;
    prep.modes_of(&l)
}

/// The running speed [rpm] of a prepared machine (its inputs' `f_grid`, or the rig's drive).
pub fn running_speed_rpm(prep: &mut Prepared) -> f64 {
    prep.equations().reference_speed() * 30.0 / PI
}

/// Campbell diagram and critical speeds (module doc).
pub fn campbell_over_speed(prep: &mut Prepared, req: &SweepRequest) -> Result<CampbellSweep, AnalysisError> {
    let ns = req.speeds_rpm.len();
    if !(2..=limits::CAMPBELL_MAX_SPEEDS).contains(&ns) {
        return Err(AnalysisError::Input(format!(
            "a Campbell sweep needs 2 to {} speeds (limits::CAMPBELL_MAX_SPEEDS), got {ns}",
            limits::CAMPBELL_MAX_SPEEDS
        )));
    }
    if req.speeds_rpm.iter().any(|n| !(n.is_finite() && *n >= 0.0)) || req.speeds_rpm.windows(2).any(|w| w[1] <= w[0]) {
        return Err(AnalysisError::Input(
            "the sweep's speeds must be finite, >= 0 and increasing".into(),
        ));
    }
    if req.orders.iter().any(|k| !(k.is_finite() && *k > 0.0)) {
        return Err(AnalysisError::Input("excitation orders must be finite and > 0".into()));
    }
    let running = running_speed_rpm(prep);
    let runaway = req.runaway_speed_rpm.map(|r| r.0);
    let inputs0 = prep.inputs;
    let mut refused = Vec::new();
    let mut at: Vec<Option<Vec<Mode>>> = Vec::with_capacity(ns);
    for &rpm in &req.speeds_rpm {
        match modes_at(prep, rpm) {
            Ok(ms) => at.push(Some(candidates(ms))),
            Err(e) => {
                refused.push(Gap {
                    rpm,
                    reason: e.to_string(),
                });
                at.push(None);
            }
        }
    }
    // back to the machine's own operating point
    let _ = prep.reinitialize(&inputs0);
    let tracks = track(&req.speeds_rpm, &at, req.tracks, running);
    let mut critical_speeds = Vec::new();
    for t in &tracks {
        for &k in &req.orders {
            for (i, w) in t.points.windows(2).enumerate() {
                let (Some(a), Some(b)) = (&w[0], &w[1]) else { continue };
                let ga = a.frequency_hz - k * a.rpm / 60.0;
                let gb = b.frequency_hz - k * b.rpm / 60.0;
                // a sign change (a touch at the upper end counts once, with the next interval)
                if !(ga > 0.0 && gb <= 0.0 || ga < 0.0 && gb >= 0.0) {
                    continue;
                }
                let s = ga / (ga - gb);
                let lerp = |x: f64, y: f64| x + s * (y - x);
                let rpm = lerp(req.speeds_rpm[i], req.speeds_rpm[i + 1]);
                let zeta = lerp(a.damping_ratio, b.damping_ratio);
                let af = if zeta > super::eigen::NEUTRAL_RATIO {
                    1.0 / (2.0 * zeta)
                } else {
                    f64::INFINITY
                };
                let above = rpm > running;
                let margin = if running > 0.0 {
                    (rpm - running).abs() / running
                } else {
                    f64::NAN
                };
                let required = required_separation_margin(af, above);
                critical_speeds.push(CriticalSpeed {
                    rpm,
                    order: k,
                    mode: t.label.clone(),
                    frequency_hz: k * rpm / 60.0,
                    damping_ratio: zeta,
                    amplification_factor: af,
                    separation_margin_running: margin,
                    separation_margin_runaway: runaway.map(|r| (rpm - r).abs() / r),
                    critically_damped: af < AF_CRITICALLY_DAMPED,
                    side: if above { "above" } else { "below" },
                    required_separation_margin: required,
                    separation_margin_passes: margin >= required,
                    below_runaway: above && runaway.is_some_and(|r| rpm < r),
                });
            }
        }
    }
    critical_speeds.sort_by(|a, b| a.rpm.total_cmp(&b.rpm));
    Ok(CampbellSweep {
        speeds_rpm: req.speeds_rpm.clone(),
        orders: req.orders.clone(),
        running_speed_rpm: running,
        runaway_speed_rpm: runaway,
        runaway_speed_source: req.runaway_speed_rpm.map(|r| r.1),
        tracks,
        critical_speeds,
        refused,
    })
}

fn point_of(m: &Mode, rpm: f64, mac: f64) -> TrackPoint {
    TrackPoint {
        rpm,
        frequency_hz: m.fixed_frame_frequency_hz,
        natural_frequency_hz: m.natural_frequency_hz,
        damping_ratio: m.damping_ratio,
        kind: m.kind.clone(),
        whirl: m.whirl.clone(),
        wave_number: m.wave_number,
        unstable: m.unstable,
        mac,
    }
}

/// Follow the modes from the highest speed down by MAC (module doc).
pub fn track(speeds: &[f64], at: &[Option<Vec<Mode>>], count: usize, running_rpm: f64) -> Vec<Track> {
    let ns = speeds.len();
    let Some(top) = (0..ns).rev().find(|&i| at[i].as_ref().is_some_and(|m| !m.is_empty())) else {
        return Vec::new();
    };
    let start = at[top].as_ref().expect("found");
    let mut tracks: Vec<Track> = Vec::new();
    let mut shapes = Vec::new();
    for m in start.iter().take(count) {
        let mut points = vec![None; ns];
        points[top] = Some(point_of(m, speeds[top], 1.0));
        tracks.push(Track {
            label: String::new(),
            points,
        });
        shapes.push(m.shape.clone());
    }
    for i in (0..top).rev() {
        let Some(ms) = &at[i] else { continue };
        // all pairs (track, mode) by descending MAC, assigned greedily
        let mut pairs: Vec<(f64, usize, usize)> = Vec::new();
        for (t, s) in shapes.iter().enumerate() {
            for (j, m) in ms.iter().enumerate() {
                if s.len() == m.shape.len() {
                    pairs.push((mac(s, &m.shape), t, j));
                }
            }
        }
        pairs.sort_by(|a, b| b.0.total_cmp(&a.0));
        let mut used_t = vec![false; shapes.len()];
        let mut used_m = vec![false; ms.len()];
        for (v, t, j) in pairs {
            if v < MAC_MIN {
                break;
            }
            if used_t[t] || used_m[j] {
                continue;
            }
            used_t[t] = true;
            used_m[j] = true;
            tracks[t].points[i] = Some(point_of(&ms[j], speeds[i], v));
            shapes[t] = ms[j].shape.clone();
        }
    }
    label(&mut tracks, speeds, running_rpm);
    tracks
}

/// Name each track by its class and whirl (none when `none`) at the tracked speed nearest the
/// running speed (what `modes` reports there), numbered when repeated.
fn label(tracks: &mut [Track], speeds: &[f64], running_rpm: f64) {
    let mut names: Vec<String> = Vec::new();
    for t in tracks.iter_mut() {
        let near = t
            .points
            .iter()
            .enumerate()
            .filter_map(|(i, p)| p.as_ref().map(|p| (i, p)))
            .min_by(|a, b| {
                (speeds[a.0] - running_rpm)
                    .abs()
                    .total_cmp(&(speeds[b.0] - running_rpm).abs())
            });
        let mut name = near.map_or_else(
            || "mode".to_string(),
            |(_, p)| {
                // no whirl word for a mode without one (`none`: a swing of the rotor lead, a
                // winding's mode)
                let mut n = if p.whirl == "none" {
                    p.kind.clone()
                } else {
                    format!("{} {}", p.kind, p.whirl)
                };
                if let Some(w) = p.wave_number {
                    n.push_str(&format!(" n={w}"));
                }
                n
            },
        );
        let same = names.iter().filter(|x| **x == name).count();
        names.push(name.clone());
        if same > 0 {
            name = format!("{name} #{}", same + 1);
        }
        t.label = name;
    }
}

/// `FROM:TO:N` → N evenly spaced speeds, ends included.
pub fn parse_range(s: &str) -> Result<Vec<f64>, String> {
    let parts: Vec<&str> = s.split(':').collect();
    let bad = || format!("'{s}': expected FROM:TO:N (e.g. 0:400:81)");
    if parts.len() != 3 {
        return Err(bad());
    }
    let from: f64 = parts[0].trim().parse().map_err(|_| bad())?;
    let to: f64 = parts[1].trim().parse().map_err(|_| bad())?;
    let n: usize = parts[2].trim().parse().map_err(|_| bad())?;
    if !(from.is_finite() && to.is_finite() && to > from && n >= 2) {
        return Err(format!("'{s}': needs FROM < TO and N >= 2"));
    }
    if n > limits::CAMPBELL_MAX_SPEEDS {
        return Err(format!(
            "'{s}': at most {} speeds (limits::CAMPBELL_MAX_SPEEDS)",
            limits::CAMPBELL_MAX_SPEEDS
        ));
    }
    Ok((0..n).map(|i| from + (to - from) * i as f64 / (n - 1) as f64).collect())
}

#[cfg(test)]
mod tests {
    use super::*;
    use nalgebra::DVector;

    #[test]
    fn mac_separates_forward_and_backward_whirl() {
        let f = DVector::from_vec(vec![Complex64::new(1.0, 0.0), Complex64::new(0.0, 1.0)]);
        let b = DVector::from_vec(vec![Complex64::new(1.0, 0.0), Complex64::new(0.0, -1.0)]);
        assert!(mac(&f, &b) < 1e-15);
        let scaled = f.map(|z| z * Complex64::from_polar(3.0, 0.7));
        assert!((mac(&f, &scaled) - 1.0).abs() < 1e-14);
    }

    #[test]
    fn required_margin_follows_the_api_rule() {
        // hand-computed: 17 (1 − 1/(AF − 1.5)) % below, 10 % more above, capped at 16 / 26 %
        let close = |a: f64, b: f64| (a - b).abs() < 1e-12;
        assert_eq!(required_separation_margin(2.4, false), 0.0);
        assert_eq!(required_separation_margin(2.4, true), 0.0);
        // AF = 2.5: 1/(AF − 1.5) = 1, nothing below, the 10 % above
        assert!(close(required_separation_margin(2.5, false), 0.0));
        assert!(close(required_separation_margin(2.5, true), 0.10));
        // AF = 3: 17 (1 − 1/1.5) = 5.6667 %
        assert!(close(required_separation_margin(3.0, false), 0.17 / 3.0));
        assert!(close(required_separation_margin(3.0, true), 0.10 + 0.17 / 3.0));
        // AF = 5: 17 (1 − 1/3.5) = 12.1429 %
        assert!(close(required_separation_margin(5.0, false), 0.17 * 2.5 / 3.5));
        assert!((required_separation_margin(5.0, true) - 0.221_428_571_428_571_4).abs() < 1e-12);
        // AF = 10: 17 (1 − 1/8.5) = 15.0 %, 25.0 % above
        assert!(close(required_separation_margin(10.0, false), 0.15));
        assert!(close(required_separation_margin(10.0, true), 0.25));
        // AF = 20: 16.08 % and 26.08 % capped
        assert!(close(required_separation_margin(20.0, false), 0.16));
        assert!(close(required_separation_margin(20.0, true), 0.26));
        assert!(close(required_separation_margin(f64::INFINITY, false), 0.16));
        assert!(close(required_separation_margin(f64::INFINITY, true), 0.26));
        assert!(required_separation_margin(f64::NAN, true).is_nan());
    }

    #[test]
    fn runaway_speed_from_the_parameter_or_the_ratio() {
        let (r, s) = runaway_speed_rpm(Some(20.0 * PI), 115.4).unwrap();
        assert!((r - 600.0).abs() < 1e-9 && s == RunawaySource::Parameter);
        let (r, s) = runaway_speed_rpm(Some(0.0), 115.4).unwrap();
        assert!((r - 230.8).abs() < 1e-9 && s == RunawaySource::Assumed);
        assert!(runaway_speed_rpm(Some(0.0), 0.0).is_none());
        assert!(runaway_speed_rpm(None, 115.4).is_none());
    }

    #[test]
    fn ranges() {
        assert_eq!(parse_range("0:400:5").unwrap(), vec![0.0, 100.0, 200.0, 300.0, 400.0]);
        assert!(parse_range("0:400").is_err() && parse_range("4:1:3").is_err() && parse_range("0:1:1").is_err());
        assert!(parse_range("0:1:99999999").is_err());
    }
}
