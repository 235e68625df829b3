//! `modes` and `orbit` on the time-domain model's own equations: the machine is built and
//! initialised as `simulate` builds it (`analysis::operating::Prepared`), linearised about its
//! static operating point (`analysis::linear`), and its orbit is the harmonic balance of the
//! same equations (`analysis::periodic`). A machine `simulate` refuses is refused here with
//! the same reason.

use crate::common::{num, print_csv, print_json, MachineArgs, Resolved};
use crate::pictures::{len_note, speed_note};
use crate::plot::{
    self,
    campbell::{Campbell, Crossing, SpeedMark, Track as CampbellTrack},
    orbit::{Orbit, OrbitCurve},
};
use hydrogenerator::analysis::critical::{
    campbell_over_speed, parse_range, runaway_speed_rpm, running_speed_rpm, CampbellSweep, RunawaySource, SweepRequest,
};
use hydrogenerator::analysis::linear::AnalysisError;
use hydrogenerator::analysis::operating::Prepared;
use hydrogenerator::analysis::report::{orbit_report, OrbitSample};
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

/// The machine built and initialised as `simulate` builds it.
pub fn prepared(r: &Resolved) -> Result<Prepared, String> {
    Prepared::new(&r.machine, &r.values, &r.inputs).map_err(|e: AnalysisError| e.to_string())
}

/// `orbit`: the steady periodic orbit (harmonic balance of the time-domain equations): the
/// text summary, `--csv` (one row per rotor angle), `--json`, `--plot` (rotor centre and the
/// journals in their bearings, with the clearance circles).
pub fn orbit(
    r: &Resolved,
    m: &MachineArgs,
    harmonics: usize,
    points: usize,
    airgap_plot: Option<&std::path::Path>,
) -> Result<(), String> {
    if let Some(path) = airgap_plot {
        return Err(format!(
            "--airgap-plot {}: not drawn for a machine on tilting-pad bearings (its orbit is the harmonic balance of the time-domain equations, reported as the rotor centre and the journals); the air gap along the orbit is `min_air_gap_m` of --json, the `airgap_min [m]` column of --csv",
            path.display()
        ));
    }
    let mut p = prepared(r)?;
    let o = orbit_report(&mut p, harmonics, points).map_err(|e| e.to_string())?;
    if let Some(path) = &m.plot {
        let mut notes = vec![
            speed_note(o.speed_rad_s),
            format!("unbalance force {:.4e} N", o.unbalance_force_n),
            len_note("forward radius", o.forward_radius_m),
            len_note("backward radius", o.backward_radius_m),
            format!("{} harmonics of the rotation", o.harmonics),
        ];
        if o.min_air_gap_m.is_finite() && o.min_air_gap_m > 0.0 {
            notes.push(len_note("min air gap", o.min_air_gap_m));
        }
        let curve = |label: &str, f: &dyn Fn(&OrbitSample) -> (f64, f64)| OrbitCurve {
            label: label.into(),
            points: o.samples.iter().map(f).collect(),
        };
        let fig = Orbit {
            title: format!(
                "Steady unbalance orbit — {} ({}, harmonic balance on tilting pads)",
                r.machine.name, o.model
            ),
            curves: vec![
                curve("rotor centre", &|s| (s.x, s.y)),
                curve("upper bearing journal", &|s| (s.upper[0], s.upper[1])),
                curve("lower bearing journal", &|s| (s.lower[0], s.lower[1])),
            ],
            circles: crate::orbit::clearance_circles(r),
            notes,
            closed: true,
            start_label: "rotor angle Θ = 0".into(),
        };
        plot::save(path, &fig)?;
    }
    if m.csv {
        let header: Vec<String> = [
            "rotor_angle [rad]",
            "x [m]",
            "y [m]",
            "upper_x [m]",
            "upper_y [m]",
            "lower_x [m]",
            "lower_y [m]",
            "bearing_upper_eccentricity [-]",
            "bearing_lower_eccentricity [-]",
            "airgap_min [m]",
            "bearing_force [N]",
        ]
        .iter()
        .map(|s| s.to_string())
        .collect();
        let rows: Vec<Vec<String>> = o
            .samples
            .iter()
            .map(|s| {
                [
                    s.rotor_angle,
                    s.x,
                    s.y,
                    s.upper[0],
                    s.upper[1],
                    s.lower[0],
                    s.lower[1],
                    s.bearing_upper_eccentricity,
                    s.bearing_lower_eccentricity,
                    s.airgap_min,
                    s.bearing_force,
                ]
                .iter()
                .map(|x| num(*x))
                .collect()
            })
            .collect();
        print_csv(&header, &rows);
        return Ok(());
    }
    if m.json {
        let mut v = serde_json::to_value(&o).map_err(|e| e.to_string())?;
        // `samples` as on every model ([rotor angle, x, y]); the journals and loads per sample
        // in `orbit_samples`
        v["machine_model"] = v["model"].clone();
        v["orbit_samples"] = v["samples"].take();
        v["samples"] = serde_json::json!(o.samples.iter().map(|s| [s.rotor_angle, s.x, s.y]).collect::<Vec<_>>());
        v["frame"] = serde_json::json!(
            "rotor centre from the bearing centre, stator frame; samples [rotor angle, x, y]; orbit_samples with the journals in their bearings"
        );
        print_json(&v);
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
    m: &MachineArgs,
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
    // --runaway-rpm overrides the machine's rotor.runaway_speed (0: assumed from the running speed)
    let runaway = match runaway_rpm {
        Some(n) => Some((n, RunawaySource::Option)),
        None => runaway_speed_rpm(
            r.values.0.get("rotor.runaway_speed").copied(),
            running_speed_rpm(&mut p),
        ),
    };
    let req = SweepRequest {
        speeds_rpm: speeds,
        orders: orders.to_vec(),
        tracks,
        runaway_speed_rpm: runaway,
    };
    let c = campbell_over_speed(&mut p, &req).map_err(|e| e.to_string())?;
    if let Some(path) = &m.plot {
        plot::save(path, &campbell_figure(r, &c))?;
    }
    if m.csv {
        print_csv(&campbell_csv_header(), &campbell_csv_rows(&c));
        return Ok(());
    }
    if m.json {
        let mut v = serde_json::to_value(&c).map_err(|e| e.to_string())?;
        v["machine"] = serde_json::json!(r.machine.name);
        v["model"] = serde_json::json!(r.machine.model.id());
        v["machine_model"] = serde_json::json!(r.machine.model.id());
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
    match (c.runaway_speed_rpm, c.runaway_speed_source) {
        (Some(n), Some(src)) => println!(
            "runaway speed {n:.2} rpm ({})",
            match src {
                RunawaySource::Option => "--runaway-rpm",
                RunawaySource::Parameter => "rotor.runaway_speed",
                RunawaySource::Assumed => "rotor.runaway_speed = 0: assumed 2 x the running speed, a Francis unit",
            }
        ),
        _ => println!("no runaway speed (the machine has no rotor.runaway_speed; --runaway-rpm gives one)"),
    }
    println!("critical speeds (excitation line k·N/60 crossing a mode) and separation margins, API 617/684:");
    println!(
        "{:>10} {:>6} {:>10} {:>9} {:>8} {:>6} {:>8} {:>8} {:>10} {:>5}  mode",
        "N [rpm]", "order", "f [Hz]", "zeta", "AF", "side", "SM req", "SM run", "SM runaway", "pass"
    );
    for k in &c.critical_speeds {
        println!(
            "{:10.2} {:>6} {:10.4} {:9.5} {:8.2} {:>6} {:7.1}% {:7.1}% {:>10} {:>5}  {}{}",
            k.rpm,
            k.order,
            k.frequency_hz,
            k.damping_ratio,
            k.amplification_factor,
            k.side,
            100.0 * k.required_separation_margin,
            100.0 * k.separation_margin_running,
            k.separation_margin_runaway
                .map_or("-".to_string(), |m| format!("{:.1}%", 100.0 * m)),
            if k.separation_margin_passes { "yes" } else { "NO" },
            k.mode,
            match (k.critically_damped, k.below_runaway) {
                (true, true) => " (critically damped; crossed in a runaway)",
                (true, false) => " (critically damped)",
                (false, true) => " (crossed in a runaway)",
                _ => "",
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

/// The analyses still on their own linear matrices (`campbell` over `f_grid` on linear bearings
/// and on the test rig) model linear bearings only: they refuse a machine on
/// tilting pads, and a machine that `simulate` refuses, with its reason.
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

/// The Campbell picture of a speed sweep: anal's MAC-tracked modes (stator frame), the
/// excitation orders of the sweep and its critical speeds, the running (and runaway) speed.
fn campbell_figure(r: &Resolved, c: &CampbellSweep) -> Campbell {
    let tracks = c
        .tracks
        .iter()
        .map(|t| CampbellTrack {
            label: t.label.clone(),
            frequency_hz: t
                .points
                .iter()
                .map(|p| p.as_ref().map_or(f64::NAN, |p| p.frequency_hz))
                .collect(),
            damping_ratio: t
                .points
                .iter()
                .map(|p| p.as_ref().map_or(f64::NAN, |p| p.damping_ratio))
                .collect(),
        })
        .collect();
    let crossings = c
        .critical_speeds
        .iter()
        .map(|k| Crossing {
            rpm: k.rpm,
            frequency_hz: k.frequency_hz,
            order: k.order,
            mode: k.mode.clone(),
            damping_ratio: k.damping_ratio,
        })
        .collect();
    let mut marks = vec![SpeedMark {
        label: format!("running speed (f_grid {} Hz)", r.inputs.f_grid),
        rpm: c.running_speed_rpm,
        dashed: false,
    }];
    if let Some(n) = c.runaway_speed_rpm {
        marks.push(SpeedMark {
            label: "runaway speed".into(),
            rpm: n,
            dashed: true,
        });
    }
    Campbell {
        title: format!(
            "Campbell diagram over rotor speed — {} ({}), modes tracked by MAC",
            r.machine.name,
            r.machine.model.id()
        ),
        frequency_name: "natural frequency, stator frame".into(),
        speeds_rpm: c.speeds_rpm.clone(),
        tracks,
        orders: c.orders.clone(),
        crossings,
        marks,
        max_frequency_hz: None,
    }
}

/// Header of the speed sweep's CSV: one row per speed and track.
fn campbell_csv_header() -> Vec<String> {
    [
        "speed [rpm]",
        "track",
        "frequency_hz [Hz]",
        "natural_frequency_hz [Hz]",
        "damping_ratio [-]",
        "kind",
        "whirl",
        "wave_number [-]",
        "mac [-]",
        "unstable",
    ]
    .iter()
    .map(|s| s.to_string())
    .collect()
}

fn campbell_csv_rows(c: &CampbellSweep) -> Vec<Vec<String>> {
    let mut rows = Vec::new();
    for (i, n) in c.speeds_rpm.iter().enumerate() {
        for t in &c.tracks {
            if let Some(Some(p)) = t.points.get(i) {
                rows.push(vec![
                    num(*n),
                    t.label.clone(),
                    num(p.frequency_hz),
                    num(p.natural_frequency_hz),
                    num(p.damping_ratio),
                    p.kind.clone(),
                    p.whirl.clone(),
                    p.wave_number.map_or(String::new(), |w| w.to_string()),
                    num(p.mac),
                    p.unstable.to_string(),
                ]);
            }
        }
    }
    rows
}
