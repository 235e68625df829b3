//! The HydroGenerator FMU model: maps FMU variables to a machine simulation.
//!
//! Parameter resolution: a parameter the host set explicitly wins; otherwise the value the
//! selected `machine` gives; otherwise the parameter's default. The simulation is built
//! from the resolved values when initialization ends (or on demand when the host reads an
//! output during initialization mode).

use super::variables::{self, Role};
use crate::bearing::map_cache::MapContext;
use crate::bytes::{Reader, Writer};
use crate::fmi::description::{BaseType, ModelDescription, Start, VarDef};
use crate::fmi::model::{FmuModel, InstantiateArgs, LogLevel, LogSink, ModelError, ModelFactory, NoLog, Value};
use crate::machine::{Machine, DEFAULT_MACHINE};
use crate::params::{ParamKind, ParamValues};
use crate::sim::{self, InputRates, Inputs, MachineSim, Outputs, SimError, ARRAY_OUTPUTS, OUTPUTS};
use crate::solver::extrapolation::Extrapolator;
use std::path::PathBuf;
use std::sync::Arc;

#[derive(Clone, Copy, Debug, PartialEq, Eq)]
enum Phase {
    Configuring = 0,
    Initializing = 1,
    Running = 2,
}

#[derive(Clone)]
pub struct GeneratorModel {
    /// Role of each variable (shared by all instances of the process).
    roles: Arc<Vec<Role>>,
    resources: Option<PathBuf>,
    values: Vec<Value>,
    explicit: Vec<bool>,
    machine: Machine,
    sim: Option<Box<dyn MachineSim>>,
    phase: Phase,
    start_time: f64,
    outputs: Outputs,
    /// The real inputs' history (f_grid, T_hyd, V_grid, excitation) for their extrapolation
    /// over a step (`solver::extrapolation`; part of the state).
    history: Extrapolator,
    /// Input derivatives the master set for the next step (`fmi2SetRealInputDerivatives`),
    /// per channel.
    derivatives: [Option<f64>; 4],
}

/// Number of extrapolated real inputs (`variables::InputId::channel`).
const CHANNELS: usize = 4;

impl Clone for Box<dyn MachineSim> {
    fn clone(&self) -> Self {
        self.clone_box()
    }
}

fn start_value(v: &VarDef) -> Value {
    match &v.start {
        Some(Start::Real(x)) => Value::Real(*x),
        Some(Start::Integer(x)) => Value::Integer(*x),
        Some(Start::Boolean(x)) => Value::Boolean(*x),
        Some(Start::String(x)) => Value::String(x.clone()),
        None => Value::Real(0.0),
    }
}

fn sim_err(e: SimError) -> ModelError {
    match e {
        SimError::Discard { time, reason } => ModelError::Discard {
            message: reason,
            last_successful_time: time,
        },
        other => ModelError::Error(other.to_string()),
    }
}

/// A failure to build or start the simulation: always an error (a start whose solve fails,
/// e.g. a singular mass matrix, has no state to keep, so it is never a Discard).
fn init_err(e: SimError) -> ModelError {
    match e {
        SimError::Discard { reason, .. } => ModelError::Error(format!("initialization failed: {reason}")),
        other => ModelError::Error(other.to_string()),
    }
}

impl GeneratorModel {
    /// An instance in the start state of the variables `vars` (the FMU's table).
    pub fn new(vars: &[(VarDef, Role)], resources: Option<PathBuf>) -> Result<Self, ModelError> {
        let values = vars.iter().map(|(v, _)| start_value(v)).collect::<Vec<_>>();
        let n = values.len();
        let machine = Machine::load(DEFAULT_MACHINE, None).map_err(|e| ModelError::err(e.to_string()))?;
        Ok(GeneratorModel {
            roles: Arc::new(vars.iter().map(|(_, r)| *r).collect()),
            resources,
            values,
            explicit: vec![false; n],
            machine,
            sim: None,
            phase: Phase::Configuring,
            start_time: 0.0,
            outputs: Outputs::default(),
            history: Extrapolator::new(vec![50.0, 1.0, 1.0, 1.0]),
            derivatives: [None; CHANNELS],
        })
    }

    /// The nominal scales of the extrapolated inputs (f_grid, T_hyd, V_grid, excitation): the
    /// rated frequency, the rated torque, 1 pu, 1.
    fn nominal_scales(pv: &ParamValues) -> Vec<f64> {
        use crate::electrical::spec as es;
        let get = |s: &crate::params::ParamSpec| pv.0.get(s.name).copied().unwrap_or(s.default);
        let f = get(&es::RATED_FREQUENCY);
        let poles = pv.0.get("pole.count").copied().unwrap_or(2.0).max(2.0);
        let torque = get(&es::RATED_POWER) * get(&es::POWER_FACTOR) / (4.0 * std::f64::consts::PI * f / poles);
        vec![f, torque, 1.0, 1.0]
    }

    /// The rates of the real inputs over the next step from t: the master's derivatives where
    /// set, else their extrapolation (`solver.extrapolate_inputs`), else held; the history
    /// records the inputs in every case.
    fn input_rates(&mut self, t: f64, inputs: &Inputs) -> InputRates {
        let u = [inputs.f_grid, inputs.t_hyd, inputs.v_grid, inputs.excitation];
        let auto = self.history.rates(t, &u);
        let on = self.resolved_param(&sim::spec::EXTRAPOLATE_INPUTS) != 0.0;
        let r: [f64; CHANNELS] = std::array::from_fn(|k| self.derivatives[k].unwrap_or(if on { auto[k] } else { 0.0 }));
        self.derivatives = [None; CHANNELS];
        InputRates {
            f_grid: r[0],
            t_hyd: r[1],
            v_grid: r[2],
            excitation: r[3],
        }
    }

    /// One parameter's value as [`Self::param_values`] resolves it (explicit > machine >
    /// default), without building the whole table: read at every step, where resolving every
    /// parameter (a sorted map of ≈ 140 names) cost half of a Krangfors G2 doStep.
    fn resolved_param(&self, spec: &crate::params::ParamSpec) -> f64 {
        let explicit = self.roles.iter().enumerate().find_map(|(i, role)| match role {
            Role::Param(s) if s.name == spec.name && self.explicit[i] => Some(&self.values[i]),
            _ => None,
        });
        match explicit {
            Some(Value::Real(x)) => *x,
            Some(Value::Integer(x)) => f64::from(*x),
            Some(Value::Boolean(b)) => f64::from(u8::from(*b)),
            _ => self.machine.values.0.get(spec.name).copied().unwrap_or(spec.default),
        }
    }

    /// Resolved parameter values (explicit > machine > default).
    pub fn param_values(&self) -> ParamValues {
        let mut pv = self.machine.resolved_values();
        for (i, role) in self.roles.iter().enumerate() {
            if let Role::Param(spec) = role {
                if self.explicit[i] {
                    let x = match &self.values[i] {
                        Value::Real(x) => *x,
                        Value::Integer(x) => f64::from(*x),
                        Value::Boolean(b) => f64::from(u8::from(*b)),
                        Value::String(_) => continue,
                    };
                    pv.set(spec.name, x);
                }
            }
        }
        pv
    }

    fn inputs(&self) -> Inputs {
        let mut inp = Inputs::default();
        for (i, role) in self.roles.iter().enumerate() {
            if let Role::Input(id) = role {
                match &self.values[i] {
                    Value::Real(x) => id.apply(&mut inp, *x),
                    Value::Boolean(b) => id.apply(&mut inp, f64::from(u8::from(*b))),
                    _ => {}
                }
            }
        }
        inp
    }

    /// Build the simulation from the parameter values `pv` (this instance's
    /// [`Self::param_values`]): tilting-pad maps shared in the process, read from
    /// `resources/bearing-maps` where precomputed (the shipped presets), else computed with
    /// progress messages on `log`.
    fn build(&self, pv: &ParamValues, log: &mut dyn LogSink) -> Result<Box<dyn MachineSim>, ModelError> {
        let dir = self.resources.as_ref().map(|r| r.join("bearing-maps"));
        let mut sink = |m: &str| log.log(LogLevel::Info, "logEvents", m);
        let mut ctx = MapContext {
            dir: dir.as_deref(),
            log: &mut sink,
        };
        sim::build_in(&self.machine, pv, &mut ctx).map_err(init_err)
    }

    /// Build and initialise the simulation from the current values.
    fn build_sim(&mut self, log: &mut dyn LogSink) -> Result<(), ModelError> {
        let pv = self.param_values();
        let mut s = self.build(&pv, log)?;
        for n in s.initialize(self.start_time, &self.inputs()).map_err(init_err)? {
            log.log(
                if n.warning { LogLevel::Warning } else { LogLevel::Info },
                if n.warning { "logStatusWarning" } else { "logEvents" },
                &n.text,
            );
        }
        self.outputs = s.outputs();
        self.sim = Some(s);
        self.history = Extrapolator::new(Self::nominal_scales(&pv));
        self.derivatives = [None; CHANNELS];
        Ok(())
    }

    fn param_value(&self, i: usize) -> Value {
        if self.explicit[i] {
            return self.values[i].clone();
        }
        match self.roles[i] {
            Role::Param(spec) => {
                let x = self.machine.effective_values().0.get(spec.name).copied();
                // Integer codes are range-checked integers (exact as f64).
                #[allow(clippy::cast_possible_truncation)]
                match (spec.kind, x) {
                    (_, None) => self.values[i].clone(),
                    (ParamKind::Real, Some(x)) => Value::Real(x),
                    (ParamKind::Integer | ParamKind::Enumeration(_), Some(x)) => Value::Integer(x as i32),
                    (ParamKind::Boolean, Some(x)) => Value::Boolean(x != 0.0),
                }
            }
            _ => self.values[i].clone(),
        }
    }

    fn value(&mut self, i: usize) -> Result<Value, ModelError> {
        if let Role::Array(_) = self.roles[i] {
            return Err(ModelError::err("array variables are read as arrays"));
        }
        match self.roles[i] {
            Role::Output(k) => {
                if self.sim.is_none() {
                    // Initialization mode: outputs of the initial state for the current values.
                    self.build_sim(&mut NoLog)?;
                }
                Ok(Value::Real((OUTPUTS[k].get)(&self.outputs)))
            }
            Role::Param(_) => Ok(self.param_value(i)),
            Role::Calculated(_) => {
                if self.sim.is_none() {
                    self.build_sim(&mut NoLog)?;
                }
                Ok(Value::Real(self.sim.as_ref().map_or(0.0, |s| s.start_field())))
            }
            _ => Ok(self.values[i].clone()),
        }
    }

    fn set_value(&mut self, i: usize, v: Value) -> Result<(), ModelError> {
        match self.roles[i] {
            Role::Machine => {
                let Value::String(name) = &v else {
                    return Err(ModelError::err("machine must be a string"));
                };
                let m = Machine::load(name, self.resources.as_deref()).map_err(|e| ModelError::err(e.to_string()))?;
                self.machine = m;
            }
            Role::Param(_) => self.explicit[i] = true,
            Role::Input(_) => {}
            Role::Output(_) | Role::Array(_) | Role::Calculated(_) => {
                return Err(ModelError::err("outputs and calculated parameters cannot be set"))
            }
        }
        self.values[i] = v;
        // A change during initialization invalidates a provisional simulation.
        if self.phase != Phase::Running {
            self.sim = None;
        }
        Ok(())
    }

    /// Explicitly set parameters that the active model kind (and electrical model) does not
    /// use.
    pub fn ignored_parameters(&self) -> Vec<&'static str> {
        let used = self.machine.model.specs().iter().chain(sim::common_specs());
        let used: Vec<&str> = used.map(|s| s.name).collect();
        let electrical = crate::sim::electrical::model_of(&self.param_values())
            .map_or(&[][..], crate::electrical::ElectricalModel::ignored_parameters);
        self.roles
            .iter()
            .zip(&self.explicit)
            .filter_map(|(r, e)| match r {
                Role::Param(spec) if *e && (!used.contains(&spec.name) || electrical.contains(&spec.name)) => {
                    Some(spec.name)
                }
                _ => None,
            })
            .collect()
    }

    pub fn simulation(&self) -> Option<&dyn MachineSim> {
        self.sim.as_deref()
    }

    /// The `VALS` section of a serialized state into `next` (values and which were set); the
    /// phase and the start time it gives.
    fn load_values(&self, next: &mut Self, bytes: &[u8]) -> Result<(Phase, f64), ModelError> {
        let bad = |e: crate::bytes::BytesError| ModelError::err(format!("serialized FMU state: {e}"));
        let mut r = Reader::new(bytes);
        let phase = match r.u64().map_err(bad)? {
            0 => Phase::Configuring,
            1 => Phase::Initializing,
            2 => Phase::Running,
            p => return Err(ModelError::err(format!("serialized FMU state: invalid phase {p}"))),
        };
        let start_time = r.f64().map_err(bad)?;
        if !start_time.is_finite() {
            return Err(ModelError::err("serialized FMU state: the start time is not finite"));
        }
        let n = r.u64().map_err(bad)?;
        if n != self.values.len() as u64 {
            return Err(ModelError::err(format!(
                "serialized FMU state has {n} variables, this FMU {}",
                self.values.len()
            )));
        }
        for i in 0..self.values.len() {
            let e = r.bool().map_err(bad)?;
            let tag = r.bytes(1).map_err(bad)?[0];
            let v = match tag {
                t if t == BaseType::Real.tag() => Value::Real(r.f64().map_err(bad)?),
                t if t == BaseType::Integer.tag() => Value::Integer(r.i32().map_err(bad)?),
                t if t == BaseType::Boolean.tag() => Value::Boolean(r.bool().map_err(bad)?),
                t if t == BaseType::String.tag() => Value::String(r.str().map_err(bad)?),
                _ => return Err(ModelError::err("serialized FMU state: invalid value tag")),
            };
            if std::mem::discriminant(&v) != std::mem::discriminant(&self.values[i]) {
                return Err(ModelError::err("serialized FMU state: value type mismatch"));
            }
            // Only parameters are "explicit" (set by the host); outputs are never values.
            if e && !matches!(self.roles[i], Role::Param(_)) {
                return Err(ModelError::err(
                    "serialized FMU state: a variable that is not a parameter is marked as set",
                ));
            }
            next.values[i] = v;
            next.explicit[i] = e;
        }
        r.finish().map_err(bad)?;
        Ok((phase, start_time))
    }
}

impl FmuModel for GeneratorModel {
    fn get(&mut self, var: usize) -> Result<Value, ModelError> {
        self.value(var)
    }

    fn set(&mut self, var: usize, value: Value) -> Result<(), ModelError> {
        self.set_value(var, value)
    }

    fn get_array(&mut self, var: usize, out: &mut Vec<f64>) -> Result<(), ModelError> {
        let Role::Array(k) = self.roles[var] else {
            return Err(ModelError::err(format!("variable {var} is not an array")));
        };
        let a = &ARRAY_OUTPUTS[k];
        let dim = self
            .roles
            .iter()
            .position(|r| matches!(r, Role::Param(s) if s.name == a.dimension))
            .ok_or_else(|| ModelError::err(format!("dimension {} of {} is not declared", a.dimension, a.name)))?;
        let n = match self.param_value(dim) {
            Value::Integer(n) => usize::try_from(n).unwrap_or(0),
            _ => 0,
        };
        if self.sim.is_none() {
            // Initialization mode: the arrays of the initial state for the current values.
            self.build_sim(&mut NoLog)?;
        }
        if let Some(s) = &self.sim {
            s.array_output(a.id, out);
        }
        if out.is_empty() {
            out.resize(n, 0.0);
        } else if out.len() != n {
            return Err(ModelError::err(format!(
                "{} has {} elements but {} = {n}",
                a.name,
                out.len(),
                a.dimension
            )));
        }
        Ok(())
    }

    fn set_context(&mut self, args: &InstantiateArgs) {
        self.resources.clone_from(&args.resources);
    }

    fn enter_initialization(
        &mut self,
        start_time: f64,
        _stop: Option<f64>,
        _tol: Option<f64>,
        _log: &mut dyn LogSink,
    ) -> Result<(), ModelError> {
        self.start_time = start_time;
        self.phase = Phase::Initializing;
        self.sim = None;
        Ok(())
    }

    fn exit_initialization(&mut self, log: &mut dyn LogSink) -> Result<(), ModelError> {
        if self.sim.is_none() {
            self.build_sim(log)?;
        }
        for name in self.ignored_parameters() {
            log.log(
                LogLevel::Warning,
                "logStatusWarning",
                &format!(
                    "parameter '{name}' was set but does not apply to model '{}' with electrical.model = {}; it is ignored",
                    self.machine.model.id(),
                    crate::sim::electrical::model_of(&self.param_values()).map_or("?", |m| m.label())
                ),
            );
        }
        log.log(
            LogLevel::Info,
            "logEvents",
            &format!(
                "machine '{}' ({}) initialised at t = {} s",
                self.machine.name,
                self.machine.model.id(),
                self.start_time
            ),
        );
        self.phase = Phase::Running;
        Ok(())
    }

    fn set_input_derivative(&mut self, var: usize, order: i32, value: f64) -> Result<(), ModelError> {
        let Role::Input(id) = self.roles[var] else {
            return Err(ModelError::err(format!("variable {var} is not an input")));
        };
        // the first derivative drives the step's ramp; higher orders are accepted and not used
        // (FMI 2.0 lets an FMU use a lower order than the master provides)
        if let (Some(k), 1) = (id.channel(), order) {
            self.derivatives[k] = Some(value);
        }
        Ok(())
    }

    fn do_step(&mut self, time: f64, step: f64, _log: &mut dyn LogSink) -> Result<(), ModelError> {
        let inputs = self.inputs();
        if self.sim.is_none() {
            return Err(ModelError::err("not initialised"));
        }
        let rates = self.input_rates(time, &inputs);
        let sim = self.sim.as_mut().expect("checked");
        let r = sim.step_with_rates(step, &inputs, &rates);
        self.outputs = sim.outputs();
        r.map_err(sim_err)
    }

    fn time(&self) -> f64 {
        self.sim.as_ref().map_or(self.start_time, |s| s.time())
    }

    fn clone_box(&self) -> Box<dyn FmuModel> {
        Box::new(self.clone())
    }

    fn save_state(&self) -> Vec<u8> {
        let mut w = Writer::default();
        w.u64(STATE_VERSION);
        w.section(SECTION_VALUES, |w| {
            w.u64(self.phase as u64);
            w.f64(self.start_time);
            w.u64(self.values.len() as u64);
            for (v, e) in self.values.iter().zip(&self.explicit) {
                w.bool(*e);
                w.0.push(v.base().tag());
                match v {
                    Value::Real(x) => w.f64(*x),
                    Value::Integer(x) => w.i32(*x),
                    Value::Boolean(x) => w.bool(*x),
                    Value::String(x) => w.str(x),
                }
            }
        });
        w.section(SECTION_MACHINE, |w| self.machine.save_bytes(w));
        if let Some(s) = &self.sim {
            w.section(SECTION_LAWS, |w| w.u64(s.laws_fingerprint()));
            w.section(SECTION_SIM, |w| s.save(w));
        }
        w.section(SECTION_INPUTS, |w| {
            self.history.save(w);
            for d in self.derivatives {
                w.bool(d.is_some());
                w.f64(d.unwrap_or(0.0));
            }
        });
        w.0
    }

    fn load_state(&mut self, bytes: &[u8]) -> Result<(), ModelError> {
        let bad = |e: crate::bytes::BytesError| ModelError::err(format!("serialized FMU state: {e}"));
        let mut r = Reader::new(bytes);
        let version = r.u64().map_err(bad)?;
        if version != STATE_VERSION {
            return Err(ModelError::err(format!(
                "serialized FMU state has model-state format {version}; this binary reads format \
                 {STATE_VERSION} only (states are not converted between versions of HydroGenerator: \
                 save the state again with this version)"
            )));
        }
        let sections = r.sections().map_err(bad)?;
        let section = |tag: &[u8; 4]| sections.iter().find(|(t, _)| t == tag).map(|(_, b)| *b);
        if let Some((t, _)) = sections.iter().find(|(t, _)| !SECTIONS.contains(&t)) {
            return Err(ModelError::err(format!(
                "serialized FMU state has an unknown section '{}'",
                String::from_utf8_lossy(t)
            )));
        }
        let need = |tag: &[u8; 4]| {
            section(tag).ok_or_else(|| {
                ModelError::err(format!(
                    "serialized FMU state lacks its '{}' section",
                    String::from_utf8_lossy(tag)
                ))
            })
        };
        let mut next = self.clone();
        let (phase, start_time) = self.load_values(&mut next, need(SECTION_VALUES)?)?;
        next.phase = phase;
        next.start_time = start_time;
        // the machine as it was resolved when the state was saved (never re-read from its file)
        let mut r = Reader::new(need(SECTION_MACHINE)?);
        next.machine =
            Machine::load_bytes(&mut r).map_err(|e| ModelError::err(format!("serialized FMU state: machine: {e}")))?;
        r.finish().map_err(bad)?;
        // the simulation: the same machine and parameters give the same laws; the current
        // simulation is reused when it was built from them (no bearing maps rebuilt)
        next.sim = None;
        next.outputs = Outputs::default();
        let pv = next.param_values();
        match (section(SECTION_SIM), section(SECTION_LAWS)) {
            (None, None) => {
                if phase == Phase::Running {
                    return Err(ModelError::err(
                        "serialized FMU state: a running instance without its simulation state",
                    ));
                }
            }
            (Some(sim_bytes), Some(laws)) => {
                let mut r = Reader::new(laws);
                let fingerprint = r.u64().map_err(bad)?;
                r.finish().map_err(bad)?;
                let mut s = match &self.sim {
                    Some(s) if self.machine == next.machine && self.param_values() == pv => s.clone_box(),
                    _ => next.build(&pv, &mut NoLog).map_err(|e| {
                        ModelError::err(format!("serialized FMU state: its machine cannot be built: {e}"))
                    })?,
                };
                if s.laws_fingerprint() != fingerprint {
                    return Err(ModelError::err(format!(
                        "serialized FMU state was saved with other bearing coefficient curves (fingerprint \
                         {fingerprint:016x}, this binary builds {:016x} from the same parameters): it cannot \
                         restore the same run",
                        s.laws_fingerprint()
                    )));
                }
                let mut r = Reader::new(sim_bytes);
                s.load(&mut r)
                    .map_err(|e| ModelError::err(format!("serialized FMU state: simulation: {e}")))?;
                r.finish().map_err(bad)?;
                s.check_state().map_err(|e| {
                    ModelError::err(format!("serialized FMU state is not a valid state of the machine: {e}"))
                })?;
                let outputs = s.outputs();
                if let Some(o) = OUTPUTS.iter().find(|o| !(o.get)(&outputs).is_finite()) {
                    return Err(ModelError::err(format!(
                        "serialized FMU state gives a non-finite output {}",
                        o.name
                    )));
                }
                next.outputs = outputs;
                next.sim = Some(s);
            }
            _ => {
                return Err(ModelError::err(
                    "serialized FMU state has a simulation section without its laws (or the reverse)",
                ))
            }
        }
        // the inputs' extrapolation history and the master's derivatives for the next step
        let mut r = Reader::new(need(SECTION_INPUTS)?);
        next.history = Extrapolator::new(Self::nominal_scales(&pv));
        next.history.load(&mut r).map_err(bad)?;
        for d in &mut next.derivatives {
            let set = r.bool().map_err(bad)?;
            let x = r.f64().map_err(bad)?;
            if !x.is_finite() {
                return Err(ModelError::err("serialized FMU state: non-finite input derivative"));
            }
            *d = set.then_some(x);
        }
        r.finish().map_err(bad)?;
        *self = next;
        Ok(())
    }
}

/// Format of the model's part of a serialized FMU state.
/// 2: the machines carry the speed state (inputs T_hyd and breaker, rotor slot, energy ledger).
/// 3: one stepper: each machine saves its stepper state (time, rotor angle, second- and
/// first-order states, the refactorisation policy's state and work counters) before its inputs.
/// 4: the policy's state holds the point of the kept tangent (modified Newton across
/// communication steps) and the convergence-rate flag.
/// 5: self-contained and in sections (`u64 version`, then sections `[u8; 4] tag · u64 length ·
/// body`, [`crate::bytes::Writer::section`]): `VALS` the FMU's variables (phase, start time,
/// every value with its "set by the host" flag), `MACH` the resolved machine
/// ([`Machine::save_bytes`]: parameters, shapes, user bearing curves — a state never re-reads a
/// machine file), and for an initialised instance `LAWS` the fingerprint of its bearing laws
/// ([`MachineSim::laws_fingerprint`]) and `SIM ` the simulation's dynamic state
/// ([`MachineSim::save`]). Every section's contents are validated when read.
///
/// 6: the electrical side: the simulation's inputs V_grid and grid.angle, the salient-pole
/// states (first-order states of the stepper), the step's input path and grid angle, E_fd,0,
/// the field's work; section `INPX` the real inputs' extrapolation history and the master's
/// input derivatives for the next step.
///
/// 7: the stepper's saved linearisation point ([`crate::solver::stepper::Point`]) holds the
/// machine's inputs at that point ([`crate::solver::stepper::Point::u`]), so that a tangent
/// kept across communication steps (the flexible rim and the rigid 4-DOF machine with the
/// salient-pole model) is refactorised after a restore under the inputs it was taken at.
///
/// 8: the reduced rim (`rim.reduction = modal`) saves its reduced coordinates z (and the
/// stepper's linearisation point in them) instead of the physical state T z: its state is the
/// reduced one (`sim::rim::reduced`).
///
/// 9: the reduced rim's basis is its Rayleigh–Ritz basis (`mechanics::rim::reduction`: the
/// same span, the columns rotated so that the projected mass and reference stiffness are
/// diagonal on the ring): its reduced coordinates z are on the new columns.
///
/// Changing what any section holds (e.g. a simulation saving more state) bumps this number;
/// two branches that each bump it merge to one number above both, with both changes listed
/// here. A new kind of data goes into a new section (a new tag in [`SECTIONS`]).
const STATE_VERSION: u64 = 9;

const SECTION_VALUES: &[u8; 4] = b"VALS";
const SECTION_MACHINE: &[u8; 4] = b"MACH";
const SECTION_LAWS: &[u8; 4] = b"LAWS";
const SECTION_SIM: &[u8; 4] = b"SIM ";
const SECTION_INPUTS: &[u8; 4] = b"INPX";
/// Every section this binary reads; any other is refused.
const SECTIONS: [&[u8; 4]; 5] = [
    SECTION_VALUES,
    SECTION_MACHINE,
    SECTION_LAWS,
    SECTION_SIM,
    SECTION_INPUTS,
];

/// Factory registered with the FMI layer.
pub struct GeneratorFactory;

impl ModelFactory for GeneratorFactory {
    fn description(&self) -> ModelDescription {
        variables::model_description()
    }
    fn prototype(&self, _desc: &ModelDescription) -> Result<Box<dyn FmuModel>, ModelError> {
        Ok(Box::new(GeneratorModel::new(&variables::variables(), None)?))
    }
}
