//! The analysis commands run the time-domain model's equations: refusals, unused parameters
//! and bounded time.

use std::process::{Command, Output};
use std::time::{Duration, Instant};

fn run(args: &[&str]) -> (Output, Duration) {
    let t = Instant::now();
    let out = Command::new(env!("CARGO_BIN_EXE_hydrogenerator"))
        .args(args)
        .output()
        .unwrap();
    (out, t.elapsed())
}

#[test]
fn modes_and_orbit_refuse_what_simulate_refuses() {
    let set = ["--machine", "krangfors_g2", "--set", "bearing.model=1"];
    let (sim, _) = run(&[&["simulate", "--stop", "0.01"][..], &set[..]].concat());
    assert!(!sim.status.success());
    let reason = String::from_utf8_lossy(&sim.stderr).to_string();
    assert!(reason.contains("statically unstable"), "{reason}");
    for cmd in ["modes", "orbit"] {
        let (o, _) = run(&[&[cmd][..], &set[..]].concat());
        assert!(!o.status.success(), "{cmd} accepted a machine simulate refuses");
        let e = String::from_utf8_lossy(&o.stderr);
        assert!(e.contains("statically unstable"), "{cmd}: {e}");
    }
}

#[test]
fn tilting_pad_machine_warns_about_linear_bearing_parameters() {
    let base = [
        "modes",
        "--machine",
        "prototype_tilting_pad",
        "--json",
        "--max-modes",
        "12",
    ];
    let (a, _) = run(&base);
    let (b, _) = run(&[&base[..], &["--set", "bearing.k=1e6"][..]].concat());
    assert!(a.status.success() && b.status.success());
    assert!(String::from_utf8_lossy(&b.stderr).contains("--set bearing.k is unused"));
    let freqs = |o: &Output| -> Vec<f64> {
        let v: serde_json::Value = serde_json::from_slice(&o.stdout).unwrap();
        v["modes"]
            .as_array()
            .unwrap()
            .iter()
            .map(|m| m["frequency_hz"].as_f64().unwrap())
            .collect()
    };
    assert_eq!(freqs(&a), freqs(&b));
}

#[test]
fn degenerate_machine_returns_in_bounded_time() {
    let (o, t) = run(&[
        "modes",
        "--machine",
        "prototype",
        "--set",
        "excitation=0",
        "--set",
        "f_grid=0",
        "--set",
        "plates.count=0",
        "--set",
        "pole.mass=0",
        "--set",
        "bearing.k=1",
        "--set",
        "bearing.c=0",
    ]);
    assert!(t < Duration::from_secs(10), "{t:?}");
    // a refusal with the reason, or a result
    let e = String::from_utf8_lossy(&o.stderr);
    assert!(o.status.success() || e.contains("singular"), "{e}");
}

#[test]
fn campbell_over_rotor_speed_reports_critical_speeds() {
    let (o, _) = run(&[
        "campbell",
        "--machine",
        "krangfors_g2",
        "--speed-rpm",
        "0:400:41",
        "--orders",
        "1,2",
        "--json",
    ]);
    assert!(o.status.success(), "{}", String::from_utf8_lossy(&o.stderr));
    let v: serde_json::Value = serde_json::from_slice(&o.stdout).unwrap();
    let cs = v["critical_speeds"].as_array().unwrap();
    assert!(!cs.is_empty());
    for c in cs {
        for key in ["rpm", "order", "damping_ratio"] {
            assert!(c[key].is_number(), "{key}: {c}");
        }
        assert!(c["mode"].is_string());
    }
    assert_eq!(v["speeds_rpm"].as_array().unwrap().len(), 41);
    let (bad, _) = run(&["campbell", "--speed-rpm", "400:0:3"]);
    assert!(!bad.status.success());
}

#[test]
fn linear_matrix_analyses_refuse_tilting_pad_machines() {
    for args in [
        &["frf", "--machine", "prototype_tilting_pad"][..],
        &["harmonic", "--machine", "krangfors_g2", "--set", "bearing.model=1"][..],
        &["campbell", "--machine", "paper_a_rig"][..],
    ] {
        let (o, _) = run(args);
        assert!(!o.status.success(), "{args:?}");
        assert!(
            String::from_utf8_lossy(&o.stderr).contains("tilting-pad bearings"),
            "{args:?}"
        );
    }
}
