//! The operating point of an analysis and the machine it belongs to.
//!
//! A [`Prepared`] machine is built and initialised exactly as `simulate` and the FMU build and
//! initialise it ([`crate::sim::build`], [`crate::sim::MachineSim::initialize`] at the
//! analysis's inputs), so a machine the time domain refuses — statically unstable on its
//! tilting pads, a closed air gap, a singular static problem — is refused by every analysis
//! with the same reason, and every analysis works on the time-domain model's own equations
//! ([`crate::sim::equations::Equations`]).
//!
//! # The static operating point
//! The state about which the analyses linearise: the rotor-angle mean of the residual set to
//! zero, R̄(q, q̇ = 0, q̈ = 0, y, ẏ = 0) = (1/N) Σ R(Θ_k) = 0 over [`ANGLE_SAMPLES`] angles of a
//! revolution, solved by Newton with the (finite-difference, rotor-angle mean) tangent from the
//! state `initialize` set, within [`limits::OPERATING_POINT_MAX_ITERATIONS`], each step halved
//! (at most [`limits::LINE_SEARCH_HALVINGS`] times) while it leaves the model's validity
//! (`Dynamics::admissible`: journal inside the bearing map, air gap open) or does not reduce
//! |R̄|. It is where the static radial loads put the rotor: a vertical machine has no weight on
//! its guide bearings, so the journals sit where the mean magnetic pull of a static
//! eccentricity or of the stator's shape, and the preloads, put them (on the rim's hub axes the
//! unbalance is a static load too). The rotating loads (unbalance in the stator frame, the
//! periodic part of the shape loads) average out; they are the forcing of `orbit`.
//!
//! Rotor slot (speed state): synchronised on a synchronising torque, the lead ψ is solved for
//! with the rest (T_el(ψ) = T_hyd plus the mean bearing and magnetic torques); without one
//! (breaker open, no excitation or tangential stiffness) ψ is free and the rotor row gives the
//! acceleration Ω̇ instead — a quasi-static point at the speed of the start (`init.speed`).

use super::linear::{jacobian, mean_residual, AnalysisError, ANGLE_SAMPLES};
use crate::limits;
use crate::machine::Machine;
use crate::params::ParamValues;
use crate::sim::equations::Equations;
use crate::sim::{self, Inputs, MachineSim, Notice};
use crate::solver::stepper::State;
use nalgebra::{DMatrix, DVector};

/// A machine built and initialised as the time domain does, ready for the analyses.
pub struct Prepared {
    pub machine: Machine,
    pub values: ParamValues,
    pub inputs: Inputs,
    pub sim: Box<dyn MachineSim>,
    /// Notices of the initialisation (e.g. why no steady start).
    pub notices: Vec<Notice>,
}

/// The static operating point and how it was found.
#[derive(Clone, Debug)]
pub struct OperatingPoint {
    pub state: State,
    /// Newton iterations used.
    pub iterations: usize,
    /// The rotor row gives Ω̇ (no synchronising torque): the point is quasi-static.
    pub free_rotor: bool,
}

impl Prepared {
    /// Build the machine with `values` and initialise it at `inputs` (at t = 0), as `simulate`
    /// does; its refusals are the analysis's.
    pub fn new(machine: &Machine, values: &ParamValues, inputs: &Inputs) -> Result<Prepared, AnalysisError> {
        let mut sim = sim::build(machine, values).map_err(|e| AnalysisError::Refused(e.to_string()))?;
        let notices = sim
            .initialize(0.0, inputs)
            .map_err(|e| AnalysisError::Refused(e.to_string()))?;
        Ok(Prepared {
            machine: machine.clone(),
            values: values.clone(),
            inputs: *inputs,
            sim,
            notices,
        })
    }

    /// Initialise again at other inputs (a Campbell point), with the same refusals.
    pub fn reinitialize(&mut self, inputs: &Inputs) -> Result<(), AnalysisError> {
        self.notices = self
            .sim
            .initialize(0.0, inputs)
            .map_err(|e| AnalysisError::Refused(e.to_string()))?;
        self.inputs = *inputs;
        Ok(())
    }

    pub fn equations(&mut self) -> &mut dyn Equations {
        self.sim.equations()
    }

    /// The static operating point (module doc) from the initialised state.
    pub fn static_point(&mut self) -> Result<OperatingPoint, AnalysisError> {
        let sys = self.sim.equations();
        let start = sys.state_now().into_owned();
        static_point(sys, &start)
    }
}

/// A rotor whose lead has less restoring stiffness than this fraction of J·ω_c² is free
/// ([`static_point`]).
pub const FREE_ROTOR_RATIO: f64 = 1e-8;

/// Largest scaled correction |δz_i|/scale_i.
fn scaled_norm(dz: &DVector<f64>, scale: &[f64]) -> f64 {
    dz.iter().zip(scale).map(|(d, s)| d.abs() / s).fold(0.0, f64::max)
}

/// Newton for R̄ = 0 from `start` (module doc). The unknowns are q (with the rotor slot's
/// lead replaced by its acceleration when the rotor is free) and y; q̇ and q̈ are zero but in
/// the rotor slot, whose slip (the speed) is kept.
pub fn static_point(sys: &mut dyn Equations, start: &State) -> Result<OperatingPoint, AnalysisError> {
    let (n, m) = (start.x.q.len(), start.y.len());
    let slot = sys.rotor_slot();
    let u = sys.unknowns();
    let mut s = start.clone();
    s.x.v.fill(0.0);
    s.x.a.fill(0.0);
    s.yd.fill(0.0);
    if let Some(k) = slot {
        s.x.v[k] = start.x.v[k];
    }
    let sc = |x: f64| if x.is_finite() && x > 0.0 { x } else { 1.0 };
    let mut scale: Vec<f64> = u
        .dofs
        .iter()
        .map(|d| sc(d.scale))
        .chain(u.states.iter().map(|d| sc(d.scale)))
        .collect();
    // reset the admissibility record (e.g. the largest journal eccentricity seen)
    let _ = sys.admissible(&s);
    let mut free_rotor = false;
    let mut last = f64::INFINITY;
    for it in 0..limits::OPERATING_POINT_MAX_ITERATIONS {
        let r = mean_residual(sys, &s)?;
        let (j, _) = jacobian(sys, &s)?;
        // unknown columns: ∂R̄/∂q (or ∂R̄/∂a in the free rotor slot), ∂R̄/∂y
        let mut ju = DMatrix::zeros(n + m, n + m);
        ju.view_mut((0, 0), (n + m, n)).copy_from(&j.view((0, 0), (n + m, n)));
        ju.view_mut((0, n), (n + m, m))
            .copy_from(&j.view((0, 3 * n), (n + m, m)));
        if let Some(k) = slot {
            let mass = j[(k, 2 * n + k)].abs().max(1e-300);
            // no restoring torque on the lead: free. "None" is relative to the inertia at the
            // frequency scale ω_c = max(Ω, 1 rad/s): a synchronising stiffness below
            // FREE_ROTOR_RATIO·J·ω_c² (an electromechanical frequency below 1e-4 ω_c) is the
            // round-off of the rotor-angle mean of the Θ-dependent loads (unbalance ∝ Ω²), not
            // a torque
            let wc = super::linear::speed_of(sys, &s).abs().max(1.0);
            if it == 0 && j.column(k).amax() <= FREE_ROTOR_RATIO * mass * wc * wc {
                free_rotor = true;
                scale[k] = sc(mass.recip() * (r[k].abs() + 1.0)).max(1e-12);
            }
            if free_rotor {
                ju.set_column(k, &j.column(2 * n + k));
            }
        }
        let lu = ju.clone().lu();
        let dz = lu.solve(&(-&r)).filter(|d| d.iter().all(|x| x.is_finite())).ok_or_else(|| {
            AnalysisError::OperatingPoint(
                "the static equilibrium is singular: a DOF has no restoring stiffness (a free-floating hub or rim, a DOF without support)".into(),
            )
        })?;
        let size = scaled_norm(&dz, &scale);
        if size <= 1e-11 {
            return Ok(OperatingPoint {
                state: s,
                iterations: it,
                free_rotor,
            });
        }
        // step, halved while inadmissible or not reducing the mean residual
        let r0 = r.norm();
        let mut step = 1.0;
        let mut accepted = None;
        for _ in 0..=limits::LINE_SEARCH_HALVINGS {
            let mut trial = s.clone();
            apply(&mut trial, &dz, step, n, slot, free_rotor);
            let ok = match mean_residual(sys, &trial) {
                Ok(rt) => sys.admissible(&trial).is_ok() && (rt.norm() <= r0 || size * step <= 1e-6),
                Err(_) => false,
            };
            if ok {
                accepted = Some(trial);
                break;
            }
            step *= 0.5;
        }
        match accepted {
            Some(t) => s = t,
            None => {
                return Err(AnalysisError::OperatingPoint(format!(
                    "no static equilibrium: every Newton step from the current state leaves the model's validity (bearing map, air gap) or increases the mean residual (|R| = {r0:.4e}) — the machine's static loads exceed its support"
                )))
            }
        }
        last = size * step;
    }
    Err(AnalysisError::OperatingPoint(format!(
        "no static equilibrium within {} Newton iterations (limits::OPERATING_POINT_MAX_ITERATIONS): last scaled correction {last:.3e}",
        limits::OPERATING_POINT_MAX_ITERATIONS
    )))
}

/// s ← s + step·dz on the unknowns (q or the slot's acceleration, then y).
fn apply(s: &mut State, dz: &DVector<f64>, step: f64, n: usize, slot: Option<usize>, free_rotor: bool) {
    for i in 0..n {
        if free_rotor && Some(i) == slot {
            s.x.a[i] += step * dz[i];
        } else {
            s.x.q[i] += step * dz[i];
            if Some(i) == slot {
                s.theta += step * dz[i];
            }
        }
    }
    for i in 0..s.y.len() {
        s.y[i] += step * dz[n + i];
    }
}

/// The rotor angles of the samples of a revolution starting at `theta`.
pub fn revolution(theta: f64) -> impl Iterator<Item = f64> {
    (0..ANGLE_SAMPLES).map(move |k| theta + 2.0 * std::f64::consts::PI * k as f64 / ANGLE_SAMPLES as f64)
}

/// About which state the analyses linearise.
#[derive(Clone, Copy, Debug, PartialEq)]
pub enum About {
    /// The static operating point (module doc): the default.
    Static,
    /// The running orbit: the tangent averaged along the steady periodic orbit
    /// ([`super::periodic`]) in `harmonics` harmonics of the rotation.
    Orbit { harmonics: usize },
}

/// Samples per revolution of a periodic orbit of `harmonics` harmonics: at least
/// [`ANGLE_SAMPLES`] and four per period of the highest harmonic.
pub fn orbit_samples(harmonics: usize) -> usize {
    ANGLE_SAMPLES.max(4 * harmonics + 4)
}

/// A machine's linearisation and where it was taken.
#[derive(Clone, Debug)]
pub struct Linearised {
    pub lin: super::linear::LinearSystem,
    pub point: OperatingPoint,
    /// The orbit, when linearised about it.
    pub orbit: Option<super::periodic::PeriodicOrbit>,
}

impl Prepared {
    /// The linearisation about the static point or the running orbit.
    pub fn linearise(&mut self, about: About) -> Result<Linearised, AnalysisError> {
        let point = self.static_point()?;
        let sys = self.sim.equations();
        let lin = super::linear::LinearSystem::at(sys, &point.state)?;
        match about {
            About::Static => Ok(Linearised {
                lin,
                point,
                orbit: None,
            }),
            About::Orbit { harmonics } => {
                let orbit = self.periodic(&point, &lin, harmonics)?;
                let sys = self.sim.equations();
                let lin = super::periodic::orbit_tangent(sys, &orbit.samples, &point.state)?;
                Ok(Linearised {
                    lin,
                    point,
                    orbit: Some(orbit),
                })
            }
        }
    }

    /// The steady periodic orbit in `harmonics` harmonics about the static point.
    pub fn orbit(&mut self, harmonics: usize) -> Result<(Linearised, super::periodic::PeriodicOrbit), AnalysisError> {
        let l = self.linearise(About::Static)?;
        let o = self.periodic(&l.point, &l.lin, harmonics)?;
        Ok((l, o))
    }

    /// The harmonic balance from the time domain's next revolution (after the initialisation's
    /// steady start), or from the static point when that revolution cannot be run.
    fn periodic(
        &mut self,
        point: &OperatingPoint,
        lin: &super::linear::LinearSystem,
        harmonics: usize,
    ) -> Result<super::periodic::PeriodicOrbit, AnalysisError> {
        let nsamp = orbit_samples(harmonics);
        let guess = self
            .revolution(nsamp)
            .map(|ss| super::periodic::harmonics_of(&ss, harmonics));
        let sys = self.sim.equations();
        super::periodic::periodic_orbit(sys, &point.state, lin, harmonics, nsamp, point.free_rotor, guess)
    }

    /// `nsamp` states of one revolution of the reference angle run by the time domain from the
    /// initialised state (on a copy of the machine); `None` when the speed is zero or a step fails.
    pub fn revolution(&mut self, nsamp: usize) -> Option<Vec<State>> {
        let omega = self.sim.equations().reference_speed();
        if omega.is_nan() || omega <= 0.0 {
            return None;
        }
        let mut run = self.sim.clone_box();
        let h = 2.0 * std::f64::consts::PI / omega / nsamp as f64;
        let mut out = Vec::with_capacity(nsamp);
        for _ in 0..nsamp {
            out.push(run.equations().state_now().into_owned());
            run.step(h, &self.inputs).ok()?;
        }
        Some(out)
    }

    /// The named modes of the linearisation `l`.
    pub fn modes_of(&mut self, l: &Linearised) -> Result<Vec<super::modal::Mode>, AnalysisError> {
        let layout = self.sim.equations().layout();
        super::modal::modes(&l.lin, &layout)
    }

    /// The outputs of the machine at the state `s` (the time domain's output laws).
    pub fn outputs_at(&mut self, s: &State) -> Result<sim::Outputs, AnalysisError> {
        let saved = self.sim.equations().state_now().into_owned();
        self.sim
            .equations()
            .replace_state(s.clone())
            .map_err(|e| AnalysisError::Residual(e.to_string()))?;
        let o = self.sim.outputs();
        self.sim
            .equations()
            .replace_state(saved)
            .map_err(|e| AnalysisError::Residual(e.to_string()))?;
        Ok(o)
    }
}

impl Prepared {
    /// The static eccentricity of the bearing centre from the stator centre [m] (the rim's
    /// `stator.eccentricity_x/y`, which its shaft outputs include; 0 for the others).
    pub fn static_eccentricity(&self) -> [f64; 2] {
        if self.machine.model == crate::machine::ModelKind::FlexibleRim {
            let g = |k: &str| self.values.0.get(k).copied().unwrap_or(0.0);
            [g("stator.eccentricity_x"), g("stator.eccentricity_y")]
        } else {
            [0.0; 2]
        }
    }

    /// Radial clearances of the upper and lower guide bearing [m] (0: linear bearings).
    pub fn clearances(&mut self) -> (f64, f64) {
        let [u, l] = self.sim.equations().bearing_clearances();
        (u, l)
    }

    /// Unbalance force m_u r Ω² at speed Ω [N].
    pub fn unbalance_force(&self, omega: f64) -> f64 {
        let g = |k: &str| self.values.0.get(k).copied().unwrap_or(0.0);
        g("unbalance.mass") * g("unbalance.radius") * omega * omega
    }
}
