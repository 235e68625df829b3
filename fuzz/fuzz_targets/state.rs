//! The FMU state deserialiser through the exported functions: the input is deserialised as
//! it is (frame, checksum and all) and, framed with the right GUID and checksum, as the body
//! of a state (so that the fuzzer reaches the contents' validation behind the checksum). An
//! accepted state is set and stepped: every answer must be a status, never a crash or hang.
#![no_main]

use hydrogenerator::fmi::fmi2::types::*;
use hydrogenerator::fmi::{state_bytes, xml};
use hydrogenerator::fmu::exports::*;
use hydrogenerator::fmu::variables;
use libfuzzer_sys::fuzz_target;
use std::ffi::CString;
use std::ptr::{null, null_mut};
use std::sync::OnceLock;

struct Target {
    c: usize,
    /// The callbacks given at instantiation (kept reachable for the process).
    _cb: usize,
    guid: String,
    good: usize,
}

fn target() -> &'static Target {
    static T: OnceLock<Target> = OnceLock::new();
    T.get_or_init(|| {
        let guid = xml::guid(&variables::model_description());
        let g = CString::new(guid.clone()).unwrap();
        let name = CString::new("fuzz").unwrap();
        let cb = Box::new(fmi2CallbackFunctions {
            logger: None,
            allocate_memory: None,
            free_memory: None,
            step_finished: None,
            component_environment: null_mut(),
        });
        // SAFETY: valid strings and callbacks that live for the process.
        unsafe {
            let c = fmi2Instantiate(name.as_ptr(), FMI2_CO_SIMULATION, g.as_ptr(), null(), &*cb, 0, 0);
            assert!(!c.is_null());
            assert_eq!(fmi2SetupExperiment(c, 0, 0.0, 0.0, 0, 0.0), FMI2_OK);
            assert_eq!(fmi2EnterInitializationMode(c), FMI2_OK);
            assert_eq!(fmi2ExitInitializationMode(c), FMI2_OK);
            assert_eq!(fmi2DoStep(c, 0.0, 0.01, FMI2_TRUE), FMI2_OK);
            let mut good: fmi2FMUstate = null_mut();
            assert_eq!(fmi2GetFMUstate(c, &mut good), FMI2_OK);
            // HG_FUZZ_SEEDS=DIR: write the state (framed, and its body) as seeds
            if let Some(dir) = std::env::var_os("HG_FUZZ_SEEDS") {
                let mut n = 0usize;
                assert_eq!(fmi2SerializedFMUstateSize(c, good, &mut n), FMI2_OK);
                let mut buf = vec![0 as fmi2Byte; n];
                assert_eq!(fmi2SerializeFMUstate(c, good, buf.as_mut_ptr(), n), FMI2_OK);
                let bytes: Vec<u8> = buf.iter().map(|b| *b as u8).collect();
                let dir = std::path::PathBuf::from(dir);
                std::fs::write(dir.join("framed"), &bytes).unwrap();
                std::fs::write(dir.join("body"), state_bytes::unframe(&guid, &bytes).unwrap()).unwrap();
            }
            Target {
                c: c as usize,
                _cb: Box::into_raw(cb) as usize,
                guid,
                good: good as usize,
            }
        }
    })
}

fn try_state(bytes: &[u8]) {
    let t = target();
    let c = t.c as fmi2Component;
    let mut s: fmi2FMUstate = null_mut();
    // SAFETY: the instance is live, the buffer has `bytes.len()` bytes, `s` is writable.
    unsafe {
        if fmi2DeSerializeFMUstate(c, bytes.as_ptr().cast(), bytes.len(), &mut s) == FMI2_OK {
            if fmi2SetFMUstate(c, s) == FMI2_OK {
                let mut lst = 0.0;
                let _ = fmi2GetRealStatus(c, FMI2_LAST_SUCCESSFUL_TIME, &mut lst);
                let vr = 0u32;
                let mut x = 0.0;
                let _ = fmi2GetReal(c, &vr, 1, &mut x);
                // a short step from wherever the state says the instance is
                let mut time = 0.0;
                if fmi2GetRealStatus(c, FMI2_LAST_SUCCESSFUL_TIME, &mut time) == FMI2_OK {
                    let _ = fmi2DoStep(c, time, 1e-3, FMI2_TRUE);
                }
            }
            let _ = fmi2FreeFMUstate(c, &mut s);
        }
        // back to the good state (from the error state too)
        assert_eq!(fmi2SetFMUstate(c, t.good as fmi2FMUstate), FMI2_OK);
    }
}

fuzz_target!(|data: &[u8]| {
    try_state(data);
    try_state(&state_bytes::frame(&target().guid, data));
});
