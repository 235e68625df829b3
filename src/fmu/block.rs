//! Any plant [`Block`] as an FMU: inputs, outputs and parameters from the block's
//! declarations, RK4 sub-steps (`plant::ode`), start in equilibrium for the start inputs,
//! state get/set/serialize. Each block kind is its own FMU (own model identifier and GUID) in
//! the same shared library; `fmi2Instantiate` picks it by GUID.

use super::variables::push_param;
use crate::bytes::{Reader, Writer};
use crate::fmi::description::{DefaultExperiment, ModelDescription, Start, VarBuilder, VarDef};
use crate::fmi::model::{FmuModel, InstantiateArgs, LogSink, ModelError, ModelFactory, Value};
use crate::params::{ParamSpec, ParamValues};
use crate::plant::ode::{advance_ramp, BlockState};
use crate::plant::{resolve_params, Block};
use crate::solver::extrapolation::Extrapolator;
use std::marker::PhantomData;
use std::sync::Arc;

/// The sub-step parameter every block FMU has.
pub const MAX_STEP: ParamSpec = ParamSpec::real(
    "solver.max_step",
    "s",
    1e-6,
    1.0,
    1e-3,
    "Largest internal RK4 step; communication steps are split into equal sub-steps no longer than this.",
);

/// The input extrapolation switch every block FMU has (`solver::extrapolation`).
pub const EXTRAPOLATE: ParamSpec = crate::specs::EXTRAPOLATE_INPUTS;

/// Role of each variable of a block FMU, in variable order.
#[derive(Clone, Copy, Debug, PartialEq)]
enum Role {
    Input(usize),
    Output(usize),
    Param(ParamSpec),
}

fn layout<B: Block>() -> Vec<(VarDef, Role)> {
    let info = B::info();
    let mut b = VarBuilder::new();
    let mut roles = Vec::new();
    for (i, s) in info.inputs.iter().enumerate() {
        b.real_input(s.name, s.unit, s.start, (s.min, s.max), s.description);
        roles.push(Role::Input(i));
    }
    for (i, s) in info.outputs.iter().enumerate() {
        b.real_output(s.name, s.unit, s.description);
        roles.push(Role::Output(i));
    }
    for p in info.params.iter().chain([&MAX_STEP, &EXTRAPOLATE]) {
        push_param(&mut b, p, p.default);
        roles.push(Role::Param(*p));
    }
    b.finish().into_iter().zip(roles).collect()
}

/// Model description of the FMU of block kind `B`.
pub fn description<B: Block>() -> ModelDescription {
    let info = B::info();
    super::cs_description(
        info.model_identifier,
        info.description,
        layout::<B>().into_iter().map(|(v, _)| v).collect(),
        DefaultExperiment {
            start_time: 0.0,
            stop_time: 60.0,
            tolerance: 1e-6,
            step_size: 1e-2,
        },
    )
}

#[derive(Clone)]
pub struct BlockModel<B: Block> {
    vars: Arc<Vec<(VarDef, Role)>>,
    values: Vec<f64>,
    block: Option<B>,
    state: BlockState,
    start_time: f64,
    max_step: f64,
    /// In Initialization Mode: an input change rebuilds the steady start (`plant::Block`).
    initializing: bool,
    /// The inputs' history for their extrapolation over a step (part of the state).
    history: Extrapolator,
    /// Input derivatives the master set for the next step, per input.
    derivatives: Vec<Option<f64>>,
}

impl<B: Block> BlockModel<B> {
    pub fn new() -> Self {
        let vars = Arc::new(layout::<B>());
        let values = vars
            .iter()
            .map(|(v, _)| match &v.start {
                Some(Start::Real(x)) => *x,
                Some(Start::Integer(x)) => f64::from(*x),
                Some(Start::Boolean(b)) => f64::from(u8::from(*b)),
                _ => 0.0,
            })
            .collect();
        BlockModel {
            vars,
            values,
            block: None,
            state: BlockState { t: 0.0, x: Vec::new() },
            start_time: 0.0,
            max_step: MAX_STEP.default,
            initializing: false,
            history: Self::new_history(),
            derivatives: vec![None; B::info().inputs.len()],
        }
    }

    /// The history of the inputs, the nominal scale of each its start value (1 when 0).
    fn new_history() -> Extrapolator {
        Extrapolator::new(
            B::info()
                .inputs
                .iter()
                .map(|s| if s.start == 0.0 { 1.0 } else { s.start.abs() })
                .collect(),
        )
    }

    fn param(&self, spec: &ParamSpec) -> f64 {
        self.values[self
            .vars
            .iter()
            .position(|(v, _)| v.name == spec.name)
            .expect("declared")]
    }

    fn inputs(&self) -> Vec<f64> {
        let mut u = vec![0.0; B::info().inputs.len()];
        for (i, (_, r)) in self.vars.iter().enumerate() {
            if let Role::Input(k) = r {
                u[*k] = self.values[i];
            }
        }
        u
    }

    fn params(&self) -> ParamValues {
        let mut p = ParamValues::default();
        for (i, (_, r)) in self.vars.iter().enumerate() {
            if let Role::Param(s) = r {
                if s.name != MAX_STEP.name && s.name != EXTRAPOLATE.name {
                    p.set(s.name, self.values[i]);
                }
            }
        }
        p
    }

    fn build(&mut self) -> Result<(), ModelError> {
        let pv = resolve_params(B::info(), &self.params()).map_err(|e| ModelError::err(e.to_string()))?;
        let b = B::new(&pv).map_err(|e| ModelError::err(e.to_string()))?;
        let u = self.inputs();
        let x = b.initial_state(self.start_time, &u);
        if x.iter().any(|v| !v.is_finite()) {
            return Err(ModelError::err("no finite equilibrium for the start inputs"));
        }
        self.state = BlockState { t: self.start_time, x };
        self.max_step = self.param(&MAX_STEP);
        self.block = Some(b);
        self.history = Self::new_history();
        self.derivatives = vec![None; B::info().inputs.len()];
        Ok(())
    }

    fn value(&mut self, i: usize) -> Result<f64, ModelError> {
        if let Role::Output(k) = self.vars[i].1 {
            if self.block.is_none() {
                self.build()?;
            }
            let b = self.block.as_ref().expect("built");
            let mut y = vec![0.0; B::info().outputs.len()];
            b.outputs(self.state.t, &self.state.x, &self.inputs(), &mut y);
            return Ok(y[k]);
        }
        Ok(self.values[i])
    }
}

impl<B: Block> Default for BlockModel<B> {
    fn default() -> Self {
        Self::new()
    }
}

impl<B: Block> FmuModel for BlockModel<B> {
    // Integer parameters hold range-checked integral values (exact as f64).
    #[allow(clippy::cast_possible_truncation)]
    fn get(&mut self, var: usize) -> Result<Value, ModelError> {
        let x = self.value(var)?;
        Ok(match self.vars[var].0.base_type().fmi2_access() {
            crate::fmi::description::BaseType::Integer => Value::Integer(x as i32),
            crate::fmi::description::BaseType::Boolean => Value::Boolean(x != 0.0),
            _ => Value::Real(x),
        })
    }
    fn set(&mut self, var: usize, value: Value) -> Result<(), ModelError> {
        self.values[var] = match value {
            Value::Real(x) => x,
            Value::Integer(x) => f64::from(x),
            Value::Boolean(b) => f64::from(u8::from(b)),
            Value::String(_) => return Err(ModelError::err("block FMUs have no String variables")),
        };
        if self.initializing || !matches!(self.vars[var].1, Role::Input(_)) {
            self.block = None;
        }
        Ok(())
    }
    fn set_context(&mut self, _args: &InstantiateArgs) {}
    fn enter_initialization(
        &mut self,
        start_time: f64,
        _stop: Option<f64>,
        _tol: Option<f64>,
        _log: &mut dyn LogSink,
    ) -> Result<(), ModelError> {
        self.start_time = start_time;
        self.block = None;
        self.initializing = true;
        Ok(())
    }
    fn exit_initialization(&mut self, _log: &mut dyn LogSink) -> Result<(), ModelError> {
        if self.block.is_none() {
            self.build()?;
        }
        self.initializing = false;
        Ok(())
    }
    fn set_input_derivative(&mut self, var: usize, order: i32, value: f64) -> Result<(), ModelError> {
        let Role::Input(k) = self.vars[var].1 else {
            return Err(ModelError::err(format!("variable {var} is not an input")));
        };
        // the first derivative drives the step's ramp; higher orders are accepted, not used
        if order == 1 {
            self.derivatives[k] = Some(value);
        }
        Ok(())
    }

    fn do_step(&mut self, time: f64, step: f64, _log: &mut dyn LogSink) -> Result<(), ModelError> {
        let u = self.inputs();
        if self.block.is_none() {
            return Err(ModelError::err("not initialised"));
        }
        // the sub-step bound of every machine (limits::MAX_SUBSTEPS_PER_STEP), before any work
        crate::solver::stepper::substeps(step, self.max_step).map_err(ModelError::Error)?;
        let auto = self.history.rates(time, &u);
        let on = self.param(&EXTRAPOLATE) != 0.0;
        let rates: Vec<f64> = (0..u.len())
            .map(|k| self.derivatives[k].unwrap_or(if on { auto[k] } else { 0.0 }))
            .collect();
        self.derivatives.iter_mut().for_each(|d| *d = None);
        let b = self.block.as_ref().expect("checked");
        let before = self.state.clone();
        advance_ramp(b, &mut self.state, &u, &rates, step, self.max_step);
        if self.state.x.iter().any(|v| !v.is_finite()) {
            let t = before.t;
            self.state = before;
            return Err(ModelError::Discard {
                message: "state became non-finite".into(),
                last_successful_time: t,
            });
        }
        Ok(())
    }
    fn time(&self) -> f64 {
        if self.block.is_some() {
            self.state.t
        } else {
            self.start_time
        }
    }
    fn clone_box(&self) -> Box<dyn FmuModel> {
        Box::new(self.clone())
    }
    fn save_state(&self) -> Vec<u8> {
        let mut w = Writer::default();
        w.f64s(&self.values);
        w.f64(self.start_time);
        w.bool(self.block.is_some());
        w.f64(self.state.t);
        w.f64s(&self.state.x);
        self.history.save(&mut w);
        for d in &self.derivatives {
            w.bool(d.is_some());
            w.f64(d.unwrap_or(0.0));
        }
        w.0
    }
    fn load_state(&mut self, bytes: &[u8]) -> Result<(), ModelError> {
        let bad = |e: crate::bytes::BytesError| ModelError::err(format!("serialized FMU state: {e}"));
        let mut r = Reader::new(bytes);
        let values = r.f64s().map_err(bad)?;
        if values.len() != self.values.len() {
            return Err(ModelError::err("serialized FMU state: wrong number of variables"));
        }
        let start_time = r.f64().map_err(bad)?;
        let built = r.bool().map_err(bad)?;
        let t = r.f64().map_err(bad)?;
        let x = r.f64s().map_err(bad)?;
        let mut history = Self::new_history();
        history.load(&mut r).map_err(bad)?;
        let mut derivatives = vec![None; B::info().inputs.len()];
        for d in &mut derivatives {
            let set = r.bool().map_err(bad)?;
            let v = r.f64().map_err(bad)?;
            if !v.is_finite() {
                return Err(ModelError::err("serialized FMU state: non-finite input derivative"));
            }
            *d = set.then_some(v);
        }
        r.finish().map_err(bad)?;
        // the values are range-checked by the FMI layer (fmi::access::check_restored)
        if !(start_time.is_finite() && t.is_finite() && x.iter().all(|v| v.is_finite())) {
            return Err(ModelError::err("serialized FMU state: a time or state is not finite"));
        }
        let mut next = self.clone();
        next.values = values;
        next.start_time = start_time;
        next.block = None;
        if built {
            next.build()?;
            if x.len() != next.state.x.len() {
                return Err(ModelError::err("serialized FMU state: wrong number of states"));
            }
            next.state = BlockState { t, x };
        }
        next.history = history;
        next.derivatives = derivatives;
        *self = next;
        Ok(())
    }
}

/// Factory of the FMU of block kind `B`.
pub struct BlockFactory<B: Block>(PhantomData<fn() -> B>);

impl<B: Block> Default for BlockFactory<B> {
    fn default() -> Self {
        Self::new()
    }
}

impl<B: Block> BlockFactory<B> {
    pub const fn new() -> Self {
        BlockFactory(PhantomData)
    }
}

impl<B: Block> ModelFactory for BlockFactory<B> {
    fn description(&self) -> ModelDescription {
        description::<B>()
    }
    fn prototype(&self, _desc: &ModelDescription) -> Result<Box<dyn FmuModel>, ModelError> {
        Ok(Box::new(BlockModel::<B>::new()))
    }
}
