//! Instructions per communication step of a machine, for a profiler (a benchmark, never a
//! test): builds and initialises the machine, runs a few steps, then `steps` communication
//! steps of `h` inside [`measured_steps`], the function a profiler restricts its count to:
//!
//! `valgrind --tool=callgrind --toggle-collect=step_cost::measured_steps \`
//! `  target/release/examples/step_cost prototype 0.001 200`
//!
//! The total Ir of the run divided by `steps` is the cost of one communication step (the
//! stepper, the machine's residual and tangent, its outputs not included). It also prints the
//! wall time of the build and of `initialize` and the stepper's sub-steps, Newton iterations
//! and factorisations per step, and a fingerprint of the state after the run (equal for two
//! builds that compute the same results bit for bit). A fourth argument,
//! the FMU's `resources` folder, reads the shipped tilting-pad maps instead of computing them;
//! arguments `name=value` set parameters (e.g. `rim.reduction=1`); the flag `--outputs` also
//! reads the outputs after every communication step inside the measured loop (as an FMU's
//! doStep and getReal do), so that their cost is counted too.

use hydrogenerator::bearing::map_cache::MapContext;
use hydrogenerator::machine::Machine;
use hydrogenerator::sim::{self, Inputs, MachineSim};

#[inline(never)]
fn measured_steps(s: &mut dyn MachineSim, h: f64, steps: usize, inputs: &Inputs, outputs: bool) {
    for _ in 0..steps {
        s.step(h, inputs).expect("step");
        if outputs {
            std::hint::black_box(s.outputs());
        }
    }
}

fn main() {
    let (flags, args): (Vec<String>, Vec<String>) = std::env::args().skip(1).partition(|a| a.starts_with("--"));
    let outputs = flags.iter().any(|f| f == "--outputs");
    let mut args = args.into_iter();
    let name = args.next().unwrap_or_else(|| "prototype".into());
    let h: f64 = args.next().map_or(1e-3, |s| s.parse().expect("h [s]"));
    let steps: usize = args.next().map_or(200, |s| s.parse().expect("steps"));
    let machine = Machine::load(&name, None).expect("machine");
    let (sets, rest): (Vec<String>, Vec<String>) = args.partition(|a| a.contains('='));
    let maps = rest.first().map(|r| std::path::PathBuf::from(r).join("bearing-maps"));
    let mut values = machine.resolved_values();
    for a in &sets {
        let (k, v) = a.split_once('=').expect("name=value");
        values.set(k, v.parse().expect("a number"));
    }
    let mut ctx = MapContext {
        dir: maps.as_deref(),
        log: &mut |_: &str| {},
    };
    let t_init = std::time::Instant::now();
    let mut s = sim::build_in(&machine, &values, &mut ctx).expect("build");
    let t_built = t_init.elapsed().as_secs_f64();
    let inputs = Inputs::default();
    s.initialize(0.0, &inputs).expect("initialize");
    let t_ready = t_init.elapsed().as_secs_f64();
    for _ in 0..5 {
        s.step(h, &inputs).expect("step");
    }
    let before = s.stepper_stats();
    let t0 = std::time::Instant::now();
    measured_steps(s.as_mut(), h, steps, &inputs, outputs);
    let dt = t0.elapsed().as_secs_f64();
    println!(
        "{name}: {steps} steps of {h} s in {dt:.4} s ({:.2} µs per step); build {:.2} ms, initialize {:.2} ms",
        dt / steps as f64 * 1e6,
        t_built * 1e3,
        (t_ready - t_built) * 1e3
    );
    // the state after the run, bit for bit (a change that keeps results keeps this)
    let mut w = hydrogenerator::bytes::Writer(Vec::new());
    s.save(&mut w);
    let mut f = hydrogenerator::bytes::Fingerprint::default();
    f.bytes(&w.0);
    println!("state fingerprint {:016x}", f.finish());
    if let (Some(a), Some(b)) = (before, s.stepper_stats()) {
        let n = steps as f64;
        println!(
            "per step: {:.2} sub-steps, {:.2} Newton iterations, {:.3} factorisations",
            (b.substeps - a.substeps) as f64 / n,
            (b.iterations - a.iterations) as f64 / n,
            (b.factorisations - a.factorisations) as f64 / n
        );
    }
}
