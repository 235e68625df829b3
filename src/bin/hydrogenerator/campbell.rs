//! `hydrogenerator campbell`: modes over a range of grid frequencies, or over rotor speed
//! (`--speed-rpm`) with the critical speeds (`analysis::critical`).

use crate::common::{print_json, MachineArgs};
use crate::modes::rim_table;
use hydrogenerator::analysis::campbell::rim_campbell;
use hydrogenerator::analysis::rigid4dof::classified_modes;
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

pub fn run(a: &Args) -> Result<(), String> {
    let r = a.m.resolve()?;
    if let Some(range) = &a.speed_rpm {
        crate::linearised::warn_unused(&r, &a.m.sets);
        return crate::linearised::campbell(&r, a.m.json, range, &a.orders, a.max_modes, a.runaway_rpm);
    }
    crate::linearised::linear_matrices_guard(&r, "campbell")?;
    if a.points == 0 || !(a.to >= a.from) || a.from < 0.0 {
        return Err("campbell: need --points >= 1 and 0 <= --from <= --to".into());
    }
    let fs: Vec<f64> = (0..a.points)
        .map(|i| {
            if a.points == 1 {
                a.from
            } else {
                a.from + (a.to - a.from) * i as f64 / (a.points - 1) as f64
            }
        })
        .collect();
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
            if a.m.json {
                print_json(&serde_json::json!({
                    "machine": r.machine.name,
                    "model": r.machine.model.id(),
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
            for &f in &fs {
                let omega = p.speed(f);
                let ms = classified_modes(&p, omega, r.inputs.excitation).ok_or("singular mass matrix")?;
                pts.push(serde_json::json!({"f_grid": f, "speed_rad_s": omega, "modes": ms}));
            }
            if a.m.json {
                print_json(&serde_json::json!({
                    "machine": r.machine.name,
                    "model": r.machine.model.id(),
                    "excitation": r.inputs.excitation,
                    "points": pts,
                }));
            } else {
                for pt in &pts {
                    println!("{pt}");
                }
            }
        }
    }
    Ok(())
}
