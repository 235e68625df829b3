//! The flexible rim with the Maxwell-stress pole law (`magnetic.model = 1`) and with
//! tilting-pad bearings on the hub (`bearing.model = 1`): consistency with the linear law at
//! the nominal gap, closed forms, agreement with the rigid machine's Maxwell integration, exact
//! tangents, the synchronous orbit on the bearings, machine-file coefficient tables.

use hydrogenerator::bearing::fit::ExpFit;
use hydrogenerator::bearing::map::CurveSet;
use hydrogenerator::machine::Machine;
use hydrogenerator::mechanics::rim::{dof, magnetic, spec, RimModel, RimParams};
use hydrogenerator::params::ParamValues;
use hydrogenerator::sim::rim::RimSim;
use hydrogenerator::sim::rim_nonlinear::{centre_linearisation, RimNonlinear};
use hydrogenerator::sim::{self, Inputs, MachineSim, SolverSettings};
use nalgebra::DVector;
use std::f64::consts::PI;

fn preset(name: &str) -> &'static str {
    hydrogenerator::machine::PRESETS
        .iter()
        .find(|(n, _)| *n == name)
        .unwrap()
        .1
}

/// Machine from the Paper B prototype text (`paper_b`: the prototype rotor with Paper B's
/// tangential law) plus `extra`, and its values with `set` applied.
fn machine(extra: &str, set: &[(&str, f64)]) -> (Machine, ParamValues) {
    let m = Machine::parse(&format!("{}\n{extra}\n", preset("paper_b")), "test.toml").unwrap();
    let mut v = m.effective_values();
    for s in sim::common_specs() {
        v.0.entry(s.name.to_string()).or_insert(s.default);
    }
    for (k, x) in set {
        v.set(k, *x);
    }
    (m, v)
}

fn params(set: &[(&str, f64)]) -> RimParams {
    RimParams::from_values(&machine("", set).1).unwrap()
}

const ON: Inputs = Inputs {
    f_grid: 50.0,
    excitation: 1.0,
    t_hyd: 0.0,
    breaker: true,
    ..Inputs::DEFAULT
};

#[test]
fn maxwell_law_from_table_1_shares_tangent_and_preload_with_the_linear_law() {
    let p = params(&[(spec::MAG_MODEL.name, 1.0)]);
    let mx = p.maxwell.expect("maxwell");
    let d0 = p.air_gap();
    // B0 from k_mδ: F0 = −k δ0/2 = R_g L W_n B0²/(2μ0)
    let f0 = -p.mag_k_radial * d0 / 2.0;
    let (f, df) = mx.pole_force(d0, 1.0).unwrap();
    assert!((f - f0).abs() < 1e-9 * f0, "{f} vs {f0}");
    assert!(
        (df - p.mag_k_radial).abs() < 1e-12 * p.mag_k_radial.abs(),
        "tangent {df}"
    );
    // the linear law's force at δ0 agrees to Table 1's rounding
    let f_lin = p.mag_k_radial * d0 + p.mag_preload;
    println!(
        "VALIDATION|rim Maxwell|B0 derived from k_m_delta|{:.4} T|F0 = {f0:.5e} N per pole|linear law at the nominal gap {f_lin:.5e} N|mismatch {:+.3} %",
        mx.b0,
        100.0 * mx.mismatch
    );
    assert!((mx.mismatch - (f_lin / f0 - 1.0)).abs() < 1e-15 && mx.mismatch.abs() < 0.005);
    assert!((mx.b0 - 1.084).abs() < 0.001, "{}", mx.b0);
    // radial_force of the linear and the Maxwell law: same tangent at δ0 (central differences),
    // the Maxwell one steeper below δ0 ((δ0/δ)³) and the difference quadratic in δ − δ0
    let pl = params(&[]);
    let h = 1e-7;
    let tan = |p: &RimParams, g: f64| {
        (magnetic::radial_force(p, g + h, 1.0) - magnetic::radial_force(p, g - h, 1.0)) / (2.0 * h)
    };
    assert!((tan(&p, d0) - tan(&pl, d0)).abs() < 1e-6 * p.mag_k_radial.abs());
    let diff =
        |dg: f64| magnetic::radial_force(&p, d0 - dg, 1.0) - magnetic::radial_force(&pl, d0 - dg, 1.0) - (f0 - f_lin);
    let (a, b) = (diff(1e-3), diff(5e-4));
    assert!((a / b - 4.0).abs() < 0.2, "second order: {a} / {b}");
    // excitation: F ∝ e²
    assert!((magnetic::radial_force(&p, d0, 0.5) - 0.25 * f).abs() < 1e-9 * f);
    // an inconsistent preload is refused with the reason
    let e = RimParams::from_values(&machine("", &[(spec::MAG_MODEL.name, 1.0), (spec::MAG_PRELOAD.name, 5e5)]).1)
        .unwrap_err();
    assert!(
        e.to_string().contains("preload") && e.to_string().contains("1.5"),
        "{e}"
    );
}

#[test]
fn maxwell_pull_of_a_displaced_rigid_rotor_is_the_closed_form_and_the_rigid_machines() {
    // Hub displaced by ε δ0 along x, rim undeformed (DOFs from the hub): Σ F_j ê_j =
    // n F0 ε/(1 − ε²)^{3/2} (the pole sum of 1/(1 − ε cos)², exact to O(ρⁿ)); and the rigid
    // machine's distributed Maxwell integration of the same air gap (R_g, L, B0, 52 poles).
    use hydrogenerator::magnetics::{airgap, GapGeometry, MagneticConfig, MagneticModel};
    use hydrogenerator::mechanics::rigid4dof::magnetic::RigidMagnetics;
    let p = params(&[(spec::MAG_MODEL.name, 1.0)]);
    let mx = p.maxwell.unwrap();
    let n = p.pole_count;
    let d0 = p.air_gap();
    let geom = GapGeometry {
        rotor_radius: p.pole_face_radius,
        stator_radius: p.stator_radius,
        length: p.rim_height,
        poles: n as u32,
    };
    let cfg = MagneticConfig {
        model: MagneticModel::Maxwell,
        b0: mx.b0,
        k_m: airgap::behrend_stiffness(geom.radius(), geom.length, mx.b0, d0),
        saturation: 0.0,
        points_per_pole: 64,
        axial_points: 1,
    };
    let rigid = RigidMagnetics::new(
        cfg,
        geom,
        0.0,
        1.0 / 3.0,
        Default::default(),
        nalgebra::Matrix4::zeros(),
    );
    println!("VALIDATION|rim Maxwell|eps|rim pole sum [N]|closed form n F0 eps/(1-eps^2)^1.5|rigid machine (distributed)|rel. difference rim vs rigid");
    for eps in [0.05, 0.2, 0.4, 0.6] {
        let mut u = vec![0.0; 3 + 3 * p.ring_nodes()];
        u[dof::XI] = eps * d0;
        let fx: f64 = magnetic::gaps(&p, &u, 0.3)
            .iter()
            .enumerate()
            .map(|(j, (g, _))| magnetic::radial_force(&p, *g, 1.0) * (2.0 * PI * j as f64 / n as f64).cos())
            .sum();
        let closed = n as f64 * mx.f0 * eps / (1.0 - eps * eps).powf(1.5);
        assert!((fx - closed).abs() < 1e-9 * closed, "ε {eps}: {fx} vs {closed}");
        // the rigid machine integrates the stress with the gap varying over each pole
        let fr = rigid
            .force(&nalgebra::Vector4::new(eps * d0, 0.0, 0.0, 0.0), 0.3, 1.0)
            .unwrap()[0];
        let rel = fx / fr - 1.0;
        println!("VALIDATION|rim Maxwell|{eps}|{fx:.6e}|{closed:.6e}|{fr:.6e}|{rel:+.2e}");
        // the same field; the rim lumps each pole on its axis at its centre gap: the sector
        // factor c_n = n W_n/π (−2.4e-4 for 52 poles) and the gap variation over one pitch,
        // which stays below 1e-6 here
        let cn = n as f64 * hydrogenerator::magnetics::maxwell::sector_weight(n as u32) / PI;
        assert!(
            (rel - (cn - 1.0)).abs() < 1e-6,
            "ε {eps}: {rel:e} vs c_n − 1 = {:e}",
            cn - 1.0
        );
    }
}

#[test]
fn maxwell_rim_tends_to_the_linear_law_and_stays_on_its_synchronous_state() {
    // A rotor shape of order 1 (constant on the rotating axes) at f_e = 0 and at 50 Hz. The
    // Maxwell state differs from the linear law's by O(d²) (halving d halves the relative
    // difference), and the time integration stays on the Newton synchronous state.
    let shape = |d: f64| {
        let v: Vec<String> = (0..52)
            .map(|j| format!("{:e}", d * (2.0 * PI * j as f64 / 52.0).cos()))
            .collect();
        format!(
            "[shapes.rotor.upper]\nvalues = [{0}]\n[shapes.rotor.lower]\nvalues = [{0}]",
            v.join(", ")
        )
    };
    let hub = |d: f64, model: f64, f: f64| -> (f64, RimSim) {
        let (m, v) = machine(&shape(d), &[(spec::MAG_MODEL.name, model), ("solver.max_step", 5e-4)]);
        let p = RimParams::from_values(&v).unwrap().with_shapes(&m.shapes);
        let mut s = RimSim::new(p, SolverSettings::from_values(&v).unwrap()).unwrap();
        s.initialize(0.0, &Inputs { f_grid: f, ..ON }).unwrap();
        (s.state().q[dof::XI].hypot(s.state().q[dof::ETA]), s)
    };
    // rel(d) = a + c d² + O(d⁴) (the pull is odd in the displacement, ε/(1 − ε²)^{3/2}): the
    // intercept a is the Maxwell tangent at the static gap (the rim expanded by the preload, not
    // δ0) against the constant linear tangent; the nonlinear part quarters when d halves
    let rel = |d: f64| hub(d, 1.0, 0.0).0 / hub(d, 0.0, 0.0).0 - 1.0;
    let (r4, r2, r1) = (rel(2e-3), rel(1e-3), rel(5e-4));
    let ratio = (r4 - r2) / (r2 - r1);
    println!("VALIDATION|rim Maxwell|order-1 rotor shape d = 2 / 1 / 0.5 mm, f_e = 0: hub displacement Maxwell/linear - 1|{r4:.4e}|{r2:.4e}|{r1:.4e}|difference ratio {ratio:.3} (d²: 4)");
    assert!(r4 > r2 && (ratio - 4.0).abs() < 0.2, "{r4} {r2} {r1}");
    let (_, mut s) = hub(2e-3, 1.0, 50.0);
    let q0 = s.state().q.clone();
    let scale = q0.norm();
    let mut worst = 0.0f64;
    for _ in 0..20 {
        s.step(0.01, &ON).unwrap();
        worst = worst.max((&s.state().q - &q0).norm() / scale);
    }
    println!("VALIDATION|rim Maxwell|time domain from the synchronous state, 0.2 s|max deviation / |u||{worst:.2e}");
    assert!(worst < 1e-6, "{worst:e}");
}

/// Sixteen fits (order of CurveSet::curves) of a load-angle-independent synthetic bearing of
/// the size of the prototype's (K ≈ 6e8 N/m, C ≈ 4e7 N s/m at ε = 0, stiffening).
fn synthetic_fits(cross: f64) -> Vec<[f64; 4]> {
    let mut f = Vec::new();
    for coef in 0..8 {
        let (a, c) = match coef {
            0 | 3 => (6e8, 3e6),
            1 => (cross, 0.0),
            2 => (-cross, 0.0),
            4 | 7 => (4e7, 2e5),
            _ => (0.0, 0.0),
        };
        for _ in 0..2 {
            f.push([a, 0.3, c, 5.0]);
        }
    }
    f
}

fn coefficients(pos: &str, fits: &[[f64; 4]]) -> String {
    let rows: Vec<String> = fits
        .iter()
        .map(|r| format!("[{:e}, {}, {:e}, {}]", r[0], r[1], r[2], r[3]))
        .collect();
    format!(
        "[bearing.{pos}.coefficients]\nsource = \"synthetic test data\"\nspeed = 12.083048667653\neps_max = 0.9\nfits = [{}]\n",
        rows.join(", ")
    )
}

#[test]
fn state_force_tangent_matches_finite_differences() {
    let extra = format!(
        "{}{}",
        coefficients("upper", &synthetic_fits(5e7)),
        coefficients("lower", &synthetic_fits(0.0))
    );
    let (m, v) = machine(&extra, &[(spec::MAG_MODEL.name, 1.0), (spec::BEARING_MODEL.name, 1.0)]);
    let p = RimParams::from_values(&v).unwrap();
    let b = sim::rim_nonlinear::build_bearings(&v, &m, p.speed(50.0)).unwrap();
    let nl = RimNonlinear::new(b);
    let n = 3 + 3 * p.ring_nodes();
    let mut q = DVector::from_fn(n, |i, _| 1e-5 * ((i * 7 % 11) as f64 - 5.0) / 5.0);
    q[dof::XI] = 6e-5;
    q[dof::ETA] = -3e-5;
    let v = DVector::from_fn(n, |i, _| 1e-4 * ((i * 3 % 7) as f64 - 3.0));
    let (om, th) = (p.speed(50.0), 0.37);
    let (_, t) = nl.residual(&p, &q, &v, th, om, 1.0, true).unwrap();
    let t = t.unwrap();
    // hub block: ∂R/∂h, ∂R/∂ḣ
    for (k, idx) in [dof::XI, dof::ETA].into_iter().enumerate() {
        for (deriv_v, h) in [(false, 1e-9), (true, 1e-7)] {
            let (mut qp, mut qm, mut vp, mut vm) = (q.clone(), q.clone(), v.clone(), v.clone());
            if deriv_v {
                vp[idx] += h;
                vm[idx] -= h;
            } else {
                qp[idx] += h;
                qm[idx] -= h;
            }
            let rp = nl.residual(&p, &qp, &vp, th, om, 1.0, false).unwrap().0;
            let rm = nl.residual(&p, &qm, &vm, th, om, 1.0, false).unwrap().0;
            let col = (rp - rm) / (2.0 * h);
            // Maxwell adds to the hub block through the poles: Σ −s_j ê ê ᵀ
            let mut expect = if deriv_v {
                t.hub_v.column(k).into_owned()
            } else {
                t.hub_q.column(k).into_owned()
            };
            if !deriv_v {
                for &(j, s) in &t.poles {
                    let a = 2.0 * PI * j as f64 / 52.0;
                    let e = nalgebra::Vector2::new(a.cos(), a.sin());
                    expect -= e * (s * e[k]);
                }
            }
            let scale = expect.norm().max(1e3);
            for r in 0..2 {
                let got = col[[dof::XI, dof::ETA][r]];
                assert!(
                    (got - expect[r]).abs() < 1e-5 * scale,
                    "∂R{r}/∂{}{k}: {got} vs {}",
                    if deriv_v { "v" } else { "q" },
                    expect[r]
                );
            }
        }
    }
    // a pole column: ∂R/∂u_j = −s_j c_j
    let j = 5;
    let idx = dof::u(p.pole_node(j));
    let h = 1e-9;
    let (mut qp, mut qm) = (q.clone(), q.clone());
    qp[idx] += h;
    qm[idx] -= h;
    let col = (nl.residual(&p, &qp, &v, th, om, 1.0, false).unwrap().0
        - nl.residual(&p, &qm, &v, th, om, 1.0, false).unwrap().0)
        / (2.0 * h);
    let s = t.poles[j].1;
    assert!((col[idx] + s).abs() < 1e-5 * s.abs(), "{} vs {}", col[idx], -s);
}

#[test]
fn synchronous_orbit_on_tilting_pads_matches_the_rigid_rotor_balance() {
    // Rigid rotor (rim and plates very stiff, no magnetic field): on a circular synchronous
    // orbit of radius r the film force (both bearings) balances the unbalance and the
    // centrifugal force M Ω² r. Solved here by bisection on r with the law alone; the machine
    // must find the same orbit by its Newton start and keep it in the time domain.
    let extra = format!(
        "{}{}",
        coefficients("upper", &synthetic_fits(3e7)),
        coefficients("lower", &synthetic_fits(3e7))
    );
    let set = [
        (spec::BEARING_MODEL.name, 1.0),
        (spec::RIM_E.name, 1e13),
        (spec::PLATES_K_RADIAL.name, 1e13),
        (spec::PLATES_K_TANGENTIAL.name, 1e13),
        (spec::RIM_STRUCT_DAMPING.name, 0.0),
        (spec::UNBALANCE_MASS.name, 100.0),
        (spec::UNBALANCE_RADIUS.name, 4.0),
        ("bearing.upper.load_angle_model", 1.0),
        ("bearing.lower.load_angle_model", 1.0),
        ("solver.max_step", 1e-3),
    ];
    let (m, v) = machine(&extra, &set);
    let p = RimParams::from_values(&v).unwrap();
    let om = p.speed(50.0);
    let b = sim::rim_nonlinear::build_bearings(&v, &m, om).unwrap();
    let fu = p.unbalance_mass * p.unbalance_radius * om * om;
    let mt = p.total_mass();
    let g = |r: f64| {
        let mut f = [0.0; 2];
        for law in &b {
            let s = law.evaluate([r, 0.0], [0.0, om * r], om);
            f[0] += s.force[0];
            f[1] += s.force[1];
        }
        (f[0] + mt * om * om * r).hypot(f[1]) - fu
    };
    let (mut lo, mut hi) = (0.0, 0.85 * 0.13e-3);
    assert!(g(hi) > 0.0);
    for _ in 0..100 {
        let mid = 0.5 * (lo + hi);
        if g(mid) > 0.0 {
            hi = mid;
        } else {
            lo = mid;
        }
    }
    let r = 0.5 * (lo + hi);
    let mut s = sim::build(&m, &v).unwrap();
    let inputs = Inputs { excitation: 0.0, ..ON };
    s.initialize(0.0, &inputs).unwrap();
    let radius = |o: &sim::Outputs| o.shaft_x.hypot(o.shaft_y);
    let r0 = radius(&s.outputs());
    let mut worst = 0.0f64;
    for _ in 0..30 {
        s.step(0.01, &inputs).unwrap();
        worst = worst.max((radius(&s.outputs()) - r).abs() / r);
    }
    let o = s.outputs();
    println!(
        "VALIDATION|rim tilting pad|synchronous orbit radius, rigid-rotor balance|{r:.6e} m|steady start {r0:.6e} m|time domain max rel. deviation over 0.3 s {worst:.2e}|eps {:.4}",
        o.bearing_upper_eccentricity
    );
    assert!((r0 - r).abs() < 1e-6 * r, "{r0} vs {r}");
    assert!(worst < 1e-4, "{worst:e}");
    // two identical bearings share the load; bearing.Fx/Fy is their sum; the film force
    // balances the inertia and unbalance of the rotor
    assert!((o.bearing_upper_fx - o.bearing_lower_fx).abs() < 1e-9 * o.bearing_fx.abs());
    assert!((o.bearing_fx - o.bearing_upper_fx - o.bearing_lower_fx).abs() < 1e-9 * o.bearing_fx.abs());
    assert!((o.bearing_upper_eccentricity - r / 0.13e-3).abs() < 1e-6);
    let ftot = o.bearing_fx.hypot(o.bearing_fy);
    assert!(ftot > 0.5 * fu, "{ftot} vs {fu}");
    // `orbit` finds the same circle from the periodic solution
    let sys = hydrogenerator::analysis::rim_orbit::periodic_system(&m, &v, &inputs).unwrap();
    let orb = hydrogenerator::analysis::rim_orbit::rim_orbit(&sys, 64).unwrap();
    assert!((orb.forward_radius_m - r).abs() < 1e-6 * r && orb.backward_radius_m < 1e-9 * r);
    // the matrices carry the centre linearisation of the pads
    let (k0, c0) = centre_linearisation(&b, om);
    assert!((k0 - 2.0 * (6e8 + 3e6)).abs() < 1e-6 * k0 && (c0 - 2.0 * (4e7 + 2e5)).abs() < 1e-6 * c0);
}

#[test]
fn a_bearing_that_cannot_carry_the_load_is_refused_at_start() {
    // weak bearings (1 % of the synthetic ones) against a large unbalance
    let weak: Vec<[f64; 4]> = synthetic_fits(0.0)
        .iter()
        .map(|r| [r[0] * 0.01, r[1], r[2] * 0.01, r[3]])
        .collect();
    let extra = format!("{}{}", coefficients("upper", &weak), coefficients("lower", &weak));
    let (m, v) = machine(
        &extra,
        &[
            (spec::BEARING_MODEL.name, 1.0),
            (spec::UNBALANCE_MASS.name, 2000.0),
            (spec::UNBALANCE_RADIUS.name, 4.0),
        ],
    );
    let mut s = sim::build(&m, &v).unwrap();
    let e = s
        .initialize(0.0, &Inputs { excitation: 0.0, ..ON })
        .unwrap_err()
        .to_string();
    assert!(e.contains("cannot carry") || e.contains("unstable"), "{e}");
    // and with the field on, the magnetic pull (4.3e8 N/m on the rigid translation) exceeds
    // the weak bearings (1.2e7 N/m): statically unstable, refused
    let mut s = sim::build(&m, &v).unwrap();
    let e = s.initialize(0.0, &ON).unwrap_err().to_string();
    assert!(e.contains("unstable"), "{e}");
}

#[test]
fn machine_file_coefficient_tables_reach_the_force_law() {
    // rows, file and fits give the CurveSet constructors' results; bad input is refused
    let fits = synthetic_fits(1e7);
    let (m, _) = machine(&coefficients("upper", &fits), &[]);
    let ef: Vec<ExpFit> = fits
        .iter()
        .map(|r| ExpFit {
            a: r[0],
            b: r[1],
            c: r[2],
            d: r[3],
        })
        .collect();
    let want = CurveSet::from_fits(&ef, 12.083048667653, 0.9, "x").unwrap();
    let got = m.bearing_coefficients[0].as_ref().unwrap();
    assert_eq!(got.curves, want.curves);
    assert!(got.source.contains("synthetic test data"));
    assert!(m.bearing_coefficients[1].is_none());
    // a table: the fits sampled at 10 eccentricities, inline and as a file
    let eps: Vec<f64> = (0..10).map(|i| 0.1 * i as f64).collect();
    let rows: Vec<[f64; 17]> = eps
        .iter()
        .map(|&e| {
            let mut r = [0.0; 17];
            r[0] = e;
            for i in 0..16 {
                r[1 + i] = ef[i].eval(e).0;
            }
            r
        })
        .collect();
    let inline: Vec<String> = rows
        .iter()
        .map(|r| {
            format!(
                "[{}]",
                r.iter().map(|x| format!("{x:e}")).collect::<Vec<_>>().join(", ")
            )
        })
        .collect();
    let text = format!(
        "[bearing.lower.coefficients]\nsource = \"table\"\nspeed = 12.0\nrows = [{}]\n",
        inline.join(", ")
    );
    let (m, _) = machine(&text, &[]);
    let want = CurveSet::from_table(&rows, 12.0, "x").unwrap();
    assert_eq!(m.bearing_coefficients[1].as_ref().unwrap().curves, want.curves);
    let dir = std::env::temp_dir().join(format!("rimx_coeff_{}", std::process::id()));
    std::fs::create_dir_all(&dir).unwrap();
    let body: String = rows
        .iter()
        .map(|r| r.iter().map(|x| format!("{x:e}")).collect::<Vec<_>>().join(" ") + "\n")
        .collect();
    std::fs::write(dir.join("lower.txt"), format!("# eps, K+ K- ...\n{body}")).unwrap();
    let file = dir.join("m.toml");
    std::fs::write(
        &file,
        format!(
            "{}\n[bearing.lower.coefficients]\nsource = \"file\"\nspeed = 12.0\nfile = \"lower.txt\"\n",
            preset("prototype")
        ),
    )
    .unwrap();
    let m = Machine::load(file.to_str().unwrap(), None).unwrap();
    assert_eq!(m.bearing_coefficients[1].as_ref().unwrap().curves, want.curves);
    // the law built from it is Paper A's law on those curves
    let (_, v) = machine("", &[(spec::BEARING_MODEL.name, 1.0)]);
    let b = sim::rim_nonlinear::build_bearings(&v, &m, 12.0).unwrap();
    let st = b[1].evaluate([0.3 * 0.13e-3, 0.0], [0.0, 0.0], 12.0);
    let sec = want.curves[0].secant(0.3).0;
    assert!((st.force[0] + sec * 0.3 * 0.13e-3).abs() < 1e-9 * sec * 0.3 * 0.13e-3);
    for (bad, why) in [
        ("[bearing.upper.coefficients]\nspeed = 1.0\nfits = []\n", "source"),
        (
            "[bearing.upper.coefficients]\nsource = \"s\"\nspeed = 1.0\nfits = [[1, 2, 3, 4]]\neps_max = 0.5\n",
            "16",
        ),
        (
            "[bearing.upper.coefficients]\nsource = \"s\"\nspeed = 1.0\nfits = [[1, 2, 3, 4]]\n",
            "eps_max",
        ),
        (
            "[bearing.upper.coefficients]\nsource = \"s\"\nspeed = -1.0\nfits = []\n",
            "speed",
        ),
        ("[bearing.upper.coefficents]\nsource = \"s\"\n", "coefficents"),
        (
            "[bearing.upper.coefficients]\nsource = \"s\"\nspeed = 1.0\nfile = \"nope.txt\"\nfits = []\n",
            "exactly one",
        ),
    ] {
        let e = Machine::parse(&format!("{}\n{bad}", preset("prototype")), "bad.toml")
            .unwrap_err()
            .to_string();
        assert!(e.contains(why), "{why}: {e}");
    }
}

#[test]
fn prototype_tilting_pad_preset_runs_on_its_assumed_bearings() {
    // The preset variant: pad-solver maps of the assumed geometry at 50 Hz, both bearings
    // identical (computed once), the machine stable and the orbit inside the map.
    let m = Machine::load("prototype_tilting_pad", None).unwrap();
    let mut v = m.effective_values();
    for s in sim::common_specs() {
        v.0.entry(s.name.to_string()).or_insert(s.default);
    }
    v.set("unbalance.mass", 100.0);
    v.set("unbalance.radius", 4.0);
    let p = RimParams::from_values(&v).unwrap();
    let b = sim::rim_nonlinear::build_bearings(&v, &m, p.speed(50.0)).unwrap();
    let (k0, c0) = centre_linearisation(&b, p.speed(50.0));
    let mut s = sim::build(&m, &v).unwrap();
    s.initialize(0.0, &ON).unwrap();
    // the start neglects the 8-pad ripple of the film force: measure what the time domain adds
    let radius = |o: &sim::Outputs| o.shaft_x.hypot(o.shaft_y);
    let r0 = radius(&s.outputs());
    let mut dev = 0.0f64;
    for _ in 0..20 {
        s.step(0.01, &ON).unwrap();
        dev = dev.max((radius(&s.outputs()) - r0).abs() / r0);
    }
    println!("VALIDATION|rim tilting pad|prototype_tilting_pad, 100 kg at 4 m: orbit radius over 0.2 s vs the synchronous start|max rel. deviation {dev:.2e}");
    assert!(dev < 1e-4, "{dev}");
    let o = s.outputs();
    println!(
        "VALIDATION|rim tilting pad|prototype_tilting_pad (assumed bearings)|centre stiffness of both {k0:.4e} N/m, damping {c0:.4e} N s/m (Table 1: 3.16e9, 4.12e8)|100 kg at 4 m: eps {:.4}, bearing force {:.4e} N",
        o.bearing_upper_eccentricity,
        o.bearing_fx.hypot(o.bearing_fy)
    );
    assert!(o.bearing_upper_eccentricity > 0.0 && o.bearing_upper_eccentricity < 0.95);
    assert_eq!(o.bearing_upper_fx, o.bearing_lower_fx);
    let model = RimModel::new(p);
    assert!(model.p.tilting_pad);
}

#[test]
fn speed_model_state_force_tangent_matches_finite_differences() {
    // The generalised state force of the variable-speed machine — hub and pole rows and the
    // rotor slot (bearing moment (S h)ᵀR_B, Maxwell torque −Σ r_j ∂δ_j/∂Θ) — with the Maxwell
    // law on Θ-dependent gaps (stator shape, static eccentricity) and cross-coupled pads: the
    // columns of −∂R/∂q and −∂R/∂q̇ that the Newton matrix gets, rotor row and columns included,
    // against central differences (ψ = q[SLOT] enters through Θ, q̇[SLOT] through Ω).
    use hydrogenerator::mechanics::rim::speed::SLOT;
    use hydrogenerator::solver::bordered_banded::RingArrow;
    let extra = format!(
        "{}{}[shapes.stator.upper]\nharmonics = [[2, 1e-4, 3e-5], [3, -2e-5, 4e-5]]\n[shapes.stator.lower]\nharmonics = [[2, 1e-4, 3e-5]]\n",
        coefficients("upper", &synthetic_fits(5e7)),
        coefficients("lower", &synthetic_fits(0.0))
    );
    let (m, vals) = machine(
        &extra,
        &[
            (spec::MAG_MODEL.name, 1.0),
            (spec::BEARING_MODEL.name, 1.0),
            (spec::STATOR_ECC_X.name, 2e-4),
            (spec::STATOR_ECC_Y.name, -1e-4),
        ],
    );
    let p = RimParams::from_values(&vals).unwrap().with_shapes(&m.shapes);
    let nl = RimNonlinear::new(sim::rim_nonlinear::build_bearings(&vals, &m, p.speed(50.0)).unwrap());
    let n = 3 + 3 * p.ring_nodes();
    let mut q = DVector::from_fn(n, |i, _| 1e-5 * ((i * 7 % 11) as f64 - 5.0) / 5.0);
    q[dof::XI] = 6e-5;
    q[dof::ETA] = -3e-5;
    let mut v = DVector::from_fn(n, |i, _| 1e-4 * ((i * 3 % 7) as f64 - 3.0));
    v[SLOT] = 0.3;
    let (om, th) = (p.speed(50.0) + v[SLOT], 0.37);
    let force =
        |q: &DVector<f64>, v: &DVector<f64>, th: f64, om: f64| nl.speed_force(&p, q, v, th, om, 1.0, None).unwrap();
    let r0 = force(&q, &v, th, om);
    assert!(r0[SLOT] != 0.0 && r0[dof::XI] != 0.0);
    let (mut aq, mut av) = (RingArrow::zeros(p.ring_nodes()), RingArrow::zeros(p.ring_nodes()));
    nl.speed_force(&p, &q, &v, th, om, 1.0, Some((&mut aq, 1.0, 0.0, true)))
        .unwrap();
    nl.speed_force(&p, &q, &v, th, om, 1.0, Some((&mut av, 0.0, 1.0, true)))
        .unwrap();
    let node = p.pole_node(5);
    let mut worst = 0.0f64;
    for col in [dof::XI, dof::ETA, SLOT, dof::u(node), dof::v(node), dof::psi(node + 1)] {
        for wrt_v in [false, true] {
            let (a, h) = if wrt_v { (&av, 1e-6) } else { (&aq, 1e-9) };
            let fd = if col == SLOT {
                // ψ: the hub angle; the slip: the speed
                let (hs, mut plus, mut minus) = (1e-6, (th, om), (th, om));
                if wrt_v {
                    plus.1 += hs;
                    minus.1 -= hs;
                } else {
                    plus.0 += hs;
                    minus.0 -= hs;
                }
                (force(&q, &v, plus.0, plus.1) - force(&q, &v, minus.0, minus.1)) / (2.0 * hs)
            } else {
                let (mut qp, mut qm, mut vp, mut vm) = (q.clone(), q.clone(), v.clone(), v.clone());
                if wrt_v {
                    vp[col] += h;
                    vm[col] -= h;
                } else {
                    qp[col] += h;
                    qm[col] -= h;
                }
                (force(&qp, &vp, th, om) - force(&qm, &vm, th, om)) / (2.0 * h)
            };
            let mut e = DVector::zeros(n);
            e[col] = 1.0;
            let got = -a.mul(&e);
            let err = (&got - &fd).norm() / fd.norm().max(1.0);
            worst = worst.max(err);
            assert!(err < 1e-5, "column {col} (q̇: {wrt_v}): {err:e}, |∂R| {:e}", fd.norm());
        }
    }
    println!("VALIDATION|rim speed model|state-force tangent (pads + Maxwell, rotor row and columns) vs central differences|max rel. column error {worst:.1e}");
}

/// The rim machine of `extra` and `set` on the speed model, with the damper that gives the
/// rigid rotor's swing the damping ratio ζ (D = n c R_p² = 2ζ√(K_s J)).
fn rim_sim(extra: &str, set: &[(&str, f64)], zeta: f64) -> RimSim {
    let (m, v) = machine(extra, set);
    let build = |v: &ParamValues| sim::rim::build_rim(&m, v, SolverSettings::from_values(v).unwrap()).unwrap();
    let s = build(&v);
    let (law, j, p) = (
        s.speed_model().machine_law(),
        s.speed_model().polar_inertia(),
        &s.model.p,
    );
    let c = 2.0 * zeta * (law.k_s * j).sqrt() / (p.pole_count as f64 * p.pole_face_radius.powi(2));
    let mut v = v;
    v.set(spec::MAG_C_TANGENTIAL.name, c);
    build(&v)
}

const T0: f64 = 2.0e6;

#[test]
fn energy_balance_of_the_speed_model_closes_on_tilting_pads() {
    // +10 % T_hyd step from the operating point with a 100 kg unbalance at 4 m on cross-coupled,
    // stiffening pads: E(t) − E(0) = ∫(P_hyd − P_el + P_def − P_diss) dt with P_diss counting the
    // film (−ΣF·ė less the rate of the centre-spring energy held in V). Second case: the Maxwell
    // law on a stator ovality and a static eccentricity as well, so that its remainder's torque
    // −Σ r_j ∂δ_j/∂Θ and potential are exercised.
    let pads = format!(
        "{}{}",
        coefficients("upper", &synthetic_fits(3e7)),
        coefficients("lower", &synthetic_fits(3e7))
    );
    let ovality =
        "[shapes.stator.upper]\nharmonics = [[2, 1e-4, 3e-5]]\n[shapes.stator.lower]\nharmonics = [[2, 1e-4, 3e-5]]\n";
    let base = [
        (spec::BEARING_MODEL.name, 1.0),
        (spec::UNBALANCE_MASS.name, 100.0),
        (spec::UNBALANCE_RADIUS.name, 4.0),
    ];
    for (label, maxwell) in [
        ("tilting pads", false),
        ("tilting pads + Maxwell, ovality, eccentricity", true),
    ] {
        let extra = if maxwell {
            format!("{pads}{ovality}")
        } else {
            pads.clone()
        };
        let mut worst = Vec::new();
        for h in [1e-3, 5e-4] {
            let mut set = base.to_vec();
            // ρ∞ = 1: no numerical dissipation, the balance closes to the integration accuracy
            set.push(("solver.max_step", h));
            set.push(("solver.rho_inf", 1.0));
            if maxwell {
                set.push((spec::MAG_MODEL.name, 1.0));
                set.push((spec::STATOR_ECC_X.name, 2e-5));
            }
            let mut s = rim_sim(&extra, &set, 0.05);
            let start = Inputs { t_hyd: T0, ..ON };
            assert!(s.initialize(0.0, &start).unwrap().is_empty());
            let inputs = Inputs { t_hyd: 1.1 * T0, ..ON };
            let (k0, v0) = s.energy();
            let nl = s.active_nonlinear().unwrap().clone();
            let film = |s: &RimSim| nl.film_power(&s.model.p, &s.state().q, &s.state().v, s.angle(), s.omega());
            let (mut res, mut exchanged, mut w_film, mut p_prev) = (0.0f64, 0.0f64, 0.0, film(&s));
            for _ in 0..100 {
                s.step(0.01, &inputs).unwrap();
                let (k, v) = s.energy();
                let l = s.ledger();
                res = res.max((k + v - k0 - v0 - l.net()).abs());
                exchanged = exchanged.max((l.hydraulic - l.electrical).abs());
                let p = film(&s);
                w_film += 0.005 * (p + p_prev);
                p_prev = p;
            }
            let l = s.ledger();
            let o = s.outputs();
            println!(
                "VALIDATION|rim speed energy|{label}, h {h:e} s, 1 s after +10 % T_hyd|max |dE - net work| {res:.3e} J|/ max |int (T_hyd - T_el) Omega| {:.3e}|dissipated {:.4e} J, of which the film's remainder -int R_B.w dt {:.4e} J|eps {:.3}",
                res / exchanged,
                l.dissipated,
                -w_film,
                o.bearing_upper_eccentricity
            );
            // the film's share is counted: without it the balance would miss by far more than its accuracy
            assert!(w_film.abs() > 30.0 * res, "{w_film} vs {res}");
            assert!(o.bearing_upper_eccentricity > 0.2);
            worst.push(res / exchanged);
        }
        // second order in the step, as on the linear bearing
        assert!(worst[0] < 1e-6 && worst[1] < 0.35 * worst[0], "{label}: {worst:?}");
    }
}

#[test]
fn maxwell_law_at_the_synchronous_start_gives_t_el_equal_to_t_hyd() {
    // Rotor shape of order 1 (the hub sits off centre on the hub axes: a synchronous whirl in
    // the stator), stator ovality and static eccentricity (Θ-dependent gaps, so the Maxwell
    // remainder's torque −Σ r_j ∂δ_j/∂Θ is not zero at any instant). At the synchronous state
    // the rotor row balances T_el = T_hyd + τ_b with the bearing moment τ_b = −c_B Ω |h|² of
    // the whirling hub; the Maxwell torque's mean over the revolution vanishes exactly (it is
    // −∂V_r/∂Θ of a periodic potential), so the linear and the Maxwell law give the same balance.
    let rotor: Vec<String> = (0..52)
        .map(|j| format!("{:e}", 3e-4 * (2.0 * PI * j as f64 / 52.0).cos()))
        .collect();
    let extra = format!(
        "[shapes.rotor.upper]\nvalues = [{0}]\n[shapes.rotor.lower]\nvalues = [{0}]\n[shapes.stator.upper]\nharmonics = [[2, 1e-4, 3e-5]]\n[shapes.stator.lower]\nharmonics = [[2, 1e-4, 3e-5]]\n",
        rotor.join(", ")
    );
    let inputs = Inputs { t_hyd: T0, ..ON };
    let mut hubs = Vec::new();
    for model in [0.0, 1.0] {
        let mut s = rim_sim(
            &extra,
            &[
                (spec::MAG_MODEL.name, model),
                (spec::STATOR_ECC_X.name, 2e-4),
                ("solver.max_step", 5e-4),
            ],
            0.05,
        );
        assert!(s.initialize(0.0, &inputs).unwrap().is_empty());
        let sm = s.speed_model().clone();
        let d = hydrogenerator::mechanics::rim::speed::Drive::law(s.model.p.speed(50.0), T0, true);
        // the static synchronous state: the mean of the periodic start over a revolution
        let m = 64;
        let (mut q0, mut v0) = (DVector::zeros(sm.ndof()), DVector::zeros(sm.ndof()));
        for i in 0..m {
            let (q, v) = s.periodic_state(2.0 * PI * i as f64 / m as f64).unwrap();
            q0 += q / m as f64;
            v0 += v / m as f64;
        }
        let om = d.omega_s;
        let (hx, hy) = (q0[dof::XI], q0[dof::ETA]);
        let tau_b = -s.model.p.bearing_c * om * (hx * hx + hy * hy);
        let t_el = sm.electrical_torque(&q0, &v0, &d);
        let law = sm.machine_law();
        let load_angle = sm.load_angle(&q0);
        println!(
            "VALIDATION|rim Maxwell start|magnetic.model {model}|T_el {t_el:.12e} N m = T_hyd + tau_b ({:.12e}), tau_b/T_hyd {:.2e}|load angle {load_angle:.9e} rad (p T_el/K_s {:.9e})|hub offset {:.4e} m",
            T0 + tau_b,
            tau_b / T0,
            law.pole_pairs * t_el / law.k_s,
            hx.hypot(hy)
        );
        assert!(((t_el - (T0 + tau_b)) / T0).abs() < 1e-10, "{t_el} vs {}", T0 + tau_b);
        assert!(tau_b < 0.0 && tau_b.abs() < 1e-3 * T0);
        assert!(((load_angle - law.pole_pairs * t_el / law.k_s) / load_angle).abs() < 1e-9);
        if model == 1.0 {
            let nl = s.active_nonlinear().unwrap();
            let p = &s.model.p;
            let mean = nl.speed_force_mean(p, &q0, &v0, om, 1.0, None).unwrap()[SLOT_];
            let peak = (0..m)
                .map(|i| {
                    nl.speed_force(p, &q0, &v0, 2.0 * PI * i as f64 / m as f64, om, 1.0, None)
                        .unwrap()[SLOT_]
                        .abs()
                })
                .fold(0.0, f64::max);
            println!("VALIDATION|rim Maxwell start|Maxwell remainder torque over the revolution|peak {peak:.4e} N m|mean {mean:.2e} N m");
            assert!(peak > 1.0 && mean.abs() < 1e-9 * peak, "{mean} vs {peak}");
        }
        // and the time domain keeps the synchronous speed and the balance on average
        let (mut t_mean, mut w_dev) = (0.0, 0.0f64);
        let steps = 200;
        for _ in 0..steps {
            s.step(0.0025, &inputs).unwrap();
            let o = s.outputs();
            t_mean += o.t_el / steps as f64;
            w_dev = w_dev.max((o.speed - om).abs() / om);
        }
        println!("VALIDATION|rim Maxwell start|magnetic.model {model}: 0.5 s from the start|mean T_el {:.6e} N m (rel. to T_hyd + tau_b {:+.2e})|max |Omega - omega_s|/omega_s {w_dev:.2e}", t_mean, t_mean / (T0 + tau_b) - 1.0);
        hubs.push(hx.hypot(hy));
    }
    // the Maxwell law stiffens the pull of the offset rotor: a larger offset than the linear law's
    assert!(hubs[1] > hubs[0], "{hubs:?}");
}

const SLOT_: usize = hydrogenerator::mechanics::rim::speed::SLOT;
