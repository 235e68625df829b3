//! The Paper A rig in the time domain: structural properties of the steady orbit and of the
//! bearing force, independence of the numerical housing mass, work balance, and the
//! load-angle-independent simplification (Paper A §3.2).

use hydrogenerator::bearing::force::JournalForce;
use hydrogenerator::bearing::spec::{BearingParams, Position};
use hydrogenerator::bearing::{LoadAngle, TiltingPadForce, Variant};
use hydrogenerator::machine::Machine;
use hydrogenerator::mechanics::tilting_pad_rig::RigParams;
use hydrogenerator::params::ParamValues;
use hydrogenerator::sim::rig::RigSim;
use hydrogenerator::sim::{Inputs, MachineSim, SolverSettings};
use std::f64::consts::PI;
use std::sync::{Arc, OnceLock};

fn values() -> ParamValues {
    let mut v = Machine::load("paper_a_rig", None).unwrap().effective_values();
    for s in hydrogenerator::sim::common_specs() {
        v.0.entry(s.name.to_string()).or_insert(s.default);
    }
    v
}

/// The upper bearing's force law (both bearings are identical), map computed once.
fn law() -> &'static TiltingPadForce {
    static L: OnceLock<TiltingPadForce> = OnceLock::new();
    L.get_or_init(|| {
        let v = values();
        let b = BearingParams::from_values(Position::Upper, &v).unwrap();
        b.build_force(RigParams::from_values(&v).unwrap().speed).unwrap().0
    })
}

fn rig(speed: f64, variant: Variant, housing_mass: f64) -> RigSim {
    let v = values();
    let mut p = RigParams::from_values(&v).unwrap();
    p.speed = speed;
    p.housing_mass = housing_mass;
    let mut f = law().clone();
    f.variant = variant;
    let f: Arc<dyn JournalForce> = Arc::new(f);
    let mut s = RigSim::new(p, SolverSettings::from_values(&v).unwrap(), f.clone(), f);
    s.initialize(0.0, &Inputs::default()).unwrap();
    s
}

/// One revolution sampled `n` times: (eccentricity, direction of the bearing force, |F|)
/// of the upper bearing.
fn revolution(s: &mut RigSim, n: usize) -> Vec<(f64, f64, f64)> {
    let period = 2.0 * PI / s.p.speed;
    (0..n)
        .map(|_| {
            s.step(period / n as f64, &Inputs::default()).unwrap();
            let o = s.outputs();
            (
                o.bearing_upper_eccentricity,
                o.bearing_upper_fy.atan2(o.bearing_upper_fx),
                o.bearing_upper_fx.hypot(o.bearing_upper_fy),
            )
        })
        .collect()
}

/// Paper A Fig. 9: circular orbit, octagon-shaped force with its corners at the pegs. The
/// force on the shaft peaks when it points within 10° of a peg direction (of the 22.5° half
/// pitch); the journal itself is then ≈ 27° behind (the damping force leads the
/// displacement), see docs/validation/paper-a.md.
#[test]
fn near_circular_orbit_and_octagon_force_peaking_at_the_pegs() {
    let mut s = rig(1500.0 * PI / 30.0, Variant::default(), 0.5);
    let rev = revolution(&mut s, 480);
    let e: Vec<f64> = rev.iter().map(|r| r.0).collect();
    let f: Vec<f64> = rev.iter().map(|r| r.2).collect();
    let (emin, emax) = (
        e.iter().cloned().fold(f64::MAX, f64::min),
        e.iter().cloned().fold(0.0, f64::max),
    );
    let (fmin, fmax) = (
        f.iter().cloned().fold(f64::MAX, f64::min),
        f.iter().cloned().fold(0.0, f64::max),
    );
    let emean = e.iter().sum::<f64>() / e.len() as f64;
    eprintln!("1500 rpm: eps {emin:.4}..{emax:.4} (mean {emean:.4}), |F| {fmin:.2}..{fmax:.2} N");
    // near-circular orbit: the eccentricity varies little around the revolution
    assert!((emax - emin) / emean < 0.03, "orbit not near-circular: {emin}..{emax}");
    // the force varies much more: eight maxima per revolution (octagon)
    assert!((fmax - fmin) / fmax > 0.05);
    let n = f.len();
    let peaks: Vec<usize> = (0..n)
        .filter(|&i| f[i] > f[(i + n - 1) % n] && f[i] >= f[(i + 1) % n])
        .collect();
    assert_eq!(peaks.len(), 8, "force maxima per revolution");
    for &i in &peaks {
        let pitch = 2.0 * PI / 8.0;
        let d = (rev[i].1 + pitch / 2.0).rem_euclid(pitch) - pitch / 2.0;
        eprintln!(
            "force peak pointing at {:.2} deg ({:+.2} deg from a peg)",
            rev[i].1.to_degrees(),
            d.to_degrees()
        );
        assert!(
            d.abs() < 10f64.to_radians(),
            "force peak pointing at {} deg, {} deg from a peg",
            rev[i].1.to_degrees(),
            d.to_degrees()
        );
    }
}

#[test]
fn housing_mass_does_not_change_the_orbit() {
    let a = revolution(&mut rig(2000.0 * PI / 30.0, Variant::default(), 0.5), 240);
    let b = revolution(&mut rig(2000.0 * PI / 30.0, Variant::default(), 0.05), 240);
    let m = |r: &[(f64, f64, f64)], k: usize| {
        r.iter().map(|x| if k == 0 { x.0 } else { x.2 }).sum::<f64>() / r.len() as f64
    };
    let de = (m(&a, 0) - m(&b, 0)).abs() / m(&a, 0);
    let df = (m(&a, 2) - m(&b, 2)).abs() / m(&a, 2);
    eprintln!(
        "housing 0.5 kg vs 0.05 kg: mean eps {:.3e} rel, mean |F| {:.3e} rel",
        de, df
    );
    assert!(de < 1e-3 && df < 1e-3);
}

/// Over one period of the steady orbit, the work of the unbalance force equals the work
/// the films absorb (the bracket springs and the gyroscopic terms do none, the kinetic
/// energy is periodic).
#[test]
fn unbalance_work_equals_film_work_per_revolution() {
    let mut s = rig(1750.0 * PI / 30.0, Variant::default(), 0.5);
    let n = 2000;
    let h = 2.0 * PI / s.p.speed / n as f64;
    let (mut w_unb, mut w_film) = (0.0, 0.0);
    let sample = |s: &RigSim| {
        let st = s.state();
        let fu = s.p.unbalance(s.angle());
        let pu = fu[0] * st.v[0] + fu[1] * st.v[1];
        let mut pf = 0.0;
        for i in 0..2 {
            let bs = s.forces.state(i, &st.q, &st.v);
            let ed = &s.forces.bearings[i].b * &st.v;
            pf += bs.force[0] * ed[0] + bs.force[1] * ed[1];
        }
        (pu, pf)
    };
    let mut prev = sample(&s);
    for _ in 0..n {
        s.step(h, &Inputs::default()).unwrap();
        let cur = sample(&s);
        w_unb += 0.5 * h * (prev.0 + cur.0);
        w_film += 0.5 * h * (prev.1 + cur.1);
        prev = cur;
    }
    eprintln!("work per revolution: unbalance {w_unb:.6e} J, films {w_film:.6e} J");
    assert!(w_unb > 0.0);
    assert!((w_unb + w_film).abs() < 2e-3 * w_unb, "{w_unb} vs {w_film}");
}

/// Paper A §3.2: coefficients at their max or min regardless of the load angle bracket the
/// mean orbit of the load-angle-dependent model (max: stiffer, smaller orbit; min: larger)
/// and stay close to it (paper: within 3.5 %; measured here −2.5 % and +5.0 % at 2000 rpm,
/// reported in docs/validation/paper-a.md; the bound below is 2 × the paper's figure).
#[test]
fn load_angle_independent_models_bracket_the_mean_orbit() {
    let speed = 2000.0 * PI / 30.0;
    let mean = |v: Variant| {
        let r = revolution(&mut rig(speed, v, 0.5), 240);
        r.iter().map(|x| x.0).sum::<f64>() / r.len() as f64
    };
    let full = mean(Variant::default());
    for la in [LoadAngle::Max, LoadAngle::Min] {
        let m = mean(Variant {
            load_angle: la,
            ..Variant::default()
        });
        let d = (m - full) / full;
        eprintln!("{la:?}: mean eps {m:.4} vs {full:.4} ({:+.2} %)", 100.0 * d);
        match la {
            LoadAngle::Max => assert!(d < 0.0, "max coefficients must give a smaller orbit"),
            _ => assert!(d > 0.0, "min coefficients must give a larger orbit"),
        }
        assert!(d.abs() < 0.07, "{la:?}: {d}");
    }
}

/// One revolution of the settled orbit sampled at 60 equal times (a sub-grid of every
/// `rig.steps_per_revolution` that is a multiple of 60, so that the quantities are
/// functionals of the solution at the same times on every grid): the forward synchronous
/// radius |⟨z e^{−iΘ}⟩| of the rotor centre, the upper bearing's mean and largest ε, the film
/// margin 1 − ε_max, its mean, largest and smallest |F| and the amplitude of the 8× harmonic
/// of |F| (the octagon of Paper A Fig. 9). The study of `docs/models.md#rig-time-step`
/// (`examples/rig_convergence.rs`).
fn settled_quantities(steps_per_rev: usize) -> [f64; 8] {
    use num_complex::Complex64;
    let v = values();
    let mut p = RigParams::from_values(&v).unwrap();
    p.steps_per_rev = steps_per_rev;
    let f: Arc<dyn JournalForce> = Arc::new(law().clone());
    let mut s = RigSim::new(p, SolverSettings::from_values(&v).unwrap(), f.clone(), f);
    s.initialize(0.0, &Inputs::default()).unwrap();
    const K: usize = 60;
    let h = 2.0 * PI / s.p.speed / K as f64;
    let (mut fw, mut a8) = (Complex64::new(0.0, 0.0), Complex64::new(0.0, 0.0));
    let (mut e_sum, mut e_max, mut f_sum, mut f_max, mut f_min) = (0.0, 0.0f64, 0.0, 0.0f64, f64::MAX);
    for k in 0..K {
        let o = s.outputs();
        fw += Complex64::new(o.shaft_x, o.shaft_y) * Complex64::from_polar(1.0, -o.angle) / K as f64;
        let f = o.bearing_upper_fx.hypot(o.bearing_upper_fy);
        a8 += f * Complex64::from_polar(2.0 / K as f64, -8.0 * 2.0 * PI * k as f64 / K as f64);
        e_sum += o.bearing_upper_eccentricity;
        e_max = e_max.max(o.bearing_upper_eccentricity);
        f_sum += f;
        f_max = f_max.max(f);
        f_min = f_min.min(f);
        s.step(h, &Inputs::default()).unwrap();
    }
    let k = K as f64;
    [
        fw.norm(),
        e_sum / k,
        e_max,
        1.0 - e_max,
        f_sum / k,
        f_max,
        f_min,
        a8.norm(),
    ]
}

/// The rig's time discretisation (generalized-α, sub-steps of 1/N of a revolution) converges
/// at second order, and at the preset's N every reported quantity is within 0.1 % of its
/// limit (Richardson's extrapolation of the grids 2N and 4N): the criterion of
/// `docs/models.md#rig-time-step`. Measured at N = 480: errors 2e-5 (orbit radius, ε), 5e-5
/// (film margin), 0.9e-4 … 1.3e-4 (|F|), 9.8e-4 (octagon amplitude); N = 240 gives 3.9e-3 on
/// the octagon amplitude and would fail.
#[test]
fn time_step_converges_at_second_order_and_the_preset_is_within_its_bound() {
    const NAMES: [&str; 8] = [
        "r1",
        "eps_mean",
        "eps_max",
        "1-eps_max",
        "F_mean",
        "F_max",
        "F_min",
        "A8",
    ];
    let n = RigParams::from_values(&values()).unwrap().steps_per_rev;
    let (a, b, c) = (
        settled_quantities(n),
        settled_quantities(2 * n),
        settled_quantities(4 * n),
    );
    for i in 0..8 {
        let order = ((a[i] - b[i]) / (b[i] - c[i])).abs().log2();
        let limit = c[i] + (c[i] - b[i]) / 3.0;
        let err = (a[i] - limit) / limit;
        eprintln!(
            "{:10} N = {n}: {:.8e}, observed order {order:.3}, error {err:+.3e} of the limit {limit:.8e}",
            NAMES[i], a[i]
        );
        assert!((order - 2.0).abs() < 0.1, "{}: order {order}", NAMES[i]);
        assert!(err.abs() < 1e-3, "{}: error {err:e} at N = {n}", NAMES[i]);
    }
}

/// The steady start stops as soon as a revolution leaves the state unchanged (to 1e-7 of the
/// clearance, `limits::PREROLL_PERIODIC_TOLERANCE`), long before its bound of 40 revolutions,
/// and the state it stops at is on the orbit: ten more revolutions change it by no more.
#[test]
fn steady_start_stops_on_the_periodic_orbit() {
    use hydrogenerator::sim::rig::periodic_distance;
    let v = values();
    let p = RigParams::from_values(&v).unwrap();
    let f: Arc<dyn JournalForce> = Arc::new(law().clone());
    let mut s = RigSim::new(p.clone(), SolverSettings::from_values(&v).unwrap(), f.clone(), f);
    let notices = s.initialize(0.0, &Inputs::default()).unwrap();
    assert!(
        notices.iter().all(|n| !n.warning),
        "{:?}",
        notices.iter().map(|n| &n.text).collect::<Vec<_>>()
    );
    let substeps = s.stepper_stats().unwrap().substeps;
    let revolutions = substeps as f64 / p.steps_per_rev as f64;
    eprintln!("steady start: {revolutions} revolutions ({substeps} sub-steps)");
    assert!(revolutions <= 5.0, "{revolutions} revolutions");
    let clearance = v.0["bearing.upper.clearance"];
    let scales = [
        clearance,
        clearance,
        clearance / (0.5 * p.span),
        clearance / (0.5 * p.span),
        clearance,
        clearance,
        clearance,
        clearance,
    ];
    let start = s.state().clone();
    let period = 2.0 * PI / p.speed;
    s.step(period, &Inputs::default()).unwrap();
    let one = periodic_distance(&start, s.state(), p.speed, &scales);
    for _ in 0..10 {
        s.step(period, &Inputs::default()).unwrap();
    }
    let eleven = periodic_distance(&start, s.state(), p.speed, &scales);
    eprintln!("one revolution after the start: {one:.2e}, eleven: {eleven:.2e}");
    assert!(one < 1e-7 && eleven < 1e-7, "{one:e} {eleven:e}");
}
