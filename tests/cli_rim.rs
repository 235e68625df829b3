//! The analysis commands on the flexible-rim machine (JSON interface).

use std::process::Command;

fn run(args: &[&str]) -> serde_json::Value {
    let out = Command::new(env!("CARGO_BIN_EXE_hydrogenerator"))
        .args(args)
        .output()
        .unwrap();
    assert!(
        out.status.success(),
        "{args:?}: {}",
        String::from_utf8_lossy(&out.stderr)
    );
    serde_json::from_slice(&out.stdout).unwrap()
}

#[test]
fn modes_json_lists_frequency_damping_and_class() {
    let v = run(&[
        "modes",
        "--machine",
        "prototype",
        "--set",
        "f_grid=0",
        "--set",
        "excitation=0",
        "--json",
    ]);
    assert_eq!(v["model"], "flexible_rim");
    let modes = v["modes"].as_array().unwrap();
    assert!(modes.len() >= 20);
    for m in modes {
        assert!(m["frequency_hz"].is_number() && m["damping_ratio"].is_number());
        assert!(m["overdamped"].is_boolean() && m["kind"].is_string() && m["wave_number"].is_number());
    }
    // non-rotating, unmagnetised: the bearing translation is overdamped (c = 4.12e8 N s/m),
    // and the rigid twist is a zero-frequency mode (nothing restrains it)
    assert!(modes
        .iter()
        .any(|m| m["overdamped"] == true && m["kind"] == "hub_translation"));
    assert!(modes.iter().any(|m| m["kind"] == "rigid_body"));
    // the rigid machine still works
    let r = run(&["modes", "--machine", "krangfors_g2", "--json"]);
    assert!(!r["modes"].as_array().unwrap().is_empty());
}

#[test]
fn campbell_and_frf_json() {
    let v = run(&[
        "campbell",
        "--from",
        "0",
        "--to",
        "50",
        "--points",
        "3",
        "--max-modes",
        "8",
        "--json",
    ]);
    let pts = v["points"].as_array().unwrap();
    assert_eq!(pts.len(), 3);
    assert_eq!(pts[2]["f_grid"], 50.0);
    assert_eq!(pts[0]["modes"].as_array().unwrap().len(), 8);
    let f = run(&["frf", "--from", "1", "--to", "20", "--points", "20", "--json"]);
    assert_eq!(f["responses"].as_array().unwrap().len(), 9);
    assert_eq!(f["points"].as_array().unwrap().len(), 20);
}

#[test]
fn orbit_json_on_the_rim_is_the_time_domain_orbit() {
    // The rim's unbalance orbit from its periodic solution (`orbit`) against a time-domain run
    // (`simulate`) of the same machine: a forward circle of the same radius.
    let set = ["--set", "unbalance.mass=100", "--set", "unbalance.radius=4"];
    let mut args = vec!["orbit", "--json", "--points", "72"];
    args.extend_from_slice(&set);
    let v = run(&args);
    assert_eq!(v["model"], "flexible_rim");
    let r = v["forward_radius_m"].as_f64().unwrap();
    assert!(r > 1e-6 && v["backward_radius_m"].as_f64().unwrap() < 1e-9 * r);
    assert!(
        (v["unbalance_force_n"].as_f64().unwrap()
            - 100.0 * 4.0 * (4.0 * std::f64::consts::PI * 50.0 / 52.0f64).powi(2))
        .abs()
            < 1e-6
    );
    assert_eq!(v["samples"].as_array().unwrap().len(), 72);
    let mut sargs = vec!["simulate", "--stop", "0.6", "--step", "0.02"];
    sargs.extend_from_slice(&set);
    let out = Command::new(env!("CARGO_BIN_EXE_hydrogenerator"))
        .args(&sargs)
        .output()
        .unwrap();
    assert!(out.status.success());
    let text = String::from_utf8(out.stdout).unwrap();
    let mut lines = text.lines();
    // "shaft.x [m]": the output name, then the unit
    let head: Vec<&str> = lines
        .next()
        .unwrap()
        .split(',')
        .map(|h| h.split(" [").next().unwrap())
        .collect();
    let (ix, iy) = (
        head.iter().position(|h| *h == "shaft.x").unwrap(),
        head.iter().position(|h| *h == "shaft.y").unwrap(),
    );
    let mut worst = 0.0f64;
    for l in lines {
        let c: Vec<f64> = l.split(',').map(|x| x.parse().unwrap()).collect();
        worst = worst.max((c[ix].hypot(c[iy]) - r).abs() / r);
    }
    assert!(worst < 1e-6, "{worst:e}");
}
