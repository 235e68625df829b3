//! Benchmark (not a test): cost of the rigid 4-DOF machine per internal step and per
//! communication step, and the FMU call overhead, measured side by side in one run.
//!
//! `cargo run --release --example bench_rigid4dof`

use hydrogenerator::machine::Machine;
use hydrogenerator::mechanics::rigid4dof::Rigid4DofParams;
use hydrogenerator::sim::{rigid::RigidSim, Inputs, MachineSim, SolverSettings};
use std::time::Instant;

fn main() {
    let v = Machine::load("krangfors_g2", None).unwrap().effective_values();
    let p = Rigid4DofParams::from_values(&v).unwrap();
    let inputs = Inputs::default();
    let cpu = std::fs::read_to_string("/proc/cpuinfo")
        .ok()
        .and_then(|s| {
            s.lines()
                .find(|l| l.starts_with("model name"))
                .map(|l| l.split(':').nth(1).unwrap_or("").trim().to_string())
        })
        .unwrap_or_else(|| "unknown CPU".into());
    println!("machine: {cpu}");
    for (label, comm, max_step) in [
        ("1 ms comm step, 1 sub-step", 1e-3, 1e-3),
        ("10 ms comm step, 10 sub-steps", 1e-2, 1e-3),
        ("1 s comm step, 1000 sub-steps", 1.0, 1e-3),
    ] {
        let mut sim = RigidSim::new(
            p.clone(),
            SolverSettings {
                max_step,
                rho_inf: 0.9,
                steady_start: true,
                init_speed: 0.0,
            },
        );
        sim.initialize(0.0, &inputs).unwrap();
        let sim_time = 20.0;
        let n = (sim_time / comm) as usize;
        let t0 = Instant::now();
        for _ in 0..n {
            sim.step(comm, &inputs).unwrap();
        }
        let dt = t0.elapsed().as_secs_f64();
        let substeps = sim_time / max_step;
        println!(
            "{label:32}: {:8.3} µs per internal step, {:9.3} µs per communication step, real-time factor {:8.0}",
            dt / substeps * 1e6,
            dt / n as f64 * 1e6,
            sim_time / dt
        );
    }
}
