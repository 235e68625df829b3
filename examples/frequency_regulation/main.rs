//! Frequency-regulation study, Rust side: the monolithic reference and the fixed-step
//! co-simulation of the same four models at several communication steps.
//!
//! `cargo run --release --example frequency_regulation -- [OUT_DIR] [STOP_TIME]`
//! writes OUT_DIR/reference.csv and OUT_DIR/jacobi_<ms>ms.csv (default target/study, 60 s).

use hydrogenerator::study::frequency_regulation::Plant;
use hydrogenerator::study::frequency_regulation_config;
use std::io::Write;

const HEADER: &str = "time,grid.f,grid.P_load,generator.speed,generator.P_el,generator.T_el,generator.load_angle,generator.bearing.Fx,generator.bearing.Fy,generator.airgap.min,generator.rim.expansion,generator.Q_el,generator.V_t,generator.E_fd,governor.gate,turbine.T_hyd,turbine.P_mech";

/// One CSV row: the reference records consistent end-of-step values, the fixed-step runs what
/// a master reads (turbine outputs for the inputs it held).
fn row(p: &Plant, coupled: bool) -> String {
    let s = if coupled { p.signals() } else { p.master_signals() };
    let g = p.generator();
    let t = if coupled {
        p.turbine_outputs()
    } else {
        p.turbine_outputs_held()
    };
    [
        p.time(),
        s.f,
        p.load(),
        g.speed,
        g.p_el,
        g.t_el,
        g.load_angle,
        g.bearing_fx,
        g.bearing_fy,
        g.airgap_min,
        g.rim_expansion,
        g.q_el,
        g.v_t,
        g.e_fd,
        s.gate,
        t[0],
        t[1],
    ]
    .iter()
    .map(|x| format!("{x:.12e}"))
    .collect::<Vec<_>>()
    .join(",")
}

fn run(out: &std::path::Path, name: &str, h: f64, record: f64, stop: f64, coupled: bool) -> f64 {
    let cfg = frequency_regulation_config();
    let mut p = Plant::new(&cfg).expect("plant builds");
    let mut f = std::io::BufWriter::new(std::fs::File::create(out.join(format!("{name}.csv"))).unwrap());
    writeln!(f, "{HEADER}").unwrap();
    writeln!(f, "{}", row(&p, coupled)).unwrap();
    let n = (stop / h).round() as usize;
    let every = (record / h).round().max(1.0) as usize;
    let t0 = std::time::Instant::now();
    for i in 1..=n {
        if coupled { p.step_coupled(h) } else { p.step_jacobi(h) }.unwrap_or_else(|e| panic!("{name}: {e}"));
        if i % every == 0 {
            writeln!(f, "{}", row(&p, coupled)).unwrap();
        }
    }
    let dt = t0.elapsed().as_secs_f64();
    eprintln!(
        "{name}: {stop} s simulated in {dt:.2} s (max coupled iterations {})",
        p.max_iterations
    );
    p.signals().f
}

fn main() {
    let args: Vec<String> = std::env::args().collect();
    let out = std::path::PathBuf::from(args.get(1).cloned().unwrap_or_else(|| "target/study".into()));
    let stop: f64 = args.get(2).map(|s| s.parse().expect("stop time")).unwrap_or(60.0);
    std::fs::create_dir_all(&out).unwrap();
    // the FMU start values of the same operating point, for the SSP system (python/study)
    let cfg = frequency_regulation_config();
    let plant = Plant::new(&cfg).expect("plant builds");
    let mut json = serde_json::Map::new();
    for (comp, var, x) in plant.fmu_start_values(&cfg) {
        json.entry(comp.to_string())
            .or_insert_with(|| serde_json::Value::Object(Default::default()))
            .as_object_mut()
            .unwrap()
            .insert(var, serde_json::json!(x));
    }
    std::fs::write(
        out.join("start_values.json"),
        serde_json::to_string_pretty(&json).unwrap(),
    )
    .unwrap();
    let f_end = run(&out, "reference", 1e-3, 1e-2, stop, true);
    for ms in [1u32, 5, 10, 20, 50] {
        run(
            &out,
            &format!("jacobi_{ms}ms"),
            ms as f64 * 1e-3,
            ms as f64 * 1e-3,
            stop,
            false,
        );
    }
    println!("reference: f = {f_end:.6} Hz at t = {stop} s");
}
