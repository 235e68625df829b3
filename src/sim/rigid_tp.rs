//! The rigid 4-DOF machine with tilting-pad guide bearings (`bearing.model = 1`), with the
//! rotor speed and angle as states like every other machine of the product.
//!
//! # Equations
//! DOFs q = (x, y, θx, θy, x_a, y_a, x_b, y_b, ψ): the rotor, the journal centres at bearings
//! a and b (`mechanics::rigid4dof_journals`), and in the rotor slot [`SLOT`] = 8 the lead
//! ψ = Θ − Θ_s of the hub over the stator field (rate: the slip Ω − ω_s, acceleration Ω̇), as
//! the linear-bearing machine of [`super::rigid`], whose derivation (Lagrange's equations of
//! the rotor with its unbalance point mass m_u at radius r) applies unchanged:
//!
//! M q̈ + Ω G q̇ + (K_shaft − e²K_m) q = m_u r (Ω² ê_u − Ω̇ S ê_u) + Σ Bᵀ F(B q, B q̇, Ω) + F_mag(q, Θ),
//! (J_p + m_u r²) Ω̇ + m_u r (S ê_u)·(ẍ, ÿ) = T_hyd − T_el(ψ, Ω − ω_s),
//!
//! ê_u = (cos(Θ + φ_u), sin(Θ + φ_u)), M the rotor mass with the journal masses, G the
//! gyroscopic matrix per unit speed, F Paper A's film force on each journal (`bearing::force`)
//! at the **instantaneous** speed Ω (its stiffness scales with Ω, exact for the isoviscous
//! film; the maps are computed at the speed of the initial f_grid), T_el the synchronous
//! torque law of [`Rigid4DofParams::sync_torque`] (zero with the breaker open). A rigid
//! rotor with the breaker open and no unbalance accelerates at exactly Ω̇ = T_hyd/J. The
//! energy E = ½q̇ᵀMq̇ + ½qᵀ(K_shaft − e²K_m)q + ½(J_p + m_u r²)Ω² + m_u rΩ (ẋ, ẏ)·S ê_u obeys
//! dE/dt = (T_hyd − T_el)Ω + Σ F·ė (the film's power, conservative only for a potential law).
//!
//! # Integration
//! The one stepper ([`crate::solver::stepper`]) on the residual of these nine equations at the
//! intermediate point (the films' forces alone, [`JournalForce::evaluate_force`], where no
//! tangent is taken), with the 9 × 9 tangent at fixed size, factorised on the stack
//! ([`SmallLu`]; a step allocates nothing;
//! modified Newton across steps,
//! [`Refactorisation::across_steps`]: refreshed when the rotor speed drifts, the step length,
//! excitation or breaker changes, or the iteration slows): mass with the
//! unbalance coupling, C with ΩG, the damper, the films' ∂F/∂ė and the speed columns
//! (∂(ΩG q̇)/∂Ω, the unbalance's 2ΩΩ̇ terms, the film's ∂F/∂Ω by a central difference of the
//! law), K with the shaft, −e²K_m, the films' ∂F/∂e and the torque law's slope. The magnetic
//! loads beyond −e²K_m q (shapes, the Maxwell law) are in the residual at q and Θ of the
//! intermediate point (their remainder is not in the tangent; the iteration contracts fast).
//! Sub-steps no longer than `solver.max_step` and 1/480 of a revolution at the larger of the
//! field speed and the rotor speed. A sub-step whose journal left a bearing's coefficient map
//! or that closed the air gap is discarded.
//!
//! # Start
//! Refused first, with the reason, when the bearings cannot support the machine
//! ([`RigidTiltingPadSim::check_support`]). Breaker closed on a synchronising torque: ψ at
//! T_el(ψ) = T_hyd, speed ω_s; otherwise the speed `init.speed` (breaker open) or ω_s. With
//! `init.steady_state` and a steady operating point (synchronous, or T_hyd = 0 at a nonzero
//! speed) 40 revolutions run before t0 to reach the periodic orbit (the film damps the start
//! transient by many orders in that time).

use super::*;
use crate::bearing::coupling::{AttachedBearing, JournalForces};
use crate::bearing::force::BearingState;
use crate::bearing::force::JournalForce;
use crate::bearing::map_cache::MapContext;
use crate::bytes::{Reader, Writer};
use crate::mechanics::electromech::{wrap_lead, SyncTorque};
use crate::mechanics::rigid4dof::magnetic::RigidMagnetics;
use crate::mechanics::rigid4dof::Rigid4DofParams;
use crate::solver::genalpha::Kinematics;
use crate::solver::small_lu::SmallLu;
use crate::solver::stepper::Refactorisation;
use crate::solver::stepper::{Coefficients, Point};
use nalgebra::{DMatrix, DVector, SMatrix, SVector, Vector2, Vector4};
use std::sync::Arc;

type V8 = SVector<f64, SLOT>;
type M8 = SMatrix<f64, SLOT, SLOT>;
type V9 = SVector<f64, NDOF>;
type M9 = SMatrix<f64, NDOF, NDOF>;
type B9 = SMatrix<f64, 2, NDOF>;

/// Sub-steps per revolution at least.
const STEPS_PER_REVOLUTION: f64 = 480.0;

/// The rotor slot: lead ψ, slip Ω − ω_s, Ω̇ (after the rotor and the two journals).
pub const SLOT: usize = crate::mechanics::rigid4dof_journals::NDOF;

/// Number of second-order DOFs: rotor (4), journals (4), rotor lead.
pub const NDOF: usize = SLOT + 1;

#[derive(Clone)]
pub struct RigidTiltingPadSim {
    pub p: Rigid4DofParams,
    settings: SolverSettings,
    /// Time, rotor angle Θ, the 9 DOFs (rotor, journals, lead ψ).
    int: Integration,
    inputs: Inputs,
    pub forces: JournalForces,
    /// Magnetic loads beyond −e²K_m q (shapes, Maxwell law), [`RigidMagnetics::residual_force`].
    mag: RigidMagnetics,
    /// The 8-DOF mass (rotor and journals), gyroscopic matrix per unit speed and stiffness
    /// (shaft, −e²K_m at the current excitation).
    mass: DMatrix<f64>,
    gyro: DMatrix<f64>,
    stiff: DMatrix<f64>,
    /// The same three matrices and the journal maps B (2 × 9) at fixed size, and the
    /// factorised 9 × 9 tangent: a step allocates nothing.
    m8: M8,
    g8: M8,
    k8: M8,
    b9: [B9; 2],
    lu: Option<SmallLu<NDOF>>,
    /// Largest ε seen by the kernel since the last admissibility check.
    max_eps: f64,
}

fn v4(q: &DVector<f64>) -> Vector4<f64> {
    Vector4::new(q[0], q[1], q[2], q[3])
}

impl RigidTiltingPadSim {
    pub fn new(
        p: Rigid4DofParams,
        settings: SolverSettings,
        journal_mass: f64,
        upper: Arc<dyn JournalForce>,
        lower: Arc<dyn JournalForce>,
    ) -> Self {
        // the journal maps of the 8 lateral DOFs, widened to the 9 DOFs (ψ last)
        let widen = |b: DMatrix<f64>| DMatrix::from_fn(2, NDOF, |i, j| if j < SLOT { b[(i, j)] } else { 0.0 });
        let [ba, bb] = p.journal_maps();
        let mut sim = RigidTiltingPadSim {
            forces: JournalForces::new(
                vec![
                    AttachedBearing {
                        law: upper,
                        b: widen(ba),
                    },
                    AttachedBearing {
                        law: lower,
                        b: widen(bb),
                    },
                ],
                0.0,
            ),
            int: Integration::new(&settings, Refactorisation::across_steps(), State::zeros(NDOF, 0)),
            settings,
            inputs: Inputs::default(),
            mag: RigidMagnetics::linear_of(&p),
            mass: p.journal_mass_matrix(journal_mass),
            gyro: p.journal_gyroscopic(),
            stiff: DMatrix::zeros(SLOT, SLOT),
            m8: M8::zeros(),
            g8: M8::zeros(),
            k8: M8::zeros(),
            b9: [B9::zeros(); 2],
            lu: None,
            max_eps: 0.0,
            p,
        };
        sim.set_inputs(&Inputs::default());
        sim
    }

    /// Take the inputs: the stiffness at their excitation.
    fn set_inputs(&mut self, inputs: &Inputs) {
        self.inputs = *inputs;
        self.stiff = self.p.journal_stiffness(inputs.excitation);
        self.m8 = M8::from_fn(|i, j| self.mass[(i, j)]);
        self.g8 = M8::from_fn(|i, j| self.gyro[(i, j)]);
        self.k8 = M8::from_fn(|i, j| self.stiff[(i, j)]);
        for (b9, b) in self.b9.iter_mut().zip(&self.forces.bearings) {
            *b9 = B9::from_fn(|i, j| b.b[(i, j)]);
        }
    }

    /// Use these magnetic loads (model, shapes) instead of the linear law without shapes.
    pub fn with_magnetics(mut self, mag: RigidMagnetics) -> Self {
        self.mag = mag;
        self
    }

    pub fn magnetics(&self) -> &RigidMagnetics {
        &self.mag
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

    /// Field speed ω_s = 4π f_grid / n of the inputs [rad/s].
    fn field_speed(&self) -> f64 {
        self.p.speed(self.inputs.f_grid)
    }

    /// Rotor speed Ω [rad/s].
    pub fn omega(&self) -> f64 {
        self.field_speed() + self.int.state.x.v[SLOT]
    }

    /// Hub angle Θ [rad].
    pub fn angle(&self) -> f64 {
        self.int.state.theta
    }

    fn law(&self) -> SyncTorque {
        self.p.sync_torque(self.inputs.excitation)
    }

    /// Electrical torque at (ψ, slip) (0 with the breaker open).
    pub fn electrical_torque(&self, q: &DVector<f64>, v: &DVector<f64>) -> f64 {
        if !self.inputs.breaker {
            return 0.0;
        }
        let law = self.law();
        law.torque(wrap_lead(q[SLOT], law.pole_pairs), v[SLOT])
    }

    /// Kinetic energy (rotor, journals, spin, unbalance coupling) and potential energy of the
    /// shaft and the linear magnetic law [J] (the film's energy is not included: its law need
    /// not have a potential).
    pub fn energy(&self) -> (f64, f64) {
        let s = &self.int.state.x;
        let lat = s.v.rows(0, SLOT).into_owned();
        let ql = s.q.rows(0, SLOT).into_owned();
        let omega = self.omega();
        let mr = self.p.unbalance_mass * self.p.unbalance_radius;
        let phi = self.angle() + self.p.unbalance_angle;
        let kinetic = 0.5 * lat.dot(&(&self.mass * &lat))
            + 0.5 * self.p.polar_inertia() * omega * omega
            + mr * omega * (-lat[0] * phi.sin() + lat[1] * phi.cos());
        (kinetic, 0.5 * ql.dot(&(&self.stiff * &ql)))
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

    /// Replace the state (9 components, as [`RigidTiltingPadSim::state`]) at the current time
    /// and inputs; the acceleration is made consistent.
    pub fn set_state(&mut self, q: DVector<f64>, v: DVector<f64>) -> Result<(), SimError> {
        if q.len() != NDOF || v.len() != NDOF {
            return Err(SimError::State(crate::bytes::BytesError::Length));
        }
        self.int.state.x.q = q;
        self.int.state.x.v = v;
        self.set_acceleration()
    }

    fn set_acceleration(&mut self) -> Result<(), SimError> {
        let t = self.int.state.t;
        self.make_consistent()
            .map_err(|reason| SimError::Discard { time: t, reason })
    }

    /// Magnetic load beyond −e²K_m q on the rotor DOFs at (q, Θ) (shapes, Maxwell law).
    fn magnetic_residual(&self, q: &DVector<f64>, theta: f64) -> Result<Vector4<f64>, String> {
        self.mag
            .residual_force(&v4(q), theta, self.inputs.excitation)
            .map_err(|e| format!("rotor-stator contact: {e}"))
    }

    /// The rotor speed Ω = ω_s + ψ̇ and the nine DOFs and rates of the point, fixed size.
    fn kinematics(&self, at: &Point) -> (f64, V9, V9) {
        (
            self.field_speed() + at.v[SLOT],
            V9::from_column_slice(at.q.as_slice()),
            V9::from_column_slice(at.v.as_slice()),
        )
    }

    /// Both films' laws at (B q, B q̇) and speed Ω (the largest ε kept for the range check).
    fn bearing_states(&mut self, q: &V9, v: &V9, omega: f64) -> [BearingState; 2] {
        self.forces.omega = omega;
        let st = |i: usize| {
            let (e, ed) = (self.b9[i] * q, self.b9[i] * v);
            self.forces.bearings[i]
                .law
                .evaluate([e[0], e[1]], [ed[0], ed[1]], omega)
        };
        let s = [st(0), st(1)];
        self.max_eps = self.max_eps.max(s[0].eps).max(s[1].eps);
        s
    }

    /// Both films' forces alone at (B q, B q̇) and speed Ω (a residual's;
    /// [`JournalForce::evaluate_force`]), the largest ε kept as [`Self::bearing_states`] does.
    fn bearing_forces(&mut self, q: &V9, v: &V9, omega: f64) -> [[f64; 2]; 2] {
        self.forces.omega = omega;
        let st = |i: usize| {
            let (e, ed) = (self.b9[i] * q, self.b9[i] * v);
            self.forces.bearings[i]
                .law
                .evaluate_force([e[0], e[1]], [ed[0], ed[1]], omega)
        };
        let (s0, s1) = (st(0), st(1));
        self.max_eps = self.max_eps.max(s0.1).max(s1.1);
        [s0.0, s1.0]
    }

    /// The nine equations of the module doc at the point, the films' forces given.
    fn residual_with(
        &self,
        at: &Point,
        omega: f64,
        forces: &[[f64; 2]; 2],
        out: &mut DVector<f64>,
    ) -> Result<(), String> {
        let q8 = V8::from_column_slice(&at.q.as_slice()[..SLOT]);
        let v8 = V8::from_column_slice(&at.v.as_slice()[..SLOT]);
        let a8 = V8::from_column_slice(&at.a.as_slice()[..SLOT]);
        let fm = self.magnetic_residual(&at.q, at.theta)?;
        let lat = self.m8 * a8 + self.g8 * v8 * omega + self.k8 * q8;
        let mut f = V9::zeros();
        for (b, s) in self.b9.iter().zip(forces) {
            f += b.transpose() * Vector2::new(s[0], s[1]);
        }
        let mr = self.p.unbalance_mass * self.p.unbalance_radius;
        let (sn, cs) = (at.theta + self.p.unbalance_angle).sin_cos();
        for i in 0..SLOT {
            out[i] = lat[i] - f[i] - if i < 4 { fm[i] } else { 0.0 };
        }
        out[0] -= mr * (omega * omega * cs + at.a[SLOT] * sn);
        out[1] -= mr * (omega * omega * sn - at.a[SLOT] * cs);
        out[SLOT] = self.p.polar_inertia() * at.a[SLOT] + mr * (-sn * at.a[0] + cs * at.a[1]) - self.inputs.t_hyd
            + self.electrical_torque(&at.q, &at.v);
        Ok(())
    }

    /// c_a M + c_v C + c_q K of the module doc at the point, factorised (the films' states
    /// given; their ∂F/∂Ω by a central difference of the laws).
    fn factorise_with(
        &mut self,
        at: &Point,
        co: &Coefficients,
        omega: f64,
        q: &V9,
        v: &V9,
        st: &[BearingState; 2],
    ) -> Result<(), String> {
        let mr = self.p.unbalance_mass * self.p.unbalance_radius;
        let (sn, cs) = (at.theta + self.p.unbalance_angle).sin_cos();
        let mut m = M9::zeros();
        let mut c = M9::zeros();
        let mut k = M9::zeros();
        m.fixed_view_mut::<SLOT, SLOT>(0, 0).copy_from(&self.m8);
        c.fixed_view_mut::<SLOT, SLOT>(0, 0).copy_from(&(self.g8 * omega));
        k.fixed_view_mut::<SLOT, SLOT>(0, 0).copy_from(&self.k8);
        m[(SLOT, SLOT)] = self.p.polar_inertia();
        m[(0, SLOT)] = -mr * sn;
        m[(SLOT, 0)] = -mr * sn;
        m[(1, SLOT)] = mr * cs;
        m[(SLOT, 1)] = mr * cs;
        let gv = self.g8 * v.fixed_rows::<SLOT>(0);
        for i in 0..SLOT {
            c[(i, SLOT)] = gv[i];
        }
        c[(0, SLOT)] -= 2.0 * mr * omega * cs;
        c[(1, SLOT)] -= 2.0 * mr * omega * sn;
        if self.inputs.breaker {
            let law = self.law();
            c[(SLOT, SLOT)] = law.damping;
            k[(SLOT, SLOT)] = law.stiffness(wrap_lead(at.q[SLOT], law.pole_pairs));
        }
        let dw = 1e-6 * omega.abs().max(1.0);
        for (b, s) in self.b9.iter().zip(st) {
            k -= b.transpose() * s.dfde * b;
            c -= b.transpose() * s.dfdv * b;
        }
        for (i, b) in self.b9.iter().enumerate() {
            let (e, ed) = (b * q, b * v);
            let law = &self.forces.bearings[i].law;
            let fp = law.evaluate_force([e[0], e[1]], [ed[0], ed[1]], omega + dw).0;
            let fm = law.evaluate_force([e[0], e[1]], [ed[0], ed[1]], omega - dw).0;
            let d = b.transpose() * Vector2::new(fp[0] - fm[0], fp[1] - fm[1]) / (2.0 * dw);
            for r in 0..SLOT {
                c[(r, SLOT)] -= d[r];
            }
        }
        let lu = SmallLu::new(&(m * co.a + c * co.v + k * co.q))
            .ok_or("integration failed: effective matrix is singular")?;
        self.lu = Some(lu);
        Ok(())
    }
}

impl Dynamics for RigidTiltingPadSim {
    fn rotor_slot(&self) -> Option<usize> {
        Some(SLOT)
    }

    fn reference_speed(&self) -> f64 {
        self.field_speed()
    }

    /// The nine equations of the module doc at the point.
    fn residual(&mut self, at: &Point) -> Result<DVector<f64>, String> {
        let mut out = DVector::zeros(NDOF);
        self.residual_into(at, &mut out)?;
        Ok(out)
    }

    fn residual_into(&mut self, at: &Point, out: &mut DVector<f64>) -> Result<(), String> {
        let (omega, q, v) = self.kinematics(at);
        let f = self.bearing_forces(&q, &v, omega);
        self.residual_with(at, omega, &f, out)
    }

    fn factorise(&mut self, at: &Point, co: &Coefficients) -> Result<(), String> {
        let (omega, q, v) = self.kinematics(at);
        let st = self.bearing_states(&q, &v, omega);
        self.factorise_with(at, co, omega, &q, &v, &st)
    }

    fn factorise_residual(&mut self, at: &Point, co: &Coefficients, out: &mut DVector<f64>) -> Result<(), String> {
        let (omega, q, v) = self.kinematics(at);
        let st = self.bearing_states(&q, &v, omega);
        self.factorise_with(at, co, omega, &q, &v, &st)?;
        self.residual_with(at, omega, &st.map(|s| s.force), out)
    }

    fn solve(&mut self, r: &DVector<f64>) -> Result<DVector<f64>, String> {
        let mut x = r.clone();
        self.solve_in_place(&mut x)?;
        Ok(x)
    }

    fn solve_in_place(&mut self, r: &mut DVector<f64>) -> Result<(), String> {
        let lu = self.lu.as_ref().ok_or("no factorised tangent")?;
        let x: &mut [f64; NDOF] = r
            .as_mut_slice()
            .try_into()
            .map_err(|_| "residual of the wrong length")?;
        lu.solve_in_place(x);
        Ok(())
    }

    /// The rotor speed Ω = ω_s + ψ̇ against the larger of |Ω| and the field speed (the
    /// gyroscopic, unbalance and film terms of the tangent follow it).
    fn drift(&self, _q: &DVector<f64>, v: &DVector<f64>) -> Option<(f64, f64)> {
        let ws = self.field_speed();
        let omega = ws + v[SLOT];
        Some((omega, omega.abs().max(ws)))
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
        let q4 = v4(&s.x.q);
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

    /// `solver.max_step`, and 480 sub-steps per revolution at the larger of the field and the
    /// rotor speed.
    fn max_substep(&self) -> f64 {
        let omega = self.field_speed().max(self.omega().abs());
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
        self.int.stepper.invalidate();
        let omega_s = self.field_speed();
        let law = self.law();
        let synchronous = inputs.breaker && law.k_s != 0.0;
        let omega0 = if inputs.breaker {
            omega_s
        } else {
            self.settings.init_speed
        };
        self.int.state.x.v[SLOT] = omega0 - omega_s;
        self.check_support(omega0, inputs.excitation)?;
        let mut notices = Vec::new();
        let mut steady = inputs.t_hyd == 0.0;
        if synchronous {
            match law.lead_for_torque(inputs.t_hyd) {
                Ok(psi) => {
                    self.int.state.x.q[SLOT] = psi;
                    steady = true;
                }
                Err(e) => {
                    steady = false;
                    notices.push(Notice {
                        warning: true,
                        text: format!("no synchronous operating point ({e}); starting at rest"),
                    })
                }
            }
        }
        self.set_acceleration()?;
        if self.settings.steady_start && steady && omega0 > 0.0 {
            let t_pre = super::rig::PREROLL_REVOLUTIONS * 2.0 * std::f64::consts::PI / omega0;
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
        } else if self.settings.steady_start && !steady {
            notices.push(Notice {
                warning: true,
                text: format!(
                    "T_hyd = {:.4e} N m has no steady operating point without synchronising torque (breaker open, excitation or magnetic.k_tangential zero): starting at rest, accelerating",
                    inputs.t_hyd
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
        if inputs.f_grid != old.f_grid {
            // Ω is continuous: the slip takes the change of the field speed
            self.int.state.x.v[SLOT] += self.p.speed(old.f_grid) - self.p.speed(inputs.f_grid);
        }
        // the matrices are rebuilt only when the inputs change (a step allocates nothing)
        let changed = *inputs != old;
        if changed {
            self.set_inputs(inputs);
        }
        if let Err(e) = self.check_step(h) {
            self.int.state.x.v[SLOT] += self.p.speed(inputs.f_grid) - self.p.speed(old.f_grid);
            if changed {
                self.set_inputs(&old);
            }
            return Err(e);
        }
        if inputs.excitation != old.excitation || inputs.breaker != old.breaker {
            // the tangent's magnetic stiffness and torque-law terms change
            self.int.stepper.invalidate();
        }
        if inputs.excitation != old.excitation || inputs.breaker != old.breaker || inputs.t_hyd != old.t_hyd {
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
        let q4 = v4(&self.int.state.x.q);
        super::arrays::rigid_array(which, &self.mag, &q4, self.int.state.theta, self.inputs.excitation, out);
    }

    fn outputs(&self) -> Outputs {
        let s = &self.int.state.x;
        let q = &s.q;
        let q4 = v4(q);
        let e2 = self.inputs.excitation * self.inputs.excitation;
        let fm = self
            .mag
            .force(&q4, self.int.state.theta, self.inputs.excitation)
            .unwrap_or_else(|_| self.p.magnetic_stiffness() * q4 * e2);
        let (gap_min, dir) = self.mag.min_gap(&q4, self.int.state.theta);
        let omega = self.omega();
        let film = |i: usize| {
            let b = &self.forces.bearings[i];
            let (e, ed) = (&b.b * &s.q, &b.b * &s.v);
            b.law.evaluate([e[0], e[1]], [ed[0], ed[1]], omega)
        };
        let (sa, sb) = (film(0), film(1));
        let t_el = self.electrical_torque(&s.q, &s.v);
        let pp = self.p.pole_count as f64 / 2.0;
        // film forces act on the journals; through the massless shaft they are the bearing
        // reactions on the rotor (journal inertia aside)
        Outputs {
            shaft_x: q[0],
            shaft_y: q[1],
            shaft_theta_x: q[2],
            shaft_theta_y: q[3],
            speed: omega,
            angle: self.int.state.theta,
            load_angle: pp * wrap_lead(q[SLOT], pp),
            bearing_fx: sa.force[0] + sb.force[0],
            bearing_fy: sa.force[1] + sb.force[1],
            ump_fx: fm[0],
            ump_fy: fm[1],
            airgap_min: gap_min,
            airgap_min_angle: dir,
            t_el,
            p_el: t_el * omega,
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
        self.admissible_now()
    }

    fn laws_fingerprint(&self) -> u64 {
        super::bearings_fingerprint(self.forces.bearings.iter().map(|b| &*b.law))
    }

    fn stepper_stats(&self) -> Option<crate::solver::stepper::Stats> {
        Some(self.int.stepper.stats())
    }

    fn equations(&mut self) -> &mut dyn super::equations::Equations {
        self
    }
}

impl super::equations::Equations for RigidTiltingPadSim {
    fn set_newton_stop(&mut self, stop: crate::solver::stepper::NewtonStop) {
        self.int.stepper.stop = stop;
    }
    fn state_now(&self) -> std::borrow::Cow<'_, State> {
        std::borrow::Cow::Borrowed(&self.int.state)
    }

    fn replace_state(&mut self, s: State) -> Result<(), SimError> {
        super::equations::replace_integrated(self, s)
    }

    fn inputs_now(&self) -> Inputs {
        self.inputs
    }

    fn unknowns(&self) -> super::equations::Unknowns {
        super::rigid::rigid_unknowns(&self.p, true, SLOT, self.journal_clearance())
    }

    fn layout(&self) -> super::equations::Layout<'_> {
        super::equations::Layout::Rigid {
            p: &self.p,
            journals: true,
            slot: Some(SLOT),
        }
    }

    fn speed_source(&self) -> super::equations::SpeedSource {
        super::equations::SpeedSource::Grid {
            poles: self.p.pole_count,
        }
    }

    fn bearing_clearances(&self) -> [f64; 2] {
        let w = self.field_speed();
        [0, 1].map(|i| super::equations::clearance_of(self.forces.bearings[i].law.as_ref(), w))
    }
}

impl RigidTiltingPadSim {
    /// The smaller radial clearance of the two bearings [m] (the air gap when a law has no
    /// clearance).
    fn journal_clearance(&self) -> f64 {
        use super::equations::Equations;
        self.bearing_clearances()
            .into_iter()
            .map(|c| if c > 0.0 { c } else { self.p.air_gap() })
            .fold(f64::INFINITY, f64::min)
    }
}
