//! `hydrogenerator simulate`: time-domain run of a machine without the FMU.

use crate::common::{MachineArgs, Resolved, SpeedArgs};
use crate::plot;
use hydrogenerator::bearing::spec::{BearingParams, Position};
use hydrogenerator::machine::ModelKind;
use hydrogenerator::mechanics::rigid4dof::magnetic::RigidMagnetics;
use hydrogenerator::mechanics::rigid4dof::Rigid4DofParams;
use hydrogenerator::mechanics::rim::{magnetic, RimParams};
use hydrogenerator::sim::ArrayId;
use hydrogenerator::sim::{self, OUTPUTS};
use nalgebra::Vector4;
use std::io::Write;

#[derive(clap::Args, Debug)]
pub struct Args {
    #[command(flatten)]
    pub m: MachineArgs,
    #[command(flatten)]
    pub speed: SpeedArgs,
    /// Simulated time [s].
    #[arg(long, default_value_t = 1.0)]
    pub stop: f64,
    /// Output interval [s].
    #[arg(long, default_value_t = 1e-3)]
    pub step: f64,
    /// CSV file (stdout when absent).
    #[arg(short, long)]
    pub output: Option<std::path::PathBuf>,
    /// Also draw the time-domain orbit to FILE.svg or FILE.png: the rotor (hub) centre and, on
    /// tilting-pad bearings, each journal in its bearing with the clearance circle.
    #[arg(long, value_name = "FILE")]
    pub orbit_plot: Option<std::path::PathBuf>,
    /// The orbit picture shows the run from this time on [s] (e.g. after the start transient).
    #[arg(long, default_value_t = 0.0, value_name = "T")]
    pub orbit_from: f64,
}

/// Orbit samples of one output step: rotor (hub) centre and the journals in the upper and
/// lower bearing (ε c (cos φ, sin φ) from the bearings' eccentricity and load-angle outputs).
#[derive(Default)]
struct OrbitTrace {
    centre: Vec<(f64, f64)>,
    upper: Vec<(f64, f64)>,
    lower: Vec<(f64, f64)>,
}

impl OrbitTrace {
    fn push(&mut self, o: &sim::Outputs, clearance: [f64; 2]) {
        self.centre.push((o.shaft_x, o.shaft_y));
        let j = |e: f64, phi: f64, c: f64| (e * c * phi.cos(), e * c * phi.sin());
        self.upper.push(j(
            o.bearing_upper_eccentricity,
            o.bearing_upper_load_angle,
            clearance[0],
        ));
        self.lower.push(j(
            o.bearing_lower_eccentricity,
            o.bearing_lower_load_angle,
            clearance[1],
        ));
    }

    fn figure(self, r: &Resolved, a: &Args, end: f64) -> plot::orbit::Orbit {
        use plot::orbit::OrbitCurve;
        let circles = crate::orbit::clearance_circles(r);
        let centre = if r.machine.model == ModelKind::FlexibleRim {
            "hub centre"
        } else {
            "rotor centre"
        };
        let mut curves = vec![OrbitCurve {
            label: format!("{centre} (shaft.x, shaft.y)"),
            points: self.centre,
        }];
        if !circles.is_empty() {
            curves.push(OrbitCurve {
                label: "upper journal in its bearing".into(),
                points: self.upper,
            });
            curves.push(OrbitCurve {
                label: "lower journal in its bearing".into(),
                points: self.lower,
            });
        }
        let tick = |t: f64| crate::plot::tick(t, 1e-3 * a_stop_scale(end));
        let operating = if r.machine.model == ModelKind::TiltingPadRig {
            let w = r.values.0.get("rig.speed").copied().unwrap_or(f64::NAN);
            crate::pictures::speed_note(w)
        } else {
            format!("f_grid {} Hz, excitation {}", r.inputs.f_grid, r.inputs.excitation)
        };
        plot::orbit::Orbit {
            title: format!(
                "Orbit, t = {} … {} s — {} (time domain)",
                tick(a.orbit_from),
                tick(end),
                r.machine.name
            ),
            curves,
            circles,
            notes: vec![operating, format!("output every {} s", a.step)],
            closed: false,
            start_label: format!("t = {} s", tick(a.orbit_from)),
        }
    }
}

/// Time span used to round the printed time (to a millionth of it).
fn a_stop_scale(t: f64) -> f64 {
    t.abs().max(1e-9)
}

/// The air gap at the end of the run (`--plot`): the flexible rim from its per-pole gaps, the
/// rigid rotor from its position and the machine's shapes.
fn airgap_at_end(r: &Resolved, s: &dyn sim::MachineSim, path: &std::path::Path) -> Result<(), String> {
    let o = s.outputs();
    let notes = vec![
        format!(
            "time t = {} s",
            crate::plot::tick(s.time(), 1e-3 * a_stop_scale(s.time()))
        ),
        crate::pictures::speed_note(o.speed),
        format!("rotor angle Θ = {:.1}°", crate::plot::airgap::deg360(o.angle)),
        format!("f_grid {} Hz, excitation {}", r.inputs.f_grid, r.inputs.excitation),
    ];
    let title = format!(
        "Air gap at t = {} s — {} (time domain)",
        crate::plot::tick(s.time(), 1e-3 * a_stop_scale(s.time())),
        r.machine.name
    );
    match r.machine.model {
        ModelKind::FlexibleRim => {
            let p = RimParams::from_values(&r.values)
                .map_err(|e| e.to_string())?
                .with_shapes(&r.machine.shapes);
            let mut g = Vec::new();
            s.array_output(ArrayId::AirgapPoles, &mut g);
            let gaps: Vec<(f64, f64)> = g
                .iter()
                .enumerate()
                .map(|(j, d)| (*d, magnetic::pole_angle(&p, j) + o.angle))
                .collect();
            plot::save(path, &crate::pictures::rim_airgap(title, &p, &gaps, notes))
        }
        ModelKind::Rigid4Dof => {
            let p = Rigid4DofParams::from_values(&r.values).map_err(|e| e.to_string())?;
            let mag = RigidMagnetics::from_values(&r.values, &p, &r.machine.shapes).map_err(|e| e.to_string())?;
            let q = Vector4::new(o.shaft_x, o.shaft_y, o.shaft_theta_x, o.shaft_theta_y);
            plot::save(path, &crate::pictures::rigid_airgap(title, &mag, &q, o.angle, notes))
        }
        ModelKind::TiltingPadRig => Err("--plot: the tilting-pad rig has no air gap".into()),
    }
}

pub fn run(a: &Args) -> Result<(), String> {
    if a.m.json {
        return Err("simulate writes CSV (a time series), not JSON: drop --json".into());
    }
    if !(a.stop > 0.0 && a.step > 0.0) {
        return Err("--stop and --step must be positive".into());
    }
    let mut r = a.m.resolve()?;
    a.speed.apply(&a.m, &mut r)?;
    let mut s = sim::build(&r.machine, &r.values).map_err(|e| e.to_string())?;
    for n in s.initialize(0.0, &r.inputs).map_err(|e| e.to_string())? {
        eprintln!("{}: {}", if n.warning { "warning" } else { "info" }, n.text);
    }
    let mut out: Box<dyn Write> = match &a.output {
        Some(p) => Box::new(std::io::BufWriter::new(
            std::fs::File::create(p).map_err(|e| e.to_string())?,
        )),
        None => Box::new(std::io::BufWriter::new(std::io::stdout())),
    };
    // units in the header: "shaft.x [m]" (dimensionless "[-]")
    let unit = |u: &str| {
        if u.is_empty() || u == "1" {
            "-".to_string()
        } else {
            u.to_string()
        }
    };
    let header: Vec<String> = std::iter::once("time [s]".to_string())
        .chain(OUTPUTS.iter().map(|o| format!("{} [{}]", o.name, unit(o.unit))))
        .collect();
    let row = |t: f64, o: &sim::Outputs| {
        std::iter::once(t)
            .chain(OUTPUTS.iter().map(|s| (s.get)(o)))
            .map(|x| format!("{x:.10e}"))
            .collect::<Vec<_>>()
            .join(",")
    };
    if a.orbit_plot.is_some() && !(a.orbit_from >= 0.0 && a.orbit_from < a.stop) {
        return Err(format!("--orbit-from {}: must lie in [0, --stop)", a.orbit_from));
    }
    let clearance = [Position::Upper, Position::Lower]
        .map(|p| BearingParams::from_values(p, &r.values).map_or(0.0, |b| b.geometry.clearance));
    let mut trace = OrbitTrace::default();
    let mut record = |t: f64, o: &sim::Outputs| {
        if a.orbit_plot.is_some() && t >= a.orbit_from - 1e-9 * a.step {
            trace.push(o, clearance);
        }
    };
    writeln!(out, "{}", header.join(",")).map_err(|e| e.to_string())?;
    writeln!(out, "{}", row(s.time(), &s.outputs())).map_err(|e| e.to_string())?;
    record(s.time(), &s.outputs());
    let n = (a.stop / a.step).round() as usize;
    for _ in 0..n {
        s.step(a.step, &r.inputs).map_err(|e| e.to_string())?;
        let o = s.outputs();
        writeln!(out, "{}", row(s.time(), &o)).map_err(|e| e.to_string())?;
        record(s.time(), &o);
    }
    out.flush().map_err(|e| e.to_string())?;
    if let Some(path) = &a.m.plot {
        airgap_at_end(&r, s.as_ref(), path)?;
    }
    if let Some(path) = &a.orbit_plot {
        plot::save(path, &trace.figure(&r, a, s.time()))?;
    }
    Ok(())
}
