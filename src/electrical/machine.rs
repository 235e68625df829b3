//! The salient-pole model as the electrical side of a rotor: what a machine simulation
//! (`crate::sim::rigid`, `crate::sim::rim`) needs at one instant, in SI units on the rotor's
//! mechanical quantities, and the linearisation about an operating point for the analyses.
//!
//! The rotor gives the electrical angle δ [rad el.] of its q-axis ahead of the grid voltage
//! phasor and its speed Ω [rad/s]; the grid gives V_grid, f_grid, the breaker, and the field
//! input `excitation`. With the states x = (E'_q, ψ_kd, ψ''_q) ([`super::model`]):
//!
//! T_el = T_b T_e(x, δ, Ω/Ω_b) [N m] (braking the rotor when positive),
//! ẋ = f(x, δ, E_fd, V_grid), E_fd = excitation · E_fd,0 ([`super::field_voltage`]),
//! s = pull factor |ψ_ag|² (0 unmagnetised, [`super::pull_factor`]),
//!
//! and [`Coupling`] carries them with their exact partial derivatives (from
//! [`super::jacobian`]) converted to the rotor's units: ∂T_el/∂δ [N m/rad el.],
//! ∂T_el/∂Ω [N m s/rad], ∂T_el/∂x [N m/pu], the same of s and of ẋ. A machine's tangent
//! takes them with the stepper's coefficients (`docs/electrical.md`, "The electrical states
//! in the monolithic step"); `analysis` takes them as the blocks of a linearised system.

use super::jacobian::Jacobian;
use super::model::{Drive, Eval, SalientPole, State, Stator, N_STATES};
use super::outputs::ElectricalOutputs;
use super::params::Bases;
use super::steady::{OperatingPoint, StartError};

/// The salient-pole model, its bases and the start's field voltage.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct ElectricalMachine {
    pub model: SalientPole,
    pub bases: Bases,
    /// E_fd,0 [pu]: the field voltage of the start (`init.E_fd`); E_fd = excitation · E_fd,0.
    pub efd0: f64,
}

/// The instantaneous inputs of the electrical side besides its states.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Terminal {
    /// δ [rad el.]: the rotor's q-axis ahead of the grid voltage phasor.
    pub delta: f64,
    /// Rotor speed Ω [rad/s].
    pub speed: f64,
    /// Relative field input (1 = the start's field).
    pub excitation: f64,
    /// Grid voltage magnitude [pu].
    pub v_grid: f64,
    /// Grid frequency [Hz] (0: standstill, the stator open).
    pub f_grid: f64,
    pub breaker: bool,
}

/// The electrical side at one instant, with the partial derivatives a Newton tangent or a
/// linearisation needs (rotor units; per-unit states).
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Coupling {
    pub drive: Drive,
    pub eval: Eval,
    pub jacobian: Jacobian,
    /// T_el [N m].
    pub torque: f64,
    /// ∂T_el/∂δ [N m/rad el.] at frozen states (the subtransient synchronising torque).
    pub torque_delta: f64,
    /// ∂T_el/∂Ω [N m s/rad].
    pub torque_speed: f64,
    /// ∂T_el/∂x [N m/pu].
    pub torque_x: State,
    /// The radial pull's factor s and its derivatives (∂s/∂δ per rad el., ∂s/∂x per pu).
    pub pull: f64,
    pub pull_delta: f64,
    pub pull_x: State,
}

/// What a residual takes from the electrical side ([`ElectricalMachine::forces`]).
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Forces {
    /// ẋ = f(x, δ, E_fd, V_grid) [pu/s].
    pub dx: State,
    /// T_el [N m].
    pub torque: f64,
    /// The radial pull's factor s = |ψ_ag|² (0 unmagnetised).
    pub pull: f64,
}

impl ElectricalMachine {
    /// The model's drive for the terminal inputs.
    pub fn drive(&self, t: &Terminal) -> Drive {
        Drive {
            delta: t.delta,
            omega: t.speed / self.bases.mechanical_speed(),
            efd: super::field_voltage(t.excitation, self.efd0),
            stator: super::stator_for(t.breaker, t.f_grid, t.excitation, t.v_grid),
        }
    }

    /// The electrical side at state x and inputs t.
    pub fn couple(&self, x: &State, t: &Terminal) -> Coupling {
        let drive = self.drive(t);
        let eval = self.model.eval(x, &drive);
        let jacobian = self.model.jacobian(x, &drive);
        let tb = self.bases.torque();
        let magnetised = t.excitation != 0.0;
        let pull = super::pull_factor(t.excitation, eval.flux_sq);
        let on = |v: f64| if magnetised { v } else { 0.0 };
        Coupling {
            drive,
            eval,
            torque: tb * eval.torque,
            torque_delta: tb * jacobian.torque_delta,
            torque_speed: tb * jacobian.torque_omega / self.bases.mechanical_speed(),
            torque_x: jacobian.torque_x.map(|d| tb * d),
            pull,
            pull_delta: on(jacobian.flux_sq_delta),
            pull_x: jacobian.flux_sq_x.map(on),
            jacobian,
        }
    }

    /// The electrical side at state x and inputs t for the forces only: [`ElectricalMachine::
    /// couple`]'s values (T_el, ∂T_el/∂δ, the pull factor s, the model's evaluation) with every
    /// other derivative zero (the Jacobian is not formed) — for residuals and powers, never for
    /// a tangent.
    pub fn couple_forces(&self, x: &State, t: &Terminal) -> Coupling {
        let drive = self.drive(t);
        // the currents once, for the evaluation and ∂T_el/∂δ
        let currents = self.model.currents(x, &drive);
        let eval = self.model.eval_with(x, &drive, [currents.i_d, currents.i_q]);
        let tb = self.bases.torque();
        Coupling {
            drive,
            eval,
            torque: tb * eval.torque,
            torque_delta: tb * self.model.torque_delta_with(x, &drive, &currents),
            torque_speed: 0.0,
            torque_x: [0.0; 3],
            pull: super::pull_factor(t.excitation, eval.flux_sq),
            pull_delta: 0.0,
            pull_x: [0.0; 3],
            jacobian: Default::default(),
        }
    }

    /// The residual's values alone at state x and inputs t: the state derivative, T_el and
    /// the pull factor s of [`ElectricalMachine::couple`] (the same bits), no derivative — one
    /// sine and cosine of δ and one solution of the stator network.
    pub fn forces(&self, x: &State, t: &Terminal) -> Forces {
        let drive = self.drive(t);
        let eval = self.model.eval(x, &drive);
        Forces {
            dx: eval.dx,
            torque: self.bases.torque() * eval.torque,
            pull: super::pull_factor(t.excitation, eval.flux_sq),
        }
    }

    /// ∂ẋ/∂Ω [pu/s per rad/s] (zero in this model: the stator speed is 1 pu; kept for the
    /// tangent's completeness).
    pub fn rates_speed(c: &Coupling, bases: &Bases) -> State {
        c.jacobian.f_omega.map(|d| d / bases.mechanical_speed())
    }

    /// Outputs at (x, t) in SI and per unit.
    pub fn outputs(&self, x: &State, c: &Coupling) -> ElectricalOutputs {
        let mut o = self.model.outputs(&c.eval, x, &c.drive, &self.bases);
        o.load_angle = wrap_angle(o.load_angle);
        o
    }

    /// The steady synchronous start at turbine torque `t_hyd` [N m], grid frequency `f_grid`
    /// [Hz], terminal voltage `v_t` and grid voltage `v_grid` [pu]: states, δ and E_fd,0
    /// ([`SalientPole::synchronous_start`] with P_gap = T_hyd/T_b · f_grid/f_rated).
    pub fn synchronous_start(
        model: &SalientPole,
        bases: &Bases,
        t_hyd: f64,
        f_grid: f64,
        v_t: f64,
        v_grid: f64,
    ) -> Result<OperatingPoint, StartError> {
        let omega_s = f_grid / bases.frequency;
        model.synchronous_start(bases.air_gap_power(t_hyd, omega_s), v_t, v_grid)
    }

    /// The open-circuit start: the field E_fd,0 that gives the terminal voltage `v_t` at rated
    /// speed, and the states of the open-circuit equilibrium at `excitation` · E_fd,0.
    pub fn open_circuit_start(model: &SalientPole, v_t: f64, excitation: f64) -> (State, f64) {
        let efd0 = model.open_circuit_field(v_t);
        (model.open_circuit_state(super::field_voltage(excitation, efd0)), efd0)
    }

    /// Whether the stator carries current for these inputs.
    pub fn connected(t: &Terminal) -> bool {
        matches!(
            super::stator_for(t.breaker, t.f_grid, t.excitation, t.v_grid),
            Stator::Grid { .. }
        )
    }
}

/// An electrical angle reduced to (−π, π].
pub fn wrap_angle(a: f64) -> f64 {
    let two_pi = 2.0 * std::f64::consts::PI;
    let r = a - two_pi * (a / two_pi).round();
    if r <= -std::f64::consts::PI {
        r + two_pi
    } else {
        r
    }
}

/// The linearised electrical side about one point, for small-signal analyses: with the
/// deviations Δx (pu), Δδ (rad el.), ΔΩ (rad/s), ΔE_fd (pu), ΔV (pu),
///
/// dΔx/dt = A Δx + b_δ Δδ + b_Ω ΔΩ + b_E ΔE_fd + b_V ΔV,
/// ΔT_el = c_x·Δx + d_δ Δδ + d_Ω ΔΩ + d_V ΔV  [N m],
/// Δs = s_x·Δx + s_δ Δδ + s_V ΔV.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Linearisation {
    pub a: [[f64; N_STATES]; N_STATES],
    pub b_delta: State,
    pub b_speed: State,
    pub b_efd: State,
    pub b_v: State,
    pub c_x: State,
    pub d_delta: f64,
    pub d_speed: f64,
    pub d_v: f64,
    pub s_x: State,
    pub s_delta: f64,
    pub s_v: f64,
}

impl ElectricalMachine {
    /// The linearisation at (x, t) ([`Linearisation`]).
    pub fn linearise(&self, x: &State, t: &Terminal) -> Linearisation {
        let c = self.couple(x, t);
        let j = &c.jacobian;
        let tb = self.bases.torque();
        let on = if t.excitation != 0.0 { 1.0 } else { 0.0 };
        Linearisation {
            a: j.f_x,
            b_delta: j.f_delta,
            b_speed: Self::rates_speed(&c, &self.bases),
            b_efd: j.f_efd,
            b_v: j.f_v,
            c_x: c.torque_x,
            d_delta: c.torque_delta,
            d_speed: c.torque_speed,
            d_v: tb * j.torque_v,
            s_x: c.pull_x,
            s_delta: c.pull_delta,
            s_v: on * j.flux_sq_v,
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::electrical::params::SalientPoleParams;

    fn machine() -> ElectricalMachine {
        let model = SalientPole::new(SalientPoleParams {
            x_d: 1.1,
            x_q: 0.7,
            x_d_p: 0.25,
            x_d_pp: 0.2,
            x_q_pp: 0.2,
            x_l: 0.15,
            t_d0_p: 5.0,
            t_d0_pp: 0.05,
            t_q0_pp: 0.1,
            r_a: 0.002,
            s_1_0: 0.1,
            s_1_2: 0.3,
            x_grid: 0.15,
        })
        .unwrap();
        let bases = Bases {
            power: 111.1e6,
            power_factor: 0.9,
            voltage: 13.8e3,
            frequency: 50.0,
            pole_pairs: 26.0,
        };
        ElectricalMachine {
            model,
            bases,
            efd0: 1.5,
        }
    }

    #[test]
    fn si_derivatives_match_differences() {
        let m = machine();
        let x = [1.05, 0.98, -0.31];
        let t = Terminal {
            delta: 0.6,
            speed: 12.09,
            excitation: 1.02,
            v_grid: 1.01,
            f_grid: 50.0,
            breaker: true,
        };
        let c = m.couple(&x, &t);
        let h = 1e-6;
        // central differences of (T_el, s) along a perturbation of (t, x) scaled by ±h
        let at = |f: &dyn Fn(&mut Terminal, &mut State, f64)| {
            let (mut tp, mut xp, mut tm, mut xm) = (t, x, t, x);
            f(&mut tp, &mut xp, h);
            f(&mut tm, &mut xm, -h);
            let (cp, cm) = (m.couple(&xp, &tp), m.couple(&xm, &tm));
            ((cp.torque - cm.torque) / (2.0 * h), (cp.pull - cm.pull) / (2.0 * h))
        };
        let (dt, ds) = at(&|t, _, e| t.delta += e);
        assert!(
            (dt - c.torque_delta).abs() < 1e-6 * c.torque_delta.abs(),
            "{dt} {}",
            c.torque_delta
        );
        assert!((ds - c.pull_delta).abs() < 1e-6);
        let (dt, _) = at(&|t, _, e| t.speed += e);
        assert!((dt - c.torque_speed).abs() < 1e-5 * c.torque_speed.abs() + 1e-3);
        for k in 0..3 {
            let (dt, ds) = at(&|_, x, e| x[k] += e);
            assert!((dt - c.torque_x[k]).abs() < 1e-6 * c.torque_x[k].abs() + 1.0, "{k}");
            assert!((ds - c.pull_x[k]).abs() < 1e-6, "{k}");
        }
    }

    #[test]
    fn unmagnetised_machine_has_no_torque_and_no_pull() {
        let m = machine();
        let t = Terminal {
            delta: 0.6,
            speed: 12.09,
            excitation: 0.0,
            v_grid: 1.0,
            f_grid: 50.0,
            breaker: true,
        };
        let c = m.couple(&[1.0, 1.0, 0.0], &t);
        assert_eq!((c.torque, c.pull, c.pull_delta), (0.0, 0.0, 0.0));
        assert_eq!(c.pull_x, [0.0; 3]);
    }

    #[test]
    fn wrap_angle_range() {
        let pi = std::f64::consts::PI;
        for a in [-7.0, -pi, -1.0, 0.0, 1.0, pi, 3.5 * pi] {
            let w = wrap_angle(a);
            assert!(w > -pi && w <= pi, "{a} -> {w}");
            assert!(((a - w) / (2.0 * pi)).fract().abs() < 1e-12 || ((a - w) / (2.0 * pi)).fract().abs() > 1.0 - 1e-12);
        }
    }
}
