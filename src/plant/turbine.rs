//! Hydraulic turbine with penstock.
//!
//! IEEE Working Group (1992), "Hydraulic turbine and turbine control models for system
//! dynamic studies", IEEE Trans. Power Systems 7(1):167-179, nonlinear model with a single
//! penstock, per unit on the turbine's rating:
//! - turbine (ideal valve): q = g √h, i.e. h = (q/g)²  (q flow, g gate opening, h head);
//! - inelastic water column: T_w dq/dt = 1 − h − f_p q²  (static head 1, friction f_p);
//! - mechanical power P_m = A_t h (q − q_nl) − D_t g Δω, A_t = 1/(g_fl − g_nl).
//!
//! Elastic water column (optional, `turbine.elastic`): the penstock as N lumped sections,
//! each with inertance T_w/N and, at the N−1 inner junctions, compliance C/(N−1) where
//! C = T_e²/T_w (T_e = L/a wave travel time, so √(T_w C) = T_e and the surge impedance is
//! Z_p = T_w/T_e). As N grows this converges to the travelling-wave model; its first mode (pipe
//! open at the reservoir, nearly closed at the turbine) tends to the quarter-wave frequency
//! 1/(4T_e) (checked in the tests).
//!
//! Torque on the generator: T_hyd = P_m·P_rated/Ω (Ω clamped below at 10 % of rated speed, where
//! the per-unit power model is not meant to be used).

use super::{Block, BlockInfo, SignalSpec};
use crate::params::{ParamError, ParamValues};

pub mod spec {
    use crate::params::ParamSpec;
    pub const RATED_POWER: ParamSpec = ParamSpec::real(
        "turbine.rated_power",
        "W",
        1e3,
        1e10,
        100e6,
        "Rated mechanical power (per-unit base).",
    );
    pub const RATED_SPEED: ParamSpec = ParamSpec::real(
        "turbine.rated_speed",
        "rad/s",
        0.1,
        1e3,
        12.083,
        "Rated (synchronous) speed; speed deviations are relative to it.",
    );
    pub const TW: ParamSpec = ParamSpec::real(
        "turbine.T_w",
        "s",
        0.01,
        20.0,
        1.0,
        "Water starting time at rated flow.",
    );
    pub const AT: ParamSpec = ParamSpec::real(
        "turbine.A_t",
        "1",
        0.5,
        2.0,
        1.2,
        "Turbine gain A_t = 1/(g_full_load - g_no_load).",
    );
    pub const QNL: ParamSpec = ParamSpec::real("turbine.q_nl", "1", 0.0, 0.5, 0.08, "No-load flow [pu].");
    pub const DT: ParamSpec = ParamSpec::real(
        "turbine.D_t",
        "1",
        0.0,
        5.0,
        0.5,
        "Turbine damping D_t [pu power / pu speed at full gate].",
    );
    pub const FP: ParamSpec = ParamSpec::real(
        "turbine.f_p",
        "1",
        0.0,
        0.2,
        0.0,
        "Penstock head-loss coefficient f_p [pu head / pu flow^2].",
    );
    pub const ELASTIC: ParamSpec = ParamSpec::boolean(
        "turbine.elastic",
        false,
        "Elastic water column (lumped travelling-wave penstock).",
    );
    pub const TE: ParamSpec = ParamSpec::real(
        "turbine.T_e",
        "s",
        0.01,
        10.0,
        0.5,
        "Wave travel time L/a of the penstock (elastic model).",
    );
    pub const SECTIONS: ParamSpec = ParamSpec::integer(
        "turbine.sections",
        2,
        200,
        20,
        "Number of lumped penstock sections (elastic model).",
    );
    pub const ALL: &[ParamSpec] = &[RATED_POWER, RATED_SPEED, TW, AT, QNL, DT, FP, ELASTIC, TE, SECTIONS];
}

pub static INFO: BlockInfo = BlockInfo {
    model_identifier: "HydroTurbine",
    description:
        "Hydraulic turbine with penstock (IEEE 1992 nonlinear model; inelastic or lumped elastic water column).",
    inputs: &[
        SignalSpec {
            name: "gate",
            unit: "1",
            start: super::DEFAULT_GATE,
            min: 0.0,
            max: 1.2,
            description: "Gate opening [pu].",
        },
        SignalSpec {
            name: "speed",
            unit: "rad/s",
            start: 12.083,
            min: 0.0,
            max: 1e3,
            description: "Rotor speed.",
        },
    ],
    outputs: &[
        SignalSpec {
            name: "T_hyd",
            unit: "N.m",
            start: 0.0,
            min: -1e12,
            max: 1e12,
            description: "Hydraulic torque on the generator rotor.",
        },
        SignalSpec {
            name: "P_mech",
            unit: "W",
            start: 0.0,
            min: -1e12,
            max: 1e12,
            description: "Mechanical power.",
        },
        SignalSpec {
            name: "flow",
            unit: "1",
            start: 0.0,
            min: 0.0,
            max: 2.0,
            description: "Turbine flow [pu].",
        },
        SignalSpec {
            name: "head",
            unit: "1",
            start: 1.0,
            min: 0.0,
            max: 5.0,
            description: "Head at the turbine [pu].",
        },
    ],
    params: spec::ALL,
    sources: "IEEE Working Group, IEEE Trans. Power Systems 7(1):167-179, 1992 (nonlinear turbine and penstock model).",
};

#[derive(Clone, Debug, PartialEq)]
pub struct Turbine {
    pub rated_power: f64,
    pub rated_speed: f64,
    pub t_w: f64,
    pub a_t: f64,
    pub q_nl: f64,
    pub d_t: f64,
    pub f_p: f64,
    /// Number of lumped sections (1 = inelastic).
    pub sections: usize,
    pub t_e: f64,
}

/// Gate opening below which the valve is treated as closed (avoids h = (q/g)² → ∞).
const G_MIN: f64 = 1e-4;

impl Turbine {
    fn head_at_gate(q: f64, g: f64) -> f64 {
        let g = g.max(G_MIN);
        (q / g).powi(2)
    }

    /// Mechanical power [pu] at flow q, head h, gate g, speed deviation dw [pu].
    pub fn power_pu(&self, q: f64, h: f64, g: f64, dw: f64) -> f64 {
        self.a_t * h * (q - self.q_nl) - self.d_t * g * dw
    }

    /// Steady flow at gate g: 1 − (q/g)² − f_p q² = 0.
    pub fn steady_flow(&self, g: f64) -> f64 {
        let g = g.max(G_MIN);
        (1.0 / (1.0 / (g * g) + self.f_p)).sqrt()
    }

    /// Compliance of one inner junction (elastic model).
    fn junction_compliance(&self) -> f64 {
        self.t_e * self.t_e / self.t_w / (self.sections - 1) as f64
    }
}

impl Block for Turbine {
    fn info() -> &'static BlockInfo {
        &INFO
    }

    fn new(v: &ParamValues) -> Result<Self, ParamError> {
        use spec::*;
        let elastic = v.get_bool(&ELASTIC)?;
        Ok(Turbine {
            rated_power: v.get(&RATED_POWER)?,
            rated_speed: v.get(&RATED_SPEED)?,
            t_w: v.get(&TW)?,
            a_t: v.get(&AT)?,
            q_nl: v.get(&QNL)?,
            d_t: v.get(&DT)?,
            f_p: v.get(&FP)?,
            sections: if elastic { v.get_int(&SECTIONS)? as usize } else { 1 },
            t_e: v.get(&TE)?,
        })
    }

    /// States: flows of the N sections, then heads of the N − 1 inner junctions.
    fn n_states(&self) -> usize {
        2 * self.sections - 1
    }

    fn initial_state(&self, _t0: f64, u: &[f64]) -> Vec<f64> {
        let q = self.steady_flow(u[0]);
        let n = self.sections;
        let mut x = vec![q; n];
        // heads fall linearly with the friction loss along the pipe
        for k in 1..n {
            x.push(1.0 - self.f_p * q * q * k as f64 / n as f64);
        }
        x
    }

    fn derivatives(&self, _t: f64, _t_seg: f64, x: &[f64], u: &[f64], dx: &mut [f64]) {
        let n = self.sections;
        let g = u[0];
        let tw_k = self.t_w / n as f64;
        let fp_k = self.f_p / n as f64;
        let head = |j: usize| -> f64 {
            // junction j = 0 reservoir, n turbine, 1..n-1 inner
            if j == 0 {
                1.0
            } else if j == n {
                Self::head_at_gate(x[n - 1], g)
            } else {
                x[n + j - 1]
            }
        };
        for k in 0..n {
            let q = x[k];
            dx[k] = (head(k) - head(k + 1) - fp_k * q * q.abs()) / tw_k;
        }
        if n > 1 {
            let c = self.junction_compliance();
            for j in 1..n {
                dx[n + j - 1] = (x[j - 1] - x[j]) / c;
            }
        }
    }

    fn outputs(&self, _t: f64, x: &[f64], u: &[f64], y: &mut [f64]) {
        let n = self.sections;
        let (g, w) = (u[0], u[1]);
        let q = x[n - 1];
        let h = Self::head_at_gate(q, g);
        let dw = (w - self.rated_speed) / self.rated_speed;
        let p = self.power_pu(q, h, g, dw) * self.rated_power;
        y[0] = p / w.max(0.1 * self.rated_speed);
        y[1] = p;
        y[2] = q;
        y[3] = h;
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::plant::ode::{advance, BlockState};

    fn turbine(elastic: bool) -> Turbine {
        let mut v = ParamValues::defaults(spec::ALL);
        v.set("turbine.elastic", elastic as u8 as f64);
        Turbine::new(&v).unwrap()
    }

    #[test]
    fn steady_state_is_an_equilibrium() {
        for elastic in [false, true] {
            let t = turbine(elastic);
            let u = [0.7, t.rated_speed];
            let x = t.initial_state(0.0, &u);
            let mut dx = vec![0.0; x.len()];
            t.derivatives(0.0, 0.0, &x, &u, &mut dx);
            assert!(dx.iter().all(|d| d.abs() < 1e-12), "{dx:?}");
            let mut y = [0.0; 4];
            t.outputs(0.0, &x, &u, &mut y);
            assert!((y[1] / t.rated_power - t.a_t * (0.7 - t.q_nl)).abs() < 1e-12);
        }
    }

    #[test]
    fn gate_step_response_of_the_rigid_column() {
        // Linearised at g0: the classical non-minimum-phase response ΔP/Δg = A_t(1 − T s)/(1 + T s/2)
        // with T = T_w q0/h0 ... checked through its initial jump: immediately after a small gate
        // step the flow has not changed, the head jumps by −2Δg/g0 (h = (q/g)²), so the power
        // drops by A_t·(q0 − q_nl)·2Δg/g0 before rising to the steady +A_t Δg.
        let t = turbine(false);
        let (g0, dg) = (0.7, 0.01);
        let u0 = [g0, t.rated_speed];
        let x0 = t.initial_state(0.0, &u0);
        let mut y = [0.0; 4];
        let u1 = [g0 + dg, t.rated_speed];
        t.outputs(0.0, &x0, &u1, &mut y);
        let p0 = t.a_t * (g0 - t.q_nl);
        let drop = y[1] / t.rated_power - p0;
        let h_jump = (g0 / (g0 + dg)).powi(2) - 1.0;
        assert!((drop - t.a_t * h_jump * (g0 - t.q_nl)).abs() < 1e-12);
        assert!(drop < 0.0, "non-minimum phase: power first drops");
        let mut s = BlockState { t: 0.0, x: x0 };
        advance(&t, &mut s, &u1, 30.0, 1e-3);
        t.outputs(30.0, &s.x, &u1, &mut y);
        assert!((y[1] / t.rated_power - t.a_t * (g0 + dg - t.q_nl)).abs() < 1e-9);
    }

    #[test]
    fn elastic_penstock_quarter_wave_frequency() {
        // Linearised about a nearly closed gate (pipe open at the reservoir, closed at the
        // turbine), the lumped line's lowest mode tends to the quarter-wave frequency 1/(4 T_e)
        // as the number of sections grows. Jacobian by central differences, eigenvalues by Schur.
        let mut errs = Vec::new();
        for n in [10, 20, 40] {
            let mut t = turbine(true);
            t.sections = n;
            let u = [1e-3, t.rated_speed];
            let x0 = t.initial_state(0.0, &u);
            let m = x0.len();
            let mut jac = nalgebra::DMatrix::zeros(m, m);
            for j in 0..m {
                let (mut xp, mut xm) = (x0.clone(), x0.clone());
                let eps = 1e-7;
                xp[j] += eps;
                xm[j] -= eps;
                let (mut fp, mut fm) = (vec![0.0; m], vec![0.0; m]);
                t.derivatives(0.0, 0.0, &xp, &u, &mut fp);
                t.derivatives(0.0, 0.0, &xm, &u, &mut fm);
                for i in 0..m {
                    jac[(i, j)] = (fp[i] - fm[i]) / (2.0 * eps);
                }
            }
            let f = jac
                .complex_eigenvalues()
                .iter()
                .filter(|z| z.im > 1e-6)
                .map(|z| z.im / (2.0 * std::f64::consts::PI))
                .fold(f64::INFINITY, f64::min);
            let expected = 1.0 / (4.0 * t.t_e);
            errs.push((f - expected).abs() / expected);
        }
        assert!(errs[2] < 2e-3, "{errs:?}");
        assert!(
            errs[0] > errs[1] && errs[1] > errs[2],
            "must converge with sections: {errs:?}"
        );
    }
}
