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
use crate::bearing::force::JournalForce;
use crate::bytes::{Reader, Writer};
use crate::mechanics::rigid4dof::magnetic::RigidMagnetics;
use crate::mechanics::rigid4dof::Rigid4DofParams;
use crate::mechanics::rigid4dof_journals::NDOF;
use crate::solver::genalpha::{Kinematics, StateForce};
use crate::solver::stepper::{Coefficients, Point};
use nalgebra::{DMatrix, DVector, Dyn, Vector4, LU};
use std::sync::Arc;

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
    lu: Option<LU<f64, Dyn, Dyn>>,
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
        let mut sim = RigidTiltingPadSim {
            forces: JournalForces::new(
                vec![
                    AttachedBearing { law: upper, b: ba },
                    AttachedBearing { law: lower, b: bb },
                ],
                0.0,
            ),
            int: Integration::new(&settings, Default::default(), State::zeros(NDOF, 0)),
            settings,
            journal_mass,
            inputs: Inputs::default(),
            mag: RigidMagnetics::linear_of(&p),
            mats: (DMatrix::zeros(0, 0), DMatrix::zeros(0, 0), DMatrix::zeros(0, 0)),
            lu: None,
            p,
        };
        sim.set_inputs(&Inputs::default());
        sim
    }

    /// Magnetic load beyond −e²K_m q on the rotor DOFs at (q, Θ) (shapes, Maxwell law).
    fn magnetic_residual(&self, q: &DVector<f64>, theta: f64) -> Result<DVector<f64>, String> {
        let q4 = Vector4::new(q[0], q[1], q[2], q[3]);
        let f = self
            .mag
            .residual_force(&q4, theta, self.inputs.excitation)
            .map_err(|e| format!("rotor-stator contact: {e}"))?;
        Ok(DVector::from_fn(NDOF, |i, _| if i < 4 { f[i] } else { 0.0 }))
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
        let p = Rigid4DofParams::from_values(values)?;
        let jm = values.get(&crate::mechanics::rigid4dof::spec::JOURNAL_MASS)?;
        let omega_ref = p.speed(Inputs::default().f_grid);
        let [fu, fl] = crate::bearing::spec::bearing_pair(values, &machine.bearing_coefficients, omega_ref)?;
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

    fn unbalance(&self, theta: f64, omega: f64) -> DVector<f64> {
        let f = self.p.unbalance_force(theta, omega);
        DVector::from_fn(NDOF, |i, _| if i < 4 { f[i] } else { 0.0 })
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

    /// M a + C v + K q − F_unbalance(Θ) − Σ Bᵀ F(B q, B v) − (Q_mag − e²K_m q).
    fn residual(&mut self, at: &Point) -> Result<DVector<f64>, String> {
        let mut f = self.unbalance(at.theta, self.forces.omega);
        self.forces.force(at.t, &at.q, &at.v, &mut f);
        f += self.magnetic_residual(&at.q, at.theta)?;
        let (m, c, k) = &self.mats;
        Ok(m * &at.a + c * &at.v + k * &at.q - f)
    }

    fn factorise(&mut self, at: &Point, co: &Coefficients) -> Result<(), String> {
        let (m, c, k) = &self.mats;
        let mut j = m * co.a + c * co.v + k * co.q;
        if let Some((dq, dv)) = self.forces.tangent(at.t, &at.q, &at.v) {
            j -= dq * co.q + dv * co.v;
        }
        self.lu = Some(j.lu());
        Ok(())
    }

    fn solve(&mut self, r: &DVector<f64>) -> Result<DVector<f64>, String> {
        self.lu
            .as_ref()
            .and_then(|lu| lu.solve(r))
            .ok_or_else(|| "integration failed: effective matrix is singular".into())
    }

    /// The journals inside the bearing maps at every evaluation of the sub-step, the air gap
    /// open at its end.
    fn admissible(&mut self, s: &State) -> Result<(), String> {
        let eps = self.forces.take_max_eps();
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
        self.set_inputs(inputs);
        if let Err(e) = self.check_step(h) {
            self.set_inputs(&old);
            return Err(e);
        }
        if *inputs != old {
            self.set_acceleration()?;
        }
        self.advance(h)
    }

    fn time(&self) -> f64 {
        self.int.state.t
    }

    fn array_output(&self, which: super::ArrayId, out: &mut Vec<f64>) {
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
        Ok(())
    }

    fn clone_box(&self) -> Box<dyn MachineSim> {
        Box::new(self.clone())
    }
}
