//! One FMI 2.0 co-simulation instance: state machine, variable-access rules, logging.
//!
//! Everything an instance owns lives in its [`Instance`]; the only shared data is the
//! immutable [`Prepared`] model of the process, so instances are independent and each may be
//! used from its own thread.

use super::types::{fmi2CallbackFunctions, fmi2Status, FMI2_DISCARD, FMI2_ERROR, FMI2_FATAL, FMI2_OK, FMI2_WARNING};
use crate::fmi::access::check_range;
use crate::fmi::description::{BaseType, Causality, Initial, VarDef, Variability};
use crate::fmi::error::{FmiError, Outcome, Status};
use crate::fmi::model::{FmuModel, InstantiateArgs, LogLevel, LogSink, ModelError, Value};
use crate::fmi::registry::Prepared;
use crate::fmi::state_bytes;
use std::collections::HashSet;
use std::ffi::{CStr, CString};
use std::sync::Arc;

/// Cookie at the start of every instance and state allocation, checked before use so that a
/// stray pointer of the wrong kind (e.g. an FMU state passed as a component) is refused.
pub const INSTANCE_MAGIC: u64 = 0x4859_4452_4f47_454e; // "HYDROGEN"
pub const STATE_MAGIC: u64 = 0x4859_4452_5354_4154; // "HYDRSTAT"

/// States of the FMI 2.0 co-simulation state machine (standard, section 4.2.4).
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
#[repr(u8)]
pub enum FmiState {
    Instantiated = 1,
    InitializationMode = 2,
    StepComplete = 4,
    StepInProgress = 8,
    StepFailed = 16,
    StepCanceled = 32,
    Terminated = 64,
    Error = 128,
}

impl FmiState {
    #[must_use]
    pub fn name(self) -> &'static str {
        match self {
            FmiState::Instantiated => "instantiated",
            FmiState::InitializationMode => "initialization mode",
            FmiState::StepComplete => "step complete",
            FmiState::StepInProgress => "step in progress",
            FmiState::StepFailed => "step failed",
            FmiState::StepCanceled => "step canceled",
            FmiState::Terminated => "terminated",
            FmiState::Error => "error",
        }
    }
    fn from_u8(v: u8) -> Option<Self> {
        use FmiState::{
            Error, InitializationMode, Instantiated, StepCanceled, StepComplete, StepFailed, StepInProgress, Terminated,
        };
        [
            Instantiated,
            InitializationMode,
            StepComplete,
            StepInProgress,
            StepFailed,
            StepCanceled,
            Terminated,
            Error,
        ]
        .into_iter()
        .find(|s| *s as u8 == v)
    }
}

/// Allowed states per function (bit masks of [`FmiState`]), after the FMI 2.0 CS state
/// machine as the Reference FMUs encode it.
pub mod mask {
    use super::FmiState::{
        Error, InitializationMode, Instantiated, StepCanceled, StepComplete, StepFailed, StepInProgress, Terminated,
    };
    const fn m(s: super::FmiState) -> u16 {
        s as u16
    }
    pub const ANY_ALIVE: u16 = m(Instantiated)
        | m(InitializationMode)
        | m(StepComplete)
        | m(StepFailed)
        | m(StepCanceled)
        | m(Terminated)
        | m(Error);
    pub const SET_DEBUG_LOGGING: u16 = ANY_ALIVE | m(StepInProgress);
    pub const SETUP_EXPERIMENT: u16 = m(Instantiated);
    pub const ENTER_INIT: u16 = m(Instantiated);
    pub const EXIT_INIT: u16 = m(InitializationMode);
    pub const TERMINATE: u16 = m(StepComplete) | m(StepFailed);
    pub const RESET: u16 = ANY_ALIVE;
    pub const GET: u16 =
        m(InitializationMode) | m(StepComplete) | m(StepFailed) | m(StepCanceled) | m(Terminated) | m(Error);
    pub const SET: u16 = m(Instantiated) | m(InitializationMode) | m(StepComplete);
    pub const FMU_STATE: u16 = ANY_ALIVE;
    pub const DIRECTIONAL_DERIVATIVE: u16 = GET;
    pub const SET_INPUT_DERIVATIVES: u16 = m(Instantiated) | m(InitializationMode) | m(StepComplete);
    pub const GET_OUTPUT_DERIVATIVES: u16 =
        m(StepComplete) | m(StepFailed) | m(StepCanceled) | m(Terminated) | m(Error);
    pub const DO_STEP: u16 = m(StepComplete);
    pub const CANCEL_STEP: u16 = m(StepInProgress);
    pub const GET_STATUS: u16 = m(StepComplete) | m(StepInProgress) | m(StepFailed) | m(Terminated);
}

/// `fmi2Status` of a [`Status`].
#[must_use]
pub fn fmi2_status(s: Status) -> fmi2Status {
    match s {
        Status::Ok => FMI2_OK,
        Status::Warning => FMI2_WARNING,
        Status::Discard => FMI2_DISCARD,
        Status::Error => FMI2_ERROR,
        Status::Fatal => FMI2_FATAL,
    }
}

/// Host callbacks and logging configuration of one instance.
pub struct Logger {
    callbacks: fmi2CallbackFunctions,
    instance_name: CString,
    pub logging_on: bool,
    /// Enabled categories (indices into the description's log categories); empty = all.
    pub enabled: HashSet<usize>,
    categories: Vec<&'static str>,
}

impl Logger {
    fn category_enabled(&self, category: &str) -> bool {
        if self.enabled.is_empty() {
            return true;
        }
        self.categories
            .iter()
            .position(|c| *c == category)
            .is_some_and(|i| self.enabled.contains(&i) || self.enabled.contains(&(self.categories.len() - 1)))
    }

    /// Send one message to the host. Errors, fatal errors and discards are always sent (they
    /// carry the reason of a failing call); other messages only with debug logging on and
    /// their category enabled.
    pub fn send(&self, status: Status, category: &'static str, message: &str) {
        let always = status >= Status::Discard;
        if !(always || self.logging_on && self.category_enabled(category)) {
            return;
        }
        let Some(logger) = self.callbacks.logger else {
            return;
        };
        let cat = CString::new(category).unwrap_or_default();
        let msg = CString::new(message.replace('\0', " ")).unwrap_or_default();
        // SAFETY: `logger` is the host's callback given at instantiation, called with the
        // environment pointer it gave and NUL-terminated strings that live for the call; the
        // message is the argument of a constant "%s" format, so '%' in it is never
        // interpreted.
        unsafe {
            logger(
                self.callbacks.component_environment,
                self.instance_name.as_ptr(),
                fmi2_status(status),
                cat.as_ptr(),
                c"%s".as_ptr(),
                msg.as_ptr(),
            );
        }
    }
}

/// Adapter so that models log through the instance's logger.
struct ModelLog<'a>(&'a Logger);
impl LogSink for ModelLog<'_> {
    fn log(&mut self, level: LogLevel, category: &'static str, message: &str) {
        let status = match level {
            LogLevel::Info => Status::Ok,
            LogLevel::Warning => Status::Warning,
            LogLevel::Error => Status::Error,
        };
        self.0.send(status, category, message);
    }
}

/// Wrapper-level state that a snapshot must restore together with the model.
#[derive(Clone, Debug, PartialEq)]
pub struct Experiment {
    pub state: FmiState,
    pub start_time: f64,
    pub stop_time: Option<f64>,
    pub tolerance: Option<f64>,
    pub last_successful_time: f64,
    pub last_step_status: fmi2Status,
}

impl Experiment {
    fn new() -> Self {
        Experiment {
            state: FmiState::Instantiated,
            start_time: 0.0,
            stop_time: None,
            tolerance: None,
            last_successful_time: 0.0,
            last_step_status: FMI2_OK,
        }
    }
}

/// A stored FMU state (`fmi2FMUstate` points to one of these).
pub struct Snapshot {
    pub magic: u64,
    pub experiment: Experiment,
    pub model: Box<dyn FmuModel>,
}

pub struct Instance {
    pub magic: u64,
    pub log: Logger,
    pub prepared: Arc<Prepared>,
    pub args: InstantiateArgs,
    pub model: Box<dyn FmuModel>,
    pub exp: Experiment,
    /// Strings returned by `fmi2GetString`, valid until the next call.
    pub string_buf: Vec<CString>,
    /// FMU states allocated by this instance (pointers), so a foreign pointer is refused.
    pub states: HashSet<usize>,
}

fn err<T>(msg: impl Into<String>) -> Result<T, FmiError> {
    Err(FmiError::Invalid(msg.into()))
}

/// A failure of the model's initialisation as the FMI error it is: `Error` whatever the model
/// reported (a Discard of the start's solve included), with the model's reason.
fn init_error(e: ModelError) -> FmiError {
    match e {
        ModelError::Discard { message, .. } => FmiError::Invalid(format!("initialization failed: {message}")),
        ModelError::Error(m) => FmiError::Invalid(m),
    }
}

impl Instance {
    #[must_use]
    pub fn new(
        callbacks: fmi2CallbackFunctions,
        logging_on: bool,
        prepared: Arc<Prepared>,
        args: InstantiateArgs,
    ) -> Box<Instance> {
        let categories = prepared.desc.log_categories.iter().map(|(n, _)| *n).collect();
        let model = prepared.new_instance(&args);
        Box::new(Instance {
            magic: INSTANCE_MAGIC,
            log: Logger {
                callbacks,
                instance_name: CString::new(args.instance_name.replace('\0', " ")).unwrap_or_default(),
                logging_on,
                enabled: HashSet::new(),
                categories,
            },
            prepared,
            args,
            model,
            exp: Experiment::new(),
            string_buf: Vec::new(),
            states: HashSet::new(),
        })
    }

    #[must_use]
    pub fn guid(&self) -> &str {
        &self.prepared.guid
    }

    /// Check that `function` may be called in the current state.
    pub fn check_state(&self, function: &'static str, allowed: u16) -> Result<(), FmiError> {
        if allowed & (self.exp.state as u16) == 0 {
            return Err(FmiError::State {
                function,
                state: self.exp.state.name(),
            });
        }
        Ok(())
    }

    /// Log the outcome of a call and apply the FMI rule that an error moves the instance to
    /// the error state. Returns the status to hand to the host.
    pub fn finish(&mut self, function: &str, outcome: Outcome) -> fmi2Status {
        match outcome {
            Ok(s) => fmi2_status(s),
            Err(e) => {
                let status = e.status();
                self.log
                    .send(status, status.log_category(), &format!("{function}: {e}"));
                if status >= Status::Error {
                    self.exp.state = FmiState::Error;
                }
                fmi2_status(status)
            }
        }
    }

    /// Variable index of `vr` for the accessor family `ty`.
    fn var(&self, ty: BaseType, vr: u32) -> Result<usize, FmiError> {
        self.prepared
            .fmi2_variable(ty, vr)
            .ok_or(FmiError::UnknownVariable { ty: ty.fmi2_name(), vr })
    }

    fn def(&self, i: usize) -> &VarDef {
        &self.prepared.desc.variables[i]
    }

    /// May the variable be set in the current state? (FMI 2.0 section 4.2.4, notes on
    /// fmi2SetXXX per state.)
    fn check_settable(&self, v: &VarDef) -> Result<(), FmiError> {
        if v.variability == Variability::Constant {
            return err(format!("'{}' is a constant and cannot be set", v.name));
        }
        if !matches!(v.causality, Causality::Parameter | Causality::Input) {
            return err(format!(
                "'{}' has causality {} and cannot be set",
                v.name,
                v.causality.as_str()
            ));
        }
        let init = v.effective_initial();
        let ok = match self.exp.state {
            FmiState::Instantiated => {
                matches!(init, Some(Initial::Exact | Initial::Approx)) || v.causality == Causality::Input
            }
            FmiState::InitializationMode => init == Some(Initial::Exact) || v.causality == Causality::Input,
            FmiState::StepComplete => {
                v.causality == Causality::Input
                    || (v.causality == Causality::Parameter && v.variability == Variability::Tunable)
            }
            _ => false,
        };
        if !ok {
            return err(format!(
                "'{}' ({} {}) cannot be set in state '{}'",
                v.name,
                v.variability.as_str(),
                v.causality.as_str(),
                self.exp.state.name()
            ));
        }
        Ok(())
    }

    // ---- values ------------------------------------------------------------------------

    /// `fmi2Get{Real,Integer,Boolean,String}`: each value through `put`.
    pub fn get_values(
        &mut self,
        function: &'static str,
        ty: BaseType,
        vrs: &[u32],
        mut put: impl FnMut(usize, Value) -> Result<(), FmiError>,
    ) -> Outcome {
        self.check_state(function, mask::GET)?;
        for (k, vr) in vrs.iter().enumerate() {
            let i = self.var(ty, *vr)?;
            put(k, self.model.get(i)?)?;
        }
        Ok(Status::Ok)
    }

    /// `fmi2Set{Real,Integer,Boolean,String}`: `values[k]` to `vrs[k]`, each checked
    /// (state, causality, finiteness, range) before it reaches the model.
    pub fn set_values(
        &mut self,
        function: &'static str,
        ty: BaseType,
        vrs: &[u32],
        mut value: impl FnMut(usize) -> Result<Value, FmiError>,
    ) -> Outcome {
        self.check_state(function, mask::SET)?;
        for (k, vr) in vrs.iter().enumerate() {
            let i = self.var(ty, *vr)?;
            let v = self.def(i);
            self.check_settable(v)?;
            let x = value(k)?;
            check_range(v, &x)?;
            self.model.set(i, x)?;
        }
        Ok(Status::Ok)
    }

    /// `fmi2SetRealInputDerivatives`: the derivatives `values[k]` of order `orders[k]` of the
    /// real inputs `vrs[k]` (FMI 2.0 section 4.2.1: with respect to the start of the next
    /// communication step; order 0 is not allowed).
    pub fn set_input_derivatives(&mut self, vrs: &[u32], orders: &[i32], values: &[f64]) -> Outcome {
        let function = "fmi2SetRealInputDerivatives";
        self.check_state(function, mask::SET_INPUT_DERIVATIVES)?;
        if !self.prepared.desc.capabilities.can_interpolate_inputs {
            return Err(FmiError::Unsupported(
                "input derivatives are not supported (canInterpolateInputs=false)".into(),
            ));
        }
        for (k, vr) in vrs.iter().enumerate() {
            let i = self.var(BaseType::Real, *vr)?;
            let v = self.def(i);
            if v.causality != Causality::Input {
                return err(format!(
                    "'{}' has causality {}: derivatives can be set for real inputs only",
                    v.name,
                    v.causality.as_str()
                ));
            }
            if orders[k] < 1 {
                return err(format!(
                    "derivative order {} of '{}': the order must be at least 1 (0 is not allowed)",
                    orders[k], v.name
                ));
            }
            if !values[k].is_finite() {
                return err(format!("derivative {} of '{}' is not finite", values[k], v.name));
            }
            self.model.set_input_derivative(i, orders[k], values[k])?;
        }
        Ok(Status::Ok)
    }

    // ---- life cycle ----------------------------------------------------------------------

    pub fn setup_experiment(&mut self, tolerance: Option<f64>, start: f64, stop: Option<f64>) -> Outcome {
        self.check_state("fmi2SetupExperiment", mask::SETUP_EXPERIMENT)?;
        if !start.is_finite() {
            return err(format!("start time {start} is not finite"));
        }
        if let Some(t) = tolerance {
            if !(t.is_finite() && t > 0.0) {
                return err(format!("tolerance {t} must be positive and finite"));
            }
        }
        if let Some(s) = stop {
            if !(s.is_finite() && s >= start) {
                return err(format!(
                    "stop time {s} must be finite and not before the start time {start}"
                ));
            }
        }
        self.exp.start_time = start;
        self.exp.stop_time = stop;
        self.exp.tolerance = tolerance;
        self.exp.last_successful_time = start;
        Ok(Status::Ok)
    }

    pub fn enter_initialization(&mut self) -> Outcome {
        self.check_state("fmi2EnterInitializationMode", mask::ENTER_INIT)?;
        let (start, stop, tol) = (self.exp.start_time, self.exp.stop_time, self.exp.tolerance);
        let mut log = ModelLog(&self.log);
        self.model
            .enter_initialization(start, stop, tol, &mut log)
            .map_err(init_error)?;
        self.exp.state = FmiState::InitializationMode;
        Ok(Status::Ok)
    }

    pub fn exit_initialization(&mut self) -> Outcome {
        self.check_state("fmi2ExitInitializationMode", mask::EXIT_INIT)?;
        let mut log = ModelLog(&self.log);
        // An initialisation that fails leaves no consistent state to go on from: it is an
        // error, never a Discard (a singular or unreachable start would otherwise leave the
        // instance in Initialization Mode with nothing the master can do but free it).
        self.model.exit_initialization(&mut log).map_err(init_error)?;
        self.exp.state = FmiState::StepComplete;
        self.exp.last_successful_time = self.model.time();
        self.log.send(Status::Ok, "logEvents", "initialization complete");
        Ok(Status::Ok)
    }

    pub fn terminate(&mut self) -> Outcome {
        self.check_state("fmi2Terminate", mask::TERMINATE)?;
        self.exp.state = FmiState::Terminated;
        Ok(Status::Ok)
    }

    /// Back to the state right after instantiation: a new copy of the prototype.
    pub fn reset(&mut self) -> Outcome {
        self.check_state("fmi2Reset", mask::RESET)?;
        self.model = self.prepared.new_instance(&self.args);
        self.exp = Experiment::new();
        Ok(Status::Ok)
    }

    pub fn do_step(&mut self, t: f64, h: f64) -> Outcome {
        self.check_state("fmi2DoStep", mask::DO_STEP)?;
        if !t.is_finite() || !h.is_finite() {
            return err(format!("communication point {t} and step {h} must be finite"));
        }
        if h <= 0.0 {
            return err(format!("communication step size {h} must be positive"));
        }
        let now = self.model.time();
        // The master's clock and ours may differ by rounding only.
        let tol = 1e-9 * now.abs().max(h).max(1e-3);
        if (t - now).abs() > tol {
            return err(format!(
                "communication point {t} is not the current time {now} of the FMU"
            ));
        }
        if let Some(stop) = self.exp.stop_time {
            if t + h > stop + 1e-9 * stop.abs().max(h).max(1e-3) {
                return err(format!("step to {} would pass the stop time {stop}", t + h));
            }
        }
        let mut log = ModelLog(&self.log);
        match self.model.do_step(t, h, &mut log) {
            Ok(()) => {
                self.exp.last_successful_time = self.model.time();
                self.exp.last_step_status = FMI2_OK;
                Ok(Status::Ok)
            }
            Err(ModelError::Discard {
                message,
                last_successful_time,
            }) => {
                self.exp.state = FmiState::StepFailed;
                self.exp.last_successful_time = last_successful_time;
                self.exp.last_step_status = FMI2_DISCARD;
                Err(FmiError::Discard(message))
            }
            Err(ModelError::Error(m)) => Err(FmiError::Invalid(m)),
        }
    }

    // ---- FMU state -----------------------------------------------------------------------

    #[must_use]
    pub fn snapshot(&self) -> Box<Snapshot> {
        Box::new(Snapshot {
            magic: STATE_MAGIC,
            experiment: self.exp.clone(),
            model: self.model.clone_box(),
        })
    }

    pub fn restore(&mut self, s: &Snapshot) {
        self.exp = s.experiment.clone();
        self.model = s.model.clone_box();
    }

    #[must_use]
    pub fn serialize(&self, s: &Snapshot) -> Vec<u8> {
        let e = &s.experiment;
        let experiment = state_bytes::ExperimentBytes {
            state: e.state as u8,
            start_time: e.start_time,
            stop_time: e.stop_time,
            tolerance: e.tolerance,
            last_successful_time: e.last_successful_time,
            last_step_status: u64::from(e.last_step_status),
        };
        state_bytes::frame(self.guid(), &experiment.with_payload(&s.model.save_state()))
    }

    pub fn deserialize(&self, bytes: &[u8]) -> Result<Box<Snapshot>, FmiError> {
        let body = state_bytes::unframe(self.guid(), bytes).map_err(|e| FmiError::Invalid(e.to_string()))?;
        let (e, payload) = state_bytes::ExperimentBytes::read(body).map_err(|e| FmiError::Invalid(e.to_string()))?;
        let state = FmiState::from_u8(e.state)
            .ok_or_else(|| FmiError::invalid(format!("serialized FMU state has an invalid FMI state {}", e.state)))?;
        let status = fmi2Status::try_from(e.last_step_status)
            .ok()
            .filter(|s| *s <= FMI2_FATAL)
            .ok_or_else(|| FmiError::invalid("serialized FMU state has an invalid step status"))?;
        let mut model = self.model.clone_box();
        model.load_state(payload)?;
        let running = matches!(
            state,
            FmiState::StepComplete | FmiState::StepFailed | FmiState::StepCanceled | FmiState::Terminated
        );
        crate::fmi::access::check_restored(&self.prepared.desc, &mut *model, running, e.last_successful_time)?;
        Ok(Box::new(Snapshot {
            magic: STATE_MAGIC,
            experiment: Experiment {
                state,
                start_time: e.start_time,
                stop_time: e.stop_time,
                tolerance: e.tolerance,
                last_successful_time: e.last_successful_time,
                last_step_status: status,
            },
            model,
        }))
    }

    pub fn model_log(&self) -> impl LogSink + '_ {
        ModelLog(&self.log)
    }
}

/// Read a C string argument, refusing null and invalid UTF-8.
///
/// # Safety
/// `p` must be null or point to a NUL-terminated string that stays valid and unmodified for
/// the returned lifetime.
pub unsafe fn c_str<'a>(p: *const std::ffi::c_char, what: &'static str) -> Result<&'a str, FmiError> {
    if p.is_null() {
        return Err(FmiError::Null(what));
    }
    // SAFETY: non-null, and NUL-terminated and live by the caller's contract.
    unsafe { CStr::from_ptr(p) }
        .to_str()
        .map_err(|_| FmiError::invalid(format!("{what} is not valid UTF-8")))
}
