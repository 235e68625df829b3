//! FMI 2.0 ABI tests: the exported functions called directly, as a host calls them.
// The unsafe blocks are calls of the exported C ABI with arguments the test owns, or with
// deliberately invalid ones the FMU must refuse; they are not annotated one by one.
#![allow(clippy::undocumented_unsafe_blocks)]

mod common;

use common::*;
use hydrogenerator::fmi::fmi2::types::*;
use hydrogenerator::fmu::exports::*;
use std::ffi::CString;
use std::ptr::{null, null_mut};

#[test]
fn full_lifecycle_with_reset() {
    let f = Fmu::new("life");
    assert_eq!(
        unsafe { std::ffi::CStr::from_ptr(fmi2GetVersion()) }.to_str().unwrap(),
        "2.0"
    );
    assert_eq!(
        unsafe { std::ffi::CStr::from_ptr(fmi2GetTypesPlatform()) }
            .to_str()
            .unwrap(),
        "default"
    );
    assert_eq!(f.setup(0.0, Some(1.0)), FMI2_OK);
    assert_eq!(unsafe { fmi2EnterInitializationMode(f.c) }, FMI2_OK);
    // outputs are available in initialization mode
    assert!(f.get_real("shaft.x").abs() > 0.0);
    assert_eq!(unsafe { fmi2ExitInitializationMode(f.c) }, FMI2_OK);
    let a = trajectory(&f, 100, 0.01);
    assert_eq!(unsafe { fmi2Terminate(f.c) }, FMI2_OK);
    assert_eq!(unsafe { fmi2Reset(f.c) }, FMI2_OK);
    // after reset: instantiated again, same results
    f.init();
    let b = trajectory(&f, 100, 0.01);
    assert_eq!(a, b);
    assert!(f.log.errors().is_empty(), "{:?}", f.log.errors());
}

#[test]
fn illegal_call_orders_are_errors_with_reasons() {
    let f = Fmu::new("order");
    // step before initialization
    assert_eq!(f.step(0.0, 0.1), FMI2_ERROR);
    assert!(
        f.log.last().contains("must not be called in state 'instantiated'"),
        "{}",
        f.log.last()
    );
    // the FMU is now in the error state: only reset/free/getters
    assert_eq!(unsafe { fmi2EnterInitializationMode(f.c) }, FMI2_ERROR);
    assert_eq!(unsafe { fmi2Reset(f.c) }, FMI2_OK);
    // exit without enter
    assert_eq!(unsafe { fmi2ExitInitializationMode(f.c) }, FMI2_ERROR);
    assert_eq!(unsafe { fmi2Reset(f.c) }, FMI2_OK);
    // get before initialization mode
    let r = vr("shaft.x");
    let mut v = 0.0;
    assert_eq!(unsafe { fmi2GetReal(f.c, &r, 1, &mut v) }, FMI2_ERROR);
    assert_eq!(unsafe { fmi2Reset(f.c) }, FMI2_OK);
    // setup experiment twice is fine in instantiated, not after enter
    assert_eq!(f.setup(0.0, None), FMI2_OK);
    assert_eq!(unsafe { fmi2EnterInitializationMode(f.c) }, FMI2_OK);
    assert_eq!(f.setup(0.0, None), FMI2_ERROR);
    assert_eq!(unsafe { fmi2Reset(f.c) }, FMI2_OK);
    f.init();
    // fixed parameter after initialization
    assert_eq!(f.set_real("bearing.k_a", 1e8), FMI2_ERROR);
    assert!(
        f.log.last().contains("cannot be set in state 'step complete'"),
        "{}",
        f.log.last()
    );
    assert_eq!(unsafe { fmi2Reset(f.c) }, FMI2_OK);
    f.init();
    // outputs can never be set
    assert_eq!(f.set_real("shaft.x", 0.0), FMI2_ERROR);
    assert!(f.log.last().contains("causality output"));
    assert_eq!(unsafe { fmi2Reset(f.c) }, FMI2_OK);
    f.init();
    // inputs can be set while stepping
    assert_eq!(f.set_real("f_grid", 49.9), FMI2_OK);
    assert_eq!(f.step(0.0, 0.01), FMI2_OK);
    // terminate twice
    assert_eq!(unsafe { fmi2Terminate(f.c) }, FMI2_OK);
    assert_eq!(unsafe { fmi2Terminate(f.c) }, FMI2_ERROR);
    // the refused second terminate put the instance in the error state: reset recovers
    assert_eq!(unsafe { fmi2Reset(f.c) }, FMI2_OK);
}

#[test]
fn step_arguments_checked() {
    let f = Fmu::new("steps");
    assert_eq!(f.setup(0.0, Some(0.05)), FMI2_OK);
    unsafe {
        assert_eq!(fmi2EnterInitializationMode(f.c), FMI2_OK);
        assert_eq!(fmi2ExitInitializationMode(f.c), FMI2_OK);
    }
    let cases: [(f64, f64, &str); 5] = [
        (0.0, 0.0, "must be positive"),
        (0.0, -1e-3, "must be positive"),
        (0.01, 1e-3, "is not the current time"),
        (0.0, 0.06, "would pass the stop time"),
        (0.0, f64::NAN, "must be finite"),
    ];
    for (t, h, why) in cases {
        assert_eq!(f.step(t, h), FMI2_ERROR, "t={t} h={h}");
        assert!(f.log.last().contains(why), "{} lacks '{why}'", f.log.last());
        unsafe {
            assert_eq!(fmi2Reset(f.c), FMI2_OK);
        }
        assert_eq!(f.setup(0.0, Some(0.05)), FMI2_OK);
        unsafe {
            assert_eq!(fmi2EnterInitializationMode(f.c), FMI2_OK);
            assert_eq!(fmi2ExitInitializationMode(f.c), FMI2_OK);
        }
    }
    // a step that ends exactly on the stop time (with rounding) is accepted
    let mut t = 0.0;
    for _ in 0..5 {
        assert_eq!(f.step(t, 0.01), FMI2_OK);
        t += 0.01;
    }
    // steps from 1 µs to 10 s on a fresh instance
    let g = Fmu::new("range");
    g.init();
    let mut t = 0.0;
    for h in [1e-6, 1e-5, 1e-3, 0.1, 10.0] {
        assert_eq!(g.step(t, h), FMI2_OK);
        t += h;
    }
    assert!((g.last_successful_time() - t).abs() < 1e-12);
}

#[test]
fn bad_values_rejected_and_instance_recovers() {
    let f = Fmu::new("values");
    let bad: [(&str, f64, &str); 5] = [
        ("f_grid", f64::NAN, "not finite"),
        ("f_grid", f64::INFINITY, "not finite"),
        ("excitation", -1.0, "outside its range"),
        ("shaft.alpha", 1.5, "outside its range"),
        ("bearing.k_a", 0.0, "outside its range"),
    ];
    for (name, v, why) in bad {
        assert_eq!(f.set_real(name, v), FMI2_ERROR, "{name}={v}");
        assert!(
            f.log.last().contains(why) && f.log.last().contains(name),
            "{}",
            f.log.last()
        );
        unsafe { assert_eq!(fmi2Reset(f.c), FMI2_OK) };
    }
    assert_eq!(f.set_int("pole.count", 1), FMI2_ERROR);
    unsafe { assert_eq!(fmi2Reset(f.c), FMI2_OK) };
    assert_eq!(f.set_string("machine", "no_such_machine"), FMI2_ERROR);
    assert!(f.log.last().contains("no_such_machine"), "{}", f.log.last());
    unsafe { assert_eq!(fmi2Reset(f.c), FMI2_OK) };
    // inconsistent parameter set: caught at the end of initialization
    assert_eq!(f.set_real("stator.radius", 2.0), FMI2_OK);
    assert_eq!(f.setup(0.0, None), FMI2_OK);
    unsafe {
        assert_eq!(fmi2EnterInitializationMode(f.c), FMI2_OK);
        assert_eq!(fmi2ExitInitializationMode(f.c), FMI2_ERROR);
    }
    assert!(f.log.last().contains("no air gap"), "{}", f.log.last());
    unsafe { assert_eq!(fmi2Reset(f.c), FMI2_OK) };
    f.init();
    assert_eq!(f.step(0.0, 0.01), FMI2_OK);
}

#[test]
fn null_pointers_and_unknown_references() {
    let f = Fmu::new("nulls");
    f.init();
    let mut v = 0.0;
    let r = vr("shaft.x");
    unsafe {
        // nvr = 0 with null arrays is a no-op
        assert_eq!(fmi2GetReal(f.c, null(), 0, null_mut()), FMI2_OK);
        assert_eq!(fmi2SetReal(f.c, null(), 0, null()), FMI2_OK);
        // null with nvr > 0
        assert_eq!(fmi2GetReal(f.c, null(), 1, &mut v), FMI2_ERROR);
        fmi2Reset(f.c);
    }
    f.init();
    unsafe {
        assert_eq!(fmi2GetReal(f.c, &r, 1, null_mut()), FMI2_ERROR);
        fmi2Reset(f.c);
    }
    f.init();
    let bogus = 99_999u32;
    unsafe {
        assert_eq!(fmi2GetReal(f.c, &bogus, 1, &mut v), FMI2_ERROR);
    }
    assert!(f.log.last().contains("value reference 99999"));
    unsafe {
        fmi2Reset(f.c);
        // null component everywhere
        assert_eq!(fmi2DoStep(null_mut(), 0.0, 1.0, 0), FMI2_ERROR);
        assert_eq!(fmi2GetReal(null_mut(), &r, 1, &mut v), FMI2_ERROR);
        assert_eq!(fmi2Reset(null_mut()), FMI2_ERROR);
        fmi2FreeInstance(null_mut());
        // a pointer that is not an instance (an FMU state) is refused
        f.init();
        let mut s: fmi2FMUstate = null_mut();
        assert_eq!(fmi2GetFMUstate(f.c, &mut s), FMI2_OK);
        assert_eq!(fmi2DoStep(s, 0.0, 1.0, 0), FMI2_ERROR);
        // a state pointer that is not ours is refused
        let mut fake = [0u64; 16];
        assert_eq!(fmi2SetFMUstate(f.c, fake.as_mut_ptr() as fmi2FMUstate), FMI2_ERROR);
        fmi2Reset(f.c);
        // null callbacks or GUID: instantiation fails cleanly
        let n = CString::new("x").unwrap();
        assert!(fmi2Instantiate(n.as_ptr(), FMI2_CO_SIMULATION, guid().as_ptr(), null(), null(), 0, 0).is_null());
        let cb = callbacks(&f.log);
        assert!(fmi2Instantiate(n.as_ptr(), FMI2_CO_SIMULATION, null(), null(), &cb, 0, 0).is_null());
        assert!(fmi2Instantiate(null(), FMI2_CO_SIMULATION, guid().as_ptr(), null(), &cb, 0, 0).is_null());
        // model exchange is not supported
        assert!(fmi2Instantiate(n.as_ptr(), FMI2_MODEL_EXCHANGE, guid().as_ptr(), null(), &cb, 0, 0).is_null());
        assert!(f.log.last().contains("co-simulation only"));
        // an out-of-range enum value
        assert!(fmi2Instantiate(n.as_ptr(), 77, guid().as_ptr(), null(), &cb, 0, 0).is_null());
    }
}

#[test]
fn resource_locations() {
    let dir = std::env::temp_dir().join("hg res dir");
    std::fs::create_dir_all(&dir).unwrap();
    let machine = std::fs::read_to_string("src/machine/presets/krangfors_g2.toml")
        .unwrap()
        .replace("shaft.alpha = 0.32", "shaft.alpha = 0.5");
    std::fs::write(dir.join("my machine.toml"), machine).unwrap();
    let enc = dir.display().to_string().replace(' ', "%20");
    for uri in [
        format!("file://{enc}"),
        format!("file://{enc}/"),
        format!("file:{enc}"),
        format!("file://localhost{enc}/"),
    ] {
        let f = Fmu::with_resources("res", Some(&uri));
        // a machine file relative to the resources folder
        assert_eq!(
            f.set_string("machine", "my machine.toml"),
            FMI2_OK,
            "{uri}: {:?}",
            f.log.messages()
        );
        f.init();
        assert_eq!(f.get_real("shaft.alpha"), 0.5);
        assert_eq!(f.get_string("machine"), "my machine.toml");
    }
    // a remote host is refused at instantiation with a reason
    let log = Log::default();
    let cb = callbacks(&log);
    let n = CString::new("x").unwrap();
    let u = CString::new("file://server/share").unwrap();
    let c = unsafe { fmi2Instantiate(n.as_ptr(), FMI2_CO_SIMULATION, guid().as_ptr(), u.as_ptr(), &cb, 0, 0) };
    assert!(c.is_null());
    assert!(log.last().contains("remote host"), "{}", log.last());
}

#[test]
fn machine_values_and_explicit_overrides() {
    let f = Fmu::new("params");
    assert_eq!(f.set_real("shaft.alpha", 0.5), FMI2_OK);
    assert_eq!(f.set_string("machine", "krangfors_g2"), FMI2_OK);
    f.init();
    // the explicit value wins over the machine's
    assert_eq!(f.get_real("shaft.alpha"), 0.5);
    assert_eq!(f.get_real("bearing.k_a"), 165e6);
}

#[test]
fn paper_b_parameters_are_ignored_under_the_salient_pole_model() {
    // magnetic.k_tangential belongs to Paper B's law: under the default salient_pole it is
    // reported as ignored (and changes nothing), under electrical.model = paper_b it applies
    let run = |model: i32| {
        let f = Fmu::new("k_t");
        unsafe { assert_eq!(fmi2SetDebugLogging(f.c, 1, 0, null()), FMI2_OK) };
        assert_eq!(f.set_int("electrical.model", model), FMI2_OK);
        assert_eq!(f.set_real("magnetic.k_tangential", 4e6), FMI2_OK);
        assert_eq!(f.set_real("T_hyd", 2e6), FMI2_OK);
        f.init();
        let warned = f
            .log
            .messages()
            .iter()
            .any(|m| m.0 == FMI2_WARNING && m.2.contains("'magnetic.k_tangential'") && m.2.contains("ignored"));
        (warned, f.get_real("load_angle"))
    };
    let (warned, angle) = run(1);
    assert!(warned);
    let default = Fmu::new("default");
    assert_eq!(default.set_real("T_hyd", 2e6), FMI2_OK);
    default.init();
    assert_eq!(angle.to_bits(), default.get_real("load_angle").to_bits());
    let (warned, angle_b) = run(0);
    assert!(!warned);
    // Paper B's law: load angle p T_hyd/K_s with K_s = n k_mt R_p², about 1° el. at 8.75e6
    assert!(angle_b > 0.0 && angle_b < 0.1, "{angle_b}");
}

#[test]
fn unmagnetised_machine_and_standstill_have_no_electrical_torque() {
    // excitation = 0: no magnetic force in any model (T_el = 0, no pull); f_grid = 0: the
    // machine at standstill with the stator open (no current, no torque)
    for (name, v) in [("excitation", 0.0), ("f_grid", 0.0)] {
        let f = Fmu::new("open");
        assert_eq!(f.set_real(name, v), FMI2_OK);
        f.init();
        for k in 0..5 {
            assert_eq!(f.step(k as f64 * 0.01, 0.01), FMI2_OK, "{:?}", f.log.messages());
        }
        assert_eq!(f.get_real("T_el"), 0.0, "{name}");
        assert_eq!(f.get_real("P_el"), 0.0, "{name}");
        assert_eq!(f.get_real("I_t"), 0.0, "{name}");
        if name == "excitation" {
            assert_eq!(f.get_real("ump.Fx"), 0.0);
            assert_eq!(f.get_real("E_fd"), 0.0);
        }
    }
}

#[test]
fn parameters_of_another_model_are_reported_as_ignored() {
    let f = Fmu::new("ignored");
    unsafe { assert_eq!(fmi2SetDebugLogging(f.c, 1, 0, null()), FMI2_OK) };
    // the default machine is the flexible-rim prototype: the rigid model's shaft.alpha is not used
    assert_eq!(f.set_real("shaft.alpha", 0.5), FMI2_OK);
    f.init();
    assert!(
        f.log
            .messages()
            .iter()
            .any(|m| m.0 == FMI2_WARNING && m.2.contains("'shaft.alpha'") && m.2.contains("ignored")),
        "{:?}",
        f.log.messages()
    );
    // with the rigid machine it applies and nothing is reported
    let g = Fmu::new("applies");
    unsafe { assert_eq!(fmi2SetDebugLogging(g.c, 1, 0, null()), FMI2_OK) };
    assert_eq!(g.set_string("machine", "krangfors_g2"), FMI2_OK);
    assert_eq!(g.set_real("shaft.alpha", 0.5), FMI2_OK);
    g.init();
    assert!(
        !g.log.messages().iter().any(|m| m.2.contains("ignored")),
        "{:?}",
        g.log.messages()
    );
}

#[test]
fn thousand_instantiate_free_cycles() {
    for i in 0..1000 {
        let f = Fmu::new(&format!("cycle{i}"));
        if i % 100 == 0 {
            f.init();
            assert_eq!(f.step(0.0, 0.01), FMI2_OK);
        }
    }
}

#[test]
fn two_threads_same_results_as_alone() {
    let run = |alpha: f64, h: f64| -> Vec<Vec<f64>> {
        let f = Fmu::new(&format!("t{alpha}"));
        assert_eq!(f.set_real("shaft.alpha", alpha), FMI2_OK);
        assert_eq!(f.set_real("unbalance.angle", alpha), FMI2_OK);
        f.init();
        trajectory(&f, 300, h)
    };
    let alone_a = run(0.32, 0.003);
    let alone_b = run(0.5, 0.002);
    let ta = std::thread::spawn(move || run(0.32, 0.003));
    let tb = std::thread::spawn(move || run(0.5, 0.002));
    let (a, b) = (ta.join().unwrap(), tb.join().unwrap());
    assert_eq!(a, alone_a);
    assert_eq!(b, alone_b);
    assert_ne!(a, b);
}

#[test]
fn state_get_serialize_deserialize_set_is_bit_exact() {
    let f = Fmu::new("state");
    assert_eq!(f.set_real("excitation", 0.8), FMI2_OK);
    f.init();
    let _ = trajectory(&f, 50, 0.01);
    let mut s: fmi2FMUstate = null_mut();
    let mut size = 0usize;
    let bytes = unsafe {
        assert_eq!(fmi2GetFMUstate(f.c, &mut s), FMI2_OK);
        assert_eq!(fmi2SerializedFMUstateSize(f.c, s, &mut size), FMI2_OK);
        let mut buf = vec![0 as fmi2Byte; size];
        assert_eq!(fmi2SerializeFMUstate(f.c, s, buf.as_mut_ptr(), size), FMI2_OK);
        assert_eq!(fmi2FreeFMUstate(f.c, &mut s), FMI2_OK);
        assert!(s.is_null());
        buf
    };
    // reference continuation from t = 0.5
    let reference: Vec<Vec<f64>> = {
        let mut out = Vec::new();
        let mut t = 0.5;
        for _ in 0..100 {
            assert_eq!(f.step(t, 0.007), FMI2_OK);
            t += 0.007;
            out.push(f.outputs());
        }
        out
    };
    // a different instance, moved elsewhere, restored from the bytes
    let g = Fmu::new("other");
    g.init();
    let _ = trajectory(&g, 10, 0.01);
    let mut s2: fmi2FMUstate = null_mut();
    unsafe {
        assert_eq!(
            fmi2DeSerializeFMUstate(g.c, bytes.as_ptr(), bytes.len(), &mut s2),
            FMI2_OK,
            "{:?}",
            g.log.messages()
        );
        assert_eq!(fmi2SetFMUstate(g.c, s2), FMI2_OK);
    }
    assert!((g.get_real("excitation") - 0.8).abs() == 0.0);
    let mut t = 0.5;
    for (k, want) in reference.iter().enumerate() {
        assert_eq!(g.step(t, 0.007), FMI2_OK);
        t += 0.007;
        let got = g.outputs();
        assert!(
            got.iter().zip(want).all(|(a, b)| a.to_bits() == b.to_bits()),
            "step {k}: {got:?} != {want:?}"
        );
    }
    unsafe { assert_eq!(fmi2FreeFMUstate(g.c, &mut s2), FMI2_OK) };
}

#[test]
fn get_set_state_rolls_back() {
    let f = Fmu::new("rollback");
    f.init();
    let _ = trajectory(&f, 10, 0.01);
    let mut s: fmi2FMUstate = null_mut();
    unsafe { assert_eq!(fmi2GetFMUstate(f.c, &mut s), FMI2_OK) };
    let before = f.outputs();
    assert_eq!(f.step(0.1, 0.05), FMI2_OK);
    let after = f.outputs();
    assert_ne!(before, after);
    unsafe { assert_eq!(fmi2SetFMUstate(f.c, s), FMI2_OK) };
    assert_eq!(f.outputs(), before);
    assert_eq!(f.step(0.1, 0.05), FMI2_OK);
    assert_eq!(f.outputs(), after);
    // overwrite the existing state in place
    let old = s;
    unsafe { assert_eq!(fmi2GetFMUstate(f.c, &mut s), FMI2_OK) };
    assert_eq!(s, old);
    unsafe { assert_eq!(fmi2FreeFMUstate(f.c, &mut s), FMI2_OK) };
    // a freed state is refused
    unsafe { assert_eq!(fmi2SetFMUstate(f.c, old), FMI2_ERROR) };
}

#[test]
fn corrupted_state_bytes_rejected() {
    let f = Fmu::new("corrupt");
    f.init();
    let _ = trajectory(&f, 5, 0.01);
    let mut s: fmi2FMUstate = null_mut();
    let mut size = 0usize;
    let bytes = unsafe {
        fmi2GetFMUstate(f.c, &mut s);
        fmi2SerializedFMUstateSize(f.c, s, &mut size);
        let mut buf = vec![0 as fmi2Byte; size];
        fmi2SerializeFMUstate(f.c, s, buf.as_mut_ptr(), size);
        // a too small buffer is refused
        assert_eq!(fmi2SerializeFMUstate(f.c, s, buf.as_mut_ptr(), size - 1), FMI2_ERROR);
        fmi2Reset(f.c);
        buf
    };
    f.init();
    let try_bytes = |b: &[fmi2Byte]| -> fmi2Status {
        let mut out: fmi2FMUstate = null_mut();
        let st = unsafe { fmi2DeSerializeFMUstate(f.c, b.as_ptr(), b.len(), &mut out) };
        if st == FMI2_OK {
            unsafe { fmi2FreeFMUstate(f.c, &mut out) };
        } else {
            assert!(out.is_null());
            unsafe { fmi2Reset(f.c) };
            f.init();
        }
        st
    };
    assert_eq!(try_bytes(&bytes), FMI2_OK);
    // every truncation, and flips at many positions
    for n in (0..bytes.len()).step_by(7) {
        assert_eq!(try_bytes(&bytes[..n]), FMI2_ERROR, "truncated to {n}");
    }
    for i in (0..bytes.len()).step_by(3) {
        let mut b = bytes.clone();
        b[i] ^= 0x11;
        assert_eq!(try_bytes(&b), FMI2_ERROR, "flip at {i}");
    }
    // random garbage, and a valid frame for another model (foreign GUID)
    let garbage: Vec<fmi2Byte> = (0..500).map(|i| ((i * 7919) % 251) as fmi2Byte).collect();
    assert_eq!(try_bytes(&garbage), FMI2_ERROR);
    let foreign = hydrogenerator::fmi::state_bytes::frame("{foreign}", b"xyz");
    let foreign: Vec<fmi2Byte> = foreign.into_iter().map(|b| b as fmi2Byte).collect();
    assert_eq!(try_bytes(&foreign), FMI2_ERROR);
    assert!(f.log.errors().iter().any(|e| e.contains("belongs to model {foreign}")));
    // null buffer with a size
    let mut out: fmi2FMUstate = null_mut();
    assert_eq!(
        unsafe { fmi2DeSerializeFMUstate(f.c, null(), 10, &mut out) },
        FMI2_ERROR
    );
}

#[test]
fn discard_on_rotor_stator_contact_with_last_successful_time() {
    // A statically unstable machine (magnetic stiffness above the support stiffness) drifts
    // until the rotor touches the stator: the step is discarded, the state kept at the last
    // successful sub-step, and the master can roll back.
    let f = Fmu::new("contact");
    assert_eq!(f.set_string("machine", "krangfors_g2"), FMI2_OK);
    assert_eq!(f.set_real("magnetic.k_m", 4e8), FMI2_OK);
    assert_eq!(f.set_real("unbalance.mass", 98165.0), FMI2_OK);
    assert_eq!(f.set_real("unbalance.radius", 4.44e-4), FMI2_OK);
    f.init();
    let mut t = 0.0;
    let mut discarded = false;
    for _ in 0..200 {
        let st = f.step(t, 0.05);
        if st == FMI2_DISCARD {
            discarded = true;
            break;
        }
        assert_eq!(st, FMI2_OK);
        t += 0.05;
    }
    assert!(discarded, "the unstable machine never touched the stator");
    assert!(f.log.last().contains("rotor-stator contact"), "{}", f.log.last());
    let last = f.last_successful_time();
    assert!(
        last >= t && last < t + 0.05,
        "last successful {last} not in [{t}, {})",
        t + 0.05
    );
    let mut status = FMI2_OK;
    unsafe { assert_eq!(fmi2GetStatus(f.c, FMI2_DO_STEP_STATUS, &mut status), FMI2_OK) };
    assert_eq!(status, FMI2_DISCARD);
    // in step-failed: getters work, terminate works
    assert!(f.get_real("airgap.min") > 0.0);
    assert_eq!(unsafe { fmi2Terminate(f.c) }, FMI2_OK);
}

#[test]
fn unstable_machine_warns_at_start() {
    let f = Fmu::new("unstable");
    unsafe {
        let cat = CString::new("logAll").unwrap();
        let p = cat.as_ptr();
        assert_eq!(fmi2SetDebugLogging(f.c, 1, 1, &p), FMI2_OK);
        let bad = CString::new("noSuchCategory").unwrap();
        let q = bad.as_ptr();
        assert_eq!(fmi2SetDebugLogging(f.c, 1, 1, &q), FMI2_ERROR);
        fmi2Reset(f.c);
        assert_eq!(fmi2SetDebugLogging(f.c, 1, 0, null()), FMI2_OK);
    }
    assert_eq!(f.set_string("machine", "krangfors_g2"), FMI2_OK);
    assert_eq!(f.set_real("magnetic.k_m", 4e8), FMI2_OK);
    f.init();
    assert!(
        f.log
            .messages()
            .iter()
            .any(|m| m.0 == FMI2_WARNING && m.2.contains("no steady periodic state")),
        "{:?}",
        f.log.messages()
    );
    // with logging off no info messages arrive, errors still do
    let g = Fmu::new("quiet");
    g.init();
    assert!(g.log.messages().is_empty(), "{:?}", g.log.messages());
}

#[test]
fn unsupported_functions_refuse_cleanly() {
    let f = Fmu::new("unsupported");
    f.init();
    let r = vr("f_grid");
    let order = 1;
    let v = 0.0;
    let mut out = 0.0;
    unsafe {
        // input derivatives are supported (canInterpolateInputs): order 1 of a real input is
        // taken; order 0 and outputs are refused with a reason
        assert_eq!(fmi2SetRealInputDerivatives(f.c, &r, 1, &order, &v), FMI2_OK);
        let zero = 0;
        assert_eq!(fmi2SetRealInputDerivatives(f.c, &r, 1, &zero, &v), FMI2_ERROR);
        fmi2Reset(f.c);
        f.init();
        let out_vr = vr("P_el");
        assert_eq!(fmi2SetRealInputDerivatives(f.c, &out_vr, 1, &order, &v), FMI2_ERROR);
        fmi2Reset(f.c);
        f.init();
        assert_eq!(fmi2GetRealOutputDerivatives(f.c, &r, 1, &order, &mut out), FMI2_ERROR);
        fmi2Reset(f.c);
        f.init();
        assert_eq!(
            fmi2GetDirectionalDerivative(f.c, &r, 1, &r, 1, &v, &mut out),
            FMI2_ERROR
        );
        fmi2Reset(f.c);
        f.init();
        assert_eq!(fmi2CancelStep(f.c), FMI2_ERROR);
        fmi2Reset(f.c);
        f.init();
        let mut b = 1;
        assert_eq!(fmi2GetBooleanStatus(f.c, FMI2_TERMINATED, &mut b), FMI2_OK);
        assert_eq!(b, 0);
        let mut i = 0;
        assert_eq!(fmi2GetIntegerStatus(f.c, FMI2_DO_STEP_STATUS, &mut i), FMI2_DISCARD);
        let mut s: fmi2String = null();
        assert_eq!(fmi2GetStringStatus(f.c, FMI2_PENDING_STATUS, &mut s), FMI2_DISCARD);
    }
}

#[test]
fn speed_inputs_and_outputs_through_the_abi() {
    // T_hyd (Real) and breaker (Boolean) inputs; speed, angle, load_angle, T_el, P_el outputs
    // of the default (flexible-rim) machine: synchronised start at the operating point, then a
    // load rejection.
    // Under Paper B's law (electrical.model = 0) P_el = T_el Ω; under the default salient-pole
    // model P_el is the terminal power, T_el Ω less the stator loss r_a I_t² (small).
    for model in [0, 1] {
        speed_io(model);
    }
}

fn speed_io(model: i32) {
    let f = Fmu::new("speed");
    assert_eq!(f.set_int("electrical.model", model), FMI2_OK);
    assert_eq!(f.set_real("T_hyd", 2e6), FMI2_OK);
    f.init();
    let grid = 4.0 * std::f64::consts::PI * 50.0 / 52.0;
    assert!((f.get_real("T_el") - 2e6).abs() < 1e-6 * 2e6);
    assert!((f.get_real("speed") - grid).abs() < 1e-12 * grid);
    let air_gap = 2e6 * grid;
    if model == 0 {
        assert!((f.get_real("P_el") - air_gap).abs() < 1e-6 * air_gap);
    } else {
        let p = f.get_real("P_el");
        assert!(p < air_gap && p > 0.999 * air_gap, "{p} vs {air_gap}");
    }
    assert!(f.get_real("load_angle") > 0.0);
    let mut t = 0.0;
    for _ in 0..5 {
        assert_eq!(f.step(t, 0.01), FMI2_OK);
        t += 0.01;
    }
    assert!((f.get_real("angle") - grid * t).abs() < 1e-6);
    assert_eq!(f.set_bool("breaker", false), FMI2_OK);
    for _ in 0..10 {
        assert_eq!(f.step(t, 0.01), FMI2_OK);
        t += 0.01;
    }
    assert_eq!(f.get_real("T_el"), 0.0);
    assert_eq!(f.get_real("P_el"), 0.0);
    assert!(f.get_real("speed") > grid * (1.0 + 1e-3));
}
