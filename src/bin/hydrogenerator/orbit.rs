//! `hydrogenerator orbit`: steady unbalance response from the harmonic solution (rigid 4-DOF)
//! or the periodic solution on the rotating axes (flexible rim, `analysis::rim_orbit`); on
//! tilting-pad bearings the harmonic balance of the time-domain equations
//! (`analysis::periodic`).

use crate::common::{print_json, MachineArgs};
use hydrogenerator::analysis::rigid4dof::{orbit_radii, unbalance_response};
use hydrogenerator::machine::ModelKind;
use hydrogenerator::mechanics::rigid4dof::Rigid4DofParams;

#[derive(clap::Args, Debug)]
pub struct Args {
    #[command(flatten)]
    pub m: MachineArgs,
    /// Rotor angles sampled over the revolution (flexible-rim model).
    #[arg(long, default_value_t = 360)]
    pub points: usize,
    /// Harmonics of the rotation in the periodic orbit of a machine on tilting-pad bearings
    /// (harmonic balance of the time-domain equations).
    #[arg(long, default_value_t = 8)]
    pub harmonics: usize,
}

pub fn run(a: &Args) -> Result<(), String> {
    let r = a.m.resolve()?;
    crate::linearised::warn_unused(&r, &a.m.sets);
    let tilting_pads =
        r.machine.model == ModelKind::TiltingPadRig || r.values.0.get("bearing.model").copied().unwrap_or(0.0) != 0.0;
    if tilting_pads {
        // the films' forces are nonlinear: the harmonic balance of the time-domain equations
        return crate::linearised::orbit(&r, a.m.json, a.harmonics, a.points);
    }
    match r.machine.model {
        ModelKind::FlexibleRim => {
            use hydrogenerator::analysis::rim_orbit::{periodic_system, rim_orbit};
            let sim = periodic_system(&r.machine, &r.values, &r.inputs)?;
            let o = rim_orbit(&sim, a.points)?;
            if a.m.json {
                let mut v = serde_json::to_value(&o).map_err(|e| e.to_string())?;
                v["machine"] = serde_json::json!(r.machine.name);
                v["model"] = serde_json::json!("flexible_rim");
                v["frame"] =
                    serde_json::json!("hub centre from the bearing centre, stator frame; samples [rotor angle, x, y]");
                print_json(&v);
            } else {
                println!(
                    "machine {}, speed {:.4} rad/s, unbalance force {:.5e} N (flexible rim: periodic solution)",
                    r.machine.name, o.speed_rad_s, o.unbalance_force_n
                );
                println!(
                    "hub orbit: forward radius {:.6e} m (phase {:+.5} rad), backward radius {:.6e} m, radius {:.6e} … {:.6e} m",
                    o.forward_radius_m, o.forward_phase_rad, o.backward_radius_m, o.min_radius_m, o.max_radius_m
                );
                println!(
                    "max bearing force {:.5e} N, min air gap {:.6e} m, rim expansion {:.6e} m, max ovality {:.6e} m",
                    o.max_bearing_force_n, o.min_air_gap_m, o.rim_expansion_m, o.max_rim_ovality_m
                );
            }
            Ok(())
        }
        ModelKind::TiltingPadRig => crate::linearised::orbit(&r, a.m.json, a.harmonics, a.points),
        ModelKind::Rigid4Dof => {
            let p = Rigid4DofParams::from_values(&r.values).map_err(|e| e.to_string())?;
            let omega = p.speed(r.inputs.f_grid);
            let q = unbalance_response(&p, omega, r.inputs.excitation)
                .ok_or("singular dynamic stiffness (undamped resonance)")?;
            let (rf, rb) = orbit_radii(&q);
            let names = ["x", "y", "theta_x", "theta_y"];
            if a.m.json {
                let amp: serde_json::Map<String, serde_json::Value> = names
                    .iter()
                    .enumerate()
                    .map(|(i, n)| {
                        (
                            n.to_string(),
                            serde_json::json!({"amplitude": q[i].norm(), "phase_rad": q[i].arg()}),
                        )
                    })
                    .collect();
                print_json(&serde_json::json!({
                    "machine": r.machine.name, "speed_rad_s": omega,
                    "unbalance_force_N": p.unbalance_amplitude(omega),
                    "response": amp, "forward_radius_m": rf, "backward_radius_m": rb,
                }));
            } else {
                println!(
                    "machine {}, speed {omega:.4} rad/s, unbalance force {:.5e} N",
                    r.machine.name,
                    p.unbalance_amplitude(omega)
                );
                for (i, n) in names.iter().enumerate() {
                    println!("{n:>8}: amplitude {:.6e}, phase {:+.5} rad", q[i].norm(), q[i].arg());
                }
                println!("orbit: forward radius {rf:.6e} m, backward radius {rb:.6e} m");
            }
            Ok(())
        }
    }
}
