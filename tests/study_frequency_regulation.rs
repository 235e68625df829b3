//! The frequency-regulation plant (generator, turbine, governor, grid) in one Rust simulation:
//! the classic steady-state frequency deviation and synchronism after a 10 % load step.

use hydrogenerator::study::frequency_regulation::Plant;
use hydrogenerator::study::frequency_regulation_config;

#[test]
fn steady_frequency_deviation_and_synchronism_after_a_load_step() {
    let mut cfg = frequency_regulation_config();
    // the steady state does not depend on the integrator: coarse steps keep the test fast
    cfg.machine_values.set("solver.max_step", 5e-3);
    let mut plant = Plant::new(&cfg).unwrap();
    // the stator loss on the 100 MW base at the start and the end: the turbine supplies the
    // air-gap power T_el Ω = P_el + loss
    let loss = |p: &Plant| {
        let g = p.generator();
        (g.t_el * g.speed - g.p_el) / 100e6
    };
    let l0 = loss(&plant);
    let h = 5e-3;
    let (mut max_lead, mut f_min) = (0.0f64, f64::INFINITY);
    let n = (150.0 / h) as usize;
    for _ in 0..n {
        plant.step_jacobi(h).unwrap();
        let g = plant.generator();
        max_lead = max_lead.max(g.load_angle.abs());
        f_min = f_min.min(plant.signals().f);
    }
    let s = plant.signals();
    let l1 = loss(&plant);
    assert!(l0 > 0.0 && l1 > l0 && l1 < 2e-3, "{l0} {l1}");
    // data of the study (frequency_regulation_config): 0.1 pu load step on 100 MW
    let (dp, r, a_t, d_load, d_t, q_nl): (f64, f64, f64, f64, f64, f64) = (0.1, 0.05, 1.2, 1.0, 0.5, 0.08);
    let g0 = (0.7 + l0) / a_t + q_nl;
    // exact steady state of the nonlinear loop: gate droop Δω = −R (g − g0) and
    // A_t (g − q_nl) − D_t g Δω = 0.8 + D Δω + l1 (unit head, no hydraulic losses, stator
    // loss l) — a quadratic in Δω
    let dp = dp + l1 - l0;
    let (qa, qb, qc) = (d_t / r, -(a_t / r + d_t * g0 + d_load), -dp);
    let dw = (-qb - (qb * qb - 4.0 * qa * qc).sqrt()) / (2.0 * qa);

    let f_exact = 50.0 * (1.0 + dw);
    // the classic formula Δf/f = −ΔP/(1/R_p + D) with the droop referred to power,
    // R_p = R/A_t, and D including the turbine's self-regulation D_t g
    let g_end = g0 - dw / r;
    let classic = -dp / (a_t / r + d_load + d_t * g_end);
    let measured = (s.f - 50.0) / 50.0;
    eprintln!(
        "f_end = {:.6} Hz, exact steady state {f_exact:.6} Hz, classic Δf/f = {classic:.6e} vs measured {measured:.6e}; f_min = {f_min:.4} Hz, max load angle {max_lead:.4} rad",
        s.f
    );
    assert!((s.f - f_exact).abs() < 1e-4 * (50.0 - f_exact), "{} vs {f_exact}", s.f);
    assert!(
        (measured - classic).abs() < 1e-4 * classic.abs(),
        "{measured} vs {classic}"
    );
    // synchronised: the rotor turns with the field (slip → 0) and the load angle (with the
    // transformer, constant field) stayed below the steady-state pull-out angle of the
    // salient-pole machine (beyond π/2 − 0.2 for x_q < x_d)
    let omega_s = 4.0 * std::f64::consts::PI * s.f / 52.0;
    assert!((s.speed - omega_s).abs() < 1e-6 * omega_s, "slip {}", s.speed - omega_s);
    assert!(max_lead < 1.2, "{max_lead}");
    assert!(
        f_min < f_exact - 0.3,
        "the frequency dips well below its final value: {f_min}"
    );
}

#[test]
fn monolithic_reference_converges_with_its_step() {
    // The reference (no communication delay) with the generator's internal step equal to the
    // exchange step: halving both quarters the change of the response. Second order: with the
    // salient-pole machine P_el depends on the load angle, an integral of the slip, and not on
    // the grid frequency held over the step directly (Paper B's law with a damper fed it through
    // D (Ω − ω_s) and was first order); the finest difference bounds the reference's own
    // discretisation error, which is the same for the co-simulations run with the same
    // internal step.
    let run = |h: f64| {
        let mut cfg = frequency_regulation_config();
        cfg.machine_values.set("solver.max_step", h);
        let mut p = Plant::new(&cfg).unwrap();
        let n = (6.0 / h).round() as usize;
        let every = (0.01 / h).round() as usize;
        let mut out = Vec::new();
        for i in 1..=n {
            p.step_coupled(h).unwrap();
            if i % every == 0 {
                out.push(p.signals().f);
            }
        }
        out
    };
    let (a, b, c) = (run(1e-3), run(0.5e-3), run(0.25e-3));
    let diff = |x: &[f64], y: &[f64]| x.iter().zip(y).fold(0.0f64, |m, (p, q)| m.max((p - q).abs()));
    let dip = c.iter().fold(0.0f64, |m, f| m.max(50.0 - f));
    let (d1, d2) = (diff(&a, &b) / dip, diff(&b, &c) / dip);
    eprintln!(
        "reference 1 ms vs 0.5 ms: {d1:.3e}, 0.5 ms vs 0.25 ms: {d2:.3e} of the dip {dip:.4} Hz (ratio {:.2})",
        d1 / d2
    );
    assert!(d1 / d2 > 3.4 && d1 / d2 < 4.6, "{d1} {d2}");
    assert!(d2 < 2e-3, "{d2}");
}
