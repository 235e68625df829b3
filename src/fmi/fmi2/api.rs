//! Generic implementations of every FMI 2.0 co-simulation function.
//!
//! Each function validates its pointers, looks up the instance (refusing null and foreign
//! pointers), runs the operation under `catch_unwind` so that no panic crosses the C ABI,
//! and logs the reason of any non-OK status through the host's logger. The `extern "C"`
//! exports ([`export_fmi2!`](crate::export_fmi2)) call these with the product's
//! [`Registry`].
//!
//! # Safety (all `unsafe fn` here)
//! The caller passes the arguments it received from the host through the C ABI; they must
//! satisfy the pointer rules of the FMI 2.0 standard (section 2.1): a component is null or a
//! live pointer returned by `fmi2Instantiate`; an array argument is null only when its
//! count is 0 and otherwise points to that many readable (or, for outputs, writable)
//! elements; a string is null or NUL-terminated; an FMU state is null or one returned by
//! this instance. Null pointers, foreign components and foreign FMU states are detected and
//! refused with fmi2Error where that is possible (null always; components and states by
//! their magic cookie and the instance's table of states).

use super::instance::{c_str, mask, Instance, Snapshot, INSTANCE_MAGIC, STATE_MAGIC};
use super::types::{
    fmi2Boolean, fmi2Byte, fmi2CallbackFunctions, fmi2Component, fmi2FMUstate, fmi2Status, fmi2StatusKind, fmi2String,
    fmi2Type, FMI2_CO_SIMULATION, FMI2_DO_STEP_STATUS, FMI2_ERROR, FMI2_FALSE, FMI2_LAST_SUCCESSFUL_TIME,
    FMI2_PENDING_STATUS, FMI2_TERMINATED,
};
use crate::fmi::description::BaseType;
use crate::fmi::error::{panic_text, FmiError, Outcome, Status};
use crate::fmi::model::{InstantiateArgs, Value};
use crate::fmi::registry::Registry;
use crate::fmi::uri::file_uri_to_path;
use libc::size_t;
use std::ffi::CString;
use std::panic::{catch_unwind, AssertUnwindSafe};

/// Resolve `c` to an instance, or `None` for null, misaligned and foreign pointers.
///
/// # Safety
/// `c` must be null or a pointer returned by `fmi2Instantiate` (not freed), or at least
/// point to 8 readable bytes (the cookie is checked first).
unsafe fn instance<'a>(c: fmi2Component) -> Option<&'a mut Instance> {
    if c.is_null() || (c as usize) % std::mem::align_of::<Instance>() != 0 {
        return None;
    }
    // SAFETY: non-null and aligned; by the contract above it points to an `Instance` or to
    // at least the 8 bytes of the cookie, which is read before anything else.
    let inst = unsafe { &mut *c.cast::<Instance>() };
    (inst.magic == INSTANCE_MAGIC).then_some(inst)
}

/// Run `f` on the instance behind `c` and turn its outcome into a status.
///
/// # Safety
/// See [`instance`].
pub unsafe fn call(c: fmi2Component, function: &str, f: impl FnOnce(&mut Instance) -> Outcome) -> fmi2Status {
    // SAFETY: forwarded contract.
    let Some(inst) = (unsafe { instance(c) }) else {
        return FMI2_ERROR;
    };
    let inst_ptr: *mut Instance = inst;
    // SAFETY: `inst_ptr` is the live instance; the closure has the only reference for the call.
    let result = catch_unwind(AssertUnwindSafe(|| f(unsafe { &mut *inst_ptr })));
    let outcome = result.unwrap_or_else(|p| Err(FmiError::Internal(panic_text(&*p))));
    // SAFETY: as above; the first borrow has ended.
    catch_unwind(AssertUnwindSafe(|| unsafe { (*inst_ptr).finish(function, outcome) })).unwrap_or(FMI2_ERROR)
}

/// A slice from a C array, refusing null with a non-zero count.
///
/// # Safety
/// `p` is null or points to `n` initialised elements valid for `'a`.
unsafe fn slice<'a, T>(p: *const T, n: size_t, what: &'static str) -> Result<&'a [T], FmiError> {
    if n == 0 {
        return Ok(&[]);
    }
    if p.is_null() {
        return Err(FmiError::invalid(format!("{what} is a null pointer but nvr = {n}")));
    }
    // SAFETY: non-null with `n` elements by the contract.
    Ok(unsafe { std::slice::from_raw_parts(p, n) })
}

/// A mutable slice from a C array, refusing null with a non-zero count.
///
/// # Safety
/// `p` is null or points to `n` writable elements valid for `'a` and not aliased.
unsafe fn slice_mut<'a, T>(p: *mut T, n: size_t, what: &'static str) -> Result<&'a mut [T], FmiError> {
    if n == 0 {
        return Ok(&mut []);
    }
    if p.is_null() {
        return Err(FmiError::invalid(format!("{what} is a null pointer but nvr = {n}")));
    }
    // SAFETY: non-null with `n` writable elements by the contract.
    Ok(unsafe { std::slice::from_raw_parts_mut(p, n) })
}

#[must_use]
pub fn get_types_platform() -> fmi2String {
    c"default".as_ptr()
}

#[must_use]
pub fn get_version() -> fmi2String {
    c"2.0".as_ptr()
}

/// `fmi2Instantiate`: pick the model by GUID and create an instance.
///
/// # Safety
/// Pointer arguments must be null or valid for reading as the FMI standard defines them.
#[allow(clippy::too_many_arguments)]
pub unsafe fn instantiate(
    registry: &Registry,
    instance_name: fmi2String,
    fmu_type: fmi2Type,
    guid: fmi2String,
    resource_location: fmi2String,
    functions: *const fmi2CallbackFunctions,
    _visible: fmi2Boolean,
    logging_on: fmi2Boolean,
) -> fmi2Component {
    if functions.is_null() {
        return std::ptr::null_mut();
    }
    // SAFETY: non-null, and a valid `fmi2CallbackFunctions` by the contract (Copy).
    let callbacks = unsafe { *functions };
    let result = catch_unwind(AssertUnwindSafe(|| -> Result<Box<Instance>, (String, String)> {
        // SAFETY: null or NUL-terminated by the contract.
        let name = unsafe { c_str(instance_name, "instanceName") }
            .map_err(|e| ("?".to_string(), e.to_string()))?
            .to_string();
        let fail = |m: String| (name.clone(), m);
        if fmu_type != FMI2_CO_SIMULATION {
            return Err(fail(format!(
                "fmuType {fmu_type} is not supported: this FMU implements co-simulation only"
            )));
        }
        // SAFETY: as above.
        let guid = unsafe { c_str(guid, "fmuGUID") }.map_err(|e| fail(e.to_string()))?;
        let prepared = registry
            .by_guid(guid)
            .map_err(|e| fail(e.to_string()))?
            .ok_or_else(|| {
                fail(format!(
                "fmuGUID {guid} does not match this binary (modelDescription.xml and binary are from different builds)"
            ))
            })?;
        let resources = if resource_location.is_null() {
            None
        } else {
            // SAFETY: as above.
            let loc = unsafe { c_str(resource_location, "fmuResourceLocation") }.map_err(|e| fail(e.to_string()))?;
            Some(file_uri_to_path(loc).map_err(|e| fail(e.to_string()))?)
        };
        let args = InstantiateArgs {
            instance_name: name.clone(),
            resources,
        };
        Ok(Instance::new(callbacks, logging_on != 0, prepared, args))
    }));
    match result {
        Ok(Ok(inst)) => {
            inst.log.send(Status::Ok, "logEvents", "instantiated");
            Box::into_raw(inst).cast()
        }
        Ok(Err((name, msg))) => {
            report_without_instance(&callbacks, &name, &format!("fmi2Instantiate: {msg}"));
            std::ptr::null_mut()
        }
        Err(p) => {
            report_without_instance(
                &callbacks,
                "?",
                &format!("fmi2Instantiate: internal error: {}", panic_text(&*p)),
            );
            std::ptr::null_mut()
        }
    }
}

fn report_without_instance(cb: &fmi2CallbackFunctions, name: &str, msg: &str) {
    if let Some(logger) = cb.logger {
        let n = CString::new(name.replace('\0', " ")).unwrap_or_default();
        let m = CString::new(msg.replace('\0', " ")).unwrap_or_default();
        // SAFETY: the host's logger with its environment and NUL-terminated strings that live
        // for the call; constant "%s" format.
        unsafe {
            logger(
                cb.component_environment,
                n.as_ptr(),
                FMI2_ERROR,
                c"logStatusError".as_ptr(),
                c"%s".as_ptr(),
                m.as_ptr(),
            );
        }
    }
}

/// # Safety
/// `c` null or from `fmi2Instantiate` and not freed before.
pub unsafe fn free_instance(c: fmi2Component) {
    // SAFETY: forwarded contract.
    let Some(inst) = (unsafe { instance(c) }) else { return };
    let _ = catch_unwind(AssertUnwindSafe(|| {
        for s in inst.states.drain() {
            // SAFETY: every entry was produced by `Box::into_raw` of a `Snapshot` and is
            // removed from the table when freed, so it is freed exactly once.
            drop(unsafe { Box::from_raw(s as *mut Snapshot) });
        }
        inst.magic = 0;
        // SAFETY: `c` came from `Box::into_raw` in `instantiate`; the cookie is cleared so a
        // second free is refused.
        drop(unsafe { Box::from_raw(std::ptr::from_mut(inst)) });
    }));
}

/// # Safety
/// See the module documentation.
pub unsafe fn set_debug_logging(c: fmi2Component, on: fmi2Boolean, n: size_t, cats: *const fmi2String) -> fmi2Status {
    // SAFETY: forwarded contract.
    unsafe {
        call(c, "fmi2SetDebugLogging", |inst| {
            inst.check_state("fmi2SetDebugLogging", mask::SET_DEBUG_LOGGING)?;
            let cats = slice(cats, n, "categories")?;
            let mut enabled = std::collections::HashSet::new();
            for p in cats {
                let name = c_str(*p, "category")?;
                match inst.prepared.desc.log_categories.iter().position(|(c, _)| *c == name) {
                    Some(i) => {
                        enabled.insert(i);
                    }
                    None => return Err(FmiError::invalid(format!("unknown log category '{name}'"))),
                }
            }
            inst.log.logging_on = on != 0;
            inst.log.enabled = enabled;
            Ok(Status::Ok)
        })
    }
}

/// # Safety
/// See the module documentation.
pub unsafe fn setup_experiment(
    c: fmi2Component,
    tol_def: fmi2Boolean,
    tol: f64,
    start: f64,
    stop_def: fmi2Boolean,
    stop: f64,
) -> fmi2Status {
    // SAFETY: forwarded contract.
    unsafe {
        call(c, "fmi2SetupExperiment", |inst| {
            inst.setup_experiment((tol_def != 0).then_some(tol), start, (stop_def != 0).then_some(stop))
        })
    }
}

/// # Safety
/// See the module documentation.
pub unsafe fn enter_initialization_mode(c: fmi2Component) -> fmi2Status {
    // SAFETY: forwarded contract.
    unsafe { call(c, "fmi2EnterInitializationMode", Instance::enter_initialization) }
}

/// # Safety
/// See the module documentation.
pub unsafe fn exit_initialization_mode(c: fmi2Component) -> fmi2Status {
    // SAFETY: forwarded contract.
    unsafe { call(c, "fmi2ExitInitializationMode", Instance::exit_initialization) }
}

/// # Safety
/// See the module documentation.
pub unsafe fn terminate(c: fmi2Component) -> fmi2Status {
    // SAFETY: forwarded contract.
    unsafe { call(c, "fmi2Terminate", Instance::terminate) }
}

/// # Safety
/// See the module documentation.
pub unsafe fn reset(c: fmi2Component) -> fmi2Status {
    // SAFETY: forwarded contract.
    unsafe { call(c, "fmi2Reset", Instance::reset) }
}

fn type_mismatch(expected: BaseType, got: &Value) -> FmiError {
    FmiError::Internal(format!("model returned a {} for a {expected} variable", got.base()))
}

/// `fmi2GetReal`, `fmi2GetInteger`, `fmi2GetBoolean`: values of one accessor family.
///
/// # Safety
/// See the module documentation.
pub unsafe fn get_scalars<T>(
    c: fmi2Component,
    function: &'static str,
    ty: BaseType,
    vr: *const u32,
    n: size_t,
    out: *mut T,
    convert: impl Fn(Value) -> Option<T>,
) -> fmi2Status {
    // SAFETY: forwarded contract.
    unsafe {
        call(c, function, |i| {
            let vr = slice(vr, n, "vr")?;
            let out = slice_mut(out, n, "value")?;
            i.get_values(function, ty, vr, |k, v| {
                out[k] = convert(v.clone()).ok_or_else(|| type_mismatch(ty, &v))?;
                Ok(())
            })
        })
    }
}

/// # Safety
/// See the module documentation.
pub unsafe fn get_string(c: fmi2Component, vr: *const u32, n: size_t, v: *mut fmi2String) -> fmi2Status {
    // SAFETY: forwarded contract.
    unsafe {
        call(c, "fmi2GetString", |i| {
            let vr = slice(vr, n, "vr")?;
            let out = slice_mut(v, n, "value")?;
            let mut strings = Vec::with_capacity(n);
            i.get_values("fmi2GetString", BaseType::String, vr, |_, v| match v {
                Value::String(s) => {
                    strings.push(CString::new(s.replace('\0', " ")).unwrap_or_default());
                    Ok(())
                }
                other => Err(type_mismatch(BaseType::String, &other)),
            })?;
            i.string_buf = strings;
            for (o, s) in out.iter_mut().zip(&i.string_buf) {
                *o = s.as_ptr();
            }
            Ok(Status::Ok)
        })
    }
}

/// `fmi2SetReal`, `fmi2SetInteger`, `fmi2SetBoolean`.
///
/// # Safety
/// See the module documentation.
pub unsafe fn set_scalars<T: Copy>(
    c: fmi2Component,
    function: &'static str,
    ty: BaseType,
    vr: *const u32,
    n: size_t,
    values: *const T,
    convert: impl Fn(T) -> Value,
) -> fmi2Status {
    // SAFETY: forwarded contract.
    unsafe {
        call(c, function, |i| {
            let vr = slice(vr, n, "vr")?;
            let values = slice(values, n, "value")?;
            i.set_values(function, ty, vr, |k| Ok(convert(values[k])))
        })
    }
}

/// # Safety
/// See the module documentation.
pub unsafe fn set_string(c: fmi2Component, vr: *const u32, n: size_t, v: *const fmi2String) -> fmi2Status {
    // SAFETY: forwarded contract.
    unsafe {
        call(c, "fmi2SetString", |i| {
            let vr = slice(vr, n, "vr")?;
            let v = slice(v, n, "value")?;
            i.set_values("fmi2SetString", BaseType::String, vr, |k| {
                Ok(Value::String(c_str(v[k], "string value")?.to_string()))
            })
        })
    }
}

/// Validate an FMU-state pointer against the instance's own states.
///
/// # Safety
/// `s` is null or a pointer the instance's table may contain.
unsafe fn own_state<'a>(i: &Instance, s: fmi2FMUstate) -> Result<&'a mut Snapshot, FmiError> {
    if s.is_null() {
        return Err(FmiError::Null("FMUstate"));
    }
    if !i.states.contains(&(s as usize)) {
        return Err(FmiError::invalid(
            "FMUstate was not created by this instance (or was freed)",
        ));
    }
    // SAFETY: the pointer is in the instance's table, so it is a live `Box<Snapshot>`.
    let snap = unsafe { &mut *s.cast::<Snapshot>() };
    if snap.magic != STATE_MAGIC {
        return Err(FmiError::invalid("FMUstate is corrupted"));
    }
    Ok(snap)
}

/// Store `snap` into `*slot`: reuse the state already there (if ours) or allocate one.
///
/// # Safety
/// `slot` is non-null and writable.
unsafe fn put_state(i: &mut Instance, slot: *mut fmi2FMUstate, snap: Box<Snapshot>) -> Result<(), FmiError> {
    // SAFETY: non-null and writable by the contract.
    let existing = unsafe { *slot };
    if existing.is_null() {
        let p = Box::into_raw(snap);
        i.states.insert(p as usize);
        // SAFETY: as above.
        unsafe { *slot = p.cast() };
    } else {
        // SAFETY: checked against the instance's table.
        let old = unsafe { own_state(i, existing) }?;
        *old = *snap;
    }
    Ok(())
}

/// # Safety
/// See the module documentation.
pub unsafe fn get_fmu_state(c: fmi2Component, slot: *mut fmi2FMUstate) -> fmi2Status {
    // SAFETY: forwarded contract.
    unsafe {
        call(c, "fmi2GetFMUstate", |i| {
            i.check_state("fmi2GetFMUstate", mask::FMU_STATE)?;
            if slot.is_null() {
                return Err(FmiError::Null("FMUstate argument"));
            }
            let snap = i.snapshot();
            put_state(i, slot, snap)?;
            Ok(Status::Ok)
        })
    }
}

/// # Safety
/// See the module documentation.
pub unsafe fn set_fmu_state(c: fmi2Component, s: fmi2FMUstate) -> fmi2Status {
    // SAFETY: forwarded contract.
    unsafe {
        call(c, "fmi2SetFMUstate", |i| {
            i.check_state("fmi2SetFMUstate", mask::FMU_STATE)?;
            let snap = own_state(i, s)?;
            i.restore(snap);
            Ok(Status::Ok)
        })
    }
}

/// # Safety
/// See the module documentation.
pub unsafe fn free_fmu_state(c: fmi2Component, slot: *mut fmi2FMUstate) -> fmi2Status {
    // SAFETY: forwarded contract.
    unsafe {
        call(c, "fmi2FreeFMUstate", |i| {
            i.check_state("fmi2FreeFMUstate", mask::FMU_STATE)?;
            if slot.is_null() {
                return Err(FmiError::Null("FMUstate argument"));
            }
            if (*slot).is_null() {
                return Ok(Status::Ok);
            }
            own_state(i, *slot)?;
            i.states.remove(&(*slot as usize));
            drop(Box::from_raw((*slot).cast::<Snapshot>()));
            *slot = std::ptr::null_mut();
            Ok(Status::Ok)
        })
    }
}

/// # Safety
/// See the module documentation.
pub unsafe fn serialized_fmu_state_size(c: fmi2Component, s: fmi2FMUstate, size: *mut size_t) -> fmi2Status {
    // SAFETY: forwarded contract.
    unsafe {
        call(c, "fmi2SerializedFMUstateSize", |i| {
            i.check_state("fmi2SerializedFMUstateSize", mask::FMU_STATE)?;
            if size.is_null() {
                return Err(FmiError::Null("size argument"));
            }
            let snap = own_state(i, s)?;
            *size = i.serialize(snap).len();
            Ok(Status::Ok)
        })
    }
}

/// # Safety
/// See the module documentation.
pub unsafe fn serialize_fmu_state(c: fmi2Component, s: fmi2FMUstate, buf: *mut fmi2Byte, size: size_t) -> fmi2Status {
    // SAFETY: forwarded contract.
    unsafe {
        call(c, "fmi2SerializeFMUstate", |i| {
            i.check_state("fmi2SerializeFMUstate", mask::FMU_STATE)?;
            let snap = own_state(i, s)?;
            let bytes = i.serialize(snap);
            if size < bytes.len() {
                return Err(FmiError::invalid(format!(
                    "buffer of {size} bytes is too small for {} bytes",
                    bytes.len()
                )));
            }
            let out = slice_mut(buf.cast::<u8>(), bytes.len(), "serializedState")?;
            out.copy_from_slice(&bytes);
            Ok(Status::Ok)
        })
    }
}

/// # Safety
/// See the module documentation.
pub unsafe fn deserialize_fmu_state(
    c: fmi2Component,
    buf: *const fmi2Byte,
    size: size_t,
    slot: *mut fmi2FMUstate,
) -> fmi2Status {
    // SAFETY: forwarded contract.
    unsafe {
        call(c, "fmi2DeSerializeFMUstate", |i| {
            i.check_state("fmi2DeSerializeFMUstate", mask::FMU_STATE)?;
            if slot.is_null() {
                return Err(FmiError::Null("FMUstate argument"));
            }
            let bytes = slice(buf.cast::<u8>(), size, "serializedState")?;
            let snap = i.deserialize(bytes)?;
            put_state(i, slot, snap)?;
            Ok(Status::Ok)
        })
    }
}

/// A function whose capability flag says it is not provided: checks the state, then
/// refuses with the reason.
///
/// # Safety
/// See the module documentation.
pub unsafe fn not_provided(c: fmi2Component, function: &'static str, allowed: u16, why: &'static str) -> fmi2Status {
    // SAFETY: forwarded contract.
    unsafe {
        call(c, function, |i| {
            i.check_state(function, allowed)?;
            Err(FmiError::Unsupported(why.into()))
        })
    }
}

/// # Safety
/// See the module documentation.
pub unsafe fn get_directional_derivative(c: fmi2Component) -> fmi2Status {
    // SAFETY: forwarded contract.
    unsafe {
        not_provided(
            c,
            "fmi2GetDirectionalDerivative",
            mask::DIRECTIONAL_DERIVATIVE,
            "directional derivatives are not provided (providesDirectionalDerivative=false)",
        )
    }
}

/// `fmi2SetRealInputDerivatives`.
///
/// # Safety
/// See the module documentation.
pub unsafe fn set_real_input_derivatives(
    c: fmi2Component,
    vr: *const u32,
    n: size_t,
    order: *const i32,
    value: *const f64,
) -> fmi2Status {
    // SAFETY: forwarded contract.
    unsafe {
        call(c, "fmi2SetRealInputDerivatives", |i| {
            let vr = slice(vr, n, "vr")?;
            let order = slice(order, n, "order")?;
            let value = slice(value, n, "value")?;
            i.set_input_derivatives(vr, order, value)
        })
    }
}

/// # Safety
/// See the module documentation.
pub unsafe fn get_real_output_derivatives(c: fmi2Component) -> fmi2Status {
    // SAFETY: forwarded contract.
    unsafe {
        not_provided(
            c,
            "fmi2GetRealOutputDerivatives",
            mask::GET_OUTPUT_DERIVATIVES,
            "output derivatives are not provided (maxOutputDerivativeOrder=0)",
        )
    }
}

/// # Safety
/// See the module documentation.
pub unsafe fn do_step(c: fmi2Component, t: f64, h: f64) -> fmi2Status {
    // SAFETY: forwarded contract.
    unsafe { call(c, "fmi2DoStep", |i| i.do_step(t, h)) }
}

/// # Safety
/// See the module documentation.
pub unsafe fn cancel_step(c: fmi2Component) -> fmi2Status {
    // SAFETY: forwarded contract.
    unsafe {
        not_provided(
            c,
            "fmi2CancelStep",
            mask::CANCEL_STEP,
            "steps are synchronous; there is nothing to cancel",
        )
    }
}

/// `fmi2Get*Status`: check state and the output pointer, then `f`.
///
/// # Safety
/// See the module documentation.
unsafe fn status_query<T>(
    c: fmi2Component,
    function: &'static str,
    value: *mut T,
    f: impl FnOnce(&Instance, &mut T) -> Outcome,
) -> fmi2Status {
    // SAFETY: forwarded contract.
    unsafe {
        call(c, function, |i| {
            i.check_state(function, mask::GET_STATUS)?;
            if value.is_null() {
                return Err(FmiError::Null("value"));
            }
            f(i, &mut *value)
        })
    }
}

/// # Safety
/// See the module documentation.
pub unsafe fn get_status(c: fmi2Component, kind: fmi2StatusKind, value: *mut fmi2Status) -> fmi2Status {
    // SAFETY: forwarded contract.
    unsafe {
        status_query(c, "fmi2GetStatus", value, |i, v| match kind {
            FMI2_DO_STEP_STATUS => {
                *v = i.exp.last_step_status;
                Ok(Status::Ok)
            }
            _ => Err(FmiError::Discard(format!(
                "status kind {kind} is not available as fmi2Status"
            ))),
        })
    }
}

/// # Safety
/// See the module documentation.
pub unsafe fn get_real_status(c: fmi2Component, kind: fmi2StatusKind, value: *mut f64) -> fmi2Status {
    // SAFETY: forwarded contract.
    unsafe {
        status_query(c, "fmi2GetRealStatus", value, |i, v| match kind {
            FMI2_LAST_SUCCESSFUL_TIME => {
                *v = i.exp.last_successful_time;
                Ok(Status::Ok)
            }
            _ => Err(FmiError::Discard(format!(
                "status kind {kind} is not available as a Real"
            ))),
        })
    }
}

/// # Safety
/// See the module documentation.
pub unsafe fn get_integer_status(c: fmi2Component, kind: fmi2StatusKind, value: *mut i32) -> fmi2Status {
    // SAFETY: forwarded contract.
    unsafe {
        status_query(c, "fmi2GetIntegerStatus", value, |_, _| {
            Err(FmiError::Discard(format!(
                "status kind {kind} is not available as an Integer"
            )))
        })
    }
}

/// # Safety
/// See the module documentation.
pub unsafe fn get_boolean_status(c: fmi2Component, kind: fmi2StatusKind, value: *mut fmi2Boolean) -> fmi2Status {
    // SAFETY: forwarded contract.
    unsafe {
        status_query(c, "fmi2GetBooleanStatus", value, |_, v| match kind {
            FMI2_TERMINATED => {
                // The FMU never asks the master to end the simulation.
                *v = FMI2_FALSE;
                Ok(Status::Ok)
            }
            _ => Err(FmiError::Discard(format!(
                "status kind {kind} is not available as a Boolean"
            ))),
        })
    }
}

/// # Safety
/// See the module documentation.
pub unsafe fn get_string_status(c: fmi2Component, kind: fmi2StatusKind, value: *mut fmi2String) -> fmi2Status {
    // SAFETY: forwarded contract.
    unsafe {
        status_query(c, "fmi2GetStringStatus", value, |_, v| match kind {
            FMI2_PENDING_STATUS => {
                *v = c"".as_ptr();
                Err(FmiError::Discard("no asynchronous step is pending".into()))
            }
            _ => Err(FmiError::Discard(format!(
                "status kind {kind} is not available as a String"
            ))),
        })
    }
}
