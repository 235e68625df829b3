//! Plant partners of the generator for grid-frequency studies: a hydraulic turbine with its
//! penstock, a speed governor, a static exciter with voltage regulator and an aggregated grid. Each is a small continuous-time block
//! (states, inputs, outputs, parameters with units) integrated by [`ode`]; the FMU layer
//! wraps any [`Block`] as an FMU (`crate::fmu::block`). Nothing here knows about FMI.

/// The default plant's gate [pu]: the steady gate of the default turbine (A_t = 1.2, no-load
/// flow 0.08, unit head, no head loss: P = A_t (g − q_nl)) for the default grid's load,
/// 70 MW on its 100 MW rating — the start values of the governor's `gate_ref` and `gate` and
/// of the turbine's `gate`, so that a master that changes nothing starts the plant balanced
/// (the generator's default rating, 111.1 MVA at pf 0.9, is the same 100 MW).
pub const DEFAULT_GATE: f64 = 0.7 / 1.2 + 0.08;

pub mod exciter;
pub mod governor;
pub mod grid;
pub mod ode;
pub mod turbine;

use crate::params::{ParamError, ParamSpec, ParamValues};

/// An input or output signal of a block.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct SignalSpec {
    pub name: &'static str,
    pub unit: &'static str,
    /// Start value (inputs) / nominal value (outputs, documentation only).
    pub start: f64,
    pub min: f64,
    pub max: f64,
    pub description: &'static str,
}

/// Static description of a block kind.
pub struct BlockInfo {
    /// FMI model identifier of its FMU.
    pub model_identifier: &'static str,
    pub description: &'static str,
    pub inputs: &'static [SignalSpec],
    pub outputs: &'static [SignalSpec],
    pub params: &'static [ParamSpec],
    /// Where the equations come from.
    pub sources: &'static str,
}

/// A continuous-time block ẋ = f(t, x, u), y = g(t, x, u).
pub trait Block: Clone + Send + 'static {
    fn info() -> &'static BlockInfo;
    fn new(params: &ParamValues) -> Result<Self, ParamError>
    where
        Self: Sized;
    fn n_states(&self) -> usize;
    /// Steady state for constant inputs `u` at `t0` (the block starts in equilibrium).
    ///
    /// The start belongs to the inputs present when Initialization Mode ends: FMI 2.0 lets a
    /// master read outputs and set inputs in any order in that mode (libcosim reads first), so
    /// the FMU adapter recomputes this state after every input change until
    /// `fmi2ExitInitializationMode`; afterwards an input change acts on the outputs and
    /// derivatives only.
    fn initial_state(&self, t0: f64, u: &[f64]) -> Vec<f64>;
    /// ẋ at time `t`. `t_seg` is a time strictly inside the current segment between two
    /// breakpoints: piecewise-constant sources (load steps) are evaluated at `t_seg`, so a
    /// sub-step ending on a breakpoint sees the value before it, one starting there the value after.
    fn derivatives(&self, t: f64, t_seg: f64, x: &[f64], u: &[f64], dx: &mut [f64]);
    fn outputs(&self, t: f64, x: &[f64], u: &[f64], y: &mut [f64]);
    /// Times where the block's equations are discontinuous (e.g. a load step); the
    /// integrator ends a sub-step exactly there.
    fn breakpoints(&self) -> Vec<f64> {
        Vec::new()
    }
    /// Project the state onto its admissible set after a sub-step (position limits).
    fn project(&self, _x: &mut [f64]) {}
}

/// Validate a block's parameter values against its specs (unknown names are refused).
pub fn resolve_params(info: &BlockInfo, given: &ParamValues) -> Result<ParamValues, ParamError> {
    let mut v = ParamValues::defaults(info.params);
    for (k, x) in &given.0 {
        let spec = info
            .params
            .iter()
            .find(|s| s.name == k)
            .ok_or_else(|| ParamError::Unknown(k.clone()))?;
        crate::params::check(spec, *x)?;
        v.set(k, *x);
    }
    Ok(v)
}
