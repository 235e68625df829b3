//! The partner FMUs (HydroTurbine, HydroGovernor) through the FMI 2.0 ABI: their steady start
//! belongs to the inputs present when Initialization Mode ends, whatever was read before.
//! libcosim reads outputs before it sets the inputs; a read-then-set sequence must give the
//! same start, bit for bit, as set-only (docs/electrical.md, "Partner FMUs: initialisation
//! order"). After Initialization Mode an input change acts on the outputs only.
// The unsafe blocks are calls of the exported C ABI with arguments the test owns; they are not
// annotated one by one.
#![allow(clippy::undocumented_unsafe_blocks)]

mod common;

use common::{callbacks, Log};
use hydrogenerator::fmi::fmi2::types::*;
use hydrogenerator::fmi::xml;
use hydrogenerator::fmu::block::description;
use hydrogenerator::fmu::exports::*;
use hydrogenerator::plant::governor::Governor;
use hydrogenerator::plant::turbine::Turbine;
use hydrogenerator::plant::Block;
use std::ffi::CString;

/// One instance of the FMU of block kind `B`, freed on drop.
struct BlockFmu {
    c: fmi2Component,
    vrs: Vec<(String, u32)>,
    log: Box<Log>,
    _cb: Box<fmi2CallbackFunctions>,
}

impl BlockFmu {
    fn new<B: Block>() -> Self {
        let d = description::<B>();
        let guid = CString::new(xml::guid(&d)).unwrap();
        let log = Box::new(Log::default());
        let cb = Box::new(callbacks(&log));
        let name = CString::new(d.model_identifier.clone()).unwrap();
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
        assert!(!c.is_null(), "{:?}", log.messages());
        let vrs = d
            .variables
            .iter()
            .filter(|v| v.type_name() == "Real")
            .map(|v| (v.name.clone(), v.value_reference))
            .collect();
        let f = BlockFmu { c, vrs, log, _cb: cb };
        assert_eq!(unsafe { fmi2SetupExperiment(f.c, 0, 0.0, 0.0, 0, 0.0) }, FMI2_OK);
        assert_eq!(unsafe { fmi2EnterInitializationMode(f.c) }, FMI2_OK);
        f
    }
    fn vr(&self, name: &str) -> u32 {
        self.vrs
            .iter()
            .find(|(n, _)| n == name)
            .unwrap_or_else(|| panic!("{name}"))
            .1
    }
    fn set(&self, name: &str, v: f64) {
        let r = self.vr(name);
        assert_eq!(
            unsafe { fmi2SetReal(self.c, &r, 1, &v) },
            FMI2_OK,
            "{:?}",
            self.log.messages()
        );
    }
    fn get(&self, name: &str) -> f64 {
        let r = self.vr(name);
        let mut v = f64::NAN;
        assert_eq!(
            unsafe { fmi2GetReal(self.c, &r, 1, &mut v) },
            FMI2_OK,
            "{:?}",
            self.log.messages()
        );
        v
    }
    fn exit(&self) {
        assert_eq!(
            unsafe { fmi2ExitInitializationMode(self.c) },
            FMI2_OK,
            "{:?}",
            self.log.messages()
        );
    }
    fn step(&self, t: f64, h: f64) {
        assert_eq!(
            unsafe { fmi2DoStep(self.c, t, h, 1) },
            FMI2_OK,
            "{:?}",
            self.log.messages()
        );
    }
}

impl Drop for BlockFmu {
    fn drop(&mut self) {
        unsafe { fmi2FreeInstance(self.c) };
    }
}

/// Run `f` after initialisation with `inputs`, either set-only or after reading every output
/// once at the declared start inputs (read-then-set, as libcosim does); then step 2 s and
/// return the outputs after Initialization Mode and at the end.
fn run<B: Block>(inputs: &[(&str, f64)], read_first: bool) -> (Vec<f64>, Vec<f64>) {
    let f = BlockFmu::new::<B>();
    let outs: Vec<&str> = B::info().outputs.iter().map(|s| s.name).collect();
    if read_first {
        for o in &outs {
            assert!(f.get(o).is_finite());
        }
    }
    for (k, v) in inputs {
        f.set(k, *v);
        if read_first {
            // a master iterating the connections reads again after each set
            let _ = f.get(outs[0]);
        }
    }
    f.exit();
    let start: Vec<f64> = outs.iter().map(|o| f.get(o)).collect();
    for k in 0..200 {
        f.step(k as f64 * 0.01, 0.01);
    }
    (start, outs.iter().map(|o| f.get(o)).collect())
}

#[test]
fn turbine_start_follows_the_inputs_set_after_a_read() {
    // 70 MW on the 100 MW turbine: gate g = q_nl + 0.7/A_t at unit head
    let t = Turbine::new(&hydrogenerator::params::ParamValues::defaults(Turbine::info().params)).unwrap();
    let g0 = t.q_nl + 0.7 / t.a_t;
    let inputs = [("gate", g0), ("speed", t.rated_speed)];
    let (set_only, end_set) = run::<Turbine>(&inputs, false);
    let (read_first, end_read) = run::<Turbine>(&inputs, true);
    assert_eq!(set_only, read_first, "start after Initialization Mode");
    assert_eq!(end_set, end_read, "2 s later");
    // and it is the 70 MW equilibrium (P_mech is output 1), steady over the 2 s
    assert!((set_only[1] - 70e6).abs() < 1e-6, "{}", set_only[1]);
    assert!((end_set[1] - 70e6).abs() < 1e-6, "{}", end_set[1]);
}

#[test]
fn governor_start_follows_the_inputs_set_after_a_read() {
    let g = Governor::new(&hydrogenerator::params::ParamValues::defaults(Governor::info().params)).unwrap();
    // speed 0.2 % high: the droop gives g = g_ref − 0.002/R
    let inputs = [("speed", g.rated_speed * 1.002), ("gate_ref", 0.7)];
    let (set_only, end_set) = run::<Governor>(&inputs, false);
    let (read_first, end_read) = run::<Governor>(&inputs, true);
    assert_eq!(set_only, read_first);
    assert_eq!(end_set, end_read);
    let want = 0.7 - 0.002 / g.r;
    assert!(
        (set_only[0] - want).abs() < 1e-12 && (end_set[0] - want).abs() < 1e-9,
        "{set_only:?} {end_set:?}"
    );
}

#[test]
fn after_initialization_an_input_change_is_not_a_new_start() {
    // a gate step in Step Mode acts through the water column: the head drops at once
    // (h = (q/g)²: the non-minimum-phase response), it is not a re-equilibrated start
    let t = Turbine::new(&hydrogenerator::params::ParamValues::defaults(Turbine::info().params)).unwrap();
    let f = BlockFmu::new::<Turbine>();
    f.set("gate", 0.7);
    f.set("speed", t.rated_speed);
    f.exit();
    let p0 = f.get("P_mech");
    f.set("gate", 0.75);
    let p1 = f.get("P_mech");
    assert!(p1 < p0, "power must first drop after opening the gate: {p0} -> {p1}");
    let head = f.get("head");
    assert!((head - (0.7f64 / 0.75).powi(2)).abs() < 1e-12, "{head}");
}
