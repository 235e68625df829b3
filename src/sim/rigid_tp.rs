//! The rigid 4-DOF machine with tilting-pad guide bearings (`bearing.model = 1`): journal
//! DOFs at bearings a and b (`mechanics::rigid4dof_journals`), Paper A's force law on each
//! journal (`bearing::force`) in the one stepper ([`crate::solver::stepper`]) with its exact
//! tangent in the dense 8 × 8 Newton tangent (fresh at every sub-step), sub-steps no longer
//! than `solver.max_step` and 1/480 of a revolution. The magnetic loads beyond −e²K_m q
//! (shapes, the Maxwell law) are in the same Newton residual at the intermediate point (the
//! Maxwell remainder is not in the tangent; its stiffness is small against the bearings' and
//! the iteration contracts fast). A sub-step whose journal left a bearing's coefficient map or
//! that closed the air gap is discarded.
//! Speed ω = 4π f_grid / n as the linear machine; the bearing maps are computed at the
//! speed of the initial f_grid and scaled with ω (exact for the isoviscous film).
//! Start: at rest, then (with `init.steady_state`) 40 revolutions before t0.
//!
//! The speed is imposed here (not a state, unlike the linear-bearing machine of
//! [`super::rigid`]): the inputs T_hyd and breaker are not used, T_el and P_el stay 0.

use super::*;
use crate::bearing::coupling::{AttachedBearing, JournalForces};
use crate::bearing::force::BearingState;
use crate::bearing::force::JournalForce;
use crate::bearing::map_cache::MapContext;
use crate::bytes::{Reader, Writer};
use crate::mechanics::rigid4dof::magnetic::RigidMagnetics;
use crate::mechanics::rigid4dof::Rigid4DofParams;
use crate::mechanics::rigid4dof_journals::NDOF;
use crate::solver::genalpha::Kinematics;
use crate::solver::stepper::Refactorisation;
use crate::solver::stepper::{Coefficients, Point};
use nalgebra::{DMatrix, DVector, SMatrix, SVector, Vector2, Vector4, LU, U8};
use std::sync::Arc;

type V8 = SVector<f64, NDOF>;
type M8 = SMatrix<f64, NDOF, NDOF>;

/// Sub-steps per revolution at least.
const STEPS_PER_REVOLUTION: f64 = 480.0;

#[derive(Clone)]
pub struct RigidTiltingPadSim {
    pub p: Rigid4DofParams,
    settings: SolverSettings,
    journal_mass: f64,
    /// Time, rotor angle Θ = ω t, the 8 DOFs (rotor, then the journals).
    int: Integration,
    inputs: Inputs,
    pub forces: JournalForces,
    /// Magnetic loads beyond −e²K_m q (shapes, Maxwell law), [`RigidMagnetics::residual_force`].
    mag: RigidMagnetics,
    /// M, C, K at the current inputs, and the factorised tangent of the stepper.
    mats: (DMatrix<f64>, DMatrix<f64>, DMatrix<f64>),
    /// M, G (per unit speed), K at the current excitation, and the journal maps B, fixed size.
    m8: M8,
    g8: M8,
    k8: M8,
    b8: [SMatrix<f64, 2, NDOF>; 2],
    lu: Option<LU<f64, U8, U8>>,
    /// Largest ε seen by the kernel since the last admissibility check.
    max_eps: f64,
}

impl RigidTiltingPadSim {
    pub fn new(
        p: Rigid4DofParams,
        settings: SolverSettings,
        journal_mass: f64,
        upper: Arc<dyn JournalForce>,
        lower: Arc<dyn JournalForce>,
    ) -> Self {
        let [ba, bb] = p.journal_maps();
        let b8 = [
            SMatrix::<f64, 2, NDOF>::from_fn(|i, j| ba[(i, j)]),
            SMatrix::<f64, 2, NDOF>::from_fn(|i, j| bb[(i, j)]),
        ];
        let g = p.journal_gyroscopic();
        let mut sim = RigidTiltingPadSim {
            forces: JournalForces::new(
                vec![
                    AttachedBearing { law: upper, b: ba },
                    AttachedBearing { law: lower, b: bb },
                ],
                0.0,
            ),
            int: Integration::new(&settings, Refactorisation::across_steps(), State::zeros(NDOF, 0)),
            settings,
            journal_mass,
            inputs: Inputs::default(),
            mag: RigidMagnetics::linear_of(&p),
            mats: (DMatrix::zeros(0, 0), DMatrix::zeros(0, 0), DMatrix::zeros(0, 0)),
            m8: M8::zeros(),
            g8: M8::from_fn(|i, j| g[(i, j)]),
            k8: M8::zeros(),
            b8,
            lu: None,
            max_eps: 0.0,
            p,
        };
        sim.set_inputs(&Inputs::default());
        sim
    }

    /// Take the inputs: the matrices at their speed and excitation.
    fn set_inputs(&mut self, inputs: &Inputs) {
        self.inputs = *inputs;
        let omega = self.p.speed(inputs.f_grid);
        self.forces.omega = omega;
        self.mats = (
            self.p.journal_mass_matrix(self.journal_mass),
            self.p.journal_gyroscopic() * omega,
            self.p.journal_stiffness(inputs.excitation),
        );
        let (m, _, k) = &self.mats;
        self.m8 = M8::from_fn(|i, j| m[(i, j)]);
        self.k8 = M8::from_fn(|i, j| k[(i, j)]);
    }

    /// Both bearings' law at (q, v) and speed ω (the largest ε is kept for the range check).
    fn bearings(&mut self, q: &V8, v: &V8, omega: f64) -> [BearingState; 2] {
        let st = |i: usize| {
            let (e, ed) = (self.b8[i] * q, self.b8[i] * v);
            self.forces.bearings[i]
                .law
                .evaluate([e[0], e[1]], [ed[0], ed[1]], omega)
        };
        let s = [st(0), st(1)];
        self.max_eps = self.max_eps.max(s[0].eps).max(s[1].eps);
        s
    }

    /// M a + ω_ref G v + K q − F_unbalance(Θ) − Σ Bᵀ F − (Q_mag − e²K_m q), the bearings'
    /// states given.
    fn residual_with(&self, at: &Point, st: &[BearingState; 2], out: &mut DVector<f64>) -> Result<(), String> {
        let (q, v, a) = (
            V8::from_column_slice(at.q.as_slice()),
            V8::from_column_slice(at.v.as_slice()),
            V8::from_column_slice(at.a.as_slice()),
        );
        let omega = at.omega_ref;
        let mut r = self.m8 * a + self.g8 * v * omega + self.k8 * q;
        let fu = self.p.unbalance_force(at.theta, omega);
        let q4 = Vector4::new(q[0], q[1], q[2], q[3]);
        let fm = self
            .mag
            .residual_force(&q4, at.theta, self.inputs.excitation)
            .map_err(|e| format!("rotor-stator contact: {e}"))?;
        for i in 0..4 {
            r[i] -= fu[i] + fm[i];
        }
        for (b, s) in self.b8.iter().zip(st) {
            r -= b.transpose() * Vector2::new(s.force[0], s.force[1]);
        }
        out.as_mut_slice().copy_from_slice(r.as_slice());
        Ok(())
    }

    /// c_a M + c_v ω_ref G + c_q K − Σ Bᵀ(c_q ∂F/∂e + c_v ∂F/∂ė)B, factorised.
    fn factorise_with(&mut self, at: &Point, c: &Coefficients, st: &[BearingState; 2]) -> Result<(), String> {
        let mut j = self.m8 * c.a + self.g8 * (c.v * at.omega_ref) + self.k8 * c.q;
        for (b, s) in self.b8.iter().zip(st) {
            j -= b.transpose() * (s.dfde * c.q + s.dfdv * c.v) * b;
        }
        let lu = j.lu();
        if !lu.is_invertible() {
            return Err("integration failed: effective matrix is singular".into());
        }
        self.lu = Some(lu);
        Ok(())
    }

    /// Use these magnetic loads (model, shapes) instead of the linear law without shapes.
    pub fn with_magnetics(mut self, mag: RigidMagnetics) -> Self {
        self.mag = mag;
        self
    }

    pub fn from_values(
        values: &ParamValues,
        machine: &crate::machine::Machine,
        settings: SolverSettings,
    ) -> Result<Self, SimError> {
        Self::from_values_in(values, machine, settings, &mut MapContext::none())
    }

    /// [`RigidTiltingPadSim::from_values`] with the maps shared in the process or read from
    /// `ctx.dir`.
    pub fn from_values_in(
        values: &ParamValues,
        machine: &crate::machine::Machine,
        settings: SolverSettings,
        ctx: &mut MapContext,
    ) -> Result<Self, SimError> {
        let p = Rigid4DofParams::from_values(values)?;
        let jm = values.get(&crate::mechanics::rigid4dof::spec::JOURNAL_MASS)?;
        let omega_ref = p.speed(Inputs::default().f_grid);
        let [fu, fl] = crate::bearing::spec::bearing_pair(values, &machine.bearing_coefficients, omega_ref, ctx)?;
        Ok(Self::new(p, settings, jm, fu, fl))
    }

    /// Refuse, at initialisation and with the reason, a bearing geometry that cannot support
    /// this machine (e.g. the default Paper A rig bearing under a 98 t rotor): (1) static
    /// stability with the bearings' centre stiffness K_T(0) at the journals — the symmetric
    /// part of the 8-DOF stiffness (shaft, −e²K_m, bearings) must be positive definite, else
    /// the magnetic pull drives the rotor off the centre; (2) load capacity — each bearing's
    /// film force on a synchronous orbit at the edge of its coefficient map (the smallest over
    /// load angles) must exceed its static share of the unbalance force, (1 − α)F at a and αF
    /// at b (lever rule, rotor at αL below a). Both are necessary conditions; the run-time range
    /// check (`eccentricity beyond the bearing map`) remains.
    pub fn check_support(&self, omega: f64, excitation: f64) -> Result<(), SimError> {
        let refuse = |m: String| SimError::Param(ParamError::Inconsistent(m));
        let mut k = self.p.journal_stiffness(excitation);
        let mut kc = Vec::new();
        for (i, b) in self.forces.bearings.iter().enumerate() {
            let s = b.law.evaluate([0.0, 0.0], [0.0, 0.0], omega);
            kc.push(0.5 * s.k_fixed.trace());
            for r in 0..2 {
                for c in 0..2 {
                    k[(4 + 2 * i + r, 4 + 2 * i + c)] += s.k_fixed[(r, c)];
                }
            }
        }
        let ks = (&k + k.transpose()) * 0.5;
        let lmin = ks.symmetric_eigenvalues().min();
        if lmin <= 0.0 {
            return Err(refuse(format!(
                "tilting-pad bearings: the machine is statically unstable at {omega:.4} rad/s, excitation {excitation}: the magnetic stiffness e^2 k_m = {:.4e} N/m exceeds the support of the shaft on the bearings (centre stiffness upper {:.4e}, lower {:.4e} N/m); the bearing geometry (bearing.upper.*, bearing.lower.*) does not fit this machine",
                excitation * excitation * self.p.k_m,
                kc[0],
                kc[1]
            )));
        }
        let fu = self.p.unbalance_amplitude(omega);
        for (i, (b, share)) in self
            .forces
            .bearings
            .iter()
            .zip([1.0 - self.p.alpha, self.p.alpha])
            .enumerate()
        {
            let lim = b.law.eps_max();
            // radial clearance from the law's own ε = |e|/c_b (laws without a map: no check)
            let eps_probe = b.law.evaluate([1e-9, 0.0], [0.0, 0.0], omega).eps;
            if !lim.is_finite() || eps_probe.is_nan() || eps_probe <= 0.0 {
                continue;
            }
            let cb = 1e-9 / eps_probe;
            let cap = (0..32)
                .map(|m| {
                    let a = 2.0 * std::f64::consts::PI * m as f64 / 32.0;
                    let r = lim * cb;
                    let e = [r * a.cos(), r * a.sin()];
                    let f = b.law.evaluate(e, [-omega * e[1], omega * e[0]], omega).force;
                    f[0].hypot(f[1])
                })
                .fold(f64::INFINITY, f64::min);
            if share * fu > cap {
                return Err(refuse(format!(
                    "tilting-pad bearing {}: its share of the unbalance force, {:.4e} N, exceeds the film force {cap:.4e} N at the edge of its coefficient map (eccentricity ratio {lim}) at {omega:.4} rad/s; the bearing geometry does not fit this machine",
                    ["upper", "lower"][i],
                    share * fu
                )));
            }
        }
        Ok(())
    }

    pub fn state(&self) -> &Kinematics {
        &self.int.state.x
    }

    fn set_acceleration(&mut self) -> Result<(), SimError> {
        let t = self.int.state.t;
        self.make_consistent()
            .map_err(|reason| SimError::Discard { time: t, reason })
    }
}

impl Dynamics for RigidTiltingPadSim {
    fn reference_speed(&self) -> f64 {
        self.p.speed(self.inputs.f_grid)
    }

    /// M a + C v + K q − F_unbalance(Θ) − Σ Bᵀ F(B q, B v) − (Q_mag − e²K_m q), at the
    /// point's speed.
    fn residual(&mut self, at: &Point) -> Result<DVector<f64>, String> {
        let mut out = DVector::zeros(NDOF);
        self.residual_into(at, &mut out)?;
        Ok(out)
    }

    fn residual_into(&mut self, at: &Point, out: &mut DVector<f64>) -> Result<(), String> {
        let (q, v) = (
            V8::from_column_slice(at.q.as_slice()),
            V8::from_column_slice(at.v.as_slice()),
        );
        let st = self.bearings(&q, &v, at.omega_ref);
        self.residual_with(at, &st, out)
    }

    fn factorise(&mut self, at: &Point, co: &Coefficients) -> Result<(), String> {
        let (q, v) = (
            V8::from_column_slice(at.q.as_slice()),
            V8::from_column_slice(at.v.as_slice()),
        );
        let st = self.bearings(&q, &v, at.omega_ref);
        self.factorise_with(at, co, &st)
    }

    fn factorise_residual(&mut self, at: &Point, co: &Coefficients, out: &mut DVector<f64>) -> Result<(), String> {
        let (q, v) = (
            V8::from_column_slice(at.q.as_slice()),
            V8::from_column_slice(at.v.as_slice()),
        );
        let st = self.bearings(&q, &v, at.omega_ref);
        self.factorise_with(at, co, &st)?;
        self.residual_with(at, &st, out)
    }

    fn solve(&mut self, r: &DVector<f64>) -> Result<DVector<f64>, String> {
        let mut x = r.clone();
        self.solve_in_place(&mut x)?;
        Ok(x)
    }

    fn solve_in_place(&mut self, r: &mut DVector<f64>) -> Result<(), String> {
        let lu = self.lu.as_ref().ok_or("no factorised tangent")?;
        let mut x = V8::from_column_slice(r.as_slice());
        if !lu.solve_mut(&mut x) {
            return Err("integration failed: effective matrix is singular".into());
        }
        r.as_mut_slice().copy_from_slice(x.as_slice());
        Ok(())
    }

    /// The speed (imposed: ω = 4π f_grid/n) against itself: the bearings' tangent scales
    /// with it.
    fn drift(&self, _q: &DVector<f64>, _v: &DVector<f64>) -> Option<(f64, f64)> {
        let w = self.reference_speed();
        Some((w, w.abs()))
    }

    /// The journals inside the bearing maps at every evaluation of the sub-step, the air gap
    /// open at its end.
    fn admissible(&mut self, s: &State) -> Result<(), String> {
        let eps = std::mem::take(&mut self.max_eps).max(self.forces.take_max_eps());
        let lim = self.forces.eps_limit();
        if eps > lim {
            return Err(format!(
                "journal eccentricity ratio {eps:.4} beyond the bearing coefficient map ({lim:.4})"
            ));
        }
        let q4 = Vector4::new(s.x.q[0], s.x.q[1], s.x.q[2], s.x.q[3]);
        if self.mag.may_touch(&q4) {
            let (gap, at) = self.mag.min_gap(&q4, s.theta);
            if gap <= 0.0 {
                return Err(format!(
                    "rotor-stator contact: the smallest air gap {gap:.4e} m (at {at:.4} rad) has closed (nominal {:.4e} m)",
                    self.p.air_gap()
                ));
            }
        }
        Ok(())
    }
}

impl Integrated for RigidTiltingPadSim {
    fn integration(&mut self) -> &mut Integration {
        &mut self.int
    }

    /// `solver.max_step`, and 480 sub-steps per revolution.
    fn max_substep(&self) -> f64 {
        let omega = self.p.speed(self.inputs.f_grid);
        let rev = if omega > 0.0 {
            2.0 * std::f64::consts::PI / omega / STEPS_PER_REVOLUTION
        } else {
            f64::INFINITY
        };
        self.settings.max_step.min(rev)
    }
}

impl MachineSim for RigidTiltingPadSim {
    fn kind(&self) -> ModelKind {
        ModelKind::Rigid4Dof
    }

    fn initialize(&mut self, t0: f64, inputs: &Inputs) -> Result<Vec<Notice>, SimError> {
        super::rigid::check_inputs(inputs)?;
        self.set_inputs(inputs);
        self.int.state = State::zeros(NDOF, 0);
        let omega = self.p.speed(inputs.f_grid);
        self.check_support(omega, inputs.excitation)?;
        self.set_acceleration()?;
        let mut notices = Vec::new();
        if self.settings.steady_start && omega > 0.0 {
            let t_pre = super::rig::PREROLL_REVOLUTIONS * 2.0 * std::f64::consts::PI / omega;
            self.check_step(t_pre).map_err(|e| {
                SimError::Input(format!(
                    "the start's pre-roll of {} revolutions: {e}",
                    super::rig::PREROLL_REVOLUTIONS
                ))
            })?;
            self.advance(t_pre)?;
            notices.push(Notice {
                warning: false,
                text: format!(
                    "tilting-pad bearings: {} revolutions run before t0 to reach the periodic orbit",
                    super::rig::PREROLL_REVOLUTIONS
                ),
            });
        }
        self.int.state.t = t0;
        let o = self.outputs();
        crate::machine::initial_air_gap(o.airgap_min, o.airgap_min_angle, self.p.air_gap())?;
        Ok(notices)
    }

    // holds the inputs over the step (the rates are for the machines with the electrical side)
    fn step_with_rates(&mut self, h: f64, inputs: &Inputs, _rates: &InputRates) -> Result<(), SimError> {
        super::rigid::check_inputs(inputs)?;
        let old = self.inputs;
        // the matrices are rebuilt only when the inputs change (a step allocates nothing)
        let changed = *inputs != old;
        if changed {
            self.set_inputs(inputs);
        }
        if let Err(e) = self.check_step(h) {
            if changed {
                self.set_inputs(&old);
            }
            return Err(e);
        }
        if changed {
            if inputs.excitation != old.excitation {
                // the magnetic stiffness of the tangent changes
                self.int.stepper.invalidate();
            }
            self.set_acceleration()?;
        }
        self.advance(h)
    }

    fn time(&self) -> f64 {
        self.int.state.t
    }

    fn array_output(&self, which: super::ArrayId, out: &mut Vec<f64>) {
        if let Some(i) = super::arrays::pad_bearing(which) {
            self.forces.pad_forces(i, &self.int.state.x.q, out);
            return;
        }
        let q = &self.int.state.x.q;
        let q4 = Vector4::new(q[0], q[1], q[2], q[3]);
        super::arrays::rigid_array(which, &self.mag, &q4, self.int.state.theta, self.inputs.excitation, out);
    }

    fn outputs(&self) -> Outputs {
        let q = &self.int.state.x.q;
        let q4 = Vector4::new(q[0], q[1], q[2], q[3]);
        let e2 = self.inputs.excitation * self.inputs.excitation;
        let fm = self
            .mag
            .force(&q4, self.int.state.theta, self.inputs.excitation)
            .unwrap_or_else(|_| self.p.magnetic_stiffness() * q4 * e2);
        let (gap_min, dir) = self.mag.min_gap(&q4, self.int.state.theta);
        let sa = self.forces.state(0, &self.int.state.x.q, &self.int.state.x.v);
        let sb = self.forces.state(1, &self.int.state.x.q, &self.int.state.x.v);
        // film forces act on the journals; through the massless shaft they are the bearing
        // reactions on the rotor (journal inertia aside)
        Outputs {
            shaft_x: q[0],
            shaft_y: q[1],
            shaft_theta_x: q[2],
            shaft_theta_y: q[3],
            speed: self.p.speed(self.inputs.f_grid),
            angle: self.int.state.theta,
            bearing_fx: sa.force[0] + sb.force[0],
            bearing_fy: sa.force[1] + sb.force[1],
            ump_fx: fm[0],
            ump_fy: fm[1],
            airgap_min: gap_min,
            airgap_min_angle: dir,
            bearing_upper_fx: sa.force[0],
            bearing_upper_fy: sa.force[1],
            bearing_upper_eccentricity: sa.eps,
            bearing_upper_load_angle: sa.alpha,
            bearing_lower_fx: sb.force[0],
            bearing_lower_fy: sb.force[1],
            bearing_lower_eccentricity: sb.eps,
            bearing_lower_load_angle: sb.alpha,
            ..Outputs::default()
        }
    }

    fn save(&self, w: &mut Writer) {
        self.int.save(w);
        self.inputs.save(w);
    }

    fn load(&mut self, r: &mut Reader) -> Result<(), SimError> {
        let mut int = self.int.clone();
        int.load(r, NDOF, 0)?;
        let inputs = Inputs::load(r)?;
        self.int = int;
        self.set_inputs(&inputs);
        self.lu = None;
        Ok(())
    }

    fn clone_box(&self) -> Box<dyn MachineSim> {
        Box::new(self.clone())
    }

    fn check_state(&mut self) -> Result<(), String> {
        let s = self.int.state.clone();
        self.admissible(&s)
    }

    fn laws_fingerprint(&self) -> u64 {
        super::bearings_fingerprint(self.forces.bearings.iter().map(|b| &*b.law))
    }
}
