//! Aggregated power grid: one inertia, frequency-dependent load, load steps.
//!
//! Swing equation of the aggregated system on base S (Kundur, "Power System Stability and
//! Control", §11.1.3, eq. 11.11-11.13):
//! 2H d(Δf/f₀)/dt = (P_gen + P_other − P_load(t))/S − D Δf/f₀,
//! with H the inertia constant of the rest of the system, D the load damping (pu power per pu
//! frequency) and P_load(t) = P_load,0 + ΔP for t ≥ t_step. With one regulating unit of droop
//! R (pu, on S) the steady deviation is Δf/f₀ = −(ΔP/S)/(1/R + D).
//!
//! The grid voltage's angle in the frame turning at f₀ (the convention of RMS simulation
//! tools), θ = ∫2π(f − f₀) dt [rad el.], is a second state and the output `angle`: a
//! generator that takes it (HydroGenerator's `grid.angle` with `grid.use_angle`, its
//! `electrical.rated_frequency` = f₀) follows the grid's angle without integrating a sampled
//! frequency.

use super::{Block, BlockInfo, SignalSpec};
use crate::params::{ParamError, ParamValues};

pub mod spec {
    use crate::params::ParamSpec;
    pub const F0: ParamSpec = ParamSpec::real("grid.f_nominal", "Hz", 1.0, 1000.0, 50.0, "Nominal frequency f0.");
    pub const BASE: ParamSpec = ParamSpec::real("grid.base_power", "W", 1e3, 1e12, 100e6, "Power base S of H and D.");
    pub const H: ParamSpec = ParamSpec::real(
        "grid.H",
        "s",
        0.0,
        100.0,
        4.0,
        "Inertia constant of the aggregated rest of the system on base S.",
    );
    pub const D: ParamSpec = ParamSpec::real(
        "grid.D",
        "1",
        0.0,
        10.0,
        1.0,
        "Load damping D [pu power / pu frequency].",
    );
    pub const LOAD: ParamSpec = ParamSpec::real("grid.load", "W", 0.0, 1e12, 70e6, "Initial load P_load,0.");
    pub const OTHER: ParamSpec = ParamSpec::real(
        "grid.other_generation",
        "W",
        -1e12,
        1e12,
        0.0,
        "Constant generation of non-regulating units.",
    );
    pub const STEP_TIME: ParamSpec = ParamSpec::real("grid.step_time", "s", 0.0, 1e6, 10.0, "Time of the load step.");
    pub const STEP_SIZE: ParamSpec = ParamSpec::real(
        "grid.step_size",
        "W",
        -1e12,
        1e12,
        0.0,
        "Load step ΔP (positive: more load).",
    );
    pub const ALL: &[ParamSpec] = &[F0, BASE, H, D, LOAD, OTHER, STEP_TIME, STEP_SIZE];
}

pub static INFO: BlockInfo = BlockInfo {
    model_identifier: "PowerGrid",
    description: "Aggregated grid: one inertia, load damping, load steps; outputs the grid frequency.",
    inputs: &[SignalSpec {
        name: "P_gen",
        unit: "W",
        start: 70e6,
        min: -1e12,
        max: 1e12,
        description: "Electrical power delivered by the generator.",
    }],
    outputs: &[
        SignalSpec {
            name: "f",
            unit: "Hz",
            start: 50.0,
            min: 0.0,
            max: 1000.0,
            description: "Grid frequency.",
        },
        SignalSpec {
            name: "P_load",
            unit: "W",
            start: 70e6,
            min: -1e12,
            max: 1e12,
            description: "Load (before frequency dependence).",
        },
        SignalSpec {
            name: "angle",
            unit: "rad",
            start: 0.0,
            min: -1e12,
            max: 1e12,
            description: "Grid voltage angle [rad, electrical] in the frame turning at grid.f_nominal: the integral of 2*pi*(f - f_nominal), 0 at the start.",
        },
    ],
    params: spec::ALL,
    sources: "Kundur, Power System Stability and Control (1994), section 11.1.3.",
};

#[derive(Clone, Debug, PartialEq)]
pub struct Grid {
    pub f0: f64,
    pub base: f64,
    pub h: f64,
    pub d: f64,
    pub load: f64,
    pub other: f64,
    pub step_time: f64,
    pub step_size: f64,
}

impl Grid {
    pub fn load_at(&self, t: f64) -> f64 {
        self.load + if t >= self.step_time { self.step_size } else { 0.0 }
    }
}

impl Block for Grid {
    fn info() -> &'static BlockInfo {
        &INFO
    }

    fn new(v: &ParamValues) -> Result<Self, ParamError> {
        use spec::*;
        let g = Grid {
            f0: v.get(&F0)?,
            base: v.get(&BASE)?,
            h: v.get(&H)?,
            d: v.get(&D)?,
            load: v.get(&LOAD)?,
            other: v.get(&OTHER)?,
            step_time: v.get(&STEP_TIME)?,
            step_size: v.get(&STEP_SIZE)?,
        };
        if g.h == 0.0 && g.d == 0.0 {
            return Err(ParamError::Inconsistent("grid.H and grid.D cannot both be zero".into()));
        }
        if g.h == 0.0 {
            return Err(ParamError::Inconsistent(
                "grid.H must be positive (the frequency is a state)".into(),
            ));
        }
        Ok(g)
    }

    /// States: Δf/f₀ and the angle θ.
    fn n_states(&self) -> usize {
        2
    }

    fn initial_state(&self, _t0: f64, _u: &[f64]) -> Vec<f64> {
        vec![0.0, 0.0]
    }

    fn derivatives(&self, _t: f64, t_seg: f64, x: &[f64], u: &[f64], dx: &mut [f64]) {
        let imbalance = (u[0] + self.other - self.load_at(t_seg)) / self.base;
        dx[0] = (imbalance - self.d * x[0]) / (2.0 * self.h);
        dx[1] = 2.0 * std::f64::consts::PI * self.f0 * x[0];
    }

    fn outputs(&self, t: f64, x: &[f64], _u: &[f64], y: &mut [f64]) {
        y[0] = self.f0 * (1.0 + x[0]);
        y[1] = self.load_at(t);
        y[2] = x[1];
    }

    fn breakpoints(&self) -> Vec<f64> {
        vec![self.step_time]
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::plant::ode::{advance, BlockState};

    #[test]
    fn load_step_without_regulation_is_a_first_order_lag() {
        // Constant generation, load step ΔP: Δf/f0 = −(ΔP/S)/D (1 − e^{−D t/2H}).
        let mut v = ParamValues::defaults(spec::ALL);
        v.set("grid.step_time", 1.0);
        v.set("grid.step_size", 7e6);
        let g = Grid::new(&v).unwrap();
        let u = [g.load];
        let mut s = BlockState {
            t: 0.0,
            x: g.initial_state(0.0, &u),
        };
        advance(&g, &mut s, &u, 1.0, 1e-2);
        assert_eq!(s.x[0], 0.0, "balanced before the step");
        advance(&g, &mut s, &u, 3.0, 1e-2);
        let want = -(7e6 / g.base) / g.d * (1.0 - (-g.d * 3.0 / (2.0 * g.h)).exp());
        assert!((s.x[0] - want).abs() < 1e-9 * want.abs(), "{} vs {want}", s.x[0]);
    }
}
