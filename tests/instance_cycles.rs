//! Memory kept per instantiate/free cycle, for every FMU of the library through FMI 2.0 and
//! FMI 3.0: 10 000 cycles (instantiate, set up, initialise, one step, free) after 200 warm-up
//! cycles, with the resident set and the heap in use (glibc `mallinfo2`: the bytes held in
//! malloc'd blocks, exact, not rounded to pages) read before and after. The bound: at most
//! 1 kB per cycle (a leak of one small allocation per cycle shows in the heap figure).
// The unsafe blocks are calls of the exported C ABI with arguments the test owns.
#![allow(clippy::undocumented_unsafe_blocks)]

mod common;

use common::{callbacks, Log};
use hydrogenerator::fmi::fmi2::types::*;
use hydrogenerator::fmi::fmi3::types::*;
use hydrogenerator::fmi::{fmi3, xml};
use hydrogenerator::fmu::exports::*;
use std::ffi::CString;
use std::ptr::null;

const CYCLES: usize = 10_000;
const WARMUP: usize = 200;

fn rss() -> usize {
    let s = std::fs::read_to_string("/proc/self/statm").unwrap_or_default();
    s.split_whitespace()
        .nth(1)
        .and_then(|p| p.parse::<usize>().ok())
        .unwrap_or(0)
        * 4096
}

fn heap() -> usize {
    // SAFETY: mallinfo2 only reads the allocator's counters.
    unsafe { libc::mallinfo2().uordblks }
}

fn fmi2_cycle(guid: &CString, cb: &fmi2CallbackFunctions) {
    let name = CString::new("cycle").unwrap();
    unsafe {
        let c = fmi2Instantiate(name.as_ptr(), FMI2_CO_SIMULATION, guid.as_ptr(), null(), cb, 0, 0);
        assert!(!c.is_null());
        assert_eq!(fmi2SetupExperiment(c, 0, 0.0, 0.0, 0, 0.0), FMI2_OK);
        assert_eq!(fmi2EnterInitializationMode(c), FMI2_OK);
        assert_eq!(fmi2ExitInitializationMode(c), FMI2_OK);
        assert_eq!(fmi2DoStep(c, 0.0, 0.01, FMI2_TRUE), FMI2_OK);
        fmi2FreeInstance(c);
    }
}

fn fmi3_cycle(token: &CString) {
    let name = CString::new("cycle").unwrap();
    unsafe {
        let c = fmi3InstantiateCoSimulation(
            name.as_ptr(),
            token.as_ptr(),
            null(),
            false,
            false,
            false,
            false,
            null(),
            0,
            std::ptr::null_mut(),
            None,
            None,
        );
        assert!(!c.is_null());
        assert_eq!(fmi3EnterInitializationMode(c, false, 0.0, 0.0, false, 0.0), FMI3_OK);
        assert_eq!(fmi3ExitInitializationMode(c), FMI3_OK);
        let (mut event, mut term, mut early, mut last) = (false, false, false, 0.0);
        assert_eq!(
            fmi3DoStep(c, 0.0, 0.01, true, &mut event, &mut term, &mut early, &mut last),
            FMI3_OK
        );
        fmi3FreeInstance(c);
    }
}

/// (RSS growth, heap growth) per cycle over `CYCLES` cycles of `f`, after `WARMUP`.
fn per_cycle(mut f: impl FnMut()) -> (f64, f64) {
    for _ in 0..WARMUP {
        f();
    }
    let (r0, h0) = (rss(), heap());
    for _ in 0..CYCLES {
        f();
    }
    let (r1, h1) = (rss(), heap());
    (
        (r1 as f64 - r0 as f64) / CYCLES as f64,
        (h1 as f64 - h0 as f64) / CYCLES as f64,
    )
}

#[test]
fn instantiate_free_cycles_keep_no_memory() {
    let log = Box::new(Log::default());
    let cb = callbacks(&log);
    for factory in hydrogenerator::fmu::REGISTRY.factories() {
        let desc = factory.description();
        let guid = CString::new(xml::guid(&desc)).unwrap();
        let token = CString::new(fmi3::xml::instantiation_token(&desc)).unwrap();
        let t = std::time::Instant::now();
        let (r2, h2) = per_cycle(|| fmi2_cycle(&guid, &cb));
        let (r3, h3) = per_cycle(|| fmi3_cycle(&token));
        eprintln!(
            "{}: {CYCLES} instantiate/initialise/step/free cycles per interface: FMI 2.0 RSS {r2:+.1} B/cycle, heap {h2:+.2} B/cycle; FMI 3.0 RSS {r3:+.1} B/cycle, heap {h3:+.2} B/cycle ({:.1?})",
            desc.model_name,
            t.elapsed()
        );
        for (what, x) in [
            ("FMI 2.0 RSS", r2),
            ("FMI 2.0 heap", h2),
            ("FMI 3.0 RSS", r3),
            ("FMI 3.0 heap", h3),
        ] {
            assert!(x <= 1024.0, "{}: {what} grows by {x} bytes per cycle", desc.model_name);
        }
    }
    assert!(log.errors().is_empty(), "{:?}", log.errors());
}
