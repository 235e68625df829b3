//! Parameter errors: an out-of-range value is refused with its range; an infeasible
//! combination names both parameters and their values; shapes or an eccentricity that close
//! the air gap, and an initial state whose gap is closed, are initialisation errors
//! (fmi2Error with the reason), not a discarded first step. Each case through the library
//! and, where the FMU adds a path of its own, through the FMU's C ABI.
// The unsafe blocks are calls of the exported C ABI with arguments the test owns, or with
// deliberately invalid ones the FMU must refuse; they are not annotated one by one.
#![allow(clippy::undocumented_unsafe_blocks)]

mod common;

use common::Fmu;
use hydrogenerator::fmi::fmi2::types::*;
use hydrogenerator::fmu::exports::*;
use hydrogenerator::machine::Machine;
use hydrogenerator::params::ParamValues;
use hydrogenerator::sim;

/// The machine `preset` with `set` applied over its effective values and the solver
/// defaults.
fn values(m: &Machine, set: &[(&str, f64)]) -> ParamValues {
    let mut v = m.effective_values();
    for s in sim::common_specs() {
        v.0.entry(s.name.to_string()).or_insert(s.default);
    }
    for (k, x) in set {
        v.set(k, *x);
    }
    v
}

/// Why `sim::build` refuses `preset` + `set` (it validates before any work).
fn build_error(m: &Machine, set: &[(&str, f64)]) -> String {
    match sim::build(m, &values(m, set)) {
        Ok(_) => panic!("{} with {set:?} was accepted", m.name),
        Err(e) => e.to_string(),
    }
}

/// Status of fmi2ExitInitializationMode for `machine` with the reals `set`, and the error
/// messages logged.
fn fmu_init(machine: &str, set: &[(&str, f64)]) -> (fmi2Status, Vec<String>) {
    let f = Fmu::new("params");
    assert_eq!(f.set_string("machine", machine), FMI2_OK, "{:?}", f.log.messages());
    for (k, x) in set {
        assert_eq!(f.set_real(k, *x), FMI2_OK, "{k}: {:?}", f.log.messages());
    }
    assert_eq!(f.setup(0.0, None), FMI2_OK);
    assert_eq!(unsafe { fmi2EnterInitializationMode(f.c) }, FMI2_OK);
    let s = unsafe { fmi2ExitInitializationMode(f.c) };
    (s, f.log.errors())
}

#[test]
fn out_of_range_values_are_refused_with_their_range() {
    let m = Machine::load("krangfors_g2", None).unwrap();
    let e = build_error(&m, &[("shaft.length", 400.0)]);
    assert!(
        e.contains("'shaft.length' = 400 is outside its range [0.001, 100]"),
        "{e}"
    );
    // the FMU refuses it when it is set
    let f = Fmu::new("range");
    assert_eq!(f.set_real("shaft.length", 400.0), FMI2_ERROR);
    assert!(
        f.log.last().contains("outside its range [0.001, 100"),
        "{}",
        f.log.last()
    );
}

#[test]
fn infeasible_combinations_name_both_parameters_and_their_values() {
    let rigid = Machine::load("krangfors_g2", None).unwrap();
    let rim = Machine::load("prototype", None).unwrap();
    let rig = Machine::load("paper_a_rig", None).unwrap();
    for (m, set, want) in [
        (
            &rigid,
            vec![("stator.radius", 2.7)],
            "stator.radius = 2.7 m must exceed rotor.radius = 2.7625 m (no air gap)",
        ),
        (
            &rigid,
            vec![("bearing.c_a", 0.0)],
            "bearing.c_a = 0 N s/m and bearing.c_b = ",
        ),
        (
            &rim,
            vec![("stator.radius", 4.6)],
            "stator.radius = 4.6 m must exceed pole.face_radius = 4.611 m (no air gap)",
        ),
        (
            &rim,
            vec![("rim.depth", 4.5)],
            "rim.depth = 4.5 m must be smaller than rim.radius = 4.04 m",
        ),
        (
            &rim,
            vec![("pole.face_radius", 4.3)],
            "pole.face_radius = 4.3 m must exceed the rim's outer radius rim.radius + rim.depth/2 = 4.04 + 0.58/2 = 4.33 m",
        ),
        (
            &rim,
            vec![("plates.count", 60.0)],
            "plates.count = 60 exceeds pole.count = 52",
        ),
        (
            &rig,
            vec![("bearing.upper.pads", 16.0)],
            "bearing.upper.pads = 16 and bearing.upper.pad_arc = 0.45203535 rad (25.90°) overlap: 16 × 25.90° = 414.4° exceeds 360°",
        ),
        (
            &rig,
            vec![("bearing.lower.clearance", 5e-3)],
            "bearing.lower.clearance = 0.005 m must be small against the journal radius bearing.lower.diameter/2 = 0.025 m",
        ),
    ] {
        let e = build_error(m, &set);
        assert!(e.contains(want), "{} {set:?}:\n{e}\nshould contain\n{want}", m.name);
    }
    // and through the FMU, as an initialisation error with the message
    let (s, log) = fmu_init("krangfors_g2", &[("stator.radius", 2.7)]);
    assert_eq!(s, FMI2_ERROR);
    assert!(
        log.iter()
            .any(|l| l.contains("stator.radius = 2.7 m must exceed rotor.radius = 2.7625 m")),
        "{log:?}"
    );
}

/// A rigid machine file with one rotor harmonic of amplitude `a` [m] on the upper edge.
fn rigid_with_rotor_lobe(a: f64) -> Machine {
    let text = hydrogenerator::machine::PRESETS
        .iter()
        .find(|p| p.0 == "krangfors_g2")
        .unwrap()
        .1;
    Machine::parse(
        &format!("{text}\n[shapes.rotor.upper]\nharmonics = [[1, {a:e}, 0.0]]\n"),
        "lobe.toml",
    )
    .unwrap()
}

#[test]
fn shapes_that_close_the_air_gap_are_refused_at_initialisation() {
    // nominal gap 12.5 mm: a 13 mm lobe closes it, a 10 mm one does not (the machine is then
    // checked further on; the shape check alone must not refuse it)
    let m = rigid_with_rotor_lobe(13e-3);
    let e = build_error(&m, &[]);
    assert!(
        e.contains("the shapes close the air gap: at the upper edge, pole 1 (rotor deviation 1.3000e-2 m)")
            && e.contains(
                "not less than the nominal air gap stator.radius − rotor.radius = 2.775 − 2.7625 = 1.2500e-2 m"
            ),
        "{e}"
    );
    // shape.scale counts: the 10 mm lobe at scale 1.3 closes the gap, at scale 0 it is gone
    let m10 = rigid_with_rotor_lobe(10e-3);
    assert!(m10.validate(&values(&m10, &[])).is_ok());
    assert!(build_error(&m10, &[("shape.scale", 1.3)]).contains("shape.scale = 1.3"));
    assert!(m10.validate(&values(&m10, &[("shape.scale", 0.0)])).is_ok());
    // shape.case 2 puts upper + lower on the upper edge: two 7 mm lobes close the gap there
    let text = hydrogenerator::machine::PRESETS
        .iter()
        .find(|p| p.0 == "krangfors_g2")
        .unwrap()
        .1;
    let two = Machine::parse(
        &format!("{text}\n[shapes.rotor.upper]\nharmonics = [[1, 7e-3, 0.0]]\n[shapes.rotor.lower]\nharmonics = [[1, 7e-3, 0.0]]\n"),
        "two.toml",
    )
    .unwrap();
    assert!(two.validate(&values(&two, &[])).is_ok());
    assert!(build_error(&two, &[("shape.case", 2.0)]).contains("shape.case = 2"));
    // the flexible rim: the edge mean of the shapes and the static eccentricity
    let rim_text = hydrogenerator::machine::PRESETS
        .iter()
        .find(|p| p.0 == "prototype")
        .unwrap()
        .1;
    let rim = Machine::parse(
        &format!("{rim_text}\n[shapes.stator.upper]\nharmonics = [[2, 6e-2, 0.0]]\n"),
        "rim_lobe.toml",
    )
    .unwrap();
    let e = build_error(&rim, &[]);
    assert!(
        e.contains("the air gap is closed by the geometry alone: stator.radius − pole.face_radius = 4.636 − 4.611")
            && e.contains("plus the stator shape at 90.0° (-3.0000e-2 m"),
        "{e}"
    );
    let round = Machine::load("prototype", None).unwrap();
    let e = build_error(
        &round,
        &[("stator.eccentricity_x", 0.02), ("stator.eccentricity_y", -0.02)],
    );
    assert!(
        e.contains("stator.eccentricity_x = 0.02 m, stator.eccentricity_y = -0.02 m towards 315.0°"),
        "{e}"
    );
    assert!(round
        .validate(&values(&round, &[("stator.eccentricity_x", 0.02)]))
        .is_ok());
    // through the FMU: fmi2ExitInitializationMode returns fmi2Error with the reason
    let dir = std::env::temp_dir().join(format!("hg_parameter_errors_{}", std::process::id()));
    std::fs::create_dir_all(&dir).unwrap();
    let file = dir.join("lobe.toml");
    std::fs::write(
        &file,
        format!("{text}\n[shapes.rotor.upper]\nharmonics = [[1, 5e-2, 0.0]]\n"),
    )
    .unwrap();
    let (s, log) = fmu_init(file.to_str().unwrap(), &[]);
    assert_eq!(s, FMI2_ERROR);
    assert!(
        log.iter().any(|l| l.contains("the shapes close the air gap")),
        "{log:?}"
    );
}

#[test]
fn an_initial_state_with_a_closed_gap_is_an_initialisation_error_not_a_discard() {
    // Krangfors G2: the steady orbit is ≈ 0.1 mm at the preset's unbalance (u = 0.444 mm);
    // at u = 0.1 m it is ≈ 22 mm, above the 12.5 mm gap
    let (s, log) = fmu_init("krangfors_g2", &[("unbalance.radius", 0.1)]);
    assert_eq!(s, FMI2_ERROR, "{log:?}");
    assert!(
        log.iter().any(|l| l.contains("the air gap is closed at the start")),
        "{log:?}"
    );
    // the flexible rim: an unbalance that throws the hub through the 25 mm gap
    let (s, log) = fmu_init("prototype", &[("unbalance.mass", 3e5), ("unbalance.radius", 4.0)]);
    assert_eq!(s, FMI2_ERROR, "{log:?}");
    assert!(
        log.iter().any(|l| l.contains("the air gap is closed at the start")),
        "{log:?}"
    );
    // the same machines with their own unbalance start
    for m in ["krangfors_g2", "prototype"] {
        let (s, log) = fmu_init(m, &[]);
        assert_eq!(s, FMI2_OK, "{m}: {log:?}");
    }
    // the check itself
    use hydrogenerator::machine::initial_air_gap;
    assert!(initial_air_gap(1e-6, 0.0, 1e-2).is_ok());
    for g in [0.0, -1e-3, f64::NAN] {
        assert!(initial_air_gap(g, 0.0, 1e-2).is_err(), "{g}");
    }
}
