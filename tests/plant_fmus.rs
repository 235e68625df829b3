//! The default generator with its plant partners through the FMI 2.0 ABI, as a third-party
//! master runs them (issue 9, item 7):
//! - a step of `T_hyd` from no load to the rated torque S·pf/Ω on the default machine with the
//!   default exciter (HydroExciter) settles at a load angle of 20–45° el. with a ripple below
//!   1e-3 rad 15 s after the step;
//! - a plain fixed-step Jacobi loop over the five FMUs (generator, turbine, governor, grid,
//!   exciter), inputs exchanged a few times in Initialization Mode, stays stable at 1, 10, 20 and
//!   50 ms communication steps, with every parameter at its default except the grid's load
//!   step (10 MW at 2 s, the disturbance).
// The unsafe blocks are calls of the exported C ABI with arguments the test owns; they are not
// annotated one by one.
#![allow(clippy::undocumented_unsafe_blocks)]

mod common;

use common::{callbacks, Fmu, Log};
use hydrogenerator::fmi::fmi2::types::*;
use hydrogenerator::fmi::xml;
use hydrogenerator::fmu::block::description;
use hydrogenerator::fmu::exports::*;
use hydrogenerator::plant::exciter::Exciter;
use hydrogenerator::plant::governor::Governor;
use hydrogenerator::plant::grid::Grid;
use hydrogenerator::plant::turbine::Turbine;
use hydrogenerator::plant::Block;
use std::ffi::CString;

/// One instance of the partner FMU of block kind `B`, freed on drop.
struct BlockFmu {
    c: fmi2Component,
    desc: hydrogenerator::fmi::description::ModelDescription,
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
        let vrs: Vec<(String, u32)> = d
            .variables
            .iter()
            .filter(|v| v.type_name() == "Real")
            .map(|v| (v.name.clone(), v.value_reference))
            .collect();
        let f = BlockFmu {
            c,
            desc: d,
            vrs,
            log,
            _cb: cb,
        };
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
    fn set_bool(&self, name: &str, v: bool) {
        let r = self
            .desc
            .by_name(name)
            .unwrap_or_else(|| panic!("{name}"))
            .value_reference;
        let b = i32::from(v);
        assert_eq!(
            unsafe { fmi2SetBoolean(self.c, &r, 1, &b) },
            FMI2_OK,
            "{:?}",
            self.log.messages()
        );
    }
    fn set_derivative(&self, name: &str, v: f64) {
        let (r, order) = (self.vr(name), 1);
        assert_eq!(
            unsafe { fmi2SetRealInputDerivatives(self.c, &r, 1, &order, &v) },
            FMI2_OK,
            "{:?}",
            self.log.messages()
        );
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

/// fmi2SetRealInputDerivatives of order 1 on the generator.
fn gen_derivative(g: &Fmu, name: &str, v: f64) {
    let (r, order) = (common::vr(name), 1);
    assert_eq!(
        unsafe { fmi2SetRealInputDerivatives(g.c, &r, 1, &order, &v) },
        FMI2_OK,
        "{:?}",
        g.log.messages()
    );
}

fn enter_init(g: &Fmu) {
    assert_eq!(g.setup(0.0, None), FMI2_OK);
    assert_eq!(
        unsafe { fmi2EnterInitializationMode(g.c) },
        FMI2_OK,
        "{:?}",
        g.log.messages()
    );
}

fn exit_init(g: &Fmu) {
    assert_eq!(
        unsafe { fmi2ExitInitializationMode(g.c) },
        FMI2_OK,
        "{:?}",
        g.log.messages()
    );
}

#[test]
fn rated_torque_step_settles_at_a_real_load_angle() {
    let g = Fmu::new("step");
    let e = BlockFmu::new::<Exciter>();
    enter_init(&g);
    assert_eq!(g.set_real("T_hyd", 0.0), FMI2_OK);
    // the exciter's field base is the generator's start field (its documented connection)
    let efd0 = g.get_real("init.E_fd");
    e.set("exciter.E_fd0", efd0);
    e.set("V_t", g.get_real("V_t"));
    exit_init(&g);
    e.exit();
    let speed = g.get_real("speed");
    let rated = 111.1e6 * 0.9 / speed;
    let h = 0.01;
    let (mut t, mut lo, mut hi) = (0.0, f64::INFINITY, f64::NEG_INFINITY);
    let mut first = (f64::INFINITY, f64::NEG_INFINITY);
    for k in 0..2000 {
        if k == 100 {
            assert_eq!(g.set_real("T_hyd", rated), FMI2_OK);
        }
        // Jacobi: both read the other's outputs from the start of the step
        let (v_t, exc) = (g.get_real("V_t"), e.get("excitation"));
        assert_eq!(g.set_real("excitation", exc), FMI2_OK);
        e.set("V_t", v_t);
        assert_eq!(g.step(t, h), FMI2_OK, "{:?}", g.log.messages());
        e.step(t, h);
        t += h;
        let a = g.get_real("load_angle");
        if k < 100 {
            first = (first.0.min(a), first.1.max(a));
        }
        // 15 s after the step (at 1 s) to the end (20 s)
        if t > 16.0 - 1e-9 {
            lo = lo.min(a);
            hi = hi.max(a);
        }
    }
    let deg = hi.to_degrees();
    eprintln!(
        "rated torque step: load angle {deg:.3} deg el. (ripple {:.2e} rad 15 s after), P_el {:.4e} W, V_t {:.5}, E_fd {:.4}, init.E_fd {efd0:.4}; no-load start: load angle in [{:.2e}, {:.2e}] rad",
        hi - lo,
        g.get_real("P_el"),
        g.get_real("V_t"),
        g.get_real("E_fd"),
        first.0,
        first.1
    );
    // no start transient at no load
    assert!(first.1 - first.0 < 1e-9, "{first:?}");
    assert!((20.0..=45.0).contains(&deg), "{deg}");
    assert!(hi - lo < 1e-3, "ripple {}", hi - lo);
    assert!((g.get_real("V_t") - 1.0).abs() < 0.02);
    assert!((g.get_real("P_el") - 100e6).abs() < 1e6);
}

/// Run the default plant with a fixed communication step `h` for `t_end`; returns (f_min, f at
/// the end, the largest |slip| in the last second, f at 2 s before the load step).
fn plant(h: f64, t_end: f64) -> (f64, f64, f64, f64) {
    let g = Fmu::new("plant");
    let tu = BlockFmu::new::<Turbine>();
    let gv = BlockFmu::new::<Governor>();
    let gr = BlockFmu::new::<Grid>();
    let ex = BlockFmu::new::<Exciter>();
    gr.set("grid.step_time", 2.0);
    gr.set("grid.step_size", 10e6);
    enter_init(&g);
    // the connections, exchanged a few times in Initialization Mode (outputs read, inputs set)
    let exchange = || {
        let (f, p) = (gr.get("f"), g.get_real("P_el"));
        let (speed, v_t) = (g.get_real("speed"), g.get_real("V_t"));
        let (gate, t_hyd, exc) = (gv.get("gate"), tu.get("T_hyd"), ex.get("excitation"));
        assert_eq!(g.set_real("f_grid", f), FMI2_OK);
        assert_eq!(g.set_real("T_hyd", t_hyd), FMI2_OK);
        assert_eq!(g.set_real("excitation", exc), FMI2_OK);
        gr.set("P_gen", p);
        tu.set("speed", speed);
        tu.set("gate", gate);
        gv.set("speed", speed);
        ex.set("V_t", v_t);
    };
    for _ in 0..3 {
        exchange();
    }
    exit_init(&g);
    for b in [&tu, &gv, &gr, &ex] {
        b.exit();
    }
    let n = (t_end / h).round() as usize;
    let (mut t, mut f_min, mut slip, mut f_pre) = (0.0, f64::INFINITY, 0.0f64, f64::NAN);
    let omega = |f: f64| 4.0 * std::f64::consts::PI * f / 52.0;
    for k in 1..=n {
        exchange();
        assert_eq!(g.step(t, h), FMI2_OK, "h = {h}: {:?}", g.log.messages());
        for b in [&tu, &gv, &gr, &ex] {
            b.step(t, h);
        }
        t = k as f64 * h;
        let f = gr.get("f");
        assert!(f.is_finite() && (f - 50.0).abs() < 2.0, "h = {h}, t = {t}: f = {f}");
        f_min = f_min.min(f);
        if (t - 2.0).abs() < 0.5 * h {
            f_pre = f;
        }
        if t > t_end - 1.0 {
            slip = slip.max((g.get_real("speed") - omega(f)).abs() / omega(f));
        }
    }
    (f_min, gr.get("f"), slip, f_pre)
}

#[test]
fn jacobi_loop_over_the_default_plant_is_stable_at_grid_tool_steps() {
    for (h, t_end) in [(1e-3, 4.0), (10e-3, 20.0), (20e-3, 20.0), (50e-3, 20.0)] {
        let (f_min, f_end, slip, f_pre) = plant(h, t_end);
        eprintln!(
            "Jacobi h = {:.0} ms: f at 2 s {f_pre:.6} Hz, f_min {f_min:.4} Hz, f at {t_end} s {f_end:.4} Hz, slip in the last second {slip:.2e}",
            h * 1e3
        );
        // the defaults start balanced but for the stator loss (0.09 MW, 0.13 % of the 70 MW
        // load: the turbine's default gate gives 70 MW of air-gap power; its steady share is
        // −0.0009/(1/R + D) ≈ −2 mHz) and the 10 MW step dips the frequency by a few tenths of
        // a hertz
        assert!((f_pre - 50.0).abs() < 1e-2, "h = {h}: {f_pre}");
        assert!(f_min < 49.9 && f_min > 49.0, "h = {h}: {f_min}");
        if t_end >= 20.0 {
            // synchronised and recovering towards the droop's steady state
            assert!(slip < 1e-3, "h = {h}: {slip}");
            assert!(f_end > f_min + 0.1, "h = {h}: {f_end} {f_min}");
        }
    }
}

/// Frequency [Hz] and damping ratio from the successive maxima of a sampled ringing signal
/// (parabolic peak interpolation, logarithmic decrement over two periods).
fn ringing(samples: &[(f64, f64)]) -> (f64, f64) {
    let mut peaks = Vec::new();
    for k in 1..samples.len() - 1 {
        let (a, b, c) = (samples[k - 1].1, samples[k].1, samples[k + 1].1);
        if b > a && b >= c && b > 0.0 {
            let h = samples[k].0 - samples[k - 1].0;
            let off = 0.5 * (a - c) / (a - 2.0 * b + c);
            peaks.push((samples[k].0 + off * h, b - 0.25 * (a - c) * off));
        }
    }
    assert!(peaks.len() >= 4, "{peaks:?}");
    let period = (peaks[3].0 - peaks[1].0) / 2.0;
    let decrement = (peaks[1].1 / peaks[3].1).ln() / 2.0;
    let tau = 2.0 * std::f64::consts::PI;
    (1.0 / period, decrement / (tau * tau + decrement * decrement).sqrt())
}

#[test]
fn default_machines_swing_as_their_linearisation_on_an_infinite_bus() {
    // The default generator FMU alone (constant field, V_grid = 1: the infinite bus behind the
    // transformer) at the rated torque S·pf/Ω: a 0.05 s pulse of +10 % T_hyd rings the swing
    // mode; its frequency and damping ratio read from the slip match the eigenvalue of the
    // rigid rotor's linearisation (the flexible rim's own modes are far above 1–2 Hz). The
    // same for the rigid 4-DOF machine krangfors_g2 on its own rating.
    use hydrogenerator::machine::Machine;
    use hydrogenerator::mechanics::rim::{assembly::RimModel, speed::SpeedModel, RimParams};
    for name in ["prototype", "krangfors_g2"] {
        let m = Machine::load(name, None).unwrap();
        let v = m.resolved_values();
        let poles = v.0["pole.count"];
        let j = if name == "prototype" {
            let p = RimParams::from_values(&v).unwrap();
            SpeedModel::new(&RimModel::new(p), 1.0, 0.0).unwrap().polar_inertia()
        } else {
            v.0["rotor.J_p"]
        };
        let (model, bases) = hydrogenerator::electrical::from_values(&v, poles as usize).unwrap();
        let op = model.synchronous_start(0.9, 1.0, 1.0).unwrap();
        let lin = model.swing_analysis(&bases, j, &op, 1.0, 1.0).unwrap();
        let s_rated = v.0["electrical.rated_power"];
        let w0 = 4.0 * std::f64::consts::PI * 50.0 / poles;
        let rated = s_rated * v.0["electrical.power_factor"] / w0;
        let g = Fmu::new("swing");
        assert_eq!(g.set_string("machine", name), FMI2_OK);
        assert_eq!(g.set_real("T_hyd", rated), FMI2_OK);
        g.init();
        let angle0 = g.get_real("load_angle");
        let h = 0.01;
        let mut samples = Vec::new();
        for k in 0..500 {
            assert_eq!(g.set_real("T_hyd", if k < 5 { 1.1 * rated } else { rated }), FMI2_OK);
            assert_eq!(g.step(k as f64 * h, h), FMI2_OK, "{:?}", g.log.messages());
            if k >= 5 {
                samples.push(((k + 1) as f64 * h, g.get_real("speed") - w0));
            }
        }
        let (f, zeta) = ringing(&samples);
        eprintln!(
            "{name} at rated torque: load angle {:.3} deg el. (operating point of the linearisation {:.3} deg el.), swing {f:.4} Hz, zeta {zeta:.4} (eigenvalue {:.4} Hz, {:.4}), H = {:.3} s",
            angle0.to_degrees(),
            op.delta.to_degrees(),
            lin.frequency,
            lin.damping_ratio,
            0.5 * j * w0 * w0 / s_rated
        );
        assert!(
            (f - lin.frequency).abs() < 0.01 * lin.frequency,
            "{name}: {f} vs {}",
            lin.frequency
        );
        assert!(
            (zeta - lin.damping_ratio).abs() < 0.08 * lin.damping_ratio,
            "{name}: {zeta} vs {}",
            lin.damping_ratio
        );
        assert!((1.0..=2.0).contains(&f) && zeta >= 0.1, "{name}: {f} {zeta}");
        assert!(
            (20.0..=45.0).contains(&angle0.to_degrees()),
            "{name}: {}",
            angle0.to_degrees()
        );
    }
}

#[test]
fn rated_start_shows_no_transient_on_both_default_machines() {
    // From T_hyd = the rated torque and init.V_t = 1 the electrical states, the rotor's lead
    // and E_fd,0 start consistent: over 1 s the load angle, P_el and V_t stay at their start.
    use hydrogenerator::machine::Machine;
    for name in ["prototype", "krangfors_g2"] {
        let v = Machine::load(name, None).unwrap().resolved_values();
        let poles = v.0["pole.count"];
        let w0 = 4.0 * std::f64::consts::PI * 50.0 / poles;
        let rated = v.0["electrical.rated_power"] * v.0["electrical.power_factor"] / w0;
        let g = Fmu::new("rated");
        assert_eq!(g.set_string("machine", name), FMI2_OK);
        assert_eq!(g.set_real("T_hyd", rated), FMI2_OK);
        g.init();
        let start = [g.get_real("load_angle"), g.get_real("P_el"), g.get_real("V_t")];
        let mut worst = [0.0f64; 3];
        for k in 0..100 {
            assert_eq!(g.step(k as f64 * 0.01, 0.01), FMI2_OK, "{name}: {:?}", g.log.messages());
            let now = [g.get_real("load_angle"), g.get_real("P_el"), g.get_real("V_t")];
            for i in 0..3 {
                worst[i] = worst[i].max(((now[i] - start[i]) / start[i]).abs());
            }
        }
        eprintln!(
            "{name}: rated start load angle {:.3} deg el., P_el {:.4e} W, V_t {:.6}, init.E_fd {:.4}; largest relative drift over 1 s {worst:?}",
            start[0].to_degrees(),
            start[1],
            start[2],
            g.get_real("init.E_fd")
        );
        assert!((start[2] - 1.0).abs() < 1e-9, "{name}: V_t {}", start[2]);
        // prototype: exactly 0; krangfors_g2 (rigid rotor with its air-gap field on the
        // bearings): below 1e-7, the rotating magnetic pull's small orbit
        assert!(worst.iter().all(|w| *w < 1e-6), "{name}: {worst:?}");
    }
}

/// How the generator, turbine, governor and grid FMUs are coupled in [`study_run`].
#[derive(Clone, Copy, Debug, PartialEq)]
enum Measure {
    /// Plain zero-order hold: `solver.extrapolate_inputs` = false in every FMU.
    Hold,
    /// Every parameter at its default: the FMUs extrapolate their inputs.
    Extrapolate,
    /// Hold in the FMUs, the master sets first input derivatives (the secant of the outputs it
    /// read at the last two communication points) with fmi2SetRealInputDerivatives.
    Derivatives,
    /// Defaults plus the grid angle: PowerGrid.angle → HydroGenerator.grid.angle with
    /// grid.use_angle = true.
    Angle,
}

/// The study's plant (`frequency_regulation_config`: 70 MW, 10 MW load step at 5 s) as FMUs in
/// a fixed-step Jacobi loop with step `h` up to `stop`: (t, f, P_el) at every communication
/// point.
fn study_run(h: f64, stop: f64, measure: Measure) -> Vec<(f64, f64, f64)> {
    use hydrogenerator::study::{frequency_regulation::Plant, frequency_regulation_config};
    let cfg = frequency_regulation_config();
    let starts = Plant::new(&cfg).unwrap().fmu_start_values(&cfg);
    let g = Fmu::new("study");
    let tu = BlockFmu::new::<Turbine>();
    let gv = BlockFmu::new::<Governor>();
    let gr = BlockFmu::new::<Grid>();
    let parts = [("turbine", &tu), ("governor", &gv), ("grid", &gr)];
    for (comp, var, x) in &starts {
        match *comp {
            "generator" => assert_eq!(g.set_real(var, *x), FMI2_OK, "{var}"),
            c => parts.iter().find(|(n, _)| *n == c).unwrap().1.set(var, *x),
        }
    }
    let hold = matches!(measure, Measure::Hold | Measure::Derivatives);
    if hold {
        assert_eq!(g.set_bool("solver.extrapolate_inputs", false), FMI2_OK);
        for (_, b) in &parts {
            b.set_bool("solver.extrapolate_inputs", false);
        }
    }
    if measure == Measure::Angle {
        assert_eq!(g.set_bool("grid.use_angle", true), FMI2_OK);
    }
    enter_init(&g);
    // (f, P_el, speed, gate, T_hyd, angle) read by the master
    let read = || {
        [
            gr.get("f"),
            g.get_real("P_el"),
            g.get_real("speed"),
            gv.get("gate"),
            tu.get("T_hyd"),
            gr.get("angle"),
        ]
    };
    let set = |u: &[f64; 6], du: Option<&[f64; 6]>| {
        assert_eq!(g.set_real("f_grid", u[0]), FMI2_OK);
        assert_eq!(g.set_real("T_hyd", u[4]), FMI2_OK);
        if measure == Measure::Angle {
            assert_eq!(g.set_real("grid.angle", u[5]), FMI2_OK);
        }
        gr.set("P_gen", u[1]);
        tu.set("speed", u[2]);
        tu.set("gate", u[3]);
        gv.set("speed", u[2]);
        if let Some(du) = du {
            gen_derivative(&g, "f_grid", du[0]);
            gen_derivative(&g, "T_hyd", du[4]);
            gr.set_derivative("P_gen", du[1]);
            tu.set_derivative("speed", du[2]);
            tu.set_derivative("gate", du[3]);
            gv.set_derivative("speed", du[2]);
        }
    };
    for _ in 0..3 {
        set(&read(), None);
    }
    exit_init(&g);
    for (_, b) in &parts {
        b.exit();
    }
    let n = (stop / h).round() as usize;
    let mut out = Vec::with_capacity(n + 1);
    let mut prev = read();
    out.push((0.0, prev[0], prev[1]));
    for k in 0..n {
        let t = k as f64 * h;
        let u = read();
        let du: [f64; 6] = std::array::from_fn(|i| if k == 0 { 0.0 } else { (u[i] - prev[i]) / h });
        set(&u, (measure == Measure::Derivatives).then_some(&du));
        prev = u;
        assert_eq!(g.step(t, h), FMI2_OK, "{:?}", g.log.messages());
        for (_, b) in &parts {
            b.step(t, h);
        }
        let y = read();
        out.push(((k + 1) as f64 * h, y[0], y[1]));
    }
    out
}

/// The largest deviation of f and P_el of `run` from `reference` (sampled at 1 ms) at the
/// run's communication points, relative to the reference's largest excursion from its start.
fn deviation(run: &[(f64, f64, f64)], reference: &[(f64, f64, f64)]) -> (f64, f64) {
    let (f0, p0) = (reference[0].1, reference[0].2);
    let scale_f = reference.iter().fold(0.0f64, |m, r| m.max((r.1 - f0).abs()));
    let scale_p = reference.iter().fold(0.0f64, |m, r| m.max((r.2 - p0).abs()));
    let (mut ef, mut ep) = (0.0f64, 0.0f64);
    for (t, f, p) in run {
        let r = &reference[(t / 1e-3).round() as usize];
        ef = ef.max((f - r.1).abs());
        ep = ep.max((p - r.2).abs());
    }
    (ef / scale_f, ep / scale_p)
}

#[test]
#[ignore = "a measurement (about 3 min): cargo test --release --test plant_fmus -- --ignored --nocapture"]
fn coupling_error_table() {
    // The coupling error of the study's plant at 1–50 ms for each measure: against the
    // monolithic reference (Rust, trapezoidal coupling iterated, 1 ms) and against the same
    // measure's own 1 ms run.
    use hydrogenerator::study::{frequency_regulation::Plant, frequency_regulation_config};
    let stop: f64 = 20.0;
    let mut p = Plant::new(&frequency_regulation_config()).unwrap();
    let mut reference = vec![(0.0, p.signals().f, p.signals().p_el)];
    for k in 1..=(stop / 1e-3).round() as usize {
        p.step_coupled(1e-3).unwrap();
        reference.push((k as f64 * 1e-3, p.signals().f, p.signals().p_el));
    }
    let dip = reference.iter().fold(0.0f64, |m, r| m.max(50.0 - r.1));
    println!("MEASURE|coupling|monolithic reference: frequency dip {dip:.4} Hz");
    for measure in [
        Measure::Hold,
        Measure::Extrapolate,
        Measure::Derivatives,
        Measure::Angle,
    ] {
        let own = study_run(1e-3, stop, measure);
        for ms in [1.0, 10.0, 20.0, 50.0] {
            let run = if ms == 1.0 {
                own.clone()
            } else {
                study_run(ms * 1e-3, stop, measure)
            };
            let (ef, ep) = deviation(&run, &reference);
            let (of, op) = deviation(&run, &own);
            println!(
                "MEASURE|coupling|{measure:?}|{ms} ms|vs reference: f {:.3} %, P_el {:.3} %|vs own 1 ms: f {:.3} %, P_el {:.3} %",
                100.0 * ef,
                100.0 * ep,
                100.0 * of,
                100.0 * op
            );
        }
    }
}

#[test]
fn input_derivatives_ramp_the_input_over_the_step() {
    // fmi2SetRealInputDerivatives: T_hyd with the derivative r over one 0.2 s step agrees with
    // the same ramp sampled at 1 ms (to the fine run's own first-order hold error), far better
    // than the held input does.
    let w0 = 4.0 * std::f64::consts::PI * 50.0 / 52.0;
    let t0 = 111.1e6 * 0.9 / w0;
    let (h, r) = (0.2, 0.5 * t0);
    let run = |ramp: Option<f64>, sub: usize| {
        let g = Fmu::new("ramp");
        assert_eq!(g.set_bool("solver.extrapolate_inputs", false), FMI2_OK);
        assert_eq!(g.set_real("T_hyd", t0), FMI2_OK);
        g.init();
        let dt = h / sub as f64;
        for k in 0..sub {
            let t = k as f64 * dt;
            match ramp {
                Some(r) if sub == 1 => gen_derivative(&g, "T_hyd", r),
                // the fine run: the ramp at the middle of each sub-step, held
                Some(r) => assert_eq!(g.set_real("T_hyd", t0 + r * (t + 0.5 * dt)), FMI2_OK),
                None => {}
            }
            assert_eq!(g.step(t, dt), FMI2_OK, "{:?}", g.log.messages());
        }
        g.get_real("speed") - w0
    };
    let fine = run(Some(r), 200);
    let ramped = run(Some(r), 1);
    let held = run(None, 1);
    eprintln!("slip after 0.2 s of a T_hyd ramp: fine {fine:.6e}, derivative {ramped:.6e}, held {held:.6e} rad/s");
    assert!(held.abs() < 1e-12, "{held}");
    assert!((ramped - fine).abs() < 1e-3 * fine.abs(), "{ramped} vs {fine}");
}

#[test]
fn grid_angle_input_is_followed_with_use_angle() {
    // grid.use_angle: the grid voltage's angle θ = 2π Δf t (in the frame turning at the rated
    // 50 Hz) with f_grid left at 50 Hz — the rotor locks to 50 + Δf Hz through the angle
    // alone; without use_angle the same input is ignored.
    let df = 0.05;
    let run = |use_angle: bool| {
        let g = Fmu::new("angle");
        assert_eq!(g.set_bool("grid.use_angle", use_angle), FMI2_OK);
        assert_eq!(g.set_real("T_hyd", 6e6), FMI2_OK);
        g.init();
        let a0 = g.get_real("load_angle");
        let h = 0.01;
        for k in 0..1500 {
            let t = k as f64 * h;
            assert_eq!(g.set_real("grid.angle", 2.0 * std::f64::consts::PI * df * t), FMI2_OK);
            assert_eq!(g.step(t, h), FMI2_OK, "{:?}", g.log.messages());
        }
        (g.get_real("speed"), g.get_real("load_angle") - a0)
    };
    let w = |f: f64| 4.0 * std::f64::consts::PI * f / 52.0;
    let (speed, drift) = run(true);
    eprintln!(
        "grid.angle at +{df} Hz: speed {speed:.6} rad/s (synchronous {:.6}), load angle change {drift:.2e} rad",
        w(50.0 + df)
    );
    assert!((speed - w(50.0 + df)).abs() < 1e-4 * w(50.0), "{speed}");
    // the rotor follows at a constant lead (the damper torque of the slip: a small change)
    assert!(drift.abs() < 0.05, "{drift}");
    let (speed, drift) = run(false);
    assert!(
        (speed - w(50.0)).abs() < 1e-9 * w(50.0) && drift.abs() < 1e-9,
        "{speed} {drift}"
    );
}
