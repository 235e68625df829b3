//! The air-gap field and the shapes through the FMU's C ABI: `magnetic.model`,
//! `magnetic.flux_density`, the shapes of the `machine` file, outputs `ump.Fx`, `ump.Fy` and
//! `airgap.min` of the active model (against the library evaluated at the FMU's own state).
// The unsafe blocks are calls of the exported C ABI with arguments the test owns, or with
// deliberately invalid ones the FMU must refuse; they are not annotated one by one.
#![allow(clippy::undocumented_unsafe_blocks)]

mod common;

use common::*;
use hydrogenerator::fmi::fmi2::types::*;
use hydrogenerator::fmu::exports::*;
use hydrogenerator::machine::Machine;
use hydrogenerator::mechanics::rigid4dof::magnetic::RigidMagnetics;
use hydrogenerator::mechanics::rigid4dof::Rigid4DofParams;
use nalgebra::Vector4;

/// Run the FMU 1 s in 0.01 s steps and compare its magnetic outputs with the library at the
/// FMU's state (rotor angle ω t).
fn run(model: i32, b0: f64) -> (f64, f64) {
    let f = Fmu::new("magnetics");
    assert_eq!(f.set_string("machine", "krangfors_g2_shapes"), FMI2_OK);
    assert_eq!(f.set_int("magnetic.model", model), FMI2_OK);
    // Paper B's tangential law: the rotor turns at ω t and the field is the excitation's
    assert_eq!(f.set_int("electrical.model", 0), FMI2_OK);
    assert_eq!(f.set_real("magnetic.flux_density", b0), FMI2_OK);
    assert_eq!(f.set_int("magnetic.points_per_pole", 8), FMI2_OK);
    f.init();
    let m = Machine::load("krangfors_g2_shapes", None).unwrap();
    let mut v = m.effective_values();
    v.set("magnetic.model", model as f64);
    v.set("electrical.model", 0.0);
    v.set("magnetic.flux_density", b0);
    v.set("magnetic.points_per_pole", 8.0);
    let p = Rigid4DofParams::from_values(&v).unwrap();
    let mag = RigidMagnetics::from_values(&v, &p, &m.shapes).unwrap();
    let omega = p.speed(50.0);
    let (mut t, mut worst, mut fmax) = (0.0, 0.0f64, 0.0f64);
    for _ in 0..100 {
        assert_eq!(f.step(t, 0.01), FMI2_OK, "{:?}", f.log.messages());
        t += 0.01;
        let q = Vector4::new(
            f.get_real("shaft.x"),
            f.get_real("shaft.y"),
            f.get_real("shaft.theta_x"),
            f.get_real("shaft.theta_y"),
        );
        let th = omega * t;
        let fl = mag.force(&q, th, 1.0).unwrap();
        let (g, _) = mag.min_gap(&q, th);
        worst = worst
            .max((f.get_real("ump.Fx") - fl[0]).abs())
            .max((f.get_real("ump.Fy") - fl[1]).abs());
        fmax = fmax.max(fl[0].hypot(fl[1]));
        assert!(
            (f.get_real("airgap.min") - g).abs() < 1e-12,
            "{} vs {g}",
            f.get_real("airgap.min")
        );
        assert!(g > 0.0 && g < p.air_gap());
    }
    (worst / fmax, fmax)
}

#[test]
fn fmu_outputs_follow_the_selected_magnetic_model() {
    let (el, fl) = run(0, 0.5);
    let (em, fm) = run(1, 0.5);
    let (e6, f6) = run(1, 0.6);
    println!("ump output vs library: linear {el:.1e}, maxwell {em:.1e}; max pull linear {fl:.4e} N, maxwell {fm:.4e} N, maxwell B0 = 0.6 T {f6:.4e} N");
    assert!(el < 1e-9 && em < 1e-9 && e6 < 1e-9);
    // the models differ (nonlinear shape mixing), the field strength matters (B0 = 0.8 T would
    // exceed the support stiffness: statically unstable, it drifts into contact)
    assert!((fm - fl).abs() > 1e-4 * fl && f6 > 1.3 * fm);
}

#[test]
fn fmu_refuses_an_inconsistent_k_m_with_the_maxwell_model() {
    let f = Fmu::new("inconsistent");
    assert_eq!(f.set_string("machine", "krangfors_g2"), FMI2_OK);
    assert_eq!(f.set_int("magnetic.model", 1), FMI2_OK);
    assert_eq!(f.set_real("magnetic.k_m", 4e8), FMI2_OK);
    assert_eq!(f.setup(0.0, None), FMI2_OK);
    // the machine is built when initialization ends
    let enter = unsafe { fmi2EnterInitializationMode(f.c) };
    let exit = unsafe { fmi2ExitInitializationMode(f.c) };
    assert!(enter != FMI2_OK || exit != FMI2_OK);
    assert!(
        f.log.errors().iter().any(|e| e.contains("magnetic.flux_density")),
        "{:?}",
        f.log.messages()
    );
}

#[test]
fn fmu_rim_with_maxwell_law_and_tilting_pads_through_the_c_abi() {
    // The default machine (flexible rim) with the Maxwell pole law on the assumed tilting-pad
    // bearings of prototype_tilting_pad: it initialises on the synchronous orbit, the bearing
    // outputs come from the film (two identical bearings, half the total each).
    let f = Fmu::new("rim_nonlinear");
    assert_eq!(f.set_string("machine", "prototype_tilting_pad"), FMI2_OK);
    assert_eq!(f.set_int("magnetic.model", 1), FMI2_OK);
    assert_eq!(f.set_real("unbalance.mass", 100.0), FMI2_OK);
    assert_eq!(f.set_real("unbalance.radius", 4.0), FMI2_OK);
    f.init();
    for k in 0..5 {
        assert_eq!(f.step(0.01 * k as f64, 0.01), FMI2_OK, "{:?}", f.log.messages());
    }
    let (fx, fu) = (f.get_real("bearing.Fx"), f.get_real("bearing.upper.Fx"));
    assert!(fx.abs() > 1e3 && (fx - 2.0 * fu).abs() < 1e-9 * fx.abs(), "{fx} {fu}");
    let eps = f.get_real("bearing.upper.eccentricity");
    assert!(eps > 0.05 && eps < 0.95, "{eps}");
    // a machine the bearings cannot hold is refused at initialisation with the reason
    let g = Fmu::new("rim_refused");
    assert_eq!(g.set_string("machine", "prototype_tilting_pad"), FMI2_OK);
    assert_eq!(g.set_real("unbalance.mass", 5000.0), FMI2_OK);
    assert_eq!(g.set_real("unbalance.radius", 4.0), FMI2_OK);
    assert_eq!(g.setup(0.0, None), FMI2_OK);
    let enter = unsafe { fmi2EnterInitializationMode(g.c) };
    let exit = unsafe { fmi2ExitInitializationMode(g.c) };
    assert!(enter != FMI2_OK || exit != FMI2_OK);
    assert!(
        g.log.errors().iter().any(|e| e.contains("cannot carry")),
        "{:?}",
        g.log.messages()
    );
}
