//! Time-domain simulation of the Paper A rig (`ModelKind::TiltingPadRig`): rigid rotor,
//! two tilting-pad bearings on brackets (`mechanics::tilting_pad_rig`), the bearing force law
//! of Paper A (`bearing::force`) evaluated at every Newton iteration of every sub-step of the
//! one stepper ([`crate::solver::stepper`]), its exact tangent in the 8 × 8 Newton tangent,
//! taken fresh at the first iterate of every sub-step ([`Refactorisation::default`],
//! [`Reuse::EverySubstep`](crate::solver::stepper::Reuse::EverySubstep)): the film's tangent
//! turns with the load angle, whose N-pad phase ψ = N(α − θ₀) moves by 2πN/480 ≈ 0.1 rad per
//! sub-step on the synchronous orbit, so a tangent kept from the last sub-step contracted too
//! slowly (3 iterations and a refactorisation in every sub-step: 4.3 iterations a sub-step,
//! against 3.0 with the fresh one, the same number of factorisations; an 8 × 8 factorisation
//! costs less than one evaluation of the two films); sub-steps no longer than `solver.max_step` and
//! 1/`rig.steps_per_revolution` of a revolution. A sub-step whose journal left a bearing's
//! coefficient map is discarded.
//!
//! Kernel: the equations in fixed-size 8-vectors (no heap allocation in a step): M is
//! diagonal, C = ΩG has two entries, K the brackets' diagonal; each journal map is
//! e = B q = (x + ρ θy − x_h, y − ρ θx − y_h) with the journal's arm ρ and its housing's
//! (x_h, y_h), each column of B one nonzero: the tangent is assembled on the entries each
//! journal meets ([`tangent_rows`]) and factorised on the stack ([`SmallLu`]). A factorisation and the residual at its point share one
//! evaluation of each bearing's law (force and tangent,
//! [`JournalForce::evaluate_tangent`]); the other iterations evaluate the force alone
//! ([`JournalForce::evaluate_force`]). The unbalance's direction is that of the point's rotor
//! angle, the same at every iteration of a sub-step (Θ is prescribed): it is kept from one
//! evaluation to the next while Θ stays.
//!
//! Speed: the rig turns at the parameter `rig.speed` [rad/s]; the FMU input `f_grid` is not
//! used (a test rig has no grid), nor `excitation` (no magnetic field), nor `T_hyd` and
//! `breaker`: the speed is imposed, not a state (an electric drive holds it), and T_el, P_el
//! and load_angle stay 0. The rotor angle Θ = Ω t is integrated exactly.
//!
//! Coefficients: at construction each bearing's pad-assembly solver computes its
//! k^max/k^min(ε) map at the rig speed (a few seconds; identical bearings are computed once).
//!
//! Start: at rest, centred, at t0. With `init.steady_state` the rig first runs whole
//! revolutions internally until its state is periodic ([`RigSim::preroll`]: a revolution
//! changes it by less than 1e-7 of the clearance; at most 40 revolutions; the film damps the
//! start transient by ~1e-4 a revolution, so the preset needs 3) and starts from there at t0,
//! the rotor angle continuing from the pre-roll (only its value mod 2π matters), so that
//! outputs begin on the periodic orbit.

use super::*;
use crate::bearing::coupling::{AttachedBearing, JournalForces};
use crate::bearing::force::{JournalForce, JournalTangent};
use crate::bearing::map_cache::MapContext;
use crate::bytes::{Reader, Writer};
use crate::machine::Machine;
use crate::mechanics::tilting_pad_rig::{RigParams, NDOF};
use crate::solver::genalpha::Kinematics;
use crate::solver::small_lu::SmallLu;
use crate::solver::stepper::Refactorisation;
use crate::solver::stepper::{Coefficients, Point};
use nalgebra::{DMatrix, DVector, Matrix2, SVector};
use std::sync::Arc;

type V8 = SVector<f64, NDOF>;

/// Most revolutions run before t0 when `init.steady_state` is set
/// ([`crate::limits::PREROLL_MAX_REVOLUTIONS`]; the rig stops earlier once its state is periodic,
/// [`RigSim::preroll`]).
pub const PREROLL_REVOLUTIONS: f64 = crate::limits::PREROLL_MAX_REVOLUTIONS as f64;

/// Distance between two states of the rig one revolution apart, in the state's natural
/// units: max over the DOFs i of |Δq_i|/s_i, |Δv_i|/(Ω s_i) and |Δa_i|/(Ω² s_i), s_i the
/// scale of DOF i (the bearing clearance for a displacement, the clearance over half the
/// span for a tilt: [`Equations::unknowns`](super::equations::Equations::unknowns)). Zero on
/// a periodic orbit sampled once a revolution.
pub fn periodic_distance(a: &Kinematics, b: &Kinematics, omega: f64, scales: &[f64]) -> f64 {
    let w = omega.max(f64::MIN_POSITIVE);
    let mut d = 0.0f64;
    for (i, s) in scales.iter().enumerate() {
        d = d
            .max((a.q[i] - b.q[i]).abs() / s)
            .max((a.v[i] - b.v[i]).abs() / (w * s))
            .max((a.a[i] - b.a[i]).abs() / (w * w * s));
    }
    d
}

#[derive(Clone)]
pub struct RigSim {
    pub p: RigParams,
    settings: SolverSettings,
    /// Time, rotor angle Θ = Ω t, the 8 DOFs.
    int: Integration,
    /// diag M, the gyroscopic entry J_p Ω, the bracket stiffness, the journals' arms ρ
    /// (e = (x + ρ θy − x_h, y − ρ θx − y_h)).
    m: V8,
    jp_omega: f64,
    k_bracket: f64,
    arms: [f64; 2],
    pub forces: JournalForces,
    lu: Option<SmallLu<NDOF>>,
    /// Largest ε seen by the kernel since the last admissibility check.
    max_eps: f64,
    /// The unbalance's direction (sin, cos) of the angle Θ + unbalance angle it was last
    /// taken at (a function of that angle alone, kept while it stays).
    unbalance_dir: (f64, f64, f64),
}

impl RigSim {
    /// Build with the bearings' force laws (from [`crate::bearing::spec::bearing_pair`] or
    /// any other source).
    pub fn new(
        p: RigParams,
        settings: SolverSettings,
        upper: Arc<dyn JournalForce>,
        lower: Arc<dyn JournalForce>,
    ) -> Self {
        let [bu, bl] = p.journal_maps();
        let dm = |b: nalgebra::SMatrix<f64, 2, NDOF>| DMatrix::from_fn(2, NDOF, |i, j| b[(i, j)]);
        let forces = JournalForces::new(
            vec![
                AttachedBearing { law: upper, b: dm(bu) },
                AttachedBearing { law: lower, b: dm(bl) },
            ],
            p.speed,
        );
        let mm = p.mass_matrix();
        RigSim {
            m: V8::from_fn(|i, _| mm[(i, i)]),
            jp_omega: p.j_p * p.speed,
            k_bracket: p.bracket_k,
            arms: p.journal_arms(),
            int: Integration::new(&settings, Refactorisation::default(), State::zeros(NDOF, 0)),
            settings,
            forces,
            lu: None,
            max_eps: 0.0,
            unbalance_dir: (f64::NAN, 0.0, 0.0),
            p,
        }
    }

    /// Build from parameter values: runs the pad solver for both bearings (or takes the
    /// machine file's coefficient tables).
    pub fn from_values(values: &ParamValues, machine: &Machine, settings: SolverSettings) -> Result<Self, SimError> {
        Self::from_values_in(values, machine, settings, &mut MapContext::none())
    }

    /// [`RigSim::from_values`] with the maps shared in the process or read from `ctx.dir`.
    pub fn from_values_in(
        values: &ParamValues,
        machine: &Machine,
        settings: SolverSettings,
        ctx: &mut MapContext,
    ) -> Result<Self, SimError> {
        let p = RigParams::from_values(values)?;
        let omega_ref = if p.speed > 0.0 { p.speed } else { 100.0 };
        let [fu, fl] = crate::bearing::spec::bearing_pair(values, &machine.bearing_coefficients, omega_ref, ctx)?;
        Ok(RigSim::new(p, settings, fu, fl))
    }

    pub fn state(&self) -> &Kinematics {
        &self.int.state.x
    }

    pub fn angle(&self) -> f64 {
        self.int.state.theta
    }

    /// The steady start: whole revolutions (one [`Integrated::advance`] of `rig.steps_per_revolution`
    /// sub-steps each) from the current state until the state after a revolution equals the
    /// state a revolution earlier, [`periodic_distance`] d ≤
    /// [`PREROLL_PERIODIC_TOLERANCE`](crate::limits::PREROLL_PERIODIC_TOLERANCE), and the
    /// distance still to go, estimated as d·r/(1 − r) for the ratio r of the last two distances
    /// (the tail of a geometric contraction), is below it as well; at most
    /// [`PREROLL_MAX_REVOLUTIONS`](crate::limits::PREROLL_MAX_REVOLUTIONS). The period map of
    /// the rig is a contraction onto its periodic orbit (the film damps the start transient by
    /// ~1e-4 a revolution on the preset), so the state it stops at is on the orbit to the
    /// tolerance. Returns the revolutions run, the last distance and whether it is periodic.
    pub fn preroll(&mut self) -> Result<(usize, f64, bool), SimError> {
        use crate::limits::{PREROLL_MAX_REVOLUTIONS, PREROLL_PERIODIC_TOLERANCE as TOL};
        let period = 2.0 * std::f64::consts::PI / self.p.speed;
        self.check_step(period)
            .map_err(|e| SimError::Input(format!("the start's pre-roll, one revolution a step: {e}")))?;
        let scales: Vec<f64> = super::equations::Equations::unknowns(self)
            .dofs
            .iter()
            .map(|u| u.scale)
            .collect();
        let mut prev = self.int.state.x.clone();
        let mut last = f64::INFINITY;
        for rev in 1..=PREROLL_MAX_REVOLUTIONS {
            self.advance(period)?;
            let d = periodic_distance(&prev, &self.int.state.x, self.p.speed, &scales);
            let r = d / last;
            let rest = if r < 1.0 { d * r / (1.0 - r) } else { f64::INFINITY };
            if d <= TOL && rest <= TOL {
                return Ok((rev, d, true));
            }
            last = d;
            prev.clone_from(&self.int.state.x);
        }
        Ok((PREROLL_MAX_REVOLUTIONS, last, false))
    }

    /// Output of one bearing: (force on the rotor, ε, α).
    fn bearing_out(&self, i: usize) -> ([f64; 2], f64, f64) {
        let s = self.forces.state(i, &self.state().q, &self.state().v);
        (s.force, s.eps, s.alpha)
    }
}

impl RigSim {
    /// The journal displacement and velocity of bearing `i` at (q, v):
    /// e = (x + ρ θy − x_h, y − ρ θx − y_h).
    fn journal(&self, i: usize, q: &V8, v: &V8) -> ([f64; 2], [f64; 2]) {
        let (rho, h) = (self.arms[i], 4 + 2 * i);
        let e = |q: &V8| [q[0] + rho * q[3] - q[h], q[1] - rho * q[2] - q[h + 1]];
        (e(q), e(v))
    }

    /// Both bearings' law at (q, v): force, tangent, ε (the largest ε is kept for the range
    /// check).
    fn bearings(&mut self, q: &V8, v: &V8) -> [JournalTangent; 2] {
        let st = |i: usize| {
            let (e, ed) = self.journal(i, q, v);
            self.forces.bearings[i].law.evaluate_tangent(e, ed, self.p.speed)
        };
        let s = [st(0), st(1)];
        self.max_eps = self.max_eps.max(s[0].eps).max(s[1].eps);
        s
    }

    /// Both bearings' forces at (q, v) without their tangents (the residual's), the largest ε
    /// kept as [`RigSim::bearings`] does.
    fn bearing_forces(&mut self, q: &V8, v: &V8) -> [[f64; 2]; 2] {
        let st = |i: usize| {
            let (e, ed) = self.journal(i, q, v);
            self.forces.bearings[i].law.evaluate_force(e, ed, self.p.speed)
        };
        let (s0, s1) = (st(0), st(1));
        self.max_eps = self.max_eps.max(s0.1).max(s1.1);
        [s0.0, s1.0]
    }

    /// (sin, cos) of the unbalance's angle Θ + unbalance angle at rotor angle `theta`, kept
    /// from the last call while the angle is the same.
    fn unbalance_direction(&mut self, theta: f64) -> (f64, f64) {
        let angle = theta + self.p.unbalance_angle;
        if angle != self.unbalance_dir.0 {
            let (sn, cs) = angle.sin_cos();
            self.unbalance_dir = (angle, sn, cs);
        }
        (self.unbalance_dir.1, self.unbalance_dir.2)
    }

    /// M a + C v + K q − F_unbalance(Θ) − Σ Bᵀ F(B q, B v), the bearings' forces and the
    /// unbalance's direction (sin, cos) given; Bᵀ F = (F_x, F_y, −ρ F_y, ρ F_x) on the rotor,
    /// −F on the housing.
    fn residual_with(&self, at: &Point, (sn, cs): (f64, f64), forces: &[[f64; 2]; 2], out: &mut DVector<f64>) {
        let (q, v, a) = (&at.q, &at.v, &at.a);
        let fu = self.p.unbalance_mass * self.p.unbalance_radius * self.p.speed * self.p.speed;
        let mut r = V8::from_fn(|i, _| self.m[i] * a[i]);
        r[2] += self.jp_omega * v[3];
        r[3] -= self.jp_omega * v[2];
        for i in 4..NDOF {
            r[i] += self.k_bracket * q[i];
        }
        r[0] -= fu * cs;
        r[1] -= fu * sn;
        for (i, (&rho, f)) in self.arms.iter().zip(forces).enumerate() {
            r[0] -= f[0];
            r[1] -= f[1];
            r[2] += rho * f[1];
            r[3] -= rho * f[0];
            r[4 + 2 * i] += f[0];
            r[5 + 2 * i] += f[1];
        }
        out.as_mut_slice().copy_from_slice(r.as_slice());
    }

    /// c_a M + c_v C + c_q K − Σ Bᵀ(c_q ∂F/∂e + c_v ∂F/∂ė)B, factorised ([`SmallLu`]).
    fn factorise_with(&mut self, c: &Coefficients, st: &[JournalTangent; 2]) -> Result<(), String> {
        let d: [Matrix2<f64>; 2] = std::array::from_fn(|i| st[i].dfde * c.q + st[i].dfdv * c.v);
        let j = tangent_rows(&self.m, self.jp_omega, self.k_bracket, self.arms, c, &d);
        self.lu = Some(SmallLu::from_rows(j).ok_or("integration failed: effective matrix is singular")?);
        Ok(())
    }
}

/// The nonzero of column `k` of journal `i`'s map B = [I, ρ L, −I on housing i] (arm ρ):
/// its row and value (every column of B has one nonzero, or none: then `None`).
#[inline]
fn journal_entry(i: usize, rho: f64, k: usize) -> Option<(usize, f64)> {
    match k {
        0 => Some((0, 1.0)),
        1 => Some((1, 1.0)),
        2 => Some((1, -rho)),
        3 => Some((0, rho)),
        _ if k == 4 + 2 * i => Some((0, -1.0)),
        _ if k == 5 + 2 * i => Some((1, -1.0)),
        _ => None,
    }
}

/// The rows of the tangent c_a M + c_v C + c_q K − Σ B_iᵀ D_i B_i with the films' Newton
/// blocks D_i = c_q ∂F/∂e + c_v ∂F/∂ė: B_i has one nonzero b(k) in each column k, in row
/// m(k), so (B_iᵀ D_i B_i)_jk = (b(j) D_i[m(j), m(k)]) b(k), the products of the dense
/// (B_iᵀ D_i) B_i in their order (the terms with a zero of B are exact zeros): the dense
/// product's values, on the 6 × 6 entries each journal meets.
fn tangent_rows(
    m: &V8,
    jp_omega: f64,
    k_bracket: f64,
    arms: [f64; 2],
    c: &Coefficients,
    d: &[Matrix2<f64>; 2],
) -> [[f64; NDOF]; NDOF] {
    let mut j = [[0.0; NDOF]; NDOF];
    for (i, row) in j.iter_mut().enumerate() {
        row[i] = m[i] * c.a;
    }
    j[2][3] += c.v * jp_omega;
    j[3][2] -= c.v * jp_omega;
    for (i, row) in j.iter_mut().enumerate().skip(4) {
        row[i] += c.q * k_bracket;
    }
    for (i, (&rho, d)) in arms.iter().zip(d).enumerate() {
        let cols = [0, 1, 2, 3, 4 + 2 * i, 5 + 2 * i];
        for &r in &cols {
            let Some((mr, br)) = journal_entry(i, rho, r) else {
                continue;
            };
            for &k in &cols {
                let Some((mk, bk)) = journal_entry(i, rho, k) else {
                    continue;
                };
                j[r][k] -= (br * d[(mr, mk)]) * bk;
            }
        }
    }
    j
}

impl Dynamics for RigSim {
    fn reference_speed(&self) -> f64 {
        self.p.speed
    }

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
        let f = self.bearing_forces(&q, &v);
        let dir = self.unbalance_direction(at.theta);
        self.residual_with(at, dir, &f, out);
        Ok(())
    }

    fn factorise(&mut self, at: &Point, c: &Coefficients) -> Result<(), String> {
        let (q, v) = (
            V8::from_column_slice(at.q.as_slice()),
            V8::from_column_slice(at.v.as_slice()),
        );
        let st = self.bearings(&q, &v);
        self.factorise_with(c, &st)
    }

    fn factorise_residual(&mut self, at: &Point, c: &Coefficients, out: &mut DVector<f64>) -> Result<(), String> {
        let (q, v) = (
            V8::from_column_slice(at.q.as_slice()),
            V8::from_column_slice(at.v.as_slice()),
        );
        let st = self.bearings(&q, &v);
        self.factorise_with(c, &st)?;
        let dir = self.unbalance_direction(at.theta);
        self.residual_with(at, dir, &st.map(|s| s.force), out);
        Ok(())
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

    /// The journal inside every bearing's coefficient map at every evaluation of the sub-step.
    fn admissible(&mut self, _s: &State) -> Result<(), String> {
        let eps = std::mem::take(&mut self.max_eps).max(self.forces.take_max_eps());
        let lim = self.forces.eps_limit();
        if eps > lim {
            return Err(format!(
                "journal eccentricity ratio {eps:.4} beyond the bearing coefficient map ({lim:.4}): the journal approaches the pads"
            ));
        }
        Ok(())
    }
}

impl Integrated for RigSim {
    fn integration(&mut self) -> &mut Integration {
        &mut self.int
    }

    /// `solver.max_step`, and a revolution in `rig.steps_per_revolution` sub-steps.
    fn max_substep(&self) -> f64 {
        let rev = if self.p.speed > 0.0 {
            2.0 * std::f64::consts::PI / self.p.speed / self.p.steps_per_rev as f64
        } else {
            f64::INFINITY
        };
        self.settings.max_step.min(rev)
    }
}

impl MachineSim for RigSim {
    fn kind(&self) -> ModelKind {
        ModelKind::TiltingPadRig
    }

    fn initialize(&mut self, t0: f64, _inputs: &Inputs) -> Result<Vec<Notice>, SimError> {
        let mut notices = Vec::new();
        self.int.state = State::zeros(NDOF, 0);
        self.make_consistent()
            .map_err(|reason| SimError::Discard { time: 0.0, reason })?;
        if self.settings.steady_start && self.p.speed > 0.0 {
            let (revolutions, distance, periodic) = self.preroll()?;
            // keep the orbit, restart the clock; Θ continues (only its value mod 2π matters)
            notices.push(Notice {
                warning: !periodic,
                text: if periodic {
                    format!(
                        "rig: {revolutions} revolutions run before t0 to reach the periodic orbit (a revolution changes the state by {distance:.1e} of the clearance)"
                    )
                } else {
                    format!(
                        "rig: after {revolutions} revolutions before t0 a revolution still changes the state by {distance:.1e} of the clearance (periodic: {:.0e}); starting from there",
                        crate::limits::PREROLL_PERIODIC_TOLERANCE
                    )
                },
            });
        }
        self.int.state.t = t0;
        Ok(notices)
    }

    fn step_with_rates(&mut self, h: f64, _inputs: &Inputs, _rates: &InputRates) -> Result<(), SimError> {
        self.check_step(h)?;
        self.advance(h)
    }

    fn time(&self) -> f64 {
        self.int.state.t
    }

    fn outputs(&self) -> Outputs {
        let (fu, eu, au) = self.bearing_out(0);
        let (fl, el, al) = self.bearing_out(1);
        let q = &self.state().q;
        Outputs {
            shaft_x: q[0],
            shaft_y: q[1],
            shaft_theta_x: q[2],
            shaft_theta_y: q[3],
            speed: self.p.speed,
            angle: self.angle(),
            bearing_fx: fu[0] + fl[0],
            bearing_fy: fu[1] + fl[1],
            bearing_upper_fx: fu[0],
            bearing_upper_fy: fu[1],
            bearing_upper_eccentricity: eu,
            bearing_upper_load_angle: au,
            bearing_lower_fx: fl[0],
            bearing_lower_fy: fl[1],
            bearing_lower_eccentricity: el,
            bearing_lower_load_angle: al,
            ..Outputs::default()
        }
    }

    fn save(&self, w: &mut Writer) {
        self.int.save(w);
    }

    fn load(&mut self, r: &mut Reader) -> Result<(), SimError> {
        let mut int = self.int.clone();
        int.load(r, NDOF, 0)?;
        self.int = int;
        self.lu = None;
        Ok(())
    }

    fn clone_box(&self) -> Box<dyn MachineSim> {
        Box::new(self.clone())
    }

    /// The bearings' pad forces at the journal displacements (no poles: the pole arrays stay
    /// empty).
    fn array_output(&self, which: super::ArrayId, out: &mut Vec<f64>) {
        out.clear();
        if let Some(i) = super::arrays::pad_bearing(which) {
            self.forces.pad_forces(i, &self.state().q, out);
        }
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

impl super::equations::Equations for RigSim {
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
        Inputs::default()
    }

    /// Rotor (x, y, θx, θy) and the housings of bearings a and b, all nonlinear on the scale
    /// of the smaller bearing clearance (rotations: over half the bearing span).
    fn unknowns(&self) -> super::equations::Unknowns {
        use super::equations::Unknown;
        let omega = self.p.speed.max(1.0);
        let cb = self
            .forces
            .bearings
            .iter()
            .map(|b| {
                let eps = b.law.evaluate([1e-9, 0.0], [0.0, 0.0], omega).eps;
                if eps.is_finite() && eps > 0.0 {
                    1e-9 / eps
                } else {
                    1e-3
                }
            })
            .fold(f64::INFINITY, f64::min);
        let arm = 0.5 * self.p.span;
        let names = [
            ("shaft.x", "m", cb),
            ("shaft.y", "m", cb),
            ("shaft.theta_x", "rad", cb / arm),
            ("shaft.theta_y", "rad", cb / arm),
            ("housing_upper.x", "m", cb),
            ("housing_upper.y", "m", cb),
            ("housing_lower.x", "m", cb),
            ("housing_lower.y", "m", cb),
        ];
        super::equations::Unknowns {
            dofs: names
                .iter()
                .map(|(n, u, s)| Unknown {
                    name: n.to_string(),
                    unit: u,
                    scale: *s,
                })
                .collect(),
            states: Vec::new(),
        }
    }

    fn layout(&self) -> super::equations::Layout<'_> {
        super::equations::Layout::Rig { p: &self.p }
    }

    fn bearing_clearances(&self) -> [f64; 2] {
        [0, 1].map(|i| super::equations::clearance_of(self.forces.bearings[i].law.as_ref(), self.p.speed))
    }

    fn speed_source(&self) -> super::equations::SpeedSource {
        super::equations::SpeedSource::Imposed
    }

    /// The drive's speed: gyroscopic matrix, unbalance and film at Ω (the bearing maps scale
    /// with it).
    fn impose_speed(&mut self, omega: f64) -> Result<(), SimError> {
        if !(omega.is_finite() && omega >= 0.0) {
            return Err(SimError::Input(format!("speed {omega} rad/s must be finite and >= 0")));
        }
        self.p.speed = omega;
        self.jp_omega = self.p.j_p * omega;
        self.forces.omega = omega;
        self.int.stepper.invalidate();
        Ok(())
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::solver::stepper::Scheme;

    #[test]
    fn the_tangent_rows_are_the_dense_products_to_the_last_bit() {
        let p = RigParams {
            mass: 12.0,
            j_d: 0.1685,
            j_p: 0.01772,
            span: 0.45,
            bracket_k: 5e8,
            housing_mass: 0.5,
            speed: 157.0,
            steps_per_rev: 480,
            unbalance_mass: 0.08,
            unbalance_radius: 0.07,
            unbalance_angle: 0.0,
        };
        let mm = p.mass_matrix();
        let m = V8::from_fn(|i, _| mm[(i, i)]);
        let c = Scheme::new(0.9).coefficients(8.3e-5);
        let b = p.journal_maps();
        let mut next = crate::solver::small_lu::test_uniform(0x2545f4914f6cdd1d);
        for case in 0..100 {
            let d: [Matrix2<f64>; 2] =
                std::array::from_fn(|_| Matrix2::from_fn(|_, _| next() * 10f64.powi((6.0 * next()) as i32)));
            let jp = p.j_p * p.speed;
            let rows = tangent_rows(&m, jp, p.bracket_k, p.journal_arms(), &c, &d);
            // the dense assembly it replaces
            let mut j = nalgebra::SMatrix::<f64, NDOF, NDOF>::from_diagonal(&(m * c.a));
            j[(2, 3)] += c.v * jp;
            j[(3, 2)] -= c.v * jp;
            for i in 4..NDOF {
                j[(i, i)] += c.q * p.bracket_k;
            }
            for (b, d) in b.iter().zip(&d) {
                j -= b.transpose() * d * b;
            }
            for r in 0..NDOF {
                for k in 0..NDOF {
                    assert_eq!(rows[r][k], j[(r, k)], "case {case}: J[{r}][{k}]");
                }
            }
        }
    }
}
