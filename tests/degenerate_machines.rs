//! Degenerate machines through the FMU: a free-floating hub (no bearing stiffness or
//! damping), zero masses and inertias, zero support stiffnesses, extreme pole counts, an
//! extreme magnetic stiffness and unbalance. Each goes through set up, initialisation and one
//! communication step and must answer — a result (OK with finite outputs) or a refusal
//! (fmi2Error or fmi2Discard with the reason logged) — within 10 s per case. (`modes`,
//! `campbell` and `orbit` on degenerate machines belong to the analyses' own tests.)
// The unsafe blocks are calls of the exported C ABI with arguments the test owns.
#![allow(clippy::undocumented_unsafe_blocks)]

mod common;

use common::*;
use hydrogenerator::fmi::fmi2::types::*;
use hydrogenerator::fmu::exports::*;
use std::sync::mpsc;
use std::time::{Duration, Instant};

/// Hang detector, not a timing: the defects this guards against ran for minutes or hours.
const BOUND: Duration = Duration::from_secs(10);

enum V {
    R(f64),
    I(i32),
}

/// (machine, parameters) of each case.
fn cases() -> Vec<(&'static str, Vec<(&'static str, V)>)> {
    use V::{I, R};
    vec![
        // the flexible rim (Paper B prototype)
        ("prototype", vec![("bearing.k", R(0.0)), ("bearing.c", R(0.0))]),
        (
            "prototype",
            vec![("bearing.k", R(0.0)), ("bearing.c", R(0.0)), ("magnetic.k_m", R(0.0))],
        ),
        (
            "prototype",
            vec![("plates.k_radial", R(0.0)), ("plates.k_tangential", R(0.0))],
        ),
        ("prototype", vec![("plates.count", I(0))]),
        ("prototype", vec![("pole.mass", R(0.0)), ("pole.J", R(0.0))]),
        ("prototype", vec![("hub.J", R(0.0))]),
        (
            "prototype",
            vec![
                ("hub.mass", R(1.0)),
                ("pole.mass", R(0.0)),
                ("pole.J", R(0.0)),
                ("hub.J", R(0.0)),
            ],
        ),
        ("prototype", vec![("pole.count", I(2))]),
        ("prototype", vec![("pole.count", I(4)), ("plates.count", I(4))]),
        ("prototype", vec![("pole.count", I(416))]),
        ("prototype", vec![("magnetic.k_m", R(1e12))]),
        (
            "prototype",
            vec![("unbalance.mass", R(1e8)), ("unbalance.radius", R(50.0))],
        ),
        // the rigid machine (Krangfors G2)
        ("krangfors_g2", vec![("rotor.J_p", R(0.0))]),
        ("krangfors_g2", vec![("rotor.mass", R(1.0)), ("rotor.J_p", R(0.0))]),
        ("krangfors_g2", vec![("pole.count", I(2))]),
        ("krangfors_g2", vec![("pole.count", I(416))]),
        ("krangfors_g2", vec![("magnetic.k_m", R(1e12))]),
        (
            "krangfors_g2",
            vec![("unbalance.mass", R(1e8)), ("unbalance.radius", R(50.0))],
        ),
        // the bearing rig (Paper A)
        ("paper_a_rig", vec![("rig.J_p", R(0.0))]),
        (
            "paper_a_rig",
            vec![("rig.rotor_mass", R(0.001)), ("rig.housing_mass", R(0.0001))],
        ),
    ]
}

/// Run one case: the statuses of (parameters set, exit initialisation, step) and whether
/// every refusal carried a reason and every OK step finite outputs.
fn run(machine: &'static str, params: Vec<(&'static str, V)>) -> Result<String, String> {
    let f = Fmu::new("degenerate");
    assert_eq!(f.set_string("machine", machine), FMI2_OK);
    for (name, v) in &params {
        let st = match v {
            V::R(x) => f.set_real(name, *x),
            V::I(k) => f.set_int(name, *k),
        };
        if st != FMI2_OK {
            let e = f.log.errors();
            return if e.is_empty() {
                Err(format!("{name}: refused without a reason"))
            } else {
                Ok(format!("parameter refused: {}", e.last().unwrap()))
            };
        }
    }
    assert_eq!(f.setup(0.0, None), FMI2_OK);
    let reason = |f: &Fmu| {
        f.log
            .messages()
            .into_iter()
            .rev()
            .find(|m| m.0 >= FMI2_DISCARD)
            .map(|m| m.2)
    };
    let st = unsafe {
        let st = fmi2EnterInitializationMode(f.c);
        if st == FMI2_OK {
            fmi2ExitInitializationMode(f.c)
        } else {
            st
        }
    };
    if st != FMI2_OK {
        if st != FMI2_ERROR {
            return Err(format!(
                "initialisation status {st} (an initialisation fails with fmi2Error)"
            ));
        }
        return reason(&f)
            .map(|m| format!("initialisation refused: {m}"))
            .ok_or("refused without a reason".into());
    }
    match f.step(0.0, 0.01) {
        FMI2_OK => {
            let o = f.outputs();
            if o.iter().all(|x| x.is_finite()) {
                Ok("initialised and stepped".into())
            } else {
                Err(format!("an OK step with non-finite outputs {o:?}"))
            }
        }
        st @ (FMI2_DISCARD | FMI2_ERROR) => reason(&f)
            .map(|m| format!("step refused ({st}): {m}"))
            .ok_or("step refused without a reason".into()),
        st => Err(format!("step status {st}")),
    }
}

#[test]
fn degenerate_machines_answer_within_the_bound() {
    let mut failures = Vec::new();
    for (machine, params) in cases() {
        let label = format!(
            "{machine} with {}",
            params
                .iter()
                .map(|(n, v)| match v {
                    V::R(x) => format!("{n} = {x:e}"),
                    V::I(k) => format!("{n} = {k}"),
                })
                .collect::<Vec<_>>()
                .join(", ")
        );
        let (tx, rx) = mpsc::channel();
        let t0 = Instant::now();
        std::thread::spawn(move || {
            let _ = tx.send(run(machine, params));
        });
        match rx.recv_timeout(BOUND) {
            Ok(Ok(outcome)) => eprintln!("{label}: {outcome} ({:.2?})", t0.elapsed()),
            Ok(Err(e)) => failures.push(format!("{label}: {e}")),
            Err(mpsc::RecvTimeoutError::Timeout) => failures.push(format!("{label}: no answer within {BOUND:?}")),
            Err(mpsc::RecvTimeoutError::Disconnected) => failures.push(format!("{label}: the case panicked")),
        }
    }
    assert!(failures.is_empty(), "{failures:#?}");
}
