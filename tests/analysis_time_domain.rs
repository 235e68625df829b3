//! The analyses agree with the time domain: the least-damped modes of the linearisation about
//! the static operating point against a fit of the time-domain free decay of the same machine
//! (`analysis::decay`: two runs of `MachineSim::step`, one displaced along the mode, their
//! difference projected on the left eigenvector, ln|η| and arg η fitted by straight lines);
//! a machine the time domain refuses is refused by the analysis with the same reason; a
//! degenerate machine is answered or refused in bounded time.

mod analysis_support;

use analysis_support::least_damped;
use hydrogenerator::analysis::decay::free_decay;
use hydrogenerator::analysis::operating::{About, Prepared};
use hydrogenerator::machine::Machine;
use hydrogenerator::params::ParamValues;
use hydrogenerator::sim::{self, Inputs};

/// The trapezoidal rule (ρ∞ = 1) at 400 steps per period has a relative eigenvalue error
/// (ωh)²/12 ≈ 2e-5; the fit's own error is below 1e-5 on a linear decay. 1e-3 relative on
/// frequency and 1 % on the damping ratio (ζ is a small difference) leave the margin for the
/// nonlinearity of the tilting-pad films at the amplitude of the decay.
const FREQ_TOL: f64 = 1e-3;
const ZETA_TOL: f64 = 1e-2;

fn machine(name: &str, sets: &[(&str, f64)]) -> (Machine, ParamValues) {
    let m = Machine::load(name, None).unwrap();
    let mut v = m.resolved_values();
    v.set("solver.rho_inf", 1.0);
    for (k, x) in sets {
        v.set(k, *x);
    }
    (m, v)
}

fn check_decay(name: &str, sets: &[(&str, f64)], count: usize) {
    check_decay_of(name, sets, count, None)
}

/// `count` least-damped modes (of the class `kind`, when given) against the free decay.
fn check_decay_of(name: &str, sets: &[(&str, f64)], count: usize, kind: Option<&str>) {
    let (m, v) = machine(name, sets);
    let mut p = Prepared::new(&m, &v, &Inputs::default()).unwrap();
    let l = p.linearise(About::Static).unwrap();
    let mut ms = p.modes_of(&l).unwrap();
    if let Some(k) = kind {
        ms.retain(|m| m.kind == k);
    }
    let chosen = least_damped(&ms, count);
    assert_eq!(chosen.len(), count, "{name}: {count} oscillating modes expected");
    for md in chosen {
        let f = md.natural_frequency_hz;
        let period = 1.0 / f;
        let dur = (8.0 * period).min(3.0 / (md.damping_ratio.max(1e-3) * 2.0 * std::f64::consts::PI * f));
        let mut run = Prepared::new(&m, &v, &Inputs::default()).unwrap();
        let fit = free_decay(&mut run, &l.lin, &md, 1e-3, period / 400.0, dur).unwrap();
        let ef = fit.frequency_hz / md.frequency_hz - 1.0;
        let ez = fit.damping_ratio / md.damping_ratio - 1.0;
        println!(
            "{name:22} {:18} {:9} f {:10.5} Hz decay {:10.5} Hz ({:+.4} %)  zeta {:.5} decay {:.5} ({:+.4} %) fit residual {:.1e}",
            md.kind,
            md.whirl,
            md.frequency_hz,
            fit.frequency_hz,
            100.0 * ef,
            md.damping_ratio,
            fit.damping_ratio,
            100.0 * ez,
            fit.residual
        );
        assert!(
            fit.residual < 1e-3,
            "{name} {}: the decay is not one exponential ({:.2e})",
            md.kind,
            fit.residual
        );
        assert!(ef.abs() < FREQ_TOL, "{name} {}: frequency {ef:+.3e}", md.kind);
        assert!(ez.abs() < ZETA_TOL, "{name} {}: damping ratio {ez:+.3e}", md.kind);
    }
}

#[test]
fn rigid_machine_modes_match_the_free_decay() {
    check_decay("krangfors_g2", &[], 4);
}

#[test]
fn rigid_machine_with_shapes_modes_match_the_free_decay() {
    check_decay("krangfors_g2_shapes", &[], 2);
}

#[test]
fn flexible_rim_modes_match_the_free_decay() {
    check_decay("prototype", &[], 2);
}

#[test]
fn flexible_rim_on_tilting_pads_modes_match_the_free_decay() {
    check_decay("prototype_tilting_pad", &[], 2);
    // the modes the films carry: the rim's translation on the pads
    check_decay_of("prototype_tilting_pad", &[], 2, Some("rim_translation"));
}

#[test]
fn paper_b_rim_modes_match_the_free_decay() {
    // Paper B's tangential magnetic law without damping (c_tangential = 0): the hub twist's
    // damping ratio is 1.1e-6: the least damped mode, fitted like the others (the relative
    // error of ζ is that of the fitted decay rate)
    check_decay("paper_b", &[], 2);
}

#[test]
fn electrical_modes_match_the_free_decay() {
    // the salient-pole electrical model (the default of the grid machines): the rotor lead
    // swinging on the synchronising torque (named electromechanical by its participation in
    // the windings), and the rim's twist on its hub
    check_decay_of("krangfors_g2", &[], 1, Some("electromechanical"));
    check_decay_of("prototype", &[], 1, Some("electromechanical"));
    check_decay_of("prototype", &[], 1, Some("hub_twist"));
}

#[test]
fn tilting_pads_change_the_modes_and_bearing_k_does_not() {
    // the rim on tilting pads: its rim-translation modes are set by the films, not by bearing.k
    let freqs = |name: &str, sets: &[(&str, f64)]| -> Vec<f64> {
        let (m, v) = machine(name, sets);
        let mut p = Prepared::new(&m, &v, &Inputs::default()).unwrap();
        let l = p.linearise(About::Static).unwrap();
        let ms = p.modes_of(&l).unwrap();
        ms.iter()
            .filter(|m| m.kind == "rim_translation")
            .map(|m| m.frequency_hz)
            .collect()
    };
    let lin = freqs("prototype", &[]);
    let tp = freqs("prototype_tilting_pad", &[]);
    let tp_k = freqs("prototype_tilting_pad", &[("bearing.k", 1e6)]);
    assert!(!lin.is_empty() && !tp.is_empty());
    assert!(
        (lin[0] - tp[0]).abs() > 0.1 * lin[0],
        "linear {lin:?} tilting pad {tp:?}"
    );
    assert_eq!(tp, tp_k, "bearing.k is unused on tilting pads");
}

#[test]
fn a_machine_the_time_domain_refuses_is_refused_with_the_same_reason() {
    // the rigid G2 on its own tilting pads (bearing.model = 1 with the preset's pad geometry)
    let (m, v) = machine("krangfors_g2", &[("bearing.model", 1.0)]);
    let time_domain = sim::build(&m, &v).and_then(|mut s| s.initialize(0.0, &Inputs::default()).map(|_| ()));
    let analysis = Prepared::new(&m, &v, &Inputs::default()).map(|_| ());
    let td = time_domain.expect_err("the time domain refuses it").to_string();
    let an = match analysis {
        Ok(()) => panic!("the analysis refuses it"),
        Err(e) => e.to_string(),
    };
    assert!(td.contains("statically unstable"), "{td}");
    assert_eq!(td, an);
}

#[test]
fn degenerate_machine_is_answered_or_refused_in_bounded_time() {
    let (m, v) = machine(
        "prototype",
        &[
            ("plates.count", 0.0),
            ("pole.mass", 0.0),
            ("bearing.k", 1.0),
            ("bearing.c", 0.0),
        ],
    );
    let inputs = Inputs {
        excitation: 0.0,
        f_grid: 0.0,
        ..Inputs::default()
    };
    let t = std::time::Instant::now();
    let out = Prepared::new(&m, &v, &inputs).and_then(|mut p| {
        let l = p.linearise(About::Static)?;
        p.modes_of(&l)
    });
    let el = t.elapsed();
    match &out {
        Ok(ms) => {
            // a free-floating hub: the rigid-body motions are numerically zero, not unstable
            assert!(
                !ms.iter().any(|m| m.unstable),
                "{:?}",
                ms.iter()
                    .filter(|m| m.unstable)
                    .map(|m| m.eigenvalue())
                    .collect::<Vec<_>>()
            );
        }
        Err(e) => assert!(!e.to_string().is_empty()),
    }
    println!(
        "degenerate machine: {:?} in {el:?}",
        out.as_ref().map(|m| m.len()).map_err(|e| e.to_string())
    );
    assert!(el.as_secs_f64() < 10.0, "took {el:?}");
}

#[test]
fn paper_a_rig_modes_match_the_free_decay_without_unbalance() {
    // With the preset's unbalance the rig runs on an orbit of ε ≈ 0.7 whose film coefficients
    // vary over the revolution (periodic coefficients): the static point's modes are then not
    // the decay about the orbit, its Floquet modes are (tests/analysis_floquet.rs). Without
    // unbalance the orbit is the static point.
    check_decay("paper_a_rig", &[("unbalance.mass", 0.0)], 1);
    check_decay_of("paper_a_rig", &[("unbalance.mass", 0.0)], 2, Some("translation"));
    check_decay_of("paper_a_rig", &[("unbalance.mass", 0.0)], 2, Some("tilt"));
}

/// The settled time-domain orbit of the rotor centre: `settle` revolutions from the
/// initialised state, then one revolution of `per_rev` samples; forward synchronous radius
/// |⟨z e^{−iΘ}⟩| and the largest radius.
fn time_domain_orbit(p: &mut Prepared, settle: usize, per_rev: usize) -> (f64, f64) {
    use num_complex::Complex64;
    let inputs = p.inputs;
    let mut run = p.sim.clone_box();
    let omega = run.equations().reference_speed();
    let h = 2.0 * std::f64::consts::PI / omega / per_rev as f64;
    for _ in 0..settle * per_rev {
        run.step(h, &inputs).unwrap();
    }
    let (mut fw, mut rmax) = (Complex64::new(0.0, 0.0), 0.0f64);
    for _ in 0..per_rev {
        let o = run.outputs();
        let th = run.equations().state_now().theta;
        let z = Complex64::new(o.shaft_x, o.shaft_y);
        fw += z * Complex64::from_polar(1.0, -th) / per_rev as f64;
        rmax = rmax.max(z.norm());
        run.step(h, &inputs).unwrap();
    }
    (fw.norm(), rmax)
}

fn check_orbit(name: &str, sets: &[(&str, f64)], harmonics: usize) {
    let (m, v) = machine(name, sets);
    let mut p = Prepared::new(&m, &v, &Inputs::default()).unwrap();
    let o = hydrogenerator::analysis::report::orbit_report(&mut p, harmonics, 64).unwrap();
    let (fw, rmax) = time_domain_orbit(&mut p, 20, 400);
    let (ef, er) = (o.forward_radius_m / fw - 1.0, o.max_radius_m / rmax - 1.0);
    println!(
        "{name:22} orbit: forward radius {:.6e} m, time domain {fw:.6e} m ({:+.4} %); max radius {:.6e} m, time domain {rmax:.6e} m ({:+.4} %); max eccentricity ratio {:.4}",
        o.forward_radius_m,
        100.0 * ef,
        o.max_radius_m,
        100.0 * er,
        o.max_bearing_upper_eccentricity.max(o.max_bearing_lower_eccentricity)
    );
    assert!(ef.abs() < 5e-3 && er.abs() < 5e-3, "{name}: {ef:+.3e} {er:+.3e}");
}

#[test]
fn tilting_pad_orbits_equal_the_settled_time_domain_orbit() {
    check_orbit("paper_a_rig", &[], 16);
    check_orbit(
        "prototype_tilting_pad",
        &[("unbalance.mass", 100.0), ("unbalance.radius", 4.0)],
        8,
    );
}
