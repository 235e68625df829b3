//! A communication step whose sub-step count exceeds `limits::MAX_SUBSTEPS_PER_STEP` is refused
//! with the reason before any work is done, by every FMU of the product and every machine
//! simulation (formerly `fmi2DoStep(0, 1e6)` without a stop time ran 10⁹ sub-steps, ≈ 4 h on
//! the default machine). "Before any work" is checked deterministically (the time and the
//! state stay, the run continues bit for bit as one that was never refused); the wall-clock
//! bound on the calls is only a hang detector (10 s, against the hours of the defect), not a
//! timing.
// The unsafe blocks are calls of the exported C ABI with arguments the test owns, or with
// deliberately invalid ones the FMU must refuse; they are not annotated one by one.
#![allow(clippy::undocumented_unsafe_blocks)]

mod common;

use common::*;
use hydrogenerator::fmi::fmi2::types::*;
use hydrogenerator::fmi::xml;
use hydrogenerator::fmu::exports::*;
use hydrogenerator::machine::{Machine, PRESETS};
use hydrogenerator::sim::{self, Inputs, SimError};
use std::ffi::CString;
use std::time::Instant;

/// A call that has not returned after this long [s] hangs.
const HANG: f64 = 10.0;

#[test]
fn do_step_of_a_million_seconds_without_stop_time_is_an_error_in_milliseconds() {
    let f = Fmu::new("huge");
    f.init(); // no stop time
    let t0 = Instant::now();
    let st = f.step(0.0, 1e6);
    let took = t0.elapsed().as_secs_f64();
    assert_eq!(st, FMI2_ERROR, "{:?}", f.log.messages());
    assert!(took < HANG, "the refusal took {took} s");
    let last = f.log.last();
    assert!(
        last.contains("1.0000e9 sub-steps")
            && last.contains("MAX_SUBSTEPS_PER_STEP")
            && last.contains("solver.max_step"),
        "{last}"
    );
    // the instance is still usable after a reset
    unsafe { assert_eq!(fmi2Reset(f.c), FMI2_OK) };
    f.init();
    assert_eq!(f.step(0.0, 0.01), FMI2_OK);
}

#[test]
fn the_plant_partner_fmus_refuse_it_too() {
    for (id, desc) in hydrogenerator::fmu::all_descriptions() {
        if id == "HydroGenerator" {
            continue;
        }
        let log = Box::new(Log::default());
        let cb = Box::new(callbacks(&log));
        let name = CString::new(format!("huge-{id}")).unwrap();
        let guid = CString::new(xml::guid(&desc)).unwrap();
        let c = unsafe {
            fmi2Instantiate(
                name.as_ptr(),
                FMI2_CO_SIMULATION,
                guid.as_ptr(),
                std::ptr::null(),
                &*cb,
                0,
                0,
            )
        };
        assert!(!c.is_null(), "{id}: {:?}", log.messages());
        unsafe {
            assert_eq!(fmi2SetupExperiment(c, 0, 0.0, 0.0, 0, 0.0), FMI2_OK);
            assert_eq!(fmi2EnterInitializationMode(c), FMI2_OK, "{id}");
            assert_eq!(fmi2ExitInitializationMode(c), FMI2_OK, "{id}");
            let t0 = Instant::now();
            let st = fmi2DoStep(c, 0.0, 1e6, 1);
            assert_eq!(st, FMI2_ERROR, "{id}: {:?}", log.messages());
            assert!(t0.elapsed().as_secs_f64() < HANG, "{id}: {:?}", t0.elapsed());
            assert!(log.last().contains("MAX_SUBSTEPS_PER_STEP"), "{id}: {}", log.last());
            fmi2FreeInstance(c);
        }
    }
}

#[test]
fn every_preset_refuses_before_any_work_and_steps_on_unchanged() {
    for (name, _) in PRESETS {
        let m = Machine::load(name, None).unwrap();
        let v = m.resolved_values();
        let inputs = Inputs::default();
        let mut a = sim::build(&m, &v).unwrap();
        a.initialize(0.0, &inputs).unwrap();
        let mut b = a.clone_box();
        let t0 = Instant::now();
        for h in [1e6, 1e300, f64::INFINITY, f64::NAN, 0.0, -1.0] {
            match a.step(h, &inputs) {
                Err(SimError::Input(_)) => {}
                other => panic!("{name}: step {h}: {other:?}"),
            }
        }
        assert!(
            t0.elapsed().as_secs_f64() < HANG,
            "{name}: refusals took {:?}",
            t0.elapsed()
        );
        assert_eq!(a.time(), 0.0, "{name}");
        // the refused steps changed nothing: both continue bit for bit alike
        a.step(0.01, &inputs).unwrap();
        b.step(0.01, &inputs).unwrap();
        let (oa, ob) = (a.outputs(), b.outputs());
        for o in sim::OUTPUTS {
            assert_eq!((o.get)(&oa).to_bits(), (o.get)(&ob).to_bits(), "{name}: {}", o.name);
        }
    }
}
