//! Property-based FMI 2.0 co-simulation call sequences (proptest).
//!
//! A model of the FMI 2.0 state machine (FMI 2.0.4, section 4.2.4: the states instantiated,
//! initializationMode, stepComplete, stepFailed, terminated, error and the functions allowed
//! in each; section 2.1.5 on the variables that may be set per state by causality, variability
//! and initial) predicts the status of every call of a random sequence on two instances of
//! random FMUs of this library: wrong states, null and foreign instance pointers, null arrays
//! with `nvr` > 0, unknown value references and references of another type, NaN/±inf/1e300/
//! denormal values, zero/negative/huge steps, communication points that do not match, FMU
//! states of another instance (refused), serialized states carried to another instance of the
//! same FMU (accepted) or of another FMU (refused), functions this FMU does not provide.
//!
//! Checked for every call: the status is one the model allows (an error moves the model to
//! `error`, like the standard's state machine), every Error or Discard logs its reason through
//! the callback, the call returns within `CALL_BOUND` (a hang aborts the process with the
//! sequence so far; the bound is a hang detector, not a timing), `fmi2GetRealStatus` gives
//! the model's last successful time. A failure is shrunk by proptest to a minimal sequence.
//!
//! `HG_SEQUENCES` sets the number of sequences (default 10 000; e.g. 200 000 for a long run).
// The unsafe blocks are calls of the exported C ABI with arguments the test owns, or with
// deliberately invalid ones the FMU must refuse (within the pointer rules of `fmi::fmi2::api`).
#![allow(clippy::undocumented_unsafe_blocks)]

mod common;

use common::{callbacks, Log};
use hydrogenerator::fmi::description::{Causality, Initial, ModelDescription, Start, VarType, Variability};
use hydrogenerator::fmi::fmi2::types::*;
use hydrogenerator::fmi::xml;
use hydrogenerator::fmu::exports::*;
use proptest::prelude::*;
use proptest::test_runner::{Config, TestCaseError, TestRunner};
use std::ffi::{c_void, CString};
use std::ptr::{null, null_mut};
use std::sync::atomic::{AtomicU64, Ordering};
use std::sync::{Mutex, OnceLock};
use std::time::{Duration, Instant};

/// A call that has not returned after this long is a hang (the defects of issue 15 ran for
/// hours); the watchdog aborts the process and prints the sequence.
const CALL_BOUND: Duration = Duration::from_secs(10);

/// Status sets as bit masks.
const OK: u8 = 1 << FMI2_OK;
const DISCARD: u8 = 1 << FMI2_DISCARD;
const ERROR: u8 = 1 << FMI2_ERROR;

/// The states of the FMI 2.0 co-simulation state machine a synchronous FMU can be in.
#[derive(Clone, Copy, Debug, PartialEq)]
enum S {
    Instantiated,
    Init,
    StepComplete,
    StepFailed,
    Terminated,
    Error,
    Freed,
}

/// One FMU of the library, as a host sees it from its model description.
struct FmuInfo {
    name: String,
    guid: CString,
    desc: ModelDescription,
    /// The variables of the FMI 2.0 interface.
    vars: Vec<usize>,
}

fn fmus() -> &'static [FmuInfo] {
    static F: OnceLock<Vec<FmuInfo>> = OnceLock::new();
    F.get_or_init(|| {
        hydrogenerator::fmu::REGISTRY
            .factories()
            .iter()
            .map(|f| {
                let desc = f.description();
                let vars = (0..desc.variables.len())
                    .filter(|&i| desc.variables[i].in_fmi2())
                    .collect();
                FmuInfo {
                    name: desc.model_name.clone(),
                    guid: CString::new(xml::guid(&desc)).unwrap(),
                    desc,
                    vars,
                }
            })
            .collect()
    })
}

/// FMI 2.0 accessor families (value-reference spaces).
#[derive(Clone, Copy, Debug, PartialEq)]
enum Ty {
    Real,
    Integer,
    Boolean,
    String,
}

fn ty_of(t: &VarType) -> Ty {
    match t {
        VarType::Real { .. } => Ty::Real,
        VarType::Integer { .. } | VarType::Enumeration { .. } => Ty::Integer,
        VarType::Boolean => Ty::Boolean,
        VarType::String => Ty::String,
    }
}

/// Which variable a get/set names.
#[derive(Clone, Debug)]
enum Var {
    /// The k-th FMI 2.0 variable of the FMU (modulo their number), through its own family.
    Known(usize),
    /// The k-th variable's reference through the family `Ty` (refused unless that family has
    /// the same reference).
    Other(usize, Ty),
    /// A reference no variable has.
    Unknown(u32),
}

/// A value for a set call, interpreted for the variable's type and range.
#[derive(Clone, Copy, Debug)]
enum Val {
    Start,
    /// A fraction of the variable's range (inputs only; parameters keep their start so that
    /// initialisation stays quick).
    InRange(f64),
    Special(f64),
    Int(i32),
}

#[derive(Clone, Debug)]
enum Nvr {
    One,
    Zero,
    /// A huge count with null arrays.
    HugeNull,
}

#[derive(Clone, Debug)]
enum Op {
    SetupExperiment {
        tol: Option<f64>,
        start: f64,
        stop: Option<f64>,
    },
    EnterInit,
    ExitInit,
    Terminate,
    Reset,
    Get {
        var: Var,
        nvr: Nvr,
    },
    Set {
        var: Var,
        val: Val,
        nvr: Nvr,
    },
    DoStep {
        dt: f64,
        h: f64,
    },
    /// fmi2GetStatus / GetRealStatus / GetIntegerStatus / GetBooleanStatus / GetStringStatus.
    Status {
        func: u8,
        kind: fmi2StatusKind,
    },
    GetState {
        slot: usize,
    },
    /// Set the state held in `slot` of instance `owner`.
    SetState {
        owner: usize,
        slot: usize,
    },
    FreeState {
        owner: usize,
        slot: usize,
    },
    /// Serialize this instance's `slot` and deserialize it into instance `into` (its `slot`);
    /// `cut` bytes cut off the end (0: intact).
    Carry {
        slot: usize,
        into: usize,
        cut: usize,
    },
    /// Deserialize a few arbitrary bytes.
    Garbage {
        bytes: Vec<u8>,
    },
    SetDebugLogging {
        on: bool,
        cat: Option<bool>,
    },
    /// Functions the FMU does not provide (directional derivatives, output derivatives, cancel
    /// step), and input derivatives of a value reference no FMU has.
    NotProvided(u8),
    /// A call with a null or a foreign (readable, zeroed) instance pointer.
    BadInstance {
        foreign: bool,
        func: u8,
    },
    Free,
    Instantiate,
}

const STATE_SLOTS: usize = 2;

fn arb_f64() -> impl Strategy<Value = f64> {
    prop_oneof![
        Just(f64::NAN),
        Just(f64::INFINITY),
        Just(f64::NEG_INFINITY),
        Just(1e300),
        Just(-1e300),
        Just(5e-324),
        Just(0.0),
        Just(-0.0),
        Just(-1.0),
    ]
}

fn arb_var() -> impl Strategy<Value = Var> {
    prop_oneof![
        8 => any::<usize>().prop_map(Var::Known),
        1 => (any::<usize>(), prop_oneof![Just(Ty::Real), Just(Ty::Integer), Just(Ty::Boolean), Just(Ty::String)])
            .prop_map(|(k, t)| Var::Other(k, t)),
        1 => prop_oneof![Just(u32::MAX), Just(999_999u32), 10_000u32..20_000].prop_map(Var::Unknown),
    ]
}

fn arb_nvr() -> impl Strategy<Value = Nvr> {
    prop_oneof![18 => Just(Nvr::One), 1 => Just(Nvr::Zero), 1 => Just(Nvr::HugeNull)]
}

fn arb_op() -> impl Strategy<Value = Op> {
    let step = prop_oneof![
        6 => (Just(0.0), prop_oneof![Just(1e-3), Just(0.01), Just(0.02), Just(5e-324)]),
        1 => (Just(0.0), prop_oneof![Just(0.0), Just(-0.01), Just(f64::NAN), Just(f64::INFINITY), Just(1e6), Just(1e300)]),
        1 => (prop_oneof![Just(1.0), Just(-0.5), Just(f64::NAN), Just(1e300)], Just(0.01)),
    ];
    prop_oneof![
        3 => (
            prop_oneof![3 => Just(None), 1 => Just(Some(1e-6)), 1 => arb_f64().prop_map(Some)],
            prop_oneof![4 => Just(0.0), 2 => Just(1.5), 1 => Just(-3.0), 1 => arb_f64()],
            prop_oneof![3 => Just(None), 1 => Just(Some(10.0)), 1 => arb_f64().prop_map(Some)],
        )
            .prop_map(|(tol, start, stop)| Op::SetupExperiment {
                tol,
                start,
                stop: stop.map(|s| if s == 10.0 { start + 10.0 } else { s }),
            }),
        6 => Just(Op::EnterInit),
        6 => Just(Op::ExitInit),
        1 => Just(Op::Terminate),
        1 => Just(Op::Reset),
        10 => (arb_var(), arb_nvr()).prop_map(|(var, nvr)| Op::Get { var, nvr }),
        10 => (
            arb_var(),
            prop_oneof![
                3 => Just(Val::Start),
                3 => (0.0..=1.0f64).prop_map(Val::InRange),
                2 => arb_f64().prop_map(Val::Special),
                1 => prop_oneof![Just(i32::MIN), Just(i32::MAX), Just(-1), Just(2), Just(1000)].prop_map(Val::Int),
            ],
            arb_nvr()
        )
            .prop_map(|(var, val, nvr)| Op::Set { var, val, nvr }),
        20 => step.prop_map(|(dt, h)| Op::DoStep { dt, h }),
        3 => (0u8..5, prop_oneof![0u32..4, Just(u32::MAX), Just(99)]).prop_map(|(func, kind)| Op::Status { func, kind }),
        3 => (0..STATE_SLOTS).prop_map(|slot| Op::GetState { slot }),
        3 => (0..2usize, 0..STATE_SLOTS).prop_map(|(owner, slot)| Op::SetState { owner, slot }),
        2 => (0..2usize, 0..STATE_SLOTS).prop_map(|(owner, slot)| Op::FreeState { owner, slot }),
        2 => (0..STATE_SLOTS, 0..2usize, prop_oneof![4 => Just(0usize), 1 => 1usize..64])
            .prop_map(|(slot, into, cut)| Op::Carry { slot, into, cut }),
        1 => proptest::collection::vec(any::<u8>(), 0..64).prop_map(|bytes| Op::Garbage { bytes }),
        1 => (any::<bool>(), prop_oneof![Just(None), Just(Some(true)), Just(Some(false))])
            .prop_map(|(on, cat)| Op::SetDebugLogging { on, cat }),
        1 => (0u8..4).prop_map(Op::NotProvided),
        1 => (any::<bool>(), 0u8..4).prop_map(|(foreign, func)| Op::BadInstance { foreign, func }),
        1 => Just(Op::Free),
        1 => Just(Op::Instantiate),
    ]
}

/// A sequence: the FMUs of the two instances and the calls (instance, operation).
#[derive(Clone, Debug)]
struct Sequence {
    fmus: [usize; 2],
    /// Instances that first go the usual way to stepComplete (setup, enter and exit
    /// initialisation), so that most sequences test the running states.
    started: [bool; 2],
    calls: Vec<(usize, Op)>,
}

fn arb_sequence() -> impl Strategy<Value = Sequence> {
    let n = fmus().len();
    // the generator (index 0) half of the time, each partner otherwise
    let fmu = prop_oneof![3 => Just(0usize), 1 => 1..n];
    let started = prop_oneof![3 => Just(true), 1 => Just(false)];
    (
        [fmu.clone(), fmu],
        [started.clone(), started],
        proptest::collection::vec((prop_oneof![3 => Just(0usize), 1 => Just(1usize)], arb_op()), 1..32),
    )
        .prop_map(|(fmus, started, calls)| Sequence { fmus, started, calls })
}

/// The model's view of one FMU state (a snapshot).
#[derive(Clone, Copy, Debug)]
struct Snap {
    s: S,
    time: f64,
    lst: f64,
    stop: Option<f64>,
    inputs_changed: bool,
}

/// One instance: the C side and the model's prediction.
struct Inst {
    fmu: usize,
    c: fmi2Component,
    log: Box<Log>,
    cb: Box<fmi2CallbackFunctions>,
    s: S,
    /// The FMU's time (the start time after setup).
    time: f64,
    /// Last successful communication point.
    lst: f64,
    stop: Option<f64>,
    /// An input was set to a value other than its start: initialisation and steps may then
    /// fail for physical reasons (a closed gap), with fmi2Error / fmi2Discard and a reason.
    inputs_changed: bool,
    states: [fmi2FMUstate; STATE_SLOTS],
    snaps: [Option<Snap>; STATE_SLOTS],
}

impl Inst {
    fn new(fmu: usize) -> Inst {
        let log = Box::new(Log::default());
        let cb = Box::new(callbacks(&log));
        let mut i = Inst {
            fmu,
            c: null_mut(),
            log,
            cb,
            s: S::Freed,
            time: 0.0,
            lst: 0.0,
            stop: None,
            inputs_changed: false,
            states: [null_mut(); STATE_SLOTS],
            snaps: [None; STATE_SLOTS],
        };
        i.instantiate();
        i
    }

    fn instantiate(&mut self) {
        let name = CString::new("seq").unwrap();
        let info = &fmus()[self.fmu];
        self.c = unsafe {
            fmi2Instantiate(
                name.as_ptr(),
                FMI2_CO_SIMULATION,
                info.guid.as_ptr(),
                null(),
                &*self.cb,
                0,
                0,
            )
        };
        assert!(!self.c.is_null(), "{}: {:?}", info.name, self.log.messages());
        self.s = S::Instantiated;
        self.time = 0.0;
        self.lst = 0.0;
        self.stop = None;
        self.inputs_changed = false;
        self.states = [null_mut(); STATE_SLOTS];
        self.snaps = [None; STATE_SLOTS];
    }

    fn snap(&self) -> Snap {
        Snap {
            s: self.s,
            time: self.time,
            lst: self.lst,
            stop: self.stop,
            inputs_changed: self.inputs_changed,
        }
    }

    fn restore(&mut self, p: Snap) {
        self.s = p.s;
        self.time = p.time;
        self.lst = p.lst;
        self.stop = p.stop;
        self.inputs_changed = p.inputs_changed;
    }
}

impl Drop for Inst {
    fn drop(&mut self) {
        if self.s != S::Freed {
            unsafe { fmi2FreeInstance(self.c) };
        }
    }
}

/// What the model allows for a call: the statuses and the state after OK.
struct Expect {
    allowed: u8,
    /// State after an OK (or Warning) return; after Discard from a step: StepFailed; after
    /// Error: Error.
    next: S,
    /// A Discard of this call is a failed step (stepFailed); of any other call it changes
    /// nothing.
    step: bool,
}

fn only(allowed: u8, next: S) -> Expect {
    Expect {
        allowed,
        next,
        step: false,
    }
}

/// The watchdog: the start of the call in progress (ns since `EPOCH`, 0 = none) and its text.
static CALL_START: AtomicU64 = AtomicU64::new(0);
static CALL_TEXT: Mutex<String> = Mutex::new(String::new());
static EPOCH: OnceLock<Instant> = OnceLock::new();

fn watchdog() {
    static STARTED: OnceLock<()> = OnceLock::new();
    STARTED.get_or_init(|| {
        let epoch = *EPOCH.get_or_init(Instant::now);
        std::thread::spawn(move || loop {
            std::thread::sleep(Duration::from_millis(200));
            let t = CALL_START.load(Ordering::SeqCst);
            if t != 0 && epoch.elapsed().as_nanos() as u64 - t > CALL_BOUND.as_nanos() as u64 {
                let text = CALL_TEXT.lock().map(|s| s.clone()).unwrap_or_default();
                eprintln!("a call has not returned after {CALL_BOUND:?} (a hang): {text}");
                std::process::abort();
            }
        });
    });
}

/// Run `f` under the per-call bound.
fn timed<T>(what: &dyn Fn() -> String, f: impl FnOnce() -> T) -> Result<T, TestCaseError> {
    let epoch = *EPOCH.get_or_init(Instant::now);
    if let Ok(mut t) = CALL_TEXT.lock() {
        *t = what();
    }
    let t0 = Instant::now();
    CALL_START.store((epoch.elapsed().as_nanos() as u64).max(1), Ordering::SeqCst);
    let r = f();
    CALL_START.store(0, Ordering::SeqCst);
    let took = t0.elapsed();
    prop_assert!(took < CALL_BOUND, "{} took {took:?}", what());
    Ok(r)
}

fn var_of(info: &FmuInfo, k: usize) -> usize {
    info.vars[k % info.vars.len()]
}

/// Resolve a `Var` to (family, value reference, the variable if the family has it).
fn resolve(info: &FmuInfo, var: &Var) -> (Ty, u32, Option<usize>) {
    let find = |ty: Ty, vr: u32| {
        info.vars
            .iter()
            .copied()
            .find(|&i| ty_of(&info.desc.variables[i].ty) == ty && info.desc.variables[i].value_reference == vr)
    };
    match var {
        Var::Known(k) => {
            let i = var_of(info, *k);
            let v = &info.desc.variables[i];
            (ty_of(&v.ty), v.value_reference, Some(i))
        }
        Var::Other(k, ty) => {
            let vr = info.desc.variables[var_of(info, *k)].value_reference;
            (*ty, vr, find(*ty, vr))
        }
        Var::Unknown(vr) => (Ty::Real, *vr, find(Ty::Real, *vr)),
    }
}

/// May variable `i` be set in state `s` (FMI 2.0 section 4.2.4, the fmi2SetXXX rows)?
fn settable(info: &FmuInfo, i: usize, s: S) -> bool {
    let v = &info.desc.variables[i];
    let input = v.causality == Causality::Input;
    if v.variability == Variability::Constant || !(input || v.causality == Causality::Parameter) {
        return false;
    }
    let init = v.effective_initial();
    match s {
        S::Instantiated => input || matches!(init, Some(Initial::Exact | Initial::Approx)),
        S::Init => input || init == Some(Initial::Exact),
        S::StepComplete => input || v.variability == Variability::Tunable,
        _ => false,
    }
}

/// The value to set for variable `i`, as (real, int, bool, string) and whether it is valid
/// (within the variable's declared range, finite) and whether it differs from the start.
struct SetValue {
    real: f64,
    int: i32,
    boolean: fmi2Boolean,
    string: CString,
    valid: bool,
    changed: bool,
}

fn set_value(info: &FmuInfo, i: usize, ty: Ty, val: Val) -> SetValue {
    let v = &info.desc.variables[i];
    let input = v.causality == Causality::Input;
    let mut out = SetValue {
        real: 0.0,
        int: 0,
        boolean: FMI2_FALSE,
        string: CString::new("").unwrap(),
        valid: true,
        changed: false,
    };
    // the variable through its own family; `ty` differs only for a reference of another
    // family, which is refused before the value is looked at
    match (&v.ty, ty) {
        (VarType::Real { min, max, .. }, Ty::Real) => {
            let start = match v.start {
                Some(Start::Real(x)) => x,
                _ => 0.0,
            };
            let (lo, hi) = (min.unwrap_or(f64::MIN), max.unwrap_or(f64::MAX));
            out.real = match val {
                Val::Start => start,
                Val::InRange(f) if input && lo > -1e12 && hi < 1e12 => lo + f * (hi - lo),
                Val::InRange(_) => start,
                Val::Special(x) => x,
                Val::Int(k) => f64::from(k),
            };
            out.valid = out.real.is_finite() && out.real >= lo && out.real <= hi;
            // a parameter changed to a valid value other than its start could make the
            // initialisation slow (finer meshes): only the start and invalid values are set
            if !input && out.valid && out.real.to_bits() != start.to_bits() {
                out.real = start;
            }
            out.changed = out.real.to_bits() != start.to_bits();
        }
        (VarType::Integer { min, max } | VarType::Enumeration { min, max, .. }, Ty::Integer) => {
            let start = match v.start {
                Some(Start::Integer(x)) => x,
                _ => 0,
            };
            out.int = match val {
                Val::Int(k) => k,
                _ => start,
            };
            out.valid = min.is_none_or(|m| out.int >= m) && max.is_none_or(|m| out.int <= m);
            if !input && out.valid {
                out.int = start;
            }
            out.changed = out.int != start;
        }
        (VarType::Boolean, Ty::Boolean) => {
            let start = matches!(v.start, Some(Start::Boolean(true)));
            out.boolean = match val {
                Val::Int(k) if input => i32::from(k % 2 != 0),
                _ => i32::from(start),
            };
            out.changed = (out.boolean != 0) != start;
        }
        (VarType::String, Ty::String) => {
            let start = match &v.start {
                Some(Start::String(s)) => s.clone(),
                _ => String::new(),
            };
            let (s, valid) = match val {
                Val::Start => (start, true),
                // a name that is no machine (nor a file)
                _ => ("no-such-machine-×".to_owned(), false),
            };
            out.string = CString::new(s).unwrap();
            out.valid = valid;
        }
        _ => {}
    }
    out
}

/// Predict and perform one call; check its status.
fn call(insts: &mut [Inst; 2], k: usize, op: &Op, foreign: *mut c_void) -> Result<(), TestCaseError> {
    let info = &fmus()[insts[k].fmu];
    let me = &insts[k];
    if me.s == S::Freed && !matches!(op, Op::Instantiate | Op::BadInstance { .. }) {
        return Ok(());
    }
    let c = me.c;
    let s = me.s;
    let alive = s != S::Freed;
    let in_states = |ok: &[S]| ok.contains(&s);
    let wrong = || only(ERROR, S::Error);
    let text = || format!("instance {k} ({}) in {s:?}: {op:?}", info.name);
    let n_before = me.log.messages().len();
    // physical failures possible once an input was changed
    let physical = me.inputs_changed;
    let mut expect;
    let status: fmi2Status;
    match op {
        Op::SetupExperiment { tol, start, stop } => {
            let valid = start.is_finite()
                && tol.is_none_or(|t| t.is_finite() && t > 0.0)
                && stop.is_none_or(|e| e.is_finite() && e >= *start);
            expect = if s != S::Instantiated || !valid {
                wrong()
            } else {
                only(OK, S::Instantiated)
            };
            status = timed(&text, || unsafe {
                fmi2SetupExperiment(
                    c,
                    i32::from(tol.is_some()),
                    tol.unwrap_or(0.0),
                    *start,
                    i32::from(stop.is_some()),
                    stop.unwrap_or(0.0),
                )
            })?;
            if status == FMI2_OK {
                insts[k].time = *start;
                insts[k].lst = *start;
                insts[k].stop = *stop;
            }
        }
        Op::EnterInit => {
            expect = if s == S::Instantiated {
                only(OK | if physical { ERROR } else { 0 }, S::Init)
            } else {
                wrong()
            };
            status = timed(&text, || unsafe { fmi2EnterInitializationMode(c) })?;
        }
        Op::ExitInit => {
            expect = if s == S::Init {
                only(OK | if physical { ERROR } else { 0 }, S::StepComplete)
            } else {
                wrong()
            };
            status = timed(&text, || unsafe { fmi2ExitInitializationMode(c) })?;
        }
        Op::Terminate => {
            expect = if in_states(&[S::StepComplete, S::StepFailed]) {
                only(OK, S::Terminated)
            } else {
                wrong()
            };
            status = timed(&text, || unsafe { fmi2Terminate(c) })?;
        }
        Op::Reset => {
            expect = only(OK, S::Instantiated);
            status = timed(&text, || unsafe { fmi2Reset(c) })?;
            if status == FMI2_OK {
                let i = &mut insts[k];
                (i.time, i.lst, i.stop, i.inputs_changed) = (0.0, 0.0, None, false);
            }
        }
        Op::Get { var, nvr } => {
            let (ty, vr, found) = resolve(info, var);
            let state_ok = in_states(&[S::Init, S::StepComplete, S::StepFailed, S::Terminated, S::Error]);
            expect = match (state_ok, nvr, found) {
                (false, _, _) => wrong(),
                (true, Nvr::Zero, _) => only(OK, s),
                (true, Nvr::HugeNull, _) => wrong(),
                (true, Nvr::One, None) => wrong(),
                (true, Nvr::One, Some(_)) => only(OK, s),
            };
            // in the error state values may be unavailable (an initialisation that failed)
            if s == S::Error {
                expect.allowed |= ERROR;
            }
            let (n, vrs) = match nvr {
                Nvr::One => (1, &vr as *const u32),
                Nvr::Zero => (0, &vr as *const u32),
                Nvr::HugeNull => (usize::MAX / 16, null()),
            };
            let huge = matches!(nvr, Nvr::HugeNull);
            status = timed(&text, || unsafe {
                match ty {
                    Ty::Real => {
                        let mut x = 0.0;
                        fmi2GetReal(c, vrs, n, if huge { null_mut() } else { &mut x })
                    }
                    Ty::Integer => {
                        let mut x = 0;
                        fmi2GetInteger(c, vrs, n, if huge { null_mut() } else { &mut x })
                    }
                    Ty::Boolean => {
                        let mut x = 0;
                        fmi2GetBoolean(c, vrs, n, if huge { null_mut() } else { &mut x })
                    }
                    Ty::String => {
                        let mut x: fmi2String = null();
                        fmi2GetString(c, vrs, n, if huge { null_mut() } else { &mut x })
                    }
                }
            })?;
        }
        Op::Set { var, val, nvr } => {
            let (ty, vr, found) = resolve(info, var);
            let state_ok = in_states(&[S::Instantiated, S::Init, S::StepComplete]);
            let value = found.map(|i| set_value(info, i, ty, *val));
            expect = match (state_ok, nvr, found) {
                (false, _, _) => wrong(),
                (true, Nvr::Zero, _) => only(OK, s),
                (true, Nvr::HugeNull, _) => wrong(),
                (true, Nvr::One, None) => wrong(),
                (true, Nvr::One, Some(i)) => {
                    if settable(info, i, s) && value.as_ref().is_some_and(|v| v.valid) {
                        only(OK, s)
                    } else {
                        wrong()
                    }
                }
            };
            let v = value.unwrap_or(SetValue {
                real: 0.0,
                int: 0,
                boolean: 0,
                string: CString::new("").unwrap(),
                valid: false,
                changed: false,
            });
            let (n, vrs) = match nvr {
                Nvr::One => (1, &vr as *const u32),
                Nvr::Zero => (0, &vr as *const u32),
                Nvr::HugeNull => (usize::MAX / 16, null()),
            };
            let huge = matches!(nvr, Nvr::HugeNull);
            let sp = v.string.as_ptr();
            status = timed(&text, || unsafe {
                match ty {
                    Ty::Real => fmi2SetReal(c, vrs, n, if huge { null() } else { &v.real }),
                    Ty::Integer => fmi2SetInteger(c, vrs, n, if huge { null() } else { &v.int }),
                    Ty::Boolean => fmi2SetBoolean(c, vrs, n, if huge { null() } else { &v.boolean }),
                    Ty::String => fmi2SetString(c, vrs, n, if huge { null() } else { &sp }),
                }
            })?;
            if status == FMI2_OK && matches!(nvr, Nvr::One) && v.changed {
                insts[k].inputs_changed = true;
            }
        }
        Op::DoStep { dt, h } => {
            let t = me.time + dt;
            let valid = t.is_finite()
                && h.is_finite()
                && *h > 0.0
                // the point the FMU receives is its own time (an offset below the time's
                // resolution, e.g. 1 s at t = 1e300, does not move it)
                && t == me.time
                // the sub-step bound: at most 1e5 sub-steps of the FMU's largest step
                && *h < 1.0
                && me.stop.is_none_or(|e| t + h <= e + 1e-9 * e.abs().max(*h).max(1e-3));
            expect = if s != S::StepComplete || !valid {
                wrong()
            } else {
                Expect {
                    step: true,
                    ..only(OK | DISCARD | if physical { ERROR } else { 0 }, S::StepComplete)
                }
            };
            status = timed(&text, || unsafe { fmi2DoStep(c, t, *h, FMI2_TRUE) })?;
            if status == FMI2_OK {
                insts[k].time = t + h;
                insts[k].lst = t + h;
            }
        }
        Op::Status { func, kind } => {
            let state_ok = in_states(&[S::StepComplete, S::StepFailed, S::Terminated]);
            let available = matches!(
                (func, *kind),
                (0, FMI2_DO_STEP_STATUS) | (1, FMI2_LAST_SUCCESSFUL_TIME) | (3, FMI2_TERMINATED)
            );
            expect = match (state_ok, available) {
                (false, _) => wrong(),
                (true, true) => only(OK, s),
                (true, false) => only(DISCARD, s),
            };
            let mut r = f64::NAN;
            status = timed(&text, || unsafe {
                match func {
                    0 => {
                        let mut x = 0;
                        fmi2GetStatus(c, *kind, &mut x)
                    }
                    1 => fmi2GetRealStatus(c, *kind, &mut r),
                    2 => {
                        let mut x = 0;
                        fmi2GetIntegerStatus(c, *kind, &mut x)
                    }
                    3 => {
                        let mut x = 0;
                        fmi2GetBooleanStatus(c, *kind, &mut x)
                    }
                    _ => {
                        let mut x: fmi2String = null();
                        fmi2GetStringStatus(c, *kind, &mut x)
                    }
                }
            })?;
            if status == FMI2_OK && *func == 1 {
                let lst = insts[k].lst;
                prop_assert!(
                    (r - lst).abs() <= 1e-12 * lst.abs().max(1.0),
                    "{}: last successful time {r}, the model says {lst}",
                    text()
                );
            }
        }
        Op::GetState { slot } => {
            expect = only(OK, s);
            let p = &mut insts[k].states[*slot] as *mut fmi2FMUstate;
            status = timed(&text, || unsafe { fmi2GetFMUstate(c, p) })?;
            if status == FMI2_OK {
                insts[k].snaps[*slot] = Some(insts[k].snap());
            }
        }
        Op::SetState { owner, slot } => {
            let p = insts[*owner].states[*slot];
            let snap = insts[*owner].snaps[*slot];
            expect = if *owner == k && snap.is_some() {
                only(OK, s)
            } else {
                wrong()
            };
            status = timed(&text, || unsafe { fmi2SetFMUstate(c, p) })?;
            if status == FMI2_OK {
                let sn = snap.unwrap();
                insts[k].restore(sn);
                expect.next = sn.s;
            }
        }
        Op::FreeState { owner, slot } => {
            let mine = *owner == k;
            let held = insts[*owner].snaps[*slot].is_some();
            // a null state is a no-op; a state of another instance is refused
            expect = if mine || !held { only(OK, s) } else { wrong() };
            let mut p = insts[*owner].states[*slot];
            status = timed(&text, || unsafe { fmi2FreeFMUstate(c, &mut p) })?;
            if status == FMI2_OK && mine {
                insts[k].states[*slot] = null_mut();
                insts[k].snaps[*slot] = None;
            }
        }
        Op::Carry { slot, into, cut } => {
            let p = me.states[*slot];
            let snap = me.snaps[*slot];
            let target = &insts[*into];
            let same_fmu = target.fmu == me.fmu;
            expect = if snap.is_some() { only(OK, s) } else { wrong() };
            let mut size = 0usize;
            status = timed(&text, || unsafe { fmi2SerializedFMUstateSize(c, p, &mut size) })?;
            check(insts, k, &expect, status, n_before, &text)?;
            if status != FMI2_OK {
                return Ok(());
            }
            let mut buf = vec![0 as fmi2Byte; size];
            let st = timed(&text, || unsafe { fmi2SerializeFMUstate(c, p, buf.as_mut_ptr(), size) })?;
            check(insts, k, &only(OK, s), st, n_before, &text)?;
            let target = &insts[*into];
            if target.s == S::Freed {
                return Ok(());
            }
            let keep = size.saturating_sub(*cut);
            let tc = target.c;
            let ts = target.s;
            let n_before = target.log.messages().len();
            let exp = if same_fmu && *cut == 0 {
                only(OK, ts)
            } else {
                only(ERROR, S::Error)
            };
            let slot_p = &mut insts[*into].states[*slot] as *mut fmi2FMUstate;
            let st = timed(&text, || unsafe {
                fmi2DeSerializeFMUstate(tc, buf.as_ptr(), keep, slot_p)
            })?;
            check(insts, *into, &exp, st, n_before, &text)?;
            if st == FMI2_OK {
                insts[*into].snaps[*slot] = snap;
            }
            return Ok(());
        }
        Op::Garbage { bytes } => {
            expect = wrong();
            let mut out: fmi2FMUstate = null_mut();
            status = timed(&text, || unsafe {
                fmi2DeSerializeFMUstate(c, bytes.as_ptr().cast(), bytes.len(), &mut out)
            })?;
            prop_assert!(out.is_null(), "{}: a state from garbage", text());
        }
        Op::SetDebugLogging { on, cat } => {
            let known = info.desc.log_categories.first().map(|(c, _)| CString::new(*c).unwrap());
            let unknown = CString::new("noSuchCategory").unwrap();
            let (n, cats): (usize, Vec<fmi2String>) = match cat {
                None => (0, vec![]),
                Some(true) => match &known {
                    Some(kc) => (1, vec![kc.as_ptr()]),
                    None => (0, vec![]),
                },
                Some(false) => (1, vec![unknown.as_ptr()]),
            };
            expect = if *cat == Some(false) { wrong() } else { only(OK, s) };
            status = timed(&text, || unsafe {
                fmi2SetDebugLogging(c, i32::from(*on), n, if n == 0 { null() } else { cats.as_ptr() })
            })?;
        }
        Op::NotProvided(f) => {
            const UNKNOWN_VR: u32 = 0x7fff_0000;
            expect = wrong();
            let vr = 0u32;
            let x = 0.0f64;
            let mut y = 0.0f64;
            let order = 1i32;
            status = timed(&text, || unsafe {
                match f {
                    0 => fmi2GetDirectionalDerivative(c, &vr, 1, &vr, 1, &x, &mut y),
                    // every FMU of the product interpolates its real inputs
                    // (canInterpolateInputs): here refused for a value reference none of them has
                    1 => fmi2SetRealInputDerivatives(c, &UNKNOWN_VR, 1, &order, &x),
                    2 => fmi2GetRealOutputDerivatives(c, &vr, 1, &order, &mut y),
                    _ => fmi2CancelStep(c),
                }
            })?;
        }
        Op::BadInstance { foreign: f, func } => {
            let p: fmi2Component = if *f { foreign } else { null_mut() };
            let st = timed(&text, || unsafe {
                match func {
                    0 => fmi2DoStep(p, 0.0, 0.01, FMI2_TRUE),
                    1 => {
                        let vr = 0u32;
                        let mut x = 0.0;
                        fmi2GetReal(p, &vr, 1, &mut x)
                    }
                    2 => fmi2ExitInitializationMode(p),
                    _ => {
                        let mut st: fmi2FMUstate = null_mut();
                        fmi2GetFMUstate(p, &mut st)
                    }
                }
            })?;
            prop_assert_eq!(st, FMI2_ERROR, "{}", text());
            // the live instances are not disturbed
            return Ok(());
        }
        Op::Free => {
            let i = &mut insts[k];
            timed(&text, || unsafe { fmi2FreeInstance(c) })?;
            i.s = S::Freed;
            i.states = [null_mut(); STATE_SLOTS];
            i.snaps = [None; STATE_SLOTS];
            return Ok(());
        }
        Op::Instantiate => {
            // a wrong GUID and a model-exchange request are refused (null), a fresh
            // co-simulation instance of the same FMU replaces a freed one
            let name = CString::new("x").unwrap();
            let bad = CString::new("{not-a-guid}").unwrap();
            let cb = &*insts[k].cb;
            let r = timed(&text, || unsafe {
                fmi2Instantiate(name.as_ptr(), FMI2_CO_SIMULATION, bad.as_ptr(), null(), cb, 0, 0)
            })?;
            prop_assert!(r.is_null(), "{}: instantiated with a wrong GUID", text());
            let r = timed(&text, || unsafe {
                fmi2Instantiate(name.as_ptr(), FMI2_MODEL_EXCHANGE, info.guid.as_ptr(), null(), cb, 0, 0)
            })?;
            prop_assert!(r.is_null(), "{}: model exchange instantiated", text());
            if !alive {
                insts[k].instantiate();
            }
            return Ok(());
        }
    }
    check(insts, k, &expect, status, n_before, &text)
}

/// Calls per (function, status) over the run, to show that the sequences reach the states
/// that matter (and to require it).
static SEEN: Mutex<Vec<(String, fmi2Status, usize)>> = Mutex::new(Vec::new());

fn seen(op: &str, status: fmi2Status) {
    let mut v = SEEN.lock().unwrap();
    match v.iter_mut().find(|e| e.0 == op && e.1 == status) {
        Some(e) => e.2 += 1,
        None => v.push((op.to_owned(), status, 1)),
    }
}

fn count(op: &str, status: fmi2Status) -> usize {
    SEEN.lock()
        .unwrap()
        .iter()
        .filter(|e| e.0 == op && e.1 == status)
        .map(|e| e.2)
        .sum()
}

/// Compare `status` with `expect`, check the reason was logged, advance the model.
fn check(
    insts: &mut [Inst; 2],
    k: usize,
    expect: &Expect,
    status: fmi2Status,
    n_before: usize,
    text: &dyn Fn() -> String,
) -> Result<(), TestCaseError> {
    let name = text();
    seen(
        name.split(": ")
            .nth(1)
            .and_then(|o| o.split([' ', '(']).next())
            .unwrap_or(""),
        status,
    );
    let i = &mut insts[k];
    prop_assert!(
        (0..8).contains(&status) && expect.allowed & (1 << status) != 0,
        "{}: status {status}, the model allows {:#05b}; log: {:?}",
        text(),
        expect.allowed,
        i.log.messages().get(n_before..).unwrap_or_default()
    );
    if status >= FMI2_DISCARD {
        let m = i.log.messages();
        prop_assert!(
            m[n_before..].iter().any(|m| m.0 >= FMI2_DISCARD && !m.2.is_empty()),
            "{}: status {status} without a logged reason",
            text()
        );
    }
    i.s = match status {
        FMI2_OK | FMI2_WARNING => expect.next,
        FMI2_DISCARD if expect.step => S::StepFailed,
        FMI2_DISCARD => i.s,
        _ => S::Error,
    };
    Ok(())
}

fn run(seq: &Sequence) -> Result<(), TestCaseError> {
    let mut insts = [Inst::new(seq.fmus[0]), Inst::new(seq.fmus[1])];
    // a readable, aligned block of zeros standing for a pointer that is no instance
    let mut foreign = vec![0u64; 8192];
    let start = [
        Op::SetupExperiment {
            tol: None,
            start: 0.0,
            stop: None,
        },
        Op::EnterInit,
        Op::ExitInit,
    ];
    for k in (0..2).filter(|&k| seq.started[k]) {
        for op in &start {
            call(&mut insts, k, op, foreign.as_mut_ptr().cast())?;
        }
    }
    for (k, op) in &seq.calls {
        call(&mut insts, *k, op, foreign.as_mut_ptr().cast())?;
    }
    Ok(())
}

#[test]
fn random_fmi2_call_sequences_follow_the_state_machine() {
    watchdog();
    let cases: u32 = std::env::var("HG_SEQUENCES")
        .ok()
        .and_then(|s| s.parse().ok())
        .unwrap_or(10_000);
    let mut runner = TestRunner::new(Config {
        cases,
        failure_persistence: None,
        max_shrink_iters: 2048,
        ..Config::default()
    });
    let t0 = Instant::now();
    let calls = std::sync::atomic::AtomicUsize::new(0);
    let result = runner.run(&arb_sequence(), |seq| {
        calls.fetch_add(seq.calls.len(), Ordering::Relaxed);
        run(&seq)
    });
    if let Err(e) = result {
        panic!("{e}");
    }
    eprintln!(
        "{cases} FMI 2.0 call sequences ({} calls, shrinking included) in {:.1?}",
        calls.load(Ordering::Relaxed),
        t0.elapsed()
    );
    let mut v = SEEN.lock().unwrap().clone();
    v.sort();
    eprintln!("calls by function and status: {v:?}");
    // the sequences reach the running states: steps that succeed, states restored, states
    // carried to another instance, terminations
    if cases >= 1000 {
        // (with 10 000 sequences each of these is seen 300 times or more)
        let least = cases as usize / 100;
        for (op, st) in [
            ("DoStep", FMI2_OK),
            ("SetState", FMI2_OK),
            ("Carry", FMI2_OK),
            ("Terminate", FMI2_OK),
            ("Get", FMI2_OK),
        ] {
            assert!(count(op, st) >= least, "only {} {op} with status {st}", count(op, st));
        }
    }
}
