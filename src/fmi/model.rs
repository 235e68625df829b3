//! The interface between the generic FMI layers and a model.
//!
//! A model implements [`FmuModel`] (values by variable index, initialisation, one
//! communication step, state save/restore) and a [`ModelFactory`] that describes it and
//! builds its prototype instance. The FMI 2.0 and FMI 3.0 C ABIs (`fmi2/`, `fmi3/`) are
//! written once against these traits; they enforce the state machines, the
//! causality/variability rules and the min/max ranges of the [`ModelDescription`] before a
//! call reaches the model, so a model only implements its equations. Variables are addressed
//! by their index in [`ModelDescription::variables`]; each FMI layer maps its own value
//! references to that index.

use super::description::{BaseType, ModelDescription};
use std::path::PathBuf;

/// Severity of a message a model reports.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum LogLevel {
    Info,
    Warning,
    Error,
}

/// Where a model writes messages; the FMI layer forwards them to the host's logger callback
/// (with the category given) when that category is enabled.
pub trait LogSink {
    fn log(&mut self, level: LogLevel, category: &'static str, message: &str);
}

/// A sink that drops everything (CLI and tests that do not care).
pub struct NoLog;
impl LogSink for NoLog {
    fn log(&mut self, _: LogLevel, _: &'static str, _: &str) {}
}

/// A sink that collects messages (tests).
#[derive(Default, Debug)]
pub struct CollectLog(pub Vec<(LogLevel, &'static str, String)>);
impl LogSink for CollectLog {
    fn log(&mut self, level: LogLevel, category: &'static str, message: &str) {
        self.0.push((level, category, message.to_string()));
    }
}

/// Why a model call failed. `Discard` means the step could not be completed but the
/// instance is consistent at `last_successful_time` (the master may roll back or retry with
/// a smaller step); `Error` means the call is refused or the instance is unusable.
#[derive(Clone, Debug, PartialEq, thiserror::Error)]
pub enum ModelError {
    #[error("{message}")]
    Discard { message: String, last_successful_time: f64 },
    #[error("{0}")]
    Error(String),
}

impl ModelError {
    pub fn err(msg: impl Into<String>) -> Self {
        ModelError::Error(msg.into())
    }
}

/// The value of one scalar variable (an `Enumeration` travels as its `Integer` code).
#[derive(Clone, Debug, PartialEq)]
pub enum Value {
    Real(f64),
    Integer(i32),
    Boolean(bool),
    String(String),
}

impl Value {
    /// The FMI 2.0 accessor family of the value (Enumeration codes are Integers).
    #[must_use]
    pub fn base(&self) -> BaseType {
        match self {
            Value::Real(_) => BaseType::Real,
            Value::Integer(_) => BaseType::Integer,
            Value::Boolean(_) => BaseType::Boolean,
            Value::String(_) => BaseType::String,
        }
    }
}

/// Configuration given at instantiation.
#[derive(Clone, Debug, Default)]
pub struct InstantiateArgs {
    pub instance_name: String,
    /// Local directory of the unzipped `resources/` folder, when the host gave one.
    pub resources: Option<PathBuf>,
}

/// One instance of a model, as seen by the FMI layers.
///
/// Accessors receive only indices of variables of the right type and values that passed
/// the state, causality and range checks of the description; they may still refuse a value
/// (e.g. an unknown machine name) with [`ModelError::Error`]. An instance is created as a
/// copy ([`FmuModel::clone_box`]) of the prototype the factory built once per process, then
/// given its [`InstantiateArgs`]; `fmi2Reset`/`fmi3Reset` do the same again.
pub trait FmuModel: Send {
    /// Current value of scalar variable `var`.
    fn get(&mut self, var: usize) -> Result<Value, ModelError>;
    /// Set scalar variable `var`.
    fn set(&mut self, var: usize, value: Value) -> Result<(), ModelError>;

    /// Values of the array variable `var` (FMI 3.0) in row-major order; `out` receives
    /// exactly the number of elements its dimensions give now.
    fn get_array(&mut self, var: usize, out: &mut Vec<f64>) -> Result<(), ModelError> {
        let _ = out;
        Err(ModelError::err(format!("variable {var} is not an array of this model")))
    }

    /// `fmi2SetRealInputDerivatives`: the `order`-th time derivative (≥ 1) of the real input
    /// `var` at the current communication point, for the next communication step only (the
    /// FMI layer has checked that `var` is a real input, `order` ≥ 1 and `value` finite).
    fn set_input_derivative(&mut self, var: usize, order: i32, value: f64) -> Result<(), ModelError> {
        let _ = (var, order, value);
        Err(ModelError::err("input derivatives are not supported by this model"))
    }

    /// The instance's own context (resources, name), after cloning the prototype.
    fn set_context(&mut self, args: &InstantiateArgs);

    /// `EnterInitializationMode`: the experiment is known.
    fn enter_initialization(
        &mut self,
        start_time: f64,
        stop_time: Option<f64>,
        tolerance: Option<f64>,
        log: &mut dyn LogSink,
    ) -> Result<(), ModelError>;

    /// `ExitInitializationMode`: parameters are final; compute the initial state.
    fn exit_initialization(&mut self, log: &mut dyn LogSink) -> Result<(), ModelError>;

    /// Advance from `time` (the model's current time) by `step` > 0.
    fn do_step(&mut self, time: f64, step: f64, log: &mut dyn LogSink) -> Result<(), ModelError>;

    /// Current model time.
    fn time(&self) -> f64;

    /// Deep copy (FMU state snapshot, and new instances from the prototype).
    fn clone_box(&self) -> Box<dyn FmuModel>;

    /// Versioned, fixed-endian serialization of the complete state (payload only; the FMI
    /// layer adds magic, GUID and checksum).
    fn save_state(&self) -> Vec<u8>;

    /// Inverse of [`FmuModel::save_state`]; must reject malformed bytes with an error and
    /// leave `self` unchanged in that case.
    fn load_state(&mut self, bytes: &[u8]) -> Result<(), ModelError>;
}

/// Describes one kind of model and builds its prototype instance. The FMI layers build both
/// once per process (see `registry`) and pick the factory whose GUID (FMI 2.0) or
/// instantiation token (FMI 3.0) matches the one the host passes.
pub trait ModelFactory: Sync {
    /// The static interface.
    fn description(&self) -> ModelDescription;
    /// An instance in its start state for `desc` (the value [`ModelFactory::description`]
    /// returned).
    fn prototype(&self, desc: &ModelDescription) -> Result<Box<dyn FmuModel>, ModelError>;
}
