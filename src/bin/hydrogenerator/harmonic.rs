//! `hydrogenerator harmonic`: steady response to the shape loads, harmonic by harmonic.

use crate::common::{print_json, MachineArgs};
use hydrogenerator::analysis::rigid4dof::classified_modes;
use hydrogenerator::analysis::shape_response::shape_response;
use hydrogenerator::machine::ModelKind;
use hydrogenerator::mechanics::rigid4dof::magnetic::RigidMagnetics;
use hydrogenerator::mechanics::rigid4dof::Rigid4DofParams;
use num_complex::Complex64;

#[derive(clap::Args, Debug)]
pub struct Args {
    #[command(flatten)]
    pub m: MachineArgs,
    /// Highest harmonic order K of the rotation (the thesis keeps 36).
    #[arg(long, default_value_t = 36)]
    pub harmonics: u32,
    /// Rotor positions per revolution for the DFT (≥ 2K + 1).
    #[arg(long, default_value_t = 1024)]
    pub samples: usize,
}

fn cjson(z: &Complex64) -> serde_json::Value {
    serde_json::json!({"amplitude": z.norm(), "phase_rad": z.arg(), "re": z.re, "im": z.im})
}

pub fn run(a: &Args) -> Result<(), String> {
    let r = a.m.resolve()?;
    crate::linearised::linear_matrices_guard(&r, "harmonic")?;
    match r.machine.model {
        ModelKind::Rigid4Dof => {
            let p = Rigid4DofParams::from_values(&r.values).map_err(|e| e.to_string())?;
            let mag = RigidMagnetics::from_values(&r.values, &p, &r.machine.shapes).map_err(|e| e.to_string())?;
            let omega = p.speed(r.inputs.f_grid);
            let e = r.inputs.excitation;
            let sr = shape_response(&p, &mag, omega, e, a.harmonics, a.samples).map_err(|e| e.to_string())?;
            let modes = classified_modes(&p, omega, e).ok_or("singular mass matrix")?;
            let fnames = ["Fx", "Fy", "Mx", "My"];
            let qnames = ["x", "y", "theta_x", "theta_y"];
            if a.m.json {
                let hs: Vec<serde_json::Value> = sr
                    .harmonics
                    .iter()
                    .map(|h| {
                        let f: serde_json::Map<_, _> =
                            fnames.iter().zip(&h.force).map(|(n, z)| (n.to_string(), cjson(z))).collect();
                        let q: serde_json::Map<_, _> =
                            qnames.iter().zip(&h.response).map(|(n, z)| (n.to_string(), cjson(z))).collect();
                        serde_json::json!({"order": h.order, "frequency_hz": h.order as f64 * omega / (2.0 * std::f64::consts::PI), "force": f, "response": q})
                    })
                    .collect();
                let eig: Vec<serde_json::Value> = modes
                    .iter()
                    .map(|m| serde_json::json!({"frequency_hz": m.mode.frequency_hz, "order": m.mode.frequency_hz * 2.0 * std::f64::consts::PI / omega, "kind": m.kind, "whirl": m.whirl}))
                    .collect();
                print_json(&serde_json::json!({
                    "machine": r.machine.name,
                    "model": mag.model(),
                    "alpha": p.alpha,
                    "shape_case": r.values.0.get("shape.case").copied().unwrap_or(0.0),
                    "speed_rad_s": omega,
                    "samples": sr.samples,
                    "eigenfrequencies": eig,
                    "harmonics": hs,
                }));
            } else {
                println!(
                    "machine {}, model {:?}, speed {omega:.4} rad/s, alpha {}, {} samples/rev",
                    r.machine.name,
                    mag.model(),
                    p.alpha,
                    sr.samples
                );
                let eo: Vec<String> = modes
                    .iter()
                    .map(|m| format!("{:.3}", m.mode.frequency_hz * 2.0 * std::f64::consts::PI / omega))
                    .collect();
                println!("eigenfrequencies / speed: {}", eo.join(", "));
                println!(
                    "{:>3} {:>11} {:>11} {:>11} {:>11} | {:>11} {:>11} {:>11} {:>11}",
                    "k", "|Fx| N", "|Fy| N", "|Mx| Nm", "|My| Nm", "|x| m", "|y| m", "|θx| rad", "|θy| rad"
                );
                for h in &sr.harmonics {
                    print!("{:>3}", h.order);
                    for z in &h.force {
                        print!(" {:>11.4e}", z.norm());
                    }
                    print!(" |");
                    for z in &h.response {
                        print!(" {:>11.4e}", z.norm());
                    }
                    println!();
                }
            }
            Ok(())
        }
        other => Err(format!("this analysis is for model 'rigid4dof', not '{}'", other.id())),
    }
}
