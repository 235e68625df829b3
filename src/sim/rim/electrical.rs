//! The salient-pole model on the flexible rim (`electrical.model = salient_pole`): its torque
//! distributed over the poles, the pull factor on the radial law, the three electrical states
//! in the stepper's unknowns and the border blocks of the tangent (`docs/electrical.md`,
//! "Phase 2 design note", and the module doc of `sim::rim`).
//!
//! # Forces
//! The field sees the mean pole position: δ̄ = p(ψ + w̄/R_p) − φ, w̄ = (1/n)Σ w_j
//! (w_j = v_j + d_f ψ_j the face lead of pole j over the hub). With T_el = T_b T_e(x, δ̄, Ω/Ω_b)
//! and T′ = (∂T_el/∂ψ)/n at frozen electrical states, every pole carries
//!
//! F_t,j = −[T_el/n + (T′/R_p)(w_j − w̄)]/R_p,
//!
//! so R_p Σ F_t,j = −T_el exactly and a pole that leads its neighbours is pulled back by its
//! share of the field's subtransient synchronising stiffness (the local spring of `paper_b`,
//! now from the electrical model). The radial law (linear per pole, Maxwell, shapes) scales
//! with the pull factor s = |ψ_ag|²(x, δ̄) (0 unmagnetised).
//!
//! # Tangent
//! In the unknowns (a₁, ẋ₁) of the stepper, plus one auxiliary unknown d = Σ_j(a_v,j + d_f
//! a_ψ,j) (the mean face acceleration times n, carrying the rank-one dependence on w̄), the
//! effective matrix is the ring-arrow matrix of the mechanics (with the poles' local
//! stiffness T′/R_p², the slip column ∂T_el/∂Ω and the pull's slope on ψ and the change
//! (s − e²)K_m,1 of its stiffness), bordered by four columns and rows:
//!
//! - columns ẋ_k: c_y [t ∂T_el/∂x_k + g ∂s/∂x_k], t = ∂R/∂T_el (the pattern of the poles'
//!   rows, [`SpeedModel::torque_pattern`]), g = ∂R/∂s ([`SpeedModel::pull_gradient`]);
//! - column d: g ∂s/∂δ̄ p c_q/(nR_p) (the torque's dependence on w̄ cancels exactly with
//!   the local term);
//! - rows ẋ_k: −(∂f_k/∂δ̄ p c_q + ∂f_k/∂Ω c_v) in the rotor slot, c_ẏ δ_kl − c_y ∂f_k/∂x_l,
//!   −∂f_k/∂δ̄ p c_q/(nR_p) in the column d;
//! - row d: d − Σ_j (a_v,j + d_f a_ψ,j) = 0.
//!
//! [`crate::solver::augmented`] eliminates the border with four solves of the ring-arrow
//! factorisation: the cost stays linear in the number of poles.

use super::*;
use crate::electrical::{Coupling, Terminal};
use crate::mechanics::rim::speed::{PoleDrive, Pull};
use crate::solver::augmented::AugmentedLu;
use nalgebra::DMatrix;

/// The border of the electrical tangent: columns B, rows C (each of the mechanical size) and
/// the corner D of [`AugmentedLu`].
pub(super) type Border = (Vec<DVector<f64>>, Vec<DVector<f64>>, DMatrix<f64>);

/// First-order states of the salient-pole model.
pub(super) const M_EL: usize = crate::electrical::model::N_STATES;

impl RimSim {
    /// First-order states (3 with the salient-pole model).
    pub(super) fn m(&self) -> usize {
        if self.elec.is_some() {
            M_EL
        } else {
            0
        }
    }

    fn xel(y: &DVector<f64>) -> crate::electrical::State {
        [y[0], y[1], y[2]]
    }

    /// The electrical side's inputs from the mean pole face w̄, the lead ψ and the slip, with
    /// the inputs `u`: δ̄ = p(ψ + w̄/R_p) − φ.
    fn terminal(&self, w_mean: f64, psi: f64, slip: f64, u: &PathAt) -> Terminal {
        let pp = self.model.p.pole_count as f64 / 2.0;
        Terminal {
            delta: pp * (psi + w_mean / self.speed.face_radius) - u.phi,
            speed: self.model.p.speed(u.f_grid) + slip,
            excitation: u.excitation,
            v_grid: u.v_grid,
            f_grid: u.f_grid,
            breaker: u.breaker,
        }
    }

    /// The electrical side at a state at time t of the step (salient-pole model only).
    pub(super) fn coupling(&self, q: &DVector<f64>, v: &DVector<f64>, y: &DVector<f64>, t: f64) -> Option<Coupling> {
        self.coupling_with(q, v, y, &self.path.at_time(t))
    }

    /// The electrical side at a point with the inputs `u` (salient-pole model only).
    pub(super) fn coupling_with(
        &self,
        q: &DVector<f64>,
        v: &DVector<f64>,
        y: &DVector<f64>,
        u: &PathAt,
    ) -> Option<Coupling> {
        self.elec.as_ref().map(|e| {
            e.machine.couple(
                &Self::xel(y),
                &self.terminal(self.speed.mean_face(q), q[SLOT], v[SLOT], u),
            )
        })
    }

    /// [`RimSim::coupling_with`] from the mean pole face w̄, the lead ψ and the slip; with
    /// `forces` only the values of [`crate::electrical::ElectricalMachine::couple_forces`]
    /// (residuals and powers, not a tangent).
    fn coupling_from(
        &self,
        w_mean: f64,
        psi: f64,
        slip: f64,
        y: &DVector<f64>,
        u: &PathAt,
        forces: bool,
    ) -> Option<Coupling> {
        self.elec.as_ref().map(|e| {
            let (x, t) = (Self::xel(y), self.terminal(w_mean, psi, slip, u));
            if forces {
                e.machine.couple_forces(&x, &t)
            } else {
                e.machine.couple(&x, &t)
            }
        })
    }

    /// The drive of a residual or of the powers at a point with the inputs `u`: the forces of
    /// [`RimSim::drive_with`] (the same values) without the derivatives only a tangent needs.
    pub(super) fn drive_forces_with(
        &self,
        q: &DVector<f64>,
        v: &DVector<f64>,
        y: &DVector<f64>,
        u: &PathAt,
    ) -> (Drive, Option<Coupling>) {
        self.drive_from_with(self.speed.mean_face(q), q[SLOT], v[SLOT], y, u, true)
    }

    /// [`RimSim::drive_forces_with`] at a state at time t of the step.
    pub(super) fn drive_forces_at(
        &self,
        q: &DVector<f64>,
        v: &DVector<f64>,
        y: &DVector<f64>,
        t: f64,
    ) -> (Drive, Option<Coupling>) {
        self.drive_forces_with(q, v, y, &self.path.at_time(t))
    }

    /// The drive of the speed model at a state at time t of the step.
    pub(super) fn drive_at(
        &self,
        q: &DVector<f64>,
        v: &DVector<f64>,
        y: &DVector<f64>,
        t: f64,
    ) -> (Drive, Option<Coupling>) {
        self.drive_with(q, v, y, &self.path.at_time(t))
    }

    /// The drive of the speed model at a point with the inputs `u`, and with the salient-pole
    /// model its pole forces and pull factor.
    pub(super) fn drive_with(
        &self,
        q: &DVector<f64>,
        v: &DVector<f64>,
        y: &DVector<f64>,
        u: &PathAt,
    ) -> (Drive, Option<Coupling>) {
        self.drive_from(self.speed.mean_face(q), q[SLOT], v[SLOT], y, u)
    }

    /// [`RimSim::drive_with`] from the mean pole face w̄, the lead ψ and the slip (all the
    /// drive needs of the mechanical state: the reduced rim calls it without the physical
    /// coordinates).
    pub(super) fn drive_from(
        &self,
        w_mean: f64,
        psi: f64,
        slip: f64,
        y: &DVector<f64>,
        u: &PathAt,
    ) -> (Drive, Option<Coupling>) {
        self.drive_from_with(w_mean, psi, slip, y, u, false)
    }

    /// [`RimSim::drive_from`], for the forces only with `forces` ([`RimSim::coupling_from`]).
    pub(super) fn drive_from_with(
        &self,
        w_mean: f64,
        psi: f64,
        slip: f64,
        y: &DVector<f64>,
        u: &PathAt,
        forces: bool,
    ) -> (Drive, Option<Coupling>) {
        let p = &self.model.p;
        let mut d = Drive::law(p.speed(u.f_grid), u.t_hyd, u.breaker);
        let c = self.coupling_from(w_mean, psi, slip, y, u, forces);
        if let Some(c) = &c {
            let n = self.speed.pole_count() as f64;
            let pp = p.pole_count as f64 / 2.0;
            d.electrical = Some(PoleDrive {
                torque: c.torque,
                stiffness: c.torque_delta * pp / n,
                damping: c.torque_speed / n,
                w_mean,
            });
            d.pull = Some(Pull {
                s: c.pull,
                d_psi: c.pull_delta * pp,
            });
        }
        (d, c)
    }

    /// The field of the radial pull relative to `magnetic.flux_density` at a drive: √s, or the
    /// excitation of the speed model.
    pub(super) fn field_of(&self, d: &Drive) -> f64 {
        d.pull.map_or(self.speed.excitation, |p| p.s.sqrt())
    }

    /// The electrical rows of the residual: ẋ − f at the point.
    pub(super) fn electrical_rows(r: &mut DVector<f64>, n: usize, yd: &DVector<f64>, c: &Coupling) {
        for k in 0..M_EL {
            r[n + k] = yd[k] - c.eval.dx[k];
        }
    }

    /// Factorise the bordered tangent (module doc) at `at` with the mechanical part `eff`.
    pub(super) fn factorise_bordered(
        &self,
        at: &Point,
        cf: &Coefficients,
        eff: RingArrow<f64>,
        c: &Coupling,
    ) -> Result<AugmentedLu, String> {
        let (b, rows, dm) = self.border(at, cf, c);
        AugmentedLu::new(&eff, b, rows, dm).map_err(|e| format!("effective matrix: {e}"))
    }

    /// The border of the tangent at `at` (module doc): the columns B of the electrical states
    /// and the auxiliary mean face position, the rows C and the corner D.
    pub(super) fn border(&self, at: &Point, cf: &Coefficients, c: &Coupling) -> Border {
        let n = self.model.ndof();
        let p = &self.model.p;
        let pp = p.pole_count as f64 / 2.0;
        let np = self.speed.pole_count() as f64;
        let rp = self.speed.face_radius;
        let ob = self
            .elec
            .as_ref()
            .expect("coupling implies the model")
            .machine
            .bases
            .mechanical_speed();
        // the pull's slope on ψ, the slip column and (s − e²)K_m,1 are in eff (the speed
        // model's tangent at the electrical drive)
        let t = self.speed.torque_pattern();
        let g = if c.pull > 0.0 || c.pull_delta != 0.0 {
            self.speed.pull_gradient(&at.q, at.theta, true)
        } else {
            DVector::zeros(n)
        };
        let mut b = Vec::with_capacity(M_EL + 1);
        for k in 0..M_EL {
            b.push((&t * c.torque_x[k] + &g * c.pull_x[k]) * cf.y);
        }
        let kd = pp * cf.q / (np * rp);
        b.push(&g * (c.pull_delta * kd));
        let jac = &c.jacobian;
        let mut rows = Vec::with_capacity(M_EL + 1);
        for k in 0..M_EL {
            let mut row = DVector::zeros(n);
            row[SLOT] = -(jac.f_delta[k] * pp * cf.q + jac.f_omega[k] / ob * cf.v);
            rows.push(row);
        }
        rows.push(-self.speed.face_pattern());
        let mut dm = DMatrix::zeros(M_EL + 1, M_EL + 1);
        for k in 0..M_EL {
            for l in 0..M_EL {
                dm[(k, l)] = if k == l { cf.yd } else { 0.0 } - jac.f_x[k][l] * cf.y;
            }
            dm[(k, M_EL)] = -jac.f_delta[k] * kd;
        }
        dm[(M_EL, M_EL)] = 1.0;
        (b, rows, dm)
    }

    /// Solve in place with the bordered factorisation: the stepper's (n + 3) right-hand side,
    /// the auxiliary row's zero appended (in `rr`, the work vector), its unknown dropped.
    pub(super) fn solve_bordered(lu: &AugmentedLu, r: &mut DVector<f64>, rr: &mut DVector<f64>) {
        let n = r.len();
        if rr.len() != n + 1 {
            *rr = DVector::zeros(n + 1);
        }
        rr.rows_mut(0, n).copy_from(r);
        rr[n] = 0.0;
        lu.solve_in_place(rr.as_mut_slice());
        r.copy_from(&rr.rows(0, n));
    }

    /// Make the electrical rates consistent with the state and the inputs at the current time:
    /// ẋ = f(x, δ̄, E_fd, V) (explicit).
    pub(super) fn consistent_electrical_rates(&mut self) {
        let st = &self.int.state;
        let u = self.path.at_time(st.t);
        // w̄ of either coordinates (the reduced rim's from its pole rows)
        if let Some(c) = self.coupling_from(self.mean_face_now(), st.x.q[SLOT], st.x.v[SLOT], &st.y, &u, true) {
            self.int.state.yd.copy_from_slice(&c.eval.dx);
        }
    }

    /// The pull factor and the unit radial potential V₁ at a state (the field's work,
    /// [`Ledger::field`]) with its electrical side `c`; (e², 0) without the salient-pole model.
    pub(super) fn pull_state_of(&mut self, c: Option<&Coupling>, q: &DVector<f64>, theta: f64) -> (f64, f64) {
        match c {
            Some(c) => (c.pull, self.speed.pull_potential_with(q, theta, &mut self.work.speed)),
            None => (self.speed.excitation * self.speed.excitation, 0.0),
        }
    }

    /// The salient-pole start's mechanical state: the synchronous point of a linear per-pole
    /// law with the electrical model's stiffness T′ (its lead then shifted so that δ̄ = δ₀,
    /// where T_el = T_hyd), or `None` when T′ does not carry the torque on one pole pitch.
    pub(super) fn electrical_synchronous_point(
        &self,
        d: &Drive,
        delta0: f64,
        c: &Coupling,
    ) -> Result<(SpeedModel, f64), String> {
        let p = &self.model.p;
        let pp = p.pole_count as f64 / 2.0;
        let np = self.speed.pole_count() as f64;
        let k_pole = c.torque_delta * pp / np;
        let lead = d.t_hyd / (np * k_pole);
        if k_pole.partial_cmp(&0.0) != Some(std::cmp::Ordering::Greater)
            || !(pp * lead).is_finite()
            || (pp * lead).abs() > 2.5
        {
            return Err(format!(
                "the salient-pole model's synchronising torque {:.4e} N m/rad el. cannot carry T_hyd = {:.4e} N m at the start",
                c.torque_delta, d.t_hyd
            ));
        }
        let mut lin = self.speed.clone();
        lin.pole_law = crate::mechanics::electromech::SyncTorque {
            k_s: k_pole,
            damping: 0.0,
            pole_pairs: pp,
            law: crate::mechanics::electromech::TorqueLaw::Linear,
        };
        // the lead of the linear law is T_hyd/(n T′) at δ̄ = 0; δ̄ = δ₀ a shift of δ₀/p away
        Ok((lin, delta0 / pp - lead))
    }
}
