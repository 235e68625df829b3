//! Frequency-regulation plant in one Rust simulation: generator, turbine, governor and grid.
//!
//! Two ways of stepping the same four models:
//! - [`Plant::step_coupled`] — the **monolithic reference**: within each step the exchanged
//!   signals are the trapezoidal averages of their values at the start and the end of the step,
//!   iterated (Gauss–Seidel on the step's end values, all models rolled back each time) until
//!   they stop changing. No model ever uses a value from a previous step, so there is no
//!   communication delay; the coupling is second-order accurate in the step.
//! - [`Plant::step_jacobi`] — what a fixed-step FMI master does (fmpy's SSP loop, libcosim's
//!   fixed-step algorithm): every model steps with the other models' outputs from the start of
//!   the step, held constant (zero-order hold, one step of delay).
//!
//! Signals (SI, as the FMU connections): grid f → generator f_grid; generator P_el → grid
//! P_gen; generator speed → governor speed, turbine speed; governor gate → turbine gate;
//! turbine T_hyd → generator T_hyd.

use crate::machine::Machine;
use crate::params::{ParamError, ParamValues};
use crate::plant::governor::Governor;
use crate::plant::grid::Grid;
use crate::plant::ode::{advance, BlockState};
use crate::plant::turbine::Turbine;
use crate::plant::{resolve_params, Block};
use crate::sim::{self, Inputs, MachineSim, Outputs, SimError};

/// Exchanged signals at one instant.
#[derive(Clone, Copy, Debug, Default, PartialEq)]
pub struct Signals {
    /// Grid frequency [Hz].
    pub f: f64,
    /// Generator electrical power [W].
    pub p_el: f64,
    /// Generator speed [rad/s].
    pub speed: f64,
    /// Gate opening [1].
    pub gate: f64,
    /// Hydraulic torque [N m].
    pub t_hyd: f64,
}

impl Signals {
    fn lerp(a: &Signals, b: &Signals, w: f64) -> Signals {
        let m = |x: f64, y: f64| (1.0 - w) * x + w * y;
        Signals {
            f: m(a.f, b.f),
            p_el: m(a.p_el, b.p_el),
            speed: m(a.speed, b.speed),
            gate: m(a.gate, b.gate),
            t_hyd: m(a.t_hyd, b.t_hyd),
        }
    }

    fn distance(&self, o: &Signals, scale: &Signals) -> f64 {
        [
            (self.f - o.f) / scale.f,
            (self.p_el - o.p_el) / scale.p_el,
            (self.speed - o.speed) / scale.speed,
            (self.gate - o.gate) / scale.gate.max(1e-3),
            (self.t_hyd - o.t_hyd) / scale.t_hyd,
        ]
        .iter()
        .fold(0.0, |a: f64, x| a.max(x.abs()))
    }
}

/// The study's data: machine and partner parameters, and the initial operating point.
#[derive(Clone, Debug)]
pub struct Config {
    pub machine: Machine,
    /// Machine parameters (machine values overridden).
    pub machine_values: ParamValues,
    pub turbine: ParamValues,
    pub governor: ParamValues,
    pub grid: ParamValues,
    /// Initial electrical power [W] (equals the initial load: the plant starts balanced).
    pub p0: f64,
}

#[derive(Clone)]
struct Partners {
    turbine: Turbine,
    governor: Governor,
    grid: Grid,
}

/// State of all four models.
pub struct Plant {
    gen: Box<dyn MachineSim>,
    gen_inputs: Inputs,
    turbine: BlockState,
    governor: BlockState,
    grid: BlockState,
    partners: Partners,
    gate_ref: f64,
    max_step: f64,
    /// Inputs every model held during the last step (what a master has set).
    held: Signals,
    /// Largest number of iterations a coupled step needed.
    pub max_iterations: usize,
}

#[derive(Debug, thiserror::Error)]
pub enum StudyError {
    #[error(transparent)]
    Param(#[from] ParamError),
    #[error(transparent)]
    Sim(#[from] SimError),
    #[error("coupled step at t = {0} s did not converge")]
    NotConverged(f64),
}

fn block_output<B: Block>(b: &B, s: &BlockState, u: &[f64], k: usize) -> f64 {
    let mut y = vec![0.0; B::info().outputs.len()];
    b.outputs(s.t, &s.x, u, &mut y);
    y[k]
}

impl Plant {
    /// Build the plant in equilibrium at the operating point: generator at synchronous speed
    /// delivering `p0`, gate and flow of the turbine for `p0`, governor reference at that gate.
    pub fn new(cfg: &Config) -> Result<Plant, StudyError> {
        let turbine = Turbine::new(&resolve_params(Turbine::info(), &cfg.turbine)?)?;
        let governor = Governor::new(&resolve_params(Governor::info(), &cfg.governor)?)?;
        let grid = Grid::new(&resolve_params(Grid::info(), &cfg.grid)?)?;
        let w0 = turbine.rated_speed;
        // the turbine supplies the air-gap power T_el Ω = P_el + stator loss: the torque for
        // P_el = p0 by fixed-point iteration on the loss (it changes by parts per million of
        // p0 per pass; the bound is STUDY_START_ITERATIONS)
        let mut gen = sim::build(&cfg.machine, &cfg.machine_values)?;
        let mut gen_inputs = Inputs {
            f_grid: grid.f0,
            t_hyd: cfg.p0 / w0,
            ..Default::default()
        };
        gen.initialize(0.0, &gen_inputs)?;
        for _ in 0..crate::limits::STUDY_START_ITERATIONS {
            let o = gen.outputs();
            let loss = o.t_el * o.speed - o.p_el;
            let t0 = (cfg.p0 + loss) / w0;
            if (t0 - gen_inputs.t_hyd).abs() <= 1e-12 * t0.abs() {
                break;
            }
            gen_inputs.t_hyd = t0;
            gen.initialize(0.0, &gen_inputs)?;
        }
        // gate for the air-gap power at rated speed, unit head: P = A_t (g − q_nl) (no head
        // loss)
        let p_pu = gen_inputs.t_hyd * w0 / turbine.rated_power;
        let g0 = turbine.steady_gate(p_pu);
        let tur_u = [g0, w0];
        let gov_u = [w0, g0];
        let max_step = cfg
            .machine_values
            .0
            .get(sim::spec::MAX_STEP.name)
            .copied()
            .unwrap_or(sim::spec::MAX_STEP.default);
        let mut plant = Plant {
            turbine: BlockState {
                t: 0.0,
                x: turbine.initial_state(0.0, &tur_u),
            },
            governor: BlockState {
                t: 0.0,
                x: governor.initial_state(0.0, &gov_u),
            },
            grid: BlockState {
                t: 0.0,
                x: grid.initial_state(0.0, &[cfg.p0]),
            },
            partners: Partners {
                turbine,
                governor,
                grid,
            },
            gen,
            gen_inputs,
            gate_ref: g0,
            max_step,
            held: Signals::default(),
            max_iterations: 0,
        };
        plant.held = plant.signals();
        Ok(plant)
    }

    pub fn time(&self) -> f64 {
        self.gen.time()
    }

    /// Start values that put each FMU of the SSP system at this plant's initial operating
    /// point: (component, variable, value) for the parameters and the initial inputs.
    pub fn fmu_start_values(&self, cfg: &Config) -> Vec<(&'static str, String, f64)> {
        let mut v = Vec::new();
        // generator: the parameters the study changes from the machine file, and its inputs
        let resolved = cfg.machine.resolved_values();
        for (k, x) in &cfg.machine_values.0 {
            if resolved.0.get(k) != Some(x) {
                v.push(("generator", k.clone(), *x));
            }
        }
        let s = self.signals();
        v.push(("generator", "f_grid".into(), s.f));
        v.push(("generator", "T_hyd".into(), s.t_hyd));
        for (comp, pv) in [
            ("turbine", &cfg.turbine),
            ("governor", &cfg.governor),
            ("grid", &cfg.grid),
        ] {
            for (k, x) in &pv.0 {
                v.push((comp, k.clone(), *x));
            }
        }
        v.push(("turbine", "gate".into(), s.gate));
        v.push(("turbine", "speed".into(), s.speed));
        v.push(("governor", "speed".into(), s.speed));
        v.push(("governor", "gate_ref".into(), self.gate_ref));
        v.push(("grid", "P_gen".into(), s.p_el));
        v
    }

    pub fn generator(&self) -> Outputs {
        self.gen.outputs()
    }

    /// Signals at the current instant (outputs depend on states only).
    pub fn signals(&self) -> Signals {
        let g = self.gen.outputs();
        let p = &self.partners;
        Signals {
            f: block_output(&p.grid, &self.grid, &[g.p_el], 0),
            p_el: g.p_el,
            speed: g.speed,
            gate: block_output(&p.governor, &self.governor, &[g.speed, self.gate_ref], 0),
            t_hyd: block_output(&p.turbine, &self.turbine, &[self.turbine_gate(), g.speed], 0),
        }
    }

    fn turbine_gate(&self) -> f64 {
        self.governor.x[2]
    }

    /// Turbine outputs (T_hyd, P_mech, flow, head) at the current instant.
    pub fn turbine_outputs(&self) -> [f64; 4] {
        let mut y = [0.0; 4];
        let s = self.gen.outputs().speed;
        self.partners
            .turbine
            .outputs(self.turbine.t, &self.turbine.x, &[self.turbine_gate(), s], &mut y);
        y
    }

    /// Turbine outputs with the inputs it held during the last step (what a master reads).
    pub fn turbine_outputs_held(&self) -> [f64; 4] {
        let mut y = [0.0; 4];
        self.partners.turbine.outputs(
            self.turbine.t,
            &self.turbine.x,
            &[self.held.gate, self.held.speed],
            &mut y,
        );
        y
    }

    /// Grid load [W] at the current instant.
    pub fn load(&self) -> f64 {
        self.partners.grid.load_at(self.grid.t)
    }

    /// Signals as a co-simulation master reads them after a step: every model's outputs at its
    /// own state and the inputs it held during the step (the turbine's torque depends on the
    /// gate and speed it was given, not on the governor's newest gate).
    pub fn master_signals(&self) -> Signals {
        let mut s = self.signals();
        s.t_hyd = self.turbine_outputs_held()[0];
        s
    }

    /// Advance every model by `h` with the inputs `u` held constant.
    fn advance_all(&mut self, h: f64, u: &Signals) -> Result<(), StudyError> {
        self.held = *u;
        self.gen_inputs.f_grid = u.f;
        self.gen_inputs.t_hyd = u.t_hyd;
        self.gen.step(h, &self.gen_inputs)?;
        let p = &self.partners;
        advance(&p.turbine, &mut self.turbine, &[u.gate, u.speed], h, self.max_step);
        advance(
            &p.governor,
            &mut self.governor,
            &[u.speed, self.gate_ref],
            h,
            self.max_step,
        );
        advance(&p.grid, &mut self.grid, &[u.p_el], h, self.max_step);
        Ok(())
    }

    /// One fixed-step co-simulation step (zero-order hold of the values a master read at the
    /// start of the step).
    pub fn step_jacobi(&mut self, h: f64) -> Result<(), StudyError> {
        let u = self.master_signals();
        self.advance_all(h, &u)
    }

    /// One step of the monolithic reference (trapezoidal coupling iterated to convergence).
    pub fn step_coupled(&mut self, h: f64) -> Result<(), StudyError> {
        let start = self.signals();
        let scale = Signals {
            f: start.f.abs().max(1.0),
            p_el: start.p_el.abs().max(1.0),
            speed: start.speed.abs().max(1.0),
            gate: 1.0,
            t_hyd: start.t_hyd.abs().max(1.0),
        };
        let saved = (
            self.gen.clone_box(),
            self.gen_inputs,
            self.turbine.clone(),
            self.governor.clone(),
            self.grid.clone(),
        );
        let held = self.held;
        let mut end = start;
        for it in 1..=30 {
            let u = Signals::lerp(&start, &end, 0.5);
            self.advance_all(h, &u)?;
            let new_end = self.signals();
            let change = new_end.distance(&end, &scale);
            end = new_end;
            if change < 1e-10 {
                self.max_iterations = self.max_iterations.max(it);
                return Ok(());
            }
            self.gen = saved.0.clone_box();
            self.gen_inputs = saved.1;
            self.turbine = saved.2.clone();
            self.governor = saved.3.clone();
            self.grid = saved.4.clone();
            self.held = held;
        }
        Err(StudyError::NotConverged(self.time()))
    }
}

impl Turbine {
    /// Gate giving per-unit power `p` at rated speed and steady flow (unit head without losses:
    /// q = g, P = A_t h (q − q_nl); with losses the steady flow solves 1 − (q/g)² − f_p q² = 0).
    pub fn steady_gate(&self, p: f64) -> f64 {
        // P(g) is monotone in g: bisection on [q_nl, 2]
        let power = |g: f64| {
            let q = self.steady_flow(g);
            let h = (q / g).powi(2);
            self.power_pu(q, h, g, 0.0)
        };
        let (mut lo, mut hi) = (1e-6, 2.0);
        for _ in 0..200 {
            let mid = 0.5 * (lo + hi);
            if power(mid) < p {
                lo = mid;
            } else {
                hi = mid;
            }
        }
        0.5 * (lo + hi)
    }
}
