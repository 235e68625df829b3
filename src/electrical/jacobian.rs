//! Exact Jacobians of the salient-pole model for a monolithic Newton iteration: ∂f/∂x, ∂f/∂δ,
//! ∂f/∂ω, ∂f/∂E_fd, ∂f/∂V_grid of the state derivative f, and the same of the torque T_e and of
//! the squared air-gap flux |ψ_ag|² (the radial pull's factor).
//!
//! Every quantity is a function of the state x, of the currents i(x, δ, V) (linear in x,
//! [`super::network`]) and of E_fd; the chain rule through i is exact. The stator speed is 1
//! (module doc of [`super::model`]), so ω enters only T_e = P_gap/ω.

use super::model::{Drive, SalientPole, State, EQ_P, N_STATES, PSI_KD, PSI_Q_PP, SPEED_FLOOR};
use super::network::Currents;

/// The partial derivatives at one (state, drive). Row k of `f_x` is ∂f_k/∂x.
#[derive(Clone, Copy, Debug, Default, PartialEq)]
pub struct Jacobian {
    pub f_x: [[f64; N_STATES]; N_STATES],
    pub f_delta: State,
    pub f_omega: State,
    pub f_efd: State,
    pub f_v: State,
    pub torque_x: State,
    pub torque_delta: f64,
    pub torque_omega: f64,
    pub torque_v: f64,
    pub flux_sq_x: State,
    pub flux_sq_delta: f64,
    pub flux_sq_v: f64,
}

/// Derivatives of (f, P_gap, |ψ_ag|²) along one direction.
struct Directional {
    f: State,
    p_gap: f64,
    flux_sq: f64,
}

impl SalientPole {
    /// Directional derivative for an explicit change `dx` of the state and `di` of the currents.
    // inline: a caller that takes one of the three derivatives (∂T_el/∂δ of a residual) leaves
    // the others uncomputed
    #[inline]
    fn directional(&self, x: &State, i: [f64; 2], dx: State, di: [f64; 2]) -> Directional {
        let p = &self.p;
        let k = p.x_d - p.x_d_p;
        let d_eq = dx[EQ_P];
        let d_xad = d_eq * (1.0 + self.sat.slope(x[EQ_P])) + k * (self.gd1 * di[0] + self.gd2 * (d_eq - dx[PSI_KD]));
        let f = [
            -d_xad / p.t_d0_p,
            (d_eq - dx[PSI_KD] - (p.x_d_p - p.x_l) * di[0]) / p.t_d0_pp,
            (-dx[PSI_Q_PP] - (p.x_q - p.x_q_pp) * di[1]) / p.t_q0_pp,
        ];
        let psi_d_pp = self.psi_d_pp(x);
        let d_psi_d_pp = self.gd1 * d_eq + (1.0 - self.gd1) * dx[PSI_KD];
        let psi_q_pp = x[PSI_Q_PP];
        let d_psi_q_pp = dx[PSI_Q_PP];
        // P_gap = ψ_d i_q − ψ_q i_d
        let (psi_d, psi_q) = (psi_d_pp - p.x_d_pp * i[0], psi_q_pp - p.x_q_pp * i[1]);
        let (d_psi_d, d_psi_q) = (d_psi_d_pp - p.x_d_pp * di[0], d_psi_q_pp - p.x_q_pp * di[1]);
        let p_gap = d_psi_d * i[1] + psi_d * di[1] - d_psi_q * i[0] - psi_q * di[0];
        let (ad, aq) = (
            psi_d_pp - (p.x_d_pp - p.x_l) * i[0],
            psi_q_pp - (p.x_q_pp - p.x_l) * i[1],
        );
        let (d_ad, d_aq) = (
            d_psi_d_pp - (p.x_d_pp - p.x_l) * di[0],
            d_psi_q_pp - (p.x_q_pp - p.x_l) * di[1],
        );
        Directional {
            f,
            p_gap,
            flux_sq: 2.0 * (ad * d_ad + aq * d_aq),
        }
    }

    /// ∂T_el/∂δ alone, computed as [`SalientPole::jacobian`] computes it (the same value to
    /// the bit): the one derivative the equations of motion of the rim take from the model.
    pub fn torque_delta(&self, x: &State, d: &Drive) -> f64 {
        self.torque_delta_with(x, d, &self.currents(x, d))
    }

    /// [`SalientPole::torque_delta`] with the currents `c` at (x, d) already known.
    pub fn torque_delta_with(&self, x: &State, d: &Drive, c: &Currents) -> f64 {
        let omega = d.omega.max(SPEED_FLOOR);
        self.directional(x, [c.i_d, c.i_q], [0.0; N_STATES], c.di_ddelta).p_gap / omega
    }

    /// All partial derivatives at (x, d).
    pub fn jacobian(&self, x: &State, d: &Drive) -> Jacobian {
        let c = self.currents(x, d);
        let i = [c.i_d, c.i_q];
        let omega = d.omega.max(SPEED_FLOOR);
        let mut j = Jacobian::default();
        for col in 0..N_STATES {
            let mut e = [0.0; N_STATES];
            e[col] = 1.0;
            let dd = self.directional(x, i, e, [c.di_dx[0][col], c.di_dx[1][col]]);
            for row in 0..N_STATES {
                j.f_x[row][col] = dd.f[row];
            }
            j.torque_x[col] = dd.p_gap / omega;
            j.flux_sq_x[col] = dd.flux_sq;
        }
        let dd = self.directional(x, i, [0.0; N_STATES], c.di_ddelta);
        j.f_delta = dd.f;
        j.torque_delta = dd.p_gap / omega;
        j.flux_sq_delta = dd.flux_sq;
        let dd = self.directional(x, i, [0.0; N_STATES], c.di_dv);
        j.f_v = dd.f;
        j.torque_v = dd.p_gap / omega;
        j.flux_sq_v = dd.flux_sq;
        j.f_efd = [1.0 / self.p.t_d0_p, 0.0, 0.0];
        if d.omega > SPEED_FLOOR {
            j.torque_omega = -self.eval(x, d).p_gap / (d.omega * d.omega);
        }
        j
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::electrical::model::Stator;
    use crate::electrical::params::SalientPoleParams;

    fn machine(x_q_pp: f64) -> SalientPole {
        SalientPole::new(SalientPoleParams {
            x_d: 1.1,
            x_q: 0.7,
            x_d_p: 0.25,
            x_d_pp: 0.2,
            x_q_pp,
            x_l: 0.15,
            t_d0_p: 5.0,
            t_d0_pp: 0.05,
            t_q0_pp: 0.1,
            r_a: 0.003,
            s_1_0: 0.1,
            s_1_2: 0.3,
            x_grid: 0.13,
        })
        .unwrap()
    }

    /// (f, T_e, |ψ_ag|²) as one vector.
    fn values(m: &SalientPole, x: &State, d: &Drive) -> [f64; 5] {
        let e = m.eval(x, d);
        [e.dx[0], e.dx[1], e.dx[2], e.torque, e.flux_sq]
    }

    fn check(analytic: f64, numeric: f64, what: &str) {
        let tol = 1e-7 * (1.0 + numeric.abs());
        assert!(
            (analytic - numeric).abs() < tol,
            "{what}: analytic {analytic} vs differences {numeric}"
        );
    }

    #[test]
    fn jacobians_match_central_differences() {
        // saturated (E'_q above A) and unsaturated, subtransient saliency on and off, stator
        // closed and open, speed above the floor
        let states = [[1.05, 0.98, -0.31], [0.6, 0.55, -0.2], [1.3, 1.2, 0.05]];
        for m in [machine(0.2), machine(0.35)] {
            for x in states {
                for stator in [Stator::Grid { v_grid: 1.02 }, Stator::Open] {
                    let d = Drive {
                        delta: 0.7,
                        omega: 1.004,
                        efd: 1.8,
                        stator,
                    };
                    let j = m.jacobian(&x, &d);
                    let h = 1e-6;
                    for col in 0..N_STATES {
                        let (mut xp, mut xm) = (x, x);
                        xp[col] += h;
                        xm[col] -= h;
                        let (fp, fm) = (values(&m, &xp, &d), values(&m, &xm, &d));
                        for row in 0..N_STATES {
                            check(
                                j.f_x[row][col],
                                (fp[row] - fm[row]) / (2.0 * h),
                                &format!("f_x[{row}][{col}]"),
                            );
                        }
                        check(
                            j.torque_x[col],
                            (fp[3] - fm[3]) / (2.0 * h),
                            &format!("torque_x[{col}]"),
                        );
                        check(j.flux_sq_x[col], (fp[4] - fm[4]) / (2.0 * h), &format!("flux_x[{col}]"));
                    }
                    let vary = |f: &dyn Fn(&mut Drive, f64)| {
                        let (mut dp, mut dm) = (d, d);
                        f(&mut dp, h);
                        f(&mut dm, -h);
                        let (a, b) = (values(&m, &x, &dp), values(&m, &x, &dm));
                        [0, 1, 2, 3, 4].map(|k| (a[k] - b[k]) / (2.0 * h))
                    };
                    let dd = vary(&|d, e| d.delta += e);
                    let dw = vary(&|d, e| d.omega += e);
                    let de = vary(&|d, e| d.efd += e);
                    let dv = vary(&|d, e| {
                        if let Stator::Grid { v_grid } = &mut d.stator {
                            *v_grid += e
                        }
                    });
                    for k in 0..N_STATES {
                        check(j.f_delta[k], dd[k], "f_delta");
                        check(j.f_omega[k], dw[k], "f_omega");
                        check(j.f_efd[k], de[k], "f_efd");
                        check(j.f_v[k], dv[k], "f_v");
                    }
                    check(j.torque_delta, dd[3], "torque_delta");
                    check(j.torque_omega, dw[3], "torque_omega");
                    check(j.torque_v, dv[3], "torque_v");
                    check(j.flux_sq_delta, dd[4], "flux_delta");
                    check(j.flux_sq_v, dv[4], "flux_v");
                }
            }
        }
    }

    #[test]
    fn currents_satisfy_machine_and_network_voltage_equations() {
        let m = machine(0.35);
        let (x, v, delta) = ([1.05, 0.98, -0.31], 1.02, 0.7);
        let d = Drive {
            delta,
            omega: 1.0,
            efd: 1.8,
            stator: Stator::Grid { v_grid: v },
        };
        let e = m.eval(&x, &d);
        // terminal voltage from the machine side (eval) and from the network side
        let xg = m.p.x_grid;
        assert!((e.v_d - (v * delta.sin() - xg * e.i_q)).abs() < 1e-14);
        assert!((e.v_q - (v * delta.cos() + xg * e.i_d)).abs() < 1e-14);
        // the air-gap power is the terminal power plus the stator loss
        let pt = e.v_d * e.i_d + e.v_q * e.i_q;
        assert!((e.p_gap - pt - m.p.r_a * (e.i_d * e.i_d + e.i_q * e.i_q)).abs() < 1e-14);
    }
}
