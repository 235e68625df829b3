//! `hydrogenerator frf`: transfer functions of a load on one pole (Paper B §4.3, Fig. 13).

use crate::common::{print_json, MachineArgs};
use hydrogenerator::analysis::rim_frf::{pole_frf, response_names, LoadDirection};
use hydrogenerator::machine::ModelKind;
use hydrogenerator::mechanics::rim::{RimModel, RimParams};

#[derive(clap::Args, Debug)]
pub struct Args {
    #[command(flatten)]
    pub m: MachineArgs,
    /// Struck pole (1-based).
    #[arg(long, default_value_t = 1)]
    pub pole: usize,
    /// Load direction: radial, tangential or moment.
    #[arg(long, default_value = "tangential")]
    pub direction: String,
    /// Pulse height [N] (or [N m] for a moment).
    #[arg(long, default_value_t = 1e5)]
    pub force: f64,
    /// Pulse duration [s].
    #[arg(long, default_value_t = 1e-4)]
    pub duration: f64,
    /// Lowest frequency [Hz].
    #[arg(long, default_value_t = 0.0)]
    pub from: f64,
    /// Highest frequency [Hz].
    #[arg(long, default_value_t = 300.0)]
    pub to: f64,
    /// Number of frequencies.
    #[arg(long, default_value_t = 301)]
    pub points: usize,
}

pub fn run(a: &Args) -> Result<(), String> {
    let r = a.m.resolve()?;
    crate::linearised::linear_matrices_guard(&r, "frf")?;
    if r.machine.model != ModelKind::FlexibleRim {
        return Err(format!(
            "frf: only for the flexible_rim model (machine '{}' is {})",
            r.machine.name,
            r.machine.model.id()
        ));
    }
    let dir = match a.direction.as_str() {
        "radial" => LoadDirection::Radial,
        "tangential" => LoadDirection::Tangential,
        "moment" => LoadDirection::Moment,
        d => {
            return Err(format!(
                "frf: --direction must be radial, tangential or moment, not '{d}'"
            ))
        }
    };
    if a.points < 2 || !(a.to > a.from) || a.from < 0.0 {
        return Err("frf: need --points >= 2 and 0 <= --from < --to".into());
    }
    let p = RimParams::from_values(&r.values)
        .map_err(|e| e.to_string())?
        .with_shapes(&r.machine.shapes);
    if a.pole == 0 || a.pole > p.pole_count {
        return Err(format!("frf: --pole must be in 1..={}", p.pole_count));
    }
    let omega = p.speed(r.inputs.f_grid);
    let model = RimModel::new(p);
    let mats = model.matrices(omega, r.inputs.excitation).map_err(|e| e.to_string())?;
    let fs: Vec<f64> = (0..a.points)
        .map(|i| a.from + (a.to - a.from) * i as f64 / (a.points - 1) as f64)
        .collect();
    let pts = pole_frf(&model, &mats, a.pole - 1, dir, &fs, a.force, a.duration).map_err(|e| e.to_string())?;
    let names = response_names(&model, a.pole - 1);
    if a.m.json {
        print_json(&serde_json::json!({
            "machine": r.machine.name,
            "f_grid": r.inputs.f_grid,
            "excitation": r.inputs.excitation,
            "pole": a.pole,
            "direction": dir,
            "pulse": {"force": a.force, "duration": a.duration},
            "responses": names,
            "frame": "x, y in the stator frame; the rest on the rotor",
            "points": pts,
        }));
    } else {
        println!("# |H| per unit load; x, y stator frame, the rest on the rotor");
        println!("frequency_hz,{}", names.join(","));
        for p in &pts {
            let v: Vec<String> = p.magnitude.iter().map(|x| format!("{x:.6e}")).collect();
            println!("{},{}", p.frequency_hz, v.join(","));
        }
    }
    Ok(())
}
