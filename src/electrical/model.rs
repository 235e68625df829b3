//! The two-axis salient-pole model (model 2.1 of [IEEE1110], PSS/E GENSAL): state derivative, stator
//! and network, electrical torque, air-gap flux.
//!
//! # Conventions
//! Generator convention (stator current out of the machine), per unit on the machine base
//! ([`super::Bases`]). The rotor's d-axis is the field axis, the q-axis leads it by 90° el.;
//! δ is the electrical angle of the q-axis ahead of the grid voltage phasor V_grid∠0 (so the
//! transformer reactance is inside δ). A phasor X maps to rotor components by
//! x_d + j x_q = j X e^{−jδ}.
//!
//! # Equations [Kundur, ch. 3–5], [SP98, ch. 3], [PSSE, GENSAL]
//! States x = (E'_q, ψ_kd, ψ''_q): the transient voltage behind x'_d (field flux), the d-axis
//! damper flux and the q-axis subtransient flux. With γ_d1 = (x''_d − x_l)/(x'_d − x_l) and
//! γ_d2 = (x'_d − x''_d)/(x'_d − x_l)²,
//!
//! ψ''_d = γ_d1 E'_q + (1 − γ_d1) ψ_kd,
//! X_ad I_fd = E'_q + Sat(E'_q) + (x_d − x'_d)[γ_d1 i_d + γ_d2 (E'_q − ψ_kd)],
//! T'_d0 dE'_q/dt = E_fd − X_ad I_fd,
//! T''_d0 dψ_kd/dt = E'_q − ψ_kd − (x'_d − x_l) i_d,
//! T''_q0 dψ''_q/dt = −ψ''_q − (x_q − x''_q) i_q,
//!
//! (γ_d1 i_d = [1 − γ_d2 (x'_d − x_l)] i_d, the usual form of the field-current term; Sat the
//! quadratic GENSAL increment of [`super::saturation`]). The stator flux linkages are
//! ψ_d = ψ''_d − x''_d i_d, ψ_q = ψ''_q − x''_q i_q; stator transients are neglected and the
//! speed in the stator voltages is 1 [Kundur, ch. 5] (the pair of simplifications power-system
//! tools make), so
//!
//! v_d = −ψ_q − r_a i_d,   v_q = ψ_d − r_a i_q.
//!
//! With the stator open (no current) the terminal voltage is the speed voltage ω ψ'' instead,
//! exact without current and zero at standstill.
//!
//! Network (the terminals behind x_g = `electrical.x_grid` to V_grid∠0): v = V_grid + j x_g i,
//! i.e. v_d = V sin δ − x_g i_q, v_q = V cos δ + x_g i_d. Together, a linear 2 × 2 system for
//! the currents:
//!
//! ⎡ r_a   −(x''_q + x_g) ⎤ ⎡i_d⎤   ⎡ −ψ''_q − V sin δ ⎤
//! ⎣ x''_d + x_g    r_a   ⎦ ⎣i_q⎦ = ⎣  ψ''_d − V cos δ ⎦,
//!
//! determinant r_a² + (x''_d + x_g)(x''_q + x_g) > 0. With the stator open (breaker open,
//! f_grid = 0 at standstill, or the unmagnetised machine) i = 0.
//!
//! # Torque and power
//! Air-gap power P_gap = v·i + r_a|i|² = ψ_d i_q − ψ_q i_d = ψ''_d i_q − ψ''_q i_d +
//! (x''_q − x''_d) i_d i_q. The torque on the rotor is T_e = P_gap/ω (per unit, ω the
//! per-unit rotor speed), so that the mechanical power T_e ω is exactly the air-gap power and
//! the energy balance closes: T_hyd Ω = d(½JΩ²)/dt + (P_el + r_a|i|²)·S (`docs/electrical.md`,
//! "Energy"). Below [`SPEED_FLOOR`] the divisor is held there (the breaker should not be
//! closed at such speeds; the torque then stays finite).
//!
//! # Air-gap flux
//! ψ_ad = ψ''_d − (x''_d − x_l) i_d, ψ_aq = ψ''_q − (x''_q − x_l) i_q (the flux behind the
//! leakage reactance); |ψ_ag| = 1 is the air-gap flux of 1 pu open-circuit voltage, at which
//! `magnetic.flux_density` is defined: the radial pull scales with |ψ_ag|².

use super::params::SalientPoleParams;
use super::saturation::QuadraticSaturation;
use crate::params::ParamError;

/// Index of E'_q in the state.
pub const EQ_P: usize = 0;
/// Index of ψ_kd.
pub const PSI_KD: usize = 1;
/// Index of ψ''_q.
pub const PSI_Q_PP: usize = 2;
pub const N_STATES: usize = 3;

/// The electrical state (E'_q, ψ_kd, ψ''_q) [pu].
pub type State = [f64; N_STATES];

/// Per-unit speed below which T_e = P_gap/ω uses this floor (as the turbine's torque).
pub const SPEED_FLOOR: f64 = 0.1;

/// How the stator is connected.
#[derive(Clone, Copy, Debug, PartialEq)]
pub enum Stator {
    /// No stator current: breaker open, standstill (f_grid = 0) or the unmagnetised machine.
    Open,
    /// Behind x_grid on the grid voltage V_grid [pu] (angle 0: δ is measured from it).
    Grid { v_grid: f64 },
}

/// The inputs of the electrical model besides its state.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Drive {
    /// δ [rad el.]: q-axis ahead of the grid voltage phasor.
    pub delta: f64,
    /// ω [pu]: rotor speed over the rated mechanical speed.
    pub omega: f64,
    /// E_fd [pu]: field voltage on the air-gap-line base (1 pu gives 1 pu open-circuit
    /// voltage without saturation).
    pub efd: f64,
    pub stator: Stator,
}

/// The model, with its derived constants.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct SalientPole {
    pub p: SalientPoleParams,
    pub sat: QuadraticSaturation,
    /// γ_d1 = (x''_d − x_l)/(x'_d − x_l).
    pub gd1: f64,
    /// γ_d2 = (x'_d − x''_d)/(x'_d − x_l)².
    pub gd2: f64,
    /// A⁻¹ of the stator-network system of [`SalientPole::currents`], formed once.
    pub(super) network_inv: [[f64; 2]; 2],
}

/// Everything the model computes at one (state, drive).
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Eval {
    /// dx/dt [pu/s].
    pub dx: State,
    pub i_d: f64,
    pub i_q: f64,
    pub v_d: f64,
    pub v_q: f64,
    /// ψ''_d.
    pub psi_d_pp: f64,
    /// X_ad I_fd: field current on the air-gap-line base [pu].
    pub xad_ifd: f64,
    /// P_gap [pu].
    pub p_gap: f64,
    /// T_e = P_gap/max(ω, floor) [pu], braking the rotor when positive.
    pub torque: f64,
    /// |ψ_ag|² [pu].
    pub flux_sq: f64,
}

/// A⁻¹ = [[r_a, X_q], [−X_d, r_a]]/(r_a² + X_d X_q) of the stator-network system of the
/// parameters `p` (module doc), X_d = x''_d + x_g, X_q = x''_q + x_g.
fn network_inverse(p: &SalientPoleParams) -> [[f64; 2]; 2] {
    let (xd, xq, r) = (p.x_d_pp + p.x_grid, p.x_q_pp + p.x_grid, p.r_a);
    let det = r * r + xd * xq;
    [[r / det, xq / det], [-xd / det, r / det]]
}

impl SalientPole {
    pub fn new(p: SalientPoleParams) -> Result<Self, ParamError> {
        p.check()?;
        let dl = p.x_d_p - p.x_l;
        Ok(SalientPole {
            p,
            sat: QuadraticSaturation::from_points(p.s_1_0, p.s_1_2),
            gd1: (p.x_d_pp - p.x_l) / dl,
            gd2: (p.x_d_p - p.x_d_pp) / (dl * dl),
            network_inv: network_inverse(&p),
        })
    }

    /// ψ''_d = γ_d1 E'_q + (1 − γ_d1) ψ_kd.
    pub fn psi_d_pp(&self, x: &State) -> f64 {
        self.gd1 * x[EQ_P] + (1.0 - self.gd1) * x[PSI_KD]
    }

    /// X_ad I_fd at the state and d-axis current.
    pub fn field_current(&self, x: &State, i_d: f64) -> f64 {
        let p = &self.p;
        x[EQ_P] + self.sat.increment(x[EQ_P]) + (p.x_d - p.x_d_p) * (self.gd1 * i_d + self.gd2 * (x[EQ_P] - x[PSI_KD]))
    }

    /// The state derivative, stator quantities, torque and flux.
    pub fn eval(&self, x: &State, d: &Drive) -> Eval {
        // stator and network currents (network.rs)
        self.eval_with(x, d, self.stator_currents(x, d))
    }

    /// [`SalientPole::eval`] with the currents `i` = (i_d, i_q) at (x, d) already known
    /// ([`SalientPole::stator_currents`], or those of [`SalientPole::currents`]).
    pub fn eval_with(&self, x: &State, d: &Drive, i: [f64; 2]) -> Eval {
        let p = &self.p;
        let (i_d, i_q) = (i[0], i[1]);
        let psi_d_pp = self.psi_d_pp(x);
        let psi_q_pp = x[PSI_Q_PP];
        let xad_ifd = self.field_current(x, i_d);
        let dx = [
            (d.efd - xad_ifd) / p.t_d0_p,
            (x[EQ_P] - x[PSI_KD] - (p.x_d_p - p.x_l) * i_d) / p.t_d0_pp,
            (-psi_q_pp - (p.x_q - p.x_q_pp) * i_q) / p.t_q0_pp,
        ];
        let psi_d = psi_d_pp - p.x_d_pp * i_d;
        let psi_q = psi_q_pp - p.x_q_pp * i_q;
        let p_gap = psi_d * i_q - psi_q * i_d;
        let psi_ad = psi_d_pp - (p.x_d_pp - p.x_l) * i_d;
        let psi_aq = psi_q_pp - (p.x_q_pp - p.x_l) * i_q;
        // closed: stator speed 1 (module doc); open: the speed voltage ω ψ'' (none at standstill)
        let speed = match d.stator {
            Stator::Open => d.omega.max(0.0),
            Stator::Grid { .. } => 1.0,
        };
        Eval {
            dx,
            i_d,
            i_q,
            v_d: speed * (-psi_q - p.r_a * i_d),
            v_q: speed * (psi_d - p.r_a * i_q),
            psi_d_pp,
            xad_ifd,
            p_gap,
            torque: p_gap / d.omega.max(SPEED_FLOOR),
            flux_sq: psi_ad * psi_ad + psi_aq * psi_aq,
        }
    }

    /// dx/dt only.
    pub fn derivatives(&self, x: &State, d: &Drive) -> State {
        self.eval(x, d).dx
    }
}
