//! The reduced rim (`rim.reduction = modal`, `docs/models.md#rim-reduction`) against the full
//! model on the validation cases: expansion under speed, hub translation under an eccentric
//! stator's pull, unbalance orbit, Maxwell pull with shape deviations, torque step, tilting-pad
//! orbit; the error falls as rim.modes grows. Lines starting with `REDUCED|` are the error
//! table of the documentation.
//!
//! Errors, each the largest over the run of the difference divided by the largest of the full
//! model's quantity (its deviation from the start for the air gap and the speed):
//! orbit |Δ(x, y)| / max |(x, y)|, bearing force |ΔF| / max |F|, minimum air gap
//! |Δg_min| / max |g_min − δ₀| (δ₀ = R_s − R_p the gap of the centred undeformed rotor: the
//! error against the gap's change by deformation, orbit and eccentricity, not against the
//! 25 mm gap itself, against which every error here is far smaller), speed
//! |ΔΩ| / max |Ω − Ω(0)|.

use hydrogenerator::machine::{Machine, PRESETS};
use hydrogenerator::mechanics::rim::spec::DEFAULT_MODES;
use hydrogenerator::sim::{Inputs, Outputs};

fn machine(preset: &str, extra: &str) -> Machine {
    let base = PRESETS.iter().find(|(n, _)| *n == preset).unwrap().1;
    Machine::parse(&format!("{base}\n{extra}\n"), "test.toml").unwrap()
}

/// A run of `n` steps of `h` from a start at `start`, the inputs `after` from the first step.
struct Case {
    name: &'static str,
    preset: &'static str,
    extra: &'static str,
    set: &'static [(&'static str, f64)],
    start: Inputs,
    after: Inputs,
    n: usize,
}

const H: f64 = 1e-3;

/// The outputs of every step and the nominal gap δ₀ = R_s − R_p.
fn run(c: &Case, modes: Option<usize>) -> (Vec<Outputs>, f64) {
    let m = machine(c.preset, c.extra);
    let mut v = m.resolved_values();
    for (k, x) in c.set {
        v.set(k, *x);
    }
    if let Some(r) = modes {
        v.set("rim.reduction", 1.0);
        v.set("rim.modes", r as f64);
    }
    let gap = v.0["stator.radius"] - v.0["pole.face_radius"];
    let mut s = hydrogenerator::sim::build(&m, &v).unwrap();
    s.initialize(0.0, &c.start).unwrap();
    let mut out = vec![s.outputs()];
    for _ in 0..c.n {
        s.step(H, &c.after).unwrap();
        out.push(s.outputs());
    }
    (out, gap)
}

/// (orbit, bearing force, minimum air gap, speed) errors of `red` against `full`.
fn errors((full, gap): &(Vec<Outputs>, f64), (red, _): &(Vec<Outputs>, f64)) -> [f64; 4] {
    let pair = |f: fn(&Outputs) -> (f64, f64)| {
        let (mut d, mut s) = (0.0f64, 0.0f64);
        for (a, b) in full.iter().zip(red) {
            let (xa, ya) = f(a);
            let (xb, yb) = f(b);
            d = d.max((xa - xb).hypot(ya - yb));
            s = s.max(xa.hypot(ya));
        }
        d / s
    };
    let change = |f: fn(&Outputs) -> f64, g0: f64| {
        let (mut d, mut s) = (0.0f64, 0.0f64);
        for (a, b) in full.iter().zip(red) {
            d = d.max((f(a) - f(b)).abs());
            s = s.max((f(a) - g0).abs());
        }
        d / s
    };
    [
        pair(|o| (o.shaft_x, o.shaft_y)),
        pair(|o| (o.bearing_fx, o.bearing_fy)),
        change(|o| o.airgap_min, *gap),
        change(|o| o.speed, full[0].speed),
    ]
}

const T0: f64 = 5.0e6;

fn at(t_hyd: f64) -> Inputs {
    Inputs {
        t_hyd,
        ..Inputs::DEFAULT
    }
}

fn cases() -> Vec<Case> {
    vec![
        Case {
            // the unstressed ring released at synchronous speed: it expands under the
            // centrifugal load and the pull and rings about the stretched state
            name: "expansion under speed",
            preset: "prototype",
            extra: "",
            set: &[("init.steady_state", 0.0), ("unbalance.mass", 200.0), ("unbalance.radius", 4.0)],
            start: at(0.0),
            after: at(0.0),
            n: 400,
        },
        Case {
            name: "hub translation (eccentric stator)",
            preset: "prototype",
            extra: "",
            set: &[("init.steady_state", 0.0), ("stator.eccentricity_x", 2.0e-3)],
            start: at(0.0),
            after: at(0.0),
            n: 400,
        },
        Case {
            name: "unbalance orbit",
            preset: "prototype",
            extra: "",
            set: &[("unbalance.mass", 500.0), ("unbalance.radius", 4.0)],
            start: at(T0),
            after: at(T0),
            n: 600,
        },
        Case {
            name: "Maxwell pull with shapes",
            preset: "prototype",
            extra: "[shapes.stator.upper]\nharmonics = [[2, 1e-4, 3e-5], [3, -2e-5, 4e-5]]\n[shapes.stator.lower]\nharmonics = [[2, 1e-4, 3e-5]]\n",
            set: &[("magnetic.model", 1.0), ("stator.eccentricity_y", 1.5e-3), ("unbalance.mass", 200.0), ("unbalance.radius", 4.0)],
            start: at(T0),
            after: at(T0),
            n: 600,
        },
        Case {
            name: "torque step",
            preset: "prototype",
            extra: "",
            set: &[("unbalance.mass", 300.0), ("unbalance.radius", 4.0)],
            start: at(T0),
            after: at(2.0 * T0),
            n: 800,
        },
        Case {
            name: "tilting-pad orbit",
            preset: "prototype_tilting_pad",
            extra: "",
            set: &[("unbalance.mass", 500.0), ("unbalance.radius", 4.0)],
            start: at(T0),
            after: at(T0),
            n: 400,
        },
    ]
}

#[test]
fn the_reduced_rim_follows_the_full_model_on_every_validation_case() {
    let mut worst = [0.0f64; 4];
    for c in cases() {
        let full = run(&c, None);
        let red = run(&c, Some(DEFAULT_MODES));
        let e = errors(&full, &red);
        println!(
            "REDUCED| {} | r = {DEFAULT_MODES} | orbit {:.3e} | bearing force {:.3e} | min air gap {:.3e} | speed {:.3e} |",
            c.name, e[0], e[1], e[2], e[3]
        );
        for k in 0..4 {
            worst[k] = worst[k].max(e[k]);
        }
    }
    for (k, name) in ["orbit", "bearing force", "minimum air gap"].iter().enumerate() {
        assert!(worst[k] <= 5e-3, "{name} error {:.3e} above 0.5 %", worst[k]);
    }
}

#[test]
fn the_error_falls_as_modes_are_added() {
    let c = &cases()[4];
    let full = run(c, None);
    let mut last = f64::INFINITY;
    let mut first = 0.0;
    for r in [1usize, 4, 8, 16, 32, 64, 150] {
        let e = errors(&full, &run(c, Some(r)));
        let worst = e[0].max(e[1]).max(e[2]);
        println!(
            "REDUCED| convergence, {} | r = {r} | orbit {:.3e} | bearing force {:.3e} | min air gap {:.3e} | speed {:.3e} |",
            c.name, e[0], e[1], e[2], e[3]
        );
        if r == 1 {
            first = worst;
        }
        assert!(worst <= 1.05 * last, "r = {r}: error {worst:.3e} grew from {last:.3e}");
        last = worst;
    }
    // 150 of the 156 ring modes with the static corrections span nearly the whole ring
    assert!(
        last < 1e-3 * first,
        "150 modes: {last:.3e} against {first:.3e} with one"
    );
}

/// The default basis keeps what [`DEFAULT_MODES`] promises: on the prototype, both n = 0 modes
/// and the bending pairs n = 1…6.
#[test]
fn the_default_basis_keeps_wave_numbers_up_to_six_and_the_extensional_mode() {
    use hydrogenerator::mechanics::rim::reduction::Column;
    let m = machine("prototype", "");
    let v = m.resolved_values();
    let p = hydrogenerator::mechanics::rim::RimParams::from_values(&v).unwrap();
    let s = hydrogenerator::sim::rim::RimSim::new(p, hydrogenerator::sim::SolverSettings::from_values(&v).unwrap())
        .unwrap()
        .with_reduction(Some(DEFAULT_MODES))
        .unwrap();
    let b = s.reduction_basis().unwrap();
    println!("REDUCED| basis: {}", b.describe());
    let mut count = [0usize; 7];
    for c in &b.columns {
        if let Column::Mode {
            wave_number,
            frequency_hz,
        } = c
        {
            assert!(*frequency_hz > 0.0);
            count[*wave_number.min(&6)] += 1;
        }
    }
    assert_eq!(count, [2, 2, 2, 2, 2, 2, 2], "modes per wave number 0..=6");
    // M-orthonormal: VᵀM_rrV = I, so that z = (M_rr V)ᵀu is the coordinate of u on V
    let g = b.v.transpose() * &b.mv;
    let err = (g - nalgebra::DMatrix::identity(b.v.ncols(), b.v.ncols())).amax();
    assert!(err < 1e-9, "VᵀMV − I = {err:e}");
}

/// A saved reduced-rim state restores bit for bit: the step after a restore is the straight
/// run's (the reduced coordinates are a function of the saved physical state).
#[test]
fn a_restored_reduced_state_continues_bit_for_bit() {
    let m = machine("prototype", "");
    let mut v = m.resolved_values();
    v.set("rim.reduction", 1.0);
    v.set("unbalance.mass", 300.0);
    v.set("unbalance.radius", 4.0);
    let mut s = hydrogenerator::sim::build(&m, &v).unwrap();
    s.initialize(0.0, &at(T0)).unwrap();
    for _ in 0..30 {
        s.step(H, &at(T0)).unwrap();
    }
    let mut w = hydrogenerator::bytes::Writer::default();
    s.save(&mut w);
    let bytes = w.0;
    let straight: Vec<Outputs> = (0..40)
        .map(|_| {
            s.step(H, &at(2.0 * T0)).unwrap();
            s.outputs()
        })
        .collect();
    let mut r = hydrogenerator::sim::build(&m, &v).unwrap();
    r.initialize(0.0, &at(0.0)).unwrap();
    r.load(&mut hydrogenerator::bytes::Reader::new(&bytes)).unwrap();
    for o in &straight {
        r.step(H, &at(2.0 * T0)).unwrap();
        let p = r.outputs();
        for (a, b) in [
            (o.shaft_x, p.shaft_x),
            (o.bearing_fx, p.bearing_fx),
            (o.speed, p.speed),
            (o.airgap_min, p.airgap_min),
        ] {
            assert_eq!(a.to_bits(), b.to_bits());
        }
    }
}

/// The projected operators (the reduced residual without reconstructing the ring) are the
/// Galerkin projection Tᵀ R(Tz) of the full residual: both runs agree to round-off, with the
/// salient-pole drive (pull factor and shapes), with Paper B's torque law and shapes, and with
/// the Maxwell pole law through the pole rows.
#[test]
fn projected_operators_reproduce_the_galerkin_projection() {
    use hydrogenerator::sim::MachineSim;
    let shapes = "[shapes.stator.upper]\nharmonics = [[2, 1e-4, 3e-5], [3, -2e-5, 4e-5]]\n[shapes.stator.lower]\nharmonics = [[2, 1e-4, 3e-5]]\n[shapes.rotor.upper]\nvalues = [1e-5, -2e-5, 0.5e-5]\n";
    for (preset, magnetic) in [("prototype", 0.0), ("paper_b", 0.0), ("prototype", 1.0)] {
        let m = machine(preset, shapes);
        let mut v = m.resolved_values();
        v.set("rim.reduction", 1.0);
        v.set("magnetic.model", magnetic);
        v.set("unbalance.mass", 300.0);
        v.set("unbalance.radius", 4.0);
        v.set("stator.eccentricity_x", 1e-3);
        let settings = hydrogenerator::sim::SolverSettings::from_values(&v).unwrap();
        let mut fast = hydrogenerator::sim::rim::build_rim(&m, &v, settings).unwrap();
        let mut reference = hydrogenerator::sim::rim::build_rim(&m, &v, settings)
            .unwrap()
            .with_galerkin_residual();
        for s in [&mut fast, &mut reference] {
            s.initialize(0.0, &at(T0)).unwrap();
        }
        let (mut d, mut scale) = ([0.0f64; 4], [0.0f64; 4]);
        for _ in 0..300 {
            for s in [&mut fast, &mut reference] {
                s.step(H, &at(2.0 * T0)).unwrap();
            }
            let (a, b) = (fast.outputs(), reference.outputs());
            for (k, (x, y)) in [
                (a.shaft_x, b.shaft_x),
                (a.bearing_fx, b.bearing_fx),
                (a.pole_dalpha, b.pole_dalpha),
                (a.t_el, b.t_el),
            ]
            .into_iter()
            .enumerate()
            {
                d[k] = d[k].max((x - y).abs());
                scale[k] = scale[k].max(y.abs());
            }
        }
        println!(
            "REDUCED| operators against Galerkin, {preset}, magnetic.model = {magnetic}: relative {:?}",
            [0, 1, 2, 3].map(|k| d[k] / scale[k])
        );
        for k in 0..4 {
            assert!(
                d[k] <= 1e-9 * scale[k],
                "{preset}: output {k} differs by {:e} of {:e}",
                d[k],
                scale[k]
            );
        }
    }
}

/// The n = 3 content a₃ = (2/n_r) Σ_i u_i e^{−3iθ_i} of the physical ring's radial
/// displacements.
fn ring_wave3(s: &hydrogenerator::sim::rim::RimSim) -> num_complex::Complex64 {
    let st = s.physical_state();
    let nr = s.model.nr;
    (0..nr)
        .map(|i| {
            let th = 2.0 * std::f64::consts::PI * i as f64 / nr as f64;
            num_complex::Complex64::from_polar(st.x.q[hydrogenerator::mechanics::rim::dof::u(i)], -3.0 * th)
        })
        .sum::<num_complex::Complex64>()
        * (2.0 / nr as f64)
}

/// The ring's own modes rung: the unstressed prototype released at synchronous speed under a
/// three-lobe stator shape takes the n = 3 part of the pull at once, so that the ring rings
/// at its lowest (n = 3, 77 Hz) modes about the quasi-static response — a dynamic response the
/// static corrections cannot carry (the validation cases above load the ring far below it).
/// Checked: the full model's a₃(t) has its spectral peak above 20 Hz at the n = 3 mode; the
/// reduced model follows it, and its error falls as modes are added.
#[test]
fn the_reduced_rim_follows_the_ring_modes_when_they_are_rung() {
    use hydrogenerator::sim::MachineSim;
    let shapes =
        "[shapes.stator.upper]\nharmonics = [[3, 5e-4, 0.0]]\n[shapes.stator.lower]\nharmonics = [[3, 5e-4, 0.0]]\n";
    let m = machine("prototype", shapes);
    let n = 400;
    let run = |modes: Option<usize>| {
        let mut v = m.resolved_values();
        v.set("init.steady_state", 0.0);
        if let Some(r) = modes {
            v.set("rim.reduction", 1.0);
            v.set("rim.modes", r as f64);
        }
        let settings = hydrogenerator::sim::SolverSettings::from_values(&v).unwrap();
        let mut s = hydrogenerator::sim::rim::build_rim(&m, &v, settings).unwrap();
        s.initialize(0.0, &at(0.0)).unwrap();
        let mut a3 = vec![ring_wave3(&s)];
        let mut gap = vec![s.outputs().airgap_min];
        for _ in 0..n {
            s.step(H, &at(0.0)).unwrap();
            a3.push(ring_wave3(&s));
            gap.push(s.outputs().airgap_min);
        }
        (a3, gap)
    };
    let (a3, gap) = run(None);
    // the spectrum of the n = 3 content over the run: its peak above 20 Hz is the ring mode
    let mean = a3.iter().sum::<num_complex::Complex64>() / a3.len() as f64;
    let amplitude = |f: f64| {
        a3.iter()
            .enumerate()
            .map(|(k, z)| {
                (z - mean) * num_complex::Complex64::from_polar(1.0, -2.0 * std::f64::consts::PI * f * k as f64 * H)
            })
            .sum::<num_complex::Complex64>()
            .norm()
            * (2.0 / a3.len() as f64)
    };
    let (f_peak, a_peak) = (20..=300)
        .map(|f| (f as f64, amplitude(f as f64)))
        .fold((0.0, 0.0), |b, x| if x.1 > b.1 { x } else { b });
    let scale = a3.iter().map(|z| z.norm()).fold(0.0, f64::max);
    println!(
        "REDUCED| ring modes rung: spectral peak of a₃ above 20 Hz at {f_peak} Hz, amplitude {a_peak:.3e} m of max |a₃| {scale:.3e} m"
    );
    assert!(
        (60.0..=95.0).contains(&f_peak),
        "the n = 3 content peaks at {f_peak} Hz, not at the n = 3 ring mode (77 Hz)"
    );
    assert!(
        a_peak > 0.05 * scale,
        "the ring mode is hardly rung: {a_peak:.3e} m of {scale:.3e} m"
    );
    let gap0 = m.resolved_values().0["stator.radius"] - m.resolved_values().0["pole.face_radius"];
    let gap_scale = gap.iter().map(|g| (g - gap0).abs()).fold(0.0, f64::max);
    let mut errors = Vec::new();
    for r in [1usize, 2, 4, 14, 24, 48] {
        let (b3, bgap) = run(Some(r));
        let e3 = a3.iter().zip(&b3).map(|(x, y)| (x - y).norm()).fold(0.0, f64::max) / scale;
        let eg = gap.iter().zip(&bgap).map(|(x, y)| (x - y).abs()).fold(0.0, f64::max) / gap_scale;
        println!("REDUCED| ring modes rung | r = {r} | n = 3 content {e3:.3e} | min air gap {eg:.3e} |");
        errors.push((r, e3.max(eg)));
    }
    let at_r = |r: usize| errors.iter().find(|e| e.0 == r).unwrap().1;
    assert!(at_r(14) <= 5e-3, "r = 14: error {:.3e} above 0.5 %", at_r(14));
    // one mode of the n = 3 pair is not enough; the error does not grow beyond the default
    assert!(
        at_r(1) > 10.0 * at_r(14),
        "r = 1: {:.3e}, r = 14: {:.3e}",
        at_r(1),
        at_r(14)
    );
    assert!(
        at_r(48) <= 1.05 * at_r(14),
        "r = 48: {:.3e}, r = 14: {:.3e}",
        at_r(48),
        at_r(14)
    );
}
