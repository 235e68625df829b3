//! Pad-assembly solver of the Paper A bearing: internal consistency (tangents, symmetry,
//! speed scaling, secant = static force) and mesh convergence.

use hydrogenerator::bearing::pad::PadAssembly;
use hydrogenerator::bearing::{BearingGeometry, Cavitation, CoefficientMap, Mesh};
use std::f64::consts::PI;

fn paper_a(mesh: Mesh) -> PadAssembly {
    PadAssembly::new(BearingGeometry::paper_a(), mesh, Cavitation::Reynolds).unwrap()
}

const OMEGA: f64 = 2000.0 * PI / 30.0;

/// Ω → 0 reduction = the static tangent stiffness with the pads re-equilibrated: central
/// differences of the static force (every pad's tilt solved again) must match it.
#[test]
fn static_reduction_is_derivative_of_static_force() {
    let mut a = paper_a(Mesh::default());
    let c = a.geometry.clearance;
    for (eps, al) in [(0.5, 0.1), (0.8, 0.3)] {
        let (x, y) = (eps * c * f64::cos(al), eps * c * f64::sin(al));
        let p = a.at(x, y, OMEGA, 0.0).unwrap();
        let h = 1e-5 * c;
        for j in 0..2 {
            let (dx, dy) = if j == 0 { (h, 0.0) } else { (0.0, h) };
            let fp = a.at(x + dx, y + dy, OMEGA, 0.0).unwrap().force;
            let fm = a.at(x - dx, y - dy, OMEGA, 0.0).unwrap().force;
            for i in 0..2 {
                let fd = -(fp[i] - fm[i]) / (2.0 * h);
                let err = (p.k[(i, j)] - fd).abs() / p.k.norm();
                assert!(
                    err < 1e-5,
                    "eps {eps}: K[{i},{j}] {} vs FD {fd} (rel {err:e})",
                    p.k[(i, j)]
                );
            }
        }
        // every pad in equilibrium: pivot moment vanishes
        for (k, pad) in p.pads.iter().enumerate() {
            let fs = pad.solution.q_force[0].hypot(pad.solution.q_force[1]);
            assert!(
                pad.solution.q_force[2].abs() < 1e-9 * fs.max(1e-6),
                "pad {k} moment {}",
                pad.solution.q_force[2]
            );
        }
    }
}

/// Massless pads on rigid pivots carry only radial (pivot-direction) load (Lund 1964): the
/// reduced coefficients are symmetric, and the static force of the whole bearing points
/// along the journal displacement at load on pad and load between pads.
#[test]
fn rigid_pivot_pads_give_symmetric_coefficients() {
    let mut a = paper_a(Mesh::default());
    let c = a.geometry.clearance;
    for (eps, al) in [(0.3, 0.0), (0.6, PI / 8.0), (0.7, 0.2)] {
        let p = a
            .at(eps * c * f64::cos(al), eps * c * f64::sin(al), OMEGA, 1.0)
            .unwrap();
        assert!((p.k[(0, 1)] - p.k[(1, 0)]).abs() < 1e-9 * p.k.norm());
        assert!((p.c[(0, 1)] - p.c[(1, 0)]).abs() < 1e-9 * p.c.norm());
        if al == 0.0 || al == PI / 8.0 {
            let fa = p.force[1].atan2(p.force[0]);
            let d = (fa - (al + PI)).rem_euclid(2.0 * PI);
            assert!(d.min(2.0 * PI - d) < 1e-9, "force direction {fa} for load angle {al}");
        }
    }
}

/// Centred journal: K and C isotropic (N ≥ 3 equal pads).
#[test]
fn centred_journal_isotropic() {
    let mut a = paper_a(Mesh::default());
    let p = a.at(0.0, 0.0, OMEGA, 1.0).unwrap();
    assert!(p.force[0].abs() < 1e-9 && p.force[1].abs() < 1e-9);
    assert!((p.k[(0, 0)] - p.k[(1, 1)]).abs() < 1e-9 * p.k[(0, 0)]);
    assert!(p.k[(0, 1)].abs() < 1e-9 * p.k[(0, 0)]);
    assert!((p.c[(0, 0)] - p.c[(1, 1)]).abs() < 1e-9 * p.c[(0, 0)]);
}

/// Local coefficients are periodic with the pad pitch; K ∝ ω and C independent of ω.
#[test]
fn pitch_periodicity_and_speed_scaling() {
    let mut a = paper_a(Mesh::default());
    let c = a.geometry.clearance;
    let eps = 0.6;
    let al = 0.13;
    let local = |a: &mut PadAssembly, al: f64, om: f64| {
        let p = a.at(eps * c * al.cos(), eps * c * al.sin(), om, 1.0).unwrap();
        let t = hydrogenerator::bearing::map::rotation(al);
        (t * p.k * t.transpose(), t * p.c * t.transpose())
    };
    let (k1, c1) = local(&mut a, al, OMEGA);
    let (k2, c2) = local(&mut a, al + 2.0 * PI / 8.0, OMEGA);
    assert!((k1 - k2).norm() < 1e-8 * k1.norm(), "{k1} vs {k2}");
    assert!((c1 - c2).norm() < 1e-8 * c1.norm());
    let (k3, c3) = local(&mut a, al, 0.5 * OMEGA);
    assert!((k1 * 0.5 - k3).norm() < 1e-8 * k1.norm());
    assert!((c1 - c3).norm() < 1e-8 * c1.norm());
}

/// Secant stiffness [PaperA, eq. 10] of the static (Ω = 0) coefficients reproduces the static film
/// force along a ray: c_b ∫₀^ε k_ξξ dζ = −F_ξ(ε) and c_b ∫₀^ε k_ηξ dζ = −F_η(ε).
#[test]
fn secant_of_static_stiffness_is_static_force() {
    let mut a = paper_a(Mesh::default());
    let eps: Vec<f64> = (0..=32).map(|i| 0.8 * i as f64 / 32.0).collect();
    for al in [0.0, 0.2] {
        let m = CoefficientMap::generate(&mut a, &eps, 3, OMEGA, 0.0).unwrap();
        // the α = al column: generate() uses its own α grid; use a 1-angle sweep instead
        let _ = m;
        let c = a.geometry.clearance;
        a.reset_warm_start();
        let t = hydrogenerator::bearing::map::rotation(al);
        let pts: Vec<_> = eps
            .iter()
            .map(|e| {
                let p = a.at(e * c * al.cos(), e * c * al.sin(), OMEGA, 0.0).unwrap();
                let kl = t * p.k * t.transpose();
                let fl = t * nalgebra::Vector2::new(p.force[0], p.force[1]);
                (kl[(0, 0)], kl[(1, 0)], fl[0], fl[1])
            })
            .collect();
        // Simpson over the ε grid (32 intervals)
        let h = eps[1] - eps[0];
        let simpson = |f: &dyn Fn(usize) -> f64| {
            let mut s = f(0) + f(32);
            for i in 1..32 {
                s += f(i) * if i % 2 == 1 { 4.0 } else { 2.0 };
            }
            s * h / 3.0
        };
        let i_xi = c * simpson(&|i| pts[i].0);
        let i_eta = c * simpson(&|i| pts[i].1);
        let (fxi, feta) = (pts[32].2, pts[32].3);
        assert!((i_xi + fxi).abs() < 2e-3 * fxi.abs(), "alpha {al}: {i_xi} vs {}", -fxi);
        assert!(
            (i_eta + feta).abs() < 2e-3 * fxi.abs(),
            "alpha {al}: {i_eta} vs {}",
            -feta
        );
    }
}

/// Mesh convergence of the coefficients at ε = 0.7, load on pad: the error falls as h², and
/// the default mesh (40 × 12) is within 1 % of the Richardson extrapolate.
#[test]
fn mesh_convergence_second_order() {
    let c = BearingGeometry::paper_a().clearance;
    let val = |nt: usize, nz: usize| {
        let mut a = paper_a(Mesh {
            n_theta: nt,
            n_z: nz,
            axial: hydrogenerator::bearing::Axial::Finite,
        });
        let p = a.at(0.7 * c, 0.0, OMEGA, 1.0).unwrap();
        (p.k[(0, 0)], p.c[(0, 0)], p.force[0])
    };
    let v1 = val(20, 6);
    let v2 = val(40, 12);
    let v3 = val(80, 24);
    for (name, a, b, cc) in [
        ("kxx", v1.0, v2.0, v3.0),
        ("cxx", v1.1, v2.1, v3.1),
        ("Fx", v1.2, v2.2, v3.2),
    ] {
        let order = ((a - b) / (b - cc)).abs().log2();
        let extrap = cc + (cc - b) / 3.0;
        let err_default = (b - extrap).abs() / extrap.abs();
        eprintln!("{name}: {a:.6e} {b:.6e} {cc:.6e} order {order:.3} default-mesh error {err_default:.2e}");
        assert!((1.7..2.3).contains(&order), "{name}: order {order}");
        assert!(err_default < 0.01, "{name}: default mesh error {err_default}");
    }
}
