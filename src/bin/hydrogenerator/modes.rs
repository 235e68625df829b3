//! `hydrogenerator modes`: complex modes at the operating point.

use crate::common::{print_csv, print_json, MachineArgs, SpeedArgs};
use crate::mode_table;
use crate::pictures::{rigid_mode_shapes, rim_mode_shapes, rim_mode_shapes_at, speed_note};

/// Frames of the animated mode shapes (one period).
const ANIMATION_FRAMES: usize = 24;
use crate::plot;
use hydrogenerator::analysis::rigid4dof::classified_modes;
use hydrogenerator::analysis::rim_modes::{self, RimMode};
use hydrogenerator::machine::ModelKind;
use hydrogenerator::mechanics::rigid4dof::Rigid4DofParams;
use hydrogenerator::mechanics::rim::{RimModel, RimParams};

#[derive(clap::Args, Debug)]
pub struct Args {
    #[command(flatten)]
    pub m: MachineArgs,
    #[command(flatten)]
    pub speed: SpeedArgs,
    /// Flexible-rim model: list at most this many modes (lowest natural frequencies).
    #[arg(long, default_value_t = 40)]
    pub max_modes: usize,
    /// Flexible-rim model: how many modes `--plot` draws (lowest first).
    #[arg(long, default_value_t = 12)]
    pub plot_modes: usize,
    /// Flexible-rim model: also write the mode shapes as an animated SVG (FILE.svg), each mode
    /// oscillating through one period in 2 s (24 frames; SMIL, shown by browsers).
    #[arg(long, value_name = "FILE")]
    pub animate: Option<std::path::PathBuf>,
}

/// One text line per mode of the flexible-rim model.
pub fn rim_table(ms: &[RimMode]) {
    println!(
        "{:>12} {:>12} {:>10}  {:<17} {:>3} {:<9} {:>12} note",
        "f_d [Hz]", "f_n [Hz]", "zeta", "kind", "n", "whirl", "stator [Hz]"
    );
    for m in ms {
        let note = if m.unstable {
            "UNSTABLE"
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
            m.wave_number,
            m.direction,
            m.fixed_frame_frequency_hz
        );
    }
}

pub fn run(a: &Args) -> Result<(), String> {
    let mut r = a.m.resolve()?;
    a.speed.apply(&a.m, &mut r)?;
    match r.machine.model {
        ModelKind::TiltingPadRig => {
            Err("not available for the tilting-pad rig (nonlinear bearings): use `simulate`".into())
        }
        ModelKind::Rigid4Dof => {
            let p = Rigid4DofParams::from_values(&r.values).map_err(|e| e.to_string())?;
            let omega = p.speed(r.inputs.f_grid);
            let ms = classified_modes(&p, omega, r.inputs.excitation).ok_or("singular mass matrix")?;
            if let Some(path) = &a.m.plot {
                let title = format!("Modes — {} (rigid 4-DOF), {}", r.machine.name, speed_note(omega));
                plot::save(path, &rigid_mode_shapes(title, &p, &ms))?;
            }
            if a.m.csv {
                print_csv(&mode_table::header(), &mode_table::rigid_rows(&ms));
            } else if a.m.json {
                print_json(&serde_json::json!({
                    "machine": r.machine.name,
                    "model": r.machine.model.id(),
                    "f_grid": r.inputs.f_grid,
                    "excitation": r.inputs.excitation,
                    "speed_rad_s": omega,
                    "frame": "fixed (stator)",
                    "modes": mode_table::rigid_json(&ms),
                }));
            } else {
                println!(
                    "machine {} ({}), f_grid = {} Hz, speed = {omega:.4} rad/s, excitation = {}",
                    r.machine.name,
                    r.machine.model.id(),
                    r.inputs.f_grid,
                    r.inputs.excitation
                );
                println!(
                    "{:>12} {:>12} {:>10}  {:<12} {:<9} note",
                    "f_d [Hz]", "f_n [Hz]", "zeta", "kind", "whirl"
                );
                for m in &ms {
                    let note = if m.mode.unstable {
                        "UNSTABLE"
                    } else if m.mode.overdamped {
                        "overdamped (real eigenvalue)"
                    } else {
                        ""
                    };
                    println!(
                        "{:12.5} {:12.5} {:10.5}  {:<12} {:<9} {note}",
                        m.mode.frequency_hz, m.mode.natural_frequency_hz, m.mode.damping_ratio, m.kind, m.whirl
                    );
                }
            }
            Ok(())
        }
        ModelKind::FlexibleRim => {
            let p = RimParams::from_values(&r.values)
                .map_err(|e| e.to_string())?
                .with_shapes(&r.machine.shapes);
            let omega = p.speed(r.inputs.f_grid);
            let model = RimModel::new(p);
            let mats = model.matrices(omega, r.inputs.excitation).map_err(|e| e.to_string())?;
            let mut ms = rim_modes::modes(&model, &mats).map_err(|e| e.to_string())?;
            ms.truncate(a.max_modes);
            if let Some(path) = &a.m.plot {
                let title = format!("Modes of the flexible rim — {}, {}", r.machine.name, speed_note(omega));
                plot::save(path, &rim_mode_shapes(title, &model, &ms, a.plot_modes))?;
            }
            if let Some(path) = &a.animate {
                let title = format!("Modes of the flexible rim — {}, {}", r.machine.name, speed_note(omega));
                let frames: Vec<_> = (0..ANIMATION_FRAMES)
                    .map(|k| {
                        let phase = 2.0 * std::f64::consts::PI * k as f64 / ANIMATION_FRAMES as f64;
                        rim_mode_shapes_at(title.clone(), &model, &ms, a.plot_modes, phase)
                    })
                    .collect();
                plot::save_animated_svg(path, &frames, 2.0)?;
            }
            if a.m.csv {
                print_csv(&mode_table::header(), &mode_table::rim_rows(&ms));
            } else if a.m.json {
                print_json(&serde_json::json!({
                    "machine": r.machine.name,
                    "model": r.machine.model.id(),
                    "f_grid": r.inputs.f_grid,
                    "excitation": r.inputs.excitation,
                    "speed_rad_s": omega,
                    "frame": "rotating (frequency_hz); fixed_frame_frequency_hz as seen from the stator",
                    "modes": ms,
                }));
            } else {
                println!(
                    "machine {} ({}), f_grid = {} Hz, speed = {omega:.4} rad/s, excitation = {}; frequencies on the rotor (rotating frame)",
                    r.machine.name,
                    r.machine.model.id(),
                    r.inputs.f_grid,
                    r.inputs.excitation
                );
                rim_table(&ms);
            }
            Ok(())
        }
    }
}
