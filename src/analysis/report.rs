//! What the analyses report (serde structures the CLI prints and draws): the operating point,
//! the modes, the periodic orbit.

use super::linear::AnalysisError;
use super::modal::Mode;
use super::operating::{About, Linearised, Prepared};
use super::periodic::PeriodicOrbit;
use crate::sim::equations::Reduction;
use crate::sim::{Outputs, OUTPUTS};
use std::collections::BTreeMap;
use std::f64::consts::PI;

/// The outputs of the time-domain model at a state, by output name.
pub fn output_map(o: &Outputs) -> BTreeMap<String, f64> {
    OUTPUTS.iter().map(|s| (s.name.to_string(), (s.get)(o))).collect()
}

/// Where an analysis was linearised.
#[derive(Clone, Debug, serde::Serialize)]
pub struct OperatingSummary {
    /// "static" (rotor-angle mean of the residual zero) or "orbit" (tangent averaged along the
    /// steady periodic orbit).
    pub about: &'static str,
    /// Newton iterations of the static point.
    pub iterations: usize,
    /// Harmonic-balance iterations of the orbit (about = orbit).
    #[serde(skip_serializing_if = "Option::is_none")]
    pub orbit_iterations: Option<usize>,
    /// The rotor has no synchronising torque: the point is quasi-static, accelerating at
    /// `acceleration_rad_s2`.
    pub free_rotor: bool,
    pub acceleration_rad_s2: f64,
    /// The Jacobian depended on the rotor angle and is its mean over a revolution.
    pub angle_averaged: bool,
    /// Rotor speed [rad/s] and [rpm].
    pub speed_rad_s: f64,
    pub speed_rpm: f64,
    /// The time-domain outputs at the operating point (e.g. `bearing.upper.eccentricity`).
    pub outputs: BTreeMap<String, f64>,
}

/// The modes of a machine at an operating point.
#[derive(Clone, Debug, serde::Serialize)]
pub struct ModesReport {
    pub machine: String,
    pub model: &'static str,
    pub f_grid: f64,
    pub excitation: f64,
    pub speed_rad_s: f64,
    pub speed_rpm: f64,
    /// Frame of `frequency_hz`; `fixed_frame_frequency_hz` is always seen from the stator.
    pub frame: &'static str,
    pub operating_point: OperatingSummary,
    /// Number of second-order DOFs and first-order states of the linearised equations.
    pub dofs: usize,
    pub states: usize,
    #[serde(skip_serializing_if = "Option::is_none")]
    pub reduction: Option<Reduction>,
    pub modes: Vec<Mode>,
    /// Notices of the initialisation.
    pub notices: Vec<String>,
}

/// Frame of the equations of a model kind.
pub fn frame_of(model: crate::machine::ModelKind) -> &'static str {
    match model {
        crate::machine::ModelKind::FlexibleRim => {
            "rotating with the hub (frequency_hz); fixed_frame_frequency_hz as seen from the stator"
        }
        _ => "stator (frequency_hz = fixed_frame_frequency_hz)",
    }
}

/// The summary of a linearisation.
pub fn summary(prep: &mut Prepared, l: &Linearised) -> Result<OperatingSummary, AnalysisError> {
    let s = l.orbit.as_ref().map_or(&l.point.state, |o| &o.samples[0]);
    let outputs = output_map(&prep.outputs_at(s)?);
    Ok(OperatingSummary {
        about: if l.orbit.is_some() { "orbit" } else { "static" },
        iterations: l.point.iterations,
        orbit_iterations: l.orbit.as_ref().map(|o| o.iterations),
        free_rotor: l.point.free_rotor,
        acceleration_rad_s2: l.lin.slot.map_or(0.0, |k| l.point.state.x.a[k]),
        angle_averaged: l.lin.angle_averaged,
        speed_rad_s: l.lin.omega,
        speed_rpm: l.lin.omega * 30.0 / PI,
        outputs,
    })
}

/// The modes report of a prepared machine about `about`.
pub fn modes_report(prep: &mut Prepared, about: About) -> Result<ModesReport, AnalysisError> {
    let l = prep.linearise(about)?;
    let modes = prep.modes_of(&l)?;
    let operating_point = summary(prep, &l)?;
    let reduction = prep.equations().reduction();
    Ok(ModesReport {
        machine: prep.machine.name.clone(),
        model: prep.machine.model.id(),
        f_grid: prep.inputs.f_grid,
        excitation: prep.inputs.excitation,
        speed_rad_s: l.lin.omega,
        speed_rpm: l.lin.omega * 30.0 / PI,
        frame: frame_of(prep.machine.model),
        operating_point,
        dofs: l.lin.n,
        states: l.lin.m,
        reduction,
        modes,
        notices: prep.notices.iter().map(|n| n.text.clone()).collect(),
    })
}

/// One sample of a periodic orbit.
#[derive(Clone, Debug, serde::Serialize)]
pub struct OrbitSample {
    /// Rotor angle Θ [rad] (from the stator x axis).
    pub rotor_angle: f64,
    /// Rotor (hub) centre in the stator frame [m].
    pub x: f64,
    pub y: f64,
    /// Journal centre relative to the bearing at the upper and lower guide bearing, stator
    /// frame [m] (tilting-pad machines; the rotor centre otherwise): (x, y).
    pub upper: [f64; 2],
    pub lower: [f64; 2],
    pub bearing_upper_eccentricity: f64,
    pub bearing_lower_eccentricity: f64,
    pub airgap_min: f64,
    /// Resultant bearing force on the rotor [N].
    pub bearing_force: f64,
}

/// The steady periodic orbit of a machine.
#[derive(Clone, Debug, serde::Serialize)]
pub struct OrbitReport {
    pub machine: String,
    pub model: &'static str,
    pub f_grid: f64,
    pub excitation: f64,
    pub speed_rad_s: f64,
    pub speed_rpm: f64,
    /// m_u r Ω² [N].
    pub unbalance_force_n: f64,
    /// Harmonics of the rotation kept and harmonic-balance iterations.
    pub harmonics: usize,
    pub iterations: usize,
    /// Forward and backward synchronous whirl radii of the rotor centre [m], the phase of the
    /// forward one (the centre's angle at rotor angle 0) [rad], the orbit's extreme radii.
    pub forward_radius_m: f64,
    pub forward_phase_rad: f64,
    pub backward_radius_m: f64,
    pub max_radius_m: f64,
    pub min_radius_m: f64,
    /// Mean rotor-centre position over the revolution [m] (the static offset); radii and
    /// samples are about the bearing centre.
    pub mean_x_m: f64,
    pub mean_y_m: f64,
    pub max_bearing_force_n: f64,
    pub min_air_gap_m: f64,
    pub max_bearing_upper_eccentricity: f64,
    pub max_bearing_lower_eccentricity: f64,
    /// Radial clearances of the upper and lower bearing [m] (tilting pads; 0 otherwise), for
    /// the clearance circle of an orbit plot.
    pub clearance_upper_m: f64,
    pub clearance_lower_m: f64,
    pub samples: Vec<OrbitSample>,
}

/// The orbit report of a prepared machine in `harmonics` harmonics, sampled at `points` rotor
/// angles.
pub fn orbit_report(prep: &mut Prepared, harmonics: usize, points: usize) -> Result<OrbitReport, AnalysisError> {
    let (l, orbit) = prep.orbit(harmonics)?;
    orbit_report_of(prep, &l, &orbit, points)
}

/// The report of a computed orbit.
pub fn orbit_report_of(
    prep: &mut Prepared,
    l: &Linearised,
    orbit: &PeriodicOrbit,
    points: usize,
) -> Result<OrbitReport, AnalysisError> {
    use num_complex::Complex64;
    let points = points.max(8);
    let n = l.lin.n;
    let slot = l.lin.slot;
    let base = &l.point.state;
    let mut samples = Vec::with_capacity(points);
    let (mut cf, mut cb, mut mean) = (
        Complex64::new(0.0, 0.0),
        Complex64::new(0.0, 0.0),
        Complex64::new(0.0, 0.0),
    );
    for k in 0..points {
        let phi = 2.0 * PI * k as f64 / points as f64;
        let s = super::periodic::state_at_phase(base, &orbit.harmonics, n, orbit.omega, phi, slot);
        let o = prep.outputs_at(&s)?;
        let th = s.theta;
        // the rotor centre about the bearing centre (the rim's outputs add a static eccentricity)
        let ecc = prep.static_eccentricity();
        let z = Complex64::new(o.shaft_x - ecc[0], o.shaft_y - ecc[1]);
        cf += z * Complex64::from_polar(1.0, -th) / points as f64;
        cb += z * Complex64::from_polar(1.0, th) / points as f64;
        mean += z / points as f64;
        let (cu, cl) = prep.clearances();
        let journal = |c: f64, eps: f64, alpha: f64| {
            if c > 0.0 {
                [c * eps * alpha.cos(), c * eps * alpha.sin()]
            } else {
                [z.re, z.im]
            }
        };
        let upper = journal(cu, o.bearing_upper_eccentricity, o.bearing_upper_load_angle);
        let lower = journal(cl, o.bearing_lower_eccentricity, o.bearing_lower_load_angle);
        samples.push(OrbitSample {
            rotor_angle: th,
            x: z.re,
            y: z.im,
            upper,
            lower,
            bearing_upper_eccentricity: o.bearing_upper_eccentricity,
            bearing_lower_eccentricity: o.bearing_lower_eccentricity,
            airgap_min: o.airgap_min,
            bearing_force: o.bearing_fx.hypot(o.bearing_fy),
        });
    }
    let r = |s: &OrbitSample| s.x.hypot(s.y);
    let fold = |f: fn(f64, f64) -> f64, init: f64, g: &dyn Fn(&OrbitSample) -> f64| samples.iter().map(g).fold(init, f);
    let (clu, cll) = prep.clearances();
    Ok(OrbitReport {
        machine: prep.machine.name.clone(),
        model: prep.machine.model.id(),
        f_grid: prep.inputs.f_grid,
        excitation: prep.inputs.excitation,
        speed_rad_s: l.lin.omega,
        speed_rpm: l.lin.omega * 30.0 / PI,
        unbalance_force_n: prep.unbalance_force(l.lin.omega),
        harmonics: orbit.harmonics.len() - 1,
        iterations: orbit.iterations,
        forward_radius_m: cf.norm(),
        forward_phase_rad: cf.arg(),
        backward_radius_m: cb.norm(),
        max_radius_m: fold(f64::max, 0.0, &r),
        min_radius_m: fold(f64::min, f64::INFINITY, &r),
        mean_x_m: mean.re,
        mean_y_m: mean.im,
        max_bearing_force_n: fold(f64::max, 0.0, &|s| s.bearing_force),
        min_air_gap_m: fold(f64::min, f64::INFINITY, &|s| s.airgap_min),
        max_bearing_upper_eccentricity: fold(f64::max, 0.0, &|s| s.bearing_upper_eccentricity),
        max_bearing_lower_eccentricity: fold(f64::max, 0.0, &|s| s.bearing_lower_eccentricity),
        clearance_upper_m: clu,
        clearance_lower_m: cll,
        samples,
    })
}
