//! Convergence of the Paper A rig's time discretisation in `rig.steps_per_revolution` (a
//! study, not a test; `docs/models.md#rig-time-step` holds its table, and
//! `tests/bearing_rig.rs::time_step_converges_at_second_order` its check):
//!
//! `target/release/examples/rig_convergence [rpm] [N ...]`
//!
//! For each N the preset `paper_a_rig` (at `rpm`, default its own speed) is built with
//! `rig.steps_per_revolution = N`, and one revolution
//! after 12 revolutions from rest is sampled at 60 equally spaced times (a sub-grid of every N that is a multiple of 60). The
//! quantities are functionals of the solution at those fixed times, so each has a limit as
//! N → ∞: the forward synchronous radius of the rotor centre |⟨z e^{−iΘ}⟩|, the upper
//! bearing's mean and largest ε, the film margin 1 − ε_max, its mean, largest and smallest
//! |F| and the amplitude of the 8× harmonic of |F| (the octagon). The observed order of each
//! from the three finest grids, the Richardson limit from the two finest, the relative error
//! of every grid against it.
//!
//! `rig_convergence decay [rpm] [N]`: from rest, the distance of the state after each
//! revolution from the state one revolution earlier (scaled as the periodicity test of the
//! pre-roll, `sim::rig::periodic_distance`).

use hydrogenerator::machine::Machine;
use hydrogenerator::sim::{self, Inputs, MachineSim};
use num_complex::Complex64;
use std::f64::consts::PI;

const SAMPLES: usize = 60;
/// Revolutions from rest before the sampled one (the start transient decays by ~1e-4 a
/// revolution: `decay`).
const SETTLE: usize = 12;
const NAMES: [&str; 8] = [
    "r1",
    "eps_mean",
    "eps_max",
    "1-eps_max",
    "F_mean",
    "F_max",
    "F_min",
    "A8(|F|)",
];

fn build(rpm: Option<f64>, n: usize, steady: bool) -> Box<dyn MachineSim> {
    let machine = Machine::load("paper_a_rig", None).expect("preset");
    let mut v = machine.resolved_values();
    if let Some(rpm) = rpm {
        v.set("rig.speed", rpm * PI / 30.0);
    }
    v.set("rig.steps_per_revolution", n as f64);
    v.set("init.steady_state", if steady { 1.0 } else { 0.0 });
    sim::build(&machine, &v).expect("build")
}

fn quantities(rpm: Option<f64>, n: usize) -> ([f64; 8], f64) {
    // from rest, SETTLE revolutions one communication step each (independent of the
    // steady start's own stopping rule)
    let mut s = build(rpm, n, false);
    let t = std::time::Instant::now();
    s.initialize(0.0, &Inputs::default()).expect("initialize");
    let omega = s.outputs().speed;
    for _ in 0..SETTLE {
        s.step(2.0 * PI / omega, &Inputs::default()).expect("settle");
    }
    let t_init = t.elapsed().as_secs_f64();
    let h = 2.0 * PI / omega / SAMPLES as f64;
    let (mut fw, mut a8) = (Complex64::new(0.0, 0.0), Complex64::new(0.0, 0.0));
    let (mut e_sum, mut e_max, mut f_sum, mut f_max, mut f_min) = (0.0, 0.0f64, 0.0, 0.0f64, f64::MAX);
    for k in 0..SAMPLES {
        let o = s.outputs();
        let z = Complex64::new(o.shaft_x, o.shaft_y);
        fw += z * Complex64::from_polar(1.0, -o.angle) / SAMPLES as f64;
        let f = o.bearing_upper_fx.hypot(o.bearing_upper_fy);
        a8 += f * Complex64::from_polar(1.0, -8.0 * 2.0 * PI * k as f64 / SAMPLES as f64) * 2.0 / SAMPLES as f64;
        e_sum += o.bearing_upper_eccentricity;
        e_max = e_max.max(o.bearing_upper_eccentricity);
        f_sum += f;
        f_max = f_max.max(f);
        f_min = f_min.min(f);
        s.step(h, &Inputs::default()).expect("step");
    }
    let m = SAMPLES as f64;
    (
        [
            fw.norm(),
            e_sum / m,
            e_max,
            1.0 - e_max,
            f_sum / m,
            f_max,
            f_min,
            a8.norm(),
        ],
        t_init,
    )
}

fn decay(rpm: Option<f64>, n: usize) {
    let mut s = build(rpm, n, false);
    s.initialize(0.0, &Inputs::default()).expect("initialize");
    let omega = s.outputs().speed;
    let period = 2.0 * PI / omega;
    let scales: Vec<f64> = s.equations().unknowns().dofs.iter().map(|u| u.scale).collect();
    let mut prev = s.equations().state_now().into_owned();
    let mut last = f64::NAN;
    for rev in 1..=40 {
        s.step(period, &Inputs::default()).expect("step");
        let cur = s.equations().state_now().into_owned();
        let d = hydrogenerator::sim::rig::periodic_distance(&prev.x, &cur.x, omega, &scales);
        let r = cur.x.q[0].hypot(cur.x.q[1]);
        let ratio = if rev > 1 { d / last } else { f64::NAN };
        println!("revolution {rev:2}: distance {d:.3e} (ratio {ratio:.3}), |z| {r:.6e} m");
        last = d;
        prev = cur;
    }
}

fn main() {
    let args: Vec<String> = std::env::args().skip(1).collect();
    let (decay_mode, rest) = match args.first().map(String::as_str) {
        Some("decay") => (true, &args[1..]),
        _ => (false, &args[..]),
    };
    let rpm = rest
        .first()
        .map(|s| s.parse::<f64>().expect("rpm"))
        .filter(|r| *r > 0.0);
    let ns: Vec<usize> = rest.iter().skip(1).map(|s| s.parse().expect("N")).collect();
    if decay_mode {
        decay(rpm, ns.first().copied().unwrap_or(480));
        return;
    }
    let ns = if ns.is_empty() {
        vec![60, 120, 240, 480, 960, 1920, 3840]
    } else {
        ns
    };
    let runs: Vec<(usize, [f64; 8])> = ns
        .iter()
        .map(|&n| {
            let (q, t) = quantities(rpm, n);
            eprintln!("N = {n}: {SETTLE} revolutions in {:.2} ms", t * 1e3);
            (n, q)
        })
        .collect();
    let k = runs.len();
    assert!(k >= 3, "three grids at least");
    println!("values:");
    for (n, q) in &runs {
        println!(
            "{n:6} {}",
            q.iter().map(|x| format!("{x:.10e}")).collect::<Vec<_>>().join(" ")
        );
    }
    let (a, b, c) = (&runs[k - 3].1, &runs[k - 2].1, &runs[k - 1].1);
    let r = (runs[k - 1].0 / runs[k - 2].0) as f64;
    println!("quantity, observed order (three finest), limit (Richardson, two finest, order 2), relative error per N:");
    for i in 0..8 {
        let p = ((a[i] - b[i]) / (b[i] - c[i])).abs().ln() / r.ln();
        let lim = c[i] + (c[i] - b[i]) / (r * r - 1.0);
        let errs: Vec<String> = runs
            .iter()
            .map(|(n, q)| format!("{n}: {:+.2e}", (q[i] - lim) / lim))
            .collect();
        println!("{:10} p = {p:.3} limit {lim:.10e}  {}", NAMES[i], errs.join("  "));
    }
    println!("observed order between consecutive triples:");
    for i in 0..8 {
        let ps: Vec<String> = (0..k - 2)
            .map(|j| {
                let (x, y, z) = (runs[j].1[i], runs[j + 1].1[i], runs[j + 2].1[i]);
                let rr = (runs[j + 1].0 / runs[j].0) as f64;
                format!(
                    "{}-{}: {:.3}",
                    runs[j].0,
                    runs[j + 2].0,
                    ((x - y) / (y - z)).abs().ln() / rr.ln()
                )
            })
            .collect();
        println!("{:10} {}", NAMES[i], ps.join("  "));
    }
}
