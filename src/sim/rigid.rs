//! Time-domain simulation of the rigid 4-DOF machine with the rotor speed and angle as states.
//!
//! # Equations
//! Lateral q = (x, y, θx, θy) in the stator frame (`mechanics::rigid4dof`), plus the rotor:
//! hub angle Θ, speed Ω = Θ̇. The fifth slot of the state holds ψ = Θ − Θ_s (lead over the
//! stator field, Θ̇_s = ω_s = 4π f_grid/n), its rate the slip Ω − ω_s, its acceleration Ω̇. The
//! unbalance is a point mass m_u at radius r (counted in the rotor mass): its kinetic energy
//! ½m_u|ẋ + rΩ S ê_u|² gives, by Lagrange's equations,
//!
//! M q̈ + (C + Ω G) q̇ + (K − e²K_m) q = m_u r (Ω² ê_u − Ω̇ S ê_u) + F_mag(q, Θ),
//! (J_p + m_u r²) Ω̇ + m_u r (S ê_u)·(ẍ, ÿ) = T_hyd − T_el(ψ, Ω − ω_s),
//!
//! ê_u = (cos(Θ + φ_u), sin(Θ + φ_u)): Ω enters the gyroscopic term and the unbalance force,
//! with its Ω̇ (tangential) part. T_el is the machine's synchronous torque
//! ([`Rigid4DofParams::sync_torque`]: K_s = n e² k_t R², damper D = n e² c_t R²), zero with
//! the breaker open. The gyroscopic term does no work (G skew), so the energy
//! E = ½q̇ᵀMq̇ + ½qᵀ(K − e²K_m)q + ½(J_p + m_u r²)Ω² + m_u rΩ (ẋ, ẏ)·S ê_u obeys
//! dE/dt = (T_hyd − T_el)Ω − q̇ᵀCq̇ (linear magnetics; the Maxwell and shape loads add their
//! power). A rigid rotor with the breaker open accelerates at exactly Ω̇ = T_hyd/J without
//! unbalance. (The torque of the shape loads and the second-order spin-tilt coupling
//! ½J_p(θxθ̇y − θyθ̇x) are not modelled.)
//!
//! # The salient-pole model (`electrical.model = salient_pole`)
//! T_el is the salient-pole model's torque T_b T_e(x, δ, Ω/Ω_b) with δ = pψ − φ
//! (`sim::electrical`), and its three states x = (E'_q, ψ_kd, ψ''_q) are first-order states
//! of the same stepper: ẋ = f(x, δ, E_fd, V_grid) ([`crate::electrical`]). The radial pull
//! scales with the model's air-gap flux, s = |ψ_ag|² (exactly 0 unmagnetised) in place of
//! e²: −sK_m, and the shape and Maxwell loads at the field √s. The tangent is the dense
//! 8 × 8 matrix with the exact blocks of `docs/electrical.md` ("The electrical states in the
//! monolithic step"): the torque's slopes in the rotor row (∂T_el/∂δ p, ∂T_el/∂Ω and the
//! states' columns), the pull's rank-one columns (∂s/∂δ, ∂s/∂x), and the states' rows.
//! The energy balance is then T_hyd Ω = dE/dt + P_el + r_a|i|²S + P_diss (tested).
//!
//! # Integration
//! The one stepper ([`crate::solver::stepper`]) on the residual of these five equations at
//! the intermediate point, with the dense 5 × 5 tangent c_a M + c_v C + c_q K (M with the
//! unbalance coupling, C with ΩG and the damper, K with the torque law's slope and the tangent
//! −e²K_m of the magnetic pull; 8 × 8 with the salient-pole model's states), fixed-size and
//! allocation-free. The refactorisation policy is the stepper's
//! [`Refactorisation::across_steps`]: modified Newton over sub-steps and communication steps,
//! the tangent refreshed when Ω drifts by 2 % or the kept tangent slows the iteration down; the
//! tangent is a function of its point (the inputs at the point included,
//! [`crate::solver::stepper::Point::u`]), whose copy in the saved state makes a restored run
//! continue bit for bit. The Maxwell-stress and shape loads are in the residual, evaluated at q and Θ of the
//! intermediate point (the Maxwell remainder beyond −e²K_m is not in the tangent). A sub-step
//! that closes the air gap is discarded.
//!
//! Start-up (`init.steady_state`): breaker closed on a synchronising torque, the rotor starts
//! at the lead ψ₀ with T_el(ψ₀) = T_hyd and speed ω_s, the lateral motion on the steady
//! periodic unbalance (and shape) response at that speed, so outputs carry no start-up
//! transient; the residual transient is the difference between the continuous and the
//! discrete periodic solutions, O((ωh)²) relative (measured in `tests/physics_rigid4dof.rs`).
//! Breaker open: speed `init.speed`, accelerating at T_hyd/J (steady orbit only when T_hyd = 0
//! and the speed is not zero). When the machine is unstable at the operating point no periodic
//! state exists: it then starts at rest and says so.

use super::electrical::{ElectricalSide, GridPhase, InputPath, PathAt};
use super::*;
use crate::analysis::modes;
use crate::analysis::rigid4dof::unbalance_response;
use crate::analysis::shape_response;
use crate::bytes::{Reader, Writer};
use crate::electrical::{Coupling, Terminal};
use crate::mechanics::electromech::{wrap_lead, SyncTorque};
use crate::mechanics::rigid4dof::magnetic::RigidMagnetics;
use crate::mechanics::rigid4dof::{Rigid4DofMatrices, Rigid4DofParams, SLOT};
use crate::solver::genalpha::Kinematics;
use crate::solver::harmonic;
use crate::solver::small_lu::SmallLu;
use crate::solver::stepper::{Coefficients, Point, PointInputs, Refactorisation};
use nalgebra::{DMatrix, DVector, Matrix4, SMatrix, Vector4};
use num_complex::Complex64;

const N: usize = 5;
/// First-order states of the salient-pole model.
const M_EL: usize = crate::electrical::model::N_STATES;
/// Unknowns with the salient-pole model's states.
const NE: usize = N + M_EL;

/// The factorised tangent: fixed-size LUs of the mechanics alone (5 × 5) or with the
/// salient-pole model's states (8 × 8), allocation-free.
// one per simulation, held inline so that a factorisation allocates nothing (a box would)
#[allow(clippy::large_enum_variant)]
#[derive(Clone, Debug)]
enum Factor {
    Mech(SmallLu<N>),
    Elec(SmallLu<NE>),
}

#[derive(Clone)]
pub struct RigidSim {
    pub p: Rigid4DofParams,
    settings: SolverSettings,
    /// Time, hub angle Θ [rad] (unwrapped); (x, y, θx, θy, ψ), rates (…, Ω − ω_s),
    /// accelerations (…, Ω̇).
    int: Integration,
    /// Inputs of the last step (outputs are evaluated with them).
    inputs: Inputs,
    // fixed matrices, assembled once
    mass: Matrix4<f64>,
    gyro: Matrix4<f64>,
    k_struct: Matrix4<f64>,
    c_bearing: Matrix4<f64>,
    k_mag: Matrix4<f64>,
    /// The same five matrices as row-major arrays, for the residual.
    lateral: Lateral,
    /// Magnetic loads beyond the matrix term −e²K_m q: shapes, and the Maxwell nonlinearity.
    mag: RigidMagnetics,
    /// The factorised tangent of the stepper.
    lu: Option<Factor>,
    /// The salient-pole model (`None`: the `paper_b` law of `sync_torque`).
    elec: Option<ElectricalSide>,
    /// The grid voltage angle against the frame (`sim::electrical`).
    phase: GridPhase,
    /// The inputs over the current (last) step.
    path: InputPath,
}

/// The lateral matrices M, C, G, K, K_m on the union of their nonzero entries, row by row:
/// row i holds `len[i]` columns `col[i][..]` (ascending) and the five matrices' entries there.
/// The residual's products then skip the structural zeros (half of the 4 × 4 entries of the
/// rigid machine's matrices), which leaves every sum as it was but for the sign of a zero.
#[derive(Clone, Copy, Debug)]
struct Lateral {
    len: [usize; 4],
    col: [[usize; 4]; 4],
    /// (M, C, G, K, K_m) at row i, column `col[i][n]`.
    at: [[[f64; 5]; 4]; 4],
}

impl Lateral {
    fn of(p: &Rigid4DofParams) -> Self {
        let ms = [
            p.mass(),
            p.damping(),
            p.gyroscopic(),
            p.stiffness(),
            p.magnetic_stiffness(),
        ];
        let mut l = Lateral {
            len: [0; 4],
            col: [[0; 4]; 4],
            at: [[[0.0; 5]; 4]; 4],
        };
        for i in 0..4 {
            for j in 0..4 {
                if ms.iter().any(|m| m[(i, j)] != 0.0) {
                    let n = l.len[i];
                    l.col[i][n] = j;
                    l.at[i][n] = ms.map(|m| m[(i, j)]);
                    l.len[i] += 1;
                }
            }
        }
        l
    }

    /// Row i of M a + (C + ΩG) v + (K − e²K_m) q: the three products summed column by column
    /// as the matrix products sum them, then added.
    #[inline]
    fn row(&self, i: usize, a: &[f64; N], v: &[f64; N], q: &[f64; N], omega: f64, e2: f64) -> f64 {
        let (mut ma, mut cv, mut kq) = (0.0, 0.0, 0.0);
        for (&j, [m, c, g, k, km]) in self.col[i].iter().zip(&self.at[i]).take(self.len[i]) {
            ma += m * a[j];
            cv += (c + g * omega) * v[j];
            kq += (k - km * e2) * q[j];
        }
        ma + cv + kq
    }
}

fn dm(m: &Matrix4<f64>) -> DMatrix<f64> {
    DMatrix::from_fn(4, 4, |i, j| m[(i, j)])
}

fn v4(x: &DVector<f64>) -> Vector4<f64> {
    Vector4::new(x[0], x[1], x[2], x[3])
}

impl RigidSim {
    pub fn new(p: Rigid4DofParams, settings: SolverSettings) -> Self {
        RigidSim {
            mass: p.mass(),
            gyro: p.gyroscopic(),
            k_struct: p.stiffness(),
            c_bearing: p.damping(),
            k_mag: p.magnetic_stiffness(),
            lateral: Lateral::of(&p),
            mag: RigidMagnetics::linear_of(&p),
            int: Integration::new(&settings, Refactorisation::across_steps(), State::zeros(N, 0)),
            settings,
            inputs: Inputs::default(),
            lu: None,
            elec: None,
            phase: GridPhase {
                use_angle: false,
                rated_frequency: 50.0,
                pole_pairs: p.pole_count as f64 / 2.0,
                offset: 0.0,
                phi: 0.0,
            },
            path: InputPath::held(Inputs::default(), 0.0, 0.0),
            p,
        }
    }

    /// Drive the rotor by the salient-pole model (`Some`) instead of the `paper_b` law, with
    /// the grid angle settings `phase`.
    pub fn with_electrical(mut self, elec: Option<ElectricalSide>, phase: GridPhase) -> Self {
        self.elec = elec;
        self.phase = phase;
        self.int.state = State::zeros(N, self.m());
        self
    }

    /// The electrical side, when the salient-pole model drives the rotor.
    pub fn electrical(&self) -> Option<&ElectricalSide> {
        self.elec.as_ref()
    }

    /// First-order states (3 with the salient-pole model).
    fn m(&self) -> usize {
        if self.elec.is_some() {
            M_EL
        } else {
            0
        }
    }

    /// The electrical states (E'_q, ψ_kd, ψ''_q) of `y`.
    fn xel(y: &DVector<f64>) -> crate::electrical::State {
        [y[0], y[1], y[2]]
    }

    /// The electrical side's inputs at (q, v) with the inputs `u`.
    fn terminal(&self, q: &DVector<f64>, v: &DVector<f64>, u: &PathAt) -> Terminal {
        self.terminal_at(q[SLOT], v[SLOT], u)
    }

    /// [`RigidSim::terminal`] at the lead ψ and the slip Ω − ω_s.
    fn terminal_at(&self, psi: f64, slip: f64, u: &PathAt) -> Terminal {
        let pp = self.p.pole_count as f64 / 2.0;
        Terminal {
            delta: pp * psi - u.phi,
            speed: self.p.speed(u.f_grid) + slip,
            excitation: u.excitation,
            v_grid: u.v_grid,
            f_grid: u.f_grid,
            breaker: u.breaker,
        }
    }

    /// The electrical side at a state at time t of the step (salient-pole model only).
    fn coupling(&self, q: &DVector<f64>, v: &DVector<f64>, y: &DVector<f64>, t: f64) -> Option<Coupling> {
        self.coupling_with(q, v, y, &self.path.at_time(t))
    }

    /// The electrical side at a point with the inputs `u` (salient-pole model only), with the
    /// derivatives of a tangent (a residual takes [`crate::electrical::ElectricalMachine::forces`]).
    fn coupling_with(&self, q: &DVector<f64>, v: &DVector<f64>, y: &DVector<f64>, u: &PathAt) -> Option<Coupling> {
        self.elec
            .as_ref()
            .map(|e| e.machine.couple(&Self::xel(y), &self.terminal(q, v, u)))
    }

    /// The field the radial pull sees, relative to `magnetic.flux_density`: e (`paper_b`) or
    /// √s (salient pole), at time t of the step.
    fn field(&self, c: Option<&Coupling>, t: f64) -> f64 {
        Self::field_with(c, &self.path.at_time(t))
    }

    /// [`RigidSim::field`] with the inputs `u`.
    fn field_with(c: Option<&Coupling>, u: &PathAt) -> f64 {
        match c {
            Some(c) => c.pull.sqrt(),
            None => u.excitation,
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

    /// Newton iterations of the last sub-step.
    pub fn last_iterations(&self) -> usize {
        self.int.stepper.stats().last_iterations
    }

    fn s(&self) -> &Kinematics {
        &self.int.state.x
    }

    /// Matrices of the lateral equation of motion at the inputs' grid speed.
    pub fn matrices(&self, inputs: &Inputs) -> Rigid4DofMatrices {
        self.p.matrices(self.p.speed(inputs.f_grid), inputs.excitation)
    }

    /// Complex amplitude of the steady unbalance response at speed Ω:
    /// q(t) = Re(Q̂ e^{iΘ(t)}) ([`crate::analysis::rigid4dof::unbalance_response`]).
    pub fn unbalance_response_at(&self, omega: f64, excitation: f64) -> Option<DVector<Complex64>> {
        unbalance_response(&self.p, omega, excitation)
    }

    /// [`RigidSim::unbalance_response_at`] at the inputs' grid speed.
    pub fn unbalance_response(&self, inputs: &Inputs) -> Option<DVector<Complex64>> {
        self.unbalance_response_at(self.p.speed(inputs.f_grid), inputs.excitation)
    }

    /// State: (x, y, θx, θy, ψ), rates and accelerations (slot 4: lead, slip, Ω̇).
    pub fn state(&self) -> &Kinematics {
        self.s()
    }

    /// Replace the state (5 components, as [`RigidSim::state`]) at the current time and
    /// inputs; the acceleration is made consistent.
    pub fn set_state(&mut self, q: DVector<f64>, v: DVector<f64>) -> Result<(), SimError> {
        if q.len() != N || v.len() != N {
            return Err(SimError::State(crate::bytes::BytesError::Length));
        }
        self.int.state.x.q = q;
        self.int.state.x.v = v;
        self.set_acceleration()
    }

    /// Hub angle Θ [rad].
    pub fn angle(&self) -> f64 {
        self.int.state.theta
    }

    /// Rotor speed Ω [rad/s].
    pub fn omega(&self) -> f64 {
        self.p.speed(self.inputs.f_grid) + self.s().v[SLOT]
    }

    /// Largest real part of the eigenvalues of the lateral motion at speed Ω (> 0: unstable).
    pub fn max_growth_rate_at(&self, omega: f64, excitation: f64) -> f64 {
        let mt = self.p.matrices(omega, excitation);
        modes::modes(&dm(&mt.m), &dm(&mt.c), &dm(&mt.k))
            .map(|ms| ms.iter().map(|m| m.eigenvalue_re).fold(f64::NEG_INFINITY, f64::max))
            .unwrap_or(f64::INFINITY)
    }

    /// [`RigidSim::max_growth_rate_at`] at the inputs' grid speed.
    pub fn max_growth_rate(&self, inputs: &Inputs) -> f64 {
        self.max_growth_rate_at(self.p.speed(inputs.f_grid), inputs.excitation)
    }

    fn law(&self, inputs: &Inputs) -> SyncTorque {
        self.p.sync_torque(inputs.excitation)
    }

    /// Electrical torque of the `paper_b` law at (ψ, slip) for the inputs (0 with the breaker
    /// open), on the lead ψ − φ/p over the grid angle.
    pub fn electrical_torque(&self, q: &DVector<f64>, v: &DVector<f64>, inputs: &Inputs) -> f64 {
        self.law_torque(q, v, inputs, self.path.phi(self.int.state.t), 0.0)
    }

    fn law_torque(&self, q: &DVector<f64>, v: &DVector<f64>, inputs: &Inputs, phi: f64, phi_rate: f64) -> f64 {
        if !inputs.breaker {
            return 0.0;
        }
        let law = self.law(inputs);
        let pp = law.pole_pairs;
        law.torque(wrap_lead(q[SLOT] - phi / pp, pp), v[SLOT] - phi_rate / pp)
    }

    /// T_el [N m] at a point: the salient-pole model's, or the `paper_b` law's.
    fn torque_at(&self, q: &DVector<f64>, v: &DVector<f64>, c: Option<&Coupling>, t: f64) -> f64 {
        self.torque_with(q, v, c, &self.path.at_time(t))
    }

    /// [`RigidSim::torque_at`] with the inputs `u`.
    fn torque_with(&self, q: &DVector<f64>, v: &DVector<f64>, c: Option<&Coupling>, u: &PathAt) -> f64 {
        match c {
            Some(c) => c.torque,
            None => self.law_torque(q, v, &u.inputs(), u.phi, u.phi_rate),
        }
    }

    /// Kinetic and potential energy (linear magnetics).
    pub fn energy(&self) -> (f64, f64) {
        let (q, v) = (v4(&self.s().q), v4(&self.s().v));
        let omega = self.omega();
        let mr = self.p.unbalance_mass * self.p.unbalance_radius;
        let phi = self.angle() + self.p.unbalance_angle;
        let kinetic = 0.5 * v.dot(&(self.mass * v))
            + 0.5 * self.p.polar_inertia() * omega * omega
            + mr * omega * (-v[0] * phi.sin() + v[1] * phi.cos());
        let st = &self.int.state;
        let c = self.coupling(&st.x.q, &st.x.v, &st.y, st.t);
        let e = self.field(c.as_ref(), st.t);
        let potential = 0.5 * q.dot(&((self.k_struct - self.k_mag * (e * e)) * q));
        (kinetic, potential)
    }

    /// Residual of the 5 equations of motion (and the 3 electrical ones) at (q, v, a, y, ẏ),
    /// hub angle Θ, the inputs of the point, into `r` (of length 5 + m); the gap closing in
    /// the Maxwell law is the reason of an error.
    fn residual_at(&self, at: &Point, r: &mut DVector<f64>) -> Result<(), String> {
        let theta = at.theta;
        // the point's vectors as arrays (one length check each, none per entry)
        let five = |x: &DVector<f64>| <[f64; N]>::try_from(&x.as_slice()[..N]).expect("five DOFs");
        let (q, v, a) = (five(&at.q), five(&at.v), five(&at.a));
        let u = PathAt::decode(&at.u);
        // the electrical side's values alone (no derivative: the tangent is built apart)
        let c = self.elec.as_ref().map(|e| {
            let x = <[f64; M_EL]>::try_from(&at.y.as_slice()[..M_EL]).expect("three electrical states");
            e.machine.forces(&x, &self.terminal_at(q[SLOT], v[SLOT], &u))
        });
        let omega = self.p.speed(u.f_grid) + v[SLOT];
        let e = match &c {
            Some(c) => c.pull.sqrt(),
            None => u.excitation,
        };
        let e2 = e * e;
        let mr = self.p.unbalance_mass * self.p.unbalance_radius;
        let (sn, cs) = (theta + self.p.unbalance_angle).sin_cos();
        let fm = if self.mag.residual_free() && e2.is_finite() {
            Vector4::zeros()
        } else {
            self.mag
                .residual_force(&Vector4::new(q[0], q[1], q[2], q[3]), theta, e)
                .map_err(|e| format!("rotor-stator contact: {e}"))?
        };
        // M a + (C + ΩG) v + (K − e²K_m) q − F_m on the matrices' nonzero entries
        let mut r4 = [0.0; 4];
        for (i, ri) in r4.iter_mut().enumerate() {
            *ri = self.lateral.row(i, &a, &v, &q, omega, e2) - fm[i];
        }
        r4[0] -= mr * (omega * omega * cs + a[SLOT] * sn);
        r4[1] -= mr * (omega * omega * sn - a[SLOT] * cs);
        let t_el = match &c {
            Some(c) => c.torque,
            None => self.law_torque(&at.q, &at.v, &u.inputs(), u.phi, u.phi_rate),
        };
        let rotor = self.p.polar_inertia() * a[SLOT] + mr * (-sn * a[0] + cs * a[1]) - u.t_hyd + t_el;
        let out = r.as_mut_slice();
        out[..4].copy_from_slice(&r4);
        out[SLOT] = rotor;
        if let Some(c) = &c {
            let (rows, yd) = (&mut out[N..N + M_EL], &at.yd.as_slice()[..M_EL]);
            for k in 0..M_EL {
                rows[k] = yd[k] - c.dx[k];
            }
        }
        Ok(())
    }

    /// Tangent (M, C, K) of the equations of motion (dense 5 × 5) at the field e (`paper_b`:
    /// with the torque law's slopes in the rotor row).
    fn tangent(
        &self,
        q: &DVector<f64>,
        v: &DVector<f64>,
        theta: f64,
        e: f64,
        inputs: &Inputs,
        phi: f64,
    ) -> [SMatrix<f64, N, N>; 3] {
        let omega = self.p.speed(inputs.f_grid) + v[SLOT];
        let e2 = e * e;
        let mr = self.p.unbalance_mass * self.p.unbalance_radius;
        let (sn, cs) = (theta + self.p.unbalance_angle).sin_cos();
        let mut m = SMatrix::<f64, N, N>::zeros();
        let mut c = SMatrix::<f64, N, N>::zeros();
        let mut k = SMatrix::<f64, N, N>::zeros();
        let c4 = self.c_bearing + self.gyro * omega;
        let k4 = self.k_struct - self.k_mag * e2;
        for i in 0..4 {
            for j in 0..4 {
                m[(i, j)] = self.mass[(i, j)];
                c[(i, j)] = c4[(i, j)];
                k[(i, j)] = k4[(i, j)];
            }
        }
        m[(SLOT, SLOT)] = self.p.polar_inertia();
        m[(0, SLOT)] = -mr * sn;
        m[(SLOT, 0)] = -mr * sn;
        m[(1, SLOT)] = mr * cs;
        m[(SLOT, 1)] = mr * cs;
        let gv = self.gyro * v4(v);
        for i in 0..4 {
            c[(i, SLOT)] = gv[i];
        }
        c[(0, SLOT)] -= 2.0 * mr * omega * cs;
        c[(1, SLOT)] -= 2.0 * mr * omega * sn;
        if inputs.breaker && self.elec.is_none() {
            let law = self.law(inputs);
            c[(SLOT, SLOT)] = law.damping;
            k[(SLOT, SLOT)] = law.stiffness(wrap_lead(q[SLOT] - phi / law.pole_pairs, law.pole_pairs));
        }
        [m, c, k]
    }

    /// The effective matrix of the stepper at `at` with coefficients `cf`, factorised: c_a M +
    /// c_v C + c_q K on the columns of the accelerations, and with the salient-pole model the
    /// exact blocks of its torque, pull and states (module doc).
    fn effective(&self, at: &Point, cf: &Coefficients) -> Result<Factor, String> {
        let singular = || "integration failed: effective matrix is singular".to_string();
        let u = PathAt::decode(&at.u);
        let c = self.coupling_with(&at.q, &at.v, &at.y, &u);
        let e = Self::field_with(c.as_ref(), &u);
        let [m, cc, k] = self.tangent(&at.q, &at.v, at.theta, e, &u.inputs(), u.phi);
        let mech = m * cf.a + cc * cf.v + k * cf.q;
        let Some(c) = c else {
            return SmallLu::new(&mech).map(Factor::Mech).ok_or_else(singular);
        };
        let mut j = SMatrix::<f64, NE, NE>::zeros();
        j.fixed_view_mut::<N, N>(0, 0).copy_from(&mech);
        let pp = self.p.pole_count as f64 / 2.0;
        let ob = self
            .elec
            .as_ref()
            .expect("coupling implies the model")
            .machine
            .bases
            .mechanical_speed();
        // rotor row: the torque's slopes
        j[(SLOT, SLOT)] += c.torque_delta * pp * cf.q + c.torque_speed * cf.v;
        for kk in 0..M_EL {
            j[(SLOT, N + kk)] += c.torque_x[kk] * cf.y;
        }
        // lateral rows: ∂r/∂s = −K_m q − F_m(√s)/s (the shape and Maxwell loads scale with s)
        if c.pull > 0.0 {
            let q4 = v4(&at.q);
            let fm = self
                .mag
                .residual_force(&q4, at.theta, e)
                .map_err(|e| format!("rotor-stator contact: {e}"))?;
            let g = -(self.k_mag * q4) - fm / c.pull;
            for i in 0..4 {
                j[(i, SLOT)] += g[i] * c.pull_delta * pp * cf.q;
                for kk in 0..M_EL {
                    j[(i, N + kk)] += g[i] * c.pull_x[kk] * cf.y;
                }
            }
        }
        // the electrical rows: R_x = ẋ − f(x, δ, Ω, …)
        let jac = &c.jacobian;
        for r in 0..M_EL {
            j[(N + r, SLOT)] -= jac.f_delta[r] * pp * cf.q + jac.f_omega[r] / ob * cf.v;
            for kk in 0..M_EL {
                j[(N + r, N + kk)] = if r == kk { cf.yd } else { 0.0 } - jac.f_x[r][kk] * cf.y;
            }
        }
        SmallLu::new(&j).map(Factor::Elec).ok_or_else(singular)
    }

    /// Consistent acceleration: M(Θ) a = −R(q, v, 0).
    fn set_acceleration(&mut self) -> Result<(), SimError> {
        let t = self.int.state.t;
        self.make_consistent()
            .map_err(|reason| SimError::Discard { time: t, reason })
    }

    /// Lateral steady periodic state at speed Ω and hub angle Θ (unbalance and shapes).
    fn periodic(&self, omega: f64, excitation: f64, notices: &mut Vec<Notice>) -> Option<(Vector4<f64>, Vector4<f64>)> {
        let qhat = self.unbalance_response_at(omega, excitation)?;
        let theta = self.angle();
        let (q, v) = harmonic::evaluate(&qhat, omega, theta);
        let (mut q, mut v) = (v4(&q), v4(&v));
        if !self.mag.shapes.is_zero() {
            // plus the periodic response to the shape loads (36 harmonics, as the thesis)
            match shape_response::shape_response(&self.p, &self.mag, omega, excitation, 36, 512) {
                Ok(sr) => {
                    let (qs, vs) = sr.state_at(theta);
                    q += qs;
                    v += vs;
                }
                Err(e) => notices.push(Notice {
                    warning: true,
                    text: format!("no steady shape response ({e}); shapes start from the unbalance orbit"),
                }),
            }
        }
        Some((q, v))
    }
}

impl Dynamics for RigidSim {
    fn rotor_slot(&self) -> Option<usize> {
        Some(SLOT)
    }

    fn reference_speed(&self) -> f64 {
        self.p.speed(self.inputs.f_grid)
    }

    /// The inputs of the step's path at t ([`PathAt`]).
    fn inputs_at(&self, t: f64) -> PointInputs {
        self.path.at_time(t).encode()
    }

    fn residual(&mut self, at: &Point) -> Result<DVector<f64>, String> {
        let mut r = DVector::zeros(N + self.m());
        self.residual_at(at, &mut r)?;
        Ok(r)
    }

    fn residual_into(&mut self, at: &Point, out: &mut DVector<f64>) -> Result<(), String> {
        self.residual_at(at, out)
    }

    /// The tangent at the point with the inputs it carries (a function of the point alone).
    fn factorise(&mut self, at: &Point, c: &Coefficients) -> Result<(), String> {
        self.lu = Some(self.effective(at, c)?);
        Ok(())
    }

    fn solve(&mut self, r: &DVector<f64>) -> Result<DVector<f64>, String> {
        let mut x = r.clone();
        self.solve_in_place(&mut x)?;
        Ok(x)
    }

    fn solve_in_place(&mut self, r: &mut DVector<f64>) -> Result<(), String> {
        let wrong = || "residual of the wrong length".to_string();
        match self.lu.as_ref().ok_or("no factorised tangent")? {
            Factor::Mech(lu) => lu.solve_in_place(r.as_mut_slice().try_into().map_err(|_| wrong())?),
            Factor::Elec(lu) => lu.solve_in_place(r.as_mut_slice().try_into().map_err(|_| wrong())?),
        }
        Ok(())
    }

    /// The speed Ω, against the larger of |Ω| and the reference speed.
    fn drift(&self, _q: &DVector<f64>, v: &DVector<f64>) -> Option<(f64, f64)> {
        let omega = self.reference_speed() + v[SLOT];
        Some((omega, omega.abs().max(self.reference_speed())))
    }

    fn admissible(&mut self, s: &State) -> Result<(), String> {
        let q4 = v4(&s.x.q);
        if !self.mag.may_touch(&q4) {
            return Ok(());
        }
        let (gap, at) = self.mag.min_gap(&q4, s.theta);
        if gap <= 0.0 {
            return Err(format!(
                "rotor-stator contact: the smallest air gap {gap:.4e} m (at {at:.4} rad) has closed (nominal {:.4e} m); the model is not valid",
                self.p.air_gap()
            ));
        }
        Ok(())
    }
}

impl Integrated for RigidSim {
    fn integration(&mut self) -> &mut Integration {
        &mut self.int
    }

    fn max_substep(&self) -> f64 {
        self.settings.max_step
    }
}

impl MachineSim for RigidSim {
    fn kind(&self) -> ModelKind {
        ModelKind::Rigid4Dof
    }

    fn initialize(&mut self, t0: f64, inputs: &Inputs) -> Result<Vec<Notice>, SimError> {
        check_inputs(inputs)?;
        let mut notices = Vec::new();
        self.int.state = State::zeros(N, self.m());
        self.int.state.t = t0;
        self.inputs = *inputs;
        self.path = InputPath::held(*inputs, t0, 0.0);
        let omega_s = self.p.speed(inputs.f_grid);
        let law = self.law(inputs);
        // the electrical side's start: its states and E_fd,0, and the load angle
        let mut elec_start = None;
        if let Some(e) = self.elec.as_mut() {
            let (st, why) = e.start(inputs);
            if let Some(why) = why {
                notices.push(Notice {
                    warning: true,
                    text: format!("no synchronous operating point ({why}); starting synchronised and accelerating"),
                });
            }
            self.int.state.y = DVector::from_column_slice(&st.x);
            elec_start = Some(st);
        }
        let synchronous = match elec_start {
            Some(st) => st.synchronous,
            None => inputs.breaker && law.k_s != 0.0,
        };
        let omega0 = if inputs.breaker {
            omega_s
        } else {
            self.settings.init_speed
        };
        self.int.state.x.v[SLOT] = omega0 - omega_s;
        if self.settings.steady_start {
            let mut steady = inputs.t_hyd == 0.0;
            if synchronous {
                let lead = match elec_start {
                    Some(st) => Ok(st.delta / (self.p.pole_count as f64 / 2.0)),
                    None => law.lead_for_torque(inputs.t_hyd).map_err(|e| e.to_string()),
                };
                match lead {
                    Ok(psi) => {
                        self.int.state.x.q[SLOT] = psi;
                        steady = true;
                    }
                    Err(e) => notices.push(Notice {
                        warning: true,
                        text: format!("no synchronous operating point ({e}); starting at rest"),
                    }),
                }
            } else if inputs.breaker && inputs.t_hyd != 0.0 && elec_start.is_none() {
                notices.push(Notice {
                    warning: true,
                    text: format!(
                        "T_hyd = {:.4e} N m has no synchronous equilibrium without synchronising torque (excitation or magnetic.k_tangential zero); starting synchronised and accelerating",
                        inputs.t_hyd
                    ),
                });
            }
            if steady && omega0 > 0.0 {
                // the field of the radial pull at the start
                let st = &self.int.state;
                let c = self.coupling(&st.x.q, &st.x.v, &st.y, t0);
                let field = self.field(c.as_ref(), t0);
                let growth = self.max_growth_rate_at(omega0, field);
                if growth > 0.0 {
                    notices.push(Notice {
                        warning: true,
                        text: format!(
                            "no steady periodic state: the machine is unstable at this operating point (growth rate {growth:.4e} 1/s); starting at rest"
                        ),
                    });
                } else if let Some((q, v)) = self.periodic(omega0, field, &mut notices) {
                    for i in 0..4 {
                        self.int.state.x.q[i] = q[i];
                        self.int.state.x.v[i] = v[i];
                    }
                } else {
                    notices.push(Notice {
                        warning: true,
                        text: "no steady periodic state (undamped resonance); starting at rest".into(),
                    });
                }
            }
        }
        let (theta, psi) = (self.int.state.theta, self.int.state.x.q[SLOT]);
        self.phase.start(t0, theta, psi, inputs);
        self.path.phi0 = self.phase.phi;
        self.set_acceleration()?;
        let o = self.outputs();
        crate::machine::initial_air_gap(o.airgap_min, o.airgap_min_angle, self.p.air_gap())?;
        Ok(notices)
    }

    fn step_with_rates(&mut self, h: f64, inputs: &Inputs, rates: &InputRates) -> Result<(), SimError> {
        check_inputs(inputs)?;
        rates.check().map_err(SimError::Input)?;
        self.check_step(h)?;
        if inputs.f_grid != self.inputs.f_grid {
            // Ω is continuous: the slip takes the change of the field speed
            self.int.state.x.v[SLOT] += self.p.speed(self.inputs.f_grid) - self.p.speed(inputs.f_grid);
        }
        let changed = *inputs != self.inputs;
        let excitation_changed = inputs.excitation != self.inputs.excitation;
        self.inputs = *inputs;
        let (t, theta, psi) = (self.int.state.t, self.int.state.theta, self.int.state.x.q[SLOT]);
        let phi = self.phase.at_step(t, theta, psi, inputs);
        self.path = InputPath {
            start: *inputs,
            rates: *rates,
            t0: t,
            phi0: phi,
        };
        if excitation_changed || (self.elec.is_some() && changed) {
            // the matrices (paper_b) or the electrical rates changed: restart the rates
            // consistently
            self.set_acceleration()?;
        }
        let r = self.advance(h);
        self.phase.phi = self.path.phi(self.int.state.t);
        r
    }

    fn time(&self) -> f64 {
        self.int.state.t
    }

    fn check_state(&mut self) -> Result<(), String> {
        self.admissible_now()
    }

    fn start_field(&self) -> f64 {
        self.elec.map_or(0.0, |e| e.machine.efd0)
    }

    fn array_output(&self, which: super::ArrayId, out: &mut Vec<f64>) {
        let st = &self.int.state;
        let c = self.coupling(&st.x.q, &st.x.v, &st.y, st.t);
        super::arrays::rigid_array(
            which,
            &self.mag,
            &v4(&st.x.q),
            st.theta,
            self.field(c.as_ref(), st.t),
            out,
        );
    }

    fn outputs(&self) -> Outputs {
        let st = &self.int.state;
        let c = self.coupling(&st.x.q, &st.x.v, &st.y, st.t);
        let e = self.field(c.as_ref(), st.t);
        let e2 = e * e;
        let q = v4(&self.s().q);
        let v = v4(&self.s().v);
        let theta = self.angle();
        let load = self.k_struct * q + self.c_bearing * v;
        let fb = -load;
        let (upper, lower) = self.p.bearing_reactions(&load);
        let fm = self.mag.force(&q, theta, e).unwrap_or_else(|_| self.k_mag * q * e2);
        let (gap_min, dir) = self.mag.min_gap(&q, theta);
        let omega = self.omega();
        let t_el = self.torque_at(&st.x.q, &st.x.v, c.as_ref(), st.t);
        let pp = self.p.pole_count as f64 / 2.0;
        let mut o = Outputs {
            shaft_x: q[0],
            shaft_y: q[1],
            shaft_theta_x: q[2],
            shaft_theta_y: q[3],
            speed: omega,
            angle: theta,
            load_angle: pp * wrap_lead(self.s().q[SLOT] - self.path.phi(st.t) / pp, pp),
            bearing_fx: fb[0],
            bearing_fy: fb[1],
            ump_fx: fm[0],
            ump_fy: fm[1],
            airgap_min: gap_min,
            airgap_min_angle: dir,
            t_el,
            p_el: t_el * omega,
            // linear bearings have no clearance: eccentricity is defined for tilting pads only;
            // the load angle is the direction of the reaction's opposite (the journal offset)
            bearing_upper_fx: upper[0],
            bearing_upper_fy: upper[1],
            bearing_upper_load_angle: (-upper[1]).atan2(-upper[0]),
            bearing_lower_fx: lower[0],
            bearing_lower_fy: lower[1],
            bearing_lower_load_angle: (-lower[1]).atan2(-lower[0]),
            ..Outputs::default()
        };
        if let (Some(el), Some(c)) = (&self.elec, &c) {
            o.set_electrical(&el.machine.outputs(&Self::xel(&st.y), c));
        }
        o
    }

    fn save(&self, w: &mut Writer) {
        self.int.save(w);
        self.inputs.save(w);
        self.path.save(w);
        self.phase.save(w);
        w.f64(self.start_field());
    }

    fn load(&mut self, r: &mut Reader) -> Result<(), SimError> {
        let mut int = self.int.clone();
        int.load(r, N, self.m())?;
        let inputs = Inputs::load(r)?;
        let path = InputPath::load(r)?;
        let mut phase = self.phase;
        phase.load(r)?;
        let efd0 = r.f64()?;
        if !efd0.is_finite() {
            return Err(SimError::State(crate::bytes::BytesError::Length));
        }
        self.int = int;
        self.inputs = inputs;
        self.path = path;
        self.phase = phase;
        if let Some(e) = self.elec.as_mut() {
            e.machine.efd0 = efd0;
        }
        self.lu = None;
        Ok(())
    }

    fn clone_box(&self) -> Box<dyn MachineSim> {
        Box::new(self.clone())
    }

    fn stepper_stats(&self) -> Option<crate::solver::stepper::Stats> {
        Some(self.int.stepper.stats())
    }

    fn equations(&mut self) -> &mut dyn super::equations::Equations {
        self
    }
}

impl super::equations::Equations for RigidSim {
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
        super::equations::Unknowns {
            states: super::equations::electrical_states(self.elec.is_some()),
            ..rigid_unknowns(&self.p, false, SLOT, self.p.air_gap())
        }
    }

    fn layout(&self) -> super::equations::Layout<'_> {
        super::equations::Layout::Rigid {
            p: &self.p,
            journals: false,
            slot: Some(SLOT),
        }
    }

    fn speed_source(&self) -> super::equations::SpeedSource {
        super::equations::SpeedSource::Grid {
            poles: self.p.pole_count,
        }
    }
}

/// The unknowns of the rigid machine: rotor (x, y, θx, θy), with `journals` the journal
/// centres at bearings a and b (nonlinear on the scale `clearance`), and the rotor lead ψ
/// in `slot` (nonlinear over one pole pitch, the sinusoidal torque law's period).
pub fn rigid_unknowns(p: &Rigid4DofParams, journals: bool, slot: usize, clearance: f64) -> super::equations::Unknowns {
    use super::equations::Unknown;
    let gap = p.air_gap();
    let arm = (0.5 * p.pole_height + p.pole_offset.abs()).max(1e-3);
    let u = |name: &str, unit: &'static str, scale: f64| Unknown {
        name: name.into(),
        unit,
        scale,
    };
    let mut dofs = vec![
        u("shaft.x", "m", gap),
        u("shaft.y", "m", gap),
        u("shaft.theta_x", "rad", gap / arm),
        u("shaft.theta_y", "rad", gap / arm),
    ];
    if journals {
        for n in [
            "journal_upper.x",
            "journal_upper.y",
            "journal_lower.x",
            "journal_lower.y",
        ] {
            dofs.push(u(n, "m", clearance));
        }
    }
    debug_assert_eq!(dofs.len(), slot);
    dofs.push(u("rotor.lead", "rad", 2.0 / p.pole_count as f64));
    super::equations::Unknowns {
        dofs,
        states: Vec::new(),
    }
}

/// Inputs must be finite; the grid frequency non-negative.
pub fn check_inputs(i: &Inputs) -> Result<(), SimError> {
    if !i.f_grid.is_finite() || i.f_grid < 0.0 {
        return Err(SimError::Input(format!(
            "f_grid = {} Hz must be finite and >= 0",
            i.f_grid
        )));
    }
    if !i.excitation.is_finite() || i.excitation < 0.0 {
        return Err(SimError::Input(format!(
            "excitation = {} must be finite and >= 0",
            i.excitation
        )));
    }
    if !i.t_hyd.is_finite() {
        return Err(SimError::Input(format!("T_hyd = {} N m must be finite", i.t_hyd)));
    }
    if !i.v_grid.is_finite() || i.v_grid < 0.0 {
        return Err(SimError::Input(format!(
            "V_grid = {} must be finite and >= 0",
            i.v_grid
        )));
    }
    if !i.grid_angle.is_finite() {
        return Err(SimError::Input(format!(
            "grid.angle = {} rad must be finite",
            i.grid_angle
        )));
    }
    Ok(())
}
