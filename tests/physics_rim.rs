//! Physics of the flexible-rim model (Paper B): invariances, closed forms, convergence,
//! energy, and the comparison with Paper B's tables. Lines starting with `VALIDATION|` are the
//! source of `docs/validation/paper-b.md` (`cargo test --release --test physics_rim --
//! --nocapture | grep VALIDATION`).

use hydrogenerator::analysis::rim_modes::{self, RimMode};
use hydrogenerator::machine::Machine;
use hydrogenerator::mechanics::rim::{continuum, dof, spec, RimModel, RimParams};
use hydrogenerator::params::ParamValues;
use hydrogenerator::sim::rim::RimSim;
use hydrogenerator::sim::{Inputs, MachineSim, SolverSettings};

fn prototype(set: &[(&str, f64)]) -> ParamValues {
    let mut v = Machine::load("prototype", None).unwrap().effective_values();
    for s in hydrogenerator::sim::common_specs() {
        v.0.entry(s.name.to_string()).or_insert(s.default);
    }
    for (k, x) in set {
        v.set(k, *x);
    }
    v
}

fn model(set: &[(&str, f64)]) -> RimModel {
    RimModel::new(RimParams::from_values(&prototype(set)).unwrap_or_else(|e| panic!("{set:?}: {e}")))
}

fn rel(a: f64, b: f64) -> f64 {
    (a - b) / b
}

/// Distinct ring frequencies of the free ring (degenerate pairs merged), rigid modes dropped.
fn ring_distinct(f: &[f64]) -> Vec<f64> {
    let mut out: Vec<f64> = Vec::new();
    for &x in f.iter().filter(|x| **x > 1e-3) {
        if out.last().is_none_or(|l| (x - l).abs() > 1e-6 * x) {
            out.push(x);
        }
    }
    out
}

#[test]
fn free_ring_against_table_d1_and_continuum_and_convergence() {
    let table_model = [22.3055, 62.0328, 116.2968, 182.9895, 202.717, 260.0831];
    let table_theory = [22.5869, 63.8855, 122.4948, 198.1004, 203.1117, 290.6092];
    let labels = [
        "bending n=2",
        "bending n=3",
        "bending n=4",
        "bending n=5",
        "extensional n=0",
        "bending n=6",
    ];
    let m1 = model(&[]);
    let s = m1.p.section();
    let cont = [
        continuum::ring_frequencies(&s, 2, 0.0, false)[0],
        continuum::ring_frequencies(&s, 3, 0.0, false)[0],
        continuum::ring_frequencies(&s, 4, 0.0, false)[0],
        continuum::ring_frequencies(&s, 5, 0.0, false)[0],
        continuum::ring_frequencies(&s, 0, 0.0, false)[1],
        continuum::ring_frequencies(&s, 6, 0.0, false)[0],
    ];
    let mut fe = Vec::new();
    for e in [1.0, 2.0, 4.0] {
        let m = model(&[(spec::RIM_ELEMENTS_PER_POLE.name, e)]);
        let all = rim_modes::free_ring_frequencies(&m);
        // three rigid-body modes at 0 Hz (two translations, one rotation)
        assert!(all[..3].iter().all(|f| *f < 1e-3), "{:?}", &all[..4]);
        assert!(all[3] > 20.0);
        fe.push(ring_distinct(&all)[..6].to_vec());
    }
    println!("VALIDATION|free ring|mode|Paper B model|thin ring (Hoppe)|continuum Timoshenko|FE e=1|FE e=2|FE e=4|e=1 vs paper|e=1 vs continuum");
    for i in 0..6 {
        println!(
            "VALIDATION|free ring|{}|{:.4}|{:.4}|{:.4}|{:.4}|{:.4}|{:.4}|{:+.2} %|{:+.3} %",
            labels[i],
            table_model[i],
            table_theory[i],
            cont[i],
            fe[0][i],
            fe[1][i],
            fe[2][i],
            100.0 * rel(fe[0][i], table_model[i]),
            100.0 * rel(fe[0][i], cont[i])
        );
        assert!(rel(fe[0][i], table_model[i]).abs() < 0.01, "{} vs paper", labels[i]);
        assert!(rel(fe[0][i], cont[i]).abs() < 0.005, "{} vs continuum", labels[i]);
        assert!(rel(fe[2][i], cont[i]).abs() < 0.0005, "{} e=4 vs continuum", labels[i]);
        // doubling the elements per pole changes the ring frequencies by < 0.5 %
        assert!(rel(fe[1][i], fe[0][i]).abs() < 0.005 && rel(fe[2][i], fe[1][i]).abs() < 0.005);
        // the continuum is approached monotonically from above (consistent mass)
        assert!(fe[0][i] >= fe[1][i] - 1e-9 && fe[1][i] >= fe[2][i] - 1e-9 && fe[2][i] >= cont[i] - 1e-6);
    }
    // K_extra (paper compatibility) lowers the bending frequencies
    let mx = model(&[(spec::RIM_PAPER_K_EXTRA.name, 1.0)]);
    let fx = ring_distinct(&rim_modes::free_ring_frequencies(&mx));
    println!(
        "VALIDATION|free ring K_extra|n=2..6 with rim.paper_k_extra|{:.4}|{:.4}|{:.4}|{:.4}|{:.4}|{:.4}",
        fx[0], fx[1], fx[2], fx[3], fx[4], fx[5]
    );
    assert!(fx[0] < fe[0][0]);
}

fn modes_at(m: &RimModel, f_grid: f64, exc: f64) -> Vec<RimMode> {
    let mats = m.matrices(m.p.speed(f_grid), exc).unwrap();
    rim_modes::modes(m, &mats).unwrap()
}

/// The oscillating modes (rotating frame), one per degenerate pair at f_e = 0.
fn oscillating(ms: &[RimMode]) -> Vec<&RimMode> {
    let mut out: Vec<&RimMode> = Vec::new();
    for m in ms.iter().filter(|m| !m.overdamped && m.frequency_hz > 0.05) {
        if out
            .last()
            .is_none_or(|l: &&RimMode| (m.frequency_hz - l.frequency_hz).abs() > 1e-5 * m.frequency_hz)
        {
            out.push(m);
        }
    }
    out
}

#[test]
fn tables_2_and_3_modes_at_0_and_50_hz() {
    // Paper B Table 3 (plates as Table 1), f_e = 0: oscillating modes 2-10 (mode 1 overdamped)
    let t3 = [
        6.4290, 77.8524, 79.4813, 105.9875, 112.3281, 152.7118, 168.7660, 210.0542, 274.5743,
    ];
    let t3_50 = [
        6.1435, 76.8078, 78.1556, 105.1497, 110.5803, 152.0225, 168.7974, 206.1946, 274.0760,
    ];
    // Table 2 (plates 1e3 N/m), f_e = 0
    let t2 = [6.5263, 18.6244, 50.7849, 94.2805, 146.9008, 168.5105, 206.7939];
    for (name, table, table50, set) in [
        // Table 3's f_e = 0 column equals Table 4's "no radial magnetic stiffness" column:
        // Tables 2 and 3 are without k_mδ (the tangential k_mt is in: mode 2 is the twist on it)
        (
            "Table 3",
            &t3[..],
            Some(&t3_50[..]),
            vec![(spec::RIM_STRUCT_DAMPING.name, 0.0), (spec::MAG_K_RADIAL.name, 0.0)],
        ),
        (
            "Table 2",
            &t2[..],
            None,
            vec![
                (spec::RIM_STRUCT_DAMPING.name, 0.0),
                (spec::MAG_K_RADIAL.name, 0.0),
                (spec::PLATES_K_RADIAL.name, 1e3),
                (spec::PLATES_K_TANGENTIAL.name, 1e3),
            ],
        ),
    ] {
        let m = model(&set);
        let ms0 = modes_at(&m, 0.0, 1.0);
        let ms50 = modes_at(&m, 50.0, 1.0);
        let osc0 = oscillating(&ms0);
        println!("VALIDATION|{name}|paper f_e=0|product f_e=0|kind, n|difference|product f_e=50 (rotor frame, nearest)|paper f_e=50");
        for (i, &f) in table.iter().enumerate() {
            let best = osc0
                .iter()
                .min_by(|a, b| (a.frequency_hz - f).abs().total_cmp(&(b.frequency_hz - f).abs()))
                .unwrap();
            let near50 = ms50
                .iter()
                .filter(|x| x.kind == best.kind && x.wave_number == best.wave_number && !x.overdamped)
                .min_by(|a, b| {
                    (a.frequency_hz - best.frequency_hz)
                        .abs()
                        .total_cmp(&(b.frequency_hz - best.frequency_hz).abs())
                })
                .map(|x| x.frequency_hz)
                .unwrap_or(f64::NAN);
            println!(
                "VALIDATION|{name}|{f:.4}|{:.4}|{} n={}|{:+.2} %|{:.4}|{}",
                best.frequency_hz,
                best.kind,
                best.wave_number,
                100.0 * rel(best.frequency_hz, f),
                near50,
                table50.map(|t| format!("{:.4}", t[i])).unwrap_or_else(|| "-".into())
            );
            if best.kind.ends_with("twist") {
                twist_check(&m, best, f);
            } else {
                assert!(
                    rel(best.frequency_hz, f).abs() < 0.06,
                    "{name}: {f} Hz mode at {}",
                    best.frequency_hz
                );
            }
        }
    }
}

/// The twist modes differ from the paper by design; prove the cause. Product: the tangential
/// magnetic force acts on the pole face (moment arm R_p) and the poles' inertia is the true
/// m_p (R + d_p)² + J_p. Paper B: force on the rim node (arm R), lumped inertia m_p (R² + d_p²) + J_p ([PaperB, App. B]).
/// Rigid twist of the rim (plates soft) or of the whole rotor (plates stiff) on n k_mt.
fn twist_check(m: &RimModel, mode: &RimMode, paper: f64) {
    let p = &m.p;
    let n = p.pole_count as f64;
    let s = p.section();
    let rim = s.rho * s.area * 2.0 * std::f64::consts::PI * p.rim_radius;
    let rim_j = rim * p.rim_radius.powi(2) + s.rho * s.inertia * 2.0 * std::f64::consts::PI * p.rim_radius;
    let hub_j = if mode.kind == "hub_twist" { p.hub_j } else { 0.0 };
    let j_true = hub_j + rim_j + n * (p.pole_mass * (p.rim_radius + p.pole_offset).powi(2) + p.pole_j);
    let j_lumped = hub_j + rim_j + n * (p.pole_mass * (p.rim_radius.powi(2) + p.pole_offset.powi(2)) + p.pole_j);
    let f = |k: f64, j: f64| (k / j).sqrt() / (2.0 * std::f64::consts::PI);
    let ours = f(n * p.mag_k_tangential * p.pole_face_radius.powi(2), j_true);
    let printed = f(n * p.mag_k_tangential * p.rim_radius.powi(2), j_lumped);
    println!(
        "VALIDATION|twist|{}|paper {paper:.4}|product {:.4}|closed form (face, true inertia) {ours:.4}|closed form (Paper B: node, lumped) {printed:.4}|hub.J used {hub_j:.4e}",
        mode.kind, mode.frequency_hz
    );
    assert!(
        rel(mode.frequency_hz, ours).abs() < 0.01,
        "{} vs {ours}",
        mode.frequency_hz
    );
    if hub_j == 0.0 {
        // soft plates: no unknown hub inertia, Paper B's own formula reproduces the paper
        assert!(rel(printed, paper).abs() < 0.005, "{printed} vs {paper}");
    }
}

#[test]
fn table_4_radial_magnetic_stiffness_lowers_bending_modes() {
    let m = model(&[(spec::RIM_STRUCT_DAMPING.name, 0.0)]);
    let m0 = model(&[(spec::RIM_STRUCT_DAMPING.name, 0.0), (spec::MAG_K_RADIAL.name, 0.0)]);
    let with = oscillating(&modes_at(&m, 0.0, 1.0))
        .iter()
        .map(|x| x.frequency_hz)
        .collect::<Vec<_>>();
    let without = oscillating(&modes_at(&m0, 0.0, 1.0))
        .iter()
        .map(|x| x.frequency_hz)
        .collect::<Vec<_>>();
    let paper = [
        (77.8524, 77.3908),
        (79.4813, 79.0471),
        (105.9875, 105.6478),
        (152.7118, 152.4794),
        (210.0542, 209.8888),
    ];
    println!("VALIDATION|Table 4|paper without|paper with|paper change|product without|product with|product change");
    // the product mode nearest to each of the paper's five bending modes
    let ring_idx: Vec<usize> = paper
        .iter()
        .map(|(pw, _)| {
            (0..without.len())
                .min_by(|&a, &b| (without[a] - pw).abs().total_cmp(&(without[b] - pw).abs()))
                .unwrap()
        })
        .collect();
    for (k, &i) in ring_idx.iter().enumerate() {
        let (pw, pm) = paper[k];
        println!(
            "VALIDATION|Table 4|{pw:.4}|{pm:.4}|{:+.2} %|{:.4}|{:.4}|{:+.2} %",
            100.0 * rel(pm, pw),
            without[i],
            with[i],
            100.0 * rel(with[i], without[i])
        );
        assert!(
            with[i] < without[i],
            "negative radial magnetic stiffness must lower the frequency"
        );
        assert!(rel(with[i], without[i]).abs() < 0.02);
    }
}

/// The prototype with extra machine-file text (e.g. `[shapes...]`) and parameter overrides:
/// parameters as the FMU resolves them, shapes from the file.
fn prototype_with(extra: &str, set: &[(&str, f64)]) -> (ParamValues, RimParams) {
    let base = hydrogenerator::machine::PRESETS
        .iter()
        .find(|(n, _)| *n == "prototype")
        .unwrap()
        .1;
    let mach = Machine::parse(&format!("{base}\n{extra}\n"), "test.toml").unwrap();
    let mut v = mach.effective_values();
    for s in hydrogenerator::sim::common_specs() {
        v.0.entry(s.name.to_string()).or_insert(s.default);
    }
    for (k, x) in set {
        v.set(k, *x);
    }
    let p = RimParams::from_values(&v).unwrap().with_shapes(&mach.shapes);
    (v, p)
}

fn sim_with(extra: &str, set: &[(&str, f64)]) -> RimSim {
    let (v, p) = prototype_with(extra, set);
    RimSim::new(p, SolverSettings::from_values(&v).unwrap()).unwrap()
}

fn sim(set: &[(&str, f64)]) -> RimSim {
    let v = prototype(set);
    RimSim::new(
        RimParams::from_values(&v).unwrap(),
        SolverSettings::from_values(&v).unwrap(),
    )
    .unwrap()
}

#[test]
fn table_5_radial_expansion_at_50_hz() {
    println!("VALIDATION|Table 5|case|paper pole 1 [mm]|product pole 1 [mm]|product mean over rim [mm]|difference");
    for (exc, paper) in [(0.0, 0.54), (1.0, 0.58)] {
        let mut s = sim(&[]);
        let inputs = Inputs {
            f_grid: 50.0,
            excitation: exc,
            ..Default::default()
        };
        s.initialize(0.0, &inputs).unwrap();
        let o = s.outputs();
        println!(
            "VALIDATION|Table 5|{}|{paper:.2}|{:.4}|{:.4}|{:+.1} %",
            if exc == 0.0 {
                "no magnetic force"
            } else {
                "with magnetic force"
            },
            o.pole_dr * 1e3,
            s.model.mean_radial(&s.state().q) * 1e3,
            100.0 * rel(o.pole_dr * 1e3, paper)
        );
        // the paper gives two digits: agreement within its rounding plus 1 %
        assert!((o.pole_dr * 1e3 - paper).abs() < 0.005 + 0.01 * paper, "{}", o.pole_dr);
        assert!(
            (o.rim_expansion - o.pole_dr).abs() < 1e-3 * o.pole_dr,
            "uniform rim: every pole alike"
        );
    }
}

#[test]
fn bearing_translation_frequency_with_stiff_plates() {
    let m = model(&[
        (spec::PLATES_K_RADIAL.name, 1e13),
        (spec::PLATES_K_TANGENTIAL.name, 1e13),
        (spec::BEARING_C.name, 0.0),
        (spec::RIM_STRUCT_DAMPING.name, 0.0),
    ]);
    let ms = modes_at(&m, 0.0, 0.0);
    let f = ms
        .iter()
        .find(|x| x.kind == "hub_translation" && x.frequency_hz > 1.0)
        .unwrap()
        .frequency_hz;
    let expect = (m.p.bearing_k / m.p.total_mass()).sqrt() / (2.0 * std::f64::consts::PI);
    println!("VALIDATION|bearing translation|sqrt(k/m_total)/2pi|{expect:.4}|product|{f:.4}|Paper B text|13.73");
    assert!(rel(f, expect).abs() < 2e-3, "{f} vs {expect}");
}

#[test]
fn electrical_torque_balances_turbine_torque_at_steady_state() {
    let mut s = sim(&[]);
    let inputs = Inputs {
        t_hyd: 2.0e6,
        ..Default::default()
    };
    s.initialize(0.0, &inputs).unwrap();
    let o = s.outputs();
    // the synchronous operating point solves T_el = T_hyd with the rim at equilibrium
    assert!(rel(o.t_el, 2.0e6).abs() < 1e-12, "{}", o.t_el);
    // the load angle: rigid twist w = T/(n k_mt R_p) at every pole face, relative to the field
    let p = &s.model.p;
    let w = 2.0e6 / (p.pole_count as f64 * p.mag_k_tangential * p.pole_face_radius);
    let face = o.pole_dalpha + (p.pole_face_radius - p.rim_radius) * s.to_field_frame(&s.state().q)[dof::psi(0)];
    assert!(rel(face, w).abs() < 0.02, "{face} vs {w}");
    // the constant-speed model with the torque as a load on the hub twist agrees
    let mats = s.matrices(&inputs).unwrap();
    let mut f = mats.f_const.clone();
    f[dof::TWIST] += 2.0e6;
    let u_old = hydrogenerator::solver::bordered_banded::BorderedLu::new(&mats.k)
        .unwrap()
        .solve(&f);
    let u_new = s.to_field_frame(&s.state().q);
    let d = (&u_old - &u_new).norm() / u_old.norm();
    println!("VALIDATION|operating point|T_hyd 2 MN m: |u(speed model, field frame) - u(constant-speed model)| / |u||{d:.2e}");
    assert!(d < 1e-4, "{d:e}");
}

#[test]
fn undamped_free_vibration_conserves_energy_and_angular_momentum() {
    // Free rotor (breaker open, T_hyd = 0), no damping, spinning at the grid speed and
    // magnetised: the stator-frame energy T + V and the angular momentum H are invariants of
    // the equations. The trapezoidal rule (ρ∞ = 1) keeps both to the Newton tolerance of the
    // step (1e-9 of the acceleration) at either step size: the nonlinear terms are weak.
    for h in [2e-4, 1e-4] {
        let set = [
            (spec::BEARING_C.name, 0.0),
            (spec::RIM_STRUCT_DAMPING.name, 0.0),
            ("solver.rho_inf", 1.0),
            ("solver.max_step", h),
            ("init.speed", 4.0 * std::f64::consts::PI * 50.0 / 52.0),
        ];
        let mut s = sim(&set);
        let inputs = Inputs {
            breaker: false,
            ..Default::default()
        };
        s.initialize(0.0, &inputs).unwrap();
        let mut q = s.state().q.clone();
        let mut v = s.state().v.clone();
        for i in 0..s.model.nr {
            q[dof::u(i)] += 1e-4 * (3.0 * i as f64).cos();
            v[dof::v(i)] += 1e-3 * (2.0 * i as f64).sin();
        }
        q[dof::XI] += 5e-5;
        let (t_s, v_s) = s.energy();
        s.set_state(q, v).unwrap();
        let (t0, v0) = s.energy();
        let h0 = s.angular_momentum();
        let perturbation = (t0 + v0) - (t_s + v_s);
        for _ in 0..20 {
            s.step(0.01, &inputs).unwrap();
        }
        let (t1, v1) = s.energy();
        let de = ((t1 + v1) - (t0 + v0)) / perturbation;
        let dh = (s.angular_momentum() - h0) / h0;
        println!("VALIDATION|free rotor invariants|h = {h:e} s, 0.2 s, rho_inf = 1|energy drift / perturbation energy {de:.2e}|angular momentum drift {dh:.2e}");
        assert!(de.abs() < 1e-8 && dh.abs() < 1e-12, "{de:e} {dh:e}");
    }
}

#[test]
fn steady_start_is_a_periodic_state_with_eccentricity_and_stator_shape() {
    let set = [
        (spec::STATOR_ECC_X.name, 1e-3),
        (spec::UNBALANCE_MASS.name, 50.0),
        (spec::UNBALANCE_RADIUS.name, 4.0),
        ("solver.max_step", 2e-4),
    ];
    // stator ovality 1e-4 cos(2α − 0.3) m on both edges
    let (c, sn) = (1e-4 * 0.3f64.cos(), 1e-4 * 0.3f64.sin());
    let shape = format!(
        "[shapes.stator.upper]\nharmonics = [[2, {c:e}, {sn:e}]]\n[shapes.stator.lower]\nharmonics = [[2, {c:e}, {sn:e}]]"
    );
    let mut s = sim_with(&shape, &set);
    let inputs = Inputs {
        f_grid: 50.0,
        excitation: 1.0,
        ..Default::default()
    };
    s.initialize(0.0, &inputs).unwrap();
    let mats = s.matrices(&inputs).unwrap();
    let mut worst = 0.0f64;
    let scale = s.state().q.norm();
    for _ in 0..50 {
        s.step(0.01, &inputs).unwrap();
        // the constant-speed model's periodic state, in its coordinates (stator-field frame)
        let (u, _) = RimSim::steady_state(&mats, s.field_angle()).unwrap();
        worst = worst.max((&s.to_field_frame(&s.state().q) - u).norm() / scale);
    }
    println!("VALIDATION|steady start|max deviation from the periodic state over 0.5 s / |u||{worst:.2e}");
    assert!(worst < 1e-3, "{worst:e}");
    let o = s.outputs();
    assert!(o.airgap_min < s.model.p.air_gap() && o.airgap_min > 0.0);
}

#[test]
fn save_load_round_trip_reproduces_the_run() {
    let mut a = sim(&[("solver.max_step", 1e-3)]);
    let inputs = Inputs {
        f_grid: 50.0,
        excitation: 1.0,
        ..Default::default()
    };
    a.initialize(0.0, &inputs).unwrap();
    a.step(0.01, &inputs).unwrap();
    let mut w = hydrogenerator::bytes::Writer::default();
    a.save(&mut w);
    let bytes = w.0;
    let mut b = sim(&[("solver.max_step", 1e-3)]);
    b.initialize(0.0, &inputs).unwrap();
    b.load(&mut hydrogenerator::bytes::Reader::new(&bytes)).unwrap();
    a.step(0.01, &inputs).unwrap();
    b.step(0.01, &inputs).unwrap();
    assert_eq!(a.outputs(), b.outputs());
}

#[test]
fn spinning_free_ring_matches_continuum_with_coriolis_softening_and_hoop_tension() {
    // Free ring spinning at Ω (no poles, plates, bearings, magnetics): rotating-frame ring
    // frequencies against the continuum with Coriolis, softening and hoop prestress.
    let set = [
        (spec::POLE_MASS.name, 0.0),
        (spec::POLE_J.name, 0.0),
        (spec::PLATES_COUNT.name, 0.0),
        (spec::BEARING_K.name, 0.0),
        (spec::BEARING_C.name, 0.0),
        (spec::RIM_STRUCT_DAMPING.name, 0.0),
        (spec::MAG_K_RADIAL.name, 0.0),
        (spec::MAG_K_TANGENTIAL.name, 0.0),
        (spec::MAG_PRELOAD.name, 0.0),
        (spec::RIM_ELEMENTS_PER_POLE.name, 2.0),
    ];
    let m = model(&set);
    let f_grid = 400.0; // Ω = 96.7 rad/s: Coriolis splits of several Hz
    let omega = m.p.speed(f_grid);
    let ms = modes_at(&m, f_grid, 0.0);
    let s = m.p.section();
    println!("VALIDATION|spinning free ring|Omega [rad/s]|{omega:.3}|n|continuum backward/forward|product");
    for n in 2..=5u32 {
        // (prestress of the expanded ring, as the FE linearises about its static state; the
        // first-order ρAΩ²R² differs by ρΩ²R²/E = 0.6 % here)
        let c = continuum::ring_frequencies_prestressed(&s, n, omega, continuum::spinning_hoop_force(&s, omega));
        let c0 = continuum::ring_frequencies(&s, n, 0.0, true);
        let prod: Vec<f64> = ms
            .iter()
            .filter(|x| x.kind == "ring_bending" && x.wave_number == n as usize)
            .map(|x| x.frequency_hz)
            .collect();
        // the two flexural branches (lowest two of the continuum)
        for &fc in &c[..2] {
            let best = prod
                .iter()
                .copied()
                .min_by(|a, b| (a - fc).abs().total_cmp(&(b - fc).abs()))
                .unwrap();
            assert!(rel(best, fc).abs() < 2e-3, "n={n}: continuum {fc} product {best}");
        }
        assert!((c[1] - c[0]) > 0.01 * c0[0], "Coriolis must split the pair");
        println!(
            "VALIDATION|spinning free ring|n={n}|at rest {:.4}|continuum {:.4} / {:.4}|product {}",
            c0[0],
            c[0],
            c[1],
            prod.iter().map(|x| format!("{x:.4}")).collect::<Vec<_>>().join(" / ")
        );
    }
    // without the hoop tension the same ring is softer
    let m0 = model(&[&set[..], &[(spec::RIM_GEOMETRIC.name, 0.0)]].concat());
    let ms0 = modes_at(&m0, f_grid, 0.0);
    let f2 = |ms: &[RimMode]| {
        ms.iter()
            .find(|x| x.kind == "ring_bending" && x.wave_number == 2)
            .unwrap()
            .frequency_hz
    };
    let cn = continuum::ring_frequencies(&s, 2, omega, false)[0];
    assert!(
        f2(&ms0) < f2(&ms) && rel(f2(&ms0), cn).abs() < 2e-3,
        "{} {} {cn}",
        f2(&ms0),
        f2(&ms)
    );
}

/// Max, min, mean of a sampled signal.
fn stats(x: &[f64]) -> (f64, f64, f64) {
    let mx = x.iter().copied().fold(f64::NEG_INFINITY, f64::max);
    let mn = x.iter().copied().fold(f64::INFINITY, f64::min);
    (mx, mn, x.iter().sum::<f64>() / x.len() as f64)
}

#[test]
fn table_5_static_eccentricity_columns_from_the_periodic_steady_state() {
    // Paper B Table 5 (pole 1; poles 3, 25, 26 identical in the paper): max/min/mean radial
    // displacement [mm] for x_s = 0, 1, 2 mm without and with the radial magnetic force.
    let paper = [
        (
            "no radial magnetic force",
            [(0.54, 0.54, 0.54), (0.55, 0.54, 0.54), (0.55, 0.53, 0.54)],
        ),
        (
            "with radial magnetic force",
            [(0.58, 0.58, 0.58), (0.59, 0.57, 0.58), (0.60, 0.56, 0.58)],
        ),
    ];
    println!("VALIDATION|Table 5 eccentric|case|x_s [mm]|pole|paper max/min/mean [mm]|product max/min/mean [mm]");
    for (case, rows) in paper {
        let radial_off = case.starts_with("no");
        let mut spread_prev = -1.0;
        for (k, xs) in [0.0, 1e-3, 2e-3].into_iter().enumerate() {
            let mut set = vec![(spec::STATOR_ECC_X.name, xs)];
            if radial_off {
                set.push((spec::MAG_K_RADIAL.name, 0.0));
                set.push((spec::MAG_PRELOAD.name, 0.0));
            }
            let m = model(&set);
            let mats = m.matrices(m.p.speed(50.0), 1.0).unwrap();
            for pole in [0usize, 2, 24, 25] {
                let node = m.p.pole_node(pole);
                let u: Vec<f64> = (0..72)
                    .map(|i| {
                        let th = 2.0 * std::f64::consts::PI * i as f64 / 72.0;
                        RimSim::steady_state(&mats, th).unwrap().0[dof::u(node)] * 1e3
                    })
                    .collect();
                let (mx, mn, mean) = stats(&u);
                let p = rows[k];
                println!(
                    "VALIDATION|Table 5 eccentric|{case}|{}|{}|{:.2} / {:.2} / {:.2}|{mx:.4} / {mn:.4} / {mean:.4}",
                    xs * 1e3,
                    pole + 1,
                    p.0,
                    p.1,
                    p.2
                );
                assert!(
                    (mean - p.2).abs() < 0.005 + 0.01 * p.2,
                    "{case} x_s={xs}: mean {mean} vs {}",
                    p.2
                );
                if pole == 0 {
                    let spread = mx - mn;
                    if radial_off {
                        // without magnetic force nothing sees the stator: no effect of x_s
                        assert!(spread < 1e-6, "{spread}");
                    } else {
                        assert!(spread > spread_prev, "spread must grow with the eccentricity");
                        spread_prev = spread;
                    }
                }
            }
        }
    }
}

#[test]
fn table_6_tangential_oscillation_is_the_start_up_twist_transient() {
    // Paper B Table 6: tangential displacement ±0.32 mm (no radial magnetic force) and
    // ±0.34 mm (with), mean 0, for the centred rotor. A centred uniform machine has no
    // tangential motion in its steady state; a run started from rest (the centrifugal and
    // magnetic loads applied suddenly) rings the rigid twist mode on k_mt: the rim expands,
    // angular momentum pushes it back (Coriolis), the tangential magnetic spring pulls it on.
    println!("VALIDATION|Table 6|case|pole|paper [mm]|product max/min/mean over 0.2-2 s [mm]");
    let mut amp = Vec::new();
    for (case, paper, radial) in [
        ("no radial magnetic force", 0.32, false),
        ("with radial magnetic force", 0.34, true),
    ] {
        let mut set = vec![
            (hydrogenerator::sim::spec::STEADY_START.name, 0.0),
            (spec::PROBE_POLE.name, 25.0),
        ];
        if !radial {
            set.push((spec::MAG_K_RADIAL.name, 0.0));
            set.push((spec::MAG_PRELOAD.name, 0.0));
        }
        let mut s = sim(&set);
        let inputs = Inputs {
            f_grid: 50.0,
            excitation: 1.0,
            ..Default::default()
        };
        s.initialize(0.0, &inputs).unwrap();
        let mut v = Vec::new();
        for i in 0..2000 {
            s.step(1e-3, &inputs).unwrap();
            if i >= 200 {
                v.push(s.outputs().pole_dalpha * 1e3);
            }
        }
        let (mx, mn, mean) = stats(&v);
        println!("VALIDATION|Table 6|{case}|25|±{paper:.2}|{mx:.4} / {mn:.4} / {mean:.4}");
        assert!(mean.abs() < 0.05 * mx, "oscillation about zero");
        assert!(
            rel(mx, paper).abs() < 0.3 && rel(-mn, paper).abs() < 0.3,
            "{mx} {mn} vs {paper}"
        );
        amp.push(mx - mn);
    }
    assert!(
        amp[1] > amp[0],
        "the radial magnetic force enlarges the oscillation, as in the paper"
    );
}

#[test]
fn pole_impulse_frf_static_limit_and_resonance_peaks() {
    use hydrogenerator::analysis::rim_frf::{self, LoadDirection};
    use hydrogenerator::solver::bordered_banded::BorderedLu;
    let m = model(&[(spec::MAG_C_TANGENTIAL.name, 2e4)]);
    let mats = m.matrices(m.p.speed(50.0), 1.0).unwrap();
    // ω → 0: the static compliance K⁻¹b
    let b = rim_frf::unit_load(&m, 0, LoadDirection::Tangential);
    let h0 = rim_frf::response(&mats, &b, 0.0).unwrap();
    let st = BorderedLu::new(&mats.k).unwrap().solve(&b);
    let i = dof::v(0);
    assert!((h0[i].re - st[i]).abs() < 1e-9 * st[i].abs() && h0[i].im.abs() < 1e-9 * st[i].abs());
    // the tangential response of the struck pole peaks at the twist mode (damped by c_mt)
    let ms = rim_modes::modes(&m, &mats).unwrap();
    let twist = ms.iter().find(|x| x.kind == "hub_twist").unwrap();
    let fs: Vec<f64> = (0..2001).map(|k| 5.0 + 3.0 * k as f64 / 2000.0).collect();
    let frf = rim_frf::pole_frf(&m, &mats, 0, LoadDirection::Tangential, &fs, 1e5, 1e-4).unwrap();
    let peak = frf
        .iter()
        .max_by(|a, b| a.magnitude[4].total_cmp(&b.magnitude[4]))
        .unwrap();
    println!(
        "VALIDATION|FRF|tangential pulse 1e5 N x 1e-4 s on pole 1, f_e = 50 Hz|peak of |H(dalpha_1)| at {:.4} Hz|twist mode {:.4} Hz (zeta {:.4})",
        peak.frequency_hz, twist.frequency_hz, twist.damping_ratio
    );
    assert!((peak.frequency_hz - twist.natural_frequency_hz).abs() < 0.02 * twist.natural_frequency_hz);
}

#[test]
fn stator_shape_table_and_fourier_profile_load_the_rim_alike() {
    // One shape input for every model: the `[shapes]` table. A measured stator given as a
    // table (upper edge) and as Fourier harmonics (lower edge), against the same shape given
    // the other way round: the rim sees the edge mean, so both load it alike (to the table's
    // Fourier truncation, Profile::fourier), and the rim's series equals the ShapeSet's own
    // evaluation at the poles.
    use hydrogenerator::magnetics::shapes::Edge;
    let (a2, b2, a3, b3) = (1.5e-4, -0.6e-4, -0.5e-4, 0.2e-4);
    let n = 360;
    let degs: Vec<String> = (0..n).map(|i| format!("{}", i as f64)).collect();
    let f2 = |a: f64| a2 * (2.0 * a).cos() + b2 * (2.0 * a).sin();
    let f3 = |a: f64| a3 * (3.0 * a).cos() + b3 * (3.0 * a).sin();
    let table = |f: &dyn Fn(f64) -> f64| -> String {
        (0..n)
            .map(|i| format!("{:e}", f((i as f64).to_radians())))
            .collect::<Vec<_>>()
            .join(", ")
    };
    let t1 = format!(
        "[shapes.stator.upper]\nangles_deg = [{}]\nvalues = [{}]\n[shapes.stator.lower]\nharmonics = [[3, {a3:e}, {b3:e}]]",
        degs.join(", "),
        table(&f2)
    );
    let t2 = format!(
        "[shapes.stator.upper]\nharmonics = [[2, {a2:e}, {b2:e}]]\n[shapes.stator.lower]\nangles_deg = [{}]\nvalues = [{}]",
        degs.join(", "),
        table(&f3)
    );
    let (_, p1) = prototype_with(&t1, &[]);
    let (_, p2) = prototype_with(&t2, &[]);
    // edge mean ½(Δs_u + Δs_l) against the analytic shape
    for alpha in [0.0, 0.7, 2.0, 4.5] {
        let expect = 0.5 * (f2(alpha) + f3(alpha));
        for p in [&p1, &p2] {
            let d = p.stator_bore(alpha) - p.stator_radius - expect;
            assert!(d.abs() < 1e-3 * a2, "bore at {alpha}: {d:e}");
        }
    }
    // the rim's series is the ShapeSet's evaluation (Fourier edge exact, table to truncation)
    let mach = Machine::parse(
        &format!(
            "{}\n{t1}\n",
            hydrogenerator::machine::PRESETS
                .iter()
                .find(|(n, _)| *n == "prototype")
                .unwrap()
                .1
        ),
        "t1",
    )
    .unwrap();
    for alpha in [0.1, 1.3, 5.0] {
        let expect =
            0.5 * (mach.shapes.stator_deviation(alpha, Edge::Upper) + mach.shapes.stator_deviation(alpha, Edge::Lower));
        assert!((p1.shapes.stator(alpha) - expect).abs() < 1e-3 * a2);
    }
    let (m1, m2) = (RimModel::new(p1), RimModel::new(p2));
    let om = m1.p.speed(50.0);
    let (ft, fp) = (m1.matrices(om, 1.0).unwrap(), m2.matrices(om, 1.0).unwrap());
    for th in [0.0, 1.0, 3.0] {
        let (a, b) = (ft.force(th), fp.force(th));
        assert!(
            (&a - &b).norm() < 1e-3 * (&b - &fp.f_const).norm(),
            "{}",
            (&a - &b).norm()
        );
    }
    // the removed rim-only table is refused with the way forward
    let bad = Machine::parse(
        "model = \"flexible_rim\"\n[stator_shape]\nangle = [0.0, 1.0, 2.0]\ndeviation = [0.0, 1e-4, 0.0]\n",
        "bad.toml",
    )
    .unwrap_err()
    .to_string();
    assert!(bad.contains("shapes.stator"), "{bad}");
}

#[test]
fn unstable_operating_point_warns_and_starts_at_rest() {
    // magnetic negative stiffness far above the bearing: statically unstable
    let mut s = sim(&[(spec::MAG_K_RADIAL.name, -3e8)]);
    let notes = s
        .initialize(
            0.0,
            &Inputs {
                f_grid: 50.0,
                excitation: 1.0,
                ..Default::default()
            },
        )
        .unwrap();
    assert!(
        notes.iter().any(|n| n.warning && n.text.contains("unstable")),
        "{notes:?}"
    );
    assert!(s.state().q.norm() == 0.0);
    // the complete (modal) check agrees
    let mats = s
        .matrices(&Inputs {
            f_grid: 50.0,
            excitation: 1.0,
            ..Default::default()
        })
        .unwrap();
    assert!(hydrogenerator::sim::rim::max_growth_rate(&s.model, &mats).unwrap() > 0.0);
    // the prototype itself is stable, magnetised or not, at rest or at speed
    for (f, e) in [(0.0, 0.0), (50.0, 0.0), (50.0, 1.0)] {
        let mut s = sim(&[]);
        let notes = s
            .initialize(
                0.0,
                &Inputs {
                    f_grid: f,
                    excitation: e,
                    ..Default::default()
                },
            )
            .unwrap();
        assert!(notes.iter().all(|n| !n.warning), "f={f} e={e}: {notes:?}");
        let mats = s
            .matrices(&Inputs {
                f_grid: f,
                excitation: e,
                ..Default::default()
            })
            .unwrap();
        assert!(hydrogenerator::sim::rim::max_growth_rate(&s.model, &mats).unwrap() <= 0.0);
        assert!(s.state().q.norm() > 0.0 || f == 0.0 && e == 0.0);
    }
}

#[test]
fn shared_parameter_names_agree_across_model_kinds() {
    // The FMU exposes each name once (first declaration wins): a name shared by two model
    // kinds must mean the same thing (kind, unit, range; the default may differ per model: the
    // FMU's start value is the default machine's).
    use hydrogenerator::fmu::variables::MODEL_KINDS;
    let rim = hydrogenerator::machine::ModelKind::FlexibleRim;
    for other in MODEL_KINDS.iter().filter(|k| **k != rim) {
        for s in rim.specs() {
            if let Some(o) = other.specs().iter().find(|o| o.name == s.name) {
                assert!(
                    o.kind == s.kind && o.unit == s.unit && o.min == s.min && o.max == s.max,
                    "{} differs between {} and {}",
                    s.name,
                    rim.id(),
                    other.id()
                );
            }
        }
    }
}

#[test]
fn unbalance_as_force_or_as_pole_mass_agree_for_a_small_mass() {
    // 20 kg at the centre of pole 14 (angle π/2): as the force m_u r Ω² on the hub, or as a mass
    // on the pole (inertia, Coriolis and centrifugal load then exact). In the rotating frame both
    // are static; the hub displacement agrees to the mass ratio.
    let angle = 2.0 * std::f64::consts::PI * 13.0 / 52.0;
    let base = [
        (spec::UNBALANCE_MASS.name, 20.0),
        (spec::UNBALANCE_RADIUS.name, 4.04 + 0.431),
        (spec::UNBALANCE_ANGLE.name, angle),
    ];
    let force = model(&base);
    let mass = model(&[&base[..], &[(spec::UNBALANCE_ON_POLE.name, 1.0)]].concat());
    let om = force.p.speed(50.0);
    let (a, b) = (
        force.matrices(om, 1.0).unwrap().u_static,
        mass.matrices(om, 1.0).unwrap().u_static,
    );
    let ha = (a[dof::XI], a[dof::ETA]);
    let hb = (b[dof::XI], b[dof::ETA]);
    let na = ha.0.hypot(ha.1);
    assert!(na > 1e-9, "the unbalance must move the hub");
    assert!(((ha.0 - hb.0).hypot(ha.1 - hb.1)) < 0.01 * na, "{ha:?} vs {hb:?}");
    // the hub lags the unbalance by the bearing damping seen on the rotating axes (K_B = kI + cΩS):
    // rigid-rotor estimate tan(lag) = cΩ / (k − n|k_mδ|/2 − Ω² m_total)
    let p = &force.p;
    let keff = p.bearing_k + p.pole_count as f64 * p.mag_k_radial / 2.0 - om * om * p.total_mass();
    let lag = (p.bearing_c * om).atan2(keff);
    assert!(
        (angle - ha.1.atan2(ha.0) - lag).abs() < 0.05,
        "lag {} vs {lag}",
        angle - ha.1.atan2(ha.0)
    );
}

#[test]
fn mesh_follows_the_pole_count() {
    // The automatic mesh (rim.elements_per_pole = 0, the default) gives every rim at least
    // rim::RING_MIN_ELEMENTS elements: the free ring's modes n = 2…6 and the extensional mode
    // within 0.5 % of the continuum Timoshenko ring at 26, 52 and 104 poles for the
    // prototype's section (0.58 m deep), within 1 % for a 1.0 m deep one; refinement
    // approaches the continuum from
    // above with shrinking steps.
    use hydrogenerator::mechanics::rim::{elements_per_pole, RING_MIN_ELEMENTS};
    assert_eq!(elements_per_pole(0, 26), 2);
    assert_eq!(elements_per_pole(0, 52), 1);
    assert_eq!(elements_per_pole(0, 104), 1);
    assert_eq!(elements_per_pole(0, 20), 3);
    assert_eq!(elements_per_pole(3, 52), 3);
    println!(
        "VALIDATION|free ring mesh|poles|rim depth [m]|elements|mode|continuum [Hz]|FE auto [Hz]|error|FE 2x|FE 4x"
    );
    for poles in [26.0, 52.0, 104.0] {
        for depth in [0.58, 1.0] {
            let base = [(spec::POLE_COUNT.name, poles), (spec::RIM_DEPTH.name, depth)];
            let auto = model(&base);
            assert!(auto.nr >= RING_MIN_ELEMENTS, "{} elements", auto.nr);
            let e = auto.p.elements_per_pole as f64;
            let s = auto.p.section();
            let targets = [
                ("bending n=2", continuum::ring_frequencies(&s, 2, 0.0, false)[0]),
                ("bending n=3", continuum::ring_frequencies(&s, 3, 0.0, false)[0]),
                ("bending n=4", continuum::ring_frequencies(&s, 4, 0.0, false)[0]),
                ("bending n=5", continuum::ring_frequencies(&s, 5, 0.0, false)[0]),
                ("bending n=6", continuum::ring_frequencies(&s, 6, 0.0, false)[0]),
                ("extensional n=0", continuum::ring_frequencies(&s, 0, 0.0, false)[1]),
            ];
            let fes: Vec<Vec<f64>> = [1.0, 2.0, 4.0]
                .iter()
                .map(|r| {
                    let mut set = base.to_vec();
                    set.push((spec::RIM_ELEMENTS_PER_POLE.name, r * e));
                    ring_distinct(&rim_modes::free_ring_frequencies(&model(&set)))
                })
                .collect();
            let nearest = |f: &[f64], c: f64| {
                f.iter()
                    .copied()
                    .min_by(|a, b| (a - c).abs().total_cmp(&(b - c).abs()))
                    .unwrap()
            };
            for (label, c) in targets {
                let [f1, f2, f4] = [0, 1, 2].map(|k| nearest(&fes[k], c));
                println!(
                    "VALIDATION|free ring mesh|{poles}|{depth}|{}|{label}|{c:.4}|{f1:.4}|{:+.3} %|{f2:.4}|{f4:.4}",
                    auto.nr,
                    100.0 * rel(f1, c)
                );
                // the deeper section (shear and rotary inertia) converges more slowly at n = 6:
                // 0.63 % at 52 elements, 0.16 % at 104
                let tol = if depth < 0.6 { 0.005 } else { 0.01 };
                assert!(
                    rel(f1, c).abs() < tol,
                    "{poles} poles, depth {depth}: {label} {f1} vs {c}"
                );
                assert!(
                    f1 >= f2 - 1e-9 && f2 >= f4 - 1e-9 && f4 >= c * (1.0 - 1e-6),
                    "{label}: {f1} {f2} {f4} {c}"
                );
                assert!(
                    (f2 - f4) <= 0.5 * (f1 - f2) + 1e-9 * c,
                    "{label}: steps {} {}",
                    f1 - f2,
                    f2 - f4
                );
            }
        }
    }
}

/// The steady start of a rim with many poles (one ring element per pole, the prototype scaled
/// as the benchmark's pole sweep scales it: the same total magnetic stiffness and pull): the
/// operating point's Newton iteration reaches its round-off floor, which grows with the DOFs
/// and the ring's stiffness, and stops there — the start is the synchronous state (not rest,
/// with a notice), so that the steady run needs one Newton iteration per sub-step on the kept
/// tangent. At 300 poles the floor was above the former fixed tolerance.
#[test]
fn many_poles_start_in_the_steady_state() {
    for n in [300usize, 416] {
        let r = 52.0 / n as f64;
        let w = 4.0 * std::f64::consts::PI * 50.0 / n as f64;
        let w52 = 4.0 * std::f64::consts::PI * 50.0 / 52.0;
        let m = Machine::load("prototype", None).unwrap();
        let mut v = m.resolved_values();
        for (k, x) in [
            ("pole.count", n as f64),
            ("rim.elements_per_pole", 1.0),
            ("plates.count", (n / 4) as f64),
            ("probe_pole", 1.0),
            ("magnetic.k_radial", -1.67e7 * r),
            ("magnetic.preload", 6.27e5 * r),
            ("magnetic.k_tangential", 8.75e6 * r),
            ("unbalance.mass", 100.0 * (w52 / w).powi(2)),
            ("unbalance.radius", 4.0),
        ] {
            v.set(k, x);
        }
        let mut s = hydrogenerator::sim::build(&m, &v).unwrap();
        let inputs = Inputs::default();
        let notices = s.initialize(0.0, &inputs).unwrap();
        assert!(
            notices.is_empty(),
            "{n} poles: {:?}",
            notices.iter().map(|x| &x.text).collect::<Vec<_>>()
        );
        s.step(0.01, &inputs).unwrap();
        let a = s.stepper_stats().unwrap();
        for _ in 0..5 {
            s.step(0.01, &inputs).unwrap();
        }
        let b = s.stepper_stats().unwrap();
        let per = (b.iterations - a.iterations) as f64 / (b.substeps - a.substeps) as f64;
        assert!(per < 1.5, "{n} poles: {per} Newton iterations per sub-step");
    }
}
