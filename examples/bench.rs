//! In-process part of `make bench` (a benchmark, never a test): JSON on stdout, read by
//! `python/benchmarks/bench.py`, which adds the fmpy loops and the scipy BDF reference and
//! writes `target/bench/report.md` and `.json`.
//!
//! Measured side by side in one run, each figure the min and median of `--runs` runs:
//! - initialisation of every preset (`sim::build_in` + `initialize`, as the FMU's
//!   `fmi2ExitInitializationMode` does), with the bearing-map cache emptied before each run
//!   (the first instance in a process) and the shipped maps of `--resources`, and of a second
//!   instance in the same process (the cache warm);
//! - the cost per internal step (sub-step) and the real-time factor of the model alone,
//!   communication steps of 1 and 10 ms, internal step `solver.max_step` = 1 ms, full and (flexible
//!   rim) reduced;
//! - the cost per sub-step of the flexible rim against the pole count;
//! - the product's run of the scipy reference problem (the default machine started at rest with
//!   an unbalance, 2 s) and its integration error against the same run at 1/32 of the step.
//!
//! `cargo run --release --example bench -- [--runs 5] [--quick] [--resources DIR]`

use hydrogenerator::bearing::map_cache::{self, MapContext};
use hydrogenerator::machine::{Machine, PRESETS};
use hydrogenerator::params::ParamValues;
use hydrogenerator::sim::{self, Inputs, MachineSim, SolverSettings};
use serde_json::{json, Value};
use std::path::PathBuf;
use std::time::Instant;

struct Opts {
    runs: usize,
    quick: bool,
    resources: Option<PathBuf>,
}

fn opts() -> Opts {
    let mut o = Opts {
        runs: 5,
        quick: false,
        resources: None,
    };
    let mut it = std::env::args().skip(1);
    while let Some(a) = it.next() {
        match a.as_str() {
            "--runs" => o.runs = it.next().and_then(|s| s.parse().ok()).expect("--runs N"),
            "--quick" => o.quick = true,
            "--resources" => o.resources = it.next().map(PathBuf::from),
            other => panic!("unknown argument {other}"),
        }
    }
    o
}

fn stats(mut x: Vec<f64>) -> Value {
    x.sort_by(|a, b| a.partial_cmp(b).unwrap());
    let n = x.len();
    let median = if n % 2 == 1 {
        x[n / 2]
    } else {
        0.5 * (x[n / 2 - 1] + x[n / 2])
    };
    json!({"min": x[0], "median": median, "runs": n, "all": x})
}

/// Whether this model has the parameter `name`.
fn has_param(machine: &Machine, name: &str) -> bool {
    machine.model.specs().iter().any(|s| s.name == name)
}

fn values(machine: &Machine, set: &[(&str, f64)]) -> ParamValues {
    let mut v = machine.resolved_values();
    for (k, x) in set {
        v.set(k, *x);
    }
    v
}

/// Build and initialise (the work of the FMU's exit from initialisation mode), the bearing maps
/// shared in the process, else read from `--resources`/bearing-maps (the FMU's shipped maps),
/// else computed.
fn build(machine: &Machine, v: &ParamValues, opts: &Opts) -> Box<dyn MachineSim> {
    let dir = opts.resources.as_ref().map(|r| r.join("bearing-maps"));
    let mut ctx = MapContext {
        dir: dir.as_deref(),
        log: &mut |_: &str| {},
    };
    let mut s = sim::build_in(machine, v, &mut ctx).unwrap_or_else(|e| panic!("{}: {e}", machine.name));
    s.initialize(0.0, &Inputs::default())
        .unwrap_or_else(|e| panic!("{}: {e}", machine.name));
    s
}

/// Forget the per-process bearing maps, so that a run is the first initialisation in a process.
fn clear_caches() {
    map_cache::clear();
}

/// Number of sub-steps of one communication step h for this machine.
fn substeps(machine: &Machine, v: &ParamValues, h: f64) -> f64 {
    let max_step = v.0["solver.max_step"];
    let rev_steps = match machine.model {
        hydrogenerator::machine::ModelKind::TiltingPadRig => Some((v.0["rig.speed"], v.0["rig.steps_per_revolution"])),
        hydrogenerator::machine::ModelKind::Rigid4Dof if v.0.get("bearing.model") == Some(&1.0) => {
            Some((4.0 * std::f64::consts::PI * 50.0 / v.0["pole.count"], 480.0))
        }
        _ => None,
    };
    let sub = match rev_steps {
        Some((w, n)) if w > 0.0 => max_step.min(2.0 * std::f64::consts::PI / w / n),
        _ => max_step,
    };
    (h / sub * (1.0 - 1e-12)).ceil()
}

fn time_steps(machine: &Machine, v: &ParamValues, comm: f64, t_sim: f64, opts: &Opts) -> Value {
    let n = (t_sim / comm).round() as usize;
    let inputs = Inputs::default();
    let mut per_sub = Vec::new();
    let mut rtf = Vec::new();
    let mut s0 = build(machine, v, opts);
    // one step first: caches, a first factorisation
    s0.step(comm, &inputs).unwrap();
    for _ in 0..opts.runs {
        let mut s = s0.clone_box();
        let t0 = Instant::now();
        for _ in 0..n {
            s.step(comm, &inputs).unwrap();
        }
        let dt = t0.elapsed().as_secs_f64();
        per_sub.push(dt / (n as f64 * substeps(machine, v, comm)));
        rtf.push(t_sim / dt);
    }
    json!({"comm_step_s": comm, "sim_time_s": t_sim, "substeps_per_comm_step": substeps(machine, v, comm),
           "per_substep_s": stats(per_sub), "real_time_factor": stats(rtf)})
}

fn presets(opts: &Opts) -> Value {
    let mut out = serde_json::Map::new();
    for (name, _) in PRESETS {
        let machine = Machine::load(name, opts.resources.as_deref()).unwrap();
        let mut entry = serde_json::Map::new();
        // initialisation, the first in a process each time
        let mut init = Vec::new();
        for _ in 0..opts.runs {
            clear_caches();
            let v = values(&machine, &[]);
            let t0 = Instant::now();
            let s = build(&machine, &v, opts);
            init.push(t0.elapsed().as_secs_f64());
            drop(s);
        }
        entry.insert("init_s".into(), stats(init));
        // a second instance in the same process (the maps of the first shared)
        let mut init2 = Vec::new();
        for _ in 0..opts.runs {
            let v = values(&machine, &[]);
            let t0 = Instant::now();
            let s = build(&machine, &v, opts);
            init2.push(t0.elapsed().as_secs_f64());
            drop(s);
        }
        entry.insert("init_second_s".into(), stats(init2));
        let t_sim = if opts.quick { 0.05 } else { 2.0 };
        let mut variants = vec![("full", vec![])];
        if has_param(&machine, "rim.reduction") {
            variants.push(("reduced", vec![("rim.reduction", 1.0)]));
        }
        for (label, set) in variants {
            let v = values(&machine, &set);
            let mut per = serde_json::Map::new();
            for comm in [1e-3f64, 1e-2] {
                per.insert(
                    format!("{}ms", (comm * 1e3).round()),
                    time_steps(&machine, &v, comm, t_sim, opts),
                );
            }
            entry.insert(label.into(), Value::Object(per));
        }
        eprintln!("bench: {name} done");
        out.insert(name.to_string(), Value::Object(entry));
    }
    Value::Object(out)
}

/// The flexible rim's cost per sub-step against the pole count (the prototype scaled: plates
/// n/4, the same total magnetic stiffness and pull, the same unbalance force; one ring element
/// per pole, so that the DOFs are 3 + 3n — the automatic mesh would keep 52 elements below 52
/// poles). Even counts only: the salient-pole electrical model needs pole pairs, so the sweep
/// starts at 14, not 13.
fn poles(opts: &Opts) -> Value {
    let machine = Machine::load("prototype", None).unwrap();
    let cap = machine
        .model
        .specs()
        .iter()
        .find(|s| s.name == "pole.count")
        .map_or(200.0, |s| s.max);
    let counts: Vec<usize> = if opts.quick {
        vec![14, 26]
    } else {
        vec![14, 26, 52, 104, 208, 416]
    };
    let mut rows = Vec::new();
    for n in counts {
        if n as f64 > cap {
            rows.push(json!({"poles": n, "skipped": format!("pole.count is at most {cap}")}));
            continue;
        }
        let r = 52.0 / n as f64;
        let w = 4.0 * std::f64::consts::PI * 50.0 / n as f64;
        let w52 = 4.0 * std::f64::consts::PI * 50.0 / 52.0;
        let set = vec![
            ("pole.count", n as f64),
            ("rim.elements_per_pole", 1.0),
            ("plates.count", (n / 4).max(3) as f64),
            ("probe_pole", 1.0),
            ("magnetic.k_radial", -1.67e7 * r),
            ("magnetic.preload", 6.27e5 * r),
            ("magnetic.k_tangential", 8.75e6 * r),
            ("unbalance.mass", 100.0 * (w52 / w).powi(2)),
            ("unbalance.radius", 4.0),
        ];
        let set: Vec<(&str, f64)> = set.into_iter().filter(|(k, _)| has_param(&machine, k)).collect();
        let v = values(&machine, &set);
        let t = time_steps(&machine, &v, 1e-2, if opts.quick { 0.05 } else { 0.5 }, opts);
        rows.push(json!({"poles": n, "dofs": 3 + 3 * n, "per_substep_s": t["per_substep_s"]}));
    }
    json!({"pole_count_max": cap, "rows": rows})
}

/// The scipy reference problem run by the product: the default machine in its synchronous
/// steady state without unbalance, in which an unbalance of 100 kg at 4 m (a step load on the
/// hub on the axes turning with it) appears at t = 0; 2 s, communication steps of 10 ms,
/// internal step 1 ms; hub-frame states at every communication point; the error against the
/// same run at 1/32 of the internal step.
fn reference(opts: &Opts) -> Value {
    use hydrogenerator::sim::rim::build_rim;
    let machine = Machine::load("prototype", None).unwrap();
    let t_end = if opts.quick { 0.1 } else { 2.0 };
    let comm: f64 = 1e-2;
    let unbalance = [("unbalance.mass", 100.0), ("unbalance.radius", 4.0)];
    let sim = |set: &[(&str, f64)]| {
        let v = values(&machine, set);
        let settings = SolverSettings::from_values(&v).unwrap();
        let mut s = build_rim(&machine, &v, settings).unwrap();
        s.initialize(0.0, &Inputs::default()).unwrap();
        s
    };
    // the steady state without the unbalance
    let s0 = sim(&[]);
    let (q0, v0) = (s0.state().q.clone(), s0.state().v.clone());
    let run = |max_step: f64, extra: &[(&str, f64)]| -> (f64, Vec<Vec<f64>>) {
        let mut set = unbalance.to_vec();
        set.push(("solver.max_step", max_step));
        set.extend_from_slice(extra);
        let mut s = sim(&set);
        s.set_state(q0.clone(), v0.clone()).unwrap();
        let n = (t_end / comm).round() as usize;
        let mut states = vec![s.physical_state().x.q.iter().copied().collect::<Vec<_>>()];
        let t0 = Instant::now();
        for _ in 0..n {
            s.step(comm, &Inputs::default()).unwrap();
            states.push(s.physical_state().x.q.iter().copied().collect());
        }
        (t0.elapsed().as_secs_f64(), states)
    };
    let (_, fine) = run(1e-3 / 32.0, &[]);
    let err = |q: &[Vec<f64>]| -> (f64, f64) {
        // the change from the initial state of the hub (ξ, η) and of the ring's radial
        // displacements u_j, each against its own largest change
        let nr = (fine[0].len() - 3) / 3;
        let (a0, b0) = (&q[0], &fine[0]);
        let (mut dh, mut sh, mut du, mut su) = (0.0f64, 0.0f64, 0.0f64, 0.0f64);
        for (a, b) in q.iter().zip(&fine) {
            let (ax, ay) = (a[0] - a0[0], a[1] - a0[1]);
            let (bx, by) = (b[0] - b0[0], b[1] - b0[1]);
            dh = dh.max((ax - bx).hypot(ay - by));
            sh = sh.max(bx.hypot(by));
            for j in 0..nr {
                let k = 3 + 3 * j;
                du = du.max(((a[k] - a0[k]) - (b[k] - b0[k])).abs());
                su = su.max((b[k] - b0[k]).abs());
            }
        }
        (dh / sh, du / su)
    };
    let mut out = serde_json::Map::new();
    let mut variants = vec![("full", vec![])];
    if has_param(&machine, "rim.reduction") {
        variants.push(("reduced", vec![("rim.reduction", 1.0)]));
    }
    for (label, extra) in variants {
        let mut times = Vec::new();
        let mut e = (0.0, 0.0);
        for _ in 0..opts.runs {
            let (t, q) = run(1e-3, &extra);
            times.push(t);
            e = err(&q);
        }
        out.insert(
            label.into(),
            json!({"time_s": stats(times), "error_hub": e.0, "error_radial": e.1}),
        );
    }
    json!({"machine": "prototype", "set": unbalance.iter().map(|(k, x)| format!("{k}={x}")).collect::<Vec<_>>(),
           "t_end_s": t_end, "comm_step_s": comm, "internal_step_s": 1e-3, "runs": Value::Object(out)})
}

fn cpu() -> String {
    std::fs::read_to_string("/proc/cpuinfo")
        .ok()
        .and_then(|s| {
            s.lines()
                .find(|l| l.starts_with("model name"))
                .map(|l| l.split(':').nth(1).unwrap_or("").trim().to_string())
        })
        .unwrap_or_else(|| "unknown CPU".into())
}

fn main() {
    let o = opts();
    let p = presets(&o);
    let poles = poles(&o);
    let r = reference(&o);
    let v = json!({"cpu": cpu(), "cores": std::thread::available_parallelism().map_or(1, |n| n.get()),
                   "runs": o.runs, "quick": o.quick, "presets": p, "poles": poles, "reference": r});
    println!("{}", serde_json::to_string_pretty(&v).unwrap());
}
