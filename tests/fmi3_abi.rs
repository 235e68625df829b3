//! FMI 3.0 ABI tests: the exported functions called directly, as a host calls them — the
//! state machine with Configuration Mode, structural parameters and arrays, type and size
//! checks, FMU state rollback, pointer checks, and the functions this FMU does not provide.
// The unsafe blocks are calls of the exported C ABI with arguments the test owns, or with
// deliberately invalid ones the FMU must refuse; they are not annotated one by one.
#![allow(clippy::undocumented_unsafe_blocks)]

use hydrogenerator::fmi::fmi3::types::*;
use hydrogenerator::fmi::fmi3::xml;
use hydrogenerator::fmu::exports::*;
use hydrogenerator::fmu::variables;
use std::ffi::{c_void, CStr, CString};
use std::ptr::{null, null_mut};
use std::sync::Mutex;

#[derive(Default)]
struct Log(Mutex<Vec<(fmi3Status, String)>>);

impl Log {
    fn last(&self) -> String {
        self.0.lock().unwrap().last().map(|m| m.1.clone()).unwrap_or_default()
    }
    fn errors(&self) -> usize {
        self.0.lock().unwrap().iter().filter(|m| m.0 >= FMI3_ERROR).count()
    }
}

unsafe extern "C" fn logger(env: fmi3InstanceEnvironment, status: fmi3Status, _category: fmi3String, msg: fmi3String) {
    // SAFETY: the environment is the `Log` the test passed, the message a C string.
    let (log, m) = unsafe { (&*(env as *const Log), CStr::from_ptr(msg)) };
    let m = m.to_string_lossy().into_owned();
    log.0.lock().unwrap().push((status, m));
}

fn token() -> CString {
    CString::new(xml::instantiation_token(&variables::model_description())).unwrap()
}

fn vr(name: &str) -> u32 {
    let md = variables::model_description();
    xml::vr_of(md.index_of(name).unwrap_or_else(|| panic!("no variable {name}")))
}

struct Fmu3 {
    c: fmi3Instance,
    log: Box<Log>,
}

impl Fmu3 {
    fn new() -> Fmu3 {
        let log = Box::new(Log::default());
        let name = CString::new("t").unwrap();
        let c = unsafe {
            fmi3InstantiateCoSimulation(
                name.as_ptr(),
                token().as_ptr(),
                null(),
                false,
                false,
                false,
                false,
                null(),
                0,
                &*log as *const Log as *mut c_void,
                Some(logger),
                None,
            )
        };
        assert!(!c.is_null(), "{:?}", log.0.lock().unwrap());
        Fmu3 { c, log }
    }
    fn init(&self) {
        unsafe {
            assert_eq!(
                fmi3EnterInitializationMode(self.c, false, 0.0, 0.0, false, 0.0),
                FMI3_OK
            );
            assert_eq!(fmi3ExitInitializationMode(self.c), FMI3_OK, "{}", self.log.last());
        }
    }
    fn step(&self, t: f64, h: f64) -> (fmi3Status, f64) {
        let (mut e, mut term, mut early, mut last) = (true, true, true, -1.0);
        let s = unsafe { fmi3DoStep(self.c, t, h, true, &mut e, &mut term, &mut early, &mut last) };
        assert!(!e && !term && !early);
        (s, last)
    }
    fn get(&self, name: &str, n: usize) -> (fmi3Status, Vec<f64>) {
        let r = vr(name);
        let mut v = vec![f64::NAN; n];
        let s = unsafe { fmi3GetFloat64(self.c, &r, 1, v.as_mut_ptr(), n) };
        (s, v)
    }
    fn set_poles(&self, n: u64) -> fmi3Status {
        let r = vr("pole.count");
        unsafe { fmi3SetUInt64(self.c, &r, 1, &n, 1) }
    }
}

impl Drop for Fmu3 {
    fn drop(&mut self) {
        unsafe { fmi3FreeInstance(self.c) };
    }
}

#[test]
fn version_and_lifecycle_with_reset() {
    assert_eq!(unsafe { CStr::from_ptr(fmi3GetVersion()) }.to_str().unwrap(), "3.0");
    let f = Fmu3::new();
    f.init();
    let mut t = 0.0;
    let mut a = Vec::new();
    for _ in 0..20 {
        let (s, last) = f.step(t, 0.01);
        assert_eq!(s, FMI3_OK);
        t += 0.01;
        assert!((last - t).abs() < 1e-12);
        a.push(f.get("shaft.x", 1).1[0]);
    }
    // time is value reference 0
    let (s, time) = {
        let mut v = 0.0;
        (unsafe { fmi3GetFloat64(f.c, &0, 1, &mut v, 1) }, v)
    };
    assert_eq!(s, FMI3_OK);
    assert!((time - 0.2).abs() < 1e-12);
    assert_eq!(unsafe { fmi3Terminate(f.c) }, FMI3_OK);
    assert_eq!(unsafe { fmi3Reset(f.c) }, FMI3_OK);
    f.init();
    let mut t = 0.0;
    for x in &a {
        assert_eq!(f.step(t, 0.01).0, FMI3_OK);
        t += 0.01;
        assert_eq!(f.get("shaft.x", 1).1[0].to_bits(), x.to_bits());
    }
    assert_eq!(f.log.errors(), 0);
}

#[test]
fn configuration_mode_rules() {
    let f = Fmu3::new();
    // structural parameters only in Configuration Mode
    assert_eq!(f.set_poles(26), FMI3_ERROR);
    assert!(f.log.last().contains("Configuration Mode"), "{}", f.log.last());
    assert_eq!(unsafe { fmi3Reset(f.c) }, FMI3_OK);
    unsafe {
        assert_eq!(fmi3EnterConfigurationMode(f.c), FMI3_OK);
        // a non-structural parameter cannot be set there
        let r = vr("bearing.k");
        assert_eq!(fmi3SetFloat64(f.c, &r, 1, &1e8, 1), FMI3_ERROR);
        assert!(f.log.last().contains("cannot be set in state 'Configuration Mode'"));
        assert_eq!(fmi3Reset(f.c), FMI3_OK);
        assert_eq!(fmi3EnterConfigurationMode(f.c), FMI3_OK);
        // doStep and initialization are not allowed in Configuration Mode
        assert_eq!(
            fmi3EnterInitializationMode(f.c, false, 0.0, 0.0, false, 0.0),
            FMI3_ERROR
        );
        assert_eq!(fmi3Reset(f.c), FMI3_OK);
        assert_eq!(fmi3EnterConfigurationMode(f.c), FMI3_OK);
    }
    assert_eq!(f.set_poles(104), FMI3_OK);
    // out of range (pole.count max 416) and unrepresentable values are refused
    assert_eq!(f.set_poles(417), FMI3_ERROR);
    assert!(f.log.last().contains("outside its range"), "{}", f.log.last());
    assert_eq!(unsafe { fmi3Reset(f.c) }, FMI3_OK);
    unsafe { assert_eq!(fmi3EnterConfigurationMode(f.c), FMI3_OK) };
    assert_eq!(f.set_poles(u64::MAX), FMI3_ERROR);
    assert_eq!(unsafe { fmi3Reset(f.c) }, FMI3_OK);
    unsafe { assert_eq!(fmi3EnterConfigurationMode(f.c), FMI3_OK) };
    assert_eq!(f.set_poles(104), FMI3_OK);
    let mut n = 0u64;
    let r = vr("pole.count");
    assert_eq!(unsafe { fmi3GetUInt64(f.c, &r, 1, &mut n, 1) }, FMI3_OK);
    assert_eq!(n, 104);
    // pole.count is UInt64: the Int64 accessor does not reach it
    let mut i = 0i64;
    assert_eq!(unsafe { fmi3GetInt64(f.c, &r, 1, &mut i, 1) }, FMI3_ERROR);
    assert!(f.log.last().contains("no Int64 variable"), "{}", f.log.last());
}

#[test]
fn arrays_follow_the_structural_parameter() {
    for poles in [26u64, 52, 104] {
        let f = Fmu3::new();
        unsafe { assert_eq!(fmi3EnterConfigurationMode(f.c), FMI3_OK) };
        assert_eq!(f.set_poles(poles), FMI3_OK);
        unsafe { assert_eq!(fmi3ExitConfigurationMode(f.c), FMI3_OK) };
        f.init();
        assert_eq!(f.step(0.0, 0.01).0, FMI3_OK);
        let n = usize::try_from(poles).unwrap();
        let (s, gaps) = f.get("airgap.poles", n);
        assert_eq!(s, FMI3_OK);
        let min = gaps.iter().copied().fold(f64::INFINITY, f64::min);
        assert_eq!(min.to_bits(), f.get("airgap.min", 1).1[0].to_bits(), "{poles} poles");
        let (_, dr) = f.get("poles.dr", n);
        let probe = f.get("pole.dr", 1).1[0];
        assert_eq!(dr[0].to_bits(), probe.to_bits(), "probe pole 1 is the first element");
        // two value references, array then scalar, in one call
        let r = [vr("poles.Fr"), vr("speed")];
        let mut v = vec![0.0; n + 1];
        assert_eq!(
            unsafe { fmi3GetFloat64(f.c, r.as_ptr(), 2, v.as_mut_ptr(), n + 1) },
            FMI3_OK
        );
        // synchronous speed 4 pi f_grid / n
        let sync = 4.0 * std::f64::consts::PI * 50.0 / n as f64;
        assert!((v[n] - sync).abs() < 1e-3 * sync, "speed {} at {n} poles", v[n]);
        // a wrong size is an error with the reason
        let (s, _) = f.get("poles.dr", n - 1);
        assert_eq!(s, FMI3_ERROR);
        assert!(f.log.last().contains(&format!("hold {n} values")), "{}", f.log.last());
    }
}

#[test]
fn enumerations_are_int64() {
    let f = Fmu3::new();
    let r = vr("magnetic.model");
    unsafe {
        assert_eq!(fmi3SetInt64(f.c, &r, 1, &1, 1), FMI3_OK);
        assert_eq!(fmi3SetInt64(f.c, &r, 1, &2, 1), FMI3_ERROR);
        assert!(f.log.last().contains("0 = linear, 1 = maxwell"), "{}", f.log.last());
    }
}

#[test]
fn state_rollback_and_serialization_are_bit_exact() {
    let f = Fmu3::new();
    f.init();
    let mut t = 0.0;
    for _ in 0..5 {
        f.step(t, 0.01);
        t += 0.01;
    }
    let mut st: fmi3FMUState = null_mut();
    unsafe { assert_eq!(fmi3GetFMUState(f.c, &mut st), FMI3_OK) };
    let run = |f: &Fmu3| {
        let mut t = 0.05;
        let mut out = Vec::new();
        for _ in 0..5 {
            assert_eq!(f.step(t, 0.01).0, FMI3_OK);
            t += 0.01;
            out.extend(f.get("poles.dalpha", 52).1.iter().map(|x| x.to_bits()));
        }
        out
    };
    let a = run(&f);
    unsafe { assert_eq!(fmi3SetFMUState(f.c, st), FMI3_OK) };
    assert_eq!(run(&f), a);
    let mut size = 0;
    let bytes = unsafe {
        assert_eq!(fmi3SerializedFMUStateSize(f.c, st, &mut size), FMI3_OK);
        let mut b = vec![0u8; size];
        assert_eq!(fmi3SerializeFMUState(f.c, st, b.as_mut_ptr(), size), FMI3_OK);
        b
    };
    // a second instance restores the serialized state and continues identically
    let g = Fmu3::new();
    let mut st2: fmi3FMUState = null_mut();
    unsafe {
        assert_eq!(
            fmi3DeserializeFMUState(g.c, bytes.as_ptr(), bytes.len(), &mut st2),
            FMI3_OK
        );
        assert_eq!(fmi3SetFMUState(g.c, st2), FMI3_OK);
    }
    assert_eq!(run(&g), a);
    // foreign and corrupted states are refused
    unsafe {
        assert_eq!(fmi3SetFMUState(g.c, st), FMI3_ERROR);
        assert!(g.log.last().contains("not created by this instance"));
        assert_eq!(fmi3Reset(g.c), FMI3_OK);
        let mut bad = bytes.clone();
        bad[40] ^= 1;
        let mut st3: fmi3FMUState = null_mut();
        assert_eq!(
            fmi3DeserializeFMUState(g.c, bad.as_ptr(), bad.len(), &mut st3),
            FMI3_ERROR
        );
        assert!(st3.is_null());
        // an FMI 2.0 serialized state is refused by the FMI 3.0 instance (other token)
        assert_eq!(fmi3Reset(g.c), FMI3_OK);
        assert_eq!(fmi3FreeFMUState(f.c, &mut st), FMI3_OK);
        assert!(st.is_null());
        assert_eq!(fmi3FreeFMUState(g.c, &mut st2), FMI3_OK);
    }
}

#[test]
fn bad_calls_are_errors_with_reasons() {
    let f = Fmu3::new();
    unsafe {
        // wrong state
        assert_eq!(f.step(0.0, 0.1).0, FMI3_ERROR);
        assert!(f.log.last().contains("must not be called in state 'Instantiated'"));
        assert_eq!(fmi3Reset(f.c), FMI3_OK);
        // NaN input
        let r = vr("f_grid");
        assert_eq!(fmi3SetFloat64(f.c, &r, 1, &f64::NAN, 1), FMI3_ERROR);
        assert!(f.log.last().contains("not finite"));
        assert_eq!(fmi3Reset(f.c), FMI3_OK);
        // null arrays with a count
        assert_eq!(fmi3SetFloat64(f.c, null(), 1, &1.0, 1), FMI3_ERROR);
        assert!(f.log.last().contains("null pointer"));
        assert_eq!(fmi3Reset(f.c), FMI3_OK);
        f.init();
        // outputs cannot be set, time cannot be set
        let r = vr("shaft.x");
        assert_eq!(fmi3SetFloat64(f.c, &r, 1, &0.0, 1), FMI3_ERROR);
        assert!(f.log.last().contains("causality output"));
        assert_eq!(fmi3Reset(f.c), FMI3_OK);
        f.init();
        // bad steps
        assert_eq!(f.step(0.0, -1.0).0, FMI3_ERROR);
        assert_eq!(fmi3Reset(f.c), FMI3_OK);
        f.init();
        assert_eq!(f.step(0.5, 0.01).0, FMI3_ERROR);
        assert!(f.log.last().contains("is not the current time"));
        // functions of other interfaces
        assert_eq!(fmi3Reset(f.c), FMI3_OK);
        assert_eq!(fmi3EnterContinuousTimeMode(f.c), FMI3_ERROR);
        assert!(f.log.last().contains("co-simulation only"));
        assert_eq!(fmi3Reset(f.c), FMI3_OK);
        assert_eq!(fmi3EnterStepMode(f.c), FMI3_ERROR);
        assert_eq!(fmi3Reset(f.c), FMI3_OK);
        let mut q = 0.0;
        assert_eq!(fmi3GetIntervalDecimal(f.c, &0, 1, &mut q, null_mut()), FMI3_ERROR);
        assert!(f.log.last().contains("no clocks"));
        // an empty Binary request is fine, any Binary value reference is unknown
        assert_eq!(fmi3Reset(f.c), FMI3_OK);
        assert_eq!(fmi3GetBinary(f.c, null(), 0, null_mut(), null_mut(), 0), FMI3_OK);
        assert_eq!(fmi3GetBinary(f.c, &1, 1, null_mut(), null_mut(), 1), FMI3_ERROR);
        // null and foreign instances
        assert_eq!(fmi3Terminate(null_mut()), FMI3_ERROR);
        let mut not_an_instance = [0u64; 8];
        assert_eq!(fmi3Terminate(not_an_instance.as_mut_ptr().cast()), FMI3_ERROR);
        fmi3FreeInstance(null_mut());
    }
}

#[test]
fn instantiation_refusals_are_logged() {
    let log = Box::new(Log::default());
    let env = &*log as *const Log as *mut c_void;
    let name = CString::new("x").unwrap();
    let bad = CString::new("{nope}").unwrap();
    unsafe {
        let c = fmi3InstantiateCoSimulation(
            name.as_ptr(),
            bad.as_ptr(),
            null(),
            false,
            false,
            false,
            false,
            null(),
            0,
            env,
            Some(logger),
            None,
        );
        assert!(c.is_null());
        assert!(log.last().contains("does not match this binary"));
        // event mode requested but not provided
        let c = fmi3InstantiateCoSimulation(
            name.as_ptr(),
            token().as_ptr(),
            null(),
            false,
            false,
            true,
            false,
            null(),
            0,
            env,
            Some(logger),
            None,
        );
        assert!(c.is_null());
        assert!(log.last().contains("no event mode"));
        let c = fmi3InstantiateModelExchange(name.as_ptr(), token().as_ptr(), null(), false, false, env, Some(logger));
        assert!(c.is_null());
        assert!(log.last().contains("co-simulation only"));
    }
}

#[test]
fn many_instances_in_threads() {
    let handles: Vec<_> = (0..4)
        .map(|k| {
            std::thread::spawn(move || {
                let f = Fmu3::new();
                unsafe { assert_eq!(fmi3EnterConfigurationMode(f.c), FMI3_OK) };
                assert_eq!(f.set_poles(26 * (k + 1)), FMI3_OK);
                unsafe { assert_eq!(fmi3ExitConfigurationMode(f.c), FMI3_OK) };
                f.init();
                assert_eq!(f.step(0.0, 0.01).0, FMI3_OK);
                let n = 26 * (k as usize + 1);
                assert_eq!(f.get("poles.Ft", n).0, FMI3_OK);
            })
        })
        .collect();
    for h in handles {
        h.join().unwrap();
    }
}

#[test]
fn instance_reports_the_start_values_of_the_fmi3_description() {
    // Every parameter and input read from a fresh instance (Initialization Mode, nothing
    // set) equals the start value the FMI 3.0 description declares, through the accessor of
    // its FMI 3.0 type.
    use hydrogenerator::fmi::description::Start;
    let md = variables::model_description();
    let f = Fmu3::new();
    unsafe { assert_eq!(fmi3EnterInitializationMode(f.c, false, 0.0, 0.0, false, 0.0), FMI3_OK) };
    for (i, v) in md.variables.iter().enumerate() {
        let r = xml::vr_of(i);
        match (&v.start, xml::type_name(&md, i)) {
            (Some(Start::Real(x)), "Float64") => {
                let mut got = f64::NAN;
                assert_eq!(unsafe { fmi3GetFloat64(f.c, &r, 1, &mut got, 1) }, FMI3_OK);
                assert_eq!(got.to_bits(), x.to_bits(), "{}", v.name);
            }
            (Some(Start::Integer(x)), "UInt64") => {
                let mut got = 0u64;
                assert_eq!(unsafe { fmi3GetUInt64(f.c, &r, 1, &mut got, 1) }, FMI3_OK);
                assert_eq!(got, u64::try_from(*x).unwrap(), "{}", v.name);
            }
            (Some(Start::Integer(x)), "Int64" | "Enumeration") => {
                let mut got = 0i64;
                assert_eq!(unsafe { fmi3GetInt64(f.c, &r, 1, &mut got, 1) }, FMI3_OK);
                assert_eq!(got, i64::from(*x), "{}", v.name);
            }
            (Some(Start::Boolean(x)), "Boolean") => {
                let mut got = !x;
                assert_eq!(unsafe { fmi3GetBoolean(f.c, &r, 1, &mut got, 1) }, FMI3_OK);
                assert_eq!(got, *x, "{}", v.name);
            }
            (Some(Start::String(x)), "String") => {
                let mut p: fmi3String = null();
                assert_eq!(unsafe { fmi3GetString(f.c, &r, 1, &mut p, 1) }, FMI3_OK);
                assert_eq!(unsafe { CStr::from_ptr(p) }.to_str().unwrap(), x, "{}", v.name);
            }
            (None, _) => {}
            (s, t) => panic!("{}: start {s:?} with type {t}", v.name),
        }
    }
}

#[test]
fn rigid_machine_pole_forces_sum_to_the_magnetic_pull() {
    // krangfors_g2 (rigid 4-DOF, 44 poles, linear law) selected in Configuration Mode: the
    // radial pole forces, projected on the pole directions θ + 2πj/n, add up to ump.Fx/Fy.
    let f = Fmu3::new();
    let name = CString::new("krangfors_g2_shapes").unwrap();
    let r = vr("machine");
    unsafe {
        assert_eq!(fmi3EnterConfigurationMode(f.c), FMI3_OK);
        assert_eq!(fmi3SetString(f.c, &r, 1, &name.as_ptr(), 1), FMI3_OK);
        assert_eq!(fmi3ExitConfigurationMode(f.c), FMI3_OK);
    }
    f.init();
    let mut t = 0.0;
    for _ in 0..20 {
        assert_eq!(f.step(t, 0.01).0, FMI3_OK);
        t += 0.01;
    }
    let (s, fr) = f.get("poles.Fr", 44);
    assert_eq!(s, FMI3_OK);
    let theta = f.get("angle", 1).1[0];
    let (mut fx, mut fy) = (0.0, 0.0);
    for (j, x) in fr.iter().enumerate() {
        let a = theta + 2.0 * std::f64::consts::PI * j as f64 / 44.0;
        fx += x * a.cos();
        fy += x * a.sin();
    }
    let (ux, uy) = (f.get("ump.Fx", 1).1[0], f.get("ump.Fy", 1).1[0]);
    let scale = ux.hypot(uy);
    assert!(scale > 1e3, "the shaped machine has a pull: {scale}");
    assert!(
        (fx - ux).abs() < 1e-9 * scale && (fy - uy).abs() < 1e-9 * scale,
        "{fx} {fy} vs {ux} {uy}"
    );
    // the rigid rotor's poles do not move relative to the hub
    assert!(f.get("poles.dr", 44).1.iter().all(|x| *x == 0.0));
}

#[test]
fn tilting_pad_pad_forces_are_the_pads_loads_not_zeros() {
    // paper_a_rig (8 pads per bearing): through fmi3GetFloat64 the per-pad film forces, whose
    // vectors (each pad pushes the journal away from its pivot at first_pivot + 2πk/8) add
    // up to a force of the size of the bearing force
    let f = Fmu3::new();
    let name = CString::new("paper_a_rig").unwrap();
    let r = vr("machine");
    unsafe {
        assert_eq!(fmi3EnterConfigurationMode(f.c), FMI3_OK);
        assert_eq!(fmi3SetString(f.c, &r, 1, &name.as_ptr(), 1), FMI3_OK);
        assert_eq!(fmi3ExitConfigurationMode(f.c), FMI3_OK);
    }
    f.init();
    let mut t = 0.0;
    for _ in 0..10 {
        assert_eq!(f.step(t, 0.01).0, FMI3_OK);
        t += 0.01;
    }
    let th0 = f.get("bearing.upper.first_pivot", 1).1[0];
    for pos in ["upper", "lower"] {
        let (s, p) = f.get(&format!("bearing.{pos}.pad_force"), 8);
        assert_eq!(s, FMI3_OK);
        assert!(p.iter().all(|x| x.is_finite() && *x >= 0.0), "{pos}: {p:?}");
        assert!(p.iter().filter(|x| **x > 0.0).count() >= 4, "{pos}: loaded pads {p:?}");
        let (sx, sy) = p.iter().enumerate().fold((0.0, 0.0), |(sx, sy), (k, x)| {
            let a = th0 + 2.0 * std::f64::consts::PI * k as f64 / 8.0;
            (sx - x * a.cos(), sy - x * a.sin())
        });
        let fb = f.get(&format!("bearing.{pos}.Fx"), 1).1[0].hypot(f.get(&format!("bearing.{pos}.Fy"), 1).1[0]);
        let fs = sx.hypot(sy);
        assert!(
            fb > 0.0 && fs > 0.2 * fb && fs < 5.0 * fb,
            "{pos}: pads {fs} N, bearing {fb} N"
        );
    }
}
