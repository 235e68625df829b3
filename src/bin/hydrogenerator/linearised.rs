//! `modes` and `orbit` on the time-domain model's own equations: the machine is built and
//! initialised as `simulate` builds it (`analysis::operating::Prepared`), linearised about its
//! static operating point (`analysis::linear`), and its orbit is the harmonic balance of the
//! same equations (`analysis::periodic`). A machine `simulate` refuses is refused here with
//! the same reason.

use crate::common::{print_json, Resolved};
use hydrogenerator::analysis::critical::{campbell_over_speed, parse_range, SweepRequest};
use hydrogenerator::analysis::linear::AnalysisError;
use hydrogenerator::analysis::operating::{About, Prepared};
use hydrogenerator::analysis::report::{modes_report, orbit_report};
use hydrogenerator::machine::ModelKind;

/// Parameters that the machine's bearing law does not read: the linear bearing coefficients
/// of a machine on tilting pads.
pub fn unused_bearing_parameters(r: &Resolved, sets: &[String]) -> Vec<String> {
    let tilting = match r.machine.model {
        ModelKind::TiltingPadRig => true,
        _ => r.values.0.get("bearing.model").copied().unwrap_or(0.0) != 0.0,
    };
    if !tilting {
        return Vec::new();
    }
    let linear = [
        "bearing.k",
        "bearing.c",
        "bearing.k_a",
        "bearing.k_b",
        "bearing.c_a",
        "bearing.c_b",
    ];
    sets.iter()
        .filter_map(|kv| kv.split_once('=').map(|(k, _)| k.trim().to_string()))
        .filter(|k| linear.contains(&k.as_str()))
        .collect()
}

/// Warn (stderr) about `--set` of parameters the machine's bearing law does not use.
pub fn warn_unused(r: &Resolved, sets: &[String]) {
    for k in unused_bearing_parameters(r, sets) {
        eprintln!(
            "hydrogenerator: warning: --set {k} is unused: this machine runs on tilting-pad bearings (bearing.model = tilting_pad), whose films give the bearing forces"
        );
    }
}

fn prepared(r: &Resolved) -> Result<Prepared, String> {
    Prepared::new(&r.machine, &r.values, &r.inputs).map_err(|e: AnalysisError| e.to_string())
}

/// `modes`: the modes of the linearisation about the static point (or the running orbit).
pub fn modes(r: &Resolved, json: bool, max_modes: usize, about: About) -> Result<(), String> {
    let mut p = prepared(r)?;
    let mut rep = modes_report(&mut p, about).map_err(|e| e.to_string())?;
    rep.modes.truncate(max_modes);
    if json {
        print_json(&serde_json::to_value(&rep).map_err(|e| e.to_string())?);
        return Ok(());
    }
    println!(
        "machine {} ({}), f_grid = {} Hz, speed = {:.4} rad/s ({:.2} rpm), excitation = {}; linearised about the {} operating point; frequencies in the {} frame",
        rep.machine,
        rep.model,
        rep.f_grid,
        rep.speed_rad_s,
        rep.speed_rpm,
        rep.excitation,
        rep.operating_point.about,
        if rep.model == "flexible_rim" { "rotating (hub)" } else { "stator" }
    );
    for n in &rep.notices {
        println!("note: {n}");
    }
    println!(
        "{:>12} {:>12} {:>10}  {:<17} {:>3} {:<9} {:>12} note",
        "f_d [Hz]", "f_n [Hz]", "zeta", "kind", "n", "whirl", "stator [Hz]"
    );
    for m in &rep.modes {
        let note = if m.unstable {
            "UNSTABLE"
        } else if m.kind == "rigid_body" {
            "rigid body (numerically zero eigenvalue)"
        } else if m.neutral {
            "neutral (undamped)"
        } else if m.overdamped {
            "overdamped (real eigenvalue)"
        } else {
            ""
        };
        println!(
            "{:12.5} {:12.5} {:10.5}  {:<17} {:>3} {:<9} {:12.5} {note}",
            m.frequency_hz,
            m.natural_frequency_hz,
            m.damping_ratio,
            m.kind,
            m.wave_number.map_or("-".into(), |n| n.to_string()),
            m.whirl,
            m.fixed_frame_frequency_hz
        );
    }
    Ok(())
}

/// `orbit`: the steady periodic orbit (harmonic balance of the time-domain equations).
pub fn orbit(r: &Resolved, json: bool, harmonics: usize, points: usize) -> Result<(), String> {
    let mut p = prepared(r)?;
    let o = orbit_report(&mut p, harmonics, points).map_err(|e| e.to_string())?;
    if json {
        print_json(&serde_json::to_value(&o).map_err(|e| e.to_string())?);
        return Ok(());
    }
    println!(
        "machine {} ({}), speed {:.4} rad/s ({:.2} rpm), unbalance force {:.5e} N; periodic orbit in {} harmonics ({} iterations)",
        o.machine, o.model, o.speed_rad_s, o.speed_rpm, o.unbalance_force_n, o.harmonics, o.iterations
    );
    println!(
        "rotor centre: forward radius {:.6e} m (phase {:+.5} rad), backward radius {:.6e} m, radius {:.6e} … {:.6e} m, mean ({:.6e}, {:.6e}) m",
        o.forward_radius_m, o.forward_phase_rad, o.backward_radius_m, o.min_radius_m, o.max_radius_m, o.mean_x_m, o.mean_y_m
    );
    println!(
        "max bearing force {:.5e} N, min air gap {:.6e} m, max eccentricity ratio upper {:.5} lower {:.5}",
        o.max_bearing_force_n, o.min_air_gap_m, o.max_bearing_upper_eccentricity, o.max_bearing_lower_eccentricity
    );
    Ok(())
}

/// `campbell --speed-rpm FROM:TO:N`: modes over rotor speed, tracked by MAC, and the critical
/// speeds of the excitation orders.
pub fn campbell(
    r: &Resolved,
    json: bool,
    range: &str,
    orders: &[f64],
    tracks: usize,
    runaway_rpm: Option<f64>,
) -> Result<(), String> {
    let speeds = parse_range(range).map_err(|e| format!("--speed-rpm {e}"))?;
    if let Some(n) = runaway_rpm {
        if !(n.is_finite() && n > 0.0) {
            return Err(format!("--runaway-rpm {n}: must be a finite speed > 0"));
        }
    }
    let mut p = prepared(r)?;
    let req = SweepRequest {
        speeds_rpm: speeds,
        orders: orders.to_vec(),
        tracks,
        runaway_speed_rpm: runaway_rpm,
    };
    let c = campbell_over_speed(&mut p, &req).map_err(|e| e.to_string())?;
    if json {
        let mut v = serde_json::to_value(&c).map_err(|e| e.to_string())?;
        v["machine"] = serde_json::json!(r.machine.name);
        v["model"] = serde_json::json!(r.machine.model.id());
        v["frame"] = serde_json::json!("frequencies seen from the stator");
        print_json(&v);
        return Ok(());
    }
    println!(
        "machine {} ({}): Campbell over {} speeds {:.1} … {:.1} rpm, running speed {:.2} rpm; frequencies seen from the stator",
        r.machine.name,
        r.machine.model.id(),
        c.speeds_rpm.len(),
        c.speeds_rpm[0],
        c.speeds_rpm[c.speeds_rpm.len() - 1],
        c.running_speed_rpm
    );
    for g in &c.refused {
        println!("refused at {:.2} rpm: {}", g.rpm, g.reason);
    }
    println!("critical speeds (excitation line k·N/60 crossing a mode):");
    println!(
        "{:>10} {:>6} {:>10} {:>9} {:>7} {:>9}  mode",
        "N [rpm]", "order", "f [Hz]", "zeta", "AF", "SM run"
    );
    for k in &c.critical_speeds {
        println!(
            "{:10.2} {:>6} {:10.4} {:9.5} {:7.2} {:8.1}%  {}{}",
            k.rpm,
            k.order,
            k.frequency_hz,
            k.damping_ratio,
            k.amplification_factor,
            100.0 * k.separation_margin_running,
            k.mode,
            if k.critically_damped {
                " (critically damped)"
            } else {
                ""
            }
        );
    }
    println!("tracks (stator-frame frequency [Hz] at each speed):");
    print!("{:>10}", "N [rpm]");
    for t in &c.tracks {
        print!(" {:>24}", t.label);
    }
    println!();
    for (i, n) in c.speeds_rpm.iter().enumerate() {
        print!("{n:10.2}");
        for t in &c.tracks {
            match &t.points[i] {
                Some(pt) => print!(" {:>24.5}", pt.frequency_hz),
                None => print!(" {:>24}", "-"),
            }
        }
        println!();
    }
    Ok(())
}

/// The analyses still on their own linear matrices (`frf`, `harmonic`, `campbell` over
/// `f_grid`) model linear bearings only: they refuse a machine on tilting pads, and a machine
/// that `simulate` refuses, with its reason.
pub fn linear_matrices_guard(r: &Resolved, what: &str) -> Result<(), String> {
    let tilting =
        r.machine.model == ModelKind::TiltingPadRig || r.values.0.get("bearing.model").copied().unwrap_or(0.0) != 0.0;
    if tilting {
        return Err(format!(
            "{what}: this machine runs on tilting-pad bearings, which {what} does not model (it uses linear bearing matrices); use `modes`, `orbit` or `campbell --speed-rpm`, which linearise the time-domain equations"
        ));
    }
    prepared(r).map(|_| ())
}
