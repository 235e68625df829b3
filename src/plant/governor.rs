//! Speed governor: PID with permanent droop on the gate position, gate servo with rate and
//! position limits (HYGOV-like structure and defaults).
//!
//! Per unit, speed deviation Δω = (ω − ω_ref)/ω_ref filtered by 1/(1 + T_f s):
//! - error e = −Δω_f − R (g − g_ref), R the permanent droop, g the gate position,
//!   g_ref the gate at the set-point (so that Δω = −R (g − g_ref) in steady state);
//! - command c = g_ref + K_p e + ∫K_i e dt − K_d dΔω_f/dt (derivative on the filtered speed);
//! - servo ġ = clamp((c − g)/T_g, ±VELM), g ∈ [G_min, G_max]; the integral is frozen while the
//!   gate sits on a limit and the error pushes it further (anti-windup).
//!
//! HYGOV's transient-droop compensation (1 + T_r s)/(r T_r s) is the PI part with
//! K_p = 1/r, K_i = 1/(r T_r); the defaults r = 0.3, T_r = 5 s, R = 0.05, T_f = 0.05 s,
//! T_g = 0.5 s, VELM = 0.2 /s follow the PSS/E HYGOV model documentation.

use super::{Block, BlockInfo, SignalSpec};
use crate::params::{ParamError, ParamValues};

pub mod spec {
    use crate::params::ParamSpec;
    pub const RATED_SPEED: ParamSpec = ParamSpec::real(
        "governor.rated_speed",
        "rad/s",
        0.1,
        1e3,
        12.083,
        "Reference (synchronous) speed.",
    );
    pub const R: ParamSpec = ParamSpec::real(
        "governor.R",
        "1",
        0.0,
        1.0,
        0.05,
        "Permanent droop on gate position [pu speed / pu gate].",
    );
    pub const KP: ParamSpec = ParamSpec::real(
        "governor.K_p",
        "1",
        0.0,
        100.0,
        1.0 / 0.3,
        "Proportional gain (HYGOV 1/r).",
    );
    pub const KI: ParamSpec = ParamSpec::real(
        "governor.K_i",
        "1/s",
        0.0,
        100.0,
        1.0 / (0.3 * 5.0),
        "Integral gain (HYGOV 1/(r T_r)).",
    );
    pub const KD: ParamSpec = ParamSpec::real(
        "governor.K_d",
        "s",
        0.0,
        100.0,
        0.0,
        "Derivative gain on the filtered speed.",
    );
    pub const TF: ParamSpec = ParamSpec::real("governor.T_f", "s", 1e-3, 10.0, 0.05, "Speed filter time constant.");
    pub const TG: ParamSpec = ParamSpec::real("governor.T_g", "s", 1e-3, 10.0, 0.5, "Gate servo time constant.");
    pub const VELM: ParamSpec = ParamSpec::real("governor.VELM", "1/s", 1e-3, 10.0, 0.2, "Gate velocity limit [pu/s].");
    pub const GMAX: ParamSpec = ParamSpec::real("governor.G_max", "1", 0.0, 1.5, 1.0, "Largest gate opening [pu].");
    pub const GMIN: ParamSpec = ParamSpec::real("governor.G_min", "1", 0.0, 1.5, 0.0, "Smallest gate opening [pu].");
    pub const ALL: &[ParamSpec] = &[RATED_SPEED, R, KP, KI, KD, TF, TG, VELM, GMAX, GMIN];
}

pub static INFO: BlockInfo = BlockInfo {
    model_identifier: "HydroGovernor",
    description: "Hydro speed governor: PID with permanent droop on gate position, gate servo with rate and position limits (HYGOV-like).",
    inputs: &[
        SignalSpec { name: "speed", unit: "rad/s", start: 12.083, min: 0.0, max: 1e3, description: "Measured rotor speed." },
        SignalSpec { name: "gate_ref", unit: "1", start: super::DEFAULT_GATE, min: 0.0, max: 1.5, description: "Gate set-point g_ref (load reference) [pu]." },
    ],
    outputs: &[SignalSpec { name: "gate", unit: "1", start: super::DEFAULT_GATE, min: 0.0, max: 1.5, description: "Gate position [pu]." }],
    params: spec::ALL,
    sources: "PSS/E HYGOV model (hydro turbine-governor); IEEE Working Group 1992 for the PID/droop structure.",
};

#[derive(Clone, Debug, PartialEq)]
pub struct Governor {
    pub rated_speed: f64,
    pub r: f64,
    pub kp: f64,
    pub ki: f64,
    pub kd: f64,
    pub tf: f64,
    pub tg: f64,
    pub velm: f64,
    pub gmax: f64,
    pub gmin: f64,
}

impl Governor {
    /// Error and command for states x = (Δω_f, ∫K_i e, g).
    fn command(&self, x: &[f64], u: &[f64]) -> (f64, f64, f64) {
        let (dwf, integ, g) = (x[0], x[1], x[2]);
        let dw = (u[0] - self.rated_speed) / self.rated_speed;
        let g_ref = u[1];
        let e = -dwf - self.r * (g - g_ref);
        let dwf_dot = (dw - dwf) / self.tf;
        let c = g_ref + self.kp * e + integ - self.kd * dwf_dot;
        (e, c, dwf_dot)
    }
}

impl Block for Governor {
    fn info() -> &'static BlockInfo {
        &INFO
    }

    fn new(v: &ParamValues) -> Result<Self, ParamError> {
        use spec::*;
        let gov = Governor {
            rated_speed: v.get(&RATED_SPEED)?,
            r: v.get(&R)?,
            kp: v.get(&KP)?,
            ki: v.get(&KI)?,
            kd: v.get(&KD)?,
            tf: v.get(&TF)?,
            tg: v.get(&TG)?,
            velm: v.get(&VELM)?,
            gmax: v.get(&GMAX)?,
            gmin: v.get(&GMIN)?,
        };
        if gov.gmin >= gov.gmax {
            return Err(ParamError::Inconsistent(
                "governor.G_min must be below governor.G_max".into(),
            ));
        }
        Ok(gov)
    }

    fn n_states(&self) -> usize {
        3
    }

    /// Equilibrium at speed u[0]: the gate that the droop gives, g = g_ref − Δω/R.
    fn initial_state(&self, _t0: f64, u: &[f64]) -> Vec<f64> {
        let dw = (u[0] - self.rated_speed) / self.rated_speed;
        let g = if self.r > 0.0 { u[1] - dw / self.r } else { u[1] };
        let g = g.clamp(self.gmin, self.gmax);
        // integral so that c = g with e = −dw − R(g − g_ref)
        let e = -dw - self.r * (g - u[1]);
        vec![dw, g - u[1] - self.kp * e, g]
    }

    fn derivatives(&self, _t: f64, _t_seg: f64, x: &[f64], u: &[f64], dx: &mut [f64]) {
        let (e, c, dwf_dot) = self.command(x, u);
        let g = x[2];
        let rate = ((c - g) / self.tg).clamp(-self.velm, self.velm);
        let at_max = g >= self.gmax && rate > 0.0;
        let at_min = g <= self.gmin && rate < 0.0;
        dx[0] = dwf_dot;
        dx[1] = if (at_max && e > 0.0) || (at_min && e < 0.0) {
            0.0
        } else {
            self.ki * e
        };
        dx[2] = if at_max || at_min { 0.0 } else { rate };
    }

    fn outputs(&self, _t: f64, x: &[f64], _u: &[f64], y: &mut [f64]) {
        y[0] = x[2];
    }

    fn project(&self, x: &mut [f64]) {
        x[2] = x[2].clamp(self.gmin, self.gmax);
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::plant::ode::{advance, BlockState};

    fn gov() -> Governor {
        Governor::new(&ParamValues::defaults(spec::ALL)).unwrap()
    }

    #[test]
    fn droop_in_steady_state() {
        // Speed held 1 % low: the gate settles at g_ref + 0.01/R.
        let g = gov();
        let u0 = [g.rated_speed, 0.6];
        let mut s = BlockState {
            t: 0.0,
            x: g.initial_state(0.0, &u0),
        };
        let u = [g.rated_speed * 0.99, 0.6];
        advance(&g, &mut s, &u, 1000.0, 1e-3);
        // the droop loop settles with time constant (1 + K_p R)/(K_i R) = 35 s
        assert!((s.x[2] - (0.6 + 0.01 / g.r)).abs() < 1e-6, "{}", s.x[2]);
    }

    #[test]
    fn rate_and_position_limits() {
        let g = gov();
        let u0 = [g.rated_speed, 0.5];
        let mut s = BlockState {
            t: 0.0,
            x: g.initial_state(0.0, &u0),
        };
        // a large speed drop demands full gate: it opens at VELM and stops at G_max
        let u = [g.rated_speed * 0.9, 0.5];
        advance(&g, &mut s, &u, 1.0, 1e-3);
        let opened = s.x[2] - 0.5;
        assert!((opened - g.velm * 1.0).abs() < 0.02, "opened {opened}");
        advance(&g, &mut s, &u, 60.0, 1e-3);
        assert!((s.x[2] - g.gmax).abs() < 1e-12);
        // anti-windup: the integral did not grow while the gate sat on G_max, so once the speed
        // is back the gate leaves the limit at once (a wound-up integral would hold it there for
        // tens of seconds) and settles back to g_ref with the droop loop's 35 s time constant
        let u1 = [g.rated_speed, 0.5];
        advance(&g, &mut s, &u1, 2.0, 1e-3);
        assert!(s.x[2] < g.gmax - 0.2, "still at the limit: {}", s.x[2]);
        advance(&g, &mut s, &u1, 400.0, 1e-3);
        assert!((s.x[2] - 0.5).abs() < 1e-4, "{}", s.x[2]);
    }

    #[test]
    fn starts_in_equilibrium() {
        let g = gov();
        let u = [g.rated_speed * 1.002, 0.7];
        let x = g.initial_state(0.0, &u);
        let mut dx = [0.0; 3];
        g.derivatives(0.0, 0.0, &x, &u, &mut dx);
        assert!(dx.iter().all(|d| d.abs() < 1e-12), "{dx:?}");
    }
}
