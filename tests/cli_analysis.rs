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
    // the API 617/684 table: the required margin from the amplification factor (unit-tested in
    // analysis::critical) on the critical speed's side of the running speed, pass or fail
    let running = v["running_speed_rpm"].as_f64().unwrap();
    for c in cs {
        let rpm = c["rpm"].as_f64().unwrap();
        assert_eq!(c["side"], if rpm > running { "above" } else { "below" }, "{c}");
        let req = c["required_separation_margin"].as_f64().unwrap();
        let sm = c["separation_margin_running"].as_f64().unwrap();
        assert_eq!(c["separation_margin_passes"].as_bool().unwrap(), sm >= req, "{c}");
        assert!(
            c["separation_margin_runaway"].is_number() && c["below_runaway"].is_boolean(),
            "{c}"
        );
    }
    // the runaway speed: rotor.runaway_speed = 0 assumes 2x the running speed; the parameter
    // [rad/s] or --runaway-rpm replace it
    assert_eq!(v["runaway_speed_source"], "assumed");
    assert!((v["runaway_speed_rpm"].as_f64().unwrap() / running - 2.0).abs() < 1e-12);
    let sweep = |extra: &[&str]| {
        let mut a = vec![
            "campbell",
            "--machine",
            "krangfors_g2",
            "--speed-rpm",
            "0:400:5",
            "--json",
        ];
        a.extend_from_slice(extra);
        let (o, _) = run(&a);
        assert!(o.status.success(), "{}", String::from_utf8_lossy(&o.stderr));
        serde_json::from_slice::<serde_json::Value>(&o.stdout).unwrap()
    };
    let p = sweep(&["--set", "rotor.runaway_speed=30"]);
    assert_eq!(p["runaway_speed_source"], "parameter");
    assert!((p["runaway_speed_rpm"].as_f64().unwrap() - 900.0 / std::f64::consts::PI).abs() < 1e-9);
    let q = sweep(&["--set", "rotor.runaway_speed=30", "--runaway-rpm", "250"]);
    assert_eq!(q["runaway_speed_source"], "option");
    assert_eq!(q["runaway_speed_rpm"], 250.0);
    let (bad, _) = run(&["campbell", "--speed-rpm", "400:0:3"]);
    assert!(!bad.status.success());
}

/// The salient-pole machine's GENSAL d-axis field and damper circuits with the stator open
/// (i_d = 0) and no excitation (no saturation): E'_q and ψ_kd obey
/// T'_d0 dE'_q/dt = −(1 + k) E'_q + k ψ_kd, T''_d0 dψ_kd/dt = E'_q − ψ_kd,
/// k = (x_d − x'_d)(x'_d − x''_d)/(x'_d − x_l)² (docs/electrical.md), whose eigenvalues are the
/// roots of s² + ((1 + k)/T'_d0 + 1/T''_d0) s + 1/(T'_d0 T''_d0); the q-axis damper decays at
/// −1/T''_q0.
fn open_circuit_eigenvalues(v: &serde_json::Value) -> [f64; 3] {
    let p = |n: &str| v[n].as_f64().unwrap();
    let (xd, xdp, xdpp, xl) = (
        p("electrical.x_d"),
        p("electrical.x_d_p"),
        p("electrical.x_d_pp"),
        p("electrical.x_l"),
    );
    let (td0p, td0pp, tq0pp) = (p("electrical.T_d0_p"), p("electrical.T_d0_pp"), p("electrical.T_q0_pp"));
    let k = (xd - xdp) * (xdp - xdpp) / (xdp - xl).powi(2);
    let b = (1.0 + k) / td0p + 1.0 / td0pp;
    let c = 1.0 / (td0p * td0pp);
    let d = (b * b - 4.0 * c).sqrt();
    [(-b + d) / 2.0, (-b - d) / 2.0, -1.0 / tq0pp]
}

#[test]
fn electrical_modes_are_named_by_their_windings() {
    let modes = |extra: &[&str]| {
        let mut a = vec!["modes", "--json"];
        a.extend_from_slice(extra);
        let (o, _) = run(&a);
        assert!(o.status.success(), "{}", String::from_utf8_lossy(&o.stderr));
        let v: serde_json::Value = serde_json::from_slice(&o.stdout).unwrap();
        v["modes"].as_array().unwrap().clone()
    };
    let share = |m: &serde_json::Value| m["electrical_participation"].as_f64().unwrap();
    let windings = ["field_winding", "d_damper", "q_damper"];
    // the default machine's electrical data (params --json), for the closed form
    let (o, _) = run(&["params", "--json"]);
    let pv: serde_json::Value = serde_json::from_slice(&o.stdout).unwrap();
    let mut values = serde_json::Map::new();
    for g in pv["groups"].as_array().unwrap() {
        for e in g["entries"].as_array().unwrap() {
            values.insert(e["name"].as_str().unwrap().to_string(), e["value"].clone());
        }
    }
    let values = serde_json::Value::Object(values);
    // stator open, no excitation: the three winding modes are decoupled from the mechanics
    // (participation 1) and have their closed-form eigenvalues
    let open = modes(&["--set", "breaker=false", "--set", "excitation=0"]);
    let [field, d, q] = open_circuit_eigenvalues(&values);
    for (kind, lambda) in [("field_winding", field), ("d_damper", d), ("q_damper", q)] {
        let m: Vec<_> = open.iter().filter(|m| m["kind"] == kind).collect();
        assert_eq!(m.len(), 1, "{kind}: {m:?}");
        let re = m[0]["eigenvalue_re"].as_f64().unwrap();
        assert!((re / lambda - 1.0).abs() < 1e-6, "{kind}: {re} vs closed form {lambda}");
        assert!(m[0]["eigenvalue_im"].as_f64().unwrap().abs() < 1e-9 && (share(m[0]) - 1.0).abs() < 1e-9);
        assert_eq!(m[0]["whirl"], "none");
    }
    // on the grid (the default operating point): each winding names the mode it carries
    // (participation > 1/2), the rotor's swing against the grid is electromechanical (both
    // matter), and no mode with a mechanical class lives in the windings
    let grid = modes(&[]);
    for w in windings {
        let m: Vec<_> = grid.iter().filter(|m| m["kind"] == w).collect();
        assert_eq!(m.len(), 1, "{w}");
        assert!(share(m[0]) >= 0.5, "{w}: {}", m[0]);
        assert!(m[0]["wave_number"] == 0 && m[0]["direction"] == "none", "{w}: {}", m[0]);
    }
    // the rigid machine's windings alike
    for m in modes(&["--machine", "krangfors_g2"]) {
        if windings.contains(&m["kind"].as_str().unwrap()) {
            assert!(
                share(&m) >= 0.5 && m["wave_number"] == 0 && m["direction"] == "none",
                "{m}"
            );
        }
    }
    let swing: Vec<_> = grid.iter().filter(|m| m["kind"] == "electromechanical").collect();
    assert_eq!(swing.len(), 1, "{swing:?}");
    let f = swing[0]["frequency_hz"].as_f64().unwrap();
    assert!(
        (0.5..3.0).contains(&f) && (0.1..0.5).contains(&share(swing[0])),
        "{}",
        swing[0]
    );
    for m in &grid {
        let k = m["kind"].as_str().unwrap();
        if !windings.contains(&k) && k != "electromechanical" {
            assert!(share(m) < 0.1, "{k} carries {} of the windings", share(m));
        }
    }
    // Paper B's tangential law has no electrical states: no participation reported
    assert!(modes(&["--set", "electrical.model=paper_b"])
        .iter()
        .all(|m| m.get("electrical_participation").is_none()));
}

#[test]
fn analyses_on_tilting_pad_machines_and_refusals() {
    // frf is on the linearised time-domain equations: the rim on tilting pads has an FRF
    let (o, _) = run(&["frf", "--machine", "prototype_tilting_pad", "--points", "5", "--json"]);
    assert!(o.status.success(), "{}", String::from_utf8_lossy(&o.stderr));
    let v: serde_json::Value = serde_json::from_slice(&o.stdout).unwrap();
    assert_eq!(v["points"].as_array().unwrap().len(), 5);
    // campbell over grid frequency linearises the time-domain equations on tilting pads: its
    // point at the machine's own f_grid (50 Hz) is what `modes` gives there
    let json = |args: &[&str]| -> serde_json::Value {
        let (o, _) = run(args);
        assert!(o.status.success(), "{args:?}: {}", String::from_utf8_lossy(&o.stderr));
        serde_json::from_slice(&o.stdout).unwrap()
    };
    let c = json(&[
        "campbell",
        "--machine",
        "prototype_tilting_pad",
        "--from",
        "40",
        "--to",
        "50",
        "--points",
        "2",
        "--json",
    ]);
    let m = json(&["modes", "--machine", "prototype_tilting_pad", "--json"]);
    let pts = c["points"].as_array().unwrap();
    assert_eq!(pts.len(), 2);
    assert_eq!(pts[1]["f_grid"], 50.0);
    let (a, b) = (pts[1]["modes"].as_array().unwrap(), m["modes"].as_array().unwrap());
    assert!(a.len() >= 10);
    for (x, y) in a.iter().zip(b) {
        assert_eq!(x["kind"], y["kind"]);
        for k in ["natural_frequency_hz", "damping_ratio"] {
            let (p, q) = (x[k].as_f64().unwrap(), y[k].as_f64().unwrap());
            assert!((p - q).abs() <= 1e-9 * q.abs().max(1e-12), "{k}: {p} vs {q}");
        }
    }
    // harmonic is on the linearised time-domain equations: the rim on tilting pads has a
    // harmonic response, its 1x forward whirl the orbit's (the unbalance is static on the
    // rim's hub axes); a machine `simulate` refuses is refused with simulate's reason
    let h = json(&[
        "harmonic",
        "--machine",
        "prototype_tilting_pad",
        "--set",
        "unbalance.mass=100",
        "--set",
        "unbalance.radius=4",
        "--harmonics",
        "3",
        "--json",
    ]);
    assert_eq!(h["model"], "linear");
    assert_eq!(h["machine_model"], "flexible_rim");
    assert_eq!(h["harmonics"].as_array().unwrap().len(), 4);
    let x1 = h["harmonics"][1]["response"]["x"]["amplitude"].as_f64().unwrap();
    let fw = h["forward_radius_m"].as_f64().unwrap();
    assert!(x1 > 1e-6 && (x1 / fw - 1.0).abs() < 1e-6, "{x1} {fw}");
    assert!(h["harmonics"][1]["force"].is_null());
    let refusal = |args: &[&str]| {
        let (o, _) = run(args);
        assert!(!o.status.success(), "{args:?}");
        String::from_utf8_lossy(&o.stderr).into_owned()
    };
    // on the rig's orbit (ε ≈ 0.7) the linear response is not the orbit: answered, with a warning
    let (o, _) = run(&["harmonic", "--machine", "paper_a_rig", "--harmonics", "2", "--json"]);
    assert!(o.status.success(), "{}", String::from_utf8_lossy(&o.stderr));
    let v: serde_json::Value = serde_json::from_slice(&o.stdout).unwrap();
    assert!(v["nonlinear_residual"].as_f64().unwrap() > 1e-2);
    let warn = String::from_utf8_lossy(&o.stderr);
    assert!(warn.contains("warning") && warn.contains("`orbit`"), "{warn}");
    let tp = ["--machine", "krangfors_g2", "--set", "bearing.model=1"];
    let sim = refusal(&[&["simulate", "--stop", "0.01"][..], &tp].concat());
    let har = refusal(&[&["harmonic"][..], &tp].concat());
    assert!(har.contains("statically unstable"), "{har}");
    assert_eq!(har, sim);
    // campbell over grid frequency on the rig still uses its own matrices: refused
    let args = ["campbell", "--machine", "paper_a_rig"];
    let (o, _) = run(&args);
    assert!(!o.status.success(), "{args:?}");
    assert!(
        String::from_utf8_lossy(&o.stderr).contains("tilting-pad bearings"),
        "{args:?}"
    );
}

#[test]
fn an_electromechanical_swing_has_no_whirl() {
    // The G2 machine's swing of the rotor lead has lateral content at round-off (1.4e-26 of
    // its kinetic energy; 2.5e-13 with the constructed shapes): its whirl was read forward on
    // one preset and backward on the other. Below modal::LATERAL_WHIRL_MIN of lateral energy
    // a mode has no whirl, on both presets alike; the lateral modes keep theirs.
    let swing = |machine: &str| -> (String, String, Vec<String>) {
        let (o, _) = run(&["modes", "--machine", machine, "--json"]);
        assert!(o.status.success(), "{}", String::from_utf8_lossy(&o.stderr));
        let v: serde_json::Value = serde_json::from_slice(&o.stdout).unwrap();
        let ms = v["modes"].as_array().unwrap();
        let em: Vec<&serde_json::Value> = ms.iter().filter(|m| m["kind"] == "electromechanical").collect();
        assert_eq!(em.len(), 1, "{machine}: one swing");
        let lateral: Vec<String> = ms
            .iter()
            .filter(|m| m["kind"] == "translation" || m["kind"] == "tilt")
            .map(|m| m["whirl"].as_str().unwrap().to_string())
            .collect();
        (
            em[0]["kind"].as_str().unwrap().into(),
            em[0]["whirl"].as_str().unwrap().into(),
            lateral,
        )
    };
    let (a, b) = (swing("krangfors_g2"), swing("krangfors_g2_shapes"));
    println!("krangfors_g2: {} {}; krangfors_g2_shapes: {} {}", a.0, a.1, b.0, b.1);
    assert_eq!((&a.0, &a.1), (&b.0, &b.1));
    assert_eq!(a.1, "none");
    for l in a.2.iter().chain(&b.2) {
        assert!(l == "forward" || l == "backward", "{l}");
    }
}
