//! One FMI 3.0 co-simulation instance: the state machine with Configuration Mode, the
//! variable-access rules (scalars and arrays, structural parameters), logging.
//!
//! As in FMI 2.0, everything an instance owns lives in its [`Instance`]; the only shared data
//! is the immutable [`Prepared`] model, so instances are independent.

use super::types::{fmi3InstanceEnvironment, fmi3LogMessageCallback, fmi3Status};
use super::xml;
use crate::fmi::access::check_range;
use crate::fmi::description::{BaseType, Causality, Initial, VarDef, Variability};
use crate::fmi::error::{FmiError, Outcome, Status};
use crate::fmi::model::{FmuModel, InstantiateArgs, LogLevel, LogSink, ModelError, Value};
use crate::fmi::registry::Prepared;
use crate::fmi::state_bytes;
use std::collections::HashSet;
use std::ffi::CString;
use std::sync::Arc;

/// Cookies of instance and state allocations (distinct from the FMI 2.0 ones, so that an
/// FMI 2.0 component passed to an FMI 3.0 function is refused).
pub const INSTANCE_MAGIC: u64 = 0x4859_4452_4f33_494e; // "HYDRO3IN"
pub const STATE_MAGIC: u64 = 0x4859_4452_4f33_5354; // "HYDRO3ST"

/// States of the FMI 3.0 co-simulation state machine without event mode (standard, section
/// 4.2: Instantiated, Configuration Mode, Initialization Mode, Step Mode, Terminated, and
/// the error states).
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
#[repr(u8)]
pub enum State {
    Instantiated = 1,
    ConfigurationMode = 2,
    InitializationMode = 4,
    StepMode = 8,
    /// After a step returned `fmi3Discard`: the instance is consistent at the last
    /// successful time (get values and FMU states, terminate or reset).
    StepDiscarded = 16,
    Terminated = 32,
    Error = 64,
}

impl State {
    #[must_use]
    pub fn name(self) -> &'static str {
        match self {
            State::Instantiated => "Instantiated",
            State::ConfigurationMode => "Configuration Mode",
            State::InitializationMode => "Initialization Mode",
            State::StepMode => "Step Mode",
            State::StepDiscarded => "Step Discarded",
            State::Terminated => "Terminated",
            State::Error => "Error",
        }
    }
    fn from_u8(v: u8) -> Option<Self> {
        [
            State::Instantiated,
            State::ConfigurationMode,
            State::InitializationMode,
            State::StepMode,
            State::StepDiscarded,
            State::Terminated,
            State::Error,
        ]
        .into_iter()
        .find(|s| *s as u8 == v)
    }
}

/// Allowed states per function (bit masks of [`State`]).
pub mod mask {
    use super::State::{
        ConfigurationMode, Error, InitializationMode, Instantiated, StepDiscarded, StepMode, Terminated,
    };
    const fn m(s: super::State) -> u8 {
        s as u8
    }
    pub const ANY: u8 = m(Instantiated)
        | m(ConfigurationMode)
        | m(InitializationMode)
        | m(StepMode)
        | m(StepDiscarded)
        | m(Terminated)
        | m(Error);
    pub const ENTER_CONFIG: u8 = m(Instantiated);
    pub const EXIT_CONFIG: u8 = m(ConfigurationMode);
    pub const ENTER_INIT: u8 = m(Instantiated);
    pub const EXIT_INIT: u8 = m(InitializationMode);
    pub const TERMINATE: u8 = m(StepMode) | m(StepDiscarded);
    pub const GET: u8 =
        m(ConfigurationMode) | m(InitializationMode) | m(StepMode) | m(StepDiscarded) | m(Terminated) | m(Error);
    pub const SET: u8 = m(Instantiated) | m(ConfigurationMode) | m(InitializationMode) | m(StepMode);
    pub const FMU_STATE: u8 = ANY & !m(ConfigurationMode);
    pub const DO_STEP: u8 = m(StepMode);
    pub const DERIVATIVES: u8 = m(InitializationMode) | m(StepMode) | m(StepDiscarded) | m(Terminated) | m(Error);
}

/// `fmi3Status` of a [`Status`].
#[must_use]
pub fn fmi3_status(s: Status) -> fmi3Status {
    s as fmi3Status
}

/// Host callback and logging configuration of one instance.
pub struct Logger {
    callback: fmi3LogMessageCallback,
    environment: fmi3InstanceEnvironment,
    pub logging_on: bool,
    /// Enabled categories (indices into the description's log categories); empty = all.
    pub enabled: HashSet<usize>,
    categories: Vec<&'static str>,
}

impl Logger {
    /// A logger for the host's callback and environment.
    #[must_use]
    pub fn new(
        callback: fmi3LogMessageCallback,
        environment: fmi3InstanceEnvironment,
        logging_on: bool,
        categories: Vec<&'static str>,
    ) -> Self {
        Logger {
            callback,
            environment,
            logging_on,
            enabled: HashSet::new(),
            categories,
        }
    }

    fn category_enabled(&self, category: &str) -> bool {
        if self.enabled.is_empty() {
            return true;
        }
        self.categories
            .iter()
            .position(|c| *c == category)
            .is_some_and(|i| self.enabled.contains(&i) || self.enabled.contains(&(self.categories.len() - 1)))
    }

    /// Send one message. Errors and discards are always sent (they carry the reason of a
    /// failing call); other messages only with logging on and their category enabled.
    pub fn send(&self, status: Status, category: &'static str, message: &str) {
        if status < Status::Discard && !(self.logging_on && self.category_enabled(category)) {
            return;
        }
        let Some(cb) = self.callback else { return };
        let cat = CString::new(category).unwrap_or_default();
        let msg = CString::new(message.replace('\0', " ")).unwrap_or_default();
        // SAFETY: the host's callback with the environment it gave at instantiation and
        // NUL-terminated strings that live for the call (FMI 3.0 passes the message as is,
        // no format string).
        unsafe { cb(self.environment, fmi3_status(status), cat.as_ptr(), msg.as_ptr()) };
    }
}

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

/// Wrapper-level state that a snapshot restores together with the model.
#[derive(Clone, Debug, PartialEq)]
pub struct Experiment {
    pub state: State,
    pub start_time: f64,
    pub stop_time: Option<f64>,
    pub tolerance: Option<f64>,
    pub last_successful_time: f64,
}

impl Experiment {
    fn new() -> Self {
        Experiment {
            state: State::Instantiated,
            start_time: 0.0,
            stop_time: None,
            tolerance: None,
            last_successful_time: 0.0,
        }
    }
}

/// A stored FMU state (`fmi3FMUState` points to one of these).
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
    /// Strings returned by `fmi3GetString`, valid until the next call.
    pub string_buf: Vec<CString>,
    /// FMU states allocated by this instance.
    pub states: HashSet<usize>,
    /// Reused buffer of array values.
    array_buf: Vec<f64>,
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

/// Where the values of one value reference sit in the flat `values` array of a get/set.
pub enum Slot {
    /// The independent variable `time`.
    Time,
    /// A scalar variable (index).
    Scalar(usize),
    /// An array variable (index) with its current number of elements.
    Array(usize, usize),
}

impl Instance {
    #[must_use]
    pub fn new(log: Logger, prepared: Arc<Prepared>, args: InstantiateArgs) -> Box<Instance> {
        let model = prepared.new_instance(&args);
        Box::new(Instance {
            magic: INSTANCE_MAGIC,
            log,
            prepared,
            args,
            model,
            exp: Experiment::new(),
            string_buf: Vec::new(),
            states: HashSet::new(),
            array_buf: Vec::new(),
        })
    }

    #[must_use]
    pub fn token(&self) -> &str {
        &self.prepared.token
    }

    pub fn check_state(&self, function: &'static str, allowed: u8) -> Result<(), FmiError> {
        if allowed & (self.exp.state as u8) == 0 {
            return Err(FmiError::State {
                function,
                state: self.exp.state.name(),
            });
        }
        Ok(())
    }

    /// Log the outcome and apply the rule that an error moves the instance to the error
    /// state.
    pub fn finish(&mut self, function: &str, outcome: Outcome) -> fmi3Status {
        match outcome {
            Ok(s) => fmi3_status(s),
            Err(e) => {
                let status = e.status();
                self.log
                    .send(status, status.log_category(), &format!("{function}: {e}"));
                if status >= Status::Error {
                    self.exp.state = State::Error;
                }
                fmi3_status(status)
            }
        }
    }

    fn def(&self, i: usize) -> &VarDef {
        &self.prepared.desc.variables[i]
    }

    /// The variable behind `vr` for the accessor of FMI 3.0 type `ty_name` (e.g.
    /// "Float64", "UInt64"), with its current extent.
    pub fn slot(&mut self, ty_name: &'static str, vr: u32) -> Result<Slot, FmiError> {
        let unknown = FmiError::UnknownVariable { ty: ty_name, vr };
        if vr == xml::TIME_VR {
            return if ty_name == "Float64" {
                Ok(Slot::Time)
            } else {
                Err(unknown)
            };
        }
        let md = &self.prepared.desc;
        let i = xml::index_of_vr(md, vr).ok_or(unknown.clone())?;
        let accessor = match md.variables[i].base_type() {
            BaseType::Enumeration => "Int64",
            _ => xml::type_name(md, i),
        };
        if accessor != ty_name {
            return Err(unknown);
        }
        if md.variables[i].dimensions.is_empty() {
            Ok(Slot::Scalar(i))
        } else {
            let mut n = 1usize;
            for d in md.variables[i].dimensions.clone() {
                match self.model.get(d)? {
                    Value::Integer(k) => n = n.saturating_mul(usize::try_from(k).unwrap_or(0)),
                    other => {
                        return Err(FmiError::Internal(format!(
                            "dimension of '{}' is a {}",
                            self.def(i).name,
                            other.base()
                        )))
                    }
                }
            }
            Ok(Slot::Array(i, n))
        }
    }

    /// May variable `i` be set in the current state? (FMI 3.0 section 2.3.1: structural
    /// parameters in Configuration Mode only, other parameters with initial exact/approx in
    /// Instantiated, exact ones in Initialization Mode, inputs and tunable parameters in
    /// Step Mode.)
    fn check_settable(&self, i: usize) -> Result<(), FmiError> {
        let v = self.def(i);
        let structural = xml::is_structural(&self.prepared.desc, i);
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
            State::ConfigurationMode => structural,
            State::Instantiated => {
                !structural
                    && (matches!(init, Some(Initial::Exact | Initial::Approx)) || v.causality == Causality::Input)
            }
            State::InitializationMode => {
                !structural && (init == Some(Initial::Exact) || v.causality == Causality::Input)
            }
            State::StepMode => {
                v.causality == Causality::Input
                    || (v.causality == Causality::Parameter && v.variability == Variability::Tunable && !structural)
            }
            _ => false,
        };
        if !ok {
            let what = if structural {
                "structuralParameter".to_string()
            } else {
                format!("{} {}", v.variability.as_str(), v.causality.as_str())
            };
            let hint = if structural {
                " (structural parameters are set in Configuration Mode)"
            } else {
                ""
            };
            return err(format!(
                "'{}' ({what}) cannot be set in state '{}'{hint}",
                v.name,
                self.exp.state.name()
            ));
        }
        Ok(())
    }

    /// `fmi3Get<type>`: the values of `vrs` into `put` (flat index, value), `n_values` in
    /// total (arrays contribute their current extent).
    pub fn get_values(
        &mut self,
        function: &'static str,
        ty_name: &'static str,
        vrs: &[u32],
        n_values: usize,
        mut put: impl FnMut(usize, Value) -> Result<(), FmiError>,
    ) -> Outcome {
        self.check_state(function, mask::GET)?;
        let mut slots = Vec::with_capacity(vrs.len());
        let mut total = 0usize;
        for vr in vrs {
            let s = self.slot(ty_name, *vr)?;
            total = total.saturating_add(match s {
                Slot::Array(_, n) => n,
                _ => 1,
            });
            slots.push(s);
        }
        if total != n_values {
            return err(format!(
                "nValues = {n_values}, but the {} value references hold {total} values",
                vrs.len()
            ));
        }
        let mut k = 0;
        for s in slots {
            match s {
                Slot::Time => {
                    put(k, Value::Real(self.model.time()))?;
                    k += 1;
                }
                Slot::Scalar(i) => {
                    if self.exp.state == State::ConfigurationMode && self.def(i).causality != Causality::Parameter {
                        return err(format!(
                            "'{}' cannot be read in Configuration Mode (only parameters)",
                            self.def(i).name
                        ));
                    }
                    put(k, self.model.get(i)?)?;
                    k += 1;
                }
                Slot::Array(i, n) => {
                    if self.exp.state == State::ConfigurationMode {
                        return err(format!("'{}' cannot be read in Configuration Mode", self.def(i).name));
                    }
                    let mut buf = std::mem::take(&mut self.array_buf);
                    let r = self.model.get_array(i, &mut buf);
                    if let Err(e) = r {
                        self.array_buf = buf;
                        return Err(e.into());
                    }
                    if buf.len() != n {
                        self.array_buf = buf;
                        return Err(FmiError::Internal(format!(
                            "'{}' has {} elements, its dimensions give {n}",
                            self.def(i).name,
                            self.array_buf.len()
                        )));
                    }
                    for x in &buf {
                        put(k, Value::Real(*x))?;
                        k += 1;
                    }
                    self.array_buf = buf;
                }
            }
        }
        Ok(Status::Ok)
    }

    /// `fmi3Set<type>`: `value(k)` is the k-th of `n_values` flat values.
    pub fn set_values(
        &mut self,
        function: &'static str,
        ty_name: &'static str,
        vrs: &[u32],
        n_values: usize,
        mut value: impl FnMut(usize) -> Result<Value, FmiError>,
    ) -> Outcome {
        self.check_state(function, mask::SET)?;
        if vrs.len() != n_values {
            // Every settable variable of these FMUs is a scalar.
            let mut total = 0usize;
            for vr in vrs {
                total = total.saturating_add(match self.slot(ty_name, *vr)? {
                    Slot::Array(_, n) => n,
                    _ => 1,
                });
            }
            return err(format!(
                "nValues = {n_values}, but the {} value references hold {total} values",
                vrs.len()
            ));
        }
        for (k, vr) in vrs.iter().enumerate() {
            let i = match self.slot(ty_name, *vr)? {
                Slot::Time => return err("the independent variable 'time' cannot be set"),
                Slot::Scalar(i) | Slot::Array(i, _) => i,
            };
            self.check_settable(i)?;
            let x = value(k)?;
            check_range(self.def(i), &x)?;
            self.model.set(i, x)?;
        }
        Ok(Status::Ok)
    }

    // ---- life cycle ----------------------------------------------------------------------

    pub fn enter_configuration(&mut self) -> Outcome {
        self.check_state("fmi3EnterConfigurationMode", mask::ENTER_CONFIG)?;
        self.exp.state = State::ConfigurationMode;
        Ok(Status::Ok)
    }

    pub fn exit_configuration(&mut self) -> Outcome {
        self.check_state("fmi3ExitConfigurationMode", mask::EXIT_CONFIG)?;
        self.exp.state = State::Instantiated;
        Ok(Status::Ok)
    }

    pub fn enter_initialization(&mut self, tolerance: Option<f64>, start: f64, stop: Option<f64>) -> Outcome {
        self.check_state("fmi3EnterInitializationMode", mask::ENTER_INIT)?;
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
        let mut log = ModelLog(&self.log);
        self.model
            .enter_initialization(start, stop, tolerance, &mut log)
            .map_err(init_error)?;
        self.exp.start_time = start;
        self.exp.stop_time = stop;
        self.exp.tolerance = tolerance;
        self.exp.last_successful_time = start;
        self.exp.state = State::InitializationMode;
        Ok(Status::Ok)
    }

    pub fn exit_initialization(&mut self) -> Outcome {
        self.check_state("fmi3ExitInitializationMode", mask::EXIT_INIT)?;
        let mut log = ModelLog(&self.log);
        // An initialisation that fails leaves no consistent state to go on from: it is an
        // error, never a Discard (a singular or unreachable start would otherwise leave the
        // instance in Initialization Mode with nothing the master can do but free it).
        self.model.exit_initialization(&mut log).map_err(init_error)?;
        self.exp.state = State::StepMode;
        self.exp.last_successful_time = self.model.time();
        self.log.send(Status::Ok, "logEvents", "initialization complete");
        Ok(Status::Ok)
    }

    pub fn terminate(&mut self) -> Outcome {
        self.check_state("fmi3Terminate", mask::TERMINATE)?;
        self.exp.state = State::Terminated;
        Ok(Status::Ok)
    }

    pub fn reset(&mut self) -> Outcome {
        self.check_state("fmi3Reset", mask::ANY)?;
        self.model = self.prepared.new_instance(&self.args);
        self.exp = Experiment::new();
        Ok(Status::Ok)
    }

    /// `fmi3DoStep`; returns the status and the last successful time.
    pub fn do_step(&mut self, t: f64, h: f64) -> Outcome {
        self.check_state("fmi3DoStep", mask::DO_STEP)?;
        if !t.is_finite() || !h.is_finite() {
            return err(format!("communication point {t} and step {h} must be finite"));
        }
        if h <= 0.0 {
            return err(format!("communication step size {h} must be positive"));
        }
        let now = self.model.time();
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
                Ok(Status::Ok)
            }
            Err(ModelError::Discard {
                message,
                last_successful_time,
            }) => {
                self.exp.state = State::StepDiscarded;
                self.exp.last_successful_time = last_successful_time;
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

    /// The same model payload as FMI 2.0, framed with the instantiation token.
    #[must_use]
    pub fn serialize(&self, s: &Snapshot) -> Vec<u8> {
        let e = &s.experiment;
        let experiment = state_bytes::ExperimentBytes {
            state: e.state as u8,
            start_time: e.start_time,
            stop_time: e.stop_time,
            tolerance: e.tolerance,
            last_successful_time: e.last_successful_time,
            last_step_status: 0,
        };
        state_bytes::frame(self.token(), &experiment.with_payload(&s.model.save_state()))
    }

    pub fn deserialize(&self, bytes: &[u8]) -> Result<Box<Snapshot>, FmiError> {
        let body = state_bytes::unframe(self.token(), bytes).map_err(|e| FmiError::Invalid(e.to_string()))?;
        let (e, payload) = state_bytes::ExperimentBytes::read(body)
            .map_err(|e| FmiError::invalid(format!("serialized FMU state: {e}")))?;
        let state = State::from_u8(e.state)
            .ok_or_else(|| FmiError::invalid(format!("serialized FMU state has an invalid FMI state {}", e.state)))?;
        let mut model = self.model.clone_box();
        model.load_state(payload)?;
        let running = matches!(state, State::StepMode | State::StepDiscarded | State::Terminated);
        crate::fmi::access::check_restored(&self.prepared.desc, &mut *model, running, e.last_successful_time)?;
        Ok(Box::new(Snapshot {
            magic: STATE_MAGIC,
            experiment: Experiment {
                state,
                start_time: e.start_time,
                stop_time: e.stop_time,
                tolerance: e.tolerance,
                last_successful_time: e.last_successful_time,
            },
            model,
        }))
    }
}
