//! `hydrogenerator campbell`: modes over a range of grid frequencies, or over rotor speed
//! (`--speed-rpm`) with the critical speeds (`analysis::critical`). Over grid frequency a
//! machine on linear bearings takes its model's own matrices; on tilting pads the time-domain
//! equations linearised at each grid frequency (as `modes` takes them).

use crate::common::{num, print_csv, print_json, print_table, MachineArgs, Resolved};
use crate::mode_table;
use crate::modes::rim_table;
use crate::plot::{
    self,
    campbell::{crossings, track_by_label, Campbell, Sample, SpeedMark},
};
use hydrogenerator::analysis::campbell::rim_campbell;
use hydrogenerator::analysis::rigid4dof::classified_modes;
use hydrogenerator::analysis::rim_modes::RimMode;
use hydrogenerator::machine::ModelKind;
use hydrogenerator::mechanics::rigid4dof::Rigid4DofParams;
use hydrogenerator::mechanics::rim::{RimModel, RimParams};

#[derive(clap::Args, Debug)]
pub struct Args {
    #[command(flatten)]
    pub m: MachineArgs,
    /// Lowest grid frequency [Hz].
    #[arg(long, default_value_t = 0.0)]
    pub from: f64,
    /// Highest grid frequency [Hz].
    #[arg(long, default_value_t = 50.0)]
    pub to: f64,
    /// Number of grid frequencies (evenly spaced, ends included).
    #[arg(long, default_value_t = 6)]
    pub points: usize,
    /// List at most this many modes per point (lowest natural frequencies).
    #[arg(long, default_value_t = 20)]
    pub max_modes: usize,
    /// Sweep rotor speed instead of grid frequency: FROM:TO:N [rpm] (e.g. 0:400:81), on the
    /// time-domain model's equations with modes tracked by MAC and critical speeds reported.
    #[arg(long = "speed-rpm", value_name = "FROM:TO:N")]
    pub speed_rpm: Option<String>,
    /// Excitation orders (per revolution) of a speed sweep, e.g. 1,2,52.
    #[arg(long, value_delimiter = ',', default_value = "1,2")]
    pub orders: Vec<f64>,
    /// Runaway speed [rpm] for the separation margins of a speed sweep.
    #[arg(long = "runaway-rpm", value_name = "RPM")]
    pub runaway_rpm: Option<f64>,
}

/// Header of the Campbell CSV: the operating point, then the mode columns.
fn csv_header() -> Vec<String> {
    ["f_grid [Hz]", "speed [rad/s]", "speed [rpm]"]
        .iter()
        .map(|s| s.to_string())
        .chain(mode_table::header())
        .collect()
}

fn rim_sample(m: &RimMode) -> Sample {
    Sample {
        family: format!("{} n={}", m.kind.replace('_', " "), m.wave_number),
        direction: m.direction.clone(),
        frequency_hz: m.fixed_frame_frequency_hz,
        damping_ratio: m.damping_ratio,
    }
}

/// Draw the Campbell diagram of the sampled modes (speeds in rad/s), with the 1x and 2x
/// excitation lines and the pole-passing order, and the machine's running speed.
fn plot_campbell(
    path: &std::path::Path,
    r: &Resolved,
    speeds: &[f64],
    samples: &[Vec<Sample>],
    running: f64,
    what: &str,
) -> Result<(), String> {
    let rpm = |w: f64| w * 30.0 / std::f64::consts::PI;
    let speeds_rpm: Vec<f64> = speeds.iter().map(|w| rpm(*w)).collect();
    let tracks = track_by_label(samples);
    let mut orders = vec![1.0, 2.0];
    if let Some(n) = r.values.0.get("pole.count") {
        orders.push(*n);
    }
    let crossings = crossings(&speeds_rpm, &tracks, &orders);
    let fig = Campbell {
        title: format!("Campbell diagram — {} ({})", r.machine.name, r.machine.model.id()),
        frequency_name: what.into(),
        speeds_rpm,
        tracks,
        orders,
        crossings,
        marks: vec![SpeedMark {
            label: format!("running speed (f_grid {} Hz)", r.inputs.f_grid),
            rpm: rpm(running),
            dashed: false,
        }],
        max_frequency_hz: None,
    };
    plot::save(path, &fig)
}

pub fn run(a: &Args) -> Result<(), String> {
    let r = a.m.resolve()?;
    if let Some(range) = &a.speed_rpm {
        crate::linearised::warn_unused(&r, &a.m.sets);
        return crate::linearised::campbell(&r, &a.m, range, &a.orders, a.max_modes, a.runaway_rpm);
    }
    let tilting = r.values.0.get("bearing.model").copied().unwrap_or(0.0) != 0.0;
    if r.machine.model != ModelKind::TiltingPadRig && tilting {
        if a.points == 0 || a.to.is_nan() || a.from.is_nan() || a.to < a.from || a.from < 0.0 {
            return Err("campbell: need --points >= 1 and 0 <= --from <= --to".into());
        }
        crate::linearised::warn_unused(&r, &a.m.sets);
        return linearised_grid_sweep(a, &r);
    }
    crate::linearised::linear_matrices_guard(&r, "campbell")?;
    if a.points == 0 || a.to.is_nan() || a.from.is_nan() || a.to < a.from || a.from < 0.0 {
        return Err("campbell: need --points >= 1 and 0 <= --from <= --to".into());
    }
    let fs = grid_frequencies(a);
    match r.machine.model {
        ModelKind::FlexibleRim => {
            let p = RimParams::from_values(&r.values)
                .map_err(|e| e.to_string())?
                .with_shapes(&r.machine.shapes);
            let model = RimModel::new(p);
            let mut pts = rim_campbell(&model, &fs, r.inputs.excitation).map_err(|e| e.to_string())?;
            for pt in &mut pts {
                pt.modes.truncate(a.max_modes);
            }
            if let Some(path) = &a.m.plot {
                let samples = pts
                    .iter()
                    .map(|pt| {
                        pt.modes
                            .iter()
                            .filter(|m| !m.overdamped && m.kind != "rigid_body")
                            .map(rim_sample)
                            .collect()
                    })
                    .collect::<Vec<_>>();
                let speeds: Vec<f64> = pts.iter().map(|p| p.speed_rad_s).collect();
                let running = RimParams::from_values(&r.values)
                    .map_err(|e| e.to_string())?
                    .speed(r.inputs.f_grid);
                plot_campbell(path, &r, &speeds, &samples, running, "natural frequency, stator frame")?;
            }
            if a.m.csv {
                let rows: Vec<Vec<String>> = pts
                    .iter()
                    .flat_map(|pt| {
                        mode_table::rim_rows(&pt.modes)
                            .into_iter()
                            .map(|row| at_point(pt.f_grid, pt.speed_rad_s, row))
                    })
                    .collect();
                print_csv(&csv_header(), &rows);
            } else if a.m.json {
                print_json(&serde_json::json!({
                    "machine": r.machine.name,
                    "model": r.machine.model.id(),
                    "machine_model": r.machine.model.id(),
                    "excitation": r.inputs.excitation,
                    "frame": "rotating (frequency_hz); fixed_frame_frequency_hz as seen from the stator",
                    "points": pts,
                }));
            } else {
                for pt in &pts {
                    println!("f_grid = {} Hz, speed = {:.4} rad/s", pt.f_grid, pt.speed_rad_s);
                    rim_table(&pt.modes);
                }
            }
        }
        ModelKind::TiltingPadRig => {
            return Err("campbell: not available for the tilting-pad rig (nonlinear bearings)".into())
        }
        ModelKind::Rigid4Dof => {
            let p = Rigid4DofParams::from_values(&r.values).map_err(|e| e.to_string())?;
            let mut pts = Vec::new();
            let (mut speeds, mut samples) = (Vec::new(), Vec::new());
            let mut rows: Vec<Vec<String>> = Vec::new();
            for &f in &fs {
                let omega = p.speed(f);
                let ms = classified_modes(&p, omega, r.inputs.excitation).ok_or("singular mass matrix")?;
                speeds.push(omega);
                samples.push(
                    ms.iter()
                        .filter(|m| !m.mode.overdamped)
                        .map(|m| Sample {
                            family: m.kind.to_string(),
                            direction: m.whirl.to_string(),
                            frequency_hz: m.mode.frequency_hz,
                            damping_ratio: m.mode.damping_ratio,
                        })
                        .collect(),
                );
                rows.extend(
                    mode_table::rigid_rows(&ms)
                        .into_iter()
                        .map(|row| at_point(f, omega, row)),
                );
                pts.push(serde_json::json!({"f_grid": f, "speed_rad_s": omega, "modes": mode_table::rigid_json(&ms)}));
            }
            if let Some(path) = &a.m.plot {
                plot_campbell(
                    path,
                    &r,
                    &speeds,
                    &samples,
                    p.speed(r.inputs.f_grid),
                    "natural frequency, fixed frame",
                )?;
            }
            if a.m.csv {
                print_csv(&csv_header(), &rows);
            } else if a.m.json {
                print_json(&serde_json::json!({
                    "machine": r.machine.name,
                    "model": r.machine.model.id(),
                    "machine_model": r.machine.model.id(),
                    "excitation": r.inputs.excitation,
                    "frame": "fixed (stator)",
                    "points": pts,
                }));
            } else {
                let mut h = csv_header();
                h.retain(|c| {
                    !c.starts_with("eigenvalue")
                        && !c.starts_with("fixed_frame")
                        && !c.starts_with("wave")
                        && !c.starts_with("speed [rad")
                });
                let keep = |row: &Vec<String>| -> Vec<String> {
                    row.iter()
                        .enumerate()
                        .filter(|(i, _)| ![1, 6, 7, 9, 11].contains(i))
                        .map(|(_, c)| c.parse::<f64>().map_or_else(|_| c.clone(), |x| format!("{x:.5}")))
                        .collect()
                };
                println!(
                    "machine {} ({}), excitation {}",
                    r.machine.name,
                    r.machine.model.id(),
                    r.inputs.excitation
                );
                print_table(&h, &rows.iter().map(keep).collect::<Vec<_>>());
            }
        }
    }
    Ok(())
}

/// A mode row of the sweep's table behind its point: f_grid [Hz], speed [rad/s] and [rpm].
fn at_point(f_grid: f64, omega: f64, row: Vec<String>) -> Vec<String> {
    [num(f_grid), num(omega), num(omega * 30.0 / std::f64::consts::PI)]
        .into_iter()
        .chain(row)
        .collect()
}

/// Grid frequencies of the sweep (evenly spaced, ends included).
fn grid_frequencies(a: &Args) -> Vec<f64> {
    (0..a.points)
        .map(|i| {
            if a.points == 1 {
                a.from
            } else {
                a.from + (a.to - a.from) * i as f64 / (a.points - 1) as f64
            }
        })
        .collect()
}

/// The sweep over grid frequency on the linearised time-domain equations (machines on tilting
/// pads): at each f_grid the machine is initialised there, linearised about its static point
/// and its modes computed, exactly as `modes --set f_grid=…` does.
fn linearised_grid_sweep(a: &Args, r: &Resolved) -> Result<(), String> {
    use hydrogenerator::analysis::operating::About;
    let fs = grid_frequencies(a);
    let mut prep = crate::linearised::prepared(r)?;
    let mut pts = Vec::new();
    let (mut speeds, mut samples, mut rows) = (Vec::new(), Vec::new(), Vec::new());
    let mut running = f64::NAN;
    for &f in &fs {
        let mut inputs = r.inputs;
        inputs.f_grid = f;
        let at = |prep: &mut hydrogenerator::analysis::operating::Prepared| {
            prep.reinitialize(&inputs)?;
            let l = prep.linearise(About::Static)?;
            prep.modes_of(&l).map(|ms| (l.lin.omega, ms))
        };
        let (omega, mut ms) = at(&mut prep).map_err(|e| format!("campbell at f_grid = {f} Hz: {e}"))?;
        if f == r.inputs.f_grid {
            running = omega;
        }
        ms.truncate(a.max_modes);
        speeds.push(omega);
        samples.push(
            ms.iter()
                .filter(|m| !m.overdamped && m.kind != "rigid_body")
                .map(|m| Sample {
                    family: match m.wave_number {
                        Some(n) => format!("{} n={n}", m.kind.replace('_', " ")),
                        None => m.kind.clone(),
                    },
                    direction: m.whirl.clone(),
                    frequency_hz: m.fixed_frame_frequency_hz,
                    damping_ratio: m.damping_ratio,
                })
                .collect::<Vec<_>>(),
        );
        rows.extend(mode_table::rows(&ms).into_iter().map(|row| at_point(f, omega, row)));
        pts.push(serde_json::json!({"f_grid": f, "speed_rad_s": omega, "modes": mode_table::json(&ms)}));
    }
    if let Some(path) = &a.m.plot {
        if running.is_nan() {
            // the running speed when the machine's own f_grid is not a point of the sweep
            prep.reinitialize(&r.inputs).map_err(|e| e.to_string())?;
            running = prep.equations().reference_speed();
        }
        plot_campbell(path, r, &speeds, &samples, running, "natural frequency, stator frame")?;
    }
    if a.m.csv {
        print_csv(&csv_header(), &rows);
    } else if a.m.json {
        print_json(&serde_json::json!({
            "machine": r.machine.name,
            "model": r.machine.model.id(),
            "machine_model": r.machine.model.id(),
            "excitation": r.inputs.excitation,
            "frame": "frequency_hz in the frame of the equations; fixed_frame_frequency_hz as seen from the stator (linearised time-domain equations)",
            "points": pts,
        }));
    } else {
        println!(
            "machine {} ({}, tilting-pad bearings): modes of the linearised time-domain equations at each grid frequency",
            r.machine.name,
            r.machine.model.id()
        );
        print_table(&csv_header(), &rows);
    }
    Ok(())
}
