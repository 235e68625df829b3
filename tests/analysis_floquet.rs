//! Modes about the running orbit by Floquet theory (`analysis::floquet`) against the time
//! domain: (i) on a machine whose equations do not depend on the orbit the Floquet exponents
//! are the static modes — exactly the trapezoidal rule's image of them, and within its error
//! (|λ|h)²/12 of them; (ii) on the Paper A rig with its unbalance (ε ≈ 0.7 in the tilting
//! pads), where the static point's modes miss the decay by tens of per cent, the least-damped
//! Floquet modes equal a fit of the time-domain decay of a perturbation of the settled orbit
//! (two runs of `MachineSim::step`, perturbed and unperturbed, `analysis::decay::orbit_decay`)
//! within 1 %.

mod analysis_support;

use analysis_support::least_damped;
use hydrogenerator::analysis::decay::{left_eigenvector, orbit_decay};
use hydrogenerator::analysis::floquet::{floquet, FloquetOptions};
use hydrogenerator::analysis::modal::Mode;
use hydrogenerator::analysis::operating::{About, Prepared};
use hydrogenerator::machine::Machine;
use hydrogenerator::sim::Inputs;
use num_complex::Complex64;

fn prepared(name: &str, sets: &[(&str, f64)]) -> Prepared {
    let m = Machine::load(name, None).unwrap();
    let mut v = m.resolved_values();
    v.set("solver.rho_inf", 1.0);
    for (k, x) in sets {
        v.set(k, *x);
    }
    Prepared::new(&m, &v, &Inputs::default()).unwrap()
}

/// The trapezoidal rule's multiplier of one sub-step h for the exponent λ: (1 + λh/2)/(1 − λh/2).
fn cayley(l: Complex64, h: f64) -> Complex64 {
    (Complex64::new(1.0, 0.0) + l * (0.5 * h)) / (Complex64::new(1.0, 0.0) - l * (0.5 * h))
}

#[test]
fn floquet_exponents_of_a_linear_machine_are_its_static_modes() {
    // the G2 machine without unbalance: the orbit is the static point, and its equations do
    // not depend on the rotor angle there (checked), so the monodromy is e^{AT}
    let mut p = prepared("krangfors_g2", &[("unbalance.mass", 0.0)]);
    let st = p.linearise(About::Static).unwrap();
    assert!(
        !st.lin.angle_averaged,
        "the G2 machine's tangent depends on the rotor angle"
    );
    let statics = p.modes_of(&st).unwrap();
    let f = floquet(
        &mut p,
        FloquetOptions {
            harmonics: 4,
            steps_per_period: None,
        },
    )
    .unwrap();
    let (fm, data) = f.modes(&mut p).unwrap();
    let unresolved = f.resolved.iter().filter(|r| !**r).count();
    assert_eq!(
        fm.len() + unresolved / 2,
        statics.len(),
        "one Floquet mode per static mode ({unresolved} unresolved multipliers)"
    );
    let h = f.substep;
    println!(
        "G2, no unbalance: period {:.5} s, {} sub-steps, closed in {} iterations ({:.1e})",
        f.period, f.steps_per_period, f.shooting_iterations, f.closure
    );
    for s in least_damped(&statics, 4) {
        let ls = s.eigenvalue();
        let (k, m) = fm
            .iter()
            .enumerate()
            .min_by(|a, b| {
                (a.1.eigenvalue() - ls)
                    .norm()
                    .total_cmp(&(b.1.eigenvalue() - ls).norm())
            })
            .unwrap();
        let lf = m.eigenvalue();
        // the discrete image: ln(cayley(λ h))/h on the branch of λ
        let ld = cayley(ls, h).ln() / h;
        let exact = (lf - ld).norm() / ls.norm();
        let cont = (lf - ls).norm() / ls.norm();
        let bound = (ls.norm() * h).powi(2) / 12.0;
        println!(
            "{:18} {:9} static {:.6} Hz zeta {:.6}; Floquet {:.6} Hz zeta {:.6} (branch {}, share {:.6}); |lF - ln(cayley)/h|/|l| = {exact:.2e}, |lF - l|/|l| = {cont:.2e} (trapezoid (|l|h)^2/12 = {bound:.2e})",
            s.kind,
            s.whirl,
            s.frequency_hz,
            s.damping_ratio,
            m.frequency_hz,
            m.damping_ratio,
            data[k].branch,
            data[k].dominant_share
        );
        assert_eq!(m.kind, s.kind);
        assert!(exact < 1e-6, "{}: {exact:.3e}", s.kind);
        assert!(cont < 1.5 * bound + 1e-6, "{}: {cont:.3e} vs {bound:.3e}", s.kind);
    }
}

#[test]
fn paper_a_rig_floquet_modes_match_the_decay_about_its_orbit() {
    let mut p = prepared("paper_a_rig", &[]);
    let st = p.linearise(About::Static).unwrap();
    let statics = p.modes_of(&st).unwrap();
    let f = floquet(
        &mut p,
        FloquetOptions {
            harmonics: 16,
            steps_per_period: None,
        },
    )
    .unwrap();
    let mean = p.modes_of(&f.mean).unwrap();
    let (fm, data) = f.modes(&mut p).unwrap();
    println!(
        "paper_a_rig with unbalance: period {:.6e} s, {} sub-steps, orbit closed in {} shooting iterations ({:.1e}), spectral radius {:.4e}, {} of {} multipliers unresolved",
        f.period,
        f.steps_per_period,
        f.shooting_iterations,
        f.closure,
        f.spectral_radius(),
        f.resolved.iter().filter(|r| !**r).count(),
        f.multipliers.len()
    );
    assert!(f.spectral_radius() < 1.0, "the rig's orbit is stable");
    for (md, fd) in fm.iter().zip(&data) {
        println!(
            "  Floquet {:12} {:9} f {:10.5} Hz zeta {:.5} |mu| {:.4e} branch {} (share {:.3}; MAC {:.3} with the orbit-mean mode {:.5} Hz zeta {:.5}, its branch {})",
            md.kind, md.whirl, md.frequency_hz, md.damping_ratio, fd.multiplier_abs, fd.branch, fd.dominant_share, fd.mac,
            fd.orbit_mean_frequency_hz, fd.orbit_mean_damping_ratio, fd.orbit_mean_branch
        );
    }
    // the slowest-decaying oscillating Floquet mode; it is also the least damped
    let osc = least_damped(&fm, fm.len());
    let md = osc
        .iter()
        .max_by(|a, b| a.eigenvalue_re.total_cmp(&b.eigenvalue_re))
        .unwrap()
        .clone();
    assert_eq!(
        md.eigenvalue(),
        osc[0].eigenvalue(),
        "the slowest-decaying mode is the least damped"
    );
    let k = fm.iter().position(|m| m.eigenvalue() == md.eigenvalue()).unwrap();
    // (a) as the static modes' check: the decay starts along the Floquet mode and is
    // projected on its left eigenvector of the monodromy; (b) independent of the Floquet
    // analysis: it starts along the orbit-mean tangent's mode the Floquet mode was paired with,
    // is projected on that mode's left eigenvector and fitted as a conjugate pair
    let j = f.index_of(&md);
    let conj = (f.exponents[j] - md.eigenvalue()).norm() > (f.exponents[j].conj() - md.eigenvalue()).norm();
    let (mu, v) = if conj {
        (f.multipliers[j].conj(), f.vectors.column(j).map(|z| z.conj()))
    } else {
        (f.multipliers[j], f.vectors.column(j).into_owned())
    };
    let wf = left_eigenvector(&f.monodromy, mu).unwrap();
    let a = f.mean.lin.state_matrix().unwrap();
    let ev = hydrogenerator::analysis::eigen::eigen(&a).unwrap();
    let target = if f.paired[j].im * md.eigenvalue_im < 0.0 {
        f.paired[j].conj()
    } else {
        f.paired[j]
    };
    let ia = (0..ev.values.len())
        .min_by(|&x, &y| {
            (ev.values[x] - target)
                .norm()
                .total_cmp(&(ev.values[y] - target).norm())
        })
        .unwrap();
    let x = ev.vectors.column(ia).into_owned();
    let w = left_eigenvector(&a, ev.values[ia]).unwrap();
    let max_k = 8;
    let own = orbit_decay(
        &mut p,
        &f.start,
        &v,
        &wf,
        &f.scales,
        1e-3,
        f.period,
        f.steps_per_period,
        10,
        3,
        max_k,
    )
    .unwrap()
    .single;
    let ind = orbit_decay(
        &mut p,
        &f.start,
        &x,
        &w,
        &f.scales,
        1e-3,
        f.period,
        f.steps_per_period,
        16,
        4,
        max_k,
    )
    .unwrap()
    .pair;
    println!(
        "least-damped Floquet mode {} {}: f {:.5} Hz zeta {:.5} (|mu| {:.4e}, branch {}, share {:.3}, step error {:.1e})",
        md.kind,
        md.whirl,
        md.frequency_hz,
        md.damping_ratio,
        data[k].multiplier_abs,
        data[k].branch,
        data[k].dominant_share,
        data[k].step_error
    );
    let mut errs = Vec::new();
    for (what, fit) in [
        ("along the Floquet mode, one exponential", &own),
        ("from the orbit-mean mode, conjugate pair", &ind),
    ] {
        let ef = fit.frequency_hz / md.frequency_hz - 1.0;
        let ez = fit.damping_ratio / md.damping_ratio - 1.0;
        println!(
            "    decay {what:42}: f {:.5} Hz ({:+.4} %) zeta {:.5} ({:+.4} %), {} periods fitted, residual {:.1e}",
            fit.frequency_hz,
            100.0 * ef,
            fit.damping_ratio,
            100.0 * ez,
            fit.samples,
            fit.residual
        );
        errs.push((what, ef, ez, fit.residual));
    }
    let fit = &own;
    // the same mode class at the static point and of the orbit-mean tangent, nearest in frequency
    let near = |ms: &[Mode]| -> Option<Mode> {
        ms.iter()
            .filter(|m| m.kind == md.kind && !m.overdamped && m.frequency_hz > 1e-3)
            .min_by(|a, b| {
                (a.frequency_hz - md.frequency_hz)
                    .abs()
                    .total_cmp(&(b.frequency_hz - md.frequency_hz).abs())
            })
            .cloned()
    };
    for (what, m) in [("static point", near(&statics)), ("orbit-mean tangent", near(&mean))] {
        if let Some(m) = m {
            println!(
                "    {what:18} {} {}: f {:.5} Hz ({:+.2} % from the decay) zeta {:.5} ({:+.2} %)",
                m.kind,
                m.whirl,
                m.frequency_hz,
                100.0 * (m.frequency_hz / fit.frequency_hz - 1.0),
                m.damping_ratio,
                100.0 * (m.damping_ratio / fit.damping_ratio - 1.0)
            );
        }
    }
    // residuals: the monodromy's left eigenvector separates μ from μ̄ only to the
    // finite-difference accuracy of Φ against |μ − μ̄| = 2|μ| sin arg μ (a beat of ≈ 2e-3 in
    // the single fit); the pair fit's residual is that of its recurrence in units of |μ|²
    for (what, ef, ez, res) in errs {
        assert!(res < 1e-2, "{what}: the decay is not one Floquet solution ({res:.2e})");
        assert!(ef.abs() < 1e-2, "{what}: frequency {ef:+.3e}");
        assert!(ez.abs() < 1e-2, "{what}: damping ratio {ez:+.3e}");
    }
}

#[test]
fn modes_floquet_json_adds_the_floquet_data_beside_the_modes() {
    let out = std::process::Command::new(env!("CARGO_BIN_EXE_hydrogenerator"))
        .args(["modes", "--machine", "paper_a_rig", "--floquet", "--json"])
        .output()
        .unwrap();
    assert!(out.status.success(), "{}", String::from_utf8_lossy(&out.stderr));
    let v: serde_json::Value = serde_json::from_slice(&out.stdout).unwrap();
    assert!(v["schema_version"].is_number());
    assert_eq!(v["operating_point"]["about"], "orbit");
    let (ms, fm) = (
        v["modes"].as_array().unwrap(),
        v["floquet"]["modes"].as_array().unwrap(),
    );
    assert!(!ms.is_empty());
    assert_eq!(ms.len(), fm.len(), "one Floquet entry per mode");
    for (m, f) in ms.iter().zip(fm) {
        assert_eq!(m["frequency_hz"], f["frequency_hz"]);
        assert_eq!(m["damping_ratio"], f["damping_ratio"]);
        assert!(f["multiplier_abs"].as_f64().unwrap() < 1.0);
    }
    assert!(v["floquet"]["spectral_radius"].as_f64().unwrap() < 1.0);
    assert!(v["floquet"]["unresolved_multipliers"].as_u64().unwrap() > 0);
}

/// Forward and backward content |u + iw|², |u − iw|² of the stator-frame pair (u, w) of a shape.
fn circular(v: &nalgebra::DVector<Complex64>, u: usize, w: usize, sign: f64) -> (f64, f64) {
    let i = Complex64::new(0.0, 1.0);
    let (a, b) = (v[u], v[w] * sign);
    ((a + i * b).norm_sqr(), (a - i * b).norm_sqr())
}

#[test]
fn floquet_labels_come_from_the_dominant_harmonic() {
    // The Paper A rig with its unbalance: a Floquet mode is named from its own periodic factor,
    // the dominant harmonic's coefficients P_k of p(t) (the motion's strongest line), not from
    // the monodromy's eigenvector (the state at phase 0). A real multiplier has a real
    // eigenvector, whose circular components are equal: read from it, the 25 Hz mode was
    // "translation none"; its line e^{(λ₀ + iω)t} P_1 whirls.
    let mut p = prepared("paper_a_rig", &[]);
    let f = floquet(
        &mut p,
        FloquetOptions {
            harmonics: 16,
            steps_per_period: None,
        },
    )
    .unwrap();
    let (fm, data) = f.modes(&mut p).unwrap();
    let mut real_multiplier = 0;
    for (md, fd) in fm.iter().zip(&data) {
        let j = f.index_of(md);
        let conj = (f.exponents[j] - md.eigenvalue()).norm() > (f.exponents[j].conj() - md.eigenvalue()).norm();
        let pk = f.harmonic_vectors[j]
            .as_ref()
            .expect("a resolved mode has its dominant harmonic");
        let pk = if conj { pk.map(|z| z.conj()) } else { pk.clone() };
        let v = f.vectors.column(j).into_owned();
        let (pair, sign) = match md.kind.as_str() {
            "translation" => ((0, 1), 1.0),
            "tilt" => ((3, 2), -1.0),
            other => panic!("the rig's resolved modes are rotor modes, not {other}"),
        };
        let (fw, bw) = circular(&pk, pair.0, pair.1, sign);
        let (vf, vb) = circular(&v, pair.0, pair.1, sign);
        println!(
            "  {:12} {:9} {:9.5} Hz branch {} (share {:.3}): dominant harmonic forward/backward {:.4}, monodromy eigenvector {:.4}",
            md.kind,
            md.whirl,
            md.frequency_hz,
            fd.branch,
            fd.dominant_share,
            fw / bw,
            vf / vb
        );
        assert_ne!(md.whirl, "none", "{} at {} Hz", md.kind, md.frequency_hz);
        assert_eq!(md.whirl, if fw > bw { "forward" } else { "backward" });
        if fd.multiplier_im.abs() <= 1e-12 * fd.multiplier_abs {
            real_multiplier += 1;
            // the old rule's reading: no direction in a real vector
            assert!((vf / vb - 1.0).abs() < 1e-9, "{vf} {vb}");
            assert!((fw / bw - 1.0).abs() > 0.1, "{fw} {bw}");
        }
    }
    assert!(
        real_multiplier >= 1,
        "the rig's orbit has a real multiplier among the resolved ones"
    );
}

#[test]
fn floquet_modes_of_the_windings_with_unresolved_multipliers() {
    // The G2 machine on heavily damped bearings (c = 1e8 N s/m): its lateral modes decay by
    // more than 1e6 within a revolution (unresolved), so the listed exponents are a part of the
    // monodromy's spectrum. The windings' modes are named by participation from the left
    // eigenvectors of the whole basis (a part alone has none: the naming once failed on it),
    // as the static point names them.
    let sets = [("bearing.c_a", 1e8), ("bearing.c_b", 1e8)];
    let mut p = prepared("krangfors_g2", &sets);
    let st = p.linearise(About::Static).unwrap();
    let statics = p.modes_of(&st).unwrap();
    let f = floquet(
        &mut p,
        FloquetOptions {
            harmonics: 4,
            steps_per_period: None,
        },
    )
    .unwrap();
    let unresolved = f.resolved.iter().filter(|r| !**r).count();
    assert!(
        unresolved > 0,
        "every multiplier resolved: the case does not test a partial spectrum"
    );
    let (fm, _) = f.modes(&mut p).unwrap();
    let windings = ["field_winding", "d_damper", "q_damper", "electromechanical"];
    let kinds = |ms: &[Mode]| -> Vec<String> {
        let mut k: Vec<String> = ms
            .iter()
            .filter(|m| windings.contains(&m.kind.as_str()))
            .map(|m| m.kind.clone())
            .collect();
        k.sort();
        k
    };
    println!(
        "{unresolved} unresolved; Floquet {:?}, static {:?}",
        kinds(&fm),
        kinds(&statics)
    );
    assert_eq!(kinds(&fm), kinds(&statics));
    assert_eq!(kinds(&fm).len(), 4);
}
