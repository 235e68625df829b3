//! Shape deviations in the flexible-rim machine: the machine's one `[shapes]` table (the
//! `ShapeSet` the rigid machine uses) enters the gap of every pole ([PaperB, eqs. 18, 26];
//! `docs/models.md#rim-magnetic`, `docs/magnetics.md` "Shapes in the flexible rim").

use hydrogenerator::machine::Machine;
use hydrogenerator::mechanics::rim::{dof, magnetic, spec, RimModel, RimParams};
use hydrogenerator::params::ParamValues;
use hydrogenerator::sim::rim::RimSim;
use hydrogenerator::sim::{Inputs, MachineSim, SolverSettings};
use nalgebra::DVector;
use std::f64::consts::PI;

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

/// Stator harmonic (k, a, b) on both edges.
fn stator(k: u32, a: f64, b: f64) -> String {
    format!("[shapes.stator.upper]\nharmonics = [[{k}, {a:e}, {b:e}]]\n[shapes.stator.lower]\nharmonics = [[{k}, {a:e}, {b:e}]]")
}

const ON: Inputs = Inputs {
    f_grid: 50.0,
    excitation: 1.0,
    t_hyd: 0.0,
    breaker: true,
    ..Inputs::DEFAULT
};

#[test]
fn out_of_round_stator_of_order_k_gives_the_per_pole_gap() {
    // Rim held undeformed (u = 0): pole j at stator angle α_j = θ_j + Θ sees the gap
    // δ₀ + a cos kα_j + b sin kα_j, exactly; a rotor shape per pole (table) subtracts its value.
    for k in [2u32, 3, 7] {
        let (a, b) = (1.2e-4, -0.4e-4);
        let rotor: Vec<String> = (0..52)
            .map(|j| format!("{:e}", 1e-5 * (0.3 * j as f64).sin()))
            .collect();
        let extra = format!(
            "{}\n[shapes.rotor.upper]\nvalues = [{}]\n[shapes.rotor.lower]\nvalues = [{}]",
            stator(k, a, b),
            rotor.join(", "),
            rotor.join(", ")
        );
        let (_, p) = prototype_with(&extra, &[]);
        let u = vec![0.0; 3 + 3 * p.ring_nodes()];
        for th in [0.0, 0.41, 2.5] {
            for (j, (g, alpha)) in magnetic::gaps(&p, &u, th).into_iter().enumerate() {
                let aj = 2.0 * PI * j as f64 / 52.0 + th;
                let expect =
                    p.air_gap() + a * (k as f64 * aj).cos() + b * (k as f64 * aj).sin() - 1e-5 * (0.3 * j as f64).sin();
                assert!((g - expect).abs() < 1e-15, "k {k} pole {j}: {g} vs {expect}");
                assert!((alpha - aj.rem_euclid(2.0 * PI)).abs() < 1e-12);
            }
        }
    }
}

#[test]
fn stator_order_one_is_a_static_eccentricity() {
    // A bore whose centre sits at (d, 0) has R_s(α) = R_s + d cos α to first order; the gap is
    // that of a rotor (bearing centre) offset by (−d, 0) in a round bore. The two inputs take
    // different code paths (shape harmonics, stator.eccentricity_x) and must agree exactly.
    let d = 0.8e-3;
    let (_, ps) = prototype_with(
        &stator(1, d, 0.0),
        &[("unbalance.mass", 30.0), ("unbalance.radius", 4.0)],
    );
    let (_, pe) = prototype_with(
        "",
        &[
            (spec::STATOR_ECC_X.name, -d),
            ("unbalance.mass", 30.0),
            ("unbalance.radius", 4.0),
        ],
    );
    let (ms, me) = (RimModel::new(ps), RimModel::new(pe));
    let om = ms.p.speed(50.0);
    let (a, b) = (ms.matrices(om, 1.0).unwrap(), me.matrices(om, 1.0).unwrap());
    for th in [0.0, 1.1, 4.0] {
        let (ua, _) = RimSim::steady_state(&a, th).unwrap();
        let (ub, _) = RimSim::steady_state(&b, th).unwrap();
        assert!((&ua - &ub).norm() < 1e-12 * ua.norm(), "Θ {th}");
        // the gaps agree as well (the shape moves the bore, the eccentricity the rotor)
        for (ga, gb) in magnetic::gaps(&ms.p, ua.as_slice(), th)
            .iter()
            .zip(magnetic::gaps(&me.p, ub.as_slice(), th))
        {
            assert!((ga.0 - gb.0).abs() < 1e-15);
        }
    }
}

/// Order-m Fourier component (complex amplitude) of the rim nodes' radial displacement.
fn order(u: &DVector<f64>, nr: usize, m: i32) -> num_complex::Complex64 {
    (0..nr)
        .map(|i| num_complex::Complex64::from_polar(u[dof::u(i)], -(m as f64) * 2.0 * PI * i as f64 / nr as f64))
        .sum::<num_complex::Complex64>()
        * (2.0 / nr as f64)
}

#[test]
fn ovality_of_an_axisymmetric_rim_stays_fixed_in_the_stator_frame() {
    // Plates at every pole (the prototype's plate stiffness spread over 52): the rotor is
    // axisymmetric, so a stator ovality (order 2) gives an order-2 rim deformation that does
    // not turn with the rotor: on the rotating axes it travels backwards at Ω, its amplitude and
    // its stator-frame orientation constant over the revolution; no other order and no hub motion.
    let set = [
        (spec::PLATES_COUNT.name, 52.0),
        (spec::PLATES_K_RADIAL.name, 7.05e7 * 13.0 / 52.0),
        (spec::PLATES_K_TANGENTIAL.name, 2.82e10 * 13.0 / 52.0),
    ];
    let (_, p) = prototype_with(&stator(2, 1e-4, 0.5e-4), &set);
    let m = RimModel::new(p);
    let mats = m.matrices(m.p.speed(50.0), 1.0).unwrap();
    let us = mats.u_static.clone();
    let mut first: Option<(f64, f64)> = None;
    for i in 0..12 {
        let th = 2.0 * PI * i as f64 / 12.0 + 0.1;
        let (u, _) = RimSim::steady_state(&mats, th).unwrap();
        let du = &u - &us;
        let z = order(&du, m.nr, 2);
        // z = A e^{−iφ} for u(θ) = A cos(2θ − φ); in the stator frame (θ = α − Θ)
        // u = A cos(2α − (φ + 2Θ)): orientation φ + 2Θ = 2Θ − arg z
        let (amp, phase) = (z.norm(), (2.0 * th - z.arg()).rem_euclid(2.0 * PI));
        let (a0, p0) = *first.get_or_insert((amp, phase));
        assert!(amp > 1e-7, "the ovality must deform the rim: {amp:e}");
        assert!((amp - a0).abs() < 1e-9 * a0, "amplitude {amp:e} vs {a0:e}");
        let dp = (phase - p0 + PI).rem_euclid(2.0 * PI) - PI;
        assert!(dp.abs() < 1e-9, "stator-frame orientation drifts by {dp:e}");
        for other in [0, 1, 3, 4] {
            assert!(order(&du, m.nr, other).norm() < 1e-9 * amp, "order {other}");
        }
        assert!(du[dof::XI].hypot(du[dof::ETA]) < 1e-9 * amp, "hub moves");
        if i == 0 {
            println!(
                "VALIDATION|rim shapes|stator ovality 0.112 mm on an axisymmetric rim, f_e = 50 Hz|rim order-2 amplitude {:.4e} m, fixed in the stator frame",
                amp
            );
        }
    }
}

#[test]
fn time_domain_follows_the_periodic_state_with_stator_and_rotor_shapes() {
    // Stator lobes of orders 2 and 3 plus a rotor shape per pole: the steady start is the
    // periodic solution, and the time integration stays on it.
    let rotor: Vec<String> = (0..52)
        .map(|j| format!("{:e}", 2e-5 * (0.7 * j as f64).cos()))
        .collect();
    let extra = format!(
        "[shapes.stator.upper]\nharmonics = [[2, 1e-4, 0.0], [3, 0.0, 6e-5]]\n[shapes.stator.lower]\nharmonics = [[2, 6e-5, 2e-5]]\n[shapes.rotor.upper]\nvalues = [{}]",
        rotor.join(", ")
    );
    let (v, p) = prototype_with(&extra, &[("solver.max_step", 2e-4)]);
    let mut s = RimSim::new(p, SolverSettings::from_values(&v).unwrap()).unwrap();
    s.initialize(0.0, &ON).unwrap();
    let mats = s.matrices(&ON).unwrap();
    // the constant-speed model's periodic state, in its coordinates (stator-field frame)
    let scale = (&s.to_field_frame(&s.state().q) - &mats.u_static).norm();
    let mut worst = 0.0f64;
    for _ in 0..30 {
        s.step(0.01, &ON).unwrap();
        let (u, _) = RimSim::steady_state(&mats, s.field_angle()).unwrap();
        worst = worst.max((&s.to_field_frame(&s.state().q) - u).norm() / scale);
    }
    println!("VALIDATION|rim shapes|time domain vs periodic state, stator orders 2, 3 + rotor shape, 0.3 s|max deviation / |u - u_s||{worst:.2e}");
    assert!(worst < 1e-3, "{worst:e}");
    // the shapes make the air gap uneven
    let o = s.outputs();
    assert!(o.airgap_min < s.model.p.air_gap() - 5e-5, "{}", o.airgap_min);
}
