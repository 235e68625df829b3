//! `hydrogenerator harmonic`: steady response to the loads that turn with the rotor (unbalance,
//! shapes), harmonic by harmonic, on the linearised time-domain equations
//! (`analysis::harmonic`): every machine `simulate` runs, tilting pads included.

use crate::common::{num, print_csv, print_json, MachineArgs, SpeedArgs};
use crate::plot::{
    self,
    lines::{Lines, Panel, Series},
};
use hydrogenerator::analysis::harmonic::harmonic_response;
use hydrogenerator::analysis::operating::Prepared;
use hydrogenerator::analysis::shape_response::{dft, load_history};
use hydrogenerator::machine::ModelKind;
use hydrogenerator::mechanics::rigid4dof::magnetic::RigidMagnetics;
use hydrogenerator::mechanics::rigid4dof::Rigid4DofParams;
use num_complex::Complex64;
use std::f64::consts::PI;

#[derive(clap::Args, Debug)]
pub struct Args {
    #[command(flatten)]
    pub m: MachineArgs,
    #[command(flatten)]
    pub speed: SpeedArgs,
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

/// The shape load Q̂_k (F_x, F_y, M_x, M_y) on the centred rigid rotor ([G2, eq. 2.35]), the
/// `force` of the rigid 4-DOF machine; `None` for the machines whose loads act on other
/// coordinates (the rim's ring, the rig's disc).
fn shape_forces(r: &crate::common::Resolved, kmax: u32, samples: usize) -> Result<Option<Vec<[Complex64; 4]>>, String> {
    if r.machine.model != ModelKind::Rigid4Dof {
        return Ok(None);
    }
    let p = Rigid4DofParams::from_values(&r.values).map_err(|e| e.to_string())?;
    let mag = RigidMagnetics::from_values(&r.values, &p, &r.machine.shapes).map_err(|e| e.to_string())?;
    let hist = load_history(&mag, r.inputs.excitation, samples).map_err(|e| e.to_string())?;
    Ok(Some(dft(&hist, kmax)))
}

/// `nonlinear_residual` above which `harmonic` warns that the linear response is not the
/// orbit: 1 % of the forcing left by the linearisation (the response's error is of that order).
const NONLINEAR_WARNING: f64 = 1e-2;

/// The magnetic law's label (`magnetic.model`).
fn magnetic_law(r: &crate::common::Resolved) -> &'static str {
    if r.values.0.get("magnetic.model").copied().unwrap_or(0.0) == 0.0 {
        "linear"
    } else {
        "maxwell"
    }
}

pub fn run(a: &Args) -> Result<(), String> {
    let mut r = a.m.resolve()?;
    a.speed.apply(&a.m, &mut r)?;
    let mut prep = Prepared::new(&r.machine, &r.values, &r.inputs).map_err(|e| e.to_string())?;
    let (lin, sr) = harmonic_response(&mut prep, a.harmonics, a.samples).map_err(|e| e.to_string())?;
    let forces = shape_forces(&r, a.harmonics, a.samples)?;
    if sr.nonlinear_residual > NONLINEAR_WARNING {
        eprintln!(
            "hydrogenerator: warning: the response is not small for the linearisation: the nonlinear equations' residual along it is {:.2e} of the forcing (the films or the Maxwell stress); `orbit` gives the periodic orbit by harmonic balance",
            sr.nonlinear_residual
        );
    }
    let omega = sr.omega;
    let rev = omega / (2.0 * PI);
    // the oscillating modes of the same linearisation within the orders shown, stator frame
    let modes: Vec<_> = prep
        .modes_of(&lin)
        .map_err(|e| e.to_string())?
        .into_iter()
        .filter(|m| {
            !m.overdamped
                && m.kind != "rigid_body"
                && m.fixed_frame_frequency_hz > 1e-3 * rev
                && m.fixed_frame_frequency_hz <= (a.harmonics as f64 + 1.0) * rev
        })
        .collect();
    let fnames = ["Fx", "Fy", "Mx", "My"];
    let qnames = ["x", "y", "theta_x", "theta_y"];
    let law = magnetic_law(&r);
    let alpha = r.values.0.get("shaft.alpha").copied();
    if let Some(path) = &a.m.plot {
        let mut panels = Vec::new();
        if forces.is_some() {
            panels.push(Panel::new("shape forces", "frequency [Hz]", "|F| [N]"));
            panels.push(Panel::new("shape moments", "frequency [Hz]", "|M| [N m]"));
        }
        let first = panels.len();
        panels.push(Panel::new("response: translation", "frequency [Hz]", "|q| [m]"));
        panels.push(Panel::new("response: tilt", "frequency [Hz]", "|θ| [rad]"));
        for pnl in panels.iter_mut() {
            pnl.log_y = true;
            pnl.top_x = Some(("order k (multiple of the rotational frequency)".into(), 1.0 / rev));
        }
        for (i, (f, q)) in fnames.iter().zip(qnames).enumerate() {
            let stem = |label: String, v: Vec<(f64, f64)>, c: usize| {
                let mut s = Series::line(label, v, c);
                s.stems = true;
                s
            };
            // the two components of a panel side by side at each order
            let dx = if i % 2 == 0 { -0.12 * rev } else { 0.12 * rev };
            if let Some(fs) = &forces {
                let fpts = fs
                    .iter()
                    .enumerate()
                    .map(|(k, h)| (k as f64 * rev + dx, h[i].norm()))
                    .collect();
                panels[i / 2].series.push(stem(f.to_string(), fpts, [0, 1, 4, 5][i]));
            }
            let qpts = sr
                .orders
                .iter()
                .map(|h| (h.order as f64 * rev + dx, h.response[i].norm()))
                .collect();
            panels[first + i / 2]
                .series
                .push(stem(q.to_string(), qpts, [2, 3, 6, 7][i]));
        }
        for m in &modes {
            for pnl in panels.iter_mut().skip(first) {
                pnl.marks.push((m.fixed_frame_frequency_hz, "natural frequency".into()));
            }
        }
        let fig = Lines {
            title: format!(
                "Steady response to the rotating loads — {}, {}",
                r.machine.name,
                crate::pictures::speed_note(omega)
            ),
            panels,
            columns: 2,
            notes: vec![
                format!("harmonics k = 0…{} of the rotation", a.harmonics),
                "(Fourier amplitudes, stator frame);".into(),
                "|F|, |q| on a log scale, 8 decades".into(),
                "below the largest; dashed: the".into(),
                "natural frequencies at this speed".into(),
            ],
            panel_size: (620, 380),
        };
        plot::save(path, &fig)?;
    }
    if a.m.csv {
        let mut header: Vec<String> = vec!["order [-]".into(), "frequency [Hz]".into()];
        for (n, u) in fnames.iter().zip(["N", "N", "N m", "N m"]) {
            header.push(format!("|{n}| [{u}]"));
            header.push(format!("phase {n} [rad]"));
        }
        for (n, u) in qnames.iter().zip(["m", "m", "rad", "rad"]) {
            header.push(format!("|{n}| [{u}]"));
            header.push(format!("phase {n} [rad]"));
        }
        let rows: Vec<Vec<String>> = sr
            .orders
            .iter()
            .map(|h| {
                let mut v = vec![h.order.to_string(), num(h.order as f64 * rev)];
                match forces.as_ref().and_then(|f| f.get(h.order as usize)) {
                    Some(f) => {
                        for z in f {
                            v.push(num(z.norm()));
                            v.push(num(z.arg()));
                        }
                    }
                    // no shape load on rigid-rotor coordinates: empty cells
                    None => v.extend(std::iter::repeat_n(String::new(), 8)),
                }
                for z in &h.response {
                    v.push(num(z.norm()));
                    v.push(num(z.arg()));
                }
                v
            })
            .collect();
        print_csv(&header, &rows);
    } else if a.m.json {
        let hs: Vec<serde_json::Value> = sr
            .orders
            .iter()
            .map(|h| {
                let f = forces.as_ref().and_then(|f| f.get(h.order as usize)).map(|f| {
                    fnames
                        .iter()
                        .zip(f)
                        .map(|(n, z)| (n.to_string(), cjson(z)))
                        .collect::<serde_json::Map<_, _>>()
                });
                let q: serde_json::Map<_, _> = qnames
                    .iter()
                    .zip(&h.response)
                    .map(|(n, z)| (n.to_string(), cjson(z)))
                    .collect();
                serde_json::json!({"order": h.order, "frequency_hz": h.order as f64 * rev, "force": f, "response": q})
            })
            .collect();
        let eig: Vec<serde_json::Value> = modes
            .iter()
            .map(|m| serde_json::json!({"frequency_hz": m.fixed_frame_frequency_hz, "order": m.fixed_frame_frequency_hz / rev, "kind": m.kind, "whirl": m.whirl, "damping_ratio": m.damping_ratio}))
            .collect();
        let (fw, bw) = sr.synchronous_whirl();
        print_json(&serde_json::json!({
            "machine": r.machine.name,
            // `model` keeps its schema-1 meaning here: the magnetic law.
            "model": law,
            "magnetic_model": law,
            "machine_model": r.machine.model.id(),
            "alpha": alpha,
            "shape_case": r.values.0.get("shape.case").copied().unwrap_or(0.0),
            "speed_rad_s": omega,
            "samples": sr.samples,
            "eigenfrequencies": eig,
            "harmonics": hs,
            "loads": "every load of the time-domain model that turns with the rotor (unbalance, rotor and stator shapes, static eccentricity, the pad pattern of tilting pads), answered by its equations linearised about the static operating point; force: the shape load on the centred rigid rotor (rigid4dof only, else null)",
            "frame": "stator frame; response: Fourier coefficients of the outputs shaft.x, shaft.y, shaft.theta_x, shaft.theta_y in the reference angle, order 0 the operating point",
            "forward_radius_m": fw.norm(),
            "backward_radius_m": bw.norm(),
            "operating_point_iterations": lin.point.iterations,
            "nonlinear_residual": sr.nonlinear_residual,
        }));
    } else {
        println!(
            "machine {} ({}), magnetic law {law}, speed {omega:.4} rad/s{}, {} samples/rev; linearised time-domain equations",
            r.machine.name,
            r.machine.model.id(),
            alpha.map_or(String::new(), |a| format!(", alpha {a}")),
            sr.samples
        );
        let eo: Vec<String> = modes
            .iter()
            .map(|m| format!("{:.3}", m.fixed_frame_frequency_hz / rev))
            .collect();
        println!("eigenfrequencies / speed: {}", eo.join(", "));
        println!(
            "{:>3} {:>11} {:>11} {:>11} {:>11} | {:>11} {:>11} {:>11} {:>11}",
            "k", "|Fx| N", "|Fy| N", "|Mx| Nm", "|My| Nm", "|x| m", "|y| m", "|θx| rad", "|θy| rad"
        );
        for h in &sr.orders {
            print!("{:>3}", h.order);
            match forces.as_ref().and_then(|f| f.get(h.order as usize)) {
                Some(f) => f.iter().for_each(|z| print!(" {:>11.4e}", z.norm())),
                None => (0..4).for_each(|_| print!(" {:>11}", "-")),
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
