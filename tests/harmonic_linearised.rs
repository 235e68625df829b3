//! `harmonic` on the linearised time-domain equations (`analysis::harmonic::harmonic_response`)
//! against the settled time-domain orbit of the same machine (the one stepper, run here), on
//! the default machine and on tilting pads; and against the constant-speed 4-DOF matrices it
//! replaced (`analysis::shape_response`, an independent assembly) where both apply.

use hydrogenerator::analysis::harmonic::{harmonic_response, HarmonicResponse};
use hydrogenerator::analysis::operating::Prepared;
use hydrogenerator::analysis::shape_response::shape_response;
use hydrogenerator::machine::Machine;
use hydrogenerator::mechanics::rigid4dof::magnetic::RigidMagnetics;
use hydrogenerator::mechanics::rigid4dof::Rigid4DofParams;
use hydrogenerator::params::ParamValues;
use hydrogenerator::sim::Inputs;
use num_complex::Complex64;

/// The residual unbalance of balance grade G 6.3 (ISO 21940-11) on the prototype's rotor,
/// 221 kg m, as in the frequency-regulation study (`study`): 50.2 kg at 4.40 m.
const G63: [(&str, f64); 2] = [("unbalance.mass", 50.2), ("unbalance.radius", 4.40)];

fn machine(name: &str, sets: &[(&str, f64)]) -> (Machine, ParamValues) {
    let m = Machine::load(name, None).unwrap();
    let mut v = m.resolved_values();
    for (k, x) in sets {
        v.set(k, *x);
    }
    (m, v)
}

/// The settled time-domain orbit: `settle` revolutions of the one stepper from the machine's
/// initialised state, then one revolution of `per_rev` steps; the Fourier coefficients of
/// orders 0…`kmax` of the rotor centre (x, y) in the reference angle, and the largest radius.
fn time_domain(p: &mut Prepared, settle: usize, per_rev: usize, kmax: usize) -> (Vec<[Complex64; 2]>, f64) {
    let inputs = p.inputs;
    let mut run = p.sim.clone_box();
    let omega = run.equations().reference_speed();
    let h = 2.0 * std::f64::consts::PI / omega / per_rev as f64;
    for _ in 0..settle * per_rev {
        run.step(h, &inputs).unwrap();
    }
    let mut c = vec![[Complex64::new(0.0, 0.0); 2]; kmax + 1];
    let mut rmax: f64 = 0.0;
    for j in 0..per_rev {
        let o = run.outputs();
        let tau = 2.0 * std::f64::consts::PI * j as f64 / per_rev as f64;
        for (k, ck) in c.iter_mut().enumerate() {
            let w = if k == 0 { 1.0 } else { 2.0 } / per_rev as f64;
            let e = Complex64::from_polar(w, -(k as f64) * tau);
            ck[0] += e * o.shaft_x;
            ck[1] += e * o.shaft_y;
        }
        rmax = rmax.max(o.shaft_x.hypot(o.shaft_y));
        run.step(h, &inputs).unwrap();
    }
    (c, rmax)
}

/// Largest radius of the harmonic response's rotor centre over a revolution.
fn max_radius(r: &HarmonicResponse, points: usize) -> f64 {
    (0..points)
        .map(|j| {
            let (x, y) = r.centre_at(2.0 * std::f64::consts::PI * j as f64 / points as f64);
            x.hypot(y)
        })
        .fold(0.0, f64::max)
}

/// Relative differences of the harmonic response from the settled time domain: the largest
/// over orders 0…kmax of |ĉ_k − c_k| / max_k |c_k| on (x, y), and of the largest radius.
fn against_time_domain(name: &str, sets: &[(&str, f64)], kmax: u32, settle: usize) -> (f64, f64) {
    against(name, sets, kmax, settle).0
}

/// [`against_time_domain`] and the response's `nonlinear_residual`.
fn against(name: &str, sets: &[(&str, f64)], kmax: u32, settle: usize) -> ((f64, f64), f64) {
    let (m, v) = machine(name, sets);
    let mut p = Prepared::new(&m, &v, &Inputs::default()).unwrap();
    let (_, r) = harmonic_response(&mut p, kmax, 256).unwrap();
    // the time domain from rest (no steady start): nothing of the analysis in its run
    let mut rest = v.clone();
    rest.set("init.steady_state", 0.0);
    let mut from_rest = Prepared::new(&m, &rest, &Inputs::default()).unwrap();
    let (td, rmax_td) = time_domain(&mut from_rest, settle, 400, kmax as usize);
    let scale = td.iter().flat_map(|c| c.iter()).map(|z| z.norm()).fold(0.0, f64::max);
    assert!(scale > 0.0, "{name}: no motion");
    let mut worst: f64 = 0.0;
    for (k, c) in td.iter().enumerate() {
        for i in 0..2 {
            worst = worst.max((r.orders[k].response[i] - c[i]).norm() / scale);
        }
    }
    let rmax = max_radius(&r, 400);
    println!(
        "{name:22} nonlinear residual along the response {:.3e}",
        r.nonlinear_residual
    );
    let (fw, _) = r.synchronous_whirl();
    println!(
        "{name:22} harmonic: 1x forward radius {:.6e} m, largest radius {rmax:.6e} m, time domain {rmax_td:.6e} m ({:+.4} %); largest difference of an order {:.3e} of the largest order",
        fw.norm(),
        100.0 * (rmax / rmax_td - 1.0),
        worst,
    );
    ((worst, rmax / rmax_td - 1.0), r.nonlinear_residual)
}

#[test]
fn harmonic_response_equals_the_settled_time_domain_orbit() {
    // The default machine (flexible rim, linear bearings, linear pull) with the G 6.3
    // unbalance, and the same rotor on tilting pads. On the rim's hub axes the unbalance is a
    // static load: the nonlinear static point is the orbit (order 1 in the stator frame) and
    // the tilting pads' films enter only through their pad pattern. A static eccentricity of
    // the stator (0.2 mm of the 25 mm gap) turns on the hub axes: forcing of order 1 there,
    // stator-frame orders 0 and 2 — the harmonics solved by the dynamic stiffness.
    for name in ["prototype", "prototype_tilting_pad"] {
        let (worst, er) = against_time_domain(name, &G63, 4, 20);
        assert!(worst < 5e-3 && er.abs() < 5e-3, "{name}: {worst:.3e} {er:+.3e}");
    }
    let ecc = [G63[0], G63[1], ("stator.eccentricity_x", 2e-4)];
    let (worst, er) = against_time_domain("prototype", &ecc, 4, 20);
    assert!(worst < 5e-3 && er.abs() < 5e-3, "eccentric: {worst:.3e} {er:+.3e}");
}

#[test]
fn eccentric_stator_on_tilting_pads_converges_at_second_order() {
    // The eccentric stator's pull is static in the stator frame and puts the journals off
    // centre in their films, where the linearisation about the rotating-axis mean has them
    // centred: the films' nonlinearity is in the difference. About the centred journal the
    // film forces are odd in the displacement, so the error is cubic and the relative
    // difference second order in the eccentricity.
    let e: Vec<f64> = [2e-6, 6e-6, 2e-5]
        .iter()
        .map(|x| against_time_domain("prototype_tilting_pad", &[("stator.eccentricity_x", *x)], 4, 20).1)
        .collect();
    let slope = (e[2] / e[1]).ln() / (2e-5f64 / 6e-6).ln();
    println!("prototype_tilting_pad, eccentric stator: differences {e:?}, order {slope:.3}");
    assert!(e[0].abs() < 1e-4, "{e:?}");
    assert!((slope - 2.0).abs() < 0.3, "{e:?}: slope {slope}");
}

#[test]
fn harmonic_response_with_shapes_equals_the_time_domain() {
    // the G2 machine with its constructed rotor and stator shapes (36 harmonics of the shape
    // loads) and its unbalance: linear bearings and the linear pull law
    let (worst, er) = against_time_domain("krangfors_g2_shapes", &[], 12, 20);
    assert!(worst < 5e-3 && er.abs() < 5e-3, "{worst:.3e} {er:+.3e}");
}

#[test]
fn harmonic_response_on_tilting_pads_in_the_stator_frame() {
    // The Paper A rig: its unbalance turns in the equations' (stator) frame, so the films'
    // nonlinearity is in the difference: second order in the orbit (the relative difference
    // of the largest radius grows as the square of the unbalance; measured 1.2e-5, 1.8e-4,
    // 1.8e-3 at 0.1 %, 0.3 %, 1 % of the preset's unbalance, +12 % at 10 % and +265 % at the
    // preset's ε ≈ 0.7, where `orbit`'s harmonic balance is the analysis to use).
    let m = Machine::load("paper_a_rig", None).unwrap();
    let mu = m.resolved_values().0["unbalance.mass"];
    let runs: Vec<((f64, f64), f64)> = [0.001, 0.003, 0.01, 1.0]
        .iter()
        .map(|s| against("paper_a_rig", &[("unbalance.mass", s * mu)], 8, 20))
        .collect();
    let e: Vec<f64> = runs.iter().map(|r| r.0 .1).collect();
    // the response's own measure of its nonlinearity follows the difference (measured 2.8e-5,
    // 2.5e-4, 2.5e-3 against 1.2e-5, 1.8e-4, 1.8e-3): small where the linear response is the
    // orbit, 2e6 at the preset (where `harmonic` warns)
    for r in &runs[..3] {
        assert!(
            r.1 > 0.1 * r.0 .1.abs() && r.1 < 100.0 * r.0 .1.abs().max(1e-6),
            "{runs:?}"
        );
    }
    assert!(runs[3].1 > 1e-2, "{runs:?}");
    assert!(e[0].abs() < 1e-4, "{e:?}");
    let slope = (e[2] / e[1]).ln() / (10.0f64 / 3.0).ln();
    println!("paper_a_rig: order of the difference in the unbalance {slope:.3}");
    assert!((slope - 2.0).abs() < 0.3, "{e:?}: slope {slope}");
}

#[test]
fn linearised_harmonic_equals_the_constant_speed_matrices() {
    // the G2 machine with its shapes and without unbalance (the constant-speed solution answers
    // the shape loads only), linear magnetic law: the time domain's linearisation against the
    // 4-DOF matrices K − e²K_m, C + ΩG, M of `shape_response`
    let (m, v) = machine("krangfors_g2_shapes", &[("unbalance.mass", 0.0)]);
    let inputs = Inputs::default();
    let p = Rigid4DofParams::from_values(&v).unwrap();
    let mag = RigidMagnetics::from_values(&v, &p, &m.shapes).unwrap();
    let omega = p.speed(inputs.f_grid);
    let old = shape_response(&p, &mag, omega, inputs.excitation, 36, 256).unwrap();
    let mut prep = Prepared::new(&m, &v, &inputs).unwrap();
    let (l, new) = harmonic_response(&mut prep, 36, 256).unwrap();
    // linear laws and no speed-dependent stiffness on the rigid rotor: the two assemblies of
    // the same equations agree to the finite differences' round-off (FD_STEP², ε/FD_STEP)
    assert!((l.lin.omega / omega - 1.0).abs() < 1e-12);
    let scale = |i: usize| old.harmonics.iter().map(|h| h.response[i].norm()).fold(0.0, f64::max);
    let mut worst = [0.0f64; 4];
    for (a, b) in old.harmonics.iter().zip(&new.orders) {
        for i in 0..4 {
            worst[i] = worst[i].max((a.response[i] - b.response[i]).norm() / scale(i));
        }
    }
    println!(
        "linearised vs constant-speed matrices: largest difference of each response's peak {worst:?} (x, y, θx, θy)"
    );
    assert!(worst.iter().all(|w| *w < 1e-9), "{worst:?}");
}
